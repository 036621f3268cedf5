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

/// Where in an assignment (`PATH=VALUE`) an error is: in its path or its value, at a line
/// (a value may be written over several) and a column, both from 1 (characters).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SetPlace {
    /// In the value; otherwise in the path.
    pub in_value: bool,
    /// Line, from 1 (32 bits: an assignment is bounded far below that, and the error stays small).
    pub line: u32,
    /// Column, from 1 (characters).
    pub col: u32,
}

impl SetPlace {
    /// The place of byte `at` of `text` (the path's or the value's text).
    #[must_use]
    pub fn of(text: &str, at: usize, in_value: bool) -> Self {
        let mut at = at.min(text.len());
        while !text.is_char_boundary(at) {
            at -= 1;
        }
        let before = &text[..at];
        let line_start = before.rfind('\n').map_or(0, |n| n + 1);
        let count = |n: usize| u32::try_from(n).unwrap_or(u32::MAX);
        Self {
            in_value,
            line: count(before.matches('\n').count() + 1),
            col: count(before[line_start..].chars().count() + 1),
        }
    }

    /// `column N`, or `line L, column N` past the first line.
    #[must_use]
    pub fn spot(&self) -> String {
        if self.line > 1 { format!("line {}, column {}", self.line, self.col) } else { format!("column {}", self.col) }
    }
}

impl fmt::Display for SetPlace {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} of the {}", self.spot(), if self.in_value { "value" } else { "path" })
    }
}

/// Most characters of an assignment shown in a message (a generated value can be long).
const MOST_SHOWN: usize = 120;

/// `PATH=VALUE` as a message shows it: control characters (a value's line breaks) escaped, and
/// past [`MOST_SHOWN`] characters cut, with the whole length said.
pub(crate) fn shown_assignment(path: &str, value: &str) -> String {
    let whole = format!("{path}={value}");
    let count = whole.chars().count();
    let mut shown = String::new();
    for c in whole.chars().take(MOST_SHOWN) {
        if c.is_control() {
            shown.extend(c.escape_default());
        } else {
            shown.push(c);
        }
    }
    if count > MOST_SHOWN {
        shown.push_str(&format!("... ({count} characters)"));
    }
    shown
}

/// [`SceneError::Set`] as shown.
fn set_error_text(path: &str, value: &str, at: Option<&SetPlace>, field: &str, message: &str) -> String {
    let mut text = format!("--set {}", shown_assignment(path, value));
    if let Some(at) = at {
        text.push_str(&format!(": {at}"));
    }
    if !field.is_empty() {
        text.push_str(&format!(": {field}"));
    }
    format!("{text}: {message}")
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
    /// A value set by path (`--set PATH=VALUE`, a sweep's point) that the scene cannot take,
    /// named by the assignment rather than by a place in the file, which is as it was written:
    /// a path that is not well formed or addresses nothing, a value that is not RON or not of the
    /// field's type (with the column of the path or value where it goes wrong), or a value the
    /// scene's rules refuse (with the field path). Shown as
    /// `--set PATH=VALUE: column N of the value: field: message`, each part there when known.
    #[error("{}", set_error_text(.path, .value, .at.as_ref(), .field, .message))]
    Set {
        /// Which of the assignments given it is, from 0 (a sweep's point: its axis).
        index: usize,
        /// The assignment's path.
        path: String,
        /// The assignment's value, RON text.
        value: String,
        /// Where in the path or value the error is, if at one place of it.
        at: Option<SetPlace>,
        /// The field path of a value the scene's rules refused (empty for one that did not read).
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
            SceneError::Io { .. } | SceneError::Set { .. } => None,
            SceneError::Syntax { location, .. } | SceneError::Invalid { location, .. } => Some(location),
            SceneError::Many(errors) => errors.first().and_then(SceneError::location),
        }
    }

    /// Which of the assignments given (from 0) the error, or the first of several that one
    /// caused, came from: a sweep's point names its axis by it.
    #[must_use]
    pub fn assignment(&self) -> Option<usize> {
        match self {
            SceneError::Set { index, .. } => Some(*index),
            SceneError::Many(errors) => errors.iter().find_map(SceneError::assignment),
            _ => None,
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
