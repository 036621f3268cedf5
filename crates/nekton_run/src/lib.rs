//! Running a Nekton scene in-process: [`Simulation`] is the engine handle for front ends (load
//! with overrides, step, read into the caller's buffers, steer between steps, reset); [`run_scene`] steps an engine for a duration and hands the
//! sampled steps to [`Recorder`]s; [`CsvRecorder`] writes the CSV time series, [`MemoryRecorder`]
//! keeps them for a caller that reads results without files (sweeps, calibration), and the Rerun
//! recorder of `nekton_rerun` implements the same trait.
//!
//! A run takes its stop signal as a value ([`RunControl::stop`]): the caller decides what sets it
//! (the command line's Ctrl-C, a sweep's cancellation). An [`Engine`](nekton_core::Engine) is
//! `Send`, so that runs go one per worker thread.
//!
//! [`Outputs`] makes a command's folders and files before any is written, and removes what it
//! made if one of them cannot be made, so that a refused command leaves nothing behind;
//! [`Outputs::check_apart`] checks first that none of them is one of the command's inputs or
//! another of its outputs.
//!
//! [`calibration`] runs a scene as the objective of a fit to a measured trajectory.

pub mod calibration;
mod csv;
mod file_error;
mod memory;
mod outputs;
mod recorder;
mod run;
mod simulation;
mod sweep;

pub use csv::{CYCLE_COLUMNS, CsvRecorder, ROBOT_COLUMNS, ReservedCsv};
pub use file_error::FileError;
pub use memory::{MemoryRecorder, MemorySample};
pub use outputs::{OutputError, Outputs, Written};
pub use recorder::{RecordError, Recorder, RunEvent};
pub use run::{RunControl, RunError, RunOutcome, record_every, run_scene};
pub use simulation::{JointId, LinkId, Perturbation, RobotDescription, RobotId, Simulation, SimulationError};
pub use sweep::folder as sweep_folder;
pub use sweep::{
    MAX_SHARDS, MAX_SWEEP_POINTS, PointResult, PointSeries, Shard, SweepAxis, SweepError, describe, load_points,
    points, run_points,
};
