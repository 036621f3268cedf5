//! Lighthill's reactive force at the trailing edge (`docs/physics.md` section 4). On the link
//! whose spec gives its trailing edge's added mass per length.

use super::super::builtin::{Builtin, LinkInput};
use super::deployed;
use crate::components::LinkState;
use crate::control::Deployable;
use crate::extensions::Extensions;
use crate::forces::{ForceModelId, ForceModelInfo, LinkWrench, ModelParameters, Parameter};
use crate::water::Water;
use bevy_ecs::prelude::{Component, EntityWorldMut, Query, Res};
use glam::DVec3;
use nekton_hydro::Wrench;
use nekton_hydro::reactive::trailing_edge_force;

/// The model's name in the table.
pub(crate) const NAME: &str = "reactive";

/// The model.
pub(crate) const MODEL: Builtin = Builtin { name: NAME, info, systems, attach };

/// Lighthill's trailing-edge force on the link that ends the body (`docs/physics.md` section 4):
/// `F_TE = -m w u n + 1/2 m w^2 t` at the tip, `t` the link's x axis (head-ward), `n` its y axis.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct TrailingEdge {
    /// Lateral added mass per unit length at the trailing edge, kg/m.
    pub added_mass_per_length: f64,
    /// The tip in the link's frame, m.
    pub tip: DVec3,
}

fn info() -> ForceModelInfo {
    ForceModelInfo::new(NAME, [255, 150, 30], true, "Lighthill's trailing-edge force at the body's tip")
        .with_parameters_of::<TrailingEdge>()
}

fn systems(ext: &mut Extensions) {
    ext.add_hydro_system_for::<TrailingEdge, _>(compute_trailing_edge);
}

fn attach(input: &LinkInput<'_>, entity: &mut EntityWorldMut<'_>) -> bool {
    let link = input.spec;
    let Some(m) = link.trailing_edge else { return false };
    entity.insert(TrailingEdge { added_mass_per_length: m, tip: DVec3::new(-link.shape.half_extents().x, 0.0, 0.0) });
    true
}

/// Lighthill's trailing-edge force at the tip of the link that ends the body, from the tip's
/// velocity relative to the water.
fn compute_trailing_edge(
    water: Res<Water>,
    mut links: Query<(&TrailingEdge, &LinkState, &mut LinkWrench, Option<&Deployable>)>,
) {
    for (edge, state, mut wrench, deployable) in &mut links {
        let rotation = state.rotation_f64();
        let offset = rotation * edge.tip;
        let velocity =
            state.linear_velocity.as_dvec3() + state.angular_velocity.as_dvec3().cross(offset) - water.current;
        let force = trailing_edge_force(edge.added_mass_per_length, velocity, rotation * DVec3::X, rotation * DVec3::Y);
        wrench.add(ForceModelId::REACTIVE, Wrench::force_at(force, offset).scaled(deployed(deployable)));
    }
}

impl ModelParameters for TrailingEdge {
    fn parameters(&self) -> Vec<Parameter> {
        vec![
            Parameter::number("added mass per length m", self.added_mass_per_length, "kg/m"),
            Parameter::vector("tip", self.tip, "m"),
        ]
    }
}
