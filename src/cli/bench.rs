//! `tribograph bench`: the whole-engine timings, printed row by row as each case finishes, or as
//! JSON.

use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use tribograph::study::bench;

#[derive(Args)]
pub struct BenchArgs {
    /// Repetitions per case (the median is reported).
    #[arg(long, default_value_t = 3)]
    repeat: usize,
    /// Print the cases as JSON.
    #[arg(long)]
    json: bool,
}

/// Time the cases and print them.
pub fn run(args: BenchArgs) -> Result<ExitCode> {
    let json = args.json;
    let threads = rayon::current_num_threads();
    if !json {
        println!("{:<48} {:>7} {:>10} {:>12}   ({threads} threads)", "case", "points", "median", "per point");
    }
    let cases = bench::run_bench(args.repeat, &mut |c| {
        if !json {
            println!(
                "{:<48} {:>7} {:>8.3} s {:>9.1} ms",
                c.name,
                c.points,
                c.median_s,
                1e3 * c.median_s / c.points as f64
            );
        }
    })
    .map_err(|e| anyhow::anyhow!("{e}"))?;
    if json {
        println!("{}", serde_json::to_string_pretty(&cases)?);
    }
    Ok(ExitCode::SUCCESS)
}
