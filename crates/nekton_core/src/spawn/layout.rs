//! The rest layout of a robot: the tree's order, every link's pose with each joint at zero
//! angle, the body's length and tail, the spacing of the body wave's joints, and the expansion of
//! two-axis joints into two revolutes.

use super::spec::{JointSpec, LinkSpec, RobotSpec};
use crate::components::JointKind;
use crate::control::Gait;
use glam::{DQuat, DVec3};
use nekton_hydro::{AddedMassMatrices, Shape};
use std::collections::VecDeque;

/// A link's rest pose: the position of its centre of mass and its orientation, world frame.
pub(super) type Pose = (DVec3, DQuat);

/// Gives every body-wave gait in `gait` (switches and weights included) the rest link spacing.
pub(super) fn fill_body_wave_lengths(gait: &mut Gait, spacing: &[f64]) {
    match gait {
        Gait::BodyWave { lengths, .. } if lengths.is_empty() => *lengths = spacing.to_vec(),
        Gait::Weighted(inner, _) => fill_body_wave_lengths(inner, spacing),
        Gait::Switch { from, to, .. } => {
            fill_body_wave_lengths(from, spacing);
            fill_body_wave_lengths(to, spacing);
        }
        _ => {}
    }
}

/// The parent joint of every link (None for the root) and the links in breadth-first order from
/// the root, of a spec that [`RobotSpec::validate`] passed (a tree rooted at link 0).
fn tree_order(spec: &RobotSpec) -> (Vec<Option<usize>>, Vec<usize>) {
    let mut parent_joint: Vec<Option<usize>> = vec![None; spec.links.len()];
    for (j, joint) in spec.joints.iter().enumerate() {
        parent_joint[joint.child] = Some(j);
    }
    let mut order = vec![0];
    let mut queue = VecDeque::from([0]);
    while let Some(link) = queue.pop_front() {
        for joint in spec.joints.iter().filter(|j| j.parent == link) {
            order.push(joint.child);
            queue.push_back(joint.child);
        }
    }
    (parent_joint, order)
}

/// Rest length along the root's x axis (the extent of every link's bounding box projected on it),
/// and the tail tip: the rear end of the centre line of the link that reaches furthest back
/// (its index and the point in its frame).
pub(super) fn body_length(spec: &RobotSpec, poses: &[Pose]) -> (f64, (usize, DVec3)) {
    let axis = spec.rotation * DVec3::X;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut tail = (0, DVec3::ZERO);
    let mut tail_along = f64::INFINITY;
    for (index, (link, (position, rotation))) in spec.links.iter().zip(poses).enumerate() {
        let tip = DVec3::new(-link.shape.half_extents().x, 0.0, 0.0);
        let tip_along = (*position + *rotation * tip).dot(axis);
        if tip_along < tail_along - 1e-12 {
            tail_along = tip_along;
            tail = (index, tip);
        }
        let h = link.shape.half_extents();
        for corner in 0..8 {
            let sign = DVec3::new(
                if corner & 1 == 0 { -1.0 } else { 1.0 },
                if corner & 2 == 0 { -1.0 } else { 1.0 },
                if corner & 4 == 0 { -1.0 } else { 1.0 },
            );
            let along = (*position + *rotation * (h * sign)).dot(axis);
            lo = lo.min(along);
            hi = hi.max(along);
        }
    }
    (hi - lo, tail)
}

/// Distances between consecutive servoed joints at rest on the path from the root to the tail
/// link, and from the last to the tail tip: the link lengths a body-wave gait fits (joints off
/// that path, such as pectoral fins', are not part of the body wave).
pub(super) fn servo_spacing(spec: &RobotSpec, poses: &[Pose], tail: (usize, DVec3)) -> Vec<f64> {
    let path: Vec<&JointSpec> = spine_servos(spec, tail.0).into_iter().map(|i| &spec.joints[i]).collect();
    let mut points: Vec<DVec3> = path
        .iter()
        .map(|j| {
            let (position, rotation) = poses[j.parent];
            position + rotation * j.parent_anchor
        })
        .collect();
    let (position, rotation) = poses[tail.0];
    points.push(position + rotation * tail.1);
    points.windows(2).map(|w| (w[1] - w[0]).length()).collect()
}

/// The servoed joints on the path from the root to the `tail` link (the body's spine), from the
/// head back, as indices into the spec's joints.
pub(super) fn spine_servos(spec: &RobotSpec, tail: usize) -> Vec<usize> {
    let mut path = Vec::new();
    let mut link = tail;
    while let Some(index) = spec.joints.iter().position(|j| j.child == link) {
        if spec.joints[index].servo.is_some() {
            path.push(index);
        }
        link = spec.joints[index].parent;
    }
    path.reverse();
    path
}

/// The front-most point of the rest body along `axis`.
pub(super) fn front_along(spec: &RobotSpec, poses: &[Pose], axis: DVec3) -> f64 {
    spec.links
        .iter()
        .zip(poses)
        .map(|(link, (position, rotation))| {
            (*position + *rotation * DVec3::new(link.shape.half_extents().x, 0.0, 0.0)).dot(axis)
        })
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Mass of a two-axis joint's intermediate link relative to its child's (and at least 1 mg): small
/// enough not to matter, large enough for rapier's f32 mass matrix.
const STAGE_MASS_FRACTION: f64 = 1e-3;

/// Replaces every two-axis joint by two revolutes around a small intermediate link, appended to
/// the links.
pub(super) fn expand_two_axis_joints(spec: &mut RobotSpec) {
    let joints = std::mem::take(&mut spec.joints);
    for joint in joints {
        let JointKind::TwoAxis { first, second } = joint.kind else {
            spec.joints.push(joint);
            continue;
        };
        let child = &spec.links[joint.child];
        let stage = spec.links.len();
        let stage_link = LinkSpec::new(
            format!("{}.stage", joint.name),
            Shape::Sphere { radius: 1e-3 },
            (STAGE_MASS_FRACTION * child.mass).max(1e-6),
        )
        .with_inertia((STAGE_MASS_FRACTION * child.inertia).max(DVec3::splat(1e-12)))
        .with_volume(0.0)
        .with_added_mass(AddedMassMatrices::ZERO, "none (a two-axis joint's intermediate link)");
        spec.links.push(stage_link);
        spec.joints.push(JointSpec {
            name: format!("{}.1", joint.name),
            parent: joint.parent,
            child: stage,
            kind: JointKind::Revolute { axis: first },
            parent_anchor: joint.parent_anchor,
            child_anchor: DVec3::ZERO,
            servo: joint.servo,
            range: None,
            motor: None,
        });
        spec.joints.push(JointSpec {
            name: format!("{}.2", joint.name),
            parent: stage,
            child: joint.child,
            kind: JointKind::Revolute { axis: second },
            parent_anchor: DVec3::ZERO,
            child_anchor: joint.child_anchor,
            servo: joint.servo,
            range: None,
            motor: None,
        });
    }
}

/// Every link's pose at rest (each joint at zero angle), from the root's, down the tree.
pub(super) fn rest_poses(spec: &RobotSpec) -> Vec<Pose> {
    let (parent_joint, order) = tree_order(spec);
    let mut poses = vec![(spec.position, spec.rotation); spec.links.len()];
    for &link in order.iter().skip(1) {
        let joint = &spec.joints[parent_joint[link].expect("every non-root link has a parent joint")];
        let (parent_position, rotation) = poses[joint.parent];
        poses[link] = (parent_position + rotation * joint.parent_anchor - rotation * joint.child_anchor, rotation);
    }
    poses
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spawn::spec::Mount;
    use nekton_gait::PdGains;

    const SERVO: PdGains = PdGains::pd(1.0, 0.1, 1.0);

    fn joint(name: &str, parent: usize, child: usize, parent_x: f64, child_x: f64) -> JointSpec {
        JointSpec {
            name: name.to_owned(),
            parent,
            child,
            kind: JointKind::Revolute { axis: DVec3::Z },
            parent_anchor: DVec3::new(parent_x, 0.0, 0.0),
            child_anchor: DVec3::new(child_x, 0.0, 0.0),
            servo: Some(SERVO),
            range: None,
            motor: None,
        }
    }

    /// A sphere head (r 0.02), a capsule body (0.1 long) and a plate tail (chord 0.04), turned 90
    /// deg to the left: the body hangs 0.1 + 0.05 behind the head, the tail 0.05 + 0.02 behind it.
    fn fish() -> RobotSpec {
        RobotSpec {
            name: "f".to_owned(),
            morphology: "test".to_owned(),
            position: DVec3::new(0.0, 0.0, 0.5),
            rotation: DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2),
            velocity: DVec3::ZERO,
            mount: Mount::Free,
            mount_armature: Vec::new(),
            mount_anchor: DVec3::ZERO,
            start: crate::StartMotion::default(),
            links: vec![
                LinkSpec::new("head", Shape::Sphere { radius: 0.02 }, 0.03),
                LinkSpec::new("body", Shape::Capsule { radius: 0.01, length: 0.1 }, 0.03),
                LinkSpec::new("tail", Shape::Plate { chord: 0.04, span: 0.03, thickness: 0.002 }, 0.003),
            ],
            joints: vec![joint("j1", 0, 1, -0.1, 0.05), joint("j2", 1, 2, -0.05, 0.02)],
            gait: None,
            control: crate::Control::Pd,
            loads: Vec::new(),
            metrics: None,
            deployment: None,
        }
    }

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn links_rest_at_their_anchors_with_every_joint_straight() {
        // Heading +y: the body's centre 0.15 behind the head, the tail's 0.07 behind the body's.
        let poses = rest_poses(&fish());
        assert!(close(poses[1].0, DVec3::new(0.0, -0.15, 0.5)), "{:?}", poses[1]);
        assert!(close(poses[2].0, DVec3::new(0.0, -0.22, 0.5)), "{:?}", poses[2]);
        assert_eq!(poses[2].1, fish().rotation, "every link turned as the root");
    }

    #[test]
    fn the_body_length_tail_and_wave_spacing_follow_the_rest_layout() {
        // From the head's front (0.02 ahead of its centre) to the tail's back edge (0.22 + 0.02
        // behind it): 0.26 m; the tail tip is the plate's rear edge in its frame. The body wave's
        // links: j1 to j2 (0.1 + 0.05 - 0.05 = 0.1 m), j2 to the tip (0.02 + 0.02 = 0.04 m).
        let spec = fish();
        let poses = rest_poses(&spec);
        let (length, (tail, tip)) = body_length(&spec, &poses);
        assert!((length - 0.26).abs() < 1e-12, "{length}");
        assert_eq!((tail, tip), (2, DVec3::new(-0.02, 0.0, 0.0)));
        let spacing = servo_spacing(&spec, &poses, (tail, tip));
        assert_eq!(spacing.len(), 2);
        assert!((spacing[0] - 0.1).abs() < 1e-12 && (spacing[1] - 0.04).abs() < 1e-12, "{spacing:?}");
        let front = front_along(&spec, &poses, spec.rotation * DVec3::X);
        assert!((front - 0.02).abs() < 1e-12, "{front}");
    }

    #[test]
    fn a_two_axis_joint_becomes_two_revolutes_around_a_small_link() {
        let mut spec = fish();
        spec.joints[0].kind = JointKind::TwoAxis { first: DVec3::Z, second: DVec3::Y };
        expand_two_axis_joints(&mut spec);
        let names: Vec<&str> = spec.joints.iter().map(|j| j.name.as_str()).collect();
        // In place: the driven joints keep their order (a gait numbers them).
        assert_eq!(names, ["j1.1", "j1.2", "j2"]);
        let stage = &spec.links[3];
        assert_eq!(stage.name, "j1.stage");
        // A thousandth of the child's 0.03 kg, and no force model of its own.
        assert!((stage.mass - 3e-5).abs() < 1e-18, "{}", stage.mass);
        assert_eq!((stage.volume, stage.added_mass, stage.drag.len()), (0.0, AddedMassMatrices::ZERO, 0));
        let (first, second) = (&spec.joints[0], &spec.joints[1]);
        assert_eq!((first.parent, first.child, second.parent, second.child), (0, 3, 3, 1));
        assert_eq!(first.kind, JointKind::Revolute { axis: DVec3::Z });
        assert_eq!(second.kind, JointKind::Revolute { axis: DVec3::Y });
        // The joint point is kept: the stage sits on it, the child hangs from it as before.
        assert_eq!((first.parent_anchor, first.child_anchor), (DVec3::new(-0.1, 0.0, 0.0), DVec3::ZERO));
        assert_eq!((second.parent_anchor, second.child_anchor), (DVec3::ZERO, DVec3::new(0.05, 0.0, 0.0)));
        assert_eq!((first.servo, second.servo), (Some(SERVO), Some(SERVO)));
        let poses = rest_poses(&spec);
        assert!(close(poses[1].0, DVec3::new(0.0, -0.15, 0.5)), "the body rests where it did: {:?}", poses[1]);
    }
}
