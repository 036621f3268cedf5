//! The `labriform` morphology: a body propelled by two rowing pectoral fins (paper 002's robot).
//!
//! ```ron
//! (name: "rower", morphology: "labriform",
//!  gait: Rowing(amplitude_deg: 100.0, frequency: 1.515, ratio: 3.0, start_deg: 50.0, mirror: true),
//!  params: (
//!      body: (length: 0.185, width: 0.06, mass: 0.65, axial_cd: 0.2, normal_cd: 1.0,
//!             yaw_damping: 1.52e-3, buoyancy_offset: 0.005),
//!      fin: (span: 0.05, area: 8.31e-4, mass: 0.00282, thickness: 0.002,
//!            mount: (0.04, 0.03, 0.0), law: Labriform, strips: 10),
//!      servo: (stiffness: 2.0, damping: 0.02, max_torque: 0.353, integral: 2.0, no_load_speed: 9.52),
//!  ))
//! ```
//!
//! What it builds:
//! - the body, a prolate spheroid of the given length and width, neutrally buoyant (volume =
//!   mass / rho; paper 002's 0.65 kg robot displaces only 0.349 kg as its spheroid, and its model
//!   is planar and neutral), with the added mass paper 002 uses (Lamb's factors on the body's own
//!   mass and I_z, its eqs. 27-29), quadratic drag (`axial_cd` on the frontal area, `normal_cd`
//!   on the side areas), the paper's yaw moment `M_D = -C_M r |r|` (`yaw_damping` = C_M), and its
//!   centre of buoyancy `buoyancy_offset` above its centre of mass. Paper 002's eq. 6 writes
//!   `M_D = -C_M w_Fin^2 sgn(w_Fin)` with a fin's rate, but its eq. 19 adds `M_D` to the body's
//!   yaw moment `M_bz` beside the body's own drag and lift (`F_D`, `F_L` of eq. 6 are the body's:
//!   they use the body's speed `|V_b|` and sideslip), and with Table II's `C_M = 1.52e-3` a fin's
//!   rate makes no physical sense: the scene's power stroke turns a fin at up to 16.6 rad/s
//!   (100 deg at 1.515 Hz with R_F = 3), where `C_M w^2 = 0.42 N m`, 35 times the blade
//!   elements' own drag moment about the shoulder (1/2 rho 3.4 w^2 c r^4/4 = 0.0122 N m) and more
//!   than the servo's stall torque, 0.353 N m. So `w_Fin` is read as the body's yaw rate `r`, the moment as the
//!   body's yaw damping (the fins' own resistance to turning is their blade elements');
//! - two fins, `fin_left` and `fin_right` (in that joint order: a mirrored gait turns the right
//!   one the other way), each a thin vertical plate whose span points out of the body's side from
//!   its root at `mount` (y mirrored for the right fin), on a servoed joint about the body's
//!   vertical axis at the root; each with rectangular blade elements of the given span and area
//!   and coefficient law, and flat-plate added mass normal to it (strip theory, Brennen's
//!   factor). The fin's concavity lives in its law (paper 002's is Deng's fit to a revolving
//!   wing) and in `cupped: (power: .., recovery: ..)` (optional): the law's coefficients times
//!   `power` where the water meets the fin's concave face, which leads in the power stroke (the
//!   face away from the fin's normal, which points forward at the joint's zero), and times
//!   `recovery` where it meets the convex face, in the recovery stroke.

use glam::DVec3;
use nekton_core::{DragLaw, JointKind, JointSpec, LinkSpec};
use nekton_hydro::Shape;
use nekton_hydro::added_mass::{Axis, LambFactors, PlateFactors, flat_plate_oriented, plate_basis};
use nekton_hydro::drag::QuadraticDrag;
use nekton_hydro::fin::{BladeFin, CoefficientLaw, Planform};
use nekton_scene::{
    Collected, Morphology, Plugin, PluginContext, Registry, RegistryError, RobotBody, SceneError, ServoSpec,
};
use ron::value::RawValue;
use serde::Deserialize;

/// The `labriform` morphology.
pub struct Labriform;

/// The plugin that registers the `labriform` morphology (paper 002's rower).
pub struct LabriformPlugin;

impl Plugin for LabriformPlugin {
    fn name(&self) -> &str {
        "labriform"
    }

    fn build(&self, registry: &mut Registry) -> Result<(), RegistryError> {
        registry.register_morphology(Labriform)?;
        Ok(())
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Params {
    body: Body,
    fin: FinParams,
    servo: ServoSpec,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Body {
    length: f64,
    width: f64,
    mass: f64,
    axial_cd: f64,
    normal_cd: f64,
    #[serde(default)]
    yaw_damping: f64,
    #[serde(default)]
    buoyancy_offset: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FinParams {
    span: f64,
    area: f64,
    mass: f64,
    #[serde(default = "thin")]
    thickness: f64,
    mount: (f64, f64, f64),
    law: Law,
    #[serde(default)]
    cupped: Option<Cupped>,
    #[serde(default = "ten")]
    strips: usize,
}

/// A cupped fin's factors on its law, by the face the water meets.
#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
struct Cupped {
    /// On the concave face, which leads in the power stroke.
    power: f64,
    /// On the convex face, which leads in the recovery stroke.
    recovery: f64,
}

fn thin() -> f64 {
    0.002
}
fn ten() -> usize {
    10
}

#[derive(Deserialize, Clone, Copy)]
enum Law {
    Labriform,
    LabriformAsPrinted,
    FlatPlate,
}

impl Morphology for Labriform {
    fn name(&self) -> &str {
        "labriform"
    }

    fn description(&self) -> &str {
        "a spheroidal body rowed by two pectoral fins on servos (paper 002)"
    }

    fn build(&self, params: &RawValue, ctx: &PluginContext<'_>) -> Result<RobotBody, SceneError> {
        let p: Params = ctx.source.parse(params)?;
        let c = ctx.checker(params);
        let b = &p.body;
        // Every parameter's error at once; a check that needs values already refused is skipped.
        let mut errors = Collected::new();
        let mut sizes_ok = true;
        for (field, value) in [
            ("length", b.length),
            ("width", b.width),
            ("mass", b.mass),
            ("axial_cd", b.axial_cd),
            ("normal_cd", b.normal_cd),
        ] {
            sizes_ok &= errors.take(c.positive(&format!("body.{field}"), value)).is_some();
        }
        // Lamb's prolate-spheroid factors need a body longer than wide (its eccentricity is real).
        if sizes_ok && b.width >= b.length {
            errors.take::<()>(Err(c.error(
                "body.width",
                format!("expected a width below the length {} m (a prolate spheroid), got {} m", b.length, b.width),
            )));
        } else if sizes_ok {
            let body_shape = Shape::Ellipsoid { semi_axes: DVec3::new(0.5 * b.length, 0.5 * b.width, 0.5 * b.width) };
            errors.take(c.rule("body", nekton_core::rules::shape(&body_shape).map_err(|(_, problem)| problem)));
        }
        errors.take(c.non_negative("body.yaw_damping", b.yaw_damping));
        errors.take(c.finite("body.buoyancy_offset", b.buoyancy_offset));
        let f = &p.fin;
        errors.take(c.rule("fin.mount", nekton_core::rules::coordinate(DVec3::new(f.mount.0, f.mount.1, f.mount.2))));
        for (field, value) in [("span", f.span), ("area", f.area), ("mass", f.mass), ("thickness", f.thickness)] {
            errors.take(c.positive(&format!("fin.{field}"), value));
        }
        errors.take(c.rule("fin.strips", nekton_core::rules::strips(f.strips)));
        if let Some(cup) = f.cupped {
            for (field, value) in [("power", cup.power), ("recovery", cup.recovery)] {
                let bound = nekton_core::rules::bounded_non_negative(value, nekton_core::rules::MAX_COEFFICIENT, "");
                errors.take(c.rule(&format!("fin.cupped.{field}"), bound));
            }
        }
        let servo = errors.take(p.servo.check(&c, "servo"));
        errors.finish()?;
        let Some(servo) = servo else { return Err(c.error("servo", "expected servo gains")) };
        let rho = ctx.water.density;

        let (a, r) = (0.5 * b.length, 0.5 * b.width);
        let body_shape = Shape::Ellipsoid { semi_axes: DVec3::new(a, r, r) };
        let inertia = body_shape.solid_inertia(b.mass);
        let mut drag = QuadraticDrag::from_coefficients(
            rho,
            DVec3::new(b.axial_cd, b.normal_cd, b.normal_cd),
            body_shape.projected_areas(),
        );
        drag.angular = DVec3::new(0.0, 0.0, b.yaw_damping);
        let body = LinkSpec::new("body", body_shape, b.mass)
            .neutral_in(rho)
            .with_buoyancy_offset(DVec3::new(0.0, 0.0, b.buoyancy_offset))
            .with_added_mass(
                LambFactors::prolate_spheroid(a, r).on_basis(b.mass, inertia.z),
                "Lamb's prolate-spheroid factors on the body's own mass and I_z (paper 002)",
            )
            .with_drag(vec![DragLaw::Quadratic(drag)]);

        let chord = f.area / f.span;
        let factors = PlateFactors::rectangle(f.span / chord);
        // A vertical plate: thin along x (its normal), span along y, chord along z.
        let fin_shape = Shape::Box { half_extents: DVec3::new(0.5 * f.thickness, 0.5 * f.span, 0.5 * chord) };
        let fin_added_mass = flat_plate_oriented(rho, chord, f.span, factors, Axis::X, Axis::Y)
            .expect("normal x and span y are different axes");
        let flat = match f.law {
            Law::Labriform => CoefficientLaw::Labriform,
            Law::LabriformAsPrinted => CoefficientLaw::LabriformAsPrinted,
            Law::FlatPlate => CoefficientLaw::FlatPlate { cn_max: 2.0, cd0: 0.02 },
        };
        // The power stroke moves the fin along minus its normal: the water meets its back face.
        let law = match f.cupped {
            Some(cup) => CoefficientLaw::Sided {
                front: Box::new(CoefficientLaw::Scaled { law: Box::new(flat.clone()), factor: cup.recovery }),
                back: Box::new(CoefficientLaw::Scaled { law: Box::new(flat), factor: cup.power }),
            },
            None => flat,
        };
        let mut links = vec![body];
        let mut joints = Vec::new();
        for (side, sign) in [("left", 1.0), ("right", -1.0)] {
            let span_axis = DVec3::new(0.0, sign, 0.0);
            let root = -span_axis * 0.5 * f.span;
            links.push(
                LinkSpec::new(format!("fin_{side}"), fin_shape, f.mass)
                    .neutral_in(rho)
                    .with_added_mass(fin_added_mass, plate_basis(&factors))
                    .with_fin(BladeFin::new(
                        &Planform::Rectangle { span: f.span, chord },
                        root,
                        span_axis,
                        DVec3::X,
                        law.clone(),
                        f.strips,
                    )),
            );
            joints.push(JointSpec {
                name: format!("shoulder_{side}"),
                parent: 0,
                child: links.len() - 1,
                kind: JointKind::Revolute { axis: DVec3::Z },
                parent_anchor: DVec3::new(f.mount.0, sign * f.mount.1.abs(), f.mount.2),
                child_anchor: root,
                servo: Some(servo),
                range: None,
                motor: None,
            });
        }
        Ok(RobotBody::new(links, joints))
    }
}

#[cfg(test)]
mod tests;
