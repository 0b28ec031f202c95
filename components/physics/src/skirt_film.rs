//! The oil film of one piston-skirt pad: the 2D average Reynolds equation over the pad surface
//! (axial x circumferential) with Patir-Cheng flow factors, a `p >= 0` complementarity
//! (Christopherson / Swift-Stieber) cavitation condition, and the pad's hydrodynamic shear.
//!
//! # Grid and frame
//!
//! A pad is the part of the skirt of axial length `L` and circumferential arc `2 s_h` (arc
//! length) that faces the liner on one side of the piston. `zeta` runs axially from the top edge
//! of the skirt towards the crankcase, `s` circumferentially from the pad's centre line (the
//! thrust axis). The film geometry used by the skirt is symmetric about the centre line (the gap
//! depends on `cos(theta)` and `cos(2 theta)` only), so only the half pad `s in [0, s_h]` is
//! solved, with `dp/ds = 0` on the centre line; every integral over the half pad is doubled by
//! the caller. The liner slides relative to the skirt with velocity `U` along `+zeta` (`U = v`,
//! the piston velocity positive towards the head, as for the rings in
//! [`crate::ring_film`]).
//!
//! # Average Reynolds equation (002 eq 8 and 001 ch 5.3.2, in two dimensions)
//!
//! `d/dzeta(phi_x h^3/(12 mu) dp/dzeta) + d/ds(phi_y h^3/(12 mu) dp/ds) = (U/2) d(h_T + sigma
//! w Phi_s)/dzeta + dh_T/dt`, with the isotropic factors of
//! [`crate::flow_factors`] (`phi_y = phi_x`, `gamma = 1`), the average gap
//! `h_T = h + sigma F_1(h/sigma)`, `w` the variance-ratio weight of the shear flow factor, and
//! `dh_T/dt = (dh_T/dh) dh/dt`. Smooth surfaces (`roughness: None`) give the classical Reynolds
//! equation. It is discretised by finite volumes on a uniform node grid (`n_zeta` intervals
//! axially, `n_s` on the half pad): a node's control volume is `dzeta x ds` (half of `ds` on the
//! centre line), the diffusive conductance of a face is the mean of the nodal
//! `phi_x h^3/(12 mu)`, and the Couette flux `(U/2) T` is evaluated with the gap at the axial
//! face midpoints. `p = 0` (the crankcase, gauge) on the pad's top, bottom and side edges. The
//! scheme is second order; the tests compare it with the closed forms of the infinitely wide
//! plane inclined slider and of the squeeze film of a rectangular plate, and with the 1D ring
//! film solver on a cavitating barrel.
//!
//! # Cavitation
//!
//! The discrete operator `A` is symmetric positive definite, so the Reynolds (Swift-Stieber)
//! condition is the linear complementarity problem `p >= 0, A p - b >= 0, p (A p - b) = 0`. It
//! is solved exactly by the primal-dual active-set iteration (Hintermüller, Ito & Kunisch 2003:
//! finite and monotone for M-matrices), each iterate a banded Cholesky solve of the system with
//! the cavitated nodes fixed at 0 (band `n_s`, cost `N n_s^2`), warm-started from the previous
//! active set. With the active set fixed the map from the right-hand side to the pressure is
//! linear, which [`PadFilm::fixed_set_response`] uses for the squeeze sensitivities of the
//! piston's secondary motion. Mass-conserving (JFO) cavitation is not implemented.
//!
//! # Shear (Patir & Cheng 1979, 002 eq 6)
//!
//! The force per area of the film on the skirt along `+zeta` is
//! `tau = mu U/h (phi_f + w phi_fs) - phi_fp (h/2) dp/dzeta` with the nominal gap `h` held at or
//! above `0.5 sigma` (the lower end of the fits). The pad is taken as flooded: the cavitated
//! zones are sheared over the full gap, an upper bound (the filled fraction needs JFO).

use crate::asperity::{gaussian_integral_0, gaussian_integral_1};
use crate::flow_factors::{pressure_flow_factor, shear_flow_factor, shear_stress_factors};

/// The grid of one half pad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PadGrid {
    /// Axial length `L` of the pad, m.
    pub length: f64,
    /// Half width of the pad, arc length from its centre line to a side edge, m.
    pub half_width: f64,
    /// Axial intervals (nodes `0..=n_zeta`).
    pub axial_intervals: usize,
    /// Circumferential intervals on the half pad (nodes `0..=n_s`, 0 on the centre line).
    pub circumferential_intervals: usize,
}

impl PadGrid {
    /// Axial spacing, m.
    pub fn dzeta(&self) -> f64 {
        self.length / self.axial_intervals as f64
    }
    /// Circumferential spacing, m.
    pub fn ds(&self) -> f64 {
        self.half_width / self.circumferential_intervals as f64
    }
    /// Number of nodes, boundaries included.
    pub fn nodes(&self) -> usize {
        (self.axial_intervals + 1) * (self.circumferential_intervals + 1)
    }
    /// Index of node `(i, j)` (axial `i`, circumferential `j`) among all nodes.
    pub fn node(&self, i: usize, j: usize) -> usize {
        i * (self.circumferential_intervals + 1) + j
    }
    /// `zeta` of axial node `i`, m.
    pub fn zeta(&self, i: usize) -> f64 {
        self.dzeta() * i as f64
    }
    /// `s` of circumferential node `j`, m.
    pub fn s(&self, j: usize) -> f64 {
        self.ds() * j as f64
    }
    /// Trapezoidal quadrature weight of node `(i, j)` on the half pad, m2.
    pub fn weight(&self, i: usize, j: usize) -> f64 {
        let wz = if i == 0 || i == self.axial_intervals { 0.5 } else { 1.0 };
        let ws = if j == 0 || j == self.circumferential_intervals { 0.5 } else { 1.0 };
        wz * ws * self.dzeta() * self.ds()
    }
    fn unknowns(&self) -> usize {
        (self.axial_intervals - 1) * self.circumferential_intervals
    }
}

/// Roughness of the average Reynolds equation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PadRoughness {
    /// Composite rms roughness `sigma`, m.
    pub sigma: f64,
    /// Variance-ratio weight `w` of the shear flow and shear stress factors
    /// ([`crate::flow_factors::shear_flow_weight`], moving surface = liner).
    pub shear_weight: f64,
}

/// The film-ratio functions of the average film at `H = h/sigma`: `F_1(H)` (average gap
/// excess), `1 - F_0(H)` (`dh_T/dh`), `phi_x`, `Phi_s` (unweighted), `phi_f`, `phi_fs`
/// (unweighted), `phi_fp`, from [`crate::flow_factors`] and
/// [`crate::asperity`].
fn exact_factors(ratio: f64) -> [f64; 7] {
    let (phi_f, phi_fs, phi_fp) = shear_stress_factors(ratio);
    [
        gaussian_integral_1(ratio),
        1.0 - gaussian_integral_0(ratio),
        pressure_flow_factor(ratio),
        shear_flow_factor(ratio),
        phi_f,
        phi_fs,
        phi_fp,
    ]
}

/// Range and step of the tabulated film-ratio functions.
const TABLE_LOW: f64 = -4.0;
const TABLE_HIGH: f64 = 40.0;
const TABLE_STEP: f64 = 0.005;

/// [`exact_factors`] tabulated on `[TABLE_LOW, TABLE_HIGH]` (built once) and interpolated
/// linearly: each node of the skirt needs them at every film solve, and the special functions
/// (erfc, exp, ln, powf) cost ten times the lookup. The interpolation error is below
/// `f'' step^2 / 8`, about 1e-5 relative for these smooth functions and 1e-4 at the kinks of
/// the fits (their lower limit `H = 0.5`, the branches of `Phi_s` at `H = 5`; a test checks 2e-4);
/// outside the table the functions are evaluated directly. (Patir-Cheng's `phi_fs` is cut off
/// at `H = 7`; the table spreads that jump over one step.)
fn film_factors(ratio: f64) -> [f64; 7] {
    static TABLE: std::sync::OnceLock<Vec<[f64; 7]>> = std::sync::OnceLock::new();
    if ratio >= TABLE_HIGH {
        // Thick films: the Gaussian integrals are below 1e-300 and phi_fs is 0; the rest are
        // the fits' exponentials and the series of phi_f.
        let (phi_f, _, phi_fp) = shear_stress_factors(ratio);
        return [0.0, 1.0, pressure_flow_factor(ratio), shear_flow_factor(ratio), phi_f, 0.0, phi_fp];
    }
    if ratio <= TABLE_LOW || ratio.is_nan() {
        return exact_factors(ratio);
    }
    let table = TABLE.get_or_init(|| {
        let n = ((TABLE_HIGH - TABLE_LOW) / TABLE_STEP).round() as usize;
        (0..=n).map(|k| exact_factors(TABLE_LOW + TABLE_STEP * k as f64)).collect()
    });
    let x = (ratio - TABLE_LOW) / TABLE_STEP;
    let k = (x as usize).min(table.len() - 2);
    let t = x - k as f64;
    let (a, b) = (&table[k], &table[k + 1]);
    let mut out = [0.0; 7];
    for m in 0..7 {
        out[m] = a[m] + t * (b[m] - a[m]);
    }
    out
}

/// Gap functions of the average film: `(h_T, dh_T/dh, phi_x, T)` at nominal gap `h`, with
/// `T = h_T + sigma w Phi_s` the Couette transport thickness.
fn average_film(h: f64, roughness: Option<&PadRoughness>) -> (f64, f64, f64, f64) {
    match roughness {
        None => (h, 1.0, 1.0, h),
        Some(r) => {
            let f = film_factors(h / r.sigma);
            let h_t = h + r.sigma * f[0];
            (h_t, f[1], f[2], h_t + r.sigma * r.shear_weight * f[3])
        }
    }
}

/// The film of one half pad and its solver workspace.
#[derive(Clone, Debug)]
pub struct PadFilm {
    grid: PadGrid,
    viscosity: f64,
    roughness: Option<PadRoughness>,
    /// Nominal gap at every node, m.
    h: Vec<f64>,
    /// `dh_T/dh` at every node.
    slope: Vec<f64>,
    /// Conductance `phi_x h^3 / (12 mu)` at every node, m3/(Pa.s).
    conductance: Vec<f64>,
    /// Transport thickness at the axial face `(i + 1/2, j)`, index `i (n_s + 1) + j`.
    transport: Vec<f64>,
    /// Coefficients to the east, west, north, south neighbour of each unknown (0 at a
    /// boundary or symmetry line) and its diagonal.
    east: Vec<f64>,
    west: Vec<f64>,
    north: Vec<f64>,
    south: Vec<f64>,
    diagonal: Vec<f64>,
    /// Banded Cholesky factor of the system with the active set, `unknowns x (n_s + 1)`.
    factor: Vec<f64>,
    factor_valid: bool,
    /// Cavitated unknowns (`p = 0` and `A p - b >= 0`).
    cavitated: Vec<bool>,
    /// Pressure at every node (0 on the edges), Pa.
    p: Vec<f64>,
    rhs: Vec<f64>,
    solution: Vec<f64>,
    /// Active-set iterations of the last solve.
    pub iterations: usize,
}

/// The active-set iteration did not settle.
#[derive(Clone, Debug, PartialEq)]
pub struct PadSolveError {
    /// What happened.
    pub message: String,
}

impl PadFilm {
    /// A workspace for `grid` (at least 2 axial and 1 circumferential intervals).
    pub fn new(grid: PadGrid) -> PadFilm {
        assert!(grid.axial_intervals >= 2 && grid.circumferential_intervals >= 1, "pad grid too small");
        let nodes = grid.nodes();
        let unknowns = grid.unknowns();
        let band = grid.circumferential_intervals + 1;
        PadFilm {
            grid,
            viscosity: f64::NAN,
            roughness: None,
            h: vec![0.0; nodes],
            slope: vec![1.0; nodes],
            conductance: vec![0.0; nodes],
            transport: vec![0.0; grid.axial_intervals * (grid.circumferential_intervals + 1)],
            east: vec![0.0; unknowns],
            west: vec![0.0; unknowns],
            north: vec![0.0; unknowns],
            south: vec![0.0; unknowns],
            diagonal: vec![0.0; unknowns],
            factor: vec![0.0; unknowns * band],
            factor_valid: false,
            cavitated: vec![false; unknowns],
            p: vec![0.0; nodes],
            rhs: vec![0.0; unknowns],
            solution: vec![0.0; unknowns],
            iterations: 0,
        }
    }

    /// The grid.
    pub fn grid(&self) -> &PadGrid {
        &self.grid
    }

    /// Set the film: nominal gap `gap(k, j)` (m) at axial half-step `k` (`zeta = k dzeta / 2`:
    /// even `k` are nodes, odd `k` the axial face midpoints) and circumferential node `j`;
    /// viscosity (Pa.s); roughness. Assembles the diffusion operator.
    pub fn set_film(&mut self, gap: impl Fn(usize, usize) -> f64, viscosity: f64, roughness: Option<PadRoughness>) {
        let g = self.grid;
        let (nz, ns) = (g.axial_intervals, g.circumferential_intervals);
        self.viscosity = viscosity;
        self.roughness = roughness;
        let rough = roughness.as_ref();
        let floor = rough.map_or(0.0, |r| 0.5 * r.sigma);
        for i in 0..=nz {
            for j in 0..=ns {
                let k = g.node(i, j);
                let h = gap(2 * i, j);
                self.h[k] = h;
                let (_, slope, phi_x, _) = average_film(h, rough);
                self.slope[k] = slope;
                let hf = h.max(floor);
                self.conductance[k] = phi_x * hf * hf * hf / (12.0 * viscosity);
                if i < nz {
                    let hm = gap(2 * i + 1, j);
                    self.transport[i * (ns + 1) + j] = average_film(hm, rough).3;
                }
            }
        }
        let (dz, ds) = (g.dzeta(), g.ds());
        for i in 1..nz {
            for j in 0..ns {
                let u = (i - 1) * ns + j;
                let c = self.conductance[g.node(i, j)];
                let ds_p = if j == 0 { 0.5 * ds } else { ds };
                let face = |k: usize| 0.5 * (c + self.conductance[k]);
                let a_e = face(g.node(i + 1, j)) * ds_p / dz;
                let a_w = face(g.node(i - 1, j)) * ds_p / dz;
                let a_n = face(g.node(i, j + 1)) * dz / ds;
                let a_s = if j > 0 { face(g.node(i, j - 1)) * dz / ds } else { 0.0 };
                self.diagonal[u] = a_e + a_w + a_n + a_s;
                // Couplings to unknowns only (edges are at p = 0).
                self.east[u] = if i + 1 < nz { a_e } else { 0.0 };
                self.west[u] = if i > 1 { a_w } else { 0.0 };
                self.north[u] = if j + 1 < ns { a_n } else { 0.0 };
                self.south[u] = a_s;
            }
        }
        self.factor_valid = false;
    }

    /// Right-hand side for sliding speed `speed` (m/s, liner along `+zeta`) and squeeze rate
    /// `dh/dt = squeeze(i, j)` (m/s, nominal gap at node `(i, j)`).
    fn assemble_rhs(&self, speed: f64, squeeze: &impl Fn(usize, usize) -> f64, rhs: &mut [f64]) {
        let g = self.grid;
        let (nz, ns) = (g.axial_intervals, g.circumferential_intervals);
        let (dz, ds) = (g.dzeta(), g.ds());
        for i in 1..nz {
            for j in 0..ns {
                let u = (i - 1) * ns + j;
                let ds_p = if j == 0 { 0.5 * ds } else { ds };
                let mut b = 0.0;
                if speed != 0.0 {
                    let (t_e, t_w) = (self.transport[i * (ns + 1) + j], self.transport[(i - 1) * (ns + 1) + j]);
                    b -= 0.5 * speed * (t_e - t_w) * ds_p;
                }
                let rate = squeeze(i, j);
                if rate != 0.0 {
                    b -= self.slope[g.node(i, j)] * rate * dz * ds_p;
                }
                rhs[u] = b;
            }
        }
    }

    /// `(A p)_u` with the full operator.
    fn apply(&self, x: &[f64], u: usize) -> f64 {
        let ns = self.grid.circumferential_intervals;
        let mut y = self.diagonal[u] * x[u];
        if self.east[u] != 0.0 {
            y -= self.east[u] * x[u + ns];
        }
        if self.west[u] != 0.0 {
            y -= self.west[u] * x[u - ns];
        }
        if self.north[u] != 0.0 {
            y -= self.north[u] * x[u + 1];
        }
        if self.south[u] != 0.0 {
            y -= self.south[u] * x[u - 1];
        }
        y
    }

    /// Banded Cholesky factor of the operator with the cavitated unknowns fixed (identity rows).
    fn factorize(&mut self) {
        let ns = self.grid.circumferential_intervals;
        let bw = ns;
        let w = bw + 1;
        let n = self.diagonal.len();
        let f = &mut self.factor;
        f.iter_mut().for_each(|v| *v = 0.0);
        // Lower band of A: f[r * w + d] = A[r][r - d].
        for r in 0..n {
            if self.cavitated[r] {
                f[r * w] = 1.0;
                continue;
            }
            f[r * w] = self.diagonal[r];
            if self.south[r] != 0.0 && !self.cavitated[r - 1] {
                f[r * w + 1] = -self.south[r];
            }
            if self.west[r] != 0.0 && !self.cavitated[r - ns] {
                f[r * w + ns] = -self.west[r];
            }
        }
        for r in 0..n {
            // Row r of L: entries L[r][c] for c in r-bw..r.
            let lo = r.saturating_sub(bw);
            for c in lo..r {
                let d = r - c;
                let mut sum = f[r * w + d];
                let lo_k = lo.max(c.saturating_sub(bw));
                for k in lo_k..c {
                    sum -= f[r * w + (r - k)] * f[c * w + (c - k)];
                }
                f[r * w + d] = sum / f[c * w];
            }
            let mut diag = f[r * w];
            for k in lo..r {
                let l = f[r * w + (r - k)];
                diag -= l * l;
            }
            f[r * w] = diag.max(f64::MIN_POSITIVE).sqrt();
        }
        self.factor_valid = true;
    }

    /// Solve `L L^T x = b` in place with the current factor.
    fn substitute(&self, x: &mut [f64]) {
        let bw = self.grid.circumferential_intervals;
        let w = bw + 1;
        let n = x.len();
        let f = &self.factor;
        for r in 0..n {
            let mut s = x[r];
            for k in r.saturating_sub(bw)..r {
                s -= f[r * w + (r - k)] * x[k];
            }
            x[r] = s / f[r * w];
        }
        for r in (0..n).rev() {
            let mut s = x[r];
            for k in r + 1..(r + bw + 1).min(n) {
                s -= f[k * w + (k - r)] * x[k];
            }
            x[r] = s / f[r * w];
        }
    }

    /// Solve the film for sliding speed `speed` and squeeze rate `squeeze(i, j)` (nominal
    /// `dh/dt` at node `(i, j)`, m/s) with the `p >= 0` condition, warm-started from the last
    /// active set.
    pub fn solve(&mut self, speed: f64, squeeze: impl Fn(usize, usize) -> f64) -> Result<(), PadSolveError> {
        let mut rhs = std::mem::take(&mut self.rhs);
        self.assemble_rhs(speed, &squeeze, &mut rhs);
        let n = rhs.len();
        let mut x = std::mem::take(&mut self.solution);
        let mut settled = false;
        let mut iterations = 0;
        for _ in 0..4 * n.max(10) {
            iterations += 1;
            if !self.factor_valid {
                self.factorize();
            }
            for u in 0..n {
                x[u] = if self.cavitated[u] { 0.0 } else { rhs[u] };
            }
            self.substitute(&mut x);
            let mut changed = false;
            for u in 0..n {
                let now = if self.cavitated[u] { self.apply(&x, u) - rhs[u] > 0.0 } else { x[u] < 0.0 };
                if now != self.cavitated[u] {
                    self.cavitated[u] = now;
                    changed = true;
                }
            }
            if !changed {
                settled = true;
                break;
            }
            self.factor_valid = false;
        }
        self.iterations = iterations;
        let g = self.grid;
        let ns = g.circumferential_intervals;
        self.p.iter_mut().for_each(|v| *v = 0.0);
        for u in 0..n {
            let (i, j) = (u / ns + 1, u % ns);
            self.p[g.node(i, j)] = x[u].max(0.0);
        }
        self.rhs = rhs;
        self.solution = x;
        if settled {
            Ok(())
        } else {
            Err(PadSolveError { message: format!("cavitation active set did not settle in {iterations} iterations") })
        }
    }

    /// The pressure field (every node, 0 on the edges) that a squeeze rate `squeeze(i, j)`
    /// alone adds with the active set of the last [`PadFilm::solve`] held fixed: the
    /// derivative of the film's pressure with respect to a squeeze parameter.
    pub fn fixed_set_response(&mut self, squeeze: impl Fn(usize, usize) -> f64, out: &mut Vec<f64>) {
        if !self.factor_valid {
            self.factorize();
        }
        let n = self.diagonal.len();
        let mut x = vec![0.0; n];
        self.assemble_rhs(0.0, &squeeze, &mut x);
        for u in 0..n {
            if self.cavitated[u] {
                x[u] = 0.0;
            }
        }
        self.substitute(&mut x);
        let g = self.grid;
        let ns = g.circumferential_intervals;
        out.clear();
        out.resize(g.nodes(), 0.0);
        for u in 0..n {
            out[g.node(u / ns + 1, u % ns)] = x[u];
        }
    }

    /// Pressure at node `(i, j)`, Pa.
    pub fn pressure(&self, i: usize, j: usize) -> f64 {
        self.p[self.grid.node(i, j)]
    }

    /// Nominal gap at node `(i, j)`, m.
    pub fn gap(&self, i: usize, j: usize) -> f64 {
        self.h[self.grid.node(i, j)]
    }

    /// Whether the unknown at interior node `(i, j)` is cavitated.
    pub fn is_cavitated(&self, i: usize, j: usize) -> bool {
        let ns = self.grid.circumferential_intervals;
        i > 0 && i < self.grid.axial_intervals && j < ns && self.cavitated[(i - 1) * ns + j]
    }

    /// Complementarity residual `A p - b` at the interior node `(i, j)` of the last solve
    /// (>= 0 where cavitated, 0 elsewhere), in m3/s.
    pub fn flow_residual(&self, i: usize, j: usize) -> f64 {
        let ns = self.grid.circumferential_intervals;
        let u = (i - 1) * ns + j;
        self.apply(&self.solution, u) - self.rhs[u]
    }

    /// Shear stress of the film on the skirt along `+zeta` at node `(i, j)`, Pa, for sliding
    /// speed `speed` (see the module doc).
    pub fn shear_stress(&self, i: usize, j: usize, speed: f64) -> f64 {
        let g = self.grid;
        let h_nominal = self.gap(i, j);
        let (phi_f, phi_fs, phi_fp, h) = match &self.roughness {
            None => (1.0, 0.0, 1.0, h_nominal),
            Some(r) => {
                let f = film_factors(h_nominal / r.sigma);
                (f[4], r.shear_weight * f[5], f[6], h_nominal.max(0.5 * r.sigma))
            }
        };
        let dz = g.dzeta();
        let nz = g.axial_intervals;
        let dpdz = if i == 0 {
            (self.pressure(1, j) - self.pressure(0, j)) / dz
        } else if i == nz {
            (self.pressure(nz, j) - self.pressure(nz - 1, j)) / dz
        } else {
            (self.pressure(i + 1, j) - self.pressure(i - 1, j)) / (2.0 * dz)
        };
        self.viscosity * speed / h * (phi_f + phi_fs) - phi_fp * 0.5 * h * dpdz
    }

    /// `int w(i, j) p dA` over the half pad (trapezoidal, `w` at node `(i, j)`), N for `w = 1`.
    pub fn integrate_pressure(&self, w: impl Fn(usize, usize) -> f64) -> f64 {
        let g = self.grid;
        let mut sum = 0.0;
        for i in 1..g.axial_intervals {
            for j in 0..g.circumferential_intervals {
                let p = self.pressure(i, j);
                if p != 0.0 {
                    sum += g.weight(i, j) * p * w(i, j);
                }
            }
        }
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ring_film::{FaceConditions, FaceProfile, FaceWorkspace, Land, RingFace, SolverLimits};

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-300)
    }

    /// Infinitely wide plane inclined slider `h = h_o + s_h (1 - zeta/L)`: far from the side
    /// edges of a pad 20 lengths wide the pressure is the 1D closed form (Hamrock ch 8)
    /// `p = 6 mu U (h_i - h)(h - h_o) / (m h^2 (h_i + h_o))`, `m = s_h / L`, and the load per
    /// width `W' = 6 mu U L^2 / s_h^2 [ln(h_i/h_o) - 2 s_h/(h_i + h_o)]`.
    #[test]
    fn wide_plane_slider_matches_the_closed_form() {
        let (l, s_h, h_o, mu, u) = (0.01, 10e-6, 10e-6, 0.01, 8.0);
        let grid = PadGrid { length: l, half_width: 10.0 * l, axial_intervals: 80, circumferential_intervals: 20 };
        let mut pad = PadFilm::new(grid);
        let dz = grid.dzeta();
        pad.set_film(|k, _| h_o + s_h * (1.0 - 0.5 * dz * k as f64 / l), mu, None);
        pad.solve(u, |_, _| 0.0).unwrap();
        let h_i = h_o + s_h;
        let m = s_h / l;
        let exact = |z: f64| {
            let h = h_o + s_h * (1.0 - z / l);
            6.0 * mu * u * (h_i - h) * (h - h_o) / (m * h * h * (h_i + h_o))
        };
        let peak = (1..80).map(|i| exact(grid.zeta(i))).fold(0.0, f64::max);
        for i in 1..80 {
            let p = pad.pressure(i, 0);
            assert!((p - exact(grid.zeta(i))).abs() < 2e-4 * peak, "node {i}: {p} vs {}", exact(grid.zeta(i)));
        }
        let load_per_width: f64 = (1..80).map(|i| pad.pressure(i, 0) * grid.dzeta()).sum();
        let exact_load = 6.0 * mu * u * l * l / (s_h * s_h) * ((h_i / h_o).ln() - 2.0 * s_h / (h_i + h_o));
        assert!(rel(load_per_width, exact_load) < 1e-3, "{load_per_width} vs {exact_load}");
        // No cavitation in a converging film.
        assert!((1..80).all(|i| !pad.is_cavitated(i, 0)));
        // Reversed: a diverging film cavitates everywhere at p >= 0 and carries nothing.
        pad.solve(-u, |_, _| 0.0).unwrap();
        assert!(pad.integrate_pressure(|_, _| 1.0).abs() < 1e-12);
    }

    /// Squeeze film of a parallel rectangular plate `a x b` (axial a, circumferential b)
    /// approaching at `dh/dt < 0`: `del^2 p = 12 mu (dh/dt)/h^3` with p = 0 on the edges
    /// (Saint-Venant's torsion problem), load
    /// `W = mu (-dh/dt) a^3 b / h^3 [1 - 192 a/(pi^5 b) sum_{n odd} tanh(n pi b/(2a))/n^5]`.
    #[test]
    fn squeeze_of_a_rectangular_pad_matches_the_series() {
        let (a, b, h, mu, hdot) = (0.02, 0.03, 15e-6, 0.01, -2e-3);
        let grid = PadGrid { length: a, half_width: 0.5 * b, axial_intervals: 60, circumferential_intervals: 45 };
        let mut pad = PadFilm::new(grid);
        pad.set_film(|_, _| h, mu, None);
        pad.solve(0.0, |_, _| hdot).unwrap();
        let load = 2.0 * pad.integrate_pressure(|_, _| 1.0);
        let pi = std::f64::consts::PI;
        let series: f64 =
            (0..50).map(|k| (2 * k + 1) as f64).map(|n| (n * pi * b / (2.0 * a)).tanh() / n.powi(5)).sum();
        let exact = mu * (-hdot) * a.powi(3) * b / h.powi(3) * (1.0 - 192.0 * a / (pi.powi(5) * b) * series);
        assert!(rel(load, exact) < 1e-3, "{load} vs {exact}");
        // The fixed-set response is the same linear map.
        let mut field = Vec::new();
        pad.fixed_set_response(|_, _| hdot, &mut field);
        let load2: f64 = 2.0
            * (0..=60)
                .flat_map(|i| (0..=45).map(move |j| (i, j)))
                .map(|(i, j)| grid.weight(i, j) * field[grid.node(i, j)])
                .sum::<f64>();
        assert!(rel(load2, load) < 1e-12, "{load2} vs {load}");
        // Separating: the film cavitates and carries nothing.
        pad.solve(0.0, |_, _| -hdot).unwrap();
        assert!(pad.integrate_pressure(|_, _| 1.0).abs() < 1e-12 * exact);
    }

    /// A symmetric barrel (converging-diverging) on a very wide pad cavitates after the crown;
    /// its centre line carries the load per width of the 1D Reynolds-condition solution of the
    /// ring film solver ([`crate::ring_film`]), and the complementarity holds.
    #[test]
    fn cavitating_barrel_matches_the_1d_solver_and_is_complementary() {
        let (l, crown, h_min, mu, u) = (4e-3, 8e-6, 2e-6, 0.01, 6.0);
        let profile = FaceProfile::Parabolic { crown_height: crown, offset: 0.0 };
        let grid = PadGrid { length: l, half_width: 10.0 * l, axial_intervals: 200, circumferential_intervals: 20 };
        let mut pad = PadFilm::new(grid);
        let dz = grid.dzeta();
        pad.set_film(|k, _| h_min + profile.height(0.5 * dz * k as f64, l), mu, None);
        pad.solve(u, |_, _| 0.0).unwrap();
        let per_width: f64 = (1..200).map(|i| pad.pressure(i, 0) * grid.dzeta()).sum();
        let face = RingFace { axial_width: l, lands: vec![Land::new(0.0, l, &profile, 401).unwrap()] };
        let conditions =
            FaceConditions { speed: u, viscosity: mu, p_above: 0.0, p_below: 0.0, p_between: 0.0, supply: None };
        let one_d = face.solve(h_min, 0.0, &conditions, None, &SolverLimits::default(), &mut FaceWorkspace::default());
        // The rupture point is located to a grid interval: first order in the spacing.
        assert!(rel(per_width, one_d.film_load) < 1e-2, "{per_width} vs {}", one_d.film_load);
        let first = (1..200).find(|&i| pad.is_cavitated(i, 0)).expect("cavitates");
        assert!(first > 100, "ruptures after the crown: {first}");
        let scale = pad.diagonal.iter().cloned().fold(0.0, f64::max) * pad.p.iter().cloned().fold(0.0, f64::max);
        for i in 1..200 {
            for j in 0..20 {
                assert!(pad.pressure(i, j) >= 0.0);
                let r = pad.flow_residual(i, j);
                if pad.is_cavitated(i, j) {
                    assert!(r >= -1e-12 * scale, "{i},{j}: {r}");
                } else {
                    assert!(r.abs() <= 1e-9 * scale, "{i},{j}: {r}");
                }
            }
        }
        // Warm start: the same film again settles at once.
        pad.solve(u, |_, _| 0.0).unwrap();
        assert_eq!(pad.iterations, 1);
    }

    /// The tabulated film-ratio functions follow the exact ones.
    #[test]
    fn tabulated_factors_match_the_functions() {
        let mut worst: f64 = 0.0;
        for k in 0..20000 {
            let ratio = -5.0 + 50.0 * (k as f64 + 0.37) / 20000.0;
            let (a, b) = (film_factors(ratio), exact_factors(ratio));
            for m in 0..7 {
                // phi_fs of Patir-Cheng is cut off at H = 7 (a jump the table smears over one step).
                if m == 5 && (ratio - 7.0).abs() < TABLE_STEP {
                    continue;
                }
                let scale = b[m].abs().max(if m == 0 { 1e-3 } else { 1e-2 });
                worst = worst.max((a[m] - b[m]).abs() / scale);
            }
        }
        assert!(worst < 2e-4, "{worst}");
    }

    /// Rough surfaces: the average film carries more than the smooth one at a few sigma (the
    /// average gap and flow factors), and tends to it at large film ratios.
    #[test]
    fn roughness_corrections_vanish_for_thick_films() {
        let (l, mu, u) = (0.02, 0.01, 5.0);
        let grid = PadGrid { length: l, half_width: 0.03, axial_intervals: 40, circumferential_intervals: 12 };
        let roughness = PadRoughness { sigma: 0.5e-6, shear_weight: 0.6 };
        let load = |h_o: f64, r: Option<PadRoughness>| {
            let mut pad = PadFilm::new(grid);
            let dz = grid.dzeta();
            pad.set_film(|k, _| h_o + 5e-6 * (1.0 - 0.5 * dz * k as f64 / l), mu, r);
            pad.solve(u, |_, _| 0.0).unwrap();
            pad.integrate_pressure(|_, _| 1.0)
        };
        let (thick_smooth, thick_rough) = (load(40e-6, None), load(40e-6, Some(roughness)));
        assert!(rel(thick_rough, thick_smooth) < 1e-3, "{thick_rough} vs {thick_smooth}");
        let (thin_smooth, thin_rough) = (load(1.5e-6, None), load(1.5e-6, Some(roughness)));
        assert!(thin_rough.is_finite() && thin_rough > 0.0 && rel(thin_rough, thin_smooth) > 1e-3);
    }
}
