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

use crate::block::BlockType;
use crate::block::{
    show, Block, BlockError, BlockWarning,
    FrictionGroup, Inputs, Interface, Outputs, Quantity, StepContext,
};
use crate::physics::empirical::{
    fmep_to_power, mean_piston_speed, pnh_fmep, viscosity_scaling, ChenFlynn, PnhEngine,
    PnhOperatingPoint, SchwarzmeierReulein, SchwarzmeierReuleinState,
};
use crate::physics::oil::Oil;

mod spec;

pub use spec::{
    ChenFlynnSpec, EmpiricalEngineSpec, EmpiricalModel, Follower, PnhSpec, SchwarzmeierReuleinSpec, Valvetrain,
    ValvetrainConstantsSpec,
};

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
mod tests;
