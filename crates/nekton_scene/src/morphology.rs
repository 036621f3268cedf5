//! The Morphology trait and its registry.

use crate::error::SceneError;
use crate::located::SceneSource;
use crate::values::ServoSpec;
use nekton_core::gait::PdGains;
use nekton_core::{JointSpec, LinkSpec, Water};
use ron::value::RawValue;
use std::collections::BTreeMap;

/// What a morphology builds: the links (link 0 is the root) and joints of one robot.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RobotBody {
    /// Links; link 0 is the root.
    pub links: Vec<LinkSpec>,
    /// Joints.
    pub joints: Vec<JointSpec>,
}

impl RobotBody {
    /// Index of the link named `name`.
    #[must_use]
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }
}

/// What a morphology knows while it parses its parameters.
pub struct MorphologyContext<'s> {
    /// The scene's text, for located errors.
    pub source: &'s SceneSource,
    /// The robot's name.
    pub robot: &'s str,
    /// The field path of the robot's parameter block, e.g. `robots[fish].params`.
    pub path: String,
    /// The scene's water (density and viscosity enter drag and added-mass coefficients).
    pub water: Water,
}

impl MorphologyContext<'_> {
    /// `value`, if it is finite and positive; otherwise an error at field `key` of the parameter
    /// block `params`, with the field path `<robot path>.<path>` (for a plugin's own checks).
    pub fn positive(&self, params: &RawValue, key: &str, path: &str, value: f64) -> Result<f64, SceneError> {
        self.require(params, key, path, value, value > 0.0, "a positive finite number")
    }

    /// `value`, if it is finite and not negative; otherwise an error as for [`Self::positive`].
    pub fn non_negative(&self, params: &RawValue, key: &str, path: &str, value: f64) -> Result<f64, SceneError> {
        self.require(params, key, path, value, value >= 0.0, "a finite number >= 0")
    }

    /// A servo's checked gains (gains and integral not negative, a positive torque limit), with
    /// errors at field `key` of `params` (e.g. `servo`), path `<robot path>.<key>.<gain>`.
    pub fn servo(&self, params: &RawValue, key: &str, spec: &ServoSpec) -> Result<PdGains, SceneError> {
        Ok(PdGains {
            stiffness: self.non_negative(params, key, &format!("{key}.stiffness"), spec.stiffness)?,
            damping: self.non_negative(params, key, &format!("{key}.damping"), spec.damping)?,
            max_torque: self.positive(params, key, &format!("{key}.max_torque"), spec.max_torque)?,
            integral: self.non_negative(params, key, &format!("{key}.integral"), spec.integral)?,
        })
    }

    fn require(
        &self,
        params: &RawValue,
        key: &str,
        path: &str,
        value: f64,
        holds: bool,
        expected: &str,
    ) -> Result<f64, SceneError> {
        if value.is_finite() && holds {
            Ok(value)
        } else {
            Err(self.source.invalid(
                params,
                key,
                format!("{}.{path}", self.path),
                format!("expected {expected}, got {value}"),
            ))
        }
    }
}

/// A robot morphology: parses its own parameter block (which reaches it as raw RON text that
/// still knows its place in the file) and builds the robot's body.
///
/// A plugin crate implements this and registers it under a name with
/// [`MorphologyRegistry::register`]; nothing in core or scene changes.
pub trait Morphology: Send + Sync {
    /// The name scenes use in `morphology: "..."`.
    fn name(&self) -> &str;

    /// One line on what it builds, for listings.
    fn description(&self) -> &str;

    /// Parses `params` and builds the body. Errors are located with `ctx.source`.
    fn build(&self, params: &RawValue, ctx: &MorphologyContext<'_>) -> Result<RobotBody, SceneError>;
}

/// The morphologies a scene may name.
#[derive(Default)]
pub struct MorphologyRegistry {
    morphologies: BTreeMap<String, Box<dyn Morphology>>,
}

impl MorphologyRegistry {
    /// An empty registry.
    #[must_use]
    pub fn empty() -> Self {
        Self::default()
    }

    /// A registry with the built-in morphologies (`chain`).
    #[must_use]
    pub fn with_builtins() -> Self {
        let mut registry = Self::empty();
        registry.register(crate::chain::Chain);
        registry
    }

    /// Adds a morphology; one registered earlier under the same name is replaced.
    pub fn register(&mut self, morphology: impl Morphology + 'static) -> &mut Self {
        self.morphologies.insert(morphology.name().to_owned(), Box::new(morphology));
        self
    }

    /// The morphology registered as `name`.
    #[must_use]
    pub fn get(&self, name: &str) -> Option<&dyn Morphology> {
        self.morphologies.get(name).map(|m| m.as_ref())
    }

    /// Registered names, sorted.
    #[must_use]
    pub fn names(&self) -> Vec<&str> {
        self.morphologies.keys().map(String::as_str).collect()
    }

    /// (name, description) of every morphology, sorted by name.
    #[must_use]
    pub fn describe(&self) -> Vec<(&str, &str)> {
        self.morphologies.values().map(|m| (m.name(), m.description())).collect()
    }
}
