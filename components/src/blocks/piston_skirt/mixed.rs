//! Fidelity `mixed` (001 ch 5.3, 002 ch 3.3, 000 ch 5): the 2D average Reynolds pads of
//! [`crate::physics::skirt_film`] and the piston's secondary motion of
//! [`crate::physics::piston_dynamics`], the eccentricities at the skirt's top and bottom as
//! states advanced in `end_step` by backward Euler on the lateral force and moment balance, with
//! the inputs at the end of the step extrapolated from the last two steps. Built here from the
//! spec.

use std::f64::consts::PI;

use crate::block::{
    require_non_negative, require_positive, require_range, show, BlockError, BlockWarning, BuildError, Cost, Inputs,
    Interface, Outputs, Quantity, StepContext,
};
use crate::blocks::common::{liner_contact, oil_viscosity, profile_error, SurfaceSpec};
use crate::physics::flow_factors::shear_flow_weight;
use crate::physics::liner::film_regime;
use crate::physics::oil::Oil;
use crate::physics::piston_dynamics::{PistonBody, Skirt, SkirtGeometry, SkirtLoads, SkirtSurfaces};
use crate::physics::ring_film::FaceProfile;
use crate::units::Mass;

use super::spec::{PistonSkirtSpec, SKIRT_SURFACE_002};
use super::{Io, SkirtModel};

/// Newton tolerance of the secondary motion, as a fraction of the composite roughness.
const ECCENTRICITY_TOLERANCE: f64 = 1e-4;
/// Newton iterations of one implicit step.
const MAX_NEWTON_ITERATIONS: usize = 40;
/// Cost of one `compute` of fidelity `mixed` per grid node (both pads), us: one film solve of
/// both pads. Measured (benches/power_cylinder.rs `skirt_evaluate_both_pads`, release build,
/// 2-core machine): 86 us for the default 2 x 17 x 7 nodes; a whole step (two computes and the
/// implicit `end_step`, about four Newton iterations) took 220-400 us.
const MIXED_MICROS_PER_NODE: f64 = 0.36;

impl PistonSkirtSpec {
    /// The skirt of fidelity `mixed`: its geometry, the piston's body, the surfaces, the grid.
    pub(super) fn build_mixed(
        &self,
        bore: f64,
        skirt_length: f64,
        clearance: f64,
        arc: f64,
    ) -> Result<Skirt, BuildError> {
        let Some(top) = self.skirt_top_above_pin else {
            return Err(BuildError::param(
                "skirt_top_above_pin",
                "fidelity mixed needs the pin's position on the skirt",
            )
            .valid("the distance of the pin axis below the skirt's top edge, e.g. 21 mm"));
        };
        let top = require_range("skirt_top_above_pin", top.si(), -skirt_length, 2.0 * skirt_length)?;
        let radius = 0.5 * bore;
        let pin_offset = self.pin_offset.map_or(0.0, |e| e.si());
        if !(pin_offset.is_finite() && pin_offset.abs() < 0.1 * radius) {
            return Err(BuildError::param("pin_offset", format!("{} m", show(pin_offset)))
                .valid("a pin offset smaller than a tenth of the bore radius (typically 0-2 mm)"));
        }
        let anti = self.anti_thrust_arc.map_or(arc, |a| a.si());
        if !(anti > 0.0 && anti <= PI) {
            return Err(BuildError::param("anti_thrust_arc", format!("{} deg", anti.to_degrees()))
                .valid("an arc in (0, 180] deg"));
        }
        let profile = self.profile.as_ref().map_or(FaceProfile::Flat, |p| p.profile());
        profile.validate(skirt_length).map_err(|e| profile_error("profile", e))?;
        let ovality = require_non_negative("ovality", self.ovality.map_or(0.0, |o| o.si()))?;
        if ovality >= 0.01 * bore {
            return Err(BuildError::param("ovality", format!("{} m", show(ovality)))
                .valid("a diametral ovality below 1 % of the bore (typically 0.1-0.5 mm)"));
        }
        if let Some(land) = self.land_clearance {
            let land = require_positive("land_clearance", land.si())?;
            if clearance >= land {
                return Err(BuildError::param(
                    "clearance",
                    format!(
                        "skirt clearance {} um is not smaller than the top-land clearance {} um: the piston would \
                         touch the liner with its lands before its skirt",
                        show(clearance * 1e6),
                        show(land * 1e6)
                    ),
                )
                .valid(format!("a radial skirt clearance below land_clearance = {} um", show(land * 1e6))));
            }
        }
        let mass = |param: &str, v: Option<Mass>| require_non_negative(param, v.map_or(0.0, |m| m.si()));
        let body = PistonBody {
            piston_mass: mass("piston_mass", self.piston_mass)?,
            pin_mass: mass("pin_mass", self.pin_mass)?,
            inertia: require_non_negative("piston_inertia", self.piston_inertia.map_or(0.0, |i| i.si()))?,
            cg_above_pin: self.cg_above_pin.map_or(0.0, |c| c.si()),
        };
        if !body.cg_above_pin.is_finite() || body.cg_above_pin.abs() > 2.0 * skirt_length {
            return Err(BuildError::param("cg_above_pin", format!("{} m", show(body.cg_above_pin)))
                .valid("a height within two skirt lengths of the pin"));
        }
        let skirt_surface = self.skirt_surface.unwrap_or(SKIRT_SURFACE_002);
        let liner_surface = self.liner_surface.unwrap_or(SurfaceSpec::CYLINDER_002);
        let skirt_dims = skirt_surface.dimensional("skirt_surface")?;
        let liner_dims = liner_surface.dimensional("liner_surface")?;
        // Composite surface of 002 §3.2, as the ring pack.
        let contact = liner_contact(&skirt_surface, skirt_dims, &liner_surface, liner_dims, "skirt_surface")?;
        let boundary_friction = require_non_negative(
            "boundary_friction_coefficient",
            self.boundary_friction_coefficient.map_or(0.215, |c| c.si()),
        )?;
        let regularisation_velocity =
            require_positive("regularisation_velocity", self.regularisation_velocity.map_or(0.01, |v| v.si()))?;
        let axial = self.axial_intervals.unwrap_or(16);
        if !(4..=400).contains(&axial) {
            return Err(BuildError::param("axial_intervals", format!("{axial}")).valid("4 to 400 intervals"));
        }
        let circumferential = self.circumferential_intervals.unwrap_or(6);
        if !(2..=100).contains(&circumferential) {
            return Err(BuildError::param("circumferential_intervals", format!("{circumferential}"))
                .valid("2 to 100 intervals"));
        }
        let geometry = SkirtGeometry {
            radius,
            length: skirt_length,
            clearance,
            profile,
            ovality,
            top_above_pin: top,
            pin_offset,
            half_arcs: [0.5 * arc, 0.5 * anti],
        };
        let surfaces = SkirtSurfaces {
            contact,
            shear_weight: shear_flow_weight(liner_dims.0, skirt_dims.0),
            boundary_friction,
            regularisation_velocity,
        };
        Ok(Skirt::new(geometry, body, surfaces, axial, circumferential))
    }
}

/// The mixed skirt's model and step memory.
pub(super) struct MixedSkirt {
    skirt: Skirt,
    /// Inputs of the previous step (velocity, side thrust, gas force, acceleration, ring
    /// friction, temperature), for the extrapolation to the end of the step.
    previous: Option<[f64; 6]>,
    warned: bool,
}

impl MixedSkirt {
    /// The skirt with no step memory.
    pub(super) fn new(skirt: Skirt) -> Self {
        MixedSkirt { skirt, previous: None, warned: false }
    }
}

impl SkirtModel for MixedSkirt {
    fn declare_states(&self, interface: Interface) -> Interface {
        interface
            .state("eccentricity_top", Quantity::Length)
            .state("eccentricity_bottom", Quantity::Length)
            .auxiliary_state("eccentricity_top_rate", Quantity::Velocity)
            .auxiliary_state("eccentricity_bottom_rate", Quantity::Velocity)
    }

    fn cost(&self) -> Cost {
        Cost::Micros(MIXED_MICROS_PER_NODE * self.skirt.nodes() as f64)
    }

    fn compute(
        &mut self,
        io: &Io,
        viscosity: f64,
        x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<f64, BlockError> {
        let velocity = inputs.get(io.in_velocity);
        let m = self;
        let ev = m
            .skirt
            .evaluate([x[0], x[1]], [x[2], x[3]], velocity, viscosity, false)
            .map_err(|e| BlockError::new(format!("skirt film: {e}")))?;
        let length = m.skirt.geometry.length;
        outputs.set(io.out_hydrodynamic, ev.hydrodynamic_friction);
        outputs.set(io.out_asperity, ev.asperity_friction);
        outputs.set(io.out_min_film, ev.min_film);
        outputs.set(io.out_top, x[0]);
        outputs.set(io.out_bottom, x[1]);
        outputs.set(io.out_tilt, (x[0] - x[1]) / length);
        outputs.set(io.out_contact, ev.contact_load);
        outputs.set(io.out_regime, film_regime(ev.min_film / m.skirt.surfaces.contact.sigma));
        Ok(ev.hydrodynamic_friction + ev.asperity_friction)
    }

    fn end_step(
        &mut self,
        io: &Io,
        oil: &Oil,
        ctx: &StepContext,
        x: &mut [f64],
        inputs: Inputs<'_>,
        warnings: &mut Vec<BlockWarning>,
    ) -> Result<(), BlockError> {
        let now = io.step_inputs(ctx, &inputs);
        let m = self;
        let next = match m.previous {
            Some(before) => {
                let mut e = [0.0; 6];
                for k in 0..6 {
                    e[k] = 2.0 * now[k] - before[k];
                }
                e[5] = e[5].max(1.0);
                e
            }
            None => now,
        };
        m.previous = Some(now);
        let [velocity, side_thrust, gas_force, axial_acceleration, ring_friction, temperature] = next;
        let viscosity = oil_viscosity(oil, temperature)?;
        let loads = SkirtLoads { side_thrust, gas_force, axial_acceleration, ring_friction };
        let tolerance = ECCENTRICITY_TOLERANCE * m.skirt.surfaces.contact.sigma;
        let step = m
            .skirt
            .implicit_step(
                [x[0], x[1]],
                [x[2], x[3]],
                ctx.step_time,
                velocity,
                viscosity,
                &loads,
                tolerance,
                MAX_NEWTON_ITERATIONS,
            )
            .map_err(BlockError::new)?;
        if !step.converged && !m.warned {
            m.warned = true;
            warnings.push(BlockWarning {
                message: format!(
                    "skirt secondary motion: the force balance did not converge to {} m in {} Newton iterations",
                    show(tolerance),
                    step.iterations
                ),
            });
        }
        x[0] = step.eccentricity[0];
        x[1] = step.eccentricity[1];
        x[2] = step.rate[0];
        x[3] = step.rate[1];
        Ok(())
    }
}
