//! Setting a scene's values by their paths (`--set PATH=VALUE`): `dt`, `water.density`,
//! `robots[fish].gait.frequency`, `robots[rower].params.fin.strips`,
//! `robots[fish].params.links[2].mass` or `links[head].mass`. The value is RON text and replaces
//! the one written at the path; a field the file leaves at its default is written in. The
//! changed text is then read as any scene, so a value of the wrong type or a field that does not
//! exist gets the loader's own located error (serde's lists the fields it expected).
//!
//! A path walks the text: each segment is a field of the struct it is in (an enum variant's or a
//! `Some(..)`'s fields too); `name[key]` is an element of the list `name`, by index from 0 or by
//! its `name` field, or a component of the tuple `name` by index (`buoyancy_offset[2]`).

use crate::error::SceneError;
use crate::located::{SceneSource, find_field, skip_string_or_comment};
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

/// One step of a path: a field, and for a list's element its key.
struct Segment<'a> {
    field: &'a str,
    key: Option<&'a str>,
}

fn segments(path: &str) -> Option<Vec<Segment<'_>>> {
    let mut out = Vec::new();
    let mut rest = path;
    while !rest.is_empty() {
        let end = rest.find(['.', '[']).unwrap_or(rest.len());
        let field = &rest[..end];
        rest = &rest[end..];
        let key = if let Some(after) = rest.strip_prefix('[') {
            let close = after.find(']')?;
            let key = &after[..close];
            rest = &after[close + 1..];
            Some(key)
        } else {
            None
        };
        let valid = |w: &str| !w.is_empty() && w.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !valid(field) || key.is_some_and(str::is_empty) {
            return None;
        }
        out.push(Segment { field, key });
        rest = rest.strip_prefix('.').unwrap_or(rest);
        if rest.starts_with('.') {
            return None;
        }
    }
    (!out.is_empty()).then_some(out)
}

/// The text with every assignment made, in order.
///
/// # Errors
/// A path that is not well formed or that addresses nothing in the text, located at the part of
/// the path that exists.
pub fn assign(source: &SceneSource, assignments: &[Assignment]) -> Result<SceneSource, SceneError> {
    let mut text = source.text.clone();
    for a in assignments {
        let current = SceneSource::new(source.path.clone(), text.clone());
        let (start, end, insert) = locate(&current, a)?;
        text = format!("{}{}{}", &text[..start], insert, &text[end..]);
    }
    Ok(SceneSource::new(source.path.clone(), text))
}

/// The value written at `path` (RON text), or `None` if the file leaves it at its default.
///
/// # Errors
/// As [`assign`]: a path that is not well formed or that addresses nothing.
pub fn written_value(source: &SceneSource, path: &str) -> Result<Option<String>, SceneError> {
    let probe = Assignment { path: path.to_owned(), value: String::new() };
    let (start, end, _) = locate(source, &probe)?;
    Ok((start < end).then(|| source.text[start..end].trim().to_owned()))
}

/// Where the assignment goes: the span it replaces and the text it puts there.
fn locate(source: &SceneSource, a: &Assignment) -> Result<(usize, usize, String), SceneError> {
    let text = source.text.as_str();
    let fail = |at: usize, field: String, message: String| SceneError::Invalid {
        location: source.location_at(at),
        field,
        message,
    };
    let Some(path) = segments(&a.path) else {
        let message = "expected a path of fields, each a name or name[key] (e.g. robots[fish].gait.frequency)";
        return Err(fail(0, a.path.clone(), message.to_owned()));
    };
    let top = skip_blank(text, 0);
    let Some(mut body) = struct_body(text, top) else {
        return Err(fail(top, a.path.clone(), "the scene is not a struct `( .. )`".to_owned()));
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
                return Err(fail(body.0, here, message));
            }
            let nested = path[i + 1..].iter().rev().fold(a.value.clone(), |inner, s| format!("({}: {inner})", s.field));
            return Ok((body.0 + 1, body.0 + 1, format!("{}: {nested}, ", segment.field)));
        };
        let value_at = skip_blank(text, text[key_at..].find(':').map_or(key_at, |c| key_at + c + 1));
        let (start, end) = match segment.key {
            None => (value_at, value_end(text, value_at)),
            Some(key) => element(text, value_at, key).map_err(|message| fail(value_at, here.clone(), message))?,
        };
        walked = match segment.key {
            Some(key) => format!("{here}[{key}]"),
            None => here,
        };
        if last {
            return Ok((start, end, a.value.clone()));
        }
        body = struct_body(text, start).ok_or_else(|| {
            let message = format!("`{walked}` is `{}`, which has no fields", text[start..end].trim());
            fail(start, walked.clone(), message)
        })?;
    }
    // The loop returns at the last segment; a path has at least one.
    Err(fail(0, a.path.clone(), "expected a path with at least one field".to_owned()))
}

/// The first byte at or after `at` that is not blank or inside a comment.
fn skip_blank(text: &str, mut at: usize) -> usize {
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
fn value_end(text: &str, at: usize) -> usize {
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
}
