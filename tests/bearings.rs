//! The bearing calculator against the Raimondi & Boyd table (data/raimondi_boyd_ld1.csv,
//! Swift-Stieber, L/D = 1) and the fidelities against each other on the same steady loads.

use tribograph::study::bearing::{solve, BearingCase, CalcFidelity, CalcSupply, Given};

fn case(fidelity: CalcFidelity, width: f64, given: Given) -> BearingCase {
    BearingCase {
        fidelity,
        diameter: 0.05,
        width,
        clearance: 25e-6,
        viscosity: 0.01,
        speed: 3000.0 * std::f64::consts::PI / 30.0,
        given,
        jfo: false,
        supply: CalcSupply::MaxFilmLine,
    }
}

#[test]
fn hd_reproduces_raimondi_boyd_at_the_default_grid() {
    let table = include_str!("../data/raimondi_boyd_ld1.csv");
    let mut rows = 0;
    for line in table.lines().filter(|l| !l.starts_with('#') && !l.starts_with("eps")) {
        let v: Vec<f64> = line.split(',').map(|x| x.trim().parse().unwrap()).collect();
        let (eps, s, phi, rcf, q) = (v[0], v[1], v[2], v[3], v[4]);
        if eps > 0.9 {
            continue;
        }
        let r = solve(&case(CalcFidelity::Hd, 0.05, Given::Eccentricity(eps))).unwrap();
        let (rad, c, n) = (0.025, 25e-6, 50.0);
        assert!(((r.sommerfeld - s) / s).abs() < 0.02, "eps {eps}: S {} vs {s}", r.sommerfeld);
        assert!((r.attitude_deg - phi).abs() < 1.0, "eps {eps}: phi {} vs {phi}", r.attitude_deg);
        let f_var = r.friction_coefficient * rad / c;
        assert!(((f_var - rcf) / rcf).abs() < 0.03, "eps {eps}: (R/c)f {f_var} vs {rcf}");
        let q_var = r.flow_m3_per_s / (rad * c * n * 0.05);
        assert!(((q_var - q) / q).abs() < 0.05, "eps {eps}: Q {q_var} vs {q}");
        rows += 1;
    }
    assert_eq!(rows, 6);
}

#[test]
fn an_inverse_solve_finds_the_eccentricity_of_a_load() {
    let forward = solve(&case(CalcFidelity::Hd, 0.05, Given::Eccentricity(0.7))).unwrap();
    let inverse = solve(&case(CalcFidelity::Hd, 0.05, Given::Load(forward.load_n))).unwrap();
    assert!(inverse.converged);
    assert!((inverse.eccentricity - 0.7).abs() < 1e-3, "{}", inverse.eccentricity);
}

/// For a short bearing (L/D = 1/8) the 2D solver approaches the Ocvirk closed form that `qss`
/// and `map` use; at L/D = 1 the short-bearing theory overestimates the load, as it must.
#[test]
fn hd_qss_and_map_agree_for_a_short_bearing() {
    for eps in [0.3, 0.6, 0.8] {
        let hd = solve(&case(CalcFidelity::Hd, 0.00625, Given::Eccentricity(eps))).unwrap();
        let qss = solve(&case(CalcFidelity::Qss, 0.00625, Given::Eccentricity(eps))).unwrap();
        let map = solve(&case(CalcFidelity::Map, 0.00625, Given::Eccentricity(eps))).unwrap();
        assert_eq!(qss, BearingReportEq(map.clone()).with_fidelity(qss.fidelity));
        assert!((hd.load_n / qss.load_n - 1.0).abs() < 0.08, "eps {eps}: hd {} vs Ocvirk {}", hd.load_n, qss.load_n);
        assert!(
            (hd.attitude_deg - qss.attitude_deg).abs() < 2.0,
            "eps {eps}: {} vs {}",
            hd.attitude_deg,
            qss.attitude_deg
        );
        let long_hd = solve(&case(CalcFidelity::Hd, 0.05, Given::Eccentricity(eps))).unwrap();
        let long_qss = solve(&case(CalcFidelity::Qss, 0.05, Given::Eccentricity(eps))).unwrap();
        assert!(long_qss.load_n > long_hd.load_n);
    }
}

struct BearingReportEq(tribograph::study::bearing::BearingReport);

impl BearingReportEq {
    fn with_fidelity(mut self, f: CalcFidelity) -> tribograph::study::bearing::BearingReport {
        self.0.fidelity = f;
        self.0
    }
}

#[test]
fn bad_bearing_input_is_an_error() {
    assert!(solve(&case(CalcFidelity::Hd, 0.05, Given::Eccentricity(1.0))).unwrap_err().contains("[0, 1)"));
    let mut c = case(CalcFidelity::Qss, 0.05, Given::Load(1000.0));
    c.clearance = 1e-3;
    assert!(solve(&c).unwrap_err().contains("small against the radius"));
}

#[test]
fn the_bearing_command_prints_json() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tribograph"))
        .args([
            "bearing",
            "--fidelity",
            "hd",
            "--diameter",
            "50mm",
            "--width",
            "50mm",
            "--clearance",
            "25um",
            "--viscosity",
            "0.01Pa.s",
            "--speed",
            "3000rpm",
            "--eccentricity",
            "0.6",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "eccentricity",
        "attitude_deg",
        "load_N",
        "sommerfeld",
        "friction_coefficient",
        "friction_torque_Nm",
        "pmax_Pa",
        "flow_m3_per_s",
        "side_flow_m3_per_s",
        "min_film_thickness_m",
        "iterations",
        "converged",
    ] {
        assert!(v.get(key).is_some(), "{key} missing: {v}");
    }
    assert!((v["sommerfeld"].as_f64().unwrap() / 0.121 - 1.0).abs() < 0.02);
}

fn run_md13(overrides: &[&str]) -> tribograph::study::RunResult {
    use tribograph::model::{load, LoadOptions, ModelSource};
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("library/engines/volvo_md13.yaml");
    let options =
        LoadOptions { overrides: overrides.iter().map(|s| s.to_string()).collect(), ..LoadOptions::default() };
    let model = load(&ModelSource::File(path), &options).unwrap();
    let op = model.operating_point.to_runtime();
    tribograph::study::run(&model, op).unwrap_or_else(|e| panic!("{overrides:?}: {e}"))
}

/// Cycle extremes and mean of a trace column.
fn trace_stats(r: &tribograph::study::RunResult, name: &str) -> (f64, f64, f64) {
    let t = r.trace(name).unwrap_or_else(|| panic!("{name} not in the trace"));
    let min = t.iter().cloned().fold(f64::INFINITY, f64::min);
    let max = t.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    (min, max, t.iter().sum::<f64>() / t.len() as f64)
}

/// The MD13 cyl1 big end at 1200 rpm with the transient mass-conserving (JFO) film: the run
/// that failed with the quasi-steady JFO film (at 42 deg crank its force has two branches at
/// the same centre velocity, the load in the gap) completes, and on the same loads it is
/// compared with Swift-Stieber (docs/validation.md). Printed with `--nocapture`.
#[test]
fn jfo_big_end_completes_on_the_md13_and_compares_with_swift_stieber() {
    // The feed of docs/engine-data.md note B3 (a mass-conserving film lives on it).
    let base = [
        "cyl1/big_end.fidelity=hd",
        "simulation.step=1deg",
        "cyl1/big_end.supply_groove_width=5mm",
        "cyl1/big_end.supply_pressure=4bar",
    ];
    let jfo = run_md13(&[base[0], base[1], base[2], base[3], "cyl1/big_end.cavitation=jfo"]);
    let ss = run_md13(&[base[0], base[1], base[2], base[3], "cyl1/big_end.cavitation=swift_stieber"]);
    assert!(jfo.summary.converged && ss.summary.converged, "{:?}", jfo.summary.warnings);
    let mut rows = Vec::new();
    for output in ["min_film_thickness", "friction_power", "peak_pressure"] {
        let name = format!("cyl1/big_end.{output}");
        let (a, b) = (trace_stats(&jfo, &name), trace_stats(&ss, &name));
        println!(
            "{output}: jfo min {:.4e} max {:.4e} mean {:.4e}; swift_stieber min {:.4e} max {:.4e} mean {:.4e}",
            a.0, a.1, a.2, b.0, b.1, b.2
        );
        rows.push((a, b));
    }
    let (film, power, peak) = (rows[0], rows[1], rows[2]);
    // Same loads, same bearing: the two cavitation models differ by where the film is
    // ruptured and refilled, not by orders of magnitude.
    assert!(film.0 .0 > 0.0 && film.0 .0 < 40e-6, "{film:?}");
    assert!((film.0 .0 / film.1 .0 - 1.0).abs() < 0.5, "min film {film:?}");
    assert!((power.0 .2 / power.1 .2 - 1.0).abs() < 0.3, "mean friction power {power:?}");
    assert!((peak.0 .1 / peak.1 .1 - 1.0).abs() < 0.5, "peak pressure {peak:?}");
}

/// The transient JFO film is bit-identical for one and two threads (the seven mains fan out).
#[test]
fn jfo_mains_are_bit_identical_for_one_and_two_threads() {
    let set = [
        "main*.fidelity=hd",
        "main*.cavitation=jfo",
        "simulation.step=2deg",
        "simulation.max_cycles=2",
        "main*.supply_groove_width=5mm",
        "main*.supply_pressure=4bar",
    ];
    let one = run_md13(&[set[0], set[1], set[2], set[3], set[4], set[5], "simulation.threads=1"]);
    let two = run_md13(&[set[0], set[1], set[2], set[3], set[4], set[5], "simulation.threads=2"]);
    assert_eq!(one.raw.trace.len(), two.raw.trace.len());
    assert!(one.raw.trace.iter().zip(&two.raw.trace).all(|(a, b)| a.to_bits() == b.to_bits()));
}
