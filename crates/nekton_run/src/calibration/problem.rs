//! A calibration problem: a scene whose values at some paths are unknown, a target trajectory of
//! one of its robots, and the objective that compares them. A point (one value per path) is
//! evaluated by running the scene with those values, as `nekton run --set` would.

use super::objective::{Evaluation, Objective};
use super::target::Target;
use super::track::Track;
use crate::{RunControl, RunOutcome, run_scene};
use nekton_scene::{Assignment, LoadedScene, Registry, SceneError, SceneSource, load_source_with};

/// A value as RON text that reads back as the same `f64`, bit for bit.
#[must_use]
pub fn ron_number(value: f64) -> String {
    format!("{value:?}")
}

/// The assignments that put `x` at `paths`.
#[must_use]
pub fn assignments(paths: &[String], x: &[f64]) -> Vec<Assignment> {
    paths.iter().zip(x).map(|(path, &v)| Assignment { path: path.clone(), value: ron_number(v) }).collect()
}

/// What the objective is evaluated from.
pub struct Problem<'a> {
    /// The scene as written.
    pub source: SceneSource,
    /// Its morphologies.
    pub registry: &'a Registry,
    /// The paths of the fitted values.
    pub paths: Vec<String>,
    /// The robot the target follows.
    pub robot: String,
    /// The target.
    pub target: Target,
    /// The objective.
    pub objective: Objective,
}

impl Problem<'_> {
    /// The scene with `x` at the paths.
    ///
    /// # Errors
    /// The loader's located error (a value the field does not accept).
    pub fn scene(&self, x: &[f64]) -> Result<LoadedScene, SceneError> {
        load_source_with(&self.source, self.registry, &assignments(&self.paths, x))
    }

    /// How long a run must be to cover the target with any allowed time offset, s (the scene's
    /// duration at most).
    fn needed(&self, scene: &LoadedScene) -> f64 {
        let last = self.target.times[self.target.times.len() - 1];
        let most = self.objective.alignment.time.unwrap_or(0.0);
        (last + most + 2.0 * scene.settings.dt).min(scene.duration)
    }

    /// The robot's track of a run at `x`, as long as the target needs.
    ///
    /// # Errors
    /// Why the point cannot be run: its scene does not load or build, or it diverges.
    pub fn track(&self, x: &[f64]) -> Result<Track, String> {
        let scene = self.scene(x).map_err(|e| e.to_string())?;
        let mut engine = scene.build_engine().map_err(|e| e.to_string())?;
        let mut track = Track::new(&self.robot);
        let outcome = run_scene(&mut engine, self.needed(&scene), 1, &mut [&mut track], RunControl::default())
            .map_err(|e| e.to_string())?;
        match outcome {
            RunOutcome::Diverged(_, divergence) => Err(divergence.to_string()),
            RunOutcome::Done(_) | RunOutcome::Interrupted(_) => Ok(track),
        }
    }

    /// The objective at `x`.
    ///
    /// # Errors
    /// Why the point cannot be run or compared.
    pub fn evaluate(&self, x: &[f64]) -> Result<(Evaluation, Track), String> {
        let track = self.track(x)?;
        let evaluation = self.objective.evaluate(&self.target, &track).map_err(|e| e.to_string())?;
        Ok((evaluation, track))
    }
}
