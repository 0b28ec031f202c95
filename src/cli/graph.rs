//! `tribograph graph`: the block graph as Graphviz DOT.

use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use tribograph::graph;

use super::args::ModelArgs;

#[derive(Args)]
pub struct GraphArgs {
    #[command(flatten)]
    model: ModelArgs,
}

/// Load the model and print its graph.
pub fn run(args: GraphArgs) -> Result<ExitCode> {
    let m = args.model.load()?;
    print!("{}", graph::to_dot(&m));
    Ok(ExitCode::SUCCESS)
}
