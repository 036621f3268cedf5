//! The towing rig of a robot on `mount: Towed` (see `towing.rs`): the carriage's gains from the
//! robot's rest inertia, and the rest places behind the nose of the links the wave drives.

use super::layout::{Pose, front_along};
use super::spec::{Mount, RobotSpec};
use crate::components::JointKind;
use crate::towing::{CARRIAGE_STIFFNESS_PER_STEP, Carriage, CarriageGains, Towing, WaveJoint};
use glam::DVec3;

/// A towed robot's rig: the robot's [`Towing`], its root's [`Carriage`] and, when the rig imposes
/// a wave, each joint's [`WaveJoint`] (in the spec's joint order).
pub(super) struct Rig {
    pub towing: Towing,
    pub carriage: Carriage,
    pub wave_joints: Vec<Option<WaveJoint>>,
}

/// The rig of `spec` laid out at `poses`, stepped at `dt`; `None` unless it is towed.
pub(super) fn towing_rig(spec: &RobotSpec, poses: &[Pose], dt: f64) -> Option<Rig> {
    let Mount::Towed { speed, wave } = spec.mount else { return None };
    let heading = spec.rotation * DVec3::X;
    let front = front_along(spec, poses, heading);
    let xi = |index: usize| front - poses[index].0.dot(heading);
    let towing = Towing { speed, wave, root_xi: xi(0) };
    let wave_joints = spec
        .joints
        .iter()
        .map(|joint| match (wave, joint.kind) {
            (Some(_), JointKind::Revolute { axis }) => {
                Some(WaveJoint { parent_xi: xi(joint.parent), child_xi: xi(joint.child), sign: axis.z.signum() })
            }
            _ => None,
        })
        .collect();
    let w_n = CARRIAGE_STIFFNESS_PER_STEP / dt;
    let inertia = rest_inertia(spec, poses);
    let carriage = Carriage {
        frame: spec.rotation,
        gains: inertia.map(|m| CarriageGains::critical(m, w_n)),
        target: [0.0; 3],
        target_rate: [speed, 0.0, 0.0],
        applied: [0.0; 3],
        start: [0.0; 3],
    };
    Some(Rig { towing, carriage, wave_joints })
}

/// The robot's rest inertia in each of the carriage's coordinates: mass plus added mass along the
/// heading and along the lateral axis, and about the up axis through the root's centre (every
/// link's own and added moment plus its masses at its offset). Every link is in the robot's
/// orientation at rest, so the links' axes are the rig's.
fn rest_inertia(spec: &RobotSpec, poses: &[Pose]) -> [f64; 3] {
    let (root, frame) = (poses[0].0, spec.rotation.inverse());
    spec.links.iter().zip(poses).fold([0.0; 3], |[x, y, yaw], (link, (position, _))| {
        let added = &link.added_mass;
        let (mx, my) = (link.mass + added.translational.x, link.mass + added.translational.y);
        let offset = frame * (*position - root);
        let turn = link.inertia.z + added.rotational.z + my * offset.x * offset.x + mx * offset.y * offset.y;
        [x + mx, y + my, yaw + turn]
    })
}
