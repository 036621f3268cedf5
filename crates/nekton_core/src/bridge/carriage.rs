//! A towing rig's carriage in rapier: the planar mount joint's surge, sway and yaw coordinates
//! (rapier's spatial axes 0, 1 and 5; free degrees of freedom 0, 1 and 2 of the joint) each
//! driven as a servo is (see `servo.rs`): the spring `-K (q - q*)` and the damping `-D qd` are
//! rapier's implicit joint spring and damping, the fed-forward rate `D qd*` an explicit force on
//! the root. The force reported is the one the step applied: rapier's backward Euler spring and
//! damping at the end-of-step rate `qd_1`, `K (q* - q_0 - dt qd_1) - D qd_1`, with `q_0` the
//! start-of-step coordinate. (rapier's own end-of-step coordinate is `q_0 + dt` times its rate
//! before the added-mass correction, which also moves the spring's and damping's share: the
//! correction's matrix holds them, `dt D + dt^2 K`.)

use super::bodies::{LinkBody, PhysicsBridge};
use crate::forces::{ForceModelId, LinkWrench};
use crate::towing::Carriage;
use crate::water::SimClock;
use bevy_ecs::prelude::{Query, Res, ResMut};
use nekton_hydro::Wrench;

/// rapier's spatial axes of the planar joint's free coordinates: linear x, linear y, angular z.
const CARRIAGE_AXES: [usize; 3] = [0, 1, 5];

/// Actuate: every carriage's springs and damping for this step, and its explicit force.
pub(crate) fn push_carriages(
    mut bridge: ResMut<PhysicsBridge>,
    mut carriages: Query<(&LinkBody, &mut Carriage, &mut LinkWrench)>,
) {
    for (body, mut carriage, mut wrench) in &mut carriages {
        let world = &mut bridge.partitions[body.partition].world;
        let Some(link) = world.multibody_joints.rigid_body_link(body.handle).copied() else { continue };
        let Some(multibody) = world.multibody_joints.get_multibody_mut(link.multibody) else { continue };
        let Some(mb_link) = multibody.link(link.id) else { continue };
        let (dof, coords) = (mb_link.assembly_id(), mb_link.joint.coords());
        carriage.start = CARRIAGE_AXES.map(|axis| f64::from(coords[axis]));
        let mut explicit = [0.0; 3];
        for (i, &axis) in CARRIAGE_AXES.iter().enumerate() {
            let gains = carriage.gains[i];
            multibody.damping_mut()[dof + i] = gains.damping as f32;
            if let Some(mb_link) = multibody.link_mut(link.id) {
                mb_link.joint.set_spring(axis, gains.stiffness as f32, carriage.target[i] as f32);
            }
            explicit[i] = gains.damping * carriage.target_rate[i];
        }
        carriage.applied = explicit;
        let (force, torque) = carriage.applied_wrench();
        wrench.add(ForceModelId::ACTUATOR, Wrench::new(force, torque));
    }
}

/// Sync: the force each carriage's implicit part applied, `K (q* - q_0 - dt qd_1) - D qd_1`,
/// added to the explicit part and to the root's actuator wrench.
pub(crate) fn write_back_carriages(
    bridge: Res<PhysicsBridge>,
    clock: Res<SimClock>,
    mut carriages: Query<(&LinkBody, &mut Carriage, &mut LinkWrench)>,
) {
    for (body, mut carriage, mut wrench) in &mut carriages {
        let world = &bridge.partitions[body.partition].world;
        let Some(link) = world.multibody_joints.rigid_body_link(body.handle).copied() else { continue };
        let Some(multibody) = world.multibody_joints.get_multibody(link.multibody) else { continue };
        let Some(mb_link) = multibody.link(link.id) else { continue };
        let rates = multibody.joint_velocity(mb_link);
        let mut implicit = [0.0; 3];
        for (i, gains) in carriage.gains.iter().enumerate() {
            let qd = f64::from(rates[i]);
            let q = carriage.start[i] + clock.dt * qd;
            implicit[i] = gains.stiffness * (carriage.target[i] - q) - gains.damping * qd;
        }
        let (force, torque) = carriage.wrench_of(implicit);
        wrench.add(ForceModelId::ACTUATOR, Wrench::new(force, torque));
        for (applied, extra) in carriage.applied.iter_mut().zip(implicit) {
            *applied += extra;
        }
    }
}
