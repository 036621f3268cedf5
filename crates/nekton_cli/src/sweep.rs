//! `nekton sweep`: a scene at every point of a grid of values, in parallel, one row per point and
//! robot in `results.csv` and `results.jsonl` as each point finishes.

use crate::args::SweepArgs;
use crate::{EXIT_BAD_INPUT, EXIT_RUN_FAILED, report};
use anyhow::{Context, Result, anyhow};
use indicatif::{ProgressBar, ProgressStyle};
use nekton_run::{PointResult, SweepAxis, describe, load_points, points, run_points};
use nekton_scene::{Assignment, Registry, SceneSource};
use std::fs::File;
use std::io::{BufWriter, IsTerminal, Write};
use std::process::ExitCode;
use std::sync::Mutex;
use std::time::Instant;

/// The columns after the swept paths.
const COLUMNS: &str = "robot,status,U,BL_per_s,St,A_over_L,P_plus,E_plus_per_m,tow_force,wall_s,message";

/// A CSV field, quoted when it holds a comma, a quote or a line break.
fn field(text: &str) -> String {
    if text.contains([',', '"', '\n']) { format!("\"{}\"", text.replace('"', "\"\"")) } else { text.to_owned() }
}

fn number(value: Option<f64>) -> String {
    value.map_or_else(String::new, |v| format!("{v}"))
}

/// The two result files, written as points finish.
struct Results {
    csv: BufWriter<File>,
    jsonl: BufWriter<File>,
}

/// FNV-1a, 64 bits: a hash that stays the same across Rust versions and machines.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
}

/// What makes two sweeps the same one: the scene's text, the swept values and how they combine.
fn sweep_key(scene_text: &str, args: &SweepArgs) -> String {
    let mut what = scene_text.to_owned();
    for set in &args.set {
        what.push('\n');
        what.push_str(set);
    }
    what.push_str(if args.zip { "\nzip" } else { "\ngrid" });
    format!("{:016x}", fnv1a(what.as_bytes()))
}

/// The folder's record of its sweep, `sweep.ron`.
fn manifest(args: &SweepArgs, scene_text: &str) -> String {
    let quoted = |s: &str| format!("{s:?}");
    let command: Vec<String> = std::env::args().collect();
    format!(
        "// Written by `nekton sweep`; a rerun with the same scene and values resumes, skipping the points done.\n(\n    \
         key: {},\n    scene: {},\n    scene_fnv1a64: \"{:016x}\",\n    engine: \"nekton {}\",\n    command: {},\n    \
         set: [{}],\n    zip: {},\n)\n",
        quoted(&sweep_key(scene_text, args)),
        quoted(&args.scene.to_string_lossy()),
        fnv1a(scene_text.as_bytes()),
        env!("CARGO_PKG_VERSION"),
        quoted(&command.join(" ")),
        args.set.iter().map(|s| quoted(s)).collect::<Vec<_>>().join(", "),
        args.zip
    )
}

/// The points a folder's results.csv already has.
fn finished_points(csv: &str) -> std::collections::BTreeSet<usize> {
    csv.lines().skip(1).filter_map(|l| l.split(',').next()?.parse().ok()).collect()
}

impl Results {
    /// The folder's result files: new, or, for the same sweep, opened to append (with the points
    /// already done). A folder of another sweep is refused.
    fn open(args: &SweepArgs, paths: &[String], scene_text: &str) -> Result<(Self, std::collections::BTreeSet<usize>)> {
        std::fs::create_dir_all(&args.out).with_context(|| format!("cannot make {}", args.out.display()))?;
        let (csv, jsonl, record) =
            (args.out.join("results.csv"), args.out.join("results.jsonl"), args.out.join("sweep.ron"));
        let key = sweep_key(scene_text, args);
        let done = if record.exists() {
            let text = std::fs::read_to_string(&record).with_context(|| format!("cannot read {}", record.display()))?;
            if !text.contains(&format!("key: \"{key}\"")) {
                return Err(anyhow!(
                    "{} holds the results of another sweep (another scene or other values): give another --out",
                    args.out.display()
                ));
            }
            finished_points(&std::fs::read_to_string(&csv).unwrap_or_default())
        } else if csv.exists() || jsonl.exists() {
            return Err(anyhow!("{} already holds results of unknown origin: give another --out", args.out.display()));
        } else {
            std::fs::write(&record, manifest(args, scene_text))
                .with_context(|| format!("cannot write {}", record.display()))?;
            Default::default()
        };
        let append = |path: &std::path::Path| {
            std::fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open(path)
                .map(BufWriter::new)
                .with_context(|| format!("cannot open {}", path.display()))
        };
        let fresh = !csv.exists() || std::fs::metadata(&csv).map(|m| m.len() == 0).unwrap_or(true);
        let mut results = Self { csv: append(&csv)?, jsonl: append(&jsonl)? };
        if fresh {
            let header: Vec<String> = paths.iter().map(|p| field(p)).collect();
            writeln!(results.csv, "point,{},{COLUMNS}", header.join(",")).context("cannot write results.csv")?;
        }
        Ok((results, done))
    }

    /// The point's rows: one per robot (one without a robot if it never built).
    fn write(&mut self, point: &[Assignment], r: &PointResult) -> std::io::Result<()> {
        let status = if r.failure.is_some() { "failed" } else { "ok" };
        let message = r.failure.clone().unwrap_or_default();
        let values: Vec<String> = point.iter().map(|a| field(&a.value)).collect();
        let rows: Vec<Option<&nekton_core::RobotSummary>> =
            if r.summaries.is_empty() { vec![None] } else { r.summaries.iter().map(Some).collect() };
        for s in rows {
            let cells = [
                s.map_or_else(String::new, |s| s.name.clone()),
                status.to_owned(),
                number(s.map(|s| s.forward_speed)),
                number(s.map(|s| s.body_lengths_per_second)),
                number(s.and_then(|s| s.strouhal)),
                number(s.and_then(|s| s.amplitude_ratio)),
                number(s.map(|s| s.mean_positive_power)),
                number(s.and_then(|s| s.energy_per_metre)),
                number(s.and_then(|s| s.tow_force)),
                format!("{:.3}", r.wall_seconds),
                field(&message),
            ];
            writeln!(self.csv, "{},{},{}", r.index, values.join(","), cells.join(","))?;
            let set: serde_json::Map<String, serde_json::Value> =
                point.iter().map(|a| (a.path.clone(), serde_json::Value::String(a.value.clone()))).collect();
            let row = serde_json::json!({
                "point": r.index,
                "set": set,
                "robot": s.map(|s| s.name.clone()),
                "status": status,
                "U": s.map(|s| s.forward_speed),
                "BL_per_s": s.map(|s| s.body_lengths_per_second),
                "St": s.and_then(|s| s.strouhal),
                "A_over_L": s.and_then(|s| s.amplitude_ratio),
                "P_plus": s.map(|s| s.mean_positive_power),
                "E_plus_per_m": s.and_then(|s| s.energy_per_metre),
                "tow_force": s.and_then(|s| s.tow_force),
                "wall_s": r.wall_seconds,
                "message": r.failure,
            });
            writeln!(self.jsonl, "{row}")?;
        }
        self.csv.flush()?;
        self.jsonl.flush()
    }
}

/// Reads and checks everything before a point runs: the axes, the points and every point's
/// scene. `Err` is bad input.
fn prepare(
    args: &SweepArgs,
    registry: &Registry,
) -> Result<(Vec<Vec<Assignment>>, Vec<nekton_scene::LoadedScene>, String)> {
    let axes = args.set.iter().map(|s| s.parse::<SweepAxis>()).collect::<Result<Vec<_>, _>>()?;
    let points = points(&axes, args.zip)?;
    let path = args.scene.to_string_lossy().into_owned();
    let text = std::fs::read_to_string(&path).with_context(|| format!("cannot read scene `{path}`"))?;
    let scenes = load_points(&SceneSource::new(path, text.clone()), registry, &points)?;
    Ok((points, scenes, text))
}

/// `nekton sweep`.
pub(crate) fn command(args: &SweepArgs, registry: &Registry) -> ExitCode {
    let bad = |e: &anyhow::Error| {
        report(e);
        ExitCode::from(EXIT_BAD_INPUT)
    };
    let (points, scenes, text) = match prepare(args, registry) {
        Ok(prepared) => prepared,
        Err(e) => return bad(&e),
    };
    let paths: Vec<String> = points.first().map(|p| p.iter().map(|a| a.path.clone()).collect()).unwrap_or_default();
    let (results, done) = match Results::open(args, &paths, &text) {
        Ok((r, done)) => (Mutex::new(r), done),
        Err(e) => return bad(&e),
    };
    if !done.is_empty() {
        eprintln!("resuming: {} of {} points are done already", done.len(), points.len());
    }
    let todo: Vec<usize> = (0..points.len()).filter(|i| !done.contains(i)).collect();
    let scenes: Vec<(usize, nekton_scene::LoadedScene)> =
        scenes.into_iter().enumerate().filter(|(i, _)| !done.contains(i)).collect();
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
    let all = run_points(&scenes, &done);
    bar.finish_and_clear();
    if let Ok(Some(e)) = write_error.into_inner() {
        report(&anyhow!(e).context(format!("cannot write the results in {}", args.out.display())));
        return ExitCode::from(EXIT_RUN_FAILED);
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
        args.out.join("results.csv").display()
    );
    if failed.is_empty() { ExitCode::SUCCESS } else { ExitCode::from(EXIT_RUN_FAILED) }
}
