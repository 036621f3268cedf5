//! Systems of the Control set (gaits set joint targets) and the start of Actuate (wrenches are
//! cleared); the servos themselves are the bridge's (`bridge/servo.rs`).

use crate::components::{JointServo, JointTarget, Robot};
use crate::forces::LinkWrench;
use crate::water::SimClock;
use bevy_ecs::prelude::{Component, Entity, Query, Res};
use nekton_gait::{PhaseLagWave, Serpenoid};

/// A gait that drives a robot's servoed joints.
#[derive(Clone, Debug, PartialEq)]
pub enum Gait {
    /// Phase-lag undulation over the servoed joints, head to tail.
    PhaseLag(PhaseLagWave),
    /// The serpenoid curve over the servoed joints, head to tail.
    Serpenoid(Serpenoid),
}

impl Gait {
    /// The gait's period, s, if it is periodic.
    #[must_use]
    pub fn period(&self) -> Option<f64> {
        match self {
            Gait::PhaseLag(wave) => Some(1.0 / wave.frequency),
            Gait::Serpenoid(curve) => Some(1.0 / curve.frequency),
        }
    }
}

/// The gait of a robot: on the robot's entity.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct RobotGait(pub Gait);

/// Control: every robot's gait writes the targets of its servoed joints (numbered from the head in
/// the robot's joint order) for the end of this step, `t + dt`, where the implicit servo
/// evaluates its spring and damping.
pub fn drive_gaits(
    clock: Res<SimClock>,
    robots: Query<(&Robot, &RobotGait)>,
    mut targets: Query<&mut JointTarget, bevy_ecs::query::With<JointServo>>,
) {
    let t = clock.time() + clock.dt;
    for (robot, gait) in &robots {
        let driven: Vec<Entity> = robot.joints.iter().copied().filter(|e| targets.contains(*e)).collect();
        let n = driven.len();
        for (i, entity) in driven.into_iter().enumerate() {
            let Ok(mut target) = targets.get_mut(entity) else { continue };
            let command = match &gait.0 {
                Gait::PhaseLag(wave) => wave.command(i + 1, n, t),
                Gait::Serpenoid(curve) => curve.command(i + 1, n, t),
            };
            target.angle = command.angle;
            target.rate = command.rate;
        }
    }
}

/// Actuate, first: every link's wrench accumulator starts the step empty.
pub fn clear_wrenches(mut wrenches: Query<&mut LinkWrench>) {
    for mut wrench in &mut wrenches {
        *wrench = LinkWrench::default();
    }
}
