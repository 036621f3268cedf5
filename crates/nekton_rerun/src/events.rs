//! Timed events known from the start: a robot's gait switch and fin deployment.

use bevy_ecs::prelude::{Entity, World};
use nekton_core::{Deployment, Gait, Link, Robot, RobotGait};

/// The timed events of a robot's gait switch and deployment, latest first.
pub(crate) fn milestones(world: &World, entity: Entity, robot: &Robot) -> Vec<(f64, String)> {
    let link_names = |links: &[Entity]| -> String {
        links.iter().filter_map(|&l| world.get::<Link>(l).map(|l| l.name.clone())).collect::<Vec<_>>().join(", ")
    };
    let mut events = Vec::new();
    if let Some(RobotGait(Gait::Switch { at, blend, .. })) = world.get::<RobotGait>(entity) {
        events.push((*at, format!("{}: gait switch starts (blend over {blend} s)", robot.name)));
        events.push((at + blend, format!("{}: gait switch complete", robot.name)));
    }
    if let Some(d) = world.get::<Deployment>(entity) {
        if !d.deploy.is_empty() {
            events.push((d.at, format!("{}: deploying {} over {} s", robot.name, link_names(&d.deploy), d.blend)));
        }
        if !d.retract.is_empty() {
            events.push((d.at, format!("{}: retracting {} over {} s", robot.name, link_names(&d.retract), d.blend)));
        }
    }
    events.sort_by(|a, b| b.0.total_cmp(&a.0));
    events
}
