//! The validation report's figure: every check's error in units of its band, case by case (within
//! the two lines at +-1 passes), green for a pass, grey for a printed check, red for a failure.

use anyhow::{Result, anyhow};
use nekton_validate::Check;
use plotters::prelude::*;
use std::path::Path;

/// The figure's file name, beside the report.
pub(crate) const FIGURE: &str = "validation_errors.png";

/// A drawing error, naming the file.
fn failed<E: std::fmt::Debug>(path: &Path) -> impl Fn(E) -> anyhow::Error + '_ {
    move |e| anyhow!("cannot draw {}: {e:?}", path.display())
}

/// Draws the checks that have a scaled error into `path` (PNG, 1100 x 524: the chart and its
/// caption line).
pub(crate) fn draw(checks: &[&Check], path: &Path) -> Result<()> {
    crate::plot::register_font()?;
    // Grouped by case, in the order the cases first appear.
    let mut order: Vec<&str> = Vec::new();
    for k in checks {
        if !order.contains(&k.case) {
            order.push(k.case);
        }
    }
    let mut grouped: Vec<&&Check> = checks.iter().collect();
    grouped.sort_by_key(|k| order.iter().position(|c| *c == k.case));
    let points: Vec<(usize, f64, Option<bool>, &str)> = grouped
        .into_iter()
        .filter_map(|k| k.scaled_error().map(|e| (e, k)))
        .enumerate()
        .map(|(i, (e, k))| (i, e.clamp(-3.0, 3.0), k.passed(), k.case))
        .collect();
    let whole = BitMapBackend::new(path, (1100, 524)).into_drawing_area();
    whole.fill(&WHITE).map_err(failed(path))?;
    // The caption line: what the figure is drawn from. No commit and no day: the shipped figure
    // is checked byte for byte against what the code draws (tests/engine/validation.rs).
    let (root, foot) = whole.split_vertically(500);
    let caption = format!(
        "{} checks of the {} cases of docs/validation.md with a band, as `nekton validate` ran them (nekton {}); their rows: validation_report.md",
        points.len(),
        order.len(),
        env!("CARGO_PKG_VERSION")
    );
    foot.draw_text(&caption, &("sans-serif", 12).into_font().color(&BLACK.mix(0.7)), (15, 4)).map_err(failed(path))?;
    let n = points.len().max(1);
    let mut chart = ChartBuilder::on(&root)
        .caption("each check's error in units of its band (|error| <= 1 passes; clipped at 3)", ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(-0.5..(n as f64 - 0.5), -3.2..3.2)
        .map_err(failed(path))?;
    // Each case's name under its first check.
    let starts: Vec<(usize, &str)> =
        points.iter().enumerate().filter(|(j, p)| *j == 0 || points[j - 1].3 != p.3).map(|(_, p)| (p.0, p.3)).collect();
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(0)
        .y_desc("error / band")
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(failed(path))?;
    for bound in [-1.0, 1.0] {
        chart
            .draw_series(LineSeries::new([(-0.5, bound), (n as f64 - 0.5, bound)], BLACK.stroke_width(1)))
            .map_err(failed(path))?;
    }
    for (j, &(x, name)) in starts.iter().enumerate() {
        // Staggered, so that the names of short cases do not overlap.
        let y = if j % 2 == 0 { -2.75 } else { -3.05 };
        chart
            .draw_series([Text::new(name.to_owned(), (x as f64 - 0.3, y), ("sans-serif", 13))])
            .map_err(failed(path))?;
        chart
            .draw_series(LineSeries::new([(x as f64 - 0.5, -3.2), (x as f64 - 0.5, 3.2)], BLACK.mix(0.15)))
            .map_err(failed(path))?;
    }
    let green = RGBColor(40, 160, 70);
    chart
        .draw_series(points.iter().map(|&(x, e, passed, _)| {
            let color = match passed {
                Some(true) => green.filled(),
                Some(false) => RED.filled(),
                None => RGBColor(130, 130, 130).filled(),
            };
            Circle::new((x as f64, e), 4, color)
        }))
        .map_err(failed(path))?;
    whole.present().map_err(failed(path))
}
