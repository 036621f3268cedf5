//! Weight `m g` at the centre of mass, on the link's true mass (rapier's gravity is off: its mass
//! includes the added mass, which has no weight). On every link.

use super::super::builtin::{Builtin, LinkInput};
use crate::components::Link;
use crate::extensions::Extensions;
use crate::forces::{ForceModelId, ForceModelInfo, LinkWrench};
use crate::water::Water;
use bevy_ecs::prelude::{EntityWorldMut, Query, Res};
use nekton_hydro::buoyancy::weight_wrench;

/// The model's name in the table.
pub(crate) const NAME: &str = "weight";

/// The model (weight's parameters, the link's mass, are among its mass properties in `inspect`).
pub(crate) const MODEL: Builtin = Builtin { name: NAME, info, systems, attach };

fn info() -> ForceModelInfo {
    ForceModelInfo::new(NAME, [150, 150, 150], false, "weight m g at the centre of mass, on the true mass")
}

fn systems(ext: &mut Extensions) {
    ext.add_hydro_system(compute_weight);
}

/// Every link has weight.
fn attach(_: &LinkInput<'_>, _: &mut EntityWorldMut<'_>) -> bool {
    true
}

/// Weight on every link.
fn compute_weight(water: Res<Water>, mut links: Query<(&Link, &mut LinkWrench)>) {
    for (link, mut wrench) in &mut links {
        wrench.add(ForceModelId::WEIGHT, weight_wrench(link.mass, water.gravity));
    }
}
