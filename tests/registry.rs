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

/// The catalogue roles hold together: one type drives the dynamometer through a torque output;
/// one type defines the oil; a con-rod's master weight, built from the con-rod's own example, is
/// a catalogued type with the master-weight role, carries the rod's rotating mass
/// `m_rod (1 - a / l)` and builds; the crankshaft's pin ports are arrays and a cylinder's open
/// setting is a value its spec accepts; every port a role names is of the quantity its section
/// draws.
#[test]
fn catalogue_roles_are_consistent() {
    use tribograph_components::block::{OutputRole, Quantity, Teardown};
    use tribograph_components::registry::block_type;
    let drives: Vec<_> = block_types().iter().filter(|t| t.roles.dynamometer_torque.is_some()).collect();
    assert_eq!(drives.len(), 1, "one type drives the dynamometer");
    let torque = drives[0].ports.output(drives[0].roles.dynamometer_torque.unwrap());
    assert_eq!((torque.quantity, torque.role), (Quantity::Torque, OutputRole::Signal));
    assert_eq!(block_types().iter().filter(|t| t.roles.defines_oil).count(), 1, "one type defines the oil");
    let mut rods = 0;
    for bt in block_types() {
        match bt.roles.teardown {
            Teardown::ConRod { throw_force, master_weight } => {
                rods += 1;
                assert_eq!(bt.ports.output(throw_force).quantity, Quantity::ForceVector);
                let spec: Box<dyn BlockSpec> = serde_yaml::from_str(bt.example).unwrap();
                let weight = master_weight(spec.as_ref()).expect("the example's master weight");
                let weight_type = block_type(weight.typetag_name()).expect("a catalogued type");
                assert!(matches!(weight_type.roles.teardown, Teardown::MasterWeight { .. }), "{}", weight_type.tag);
                // The rod's rotating mass, from its example's own numbers.
                let rod: serde_yaml::Value = serde_yaml::from_str(bt.example).unwrap();
                let si = |k: &str| -> f64 {
                    let (v, unit) = rod[k].as_str().unwrap().split_once(' ').unwrap();
                    let scale = match unit {
                        "kg" | "m" => 1.0,
                        "g" | "mm" => 1e-3,
                        other => panic!("{k}: unit {other} not handled by this test"),
                    };
                    v.parse::<f64>().unwrap() * scale
                };
                let expected = si("rod_mass") * (1.0 - si("rod_cg_from_big_end") / si("length"));
                let printed: serde_yaml::Value = serde_yaml::to_value(&weight).unwrap();
                let mass: f64 = printed["mass"].as_str().unwrap().trim_end_matches(" kg").parse().unwrap();
                assert!((mass - expected).abs() <= 1e-12 * expected, "{mass} vs {expected}");
                let again: Box<dyn BlockSpec> =
                    serde_yaml::from_value(printed).expect("the master weight deserializes");
                assert_eq!(again.typetag_name(), weight_type.tag);
            }
            Teardown::Crankshaft { throw_force, throw_angle, speed } => {
                assert!(bt.ports.input(throw_force).array && bt.ports.output(throw_angle).array);
                assert_eq!(bt.ports.output(speed).quantity, Quantity::AngularVelocity);
            }
            Teardown::Cylinder { open_parameter, open_value } => {
                let yaml = format!("{}{open_parameter}: {open_value}\n", bt.example);
                serde_yaml::from_str::<Box<dyn BlockSpec>>(&yaml).expect("the open setting is a valid spec");
            }
            _ => {}
        }
        let feeds = bt.roles.report;
        if let Some(b) = feeds.journal_bearing {
            assert_eq!(bt.ports.output(b.min_film_thickness).quantity, Quantity::Length);
            assert_eq!(bt.ports.output(b.peak_pressure).quantity, Quantity::Pressure);
        }
        for &f in feeds.films {
            assert_eq!(bt.ports.output(f).quantity, Quantity::Length, "{}: film {}", bt.tag, bt.ports.output(f).name);
        }
    }
    assert_eq!(rods, 1);
}
