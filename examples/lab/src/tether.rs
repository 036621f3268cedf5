//! `tether`: the lab's own force model, an elastic line that moors a link to a fixed point of the
//! tank, as labs hold a robot on a tether or a load cell's line. Any link of any morphology opts
//! into it from its scene:
//!
//! ```ron
//! attach: [(model: "tether", links: ["ball"],
//!           params: (anchor: (0.0, 0.0, 0.5), rest_length: 0.2, stiffness: 10.0, damping: 0.0))],
//! ```
//!
//! The line runs from the anchor `a` (world frame, m) to the link's centre of mass `p`, moving at
//! `v`. With its length `l = |p - a|`, its direction `e = (p - a) / l`, its rest length `L_0` (m),
//! stiffness `k` (N/m) and damping `c` (N s/m), it pulls with
//!
//! ```text
//! F = -max(0, k (l - L_0) + c (v . e)) e      for l > L_0,
//! F = 0                                       for l <= L_0 (the line is slack),
//! ```
//!
//! at the centre of mass, so it makes no torque about it. A line pulls and never pushes: the
//! `max` keeps a fast-shortening damped line from pushing. Left out: the line's own mass, drag and
//! sag (a massless, straight line), and its bending.

use bevy_ecs::prelude::Component;
use nekton_scene::prelude::*;
use serde::Deserialize;

/// The model's name in the force-model table, entity paths and CSV headers.
pub const TETHER: &str = "tether";

/// The tether's entry in the force-model table: a brown line, drawn.
#[must_use]
pub fn tether_info() -> ForceModelInfo {
    ForceModelInfo::new(TETHER, [140, 90, 40], true, "the lab's elastic tether from a fixed anchor (examples/lab)")
        .with_parameters_of::<Tether>()
}

/// A link's tether: on the link's entity.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct Tether {
    /// Anchor, world frame, m.
    pub anchor: DVec3,
    /// Rest length `L_0`, m.
    pub rest_length: f64,
    /// Stiffness `k`, N/m.
    pub stiffness: f64,
    /// Damping `c`, N s/m.
    pub damping: f64,
}

impl Tether {
    /// The pull on a centre of mass at `position` moving at `velocity` (world frame), N.
    #[must_use]
    pub fn pull(&self, position: DVec3, velocity: DVec3) -> DVec3 {
        let line = position - self.anchor;
        let length = line.length();
        if length <= self.rest_length || length == 0.0 {
            return DVec3::ZERO;
        }
        let e = line / length;
        let tension = (self.stiffness * (length - self.rest_length) + self.damping * velocity.dot(e)).max(0.0);
        -tension * e
    }
}

impl ModelParameters for Tether {
    fn parameters(&self) -> Vec<Parameter> {
        vec![
            Parameter::vector("anchor, world frame", self.anchor, "m"),
            Parameter::number("rest length", self.rest_length, "m"),
            Parameter::number("stiffness", self.stiffness, "N/m"),
            Parameter::number("damping", self.damping, "N s/m"),
        ]
    }
}

/// The tether's wrench on its link this step: the pull at the centre of mass.
#[must_use]
pub fn tether_force(tether: &Tether, link: &LinkContext<'_>) -> Wrench {
    let force = tether.pull(link.state.position_f64(), link.state.linear_velocity.as_dvec3());
    Wrench::new(force, DVec3::ZERO)
}

/// The `params` of an `attach` entry of the tether.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TetherParams {
    anchor: (f64, f64, f64),
    rest_length: f64,
    stiffness: f64,
    #[serde(default)]
    damping: f64,
}

/// Reads the tether's scene entries.
pub struct TetherAttachment;

impl ForceAttachment for TetherAttachment {
    fn model(&self) -> &str {
        TETHER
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
                message: "a tether needs params: (anchor: (x, y, z), rest_length: m, stiffness: N/m)".to_owned(),
            });
        };
        let p: TetherParams = ctx.source.parse(raw)?;
        let c = ctx.checker(raw);
        let tether = Tether {
            anchor: c.rule("anchor", nekton_core::rules::coordinate(DVec3::from(p.anchor)))?,
            rest_length: c.non_negative("rest_length", p.rest_length)?,
            stiffness: c.positive("stiffness", p.stiffness)?,
            damping: c.non_negative("damping", p.damping)?,
        };
        Ok(ExtraForce::new(TETHER, tether))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LINE: Tether = Tether { anchor: DVec3::new(0.0, 0.0, 0.5), rest_length: 0.2, stiffness: 10.0, damping: 0.5 };

    #[test]
    fn a_stretched_line_pulls_toward_its_anchor() {
        // 0.3 m out along x, at rest: k (l - L_0) = 10 * 0.1 = 1 N toward the anchor.
        let pull = LINE.pull(DVec3::new(0.3, 0.0, 0.5), DVec3::ZERO);
        assert!((pull - DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-12, "{pull}");
        // Along (3, 4, 0) / 5 at l = 0.5: 10 * 0.3 = 3 N, that is (-1.8, -2.4, 0) N; moving out at
        // 0.2 m/s adds c v = 0.5 * 0.2 = 0.1 N: 3.1 N, (-1.86, -2.48, 0) N.
        let pull = LINE.pull(DVec3::new(0.3, 0.4, 0.5), DVec3::new(0.12, 0.16, 0.0));
        assert!((pull - DVec3::new(-1.86, -2.48, 0.0)).length() < 1e-12, "{pull}");
    }

    #[test]
    fn a_slack_line_pulls_nothing_and_a_line_never_pushes() {
        assert_eq!(LINE.pull(DVec3::new(0.1, 0.0, 0.5), DVec3::new(-1.0, 0.0, 0.0)), DVec3::ZERO);
        assert_eq!(LINE.pull(LINE.anchor, DVec3::ZERO), DVec3::ZERO);
        // Stretched by 1 cm (0.1 N) but shortening at 1 m/s (-0.5 N of damping): no push.
        assert_eq!(LINE.pull(DVec3::new(0.21, 0.0, 0.5), DVec3::new(-1.0, 0.0, 0.0)), DVec3::ZERO);
    }
}
