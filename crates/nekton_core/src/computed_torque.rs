//! Computed-torque control (`docs/physics.md` section 7.13): each servo's feed-forward torque is
//! the robot's inverse dynamics, `M(q) qdd* + C(q, qd) qd + g(q)` with the fluid's part, from the
//! measured state, and the servo's own PD corrects what is left.
//!
//! The model is the one the engine integrates: each link's inertia is its own plus its whole
//! added-mass matrix; its velocity products are the gyroscopic `omega x I omega` of the inertia
//! rapier holds (own and diagonal added) and the rotation of the anisotropic rest's fluid impulse
//! (the part of `-dP/dt` the bridge's implicit correction applies that is not `A qdd`); the applied
//! forces are its weight now and every other force model's wrench of the previous step (buoyancy,
//! drag, fins, Munk moments, loads: the step's own are not known yet), the servos' own torques
//! left out. The commanded acceleration of a joint is its target rate's change over the step,
//! `qdd* = (qd*(t + dt) - qd*(t)) / dt`, the acceleration that lands the joint on the gait's rate at
//! the end of the step (0 at the first step). Contacts are not in the model.
//!
//! The robot's unactuated degrees of freedom take no force and are solved for: a free robot's six,
//! a planar mount's three, spherical joints and joints without a servo. A robot on a towing
//! carriage is taken as held on its path (the carriage keeps its speed constant).

use crate::components::{Joint, JointKind, JointServo, JointTarget, Link, LinkState};
use crate::forces::models::body_velocity;
use crate::forces::{AddedMass, ForceModelId, LinkWrench};
use crate::water::{SimClock, Water};
use bevy_ecs::prelude::{Component, Entity, Query, Res};
use glam::{DMat3, DVec3};
use nekton_gait::{Dof, DofMotion, InverseDynamics, SpatialInertia, TreeLink};
use nekton_hydro::AddedMassMatrices;

/// How a computed-torque robot's root moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RootMotion {
    /// Free: six unactuated degrees of freedom.
    Free,
    /// Held by the world (a fixed mount, or a towing carriage at constant speed).
    Held,
    /// On its mount's joint (a hinge, a planar mount).
    Jointed,
}

/// A robot under computed-torque control: on the robot's entity, with the inverse dynamics'
/// buffers and each servo's last target rate.
#[derive(Component, Clone, Debug)]
pub struct ComputedTorque {
    /// The links from the root out (each after its parent), with their parent's place in it.
    order: Vec<(Entity, Option<usize>)>,
    /// How the root moves.
    root: RootMotion,
    /// The tree as measured this step.
    tree: Vec<TreeLink>,
    /// Each link's servo's target rate at the end of the last step (`None` before the first step,
    /// or for a link without a servo).
    previous_rates: Vec<Option<f64>>,
    /// The servoed joints' commanded accelerations, from the root out.
    commanded: Vec<f64>,
    /// Their feed-forward torques, in the same order.
    torques: Vec<f64>,
    /// The inverse dynamics' buffers.
    solver: InverseDynamics,
}

impl ComputedTorque {
    /// For a robot whose links are `links` (link 0 the root, moving as `root` says) joined by
    /// `joints` (parent, child indices into `links`).
    #[must_use]
    pub fn new(links: &[Entity], joints: &[(usize, usize)], root: RootMotion) -> Self {
        let mut order: Vec<(usize, Option<usize>)> = vec![(0, None)];
        let mut k = 0;
        while k < order.len() {
            let here = order[k].0;
            for &(parent, child) in joints {
                if parent == here && !order.iter().any(|(link, _)| *link == child) {
                    order.push((child, Some(k)));
                }
            }
            k += 1;
        }
        let order: Vec<(Entity, Option<usize>)> =
            order.into_iter().map(|(link, parent)| (links[link], parent)).collect();
        Self {
            tree: Vec::with_capacity(order.len()),
            previous_rates: vec![None; order.len()],
            order,
            root,
            commanded: Vec::new(),
            torques: Vec::new(),
            solver: InverseDynamics::default(),
        }
    }
}

/// The inertia, velocity-product wrench and applied wrench of a link as the engine moves it.
fn link_dynamics(
    link: &Link,
    state: &LinkState,
    added: &AddedMassMatrices,
    wrench: &LinkWrench,
    water: &Water,
) -> (SpatialInertia, (DVec3, DVec3), (DVec3, DVec3)) {
    let r = DMat3::from_quat(state.rotation_f64());
    let world = |body: DMat3| r * body * r.transpose();
    let rotational = world(DMat3::from_diagonal(link.inertia + added.rotational));
    let inertia = SpatialInertia {
        linear: world(DMat3::from_diagonal(DVec3::splat(link.mass) + added.translational)),
        coupling: world(added.coupling),
        angular: rotational,
    };
    let omega = state.angular_velocity.as_dvec3();
    let v = body_velocity(state, water);
    let rest = added.rest();
    let (impulse, angular_impulse) = rest.impulse(v.linear, v.angular);
    let (turned, turned_angular) = rest.impulse(v.angular.cross(v.linear), DVec3::ZERO);
    let bias_force = r * (v.angular.cross(impulse) - turned);
    let bias_torque = omega.cross(rotational * omega) + r * (v.angular.cross(angular_impulse) - turned_angular);
    let previous = wrench.total - wrench.of(ForceModelId::ACTUATOR) - wrench.of(ForceModelId::WEIGHT);
    let weight = DVec3::new(0.0, 0.0, -link.mass * water.gravity);
    (inertia, (bias_force, bias_torque), (previous.force + weight, previous.torque))
}

/// A link's degrees of freedom, world axes, into `dofs`: its joint's (a revolute's one, actuated
/// with a servo; a spherical's three; a planar mount's three), or for the root without a joint six
/// if it is free (none if the world holds it).
fn joint_dofs(
    joint: Option<&Joint>,
    servo: Option<&JointServo>,
    parent_rotation: glam::DQuat,
    root: Option<RootMotion>,
    dofs: &mut Vec<Dof>,
) {
    dofs.clear();
    let free = |motion| Dof { motion, actuated: false, armature: 0.0 };
    let axes = [DVec3::X, DVec3::Y, DVec3::Z];
    match joint.map(|j| j.kind) {
        _ if root == Some(RootMotion::Held) => {}
        None if root == Some(RootMotion::Free) => {
            dofs.extend(axes.map(|e| free(DofMotion::Translation(e))));
            dofs.extend(axes.map(|e| free(DofMotion::Rotation(e))));
        }
        None => {}
        Some(JointKind::Revolute { axis }) => dofs.push(Dof {
            motion: DofMotion::Rotation(parent_rotation * axis),
            actuated: servo.is_some(),
            armature: servo.map_or(0.0, |s| s.0.rotor_inertia),
        }),
        Some(JointKind::Spherical) => dofs.extend(axes.map(|e| free(DofMotion::Rotation(parent_rotation * e)))),
        Some(JointKind::Planar) => {
            dofs.extend([DVec3::X, DVec3::Y].map(|e| free(DofMotion::Translation(parent_rotation * e))));
            dofs.push(free(DofMotion::Rotation(parent_rotation * DVec3::Z)));
        }
        Some(JointKind::Fixed | JointKind::TwoAxis { .. }) => {}
    }
}

/// The parts of a link the controller reads.
type LinkParts<'a> =
    (&'a Link, &'a LinkState, Option<&'a AddedMass>, &'a LinkWrench, Option<&'a Joint>, Option<&'a JointServo>);

/// Control, after the gaits: every computed-torque robot's servos get the inverse dynamics'
/// torque as their feed-forward for this step.
pub fn compute_feed_forward(
    clock: Res<SimClock>,
    water: Res<Water>,
    mut robots: Query<&mut ComputedTorque>,
    links: Query<LinkParts<'_>>,
    mut targets: Query<&mut JointTarget>,
) {
    let dt = clock.dt;
    'robots: for mut control in &mut robots {
        let control = &mut *control;
        control.tree.resize_with(control.order.len(), || TreeLink {
            parent: None,
            centre: DVec3::ZERO,
            angular_velocity: DVec3::ZERO,
            inertia: SpatialInertia::default(),
            bias_force: DVec3::ZERO,
            bias_torque: DVec3::ZERO,
            applied_force: DVec3::ZERO,
            applied_torque: DVec3::ZERO,
            anchor: DVec3::ZERO,
            dofs: Vec::new(),
        });
        control.commanded.clear();
        for (k, &(entity, parent)) in control.order.iter().enumerate() {
            let Ok((link, state, added, wrench, joint, servo)) = links.get(entity) else { continue 'robots };
            let added = added.map_or(AddedMassMatrices::ZERO, |a| a.matrices);
            let (inertia, bias, applied) = link_dynamics(link, state, &added, wrench, &water);
            let parent_rotation = match (joint.and_then(|j| j.parent), joint) {
                (Some(p), _) => links.get(p).map_or(glam::DQuat::IDENTITY, |parts| parts.1.rotation_f64()),
                (None, Some(j)) => j.world_frame,
                (None, None) => glam::DQuat::IDENTITY,
            };
            let node = &mut control.tree[k];
            let root = parent.is_none().then_some(control.root);
            joint_dofs(joint, servo, parent_rotation, root, &mut node.dofs);
            node.parent = parent;
            node.centre = state.position_f64();
            node.angular_velocity = state.angular_velocity.as_dvec3();
            node.inertia = inertia;
            (node.bias_force, node.bias_torque) = bias;
            (node.applied_force, node.applied_torque) = applied;
            node.anchor = match joint {
                Some(j) => node.centre + state.rotation_f64() * j.child_anchor,
                None => node.centre,
            };
            if node.dofs.iter().any(|d| d.actuated) {
                let rate = targets.get(entity).map_or(0.0, |t| t.rate);
                let previous = control.previous_rates[k].replace(rate);
                control.commanded.push(previous.map_or(0.0, |p| (rate - p) / dt));
            }
        }
        // A tree built from a validated spec always solves (positive masses); if it did not, the
        // servos would keep their PD alone.
        let solved = control.solver.torques(&control.tree, &control.commanded, &mut control.torques).is_ok();
        let mut torques = control.torques.iter();
        for (k, &(entity, _)) in control.order.iter().enumerate() {
            if control.tree[k].dofs.iter().any(|d| d.actuated)
                && let Ok(mut target) = targets.get_mut(entity)
            {
                target.torque = if solved { torques.next().copied().unwrap_or(0.0) } else { 0.0 };
            }
        }
    }
}
