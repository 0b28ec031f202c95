//! The `tribograph` command line: a thin layer over the library's load, study and report
//! functions.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Result};
use clap::{Args, Parser, Subcommand};
use tribograph::model::{load, LoadOptions, Model, ModelError, ModelSource, DEFAULT_MODEL};
use tribograph::study::{self, RunError};
use tribograph::{graph, report, schema};
use tribograph_components::registry;
use tribograph_components::units::{parse_quantity, Dimension};

/// Engine mechanics and friction modeller: run YAML block models of crank trains, bearings,
/// rings and skirts, and get the FMEP breakdown.
#[derive(Parser)]
#[command(name = "tribograph", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run one operating point and print the FMEP breakdown.
    Run {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        point: PointArgs,
        /// Write summary.json, fmep.csv, traces.csv and traces_units.csv here.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print the summary as JSON instead of the table.
        #[arg(long)]
        json: bool,
        /// Also solve every cylinder in full (master/slave phasing off) and print the difference.
        #[arg(long = "compare-full")]
        compare_full: bool,
        /// Write a self-contained HTML report (plots and tables) to this file.
        #[arg(long, value_name = "FILE.html")]
        report: Option<PathBuf>,
    },
    /// Run a list of operating points (in parallel) and print one row per point.
    Sweep {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        axes: AxesArgs,
        /// Loads (fired, scale on the cylinder pressure above the motored curve): `0.25,0.5,1` or
        /// `0..1:0.25`. Without it the model's operating point mode and load.
        #[arg(long)]
        load: Option<String>,
        /// Write one directory per point and sweep.csv here (one subdirectory per oil when
        /// several oils are swept).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print the summaries as a JSON list.
        #[arg(long)]
        json: bool,
        /// Write a self-contained HTML report (plots and tables) to this file.
        #[arg(long, value_name = "FILE.html")]
        report: Option<PathBuf>,
    },
    /// Design of experiments over `--set` parameters from a DOE file (grid or Latin hypercube).
    Doe {
        #[command(flatten)]
        model: ModelArgs,
        /// The DOE file (YAML: design, samples, seed, speeds, parameters).
        #[arg(long)]
        design: PathBuf,
        /// Write doe.csv here.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print the rows as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Sensitivity of each friction group to each parameter (central differences).
    Sensitivity {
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
    },
    /// Virtual strip test (001 ch 6.5.2): motor the engine over a speed range in a sequence of
    /// configurations, each removing parts, and assign friction to parts by subtraction. Speeds and
    /// oil temperatures default to the model's `strip:` section, else 600..2400 rpm by 200 rpm at
    /// the operating point's oil temperature.
    Strip {
        #[command(flatten)]
        model: ModelArgs,
        #[command(flatten)]
        axes: AxesArgs,
        /// Measured strip-test data: CSV with `configuration,speed_rpm,fmep_bar` (or `torque_Nm`).
        #[arg(long)]
        measured: Option<PathBuf>,
        /// Write strip.csv, attribution.csv, strip.json and report.html here.
        #[arg(long)]
        out: Option<PathBuf>,
        /// The HTML report (plots and tables).
        #[arg(long = "report", value_name = "FILE.html", default_value = "strip_report.html")]
        report_file: PathBuf,
        /// Do not write the HTML report.
        #[arg(long)]
        no_report: bool,
        /// Print the result as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Time the whole-engine cases (MD13 operating point and strip test at the fast and full
    /// presets) on this machine and print the median wall times.
    Bench {
        /// Repetitions per case (the median is reported).
        #[arg(long, default_value_t = 3)]
        repeat: usize,
        /// Print the cases as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Run every check against published tables and closed forms and print the deviations.
    Validate {
        /// Print the checks as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Warm-up from a cold start at constant speed: integrate the model's `oil_thermal` block over
    /// time on cycle means (envelope integration) and print friction against time.
    Warmup {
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
    },
    /// Validate a model without running it: load, build every block, check the graph.
    Check {
        #[command(flatten)]
        model: ModelArgs,
    },
    /// Print the fully expanded model (every block, parameter and connection) as YAML.
    Resolve {
        #[command(flatten)]
        model: ModelArgs,
    },
    /// Print the block graph as Graphviz DOT.
    Graph {
        #[command(flatten)]
        model: ModelArgs,
    },
    /// Solve one steadily loaded journal bearing (sizing, checks against design tables).
    Bearing(BearingArgs),
    /// Print the JSON Schema (draft-07) of the model format.
    Schema,
    /// List block types, or the parameters, ports and sources of one type.
    List {
        /// A block type.
        block_type: Option<String>,
    },
}

#[derive(Args)]
struct ModelArgs {
    /// Model file (YAML), or a library engine (`lib:engines/cmt_1600_diesel.yaml`). Without one,
    /// the embedded Volvo MD13 model.
    model: Option<PathBuf>,
    /// Override a parameter: `--set 'main*.friction_coefficient=0.002'` (repeatable).
    #[arg(long = "set", value_name = "PATH=VALUE")]
    set: Vec<String>,
    /// A fidelity preset of the model's `presets:` (`fast`, `full`), applied before `--set`.
    #[arg(long)]
    preset: Option<String>,
    /// Library directory for `lib:` references (default: the library built into the binary).
    #[arg(long)]
    library: Option<PathBuf>,
}

#[derive(Args)]
struct BearingArgs {
    /// Fidelity: qss (short bearing), map (mobility, steady), hd (2D Reynolds).
    #[arg(long, default_value = "hd")]
    fidelity: String,
    /// Journal diameter (`50mm`).
    #[arg(long)]
    diameter: String,
    /// Bearing width (`50mm`).
    #[arg(long)]
    width: String,
    /// Radial clearance (`25um`).
    #[arg(long)]
    clearance: String,
    /// Dynamic viscosity (`0.01Pa.s`).
    #[arg(long)]
    viscosity: String,
    /// Journal speed (`3000rpm`).
    #[arg(long)]
    speed: String,
    /// Eccentricity ratio (give this or --load).
    #[arg(long)]
    eccentricity: Option<f64>,
    /// Load (`5kN`; give this or --eccentricity).
    #[arg(long)]
    load: Option<String>,
    /// Cavitation of hd: jfo (mass-conserving, default) or swift-stieber.
    #[arg(long, default_value = "jfo")]
    cavitation: String,
    /// Supply hole opposite the load: diameter (`5mm`), with --supply-pressure.
    #[arg(long = "supply-hole")]
    supply_hole: Option<String>,
    /// Circumferential groove at mid-width: width (`5mm`), with --supply-pressure.
    #[arg(long = "supply-groove")]
    supply_groove: Option<String>,
    /// Supply pressure, gauge (`3bar`).
    #[arg(long = "supply-pressure", default_value = "0")]
    supply_pressure: String,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// The axes a sweep or a strip test runs over. Unset axes take the model's own values: its
/// operating point (`sweep`), its `strip:` section or else the teardown defaults (`strip`: speeds
/// 600..2400 rpm in steps of 200 rpm).
#[derive(Args)]
struct AxesArgs {
    /// Speeds: `600rpm..2400rpm:200rpm`, or a comma list `1000rpm,1500rpm`.
    #[arg(long)]
    speed: Option<String>,
    /// Oil temperatures: `40degC..120degC:20degC` or a comma list.
    #[arg(long = "oil-temperature")]
    oil_temperature: Option<String>,
    /// Oils: `model` (the model's own) and/or library oils, comma separated (`model,sae_10w30`).
    #[arg(long)]
    oil: Option<String>,
}

impl AxesArgs {
    fn speeds(&self) -> Result<Option<Vec<f64>>> {
        self.speed.as_deref().map(|s| quantity_list(s, Dimension::AngularVelocity, "speed")).transpose()
    }

    fn oil_temperatures(&self) -> Result<Option<Vec<f64>>> {
        self.oil_temperature.as_deref().map(|t| quantity_list(t, Dimension::Temperature, "oil-temperature")).transpose()
    }

    fn oils(&self) -> Option<Vec<String>> {
        self.oil.as_deref().map(|o| o.split(',').map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect())
    }
}

#[derive(Args)]
struct PointArgs {
    /// Crankshaft speed (`1200rpm`); default: the model's operating point.
    #[arg(long)]
    speed: Option<String>,
    /// Oil temperature (`90degC`); default: the model's operating point.
    #[arg(long = "oil-temperature")]
    oil_temperature: Option<String>,
}

fn main() -> ExitCode {
    tribograph_components::link();
    let cli = Cli::parse();
    match execute(cli) {
        Ok(code) => code,
        Err(e) => {
            if let Some(me) = e.downcast_ref::<ModelError>() {
                eprintln!("{:?}", me.report());
            } else {
                eprintln!("error: {e:#}");
            }
            ExitCode::from(2)
        }
    }
}

/// The model file, `lib:engines/NAME.yaml` for a library engine (from `--library` if given, else
/// the library built into the binary), or the embedded default.
fn model_source(args: &ModelArgs) -> ModelSource {
    match &args.model {
        Some(p) => match p.to_str().and_then(|s| s.strip_prefix("lib:")) {
            Some(rest) => match &args.library {
                Some(dir) => ModelSource::File(dir.join(rest)),
                None => ModelSource::Embedded(rest.to_string()),
            },
            None => ModelSource::File(p.clone()),
        },
        None => ModelSource::Embedded(DEFAULT_MODEL.to_string()),
    }
}

fn load_options(args: &ModelArgs) -> LoadOptions {
    LoadOptions {
        overrides: args.set.clone(),
        preset: args.preset.clone(),
        library_dir: args.library.clone(),
        ..Default::default()
    }
}

fn load_model(args: &ModelArgs) -> Result<Model> {
    Ok(load(&model_source(args), &load_options(args))?)
}

fn quantity(text: &str, dim: Dimension, what: &str) -> Result<f64> {
    parse_quantity(text, dim).map_err(|e| anyhow::anyhow!("--{what} `{text}`: {e}"))
}

/// `a..b:step` or `a,b,c`.
fn quantity_list(text: &str, dim: Dimension, what: &str) -> Result<Vec<f64>> {
    if let Some((range, step)) = text.split_once(':') {
        let Some((a, b)) = range.split_once("..") else {
            bail!("--{what} `{text}`: a range is `start..end:step`, e.g. `600rpm..2400rpm:200rpm`");
        };
        let (a, b, s) = (quantity(a, dim, what)?, quantity(b, dim, what)?, quantity(step, dim, what)?);
        if s.is_nan() || s <= 0.0 || b < a {
            bail!("--{what} `{text}`: need start <= end and a positive step");
        }
        let n = ((b - a) / s + 1e-9).floor() as usize;
        if n > 10_000 {
            bail!("--{what} `{text}`: {n} points is too many (at most 10000)");
        }
        Ok((0..=n).map(|i| a + i as f64 * s).collect())
    } else {
        text.split(',').map(|t| quantity(t, dim, what)).collect()
    }
}

fn execute(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        Command::Run { model, point, out, json, compare_full, report: report_file } => {
            let m = load_model(&model)?;
            let speed = point.speed.as_deref().map(|s| quantity(s, Dimension::AngularVelocity, "speed")).transpose()?;
            let temp = point
                .oil_temperature
                .as_deref()
                .map(|s| quantity(s, Dimension::Temperature, "oil-temperature"))
                .transpose()?;
            let op = study::operating_point(&m, speed, temp);
            let started = std::time::Instant::now();
            match study::run(&m, op) {
                Ok(r) => {
                    if let Some(dir) = &out {
                        report::write_run(dir, &r)?;
                    }
                    if let Some(file) = &report_file {
                        report::html::write_report(file, &report::html::run_report(&r))?;
                    }
                    let elapsed = started.elapsed().as_secs_f64();
                    if json {
                        print!("{}", report::summary_json(&r));
                    } else {
                        print!("{}", report::fmep_table(&r));
                        eprintln!("solved in {elapsed:.3} s");
                        if compare_full {
                            let mut full_model = load_model(&model)?;
                            full_model.simulation.master_slave = false;
                            let t = std::time::Instant::now();
                            let full = study::run(&full_model, op).map_err(|e| anyhow::anyhow!("{e}"))?;
                            let t_full = t.elapsed().as_secs_f64();
                            let (a, b) = (r.summary.fmep_bar.total, full.summary.fmep_bar.total);
                            println!(
                                "full solve: total FMEP {b:.5} bar, master/slave {a:.5} bar, difference {:+.3e} relative; \
                                 time {t_full:.3} s full vs {elapsed:.3} s phased ({:.1}x)",
                                (a - b) / b,
                                t_full / elapsed.max(1e-9)
                            );
                        }
                        if let Some(dir) = &out {
                            eprintln!("results written to {}", dir.display());
                        }
                    }
                    Ok(ExitCode::SUCCESS)
                }
                Err(RunError::Model(e)) => Err(e.into()),
                Err(RunError::Solver { error, partial }) => {
                    if let (Some(dir), Some(p)) = (&out, &partial) {
                        report::write_run(&dir.join("partial"), p)?;
                        eprintln!(
                            "results of the {} completed cycles written to {}",
                            p.summary.cycles,
                            dir.join("partial").display()
                        );
                    }
                    bail!("{error}")
                }
            }
        }
        Command::Sweep { model, axes, load: loads, out, json, report: report_file } => {
            let source = model_source(&model);
            let options = load_options(&model);
            let m = load(&source, &options)?;
            let base = m.operating_point.to_runtime();
            let speeds = axes.speeds()?.unwrap_or_else(|| vec![base.speed]);
            let temps = axes.oil_temperatures()?.unwrap_or_else(|| vec![base.oil_temperature]);
            let loads: Vec<Option<f64>> = match &loads {
                Some(l) => quantity_list(l, Dimension::Dimensionless, "load")?.into_iter().map(Some).collect(),
                None => vec![None],
            };
            let oils = axes.oils().unwrap_or_else(|| vec!["model".to_string()]);
            let mut models = Vec::new();
            for o in &oils {
                let mut opts = options.clone();
                opts.edits.extend(study::oil_swap(&m, o)?);
                let om = load(&source, &opts)?;
                study::check(&om)?;
                models.push(om);
            }
            let mut grid = Vec::new();
            for &l in &loads {
                for &t in &temps {
                    grid.extend(speeds.iter().map(|&s| (s, t, l)));
                }
            }
            let points: Vec<_> = grid
                .into_iter()
                .map(|(s, t, l)| {
                    let mut op = study::operating_point(&m, Some(s), Some(t));
                    if let Some(l) = l {
                        op.mode = tribograph_components::block::EngineMode::Fired;
                        op.load = l;
                    }
                    op
                })
                .collect();
            let bar = if std::io::stderr().is_terminal() && !json {
                let b = indicatif::ProgressBar::new((points.len() * models.len()) as u64);
                b.set_style(
                    indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} operating points {elapsed}")
                        .expect("valid template"),
                );
                Some(b)
            } else {
                None
            };
            let tick = || {
                if let Some(b) = &bar {
                    b.inc(1);
                }
            };
            let mut per_oil = Vec::new();
            for (o, om) in oils.iter().zip(&models) {
                let results = study::sweep(om, &points, &tick);
                let mut ok = Vec::new();
                for (op, r) in points.iter().zip(results) {
                    match r {
                        Ok(r) => ok.push(r),
                        Err(RunError::Model(e)) => return Err(e.into()),
                        Err(RunError::Solver { error, .. }) => {
                            bail!("oil {o}, operating point {:.0} rpm: {error}", op.rpm())
                        }
                    }
                }
                per_oil.push(ok);
            }
            if let Some(b) = &bar {
                b.finish_and_clear();
            }
            if let Some(dir) = &out {
                if oils.len() == 1 {
                    report::write_sweep(dir, &per_oil[0].iter().collect::<Vec<_>>())?;
                } else {
                    for (o, ok) in oils.iter().zip(&per_oil) {
                        report::write_sweep(&dir.join(o), &ok.iter().collect::<Vec<_>>())?;
                    }
                }
            }
            if let Some(file) = &report_file {
                for (o, ok) in oils.iter().zip(&per_oil) {
                    // One report per oil: `FILE.html`, or `FILE-<oil>.html` for several oils.
                    let path = if oils.len() == 1 {
                        file.clone()
                    } else {
                        let stem = file.file_stem().and_then(|s| s.to_str()).unwrap_or("sweep");
                        file.with_file_name(format!("{stem}-{o}.html"))
                    };
                    report::html::write_report(&path, &report::html::sweep_report(&ok.iter().collect::<Vec<_>>()))?;
                }
            }
            if json {
                let list: Vec<&study::RunSummary> = per_oil.iter().flatten().map(|r| &r.summary).collect();
                println!("{}", serde_json::to_string_pretty(&list)?);
            } else {
                for (o, ok) in oils.iter().zip(&per_oil) {
                    if oils.len() > 1 {
                        println!("oil {o}");
                    }
                    print!("{}", report::sweep_table(&ok.iter().collect::<Vec<_>>()));
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Doe { model, design, out, json } => {
            let source = model_source(&model);
            let options = load_options(&model);
            let text = std::fs::read_to_string(&design)
                .map_err(|e| anyhow::anyhow!("cannot read the DOE file `{}`: {e}", design.display()))?;
            let spec = study::doe::read_doe(&text, &design.display().to_string())?;
            let bar = (std::io::stderr().is_terminal() && !json).then(|| {
                let b = indicatif::ProgressBar::new_spinner();
                b.set_message("DOE runs");
                b
            });
            let rows = study::doe::run_doe(&source, &options, &spec, &|n| {
                if let Some(b) = &bar {
                    b.set_position(n as u64);
                }
            });
            if let Some(b) = &bar {
                b.finish_and_clear();
            }
            let rows = match rows {
                Ok(r) => r,
                Err(study::doe::DoeError::Model(e)) => return Err(e.into()),
                Err(e) => bail!("{e}"),
            };
            if let Some(dir) = &out {
                report::doe::write_doe(dir, &rows)?;
            }
            if json {
                println!("{}", serde_json::to_string_pretty(&rows)?);
            } else {
                print!("{}", report::doe::doe_table(&rows));
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Sensitivity { model, params, step, speed, json } => {
            let source = model_source(&model);
            let options = load_options(&model);
            let speeds = match &speed {
                Some(s) => quantity_list(s, Dimension::AngularVelocity, "speed")?,
                None => Vec::new(),
            };
            let result = study::doe::run_sensitivity(&source, &options, &params, step, &speeds, &|_| {});
            let result = match result {
                Ok(r) => r,
                Err(study::doe::DoeError::Model(e)) => return Err(e.into()),
                Err(e) => bail!("{e}"),
            };
            if json {
                println!("{}", serde_json::to_string_pretty(&result)?);
            } else {
                print!("{}", report::doe::sensitivity_table(&result));
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Strip { model, axes, measured, out, report_file, no_report, json } => {
            let source = model_source(&model);
            let options = load_options(&model);
            let full = load(&source, &options)?;
            let mut strip = study::strip::StripOptions::default();
            if let Some(speeds) = axes.speeds()? {
                strip.speeds = speeds;
            }
            if let Some(temps) = axes.oil_temperatures()? {
                strip.oil_temperatures = temps;
            }
            if let Some(oils) = axes.oils() {
                strip.oils = oils;
            }
            if let Some(path) = &measured {
                let text = std::fs::read_to_string(path)
                    .map_err(|e| anyhow::anyhow!("cannot read measured data `{}`: {e}", path.display()))?;
                strip.measured = study::strip::read_measured(&text, &path.display().to_string(), &full)?;
            }
            let total = {
                let configs = study::strip::sequence(&full)?.len() + 1;
                let speeds = if strip.speeds.is_empty() { 10 } else { strip.speeds.len() };
                let temps = strip.oil_temperatures.len().max(1);
                configs * speeds * temps * strip.oils.len().max(1)
            };
            let bar = (std::io::stderr().is_terminal() && !json).then(|| {
                let b = indicatif::ProgressBar::new(total as u64);
                b.set_style(
                    indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} strip-test points {elapsed}")
                        .expect("valid template"),
                );
                b
            });
            let started = std::time::Instant::now();
            let src = study::strip::StripSource { source: &source, options: &options };
            let result = study::strip::run_strip(&src, &strip, &|n| {
                if let Some(b) = &bar {
                    b.set_position(n as u64);
                }
            });
            if let Some(b) = &bar {
                b.finish_and_clear();
            }
            let result = match result {
                Ok(r) => r,
                Err(study::strip::StripError::Model(e)) => return Err(e.into()),
                Err(e) => bail!("{e}"),
            };
            let html = report::html::strip_report(&result);
            if let Some(dir) = &out {
                report::strip::write_strip(dir, &result, Some(&html))?;
            }
            if !no_report {
                report::html::write_report(&report_file, &html)?;
            }
            if json {
                println!("{}", serde_json::to_string_pretty(&result)?);
            } else {
                print!("{}", report::strip::strip_table(&result));
                eprintln!("strip test solved in {:.2} s", started.elapsed().as_secs_f64());
                if !no_report {
                    eprintln!("report written to {}", report_file.display());
                }
                if let Some(dir) = &out {
                    eprintln!("results written to {}", dir.display());
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Warmup { model, speed, duration, step, start_temperature, out, json } => {
            let mut m = load_model(&model)?;
            let speed = speed.as_deref().map(|s| quantity(s, Dimension::AngularVelocity, "speed")).transpose()?;
            let settings = study::warmup::WarmupSettings {
                duration: quantity(&duration, Dimension::Time, "duration")?,
                step: quantity(&step, Dimension::Time, "step")?,
                start_temperature: start_temperature
                    .as_deref()
                    .map(|s| quantity(s, Dimension::Temperature, "start-temperature"))
                    .transpose()?,
            };
            let op = study::operating_point(&m, speed, None);
            let started = std::time::Instant::now();
            let r = match study::warmup::warmup(&mut m, op, settings) {
                Ok(r) => r,
                Err(study::warmup::WarmupError::Model(e)) => return Err(e.into()),
                Err(e) => bail!("{e}"),
            };
            if let Some(dir) = &out {
                study::warmup::write_warmup(dir, &r)?;
            }
            if json {
                println!("{}", serde_json::to_string_pretty(&r)?);
            } else {
                print!("{}", study::warmup::warmup_table(&r));
                eprintln!("solved in {:.3} s", started.elapsed().as_secs_f64());
                if let Some(dir) = &out {
                    eprintln!("warmup.csv written to {}", dir.display());
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Bench { repeat, json } => {
            let threads = rayon::current_num_threads();
            if !json {
                println!("{:<48} {:>7} {:>10} {:>12}   ({threads} threads)", "case", "points", "median", "per point");
            }
            let cases = study::bench::run_bench(repeat, &mut |c| {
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
        Command::Validate { json } => {
            let checks = study::validate::all();
            if json {
                println!("{}", serde_json::to_string_pretty(&checks)?);
            } else {
                print!("{}", report::validate::validate_table(&checks));
            }
            Ok(if checks.iter().all(|c| c.pass) { ExitCode::SUCCESS } else { ExitCode::from(1) })
        }
        Command::Check { model } => {
            let m = load_model(&model)?;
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
        Command::Resolve { model } => {
            let m = load_model(&model)?;
            study::check(&m)?;
            print!("{}", m.resolved_yaml());
            Ok(ExitCode::SUCCESS)
        }
        Command::Graph { model } => {
            let m = load_model(&model)?;
            print!("{}", graph::to_dot(&m));
            Ok(ExitCode::SUCCESS)
        }
        Command::Bearing(b) => {
            use tribograph::study::bearing::{self, BearingCase, CalcFidelity, CalcSupply, Given};
            let fidelity = match b.fidelity.as_str() {
                "qss" => CalcFidelity::Qss,
                "map" => CalcFidelity::Map,
                "hd" => CalcFidelity::Hd,
                other => bail!("--fidelity `{other}`: valid values are qss, map, hd"),
            };
            let jfo = match b.cavitation.as_str() {
                "jfo" => true,
                "swift-stieber" | "swift_stieber" | "reynolds" => false,
                other => bail!("--cavitation `{other}`: valid values are jfo, swift-stieber"),
            };
            let given = match (b.eccentricity, &b.load) {
                (Some(e), None) => Given::Eccentricity(e),
                (None, Some(w)) => Given::Load(quantity(w, Dimension::Force, "load")?),
                _ => bail!("give exactly one of --eccentricity and --load"),
            };
            let pressure = quantity(&b.supply_pressure, Dimension::Pressure, "supply-pressure")?;
            let supply = match (&b.supply_hole, &b.supply_groove) {
                (None, None) => CalcSupply::MaxFilmLine,
                (Some(d), None) => {
                    CalcSupply::Hole { diameter: quantity(d, Dimension::Length, "supply-hole")?, pressure }
                }
                (None, Some(w)) => {
                    CalcSupply::Groove { width: quantity(w, Dimension::Length, "supply-groove")?, pressure }
                }
                _ => bail!("give at most one of --supply-hole and --supply-groove"),
            };
            let case = BearingCase {
                fidelity,
                diameter: quantity(&b.diameter, Dimension::Length, "diameter")?,
                width: quantity(&b.width, Dimension::Length, "width")?,
                clearance: quantity(&b.clearance, Dimension::Length, "clearance")?,
                viscosity: quantity(&b.viscosity, Dimension::Viscosity, "viscosity")?,
                speed: quantity(&b.speed, Dimension::AngularVelocity, "speed")?,
                given,
                jfo,
                supply,
            };
            let r = bearing::solve(&case).map_err(|e| anyhow::anyhow!(e))?;
            if b.json {
                println!("{}", serde_json::to_string_pretty(&r)?);
            } else {
                println!(
                    "fidelity              {}{}",
                    r.fidelity.name(),
                    match (r.fidelity, jfo) {
                        (bearing::CalcFidelity::Hd, true) => " (JFO cavitation)",
                        (bearing::CalcFidelity::Hd, false) => " (Swift-Stieber cavitation)",
                        _ => "",
                    }
                );
                println!("eccentricity          {:.5}", r.eccentricity);
                println!("attitude angle        {:.3} deg", r.attitude_deg);
                println!("load                  {:.2} N", r.load_n);
                println!("Sommerfeld number     {:.5}", r.sommerfeld);
                println!("friction coefficient  {:.6}", r.friction_coefficient);
                println!("friction torque       {:.5} N.m", r.friction_torque_nm);
                println!("peak pressure         {:.4e} Pa", r.pmax_pa);
                println!("inlet flow            {:.4e} m3/s", r.flow_m3_per_s);
                println!("side flow             {:.4e} m3/s", r.side_flow_m3_per_s);
                println!("min film thickness    {:.4e} m", r.min_film_thickness_m);
                println!(
                    "iterations            {} ({})",
                    r.iterations,
                    if r.converged { "converged" } else { "NOT converged" }
                );
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Schema => {
            println!("{}", serde_json::to_string_pretty(&schema::model_schema())?);
            Ok(ExitCode::SUCCESS)
        }
        Command::List { block_type } => {
            match block_type {
                None => {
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
                Some(tag) => {
                    let Some(bt) = registry::block_type(&tag) else {
                        let known: Vec<&str> = registry::block_types().iter().map(|t| t.tag).collect();
                        let hint = tribograph::model::node::nearest(&tag, known.iter().copied())
                            .map(|n| format!("did you mean `{n}`? "))
                            .unwrap_or_default();
                        bail!("unknown block type `{tag}` ({hint}known types: {})", known.join(", "));
                    };
                    print!("{}", describe_type(bt));
                }
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn describe_type(bt: &registry::BlockType) -> String {
    use std::fmt::Write as _;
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
    let port = |out: &mut String, d: &tribograph_components::block::PortDef, input: bool| {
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
