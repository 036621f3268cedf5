//! A run's trajectory of one robot's root, sampled at every step, and its values at any time
//! within the run.

use super::target::{Column, angles};
use crate::recorder::{RecordError, Recorder, RunEvent};
use nekton_core::attitude::ContinuousAngles;
use nekton_core::{CycleRecord, Engine};

/// A robot root's trajectory: its [`Column`]s at every sampled step.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunTrack {
    /// The robot.
    pub robot: String,
    /// Sample times, s.
    pub times: Vec<f64>,
    /// Each column's values, in [`Column::ALL`]'s order (the angles continuous along the run:
    /// [`ContinuousAngles`]).
    pub values: [Vec<f64>; 6],
    /// The robot's whole gait cycles, once the run ends.
    pub cycles: Vec<CycleRecord>,
    /// The angles so far, for the next sample's continuity.
    attitude: ContinuousAngles,
}

impl RunTrack {
    /// An empty track of `robot`.
    #[must_use]
    pub fn new(robot: &str) -> Self {
        Self { robot: robot.to_owned(), ..Self::default() }
    }

    /// The value of `column` at `t` (linear between samples), `None` outside the samples.
    #[must_use]
    pub fn at(&self, column: Column, t: f64) -> Option<f64> {
        let (first, last) = (*self.times.first()?, *self.times.last()?);
        if !(first..=last).contains(&t) {
            return None;
        }
        let values = &self.values[column as usize];
        let i = self.times.partition_point(|&s| s <= t).clamp(1, self.times.len().max(2) - 1);
        if self.times.len() == 1 {
            return values.first().copied();
        }
        let (t0, t1) = (self.times[i - 1], self.times[i]);
        let s = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
        Some(values[i - 1] + s * (values[i] - values[i - 1]))
    }

    /// The first and last sample times, s.
    #[must_use]
    pub fn span(&self) -> Option<(f64, f64)> {
        Some((*self.times.first()?, *self.times.last()?))
    }
}

impl Recorder for RunTrack {
    fn sample(&mut self, engine: &Engine) -> Result<(), RecordError> {
        let Some(root) = engine.root_state(&self.robot) else { return Ok(()) };
        let p = root.position.as_dvec3();
        let [roll, pitch, yaw] = self.attitude.next(angles(root.rotation.as_dquat().normalize()));
        self.times.push(engine.time());
        for (values, v) in self.values.iter_mut().zip([p.x, p.y, p.z, roll, pitch, yaw]) {
            values.push(v);
        }
        Ok(())
    }

    fn event(&mut self, _engine: &Engine, _event: &RunEvent) -> Result<(), RecordError> {
        Ok(())
    }

    fn finish(&mut self, engine: &Engine) -> Result<(), RecordError> {
        self.cycles =
            engine.cycles().into_iter().find(|(name, _)| *name == self.robot).map(|(_, c)| c).unwrap_or_default();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_track_interpolates_between_samples_and_not_beyond() {
        let mut track = RunTrack::new("r");
        track.times = vec![0.0, 1.0, 2.0];
        track.values[0] = vec![0.0, 2.0, 6.0];
        assert_eq!(track.at(Column::X, 0.5), Some(1.0));
        assert_eq!(track.at(Column::X, 1.5), Some(4.0));
        assert_eq!(track.at(Column::X, 2.0), Some(6.0));
        assert_eq!(track.at(Column::X, 0.0), Some(0.0));
        assert_eq!(track.at(Column::X, 2.1), None);
        assert_eq!(track.at(Column::X, -0.1), None);
    }
}
