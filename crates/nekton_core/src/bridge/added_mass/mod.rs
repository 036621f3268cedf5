//! The anisotropic added mass, implicit in joint space and in impulse form (`docs/physics.md`
//! section 2.8).
//!
//! rapier holds one scalar mass per body, so each link's mass properties carry only the isotropic
//! part `m_iso` of its added mass and the diagonal added inertia, which rapier then treats exactly,
//! Coriolis terms included. The rest, `dM_i = M11_i - m_iso,i I` (a body-frame diagonal), carries
//! a fluid impulse `p_i = A_i v_i`, `A_i = R_i dM_i R_i^T`, `v_i` the velocity of the link's centre
//! of mass; Kirchhoff's force of the fluid on the link is `F_i = -dp_i/dt` and his moment
//! `-v_i x p_i` (the Munk moment, explicit in the Hydro set). The force is taken as the impulse's
//! change over the step,
//!
//! ```text
//! F_i = -(A_i+ v_i+ - p_i) / dt,      p_i = A_i v_i at the start of the step,
//! ```
//!
//! with `A_i+` at the end-of-step orientation and `v_i+ = J_i+ qd+` the end-of-step velocity,
//! which makes it implicit. In joint space, with `M~ = M + dt D + dt^2 K` rapier's matrix (the
//! links' masses and inertias through their Jacobians, and the servos' implicit damping and
//! stiffness), rapier's step gives `qd0` from `M~ (qd0 - qd) = dt (f + g)`, `g = sum_i J_i^T F~_i`
//! the generalized force of the forces `F~_i` applied before the step (the last step's, a
//! prediction). The wanted step is `M~ (qd+ - qd) = dt f + sum_i J_i^T (p_i - A_i+ J_i qd+)`, so
//!
//! ```text
//! (M~ + A) (qd+ - qd0) = b - A qd0 - dt g,    A = sum_i J_i^T A_i+ J_i,  b = sum_i J_i^T p_i,
//! ```
//!
//! with `M~`, `b`, `g` and the left Jacobian of `A` at the start-of-step pose (as rapier's step maps
//! every force) and the right one at the end (the end-of-step velocity); `A` is not symmetric, so
//! the solve is an LU decomposition. The correction is kept out of the robot's active contacts
//! (their normal speeds unchanged, [`project_out_of_contacts`]). Every other force (servos, drag, contacts) is in
//! `qd0`; the prediction cancels out of `qd+` and only keeps rapier's own position update close
//! (for a multibody the positions are not shifted: with the prediction the change is a residual).
//! A free body (a single-link robot) is stepped whole instead, Munk moment included, by the
//! implicit midpoint rule on Kirchhoff's equations, which keeps its energy and impulses
//! ([`free_body`], section 2.10).
//!
//! A link whose added mass has a force-moment coupling `M12` (a tapered link's strips,
//! `nekton_hydro::reactive::lateral_strip_added_mass`) carries the whole impulse of its rest,
//! `(P, L) = A6 (v, omega)` with `A6 = [[R dM R^T, R M12 R^T], [R M12^T R^T, 0]]`, through the
//! six rows of its Jacobian: the force `-dP/dt` and the torque `-dL/dt` are both implicit, and
//! Kirchhoff's `-v x P` stays explicit with the Munk moment. Velocities are relative to the
//! water's current.
//!
//! Why the impulse form: the force then needs no acceleration, so there is no velocity-product
//! term `Jdot qd` to get wrong on a child link; the robot's linear impulse plus the fluid's is
//! conserved by construction in ideal fluid (a force is the impulse it removes); and the explicit
//! velocity terms of the earlier acceleration form (`-omega x (dM v) + dM (omega x v)`), whose
//! explicit Euler step made a free body in ideal fluid gain energy at first order in dt, are part
//! of the impulse's change. The scheme agrees with the exact implicit solve to O(dt): rapier's own
//! matrix also carries a dt-scaled Coriolis term and its Jacobians are the start-of-step ones.

mod contacts;
mod free_body;
mod limits;
mod lu;
mod mass_matrix;
mod seam;

use seam::AddedMassLink;
pub(crate) use seam::JointSpaceAddedMass;

use super::rapier_part;
use bevy_ecs::prelude::Entity;
use contacts::{ContactPoint, contact_points, project_out_of_contacts};
use free_body::FreeStart;
use glam::{DMat3, DQuat, DVec3};
use mass_matrix::{JacobianColumn, assemble_mass, reach};
use nekton_hydro::AddedMassMatrices;
use rapier3d::na::{DMatrix, DVector, Matrix6, Matrix6xX, Vector6};
use rapier3d::prelude::{MultibodyIndex, PhysicsWorld, RigidBodyHandle};

/// A link whose added mass has a part rapier's mass properties cannot carry.
#[derive(Debug)]
struct RestedLink {
    handle: RigidBodyHandle,
    entity: Entity,
    /// The rest: `dM` (body-frame diagonal, kg) and `M12` (body frame, kg m); no `M22`.
    rest: AddedMassMatrices,
    /// What a deploying fin adds to the rest at deployment factor 1 (the deployed added mass less
    /// the retracted one, `M22` included; zero for a link that does not deploy).
    change: AddedMassMatrices,
    /// The deployment factor at the start and at the end of the step.
    factors: (f64, f64),
    /// Whether the link deploys (its `change` is not zero), decided once at registration.
    deploys: bool,
    /// The rows of the link's velocity the rest involves: 3 (linear) without a coupling or a
    /// deploying fin, 6 with.
    rows: usize,
    /// The rest's fluid impulse at the start of the step, world frame: `(P, L)`, N s and N m s.
    impulse: Vector6<f64>,
    /// The wrench applied with rapier's step (the last step's), world frame: force N, torque N m.
    predicted: Vector6<f64>,
    /// Its Jacobian at the start of the step, one column per degree of freedom, rows past `rows`
    /// zero (a multibody's link).
    start_columns: Vec<[f64; 6]>,
    /// A free body's state at the start of the step.
    start: FreeStart,
}

impl RestedLink {
    /// `[[R dM R^T, R M12 R^T], [R M12^T R^T, R dM22 R^T]]`, world frame, at this orientation
    /// and deployment factor `f`: the rest plus `f` times the deploying fin's change.
    fn matrix(&self, rotation: DQuat, f: f64) -> Matrix6<f64> {
        let blend = self.blend(f);
        let r = DMat3::from_quat(rotation);
        let a = r * DMat3::from_diagonal(blend.translational) * r.transpose();
        let c = r * blend.coupling * r.transpose();
        let i = r * DMat3::from_diagonal(blend.rotational) * r.transpose();
        let mut m = Matrix6::zeros();
        for col in 0..3 {
            for row in 0..3 {
                m[(row, col)] = a.col(col)[row];
                m[(row, col + 3)] = c.col(col)[row];
                m[(col + 3, row)] = c.col(col)[row];
                m[(row + 3, col + 3)] = i.col(col)[row];
            }
        }
        m
    }

    /// The rest plus `f` times the deploying fin's change.
    fn blend(&self, f: f64) -> AddedMassMatrices {
        if f == 0.0 { self.rest } else { self.rest.plus(&self.change.scaled(f)) }
    }

    /// The wrench `-(A+ (xi+ - u) - p) / dt` of the impulse's change over the step.
    fn wrench(&self, a: &Matrix6<f64>, velocity: &Vector6<f64>, current: &Vector6<f64>, dt: f64) -> Vector6<f64> {
        -(a * (velocity - current) - self.impulse) / dt
    }
}

/// One robot whose links carry a rest.
#[derive(Debug)]
struct Group {
    /// The robot's root body (its multibody is found through it).
    root: RigidBodyHandle,
    links: Vec<RestedLink>,
    /// `g = sum_i J_i^T F~_i` of the predicted wrenches at the start-of-step pose (a multibody).
    predicted: DVector<f64>,
    /// rapier's matrix `M~` at the start-of-step pose (a multibody).
    mass: DMatrix<f64>,
}

/// The links whose added mass has a rest, by robot.
#[derive(Debug, Default)]
pub(crate) struct ImplicitAddedMass {
    groups: Vec<Group>,
    /// The water's current as a world-frame velocity `(u, 0)`: the impulse is that of the velocity
    /// relative to the water.
    current: Vector6<f64>,
    /// Added-mass force and torque recorded on each link this step, world frame, N and N m.
    applied: Vec<(Entity, DVec3, DVec3)>,
    /// The first link whose correction could not be solved (its matrix singular): the run stops
    /// on it as a divergence, since the step's added mass was not applied.
    singular: Option<Entity>,
    work: Workspace,
    /// A multibody's link bodies, found again at each correction (kept for its capacity).
    handles: Vec<RigidBodyHandle>,
    /// The active contacts of the bodies being corrected (kept for its capacity).
    contacts: Vec<ContactPoint>,
    /// A link's Jacobian columns while `M~` is assembled (kept for its capacity).
    columns: Vec<JacobianColumn>,
}

/// The first `rows` rows of a link's Jacobian times `qd`, as `(v, omega)`.
/// The Jacobian is read as its column-major slice (six entries a column), which spares a bounds
/// check per entry; the products and their order are those of `J qd`.
fn jacobian_velocity(j: &Matrix6xX<f32>, rows: usize, qd: impl Fn(usize) -> f64) -> Vector6<f64> {
    let entries = j.as_slice();
    Vector6::from_fn(|r, _| {
        if r < rows { entries.chunks_exact(6).enumerate().map(|(c, col)| f64::from(col[r]) * qd(c)).sum() } else { 0.0 }
    })
}

/// Column `c` of a link's Jacobian in f64, its first `rows` rows (the rest zero).
fn jacobian_column(j: &Matrix6xX<f32>, rows: usize, c: usize) -> [f64; 6] {
    let col = &j.as_slice()[6 * c..6 * c + 6];
    std::array::from_fn(|r| if r < rows { f64::from(col[r]) } else { 0.0 })
}

/// `sum_k x(k) y_k` over the first `R` entries, in index order and from `-0.0`, as
/// `Iterator::sum` adds (so the same bits), but always inlined: the iterator's fold was a call per
/// sum here.
#[inline(always)]
fn dot<const R: usize>(x: impl Fn(usize) -> f64, y: &[f64; 6]) -> f64 {
    let mut sum = -0.0;
    for (k, y) in y.iter().enumerate().take(R) {
        sum += x(k) * y;
    }
    sum
}

/// One link's terms of `A = sum J_m^T A+ J+` and `b = sum J_m^T (p + A+ u)`, over the first `R`
/// rows of its Jacobians (`end` at the end of the step, `mid` the midpoint) and the degrees of
/// freedom that move it (their length), into the column-major `added` and `impulse`.
fn add_link_terms<const R: usize>(
    a: &Matrix6<f64>,
    carried: &Vector6<f64>,
    end: &[[f64; 6]],
    mid: &[[f64; 6]],
    added: &mut DMatrix<f64>,
    impulse: &mut DVector<f64>,
) {
    let n = added.nrows();
    for (col, end_col) in end.iter().enumerate() {
        let ajc: [f64; R] = std::array::from_fn(|r| dot::<R>(|m| a[(r, m)], end_col));
        let column = &mut added.as_mut_slice()[col * n..col * n + mid.len()];
        for (entry, mid_row) in column.iter_mut().zip(mid) {
            *entry += dot::<R>(|r| ajc[r], mid_row);
        }
    }
    for (entry, mid_row) in impulse.iter_mut().zip(mid) {
        *entry += dot::<R>(|r| carried[r], mid_row);
    }
}

fn split(w: &Vector6<f64>) -> (DVec3, DVec3) {
    (DVec3::new(w[0], w[1], w[2]), DVec3::new(w[3], w[4], w[5]))
}

fn joined(linear: DVec3, angular: DVec3) -> Vector6<f64> {
    Vector6::new(linear.x, linear.y, linear.z, angular.x, angular.y, angular.z)
}

impl ImplicitAddedMass {
    /// Registers a robot: its root body and each link's added mass (only the part rapier's mass
    /// properties cannot carry, [`AddedMassMatrices::rest`], is kept) with what a deploying fin
    /// changes in it at full deployment. Returns the registered links' bodies and entities.
    fn register_links(&mut self, root: RigidBodyHandle, links: Vec<AddedMassLink>) -> Vec<(RigidBodyHandle, Entity)> {
        let links: Vec<RestedLink> = links
            .into_iter()
            .map(|(handle, entity, matrices, change)| (handle, entity, matrices.rest(), change))
            .filter(|(_, _, rest, change)| *rest != AddedMassMatrices::ZERO || *change != AddedMassMatrices::ZERO)
            .map(|(handle, entity, rest, change)| RestedLink {
                handle,
                entity,
                rest,
                change,
                factors: (0.0, 0.0),
                deploys: change != AddedMassMatrices::ZERO,
                rows: if rest.coupling == DMat3::ZERO && change == AddedMassMatrices::ZERO { 3 } else { 6 },
                impulse: Vector6::zeros(),
                predicted: Vector6::zeros(),
                start_columns: Vec::new(),
                start: FreeStart::default(),
            })
            .collect();
        let registered = links.iter().map(|l| (l.handle, l.entity)).collect();
        if !links.is_empty() {
            self.groups.push(Group { root, links, predicted: DVector::zeros(0), mass: DMatrix::zeros(0, 0) });
        }
        registered
    }

    /// The deployment factors of this step, at its start and end, for every link with a deploying
    /// fin.
    fn deployment(&mut self, factors: &dyn Fn(Entity) -> Option<(f64, f64)>) {
        for link in self.groups.iter_mut().flat_map(|g| g.links.iter_mut()) {
            if link.deploys
                && let Some(f) = factors(link.entity)
            {
                link.factors = f;
            }
        }
    }

    /// Before rapier's step: every rested link's fluid impulse at the start of the step, and the
    /// predicted wrench applied to it (on top of the wrench totals already pushed).
    fn prepare_step(&mut self, world: &mut PhysicsWorld, dt: f64, current: DVec3) {
        self.current = joined(current, DVec3::ZERO);
        let PhysicsWorld { bodies, multibody_joints, .. } = world;
        let columns = &mut self.columns;
        for group in &mut self.groups {
            let multibody = multibody_joints
                .rigid_body_link(group.root)
                .and_then(|link| multibody_joints.get_multibody(link.multibody));
            match multibody {
                Some(mb) => {
                    let qd = mb.generalized_velocity();
                    let n = mb.ndofs();
                    if group.predicted.len() != n {
                        group.predicted = DVector::zeros(n);
                        group.mass = DMatrix::zeros(n, n);
                    }
                    group.predicted.fill(0.0);
                    assemble_mass(mb, bodies, dt, columns, &mut group.mass);
                    for link in &mut group.links {
                        let Some(id) = multibody_joints.rigid_body_link(link.handle).map(|l| l.id) else { continue };
                        let j = mb.body_jacobian(id);
                        let rows = link.rows;
                        link.start_columns.clear();
                        link.start_columns.extend((0..j.ncols()).map(|c| jacobian_column(j, rows, c)));
                        let velocity = jacobian_velocity(j, rows, |c| f64::from(qd[c]));
                        let rb = rapier_part(|| &mut bodies[link.handle]);
                        link.impulse = link.matrix(rb.rotation().as_dquat().normalize(), link.factors.0)
                            * (velocity - self.current);
                        apply(rb, &link.predicted);
                        for (entry, col) in group.predicted.iter_mut().zip(j.as_slice().chunks_exact(6)) {
                            *entry += (0..rows).map(|r| f64::from(col[r]) * link.predicted[r]).sum::<f64>();
                        }
                    }
                }
                None => {
                    for link in &mut group.links {
                        link.start = FreeStart::of(&bodies[link.handle]);
                    }
                }
            }
        }
    }

    /// After rapier's step: every group's velocity (and a free body's pose) corrected, and the
    /// added-mass wrench recorded and kept as the next step's prediction.
    fn correct_step(&mut self, world: &mut PhysicsWorld, dt: f64) {
        self.applied.clear();
        for g in 0..self.groups.len() {
            match world.multibody_joints.rigid_body_link(self.groups[g].root).copied() {
                Some(link) => self.correct_multibody(world, g, link.multibody, dt),
                None => self.correct_free_body(world, g, dt),
            }
        }
    }

    /// A free body's step ([`free_body`]): Kirchhoff's equations stepped whole by the implicit
    /// midpoint rule from rapier's result, its pose and velocity set, the change kept out of its
    /// contacts.
    fn correct_free_body(&mut self, world: &mut PhysicsWorld, g: usize, dt: f64) {
        let contacts = &mut self.contacts;
        for link in &mut self.groups[g].links {
            contact_points(world, &[link.handle], contacts);
            let rb = rapier_part(|| &mut world.bodies[link.handle]);
            if !rb.is_dynamic() {
                continue;
            }
            let Some(wrench) = free_body::step_free_body(link, rb, &self.current, contacts, dt) else {
                self.singular.get_or_insert(link.entity);
                continue;
            };
            let (force, torque) = split(&wrench);
            self.applied.push((link.entity, force, torque));
        }
    }

    /// `(M~ + A) (qd+ - qd0) = b - A qd0 - dt g`, `A = sum J_i^T A_i+ J_i+`,
    /// `b = sum J_i^T (p_i + A_i+ u)`, with `M~`, `g` and the left Jacobians at the start-of-step
    /// pose, as rapier's step maps every force, and the right one at the end (the end-of-step
    /// velocity), the change kept out of the robot's contacts.
    fn correct_multibody(&mut self, world: &mut PhysicsWorld, g: usize, index: MultibodyIndex, dt: f64) {
        {
            let Some(mb) = world.multibody_joints.get_multibody(index) else { return };
            self.handles.clear();
            self.handles
                .extend((0..mb.num_links()).map(|id| mb.link(id).expect("link ids are dense").rigid_body_handle()));
            contact_points(world, &self.handles, &mut self.contacts);
        }
        let PhysicsWorld { bodies, multibody_joints, .. } = world;
        let Some(mb) = multibody_joints.get_multibody_mut(index) else { return };
        let n = mb.ndofs();
        let group = &mut self.groups[g];
        if n == 0 || group.predicted.len() != n || group.mass.nrows() != n {
            return;
        }
        let (handles, contacts) = (&self.handles, &self.contacts);
        let work = &mut self.work;
        work.resize(n);
        for (k, link) in group.links.iter().enumerate() {
            let Some(id) = handles.iter().position(|&h| h == link.handle) else { continue };
            let j = mb.body_jacobian(id);
            let rows = link.rows;
            if j.ncols() != n || link.start_columns.len() != n {
                return;
            }
            let a = link.matrix(bodies[link.handle].rotation().as_dquat().normalize(), link.factors.1);
            // The impulse's change is mapped to joint space through the midpoint Jacobian:
            // `J_m^T (p+ - p)` is zero when `p+` is `p` turned with the link, as on a hinge
            // turning at a constant rate, where `J^T p` is conserved. Both Jacobians in f64,
            // column by column, once per link.
            let w = mb.link(id).map_or(n, |l| reach(l, n));
            work.end.clear();
            work.end.extend((0..w).map(|c| jacobian_column(j, rows, c)));
            work.mid.clear();
            work.mid.extend(
                link.start_columns
                    .iter()
                    .zip(&work.end)
                    .map(|(start, end)| std::array::from_fn(|r| 0.5 * (start[r] + end[r]))),
            );
            let carried = link.impulse + a * self.current;
            if rows == 3 {
                add_link_terms::<3>(&a, &carried, &work.end, &work.mid, &mut work.added, &mut work.impulse);
            } else {
                add_link_terms::<6>(&a, &carried, &work.end, &work.mid, &mut work.added, &mut work.impulse);
            }
            work.rested.push((k, id, a));
        }
        {
            let velocity = mb.generalized_velocity();
            for i in 0..n {
                work.velocity[i] = f64::from(velocity[i]);
            }
        }
        work.added.mul_to(&work.velocity, &mut work.rhs);
        for i in 0..n {
            work.rhs[i] = work.impulse[i] - work.rhs[i] - dt * group.predicted[i];
        }
        work.mass.copy_from(&group.mass);
        work.mass += &work.added;
        work.change.copy_from(&work.rhs);
        let Workspace { mass: lu, pivots, change, velocity: joint_velocity, rested, .. } = &mut *work;
        if !(lu::factor(lu, pivots) && lu::solve(lu, pivots, change)) {
            self.singular.get_or_insert(group.links[0].entity);
            return;
        }
        let mut rows: Vec<DVector<f64>> = contacts
            .iter()
            .filter_map(|c| {
                let id = handles.iter().position(|&h| h == c.handle)?;
                let j = mb.body_jacobian(id);
                let lever = c.point - bodies[c.handle].translation().as_dvec3();
                let turn = lever.cross(c.normal);
                Some(DVector::from_fn(n, |col, _| {
                    (0..3).map(|r| c.normal[r] * f64::from(j[(r, col)]) + turn[r] * f64::from(j[(r + 3, col)])).sum()
                }))
            })
            .collect();
        limits::limit_rows(mb, n, &mut rows);
        project_out_of_contacts(change, &rows, |x| {
            let mut y = x.clone();
            if lu::solve(lu, pivots, &mut y) { y } else { x.clone() }
        });
        {
            let mut velocity = mb.generalized_velocity_mut();
            for i in 0..n {
                joint_velocity[i] += change[i];
                velocity[i] = joint_velocity[i] as f32;
            }
        }
        for &(k, id, a) in rested.iter() {
            let link = &mut group.links[k];
            let velocity = jacobian_velocity(mb.body_jacobian(id), link.rows, |c| joint_velocity[c]);
            let wrench = link.wrench(&a, &velocity, &self.current, dt);
            // A contact or a joint's range end may have taken part of the robot's impulse in one
            // blow, through every joint: no prediction from this step.
            link.predicted = if rows.is_empty() { wrench } else { Vector6::zeros() };
            let (force, torque) = split(&wrench);
            self.applied.push((link.entity, force, torque));
        }
    }
}

/// The engine's added mass at the seam.
impl JointSpaceAddedMass for ImplicitAddedMass {
    fn register(&mut self, root: RigidBodyHandle, links: Vec<AddedMassLink>) -> Vec<(RigidBodyHandle, Entity)> {
        self.register_links(root, links)
    }

    fn set_deployment(&mut self, factors: &dyn Fn(Entity) -> Option<(f64, f64)>) {
        self.deployment(factors);
    }

    fn prepare(&mut self, world: &mut PhysicsWorld, dt: f64, current: DVec3) {
        self.prepare_step(world, dt, current);
    }

    fn correct(&mut self, world: &mut PhysicsWorld, dt: f64) {
        self.correct_step(world, dt);
    }

    fn applied(&self) -> &[(Entity, DVec3, DVec3)] {
        &self.applied
    }

    fn singular(&self) -> Option<Entity> {
        self.singular
    }
}

/// Adds a predicted wrench to a body's forces.
fn apply(rb: &mut rapier3d::prelude::RigidBody, wrench: &Vector6<f64>) {
    let (force, torque) = split(wrench);
    rb.add_force(force.as_vec3(), false);
    if torque != DVec3::ZERO {
        rb.add_torque(torque.as_vec3(), false);
    }
}

/// Reused buffers of the joint-space solve.
#[derive(Debug, Default)]
struct Workspace {
    /// `M~ + A`, then its LU factors.
    mass: DMatrix<f64>,
    /// The LU's row swaps.
    pivots: Vec<usize>,
    /// The right-hand side, then the change of the joint velocities.
    change: DVector<f64>,
    /// A link's end-of-step Jacobian columns and the midpoint ones, f64, over the degrees of
    /// freedom that move it.
    end: Vec<[f64; 6]>,
    mid: Vec<[f64; 6]>,
    added: DMatrix<f64>,
    impulse: DVector<f64>,
    velocity: DVector<f64>,
    rhs: DVector<f64>,
    /// (index among the group's links, multibody link id, `A+`).
    rested: Vec<(usize, usize, Matrix6<f64>)>,
}

impl Workspace {
    fn resize(&mut self, n: usize) {
        if self.mass.nrows() != n {
            self.mass = DMatrix::zeros(n, n);
            self.added = DMatrix::zeros(n, n);
            self.impulse = DVector::zeros(n);
            self.velocity = DVector::zeros(n);
            self.rhs = DVector::zeros(n);
            self.change = DVector::zeros(n);
        } else {
            self.added.fill(0.0);
            self.impulse.fill(0.0);
        }
        self.rested.clear();
    }
}

#[cfg(test)]
mod tests {
    use crate::bridge::bodies::{BodySpec, PhysicsBridge};
    use glam::{DQuat, DVec3};
    use nekton_hydro::AddedMassMatrices;

    #[test]
    fn a_singular_correction_is_reported_not_skipped() {
        // A body with no mass and no inertia (which a validated robot cannot have) and an added
        // mass across y only: its correction's matrix diag(0, 1, 0) has two zero pivots, so the
        // solve fails; the bridge names the link instead of leaving the step uncorrected unsaid.
        let mut bridge = PhysicsBridge::new(0.001, 1, 50.0, 500.0);
        bridge.begin_robot();
        let handle = bridge
            .insert_body(&BodySpec {
                position: DVec3::ZERO,
                rotation: DQuat::IDENTITY,
                mass: 0.0,
                inertia: DVec3::ZERO,
                fixed: false,
                collider: None,
                kinematic: false,
            })
            .handle;
        let entity = bevy_ecs::world::World::new().spawn_empty().id();
        let added = AddedMassMatrices::diagonal(DVec3::new(0.0, 1.0, 0.0), DVec3::ZERO);
        bridge.finish_robot(handle, vec![(handle, entity, added, AddedMassMatrices::ZERO)]);
        let super::super::bodies::Partition { world, added_mass, .. } = &mut bridge.partitions[0];
        added_mass.prepare(world, 0.001, DVec3::ZERO);
        world.step();
        assert_eq!(added_mass.singular(), None);
        added_mass.correct(world, 0.001);
        assert_eq!(added_mass.singular(), Some(entity));
    }
}
