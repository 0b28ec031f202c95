//! Oil and engine thermal state block (`type: oil_thermal`): sump oil and structure temperatures
//! with their lumped heat capacities, heated by the friction of the blocks and cooled through
//! the ambient and, with the thermostat open, the coolant (the two-node model of
//! `physics::engine_thermal`).
//!
//! The temperatures are *slow states*: their time constants are minutes, a cycle is a tenth of
//! a second. In a cycle run (`tribograph run`, sweeps) they stay at their initial values
//! (`initial_oil_temperature`, default the operating point's oil temperature), so a run at a
//! fixed oil temperature keeps its meaning; the block reports the heat flows and temperature
//! rates the friction of that cycle would cause. The warm-up study (`tribograph warmup`,
//! `study::warmup`) integrates them over time on the cycle means (an envelope integration): it
//! sets the initial temperatures, solves the periodic cycle, reads the cycle-mean rates and
//! advances the temperatures by its macro step.
//!
//! Two sections, so the feedback through the films is no algebraic loop: `temperature` writes
//! `oil_temperature` and `structure_temperature` from the states and reads nothing (film blocks'
//! optional `oil_temperature` inputs connect to it); `heat_balance` reads the summing input
//! `friction_power` (connect `*.friction_power -> thermal.friction_power`) and writes the heat
//! flows and rates.

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::{Deserialize, Serialize};

use crate::block::BlockType;
use crate::block::{
    require_non_negative, require_positive, require_range, Block, BlockError, BlockSpec, BuildContext, BuildError,
    Inputs, Interface, OutputPhase, OutputPort, Outputs, Quantity, StepContext,
};
use crate::physics::engine_thermal::EngineThermal;
use crate::units::{HeatCapacity, Power, Ratio, Temperature, ThermalConductance};

fn default_oil_fraction() -> Ratio {
    // ASSUMED typical: most film friction heat leaves with the oil (Raimondi and Boyd's adiabatic
    // bearing puts all of it there); the rest is conducted into liner, shells and journals.
    Ratio(0.7)
}

fn default_ambient() -> Temperature {
    Temperature(293.15)
}

fn default_thermostat() -> Temperature {
    Temperature(363.15)
}

/// The oil and structure heat capacities, conductances and temperatures.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OilThermalSpec {
    /// Heat capacity of the oil node: oil mass times its specific heat (4.5 l x 0.86 kg/l x
    /// 2.0 kJ/(kg K) = 7.7 kJ/K).
    pub oil_heat_capacity: HeatCapacity,
    /// Heat capacity of the structure node: metal masses times their specific heats, plus the
    /// coolant of the engine's own circuit (closed thermostat).
    pub structure_heat_capacity: HeatCapacity,
    /// Fraction of the friction power taken up by the oil, [0, 1]; the rest heats the
    /// structure. Default 0.7.
    #[serde(default = "default_oil_fraction")]
    pub oil_fraction: Ratio,
    /// Oil-structure conductance (crankcase walls, galleries, a coolant-fed oil cooler).
    pub oil_structure_conductance: ThermalConductance,
    /// Sump surface to ambient conductance. Default 0.
    #[serde(default)]
    pub oil_ambient_conductance: ThermalConductance,
    /// Engine surface to ambient conductance. Default 0.
    #[serde(default)]
    pub structure_ambient_conductance: ThermalConductance,
    /// Structure to radiator-circuit conductance with the thermostat open. Default 0.
    #[serde(default)]
    pub coolant_conductance: ThermalConductance,
    /// Heat into the structure from elsewhere than friction (a fired engine's heat rejected
    /// through the liners and head). Default 0: a motored engine.
    #[serde(default)]
    pub structure_heat_input: Power,
    /// Thermostat opening temperature (the coolant temperature it regulates). Default 90 degC.
    #[serde(default = "default_thermostat")]
    pub thermostat_temperature: Temperature,
    /// Ambient temperature. Default 20 degC.
    #[serde(default = "default_ambient")]
    pub ambient_temperature: Temperature,
    /// Oil temperature the run starts from (and, in a cycle run, keeps). Default: the operating
    /// point's oil temperature.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial_oil_temperature: Option<Temperature>,
    /// Structure temperature the run starts from. Default: the initial oil temperature.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial_structure_temperature: Option<Temperature>,
}

impl OilThermalSpec {
    /// The validated physics parameters.
    pub fn model(&self) -> Result<EngineThermal, BuildError> {
        let temperature = |name: &str, t: Temperature| -> Result<f64, BuildError> {
            let t = t.si();
            if t.is_finite() && t > 0.0 {
                Ok(t)
            } else {
                Err(BuildError::param(name, format!("not an absolute temperature: {t} K"))
                    .valid("a temperature above 0 K, e.g. 20 degC"))
            }
        };
        Ok(EngineThermal {
            oil_heat_capacity: require_positive("oil_heat_capacity", self.oil_heat_capacity.si())?,
            structure_heat_capacity: require_positive("structure_heat_capacity", self.structure_heat_capacity.si())?,
            oil_fraction: require_range("oil_fraction", self.oil_fraction.si(), 0.0, 1.0)?,
            oil_structure_conductance: require_non_negative(
                "oil_structure_conductance",
                self.oil_structure_conductance.si(),
            )?,
            oil_ambient_conductance: require_non_negative(
                "oil_ambient_conductance",
                self.oil_ambient_conductance.si(),
            )?,
            structure_ambient_conductance: require_non_negative(
                "structure_ambient_conductance",
                self.structure_ambient_conductance.si(),
            )?,
            coolant_conductance: require_non_negative("coolant_conductance", self.coolant_conductance.si())?,
            structure_heat_input: require_non_negative("structure_heat_input", self.structure_heat_input.si())?,
            thermostat_temperature: temperature("thermostat_temperature", self.thermostat_temperature)?,
            ambient_temperature: temperature("ambient_temperature", self.ambient_temperature)?,
        })
    }

    /// The initial `(oil, structure)` temperatures, K, for an operating point oil temperature
    /// `op_oil` (K).
    pub fn initial_temperatures(&self, op_oil: f64) -> Result<(f64, f64), BuildError> {
        let check = |name: &str, t: f64| {
            if t.is_finite() && t > 0.0 {
                Ok(t)
            } else {
                Err(BuildError::param(name, format!("not an absolute temperature: {t} K"))
                    .valid("a temperature above 0 K, e.g. 20 degC"))
            }
        };
        let oil = check("initial_oil_temperature", self.initial_oil_temperature.map_or(op_oil, |t| t.si()))?;
        let structure =
            check("initial_structure_temperature", self.initial_structure_temperature.map_or(oil, |t| t.si()))?;
        Ok((oil, structure))
    }
}

#[typetag::serde(name = "oil_thermal")]
impl BlockSpec for OilThermalSpec {
    fn build(&self, ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        let model = self.model()?;
        let (oil_temperature, structure_temperature) =
            self.initial_temperatures(ctx.operating_point.oil_temperature)?;
        let interface = Interface::new(&PORTS)
            .section("temperature", &[OUT.oil_temperature, OUT.structure_temperature], &[])
            .section(
                "heat_balance",
                &[
                    OUT.friction_heat,
                    OUT.oil_heat_flow,
                    OUT.structure_heat_flow,
                    OUT.coolant_heat_flow,
                    OUT.oil_temperature_rate,
                    OUT.structure_temperature_rate,
                ],
                &[IN.friction_power],
            );
        let o = |p: OutputPort| interface.output(p);
        let ports = [
            o(OUT.oil_temperature),
            o(OUT.structure_temperature),
            o(OUT.friction_heat),
            o(OUT.oil_heat_flow),
            o(OUT.structure_heat_flow),
            o(OUT.coolant_heat_flow),
            o(OUT.oil_temperature_rate),
            o(OUT.structure_temperature_rate),
        ];
        let friction_power = interface.input(IN.friction_power);
        Ok(Box::new(OilThermal { model, oil_temperature, structure_temperature, interface, ports, friction_power }))
    }
}

/// The runtime block.
struct OilThermal {
    model: EngineThermal,
    oil_temperature: f64,
    structure_temperature: f64,
    interface: Interface,
    /// Output indices in the order of [`PORTS`].
    ports: [usize; 8],
    friction_power: usize,
}

impl Block for OilThermal {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    /// The temperatures are constant over a cycle.
    fn output_phases(&self) -> Vec<OutputPhase> {
        let mut phases = vec![OutputPhase::Derived; self.interface.outputs.len()];
        phases[self.ports[0]] = OutputPhase::Invariant;
        phases[self.ports[1]] = OutputPhase::Invariant;
        phases
    }

    fn compute(
        &mut self,
        section: usize,
        _ctx: &StepContext,
        _x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let p = &self.ports;
        let (t_o, t_s) = (self.oil_temperature, self.structure_temperature);
        if section == 0 {
            outputs.set(p[0], t_o);
            outputs.set(p[1], t_s);
            return Ok(());
        }
        let power = inputs.get(self.friction_power);
        if !(power.is_finite() && power >= -1e-9 * power.abs().max(1.0)) {
            return Err(BlockError::new(format!("friction power {power} W is not a finite power >= 0")));
        }
        let q = self.model.heat_flows(t_o, t_s, power);
        let (rate_o, rate_s) = self.model.rates(t_o, t_s, power);
        outputs.set(p[2], power.max(0.0));
        outputs.set(p[3], rate_o * self.model.oil_heat_capacity);
        outputs.set(p[4], rate_s * self.model.structure_heat_capacity);
        outputs.set(p[5], q.structure_to_coolant);
        outputs.set(p[6], rate_o);
        outputs.set(p[7], rate_s);
        Ok(())
    }
}

crate::ports! {
    inputs {
        friction_power: summing(Quantity::Power, "friction power heating oil and structure: connect `*.friction_power -> <this>.friction_power`"),
    }
    outputs {
        oil_temperature: output(Quantity::Temperature, "oil (sump, gallery) temperature: connect to film blocks' `oil_temperature`"),
        structure_temperature: output(Quantity::Temperature, "engine structure temperature"),
        friction_heat: diagnostic(Quantity::Power, "friction power received"),
        oil_heat_flow: diagnostic(Quantity::Power, "net heat into the oil, C_o dT_o/dt"),
        structure_heat_flow: diagnostic(Quantity::Power, "net heat into the structure, C_s dT_s/dt"),
        coolant_heat_flow: diagnostic(Quantity::Power, "heat to the radiator circuit (thermostat open)"),
        oil_temperature_rate: diagnostic(Quantity::Dimensionless, "dT_o/dt the friction of the step causes, K/s (the warm-up study integrates its cycle mean)"),
        structure_temperature_rate: diagnostic(Quantity::Dimensionless, "dT_s/dt, K/s"),
    }
}

fn schema(g: &mut SchemaGenerator) -> Schema {
    <OilThermalSpec as JsonSchema>::json_schema(g)
}

/// Catalogue entry of `oil_thermal`.
pub const TYPE: BlockType = BlockType {
    tag: "oil_thermal",
    summary: "Oil and engine structure temperatures: lumped heat capacities heated by friction, for warm-up runs",
    sources: "two-node lumped balance (oil, structure) with thermostat-controlled coolant conductance; 001 ch 5.1.4 \
              (thermal inertia of oil and bearings), 003 ch 4.8 (cold/hot friction)",
    fidelities: &[],
    default_group: None,
    ports: PORTS,
    example: "type: oil_thermal\noil_heat_capacity: 7.7 kJ/K\nstructure_heat_capacity: 60 kJ/K\n\
              oil_structure_conductance: 60 W/K\n",
    schema,
    roles: crate::block::Roles::PLAIN,
};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::block::{EngineMode, OperatingPoint};
    use crate::test_support::TestBuild;

    fn build(yaml: &str) -> Result<Box<dyn Block>, BuildError> {
        let op = OperatingPoint { speed: 130.0, oil_temperature: 300.0, mode: EngineMode::Motored, load: 1.0 };
        TestBuild::new(yaml).name("thermal").operating_point(op).try_build()
    }

    fn step(block: &mut dyn Block, section: usize, power: f64) -> Vec<f64> {
        let ctx = StepContext {
            time: 0.0,
            crank_angle: 0.0,
            cycle_angle: 4.0 * std::f64::consts::PI,
            step_angle: 0.01,
            step_time: 1e-4,
            cycle: 0,
            step: 0,
            operating_point: OperatingPoint {
                speed: 130.0,
                oil_temperature: 300.0,
                mode: EngineMode::Motored,
                load: 1.0,
            },
        };
        let offsets: Vec<usize> = (0..8).collect();
        let mut values = vec![f64::NAN; 8];
        let mut outputs = Outputs::new(&mut values, &offsets);
        block.compute(section, &ctx, &[], Inputs::new(&[power], &[0]), &mut outputs).unwrap();
        values
    }

    #[test]
    fn example_builds_with_sections_that_break_the_loop() {
        let mut b = build(TYPE.example).unwrap();
        let iface = b.interface().clone();
        assert_eq!(iface.sections.len(), 2);
        assert!(iface.sections[0].reads.is_empty(), "the temperatures read nothing");
        assert_eq!(iface.sections[1].reads, vec![0]);
        // Temperatures start at the operating point's oil temperature.
        let t = step(b.as_mut(), 0, 0.0);
        assert_eq!((t[0], t[1]), (300.0, 300.0));
        // 1 kW of friction at equal temperatures below the thermostat, no ambient loss: 0.7 kW
        // into 7.7 kJ/K of oil, 0.3 kW into 60 kJ/K of structure.
        let h = step(b.as_mut(), 1, 1000.0);
        assert!((h[6] - 700.0 / 7.7e3).abs() < 1e-12 && (h[7] - 300.0 / 60e3).abs() < 1e-12);
        assert!((h[3] - 700.0).abs() < 1e-9 && (h[4] - 300.0).abs() < 1e-9 && h[5] == 0.0);
    }

    #[test]
    fn initial_temperatures_and_bad_values() {
        let mut b = build(&format!("{}initial_oil_temperature: 20 degC\n", TYPE.example)).unwrap();
        let t = step(b.as_mut(), 0, 0.0);
        assert!((t[0] - 293.15).abs() < 1e-12 && (t[1] - 293.15).abs() < 1e-12);
        let err = |extra: &str| match build(&format!("{}{extra}", TYPE.example)) {
            Ok(_) => panic!("{extra} should fail"),
            Err(e) => e.param.unwrap(),
        };
        assert_eq!(err("oil_fraction: 1.2\n"), "oil_fraction");
        assert_eq!(err("coolant_conductance: -1 W/K\n"), "coolant_conductance");
        assert_eq!(err("initial_structure_temperature: -300 degC\n"), "initial_structure_temperature");
        let no_capacity = "type: oil_thermal\noil_heat_capacity: 0 J/K\nstructure_heat_capacity: 1 kJ/K\n\
                           oil_structure_conductance: 1 W/K\n";
        assert_eq!(build(no_capacity).err().unwrap().param.unwrap(), "oil_heat_capacity");
    }
}
