//! The YAML spec of the empirical whole-engine friction block (the correlation and its
//! parameters) and its validation and build into the runtime block of [`super`].

use std::f64::consts::PI;
use std::sync::Arc;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use crate::block::{
    require_non_negative, require_positive, show, Block, BlockSpec, BuildContext, BuildError,
    FrictionGroup, Interface,
};
use crate::physics::empirical::{
    displacement, mean_piston_speed, ChenFlynn, FollowerType, PnhEngine, SchwarzmeierReulein, SchwarzmeierReuleinState, ValvetrainConstants, ValvetrainMechanism,
    PNH_REFERENCE_VISCOSITY,
};
use crate::physics::oil::Oil;
use crate::units::{AngularVelocity, KinematicViscosity, Length, Pressure, Ratio, Temperature};

use super::{EmpiricalEngine, Model, Ports, IN, OUT, PORTS};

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
