//! Drag (`docs/physics.md` section 1): per-axis quadratic, lumped, slender-link, strips and
//! Stokes laws, summed, with the linearised implicit factor on the per-axis laws where asked. On a
//! link whose spec gives a drag law.

use super::super::builtin::{Builtin, LinkInput};
use super::body_velocity;
use crate::components::LinkState;
use crate::extensions::Extensions;
use crate::forces::{ForceModelId, ForceModelInfo, LinkWrench, ModelParameters, Parameter};
use crate::water::{SimClock, Water};
use bevy_ecs::prelude::{Component, EntityWorldMut, Query, Res};
use glam::DVec3;
use nekton_hydro::Wrench;
use nekton_hydro::drag::{
    DragStrip, QuadraticDrag, SlenderDrag, implicit_drag_factor, stokes_wrench, strip_drag_wrench,
};

/// The model's name in the table.
pub(crate) const NAME: &str = "drag";

/// The model.
pub(crate) const MODEL: Builtin = Builtin { name: NAME, info, systems, attach };

/// One drag law (`docs/physics.md` section 1).
#[derive(Clone, Debug, PartialEq)]
pub enum DragLaw {
    /// Per-axis quadratic drag (also paper 003's lumped form).
    Quadratic(QuadraticDrag),
    /// Kelasidi's slender-link drag.
    Slender(SlenderDrag),
    /// Drag by strips.
    Strips(Vec<DragStrip>),
    /// Stokes drag of a sphere of this radius, m.
    Stokes(f64),
}

/// Drag on a link: its laws, summed, and whether the linearised implicit factor is on.
#[derive(Component, Clone, Debug, PartialEq)]
pub struct Drag {
    /// The laws acting on the link.
    pub laws: Vec<DragLaw>,
    /// Mass on each body axis including added mass, kg, for the implicit factor.
    pub effective_mass: DVec3,
    /// Apply `F / (1 + 2 k |v| dt / m_eff)` per axis to the quadratic and slender laws.
    pub implicit: bool,
}

fn info() -> ForceModelInfo {
    ForceModelInfo::new(
        NAME,
        [230, 60, 50],
        true,
        "drag laws: per-axis quadratic, lumped, slender-link, strips, Stokes",
    )
    .with_parameters_of::<Drag>()
}

fn systems(ext: &mut Extensions) {
    ext.add_hydro_system_for::<Drag, _>(compute_drag);
}

fn attach(input: &LinkInput<'_>, entity: &mut EntityWorldMut<'_>) -> bool {
    let link = input.spec;
    if link.drag.is_empty() {
        return false;
    }
    entity.insert(Drag {
        laws: link.drag.clone(),
        effective_mass: DVec3::splat(link.mass) + link.added_mass.translational,
        implicit: link.implicit_drag,
    });
    true
}

/// Every drag law of the link, with the implicit factor on the per-axis laws where asked.
fn compute_drag(water: Res<Water>, clock: Res<SimClock>, mut links: Query<(&Drag, &LinkState, &mut LinkWrench)>) {
    for (drag, state, mut wrench) in &mut links {
        let v = body_velocity(state, &water);
        let mut body = Wrench::ZERO;
        for law in &drag.laws {
            body += match law {
                DragLaw::Quadratic(q) => {
                    let mut w = q.wrench(&v);
                    if drag.implicit {
                        w.force *= implicit_factors(q.linear, v.linear, clock.dt, drag.effective_mass);
                    }
                    w
                }
                DragLaw::Slender(s) => {
                    let mut w = s.wrench(&v);
                    if drag.implicit {
                        let k = DVec3::new(s.tangential, s.normal.0, s.normal.1);
                        w.force *= implicit_factors(k, v.linear, clock.dt, drag.effective_mass);
                    }
                    w
                }
                DragLaw::Strips(strips) => strip_drag_wrench(strips, &v),
                DragLaw::Stokes(radius) => stokes_wrench(water.viscosity, *radius, &v),
            };
        }
        wrench.add(ForceModelId::DRAG, body.rotated(state.rotation_f64()));
    }
}

fn implicit_factors(k: DVec3, v: DVec3, dt: f64, mass: DVec3) -> DVec3 {
    DVec3::new(
        implicit_drag_factor(k.x, v.x, dt, mass.x),
        implicit_drag_factor(k.y, v.y, dt, mass.y),
        implicit_drag_factor(k.z, v.z, dt, mass.z),
    )
}

impl ModelParameters for Drag {
    fn parameters(&self) -> Vec<Parameter> {
        let mut out = Vec::new();
        for law in &self.laws {
            match law {
                DragLaw::Quadratic(q) => {
                    out.push(Parameter::vector("quadratic k", q.linear, "kg/m"));
                    out.push(Parameter::vector("quadratic angular", q.angular, "kg m^2"));
                }
                DragLaw::Slender(s) => {
                    out.push(Parameter::number("slender c_t", s.tangential, "kg/m"));
                    out.push(Parameter::number("slender c_n,y", s.normal.0, "kg/m"));
                    out.push(Parameter::number("slender c_n,z", s.normal.1, "kg/m"));
                }
                DragLaw::Strips(strips) => out.push(Parameter::number("strips", strips.len() as f64, "")),
                DragLaw::Stokes(r) => out.push(Parameter::number("Stokes radius", *r, "m")),
            }
        }
        out.push(Parameter::text("implicit factor", if self.implicit { "on" } else { "off" }));
        out
    }
}
