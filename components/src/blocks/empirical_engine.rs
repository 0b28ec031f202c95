//! Empirical whole-engine friction block (`type: empirical_engine`): the friction of a whole
//! engine from a correlation on its geometry and operating point, so that an empirical estimate
//! sits next to the physical blocks of the same engine in one model.
//!
//! `model` picks the correlation ([`crate::physics::empirical`]); each reads its own parameters
//! from the mapping of its name, so several may be kept and switched with one field:
//! - `pnh`: Patton-Nitschke-Heywood as modified by Sandoval (003 app. A-2): crankshaft,
//!   reciprocating (with and without gas loading), valvetrain by mechanism (003 table 4.2) and
//!   auxiliaries, the hydrodynamic terms scaled by `sqrt(nu/nu_0)` with the model's oil (003 eqs
//!   3-6); pumping is reported as the diagnostic `pumping_mep`, not as friction.
//! - `chen_flynn`: `FMEP = FMEP_const + C_1 PCP + C_2 c_p + C_3 c_p^2` (001 ch 4.1.1).
//! - `schwarzmeier_reulein`: the difference to a measured reference point (001 ch 4.1.2).
//!
//! The block has one friction-power output per group ([`PortDef::group_friction_power`]):
//! `P = fmep V_d n / n_R` (V_d the engine's displacement, n in rev/s, n_R = strokes / 2). PNH
//! reports its four groups; Chen-Flynn and Schwarzmeier-Reulein give a whole-engine FMEP
//! without a breakdown by part, which goes to the group `total_group` (default
//! `power_cylinder`), the other outputs reading 0. `drag_torque` is the total friction power
//! over the crank speed, for the crankshaft's summing `drag_torque` input.

use std::f64::consts::PI;
use std::sync::Arc;

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::{Deserialize, Serialize};

use crate::block::BlockType;
use crate::block::{
    require_non_negative, require_positive, show, Block, BlockError, BlockSpec, BlockWarning, BuildContext, BuildError,
    FrictionGroup, Inputs, Interface, Outputs, Quantity, StepContext,
};
use crate::physics::empirical::{
    displacement, fmep_to_power, mean_piston_speed, pnh_fmep, viscosity_scaling, ChenFlynn, FollowerType, PnhEngine,
    PnhOperatingPoint, SchwarzmeierReulein, SchwarzmeierReuleinState, ValvetrainConstants, ValvetrainMechanism,
    PNH_REFERENCE_VISCOSITY,
};
use crate::physics::oil::Oil;
use crate::units::{AngularVelocity, KinematicViscosity, Length, Pressure, Ratio, Temperature};

/// The correlation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum EmpiricalModel {
    /// Patton-Nitschke-Heywood as modified by Sandoval (003 app. A-2); parameters under `pnh`.
    Pnh,
    /// Chen-Flynn (001 ch 4.1.1); parameters under `chen_flynn`.
    ChenFlynn,
    /// Schwarzmeier-Reulein (001 ch 4.1.2); parameters under `schwarzmeier_reulein`.
    SchwarzmeierReulein,
}

impl EmpiricalModel {
    fn name(self) -> &'static str {
        match self {
            EmpiricalModel::Pnh => "pnh",
            EmpiricalModel::ChenFlynn => "chen_flynn",
            EmpiricalModel::SchwarzmeierReulein => "schwarzmeier_reulein",
        }
    }
}

/// Valvetrain configuration of 003 table 4.2.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Valvetrain {
    /// Single overhead cam, finger followers (C_ff 600, C_rf 0.0227, C_oh 0.2, C_om 42.8).
    SohcFingerFollower,
    /// Single overhead cam, rocker arms (400, 0.0151, 0.5, 21.4).
    SohcRockerArm,
    /// Single overhead cam, direct acting (200, 0.0076, 0.5, 10.7).
    SohcDirectActing,
    /// Double overhead cam, finger followers (600, 0.0227, 0.2, 25.8; Sandoval's fit).
    DohcFingerFollower,
    /// Double overhead cam, direct acting (133, 0.0050, 0.5, 10.7).
    DohcDirectActing,
    /// Cam in block with pushrods (400, 0.0151, 0.5, 32.1; roller constant: see the physics docs).
    Ohv,
}

impl Valvetrain {
    fn mechanism(self) -> ValvetrainMechanism {
        match self {
            Valvetrain::SohcFingerFollower => ValvetrainMechanism::SohcFingerFollower,
            Valvetrain::SohcRockerArm => ValvetrainMechanism::SohcRockerArm,
            Valvetrain::SohcDirectActing => ValvetrainMechanism::SohcDirectActing,
            Valvetrain::DohcFingerFollower => ValvetrainMechanism::DohcFingerFollower,
            Valvetrain::DohcDirectActing => ValvetrainMechanism::DohcDirectActing,
            Valvetrain::Ohv => ValvetrainMechanism::Ohv,
        }
    }
}

/// Cam follower type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Follower {
    /// Sliding followers (buckets, flat tappets, sliding fingers): the mixed-lubrication term.
    Flat,
    /// Roller followers: the rolling-contact term.
    Roller,
}

/// Valvetrain constants replacing those of table 4.2, in the correlation's units (kPa, mm,
/// rev/min), e.g. fitted to a measured valvetrain as Sandoval did for his DOHC engine.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ValvetrainConstantsSpec {
    /// C_ff of the flat-follower term `C_ff (1 + 500/N) n_v / (S n_c)` (kPa mm).
    pub flat_follower: f64,
    /// C_rf of the roller-follower term `C_rf N n_v / (S n_c)` (kPa mm min).
    pub roller_follower: f64,
    /// C_oh of the oscillating hydrodynamic term `C_oh s_mu L_v^1.5 N^0.5 n_v / (B S n_c)`.
    pub oscillating_hydrodynamic: f64,
    /// C_om of the oscillating mixed term `C_om (1 + 500/N) L_v n_v / (S n_c)` (kPa).
    pub oscillating_mixed: f64,
}

fn default_ambient_pressure() -> Pressure {
    Pressure(101_325.0)
}
fn default_one() -> Ratio {
    Ratio(1.0)
}
fn default_reference_viscosity() -> KinematicViscosity {
    KinematicViscosity(PNH_REFERENCE_VISCOSITY)
}
fn default_injection_speed_coefficient() -> f64 {
    0.012
}
fn default_total_group() -> FrictionGroup {
    FrictionGroup::PowerCylinder
}
fn default_oil() -> String {
    "oil".to_string()
}

/// Parameters of the `pnh` model (003 app. A-1 symbols in brackets).
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PnhSpec {
    /// Number of main bearings [n_b].
    pub main_bearings: u32,
    /// Main bearing (journal) diameter [D_b].
    pub main_bearing_diameter: Length,
    /// Main bearing length [L_b].
    pub main_bearing_length: Length,
    /// Con-rod (big-end) bearing diameter (the D_b of the con-rod bearing term of 003 eq 8.b).
    pub rod_bearing_diameter: Length,
    /// Con-rod bearing length (the L_b of 003 eq 8.b).
    pub rod_bearing_length: Length,
    /// Number of con-rod bearings (the n_b of 003 eq 8.b); default: one per cylinder.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rod_bearings: Option<u32>,
    /// Number of camshaft bearings of the engine (the n_b of 003 eq 10.b).
    pub camshaft_bearings: u32,
    /// Valvetrain configuration, which sets the constants of 003 table 4.2.
    pub valvetrain: Valvetrain,
    /// Cam follower type: `flat` or `roller` (selects the follower term of 003 eq 10.b).
    pub follower: Follower,
    /// Intake valves per cylinder (the valvetrain terms use the engine's total n_v).
    pub intake_valves_per_cylinder: u32,
    /// Exhaust valves per cylinder.
    pub exhaust_valves_per_cylinder: u32,
    /// Intake valve diameter [D_v; r_i = D_v / B] (pumping, 003 eq 12).
    pub intake_valve_diameter: Length,
    /// Exhaust valve diameter [r_e = D_v / B] (pumping, 003 eq 13).
    pub exhaust_valve_diameter: Length,
    /// Maximum valve lift [L_v].
    pub max_valve_lift: Length,
    /// Compression ratio [r_c], more than 1 (ring gas loading, 003 eq 9.b).
    pub compression_ratio: Ratio,
    /// Intake manifold pressure [p_i], absolute, when the `intake_pressure` input is open;
    /// default: the ambient pressure (wide open throttle, naturally aspirated).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intake_pressure: Option<Pressure>,
    /// Atmospheric pressure [p_a]; default 101.325 kPa.
    #[serde(default = "default_ambient_pressure")]
    pub ambient_pressure: Pressure,
    /// Piston ring tension ratio [F_t/F_to] to the rings of Patton's engines (003 eq 8.b, 9.b);
    /// default 1.
    #[serde(default = "default_one")]
    pub ring_tension_ratio: Ratio,
    /// Piston (liner) roughness constant [C_r] (003 eq 8.b); default 1 (Patton's engines).
    #[serde(default = "default_one")]
    pub roughness_constant: Ratio,
    /// Reference kinematic viscosity nu_0 of the viscosity scaling sqrt(nu/nu_0) (003 eq 4);
    /// default 10.6 cSt, Patton's 10W-30 at 90 degC.
    #[serde(default = "default_reference_viscosity")]
    pub reference_viscosity: KinematicViscosity,
    /// Valvetrain constants replacing those of `valvetrain` (table 4.2); default: the table's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub valvetrain_constants: Option<ValvetrainConstantsSpec>,
}

/// Coefficients of the `chen_flynn` model (001 ch 4.1.1: FMEP = FMEP_const + C_1 PCP + C_2 c_p
/// + C_3 c_p^2). 001 gives the form only: the coefficients are fitted to the engine.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ChenFlynnSpec {
    /// FMEP_const.
    pub constant: Pressure,
    /// C_1, on the peak cylinder pressure (dimensionless).
    pub peak_pressure_factor: Ratio,
    /// C_2, on the mean piston speed: Pa per m/s (bare SI number).
    pub piston_speed_factor: f64,
    /// C_3, on the mean piston speed squared: Pa per (m/s)^2 (bare SI number).
    pub piston_speed_squared_factor: f64,
    /// Peak cylinder pressure of the cycle (absolute) when the `peak_pressure` input is open.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub peak_pressure: Option<Pressure>,
}

/// Parameters of the `schwarzmeier_reulein` model (001 ch 4.1.2): a measured reference point x
/// and the coefficients C1..C6. SI throughout: speeds in rev/s, temperatures in K, pressures in
/// Pa, the bearing diameter in m; each C_i makes its term a pressure in Pa. 001 gives no values
/// of C1..C6.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SchwarzmeierReuleinSpec {
    /// fmep_x measured at the reference point.
    pub reference_fmep: Pressure,
    /// Engine speed n_x of the reference point (its mean piston speed c_mx follows from the
    /// stroke).
    pub reference_speed: AngularVelocity,
    /// Mean effective pressure (load) mep_x of the reference point, e.g. its IMEP.
    pub reference_mean_effective_pressure: Pressure,
    /// Oil temperature T_oilx of the reference point.
    pub reference_oil_temperature: Temperature,
    /// Cylinder liner temperature T_cylx of the reference point.
    pub reference_liner_temperature: Temperature,
    /// Bearing diameter d of the (d n)^2 bearing term (the main bearings').
    pub bearing_diameter: Length,
    /// C1, piston: `C1 (c_m/T_cyl^1.68 - ...)`, Pa K^1.68 s/m.
    pub c1: f64,
    /// C2, load at the liner: `C2 (mep/T_cyl^1.68 - ...)`, K^1.68.
    pub c2: f64,
    /// C3, bearings: `C3 ((d n)^2/T_oil^1.49 - ...)`, Pa K^1.49 s^2/m^2.
    pub c3: f64,
    /// C4, injection pump: `C4 ((1 + k c_m) mep^1.35 - ...)`, Pa^-0.35.
    pub c4: f64,
    /// C5, ancillaries: `C5 (n^2 - n_x^2)`, Pa s^2.
    pub c5: f64,
    /// C6, load in the oil: `C6 (mep/T_oil^1.49 - ...)`, K^1.49.
    pub c6: f64,
    /// k of the injection-pump factor (1 + k c_m), s/m. 001 prints 0.012 for the operating point
    /// and 0.0012 for the reference point; one value must serve both. Default 0.012.
    #[serde(default = "default_injection_speed_coefficient")]
    pub injection_speed_coefficient: f64,
    /// Mean effective pressure (load) at the operating point when the `mean_effective_pressure`
    /// input is open.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mean_effective_pressure: Option<Pressure>,
    /// Cylinder liner temperature T_cyl when the `liner_temperature` input is open; default: the
    /// oil temperature.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub liner_temperature: Option<Temperature>,
}

/// An empirical whole-engine friction model.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EmpiricalEngineSpec {
    /// The correlation: `pnh`, `chen_flynn` or `schwarzmeier_reulein`; it reads the parameters
    /// under its own name.
    pub model: EmpiricalModel,
    /// Cylinder bore B.
    pub bore: Length,
    /// Stroke S.
    pub stroke: Length,
    /// Number of cylinders n_c.
    pub cylinders: u32,
    /// Parameters of `model: pnh`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pnh: Option<PnhSpec>,
    /// Parameters of `model: chen_flynn`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub chen_flynn: Option<ChenFlynnSpec>,
    /// Parameters of `model: schwarzmeier_reulein`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub schwarzmeier_reulein: Option<SchwarzmeierReuleinSpec>,
    /// Group that receives the whole-engine FMEP of `chen_flynn` and `schwarzmeier_reulein`,
    /// which have no breakdown by part; default `power_cylinder`. Not used by `pnh`.
    #[serde(default = "default_total_group")]
    pub total_group: FrictionGroup,
    /// Name of the `oil` block whose viscosity scales the `pnh` hydrodynamic terms.
    #[serde(default = "default_oil")]
    pub oil: String,
}

crate::ports! {
    inputs {
        crank_speed: input(Quantity::AngularVelocity, "crankshaft speed, > 0"),
        oil_temperature: optional(Quantity::Temperature, f64::NAN, "oil temperature (pnh viscosity, schwarzmeier_reulein T_oil); open = the operating point's"),
        peak_pressure: optional(Quantity::Pressure, f64::NAN, "peak cylinder pressure of the cycle, absolute (chen_flynn); open = the parameter chen_flynn.peak_pressure"),
        intake_pressure: optional(Quantity::Pressure, f64::NAN, "intake manifold pressure, absolute (pnh); open = the parameter pnh.intake_pressure"),
        mean_effective_pressure: optional(Quantity::Pressure, f64::NAN, "mean effective pressure, the load (schwarzmeier_reulein); open = its parameter"),
        liner_temperature: optional(Quantity::Temperature, f64::NAN, "cylinder liner temperature (schwarzmeier_reulein); open = its parameter or the oil temperature"),
    }
    outputs {
        crankshaft: group_friction_power(FrictionGroup::Crankshaft, "friction power of the crankshaft group: main bearings and seals (pnh 003 eq 7.b)"),
        power_cylinder: group_friction_power(FrictionGroup::PowerCylinder, "friction power of the power-cylinder group: pistons, rings, con-rod bearings, gas loading (pnh 003 eqs 8.b, 9.b)"),
        valvetrain: group_friction_power(FrictionGroup::Valvetrain, "friction power of the valvetrain group (pnh 003 eq 10.b)"),
        auxiliaries: group_friction_power(FrictionGroup::Auxiliaries, "friction power of the auxiliaries: oil and water pump, alternator (pnh 003 eq 11)"),
        drag_torque: output(Quantity::Torque, "total friction power / crank_speed: the torque the crankshaft supplies for these losses"),
        fmep_crankshaft: diagnostic(Quantity::Pressure, "FMEP of the crankshaft group"),
        fmep_reciprocating: diagnostic(Quantity::Pressure, "FMEP of the power-cylinder group (003's reciprocating friction, with gas loading)"),
        fmep_gas_loading: diagnostic(Quantity::Pressure, "the gas-pressure loading part of fmep_reciprocating (pnh 003 eq 9.b; NaN for the other models)"),
        fmep_valvetrain: diagnostic(Quantity::Pressure, "FMEP of the valvetrain group"),
        fmep_auxiliaries: diagnostic(Quantity::Pressure, "FMEP of the auxiliaries group"),
        fmep_total: diagnostic(Quantity::Pressure, "FMEP of the whole engine (no pumping)"),
        pumping_mep: diagnostic(Quantity::Pressure, "pumping mean effective pressure, intake and exhaust (pnh 003 eqs 12-13; NaN for the other models)"),
        viscosity_scaling: diagnostic(Quantity::Dimensionless, "sqrt(nu/nu_0) of the pnh hydrodynamic terms (003 eq 4; NaN for the other models)"),
        mean_piston_speed: diagnostic(Quantity::Velocity, "mean piston speed 2 S n"),
    }
}

/// Catalogue entry.
pub const TYPE: BlockType = BlockType {
    tag: "empirical_engine",
    summary: "Whole-engine friction from an empirical correlation: PNH (modified), Chen-Flynn, Schwarzmeier-Reulein",
    sources: "pnh: Patton-Nitschke-Heywood modified by Sandoval (003 app. A-2, eqs 3-13, table 4.2); chen_flynn and \
              schwarzmeier_reulein (001 ch 4.1)",
    fidelities: &[],
    default_group: None,
    ports: PORTS,
    example: "type: empirical_engine
model: pnh
bore: 90.2 mm
stroke: 105.8 mm
cylinders: 8
pnh:
  main_bearings: 5
  main_bearing_diameter: 67.5 mm
  main_bearing_length: 20 mm
  rod_bearing_diameter: 53 mm
  rod_bearing_length: 17 mm
  camshaft_bearings: 10
  valvetrain: sohc_direct_acting
  follower: flat
  intake_valves_per_cylinder: 1
  exhaust_valves_per_cylinder: 1
  intake_valve_diameter: 44.5 mm
  exhaust_valve_diameter: 34 mm
  max_valve_lift: 10 mm
  compression_ratio: 9.0
",
    schema,
    roles: crate::block::Roles { teardown: crate::block::Teardown::Kept, ..crate::block::Roles::PLAIN },
};

fn schema(g: &mut SchemaGenerator) -> Schema {
    <EmpiricalEngineSpec as JsonSchema>::json_schema(g)
}

/// Check a count is at least `min`.
fn require_count(param: &str, value: u32, min: u32) -> Result<f64, BuildError> {
    if value >= min {
        Ok(f64::from(value))
    } else {
        Err(BuildError::param(param, format!("must be at least {min}, got {value}")).valid(format!("a count >= {min}")))
    }
}

/// Check a coefficient is finite.
fn require_finite(param: &str, value: f64) -> Result<f64, BuildError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(BuildError::param(param, format!("must be a finite number, got {value}")).valid("a finite number"))
    }
}

/// Check `value` (a length) is below the bore.
fn require_below_bore(param: &str, value: f64, bore: f64) -> Result<f64, BuildError> {
    let value = require_positive(param, value)?;
    if value < bore {
        Ok(value)
    } else {
        Err(BuildError::param(param, format!("{} m is not smaller than the bore {} m", show(value), show(bore)))
            .valid("a valve diameter smaller than the bore"))
    }
}

impl PnhSpec {
    fn build(&self, bore: f64, stroke: f64, cylinders: u32, oil: Arc<Oil>) -> Result<Model, BuildError> {
        let valvetrain = match &self.valvetrain_constants {
            None => self.valvetrain.mechanism().constants(),
            Some(c) => ValvetrainConstants {
                flat_follower: require_non_negative("pnh.valvetrain_constants.flat_follower", c.flat_follower)?,
                roller_follower: require_non_negative("pnh.valvetrain_constants.roller_follower", c.roller_follower)?,
                oscillating_hydrodynamic: require_non_negative(
                    "pnh.valvetrain_constants.oscillating_hydrodynamic",
                    c.oscillating_hydrodynamic,
                )?,
                oscillating_mixed: require_non_negative(
                    "pnh.valvetrain_constants.oscillating_mixed",
                    c.oscillating_mixed,
                )?,
            },
        };
        let compression_ratio = self.compression_ratio.si();
        if !(compression_ratio.is_finite() && compression_ratio > 1.0) {
            return Err(BuildError::param(
                "pnh.compression_ratio",
                format!("must exceed 1, got {}", show(compression_ratio)),
            )
            .valid("a ratio > 1 (spark ignition 8-13)"));
        }
        let ambient_pressure = require_positive("pnh.ambient_pressure", self.ambient_pressure.si())?;
        let intake_pressure = match self.intake_pressure {
            Some(p) => require_positive("pnh.intake_pressure", p.si())?,
            None => ambient_pressure,
        };
        let engine = PnhEngine {
            bore,
            stroke,
            cylinders: f64::from(cylinders),
            main_bearings: require_count("pnh.main_bearings", self.main_bearings, 1)?,
            main_bearing_diameter: require_positive("pnh.main_bearing_diameter", self.main_bearing_diameter.si())?,
            main_bearing_length: require_positive("pnh.main_bearing_length", self.main_bearing_length.si())?,
            rod_bearings: require_count("pnh.rod_bearings", self.rod_bearings.unwrap_or(cylinders), 1)?,
            rod_bearing_diameter: require_positive("pnh.rod_bearing_diameter", self.rod_bearing_diameter.si())?,
            rod_bearing_length: require_positive("pnh.rod_bearing_length", self.rod_bearing_length.si())?,
            camshaft_bearings: f64::from(self.camshaft_bearings),
            intake_valves_per_cylinder: require_count(
                "pnh.intake_valves_per_cylinder",
                self.intake_valves_per_cylinder,
                1,
            )?,
            exhaust_valves_per_cylinder: require_count(
                "pnh.exhaust_valves_per_cylinder",
                self.exhaust_valves_per_cylinder,
                1,
            )?,
            intake_valve_diameter: require_below_bore(
                "pnh.intake_valve_diameter",
                self.intake_valve_diameter.si(),
                bore,
            )?,
            exhaust_valve_diameter: require_below_bore(
                "pnh.exhaust_valve_diameter",
                self.exhaust_valve_diameter.si(),
                bore,
            )?,
            max_valve_lift: require_positive("pnh.max_valve_lift", self.max_valve_lift.si())?,
            compression_ratio,
            valvetrain,
            follower: match self.follower {
                Follower::Flat => FollowerType::Flat,
                Follower::Roller => FollowerType::Roller,
            },
            ring_tension_ratio: require_non_negative("pnh.ring_tension_ratio", self.ring_tension_ratio.si())?,
            roughness_constant: require_non_negative("pnh.roughness_constant", self.roughness_constant.si())?,
        };
        Ok(Model::Pnh {
            engine,
            intake_pressure,
            ambient_pressure,
            reference_viscosity: require_positive("pnh.reference_viscosity", self.reference_viscosity.si())?,
            oil,
        })
    }
}

impl ChenFlynnSpec {
    fn build(&self) -> Result<Model, BuildError> {
        let correlation = ChenFlynn {
            constant: require_finite("chen_flynn.constant", self.constant.si())?,
            peak_pressure_factor: require_finite("chen_flynn.peak_pressure_factor", self.peak_pressure_factor.si())?,
            piston_speed_factor: require_finite("chen_flynn.piston_speed_factor", self.piston_speed_factor)?,
            piston_speed_squared_factor: require_finite(
                "chen_flynn.piston_speed_squared_factor",
                self.piston_speed_squared_factor,
            )?,
        };
        let peak_pressure = match self.peak_pressure {
            Some(p) => require_positive("chen_flynn.peak_pressure", p.si())?,
            None => f64::NAN,
        };
        Ok(Model::ChenFlynn { correlation, peak_pressure })
    }
}

impl SchwarzmeierReuleinSpec {
    fn build(&self, stroke: f64) -> Result<Model, BuildError> {
        const P: &str = "schwarzmeier_reulein.";
        let param = |name: &str| format!("{P}{name}");
        let reference_speed = require_positive(&param("reference_speed"), self.reference_speed.si())?;
        let c = [self.c1, self.c2, self.c3, self.c4, self.c5, self.c6];
        let mut coefficients = [0.0; 6];
        for (i, (slot, value)) in coefficients.iter_mut().zip(c).enumerate() {
            *slot = require_finite(&param(&format!("c{}", i + 1)), value)?;
        }
        let correlation = SchwarzmeierReulein {
            reference_fmep: require_positive(&param("reference_fmep"), self.reference_fmep.si())?,
            reference: SchwarzmeierReuleinState {
                speed: reference_speed / (2.0 * PI),
                mean_piston_speed: mean_piston_speed(stroke, reference_speed),
                mean_effective_pressure: require_non_negative(
                    &param("reference_mean_effective_pressure"),
                    self.reference_mean_effective_pressure.si(),
                )?,
                oil_temperature: require_positive(
                    &param("reference_oil_temperature"),
                    self.reference_oil_temperature.si(),
                )?,
                liner_temperature: require_positive(
                    &param("reference_liner_temperature"),
                    self.reference_liner_temperature.si(),
                )?,
            },
            bearing_diameter: require_positive(&param("bearing_diameter"), self.bearing_diameter.si())?,
            coefficients,
            injection_speed_coefficient: require_finite(
                &param("injection_speed_coefficient"),
                self.injection_speed_coefficient,
            )?,
        };
        let mean_effective_pressure = match self.mean_effective_pressure {
            Some(p) => require_non_negative(&param("mean_effective_pressure"), p.si())?,
            None => f64::NAN,
        };
        let liner_temperature = match self.liner_temperature {
            Some(t) => require_positive(&param("liner_temperature"), t.si())?,
            None => f64::NAN,
        };
        Ok(Model::SchwarzmeierReulein { correlation, mean_effective_pressure, liner_temperature })
    }
}

impl EmpiricalEngineSpec {
    fn missing(&self) -> BuildError {
        let name = self.model.name();
        BuildError::param(name, format!("`model: {name}` needs its parameters under `{name}:`"))
            .valid(format!("a mapping `{name}:` with the parameters of the model (`tribograph list empirical_engine`)"))
    }

    fn validate(&self, ctx: &BuildContext<'_>) -> Result<EmpiricalEngine, BuildError> {
        let bore = require_positive("bore", self.bore.si())?;
        let stroke = require_positive("stroke", self.stroke.si())?;
        let cylinders = require_count("cylinders", self.cylinders, 1)?;
        let strokes = ctx.strokes;
        if strokes != 2 && strokes != 4 {
            return Err(BuildError::block(format!("an engine has 2 or 4 strokes per cycle, this one {strokes}")));
        }
        let model = match self.model {
            EmpiricalModel::Pnh => {
                let spec = self.pnh.as_ref().ok_or_else(|| self.missing())?;
                if strokes != 4 {
                    return Err(BuildError::param(
                        "model",
                        format!("the pnh correlation is calibrated on four-stroke engines; this engine has {strokes} strokes"),
                    )
                    .valid("chen_flynn or schwarzmeier_reulein for a two-stroke engine"));
                }
                let oil = ctx.oil("oil", &self.oil)?;
                spec.build(bore, stroke, self.cylinders, oil)?
            }
            EmpiricalModel::ChenFlynn => self.chen_flynn.as_ref().ok_or_else(|| self.missing())?.build()?,
            EmpiricalModel::SchwarzmeierReulein => {
                self.schwarzmeier_reulein.as_ref().ok_or_else(|| self.missing())?.build(stroke)?
            }
        };
        let interface = Interface::new(&PORTS).single_section();
        let group_output = |g: FrictionGroup| match g {
            FrictionGroup::Crankshaft => interface.output(OUT.crankshaft),
            FrictionGroup::PowerCylinder => interface.output(OUT.power_cylinder),
            FrictionGroup::Valvetrain => interface.output(OUT.valvetrain),
            FrictionGroup::Auxiliaries => interface.output(OUT.auxiliaries),
        };
        let ports = Ports {
            crank_speed: interface.input(IN.crank_speed),
            oil_temperature: interface.input(IN.oil_temperature),
            peak_pressure: interface.input(IN.peak_pressure),
            intake_pressure: interface.input(IN.intake_pressure),
            mean_effective_pressure: interface.input(IN.mean_effective_pressure),
            liner_temperature: interface.input(IN.liner_temperature),
            group_power: FrictionGroup::ALL.map(group_output),
            drag_torque: interface.output(OUT.drag_torque),
            fmep_group: [
                interface.output(OUT.fmep_crankshaft),
                interface.output(OUT.fmep_reciprocating),
                interface.output(OUT.fmep_valvetrain),
                interface.output(OUT.fmep_auxiliaries),
            ],
            fmep_gas_loading: interface.output(OUT.fmep_gas_loading),
            fmep_total: interface.output(OUT.fmep_total),
            pumping_mep: interface.output(OUT.pumping_mep),
            viscosity_scaling: interface.output(OUT.viscosity_scaling),
            mean_piston_speed: interface.output(OUT.mean_piston_speed),
        };
        Ok(EmpiricalEngine {
            interface,
            ports,
            model,
            stroke,
            displacement: displacement(bore, stroke, cylinders),
            strokes,
            total_group: self.total_group,
            temperature_warned: false,
            warnings: Vec::new(),
        })
    }
}

#[typetag::serde(name = "empirical_engine")]
impl BlockSpec for EmpiricalEngineSpec {
    fn build(&self, ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        Ok(Box::new(self.validate(ctx)?))
    }

    fn oil_ref(&self) -> Option<&str> {
        (self.model == EmpiricalModel::Pnh).then_some(self.oil.as_str())
    }
}

/// Port indices, looked up once at build.
#[derive(Clone, Copy, Debug)]
struct Ports {
    crank_speed: usize,
    oil_temperature: usize,
    peak_pressure: usize,
    intake_pressure: usize,
    mean_effective_pressure: usize,
    liner_temperature: usize,
    /// Friction-power output of each group, in [`FrictionGroup::ALL`] order.
    group_power: [usize; 4],
    drag_torque: usize,
    /// FMEP diagnostic of each group, in [`FrictionGroup::ALL`] order.
    fmep_group: [usize; 4],
    fmep_gas_loading: usize,
    fmep_total: usize,
    pumping_mep: usize,
    viscosity_scaling: usize,
    mean_piston_speed: usize,
}

/// The correlation with its parameters, SI.
#[derive(Debug)]
enum Model {
    Pnh {
        engine: PnhEngine,
        /// Fallback of the `intake_pressure` input, Pa.
        intake_pressure: f64,
        ambient_pressure: f64,
        reference_viscosity: f64,
        oil: Arc<Oil>,
    },
    ChenFlynn {
        correlation: ChenFlynn,
        /// Fallback of the `peak_pressure` input, Pa (NaN: none).
        peak_pressure: f64,
    },
    SchwarzmeierReulein {
        correlation: SchwarzmeierReulein,
        /// Fallback of the `mean_effective_pressure` input, Pa (NaN: none).
        mean_effective_pressure: f64,
        /// Fallback of the `liner_temperature` input, K (NaN: the oil temperature).
        liner_temperature: f64,
    },
}

/// Range of oil and coolant temperatures of the Schwarzmeier-Reulein model (001 ch 4.1.2), K.
const SCHWARZMEIER_REULEIN_TEMPERATURES: (f64, f64) = (293.0, 400.0);

/// What one evaluation gives, Pa (NaN where a model has no such value).
struct Evaluation {
    /// FMEP of each group, in [`FrictionGroup::ALL`] order.
    groups: [f64; 4],
    gas_loading: f64,
    pumping: f64,
    viscosity_scaling: f64,
}

/// The built block.
pub struct EmpiricalEngine {
    interface: Interface,
    ports: Ports,
    model: Model,
    stroke: f64,
    displacement: f64,
    strokes: u32,
    total_group: FrictionGroup,
    temperature_warned: bool,
    warnings: Vec<BlockWarning>,
}

fn group_index(group: FrictionGroup) -> usize {
    FrictionGroup::ALL.iter().position(|&g| g == group).expect("every group is in ALL")
}

impl EmpiricalEngine {
    fn evaluate(
        &mut self,
        crank_speed: f64,
        oil_temperature: f64,
        inputs: &Inputs<'_>,
    ) -> Result<Evaluation, BlockError> {
        let piston_speed = mean_piston_speed(self.stroke, crank_speed);
        let total_index = group_index(self.total_group);
        let whole_engine = |fmep: f64| {
            let mut groups = [0.0; 4];
            groups[total_index] = fmep;
            groups
        };
        match &self.model {
            Model::Pnh { engine, intake_pressure, ambient_pressure, reference_viscosity, oil } => {
                let nu = oil.vogel.kinematic_viscosity(oil_temperature) * oil.high_shear_ratio;
                let scaling = viscosity_scaling(nu, *reference_viscosity);
                if !scaling.is_finite() {
                    return Err(BlockError::new(format!(
                        "oil `{}` has no finite viscosity at {} K",
                        oil.name,
                        show(oil_temperature)
                    )));
                }
                let intake_pressure = inputs.get_or(self.ports.intake_pressure, *intake_pressure);
                if !(intake_pressure > 0.0 && intake_pressure.is_finite()) {
                    return Err(BlockError::new(format!(
                        "intake pressure {} Pa: an absolute pressure > 0 is needed",
                        show(intake_pressure)
                    )));
                }
                let op = PnhOperatingPoint {
                    crank_speed,
                    intake_pressure,
                    ambient_pressure: *ambient_pressure,
                    viscosity_scaling: scaling,
                };
                let t = pnh_fmep(engine, &op);
                Ok(Evaluation {
                    groups: [t.crankshaft(), t.reciprocating(), t.valvetrain(), t.auxiliaries],
                    gas_loading: t.gas_loading(),
                    pumping: t.pumping(),
                    viscosity_scaling: scaling,
                })
            }
            Model::ChenFlynn { correlation, peak_pressure } => {
                let peak = inputs.get_or(self.ports.peak_pressure, *peak_pressure);
                if peak.is_nan() {
                    return Err(BlockError::new(
                        "chen_flynn needs a peak cylinder pressure: connect the `peak_pressure` input or set \
                         chen_flynn.peak_pressure",
                    ));
                }
                let fmep = correlation.fmep(peak, piston_speed);
                Ok(Evaluation {
                    groups: whole_engine(fmep),
                    gas_loading: f64::NAN,
                    pumping: f64::NAN,
                    viscosity_scaling: f64::NAN,
                })
            }
            Model::SchwarzmeierReulein { correlation, mean_effective_pressure, liner_temperature } => {
                let mep = inputs.get_or(self.ports.mean_effective_pressure, *mean_effective_pressure);
                if mep.is_nan() {
                    return Err(BlockError::new(
                        "schwarzmeier_reulein needs the mean effective pressure: connect the `mean_effective_pressure` \
                         input or set schwarzmeier_reulein.mean_effective_pressure",
                    ));
                }
                if !(mep >= 0.0 && mep.is_finite()) {
                    return Err(BlockError::new(format!(
                        "mean effective pressure {} Pa: the model needs a load >= 0",
                        show(mep)
                    )));
                }
                let liner = inputs.get_or(self.ports.liner_temperature, *liner_temperature);
                let liner = if liner.is_nan() { oil_temperature } else { liner };
                if !(liner > 0.0 && liner.is_finite()) {
                    return Err(BlockError::new(format!("liner temperature {} K is not a temperature", show(liner))));
                }
                let (lo, hi) = SCHWARZMEIER_REULEIN_TEMPERATURES;
                let in_range = (lo..=hi).contains(&oil_temperature) && (lo..=hi).contains(&liner);
                if !in_range && !self.temperature_warned {
                    self.temperature_warned = true;
                    self.warnings.push(BlockWarning {
                        message: format!(
                            "oil {} K or liner {} K outside the 293-400 K the Schwarzmeier-Reulein model is valid for \
                             (001 ch 4.1.2)",
                            show(oil_temperature),
                            show(liner)
                        ),
                    });
                }
                let state = SchwarzmeierReuleinState {
                    speed: crank_speed / (2.0 * PI),
                    mean_piston_speed: piston_speed,
                    mean_effective_pressure: mep,
                    oil_temperature,
                    liner_temperature: liner,
                };
                Ok(Evaluation {
                    groups: whole_engine(correlation.fmep(&state)),
                    gas_loading: f64::NAN,
                    pumping: f64::NAN,
                    viscosity_scaling: f64::NAN,
                })
            }
        }
    }
}

impl Block for EmpiricalEngine {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    /// A correlation for the whole engine: reported beside the physical breakdown.
    fn is_estimate(&self) -> bool {
        true
    }

    fn compute(
        &mut self,
        _section: usize,
        ctx: &StepContext,
        _x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let crank_speed = inputs.get(self.ports.crank_speed);
        if !(crank_speed > 0.0 && crank_speed.is_finite()) {
            return Err(BlockError::new(format!(
                "crank speed {} rad/s: the empirical engine correlations need a running engine (speed > 0)",
                show(crank_speed)
            )));
        }
        let oil_temperature = inputs.get_or(self.ports.oil_temperature, ctx.operating_point.oil_temperature);
        if !(oil_temperature > 0.0 && oil_temperature.is_finite()) {
            return Err(BlockError::new(format!("oil temperature {} K is not a temperature", show(oil_temperature))));
        }
        let e = self.evaluate(crank_speed, oil_temperature, &inputs)?;
        let mut total_power = 0.0;
        for (i, &fmep) in e.groups.iter().enumerate() {
            if !(fmep >= 0.0 && fmep.is_finite()) {
                return Err(BlockError::new(format!(
                    "{} FMEP {} Pa: the correlation is outside its range here (friction must be >= 0)",
                    FrictionGroup::ALL[i].name(),
                    show(fmep)
                )));
            }
            let power = fmep_to_power(fmep, self.displacement, crank_speed, self.strokes);
            total_power += power;
            outputs.set(self.ports.group_power[i], power);
            outputs.set(self.ports.fmep_group[i], fmep);
        }
        outputs.set(self.ports.drag_torque, total_power / crank_speed);
        outputs.set(self.ports.fmep_gas_loading, e.gas_loading);
        outputs.set(self.ports.fmep_total, e.groups.iter().sum());
        outputs.set(self.ports.pumping_mep, e.pumping);
        outputs.set(self.ports.viscosity_scaling, e.viscosity_scaling);
        outputs.set(self.ports.mean_piston_speed, mean_piston_speed(self.stroke, crank_speed));
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<BlockWarning> {
        std::mem::take(&mut self.warnings)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::block::{EngineMode, OperatingPoint};
    use crate::physics::oil::{grade, LinearDensity, Vogel};
    use crate::test_support::TestBuild;

    const DEG_C: f64 = 273.15;

    fn op() -> OperatingPoint {
        OperatingPoint {
            speed: 2500.0 * PI / 30.0,
            oil_temperature: DEG_C + 90.0,
            mode: EngineMode::Motored,
            load: 1.0,
        }
    }

    /// An oil whose high-shear kinematic viscosity at 90 degC is the PNH reference, 10.6 cSt: the
    /// 10W-30 Vogel temperature law of 003 app. A.2 (theta1 869.72, theta2 104.4 degC) with k
    /// chosen for 10.6 cSt at 90 degC, and no shear thinning.
    fn reference_oil() -> Oil {
        Oil {
            name: "PNH reference 10W-30".into(),
            vogel: Vogel { k: 10.6e-6 / (869.72f64 / 194.4).exp(), theta1: 869.72, theta2: 104.4 },
            density: LinearDensity { rho_ref: 870.0, t_ref: 288.15, alpha: 6.5e-4 },
            high_shear_ratio: 1.0,
            pressure_viscosity: 2.2e-8,
        }
    }

    fn build_full(yaml: &str, oil: Oil, strokes: u32) -> Result<Box<dyn Block>, BuildError> {
        TestBuild::new(yaml).name("friction").operating_point(op()).strokes(strokes).oil("oil", oil).try_build()
    }

    fn build(yaml: &str) -> Result<Box<dyn Block>, BuildError> {
        build_full(yaml, reference_oil(), 4)
    }

    fn build_err(yaml: &str) -> BuildError {
        TestBuild::new(yaml).name("friction").operating_point(op()).oil("oil", reference_oil()).error()
    }

    /// Inputs in port order; NaN = open.
    #[derive(Clone, Copy)]
    struct In {
        crank_speed: f64,
        oil_temperature: f64,
        peak_pressure: f64,
        intake_pressure: f64,
        mean_effective_pressure: f64,
        liner_temperature: f64,
    }

    fn at(rpm: f64) -> In {
        In {
            crank_speed: rpm * PI / 30.0,
            oil_temperature: f64::NAN,
            peak_pressure: f64::NAN,
            intake_pressure: f64::NAN,
            mean_effective_pressure: f64::NAN,
            liner_temperature: f64::NAN,
        }
    }

    fn try_run(block: &mut dyn Block, i: In) -> Result<Vec<(String, f64)>, BlockError> {
        let inputs = [
            i.crank_speed,
            i.oil_temperature,
            i.peak_pressure,
            i.intake_pressure,
            i.mean_effective_pressure,
            i.liner_temperature,
        ];
        let iface = block.interface().clone();
        assert_eq!(iface.inputs.len(), inputs.len());
        let offsets: Vec<usize> = (0..inputs.len()).collect();
        let out_offsets: Vec<usize> = (0..iface.outputs.len()).collect();
        let mut values = vec![f64::NAN; iface.outputs.len()];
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
        let mut outputs = Outputs::new(&mut values, &out_offsets);
        block.compute(0, &ctx, &[], Inputs::new(&inputs, &offsets), &mut outputs)?;
        Ok(iface.outputs.iter().map(|p| p.name.clone()).zip(values).collect())
    }

    fn run(block: &mut dyn Block, i: In) -> impl Fn(&str) -> f64 {
        let out = try_run(block, i).unwrap();
        move |name: &str| out.iter().find(|(n, _)| n == name).unwrap_or_else(|| panic!("no output {name}")).1
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn example_with_the_reference_oil_has_unit_scaling_and_the_physics_fmep() {
        let mut b = build(TYPE.example).unwrap();
        assert_eq!(b.default_group(), None);
        let groups: Vec<_> = b.interface().friction_outputs().iter().map(|&o| b.interface().outputs[o].group).collect();
        assert_eq!(groups, FrictionGroup::ALL.map(Some).to_vec());
        let out = run(b.as_mut(), at(2500.0));
        // The reference oil at 90 degC: sqrt(10.6/10.6) = 1 (003 eq 4).
        assert!((out("viscosity_scaling") - 1.0).abs() < 1e-12, "{}", out("viscosity_scaling"));
        // The physics terms with the example's engine at wide open throttle (p_i = p_a).
        let engine = PnhEngine {
            bore: 0.0902,
            stroke: 0.1058,
            cylinders: 8.0,
            main_bearings: 5.0,
            main_bearing_diameter: 0.0675,
            main_bearing_length: 0.020,
            rod_bearings: 8.0,
            rod_bearing_diameter: 0.053,
            rod_bearing_length: 0.017,
            camshaft_bearings: 10.0,
            intake_valves_per_cylinder: 1.0,
            exhaust_valves_per_cylinder: 1.0,
            intake_valve_diameter: 0.0445,
            exhaust_valve_diameter: 0.034,
            max_valve_lift: 0.010,
            compression_ratio: 9.0,
            valvetrain: ValvetrainMechanism::SohcDirectActing.constants(),
            follower: FollowerType::Flat,
            ring_tension_ratio: 1.0,
            roughness_constant: 1.0,
        };
        let omega = 2500.0 * PI / 30.0;
        let t = pnh_fmep(
            &engine,
            &PnhOperatingPoint {
                crank_speed: omega,
                intake_pressure: 101_325.0,
                ambient_pressure: 101_325.0,
                viscosity_scaling: out("viscosity_scaling"),
            },
        );
        // P = fmep V_d n / 2 with V_d = pi/4 0.0902^2 0.1058 8 m3 and n = 2500/60 rev/s.
        let vd = PI / 4.0 * 0.0902f64.powi(2) * 0.1058 * 8.0;
        let power = |fmep: f64| fmep * vd * (2500.0 / 60.0) / 2.0;
        for (name, fmep_name, fmep) in [
            ("crankshaft", "fmep_crankshaft", t.crankshaft()),
            ("power_cylinder", "fmep_reciprocating", t.reciprocating()),
            ("valvetrain", "fmep_valvetrain", t.valvetrain()),
            ("auxiliaries", "fmep_auxiliaries", t.auxiliaries),
        ] {
            assert!(rel(out(fmep_name), fmep) < 1e-12, "{fmep_name}");
            assert!(rel(out(name), power(fmep)) < 1e-12, "{name}: {} vs {}", out(name), power(fmep));
        }
        assert!(rel(out("fmep_gas_loading"), t.gas_loading()) < 1e-12);
        assert!(rel(out("fmep_total"), t.friction()) < 1e-12);
        assert!(rel(out("pumping_mep"), t.pumping()) < 1e-12);
        assert_eq!(t.intake_manifold, 0.0);
        assert!(rel(out("drag_torque"), power(t.friction()) / omega) < 1e-12);
        assert!(rel(out("mean_piston_speed"), 2.0 * 0.1058 * 2500.0 / 60.0) < 1e-12);
        // A plausible magnitude for a warm 5.4 l at 2500 rpm: 60-120 kPa of friction.
        assert!((60e3..120e3).contains(&out("fmep_total")), "{}", out("fmep_total"));
    }

    #[test]
    fn pnh_reads_oil_temperature_and_intake_pressure_inputs() {
        let mut b = build_full(TYPE.example, grade("SAE 10W-30").unwrap(), 4).unwrap();
        // 10W-30 of 003 app. A.2 at 90 degC: sqrt(9.350775/10.6) = 0.9392276 (physics test).
        let hot = run(b.as_mut(), at(2000.0));
        assert!((hot("viscosity_scaling") - 0.9392276287965682).abs() < 1e-12);
        // At 20 degC (input): sqrt(115.92103/10.6) = 3.306954.
        let cold = run(b.as_mut(), In { oil_temperature: DEG_C + 20.0, ..at(2000.0) });
        assert!((cold("viscosity_scaling") - 3.306954233555587).abs() < 1e-9);
        assert!(cold("fmep_total") > 1.5 * hot("fmep_total"));
        // Part throttle: the manifold vacuum enters pumping, gas loading falls with p_i/p_a.
        let throttled = run(b.as_mut(), In { intake_pressure: 50e3, ..at(2000.0) });
        // Pumping: the vacuum p_a - p_i plus the valve and exhaust terms, which go with (p_i/p_a)^2
        // (003 eqs 12-13) from their wide-open-throttle values.
        let ratio: f64 = 50e3 / 101_325.0;
        let expected = (101_325.0 - 50e3) + hot("pumping_mep") * ratio * ratio;
        assert!(rel(throttled("pumping_mep"), expected) < 1e-12);
        assert!(rel(throttled("fmep_gas_loading"), hot("fmep_gas_loading") * 50e3 / 101_325.0) < 1e-12);
        // Neither pumping nor anything else is friction power beyond the four groups.
        let sum: f64 = ["crankshaft", "power_cylinder", "valvetrain", "auxiliaries"].iter().map(|g| hot(g)).sum();
        assert!(rel(hot("drag_torque") * 2000.0 * PI / 30.0, sum) < 1e-12);
    }

    const CHEN_FLYNN: &str = "type: empirical_engine
model: chen_flynn
bore: 131 mm
stroke: 158 mm
cylinders: 6
chen_flynn:
  constant: 0.4 bar
  peak_pressure_factor: 0.005
  piston_speed_factor: 100
  piston_speed_squared_factor: 20
  peak_pressure: 180 bar
";

    #[test]
    fn chen_flynn_reports_its_total_in_one_group() {
        let mut b = build(CHEN_FLYNN).unwrap();
        let out = run(b.as_mut(), at(1300.0));
        // 001 ch 4.1.1 on the MD13 (physics test): 40000 + 0.005 * 1.8e7 + 100 * 6.846667
        // + 20 * 6.846667^2 = 131622.2036 Pa, all in power_cylinder (default total_group).
        let fmep = 131622.20355555555;
        assert!(rel(out("fmep_total"), fmep) < 1e-12);
        assert!(rel(out("fmep_reciprocating"), fmep) < 1e-12);
        let vd = PI / 4.0 * 0.131f64.powi(2) * 0.158 * 6.0;
        let power = fmep * vd * (1300.0 / 60.0) / 2.0;
        assert!(rel(out("power_cylinder"), power) < 1e-12);
        for g in ["crankshaft", "valvetrain", "auxiliaries"] {
            assert_eq!(out(g), 0.0, "{g}");
        }
        assert!(out("pumping_mep").is_nan() && out("viscosity_scaling").is_nan() && out("fmep_gas_loading").is_nan());
        // The input wins over the parameter: 150 bar instead of 180 bar is 0.005 * 30 bar less.
        let lower = run(b.as_mut(), In { peak_pressure: 150e5, ..at(1300.0) });
        assert!((lower("fmep_total") - (fmep - 0.005 * 30e5)).abs() < 1e-6);
        // Another group, and a two-stroke engine (one revolution per cycle: twice the power).
        let yaml = CHEN_FLYNN.replace("cylinders: 6\n", "cylinders: 6\ntotal_group: crankshaft\n");
        let mut b2 = build_full(&yaml, reference_oil(), 2).unwrap();
        let out2 = run(b2.as_mut(), at(1300.0));
        assert!(rel(out2("crankshaft"), 2.0 * power) < 1e-12);
        assert_eq!(out2("power_cylinder"), 0.0);
        // No oil needed.
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(CHEN_FLYNN).unwrap();
        assert_eq!(spec.oil_ref(), None);
    }

    #[test]
    fn chen_flynn_without_a_peak_pressure_fails_at_run_time() {
        let yaml = CHEN_FLYNN.replace("  peak_pressure: 180 bar\n", "");
        let mut b = build(&yaml).unwrap();
        let e = try_run(b.as_mut(), at(1300.0)).unwrap_err();
        assert!(e.message.contains("peak_pressure"), "{}", e.message);
        assert!(try_run(b.as_mut(), In { peak_pressure: 150e5, ..at(1300.0) }).is_ok());
    }

    const SCHWARZMEIER_REULEIN: &str = "type: empirical_engine
model: schwarzmeier_reulein
bore: 131 mm
stroke: 158 mm
cylinders: 6
schwarzmeier_reulein:
  reference_fmep: 1.5 bar
  reference_speed: 1200 rpm
  reference_mean_effective_pressure: 10 bar
  reference_oil_temperature: 90 degC
  reference_liner_temperature: 120 degC
  bearing_diameter: 108 mm
  c1: 2.0e8
  c2: 300
  c3: 4.0e7
  c4: 1.0e-4
  c5: 5
  c6: 150
  mean_effective_pressure: 15 bar
  liner_temperature: 130 degC
";

    #[test]
    fn schwarzmeier_reulein_matches_the_physics_and_its_reference_point() {
        let mut b = build(SCHWARZMEIER_REULEIN).unwrap();
        // The physics test's operating point: 1800 rpm, 15 bar, oil 373.15 K, liner 403.15 K:
        // fmep = 236508.5588 Pa (hand values there).
        let out = run(b.as_mut(), In { oil_temperature: DEG_C + 100.0, ..at(1800.0) });
        assert!(rel(out("fmep_total"), 236508.55881000758) < 1e-9, "{}", out("fmep_total"));
        assert!(rel(out("fmep_reciprocating"), out("fmep_total")) < 1e-15);
        // At the reference point (inputs override the parameters) it gives fmep_x.
        let reference = run(
            b.as_mut(),
            In {
                oil_temperature: DEG_C + 90.0,
                mean_effective_pressure: 10e5,
                liner_temperature: DEG_C + 120.0,
                ..at(1200.0)
            },
        );
        assert!(rel(reference("fmep_total"), 1.5e5) < 1e-12, "{}", reference("fmep_total"));
        // The first point's liner, 403.15 K, lies outside the 293-400 K of the model: one warning,
        // raised once.
        let warnings = b.take_warnings();
        assert_eq!(warnings.len(), 1);
        assert!(warnings[0].message.contains("403.15"), "{}", warnings[0].message);
        try_run(b.as_mut(), In { oil_temperature: DEG_C + 5.0, ..at(1200.0) }).unwrap();
        assert!(b.take_warnings().is_empty());
        // A fresh block warns for a cold oil.
        let mut cold = build(SCHWARZMEIER_REULEIN).unwrap();
        try_run(cold.as_mut(), In { oil_temperature: DEG_C + 5.0, liner_temperature: DEG_C + 90.0, ..at(1200.0) })
            .unwrap();
        assert_eq!(cold.take_warnings().len(), 1);
    }

    #[test]
    fn schwarzmeier_reulein_liner_defaults_to_the_oil_and_needs_a_load() {
        let yaml = SCHWARZMEIER_REULEIN.replace("  liner_temperature: 130 degC\n", "");
        let mut b = build(&yaml).unwrap();
        let by_default = run(b.as_mut(), at(1500.0));
        let given = run(b.as_mut(), In { liner_temperature: DEG_C + 90.0, ..at(1500.0) });
        assert_eq!(by_default("fmep_total"), given("fmep_total"));
        let yaml = SCHWARZMEIER_REULEIN.replace("  mean_effective_pressure: 15 bar\n", "");
        let mut b = build(&yaml).unwrap();
        let e = try_run(b.as_mut(), at(1500.0)).unwrap_err();
        assert!(e.message.contains("mean_effective_pressure"), "{}", e.message);
        let e = try_run(b.as_mut(), In { mean_effective_pressure: -1e5, ..at(1500.0) }).unwrap_err();
        assert!(e.message.contains("load >= 0"), "{}", e.message);
    }

    #[test]
    fn stopped_engine_and_negative_friction_are_errors() {
        let mut b = build(TYPE.example).unwrap();
        assert!(try_run(b.as_mut(), at(0.0)).is_err());
        assert!(try_run(b.as_mut(), at(-1000.0)).is_err());
        // Chen-Flynn with a negative constant below its other terms: negative friction.
        let yaml = CHEN_FLYNN.replace("constant: 0.4 bar", "constant: -5 bar");
        let mut b = build(&yaml).unwrap();
        let e = try_run(b.as_mut(), at(1300.0)).unwrap_err();
        assert!(e.message.contains("outside its range"), "{}", e.message);
    }

    #[test]
    fn rejects_bad_specs() {
        for (yaml, param) in [
            (TYPE.example.replace("bore: 90.2 mm", "bore: -90 mm"), "bore"),
            (TYPE.example.replace("cylinders: 8", "cylinders: 0"), "cylinders"),
            (TYPE.example.replace("main_bearings: 5", "main_bearings: 0"), "pnh.main_bearings"),
            (TYPE.example.replace("main_bearing_length: 20 mm", "main_bearing_length: 0 mm"), "pnh.main_bearing_length"),
            (TYPE.example.replace("compression_ratio: 9.0", "compression_ratio: 0.9"), "pnh.compression_ratio"),
            (
                TYPE.example.replace("intake_valve_diameter: 44.5 mm", "intake_valve_diameter: 95 mm"),
                "pnh.intake_valve_diameter",
            ),
            (
                TYPE.example.replace("exhaust_valves_per_cylinder: 1", "exhaust_valves_per_cylinder: 0"),
                "pnh.exhaust_valves_per_cylinder",
            ),
            (TYPE.example.replace("max_valve_lift: 10 mm", "max_valve_lift: -1 mm"), "pnh.max_valve_lift"),
            (format!("{}  ring_tension_ratio: -1\n", TYPE.example), "pnh.ring_tension_ratio"),
            (format!("{}  intake_pressure: 0 bar\n", TYPE.example), "pnh.intake_pressure"),
            (format!("{}  reference_viscosity: 0 cSt\n", TYPE.example), "pnh.reference_viscosity"),
            (
                format!(
                    "{}  valvetrain_constants: {{ flat_follower: -1, roller_follower: 0.01, oscillating_hydrodynamic: 0.5, \
                     oscillating_mixed: 10 }}\n",
                    TYPE.example
                ),
                "pnh.valvetrain_constants.flat_follower",
            ),
            (TYPE.example.replace("model: pnh", "model: chen_flynn"), "chen_flynn"),
            (format!("{}oil: castor\n", TYPE.example), "oil"),
            (CHEN_FLYNN.replace("peak_pressure: 180 bar", "peak_pressure: -1 bar"), "chen_flynn.peak_pressure"),
            (
                SCHWARZMEIER_REULEIN.replace("reference_speed: 1200 rpm", "reference_speed: 0 rpm"),
                "schwarzmeier_reulein.reference_speed",
            ),
            (
                SCHWARZMEIER_REULEIN.replace("bearing_diameter: 108 mm", "bearing_diameter: 0 mm"),
                "schwarzmeier_reulein.bearing_diameter",
            ),
            (
                SCHWARZMEIER_REULEIN.replace("reference_fmep: 1.5 bar", "reference_fmep: 0 bar"),
                "schwarzmeier_reulein.reference_fmep",
            ),
        ] {
            let e = build_err(&yaml);
            assert_eq!(e.param.as_deref(), Some(param), "{yaml}\n{e:?}");
            assert!(e.valid.is_some(), "{param}");
        }
        // PNH is four-stroke only; the others take two strokes.
        let e = match build_full(TYPE.example, reference_oil(), 2) {
            Ok(_) => panic!("two-stroke pnh built"),
            Err(e) => e,
        };
        assert_eq!(e.param.as_deref(), Some("model"));
        assert!(build_full(SCHWARZMEIER_REULEIN, reference_oil(), 2).is_ok());
        // Unknown fields and models are deserialization errors.
        assert!(serde_yaml::from_str::<Box<dyn BlockSpec>>(&format!("{}  spark: yes\n", TYPE.example)).is_err());
        assert!(
            serde_yaml::from_str::<Box<dyn BlockSpec>>(&TYPE.example.replace("model: pnh", "model: willans")).is_err()
        );
        assert!(serde_yaml::from_str::<Box<dyn BlockSpec>>(
            &TYPE.example.replace("follower: flat", "follower: hydraulic")
        )
        .is_err());
    }

    #[test]
    fn both_model_blocks_may_stay_and_the_model_switches() {
        // The example's pnh block plus a chen_flynn block: switching `model` is one field.
        let cf_block = CHEN_FLYNN.split_once("chen_flynn:\n").unwrap().1;
        let both = format!("{}chen_flynn:\n{cf_block}", TYPE.example);
        assert!(build(&both).is_ok());
        let mut b = build(&both.replace("model: pnh", "model: chen_flynn")).unwrap();
        let out = run(b.as_mut(), at(1300.0));
        assert!(out("viscosity_scaling").is_nan());
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(TYPE.example).unwrap();
        assert_eq!(spec.oil_ref(), Some("oil"));
    }

    #[test]
    fn roller_followers_and_custom_constants() {
        let roller = TYPE.example.replace("follower: flat", "follower: roller");
        let mut flat = build(TYPE.example).unwrap();
        let mut roll = build(&roller).unwrap();
        let f = run(flat.as_mut(), at(2500.0));
        let r = run(roll.as_mut(), at(2500.0));
        // Flat 200 * 1.2 * 16/846.4 = 4.536862 kPa, roller 0.0076 * 2500 * 16/846.4 = 0.359168 kPa.
        let difference = (4.536862003780718 - 0.35916824196597355) * 1e3;
        assert!((f("fmep_valvetrain") - r("fmep_valvetrain") - difference).abs() < 1e-6);
        // Constants given explicitly replace the table's.
        let custom = format!(
            "{}  valvetrain_constants: {{ flat_follower: 400, roller_follower: 0.0076, oscillating_hydrodynamic: 0.5, \
             oscillating_mixed: 10.7 }}\n",
            TYPE.example
        );
        let mut c = build(&custom).unwrap();
        let out = run(c.as_mut(), at(2500.0));
        assert!((out("fmep_valvetrain") - f("fmep_valvetrain") - 4.536862003780718e3).abs() < 1e-6);
    }

    #[test]
    fn schema_and_yaml_round_trip() {
        let mut generator = schemars::SchemaGenerator::default();
        let schema = (TYPE.schema)(&mut generator);
        let text = serde_json::to_string(&schema).unwrap();
        for field in ["\"model\"", "\"pnh\"", "\"chen_flynn\"", "\"schwarzmeier_reulein\"", "\"total_group\""] {
            assert!(text.contains(field), "{field}: {text}");
        }
        // The model blocks' parameters, with their documentation, are in the definitions.
        let definitions = serde_json::to_string(generator.definitions()).unwrap();
        for field in [
            "\"main_bearing_diameter\"",
            "\"valvetrain\"",
            "\"peak_pressure_factor\"",
            "\"reference_fmep\"",
            "10.6 cSt",
        ] {
            assert!(definitions.contains(field), "{field}: {definitions}");
        }
        for yaml in [TYPE.example, CHEN_FLYNN, SCHWARZMEIER_REULEIN] {
            let spec: Box<dyn BlockSpec> = serde_yaml::from_str(yaml).unwrap();
            let printed = serde_yaml::to_string(&spec).unwrap();
            assert!(printed.starts_with(&format!("type: {}", TYPE.tag)), "{printed}");
            let again: Box<dyn BlockSpec> = serde_yaml::from_str(&printed).unwrap();
            assert_eq!(serde_yaml::to_string(&again).unwrap(), printed);
        }
    }
}
