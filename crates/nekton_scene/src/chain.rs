//! The built-in `chain` morphology: links and joints listed in the scene.
//!
//! ```ron
//! params: (
//!     links: [
//!         (name: "head", shape: Ellipsoid(semi_axes: (0.06, 0.02, 0.03)), mass: 0.15,
//!          drag: [Quadratic(cd: (0.1, 1.0, 1.0))]),
//!         (name: "tail", shape: Plate(chord: 0.05, span: 0.06, thickness: 0.002), mass: 0.006),
//!     ],
//!     joints: [
//!         (name: "j1", parent: "head", child: "tail", kind: Revolute(axis: (0, 0, 1)),
//!          parent_anchor: (-0.06, 0, 0), child_anchor: (0.025, 0, 0),
//!          servo: (stiffness: 0.5, damping: 0.002, max_torque: 0.2)),
//!     ],
//! )
//! ```
//! Every link field but `name`, `shape` and `mass` has a default: inertia of the solid shape,
//! volume of the shape (0 for no buoyancy), buoyancy at the centre of mass, the shape's added
//! mass, no drag.

use crate::error::SceneError;
use crate::morphology::{Morphology, MorphologyContext, RobotBody};
use crate::values::{AddedMassBasis, AddedMassSpec, Checker, DragSpec, ServoSpec, ShapeSpec, Vec3Spec};
use glam::DVec3;
use nekton_core::{DragLaw, JointKind, JointSpec, LinkSpec};
use nekton_hydro::added_mass::{self, LambFactors};
use nekton_hydro::drag::{DragStrip, QuadraticDrag, SlenderDrag};
use nekton_hydro::{AddedMassMatrices, Shape};
use ron::value::RawValue;
use serde::Deserialize;

/// The built-in generic morphology: a tree of links and joints written out in the scene.
pub struct Chain;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ChainParams<'a> {
    #[serde(borrow)]
    links: Vec<&'a RawValue>,
    #[serde(borrow, default)]
    joints: Vec<&'a RawValue>,
}

/// One link as written in a scene.
#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LinkEntry {
    /// Name, unique within the robot.
    pub name: String,
    /// Geometry.
    pub shape: ShapeSpec,
    /// Mass, kg.
    pub mass: f64,
    /// Principal inertia about body x, y, z, kg m^2 (default: the solid shape's).
    #[serde(default)]
    pub inertia: Option<Vec3Spec>,
    /// Displaced volume, m^3 (default: the shape's; 0: no buoyancy).
    #[serde(default)]
    pub volume: Option<f64>,
    /// Centre of buoyancy relative to the centre of mass, body frame, m.
    #[serde(default)]
    pub buoyancy_offset: Vec3Spec,
    /// Added mass.
    #[serde(default)]
    pub added_mass: AddedMassSpec,
    /// Drag laws.
    #[serde(default)]
    pub drag: Vec<DragSpec>,
    /// Linearised implicit factor on the per-axis drag laws.
    #[serde(default)]
    pub implicit_drag: bool,
}

#[derive(Deserialize, Clone, Copy, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
enum JointKindSpec {
    Revolute { axis: Vec3Spec },
    Spherical,
    Fixed,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
struct JointEntry {
    name: String,
    parent: String,
    child: String,
    kind: JointKindSpec,
    #[serde(default)]
    parent_anchor: Vec3Spec,
    #[serde(default)]
    child_anchor: Vec3Spec,
    #[serde(default)]
    servo: Option<ServoSpec>,
}

impl LinkEntry {
    /// The checked link: every number finite, mass and inertia positive, shape dimensions
    /// positive; added mass and drag coefficients worked out for the scene's water.
    pub fn build(&self, c: &Checker<'_>, ctx: &MorphologyContext<'_>) -> Result<LinkSpec, SceneError> {
        let rho = ctx.water.density;
        let shape = self.shape.check(c)?;
        let mass = c.positive("mass", self.mass)?;
        let inertia = match self.inertia {
            Some(i) => {
                let i = c.finite_vec("inertia", i)?;
                if i.min_element() <= 0.0 {
                    return Err(c.error("inertia", format!("expected three positive moments, got {:?}", i.to_array())));
                }
                i
            }
            None => shape.solid_inertia(mass),
        };
        let volume = match self.volume {
            Some(v) => c.non_negative("volume", v)?,
            None => shape.volume(),
        };
        let buoyancy_offset = c.finite_vec("buoyancy_offset", self.buoyancy_offset)?;
        let added = self.added_mass(c, &shape, rho, mass, inertia)?;
        let drag =
            self.drag.iter().enumerate().map(|(i, d)| drag_law(d, c, i, &shape, rho)).collect::<Result<_, _>>()?;
        Ok(LinkSpec {
            name: self.name.clone(),
            shape,
            mass,
            inertia,
            volume,
            buoyancy_offset,
            added_mass: added,
            drag,
            implicit_drag: self.implicit_drag,
        })
    }

    fn added_mass(
        &self,
        c: &Checker<'_>,
        shape: &Shape,
        rho: f64,
        mass: f64,
        inertia: DVec3,
    ) -> Result<AddedMassMatrices, SceneError> {
        Ok(match self.added_mass {
            AddedMassSpec::Auto => added_mass::for_shape(rho, shape),
            AddedMassSpec::Off => AddedMassMatrices::ZERO,
            AddedMassSpec::Lamb { basis } => {
                let r = shape.enclosing_ellipsoid();
                if (r.y - r.z).abs() > 1e-9 * r.y || r.x <= r.y {
                    return Err(c.error(
                        "added_mass",
                        format!(
                            "Lamb's factors need a prolate spheroid (x semi-axis > y = z), got semi-axes {:?}",
                            r.to_array()
                        ),
                    ));
                }
                match basis {
                    AddedMassBasis::DisplacedWater => added_mass::prolate_spheroid(rho, r.x, r.y),
                    AddedMassBasis::BodyMass => LambFactors::prolate_spheroid(r.x, r.y).on_basis(mass, inertia.z),
                }
            }
            AddedMassSpec::Ellipsoid => added_mass::ellipsoid(rho, shape.enclosing_ellipsoid()),
            AddedMassSpec::Plate { k } => {
                let Shape::Plate { chord, span, .. } = *shape else {
                    return Err(c.error("added_mass", "plate added mass needs a Plate shape"));
                };
                let k = match k {
                    Some(k) => c.positive("added_mass.k", k)?,
                    None => added_mass::rectangular_plate_factor(span / chord),
                };
                added_mass::flat_plate(rho, chord, span, k)
            }
            AddedMassSpec::Explicit { translational, rotational } => {
                let t = c.finite_vec("added_mass.translational", translational)?;
                let r = c.finite_vec("added_mass.rotational", rotational)?;
                if t.min_element() < 0.0 || r.min_element() < 0.0 {
                    return Err(c.error("added_mass", "expected added-mass diagonals >= 0"));
                }
                AddedMassMatrices { translational: t, rotational: r }
            }
        })
    }
}

fn drag_law(spec: &DragSpec, c: &Checker<'_>, i: usize, shape: &Shape, rho: f64) -> Result<DragLaw, SceneError> {
    let key = format!("drag[{i}]");
    let non_negative_vec = |v: Vec3Spec, what: &str| -> Result<DVec3, SceneError> {
        let d = c.finite_vec(&key, v)?;
        if d.min_element() < 0.0 {
            return Err(c.error(&key, format!("expected {what} >= 0, got {v:?}")));
        }
        Ok(d)
    };
    Ok(match spec {
        DragSpec::Quadratic { cd, area, angular } => {
            let cd = non_negative_vec(*cd, "drag coefficients")?;
            let area = match area {
                Some(a) => non_negative_vec(*a, "areas")?,
                None => shape.projected_areas(),
            };
            let mut q = QuadraticDrag::from_coefficients(rho, cd, area);
            q.angular = non_negative_vec(*angular, "rotational coefficients")?;
            DragLaw::Quadratic(q)
        }
        DragSpec::Lumped { tangential, normal } => DragLaw::Quadratic(QuadraticDrag::lumped(
            c.non_negative(&key, *tangential)?,
            c.non_negative(&key, *normal)?,
        )),
        DragSpec::Slender { c_f, c_d } => {
            let h = shape.half_extents();
            DragLaw::Slender(SlenderDrag::for_link(
                rho,
                h.x,
                h.y,
                h.z,
                c.non_negative(&key, *c_f)?,
                c.non_negative(&key, *c_d)?,
            ))
        }
        DragSpec::Strips { strips } => {
            let mut out = Vec::with_capacity(strips.len());
            for s in strips {
                let centre = c.finite_vec(&key, s.centre)?;
                let coefficients =
                    0.5 * rho * non_negative_vec(s.cd, "drag coefficients")? * non_negative_vec(s.area, "areas")?;
                out.push(DragStrip { centre, coefficients });
            }
            DragLaw::Strips(out)
        }
        DragSpec::Stokes { radius } => DragLaw::Stokes(c.positive(&key, *radius)?),
    })
}

impl Morphology for Chain {
    fn name(&self) -> &str {
        "chain"
    }

    fn description(&self) -> &str {
        "links and joints listed in the scene (the generic morphology)"
    }

    fn build(&self, params: &RawValue, ctx: &MorphologyContext<'_>) -> Result<RobotBody, SceneError> {
        let source = ctx.source;
        let parsed: ChainParams<'_> = source.parse(params)?;
        let top = Checker::new(source, params, ctx.path.clone());
        if parsed.links.is_empty() {
            return Err(top.error("links", "expected at least one link"));
        }
        let mut body = RobotBody::default();
        for (i, raw) in parsed.links.iter().enumerate() {
            let entry: LinkEntry = source.parse(raw)?;
            let c = Checker::new(source, raw, format!("{}.links[{i}]", ctx.path));
            if body.link_index(&entry.name).is_some() {
                return Err(c.error("name", format!("a link named `{}` is already defined", entry.name)));
            }
            body.links.push(entry.build(&c, ctx)?);
        }
        for (i, raw) in parsed.joints.iter().enumerate() {
            let entry: JointEntry = source.parse(raw)?;
            let c = Checker::new(source, raw, format!("{}.joints[{i}]", ctx.path));
            let known = || body.links.iter().map(|l| format!("`{}`", l.name)).collect::<Vec<_>>().join(", ");
            let parent = body.link_index(&entry.parent).ok_or_else(|| {
                c.error("parent", format!("no link named `{}`; the links are {}", entry.parent, known()))
            })?;
            let child = body.link_index(&entry.child).ok_or_else(|| {
                c.error("child", format!("no link named `{}`; the links are {}", entry.child, known()))
            })?;
            if child == 0 {
                return Err(c.error(
                    "child",
                    format!("`{}` is the root link (the first listed) and cannot be a child", entry.child),
                ));
            }
            if parent == child {
                return Err(c.error("child", "a joint cannot join a link to itself"));
            }
            if let Some(other) = body.joints.iter().find(|j| j.child == child) {
                return Err(c.error("child", format!("`{}` already has a parent joint, `{}`", entry.child, other.name)));
            }
            if body.joints.iter().any(|j| j.name == entry.name) {
                return Err(c.error("name", format!("a joint named `{}` is already defined", entry.name)));
            }
            let kind = match entry.kind {
                JointKindSpec::Revolute { axis } => JointKind::Revolute { axis: c.unit_vec("kind", axis)? },
                JointKindSpec::Spherical => JointKind::Spherical,
                JointKindSpec::Fixed => JointKind::Fixed,
            };
            let servo = match (&entry.servo, kind) {
                (Some(s), JointKind::Revolute { .. }) => Some(s.check(&c)?),
                (Some(_), _) => return Err(c.error("servo", "a servo needs a revolute joint")),
                (None, _) => None,
            };
            body.joints.push(JointSpec {
                name: entry.name,
                parent,
                child,
                kind,
                parent_anchor: c.finite_vec("parent_anchor", entry.parent_anchor)?,
                child_anchor: c.finite_vec("child_anchor", entry.child_anchor)?,
                servo,
            });
        }
        // Every link but the root must hang from a joint, and the tree must reach it.
        let mut reached = vec![false; body.links.len()];
        reached[0] = true;
        let mut changed = true;
        while changed {
            changed = false;
            for j in &body.joints {
                if reached[j.parent] && !reached[j.child] {
                    reached[j.child] = true;
                    changed = true;
                }
            }
        }
        if let Some(orphan) = reached.iter().position(|r| !r) {
            let c = Checker::new(source, parsed.links[orphan], format!("{}.links[{orphan}]", ctx.path));
            return Err(c.error(
                "name",
                format!("link `{}` is not joined to the root link `{}`", body.links[orphan].name, body.links[0].name),
            ));
        }
        Ok(body)
    }
}
