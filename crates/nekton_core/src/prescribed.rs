//! Prescribed motion: a body towed at constant speed while a travelling wave bends it, every link
//! following the wave exactly (rapier moves them as kinematic bodies). For measuring forces on a
//! known motion, as Lighthill's towed-body thrust (docs/validation.md A9).
//!
//! A link whose centre sits `xi` behind the nose at rest is placed at
//! `p = p_0 + e (U t - xi) + l h(xi, t)` (`e` the heading, `l` the lateral axis, `h` the wave) and
//! turned about the robot's up axis by `psi = atan(-dh/dxi)`, so that its x axis stays tangent to
//! the wave, pointing head-ward. Velocities and accelerations are the exact time derivatives.

use crate::components::{Link, LinkState};
use crate::water::SimClock;
use bevy_ecs::prelude::{Component, Query, Res};
use glam::{DQuat, DVec3};
use nekton_gait::BodyWave;

/// The motion of a prescribed robot: on the robot's entity.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct PrescribedMotion {
    /// Tow speed `U`, m/s, along the initial heading.
    pub speed: f64,
    /// The body wave.
    pub wave: BodyWave,
    /// Where the nose's line starts: the nose at t = 0 at rest, m.
    pub nose: DVec3,
    /// The robot's initial orientation (heading its x axis, lateral its y, up its z).
    pub rotation: DQuat,
}

/// A link moved by its robot's prescribed motion: its centre's rest distance behind the nose.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct PrescribedLink {
    /// Distance of the link's centre behind the nose at rest, m.
    pub xi: f64,
}

/// The pose and its derivatives of one link at time `t`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrescribedState {
    /// Position, m.
    pub position: DVec3,
    /// Orientation.
    pub rotation: DQuat,
    /// Velocity, m/s.
    pub linear_velocity: DVec3,
    /// Angular velocity, rad/s.
    pub angular_velocity: DVec3,
    /// Acceleration, m/s^2.
    pub linear_acceleration: DVec3,
    /// Angular acceleration, rad/s^2.
    pub angular_acceleration: DVec3,
}

impl PrescribedMotion {
    /// The state of the link at `xi` behind the nose, at time `t`.
    #[must_use]
    pub fn state(&self, xi: f64, t: f64) -> PrescribedState {
        let (heading, lateral, up) = (self.rotation * DVec3::X, self.rotation * DVec3::Y, self.rotation * DVec3::Z);
        let w = self.wave.at(xi, t);
        let (psi, psi_rate, psi_acceleration) = (w.tangent_angle(), w.tangent_rate(), w.tangent_acceleration());
        PrescribedState {
            position: self.nose + heading * (self.speed * t - xi) + lateral * w.h,
            rotation: DQuat::from_axis_angle(up, psi) * self.rotation,
            linear_velocity: heading * self.speed + lateral * w.h_t,
            angular_velocity: up * psi_rate,
            linear_acceleration: lateral * w.h_tt,
            angular_acceleration: up * psi_acceleration,
        }
    }
}

/// Sync: a prescribed link's state is its exact motion at the end of the step (rapier's kinematic
/// velocities are finite differences).
pub fn write_back_prescribed(
    clock: Res<SimClock>,
    robots: Query<&PrescribedMotion>,
    mut links: Query<(&Link, &PrescribedLink, &mut LinkState)>,
) {
    let t = clock.time();
    for (link, prescribed, mut state) in &mut links {
        let Ok(motion) = robots.get(link.robot) else { continue };
        *state = motion.state(prescribed.xi, t).into();
    }
}

impl From<PrescribedState> for LinkState {
    fn from(s: PrescribedState) -> Self {
        Self {
            position: s.position.as_vec3(),
            rotation: s.rotation.as_quat(),
            linear_velocity: s.linear_velocity.as_vec3(),
            angular_velocity: s.angular_velocity.as_vec3(),
            linear_acceleration: s.linear_acceleration.as_vec3(),
            angular_acceleration: s.angular_acceleration.as_vec3(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn velocities_are_the_derivatives_of_the_pose() {
        let motion = PrescribedMotion {
            speed: 0.3,
            wave: BodyWave { amplitude: 0.01, c1: 0.02, c2: 0.1, wavelength: 0.3, frequency: 2.0 },
            nose: DVec3::new(0.1, 0.2, 0.5),
            rotation: DQuat::from_rotation_z(0.4),
        };
        let (xi, t, d) = (0.2, 0.33, 1e-5);
        let (a, b, s) = (motion.state(xi, t - d), motion.state(xi, t + d), motion.state(xi, t));
        assert!(((b.position - a.position) / (2.0 * d) - s.linear_velocity).length() < 1e-8);
        assert!(((b.linear_velocity - a.linear_velocity) / (2.0 * d) - s.linear_acceleration).length() < 1e-6);
        assert!(((b.angular_velocity - a.angular_velocity) / (2.0 * d) - s.angular_acceleration).length() < 1e-5);
        let turn = (b.rotation * a.rotation.conjugate()).to_scaled_axis() / (2.0 * d);
        assert!((turn - s.angular_velocity).length() < 1e-7);
    }
}
