//! The step schedule: seven chained sets (docs/reference.md, "Layout"; `docs/physics.md` for what each set
//! computes), and the systems that wait until the world has something for them to do.
//!
//! Most systems of the step act on one kind of component (the servos on [`JointServo`], the fin
//! model on [`Fin`](crate::forces::Fin)); a scene without any spends about 150 ns per such system per step in
//! bevy's executor for nothing, which at one small robot was 2 us of a 17.6 us step
//! (docs/performance.md). So such a system joins the schedule, in its fixed slot, only once some entity has
//! carried its component ([`StepSchedule::run`] looks whenever the world's archetypes change, so
//! a component added after spawning is seen before the next step). A system that is not in the
//! schedule would have iterated over nothing: the numbers are the same.

use crate::components::{Joint, JointServo};
use crate::engine::Spawner;
use crate::extensions::Extensions;
use crate::forces::AddedMass;
use crate::measure::JointMetrics;
use crate::prescribed::PrescribedLink;
use crate::steering::HeldCommand;
use crate::towing::Carriage;
use crate::{bridge, control, measure, prescribed, steering};
use bevy_ecs::prelude::{Component, IntoScheduleConfigs, Schedule, SystemSet, World};
use bevy_ecs::schedule::{LogLevel, ScheduleBuildSettings, ScheduleLabel};
use bevy_ecs::system::ScheduleSystem;
use std::sync::Arc;

/// The label of the physics step schedule.
#[derive(ScheduleLabel, Debug, Clone, PartialEq, Eq, Hash)]
pub struct PhysicsStep;

/// The sets of one step, run in this order every step.
#[derive(SystemSet, Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum StepSet {
    /// Gaits and controllers turn time and state into joint targets.
    Control,
    /// Wrench accumulators are cleared; servos turn targets into joint torques.
    Actuate,
    /// Every force model adds its wrench to its link's accumulator.
    Hydro,
    /// The bridge pushes the wrench totals into rapier and steps it.
    Step,
    /// Link and joint states come back from rapier; divergence is checked.
    Sync,
    /// Metrics accumulate.
    Measure,
    /// Recorders sample the state (the binary's recorders run after the schedule).
    Record,
}

/// One place in a step set: the systems of one registration.
#[derive(SystemSet, Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum Slot {
    /// The k-th controller of the Control set.
    Control(usize),
    /// The k-th system of the Hydro set.
    Hydro(usize),
    /// The k-th of the engine's own systems ([`core_systems`]).
    Core(usize),
}

/// Adds one registration's systems to a schedule, in its slot.
pub(crate) type AddSystems = Arc<dyn Fn(&mut Schedule, Slot) + Send + Sync>;

/// Whether a system has anything to do in `world` (see the module's documentation).
pub(crate) type Needs = fn(&World) -> bool;

/// True once some entity of `world` has carried a `C`: an archetype with `C` exists (archetypes
/// are never removed, so the answer never goes back to false).
pub(crate) fn has<C: Component>(world: &World) -> bool {
    world.component_id::<C>().is_some_and(|id| world.archetypes().iter().any(|a| a.contains(id)))
}

/// Whether contacts are on (with them off no link has a collider, and nothing can touch).
fn contacts_on(world: &World) -> bool {
    world.resource::<Spawner>().contacts
}

/// A system that waits for its component before it joins the schedule, in its slot.
struct Waiting {
    needs: Needs,
    slot: Slot,
    add: AddSystems,
}

/// The step schedule and the systems not yet in it.
pub(crate) struct StepSchedule {
    schedule: Schedule,
    waiting: Vec<Waiting>,
    /// How many archetypes the world had when `waiting` was last looked at.
    archetypes: usize,
}

impl StepSchedule {
    /// Runs one step: first every waiting system whose component some entity now carries joins
    /// the schedule (looked at only when the world's archetypes changed since the last look).
    pub(crate) fn run(&mut self, world: &mut World) {
        if world.archetypes().len() != self.archetypes {
            self.archetypes = world.archetypes().len();
            let schedule = &mut self.schedule;
            self.waiting.retain(|w| {
                let ready = (w.needs)(world);
                if ready {
                    (w.add)(schedule, w.slot);
                }
                !ready
            });
        }
        self.schedule.run(world);
    }

    /// Places a system in `slot` of `set`, after `after`'s systems: in the schedule now
    /// (`needs` None), or once it has something to do.
    pub(crate) fn place(
        &mut self,
        slot: Slot,
        set: StepSet,
        after: Option<Slot>,
        needs: Option<Needs>,
        add: AddSystems,
    ) {
        self.schedule.configure_sets(slot.in_set(set));
        if let Some(after) = after {
            self.schedule.configure_sets(slot.after(after));
        }
        match needs {
            None => add(&mut self.schedule, slot),
            Some(needs) => self.waiting.push(Waiting { needs, slot, add }),
        }
    }
}

/// A system as a slot's adder.
pub(crate) fn adder<M>(
    system: impl IntoScheduleConfigs<ScheduleSystem, M> + Clone + Send + Sync + 'static,
) -> AddSystems {
    Arc::new(move |schedule, slot| {
        schedule.add_systems(system.clone().in_set(slot));
    })
}

/// The engine's own systems outside Control and Hydro, in the order they run within their sets,
/// each with what it waits for.
fn core_systems() -> Vec<(StepSet, Option<Needs>, AddSystems)> {
    use StepSet::{Actuate, Measure, Step, Sync};
    vec![
        (Actuate, Some(has::<HeldCommand>), adder(steering::apply_held_commands)),
        (Actuate, None, adder(control::clear_wrenches)),
        (Actuate, Some(has::<JointServo>), adder(bridge::push_servos)),
        (Actuate, Some(has::<Carriage>), adder(bridge::push_carriages)),
        (Step, None, adder(bridge::push_wrenches)),
        (Step, Some(has::<PrescribedLink>), adder(bridge::drive_prescribed)),
        (Step, None, adder(bridge::step_physics)),
        (Sync, Some(has::<AddedMass>), adder(bridge::record_added_mass)),
        (Sync, None, adder(bridge::write_back_link_states)),
        (Sync, Some(has::<PrescribedLink>), adder(prescribed::write_back_prescribed)),
        (Sync, Some(has::<Joint>), adder(bridge::write_back_joint_states)),
        (Sync, Some(has::<Carriage>), adder(bridge::write_back_carriages)),
        (Sync, Some(contacts_on), adder(bridge::log_contacts)),
        (Sync, None, adder(bridge::detect_divergence)),
        (Measure, Some(has::<JointMetrics>), adder(measure::accumulate_joint_work)),
        (Measure, None, adder(measure::accumulate_metrics)),
    ]
}

/// The step schedule: single-threaded (deterministic), system-order ambiguities are errors, and
/// every system in its own slot, the slots of a set chained: the core systems in the order of
/// [`core_systems`], the controllers and force models of `extensions` (built-ins first) in the
/// Control and Hydro sets in their registration order.
#[must_use]
pub(crate) fn build_schedule(extensions: &Extensions) -> StepSchedule {
    let mut schedule = Schedule::new(PhysicsStep);
    schedule.set_build_settings(ScheduleBuildSettings {
        ambiguity_detection: LogLevel::Error,
        ..ScheduleBuildSettings::default()
    });
    schedule.configure_sets(
        (
            StepSet::Control,
            StepSet::Actuate,
            StepSet::Hydro,
            StepSet::Step,
            StepSet::Sync,
            StepSet::Measure,
            StepSet::Record,
        )
            .chain(),
    );
    let mut step = StepSchedule { schedule, waiting: Vec::new(), archetypes: 0 };
    extensions.install(&mut step);
    let mut previous: Option<StepSet> = None;
    for (k, (set, needs, add)) in core_systems().into_iter().enumerate() {
        let after = (previous == Some(set)).then(|| Slot::Core(k - 1));
        step.place(Slot::Core(k), set, after, needs, add);
        previous = Some(set);
    }
    step
}
