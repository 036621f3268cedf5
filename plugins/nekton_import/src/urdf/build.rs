//! urdf-rs's robot as a Nekton robot: the link that is no joint's child is the root (its mount is
//! the scene's), every joint joins its child link to its parent (`docs/import.md`).

use crate::axes::{AXIS_TOLERANCE, along_x, permuted};
use crate::error::{ImportError, Place};
use crate::source::XmlFile;
use crate::xml;
use glam::{DQuat, DVec3, EulerRot};
use nekton_core::{JointKind, JointSpec, LinkSpec, rules};
use nekton_gait::PdGains;
use nekton_hydro::Shape;
use nekton_scene::RobotBody;
use roxmltree::Node;
use urdf_rs::{Geometry, JointType, Robot};

/// The places of a URDF file's links and joints (by name), and of each link's `<inertial>` and
/// first `<collision>` or `<visual>`.
pub(crate) struct Places {
    robot: Place,
    links: Vec<(String, LinkPlace)>,
    joints: Vec<(String, Place)>,
}

/// A link's place and its children's.
struct LinkPlace {
    place: Place,
    inertial: Option<Place>,
    geometry: Option<Place>,
}

/// The places of `file`'s `<link>` and `<joint>` elements; refused before urdf-rs reads it: a
/// root element other than `<robot>`.
pub(crate) fn places(file: &XmlFile) -> Result<Places, ImportError> {
    let doc = xml::parse(file)?;
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(ImportError::at(
            &xml::place(file, &doc, root),
            "expected a URDF file, whose root element is <robot>",
        ));
    }
    let mut places = Places { robot: xml::place(file, &doc, root), links: Vec::new(), joints: Vec::new() };
    for node in root.children().filter(Node::is_element) {
        let name = node.attribute("name").unwrap_or_default().to_owned();
        let here = xml::place(file, &doc, node);
        match node.tag_name().name() {
            "link" => {
                let child =
                    |tag: &str| node.children().find(|n| n.tag_name().name() == tag).map(|n| xml::place(file, &doc, n));
                let geometry = child("collision").or_else(|| child("visual"));
                places.links.push((name, LinkPlace { place: here, inertial: child("inertial"), geometry }));
            }
            "joint" => places.joints.push((name, here)),
            _ => {}
        }
    }
    Ok(places)
}

impl Places {
    fn link(&self, name: &str) -> Option<&LinkPlace> {
        self.links.iter().find(|(n, _)| n == name).map(|(_, p)| p)
    }

    fn joint(&self, name: &str) -> Option<&Place> {
        self.joints.iter().find(|(n, _)| n == name).map(|(_, p)| p)
    }
}

/// URDF's `rpy`: turns about the fixed x, y, z axes, in that order.
fn rotation(rpy: [f64; 3]) -> DQuat {
    DQuat::from_euler(EulerRot::ZYX, rpy[2], rpy[1], rpy[0])
}

/// A link's shape (along the link's x), centre of mass and principal moments, from its first
/// collision (or visual) geometry and its `<inertial>`.
fn link_spec(link: &urdf_rs::Link, place: &LinkPlace) -> Result<(LinkSpec, DVec3, String), ImportError> {
    let here = &place.place;
    let inertial_place = place.inertial.as_ref().unwrap_or(here);
    let geometry_place = place.geometry.as_ref().unwrap_or(here);
    let (geometry, origin) = match (link.collision.first(), link.visual.first()) {
        (Some(c), _) => (&c.geometry, &c.origin),
        (None, Some(v)) => (&v.geometry, &v.origin),
        (None, None) => {
            return Err(ImportError::at(here, "expected a <collision> or <visual> geometry (the link's shape)"));
        }
    };
    if link.collision.len() > 1 {
        return Err(ImportError::at(here, "several <collision> geometries: a link has one shape; not imported yet"));
    }
    let turn = rotation(origin.rpy.0);
    let centre = DVec3::from_array(origin.xyz.0);
    let positive = |value: f64, what: &str| {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(ImportError::at(geometry_place, format!("expected {what} > 0, got {value}")))
        }
    };
    let shape = match geometry {
        Geometry::Sphere { radius } => Shape::Sphere { radius: positive(*radius, "the radius")? },
        Geometry::Cylinder { radius, length } | Geometry::Capsule { radius, length } => {
            if !along_x(turn * DVec3::Z) {
                return Err(ImportError::at(
                    geometry_place,
                    "the geometry's axis (its frame's z) is not along the link's x: a link's cylinder or capsule lies \
                     along x (turn it onto x with rpy=\"0 1.5707963 0\"); other directions are not imported yet",
                ));
            }
            let (radius, length) = (positive(*radius, "the radius")?, positive(*length, "the length")?);
            if matches!(geometry, Geometry::Cylinder { .. }) {
                Shape::Cylinder { radius, length }
            } else {
                Shape::Capsule { radius, length: length + 2.0 * radius }
            }
        }
        Geometry::Box { size } => {
            let half = permuted(size.0.map(|s| 0.5 * s), turn).ok_or_else(|| {
                ImportError::at(geometry_place, "the box is turned off the link's axes: not imported yet")
            })?;
            for s in half.to_array() {
                positive(s, "each side")?;
            }
            Shape::Box { half_extents: half }
        }
        Geometry::Mesh { .. } => {
            return Err(ImportError::at(
                geometry_place,
                "mesh geometries are not imported yet: give the link a primitive of the mesh's size",
            ));
        }
    };
    let inertial = &link.inertial;
    let mass = inertial.mass.value;
    if !(mass.is_finite() && mass > 0.0) {
        return Err(ImportError::at(
            inertial_place,
            format!("expected a positive mass, got {mass} kg: a moving link needs one"),
        ));
    }
    let i = &inertial.inertia;
    let scale = i.ixx.abs().max(i.iyy.abs()).max(i.izz.abs());
    if [i.ixy, i.ixz, i.iyz].iter().any(|p| p.abs() > AXIS_TOLERANCE * scale) {
        return Err(ImportError::at(
            inertial_place,
            "the inertia has products (ixy, ixz, iyz): a link's principal axes are its own, and others are not imported yet",
        ));
    }
    let moments = permuted([i.ixx, i.iyy, i.izz], rotation(inertial.origin.rpy.0)).ok_or_else(|| {
        ImportError::at(inertial_place, "the inertial frame is turned off the link's axes: not imported yet")
    })?;
    if !(moments.is_finite() && moments.min_element() > 0.0) {
        return Err(ImportError::at(inertial_place, format!("expected positive moments, got {moments}")));
    }
    let com = DVec3::from_array(inertial.origin.xyz.0);
    if (com - centre).length() > AXIS_TOLERANCE * (1.0 + centre.length()) {
        return Err(ImportError::at(
            inertial_place,
            format!(
                "the centre of mass {com} is off the geometry's centre {centre}: a link's shape sits at its centre of \
                 mass, and links whose geometry is elsewhere are not imported yet"
            ),
        ));
    }
    let spec = LinkSpec::new(link.name.clone(), shape, mass).with_inertia(moments).with_volume(0.0);
    let origin = format!(
        "link `{}` <- {here}: {mass} kg and moments {moments} from {inertial_place}, shape from {geometry_place}",
        link.name
    );
    Ok((spec, com, origin))
}

/// Builds the robot: links in tree order from the root, every joint's child joined to its parent.
pub(crate) fn build(places: &Places, robot: &Robot, servo: Option<PdGains>) -> Result<RobotBody, ImportError> {
    let whole = || places.robot.clone();
    let link_place = |name: &str| places.link(name).map(|p| &p.place).cloned().unwrap_or_else(whole);
    for joint in &robot.joints {
        let here = places.joint(&joint.name).cloned().unwrap_or_else(whole);
        for end in [&joint.parent.link, &joint.child.link] {
            if !robot.links.iter().any(|l| &l.name == end) {
                return Err(ImportError::at(&here, format!("joins link `{end}`, which the file does not have")));
            }
        }
    }
    let roots: Vec<&urdf_rs::Link> =
        robot.links.iter().filter(|l| !robot.joints.iter().any(|j| j.child.link == l.name)).collect();
    let root = match roots.as_slice() {
        [root] => *root,
        [] => return Err(ImportError::at(&whole(), "every link is some joint's child: the links form a loop")),
        _ => {
            let names = roots.iter().map(|l| format!("`{}`", l.name)).collect::<Vec<_>>().join(", ");
            return Err(ImportError::at(&whole(), format!("has several root links ({names}): a robot is one tree")));
        }
    };
    if robot.links.len() > rules::MAX_LINKS {
        return Err(ImportError::at(
            &whole(),
            format!("has {} links; at most {} are imported", robot.links.len(), rules::MAX_LINKS),
        ));
    }
    // Links in tree order (each after its parent), from the root.
    let mut order: Vec<&str> = vec![root.name.as_str()];
    let mut next = 0;
    while next < order.len() {
        let parent = order[next];
        for joint in robot.joints.iter().filter(|j| j.parent.link == parent) {
            if order.contains(&joint.child.link.as_str()) {
                let here = places.joint(&joint.name).cloned().unwrap_or_else(whole);
                return Err(ImportError::at(&here, format!("link `{}` has two parents", joint.child.link)));
            }
            order.push(&joint.child.link);
        }
        next += 1;
    }
    if let Some(lost) = robot.links.iter().find(|l| !order.contains(&l.name.as_str())) {
        return Err(ImportError::at(
            &link_place(&lost.name),
            format!("is not reached from the root link `{}`: its joints form a loop", root.name),
        ));
    }
    let mut body = RobotBody::default();
    let mut centres = Vec::new();
    for name in &order {
        let link = robot.links.iter().find(|l| l.name == *name).expect("a link of the file");
        let place = places
            .link(name)
            .ok_or_else(|| ImportError::at(&whole(), format!("link `{name}` is not found in the text")))?;
        rules::name(name).map_err(|p| ImportError::at(&place.place, format!("the link's name: {p}")))?;
        let (spec, com, origin) = link_spec(link, place)?;
        body.links.push(spec);
        centres.push(com);
        body.origins.push(origin);
    }
    let index = |name: &str| order.iter().position(|n| *n == name).expect("ordered");
    for joint in robot.joints.iter() {
        let here = places.joint(&joint.name).cloned().unwrap_or_else(|| link_place(&joint.child.link));
        rules::name(&joint.name).map_err(|p| ImportError::at(&here, format!("the joint's name: {p}")))?;
        if !rotation(joint.origin.rpy.0).abs_diff_eq(DQuat::IDENTITY, AXIS_TOLERANCE) {
            return Err(ImportError::at(
                &here,
                "the joint's origin turns the child link (rpy): a link keeps its robot's orientation at rest, and turned \
                 links are not imported yet",
            ));
        }
        if joint.mimic.is_some() {
            return Err(ImportError::at(&here, "mimic joints are not imported yet"));
        }
        let (parent, child) = (index(&joint.parent.link), index(&joint.child.link));
        let axis = DVec3::from_array(joint.axis.xyz.0);
        let revolute = || {
            let length = axis.length();
            if length.is_finite() && length > 0.0 {
                Ok(JointKind::Revolute { axis: axis / length })
            } else {
                Err(ImportError::at(&here, format!("`axis`: expected a non-zero axis, got {axis}")))
            }
        };
        let kind = match joint.joint_type {
            JointType::Revolute | JointType::Continuous => revolute()?,
            JointType::Fixed => JointKind::Fixed,
            JointType::Spherical => JointKind::Spherical,
            JointType::Prismatic | JointType::Floating | JointType::Planar => {
                return Err(ImportError::at(
                    &here,
                    format!("a {:?} joint between links is not imported yet", joint.joint_type),
                ));
            }
        };
        let range = if joint.joint_type == JointType::Revolute {
            let (lower, upper) = (joint.limit.lower, joint.limit.upper);
            rules::joint_range(lower, upper, std::f64::consts::PI, "rad")
                .map_err(|p| ImportError::at(&here, format!("`limit` lower and upper (radians): {p}")))?;
            Some([lower, upper])
        } else {
            None
        };
        let dynamics = joint.dynamics.as_ref();
        let (damping, friction) = dynamics.map_or((0.0, 0.0), |d| (d.damping, d.friction));
        if friction != 0.0 {
            return Err(ImportError::at(&here, "joint friction is not imported yet"));
        }
        let driven = matches!(kind, JointKind::Revolute { .. }).then_some(servo).flatten().map(|mut s| {
            s.damping += damping;
            if joint.limit.effort > 0.0 {
                s.max_torque = s.max_torque.min(joint.limit.effort);
            }
            s
        });
        if driven.is_none() && damping != 0.0 {
            return Err(ImportError::at(&here, "damping on a joint without a servo is not imported yet"));
        }
        let anchor = DVec3::from_array(joint.origin.xyz.0);
        body.joints.push(JointSpec {
            name: joint.name.clone(),
            parent,
            child,
            kind,
            parent_anchor: anchor - centres[parent],
            child_anchor: -centres[child],
            servo: driven,
            range,
            motor: None,
        });
        body.origins.push(format!(
            "joint `{}` <- {here}: {kind:?}{}{}",
            joint.name,
            range.map_or_else(String::new, |[l, u]| format!(", range ({l}, {u}) rad")),
            driven.map_or_else(|| ", no servo".to_owned(), |s| format!(", servo limited at {} N m", s.max_torque))
        ));
    }
    Ok(body)
}
