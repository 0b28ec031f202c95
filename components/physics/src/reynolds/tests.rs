//! Validation of the film solver: Raimondi and Boyd's tables (L/D = 1, 1/2, 1/4, and the
//! infinitely long bearing through an independent 1D solution), Ocvirk's short bearing, the
//! short-bearing squeeze film, Petroff, the Barus reduced-pressure transform, JFO against
//! Swift-Stieber, symmetry and rotation invariance, warm starts, the inverse solves, error
//! handling, a grid study and a timing printout (`--nocapture`; never asserted).

use super::*;
use std::f64::consts::PI;

/// Raimondi and Boyd's test bearing, scaled: `R/c = 1000`, `mu = 0.02 Pa s`, 50 rev/s. Only
/// the dimensionless groups matter.
fn rb_problem(l_over_d: f64) -> BearingProblem {
    let geometry = BearingGeometry { radius: 0.025, length: 0.05 * l_over_d, radial_clearance: 25e-6 };
    BearingProblem::plain(geometry, 0.02)
}

const SPEEDS: Speeds = Speeds { journal: 2.0 * PI * 50.0, housing: 0.0 };

/// One row of a Raimondi-Boyd table.
#[derive(Clone, Copy, Debug)]
struct TableRow {
    eps: f64,
    sommerfeld: f64,
    attitude_deg: f64,
    friction_variable: f64,
    flow_variable: f64,
    side_flow_ratio: f64,
    pressure_ratio: f64,
}

/// A verbatim copy of `/work/shared/data/raimondi_boyd_ld1.csv` (Raimondi and Boyd 1958,
/// full bearing, L/D = 1, Swift-Stieber, film starting at the maximum film thickness).
const RAIMONDI_BOYD_LD1_CSV: &str = "\
# Raimondi & Boyd (1958), full 360 deg journal bearing, Reynolds (Swift-Stieber) boundary condition, L/D = 1
# S = (R/c)^2 mu N / P with N in rev/s and P = W/(L D); phi = attitude angle (deg); f = friction coefficient
# Q = total inlet flow, Qs = side flow; pmax = peak film pressure
eps,S,phi_deg,R_over_c_f,Q_over_RcNL,Qs_over_Q,P_over_pmax
0.1,1.33,79.5,26.4,3.37,0.150,0.540
0.2,0.631,74.02,12.8,3.59,0.280,0.529
0.4,0.264,63.10,5.79,3.99,0.497,0.484
0.6,0.121,50.58,3.22,4.33,0.680,0.415
0.8,0.0446,36.24,1.70,4.62,0.842,0.313
0.9,0.0188,26.45,1.05,4.74,0.919,0.247
0.97,0.00474,15.47,0.514,4.82,0.973,0.152
";

/// Raimondi and Boyd 1958, full bearing, L/D = 1/2 (their tables by `h0/c = 1 - eps`).
#[allow(clippy::approx_constant)] // 0.318 is a side-flow ratio, not 1/pi
const RAIMONDI_BOYD_LD_HALF: [[f64; 7]; 7] = [
    [0.1, 4.31, 81.62, 85.6, 3.43, 0.173, 0.523],
    [0.2, 2.03, 74.94, 40.9, 3.72, 0.318, 0.506],
    [0.4, 0.779, 61.45, 17.0, 4.29, 0.552, 0.441],
    [0.6, 0.319, 48.14, 8.10, 4.85, 0.730, 0.365],
    [0.8, 0.0923, 33.31, 3.26, 5.41, 0.874, 0.267],
    [0.9, 0.0313, 23.66, 1.60, 5.69, 0.939, 0.206],
    [0.97, 0.00609, 13.75, 0.610, 5.88, 0.980, 0.126],
];

/// Raimondi and Boyd 1958, full bearing, L/D = 1/4.
const RAIMONDI_BOYD_LD_QUARTER: [[f64; 7]; 7] = [
    [0.1, 16.2, 82.31, 322.0, 3.45, 0.180, 0.515],
    [0.2, 7.57, 75.18, 153.0, 3.76, 0.330, 0.489],
    [0.4, 2.83, 60.86, 61.1, 4.37, 0.567, 0.415],
    [0.6, 1.07, 46.72, 26.7, 4.99, 0.746, 0.334],
    [0.8, 0.261, 31.04, 8.80, 5.60, 0.884, 0.240],
    [0.9, 0.0736, 21.85, 3.50, 5.91, 0.945, 0.180],
    [0.97, 0.0101, 12.22, 0.922, 6.12, 0.984, 0.108],
];

/// Raimondi and Boyd 1958, infinitely long bearing: `[eps, S, phi]`.
const RAIMONDI_BOYD_LONG: [[f64; 3]; 6] = [
    [0.1, 0.240, 69.10],
    [0.2, 0.123, 67.26],
    [0.4, 0.0626, 61.94],
    [0.6, 0.0389, 54.31],
    [0.8, 0.021, 42.22],
    [0.9, 0.0115, 31.62],
];

fn parse_table(csv: &str) -> Vec<TableRow> {
    csv.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("eps") && !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.trim().parse().unwrap()).collect();
            row(&[v[0], v[1], v[2], v[3], v[4], v[5], v[6]])
        })
        .collect()
}

fn row(v: &[f64; 7]) -> TableRow {
    TableRow {
        eps: v[0],
        sommerfeld: v[1],
        attitude_deg: v[2],
        friction_variable: v[3],
        flow_variable: v[4],
        side_flow_ratio: v[5],
        pressure_ratio: v[6],
    }
}

/// Largest deviations from a table row: relative for S, (R/c) f, Q, Qs/Q, P/pmax, absolute
/// (deg) for the attitude.
#[derive(Clone, Copy, Debug, Default)]
struct Deviation {
    sommerfeld: f64,
    attitude_deg: f64,
    friction_variable: f64,
    flow_variable: f64,
    side_flow_ratio: f64,
    pressure_ratio: f64,
}

impl Deviation {
    fn of(computed: &RaimondiBoydVariables, table: &TableRow) -> Deviation {
        Deviation {
            sommerfeld: computed.sommerfeld / table.sommerfeld - 1.0,
            attitude_deg: computed.attitude_deg - table.attitude_deg,
            friction_variable: computed.friction_variable / table.friction_variable - 1.0,
            flow_variable: computed.flow_variable / table.flow_variable - 1.0,
            side_flow_ratio: computed.side_flow_ratio / table.side_flow_ratio - 1.0,
            pressure_ratio: computed.pressure_ratio / table.pressure_ratio - 1.0,
        }
    }

    fn worst(self, other: Deviation) -> Deviation {
        let pick = |a: f64, b: f64| if b.abs() > a.abs() { b } else { a };
        Deviation {
            sommerfeld: pick(self.sommerfeld, other.sommerfeld),
            attitude_deg: pick(self.attitude_deg, other.attitude_deg),
            friction_variable: pick(self.friction_variable, other.friction_variable),
            flow_variable: pick(self.flow_variable, other.flow_variable),
            side_flow_ratio: pick(self.side_flow_ratio, other.side_flow_ratio),
            pressure_ratio: pick(self.pressure_ratio, other.pressure_ratio),
        }
    }
}

/// Tolerances against a table: relative except the attitude (deg).
struct Tolerance {
    sommerfeld: f64,
    attitude_deg: f64,
    friction_variable: f64,
    flow_variable: f64,
    side_flow_ratio: f64,
    pressure_ratio: f64,
}

/// The brief's tolerances against Raimondi and Boyd at the default grid, eps 0.1..0.9.
const RB_TOLERANCE: Tolerance = Tolerance {
    sommerfeld: 0.02,
    attitude_deg: 1.0,
    friction_variable: 0.03,
    flow_variable: 0.05,
    side_flow_ratio: 0.03,
    pressure_ratio: 0.03,
};

/// At eps = 0.97 (h_min = 0.03 c) the default grid under-resolves the film: looser.
const RB_TOLERANCE_097: Tolerance = Tolerance {
    sommerfeld: 0.05,
    attitude_deg: 1.0,
    friction_variable: 0.05,
    flow_variable: 0.05,
    side_flow_ratio: 0.03,
    pressure_ratio: 0.05,
};

fn check_against(table: &[TableRow], problem: BearingProblem, label: &str) -> Deviation {
    let mut solver = ReynoldsSolver::new(problem).unwrap();
    let mut worst = Deviation::default();
    println!("{label}: eps, S, phi, (R/c)f, Q/(RcNL), Qs/Q, P/pmax (computed / table)");
    for t in table {
        let sol = solver.solve(&JournalState::steady(t.eps, 0.7, SPEEDS), None).unwrap();
        let rb = sol.raimondi_boyd().unwrap();
        let d = Deviation::of(&rb, t);
        println!(
            "  {:.2}  S {:.4} / {:.4} ({:+.2} %)  phi {:.2} / {:.2} ({:+.2} deg)  (R/c)f {:.4} / {:.4} ({:+.2} %)  \
             Q {:.3} / {:.3} ({:+.2} %)  Qs/Q {:.4} / {:.4} ({:+.2} %)  P/pmax {:.4} / {:.4} ({:+.2} %)",
            t.eps,
            rb.sommerfeld,
            t.sommerfeld,
            100.0 * d.sommerfeld,
            rb.attitude_deg,
            t.attitude_deg,
            d.attitude_deg,
            rb.friction_variable,
            t.friction_variable,
            100.0 * d.friction_variable,
            rb.flow_variable,
            t.flow_variable,
            100.0 * d.flow_variable,
            rb.side_flow_ratio,
            t.side_flow_ratio,
            100.0 * d.side_flow_ratio,
            rb.pressure_ratio,
            t.pressure_ratio,
            100.0 * d.pressure_ratio
        );
        let tol = if t.eps > 0.95 { &RB_TOLERANCE_097 } else { &RB_TOLERANCE };
        assert!(d.sommerfeld.abs() < tol.sommerfeld, "{label} eps {}: S {d:?}", t.eps);
        assert!(d.attitude_deg.abs() < tol.attitude_deg, "{label} eps {}: phi {d:?}", t.eps);
        assert!(d.friction_variable.abs() < tol.friction_variable, "{label} eps {}: f {d:?}", t.eps);
        assert!(d.flow_variable.abs() < tol.flow_variable, "{label} eps {}: Q {d:?}", t.eps);
        assert!(d.side_flow_ratio.abs() < tol.side_flow_ratio, "{label} eps {}: Qs/Q {d:?}", t.eps);
        assert!(d.pressure_ratio.abs() < tol.pressure_ratio, "{label} eps {}: P/pmax {d:?}", t.eps);
        if t.eps <= 0.9 {
            worst = worst.worst(d);
        }
    }
    worst
}

#[test]
fn embedded_table_is_the_repository_data_file() {
    // data/raimondi_boyd_ld1.csv is the repository's copy of the published table.
    let text = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/raimondi_boyd_ld1.csv"));
    assert_eq!(text.trim(), RAIMONDI_BOYD_LD1_CSV.trim());
}

#[test]
fn raimondi_boyd_l_over_d_1() {
    let worst = check_against(&parse_table(RAIMONDI_BOYD_LD1_CSV), rb_problem(1.0), "L/D = 1");
    println!("  worst over eps 0.1..0.9: {worst:?}");
}

#[test]
fn raimondi_boyd_l_over_d_half_and_quarter() {
    let half: Vec<TableRow> = RAIMONDI_BOYD_LD_HALF.iter().map(row).collect();
    let quarter: Vec<TableRow> = RAIMONDI_BOYD_LD_QUARTER.iter().map(row).collect();
    let worst = check_against(&half, rb_problem(0.5), "L/D = 1/2");
    println!("  worst over eps 0.1..0.9: {worst:?}");
    let worst = check_against(&quarter, rb_problem(0.25), "L/D = 1/4");
    println!("  worst over eps 0.1..0.9: {worst:?}");
}

#[test]
fn grid_refinement_study() {
    let table: Vec<TableRow> = parse_table(RAIMONDI_BOYD_LD1_CSV).into_iter().filter(|t| t.eps <= 0.9).collect();
    let grids = [(36, 8), (60, 12), (90, 16), (120, 24), (180, 32), (240, 48)];
    let mut loads: Vec<Vec<f64>> = Vec::new();
    let mut lines = Vec::new();
    println!("grid study, L/D = 1, Swift-Stieber: deviation of S from Raimondi-Boyd (%) at each eps");
    println!("  grid     {}", table.iter().map(|t| format!("{:>8}", t.eps)).collect::<String>());
    for &(n_theta, n_z) in &grids {
        let mut problem = rb_problem(1.0);
        problem.grid = GridSettings { n_theta, n_z, use_symmetry: true };
        let mut solver = ReynoldsSolver::new(problem).unwrap();
        let mut worst = Deviation::default();
        let mut grid_loads = Vec::new();
        let mut s_errors = String::new();
        let mut sweeps = 0;
        for t in &table {
            let sol = solver.solve(&JournalState::steady(t.eps, 0.7, SPEEDS), None).unwrap();
            sweeps = sweeps.max(sol.convergence.sweeps);
            grid_loads.push(sol.load_capacity);
            let d = Deviation::of(&sol.raimondi_boyd().unwrap(), t);
            s_errors += &format!("{:>+8.3}", 100.0 * d.sommerfeld);
            worst = worst.worst(d);
        }
        println!("  {n_theta:>3}x{n_z:<3}  {s_errors}");
        lines.push(format!(
            "  {n_theta:>3}x{n_z:<3}  {:+7.3}  {:+7.3}  {:+7.3}  {:+7.3}  {:+7.3}  {:+7.3}  {sweeps:>6}",
            100.0 * worst.sommerfeld,
            worst.attitude_deg,
            100.0 * worst.friction_variable,
            100.0 * worst.flow_variable,
            100.0 * worst.side_flow_ratio,
            100.0 * worst.pressure_ratio
        ));
        loads.push(grid_loads);
    }
    println!("largest deviation over eps 0.1..0.9 (S, (R/c)f, Q, Qs/Q, P/pmax in %, phi in deg), most sweeps:");
    println!("  grid      S        phi      (R/c)f   Q        Qs/Q     P/pmax   sweeps");
    for line in &lines {
        println!("{line}");
    }
    // Discretisation error: load against the finest grid, largest over eps.
    let finest = loads.last().unwrap().clone();
    let errors: Vec<f64> =
        loads.iter().map(|l| l.iter().zip(&finest).map(|(a, b)| (a / b - 1.0).abs()).fold(0.0, f64::max)).collect();
    println!("load against the finest grid, largest over eps 0.1..0.9:");
    for (g, e) in grids.iter().zip(&errors) {
        println!("  {:>3}x{:<3} {:.3} %", g.0, g.1, 100.0 * e);
    }
    for w in errors.windows(2).take(errors.len() - 2) {
        assert!(w[1] < w[0], "refinement must reduce the error: {errors:?}");
    }
    assert!(errors[2] < 0.01, "default grid within 1 % of the finest: {errors:?}");
}

/// Independent 1D solution of the infinitely long bearing with Raimondi and Boyd's boundary
/// conditions (`p = 0` at the maximum film, `p = dp/dalpha = 0` at rupture), by shooting on
/// the rupture angle with Simpson's rule: `dp/dalpha = 6 mu omega (R/c)^2 (H - H*)/H^3`,
/// `H = 1 + eps cos alpha`, `H* = H(alpha_rupture)`. Returns (S, attitude deg, peak pressure
/// over `mu omega (R/c)^2`).
fn long_bearing(eps: f64) -> (f64, f64, f64) {
    let steps = 4000;
    let integrate = |rupture: f64| -> Vec<f64> {
        let h_star = 1.0 + eps * rupture.cos();
        let slope = |a: f64| {
            let h = 1.0 + eps * a.cos();
            6.0 * (h - h_star) / h.powi(3)
        };
        let da = rupture / steps as f64;
        let mut p = vec![0.0; steps + 1];
        for i in 0..steps {
            let a = i as f64 * da;
            p[i + 1] = p[i] + da / 6.0 * (slope(a) + 4.0 * slope(a + 0.5 * da) + slope(a + da));
        }
        p
    };
    let (mut lo, mut hi) = (PI + 1e-9, 2.0 * PI - 1e-9);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if *integrate(mid).last().unwrap() > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let rupture = 0.5 * (lo + hi);
    let p = integrate(rupture);
    let da = rupture / steps as f64;
    let (mut f_r, mut f_t) = (0.0, 0.0);
    for (i, &pi) in p.iter().enumerate() {
        let w = if i == 0 || i == steps { 0.5 * da } else { da };
        let a = i as f64 * da;
        // The line of centres is at alpha = pi: the journal normal there is -(cos, sin) alpha.
        f_r += pi * a.cos() * w;
        f_t += pi * a.sin() * w;
    }
    let load = f_r.hypot(f_t);
    let sommerfeld = 1.0 / (PI * load);
    (sommerfeld, f_t.atan2(-f_r).to_degrees(), p.iter().cloned().fold(0.0, f64::max))
}

#[test]
fn long_bearing_limit() {
    // The reference first: the 1D solution reproduces Raimondi and Boyd's L/D = infinity table.
    for [eps, s, phi] in RAIMONDI_BOYD_LONG {
        let (s1, phi1, _) = long_bearing(eps);
        println!("long bearing eps {eps}: 1D S {s1:.5} (table {s}), phi {phi1:.2} (table {phi})");
        assert!((s1 / s - 1.0).abs() < 0.012, "eps {eps}: S {s1} vs {s}");
        // (Raimondi and Boyd's own value at eps = 0.2 is 0.36 deg above the 1D solution.)
        assert!((phi1 - phi).abs() < 0.4, "eps {eps}: phi {phi1} vs {phi}");
    }
    // The 2D film tends to it as the bearing gets longer; at L/D = 8 the mid-plane is eight
    // radii from the edges and carries the 1D pressure.
    for eps in [0.1, 0.6, 0.9] {
        let (s1, phi1, p1) = long_bearing(eps);
        let mut previous = f64::INFINITY;
        for l_over_d in [2.0, 4.0, 8.0] {
            let mut problem = rb_problem(l_over_d);
            problem.grid.n_z = (16.0 * l_over_d) as usize;
            let mut solver = ReynoldsSolver::new(problem).unwrap();
            let sol = solver.solve(&JournalState::steady(eps, 0.0, SPEEDS), None).unwrap();
            let rb = sol.raimondi_boyd().unwrap();
            let p_scale = 0.02 * SPEEDS.journal * (sol.geometry.radius / sol.geometry.radial_clearance).powi(2);
            let p_mid = sol.peak.pressure / p_scale;
            println!(
                "  eps {eps} L/D {l_over_d}: S {:.5} (1D {s1:.5}), phi {:.2} (1D {phi1:.2}), mid-plane peak {p_mid:.4} (1D {p1:.4})",
                rb.sommerfeld, rb.attitude_deg
            );
            assert!(rb.sommerfeld < previous && rb.sommerfeld > s1, "S falls towards the long-bearing value");
            previous = rb.sommerfeld;
            if l_over_d == 8.0 {
                assert!(sol.peak.axial_position < 1e-12);
                assert!((p_mid / p1 - 1.0).abs() < 0.01, "eps {eps}: mid-plane peak {p_mid} vs 1D {p1}");
                assert!((rb.attitude_deg - phi1).abs() < 2.0);
            }
        }
    }
}

/// Ocvirk 1952 short bearing (half-Sommerfeld): load and attitude.
fn ocvirk(geometry: &BearingGeometry, viscosity: f64, omega: f64, eps: f64) -> (f64, f64) {
    let u = omega * geometry.radius;
    let e2 = 1.0 - eps * eps;
    let load = viscosity * u * geometry.length.powi(3) * eps / (4.0 * geometry.radial_clearance.powi(2) * e2 * e2)
        * (PI * PI * e2 + 16.0 * eps * eps).sqrt();
    (load, (PI * e2.sqrt() / (4.0 * eps)).atan().to_degrees())
}

#[test]
fn ocvirk_short_bearing_limit() {
    // The finite bearing carries less than the short-bearing theory (which neglects the
    // circumferential pressure flow), and tends to it as L/D falls.
    let mut gap = [0.0; 5];
    for (l_over_d, load_tolerance, attitude_tolerance) in
        [(0.25, [0.04, 0.06, 0.07, 0.12, 0.30], 1.0), (0.0625, [0.01, 0.01, 0.01, 0.015, 0.035], 0.1)]
    {
        let mut solver = ReynoldsSolver::new(rb_problem(l_over_d)).unwrap();
        for (m, eps) in [0.1, 0.3, 0.5, 0.7, 0.9].into_iter().enumerate() {
            let sol = solver.solve(&JournalState::steady(eps, 0.0, SPEEDS), None).unwrap();
            let (load, attitude) = ocvirk(&sol.geometry, 0.02, SPEEDS.journal, eps);
            let ratio = sol.load_capacity / load;
            let phi = sol.attitude_deg.unwrap();
            println!("Ocvirk L/D {l_over_d} eps {eps}: W/W_ocvirk {ratio:.4}, phi {phi:.2} (Ocvirk {attitude:.2})");
            assert!(ratio < 1.0 && 1.0 - ratio < load_tolerance[m], "L/D {l_over_d} eps {eps}: {ratio}");
            assert!((phi - attitude).abs() < attitude_tolerance, "L/D {l_over_d} eps {eps}: {phi} vs {attitude}");
            if l_over_d < 0.1 {
                assert!(1.0 - ratio < gap[m], "closer at smaller L/D");
            }
            gap[m] = 1.0 - ratio;
        }
    }
}

#[test]
fn petroff_at_zero_eccentricity() {
    let mut solver = ReynoldsSolver::new(rb_problem(1.0)).unwrap();
    let sol = solver.solve(&JournalState::steady(0.0, 0.4, SPEEDS), None).unwrap();
    let g = sol.geometry;
    let petroff = 2.0 * PI * 0.02 * SPEEDS.journal * g.radius.powi(3) * g.length / g.radial_clearance;
    assert_eq!(sol.load_capacity, 0.0);
    assert_eq!(sol.attitude_deg, None);
    assert_eq!(sol.sommerfeld, None);
    assert_eq!(sol.friction_coefficient, None);
    assert!((sol.friction_torque / petroff - 1.0).abs() < 1e-12, "{} vs {petroff}", sol.friction_torque);
    assert!((sol.journal_torque + petroff).abs() < 1e-12 * petroff);
    assert!((sol.housing_torque - petroff).abs() < 1e-12 * petroff);
    assert!((sol.power_loss / (petroff * SPEEDS.journal) - 1.0).abs() < 1e-12);
}

#[test]
fn friction_torques_differ_by_the_load_couple() {
    // Steady, fixed housing: journal torque - housing torque = W e sin(phi) in magnitude, and
    // the dissipated power is the journal's friction torque times its speed.
    let mut solver = ReynoldsSolver::new(rb_problem(1.0)).unwrap();
    for eps in [0.2, 0.6, 0.9] {
        let sol = solver.solve(&JournalState::steady(eps, 0.0, SPEEDS), None).unwrap();
        let couple =
            sol.load_capacity * eps * sol.geometry.radial_clearance * sol.attitude_deg.unwrap().to_radians().sin();
        let difference = -sol.journal_torque - sol.housing_torque;
        assert!((difference / couple - 1.0).abs() < 0.01, "eps {eps}: {difference} vs {couple}");
        let power = sol.friction_torque * SPEEDS.journal;
        assert!((sol.power_loss / power - 1.0).abs() < 0.01, "eps {eps}: {} vs {power}", sol.power_loss);
        assert!(sol.friction_torque_fractional < sol.friction_torque);
    }
}

#[test]
fn mass_conserving_matches_swift_stieber_on_a_plain_bearing() {
    // With the supply on the maximum-film line, the film reforms there in both models and the
    // rupture conditions are the same: equal load.
    for l_over_d in [1.0, 0.5] {
        let mut reynolds = ReynoldsSolver::new(rb_problem(l_over_d)).unwrap();
        let mut problem = rb_problem(l_over_d);
        problem.cavitation = Cavitation::MassConserving;
        let mut jfo = ReynoldsSolver::new(problem).unwrap();
        for eps in [0.1, 0.4, 0.7, 0.9] {
            let state = JournalState::steady(eps, 1.0, SPEEDS);
            let a = reynolds.solve(&state, None).unwrap();
            let b = jfo.solve(&state, None).unwrap();
            let load = b.load_capacity / a.load_capacity - 1.0;
            let attitude = b.attitude_deg.unwrap() - a.attitude_deg.unwrap();
            println!(
                "JFO vs Swift-Stieber, L/D {l_over_d}, eps {eps}: load {:+.2e}, attitude {attitude:+.2e} deg",
                load
            );
            assert!(load.abs() < 0.01 && attitude.abs() < 0.1);
            // Mass conservation: the supply delivers what leaves at the edges.
            assert!((b.supply_flow / b.side_flow - 1.0).abs() < 0.03, "{} vs {}", b.supply_flow, b.side_flow);
        }
    }
}

#[test]
fn mass_conserving_differs_with_a_groove_or_hole() {
    let groove = Supply::CircumferentialGroove { width: 0.005, pressure: 3e5 };
    let hole = Supply::Hole(SupplyHole { angle: 0.5 * PI, axial_position: 0.0, diameter: 0.005, pressure: 3e5 });
    for supply in [groove, hole] {
        let mut problem = rb_problem(1.0);
        problem.supply = supply;
        let mut reynolds = ReynoldsSolver::new(problem).unwrap();
        problem.cavitation = Cavitation::MassConserving;
        let mut jfo = ReynoldsSolver::new(problem).unwrap();
        for eps in [0.3, 0.6, 0.9] {
            let state = JournalState::steady(eps, -0.5 * PI, SPEEDS);
            let a = reynolds.solve(&state, None).unwrap();
            let b = jfo.solve(&state, None).unwrap();
            println!(
                "{supply:?} eps {eps}: W JFO/SS {:.3}, supply/side flow JFO {:.4}, SS {:.4}",
                b.load_capacity / a.load_capacity,
                b.supply_flow / b.side_flow,
                a.supply_flow / a.side_flow
            );
            // A starved film: the JFO film carries less than the Swift-Stieber one, which creates
            // oil at reformation; the JFO supply balances the side flow, Swift-Stieber's does not.
            assert!(b.load_capacity < a.load_capacity);
            assert!((b.supply_flow / b.side_flow - 1.0).abs() < 0.01);
            assert!((a.supply_flow / a.side_flow - 1.0).abs() > 0.5);
            if eps < 0.5 {
                assert!(b.load_capacity < 0.9 * a.load_capacity);
            }
        }
    }
}

#[test]
fn half_grid_equals_full_grid() {
    for cavitation in [Cavitation::SwiftStieber, Cavitation::MassConserving] {
        let mut problem = rb_problem(1.0);
        problem.cavitation = cavitation;
        problem.solver.tolerance = 1e-10;
        let mut half = ReynoldsSolver::new(problem).unwrap();
        problem.grid.use_symmetry = false;
        let mut full = ReynoldsSolver::new(problem).unwrap();
        let state = JournalState::steady(0.7, 0.2, SPEEDS);
        let a = half.solve(&state, None).unwrap();
        let b = full.solve(&state, None).unwrap();
        assert!(a.field.is_mirrored() && !b.field.is_mirrored());
        assert_eq!(b.field.n_rows(), 2 * a.field.n_rows() - 1);
        assert!((a.load_capacity / b.load_capacity - 1.0).abs() < 1e-7);
        assert!((a.friction_torque / b.friction_torque - 1.0).abs() < 1e-7);
        assert!((a.side_flow / b.side_flow - 1.0).abs() < 1e-6);
        assert!((a.peak.pressure / b.peak.pressure - 1.0).abs() < 1e-7);
    }
}

#[test]
fn rotating_the_load_rotates_the_solution() {
    let mut solver = ReynoldsSolver::new(rb_problem(1.0)).unwrap();
    let a = solver.solve(&JournalState::steady(0.6, 0.3, SPEEDS), None).unwrap();
    let b = solver.solve(&JournalState::steady(0.6, 2.5, SPEEDS), None).unwrap();
    for m in 0..2 {
        assert!((a.force_line_of_centres[m] - b.force_line_of_centres[m]).abs() < 1e-9 * a.load_capacity);
    }
    let turn = 2.5f64 - 0.3;
    let rotated =
        [a.force[0] * turn.cos() - a.force[1] * turn.sin(), a.force[0] * turn.sin() + a.force[1] * turn.cos()];
    assert!((rotated[0] - b.force[0]).abs() < 1e-9 * a.load_capacity);
    assert!((rotated[1] - b.force[1]).abs() < 1e-9 * a.load_capacity);
    assert!((grid::wrap_angle(b.peak.housing_angle - a.peak.housing_angle - turn)).abs() < 1e-9);
}

#[test]
fn reversing_the_rotation_mirrors_the_film() {
    for cavitation in [Cavitation::SwiftStieber, Cavitation::MassConserving] {
        let mut problem = rb_problem(1.0);
        problem.cavitation = cavitation;
        problem.solver.tolerance = 1e-10;
        let mut solver = ReynoldsSolver::new(problem).unwrap();
        let reverse = Speeds { journal: -SPEEDS.journal, housing: 0.0 };
        let a = solver.solve(&JournalState::steady(0.6, 0.0, SPEEDS), None).unwrap();
        let b = solver.solve(&JournalState::steady(0.6, 0.0, reverse), None).unwrap();
        assert!((a.force_line_of_centres[0] - b.force_line_of_centres[0]).abs() < 1e-6 * a.load_capacity);
        assert!((a.force_line_of_centres[1] + b.force_line_of_centres[1]).abs() < 1e-6 * a.load_capacity);
        assert!((a.attitude_deg.unwrap() + b.attitude_deg.unwrap()).abs() < 1e-5);
        assert!((a.friction_torque - b.friction_torque).abs() < 1e-6 * a.friction_torque);
        assert!((a.inlet_flow - b.inlet_flow).abs() < 1e-6 * a.inlet_flow);
    }
}

#[test]
fn barus_viscosity_follows_the_reduced_pressure_transform() {
    // With mu = mu0 exp(alpha p) the reduced pressure q = (1 - exp(-alpha p)) / alpha obeys the
    // iso-viscous equation with the same boundary and cavitation conditions, so
    // p = -ln(1 - alpha q) / alpha exactly (up to the face-viscosity average).
    let eps = 0.6;
    let state = JournalState::steady(eps, 0.0, SPEEDS);
    let mut iso = ReynoldsSolver::new(rb_problem(1.0)).unwrap();
    let q = iso.solve(&state, None).unwrap();
    for alpha in [1e-8, 2.2e-8, 3e-8] {
        let mut problem = rb_problem(1.0);
        problem.lubricant.pressure_viscosity = PressureViscosity::Barus { alpha };
        let mut solver = ReynoldsSolver::new(problem).unwrap();
        let sol = solver.solve(&state, None).unwrap();
        let mut worst: f64 = 0.0;
        for (pq, pp) in q.field.pressures().iter().zip(sol.field.pressures()) {
            let expected = -(1.0 - alpha * pq).ln() / alpha;
            worst = worst.max((pp - expected).abs());
        }
        let p_max = sol.peak.pressure;
        println!(
            "Barus alpha {alpha:e}: alpha q_max {:.3}, load ratio {:.4}, largest pressure deviation from the transform {:.3} % of peak, {} viscosity updates",
            alpha * q.peak.pressure,
            sol.load_capacity / q.load_capacity,
            100.0 * worst / p_max,
            sol.convergence.viscosity_updates
        );
        assert!(worst < 0.005 * p_max);
        assert!(sol.load_capacity > q.load_capacity);
    }
    // Roelands with the same low-pressure slope stays close to Barus at these pressures and
    // below it (its viscosity grows more slowly).
    let mut problem = rb_problem(1.0);
    problem.lubricant.pressure_viscosity = PressureViscosity::roelands_from_barus(2.2e-8, 0.02);
    let roelands = ReynoldsSolver::new(problem).unwrap().solve(&state, None).unwrap();
    problem.lubricant.pressure_viscosity = PressureViscosity::Barus { alpha: 2.2e-8 };
    let barus = ReynoldsSolver::new(problem).unwrap().solve(&state, None).unwrap();
    assert!(roelands.load_capacity < barus.load_capacity && roelands.load_capacity > q.load_capacity);
    assert!((roelands.load_capacity / barus.load_capacity - 1.0).abs() < 0.01);
}

#[test]
fn piezoviscous_film_beyond_its_limit_is_an_error() {
    // Iso-viscous peak 215 MPa at eps = 0.9 against 1/alpha = 45 MPa: no rigid solution.
    let mut problem = rb_problem(1.0);
    problem.lubricant.pressure_viscosity = PressureViscosity::Barus { alpha: 2.2e-8 };
    let mut solver = ReynoldsSolver::new(problem).unwrap();
    match solver.solve(&JournalState::steady(0.9, 0.0, SPEEDS), None) {
        Err(ReynoldsError::NotConverged { iterations, .. }) => assert!(iterations > 0),
        other => panic!("expected NotConverged, got {other:?}"),
    }
}

#[test]
fn warm_starts() {
    for cavitation in [Cavitation::SwiftStieber, Cavitation::MassConserving] {
        let mut problem = rb_problem(1.0);
        problem.cavitation = cavitation;
        let mut solver = ReynoldsSolver::new(problem).unwrap();
        let state = JournalState::steady(0.6, 0.0, SPEEDS);
        let cold = solver.solve(&state, None).unwrap();
        let again = solver.solve(&state, Some(&cold.field)).unwrap();
        assert_eq!(again.convergence.sweeps, 1);
        assert!((again.load_capacity / cold.load_capacity - 1.0).abs() < 1e-6);
        let near = solver.solve(&JournalState::steady(0.62, 0.1, SPEEDS), None).unwrap();
        let warm = solver.solve(&state, Some(&near.field)).unwrap();
        println!(
            "{cavitation:?}: cold {} sweeps, warm from a neighbouring state {} sweeps",
            cold.convergence.sweeps, warm.convergence.sweeps
        );
        assert!(warm.convergence.sweeps < cold.convergence.sweeps);
        assert!((warm.load_capacity / cold.load_capacity - 1.0).abs() < 1e-5);
    }
    // A field of another grid is refused.
    let mut coarse = rb_problem(1.0);
    coarse.grid.n_theta = 60;
    let other = ReynoldsSolver::new(coarse).unwrap().solve(&JournalState::steady(0.5, 0.0, SPEEDS), None).unwrap();
    let mut solver = ReynoldsSolver::new(rb_problem(1.0)).unwrap();
    assert!(matches!(
        solver.solve(&JournalState::steady(0.5, 0.0, SPEEDS), Some(&other.field)),
        Err(ReynoldsError::InvalidInput(_))
    ));
}

#[test]
fn invalid_inputs_are_errors() {
    let mut solver = ReynoldsSolver::new(rb_problem(1.0)).unwrap();
    for eps in [1.0, 1.5, -0.1, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            solver.solve(&JournalState::steady(eps, 0.0, SPEEDS), None),
            Err(ReynoldsError::EccentricityOutOfRange(_))
        ));
    }
    let state = JournalState { line_of_centres_rate: f64::NAN, ..JournalState::steady(0.5, 0.0, SPEEDS) };
    assert!(matches!(solver.solve(&state, None), Err(ReynoldsError::InvalidInput(_))));
    let mut bad = rb_problem(1.0);
    bad.geometry.radial_clearance = 0.0;
    assert!(matches!(ReynoldsSolver::new(bad), Err(ReynoldsError::InvalidInput(_))));
    let mut bad = rb_problem(1.0);
    bad.grid.n_z = 7;
    assert!(matches!(ReynoldsSolver::new(bad), Err(ReynoldsError::InvalidInput(_))));
    // A grid beyond `GridSettings::MAX_NODES` is refused before anything is allocated.
    let mut bad = rb_problem(1.0);
    bad.grid = GridSettings { n_theta: 65536, n_z: 65536, use_symmetry: true };
    assert!(matches!(ReynoldsSolver::new(bad), Err(ReynoldsError::InvalidInput(_))));
    let mut bad = rb_problem(1.0);
    bad.supply = Supply::None;
    bad.cavitation = Cavitation::MassConserving;
    assert!(matches!(ReynoldsSolver::new(bad), Err(ReynoldsError::InvalidInput(_))));
    let mut bad = rb_problem(1.0);
    bad.supply = Supply::Hole(SupplyHole { angle: 0.0, axial_position: 0.03, diameter: 0.004, pressure: 1e5 });
    assert!(matches!(ReynoldsSolver::new(bad), Err(ReynoldsError::InvalidInput(_))));
    let mut bad = rb_problem(1.0);
    bad.solver.relaxation = Some(2.0);
    assert!(matches!(ReynoldsSolver::new(bad), Err(ReynoldsError::InvalidInput(_))));
    // Too few sweeps: an error with the iterations and a finite residual, never NaN.
    let mut short = rb_problem(1.0);
    short.solver.max_sweeps = 5;
    let mut solver = ReynoldsSolver::new(short).unwrap();
    match solver.solve(&JournalState::steady(0.5, 0.0, SPEEDS), None) {
        Err(ReynoldsError::NotConverged { iterations, residual, .. }) => {
            assert_eq!(iterations, 5);
            assert!(residual.is_finite() && residual > 0.0);
        }
        other => panic!("expected NotConverged, got {other:?}"),
    }
    // Loads the film cannot carry.
    let mut solver = ReynoldsSolver::new(rb_problem(1.0)).unwrap();
    assert!(matches!(solver.solve_for_load([0.0, -1e12], SPEEDS, None), Err(ReynoldsError::LoadTooHigh { .. })));
    assert!(matches!(solver.solve_for_load([f64::NAN, 0.0], SPEEDS, None), Err(ReynoldsError::InvalidInput(_))));
}

#[test]
fn equilibrium_recovers_the_journal_position() {
    let hole = Supply::Hole(SupplyHole { angle: 0.5 * PI, axial_position: 0.0, diameter: 0.005, pressure: 2e5 });
    for (supply, cavitation) in [
        (Supply::MaxFilmLine { pressure: 0.0 }, Cavitation::SwiftStieber),
        (Supply::MaxFilmLine { pressure: 0.0 }, Cavitation::MassConserving),
        (hole, Cavitation::SwiftStieber),
        (hole, Cavitation::MassConserving),
    ] {
        let mut problem = rb_problem(1.0);
        problem.supply = supply;
        problem.cavitation = cavitation;
        let mut solver = ReynoldsSolver::new(problem).unwrap();
        for (eps, psi) in [(0.05, -1.0), (0.6, -0.6), (0.95, 0.4)] {
            let target = solver.solve(&JournalState::steady(eps, psi, SPEEDS), None).unwrap();
            let load = [-target.force[0], -target.force[1]];
            let eq = solver.solve_for_load(load, SPEEDS, None).unwrap();
            let found = eq.solution.state;
            println!(
                "{supply:?} {cavitation:?} eps {eps}: found eps {:.6} psi {:.6} in {} iterations, {} film solves, residual {:.1e}",
                found.eccentricity_ratio, found.line_of_centres_angle, eq.iterations, eq.film_solves, eq.residual
            );
            assert!((found.eccentricity_ratio - eps).abs() < 1e-4 * (1.0 - eps).max(0.05), "eps {eps}");
            assert!(grid::wrap_angle(found.line_of_centres_angle - psi).abs() < 1e-3, "psi {psi}");
            assert!(eq.residual < 1e-4);
            // Warm-started from the answer, a slightly different load takes few iterations.
            let nudged = [load[0] * 1.02, load[1] * 1.02];
            let again = solver.solve_for_load(nudged, SPEEDS, Some(&eq.solution)).unwrap();
            assert!(again.iterations <= 4, "{} iterations", again.iterations);
        }
    }
}

#[test]
fn centre_velocity_balances_the_load() {
    for cavitation in [Cavitation::FullFilm, Cavitation::SwiftStieber, Cavitation::MassConserving] {
        let mut problem = rb_problem(1.0);
        problem.cavitation = cavitation;
        let mut solver = ReynoldsSolver::new(problem).unwrap();
        let (eps, psi) = (0.6, -0.4);
        // The load of the steady film at this position: zero centre velocity.
        let steady = solver.solve(&JournalState::steady(eps, psi, SPEEDS), None).unwrap();
        let load = [-steady.force[0], -steady.force[1]];
        let v = solver.solve_centre_velocity(eps, psi, SPEEDS, load, None).unwrap();
        let scale = 0.02 * SPEEDS.journal * problem.geometry.radial_clearance;
        assert!(v.eccentricity_rate.abs() < 1e-4 * scale && v.line_of_centres_rate.abs() < 1e-4 * SPEEDS.journal);
        // No load: half-speed whirl (no wedge) and no squeeze.
        let free = solver.solve_centre_velocity(eps, psi, SPEEDS, [0.0, 0.0], None).unwrap();
        assert!((free.line_of_centres_rate / (0.5 * SPEEDS.journal) - 1.0).abs() < 1e-6);
        assert!(free.eccentricity_rate.abs() < 1e-9);
        // Twice the steady load: the film force is homogeneous in (U_m, e_dot) without supply
        // pressure, so it is carried by doubling U_m: psi_dot = -omega/2, no squeeze.
        let double = [2.0 * load[0], 2.0 * load[1]];
        let v = solver.solve_centre_velocity(eps, psi, SPEEDS, double, None).unwrap();
        assert!((v.line_of_centres_rate / (-0.5 * SPEEDS.journal) - 1.0).abs() < 1e-4, "{v:?}");
        assert!(v.eccentricity_rate.abs() < 1e-4 * scale);
        // Twice the load, turned 30 deg against the rotation: the film at the velocity found
        // carries it.
        let turn = -PI / 6.0;
        let heavy = [double[0] * turn.cos() - double[1] * turn.sin(), double[0] * turn.sin() + double[1] * turn.cos()];
        let v = solver.solve_centre_velocity(eps, psi, SPEEDS, heavy, None).unwrap();
        let check = JournalState {
            eccentricity_rate: v.eccentricity_rate,
            line_of_centres_rate: v.line_of_centres_rate,
            ..JournalState::steady(eps, psi, SPEEDS)
        };
        let film = solver.solve(&check, None).unwrap();
        let residual = (film.force[0] + heavy[0]).hypot(film.force[1] + heavy[1]) / heavy[0].hypot(heavy[1]);
        println!(
            "{cavitation:?}: twice the steady load needs e_dot {:.4e} m/s, psi_dot {:.3} rad/s; {} Newton iterations, \
             {} film and {} linear solves; residual {residual:.1e}",
            v.eccentricity_rate, v.line_of_centres_rate, v.iterations, v.film_solves, v.linear_solves
        );
        assert!(residual < 1e-4);
        // Warm-started from the answer: converged at once.
        let again = solver.solve_centre_velocity(eps, psi, SPEEDS, heavy, Some(&v)).unwrap();
        assert_eq!(again.iterations, 0);
        if cavitation == Cavitation::FullFilm {
            assert_eq!(v.iterations, 1, "linear problem: one Newton step");
        }
    }
}

#[test]
fn squeeze_film_matches_the_short_bearing() {
    // Pure squeeze of a short full-film bearing (no rotation): F_r = -mu e_dot L^3 R I / c^3,
    // I = int cos^2 / (1 + eps cos)^3 = pi (1 + 2 eps^2) / (1 - eps^2)^(5/2).
    let mut problem = rb_problem(1.0 / 16.0);
    problem.cavitation = Cavitation::FullFilm;
    let g = problem.geometry;
    let mut solver = ReynoldsSolver::new(problem).unwrap();
    let still = Speeds { journal: 0.0, housing: 0.0 };
    for eps in [0.2, 0.5, 0.8] {
        let squeeze = PI * (1.0 + 2.0 * eps * eps) / (1.0 - eps * eps).powf(2.5);
        let coefficient = 0.02 * g.length.powi(3) * g.radius * squeeze / g.radial_clearance.powi(3);
        let e_dot = 1e-4;
        let psi: f64 = 0.3;
        // Load pushing the journal outward along the line of centres.
        let load = coefficient * e_dot;
        let v = solver.solve_centre_velocity(eps, psi, still, [load * psi.cos(), load * psi.sin()], None).unwrap();
        println!(
            "squeeze eps {eps}: e_dot {:.5e} (short bearing {e_dot:e}), psi_dot {:.2e}",
            v.eccentricity_rate, v.line_of_centres_rate
        );
        assert!((v.eccentricity_rate / e_dot - 1.0).abs() < 0.03, "eps {eps}");
        assert!((v.line_of_centres_rate * eps * g.radial_clearance).abs() < 1e-6 * e_dot);
    }
}

#[test]
fn solver_is_send_and_sync() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<ReynoldsSolver>();
    assert_send_sync::<FilmSolution>();
    assert_send_sync::<CentreVelocitySolution>();
}

#[test]
fn centre_state_round_trip() {
    let s = JournalState::from_centre([3e-6, -4e-6], [1e-3, 2e-3], 1e-5, SPEEDS);
    assert!((s.eccentricity_ratio - 0.5).abs() < 1e-12);
    let p = s.centre_position(1e-5);
    let v = s.centre_velocity(1e-5);
    assert!((p[0] - 3e-6).abs() < 1e-18 && (p[1] + 4e-6).abs() < 1e-18);
    assert!((v[0] - 1e-3).abs() < 1e-15 && (v[1] - 2e-3).abs() < 1e-15);
    let centred = JournalState::from_centre([0.0, 0.0], [0.0, 1e-3], 1e-5, SPEEDS);
    assert_eq!(centred.eccentricity_rate, 1e-3);
    assert!((centred.line_of_centres_angle - 0.5 * PI).abs() < 1e-15);
}

/// Best (least disturbed) wall time per call of `f` over batches, s.
fn best_time(batches: usize, per_batch: usize, mut f: impl FnMut() -> usize) -> (f64, usize) {
    let mut best = f64::INFINITY;
    let mut count = 0;
    for _ in 0..batches {
        let t0 = std::time::Instant::now();
        for _ in 0..per_batch {
            count = f();
        }
        best = best.min(t0.elapsed().as_secs_f64() / per_batch as f64);
    }
    (best, count)
}

#[test]
fn timing_printout() {
    // Printed with --nocapture, never asserted (performance belongs in benchmarks). Meaningful
    // in a release build only.
    let (batches, per_batch) = if cfg!(debug_assertions) { (1, 1) } else { (20, 10) };
    println!("timing at the default grid, L/D = 1 (best of {batches} batches of {per_batch}):");
    for cavitation in [Cavitation::SwiftStieber, Cavitation::MassConserving] {
        let mut problem = rb_problem(1.0);
        problem.cavitation = cavitation;
        let mut solver = ReynoldsSolver::new(problem).unwrap();
        for eps in [0.3, 0.6, 0.9] {
            let state = JournalState::steady(eps, 0.3, SPEEDS);
            let (cold, sweeps) =
                best_time(batches, per_batch, || solver.solve(&state, None).unwrap().convergence.sweeps);
            let near = solver.solve(&JournalState::steady(eps - 0.01, 0.3, SPEEDS), None).unwrap();
            let (warm, warm_sweeps) =
                best_time(batches, per_batch, || solver.solve(&state, Some(&near.field)).unwrap().convergence.sweeps);
            let exact = solver.solve(&state, None).unwrap();
            let (restart, one) =
                best_time(batches, per_batch, || solver.solve(&state, Some(&exact.field)).unwrap().convergence.sweeps);
            println!(
                "  {cavitation:?} eps {eps}: cold {:.0} us ({sweeps} sweeps); warm from eps - 0.01 {:.0} us ({warm_sweeps}); \
                 from its own solution {:.0} us ({one})",
                cold * 1e6,
                warm * 1e6,
                restart * 1e6
            );
        }
    }
    let mut solver = ReynoldsSolver::new(rb_problem(1.0)).unwrap();
    let (t, iterations) = best_time(batches, per_batch.div_ceil(5), || {
        solver.solve_for_load([0.0, -2e4], SPEEDS, None).unwrap().film_solves
    });
    println!("  load equilibrium from cold (W = 20 kN): {:.0} us, {iterations} film solves", t * 1e6);
    let start = solver.solve_for_load([0.0, -2e4], SPEEDS, None).unwrap().solution;
    let (t, solves) = best_time(batches, per_batch, || {
        solver.solve_for_load([1e3, -2.05e4], SPEEDS, Some(&start)).unwrap().film_solves
    });
    println!("  load equilibrium warm-started (load changed 5 %): {:.0} us, {solves} film solves", t * 1e6);
    let load = [5e3, -3e4];
    let (t, solves) = best_time(batches, per_batch.div_ceil(5), || {
        let v = solver.solve_centre_velocity(0.6, -0.4, SPEEDS, load, None).unwrap();
        v.film_solves + v.linear_solves
    });
    println!("  centre velocity from cold: {:.0} us, {solves} film + linear solves", t * 1e6);
    let previous = solver.solve_centre_velocity(0.6, -0.4, SPEEDS, load, None).unwrap();
    let (t, solves) = best_time(batches, per_batch, || {
        let v = solver.solve_centre_velocity(0.605, -0.39, SPEEDS, [5.1e3, -3.02e4], Some(&previous)).unwrap();
        v.film_solves + v.linear_solves
    });
    println!("  centre velocity warm-started (next time step): {:.0} us, {solves} film + linear solves", t * 1e6);
}
