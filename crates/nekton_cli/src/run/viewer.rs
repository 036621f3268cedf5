//! The Rerun recording of `nekton run` (`--rrd`, `--spawn`, `--connect`), from `nekton_rerun`
//! when the cargo feature `recording` is on (the default). A build without it (`cargo build -p
//! nekton --no-default-features`, for a headless cluster: no Rerun SDK, a third of the
//! dependencies) keeps the flags and refuses them with what to rebuild.

use super::{RunArgs, Timing};
use crate::CliError;
#[cfg(feature = "recording")]
use crate::DEMO_SCENE_NAME;
use nekton_run::{Outputs, Recorder, Simulation};

/// The Rerun recorder of a run.
#[cfg(feature = "recording")]
pub(crate) type Viewer = nekton_rerun::RerunRecorder;

/// No recorder can exist in a build without the `recording` feature.
#[cfg(not(feature = "recording"))]
pub(crate) enum Viewer {}

/// The Rerun sink asked for, if any.
#[cfg(feature = "recording")]
fn sink(args: &RunArgs) -> Option<nekton_rerun::Sink> {
    if let Some(path) = &args.rrd {
        Some(nekton_rerun::Sink::File(path.clone()))
    } else if args.spawn {
        Some(nekton_rerun::Sink::Spawn)
    } else {
        args.connect.clone().map(nekton_rerun::Sink::Connect)
    }
}

/// Reserves the recording's file among the run's outputs (`--rrd`).
#[cfg(feature = "recording")]
pub(crate) fn reserve(args: &RunArgs, outputs: &mut Outputs) -> Result<(), CliError> {
    match sink(args) {
        Some(sink) => sink.reserve(outputs).map_err(CliError::bad_input),
        None => Ok(()),
    }
}

/// The Rerun recorder on its stream (a file, a spawned or a connected viewer), with the scene's
/// text and how it is run; `None` when no sink is asked for.
#[cfg(feature = "recording")]
pub(crate) fn open(args: &RunArgs, sim: &Simulation, timing: &Timing) -> Result<Option<Viewer>, CliError> {
    let Some(sink) = sink(args) else { return Ok(None) };
    let name = args.scene.as_ref().map_or(DEMO_SCENE_NAME.to_owned(), |p| p.display().to_string());
    let stream = sink.open(&name).map_err(CliError::bad_input)?;
    let mut recorder = Viewer::new(stream, sim, &name).map_err(CliError::run_failed)?;
    if let Some(robot) = &args.follow {
        recorder.follow(robot).map_err(CliError::bad_input)?;
    }
    let Timing { duration, dt, record_every } = timing;
    let run = format!(
        "Run for {duration} s at dt = {dt} s, sampled every {record_every} steps{}.",
        if args.duration.is_some() { " (--duration)" } else { "" }
    );
    recorder.scene_source(&name, &sim.scene().source.text, &run).map_err(CliError::run_failed)?;
    Ok(Some(recorder))
}

/// The recorder as one of the run's recorders.
#[cfg(feature = "recording")]
pub(crate) fn recorder(viewer: &mut Viewer) -> &mut dyn Recorder {
    viewer
}

/// The summary table into the recording, and the stream closed (flushed).
#[cfg(feature = "recording")]
pub(crate) fn finish(viewer: Viewer, sim: &Simulation, table: &str) -> Result<(), CliError> {
    viewer.summary(sim, table).map_err(CliError::run_failed)?;
    viewer.close().map_err(CliError::run_failed)
}

/// Refuses a recording flag: this build has no Rerun SDK.
#[cfg(not(feature = "recording"))]
pub(crate) fn reserve(args: &RunArgs, _outputs: &mut Outputs) -> Result<(), CliError> {
    let flag = if args.rrd.is_some() {
        "--rrd"
    } else if args.spawn {
        "--spawn"
    } else if args.connect.is_some() {
        "--connect"
    } else {
        return Ok(());
    };
    Err(CliError::bad_input(anyhow::anyhow!(
        "{flag}: this nekton was built without Rerun recording (the cargo feature `recording`, on by default); \
         build it with the default features to record, or write CSV with --csv"
    )))
}

/// Nothing to open: [`reserve`] has refused every recording flag.
#[cfg(not(feature = "recording"))]
pub(crate) fn open(_args: &RunArgs, _sim: &Simulation, _timing: &Timing) -> Result<Option<Viewer>, CliError> {
    Ok(None)
}

/// No recorder exists in this build.
#[cfg(not(feature = "recording"))]
pub(crate) fn recorder(viewer: &mut Viewer) -> &mut dyn Recorder {
    match *viewer {}
}

/// No recorder exists in this build.
#[cfg(not(feature = "recording"))]
pub(crate) fn finish(viewer: Viewer, _sim: &Simulation, _table: &str) -> Result<(), CliError> {
    match viewer {}
}
