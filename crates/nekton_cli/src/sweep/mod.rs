//! `nekton sweep`: a scene at every point of a grid of values, in parallel, one row per point and
//! robot in `results.csv` and `results.jsonl` as each point finishes; a slice of the points
//! (`--shard`), a Slurm job array of slices (`--slurm`), and the joining of slices (`merge`).

mod args;
mod file;
mod merge;
mod slurm;

pub use args::{SweepAction, SweepArgs, SweepCommand};
pub(crate) use nekton_run::sweep_folder::{cells, fnv1a};

use crate::CliError;
use anyhow::{Context, Result, anyhow};
use indicatif::{ProgressBar, ProgressStyle};
use nekton_run::sweep_folder::{self as folder, Record, Results};
use nekton_run::{
    CsvRecorder, OutputError, Outputs, PointResult, PointSeries, SweepAxis, Written, describe, load_points, points,
    run_points,
};
use nekton_scene::{Assignment, Registry, SceneSource};
use std::collections::BTreeSet;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

/// Reads and checks everything before a point runs: the axes, the points and every point's
/// scene. `Err` is bad input.
fn prepare(args: &SweepArgs, registry: &Registry) -> Result<Prepared> {
    let from = args.from.clone();
    let (args, places) = file::with_file(args)?;
    let args = &args;
    let (Some(scene), Some(out)) = (args.scene.clone(), args.out.clone()) else {
        return Err(anyhow!("nekton sweep needs a SCENE (or --from SWEEP) and --out DIR"));
    };
    // An axis the sweep file gives is named by its place there (the file's come first).
    let in_file = |axis: usize, error: anyhow::Error| match (places.get(axis), args.set.get(axis)) {
        (Some(place), Some(value)) => error.context(format!("{place}: the sweep file's value `{value}`")),
        _ => error,
    };
    let axes = args
        .set
        .iter()
        .enumerate()
        .map(|(axis, s)| s.parse::<SweepAxis>().map_err(|e| in_file(axis, e.into())))
        .collect::<Result<Vec<_>>>()?;
    let points = points(&axes, args.zip)?;
    let path = scene.to_string_lossy().into_owned();
    let text = std::fs::read_to_string(&path).with_context(|| format!("cannot read scene `{path}`"))?;
    let scenes = load_points(&SceneSource::new(path, text.clone()), registry, &points).map_err(|e| {
        let axis = match &e {
            nekton_run::SweepError::Point { error, .. } => error.assignment(),
            _ => None,
        };
        let e = anyhow::Error::from(e);
        match axis {
            Some(axis) => in_file(axis, e),
            None => e,
        }
    })?;
    let series =
        args.csv.then(|| PointSeries { dir: out.join("points"), record_hz: args.record_hz, forces: args.forces });
    if let Some(series) = &series {
        check_series(series, &points, &scenes)?;
    }
    let command = std::env::args().collect::<Vec<_>>().join(" ");
    let record = Record::new((&scene, &text), (&args.set, args.zip), points.len(), args.shard, command);
    Ok(Prepared { args: args.clone(), from, scene, out, points, scenes, record, series })
}

/// Every point's recording: a rate no faster than its step, and not more samples than a run may
/// record.
fn check_series(series: &PointSeries, points: &[Vec<Assignment>], scenes: &[nekton_scene::LoadedScene]) -> Result<()> {
    for (point, scene) in points.iter().zip(scenes) {
        let dt = scene.settings.dt;
        if let Some(hz) = series.record_hz {
            nekton_core::rules::record_rate(hz, dt).map_err(|problem| anyhow!("--record-hz {hz}: {problem}"))?;
        }
        let steps = (scene.duration / dt).round() as u64;
        nekton_core::rules::recorded_samples(steps, series.every(scene))
            .map_err(|problem| anyhow!("--csv, point {}: {problem}", describe(point)))?;
    }
    Ok(())
}

/// A sweep read and checked, ready to run.
struct Prepared {
    /// The arguments with a sweep file's values in.
    args: SweepArgs,
    /// The sweep file, if the sweep is read from one.
    from: Option<PathBuf>,
    /// The scene file.
    scene: PathBuf,
    /// The results' folder.
    out: PathBuf,
    /// Every point's assignments.
    points: Vec<Vec<Assignment>>,
    /// Every point's scene.
    scenes: Vec<nekton_scene::LoadedScene>,
    /// The folder's record.
    record: Record,
    /// Each point's time series, if asked for.
    series: Option<PointSeries>,
}

/// What a sweep reads (its scene, its sweep file) and writes in its folder (its record and
/// results; with `--csv` the time series of every point it holds; with `--slurm` the job's
/// scripts, and the record and results its merge writes), checked before anything is made.
fn check_files(prepared: &Prepared) -> Result<(), OutputError> {
    let inputs: Vec<&Path> = std::iter::once(prepared.scene.as_path()).chain(prepared.from.as_deref()).collect();
    let out = &prepared.out;
    let mut files: Vec<PathBuf> = [folder::RECORD, folder::CSV, folder::JSONL].iter().map(|n| out.join(n)).collect();
    match (&prepared.series, prepared.args.slurm) {
        (_, Some(_)) => files.extend(slurm::SCRIPTS.iter().map(|n| out.join(n))),
        (Some(series), None) => {
            let held =
                prepared.scenes.iter().enumerate().filter(|(i, _)| prepared.args.shard.is_none_or(|s| s.holds(*i)));
            for (index, scene) in held {
                let robots = scene.robots.iter().map(|r| r.name.as_str());
                files.extend(CsvRecorder::files(&series.dir.join(index.to_string()), robots, series.forces));
            }
        }
        (None, None) => {}
    }
    Outputs::check_apart(&[Written { flag: "--out", files }], &inputs)
}

/// The swept paths, in the axes' order.
fn swept_paths(points: &[Vec<Assignment>]) -> Vec<String> {
    points.first().map(|p| p.iter().map(|a| a.path.clone()).collect()).unwrap_or_default()
}

/// `nekton sweep` and `nekton sweep merge`.
pub(crate) fn command(command: &SweepCommand, registry: &Registry) -> Result<(), CliError> {
    if let Some(SweepAction::Merge(merge)) = &command.action {
        return merge::command(merge);
    }
    let prepared = prepare(&command.sweep, registry)?;
    let args = &prepared.args;
    if args.dry_run {
        let held = (0..prepared.points.len()).filter(|&i| args.shard.is_none_or(|s| s.holds(i))).count();
        out!(
            "{}: {} points read and checked ({held} in this run); nothing run",
            prepared.scene.display(),
            prepared.points.len()
        );
        return Ok(());
    }
    check_files(&prepared).map_err(CliError::bad_input)?;
    if let Some(shards) = args.slurm {
        return slurm::command(args, shards, &prepared.scene, &prepared.out, prepared.points.len());
    }
    let args = args.clone();
    run(&args, prepared)
}

/// Checks the folder and makes every output before any is written: the folder, its record and
/// result files, and with `--csv` the points' folder, each point to run checked to have room for
/// its time series (they are made as it runs). Returns the results and the points done already.
fn open(
    out: &Path,
    record: &Record,
    points: &[Vec<Assignment>],
    scenes: &[nekton_scene::LoadedScene],
    series: Option<&PointSeries>,
    mine: impl Fn(&usize) -> bool,
) -> Result<(Results, BTreeSet<usize>)> {
    let opening = Results::check(out, record, &swept_paths(points))?;
    let done = opening.done();
    let mut outputs = Outputs::new();
    if let Some(series) = series {
        outputs.folder(&series.dir)?;
        for (index, scene) in scenes.iter().enumerate().filter(|(i, _)| mine(i) && !done.contains(i)) {
            let dir = series.dir.join(index.to_string());
            Outputs::check_folder(&dir)?;
            if dir.is_dir() {
                let robots = scene.robots.iter().map(|r| r.name.as_str());
                for file in CsvRecorder::files(&dir, robots, series.forces) {
                    Outputs::check_file(&file)?;
                }
            }
        }
    }
    let results = opening.open(&mut outputs)?;
    outputs.keep();
    Ok((results, done))
}

/// Runs the sweep's points (those of its shard) that its folder does not hold yet.
fn run(args: &SweepArgs, prepared: Prepared) -> Result<(), CliError> {
    let Prepared { out, points, scenes, record, series, .. } = prepared;
    let mine = |i: &usize| args.shard.is_none_or(|s| s.holds(*i));
    let (results, done) = open(&out, &record, &points, &scenes, series.as_ref(), mine)?;
    let results = Mutex::new(results);
    let held = (0..points.len()).filter(mine).count();
    if !done.is_empty() {
        eprintln!("resuming: {} of {held} points are done already", done.len());
    }
    let todo: Vec<usize> = (0..points.len()).filter(|i| mine(i) && !done.contains(i)).collect();
    let scenes: Vec<(usize, nekton_scene::LoadedScene)> =
        scenes.into_iter().enumerate().filter(|(i, _)| mine(i) && !done.contains(i)).collect();
    let bar = if args.quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(todo.len() as u64)
    };
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} points, ETA {eta} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let failures = std::sync::atomic::AtomicUsize::new(0);
    let write_error = Mutex::new(None);
    let started = Instant::now();
    let done = |r: &PointResult| {
        if r.failure.is_some() {
            let n = failures.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            bar.set_message(format!("{n} failed"));
        }
        let written = results
            .lock()
            .map_err(|_| std::io::Error::other("poisoned"))
            .and_then(|mut w| w.write(&points[r.index], r));
        if let Err(e) = written
            && let Ok(mut slot) = write_error.lock()
        {
            slot.get_or_insert(e);
        }
        bar.inc(1);
    };
    let all = run_points(&scenes, series.as_ref(), &done);
    bar.finish_and_clear();
    if let Ok(Some(e)) = write_error.into_inner() {
        return Err(CliError::run_failed(anyhow!(e).context(format!("cannot write the results in {}", out.display()))));
    }
    let failed: Vec<&PointResult> = all.iter().filter(|r| r.failure.is_some()).collect();
    for r in &failed {
        eprintln!("point {} ({}) failed: {}", r.index, describe(&points[r.index]), r.failure.as_deref().unwrap_or(""));
    }
    out!(
        "{} points, {} failed, in {:.1} s; results in {}",
        all.len(),
        failed.len(),
        started.elapsed().as_secs_f64(),
        out.join(folder::CSV).display()
    );
    if failed.is_empty() { Ok(()) } else { Err(CliError::shown()) }
}
