//! Valve train block (`type: valve_train`): one cam lobe, its follower, the valve and its
//! spring. From the cam angle and speed it gives the cam-follower contact force, the Hertz
//! pressure, the film thickness, the friction at the contact and in the guides, and the torque
//! the camshaft supplies (to the camshaft's summing `cam_torque`).
//!
//! # Train
//!
//! `follower` is one of `flat_tappet` (direct-acting bucket), `roller` (direct-acting roller
//! tappet), `finger_follower` (end pivot), `rocker_arm` (centre pivot) or `pushrod_ohv` (tappet,
//! pushrod and rocker). The lift (`lift_table`, `lift_file` or `lift_polynomial`) is the lift at
//! the cam (`lift_at: follower`, default) or at the valve (`lift_at: valve`); the valve lift is
//! `rocker_ratio` times the lift at the cam (1 for direct-acting followers). Geometry, masses and
//! spring forces at the contact: [`crate::physics::cam`]. Finger followers and rocker arms touch
//! the cam with a roller (`roller_radius`), a curved slipper pad (`pad_radius`) or a flat pad;
//! an OHV tappet is flat unless `roller_radius` makes it a roller tappet. The lobe angle is
//! `cam_angle - lobe_phase`.
//!
//! The valve is held by the train over the whole revolution (zero lash: the cam carries the
//! spring preload on the base circle; the valve seat carries nothing). The gas force on the
//! valve head, `(cylinder_pressure - port_pressure) valve_head_area`, acts only while the valve
//! is open (lift above 1e-9 of the maximum lift, so that a lift sample at the exact start of
//! the lift counts as closed whichever way its angle rounds) and pushes it closed; leave
//! `cylinder_pressure` open for no gas force.
//!
//! # Contact
//!
//! - `contact: kinematic` (default): the follower follows the cam exactly. The axial force the
//!   cam must supply is `F = m a + ratio (F_spring + F_gas + F_guide) + F_bore` (004 eq 10's
//!   `F_V`, reduced to the tappet), with `a = s'' omega^2`; the normal force follows from the
//!   axial balance `F_N cos(alpha) + F_t sin(alpha) = F`, where the tangential force `F_t` (and
//!   the tappet bore friction through the side load) depend on `F_N`: solved by fixed-point
//!   iteration. A negative `F` means the spring cannot hold the follower on the cam at this speed:
//!   `contact_force` reports the (negative) required force, friction is zero, and a warning
//!   gives the speed and angle once.
//! - `contact: penalty`: the valve lift and velocity are states. The contact force is the
//!   penalty force of 000 eq 2 on the penetration of the follower into the cam (along the
//!   normal), the friction at sliding contacts the stick-slip law of 000 eq 3 with the
//!   lubricated coefficient below as its dynamic coefficient, and the train (reduced mass at the
//!   cam) obeys `m x'' = F_N cos(alpha) + F_t sin(alpha) - ratio (F_spring + F_gas + F_guide) -
//!   F_bore`. When the spring cannot hold it the follower leaves the cam (valve float) and
//!   `separation` shows the gap. The states are stiff (the contact stiffness): `end_step`
//!   replaces the simulator's step by an RK4 integration in sub-steps of at most
//!   `0.2 / omega_n` (a thirtieth of the contact's natural period, `omega_n^2 = k / m`), from
//!   the state the block saw at the start of the step, the cam turning at the step's speed.
//!
//! # Friction and torque
//!
//! Sliding contacts (flat faces and pads): the lubricated line contact of 002 eqs 16-23
//! ([`crate::physics::contact`]: Hertz, Moes film, Greenwood-Tripp asperities, boundary friction
//! `tau0 A_a + m P_a`, Eyring-limited viscous shear at the Roelands viscosity), opposing the
//! sliding of the cam on the follower. Rollers roll without slip; the cam's traction on the
//! roller balances the roller pin friction `mu_pin F_N r_pin` (a needle bearing: its constant
//! friction coefficient referred to the pin), which dissipates the pin power; 002 notes the
//! rolling friction is much lower than the sliding one.
//!
//! Valve guide (`valve_guide`) and tappet bore (`tappet_bore`): the Petroff shear of the oil
//! in the clearance, `mu pi D L v / c`, plus (bore only) a boundary term `mu_b |F_side|` from the
//! lateral force the cam puts on the tappet (the couple of the offset contact is neglected).
//!
//! `cam_torque` is the moment of the contact force about the cam centre (004 eq 10,
//! `T = e F_V + (R_b + h_V) F_f` for a flat tappet), `friction_power` the contact, pin, guide and
//! bore losses and `drag_torque = friction_power / cam_speed`, the friction part of the cam
//! torque, on the camshaft (a diagnostic: the camshaft block refers `cam_torque`, friction
//! included, to the crankshaft; do not also connect this to the crankshaft). Over a revolution
//! `mean(cam_torque cam_speed) = mean(friction_power)` plus the gas work on an exhaust valve.

use std::f64::consts::PI;
use std::sync::Arc;

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::{Deserialize, Serialize};

use crate::block::BlockType;
use crate::block::{
    require_non_negative, require_positive, require_range, show, Block, BlockError, BlockSpec, BlockWarning,
    BuildContext, BuildError, FrictionGroup, Inputs, Interface, Outputs, OwnPhase, Quantity, StepContext,
};
use crate::physics::cam::{
    spring_force, CamLift, CamProfile, ContactGeometry, FollowerFace, FollowerGeometry, PeriodicCubicSpline,
    PolynomialLift, ValveTrainMasses,
};
use crate::physics::contact::{
    penalty_contact_force, stick_slip_friction_coefficient, ContactLubricant, ContactVelocities, GreenwoodTripp,
    LineContactState, LubricatedLineContact,
};
use crate::physics::oil::Oil;
use crate::physics::piston_friction::regularised_sign;
use crate::physics::table::parse_xy_csv;
use crate::units::{Angle, Area, Dimension, Force, Length, Mass, Pressure, Ratio, Stiffness, Velocity};

/// The follower arrangement.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Follower {
    /// Direct-acting flat-faced tappet (bucket).
    FlatTappet,
    /// Direct-acting roller tappet (`roller_radius`, `pin_radius`).
    Roller,
    /// End-pivot finger follower (`rocker_ratio`; roller, curved pad or flat pad).
    FingerFollower,
    /// Centre-pivot rocker arm (`rocker_ratio`; roller, curved pad or flat pad).
    RockerArm,
    /// Pushrod train: tappet at the cam, pushrod, rocker (`rocker_ratio`; flat or roller tappet).
    PushrodOhv,
}

impl Follower {
    fn name(self) -> &'static str {
        match self {
            Follower::FlatTappet => "flat_tappet",
            Follower::Roller => "roller",
            Follower::FingerFollower => "finger_follower",
            Follower::RockerArm => "rocker_arm",
            Follower::PushrodOhv => "pushrod_ohv",
        }
    }

    fn direct_acting(self) -> bool {
        matches!(self, Follower::FlatTappet | Follower::Roller)
    }

    fn has_tappet(self) -> bool {
        matches!(self, Follower::FlatTappet | Follower::Roller | Follower::PushrodOhv)
    }
}

/// How the follower's contact with the cam is modelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum ContactModel {
    /// The follower follows the cam; losing contact is warned.
    #[default]
    Kinematic,
    /// Penalty contact with the valve position and velocity as states (000 eqs 2-3).
    Penalty,
}

/// Where the given lift is measured.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum LiftReference {
    /// Lift of the follower at the cam (the tappet for OHV).
    #[default]
    Follower,
    /// Lift of the valve; the lift at the cam is this over `rocker_ratio`.
    Valve,
}

fn default_angle_unit() -> String {
    "deg".to_string()
}

fn default_lift_unit() -> String {
    "mm".to_string()
}

/// A lift table in a CSV file: cam angle and lift over one revolution, the last row the first
/// one 360 deg later (same lift).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LiftFile {
    /// Path of the CSV file, relative to the model file (header line and `#` comments allowed).
    pub path: String,
    /// Unit of the angle column (`deg`, `rad`). Default deg.
    #[serde(default = "default_angle_unit")]
    pub angle_unit: String,
    /// Unit of the lift column (`mm`, `m`, `in`). Default mm.
    #[serde(default = "default_lift_unit")]
    pub lift_unit: String,
}

/// A 3-4-5 polynomial lift: rise, dwell at full lift, fall, centred on lobe angle 0.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PolynomialLiftSpec {
    /// Full lift.
    pub lift: Length,
    /// Cam angle of the rise.
    pub rise_angle: Angle,
    /// Cam angle of the dwell at full lift. Default 0.
    #[serde(default)]
    pub dwell_angle: Angle,
    /// Cam angle of the fall. Default: the rise angle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fall_angle: Option<Angle>,
}

fn default_guide_friction() -> Ratio {
    Ratio(0.1)
}

/// Valve stem in its guide: Petroff shear of the oil in the clearance.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ValveGuide {
    /// Stem diameter.
    pub stem_diameter: Length,
    /// Guide length.
    pub length: Length,
    /// Radial clearance of the stem in the guide.
    pub clearance: Length,
}

/// Tappet in its bore: Petroff shear plus boundary friction from the cam's side load.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TappetBore {
    /// Tappet diameter.
    pub diameter: Length,
    /// Length of the tappet's engagement in its bore.
    pub length: Length,
    /// Radial clearance of the tappet in the bore.
    pub clearance: Length,
    /// Boundary friction coefficient on the side load. Default 0.1 (lubricated steel on cast
    /// iron or aluminium in boundary contact).
    #[serde(default = "default_guide_friction")]
    pub friction_coefficient: Ratio,
}

fn default_exponent() -> Ratio {
    Ratio(1.0)
}
fn default_damping_ratio() -> Ratio {
    Ratio(0.1)
}
fn default_penetration_depth() -> Length {
    Length(10e-6)
}
fn default_static_friction() -> Ratio {
    Ratio(0.15)
}
fn default_stiction_velocity() -> Velocity {
    Velocity(0.1)
}
fn default_transition_velocity() -> Velocity {
    Velocity(1.0)
}

/// Parameters of the penalty contact (000 eqs 2-3).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PenaltySpec {
    /// Contact stiffness k of `F = k p^e`: the stiffness of the whole train (cam, follower,
    /// pushrod, rocker, valve stem) at the contact, N/m for the default exponent 1 (for another
    /// exponent give the SI coefficient, N/m^e, as a bare number).
    pub stiffness: Stiffness,
    /// Force exponent e. Default 1 (a linear train stiffness).
    #[serde(default = "default_exponent")]
    pub exponent: Ratio,
    /// Damping as a fraction of critical for the reduced mass on the contact stiffness: the
    /// maximum damping b_max of 000 eq 2 is `2 zeta sqrt(k m)`. Default 0.1.
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: Ratio,
    /// Penetration depth d over which the damping ramps in (000 eq 2). Default 10 um.
    #[serde(default = "default_penetration_depth")]
    pub penetration_depth: Length,
    /// Static friction coefficient mu_s of the stick-slip law (000 eq 3). Default 0.15.
    #[serde(default = "default_static_friction")]
    pub static_friction_coefficient: Ratio,
    /// Stiction transition velocity v_s (000 eq 3). Default 0.1 m/s (the ADAMS default).
    #[serde(default = "default_stiction_velocity")]
    pub stiction_velocity: Velocity,
    /// Friction transition velocity v_tr (000 eq 3), above which the lubricated coefficient
    /// applies. Default 1 m/s (the ADAMS default).
    #[serde(default = "default_transition_velocity")]
    pub transition_velocity: Velocity,
}

/// Reduced modulus of steel on steel with 002 table 3 (camshaft, E = 200 GPa, nu = 0.285):
/// `E' = E / (1 - nu^2)`.
fn default_reduced_modulus() -> Pressure {
    Pressure(200e9 / (1.0 - 0.285 * 0.285))
}
/// Composite roughness of 002 table 3 (camshaft): `sigma = sqrt((sigma beta eta)(sigma/beta)/eta)`
/// with 0.025, 0.0009 and eta = 1.04e9 1/m2: 0.147 um.
fn default_roughness() -> Length {
    let (sbe, sob) = GreenwoodTripp::CAMSHAFT_002;
    Length((sbe * sob / 1.04e9).sqrt())
}
fn default_sigma_beta_eta() -> Ratio {
    Ratio(GreenwoodTripp::CAMSHAFT_002.0)
}
fn default_sigma_over_beta() -> Ratio {
    Ratio(GreenwoodTripp::CAMSHAFT_002.1)
}
fn default_boundary_coefficient() -> Ratio {
    Ratio(0.17)
}
fn default_eyring_stress() -> Pressure {
    Pressure(2.5e6)
}
fn default_limiting_shear_slope() -> Ratio {
    Ratio(0.08)
}
fn default_port_pressure() -> Pressure {
    Pressure(101_325.0)
}
/// Needle roller bearing with cage: constant friction coefficient 0.0025 referred to the bore
/// (SKF rolling bearings catalogue, friction estimate).
fn default_pin_friction() -> Ratio {
    Ratio(0.0025)
}
fn default_regularisation_velocity() -> Velocity {
    Velocity(1e-3)
}
fn default_oil() -> String {
    "oil".to_string()
}

/// One cam lobe with its follower, valve and spring.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ValveTrainSpec {
    /// Follower arrangement: flat_tappet, roller, finger_follower, rocker_arm or pushrod_ohv.
    pub follower: Follower,
    /// `kinematic` (default: the follower follows the cam) or `penalty` (penalty contact, the
    /// valve's motion as states: valve float).
    #[serde(default)]
    pub contact: ContactModel,
    /// Lift table inline: `[cam angle, lift]` rows over one revolution, the last row the first
    /// one 360 deg later with the same lift (`[[0 deg, 0 mm], ..., [360 deg, 0 mm]]`). One of
    /// lift_table, lift_file, lift_polynomial.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lift_table: Option<Vec<(Angle, Length)>>,
    /// Lift table in a CSV file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lift_file: Option<LiftFile>,
    /// 3-4-5 polynomial lift.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lift_polynomial: Option<PolynomialLiftSpec>,
    /// Whether the lift is the follower's at the cam (default) or the valve's.
    #[serde(default)]
    pub lift_at: LiftReference,
    /// Cam angle of the lobe's angle 0 (the middle of a polynomial lift). Default 0.
    #[serde(default)]
    pub lobe_phase: Angle,
    /// Direction of the follower axis (from the cam centre towards the follower) in the engine
    /// frame, counterclockwise from vertical seen from the front; places `cam_load`. Default 0.
    #[serde(default)]
    pub follower_axis_angle: Angle,
    /// Base circle radius of the cam.
    pub base_circle_radius: Length,
    /// Axial length of the cam-follower line contact (lobe or roller width, the smaller).
    pub contact_width: Length,
    /// Roller radius (roller; finger_follower, rocker_arm or pushrod_ohv with a roller).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub roller_radius: Option<Length>,
    /// Radius of the roller's pin (needle bearing bore); required with a roller.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pin_radius: Option<Length>,
    /// Friction coefficient of the roller bearing referred to the pin. Default 0.0025 (needle
    /// bearing with cage).
    #[serde(default = "default_pin_friction")]
    pub pin_friction_coefficient: Ratio,
    /// Radius of a curved slipper pad (finger_follower, rocker_arm, pushrod_ohv crowned tappet);
    /// none: a flat face.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pad_radius: Option<Length>,
    /// Valve lift per lift at the cam (finger_follower, rocker_arm, pushrod_ohv).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rocker_ratio: Option<Ratio>,
    /// Valve mass.
    pub valve_mass: Mass,
    /// Spring retainer and keepers. Default 0.
    #[serde(default)]
    pub retainer_mass: Mass,
    /// Valve spring mass (a third moves with the valve). Default 0.
    #[serde(default)]
    pub spring_mass: Mass,
    /// Follower mass: the tappet, or for a finger follower or rocker arm its moment of inertia
    /// about the pivot over the square of the cam-side arm. Default 0.
    #[serde(default)]
    pub follower_mass: Mass,
    /// Pushrod mass (pushrod_ohv). Default 0.
    #[serde(default)]
    pub pushrod_mass: Mass,
    /// Rocker of a pushrod train: moment of inertia about its shaft over the square of the
    /// pushrod-side arm (pushrod_ohv). Default 0.
    #[serde(default)]
    pub rocker_mass: Mass,
    /// Spring force with the valve closed (installed load).
    pub spring_preload: Force,
    /// Spring rate.
    pub spring_stiffness: Stiffness,
    /// Reduced modulus E' = 2/((1-nu1^2)/E1 + (1-nu2^2)/E2) of cam and follower. Default
    /// 217.7 GPa (steel on steel, 002 table 3).
    #[serde(default = "default_reduced_modulus")]
    pub reduced_modulus: Pressure,
    /// Composite RMS roughness sigma of cam and follower. Default 0.147 um (002 table 3).
    #[serde(default = "default_roughness")]
    pub roughness: Length,
    /// Greenwood-Tripp sigma beta eta. Default 0.025 (002 table 3, camshaft).
    #[serde(default = "default_sigma_beta_eta")]
    pub asperity_sigma_beta_eta: Ratio,
    /// Greenwood-Tripp sigma/beta. Default 0.0009 (002 table 3, camshaft).
    #[serde(default = "default_sigma_over_beta")]
    pub asperity_sigma_over_beta: Ratio,
    /// Boundary friction coefficient m of `F_b = tau0 A_a + m P_a` (002 eq 17). Default 0.17.
    #[serde(default = "default_boundary_coefficient")]
    pub boundary_friction_coefficient: Ratio,
    /// Eyring stress tau0 of the oil (002: 2.5 MPa). Default 2.5 MPa.
    #[serde(default = "default_eyring_stress")]
    pub eyring_stress: Pressure,
    /// Slope kappa of the limiting shear stress with pressure (002 eq 22). Default 0.08.
    #[serde(default = "default_limiting_shear_slope")]
    pub limiting_shear_slope: Ratio,
    /// Valve head area the cylinder pressure acts on (exhaust valve gas force); none: no gas force.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub valve_head_area: Option<Area>,
    /// Port pressure behind the valve head. Default 1 atm.
    #[serde(default = "default_port_pressure")]
    pub port_pressure: Pressure,
    /// Valve guide friction (Petroff shear); none: no guide friction.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub valve_guide: Option<ValveGuide>,
    /// Tappet bore friction (flat_tappet, roller, pushrod_ohv); none: no bore friction.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tappet_bore: Option<TappetBore>,
    /// Penalty contact parameters; required with `contact: penalty`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub penalty: Option<PenaltySpec>,
    /// Velocity scale of the regularised sign of friction forces that do not vanish with the
    /// sliding speed (a numerical parameter). Default 1 mm/s.
    #[serde(default = "default_regularisation_velocity")]
    pub regularisation_velocity: Velocity,
    /// Name of the `oil` block lubricating the train.
    #[serde(default = "default_oil")]
    pub oil: String,
}

crate::ports! {
    inputs {
        cam_angle: input(Quantity::Angle, "cam angle (camshaft `cam_angle`)"),
        cam_speed: input(Quantity::AngularVelocity, "camshaft angular velocity (camshaft `cam_speed`)"),
        oil_temperature: optional(Quantity::Temperature, f64::NAN, "oil temperature at the contact; open = the operating point's oil temperature"),
        cylinder_pressure: optional(Quantity::Pressure, f64::NAN, "cylinder pressure on the valve head (with valve_head_area); open = no gas force"),
    }
    outputs {
        contact_force: output(Quantity::Force, "normal force of the cam on the follower (kinematic: negative where the follower would lift off)"),
        hertz_pressure: diagnostic(Quantity::Pressure, "maximum Hertz pressure of the cam-follower contact"),
        film_thickness: diagnostic(Quantity::Length, "Moes central film thickness of the cam-follower contact (NaN without load)"),
        friction_force: output(Quantity::Force, "magnitude of the tangential force at the cam contact (friction, or a roller's traction)"),
        cam_torque: output(Quantity::Torque, "torque the camshaft supplies to this train, in the direction of rotation (to the camshaft's cam_torque)"),
        friction_power: friction_power("contact friction (or roller pin friction) + valve guide + tappet bore losses"),
        drag_torque: diagnostic(Quantity::Torque, "friction_power / cam_speed on the camshaft (part of cam_torque: do not connect to the crankshaft)"),
        valve_lift: output(Quantity::Length, "valve lift"),
        separation: diagnostic(Quantity::Length, "gap between cam and follower along the follower axis (penalty: valve float; 0 in contact)"),
        film_ratio: diagnostic(Quantity::Dimensionless, "film thickness over composite roughness"),
        sliding_velocity: diagnostic(Quantity::Velocity, "sliding velocity of the cam surface on the follower at the contact"),
        entrainment_velocity: diagnostic(Quantity::Velocity, "mean velocity of the two surfaces relative to the contact point"),
        cam_load: output(Quantity::ForceVector, "force the follower exerts on the cam (normal and tangential), engine frame: load for camshaft bearings"),
    }
}

/// Catalogue entry.
pub const TYPE: BlockType = BlockType {
    tag: "valve_train",
    summary: "Cam lobe, follower, valve and spring: contact force, Hertz pressure, EHL film, friction, cam torque",
    sources: "Hertz, Moes film, Eyring/Roelands viscous + boundary friction (002 eqs 14-23); cam torque, \
              boundary/viscous cam friction (004 eqs 10-15); penalty contact, stick-slip (000 eqs 2-3)",
    fidelities: &[],
    default_group: Some(FrictionGroup::Valvetrain),
    ports: PORTS,
    example: "type: valve_train\nfollower: flat_tappet\n\
              lift_polynomial: {lift: 6 mm, rise_angle: 75 deg}\n\
              base_circle_radius: 18 mm\ncontact_width: 12 mm\n\
              valve_mass: 45 g\nfollower_mass: 40 g\n\
              spring_preload: 250 N\nspring_stiffness: 30 N/mm\n",
    schema,
    roles: crate::block::Roles::PLAIN,
};

fn schema(g: &mut SchemaGenerator) -> Schema {
    <ValveTrainSpec as JsonSchema>::json_schema(g)
}

/// SI scale of a unit of `dimension` named `unit`, or an error on `param`.
fn unit_scale(param: &str, unit: &str, dimension: Dimension) -> Result<f64, BuildError> {
    dimension.units().iter().find(|u| u.0 == unit.trim() && !u.0.is_empty()).map(|u| u.1).ok_or_else(|| {
        BuildError::param(param, format!("`{unit}` is not a unit of {dimension}"))
            .valid(crate::units::unit_list(dimension))
    })
}

/// Built valve guide: Petroff shear coefficient `pi D L / c` (force = mu * this * v).
#[derive(Clone, Copy, Debug)]
struct Guide {
    petroff_area_over_clearance: f64,
    boundary_coefficient: f64,
}

impl Guide {
    fn build(param: &str, diameter: f64, length: f64, clearance: f64, boundary: f64) -> Result<Self, BuildError> {
        let d = require_positive(&format!("{param}.diameter"), diameter)?;
        let l = require_positive(&format!("{param}.length"), length)?;
        let c = require_positive(&format!("{param}.clearance"), clearance)?;
        if c >= 0.05 * d {
            return Err(BuildError::param(
                &format!("{param}.clearance"),
                format!("a radial clearance of {} m is not small against a diameter of {} m", show(c), show(d)),
            )
            .valid("a clearance below 5 % of the diameter (guides run at about 0.5 %)"));
        }
        Ok(Guide {
            petroff_area_over_clearance: PI * d * l / c,
            boundary_coefficient: require_non_negative(&format!("{param}.friction_coefficient"), boundary)?,
        })
    }

    /// Force (N) opposing `velocity`: Petroff shear plus boundary friction on `side_load`.
    fn force(&self, viscosity: f64, velocity: f64, side_load: f64, regularisation: f64) -> f64 {
        viscosity * self.petroff_area_over_clearance * velocity
            + self.boundary_coefficient * side_load.abs() * regularised_sign(velocity, regularisation)
    }
}

/// Built penalty contact.
#[derive(Clone, Copy, Debug)]
struct Penalty {
    stiffness: f64,
    exponent: f64,
    max_damping: f64,
    penetration_depth: f64,
    static_coefficient: f64,
    stiction_velocity: f64,
    transition_velocity: f64,
    /// Largest RK4 sub-step, s.
    max_substep: f64,
}

impl Penalty {
    /// Penetration (m) at which the penalty force is `force`.
    fn static_penetration(&self, force: f64) -> f64 {
        if force > 0.0 {
            (force / self.stiffness).powf(1.0 / self.exponent)
        } else {
            0.0
        }
    }
}

/// Most penalty sub-steps in one simulator step (a guard against a step of unbounded length).
const MAX_SUBSTEPS: f64 = 1e5;

/// Roller bearing of a roller follower.
#[derive(Clone, Copy, Debug)]
struct RollerPin {
    /// `mu_pin r_pin / r_roller`: traction per normal force.
    traction_coefficient: f64,
}

/// Gas force on the valve head.
#[derive(Clone, Copy, Debug)]
struct GasForce {
    area: f64,
    port_pressure: f64,
}

impl ValveTrainSpec {
    fn face(&self) -> Result<FollowerFace, BuildError> {
        let roller = self.roller_radius.map(|r| require_positive("roller_radius", r.si())).transpose()?;
        let pad = self.pad_radius.map(|r| require_positive("pad_radius", r.si())).transpose()?;
        let name = self.follower.name();
        let face = match (self.follower, roller, pad) {
            (_, Some(_), Some(_)) => {
                return Err(BuildError::param("pad_radius", "a follower has a roller or a pad, not both")
                    .valid("roller_radius for a roller, pad_radius for a curved slipper pad"))
            }
            (Follower::FlatTappet, Some(_), _) | (Follower::FlatTappet, _, Some(_)) => {
                return Err(BuildError::param(
                    if roller.is_some() { "roller_radius" } else { "pad_radius" },
                    "a flat_tappet has a flat face",
                )
                .valid("follower: roller for a roller tappet, or remove the radius"))
            }
            (Follower::Roller, None, _) => {
                return Err(BuildError::param("roller_radius", "a roller follower needs its roller radius")
                    .valid("the roller radius, e.g. 9 mm"))
            }
            (_, Some(r), None) => FollowerFace::Roller(r),
            (_, None, Some(r)) => FollowerFace::Pad(r),
            (_, None, None) => FollowerFace::Flat,
        };
        if matches!(face, FollowerFace::Roller(_)) != self.pin_radius.is_some() {
            return Err(if self.pin_radius.is_some() {
                BuildError::param("pin_radius", format!("this {name} has no roller")).valid("remove pin_radius")
            } else {
                BuildError::param("pin_radius", "a roller needs the radius of its pin (the roller bearing's bore)")
                    .valid("the pin radius, e.g. 4 mm")
            });
        }
        Ok(face)
    }

    fn ratio(&self) -> Result<f64, BuildError> {
        match (self.follower.direct_acting(), self.rocker_ratio) {
            (true, None) => Ok(1.0),
            (true, Some(_)) => Err(BuildError::param(
                "rocker_ratio",
                format!("a {} is direct acting: the valve moves with the follower", self.follower.name()),
            )
            .valid("remove rocker_ratio, or choose finger_follower, rocker_arm or pushrod_ohv")),
            (false, None) => Err(BuildError::param(
                "rocker_ratio",
                format!("a {} needs its rocker ratio (valve lift per lift at the cam)", self.follower.name()),
            )
            .valid("a ratio, e.g. 1.5")),
            (false, Some(r)) => {
                let r = require_positive("rocker_ratio", r.si())?;
                if r > 10.0 {
                    return Err(BuildError::param("rocker_ratio", format!("{} is not a rocker ratio", show(r)))
                        .valid("a ratio in (0, 10]; engines run 1 to 2"));
                }
                Ok(r)
            }
        }
    }

    fn profile(&self, ctx: &BuildContext<'_>, ratio: f64) -> Result<CamProfile, BuildError> {
        let given = [self.lift_table.is_some(), self.lift_file.is_some(), self.lift_polynomial.is_some()];
        if given.iter().filter(|g| **g).count() != 1 {
            return Err(BuildError::param("lift_table", "give the lift exactly once")
                .valid("one of lift_table, lift_file, lift_polynomial"));
        }
        // Lift at the cam per lift given.
        let scale = match self.lift_at {
            LiftReference::Follower => 1.0,
            LiftReference::Valve => 1.0 / ratio,
        };
        let from_rows = |param: &str, angles: Vec<f64>, lifts: Vec<f64>| -> Result<CamProfile, BuildError> {
            let lifts: Vec<f64> = lifts.iter().map(|l| l * scale).collect();
            let (lo, hi) = lifts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &l| (a.min(l), b.max(l)));
            let tolerance = (1e-3 * (hi - lo)).max(1e-7);
            PeriodicCubicSpline::closed_revolution(&angles, &lifts, tolerance).map(CamProfile::Table).map_err(|e| {
                BuildError::param(param, e)
                    .valid("rows of cam angle and lift over one revolution, the last the first + 360 deg")
            })
        };
        if let Some(rows) = &self.lift_table {
            return from_rows(
                "lift_table",
                rows.iter().map(|r| r.0.si()).collect(),
                rows.iter().map(|r| r.1.si()).collect(),
            );
        }
        if let Some(file) = &self.lift_file {
            let angle_scale = unit_scale("lift_file.angle_unit", &file.angle_unit, Dimension::Angle)?;
            let lift_scale = unit_scale("lift_file.lift_unit", &file.lift_unit, Dimension::Length)?;
            let text = (ctx.read_data)(&file.path)
                .map_err(|e| BuildError::param("lift_file.path", format!("cannot read `{}`: {e}", file.path)))?;
            let (angles, lifts) = parse_xy_csv(&text)
                .map_err(|e| BuildError::param("lift_file.path", format!("`{}`: {e}", file.path)))?;
            return from_rows(
                "lift_file.path",
                angles.iter().map(|a| a * angle_scale).collect(),
                lifts.iter().map(|l| l * lift_scale).collect(),
            );
        }
        let p = self.lift_polynomial.as_ref().expect("one lift given");
        let rise = p.rise_angle.si();
        PolynomialLift::new(p.lift.si() * scale, rise, p.dwell_angle.si(), p.fall_angle.map_or(rise, |a| a.si()))
            .map(CamProfile::Polynomial)
            .map_err(|e| {
                BuildError::param("lift_polynomial", e).valid("lift > 0, rise and fall > 0, all within 360 deg")
            })
    }
}

#[typetag::serde(name = "valve_train")]
impl BlockSpec for ValveTrainSpec {
    fn build(&self, ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        let face = self.face()?;
        let ratio = self.ratio()?;
        let base_radius = require_positive("base_circle_radius", self.base_circle_radius.si())?;
        let width = require_positive("contact_width", self.contact_width.si())?;
        let profile = self.profile(ctx, ratio)?;
        let geometry = FollowerGeometry { base_radius, face };
        for phi in profile.check_angles(8) {
            if let Err(e) = geometry.contact(profile.eval(phi)) {
                let param = match face {
                    FollowerFace::Roller(_) => "roller_radius",
                    FollowerFace::Pad(_) => "pad_radius",
                    FollowerFace::Flat => "base_circle_radius",
                };
                return Err(BuildError::param(param, format!("at lobe angle {:.2} deg: {e}", phi.to_degrees()))
                    .valid("a larger base circle, a gentler lift (longer rise and fall) or a smaller roller/pad"));
            }
        }
        let (min_lift, max_lift) = profile.lift_range();
        if base_radius + min_lift <= 0.0 {
            return Err(BuildError::param("base_circle_radius", "the lift goes below the cam centre")
                .valid("lifts measured from the base circle"));
        }
        let roller = match face {
            FollowerFace::Roller(r) => {
                let pin = require_positive("pin_radius", self.pin_radius.expect("checked").si())?;
                if pin >= r {
                    return Err(BuildError::param("pin_radius", "the pin must be smaller than the roller")
                        .valid(format!("a radius below {} m", show(r))));
                }
                let mu = require_non_negative("pin_friction_coefficient", self.pin_friction_coefficient.si())?;
                Some(RollerPin { traction_coefficient: mu * pin / r })
            }
            _ => None,
        };
        for (param, mass) in [
            ("retainer_mass", self.retainer_mass),
            ("spring_mass", self.spring_mass),
            ("follower_mass", self.follower_mass),
            ("pushrod_mass", self.pushrod_mass),
            ("rocker_mass", self.rocker_mass),
        ] {
            require_non_negative(param, mass.si())?;
        }
        if self.follower != Follower::PushrodOhv {
            for (param, mass) in [("pushrod_mass", self.pushrod_mass), ("rocker_mass", self.rocker_mass)] {
                if mass.si() != 0.0 {
                    return Err(BuildError::param(
                        param,
                        format!("a {} has no pushrod or rocker", self.follower.name()),
                    )
                    .valid("remove it, or give the follower's reduced mass as follower_mass"));
                }
            }
        }
        let masses = ValveTrainMasses {
            valve: require_positive("valve_mass", self.valve_mass.si())?,
            retainer: self.retainer_mass.si(),
            spring: self.spring_mass.si(),
            follower: self.follower_mass.si(),
            pushrod: self.pushrod_mass.si(),
            rocker: self.rocker_mass.si(),
        };
        let mass_at_cam = masses.at_cam(ratio);
        let preload = require_non_negative("spring_preload", self.spring_preload.si())?;
        let spring_rate = require_non_negative("spring_stiffness", self.spring_stiffness.si())?;
        let reduced_modulus = require_positive("reduced_modulus", self.reduced_modulus.si())?;
        let contact = LubricatedLineContact {
            width,
            reduced_modulus,
            roughness: require_positive("roughness", self.roughness.si())?,
            asperities: GreenwoodTripp::new(
                require_positive("asperity_sigma_beta_eta", self.asperity_sigma_beta_eta.si())?,
                require_positive("asperity_sigma_over_beta", self.asperity_sigma_over_beta.si())?,
            ),
            eyring_stress: require_positive("eyring_stress", self.eyring_stress.si())?,
            boundary_coefficient: require_non_negative(
                "boundary_friction_coefficient",
                self.boundary_friction_coefficient.si(),
            )?,
            limiting_shear_slope: require_non_negative("limiting_shear_slope", self.limiting_shear_slope.si())?,
        };
        let port_pressure = require_non_negative("port_pressure", self.port_pressure.si())?;
        let gas = self
            .valve_head_area
            .map(|a| require_positive("valve_head_area", a.si()).map(|area| GasForce { area, port_pressure }))
            .transpose()?;
        let valve_guide = self
            .valve_guide
            .as_ref()
            .map(|g| Guide::build("valve_guide", g.stem_diameter.si(), g.length.si(), g.clearance.si(), 0.0))
            .transpose()?;
        let tappet_bore = match &self.tappet_bore {
            Some(_) if !self.follower.has_tappet() => {
                return Err(BuildError::param("tappet_bore", format!("a {} has no tappet", self.follower.name()))
                    .valid("remove tappet_bore"));
            }
            Some(b) => Some(Guide::build(
                "tappet_bore",
                b.diameter.si(),
                b.length.si(),
                b.clearance.si(),
                b.friction_coefficient.si(),
            )?),
            None => None,
        };
        let regularisation = require_positive("regularisation_velocity", self.regularisation_velocity.si())?;
        let penalty = match (self.contact, &self.penalty) {
            (ContactModel::Kinematic, Some(_)) => {
                return Err(BuildError::param("penalty", "penalty parameters without `contact: penalty`")
                    .valid("contact: penalty, or remove penalty"))
            }
            (ContactModel::Kinematic, None) => None,
            (ContactModel::Penalty, None) => {
                return Err(BuildError::param("penalty", "`contact: penalty` needs the penalty parameters")
                    .valid("penalty: {stiffness: 20 kN/mm}"))
            }
            (ContactModel::Penalty, Some(p)) => {
                let stiffness = require_positive("penalty.stiffness", p.stiffness.si())?;
                let exponent = require_range("penalty.exponent", p.exponent.si(), 1.0, 3.0)?;
                let zeta = require_non_negative("penalty.damping_ratio", p.damping_ratio.si())?;
                let depth = require_positive("penalty.penetration_depth", p.penetration_depth.si())?;
                let stiction = require_positive("penalty.stiction_velocity", p.stiction_velocity.si())?;
                let transition = require_positive("penalty.transition_velocity", p.transition_velocity.si())?;
                if transition <= stiction {
                    return Err(BuildError::param("penalty.transition_velocity", "must exceed the stiction velocity")
                        .valid(format!("a velocity above {} m/s", show(stiction))));
                }
                if mass_at_cam <= 0.0 {
                    return Err(
                        BuildError::param("valve_mass", "the penalty contact needs a moving mass").valid("masses > 0")
                    );
                }
                // Linear stiffness at a generous upper force: the spring at full lift, four times.
                let force = 4.0 * ratio * spring_force(preload, spring_rate, ratio * max_lift) + 1.0;
                let stiffness_at_force = exponent * stiffness * (force / stiffness).powf((exponent - 1.0) / exponent);
                let natural_frequency = (stiffness_at_force / mass_at_cam).sqrt();
                Some(Penalty {
                    stiffness,
                    exponent,
                    max_damping: 2.0 * zeta * (stiffness_at_force * mass_at_cam).sqrt(),
                    penetration_depth: depth,
                    static_coefficient: require_non_negative(
                        "penalty.static_friction_coefficient",
                        p.static_friction_coefficient.si(),
                    )?,
                    stiction_velocity: stiction,
                    transition_velocity: transition,
                    max_substep: 0.2 / natural_frequency,
                })
            }
        };
        let oil = ctx.oil("oil", &self.oil)?;
        let mut interface = Interface::from_table_named(&PORTS, |_| 0).single_section();
        if penalty.is_some() {
            interface = interface.state("valve_lift", Quantity::Length).state("valve_velocity", Quantity::Velocity);
        }
        let out = |name: &str| interface.output_named(name);
        let outputs = OutputIndices {
            contact_force: out("contact_force"),
            hertz_pressure: out("hertz_pressure"),
            film_thickness: out("film_thickness"),
            friction_force: out("friction_force"),
            cam_torque: out("cam_torque"),
            friction_power: out("friction_power"),
            drag_torque: out("drag_torque"),
            valve_lift: out("valve_lift"),
            separation: out("separation"),
            film_ratio: out("film_ratio"),
            sliding_velocity: out("sliding_velocity"),
            entrainment_velocity: out("entrainment_velocity"),
            cam_load: out("cam_load"),
        };
        let lubricant = contact.lubricant(f64::NAN, oil.pressure_viscosity);
        Ok(Box::new(ValveTrain {
            profile,
            geometry,
            ratio,
            lobe_phase: self.lobe_phase.si(),
            open_lift: OPEN_LIFT_FRACTION * ratio * max_lift,
            follower_axis: self.follower_axis_angle.si().sin_cos(),
            mass_at_cam,
            preload,
            spring_rate,
            contact,
            oil,
            roller,
            gas,
            valve_guide,
            tappet_bore,
            penalty,
            regularisation,
            in_cam_angle: interface.input_named("cam_angle"),
            in_cam_speed: interface.input_named("cam_speed"),
            in_oil_temperature: interface.input_named("oil_temperature"),
            in_cylinder_pressure: interface.input_named("cylinder_pressure"),
            out: outputs,
            interface,
            warned_contact_loss: false,
            warned_float: false,
            warnings: Vec::new(),
            step_starts: [(f64::NAN, [0.0; 2]); 2],
            initialised: false,
            lubricant: (f64::NAN, lubricant),
        }))
    }

    fn oil_ref(&self) -> Option<&str> {
        Some(&self.oil)
    }
}

/// Fraction of the maximum valve lift below which the valve counts as closed. A lift sampled at
/// the exact start or end of the lift (a grid point) is zero or a rounding residue of it (a 3-4-5
/// polynomial 1e-16 rad into its rise lifts 1e-47 m): the threshold keeps that sample closed
/// whichever way the lobe angle rounds, so that trains at different lobe phases, whose angles
/// round differently, give the same gas force (master/slave phasing), while it moves the opening
/// of a 3-4-5 lift by 5e-4 of its rise (a few hundredths of a degree of cam angle).
const OPEN_LIFT_FRACTION: f64 = 1e-9;

/// Output indices, looked up once at build.
#[derive(Clone, Copy, Debug)]
struct OutputIndices {
    contact_force: usize,
    hertz_pressure: usize,
    film_thickness: usize,
    friction_force: usize,
    cam_torque: usize,
    friction_power: usize,
    drag_torque: usize,
    valve_lift: usize,
    separation: usize,
    film_ratio: usize,
    sliding_velocity: usize,
    entrainment_velocity: usize,
    cam_load: usize,
}

/// The inputs of one evaluation.
#[derive(Clone, Copy, Debug)]
struct Operating {
    cam_angle: f64,
    cam_speed: f64,
    oil_temperature: f64,
    cylinder_pressure: f64,
}

/// Tangential force at the contact for a normal force.
#[derive(Clone, Copy, Debug)]
struct Tangential {
    /// Tangential force of the cam on the follower along the contact tangent, N.
    force: f64,
    /// Power dissipated at the contact (sliding) or in the roller pin, W.
    dissipation: f64,
    /// Lubricated contact state (Hertz, film).
    state: LineContactState,
}

/// Everything one evaluation gives.
#[derive(Clone, Copy, Debug)]
struct Evaluation {
    contact_force: f64,
    /// Force of the cam on the follower in the follower frame (y along the follower axis), N.
    cam_force: [f64; 2],
    tangential: Tangential,
    cam_torque: f64,
    friction_power: f64,
    valve_lift: f64,
    separation: f64,
    velocities: ContactVelocities,
    /// Valve velocity and acceleration (penalty derivatives), m/s and m/s2.
    valve_velocity: f64,
    valve_acceleration: f64,
    lobe_angle: f64,
}

/// The built valve train.
struct ValveTrain {
    interface: Interface,
    profile: CamProfile,
    geometry: FollowerGeometry,
    ratio: f64,
    lobe_phase: f64,
    /// Valve lift (m) above which the valve is open (the gas force acts): 1e-9 of the maximum.
    open_lift: f64,
    /// `(sin, cos)` of the follower axis angle.
    follower_axis: (f64, f64),
    mass_at_cam: f64,
    preload: f64,
    spring_rate: f64,
    contact: LubricatedLineContact,
    oil: Arc<Oil>,
    roller: Option<RollerPin>,
    gas: Option<GasForce>,
    valve_guide: Option<Guide>,
    tappet_bore: Option<Guide>,
    penalty: Option<Penalty>,
    regularisation: f64,
    in_cam_angle: usize,
    in_cam_speed: usize,
    in_oil_temperature: usize,
    in_cylinder_pressure: usize,
    out: OutputIndices,
    warned_contact_loss: bool,
    warned_float: bool,
    warnings: Vec<BlockWarning>,
    /// `(time, state)` of the last two evaluations, to find the state at the start of a step.
    step_starts: [(f64, [f64; 2]); 2],
    initialised: bool,
    /// The oil's contact constants at the oil temperature (K) of the last step.
    lubricant: (f64, ContactLubricant),
}

impl ValveTrain {
    /// The operating inputs of a step; keeps the oil's contact constants at its temperature.
    fn operating(&mut self, ctx: &StepContext, inputs: Inputs<'_>) -> Operating {
        let op = Operating {
            cam_angle: inputs.get(self.in_cam_angle),
            cam_speed: inputs.get(self.in_cam_speed),
            oil_temperature: inputs.get_or(self.in_oil_temperature, ctx.operating_point.oil_temperature),
            cylinder_pressure: inputs.get(self.in_cylinder_pressure),
        };
        if op.oil_temperature.to_bits() != self.lubricant.0.to_bits() {
            let viscosity = self.oil.viscosity(op.oil_temperature);
            self.lubricant = (op.oil_temperature, self.contact.lubricant(viscosity, self.oil.pressure_viscosity));
        }
        op
    }

    /// The oil's contact constants (viscosity, Moes material group, Roelands index) at
    /// `temperature` (K): the kept ones when the temperature is the last step's.
    fn lubricant_at(&self, temperature: f64) -> ContactLubricant {
        if temperature.to_bits() == self.lubricant.0.to_bits() {
            self.lubricant.1
        } else {
            self.contact.lubricant(self.oil.viscosity(temperature), self.oil.pressure_viscosity)
        }
    }

    fn geometry_at(&self, phi: f64) -> Result<(CamLift, ContactGeometry), BlockError> {
        let lift = self.profile.eval(phi);
        let g = self
            .geometry
            .contact(lift)
            .map_err(|e| BlockError::new(format!("at lobe angle {:.3} deg: {e}", phi.to_degrees())))?;
        Ok((lift, g))
    }

    /// Tangential force for the normal force `normal`; `translation` is the tangential velocity
    /// of the translating follower (m/s). A roller's traction does not depend on the film: its
    /// contact state is computed only `with_state` (else left unloaded).
    #[allow(clippy::too_many_arguments)]
    fn tangential(
        &self,
        normal: f64,
        g: &ContactGeometry,
        velocities: ContactVelocities,
        cam_surface: f64,
        translation: f64,
        lubricant: &ContactLubricant,
        with_state: bool,
    ) -> Tangential {
        let state = if self.roller.is_none() || with_state || normal <= 0.0 {
            self.contact.state_with(lubricant, normal, g.reduced_radius, velocities)
        } else {
            self.contact.state_with(lubricant, 0.0, g.reduced_radius, velocities)
        };
        if normal <= 0.0 {
            return Tangential { force: 0.0, dissipation: 0.0, state };
        }
        match self.roller {
            Some(pin) => {
                // The roller spins at (cam surface - translation) / r; the cam's traction drives it
                // against the pin friction.
                let spin = cam_surface - translation;
                let force = pin.traction_coefficient * normal * regularised_sign(spin, self.regularisation);
                Tangential { force, dissipation: force * spin, state }
            }
            None => {
                let sliding = velocities.sliding;
                let force = match self.penalty {
                    Some(p) => {
                        let dynamic = state.friction_force / normal;
                        stick_slip_friction_coefficient(
                            sliding,
                            p.stiction_velocity,
                            p.static_coefficient,
                            p.transition_velocity,
                            dynamic,
                        ) * normal
                    }
                    None => state.friction_force * regularised_sign(sliding, self.regularisation),
                };
                Tangential { force, dissipation: force * sliding, state }
            }
        }
    }

    /// Tappet bore force (N, along the follower axis, opposing its velocity) for the lateral
    /// force `side` on the tappet.
    fn bore_force(&self, side: f64, follower_velocity: f64, viscosity: f64) -> f64 {
        self.tappet_bore.map_or(0.0, |b| b.force(viscosity, follower_velocity, side, self.regularisation))
    }

    /// Evaluate at the operating inputs, kinematically (`state` None) or with the penalty
    /// state `[valve lift, valve velocity]`.
    fn evaluate(&self, op: Operating, state: Option<[f64; 2]>) -> Result<Evaluation, BlockError> {
        let phi = op.cam_angle - self.lobe_phase;
        let (lift, g) = self.geometry_at(phi)?;
        let omega = op.cam_speed;
        let i = self.ratio;
        let lubricant = self.lubricant_at(op.oil_temperature);
        let viscosity = lubricant.viscosity;
        if !(viscosity > 0.0 && viscosity.is_finite()) {
            return Err(BlockError::new(format!(
                "oil viscosity {viscosity} Pa.s at {} K: outside the oil's Vogel range",
                op.oil_temperature
            )));
        }
        // Follower position and velocity at the cam.
        let (follower_lift, follower_velocity) = match state {
            None => (lift.lift, lift.velocity * omega),
            Some([y, v]) => (y / i, v / i),
        };
        let (valve_lift, valve_velocity) = (i * follower_lift, i * follower_velocity);
        // Loads on the valve along its opening direction.
        let gas = match self.gas {
            Some(gas) if valve_lift > self.open_lift && op.cylinder_pressure.is_finite() => {
                (op.cylinder_pressure - gas.port_pressure) * gas.area
            }
            _ => 0.0,
        };
        let guide = self.valve_guide.map_or(0.0, |gd| gd.force(viscosity, valve_velocity, 0.0, self.regularisation));
        let valve_load = spring_force(self.preload, self.spring_rate, valve_lift) + gas + guide;
        // Contact kinematics.
        let cam_surface = g.cam_surface_velocity * omega;
        let point = g.contact_point_velocity * omega;
        let translation = g.translation_tangential_velocity(follower_velocity);
        let follower_surface = if self.roller.is_some() { cam_surface } else { translation };
        let velocities = ContactVelocities::from_surfaces(cam_surface - point, follower_surface - point);
        let [nx, ny] = g.normal;
        let [tx, ty] = g.tangent;

        let (normal, tangential, bore, separation, valve_acceleration) = match (state, self.penalty) {
            (Some(_), Some(p)) => {
                let penetration = lift.lift - follower_lift;
                let rate = lift.velocity * omega - follower_velocity;
                let normal = penalty_contact_force(
                    p.stiffness,
                    p.exponent,
                    p.max_damping,
                    p.penetration_depth,
                    penetration * ny,
                    rate * ny,
                );
                let tangential = self.tangential(normal, &g, velocities, cam_surface, translation, &lubricant, true);
                let bore = self.bore_force(normal * nx + tangential.force * tx, follower_velocity, viscosity);
                let axial = normal * ny + tangential.force * ty;
                let acceleration = (axial - i * valve_load - bore) / self.mass_at_cam;
                (normal, tangential, bore, (-penetration).max(0.0), i * acceleration)
            }
            _ => {
                let acceleration = lift.acceleration * omega * omega;
                let required = self.mass_at_cam * acceleration + i * valve_load;
                let mut normal = required / ny;
                let tangential_at =
                    |normal: f64| self.tangential(normal, &g, velocities, cam_surface, translation, &lubricant, false);
                // The normal force of the last tangential evaluation, whose film state is reported.
                let mut evaluated = 0.0;
                let mut tangential = tangential_at(0.0);
                let mut bore = self.bore_force(0.0, follower_velocity, viscosity);
                if required > 0.0 {
                    for _ in 0..50 {
                        evaluated = normal;
                        tangential = tangential_at(normal);
                        bore = self.bore_force(normal * nx + tangential.force * tx, follower_velocity, viscosity);
                        let next = (required + bore - tangential.force * ty) / ny;
                        let change = (next - normal).abs();
                        normal = next;
                        if change <= 1e-12 * normal.abs() || normal <= 0.0 {
                            break;
                        }
                    }
                }
                if normal <= 0.0 {
                    // Contact lost: no friction at the contact; report the required force.
                    evaluated = 0.0;
                    tangential = tangential_at(0.0);
                    bore = self.bore_force(0.0, follower_velocity, viscosity);
                    normal = (required + bore) / ny;
                }
                if self.roller.is_some() && evaluated > 0.0 {
                    tangential.state = self.contact.state_with(&lubricant, evaluated, g.reduced_radius, velocities);
                }
                (normal, tangential, bore, 0.0, i * acceleration)
            }
        };
        let force = [normal * nx + tangential.force * tx, normal * ny + tangential.force * ty];
        let cam_torque = g.torque(force);
        let friction_power = tangential.dissipation + guide * valve_velocity + bore * follower_velocity;
        Ok(Evaluation {
            contact_force: normal,
            cam_force: force,
            tangential,
            cam_torque,
            friction_power,
            valve_lift,
            separation,
            velocities,
            valve_velocity,
            valve_acceleration,
            lobe_angle: phi,
        })
    }

    /// The penalty state that balances the kinematic contact force at `op`.
    fn quasi_static_state(&self, op: Operating, p: &Penalty) -> Result<[f64; 2], BlockError> {
        let e = self.evaluate(op, None)?;
        let (lift, g) = self.geometry_at(op.cam_angle - self.lobe_phase)?;
        let penetration = p.static_penetration(e.contact_force) / g.normal[1];
        Ok([self.ratio * (lift.lift - penetration), self.ratio * lift.velocity * op.cam_speed])
    }

    /// Integrate the penalty state over `duration` (s) from `start` by RK4 sub-steps, the cam
    /// turning at the constant `op.cam_speed`.
    fn integrate(&self, op: Operating, start: [f64; 2], duration: f64, p: &Penalty) -> Result<[f64; 2], BlockError> {
        let substeps = (duration / p.max_substep).ceil().max(1.0);
        if substeps.is_nan() || substeps > MAX_SUBSTEPS {
            return Err(BlockError::new(format!(
                "a step of {} s needs {} penalty sub-steps of {} s (more than {MAX_SUBSTEPS}): the step is too long \
                 for the contact stiffness",
                show(duration),
                show(substeps),
                show(p.max_substep)
            )));
        }
        let n = substeps as usize;
        let h = duration / n as f64;
        let mut x = start;
        let derivative = |t: f64, x: [f64; 2]| -> Result<[f64; 2], BlockError> {
            let e = self.evaluate(Operating { cam_angle: op.cam_angle + op.cam_speed * t, ..op }, Some(x))?;
            Ok([x[1], e.valve_acceleration])
        };
        for k in 0..n {
            let t = k as f64 * h;
            let k1 = derivative(t, x)?;
            let k2 = derivative(t + 0.5 * h, [x[0] + 0.5 * h * k1[0], x[1] + 0.5 * h * k1[1]])?;
            let k3 = derivative(t + 0.5 * h, [x[0] + 0.5 * h * k2[0], x[1] + 0.5 * h * k2[1]])?;
            let k4 = derivative(t + h, [x[0] + h * k3[0], x[1] + h * k3[1]])?;
            for j in 0..2 {
                x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
        }
        Ok(x)
    }

    fn warn_once(&mut self, e: &Evaluation, op: Operating) {
        let lost = self.penalty.is_none() && e.contact_force < 0.0 && !self.warned_contact_loss;
        let floats = self.penalty.is_some() && e.separation > 0.0 && !self.warned_float;
        if !(lost || floats) {
            return;
        }
        let rpm = op.cam_speed * 60.0 / (2.0 * PI);
        let where_ = format!(
            "at cam angle {:.1} deg (lobe angle {:.1} deg), cam speed {:.0} rpm",
            op.cam_angle.to_degrees(),
            e.lobe_angle.to_degrees(),
            rpm
        );
        if self.penalty.is_none() && e.contact_force < 0.0 && !self.warned_contact_loss {
            self.warned_contact_loss = true;
            self.warnings.push(BlockWarning {
                message: format!(
                    "the follower loses contact with the cam {where_}: the required contact force is {:.1} N; the \
                     spring cannot hold the train at this speed (the kinematic model goes on as if it could; \
                     `contact: penalty` models the valve float)",
                    e.contact_force
                ),
            });
        }
        if self.penalty.is_some() && e.separation > 0.0 && !self.warned_float {
            self.warned_float = true;
            self.warnings.push(BlockWarning {
                message: format!(
                    "valve float: the follower leaves the cam {where_} (gap {:.3} mm)",
                    e.separation * 1e3
                ),
            });
        }
    }
}

impl Block for ValveTrain {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    fn default_group(&self) -> Option<FrictionGroup> {
        Some(FrictionGroup::Valvetrain)
    }

    fn initial_states(&self, x: &mut [f64]) {
        if let Some(p) = self.penalty {
            // On the base circle, at rest, the contact carrying the reduced preload.
            x[0] = -self.ratio * p.static_penetration(self.ratio * self.preload);
            x[1] = 0.0;
        }
    }

    fn compute(
        &mut self,
        _section: usize,
        ctx: &StepContext,
        x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let op = self.operating(ctx, inputs);
        let state = self.penalty.map(|_| [x[0], x[1]]);
        if let Some(s) = state {
            self.step_starts = [self.step_starts[1], (ctx.time, s)];
        }
        let e = self.evaluate(op, state)?;
        self.warn_once(&e, op);
        let o = self.out;
        let hertz = if e.contact_force > 0.0 { e.tangential.state.hertz.max_pressure } else { 0.0 };
        outputs.set(o.contact_force, e.contact_force);
        outputs.set(o.hertz_pressure, hertz);
        outputs.set(o.film_thickness, e.tangential.state.film_thickness);
        outputs.set(o.friction_force, e.tangential.force.abs());
        outputs.set(o.cam_torque, e.cam_torque);
        outputs.set(o.friction_power, e.friction_power);
        let drag = if e.friction_power == 0.0 || op.cam_speed == 0.0 { 0.0 } else { e.friction_power / op.cam_speed };
        outputs.set(o.drag_torque, drag);
        outputs.set(o.valve_lift, e.valve_lift);
        outputs.set(o.separation, e.separation);
        outputs.set(o.film_ratio, e.tangential.state.film_ratio);
        outputs.set(o.sliding_velocity, e.velocities.sliding);
        outputs.set(o.entrainment_velocity, e.velocities.entrainment);
        // The follower pushes the cam with -force; rotate the follower frame into the engine's.
        let (sa, ca) = self.follower_axis;
        let [fx, fy] = [-e.cam_force[0], -e.cam_force[1]];
        outputs.set_vector(o.cam_load, [ca * fx - sa * fy, sa * fx + ca * fy]);
        Ok(())
    }

    fn derivatives(
        &mut self,
        ctx: &StepContext,
        x: &[f64],
        inputs: Inputs<'_>,
        dx: &mut [f64],
    ) -> Result<(), BlockError> {
        if self.penalty.is_some() {
            let op = self.operating(ctx, inputs);
            let e = self.evaluate(op, Some([x[0], x[1]]))?;
            dx[0] = e.valve_velocity;
            dx[1] = e.valve_acceleration;
        }
        Ok(())
    }

    fn end_step(&mut self, ctx: &StepContext, x: &mut [f64], inputs: Inputs<'_>) -> Result<(), BlockError> {
        let Some(p) = self.penalty else {
            return Ok(());
        };
        let op = self.operating(ctx, inputs);
        let start = if !self.initialised {
            // First step: start from the quasi-static state at the first cam angle rather than
            // from the base-circle initial state, which may be far from the cam.
            self.initialised = true;
            Some(self.quasi_static_state(op, &p)?)
        } else {
            self.step_starts.iter().find(|(t, _)| *t == ctx.time).map(|(_, s)| *s)
        };
        if let Some(start) = start {
            let end = self.integrate(op, start, ctx.step_time, &p)?;
            x[0] = end[0];
            x[1] = end[1];
        }
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<BlockWarning> {
        std::mem::take(&mut self.warnings)
    }

    /// The train depends on the cycle only through its inputs (the penalty states follow them).
    fn phase_shiftable(&self) -> bool {
        true
    }

    /// The train sees the cam only through the lobe angle `cam_angle - lobe_phase`, and the
    /// lobe repeats every revolution: trains equal but for their lobe phase are one train at
    /// two cam angles (master/slave phasing).
    fn own_phase(&self) -> Option<OwnPhase> {
        Some(OwnPhase { parameter: "lobe_phase", input: self.in_cam_angle, shift: self.lobe_phase, period: 2.0 * PI })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::block::{EngineMode, OperatingPoint};
    use crate::physics::oil;

    fn operating_point(speed: f64) -> OperatingPoint {
        OperatingPoint { speed, oil_temperature: 363.15, mode: EngineMode::Motored, load: 1.0 }
    }

    fn build_with(yaml: &str, read: &dyn Fn(&str) -> Result<String, String>) -> Result<Box<dyn Block>, BuildError> {
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(yaml).expect("spec parses");
        let sae = Arc::new(oil::grade("SAE 10W-30").unwrap());
        let oils = move |name: &str| (name == "oil").then(|| sae.clone());
        let ctx = BuildContext {
            block_name: "intake1",
            operating_point: operating_point(200.0),
            strokes: 4,
            oils: &oils,
            read_data: read,
        };
        spec.build(&ctx)
    }

    fn build(yaml: &str) -> Result<Box<dyn Block>, BuildError> {
        build_with(yaml, &|_: &str| Err("no data".to_string()))
    }

    fn ctx(time: f64, step_time: f64) -> StepContext {
        StepContext {
            time,
            crank_angle: 0.0,
            cycle_angle: 4.0 * PI,
            step_angle: 0.5f64.to_radians(),
            step_time,
            cycle: 0,
            step: 0,
            operating_point: operating_point(200.0),
        }
    }

    /// Output names in order, for readable tests.
    fn outputs_of(
        block: &mut dyn Block,
        x: &[f64],
        inputs: &[f64],
        time: f64,
    ) -> std::collections::HashMap<String, f64> {
        let iface = block.interface().clone();
        let offsets: Vec<usize> = (0..iface.inputs.len()).collect();
        let mut out_offsets = Vec::new();
        let mut len = 0;
        for p in &iface.outputs {
            out_offsets.push(len);
            len += p.quantity.width();
        }
        let mut values = vec![f64::NAN; len];
        let mut outputs = Outputs::new(&mut values, &out_offsets);
        block.compute(0, &ctx(time, 1e-5), x, Inputs::new(inputs, &offsets), &mut outputs).unwrap();
        let mut named = std::collections::HashMap::new();
        for (p, &o) in iface.outputs.iter().zip(&out_offsets) {
            if p.quantity.width() == 2 {
                named.insert(format!("{}.x", p.name), values[o]);
                named.insert(format!("{}.y", p.name), values[o + 1]);
            } else {
                named.insert(p.name.clone(), values[o]);
            }
        }
        named
    }

    fn kinematic(block: &mut dyn Block, cam_angle: f64, cam_speed: f64) -> std::collections::HashMap<String, f64> {
        outputs_of(block, &[], &[cam_angle, cam_speed, f64::NAN, f64::NAN], 0.0)
    }

    const FLAT: &str = "type: valve_train\nfollower: flat_tappet\n\
        lift_polynomial: {lift: 6 mm, rise_angle: 75 deg}\n\
        base_circle_radius: 18 mm\ncontact_width: 12 mm\n\
        valve_mass: 45 g\nfollower_mass: 40 g\nspring_mass: 30 g\n\
        spring_preload: 250 N\nspring_stiffness: 30 N/mm\n";

    #[test]
    fn cam_load_is_the_reaction_of_the_contact_force_in_the_engine_frame() {
        // Flat tappet: normal along the follower axis, friction along x. On the base circle
        // and at the nose the cam carries -N along the axis; turned by the axis angle.
        let mut b = build(FLAT).unwrap();
        for phi in [0.0, 0.3, PI] {
            let out = kinematic(b.as_mut(), phi, 200.0);
            let (n, t) = (out["contact_force"], out["friction_force"]);
            assert!((out["cam_load.y"] + n).abs() < 1e-9 * n, "{phi}: {out:?}");
            assert!((out["cam_load.x"].abs() - t).abs() < 1e-9 * n.max(1.0));
        }
        let mut turned = build(&format!("{FLAT}follower_axis_angle: 90 deg\n")).unwrap();
        let (a, c) = (kinematic(b.as_mut(), 0.3, 200.0), kinematic(turned.as_mut(), 0.3, 200.0));
        // Counterclockwise by 90 deg: (x, y) -> (-y, x).
        assert!((c["cam_load.x"] + a["cam_load.y"]).abs() < 1e-9 * a["contact_force"]);
        assert!((c["cam_load.y"] - a["cam_load.x"]).abs() < 1e-9 * a["contact_force"]);
    }

    #[test]
    fn example_builds_and_reports_into_the_valvetrain() {
        let mut b = build(TYPE.example).unwrap();
        assert_eq!(b.default_group(), Some(FrictionGroup::Valvetrain));
        assert!(b.interface().states.is_empty());
        let out = kinematic(b.as_mut(), 0.0, 150.0);
        assert!(out["contact_force"] > 0.0 && out["friction_power"] > 0.0 && out["film_thickness"] > 0.0);
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(TYPE.example).unwrap();
        assert_eq!(spec.oil_ref(), Some("oil"));
    }

    #[test]
    fn kinematic_contact_force_by_hand_at_the_nose_and_on_the_base_circle() {
        let mut b = build(FLAT).unwrap();
        let omega = 200.0;
        // Base circle: the preload, contact on the axis, no cam torque from the normal force.
        let out = kinematic(b.as_mut(), PI, omega);
        assert!((out["contact_force"] - 250.0).abs() < 1e-9, "{}", out["contact_force"]);
        assert_eq!(out["valve_lift"], 0.0);
        // Cam torque = friction * (R_b + s): the flat face carries the friction at arm R_b.
        assert!((out["cam_torque"] - out["friction_force"] * 0.018).abs() < 1e-12);
        assert!((out["sliding_velocity"] + omega * 0.018).abs() < 1e-12);
        // Nose (3-4-5 with no dwell: zero acceleration at full lift): spring at 6 mm.
        let out = kinematic(b.as_mut(), 0.0, omega);
        assert!((out["contact_force"] - (250.0 + 30e3 * 6e-3)).abs() < 1e-9, "{}", out["contact_force"]);
        // Half-way down the rise (x = 0.5): s'' = 0, s = 3 mm.
        let out = kinematic(b.as_mut(), -37.5f64.to_radians(), omega);
        assert!((out["contact_force"] - (250.0 + 90.0)).abs() < 1e-9);
        // At x = 0.2 of the rise: m a + spring with m = 40 g + 45 g + 30 g / 3.
        let rise = 75f64.to_radians();
        let x: f64 = 0.2;
        let s = 6e-3 * (10.0 * x * x * x - 15.0 * x.powi(4) + 6.0 * x.powi(5));
        let s2 = 6e-3 * (60.0 * x - 180.0 * x * x + 120.0 * x.powi(3)) / (rise * rise);
        let phi = -rise + x * rise;
        let out = kinematic(b.as_mut(), phi, omega);
        let hand = 0.095 * s2 * omega * omega + 250.0 + 30e3 * s;
        assert!((out["contact_force"] - hand).abs() < 1e-9 * hand, "{} vs {hand}", out["contact_force"]);
        assert!((out["valve_lift"] - s).abs() < 1e-15);
        // Hertz at that point against the closed form with R = R_b + s + s''.
        let w = hand / 0.012;
        let r = 0.018 + s + s2;
        let e = 200e9 / (1.0 - 0.285f64.powi(2));
        assert!((out["hertz_pressure"] - (w * e / (2.0 * PI * r)).sqrt()).abs() < 1e-6 * out["hertz_pressure"]);
        // Torque: e F + (R_b + s) F_f with e = ds/dphi.
        let s1 = 6e-3 * 30.0 * x * x * (1.0 - 2.0 * x + x * x) / rise;
        let torque = s1 * hand + (0.018 + s) * out["friction_force"];
        assert!((out["cam_torque"] - torque).abs() < 1e-9 * torque.abs());
        // Friction power = friction * |sliding| = friction * omega (R_b + s).
        assert!((out["friction_power"] - out["friction_force"] * omega * (0.018 + s)).abs() < 1e-9);
        assert!((out["drag_torque"] - out["friction_power"] / omega).abs() < 1e-12);
    }

    /// Mean of `f` over `n` steps of one cam revolution.
    fn revolution_mean(
        b: &mut dyn Block,
        omega: f64,
        n: usize,
        cylinder_pressure: f64,
    ) -> (f64, f64, f64, std::collections::HashMap<String, f64>) {
        let (mut power_in, mut friction, mut gas_power) = (0.0, 0.0, 0.0);
        let mut last = Default::default();
        for k in 0..n {
            let theta = 2.0 * PI * k as f64 / n as f64;
            let out = outputs_of(b, &[], &[theta, omega, f64::NAN, cylinder_pressure], 0.0);
            power_in += out["cam_torque"] * omega;
            friction += out["friction_power"];
            assert!(out["friction_power"] >= 0.0, "{theta}");
            // Gas power on the valve: (p - p_port) A v with v = d(lift)/dt by differences.
            let h = 1e-6;
            let up = outputs_of(b, &[], &[theta + h, omega, f64::NAN, cylinder_pressure], 0.0)["valve_lift"];
            let down = outputs_of(b, &[], &[theta - h, omega, f64::NAN, cylinder_pressure], 0.0)["valve_lift"];
            if out["valve_lift"] > 0.0 && cylinder_pressure.is_finite() {
                gas_power += (cylinder_pressure - 101_325.0) * 5e-4 * (up - down) / (2.0 * h) * omega;
            }
            last = out;
        }
        (power_in / n as f64, friction / n as f64, gas_power / n as f64, last)
    }

    #[test]
    fn camshaft_power_equals_friction_power_over_a_revolution() {
        let cases = [
            FLAT.to_string(),
            format!(
                "{FLAT}valve_guide: {{stem_diameter: 6 mm, length: 40 mm, clearance: 20 um}}\n\
                     tappet_bore: {{diameter: 30 mm, length: 20 mm, clearance: 30 um}}\n"
            ),
            "type: valve_train\nfollower: roller\nroller_radius: 9 mm\npin_radius: 4 mm\n\
             lift_polynomial: {lift: 8 mm, rise_angle: 70 deg, dwell_angle: 10 deg, fall_angle: 65 deg}\n\
             base_circle_radius: 16 mm\ncontact_width: 10 mm\nvalve_mass: 45 g\nfollower_mass: 60 g\n\
             spring_preload: 250 N\nspring_stiffness: 35 N/mm\n\
             tappet_bore: {diameter: 24 mm, length: 25 mm, clearance: 25 um}\n"
                .to_string(),
            "type: valve_train\nfollower: finger_follower\nrocker_ratio: 1.6\npad_radius: 30 mm\n\
             lift_polynomial: {lift: 9 mm, rise_angle: 75 deg}\nlift_at: valve\n\
             base_circle_radius: 15 mm\ncontact_width: 10 mm\nvalve_mass: 40 g\n\
             follower_mass: 25 g\nretainer_mass: 8 g\nspring_preload: 180 N\nspring_stiffness: 25 N/mm\n\
             valve_guide: {stem_diameter: 5.5 mm, length: 35 mm, clearance: 15 um}\n"
                .to_string(),
            "type: valve_train\nfollower: pushrod_ohv\nrocker_ratio: 1.5\nroller_radius: 10 mm\npin_radius: 4 mm\n\
             lift_polynomial: {lift: 6.5 mm, rise_angle: 70 deg}\nbase_circle_radius: 17 mm\ncontact_width: 14 mm\n\
             valve_mass: 90 g\nfollower_mass: 80 g\npushrod_mass: 60 g\nrocker_mass: 50 g\nspring_mass: 60 g\n\
             spring_preload: 350 N\nspring_stiffness: 40 N/mm\n"
                .to_string(),
        ];
        for yaml in &cases {
            let mut b = build(yaml).unwrap_or_else(|e| panic!("{yaml}\n{e:?}"));
            for omega in [60.0, 250.0] {
                let (power_in, friction, _, _) = revolution_mean(b.as_mut(), omega, 7200, f64::NAN);
                assert!(friction > 0.0);
                let err = (power_in - friction).abs() / friction;
                assert!(err < 1e-4, "{yaml}\nomega {omega}: cam power {power_in} W, friction {friction} W ({err:.2e})");
            }
            assert!(b.take_warnings().is_empty(), "{yaml}");
        }
        // With the gas force on an exhaust valve: cam power = friction + gas work.
        let mut b = build(&format!("{FLAT}valve_head_area: 5 cm2\n")).unwrap();
        let (power_in, friction, gas, _) = revolution_mean(b.as_mut(), 200.0, 7200, 5e5);
        assert!(gas.abs() < 1e-3, "a constant pressure does no work over a revolution: {gas}");
        assert!((power_in - friction - gas).abs() < 1e-4 * friction, "{power_in} {friction} {gas}");
    }

    #[test]
    fn roller_traction_balances_the_pin_and_rocker_ratio_scales_the_valve() {
        let yaml = "type: valve_train\nfollower: rocker_arm\nrocker_ratio: 1.5\nroller_radius: 8 mm\npin_radius: 3 mm\n\
                    lift_polynomial: {lift: 6 mm, rise_angle: 70 deg}\nbase_circle_radius: 16 mm\ncontact_width: 10 mm\n\
                    valve_mass: 50 g\nfollower_mass: 30 g\nspring_preload: 200 N\nspring_stiffness: 30 N/mm\n";
        let mut b = build(yaml).unwrap();
        let out = kinematic(b.as_mut(), PI, 200.0);
        // Base circle: the spring preload times the ratio, traction mu r_pin / r_roller of it.
        assert!((out["contact_force"] - 300.0).abs() < 1e-9, "{}", out["contact_force"]);
        assert!((out["friction_force"] - 0.0025 * 3.0 / 8.0 * 300.0).abs() < 1e-6 * out["friction_force"]);
        assert_eq!(out["sliding_velocity"], 0.0);
        // Pin power: traction x roller surface speed (omega R_b on the base circle).
        assert!((out["friction_power"] - out["friction_force"] * 200.0 * 0.016).abs() < 1e-9);
        let nose = kinematic(b.as_mut(), 0.0, 200.0);
        assert!((nose["valve_lift"] - 9e-3).abs() < 1e-15);
        // Rolling friction an order of magnitude below the sliding friction of a flat tappet.
        let mut flat = build(FLAT).unwrap();
        let f = kinematic(flat.as_mut(), PI, 200.0);
        assert!(out["friction_force"] / out["contact_force"] < 0.1 * f["friction_force"] / f["contact_force"]);
    }

    /// A spline through zero lifts on the base circle leaves rounding residues (1e-80 m) there:
    /// the valve is closed all the same, the seat carries the cylinder pressure, not the cam.
    #[test]
    fn a_table_lift_on_its_base_circle_carries_no_gas_force() {
        let p = PolynomialLift::new(6e-3, 75f64.to_radians(), 0.0, 75f64.to_radians()).unwrap();
        let rows: Vec<String> = (0..=360)
            .map(|d| format!("[{} deg, {} mm]", d as f64 - 180.0, p.eval((d as f64 - 180.0).to_radians()).lift * 1e3))
            .collect();
        let yaml = FLAT.replace("lift_polynomial: {lift: 6 mm, rise_angle: 75 deg}\n", "")
            + &format!("lift_table: [{}]\nvalve_head_area: 1000 mm2\n", rows.join(", "));
        let mut b = build(&yaml).unwrap();
        let pressure = 50e5;
        for deg in [-170.0, -120.0, 100.0, 150.0] {
            let a = f64::to_radians(deg);
            let closed = outputs_of(b.as_mut(), &[], &[a, 100.0, f64::NAN, f64::NAN], 0.0);
            let loaded = outputs_of(b.as_mut(), &[], &[a, 100.0, f64::NAN, pressure], 0.0);
            assert!(closed["valve_lift"].abs() < 1e-12, "{deg}: lift {}", closed["valve_lift"]);
            assert_eq!(loaded["contact_force"], closed["contact_force"], "{deg} deg");
        }
        // Open, the gas force (p - 1 atm) A pushes the valve closed through the cam.
        let a = f64::to_radians(30.0);
        let free = outputs_of(b.as_mut(), &[], &[a, 100.0, f64::NAN, f64::NAN], 0.0);
        let loaded = outputs_of(b.as_mut(), &[], &[a, 100.0, f64::NAN, pressure], 0.0);
        let gas = (pressure - 101325.0) * 1e-3;
        let added = loaded["contact_force"] - free["contact_force"];
        assert!((added - gas).abs() < 0.02 * gas, "added {added} N, gas force {gas} N");
    }

    #[test]
    fn lift_tables_inline_and_from_a_file() {
        let p = PolynomialLift::new(6e-3, 75f64.to_radians(), 0.0, 75f64.to_radians()).unwrap();
        let rows: Vec<String> = (0..=360)
            .map(|d| {
                let a = (d as f64 - 180.0).to_radians();
                format!("[{} deg, {} mm]", d as f64 - 180.0, p.eval(a).lift * 1e3)
            })
            .collect();
        let table_yaml = FLAT.replace("lift_polynomial: {lift: 6 mm, rise_angle: 75 deg}\n", "")
            + &format!("lift_table: [{}]\n", rows.join(", "));
        let mut t = build(&table_yaml).unwrap();
        let mut poly = build(FLAT).unwrap();
        for deg in [-60.0, -20.0, 0.0, 33.0, 100.0] {
            let a: f64 = f64::to_radians(deg);
            let (x, y) = (kinematic(t.as_mut(), a, 100.0), kinematic(poly.as_mut(), a, 100.0));
            assert!((x["valve_lift"] - y["valve_lift"]).abs() < 2e-6, "{deg}");
            assert!((x["contact_force"] - y["contact_force"]).abs() < 0.02 * y["contact_force"], "{deg}");
        }
        // The same from a CSV file in deg and mm.
        let csv: String =
            (0..=360).map(|d| format!("{},{}\n", d, p.eval((d as f64).to_radians()).lift * 1e3)).collect::<String>();
        let file_yaml =
            FLAT.replace("lift_polynomial: {lift: 6 mm, rise_angle: 75 deg}\n", "lift_file: {path: lift.csv}\n");
        let read =
            move |path: &str| if path == "lift.csv" { Ok(format!("angle,lift\n{csv}")) } else { Err("missing".into()) };
        let mut f = build_with(&file_yaml, &read).unwrap();
        let (x, y) = (kinematic(f.as_mut(), 0.3, 100.0), kinematic(poly.as_mut(), 0.3, 100.0));
        assert!((x["valve_lift"] - y["valve_lift"]).abs() < 2e-6);
        // A table that does not close over the revolution is an error.
        let open = table_yaml.replace(&format!("[180 deg, {} mm]", p.eval(PI).lift * 1e3), "[180 deg, 0.5 mm]");
        assert_ne!(open, table_yaml);
        let e = build(&open).err().unwrap();
        assert_eq!(e.param.as_deref(), Some("lift_table"));
        assert!(e.message.contains("does not close"), "{}", e.message);
        let short = table_yaml.replace(&format!(", [180 deg, {} mm]", p.eval(PI).lift * 1e3), "");
        assert!(build(&short).err().unwrap().message.contains("spans 359"));
        let e = build_with(&file_yaml.replace("lift.csv", "other.csv"), &read).err().unwrap();
        assert_eq!(e.param.as_deref(), Some("lift_file.path"));
    }

    /// Run the penalty block's derivatives in an explicit RK4 loop for `duration` (s) at cam
    /// speed `omega` from cam angle `start_angle` and state `x0`, in steps of at most `max_dt`;
    /// `each(k, cam angle, state, block)` is called at the start of every step.
    fn penalty_loop(
        b: &mut dyn Block,
        omega: f64,
        duration: f64,
        max_dt: f64,
        start_angle: f64,
        x0: [f64; 2],
        mut each: impl FnMut(usize, f64, [f64; 2], &mut dyn Block),
    ) -> [f64; 2] {
        let offsets = [0, 1, 2, 3];
        let steps = (duration / max_dt).ceil() as usize;
        let dt = duration / steps as f64;
        let mut x = x0;
        let deriv = |b: &mut dyn Block, t: f64, x: [f64; 2]| {
            let inputs = [start_angle + omega * t, omega, f64::NAN, f64::NAN];
            let mut dx = [0.0; 2];
            b.derivatives(&ctx(t, dt), &x, Inputs::new(&inputs, &offsets), &mut dx).unwrap();
            dx
        };
        for k in 0..steps {
            let t = k as f64 * dt;
            each(k, start_angle + omega * t, x, b);
            let k1 = deriv(b, t, x);
            let k2 = deriv(b, t + 0.5 * dt, [x[0] + 0.5 * dt * k1[0], x[1] + 0.5 * dt * k1[1]]);
            let k3 = deriv(b, t + 0.5 * dt, [x[0] + 0.5 * dt * k2[0], x[1] + 0.5 * dt * k2[1]]);
            let k4 = deriv(b, t + dt, [x[0] + dt * k3[0], x[1] + dt * k3[1]]);
            for j in 0..2 {
                x[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
        }
        x
    }

    const PENALTY: &str = "contact: penalty\npenalty: {stiffness: 20 kN/mm, damping_ratio: 0.2}\n";

    #[test]
    fn penalty_converges_to_the_kinematic_force_at_low_speed() {
        let mut kin = build(FLAT).unwrap();
        let mut pen = build(&format!("{FLAT}{PENALTY}")).unwrap();
        assert_eq!(pen.interface().states.len(), 2);
        let omega = 20.0;
        // Start on the base circle at the initial state; settle, then compare over a revolution.
        let mut x0 = [0.0; 2];
        pen.initial_states(&mut x0);
        assert!((x0[0] + 250.0 / 2e7).abs() < 1e-15);
        let start = PI;
        let revolution = 2.0 * PI / omega;
        let x = penalty_loop(pen.as_mut(), omega, 0.05 * revolution, 2e-5, start, x0, |_, _, _, _| {});
        let mut worst: f64 = 0.0;
        let mut compared = 0;
        penalty_loop(pen.as_mut(), omega, revolution, 2e-5, start + 0.05 * 2.0 * PI, x, |k, theta, x, b| {
            if k % 300 == 0 {
                let p = outputs_of(b, &x, &[theta, omega, f64::NAN, f64::NAN], 0.0);
                let q = kinematic(kin.as_mut(), theta, omega);
                worst = worst.max((p["contact_force"] - q["contact_force"]).abs() / q["contact_force"]);
                assert_eq!(p["separation"], 0.0);
                assert!((p["valve_lift"] - q["valve_lift"]).abs() < 3e-5, "{theta}");
                compared += 1;
            }
        });
        assert!(compared >= 50, "{compared}");
        assert!(worst < 5e-3, "penalty force departs from the kinematic one by {worst}");
        assert!(pen.take_warnings().is_empty());
    }

    #[test]
    fn valve_float_at_high_speed_with_a_weak_spring() {
        let weak = FLAT.replace(
            "spring_preload: 250 N\nspring_stiffness: 30 N/mm\n",
            "spring_preload: 60 N\nspring_stiffness: 8 N/mm\n",
        );
        let omega = 420.0; // cam, about 8000 rpm at the crank
                           // Kinematic: the required force goes negative, warned once with speed and angle.
        let mut kin = build(&weak).unwrap();
        let mut min_force = f64::INFINITY;
        for k in 0..720 {
            let out = kinematic(kin.as_mut(), 2.0 * PI * k as f64 / 720.0, omega);
            min_force = min_force.min(out["contact_force"]);
        }
        assert!(min_force < 0.0);
        let warnings = kin.take_warnings();
        assert_eq!(warnings.len(), 1, "{warnings:?}");
        assert!(
            warnings[0].message.contains("loses contact") && warnings[0].message.contains("rpm"),
            "{}",
            warnings[0].message
        );
        assert!(kin.take_warnings().is_empty());
        // Penalty: the follower leaves the cam: a positive separation.
        let mut pen = build(&format!("{weak}{PENALTY}")).unwrap();
        let mut x0 = [0.0; 2];
        pen.initial_states(&mut x0);
        let mut max_gap: f64 = 0.0;
        let mut min_gap_force = f64::INFINITY;
        penalty_loop(pen.as_mut(), omega, 2.0 * 2.0 * PI / omega, 2e-6, PI, x0, |_, theta, x, b| {
            let out = outputs_of(b, &x, &[theta, omega, f64::NAN, f64::NAN], 0.0);
            max_gap = max_gap.max(out["separation"]);
            if out["separation"] > 0.0 {
                min_gap_force = min_gap_force.min(out["contact_force"]);
            }
        });
        assert!(max_gap > 0.05e-3, "valve float gap {max_gap} m");
        assert_eq!(min_gap_force, 0.0);
        let warnings = pen.take_warnings();
        assert!(warnings.iter().any(|w| w.message.contains("valve float")), "{warnings:?}");
        // The stronger spring holds the follower at a high speed.
        let mut strong = build(&format!("{FLAT}{PENALTY}")).unwrap();
        let mut x0 = [0.0; 2];
        strong.initial_states(&mut x0);
        let mut gap: f64 = 0.0;
        let omega = 300.0;
        penalty_loop(strong.as_mut(), omega, 2.0 * PI / omega, 2e-6, PI, x0, |_, theta, x, b| {
            gap = gap.max(outputs_of(b, &x, &[theta, omega, f64::NAN, f64::NAN], 0.0)["separation"]);
        });
        assert_eq!(gap, 0.0);
    }

    #[test]
    fn end_step_sub_steps_follow_the_fine_explicit_loop() {
        // The simulator's protocol: compute at the step start, then end_step with the same ctx;
        // the block replaces the state by its sub-stepped integration.
        let yaml = format!("{FLAT}{PENALTY}");
        let mut pen = build(&yaml).unwrap();
        let omega = 150.0;
        let h = 0.5f64.to_radians() / (2.0 * omega); // 0.5 deg crank steps, crank at twice the cam
        let offsets = [0, 1, 2, 3];
        let start = 2.0;
        let mut x = [0.0; 2];
        pen.initial_states(&mut x);
        let steps = 400;
        let mut first = x;
        for k in 0..steps {
            let t = k as f64 * h;
            let inputs = [start + omega * t, omega, f64::NAN, f64::NAN];
            outputs_of(pen.as_mut(), &x, &inputs, t);
            // What the simulator's integrator might have left: ignored by the block.
            let mut end = [x[0] + 1e-3, x[1]];
            pen.end_step(&ctx(t, h), &mut end, Inputs::new(&inputs, &offsets)).unwrap();
            if k == 0 {
                first = end;
            }
            x = end;
        }
        // The fine loop from the same state after the first step.
        let mut fine = build(&yaml).unwrap();
        let x_fine =
            penalty_loop(fine.as_mut(), omega, (steps - 1) as f64 * h, 1e-6, start + omega * h, first, |_, _, _, _| {});
        assert!((x[0] - x_fine[0]).abs() < 1e-7, "{} vs {}", x[0], x_fine[0]);
        assert!((x[1] - x_fine[1]).abs() < 1e-3, "{} vs {}", x[1], x_fine[1]);
        // And the first step started from the quasi-static state: in contact, near the cam.
        let out = outputs_of(pen.as_mut(), &first, &[start + omega * h, omega, f64::NAN, f64::NAN], 0.0);
        assert!(out["separation"] == 0.0 && out["contact_force"] > 200.0, "{out:?}");
        // A step far too long for the contact stiffness is an error, not an endless loop.
        let inputs = [start, omega, f64::NAN, f64::NAN];
        outputs_of(pen.as_mut(), &x, &inputs, 99.0);
        let mut end = x;
        let e = pen.end_step(&ctx(99.0, 10.0), &mut end, Inputs::new(&inputs, &offsets)).unwrap_err();
        assert!(e.message.contains("sub-steps"), "{}", e.message);
    }

    fn build_err(yaml: &str) -> BuildError {
        match build(yaml) {
            Ok(_) => panic!("should not build:\n{yaml}"),
            Err(e) => e,
        }
    }

    #[test]
    fn rejects_bad_specs() {
        let e = build_err(&FLAT.replace("base_circle_radius: 18 mm", "base_circle_radius: 8 mm"));
        assert_eq!(e.param.as_deref(), Some("base_circle_radius"));
        assert!(e.message.contains("cannot follow"), "{}", e.message);
        let e = build_err(&format!("{FLAT}rocker_ratio: 1.5\n"));
        assert_eq!(e.param.as_deref(), Some("rocker_ratio"));
        let e = build_err(&FLAT.replace("flat_tappet", "finger_follower"));
        assert_eq!(e.param.as_deref(), Some("rocker_ratio"));
        let e = build_err(&FLAT.replace("flat_tappet", "roller"));
        assert_eq!(e.param.as_deref(), Some("roller_radius"));
        let e = build_err(&format!("{}roller_radius: 9 mm\n", FLAT.replace("flat_tappet", "roller")));
        assert_eq!(e.param.as_deref(), Some("pin_radius"));
        let e = build_err(&format!("{FLAT}pin_radius: 3 mm\n"));
        assert_eq!(e.param.as_deref(), Some("pin_radius"));
        let e =
            build_err(&format!("{}roller_radius: 9 mm\npin_radius: 10 mm\n", FLAT.replace("flat_tappet", "roller")));
        assert_eq!(e.param.as_deref(), Some("pin_radius"));
        let e = build_err(&format!("{FLAT}pushrod_mass: 50 g\n"));
        assert_eq!(e.param.as_deref(), Some("pushrod_mass"));
        let e = build_err(&format!(
            "{}rocker_ratio: 1.5\ntappet_bore: {{diameter: 20 mm, length: 10 mm, clearance: 20 um}}\n",
            FLAT.replace("flat_tappet", "rocker_arm")
        ));
        assert_eq!(e.param.as_deref(), Some("tappet_bore"));
        let e = build_err(&format!("{FLAT}contact: penalty\n"));
        assert_eq!(e.param.as_deref(), Some("penalty"));
        let e = build_err(&format!("{FLAT}penalty: {{stiffness: 20 kN/mm}}\n"));
        assert_eq!(e.param.as_deref(), Some("penalty"));
        let e = build_err(&format!(
            "{FLAT}lift_table: [[0 deg, 0 mm], [120 deg, 1 mm], [240 deg, 0 mm], [360 deg, 0 mm]]\n"
        ));
        assert_eq!(e.param.as_deref(), Some("lift_table"));
        let e = build_err(&FLAT.replace("valve_mass: 45 g", "valve_mass: -45 g"));
        assert_eq!(e.param.as_deref(), Some("valve_mass"));
        let e = build_err(&format!("{FLAT}valve_guide: {{stem_diameter: 6 mm, length: 40 mm, clearance: 1 mm}}\n"));
        assert_eq!(e.param.as_deref(), Some("valve_guide.clearance"));
        let e = build_err(&FLAT.replace("rise_angle: 75 deg", "rise_angle: 200 deg"));
        assert_eq!(e.param.as_deref(), Some("lift_polynomial"));
        let e = build_err(&format!("{FLAT}oil: nothing\n"));
        assert_eq!(e.param.as_deref(), Some("oil"));
        // A roller too large for the nose undercuts the cam.
        let big = format!(
            "{}roller_radius: 40 mm\npin_radius: 5 mm\n",
            FLAT.replace("flat_tappet", "roller").replace("18 mm", "5 mm")
        );
        assert_eq!(build_err(&big).param.as_deref(), Some("roller_radius"));
        assert!(serde_yaml::from_str::<Box<dyn BlockSpec>>(&format!("{FLAT}lobe: 3\n")).is_err());
        assert!(serde_yaml::from_str::<Box<dyn BlockSpec>>(&FLAT.replace("flat_tappet", "sliding_block")).is_err());
    }

    #[test]
    fn hotter_oil_thinner_film_and_viscosity_reaches_the_contact() {
        let mut b = build(FLAT).unwrap();
        let cold = outputs_of(b.as_mut(), &[], &[-0.5, 200.0, 313.15, f64::NAN], 0.0);
        let hot = outputs_of(b.as_mut(), &[], &[-0.5, 200.0, 393.15, f64::NAN], 0.0);
        assert!(cold["film_thickness"] > hot["film_thickness"]);
        assert!(cold["film_ratio"] > hot["film_ratio"]);
        // Open input: the operating point's 90 degC.
        let op = kinematic(b.as_mut(), -0.5, 200.0);
        let at90 = outputs_of(b.as_mut(), &[], &[-0.5, 200.0, 363.15, f64::NAN], 0.0);
        assert_eq!(op["film_thickness"], at90["film_thickness"]);
    }

    #[test]
    fn schema_and_yaml_round_trip() {
        let schema = (TYPE.schema)(&mut schemars::SchemaGenerator::default());
        let text = serde_json::to_string(&schema).unwrap();
        for field in ["follower", "lift_table", "lift_polynomial", "spring_preload", "penalty", "valve_guide"] {
            assert!(text.contains(&format!("\"{field}\"")), "{field}");
        }
        for yaml in [TYPE.example.to_string(), format!("{FLAT}{PENALTY}valve_head_area: 5 cm2\n")] {
            let spec: Box<dyn BlockSpec> = serde_yaml::from_str(&yaml).unwrap();
            let printed = serde_yaml::to_string(&spec).unwrap();
            assert!(printed.starts_with("type: valve_train"), "{printed}");
            let again: Box<dyn BlockSpec> = serde_yaml::from_str(&printed).unwrap();
            assert_eq!(serde_yaml::to_string(&again).unwrap(), printed);
            assert!(build(&printed).is_ok(), "{printed}");
        }
    }
}
