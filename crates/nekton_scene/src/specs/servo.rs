//! A joint servo as written in a scene, and its check.

use crate::checker::Checker;
use crate::error::SceneError;
use nekton_core::rules;
use nekton_gait::PdGains;
use serde::Deserialize;

/// A PD servo as written in a scene: `(stiffness: .., damping: .., max_torque: .., integral: ..,
/// no_load_speed: .., rotor_inertia: .., deadband: ..)`, the last four optional.
#[derive(Deserialize, Clone, Copy, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ServoSpec {
    /// Proportional gain, N m/rad.
    pub stiffness: f64,
    /// Derivative gain, N m s/rad.
    pub damping: f64,
    /// Torque limit, N m.
    pub max_torque: f64,
    /// Integral gain, N m/(rad s) (default 0: a PD servo).
    #[serde(default)]
    pub integral: f64,
    /// The motor's no-load speed, rad/s (default: no speed limit). A datasheet's "t s/60 deg at no
    /// load" is `(pi / 3) / t` rad/s; with it, `max_torque` is the stall torque.
    #[serde(default)]
    pub no_load_speed: Option<f64>,
    /// Rotor inertia reflected through the gearbox (armature), kg m^2 (default 0).
    #[serde(default)]
    pub rotor_inertia: f64,
    /// Deadband on the angle error, rad (default 0).
    #[serde(default)]
    pub deadband: f64,
}

impl ServoSpec {
    /// The checked gains (`nekton_core::rules::servo`: gains and integral not negative, a
    /// positive torque limit, a positive no-load speed, rotor inertia and deadband not negative,
    /// each bounded), with errors at the field `key` (e.g. `servo`, field paths `<key>.stiffness`
    /// ...).
    pub fn check(&self, c: &Checker<'_>, key: &str) -> Result<PdGains, SceneError> {
        let gains = PdGains {
            stiffness: self.stiffness,
            damping: self.damping,
            max_torque: self.max_torque,
            integral: self.integral,
            no_load_speed: self.no_load_speed,
            rotor_inertia: self.rotor_inertia,
            deadband: self.deadband,
        };
        rules::servo(&gains).map_err(|(field, problem)| c.problem(&format!("{key}.{field}"), &problem))?;
        Ok(gains)
    }
}
