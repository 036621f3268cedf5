//! Checks of parsed values, located in the scene file: a field of the struct written in a raw
//! value, under a field path. The rules themselves are `nekton_core::rules`'.

use crate::error::SceneError;
use crate::located::SceneSource;
use glam::DVec3;
use nekton_core::{Problem, rules};
use ron::value::RawValue;

/// A vector written `(x, y, z)`.
pub type Vec3Spec = (f64, f64, f64);

pub(crate) fn vec3(v: Vec3Spec) -> DVec3 {
    DVec3::new(v.0, v.1, v.2)
}

/// Checks of parsed values, located at a field of the struct in `raw`, with a field path prefix.
///
/// A key is the field path below that struct (`servo.max_torque`, `segments[2].mass`); the error
/// points at the struct's top field of that path (`servo`, `segments`) in the file.
pub struct Checker<'s> {
    pub(crate) source: &'s SceneSource,
    pub(crate) raw: &'s RawValue,
    pub(crate) path: String,
}

impl<'s> Checker<'s> {
    /// A checker for the struct written in `raw`, whose field path is `path`.
    #[must_use]
    pub fn new(source: &'s SceneSource, raw: &'s RawValue, path: impl Into<String>) -> Self {
        Self { source, raw, path: path.into() }
    }

    /// An error at field `key`.
    #[must_use]
    pub fn error(&self, key: &str, message: impl Into<String>) -> SceneError {
        let field = if key.is_empty() { self.path.clone() } else { format!("{}.{key}", self.path) };
        self.source.invalid(self.raw, key.split(['.', '[']).next().unwrap_or(key), field, message)
    }

    /// An error at field `key` for a rule's problem.
    #[must_use]
    pub fn problem(&self, key: &str, problem: &Problem) -> SceneError {
        self.error(key, problem.to_string())
    }

    /// Applies a rule of `nekton_core::rules` to a value at `key`.
    pub fn rule<T>(&self, key: &str, result: Result<T, Problem>) -> Result<T, SceneError> {
        result.map_err(|p| self.problem(key, &p))
    }

    /// `value` must be finite and > 0.
    pub fn positive(&self, key: &str, value: f64) -> Result<f64, SceneError> {
        self.rule(key, rules::positive(value))
    }

    /// `value` must be finite and >= 0.
    pub fn non_negative(&self, key: &str, value: f64) -> Result<f64, SceneError> {
        self.rule(key, rules::non_negative(value))
    }

    /// `value` must be finite.
    pub fn finite(&self, key: &str, value: f64) -> Result<f64, SceneError> {
        self.rule(key, rules::finite(value))
    }

    /// A gait's angle, degrees: finite and at most [`rules::MAX_ANGLE_DEG`] in size.
    pub fn angle_deg(&self, key: &str, value: f64) -> Result<f64, SceneError> {
        self.rule(key, rules::bounded(value, rules::MAX_ANGLE_DEG, "deg"))
    }

    /// Every component finite.
    pub fn finite_vec(&self, key: &str, v: Vec3Spec) -> Result<DVec3, SceneError> {
        self.rule(key, rules::finite_vector(vec3(v)))
    }

    /// Finite and not zero; returned normalised.
    pub fn unit_vec(&self, key: &str, v: Vec3Spec) -> Result<DVec3, SceneError> {
        self.rule(key, rules::axis(vec3(v)))
    }
}
