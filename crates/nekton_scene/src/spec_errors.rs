//! The engine's validation errors ([`SpecError`]) located in the scene file: a link's or joint's
//! error at its entry's field where the morphology read it from one (`chain`), at the robot's
//! parameter block otherwise, and the robot's own fields at theirs.

use crate::checker::Checker;
use crate::error::SceneError;
use crate::located::SceneSource;
use crate::morphology::{EntrySource, RobotBody};
use nekton_core::{SpecError, SpecPlace};
use ron::value::RawValue;

/// Where a robot is written: its entry, its field path and its parameter block.
pub(crate) struct RobotSource<'s> {
    pub source: &'s SceneSource,
    pub entry: &'s RawValue,
    pub path: &'s str,
    pub params: &'s RawValue,
}

/// The error of an entry: at its field, under its path.
fn at_entry(source: &SceneSource, entry: &EntrySource, field: &str, message: String) -> Option<SceneError> {
    let text = source.text.get(entry.offset..entry.offset + entry.len)?;
    let raw = RawValue::from_ron(text).ok()?;
    Some(Checker::new(source, raw, entry.path.clone()).error(field, message))
}

/// The error located in the file.
pub(crate) fn locate(error: &SpecError, robot: &RobotSource<'_>, body: &RobotBody) -> SceneError {
    let message = error.problem.to_string();
    let entry_or_params = |sources: &[Option<EntrySource>], index: usize, kind: &str, name: &str| {
        sources
            .get(index)
            .and_then(Option::as_ref)
            .and_then(|entry| at_entry(robot.source, entry, &error.field, message.clone()))
            .unwrap_or_else(|| {
                // A link or joint a plugin built: named by kind and name, at its parameter block.
                Checker::new(robot.source, robot.params, format!("{}.{kind}[{name}]", robot.path))
                    .error(&error.field, message.clone())
            })
    };
    // A robot's own field, at its key in the robot's entry (or the entry's start when the file
    // leaves it at its default).
    let on_robot = |key: &str, field: String| SceneError::Invalid {
        location: robot.source.field_location(robot.entry, key),
        field: format!("{}.{field}", robot.path),
        message: message.clone(),
    };
    match &error.place {
        SpecPlace::Link { index, name } => entry_or_params(&body.link_sources, *index, "links", name),
        SpecPlace::Joint { index, name } => entry_or_params(&body.joint_sources, *index, "joints", name),
        SpecPlace::Robot => match error.field.as_str() {
            "position" | "rotation" | "velocity" => on_robot("pose", format!("pose.{}", error.field)),
            "links" => on_robot("params", "params".to_owned()),
            // `mount_armature[1]` is at the key `mount_armature`.
            other => on_robot(other.split('[').next().unwrap_or(other), other.to_owned()),
        },
        SpecPlace::Mount => on_robot("mount", format!("mount.{}", error.field)),
        SpecPlace::Load { index } => on_robot("loads", format!("loads[{index}].{}", error.field)),
        SpecPlace::Deployment => on_robot("gait", format!("gait.{}", error.field)),
        SpecPlace::Metrics => on_robot("metrics", format!("metrics.{}", error.field)),
    }
}
