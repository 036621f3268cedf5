//! What both importers read of an XML file with roxmltree: a located parse, each element's place
//! (file, line, column, how it reads), numbers from attributes, and the first element that an
//! underlying parser's error names.

use crate::error::{ImportError, Place};
use crate::source::XmlFile;
use roxmltree::{Document, Node};

/// The document of `file`, or its XML error at its line and column.
pub(crate) fn parse(file: &XmlFile) -> Result<Document<'_>, ImportError> {
    Document::parse(&file.text).map_err(|e| {
        let pos = e.pos();
        ImportError::Xml { file: file.name.clone(), line: pos.row, column: pos.col, message: e.to_string() }
    })
}

/// The place of `node`.
pub(crate) fn place(file: &XmlFile, doc: &Document<'_>, node: Node<'_, '_>) -> Place {
    let pos = doc.text_pos_at(node.range().start);
    Place { file: file.name.clone(), line: pos.row, column: pos.col, element: describe(node) }
}

/// `tag name="..."`, or the tag.
fn describe(node: Node<'_, '_>) -> String {
    let tag = node.tag_name().name();
    match node.attribute("name") {
        Some(name) => format!("{tag} name=\"{name}\""),
        None => tag.to_owned(),
    }
}

/// A finite number attribute, if present.
pub(crate) fn number(node: Node<'_, '_>, attribute: &str, here: &Place) -> Result<Option<f64>, ImportError> {
    Ok(numbers::<1>(node, attribute, here)?.map(|[x]| x))
}

/// `N` finite numbers separated by white space, if the attribute is present.
pub(crate) fn numbers<const N: usize>(
    node: Node<'_, '_>,
    attribute: &str,
    here: &Place,
) -> Result<Option<[f64; N]>, ImportError> {
    let Some(text) = node.attribute(attribute) else { return Ok(None) };
    let values: Vec<f64> = text.split_whitespace().filter_map(|x| x.parse().ok()).collect();
    let words = text.split_whitespace().count();
    match <[f64; N]>::try_from(values) {
        Ok(array) if words == N && array.iter().all(|x| x.is_finite()) => Ok(Some(array)),
        _ => Err(ImportError::at(here, format!("`{attribute}`: expected {N} finite numbers, got \"{text}\""))),
    }
}

/// The first element of `doc` with this tag (and attribute, and value, when given): where an
/// mjcf-rs error is shown.
pub(crate) fn find(file: &XmlFile, tag: &str, attribute: Option<&str>, value: Option<&str>) -> Option<Place> {
    let doc = Document::parse(&file.text).ok()?;
    let node = doc.descendants().find(|n| {
        n.is_element()
            && n.tag_name().name() == tag
            && attribute.is_none_or(|a| n.attribute(a).is_some_and(|v| value.is_none_or(|want| want == v)))
    })?;
    Some(place(file, &doc, node))
}
