//! What an engine is built with: the force-model table and the systems that compute the models
//! and drive the joints, in the order they were registered.
//!
//! The built-in models and controllers register here through the same calls a plugin makes
//! ([`Extensions::new`]); a plugin's systems run after them, in registration order, inside their
//! step set, so that runs stay deterministic. One [`Extensions`] serves any number of engines
//! (each gets its own copy of every system).

use crate::components::{Link, LinkState};
use crate::control;
use crate::control::Deployable;
use crate::forces::models::body_velocity;
use crate::forces::{ForceModelId, ForceModelInfo, ForceModels, LinkWrench, TableError};
use crate::schedule::{AddSystems, Needs, Slot, StepSchedule, adder, has};
use crate::water::{SimClock, Water};
use bevy_ecs::prelude::{Component, IntoScheduleConfigs, Query, Res};
use bevy_ecs::system::ScheduleSystem;
use nekton_hydro::{BodyVelocity, Wrench};

/// A registration: what its systems wait for (none: they run from the first step), and its adder.
type Registration = (Option<Needs>, AddSystems);

/// What a force model's function sees of a link, each step.
pub struct LinkContext<'a> {
    /// The link.
    pub link: &'a Link,
    /// Its state at the start of the step (world frame).
    pub state: &'a LinkState,
    /// Its velocity relative to the water, body frame (`docs/physics.md`, preamble).
    pub velocity: BodyVelocity,
    /// The water.
    pub water: &'a Water,
    /// Simulated time at the start of the step, s.
    pub time: f64,
    /// Timestep, s.
    pub dt: f64,
    /// How far the link is deployed (0 retracted, 1 deployed; 1 for a link that does not deploy).
    pub deployed: f64,
}

/// A force model as a function: its component on a link and what it sees of the link, to the
/// wrench it adds (world frame, about the link's centre of mass).
pub type LinkForce<C> = fn(&C, &LinkContext<'_>) -> Wrench;

/// The force models, their systems and the controllers of an engine.
#[derive(Clone)]
pub struct Extensions {
    models: ForceModels,
    control: Vec<Registration>,
    hydro: Vec<Registration>,
}

impl std::fmt::Debug for Extensions {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Extensions")
            .field("models", &self.models)
            .field("control systems", &self.control.len())
            .field("hydro systems", &self.hydro.len())
            .finish()
    }
}

impl Default for Extensions {
    fn default() -> Self {
        Self::new()
    }
}

impl Extensions {
    /// The built-in models and controllers, registered in their fixed order.
    #[must_use]
    pub fn new() -> Self {
        let mut ext = Self { models: ForceModels::default(), control: Vec::new(), hydro: Vec::new() };
        crate::forces::register_builtins(&mut ext);
        ext.add_control_system_for::<control::RobotGait, _>(control::drive_gaits);
        ext.add_control_system_for::<control::Deployment, _>(control::deploy_links);
        ext.add_control_system_for::<crate::towing::Towing, _>(crate::towing::drive_towing);
        ext.add_control_system_for::<crate::computed_torque::ComputedTorque, _>(
            crate::computed_torque::compute_feed_forward,
        );
        ext
    }

    /// The force-model table.
    #[must_use]
    pub fn models(&self) -> &ForceModels {
        &self.models
    }

    /// Adds a force model's table entry; its wrench comes from a system added with
    /// [`Self::add_hydro_system`] (or use [`Self::add_link_force_model`], which adds both).
    ///
    /// # Errors
    /// A bad or taken name, or a full table.
    pub fn add_force_model(&mut self, info: ForceModelInfo) -> Result<ForceModelId, TableError> {
        self.models.register(info)
    }

    /// Adds a system to the Hydro set, after every system registered before it. It adds its
    /// models' wrenches to the links' [`LinkWrench`] (`wrench.add(id, ...)`).
    pub fn add_hydro_system<M>(
        &mut self,
        system: impl IntoScheduleConfigs<ScheduleSystem, M> + Clone + Send + Sync + 'static,
    ) {
        self.hydro.push((None, adder(system)));
    }

    /// As [`Self::add_hydro_system`], for a system that acts only on entities carrying a `C`: it
    /// joins the step (in its place) once some entity carries one, so that a scene without any
    /// does not pay for it (about 150 ns a step in bevy's executor).
    pub fn add_hydro_system_for<C: Component, M>(
        &mut self,
        system: impl IntoScheduleConfigs<ScheduleSystem, M> + Clone + Send + Sync + 'static,
    ) {
        self.hydro.push((Some(has::<C>), adder(system)));
    }

    /// Adds a controller to the Control set, after every one registered before it (the gaits
    /// first). It writes joint targets ([`JointTarget`](crate::JointTarget)) for the end of the step.
    pub fn add_control_system<M>(
        &mut self,
        system: impl IntoScheduleConfigs<ScheduleSystem, M> + Clone + Send + Sync + 'static,
    ) {
        self.control.push((None, adder(system)));
    }

    /// As [`Self::add_control_system`], for a controller that acts only on entities carrying a
    /// `C` (see [`Self::add_hydro_system_for`]).
    pub fn add_control_system_for<C: Component, M>(
        &mut self,
        system: impl IntoScheduleConfigs<ScheduleSystem, M> + Clone + Send + Sync + 'static,
    ) {
        self.control.push((Some(has::<C>), adder(system)));
    }

    /// Adds a force model computed by a function of its component `C` and the link: every link
    /// carrying a `C` gets `model(c, link)` added to its wrench each step, in the Hydro set after
    /// every system registered before.
    ///
    /// # Errors
    /// A bad or taken name, or a full table.
    pub fn add_link_force_model<C: Component>(
        &mut self,
        info: ForceModelInfo,
        model: LinkForce<C>,
    ) -> Result<ForceModelId, TableError> {
        let id = self.add_force_model(info)?;
        self.add_hydro_system_for::<C, _>(
            move |water: Res<Water>,
                  clock: Res<SimClock>,
                  mut links: Query<(&C, &Link, &LinkState, &mut LinkWrench, Option<&Deployable>)>| {
                for (component, link, state, mut wrench, deployable) in &mut links {
                    let context = LinkContext {
                        link,
                        state,
                        velocity: body_velocity(state, &water),
                        water: &water,
                        time: clock.time(),
                        dt: clock.dt,
                        deployed: deployable.map_or(1.0, |d| d.factor),
                    };
                    wrench.add(id, model(component, &context));
                }
            },
        );
        Ok(id)
    }

    /// Places every registered system in `step`, each in its own slot of its set, the slots
    /// chained in registration order.
    pub(crate) fn install(&self, step: &mut StepSchedule) {
        use crate::schedule::StepSet;
        for (set, registrations, slot) in [
            (StepSet::Control, &self.control, Slot::Control as fn(usize) -> Slot),
            (StepSet::Hydro, &self.hydro, Slot::Hydro as fn(usize) -> Slot),
        ] {
            for (k, (needs, add)) in registrations.iter().enumerate() {
                let after = k.checked_sub(1).map(slot);
                step.place(slot(k), set, after, *needs, add.clone());
            }
        }
    }
}
