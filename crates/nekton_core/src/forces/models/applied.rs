//! Applied loads: the scene's prescribed loads (world frame, at the centre of mass, on between
//! two times), then a front end's held load ([`HeldLoad`], `nekton_run::Simulation::hold_load`).
//! On a link the scene loads; a held load attaches the model to its link when it is set.

use super::super::builtin::{Builtin, LinkInput};
use crate::extensions::Extensions;
use crate::forces::{ForceModelId, ForceModelInfo, LinkWrench, ModelParameters, Parameter};
use crate::water::SimClock;
use bevy_ecs::prelude::{Component, EntityWorldMut, Query, Res};
use glam::DVec3;
use nekton_hydro::Wrench;

/// The model's name in the table.
pub(crate) const NAME: &str = "applied";

/// The model.
pub(crate) const MODEL: Builtin = Builtin { name: NAME, info, systems, attach };

/// A prescribed external load (world frame, at the centre of mass) acting on a link between two
/// times: for experiments and closed-form checks.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct AppliedLoad {
    /// Loads on this link: (force N, torque N m, start s, end s).
    pub loads: Vec<(DVec3, DVec3, f64, f64)>,
}

/// A load held on a link (on the link's entity): a force and a torque, world frame, at the
/// centre of mass, added every step to the link's `applied` entry, after the scene's own loads.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct HeldLoad {
    /// Force, N.
    pub force: DVec3,
    /// Torque, N m.
    pub torque: DVec3,
}

fn info() -> ForceModelInfo {
    ForceModelInfo::new(NAME, [0, 190, 190], true, "prescribed external loads, on between two times")
        .with_parameters_of::<AppliedLoad>()
}

fn systems(ext: &mut Extensions) {
    ext.add_hydro_system_for::<AppliedLoad, _>(compute_applied_loads);
    ext.add_hydro_system_for::<HeldLoad, _>(compute_held_loads);
}

fn attach(input: &LinkInput<'_>, entity: &mut EntityWorldMut<'_>) -> bool {
    if input.loads.is_empty() {
        return false;
    }
    entity.insert(AppliedLoad { loads: input.loads.to_vec() });
    true
}

/// Prescribed loads active at the start of this step (`start <= t < end`).
fn compute_applied_loads(clock: Res<SimClock>, mut links: Query<(&AppliedLoad, &mut LinkWrench)>) {
    let t = clock.time();
    for (applied, mut wrench) in &mut links {
        for &(force, torque, start, end) in &applied.loads {
            if t >= start && t < end {
                wrench.add(ForceModelId::APPLIED, Wrench::new(force, torque));
            }
        }
    }
}

/// Every held load.
fn compute_held_loads(mut links: Query<(&HeldLoad, &mut LinkWrench)>) {
    for (held, mut wrench) in &mut links {
        wrench.add(ForceModelId::APPLIED, Wrench::new(held.force, held.torque));
    }
}

impl ModelParameters for AppliedLoad {
    fn parameters(&self) -> Vec<Parameter> {
        self.loads
            .iter()
            .flat_map(|(force, torque, start, end)| {
                [
                    Parameter::vector(format!("force from {start} s to {end} s, world frame"), *force, "N"),
                    Parameter::vector(format!("torque from {start} s to {end} s, world frame"), *torque, "N m"),
                ]
            })
            .collect()
    }
}
