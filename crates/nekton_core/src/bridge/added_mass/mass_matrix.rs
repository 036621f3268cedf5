//! rapier's own joint-space matrix of a multibody, rebuilt in f64 for the added-mass solve.

use glam::{DMat3, DQuat};
use rapier3d::na::DMatrix;
use rapier3d::prelude::{Multibody, MultibodyLink, RigidBody, RigidBodySet};

/// The world-frame inertia tensor rapier holds for a body, `R_I diag(I) R_I^T` with `R_I` its
/// principal axes in the world.
pub(super) fn world_inertia(rb: &RigidBody) -> DMat3 {
    let props = rb.mass_properties().local_mprops;
    let rotation: DQuat = (rb.rotation() * props.principal_inertia_local_frame).as_dquat().normalize();
    let r = DMat3::from_quat(rotation);
    r * DMat3::from_diagonal(props.principal_inertia().as_dvec3()) * r.transpose()
}

/// How many of a multibody's degrees of freedom move this link: rapier numbers them parent
/// first, so a link's Jacobian is zero from the end of its own joint's on (the terms skipped are
/// exact zeros, and the sums they would join are unchanged).
pub(super) fn reach(link: &MultibodyLink, n: usize) -> usize {
    (link.assembly_id() + link.joint().ndofs()).min(n)
}

/// One degree of freedom's column of a link's Jacobian in f64, `(J_v, J_w)`, with `I_w J_w`.
pub(super) type JacobianColumn = [f64; 9];

/// rapier's matrix `M~ = sum_i (m_i J_v,i^T J_v,i + J_w,i^T I_w,i J_w,i) + dt D + J_r + dt^2 K` of
/// a multibody at its current pose: the links' masses and inertias through their Jacobians, and
/// the implicit damping, rotor inertia (armature) and joint-spring stiffness of servos and
/// carriages on their diagonal entries. `columns` holds a link's Jacobian columns in f64 while its
/// terms are summed (kept for its capacity).
pub(super) fn assemble_mass(
    mb: &Multibody,
    bodies: &RigidBodySet,
    dt: f64,
    columns: &mut Vec<JacobianColumn>,
    out: &mut DMatrix<f64>,
) {
    let n = mb.ndofs();
    out.fill(0.0);
    for id in 0..mb.num_links() {
        let link = mb.link(id).expect("link ids are dense");
        let rb = &bodies[link.rigid_body_handle()];
        let j = mb.body_jacobian(id);
        if j.ncols() != n {
            continue;
        }
        let inertia = world_inertia(rb);
        let mass = f64::from(rb.mass_properties().local_mprops.mass());
        columns.clear();
        columns.extend((0..reach(link, n)).map(|a| {
            let col = &j.as_slice()[6 * a..6 * a + 6];
            let jw = [3, 4, 5].map(|r| f64::from(col[r]));
            let iw: [f64; 3] = std::array::from_fn(|r| {
                inertia.x_axis[r] * jw[0] + inertia.y_axis[r] * jw[1] + inertia.z_axis[r] * jw[2]
            });
            let jv = [0, 1, 2].map(|r| f64::from(col[r]));
            [jv[0], jv[1], jv[2], jw[0], jw[1], jw[2], iw[0], iw[1], iw[2]]
        }));
        // Column `a` of `out` is contiguous (column-major, `n` rows); its first `w` entries.
        for (a, ca) in columns.iter().enumerate() {
            let column = &mut out.as_mut_slice()[a * n..a * n + columns.len()];
            for (entry, cb) in column.iter_mut().zip(columns.iter()) {
                let linear = cb[0] * ca[0] + cb[1] * ca[1] + cb[2] * ca[2];
                let angular = cb[3] * ca[6] + cb[4] * ca[7] + cb[5] * ca[8];
                *entry += mass * linear + angular;
            }
        }
    }
    for i in 0..n {
        out[(i, i)] += dt * f64::from(mb.damping()[i]) + f64::from(mb.armature()[i]);
    }
    // Each joint's free axes in rapier's order (linear, then angular), as its degrees of freedom.
    for id in 0..mb.num_links() {
        let link = mb.link(id).expect("link ids are dense");
        let locked = link.joint().data.locked_axes.bits();
        let free = (0..6).filter(|axis| locked & (1 << axis) == 0);
        for (dof, axis) in (link.assembly_id()..).zip(free) {
            let (stiffness, _) = link.joint().spring(axis);
            if stiffness != 0.0 {
                out[(dof, dof)] += dt * dt * f64::from(stiffness);
            }
        }
    }
}
