//! Tests of the empirical whole-engine block: PNH term by term, Chen-Flynn and
//! Schwarzmeier-Reulein against their closed forms, validation errors.

use super::*;
use crate::block::{BlockSpec, BuildError, EngineMode, OperatingPoint};
use crate::physics::empirical::{FollowerType, ValvetrainMechanism};
use crate::physics::oil::{grade, LinearDensity, Vogel};
use crate::test_support::TestBuild;

const DEG_C: f64 = 273.15;

fn op() -> OperatingPoint {
    OperatingPoint {
        speed: 2500.0 * PI / 30.0,
        oil_temperature: DEG_C + 90.0,
        mode: EngineMode::Motored,
        load: 1.0,
    }
}

/// An oil whose high-shear kinematic viscosity at 90 degC is the PNH reference, 10.6 cSt: the
/// 10W-30 Vogel temperature law of 003 app. A.2 (theta1 869.72, theta2 104.4 degC) with k
/// chosen for 10.6 cSt at 90 degC, and no shear thinning.
fn reference_oil() -> Oil {
    Oil {
        name: "PNH reference 10W-30".into(),
        vogel: Vogel { k: 10.6e-6 / (869.72f64 / 194.4).exp(), theta1: 869.72, theta2: 104.4 },
        density: LinearDensity { rho_ref: 870.0, t_ref: 288.15, alpha: 6.5e-4 },
        high_shear_ratio: 1.0,
        pressure_viscosity: 2.2e-8,
    }
}

fn build_full(yaml: &str, oil: Oil, strokes: u32) -> Result<Box<dyn Block>, BuildError> {
    TestBuild::new(yaml).name("friction").operating_point(op()).strokes(strokes).oil("oil", oil).try_build()
}

fn build(yaml: &str) -> Result<Box<dyn Block>, BuildError> {
    build_full(yaml, reference_oil(), 4)
}

fn build_err(yaml: &str) -> BuildError {
    TestBuild::new(yaml).name("friction").operating_point(op()).oil("oil", reference_oil()).error()
}

/// Inputs in port order; NaN = open.
#[derive(Clone, Copy)]
struct In {
    crank_speed: f64,
    oil_temperature: f64,
    peak_pressure: f64,
    intake_pressure: f64,
    mean_effective_pressure: f64,
    liner_temperature: f64,
}

fn at(rpm: f64) -> In {
    In {
        crank_speed: rpm * PI / 30.0,
        oil_temperature: f64::NAN,
        peak_pressure: f64::NAN,
        intake_pressure: f64::NAN,
        mean_effective_pressure: f64::NAN,
        liner_temperature: f64::NAN,
    }
}

fn try_run(block: &mut dyn Block, i: In) -> Result<Vec<(String, f64)>, BlockError> {
    let inputs = [
        i.crank_speed,
        i.oil_temperature,
        i.peak_pressure,
        i.intake_pressure,
        i.mean_effective_pressure,
        i.liner_temperature,
    ];
    let iface = block.interface().clone();
    assert_eq!(iface.inputs.len(), inputs.len());
    let offsets: Vec<usize> = (0..inputs.len()).collect();
    let out_offsets: Vec<usize> = (0..iface.outputs.len()).collect();
    let mut values = vec![f64::NAN; iface.outputs.len()];
    let ctx = StepContext {
        time: 0.0,
        crank_angle: 0.0,
        cycle_angle: 4.0 * PI,
        step_angle: 0.01,
        step_time: 1e-4,
        cycle: 0,
        step: 0,
        operating_point: op(),
    };
    let mut outputs = Outputs::new(&mut values, &out_offsets);
    block.compute(0, &ctx, &[], Inputs::new(&inputs, &offsets), &mut outputs)?;
    Ok(iface.outputs.iter().map(|p| p.name.clone()).zip(values).collect())
}

fn run(block: &mut dyn Block, i: In) -> impl Fn(&str) -> f64 {
    let out = try_run(block, i).unwrap();
    move |name: &str| out.iter().find(|(n, _)| n == name).unwrap_or_else(|| panic!("no output {name}")).1
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn example_with_the_reference_oil_has_unit_scaling_and_the_physics_fmep() {
    let mut b = build(TYPE.example).unwrap();
    assert_eq!(b.default_group(), None);
    let groups: Vec<_> = b.interface().friction_outputs().iter().map(|&o| b.interface().outputs[o].group).collect();
    assert_eq!(groups, FrictionGroup::ALL.map(Some).to_vec());
    let out = run(b.as_mut(), at(2500.0));
    // The reference oil at 90 degC: sqrt(10.6/10.6) = 1 (003 eq 4).
    assert!((out("viscosity_scaling") - 1.0).abs() < 1e-12, "{}", out("viscosity_scaling"));
    // The physics terms with the example's engine at wide open throttle (p_i = p_a).
    let engine = PnhEngine {
        bore: 0.0902,
        stroke: 0.1058,
        cylinders: 8.0,
        main_bearings: 5.0,
        main_bearing_diameter: 0.0675,
        main_bearing_length: 0.020,
        rod_bearings: 8.0,
        rod_bearing_diameter: 0.053,
        rod_bearing_length: 0.017,
        camshaft_bearings: 10.0,
        intake_valves_per_cylinder: 1.0,
        exhaust_valves_per_cylinder: 1.0,
        intake_valve_diameter: 0.0445,
        exhaust_valve_diameter: 0.034,
        max_valve_lift: 0.010,
        compression_ratio: 9.0,
        valvetrain: ValvetrainMechanism::SohcDirectActing.constants(),
        follower: FollowerType::Flat,
        ring_tension_ratio: 1.0,
        roughness_constant: 1.0,
    };
    let omega = 2500.0 * PI / 30.0;
    let t = pnh_fmep(
        &engine,
        &PnhOperatingPoint {
            crank_speed: omega,
            intake_pressure: 101_325.0,
            ambient_pressure: 101_325.0,
            viscosity_scaling: out("viscosity_scaling"),
        },
    );
    // P = fmep V_d n / 2 with V_d = pi/4 0.0902^2 0.1058 8 m3 and n = 2500/60 rev/s.
    let vd = PI / 4.0 * 0.0902f64.powi(2) * 0.1058 * 8.0;
    let power = |fmep: f64| fmep * vd * (2500.0 / 60.0) / 2.0;
    for (name, fmep_name, fmep) in [
        ("crankshaft", "fmep_crankshaft", t.crankshaft()),
        ("power_cylinder", "fmep_reciprocating", t.reciprocating()),
        ("valvetrain", "fmep_valvetrain", t.valvetrain()),
        ("auxiliaries", "fmep_auxiliaries", t.auxiliaries),
    ] {
        assert!(rel(out(fmep_name), fmep) < 1e-12, "{fmep_name}");
        assert!(rel(out(name), power(fmep)) < 1e-12, "{name}: {} vs {}", out(name), power(fmep));
    }
    assert!(rel(out("fmep_gas_loading"), t.gas_loading()) < 1e-12);
    assert!(rel(out("fmep_total"), t.friction()) < 1e-12);
    assert!(rel(out("pumping_mep"), t.pumping()) < 1e-12);
    assert_eq!(t.intake_manifold, 0.0);
    assert!(rel(out("drag_torque"), power(t.friction()) / omega) < 1e-12);
    assert!(rel(out("mean_piston_speed"), 2.0 * 0.1058 * 2500.0 / 60.0) < 1e-12);
    // A plausible magnitude for a warm 5.4 l at 2500 rpm: 60-120 kPa of friction.
    assert!((60e3..120e3).contains(&out("fmep_total")), "{}", out("fmep_total"));
}

#[test]
fn pnh_reads_oil_temperature_and_intake_pressure_inputs() {
    let mut b = build_full(TYPE.example, grade("SAE 10W-30").unwrap(), 4).unwrap();
    // 10W-30 of 003 app. A.2 at 90 degC: sqrt(9.350775/10.6) = 0.9392276 (physics test).
    let hot = run(b.as_mut(), at(2000.0));
    assert!((hot("viscosity_scaling") - 0.9392276287965682).abs() < 1e-12);
    // At 20 degC (input): sqrt(115.92103/10.6) = 3.306954.
    let cold = run(b.as_mut(), In { oil_temperature: DEG_C + 20.0, ..at(2000.0) });
    assert!((cold("viscosity_scaling") - 3.306954233555587).abs() < 1e-9);
    assert!(cold("fmep_total") > 1.5 * hot("fmep_total"));
    // Part throttle: the manifold vacuum enters pumping, gas loading falls with p_i/p_a.
    let throttled = run(b.as_mut(), In { intake_pressure: 50e3, ..at(2000.0) });
    // Pumping: the vacuum p_a - p_i plus the valve and exhaust terms, which go with (p_i/p_a)^2
    // (003 eqs 12-13) from their wide-open-throttle values.
    let ratio: f64 = 50e3 / 101_325.0;
    let expected = (101_325.0 - 50e3) + hot("pumping_mep") * ratio * ratio;
    assert!(rel(throttled("pumping_mep"), expected) < 1e-12);
    assert!(rel(throttled("fmep_gas_loading"), hot("fmep_gas_loading") * 50e3 / 101_325.0) < 1e-12);
    // Neither pumping nor anything else is friction power beyond the four groups.
    let sum: f64 = ["crankshaft", "power_cylinder", "valvetrain", "auxiliaries"].iter().map(|g| hot(g)).sum();
    assert!(rel(hot("drag_torque") * 2000.0 * PI / 30.0, sum) < 1e-12);
}

const CHEN_FLYNN: &str = "type: empirical_engine
model: chen_flynn
bore: 131 mm
stroke: 158 mm
cylinders: 6
chen_flynn:
  constant: 0.4 bar
  peak_pressure_factor: 0.005
  piston_speed_factor: 100
  piston_speed_squared_factor: 20
  peak_pressure: 180 bar
";

#[test]
fn chen_flynn_reports_its_total_in_one_group() {
    let mut b = build(CHEN_FLYNN).unwrap();
    let out = run(b.as_mut(), at(1300.0));
    // 001 ch 4.1.1 on the MD13 (physics test): 40000 + 0.005 * 1.8e7 + 100 * 6.846667
    // + 20 * 6.846667^2 = 131622.2036 Pa, all in power_cylinder (default total_group).
    let fmep = 131622.20355555555;
    assert!(rel(out("fmep_total"), fmep) < 1e-12);
    assert!(rel(out("fmep_reciprocating"), fmep) < 1e-12);
    let vd = PI / 4.0 * 0.131f64.powi(2) * 0.158 * 6.0;
    let power = fmep * vd * (1300.0 / 60.0) / 2.0;
    assert!(rel(out("power_cylinder"), power) < 1e-12);
    for g in ["crankshaft", "valvetrain", "auxiliaries"] {
        assert_eq!(out(g), 0.0, "{g}");
    }
    assert!(out("pumping_mep").is_nan() && out("viscosity_scaling").is_nan() && out("fmep_gas_loading").is_nan());
    // The input wins over the parameter: 150 bar instead of 180 bar is 0.005 * 30 bar less.
    let lower = run(b.as_mut(), In { peak_pressure: 150e5, ..at(1300.0) });
    assert!((lower("fmep_total") - (fmep - 0.005 * 30e5)).abs() < 1e-6);
    // Another group, and a two-stroke engine (one revolution per cycle: twice the power).
    let yaml = CHEN_FLYNN.replace("cylinders: 6\n", "cylinders: 6\ntotal_group: crankshaft\n");
    let mut b2 = build_full(&yaml, reference_oil(), 2).unwrap();
    let out2 = run(b2.as_mut(), at(1300.0));
    assert!(rel(out2("crankshaft"), 2.0 * power) < 1e-12);
    assert_eq!(out2("power_cylinder"), 0.0);
    // No oil needed.
    let spec: Box<dyn BlockSpec> = serde_yaml::from_str(CHEN_FLYNN).unwrap();
    assert_eq!(spec.oil_ref(), None);
}

#[test]
fn chen_flynn_without_a_peak_pressure_fails_at_run_time() {
    let yaml = CHEN_FLYNN.replace("  peak_pressure: 180 bar\n", "");
    let mut b = build(&yaml).unwrap();
    let e = try_run(b.as_mut(), at(1300.0)).unwrap_err();
    assert!(e.message.contains("peak_pressure"), "{}", e.message);
    assert!(try_run(b.as_mut(), In { peak_pressure: 150e5, ..at(1300.0) }).is_ok());
}

const SCHWARZMEIER_REULEIN: &str = "type: empirical_engine
model: schwarzmeier_reulein
bore: 131 mm
stroke: 158 mm
cylinders: 6
schwarzmeier_reulein:
  reference_fmep: 1.5 bar
  reference_speed: 1200 rpm
  reference_mean_effective_pressure: 10 bar
  reference_oil_temperature: 90 degC
  reference_liner_temperature: 120 degC
  bearing_diameter: 108 mm
  c1: 2.0e8
  c2: 300
  c3: 4.0e7
  c4: 1.0e-4
  c5: 5
  c6: 150
  mean_effective_pressure: 15 bar
  liner_temperature: 130 degC
";

#[test]
fn schwarzmeier_reulein_matches_the_physics_and_its_reference_point() {
    let mut b = build(SCHWARZMEIER_REULEIN).unwrap();
    // The physics test's operating point: 1800 rpm, 15 bar, oil 373.15 K, liner 403.15 K:
    // fmep = 236508.5588 Pa (hand values there).
    let out = run(b.as_mut(), In { oil_temperature: DEG_C + 100.0, ..at(1800.0) });
    assert!(rel(out("fmep_total"), 236508.55881000758) < 1e-9, "{}", out("fmep_total"));
    assert!(rel(out("fmep_reciprocating"), out("fmep_total")) < 1e-15);
    // At the reference point (inputs override the parameters) it gives fmep_x.
    let reference = run(
        b.as_mut(),
        In {
            oil_temperature: DEG_C + 90.0,
            mean_effective_pressure: 10e5,
            liner_temperature: DEG_C + 120.0,
            ..at(1200.0)
        },
    );
    assert!(rel(reference("fmep_total"), 1.5e5) < 1e-12, "{}", reference("fmep_total"));
    // The first point's liner, 403.15 K, lies outside the 293-400 K of the model: one warning,
    // raised once.
    let warnings = b.take_warnings();
    assert_eq!(warnings.len(), 1);
    assert!(warnings[0].message.contains("403.15"), "{}", warnings[0].message);
    try_run(b.as_mut(), In { oil_temperature: DEG_C + 5.0, ..at(1200.0) }).unwrap();
    assert!(b.take_warnings().is_empty());
    // A fresh block warns for a cold oil.
    let mut cold = build(SCHWARZMEIER_REULEIN).unwrap();
    try_run(cold.as_mut(), In { oil_temperature: DEG_C + 5.0, liner_temperature: DEG_C + 90.0, ..at(1200.0) })
        .unwrap();
    assert_eq!(cold.take_warnings().len(), 1);
}

#[test]
fn schwarzmeier_reulein_liner_defaults_to_the_oil_and_needs_a_load() {
    let yaml = SCHWARZMEIER_REULEIN.replace("  liner_temperature: 130 degC\n", "");
    let mut b = build(&yaml).unwrap();
    let by_default = run(b.as_mut(), at(1500.0));
    let given = run(b.as_mut(), In { liner_temperature: DEG_C + 90.0, ..at(1500.0) });
    assert_eq!(by_default("fmep_total"), given("fmep_total"));
    let yaml = SCHWARZMEIER_REULEIN.replace("  mean_effective_pressure: 15 bar\n", "");
    let mut b = build(&yaml).unwrap();
    let e = try_run(b.as_mut(), at(1500.0)).unwrap_err();
    assert!(e.message.contains("mean_effective_pressure"), "{}", e.message);
    let e = try_run(b.as_mut(), In { mean_effective_pressure: -1e5, ..at(1500.0) }).unwrap_err();
    assert!(e.message.contains("load >= 0"), "{}", e.message);
}

#[test]
fn stopped_engine_and_negative_friction_are_errors() {
    let mut b = build(TYPE.example).unwrap();
    assert!(try_run(b.as_mut(), at(0.0)).is_err());
    assert!(try_run(b.as_mut(), at(-1000.0)).is_err());
    // Chen-Flynn with a negative constant below its other terms: negative friction.
    let yaml = CHEN_FLYNN.replace("constant: 0.4 bar", "constant: -5 bar");
    let mut b = build(&yaml).unwrap();
    let e = try_run(b.as_mut(), at(1300.0)).unwrap_err();
    assert!(e.message.contains("outside its range"), "{}", e.message);
}

#[test]
fn rejects_bad_specs() {
    for (yaml, param) in [
        (TYPE.example.replace("bore: 90.2 mm", "bore: -90 mm"), "bore"),
        (TYPE.example.replace("cylinders: 8", "cylinders: 0"), "cylinders"),
        (TYPE.example.replace("main_bearings: 5", "main_bearings: 0"), "pnh.main_bearings"),
        (TYPE.example.replace("main_bearing_length: 20 mm", "main_bearing_length: 0 mm"), "pnh.main_bearing_length"),
        (TYPE.example.replace("compression_ratio: 9.0", "compression_ratio: 0.9"), "pnh.compression_ratio"),
        (
            TYPE.example.replace("intake_valve_diameter: 44.5 mm", "intake_valve_diameter: 95 mm"),
            "pnh.intake_valve_diameter",
        ),
        (
            TYPE.example.replace("exhaust_valves_per_cylinder: 1", "exhaust_valves_per_cylinder: 0"),
            "pnh.exhaust_valves_per_cylinder",
        ),
        (TYPE.example.replace("max_valve_lift: 10 mm", "max_valve_lift: -1 mm"), "pnh.max_valve_lift"),
        (format!("{}  ring_tension_ratio: -1\n", TYPE.example), "pnh.ring_tension_ratio"),
        (format!("{}  intake_pressure: 0 bar\n", TYPE.example), "pnh.intake_pressure"),
        (format!("{}  reference_viscosity: 0 cSt\n", TYPE.example), "pnh.reference_viscosity"),
        (
            format!(
                "{}  valvetrain_constants: {{ flat_follower: -1, roller_follower: 0.01, oscillating_hydrodynamic: 0.5, \
                 oscillating_mixed: 10 }}\n",
                TYPE.example
            ),
            "pnh.valvetrain_constants.flat_follower",
        ),
        (TYPE.example.replace("model: pnh", "model: chen_flynn"), "chen_flynn"),
        (format!("{}oil: castor\n", TYPE.example), "oil"),
        (CHEN_FLYNN.replace("peak_pressure: 180 bar", "peak_pressure: -1 bar"), "chen_flynn.peak_pressure"),
        (
            SCHWARZMEIER_REULEIN.replace("reference_speed: 1200 rpm", "reference_speed: 0 rpm"),
            "schwarzmeier_reulein.reference_speed",
        ),
        (
            SCHWARZMEIER_REULEIN.replace("bearing_diameter: 108 mm", "bearing_diameter: 0 mm"),
            "schwarzmeier_reulein.bearing_diameter",
        ),
        (
            SCHWARZMEIER_REULEIN.replace("reference_fmep: 1.5 bar", "reference_fmep: 0 bar"),
            "schwarzmeier_reulein.reference_fmep",
        ),
    ] {
        let e = build_err(&yaml);
        assert_eq!(e.param.as_deref(), Some(param), "{yaml}\n{e:?}");
        assert!(e.valid.is_some(), "{param}");
    }
    // PNH is four-stroke only; the others take two strokes.
    let e = match build_full(TYPE.example, reference_oil(), 2) {
        Ok(_) => panic!("two-stroke pnh built"),
        Err(e) => e,
    };
    assert_eq!(e.param.as_deref(), Some("model"));
    assert!(build_full(SCHWARZMEIER_REULEIN, reference_oil(), 2).is_ok());
    // Unknown fields and models are deserialization errors.
    assert!(serde_yaml::from_str::<Box<dyn BlockSpec>>(&format!("{}  spark: yes\n", TYPE.example)).is_err());
    assert!(
        serde_yaml::from_str::<Box<dyn BlockSpec>>(&TYPE.example.replace("model: pnh", "model: willans")).is_err()
    );
    assert!(serde_yaml::from_str::<Box<dyn BlockSpec>>(
        &TYPE.example.replace("follower: flat", "follower: hydraulic")
    )
    .is_err());
}

#[test]
fn both_model_blocks_may_stay_and_the_model_switches() {
    // The example's pnh block plus a chen_flynn block: switching `model` is one field.
    let cf_block = CHEN_FLYNN.split_once("chen_flynn:\n").unwrap().1;
    let both = format!("{}chen_flynn:\n{cf_block}", TYPE.example);
    assert!(build(&both).is_ok());
    let mut b = build(&both.replace("model: pnh", "model: chen_flynn")).unwrap();
    let out = run(b.as_mut(), at(1300.0));
    assert!(out("viscosity_scaling").is_nan());
    let spec: Box<dyn BlockSpec> = serde_yaml::from_str(TYPE.example).unwrap();
    assert_eq!(spec.oil_ref(), Some("oil"));
}

#[test]
fn roller_followers_and_custom_constants() {
    let roller = TYPE.example.replace("follower: flat", "follower: roller");
    let mut flat = build(TYPE.example).unwrap();
    let mut roll = build(&roller).unwrap();
    let f = run(flat.as_mut(), at(2500.0));
    let r = run(roll.as_mut(), at(2500.0));
    // Flat 200 * 1.2 * 16/846.4 = 4.536862 kPa, roller 0.0076 * 2500 * 16/846.4 = 0.359168 kPa.
    let difference = (4.536862003780718 - 0.35916824196597355) * 1e3;
    assert!((f("fmep_valvetrain") - r("fmep_valvetrain") - difference).abs() < 1e-6);
    // Constants given explicitly replace the table's.
    let custom = format!(
        "{}  valvetrain_constants: {{ flat_follower: 400, roller_follower: 0.0076, oscillating_hydrodynamic: 0.5, \
         oscillating_mixed: 10.7 }}\n",
        TYPE.example
    );
    let mut c = build(&custom).unwrap();
    let out = run(c.as_mut(), at(2500.0));
    assert!((out("fmep_valvetrain") - f("fmep_valvetrain") - 4.536862003780718e3).abs() < 1e-6);
}

#[test]
fn schema_and_yaml_round_trip() {
    let mut generator = schemars::SchemaGenerator::default();
    let schema = (TYPE.schema)(&mut generator);
    let text = serde_json::to_string(&schema).unwrap();
    for field in ["\"model\"", "\"pnh\"", "\"chen_flynn\"", "\"schwarzmeier_reulein\"", "\"total_group\""] {
        assert!(text.contains(field), "{field}: {text}");
    }
    // The model blocks' parameters, with their documentation, are in the definitions.
    let definitions = serde_json::to_string(generator.definitions()).unwrap();
    for field in [
        "\"main_bearing_diameter\"",
        "\"valvetrain\"",
        "\"peak_pressure_factor\"",
        "\"reference_fmep\"",
        "10.6 cSt",
    ] {
        assert!(definitions.contains(field), "{field}: {definitions}");
    }
    for yaml in [TYPE.example, CHEN_FLYNN, SCHWARZMEIER_REULEIN] {
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(yaml).unwrap();
        let printed = serde_yaml::to_string(&spec).unwrap();
        assert!(printed.starts_with(&format!("type: {}", TYPE.tag)), "{printed}");
        let again: Box<dyn BlockSpec> = serde_yaml::from_str(&printed).unwrap();
        assert_eq!(serde_yaml::to_string(&again).unwrap(), printed);
    }
}
