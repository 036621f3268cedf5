//! The cases, by section of docs/validation.md.

pub(crate) mod closed_form;
pub(crate) mod lighthill;
pub(crate) mod papers;
