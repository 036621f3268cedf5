//! Sweep files: a sweep's scene and values in RON, `(scene: "FILE", set: ["PATH=VALUES", ...],
//! zip: false)`, so that a sweep is a file beside its scene rather than a command line to keep.

use super::SweepArgs;
use anyhow::{Context, Result, anyhow};
use nekton_scene::SceneSource;
use ron::value::RawValue;
use serde::Deserialize;
use std::path::Path;

/// A sweep file's contents.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepFile {
    /// The scene, relative to the sweep file's folder (or absolute).
    scene: String,
    /// The swept values, as `--set` takes them.
    set: Vec<String>,
    /// Pair the values instead of taking their grid.
    #[serde(default)]
    zip: bool,
}

/// The sweep file's `set` values as written, for where each is.
#[derive(Deserialize)]
struct SetEntries<'a> {
    #[serde(borrow)]
    set: Vec<&'a RawValue>,
}

/// The arguments with the sweep file's scene, values (before any `--set` of the command line) and
/// `zip` in, and where each of the file's values is written in it (`file:line:col`, in the order
/// of the values); the arguments as they are, and no places, without `--from`.
pub(crate) fn with_file(args: &SweepArgs) -> Result<(SweepArgs, Vec<String>)> {
    let Some(path) = &args.from else { return Ok((args.clone(), Vec::new())) };
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read sweep file `{}`", path.display()))?;
    let file: SweepFile = ron::from_str(&text).map_err(|e| {
        anyhow!(
            "{}:{}: {} (expected (scene: \"FILE\", set: [\"PATH=VALUES\", ...], zip: false))",
            path.display(),
            e.span,
            nekton_scene::ron_message(&e.code)
        )
    })?;
    if file.set.is_empty() {
        return Err(anyhow!("{}: `set` is empty: give at least one \"PATH=VALUES\"", path.display()));
    }
    let source = SceneSource::new(path.display().to_string(), text);
    let places = match ron::from_str::<SetEntries<'_>>(&source.text) {
        Ok(entries) => entries.set.iter().map(|raw| source.location_of(raw).to_string()).collect(),
        Err(_) => Vec::new(),
    };
    let scene = path.parent().unwrap_or(Path::new("")).join(&file.scene);
    let mut out = args.clone();
    out.scene = Some(scene);
    out.from = None;
    out.set = file.set.into_iter().chain(args.set.iter().cloned()).collect();
    out.zip = args.zip || file.zip;
    Ok((out, places))
}
