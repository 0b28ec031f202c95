//! Tests of the piston skirt: the duty-parameter hand values and spec errors, and the mixed
//! skirt on the MD13 crank, stepped like the simulator through motored and loaded cycles.

use std::f64::consts::PI;

use super::*;
use crate::block::BlockSpec;
use crate::physics::kinematics::{mechanism_loads, SliderCrank, TwoMassRod};
use crate::test_support::{motored_pressure, sae_15w40_a, BlockStepper, TestBuild};

/// The skirt built with the oil of the hand values ([`sae_15w40_a`]) as `oil`.
fn skirt(yaml: &str) -> TestBuild {
    TestBuild::new(yaml).name("cyl1/skirt").oil("oil", sae_15w40_a())
}

/// The skirt, built and ready to step (1e-4 s steps at the harness's 125 rad/s).
fn stepper(yaml: &str) -> BlockStepper {
    skirt(yaml).stepper(0.0125)
}

/// Step once with velocity, side thrust, oil temperature; returns (force, power).
fn run(s: &mut BlockStepper, velocity: f64, thrust: f64, oil_temperature: f64) -> (f64, f64) {
    let inputs = [velocity, thrust, oil_temperature, 0.0, 0.0, 0.0];
    let values = s.step(&inputs, &inputs);
    assert!(values[2..9].iter().all(|v| v.is_nan()) && values[9] == 0.0);
    (values[0], values[1])
}

fn eta() -> f64 {
    sae_15w40_a().viscosity(363.15)
}

#[test]
fn heavy_thrust_follows_004_eq_6() {
    let mut b = stepper(TYPE.example);
    assert_eq!(b.block.default_group(), Some(FrictionGroup::PowerCylinder));
    let (f, p) = run(&mut b, 10.0, -20_000.0, f64::NAN);
    let expected = 5.0 * (20_000.0 * eta() * 10.0 * 0.055).sqrt();
    assert!((f + expected).abs() < 1e-9, "{f} vs {expected}");
    assert!((p - expected * 10.0).abs() < 1e-7);
    // It is above the Petroff floor here.
    assert!(expected > eta() * 10.0 * PI * 0.0655 * 0.055 / 40e-6);
}

#[test]
fn no_thrust_gives_the_full_clearance_shear() {
    let mut b = stepper(TYPE.example);
    let (f, p) = run(&mut b, -6.0, 0.0, f64::NAN);
    // Both sides of 90 deg: A = pi (bore/2) L_s.
    let expected = eta() * 6.0 * PI * 0.0655 * 0.055 / 40e-6;
    assert!((f - expected).abs() < 1e-9, "{f} vs {expected}");
    assert!((p - 6.0 * expected).abs() < 1e-8 && p > 0.0);
}

#[test]
fn dead_centre_and_temperature() {
    let mut b = stepper(TYPE.example);
    assert_eq!(run(&mut b, 0.0, 5000.0, f64::NAN), (0.0, 0.0));
    let (cold, _) = run(&mut b, 5.0, 5000.0, 313.15);
    let (hot, _) = run(&mut b, 5.0, 5000.0, f64::NAN);
    assert!(cold.abs() > hot.abs());
}

#[test]
fn parameters_change_the_result_as_the_formula_says() {
    let yaml = "type: piston_skirt\nbore: 100 mm\nskirt_length: 40 mm\nskirt_arc: 60 deg\nclearance: 30 um\n\
                skirt_coefficient: 4\nskirt_exponent: 0.6\n";
    let mut b = stepper(yaml);
    let e = eta();
    let (f, _) = run(&mut b, 8.0, 3000.0, f64::NAN);
    let hydro = 4.0 * (e * 8.0 * 0.04f64).powf(0.6) * 3000f64.powf(0.4);
    let floor = e * 8.0 * (2.0 * PI / 3.0 * 0.05 * 0.04) / 30e-6;
    assert!((f + hydro.max(floor)).abs() < 1e-9, "{f} {hydro} {floor}");
}

#[test]
fn rejects_bad_specs() {
    for (yaml, param) in [
        ("type: piston_skirt\nbore: 100 mm\nskirt_length: 40 mm\nclearance: 0.6 mm\n", "clearance"),
        ("type: piston_skirt\nbore: 100 mm\nskirt_length: 0 mm\nclearance: 30 um\n", "skirt_length"),
        ("type: piston_skirt\nbore: 100 mm\nskirt_length: 40 mm\nclearance: 30 um\nskirt_arc: 200 deg\n", "skirt_arc"),
        (
            "type: piston_skirt\nbore: 100 mm\nskirt_length: 40 mm\nclearance: 30 um\nskirt_exponent: 2\n",
            "skirt_exponent",
        ),
        ("type: piston_skirt\nbore: 100 mm\nskirt_length: 40 mm\nclearance: 30 um\noil: castor\n", "oil"),
    ] {
        let e = skirt(yaml).error();
        assert_eq!(e.param.as_deref(), Some(param), "{yaml}");
        assert!(e.valid.is_some());
    }
    let spec: Box<dyn BlockSpec> = serde_yaml::from_str(TYPE.example).unwrap();
    assert_eq!(spec.oil_ref(), Some("oil"));
}

#[test]
fn schema_lists_the_parameters() {
    let schema = (TYPE.schema)(&mut schemars::SchemaGenerator::default());
    let text = serde_json::to_string(&schema).unwrap();
    assert!(text.contains("\"skirt_length\""), "{text}");
    assert!(text.contains("\"skirt_arc\""), "{text}");
    assert!(text.contains("\"clearance\""), "{text}");
}

// ---- fidelity mixed ------------------------------------------------------------------

/// The MD13 skirt of 001 app. A (55 mm, 90 deg pads, pin 21 mm below the skirt top) with an
/// ASSUMED barrel and ovality (001 fig 8.11 gives no numbers): a 15 um barrel with its crown
/// at the pin's height (offset -6.5 mm from the skirt's middle), so that the pin force meets
/// the film without a couple, and 0.2 mm ovality.
fn md13_skirt(extra: &str) -> String {
    format!(
        "type: piston_skirt\nfidelity: mixed\nbore: 131.01 mm\nskirt_length: 55 mm\nskirt_arc: 90 deg\n\
         clearance: 20 um\nskirt_top_above_pin: 21 mm\nprofile: {{type: parabolic, crown_height: 15 um, \
         offset: -6.5 mm}}\novality: 0.2 mm\npiston_mass: 3557 g\npin_mass: 1515 g\n{extra}"
    )
}

/// One cycle's trace.
struct Trace {
    angle: Vec<f64>,
    velocity: Vec<f64>,
    position: Vec<f64>,
    outputs: Vec<Vec<f64>>,
    names: Vec<String>,
    step_time: f64,
}

impl Trace {
    fn series(&self, name: &str) -> Vec<f64> {
        let i = self.names.iter().position(|n| n == name).unwrap_or_else(|| panic!("no output {name}"));
        self.outputs.iter().map(|o| o[i]).collect()
    }
    fn mean(&self, name: &str) -> f64 {
        let s = self.series(name);
        s.iter().sum::<f64>() / s.len() as f64
    }
}

/// `cycles` cycles of the MD13 crank (r = 79 mm, l = 267.5 mm, piston group 5.166 kg, rod
/// 5.73 kg) at `rpm`, the con-rod's side thrust and gas force as inputs, stepping like the
/// simulator; the last cycle's trace.
fn simulate(yaml: &str, rpm: f64, cycles: usize, step_deg: f64, pressure_scale: f64) -> Trace {
    let crank = SliderCrank::new(0.079, 0.2675, 0.0).unwrap();
    let rod = TwoMassRod::new(5.73, 0.2675, 0.07796);
    let area = PI / 4.0 * 0.13101f64.powi(2);
    let omega = rpm * PI / 30.0;
    let steps = (720.0 / step_deg).round() as usize;
    let step_angle = 4.0 * PI / steps as f64;
    let mut stepper = BlockStepper::new(skirt(yaml).build(), omega, step_angle);
    let names: Vec<String> = stepper.block.interface().outputs.iter().map(|p| p.name.clone()).collect();
    let step_time = stepper.step_time();
    let mut trace = Trace { angle: vec![], velocity: vec![], position: vec![], outputs: vec![], names, step_time };
    for cycle in 0..cycles {
        for step in 0..steps {
            let th = step as f64 * step_angle;
            let motion = crank.motion(th, omega, 0.0);
            let gas = (motored_pressure(&crank, th, pressure_scale) - 1e5) * area;
            let loads = mechanism_loads(&motion, 5.166, rod, -gas);
            let inputs = [motion.piston_velocity, loads.side_thrust, f64::NAN, gas, motion.piston_acceleration, 0.0];
            let values = stepper.step(&inputs, &inputs).to_vec();
            assert!(stepper.x.iter().all(|v| v.is_finite()), "state {:?} at {th}", stepper.x);
            if cycle + 1 == cycles {
                trace.angle.push(th.to_degrees());
                trace.velocity.push(motion.piston_velocity);
                trace.position.push(motion.piston_position);
                trace.outputs.push(values);
            }
        }
    }
    assert!(stepper.block.take_warnings().is_empty());
    trace
}

fn from_dead_centre(a: f64) -> f64 {
    let r = a.rem_euclid(180.0);
    r.min(180.0 - r)
}

#[test]
fn mixed_needs_its_geometry_and_checks_it() {
    let no_pin = "type: piston_skirt\nfidelity: mixed\nbore: 131 mm\nskirt_length: 55 mm\nclearance: 20 um\n";
    assert_eq!(skirt(no_pin).error().param.as_deref(), Some("skirt_top_above_pin"));
    // A skirt clearance the lands do not allow.
    let e = skirt(&md13_skirt("land_clearance: 15 um\n")).error();
    assert_eq!(e.param.as_deref(), Some("clearance"));
    assert!(e.message.contains("lands") && e.valid.as_deref().unwrap().contains("15 um"), "{e:?}");
    assert!(skirt(&md13_skirt("land_clearance: 160 um\n")).try_build().is_ok());
    for (extra, param) in [
        ("pin_offset: 20 mm\n", "pin_offset"),
        ("anti_thrust_arc: 190 deg\n", "anti_thrust_arc"),
        ("axial_intervals: 2\n", "axial_intervals"),
        ("piston_inertia: -1 kg.m2\n", "piston_inertia"),
    ] {
        assert_eq!(skirt(&md13_skirt(extra)).error().param.as_deref(), Some(param), "{extra}");
    }
    let bad_ovality = md13_skirt("").replace("ovality: 0.2 mm", "ovality: -1 um");
    assert_eq!(skirt(&bad_ovality).error().param.as_deref(), Some("ovality"));
    let table = md13_skirt("").replace(
        "profile: {type: parabolic, crown_height: 15 um, offset: -6.5 mm}",
        "profile: {type: table, points: [[0 mm, 10 um], [30 mm, 0 um], [20 mm, 5 um]]}",
    );
    assert_eq!(skirt(&table).error().param.as_deref(), Some("profile.points"));
    let b = skirt(&md13_skirt("")).build();
    assert_eq!(b.interface().states.len(), 4);
    assert!(matches!(b.cost(), Cost::Micros(us) if us > 0.0));
    // The new fields round-trip and stay out of a duty-parameter spec's YAML.
    let spec: Box<dyn BlockSpec> = serde_yaml::from_str(&md13_skirt("")).unwrap();
    let printed = serde_yaml::to_string(&spec).unwrap();
    assert!(printed.contains("skirt_top_above_pin"), "{printed}");
    let plain: Box<dyn BlockSpec> = serde_yaml::from_str(TYPE.example).unwrap();
    assert!(!serde_yaml::to_string(&plain).unwrap().contains("piston_mass"));
}

/// Over a motored MD13 cycle: finite, the friction opposes the motion, the energy of the
/// friction force on the piston path equals the friction power's integral, the piston
/// crosses its clearance (thrust side changes) and tilts, the film is thinnest about firing
/// TDC.
#[test]
fn mixed_cycle_energy_and_secondary_motion() {
    let t = simulate(&md13_skirt(""), 1200.0, 3, 1.0, 1.0);
    let force = t.series("friction_force");
    let power = t.series("friction_power");
    for k in 0..force.len() {
        assert!(t.outputs[k].iter().all(|v| v.is_finite()), "{} deg: {:?}", t.angle[k], t.outputs[k]);
        assert!(force[k] * t.velocity[k] <= 1e-9, "{} deg", t.angle[k]);
    }
    // Work of the friction force on the piston path, y = -piston_position (trapezoid in
    // position), against the time integral of the power.
    let n = force.len();
    let mut path_work = 0.0;
    for k in 0..n {
        let k1 = (k + 1) % n;
        let dy = -(t.position[k1] - t.position[k]);
        path_work -= 0.5 * (force[k] + force[k1]) * dy;
    }
    let power_work: f64 = power.iter().sum::<f64>() * t.step_time;
    assert!(((path_work - power_work) / power_work).abs() < 2e-3, "{path_work} vs {power_work}");
    let top = t.series("eccentricity_top");
    let bottom = t.series("eccentricity_bottom");
    let (lo, hi) = (top.iter().cloned().fold(f64::MAX, f64::min), top.iter().cloned().fold(f64::MIN, f64::max));
    assert!(lo < 0.0 && hi > 0.0, "the piston crosses its clearance: {lo} .. {hi}");
    assert!(top.iter().chain(&bottom).all(|e| e.abs() < 20e-6 + 15e-6 + 100e-6));
    let tilt = t.series("tilt");
    assert!(tilt.iter().any(|v| v.abs() > 1e-5), "the piston tilts");
    // Thinnest in the quarter cycle about firing TDC, where the gas side thrust peaks.
    let film = t.series("min_film");
    let k_min = (0..n).min_by(|&a, &b| film[a].total_cmp(&film[b])).unwrap();
    let from_firing_tdc = t.angle[k_min].min(720.0 - t.angle[k_min]);
    assert!(from_firing_tdc < 90.0, "thinnest at {} deg", t.angle[k_min]);
}

/// Fired-like loads (three times the motored pressure rise): the film is thinnest near
/// firing TDC, and so is any asperity contact; friction rises with speed; the
/// duty-parameter fidelity on the same loads is of the same order.
#[test]
fn mixed_trends_and_comparison_with_duty_parameter() {
    let fired = simulate(&md13_skirt(""), 1200.0, 3, 1.0, 3.0);
    let film = fired.series("min_film");
    let n = film.len();
    let k_min = (0..n).min_by(|&a, &b| film[a].total_cmp(&film[b])).unwrap();
    assert!(from_dead_centre(fired.angle[k_min]) < 45.0, "thinnest at {} deg", fired.angle[k_min]);
    let contact = fired.series("contact_force");
    let k_contact = (0..n).max_by(|&a, &b| contact[a].total_cmp(&contact[b])).unwrap();
    if contact[k_contact] > 0.0 {
        assert!(from_dead_centre(fired.angle[k_contact]) < 45.0, "contact at {} deg", fired.angle[k_contact]);
    }
    let slow = simulate(&md13_skirt(""), 800.0, 2, 2.0, 1.0).mean("friction_power");
    let fast = simulate(&md13_skirt(""), 2000.0, 2, 2.0, 1.0).mean("friction_power");
    assert!(fast > slow, "{fast} vs {slow}");
    let duty_yaml = "type: piston_skirt\nbore: 131.01 mm\nskirt_length: 55 mm\nclearance: 20 um\n";
    let duty = simulate(duty_yaml, 1200.0, 1, 1.0, 1.0).mean("friction_power");
    let mixed = simulate(&md13_skirt(""), 1200.0, 3, 1.0, 1.0).mean("friction_power");
    eprintln!("MD13 skirt 1200 rpm motored: duty_parameter {duty:.1} W, mixed {mixed:.1} W");
    assert!(mixed > 0.2 * duty && mixed < 5.0 * duty, "{mixed} vs {duty}");
}
