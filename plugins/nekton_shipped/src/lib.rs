//! The shipped registry, for every front end that runs the shipped scenes (the `nekton` binary,
//! the Python package): the built-ins (`chain`, the built-in force models and gaits) and every
//! plugin under plugins/.

use nekton_scene::{Plugin, Registry};

/// The built-ins and every shipped plugin.
#[must_use]
pub fn registry() -> Registry {
    let mut registry = Registry::with_builtins();
    for plugin in [
        &nekton_fish::FishPlugin as &dyn Plugin,
        &nekton_labriform::LabriformPlugin,
        &nekton_sealion::SealionPlugin,
        &nekton_import::ImportPlugin,
    ] {
        registry.add(plugin).expect("the shipped plugins register distinct names");
    }
    registry
}
