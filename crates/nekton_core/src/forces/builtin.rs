//! The built-in force models' table entries and what `nekton inspect` shows of each.
//!
//! They register, in this order, through the same [`Extensions`](crate::Extensions) API a plugin
//! uses, so that their ids are the constants of [`ForceModelId`].

use super::components::{AddedMass, AppliedLoad, Drag, DragLaw, EllipsoidFluidModel, Fin, TrailingEdge};
use super::table::{ForceModelInfo, ModelParameters, Parameter};
use crate::components::JointServo;
use crate::prescribed::PrescribedLink;
use bevy_ecs::world::EntityRef;
use nekton_hydro::fin::CoefficientLaw;

/// The built-in models, in id order ([`ForceModelId::WEIGHT`](super::ForceModelId::WEIGHT) first).
pub(crate) fn builtin_models() -> [ForceModelInfo; 10] {
    [
        // Weight and buoyancy read the link's mass, volume and centre of buoyancy, which `inspect`
        // shows with the link's mass properties.
        ForceModelInfo::new("weight", [150, 150, 150], false, "weight m g at the centre of mass, on the true mass"),
        ForceModelInfo::new("buoyancy", [120, 190, 255], false, "buoyancy rho V g, upward, at the centre of buoyancy"),
        ForceModelInfo::new(
            "drag",
            [230, 60, 50],
            true,
            "drag laws: per-axis quadratic, lumped, slender-link, strips, Stokes",
        )
        .with_parameters_of::<Drag>(),
        ForceModelInfo::new(
            "added_mass",
            [170, 90, 230],
            true,
            "Kirchhoff's added-mass force: the anisotropic rest implicit in joint space in impulse form, the Munk moment explicit",
        )
        .with_parameter_reader(added_mass_application),
        ForceModelInfo::new("actuator", [90, 90, 110], true, "servo torques on a joint's child and parent links")
            .with_parameters_of::<JointServo>(),
        ForceModelInfo::new("applied", [0, 190, 190], true, "prescribed external loads, on between two times")
            .with_parameters_of::<AppliedLoad>(),
        ForceModelInfo::new("reactive", [255, 150, 30], true, "Lighthill's trailing-edge force at the body's tip")
            .with_parameters_of::<TrailingEdge>(),
        ForceModelInfo::new("lift", [40, 200, 70], true, "blade-element fin: the lift of every strip")
            .with_parameters_of::<Fin>(),
        ForceModelInfo::new("fin_drag", [255, 120, 200], true, "blade-element fin: the drag of every strip"),
        ForceModelInfo::new(
            "fluid",
            [240, 220, 40],
            true,
            "MuJoCo's ellipsoid fluid model: drag, Kutta and Magnus lift, viscous and added-mass velocity terms",
        )
        .with_parameters_of::<EllipsoidFluidModel>(),
    ]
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

/// How the engine applies a link's added mass (its matrices are among the link's mass
/// properties in `inspect`).
fn added_mass_application(entity: &EntityRef<'_>) -> Vec<Parameter> {
    let Some(added) = entity.get::<AddedMass>() else { return Vec::new() };
    let how = if entity.contains::<PrescribedLink>() {
        "the whole Kirchhoff force, from the prescribed motion"
    } else if added.matrices.rest() == nekton_hydro::AddedMassMatrices::ZERO {
        "isotropic: all of it in rapier's mass properties"
    } else {
        "isotropic part in rapier's mass properties, anisotropic rest (and force-moment coupling) implicit in joint space (impulse form), Munk moment explicit"
    };
    vec![Parameter::text("applied as", how)]
}

impl ModelParameters for JointServo {
    fn parameters(&self) -> Vec<Parameter> {
        let g = self.0;
        vec![
            Parameter::number("stiffness", g.stiffness, "N m/rad"),
            Parameter::number("damping", g.damping, "N m s/rad"),
            Parameter::number("max torque", g.max_torque, "N m"),
            Parameter::number("integral", g.integral, "N m/(rad s)"),
            match g.no_load_speed {
                Some(speed) => Parameter::number("no-load speed", speed, "rad/s"),
                None => Parameter::text("no-load speed", "none (torque limit only)"),
            },
            Parameter::number("rotor inertia", g.rotor_inertia, "kg m^2"),
            Parameter::number("deadband", g.deadband, "rad"),
        ]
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

impl ModelParameters for TrailingEdge {
    fn parameters(&self) -> Vec<Parameter> {
        vec![
            Parameter::number("added mass per length m", self.added_mass_per_length, "kg/m"),
            Parameter::vector("tip", self.tip, "m"),
        ]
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
