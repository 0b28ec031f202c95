//! The iterations: Gauss-Seidel / SOR sweeps for the full film, projected SOR for
//! Swift-Stieber (Cryer 1971), the Elrod-Adams p-theta Gauss-Seidel of Ausas et al. 2009 for
//! the mass-conserving model, and the Picard loop on a pressure-dependent viscosity.

use std::f64::consts::PI;

use super::grid::{self, Column, Layout, Node};
use super::{
    BearingProblem, Cavitation, Convergence, FillHistory, FilmField, JournalState, PressureViscosity, ReynoldsError,
};

/// Work arrays and the state of the last solve.
#[derive(Clone, Debug, Default)]
pub(crate) struct Work {
    pub cols: Vec<Column>,
    /// Viscosity-free face conductances `[east, north]`.
    pub hc: Vec<[f64; 2]>,
    /// Face conductances `[east, north]` with the viscosity.
    pub faces: Vec<[f64; 2]>,
    pub nodes: Vec<Node>,
    pub mu: Vec<f64>,
    pub p: Vec<f64>,
    pub fill: Vec<f64>,
    /// Housing angle of column 0 in the last solve.
    pub first_column_angle: f64,
    /// `U_m` of the last solve (the mean surface velocity relative to the housing for a
    /// transient solve), m/s.
    pub mean_velocity: f64,
    /// Transient solve: the previous fill remapped onto the grid, per node.
    pub fill_old: Vec<f64>,
    /// Transient solve: `dh/dt` at a fixed housing angle, per column, m/s.
    pub squeeze: Vec<f64>,
    /// Transient solve: the time step of the history, s (`None` for a quasi-steady solve).
    pub history_dt: Option<f64>,
}

impl Work {
    pub fn new(layout: &Layout) -> Work {
        let n = layout.len();
        Work {
            cols: Vec::with_capacity(layout.n_theta),
            hc: Vec::with_capacity(n),
            faces: Vec::with_capacity(n),
            nodes: Vec::with_capacity(n),
            mu: vec![0.0; n],
            p: vec![0.0; n],
            fill: vec![1.0; n],
            first_column_angle: 0.0,
            mean_velocity: 0.0,
            fill_old: Vec::new(),
            squeeze: Vec::new(),
            history_dt: None,
        }
    }

    /// A copy of the field for warm starts and output.
    pub fn field(&self, layout: &Layout) -> FilmField {
        FilmField {
            n_theta: layout.n_theta,
            n_rows: layout.n_rows,
            first_column_angle: self.first_column_angle,
            row_z: layout.row_z.clone(),
            mirrored: layout.mirrored,
            pressure: self.p.clone(),
            fill: self.fill.clone(),
        }
    }
}

/// The SOR factor that is optimal for the constant-film problem on this grid: Jacobi spectral
/// radius of the slowest mode (constant around, half a sine across the width) and Young's
/// formula. Cavitation and supply lines only shorten the domain, so this is a safe choice.
pub(crate) fn optimal_relaxation(problem: &BearingProblem, layout: &Layout) -> f64 {
    let dx = problem.geometry.radius * layout.d_alpha;
    let gz_share = dx * dx / (dx * dx + layout.dz * layout.dz);
    let rho = 1.0 - gz_share * (1.0 - (PI / problem.grid.n_z as f64).cos());
    (2.0 / (1.0 + (1.0 - rho * rho).max(0.0).sqrt())).clamp(1.0, 1.95)
}

/// The current row (mutable) and its south and north neighbours of row `j`. A mirror row 0
/// has no south row; its south conductance is zero and it reads the north row instead.
#[inline]
fn row_slices(p: &mut [f64], n: usize, j: usize) -> (&[f64], &mut [f64], &[f64]) {
    let (below, rest) = p.split_at_mut(j * n);
    let (row, above) = rest.split_at_mut(n);
    let north = &above[..n];
    let south = if j == 0 { north } else { &below[(j - 1) * n..] };
    (south, row, north)
}

/// One Gauss-Seidel/SOR sweep of the full-film equations, projected on `p >= 0` when
/// `PROJECT` (Swift-Stieber). Returns (largest change, largest |p|).
pub(crate) fn sweep_pressure<const PROJECT: bool>(
    layout: &Layout,
    nodes: &[Node],
    p: &mut [f64],
    omega: f64,
) -> (f64, f64) {
    let n = layout.n_theta;
    let mut residual = 0.0f64;
    let mut scale = 0.0f64;
    for j in layout.free_rows.clone() {
        let row_nodes = &nodes[j * n..(j + 1) * n];
        let (south, row, north) = row_slices(p, n, j);
        let (south, north) = (&south[..n], &north[..n]);
        // The west neighbour was just updated: it is carried in a register and kept last in the
        // sums, so the dependency chain from node to node is one multiply-add and the projection.
        let mut west = row[n - 1];
        for i in 0..n {
            let east = row[if i + 1 == n { 0 } else { i + 1 }];
            let nd = &row_nodes[i];
            let old = row[i];
            let rest = nd.ge * east + nd.gs * south[i] + nd.gn * north[i] + nd.source;
            let p_star = nd.gw * west + rest;
            let mut new = (omega * nd.gw) * west + (omega * rest + (1.0 - omega) * old);
            let mut change = p_star - old;
            if PROJECT {
                new = new.max(0.0);
                change = p_star.max(0.0) - old;
            }
            residual = residual.max(change.abs());
            scale = scale.max(new.abs());
            row[i] = new;
            west = new;
        }
    }
    (residual, scale)
}

/// One full-film sweep (no cavitation).
pub(crate) fn sweep_full_film(layout: &Layout, nodes: &[Node], p: &mut [f64], omega: f64) -> (f64, f64) {
    sweep_pressure::<false>(layout, nodes, p, omega)
}

/// One projected SOR sweep (Swift-Stieber).
pub(crate) fn sweep_swift_stieber(layout: &Layout, nodes: &[Node], p: &mut [f64], omega: f64) -> (f64, f64) {
    sweep_pressure::<true>(layout, nodes, p, omega)
}

/// One Elrod-Adams p-theta sweep (Ausas et al. 2009), in the direction of the mean velocity.
/// At each node: `S = sum g p_nb + source + c_up (fill_up - 1)` is `p` for a full film;
/// if `S >= 0` the node is full (`fill = 1`, over-relaxed pressure), else `p = 0` and the
/// fill closes the mass balance, `fill = 1 + S / c_theta`. Returns (largest pressure change,
/// peak pressure, largest fill change).
pub(crate) fn sweep_mass_conserving(
    layout: &Layout,
    nodes: &[Node],
    p: &mut [f64],
    fill: &mut [f64],
    omega: f64,
    forward: bool,
) -> (f64, f64, f64) {
    if forward {
        sweep_mass_conserving_in::<true>(layout, nodes, p, fill, omega)
    } else {
        sweep_mass_conserving_in::<false>(layout, nodes, p, fill, omega)
    }
}

fn sweep_mass_conserving_in<const FORWARD: bool>(
    layout: &Layout,
    nodes: &[Node],
    p: &mut [f64],
    fill: &mut [f64],
    omega: f64,
) -> (f64, f64, f64) {
    let n = layout.n_theta;
    let mut residual = 0.0f64;
    let mut scale = 0.0f64;
    let mut fill_residual = 0.0f64;
    for j in layout.free_rows.clone() {
        let row_nodes = &nodes[j * n..(j + 1) * n];
        let row_fill = &mut fill[j * n..(j + 1) * n];
        let (south, row, north) = row_slices(p, n, j);
        let (south, north) = (&south[..n], &north[..n]);
        // Upstream pressure and fill were just updated: carried in registers, kept last in the sums.
        let last = if FORWARD { n - 1 } else { 0 };
        let (mut p_up, mut fill_up) = (row[last], row_fill[last]);
        for step in 0..n {
            let i = if FORWARD { step } else { n - 1 - step };
            let i_down = if FORWARD {
                if i + 1 == n {
                    0
                } else {
                    i + 1
                }
            } else if i == 0 {
                n - 1
            } else {
                i - 1
            };
            let nd = &row_nodes[i];
            let old = row[i];
            let (g_up, g_down) = if FORWARD { (nd.gw, nd.ge) } else { (nd.ge, nd.gw) };
            let rest = g_down * row[i_down] + nd.gs * south[i] + nd.gn * north[i] + nd.source - nd.c_up;
            let s = g_up * p_up + (nd.c_up * fill_up + rest);
            if s >= 0.0 || nd.inv_c_theta == 0.0 {
                // Relaxed update with the upstream pressure last: one multiply-add on the chain.
                let new = ((omega * g_up) * p_up + (omega * (nd.c_up * fill_up + rest) + (1.0 - omega) * old)).max(0.0);
                residual = residual.max((s.max(0.0) - old).abs());
                fill_residual = fill_residual.max(1.0 - row_fill[i]);
                scale = scale.max(new);
                row[i] = new;
                row_fill[i] = 1.0;
                p_up = new;
                fill_up = 1.0;
            } else {
                residual = residual.max(old);
                row[i] = 0.0;
                let target = (1.0 + s * nd.inv_c_theta).max(0.0);
                fill_residual = fill_residual.max((target - row_fill[i]).abs());
                row_fill[i] = target;
                p_up = 0.0;
                fill_up = target;
            }
        }
    }
    (residual, scale, fill_residual)
}

/// Largest viscosity rise over the ambient value a film may reach, `ln(mu / mu0)`: a
/// million-fold. Beyond it the rigid piezoviscous film has no solution (or no physical one)
/// and the iteration is stopped as diverged.
pub(crate) const MAX_LN_VISCOSITY_RATIO: f64 = 13.8;

/// Node viscosities from the pressures, under-relaxed in `ln mu`; returns the largest change
/// of `ln mu`, or `None` when a viscosity passes [`MAX_LN_VISCOSITY_RATIO`].
fn update_viscosity(problem: &BearingProblem, layout: &Layout, work: &mut Work, relaxation: f64) -> Option<f64> {
    let mu0 = problem.lubricant.viscosity;
    let law = problem.lubricant.pressure_viscosity;
    let mut change = 0.0f64;
    for k in 0..layout.len() {
        let target = law.ln_ratio(mu0, work.p[k]);
        if target.is_nan() || target > MAX_LN_VISCOSITY_RATIO {
            return None;
        }
        let current = (work.mu[k] / mu0).ln();
        let next = current + relaxation * (target - current);
        change = change.max((target - current).abs());
        work.mu[k] = mu0 * next.exp();
    }
    Some(change)
}

/// Assemble the coefficients for a state and iterate to convergence. Leaves the field in
/// `work`.
pub(crate) fn solve(
    problem: &BearingProblem,
    layout: &Layout,
    work: &mut Work,
    state: &JournalState,
    warm: Option<&FilmField>,
    history: Option<&FillHistory<'_>>,
) -> Result<Convergence, ReynoldsError> {
    let n_nodes = layout.len();
    let history = history.filter(|_| problem.cavitation == Cavitation::MassConserving);
    if let Some(h) = history {
        let field = h.field;
        if field.n_theta != layout.n_theta || field.n_rows != layout.n_rows || field.mirrored != layout.mirrored {
            return Err(ReynoldsError::InvalidInput(format!(
                "fill history field is {}x{} (mirrored: {}), the grid is {}x{} (mirrored: {})",
                field.n_theta, field.n_rows, field.mirrored, layout.n_theta, layout.n_rows, layout.mirrored
            )));
        }
        if !(h.dt.is_finite() && h.dt > 0.0) {
            return Err(ReynoldsError::InvalidInput(format!(
                "fill history time step must be finite and positive, got {} s",
                h.dt
            )));
        }
    }
    match warm {
        Some(field) => {
            if field.n_theta != layout.n_theta || field.n_rows != layout.n_rows || field.mirrored != layout.mirrored {
                return Err(ReynoldsError::InvalidInput(format!(
                    "warm-start field is {}x{} (mirrored: {}), the grid is {}x{} (mirrored: {})",
                    field.n_theta, field.n_rows, field.mirrored, layout.n_theta, layout.n_rows, layout.mirrored
                )));
            }
            work.p.copy_from_slice(&field.pressure);
            work.fill.copy_from_slice(&field.fill);
        }
        None => {
            work.p.fill(0.0);
            work.fill.fill(1.0);
        }
    }
    for k in 0..n_nodes {
        if let Some(value) = layout.fixed[k] {
            work.p[k] = value;
            work.fill[k] = 1.0;
        } else if problem.cavitation != Cavitation::FullFilm {
            work.p[k] = work.p[k].max(0.0);
            work.fill[k] = work.fill[k].clamp(0.0, 1.0);
        }
    }
    let radius = problem.geometry.radius;
    work.first_column_angle = grid::columns(problem, layout, state, &mut work.cols);
    grid::conductances(radius, layout, &work.cols, &mut work.hc);
    let piezoviscous = problem.lubricant.pressure_viscosity != PressureViscosity::Constant;
    let mu0 = problem.lubricant.viscosity;
    if piezoviscous {
        let law = problem.lubricant.pressure_viscosity;
        for k in 0..n_nodes {
            work.mu[k] = mu0 * law.ln_ratio(mu0, work.p[k]).min(MAX_LN_VISCOSITY_RATIO).exp();
        }
    } else {
        work.mu.fill(mu0);
    }
    let u = match history {
        Some(_) => 0.5 * radius * (state.speeds.journal - state.speeds.housing),
        None => state.mean_surface_velocity(radius),
    };
    work.mean_velocity = u;
    grid::face_conductances(layout, &work.hc, &work.mu, !piezoviscous, &mut work.faces);
    work.history_dt = history.map(|h| h.dt);
    if let Some(h) = history {
        remap_fill(layout, h.field, work.first_column_angle, &mut work.fill_old);
        let e = state.eccentricity_ratio * problem.geometry.radial_clearance;
        let (e_dot, psi_dot) = (state.eccentricity_rate, state.line_of_centres_rate);
        work.squeeze.clear();
        work.squeeze.extend(work.cols.iter().map(|col| e_dot * col.cos_alpha + e * psi_dot * col.sin_alpha));
    }
    assemble(radius, layout, work, u, state.eccentricity_rate);

    let settings = &problem.solver;
    let omega = settings.relaxation.unwrap_or_else(|| optimal_relaxation(problem, layout));
    let tol = settings.tolerance;
    let forward = u >= 0.0;
    let mut viscosity_updates = 0;
    let mut sweeps = 0;
    let mut last_residual;
    loop {
        let (res_p, scale, res_fill) = match problem.cavitation {
            Cavitation::FullFilm => {
                let (r, s) = sweep_full_film(layout, &work.nodes, &mut work.p, omega);
                (r, s, 0.0)
            }
            Cavitation::SwiftStieber => {
                let (r, s) = sweep_swift_stieber(layout, &work.nodes, &mut work.p, omega);
                (r, s, 0.0)
            }
            Cavitation::MassConserving => {
                sweep_mass_conserving(layout, &work.nodes, &mut work.p, &mut work.fill, omega, forward)
            }
        };
        sweeps += 1;
        if !(res_p.is_finite() && scale.is_finite()) {
            return Err(ReynoldsError::NotConverged {
                stage: if piezoviscous {
                    "film pressure iteration (diverged: a rigid piezoviscous film has no solution once the \
                     reduced pressure would exceed its limit, about 1/alpha)"
                } else {
                    "film pressure iteration (diverged)"
                },
                iterations: sweeps,
                residual: f64::INFINITY,
                tolerance: tol,
            });
        }
        let relative = if res_p == 0.0 { 0.0 } else { res_p / scale.max(f64::MIN_POSITIVE) };
        last_residual = relative.max(res_fill);
        let converged = last_residual <= tol;
        if piezoviscous && (converged || sweeps % settings.viscosity_update_interval == 0) {
            let Some(change) = update_viscosity(problem, layout, work, settings.viscosity_relaxation) else {
                return Err(ReynoldsError::NotConverged {
                    stage: "film pressure iteration (diverged: viscosity rose a million-fold; a rigid piezoviscous \
                            film has no solution once the reduced pressure would exceed its limit, about 1/alpha)",
                    iterations: sweeps,
                    residual: last_residual,
                    tolerance: tol,
                });
            };
            viscosity_updates += 1;
            grid::face_conductances(layout, &work.hc, &work.mu, false, &mut work.faces);
            grid::refresh_conductances(layout, &work.faces, &mut work.nodes);
            if converged && change <= settings.viscosity_tolerance {
                break;
            }
        } else if converged {
            break;
        }
        if sweeps >= settings.max_sweeps {
            return Err(ReynoldsError::NotConverged {
                stage: "film pressure iteration",
                iterations: sweeps,
                residual: last_residual,
                tolerance: tol,
            });
        }
    }
    if problem.cavitation == Cavitation::SwiftStieber {
        fill_swift_stieber(layout, work, forward);
    }
    extend_fill_to_edges(layout, work);
    Ok(Convergence { sweeps, residual: last_residual, viscosity_updates, relaxation: omega })
}

/// Assemble the node coefficients of the state in `work`: quasi-steady, or transient when
/// `work.history_dt` is set (then `work.fill_old` and `work.squeeze` are filled).
fn assemble(radius: f64, layout: &Layout, work: &mut Work, mean_velocity: f64, eccentricity_rate: f64) {
    let time = match work.history_dt {
        Some(dt) => grid::TimeTerms::Transient { squeeze: &work.squeeze, fill_old: &work.fill_old, dt },
        None => grid::TimeTerms::QuasiSteady { eccentricity_rate },
    };
    grid::assemble_nodes(radius, layout, &work.cols, &work.faces, mean_velocity, time, &mut work.nodes);
}

/// The fill of a previous step (`old`, stored on its own grid, whose column 0 sat at housing
/// angle `old.first_column_angle`) at the housing angles of the current grid (column 0 at
/// `first_column_angle`): periodic linear interpolation by the turn of the grid, which is the
/// change of the line-of-centres angle when the grid turns with it and zero when it is fixed in
/// the housing (a supply hole; then the copy is exact). Linear interpolation keeps the fill
/// in [0, 1].
fn remap_fill(layout: &Layout, old: &FilmField, first_column_angle: f64, out: &mut Vec<f64>) {
    let n = layout.n_theta;
    out.clear();
    let turn = first_column_angle - old.first_column_angle;
    let shift = (turn / layout.d_alpha).rem_euclid(n as f64);
    let whole = shift.floor();
    let frac = shift - whole;
    let offset = (whole as usize) % n;
    if frac == 0.0 {
        for j in 0..layout.n_rows {
            let row = &old.fill[j * n..(j + 1) * n];
            out.extend((0..n).map(|i| row[(i + offset) % n]));
        }
        return;
    }
    for j in 0..layout.n_rows {
        let row = &old.fill[j * n..(j + 1) * n];
        out.extend((0..n).map(|i| {
            let i0 = (i + offset) % n;
            let i1 = if i0 + 1 == n { 0 } else { i0 + 1 };
            (1.0 - frac) * row[i0] + frac * row[i1]
        }));
    }
}

/// Fill fraction of a Swift-Stieber film after the solve: full where the pressure is positive,
/// and in the cavitated zone the striated film carried at the mean speed from the rupture line
/// (the mass-conserving transport with the pressure held). Two passes cover the wrap.
fn fill_swift_stieber(layout: &Layout, work: &mut Work, forward: bool) {
    let n = layout.n_theta;
    let (p, fill, nodes) = (&work.p, &mut work.fill, &work.nodes);
    for k in 0..layout.len() {
        fill[k] = 1.0;
    }
    for _ in 0..2 {
        for j in layout.free_rows.clone() {
            let base = j * n;
            let south = if j == 0 { 0 } else { n };
            for step in 0..n {
                let i = if forward { step } else { n - 1 - step };
                let k = base + i;
                if p[k] > 0.0 || layout.fixed[k].is_some() {
                    continue;
                }
                let kw = if i == 0 { base + n - 1 } else { k - 1 };
                let ke = if i == n - 1 { base } else { k + 1 };
                let k_up = if forward { kw } else { ke };
                let nd = &nodes[k];
                let s = nd.gw * p[kw]
                    + nd.ge * p[ke]
                    + nd.gs * p[k - south]
                    + nd.gn * p[k + n]
                    + nd.source
                    + nd.c_up * (fill[k_up] - 1.0);
                fill[k] = if nd.inv_c_theta > 0.0 { (1.0 + s * nd.inv_c_theta).clamp(0.0, 1.0) } else { 1.0 };
            }
        }
    }
}

/// The edge rows hold ambient pressure but take the fill of the row inside them, so the
/// striated film of the cavitated zone reaches the edges (for flows and fractional shear).
fn extend_fill_to_edges(layout: &Layout, work: &mut Work) {
    let n = layout.n_theta;
    for &(edge_row, inner_row) in &layout.edges {
        for i in 0..n {
            work.fill[edge_row * n + i] = work.fill[inner_row * n + i];
        }
    }
}
