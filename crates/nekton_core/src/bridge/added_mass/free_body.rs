//! A free body's added mass: Kirchhoff's equations stepped whole, by the implicit midpoint rule
//! (`docs/physics.md` section 2.10, [`nekton_hydro::kirchhoff`]).
//!
//! A single-link robot is one rapier rigid body with the isotropic part of its added mass and its
//! added inertia in its mass properties. Its anisotropic rest, its coupling and the Munk moment
//! would turn an explicit step into a slow energy gain (3 % over a million steps), so the bridge
//! takes the body's whole rotational and translational update over: rapier's step, with the
//! body's gyroscopic forces off, applies every other force (and the contacts); what it added to
//! the body's velocity from its start is the step's external impulse `(J, H)`, which kicks the
//! generalized impulse `y = M (v - u, omega)` at the start; the midpoint step then carries `y`
//! over the step, keeping its energy and its impulses; and the body's pose and velocity are set
//! to the result. With contacts the change from rapier's velocity is kept out of them
//! ([`super::contacts::project_out_of_contacts`]) and rapier's pose is shifted by it, as for the
//! other corrections.

use super::contacts::{ContactPoint, project_out_of_contacts};
use super::mass_matrix::world_inertia;
use super::{RestedLink, joined, split};
use glam::{DMat3, DQuat, DVec3};
use nekton_hydro::kirchhoff::{GeneralizedMass, midpoint_step};
use rapier3d::na::{DVector, Matrix6, Vector6};
use rapier3d::prelude::RigidBody;

/// A free body's state at the start of the step, world frame.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct FreeStart {
    /// Centre of mass, m.
    pub(super) centre: DVec3,
    pub(super) rotation: DQuat,
    /// `(v, omega)`, m/s and rad/s.
    pub(super) velocity: Vector6<f64>,
    /// rapier's inertia tensor at the start orientation, kg m^2 (what its step turned torques
    /// into angular velocity with).
    pub(super) inertia: DMat3,
}

impl FreeStart {
    /// The body's state now, before rapier's step.
    pub(super) fn of(rb: &RigidBody) -> Self {
        Self {
            centre: rb.center_of_mass().as_dvec3(),
            rotation: rb.rotation().as_dquat().normalize(),
            velocity: joined(rb.linvel().as_dvec3(), rb.angvel().as_dvec3()),
            inertia: world_inertia(rb),
        }
    }
}

/// The body's generalized mass in its own frame at deployment factor `f`: rapier's mass and
/// inertia plus the link's rest.
fn generalized_mass(link: &RestedLink, rb: &RigidBody, f: f64) -> GeneralizedMass {
    let blend = link.blend(f);
    let props = rb.mass_properties().local_mprops;
    let axes = DMat3::from_quat(props.principal_inertia_local_frame.as_dquat().normalize());
    let inertia = axes * DMat3::from_diagonal(props.principal_inertia().as_dvec3()) * axes.transpose();
    GeneralizedMass {
        linear: DMat3::from_diagonal(DVec3::splat(f64::from(props.mass())) + blend.translational),
        coupling: blend.coupling,
        angular: inertia + DMat3::from_diagonal(blend.rotational),
    }
}

/// Steps the free body's added mass after rapier's step: `current` the water's velocity `(u, 0)`,
/// `contacts` the body's active contacts, `world_mass` its generalized mass in the world at its
/// end orientation (the metric of the contact projection). `None` when the step cannot be taken
/// (a singular mass, or a step far too long for the body's rotation). Returns the added-mass
/// wrench beyond what rapier's own rigid body would have done (the rest's force, the Munk moment
/// and the coupling's torque; rapier's mass properties carry the isotropic part and the added
/// inertia), world frame.
///
/// rapier is given no prediction of this wrench (unlike a multibody's correction): the pose is
/// set here, and a predicted force added to rapier's velocity in f32 and taken off again in f64
/// would leave the rounding of a velocity's whole size in each step's impulse (a slow drift of
/// the energy, 1e-4 over 20 s of the soak's body).
pub(super) fn step_free_body(
    link: &RestedLink,
    rb: &mut RigidBody,
    current: &Vector6<f64>,
    contacts: &[ContactPoint],
    dt: f64,
) -> Option<Vector6<f64>> {
    let start = &link.start;
    let r0 = start.rotation;
    let mass_r = f64::from(rb.mass());
    let after = joined(rb.linvel().as_dvec3(), rb.angvel().as_dvec3());
    let (v_start, w_start) = split(&start.velocity);
    let (v_after, w_after) = split(&after);
    // The external impulse of the step: what rapier added to the body's velocity.
    let kick_linear = mass_r * (v_after - v_start);
    let kick_angular = start.inertia * (w_after - w_start);
    let (f0, f1) = link.factors;
    let (u, _) = split(current);
    // One generalized mass for the whole step unless a fin deploys during it.
    let start_mass = generalized_mass(link, rb, f0);
    let mass_at = |f: f64| if f == f0 { start_mass } else { generalized_mass(link, rb, f) };
    let end_mass = mass_at(f1);
    let (p0, l0) = start_mass.impulse(r0.conjugate() * (v_start - u), r0.conjugate() * w_start);
    let (p, l) = (p0 + r0.conjugate() * kick_linear, l0 + r0.conjugate() * kick_angular);
    let step = midpoint_step(&mass_at(0.5 * (f0 + f1)), p, l, dt)?;
    let r1 = (r0 * step.turn).normalize();
    let (v1, w1) = end_mass.velocity(step.impulse.0, step.impulse.1)?;
    let velocity = joined(r1 * v1 + u, r1 * w1);
    let mut change = velocity - after;
    let local_com = rb.mass_properties().local_mprops.local_com.as_dvec3();
    if contacts.is_empty() {
        let centre = start.centre + r0 * step.shift + dt * u;
        rb.set_rotation(r1.as_quat(), false);
        rb.set_translation((centre - r1 * local_com).as_vec3(), false);
    } else {
        let metric = world_metric(&end_mass, r1);
        let lu = metric.lu();
        let centre = rb.center_of_mass().as_dvec3();
        let normals: Vec<DVector<f64>> = contacts
            .iter()
            .map(|c| {
                let turn = (c.point - centre).cross(c.normal);
                DVector::from_fn(6, |r, _| if r < 3 { c.normal[r] } else { turn[r - 3] })
            })
            .collect();
        let mut held = DVector::from_column_slice(change.as_slice());
        project_out_of_contacts(&mut held, &normals, |x| {
            let x6 = Vector6::from_column_slice(x.as_slice());
            DVector::from_column_slice(lu.solve(&x6).unwrap_or(x6).as_slice())
        });
        change = Vector6::from_column_slice(held.as_slice());
        let (shift, turn) = split(&(change * dt));
        let rotation = (DQuat::from_scaled_axis(turn) * rb.rotation().as_dquat().normalize()).normalize();
        rb.set_rotation(rotation.as_quat(), false);
        rb.set_translation((centre + shift - rotation * local_com).as_vec3(), false);
    }
    let velocity = after + change;
    let (linear, angular) = split(&velocity);
    rb.set_linvel(linear.as_vec3(), false);
    rb.set_angvel(angular.as_vec3(), false);
    let (dv, dw) = split(&(change / dt));
    // rapier's own body would have turned its inertia's gyroscopic torque `-omega x I omega` into
    // motion itself: the added mass's share is what the step applied beyond that.
    let midpoint = r0.slerp(r1, 0.5) * step.midpoint.1;
    let gyroscopic = -midpoint.cross(start.inertia * midpoint);
    Some(joined(mass_r * dv, start.inertia * dw - gyroscopic))
}

/// `[[R M11 R^T, R M12 R^T], [R M12^T R^T, R M22 R^T]]` of a generalized mass at orientation `r`.
fn world_metric(m: &GeneralizedMass, r: DQuat) -> Matrix6<f64> {
    let r = DMat3::from_quat(r);
    let blocks = [
        [r * m.linear * r.transpose(), r * m.coupling * r.transpose()],
        [r * m.coupling.transpose() * r.transpose(), r * m.angular * r.transpose()],
    ];
    Matrix6::from_fn(|row, col| blocks[row / 3][col / 3].col(col % 3)[row % 3])
}
