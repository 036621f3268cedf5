//! What a front end changes between steps: joint targets and torques, loads, gait parameters.

use super::layout::{JointId, LinkId, RobotId};
use super::{Simulation, SimulationError};
use glam::DVec3;
use nekton_core::{ForceModelId, GaitParameter, HeldCommand, HeldLoad, JointServo, LinkModels, rules};

impl Simulation {
    /// Holds `joint` at target `angle` (rad) and `rate` (rad/s) from the next step on, in place
    /// of what the gait asks, until [`Self::release_joint`] or a reset. Its servo follows the
    /// target with its own gains and limits.
    ///
    /// # Errors
    /// A joint without a servo, or a value that is not finite or beyond a full turn (a rate
    /// beyond the fastest motor).
    pub fn hold_joint_target(&mut self, joint: JointId, angle: f64, rate: f64) -> Result<(), SimulationError> {
        let what = |field: &str, s: &Self| format!("{}: target {field}", s.joint_label(joint));
        rules::bounded(angle, rules::MAX_ANGLE_DEG.to_radians(), "rad")
            .map_err(|problem| SimulationError::Value { what: what("angle", self), problem })?;
        rules::bounded(rate, rules::MAX_JOINT_SPEED, "rad/s")
            .map_err(|problem| SimulationError::Value { what: what("rate", self), problem })?;
        self.held_command(joint, |held| held.target = Some((angle, rate)))
    }

    /// Holds `joint`'s feed-forward torque (N m) from the next step on, in place of the
    /// controller's, until [`Self::release_joint`] or a reset. On a servo of zero stiffness and
    /// damping it is the joint's torque, clamped at the servo's `max_torque` (a `motor`).
    ///
    /// # Errors
    /// A joint without a servo, or a torque that is not finite or beyond the largest servo's.
    pub fn hold_joint_torque(&mut self, joint: JointId, torque: f64) -> Result<(), SimulationError> {
        rules::bounded(torque, rules::MAX_GAIN, "N m").map_err(|problem| SimulationError::Value {
            what: format!("{}: torque", self.joint_label(joint)),
            problem,
        })?;
        self.held_command(joint, |held| held.torque = Some(torque))
    }

    /// Gives `joint` back to its gait and controller.
    pub fn release_joint(&mut self, joint: JointId) {
        let entity = self.joint_entity(joint);
        self.engine.world_mut().entity_mut(entity).remove::<HeldCommand>();
    }

    /// Changes the held command of a servoed joint.
    fn held_command(&mut self, joint: JointId, change: impl FnOnce(&mut HeldCommand)) -> Result<(), SimulationError> {
        let entity = self.joint_entity(joint);
        let world = self.engine.world_mut();
        if !world.entity(entity).contains::<JointServo>() {
            return Err(SimulationError::Refused(format!(
                "{} has no servo: a held target or torque acts through one (give the joint a `servo`)",
                self.joint_label(joint)
            )));
        }
        let mut entity = world.entity_mut(entity);
        match entity.get_mut::<HeldCommand>() {
            Some(mut held) => change(&mut held),
            None => {
                let mut held = HeldCommand::default();
                change(&mut held);
                entity.insert(held);
            }
        }
        Ok(())
    }

    /// Holds a load on `link` (world frame, at its centre of mass) from the next step on, in
    /// its `applied` entry beside the scene's own loads, until [`Self::release_load`] or a reset.
    ///
    /// # Errors
    /// A component that is not finite or beyond the largest load.
    pub fn hold_load(&mut self, link: LinkId, force: DVec3, torque: DVec3) -> Result<(), SimulationError> {
        for (field, value, unit) in [("force", force, "N"), ("torque", torque, "N m")] {
            rules::bounded_vector(value, rules::MAX_LOAD, unit).map_err(|problem| SimulationError::Value {
                what: format!("{}: load {field}", self.link_label(link)),
                problem,
            })?;
        }
        let entity = self.link_entity(link);
        let mut entity = self.engine.world_mut().entity_mut(entity);
        entity.insert(HeldLoad { force, torque });
        if let Some(mut models) = entity.get_mut::<LinkModels>() {
            models.attach(ForceModelId::APPLIED);
        }
        Ok(())
    }

    /// Takes the held load off `link`.
    pub fn release_load(&mut self, link: LinkId) {
        let entity = self.link_entity(link);
        self.engine.world_mut().entity_mut(entity).remove::<HeldLoad>();
    }

    /// Sets a parameter of `robot`'s gait from the next step on (every part of the gait that has
    /// it: see [`nekton_core::Gait::set`]), until a reset.
    ///
    /// # Errors
    /// A robot without a gait, a gait without the parameter, a value out of range.
    pub fn set_gait(&mut self, robot: RobotId, parameter: GaitParameter, value: f64) -> Result<(), SimulationError> {
        let dt = self.engine.dt();
        let (entity, name) = self.robot_entity(robot);
        let name = name.to_owned();
        let Some(gait) = self.engine.gait_mut(entity) else {
            return Err(SimulationError::Refused(format!("robot `{name}` has no gait")));
        };
        let parts = gait.set(parameter, value, dt).map_err(|problem| SimulationError::Value {
            what: format!("robot `{name}`: gait {}", parameter.name()),
            problem,
        })?;
        if parts == 0 {
            return Err(SimulationError::Refused(format!(
                "robot `{name}`: its gait has no {} (tables and a plugin's gait have none)",
                parameter.name()
            )));
        }
        Ok(())
    }
}
