//! Piston skirt block (`type: piston_skirt`): the axial friction force of the skirt's oil film
//! on the piston.
//!
//! Fidelities (one spec, one set of ports):
//!
//! - `duty_parameter` (default): the skirt is always hydrodynamic, 004 eqs 5-6,
//!   `F = C (eta |V| L_s)^m F_N^(1-m)` = `5 sqrt(F_N eta |V| L_s)` for 004's `C = 5`, `m = 0.5`,
//!   with `F_N` the side thrust and `L_s` the skirt length. 004's form goes to zero with the side
//!   thrust, while a skirt running with no thrust still shears the oil in its clearance. Its film
//!   cannot be thicker than the clearance, so its shear force cannot fall below the Petroff
//!   (Couette) value `eta |V| A / c` with `A` the wetted area of both skirt sides
//!   (`2 * skirt_arc * bore/2 * skirt_length`) and `c` the nominal radial clearance. The block
//!   takes the larger of the two: 004 eq 6 when the thrust presses the film thinner, the
//!   full-clearance shear otherwise. With `side_thrust` open (0) only the Petroff floor acts.
//! - `mixed` (001 ch 5.3, 002 ch 3.3, 000 ch 5): the 2D average Reynolds equation over the
//!   thrust and anti-thrust pads ([`crate::physics::skirt_film`]: Patir-Cheng flow factors,
//!   `p >= 0` complementarity cavitation, the barrel `profile` and the `ovality` of 001 fig
//!   8.11), Greenwood-Tripp contact from the composite roughness of skirt and liner (002 table 3
//!   defaults), film shear with the Patir-Cheng shear stress factors plus `C_f` times the
//!   asperity pressure, and the piston's secondary motion
//!   ([`crate::physics::piston_dynamics`]): the eccentricities at the top and bottom of the skirt
//!   are states, advanced in `end_step` by backward Euler on the piston's lateral force and
//!   moment balance (pin force = `-side_thrust`, gas force and ring friction on the piston axis
//!   at `pin_offset` from the pin, the piston's axial inertia, the skirt's film, contact and
//!   friction, and optionally the lateral inertia of piston and pin). The inputs at the end of
//!   the step, which `end_step` does not see, are extrapolated linearly from the last two steps
//!   (as the mixed ring pack does). The pads are flooded; the liner temperature is uniform (the
//!   `oil_temperature` input). The lateral (squeeze) dissipation is not in `friction_power`,
//!   which stays `-friction_force * piston_velocity` so that the crank's power balance holds.
//!
//! Diagnostics: `hydrodynamic_friction`, `asperity_friction` (forces on the piston, +y),
//! `min_film`, `eccentricity_top`, `eccentricity_bottom` (lateral displacement of the piston
//! axis at the skirt's top and bottom edge, +x), `tilt` (`(e_top - e_bottom)/L`, rad),
//! `contact_force` (asperity normal force of both pads) and `regime` (0 hydrodynamic for
//! `h_min/sigma >= 3`, 1 mixed, 2 boundary below 1; 002 §3.2). With `duty_parameter` the regime
//! reads 0 (always hydrodynamic) and the others NaN.

use std::f64::consts::PI;
use std::sync::Arc;

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::{Deserialize, Serialize};

use crate::block::BlockType;
use crate::block::{
    require_non_negative, require_positive, require_range, show, Block, BlockError, BlockSpec, BlockWarning,
    BuildContext, BuildError, Cost, FrictionGroup, Inputs, Interface, Outputs, Quantity, StepContext,
};
use crate::blocks::ring_pack::{profile_error, ProfileSpec, SurfaceSpec};
use crate::physics::asperity::{effective_modulus, GreenwoodTripp};
use crate::physics::flow_factors::shear_flow_weight;
use crate::physics::oil::Oil;
use crate::physics::piston_dynamics::{PistonBody, Skirt, SkirtGeometry, SkirtLoads, SkirtSurfaces};
use crate::physics::piston_friction::{petroff_shear_force, sign, skirt_hydrodynamic_friction};
use crate::physics::ring_film::FaceProfile;
use crate::units::{Angle, Length, Mass, MomentOfInertia, Ratio, Velocity};

/// How the skirt is modelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum Fidelity {
    /// Always-hydrodynamic duty-parameter skirt (004 eqs 5-6) with a Petroff floor.
    #[default]
    DutyParameter,
    /// 2D average Reynolds on both pads, Greenwood-Tripp contact and piston secondary motion
    /// (001 ch 5.3, 002 ch 3.3).
    Mixed,
}

fn default_skirt_arc() -> Angle {
    Angle(PI / 2.0)
}
fn default_skirt_coefficient() -> Ratio {
    Ratio(5.0)
}
fn default_skirt_exponent() -> Ratio {
    Ratio(0.5)
}
fn default_oil() -> String {
    "oil".to_string()
}

/// 002 table 3, piston skirt row.
pub const SKIRT_SURFACE_002: SurfaceSpec = SurfaceSpec {
    sigma_beta_eta: Ratio(0.059),
    sigma_over_beta: Ratio(0.0028),
    asperity_density: 1.04e9,
    youngs_modulus: crate::units::Pressure(200e9),
    poisson_ratio: Ratio(0.285),
};

/// A piston skirt.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PistonSkirtSpec {
    /// Model fidelity: `duty_parameter` (default, 004 eqs 5-6) or `mixed` (001 ch 5.3).
    #[serde(default)]
    pub fidelity: Fidelity,
    /// Cylinder bore.
    pub bore: Length,
    /// Axial length of the skirt L_s (004 eqs 5-6).
    pub skirt_length: Length,
    /// Circumferential arc of each of the two skirt sides (thrust and anti-thrust), in (0, 180]
    /// deg. Default 90 deg (the pad angles of the MD13 piston, 001 app. A). With `mixed`, the
    /// thrust (+x) pad's arc; see `anti_thrust_arc`.
    #[serde(default = "default_skirt_arc")]
    pub skirt_arc: Angle,
    /// Nominal radial clearance between skirt and liner (sets the Petroff floor; with `mixed`
    /// the clearance at the thrust axis where the barrel profile is lowest).
    pub clearance: Length,
    /// C of the skirt friction, f_s = C (eta |V| L_s / F_N)^m (004 eq 5). Default 5.
    #[serde(default = "default_skirt_coefficient")]
    pub skirt_coefficient: Ratio,
    /// m of the skirt friction (004 eq 5). Default 0.5.
    #[serde(default = "default_skirt_exponent")]
    pub skirt_exponent: Ratio,
    /// Name of the `oil` block.
    #[serde(default = "default_oil")]
    pub oil: String,
    /// `mixed`: distance of the piston-pin axis below the top edge of the skirt (001 app. A
    /// "position of top of skirt" 21 mm for the MD13). Required with `mixed`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub skirt_top_above_pin: Option<Length>,
    /// `mixed`: lateral offset of the pin axis from the piston axis towards +x (the thrust side);
    /// the same as the con-rod's `pin_offset`. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pin_offset: Option<Length>,
    /// `mixed`: arc of the anti-thrust (-x) pad. Default: `skirt_arc`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub anti_thrust_arc: Option<Angle>,
    /// `mixed`: axial profile of the skirt (barrel), heights above its lowest point over
    /// `[0, skirt_length]` from the top edge. Default flat.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<ProfileSpec>,
    /// `mixed`: diametral ovality, the skirt's diameter across the thrust axis minus the one
    /// across the pin axis (001 fig 8.11). Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ovality: Option<Length>,
    /// `mixed`: radial clearance of the piston's top land to the liner; the skirt clearance must
    /// be smaller (the skirt guides the piston). Default: not checked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub land_clearance: Option<Length>,
    /// `mixed`: piston mass without the pin, for the axial inertia's moment about an offset pin
    /// and the lateral inertia. Default 0 (001 ch 5.3.1's quasi-static balance).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub piston_mass: Option<Mass>,
    /// `mixed`: piston-pin mass (lateral inertia at the pin). Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pin_mass: Option<Mass>,
    /// `mixed`: moment of inertia of the piston about its centre of gravity and the pin's
    /// direction. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub piston_inertia: Option<MomentOfInertia>,
    /// `mixed`: height of the piston's centre of gravity above the pin axis. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cg_above_pin: Option<Length>,
    /// `mixed`: skirt surface for Greenwood-Tripp. Default: the piston skirt row of 002 table 3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub skirt_surface: Option<SurfaceSpec>,
    /// `mixed`: liner surface. Default: the cylinder row of 002 table 3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub liner_surface: Option<SurfaceSpec>,
    /// `mixed`: boundary friction coefficient C_f of the asperity contact (002 eq 5). Default
    /// 0.215 (002 §3.2, as the ring pack).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boundary_friction_coefficient: Option<Ratio>,
    /// `mixed`: velocity scale of the regularised sign of the asperity friction at the dead
    /// centres (numerical). Default 0.01 m/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub regularisation_velocity: Option<Velocity>,
    /// `mixed`: grid intervals along the skirt, per pad. Default 16.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axial_intervals: Option<usize>,
    /// `mixed`: grid intervals across half a pad (the pads are symmetric). Default 6.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub circumferential_intervals: Option<usize>,
}

crate::ports! {
    inputs {
        piston_velocity: input(Quantity::Velocity, "piston velocity, positive towards the head"),
        side_thrust: optional(Quantity::Force, 0.0, "x-force of the liner on the piston that the mechanism needs (con-rod side_thrust); duty_parameter \
             ignores the sign; open = 0"),
        oil_temperature: optional(Quantity::Temperature, f64::NAN, "liner oil temperature; open = the operating point's oil temperature"),
        gas_force: optional(Quantity::Force, 0.0, "mixed: gas force on the crown, positive towards the crank (con-rod gas_force); its moment about an \
             offset pin tilts the piston; open = 0"),
        piston_acceleration: optional(Quantity::Acceleration, 0.0, "mixed: piston acceleration along +y (con-rod piston_acceleration), for the axial inertia; open = 0"),
        ring_friction: optional(Quantity::Force, 0.0, "mixed: axial friction of the rings on the piston, +y (ring_pack friction_force); open = 0"),
    }
    outputs {
        friction_force: output(Quantity::Force, "axial friction force of the liner on the piston through the skirt, +y; opposes the velocity"),
        friction_power: friction_power("-friction_force * piston_velocity"),
        hydrodynamic_friction: diagnostic(Quantity::Force, "film shear part of the friction force on the piston, +y (mixed; NaN otherwise)"),
        asperity_friction: diagnostic(Quantity::Force, "asperity-contact part of the friction force on the piston, +y (mixed; NaN otherwise)"),
        min_film: diagnostic(Quantity::Length, "least nominal gap of both pads (mixed; NaN otherwise)"),
        eccentricity_top: diagnostic(Quantity::Length, "lateral displacement of the piston axis at the skirt's top edge, +x (mixed; NaN otherwise)"),
        eccentricity_bottom: diagnostic(Quantity::Length, "lateral displacement of the piston axis at the skirt's bottom edge, +x (mixed; NaN otherwise)"),
        tilt: diagnostic(Quantity::Angle, "piston tilt (e_top - e_bottom)/skirt_length, positive with the top towards +x (mixed; NaN otherwise)"),
        contact_force: diagnostic(Quantity::Force, "asperity normal force of both pads (mixed; NaN otherwise)"),
        regime: diagnostic(Quantity::Dimensionless, "0 hydrodynamic (h_min/sigma >= 3), 1 mixed, 2 boundary (h_min/sigma < 1); duty_parameter: 0"),
    }
}

/// Catalogue entry.
pub const TYPE: BlockType = BlockType {
    tag: "piston_skirt",
    summary: "Piston skirt friction: hydrodynamic duty-parameter form with a full-clearance shear floor, or mixed \
              lubrication with 2D Reynolds pads and piston secondary motion",
    sources: "duty_parameter: 004 eqs 5-6; Petroff shear floor; mixed: 001 ch 5.3, 002 ch 3.3 and eqs 5-10, 000 ch 5 \
              (Patir-Cheng, Greenwood-Tripp)",
    fidelities: &["duty_parameter", "mixed"],
    default_group: Some(FrictionGroup::PowerCylinder),
    ports: PORTS,
    example: "type: piston_skirt\nbore: 131 mm\nskirt_length: 55 mm\nclearance: 40 um\n",
    schema,
    roles: crate::block::Roles {
        report: crate::block::ReportFeeds { films: &[OUT.min_film], ..crate::block::ReportFeeds::NONE },
        ..crate::block::Roles::PLAIN
    },
};

fn schema(g: &mut SchemaGenerator) -> Schema {
    <PistonSkirtSpec as JsonSchema>::json_schema(g)
}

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
    fn build_mixed(&self, bore: f64, skirt_length: f64, clearance: f64, arc: f64) -> Result<Skirt, BuildError> {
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
        let (s_sigma, s_beta, s_eta) = skirt_surface.dimensional("skirt_surface")?;
        let (l_sigma, l_beta, l_eta) = liner_surface.dimensional("liner_surface")?;
        let e_prime = effective_modulus(
            skirt_surface.youngs_modulus.si(),
            skirt_surface.poisson_ratio.si(),
            liner_surface.youngs_modulus.si(),
            liner_surface.poisson_ratio.si(),
        )
        .map_err(|e| BuildError::param("skirt_surface", e.to_string()))?;
        // Composite surface of 002 §3.2, as the ring pack.
        let sigma = s_sigma.hypot(l_sigma);
        let beta = 1.0 / (1.0 / s_beta + 1.0 / l_beta);
        let eta = 0.5 * (s_eta + l_eta);
        let contact = GreenwoodTripp::new(sigma, beta, eta, e_prime)
            .map_err(|e| BuildError::param("skirt_surface", e.to_string()))?;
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
            shear_weight: shear_flow_weight(l_sigma, s_sigma),
            boundary_friction,
            regularisation_velocity,
        };
        Ok(Skirt::new(geometry, body, surfaces, axial, circumferential))
    }
}

#[typetag::serde(name = "piston_skirt")]
impl BlockSpec for PistonSkirtSpec {
    fn build(&self, ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        let bore = require_positive("bore", self.bore.si())?;
        let skirt_length = require_positive("skirt_length", self.skirt_length.si())?;
        let clearance = require_positive("clearance", self.clearance.si())?;
        if clearance >= 0.01 * bore / 2.0 {
            return Err(BuildError::param(
                "clearance",
                format!("radial clearance {clearance:.3e} m is {:.4} of the bore radius", clearance / (bore / 2.0)),
            )
            .valid("a radial clearance below 0.01 of the bore radius (skirts run some 10-50 um)"));
        }
        let arc = self.skirt_arc.si();
        if !(arc > 0.0 && arc <= PI) {
            return Err(BuildError::param("skirt_arc", format!("{} deg per side", arc.to_degrees()))
                .valid("an arc in (0, 180] deg per skirt side"));
        }
        let coefficient = require_positive("skirt_coefficient", self.skirt_coefficient.si())?;
        let exponent = require_range("skirt_exponent", self.skirt_exponent.si(), 0.0, 1.0)?;
        let oil = ctx.oil("oil", &self.oil)?;
        let mut interface = Interface::from_table_named(&PORTS, |_| 0).single_section();
        let model = match self.fidelity {
            Fidelity::DutyParameter => Model::DutyParameter,
            Fidelity::Mixed => {
                let skirt = self.build_mixed(bore, skirt_length, clearance, arc)?;
                interface = interface
                    .state("eccentricity_top", Quantity::Length)
                    .state("eccentricity_bottom", Quantity::Length)
                    .auxiliary_state("eccentricity_top_rate", Quantity::Velocity)
                    .auxiliary_state("eccentricity_bottom_rate", Quantity::Velocity);
                Model::Mixed(Box::new(MixedSkirt { skirt, previous: None, warned: false }))
            }
        };
        Ok(Box::new(PistonSkirt {
            skirt_length,
            clearance,
            wetted_area: 2.0 * arc * bore / 2.0 * skirt_length,
            coefficient,
            exponent,
            oil,
            model,
            warnings: Vec::new(),
            in_velocity: interface.input_named("piston_velocity"),
            in_side_thrust: interface.input_named("side_thrust"),
            in_oil_temperature: interface.input_named("oil_temperature"),
            in_gas_force: interface.input_named("gas_force"),
            in_acceleration: interface.input_named("piston_acceleration"),
            in_ring_friction: interface.input_named("ring_friction"),
            out_friction_force: interface.output_named("friction_force"),
            out_friction_power: interface.output_named("friction_power"),
            out_hydrodynamic: interface.output_named("hydrodynamic_friction"),
            out_asperity: interface.output_named("asperity_friction"),
            out_min_film: interface.output_named("min_film"),
            out_top: interface.output_named("eccentricity_top"),
            out_bottom: interface.output_named("eccentricity_bottom"),
            out_tilt: interface.output_named("tilt"),
            out_contact: interface.output_named("contact_force"),
            out_regime: interface.output_named("regime"),
            interface,
        }))
    }

    fn oil_ref(&self) -> Option<&str> {
        Some(&self.oil)
    }
}

/// The mixed skirt's model and step memory.
struct MixedSkirt {
    skirt: Skirt,
    /// Inputs of the previous step (velocity, side thrust, gas force, acceleration, ring
    /// friction, temperature), for the extrapolation to the end of the step.
    previous: Option<[f64; 6]>,
    warned: bool,
}

enum Model {
    DutyParameter,
    Mixed(Box<MixedSkirt>),
}

/// The built skirt.
struct PistonSkirt {
    interface: Interface,
    skirt_length: f64,
    clearance: f64,
    wetted_area: f64,
    coefficient: f64,
    exponent: f64,
    oil: Arc<Oil>,
    model: Model,
    warnings: Vec<BlockWarning>,
    in_velocity: usize,
    in_side_thrust: usize,
    in_oil_temperature: usize,
    in_gas_force: usize,
    in_acceleration: usize,
    in_ring_friction: usize,
    out_friction_force: usize,
    out_friction_power: usize,
    out_hydrodynamic: usize,
    out_asperity: usize,
    out_min_film: usize,
    out_top: usize,
    out_bottom: usize,
    out_tilt: usize,
    out_contact: usize,
    out_regime: usize,
}

/// Lubrication regime by the film ratio (002 §3.2).
fn regime(film_ratio: f64) -> f64 {
    if film_ratio >= 3.0 {
        0.0
    } else if film_ratio >= 1.0 {
        1.0
    } else {
        2.0
    }
}

impl PistonSkirt {
    fn viscosity(&self, temperature: f64) -> Result<f64, BlockError> {
        let viscosity = self.oil.viscosity(temperature);
        if viscosity > 0.0 && viscosity.is_finite() {
            Ok(viscosity)
        } else {
            Err(BlockError::new(format!(
                "oil viscosity {viscosity} Pa.s at {temperature} K: outside the oil's Vogel range"
            )))
        }
    }

    fn step_inputs(&self, ctx: &StepContext, inputs: &Inputs<'_>) -> [f64; 6] {
        [
            inputs.get(self.in_velocity),
            inputs.get(self.in_side_thrust),
            inputs.get(self.in_gas_force),
            inputs.get(self.in_acceleration),
            inputs.get(self.in_ring_friction),
            inputs.get_or(self.in_oil_temperature, ctx.operating_point.oil_temperature),
        ]
    }
}

impl Block for PistonSkirt {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    fn phase_shiftable(&self) -> bool {
        true
    }

    fn default_group(&self) -> Option<FrictionGroup> {
        Some(FrictionGroup::PowerCylinder)
    }

    fn cost(&self) -> Cost {
        match &self.model {
            Model::Mixed(m) => Cost::Micros(MIXED_MICROS_PER_NODE * m.skirt.nodes() as f64),
            Model::DutyParameter => Cost::Cheap,
        }
    }

    fn initial_states(&self, x: &mut [f64]) {
        x.fill(0.0);
    }

    fn derivatives(
        &mut self,
        _ctx: &StepContext,
        _x: &[f64],
        _inputs: Inputs<'_>,
        dx: &mut [f64],
    ) -> Result<(), BlockError> {
        // Every state is advanced implicitly in `end_step`.
        dx.fill(0.0);
        Ok(())
    }

    fn end_step(&mut self, ctx: &StepContext, x: &mut [f64], inputs: Inputs<'_>) -> Result<(), BlockError> {
        if !matches!(self.model, Model::Mixed(_)) {
            return Ok(());
        }
        let now = self.step_inputs(ctx, &inputs);
        let Model::Mixed(m) = &mut self.model else { unreachable!("checked above") };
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
        let viscosity = self.oil.viscosity(temperature);
        if !(viscosity > 0.0 && viscosity.is_finite()) {
            return Err(BlockError::new(format!(
                "oil viscosity {viscosity} Pa.s at {temperature} K: outside the oil's Vogel range"
            )));
        }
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
            self.warnings.push(BlockWarning {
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

    fn take_warnings(&mut self) -> Vec<BlockWarning> {
        std::mem::take(&mut self.warnings)
    }

    fn compute(
        &mut self,
        _section: usize,
        ctx: &StepContext,
        x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let velocity = inputs.get(self.in_velocity);
        let temperature = inputs.get_or(self.in_oil_temperature, ctx.operating_point.oil_temperature);
        let viscosity = self.viscosity(temperature)?;
        let friction_force = match &mut self.model {
            Model::DutyParameter => {
                let side_thrust = inputs.get(self.in_side_thrust);
                let hydrodynamic = skirt_hydrodynamic_friction(
                    self.coefficient,
                    self.exponent,
                    viscosity,
                    velocity,
                    side_thrust,
                    self.skirt_length,
                );
                let full_clearance = petroff_shear_force(viscosity, velocity, self.wetted_area, self.clearance);
                for o in [
                    self.out_hydrodynamic,
                    self.out_asperity,
                    self.out_min_film,
                    self.out_top,
                    self.out_bottom,
                    self.out_tilt,
                    self.out_contact,
                ] {
                    outputs.set(o, f64::NAN);
                }
                outputs.set(self.out_regime, 0.0);
                -sign(velocity) * hydrodynamic.max(full_clearance)
            }
            Model::Mixed(m) => {
                let ev = m
                    .skirt
                    .evaluate([x[0], x[1]], [x[2], x[3]], velocity, viscosity, false)
                    .map_err(|e| BlockError::new(format!("skirt film: {e}")))?;
                let length = m.skirt.geometry.length;
                outputs.set(self.out_hydrodynamic, ev.hydrodynamic_friction);
                outputs.set(self.out_asperity, ev.asperity_friction);
                outputs.set(self.out_min_film, ev.min_film);
                outputs.set(self.out_top, x[0]);
                outputs.set(self.out_bottom, x[1]);
                outputs.set(self.out_tilt, (x[0] - x[1]) / length);
                outputs.set(self.out_contact, ev.contact_load);
                outputs.set(self.out_regime, regime(ev.min_film / m.skirt.surfaces.contact.sigma));
                ev.hydrodynamic_friction + ev.asperity_friction
            }
        };
        outputs.set(self.out_friction_force, friction_force);
        outputs.set(self.out_friction_power, (-friction_force * velocity).max(0.0));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::block::{EngineMode, OperatingPoint};
    use crate::physics::oil::{LinearDensity, Vogel};

    /// SAE 15W-40 "A" of 003 app. A.2.
    fn oil() -> Arc<Oil> {
        Arc::new(Oil {
            name: "15W-40".into(),
            vogel: Vogel { k: 0.1223e-6, theta1: 933.46, theta2: 103.89 },
            density: LinearDensity { rho_ref: 870.0, t_ref: 288.15, alpha: 6.4e-4 },
            high_shear_ratio: 0.9,
            pressure_viscosity: 2.0e-8,
        })
    }

    fn op() -> OperatingPoint {
        OperatingPoint { speed: 125.0, oil_temperature: 363.15, mode: EngineMode::Motored, load: 1.0 }
    }

    fn build(yaml: &str) -> Result<Box<dyn Block>, BuildError> {
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(yaml).expect("spec parses");
        let the_oil = oil();
        let oils = move |name: &str| -> Option<Arc<Oil>> { (name == "oil").then(|| the_oil.clone()) };
        let read = |_: &str| -> Result<String, String> { Err("no data".into()) };
        let ctx =
            BuildContext { block_name: "cyl1/skirt", operating_point: op(), strokes: 4, oils: &oils, read_data: &read };
        spec.build(&ctx)
    }

    fn build_err(yaml: &str) -> BuildError {
        match build(yaml) {
            Ok(_) => panic!("spec should not build:\n{yaml}"),
            Err(e) => e,
        }
    }

    /// Step once with velocity, side thrust, oil temperature; returns (force, power).
    fn run(block: &mut dyn Block, velocity: f64, thrust: f64, oil_temperature: f64) -> (f64, f64) {
        let inputs = [velocity, thrust, oil_temperature, 0.0, 0.0, 0.0];
        let mut values = vec![f64::NAN; 10];
        let ctx = StepContext {
            time: 0.0,
            crank_angle: 0.0,
            cycle_angle: 4.0 * PI,
            step_angle: 0.01,
            step_time: 1e-4,
            cycle: 0,
            step: 0,
            operating_point: op(),
        };
        let offsets: Vec<usize> = (0..10).collect();
        let mut outputs = Outputs::new(&mut values, &offsets);
        block.compute(0, &ctx, &[], Inputs::new(&inputs, &[0, 1, 2, 3, 4, 5]), &mut outputs).unwrap();
        assert!(values[2..9].iter().all(|v| v.is_nan()) && values[9] == 0.0);
        (values[0], values[1])
    }

    fn eta() -> f64 {
        oil().viscosity(363.15)
    }

    #[test]
    fn heavy_thrust_follows_004_eq_6() {
        let mut b = build(TYPE.example).unwrap();
        assert_eq!(b.default_group(), Some(FrictionGroup::PowerCylinder));
        let (f, p) = run(b.as_mut(), 10.0, -20_000.0, f64::NAN);
        let expected = 5.0 * (20_000.0 * eta() * 10.0 * 0.055).sqrt();
        assert!((f + expected).abs() < 1e-9, "{f} vs {expected}");
        assert!((p - expected * 10.0).abs() < 1e-7);
        // It is above the Petroff floor here.
        assert!(expected > eta() * 10.0 * PI * 0.0655 * 0.055 / 40e-6);
    }

    #[test]
    fn no_thrust_gives_the_full_clearance_shear() {
        let mut b = build(TYPE.example).unwrap();
        let (f, p) = run(b.as_mut(), -6.0, 0.0, f64::NAN);
        // Both sides of 90 deg: A = pi (bore/2) L_s.
        let expected = eta() * 6.0 * PI * 0.0655 * 0.055 / 40e-6;
        assert!((f - expected).abs() < 1e-9, "{f} vs {expected}");
        assert!((p - 6.0 * expected).abs() < 1e-8 && p > 0.0);
    }

    #[test]
    fn dead_centre_and_temperature() {
        let mut b = build(TYPE.example).unwrap();
        assert_eq!(run(b.as_mut(), 0.0, 5000.0, f64::NAN), (0.0, 0.0));
        let (cold, _) = run(b.as_mut(), 5.0, 5000.0, 313.15);
        let (hot, _) = run(b.as_mut(), 5.0, 5000.0, f64::NAN);
        assert!(cold.abs() > hot.abs());
    }

    #[test]
    fn parameters_change_the_result_as_the_formula_says() {
        let yaml = "type: piston_skirt\nbore: 100 mm\nskirt_length: 40 mm\nskirt_arc: 60 deg\nclearance: 30 um\n\
                    skirt_coefficient: 4\nskirt_exponent: 0.6\n";
        let mut b = build(yaml).unwrap();
        let e = eta();
        let (f, _) = run(b.as_mut(), 8.0, 3000.0, f64::NAN);
        let hydro = 4.0 * (e * 8.0 * 0.04f64).powf(0.6) * 3000f64.powf(0.4);
        let floor = e * 8.0 * (2.0 * PI / 3.0 * 0.05 * 0.04) / 30e-6;
        assert!((f + hydro.max(floor)).abs() < 1e-9, "{f} {hydro} {floor}");
    }

    #[test]
    fn rejects_bad_specs() {
        for (yaml, param) in [
            ("type: piston_skirt\nbore: 100 mm\nskirt_length: 40 mm\nclearance: 0.6 mm\n", "clearance"),
            ("type: piston_skirt\nbore: 100 mm\nskirt_length: 0 mm\nclearance: 30 um\n", "skirt_length"),
            (
                "type: piston_skirt\nbore: 100 mm\nskirt_length: 40 mm\nclearance: 30 um\nskirt_arc: 200 deg\n",
                "skirt_arc",
            ),
            (
                "type: piston_skirt\nbore: 100 mm\nskirt_length: 40 mm\nclearance: 30 um\nskirt_exponent: 2\n",
                "skirt_exponent",
            ),
            ("type: piston_skirt\nbore: 100 mm\nskirt_length: 40 mm\nclearance: 30 um\noil: castor\n", "oil"),
        ] {
            let e = build_err(yaml);
            assert_eq!(e.param.as_deref(), Some(param), "{yaml}");
            assert!(e.valid.is_some());
        }
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(TYPE.example).unwrap();
        assert_eq!(spec.oil_ref(), Some("oil"));
    }

    #[test]
    fn schema_lists_the_parameters() {
        let schema = (TYPE.schema)(&mut schemars::SchemaGenerator::default());
        let text = serde_json::to_string(&schema).unwrap();
        assert!(text.contains("\"skirt_length\""), "{text}");
        assert!(text.contains("\"skirt_arc\""), "{text}");
        assert!(text.contains("\"clearance\""), "{text}");
    }

    // ---- fidelity mixed ------------------------------------------------------------------

    use crate::physics::kinematics::{mechanism_loads, SliderCrank, TwoMassRod};

    /// The MD13 skirt of 001 app. A (55 mm, 90 deg pads, pin 21 mm below the skirt top) with an
    /// ASSUMED barrel and ovality (001 fig 8.11 gives no numbers): a 15 um barrel with its crown
    /// at the pin's height (offset -6.5 mm from the skirt's middle), so that the pin force meets
    /// the film without a couple, and 0.2 mm ovality.
    fn md13_skirt(extra: &str) -> String {
        format!(
            "type: piston_skirt\nfidelity: mixed\nbore: 131.01 mm\nskirt_length: 55 mm\nskirt_arc: 90 deg\n\
             clearance: 20 um\nskirt_top_above_pin: 21 mm\nprofile: {{type: parabolic, crown_height: 15 um, \
             offset: -6.5 mm}}\novality: 0.2 mm\npiston_mass: 3557 g\npin_mass: 1515 g\n{extra}"
        )
    }

    /// One cycle's trace.
    struct Trace {
        angle: Vec<f64>,
        velocity: Vec<f64>,
        position: Vec<f64>,
        outputs: Vec<Vec<f64>>,
        names: Vec<String>,
        step_time: f64,
    }

    impl Trace {
        fn series(&self, name: &str) -> Vec<f64> {
            let i = self.names.iter().position(|n| n == name).unwrap_or_else(|| panic!("no output {name}"));
            self.outputs.iter().map(|o| o[i]).collect()
        }
        fn mean(&self, name: &str) -> f64 {
            let s = self.series(name);
            s.iter().sum::<f64>() / s.len() as f64
        }
    }

    use crate::blocks::ring_pack::tests::cylinder_pressure;

    /// `cycles` cycles of the MD13 crank (r = 79 mm, l = 267.5 mm, piston group 5.166 kg, rod
    /// 5.73 kg) at `rpm`, the con-rod's side thrust and gas force as inputs, stepping like the
    /// simulator; the last cycle's trace.
    fn simulate(yaml: &str, rpm: f64, cycles: usize, step_deg: f64, pressure_scale: f64) -> Trace {
        let mut block = build(yaml).unwrap();
        let crank = SliderCrank::new(0.079, 0.2675, 0.0).unwrap();
        let rod = TwoMassRod::new(5.73, 0.2675, 0.07796);
        let area = PI / 4.0 * 0.13101f64.powi(2);
        let omega = rpm * PI / 30.0;
        let names: Vec<String> = block.interface().outputs.iter().map(|p| p.name.clone()).collect();
        let mut x = vec![0.0; block.interface().states.len()];
        block.initial_states(&mut x);
        let steps = (720.0 / step_deg).round() as usize;
        let step_angle = 4.0 * PI / steps as f64;
        let step_time = step_angle / omega;
        let mut trace = Trace { angle: vec![], velocity: vec![], position: vec![], outputs: vec![], names, step_time };
        let n_out = block.interface().outputs.len();
        let offsets: Vec<usize> = (0..n_out).collect();
        let input_offsets = [0, 1, 2, 3, 4, 5];
        for cycle in 0..cycles {
            for step in 0..steps {
                let th = step as f64 * step_angle;
                let motion = crank.motion(th, omega, 0.0);
                let gas = (cylinder_pressure(&crank, th, pressure_scale) - 1e5) * area;
                let loads = mechanism_loads(&motion, 5.166, rod, -gas);
                let inputs =
                    [motion.piston_velocity, loads.side_thrust, f64::NAN, gas, motion.piston_acceleration, 0.0];
                let ctx = StepContext {
                    time: (cycle * steps + step) as f64 * step_time,
                    crank_angle: th,
                    cycle_angle: 4.0 * PI,
                    step_angle,
                    step_time,
                    cycle,
                    step,
                    operating_point: op(),
                };
                let mut values = vec![f64::NAN; n_out];
                let mut outputs = Outputs::new(&mut values, &offsets);
                block.compute(0, &ctx, &x, Inputs::new(&inputs, &input_offsets), &mut outputs).unwrap();
                block.end_step(&ctx, &mut x, Inputs::new(&inputs, &input_offsets)).unwrap();
                assert!(x.iter().all(|v| v.is_finite()), "state {x:?} at {th}");
                if cycle + 1 == cycles {
                    trace.angle.push(th.to_degrees());
                    trace.velocity.push(motion.piston_velocity);
                    trace.position.push(motion.piston_position);
                    trace.outputs.push(values);
                }
            }
        }
        assert!(block.take_warnings().is_empty());
        trace
    }

    fn from_dead_centre(a: f64) -> f64 {
        let r = a.rem_euclid(180.0);
        r.min(180.0 - r)
    }

    #[test]
    fn mixed_needs_its_geometry_and_checks_it() {
        let no_pin = "type: piston_skirt\nfidelity: mixed\nbore: 131 mm\nskirt_length: 55 mm\nclearance: 20 um\n";
        assert_eq!(build_err(no_pin).param.as_deref(), Some("skirt_top_above_pin"));
        // A skirt clearance the lands do not allow.
        let e = build_err(&md13_skirt("land_clearance: 15 um\n"));
        assert_eq!(e.param.as_deref(), Some("clearance"));
        assert!(e.message.contains("lands") && e.valid.as_deref().unwrap().contains("15 um"), "{e:?}");
        assert!(build(&md13_skirt("land_clearance: 160 um\n")).is_ok());
        for (extra, param) in [
            ("pin_offset: 20 mm\n", "pin_offset"),
            ("anti_thrust_arc: 190 deg\n", "anti_thrust_arc"),
            ("axial_intervals: 2\n", "axial_intervals"),
            ("piston_inertia: -1 kg.m2\n", "piston_inertia"),
        ] {
            assert_eq!(build_err(&md13_skirt(extra)).param.as_deref(), Some(param), "{extra}");
        }
        let bad_ovality = md13_skirt("").replace("ovality: 0.2 mm", "ovality: -1 um");
        assert_eq!(build_err(&bad_ovality).param.as_deref(), Some("ovality"));
        let table = md13_skirt("").replace(
            "profile: {type: parabolic, crown_height: 15 um, offset: -6.5 mm}",
            "profile: {type: table, points: [[0 mm, 10 um], [30 mm, 0 um], [20 mm, 5 um]]}",
        );
        assert_eq!(build_err(&table).param.as_deref(), Some("profile.points"));
        let b = build(&md13_skirt("")).unwrap();
        assert_eq!(b.interface().states.len(), 4);
        assert!(matches!(b.cost(), Cost::Micros(us) if us > 0.0));
        // The new fields round-trip and stay out of a duty-parameter spec's YAML.
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(&md13_skirt("")).unwrap();
        let printed = serde_yaml::to_string(&spec).unwrap();
        assert!(printed.contains("skirt_top_above_pin"), "{printed}");
        let plain: Box<dyn BlockSpec> = serde_yaml::from_str(TYPE.example).unwrap();
        assert!(!serde_yaml::to_string(&plain).unwrap().contains("piston_mass"));
    }

    /// Over a motored MD13 cycle: finite, the friction opposes the motion, the energy of the
    /// friction force on the piston path equals the friction power's integral, the piston
    /// crosses its clearance (thrust side changes) and tilts, the film is thinnest about firing
    /// TDC.
    #[test]
    fn mixed_cycle_energy_and_secondary_motion() {
        let t = simulate(&md13_skirt(""), 1200.0, 3, 1.0, 1.0);
        let force = t.series("friction_force");
        let power = t.series("friction_power");
        for k in 0..force.len() {
            assert!(t.outputs[k].iter().all(|v| v.is_finite()), "{} deg: {:?}", t.angle[k], t.outputs[k]);
            assert!(force[k] * t.velocity[k] <= 1e-9, "{} deg", t.angle[k]);
        }
        // Work of the friction force on the piston path, y = -piston_position (trapezoid in
        // position), against the time integral of the power.
        let n = force.len();
        let mut path_work = 0.0;
        for k in 0..n {
            let k1 = (k + 1) % n;
            let dy = -(t.position[k1] - t.position[k]);
            path_work -= 0.5 * (force[k] + force[k1]) * dy;
        }
        let power_work: f64 = power.iter().sum::<f64>() * t.step_time;
        assert!(((path_work - power_work) / power_work).abs() < 2e-3, "{path_work} vs {power_work}");
        let top = t.series("eccentricity_top");
        let bottom = t.series("eccentricity_bottom");
        let (lo, hi) = (top.iter().cloned().fold(f64::MAX, f64::min), top.iter().cloned().fold(f64::MIN, f64::max));
        assert!(lo < 0.0 && hi > 0.0, "the piston crosses its clearance: {lo} .. {hi}");
        assert!(top.iter().chain(&bottom).all(|e| e.abs() < 20e-6 + 15e-6 + 100e-6));
        let tilt = t.series("tilt");
        assert!(tilt.iter().any(|v| v.abs() > 1e-5), "the piston tilts");
        // Thinnest in the quarter cycle about firing TDC, where the gas side thrust peaks.
        let film = t.series("min_film");
        let k_min = (0..n).min_by(|&a, &b| film[a].total_cmp(&film[b])).unwrap();
        let from_firing_tdc = t.angle[k_min].min(720.0 - t.angle[k_min]);
        assert!(from_firing_tdc < 90.0, "thinnest at {} deg", t.angle[k_min]);
    }

    /// Fired-like loads (three times the motored pressure rise): the film is thinnest near
    /// firing TDC, and so is any asperity contact; friction rises with speed; the
    /// duty-parameter fidelity on the same loads is of the same order.
    #[test]
    fn mixed_trends_and_comparison_with_duty_parameter() {
        let fired = simulate(&md13_skirt(""), 1200.0, 3, 1.0, 3.0);
        let film = fired.series("min_film");
        let n = film.len();
        let k_min = (0..n).min_by(|&a, &b| film[a].total_cmp(&film[b])).unwrap();
        assert!(from_dead_centre(fired.angle[k_min]) < 45.0, "thinnest at {} deg", fired.angle[k_min]);
        let contact = fired.series("contact_force");
        let k_contact = (0..n).max_by(|&a, &b| contact[a].total_cmp(&contact[b])).unwrap();
        if contact[k_contact] > 0.0 {
            assert!(from_dead_centre(fired.angle[k_contact]) < 45.0, "contact at {} deg", fired.angle[k_contact]);
        }
        let slow = simulate(&md13_skirt(""), 800.0, 2, 2.0, 1.0).mean("friction_power");
        let fast = simulate(&md13_skirt(""), 2000.0, 2, 2.0, 1.0).mean("friction_power");
        assert!(fast > slow, "{fast} vs {slow}");
        let duty_yaml = "type: piston_skirt\nbore: 131.01 mm\nskirt_length: 55 mm\nclearance: 20 um\n";
        let duty = simulate(duty_yaml, 1200.0, 1, 1.0, 1.0).mean("friction_power");
        let mixed = simulate(&md13_skirt(""), 1200.0, 3, 1.0, 1.0).mean("friction_power");
        eprintln!("MD13 skirt 1200 rpm motored: duty_parameter {duty:.1} W, mixed {mixed:.1} W");
        assert!(mixed > 0.2 * duty && mixed < 5.0 * duty, "{mixed} vs {duty}");
    }
}
