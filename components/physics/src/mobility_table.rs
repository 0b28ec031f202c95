//! A finite-length mobility (Booker's method, [`crate::mobility`]) tabulated from the
//! 2D Reynolds solver ([`crate::reynolds`]) for one slenderness `L / D` and grid, so
//! that the `map` fidelity sees the same film as `hd`.
//!
//! # What is tabulated
//!
//! Booker's mobility `M(eps, W_hat)` is dimensionless and, for an isoviscous film with
//! Swift-Stieber cavitation and an ambient supply moving with the line of centres, depends only
//! on the eccentricity ratio, the load direction relative to the line of centres `alpha` and
//! `L / D`: the Reynolds equation sees only the squeeze velocity `V = de/dt - omega_bar z x e`
//! (Booker 1965), and its Swift-Stieber solution is positively homogeneous of degree one in `V`.
//! So the table is built with the journal not turning (`omega_j = omega_h = 0`, pure squeeze):
//! for each node the solver's centre-velocity equilibrium
//! ([`ReynoldsSolver::solve_centre_velocity`]) gives the velocity `V` under a load `W`, and
//! `M = V (eta L D) / (c |W| (c/R)^2)`.
//!
//! It stores the complex ratio `C = M_hd / M_booker` to Booker's closed-form short-bearing
//! approximation ([`BookerApproximateMobility`], never zero for `eps < 1`), which is smooth and
//! of order one where `M` itself varies over decades; at run time `M = C (alpha, eps) M_booker`
//! with `C` interpolated bilinearly, on `|alpha|` (the film is symmetric about the line of
//! centres, so `C(-alpha)` is the conjugate of `C(alpha)`). Nodes: `eps` in
//! [`ECCENTRICITY_NODES`], `alpha` every 10 deg on `[0, 180]`; beyond the last eccentricity
//! node `C` is held at its value there (Booker's form carries the growth of the film force).
//!
//! Tables are deterministic and cached process-wide per `L / D` and grid in a mutex-guarded
//! map: a pure function of its key, so sharing it changes no result. The build solves the rows
//! of eccentricity nodes in parallel (rayon): each row has its own solver, warm-started along
//! `alpha` from its first node, and nothing is reduced across rows, so the table is the same
//! to the bit for any number of threads (tested).
//!
//! The build of one `L / D` on the default 48 x 8 grid took 74 ms serially and 49 ms on two
//! threads here (criterion `hd_mobility_table_build_48x8`, a shared 2-core machine).

use std::collections::HashMap;
use std::f64::consts::PI;
use std::sync::{Arc, Mutex, OnceLock};

use rayon::prelude::*;

use crate::mobility::{BookerApproximateMobility, MobilityModel, Vector2};
use crate::reynolds::{BearingGeometry, BearingProblem, GridSettings, ReynoldsError, ReynoldsSolver, Speeds};
use crate::short_bearing::{require_finite, require_positive, BearingError};

/// Eccentricity-ratio nodes of the table (the first is solved at 1e-3: at 0 the line of
/// centres is undefined).
pub const ECCENTRICITY_NODES: [f64; 15] =
    [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.9, 0.93, 0.95, 0.97];

/// Load-direction nodes: `alpha = k * 10 deg`, `k = 0..=18`.
const ALPHA_NODES: usize = 19;

/// The tabulated finite-length mobility of one `L / D` and grid.
#[derive(Debug, Clone)]
pub struct HdMobilityTable {
    slenderness: f64,
    grid: GridSettings,
    /// `C = M_hd / M_booker` as `(re, im)`, row-major `[eps][alpha]`.
    ratio: Vec<[f64; 2]>,
    /// Largest relative force residual of the solves that built it.
    pub worst_residual: f64,
}

fn cmul(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]]
}

fn cdiv(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    let d = b[0] * b[0] + b[1] * b[1];
    [(a[0] * b[0] + a[1] * b[1]) / d, (a[1] * b[0] - a[0] * b[1]) / d]
}

/// The mobility the hd solver gives at eccentricity ratio `eps` on the x axis under a load in
/// direction `alpha` (from the line of centres), in that frame; `warm` carries the last solve.
fn hd_mobility(
    solver: &mut ReynoldsSolver,
    eps: f64,
    alpha: f64,
    warm: &mut Option<crate::reynolds::CentreVelocitySolution>,
) -> Result<(Vector2, f64), ReynoldsError> {
    let g = solver.problem().geometry;
    let eta = solver.problem().lubricant.viscosity;
    let load = 1000.0;
    let (s, c) = alpha.sin_cos();
    let cv = solver.solve_centre_velocity(
        eps,
        0.0,
        Speeds { journal: 0.0, housing: 0.0 },
        [load * c, load * s],
        warm.as_ref(),
    )?;
    let clearance = g.radial_clearance;
    let scale = clearance * load * (clearance / g.radius).powi(2) / (eta * g.length * 2.0 * g.radius);
    let v = cv.centre_velocity;
    let residual = cv.residual;
    *warm = Some(cv);
    Ok(([v[0] / scale, v[1] / scale], residual))
}

impl HdMobilityTable {
    /// Build the table for slenderness `L / D` on the hd grid `grid` (isoviscous,
    /// Swift-Stieber, ambient supply on the maximum-film line, default solver settings).
    pub fn build(slenderness: f64, grid: GridSettings) -> Result<HdMobilityTable, BearingError> {
        require_positive("slenderness L/D", slenderness)?;
        // Any geometry of this L/D: the mobility is dimensionless.
        let radius = 0.05;
        let geometry = BearingGeometry { radius, length: slenderness * 2.0 * radius, radial_clearance: 50e-6 };
        let mut problem = BearingProblem::plain(geometry, 0.01);
        problem.grid = grid;
        // One row per eccentricity node, each with its own solver, warm-started along alpha:
        // the rows are independent, so they fan out over threads (their solves are the work of
        // the build) and are collected in node order; nothing is summed across them.
        let row = |eps_node: f64| -> Result<(Vec<[f64; 2]>, f64), BearingError> {
            let mut solver = ReynoldsSolver::new(problem).map_err(|e| BearingError::Table(e.to_string()))?;
            let eps = eps_node.max(1e-3);
            let mut warm = None;
            let mut ratios = Vec::with_capacity(ALPHA_NODES);
            let mut worst_residual = 0.0f64;
            for k in 0..ALPHA_NODES {
                let alpha = k as f64 * PI / (ALPHA_NODES - 1) as f64;
                let (m_hd, residual) = hd_mobility(&mut solver, eps, alpha, &mut warm)
                    .map_err(|e| BearingError::Table(format!("mobility table at eps {eps}, alpha {alpha}: {e}")))?;
                worst_residual = worst_residual.max(residual);
                let m_b = BookerApproximateMobility.mobility([eps, 0.0], [alpha.cos(), alpha.sin()], slenderness)?;
                ratios.push(cdiv(m_hd, m_b));
            }
            Ok((ratios, worst_residual))
        };
        let rows: Vec<(Vec<[f64; 2]>, f64)> =
            ECCENTRICITY_NODES.par_iter().map(|&eps_node| row(eps_node)).collect::<Result<_, _>>()?;
        let worst_residual = rows.iter().fold(0.0f64, |w, (_, r)| w.max(*r));
        let ratio: Vec<[f64; 2]> = rows.into_iter().flat_map(|(r, _)| r).collect();
        Ok(HdMobilityTable { slenderness, grid, ratio, worst_residual })
    }

    /// The cached table of this `L / D` and grid, built on first use.
    pub fn cached(slenderness: f64, grid: GridSettings) -> Result<Arc<HdMobilityTable>, BearingError> {
        type Key = (u64, usize, usize, bool);
        static CACHE: OnceLock<Mutex<HashMap<Key, Arc<HdMobilityTable>>>> = OnceLock::new();
        let key = (slenderness.to_bits(), grid.n_theta, grid.n_z, grid.use_symmetry);
        let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
        if let Some(t) = cache.lock().unwrap_or_else(|e| e.into_inner()).get(&key) {
            return Ok(t.clone());
        }
        // Built outside the lock (two threads may build the same table; both are identical).
        let table = Arc::new(HdMobilityTable::build(slenderness, grid)?);
        Ok(cache.lock().unwrap_or_else(|e| e.into_inner()).entry(key).or_insert(table).clone())
    }

    /// The slenderness the table was built for.
    pub fn slenderness(&self) -> f64 {
        self.slenderness
    }

    /// The hd grid the table was built on.
    pub fn grid(&self) -> GridSettings {
        self.grid
    }

    /// `C(eps, alpha)` for `alpha` in `[0, pi]`, bilinear.
    fn ratio_at(&self, eps: f64, alpha: f64) -> [f64; 2] {
        let nodes = &ECCENTRICITY_NODES;
        let last = nodes.len() - 1;
        let (i, te) = if eps >= nodes[last] {
            (last - 1, 1.0)
        } else {
            let i = nodes.partition_point(|&n| n <= eps).clamp(1, last) - 1;
            (i, (eps - nodes[i]) / (nodes[i + 1] - nodes[i]))
        };
        let da = PI / (ALPHA_NODES - 1) as f64;
        let u = (alpha / da).clamp(0.0, (ALPHA_NODES - 1) as f64);
        let j = (u.floor() as usize).min(ALPHA_NODES - 2);
        let ta = u - j as f64;
        let at = |i: usize, j: usize| self.ratio[i * ALPHA_NODES + j];
        let lerp = |a: [f64; 2], b: [f64; 2], t: f64| [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
        lerp(lerp(at(i, j), at(i, j + 1), ta), lerp(at(i + 1, j), at(i + 1, j + 1), ta), te)
    }
}

impl MobilityModel for HdMobilityTable {
    fn mobility(&self, eps: Vector2, load_direction: Vector2, slenderness: f64) -> Result<Vector2, BearingError> {
        require_positive("slenderness L/D", slenderness)?;
        if (slenderness / self.slenderness - 1.0).abs() > 1e-9 {
            return Err(BearingError::Table(format!(
                "the mobility table is for L/D = {}, not {slenderness}",
                self.slenderness
            )));
        }
        require_finite("load direction x", load_direction[0])?;
        require_finite("load direction y", load_direction[1])?;
        let m_b = BookerApproximateMobility.mobility(eps, load_direction, slenderness)?;
        let magnitude = (eps[0] * eps[0] + eps[1] * eps[1]).sqrt();
        let n = (load_direction[0] * load_direction[0] + load_direction[1] * load_direction[1]).sqrt();
        if n == 0.0 {
            return Ok([0.0, 0.0]);
        }
        // Load direction from the line of centres (any direction at eps = 0: C is isotropic).
        let alpha = if magnitude > 0.0 {
            (eps[0] * load_direction[1] - eps[1] * load_direction[0])
                .atan2(eps[0] * load_direction[0] + eps[1] * load_direction[1])
        } else {
            0.0
        };
        let c = self.ratio_at(magnitude, alpha.abs());
        let c = if alpha < 0.0 { [c[0], -c[1]] } else { c };
        Ok(cmul(c, m_b))
    }
}

/// A shared table is a mobility model too (the block holds the cached `Arc`).
impl MobilityModel for Arc<HdMobilityTable> {
    fn mobility(&self, eps: Vector2, load_direction: Vector2, slenderness: f64) -> Result<Vector2, BearingError> {
        self.as_ref().mobility(eps, load_direction, slenderness)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> GridSettings {
        GridSettings { n_theta: 48, n_z: 8, use_symmetry: true }
    }

    /// At the nodes the table reproduces the hd solver; between them (eps 0.65, 0.88, alpha
    /// 35 and 125 deg) it is within the stated interpolation error of a direct solve.
    #[test]
    fn table_matches_direct_hd_solves() {
        let table = HdMobilityTable::cached(0.5, grid()).unwrap();
        // The solver's force tolerance (SolverSettings::force_tolerance).
        assert!(table.worst_residual <= 1e-5, "{}", table.worst_residual);
        let g = BearingGeometry { radius: 0.05, length: 0.05, radial_clearance: 50e-6 };
        let mut problem = BearingProblem::plain(g, 0.01);
        problem.grid = grid();
        let mut solver = ReynoldsSolver::new(problem).unwrap();
        let mut worst: f64 = 0.0;
        for (eps, alpha_deg, tolerance) in
            [(0.6, 40.0, 1e-4), (0.65, 35.0, 0.02), (0.88, 125.0, 0.02), (0.3, 170.0, 0.02), (0.92, 10.0, 0.03)]
        {
            let alpha = f64::to_radians(alpha_deg);
            let direct = hd_mobility(&mut solver, eps, alpha, &mut None).unwrap().0;
            // Same case rotated to a line of centres at 100 deg, load at 100 - alpha (mirror).
            let psi = 100f64.to_radians();
            let eps_vec = [eps * psi.cos(), eps * psi.sin()];
            let w = [(psi - alpha).cos(), (psi - alpha).sin()];
            let m = table.mobility(eps_vec, w, 0.5).unwrap();
            // Back to the eccentricity frame, mirrored.
            let local = [m[0] * psi.cos() + m[1] * psi.sin(), -(-m[0] * psi.sin() + m[1] * psi.cos())];
            let err = (local[0] - direct[0]).hypot(local[1] - direct[1]) / direct[0].hypot(direct[1]);
            worst = worst.max(err);
            assert!(err < tolerance, "eps {eps}, alpha {alpha_deg}: table {local:?} vs hd {direct:?} ({err})");
        }
        eprintln!("worst relative mobility error between nodes {worst:.2e}");
    }

    /// The parallel build gives the same table to the bit on one thread and on two.
    #[test]
    fn table_is_the_same_for_any_thread_count() {
        let build = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| HdMobilityTable::build(0.3, GridSettings { n_theta: 24, n_z: 4, use_symmetry: true }))
                .unwrap()
        };
        let (one, two) = (build(1), build(2));
        assert_eq!(one.ratio.len(), ECCENTRICITY_NODES.len() * ALPHA_NODES);
        assert!(one
            .ratio
            .iter()
            .zip(&two.ratio)
            .all(|(a, b)| a[0].to_bits() == b[0].to_bits() && a[1].to_bits() == b[1].to_bits()));
        assert_eq!(one.worst_residual.to_bits(), two.worst_residual.to_bits());
    }

    /// For a short bearing the hd table tends to the short-bearing mobility (Ocvirk's limit).
    #[test]
    fn short_bearing_limit() {
        use crate::mobility::ShortBearingMobility;
        let table = HdMobilityTable::build(0.125, GridSettings { n_theta: 48, n_z: 8, use_symmetry: true }).unwrap();
        // Loads on the minimum-film side of the line of centres (alpha < 90 deg, where engine
        // bearings run); measured 2.6 %, 5.7 %, 6.0 %, 4.0 %: the finite film is less stiff.
        // Towards the maximum film (alpha 115-170 deg) the ambient supply line on the maximum
        // film cuts the short bearing's pressurised half and the difference grows to 10-14 %.
        for (eps, alpha) in [(0.3f64, 0.5f64), (0.6, 1.5), (0.8, 0.3), (0.8, 1.2)] {
            let w = [alpha.cos(), alpha.sin()];
            let m_t = table.mobility([eps, 0.0], w, 0.125).unwrap();
            let m_s = ShortBearingMobility::default().mobility([eps, 0.0], w, 0.125).unwrap();
            let err = (m_t[0] - m_s[0]).hypot(m_t[1] - m_s[1]) / m_s[0].hypot(m_s[1]);
            assert!(err < 0.07, "eps {eps}, alpha {alpha}: {m_t:?} vs short {m_s:?} ({err})");
            // Less stiff than the short bearing: a larger mobility along the load.
            assert!(m_t[0] * w[0] + m_t[1] * w[1] > m_s[0] * w[0] + m_s[1] * w[1]);
        }
    }
}
