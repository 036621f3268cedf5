//! Scene errors, each with its place in the file.

use std::fmt;
use thiserror::Error;

/// A place in a scene file: 1-based line and column.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// File path as given.
    pub file: String,
    /// Line, from 1.
    pub line: usize,
    /// Column, from 1 (characters).
    pub col: usize,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file, self.line, self.col)
    }
}

/// A value that has no effect where it is: a scene that runs, but not as its author meant.
/// Shown as `file:line:col: field: message`, like an error.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneWarning {
    /// Where.
    pub location: Location,
    /// Field path.
    pub field: String,
    /// Why it has no effect.
    pub message: String,
}

impl fmt::Display for SceneWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}: {}", self.location, self.field, self.message)
    }
}

impl SceneWarning {
    /// The warning an error located in the file describes (`None` for an error elsewhere).
    pub(crate) fn from_located(error: SceneError) -> Option<Self> {
        match error {
            SceneError::Invalid { location, field, message } => Some(Self { location, field, message }),
            _ => None,
        }
    }
}

/// Why a scene cannot be used.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SceneError {
    /// The file cannot be read.
    #[error("cannot read scene `{path}`: {source}")]
    Io {
        /// The path.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The text is not valid RON, or a value has the wrong type, or a field is unknown or missing.
    #[error("{location}: {message}")]
    Syntax {
        /// Where.
        location: Location,
        /// ron's account of it.
        message: String,
    },
    /// A value parsed but is not acceptable.
    #[error("{location}: {field}: {message}")]
    Invalid {
        /// Where.
        location: Location,
        /// Field path, e.g. `robots[fish].links[2].mass`.
        field: String,
        /// What was expected and what was found.
        message: String,
    },
    /// Several errors, in file order: every robot's, and every value a robot's validator refused
    /// (shown one per line, each line after the first with its own `error: `).
    #[error("{}", .0.iter().map(ToString::to_string).collect::<Vec<_>>().join("\nerror: "))]
    Many(Vec<SceneError>),
}

impl SceneError {
    /// Where the error is, if it is in the file.
    #[must_use]
    pub fn location(&self) -> Option<&Location> {
        match self {
            SceneError::Io { .. } => None,
            SceneError::Syntax { location, .. } | SceneError::Invalid { location, .. } => Some(location),
            SceneError::Many(errors) => errors.first().and_then(SceneError::location),
        }
    }

    /// One error for `errors`: the error itself when there is one, [`SceneError::Many`] when
    /// there are more (`errors` must not be empty).
    #[must_use]
    pub fn from_all(mut errors: Vec<SceneError>) -> Self {
        if errors.len() == 1 { errors.remove(0) } else { SceneError::Many(errors) }
    }

    /// The errors this stands for: itself, or each of [`SceneError::Many`]'s.
    #[must_use]
    pub fn into_all(self) -> Vec<SceneError> {
        match self {
            SceneError::Many(errors) => errors,
            other => vec![other],
        }
    }
}

/// Errors gathered while checking values one after another, so that a check reports every one
/// of them, not only the first: `take` each result, then `finish`.
#[derive(Debug, Default)]
pub struct Collected(Vec<SceneError>);

impl Collected {
    /// Nothing gathered yet.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// The value, or `None` with its error kept.
    pub fn take<T>(&mut self, result: Result<T, SceneError>) -> Option<T> {
        match result {
            Ok(value) => Some(value),
            Err(error) => {
                self.0.extend(error.into_all());
                None
            }
        }
    }

    /// `Ok` if nothing was wrong, or every error gathered.
    ///
    /// # Errors
    /// The errors, one or [`SceneError::Many`].
    pub fn finish(self) -> Result<(), SceneError> {
        if self.0.is_empty() { Ok(()) } else { Err(SceneError::from_all(self.0)) }
    }
}

impl SceneError {
    /// The same error with a leading `.` dropped from its field path (top-level fields).
    #[must_use]
    pub fn unprefixed(self) -> Self {
        match self {
            SceneError::Invalid { location, field, message } => {
                SceneError::Invalid { location, field: field.trim_start_matches('.').to_owned(), message }
            }
            other => other,
        }
    }
}
