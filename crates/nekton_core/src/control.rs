//! Systems of the Control set (gaits set joint targets) and the start of Actuate (wrenches are
//! cleared); the servos themselves are the bridge's (`bridge/servo.rs`).

use crate::components::{JointServo, JointTarget, Robot};
use crate::forces::LinkWrench;
use crate::water::SimClock;
use bevy_ecs::prelude::{Component, Entity, Query, Res};
use nekton_gait::{BodyWave, Fitting, JointCommand, PhaseLagWave, RowingStroke, Serpenoid, fit};

/// A gait that drives a robot's servoed joints.
#[derive(Clone, Debug, PartialEq)]
pub enum Gait {
    /// Phase-lag undulation over the servoed joints, head to tail.
    PhaseLag(PhaseLagWave),
    /// The serpenoid curve over the servoed joints, head to tail.
    Serpenoid(Serpenoid),
    /// A rowing stroke on every servoed joint; with `mirror`, every second joint (the right fin
    /// of a pair) turns the other way.
    Rowing {
        /// The stroke.
        stroke: RowingStroke,
        /// Alternate the sign on every second joint.
        mirror: bool,
    },
    /// Lighthill's body wave fitted by rigid links at every instant, from the first joint
    /// backward (the head is not driven).
    BodyWave {
        /// The wave, `xi` from the first joint.
        wave: BodyWave,
        /// Curve or rigid-body fitting.
        fitting: Fitting,
        /// Lengths of the links behind the first joint, from joint to joint and to the tail tip, m
        /// (filled by the spawner from the rest layout when empty).
        lengths: Vec<f64>,
        /// Smooth start, s.
        ramp: f64,
    },
}

impl Gait {
    /// The gait's period, s, if it is periodic.
    #[must_use]
    pub fn period(&self) -> Option<f64> {
        match self {
            Gait::PhaseLag(wave) => Some(1.0 / wave.frequency),
            Gait::Serpenoid(curve) => Some(1.0 / curve.frequency),
            Gait::BodyWave { wave, .. } => Some(1.0 / wave.frequency),
            Gait::Rowing { stroke, .. } => Some(1.0 / stroke.frequency),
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
        let fitted = match &gait.0 {
            Gait::BodyWave { wave, fitting, lengths, ramp } => Some(fitted_commands(wave, *fitting, lengths, *ramp, t)),
            _ => None,
        };
        for (i, entity) in driven.into_iter().enumerate() {
            let Ok(mut target) = targets.get_mut(entity) else { continue };
            let command = match (&gait.0, &fitted) {
                (Gait::PhaseLag(wave), _) => wave.command(i + 1, n, t),
                (Gait::Serpenoid(curve), _) => curve.command(i + 1, n, t),
                (Gait::BodyWave { .. }, Some(commands)) => commands.get(i).copied().unwrap_or_default(),
                (Gait::BodyWave { .. }, None) => JointCommand::default(),
                (Gait::Rowing { stroke, mirror }, _) => {
                    let c = stroke.command(t);
                    if *mirror && i % 2 == 1 { JointCommand { angle: -c.angle, rate: -c.rate } } else { c }
                }
            };
            target.angle = command.angle;
            target.rate = command.rate;
        }
    }
}

/// The fitted joint angles at `t` and their rates (a central difference over a thousandth of
/// the period), times the smooth start.
fn fitted_commands(wave: &BodyWave, fitting: Fitting, lengths: &[f64], ramp: f64, t: f64) -> Vec<JointCommand> {
    let h = 1e-3 / wave.frequency;
    let (now, before, after) =
        (fit(wave, lengths, fitting, t), fit(wave, lengths, fitting, t - h), fit(wave, lengths, fitting, t + h));
    let (s, ds) = nekton_gait::ramp::smoothstep(t, ramp);
    now.angles
        .iter()
        .zip(before.angles.iter().zip(&after.angles))
        .map(|(&a, (&b, &c))| JointCommand { angle: s * a, rate: s * (c - b) / (2.0 * h) + ds * a })
        .collect()
}

/// Actuate, first: every link's wrench accumulator starts the step empty.
pub fn clear_wrenches(mut wrenches: Query<&mut LinkWrench>) {
    for mut wrench in &mut wrenches {
        *wrench = LinkWrench::default();
    }
}
