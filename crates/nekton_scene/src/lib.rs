//! Nekton scenes: the versioned RON schema, loading with located errors, the registry of what
//! scenes may name (morphologies, force models, gaits, controllers) with the [`Plugin`] API that
//! adds to it, and the built-in `chain` morphology.
//!
//! A scene is read in two passes. The first parses the file with serde and ron, keeping every
//! robot, and every morphology's parameter block, as raw text that still knows where it sits in
//! the file; the second builds each robot and passes it through the engine's validator. Every
//! error names the file, line and column, the field path (`robots[fish].params.links[2].mass`)
//! and what was expected; an error of a value set by path (`--set PATH=VALUE`, [`assign`]) names
//! the assignment and its column instead. Nothing is built into an engine until the whole scene
//! is valid.

mod assign;
mod attach;
mod chain;
mod checker;
mod context;
mod edits;
mod error;
mod gait;
mod located;
mod models;
mod morphology;
pub mod prelude;
mod reference;
mod registry;
mod schema;
mod spec_errors;
mod specs;
pub mod testing;

pub use assign::{Assignment, assign, written_value};
pub use attach::ForceAttachment;
pub use chain::Chain;
pub use checker::{Checker, Vec3Spec};
pub use context::PluginContext;
pub use error::{Collected, Location, SceneError, SceneWarning, SetPlace};
pub use gait::{BUILTIN_GAITS, CpgChange, GaitContext, GaitFactory, GaitSpec, TrackSpec};
pub use located::{SceneSource, ron_message};
pub use models::inertia_box::inertia_box_force;
pub use morphology::{BodyMount, EntrySource, Morphology, RobotBody};
pub use reference::PublishedSpeed;
pub use registry::{Plugin, Registry, RegistryError};
pub use schema::{
    LoadedScene, NOTHING_RECORDED, SCHEMA_VERSION, load_scene, load_scene_str, load_scene_with, load_source_with,
};
pub use specs::{
    AddedMassBasis, AddedMassSpec, DragSpec, FinSpec, LawSpec, LoadEntry, MountSpec, PlanformSpec, PoseSpec, ServoSpec,
    ShapeSpec, StripSpec, WaveSpec, build_fin, drag_laws,
};
