//! `nekton validate`: every validation case the engine runs, in parallel, as a Markdown report
//! (with, in a folder, the figure of every check's error against its band).

mod args;
mod figure;

pub use args::ValidateArgs;

use crate::CliError;
use anyhow::{Context, anyhow};
use indicatif::{ProgressBar, ProgressStyle};
use nekton_run::Outputs;
use nekton_scene::Registry;
use nekton_validate::{Case, Check, ValidateError, cases, markdown};
use rayon::prelude::*;
use std::io::IsTerminal;
use std::time::Instant;

/// The report's file name, in `--out`.
const REPORT: &str = "validation_report.md";

/// A case's line as it finishes: its checks passed, failed and printed, and its time.
fn finished(case: &Case, result: &Result<Vec<Check>, ValidateError>, seconds: f64) -> String {
    match result {
        Ok(checks) => {
            let count = |want: Option<bool>| checks.iter().filter(|c| c.passed() == want).count();
            format!(
                "{}: {} checks, {} pass, {} fail, {} printed ({seconds:.1} s)",
                case.ids,
                checks.len(),
                count(Some(true)),
                count(Some(false)),
                count(None)
            )
        }
        Err(e) => format!("{}: could not run: {e} ({seconds:.1} s)", case.ids),
    }
}

/// `nekton validate`.
pub(crate) fn command(args: &ValidateArgs, registry: &Registry) -> Result<(), CliError> {
    let all = cases();
    let unknown: Vec<&String> =
        args.cases.iter().filter(|id| !all.iter().any(|c| c.each_id().any(|i| i == id.as_str()))).collect();
    if !unknown.is_empty() {
        let ids: Vec<&str> = all.iter().flat_map(Case::each_id).collect();
        return Err(CliError::bad_input(anyhow!("--cases: no case {:?}; the cases are {}", unknown, ids.join(", "))));
    }
    // The report's folder and files are checked before the cases run (they are written at the end).
    let report_files = args.out.as_ref().map(|dir| (dir.join(REPORT), dir.join(figure::FIGURE)));
    if let (Some(dir), Some((path, figure))) = (&args.out, &report_files)
        && let Err(e) = Outputs::check_file(path).and_then(|()| Outputs::check_file(figure))
    {
        return Err(CliError::bad_input(
            anyhow::Error::new(e).context(format!("--out {}: the report cannot be written there", dir.display())),
        ));
    }
    let chosen: Vec<&Case> = all
        .iter()
        .filter(|c| args.cases.is_empty() || c.each_id().any(|i| args.cases.iter().any(|a| a == i)))
        .collect();
    let bar =
        if std::io::stderr().is_terminal() { ProgressBar::new(chosen.len() as u64) } else { ProgressBar::hidden() };
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {elapsed} elapsed, ETA {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let results: Vec<(&Case, Result<Vec<Check>, ValidateError>)> = chosen
        .par_iter()
        .map(|case| {
            let started = Instant::now();
            let result = case.run(registry);
            let line = finished(case, &result, started.elapsed().as_secs_f64());
            if bar.is_hidden() {
                eprintln!("{line}");
            } else {
                bar.println(line);
            }
            bar.inc(1);
            (*case, result)
        })
        .collect();
    bar.finish_and_clear();
    let mut text = markdown(&results);
    match &report_files {
        Some((path, figure)) => {
            let checks: Vec<&Check> = results.iter().filter_map(|(_, r)| r.as_ref().ok()).flatten().collect();
            text.push_str(&format!(
                "\n## Every check against its band\n\n![each check's error in units of its band]({})\n",
                figure::FIGURE
            ));
            // Both files are made before either is written; until `keep`, a refusal removes them.
            let mut outputs = Outputs::new();
            let written = outputs
                .file(path)
                .and_then(|()| outputs.file(figure))
                .map_err(anyhow::Error::from)
                .and_then(|()| figure::draw(&checks, figure))
                .and_then(|()| std::fs::write(path, &text).map_err(anyhow::Error::from))
                .with_context(|| format!("cannot write {}", path.display()));
            written?;
            outputs.keep();
            out!("{}", text.lines().nth(2).unwrap_or_default());
            out!("report in {}", path.display());
        }
        None => out!("{text}"),
    }
    let failed =
        results.iter().any(|(_, r)| r.as_ref().map_or(true, |checks| checks.iter().any(|k| k.passed() == Some(false))));
    if failed { Err(CliError::shown()) } else { Ok(()) }
}
