//! `contact: kinematic`: the follower follows the cam exactly. The axial force the cam must
//! supply is `F = m a + ratio (F_spring + F_gas + F_guide) + F_bore` (004 eq 10's `F_V`, reduced
//! to the tappet), with `a = s'' omega^2`; the normal force follows from the axial balance
//! `F_N cos(alpha) + F_t sin(alpha) = F`, where the tangential force `F_t` (and the tappet bore
//! friction through the side load) depend on `F_N`: solved by fixed-point iteration. A negative
//! `F` means the spring cannot hold the follower on the cam at this speed: `contact_force`
//! reports the (negative) required force, friction is zero, and a warning gives the speed and
//! angle once.

use super::runtime::{Balance, Contact, Evaluation, Kinematics, Operating, Train};
use crate::block::{BlockError, BlockWarning, Quantity};
use crate::physics::piston_friction::regularised_sign;

/// Most fixed-point iterations of the normal force.
const MAX_ITERATIONS: usize = 50;

/// The force balance of a follower that follows the cam, with the sliding friction law of
/// `fidelity` (the penalty fidelity starts from it).
pub(super) fn follow_the_cam<C: Contact>(train: &Train, fidelity: &C, k: &Kinematics) -> Balance {
    let i = train.ratio;
    let [nx, ny] = k.g.normal;
    let [tx, ty] = k.g.tangent;
    let acceleration = k.lift.acceleration * k.omega * k.omega;
    let required = train.mass_at_cam * acceleration + i * k.valve_load;
    let mut normal = required / ny;
    let tangential_at = |normal: f64| train.tangential(fidelity, normal, k, false);
    // The normal force of the last tangential evaluation, whose film state is reported.
    let mut evaluated = 0.0;
    let mut tangential = tangential_at(0.0);
    let mut bore = train.bore_force(0.0, k);
    if required > 0.0 {
        for _ in 0..MAX_ITERATIONS {
            evaluated = normal;
            tangential = tangential_at(normal);
            bore = train.bore_force(normal * nx + tangential.force * tx, k);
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
        bore = train.bore_force(0.0, k);
        normal = (required + bore) / ny;
    }
    if train.roller.is_some() && evaluated > 0.0 {
        tangential.state = train.contact.state_with(&k.lubricant, evaluated, k.g.reduced_radius, k.velocities);
    }
    Balance { normal, tangential, bore, separation: 0.0, valve_acceleration: i * acceleration }
}

/// The kinematic fidelity: no states; warns once when the follower would leave the cam.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Kinematic {
    warned_contact_loss: bool,
}

impl Contact for Kinematic {
    const STATES: &'static [(&'static str, Quantity)] = &[];

    fn sliding_force(&self, film_friction: f64, _normal: f64, sliding: f64, regularisation: f64) -> f64 {
        film_friction * regularised_sign(sliding, regularisation)
    }

    fn evaluate(&self, train: &Train, op: Operating, _x: &[f64]) -> Result<Evaluation, BlockError> {
        train.evaluate(op, None, |k| follow_the_cam(train, self, k))
    }

    fn warn(&mut self, e: &Evaluation, at: &dyn Fn() -> String) -> Option<BlockWarning> {
        if e.contact_force < 0.0 && !self.warned_contact_loss {
            self.warned_contact_loss = true;
            Some(BlockWarning {
                message: format!(
                    "the follower loses contact with the cam {}: the required contact force is {:.1} N; the \
                     spring cannot hold the train at this speed (the kinematic model goes on as if it could; \
                     `contact: penalty` models the valve float)",
                    at(),
                    e.contact_force
                ),
            })
        } else {
            None
        }
    }
}
