//! Block `conrod`: the slider crank of one cylinder (piston group, con-rod, crank throw).
//! Exact kinematics with piston-pin offset, gas and inertia forces, the loads on the small-end
//! and big-end bearings and on the crank pin, the side thrust on the liner and the torque on
//! the crankshaft ([`crate::physics::kinematics`]).
//!
//! The rod is the two-mass equivalent: `rod_mass * a / length` reciprocates with the piston pin,
//! the rest rotates with the crank pin (`a` = `rod_cg_from_big_end`). It keeps the rod's mass
//! and centre of gravity but not its moment of inertia, whose small torque is left out.
//!
//! Sections (port-level feedthrough):
//! - `kinematics` reads `throw_angle`, `crank_speed` (and `crank_acceleration`);
//! - `side_load` adds `gas_pressure`: gas force and side thrust;
//! - `loads` adds `piston_friction`: bearing loads, throw force and crank torque.
//!
//! `side_thrust` is the lateral force of the liner on the piston from the gas force and the
//! reciprocating inertia only. The axial friction of rings and skirt also passes through the
//! oblique rod and adds `piston_friction * tan(beta)` to the true liner normal force; it is
//! left out of `side_thrust` by design, so that a skirt model fed by `side_thrust` can send
//! its friction back to `piston_friction` without an algebraic loop (the part left out is
//! second order: friction of a few hundred N times tan(beta) <= 0.3). The `loads` section
//! includes the friction fully, so the bearing loads and the crank torque are exact for the
//! model and the mechanism's power balance holds.

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::{Deserialize, Serialize};

use crate::block::{
    require_non_negative, require_positive, Block, BlockError, BlockSpec, BlockType, BuildContext, BuildError, Inputs,
    Interface, OutputPort, Outputs, Quantity, StepContext,
};
use crate::physics::cylinder_pressure::bore_area;
use crate::physics::kinematics::{mechanism_loads, SliderCrank, SliderCrankMotion, TwoMassRod};
use crate::units::{Length, Mass, Pressure};

/// Standard atmosphere, Pa.
const ATMOSPHERE: f64 = 101_325.0;

fn default_crankcase_pressure() -> Pressure {
    Pressure(ATMOSPHERE)
}

/// A slider crank: piston group, two-mass con-rod and crank throw of one cylinder.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ConrodSpec {
    /// Crank radius (throw), crank centre to crank-pin centre; half the stroke without offset.
    pub crank_radius: Length,
    /// Con-rod length between the big-end and small-end centres; longer than
    /// `crank_radius + |pin_offset|`.
    pub length: Length,
    /// Cylinder bore (the gas force acts on its area).
    pub bore: Length,
    /// Lateral offset of the piston-pin axis from the crank centre, towards +x of the cylinder
    /// frame (to the right seen from the front); default 0.
    #[serde(default)]
    pub pin_offset: Length,
    /// Reciprocating piston group: piston, pin, rings and clips.
    pub piston_mass: Mass,
    /// Con-rod mass (with bolts and bearing shells).
    pub rod_mass: Mass,
    /// Distance of the rod's centre of gravity from the big-end centre, in [0, length]; sets the
    /// two-mass split `rod_mass * a / length` reciprocating, the rest rotating.
    pub rod_cg_from_big_end: Length,
    /// Absolute pressure under the piston; default 1.01325 bar.
    #[serde(default = "default_crankcase_pressure")]
    pub crankcase_pressure: Pressure,
}

impl ConrodSpec {
    fn validate(&self) -> Result<Conrod, BuildError> {
        let r = require_positive("crank_radius", self.crank_radius.si())?;
        let l = require_positive("length", self.length.si())?;
        let bore = require_positive("bore", self.bore.si())?;
        let e = self.pin_offset.si();
        if !e.is_finite() {
            return Err(BuildError::param("pin_offset", format!("must be finite, got {e}")));
        }
        if l <= r + e.abs() {
            return Err(BuildError::param(
                "length",
                format!(
                    "a con-rod of {} mm cannot follow a crank radius of {} mm with a pin offset of {} mm",
                    l * 1e3,
                    r * 1e3,
                    e * 1e3
                ),
            )
            .valid(format!("a length > crank_radius + |pin_offset| = {} mm", (r + e.abs()) * 1e3)));
        }
        let piston_mass = require_positive("piston_mass", self.piston_mass.si())?;
        let rod_mass = require_positive("rod_mass", self.rod_mass.si())?;
        let a = self.rod_cg_from_big_end.si();
        if !(0.0..=l).contains(&a) {
            return Err(BuildError::param("rod_cg_from_big_end", format!("{} mm is outside the rod", a * 1e3))
                .valid(format!("a distance in [0, {}] mm (the rod length)", l * 1e3)));
        }
        let crankcase_pressure = require_non_negative("crankcase_pressure", self.crankcase_pressure.si())?;
        let crank = SliderCrank::new(r, l, e).map_err(|m| BuildError::param("length", m))?;
        let interface = Interface::new(&PORTS)
            .section("kinematics", KINEMATICS_OUTPUTS, &[IN.throw_angle, IN.crank_speed, IN.crank_acceleration])
            .section(
                "side_load",
                &[OUT.gas_force, OUT.side_thrust],
                &[IN.throw_angle, IN.crank_speed, IN.crank_acceleration, IN.gas_pressure],
            )
            .section(
                "loads",
                &[OUT.small_end_load, OUT.big_end_load, OUT.throw_force, OUT.crank_torque],
                &[IN.throw_angle, IN.crank_speed, IN.crank_acceleration, IN.gas_pressure, IN.piston_friction],
            );
        let ports = ConrodPorts {
            throw_angle: interface.input(IN.throw_angle),
            crank_speed: interface.input(IN.crank_speed),
            crank_acceleration: interface.input(IN.crank_acceleration),
            gas_pressure: interface.input(IN.gas_pressure),
            piston_friction: interface.input(IN.piston_friction),
            piston_position: interface.output(OUT.piston_position),
            piston_velocity: interface.output(OUT.piston_velocity),
            piston_acceleration: interface.output(OUT.piston_acceleration),
            rod_angle: interface.output(OUT.rod_angle),
            rod_angular_velocity: interface.output(OUT.rod_angular_velocity),
            gas_force: interface.output(OUT.gas_force),
            side_thrust: interface.output(OUT.side_thrust),
            small_end_load: interface.output(OUT.small_end_load),
            big_end_load: interface.output(OUT.big_end_load),
            throw_force: interface.output(OUT.throw_force),
            crank_torque: interface.output(OUT.crank_torque),
        };
        Ok(Conrod {
            crank,
            piston_area: bore_area(bore),
            piston_mass,
            rod: TwoMassRod::new(rod_mass, l, a),
            crankcase_pressure,
            interface,
            ports,
        })
    }
}

#[typetag::serde(name = "conrod")]
impl BlockSpec for ConrodSpec {
    fn build(&self, _ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        Ok(Box::new(self.validate()?))
    }
}

const KINEMATICS_OUTPUTS: &[OutputPort] =
    &[OUT.piston_position, OUT.piston_velocity, OUT.piston_acceleration, OUT.rod_angle, OUT.rod_angular_velocity];

/// Port indices, looked up once at build.
#[derive(Clone, Copy, Debug)]
struct ConrodPorts {
    throw_angle: usize,
    crank_speed: usize,
    crank_acceleration: usize,
    gas_pressure: usize,
    piston_friction: usize,
    piston_position: usize,
    piston_velocity: usize,
    piston_acceleration: usize,
    rod_angle: usize,
    rod_angular_velocity: usize,
    gas_force: usize,
    side_thrust: usize,
    small_end_load: usize,
    big_end_load: usize,
    throw_force: usize,
    crank_torque: usize,
}

/// The runtime slider crank.
#[derive(Debug)]
pub struct Conrod {
    crank: SliderCrank,
    piston_area: f64,
    piston_mass: f64,
    rod: TwoMassRod,
    crankcase_pressure: f64,
    interface: Interface,
    ports: ConrodPorts,
}

impl Conrod {
    /// The two-mass rod.
    pub fn rod(&self) -> TwoMassRod {
        self.rod
    }

    /// Total reciprocating mass: piston group plus the rod's reciprocating part, kg.
    pub fn reciprocating_mass(&self) -> f64 {
        self.piston_mass + self.rod.reciprocating
    }

    fn motion(&self, inputs: &Inputs<'_>) -> Result<SliderCrankMotion, BlockError> {
        let th = inputs.get(self.ports.throw_angle);
        let w = inputs.get(self.ports.crank_speed);
        let alpha = inputs.get(self.ports.crank_acceleration);
        if !(th.is_finite() && w.is_finite() && alpha.is_finite()) {
            return Err(BlockError::new(format!(
                "non-finite crank state: throw angle {th}, speed {w}, acceleration {alpha}"
            )));
        }
        Ok(self.crank.motion(th, w, alpha))
    }

    /// Gas force on the crown, positive towards the crank: `(p - p_crankcase) A`.
    fn gas_force(&self, inputs: &Inputs<'_>) -> Result<f64, BlockError> {
        let p = inputs.get_or(self.ports.gas_pressure, self.crankcase_pressure);
        if !p.is_finite() {
            return Err(BlockError::new(format!("non-finite gas pressure {p}")));
        }
        Ok((p - self.crankcase_pressure) * self.piston_area)
    }
}

impl Block for Conrod {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    fn phase_shiftable(&self) -> bool {
        true
    }

    fn compute(
        &mut self,
        section: usize,
        _ctx: &StepContext,
        _x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let m = self.motion(&inputs)?;
        let p = self.ports;
        match section {
            0 => {
                outputs.set(p.piston_position, m.piston_position);
                outputs.set(p.piston_velocity, m.piston_velocity);
                outputs.set(p.piston_acceleration, m.piston_acceleration);
                // Rotation of the rod about +z (the crank's sense) is -beta.
                outputs.set(p.rod_angle, -m.rod_angle);
                outputs.set(p.rod_angular_velocity, -m.rod_angle_rate);
            }
            1 => {
                let gas = self.gas_force(&inputs)?;
                let loads = mechanism_loads(&m, self.piston_mass, self.rod, -gas);
                outputs.set(p.gas_force, gas);
                outputs.set(p.side_thrust, loads.side_thrust);
            }
            _ => {
                let gas = self.gas_force(&inputs)?;
                let friction = inputs.get(p.piston_friction);
                if !friction.is_finite() {
                    return Err(BlockError::new(format!("non-finite piston friction {friction}")));
                }
                let loads = mechanism_loads(&m, self.piston_mass, self.rod, friction - gas);
                outputs.set_vector(p.small_end_load, loads.small_end_load);
                outputs.set_vector(p.big_end_load, loads.big_end_load);
                outputs.set_vector(p.throw_force, loads.throw_force);
                outputs.set(p.crank_torque, loads.crank_torque);
            }
        }
        Ok(())
    }
}

crate::ports! {
    inputs {
        throw_angle: input(Quantity::Angle, "crank angle from this cylinder's firing TDC, rad"),
        crank_speed: input(Quantity::AngularVelocity, "crankshaft angular velocity, rad/s"),
        crank_acceleration: optional(Quantity::AngularAcceleration, 0.0, "crankshaft angular acceleration, rad/s2; open: 0 (steady speed)"),
        gas_pressure: optional(Quantity::Pressure, f64::NAN, "absolute gas pressure on the piston crown, Pa; open: the crankcase pressure (open cylinder)"),
        piston_friction: summing(Quantity::Force, "axial friction of rings and skirt on the piston: +y component of the liner's friction force, N"),
    }
    outputs {
        piston_position: output(Quantity::Length, "distance of the piston pin below its TDC position (>= 0), m"),
        piston_velocity: output(Quantity::Velocity, "d/dt of the pin's y coordinate (positive towards the head), m/s"),
        piston_acceleration: output(Quantity::Acceleration, "d2/dt2 of the pin's y coordinate, m/s2"),
        rod_angle: output(Quantity::Angle, "rotation of the rod about +z (the crank's sense) from the cylinder axis, rad: -beta with sin beta = (e + r sin th) / l"),
        rod_angular_velocity: output(Quantity::AngularVelocity, "absolute angular velocity of the rod about +z (the crank's sense), rad/s: the big end's housing_speed"),
        gas_force: output(Quantity::Force, "(p - p_crankcase) * bore area, N, positive pushing the piston towards the crank"),
        side_thrust: output(Quantity::Force, "x-force of the liner on the piston from gas and inertia (piston friction's share left out), N"),
        small_end_load: output(Quantity::ForceVector, "force the piston pin exerts on the rod's small-end shell, cylinder frame, N"),
        big_end_load: output(Quantity::ForceVector, "force the crank-pin journal exerts on the rod's big-end shell (rod inertia included), cylinder frame, N"),
        throw_force: output(Quantity::ForceVector, "force the rod exerts on the crank pin, cylinder frame, N"),
        crank_torque: output(Quantity::Torque, "torque of the rod force on the crankshaft about its axis, positive in the rotation direction, N.m"),
    }
}

/// The master weight that replaces a con-rod on its pin in a strip test: a bobweight of the rod's
/// rotating mass in the two-mass model, `m_rod (1 - a / l)` (001 ch 7.1.2), at the crank radius.
fn master_weight(spec: &dyn BlockSpec) -> Option<Box<dyn BlockSpec>> {
    let rod = spec.as_any().downcast_ref::<ConrodSpec>()?;
    let l = rod.length.si();
    let mass = rod.rod_mass.si() * (1.0 - rod.rod_cg_from_big_end.si() / l);
    Some(Box::new(crate::blocks::bobweight::BobweightSpec { mass: Mass(mass), crank_radius: rod.crank_radius }))
}

fn schema(g: &mut SchemaGenerator) -> Schema {
    <ConrodSpec as JsonSchema>::json_schema(g)
}

/// Catalogue entry of `conrod`.
pub const TYPE: BlockType = BlockType {
    tag: "conrod",
    summary: "Slider crank with pin offset: exact kinematics, gas and inertia loads on small end, big end and crank pin, side thrust, crank torque",
    sources: "exact slider-crank kinematics (closed form); two-mass rod and kinetostatics, virtual power; 001 app. A (MD13 example)",
    fidelities: &[],
    default_group: None,
    ports: PORTS,
    example: "type: conrod\ncrank_radius: 79 mm\nlength: 267.5 mm\nbore: 131.01 mm\npiston_mass: 3557 g\nrod_mass: 5730 g\nrod_cg_from_big_end: 77.96 mm\n",
    schema,
    roles: crate::block::Roles {
        teardown: crate::block::Teardown::ConRod { throw_force: OUT.throw_force, master_weight },
        ..crate::block::Roles::PLAIN
    },
};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::block::{EngineMode, OperatingPoint};
    use crate::test_support::TestBuild;

    use std::f64::consts::PI;

    fn operating_point() -> OperatingPoint {
        OperatingPoint { speed: 125.0, oil_temperature: 363.15, mode: EngineMode::Motored, load: 1.0 }
    }

    fn build(yaml: &str) -> Result<Box<dyn Block>, BuildError> {
        TestBuild::new(yaml).name("cyl1/rod").operating_point(operating_point()).try_build()
    }

    /// Flat buffers for a block's ports.
    struct Harness {
        in_offsets: Vec<usize>,
        out_offsets: Vec<usize>,
        out: Vec<f64>,
    }

    impl Harness {
        fn new(iface: &Interface) -> Self {
            let offsets = |ports: &[crate::block::Port]| {
                let mut offs = Vec::new();
                let mut n = 0;
                for p in ports {
                    offs.push(n);
                    n += p.quantity.width();
                }
                (offs, n)
            };
            let (in_offsets, _) = offsets(&iface.inputs);
            let (out_offsets, n_out) = offsets(&iface.outputs);
            Harness { in_offsets, out_offsets, out: vec![f64::NAN; n_out] }
        }

        /// Run every section with the scalar inputs `values` (in input order).
        fn step(&mut self, block: &mut Box<dyn Block>, values: &[f64]) -> Result<(), BlockError> {
            let ctx = StepContext {
                time: 0.0,
                crank_angle: 0.0,
                cycle_angle: 4.0 * PI,
                step_angle: 0.01,
                step_time: 1e-4,
                cycle: 0,
                step: 0,
                operating_point: operating_point(),
            };
            let n_sections = block.interface().sections.len();
            for s in 0..n_sections {
                let mut outputs = Outputs::new(&mut self.out, &self.out_offsets);
                block.compute(s, &ctx, &[], Inputs::new(values, &self.in_offsets), &mut outputs)?;
            }
            Ok(())
        }

        fn get(&self, iface: &Interface, port: OutputPort) -> f64 {
            self.out[self.out_offsets[iface.output(port)]]
        }

        fn vector(&self, iface: &Interface, port: OutputPort) -> [f64; 2] {
            let o = self.out_offsets[iface.output(port)];
            [self.out[o], self.out[o + 1]]
        }
    }

    const MD13: &str = TYPE.example;

    #[test]
    fn example_builds_with_three_sections() {
        let block = build(MD13).unwrap();
        let iface = block.interface();
        let names: Vec<&str> = iface.sections.iter().map(|s| s.name).collect();
        assert_eq!(names, ["kinematics", "side_load", "loads"]);
        // side_thrust does not depend on piston_friction (no loop with a skirt).
        let friction = iface.input(IN.piston_friction);
        assert!(!iface.sections[0].reads.contains(&friction));
        assert!(!iface.sections[1].reads.contains(&friction));
        assert!(iface.sections[2].reads.contains(&friction));
        assert!(!iface.sections[0].reads.contains(&iface.input(IN.gas_pressure)));
        // Every output written exactly once.
        let mut written: Vec<usize> = iface.sections.iter().flat_map(|s| s.outputs.clone()).collect();
        written.sort();
        assert_eq!(written, (0..iface.outputs.len()).collect::<Vec<_>>());
    }

    /// Inputs in port order: throw_angle, crank_speed, crank_acceleration, gas_pressure,
    /// piston_friction.
    fn inputs(th: f64, w: f64, p: f64, friction: f64) -> [f64; 5] {
        [th, w, 0.0, p, friction]
    }

    #[test]
    fn power_balance_and_piston_force_balance_at_many_angles() {
        for offset in ["0 mm", "1.2 mm", "-0.8 mm"] {
            let yaml = format!("{MD13}pin_offset: {offset}\n");
            let mut block = build(&yaml).unwrap();
            let mut h = Harness::new(block.interface());
            let (m_p, m_recip) = (3.557, 3.557 + 5.730 * 77.96 / 267.5);
            let area = PI / 4.0 * 0.13101f64.powi(2);
            let w = 1500.0 * PI / 30.0;
            for i in 0..720 {
                let th = i as f64 * PI / 360.0 + 1e-4;
                // A fired-looking pressure and a friction opposing the piston velocity.
                let p = 1e5 + 150e5 * (-(th / 0.5).powi(2)).exp();
                let friction = 200.0 * (-th.sin()).signum();
                h.step(&mut block, &inputs(th, w, p, friction)).unwrap();
                let iface = block.interface();
                let v = h.get(iface, OUT.piston_velocity);
                let a = h.get(iface, OUT.piston_acceleration);
                let gas = h.get(iface, OUT.gas_force);
                assert!((gas - (p - 101_325.0) * area).abs() <= 1e-9 * gas.abs());
                let torque = h.get(iface, OUT.crank_torque);
                let transmitted = -gas + friction - m_recip * a;
                let (lhs, rhs) = (torque * w, transmitted * v);
                let scale = transmitted.abs() * v.abs();
                assert!((lhs - rhs).abs() <= 1e-9 * scale.max(1e-9), "{offset} at {i}: {lhs} vs {rhs}");
                // Piston free body in y: gas, friction, rod reaction, inertia.
                let se = h.vector(iface, OUT.small_end_load);
                assert!((-gas + friction - se[1] - m_p * a).abs() <= 1e-9 * gas.abs().max(1.0));
                // In x: liner normal force = side thrust + friction's share; rod reaction.
                let beta = -h.get(iface, OUT.rod_angle);
                let normal = h.get(iface, OUT.side_thrust) + friction * beta.tan();
                assert!((normal - se[0]).abs() <= 1e-9 * se[0].abs().max(1.0), "{offset} at {i}");
                // Throw force is the reaction of the big-end load.
                let (be, tf) = (h.vector(iface, OUT.big_end_load), h.vector(iface, OUT.throw_force));
                assert_eq!([-be[0], -be[1]], tf);
            }
        }
    }

    #[test]
    fn big_end_load_at_tdc_by_hand() {
        let mut block = build(MD13).unwrap();
        let mut h = Harness::new(block.interface());
        let w = 1200.0 * PI / 30.0;
        // Gas at crankcase pressure: pure inertia.
        h.step(&mut block, &inputs(0.0, w, 101_325.0, 0.0)).unwrap();
        let iface = block.interface();
        let (r, l) = (0.079, 0.2675);
        let m_rod_recip = 5.730 * 77.96 / 267.5;
        let m_recip = 3.557 + m_rod_recip;
        let m_rot = 5.730 - m_rod_recip;
        let expected = m_recip * r * w * w * (1.0 + r / l) + m_rot * r * w * w;
        let be = h.vector(iface, OUT.big_end_load);
        assert!(be[0].abs() < 1e-9);
        assert!((-be[1] - expected).abs() < 1e-9 * expected, "{be:?} vs {expected}");
        // About 13.5 kN at 1200 rpm for the MD13 rod (8.4 kN reciprocating, 5.1 kN rotating).
        assert!(expected > 13.0e3 && expected < 14.0e3, "{expected}");
        // Small end carries the piston group's inertia only.
        let se = h.vector(iface, OUT.small_end_load);
        assert!((se[1] - 3.557 * r * w * w * (1.0 + r / l)).abs() < 1e-9 * se[1].abs());
        assert!(h.get(iface, OUT.crank_torque).abs() < 1e-9);
        assert_eq!(h.get(iface, OUT.piston_position), 0.0);
        // Rod turns against the crank at TDC: d(-beta)/dt = -lambda w.
        assert!((h.get(iface, OUT.rod_angular_velocity) + r / l * w).abs() < 1e-12 * w);
        // The open gas_pressure input reads NaN: the crankcase pressure.
        h.step(&mut block, &inputs(0.0, w, f64::NAN, 0.0)).unwrap();
        assert_eq!(h.get(block.interface(), OUT.gas_force), 0.0);
    }

    #[test]
    fn side_thrust_sign_in_the_expansion_stroke() {
        // Crank pin moves to -x after firing TDC; the compressed rod pushes the piston to +x,
        // the liner pushes back towards -x.
        let mut block = build(MD13).unwrap();
        let mut h = Harness::new(block.interface());
        h.step(&mut block, &inputs(0.3, 150.0, 80e5, 0.0)).unwrap();
        let iface = block.interface();
        assert!(h.get(iface, OUT.side_thrust) < 0.0);
        assert!(h.get(iface, OUT.crank_torque) > 0.0, "expansion drives the crank");
        assert!(h.get(iface, OUT.rod_angle) < 0.0);
        assert!(h.get(iface, OUT.piston_velocity) < 0.0);
    }

    fn error(yaml: &str) -> BuildError {
        match build(yaml) {
            Ok(_) => panic!("expected an error for {yaml}"),
            Err(e) => e,
        }
    }

    #[test]
    fn rejects_bad_geometry_and_masses() {
        let with = |extra: &str| error(&format!("{MD13}{extra}"));
        let e = error(&MD13.replace("267.5 mm", "70 mm"));
        assert_eq!(e.param.as_deref(), Some("length"));
        assert!(e.valid.as_deref().unwrap().contains("79 mm"), "{e:?}");
        let e = with("pin_offset: 200 mm\n");
        assert_eq!(e.param.as_deref(), Some("length"));
        assert_eq!(error(&MD13.replace("3557 g", "-1 g")).param.as_deref(), Some("piston_mass"));
        assert_eq!(error(&MD13.replace("5730 g", "0 g")).param.as_deref(), Some("rod_mass"));
        assert_eq!(error(&MD13.replace("79 mm", "-79 mm")).param.as_deref(), Some("crank_radius"));
        assert_eq!(error(&MD13.replace("131.01 mm", "0 mm")).param.as_deref(), Some("bore"));
        let e = error(&MD13.replace("77.96 mm", "300 mm"));
        assert_eq!(e.param.as_deref(), Some("rod_cg_from_big_end"));
        assert!(e.valid.unwrap().contains("267.5"));
        assert_eq!(with("crankcase_pressure: -1 bar\n").param.as_deref(), Some("crankcase_pressure"));
        assert!(with("bore_offset: 1 mm\n").message.contains("bore_offset"));
        assert!(error(&MD13.replace("79 mm", "79 kg")).message.contains("mass"));
        // Non-finite inputs are block errors, not panics.
        let mut block = build(MD13).unwrap();
        let mut h = Harness::new(block.interface());
        assert!(h.step(&mut block, &inputs(f64::NAN, 100.0, 1e5, 0.0)).is_err());
    }
}
