//! The `sealion` morphology: SEAMOUR, the bio-robotic California sea lion of paper 004.
//!
//! The tree (paper 004, its Fig. 3): a main body (the root, free); a head and a pelvis, each on a
//! two-degree-of-freedom neck (yaw, then pitch); two foreflippers, each on three revolutes,
//! optionally in two segments joined by a passive hinge; two hind flippers on the pelvis, each on
//! two revolutes (yaw, then roll).
//!
//! The foreflippers follow the group's public Simscape model (github.com/ad892-Drexel/SEAMOUR,
//! `SEAMOUR_Sim.slx`: its body frame is ours, x forward, y left, z up). At every joint's zero a
//! foreflipper is a vertical plate lying along the flank and pointing aft: its span along -x, its
//! face normal along +-y (outward here), its chord vertical, the adducted pose at the end of a
//! stroke (streamlined). From the body out its revolutes are `pitch` about the body's +x (the
//! model's MOTOR 2 joint), `yaw` about -z (MOTOR 3), and `roll` about the flipper's own span, -x at
//! zero (the flipper's joint: feathering). Both sides' axes point the same way in the body, so a
//! mirrored stroke drives the right flipper with the opposite signs: the model's
//! `Test_Sealion_Gaits.m` sends the left one (-pitch, +yaw, -roll) of its tables and the right one
//! (+pitch, -yaw, +roll). A segmented flipper's passive hinge turns about the chord (-z at zero). The
//! revolutes of one multi-axis joint are chained through small intermediate links (a thousandth of
//! the next link's mass), since rapier's multibody takes no joint with exactly two free angular
//! degrees of freedom. Every link is neutrally buoyant; the main body's centre of buoyancy is
//! `buoyancy_offset` above its centre of mass, the other links' coincide with their centres of mass
//! (paper 004, section 2.4).
//!
//! Joint names (the trajectory tables' `joint`): `head_yaw`, `head_pitch`, `pelvis_yaw`,
//! `pelvis_pitch`, `fore_{left,right}_{yaw,pitch,roll}`, `hind_{left,right}_{yaw,roll}`, and the
//! passive `fore_{left,right}_hinge` of segmented foreflippers. The flippers are flat plates with
//! blade elements (flat-plate law with the given normal and in-plane coefficients) and added mass
//! normal to them; the main body, head and pelvis are ellipsoids with quadratic drag, and sway and
//! heave drag on side strips (`strips`, their heave coefficients times `heave_drag_scale`). See
//! `scenes/p004_sealion.ron` for every parameter and where it comes from.

use glam::DVec3;
use nekton_core::gait::PdGains;
use nekton_core::{DragLaw, JointKind, JointSpec, LinkSpec, rules};
use nekton_hydro::drag::{DragStrip, QuadraticDrag};
use nekton_hydro::fin::{BladeFin, CoefficientLaw, Planform};
use nekton_hydro::{AddedMassMatrices, Shape, added_mass};
use nekton_scene::{
    Collected, Morphology, Plugin, PluginContext, Registry, RegistryError, RobotBody, SceneError, ServoSpec,
};
use ron::value::RawValue;
use serde::Deserialize;

/// The `sealion` morphology.
pub struct Sealion;

/// The plugin that registers the `sealion` morphology (paper 004's SEAMOUR).
pub struct SealionPlugin;

impl Plugin for SealionPlugin {
    fn name(&self) -> &str {
        "sealion"
    }

    fn build(&self, registry: &mut Registry) -> Result<(), RegistryError> {
        registry.register_morphology(Sealion)?;
        Ok(())
    }
}

type V3 = (f64, f64, f64);

/// The main body's link name (the root).
const MAIN_BODY: &str = "main_body";

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Params {
    main_body: Segment,
    head: Segment,
    pelvis: Segment,
    foreflipper: Flipper,
    hind_flipper: Flipper,
    flipper_servo: ServoSpec,
    neck_servo: ServoSpec,
    #[serde(default)]
    buoyancy_offset: f64,
    #[serde(default)]
    added_mass_model: AddedMassModel,
}

/// How the robot's added mass is modelled.
#[derive(Deserialize, Clone, Copy, Debug, Default, PartialEq, Eq)]
#[serde(deny_unknown_fields)]
enum AddedMassModel {
    /// Each segment's added mass at its centre (the main body's Table 1 values, the head's and the
    /// pelvis's from their ellipsoids), in Kirchhoff's form: the Munk moment with it.
    #[default]
    Kirchhoff,
    /// Paper 004's: the main body's sway and heave added mass shared over the strips, every force
    /// the added mass times the acceleration ([`strips`]).
    Strips,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
struct Segment {
    semi_axes: V3,
    mass: f64,
    cd: V3,
    #[serde(default)]
    added_mass: Option<V3>,
    #[serde(default)]
    strips: Vec<SideStrip>,
    /// A factor on every strip's heave drag coefficient `cd_z` (1: the strips as written): the
    /// one "drag coefficient in z" paper 004 fitted (its section 2.5), over the strips' CFD set.
    #[serde(default = "one")]
    heave_drag_scale: f64,
}

fn one() -> f64 {
    1.0
}

/// A strip of a segment for its sway and heave drag (paper 004, section 2.4: the model cut into
/// eight segments, each pushed back at its centre in y and z by `1/2 rho C_D A v |v|`).
#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
pub(crate) struct SideStrip {
    /// Centre along the segment's x, m.
    pub(crate) x: f64,
    /// Sway drag coefficient and its area, m^2.
    pub(crate) cd_y: f64,
    pub(crate) area_y: f64,
    /// Heave drag coefficient and its area, m^2.
    pub(crate) cd_z: f64,
    pub(crate) area_z: f64,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
struct Flipper {
    length: f64,
    chord: f64,
    thickness: f64,
    mass: f64,
    added_mass: f64,
    cd_normal: f64,
    cd_plane: f64,
    mount: V3,
    #[serde(default)]
    segmented: Option<Segmented>,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
struct Segmented {
    upper_length: f64,
    upper_mass: f64,
    hinge_stiffness: f64,
    hinge_damping: f64,
}

fn v(t: V3) -> DVec3 {
    DVec3::new(t.0, t.1, t.2)
}

/// The body axis a unit axis vector lies along.
fn axis_of(d: DVec3) -> added_mass::Axis {
    let a = d.abs();
    if a.x >= a.y && a.x >= a.z {
        added_mass::Axis::X
    } else if a.y >= a.z {
        added_mass::Axis::Y
    } else {
        added_mass::Axis::Z
    }
}

struct Builder {
    rho: f64,
    offset: f64,
    links: Vec<LinkSpec>,
    joints: Vec<JointSpec>,
}

impl Builder {
    /// A link with its added mass (matrices, basis) and force models (drag laws, fin).
    fn link(
        &mut self,
        name: &str,
        shape: Shape,
        mass: f64,
        added: (AddedMassMatrices, &str),
        forces: (Vec<DragLaw>, Option<BladeFin>),
    ) -> usize {
        let (drag, fin) = forces;
        // The implicit factor acts on drag laws only (a fin's blade elements have none): a
        // flipper, whose drag is its fin's, asks for none.
        let implicit = fin.is_some() && !drag.is_empty();
        let mut link = LinkSpec::new(name, shape, mass)
            .neutral_in(self.rho)
            .with_added_mass(added.0, added.1)
            .with_drag(drag)
            .with_implicit_drag(implicit);
        if let Some(fin) = fin {
            link = link.with_fin(fin);
        }
        self.links.push(link);
        self.links.len() - 1
    }

    /// A stage link: a small sphere of `mass`, no force models.
    fn stage(&mut self, name: &str, mass: f64) -> usize {
        self.link(
            name,
            Shape::Sphere { radius: 0.005 },
            mass,
            (AddedMassMatrices::ZERO, "none (an intermediate link)"),
            (Vec::new(), None),
        )
    }

    fn joint(&mut self, name: &str, parent: usize, child: usize, axis: DVec3, at: (DVec3, DVec3), servo: PdGains) {
        self.joints.push(JointSpec {
            name: name.to_owned(),
            parent,
            child,
            kind: JointKind::Revolute { axis },
            parent_anchor: at.0,
            child_anchor: at.1,
            servo: Some(servo),
            range: None,
            motor: None,
        });
    }

    /// Revolutes about `axes` (named), chained from `parent` at `anchor` to `child` at
    /// `child_anchor` through stage links at the joint point.
    fn chain(
        &mut self,
        names: &[(&str, DVec3)],
        parent: usize,
        anchor: DVec3,
        child: usize,
        child_anchor: DVec3,
        servo: PdGains,
    ) {
        let stage_mass = 1e-3 * self.links[child].mass;
        let mut previous = (parent, anchor);
        for (k, (name, axis)) in names.iter().enumerate() {
            if k + 1 == names.len() {
                self.joint(name, previous.0, child, *axis, (previous.1, child_anchor), servo);
            } else {
                let stage = self.stage(&format!("{name}.stage"), stage_mass);
                self.joint(name, previous.0, stage, *axis, (previous.1, DVec3::ZERO), servo);
                previous = (stage, DVec3::ZERO);
            }
        }
    }

    fn segment(&mut self, name: &str, s: &Segment, basis_when_auto: &str) -> usize {
        let shape = Shape::Ellipsoid { semi_axes: v(s.semi_axes) };
        let (added, basis) = match s.added_mass {
            Some(m) => {
                // Table 1's translational coefficients; rotational from the ellipsoid integrals.
                let rotational = added_mass::ellipsoid(self.rho, shape.enclosing_ellipsoid()).rotational;
                (
                    AddedMassMatrices::diagonal(v(m), rotational),
                    "given (paper 004, Table 1); rotational by the ellipsoid integrals",
                )
            }
            None => (added_mass::ellipsoid(self.rho, shape.enclosing_ellipsoid()), basis_when_auto),
        };
        let drag = QuadraticDrag::from_coefficients(self.rho, v(s.cd), shape.projected_areas());
        let mut laws = vec![DragLaw::Quadratic(drag)];
        if !s.strips.is_empty() {
            let strip = |t: &SideStrip| DragStrip {
                centre: DVec3::new(t.x, 0.0, 0.0),
                coefficients: 0.5
                    * self.rho
                    * DVec3::new(0.0, t.cd_y * t.area_y, s.heave_drag_scale * t.cd_z * t.area_z),
            };
            laws.push(DragLaw::Strips(s.strips.iter().map(strip).collect()));
        }
        let index = self.link(name, shape, s.mass, (added, basis), (laws, None));
        // Paper 004 (section 2.4): the centres of mass and buoyancy coincide for the flippers, the
        // head and the pelvis; the main body's buoyancy offset is one of the values it fitted.
        if name == MAIN_BODY {
            self.links[index].buoyancy_offset = DVec3::new(0.0, 0.0, self.offset);
        }
        index
    }

    /// A flat flipper plate extending from its root along `span_axis`, normal `normal`.
    fn plate(
        &mut self,
        name: &str,
        f: &Flipper,
        length: f64,
        mass: f64,
        span_axis: DVec3,
        normal: DVec3,
    ) -> (usize, DVec3) {
        let chord_axis = normal.cross(span_axis);
        let half = span_axis.abs() * 0.5 * length + chord_axis.abs() * 0.5 * f.chord + normal.abs() * 0.5 * f.thickness;
        let shape = Shape::Box { half_extents: half };
        let root = -span_axis * 0.5 * length;
        // Strip theory's plate (translation and rotation, docs/physics.md 2.5) scaled so that its
        // normal added mass is the table's share of this length: the rotational terms keep their
        // ratio to it (about the chord, m_a L^2 / 12 for a long plate).
        let plate = added_mass::flat_plate_oriented(
            self.rho,
            f.chord,
            length,
            added_mass::PlateFactors::rectangle(length / f.chord),
            axis_of(normal),
            axis_of(span_axis),
        )
        .expect("a plate's normal and span are different axes");
        let added = plate.scaled(f.added_mass * length / f.length / plate.translational.dot(normal.abs()));
        let fin = BladeFin::new(
            &Planform::Rectangle { span: length, chord: f.chord },
            root,
            span_axis,
            normal,
            CoefficientLaw::FlatPlate { cn_max: f.cd_normal, cd0: f.cd_plane },
            8,
        );
        let index = self.link(
            name,
            shape,
            mass,
            (added, "flat plate (paper 004, Table 1), in proportion to length; rotation by strip theory scaled to it"),
            (Vec::new(), Some(fin)),
        );
        (index, root)
    }
}

impl Morphology for Sealion {
    fn name(&self) -> &str {
        "sealion"
    }

    fn description(&self) -> &str {
        "SEAMOUR (paper 004): body, head and pelvis on 2-DOF necks, 3-DOF foreflippers, 2-DOF hind flippers"
    }

    fn build(&self, params: &RawValue, ctx: &PluginContext<'_>) -> Result<RobotBody, SceneError> {
        let p: Params = ctx.source.parse(params)?;
        let c = ctx.checker(params);
        let bad = |key: &str, what: &str| c.error(key, format!("expected {what}"));
        // Every parameter's error at once.
        let mut errors = Collected::new();
        for (key, s) in [("main_body", &p.main_body), ("head", &p.head), ("pelvis", &p.pelvis)] {
            let shape = Shape::Ellipsoid { semi_axes: v(s.semi_axes) };
            errors.take(c.rule(&format!("{key}.semi_axes"), rules::shape(&shape).map_err(|(_, problem)| problem)));
            errors.take(c.rule(&format!("{key}.mass"), rules::f32_positive(s.mass)));
            errors.take(c.rule(&format!("{key}.cd"), rules::non_negative_vector(v(s.cd))));
            if let Some(added) = s.added_mass {
                errors.take(c.rule(&format!("{key}.added_mass"), rules::non_negative_vector(v(added))));
            }
            errors.take(
                c.rule(&format!("{key}.strips"), rules::count(s.strips.len(), 0, rules::MAX_TABLE_ROWS, "strips")),
            );
            errors.take(
                c.rule(&format!("{key}.heave_drag_scale"), rules::bounded_non_negative(s.heave_drag_scale, 100.0, "")),
            );
            for (i, t) in s.strips.iter().enumerate() {
                errors.take(c.rule(&format!("{key}.strips[{i}].x"), rules::coordinate(DVec3::new(t.x, 0.0, 0.0))));
                for (field, value) in [("cd_y", t.cd_y), ("area_y", t.area_y), ("cd_z", t.cd_z), ("area_z", t.area_z)] {
                    errors.take(c.non_negative(&format!("{key}.strips[{i}].{field}"), value));
                }
            }
        }
        for (key, f) in [("foreflipper", &p.foreflipper), ("hind_flipper", &p.hind_flipper)] {
            for (field, value) in
                [("length", f.length), ("chord", f.chord), ("thickness", f.thickness), ("mass", f.mass)]
            {
                errors.take(c.rule(&format!("{key}.{field}"), rules::f32_positive(value)));
            }
            for (field, value) in [("added_mass", f.added_mass), ("cd_normal", f.cd_normal), ("cd_plane", f.cd_plane)] {
                errors.take(c.non_negative(&format!("{key}.{field}"), value));
            }
            errors.take(c.rule(&format!("{key}.mount"), rules::coordinate(v(f.mount))));
        }
        if let Some(s) = p.foreflipper.segmented {
            let (key, f) = ("foreflipper.segmented", &p.foreflipper);
            errors.take(c.non_negative(&format!("{key}.hinge_stiffness"), s.hinge_stiffness));
            errors.take(c.non_negative(&format!("{key}.hinge_damping"), s.hinge_damping));
            // The upper segment against the whole flipper, once the whole passed its own check.
            if rules::f32_positive(f.length).is_ok() && !(s.upper_length > 0.0 && s.upper_length < f.length) {
                let what = format!(
                    "expected a length above 0 and below the flipper's {} m, got {} m",
                    f.length, s.upper_length
                );
                errors.take::<()>(Err(c.error(&format!("{key}.upper_length"), what)));
            }
            if rules::f32_positive(f.mass).is_ok() && !(s.upper_mass > 0.0 && s.upper_mass < f.mass) {
                let what =
                    format!("expected a mass above 0 and below the flipper's {} kg, got {} kg", f.mass, s.upper_mass);
                errors.take::<()>(Err(c.error(&format!("{key}.upper_mass"), what)));
            }
        }
        // Only a foreflipper is built in two segments: a hind flipper's `segmented` would be read,
        // checked and left out of the robot without a word.
        if p.hind_flipper.segmented.is_some() {
            let what = "no `segmented` on a hind flipper (only a foreflipper is built in two segments)";
            errors.take::<()>(Err(bad("hind_flipper.segmented", what)));
        }
        errors.take(c.finite("buoyancy_offset", p.buoyancy_offset));
        if p.added_mass_model == AddedMassModel::Strips {
            for (key, what) in strips::refusals(&p) {
                errors.take::<()>(Err(bad(&key, &what)));
            }
        }
        let servos = (
            errors.take(p.flipper_servo.check(&c, "flipper_servo")),
            errors.take(p.neck_servo.check(&c, "neck_servo")),
        );
        errors.finish()?;
        let (Some(fs), Some(ns)) = servos else { return Err(bad("flipper_servo", "servo gains")) };
        let mut b =
            Builder { rho: ctx.water.density, offset: p.buoyancy_offset, links: Vec::new(), joints: Vec::new() };
        let body = b.segment(MAIN_BODY, &p.main_body, "general-ellipsoid integrals");
        let body_r = v(p.main_body.semi_axes);

        let head = b.segment("head", &p.head, "general-ellipsoid integrals");
        let head_r = v(p.head.semi_axes);
        b.chain(
            &[("head_yaw", DVec3::Z), ("head_pitch", DVec3::Y)],
            body,
            DVec3::new(body_r.x, 0.0, 0.0),
            head,
            DVec3::new(-head_r.x, 0.0, 0.0),
            ns,
        );
        let pelvis = b.segment("pelvis", &p.pelvis, "general-ellipsoid integrals");
        let pelvis_r = v(p.pelvis.semi_axes);
        b.chain(
            &[("pelvis_yaw", DVec3::Z), ("pelvis_pitch", DVec3::Y)],
            body,
            DVec3::new(-body_r.x, 0.0, 0.0),
            pelvis,
            DVec3::new(pelvis_r.x, 0.0, 0.0),
            ns,
        );

        for (side, sign) in [("left", 1.0), ("right", -1.0)] {
            let f = p.foreflipper;
            // The Simscape model's zero pose: pointing aft, its face outward (see the module doc).
            let (span_axis, normal) = (DVec3::NEG_X, DVec3::new(0.0, sign, 0.0));
            let mount = DVec3::new(f.mount.0, sign * f.mount.1.abs(), f.mount.2);
            let names = [
                (format!("fore_{side}_pitch"), DVec3::X),
                (format!("fore_{side}_yaw"), DVec3::NEG_Z),
                (format!("fore_{side}_roll"), DVec3::NEG_X),
            ];
            let named: Vec<(&str, DVec3)> = names.iter().map(|(n, a)| (n.as_str(), *a)).collect();
            match f.segmented {
                None => {
                    let (plate, root) = b.plate(&format!("fore_{side}"), &f, f.length, f.mass, span_axis, normal);
                    b.chain(&named, body, mount, plate, root, fs);
                }
                Some(s) => {
                    let (upper, root) =
                        b.plate(&format!("fore_{side}_upper"), &f, s.upper_length, s.upper_mass, span_axis, normal);
                    b.chain(&named, body, mount, upper, root, fs);
                    let lower_length = f.length - s.upper_length;
                    let (lower, lower_root) = b.plate(
                        &format!("fore_{side}_lower"),
                        &f,
                        lower_length,
                        f.mass - s.upper_mass,
                        span_axis,
                        normal,
                    );
                    // The passive hinge: a spring-damper about the chord (-z) with no track driving it.
                    let hinge = PdGains::pd(s.hinge_stiffness, s.hinge_damping, 1e3);
                    b.joint(&format!("fore_{side}_hinge"), upper, lower, DVec3::NEG_Z, (-root, lower_root), hinge);
                }
            }
            let h = p.hind_flipper;
            let hind_mount = DVec3::new(h.mount.0, sign * h.mount.1.abs(), h.mount.2);
            let (hind, hind_root) = b.plate(&format!("hind_{side}"), &h, h.length, h.mass, DVec3::NEG_X, DVec3::Z);
            let names = [(format!("hind_{side}_yaw"), DVec3::Z), (format!("hind_{side}_roll"), DVec3::X)];
            let named: Vec<(&str, DVec3)> = names.iter().map(|(n, a)| (n.as_str(), *a)).collect();
            b.chain(&named, pelvis, hind_mount, hind, hind_root, fs);
        }
        if p.added_mass_model == AddedMassModel::Strips {
            strips::apply(&mut b.links, &p, [body, head, pelvis]).ok_or_else(|| bad("added_mass_model", "strips"))?;
        }
        Ok(RobotBody::new(b.links, b.joints))
    }
}

mod strips;

#[cfg(test)]
mod tests;
