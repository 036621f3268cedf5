//! The Morphology trait and its registry.

use crate::error::SceneError;
use crate::located::SceneSource;
use crate::values::Checker;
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
    /// The checks for the parameter block `params`, located in the file and named by field path
    /// (`robots[fish].params.servo.max_torque`): `ctx.checker(params).positive("body.mass", m)`,
    /// `servo_spec.check(&checker, "servo")`.
    #[must_use]
    pub fn checker<'a>(&'a self, params: &'a RawValue) -> Checker<'a> {
        Checker::new(self.source, params, self.path.clone())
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
