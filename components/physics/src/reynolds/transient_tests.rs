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

fn groove(pressure: f64) -> Supply {
    Supply::CircumferentialGroove { width: 0.005, pressure }
}

/// An orbit that swings the line of centres by +-0.5 rad and the eccentricity ratio between
/// 0.4 and 0.8 at half the shaft frequency: cavitation and reformation every period.
const SWING: Orbit = Orbit { e0: 0.6, e1: 0.2, psi0: -1.0, p1: 0.5, rate: 0.0, frequency: OMEGA / 2.0 };

/// Mass conservation of the transient film (the side and inlet flows): over the last
/// of three periods of a periodic orbit the mean supply flow equals the mean side flow, since
/// the film content returns to its start. Measured: 0.13 % (hole), 0.5 % (line) at 360 steps a
/// period; the residue is the first-order time discretisation, so the coarser step is worse.
#[test]
fn mass_is_conserved_over_a_periodic_orbit() {
    for (label, supply, steps, tolerance) in [
        ("hole, 360 steps", hole(3e5), 360, 0.003),
        ("supply line, 360 steps", Supply::MaxFilmLine { pressure: 0.0 }, 360, 0.006),
        ("groove, 180 steps", groove(3e5), 180, 0.006),
    ] {
        let (supply_flow, side_flow, min_fill) = run_orbit(main_bearing(supply), SWING, 3, steps);
        let error = supply_flow / side_flow - 1.0;
        println!("{label}: supply {supply_flow:.4e} m3/s, side {side_flow:.4e} m3/s, error {error:+.2e}, min fill {min_fill:.3}");
        assert!(min_fill < 0.9, "{label}: the orbit must cavitate (min fill {min_fill})");
        assert!(error.abs() < tolerance, "{label}: supply {supply_flow} vs side flow {side_flow}");
    }
}

/// A steady state is a fixed point: at the quasi-steady equilibrium of a steady load, the
/// transient centre-velocity solve with that film as history finds no velocity and the same
/// film, for a short and a very long step; from a flooded history with a very long step the
/// history term vanishes and the transient solve is the quasi-steady one.
#[test]
fn steady_state_is_a_fixed_point_of_the_transient_film() {
    for supply in [Supply::MaxFilmLine { pressure: 0.0 }, hole(3e5), groove(3e5)] {
        let mut solver = ReynoldsSolver::new(main_bearing(supply)).unwrap();
        let load = [3000.0, -9000.0];
        let eq = solver.solve_for_load(load, SPEEDS, None).unwrap();
        let (eps, psi) = (eq.solution.state.eccentricity_ratio, eq.solution.state.line_of_centres_angle);
        let quasi_steady = solver.solve_centre_velocity(eps, psi, SPEEDS, load, None).unwrap();
        let c = 43e-6;
        let flooded = solver.flooded_field();
        for (history_field, dt) in [(&eq.solution.field, 1e-4), (&eq.solution.field, 1e3), (&flooded, 1e6)] {
            let history = FillHistory { field: history_field, dt };
            let cv = solver.solve_centre_velocity_transient(eps, psi, SPEEDS, load, None, Some(history)).unwrap();
            let speed = c * OMEGA;
            println!(
                "{supply:?} dt {dt:.0e}: e_dot {:.2e} m/s (qs {:.2e}), psi_dot {:.2e} rad/s (qs {:.2e})",
                cv.eccentricity_rate,
                quasi_steady.eccentricity_rate,
                cv.line_of_centres_rate,
                quasi_steady.line_of_centres_rate
            );
            assert!((cv.eccentricity_rate - quasi_steady.eccentricity_rate).abs() < 1e-4 * speed);
            assert!((cv.line_of_centres_rate - quasi_steady.line_of_centres_rate).abs() < 1e-4 * OMEGA);
            let worst_fill = cv
                .solution
                .field
                .fills()
                .iter()
                .zip(eq.solution.field.fills())
                .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(worst_fill < 1e-3, "{supply:?} dt {dt}: fill differs by {worst_fill}");
        }
    }
}

/// A journal whirling at constant eccentricity is steady in the frame of the line of centres:
/// stepped in time in the housing frame (the fill remapped by the turn of the grid each step),
/// the transient film approaches the quasi-steady film of the rotating frame. The residue is
/// the numerical diffusion of the two transports (first-order upwind in the rotating frame,
/// interpolation and backward Euler in the housing frame).
/// The force difference between the transient film after one whirl period and the
/// quasi-steady film of the rotating frame, on a grid of `n_theta` columns.
fn whirl_difference(n_theta: usize, steps: usize) -> f64 {
    let whirl = Orbit { e0: 0.6, e1: 0.0, psi0: 0.3, p1: 0.0, rate: 0.25 * OMEGA, frequency: 0.25 * OMEGA };
    let mut problem = main_bearing(Supply::MaxFilmLine { pressure: 0.0 });
    problem.grid.n_theta = n_theta;
    let mut solver = ReynoldsSolver::new(problem).unwrap();
    let dt = TAU / whirl.frequency / steps as f64;
    let mut previous: Option<FilmField> = None;
    let mut last = None;
    for k in 0..steps {
        let flooded = solver.flooded_field();
        let history = FillHistory { field: previous.as_ref().unwrap_or(&flooded), dt };
        let sol = solver.solve_transient(&whirl.state(k as f64 * dt), previous.as_ref(), Some(&history)).unwrap();
        previous = Some(sol.field.clone());
        last = Some(sol);
    }
    let transient = last.unwrap();
    let quasi_steady = solver.solve(&transient.state, None).unwrap();
    let (a, b) = (transient.force_line_of_centres, quasi_steady.force_line_of_centres);
    (a[0] - b[0]).hypot(a[1] - b[1]) / b[0].hypot(b[1])
}

/// A journal whirling at constant eccentricity is steady in the frame of the line of centres:
/// stepped in time in the housing frame (the fill remapped by the turn of the grid each step),
/// the transient film approaches the quasi-steady film of the rotating frame. The residue is
/// the numerical diffusion of the two fill transports (first-order upwind in the rotating
/// frame; interpolation and backward Euler in the housing frame), so it falls with the grid.
#[test]
fn a_steady_whirl_approaches_the_rotating_frame_film() {
    let coarse = whirl_difference(48, 360);
    let fine = whirl_difference(96, 360);
    println!("whirl at omega/4, force difference transient vs rotating-frame film: {coarse:.3e} (48 columns), {fine:.3e} (96)");
    assert!(fine < 0.6 * coarse && coarse < 0.06, "{coarse} {fine}");
}
