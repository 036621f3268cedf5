//! Metrics of a run (Measure set).

use crate::components::{LinkState, Robot};
use crate::water::SimClock;
use bevy_ecs::prelude::{Component, Query, Res};
use glam::DVec3;

/// Running metrics of a robot: on the robot's entity, updated every step.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct RobotMetrics {
    /// Root position at the start, m.
    pub start: DVec3,
    /// Forward: the root's initial x axis projected on the horizontal plane (unit), or the
    /// initial x axis itself if it points straight up or down.
    pub heading: DVec3,
    /// Root position now, m.
    pub position: DVec3,
    /// Length of the path the root travelled, m.
    pub path_length: f64,
    /// Highest root speed seen, m/s.
    pub max_speed: f64,
}

impl RobotMetrics {
    /// Metrics of a robot starting at `start` facing `forward`.
    #[must_use]
    pub fn start(start: DVec3, forward: DVec3) -> Self {
        let horizontal = DVec3::new(forward.x, forward.y, 0.0);
        let heading = if horizontal.length() > 1e-9 { horizontal.normalize() } else { forward.normalize() };
        Self { start, heading, position: start, path_length: 0.0, max_speed: 0.0 }
    }
}

/// A robot's summary after a run.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotSummary {
    /// Robot name.
    pub name: String,
    /// Morphology.
    pub morphology: String,
    /// Net displacement of the root projected on the initial heading, m.
    pub distance: f64,
    /// `distance / time`, m/s.
    pub mean_speed: f64,
    /// Mean speed over the rest body length, 1/s.
    pub body_lengths_per_second: f64,
    /// Length of the root's path, m.
    pub path_length: f64,
    /// Highest root speed, m/s.
    pub max_speed: f64,
    /// Rest body length, m.
    pub body_length: f64,
}

impl RobotMetrics {
    /// The summary after `time` seconds.
    #[must_use]
    pub fn summary(&self, robot: &Robot, time: f64) -> RobotSummary {
        let distance = (self.position - self.start).dot(self.heading);
        let mean_speed = if time > 0.0 { distance / time } else { 0.0 };
        RobotSummary {
            name: robot.name.clone(),
            morphology: robot.morphology.clone(),
            distance,
            mean_speed,
            body_lengths_per_second: mean_speed / robot.body_length,
            path_length: self.path_length,
            max_speed: self.max_speed,
            body_length: robot.body_length,
        }
    }
}

/// Measure: the root's position, path and top speed.
pub fn accumulate_metrics(
    _clock: Res<SimClock>,
    mut robots: Query<(&Robot, &mut RobotMetrics)>,
    links: Query<&LinkState>,
) {
    for (robot, mut metrics) in &mut robots {
        let Ok(root) = links.get(robot.root) else { continue };
        let position = root.position_f64();
        metrics.path_length += (position - metrics.position).length();
        metrics.position = position;
        metrics.max_speed = metrics.max_speed.max(root.linear_velocity.as_dvec3().length());
    }
}
