//! A robot's pose and mount as written in a scene (and the body wave of a prescribed mount).

use crate::checker::{Checker, Vec3Spec, vec3};
use crate::error::SceneError;
use glam::DQuat;
use glam::DVec3;
use nekton_core::rules;
use serde::Deserialize;

/// `Rz(yaw) Ry(pitch) Rx(roll)`).
#[derive(Deserialize, Clone, Copy, Debug, Default, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PoseSpec {
    /// Position, m.
    #[serde(default)]
    pub position: Vec3Spec,
    /// Yaw about world z, degrees.
    #[serde(default)]
    pub yaw_deg: f64,
    /// Pitch about y, degrees.
    #[serde(default)]
    pub pitch_deg: f64,
    /// Roll about x, degrees.
    #[serde(default)]
    pub roll_deg: f64,
    /// Initial velocity in the robot's own frame as posed (forward, left, up of its root), m/s:
    /// every link starts moving with it (a free robot only).
    #[serde(default)]
    pub velocity: Vec3Spec,
}

/// A pose as checked: position, orientation and initial velocity (world frame).
pub struct Pose {
    /// Position, m.
    pub position: DVec3,
    /// Orientation.
    pub rotation: DQuat,
    /// Initial velocity, world frame, m/s.
    pub velocity: DVec3,
}

impl PoseSpec {
    /// The position and the orientation from finite angles, and the velocity turned into the
    /// world (the position's and the velocity's bounds are the validator's).
    pub fn check(&self, c: &Checker<'_>) -> Result<Pose, SceneError> {
        let position = vec3(self.position);
        let yaw = c.finite("pose.yaw_deg", self.yaw_deg)?.to_radians();
        let pitch = c.finite("pose.pitch_deg", self.pitch_deg)?.to_radians();
        let roll = c.finite("pose.roll_deg", self.roll_deg)?.to_radians();
        let rotation = DQuat::from_rotation_z(yaw) * DQuat::from_rotation_y(pitch) * DQuat::from_rotation_x(roll);
        let velocity = rotation * c.finite_vec("pose.velocity", self.velocity)?;
        Ok(Pose { position, rotation, velocity })
    }
}

/// How a robot is held, as written in a scene.
#[derive(Deserialize, Clone, Copy, Debug, Default, PartialEq)]
#[serde(deny_unknown_fields, rename = "Mount")]
pub enum MountSpec {
    /// Free-swimming.
    #[default]
    Free,
    /// Rigidly fixed to the world.
    Fixed,
    /// `Hinge(axis: (..), anchor: (..))`: a hinge to the world, axis and anchor in the root
    /// link's frame.
    Hinge {
        /// Axis, root frame.
        axis: Vec3Spec,
        /// Hinge point, root frame, m.
        #[serde(default)]
        anchor: Vec3Spec,
    },
    /// Held at constant depth: the root moves in its initial horizontal plane and turns about the
    /// vertical only.
    Planar,
    /// `Prescribed(speed: U, wave: (amplitude: H, wavelength: .., frequency: .., c1: .., c2: ..))`:
    /// every link follows the wave while the body is towed at `U`.
    Prescribed {
        /// Tow speed, m/s.
        speed: f64,
        /// The body wave.
        wave: WaveSpec,
    },
    /// `Towed(speed: U)` or `Towed(speed: U, wave: Some((amplitude: H, ..)))`: on a towing
    /// carriage at `U`; with a wave, the carriage sways and yaws the root with it and every joint's
    /// servo follows it, without one sway and yaw are held and the gait drives the joints.
    Towed {
        /// Tow speed, m/s.
        speed: f64,
        /// The body wave the rig imposes.
        #[serde(default)]
        wave: Option<WaveSpec>,
    },
}

/// A body wave `h = (H + c1 xi + c2 xi^2) sin(k xi - w t)`, xi from the nose.
#[derive(Deserialize, Clone, Copy, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct WaveSpec {
    /// Constant amplitude H, m.
    #[serde(default)]
    pub amplitude: f64,
    /// Linear envelope coefficient.
    #[serde(default)]
    pub c1: f64,
    /// Quadratic envelope coefficient, 1/m.
    #[serde(default)]
    pub c2: f64,
    /// Wavelength, m.
    pub wavelength: f64,
    /// Frequency, Hz.
    pub frequency: f64,
}

impl WaveSpec {
    /// The checked wave (`nekton_core::rules::wave`), with errors at `key` (`key.wavelength` ...,
    /// or `wavelength` ... when `key` is empty).
    pub fn check(&self, c: &Checker<'_>, key: &str) -> Result<nekton_gait::BodyWave, SceneError> {
        let wave = nekton_gait::BodyWave {
            amplitude: self.amplitude,
            c1: self.c1,
            c2: self.c2,
            wavelength: self.wavelength,
            frequency: self.frequency,
        };
        rules::wave(&wave).map_err(|(field, problem)| {
            c.problem(&if key.is_empty() { field.to_owned() } else { format!("{key}.{field}") }, &problem)
        })?;
        Ok(wave)
    }
}
