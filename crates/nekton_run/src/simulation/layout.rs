//! The names and entities of a built scene's robots, looked up once.

use super::{Simulation, SimulationError};
use nekton_core::bevy_ecs::prelude::Entity;
use nekton_core::{Engine, Joint, JointServo, Link, Robot};

/// A robot of the scene, by its place in scene order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct RobotId(pub(super) usize);

/// A link of a robot, by its place in the robot's links.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct LinkId {
    pub(super) robot: usize,
    pub(super) index: usize,
}

/// A joint of a robot, by its place in the robot's joints.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct JointId {
    pub(super) robot: usize,
    pub(super) index: usize,
}

impl RobotId {
    /// Its place in scene order (the index of its entry in every per-robot read).
    #[must_use]
    pub fn index(self) -> usize {
        self.0
    }
}

impl LinkId {
    /// Its place among its robot's links.
    #[must_use]
    pub fn index(self) -> usize {
        self.index
    }
}

impl JointId {
    /// Its place among its robot's joints.
    #[must_use]
    pub fn index(self) -> usize {
        self.index
    }
}

/// A robot as the handle reads it: its names, in the order the reads fill them, its dry mass and
/// its length.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotDescription {
    /// The robot's name.
    pub name: String,
    /// Its links (the root first).
    pub links: Vec<String>,
    /// Its joints (a mounted robot's mount among them).
    pub joints: Vec<String>,
    /// Its joints that have a servo (those a held target or torque can drive), in joint order.
    pub driven: Vec<String>,
    /// Its dry mass (its links' masses, no added mass), kg.
    pub dry_mass: f64,
    /// Its rest length along the root's x axis, fins included, m.
    pub body_length: f64,
}

/// A robot's entities, and its driven joints' ids.
pub(super) struct RobotEntities {
    pub(super) entity: Entity,
    pub(super) links: Vec<Entity>,
    pub(super) joints: Vec<Entity>,
    pub(super) driven: Vec<JointId>,
}

/// Every robot's names and entities, in scene order.
pub(super) struct Layout {
    pub(super) public: Vec<RobotDescription>,
    pub(super) robots: Vec<RobotEntities>,
}

impl Layout {
    /// The layout of a built engine.
    pub(super) fn of(engine: &Engine) -> Self {
        let world = engine.world();
        let (mut public, mut robots) = (Vec::new(), Vec::new());
        for entity in engine.robot_entities() {
            let Some(robot) = world.get::<Robot>(entity) else { continue };
            public.push(RobotDescription {
                name: robot.name.clone(),
                links: robot
                    .links
                    .iter()
                    .map(|&e| world.get::<Link>(e).map(|l| l.name.clone()).unwrap_or_default())
                    .collect(),
                joints: robot
                    .joints
                    .iter()
                    .map(|&e| world.get::<Joint>(e).map(|j| j.name.clone()).unwrap_or_default())
                    .collect(),
                driven: robot
                    .joints
                    .iter()
                    .filter(|&&e| world.get::<JointServo>(e).is_some())
                    .map(|&e| world.get::<Joint>(e).map(|j| j.name.clone()).unwrap_or_default())
                    .collect(),
                dry_mass: robot.dry_mass,
                body_length: robot.body_length,
            });
            let robot_index = robots.len();
            let driven = robot
                .joints
                .iter()
                .enumerate()
                .filter(|(_, e)| world.get::<JointServo>(**e).is_some())
                .map(|(index, _)| JointId { robot: robot_index, index })
                .collect();
            robots.push(RobotEntities { entity, links: robot.links.clone(), joints: robot.joints.clone(), driven });
        }
        Self { public, robots }
    }
}

/// The position of `name` in `names`, or the error that lists them.
fn position(names: &[String], name: &str, what: &'static str, of: &str) -> Result<usize, SimulationError> {
    names.iter().position(|n| n == name).ok_or_else(|| SimulationError::Unknown {
        what,
        name: name.to_owned(),
        of: of.to_owned(),
        known: if names.is_empty() { String::new() } else { format!(" (there are: {})", names.join(", ")) },
    })
}

impl Simulation {
    /// The robot named `name`.
    ///
    /// # Errors
    /// No robot of that name (the error lists those there are).
    pub fn robot(&self, name: &str) -> Result<RobotId, SimulationError> {
        if let Some(index) = self.layout.public.iter().position(|r| r.name == name) {
            return Ok(RobotId(index));
        }
        let names: Vec<String> = self.layout.public.iter().map(|r| r.name.clone()).collect();
        position(&names, name, "robot", "").map(RobotId)
    }

    /// The ids of `robot`'s driven joints (those with a servo), in joint order: what
    /// [`RobotDescription::driven`] names.
    #[must_use]
    pub fn driven_joints(&self, robot: RobotId) -> &[JointId] {
        &self.layout.robots[robot.0].driven
    }

    /// The link named `name` of `robot`.
    ///
    /// # Errors
    /// No link of that name (the error lists the robot's).
    pub fn link(&self, robot: RobotId, name: &str) -> Result<LinkId, SimulationError> {
        let layout = &self.layout.public[robot.0];
        let index = position(&layout.links, name, "link", &format!(" of robot `{}`", layout.name))?;
        Ok(LinkId { robot: robot.0, index })
    }

    /// The joint named `name` of `robot`.
    ///
    /// # Errors
    /// No joint of that name (the error lists the robot's).
    pub fn joint(&self, robot: RobotId, name: &str) -> Result<JointId, SimulationError> {
        let layout = &self.layout.public[robot.0];
        let index = position(&layout.joints, name, "joint", &format!(" of robot `{}`", layout.name))?;
        Ok(JointId { robot: robot.0, index })
    }

    /// The entity of a link.
    pub(super) fn link_entity(&self, link: LinkId) -> Entity {
        self.layout.robots[link.robot].links[link.index]
    }

    /// The entity of a joint.
    pub(super) fn joint_entity(&self, joint: JointId) -> Entity {
        self.layout.robots[joint.robot].joints[joint.index]
    }

    /// What a value set on a joint is called in an error.
    pub(super) fn joint_label(&self, joint: JointId) -> String {
        let robot = &self.layout.public[joint.robot];
        format!("joint `{}` of robot `{}`", robot.joints[joint.index], robot.name)
    }

    /// What a value set on a link is called in an error.
    pub(super) fn link_label(&self, link: LinkId) -> String {
        let robot = &self.layout.public[link.robot];
        format!("link `{}` of robot `{}`", robot.links[link.index], robot.name)
    }

    /// The entity of a robot and its name.
    pub(super) fn robot_entity(&self, robot: RobotId) -> (Entity, &str) {
        (self.layout.robots[robot.0].entity, &self.layout.public[robot.0].name)
    }
}
