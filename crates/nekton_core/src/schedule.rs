//! The step schedule: seven chained sets (README, "Layout"; `docs/physics.md` for what each set computes).

use crate::extensions::Extensions;
use crate::{bridge, control, measure, prescribed};
use bevy_ecs::prelude::{IntoScheduleConfigs, Schedule, SystemSet};
use bevy_ecs::schedule::{LogLevel, ScheduleBuildSettings, ScheduleLabel};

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

/// The step schedule: single-threaded (deterministic), system-order ambiguities are errors, and
/// within each set the systems run in the order written here; the controllers and force models
/// of `extensions` (built-ins first) in the Control and Hydro sets, in their registration order.
#[must_use]
pub(crate) fn build_schedule(extensions: &Extensions) -> Schedule {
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
    extensions.install(&mut schedule);
    schedule.add_systems(
        (control::clear_wrenches, bridge::push_servos, bridge::push_carriages).chain().in_set(StepSet::Actuate),
    );
    schedule.add_systems(
        (bridge::push_wrenches, bridge::drive_prescribed, bridge::step_physics).chain().in_set(StepSet::Step),
    );
    schedule.add_systems(
        (
            bridge::record_added_mass,
            bridge::write_back_link_states,
            prescribed::write_back_prescribed,
            bridge::write_back_joint_states,
            bridge::write_back_carriages,
            bridge::log_contacts,
            bridge::detect_divergence,
        )
            .chain()
            .in_set(StepSet::Sync),
    );
    schedule
        .add_systems((measure::accumulate_joint_work, measure::accumulate_metrics).chain().in_set(StepSet::Measure));
    schedule
}
