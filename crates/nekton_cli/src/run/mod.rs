//! `nekton run`.

mod args;
mod viewer;

pub use args::RunArgs;

use crate::{CliError, DEMO_SCENE, DEMO_SCENE_NAME, EXIT_INTERRUPTED};
use anyhow::Result;
use indicatif::{ProgressBar, ProgressStyle};
use nekton_core::{Engine, RobotSummary};
use nekton_run::{
    CsvRecorder, OutputError, Outputs, Recorder, RunControl, RunOutcome, Simulation, Written, record_every,
};
use nekton_scene::{LoadedScene, PublishedSpeed, Registry, SceneSource, load_scene_with};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// Recording rate when a Rerun sink is asked for and neither the command line nor the scene sets
/// one: a viewing rate, decimating the physics steps.
pub const VIEWING_HZ: f64 = 30.0;

/// A flag that the first Ctrl-C (or SIGTERM) sets, so that the run ends with its recordings
/// flushed; a second signal ends the process at once with [`EXIT_INTERRUPTED`]. `None` when the
/// handlers cannot be installed (the run is then simply killed by the signal).
fn stop_on_signal() -> Option<Arc<AtomicBool>> {
    let flag = Arc::new(AtomicBool::new(false));
    for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        // The shutdown first: it only fires when the flag is already set, by an earlier signal.
        signal_hook::flag::register_conditional_shutdown(signal, i32::from(EXIT_INTERRUPTED), Arc::clone(&flag))
            .ok()?;
        signal_hook::flag::register(signal, Arc::clone(&flag)).ok()?;
    }
    Some(flag)
}

/// Loads the scene named by `args` (or the demo scene).
/// Fewest robots for which `nekton run` splits a pool over the cores by default: the worlds meet
/// twice a step (10 to 30 us on the 2-core machine this was measured on), which a few small robots
/// may not repay (two four-link chains: 40 us per step on one thread and on two; ten: 1.05 to
/// 1.7 times faster on two, from one run to another).
const MIN_ROBOTS_TO_SPLIT: usize = 8;

pub(crate) fn load(args: &RunArgs, registry: &Registry) -> Result<LoadedScene> {
    match &args.scene {
        Some(path) => Ok(load_scene_with(&path.to_string_lossy(), registry, &args.set)?),
        None => {
            Ok(nekton_scene::load_source_with(&SceneSource::new(DEMO_SCENE_NAME, DEMO_SCENE), registry, &args.set)?)
        }
    }
}

fn optional(value: Option<f64>, precision: usize) -> String {
    value.map_or_else(|| "-".to_owned(), |v| format!("{v:.precision$}"))
}

fn print_summary(summaries: &[RobotSummary], time: f64, references: &[(String, PublishedSpeed)]) {
    out!("{}", summary_table(summaries, time, references));
}

/// Each robot's published speed, by robot name, from the scene's `reference` fields.
#[must_use]
pub fn published_speeds(scene: &LoadedScene) -> Vec<(String, PublishedSpeed)> {
    scene
        .robots
        .iter()
        .zip(&scene.references)
        .filter_map(|(robot, reference)| reference.clone().map(|r| (robot.name.clone(), r)))
        .collect()
}

/// The run summary as printed: the simulated time, a row per robot, a line per robot with a
/// published speed (its `reference`) comparing the two, and a line on the columns.
#[must_use]
pub fn summary_table(summaries: &[RobotSummary], time: f64, references: &[(String, PublishedSpeed)]) -> String {
    use std::fmt::Write;
    let mut text = String::new();
    let mut line = |args: std::fmt::Arguments| {
        let _ = text.write_fmt(args);
        text.push('\n');
    };
    line(format_args!("simulated {time:.3} s"));
    line(format_args!(
        "{:<16} {:<12} {:>11} {:>9} {:>6} {:>7} {:>6} {:>6} {:>9} {:>9} {:>9}",
        "robot", "morphology", "distance m", "U m/s", "cycles", "BL/s", "St", "A/L", "P+ W", "E+ J/m", "length m"
    ));
    for s in summaries {
        line(format_args!(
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
        ));
    }
    for s in summaries {
        if let Some(tow) = s.tow_force {
            line(format_args!(
                "{}: tow force {tow:.4e} N (the carriage's mean force along the heading: > 0 pulls the robot, \
                 < 0 holds it back, its thrust exceeding its drag)",
                s.name
            ));
        }
    }
    for (name, reference) in references {
        if let Some(s) = summaries.iter().find(|s| &s.name == name) {
            line(format_args!("{}", reference.compare(name, s.forward_speed)));
        }
    }
    line(format_args!(
        "U: mean forward speed over whole gait cycles after settling (or distance / time without a gait); \
         St = f A_pp / U and A/L (tail peak-to-peak over body length) for a robot that beats its tail ('-' for one that \
         rows or paddles, and before the first whole cycle); P+: mean positive servo power; E+: positive work per metre"
    ));
    text.pop();
    text
}

/// What a run ended with: its outcome, the simulated time, and the robots' published speeds.
type Ended = (RunOutcome, f64, Vec<(String, PublishedSpeed)>);

fn execute(args: &RunArgs, registry: &Registry) -> Result<Ended, CliError> {
    let mut scene = load(args, registry).map_err(CliError::bad_input)?;
    let references = references_as_run(args, &scene);
    let timing = timing(args, &mut scene)?;
    let mut sim = Simulation::new(scene).map_err(CliError::bad_input)?;
    warn(args, sim.scene(), args.records())?;
    check_files(args, &sim).map_err(CliError::bad_input)?;
    // Every output is made before any is written; until `keep`, a refusal removes what was made.
    // The viewer is opened before the CSV files are started, so that a viewer that cannot be
    // opened leaves every existing file as it was.
    let mut outputs = Outputs::new();
    viewer::reserve(args, &mut outputs)?;
    let csv = match &args.csv {
        Some(dir) => Some(CsvRecorder::reserve(&mut outputs, dir, &sim, args.forces).map_err(CliError::bad_input)?),
        None => None,
    };
    let mut rerun = viewer::open(args, &sim, &timing)?;
    let mut csv = csv.map(|reserved| reserved.open(&sim)).transpose().map_err(CliError::bad_input)?;
    outputs.keep();
    let bar = progress_bar(args, (timing.duration / timing.dt).round() as u64);
    let mut recorders: Vec<&mut dyn Recorder> = Vec::new();
    if let Some(csv) = csv.as_mut() {
        recorders.push(csv);
    }
    if let Some(rerun) = rerun.as_mut() {
        recorders.push(viewer::recorder(rerun));
    }
    let stop = stop_on_signal();
    let advance = |done: u64| {
        if let Some(bar) = &bar {
            bar.set_position(done);
        }
    };
    let control = RunControl { progress: bar.as_ref().map(|_| &advance as &dyn Fn(u64)), stop: stop.as_deref() };
    let outcome =
        sim.run(timing.duration, timing.record_every, &mut recorders, control).map_err(CliError::run_failed)?;
    drop(recorders);
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    if let Some(rerun) = rerun {
        viewer::finish(rerun, &sim, &summary_table(outcome.summaries(), sim.time(), &references))?;
    }
    Ok((outcome, sim.time(), references))
}

/// Every robot's published speed, marked changed when the run sets any of the robot's values (by
/// name or by index): a published speed is for the scene as written, so such a run shows it
/// without comparing.
fn references_as_run(args: &RunArgs, scene: &LoadedScene) -> Vec<(String, PublishedSpeed)> {
    let mut references = published_speeds(scene);
    for (robot, reference) in &mut references {
        let index = scene.robots.iter().position(|r| &r.name == robot);
        let prefixes = [Some(format!("robots[{robot}]")), index.map(|i| format!("robots[{i}]"))];
        reference.changed = args
            .set
            .iter()
            .find(|a| prefixes.iter().flatten().any(|p| a.path.starts_with(p.as_str())))
            .map(|a| a.path.clone());
    }
    references
}

/// How long a run is, its step, and how often it samples.
struct Timing {
    /// Simulated time, s.
    duration: f64,
    /// The step, s.
    dt: f64,
    /// Steps between samples.
    record_every: u64,
}

/// The run's threads (set on the scene), duration and sampling, from the flags and the scene,
/// each flag checked.
fn timing(args: &RunArgs, scene: &mut LoadedScene) -> Result<Timing, CliError> {
    let bad = |flag: String, problem: nekton_core::Problem| CliError::bad_input(anyhow::anyhow!("{flag}: {problem}"));
    scene.settings.threads = match args.threads {
        Some(n) => nekton_core::rules::threads(n).map_err(|p| bad(format!("--threads {n}"), p))?,
        None if scene.robots.len() < MIN_ROBOTS_TO_SPLIT => 1,
        None => std::thread::available_parallelism().map_or(1, |n| n.get().min(nekton_core::rules::MAX_THREADS)),
    };
    let duration = match args.duration {
        Some(d) if !(d.is_finite() && d > 0.0) => {
            return Err(CliError::bad_input(anyhow::anyhow!(
                "--duration must be a positive number of seconds, got {d}"
            )));
        }
        Some(d) => d,
        None => scene.duration,
    };
    let dt = scene.settings.dt;
    if let Some(hz) = args.record_hz {
        nekton_core::rules::record_rate(hz, dt).map_err(|p| bad(format!("--record-hz {hz}"), p))?;
    }
    // The viewer's default rate, at most one sample a step.
    let record_hz = args.record_hz.or(scene.record_hz).or_else(|| args.records().then(|| VIEWING_HZ.min(1.0 / dt)));
    if args.duration.is_some() {
        nekton_core::rules::run_steps(duration, dt).map_err(|p| bad(format!("--duration {duration}"), p))?;
    }
    let record_every = record_every(record_hz, dt);
    if args.csv.is_some() || args.records() {
        let steps = (duration / dt).round() as u64;
        nekton_core::rules::recorded_samples(steps, record_every)
            .map_err(|p| bad(format!("recording {duration} s"), p))?;
    }
    Ok(Timing { duration, dt, record_every })
}

/// The scene's warnings, and those of a recording rate on a run that records nothing; with
/// `--deny-warnings`, any of them refuses the run.
fn warn(args: &RunArgs, scene: &LoadedScene, viewing: bool) -> Result<(), CliError> {
    let mut warnings: Vec<String> = scene.warnings.iter().map(ToString::to_string).collect();
    if args.csv.is_none() && !viewing {
        warnings.extend(scene.unused_recording_rate().map(|w| w.to_string()));
        if let Some(hz) = args.record_hz {
            warnings.push(format!("--record-hz {hz}: {}", nekton_scene::NOTHING_RECORDED));
        }
    }
    crate::warn(&warnings, args.deny_warnings).map_err(CliError::bad_input)
}

/// A progress bar on a terminal, for a run of more than 2000 steps (none with `--quiet`).
fn progress_bar(args: &RunArgs, steps: u64) -> Option<ProgressBar> {
    (!args.quiet && std::io::stderr().is_terminal() && steps > 2000).then(|| {
        let bar = ProgressBar::new(steps);
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} steps, {elapsed} elapsed, {eta} left")
                .expect("the template is valid"),
        );
        bar
    })
}

/// What a run reads (its scene) and writes (its recording, `--rrd`, and its CSV files, `--csv`, the
/// cycles tables included), checked before any output is made: none of them the scene, and the
/// recording none of the CSV files.
fn check_files(args: &RunArgs, engine: &Engine) -> Result<(), OutputError> {
    let inputs: Vec<&Path> = args.scene.iter().map(PathBuf::as_path).collect();
    let mut written = vec![Written { flag: "--rrd", files: args.rrd.iter().cloned().collect() }];
    if let Some(dir) = &args.csv {
        let robots = engine.robot_reports();
        let files = CsvRecorder::files(dir, robots.iter().map(|r| r.name.as_str()), args.forces);
        written.push(Written { flag: "--csv", files });
    }
    Outputs::check_apart(&written, &inputs)
}

/// `nekton run`: exit 0 when done, 1 when the run diverged, 2 on bad input, 130 when interrupted;
/// the summary is printed however the run ended.
pub(crate) fn command(args: &RunArgs, registry: &Registry) -> Result<(), CliError> {
    let (outcome, time, references) = execute(args, registry)?;
    print_summary(outcome.summaries(), time, &references);
    match outcome {
        RunOutcome::Done(_) => {
            print_written(args);
            Ok(())
        }
        RunOutcome::Diverged(_, divergence) => {
            Err(CliError::run_failed(anyhow::Error::new(divergence).context(format!("the run stopped{}", kept(args)))))
        }
        RunOutcome::Interrupted(_) => {
            Err(CliError::interrupted(anyhow::anyhow!("interrupted at t = {time:.3} s{}", kept(args))))
        }
    }
}

/// Where a run wrote its files.
fn print_written(args: &RunArgs) {
    if let Some(dir) = &args.csv {
        out!("CSV files in {}", dir.display());
    }
    if let Some(rrd) = &args.rrd {
        out!("recording in {} (open it with `rerun {}`)", rrd.display(), rrd.display());
    }
}

/// What a run that ended early leaves behind.
fn kept(args: &RunArgs) -> &'static str {
    match (args.csv.is_some(), args.records()) {
        (true, true) => " (the CSV and the Rerun recording written so far are kept)",
        (true, false) => " (the CSV written so far is kept)",
        (false, true) => " (the Rerun recording written so far is kept)",
        (false, false) => "",
    }
}
