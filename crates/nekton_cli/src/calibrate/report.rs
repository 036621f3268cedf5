//! What a calibration writes: the fitted scene (`fitted.ron`, each fitted value commented with
//! where it came from), the report (`report.md`: the errors at the start and at the fit, the
//! values, their spread and correlations over the best evaluations) and the figure (`fit.png`).

use super::CalibrateArgs;
use super::{Outcome, Prepared, figure};
use anyhow::{Context, Result, anyhow, bail};
use nekton_run::calibration::{Evaluation, Goal, Measure, RunTrack, ron_number};
use nekton_run::calibration::{FAILED, Journal};
use nekton_scene::{Assignment, assign, load_source_with};
use std::fmt::Write as _;

/// The spread of the fitted values over the best evaluations: their count, each value's mean and
/// standard deviation, and the correlation of every pair.
struct Spread {
    count: usize,
    mean: Vec<f64>,
    deviation: Vec<f64>,
    correlation: Vec<Vec<f64>>,
}

/// Over the `max(10, 5 n)` best evaluations that ran (n fitted values): what the data leave
/// undecided shows as a wide spread, and values the data cannot tell apart as a correlation near
/// +-1.
fn spread(journal: &Journal, n: usize) -> Spread {
    let mut entries: Vec<_> = journal.entries().into_iter().filter(|e| e.error < FAILED).collect();
    entries.sort_by(|a, b| a.error.total_cmp(&b.error));
    entries.truncate((5 * n).max(10));
    let count = entries.len().max(1) as f64;
    let mean: Vec<f64> = (0..n).map(|i| entries.iter().map(|e| e.x[i]).sum::<f64>() / count).collect();
    let covariance =
        |i: usize, j: usize| entries.iter().map(|e| (e.x[i] - mean[i]) * (e.x[j] - mean[j])).sum::<f64>() / count;
    let deviation: Vec<f64> = (0..n).map(|i| covariance(i, i).sqrt()).collect();
    let correlation = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    let d = deviation[i] * deviation[j];
                    if d > 0.0 { covariance(i, j) / d } else { f64::NAN }
                })
                .collect()
        })
        .collect();
    Spread { count: entries.len(), mean, deviation, correlation }
}

fn measure_name(goal: &Goal) -> String {
    match goal {
        Goal::Trajectory { objective, .. } => match objective.measure {
            Measure::Rmse => "RMSE".to_owned(),
            Measure::Dtw { window } => format!("DTW per row (band {window} of the rows)"),
        },
        Goal::Cycles { .. } => "per-cycle RMS error over each metric's scale".to_owned(),
    }
}

/// The terms of an evaluation, `name unit: value` joined.
fn terms(prepared: &Prepared<'_>, evaluation: &Evaluation) -> String {
    prepared
        .problem
        .goal
        .terms()
        .iter()
        .zip(&evaluation.terms)
        .map(|((term, weight, unit), e)| format!("{term} {e:.6e} {unit} (weight {weight})"))
        .collect::<Vec<_>>()
        .join("; ")
}

/// Writes the Pareto front, `DIR/pareto.csv`: one row per member, its values, its terms' errors and
/// their weighted sum, by the first term.
fn write_front(
    args: &CalibrateArgs,
    prepared: &Prepared<'_>,
    front: &[nekton_calibrate::Member],
) -> Result<std::path::PathBuf> {
    let terms = prepared.problem.goal.terms();
    let mut csv = prepared.fitted.iter().map(|f| f.path.clone()).collect::<Vec<_>>().join(",");
    for (name, _, _) in &terms {
        let _ = write!(csv, ",{name}");
    }
    csv.push_str(",weighted\n");
    let mut members: Vec<&nekton_calibrate::Member> = front.iter().collect();
    members.sort_by(|a, b| a.objectives[0].total_cmp(&b.objectives[0]));
    for m in members {
        let weighted: f64 = m.objectives.iter().zip(&terms).map(|(e, (_, w, _))| e * w).sum();
        let cells: Vec<String> =
            m.x.iter().chain(&m.objectives).chain([weighted].iter()).map(|v| format!("{v:?}")).collect();
        csv.push_str(&cells.join(","));
        csv.push('\n');
    }
    let path = args.out().join("pareto.csv");
    std::fs::write(&path, csv).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(path)
}

/// Writes the fitted scene, the report and the figure; returns the summary to print.
///
/// # Errors
/// The fitted point does not run, or a file cannot be written.
/// `DIR/result.csv`: one row, the seed, the evaluations, the wall time, the fit's error and the
/// fitted values (shortest round-trip text), which `nekton calibrate merge` compares across
/// restarts.
fn write_result(args: &CalibrateArgs, prepared: &Prepared<'_>, outcome: &Outcome, error: f64) -> Result<()> {
    let paths: Vec<&str> = prepared.fitted.iter().map(|f| f.path.as_str()).collect();
    let values: Vec<String> = outcome.x.iter().map(|v| format!("{v:?}")).collect();
    let text = format!(
        "{RESULT_HEADER},{}\n{},{},{:.3},{error:?},{}\n",
        paths.join(","),
        args.restart_seed(),
        outcome.evaluations,
        outcome.seconds,
        values.join(",")
    );
    let path = args.out().join(RESULT);
    std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))
}

/// The file of a calibration's result.
pub(super) const RESULT: &str = "result.csv";
/// Its first columns; the fitted paths follow.
pub(super) const RESULT_HEADER: &str = "seed,evaluations,seconds,error";

pub(super) fn write(
    args: &CalibrateArgs,
    prepared: &Prepared<'_>,
    journal: &Journal,
    outcome: &Outcome,
) -> Result<String> {
    let problem = &prepared.problem;
    if outcome.error >= FAILED {
        bail!("no point the minimiser tried could be run (see {}): check the bounds", args.out().display());
    }
    let start: Vec<f64> = prepared.fitted.iter().map(|f| f.start).collect();
    let run = |x: &[f64], what: &str| problem.evaluate(x).map_err(|e| anyhow!("the {what} point does not run: {e}"));
    let (at_start, start_track) = run(&start, "start")?;
    let (at_fit, fit_track) = run(&outcome.x, "fitted")?;
    let fitted_path = write_fitted_scene(args, prepared, outcome, &at_fit)?;

    // The report.
    let spread = spread(journal, prepared.fitted.len());
    let mut md = String::new();
    let _ = writeln!(md, "# Calibration of {}\n", problem.source.path);
    let _ = writeln!(md, "Written by `{}`.\n", std::env::args().collect::<Vec<_>>().join(" "));
    let length = target_lines(&mut md, prepared, (&start_track, &fit_track));
    fit_lines(&mut md, args, (prepared, journal, outcome), (&at_start, &at_fit), length);
    values_table(&mut md, prepared, outcome, &spread);
    if !outcome.front.is_empty() {
        let front_path = write_front(args, prepared, &outcome.front)?;
        let _ = writeln!(
            md,
            "\nPareto front of the terms (NSGA-II): {} members in `{}`; the fitted scene takes the one of least weighted sum.",
            outcome.front.len(),
            front_path.display()
        );
    }
    write_result(args, prepared, outcome, at_fit.total)?;
    let report_path = args.out().join("report.md");
    std::fs::write(&report_path, &md).with_context(|| format!("cannot write {}", report_path.display()))?;

    let figure_path = args.out().join("fit.png");
    figure::draw(&figure_path, problem, (&at_start, &start_track), (&at_fit, &fit_track))?;

    let mut summary = format!(
        "fitted in {} evaluations ({:.1} s): error {:.4e} -> {:.4e}",
        outcome.evaluations, outcome.seconds, at_start.total, at_fit.total
    );
    for (f, v) in prepared.fitted.iter().zip(&outcome.x) {
        let _ = write!(summary, "\n  {} = {} (from {})", f.path, ron_number(*v), f.start);
    }
    let _ = write!(
        summary,
        "\n{} (fitted scene), {} (report), {} (figure)",
        fitted_path.display(),
        report_path.display(),
        figure_path.display()
    );
    Ok(summary)
}

/// The scene with the fitted values, each commented with the fit, read back and written to
/// `fitted.ron` in the folder; its path.
fn write_fitted_scene(
    args: &CalibrateArgs,
    prepared: &Prepared<'_>,
    outcome: &Outcome,
    at_fit: &Evaluation,
) -> Result<std::path::PathBuf> {
    let problem = &prepared.problem;
    let measure = measure_name(&problem.goal);
    let target_name = problem.goal.target_path().replace("*/", "* /");
    let assignments: Vec<Assignment> = prepared
        .fitted
        .iter()
        .zip(&outcome.x)
        .map(|(f, &v)| Assignment {
            path: f.path.clone(),
            value: format!(
                "{} /* nekton calibrate: fitted to {target_name} ({measure} {:.4e}), from {} in [{}, {}] */",
                ron_number(v),
                at_fit.total,
                f.start,
                f.lo,
                f.hi
            ),
        })
        .collect();
    let fitted_source = assign(&problem.source, &assignments)?;
    load_source_with(&fitted_source, problem.registry, &[]).context("the fitted scene does not read back")?;
    let fitted_path = args.out().join("fitted.ron");
    std::fs::write(&fitted_path, &fitted_source.text)
        .with_context(|| format!("cannot write {}", fitted_path.display()))?;

    Ok(fitted_path)
}

/// The report's lines on the target (for a table of cycles, each metric per cycle: the table's,
/// the start's and the fit's); the target's path length (0 for cycles).
fn target_lines(md: &mut String, prepared: &Prepared<'_>, (start_track, fit_track): (&RunTrack, &RunTrack)) -> f64 {
    let problem = &prepared.problem;
    match &problem.goal {
        Goal::Trajectory { target, .. } => {
            let length = target.path_length();
            let (first, last) = (target.times[0], target.times[target.times.len() - 1]);
            let rows = target.times.len();
            let _ = writeln!(
                md,
                "- target: {} (robot `{}`), {rows} rows from {first} to {last} s; path length {length:.6} m",
                target.path, problem.robot
            );
            length
        }
        Goal::Cycles { target, .. } => {
            let names: Vec<&str> = target.metrics.iter().map(|(m, _)| *m).collect();
            let _ = writeln!(
                md,
                "- target: {} (robot `{}`), cycles 0 to {} of {}",
                target.path,
                problem.robot,
                target.last_cycle(),
                names.join(", ")
            );
            for (name, values) in &target.metrics {
                let show = |cycles: &[nekton_core::CycleRecord]| -> String {
                    let shown: Vec<String> = values
                        .iter()
                        .map(|(k, _)| {
                            cycles
                                .iter()
                                .find(|c| c.index == *k)
                                .and_then(|c| nekton_run::calibration::metric(c, name))
                                .map_or("-".to_owned(), |v| format!("{v:.4}"))
                        })
                        .collect();
                    shown.join(" / ")
                };
                let wanted: Vec<String> = values.iter().map(|(_, v)| format!("{v:.4}")).collect();
                let _ = writeln!(
                    md,
                    "  - `{name}` per cycle: table {}; start {}; fitted {}",
                    wanted.join(" / "),
                    show(&start_track.cycles),
                    show(&fit_track.cycles)
                );
            }
            0.0
        }
    }
}

/// The report's lines on the objective, the optimiser and the errors at the start and the fit
/// (with the position error against the path `length`, and what was aligned).
fn fit_lines(
    md: &mut String,
    args: &CalibrateArgs,
    (prepared, journal, outcome): (&Prepared<'_>, &Journal, &Outcome),
    (at_start, at_fit): (&Evaluation, &Evaluation),
    length: f64,
) {
    let problem = &prepared.problem;
    let measure = measure_name(&problem.goal);
    let _ = writeln!(md, "- objective: {measure}, the weighted sum of its terms");
    let _ = writeln!(
        md,
        "- optimiser: {:?}, seed {}{}, budget {}: {} evaluations ({} replayed from the journal), {:.1} s on {} threads",
        args.optimiser,
        args.restart_seed(),
        args.shard.map_or_else(String::new, |s| format!(" (restart {s})")),
        prepared.budget,
        outcome.evaluations,
        journal.replayed,
        outcome.seconds,
        rayon::current_num_threads()
    );
    let _ = writeln!(md, "- error at the start: {:.6e} ({})", at_start.total, terms(prepared, at_start));
    let _ = writeln!(md, "- error at the fit: {:.6e} ({})", at_fit.total, terms(prepared, at_fit));
    let alignment = match &problem.goal {
        Goal::Trajectory { objective, .. } => objective.alignment,
        Goal::Cycles { .. } => Default::default(),
    };
    if let Some(position) = problem.goal.terms().iter().position(|(t, _, _)| t == "position")
        && length > 0.0
    {
        let _ = writeln!(
            md,
            "- position error at the fit: {:.4} % of the path length",
            100.0 * at_fit.terms[position] / length
        );
    }
    if alignment.time.is_some() {
        let _ = writeln!(md, "- time offset (run time = target time + offset): {:.6} s", at_fit.offset);
    }
    if alignment.frame {
        let f = at_fit.frame;
        let _ = writeln!(
            md,
            "- target frame in the run's: turned {:.4} deg about the vertical, shifted ({:.6}, {:.6}, {:.6}) m",
            f.yaw_deg, f.shift[0], f.shift[1], f.shift[2]
        );
    }
}

/// The table of the fitted values (start, fit, bounds, their spread over the best evaluations)
/// and, for more than one, their correlations.
fn values_table(md: &mut String, prepared: &Prepared<'_>, outcome: &Outcome, spread: &Spread) {
    let n = prepared.fitted.len();
    let _ = writeln!(
        md,
        "\n| value | start | fitted | bounds | mean over the {} best | deviation |\n|---|---|---|---|---|---|",
        spread.count
    );
    for (i, f) in prepared.fitted.iter().enumerate() {
        let _ = writeln!(
            md,
            "| `{}` | {} | {} | {} to {} | {:.6e} | {:.3e} |",
            f.path,
            f.start,
            ron_number(outcome.x[i]),
            f.lo,
            f.hi,
            spread.mean[i],
            spread.deviation[i]
        );
    }
    if n > 1 {
        let _ =
            writeln!(md, "\nCorrelations over the same evaluations (near +-1: the data cannot tell the two apart):\n");
        let _ = writeln!(
            md,
            "| | {} |\n|---|{}",
            (1..=n).map(|i| format!("{i}")).collect::<Vec<_>>().join(" | "),
            "---|".repeat(n)
        );
        for (i, row) in spread.correlation.iter().enumerate() {
            let cells: Vec<String> = row.iter().map(|c| format!("{c:.3}")).collect();
            let _ = writeln!(md, "| {} `{}` | {} |", i + 1, prepared.fitted[i].path, cells.join(" | "));
        }
    }
}
