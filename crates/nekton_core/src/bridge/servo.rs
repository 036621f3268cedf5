//! Joint servos, implicit in rapier's multibody.
//!
//! A PD servo `tau = K_p (q* - q) + K_d (qd* - qd) + tau_ff` applied as explicit torques is
//! unstable on a light link once `K_d dt / I` passes 2 (a caudal fin's joint inertia is a few
//! 1e-6 kg m^2). So the servo is split: the stiff parts, `-K_p (q - q*)` and `-K_d qd`, go into
//! rapier's implicit joint spring (rest `q*`) and joint damping, which rapier integrates with
//! backward Euler at the end-of-step state; the rest, `K_d qd* + tau_ff`, is an explicit torque pair
//! (it does not depend on the state). The torque limit cannot be implicit: when the torque
//! predicted from the state at the start of the step exceeds it, the servo applies the clamped
//! torque explicitly for that step, which is exact for a saturated servo (its torque is constant).
//! The torque reported is the one the step applied: rapier's backward Euler spring and damping at
//! the end-of-step rate, `K_p (q* - q_0 - dt qd_1) + K_d (qd* - qd_1) + tau_ff` with `q_0` the
//! start-of-step angle, or the clamped value. (rapier's own end-of-step angle is `q_0 + dt` times
//! its rate before the added-mass correction, which also moves the spring's and damping's share:
//! the correction's matrix holds them, `dt K_d + dt^2 K_p`.) A PID servo's integral term is
//! explicit.

use super::bodies::{LinkBody, PhysicsBridge};
use crate::components::{Joint, JointKind, JointServo, JointState, JointTarget, LinkState};
use crate::forces::{ForceModelId, LinkWrench};
use bevy_ecs::prelude::{Entity, Query, ResMut};
use bevy_ecs::query::QueryData;
use glam::DVec3;
use nekton_hydro::Wrench;

/// Index of a revolute joint's angle in rapier's 6-DoF joint layout (its free axis is the joint
/// frame's x, angular).
const REVOLUTE_AXIS: usize = 3;

fn add_pair(wrenches: &mut Query<&mut LinkWrench>, child: Entity, parent: Option<Entity>, torque: DVec3) {
    if let Ok(mut w) = wrenches.get_mut(child) {
        w.add(ForceModelId::ACTUATOR, Wrench::new(DVec3::ZERO, torque));
    }
    if let Some(parent) = parent
        && let Ok(mut w) = wrenches.get_mut(parent)
    {
        w.add(ForceModelId::ACTUATOR, Wrench::new(DVec3::ZERO, -torque));
    }
}

fn world_axis(joint: &Joint, states: &Query<&LinkState>) -> Option<DVec3> {
    let JointKind::Revolute { axis } = joint.kind else { return None };
    let rotation = match joint.parent {
        Some(parent) => states.get(parent).ok()?.rotation_f64(),
        None => joint.world_frame,
    };
    Some(rotation * axis)
}

/// Actuate: every servo's spring, damping and explicit torque for this step.
pub(crate) fn push_servos(
    mut bridge: ResMut<PhysicsBridge>,
    clock: bevy_ecs::prelude::Res<crate::water::SimClock>,
    mut joints: Query<(Entity, &Joint, &LinkBody, &JointServo, &JointTarget, &mut JointState)>,
    states: Query<&LinkState>,
    mut wrenches: Query<&mut LinkWrench>,
) {
    let world = &mut bridge.world;
    let dt = clock.dt;
    for (child, joint, body, servo, target, mut state) in &mut joints {
        let Some(axis) = world_axis(joint, &states) else { continue };
        let Some(link) = world.multibody_joints.rigid_body_link(body.0).copied() else { continue };
        let Some(multibody) = world.multibody_joints.get_multibody_mut(link.multibody) else { continue };
        let gains = servo.0;
        // The integral term is explicit (it changes slowly) and held within the torque limit.
        if gains.integral > 0.0 {
            let limit = gains.max_torque / gains.integral;
            state.error_integral = (state.error_integral + (target.angle - state.angle) * dt).clamp(-limit, limit);
        }
        let integral = gains.integral * state.error_integral;
        let predicted = gains.stiffness * (target.angle - state.angle)
            + gains.damping * (target.rate - state.rate)
            + integral
            + target.torque;
        let saturated = predicted.abs() > gains.max_torque;
        let explicit = if saturated {
            predicted.clamp(-gains.max_torque, gains.max_torque)
        } else {
            gains.damping * target.rate + integral + target.torque
        };
        let Some(mb_link) = multibody.link(link.id) else { continue };
        let dof = mb_link.assembly_id();
        multibody.damping_mut()[dof] = if saturated { 0.0 } else { gains.damping as f32 };
        let mb_link = multibody.link_mut(link.id).expect("the link exists");
        if saturated {
            mb_link.joint.set_spring(REVOLUTE_AXIS, 0.0, 0.0);
        } else {
            mb_link.joint.set_spring(REVOLUTE_AXIS, gains.stiffness as f32, target.angle as f32);
        }
        state.saturated = saturated;
        state.torque = explicit;
        add_pair(&mut wrenches, child, joint.parent, axis * explicit);
    }
}

/// What the joint write-back reads and writes of a joint's entity.
#[derive(QueryData)]
#[query_data(mutable)]
pub(crate) struct JointWriteBack {
    entity: Entity,
    joint: &'static Joint,
    body: &'static LinkBody,
    state: &'static mut JointState,
    servo: Option<&'static JointServo>,
    target: Option<&'static JointTarget>,
}

/// Sync: every revolute joint's angle and rate as rapier holds them (the joint coordinate, not
/// wrapped), and the torque each unsaturated servo's implicit part applied.
pub(crate) fn write_back_joint_states(
    bridge: ResMut<PhysicsBridge>,
    clock: bevy_ecs::prelude::Res<crate::water::SimClock>,
    mut joints: Query<JointWriteBack>,
    states: Query<&LinkState>,
    mut wrenches: Query<&mut LinkWrench>,
) {
    let world = &bridge.world;
    for item in &mut joints {
        let JointWriteBackItem { entity: child, joint, body, mut state, servo, target } = item;
        let JointKind::Revolute { .. } = joint.kind else { continue };
        let Some(link) = world.multibody_joints.rigid_body_link(body.0).copied() else { continue };
        let Some(multibody) = world.multibody_joints.get_multibody(link.multibody) else { continue };
        let Some(mb_link) = multibody.link(link.id) else { continue };
        let start = state.angle;
        state.angle = mb_link.joint.coords()[REVOLUTE_AXIS] as f64;
        state.rate = multibody.joint_velocity(mb_link)[0] as f64;
        if let (Some(servo), Some(target)) = (servo, target)
            && !state.saturated
        {
            let integrated = start + clock.dt * state.rate;
            let implicit = servo.0.stiffness * (target.angle - integrated) - servo.0.damping * state.rate;
            state.torque += implicit;
            if let Some(axis) = world_axis(joint, &states) {
                add_pair(&mut wrenches, child, joint.parent, axis * implicit);
            }
        }
    }
}
