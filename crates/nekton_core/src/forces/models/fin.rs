//! Blade-element fins (`docs/physics.md` section 3): two models of the table, the lift and the
//! drag of every strip, computed by one system. On a link whose spec gives a fin.

use super::super::builtin::{Builtin, LinkInput};
use super::{body_velocity, deployed};
use crate::components::LinkState;
use crate::control::Deployable;
use crate::extensions::Extensions;
use crate::forces::{ForceModelId, ForceModelInfo, LinkWrench, ModelParameters, Parameter};
use crate::water::Water;
use bevy_ecs::prelude::{Component, EntityWorldMut, Query, Res};
use nekton_hydro::fin::CoefficientLaw;

/// The lift model's name in the table.
pub(crate) const LIFT_NAME: &str = "lift";

/// The drag model's name in the table.
pub(crate) const DRAG_NAME: &str = "fin_drag";

/// The strips' lift (and the one system of both models).
pub(crate) const LIFT: Builtin = Builtin { name: LIFT_NAME, info: lift_info, systems, attach };

/// The strips' drag (its wrench comes from the lift's system).
pub(crate) const DRAG: Builtin = Builtin { name: DRAG_NAME, info: drag_info, systems: no_systems, attach: has_fin };

/// A blade-element fin on a link (`docs/physics.md` section 3).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct Fin(pub nekton_hydro::fin::BladeFin);

fn lift_info() -> ForceModelInfo {
    ForceModelInfo::new(LIFT_NAME, [40, 200, 70], true, "blade-element fin: the lift of every strip")
        .with_parameters_of::<Fin>()
}

fn drag_info() -> ForceModelInfo {
    ForceModelInfo::new(DRAG_NAME, [255, 120, 200], true, "blade-element fin: the drag of every strip")
}

fn systems(ext: &mut Extensions) {
    ext.add_hydro_system_for::<Fin, _>(compute_fins);
}

fn no_systems(_: &mut Extensions) {}

fn attach(input: &LinkInput<'_>, entity: &mut EntityWorldMut<'_>) -> bool {
    let Some(fin) = &input.spec.fin else { return false };
    entity.insert(Fin(fin.clone()));
    true
}

fn has_fin(input: &LinkInput<'_>, _: &mut EntityWorldMut<'_>) -> bool {
    input.spec.fin.is_some()
}

/// Every blade-element fin's lift and drag, strip by strip, from the link's velocity relative to
/// the water (its own rotation included).
fn compute_fins(water: Res<Water>, mut links: Query<(&Fin, &LinkState, &mut LinkWrench, Option<&Deployable>)>) {
    for (fin, state, mut wrench, deployable) in &mut links {
        let v = body_velocity(state, &water);
        let forces = fin.0.forces(water.density, &v);
        let (rotation, share) = (state.rotation_f64(), deployed(deployable));
        wrench.add(ForceModelId::LIFT, forces.lift.rotated(rotation).scaled(share));
        wrench.add(ForceModelId::FIN_DRAG, forces.drag.rotated(rotation).scaled(share));
    }
}

/// A fin law as the model table names it.
fn law_name(law: &CoefficientLaw) -> String {
    match law {
        CoefficientLaw::FlatPlate { cn_max, cd0 } => format!("flat plate, C_N,max = {cn_max}, C_D0 = {cd0}"),
        CoefficientLaw::ThinAirfoil { aspect_ratio, .. } => format!("thin airfoil, AR = {aspect_ratio}"),
        CoefficientLaw::Labriform => "labriform (Deng's normal/tangential fit)".to_owned(),
        CoefficientLaw::LabriformAsPrinted => "labriform as printed (paper 002, eq. 21)".to_owned(),
        CoefficientLaw::Table(rows) => format!("table of {} rows", rows.len()),
        CoefficientLaw::Sided { front, back } => {
            format!("front face: {}; back face: {}", law_name(front), law_name(back))
        }
        CoefficientLaw::Scaled { law, factor } => format!("{factor} x {}", law_name(law)),
    }
}

impl ModelParameters for Fin {
    fn parameters(&self) -> Vec<Parameter> {
        let fin = &self.0;
        let law = law_name(&fin.law);
        vec![
            Parameter::text("law", law),
            Parameter::number("strips", fin.strips.len() as f64, ""),
            Parameter::number("area", fin.strips.iter().map(|s| s.area).sum(), "m^2"),
            Parameter::vector("normal", fin.normal, ""),
            Parameter::vector("span axis", fin.span_axis, ""),
        ]
    }
}
