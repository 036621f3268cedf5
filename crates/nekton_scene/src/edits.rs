//! Where each byte of a scene's text with its assignments made came from: the file, or the text
//! an assignment wrote. The loader reads the changed text, so its errors are found there; this
//! tells them by where they are:
//! - in an assignment's text: the assignment's error, at the column of its value (or, for a
//!   field name it wrote in, of its path);
//! - at a field (or a value) of the file whose value holds an assignment's text: the assignment's
//!   error too when the field path is the assignment's or a part of it, by the names of their
//!   fields (`robots[fish].params.links[2].mass` for
//!   `--set robots[fish].params.links[tail].mass=-1`), else the file's error with the assignment
//!   named;
//! - anywhere else: the file's error, at its line and column in the file as written (a value
//!   set earlier on the line moves nothing).

use crate::assign::{Assignment, skip_blank, value_end};
use crate::error::{Location, SceneError, SceneWarning, SetPlace, shown_assignment};
use crate::located::SceneSource;

/// What an assignment put in the text: its value, or for a field the file leaves at its default
/// the field with its value, `field: (inner: VALUE), `.
#[derive(Clone, Debug)]
pub(crate) struct Written {
    /// The text put in.
    pub text: String,
    /// Where the value starts in it.
    pub value_at: usize,
    /// Each field name written in it, at its byte in `text`, with the byte of the path's segment
    /// it stands for.
    pub names: Vec<(usize, usize)>,
}

impl Written {
    /// The value alone, replacing the one written.
    pub(crate) fn value(value: &str) -> Self {
        Self { text: value.to_owned(), value_at: 0, names: Vec::new() }
    }
}

/// Where a run of the changed text came from.
#[derive(Clone, Copy, Debug)]
enum Origin {
    /// The file, from this byte.
    File(usize),
    /// Assignment `index`'s written text, from byte `at` of it.
    Set { index: usize, at: usize },
}

impl Origin {
    /// The same origin `bytes` further on.
    fn advanced(self, bytes: usize) -> Self {
        match self {
            Origin::File(at) => Origin::File(at + bytes),
            Origin::Set { index, at } => Origin::Set { index, at: at + bytes },
        }
    }
}

/// A run of the changed text from one origin.
#[derive(Clone, Copy, Debug)]
struct Piece {
    /// Its first byte in the changed text.
    start: usize,
    /// Its length, bytes (never 0).
    len: usize,
    origin: Origin,
}

/// One assignment made: what it was, what it wrote, and the byte of the file where it went.
#[derive(Clone, Debug)]
struct Made {
    assignment: Assignment,
    written: Written,
    anchor: usize,
}

/// What the changed text's byte is, for an error there.
enum Found {
    /// In assignment `index`'s text, at this place of its path or value (if one).
    In { index: usize, place: Option<SetPlace> },
    /// At a field or value of the file, byte `file_at`, whose value holds assignment `index`'s text.
    Around { index: usize, file_at: usize },
    /// Elsewhere: at this byte of the file.
    File(usize),
}

/// The changed text's runs, in order, and the assignments made, by index.
#[derive(Clone, Debug)]
pub(crate) struct Edits {
    pieces: Vec<Piece>,
    made: Vec<Made>,
}

impl Edits {
    /// A file's text of `len` bytes, unchanged.
    pub(crate) fn new(len: usize) -> Self {
        let pieces = if len > 0 { vec![Piece { start: 0, len, origin: Origin::File(0) }] } else { Vec::new() };
        Self { pieces, made: Vec::new() }
    }

    /// Records the next assignment: `written` replaced bytes `start..end` of the changed text.
    pub(crate) fn replace(&mut self, start: usize, end: usize, assignment: &Assignment, written: Written) {
        let index = self.made.len();
        let anchor = self.file_offset(start);
        let put = written.text.len();
        let mut before = Vec::with_capacity(self.pieces.len() + 2);
        let mut after = Vec::new();
        for p in &self.pieces {
            let p_end = p.start + p.len;
            if p.start < start {
                before.push(Piece { len: p_end.min(start) - p.start, ..*p });
            }
            if p_end > end {
                let from = p.start.max(end);
                let moved = from + put - (end - start);
                after.push(Piece { start: moved, len: p_end - from, origin: p.origin.advanced(from - p.start) });
            }
        }
        if put > 0 {
            before.push(Piece { start, len: put, origin: Origin::Set { index, at: 0 } });
        }
        before.extend(after);
        self.pieces = before;
        self.made.push(Made { assignment: assignment.clone(), written, anchor });
    }

    /// The run that holds byte `at` of the changed text.
    fn piece_at(&self, at: usize) -> Option<&Piece> {
        let after = self.pieces.partition_point(|p| p.start <= at);
        let piece = self.pieces.get(after.checked_sub(1)?)?;
        (at < piece.start + piece.len).then_some(piece)
    }

    /// The byte of the file that byte `at` of the changed text stands for (for a byte an
    /// assignment wrote, where its text went).
    pub(crate) fn file_offset(&self, at: usize) -> usize {
        let anchor = |index: usize| self.made.get(index).map_or(0, |m| m.anchor);
        match self.piece_at(at) {
            Some(&Piece { start, origin: Origin::File(from), .. }) => from + (at - start),
            Some(&Piece { origin: Origin::Set { index, .. }, .. }) => anchor(index),
            // The end of the text.
            None => match self.pieces.last() {
                Some(&Piece { len, origin: Origin::File(from), .. }) => from + len,
                Some(&Piece { origin: Origin::Set { index, .. }, .. }) => anchor(index),
                None => 0,
            },
        }
    }

    /// What byte `at` of the changed `text` is (see [`Found`]).
    fn find(&self, text: &str, at: usize) -> Found {
        if let Some(&Piece { start, origin: Origin::Set { index, at: within }, .. }) = self.piece_at(at) {
            return Found::In { index, place: self.place(index, within + (at - start)) };
        }
        let (from, to) = value_span(text, at);
        let holds = self.pieces.iter().find_map(|p| match p.origin {
            Origin::Set { index, .. } if p.start < to && p.start + p.len > from => Some(index),
            _ => None,
        });
        match holds {
            Some(index) => Found::Around { index, file_at: self.file_offset(at) },
            None => Found::File(self.file_offset(at)),
        }
    }

    /// The place of byte `within` of assignment `index`'s written text: in its value, or at a
    /// field name it wrote (that segment of its path).
    fn place(&self, index: usize, within: usize) -> Option<SetPlace> {
        let Made { assignment, written, .. } = self.made.get(index)?;
        let value_end = written.value_at + assignment.value.len();
        if (written.value_at..=value_end).contains(&within) {
            return Some(SetPlace::of(&assignment.value, within - written.value_at, true));
        }
        if within > value_end {
            return None;
        }
        let &(_, path_at) = written.names.iter().rev().find(|&&(name_at, _)| name_at <= within)?;
        Some(SetPlace::of(&assignment.path, path_at, false))
    }

    /// Assignment `index`'s error.
    fn refused(&self, index: usize, at: Option<SetPlace>, field: String, message: String) -> SceneError {
        let (path, value) =
            self.made.get(index).map(|m| (m.assignment.path.clone(), m.assignment.value.clone())).unwrap_or_default();
        SceneError::Set { index, path, value, at, field, message }
    }

    /// A message of the file's, with the assignment whose value is there named.
    fn noted(&self, index: usize, message: String) -> String {
        match self.made.get(index) {
            Some(m) => format!(
                "{message} (a value there was set by --set {})",
                shown_assignment(&m.assignment.path, &m.assignment.value)
            ),
            None => message,
        }
    }

    /// Whether the error's field path is assignment `index`'s path or a part of it, or the other
    /// way round, by the names of their fields (a list's element may be named by index in one and
    /// by name in the other).
    fn related(&self, index: usize, field: &str) -> bool {
        let Some(m) = self.made.get(index) else { return false };
        let (a, b) = (field_names(field), field_names(&m.assignment.path));
        let n = a.len().min(b.len());
        a[..n] == b[..n]
    }

    /// The loader's error, found in the `changed` text, told by where it is (see the module's doc),
    /// located in the `file`.
    pub(crate) fn tell(&self, changed: &SceneSource, file: &SceneSource, error: SceneError) -> SceneError {
        let text = changed.text.as_str();
        match error {
            SceneError::Many(errors) => {
                SceneError::Many(errors.into_iter().map(|e| self.tell(changed, file, e)).collect())
            }
            SceneError::Syntax { location, message } => match self.find(text, changed.offset_at(&location)) {
                Found::In { index, place } => self.refused(index, place, String::new(), message),
                Found::Around { index, file_at } => {
                    SceneError::Syntax { location: file.location_at(file_at), message: self.noted(index, message) }
                }
                Found::File(at) => SceneError::Syntax { location: file.location_at(at), message },
            },
            SceneError::Invalid { location, field, message } => match self.find(text, changed.offset_at(&location)) {
                // A rule's error at a field name the assignment wrote is about its value, not its path.
                Found::In { index, place } => self.refused(index, place.filter(|p| p.in_value), field, message),
                Found::Around { index, .. } if self.related(index, &field) => self.refused(index, None, field, message),
                Found::Around { index, file_at } => SceneError::Invalid {
                    location: file.location_at(file_at),
                    field,
                    message: self.noted(index, message),
                },
                Found::File(at) => SceneError::Invalid { location: file.location_at(at), field, message },
            },
            other => other,
        }
    }

    /// A warning found in the `changed` text, located in the `file`, with the assignment named
    /// when it is about a value one set.
    pub(crate) fn tell_warning(
        &self,
        changed: &SceneSource,
        file: &SceneSource,
        warning: SceneWarning,
    ) -> SceneWarning {
        let at = changed.offset_at(&warning.location);
        let SceneWarning { field, message, .. } = warning;
        match self.find(&changed.text, at) {
            Found::In { index, .. } | Found::Around { index, .. } => SceneWarning {
                location: file.location_at(self.file_offset(at)),
                field,
                message: self.noted(index, message),
            },
            Found::File(at) => SceneWarning { location: file.location_at(at), field, message },
        }
    }

    /// A location in the `changed` text, in the `file`.
    pub(crate) fn file_location(&self, changed: &SceneSource, file: &SceneSource, location: &Location) -> Location {
        file.location_at(self.file_offset(changed.offset_at(location)))
    }

    /// The assignment (its index, and it) that wrote the field `key` at `location` of the
    /// `changed` text, or a value in that field's value.
    pub(crate) fn set_in(&self, changed: &SceneSource, location: &Location, key: &str) -> Option<(usize, Assignment)> {
        let text = changed.text.as_str();
        let at = changed.offset_at(location);
        let index = match self.find(text, at) {
            Found::In { index, .. } => index,
            Found::Around { index, .. } if text.get(at..).is_some_and(|t| t.starts_with(key)) => index,
            _ => return None,
        };
        self.made.get(index).map(|m| (index, m.assignment.clone()))
    }
}

/// The span of the value that starts at byte `at`, or of the field's value when a field's name
/// starts there.
fn value_span(text: &str, at: usize) -> (usize, usize) {
    if !text.is_char_boundary(at) {
        return (at, at);
    }
    let rest = &text[at..];
    let name_end = at + rest.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).unwrap_or(rest.len());
    let after = skip_blank(text, name_end);
    let start = if name_end > at && text[after..].starts_with(':') { skip_blank(text, after + 1) } else { at };
    (start, value_end(text, start))
}

/// The field names of a path, without the keys of elements: `robots.params.links.mass` for
/// `robots[fish].params.links[2].mass`.
fn field_names(path: &str) -> Vec<&str> {
    let mut names = Vec::new();
    let (mut depth, mut start) = (0usize, 0usize);
    for (i, c) in path.char_indices() {
        match c {
            '[' => {
                if depth == 0 {
                    names.push(&path[start..i]);
                }
                depth += 1;
            }
            ']' => {
                depth = depth.saturating_sub(1);
                start = i + 1;
            }
            '.' if depth == 0 => {
                names.push(&path[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    if depth == 0 {
        names.push(&path[start..]);
    }
    names.retain(|n| !n.is_empty());
    names
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assignment(path: &str, value: &str) -> Assignment {
        Assignment { path: path.to_owned(), value: value.to_owned() }
    }

    #[test]
    fn bytes_map_back_to_the_file_or_to_the_assignment() {
        // "(a: 1, b: 2)" with b's 2 replaced by 300, then a field written in after `(`.
        let mut edits = Edits::new(12);
        edits.replace(10, 11, &assignment("b", "300"), Written::value("300"));
        let inserted = Written { text: "c: 4, ".to_owned(), value_at: 3, names: vec![(0, 0)] };
        edits.replace(1, 1, &assignment("c", "4"), inserted);
        // "(c: 4, a: 1, b: 300)"
        let text = "(c: 4, a: 1, b: 300)";
        assert_eq!(edits.file_offset(7), 1, "a");
        assert_eq!(edits.file_offset(16), 10, "inside 300: where it went");
        assert_eq!(edits.file_offset(19), 11, "the closing parenthesis");
        assert_eq!(edits.file_offset(text.len()), 12, "the end");
        assert!(matches!(
            edits.find(text, 16),
            Found::In { index: 0, place: Some(SetPlace { in_value: true, col: 1, .. }) }
        ));
        assert!(matches!(
            edits.find(text, 1),
            Found::In { index: 1, place: Some(SetPlace { in_value: false, col: 1, .. }) }
        ));
        assert!(matches!(edits.find(text, 13), Found::Around { index: 0, file_at: 7 }), "b's name");
        assert!(matches!(edits.find(text, 7), Found::File(1)), "a's name");
    }

    #[test]
    fn a_field_path_relates_to_an_assignment_by_its_names() {
        assert_eq!(field_names("robots[fish].params.links[2].mass"), ["robots", "params", "links", "mass"]);
        assert_eq!(field_names("robots[a.b].pose"), ["robots", "pose"]);
        let mut edits = Edits::new(1);
        edits.replace(0, 1, &assignment("robots[fish].params.links[tail].mass", "-1"), Written::value("-1"));
        assert!(edits.related(0, "robots[fish].params.links[2].mass"));
        assert!(edits.related(0, "robots[fish].params"));
        assert!(!edits.related(0, "robots[fish].params.links[2].drag"));
    }
}
