//! The calibration's figure, `fit.png`: one panel per fitted column, the target (aligned as the
//! fit aligned it) against the run at the start and the fitted run, over the target's span.

use crate::plot::range;
use anyhow::{Result, anyhow};
use nekton_run::calibration::{Calibration, CycleTarget, Evaluation, Goal, Objective, RunTrack, metric};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Draws the figure into `path`.
///
/// # Errors
/// The figure cannot be drawn or written.
pub(super) fn draw(
    path: &Path,
    problem: &Calibration<'_>,
    start: (&Evaluation, &RunTrack),
    fitted: (&Evaluation, &RunTrack),
) -> Result<()> {
    crate::plot::register_font()?;
    let target = match &problem.goal {
        Goal::Trajectory { target, .. } => target,
        Goal::Cycles { target, .. } => return draw_cycles(path, problem, target, start.1, fitted.1),
    };
    let columns = &target.columns;
    let root = BitMapBackend::new(path, (1000, 260 * columns.len() as u32 + 40)).into_drawing_area();
    let fail = |e: DrawingAreaErrorKind<_>| anyhow!("cannot draw {}: {e:?}", path.display());
    root.fill(&WHITE).map_err(fail)?;
    let root = root
        .titled(&format!("{}: target against the start and the fitted run", problem.robot), ("sans-serif", 20))
        .map_err(fail)?;
    let panels = root.split_evenly((columns.len(), 1));
    let (first, last) = (target.times[0] + fitted.0.offset, target.times[target.times.len() - 1] + fitted.0.offset);
    let moved = Objective::moved(target, &fitted.0.frame);
    for ((column, _), (panel, (_, target_values))) in columns.iter().zip(panels.iter().zip(&moved)) {
        let within = |track: &RunTrack| -> Vec<(f64, f64)> {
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
        let label = format!("{} ({})", column.name(), column.unit());
        draw_panel(panel, (&label, "run time (s)"), &target_points, &start_line, &fitted_line)?;
    }
    root.present().map_err(fail)
}

/// The per-cycle figure: one panel per metric, the table's values against the start's and the
/// fitted run's, by cycle.
fn draw_cycles(
    path: &Path,
    problem: &Calibration<'_>,
    table: &CycleTarget,
    start: &RunTrack,
    fitted: &RunTrack,
) -> Result<()> {
    let root = BitMapBackend::new(path, (1000, 260 * table.metrics.len() as u32 + 40)).into_drawing_area();
    let fail = |e: DrawingAreaErrorKind<_>| anyhow!("cannot draw {}: {e:?}", path.display());
    root.fill(&WHITE).map_err(fail)?;
    let title = format!("{}: per-cycle table against the start and the fitted run", problem.robot);
    let root = root.titled(&title, ("sans-serif", 20)).map_err(fail)?;
    for (panel, (name, values)) in root.split_evenly((table.metrics.len(), 1)).iter().zip(&table.metrics) {
        let of = |track: &RunTrack| -> Vec<(f64, f64)> {
            track.cycles.iter().filter_map(|c| metric(c, name).map(|v| (c.index as f64, v))).collect()
        };
        let wanted: Vec<(f64, f64)> = values.iter().map(|(k, v)| (*k as f64, *v)).collect();
        draw_panel(panel, (name, "cycle"), &wanted, &of(start), &of(fitted))?;
    }
    root.present().map_err(fail)
}

/// A tick label of at most three decimals, without trailing zeros.
fn tick(x: f64) -> String {
    let text = format!("{x:.3}");
    text.trim_end_matches('0').trim_end_matches('.').to_owned()
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (label, x_label): (&str, &str),
    target: &[(f64, f64)],
    start: &[(f64, f64)],
    fitted: &[(f64, f64)],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let fail = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow!("cannot draw the figure: {e:?}");
    let all = || target.iter().chain(start).chain(fitted);
    let by_cycle = x_label == "cycle";
    // By cycle: whole-numbered ticks, and room on the right for the legend.
    let xs = if by_cycle {
        let last = all().map(|p| p.0).fold(0.0, f64::max);
        -0.3..last + 1.3
    } else {
        range(all().map(|p| p.0))
    };
    let ticks = if by_cycle { (xs.end - xs.start).floor() as usize + 1 } else { 10 };
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(80)
        .build_cartesian_2d(xs, range(all().map(|p| p.1)))
        .map_err(fail)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(label)
        .x_labels(ticks)
        .x_label_formatter(&|x| if by_cycle { format!("{}", x.round()) } else { tick(*x) })
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(fail)?;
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
    let size = if target.len() < 20 { 6 } else { 3 };
    chart
        .draw_series(target.iter().step_by(every).map(|&p| Circle::new(p, size, BLACK.filled())))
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
