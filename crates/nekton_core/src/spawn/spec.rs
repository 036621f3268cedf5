//! What the engine needs to build a robot: [`RobotSpec`], its links, joints, loads, mount and
//! deployment. Morphologies produce one; [`RobotSpec::validate`] checks it.

use crate::components::{JointKind, TorqueMotor};
use crate::control::Gait;
use crate::forces::{DragLaw, ExtraForce};
use crate::measure::MetricSpec;
use glam::{DQuat, DVec3};
use nekton_gait::PdGains;
use nekton_hydro::{AddedMassForm, AddedMassMatrices, Shape};

/// How a robot's root link is held.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Mount {
    /// Free-swimming (six degrees of freedom).
    #[default]
    Free,
    /// Rigidly fixed to the world.
    Fixed,
    /// On a hinge to the world (a pendulum, a roll test).
    Hinge {
        /// Hinge axis in the root link's frame (unit).
        axis: DVec3,
        /// Hinge point in the root link's frame, m.
        anchor: DVec3,
    },
    /// Held at constant depth: the root moves in the horizontal plane of its initial pose and
    /// turns about its vertical axis only (a planar model, as papers 002 and 003 assume).
    Planar,
    /// Every link's motion prescribed: towed at `speed` along the initial heading while `wave`
    /// bends the body (see `prescribed.rs`); the joints only give the rest layout.
    Prescribed {
        /// Tow speed, m/s.
        speed: f64,
        /// The body wave.
        wave: nekton_gait::BodyWave,
    },
    /// On a towing carriage: the root rides a planar joint to the world whose surge, sway and
    /// yaw are driven by stiff servos (see `towing.rs`), at `speed` along the initial heading.
    /// With a `wave`, the carriage also sways and yaws the root with the wave at the root's place
    /// and every joint's servo follows the wave's relative angle; without one, sway and yaw are
    /// held and the robot's gait drives its joints. The carriage's force is the tow force.
    Towed {
        /// Tow speed, m/s.
        speed: f64,
        /// The body wave the rig imposes, if any.
        wave: Option<nekton_gait::BodyWave>,
    },
}

/// One link of a robot spec. Its reference point is its centre of mass.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkSpec {
    /// Name, unique within the robot.
    pub name: String,
    /// Geometry.
    pub shape: Shape,
    /// True mass, kg (> 0).
    pub mass: f64,
    /// Principal inertia about body x, y, z, kg m^2 (each > 0).
    pub inertia: DVec3,
    /// Displaced volume, m^3 (0: no buoyancy).
    pub volume: f64,
    /// Centre of buoyancy relative to the centre of mass, body frame, m.
    pub buoyancy_offset: DVec3,
    /// Added-mass matrices (diagonal, body frame).
    pub added_mass: AddedMassMatrices,
    /// How they were obtained (method and basis), for inspection.
    pub added_mass_basis: String,
    /// How the added mass acts: Kirchhoff's equations, or the acceleration form of block-diagram
    /// models (no Munk moment; `docs/physics.md` section 2.12).
    pub added_mass_form: AddedMassForm,
    /// The added mass with the link's fin retracted, and how it was obtained: on a link that a
    /// gait deploys or retracts, [`LinkSpec::added_mass`] is the deployed one and the link's added
    /// mass blends between the two with the deployment (`docs/physics.md` section 2.9).
    pub retracted_added_mass: Option<(AddedMassMatrices, String)>,
    /// Drag laws.
    pub drag: Vec<DragLaw>,
    /// Linearised implicit drag factor on (`docs/physics.md` section 1).
    pub implicit_drag: bool,
    /// Lateral added mass per unit length at the link's rear tip, kg/m, if the body ends there
    /// (Lighthill's trailing-edge force).
    pub trailing_edge: Option<f64>,
    /// A blade-element fin on the link.
    pub fin: Option<nekton_hydro::fin::BladeFin>,
    /// MuJoCo's ellipsoid fluid model on the link.
    pub fluid: Option<nekton_hydro::mujoco_fluid::EllipsoidFluid>,
    /// Plugins' force models on the link, by their table names.
    pub extra_forces: Vec<ExtraForce>,
}

impl Default for LinkSpec {
    /// A link with nothing set: no name, a zero sphere, no mass (which the validator refuses), and
    /// none of the optional models. For struct-update syntax; [`LinkSpec::new`] starts a valid one.
    fn default() -> Self {
        Self {
            name: String::new(),
            shape: Shape::Sphere { radius: 0.0 },
            mass: 0.0,
            inertia: DVec3::ZERO,
            volume: 0.0,
            buoyancy_offset: DVec3::ZERO,
            added_mass: AddedMassMatrices::ZERO,
            added_mass_basis: "none".to_owned(),
            added_mass_form: AddedMassForm::Kirchhoff,
            retracted_added_mass: None,
            drag: Vec::new(),
            implicit_drag: false,
            trailing_edge: None,
            fin: None,
            fluid: None,
            extra_forces: Vec::new(),
        }
    }
}

impl LinkSpec {
    /// A link of this shape and mass, with the solid shape's inertia, displacing the shape's
    /// volume (buoyancy at the centre of mass), and no added mass, drag or other model until the
    /// `with_` methods add them.
    #[must_use]
    pub fn new(name: impl Into<String>, shape: Shape, mass: f64) -> Self {
        Self {
            name: name.into(),
            shape,
            mass,
            inertia: shape.solid_inertia(mass),
            volume: shape.volume(),
            ..Self::default()
        }
    }

    /// Principal inertia about body x, y, z, kg m^2.
    #[must_use]
    pub fn with_inertia(mut self, inertia: DVec3) -> Self {
        self.inertia = inertia;
        self
    }

    /// Displaced volume, m^3 (0: no buoyancy).
    #[must_use]
    pub fn with_volume(mut self, volume: f64) -> Self {
        self.volume = volume;
        self
    }

    /// Neutrally buoyant in water of this density, kg/m^3: the volume `mass / density` (a
    /// robot trimmed neutral, whatever its shape displaces).
    #[must_use]
    pub fn neutral_in(mut self, density: f64) -> Self {
        self.volume = self.mass / density;
        self
    }

    /// Centre of buoyancy relative to the centre of mass, body frame, m.
    #[must_use]
    pub fn with_buoyancy_offset(mut self, offset: DVec3) -> Self {
        self.buoyancy_offset = offset;
        self
    }

    /// Added-mass matrices (diagonal, body frame) and how they were obtained.
    #[must_use]
    pub fn with_added_mass(mut self, matrices: AddedMassMatrices, basis: impl Into<String>) -> Self {
        self.added_mass = matrices;
        self.added_mass_basis = basis.into();
        self
    }

    /// How the added mass acts (Kirchhoff's equations, or the acceleration form).
    #[must_use]
    pub fn with_added_mass_form(mut self, form: AddedMassForm) -> Self {
        self.added_mass_form = form;
        self
    }

    /// The added mass rapier's mass properties carry part of: the retracted one on a link whose
    /// fin deploys (its change with the deployment is the bridge's), else the link's own.
    #[must_use]
    pub fn held_added_mass(&self) -> &AddedMassMatrices {
        self.retracted_added_mass.as_ref().map_or(&self.added_mass, |(m, _)| m)
    }

    /// The added mass with the link's fin retracted (the link's own added mass is then the
    /// deployed one), and how it was obtained.
    #[must_use]
    pub fn with_retracted_added_mass(mut self, matrices: AddedMassMatrices, basis: impl Into<String>) -> Self {
        self.retracted_added_mass = Some((matrices, basis.into()));
        self
    }

    /// Drag laws.
    #[must_use]
    pub fn with_drag(mut self, laws: Vec<DragLaw>) -> Self {
        self.drag = laws;
        self
    }

    /// The linearised implicit factor on the per-axis drag laws (`docs/physics.md` section 1).
    #[must_use]
    pub fn with_implicit_drag(mut self, implicit: bool) -> Self {
        self.implicit_drag = implicit;
        self
    }

    /// The body ends at this link's rear tip: Lighthill's trailing-edge force with this lateral
    /// added mass per unit length, kg/m.
    #[must_use]
    pub fn with_trailing_edge(mut self, added_mass_per_length: f64) -> Self {
        self.trailing_edge = Some(added_mass_per_length);
        self
    }

    /// A blade-element fin.
    #[must_use]
    pub fn with_fin(mut self, fin: nekton_hydro::fin::BladeFin) -> Self {
        self.fin = Some(fin);
        self
    }

    /// MuJoCo's ellipsoid fluid model.
    #[must_use]
    pub fn with_fluid(mut self, fluid: nekton_hydro::mujoco_fluid::EllipsoidFluid) -> Self {
        self.fluid = Some(fluid);
        self
    }

    /// A plugin's force model (registered in the engine's table under its name).
    #[must_use]
    pub fn with_extra_force(mut self, force: ExtraForce) -> Self {
        self.extra_forces.push(force);
        self
    }
}

/// One joint of a robot spec, joining `child` to `parent` (indices into the links).
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    /// Name, unique within the robot.
    pub name: String,
    /// Parent link index.
    pub parent: usize,
    /// Child link index.
    pub child: usize,
    /// Kind and axis.
    pub kind: JointKind,
    /// Anchor in the parent's frame, m.
    pub parent_anchor: DVec3,
    /// Anchor in the child's frame, m.
    pub child_anchor: DVec3,
    /// Servo, if the joint is actuated (revolute joints only).
    pub servo: Option<PdGains>,
    /// Range of the angle, rad, `[lower, upper]` with `-pi <= lower < upper <= pi` and the rest
    /// angle 0 inside (revolute joints only; rapier's joint limit holds it): MuJoCo's joint
    /// `range`, URDF's `limit`. `None`: the joint turns freely.
    pub range: Option<[f64; 2]>,
    /// A torque motor on the joint (MuJoCo's `motor` actuator), driven by the robot's gait: the
    /// gait's command for the joint is the motor's control `u`, and the joint's torque is
    /// `gear clamp(u, control_range)`, not a PD servo's. Needs a servo of no stiffness, which
    /// carries the rest (its damping, rotor inertia and torque limit). `None`: a servo, or no
    /// actuator.
    pub motor: Option<TorqueMotor>,
}

/// A prescribed external load on a link (world frame, at its centre of mass), on from `start`
/// to `end`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadSpec {
    /// Link index.
    pub link: usize,
    /// Force, N.
    pub force: DVec3,
    /// Torque, N m.
    pub torque: DVec3,
    /// On from, s.
    pub start: f64,
    /// Off from, s.
    pub end: f64,
}

/// Everything the engine needs to build a robot. Morphologies produce one; link 0 is the root.
#[derive(Clone, Debug)]
pub struct RobotSpec {
    /// Unique name.
    pub name: String,
    /// The morphology that built it.
    pub morphology: String,
    /// World position of the root link's centre of mass, m.
    pub position: DVec3,
    /// World orientation of the root link.
    pub rotation: DQuat,
    /// Initial velocity of the whole robot, world frame, m/s: every link starts moving with it
    /// (a free robot only; zero otherwise).
    pub velocity: DVec3,
    /// How the root is held.
    pub mount: Mount,
    /// Armature of the mount's degrees of freedom, added to their diagonal of the joint-space
    /// mass matrix as MuJoCo's joint `armature` is: a [`Mount::Planar`]'s three (along its x and
    /// y, kg, and about its vertical, kg m^2) or a [`Mount::Hinge`]'s one (kg m^2); empty: none.
    pub mount_armature: Vec<f64>,
    /// A [`Mount::Planar`]'s joint point in the root's frame, m: the mount's coordinates are this
    /// point's x and y and the turn about the vertical through it, where its armature acts (a
    /// MuJoCo model's root slides and hinge sit at their body's origin, not at its centre of
    /// mass). Zero, the default: the root's centre of mass.
    pub mount_anchor: DVec3,
    /// Links; link 0 is the root.
    pub links: Vec<LinkSpec>,
    /// Joints; the links must form a tree rooted at link 0.
    pub joints: Vec<JointSpec>,
    /// Gait driving the servoed joints.
    pub gait: Option<Gait>,
    /// How the servos follow it.
    pub control: Control,
    /// Prescribed loads.
    pub loads: Vec<LoadSpec>,
    /// How metrics are taken (`None`: settle three gait periods; a `None` period in it: the
    /// gait's).
    pub metrics: Option<MetricSpec>,
    /// A timed deployment or retraction of links' force models (a retractable fin).
    pub deployment: Option<DeploymentSpec>,
    /// How it is moving at t = 0 beyond its pose and `velocity` (at rest by default).
    pub start: StartMotion,
}

/// How a robot is moving at t = 0 beyond its pose and its `velocity`: some joints bent and
/// turning, a planar robot sliding and turning. At rest by default. A reset's perturbation
/// (Gymnasium's `reset_noise_scale`) sets it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StartMotion {
    /// `(joint name, angle rad, rate rad/s)`: revolute joints only, each angle within the
    /// joint's range (or half a turn).
    pub joints: Vec<(String, f64, f64)>,
    /// A planar robot's root rates along its mount's x and y (m/s) and about its vertical
    /// (rad/s).
    pub planar: DVec3,
}

/// How a robot's servos are driven.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Control {
    /// Each servo's PD (or PID) on its gait's targets, alone.
    #[default]
    Pd,
    /// The robot's inverse dynamics as every servo's feed-forward torque, its PD correcting the
    /// rest (`docs/physics.md` section 7.13).
    ComputedTorque,
}

/// Links whose force models deploy or retract at a time (indices into the links).
#[derive(Clone, Debug, PartialEq)]
pub struct DeploymentSpec {
    /// Links deployed.
    pub deploy: Vec<usize>,
    /// Links retracted.
    pub retract: Vec<usize>,
    /// Start, s.
    pub at: f64,
    /// Duration of the smooth step, s.
    pub blend: f64,
}
