//! The `urdf` morphology: a robot read from a ROS URDF file, built as Nekton's own links and
//! joints. URDF has no water: the scene gives it (`hydrodynamics`, Nekton's by default: each
//! link's shape's added mass and buoyancy, the drag laws given) and the servos that drive its
//! joints (URDF has no actuators).
//!
//! ```ron
//! (name: "snake", morphology: "urdf", mount: Planar,
//!  params: (file: "assets/snake.urdf", servo: (stiffness: 2.0, damping: 0.05, max_torque: 2.0),
//!           hydrodynamics: Nekton(drag: [Quadratic(cd: (0.1, 1.0, 1.0))], implicit_drag: true))),
//! ```
//!
//! The file is parsed by urdf-rs and, for each element's line (urdf-rs keeps none), by a pass of
//! our own over the same text with roxmltree.

mod build;

use crate::{Hydrodynamics, nekton_water, source};
use nekton_scene::Checker;
use nekton_scene::prelude::*;
use serde::Deserialize;

/// The `urdf` morphology.
pub struct Urdf;

/// The robot's parameters.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct UrdfParams {
    /// The URDF file, relative to the scene's folder.
    file: String,
    /// The servo on every revolute and continuous joint (none: the joints turn freely); a joint's
    /// `<limit effort>` lowers its torque limit.
    #[serde(default)]
    servo: Option<ServoSpec>,
    /// Whose water acts on it (default: Nekton's, without drag).
    #[serde(default)]
    hydrodynamics: Option<Hydrodynamics>,
}

impl Morphology for Urdf {
    fn name(&self) -> &str {
        "urdf"
    }

    fn description(&self) -> &str {
        "a robot imported from a ROS URDF file (params: file, servo, hydrodynamics)"
    }

    fn build(&self, params: &RawValue, ctx: &PluginContext<'_>) -> Result<RobotBody, SceneError> {
        let p: UrdfParams = ctx.source.parse(params)?;
        let c = ctx.checker(params);
        let located = |e: crate::ImportError| c.error("file", e.to_string());
        let servo = p.servo.map(|s| s.check(&c, "servo")).transpose()?;
        let file = source::read(&ctx.source.path, &p.file).map_err(located)?;
        let places = build::places(&file).map_err(located)?;
        let robot = urdf_rs::read_from_string(&file.text).map_err(|e| {
            located(crate::ImportError::Parser { file: file.name.clone(), place: None, message: e.to_string() })
        })?;
        let mut body = build::build(&places, &robot, servo).map_err(located)?;
        match p.hydrodynamics.unwrap_or(Hydrodynamics::Nekton { drag: Vec::new(), implicit_drag: false }) {
            Hydrodynamics::Mujoco => {
                for link in &mut body.links {
                    link.extra_forces.push(inertia_box_force(link.mass, link.inertia));
                }
                body.origins.push("water <- the scene (hydrodynamics: Mujoco): MuJoCo's inertia-box model on every link; no buoyancy, no added mass".to_owned());
            }
            Hydrodynamics::Nekton { drag, implicit_drag } => {
                let checker = Checker::new(ctx.source, params, format!("{}.hydrodynamics", ctx.path));
                nekton_water(&mut body, &drag, implicit_drag, &checker, ctx.water.density)?;
            }
        }
        Ok(body)
    }
}
