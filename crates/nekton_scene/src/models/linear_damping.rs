//! `linear_damping`: a diagonal linear damping on a link, body frame (`docs/physics.md` section
//! 1.7): `F = -D_v v`, `T = -D_w omega`, with `v`, `omega` the link's velocity relative to the
//! water and its angular velocity (the linear part `D` of a vehicle's damping matrix in Fossen
//! 2011). Any link of any morphology opts into it:
//!
//! ```ron
//! attach: [(model: "linear_damping", links: ["hull"],
//!           params: (linear: (12.0, 20.0, 20.0), angular: (0.5, 0.8, 0.8)))],
//! ```
//!
//! It is explicit: stable while `D dt / m_eff` stays under 2 on each axis (`m_eff` the mass with
//! its added mass; a larger damping diverges at the first steps, and the run stops naming the
//! link).

use crate::attach::ForceAttachment;
use crate::context::PluginContext;
use crate::error::SceneError;
use bevy_ecs::prelude::Component;
use glam::DVec3;
use nekton_core::hydro::Wrench;
use nekton_core::hydro::drag::linear_damping_wrench;
use nekton_core::{ExtraForce, ForceModelInfo, LinkContext, LinkSpec, ModelParameters, Parameter, rules};
use ron::value::RawValue;
use serde::Deserialize;

/// The model's name in the table.
pub(crate) const NAME: &str = "linear_damping";

/// Largest damping coefficient, N s/m or N m s/rad: what stops a 100 t link (the heaviest,
/// `rules::MAX_MASS`) in 0.1 s.
const MAX_DAMPING: f64 = 1.0e6;

/// The table row: a blue arrow, drawn.
pub(crate) fn info() -> ForceModelInfo {
    ForceModelInfo::new(NAME, [70, 110, 220], true, "linear damping -D v, -D_w omega, diagonal in the body frame")
        .with_parameters_of::<LinearDamping>()
}

/// A link's linear damping: on the link's entity.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct LinearDamping {
    /// `D_v` on the body axes, N s/m.
    pub linear: DVec3,
    /// `D_w` on the body axes, N m s/rad.
    pub angular: DVec3,
}

impl ModelParameters for LinearDamping {
    fn parameters(&self) -> Vec<Parameter> {
        vec![Parameter::vector("D_v", self.linear, "N s/m"), Parameter::vector("D_w", self.angular, "N m s/rad")]
    }
}

/// The damping's wrench on its link this step, rotated into the world frame.
pub(crate) fn force(damping: &LinearDamping, link: &LinkContext<'_>) -> Wrench {
    linear_damping_wrench(damping.linear, damping.angular, &link.velocity).rotated(link.state.rotation_f64())
}

/// The `params` of an `attach` entry.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Params {
    #[serde(default)]
    linear: (f64, f64, f64),
    #[serde(default)]
    angular: (f64, f64, f64),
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
        _link: &LinkSpec,
        ctx: &PluginContext<'_>,
    ) -> Result<ExtraForce, SceneError> {
        let Some(raw) = params else {
            return Err(SceneError::Invalid {
                location: ctx.source.location_at(0),
                field: ctx.path.clone(),
                message: "linear damping needs params: (linear: (x, y, z) N s/m, angular: (x, y, z) N m s/rad)"
                    .to_owned(),
            });
        };
        let p: Params = ctx.source.parse(raw)?;
        let c = ctx.checker(raw);
        let coefficient = |key: &str, v: (f64, f64, f64), unit: &'static str| {
            c.rule(key, rules::bounded_non_negative_vector(DVec3::from(v), MAX_DAMPING, unit))
        };
        let damping = LinearDamping {
            linear: coefficient("linear", p.linear, "N s/m")?,
            angular: coefficient("angular", p.angular, "N m s/rad")?,
        };
        Ok(ExtraForce::new(NAME, damping))
    }
}
