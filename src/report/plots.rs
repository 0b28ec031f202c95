//! SVG plots for the HTML reports, drawn with plotters' SVG backend.
//!
//! Every function takes plain numbers and returns one complete `<svg>` element as a string, so
//! the plots are usable outside the reports too. Text is written as SVG `<text>` elements with a
//! generic font family (`sans-serif`): the viewer's browser picks the font, no font file is read
//! or embedded, and the output is a pure function of the input (snapshot-testable).
//!
//! Points that are not finite (NaN outputs of a fidelity that does not compute a quantity) are
//! left out: a line breaks where its data is missing, and a series with no finite point is not
//! drawn. Bad shapes (a contour grid whose rows do not match its axes) give a small SVG that says
//! what is wrong instead of a plot; nothing here panics on data.

use std::error::Error;

use plotters::chart::MeshStyle;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Width of a full-width plot, px.
pub const WIDTH: u32 = 860;
/// Height of a full-width plot, px.
pub const HEIGHT: u32 = 380;
/// Width of the legend panel on the right of a plot, px.
const LEGEND_WIDTH: u32 = 220;
/// Font family of all text (resolved by the viewer).
const FONT: &str = "sans-serif";

/// Line colours: the Tableau 10 palette, then darker variants of it.
const PALETTE: [(u8, u8, u8); 10] = [
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
    (188, 189, 34),
    (23, 190, 207),
];

/// The colour of series `i`.
pub fn colour(i: usize) -> RGBColor {
    let (r, g, b) = PALETTE[i % PALETTE.len()];
    // Past the first ten, cycle through darker shades so that neighbours still differ.
    let shade = 1.0 - 0.3 * ((i / PALETTE.len()) % 3) as f64;
    RGBColor((r as f64 * shade) as u8, (g as f64 * shade) as u8, (b as f64 * shade) as u8)
}

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Stroke {
    /// A solid line.
    #[default]
    Solid,
    /// A dashed line.
    Dashed,
    /// Markers only (measured data).
    Markers,
    /// A solid line with a marker at every point.
    LineMarkers,
    /// A filled area (legend swatch of a stacked layer; drawn as a solid line in line plots).
    Fill,
}

/// One named series of (x, y) points.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates (same length as `x`).
    pub y: Vec<f64>,
    /// Line or markers.
    pub stroke: Stroke,
    /// Palette index of its colour.
    pub colour: usize,
}

impl Series {
    /// A solid line in colour `colour`.
    pub fn line(name: impl Into<String>, x: Vec<f64>, y: Vec<f64>, colour: usize) -> Self {
        Series { name: name.into(), x, y, stroke: Stroke::Solid, colour }
    }

    /// The same series drawn with `stroke`.
    pub fn with_stroke(mut self, stroke: Stroke) -> Self {
        self.stroke = stroke;
        self
    }

    fn finite_points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.x.iter().zip(&self.y).map(|(&x, &y)| (x, y)).filter(|(x, y)| x.is_finite() && y.is_finite())
    }

    fn has_data(&self) -> bool {
        self.finite_points().next().is_some()
    }

    /// Runs of consecutive finite points (a line breaks at missing data), thinned to at most
    /// `max_points` points per run for file size (every k-th point, the last always kept).
    fn runs(&self, max_points: usize) -> Vec<Vec<(f64, f64)>> {
        let mut runs = Vec::new();
        let mut run: Vec<(f64, f64)> = Vec::new();
        for (&x, &y) in self.x.iter().zip(&self.y) {
            if x.is_finite() && y.is_finite() {
                run.push((x, y));
            } else if !run.is_empty() {
                runs.push(std::mem::take(&mut run));
            }
        }
        if !run.is_empty() {
            runs.push(run);
        }
        for r in &mut runs {
            if r.len() > max_points && max_points >= 2 {
                let stride = r.len().div_ceil(max_points);
                let last = *r.last().expect("non-empty");
                let mut thinned: Vec<(f64, f64)> = r.iter().step_by(stride).copied().collect();
                if thinned.last() != Some(&last) {
                    thinned.push(last);
                }
                *r = thinned;
            }
        }
        runs
    }
}

/// An f64 axis with given tick positions (automatic ones when none are given).
#[derive(Clone)]
struct TickedAxis {
    inner: RangedCoordf64,
    ticks: Vec<f64>,
}

fn axis(lo: f64, hi: f64, ticks: &[f64]) -> TickedAxis {
    let ticks = ticks.iter().copied().filter(|t| *t >= lo.min(hi) && *t <= hi.max(lo)).collect();
    TickedAxis { inner: (lo..hi).into(), ticks }
}

impl Ranged for TickedAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if self.ticks.is_empty() {
            self.inner.key_points(hint)
        } else if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.inner.range()
    }
}

type DrawResult = Result<(), Box<dyn Error>>;

/// Render with `draw` onto an SVG of `size`; on a drawing error, an SVG saying so.
fn render(size: (u32, u32), draw: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> DrawResult) -> String {
    let mut svg = String::new();
    let outcome = {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        let r = root.fill(&WHITE).map_err(|e| e.into()).and_then(|_| draw(&root));
        r.and_then(|_| root.present().map_err(|e| e.into()))
    };
    match outcome {
        Ok(()) => svg,
        Err(e) => message_svg(&format!("plot could not be drawn: {e}")),
    }
}

/// The chart frame every full-width plot shares: caption, margin and label areas (`y_label_area`
/// px for the value labels on the left).
fn chart_frame<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, Shift>,
    title: &str,
    y_label_area: u32,
) -> ChartBuilder<'a, 'b, SVGBackend<'b>> {
    let mut builder = ChartBuilder::on(area);
    builder.caption(title, (FONT, 19)).margin(10).x_label_area_size(44).y_label_area_size(y_label_area);
    builder
}

/// The mesh style every full-width plot shares: axis descriptions (empty: none), label fonts,
/// faint minor grid lines. The caller adds formatters and what it disables, then draws.
fn style_mesh<X: Ranged, Y: Ranged>(mesh: &mut MeshStyle<'_, '_, X, Y, SVGBackend<'_>>, x_label: &str, y_label: &str) {
    if !x_label.is_empty() {
        mesh.x_desc(x_label);
    }
    if !y_label.is_empty() {
        mesh.y_desc(y_label);
    }
    mesh.label_style((FONT, 14))
        .axis_desc_style((FONT, 15))
        .light_line_style(RGBColor(242, 242, 242))
        .max_light_lines(4);
}

/// A small SVG holding one line of text: what stands in for a plot that has nothing to show.
pub fn message_svg(text: &str) -> String {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, 60)).into_drawing_area();
        let _ = root.fill(&WHITE);
        let _ = root.draw(&Text::new(text.to_string(), (10, 22), (FONT, 15).into_font().color(&BLACK)));
        let _ = root.present();
    }
    svg
}

/// A range covering `values` with a margin, never empty; `zero` includes 0.
fn value_range(values: impl Iterator<Item = f64>, zero: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if zero {
        lo = lo.min(0.0);
        hi = hi.max(0.0);
    }
    let span = hi - lo;
    if span <= f64::EPSILON * hi.abs().max(lo.abs()).max(1e-300) {
        let d = if hi.abs() > 0.0 { 0.1 * hi.abs() } else { 1.0 };
        return (lo - d, hi + d);
    }
    let pad = 0.05 * span;
    let lo = if zero && lo >= 0.0 { lo } else { lo - pad };
    let hi = if zero && hi <= 0.0 { hi } else { hi + pad };
    (lo, hi)
}

/// Tick label text with as many digits as the axis span needs.
fn tick(v: f64, span: f64) -> String {
    let v = if v.abs() < 1e-12 * span.abs() { 0.0 } else { v };
    let mag = span.abs().log10().floor();
    if span.abs() >= 1e5 || (span.abs() < 1e-3 && span > 0.0) {
        return format!("{v:.2e}");
    }
    let decimals = (1.0 - mag).clamp(0.0, 6.0) as usize;
    format!("{v:.decimals$}")
}

/// Truncate a legend entry to `n` characters.
fn short(name: &str, n: usize) -> String {
    if name.chars().count() <= n {
        name.to_string()
    } else {
        let mut s: String = name.chars().take(n - 1).collect();
        s.push('…');
        s
    }
}

/// Draw a legend in `area`: a swatch (line, dashed line or marker) and the name per entry.
fn draw_legend(area: &DrawingArea<SVGBackend, Shift>, entries: &[(String, RGBColor, Stroke)]) -> DrawResult {
    let font = (FONT, 14).into_font().color(&BLACK);
    for (i, (name, c, stroke)) in entries.iter().enumerate() {
        let y = 34 + 18 * i as i32;
        match stroke {
            Stroke::Fill => {
                area.draw(&Rectangle::new([(8, y), (30, y + 12)], c.mix(0.85).filled()))?;
            }
            Stroke::Solid | Stroke::LineMarkers => {
                area.draw(&PathElement::new(vec![(8, y + 6), (30, y + 6)], c.stroke_width(3)))?;
                if *stroke == Stroke::LineMarkers {
                    area.draw(&Circle::new((19, y + 6), 3, c.filled()))?;
                }
            }
            Stroke::Dashed => {
                area.draw(&PathElement::new(vec![(8, y + 6), (14, y + 6)], c.stroke_width(3)))?;
                area.draw(&PathElement::new(vec![(18, y + 6), (24, y + 6)], c.stroke_width(3)))?;
                area.draw(&PathElement::new(vec![(28, y + 6), (30, y + 6)], c.stroke_width(3)))?;
            }
            Stroke::Markers => {
                area.draw(&Cross::new((19, y + 6), 5, c.stroke_width(2)))?;
            }
        }
        area.draw(&Text::new(short(name, 32), (36, y), font.clone()))?;
    }
    Ok(())
}

/// Height that fits a legend of `n` entries beside a plot of `height`.
fn height_for_legend(height: u32, n: usize) -> u32 {
    height.max(50 + 18 * n as u32)
}

/// A line plot of several series against a common abscissa.
///
/// `x_ticks`: fixed tick positions (e.g. every 90 deg of crank angle) or `None` for automatic
/// ones; the x range then spans the ticks and the data.
pub fn line_svg(title: &str, x_label: &str, y_label: &str, series: &[Series], x_ticks: Option<&[f64]>) -> String {
    let drawn: Vec<&Series> = series.iter().filter(|s| s.has_data()).collect();
    if drawn.is_empty() {
        return message_svg(&format!("{title}: no finite data to plot"));
    }
    let xs = drawn.iter().flat_map(|s| s.finite_points().map(|p| p.0));
    let ticks: Vec<f64> = x_ticks.map(|t| t.to_vec()).unwrap_or_default();
    let (x0, x1) = if ticks.is_empty() {
        value_range(xs, false)
    } else {
        let (a, b) = value_range(xs.chain(ticks.iter().copied()), false);
        let lo = ticks.iter().copied().fold(f64::INFINITY, f64::min).min(a);
        let hi = ticks.iter().copied().fold(f64::NEG_INFINITY, f64::max).max(b);
        (lo, hi)
    };
    // Non-negative quantities (powers, film thicknesses) are shown from zero.
    let nonnegative = drawn.iter().all(|s| s.finite_points().all(|p| p.1 >= 0.0));
    let (y0, y1) = value_range(drawn.iter().flat_map(|s| s.finite_points().map(|p| p.1)), nonnegative);
    let legend: Vec<(String, RGBColor, Stroke)> =
        drawn.iter().map(|s| (s.name.clone(), colour(s.colour), s.stroke)).collect();
    let height = height_for_legend(HEIGHT, legend.len());
    render((WIDTH, height), |root| {
        let (plot, legend_area) = root.split_horizontally(WIDTH - LEGEND_WIDTH);
        let mut chart = chart_frame(&plot, title, 70).build_cartesian_2d(axis(x0, x1, &ticks), y0..y1)?;
        let (xs, ys) = (x1 - x0, y1 - y0);
        let xf = |v: &f64| tick(*v, xs);
        let yf = |v: &f64| tick(*v, ys);
        let mut mesh = chart.configure_mesh();
        style_mesh(&mut mesh, x_label, y_label);
        mesh.x_label_formatter(&xf).y_label_formatter(&yf);
        if ticks.is_empty() {
            mesh.x_labels(10);
        }
        mesh.draw()?;
        for s in &drawn {
            let c = colour(s.colour);
            for run in s.runs(900) {
                match s.stroke {
                    Stroke::Solid | Stroke::Fill => {
                        chart.draw_series(LineSeries::new(run, c.stroke_width(2)))?;
                    }
                    Stroke::LineMarkers => {
                        chart.draw_series(LineSeries::new(run.clone(), c.stroke_width(2)))?;
                        chart.draw_series(run.into_iter().map(|p| Circle::new(p, 3, c.filled())))?;
                    }
                    Stroke::Dashed => {
                        chart.draw_series(DashedLineSeries::new(run, 8, 5, c.stroke_width(2)))?;
                    }
                    Stroke::Markers => {
                        chart.draw_series(run.into_iter().map(|p| Cross::new(p, 5, c.stroke_width(2))))?;
                    }
                }
            }
        }
        draw_legend(&legend_area, &legend)
    })
}

/// Tick positions every `step` over `[0, end]` (crank angle axes).
pub fn ticks_every(end: f64, step: f64) -> Vec<f64> {
    if !(end > 0.0 && step > 0.0) {
        return vec![0.0];
    }
    let n = (end / step + 1e-9).floor() as usize;
    (0..=n).map(|i| i as f64 * step).collect()
}

/// A stacked area plot: `layers` (name, one value per `x`) piled on each other in order, the top
/// edge the total; `overlay` series (a measured total, the dynamometer) drawn over it.
pub fn stacked_area_svg(
    title: &str,
    x_label: &str,
    y_label: &str,
    x: &[f64],
    layers: &[(String, Vec<f64>)],
    overlay: &[Series],
) -> String {
    if x.is_empty() || layers.is_empty() {
        return message_svg(&format!("{title}: nothing to plot"));
    }
    if let Some((name, _)) = layers.iter().find(|(_, v)| v.len() != x.len()) {
        return message_svg(&format!("{title}: layer `{name}` has a different number of points than the axis"));
    }
    // Cumulative tops, non-finite values counted as zero (a block absent at that point).
    let mut tops: Vec<Vec<f64>> = Vec::with_capacity(layers.len());
    let mut acc = vec![0.0; x.len()];
    for (_, v) in layers {
        for (a, &val) in acc.iter_mut().zip(v) {
            if val.is_finite() {
                *a += val;
            }
        }
        tops.push(acc.clone());
    }
    let (x0, x1) = value_range(x.iter().copied(), false);
    let overlay_y = overlay.iter().flat_map(|s| s.finite_points().map(|p| p.1));
    let (y0, y1) = value_range(tops.iter().flatten().copied().chain(overlay_y), true);
    let mut legend: Vec<(String, RGBColor, Stroke)> =
        layers.iter().enumerate().rev().map(|(i, (n, _))| (n.clone(), colour(i), Stroke::Fill)).collect();
    legend.extend(overlay.iter().filter(|s| s.has_data()).map(|s| (s.name.clone(), colour(s.colour), s.stroke)));
    let height = height_for_legend(HEIGHT, legend.len());
    render((WIDTH, height), |root| {
        let (plot, legend_area) = root.split_horizontally(WIDTH - LEGEND_WIDTH);
        let mut chart = chart_frame(&plot, title, 70).build_cartesian_2d(axis(x0, x1, x), y0..y1)?;
        let (xs, ys) = (x1 - x0, y1 - y0);
        let xf = |v: &f64| tick(*v, xs);
        let yf = |v: &f64| tick(*v, ys);
        let mut mesh = chart.configure_mesh();
        style_mesh(&mut mesh, x_label, y_label);
        mesh.x_label_formatter(&xf).y_label_formatter(&yf).draw()?;
        for (i, top) in tops.iter().enumerate().rev() {
            let c = colour(i);
            let pts: Vec<(f64, f64)> = x.iter().copied().zip(top.iter().copied()).collect();
            chart.draw_series(AreaSeries::new(pts, 0.0, c.mix(0.85)).border_style(c.stroke_width(1)))?;
        }
        for s in overlay {
            let c = colour(s.colour);
            for run in s.runs(900) {
                match s.stroke {
                    Stroke::Markers => {
                        chart.draw_series(run.into_iter().map(|p| Cross::new(p, 6, BLACK.stroke_width(2))))?;
                    }
                    Stroke::Dashed => {
                        chart.draw_series(DashedLineSeries::new(run, 8, 5, c.stroke_width(2)))?;
                    }
                    Stroke::Solid | Stroke::Fill | Stroke::LineMarkers => {
                        chart.draw_series(LineSeries::new(run.clone(), c.stroke_width(2)))?;
                        chart.draw_series(run.into_iter().map(|p| Circle::new(p, 3, c.filled())))?;
                    }
                }
            }
        }
        let legend: Vec<_> =
            legend.iter().map(|(n, c, s)| (n.clone(), if *s == Stroke::Markers { BLACK } else { *c }, *s)).collect();
        draw_legend(&legend_area, &legend)
    })
}

/// Horizontal bars, one per (name, value), top to bottom in the given order, with the value
/// printed at the end of each bar.
pub fn bars_svg(title: &str, value_label: &str, bars: &[(String, f64)]) -> String {
    let bars: Vec<&(String, f64)> = bars.iter().filter(|(_, v)| v.is_finite()).collect();
    if bars.is_empty() {
        return message_svg(&format!("{title}: nothing to plot"));
    }
    let n = bars.len();
    let longest = bars.iter().map(|(s, _)| s.chars().count()).max().unwrap_or(4).min(32);
    let label_area = (longest as u32 * 7 + 16).max(60);
    let height = (70 + 24 * n as u32).max(150);
    let (v0, v1) = value_range(bars.iter().map(|(_, v)| *v), true);
    let v1 = v1 + 0.12 * (v1 - v0); // room for the value text
    let names: Vec<String> = bars.iter().map(|(s, _)| short(s, 32)).collect();
    let keys: Vec<f64> = (0..n).map(|i| i as f64).collect();
    render((WIDTH, height), |root| {
        let mut chart = chart_frame(root, title, label_area)
            .build_cartesian_2d(axis(v0, v1, &[]), axis(-0.6, n as f64 - 0.4, &keys))?;
        let span = v1 - v0;
        let xf = |v: &f64| tick(*v, span);
        let yf = |v: &f64| {
            let i = v.round();
            if (v - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < n {
                names[n - 1 - i as usize].clone()
            } else {
                String::new()
            }
        };
        let mut mesh = chart.configure_mesh();
        style_mesh(&mut mesh, value_label, "");
        mesh.x_label_formatter(&xf).y_label_formatter(&yf).disable_y_mesh().draw()?;
        for (k, (_, v)) in bars.iter().enumerate() {
            let yc = (n - 1 - k) as f64;
            let c = colour(0);
            chart.draw_series(std::iter::once(Rectangle::new([(0.0, yc - 0.35), (*v, yc + 0.35)], c.filled())))?;
            let text = tick(*v, span / 10.0);
            let anchor = (v.max(0.0) + 0.01 * span, yc + 0.25);
            chart.draw_series(std::iter::once(Text::new(text, anchor, (FONT, 13).into_font().color(&BLACK))))?;
        }
        Ok(())
    })
}

/// Grouped vertical bars: for every category (a speed), one bar per group (a configuration)
/// side by side; `measured[g][k]` (optional, same shape as the groups' values) is drawn as a
/// black cross on bar `g` of category `k`.
pub fn grouped_bars_svg(
    title: &str,
    x_label: &str,
    y_label: &str,
    categories: &[String],
    groups: &[(String, Vec<f64>)],
    measured: &[Vec<Option<f64>>],
) -> String {
    let nc = categories.len();
    let ng = groups.len();
    if nc == 0 || ng == 0 {
        return message_svg(&format!("{title}: nothing to plot"));
    }
    if let Some((name, _)) = groups.iter().find(|(_, v)| v.len() != nc) {
        return message_svg(&format!("{title}: group `{name}` has a different number of values than categories"));
    }
    let has_measured = measured.iter().flatten().any(|m| m.is_some_and(f64::is_finite));
    let measured_values = measured.iter().flatten().filter_map(|m| *m);
    let (y0, y1) = value_range(groups.iter().flat_map(|(_, v)| v.iter().copied()).chain(measured_values), true);
    let mut legend: Vec<(String, RGBColor, Stroke)> =
        groups.iter().enumerate().map(|(i, (n, _))| (n.clone(), colour(i), Stroke::Fill)).collect();
    if has_measured {
        legend.push(("measured".to_string(), BLACK, Stroke::Markers));
    }
    let keys: Vec<f64> = (0..nc).map(|i| i as f64).collect();
    let height = height_for_legend(HEIGHT, legend.len());
    render((WIDTH, height), |root| {
        let (plot, legend_area) = root.split_horizontally(WIDTH - LEGEND_WIDTH);
        let mut chart = chart_frame(&plot, title, 70).build_cartesian_2d(axis(-0.5, nc as f64 - 0.5, &keys), y0..y1)?;
        let ys = y1 - y0;
        let yf = |v: &f64| tick(*v, ys);
        let xf = |v: &f64| {
            let i = v.round();
            if (v - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < nc {
                categories[i as usize].clone()
            } else {
                String::new()
            }
        };
        let mut mesh = chart.configure_mesh();
        style_mesh(&mut mesh, x_label, y_label);
        mesh.x_label_formatter(&xf).y_label_formatter(&yf).disable_x_mesh().draw()?;
        let width = 0.8 / ng as f64;
        for (g, (_, values)) in groups.iter().enumerate() {
            let c = colour(g);
            let bars = values.iter().enumerate().filter(|(_, v)| v.is_finite()).map(|(k, &v)| {
                let left = k as f64 - 0.4 + g as f64 * width;
                Rectangle::new([(left, 0.0), (left + 0.92 * width, v)], c.filled())
            });
            chart.draw_series(bars)?;
        }
        for (g, row) in measured.iter().enumerate().take(ng) {
            let marks = row.iter().enumerate().filter_map(|(k, m)| {
                m.filter(|v| v.is_finite()).map(|v| {
                    let centre = k as f64 - 0.4 + (g as f64 + 0.46) * width;
                    Cross::new((centre, v), 6, BLACK.stroke_width(2))
                })
            });
            chart.draw_series(marks)?;
        }
        draw_legend(&legend_area, &legend)
    })
}

/// A journal orbit: the path of the journal centre (eccentricity components x/c, y/c) inside
/// the clearance circle (radius 1), a marker at the first point of each orbit.
pub fn orbit_svg(title: &str, orbits: &[Series]) -> String {
    let drawn: Vec<&Series> = orbits.iter().filter(|s| s.has_data()).collect();
    if drawn.is_empty() {
        return message_svg(&format!("{title}: no orbit data (the bearing has no film model at this fidelity)"));
    }
    let size = 340u32;
    let legend_height = if drawn.len() > 1 { 18 * drawn.len() as u32 + 10 } else { 0 };
    render((size, size + 12 + legend_height), |root| {
        let (plot, legend_area) = root.split_vertically(size + 12);
        let mut chart = ChartBuilder::on(&plot)
            .caption(title, (FONT, 16))
            .margin(8)
            .x_label_area_size(36)
            .y_label_area_size(44)
            .build_cartesian_2d(-1.1..1.1, -1.1..1.1)?;
        let f = |v: &f64| format!("{v:.1}");
        chart
            .configure_mesh()
            .x_desc("x / c")
            .y_desc("y / c")
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 14))
            .x_label_formatter(&f)
            .y_label_formatter(&f)
            .x_labels(5)
            .y_labels(5)
            .light_line_style(RGBColor(242, 242, 242))
            .max_light_lines(4)
            .draw()?;
        let circle: Vec<(f64, f64)> = (0..=180)
            .map(|i| {
                let a = i as f64 / 180.0 * std::f64::consts::TAU;
                (a.cos(), a.sin())
            })
            .collect();
        chart.draw_series(LineSeries::new(circle, BLACK.stroke_width(1)))?;
        for s in &drawn {
            let c = colour(s.colour);
            for run in s.runs(900) {
                chart.draw_series(LineSeries::new(run, c.stroke_width(2)))?;
            }
            if let Some(p) = s.finite_points().next() {
                chart.draw_series(std::iter::once(Circle::new(p, 4, c.filled())))?;
            }
        }
        if drawn.len() > 1 {
            let entries: Vec<_> = drawn.iter().map(|s| (s.name.clone(), colour(s.colour), Stroke::Solid)).collect();
            let shifted = legend_area.margin(-24, 0, 0, 0);
            draw_legend(&shifted, &entries)?;
        }
        Ok(())
    })
}

/// Colour of `t` in [0, 1] on the viridis scale (linear between nine anchors of matplotlib's
/// viridis table).
fn viridis(t: f64) -> RGBColor {
    const ANCHORS: [(f64, f64, f64); 9] = [
        (68.0, 1.0, 84.0),
        (71.0, 45.0, 123.0),
        (59.0, 82.0, 139.0),
        (44.0, 113.0, 142.0),
        (33.0, 145.0, 140.0),
        (39.0, 173.0, 129.0),
        (92.0, 200.0, 99.0),
        (170.0, 220.0, 50.0),
        (253.0, 231.0, 37.0),
    ];
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    let s = t * (ANCHORS.len() - 1) as f64;
    let i = (s.floor() as usize).min(ANCHORS.len() - 2);
    let f = s - i as f64;
    let (a, b) = (ANCHORS[i], ANCHORS[i + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// "Nice" contour levels: about `n` equal steps of 1, 2 or 5 times a power of ten covering
/// `[lo, hi]`. Returns the level boundaries (first <= lo, last >= hi).
pub fn contour_levels(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) {
        return vec![0.0, 1.0];
    }
    if hi - lo <= f64::EPSILON * hi.abs().max(lo.abs()).max(1e-300) {
        let d = if hi.abs() > 0.0 { 0.05 * hi.abs() } else { 1.0 };
        return vec![lo - d, hi + d];
    }
    let raw = (hi - lo) / n.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * mag).find(|s| *s >= raw).unwrap_or(10.0 * mag);
    let first = (lo / step).floor() * step;
    let mut levels = vec![first];
    while *levels.last().expect("non-empty") < hi - 1e-12 * step {
        let next = first + levels.len() as f64 * step;
        levels.push(next);
    }
    levels
}

/// A filled contour plot of `z` over the grid `x` by `y`: `z[i][j]` is the value at
/// `(x[i], y[j])` (one row per x value), `x` and `y` increasing.
///
/// Each grid cell is sampled on a 16 x 16 subgrid by bilinear interpolation of its four corner
/// values and every sample is coloured by the band (between two contour levels) it falls in;
/// isolines at the band boundaries are traced by marching squares on the same subgrid (linear
/// interpolation along cell edges). A colour bar on the right gives the levels.
pub fn contour_svg(
    title: &str,
    x: &[f64],
    y: &[f64],
    z: &[Vec<f64>],
    x_label: &str,
    y_label: &str,
    z_label: &str,
) -> String {
    if x.len() < 2 || y.len() < 2 {
        return message_svg(&format!("{title}: a contour plot needs at least 2 x 2 grid points"));
    }
    if z.len() != x.len() || z.iter().any(|row| row.len() != y.len()) {
        return message_svg(&format!(
            "{title}: z must have {} rows (one per x) of {} values (one per y)",
            x.len(),
            y.len()
        ));
    }
    let increasing = |a: &[f64]| a.windows(2).all(|w| w[1] > w[0]);
    if !increasing(x) || !increasing(y) {
        return message_svg(&format!("{title}: the grid axes must increase"));
    }
    let (zlo, zhi) = z
        .iter()
        .flatten()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |a, &v| (a.0.min(v), a.1.max(v)));
    if !zlo.is_finite() {
        return message_svg(&format!("{title}: no finite values"));
    }
    let levels = contour_levels(zlo, zhi, 10);
    let nb = levels.len() - 1;
    let band_colour = |b: usize| viridis((b as f64 + 0.5) / nb as f64);
    let band_of = |v: f64| -> usize {
        let k = levels.partition_point(|l| *l <= v);
        k.saturating_sub(1).min(nb - 1)
    };
    // The fine grid: SUB samples per cell in each direction.
    const SUB: usize = 16;
    let fine = |axis: &[f64]| -> Vec<f64> {
        let mut out = Vec::new();
        for w in axis.windows(2) {
            for k in 0..SUB {
                out.push(w[0] + (w[1] - w[0]) * k as f64 / SUB as f64);
            }
        }
        out.push(*axis.last().expect("two or more"));
        out
    };
    let (fx, fy) = (fine(x), fine(y));
    let value_at = |u: usize, v: usize| -> f64 {
        // Node (u, v) of the fine grid: cell (i, j) and fractions.
        let (i, a) = ((u / SUB).min(x.len() - 2), (u as f64 / SUB as f64) - (u / SUB).min(x.len() - 2) as f64);
        let (j, b) = ((v / SUB).min(y.len() - 2), (v as f64 / SUB as f64) - (v / SUB).min(y.len() - 2) as f64);
        let (z00, z10, z01, z11) = (z[i][j], z[i + 1][j], z[i][j + 1], z[i + 1][j + 1]);
        z00 * (1.0 - a) * (1.0 - b) + z10 * a * (1.0 - b) + z01 * (1.0 - a) * b + z11 * a * b
    };
    let nodes: Vec<Vec<f64>> = (0..fx.len()).map(|u| (0..fy.len()).map(|v| value_at(u, v)).collect()).collect();
    let (x0, x1) = (x[0], x[x.len() - 1]);
    let (y0, y1) = (y[0], y[y.len() - 1]);
    let bar_width = 120u32;
    render((WIDTH, HEIGHT + 40), |root| {
        let (plot, bar_area) = root.split_horizontally(WIDTH - bar_width);
        let mut chart = chart_frame(&plot, title, 70).build_cartesian_2d(axis(x0, x1, x), axis(y0, y1, y))?;
        let (xs, ys) = (x1 - x0, y1 - y0);
        let xf = |v: &f64| tick(*v, xs);
        let yf = |v: &f64| tick(*v, ys);
        let mut mesh = chart.configure_mesh();
        style_mesh(&mut mesh, x_label, y_label);
        mesh.x_label_formatter(&xf).y_label_formatter(&yf).disable_mesh().draw()?;
        // Bands: each fine cell coloured by its centre value; runs of equal band along x merged
        // into one rectangle.
        for v in 0..fy.len() - 1 {
            let mut u = 0;
            while u < fx.len() - 1 {
                let centre = |u: usize| 0.25 * (nodes[u][v] + nodes[u + 1][v] + nodes[u][v + 1] + nodes[u + 1][v + 1]);
                let c0 = centre(u);
                if !c0.is_finite() {
                    u += 1;
                    continue;
                }
                let b = band_of(c0);
                let mut end = u + 1;
                while end < fx.len() - 1 && centre(end).is_finite() && band_of(centre(end)) == b {
                    end += 1;
                }
                chart.draw_series(std::iter::once(Rectangle::new(
                    [(fx[u], fy[v]), (fx[end], fy[v + 1])],
                    band_colour(b).filled(),
                )))?;
                u = end;
            }
        }
        // Isolines at the inner levels, marching squares on the fine grid.
        let line_style = RGBColor(40, 40, 40).mix(0.6).stroke_width(1);
        for &level in &levels[1..nb] {
            let mut segments: Vec<[(f64, f64); 2]> = Vec::new();
            for u in 0..fx.len() - 1 {
                for v in 0..fy.len() - 1 {
                    let corners = [
                        ((fx[u], fy[v]), nodes[u][v]),
                        ((fx[u + 1], fy[v]), nodes[u + 1][v]),
                        ((fx[u + 1], fy[v + 1]), nodes[u + 1][v + 1]),
                        ((fx[u], fy[v + 1]), nodes[u][v + 1]),
                    ];
                    if corners.iter().any(|c| !c.1.is_finite()) {
                        continue;
                    }
                    segments.extend(marching_square(&corners, level));
                }
            }
            chart.draw_series(segments.into_iter().map(|s| PathElement::new(s.to_vec(), line_style)))?;
        }
        // The grid points actually computed.
        let points: Vec<(f64, f64)> = x.iter().flat_map(|&a| y.iter().map(move |&b| (a, b))).collect();
        chart.draw_series(points.into_iter().map(|p| Circle::new(p, 2, WHITE.mix(0.8).filled())))?;
        // Colour bar.
        let mut bar = ChartBuilder::on(&bar_area)
            .margin_top(40)
            .margin_bottom(54)
            .margin_right(56)
            .y_label_area_size(0)
            .right_y_label_area_size(50)
            .build_cartesian_2d(0.0..1.0, axis(levels[0], levels[nb], &levels))?;
        let zs = levels[nb] - levels[0];
        let zf = |v: &f64| tick(*v, zs);
        bar.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(z_label)
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 14))
            .y_label_formatter(&zf)
            .draw()?;
        bar.draw_series(
            (0..nb).map(|b| Rectangle::new([(0.0, levels[b]), (1.0, levels[b + 1])], band_colour(b).filled())),
        )?;
        Ok(())
    })
}

/// The isoline segments of one square cell at `level` (marching squares; corners in order
/// around the cell; the saddle cases decided by the mean of the corners).
fn marching_square(corners: &[((f64, f64), f64); 4], level: f64) -> Vec<[(f64, f64); 2]> {
    let above: Vec<bool> = corners.iter().map(|c| c.1 >= level).collect();
    let crossing = |a: usize, b: usize| -> (f64, f64) {
        let ((pa, za), (pb, zb)) = (corners[a], corners[b]);
        let t = if (zb - za).abs() > 0.0 { ((level - za) / (zb - za)).clamp(0.0, 1.0) } else { 0.5 };
        (pa.0 + t * (pb.0 - pa.0), pa.1 + t * (pb.1 - pa.1))
    };
    // Edges k: corner k to corner k+1.
    let crossed: Vec<usize> = (0..4).filter(|&k| above[k] != above[(k + 1) % 4]).collect();
    match crossed.len() {
        2 => vec![[crossing(crossed[0], (crossed[0] + 1) % 4), crossing(crossed[1], (crossed[1] + 1) % 4)]],
        4 => {
            let mean = corners.iter().map(|c| c.1).sum::<f64>() / 4.0;
            let p: Vec<(f64, f64)> = (0..4).map(|k| crossing(k, (k + 1) % 4)).collect();
            // If the centre is on the same side as corner 0, the lines cut off corners 1 and 3.
            if (mean >= level) == above[0] {
                vec![[p[0], p[1]], [p[2], p[3]]]
            } else {
                vec![[p[3], p[0]], [p[1], p[2]]]
            }
        }
        _ => Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn count(s: &str, pat: &str) -> usize {
        s.matches(pat).count()
    }

    #[test]
    fn line_plot_renders_text_and_one_polyline_per_run() {
        let s = Series::line("a <b>", vec![0.0, 1.0, 2.0, 3.0], vec![1.0, f64::NAN, 2.0, 3.0], 0);
        let svg = line_svg("title & more", "x [deg]", "y [W]", &[s], None);
        assert!(svg.starts_with("<svg"), "{svg}");
        assert!(svg.contains("title &amp; more"));
        assert!(svg.contains("a &lt;b&gt;"));
        assert!(svg.contains("font-family=\"sans-serif\""));
        // The NaN splits the line: a single point run and a two point run.
        assert_eq!(count(&svg, "stroke=\"#1F77B4\" stroke-width=\"2\""), 2, "two runs: {svg}");
    }

    #[test]
    fn empty_data_gives_a_message_not_a_panic() {
        let s = Series::line("nan", vec![0.0, 1.0], vec![f64::NAN, f64::NAN], 0);
        assert!(line_svg("t", "x", "y", &[s], None).contains("no finite data"));
        assert!(contour_svg("m", &[1.0], &[1.0], &[vec![1.0]], "x", "y", "z").contains("at least 2 x 2"));
        assert!(contour_svg("m", &[1.0, 2.0], &[1.0, 2.0], &[vec![1.0]], "x", "y", "z").contains("rows"));
        assert!(grouped_bars_svg("g", "x", "y", &["a".into()], &[("c".into(), vec![])], &[]).contains("different"));
    }

    #[test]
    fn output_is_deterministic() {
        let s = Series::line("a", vec![0.0, 1.0, 2.0], vec![0.0, 1.0, 4.0], 1);
        assert_eq!(line_svg("t", "x", "y", std::slice::from_ref(&s), None), line_svg("t", "x", "y", &[s], None));
    }

    #[test]
    fn levels_are_round_and_cover_the_range() {
        let l = contour_levels(0.23, 1.87, 10);
        assert!(l[0] <= 0.23 && *l.last().unwrap() >= 1.87);
        let step = l[1] - l[0];
        assert!((step - 0.2).abs() < 1e-12, "{l:?}");
    }

    #[test]
    fn marching_square_finds_the_isoline_of_a_linear_field() {
        // z = x on the unit square: the isoline z = 0.25 is the vertical line x = 0.25.
        let c = [((0.0, 0.0), 0.0), ((1.0, 0.0), 1.0), ((1.0, 1.0), 1.0), ((0.0, 1.0), 0.0)];
        let seg = marching_square(&c, 0.25);
        assert_eq!(seg.len(), 1);
        for p in seg[0] {
            assert!((p.0 - 0.25).abs() < 1e-12, "{seg:?}");
        }
    }

    #[test]
    fn contour_of_a_plane_has_bands_and_a_colour_bar() {
        let x = vec![1000.0, 1500.0, 2000.0];
        let y = vec![0.0, 0.5, 1.0];
        let z: Vec<Vec<f64>> = x.iter().map(|a| y.iter().map(|b| a / 1000.0 + b).collect()).collect();
        let svg = contour_svg("map", &x, &y, &z, "speed [rpm]", "load [-]", "FMEP [bar]");
        assert!(svg.contains("FMEP [bar]"));
        assert!(count(&svg, "<rect") > 10, "{svg}");
    }
}
