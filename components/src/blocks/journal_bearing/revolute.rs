//! The `revolute` fidelity: a revolute joint with a constant friction coefficient (001 table 2),
//! `T = -mu |F| R sign(omega_rel)` with `omega_rel = journal_speed - housing_speed`. No film: the
//! film outputs read NaN.

use super::{Conditions, Evaluation, Model};
use crate::block::{BlockError, StepContext};
use crate::physics::piston_friction::sign;

/// Friction torque of a revolute joint with a constant friction coefficient: `T = -mu |F| R
/// sign(omega_rel)` (N.m, on the journal), zero at zero relative speed.
pub fn revolute_friction_torque(
    friction_coefficient: f64,
    load_magnitude: f64,
    radius: f64,
    relative_speed: f64,
) -> f64 {
    -sign(relative_speed) * friction_coefficient * load_magnitude * radius
}

/// The `revolute` model: its friction coefficient.
pub(super) struct Revolute {
    pub(super) friction_coefficient: f64,
}

impl Model for Revolute {
    fn evaluate(&mut self, _ctx: &StepContext, _x: &[f64], at: &Conditions) -> Result<Evaluation, BlockError> {
        let t = revolute_friction_torque(
            self.friction_coefficient,
            at.load[0].hypot(at.load[1]),
            at.radius,
            at.relative_speed,
        );
        let p = (t * at.relative_speed).abs();
        Ok(Evaluation {
            friction_torque: t,
            friction_power: p,
            eps: [f64::NAN; 2],
            min_film: f64::NAN,
            peak_pressure: f64::NAN,
            shear: p,
            squeeze: 0.0,
            contact: 0.0,
            contact_force: f64::NAN,
            regime: f64::NAN,
            eps_rate: [0.0; 2],
            iterations: 0.0,
            side_flow: f64::NAN,
        })
    }
}
