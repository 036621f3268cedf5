//! Setting a scene's values by their paths (`--set PATH=VALUE`): `dt`, `water.density`,
//! `robots[fish].gait.frequency`, `robots[rower].params.fin.strips`,
//! `robots[fish].params.links[2].mass` or `links[head].mass`. The value is RON text and replaces
//! the one written at the path; a field the file leaves at its default is written in. The
//! changed text is then read as any scene, so a value of the wrong type or a field that does not
//! exist gets the loader's own error (serde's lists the fields it expected).
//!
//! A path walks the text: each segment is a field of the struct it is in (an enum variant's or a
//! `Some(..)`'s fields too); `name[key]` is an element of the list `name`, by index from 0 or by
//! its `name` field, or a component of the tuple `name` by index (`buoyancy_offset[2]`).
//!
//! An assignment's error names the assignment, not a place in the file (which is as it was
//! written): a path that is not well formed or addresses nothing, at the column of the path where
//! it goes wrong; a value that is not one RON value, at the column of the value (a bracket or
//! string left open: at its end, naming the one open). The loader's errors in the text an
//! assignment wrote, or at a field whose value it wrote, are told the same way
//! ([`crate::edits`]).

use crate::edits::{Edits, Written};
use crate::error::{SceneError, SetPlace};
use crate::located::{SceneSource, find_field, ron_offset, skip_string_or_comment};
use ron::value::RawValue;
use std::str::FromStr;

/// One `PATH=VALUE`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Assignment {
    /// The path, e.g. `robots[fish].gait.frequency`.
    pub path: String,
    /// The value, RON text.
    pub value: String,
}

impl FromStr for Assignment {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let (path, value) = s.split_once('=').ok_or_else(|| format!("expected PATH=VALUE, got `{s}`"))?;
        let (path, value) = (path.trim(), value.trim());
        if path.is_empty() || value.is_empty() {
            return Err(format!("expected PATH=VALUE with both parts, got `{s}`"));
        }
        Ok(Self { path: path.to_owned(), value: value.to_owned() })
    }
}

/// One step of a path: a field, and for a list's element its key, with the byte each starts at
/// in the path.
struct Segment<'a> {
    field: &'a str,
    at: usize,
    key: Option<&'a str>,
    key_at: usize,
}

/// How a path is written wrong: at which byte of it, and what was expected there.
type PathSyntax = (usize, &'static str);

fn segments(path: &str) -> Result<Vec<Segment<'_>>, PathSyntax> {
    let mut out = Vec::new();
    let mut at = 0;
    loop {
        let rest = &path[at..];
        let field = &rest[..rest.find(['.', '[']).unwrap_or(rest.len())];
        if let Some((bad, _)) = field.char_indices().find(|&(_, c)| !(c.is_ascii_alphanumeric() || c == '_')) {
            return Err((at + bad, "expected a field's name (letters, digits and `_`)"));
        }
        if field.is_empty() {
            return Err((at, "expected a field's name"));
        }
        let field_at = at;
        at += field.len();
        let (key, key_at) = match path[at..].strip_prefix('[') {
            Some(after) => {
                let close = after.find(']').ok_or((at, "expected a `]` to close this `[`"))?;
                if close == 0 {
                    return Err((at + 1, "expected a key inside `[ ]`: an index from 0 or a name"));
                }
                let key_at = at + 1;
                at = key_at + close + 1;
                (Some(&after[..close]), key_at)
            }
            None => (None, at),
        };
        out.push(Segment { field, at: field_at, key, key_at });
        match path[at..].chars().next() {
            None => return Ok(out),
            Some('.') => at += 1,
            Some(_) => return Err((at, "expected `.` and the next field, or the path's end")),
        }
    }
}

/// Why `value` is not one RON value: at which byte of it, and what is wrong.
fn value_syntax(value: &str) -> Result<(), (usize, String)> {
    let Err(error) = RawValue::from_ron(value) else { return Ok(()) };
    if value.trim().is_empty() {
        return Err((0, "expected a RON value, got nothing".to_owned()));
    }
    if let Some((at, open)) = left_open(value) {
        let opened = SetPlace::of(value, at, true).spot();
        let message = if open == '"' {
            format!("the value ends inside the string that opens at {opened}")
        } else {
            format!("the value ends with the `{open}` at {opened} not closed")
        };
        return Err((value.len(), message));
    }
    let at = ron_offset(value, &error.span.start);
    match error.code {
        ron::Error::Eof => Err((value.len(), "the value ends before it is complete".to_owned())),
        ron::Error::ExceededRecursionLimit => Err((at, "the value nests more than 128 levels deep".to_owned())),
        code => Err((at, code.to_string())),
    }
}

/// The innermost bracket, or the string, that `value` leaves open at its end, at its byte (none
/// when a bracket closes one of another kind: ron says what is wrong there).
fn left_open(value: &str) -> Option<(usize, char)> {
    let bytes = value.as_bytes();
    let mut open: Vec<(usize, u8)> = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'"' {
            let mut j = i + 1;
            while j < bytes.len() && bytes[j] != b'"' {
                j += if bytes[j] == b'\\' { 2 } else { 1 };
            }
            if j >= bytes.len() {
                return Some((i, '"'));
            }
            i = j + 1;
            continue;
        }
        if let Some(after) = skip_string_or_comment(bytes, i) {
            i = after;
            continue;
        }
        match bytes[i] {
            b'(' | b'[' | b'{' => open.push((i, bytes[i])),
            close @ (b')' | b']' | b'}') => {
                let opener = match close {
                    b')' => b'(',
                    b']' => b'[',
                    _ => b'{',
                };
                if open.pop().map(|(_, o)| o) != Some(opener) {
                    return None;
                }
            }
            _ => {}
        }
        i += 1;
    }
    open.pop().map(|(at, o)| (at, char::from(o)))
}

/// The text with every assignment made, in order.
///
/// # Errors
/// An assignment whose path is not well formed or addresses nothing in the text, or whose value
/// is not one RON value ([`SceneError::Set`], at the column of its path or value).
pub fn assign(source: &SceneSource, assignments: &[Assignment]) -> Result<SceneSource, SceneError> {
    assigned(source, assignments).map(|(changed, _)| changed)
}

/// The text with every assignment made, and where each of its bytes came from.
///
/// # Errors
/// As [`assign`].
pub(crate) fn assigned(source: &SceneSource, assignments: &[Assignment]) -> Result<(SceneSource, Edits), SceneError> {
    let mut text = source.text.clone();
    let mut edits = Edits::new(text.len());
    for (index, a) in assignments.iter().enumerate() {
        let refuse = |at: SetPlace, field: String, message: String| SceneError::Set {
            index,
            path: a.path.clone(),
            value: a.value.clone(),
            at: Some(at),
            field,
            message,
        };
        let path = segments(&a.path).map_err(|(at, why)| {
            let message = format!("{why}; a path is fields joined by `.`, each `name` or `name[key]` (e.g. {EXAMPLE})");
            refuse(SetPlace::of(&a.path, at, false), String::new(), message)
        })?;
        value_syntax(&a.value)
            .map_err(|(at, message)| refuse(SetPlace::of(&a.value, at, true), String::new(), message))?;
        let (start, end, written) = locate(&text, &path, &a.value).map_err(|e| match e.path_at {
            Some(at) => refuse(SetPlace::of(&a.path, at, false), e.field, e.message),
            // The scene itself, not the path.
            None => SceneError::Invalid {
                location: source.location_at(edits.file_offset(e.at)),
                field: e.field,
                message: e.message,
            },
        })?;
        text.replace_range(start..end, &written.text);
        edits.replace(start, end, a, written);
    }
    Ok((SceneSource::new(source.path.clone(), text), edits))
}

/// A path in the messages of paths written wrong.
const EXAMPLE: &str = "robots[fish].gait.frequency";

/// The value written at `path` (RON text), or `None` if the file leaves it at its default.
///
/// # Errors
/// A path that is not well formed or that addresses nothing, located at the part of the file
/// that exists.
pub fn written_value(source: &SceneSource, path: &str) -> Result<Option<String>, SceneError> {
    let fail = |at: usize, field: String, message: String| SceneError::Invalid {
        location: source.location_at(at),
        field,
        message,
    };
    let walk = segments(path).map_err(|(_, why)| {
        fail(
            0,
            path.to_owned(),
            format!("{why}; a path is fields joined by `.`, each `name` or `name[key]` (e.g. {EXAMPLE})"),
        )
    })?;
    let (start, end, _) = locate(&source.text, &walk, "").map_err(|e| {
        let field = if e.field.is_empty() { path.to_owned() } else { e.field };
        fail(e.at, field, e.message)
    })?;
    Ok((start < end).then(|| source.text[start..end].trim().to_owned()))
}

/// Why a path addresses nothing: at which byte of the text, and of the path (none when the text
/// is not a scene at all), the field path walked and what is there.
struct NotThere {
    at: usize,
    path_at: Option<usize>,
    field: String,
    message: String,
}

/// Where the value goes: the span of the text it replaces and what it puts there.
fn locate(text: &str, path: &[Segment<'_>], value: &str) -> Result<(usize, usize, Written), NotThere> {
    let fail =
        |at: usize, path_at: Option<usize>, field: String, message: String| NotThere { at, path_at, field, message };
    let top = skip_blank(text, 0);
    let Some(mut body) = struct_body(text, top) else {
        return Err(fail(top, None, String::new(), "the scene is not a struct `( .. )`".to_owned()));
    };
    let mut walked = String::new();
    for (i, segment) in path.iter().enumerate() {
        let last = i + 1 == path.len();
        let here = if walked.is_empty() { segment.field.to_owned() } else { format!("{walked}.{}", segment.field) };
        let Some(key_at) = find_field(&text[body.0..=body.1], segment.field).map(|at| body.0 + at) else {
            // A field left at its default (and the structs around it, down the path): written in
            // after the opening parenthesis. An element of a list that is not written cannot be.
            if path[i..].iter().any(|s| s.key.is_some()) {
                let what = if walked.is_empty() { "the scene".to_owned() } else { format!("`{walked}`") };
                let message = format!("{what} has no `{}` written to take an element of", segment.field);
                return Err(fail(body.0, Some(segment.at), here, message));
            }
            return Ok((body.0 + 1, body.0 + 1, written_in(&path[i..], value)));
        };
        let value_at = skip_blank(text, text[key_at..].find(':').map_or(key_at, |c| key_at + c + 1));
        let (start, end) = match segment.key {
            None => (value_at, value_end(text, value_at)),
            Some(key) => element(text, value_at, key)
                .map_err(|message| fail(value_at, Some(segment.key_at), here.clone(), message))?,
        };
        walked = match segment.key {
            Some(key) => format!("{here}[{key}]"),
            None => here,
        };
        if last {
            return Ok((start, end, Written::value(value)));
        }
        body = struct_body(text, start).ok_or_else(|| {
            let message = format!("`{walked}` is `{}`, which has no fields", text[start..end].trim());
            fail(start, Some(path[i + 1].at), walked.clone(), message)
        })?;
    }
    // The loop returns at the last segment; a path has at least one.
    Err(fail(0, Some(0), String::new(), "expected a path with at least one field".to_owned()))
}

/// The fields of `path` (the first the struct does not write) and the value, as written in:
/// `field: (inner: VALUE), `.
fn written_in(path: &[Segment<'_>], value: &str) -> Written {
    let mut text = String::new();
    let mut names = Vec::with_capacity(path.len());
    for (k, segment) in path.iter().enumerate() {
        if k > 0 {
            text.push('(');
        }
        names.push((text.len(), segment.at));
        text.push_str(segment.field);
        text.push_str(": ");
    }
    let value_at = text.len();
    text.push_str(value);
    text.push_str(&")".repeat(path.len().saturating_sub(1)));
    text.push_str(", ");
    Written { text, value_at, names }
}

/// The first byte at or after `at` that is not blank or inside a comment.
pub(crate) fn skip_blank(text: &str, mut at: usize) -> usize {
    loop {
        let rest = &text[at..];
        let trimmed = rest.trim_start();
        at += rest.len() - trimmed.len();
        if trimmed.starts_with("//") {
            at += trimmed.find('\n').unwrap_or(trimmed.len());
        } else if trimmed.starts_with("/*") {
            at += trimmed.find("*/").map_or(trimmed.len(), |e| e + 2);
        } else {
            return at;
        }
    }
}

/// The byte after the value that starts at `at`: the first `,` or closing bracket at its depth.
pub(crate) fn value_end(text: &str, at: usize) -> usize {
    let bytes = text.as_bytes();
    let (mut depth, mut i) = (0usize, at);
    while i < bytes.len() {
        if let Some(after) = skip_string_or_comment(bytes, i) {
            i = after;
            continue;
        }
        match bytes[i] {
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' if depth == 0 => break,
            b')' | b']' | b'}' => depth -= 1,
            b',' if depth == 0 => break,
            _ => {}
        }
        i += 1;
    }
    at + text[at..i].trim_end().len()
}

/// The parentheses of the struct whose value starts at `at` (after an optional struct or enum
/// variant name; through a `Some(..)` to the struct inside it).
fn struct_body(text: &str, at: usize) -> Option<(usize, usize)> {
    let name_end = at + text[at..].find(|c: char| !(c.is_ascii_alphanumeric() || c == '_')).unwrap_or(0);
    let open = skip_blank(text, name_end);
    if text.as_bytes().get(open) != Some(&b'(') {
        return None;
    }
    let inner = skip_blank(text, open + 1);
    if &text[at..name_end] == "Some" && text.as_bytes().get(inner) == Some(&b'(') {
        return struct_body(text, inner);
    }
    let close = open + 1 + matching_close(&text[open + 1..])?;
    Some((open, close))
}

/// The offset in `text` (just inside an opening bracket) of the bracket that closes it.
fn matching_close(text: &str) -> Option<usize> {
    let mut at = 0;
    loop {
        let end = value_end(text, at);
        let next = skip_blank(text, end);
        match text.as_bytes().get(next)? {
            b',' => at = next + 1,
            b')' | b']' | b'}' => return Some(next),
            _ => return None,
        }
    }
}

/// The span of the element `key` (an index from 0, or the value of its `name` field) of the list
/// whose value starts at `at`.
fn element(text: &str, at: usize, key: &str) -> Result<(usize, usize), String> {
    let index = key.parse::<usize>().ok();
    match text.as_bytes().get(at) {
        Some(b'[') => {}
        // A tuple's component by its index (a vector's: `buoyancy_offset[2]`).
        Some(b'(') if index.is_some() => {}
        _ => {
            return Err(format!("expected a list `[ .. ]` (or a tuple `( .. )`, by index) to take element `{key}` of"));
        }
    }
    let close = at + 1 + matching_close(&text[at + 1..]).ok_or("the list is not closed")?;
    let mut elements = Vec::new();
    let mut i = skip_blank(text, at + 1);
    while i < close {
        let end = value_end(text, i);
        if end > i {
            elements.push((i, end));
        }
        i = skip_blank(text, end);
        if text.as_bytes().get(i) == Some(&b',') {
            i = skip_blank(text, i + 1);
        } else {
            break;
        }
    }
    if let Some(index) = index {
        return elements
            .get(index)
            .copied()
            .ok_or_else(|| format!("has {} elements, counted from 0; {index} is beyond them", elements.len()));
    }
    let name_of = |&(start, _): &(usize, usize)| {
        let body = struct_body(text, start)?;
        let key_at = body.0 + find_field(&text[body.0..=body.1], "name")?;
        let value_at = skip_blank(text, key_at + text[key_at..].find(':')? + 1);
        let name = text[value_at..value_end(text, value_at)].trim();
        Some(name.trim_matches('"').to_owned())
    };
    let names: Vec<String> = elements.iter().filter_map(name_of).collect();
    elements.iter().find(|e| name_of(e).as_deref() == Some(key)).copied().ok_or_else(|| {
        let known = names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ");
        format!("has no element named `{key}`; its names are {known}")
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(text: &str, path: &str, value: &str) -> Result<String, String> {
        let a = Assignment { path: path.to_owned(), value: value.to_owned() };
        assign(&SceneSource::new("s.ron", text), &[a]).map(|s| s.text).map_err(|e| e.to_string())
    }

    const TEXT: &str = r#"(
    dt: 0.001, // the step
    robots: [
        (name: "a", gait: PhaseLag(frequency: 1.0, amplitude_deg: 10.0), params: (links: [(name: "head", mass: 1.0), (name: "tail", mass: 0.5)])),
        (name: "b", mount: Towed(speed: 0.3, wave: Some((amplitude: 0.01, frequency: 2.0))), params: ()),
    ],
)"#;

    #[test]
    fn a_value_is_replaced_where_it_is_written() {
        let out = set(TEXT, "dt", "0.0005").expect("set");
        assert!(out.contains("dt: 0.0005, // the step"), "{out}");
        let out = set(TEXT, "robots[a].gait.frequency", "1.5").expect("set");
        assert!(out.contains("PhaseLag(frequency: 1.5, amplitude_deg: 10.0)"), "{out}");
        let out = set(TEXT, "robots[b].mount.wave.frequency", "3.0").expect("through Some");
        assert!(out.contains("Some((amplitude: 0.01, frequency: 3.0))"), "{out}");
        let out = set(TEXT, "robots[a].params.links[1].mass", "0.25").expect("by index");
        assert!(out.contains(r#"(name: "tail", mass: 0.25)"#), "{out}");
        let out = set(TEXT, "robots[a].params.links[head].mass", "2.0").expect("by name");
        assert!(out.contains(r#"(name: "head", mass: 2.0)"#), "{out}");
        let out = set(TEXT, "robots[1].params", "(links: [])").expect("a whole value");
        assert!(out.contains("params: (links: [])),"), "{out}");
    }

    #[test]
    fn a_tuples_component_is_taken_by_index() {
        let text =
            "(robots: [(name: \"a\", params: (offset: (0.0, 0.01, 0.02), drag: [Quadratic(cd: (0.1, 1.0, 1.0))]))])";
        let out = set(text, "robots[a].params.offset[2]", "0.05").expect("a component");
        assert!(out.contains("offset: (0.0, 0.01, 0.05)"), "{out}");
        let out = set(text, "robots[a].params.drag[0].cd[1]", "0.8").expect("in a variant's field");
        assert!(out.contains("Quadratic(cd: (0.1, 0.8, 1.0))"), "{out}");
        let error = set(text, "robots[a].params.offset[3]", "1.0").expect_err("beyond");
        assert!(error.contains("has 3 elements, counted from 0; 3 is beyond them"), "{error}");
        let source = SceneSource::new("s.ron", text);
        assert_eq!(written_value(&source, "robots[a].params.offset[1]").expect("there"), Some("0.01".to_owned()));
        assert_eq!(written_value(&source, "robots[a].params.mass").expect("a default"), None);
        let error = set(text, "robots[a].params.offset[x]", "1.0").expect_err("by name");
        assert!(error.contains("or a tuple `( .. )`, by index"), "{error}");
    }

    #[test]
    fn a_field_left_at_its_default_is_written_in() {
        let out = set(TEXT, "gravity", "0.0").expect("set");
        assert!(out.starts_with("(gravity: 0.0, \n    dt: 0.001"), "{out}");
        let out = set(TEXT, "robots[a].gait.phase_lag_deg", "30.0").expect("set");
        assert!(out.contains("PhaseLag(phase_lag_deg: 30.0, frequency: 1.0"), "{out}");
        let out = set(TEXT, "water.density", "1020.0").expect("the block too");
        assert!(out.starts_with("(water: (density: 1020.0), \n"), "{out}");
    }

    #[test]
    fn a_path_that_addresses_nothing_is_refused_with_what_is_there() {
        let error = set(TEXT, "robots[c].gait.frequency", "1.0").expect_err("no robot c");
        assert!(error.contains("robots: has no element named `c`; its names are `a`, `b`"), "{error}");
        let error = set(TEXT, "robots[a].params.links[5].mass", "1.0").expect_err("beyond");
        assert!(error.contains("has 2 elements, counted from 0; 5 is beyond them"), "{error}");
        let error = set(TEXT, "robots[a].overrides[0].drag", "[]").expect_err("no overrides to take one of");
        assert!(error.contains("`robots[a]` has no `overrides` written to take an element of"), "{error}");
        let error = set(TEXT, "robots[a].gait.frequency.x", "1.0").expect_err("a number has no fields");
        assert!(error.contains("`robots[a].gait.frequency` is `1.0`, which has no fields"), "{error}");
        assert!(set(TEXT, "robots[a]..x", "1").is_err() && set(TEXT, "", "1").is_err());
        assert_eq!("dt".parse::<Assignment>().map_err(|e| e.contains("PATH=VALUE")), Err(true));
    }

    #[test]
    fn a_paths_mistake_is_at_its_byte() {
        let at = |path: &str| segments(path).err().map(|(at, _)| at);
        assert_eq!(at("robots[fish]..pose"), Some(13));
        assert_eq!(at("robots[fish"), Some(6));
        assert_eq!(at("a[]"), Some(2));
        assert_eq!(at("a[0][1]"), Some(4));
        assert_eq!(at("a."), Some(2));
        assert_eq!(at(""), Some(0));
        assert_eq!(at("pöse"), Some(1));
        assert_eq!(at("robots[fish].params.links[tail].mass"), None);
    }

    #[test]
    fn a_value_left_open_names_its_innermost_bracket_or_string() {
        assert_eq!(left_open("[(0.0, 1.0), (2.0"), Some((13, '(')));
        assert_eq!(left_open("(\"a)"), Some((1, '"')));
        assert_eq!(left_open("(\"a)\")"), None);
        assert_eq!(left_open("(0.0]"), None, "a bracket of another kind: ron's error");
        assert_eq!(value_syntax("(0.0, 0.0").map_err(|(at, _)| at), Err(9));
        assert_eq!(value_syntax("1.0,").map_err(|(at, _)| at), Err(3));
        assert!(value_syntax("PhaseLag(frequency: 1.0) /* a comment */").is_ok());
        let error = set(TEXT, "dt", "(0.0, 0.0").expect_err("not closed");
        assert_eq!(
            error,
            "--set dt=(0.0, 0.0: column 10 of the value: the value ends with the `(` at column 1 not closed"
        );
    }
}
