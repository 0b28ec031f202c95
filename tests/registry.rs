//! The block catalogue: every registered type deserializes from its example through typetag and
//! builds (so the linker kept every registration), and the model schema covers every type.

use std::sync::Arc;

use tribograph_components::block::{BlockSpec, BuildContext, EngineMode, OperatingPoint};
use tribograph_components::physics::oil;
use tribograph_components::registry::block_types;

#[test]
fn every_registered_type_deserializes_and_builds_from_its_example() {
    tribograph_components::link();
    let sae = Arc::new(oil::grade("SAE 15W-40").expect("grade exists"));
    let oils = move |name: &str| (name == "oil").then(|| sae.clone());
    let read = |_: &str| Err("no data files in this test".to_string());
    let op = OperatingPoint { speed: 125.0, oil_temperature: 363.15, mode: EngineMode::Motored, load: 1.0 };
    assert!(block_types().len() >= 7);
    for bt in block_types() {
        assert!(bt.example.trim_start().starts_with(&format!("type: {}", bt.tag)), "{}: `type:` first", bt.tag);
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(bt.example)
            .unwrap_or_else(|e| panic!("{}: example does not deserialize: {e}", bt.tag));
        let ctx = BuildContext { block_name: bt.tag, operating_point: op, strokes: 4, oils: &oils, read_data: &read };
        let block = spec.build(&ctx).unwrap_or_else(|e| panic!("{}: example does not build: {e}", bt.tag));
        // The static port table and the built interface agree on names (arrays expanded).
        let iface = block.interface();
        for d in bt.ports.outputs {
            assert!(
                iface.outputs.iter().any(|p| p.name == d.name || p.name.starts_with(&format!("{}[", d.name)))
                    || d.array,
                "{}: output {} missing",
                bt.tag,
                d.name
            );
        }
        // Round trip: the resolved form deserializes to the same resolved form.
        let again = serde_yaml::to_string(&spec).unwrap();
        let spec2: Box<dyn BlockSpec> = serde_yaml::from_str(&again).unwrap();
        assert_eq!(again, serde_yaml::to_string(&spec2).unwrap(), "{}: resolved form is stable", bt.tag);
    }
}

/// Every parameter an example sets is a property of its type's schema (so editors offer it), and
/// the printed form of every example starts with `type:`.
#[test]
fn every_example_parameter_is_in_its_schema() {
    for bt in block_types() {
        let schema = serde_json::to_value((bt.schema)(&mut schemars::SchemaGenerator::default())).unwrap();
        let properties =
            schema["properties"].as_object().unwrap_or_else(|| panic!("{}: schema has no properties", bt.tag));
        let example: serde_yaml::Value = serde_yaml::from_str(bt.example).unwrap();
        // `type` is the tag the model schema adds around each type's own schema.
        for key in example.as_mapping().unwrap().keys().filter(|k| k.as_str() != Some("type")) {
            let key = key.as_str().unwrap();
            assert!(properties.contains_key(key), "{}: example parameter `{key}` is not in the schema", bt.tag);
        }
        let spec: Box<dyn BlockSpec> = serde_yaml::from_str(bt.example).unwrap();
        let printed = serde_yaml::to_string(&spec).unwrap();
        assert!(printed.starts_with(&format!("type: {}", bt.tag)), "{}: printed form:\n{printed}", bt.tag);
    }
}

#[test]
fn the_schema_is_draft_07_and_covers_every_type() {
    let schema = tribograph::schema::model_schema().to_value();
    assert_eq!(schema["$schema"], "http://json-schema.org/draft-07/schema#");
    let one_of = schema["properties"]["blocks"]["additionalProperties"]["oneOf"].as_array().unwrap();
    let tags: Vec<&str> = one_of.iter().map(|b| b["properties"]["type"]["const"].as_str().unwrap()).collect();
    for bt in block_types() {
        assert!(tags.contains(&bt.tag), "{} missing from the schema", bt.tag);
    }
    // `type` is listed first and required.
    for b in one_of {
        let props = b["properties"].as_object().unwrap();
        assert_eq!(props.keys().next().map(String::as_str), Some("type"));
        assert_eq!(b["required"][0], "type");
    }
}

#[test]
fn parameter_tables_show_units_and_defaults() {
    let bt = tribograph_components::registry::block_type("journal_bearing").unwrap();
    let params = tribograph::schema::params(bt);
    let clearance = params.iter().find(|p| p.name == "clearance").unwrap();
    assert_eq!(clearance.unit, "m");
    assert!(clearance.required);
    let mu = params.iter().find(|p| p.name == "friction_coefficient").unwrap();
    assert!(mu.default.is_some());
}
