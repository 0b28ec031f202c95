//! Criterion benchmarks of the power cylinder's high fidelities: one step of the mixed ring
//! pack (MD13 pack: three rings, four lands), one step of the mixed skirt (MD13 skirt, secondary
//! motion), and one MD13 operating point with mixed rings, mixed skirts and map bearings, with
//! and without master/slave phasing. A "step" is what the simulator does per crank step with
//! Heun's method: two `compute`s and one `end_step`.

use std::path::PathBuf;
use std::sync::Arc;

use criterion::{criterion_group, criterion_main, Criterion};
use tribograph::model::{load, LoadOptions, ModelSource};
use tribograph::study;
use tribograph_components::block::{
    Block, BlockSpec, BuildContext, EngineMode, Inputs, OperatingPoint, Outputs, StepContext,
};
use tribograph_components::physics::kinematics::{mechanism_loads, SliderCrank, TwoMassRod};
use tribograph_components::physics::oil::{LinearDensity, Oil, Vogel};

fn operating_point() -> OperatingPoint {
    OperatingPoint {
        speed: 1200.0 * std::f64::consts::PI / 30.0,
        oil_temperature: 363.15,
        mode: EngineMode::Motored,
        load: 1.0,
    }
}

fn build(yaml: &str) -> Box<dyn Block> {
    let spec: Box<dyn BlockSpec> = serde_yaml::from_str(yaml).expect("spec parses");
    // SAE 15W-40 "A" of 003 app. A.2.
    let oil = Arc::new(Oil {
        name: "15W-40".into(),
        vogel: Vogel { k: 0.1223e-6, theta1: 933.46, theta2: 103.89 },
        density: LinearDensity { rho_ref: 870.0, t_ref: 288.15, alpha: 6.4e-4 },
        high_shear_ratio: 0.9,
        pressure_viscosity: 2.0e-8,
    });
    let oils = move |name: &str| -> Option<Arc<Oil>> { (name == "oil").then(|| oil.clone()) };
    let read = |_: &str| -> Result<String, String> { Err("no data".into()) };
    let ctx = BuildContext {
        block_name: "cyl1/bench",
        operating_point: operating_point(),
        strokes: 4,
        oils: &oils,
        read_data: &read,
    };
    spec.build(&ctx).expect("builds")
}

/// Steps a block through an MD13 motored cycle at 0.5 deg, the inputs from `inputs(th)`.
struct Stepper {
    block: Box<dyn Block>,
    x: Vec<f64>,
    values: Vec<f64>,
    offsets: Vec<usize>,
    input_offsets: Vec<usize>,
    step: usize,
}

const STEPS: usize = 1440;

impl Stepper {
    fn new(block: Box<dyn Block>) -> Stepper {
        let mut x = vec![0.0; block.interface().states.len()];
        block.initial_states(&mut x);
        let n_out = block.interface().outputs.len();
        let n_in = block.interface().inputs.len();
        Stepper {
            block,
            x,
            values: vec![0.0; n_out],
            offsets: (0..n_out).collect(),
            input_offsets: (0..n_in).collect(),
            step: 0,
        }
    }

    fn step(&mut self, inputs: &[f64]) {
        let omega = operating_point().speed;
        let step_angle = 4.0 * std::f64::consts::PI / STEPS as f64;
        let ctx = StepContext {
            time: self.step as f64 * step_angle / omega,
            crank_angle: (self.step % STEPS) as f64 * step_angle,
            cycle_angle: 4.0 * std::f64::consts::PI,
            step_angle,
            step_time: step_angle / omega,
            cycle: self.step / STEPS,
            step: self.step % STEPS,
            operating_point: operating_point(),
        };
        for _ in 0..2 {
            let mut out = Outputs::new(&mut self.values, &self.offsets);
            self.block.compute(0, &ctx, &self.x, Inputs::new(inputs, &self.input_offsets), &mut out).expect("computes");
        }
        self.block.end_step(&ctx, &mut self.x, Inputs::new(inputs, &self.input_offsets)).expect("steps");
        self.step += 1;
    }
}

/// MD13 motored state at crank angle `th`: (velocity, position, acceleration, pressure, side
/// thrust, gas force).
fn md13_state(th: f64) -> [f64; 6] {
    let crank = SliderCrank::new(0.079, 0.2675, 0.0).unwrap();
    let m = crank.motion(th, operating_point().speed, 0.0);
    let stroke = crank.stroke();
    let clearance = stroke / 17.0;
    let deg = th.to_degrees().rem_euclid(720.0);
    let p = if (180.0..540.0).contains(&deg) {
        1e5
    } else {
        1e5 * ((stroke + clearance) / (clearance + m.piston_position)).powf(1.35)
    };
    let gas = (p - 1e5) * std::f64::consts::PI / 4.0 * 0.13101f64.powi(2);
    let loads = mechanism_loads(&m, 5.166, TwoMassRod::new(5.73, 0.2675, 0.07796), -gas);
    [m.piston_velocity, m.piston_position, m.piston_acceleration, p, loads.side_thrust, gas]
}

const MD13_RINGS: &str = "type: ring_pack\nfidelity: mixed\nbore: 131.01 mm\nrings:\n  \
    - {name: top, axial_width: 3.38 mm, radial_thickness: 4.70 mm, tangential_force: 40 N}\n  \
    - {name: scraper, axial_width: 2.55 mm, radial_thickness: 4.75 mm, tangential_force: 30 N, profile: {type: taper, angle: 0.75 deg}}\n  \
    - {name: oil_control, axial_width: 2.98 mm, radial_thickness: 3.75 mm, tangential_force: 83.8 N, \
    lands: {land_width: 0.2 mm, land_distance: 1.6 mm}}\n";

const MD13_SKIRT: &str =
    "type: piston_skirt\nfidelity: mixed\nbore: 131.01 mm\nskirt_length: 55 mm\nskirt_arc: 90 deg\n\
    clearance: 20 um\nskirt_top_above_pin: 21 mm\nprofile: {type: parabolic, crown_height: 15 um, offset: -6.5 mm}\n\
    ovality: 0.2 mm\npiston_mass: 3557 g\npin_mass: 1515 g\n";

fn film_steps(c: &mut Criterion) {
    tribograph_components::link();
    let states: Vec<[f64; 6]> =
        (0..STEPS).map(|k| md13_state(k as f64 * 4.0 * std::f64::consts::PI / STEPS as f64)).collect();
    // Ring pack inputs: velocity, gas pressure, oil temperature, piston position.
    let mut rings = Stepper::new(build(MD13_RINGS));
    for s in states.iter().cycle().take(2 * STEPS) {
        rings.step(&[s[0], s[3], f64::NAN, s[1]]);
    }
    let mut k = 0;
    c.bench_function("ring_pack_mixed_step_md13", |b| {
        b.iter(|| {
            let s = states[k % STEPS];
            k += 1;
            rings.step(&[s[0], s[3], f64::NAN, s[1]]);
        })
    });
    // Skirt inputs: velocity, side thrust, oil temperature, gas force, acceleration, ring friction.
    let mut skirt = Stepper::new(build(MD13_SKIRT));
    for s in states.iter().cycle().take(2 * STEPS) {
        skirt.step(&[s[0], s[4], f64::NAN, s[5], s[2], 0.0]);
    }
    let mut k = 0;
    c.bench_function("piston_skirt_mixed_step_md13", |b| {
        b.iter(|| {
            let s = states[k % STEPS];
            k += 1;
            skirt.step(&[s[0], s[4], f64::NAN, s[5], s[2], 0.0]);
        })
    });
}

/// The skirt physics alone at one mid-stroke state of the cycle above: one film evaluation of
/// both pads (as `compute` does), with the squeeze sensitivities (as each Newton iteration
/// does), and one implicit step (the Newton iterations of `end_step`).
fn skirt_physics(c: &mut Criterion) {
    use tribograph_components::physics::asperity::GreenwoodTripp;
    use tribograph_components::physics::piston_dynamics::{
        PistonBody, Skirt, SkirtGeometry, SkirtLoads, SkirtSurfaces,
    };
    use tribograph_components::physics::ring_film::FaceProfile;
    let contact = GreenwoodTripp::from_roughness_parameters(0.89e-6, 0.07, 0.004, 1.3e11).unwrap();
    let mut skirt = Skirt::new(
        SkirtGeometry {
            radius: 0.0655,
            length: 0.055,
            clearance: 20e-6,
            profile: FaceProfile::Parabolic { crown_height: 15e-6, offset: -6.5e-3 },
            ovality: 0.2e-3,
            top_above_pin: 0.021,
            pin_offset: 0.0,
            half_arcs: [std::f64::consts::FRAC_PI_4; 2],
        },
        PistonBody { piston_mass: 3.557, pin_mass: 1.515, inertia: 0.0, cg_above_pin: 0.0 },
        SkirtSurfaces { contact, shear_weight: 0.6, boundary_friction: 0.215, regularisation_velocity: 0.01 },
        16,
        6,
    );
    let s = md13_state(60f64.to_radians());
    let loads = SkirtLoads { side_thrust: s[4], gas_force: s[5], axial_acceleration: s[2], ring_friction: 0.0 };
    let (e, r) = ([5e-6, -3e-6], [1e-4, -1e-4]);
    c.bench_function("skirt_evaluate_both_pads", |b| b.iter(|| skirt.evaluate(e, r, s[0], 0.0117, false).unwrap()));
    c.bench_function("skirt_evaluate_with_damping", |b| b.iter(|| skirt.evaluate(e, r, s[0], 0.0117, true).unwrap()));
    let dt = 0.5f64.to_radians() / operating_point().speed;
    let step = skirt.implicit_step(e, r, dt, s[0], 0.0117, &loads, 0.89e-10, 40).unwrap();
    println!("implicit step: {} Newton iterations, converged {}", step.iterations, step.converged);
    c.bench_function("skirt_implicit_step", |b| {
        b.iter(|| skirt.implicit_step(e, r, dt, s[0], 0.0117, &loads, 0.89e-10, 40).unwrap())
    });
}

fn engines_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("library/engines")
}

/// The library MD13 (its power-cylinder assembly carries the mixed skirt's parameters and wires
/// its optional inputs) with mixed rings and skirts and map bearings.
fn md13_model(extra: &[&str]) -> tribograph::model::Model {
    let mut overrides: Vec<String> =
        ["main*.fidelity=map", "cyl*/big_end.fidelity=map", "cyl*/rings.fidelity=mixed", "cyl*/skirt.fidelity=mixed"]
            .iter()
            .map(|s| s.to_string())
            .collect();
    overrides.extend(extra.iter().map(|s| s.to_string()));
    let source = ModelSource::File(engines_dir().join("volvo_md13.yaml"));
    load(&source, &LoadOptions { overrides, ..LoadOptions::default() }).expect("MD13 loads")
}

fn md13_power_cylinder(c: &mut Criterion) {
    let mut group = c.benchmark_group("md13_mixed_rings_skirts_map_bearings");
    group.sample_size(10);
    for (name, extra) in [("master_slave", vec![]), ("full_solve", vec!["simulation.master_slave=false"])] {
        let model = md13_model(&extra);
        let op = model.operating_point.to_runtime();
        group.bench_function(name, |b| b.iter(|| study::run(&model, op).expect("runs")));
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = skirt_physics, film_steps, md13_power_cylinder
}
criterion_main!(benches);
