//! The bridge's systems: push, step, write back, detect divergence.

use super::bodies::{LinkBody, Partition, PhysicsBridge};
use crate::components::{Link, LinkState, Robot};
use crate::control::Deployable;
use crate::error::{Divergence, DivergenceReason};
use crate::forces::LinkWrench;
use crate::water::{SimClock, Water};
use bevy_ecs::prelude::{Query, Res, ResMut, Resource};

/// The first divergence seen, if any: the engine stops on it.
#[derive(Resource, Default, Debug)]
pub(crate) struct DivergenceReport(pub Option<Divergence>);

/// Step, first: every link's rapier forces are reset and the step's wrench total is added.
pub(crate) fn push_wrenches(mut bridge: ResMut<PhysicsBridge>, links: Query<(&LinkBody, &LinkWrench)>) {
    for (body, wrench) in &links {
        let bodies = &mut bridge.partitions[body.partition].world.bodies;
        if let Some(rb) = super::rapier_part(move || bodies.get_mut(body.handle)) {
            rb.reset_forces(false);
            rb.reset_torques(false);
            rb.add_force(wrench.total.force.as_vec3(), false);
            rb.add_torque(wrench.total.torque.as_vec3(), false);
        }
    }
}

/// Step: rapier advances every partition's world by one timestep (the partitions in parallel),
/// the implicit added mass corrects it; the clock counts it.
pub(crate) fn step_physics(
    mut bridge: ResMut<PhysicsBridge>,
    mut clock: ResMut<SimClock>,
    water: Res<Water>,
    deployables: Query<&Deployable>,
) {
    let (dt, current) = (clock.dt, water.current);
    for partition in &mut bridge.partitions {
        partition.added_mass.set_deployment(&|e| deployables.get(e).ok().map(|d| (d.factor, d.next)));
    }
    bridge.each_partition(|partition| {
        let Partition { world, added_mass, .. } = partition;
        added_mass.prepare(world, dt, current);
        super::rapier_part(|| world.step());
        added_mass.correct(world, dt);
        partition.read_states();
    });
    clock.step += 1;
}

/// Sync: the added-mass wrench the implicit correction applied is recorded on each link.
pub(crate) fn record_added_mass(bridge: Res<PhysicsBridge>, mut wrenches: Query<&mut LinkWrench>) {
    let applied = bridge.partitions.iter().flat_map(|p| p.added_mass.applied());
    for &(entity, force, torque) in applied {
        if let Ok(mut wrench) = wrenches.get_mut(entity) {
            wrench.add(crate::forces::ForceModelId::ADDED_MASS, nekton_hydro::Wrench::new(force, torque));
        }
    }
}

/// Sync: link poses and velocities come back from rapier (read by each partition on its own
/// thread at the end of its step, [`Partition::read_states`]); accelerations are the finite
/// difference of velocities over the step. A multibody link's velocity is `J qd`, its body
/// Jacobian (at the end-of-step pose) times the multibody's generalized velocity: rapier leaves
/// the link bodies' own velocities at their start-of-step values after its last substep.
pub(crate) fn write_back_link_states(
    bridge: Res<PhysicsBridge>,
    clock: Res<SimClock>,
    mut links: Query<(&LinkBody, &mut LinkState)>,
) {
    let inv_dt = (1.0 / clock.dt) as f32;
    for (body, mut state) in &mut links {
        let Some(read) = bridge.partitions[body.partition].states.get(body.slot) else { continue };
        let (v, w) = (read.linear_velocity, read.angular_velocity);
        state.linear_acceleration = (v - state.linear_velocity) * inv_dt;
        state.angular_acceleration = (w - state.angular_velocity) * inv_dt;
        state.position = read.position;
        state.rotation = read.rotation;
        state.linear_velocity = v;
        state.angular_velocity = w;
    }
}

/// Sync, last: a link whose state is not finite, whose body rapier disabled (quarantine), or whose
/// speed passed the bound, stops the run. rapier caps speeds, so a blow-up rarely shows as NaN.
pub(crate) fn detect_divergence(
    bridge: Res<PhysicsBridge>,
    clock: Res<SimClock>,
    mut report: ResMut<DivergenceReport>,
    links: Query<(&Link, &LinkBody, &LinkState)>,
    robots: Query<&Robot>,
) {
    if report.0.is_some() {
        return;
    }
    if let Some(entity) = bridge.partitions.iter().find_map(|p| p.added_mass.singular())
        && let Ok((link, _, _)) = links.get(entity)
    {
        let robot = robots.get(link.robot).map(|r| r.name.clone()).unwrap_or_default();
        report.0 = Some(Divergence {
            robot,
            link: link.name.clone(),
            step: clock.step,
            time: clock.time(),
            reason: DivergenceReason::SingularAddedMass,
        });
        return;
    }
    for (link, body, state) in &links {
        let partition = &bridge.partitions[body.partition];
        let enabled = partition.states.get(body.slot).is_some_and(|s| s.enabled);
        let finite = state.position.is_finite()
            && state.rotation.is_finite()
            && state.linear_velocity.is_finite()
            && state.angular_velocity.is_finite();
        let reason = if !finite {
            Some(DivergenceReason::NonFinite)
        } else if !enabled || partition.world.quarantine().bodies().contains(&body.handle) {
            Some(DivergenceReason::Disabled)
        } else if state.linear_velocity.length() > bridge.max_speed {
            Some(DivergenceReason::Speed {
                speed: state.linear_velocity.length() as f64,
                bound: bridge.max_speed as f64,
            })
        } else if state.angular_velocity.length() > bridge.max_angular_speed {
            Some(DivergenceReason::AngularSpeed {
                speed: state.angular_velocity.length() as f64,
                bound: bridge.max_angular_speed as f64,
            })
        } else {
            None
        };
        if let Some(reason) = reason {
            let robot = robots.get(link.robot).map(|r| r.name.clone()).unwrap_or_default();
            report.0 =
                Some(Divergence { robot, link: link.name.clone(), step: clock.step, time: clock.time(), reason });
            return;
        }
    }
}

/// Step, before rapier's: every prescribed link's pose at the end of the step, as rapier's next
/// kinematic pose.
pub(crate) fn drive_prescribed(
    mut bridge: ResMut<PhysicsBridge>,
    clock: Res<SimClock>,
    robots: Query<&crate::prescribed::PrescribedMotion>,
    links: Query<(&Link, &crate::prescribed::PrescribedLink, &LinkBody)>,
) {
    let t = clock.time() + clock.dt;
    for (link, prescribed, body) in &links {
        let Ok(motion) = robots.get(link.robot) else { continue };
        let state = motion.state(prescribed.xi, t);
        let bodies = &mut bridge.partitions[body.partition].world.bodies;
        if let Some(rb) = super::rapier_part(move || bodies.get_mut(body.handle)) {
            rb.set_next_kinematic_position(rapier3d::prelude::Pose::from_parts(
                state.position.as_vec3(),
                state.rotation.as_quat().normalize(),
            ));
        }
    }
}

/// What a robot touched: the number of steps it was in contact with the floor, a wall and another
/// robot, and the deepest penetration into another robot seen, m. On the robot's entity.
#[derive(bevy_ecs::prelude::Component, Clone, Copy, Debug, Default, PartialEq)]
pub struct RobotContacts {
    /// Steps in contact with the floor.
    pub floor: u64,
    /// Steps in contact with a wall.
    pub wall: u64,
    /// Steps in contact with another robot.
    pub robot: u64,
    /// Deepest penetration into another robot, m (0: none).
    pub deepest_robot_penetration: f64,
}

/// Sync: every active contact pair is logged on the robots it involves.
pub(crate) fn log_contacts(bridge: Res<PhysicsBridge>, links: Query<&Link>, mut robots: Query<&mut RobotContacts>) {
    use super::colliders::{FLOOR, WALL};
    use bevy_ecs::prelude::Entity;
    let robot_of = |data: u128| -> Option<Entity> {
        if data == FLOOR || data == WALL {
            return None;
        }
        Entity::try_from_bits(data as u64).and_then(|e| links.get(e).ok()).map(|l| l.robot)
    };
    let mut touched: Vec<(Entity, u8, f64)> = Vec::new();
    let pairs = bridge.partitions.iter().flat_map(|p| p.world.contact_pairs().map(move |pair| (&p.world, pair)));
    for (world, pair) in pairs {
        if !pair.has_any_active_contact() {
            continue;
        }
        let (Some(c1), Some(c2)) = (world.colliders.get(pair.collider1), world.colliders.get(pair.collider2)) else {
            continue;
        };
        let (d1, d2) = (c1.user_data, c2.user_data);
        let depth = pair.find_deepest_contact().map_or(0.0, |(_, c)| (-c.dist).max(0.0) as f64);
        for (mine, other) in [(d1, d2), (d2, d1)] {
            let Some(robot) = robot_of(mine) else { continue };
            let kind = match other {
                FLOOR => 0,
                WALL => 1,
                _ if robot_of(other).is_some_and(|o| o != robot) => 2,
                _ => continue,
            };
            touched.push((robot, kind, depth));
        }
    }
    touched.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.cmp(&b.1)));
    touched.dedup_by(|a, b| {
        let same = a.0 == b.0 && a.1 == b.1;
        if same {
            b.2 = b.2.max(a.2);
        }
        same
    });
    for (robot, kind, depth) in touched {
        if let Ok(mut c) = robots.get_mut(robot) {
            match kind {
                0 => c.floor += 1,
                1 => c.wall += 1,
                _ => {
                    c.robot += 1;
                    c.deepest_robot_penetration = c.deepest_robot_penetration.max(depth);
                }
            }
        }
    }
}
