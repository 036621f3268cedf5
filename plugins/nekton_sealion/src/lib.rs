//! The `sealion` morphology: SEAMOUR, the bio-robotic California sea lion of paper 004.
//!
//! The tree (paper 004, its Fig. 3): a main body (the root, free); a head and a pelvis, each on a
//! two-degree-of-freedom neck (yaw, then pitch); two foreflippers, each on three revolutes (yaw,
//! then pitch, then roll: the SNAME order, `Rz Ry Rx`), optionally in two segments joined by a
//! passive hinge; two hind flippers on the pelvis, each on two revolutes (yaw, then roll). The
//! revolutes of one multi-axis joint are chained through small intermediate links (a thousandth of
//! the next link's mass), since rapier's multibody takes no joint with exactly two free angular
//! degrees of freedom. Every link is neutrally buoyant with its centre of buoyancy `buoyancy_offset`
//! above its centre of mass.
//!
//! Joint names (the trajectory tables' `joint`): `head_yaw`, `head_pitch`, `pelvis_yaw`,
//! `pelvis_pitch`, `fore_{left,right}_{yaw,pitch,roll}`, `hind_{left,right}_{yaw,roll}`, and the
//! passive `fore_{left,right}_hinge` of segmented foreflippers. The flippers are flat plates with
//! blade elements (flat-plate law with the given normal and in-plane coefficients) and added mass
//! normal to them; the main body, head and pelvis are ellipsoids with quadratic drag. See
//! `scenes/p004_sealion.ron` for every parameter and where it comes from.

use glam::DVec3;
use nekton_core::gait::PdGains;
use nekton_core::{DragLaw, JointKind, JointSpec, LinkSpec, rules};
use nekton_hydro::drag::QuadraticDrag;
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
        registry.register_morphology(Sealion);
        Ok(())
    }
}

type V3 = (f64, f64, f64);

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
}

#[derive(Deserialize, Clone, Copy)]
#[serde(deny_unknown_fields)]
struct Segment {
    semi_axes: V3,
    mass: f64,
    cd: V3,
    #[serde(default)]
    added_mass: Option<V3>,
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
            .with_buoyancy_offset(DVec3::new(0.0, 0.0, self.offset))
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
        self.link(name, shape, s.mass, (added, basis), (vec![DragLaw::Quadratic(drag)], None))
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
        let added = AddedMassMatrices::diagonal(normal.abs() * f.added_mass * length / f.length, DVec3::ZERO);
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
            (added, "flat plate (paper 004, Table 1), in proportion to length"),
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
            if let Some(s) = f.segmented {
                errors.take(c.non_negative(&format!("{key}.segmented.hinge_stiffness"), s.hinge_stiffness));
                errors.take(c.non_negative(&format!("{key}.segmented.hinge_damping"), s.hinge_damping));
                if !(s.upper_length > 0.0 && s.upper_length < f.length && s.upper_mass > 0.0 && s.upper_mass < f.mass) {
                    errors.take::<()>(Err(bad(key, "an upper segment shorter and lighter than the whole flipper")));
                }
            }
        }
        errors.take(c.finite("buoyancy_offset", p.buoyancy_offset));
        let servos = (
            errors.take(p.flipper_servo.check(&c, "flipper_servo")),
            errors.take(p.neck_servo.check(&c, "neck_servo")),
        );
        errors.finish()?;
        let (Some(fs), Some(ns)) = servos else { return Err(bad("flipper_servo", "servo gains")) };
        let mut b =
            Builder { rho: ctx.water.density, offset: p.buoyancy_offset, links: Vec::new(), joints: Vec::new() };
        let body = b.segment("main_body", &p.main_body, "general-ellipsoid integrals");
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
            let span_axis = DVec3::new(0.0, sign, 0.0);
            let mount = DVec3::new(f.mount.0, sign * f.mount.1.abs(), f.mount.2);
            let names = [
                (format!("fore_{side}_yaw"), DVec3::Z),
                (format!("fore_{side}_pitch"), DVec3::Y),
                (format!("fore_{side}_roll"), DVec3::X),
            ];
            let named: Vec<(&str, DVec3)> = names.iter().map(|(n, a)| (n.as_str(), *a)).collect();
            match f.segmented {
                None => {
                    let (plate, root) = b.plate(&format!("fore_{side}"), &f, f.length, f.mass, span_axis, DVec3::Z);
                    b.chain(&named, body, mount, plate, root, fs);
                }
                Some(s) => {
                    let (upper, root) =
                        b.plate(&format!("fore_{side}_upper"), &f, s.upper_length, s.upper_mass, span_axis, DVec3::Z);
                    b.chain(&named, body, mount, upper, root, fs);
                    let lower_length = f.length - s.upper_length;
                    let (lower, lower_root) = b.plate(
                        &format!("fore_{side}_lower"),
                        &f,
                        lower_length,
                        f.mass - s.upper_mass,
                        span_axis,
                        DVec3::Z,
                    );
                    // The passive hinge: a spring-damper about the chord (x) with no track driving it.
                    let hinge = PdGains::pd(s.hinge_stiffness, s.hinge_damping, 1e3);
                    b.joint(&format!("fore_{side}_hinge"), upper, lower, DVec3::X, (-root, lower_root), hinge);
                }
            }
            let h = p.hind_flipper;
            let hind_mount = DVec3::new(h.mount.0, sign * h.mount.1.abs(), h.mount.2);
            let (hind, hind_root) = b.plate(&format!("hind_{side}"), &h, h.length, h.mass, DVec3::NEG_X, DVec3::Z);
            let names = [(format!("hind_{side}_yaw"), DVec3::Z), (format!("hind_{side}_roll"), DVec3::X)];
            let named: Vec<(&str, DVec3)> = names.iter().map(|(n, a)| (n.as_str(), *a)).collect();
            b.chain(&named, pelvis, hind_mount, hind, hind_root, fs);
        }
        Ok(RobotBody::new(b.links, b.joints))
    }
}
