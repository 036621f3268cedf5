//! `nekton plot`: a finished sweep's metric against a swept value, PNG and SVG, one line per robot
//! (and per value of a second swept value). The text is drawn with DejaVu Sans, built into the
//! binary (`assets/`, its licence beside it), so that a figure renders on a machine without fonts.

mod args;

pub use args::PlotArgs;

use crate::CliError;
use crate::sweep::cells;
use anyhow::{Context, Result, anyhow, bail};
use nekton_run::{Outputs, Written};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::element::ErrorBar;
use plotters::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The font every figure's text is drawn in.
const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

/// The metric columns of a sweep's results, with how the axis is labelled.
const METRICS: [(&str, &str); 10] = [
    ("U", "forward speed U, m/s"),
    ("BL_per_s", "forward speed, body lengths per second"),
    ("St", "Strouhal number St"),
    ("A_over_L", "tail amplitude A/L"),
    ("Re", "Reynolds number Re"),
    ("stride_length", "stride length, body lengths per cycle"),
    ("P_plus", "mean positive servo power P+, W"),
    ("E_plus_per_m", "positive servo work per metre E+, J/m"),
    ("COT", "cost of transport P+/(m g U)"),
    ("tow_force", "tow force, N"),
];

/// The lines to draw: for each series name, its (x, y) points in x order.
type Series = BTreeMap<String, Vec<(f64, f64)>>;

/// A label without its unit (what follows its last comma), for the title.
fn unitless(label: &str) -> &str {
    label.rsplit_once(", ").map_or(label, |(name, _)| name)
}

/// The names `--label` gives paths and metrics.
type Labels = BTreeMap<String, String>;

/// Longest `--label` name, characters.
const MAX_LABEL_CHARS: usize = 80;

/// The axis label of a metric or a swept path: its `--label`, a metric's own name and unit, or
/// the path as written.
fn label<'a>(name: &'a str, labels: &'a Labels) -> &'a str {
    labels.get(name).map_or_else(|| METRICS.iter().find(|m| m.0 == name).map_or(name, |m| m.1), String::as_str)
}

/// The `--label PATH=NAME` flags, each naming a path or metric the figure draws (`--x`, `--y`,
/// `--by`) once, with a name of 1 to 80 characters on one line.
fn labels(args: &PlotArgs) -> Result<Labels> {
    let drawn: Vec<&str> =
        [Some(args.x.as_str()), Some(args.y.as_str()), args.by.as_deref()].into_iter().flatten().collect();
    let mut out = Labels::new();
    for flag in &args.label {
        let Some((path, name)) = flag.split_once('=') else {
            bail!("--label {flag}: expected PATH=NAME (the name an axis gives a path, with its unit)");
        };
        let (path, name) = (path.trim(), name.trim());
        if !drawn.contains(&path) {
            bail!("--label {flag}: has no effect: `{path}` is none of --x, --y and --by ({})", drawn.join(", "));
        }
        if name.is_empty() || name.chars().count() > MAX_LABEL_CHARS || name.chars().any(char::is_control) {
            bail!("--label {flag}: expected a name of 1 to {MAX_LABEL_CHARS} characters on one line");
        }
        if out.insert(path.to_owned(), name.to_owned()).is_some() {
            bail!("--label {flag}: `{path}` is labelled twice");
        }
    }
    Ok(out)
}

/// What the sweep folder's `sweep.ron` says of where its numbers come from.
#[derive(serde::Deserialize)]
struct SweepRecord {
    scene: String,
    engine: String,
}

/// The figure's caption line: the sweeps' scenes and engine (their `sweep.ron`), the commit of
/// the binary that draws it and the day.
fn caption(dirs: &[PathBuf]) -> String {
    let (mut scenes, mut engines): (Vec<String>, Vec<String>) = (Vec::new(), Vec::new());
    for dir in dirs {
        let record =
            std::fs::read_to_string(dir.join("sweep.ron")).ok().and_then(|t| ron::from_str::<SweepRecord>(&t).ok());
        let (scene, engine) =
            record.map_or_else(|| (dir.display().to_string(), None), |r| (tidy(&r.scene), Some(r.engine)));
        if !scenes.contains(&scene) {
            scenes.push(scene);
        }
        if let Some(engine) = engine.filter(|e| !engines.contains(e)) {
            engines.push(engine);
        }
    }
    let run = if engines.is_empty() { String::new() } else { format!(" by {}", engines.join(" and ")) };
    format!("{} run{run}; {}", scenes.join(", "), drawn_by())
}

/// `drawn by nekton VERSION (commit C) on DATE`: the end of every figure's caption line.
pub(crate) fn drawn_by() -> String {
    let commit = env!("NEKTON_COMMIT");
    let drawn = if commit.is_empty() { String::new() } else { format!(" (commit {commit})") };
    format!("drawn by nekton {}{drawn} on {}", env!("CARGO_PKG_VERSION"), today())
}

/// A figure's whole area filled white with its caption line along the foot; the area above it,
/// where the chart goes.
///
/// # Errors
/// The backend cannot draw.
pub(crate) fn framed<DB: DrawingBackend>(
    whole: &DrawingArea<DB, Shift>,
    caption: &str,
) -> Result<DrawingArea<DB, Shift>>
where
    DB::ErrorType: 'static,
{
    let fail = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("cannot draw the figure: {e:?}");
    whole.fill(&WHITE).map_err(fail)?;
    let (root, foot) = whole.split_vertically(whole.dim_in_pixel().1.saturating_sub(28));
    foot.draw_text(caption, &("sans-serif", 12).into_font().color(&BLACK.mix(0.7)), (20, 6)).map_err(fail)?;
    Ok(root)
}

/// A path with its `name/..` pairs taken out, as written (`sweeps/../scenes/a.ron` is
/// `scenes/a.ron`).
fn tidy(path: &str) -> String {
    let mut parts: Vec<&str> = Vec::new();
    for part in path.split('/') {
        match part {
            "." => {}
            ".." if parts.last().is_some_and(|p| *p != ".." && !p.is_empty()) => {
                parts.pop();
            }
            _ => parts.push(part),
        }
    }
    parts.join("/")
}

/// Today's date (UTC), `YYYY-MM-DD`.
fn today() -> String {
    let seconds = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs());
    civil_date(i64::try_from(seconds / 86_400).unwrap_or(0))
}

/// The civil date `YYYY-MM-DD` of `days` since 1970-01-01 (Hinnant's `civil_from_days`,
/// http://howardhinnant.github.io/date_algorithms.html).
fn civil_date(days: i64) -> String {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}")
}

/// Reads every sweep's rows into series; when a robot's name is in more than one folder, every
/// series is told apart by its folder's name.
fn all_series(args: &PlotArgs, labels: &Labels) -> Result<Series> {
    let mut found = Vec::new();
    for dir in &args.dirs {
        let csv_path = dir.join("results.csv");
        let csv = std::fs::read_to_string(&csv_path).with_context(|| format!("cannot read {}", csv_path.display()))?;
        let series = series(&csv_path, &csv, args, labels)?;
        let name = dir.file_name().map_or_else(|| dir.display().to_string(), |f| f.to_string_lossy().into_owned());
        found.push((name, series));
    }
    let mut seen = std::collections::BTreeSet::new();
    let shared = found.iter().flat_map(|(_, s)| s.keys()).any(|name| !seen.insert(name.clone()));
    let mut out = Series::new();
    for (dir, series) in found {
        for (name, points) in series {
            out.insert(if shared { format!("{name} ({dir})") } else { name }, points);
        }
    }
    Ok(out)
}

/// Reads one sweep's rows (`csv`, the text of `path`) into series. Every cell drawn, the `--x`
/// and `--y` of a finished point, must be a finite number (an empty one is a metric the point
/// has not got): an infinite one would make an infinite axis, which plotters cannot draw.
fn series(path: &Path, csv: &str, args: &PlotArgs, labels: &Labels) -> Result<Series> {
    let file = path.display();
    let mut lines = csv.lines();
    let header = cells(lines.next().ok_or_else(|| anyhow!("{file}: results.csv is empty"))?);
    let column = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| {
            let swept: Vec<&str> = header.iter().skip(1).take_while(|h| *h != "robot").map(String::as_str).collect();
            let metrics: Vec<&str> = METRICS.iter().map(|m| m.0).collect();
            anyhow!(
                "{file}: results.csv has no column `{name}`: the swept paths are {} and the metrics {}",
                swept.join(", "),
                metrics.join(", ")
            )
        })
    };
    let (x, y, robot, status) = (column(&args.x)?, column(&args.y)?, column("robot")?, column("status")?);
    if !METRICS.iter().any(|m| m.0 == args.y) {
        bail!("{file}: --y {} is not a metric: expected one of {}", args.y, METRICS.map(|m| m.0).join(", "));
    }
    let by = args.by.as_deref().map(column).transpose()?;
    let mut out = Series::new();
    for (n, line) in lines.enumerate() {
        let row = cells(line);
        if row.get(status).map(String::as_str) != Some("ok") {
            continue;
        }
        let number = |i: usize, name: &str| -> Result<Option<f64>> {
            let text = row.get(i).map_or("", String::as_str);
            if text.is_empty() {
                return Ok(None);
            }
            match text.parse::<f64>() {
                Ok(value) if value.is_finite() => Ok(Some(value)),
                _ => bail!("{file}:{}: {name}: expected a finite number, got `{text}`", n + 2),
            }
        };
        let (Some(xv), Some(yv)) = (number(x, &args.x)?, number(y, &args.y)?) else { continue };
        let mut name = row[robot].clone();
        if let Some(b) = by {
            name = format!("{name}, {} = {}", label(&header[b], labels), row[b]);
        }
        out.entry(name).or_default().push((xv, yv));
    }
    for points in out.values_mut() {
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    if out.is_empty() {
        bail!("{file}: no finished point has both `{}` and `{}` to plot", args.x, args.y);
    }
    Ok(out)
}

/// Registers the built-in font as plotters' `sans-serif`.
///
/// # Errors
/// The font does not load.
pub(crate) fn register_font() -> Result<()> {
    plotters::style::register_font("sans-serif", FontStyle::Normal, FONT)
        .map_err(|_| anyhow!("the built-in font does not load"))
}

/// The range of `values`, widened by 5 % (and around a single value).
pub(crate) fn range(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    padded(lo, hi)
}

/// `lo..hi` widened by 5 % (and around a single value).
fn padded(lo: f64, hi: f64) -> std::ops::Range<f64> {
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 0.05 * lo.abs().max(1e-9) };
    (lo - pad)..(hi + pad)
}

/// The range of `values` with zero in it, widened by 5 % away from zero only.
fn range_from_zero(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (lo, hi) = values.fold((0.0_f64, 0.0_f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let r = padded(lo, hi);
    (if lo < 0.0 { r.start } else { 0.0 })..(if hi > 0.0 { r.end } else { 0.0 })
}

/// Reference points: for each label, `(x, y, band)`, the band `(y_low, y_high)` where the
/// source gives one.
type References = BTreeMap<String, Vec<(f64, f64, Option<(f64, f64)>)>>;

/// Reference points from a CSV with the header `x,y,label` or `x,y,label,y_low,y_high` (a band
/// or error bar around `y`, both cells given or both empty): one series per label.
fn references(path: &Path) -> Result<References> {
    let file = path.display();
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {file}"))?;
    let mut lines = text.lines();
    let header = cells(lines.next().unwrap_or_default());
    let banded = match header.iter().map(String::as_str).collect::<Vec<_>>().as_slice() {
        ["x", "y", "label"] => false,
        ["x", "y", "label", "y_low", "y_high"] => true,
        _ => bail!("{file}: expected the header `x,y,label` or `x,y,label,y_low,y_high`, got `{}`", header.join(",")),
    };
    let mut out = References::new();
    for (n, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let row = cells(line);
        let cell = |i: usize| row.get(i).map_or("", |c| c.trim());
        let number = |i: usize| -> Result<f64> {
            let text = cell(i);
            text.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| anyhow!("{file}:{}: `{text}` is not a finite number", n + 2))
        };
        let (x, y) = (number(0)?, number(1)?);
        let band = match (banded, cell(3).is_empty(), cell(4).is_empty()) {
            (false, _, _) | (true, true, true) => None,
            (true, true, false) | (true, false, true) => {
                bail!("{file}:{}: expected both y_low and y_high, or neither (a point without a band)", n + 2)
            }
            (true, false, false) => {
                let (low, high) = (number(3)?, number(4)?);
                if !(low <= y && y <= high) {
                    bail!("{file}:{}: expected y_low <= y <= y_high, got {low}, {y}, {high}", n + 2);
                }
                Some((low, high))
            }
        };
        out.entry(row.get(2).cloned().unwrap_or_default()).or_default().push((x, y, band));
    }
    Ok(out)
}

/// What a figure shows besides its points: the axes' names and the caption line.
struct Legend<'a> {
    labels: &'a Labels,
    caption: &'a str,
}

fn draw<DB: DrawingBackend>(
    whole: &DrawingArea<DB, Shift>,
    series: &Series,
    reference: &References,
    args: &PlotArgs,
    legend: &Legend<'_>,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let fail = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("cannot draw the figure: {e:?}");
    let root = framed(whole, legend.caption)?;
    let xs = range(series.values().flatten().map(|p| p.0).chain(reference.values().flatten().map(|p| p.0)));
    let ys = || {
        let bands = reference.values().flatten().filter_map(|p| p.2).flat_map(|(low, high)| [low, high]);
        series.values().flatten().map(|p| p.1).chain(reference.values().flatten().map(|p| p.1)).chain(bands)
    };
    let ys = if args.y_from_data { range(ys()) } else { range_from_zero(ys()) };
    let (y_label, x_label) = (label(&args.y, legend.labels), label(&args.x, legend.labels));
    let mut chart = ChartBuilder::on(&root)
        .caption(format!("{} against {}", unitless(y_label), unitless(x_label)), ("sans-serif", 22))
        .margin(20)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(xs, ys)
        .map_err(fail)?;
    chart.configure_mesh().x_desc(x_label).y_desc(y_label).label_style(("sans-serif", 14)).draw().map_err(fail)?;
    for (i, (name, points)) in series.iter().enumerate() {
        let color = Palette99::pick(i).mix(1.0);
        chart
            .draw_series(LineSeries::new(points.iter().copied(), color.stroke_width(2)))
            .map_err(fail)?
            .label(name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
        chart.draw_series(points.iter().map(|&p| Circle::new(p, 4, color.filled()))).map_err(fail)?;
    }
    for (i, (name, points)) in reference.iter().enumerate() {
        let color = Palette99::pick(series.len() + i).mix(1.0);
        chart
            .draw_series(points.iter().filter_map(|&(x, y, band)| {
                band.map(|(low, high)| ErrorBar::new_vertical(x, low, y, high, color.stroke_width(2), 10))
            }))
            .map_err(fail)?;
        chart
            .draw_series(
                points.iter().map(|&(x, y, _)| {
                    EmptyElement::at((x, y)) + Rectangle::new([(-6, -6), (6, 6)], color.stroke_width(2))
                }),
            )
            .map_err(fail)?
            .label(name.as_str())
            .legend(move |(x, y)| Rectangle::new([(x + 4, y - 5), (x + 14, y + 5)], color.stroke_width(2)));
    }
    let corner = if args.y_from_data { SeriesLabelPosition::UpperLeft } else { SeriesLabelPosition::LowerRight };
    legend_at(&mut chart, corner)?;
    root.present().map_err(fail)
}

/// Draws a chart's legend in its figures' style at `corner`.
///
/// # Errors
/// The backend cannot draw.
pub(crate) fn legend_at<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    corner: SeriesLabelPosition,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    chart
        .configure_series_labels()
        .position(corner)
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()
        .map_err(|e| anyhow!("cannot draw the figure: {e:?}"))
}

/// The figure's file stem: `<y>_vs_<x>`, the path's brackets and dots made safe for a file name.
fn stem(args: &PlotArgs) -> String {
    let safe =
        |s: &str| s.chars().map(|c| if c.is_ascii_alphanumeric() || c == '_' { c } else { '_' }).collect::<String>();
    format!("{}_vs_{}", safe(&args.y), safe(&args.x))
}

fn plot(args: &PlotArgs) -> Result<(PathBuf, PathBuf)> {
    let labels = labels(args)?;
    let series = all_series(args, &labels)?;
    let caption = caption(&args.dirs);
    let legend = Legend { labels: &labels, caption: &caption };
    let reference = args.reference.as_deref().map(references).transpose()?.unwrap_or_default();
    register_font()?;
    let dir = args.out.as_ref().unwrap_or(&args.dirs[0]);
    let (png, svg) = (dir.join(format!("{}.png", stem(args))), dir.join(format!("{}.svg", stem(args))));
    // What the plot reads (every sweep's results, the reference points) and writes.
    let mut inputs: Vec<PathBuf> = args.dirs.iter().map(|d| d.join("results.csv")).collect();
    inputs.extend(args.reference.iter().cloned());
    Outputs::check_apart(&[Written { flag: "--out", files: vec![png.clone(), svg.clone()] }], &inputs)?;
    // Both figures are made before either is drawn; until `keep`, a refusal removes what was made.
    let mut outputs = Outputs::new();
    outputs.file(&png)?;
    outputs.file(&svg)?;
    draw(&BitMapBackend::new(&png, (900, 628)).into_drawing_area(), &series, &reference, args, &legend)?;
    draw(&SVGBackend::new(&svg, (900, 628)).into_drawing_area(), &series, &reference, args, &legend)?;
    outputs.keep();
    Ok((png, svg))
}

/// `nekton plot`.
pub(crate) fn command(args: &PlotArgs) -> Result<(), CliError> {
    let (png, svg) = plot(args)?;
    out!("wrote {} and {}", shown(&png), shown(&svg));
    Ok(())
}

fn shown(path: &Path) -> String {
    path.display().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_day_is_the_civil_date() {
        // Days since 1970-01-01: 2026-12-24 is 56 * 365 + 14 leap days + 357 = 20811; 2024-02-29
        // is 54 * 365 + 13 + 31 + 28 = 19782.
        assert_eq!(civil_date(0), "1970-01-01");
        assert_eq!(civil_date(20_811), "2026-12-24");
        assert_eq!(civil_date(19_782), "2024-02-29");
    }

    #[test]
    fn a_path_is_tidied_as_written() {
        assert_eq!(tidy("sweeps/../scenes/p000.ron"), "scenes/p000.ron");
        assert_eq!(tidy("../scenes/./a.ron"), "../scenes/a.ron");
        assert_eq!(tidy("/tmp/x/../y.ron"), "/tmp/y.ron");
    }

    #[test]
    fn a_range_from_zero_keeps_zero_in() {
        let r = range_from_zero([0.072, 0.082].into_iter());
        assert_eq!(r.start, 0.0);
        assert!((r.end - 0.0861).abs() < 1e-12, "{r:?}");
        let r = range_from_zero([-1.0, 3.0].into_iter());
        assert!((r.start - -1.2).abs() < 1e-12 && (r.end - 3.2).abs() < 1e-12, "{r:?}");
    }

    #[test]
    fn quoted_cells_keep_their_commas() {
        assert_eq!(cells(r#"0,"(1.0, 2.0)",fish,"say ""hi""""#), ["0", "(1.0, 2.0)", "fish", r#"say "hi""#]);
    }
}
