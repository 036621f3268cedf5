//! Joint servos, implicit in rapier's multibody.
//!
//! A PD servo `tau = K_p (q* - q) + K_d (qd* - qd) + tau_ff` applied as explicit torques is
//! unstable on a light link once `K_d dt / I` passes 2 (a caudal fin's joint inertia is a few
//! 1e-6 kg m^2). So the servo is split: the stiff parts, `-K_p (q - q*)` and `-K_d qd`, go into
//! rapier's implicit joint spring (rest `q*`) and joint damping, which rapier integrates with
//! backward Euler at the end-of-step state; the rest, `K_d qd* + tau_ff`, is an explicit torque pair
//! (it does not depend on the state). The motor's limits are decided from the torque predicted
//! from the state at the start of the step: beyond the stall torque of a motor without a no-load
//! speed, the servo applies the clamped torque explicitly for that step, exact for a saturated
//! servo (its torque is constant); beyond the torque-speed lines of a motor with a no-load speed
//! (`nekton_gait::servo`), the line's constant part is explicit and its slope implicit, as the
//! damping is. A deadband moves the spring's rest by the band toward the joint, and takes the
//! spring away within it. The rotor inertia is rapier's per-degree-of-freedom armature.
//!
//! The torque reported is the one the step applied: rapier's backward Euler spring and damping at
//! the end-of-step rate, `K (rest - q_0 - dt qd_1) - D qd_1` with `q_0` the start-of-step angle,
//! plus the explicit part. (rapier's own end-of-step angle is `q_0 + dt` times its rate before the
//! added-mass correction, which also moves the spring's and damping's share: the correction's
//! matrix holds them, `dt D + dt^2 K`, and the armature.) A PID servo's integral term is explicit.

use super::bodies::{LinkBody, PhysicsBridge};
use crate::components::{ImplicitServo, Joint, JointKind, JointServo, JointState, JointTarget, LinkState, Robot};
use crate::forces::{ForceModelId, LinkWrench};
use bevy_ecs::prelude::{Entity, Query, ResMut};
use bevy_ecs::query::QueryData;
use glam::DVec3;
use nekton_gait::PdGains;
use nekton_hydro::Wrench;

/// Index of a revolute joint's angle in rapier's 6-DoF joint layout (its free axis is the joint
/// frame's x, angular).
const REVOLUTE_AXIS: usize = 3;

/// Adds a joint's torque to its child link and its reaction to the parent. The servo systems
/// call it robot by robot, each robot's joints in the order of its spec (not in the order the
/// ECS stores the joints, which changes with the components the world holds), so that a link
/// between several joints sums their torques in the same order in every world.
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

/// A servo's law for one step, split into what rapier integrates implicitly and an explicit
/// torque, from the state at the start of the step.
///
/// - Within the motor's limits: the spring `K_p` toward `q* -+ b` (the deadband `b` shifts the rest
///   toward the joint; within it there is no spring) and the damping `K_d`, implicit; explicit
///   `K_d qd* + tau_I + tau_ff`.
/// - Beyond them, the limit itself: `s tau_stall` explicit with `s` the demand's sign and, for a
///   motor with a no-load speed, its line's slope `tau_stall / omega_0` as an implicit damping, so
///   that the step applies `s tau_stall - (tau_stall / omega_0) qd_1` at its end-of-step rate, in
///   both quadrants. (Explicit, that slope is unstable on a light link once
///   `(tau_stall / omega_0) dt / I` passes 2, as the rower's fin's 2.4 does; and a braking torque
///   held at `tau_stall` for a whole step reverses a light link within it and throws it past the
///   no-load speed, by `tau_stall dt / I = 17.6 rad/s` on that fin.)
fn split(gains: &PdGains, state: &JointState, target: &JointTarget, integral: f64) -> (ImplicitServo, f64, bool) {
    let error = target.angle - state.angle;
    let proportional = gains.beyond_deadband(error);
    let predicted =
        gains.stiffness * proportional + gains.damping * (target.rate - state.rate) + integral + target.torque;
    let direction = if predicted < 0.0 { -1.0 } else { 1.0 };
    if predicted.abs() > gains.available_torque(direction, state.rate) {
        let damping = gains.no_load_speed.map_or(0.0, |omega_0| gains.max_torque / omega_0);
        return (ImplicitServo { stiffness: 0.0, rest: target.angle, damping }, direction * gains.max_torque, true);
    }
    let stiffness = if error.abs() < gains.deadband { 0.0 } else { gains.stiffness };
    let rest = target.angle - (error - proportional);
    let implicit = ImplicitServo { stiffness, rest, damping: gains.damping };
    (implicit, gains.damping * target.rate + integral + target.torque, false)
}

/// Actuate: every servo's spring, damping, rotor inertia and explicit torque for this step.
pub(crate) fn push_servos(
    mut bridge: ResMut<PhysicsBridge>,
    clock: bevy_ecs::prelude::Res<crate::water::SimClock>,
    robots: Query<&Robot>,
    mut joints: Query<(Entity, &Joint, &LinkBody, &JointServo, &JointTarget, &mut JointState)>,
    states: Query<&LinkState>,
    mut wrenches: Query<&mut LinkWrench>,
) {
    let dt = clock.dt;
    for &entity in robots.iter().flat_map(|r| &r.joints) {
        let Ok((child, joint, body, servo, target, mut state)) = joints.get_mut(entity) else { continue };
        let Some(axis) = world_axis(joint, &states) else { continue };
        let world = &mut bridge.partitions[body.partition].world;
        let Some(link) = world.multibody_joints.rigid_body_link(body.handle).copied() else { continue };
        let Some(multibody) = world.multibody_joints.get_multibody_mut(link.multibody) else { continue };
        let gains = servo.0;
        // The integral term is explicit (it changes slowly) and held within the torque limit.
        if gains.integral > 0.0 {
            let limit = gains.max_torque / gains.integral;
            let error = gains.beyond_deadband(target.angle - state.angle);
            state.error_integral = (state.error_integral + error * dt).clamp(-limit, limit);
        }
        let integral = gains.integral * state.error_integral;
        let (implicit, explicit, saturated) = split(&gains, &state, target, integral);
        let Some(mb_link) = multibody.link(link.id) else { continue };
        let dof = mb_link.assembly_id();
        multibody.damping_mut()[dof] = implicit.damping as f32;
        multibody.armature_mut()[dof] = gains.rotor_inertia as f32;
        let mb_link = multibody.link_mut(link.id).expect("the link exists");
        mb_link.joint.set_spring(REVOLUTE_AXIS, implicit.stiffness as f32, implicit.rest as f32);
        state.saturated = saturated;
        state.implicit = implicit;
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
}

/// Sync: every revolute joint's angle and rate as rapier holds them (the joint coordinate, not
/// wrapped), and the torque each servo's implicit part applied (none for a servo saturated
/// without a no-load speed).
pub(crate) fn write_back_joint_states(
    bridge: ResMut<PhysicsBridge>,
    clock: bevy_ecs::prelude::Res<crate::water::SimClock>,
    robots: Query<&Robot>,
    mut joints: Query<JointWriteBack>,
    states: Query<&LinkState>,
    mut wrenches: Query<&mut LinkWrench>,
) {
    for &entity in robots.iter().flat_map(|r| &r.joints) {
        let Ok(JointWriteBackItem { entity: child, joint, body, mut state, servo }) = joints.get_mut(entity) else {
            continue;
        };
        let JointKind::Revolute { .. } = joint.kind else { continue };
        let world = &bridge.partitions[body.partition].world;
        let Some(link) = world.multibody_joints.rigid_body_link(body.handle).copied() else { continue };
        let Some(multibody) = world.multibody_joints.get_multibody(link.multibody) else { continue };
        let Some(mb_link) = multibody.link(link.id) else { continue };
        let start = state.angle;
        state.angle = mb_link.joint.coords()[REVOLUTE_AXIS] as f64;
        state.rate = multibody.joint_velocity(mb_link)[0] as f64;
        let ImplicitServo { stiffness, rest, damping } = state.implicit;
        // Nothing implicit (no servo, or one saturated without a no-load speed): nothing to add.
        if servo.is_some() && (stiffness != 0.0 || damping != 0.0) {
            let integrated = start + clock.dt * state.rate;
            let implicit = stiffness * (rest - integrated) - damping * state.rate;
            state.torque += implicit;
            if let Some(axis) = world_axis(joint, &states) {
                add_pair(&mut wrenches, child, joint.parent, axis * implicit);
            }
        }
    }
}
