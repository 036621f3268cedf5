//! Buoyancy `rho V g`, upward, at the centre of buoyancy. On a link that displaces a volume.

use super::super::builtin::{Builtin, LinkInput};
use crate::components::LinkState;
use crate::extensions::Extensions;
use crate::forces::{ForceModelId, ForceModelInfo, LinkWrench};
use crate::water::Water;
use bevy_ecs::prelude::{Component, EntityWorldMut, Query, Res};
use glam::DVec3;
use nekton_hydro::buoyancy::buoyancy_wrench;

/// The model's name in the table.
pub(crate) const NAME: &str = "buoyancy";

/// The model (its volume and centre are among the link's mass properties in `inspect`).
pub(crate) const MODEL: Builtin = Builtin { name: NAME, info, systems, attach };

/// Buoyancy: displaced volume and the centre of buoyancy relative to the centre of mass.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Buoyancy {
    /// Displaced volume, m^3.
    pub volume: f64,
    /// Centre of buoyancy relative to the centre of mass, body frame, m.
    pub centre_offset: DVec3,
}

fn info() -> ForceModelInfo {
    ForceModelInfo::new(NAME, [120, 190, 255], false, "buoyancy rho V g, upward, at the centre of buoyancy")
}

fn systems(ext: &mut Extensions) {
    ext.add_hydro_system_for::<Buoyancy, _>(compute_buoyancy);
}

fn attach(input: &LinkInput<'_>, entity: &mut EntityWorldMut<'_>) -> bool {
    let link = input.spec;
    if link.volume > 0.0 {
        entity.insert(Buoyancy { volume: link.volume, centre_offset: link.buoyancy_offset });
    }
    link.volume > 0.0
}

/// Buoyancy at the centre of buoyancy.
fn compute_buoyancy(water: Res<Water>, mut links: Query<(&Buoyancy, &LinkState, &mut LinkWrench)>) {
    for (buoyancy, state, mut wrench) in &mut links {
        let w = buoyancy_wrench(
            water.density,
            buoyancy.volume,
            water.gravity,
            state.rotation_f64(),
            buoyancy.centre_offset,
        );
        wrench.add(ForceModelId::BUOYANCY, w);
    }
}
