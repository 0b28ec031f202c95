//! Spec to runtime: the validation every fidelity shares (the rings' geometry and tension, the
//! duty-parameter curve, the pack's parameters), so a fidelity swap never meets a bad spec;
//! then the fidelity's model, the ports and the model's states.

use crate::block::{
    require_non_negative, require_positive, require_range, Block, BlockSpec, BuildContext, BuildError, Interface,
};
use crate::physics::piston_friction::{elastic_pressure_from_tangential_force, DutyParameterCurve};
use crate::physics::ring_film::tangential_force_from_free_gap;

use super::duty_parameter::DutyParameter;
use super::spec::{default_gas_pressure_fractions, Fidelity, Ring, RingPackSpec};
use super::{Io, Pack, RingModel, RingPack, SurfaceSpec, OUT, PORTS};

/// One ring, built (every fidelity).
/// One ring, built (every fidelity).
#[derive(Clone, Debug)]
pub(super) struct BuiltRing {
    pub(super) elastic_pressure: f64,
    pub(super) tangential_force: f64,
    pub(super) axial_width: f64,
    pub(super) radial_thickness: Option<f64>,
    pub(super) inner_diameter_ratio: f64,
    pub(super) gas_fraction: f64,
}

impl RingPackSpec {
    pub(super) fn label(i: usize, ring: &Ring) -> String {
        if ring.name.is_empty() {
            format!("ring {}", i + 1)
        } else {
            format!("ring `{}`", ring.name)
        }
    }

    pub(super) fn ring_surface(&self, i: usize) -> SurfaceSpec {
        match self.rings[i].surface {
            Some(s) => s,
            None if i == 0 => SurfaceSpec::FIRE_RING_002,
            None => SurfaceSpec::COMPRESSION_RING_002,
        }
    }

    fn build_rings(&self, bore: f64) -> Result<Vec<BuiltRing>, BuildError> {
        if self.rings.is_empty() {
            return Err(BuildError::param("rings", "the ring pack has no rings")
                .valid("a list of rings, top first, each {name, axial_width, elastic_pressure or tangential_force}"));
        }
        let fractions: Vec<f64> = match &self.gas_pressure_fractions {
            Some(f) => {
                if f.len() != self.rings.len() {
                    return Err(BuildError::param(
                        "gas_pressure_fractions",
                        format!("lists {} fractions for {} rings", f.len(), self.rings.len()),
                    )
                    .valid(format!("{} fractions in [0, 1], one per ring, top first", self.rings.len())));
                }
                f.iter().map(|x| x.si()).collect()
            }
            None => default_gas_pressure_fractions(self.rings.len()),
        };
        let mut rings = Vec::with_capacity(self.rings.len());
        for (i, ring) in self.rings.iter().enumerate() {
            let label = Self::label(i, ring);
            let with = |param: &str| format!("rings.{i}.{param}");
            if self.rings[..i].iter().any(|r| r.name == ring.name) {
                return Err(BuildError::param(&with("name"), format!("{label} is named twice"))
                    .valid("a different name for every ring"));
            }
            let h = require_positive(&with("axial_width"), ring.axial_width.si())?;
            let radial_thickness = match ring.radial_thickness {
                None => None,
                Some(a) => {
                    let a = a.si();
                    if !(a > 0.0 && a < bore / 2.0) {
                        return Err(BuildError::param(
                            &with("radial_thickness"),
                            format!("{label} has radial thickness {a} m for a bore of {bore} m"),
                        )
                        .valid("a thickness > 0 and below half the bore"));
                    }
                    Some(a)
                }
            };
            let given = [ring.elastic_pressure.is_some(), ring.tangential_force.is_some(), ring.free_gap.is_some()];
            if given.iter().filter(|g| **g).count() > 1 {
                let param = if ring.elastic_pressure.is_some() { "elastic_pressure" } else { "tangential_force" };
                return Err(BuildError::param(
                    &with(param),
                    format!("{label} gives more than one of elastic_pressure, tangential_force and free_gap (both)"),
                )
                .valid("exactly one of them (p_e = 2 F_t / (bore axial_width))"));
            }
            let elastic_pressure = if let Some(p) = ring.elastic_pressure {
                require_positive(&with("elastic_pressure"), p.si())?
            } else if let Some(f) = ring.tangential_force {
                elastic_pressure_from_tangential_force(require_positive(&with("tangential_force"), f.si())?, bore, h)
            } else if let Some(m) = ring.free_gap {
                let m = require_positive(&with("free_gap"), m.si())?;
                let s = require_non_negative(&with("end_gap"), ring.end_gap.map_or(0.0, |s| s.si()))?;
                if s >= m {
                    return Err(BuildError::param(
                        &with("end_gap"),
                        format!("{label}: end gap {s} m >= free gap {m} m"),
                    )
                    .valid("a closed gap smaller than the free gap"));
                }
                let Some(a) = radial_thickness else {
                    return Err(BuildError::param(
                        &with("radial_thickness"),
                        format!("{label} gives its tension by free_gap, which needs the radial thickness"),
                    )
                    .valid("radial_thickness (e.g. 4.7 mm)"));
                };
                let e = require_positive(&with("surface.youngs_modulus"), self.ring_surface(i).youngs_modulus.si())?;
                let f = tangential_force_from_free_gap(e, h, a, bore, m, s);
                elastic_pressure_from_tangential_force(f, bore, h)
            } else {
                return Err(BuildError::param(&with("elastic_pressure"), format!("{label} has no tension"))
                    .valid("elastic_pressure (e.g. 0.2 MPa), tangential_force (e.g. 25 N) or free_gap (e.g. 12 mm)"));
            };
            let inner_diameter_ratio = radial_thickness.map_or(1.0, |a| (bore - 2.0 * a) / bore);
            let gas_fraction = require_range("gas_pressure_fractions", fractions[i], 0.0, 1.0)?;
            rings.push(BuiltRing {
                elastic_pressure,
                tangential_force: 0.5 * elastic_pressure * bore * h,
                axial_width: h,
                radial_thickness,
                inner_diameter_ratio,
                gas_fraction,
            });
        }
        Ok(rings)
    }

    fn curve(&self) -> Result<DutyParameterCurve, BuildError> {
        Ok(DutyParameterCurve {
            coefficient: require_positive("ring_coefficient", self.ring_coefficient.si())?,
            exponent: require_range("ring_exponent", self.ring_exponent.si(), 0.0, 1.0)?,
            dry_friction: require_non_negative("dry_friction_coefficient", self.dry_friction_coefficient.si())?,
            critical_duty: require_positive("critical_duty_parameter", self.critical_duty_parameter.si())?,
        })
    }
}

#[typetag::serde(name = "ring_pack")]
impl BlockSpec for RingPackSpec {
    fn build(&self, ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        let bore = require_positive("bore", self.bore.si())?;
        // Geometry is validated for every fidelity, so a fidelity swap never meets a bad spec.
        let rings = self.build_rings(bore)?;
        let curve = self.curve()?;
        let crankcase_pressure = require_non_negative("crankcase_pressure", self.crankcase_pressure.si())?;
        let regularisation_velocity =
            require_non_negative("regularisation_velocity", self.regularisation_velocity.si())?;
        let ring_count = rings.len();
        let mut model: Box<dyn RingModel> = match self.fidelity {
            Fidelity::DutyParameter => Box::new(DutyParameter { curve, oil: ctx.oil("oil", &self.oil)?, rings }),
            Fidelity::Mixed => {
                let oil = ctx.oil("oil", &self.oil)?;
                Box::new(self.build_mixed(ctx, bore, &rings, oil)?)
            }
            Fidelity::Empirical => Box::new(self.build_empirical()?),
        };
        let per_ring = [
            OUT.ring_friction_force,
            OUT.ring_hydrodynamic_friction,
            OUT.ring_asperity_friction,
            OUT.ring_min_film,
            OUT.ring_regime,
            OUT.ring_film_left,
            OUT.ring_twist,
        ]
        .map(|port| (port.into(), ring_count));
        let interface = model.declare_states(Interface::with_arrays(&PORTS, &per_ring).single_section());
        let pack = Pack { bore, crankcase_pressure, regularisation_velocity, io: Io::new(&interface) };
        Ok(Box::new(RingPack { interface, pack, model, warnings: Vec::new() }))
    }

    fn oil_ref(&self) -> Option<&str> {
        matches!(self.fidelity, Fidelity::DutyParameter | Fidelity::Mixed).then_some(self.oil.as_str())
    }
}
