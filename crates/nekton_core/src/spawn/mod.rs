//! The spawning API that morphologies call: a [`RobotSpec`] in, entities and rapier bodies out.
//! [`spawn_robot`] validates the spec, lays the links out at rest, then builds the links (bodies
//! and force-model components), the mount, the joints, and the robot's own entity.

mod in_pool;
mod layout;
mod rig;
mod spec;

pub use spec::{Control, DeploymentSpec, JointSpec, LinkSpec, LoadSpec, Mount, RobotSpec, StartMotion};

use crate::bridge::{BodySpec, LinkBody, PhysicsBridge, PoolSpec};
use crate::components::{Joint, JointKind, JointMotor, JointServo, JointState, JointTarget, Link, LinkState, Robot};
use crate::control::{Deployable, Deployment, Gait, Retractable, RobotGait};
use crate::error::SpawnError;
use crate::forces::{AddedMass, BUILTINS, ForceModelId, ForceModels, LinkInput, LinkModels, LinkWrench};
use crate::measure::{JointMetrics, MetricSpec, RobotMetrics};
use crate::prescribed::{PrescribedLink, PrescribedMotion};
use bevy_ecs::prelude::{Entity, EntityWorldMut, World};
use glam::{DQuat, DVec3};
use layout::{
    Pose, body_length, expand_two_axis_joints, fill_body_wave_lengths, front_along, rest_poses, servo_spacing,
    spine_servos,
};

/// Inserts the components of the link's force models on its entity, with the list of the models
/// attached ([`LinkModels`]): every built-in model the spec asks for, in the built-ins' order
/// (weight on every link), then the plugins' models of the spec.
fn attach_force_models(
    entity: &mut EntityWorldMut<'_>,
    link: &LinkSpec,
    loads: &[(DVec3, DVec3, f64, f64)],
    extras: &[ForceModelId],
) {
    let mut models = LinkModels::default();
    let input = LinkInput { spec: link, loads };
    for (id, model) in (0..).map(ForceModelId).zip(&BUILTINS) {
        if (model.attach)(&input, entity) {
            models.attach(id);
        }
    }
    for (extra, &id) in link.extra_forces.iter().zip(extras) {
        extra.insert(entity);
        models.attach(id);
    }
    entity.insert(models);
}

/// The table ids of every link's plugin force models (by link index), or the first name the
/// table does not have.
fn extra_force_ids(table: &ForceModels, spec: &RobotSpec) -> Result<Vec<Vec<ForceModelId>>, SpawnError> {
    spec.links
        .iter()
        .map(|link| {
            link.extra_forces
                .iter()
                .map(|extra| {
                    table.find(extra.model()).ok_or_else(|| SpawnError::UnknownForceModel {
                        link: link.name.clone(),
                        model: extra.model().to_owned(),
                        known: table.iter().map(|(_, m)| m.name.clone()).collect(),
                    })
                })
                .collect()
        })
        .collect()
}

/// The robots spawned so far: their names (a new one is checked against them) and their links
/// (kept in [`crate::engine::Spawner`]).
#[derive(Default)]
pub(crate) struct Spawned {
    names: crate::rules::RobotNames<()>,
    links: usize,
    /// Each robot's link count cubed, summed ([`crate::rules::MAX_SCENE_CUBED_LINKS`]).
    cubed_links: usize,
}

/// Builds a robot: validates the spec, places every link at rest (each joint at zero angle),
/// creates the link entities with their force-model components, the rapier bodies and the
/// multibody joints, and returns the robot's entity.
pub fn spawn_robot(world: &mut World, mut spec: RobotSpec) -> Result<Entity, SpawnError> {
    spec.validate().map_err(SpawnError::Invalid)?;
    let extras = extra_force_ids(world.resource::<ForceModels>(), &spec)?;
    if world.resource::<crate::engine::Spawner>().spawned.names.same(&spec.name).is_some() {
        return Err(SpawnError::DuplicateRobot(spec.name));
    }
    let dt = world.resource::<crate::water::SimClock>().dt;
    let periods = [
        ("gait", spec.gait.as_ref().and_then(Gait::shortest_period)),
        ("metrics.period", spec.metrics.and_then(|m| m.period)),
        ("mount.wave", wave_period(&spec)),
    ];
    for (what, period) in periods {
        if let Some(period) = period {
            crate::rules::period_in_steps(period, dt).map_err(|problem| SpawnError::Setting { what, problem })?;
        }
    }
    let spawned = &world.resource::<crate::engine::Spawner>().spawned;
    let (in_scene, cubed) = (spawned.links, spawned.cubed_links);
    let own = spec.expanded_links();
    crate::rules::count(in_scene + own, 1, crate::rules::MAX_SCENE_LINKS, "links in the scene")
        .map_err(|problem| SpawnError::Setting { what: "links in the scene", problem })?;
    let what = "robots' link counts cubed, summed, in the scene (the cost of their dense solves)";
    crate::rules::count(cubed + own.pow(3), 1, crate::rules::MAX_SCENE_CUBED_LINKS, what)
        .map_err(|problem| SpawnError::Setting { what: "links in the scene", problem })?;
    if let Some((other, why)) = spawned.names.collision(&spec.name).map(|(other, _, why)| (other.to_owned(), why)) {
        return Err(SpawnError::RobotNamesCollide { name: spec.name, other, why });
    }
    expand_two_axis_joints(&mut spec);
    let spawn_order = world.query::<&Robot>().iter(world).count();
    let poses = rest_poses(&spec);
    check_gait_order(&spec, &poses)?;
    if world.resource::<crate::engine::Spawner>().contacts {
        if let Some(pool) = world.get_resource::<PoolSpec>() {
            in_pool::check_inside_pool(&spec, &poses, pool)?;
        }
        in_pool::check_apart_from_robots(world, &spec, &poses)?;
    }
    let prescribed = prescribed_motion(&spec, &poses);
    let rig = rig::towing_rig(&spec, &poses, dt);
    let robot = world.spawn_empty().id();
    world.resource_mut::<PhysicsBridge>().begin_robot();
    let links = spawn_links(world, &spec, &poses, prescribed, &extras, robot);
    let mut joints: Vec<Entity> = spawn_mount(world, &spec, robot, links[0])?.into_iter().collect();
    // A prescribed robot's links move on their own: its joints only gave the rest layout.
    if prescribed.is_none() {
        joints.extend(spawn_joints(world, &spec, robot, &links)?);
    }
    let towing = rig.map(|rig| {
        world.entity_mut(links[0]).insert(rig.carriage);
        for (joint, wave_joint) in spec.joints.iter().zip(rig.wave_joints) {
            if let Some(wave_joint) = wave_joint {
                world.entity_mut(links[joint.child]).insert(wave_joint);
            }
        }
        rig.towing
    });
    register_bodies(world, &spec, &links, prescribed.is_some());
    if let Some(towing) = &towing {
        start_on_the_rig(world, towing, &links, &spec);
    }
    if spec.velocity != DVec3::ZERO {
        start_moving(world, spec.velocity, &links);
    }
    if spec.start != StartMotion::default() {
        start_in_motion(world, &spec, &links);
    }
    let motion = Motion { prescribed, towing };
    let spawned = &mut world.resource_mut::<crate::engine::Spawner>().into_inner().spawned;
    spawned.names.insert(&spec.name, ());
    spawned.links += links.len();
    spawned.cubed_links += links.len().pow(3);
    finish_robot(world, spec, RobotEntities { robot, links, joints }, &poses, motion, spawn_order);
    Ok(robot)
}

/// A wave gait's joints are the robot's servoed joints in the order listed, from the head: the
/// first of them must be the body's own (the spine from the root to the tail), head first.
fn check_gait_order(spec: &RobotSpec, poses: &[Pose]) -> Result<(), SpawnError> {
    if !spec.gait.as_ref().is_some_and(Gait::numbers_joints_along_the_body) {
        return Ok(());
    }
    let (_, (tail, _)) = body_length(spec, poses);
    let spine = spine_servos(spec, tail);
    let driven: Vec<usize> = (0..spec.joints.len()).filter(|&i| spec.joints[i].servo.is_some()).collect();
    let given = &driven[..spine.len().min(driven.len())];
    if given == spine.as_slice() {
        return Ok(());
    }
    let names = |indices: &[usize]| {
        indices.iter().map(|&i| format!("`{}`", spec.joints[i].name)).collect::<Vec<_>>().join(", ")
    };
    Err(SpawnError::GaitOrder { robot: spec.name.clone(), given: names(given), spine: names(&spine) })
}

/// The towed motion of a robot on `mount: Prescribed`, its nose at the rest body's front.
fn prescribed_motion(spec: &RobotSpec, poses: &[Pose]) -> Option<PrescribedMotion> {
    let Mount::Prescribed { speed, wave } = spec.mount else { return None };
    let axis = spec.rotation * DVec3::X;
    let front = front_along(spec, poses, axis);
    let nose = spec.position + axis * (front - spec.position.dot(axis));
    Some(PrescribedMotion { speed, wave, nose, rotation: spec.rotation })
}

/// Every link's entity with its state, its force models and its rapier body (kinematic for a
/// prescribed robot, placed on its motion), in the spec's order.
fn spawn_links(
    world: &mut World,
    spec: &RobotSpec,
    poses: &[Pose],
    prescribed: Option<PrescribedMotion>,
    extras: &[Vec<ForceModelId>],
    robot: Entity,
) -> Vec<Entity> {
    let contacts = world.resource::<crate::engine::Spawner>().contacts;
    let models = world.resource::<ForceModels>().len();
    let axis = spec.rotation * DVec3::X;
    let mut entities = Vec::with_capacity(spec.links.len());
    for (index, link) in spec.links.iter().enumerate() {
        let (rest_position, rest_rotation) = poses[index];
        let on_motion = prescribed.map(|motion| {
            let xi = (motion.nose - rest_position).dot(axis);
            (xi, motion.state(xi, 0.0))
        });
        let (position, rotation) = on_motion.map_or((rest_position, rest_rotation), |(_, s)| (s.position, s.rotation));
        let body = world.resource_mut::<PhysicsBridge>().insert_body(&BodySpec {
            position,
            rotation,
            mass: link.mass + link.held_added_mass().isotropic_mass(),
            inertia: link.inertia + link.held_added_mass().rotational,
            fixed: index == 0 && spec.mount == Mount::Fixed,
            collider: contacts.then_some(link.shape),
            kinematic: prescribed.is_some(),
        });
        let state = match on_motion {
            Some((_, s)) => s.into(),
            None => LinkState { position: position.as_vec3(), rotation: rotation.as_quat(), ..LinkState::default() },
        };
        let mut entity = world.spawn((
            Link { robot, index, name: link.name.clone(), shape: link.shape, mass: link.mass, inertia: link.inertia },
            state,
            LinkWrench::for_models(models),
            body,
        ));
        let loads: Vec<_> =
            spec.loads.iter().filter(|l| l.link == index).map(|l| (l.force, l.torque, l.start, l.end)).collect();
        attach_force_models(&mut entity, link, &loads, extras.get(index).map_or(&[], Vec::as_slice));
        if let Some((xi, _)) = on_motion {
            entity.insert(PrescribedLink { xi });
        }
        let id = entity.id();
        if contacts {
            world.resource_mut::<PhysicsBridge>().tag_colliders(body.handle, id);
        }
        entities.push(id);
    }
    entities
}

/// A joint's components on its child link's entity.
fn joint_components(joint: Joint) -> (Joint, JointState, JointTarget, JointMetrics) {
    (joint, JointState::default(), JointTarget::default(), JointMetrics::default())
}

/// The mount's joint to the world (a hinge or the planar mount), on the root's entity: a fixed
/// anchor body at the joint point, in the robot's initial orientation, from which the mount's
/// angle is measured.
fn spawn_mount(world: &mut World, spec: &RobotSpec, robot: Entity, root: Entity) -> Result<Option<Entity>, SpawnError> {
    let (kind, anchor) = match spec.mount {
        Mount::Planar => (JointKind::Planar, spec.mount_anchor),
        Mount::Towed { .. } => (JointKind::Planar, DVec3::ZERO),
        Mount::Hinge { axis, anchor } => (JointKind::Revolute { axis: axis.normalize() }, anchor),
        _ => return Ok(None),
    };
    let world_anchor = spec.position + spec.rotation * anchor;
    let anchor_body = world.resource_mut::<PhysicsBridge>().insert_anchor(world_anchor, spec.rotation);
    let root_body = world.get::<LinkBody>(root).expect("just spawned").handle;
    let mut bridge = world.resource_mut::<PhysicsBridge>();
    bridge.insert_joint(anchor_body, root_body, kind, [DVec3::ZERO, anchor], None, "mount")?;
    bridge.set_armature(root_body, &spec.mount_armature);
    world.entity_mut(root).insert(joint_components(Joint {
        robot,
        name: "mount".to_owned(),
        parent: None,
        kind,
        parent_anchor: DVec3::ZERO,
        child_anchor: anchor,
        world_frame: spec.rotation,
    }));
    Ok(Some(root))
}

/// Every joint as a rapier multibody joint, with its components (and its servo) on its child's
/// entity; the servo's torque pair makes its two links carry the actuator model.
fn spawn_joints(
    world: &mut World,
    spec: &RobotSpec,
    robot: Entity,
    links: &[Entity],
) -> Result<Vec<Entity>, SpawnError> {
    let mut entities = Vec::with_capacity(spec.joints.len());
    for joint in &spec.joints {
        let (parent, child) = (links[joint.parent], links[joint.child]);
        let parent_body = world.get::<LinkBody>(parent).expect("just spawned").handle;
        let child_body = world.get::<LinkBody>(child).expect("just spawned").handle;
        let kind = match joint.kind {
            JointKind::Revolute { axis } => JointKind::Revolute { axis: axis.normalize() },
            other => other,
        };
        world.resource_mut::<PhysicsBridge>().insert_joint(
            parent_body,
            child_body,
            kind,
            [joint.parent_anchor, joint.child_anchor],
            joint.range,
            &joint.name,
        )?;
        let mut entity = world.entity_mut(child);
        entity.insert(joint_components(Joint {
            robot,
            name: joint.name.clone(),
            parent: Some(parent),
            kind,
            parent_anchor: joint.parent_anchor,
            child_anchor: joint.child_anchor,
            world_frame: DQuat::IDENTITY,
        }));
        if let (Some(gains), JointKind::Revolute { .. }) = (joint.servo, kind) {
            entity.insert(JointServo(gains));
            if let Some(motor) = joint.motor {
                entity.insert(JointMotor(motor));
            }
            for link in [child, parent] {
                if let Some(mut models) = world.get_mut::<LinkModels>(link) {
                    models.attach(ForceModelId::ACTUATOR);
                }
            }
        }
        entities.push(child);
    }
    Ok(entities)
}

/// Completes the robot's bodies in the bridge: its multibody settled, the links with an
/// anisotropic added mass registered for the implicit treatment (none for a prescribed robot).
fn register_bodies(world: &mut World, spec: &RobotSpec, links: &[Entity], prescribed: bool) {
    let root = world.get::<LinkBody>(links[0]).expect("just spawned").handle;
    let rests: Vec<_> = if prescribed {
        Vec::new()
    } else {
        links
            .iter()
            .zip(&spec.links)
            .map(|(&e, l)| {
                let held = *l.held_added_mass();
                (world.get::<LinkBody>(e).expect("just spawned").handle, e, held, held.change_to(&l.added_mass))
            })
            .collect()
    };
    if let Some(free) = world.resource_mut::<PhysicsBridge>().finish_robot(root, rests) {
        world.entity_mut(free).insert(crate::forces::KirchhoffStepped);
    }
}

/// A towed robot starts on its rig's motion at t = 0: the carriage at its target coordinates and
/// rates, and with a wave every joint at the wave's angle and rate (its [`JointState`] too, from
/// which its servo predicts its first torque); every link's state is then read back from rapier.
fn start_on_the_rig(world: &mut World, towing: &crate::towing::Towing, links: &[Entity], spec: &RobotSpec) {
    let (coordinates, rates) = towing.carriage_target(0.0);
    let body = |world: &World, e: Entity| world.get::<LinkBody>(e).expect("just spawned").handle;
    let mut motion = vec![(body(world, links[0]), coordinates.to_vec(), rates.to_vec())];
    for joint in &spec.joints {
        let child = links[joint.child];
        if let Some(wave_joint) = world.get::<crate::towing::WaveJoint>(child) {
            let (angle, rate) = towing.joint_target(wave_joint, 0.0);
            motion.push((body(world, child), vec![angle], vec![rate]));
            if let Some(mut state) = world.get_mut::<JointState>(child) {
                (state.angle, state.rate) = (angle, rate);
            }
        }
    }
    world.resource_mut::<PhysicsBridge>().set_joint_motion(&motion);
    read_back_link_states(world, links);
}

/// A free robot starts moving with `velocity` (world frame) at t = 0: its root's free joint gets
/// that velocity and every other joint none, so that every link moves with it; every link's state
/// is then read back from rapier.
fn start_moving(world: &mut World, velocity: DVec3, links: &[Entity]) {
    let root = world.get::<LinkBody>(links[0]).expect("just spawned").handle;
    let rates = vec![velocity.x, velocity.y, velocity.z, 0.0, 0.0, 0.0];
    world.resource_mut::<PhysicsBridge>().set_joint_motion(&[(root, vec![0.0; 6], rates)]);
    read_back_link_states(world, links);
}

/// A robot starts with its [`StartMotion`] at t = 0: a planar root's mount joint at its rates, each
/// named joint at its angle and rate (its [`JointState`] too, from which its servo predicts its
/// first torque); every link's state is then read back from rapier.
fn start_in_motion(world: &mut World, spec: &RobotSpec, links: &[Entity]) {
    let body = |world: &World, e: Entity| world.get::<LinkBody>(e).expect("just spawned").handle;
    let mut motion = Vec::new();
    if matches!(spec.mount, Mount::Planar) && spec.start.planar != DVec3::ZERO {
        motion.push((body(world, links[0]), vec![0.0; 3], spec.start.planar.to_array().to_vec()));
    }
    for (name, angle, rate) in &spec.start.joints {
        let Some(joint) = spec.joints.iter().find(|j| &j.name == name) else { continue };
        let child = links[joint.child];
        motion.push((body(world, child), vec![*angle], vec![*rate]));
        if let Some(mut state) = world.get_mut::<JointState>(child) {
            (state.angle, state.rate) = (*angle, *rate);
        }
    }
    world.resource_mut::<PhysicsBridge>().set_joint_motion(&motion);
    read_back_link_states(world, links);
}

/// Every link's [`LinkState`] as rapier holds it.
fn read_back_link_states(world: &mut World, links: &[Entity]) {
    for &link in links {
        let body = *world.get::<LinkBody>(link).expect("just spawned");
        let Some((position, rotation, v, w)) = world.resource::<PhysicsBridge>().link_state(body) else { continue };
        if let Some(mut state) = world.get_mut::<LinkState>(link) {
            *state = LinkState { position, rotation, linear_velocity: v, angular_velocity: w, ..LinkState::default() };
        }
    }
}

/// The period of the wave a robot's mount imposes (a prescribed motion's or a towing rig's), s.
fn wave_period(spec: &RobotSpec) -> Option<f64> {
    match spec.mount {
        Mount::Prescribed { wave, .. } | Mount::Towed { wave: Some(wave), .. } => Some(1.0 / wave.frequency),
        _ => None,
    }
}

/// What moves a robot besides its gait: a prescribed motion or a towing rig.
struct Motion {
    prescribed: Option<PrescribedMotion>,
    towing: Option<crate::towing::Towing>,
}

/// The entities of a robot being spawned.
struct RobotEntities {
    robot: Entity,
    links: Vec<Entity>,
    joints: Vec<Entity>,
}

/// The robot's own entity: its [`Robot`], metrics, contacts, gait (body waves given the rest
/// spacing of their joints), prescribed motion and deployment.
fn finish_robot(
    world: &mut World,
    spec: RobotSpec,
    entities: RobotEntities,
    poses: &[Pose],
    motion: Motion,
    order: usize,
) {
    let RobotEntities { robot, links, joints } = entities;
    let (length, (tail_link, tail_point)) = body_length(&spec, poses);
    let spacing = servo_spacing(&spec, poses, (tail_link, tail_point));
    let period = wave_period(&spec).or_else(|| spec.gait.as_ref().and_then(Gait::period));
    // A body wave beats the tail, whether a gait or the mount (prescribed, or towed with a wave)
    // drives it.
    let beats_tail = wave_period(&spec).is_some() || spec.gait.as_ref().is_some_and(Gait::beats_tail);
    let metric_spec = match spec.metrics {
        Some(m) => MetricSpec {
            settling: m.settling,
            period: m.period.or(period),
            tail_beat: m.tail_beat.or(Some(beats_tail)),
        },
        None => MetricSpec { settling: period.map_or(0.0, |p| 3.0 * p), period, tail_beat: Some(beats_tail) },
    };
    let tail = (links[tail_link], tail_point);
    let dry_mass = spec.links.iter().map(|l| l.mass).sum();
    let heading = spec.rotation * DVec3::X;
    if let Some(d) = &spec.deployment {
        let deploy: Vec<Entity> = d.deploy.iter().map(|&i| links[i]).collect();
        let retract: Vec<Entity> = d.retract.iter().map(|&i| links[i]).collect();
        for (&e, factor) in deploy.iter().map(|e| (e, 0.0)).chain(retract.iter().map(|e| (e, 1.0))) {
            let mut link = world.entity_mut(e);
            link.insert(Deployable { factor, next: factor });
            if let Some(&r) = link.get::<Retractable>()
                && let Some(mut added) = link.get_mut::<AddedMass>()
            {
                added.matrices = r.retracted.blend(&r.deployed, factor);
            }
        }
        world.entity_mut(robot).insert(Deployment { deploy, retract, at: d.at, blend: d.blend });
    }
    let computed_torque = (spec.control == spec::Control::ComputedTorque).then(|| {
        let joints: Vec<(usize, usize)> = spec.joints.iter().map(|j| (j.parent, j.child)).collect();
        use crate::computed_torque::{ComputedTorque, RootMotion};
        let root = match spec.mount {
            Mount::Free => RootMotion::Free,
            Mount::Hinge { .. } | Mount::Planar => RootMotion::Jointed,
            Mount::Fixed | Mount::Towed { .. } | Mount::Prescribed { .. } => RootMotion::Held,
        };
        ComputedTorque::new(&links, &joints, root)
    });
    let mut entity = world.entity_mut(robot);
    if let Some(control) = computed_torque {
        entity.insert(control);
    }
    entity.insert((
        Robot {
            name: spec.name,
            morphology: spec.morphology,
            root: links[0],
            links,
            joints,
            body_length: length,
            dry_mass,
            order,
        },
        RobotMetrics::start(spec.position, heading, tail, metric_spec),
        crate::bridge::RobotContacts::default(),
    ));
    if let Some(mut gait) = spec.gait {
        fill_body_wave_lengths(&mut gait, &spacing);
        entity.insert(RobotGait(gait));
    }
    if let Some(prescribed) = motion.prescribed {
        entity.insert(prescribed);
    }
    if let Some(towing) = motion.towing {
        entity.insert(towing);
    }
}
