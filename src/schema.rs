//! The JSON Schema (draft-07) of the model format, generated from the spec types, and the
//! parameter tables `tribograph list TYPE` prints from it.

use schemars::generate::SchemaSettings;
use schemars::{json_schema, Schema, SchemaGenerator};
use serde_json::{json, Map, Value};
use tribograph_components::block::{BlockType, FrictionGroup};
use tribograph_components::registry;

use crate::model::sections::{EngineSpec, OperatingPointSpec, SimulationSpec};

fn generator() -> SchemaGenerator {
    SchemaSettings::draft07().into_generator()
}

/// The schema of one block entry: the type's own parameters plus `type` (first), `from`,
/// `count` and `group`.
fn block_schema(bt: &BlockType, g: &mut SchemaGenerator) -> Value {
    let mut s = (bt.schema)(g).to_value();
    let obj = s.as_object_mut().expect("block schema is an object");
    let props = obj.entry("properties").or_insert_with(|| json!({}));
    let mut ordered = Map::new();
    ordered.insert("type".into(), json!({ "const": bt.tag, "description": bt.summary }));
    if let Some(p) = props.as_object() {
        for (k, v) in p {
            ordered.insert(k.clone(), v.clone());
        }
    }
    ordered.insert("from".into(), json!({ "type": "string", "description": "library file this block starts from (`lib:parts/x.yaml` or a relative path); the keys here override it" }));
    ordered.insert(
        "count".into(),
        json!({ "type": "integer", "minimum": 1, "description": "make `count` copies named <name>1..<name>N" }),
    );
    ordered.insert("group".into(), json!({ "enum": FrictionGroup::ALL.map(FrictionGroup::name), "description": "friction group of the breakdown" }));
    *props = Value::Object(ordered);
    let req = obj.entry("required").or_insert_with(|| json!([]));
    if let Some(r) = req.as_array_mut() {
        r.insert(0, json!("type"));
    }
    obj.insert("description".into(), json!(format!("{} ({})", bt.summary, bt.sources)));
    s
}

/// The model-format schema.
pub fn model_schema() -> Schema {
    let mut g = generator();
    let blocks: Vec<Value> = registry::block_types().iter().map(|bt| block_schema(bt, &mut g)).collect();
    let engine = g.subschema_for::<EngineSpec>().to_value();
    let op = g.subschema_for::<OperatingPointSpec>().to_value();
    let sim = g.subschema_for::<SimulationSpec>().to_value();
    let block_entry = json!({ "oneOf": blocks });
    let mut root = json_schema!({
        "$schema": "http://json-schema.org/draft-07/schema#",
        "title": "tribograph model",
        "description": "An engine as a graph of typed component blocks. Quantities are numbers (SI) or text with units, e.g. `131 mm`.",
        "type": "object",
        "required": ["model", "engine"],
        "additionalProperties": false,
        "properties": {
            "model": { "type": "string", "description": "the model's name" },
            "description": { "type": "string" },
            "source": { "type": "string", "description": "where the data come from" },
            "engine": engine,
            "operating_point": op,
            "simulation": sim,
            "parameters": { "type": "object", "description": "named values; `$name` anywhere stands for the value" },
            "blocks": { "type": "object", "additionalProperties": block_entry, "description": "block name -> block (`type:` first)" },
            "assemblies": {
                "type": "object",
                "description": "instance name -> assembly instantiated once per cylinder (blocks named <instance><i>/<block>)",
                "additionalProperties": {
                    "type": "object",
                    "properties": {
                        "from": { "type": "string" },
                        "count": { "type": "integer", "minimum": 1 },
                        "blocks": { "type": "object", "additionalProperties": { "oneOf": blocks } },
                        "connections": { "type": "array", "items": { "type": "string" } }
                    },
                    "additionalProperties": false
                }
            },
            "connections": {
                "type": "array",
                "description": "`block.port -> block.port`; `*` globs block names, `{i}` pairs instance numbers",
                "items": { "type": "string", "pattern": "^\\s*\\S+\\.\\S+\\s*->\\s*\\S+\\.\\S+\\s*$" }
            },
            "overrides": { "type": "object", "description": "`block.parameter: value`, as --set" },
            "presets": {
                "type": "object",
                "description": "preset name -> `block.parameter: value` overrides, selected with --preset",
                "additionalProperties": { "type": "object" }
            },
            "strip": {
                "type": "object",
                "description": "a strip-test sequence for `tribograph strip` (default: the teardown of 001 ch 6.5.2)",
                "additionalProperties": false,
                "properties": {
                    "speeds": { "type": "array", "items": { "type": "string" }, "description": "speeds, e.g. `600 rpm`" },
                    "oil_temperatures": { "type": "array", "items": { "type": "string" } },
                    "steps": {
                        "type": "array",
                        "items": {
                            "type": "object",
                            "additionalProperties": false,
                            "required": ["name"],
                            "properties": {
                                "name": { "type": "string" },
                                "description": { "type": "string" },
                                "remove": { "type": "array", "items": { "type": "string" }, "description": "block globs" },
                                "add": { "type": "object", "description": "blocks added (bobweights, replacements)" },
                                "connections": { "type": "array", "items": { "type": "string" } },
                                "set": { "type": "object", "description": "`block.parameter: value` overrides" }
                            }
                        }
                    }
                }
            }
        }
    });
    let defs = g.take_definitions(true);
    if !defs.is_empty() {
        root.insert("definitions".into(), Value::Object(defs));
    }
    root
}

/// One row of a parameter table.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamDoc {
    /// Parameter name (`rings[].tangential_force` for fields of list items).
    pub name: String,
    /// SI unit or kind of value.
    pub unit: String,
    /// Default, as YAML text, if any.
    pub default: Option<String>,
    /// Whether it must be given.
    pub required: bool,
    /// Doc comment.
    pub doc: String,
}

/// Parameters of block type `bt`, from its schema.
pub fn params(bt: &BlockType) -> Vec<ParamDoc> {
    let mut g = generator();
    let s = (bt.schema)(&mut g).to_value();
    let defs = Value::Object(g.take_definitions(true));
    let mut out = Vec::new();
    collect(&s, &defs, "", &mut out, 0);
    out
}

fn resolve<'a>(v: &'a Value, defs: &'a Value) -> &'a Value {
    if let Some(r) = v.get("$ref").and_then(|r| r.as_str()) {
        let name = r.rsplit('/').next().unwrap_or(r);
        if let Some(d) = defs.get(name) {
            return resolve(d, defs);
        }
    }
    if let Some(all) = v.get("allOf").and_then(|a| a.as_array()) {
        if all.len() == 1 {
            return resolve(&all[0], defs);
        }
    }
    v
}

fn collect(schema: &Value, defs: &Value, prefix: &str, out: &mut Vec<ParamDoc>, depth: usize) {
    let schema = resolve(schema, defs);
    let Some(props) = schema.get("properties").and_then(|p| p.as_object()) else {
        return;
    };
    let required: Vec<&str> = schema
        .get("required")
        .and_then(|r| r.as_array())
        .map(|r| r.iter().filter_map(|v| v.as_str()).collect())
        .unwrap_or_default();
    for (name, p) in props {
        let full = format!("{prefix}{name}");
        let doc_field = p.get("description").and_then(|d| d.as_str()).unwrap_or("");
        let target = resolve(p, defs);
        let target = match target.get("anyOf").and_then(|a| a.as_array()) {
            // Option<T>: anyOf [T, null]
            Some(any) if any.len() == 2 && any.iter().any(|x| x.get("type") == Some(&json!("null"))) => {
                any.iter().find(|x| x.get("type") != Some(&json!("null"))).map(|x| resolve(x, defs)).unwrap_or(target)
            }
            _ => target,
        };
        let unit = if let Some(u) = target.get("x-si-unit").and_then(|u| u.as_str()) {
            u.to_string()
        } else if let Some(e) = target.get("enum").and_then(|e| e.as_array()) {
            e.iter().filter_map(|v| v.as_str()).collect::<Vec<_>>().join(" | ")
        } else if let Some(one) = target.get("oneOf").and_then(|e| e.as_array()) {
            let names: Vec<String> = one
                .iter()
                .filter_map(|v| {
                    v.get("const")
                        .or_else(|| v.get("enum").and_then(|e| e.get(0)))
                        .and_then(|c| c.as_str())
                        .map(str::to_string)
                })
                .collect();
            if names.is_empty() {
                "choice".to_string()
            } else {
                names.join(" | ")
            }
        } else {
            match target.get("type") {
                Some(Value::String(t)) => t.clone(),
                Some(Value::Array(ts)) => {
                    ts.iter().filter_map(|t| t.as_str()).filter(|t| *t != "null").collect::<Vec<_>>().join("|")
                }
                _ => "value".to_string(),
            }
        };
        let doc = if doc_field.is_empty() {
            target.get("description").and_then(|d| d.as_str()).unwrap_or("").to_string()
        } else {
            doc_field.to_string()
        };
        let default = p.get("default").map(|d| match d {
            Value::String(s) => s.clone(),
            other => other.to_string(),
        });
        out.push(ParamDoc {
            name: full.clone(),
            unit,
            default,
            required: required.contains(&name.as_str()),
            doc: doc.lines().next().unwrap_or("").to_string(),
        });
        if depth < 3 {
            if target.get("type") == Some(&json!("array")) {
                if let Some(items) = target.get("items") {
                    collect(items, defs, &format!("{full}[]."), out, depth + 1);
                }
            } else if target.get("properties").is_some() {
                collect(target, defs, &format!("{full}."), out, depth + 1);
            }
        }
    }
}
