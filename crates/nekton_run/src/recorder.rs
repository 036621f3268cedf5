//! What a run hands its recorders.

use nekton_core::{Divergence, Engine};
use thiserror::Error;

/// Something that happened to a run besides its steps.
#[derive(Clone, Debug, PartialEq)]
pub enum RunEvent {
    /// The run diverged after the step just sampled.
    Diverged(Divergence),
    /// The run was asked to stop after the step just sampled.
    Interrupted,
}

/// A recorder could not keep what it was given.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum RecordError {
    /// A file or folder could not be created or written.
    #[error("{what} {path}: {source}")]
    Io {
        /// What was being done (`cannot create`, `cannot write`).
        what: &'static str,
        /// The file or folder.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// A folder or file could not be made where it was asked for.
    #[error(transparent)]
    Output(#[from] crate::OutputError),
    /// The recorder's own failure (a viewer that went away, a full disk reported late).
    #[error("{0}")]
    Other(Box<dyn std::error::Error + Send + Sync>),
}

/// Keeps a run: the engine at every sampled step, what happened to it, and its end.
///
/// [`run_scene`](crate::run_scene) calls [`Recorder::sample`] at step 0 and at every sampled step
/// after it, then, if the run ends early, once more at the last step (sampled or not) followed by
/// [`Recorder::event`]; [`Recorder::finish`] at the end in every case.
pub trait Recorder {
    /// The engine's state after its current step.
    ///
    /// # Errors
    /// The recorder could not keep it: the run stops.
    fn sample(&mut self, engine: &Engine) -> Result<(), RecordError>;

    /// An event at the current (last) step.
    ///
    /// # Errors
    /// The recorder could not keep it.
    fn event(&mut self, engine: &Engine, event: &RunEvent) -> Result<(), RecordError> {
        let _ = (engine, event);
        Ok(())
    }

    /// The run is over: write what is pending.
    ///
    /// # Errors
    /// The recorder could not write it.
    fn finish(&mut self, engine: &Engine) -> Result<(), RecordError> {
        let _ = engine;
        Ok(())
    }
}
