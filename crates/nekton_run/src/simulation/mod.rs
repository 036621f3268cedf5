//! The engine handle for front ends other than the command line (the Python package, a GUI, a
//! test): a scene loaded with its overrides and built, stepped, read into the caller's buffers,
//! steered between steps, and reset.
//!
//! Robots, links and joints are named once ([`Simulation::robot`], [`Simulation::joint`],
//! [`Simulation::link`]) and then addressed by index, so that the loop of a learning agent looks
//! nothing up. Reading and stepping allocate nothing once the first step has run (a test counts).

#[cfg(test)]
mod allocation;
mod layout;
mod perturb;
mod steer;

pub use layout::{JointId, LinkId, RobotDescription, RobotId};
pub use perturb::Perturbation;

use crate::recorder::Recorder;
use crate::run::{RunControl, RunError, RunOutcome, run_scene};
use layout::Layout;
use nekton_core::bevy_ecs::prelude::{Component, Entity};
use nekton_core::hydro::Wrench;
use nekton_core::{Divergence, Engine, JointState, LinkState, Problem, RobotSummary};
use nekton_scene::{Assignment, LoadedScene, Registry, SceneError, SceneSource, load_source_with};
use thiserror::Error;

/// Why the handle could not do what it was asked.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SimulationError {
    /// The scene, an override, or the robots it builds, with the location the command line shows.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// The run diverged (this step and every later one): the robot, link, step and time.
    #[error(transparent)]
    Diverged(#[from] Divergence),
    /// No robot, link or joint of that name.
    #[error("{what} `{name}`{of} is not in the scene{known}")]
    Unknown {
        /// `robot`, `link` or `joint`.
        what: &'static str,
        /// The name asked for.
        name: String,
        /// Whose it would be (` of robot `fish``), or nothing.
        of: String,
        /// The names there are (`: a, b`), or nothing.
        known: String,
    },
    /// A buffer of the wrong length.
    #[error("{what}: the buffer holds {got} entries, expected {expected}")]
    Buffer {
        /// What was read.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The length it must have.
        expected: usize,
    },
    /// A value set between steps that the engine cannot take.
    #[error("{what}: {problem}")]
    Value {
        /// What was set (`joint tail of robot fish: target angle`).
        what: String,
        /// What is wrong with it.
        problem: Problem,
    },
    /// A command on something that cannot take it (a target on a joint without a servo, a
    /// gait parameter on a robot without a gait or a gait without the parameter).
    #[error("{0}")]
    Refused(String),
}

/// A scene built into an engine, with the scene kept to reset from.
pub struct Simulation {
    scene: LoadedScene,
    engine: Engine,
    layout: Layout,
}

impl std::fmt::Debug for Simulation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulation")
            .field("scene", &self.scene.source.path)
            .field("time", &self.engine.time())
            .field("robots", &self.layout.public)
            .finish_non_exhaustive()
    }
}

/// Everything the engine reads ([`Engine::link_state`], [`Engine::summaries`],
/// [`Engine::cycles`], reports, contacts, time) reads on the handle; stepping and steering go
/// through the handle's own methods.
impl std::ops::Deref for Simulation {
    type Target = Engine;

    fn deref(&self) -> &Engine {
        &self.engine
    }
}

impl Simulation {
    /// The scene in `source` with `assignments` applied in order (`--set`'s), built.
    ///
    /// # Errors
    /// The scene's or an assignment's error, located in the text; a robot that cannot be built.
    pub fn from_source(
        source: &SceneSource,
        registry: &Registry,
        assignments: &[Assignment],
    ) -> Result<Self, SimulationError> {
        Self::new(load_source_with(source, registry, assignments)?)
    }

    /// The scene file at `path` with `assignments` applied in order, built.
    ///
    /// # Errors
    /// As [`Self::from_source`], and a file that cannot be read.
    pub fn load(path: &str, registry: &Registry, assignments: &[Assignment]) -> Result<Self, SimulationError> {
        Self::new(nekton_scene::load_scene_with(path, registry, assignments)?)
    }

    /// A loaded scene, built.
    ///
    /// # Errors
    /// A robot that cannot be built (outside the pool, overlapping another).
    pub fn new(scene: LoadedScene) -> Result<Self, SimulationError> {
        let engine = scene.build_engine()?;
        let layout = Layout::of(&engine);
        Ok(Self { scene, engine, layout })
    }

    /// The scene it was built from.
    #[must_use]
    pub fn scene(&self) -> &LoadedScene {
        &self.scene
    }

    /// The steps of the scene's duration.
    #[must_use]
    pub fn scene_steps(&self) -> u64 {
        (self.scene.duration / self.scene.settings.dt).round() as u64
    }

    /// Advances `n` steps.
    ///
    /// # Errors
    /// The divergence, at the step it was seen (the state read afterwards is that step's).
    pub fn step(&mut self, n: u64) -> Result<(), SimulationError> {
        for _ in 0..n {
            self.engine.step()?;
        }
        Ok(())
    }

    /// Runs `duration` seconds, sampling every `record_every` steps into `recorders`: the run
    /// loop of `nekton run`, from the engine's present state.
    ///
    /// # Errors
    /// A recorder's failure (a divergence is an outcome).
    pub fn run(
        &mut self,
        duration: f64,
        record_every: u64,
        recorders: &mut [&mut dyn Recorder],
        control: RunControl<'_>,
    ) -> Result<RunOutcome, RunError> {
        run_scene(&mut self.engine, duration, record_every, recorders, control)
    }

    /// Runs the scene's duration with no recorder.
    ///
    /// # Errors
    /// The divergence.
    pub fn run_through(&mut self) -> Result<(), SimulationError> {
        self.step(self.scene_steps())
    }

    /// Back to the state the scene builds: time 0, every held command and load gone.
    ///
    /// # Errors
    /// None for a scene that was built once; kept for the seeded form's sake.
    pub fn reset(&mut self) -> Result<(), SimulationError> {
        self.engine = self.scene.build_engine()?;
        self.layout = Layout::of(&self.engine);
        Ok(())
    }

    /// Back to the scene's state with every free or planar robot's pose and velocity moved by
    /// `perturbation`, drawn from `seed` (the same seed gives the same state bit for bit).
    ///
    /// # Errors
    /// A perturbation out of range, or one that moves a robot outside the pool or into another.
    pub fn reset_perturbed(&mut self, seed: u64, perturbation: &Perturbation) -> Result<(), SimulationError> {
        perturbation.check()?;
        let mut scene = self.scene.clone();
        perturbation.apply(seed, &mut scene.robots);
        self.engine = scene.build_engine()?;
        self.layout = Layout::of(&self.engine);
        Ok(())
    }

    /// Every robot's names: its links and joints in the order the reads fill them.
    #[must_use]
    pub fn robots(&self) -> &[RobotDescription] {
        &self.layout.public
    }

    /// The names of the force models, in the order [`Self::read_wrenches`] gives each link's.
    pub fn force_model_names(&self) -> impl Iterator<Item = &str> {
        self.engine.force_models().iter().map(|(_, info)| info.name.as_str())
    }

    /// Every robot's root link state, in scene order, into `out` (one per robot).
    ///
    /// # Errors
    /// A buffer of another length.
    pub fn read_roots(&self, out: &mut [LinkState]) -> Result<(), SimulationError> {
        self.read_each("root states", self.layout.robots.iter().map(|r| r.links[0]), out)
    }

    /// One robot's link states, in its links' order, into `out`.
    ///
    /// # Errors
    /// A buffer of another length.
    pub fn read_links(&self, robot: RobotId, out: &mut [LinkState]) -> Result<(), SimulationError> {
        self.read_each("link states", self.layout.robots[robot.0].links.iter().copied(), out)
    }

    /// One robot's joint states (angle, rate, the torque its servo applied), in its joints'
    /// order, into `out`.
    ///
    /// # Errors
    /// A buffer of another length.
    pub fn read_joints(&self, robot: RobotId, out: &mut [JointState]) -> Result<(), SimulationError> {
        self.read_each("joint states", self.layout.robots[robot.0].joints.iter().copied(), out)
    }

    /// Each entity's `C` into `out`, one per entity.
    fn read_each<C: Component + Copy + Default>(
        &self,
        what: &'static str,
        entities: impl ExactSizeIterator<Item = Entity>,
        out: &mut [C],
    ) -> Result<(), SimulationError> {
        check_length(what, out.len(), entities.len())?;
        let world = self.engine.world();
        for (slot, e) in out.iter_mut().zip(entities) {
            *slot = world.get::<C>(e).copied().unwrap_or_default();
        }
        Ok(())
    }

    /// One robot's wrenches of the last step, link by link and on each link model by model in
    /// the order of [`Self::force_model_names`] (world frame, about the link's centre of mass), into
    /// `out` (links x models entries).
    ///
    /// # Errors
    /// A buffer of another length.
    pub fn read_wrenches(&self, robot: RobotId, out: &mut [Wrench]) -> Result<(), SimulationError> {
        let entities = &self.layout.robots[robot.0].links;
        let table = self.engine.force_models();
        check_length("wrenches", out.len(), entities.len() * table.len())?;
        let world = self.engine.world();
        for (row, &e) in out.chunks_exact_mut(table.len().max(1)).zip(entities) {
            let wrench = world.get::<nekton_core::LinkWrench>(e);
            for (slot, (id, _)) in row.iter_mut().zip(table.iter()) {
                *slot = wrench.map_or(Wrench::ZERO, |w| w.of(id));
            }
        }
        Ok(())
    }

    /// One robot's summary so far (U, St, A/L, P+, CoT, ...) into `out`, whose names keep their
    /// capacity: once it has held this robot's, it allocates nothing.
    pub fn read_summary(&self, robot: RobotId, out: &mut RobotSummary) {
        self.engine.summary_into(self.layout.robots[robot.0].entity, out);
    }
}

/// Whether a buffer has the length a read fills.
fn check_length(what: &'static str, got: usize, expected: usize) -> Result<(), SimulationError> {
    if got == expected { Ok(()) } else { Err(SimulationError::Buffer { what, got, expected }) }
}
