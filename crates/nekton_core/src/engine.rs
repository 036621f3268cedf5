//! The engine: a world, its step schedule, and what can be read of it.

use crate::bridge::{DivergenceReport, LinkBody, PhysicsBridge, PoolSpec};
use crate::components::{Joint, JointState, JointTarget, Link, LinkState, Robot};
use crate::error::{Divergence, EngineError, SpawnError};
use crate::extensions::Extensions;
use crate::forces::{AddedMass, Buoyancy, ForceModelId, ForceModels, LinkModels, LinkWrench, Parameter};
use crate::measure::{CycleRecord, JointMetrics, RobotMetrics, RobotSummary};
use crate::schedule::{StepSchedule, build_schedule};
use crate::spawn::{RobotSpec, spawn_robot};
use crate::water::{SimClock, Water};
use bevy_ecs::prelude::{Entity, World};
use glam::{DVec3, Quat, Vec3};
use nekton_hydro::{AddedMassMatrices, Shape};

/// Settings of a world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EngineSettings {
    /// Fixed timestep, s (1 ms by default).
    pub dt: f64,
    /// The water.
    pub water: Water,
    /// rapier substeps per step (1 by default: more makes rapier apply user forces to a
    /// multibody's first substep one step late).
    pub solver_iterations: usize,
    /// Speed beyond which a link counts as diverged, m/s (50 by default; rapier caps at 400).
    pub max_speed: f64,
    /// Angular speed beyond which a link counts as diverged, rad/s (2000 by default).
    pub max_angular_speed: f64,
    /// The pool's floor and walls, if any.
    pub pool: Option<PoolSpec>,
    /// Links get colliders and touch each other, the floor and the walls.
    pub contacts: bool,
    /// Threads the pool is stepped on (1 by default). With contacts off, robots cannot touch, and
    /// the pool is split into this many rapier worlds, robots dealt round robin in spawn order,
    /// stepped in parallel; with contacts on it stays one world. Every result is the same for
    /// every value (a robot's step reads nothing of the robots it cannot touch).
    pub threads: usize,
}

/// What the spawner reads and keeps (a world resource): whether links get colliders, and the robots
/// spawned so far. One resource, not two: in bevy_ecs 0.20 a resource is an entity, and a second
/// one changed the last digits of the servos' paired torques summed on a link (the actuator column
/// of `--forces`), the order they are summed in; the motion was unchanged.
#[derive(bevy_ecs::prelude::Resource)]
pub(crate) struct Spawner {
    /// Links get colliders.
    pub contacts: bool,
    /// The robots spawned so far.
    pub spawned: crate::spawn::Spawned,
}

impl Default for EngineSettings {
    fn default() -> Self {
        Self {
            dt: 1e-3,
            water: Water::default(),
            solver_iterations: 1,
            max_speed: 50.0,
            max_angular_speed: 2000.0,
            pool: None,
            contacts: false,
            threads: 1,
        }
    }
}

/// A simulated pool: the ECS world with its robots and the rapier world, stepped by one schedule.
/// It is `Send`: sweeps run one engine per worker thread.
pub struct Engine {
    world: World,
    schedule: StepSchedule,
    /// Robot entities in spawn order.
    robots: Vec<Entity>,
}

/// A robot's state for recorders: the root link's state and every joint's.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotReport {
    /// Robot name.
    pub name: String,
    /// Root position, m (rapier's f32).
    pub position: Vec3,
    /// Root orientation.
    pub rotation: Quat,
    /// Root velocity, m/s.
    pub linear_velocity: Vec3,
    /// Root angular velocity, rad/s.
    pub angular_velocity: Vec3,
    /// Joints in the robot's order.
    pub joints: Vec<JointReport>,
}

/// A joint's state for recorders.
#[derive(Clone, Debug, PartialEq)]
pub struct JointReport {
    /// Joint name.
    pub name: String,
    /// Measured state.
    pub state: JointState,
    /// Target.
    pub target: JointTarget,
    /// Power and work.
    pub metrics: JointMetrics,
}

/// What the engine built for a link (for `nekton inspect`).
#[derive(Clone, Debug, PartialEq)]
pub struct LinkReport {
    /// Robot name.
    pub robot: String,
    /// Link name.
    pub link: String,
    /// Geometry.
    pub shape: Shape,
    /// True mass, kg.
    pub mass: f64,
    /// Own principal inertia, kg m^2.
    pub inertia: DVec3,
    /// Mass rapier holds (true plus isotropic added), kg.
    pub rapier_mass: f64,
    /// Principal inertia rapier holds (own plus added), kg m^2.
    pub rapier_inertia: DVec3,
    /// Added-mass matrices (body frame).
    pub added_mass: AddedMassMatrices,
    /// How they were obtained (method and basis).
    pub added_mass_basis: String,
    /// Displaced volume, m^3.
    pub volume: f64,
    /// Centre of buoyancy relative to the centre of mass, body frame, m.
    pub buoyancy_offset: DVec3,
    /// The motion is prescribed (kinematic): forces are measured, not applied.
    pub prescribed: bool,
    /// The force models attached, in id order, with their parameters.
    pub models: Vec<ModelReport>,
}

/// A force model on a link, for `nekton inspect`.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelReport {
    /// The model.
    pub id: ForceModelId,
    /// Its name in the table.
    pub name: String,
    /// Its parameters on this link.
    pub parameters: Vec<Parameter>,
}

impl Engine {
    /// An empty pool with the built-in force models and controllers.
    pub fn new(settings: EngineSettings) -> Result<Self, EngineError> {
        Self::with_extensions(settings, &Extensions::new())
    }

    /// An empty pool with the force models and controllers of `extensions` (the built-ins and
    /// the plugins').
    pub fn with_extensions(settings: EngineSettings, extensions: &Extensions) -> Result<Self, EngineError> {
        crate::rules::time_step(settings.dt).map_err(|problem| EngineError::Setting { what: "dt", problem })?;
        crate::rules::water(&settings.water)
            .map_err(|(what, problem)| EngineError::Setting { what: water_field(what), problem })?;
        for (what, value) in [("max speed", settings.max_speed), ("max angular speed", settings.max_angular_speed)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(EngineError::NotPositive { what, value });
            }
        }
        crate::rules::solver_iterations(settings.solver_iterations)
            .map_err(|problem| EngineError::Setting { what: "solver iterations", problem })?;
        crate::rules::threads(settings.threads).map_err(|problem| EngineError::Setting { what: "threads", problem })?;
        let mut world = World::new();
        world.insert_resource(settings.water);
        world.insert_resource(SimClock { dt: settings.dt, step: 0 });
        world.insert_resource(PhysicsBridge::new(
            settings.dt,
            settings.solver_iterations,
            settings.max_speed,
            settings.max_angular_speed,
        ));
        if !settings.contacts {
            world.resource_mut::<PhysicsBridge>().spread_over(settings.threads);
        }
        world.insert_resource(DivergenceReport::default());
        world.insert_resource(Spawner { contacts: settings.contacts, spawned: Default::default() });
        world.insert_resource(extensions.models().clone());
        if let Some(pool) = &settings.pool {
            world.resource_mut::<PhysicsBridge>().insert_pool(pool);
            world.insert_resource(*pool);
        }
        Ok(Self { world, schedule: build_schedule(extensions), robots: Vec::new() })
    }

    /// Builds a robot from its spec.
    pub fn spawn_robot(&mut self, spec: RobotSpec) -> Result<Entity, SpawnError> {
        let robot = spawn_robot(&mut self.world, spec)?;
        self.robots.push(robot);
        Ok(robot)
    }

    /// Every robot's entity, in spawn order.
    #[must_use]
    pub fn robot_entities(&self) -> Vec<Entity> {
        self.robots.clone()
    }

    /// Advances one step. A divergence stops the run: this and every later call return it.
    pub fn step(&mut self) -> Result<(), Divergence> {
        if let Some(divergence) = &self.world.resource::<DivergenceReport>().0 {
            return Err(divergence.clone());
        }
        self.schedule.run(&mut self.world);
        match &self.world.resource::<DivergenceReport>().0 {
            Some(divergence) => Err(divergence.clone()),
            None => Ok(()),
        }
    }

    /// Simulated time, s.
    #[must_use]
    pub fn time(&self) -> f64 {
        self.world.resource::<SimClock>().time()
    }

    /// Steps completed.
    #[must_use]
    pub fn steps(&self) -> u64 {
        self.world.resource::<SimClock>().step
    }

    /// Timestep, s.
    #[must_use]
    pub fn dt(&self) -> f64 {
        self.world.resource::<SimClock>().dt
    }

    /// The ECS world, for systems and recorders that read components.
    #[must_use]
    pub fn world(&self) -> &World {
        &self.world
    }

    /// The ECS world, mutable (a plugin adding components to a robot's links after spawning).
    pub fn world_mut(&mut self) -> &mut World {
        &mut self.world
    }

    /// How many rapier worlds the pool is stepped in (more than one only with contacts off and
    /// `threads` above 1: see [`EngineSettings::threads`]).
    #[must_use]
    pub fn partitions(&self) -> usize {
        self.world.resource::<PhysicsBridge>().partitions.len()
    }

    /// Every robot, with its entity, in spawn order.
    fn robots_in_order(&self) -> impl Iterator<Item = (Entity, &Robot)> {
        self.robots.iter().filter_map(|&e| self.world.get::<Robot>(e).map(|r| (e, r)))
    }

    /// Every robot's state, in spawn order.
    #[must_use]
    pub fn robot_reports(&self) -> Vec<RobotReport> {
        self.robots_in_order()
            .map(|(_, robot)| {
                let root = *self.world.get::<LinkState>(robot.root).expect("robot root has a state");
                let joints = robot
                    .joints
                    .iter()
                    .map(|&e| JointReport {
                        name: self.world.get::<Joint>(e).map(|j| j.name.clone()).unwrap_or_default(),
                        state: self.world.get::<JointState>(e).copied().unwrap_or_default(),
                        target: self.world.get::<JointTarget>(e).copied().unwrap_or_default(),
                        metrics: self.world.get::<JointMetrics>(e).copied().unwrap_or_default(),
                    })
                    .collect();
                RobotReport {
                    name: robot.name.clone(),
                    position: root.position,
                    rotation: root.rotation,
                    linear_velocity: root.linear_velocity,
                    angular_velocity: root.angular_velocity,
                    joints,
                }
            })
            .collect()
    }

    /// Every robot's summary so far, in spawn order.
    #[must_use]
    pub fn summaries(&self) -> Vec<RobotSummary> {
        let (time, water) = (self.time(), self.world.resource::<crate::water::Water>());
        self.robots_in_order()
            .filter_map(|(e, robot)| self.world.get::<RobotMetrics>(e).map(|m| m.summary(robot, time, water)))
            .collect()
    }

    /// Every robot's whole gait cycles so far, in spawn order.
    #[must_use]
    pub fn cycles(&self) -> Vec<(String, Vec<CycleRecord>)> {
        self.robots_in_order()
            .map(|(e, robot)| {
                (robot.name.clone(), self.world.get::<RobotMetrics>(e).map(|m| m.cycles.clone()).unwrap_or_default())
            })
            .collect()
    }

    /// The state of one robot's root link (what its [`RobotReport`] shows), without building the
    /// report.
    #[must_use]
    pub fn root_state(&self, robot: &str) -> Option<LinkState> {
        let robot = self.find_robot(robot)?;
        self.world.get::<LinkState>(robot.root).copied()
    }

    /// The state of one link of one robot.
    #[must_use]
    pub fn link_state(&self, robot: &str, link: &str) -> Option<LinkState> {
        let robot = self.find_robot(robot)?;
        robot.links.iter().find_map(|&e| {
            let l = self.world.get::<Link>(e)?;
            (l.name == link).then(|| *self.world.get::<LinkState>(e).expect("links have states"))
        })
    }

    /// The wrench on one link of one robot this step, with its per-model breakdown.
    #[must_use]
    pub fn link_wrench(&self, robot: &str, link: &str) -> Option<LinkWrench> {
        let robot = self.find_robot(robot)?;
        robot.links.iter().find_map(|&e| {
            let l = self.world.get::<Link>(e)?;
            (l.name == link).then(|| self.world.get::<LinkWrench>(e).cloned().unwrap_or_default())
        })
    }

    /// What a robot has touched so far.
    #[must_use]
    pub fn contacts(&self, robot: &str) -> Option<crate::bridge::RobotContacts> {
        let (entity, _) = self.robots_in_order().find(|(_, r)| r.name == robot)?;
        self.world.get::<crate::bridge::RobotContacts>(entity).copied()
    }

    /// The state of one joint of one robot (`mount` for the hinge of a mounted robot).
    #[must_use]
    pub fn joint_state(&self, robot: &str, joint: &str) -> Option<JointState> {
        let e = self.joint_entity(robot, joint)?;
        Some(self.world.get::<JointState>(e).copied().unwrap_or_default())
    }

    /// What the gait and the controller ask of one joint of one robot for the step just taken: its
    /// target angle and rate at the step's end and its feed-forward torque (computed torque's).
    #[must_use]
    pub fn joint_target(&self, robot: &str, joint: &str) -> Option<JointTarget> {
        let e = self.joint_entity(robot, joint)?;
        Some(self.world.get::<JointTarget>(e).copied().unwrap_or_default())
    }

    /// The entity of one joint of one robot, by name.
    fn joint_entity(&self, robot: &str, joint: &str) -> Option<Entity> {
        let robot = self.find_robot(robot)?;
        robot.joints.iter().copied().find(|&e| self.world.get::<Joint>(e).is_some_and(|j| j.name == joint))
    }

    /// The carriage of a towed robot (`mount: Towed`): its targets and the force it applied over
    /// the last step.
    #[must_use]
    pub fn carriage(&self, robot: &str) -> Option<crate::towing::Carriage> {
        let robot = self.find_robot(robot)?;
        self.world.get::<crate::towing::Carriage>(robot.root).copied()
    }

    /// A robot's gait as the spawner completed it (a body wave's link lengths filled in from the
    /// rest layout), if it has one.
    #[must_use]
    pub fn gait(&self, robot: &str) -> Option<&crate::control::Gait> {
        let (entity, _) = self.robots_in_order().find(|(_, r)| r.name == robot)?;
        self.world.get::<crate::control::RobotGait>(entity).map(|g| &g.0)
    }

    fn find_robot(&self, name: &str) -> Option<&Robot> {
        self.robots_in_order().map(|(_, r)| r).find(|r| r.name == name)
    }

    /// The force-model table.
    #[must_use]
    pub fn force_models(&self) -> &ForceModels {
        self.world.resource::<ForceModels>()
    }

    /// What the engine built for every link, in spawn order.
    #[must_use]
    pub fn link_reports(&self) -> Vec<LinkReport> {
        let robots = self.robots_in_order();
        let bridge = self.world.resource::<PhysicsBridge>();
        let table = self.world.resource::<ForceModels>();
        let mut reports = Vec::new();
        for (_, robot) in robots {
            for &e in &robot.links {
                let entity = self.world.entity(e);
                let link = entity.get::<Link>().expect("robot links are links");
                let body = *entity.get::<LinkBody>().expect("links have bodies");
                let (rapier_mass, rapier_inertia) = bridge.mass_properties(body).unwrap_or_default();
                let buoyancy = entity.get::<Buoyancy>();
                let added = entity.get::<AddedMass>();
                let models = entity
                    .get::<LinkModels>()
                    .map(|m| m.0.as_slice())
                    .unwrap_or_default()
                    .iter()
                    .map(|&id| {
                        let info = table.info(id);
                        let parameters = info.parameters.map(|read| read(&entity)).unwrap_or_default();
                        ModelReport { id, name: info.name.clone(), parameters }
                    })
                    .collect();
                reports.push(LinkReport {
                    robot: robot.name.clone(),
                    link: link.name.clone(),
                    shape: link.shape,
                    mass: link.mass,
                    inertia: link.inertia,
                    rapier_mass,
                    rapier_inertia,
                    added_mass: added.map(|a| a.matrices).unwrap_or_default(),
                    added_mass_basis: added.map_or_else(|| "none".to_owned(), |a| a.basis.clone()),
                    volume: buoyancy.map_or(0.0, |b| b.volume),
                    buoyancy_offset: buoyancy.map_or(DVec3::ZERO, |b| b.centre_offset),
                    prescribed: entity.get::<crate::prescribed::PrescribedLink>().is_some(),
                    models,
                });
            }
        }
        reports
    }
}

/// An engine moves to another thread (a sweep's worker) as a whole.
const _: fn() = || {
    fn send<T: Send>() {}
    send::<Engine>();
};

/// The setting a water field names, for [`EngineError::Setting`].
fn water_field(field: &str) -> &'static str {
    match field {
        "density" => "water density",
        "viscosity" => "water viscosity",
        "current" => "water current",
        _ => "gravity",
    }
}
