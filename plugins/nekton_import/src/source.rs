//! The file a scene names: resolved against the scene's folder, kept inside it, bounded in size.
//!
//! The choice (`docs/import.md`): the path is relative and has no `..` and no root, and once
//! symbolic links are resolved it still lies inside the scene's folder. A scene is input that may
//! come from elsewhere; it reads the robot beside it and nothing else of the machine. A file
//! elsewhere is copied beside the scene.

use crate::error::ImportError;
use std::path::{Component, Path, PathBuf};

/// The largest file read, bytes (8 MiB: Gymnasium's and dm_control's swimmers are a few kB, the
/// largest MuJoCo Menagerie robot file without meshes under 100 kB).
pub(crate) const MAX_FILE_BYTES: u64 = 8 * 1024 * 1024;

/// A file's text and the name the scene gives it.
pub(crate) struct XmlFile {
    /// The path as the scene writes it (in every message).
    pub name: String,
    /// Its text.
    pub text: String,
    /// The folder its relative references would resolve against.
    pub folder: PathBuf,
}

/// Reads `file`, named relative to the scene at `scene_path`.
pub(crate) fn read(scene_path: &str, file: &str) -> Result<XmlFile, ImportError> {
    let refuse = |reason: String| ImportError::File { file: file.to_owned(), reason };
    let relative = Path::new(file);
    if file.is_empty() {
        return Err(refuse("expected a file name".to_owned()));
    }
    if relative.is_absolute() || relative.components().any(|c| !matches!(c, Component::Normal(_) | Component::CurDir)) {
        return Err(refuse(
            "expected a path relative to the scene's folder that stays inside it (no root, no `..`): copy the file \
             beside the scene"
                .to_owned(),
        ));
    }
    let folder = match Path::new(scene_path).parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let path = folder.join(relative);
    let metadata = std::fs::metadata(&path).map_err(|e| refuse(format!("cannot read `{}`: {e}", path.display())))?;
    if !metadata.is_file() {
        return Err(refuse(format!("`{}` is not a file", path.display())));
    }
    if metadata.len() > MAX_FILE_BYTES {
        return Err(refuse(format!("is {} bytes; at most {MAX_FILE_BYTES} (8 MiB) are read", metadata.len())));
    }
    let (real, real_folder) = match (path.canonicalize(), folder.canonicalize()) {
        (Ok(real), Ok(real_folder)) => (real, real_folder),
        (Err(e), _) | (_, Err(e)) => return Err(refuse(format!("cannot resolve `{}`: {e}", path.display()))),
    };
    if !real.starts_with(&real_folder) {
        return Err(refuse(format!(
            "resolves to `{}`, outside the scene's folder (through a symbolic link): copy the file beside the scene",
            real.display()
        )));
    }
    let text = std::fs::read_to_string(&path).map_err(|e| refuse(format!("cannot read `{}`: {e}", path.display())))?;
    Ok(XmlFile { name: file.to_owned(), text, folder })
}
