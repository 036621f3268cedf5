//! `nekton series`: columns of run CSV files against time (or another column), PNG and SVG, one
//! line per file and column: a robot's pitching moment by force model from `<robot>_moments.csv`,
//! a joint's torque from `<robot>_joints.csv`, two runs' speeds on the same axes.

mod args;

pub use args::SeriesArgs;

use crate::CliError;
use crate::plot::{drawn_by, framed, legend_at, range, register_font};
use crate::sweep::cells;
use anyhow::{Context, Result, anyhow, bail};
use nekton_run::{Outputs, Written};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// Most files on one figure.
pub(crate) const MAX_FILES: usize = 8;
/// Most columns of each file on one figure.
pub(crate) const MAX_COLUMNS: usize = 8;
/// Longest `--label` name or `--y-label`, characters.
const MAX_LABEL_CHARS: usize = 80;
/// Most rows read from one file (a run recorded every step for 10 000 s at 1 ms).
const MAX_ROWS: usize = 10_000_000;

/// One line of the figure: its legend and points.
struct Line {
    name: String,
    points: Vec<(f64, f64)>,
}

/// A name of 1 to [`MAX_LABEL_CHARS`] characters on one line, or why not.
fn label_text(flag: &str, name: &str) -> Result<()> {
    if name.is_empty() || name.chars().count() > MAX_LABEL_CHARS || name.chars().any(char::is_control) {
        bail!("{flag}: expected a name of 1 to {MAX_LABEL_CHARS} characters on one line");
    }
    Ok(())
}

/// The `--label KEY=NAME` flags: a key is one of the files (as given) or one of the columns.
fn labels(args: &SeriesArgs) -> Result<Vec<(String, String)>> {
    let mut out: Vec<(String, String)> = Vec::new();
    for flag in &args.label {
        let Some((key, name)) = flag.split_once('=') else {
            bail!(
                "--label {flag}: expected FILE=NAME or COLUMN=NAME (what the legend calls a file's or a column's lines)"
            );
        };
        let (key, name) = (key.trim(), name.trim());
        let known = args.files.iter().any(|f| f.as_os_str() == key) || args.y.iter().any(|c| c == key);
        if !known {
            bail!("--label {flag}: has no effect: `{key}` is none of the files and none of the --y columns");
        }
        label_text(&format!("--label {flag}"), name)?;
        if out.iter().any(|(k, _)| k == key) {
            bail!("--label {flag}: `{key}` is labelled twice");
        }
        out.push((key.to_owned(), name.to_owned()));
    }
    Ok(out)
}

/// Reads `x` and every `--y` column of one file: finite numbers, at most [`MAX_ROWS`] rows.
fn columns(path: &Path, args: &SeriesArgs) -> Result<Vec<Vec<(f64, f64)>>> {
    let file = path.display();
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {file}"))?;
    let mut lines = text.lines();
    let header = cells(lines.next().ok_or_else(|| anyhow!("{file}: the file is empty"))?);
    let column = |name: &str| {
        header.iter().position(|h| h == name).ok_or_else(|| {
            let shown: Vec<&str> = header.iter().take(12).map(String::as_str).collect();
            let more = if header.len() > 12 { format!(" and {} more", header.len() - 12) } else { String::new() };
            anyhow!("{file}: no column `{name}`: its columns are {}{more}", shown.join(", "))
        })
    };
    let x = column(&args.x)?;
    let ys = args.y.iter().map(|y| column(y)).collect::<Result<Vec<_>>>()?;
    let mut out = vec![Vec::new(); ys.len()];
    for (n, line) in lines.enumerate() {
        if n >= MAX_ROWS {
            bail!("{file}: more than {MAX_ROWS} rows");
        }
        let row = cells(line);
        let number = |i: usize| -> Result<f64> {
            let text = row.get(i).map_or("", String::as_str);
            match text.parse::<f64>() {
                Ok(value) if value.is_finite() => Ok(value),
                _ => bail!("{file}:{}: {}: expected a finite number, got `{text}`", n + 2, header[i]),
            }
        };
        let xv = number(x)?;
        for (points, &y) in out.iter_mut().zip(&ys) {
            points.push((xv, number(y)?));
        }
    }
    if out.first().is_none_or(Vec::is_empty) {
        bail!("{file}: no rows to draw");
    }
    Ok(out)
}

/// Every line: one per file and column, named by the files' and columns' labels (a file's name
/// by default; with one file or one column, that part is left out).
fn lines(args: &SeriesArgs, labels: &[(String, String)]) -> Result<Vec<Line>> {
    let named = |key: &str, default: String| labels.iter().find(|(k, _)| k == key).map_or(default, |(_, n)| n.clone());
    let mut out = Vec::new();
    for file in &args.files {
        let stem = file.file_name().map_or_else(|| file.display().to_string(), |f| f.to_string_lossy().into_owned());
        let file_name = named(&file.to_string_lossy(), stem);
        for (column, points) in args.y.iter().zip(columns(file, args)?) {
            let column_name = named(column, column.clone());
            let name = match (args.files.len(), args.y.len()) {
                (1, _) => column_name,
                (_, 1) => file_name.clone(),
                _ => format!("{file_name}: {column_name}"),
            };
            out.push(Line { name, points });
        }
    }
    Ok(out)
}

/// The corner of the chart with the fewest points in its outer third across and two fifths up or
/// down: where the legend hides the least.
fn emptiest_corner(lines: &[Line], xs: &std::ops::Range<f64>, ys: &std::ops::Range<f64>) -> SeriesLabelPosition {
    let (wx, wy) = (xs.end - xs.start, ys.end - ys.start);
    let count = |right: bool, upper: bool| {
        let inside = |&(x, y): &(f64, f64)| {
            let across = if right { x > xs.end - wx / 3.0 } else { x < xs.start + wx / 3.0 };
            let up = if upper { y > ys.end - 0.4 * wy } else { y < ys.start + 0.4 * wy };
            across && up
        };
        lines.iter().flat_map(|l| l.points.iter()).filter(|p| inside(p)).count()
    };
    [
        (SeriesLabelPosition::UpperRight, count(true, true)),
        (SeriesLabelPosition::LowerRight, count(true, false)),
        (SeriesLabelPosition::UpperLeft, count(false, true)),
        (SeriesLabelPosition::LowerLeft, count(false, false)),
    ]
    .into_iter()
    .min_by_key(|c| c.1)
    .map_or(SeriesLabelPosition::UpperRight, |c| c.0)
}

/// The figure's texts: its title, the axes' names and the caption line.
struct Texts<'a> {
    title: &'a str,
    x: &'a str,
    y: &'a str,
    caption: &'a str,
}

fn draw<DB: DrawingBackend>(whole: &DrawingArea<DB, Shift>, lines: &[Line], texts: &Texts<'_>) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let fail = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("cannot draw the figure: {e:?}");
    let root = framed(whole, texts.caption)?;
    let xs = range(lines.iter().flat_map(|l| l.points.iter().map(|p| p.0)));
    let ys = range(lines.iter().flat_map(|l| l.points.iter().map(|p| p.1)).chain([0.0]));
    let corner = emptiest_corner(lines, &xs, &ys);
    let mut chart = ChartBuilder::on(&root)
        .caption(texts.title, ("sans-serif", 22))
        .margin(20)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(xs, ys)
        .map_err(fail)?;
    chart.configure_mesh().x_desc(texts.x).y_desc(texts.y).label_style(("sans-serif", 14)).draw().map_err(fail)?;
    for (i, line) in lines.iter().enumerate() {
        let color = Palette99::pick(i).mix(1.0);
        chart
            .draw_series(LineSeries::new(line.points.iter().copied(), color.stroke_width(2)))
            .map_err(fail)?
            .label(line.name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
    }
    legend_at(&mut chart, corner)?;
    root.present().map_err(fail)
}

fn series(args: &SeriesArgs) -> Result<(PathBuf, PathBuf)> {
    if args.files.len() > MAX_FILES || args.y.len() > MAX_COLUMNS {
        bail!("at most {MAX_FILES} files and {MAX_COLUMNS} --y columns on one figure");
    }
    if let Err(problem) = nekton_core::rules::name(&args.name) {
        bail!("--name {}: {problem} (it becomes the figure's file name)", args.name);
    }
    for (flag, text) in [("--y-label", &args.y_label), ("--x-label", &args.x_label), ("--title", &args.title)] {
        if let Some(text) = text {
            label_text(flag, text)?;
        }
    }
    let labels = labels(args)?;
    let lines = lines(args, &labels)?;
    let y_label = args.y_label.clone().unwrap_or_else(|| args.y.join(", "));
    // Each file by its folder's name and its own (a run's folder names the run).
    let shown: Vec<String> = args
        .files
        .iter()
        .map(|f| {
            let tail: Vec<String> =
                f.components().rev().take(2).map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
            tail.into_iter().rev().collect::<Vec<_>>().join("/")
        })
        .collect();
    let caption = format!("{}; {}", shown.join(", "), drawn_by());
    register_font()?;
    let dir = args.out.clone().unwrap_or_else(|| args.files[0].parent().map(Path::to_path_buf).unwrap_or_default());
    let (png, svg) = (dir.join(format!("{}.png", args.name)), dir.join(format!("{}.svg", args.name)));
    Outputs::check_apart(&[Written { flag: "--out", files: vec![png.clone(), svg.clone()] }], &args.files)?;
    let mut outputs = Outputs::new();
    outputs.file(&png)?;
    outputs.file(&svg)?;
    let x_label =
        args.x_label.clone().unwrap_or_else(|| if args.x == "time" { "time, s".to_owned() } else { args.x.clone() });
    let unitless = |label: &str| label.rsplit_once(", ").map_or(label, |(name, _)| name).to_owned();
    let title = args.title.clone().unwrap_or_else(|| format!("{} against {}", unitless(&y_label), unitless(&x_label)));
    let texts = Texts { title: &title, x: &x_label, y: &y_label, caption: &caption };
    draw(&BitMapBackend::new(&png, (900, 628)).into_drawing_area(), &lines, &texts)?;
    draw(&SVGBackend::new(&svg, (900, 628)).into_drawing_area(), &lines, &texts)?;
    outputs.keep();
    Ok((png, svg))
}

/// `nekton series`.
pub(crate) fn command(args: &SeriesArgs) -> Result<(), CliError> {
    let (png, svg) = series(args)?;
    out!("wrote {} and {}", png.display(), svg.display());
    Ok(())
}
