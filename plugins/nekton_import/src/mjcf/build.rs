//! mjcf-rs's model as a Nekton robot: the root body's joints as the mount, every other body a
//! link joined to its parent, the actuators as servos and torque motors (`docs/import.md`).

use super::geometry::{LinkGeometry, link_geometry};
use super::prepass::{BodyPlace, GeomFluid, Places};
use crate::error::{ImportError, Place};
use crate::source::XmlFile;
use glam::{DQuat, DVec3};
use mjcf_rs::body::{Joint, JointType};
use mjcf_rs::extras::{Actuator, ActuatorKind};
use mjcf_rs::{BodyEntry, Model};
use nekton_core::{JointKind, JointSpec, LinkSpec, Mount, TorqueMotor, rules};
use nekton_gait::PdGains;
use nekton_scene::{BodyMount, RobotBody};

/// How close to the identity a body's rotation, and to a unit axis a joint's axis, must be.
const TOLERANCE: f64 = 1e-9;

/// A position actuator's torque limit when its `forcerange` is not limited, N m (the servo
/// bound of the engine's validator).
const UNLIMITED_TORQUE: f64 = 1.0e6;

/// An actuator of the robot, by the joint it drives: `(joint name, (actuator, its place))`.
type JointActuator<'m> = (String, (&'m Actuator, Place));

/// The robot as read, before its water.
pub(crate) struct Imported {
    /// Links (mass, inertia, shape; no force model yet), joints, mount, origins, warnings.
    pub body: RobotBody,
    /// Each link's geom's `fluidshape="ellipsoid"`, with the geom's place.
    pub fluids: Vec<Option<(GeomFluid, Place)>>,
}

/// Builds the robot rooted at `root` (or the file's only top-level body).
pub(crate) fn build(
    file: &XmlFile,
    places: &Places,
    model: &Model,
    root: Option<&str>,
) -> Result<Imported, ImportError> {
    for (what, parsed, written) in [
        ("bodies", model.bodies.len().saturating_sub(1), places.bodies.len()),
        ("actuators", model.actuators.len(), places.actuators.len()),
    ] {
        if parsed != written {
            return Err(ImportError::Parser {
                file: file.name.clone(),
                place: None,
                message: format!(
                    "the parser read {parsed} {what} where the file has {written}: the import cannot place them"
                ),
            });
        }
    }
    let place_of = |id: usize| &places.bodies[id - 1];
    let root_id = find_root(file, places, model, root)?;
    let mut warnings = Vec::new();
    for (id, entry) in model.bodies_iter() {
        if entry.parent == Some(0) && id != root_id {
            warnings.push(format!(
                "{}: not imported (the robot is the body tree of `{}`)",
                place_of(id).place,
                name(model, root_id)
            ));
        }
    }
    let root_pose = model.bodies[root_id].body.pose;
    if root_pose.translation != DVec3::ZERO || !root_pose.rotation.abs_diff_eq(DQuat::IDENTITY, TOLERANCE) {
        warnings.push(format!(
            "{}: its `pos` and orientation are not used: the scene's `pose` places the robot",
            place_of(root_id).place
        ));
    }
    for geom in &places.world_geoms {
        warnings.push(format!("{geom}: not imported (a geom of <worldbody>: the pool is the scene's)"));
    }
    let ids = subtree(model, root_id);
    if ids.len() > rules::MAX_LINKS {
        return Err(ImportError::at(
            &place_of(root_id).place,
            format!("the robot has {} bodies; at most {} are imported", ids.len(), rules::MAX_LINKS),
        ));
    }
    let actuators = actuators_by_joint(places, model, &ids)?;
    let mut body = RobotBody::default();
    let mut geometries: Vec<LinkGeometry> = Vec::new();
    let mut fluids = Vec::new();
    for &id in &ids {
        let entry = &model.bodies[id];
        let place = place_of(id);
        let link_name = name(model, id);
        rules::name(&link_name).map_err(|p| ImportError::at(&place.place, format!("the body's name: {p}")))?;
        let rotation = entry.body.pose.rotation;
        let turned =
            !(rotation.abs_diff_eq(DQuat::IDENTITY, TOLERANCE) || rotation.abs_diff_eq(-DQuat::IDENTITY, TOLERANCE));
        if id != root_id && turned {
            return Err(ImportError::at(
                &place.place,
                "the body is turned from its parent: a link keeps its robot's orientation at rest, and turned bodies \
                 are not imported yet",
            ));
        }
        let geometry = link_geometry(&entry.body, place, &model.compiler)?;
        body.origins.push(format!(
            "link `{link_name}` <- {}: {} kg from {}, centre of mass ({}, {}, {}) in the body's frame",
            place.place, geometry.mass, geometry.mass_from, geometry.centre.x, geometry.centre.y, geometry.centre.z
        ));
        body.links.push(
            LinkSpec::new(link_name, geometry.shape, geometry.mass).with_inertia(geometry.inertia).with_volume(0.0),
        );
        fluids.push(place.geoms[0].fluid.map(|f| (f, place.geoms[0].place.clone())));
        geometries.push(geometry);
    }
    body.mount = Some(read_mount(&model.bodies[root_id], place_of(root_id), &geometries[0], &mut body.origins)?);
    for (index, &id) in ids.iter().enumerate().skip(1) {
        let entry = &model.bodies[id];
        let parent = ids.iter().position(|&p| Some(p) == entry.parent).expect("a subtree body's parent is in it");
        let joint = read_joint(
            model,
            entry,
            place_of(id),
            [parent, index],
            [&geometries[parent], &geometries[index]],
            &actuators,
        )?;
        body.origins.push(joint.1);
        body.joints.push(joint.0);
    }
    for (joint, (_, place)) in &actuators {
        if !body.joints.iter().any(|j| &j.name == joint) {
            return Err(ImportError::at(
                place,
                format!(
                    "drives joint `{joint}`, which is not a joint between two of the robot's bodies (a root's joints are its mount)"
                ),
            ));
        }
    }
    body.warnings = warnings;
    Ok(Imported { body, fluids })
}

/// A body's name: its own, or `body<N>` (its index in the file, from 1).
fn name(model: &Model, id: usize) -> String {
    model.bodies[id].body.name.clone().unwrap_or_else(|| format!("body{id}"))
}

fn find_root(file: &XmlFile, places: &Places, model: &Model, root: Option<&str>) -> Result<usize, ImportError> {
    let top: Vec<usize> = model.bodies_iter().filter(|(_, e)| e.parent == Some(0)).map(|(id, _)| id).collect();
    let names = || top.iter().map(|&id| format!("`{}`", name(model, id))).collect::<Vec<_>>().join(", ");
    match root {
        Some(wanted) => {
            let Some(id) = model.body_id_by_name(wanted) else {
                return Err(ImportError::File {
                    file: file.name.clone(),
                    reason: format!("has no body named `{wanted}` (its top-level bodies: {})", names()),
                });
            };
            if model.bodies[id].parent != Some(0) {
                return Err(ImportError::at(
                    &places.bodies[id - 1].place,
                    format!("is inside another body: a robot's root is a body of <worldbody> ({})", names()),
                ));
            }
            Ok(id)
        }
        None => match top.as_slice() {
            [id] => Ok(*id),
            [] => Err(ImportError::File { file: file.name.clone(), reason: "has no <body> in <worldbody>".to_owned() }),
            _ => Err(ImportError::File {
                file: file.name.clone(),
                reason: format!("has {} top-level bodies ({}): name the robot's with `root`", top.len(), names()),
            }),
        },
    }
}

/// `root` and every body inside it, parents first (mjcf-rs lists bodies depth first).
fn subtree(model: &Model, root: usize) -> Vec<usize> {
    let mut ids = vec![root];
    for (id, entry) in model.bodies_iter().skip_while(|(id, _)| *id <= root) {
        match entry.parent {
            Some(parent) if ids.contains(&parent) => ids.push(id),
            _ => break,
        }
    }
    ids
}

/// The robot's actuators by the joint each drives, with their places; refused: actuators of a
/// kind or a transmission the import does not read, two on one joint.
fn actuators_by_joint<'m>(
    places: &Places,
    model: &'m Model,
    ids: &[usize],
) -> Result<Vec<JointActuator<'m>>, ImportError> {
    let robot_joints: Vec<&str> =
        ids.iter().flat_map(|&id| &model.bodies[id].body.joints).filter_map(|j| j.name.as_deref()).collect();
    let mut out: Vec<JointActuator<'_>> = Vec::new();
    for (k, actuator) in model.actuators.iter().enumerate() {
        let place = places.actuators[k].clone();
        let Some(joint) = &actuator.joint else {
            return Err(ImportError::at(
                &place,
                "expected `joint`: actuators through tendons, sites or bodies are not imported yet",
            ));
        };
        if !robot_joints.contains(&joint.as_str()) {
            continue;
        }
        if !matches!(actuator.kind, ActuatorKind::Motor | ActuatorKind::Position) {
            return Err(ImportError::at(&place, "only <motor> and <position> actuators are imported yet"));
        }
        if actuator.gear[1..].iter().any(|g| *g != 0.0) {
            return Err(ImportError::at(&place, "a joint's actuator takes one gear; got six"));
        }
        if let Some((_, (_, other))) = out.iter().find(|(j, _)| j == joint) {
            return Err(ImportError::at(&place, format!("a second actuator on joint `{joint}` (the first: {other})")));
        }
        out.push((joint.clone(), (actuator, place)));
    }
    Ok(out)
}

/// The mount the root's joints make: none (welded), `free`, a hinge, or MuJoCo's planar pattern
/// of a slide along x, a slide along y and a hinge about z at one point.
fn read_mount(
    root: &BodyEntry,
    place: &BodyPlace,
    geometry: &LinkGeometry,
    origins: &mut Vec<String>,
) -> Result<BodyMount, ImportError> {
    let joints = &root.body.joints;
    let at = |i: usize| place.joint(i);
    for (i, joint) in joints.iter().enumerate() {
        let limited = joint.limited.resolve(true, joint.range.is_some());
        if limited || joint.stiffness != 0.0 || joint.damping != 0.0 || joint.frictionloss != 0.0 || joint.ref_ != 0.0 {
            return Err(ImportError::at(
                at(i),
                "a root joint with a range, a spring, damping, friction or a reference position: the mount takes its \
                 armature only, and the rest is not imported yet",
            ));
        }
    }
    let list = (0..joints.len()).map(|i| at(i).to_string()).collect::<Vec<_>>().join(", ");
    let anchor_of = |joint: &Joint| DVec3::from_array(joint.pos) - geometry.centre;
    let (mount, armature, anchor) = match joints.as_slice() {
        [] => (Mount::Fixed, Vec::new(), DVec3::ZERO),
        [joint] if joint.type_ == JointType::Free => (Mount::Free, Vec::new(), DVec3::ZERO),
        [joint] if joint.type_ == JointType::Hinge => {
            let axis = unit_axis(joint, at(0))?;
            (Mount::Hinge { axis, anchor: anchor_of(joint) }, vec![joint.armature], DVec3::ZERO)
        }
        [_, _, _] => {
            let find = |kind: JointType, axis: DVec3| {
                joints.iter().position(|j| {
                    j.type_ == kind && unit_axis(j, &place.place).is_ok_and(|a| a.abs_diff_eq(axis, TOLERANCE))
                })
            };
            let (Some(x), Some(y), Some(turn)) =
                (find(JointType::Slide, DVec3::X), find(JointType::Slide, DVec3::Y), find(JointType::Hinge, DVec3::Z))
            else {
                return Err(ImportError::at(
                    at(0),
                    "three root joints are read as a planar mount only as a slide along x, a slide along y and a hinge \
                     about z",
                ));
            };
            if joints.iter().any(|j| j.pos != joints[0].pos) {
                return Err(ImportError::at(at(1), "a planar mount's three joints must sit at one point"));
            }
            let armature = vec![joints[x].armature, joints[y].armature, joints[turn].armature];
            (Mount::Planar, armature, anchor_of(&joints[0]))
        }
        _ => {
            return Err(ImportError::at(
                place.joints.first().unwrap_or(&place.place),
                "the root's joints are read as a mount: none (welded), a free joint, one hinge, or a slide along x, a \
                 slide along y and a hinge about z; other sets are not imported yet",
            ));
        }
    };
    origins.push(format!(
        "mount {mount:?} <- {}, armature {armature:?}, joint point ({}, {}, {}) from the root's centre of mass",
        if list.is_empty() { format!("{} (no joint: welded)", place.place) } else { list },
        anchor.x,
        anchor.y,
        anchor.z
    ));
    Ok(BodyMount { mount, armature, anchor })
}

fn unit_axis(joint: &Joint, place: &Place) -> Result<DVec3, ImportError> {
    let axis = DVec3::from_array(joint.axis);
    let length = axis.length();
    if !(length.is_finite() && length > 0.0) {
        return Err(ImportError::at(place, format!("`axis`: expected a non-zero axis, got {:?}", joint.axis)));
    }
    Ok(axis / length)
}

/// The joint joining `links[1]` to `links[0]`, and its origin line.
fn read_joint(
    model: &Model,
    entry: &BodyEntry,
    place: &BodyPlace,
    links: [usize; 2],
    geometry: [&LinkGeometry; 2],
    actuators: &[JointActuator<'_>],
) -> Result<(JointSpec, String), ImportError> {
    let body_origin = entry.body.pose.translation;
    let joints = &entry.body.joints;
    let (kind, joint, joint_place) = match joints.as_slice() {
        [] => (JointKind::Fixed, None, &place.place),
        [joint] => {
            let here = place.joint(0);
            let kind = match joint.type_ {
                JointType::Hinge => JointKind::Revolute { axis: unit_axis(joint, here)? },
                JointType::Ball => JointKind::Spherical,
                JointType::Slide => {
                    return Err(ImportError::at(here, "slide joints between bodies are not imported yet"));
                }
                JointType::Free => return Err(ImportError::at(here, "a free joint is read on a root body only")),
            };
            (kind, Some(joint), here)
        }
        _ => {
            return Err(ImportError::at(
                place.joint(1),
                "a body with several joints to its parent is not imported yet (except a root's, as its mount)",
            ));
        }
    };
    let pos = joint.map_or(DVec3::ZERO, |j| DVec3::from_array(j.pos));
    let name = joint
        .and_then(|j| j.name.clone())
        .unwrap_or_else(|| format!("{}_joint", entry.body.name.clone().unwrap_or_else(|| format!("link{}", links[1]))));
    rules::name(&name).map_err(|p| ImportError::at(joint_place, format!("the joint's name: {p}")))?;
    let mut spec = JointSpec {
        name: name.clone(),
        parent: links[0],
        child: links[1],
        kind,
        parent_anchor: body_origin + pos - geometry[0].centre,
        child_anchor: pos - geometry[1].centre,
        servo: None,
        range: None,
        motor: None,
    };
    let mut origin = format!("joint `{name}` <- {joint_place}: {kind:?}");
    let Some(joint) = joint else { return Ok((spec, origin + " (no joint element: welded)")) };
    if joint.stiffness != 0.0 || joint.frictionloss != 0.0 || joint.ref_ != 0.0 || joint.springdamper.is_some() {
        return Err(ImportError::at(
            joint_place,
            "a joint spring (`stiffness`, `springdamper`), `frictionloss` or `ref` is not imported yet",
        ));
    }
    if joint.limited.resolve(model.compiler.autolimits, joint.range.is_some()) {
        let [lower, upper] = joint.range.unwrap_or([0.0, 0.0]);
        if joint.type_ != JointType::Hinge {
            return Err(ImportError::at(joint_place, "a range on a ball joint is not imported yet"));
        }
        rules::joint_range(lower, upper, std::f64::consts::PI, "rad")
            .map_err(|p| ImportError::at(joint_place, format!("`range` (in radians): {p}")))?;
        spec.range = Some([lower, upper]);
        origin += &format!(", range ({lower:.6}, {upper:.6}) rad");
    }
    let actuator = actuators.iter().find(|(j, _)| *j == name).map(|(_, a)| a);
    let passive = joint.damping != 0.0 || joint.armature != 0.0;
    match actuator {
        None if passive => {
            return Err(ImportError::at(
                joint_place,
                "damping or armature on a joint without an actuator is not imported yet",
            ));
        }
        None => {}
        Some((actuator, actuator_place)) => {
            let gear = actuator.gear[0];
            let mut servo = PdGains::pd(0.0, joint.damping, 0.0);
            servo.rotor_inertia = joint.armature;
            match actuator.kind {
                ActuatorKind::Motor => {
                    let Some(control_range) = actuator
                        .ctrl_range
                        .filter(|r| actuator.ctrl_limited.resolve(model.compiler.autolimits, true) && r[0] < r[1])
                    else {
                        return Err(ImportError::at(
                            actuator_place,
                            "expected a limited `ctrlrange` (lower < upper): a motor's torque limit is its gear times \
                             its control's range",
                        ));
                    };
                    let motor = TorqueMotor { gear, control_range };
                    servo.max_torque = motor.peak_torque();
                    spec.motor = Some(motor);
                    origin += &format!(", torque motor <- {actuator_place}: gear {gear}, ctrlrange {control_range:?}");
                }
                _ => {
                    let Some(kp) = actuator.kp else {
                        return Err(ImportError::at(actuator_place, "expected `kp` on a position actuator"));
                    };
                    if gear != 1.0 {
                        return Err(ImportError::at(
                            actuator_place,
                            "a position actuator with a gear other than 1 is not imported yet",
                        ));
                    }
                    servo.stiffness = kp;
                    servo.damping += actuator.kv.unwrap_or(0.0);
                    servo.max_torque = match actuator.force_range {
                        Some([lower, upper]) if actuator.force_limited.resolve(model.compiler.autolimits, true) => {
                            lower.abs().max(upper.abs())
                        }
                        _ => UNLIMITED_TORQUE,
                    };
                    origin += &format!(", position servo <- {actuator_place}: kp {kp}, gear {gear}");
                }
            }
            origin += &format!(", damping {} N m s/rad, armature {} kg m^2", joint.damping, joint.armature);
            spec.servo = Some(servo);
        }
    }
    Ok((spec, origin))
}
