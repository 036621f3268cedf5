//! A towing rig (`mount: Towed`): the robot's root rides a carriage, a planar joint to the world
//! whose three coordinates (surge `x` along the initial heading, sway `y` along the lateral axis,
//! yaw `psi` about the up axis, all from the root's rest pose) are driven by stiff implicit
//! servos, while the robot's own joints are free to be driven by its servos. This is the
//! free-swimming path (rapier's multibody with the implicit added mass) with the root's motion
//! imposed, as a towing tank imposes it; the force the carriage applies is the tow force.
//!
//! The carriage follows `x* = U t`; with a body wave `h(xi, t)` (docs/physics.md section 4) it
//! also sways and yaws the root as the wave moves the root's place `xi_0` behind the nose,
//! `y* = h(xi_0, t)` and `psi* = atan(-dh/dxi (xi_0, t))`, and every joint's servo follows the
//! wave's turn between its two links, `q* = s (psi(xi_child, t) - psi(xi_parent, t))`, `s` the
//! sign of the joint axis along the up axis; without a wave, sway and yaw are held at zero.
//!
//! The carriage's gains: natural frequency `w_n = 0.2 / dt` and critical damping on each
//! coordinate's rest inertia `M` (mass and added mass of the whole robot; for yaw, about the
//! root's centre): `K = M w_n^2`, `D = 2 M w_n`. A PD servo with the target rate fed forward
//! lags a target of angular frequency `w` by about `(w / w_n)^2` of its amplitude (the inertial
//! force has to come from the spring): 0.1 % for a 2 Hz wave at dt = 0.5 ms. The step resolves
//! `w_n` (`w_n dt = 0.2`), so the carriage is as stiff as the step allows without the implicit
//! integration damping its motion.

use crate::components::{JointTarget, Robot};
use crate::water::SimClock;
use bevy_ecs::prelude::{Component, Query, Res};
use glam::{DQuat, DVec3};
use nekton_gait::BodyWave;

/// `w_n dt` of the carriage's servos.
pub const CARRIAGE_STIFFNESS_PER_STEP: f64 = 0.2;

/// The rig of a towed robot: on the robot's entity.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Towing {
    /// Tow speed `U`, m/s, along the initial heading.
    pub speed: f64,
    /// The wave the rig imposes, if any.
    pub wave: Option<BodyWave>,
    /// The root's centre's rest distance behind the nose, m.
    pub root_xi: f64,
}

/// One coordinate of the carriage: stiffness `K` (N/m or N m/rad) and damping `D` (N s/m or
/// N m s/rad).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CarriageGains {
    /// Stiffness.
    pub stiffness: f64,
    /// Damping.
    pub damping: f64,
}

impl CarriageGains {
    /// Critically damped at `w_n` on the inertia `inertia`.
    #[must_use]
    pub fn critical(inertia: f64, natural_frequency: f64) -> Self {
        Self { stiffness: inertia * natural_frequency * natural_frequency, damping: 2.0 * inertia * natural_frequency }
    }
}

/// The carriage of a towed robot: on its root link's entity. Coordinates in order surge, sway,
/// yaw.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Carriage {
    /// The frame of the rig: the root's rest orientation (heading its x axis, lateral y, up z).
    pub frame: DQuat,
    /// Gains per coordinate.
    pub gains: [CarriageGains; 3],
    /// Target coordinates for the end of this step (m, m, rad).
    pub target: [f64; 3],
    /// Target rates (m/s, m/s, rad/s).
    pub target_rate: [f64; 3],
    /// The generalised force the carriage applied over the last step: surge and sway force (N)
    /// and yaw moment (N m), in the rig's frame.
    pub applied: [f64; 3],
    /// The coordinates at the start of the step (m, m, rad), from which its spring is integrated.
    pub start: [f64; 3],
}

impl Carriage {
    /// The surge force the carriage applied over the last step, N: positive when it pulls the
    /// robot forward (the robot's drag exceeds its thrust), negative when it holds it back.
    #[must_use]
    pub fn tow_force(&self) -> f64 {
        self.applied[0]
    }

    /// The applied force and moment as a world-frame wrench on the root.
    #[must_use]
    pub fn applied_wrench(&self) -> (DVec3, DVec3) {
        self.wrench_of(self.applied)
    }

    /// A generalised force of the carriage (surge, sway, yaw moment) as a world-frame wrench on
    /// the root.
    #[must_use]
    pub fn wrench_of(&self, generalised: [f64; 3]) -> (DVec3, DVec3) {
        let [x, y, yaw] = generalised;
        (self.frame * DVec3::new(x, y, 0.0), self.frame * DVec3::new(0.0, 0.0, yaw))
    }
}

/// A joint that the rig's wave drives: the rest places of its two links behind the nose, and the
/// sign of its axis along the up axis. On the joint's entity.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct WaveJoint {
    /// The parent link's centre, m behind the nose.
    pub parent_xi: f64,
    /// The child link's centre, m behind the nose.
    pub child_xi: f64,
    /// +1 for an axis along up, -1 against it.
    pub sign: f64,
}

impl Towing {
    /// The carriage's target coordinates and rates at time `t`.
    #[must_use]
    pub fn carriage_target(&self, t: f64) -> ([f64; 3], [f64; 3]) {
        let (u, surge) = (self.speed, self.speed * t);
        match self.wave {
            None => ([surge, 0.0, 0.0], [u, 0.0, 0.0]),
            Some(wave) => {
                let w = wave.at(self.root_xi, t);
                ([surge, w.h, w.tangent_angle()], [u, w.h_t, w.tangent_rate()])
            }
        }
    }

    /// The angle and rate the wave asks of `joint` at time `t` (0 without a wave).
    #[must_use]
    pub fn joint_target(&self, joint: &WaveJoint, t: f64) -> (f64, f64) {
        let Some(wave) = self.wave else { return (0.0, 0.0) };
        let (child, parent) = (wave.at(joint.child_xi, t), wave.at(joint.parent_xi, t));
        (
            joint.sign * (child.tangent_angle() - parent.tangent_angle()),
            joint.sign * (child.tangent_rate() - parent.tangent_rate()),
        )
    }
}

/// Control: every towed robot's carriage targets, and its wave joints' targets, for the end of
/// this step, `t + dt` (where the implicit servos evaluate their springs).
pub fn drive_towing(
    clock: Res<SimClock>,
    robots: Query<(&Robot, &Towing)>,
    mut carriages: Query<&mut Carriage>,
    mut joints: Query<(&WaveJoint, &mut JointTarget)>,
) {
    let t = clock.time() + clock.dt;
    for (robot, towing) in &robots {
        if let Ok(mut carriage) = carriages.get_mut(robot.root) {
            (carriage.target, carriage.target_rate) = towing.carriage_target(t);
        }
        for &entity in &robot.joints {
            if let Ok((joint, mut target)) = joints.get_mut(entity) {
                (target.angle, target.rate) = towing.joint_target(joint, t);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_targets_follow_the_wave_at_the_root_and_between_links() {
        // A9's wave, H = 0.01 m, lambda = 0.3 m, f = 2 Hz, U = 0.3 m/s; the root at xi = 0.05 m,
        // t = 0.1 s: phase k xi - w t = 20.944 * 0.05 - 12.566 * 0.1 = -0.20944 rad, so
        // h = 0.01 sin(-0.20944) = -2.0791e-3 m, h_t = -0.01 * 12.566 cos(-0.20944) = -0.12292 m/s,
        // h_x = 0.01 * 20.944 cos(-0.20944) = 0.20487, psi = atan(-0.20487) = -0.20207 rad.
        let wave = BodyWave { amplitude: 0.01, c1: 0.0, c2: 0.0, wavelength: 0.3, frequency: 2.0 };
        let towing = Towing { speed: 0.3, wave: Some(wave), root_xi: 0.05 };
        let (q, qd) = towing.carriage_target(0.1);
        assert!((q[0] - 0.03).abs() < 1e-12 && (qd[0] - 0.3).abs() < 1e-12);
        assert!((q[1] + 2.0791e-3).abs() < 1e-6, "{q:?}");
        assert!((qd[1] + 0.12292).abs() < 1e-5, "{qd:?}");
        assert!((q[2] + 0.20207).abs() < 1e-5, "{q:?}");
        // A joint whose two links' tangents are taken at the same place turns by nothing; one with
        // its axis against the up axis turns the other way.
        let joint = WaveJoint { parent_xi: 0.05, child_xi: 0.0575, sign: 1.0 };
        let flipped = WaveJoint { sign: -1.0, ..joint };
        assert_eq!(towing.joint_target(&WaveJoint { child_xi: 0.05, ..joint }, 0.1), (0.0, 0.0));
        let (a, b) = (towing.joint_target(&joint, 0.1), towing.joint_target(&flipped, 0.1));
        assert!(a.0.abs() > 1e-3 && a.0 == -b.0 && a.1 == -b.1, "{a:?} {b:?}");
        let held = Towing { wave: None, ..towing };
        assert_eq!(held.carriage_target(0.1), ([0.3 * 0.1, 0.0, 0.0], [0.3, 0.0, 0.0]));
    }
}
