//! Criterion benchmarks of whole-engine cases: one operating point of the Volvo MD13 (load,
//! build and compile excluded, then included), the MD13 with its bearings at map (13 and all 19)
//! and at hd, one `map` bearing step per mobility, the build of one hd mobility table, one hd
//! steady solve and one warm-started hd step, and the single-cylinder demo.

use criterion::{criterion_group, criterion_main, Criterion};
use tribograph::model::{load, LoadOptions, ModelSource, DEFAULT_MODEL};
use tribograph::study;

fn md13_operating_point(c: &mut Criterion) {
    tribograph_components::link();
    let model = load(&ModelSource::Embedded(DEFAULT_MODEL.into()), &LoadOptions::default()).expect("MD13 loads");
    let op = model.operating_point.to_runtime();
    c.bench_function("md13_operating_point_1200rpm", |b| {
        b.iter(|| study::run(&model, op).expect("runs"));
    });
    c.bench_function("md13_load_and_check", |b| {
        b.iter(|| {
            let m = load(&ModelSource::Embedded(DEFAULT_MODEL.into()), &LoadOptions::default()).expect("loads");
            study::check(&m).expect("checks")
        });
    });
}

fn md13_bearing_fidelities(c: &mut Criterion) {
    let options = LoadOptions {
        overrides: vec!["main*.fidelity=map".into(), "cyl*/big_end.fidelity=map".into()],
        ..LoadOptions::default()
    };
    let model = load(&ModelSource::Embedded(DEFAULT_MODEL.into()), &options).expect("MD13 loads");
    let op = model.operating_point.to_runtime();
    c.bench_function("md13_operating_point_map_bearings", |b| {
        b.iter(|| study::run(&model, op).expect("runs"));
    });
    // All 19 bearings (mains, big ends, pins) at map, short-bearing and hd-table mobility.
    for mobility in ["short_bearing", "hd_table"] {
        let options = LoadOptions {
            overrides: vec![
                "main*.fidelity=map".into(),
                "cyl*/big_end.fidelity=map".into(),
                "cyl*/pin.fidelity=map".into(),
                format!("main*.mobility={mobility}"),
                format!("cyl*/big_end.mobility={mobility}"),
                format!("cyl*/pin.mobility={mobility}"),
            ],
            library_dir: None,
            ..Default::default()
        };
        let model = load(&ModelSource::Embedded(DEFAULT_MODEL.into()), &options).expect("MD13 loads");
        let op = model.operating_point.to_runtime();
        c.bench_function(&format!("md13_operating_point_19_bearings_map_{mobility}"), |b| {
            b.iter(|| study::run(&model, op).expect("runs"));
        });
    }
}

/// One MD13 operating point with the mains and big ends at hd (pins: a journal that does not
/// turn has no hd wedge; they stay at their model fidelity). About 10 s an iteration here.
fn md13_hd_bearings(c: &mut Criterion) {
    let options = LoadOptions {
        overrides: vec!["main*.fidelity=hd".into(), "cyl*/big_end.fidelity=hd".into()],
        library_dir: None,
        ..Default::default()
    };
    let model = load(&ModelSource::Embedded(DEFAULT_MODEL.into()), &options).expect("MD13 loads");
    let op = model.operating_point.to_runtime();
    c.bench_function("md13_operating_point_hd_bearings", |b| {
        b.iter(|| study::run(&model, op).expect("runs"));
    });
}

/// One hd step inside a cycle: the centre-velocity solve warm-started from the previous step's
/// solution, the journal moved by one 0.5 deg step of a whirling orbit (MD13 main bearing
/// geometry, 48 x 8 grid, Swift-Stieber).
fn hd_warm_step(c: &mut Criterion) {
    use tribograph_components::physics::reynolds::{
        BearingGeometry, BearingProblem, GridSettings, ReynoldsSolver, Speeds,
    };
    let geometry = BearingGeometry { radius: 0.054, length: 0.037, radial_clearance: 45e-6 };
    let mut problem = BearingProblem::plain(geometry, 0.0119);
    problem.grid = GridSettings { n_theta: 48, n_z: 8, use_symmetry: true };
    let mut solver = ReynoldsSolver::new(problem).expect("solver");
    let speeds = Speeds { journal: 125.7, housing: 0.0 };
    let at = |k: usize| {
        let a = (k as f64 * 0.5).to_radians();
        (0.7 + 0.1 * a.sin(), -1.2 + 0.05 * a, [2.0e4 * a.cos(), -4.0e4 - 1.0e4 * a.sin()])
    };
    let (e0, psi0, w0) = at(0);
    let mut warm = solver.solve_centre_velocity(e0, psi0, speeds, w0, None).expect("solves");
    let mut k = 1;
    c.bench_function("hd_warm_started_step_48x8", |b| {
        b.iter(|| {
            let (e, psi, w) = at(k % 720);
            k += 1;
            warm = solver.solve_centre_velocity(e, psi, speeds, w, Some(&warm)).expect("solves");
        })
    });
}

fn hd_steady_solve(c: &mut Criterion) {
    use tribograph::study::bearing::{solve, BearingCase, CalcFidelity, CalcSupply, Given};
    let case = BearingCase {
        fidelity: CalcFidelity::Hd,
        diameter: 0.05,
        width: 0.05,
        clearance: 25e-6,
        viscosity: 0.01,
        speed: 3000.0 * std::f64::consts::PI / 30.0,
        given: Given::Eccentricity(0.6),
        jfo: true,
        supply: CalcSupply::MaxFilmLine,
    };
    c.bench_function("hd_steady_solve_jfo_90x16", |b| b.iter(|| solve(&case).expect("solves")));
    let ss = BearingCase { jfo: false, ..case };
    c.bench_function("hd_steady_solve_swift_stieber_90x16", |b| b.iter(|| solve(&ss).expect("solves")));
}

/// One `map` journal-bearing step as the simulator runs it: `compute` and `derivatives` at the
/// step start and at the Heun predictor state (two evaluations), MD13 main-bearing geometry
/// under a rotating 20-60 kN load, for each mobility.
fn map_bearing_step(c: &mut Criterion) {
    use std::sync::Arc;
    use tribograph_components::block::{
        BlockSpec, BuildContext, EngineMode, Inputs, OperatingPoint, Outputs, StepContext,
    };
    use tribograph_components::physics::oil::{grade, Oil};
    let oil = Arc::new(grade("SAE 15W-40").expect("grade"));
    let oils = move |name: &str| -> Option<Arc<Oil>> { (name == "oil").then(|| oil.clone()) };
    let read = |_: &str| -> Result<String, String> { Err("no data".into()) };
    let speed = 125.66;
    let operating_point = OperatingPoint { speed, oil_temperature: 363.15, mode: EngineMode::Motored, load: 1.0 };
    for mobility in ["short_bearing", "booker", "hd_table"] {
        let yaml = format!(
            "type: journal_bearing\nfidelity: map\nmobility: {mobility}\ndiameter: 108 mm\nwidth: 37 mm\nclearance: 45 um\n"
        );
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(&yaml).expect("spec");
        let ctx = BuildContext { block_name: "main1", operating_point, strokes: 4, oils: &oils, read_data: &read };
        let mut block = spec.build(&ctx).expect("builds");
        let iface = block.interface().clone();
        let widths = |ports: &[tribograph_components::block::Port]| -> Vec<usize> {
            ports.iter().scan(0, |o, p| Some(std::mem::replace(o, *o + p.quantity.width()))).collect()
        };
        let (in_offsets, out_offsets) = (widths(&iface.inputs), widths(&iface.outputs));
        let n_out: usize = iface.outputs.iter().map(|p| p.quantity.width()).sum();
        let mut values = vec![0.0; n_out];
        let step_angle = 0.5f64.to_radians();
        let mut x = [0.1, -0.6];
        let mut k = 1usize;
        c.bench_function(&format!("map_bearing_step_{mobility}"), |b| {
            b.iter(|| {
                let theta = (k % 1440) as f64 * step_angle;
                let w = 4.0e4 + 2.0e4 * (2.0 * theta).cos();
                let inputs = [w * theta.sin(), -w * theta.cos(), speed, 0.0, 0.0, f64::NAN, f64::NAN];
                let step = StepContext {
                    time: k as f64 * step_angle / speed,
                    crank_angle: theta,
                    cycle_angle: 4.0 * std::f64::consts::PI,
                    step_angle,
                    step_time: step_angle / speed,
                    cycle: 1,
                    step: k % 1440,
                    operating_point,
                };
                let mut dx = [0.0; 2];
                let mut dx2 = [0.0; 2];
                for (state, rate) in [(x, &mut dx), ([x[0] + 1e-4, x[1] - 1e-4], &mut dx2)] {
                    let ins = Inputs::new(&inputs, &in_offsets);
                    block
                        .compute(0, &step, &state, ins, &mut Outputs::new(&mut values, &out_offsets))
                        .expect("computes");
                    block.derivatives(&step, &state, Inputs::new(&inputs, &in_offsets), rate).expect("rate");
                }
                let h = step.step_time;
                x = [x[0] + 0.5 * h * (dx[0] + dx2[0]), x[1] + 0.5 * h * (dx[1] + dx2[1])];
                k += 1;
                values[1]
            })
        });
    }
}

/// Building the hd mobility table of one L/D (the MD13 main bearing's, 37 / 108) on the default
/// 48 x 8 grid, uncached: rows in parallel over the rayon pool.
fn hd_mobility_table_build(c: &mut Criterion) {
    use tribograph_components::physics::mobility_table::HdMobilityTable;
    use tribograph_components::physics::reynolds::GridSettings;
    let grid = GridSettings { n_theta: 48, n_z: 8, use_symmetry: true };
    c.bench_function("hd_mobility_table_build_48x8", |b| {
        b.iter(|| HdMobilityTable::build(37.0 / 108.0, grid).expect("builds"))
    });
}

fn single_cylinder(c: &mut Criterion) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/models/single_cylinder.yaml");
    let model = load(&ModelSource::File(path), &LoadOptions::default()).expect("loads");
    let op = model.operating_point.to_runtime();
    c.bench_function("single_cylinder_operating_point", |b| {
        b.iter(|| study::run(&model, op).expect("runs"));
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = md13_operating_point, md13_bearing_fidelities, map_bearing_step, hd_mobility_table_build, hd_steady_solve, hd_warm_step, single_cylinder
}
criterion_group! {
    name = slow;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(60));
    targets = md13_hd_bearings
}
criterion_main!(benches, slow);
