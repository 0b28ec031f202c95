//! `tribograph check`: load a model, build every block and compile the graph, without running.

use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use tribograph::study;

use super::args::ModelArgs;

#[derive(Args)]
pub struct CheckArgs {
    #[command(flatten)]
    model: ModelArgs,
}

/// Check the model and print its size.
pub fn run(args: CheckArgs) -> Result<ExitCode> {
    let m = args.model.load()?;
    let compiled = study::check(&m)?;
    println!(
        "{}: ok ({} blocks, {} connections, {} stages, {} states)",
        m.name,
        m.blocks.len(),
        m.connections.len(),
        compiled.schedule.stages.len(),
        compiled.n_states
    );
    Ok(ExitCode::SUCCESS)
}
