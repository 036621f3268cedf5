//! Calibration against a measured trajectory or a per-cycle table (`docs/calibration.md`): the
//! target's columns, a run's track of the same robot, the objective between them, the problem that runs a scene
//! at a point of fitted values, and the journal of every point evaluated, from which a rerun
//! resumes. The minimisers are `nekton_calibrate`'s; the command that drives them (progress,
//! outputs, the report) is `nekton calibrate`'s.

mod cycles;
mod journal;
mod objective;
mod problem;
mod target;
mod track;

pub use cycles::{CYCLE_METRICS, CycleTarget, metric};
pub use journal::{Entry, FAILED, JOURNAL, Journal, JournalError};
pub use objective::{Alignment, Evaluation, Frame, Measure, Objective, ObjectiveError, Term};
pub use problem::{Calibration, Goal, assignments, ron_number};
pub use target::{Column, MAX_TARGET_ROWS, Target, TargetError, angles, unwrap_degrees};
pub use track::RunTrack;
