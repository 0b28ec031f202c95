//! `tribograph warmup`: a warm-up from a cold start at constant speed, friction against time as
//! a table, JSON or `warmup.csv`.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{bail, Result};
use clap::Args;
use tribograph::study::{self, warmup};
use tribograph_components::units::Dimension;

use super::args::{quantity, ModelArgs};

#[derive(Args)]
pub struct WarmupArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Crankshaft speed (`1250rpm`); default: the model's operating point.
    #[arg(long)]
    speed: Option<String>,
    /// Length of the warm-up (`20min`).
    #[arg(long, default_value = "20min")]
    duration: String,
    /// Macro step (`30s`): one periodic cycle solve at each end of it (Heun).
    #[arg(long, default_value = "30s")]
    step: String,
    /// Oil and structure temperature at the start (`20degC`); default: the block's ambient.
    #[arg(long = "start-temperature")]
    start_temperature: Option<String>,
    /// Write warmup.csv here.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print the curve as JSON instead of the table.
    #[arg(long)]
    json: bool,
}

/// Integrate the warm-up and print the curve.
pub fn run(args: WarmupArgs) -> Result<ExitCode> {
    let mut m = args.model.load()?;
    let speed = args.speed.as_deref().map(|s| quantity(s, Dimension::AngularVelocity, "speed")).transpose()?;
    let settings = warmup::WarmupSettings {
        duration: quantity(&args.duration, Dimension::Time, "duration")?,
        step: quantity(&args.step, Dimension::Time, "step")?,
        start_temperature: args
            .start_temperature
            .as_deref()
            .map(|s| quantity(s, Dimension::Temperature, "start-temperature"))
            .transpose()?,
    };
    let op = study::operating_point(&m, speed, None);
    let started = Instant::now();
    let r = match warmup::warmup(&mut m, op, settings) {
        Ok(r) => r,
        Err(warmup::WarmupError::Model(e)) => return Err(e.into()),
        Err(e) => bail!("{e}"),
    };
    if let Some(dir) = &args.out {
        warmup::write_warmup(dir, &r)?;
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&r)?);
    } else {
        print!("{}", warmup::warmup_table(&r));
        eprintln!("solved in {:.3} s", started.elapsed().as_secs_f64());
        if let Some(dir) = &args.out {
            eprintln!("warmup.csv written to {}", dir.display());
        }
    }
    Ok(ExitCode::SUCCESS)
}
