//! Arguments of `nekton check` and `nekton inspect` (clap derive: the doc comments are the help text).

use clap::Args;
use std::path::PathBuf;

/// A scene file argument.
#[derive(Args, Debug, Clone)]
pub struct SceneArg {
    /// Scene file (RON).
    pub scene: PathBuf,
    /// Refuse the scene (exit 2) if it has warnings: values that have no effect where they are.
    #[arg(long)]
    pub deny_warnings: bool,
    /// Set a scene value before reading it (as `nekton run --set`). Repeatable.
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub set: Vec<nekton_scene::Assignment>,
}
