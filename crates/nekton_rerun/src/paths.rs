//! The entity-path scheme (see the crate documentation).

/// The step timeline (a sequence: the physics step index).
pub const TIMELINE_STEP: &str = "step";
/// The simulated-time timeline (a duration, s).
pub const TIMELINE_TIME: &str = "sim_time";

/// A link's pose.
pub(crate) fn link(robot: &str, link: &str) -> String {
    format!("world/{robot}/{link}")
}

/// A robot's follow frame: its root's position, not turned (what a view that follows it sits in).
pub(crate) fn follow(robot: &str) -> String {
    format!("world/follow/{robot}")
}

/// A link's static shape, in the link's frame.
pub(crate) fn shape(robot: &str, link_name: &str) -> String {
    format!("{}/shape", link(robot, link_name))
}

/// A link's blade-element fin (strip outlines), in the link's frame.
pub(crate) fn fin(robot: &str, link_name: &str) -> String {
    format!("{}/fin", link(robot, link_name))
}

/// One force model's arrow on a link.
pub(crate) fn force(robot: &str, link_name: &str, model: &str) -> String {
    format!("{}/force/{model}", link(robot, link_name))
}

/// One segment of a robot's head trail (segments are numbered from 0 in time order).
pub(crate) fn trail(robot: &str, segment: usize) -> String {
    format!("world/{robot}/trail/{segment}")
}

/// A robot scalar series.
pub(crate) fn plot(robot: &str, what: &str) -> String {
    format!("plots/{robot}/{what}")
}

/// A joint scalar series.
pub(crate) fn joint_plot(robot: &str, joint: &str, what: &str) -> String {
    format!("plots/{robot}/joints/{joint}/{what}")
}

/// The text log of events.
pub(crate) const EVENTS: &str = "events";

/// The scene file the run was built from (a static markdown document).
pub(crate) const SCENE: &str = "scene";

/// The run summary table, logged at the last step.
pub(crate) const SUMMARY: &str = "summary";
