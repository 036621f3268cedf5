//! The `fish` morphology: an N-link body-caudal-fin swimmer (carangiform, anguilliform,
//! thunniform) from its link lengths and masses, with a caudal fin at the end.
//!
//! ```ron
//! (name: "fish", morphology: "fish", pose: (position: (0.0, 0.0, 0.5)),
//!  gait: BodyWave(c1: 0.05, c2: 0.75, wavelength: 0.4, frequency: 1.0, fitting: RigidBody),
//!  params: (
//!      head: (length: 0.20, mass: 0.18, width: 0.04, depth: 0.08),
//!      segments: [(length: 0.10, mass: 0.07, width: 0.03, depth: 0.06),
//!                 (length: 0.07, mass: 0.03, width: 0.015, depth: 0.03)],
//!      caudal_fin: (chord: 0.03, span: 0.08, thickness: 0.002, mass: 0.02),
//!      drag: (axial: 0.2, normal: 1.0, fin_normal: 1.2, fin_in_plane: 0.02),
//!      servo: (stiffness: 5.0, damping: 0.05, max_torque: 1.0),
//!      buoyancy_offset: 0.01,
//!      pectoral_fins: (span: 0.06, chord: 0.04, mass: 0.01, mount: (0.03, 0.02, 0.0)),  // optional
//!  ))
//! ```
//!
//! What it builds, head first, every link neutrally buoyant (volume = mass / rho: a robot fish is
//! trimmed neutral) with the centroidal inertia of its shape, and its centre of buoyancy
//! `buoyancy_offset` above its centre of mass (fins excepted; default 0), which is what keeps a
//! body moving forward from pitching over under the Munk moment:
//! - the head: an ellipsoid of the given length, width and depth, with its own added mass
//!   (ellipsoid integrals) and quadratic drag: `axial` on its frontal area, `normal` on its side
//!   areas;
//! - each segment: an ellipsoid joined to the one ahead by a yaw joint with a servo, with
//!   Lighthill's lateral added mass (`pi/4 rho depth^2` per unit length across, `pi/4 rho width^2`
//!   for vertical motion) and the same drag;
//! - the caudal fin: a vertical flat plate (chord along the body, span vertical) on a yaw joint
//!   with a servo, with plate added mass (strip theory, Brennen's factor), quadratic drag
//!   (`fin_normal` across it, `fin_in_plane` along it), and Lighthill's trailing-edge force at its
//!   tip with `m = pi/4 rho span^2`. The two use different added masses on purpose: the plate's
//!   (`k pi rho s^2 l / 4`, `s`, `l` the shorter and longer of chord and span) is the fin's own
//!   acceleration reaction, and a caudal fin taller than it is long (span 0.08 m against chord
//!   0.03 m in paper 000's scene) is not slender along the body, so strip theory across its chord
//!   with Brennen's finite-span factor is the better estimate; for a fin longer than tall it is
//!   `k pi/4 rho span^2 chord`, Lighthill's sections up to `k`. The trailing-edge force is the
//!   momentum the wake carries off at the tail's edge, whose section depth is the span, so
//!   Lighthill's `pi/4 rho s^2` of that edge is the one his theory uses (docs/physics.md 4.3);
//! - optionally a pair of pectoral fins on the head (`pectoral_fins`): horizontal plates on
//!   servoed pitch joints (after the body's joints in the joint order, so that a body-wave gait
//!   holds them at zero), with flat-plate blade elements (`cn_max`, default 1.2) and plate added
//!   mass.

use glam::DVec3;
use nekton_core::gait::PdGains;
use nekton_core::{DragLaw, JointKind, JointSpec, LinkSpec};
use nekton_hydro::added_mass::Axis;
use nekton_hydro::drag::QuadraticDrag;
use nekton_hydro::fin::{BladeFin, CoefficientLaw, Planform};
use nekton_hydro::{Shape, added_mass, reactive};
use nekton_scene::{
    Checker, Collected, Morphology, Plugin, PluginContext, Registry, RegistryError, RobotBody, SceneError, ServoSpec,
};
use ron::value::RawValue;
use serde::Deserialize;

/// The `fish` morphology.
pub struct Fish;

/// The plugin that registers the `fish` morphology (paper 000's BCF swimmers).
pub struct FishPlugin;

impl Plugin for FishPlugin {
    fn name(&self) -> &str {
        "fish"
    }

    fn build(&self, registry: &mut Registry) -> Result<(), RegistryError> {
        registry.register_morphology(Fish)?;
        Ok(())
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FishParams {
    head: Section,
    segments: Vec<Section>,
    caudal_fin: Fin,
    drag: DragCoefficients,
    servo: ServoSpec,
    #[serde(default)]
    buoyancy_offset: f64,
    #[serde(default)]
    pectoral_fins: Option<Pectorals>,
}

/// A pair of pectoral fins on the head: horizontal plates whose span points out of the body's
/// sides from roots at `mount` (y mirrored for the right fin), on servoed joints about the
/// body's lateral axis (pitch), with blade elements of the flat-plate law.
#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
struct Pectorals {
    span: f64,
    chord: f64,
    mass: f64,
    mount: (f64, f64, f64),
    #[serde(default = "plate_cn")]
    cn_max: f64,
}

fn plate_cn() -> f64 {
    1.2
}

#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
struct Section {
    length: f64,
    mass: f64,
    width: f64,
    depth: f64,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
struct Fin {
    chord: f64,
    span: f64,
    #[serde(default = "thin")]
    thickness: f64,
    mass: f64,
}

fn thin() -> f64 {
    0.002
}

#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
struct DragCoefficients {
    axial: f64,
    normal: f64,
    fin_normal: f64,
    #[serde(default = "skin")]
    fin_in_plane: f64,
}

fn skin() -> f64 {
    0.02
}

impl Morphology for Fish {
    fn name(&self) -> &str {
        "fish"
    }

    fn description(&self) -> &str {
        "N-link body-caudal-fin swimmer: head, segments on yaw servos, caudal fin with Lighthill's tail force"
    }

    fn build(&self, params: &RawValue, ctx: &PluginContext<'_>) -> Result<RobotBody, SceneError> {
        let p: FishParams = ctx.source.parse(params)?;
        let c = ctx.checker(params);
        let mut errors = Collected::new();
        p.check(&c, &mut errors);
        let servo = errors.take(p.servo.check(&c, "servo"));
        if let Some(pec) = p.pectoral_fins {
            for (field, value) in [("span", pec.span), ("chord", pec.chord), ("mass", pec.mass), ("cn_max", pec.cn_max)]
            {
                errors.take(c.positive(&format!("pectoral_fins.{field}"), value));
            }
            errors.take(c.rule(
                "pectoral_fins.mount",
                nekton_core::rules::coordinate(DVec3::new(pec.mount.0, pec.mount.1, pec.mount.2)),
            ));
        }
        errors.finish()?;
        let Some(servo) = servo else { return Err(c.error("servo", "expected servo gains")) };
        let rho = ctx.water.density;
        let mut links = p.body_links(rho);
        links.push(p.caudal_fin_link(rho));
        let mut joints = body_joints(&links, servo);
        if let Some(pec) = p.pectoral_fins {
            pec.add_to(&mut links, &mut joints, (rho, p.caudal_fin.thickness, p.drag.fin_in_plane), servo);
        }
        Ok(RobotBody::new(links, joints))
    }
}

impl FishParams {
    /// The head and the segments, with where each is written (`head`, `segments[i]`).
    fn sections(&self) -> Vec<(String, Section)> {
        let mut sections = vec![("head".to_owned(), self.head)];
        sections.extend(self.segments.iter().enumerate().map(|(i, s)| (format!("segments[{i}]"), *s)));
        sections
    }

    /// The fish's own parameters: sizes, masses and drag coefficients positive, the offset finite;
    /// every error kept in `errors` (a section's shape is checked once its sizes pass).
    fn check(&self, c: &Checker<'_>, errors: &mut Collected) {
        for (path, s) in &self.sections() {
            let mut sizes_ok = true;
            for (field, value) in [("length", s.length), ("mass", s.mass), ("width", s.width), ("depth", s.depth)] {
                sizes_ok &= errors.take(c.positive(&format!("{path}.{field}"), value)).is_some();
            }
            // The section's ellipsoid, as the engine holds it (sizes in f32, not too slender),
            // before its added-mass integrals are taken.
            if sizes_ok {
                let shape = Shape::Ellipsoid { semi_axes: DVec3::new(s.length, s.width, s.depth) * 0.5 };
                errors.take(c.rule(path, nekton_core::rules::shape(&shape).map_err(|(_, problem)| problem)));
            }
        }
        let fin = self.caudal_fin;
        for (field, value) in
            [("chord", fin.chord), ("span", fin.span), ("thickness", fin.thickness), ("mass", fin.mass)]
        {
            errors.take(c.positive(&format!("caudal_fin.{field}"), value));
        }
        let d = self.drag;
        for (field, value) in
            [("axial", d.axial), ("normal", d.normal), ("fin_normal", d.fin_normal), ("fin_in_plane", d.fin_in_plane)]
        {
            errors.take(c.positive(&format!("drag.{field}"), value));
        }
        errors.take(c.finite("buoyancy_offset", self.buoyancy_offset));
    }

    /// The head (its ellipsoid's own added mass) and the segments (Lighthill's lateral added
    /// mass), each an ellipsoid with the body's drag.
    fn body_links(&self, rho: f64) -> Vec<LinkSpec> {
        let d = self.drag;
        self.sections()
            .iter()
            .enumerate()
            .map(|(i, (_, s))| {
                let shape = Shape::Ellipsoid { semi_axes: DVec3::new(s.length, s.width, s.depth) * 0.5 };
                let (added, basis) = if i == 0 {
                    (
                        added_mass::for_shape(rho, &shape),
                        "general-ellipsoid integrals on the displaced water (the head)".to_owned(),
                    )
                } else {
                    (
                        reactive::lateral_strip_added_mass(rho, s.length, (s.depth, s.depth), (s.width, s.width)),
                        format!("Lighthill's lateral added mass, depth {} m, width {} m", s.depth, s.width),
                    )
                };
                let areas = shape.projected_areas();
                let name = if i == 0 { "head".to_owned() } else { format!("segment{i}") };
                LinkSpec::new(name, shape, s.mass)
                    .neutral_in(rho)
                    .with_buoyancy_offset(DVec3::new(0.0, 0.0, self.buoyancy_offset))
                    .with_added_mass(added, basis)
                    .with_drag(vec![DragLaw::Quadratic(QuadraticDrag::from_coefficients(
                        rho,
                        DVec3::new(d.axial, d.normal, d.normal),
                        areas,
                    ))])
            })
            .collect()
    }

    /// The caudal fin: a vertical plate with plate added mass, its drag (implicit: a light link),
    /// and Lighthill's trailing-edge force at its tip.
    fn caudal_fin_link(&self, rho: f64) -> LinkSpec {
        let (fin, d) = (self.caudal_fin, self.drag);
        let fin_shape = Shape::Plate { chord: fin.chord, span: fin.span, thickness: fin.thickness };
        let factors = added_mass::PlateFactors::rectangle(fin.span / fin.chord);
        LinkSpec::new("caudal_fin", fin_shape, fin.mass)
            .neutral_in(rho)
            .with_added_mass(
                added_mass::flat_plate(rho, fin.chord, fin.span, factors),
                added_mass::plate_basis(&factors),
            )
            .with_drag(vec![DragLaw::Quadratic(QuadraticDrag::from_coefficients(
                rho,
                DVec3::new(d.fin_in_plane, d.fin_normal, d.fin_in_plane),
                fin_shape.projected_areas(),
            ))])
            .with_implicit_drag(true)
            .with_trailing_edge(reactive::section_added_mass(rho, fin.span))
    }
}

/// A servoed yaw joint between each link of the body and the next, end to end.
fn body_joints(links: &[LinkSpec], servo: PdGains) -> Vec<JointSpec> {
    let half_lengths: Vec<f64> = links.iter().map(|l| l.shape.half_extents().x).collect();
    (1..links.len())
        .map(|i| JointSpec {
            name: format!("j{i}"),
            parent: i - 1,
            child: i,
            kind: JointKind::Revolute { axis: DVec3::Z },
            parent_anchor: DVec3::new(-half_lengths[i - 1], 0.0, 0.0),
            child_anchor: DVec3::new(half_lengths[i], 0.0, 0.0),
            servo: Some(servo),
            range: None,
            motor: None,
        })
        .collect()
}

impl Pectorals {
    /// The two fins on the head, after the body's links and joints: horizontal plates (chord x,
    /// span y, thin along their normal z) on servoed pitch joints, with plate added mass and
    /// flat-plate blade elements. `(rho, thickness, cd0)`: the water's density, the plates'
    /// thickness (the caudal fin's) and their in-plane drag.
    fn add_to(
        &self,
        links: &mut Vec<LinkSpec>,
        joints: &mut Vec<JointSpec>,
        (rho, thickness, cd0): (f64, f64, f64),
        servo: PdGains,
    ) {
        let shape = Shape::Box { half_extents: DVec3::new(0.5 * self.chord, 0.5 * self.span, 0.5 * thickness) };
        let factors = added_mass::PlateFactors::rectangle(self.span / self.chord);
        let added = added_mass::flat_plate_oriented(rho, self.chord, self.span, factors, Axis::Z, Axis::Y)
            .expect("normal z and span y are different axes");
        for (side, sign) in [("left", 1.0), ("right", -1.0)] {
            let span_axis = DVec3::new(0.0, sign, 0.0);
            let root = -span_axis * 0.5 * self.span;
            links.push(
                LinkSpec::new(format!("pectoral_{side}"), shape, self.mass)
                    .neutral_in(rho)
                    .with_added_mass(added, added_mass::plate_basis(&factors))
                    .with_fin(BladeFin::new(
                        &Planform::Rectangle { span: self.span, chord: self.chord },
                        root,
                        span_axis,
                        DVec3::Z,
                        CoefficientLaw::FlatPlate { cn_max: self.cn_max, cd0 },
                        8,
                    )),
            );
            joints.push(JointSpec {
                name: format!("pectoral_{side}"),
                parent: 0,
                child: links.len() - 1,
                kind: JointKind::Revolute { axis: DVec3::Y },
                parent_anchor: DVec3::new(self.mount.0, sign * self.mount.1.abs(), self.mount.2),
                child_anchor: root,
                servo: Some(servo),
                range: None,
                motor: None,
            });
        }
    }
}

#[cfg(test)]
mod tests;
