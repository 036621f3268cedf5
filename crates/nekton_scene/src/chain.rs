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
//! mass, no drag. The tree (link 0 the root, one parent per link), the joints' servos and every
//! built value are checked by the engine's validator, whose errors point at the entry here.

use crate::checker::{Checker, Vec3Spec, vec3};
use crate::context::PluginContext;
use crate::error::SceneError;
use crate::morphology::{EntrySource, Morphology, RobotBody};
use crate::specs::{AddedMassSpec, DragSpec, FinSpec, ServoSpec, ShapeSpec, build_fin, drag_laws};
use nekton_core::{JointKind, JointSpec, LinkSpec, TorqueMotor, rules};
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
    /// Added mass (on a link whose fin a gait deploys or retracts: with the fin out).
    #[serde(default)]
    pub added_mass: AddedMassSpec,
    /// On a link whose fin a gait deploys or retracts: its added mass with the fin folded; the
    /// link's added mass blends between the two with the deployment.
    #[serde(default)]
    pub retracted_added_mass: Option<AddedMassSpec>,
    /// How the added mass acts: `Kirchhoff` (default) or `Acceleration` (the added mass times the
    /// link's acceleration in its own axes, no Munk moment, as block-diagram models build it).
    #[serde(default)]
    pub added_mass_form: AddedMassFormSpec,
    /// Drag laws.
    #[serde(default)]
    pub drag: Vec<DragSpec>,
    /// Linearised implicit factor on the per-axis drag laws.
    #[serde(default)]
    pub implicit_drag: bool,
    /// The body ends at this link's rear tip: Lighthill's trailing-edge force with the section
    /// depth there, `(depth: s)`, m.
    #[serde(default)]
    pub trailing_edge: Option<TrailingEdgeSpec>,
    /// A blade-element fin on the link.
    #[serde(default)]
    pub fin: Option<FinSpec>,
    /// MuJoCo's ellipsoid fluid model on the link.
    #[serde(default)]
    pub fluid: Option<FluidSpec>,
}

/// MuJoCo's ellipsoid fluid model: `MujocoEllipsoid(blunt, slender, angular, kutta, magnus,
/// semi_axes)`, each with MuJoCo's default (0.5, 0.25, 1.5, 1.0, 1.0; semi-axes: the shape's
/// enclosing ellipsoid).
#[derive(Deserialize, Clone, Copy, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub enum FluidSpec {
    /// The model with its five coefficients.
    MujocoEllipsoid {
        /// Blunt drag.
        #[serde(default = "blunt")]
        blunt: f64,
        /// Slender drag.
        #[serde(default = "slender")]
        slender: f64,
        /// Angular drag.
        #[serde(default = "angular")]
        angular: f64,
        /// Kutta lift.
        #[serde(default = "one")]
        kutta: f64,
        /// Magnus lift.
        #[serde(default = "one")]
        magnus: f64,
        /// Semi-axes, m.
        #[serde(default)]
        semi_axes: Option<Vec3Spec>,
    },
}

fn blunt() -> f64 {
    0.5
}
fn slender() -> f64 {
    0.25
}
fn angular() -> f64 {
    1.5
}
fn one() -> f64 {
    1.0
}

/// How a link's added mass acts, as written (`docs/physics.md` sections 2.8 and 2.12).
#[derive(Deserialize, Clone, Copy, Debug, Default, PartialEq, Eq)]
#[serde(deny_unknown_fields)]
pub enum AddedMassFormSpec {
    /// Kirchhoff's equations, the Munk moment with them.
    #[default]
    Kirchhoff,
    /// The added mass times the link's acceleration in its own axes; no Munk moment.
    Acceleration,
}

impl AddedMassFormSpec {
    /// The engine's form.
    #[must_use]
    pub fn form(self) -> nekton_hydro::AddedMassForm {
        match self {
            Self::Kirchhoff => nekton_hydro::AddedMassForm::Kirchhoff,
            Self::Acceleration => nekton_hydro::AddedMassForm::Acceleration,
        }
    }
}

/// The trailing edge of a body.
#[derive(Deserialize, Clone, Copy, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TrailingEdgeSpec {
    /// Full section depth at the tip, m.
    pub depth: f64,
}

#[derive(Deserialize, Clone, Copy, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
enum JointKindSpec {
    Revolute { axis: Vec3Spec },
    Spherical,
    Fixed,
    TwoAxis { first: Vec3Spec, second: Vec3Spec },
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
    /// Range of a revolute joint's angle, deg.
    #[serde(default)]
    range_deg: Option<(f64, f64)>,
    /// A torque motor driven by the gait (the engine checks its values).
    #[serde(default)]
    motor: Option<MotorEntry>,
}

/// A joint's torque motor: `gear` N m per unit of control, the control held in `control_range`.
#[derive(Deserialize, Clone, Copy, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
struct MotorEntry {
    gear: f64,
    control_range: (f64, f64),
}

impl LinkEntry {
    /// The link as built for the scene's water: its shape checked first (the added mass and drag
    /// coefficients are worked out from it), then the coefficients; every other value is checked
    /// by the engine's validator (`RobotSpec::validate`), whose errors name this entry's field.
    pub fn build(&self, c: &Checker<'_>, ctx: &PluginContext<'_>) -> Result<LinkSpec, SceneError> {
        let rho = ctx.water.density;
        let shape = self.shape.check(c)?;
        let mass = self.mass;
        let inertia = self.inertia.map_or_else(|| shape.solid_inertia(mass), vec3);
        let volume = self.volume.unwrap_or_else(|| shape.volume());
        let buoyancy_offset = vec3(self.buoyancy_offset);
        let (added_mass, added_mass_basis) = self.added_mass.build(c, &shape, rho, mass, inertia)?;
        let drag = drag_laws(&self.drag, c, &shape, rho)?;
        let mut link = LinkSpec::new(self.name.clone(), shape, mass)
            .with_inertia(inertia)
            .with_volume(volume)
            .with_buoyancy_offset(buoyancy_offset)
            .with_added_mass(added_mass, added_mass_basis)
            .with_added_mass_form(self.added_mass_form.form())
            .with_drag(drag)
            .with_implicit_drag(self.implicit_drag);
        if let Some(retracted) = &self.retracted_added_mass {
            let (matrices, basis) = retracted.build_at("retracted_added_mass", c, &shape, rho, mass, inertia)?;
            link = link.with_retracted_added_mass(matrices, basis);
        }
        if let Some(edge) = self.trailing_edge {
            link = link.with_trailing_edge(nekton_hydro::reactive::section_added_mass(
                rho,
                c.positive("trailing_edge", edge.depth)?,
            ));
        }
        if let Some(fin) = &self.fin {
            link = link.with_fin(build_fin(fin, c)?);
        }
        if let Some(fluid) = self.fluid {
            link = link.with_fluid(self.fluid_model(fluid, &shape, c)?);
        }
        Ok(link)
    }

    /// MuJoCo's ellipsoid model with this link's coefficients (it needs `added_mass: Off`).
    fn fluid_model(
        &self,
        fluid: FluidSpec,
        shape: &nekton_hydro::Shape,
        c: &Checker<'_>,
    ) -> Result<nekton_hydro::mujoco_fluid::EllipsoidFluid, SceneError> {
        let FluidSpec::MujocoEllipsoid { blunt, slender, angular, kutta, magnus, semi_axes } = fluid;
        if self.added_mass != AddedMassSpec::Off {
            return Err(c.error(
                "fluid",
                "MuJoCo's model carries its own added-mass velocity terms (and no acceleration terms): give this link `added_mass: Off`",
            ));
        }
        // Checked before the model integrates its virtual mass over them.
        let semi_axes =
            c.rule("fluid", rules::f32_positive_vector(semi_axes.map_or_else(|| shape.enclosing_ellipsoid(), vec3)))?;
        let mut model = nekton_hydro::mujoco_fluid::EllipsoidFluid::with_defaults(semi_axes);
        model.blunt = c.non_negative("fluid", blunt)?;
        model.slender = c.non_negative("fluid", slender)?;
        model.angular = c.non_negative("fluid", angular)?;
        model.kutta = c.finite("fluid", kutta)?;
        model.magnus = c.finite("fluid", magnus)?;
        Ok(model)
    }
}

impl Morphology for Chain {
    fn name(&self) -> &str {
        "chain"
    }

    fn description(&self) -> &str {
        "links and joints listed in the scene (the generic morphology)"
    }

    fn build(&self, params: &RawValue, ctx: &PluginContext<'_>) -> Result<RobotBody, SceneError> {
        let source = ctx.source;
        let parsed: ChainParams<'_> = source.parse(params)?;
        let top = Checker::new(source, params, ctx.path.clone());
        if parsed.links.is_empty() {
            return Err(top.error("links", "expected at least one link"));
        }
        let mut body = RobotBody::default();
        for (i, raw) in parsed.links.iter().enumerate() {
            let entry: LinkEntry = source.parse(raw)?;
            let path = format!("{}.links[{i}]", ctx.path);
            let c = Checker::new(source, raw, path.clone());
            body.links.push(entry.build(&c, ctx)?);
            body.link_sources.push(Some(EntrySource::of(source, raw, path)));
        }
        for (i, raw) in parsed.joints.iter().enumerate() {
            let entry: JointEntry = source.parse(raw)?;
            let path = format!("{}.joints[{i}]", ctx.path);
            let c = Checker::new(source, raw, path.clone());
            let known = || body.links.iter().map(|l| format!("`{}`", l.name)).collect::<Vec<_>>().join(", ");
            let parent = body.link_index(&entry.parent).ok_or_else(|| {
                c.error("parent", format!("no link named `{}`; the links are {}", entry.parent, known()))
            })?;
            let child = body.link_index(&entry.child).ok_or_else(|| {
                c.error("child", format!("no link named `{}`; the links are {}", entry.child, known()))
            })?;
            let kind = match entry.kind {
                JointKindSpec::Revolute { axis } => JointKind::Revolute { axis: c.unit_vec("kind", axis)? },
                JointKindSpec::Spherical => JointKind::Spherical,
                JointKindSpec::Fixed => JointKind::Fixed,
                JointKindSpec::TwoAxis { first, second } => {
                    JointKind::TwoAxis { first: c.unit_vec("kind", first)?, second: c.unit_vec("kind", second)? }
                }
            };
            let servo = match &entry.servo {
                Some(s) => Some(s.check(&c, "servo")?),
                None => None,
            };
            let range = match entry.range_deg {
                Some((lower, upper)) => {
                    if !matches!(kind, JointKind::Revolute { .. }) {
                        return Err(c.error("range_deg", "a range needs a revolute joint"));
                    }
                    let [lower, upper] = c.rule("range_deg", rules::joint_range(lower, upper, 180.0, "deg"))?;
                    Some([lower.to_radians(), upper.to_radians()])
                }
                None => None,
            };
            body.joints.push(JointSpec {
                name: entry.name,
                parent,
                child,
                kind,
                parent_anchor: vec3(entry.parent_anchor),
                child_anchor: vec3(entry.child_anchor),
                servo,
                range,
                motor: entry
                    .motor
                    .map(|m| TorqueMotor { gear: m.gear, control_range: [m.control_range.0, m.control_range.1] }),
            });
            body.joint_sources.push(Some(EntrySource::of(source, raw, path)));
        }
        Ok(body)
    }
}
