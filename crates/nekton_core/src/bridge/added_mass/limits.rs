//! The robot's joints resting on an end of their range, and the rows that keep the added-mass
//! correction off them (`docs/physics.md` section 2.8, Joint ranges).

use rapier3d::na::DVector;
use rapier3d::prelude::{JointAxis, Multibody};

/// How near its range's end a joint's angle counts as resting on it, rad: rapier's limit holds
/// a pressed joint within 1e-6 of the end; a joint nearer than this at the step's end is about to
/// touch it.
const RESTING: f64 = 1e-4;

/// One row per single-axis joint of `mb` (a revolute with a range) whose angle is on or past an
/// end of its range after rapier's step: the unit row of its degree of freedom, so that
/// [`super::contacts::project_out_of_contacts`] holds the correction's change of that joint's
/// rate to zero, as it does a contact's normal speed. rapier's step has settled the limit with
/// the robot's own mass; a correction that then turned the joint on would push it into its end,
/// where the next step's limit would stop it again, by an impulse that depends on the step.
pub(super) fn limit_rows(mb: &Multibody, n: usize, rows: &mut Vec<DVector<f64>>) {
    for id in 0..mb.num_links() {
        let Some(link) = mb.link(id) else { continue };
        let joint = &link.joint;
        if joint.ndofs() != 1 {
            continue;
        }
        let Some(limits) = joint.data.limits(JointAxis::AngX) else { continue };
        let angle = f64::from(joint.coords()[JointAxis::AngX as usize]);
        let (lower, upper) = (f64::from(limits.min), f64::from(limits.max));
        let dof = link.assembly_id();
        if dof < n && (angle <= lower + RESTING || angle >= upper - RESTING) {
            rows.push(DVector::from_fn(n, |row, _| if row == dof { 1.0 } else { 0.0 }));
        }
    }
}
