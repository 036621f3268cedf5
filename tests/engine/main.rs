//! Nekton's integration tests: every check runs through the real path, scene file -> engine ->
//! numbers. One test binary (a folder of modules) so that the engine is linked once.

mod support;

mod bad_input;

mod closed_form;
mod metrics;
mod scenery;
mod swimmer;
