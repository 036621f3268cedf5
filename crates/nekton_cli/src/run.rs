//! `nekton run`.

use crate::args::RunArgs;
use crate::csv::CsvRecorder;
use crate::{DEMO_SCENE, DEMO_SCENE_NAME, EXIT_BAD_INPUT, EXIT_RUN_FAILED, report};
use anyhow::Result;
use indicatif::{ProgressBar, ProgressStyle};
use nekton_core::{Divergence, Engine, RobotSummary};
use nekton_scene::{LoadedScene, MorphologyRegistry, SceneSource, load_scene, load_scene_str};
use std::io::IsTerminal;
use std::process::ExitCode;

/// How a run ended.
#[derive(Debug)]
pub enum RunOutcome {
    /// It ran to the end.
    Done(Vec<RobotSummary>),
    /// It diverged; the summaries cover what ran.
    Diverged(Vec<RobotSummary>, Divergence),
}

/// Loads the scene named by `args` (or the demo scene).
pub(crate) fn load(args: &RunArgs, registry: &MorphologyRegistry) -> Result<LoadedScene> {
    match &args.scene {
        Some(path) => Ok(load_scene(&path.to_string_lossy(), registry)?),
        None => Ok(load_scene_str(SceneSource::new(DEMO_SCENE_NAME, DEMO_SCENE), registry)?),
    }
}

/// Runs a loaded scene for `duration` seconds, recording CSV every `record_every` steps when a
/// recorder is given, with an optional progress bar.
pub fn run_scene(
    engine: &mut Engine,
    duration: f64,
    record_every: u64,
    mut csv: Option<&mut CsvRecorder>,
    progress: Option<&ProgressBar>,
) -> Result<RunOutcome> {
    let steps = (duration / engine.dt()).round() as u64;
    if let Some(csv) = csv.as_deref_mut() {
        csv.record(engine)?;
    }
    for _ in 0..steps {
        if let Err(divergence) = engine.step() {
            if let Some(csv) = csv.as_deref_mut() {
                // The diverged step's state is the last row: it shows the blow-up.
                csv.record(engine)?;
                csv.write_cycles(engine)?;
                csv.flush()?;
            }
            return Ok(RunOutcome::Diverged(engine.summaries(), divergence));
        }
        if engine.steps().is_multiple_of(record_every)
            && let Some(csv) = csv.as_deref_mut()
        {
            csv.record(engine)?;
        }
        if let Some(bar) = progress {
            bar.inc(1);
        }
    }
    if let Some(csv) = csv {
        csv.write_cycles(engine)?;
        csv.flush()?;
    }
    Ok(RunOutcome::Done(engine.summaries()))
}

fn optional(value: Option<f64>, precision: usize) -> String {
    value.map_or_else(|| "-".to_owned(), |v| format!("{v:.precision$}"))
}

fn print_summary(summaries: &[RobotSummary], time: f64) {
    out!("simulated {time:.3} s");
    out!(
        "{:<16} {:<12} {:>11} {:>9} {:>6} {:>7} {:>6} {:>6} {:>9} {:>9} {:>9}",
        "robot",
        "morphology",
        "distance m",
        "U m/s",
        "cycles",
        "BL/s",
        "St",
        "A/L",
        "P+ W",
        "E+ J/m",
        "length m"
    );
    for s in summaries {
        out!(
            "{:<16} {:<12} {:>11.4} {:>9.4} {:>6} {:>7.3} {:>6} {:>6} {:>9.3e} {:>9} {:>9.3}",
            s.name,
            s.morphology,
            s.distance,
            s.forward_speed,
            s.cycles,
            s.body_lengths_per_second,
            optional(s.strouhal, 3),
            optional(s.amplitude_ratio, 3),
            s.mean_positive_power,
            s.energy_per_metre.map_or_else(|| "-".to_owned(), |e| format!("{e:.3e}")),
            s.body_length
        );
    }
    out!(
        "U: mean forward speed over whole gait cycles after settling (or distance / time without a gait); \
         St = f A_pp / U; A/L: tail peak-to-peak over body length; P+: mean positive servo power; E+: positive work per metre"
    );
}

fn execute(args: &RunArgs, registry: &MorphologyRegistry) -> Result<(RunOutcome, f64), (anyhow::Error, u8)> {
    let bad = |e: anyhow::Error| (e, EXIT_BAD_INPUT);
    let scene = load(args, registry).map_err(bad)?;
    let duration = match args.duration {
        Some(d) if !(d.is_finite() && d > 0.0) => {
            return Err(bad(anyhow::anyhow!("--duration must be a positive number of seconds, got {d}")));
        }
        Some(d) => d,
        None => scene.duration,
    };
    let record_hz = match args.record_hz.or(scene.record_hz) {
        Some(hz) if !(hz.is_finite() && hz > 0.0) => {
            return Err(bad(anyhow::anyhow!("--record-hz must be a positive rate, got {hz}")));
        }
        other => other,
    };
    let dt = scene.settings.dt;
    let record_every = record_hz.map_or(1, |hz| ((1.0 / (hz * dt)).round() as u64).max(1));
    let mut engine = scene.build_engine().map_err(|e| bad(e.into()))?;
    let mut csv = match &args.csv {
        Some(dir) => Some(CsvRecorder::create(dir, &mut engine).map_err(|e| (e, EXIT_BAD_INPUT))?),
        None => None,
    };
    let steps = (duration / dt).round() as u64;
    let bar = (!args.quiet && std::io::stderr().is_terminal() && steps > 2000).then(|| {
        let bar = ProgressBar::new(steps);
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} steps, {elapsed} elapsed, {eta} left")
                .expect("the template is valid"),
        );
        bar
    });
    let outcome =
        run_scene(&mut engine, duration, record_every, csv.as_mut(), bar.as_ref()).map_err(|e| (e, EXIT_RUN_FAILED))?;
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    Ok((outcome, engine.time()))
}

/// `nekton run`: exit 0 when done, 1 when the run diverged, 2 on bad input.
pub(crate) fn command(args: &RunArgs, registry: &MorphologyRegistry) -> ExitCode {
    match execute(args, registry) {
        Ok((RunOutcome::Done(summaries), time)) => {
            print_summary(&summaries, time);
            ExitCode::SUCCESS
        }
        Ok((RunOutcome::Diverged(summaries, divergence), time)) => {
            print_summary(&summaries, time);
            let kept = if args.csv.is_some() { " (the CSV written so far is kept)" } else { "" };
            report(&anyhow::Error::new(divergence).context(format!("the run stopped{kept}")));
            ExitCode::from(EXIT_RUN_FAILED)
        }
        Err((error, code)) => {
            report(&error);
            ExitCode::from(code)
        }
    }
}
