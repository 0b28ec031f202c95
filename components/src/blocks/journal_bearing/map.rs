//! The `map` fidelity: the mobility method (Booker 1965; 001 ch 5.1.2). The journal centre is a
//! state, integrated from the load through the short-bearing mobility (exact half film, or
//! Booker's closed-form approximation) or a finite-length mobility tabulated from the `hd`
//! solver, with Greenwood-Tripp asperity contact carrying part of the load (001 ch 5.1.2).
//! Friction power = shear + squeeze + contact (001 ch 5.1.3, 002 eqs 11-13); the peak pressure
//! is the short-bearing squeeze film's (`physics::short_bearing::PeakSamples`).

use super::{clamp_eps, err, Conditions, Evaluation, Film, Model};
use crate::block::{BlockError, Cost, StepContext};
use crate::physics::mobility::{bearing_friction, mixed_lubrication_velocity, AsperityFriction, MobilityModel};
use crate::physics::short_bearing::{side_flow as short_bearing_side_flow, wedge_speed};

/// The `map` model: the film and the mobility it integrates.
pub(super) struct Map {
    film: Film,
    mobility: Box<dyn MobilityModel>,
    /// The last `(film temperature, viscosity)`: the temperature rarely changes between
    /// evaluations, and the viscosity law costs an exponential.
    viscosity_at: Option<(f64, f64)>,
}

impl Map {
    pub(super) fn new(film: Film, mobility: Box<dyn MobilityModel>) -> Map {
        Map { film, mobility, viscosity_at: None }
    }
}

impl Model for Map {
    fn evaluate(&mut self, _ctx: &StepContext, x: &[f64], at: &Conditions) -> Result<Evaluation, BlockError> {
        let temperature = at.temperature;
        let (load, omega_j, omega_h) = (at.load, at.journal_speed, at.housing_speed);
        let film = &self.film;
        let viscosity = match self.viscosity_at {
            Some((t, mu)) if t.to_bits() == temperature.to_bits() => mu,
            _ => {
                let mu = film.oil.viscosity(temperature);
                self.viscosity_at = Some((temperature, mu));
                mu
            }
        };
        let eps = clamp_eps(x);
        let (velocity, fc) = mixed_lubrication_velocity(
            self.mobility.as_ref(),
            eps,
            load,
            omega_j,
            omega_h,
            &film.geometry,
            viscosity,
            &film.contact,
        )
        .map_err(err)?;
        let contact_force = (fc[0] * fc[0] + fc[1] * fc[1]).sqrt();
        let film_load = [load[0] - fc[0], load[1] - fc[1]];
        let f = bearing_friction(
            &film.geometry,
            viscosity,
            eps,
            velocity,
            film_load,
            omega_j,
            omega_h,
            AsperityFriction { normal_force: contact_force, coefficient: film.boundary_friction },
        )
        .map_err(err)?;
        let c = film.geometry.clearance;
        let magnitude = (eps[0] * eps[0] + eps[1] * eps[1]).sqrt();
        let min_film = c * (1.0 - magnitude);
        let omega_bar = 0.5 * (omega_j + omega_h);
        Ok(Evaluation {
            friction_torque: f.torque_on_journal,
            friction_power: f.total().max(0.0),
            eps,
            min_film,
            peak_pressure: film.samples.squeeze_peak_pressure(&film.geometry, viscosity, eps, velocity, omega_bar),
            shear: f.shear(),
            squeeze: f.squeeze,
            contact: f.contact,
            contact_force,
            regime: film.regime(min_film),
            eps_rate: [velocity[0] / c, velocity[1] / c],
            iterations: 0.0,
            side_flow: short_bearing_side_flow(&film.geometry, magnitude, wedge_speed(omega_j, omega_h, 0.0))
                .map_err(err)?,
        })
    }

    fn film(&self) -> Option<&Film> {
        Some(&self.film)
    }

    fn centre_is_state(&self) -> bool {
        true
    }

    fn cost(&self) -> Cost {
        Cost::Micros(3.0)
    }
}
