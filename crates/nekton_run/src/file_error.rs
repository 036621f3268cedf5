//! A file that cannot be read, made, opened or written, with what was being done to it: the one
//! error of the library's own files (a sweep's folder, a calibration's journal).

use std::path::{Path, PathBuf};
use thiserror::Error;

/// A file that cannot be read, made, opened or written.
#[derive(Debug, Error)]
#[error("cannot {doing} {}", path.display())]
pub struct FileError {
    /// `read`, `make`, `open` or `write`.
    pub doing: &'static str,
    /// The file.
    pub path: PathBuf,
    /// Why.
    #[source]
    pub source: std::io::Error,
}

/// The error of doing `doing` to `path`, for `map_err` (`.map_err(file("read", &path))?`).
pub(crate) fn file<'p>(doing: &'static str, path: &'p Path) -> impl FnOnce(std::io::Error) -> FileError + 'p {
    move |source| FileError { doing, path: path.to_path_buf(), source }
}
