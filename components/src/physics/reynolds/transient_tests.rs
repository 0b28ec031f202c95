//! Tests of the transient mass-conserving film (fill history): steady states are fixed points,
//! mass is conserved over a periodic orbit, and a whirl orbit approaches the quasi-steady film
//! of the rotating frame as the time step shrinks.

use super::*;
use std::f64::consts::{PI, TAU};

/// An MD13-like main bearing: D = 108 mm, L = 37 mm, c = 43 um, 0.01 Pa s, 1200 rpm.
fn main_bearing(supply: Supply) -> BearingProblem {
    let geometry = BearingGeometry { radius: 0.054, length: 0.037, radial_clearance: 43e-6 };
    let mut problem = BearingProblem::plain(geometry, 0.01);
    problem.cavitation = Cavitation::MassConserving;
    problem.supply = supply;
    problem.grid = GridSettings { n_theta: 48, n_z: 8, use_symmetry: true };
    problem
}

const OMEGA: f64 = 1200.0 * TAU / 60.0;
const SPEEDS: Speeds = Speeds { journal: OMEGA, housing: 0.0 };

fn hole(pressure: f64) -> Supply {
    Supply::Hole(SupplyHole { angle: PI / 2.0, axial_position: 0.0, diameter: 0.006, pressure })
}

/// A prescribed orbit: eps = e0 + e1 sin(w t), psi = psi0 + p1 sin(w t) + rate t.
#[derive(Clone, Copy)]
struct Orbit {
    e0: f64,
    e1: f64,
    psi0: f64,
    p1: f64,
    rate: f64,
    frequency: f64,
}

impl Orbit {
    fn state(&self, t: f64) -> JournalState {
        let w = self.frequency;
        let c = 43e-6;
        JournalState {
            eccentricity_ratio: self.e0 + self.e1 * (w * t).sin(),
            line_of_centres_angle: self.psi0 + self.p1 * (w * t).sin() + self.rate * t,
            eccentricity_rate: c * self.e1 * w * (w * t).cos(),
            line_of_centres_rate: self.p1 * w * (w * t).cos() + self.rate,
            speeds: SPEEDS,
        }
    }
}

/// Step a prescribed orbit over `periods` periods of `steps` steps; returns the cycle means of
/// the supply and side flows over the last period.
fn run_orbit(problem: BearingProblem, orbit: Orbit, periods: usize, steps: usize) -> (f64, f64, f64) {
    let mut solver = ReynoldsSolver::new(problem).unwrap();
    let period = TAU / orbit.frequency;
    let dt = period / steps as f64;
    let mut previous: Option<FilmField> = None;
    let (mut supply, mut side, mut min_fill) = (0.0, 0.0, 1.0f64);
    for k in 0..periods * steps {
        let t = k as f64 * dt;
        let flooded = solver.flooded_field();
        let history = FillHistory { field: previous.as_ref().unwrap_or(&flooded), dt };
        let sol = solver.solve_transient(&orbit.state(t), previous.as_ref(), Some(&history)).unwrap();
        if k >= (periods - 1) * steps {
            supply += sol.supply_flow / steps as f64;
            side += sol.side_flow / steps as f64;
            min_fill = min_fill.min(sol.field.fills().iter().cloned().fold(1.0, f64::min));
        }
        previous = Some(sol.field);
    }
    (supply, side, min_fill)
}

#[test]
fn explore() {
    let orbit = Orbit { e0: 0.6, e1: 0.2, psi0: -1.0, p1: 0.5, rate: 0.0, frequency: OMEGA / 2.0 };
    for (name, supply) in [("line", Supply::MaxFilmLine { pressure: 0.0 }), ("hole", hole(3e5))] {
        for steps in [90, 360] {
            let (q_in, q_out, min_fill) = run_orbit(main_bearing(supply), orbit, 3, steps);
            println!("{name} steps {steps}: supply {q_in:.4e} side {q_out:.4e} ratio {:.4} min fill {min_fill:.3}", q_in / q_out);
        }
    }
}
