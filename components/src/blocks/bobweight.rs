//! Bobweight block (`type: bobweight`): a mass clamped on a crank pin in place of a con-rod,
//! the "master weight" of a strip test (001 ch 6.4: "the removal of the connecting rods and the
//! piston assembly requires the addition of another rotating mass on to the crankshaft";
//! 001 ch 7.1.2: bobweights "which weigh the same as the rotating mass of the PCU").
//!
//! A mass `m` whose centre sits on the pin centre turns with the crank at radius `r`, so the only
//! force it puts on the pin is its centrifugal force (plus the tangential inertia force when the
//! speed changes):
//!
//! `F = m r omega^2 e_r - m r alpha e_t`,  `e_r = (-sin th, cos th)`, `e_t = (-cos th, -sin th)`,
//!
//! in the cylinder frame of the contract (pin at `r e_r`, `th` the throw angle, counterclockwise
//! rotation, `e_t = d e_r / d th`). It is the rotating part of the con-rod's two-mass model
//! without the reciprocating part, the gas force or any friction, so the main bearings see the
//! rotating load of the rods and nothing else.

use schemars::{JsonSchema, Schema, SchemaGenerator};
use serde::{Deserialize, Serialize};

use crate::block::BlockType;
use crate::block::{
    require_positive, Block, BlockError, BlockSpec, BuildContext, BuildError, Inputs, Interface, Outputs, Quantity,
    StepContext,
};
use crate::units::{Length, Mass};

/// A bobweight on one crank pin.
#[derive(Debug, Clone, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BobweightSpec {
    /// The mass it carries (a strip test uses the rotating mass of the rod it replaces), >= 0.
    pub mass: Mass,
    /// Radius of its centre of mass: the crank radius.
    pub crank_radius: Length,
}

crate::ports! {
    inputs {
        throw_angle: input(Quantity::Angle, "crank angle of its pin from the cylinder's firing TDC, rad"),
        crank_speed: input(Quantity::AngularVelocity, "crankshaft angular velocity, rad/s"),
        crank_acceleration: optional(Quantity::AngularAcceleration, 0.0, "crankshaft angular acceleration, rad/s2 (open: steady speed)"),
    }
    outputs {
        throw_force: output(Quantity::ForceVector, "force the bobweight exerts on its crank pin, cylinder frame, N"),
    }
}

/// Catalogue entry.
pub const TYPE: BlockType = BlockType {
    tag: "bobweight",
    summary: "Mass on a crank pin in place of a con-rod (strip-test master weight): centrifugal pin load",
    sources: "001 ch 6.4 and 7.1.2 (bobweights of the rotating mass); rigid-body inertia",
    fidelities: &[],
    default_group: None,
    ports: PORTS,
    example: "type: bobweight\nmass: 2.9 kg\ncrank_radius: 79 mm\n",
    schema,
    roles: crate::block::Roles {
        teardown: crate::block::Teardown::MasterWeight {
            throw_angle: IN.throw_angle,
            crank_speed: IN.crank_speed,
            throw_force: OUT.throw_force,
        },
        ..crate::block::Roles::PLAIN
    },
};

fn schema(g: &mut SchemaGenerator) -> Schema {
    <BobweightSpec as JsonSchema>::json_schema(g)
}

#[typetag::serde(name = "bobweight")]
impl BlockSpec for BobweightSpec {
    fn build(&self, _ctx: &BuildContext<'_>) -> Result<Box<dyn Block>, BuildError> {
        let mass = self.mass.si();
        if !(mass >= 0.0 && mass.is_finite()) {
            return Err(BuildError::param("mass", format!("must be >= 0 and finite, got {mass} kg"))
                .valid("a mass >= 0, e.g. `2.9 kg`"));
        }
        let crank_radius = require_positive("crank_radius", self.crank_radius.si())?;
        let interface = Interface::new(&PORTS).single_section();
        Ok(Box::new(Bobweight {
            mass_radius: mass * crank_radius,
            in_throw_angle: interface.input(IN.throw_angle),
            in_crank_speed: interface.input(IN.crank_speed),
            in_crank_acceleration: interface.input(IN.crank_acceleration),
            out_throw_force: interface.output(OUT.throw_force),
            interface,
        }))
    }
}

/// The built bobweight.
struct Bobweight {
    interface: Interface,
    /// `m r`, kg m.
    mass_radius: f64,
    in_throw_angle: usize,
    in_crank_speed: usize,
    in_crank_acceleration: usize,
    out_throw_force: usize,
}

/// Force of a mass `m r` turning with the pin at throw angle `th`, speed `omega` and angular
/// acceleration `alpha`, on the pin, in the cylinder frame.
pub fn bobweight_force(mass_radius: f64, th: f64, omega: f64, alpha: f64) -> [f64; 2] {
    let (s, c) = th.sin_cos();
    let centrifugal = mass_radius * omega * omega;
    let tangential = -mass_radius * alpha;
    [-s * centrifugal - c * tangential, c * centrifugal - s * tangential]
}

impl Block for Bobweight {
    fn interface(&self) -> &Interface {
        &self.interface
    }

    fn phase_shiftable(&self) -> bool {
        true
    }

    fn compute(
        &mut self,
        _section: usize,
        _ctx: &StepContext,
        _x: &[f64],
        inputs: Inputs<'_>,
        outputs: &mut Outputs<'_>,
    ) -> Result<(), BlockError> {
        let f = bobweight_force(
            self.mass_radius,
            inputs.get(self.in_throw_angle),
            inputs.get(self.in_crank_speed),
            inputs.get(self.in_crank_acceleration),
        );
        outputs.set_vector(self.out_throw_force, f);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centrifugal_force_points_out_along_the_pin() {
        let (m, r, w) = (2.0, 0.05, 150.0);
        for th in [0.0, 0.7, 2.0, 4.0] {
            let f = bobweight_force(m * r, th, w, 0.0);
            let pin = [-th.sin(), th.cos()];
            let mag = (f[0] * f[0] + f[1] * f[1]).sqrt();
            assert!((mag - m * r * w * w).abs() < 1e-9 * mag);
            assert!((f[0] * pin[0] + f[1] * pin[1] - mag).abs() < 1e-9 * mag, "radial outwards at {th}");
        }
    }

    #[test]
    fn angular_acceleration_gives_the_tangential_inertia_force() {
        // The pin accelerates along e_t = d e_r / d th; the mass resists: F = -m r alpha e_t.
        let th: f64 = 0.4;
        let f = bobweight_force(0.1, th, 0.0, 50.0);
        let et = [-th.cos(), -th.sin()];
        assert!((f[0] - (-5.0 * et[0])).abs() < 1e-12 && (f[1] - (-5.0 * et[1])).abs() < 1e-12);
    }

    #[test]
    fn a_negative_mass_is_a_parameter_error() {
        let err = crate::test_support::TestBuild::new("type: bobweight\nmass: -1 kg\ncrank_radius: 50 mm\n").error();
        assert_eq!(err.param.as_deref(), Some("mass"));
    }
}
