//! `tribograph list`: the block types and library engines, or the parameters, ports, sources and
//! example of one block type.

use std::fmt::Write as _;
use std::process::ExitCode;

use anyhow::{bail, Result};
use clap::Args;
use tribograph::schema;
use tribograph_components::block::PortDef;
use tribograph_components::registry::{self, BlockType};

#[derive(Args)]
pub struct ListArgs {
    /// A block type.
    block_type: Option<String>,
}

/// Print the catalogue, or one type; an unknown type is an error with the nearest known one.
pub fn run(args: ListArgs) -> Result<ExitCode> {
    let Some(tag) = args.block_type else {
        print_catalogue();
        return Ok(ExitCode::SUCCESS);
    };
    let Some(bt) = registry::block_type(&tag) else {
        let known: Vec<&str> = registry::block_types().iter().map(|t| t.tag).collect();
        let hint = tribograph::model::node::nearest(&tag, known.iter().copied())
            .map(|n| format!("did you mean `{n}`? "))
            .unwrap_or_default();
        bail!("unknown block type `{tag}` ({hint}known types: {})", known.join(", "));
    };
    print!("{}", describe_type(bt));
    Ok(ExitCode::SUCCESS)
}

/// Every block type with its fidelities and summary, then the engines of the embedded library.
fn print_catalogue() {
    println!("{:<18} {:<34} summary", "type", "fidelities");
    for bt in registry::block_types() {
        println!("{:<18} {:<34} {}", bt.tag, bt.fidelities.join(", "), bt.summary);
    }
    println!("\nlibrary engines (run one with `tribograph run lib:engines/NAME.yaml`):");
    if let Some(dir) = tribograph::model::EMBEDDED_LIBRARY.get_dir("engines") {
        let mut names: Vec<String> = dir
            .files()
            .filter_map(|f| f.path().file_name().and_then(|n| n.to_str()).map(str::to_string))
            .filter(|n| n.ends_with(".yaml"))
            .collect();
        names.sort();
        for n in names {
            println!("  lib:engines/{n}");
        }
    }
}

/// One block type: summary, sources, fidelities, default group, parameters, ports, example.
fn describe_type(bt: &BlockType) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{} — {}", bt.tag, bt.summary);
    let _ = writeln!(out, "sources: {}", bt.sources);
    if !bt.fidelities.is_empty() {
        let _ = writeln!(out, "fidelities: {} (default {})", bt.fidelities.join(", "), bt.fidelities[0]);
    }
    if let Some(g) = bt.default_group {
        let _ = writeln!(out, "default group: {}", g.name());
    }
    let _ = writeln!(out, "\nparameters:");
    let _ = writeln!(out, "  {:<32} {:<14} {:<18} description", "name", "unit", "default");
    for p in schema::params(bt) {
        let default = match (&p.default, p.required) {
            (Some(d), _) => d.clone(),
            (None, true) => "(required)".to_string(),
            (None, false) => "-".to_string(),
        };
        let _ = writeln!(out, "  {:<32} {:<14} {:<18} {}", p.name, p.unit, default, p.doc);
    }
    let port = |out: &mut String, d: &PortDef, input: bool| {
        let name = if d.array { format!("{}[i]", d.name) } else { d.name.to_string() };
        let kind = if input { format!("{:?}", d.kind).to_lowercase() } else { format!("{:?}", d.role).to_lowercase() };
        let _ = writeln!(out, "  {:<28} {:<24} {:<15} {}", name, d.quantity.to_string(), kind, d.doc);
    };
    let _ = writeln!(out, "\ninputs:");
    for d in bt.ports.inputs {
        port(&mut out, d, true);
    }
    let _ = writeln!(out, "\noutputs:");
    for d in bt.ports.outputs {
        port(&mut out, d, false);
    }
    let _ = writeln!(out, "\nexample:\n{}", bt.example.trim_end());
    out
}
