//! Inverse dynamics of a robot's link tree by recursive Newton-Euler, with unactuated degrees of
//! freedom (a floating base, passive joints) solved from the coupled equations
//! (`docs/physics.md` section 7.13).
//!
//! Every quantity is in world axes at the links' centres of mass, from the measured state: each
//! link's centre `c_i`, angular velocity `omega_i`, and its joint's anchor `r_i` (the point fixed
//! in both the link and its parent). The forward pass takes the accelerations from the root out
//! (Craig, *Introduction to Robotics*, eqs. 6.45-6.47; Featherstone, *Rigid Body Dynamics
//! Algorithms*, 5.3):
//!
//! ```text
//! a_r     = a_p + alpha_p x (r_i - c_p) + omega_p x (omega_p x (r_i - c_p))     (the anchor, on the parent)
//! alpha_i = alpha_p + sum_k s_k qdd_k + omega_p x omega_i                        (rotation axes s_k fixed in the parent)
//! a_i     = a_r + sum_k e_k qdd_k + alpha_i x (c_i - r_i) + omega_i x (omega_i x (c_i - r_i))
//! ```
//!
//! (translation axes `e_k` only on a root, whose parent is the fixed world), and the backward pass
//! the wrenches from the leaves in: each link needs `(F_i, N_i) = I_i (a_i, alpha_i) + b_i - W_i`
//! (its inertia, its velocity-product wrench `b_i`, the applied wrench `W_i`), its joint transmits
//! that plus what its children's joints transmit, and each degree of freedom's generalized force is
//! `s_k . N` (the moment about the anchor) or `e_k . F`, plus its rotor's `J_r qdd_k`.
//!
//! The generalized forces are `tau = M qdd + h` (linear in the accelerations at a given state). The
//! commanded accelerations fix the actuated ones; the unactuated ones `u` take no force, so
//! `M_uu qdd_u = -(M_ua qdd_a + h_u)`: one pass with `qdd_u = 0` gives the right side, one pass per
//! unactuated degree of freedom without velocity terms gives its column of `M`, and a Cholesky
//! solve of the small `M_uu` (symmetric positive definite: a principal block of the mass matrix)
//! gives `qdd_u`; then `tau_a = tau_a(qdd_u = 0) + M_au qdd_u`. For a floating base this is
//! Featherstone's floating-base inverse dynamics (9.5) with the base's six columns found by unit
//! passes instead of composite inertias: `1 + n_u` passes of O(links) each.

use glam::{DMat3, DVec3};

/// A link's inertia about its centre of mass, world axes: the force and the moment about the
/// centre that the accelerations `(a, alpha)` of the centre and of the rotation need,
/// `F = linear a + coupling alpha`, `N = coupling^T a + angular alpha` (rigid: `m 1`, 0, `I`;
/// with an added-mass matrix, its blocks added).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialInertia {
    /// Force per linear acceleration, kg.
    pub linear: DMat3,
    /// Force per angular acceleration, kg m.
    pub coupling: DMat3,
    /// Moment per angular acceleration, kg m^2.
    pub angular: DMat3,
}

impl Default for SpatialInertia {
    fn default() -> Self {
        Self { linear: DMat3::ZERO, coupling: DMat3::ZERO, angular: DMat3::ZERO }
    }
}

impl SpatialInertia {
    /// A rigid body's: mass `m` and inertia tensor `inertia` about its centre (world axes).
    #[must_use]
    pub fn rigid(mass: f64, inertia: DMat3) -> Self {
        Self { linear: DMat3::from_diagonal(DVec3::splat(mass)), coupling: DMat3::ZERO, angular: inertia }
    }

    /// `(F, N)` for the accelerations `(a, alpha)`.
    #[must_use]
    pub fn apply(&self, a: DVec3, alpha: DVec3) -> (DVec3, DVec3) {
        (self.linear * a + self.coupling * alpha, self.coupling.transpose() * a + self.angular * alpha)
    }
}

/// How one degree of freedom of a joint moves its link, world axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DofMotion {
    /// A rotation about the unit axis through the joint's anchor.
    Rotation(DVec3),
    /// A translation along the unit axis (a root's only: its parent is the fixed world).
    Translation(DVec3),
}

/// One degree of freedom of a link's joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dof {
    /// How it moves the link.
    pub motion: DofMotion,
    /// A servo drives it (its acceleration is commanded); otherwise it takes no force and its
    /// acceleration is solved for.
    pub actuated: bool,
    /// The rotor inertia on it (rapier's armature), kg m^2 (kg for a translation).
    pub armature: f64,
}

/// One link of the tree, its measured state and the forces on it.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeLink {
    /// Its parent's index in the tree, which must come before it; `None` for the root (its parent
    /// is the fixed world).
    pub parent: Option<usize>,
    /// Its centre of mass, world, m.
    pub centre: DVec3,
    /// Its angular velocity, world, rad/s.
    pub angular_velocity: DVec3,
    /// Its inertia about its centre.
    pub inertia: SpatialInertia,
    /// The force its momentum needs at zero acceleration (velocity products), N.
    pub bias_force: DVec3,
    /// The moment about its centre its momentum needs at zero acceleration (for a rigid body
    /// `omega x I omega`), N m.
    pub bias_torque: DVec3,
    /// The applied force on it (weight, buoyancy, the fluid's), N.
    pub applied_force: DVec3,
    /// The applied moment about its centre, N m.
    pub applied_torque: DVec3,
    /// Its joint's anchor, world, m (a free root's: its centre).
    pub anchor: DVec3,
    /// Its joint's degrees of freedom (none: welded to its parent, or a fixed root).
    pub dofs: Vec<Dof>,
}

/// What the inverse dynamics cannot do with a tree.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum InverseDynamicsError {
    /// A link's parent comes at or after it in the tree.
    #[error("link {link}'s parent {parent} does not come before it in the tree")]
    ParentNotBefore {
        /// The link.
        link: usize,
        /// Its parent.
        parent: usize,
    },
    /// A translation on a link that has a parent link.
    #[error("link {link} translates relative to a parent link (only a root may translate)")]
    TranslationOnChild {
        /// The link.
        link: usize,
    },
    /// The commanded accelerations are not one per actuated degree of freedom.
    #[error("{got} commanded accelerations for {expected} actuated degrees of freedom")]
    CommandCount {
        /// Actuated degrees of freedom.
        expected: usize,
        /// Accelerations given.
        got: usize,
    },
    /// The unactuated block of the mass matrix is not positive definite (a massless subtree).
    #[error("the unactuated degrees of freedom have no positive-definite inertia")]
    Singular,
}

/// The inverse dynamics' buffers, kept from call to call (no allocation once their sizes are
/// reached).
#[derive(Clone, Debug, Default)]
pub struct InverseDynamics {
    /// First flat degree-of-freedom index of every link.
    offsets: Vec<usize>,
    /// The accelerations of every degree of freedom, flat.
    qdd: Vec<f64>,
    /// Every link's `(a, alpha)`.
    accelerations: Vec<(DVec3, DVec3)>,
    /// Every joint's transmitted `(F, N about the anchor)`.
    wrenches: Vec<(DVec3, DVec3)>,
    /// Generalized forces of the pass with velocity terms and `qdd_u = 0`.
    bias: Vec<f64>,
    /// Flat indices of the unactuated degrees of freedom.
    unactuated: Vec<usize>,
    /// Columns of `M` for the unactuated degrees of freedom (column-major, every row).
    columns: Vec<f64>,
    /// `M_uu`, then its Cholesky factor.
    factor: Vec<f64>,
    /// The solved `qdd_u`.
    solved: Vec<f64>,
}

impl InverseDynamics {
    /// The torques (forces, for a translation) of the actuated degrees of freedom, in tree order,
    /// that give them the accelerations `commanded` (in the same order) while the unactuated ones
    /// move freely; into `torques` (cleared first).
    ///
    /// # Errors
    /// A tree whose parents do not come first, a translation off the root, a command count that is
    /// not the actuated count, or unactuated degrees of freedom without inertia.
    pub fn torques(
        &mut self,
        links: &[TreeLink],
        commanded: &[f64],
        torques: &mut Vec<f64>,
    ) -> Result<(), InverseDynamicsError> {
        self.index(links)?;
        let expected = self.qdd.len() - self.unactuated.len();
        if commanded.len() != expected {
            return Err(InverseDynamicsError::CommandCount { expected, got: commanded.len() });
        }
        let mut next = commanded.iter();
        for (i, dof) in links.iter().flat_map(|l| &l.dofs).enumerate() {
            self.qdd[i] = if dof.actuated { *next.next().expect("counted") } else { 0.0 };
        }
        let mut bias = std::mem::take(&mut self.bias);
        bias.resize(self.qdd.len(), 0.0);
        self.pass(links, true, &mut bias);
        let (n, n_u) = (self.qdd.len(), self.unactuated.len());
        let mut columns = std::mem::take(&mut self.columns);
        columns.resize(n * n_u, 0.0);
        for k in 0..n_u {
            self.qdd.fill(0.0);
            self.qdd[self.unactuated[k]] = 1.0;
            self.pass(links, false, &mut columns[k * n..(k + 1) * n]);
        }
        self.factor.clear();
        for &row in &self.unactuated {
            self.factor.extend((0..n_u).map(|k| columns[k * n + row]));
        }
        self.solved.clear();
        self.solved.extend(self.unactuated.iter().map(|&u| -bias[u]));
        let solved = cholesky_solve(&mut self.factor, &mut self.solved, n_u);
        torques.clear();
        if solved {
            for (i, dof) in links.iter().flat_map(|l| &l.dofs).enumerate() {
                if dof.actuated {
                    torques.push(bias[i] + (0..n_u).map(|k| columns[k * n + i] * self.solved[k]).sum::<f64>());
                }
            }
        }
        self.bias = bias;
        self.columns = columns;
        if solved { Ok(()) } else { Err(InverseDynamicsError::Singular) }
    }

    /// The unactuated degrees of freedom's accelerations the last [`Self::torques`] solved, in
    /// tree order.
    #[must_use]
    pub fn unactuated_accelerations(&self) -> &[f64] {
        &self.solved
    }

    /// Every link's `(a, alpha)` (centre and rotation, world) for the accelerations `qdd` of every
    /// degree of freedom (tree order), velocity terms included.
    ///
    /// # Errors
    /// As [`Self::torques`], or a `qdd` that is not one per degree of freedom.
    pub fn accelerations(
        &mut self,
        links: &[TreeLink],
        qdd: &[f64],
    ) -> Result<&[(DVec3, DVec3)], InverseDynamicsError> {
        self.index(links)?;
        if qdd.len() != self.qdd.len() {
            return Err(InverseDynamicsError::CommandCount { expected: self.qdd.len(), got: qdd.len() });
        }
        self.qdd.copy_from_slice(qdd);
        self.forward(links, true);
        Ok(&self.accelerations)
    }

    /// Checks the tree and numbers its degrees of freedom.
    fn index(&mut self, links: &[TreeLink]) -> Result<(), InverseDynamicsError> {
        self.offsets.clear();
        self.unactuated.clear();
        let mut count = 0;
        for (i, link) in links.iter().enumerate() {
            if let Some(parent) = link.parent {
                if parent >= i {
                    return Err(InverseDynamicsError::ParentNotBefore { link: i, parent });
                }
                if link.dofs.iter().any(|d| matches!(d.motion, DofMotion::Translation(_))) {
                    return Err(InverseDynamicsError::TranslationOnChild { link: i });
                }
            }
            self.offsets.push(count);
            self.unactuated.extend(link.dofs.iter().enumerate().filter(|(_, d)| !d.actuated).map(|(k, _)| count + k));
            count += link.dofs.len();
        }
        self.qdd.resize(count, 0.0);
        Ok(())
    }

    /// The forward pass: every link's acceleration from `self.qdd` (with the velocity products
    /// if `velocity`).
    fn forward(&mut self, links: &[TreeLink], velocity: bool) {
        let v = if velocity { 1.0 } else { 0.0 };
        self.accelerations.clear();
        for (i, link) in links.iter().enumerate() {
            let (mut a, mut alpha) = match link.parent {
                None => (DVec3::ZERO, DVec3::ZERO),
                Some(p) => {
                    let (a_p, alpha_p) = self.accelerations[p];
                    let (w_p, arm) = (links[p].angular_velocity, link.anchor - links[p].centre);
                    let a_r = a_p + alpha_p.cross(arm) + v * w_p.cross(w_p.cross(arm));
                    (a_r, alpha_p + v * w_p.cross(link.angular_velocity))
                }
            };
            for (dof, qdd) in link.dofs.iter().zip(&self.qdd[self.offsets[i]..]) {
                match dof.motion {
                    DofMotion::Rotation(s) => alpha += s * qdd,
                    DofMotion::Translation(e) => a += e * qdd,
                }
            }
            let (w, arm) = (link.angular_velocity, link.centre - link.anchor);
            a += alpha.cross(arm) + v * w.cross(w.cross(arm));
            self.accelerations.push((a, alpha));
        }
    }

    /// One pass: the generalized force of every degree of freedom for `self.qdd` into `out`,
    /// with the velocity products and the applied wrenches if `velocity` (without them: `M qdd`).
    fn pass(&mut self, links: &[TreeLink], velocity: bool, out: &mut [f64]) {
        self.forward(links, velocity);
        self.wrenches.clear();
        for (link, &(a, alpha)) in links.iter().zip(&self.accelerations) {
            let (mut force, mut torque) = link.inertia.apply(a, alpha);
            if velocity {
                force += link.bias_force - link.applied_force;
                torque += link.bias_torque - link.applied_torque;
            }
            self.wrenches.push((force, torque + (link.centre - link.anchor).cross(force)));
        }
        for (i, link) in links.iter().enumerate().rev() {
            let (force, moment) = self.wrenches[i];
            for (k, dof) in link.dofs.iter().enumerate() {
                let j = self.offsets[i] + k;
                let along = match dof.motion {
                    DofMotion::Rotation(s) => s.dot(moment),
                    DofMotion::Translation(e) => e.dot(force),
                };
                out[j] = along + dof.armature * self.qdd[j];
            }
            if let Some(p) = link.parent {
                let arm = link.anchor - links[p].anchor;
                let parent = &mut self.wrenches[p];
                parent.0 += force;
                parent.1 += moment + arm.cross(force);
            }
        }
    }
}

/// Solves `A x = b` in place for a symmetric positive-definite `A` (`n x n`, row-major, its lower
/// triangle read) by Cholesky, `A = L L^T`; `false` if a pivot is not positive.
fn cholesky_solve(a: &mut [f64], b: &mut [f64], n: usize) -> bool {
    for j in 0..n {
        let d = a[j * n + j] - (0..j).map(|k| a[j * n + k] * a[j * n + k]).sum::<f64>();
        if d.is_nan() || d <= 0.0 {
            return false;
        }
        let d = d.sqrt();
        a[j * n + j] = d;
        for i in j + 1..n {
            let s = a[i * n + j] - (0..j).map(|k| a[i * n + k] * a[j * n + k]).sum::<f64>();
            a[i * n + j] = s / d;
        }
    }
    for i in 0..n {
        b[i] = (b[i] - (0..i).map(|k| a[i * n + k] * b[k]).sum::<f64>()) / a[i * n + i];
    }
    for i in (0..n).rev() {
        b[i] = (b[i] - (i + 1..n).map(|k| a[k * n + i] * b[k]).sum::<f64>()) / a[i * n + i];
    }
    true
}

#[cfg(test)]
mod tests;
