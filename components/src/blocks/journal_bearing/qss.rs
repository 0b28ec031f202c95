//! The `qss` fidelity: the quasi-steady short bearing of 004 eqs 7-9. The journal sits at the
//! Ocvirk equilibrium of the instantaneous load (eccentricity from the Sommerfeld number, 004 eq
//! 8), friction from the Couette shear plus the load couple (004 eq 7), and Greenwood-Tripp
//! asperity contact at that position. The load's own rotation is not tracked (as in 004).

use super::{err, Conditions, Evaluation, Film, Model};
use crate::block::{BlockError, StepContext};
use crate::physics::mobility::asperity_contact_force;
use crate::physics::piston_friction::sign;
use crate::physics::short_bearing::quasi_steady;

/// The `qss` model: the film, no state.
pub(super) struct Qss {
    pub(super) film: Film,
}

impl Model for Qss {
    fn evaluate(&mut self, _ctx: &StepContext, _x: &[f64], at: &Conditions) -> Result<Evaluation, BlockError> {
        let film = &self.film;
        let viscosity = film.oil.viscosity(at.temperature);
        let q =
            quasi_steady(&film.geometry, viscosity, at.load, at.journal_speed, at.housing_speed, 0.0).map_err(err)?;
        let c = film.geometry.clearance;
        let eps = [q.eccentricity[0] / c, q.eccentricity[1] / c];
        let fc = asperity_contact_force(&film.geometry, eps, &film.contact).map_err(err)?;
        let contact_force = fc[0].hypot(fc[1]);
        let contact_torque = -sign(at.relative_speed) * film.boundary_friction * contact_force * at.radius;
        let contact = (contact_torque * at.relative_speed).abs();
        let shear = q.dissipated_power.max(0.0);
        Ok(Evaluation {
            friction_torque: q.torque_on_journal + contact_torque,
            friction_power: shear + contact,
            eps,
            min_film: q.minimum_film,
            peak_pressure: q.peak_pressure,
            shear,
            squeeze: 0.0,
            contact,
            contact_force,
            regime: film.regime(q.minimum_film),
            eps_rate: [0.0; 2],
            iterations: 0.0,
            side_flow: q.side_flow,
        })
    }

    fn film(&self) -> Option<&Film> {
        Some(&self.film)
    }
}
