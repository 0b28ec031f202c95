//! Bad input beyond the bad models of `tests/bad_models/` (which check every kind of error
//! and its diagnostic): hostile YAML is rejected without a panic, and the fixture the errors
//! are made from is valid and documented.

use tribograph::model::ModelErrorKind;

use crate::common::*;

#[test]
fn the_fixture_itself_is_valid() {
    let model = load_text(&single_cylinder_text()).unwrap();
    tribograph::study::check(&model).unwrap();
}

#[test]
fn the_crankshaft_is_not_a_false_loop() {
    // crank.throw_angle -> rod -> crank.throw_force -> crank.main_load -> main -> crank.drag_torque:
    // three sections of the crankshaft, no loop.
    let model = load_text(&single_cylinder_text()).unwrap();
    let compiled = tribograph::study::check(&model).unwrap();
    assert!(compiled.schedule.stages.len() >= 5);
}

#[test]
fn hostile_yaml_is_rejected_without_panic() {
    let deep = format!("model: x\nengine: {}{}\n", "[".repeat(10_000), "]".repeat(10_000));
    let e = check_error(&deep);
    assert_eq!(e.kind(), ModelErrorKind::Yaml, "{e}");
    assert!(e.message.contains("malformed YAML") || e.message.contains("recursion"), "{e}");
    // Billion laughs.
    let mut bomb = String::from("model: x\nengine: {cylinders: 1, bore: 1, stroke: 1}\nparameters:\n  a: &a [\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\"]\n");
    let names = ["b", "c", "d", "e", "f", "g", "h", "i"];
    let mut prev = "a";
    for n in names {
        bomb.push_str(&format!("  {n}: &{n} [*{p},*{p},*{p},*{p},*{p},*{p},*{p},*{p},*{p}]\n", p = prev));
        prev = n;
    }
    let e = check_error(&bomb);
    assert_eq!(e.kind(), ModelErrorKind::Yaml, "{e}");
    assert!(e.message.contains("malformed YAML"), "{e}");
}

#[test]
fn set_overrides_change_parameters_over_globs() {
    let text = single_cylinder_text();
    let model = load_text_with(&text, &["main*.friction_coefficient=0.004", "operating_point.speed=3000rpm"]).unwrap();
    let yaml = model.resolved_yaml();
    assert_eq!(yaml.matches("friction_coefficient: 0.004").count(), 2, "{yaml}");
    assert!((model.operating_point.speed.0 - 3000.0 * std::f64::consts::PI / 30.0).abs() < 1e-9);
}

#[test]
fn the_documented_example_is_the_tested_fixture() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/model-format.md")).unwrap();
    let start = doc.find("```yaml\nmodel: single_cylinder_demo").expect("example in the doc") + 8;
    let end = start + doc[start..].find("```").unwrap();
    assert_eq!(
        &doc[start..end],
        single_cylinder_text(),
        "docs/model-format.md and tests/models/single_cylinder.yaml differ"
    );
}
