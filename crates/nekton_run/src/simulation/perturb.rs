//! A seeded perturbation of the robots' starting state, for a reset that does not start every
//! episode of a learning run from the same state (Gymnasium's `reset_noise_scale`).

use super::SimulationError;
use glam::{DQuat, DVec3};
use nekton_core::{JointKind, Mount, RobotSpec, rules};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// How far a reset moves each free or planar robot from the state the scene gives: every
/// component drawn uniformly from `-scale` to `scale`. A free robot moves on all three axes,
/// turns about all three (a small rotation vector of those components) and starts with that much
/// more velocity; a planar robot moves in its plane, turns about its vertical and starts sliding
/// along its plane's two axes and turning (`turn_rate`). Every revolute joint of either starts
/// bent by `joint_angle` (kept inside its range) and turning at `joint_rate`. A robot on a
/// fixed mount, a hinge, a carriage or a prescribed motion starts where the scene puts it. With
/// every scale but the first three at 0 the draws are those of the first three alone.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Perturbation {
    /// Position, m (at most 10).
    pub position: f64,
    /// Orientation, rad (at most a quarter turn).
    pub angle: f64,
    /// Velocity, m/s (at most the engine's speed bound, 100).
    pub velocity: f64,
    /// Each revolute joint's angle, rad (at most a quarter turn).
    pub joint_angle: f64,
    /// Each revolute joint's rate, rad/s (at most the engine's joint speed bound).
    pub joint_rate: f64,
    /// A planar robot's rate of turn about its vertical, rad/s (at most the joint speed bound).
    pub turn_rate: f64,
}

impl Perturbation {
    /// Every scale finite, not negative and within its bound.
    pub(super) fn check(&self) -> Result<(), SimulationError> {
        let quarter = std::f64::consts::FRAC_PI_2;
        for (what, value, max, unit) in [
            ("position", self.position, 10.0, "m"),
            ("angle", self.angle, quarter, "rad"),
            ("velocity", self.velocity, rules::MAX_SPEED, "m/s"),
            ("joint angle", self.joint_angle, quarter, "rad"),
            ("joint rate", self.joint_rate, rules::MAX_JOINT_SPEED, "rad/s"),
            ("turn rate", self.turn_rate, rules::MAX_JOINT_SPEED, "rad/s"),
        ] {
            rules::bounded_non_negative(value, max, unit)
                .map_err(|problem| SimulationError::Value { what: format!("perturbation {what}"), problem })?;
        }
        Ok(())
    }

    /// Moves every free or planar robot's starting state, the draws made in scene order from one
    /// generator seeded with `seed` (ChaCha8): per robot its position, turn and velocity (three
    /// each), then each revolute joint's angle and rate, then a planar robot's turn rate.
    pub(super) fn apply(&self, seed: u64, robots: &mut [RobotSpec]) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut draw = |scale: f64| if scale > 0.0 { rng.gen_range(-scale..=scale) } else { 0.0 };
        for robot in robots {
            let (planar, free) = (matches!(robot.mount, Mount::Planar), matches!(robot.mount, Mount::Free));
            if !(planar || free) {
                continue;
            }
            let mut vector = |scale: f64| {
                let v = DVec3::new(draw(scale), draw(scale), draw(scale));
                if planar { DVec3::new(v.x, v.y, 0.0) } else { v }
            };
            let (position, turn, velocity) = (vector(self.position), vector(self.angle), vector(self.velocity));
            robot.position += position;
            let turn = if planar { DVec3::new(0.0, 0.0, turn.x) } else { turn };
            robot.rotation = (DQuat::from_scaled_axis(turn) * robot.rotation).normalize();
            if free {
                robot.velocity += velocity;
            }
            for joint in &robot.joints {
                if !matches!(joint.kind, JointKind::Revolute { .. }) {
                    continue;
                }
                let (angle, rate) = (draw(self.joint_angle), draw(self.joint_rate));
                let angle = joint.range.map_or(angle, |[lower, upper]| angle.clamp(lower, upper));
                if angle != 0.0 || rate != 0.0 {
                    robot.start.joints.push((joint.name.clone(), angle, rate));
                }
            }
            if planar {
                robot.start.planar += DVec3::new(velocity.x, velocity.y, draw(self.turn_rate));
            }
        }
    }
}
