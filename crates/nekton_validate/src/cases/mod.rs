//! The cases, by section of docs/validation.md.

pub(crate) mod closed_form;
pub(crate) mod lighthill;
pub(crate) mod papers;
pub(crate) mod rower;
pub(crate) mod sealion;
