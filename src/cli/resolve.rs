//! `tribograph resolve`: the fully expanded model (every block, parameter and connection) as
//! YAML, after a check.

use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use tribograph::study;

use super::args::ModelArgs;

#[derive(Args)]
pub struct ResolveArgs {
    #[command(flatten)]
    model: ModelArgs,
}

/// Check the model and print it resolved.
pub fn run(args: ResolveArgs) -> Result<ExitCode> {
    let m = args.model.load()?;
    study::check(&m)?;
    print!("{}", m.resolved_yaml());
    Ok(ExitCode::SUCCESS)
}
