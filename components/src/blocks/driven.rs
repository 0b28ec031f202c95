//! The one implementation of a block driven from the crankshaft (the pumps of
//! [`crate::blocks::pumps`], the [`crate::blocks::accessory`]): a driven type supplies only its
//! shaft-power model ([`ShaftLoad`]); [`Driven`] does the rest.
//!
//! Every driven block follows the accessory convention: input `crank_speed` (required, finite),
//! a drive of ratio `drive_ratio` (driven speed / crank speed, > 0) and efficiency
//! `drive_efficiency` (in (0, 1]) checked by [`Drive::new`]; outputs `friction_power` (the power
//! taken from the crankshaft, `shaft power / drive_efficiency`, >= 0), `drag_torque`
//! (`friction_power / crank_speed`, for the crankshaft's summing `drag_torque` input: zero for no
//! loss, an error for a loss at a standing crankshaft), the driven shaft's speed
//! (`drive_ratio * crank_speed`) and the type's own diagnostics. One section reads every input;
//! the default friction group is `auxiliaries`.
//!
//! # Adding a driven block
//!
//! 1. Write `blocks/<name>.rs` (copy [`crate::blocks::accessory`], the smallest complete one):
//!    - the spec (serde + schemars, `deny_unknown_fields`) with `drive_ratio` and
//!      `drive_efficiency` fields;
//!    - `crate::ports! { inputs { crank_speed: input(..), ... } outputs { friction_power:
//!      friction_power(..), drag_torque: output(Quantity::Torque, ..), <speed>: diagnostic(..),
//!      ... } }` and `impl ShaftLoad for <Model>` with `const PORTS: DrivenPorts` naming those
//!      four ports, and `fn shaft_power` (the model's extra inputs and diagnostics go through
//!      [`Shaft`]);
//!    - `pub const TYPE: BlockType = driven::block_type(tag, summary, sources, PORTS, example,
//!      driven::schema::<Spec>)`;
//!    - `#[typetag::serde(name = "<tag>")] impl BlockSpec for Spec` whose `build` validates the
//!      spec, calls [`Drive::new`] and returns [`Driven::boxed`];
//!    - its tests, through `crate::test_support` (`TestBuild`, `evaluate_at`) and this module's
//!      `tests::check_catalogue` and `tests::check_energy`.
//! 2. Add one line `<name> => [<name>::TYPE],` to the catalogue in `blocks/mod.rs`, where the
//!    type should appear in `tribograph list`: it declares the module and catalogues the type
//!    (`list`, `schema`, the study layer and the registry test read the catalogue; the registry
//!    test then builds and round-trips the example).
//!
//! Two files: the new one, and one line in `blocks/mod.rs`.

use schemars::{JsonSchema, Schema, SchemaGenerator};

use crate::block::{
    show, Block, BlockError, BlockType, BlockWarning, BuildError, FrictionGroup, InputPort, Inputs, Interface,
    OutputPort, Outputs, PortTable, Roles, StepContext,
};
use crate::physics::pumps::drive_input_power;
use crate::physics::tables2d::{TableError, TablePart};
use crate::units::Ratio;

/// The default drive ratio and efficiency: direct drive at crankshaft speed, no loss.
pub(crate) fn one() -> Ratio {
    Ratio(1.0)
}

/// The ports every driven type has, in its own port table.
#[derive(Clone, Copy, Debug)]
pub struct DrivenPorts {
    /// The type's port table (`PORTS` of its `ports!`).
    pub table: PortTable,
    /// The crankshaft speed input.
    pub crank_speed: InputPort,
    /// The friction-power output (power taken from the crankshaft).
    pub friction_power: OutputPort,
    /// The drag-torque output (`friction_power / crank_speed`).
    pub drag_torque: OutputPort,
    /// The driven shaft's speed diagnostic (`drive_ratio * crank_speed`).
    pub speed: OutputPort,
}

/// What a driven type supplies: its ports and the power its shaft takes.
pub trait ShaftLoad: Send + Sync + 'static {
    /// The type's ports.
    const PORTS: DrivenPorts;

    /// The shaft power (W, >= 0) at the driven shaft's speed [`Shaft::speed`]; the model reads
    /// its other inputs and writes its own diagnostics through `shaft`.
    fn shaft_power(&mut self, shaft: &mut Shaft<'_, '_>) -> Result<f64, BlockError>;

    /// Warnings raised so far.
    fn take_warnings(&mut self) -> Vec<BlockWarning> {
        Vec::new()
    }
}

/// A checked drive from the crankshaft.
#[derive(Clone, Copy, Debug)]
pub struct Drive {
    /// Driven speed / crank speed, > 0.
    pub ratio: f64,
    /// Efficiency, in (0, 1].
    pub efficiency: f64,
}

impl Drive {
    /// Validate a drive: `drive_ratio > 0`, `0 < drive_efficiency <= 1`.
    pub fn new(drive_ratio: Ratio, drive_efficiency: Ratio) -> Result<Drive, BuildError> {
        let ratio = drive_ratio.si();
        if !(ratio.is_finite() && ratio > 0.0) {
            return Err(BuildError::param("drive_ratio", format!("must be positive, got {}", show(ratio)))
                .valid("driven speed / crank speed, a value > 0"));
        }
        let efficiency = drive_efficiency.si();
        if !(efficiency > 0.0 && efficiency <= 1.0) {
            return Err(BuildError::param("drive_efficiency", format!("out of range, got {}", show(efficiency)))
                .valid("a value in (0, 1]"));
        }
        Ok(Drive { ratio, efficiency })
    }
}

/// One evaluation of a driven block, as its model sees it.
pub struct Shaft<'a, 'b> {
    /// Crankshaft speed, rad/s (finite).
    pub crank_speed: f64,
    /// The driven shaft's speed, `drive_ratio * crank_speed`, rad/s.
    pub speed: f64,
    /// The step.
    pub ctx: &'a StepContext,
    interface: &'a Interface,
    inputs: Inputs<'a>,
    outputs: &'a mut Outputs<'b>,
}

impl Shaft<'_, '_> {
    /// Scalar input `port`.
    pub fn input(&self, port: InputPort) -> f64 {
        self.inputs.get(self.interface.input(port))
    }
    /// Scalar input `port`, or `fallback` when it reads NaN (an open optional input).
    pub fn input_or(&self, port: InputPort, fallback: f64) -> f64 {
        self.inputs.get_or(self.interface.input(port), fallback)
    }
    /// Set scalar output `port`.
    pub fn set(&mut self, port: OutputPort, value: f64) {
        self.outputs.set(self.interface.output(port), value);
    }
}

/// The runtime block of every driven type: the drive, the drag torque and the model.
pub struct Driven<M: ShaftLoad> {
    interface: Interface,
    drive: Drive,
    model: M,
}

impl<M: ShaftLoad> Driven<M> {
    /// The built block.
    pub fn boxed(drive: Drive, model: M) -> Box<dyn Block> {
        Box::new(Driven { interface: Interface::new(&M::PORTS.table).single_section(), drive, model })
    }
}

/// The crankshaft speed input, which must be finite.
fn crank_speed(speed: f64) -> Result<f64, BlockError> {
    if speed.is_finite() {
        Ok(speed)
    } else {
        Err(BlockError::new(format!("crank_speed is not finite: {speed} rad/s")))
    }
}

/// `friction_power / crank_speed`: the torque the crankshaft supplies for this loss. Zero for
/// no loss; an error for a loss at a standing crankshaft.
pub(crate) fn drag_torque(friction_power: f64, crank_speed: f64) -> Result<f64, BlockError> {
    if friction_power == 0.0 {
        Ok(0.0)
    } else if crank_speed != 0.0 {
        Ok(friction_power / crank_speed)
    } else {
        Err(BlockError::new(format!(
            "friction power {friction_power} W cannot be referred to a crank speed of {crank_speed} rad/s"
        )))
    }
}

impl<M: ShaftLoad> Block for Driven<M> {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    fn default_group(&self) -> Option<FrictionGroup> {
        Some(FrictionGroup::Auxiliaries)
    }

    fn compute(
        &mut self,
        _section: usize,
        ctx: &StepContext,
        _x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let ports = M::PORTS;
        let crank = crank_speed(inputs.get(self.interface.input(ports.crank_speed)))?;
        let speed = self.drive.ratio * crank;
        let mut shaft = Shaft { crank_speed: crank, speed, ctx, interface: &self.interface, inputs, outputs };
        let shaft_power = self.model.shaft_power(&mut shaft)?;
        let friction_power = drive_input_power(shaft_power, self.drive.efficiency);
        outputs.set(self.interface.output(ports.friction_power), friction_power);
        outputs.set(self.interface.output(ports.drag_torque), drag_torque(friction_power, crank)?);
        outputs.set(self.interface.output(ports.speed), speed);
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<BlockWarning> {
        self.model.take_warnings()
    }
}

/// The catalogue entry of a driven type: no fidelities, group `auxiliaries`, no roles beyond it.
pub const fn block_type(
    tag: &'static str,
    summary: &'static str,
    sources: &'static str,
    ports: PortTable,
    example: &'static str,
    schema: fn(&mut SchemaGenerator) -> Schema,
) -> BlockType {
    BlockType {
        tag,
        summary,
        sources,
        fidelities: &[],
        default_group: Some(FrictionGroup::Auxiliaries),
        ports,
        example,
        schema,
        roles: Roles::PLAIN,
    }
}

/// The JSON schema of spec type `S`, for [`block_type`].
pub fn schema<S: JsonSchema>(g: &mut SchemaGenerator) -> Schema {
    <S as JsonSchema>::json_schema(g)
}

/// A warning raised at most once per block, kept until the simulator takes it.
#[derive(Clone, Debug, Default)]
pub(crate) struct WarnOnce {
    warned: bool,
    pending: Vec<BlockWarning>,
}

impl WarnOnce {
    /// Raise the warning `message()` unless it was raised before.
    pub(crate) fn warn(&mut self, message: impl FnOnce() -> String) {
        if !self.warned {
            self.warned = true;
            self.pending.push(BlockWarning { message: message() });
        }
    }

    /// Hand over the pending warning, if any.
    pub(crate) fn take(&mut self) -> Vec<BlockWarning> {
        std::mem::take(&mut self.pending)
    }
}

/// The parameter name of a part of a table, for build errors: `<table>.<axis>`.
pub(crate) fn table_param(table: &str, error: &TableError, x: &str, y: &str, values: &str) -> BuildError {
    let part = match error.part {
        TablePart::X => x,
        TablePart::Y => y,
        TablePart::Values => values,
    };
    BuildError::param(&format!("{table}.{part}"), error.message.clone())
}

#[cfg(test)]
pub(crate) mod tests {
    //! Checks every driven type's tests share.

    use super::DrivenPorts;
    use crate::block::{Block, BlockSpec, BlockType, FrictionGroup, OperatingPoint};
    use crate::test_support::{evaluate_at, Evaluated, TestBuild};

    /// `n` rev/min in rad/s.
    pub(crate) fn rpm(n: f64) -> f64 {
        n * 2.0 * std::f64::consts::PI / 60.0
    }

    /// Relative difference.
    pub(crate) fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    /// Every output is finite, friction_power >= 0 and drag_torque * crank_speed equals it.
    pub(crate) fn check_energy(values: &Evaluated, ports: &DrivenPorts, crank_speed: f64) {
        assert!(values.values().iter().all(|v| v.is_finite()), "{:?}", values.values());
        let power = values.get(ports.friction_power);
        let torque = values.get(ports.drag_torque);
        assert!(power >= 0.0);
        assert!((torque * crank_speed - power).abs() <= 1e-12 * power.max(1.0), "{torque} * {crank_speed} != {power}");
    }

    /// The type's example builds with `build`, reports into the auxiliaries, runs at 1500 rpm
    /// with its open inputs at their defaults, and round-trips through YAML.
    pub(crate) fn check_catalogue(ty: &BlockType, ports: &DrivenPorts, build: &TestBuild, op: OperatingPoint) {
        let mut block: Box<dyn Block> = build.try_build().unwrap_or_else(|e| panic!("{}: {e}", ty.tag));
        assert_eq!(block.default_group(), Some(FrictionGroup::Auxiliaries));
        assert_eq!(ty.default_group, Some(FrictionGroup::Auxiliaries));
        let iface = block.interface().clone();
        assert_eq!(iface.inputs.len(), ty.ports.inputs.len());
        assert_eq!(iface.outputs.len(), ty.ports.outputs.len());
        assert_eq!(iface.friction_outputs().len(), 1);
        assert_eq!(ports.table.outputs.len(), ty.ports.outputs.len());
        // Open optional inputs read their defaults.
        let inputs: Vec<f64> =
            iface.inputs.iter().map(|p| if p.name == "crank_speed" { rpm(1500.0) } else { p.default }).collect();
        let values = evaluate_at(block.as_mut(), op, &inputs).unwrap();
        check_energy(&values, ports, rpm(1500.0));
        assert!(values.friction_power() > 0.0, "{}", ty.tag);
        // Schema and YAML round trip.
        let schema = serde_json::to_string(&(ty.schema)(&mut schemars::SchemaGenerator::default())).unwrap();
        assert!(schema.contains("drive_ratio"), "{schema}");
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(ty.example).unwrap();
        let printed = serde_yaml::to_string(&spec).unwrap();
        assert!(printed.starts_with(&format!("type: {}", ty.tag)), "{printed}");
        let again: Box<dyn BlockSpec> = serde_yaml::from_str(&printed).unwrap();
        assert_eq!(serde_yaml::to_string(&again).unwrap(), printed);
    }

    /// The smallest driven type: a constant shaft power, its own input scaling it.
    mod constant {
        use crate::block::{BlockError, Quantity};
        use crate::blocks::driven::{DrivenPorts, Shaft, ShaftLoad};

        crate::ports! {
            inputs {
                crank_speed: input(Quantity::AngularVelocity, "crankshaft speed"),
                scale: optional(Quantity::Dimensionless, f64::NAN, "power scale; open = 1"),
            }
            outputs {
                shaft_speed: diagnostic(Quantity::AngularVelocity, "driven speed"),
                friction_power: friction_power("power from the crankshaft"),
                drag_torque: output(Quantity::Torque, "friction_power / crank_speed"),
                scaled: diagnostic(Quantity::Dimensionless, "the scale used"),
            }
        }

        pub(super) struct Constant(pub f64);

        impl ShaftLoad for Constant {
            const PORTS: DrivenPorts = DrivenPorts {
                table: PORTS,
                crank_speed: IN.crank_speed,
                friction_power: OUT.friction_power,
                drag_torque: OUT.drag_torque,
                speed: OUT.shaft_speed,
            };

            fn shaft_power(&mut self, shaft: &mut Shaft<'_, '_>) -> Result<f64, BlockError> {
                let scale = shaft.input_or(IN.scale, 1.0);
                shaft.set(OUT.scaled, scale);
                Ok(if shaft.speed == 0.0 { 0.0 } else { scale * self.0 })
            }
        }
    }

    #[test]
    fn driven_refers_the_shaft_power_through_the_drive_to_the_crank() {
        use super::{Drive, Driven, ShaftLoad};
        use crate::test_support::operating_point;
        use crate::units::Ratio;
        let ports = <constant::Constant as ShaftLoad>::PORTS;
        let drive = Drive::new(Ratio(2.5), Ratio(0.8)).unwrap();
        let mut block = Driven::boxed(drive, constant::Constant(400.0));
        assert_eq!(block.default_group(), Some(FrictionGroup::Auxiliaries));
        assert_eq!(block.interface().sections.len(), 1);
        // 400 W at the shaft through a 0.8 drive: 500 W from the crankshaft at 100 rad/s, 5 N.m;
        // the shaft turns at 250 rad/s.
        let v = evaluate_at(block.as_mut(), operating_point(100.0), &[100.0, f64::NAN]).unwrap();
        check_energy(&v, &ports, 100.0);
        assert_eq!(v.get(ports.friction_power), 500.0);
        assert_eq!(v.get(ports.drag_torque), 5.0);
        assert_eq!(v.get(ports.speed), 250.0);
        assert_eq!(v.get(constant::OUT.scaled), 1.0);
        let v = evaluate_at(block.as_mut(), operating_point(100.0), &[100.0, 0.5]).unwrap();
        assert_eq!(v.get(ports.friction_power), 250.0);
        // At rest no loss; a non-finite speed is an error.
        let v = evaluate_at(block.as_mut(), operating_point(100.0), &[0.0, f64::NAN]).unwrap();
        assert_eq!((v.get(ports.friction_power), v.get(ports.drag_torque)), (0.0, 0.0));
        assert!(evaluate_at(block.as_mut(), operating_point(100.0), &[f64::NAN, f64::NAN]).is_err());
        // The drive's checks name their parameter.
        assert_eq!(Drive::new(Ratio(0.0), Ratio(1.0)).unwrap_err().param.as_deref(), Some("drive_ratio"));
        assert_eq!(Drive::new(Ratio(1.0), Ratio(1.5)).unwrap_err().param.as_deref(), Some("drive_efficiency"));
    }

    #[test]
    fn drag_torque_of_no_loss_and_at_rest() {
        assert!(super::drag_torque(10.0, 0.0).is_err());
        assert_eq!(super::drag_torque(0.0, 0.0).unwrap(), 0.0);
        assert_eq!(super::drag_torque(10.0, 2.0).unwrap(), 5.0);
    }
}
