//! Gaits in a scene: the built-in ones ([`GaitSpec`]) and plugins' ([`GaitFactory`]), read from
//! a robot's `gait` value by its name (`gait: Rowing(...)`, `gait: Wiggle(...)`).

mod check;
mod silence;
mod spec;

pub use spec::{CpgChange, GaitSpec, TrackSpec};

use crate::checker::Checker;
use crate::error::SceneError;
use crate::located::SceneSource;
use nekton_core::{Gait, GaitLaw};
use ron::value::RawValue;
use std::collections::BTreeMap;

/// The names of the built-in gaits: a plugin's gait cannot take one.
pub const BUILTIN_GAITS: [&str; 7] = ["PhaseLag", "Tables", "Cpg", "Switch", "BodyWave", "Rowing", "Serpenoid"];

/// What a plugin's gait knows while it parses itself.
pub struct GaitContext<'s> {
    /// The scene's text, for located errors.
    pub source: &'s SceneSource,
    /// The gait's field path, e.g. `robots[fish].gait` or `robots[fish].gait.to`.
    pub path: String,
    /// The robot's driven (servoed) joints, in order, as the spawner names them.
    pub driven: &'s [String],
}

impl GaitContext<'_> {
    /// The checks of the gait written in `raw`, located in the file under the gait's path.
    #[must_use]
    pub fn checker<'a>(&'a self, raw: &'a RawValue) -> Checker<'a> {
        Checker::new(self.source, raw, self.path.clone())
    }
}

/// A plugin's gait: scenes write it `gait: <Name>(...)`, anywhere a gait goes (a switch's `from`
/// and `to` included).
pub trait GaitFactory: Send + Sync {
    /// The name scenes use (not a built-in gait's: [`BUILTIN_GAITS`]).
    fn name(&self) -> &str;

    /// One line on what it does, for listings.
    fn description(&self) -> &str;

    /// Parses the gait written in `raw` (the whole `Name(...)` value) into the engine's law;
    /// errors located through `ctx`.
    ///
    /// # Errors
    /// The gait's own, located.
    fn build(&self, raw: &RawValue, ctx: &GaitContext<'_>) -> Result<Box<dyn GaitLaw>, SceneError>;
}

/// A gait read from the scene, and what it asks of the robot.
pub(crate) struct ParsedGait {
    /// The engine's gait.
    pub gait: Gait,
    /// The most joints it names (its weights), if it names any.
    pub named_joints: Option<usize>,
    /// The links a switch deploys and retracts, when, and over how long.
    pub deployment: Option<(Vec<String>, Vec<String>, f64, f64)>,
    /// Its fields that hold driven joints still, legitimately but with other fields left without
    /// effect (`silence.rs`), located like errors: the scene prints them as warnings.
    pub warnings: Vec<SceneError>,
}

/// Reads gaits, the plugins' among them.
pub(crate) struct GaitParser<'s> {
    pub source: &'s SceneSource,
    pub driven: &'s [String],
    pub plugins: &'s BTreeMap<String, Box<dyn GaitFactory>>,
    /// The scene's time step, s: the first step's targets are for `t = dt`.
    pub dt: f64,
}

/// The leading name of a RON value (`Rowing` in `Rowing(ratio: 3)`).
fn variant_name(text: &str) -> &str {
    let text = text.trim_start();
    let end = text.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).unwrap_or(text.len());
    &text[..end]
}

impl GaitParser<'_> {
    /// The gait written in `raw`, at field path `path`.
    pub fn parse(&self, raw: &RawValue, path: String) -> Result<ParsedGait, SceneError> {
        if let Some(factory) = self.plugins.get(variant_name(raw.get_ron())) {
            let ctx = GaitContext { source: self.source, path, driven: self.driven };
            let law = factory.build(raw, &ctx)?;
            return Ok(ParsedGait {
                gait: Gait::Custom(law),
                named_joints: None,
                deployment: None,
                warnings: Vec::new(),
            });
        }
        let spec: GaitSpec<'_> = self.source.parse(raw)?;
        spec.check(&Checker::new(self.source, raw, path), self)
    }
}
