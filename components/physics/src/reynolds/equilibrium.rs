//! Load equilibrium (position for a load, 000 eqs 6 and 9-12) and the centre velocity that
//! balances a load at a given position (quasi-steady dynamics for the `map` / `hd` fidelities).
//!
//! **Equilibrium.** When the problem turns with the line of centres (no supply hole), the film
//! force in the line-of-centres frame depends on the eccentricity ratio only, so the two
//! equations of 000 eq 6 split: `|F(eps)| = W` is solved for `u = ln(eps / (1 - eps))` (in
//! which `ln |F|` is nearly linear from the light-load limit `F ~ eps` to the heavy-load limit
//! `F ~ (1 - eps)^-k`) by a secant iteration started with one finite-difference Newton step and
//! safeguarded by bisection, and the line of centres then follows exactly: `psi = gamma - beta`
//! with `gamma` the direction of the required film force and `beta = atan2(F_t, F_r)`. With a
//! supply hole fixed in the housing, Newton's method of 000 eqs 9-12 runs on the journal centre
//! position `(eps cos psi, eps sin psi)` (smooth through the centre) with a forward-difference
//! Jacobian, a step limited to half the remaining distance to the wall and a backtracking line
//! search. Every film solve is warm-started from the previous one.
//!
//! **Centre velocity.** The right-hand side of the Reynolds equation is linear in
//! `(e_dot, psi_dot)` (module documentation of [`super`]). With no cavitation the film force
//! is therefore `F = F_0 + J v`, `J` the forces of the two unit-velocity solutions; with
//! cavitation the pressure is piecewise linear in `v` (linear while the cavitated set is
//! fixed). The solve is a semi-smooth Newton iteration: solve the film at `v`, solve the two
//! linear unit problems with the current cavitated nodes (and supply nodes) held at zero, solve
//! the 2x2 system `F(v) + J dv = -load`, repeat until the force balances the load. For the
//! Swift-Stieber model `J` is exact on each piece, so it ends in a few iterations; for the
//! mass-conserving model it neglects the motion of the reformation boundary, so there a step is
//! accepted only if it reduces the residual (backtracking), with a finite-difference Jacobian
//! of the full film force as the fallback (`mass_conserving_step`). The quasi-steady
//! mass-conserving force can be discontinuous (two fill solutions coexist) and then has no
//! balancing velocity: the solve is an error.

use std::f64::consts::PI;

use super::grid::{self, Layout, Node};
use super::kernel::{self, Work};
use super::outputs::FilmSolution;
use super::{
    BearingProblem, Cavitation, FillHistory, FilmField, JournalState, ReynoldsError, ReynoldsSolver, Speeds, Supply,
};

/// The journal position at which the film carries a load.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadEquilibrium {
    /// The film at equilibrium (its state holds the eccentricity ratio and line of centres).
    pub solution: FilmSolution,
    /// Newton / secant iterations.
    pub iterations: usize,
    /// Film solves, including the finite-difference ones.
    pub film_solves: usize,
    /// Final force residual `|F + load| / |load|`.
    pub residual: f64,
}

/// The journal centre velocity at which the film carries a load at a given position.
#[derive(Clone, Debug, PartialEq)]
pub struct CentreVelocitySolution {
    /// `e_dot`, m/s.
    pub eccentricity_rate: f64,
    /// `psi_dot` in the housing frame, rad/s.
    pub line_of_centres_rate: f64,
    /// Centre velocity relative to the housing, housing frame, m/s.
    pub centre_velocity: [f64; 2],
    /// The film at that velocity.
    pub solution: FilmSolution,
    /// Newton iterations.
    pub iterations: usize,
    /// Nonlinear film solves.
    pub film_solves: usize,
    /// Linear unit-velocity solves.
    pub linear_solves: usize,
    /// Final force residual over the force scale (`max(|load|, F_ref)`).
    pub residual: f64,
    unit_fields: [Vec<f64>; 2],
}

/// The fixed data of one mass-conserving centre-velocity step.
#[derive(Clone, Copy, Debug)]
struct MassConservingStep {
    eccentricity_ratio: f64,
    line_of_centres_angle: f64,
    speeds: Speeds,
    load: [f64; 2],
    scale: f64,
    velocity_scale: [f64; 2],
    iterations: usize,
    tolerance: f64,
}

fn logit(eps: f64) -> f64 {
    (eps / (1.0 - eps)).ln()
}

fn logistic(u: f64) -> f64 {
    1.0 / (1.0 + (-u).exp())
}

/// Characteristic film force `6 mu |U_m| L R^2 / c^2` plus the supply pressure on the
/// projected area: the scale of force residuals when the load is small.
fn reference_force(problem: &BearingProblem, mean_velocity: f64) -> f64 {
    let g = &problem.geometry;
    let supply = match problem.supply {
        Supply::None => 0.0,
        Supply::MaxFilmLine { pressure } => pressure,
        Supply::Hole(h) => h.pressure,
        Supply::CircumferentialGroove { pressure, .. } => pressure,
    };
    6.0 * problem.lubricant.viscosity * mean_velocity.abs() * g.length * (g.radius / g.radial_clearance).powi(2)
        + (supply + problem.edge_pressure) * g.length * 2.0 * g.radius
}

/// Film force of a pressure field, housing frame.
fn film_force(layout: &Layout, work: &Work, radius: f64, p: &[f64]) -> [f64; 2] {
    let n = layout.n_theta;
    let rda = radius * layout.d_alpha;
    let mut f = [0.0f64; 2];
    for j in 0..layout.n_rows {
        let area = rda * layout.row_width[j];
        for i in 0..n {
            let pk = p[j * n + i] * area;
            f[0] -= pk * work.cols[i].cos_theta;
            f[1] -= pk * work.cols[i].sin_theta;
        }
    }
    [f[0] * layout.multiplier, f[1] * layout.multiplier]
}

fn solve_2x2(a: [[f64; 2]; 2], b: [f64; 2]) -> Option<[f64; 2]> {
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    let scale = a[0][0].abs().max(a[0][1].abs()).max(a[1][0].abs()).max(a[1][1].abs());
    if !(det.is_finite() && det.abs() > 1e-14 * scale * scale) {
        return None;
    }
    Some([(b[0] * a[1][1] - a[0][1] * b[1]) / det, (a[0][0] * b[1] - b[0] * a[1][0]) / det])
}

impl ReynoldsSolver {
    /// The journal position (eccentricity ratio and line of centres) at which the film carries
    /// `load`, the external force on the journal in the housing frame (N), with no centre
    /// velocity. `start` (a previous solution of this solver) gives the first guess and the
    /// warm start; without it the iteration starts at `eps = 0.5`.
    pub fn solve_for_load(
        &mut self,
        load: [f64; 2],
        speeds: Speeds,
        start: Option<&FilmSolution>,
    ) -> Result<LoadEquilibrium, ReynoldsError> {
        if !(load[0].is_finite() && load[1].is_finite()) {
            return Err(ReynoldsError::InvalidInput(format!("load must be finite, got {load:?}")));
        }
        let w = load[0].hypot(load[1]);
        if self.layout.aligned && w > 0.0 {
            self.equilibrium_aligned(load, speeds, start)
        } else {
            self.equilibrium_cartesian(load, speeds, start)
        }
    }

    fn equilibrium_aligned(
        &mut self,
        load: [f64; 2],
        speeds: Speeds,
        start: Option<&FilmSolution>,
    ) -> Result<LoadEquilibrium, ReynoldsError> {
        let settings = self.problem.solver;
        let w = load[0].hypot(load[1]);
        let ln_w = w.ln();
        let gamma = (-load[1]).atan2(-load[0]);
        let eps_max = settings.max_eccentricity_ratio;
        let (u_min, u_max) = (logit(1e-9), logit(eps_max));
        let mut psi = start.map(|s| s.state.line_of_centres_angle).unwrap_or(0.0);
        let mut u = start.map(|s| logit(s.state.eccentricity_ratio.clamp(1e-6, eps_max))).unwrap_or(0.0);
        let mut field: Option<FilmField> = start.map(|s| s.field.clone());
        let mut solves = 0;
        let mut eval = |solver: &mut ReynoldsSolver, u: f64, psi: f64, field: &Option<FilmField>| {
            let state = JournalState::steady(logistic(u), psi, speeds);
            let sol = solver.solve(&state, field.as_ref())?;
            solves += 1;
            Ok::<FilmSolution, ReynoldsError>(sol)
        };
        let mut sol = eval(self, u, psi, &field)?;
        field = Some(sol.field.clone());
        let mut g = sol.load_capacity.ln() - ln_w;
        let (mut lo, mut hi) = (u_min, u_max);
        let mut previous: Option<(f64, f64)> = None;
        let mut iterations = 0;
        while g.abs() > settings.force_tolerance {
            if iterations >= settings.max_outer_iterations {
                return Err(ReynoldsError::NotConverged {
                    stage: "load equilibrium (eccentricity)",
                    iterations,
                    residual: g.abs(),
                    tolerance: settings.force_tolerance,
                });
            }
            iterations += 1;
            if g < 0.0 {
                lo = lo.max(u);
            } else {
                hi = hi.min(u);
            }
            let slope = match previous {
                Some((u_prev, g_prev)) if (u - u_prev).abs() > 1e-12 => (g - g_prev) / (u - u_prev),
                _ => {
                    let du = 1e-3;
                    let probe = eval(self, u + du, psi, &field)?;
                    (probe.load_capacity.ln() - ln_w - g) / du
                }
            };
            let mut u_next = if slope > 0.0 && slope.is_finite() { u - g / slope } else { f64::NAN };
            if !(u_next > lo && u_next < hi) {
                if hi >= u_max && g < 0.0 && (u_next.is_nan() || u_next >= hi) {
                    // Bracket not closed above: probe the limit.
                    let at_max = eval(self, u_max, psi, &field)?;
                    if at_max.load_capacity < w {
                        return Err(ReynoldsError::LoadTooHigh {
                            load: w,
                            capacity: at_max.load_capacity,
                            max_eccentricity_ratio: eps_max,
                        });
                    }
                    hi = u_max;
                }
                u_next = if u_next.is_finite() && u_next > lo && u_next < hi {
                    u_next
                } else if lo <= u_min {
                    u - 2.0
                } else if hi >= u_max {
                    (u + 2.0).min(0.5 * (lo + hi))
                } else {
                    0.5 * (lo + hi)
                };
            }
            previous = Some((u, g));
            u = u_next;
            sol = eval(self, u, psi, &field)?;
            field = Some(sol.field.clone());
            g = sol.load_capacity.ln() - ln_w;
        }
        // Turn the line of centres so the force points where the load requires.
        let beta = sol.force_line_of_centres[1].atan2(sol.force_line_of_centres[0]);
        psi = grid::wrap_angle(gamma - beta);
        let sol = eval(self, u, psi, &field)?;
        let residual = (sol.force[0] + load[0]).hypot(sol.force[1] + load[1]) / w;
        Ok(LoadEquilibrium { solution: sol, iterations, film_solves: solves, residual })
    }

    fn equilibrium_cartesian(
        &mut self,
        load: [f64; 2],
        speeds: Speeds,
        start: Option<&FilmSolution>,
    ) -> Result<LoadEquilibrium, ReynoldsError> {
        let settings = self.problem.solver;
        let radius = self.problem.geometry.radius;
        let w = load[0].hypot(load[1]);
        let mean_velocity = radius * 0.5 * (speeds.journal - speeds.housing);
        let scale = w.max(reference_force(&self.problem, mean_velocity) * 1e-6).max(f64::MIN_POSITIVE);
        let eps_max = settings.max_eccentricity_ratio;
        let mut x = match start {
            Some(s) => {
                let e = s.state.eccentricity_ratio;
                [e * s.state.line_of_centres_angle.cos(), e * s.state.line_of_centres_angle.sin()]
            }
            None => {
                let gamma = (-load[1]).atan2(-load[0]);
                let turn = if mean_velocity >= 0.0 { -2.0 * PI / 3.0 } else { 2.0 * PI / 3.0 };
                let eps = if w > 0.0 { 0.5 } else { 0.0 };
                [eps * (gamma + turn).cos(), eps * (gamma + turn).sin()]
            }
        };
        let mut field: Option<FilmField> = start.map(|s| s.field.clone());
        let mut solves = 0;
        let mut eval = |solver: &mut ReynoldsSolver, x: [f64; 2], field: &Option<FilmField>| {
            let eps = x[0].hypot(x[1]);
            let psi = if eps > 0.0 { x[1].atan2(x[0]) } else { 0.0 };
            let sol = solver.solve(&JournalState::steady(eps, psi, speeds), field.as_ref())?;
            solves += 1;
            let r = [(sol.force[0] + load[0]) / scale, (sol.force[1] + load[1]) / scale];
            Ok::<(FilmSolution, [f64; 2]), ReynoldsError>((sol, r))
        };
        let (mut sol, mut r) = eval(self, x, &field)?;
        field = Some(sol.field.clone());
        let mut iterations = 0;
        while r[0].hypot(r[1]) > settings.force_tolerance {
            if iterations >= settings.max_outer_iterations {
                return Err(ReynoldsError::NotConverged {
                    stage: "load equilibrium (journal position)",
                    iterations,
                    residual: r[0].hypot(r[1]),
                    tolerance: settings.force_tolerance,
                });
            }
            iterations += 1;
            let eps = x[0].hypot(x[1]);
            let delta = 1e-4 * (1.0 - eps).max(1e-3);
            let mut jac = [[0.0; 2]; 2];
            for m in 0..2 {
                let mut xp = x;
                xp[m] += delta;
                let (_, rp) = eval(self, xp, &field)?;
                jac[0][m] = (rp[0] - r[0]) / delta;
                jac[1][m] = (rp[1] - r[1]) / delta;
            }
            let Some(step) = solve_2x2(jac, [-r[0], -r[1]]) else {
                return Err(ReynoldsError::NotConverged {
                    stage: "load equilibrium (singular Jacobian)",
                    iterations,
                    residual: r[0].hypot(r[1]),
                    tolerance: settings.force_tolerance,
                });
            };
            // Limit the step to half the distance left to the wall, then backtrack.
            let mut t = 1.0;
            let norm0 = r[0].hypot(r[1]);
            let mut accepted = None;
            for _ in 0..8 {
                let mut xn = [x[0] + t * step[0], x[1] + t * step[1]];
                let en = xn[0].hypot(xn[1]);
                let limit = 0.5 * (eps + eps_max);
                if en > limit {
                    xn = [xn[0] * limit / en, xn[1] * limit / en];
                }
                let (sn, rn) = eval(self, xn, &field)?;
                if rn[0].hypot(rn[1]) < norm0 || t < 0.01 {
                    accepted = Some((xn, sn, rn));
                    break;
                }
                t *= 0.5;
            }
            let Some((xn, sn, rn)) = accepted else {
                return Err(ReynoldsError::NotConverged {
                    stage: "load equilibrium (line search)",
                    iterations,
                    residual: norm0,
                    tolerance: settings.force_tolerance,
                });
            };
            x = xn;
            sol = sn;
            r = rn;
            field = Some(sol.field.clone());
        }
        let residual =
            if w > 0.0 { (sol.force[0] + load[0]).hypot(sol.force[1] + load[1]) / w } else { r[0].hypot(r[1]) };
        Ok(LoadEquilibrium { solution: sol, iterations, film_solves: solves, residual })
    }

    /// The centre velocity `(e_dot, psi_dot)` at which the film at a given position
    /// (eccentricity ratio and line of centres angle) carries `load` (external force on the
    /// journal, housing frame, N). `start` (a previous result of this solver) gives the first
    /// guess and warm starts for the film and the two unit-velocity fields.
    pub fn solve_centre_velocity(
        &mut self,
        eccentricity_ratio: f64,
        line_of_centres_angle: f64,
        speeds: Speeds,
        load: [f64; 2],
        start: Option<&CentreVelocitySolution>,
    ) -> Result<CentreVelocitySolution, ReynoldsError> {
        self.solve_centre_velocity_transient(eccentricity_ratio, line_of_centres_angle, speeds, load, start, None)
    }

    /// [`ReynoldsSolver::solve_centre_velocity`] for a transient mass-conserving film: the fill
    /// of the previous accepted time step (`history`) enters the time derivative of the film
    /// content (module documentation of [`super`], "Transient fill"); the centre velocity is
    /// still the unknown that balances the load. `None` (or a cavitation model other than the
    /// mass-conserving one) is the quasi-steady solve.
    pub fn solve_centre_velocity_transient(
        &mut self,
        eccentricity_ratio: f64,
        line_of_centres_angle: f64,
        speeds: Speeds,
        load: [f64; 2],
        start: Option<&CentreVelocitySolution>,
        history: Option<FillHistory<'_>>,
    ) -> Result<CentreVelocitySolution, ReynoldsError> {
        if !(load[0].is_finite() && load[1].is_finite()) {
            return Err(ReynoldsError::InvalidInput(format!("load must be finite, got {load:?}")));
        }
        let settings = self.problem.solver;
        let radius = self.problem.geometry.radius;
        let n_nodes = self.layout.len();
        let mut v = start.map(|s| [s.eccentricity_rate, s.line_of_centres_rate]).unwrap_or([0.0, 0.0]);
        let mut field: Option<FilmField> = start.map(|s| s.solution.field.clone());
        let mut unit_fields: [Vec<f64>; 2] = match start {
            Some(s) if s.unit_fields[0].len() == n_nodes => s.unit_fields.clone(),
            _ => [vec![0.0; n_nodes], vec![0.0; n_nodes]],
        };
        let w = load[0].hypot(load[1]);
        let mean_velocity = radius * 0.5 * (speeds.journal - speeds.housing);
        let scale = w.max(reference_force(&self.problem, mean_velocity) * 1e-6).max(f64::MIN_POSITIVE);
        let (mut film_solves, mut linear_solves, mut iterations) = (0, 0, 0);
        let mut linear_nodes: Vec<Node> = Vec::with_capacity(n_nodes);
        let mass_conserving = self.problem.cavitation == Cavitation::MassConserving;
        // Velocity scales of the finite-difference Jacobian (mass-conserving model only).
        let relative_speed = (speeds.journal - speeds.housing).abs().max(speeds.journal.abs()).max(f64::MIN_POSITIVE);
        let velocity_scale = [self.problem.geometry.radial_clearance * relative_speed, relative_speed];
        // The film at the accepted trial point of a line search (mass-conserving model only).
        let mut accepted: Option<FilmSolution> = None;
        loop {
            let state = JournalState {
                eccentricity_ratio,
                line_of_centres_angle,
                eccentricity_rate: v[0],
                line_of_centres_rate: v[1],
                speeds,
            };
            let sol = match accepted.take() {
                Some(sol) => sol,
                None => {
                    film_solves += 1;
                    self.solve_transient(&state, field.as_ref(), history.as_ref())?
                }
            };
            let r = [sol.force[0] + load[0], sol.force[1] + load[1]];
            let residual = r[0].hypot(r[1]) / scale;
            if residual <= settings.force_tolerance {
                let centre_velocity = state.centre_velocity(self.problem.geometry.radial_clearance);
                return Ok(CentreVelocitySolution {
                    eccentricity_rate: v[0],
                    line_of_centres_rate: v[1],
                    centre_velocity,
                    solution: sol,
                    iterations,
                    film_solves,
                    linear_solves,
                    residual,
                    unit_fields,
                });
            }
            if iterations >= settings.max_outer_iterations {
                return Err(ReynoldsError::NotConverged {
                    stage: "centre velocity",
                    iterations,
                    residual,
                    tolerance: settings.force_tolerance,
                });
            }
            iterations += 1;
            field = Some(sol.field.clone());
            // Unit-velocity sensitivities with the current cavitated set held at zero.
            let mut jac = [[0.0; 2]; 2];
            for (m, unit) in unit_fields.iter_mut().enumerate() {
                self.unit_velocity_nodes(m, eccentricity_ratio, &mut linear_nodes);
                linear_solves += 1;
                self.solve_linear(&linear_nodes, unit)?;
                let f = film_force(&self.layout, &self.work, radius, unit);
                jac[0][m] = f[0];
                jac[1][m] = f[1];
            }
            let Some(dv) = solve_2x2(jac, [-r[0], -r[1]]) else {
                return Err(ReynoldsError::NotConverged {
                    stage: "centre velocity (singular sensitivity)",
                    iterations,
                    residual,
                    tolerance: settings.force_tolerance,
                });
            };
            if mass_conserving {
                let (v_next, sol_next) = self.mass_conserving_step(
                    MassConservingStep {
                        eccentricity_ratio,
                        line_of_centres_angle,
                        speeds,
                        load,
                        scale,
                        velocity_scale,
                        iterations,
                        tolerance: settings.force_tolerance,
                    },
                    v,
                    dv,
                    residual,
                    field.as_ref(),
                    history.as_ref(),
                    &mut film_solves,
                )?;
                v = v_next;
                accepted = Some(sol_next);
                continue;
            }
            v = [v[0] + dv[0], v[1] + dv[1]];
            // The film at the new velocity with the cavitated set held is exactly the old one
            // plus the unit-velocity fields (the frozen-set problem is linear in the velocity):
            // it warm-starts the next solve, which then only has to settle the set.
            if let Some(f) = field.as_mut() {
                for ((p, u0), u1) in f.pressure.iter_mut().zip(&unit_fields[0]).zip(&unit_fields[1]) {
                    *p = (*p + dv[0] * u0 + dv[1] * u1).max(0.0);
                }
            }
            if !(v[0].is_finite() && v[1].is_finite()) {
                return Err(ReynoldsError::NotConverged {
                    stage: "centre velocity (diverged)",
                    iterations,
                    residual,
                    tolerance: settings.force_tolerance,
                });
            }
        }
    }

    /// One safeguarded step of the mass-conserving centre-velocity iteration from `v` (force
    /// residual `residual`, over the force scale) along the frozen-set Newton step `dv`.
    ///
    /// With the JFO conditions the film force is not piecewise linear in the centre velocity:
    /// the reformation boundary and the transported fill move with it (most strongly near
    /// half-frequency whirl, where the mean speed `U_m` that carries the striated film passes
    /// through zero), which the frozen-set sensitivities neglect. Undamped, the iteration can
    /// then cycle (the MD13 big end at 42 deg crank: a five-step cycle between residuals 1e-2
    /// and 0.8). So the step is accepted only if it reduces the residual (backtracking, halving
    /// down to 1/64); if no fraction does, the Jacobian is replaced by a forward-difference
    /// one of the full mass-conserving film force (two film solves, warm-started, the
    /// cavitated set free to move) and the backtracking repeated. If that also fails to reduce
    /// the residual, the solve is an error. The physics (the complementarity problem solved at
    /// each velocity) is unchanged; only the path to the root is.
    fn mass_conserving_step(
        &mut self,
        step: MassConservingStep,
        v: [f64; 2],
        dv: [f64; 2],
        residual: f64,
        field: Option<&FilmField>,
        history: Option<&FillHistory<'_>>,
        film_solves: &mut usize,
    ) -> Result<([f64; 2], FilmSolution), ReynoldsError> {
        let solves = std::cell::Cell::new(0usize);
        let eval = |solver: &mut ReynoldsSolver, v: [f64; 2]| {
            let state = JournalState {
                eccentricity_ratio: step.eccentricity_ratio,
                line_of_centres_angle: step.line_of_centres_angle,
                eccentricity_rate: v[0],
                line_of_centres_rate: v[1],
                speeds: step.speeds,
            };
            solves.set(solves.get() + 1);
            let sol = solver.solve_transient(&state, field, history)?;
            let r = [(sol.force[0] + step.load[0]) / step.scale, (sol.force[1] + step.load[1]) / step.scale];
            Ok::<(FilmSolution, [f64; 2]), ReynoldsError>((sol, r))
        };
        let backtrack = |solver: &mut ReynoldsSolver, dv: [f64; 2]| {
            let mut t = 1.0;
            for _ in 0..7 {
                let vn = [v[0] + t * dv[0], v[1] + t * dv[1]];
                if !(vn[0].is_finite() && vn[1].is_finite()) {
                    return Ok(None);
                }
                let (sol, r) = eval(solver, vn)?;
                if r[0].hypot(r[1]) < (1.0 - 1e-4 * t) * residual {
                    return Ok::<Option<([f64; 2], FilmSolution)>, ReynoldsError>(Some((vn, sol)));
                }
                t *= 0.5;
            }
            Ok(None)
        };
        let found = backtrack(self, dv);
        if let Some(found) = found? {
            *film_solves += solves.get();
            return Ok(found);
        }
        // Forward-difference Jacobian of the full film force (residual over the scale).
        let (_, r0) = eval(self, v)?;
        let mut jac = [[0.0; 2]; 2];
        for m in 0..2 {
            let delta = 1e-4 * v[m].abs().max(step.velocity_scale[m]);
            let mut vp = v;
            vp[m] += delta;
            let (_, rp) = eval(self, vp)?;
            jac[0][m] = (rp[0] - r0[0]) / delta;
            jac[1][m] = (rp[1] - r0[1]) / delta;
        }
        let stalled = |stage| ReynoldsError::NotConverged {
            stage,
            iterations: step.iterations,
            residual,
            tolerance: step.tolerance,
        };
        let dv = solve_2x2(jac, [-r0[0], -r0[1]]).ok_or_else(|| stalled("centre velocity (singular sensitivity)"))?;
        let found = backtrack(self, dv);
        *film_solves += solves.get();
        found?.ok_or_else(|| stalled("centre velocity (line search)"))
    }

    /// Coefficients of the linear problem for a unit centre velocity (`which` 0: `e_dot = 1`
    /// m/s, 1: `psi_dot = 1` rad/s), with supply, edge and currently cavitated nodes at zero
    /// (none cavitated when no node carries pressure). After a transient solve the unit
    /// `psi_dot` is the squeeze `e sin alpha` at a fixed housing angle (the Couette flux is at
    /// the housing's mean velocity, independent of `psi_dot`); after a quasi-steady one it is
    /// the change of `U_m` by `-R`.
    fn unit_velocity_nodes(&self, which: usize, eccentricity_ratio: f64, out: &mut Vec<Node>) {
        let layout = &self.layout;
        let work = &self.work;
        let n = layout.n_theta;
        let radius = self.problem.geometry.radius;
        let rda = radius * layout.d_alpha;
        let eccentricity = eccentricity_ratio * self.problem.geometry.radial_clearance;
        // With no pressurised node (a journal at rest, no squeeze yet) freezing the cavitated
        // set would leave no sensitivity: the first step then uses the full-film one.
        let cavitating = self.problem.cavitation != Cavitation::FullFilm && work.p.iter().any(|&p| p > 0.0);
        out.clear();
        for j in 0..layout.n_rows {
            let width = layout.row_width[j];
            for i in 0..n {
                let k = j * n + i;
                let frozen = layout.fixed[k].is_some() || (cavitating && work.p[k] <= 0.0);
                if frozen {
                    out.push(Node { a_p: 1.0, ..Node::default() });
                    continue;
                }
                let base = work.nodes[k];
                let col = &work.cols[i];
                let h_west = work.cols[if i == 0 { n - 1 } else { i - 1 }].h_east;
                let source = if which == 0 {
                    -rda * width * col.cos_alpha
                } else if work.history_dt.is_some() {
                    -eccentricity * rda * width * col.sin_alpha
                } else {
                    // psi_dot = 1 is U_m = -R: b = U_m dz (h_w - h_e).
                    -radius * width * (h_west - col.h_east)
                } / base.a_p;
                out.push(Node { source, inv_c_theta: 0.0, c_up: 0.0, ..base });
            }
        }
    }

    /// Iterate a linear (full-film) problem to the solver tolerance, in place.
    fn solve_linear(&self, nodes: &[Node], p: &mut [f64]) -> Result<(), ReynoldsError> {
        let settings = &self.problem.solver;
        let omega = settings.relaxation.unwrap_or_else(|| kernel::optimal_relaxation(&self.problem, &self.layout));
        for k in 0..p.len() {
            if nodes[k].gw == 0.0 && nodes[k].ge == 0.0 && nodes[k].gs == 0.0 && nodes[k].gn == 0.0 {
                p[k] = 0.0;
            }
        }
        let mut sweeps = 0;
        loop {
            let (res, scale) = kernel::sweep_full_film(&self.layout, nodes, p, omega);
            sweeps += 1;
            let relative = if res == 0.0 { 0.0 } else { res / scale.max(f64::MIN_POSITIVE) };
            if relative <= settings.tolerance {
                return Ok(());
            }
            if !relative.is_finite() || sweeps >= settings.max_sweeps {
                return Err(ReynoldsError::NotConverged {
                    stage: "unit-velocity film",
                    iterations: sweeps,
                    residual: relative,
                    tolerance: settings.tolerance,
                });
            }
        }
    }
}
