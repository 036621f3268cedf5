//! Robots imported from the files labs already have, built as Nekton's own links and joints so
//! that everything downstream (added mass, recording, sweeps, calibration, Python) works on them
//! unchanged: the `mjcf` morphology (MuJoCo's MJCF) and the `urdf` morphology (ROS's URDF).
//! `docs/import.md` lists every element and attribute each reads, and every one it refuses.

mod axes;
mod error;
mod mjcf;
mod source;
mod urdf;
mod xml;

pub use error::{ImportError, Place};
pub use mjcf::Mjcf;
pub use urdf::Urdf;

use nekton_scene::prelude::*;
use nekton_scene::{Checker, DragSpec, drag_laws};
use serde::Deserialize;

/// Whose water acts on an imported robot.
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(crate) enum Hydrodynamics {
    /// MuJoCo's: an MJCF file's `<option>` water through its ellipsoid and inertia-box models; on
    /// a URDF robot (whose file has no water), the inertia-box model on every link in the scene's
    /// water.
    #[default]
    Mujoco,
    /// Nekton's: each link's shape's added mass (implicit), buoyancy of its volume, and these drag
    /// laws on every link (their areas each link's own).
    Nekton {
        /// Drag laws, as a chain link's `drag`.
        #[serde(default)]
        drag: Vec<DragSpec>,
        /// The linearised implicit factor on them.
        #[serde(default)]
        implicit_drag: bool,
    },
}

/// The plugin: registers the `mjcf` and `urdf` morphologies.
pub struct ImportPlugin;

impl Plugin for ImportPlugin {
    fn name(&self) -> &str {
        "import"
    }

    fn build(&self, registry: &mut Registry) -> Result<(), RegistryError> {
        registry.register_morphology(Mjcf)?;
        registry.register_morphology(Urdf)?;
        Ok(())
    }
}

/// Nekton's water on every link: the shape's added mass, its volume's buoyancy, the drag laws.
pub(crate) fn nekton_water(
    body: &mut RobotBody,
    drag: &[DragSpec],
    implicit: bool,
    checker: &Checker<'_>,
    rho: f64,
) -> Result<(), SceneError> {
    for link in &mut body.links {
        link.added_mass = added_mass::for_shape(rho, &link.shape);
        link.added_mass_basis = "general-ellipsoid integrals on the shape's enclosing ellipsoid".to_owned();
        link.volume = link.shape.volume();
        link.drag = drag_laws(drag, checker, &link.shape, rho)?;
        link.implicit_drag = implicit;
    }
    body.origins.push(format!(
        "water <- the scene (hydrodynamics: Nekton): each link's shape's added mass and volume, {} drag law(s){}",
        drag.len(),
        if implicit { ", implicit" } else { "" }
    ));
    Ok(())
}
