//! `contact: penalty`: the valve lift and velocity are states. The contact force is the penalty
//! force of 000 eq 2 on the penetration of the follower into the cam (along the normal), the
//! friction at sliding contacts the stick-slip law of 000 eq 3 with the lubricated coefficient
//! as its dynamic coefficient, and the train (reduced mass at the cam) obeys `m x'' = F_N
//! cos(alpha) + F_t sin(alpha) - ratio (F_spring + F_gas + F_guide) - F_bore`. When the spring
//! cannot hold it the follower leaves the cam (valve float) and `separation` shows the gap.
//!
//! The states are stiff (the contact stiffness): `end_step` replaces the simulator's step by an
//! RK4 integration in sub-steps of at most `0.2 / omega_n` (a thirtieth of the contact's natural
//! period, `omega_n^2 = k / m`), from the state the block saw at the start of the step, the cam
//! turning at the step's speed. The first step starts from the quasi-static state at the first
//! cam angle (the kinematic balance carried by the static penetration).

use super::kinematic::follow_the_cam;
use super::runtime::{Balance, Contact, Evaluation, Kinematics, Operating, Train};
use crate::block::{show, BlockError, BlockWarning, Quantity, StepContext};
use crate::physics::contact::{penalty_contact_force, penalty_static_penetration, stick_slip_friction_coefficient};
use crate::physics::ode::rk4_step;

/// Most penalty sub-steps in one simulator step (a guard against a step of unbounded length).
const MAX_SUBSTEPS: f64 = 1e5;

/// Built penalty contact.
#[derive(Clone, Copy, Debug)]
pub(super) struct Penalty {
    pub stiffness: f64,
    pub exponent: f64,
    pub max_damping: f64,
    pub penetration_depth: f64,
    pub static_coefficient: f64,
    pub stiction_velocity: f64,
    pub transition_velocity: f64,
    /// Largest RK4 sub-step, s.
    pub max_substep: f64,
}

impl Penalty {
    /// Penetration (m) at which the penalty force is `force`.
    fn static_penetration(&self, force: f64) -> f64 {
        penalty_static_penetration(self.stiffness, self.exponent, force)
    }
}

/// The penalty fidelity: the contact parameters and the state at the start of a step.
#[derive(Clone, Copy, Debug)]
pub(super) struct PenaltyContact {
    p: Penalty,
    /// `(time, state)` of the last two evaluations, to find the state at the start of a step.
    step_starts: [(f64, [f64; 2]); 2],
    initialised: bool,
    warned_float: bool,
}

impl PenaltyContact {
    pub(super) fn new(p: Penalty) -> Self {
        PenaltyContact { p, step_starts: [(f64::NAN, [0.0; 2]); 2], initialised: false, warned_float: false }
    }

    /// The force balance with the penalty state `[valve lift, valve velocity]`.
    fn balance(&self, train: &Train, k: &Kinematics) -> Balance {
        let p = &self.p;
        let i = train.ratio;
        let [nx, ny] = k.g.normal;
        let [tx, ty] = k.g.tangent;
        let penetration = k.lift.lift - k.follower_lift;
        let rate = k.lift.velocity * k.omega - k.follower_velocity;
        let normal = penalty_contact_force(
            p.stiffness,
            p.exponent,
            p.max_damping,
            p.penetration_depth,
            penetration * ny,
            rate * ny,
        );
        let tangential = train.tangential(self, normal, k, true);
        let bore = train.bore_force(normal * nx + tangential.force * tx, k);
        let axial = normal * ny + tangential.force * ty;
        let acceleration = (axial - i * k.valve_load - bore) / train.mass_at_cam;
        Balance { normal, tangential, bore, separation: (-penetration).max(0.0), valve_acceleration: i * acceleration }
    }

    /// Evaluate with the penalty state `state`.
    fn evaluate_state(&self, train: &Train, op: Operating, state: [f64; 2]) -> Result<Evaluation, BlockError> {
        train.evaluate(op, Some(state), |k| self.balance(train, k))
    }

    /// The penalty state that balances the kinematic contact force at `op`.
    fn quasi_static_state(&self, train: &Train, op: Operating) -> Result<[f64; 2], BlockError> {
        let e = train.evaluate(op, None, |k| follow_the_cam(train, self, k))?;
        let (lift, g) = train.geometry_at(op.cam_angle - train.lobe_phase)?;
        let penetration = self.p.static_penetration(e.contact_force) / g.normal[1];
        Ok([train.ratio * (lift.lift - penetration), train.ratio * lift.velocity * op.cam_speed])
    }

    /// Integrate the penalty state over `duration` (s) from `start` by RK4 sub-steps, the cam
    /// turning at the constant `op.cam_speed`.
    fn integrate(&self, train: &Train, op: Operating, start: [f64; 2], duration: f64) -> Result<[f64; 2], BlockError> {
        let p = &self.p;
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
            let e = self.evaluate_state(train, Operating { cam_angle: op.cam_angle + op.cam_speed * t, ..op }, x)?;
            Ok([x[1], e.valve_acceleration])
        };
        for k in 0..n {
            x = rk4_step(&derivative, k as f64 * h, x, h)?;
        }
        Ok(x)
    }
}

impl Contact for PenaltyContact {
    const STATES: &'static [(&'static str, Quantity)] =
        &[("valve_lift", Quantity::Length), ("valve_velocity", Quantity::Velocity)];

    fn sliding_force(&self, film_friction: f64, normal: f64, sliding: f64, _regularisation: f64) -> f64 {
        let p = &self.p;
        let dynamic = film_friction / normal;
        stick_slip_friction_coefficient(
            sliding,
            p.stiction_velocity,
            p.static_coefficient,
            p.transition_velocity,
            dynamic,
        ) * normal
    }

    fn evaluate(&self, train: &Train, op: Operating, x: &[f64]) -> Result<Evaluation, BlockError> {
        self.evaluate_state(train, op, [x[0], x[1]])
    }

    fn initial_states(&self, train: &Train, x: &mut [f64]) {
        // On the base circle, at rest, the contact carrying the reduced preload.
        x[0] = -train.ratio * self.p.static_penetration(train.ratio * train.preload);
        x[1] = 0.0;
    }

    fn computing(&mut self, time: f64, x: &[f64]) {
        self.step_starts = [self.step_starts[1], (time, [x[0], x[1]])];
    }

    fn end_step(&mut self, train: &Train, ctx: &StepContext, op: Operating, x: &mut [f64]) -> Result<(), BlockError> {
        let start = if !self.initialised {
            // First step: start from the quasi-static state at the first cam angle rather than
            // from the base-circle initial state, which may be far from the cam.
            self.initialised = true;
            Some(self.quasi_static_state(train, op)?)
        } else {
            self.step_starts.iter().find(|(t, _)| *t == ctx.time).map(|(_, s)| *s)
        };
        if let Some(start) = start {
            let end = self.integrate(train, op, start, ctx.step_time)?;
            x[0] = end[0];
            x[1] = end[1];
        }
        Ok(())
    }

    fn warn(&mut self, e: &Evaluation, at: &dyn Fn() -> String) -> Option<BlockWarning> {
        if e.separation > 0.0 && !self.warned_float {
            self.warned_float = true;
            Some(BlockWarning {
                message: format!(
                    "valve float: the follower leaves the cam {} (gap {:.3} mm)",
                    at(),
                    e.separation * 1e3
                ),
            })
        } else {
            None
        }
    }
}
