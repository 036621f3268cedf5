//! Components of robots, links and joints.

use bevy_ecs::prelude::{Component, Entity};
use glam::{DQuat, DVec3, Quat, Vec3};
use nekton_gait::PdGains;
use nekton_hydro::Shape;

/// A robot: on the robot's own entity.
#[derive(Component, Clone, Debug)]
pub struct Robot {
    /// Unique name within the scene.
    pub name: String,
    /// Morphology that built it.
    pub morphology: String,
    /// The root link (the head, for a swimmer).
    pub root: Entity,
    /// Links in the order of the robot's spec.
    pub links: Vec<Entity>,
    /// Joints in the order of the robot's spec (entities of their child links).
    pub joints: Vec<Entity>,
    /// Rest length of the body along the root's x axis, fins included, m.
    pub body_length: f64,
    /// Dry mass (sum of link masses, no added mass), kg.
    pub dry_mass: f64,
    /// Spawn order (0 for the first robot of the world).
    pub order: usize,
}

/// A rigid link: on each link entity. Its reference point is its centre of mass.
#[derive(Component, Clone, Debug)]
pub struct Link {
    /// The robot entity.
    pub robot: Entity,
    /// Index in the robot's spec.
    pub index: usize,
    /// Name, unique within the robot.
    pub name: String,
    /// Geometry, centred on the centre of mass.
    pub shape: Shape,
    /// True mass, kg (without added mass).
    pub mass: f64,
    /// Principal moments of inertia about body x, y, z, kg m^2 (without added inertia).
    pub inertia: DVec3,
}

/// A link's kinematic state as rapier computed it (f32, rapier's own precision), world frame.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct LinkState {
    /// Position of the centre of mass, m.
    pub position: Vec3,
    /// Orientation (body to world).
    pub rotation: Quat,
    /// Velocity of the centre of mass, m/s.
    pub linear_velocity: Vec3,
    /// Angular velocity, rad/s.
    pub angular_velocity: Vec3,
    /// Linear acceleration over the last step (finite difference), m/s^2.
    pub linear_acceleration: Vec3,
    /// Angular acceleration over the last step (finite difference), rad/s^2.
    pub angular_acceleration: Vec3,
}

impl LinkState {
    /// Position in f64.
    #[must_use]
    pub fn position_f64(&self) -> DVec3 {
        self.position.as_dvec3()
    }

    /// Orientation in f64, normalised: rapier's f32 quaternion of a free multibody root is not
    /// renormalised as it integrates, and drifts off unit length by about 1e-5 per second of
    /// turning; a non-unit quaternion would scale every vector it turns by its squared length.
    #[must_use]
    pub fn rotation_f64(&self) -> DQuat {
        self.rotation.as_dquat().normalize()
    }
}

/// What kind of joint joins a link to its parent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointKind {
    /// One rotational degree of freedom about `axis` (parent frame, unit).
    Revolute {
        /// Unit axis in the parent's frame (equal to the child's at zero angle).
        axis: DVec3,
    },
    /// Three rotational degrees of freedom.
    Spherical,
    /// No relative motion.
    Fixed,
    /// Free to move in the parent's x-y plane and turn about its z axis (a robot held at constant
    /// depth: the mount of a planar model).
    Planar,
    /// Two rotational degrees of freedom, as two revolutes: about `first` (parent frame), then
    /// about `second` (the intermediate frame, equal to the parent's at zero angle). The spawner
    /// expands it into joints `<name>.1` and `<name>.2` with a small intermediate link
    /// `<name>.stage` (rapier's multibody cannot take a joint with exactly two free angular
    /// degrees of freedom); a spawned [`Joint`] is never of this kind.
    TwoAxis {
        /// First axis (unit), parent frame.
        first: DVec3,
        /// Second axis (unit).
        second: DVec3,
    },
}

/// A joint: on the entity of its child link.
#[derive(Component, Clone, Debug)]
pub struct Joint {
    /// The robot entity.
    pub robot: Entity,
    /// Name, unique within the robot.
    pub name: String,
    /// Parent link entity; `None` for a joint to the world (a mounted robot).
    pub parent: Option<Entity>,
    /// Kind and axis.
    pub kind: JointKind,
    /// Anchor in the parent's frame (for a world joint: the world-fixed frame's origin), m.
    pub parent_anchor: DVec3,
    /// Anchor in the child's frame, m.
    pub child_anchor: DVec3,
    /// Orientation of the world-fixed frame for a joint to the world (identity otherwise).
    pub world_frame: DQuat,
}

/// A PD servo with a torque limit on a revolute joint. Its stiff parts are implicit in rapier's
/// multibody (joint spring and damping), the rest an explicit torque pair; the torque it applied
/// is reported exactly (see the bridge's `servo.rs`).
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct JointServo(pub PdGains);

/// A joint's torque motor: torque `gear clamp(u, control_range)` for the control `u` the gait
/// commands (MuJoCo's `motor` actuator with `gear` and `ctrlrange`, `docs/physics.md` section 7.15).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorqueMotor {
    /// Torque per unit of control, N m.
    pub gear: f64,
    /// The control's range `[lower, upper]`, `lower < upper`.
    pub control_range: [f64; 2],
}

impl TorqueMotor {
    /// The torque for control `u`: `gear clamp(u, lower, upper)`, N m.
    #[must_use]
    pub fn torque(&self, control: f64) -> f64 {
        let [lower, upper] = self.control_range;
        self.gear * control.clamp(lower, upper)
    }

    /// The largest torque it gives, `gear max(|lower|, |upper|)`, N m: its servo's torque limit.
    #[must_use]
    pub fn peak_torque(&self) -> f64 {
        let [lower, upper] = self.control_range;
        self.gear.abs() * lower.abs().max(upper.abs())
    }
}

/// A joint's torque motor, on the joint's entity beside its servo: the gait's command is its
/// control (`drive_gaits`).
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct JointMotor(pub TorqueMotor);

/// What the gait asks of a joint.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct JointTarget {
    /// Target angle, rad.
    pub angle: f64,
    /// Target rate, rad/s.
    pub rate: f64,
    /// Feed-forward torque, N m.
    pub torque: f64,
}

/// A joint's measured state.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct JointState {
    /// Angle about the joint axis, rad (revolute joints; 0 for others).
    pub angle: f64,
    /// Rate about the joint axis, rad/s.
    pub rate: f64,
    /// Torque the servo applied this step, N m.
    pub torque: f64,
    /// The servo was at its motor's limit this step (its stall torque, or its torque-speed line).
    pub saturated: bool,
    /// Integral of the angle error, rad s (a PID servo's memory).
    pub error_integral: f64,
    /// What of the servo's law rapier integrated implicitly this step.
    pub implicit: ImplicitServo,
}

/// The part of a servo's law that rapier integrates implicitly in one step: a joint spring of
/// `stiffness` toward `rest` and a joint damping, `tau = stiffness (rest - q) - damping qd` at
/// the end-of-step state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ImplicitServo {
    /// Spring stiffness, N m/rad.
    pub stiffness: f64,
    /// Spring rest angle, rad.
    pub rest: f64,
    /// Damping, N m s/rad.
    pub damping: f64,
}
