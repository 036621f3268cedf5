//! A calibration problem: a scene whose values at some paths are unknown, a target trajectory of
//! one of its robots, and the objective that compares them. A point (one value per path) is
//! evaluated by running the scene with those values, as `nekton run --set` would.

use super::cycles::CycleTarget;
use super::objective::{Evaluation, Frame, Objective};
use super::target::Target;
use super::track::RunTrack;
use crate::{RunControl, RunOutcome, Simulation};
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

/// What a run is held to: a trajectory, or a table of per-cycle metrics.
#[derive(Clone, Debug, PartialEq)]
pub enum Goal {
    /// The root's trajectory, compared by the objective.
    Trajectory {
        /// The measured trajectory.
        target: Target,
        /// How a run is compared with it.
        objective: Objective,
    },
    /// Per-cycle metrics: each named metric's normalised RMS over the table's cycles, weighted.
    Cycles {
        /// The table.
        target: CycleTarget,
        /// Each metric's name and weight.
        terms: Vec<(String, f64)>,
    },
}

impl Goal {
    /// Each term's name and unit, in order.
    #[must_use]
    pub fn terms(&self) -> Vec<(String, f64, &'static str)> {
        match self {
            Goal::Trajectory { objective, .. } => {
                objective.terms.iter().map(|(t, w)| (t.to_string(), *w, t.unit())).collect()
            }
            Goal::Cycles { terms, .. } => terms.iter().map(|(n, w)| (n.clone(), *w, "of its scale")).collect(),
        }
    }

    /// The target's file.
    #[must_use]
    pub fn target_path(&self) -> &str {
        match self {
            Goal::Trajectory { target, .. } => &target.path,
            Goal::Cycles { target, .. } => &target.path,
        }
    }

    /// The run's error against the goal.
    ///
    /// # Errors
    /// Why the run cannot be compared (its times or its cycles miss the target's).
    pub fn evaluate(&self, track: &RunTrack) -> Result<Evaluation, String> {
        match self {
            Goal::Trajectory { target, objective } => objective.evaluate(target, track).map_err(|e| e.to_string()),
            Goal::Cycles { target, terms } => {
                let names: Vec<String> = terms.iter().map(|(n, _)| n.clone()).collect();
                let errors = target.errors(&names, &track.cycles)?;
                let total = terms.iter().zip(&errors).map(|((_, w), e)| w * e).sum();
                Ok(Evaluation { total, terms: errors, offset: 0.0, frame: Frame::default() })
            }
        }
    }
}

/// What the objective is evaluated from.
pub struct Calibration<'a> {
    /// The scene as written.
    pub source: SceneSource,
    /// Its morphologies.
    pub registry: &'a Registry,
    /// The paths of the fitted values.
    pub paths: Vec<String>,
    /// The robot the target follows.
    pub robot: String,
    /// What a run is held to.
    pub goal: Goal,
}

impl Calibration<'_> {
    /// The scene with `x` at the paths.
    ///
    /// # Errors
    /// The loader's located error (a value the field does not accept).
    pub fn scene(&self, x: &[f64]) -> Result<LoadedScene, SceneError> {
        load_source_with(&self.source, self.registry, &assignments(&self.paths, x))
    }

    /// How long a run must be: to cover a trajectory target with any allowed time offset (the
    /// scene's duration at most); the whole scene for per-cycle metrics.
    fn needed(&self, scene: &LoadedScene) -> f64 {
        match &self.goal {
            Goal::Trajectory { target, objective } => {
                let last = target.times[target.times.len() - 1];
                let most = objective.alignment.time.unwrap_or(0.0);
                (last + most + 2.0 * scene.settings.dt).min(scene.duration)
            }
            Goal::Cycles { .. } => scene.duration,
        }
    }

    /// The robot's track of a run at `x`, as long as the goal needs.
    ///
    /// # Errors
    /// Why the point cannot be run: its scene does not load or build, or it diverges.
    pub fn track(&self, x: &[f64]) -> Result<RunTrack, String> {
        let mut sim = Simulation::new(self.scene(x).map_err(|e| e.to_string())?).map_err(|e| e.to_string())?;
        let mut track = RunTrack::new(&self.robot);
        let needed = self.needed(sim.scene());
        let outcome = sim.run(needed, 1, &mut [&mut track], RunControl::default()).map_err(|e| e.to_string())?;
        match outcome {
            RunOutcome::Diverged(_, divergence) => Err(divergence.to_string()),
            RunOutcome::Done(_) | RunOutcome::Interrupted(_) => Ok(track),
        }
    }

    /// The objective at `x`, and the run's track.
    ///
    /// # Errors
    /// Why the point cannot be run or compared.
    pub fn evaluate(&self, x: &[f64]) -> Result<(Evaluation, RunTrack), String> {
        let track = self.track(x)?;
        let evaluation = self.goal.evaluate(&track)?;
        Ok((evaluation, track))
    }
}
