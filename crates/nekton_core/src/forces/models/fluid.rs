//! MuJoCo's ellipsoid fluid model (`docs/physics.md` section 6): drag, Kutta and Magnus lift,
//! viscous and added-mass velocity terms. On a link whose spec gives it.

use super::super::builtin::{Builtin, LinkInput};
use super::body_velocity;
use crate::components::LinkState;
use crate::extensions::Extensions;
use crate::forces::{ForceModelId, ForceModelInfo, LinkWrench, ModelParameters, Parameter};
use crate::water::Water;
use bevy_ecs::prelude::{Component, EntityWorldMut, Query, Res};

/// The model's name in the table.
pub(crate) const NAME: &str = "fluid";

/// The model.
pub(crate) const MODEL: Builtin = Builtin { name: NAME, info, systems, attach };

/// MuJoCo's ellipsoid fluid model on a link (`docs/physics.md` section 6).
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct EllipsoidFluidModel(pub nekton_hydro::mujoco_fluid::EllipsoidFluid);

fn info() -> ForceModelInfo {
    ForceModelInfo::new(
        NAME,
        [240, 220, 40],
        true,
        "MuJoCo's ellipsoid fluid model: drag, Kutta and Magnus lift, viscous and added-mass velocity terms",
    )
    .with_parameters_of::<EllipsoidFluidModel>()
}

fn systems(ext: &mut Extensions) {
    ext.add_hydro_system_for::<EllipsoidFluidModel, _>(compute_ellipsoid_fluid);
}

fn attach(input: &LinkInput<'_>, entity: &mut EntityWorldMut<'_>) -> bool {
    let Some(fluid) = input.spec.fluid else { return false };
    entity.insert(EllipsoidFluidModel(fluid));
    true
}

/// MuJoCo's ellipsoid fluid model (its drag, lifts, viscous terms and added-mass velocity terms).
fn compute_ellipsoid_fluid(water: Res<Water>, mut links: Query<(&EllipsoidFluidModel, &LinkState, &mut LinkWrench)>) {
    for (fluid, state, mut wrench) in &mut links {
        let v = body_velocity(state, &water);
        wrench
            .add(ForceModelId::FLUID, fluid.0.wrench(water.density, water.viscosity, &v).rotated(state.rotation_f64()));
    }
}

impl ModelParameters for EllipsoidFluidModel {
    fn parameters(&self) -> Vec<Parameter> {
        let f = &self.0;
        vec![
            Parameter::vector("semi-axes", f.semi_axes(), "m"),
            Parameter::number("blunt", f.blunt, ""),
            Parameter::number("slender", f.slender, ""),
            Parameter::number("angular", f.angular, ""),
            Parameter::number("kutta", f.kutta, ""),
            Parameter::number("magnus", f.magnus, ""),
        ]
    }
}
