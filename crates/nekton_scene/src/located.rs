//! Scene text that knows where every raw value sits in its file.

use crate::error::{Location, SceneError};
use ron::value::RawValue;
use serde::Deserialize;

/// A scene's text and the name it was read under.
#[derive(Debug)]
pub struct SceneSource {
    /// Path (or name) used in error messages.
    pub path: String,
    /// The whole text.
    pub text: String,
    /// The byte offset of every line's start, found once, with the text's address and length it
    /// was found for (a changed text is indexed again): a location is then a binary search, not
    /// a scan from the start (a scene of 10 000 robots has a location per robot).
    lines: std::sync::OnceLock<LineIndex>,
}

impl Clone for SceneSource {
    /// The path and the text; the copy indexes its own text's lines when first asked.
    fn clone(&self) -> Self {
        Self::new(self.path.clone(), self.text.clone())
    }
}

/// Line starts of one text (see [`SceneSource`]).
#[derive(Clone, Debug)]
struct LineIndex {
    text_at: usize,
    text_len: usize,
    starts: Vec<usize>,
    /// The text is ASCII: a column is a byte count (a generated scene can be one long line).
    ascii: bool,
}

impl LineIndex {
    fn of(text: &str) -> Self {
        let starts = std::iter::once(0).chain(text.match_indices('\n').map(|(i, _)| i + 1)).collect();
        Self { text_at: text.as_ptr() as usize, text_len: text.len(), starts, ascii: text.is_ascii() }
    }

    fn is_for(&self, text: &str) -> bool {
        self.text_at == text.as_ptr() as usize && self.text_len == text.len()
    }
}

/// The ron options every scene is parsed with: `Some(...)` may be left out around optional values.
pub(crate) fn ron_options() -> ron::Options {
    ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
}

impl SceneSource {
    /// A source from its path and text.
    #[must_use]
    pub fn new(path: impl Into<String>, text: impl Into<String>) -> Self {
        Self { path: path.into(), text: text.into(), lines: std::sync::OnceLock::new() }
    }

    /// Byte offset of `part` in the text: `part` must be a slice of it (as raw values parsed from
    /// the text are). A slice from elsewhere maps to 0.
    #[must_use]
    pub fn offset_of(&self, part: &str) -> usize {
        let base = self.text.as_ptr() as usize;
        let at = part.as_ptr() as usize;
        if at >= base && at + part.len() <= base + self.text.len() { at - base } else { 0 }
    }

    /// The text's line starts: the index found once, or found again for a changed text.
    fn line_index(&self) -> std::borrow::Cow<'_, LineIndex> {
        match self.lines.get_or_init(|| LineIndex::of(&self.text)) {
            index if index.is_for(&self.text) => std::borrow::Cow::Borrowed(index),
            _ => std::borrow::Cow::Owned(LineIndex::of(&self.text)),
        }
    }

    /// Line and column of a byte offset.
    #[must_use]
    pub fn location_at(&self, offset: usize) -> Location {
        let offset = offset.min(self.text.len());
        let index = self.line_index();
        // The last line start at or before the offset (the first is 0).
        let line = index.starts.partition_point(|&start| start <= offset);
        let line_start = index.starts[line - 1];
        let col = match self.text.get(line_start..offset) {
            Some(part) if !index.ascii => part.chars().count(),
            _ => offset - line_start,
        } + 1;
        Location { file: self.path.clone(), line, col }
    }

    /// The byte offset of a line and column of this text (the inverse of
    /// [`location_at`](Self::location_at)); a place past a line's end is its end, past the
    /// text's, the text's.
    #[must_use]
    pub(crate) fn offset_at(&self, location: &Location) -> usize {
        let index = self.line_index();
        let Some(&line_start) = index.starts.get(location.line.saturating_sub(1)) else {
            return self.text.len();
        };
        let line_end = self.text[line_start..].find('\n').map_or(self.text.len(), |n| line_start + n);
        let col = location.col.saturating_sub(1);
        if index.ascii {
            return (line_start + col).min(line_end);
        }
        let line = &self.text[line_start..line_end];
        line_start + line.char_indices().nth(col).map_or(line.len(), |(i, _)| i)
    }

    /// Where a raw value starts (its first non-blank character).
    #[must_use]
    pub fn location_of(&self, raw: &RawValue) -> Location {
        let text = raw.get_ron();
        let skipped = text.len() - text.trim_start().len();
        self.location_at(self.offset_of(text) + skipped)
    }

    /// Where the field `key` of the struct written in `raw` is (its name), or where `raw` starts if
    /// it has no such field written out.
    #[must_use]
    pub fn field_location(&self, raw: &RawValue, key: &str) -> Location {
        let text = raw.get_ron();
        match find_field(text, key) {
            Some(at) => self.location_at(self.offset_of(text) + at),
            None => self.location_of(raw),
        }
    }

    /// Converts a ron error in text that starts at byte `offset` of this source.
    pub(crate) fn syntax_error(&self, offset: usize, error: &ron::error::SpannedError) -> SceneError {
        let part = &self.text[offset..];
        // ron points at the blank before a value it could not read; point at the value.
        let at = offset + ron_offset(part, &error.span.start);
        let at =
            at + self.text[at.min(self.text.len())..].len() - self.text[at.min(self.text.len())..].trim_start().len();
        SceneError::Syntax { location: self.location_at(at), message: ron_message(&error.code) }
    }

    /// Parses the raw value as `T`, with errors located in the file.
    pub fn parse<'a, T: Deserialize<'a>>(&self, raw: &'a RawValue) -> Result<T, SceneError> {
        let text = raw.get_ron();
        ron_options().from_str(text).map_err(|e| self.syntax_error(self.offset_of(text), &e))
    }

    /// An [`SceneError::Invalid`] at `field` of the struct in `raw`.
    #[must_use]
    pub fn invalid(&self, raw: &RawValue, key: &str, field: String, message: impl Into<String>) -> SceneError {
        SceneError::Invalid { location: self.field_location(raw, key), field, message: message.into() }
    }
}

/// ron's message without the Rust type it names (`Unexpected field named `x` in `MetricsEntry``,
/// `... in enum `GaitSpec``):
/// the location and the fields it lists say where, and the type's name is ours, not the scene's.
#[must_use]
pub fn ron_message(error: &ron::Error) -> String {
    let message = error.to_string().replace(" in enum `", " in `");
    let mut out = String::with_capacity(message.len());
    let mut rest = message.as_str();
    while let Some(at) = rest.find(" in `") {
        let (before, after) = rest.split_at(at);
        let name = &after[5..];
        let end = name.find('`').unwrap_or(name.len());
        let rust_type = name[..end].chars().next().is_some_and(char::is_uppercase)
            && name[..end].chars().all(|c| c.is_ascii_alphanumeric());
        out.push_str(before);
        if rust_type && end < name.len() {
            rest = &name[end + 1..];
        } else {
            out.push_str(" in `");
            rest = name;
        }
    }
    out.push_str(rest);
    out
}

/// The byte offset in `text` of ron's line and column (from 1, characters) in it.
pub(crate) fn ron_offset(text: &str, position: &ron::error::Position) -> usize {
    let (line, col) = (position.line.max(1), position.col.max(1));
    let line_start: usize = text.split_inclusive('\n').take(line - 1).map(str::len).sum();
    let within: usize = text[line_start.min(text.len())..].chars().take(col - 1).map(char::len_utf8).sum();
    (line_start + within).min(text.len())
}

/// Where RON text resumes after the string or comment that starts at byte `i` (after a string's
/// closing quote, at a line comment's line break, after a block comment's `*/`), or `None` if
/// none starts there.
pub(crate) fn skip_string_or_comment(bytes: &[u8], i: usize) -> Option<usize> {
    match (bytes.get(i)?, bytes.get(i + 1)) {
        (b'"', _) => {
            let mut j = i + 1;
            while j < bytes.len() && bytes[j] != b'"' {
                j += if bytes[j] == b'\\' { 2 } else { 1 };
            }
            Some((j + 1).min(bytes.len()))
        }
        (b'/', Some(b'/')) => Some(bytes[i..].iter().position(|&b| b == b'\n').map_or(bytes.len(), |n| i + n)),
        (b'/', Some(b'*')) => {
            Some(bytes[i + 2..].windows(2).position(|w| w == b"*/").map_or(bytes.len(), |n| i + 2 + n + 2))
        }
        _ => None,
    }
}

/// Byte offset of `key:` among the top-level fields of the RON struct in `text` (depth 1 inside
/// its outer parentheses), skipping strings, characters and comments.
pub(crate) fn find_field(text: &str, key: &str) -> Option<usize> {
    let bytes = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        if let Some(after) = skip_string_or_comment(bytes, i) {
            i = after;
            continue;
        }
        match bytes[i] {
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' => depth = depth.saturating_sub(1),
            c if depth == 1 && (c.is_ascii_alphabetic() || c == b'_') => {
                let start = i;
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                let word = &text[start..i];
                let rest = text[i..].trim_start();
                if word == key && rest.starts_with(':') {
                    return Some(start);
                }
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_top_level_field_and_skips_nested_ones() {
        let text = "(inner: (mass: 1.0), // mass: 2\n \"mass:\", mass: 3.0)";
        let at = find_field(text, "mass").expect("found");
        assert_eq!(&text[at..at + 9], "mass: 3.0");
        assert_eq!(find_field(text, "volume"), None);
    }

    #[test]
    fn locations_count_lines_and_columns_from_one() {
        let source = SceneSource::new("s.ron", "(\n  a: 1,\n  b: x)");
        let loc = source.location_at(source.text.find('x').expect("x"));
        assert_eq!((loc.line, loc.col), (3, 6));
    }
}
