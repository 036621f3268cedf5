//! The calibration's figure, `fit.png`: one panel per fitted column, the target (aligned as the
//! fit aligned it) against the run at the start and the fitted run, over the target's span.

use crate::plot::range;
use anyhow::{Result, anyhow};
use nekton_run::calibration::{Evaluation, Objective, Problem, Track};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Draws the figure into `path`.
///
/// # Errors
/// The figure cannot be drawn or written.
pub(super) fn draw(
    path: &Path,
    problem: &Problem<'_>,
    start: (&Evaluation, &Track),
    fitted: (&Evaluation, &Track),
) -> Result<()> {
    crate::plot::register_font()?;
    let columns = &problem.target.columns;
    let root = BitMapBackend::new(path, (1000, 260 * columns.len() as u32 + 40)).into_drawing_area();
    let fail = |e: DrawingAreaErrorKind<_>| anyhow!("cannot draw {}: {e:?}", path.display());
    root.fill(&WHITE).map_err(fail)?;
    let root = root
        .titled(&format!("{}: target against the start and the fitted run", problem.robot), ("sans-serif", 20))
        .map_err(fail)?;
    let panels = root.split_evenly((columns.len(), 1));
    let target = &problem.target;
    let (first, last) = (target.times[0] + fitted.0.offset, target.times[target.times.len() - 1] + fitted.0.offset);
    let moved = Objective::moved(target, &fitted.0.frame);
    for ((column, _), (panel, (_, target_values))) in columns.iter().zip(panels.iter().zip(&moved)) {
        let within = |track: &Track| -> Vec<(f64, f64)> {
            track
                .times
                .iter()
                .zip(&track.values[*column as usize])
                .filter(|(t, _)| (first..=last).contains(*t))
                .map(|(t, v)| (*t, *v))
                .collect()
        };
        let (start_line, fitted_line) = (within(start.1), within(fitted.1));
        let target_points: Vec<(f64, f64)> =
            target.times.iter().map(|t| t + fitted.0.offset).zip(target_values.iter().copied()).collect();
        draw_panel(
            panel,
            &format!("{} ({})", column.name(), column.unit()),
            &target_points,
            &start_line,
            &fitted_line,
        )?;
    }
    root.present().map_err(fail)
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    label: &str,
    target: &[(f64, f64)],
    start: &[(f64, f64)],
    fitted: &[(f64, f64)],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let fail = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("cannot draw the figure: {e:?}");
    let all = || target.iter().chain(start).chain(fitted);
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(80)
        .build_cartesian_2d(range(all().map(|p| p.0)), range(all().map(|p| p.1)))
        .map_err(fail)?;
    chart.configure_mesh().x_desc("run time (s)").y_desc(label).label_style(("sans-serif", 13)).draw().map_err(fail)?;
    let grey = RGBColor(150, 150, 150);
    let blue = RGBColor(31, 119, 180);
    chart
        .draw_series(LineSeries::new(start.iter().copied(), grey.stroke_width(2)))
        .map_err(fail)?
        .label("start")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], grey.stroke_width(2)));
    chart
        .draw_series(LineSeries::new(fitted.iter().copied(), blue.stroke_width(2)))
        .map_err(fail)?
        .label("fitted")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], blue.stroke_width(2)));
    let every = (target.len() / 60).max(1);
    chart
        .draw_series(target.iter().step_by(every).map(|&p| Circle::new(p, 3, BLACK.filled())))
        .map_err(fail)?
        .label("target")
        .legend(|(x, y)| Circle::new((x + 10, y), 3, BLACK.filled()));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font(("sans-serif", 13))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()
        .map_err(fail)
}
