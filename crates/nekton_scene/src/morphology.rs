//! The Morphology trait and what a morphology builds.

use crate::context::PluginContext;
use crate::error::SceneError;
use crate::located::SceneSource;
use nekton_core::{JointSpec, LinkSpec};
use ron::value::RawValue;

/// What a morphology builds: the links (link 0 is the root) and joints of one robot, and, where
/// the morphology read them from entries of the scene file (as `chain` does), where each entry is,
/// so that the engine's validation errors point at it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RobotBody {
    /// Links; link 0 is the root.
    pub links: Vec<LinkSpec>,
    /// Joints.
    pub joints: Vec<JointSpec>,
    /// The file entry of each link, by index (missing or `None`: the robot's parameter block).
    pub link_sources: Vec<Option<EntrySource>>,
    /// The file entry of each joint, by index (missing or `None`: the robot's parameter block).
    pub joint_sources: Vec<Option<EntrySource>>,
    /// The mount the morphology read from its input (an imported file's root joints), which the
    /// scene's `mount`, `mount_armature` and `mount_anchor` then may not set; `None`: theirs.
    pub mount: Option<BodyMount>,
    /// What each part was built from, one line each (an imported file's element and line), for
    /// `nekton inspect`.
    pub origins: Vec<String>,
    /// What of the morphology's input has no effect or was approximated (an ignored element, a
    /// mesh's bounding ellipsoid): the scene's warnings, at the robot's `params`.
    pub warnings: Vec<String>,
}

/// A mount a morphology read, with its armature and joint point (as [`nekton_core::RobotSpec`]'s
/// `mount`, `mount_armature` and `mount_anchor`).
#[derive(Clone, Debug, PartialEq)]
pub struct BodyMount {
    /// How the root is held.
    pub mount: nekton_core::Mount,
    /// The mount's armature (see [`nekton_core::RobotSpec::mount_armature`]).
    pub armature: Vec<f64>,
    /// A planar mount's joint point in the root's frame, m.
    pub anchor: glam::DVec3,
}

/// Where an entry (a link's or a joint's) is written in the scene file, and its field path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EntrySource {
    /// Byte offset of the entry's text in the file.
    pub offset: usize,
    /// Length of the entry's text, bytes.
    pub len: usize,
    /// Its field path, e.g. `robots[fish].params.links[2]`.
    pub path: String,
}

impl EntrySource {
    /// The entry written in `raw` (a value parsed from `source`), at field path `path`.
    #[must_use]
    pub fn of(source: &SceneSource, raw: &RawValue, path: String) -> Self {
        let text = raw.get_ron();
        Self { offset: source.offset_of(text), len: text.len(), path }
    }
}

impl RobotBody {
    /// A body of these links and joints, read from no file entries of its own (a plugin that
    /// computes its links from its parameters).
    #[must_use]
    pub fn new(links: Vec<LinkSpec>, joints: Vec<JointSpec>) -> Self {
        Self { links, joints, ..Self::default() }
    }

    /// Index of the link named `name`.
    #[must_use]
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }
}

/// A robot morphology: parses its own parameter block (which reaches it as raw RON text that
/// still knows its place in the file) and builds the robot's body.
///
/// A plugin crate implements this and registers it with
/// [`Registry::register_morphology`](crate::Registry::register_morphology) from its
/// [`Plugin`](crate::Plugin); nothing in core or scene changes.
pub trait Morphology: Send + Sync {
    /// The name scenes use in `morphology: "..."`.
    fn name(&self) -> &str;

    /// One line on what it builds, for listings.
    fn description(&self) -> &str;

    /// Parses `params` and builds the body. Errors are located with `ctx.source`.
    fn build(&self, params: &RawValue, ctx: &PluginContext<'_>) -> Result<RobotBody, SceneError>;
}
