//! What an import refuses, located in the XML file.

/// Where an element is: its file, line and column, and how it reads (`joint name="slider1"`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Place {
    /// The file, as the scene names it.
    pub file: String,
    /// Line, from 1.
    pub line: u32,
    /// Column, from 1.
    pub column: u32,
    /// The element's tag and name, `tag name="..."` (the tag alone for an unnamed one).
    pub element: String,
}

impl std::fmt::Display for Place {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}:{}: <{}>", self.file, self.line, self.column, self.element)
    }
}

/// Why a file does not import.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    /// The file cannot be used: missing, outside the scene's folder, too large, not UTF-8.
    #[error("{file}: {reason}")]
    File {
        /// The file, as the scene names it.
        file: String,
        /// What is wrong.
        reason: String,
    },
    /// The text is not well-formed XML.
    #[error("{file}:{line}:{column}: malformed XML: {message}")]
    Xml {
        /// The file.
        file: String,
        /// Line, from 1.
        line: u32,
        /// Column, from 1.
        column: u32,
        /// roxmltree's account of it.
        message: String,
    },
    /// An element that is refused, or whose values are.
    #[error("{place}: {message}")]
    Element {
        /// The element.
        place: Place,
        /// What was expected, and what was found.
        message: String,
    },
    /// The MJCF parser's refusal, at the first element it can be placed at (when the parser's
    /// account names no element that the file has, the file alone).
    #[error("{}: {message}", .place.as_ref().map_or_else(|| .file.clone(), ToString::to_string))]
    Parser {
        /// The file.
        file: String,
        /// The element, when found.
        place: Option<Place>,
        /// mjcf-rs's account of it.
        message: String,
    },
}

impl ImportError {
    /// An element's refusal.
    pub(crate) fn at(place: &Place, message: impl Into<String>) -> Self {
        Self::Element { place: place.clone(), message: message.into() }
    }
}
