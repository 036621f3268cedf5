//! `inertia_box`: MuJoCo's inertia-box fluid model on a link (`docs/physics.md` section 6.1): the
//! box of the link's own mass and principal moments, pushed back by viscous and quadratic drag
//! and torque in the scene's water (its density and viscosity). What a MuJoCo model whose
//! `<option>` sets a density or a viscosity puts on each of its bodies; any link of any
//! morphology opts into it:
//!
//! ```ron
//! attach: [(model: "inertia_box", links: ["torso", "mid", "back"])],
//! ```
//!
//! It takes no parameters (the box comes from the link's `mass` and `inertia`), carries no added
//! mass (MuJoCo's model has none: a link that should match MuJoCo says `added_mass: Off`) and is
//! explicit.

use crate::attach::ForceAttachment;
use crate::context::PluginContext;
use crate::error::SceneError;
use bevy_ecs::prelude::Component;
use nekton_core::hydro::Wrench;
use nekton_core::hydro::inertia_box::InertiaBox;
use nekton_core::{ExtraForce, ForceModelInfo, LinkContext, LinkSpec, ModelParameters, Parameter};
use ron::value::RawValue;

/// The model's name in the table.
pub(crate) const NAME: &str = "inertia_box";

/// The table row: a sand-coloured arrow, drawn.
pub(crate) fn info() -> ForceModelInfo {
    ForceModelInfo::new(
        NAME,
        [200, 170, 90],
        true,
        "MuJoCo's inertia-box model: viscous and quadratic drag of the equivalent box",
    )
    .with_parameters_of::<InertiaBoxModel>()
}

/// A link's equivalent box: on the link's entity.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct InertiaBoxModel(pub InertiaBox);

impl ModelParameters for InertiaBoxModel {
    fn parameters(&self) -> Vec<Parameter> {
        vec![Parameter::vector("box sides", self.0.sides(), "m")]
    }
}

/// The box's wrench on its link this step, rotated into the world frame.
pub(crate) fn force(model: &InertiaBoxModel, link: &LinkContext<'_>) -> Wrench {
    model.0.wrench(link.water.density, link.water.viscosity, &link.velocity).rotated(link.state.rotation_f64())
}

/// MuJoCo's inertia-box model on a link of this mass and principal inertia (kg, kg m^2): what
/// `attach: [(model: "inertia_box", ...)]` puts on a link, for a morphology that puts it there
/// itself (the `mjcf` import, on the bodies its file's water reaches).
#[must_use]
pub fn inertia_box_force(mass: f64, inertia: glam::DVec3) -> ExtraForce {
    ExtraForce::new(NAME, InertiaBoxModel(InertiaBox::from_inertia(mass, inertia)))
}

/// Reads the model's scene entries.
pub(crate) struct Attachment;

impl ForceAttachment for Attachment {
    fn model(&self) -> &str {
        NAME
    }

    fn attach(
        &self,
        params: Option<&RawValue>,
        link: &LinkSpec,
        ctx: &PluginContext<'_>,
    ) -> Result<ExtraForce, SceneError> {
        if let Some(raw) = params {
            return Err(SceneError::Invalid {
                location: ctx.source.location_of(raw),
                field: ctx.path.clone(),
                message: "the inertia-box model takes no params: its box comes from the link's mass and inertia"
                    .to_owned(),
            });
        }
        Ok(inertia_box_force(link.mass, link.inertia))
    }
}
