//! A robot must start inside the pool, and outside every other robot: a link that starts through
//! the floor, a wall, the lid or another robot's link would be thrown out by the contact solver
//! in one step (the fuzzer found a chain placed at z = 0 leaving at 3e5 m/s). The links of one
//! robot do not collide with each other, so they may overlap.

use super::layout::Pose;
use crate::bridge::{PhysicsBridge, PoolSpec};
use crate::components::{Link, Robot};
use crate::error::SpawnError;
use crate::spawn::RobotSpec;
use bevy_ecs::prelude::World;
use glam::DVec3;

/// Slack for a link resting exactly on a face, m.
const TOUCHING: f64 = 1e-9;

/// Every link's shape at its rest pose lies inside the pool's water volume (the floor and the
/// surface or lid always, the walls when the pool has them).
pub(super) fn check_inside_pool(spec: &RobotSpec, poses: &[Pose], pool: &PoolSpec) -> Result<(), SpawnError> {
    let half = pool.size / 2.0;
    for (link, &(position, rotation)) in spec.links.iter().zip(poses) {
        let reach = |world: DVec3| link.shape.reach(rotation.inverse() * world);
        let mut faces = vec![("the floor", position.z - reach(DVec3::NEG_Z))];
        if pool.walls {
            faces.push(("the wall at +x", half.x - position.x - reach(DVec3::X)));
            faces.push(("the wall at -x", half.x + position.x - reach(DVec3::NEG_X)));
            faces.push(("the wall at +y", half.y - position.y - reach(DVec3::Y)));
            faces.push(("the wall at -y", half.y + position.y - reach(DVec3::NEG_Y)));
        }
        // Without a lid the water's surface bounds it too: a robot starts in the water.
        let top = if pool.lid { "the lid" } else { "the surface" };
        faces.push((top, pool.size.z - position.z - reach(DVec3::Z)));
        if let Some(&(face, gap)) = faces.iter().find(|(_, gap)| *gap < -TOUCHING) {
            return Err(SpawnError::OutsidePool {
                robot: spec.name.clone(),
                link: link.name.clone(),
                face,
                depth: -gap,
            });
        }
    }
    Ok(())
}

/// Deepest overlap with another robot's link allowed at the start, m: links may touch.
const OVERLAP_SLACK: f64 = 1e-6;

/// No link of the robot starts inside a link of a robot already in the world (with contacts on,
/// when links have colliders).
pub(super) fn check_apart_from_robots(world: &World, spec: &RobotSpec, poses: &[Pose]) -> Result<(), SpawnError> {
    let bridge = world.resource::<PhysicsBridge>();
    for (link, &(position, rotation)) in spec.links.iter().zip(poses) {
        let Some((other, depth)) = bridge.overlap(&link.shape, position, rotation, OVERLAP_SLACK) else { continue };
        let other_link = world.get::<Link>(other);
        let other_robot = other_link.and_then(|l| world.get::<Robot>(l.robot));
        return Err(SpawnError::Overlap {
            robot: spec.name.clone(),
            link: link.name.clone(),
            other_robot: other_robot.map_or_else(String::new, |r| r.name.clone()),
            other_link: other_link.map_or_else(String::new, |l| l.name.clone()),
            depth,
        });
    }
    Ok(())
}
