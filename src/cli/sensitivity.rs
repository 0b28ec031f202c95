//! `tribograph sensitivity`: the sensitivity of each friction group to each `--param`, by
//! central differences, as a table or JSON.

use std::process::ExitCode;

use anyhow::{bail, Result};
use clap::Args;
use tribograph::report;
use tribograph::study::doe::{self, DoeError};
use tribograph_components::units::Dimension;

use super::args::{quantity_list, ModelArgs};

#[derive(Args)]
pub struct SensitivityArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// A `--set` path to vary (repeatable): `main*.clearance`.
    #[arg(long = "param", required = true)]
    params: Vec<String>,
    /// Relative step of the central difference, e.g. `0.05` for +-5 %.
    #[arg(long, default_value_t = 0.05)]
    step: f64,
    /// Speeds: a comma list or range (default: the model's).
    #[arg(long)]
    speed: Option<String>,
    /// Print the result as JSON.
    #[arg(long)]
    json: bool,
}

/// Run the central differences and print them.
pub fn run(args: SensitivityArgs) -> Result<ExitCode> {
    let (source, options) = (args.model.source(), args.model.options());
    let speeds = match &args.speed {
        Some(s) => quantity_list(s, Dimension::AngularVelocity, "speed")?,
        None => Vec::new(),
    };
    let result = match doe::run_sensitivity(&source, &options, &args.params, args.step, &speeds, &|_| {}) {
        Ok(r) => r,
        Err(DoeError::Model(e)) => return Err(e.into()),
        Err(e) => bail!("{e}"),
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&result)?);
    } else {
        print!("{}", report::doe::sensitivity_table(&result));
    }
    Ok(ExitCode::SUCCESS)
}
