//! The anisotropic added mass, treated implicitly in joint space (`PHYSICS.md` section 2).
//!
//! rapier holds one scalar mass per body, so each link's mass properties carry only the isotropic
//! part `m_iso` of its added mass (and the diagonal added inertia). The rest,
//! `dM_i = M11_i - m_iso,i I`, must make the multibody obey `(M + A) qdd = f` with
//! `A = sum_i J_i^T diag(R_i dM_i R_i^T, 0) J_i` (`J_i` the body Jacobian of link `i` at its centre
//! of mass, `R_i` its orientation). rapier's step solves `M qdd_0 = f` without it. Since both use
//! the same `f`, the implicit answer is `qdd = (M + A)^-1 M qdd_0`, so after rapier's step the
//! bridge corrects the generalized velocity by
//! `dqd = -dt (M + A)^-1 A qdd_0`, `qdd_0 = (qd_1 - qd_0) / dt`,
//! shifts the positions by `dt dqd` (rapier integrates positions with the end-of-step velocity),
//! and records `F_A,i = -R_i dM_i R_i^T a_i`, `a_i = J_i qdd`, as the link's added-mass force.
//! `M = sum_i J_i^T diag(m_i I, I_i) J_i` is built from the same Jacobians and the masses rapier
//! holds; rapier's own matrix also carries dt-scaled gyroscopic and damping terms, so the scheme
//! agrees with the exact implicit solve to O(dt). Every contribution to `f` (servo torques,
//! drag, contacts) is covered, because the correction acts on the acceleration rapier produced.
//! A free body (a single-link robot) is the case `J = I`.
//!
//! The velocity terms of `dM` (including the Munk moment) stay explicit, in the Hydro set.

use bevy_ecs::prelude::Entity;
use glam::{DVec3, Vec3};
use rapier3d::na::{DMatrix, DVector, Matrix6xX};
use rapier3d::prelude::{PhysicsWorld, RigidBodyHandle};
use std::collections::HashMap;

/// One robot whose links carry an anisotropic rest.
#[derive(Debug)]
struct Group {
    /// The robot's root body (its multibody is found through it).
    root: RigidBodyHandle,
    /// Generalized velocity before the step (multibody), or `(v, omega)` of a free body.
    before: DVector<f32>,
    /// The last step's implicit generalized acceleration, the prediction for this step.
    predicted: DVector<f64>,
}

/// The links whose added mass has an anisotropic rest, and the robots they belong to.
#[derive(Debug, Default)]
pub(crate) struct ImplicitAddedMass {
    rests: HashMap<RigidBodyHandle, (Entity, DVec3)>,
    groups: Vec<Group>,
    /// Added-mass force recorded on each link this step, world frame, N.
    pub(crate) applied: Vec<(Entity, DVec3)>,
}

fn spatial_mass(
    mass: f64,
    inertia_world: rapier3d::na::Matrix3<f64>,
    rest_world: rapier3d::na::Matrix3<f64>,
) -> (rapier3d::na::Matrix6<f64>, rapier3d::na::Matrix6<f64>) {
    let mut m = rapier3d::na::Matrix6::<f64>::zeros();
    let mut a = rapier3d::na::Matrix6::<f64>::zeros();
    for i in 0..3 {
        m[(i, i)] = mass;
    }
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&inertia_world);
    a.fixed_view_mut::<3, 3>(0, 0).copy_from(&rest_world);
    (m, a)
}

fn rotated_diagonal(rotation: glam::DQuat, diagonal: DVec3) -> rapier3d::na::Matrix3<f64> {
    let r = glam::DMat3::from_quat(rotation);
    let m = r * glam::DMat3::from_diagonal(diagonal) * r.transpose();
    rapier3d::na::Matrix3::from_column_slice(&m.to_cols_array())
}

impl ImplicitAddedMass {
    /// Registers a robot: its root body and the links with an anisotropic rest (body frame).
    pub(crate) fn register(
        &mut self,
        root: RigidBodyHandle,
        links: impl IntoIterator<Item = (RigidBodyHandle, Entity, DVec3)>,
    ) {
        let mut any = false;
        for (handle, entity, rest) in links {
            if rest != DVec3::ZERO {
                self.rests.insert(handle, (entity, rest));
                any = true;
            }
        }
        if any {
            self.groups.push(Group { root, before: DVector::zeros(0), predicted: DVector::zeros(0) });
        }
    }

    /// Before rapier's step: saves every group's velocity and applies the predicted added-mass
    /// force to each link (on top of the wrench totals already pushed).
    pub(crate) fn prepare(&mut self, world: &mut PhysicsWorld) {
        let PhysicsWorld { bodies, multibody_joints, .. } = world;
        for group in &mut self.groups {
            match multibody_joints.rigid_body_link(group.root) {
                Some(link) => {
                    let Some(mb) = multibody_joints.get_multibody(link.multibody) else { continue };
                    group.before = mb.generalized_velocity().into_owned();
                    if group.predicted.len() != mb.ndofs() {
                        group.predicted = DVector::zeros(mb.ndofs());
                    }
                    for id in 0..mb.num_links() {
                        let handle = mb.link(id).expect("link ids are dense").rigid_body_handle();
                        let Some(&(_, rest)) = self.rests.get(&handle) else { continue };
                        let a = mb.body_jacobian(id).map(|x| x as f64) * &group.predicted;
                        let rb = &mut bodies[handle];
                        let rotation = rb.rotation().as_dquat();
                        let force = -(rotation * (rest * (rotation.conjugate() * DVec3::new(a[0], a[1], a[2]))));
                        rb.add_force(force.as_vec3(), false);
                    }
                }
                None => {
                    let Some(&(_, rest)) = self.rests.get(&group.root) else { continue };
                    let rb = &mut bodies[group.root];
                    let (v, w) = (rb.linvel(), rb.angvel());
                    group.before = DVector::from_column_slice(&[v.x, v.y, v.z, w.x, w.y, w.z]);
                    if group.predicted.len() != 3 {
                        group.predicted = DVector::zeros(3);
                    }
                    let rotation = rb.rotation().as_dquat();
                    let a = DVec3::new(group.predicted[0], group.predicted[1], group.predicted[2]);
                    rb.add_force((-(rotation * (rest * (rotation.conjugate() * a)))).as_vec3(), false);
                }
            }
        }
    }

    /// Corrects every group's velocity and position after rapier's step.
    pub(crate) fn correct(&mut self, world: &mut PhysicsWorld, dt: f64) {
        self.applied.clear();
        for g in 0..self.groups.len() {
            match world.multibody_joints.rigid_body_link(self.groups[g].root).copied() {
                Some(link) => self.correct_multibody(world, g, link.multibody, dt),
                None => self.correct_free_body(world, g, dt),
            }
        }
    }

    fn correct_free_body(&mut self, world: &mut PhysicsWorld, g: usize, dt: f64) {
        let group = &mut self.groups[g];
        let Some(&(entity, rest)) = self.rests.get(&group.root) else { return };
        let rb = &mut world.bodies[group.root];
        let mass = rb.mass() as f64;
        let rotation = rb.rotation().as_dquat();
        let v0 = DVec3::new(group.before[0] as f64, group.before[1] as f64, group.before[2] as f64);
        let v1 = rb.linvel().as_dvec3();
        let predicted = DVec3::new(group.predicted[0], group.predicted[1], group.predicted[2]);
        // In the body frame, where R dM R^T is diagonal:
        // a = a_0 + (m I + dM)^-1 dM (a_p - a_0).
        let a0 = rotation.conjugate() * ((v1 - v0) / dt);
        let ap = rotation.conjugate() * predicted;
        let a_body = a0 + rest * (ap - a0) / (DVec3::splat(mass) + rest);
        let a = rotation * a_body;
        let dv = (v0 + a * dt) - v1;
        rb.set_linvel((v1 + dv).as_vec3(), false);
        let position = rb.translation().as_dvec3() + dv * dt;
        rb.set_translation(position.as_vec3(), false);
        group.predicted = DVector::from_column_slice(&[a.x, a.y, a.z]);
        self.applied.push((entity, -(rotation * (rest * a_body))));
    }

    fn correct_multibody(
        &mut self,
        world: &mut PhysicsWorld,
        g: usize,
        index: rapier3d::prelude::MultibodyIndex,
        dt: f64,
    ) {
        let PhysicsWorld { bodies, multibody_joints, .. } = world;
        let Some(mb) = multibody_joints.get_multibody_mut(index) else { return };
        let n = mb.ndofs();
        if n == 0 || self.groups[g].before.len() != n {
            return;
        }
        let mut mass = DMatrix::<f64>::zeros(n, n);
        let mut added = DMatrix::<f64>::zeros(n, n);
        let mut jacobians: Vec<(Entity, Matrix6xX<f64>, rapier3d::na::Matrix3<f64>)> = Vec::new();
        for id in 0..mb.num_links() {
            let handle = mb.link(id).expect("link ids are dense").rigid_body_handle();
            let rb = &bodies[handle];
            let j: Matrix6xX<f64> = mb.body_jacobian(id).map(|x| x as f64);
            if j.ncols() != n {
                return;
            }
            let props = rb.mass_properties().local_mprops;
            let inertia_rotation = (rb.rotation() * props.principal_inertia_local_frame).as_dquat();
            let inertia_world = rotated_diagonal(inertia_rotation, props.principal_inertia().as_dvec3());
            let rest_world = match self.rests.get(&handle) {
                Some(&(entity, rest)) => {
                    let r = rotated_diagonal(rb.rotation().as_dquat(), rest);
                    jacobians.push((entity, j.clone(), r));
                    r
                }
                None => rapier3d::na::Matrix3::zeros(),
            };
            let (m6, a6) = spatial_mass(props.mass() as f64, inertia_world, rest_world);
            mass += j.transpose() * m6 * &j;
            added += j.transpose() * a6 * &j;
        }
        // rapier's matrix also holds the implicit joint damping and springs (the servos):
        // dt D + dt^2 K on their diagonal entries.
        for i in 0..n {
            mass[(i, i)] += dt * mb.damping()[i] as f64;
        }
        for id in 0..mb.num_links() {
            let link = mb.link(id).expect("link ids are dense");
            if link.joint().ndofs() == 1 {
                let (stiffness, _) = link.joint().spring(3);
                mass[(link.assembly_id(), link.assembly_id())] += dt * dt * stiffness as f64;
            }
        }
        let qd1: DVector<f64> = mb.generalized_velocity().map(|x| x as f64);
        let qd0: DVector<f64> = self.groups[g].before.map(|x| x as f64);
        let qdd0 = (&qd1 - &qd0) / dt;
        let residual = &self.groups[g].predicted - &qdd0;
        let Some(cholesky) = (mass + &added).cholesky() else { return };
        let qdd = &qdd0 + cholesky.solve(&(&added * residual));
        let correction = (&qdd - &qdd0) * dt;
        {
            let mut velocity = mb.generalized_velocity_mut();
            for i in 0..n {
                velocity[i] += correction[i] as f32;
            }
        }
        let displacement: Vec<f32> = correction.iter().map(|c| (c * dt) as f32).collect();
        mb.apply_displacements(&displacement);
        mb.forward_kinematics(bodies, false);
        mb.update_rigid_bodies(bodies, true);
        // Link velocities from the corrected generalized velocity (rapier would write them at its
        // next step; the Sync set reads them now).
        let qd: DVector<f64> = mb.generalized_velocity().map(|x| x as f64);
        for id in 0..mb.num_links() {
            let handle = mb.link(id).expect("link ids are dense").rigid_body_handle();
            let j: Matrix6xX<f64> = mb.body_jacobian(id).map(|x| x as f64);
            let v = &j * &qd;
            if let Some(rb) = bodies.get_mut(handle)
                && rb.is_dynamic()
            {
                rb.set_linvel(Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32), false);
                rb.set_angvel(Vec3::new(v[3] as f32, v[4] as f32, v[5] as f32), false);
            }
        }
        self.groups[g].predicted = qdd.clone();
        for (entity, j, rest_world) in jacobians {
            let a = &j * &qdd;
            let a = rapier3d::na::Vector3::new(a[0], a[1], a[2]);
            let f = -(rest_world * a);
            self.applied.push((entity, DVec3::new(f[0], f[1], f[2])));
        }
    }
}
