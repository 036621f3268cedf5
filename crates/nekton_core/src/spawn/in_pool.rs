//! A robot must start inside the pool: a link that starts through the floor, a wall or the lid
//! would be thrown out by the contact solver in one step (the fuzzer found a chain placed at
//! z = 0 leaving at 3e5 m/s).

use super::layout::Pose;
use crate::bridge::PoolSpec;
use crate::error::SpawnError;
use crate::spawn::RobotSpec;
use glam::DVec3;

/// Slack for a link resting exactly on a face, m.
const TOUCHING: f64 = 1e-9;

/// Every link's shape at its rest pose lies inside the pool's water volume (the floor always, the
/// walls and the lid when the pool has them).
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
        if pool.lid {
            faces.push(("the lid", pool.size.z - position.z - reach(DVec3::Z)));
        }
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
