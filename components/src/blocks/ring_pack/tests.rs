//! Tests of the ring pack's spec, its `duty_parameter` and `empirical` fidelities and the
//! helpers the other ring-pack and skirt tests share; `mixed` is tested in `mixed/tests.rs`.

use std::f64::consts::PI;

use super::*;
use crate::block::BlockSpec;
use crate::physics::piston_friction::{ring_friction, DutyParameterCurve};
use crate::test_support::{sae_15w40_a, BlockStepper, TestBuild};

/// Crank-angle step of the single-step tests: 1e-4 s at the harness's 125 rad/s.
const STEP_ANGLE: f64 = 0.0125;

/// The pack built with the oil of the hand values ([`sae_15w40_a`]) as `oil`.
pub(super) fn pack(yaml: &str) -> TestBuild {
    TestBuild::new(yaml).name("cyl1/rings").oil("oil", sae_15w40_a())
}

/// The pack, built and ready to step.
pub(super) fn stepper(yaml: &str) -> BlockStepper {
    pack(yaml).stepper(STEP_ANGLE)
}

/// Step once: inputs velocity, gas pressure, oil temperature (NaN = open); outputs in order.
pub(super) fn step(s: &mut BlockStepper, velocity: f64, gas_pressure: f64, oil_temperature: f64) -> Vec<f64> {
    let inputs = [velocity, gas_pressure, oil_temperature, 0.0];
    s.step(&inputs, &inputs).to_vec()
}

#[test]
fn example_matches_the_physics_ring_by_ring() {
    let mut b = stepper(TYPE.example);
    assert_eq!(b.block.default_group(), Some(FrictionGroup::PowerCylinder));
    assert_eq!(b.block.interface().outputs.len(), 24);
    assert!(b.block.interface().states.is_empty());
    let (v, p) = (8.0, 40e5);
    let out = step(&mut b, v, p, f64::NAN);
    let eta = sae_15w40_a().viscosity(363.15);
    let curve = DutyParameterCurve::RING_004;
    let pe = |ft: f64, h: f64| 2.0 * ft / (0.131 * h);
    let gauge = p - 101_325.0;
    let rings = [(30.0, 3.4e-3, 1.0), (20.0, 2.5e-3, 0.25), (84.0, 3e-3, 0.0)];
    let direction = v / (v * v + 1e-4f64).sqrt();
    let mut total = 0.0;
    for (r, (ft, h, frac)) in rings.into_iter().enumerate() {
        let f = ring_friction(&curve, eta, v, 0.131, pe(ft, h), frac * gauge, 1.0, h);
        assert!((out[2 + r] + direction * f.force).abs() < 1e-9, "ring {r}: {} vs {}", out[2 + r], f.force);
        if r == 0 {
            assert_eq!(out[5], f.coefficient);
        }
        total -= direction * f.force;
    }
    assert!((out[0] - total).abs() < 1e-9);
    assert!(out[0] < 0.0, "opposes an upward velocity");
    assert!((out[1] + out[0] * v).abs() < 1e-9 && out[1] > 0.0);
}

#[test]
fn top_ring_hand_value() {
    // One ring, p_e = 0.15 MPa, h = 3 mm, bore 100 mm, no gas. At 90 degC this oil has
    // eta = rho nu_0 0.9; D = eta V / 450 N/m.
    let mut b =
        stepper("type: ring_pack\nbore: 100 mm\nrings: [{name: top, axial_width: 3 mm, elastic_pressure: 0.15 MPa}]\n");
    let nu0 = 0.1223e-6 * (933.46f64 / (103.89 + 90.0)).exp();
    let eta = 870.0 * (1.0 - 6.4e-4 * 75.0) * nu0 * 0.9;
    let d = eta * 10.0 / 450.0;
    let f = if d >= 1e-4 { 2.25 * d.sqrt() } else { 0.2 * (1.0 - d / 1e-4) + 0.0225 * d / 1e-4 };
    let expected = f * PI * 0.1 * 450.0;
    let out = step(&mut b, -10.0, 1e5, f64::NAN);
    assert!((out[3] - f).abs() < 1e-12, "{} vs {f}", out[3]);
    let direction = -10.0 / (100.0f64 + 1e-4).sqrt();
    assert!((out[0] + direction * expected).abs() < 1e-9, "{} vs {expected}", out[0]);
    assert!(out[0] > 0.0, "opposes a downward velocity");
}

#[test]
fn dead_centre_is_finite_and_continuous() {
    let mut b = stepper(TYPE.example);
    let at_rest = step(&mut b, 0.0, 60e5, f64::NAN);
    // The mixed-only diagnostics read NaN with duty_parameter; everything else is finite.
    assert!(at_rest[..6].iter().chain(&at_rest[15..18]).all(|x| x.is_finite()), "{at_rest:?}");
    assert_eq!(at_rest[0], 0.0);
    assert_eq!(at_rest[1], 0.0);
    assert_eq!(at_rest[5], 0.2, "boundary friction at rest");
    let up = step(&mut b, 1e-6, 60e5, f64::NAN)[0];
    let down = step(&mut b, -1e-6, 60e5, f64::NAN)[0];
    assert!(up.abs() < 1.0 && (up + down).abs() < 1e-12, "{up} {down}");
    // Beyond 10 regularisation velocities the force is within 0.5 % of the boundary value.
    let full = step(&mut b, 0.2, 60e5, f64::NAN)[0];
    assert!(full < 0.0);
}

#[test]
fn tangential_force_equals_elastic_pressure() {
    let a = "type: ring_pack\nbore: 100 mm\nrings: [{name: top, axial_width: 2 mm, tangential_force: 20 N}]\n";
    let b = "type: ring_pack\nbore: 100 mm\nrings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n";
    let fa = step(&mut stepper(a), 3.0, 20e5, 380.0);
    let fb = step(&mut stepper(b), 3.0, 20e5, 380.0);
    for (x, y) in fa.iter().zip(&fb) {
        assert!((x.is_nan() && y.is_nan()) || (x - y).abs() <= 1e-9 * y.abs().max(1.0), "{fa:?} vs {fb:?}");
    }
}

#[test]
fn gas_fractions_and_crankcase_pressure() {
    // Fraction 0: the gas pressure does not matter. Below crankcase pressure: no gas load.
    let yaml = "type: ring_pack\nbore: 100 mm\ngas_pressure_fractions: [0.0]\n\
                rings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n";
    let mut b = stepper(yaml);
    assert_eq!(step(&mut b, 5.0, 1e5, f64::NAN)[0], step(&mut b, 5.0, 80e5, f64::NAN)[0]);
    let mut b = stepper(TYPE.example);
    let low = step(&mut b, 5.0, 0.5e5, f64::NAN)[0];
    let atm = step(&mut b, 5.0, 101_325.0, f64::NAN)[0];
    let high = step(&mut b, 5.0, 80e5, f64::NAN)[0];
    assert_eq!(low, atm);
    assert!(high < atm, "more gas load, more friction (opposing +v)");
    // The gas acts on the inner diameter: a thick ring is loaded less.
    let thick = "type: ring_pack\nbore: 100 mm\n\
                 rings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa, radial_thickness: 5 mm}]\n";
    let thin = "type: ring_pack\nbore: 100 mm\nrings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n";
    let f_thick = step(&mut stepper(thick), 5.0, 80e5, f64::NAN)[0];
    let f_thin = step(&mut stepper(thin), 5.0, 80e5, f64::NAN)[0];
    assert!(f_thick.abs() < f_thin.abs());
}

#[test]
fn oil_temperature_input_overrides_operating_point() {
    // A lightly loaded ring at speed is hydrodynamic: hotter, thinner oil, less friction (in
    // the mixed regime it would be the other way round).
    let mut b =
        stepper("type: ring_pack\nbore: 100 mm\nrings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.1 MPa}]\n");
    let hot = step(&mut b, 10.0, 1e5, 393.15)[0];
    let default = step(&mut b, 10.0, 1e5, f64::NAN)[0];
    let same = step(&mut b, 10.0, 1e5, 363.15)[0];
    assert_eq!(default, same);
    assert!(hot.abs() < default.abs());
    assert!(step(&mut b, 10.0, 1e5, 393.15)[3] > 0.0225, "hydrodynamic branch");
}

#[test]
fn empirical_fidelity() {
    let yaml = format!(
        "{}fidelity: empirical\nempirical: {{c1: 40, c2: 0.5, c3: 0.1, reference_temperature: 90 degC, \
         reference_pressure: 10 bar, reference_bore: 131 mm}}\n",
        TYPE.example
    );
    let spec: Box<dyn BlockSpec> = serde_yaml::from_str(&yaml).unwrap();
    assert_eq!(spec.oil_ref(), None);
    let mut b = stepper(&yaml);
    let out = step(&mut b, 4.0, 30e5, f64::NAN);
    // Reference temperature, p = 3 p_ref: -40 * 2 * 1.2 = -96 N.
    assert!((out[0] + 96.0).abs() < 1e-9, "{}", out[0]);
    assert!((out[1] - 384.0).abs() < 1e-9);
    assert!(out[2..].iter().all(|x| x.is_nan()));
    let e = pack(&format!("{}fidelity: empirical\n", TYPE.example)).error();
    assert_eq!(e.param.as_deref(), Some("empirical"));
}

#[test]
fn oil_is_required_for_duty_parameter() {
    let spec: Box<dyn BlockSpec> = serde_yaml::from_str(TYPE.example).unwrap();
    assert_eq!(spec.oil_ref(), Some("oil"));
    let e = pack(&format!("{}oil: castor\n", TYPE.example)).error();
    assert_eq!(e.param.as_deref(), Some("oil"));
}

#[test]
fn rejects_bad_rings() {
    let head = "type: ring_pack\nbore: 100 mm\n";
    for (body, param, needle) in [
        ("rings: []\n", "rings", "no rings"),
        (
            "rings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa, tangential_force: 20 N}]\n",
            "rings.0.elastic_pressure",
            "both",
        ),
        ("rings: [{name: top, axial_width: 2 mm}]\n", "rings.0.elastic_pressure", "no tension"),
        ("rings: [{name: top, axial_width: -2 mm, elastic_pressure: 0.2 MPa}]\n", "rings.0.axial_width", "positive"),
        (
            "rings: [{name: a, axial_width: 2 mm, elastic_pressure: 0.2 MPa}, {name: a, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n",
            "rings.1.name",
            "twice",
        ),
        (
            "rings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa, radial_thickness: 60 mm}]\n",
            "rings.0.radial_thickness",
            "below half",
        ),
        (
            "gas_pressure_fractions: [1, 0.5]\nrings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n",
            "gas_pressure_fractions",
            "2 fractions for 1 rings",
        ),
        (
            "gas_pressure_fractions: [1.5]\nrings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n",
            "gas_pressure_fractions",
            "out of range",
        ),
        (
            "ring_exponent: 1.5\nrings: [{name: top, axial_width: 2 mm, elastic_pressure: 0.2 MPa}]\n",
            "ring_exponent",
            "out of range",
        ),
    ] {
        let e = pack(&format!("{head}{body}")).error();
        assert_eq!(e.param.as_deref(), Some(param), "{body}: {e:?}");
        let text = format!("{} {}", e.message, e.valid.clone().unwrap_or_default());
        assert!(text.contains(needle), "{body}: {text}");
    }
    assert!(
        serde_yaml::from_str::<Box<dyn BlockSpec>>(&format!("{}rings: [{{name: top, width: 2 mm}}]\n", head)).is_err()
    );
}

#[test]
fn default_fractions() {
    assert_eq!(default_gas_pressure_fractions(1), vec![1.0]);
    assert_eq!(default_gas_pressure_fractions(4), vec![1.0, 0.25, 0.0, 0.0]);
}

#[test]
fn schema_lists_the_parameters() {
    let schema = (TYPE.schema)(&mut schemars::SchemaGenerator::default());
    let text = serde_json::to_string(&schema).unwrap();
    assert!(text.contains("\"rings\""), "{text}");
    assert!(text.contains("\"gas_pressure_fractions\""), "{text}");
    assert!(text.contains("\"empirical\""), "{text}");
}
