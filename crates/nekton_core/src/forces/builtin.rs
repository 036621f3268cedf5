//! The built-in force models in the order their wrenches are summed on a link, each registered
//! through the same [`Extensions`] calls a plugin makes. [`BUILTINS`] is the one place that order
//! is written: a model's id is its place there ([`ForceModelId::builtin`](super::ForceModelId)
//! finds it by name at compile time), its Hydro systems run in that order, and the spawner
//! attaches the models to a link in that order. Adding a built-in model is a module under
//! `models/` and one line here.

use super::models::{actuator, added_mass, applied, buoyancy, drag, fin, fluid, reactive, weight};
use super::table::ForceModelInfo;
use crate::extensions::Extensions;
use crate::spawn::LinkSpec;
use bevy_ecs::prelude::EntityWorldMut;
use glam::DVec3;

/// What a built-in model is put on a link from: the link's spec and the robot's loads on it
/// (force, torque, start, end).
pub(crate) struct LinkInput<'a> {
    /// The link's spec.
    pub spec: &'a LinkSpec,
    /// The robot's prescribed loads on this link.
    pub loads: &'a [(DVec3, DVec3, f64, f64)],
}

/// One built-in model: everything the engine knows of it, from its module.
pub(crate) struct Builtin {
    /// Its name in the table (its row's `name`).
    pub name: &'static str,
    /// Its table row: colour, shown, description, what `inspect` reads of it.
    pub info: fn() -> ForceModelInfo,
    /// Adds its systems to the Hydro set (none when its wrench is added outside it: the servos',
    /// the bridge's implicit added mass, a second row of one system).
    pub systems: fn(&mut Extensions),
    /// Puts it on a link whose spec asks for it (inserting its components) and says whether it
    /// acts on the link (the link's [`LinkModels`](super::LinkModels) then list it).
    pub attach: fn(&LinkInput<'_>, &mut EntityWorldMut<'_>) -> bool,
}

/// The built-in models, in summation order (`docs/physics.md`, "Summation order").
pub(crate) const BUILTINS: [Builtin; 10] = [
    weight::MODEL,
    buoyancy::MODEL,
    drag::MODEL,
    added_mass::MODEL,
    actuator::MODEL,
    applied::MODEL,
    reactive::MODEL,
    fin::LIFT,
    fin::DRAG,
    fluid::MODEL,
];

/// Registers every built-in model, its table row and its systems, in [`BUILTINS`]' order.
pub(crate) fn register_builtins(ext: &mut Extensions) {
    for model in &BUILTINS {
        let id = ext.add_force_model((model.info)()).expect("the built-in models have valid, distinct names");
        debug_assert_eq!(ext.models().info(id).name, model.name, "a built-in's row is named as its entry");
        (model.systems)(ext);
    }
}

/// Whether two names are the same (a `const fn`, for the ids found at compile time).
pub(super) const fn same_name(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

#[cfg(test)]
mod tests {
    use crate::extensions::Extensions;
    use crate::forces::ForceModelId;

    #[test]
    fn the_built_ins_register_in_the_documented_summation_order() {
        // docs/physics.md, "One step": the summation order.
        let ext = Extensions::new();
        let names: Vec<&str> = ext.models().iter().map(|(_, m)| m.name.as_str()).collect();
        let order = [
            "weight",
            "buoyancy",
            "drag",
            "added_mass",
            "actuator",
            "applied",
            "reactive",
            "lift",
            "fin_drag",
            "fluid",
        ];
        assert_eq!(names, order);
        let ids = [
            ForceModelId::WEIGHT,
            ForceModelId::BUOYANCY,
            ForceModelId::DRAG,
            ForceModelId::ADDED_MASS,
            ForceModelId::ACTUATOR,
            ForceModelId::APPLIED,
            ForceModelId::REACTIVE,
            ForceModelId::LIFT,
            ForceModelId::FIN_DRAG,
            ForceModelId::FLUID,
        ];
        for (name, id) in order.iter().zip(ids) {
            assert_eq!(ext.models().find(name), Some(id), "{name}");
        }
    }
}
