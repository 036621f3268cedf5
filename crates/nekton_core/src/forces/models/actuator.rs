//! The actuators' torques: a servo's torque pair on its joint's child and parent links, a towing
//! carriage's force and torque. They are computed where the servos and the carriage are, in the
//! Actuate set and after rapier's step (`bridge/servo.rs`, `bridge/carriage.rs`), and added to
//! this model's entry there; this module is the model's table row and what `inspect` shows.

use super::super::builtin::{Builtin, LinkInput};
use crate::components::JointServo;
use crate::extensions::Extensions;
use crate::forces::{ForceModelInfo, ModelParameters, Parameter};
use bevy_ecs::prelude::EntityWorldMut;

/// The model's name in the table.
pub(crate) const NAME: &str = "actuator";

/// The model.
pub(crate) const MODEL: Builtin = Builtin { name: NAME, info, systems, attach };

fn info() -> ForceModelInfo {
    ForceModelInfo::new(NAME, [90, 90, 110], true, "servo torques on a joint's child and parent links")
        .with_parameters_of::<JointServo>()
}

/// None in the Hydro set: the servos add their torques in Actuate.
fn systems(_: &mut Extensions) {}

/// Listed on no link by its spec: a servo's torques land on its links' entries all the same.
fn attach(_: &LinkInput<'_>, _: &mut EntityWorldMut<'_>) -> bool {
    false
}

impl ModelParameters for JointServo {
    fn parameters(&self) -> Vec<Parameter> {
        let g = self.0;
        vec![
            Parameter::number("stiffness", g.stiffness, "N m/rad"),
            Parameter::number("damping", g.damping, "N m s/rad"),
            Parameter::number("max torque", g.max_torque, "N m"),
            Parameter::number("integral", g.integral, "N m/(rad s)"),
            match g.no_load_speed {
                Some(speed) => Parameter::number("no-load speed", speed, "rad/s"),
                None => Parameter::text("no-load speed", "none (torque limit only)"),
            },
            Parameter::number("rotor inertia", g.rotor_inertia, "kg m^2"),
            Parameter::number("deadband", g.deadband, "rad"),
        ]
    }
}
