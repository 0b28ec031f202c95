//! The bearing fidelities on the same dynamic loads: the MD13 at its operating point with the
//! main and big-end bearings at `qss`, `map` (short-bearing and hd-table mobility) and `hd`
//! (`swift_stieber`, the default, on the library bearing; then with the groove feed of
//! docs/engine-data.md note B3 at both cavitation settings: `jfo`, the transient
//! mass-conserving film, and `swift_stieber`; `--cavitation jfo` or `--cavitation
//! swift_stieber` runs only those),
//! printing the cycle figures of `cyl1/big_end` and `main4` (minimum film, mean friction power,
//! peak pressure) as the Markdown table of docs/validation.md, and writing their orbits
//! (journal centre e/c over the cycle) to docs/img/orbit_big_end.svg and orbit_main4.svg.
//!
//! `cargo run --release --example bearing_orbits [-- --cavitation jfo|swift_stieber]`

use plotters::prelude::*;
use tribograph::model::{load, LoadOptions, ModelSource, DEFAULT_MODEL};
use tribograph::study;

/// One fidelity's orbit: its label and the journal centre (x/c, y/c) at every step.
type Orbit = (String, Vec<(f64, f64)>);

struct Case {
    label: &'static str,
    overrides: Vec<String>,
}

fn main() {
    tribograph_components::link();
    if let Err(e) = run() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let only = args.iter().position(|a| a == "--cavitation").and_then(|i| args.get(i + 1)).map(String::as_str);
    if let Some(c) = only {
        if c != "jfo" && c != "swift_stieber" {
            return Err(format!("--cavitation {c}: valid are jfo, swift_stieber").into());
        }
    }
    let set = |fidelity: &str, option: Option<(&str, &str)>| {
        let mut v = vec![format!("main*.fidelity={fidelity}"), format!("cyl*/big_end.fidelity={fidelity}")];
        if let Some((key, value)) = option {
            v.push(format!("main*.{key}={value}"));
            v.push(format!("cyl*/big_end.{key}={value}"));
        }
        v
    };
    let mut cases = vec![
        Case { label: "qss", overrides: set("qss", None) },
        Case { label: "map (short bearing)", overrides: set("map", None) },
        Case { label: "map (hd table)", overrides: set("map", Some(("mobility", "hd_table"))) },
    ];
    if only.is_none_or(|c| c == "swift_stieber") {
        cases.push(Case { label: "hd (Swift-Stieber)", overrides: set("hd", Some(("cavitation", "swift_stieber"))) });
    }
    // With the feed of docs/engine-data.md note B3 (a groove at gallery pressure), which the
    // mass-conserving film needs, at both cavitation settings.
    let feed = ["supply_groove_width=5mm", "supply_pressure=4bar"];
    for (cavitation, label) in [("jfo", "hd (JFO, groove feed)"), ("swift_stieber", "hd (Swift-Stieber, groove feed)")]
    {
        if only.is_none_or(|c| c == cavitation) {
            let mut overrides = set("hd", Some(("cavitation", cavitation)));
            for f in feed {
                overrides.push(format!("main*.{f}"));
                overrides.push(format!("cyl*/big_end.{f}"));
            }
            cases.push(Case { label, overrides });
        }
    }
    let bearings = ["cyl1/big_end", "main4"];
    let mut orbits: Vec<Vec<Orbit>> = vec![Vec::new(); bearings.len()];
    println!("| bearing | fidelity | min film (um) | at (deg) | mean friction power (W) | peak pressure (MPa) | cycles | run time (s) |");
    println!("|---|---|---|---|---|---|---|---|");
    for case in &cases {
        let options = LoadOptions { overrides: case.overrides.clone(), library_dir: None, ..Default::default() };
        let model = load(&ModelSource::Embedded(DEFAULT_MODEL.into()), &options)?;
        let op = model.operating_point.to_runtime();
        let t0 = std::time::Instant::now();
        let result = study::run(&model, op)?;
        let seconds = t0.elapsed().as_secs_f64();
        for (bi, b) in bearings.iter().enumerate() {
            let trace = |port: &str| result.trace(&format!("{b}.{port}")).ok_or(format!("no trace {b}.{port}"));
            let h = trace("min_film_thickness")?;
            let p = trace("friction_power")?;
            let pk = trace("peak_pressure")?;
            let (ex, ey) = (trace("eccentricity_x")?, trace("eccentricity_y")?);
            let (k_min, h_min) =
                h.iter().enumerate().fold((0, f64::INFINITY), |m, (i, &v)| if v < m.1 { (i, v) } else { m });
            let mean_power = p.iter().sum::<f64>() / p.len() as f64;
            let peak = pk.iter().fold(0.0f64, |m, &v| m.max(v));
            println!(
                "| {b} | {} | {:.2} | {:.1} | {:.1} | {:.1} | {} | {:.2} |",
                case.label,
                h_min * 1e6,
                result.crank_angle_deg[k_min],
                mean_power,
                peak / 1e6,
                result.summary.cycles,
                seconds
            );
            orbits[bi].push((case.label.to_string(), ex.into_iter().zip(ey).collect()));
        }
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/img");
    std::fs::create_dir_all(&dir)?;
    for (bi, b) in bearings.iter().enumerate() {
        let file = dir.join(format!("orbit_{}.svg", if bi == 0 { "big_end" } else { "main4" }));
        plot_orbits(&file, b, &orbits[bi])?;
        println!("wrote {}", file.display());
    }
    Ok(())
}

fn plot_orbits(file: &std::path::Path, bearing: &str, orbits: &[Orbit]) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(file, (640, 640)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(format!("MD13 {bearing}: journal centre orbit (e/c, load frame)"), ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(44)
        .build_cartesian_2d(-1.05f64..1.05f64, -1.05f64..1.05f64)?;
    chart.configure_mesh().x_desc("x / c").y_desc("y / c").draw()?;
    // The clearance circle.
    chart.draw_series(LineSeries::new(
        (0..=360).map(|k| {
            let a = (k as f64).to_radians();
            (a.cos(), a.sin())
        }),
        &BLACK,
    ))?;
    let colours = [BLUE, RED, GREEN, MAGENTA, CYAN];
    for (k, (label, points)) in orbits.iter().enumerate() {
        let colour = colours[k % colours.len()];
        let mut closed = points.clone();
        if let Some(&first) = points.first() {
            closed.push(first);
        }
        chart
            .draw_series(LineSeries::new(closed, colour.stroke_width(2)))?
            .label(label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(2)));
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw()?;
    root.present()?;
    Ok(())
}
