//! `tribograph validate`: every check against published tables and closed forms; exit code 1
//! if any fails.

use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use tribograph::{report, study};

#[derive(Args)]
pub struct ValidateArgs {
    /// Print the checks as JSON.
    #[arg(long)]
    json: bool,
}

/// Run the checks and print their deviations.
pub fn run(args: ValidateArgs) -> Result<ExitCode> {
    let checks = study::validate::all();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&checks)?);
    } else {
        print!("{}", report::validate::validate_table(&checks));
    }
    Ok(if checks.iter().all(|c| c.pass) { ExitCode::SUCCESS } else { ExitCode::from(1) })
}
