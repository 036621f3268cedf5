//! The water on an imported robot: MuJoCo's own (the file's `<option>` water through MuJoCo's
//! models: the ellipsoid model on a geom with `fluidshape="ellipsoid"`, else the inertia-box
//! model) or Nekton's (added mass from each link's shape, the scene's drag laws, buoyancy).

use super::build::Imported;
use super::prepass::FileWater;
use crate::error::ImportError;
use crate::source::XmlFile;
use nekton_core::Water;
use nekton_hydro::Shape;
use nekton_hydro::mujoco_fluid::EllipsoidFluid;
use nekton_scene::inertia_box_force;

/// MuJoCo's water on every link: the file's `<option>` water must be the scene's (the scene's
/// water is the one the engine runs; a mismatch is refused rather than one of the two ignored).
/// No buoyancy and no added mass but the ellipsoid model's own, as in MuJoCo.
pub(crate) fn mujoco(
    imported: &mut Imported,
    file_water: &FileWater,
    scene: &Water,
    file: &XmlFile,
) -> Result<(), ImportError> {
    let FileWater { density, viscosity, wind, .. } = *file_water;
    let option = file_water.place.as_ref().map_or_else(|| format!("{} (no <option>)", file.name), ToString::to_string);
    if density != scene.density || viscosity != scene.viscosity || wind != scene.current {
        return Err(ImportError::File {
            file: file.name.clone(),
            reason: format!(
                "its water ({option}: density {density} kg/m^3, viscosity {viscosity} Pa s, wind ({}, {}, {}) m/s) is not \
                 the scene's (density {}, viscosity {}, current ({}, {}, {})): with `hydrodynamics: Mujoco` the forces \
                 are the file's water's, so write `water: (density: {density}, viscosity: {viscosity})` (and its \
                 current as the wind) in the scene",
                wind.x,
                wind.y,
                wind.z,
                scene.density,
                scene.viscosity,
                scene.current.x,
                scene.current.y,
                scene.current.z
            ),
        });
    }
    let body = &mut imported.body;
    if density == 0.0 && viscosity == 0.0 {
        body.warnings.push(format!("{option}: no density and no viscosity: MuJoCo's water puts no force on the robot"));
        body.origins.push(format!("water <- {option}: none (density and viscosity 0)"));
        return Ok(());
    }
    let mut boxes = Vec::new();
    let mut ellipsoids = Vec::new();
    for (link, fluid) in body.links.iter_mut().zip(&imported.fluids) {
        match fluid {
            Some((fluid, place)) => {
                let semi_axes = match link.shape {
                    Shape::Ellipsoid { semi_axes } => semi_axes,
                    Shape::Sphere { radius } => glam::DVec3::splat(radius),
                    _ => {
                        return Err(ImportError::at(
                            place,
                            "`fluidshape=\"ellipsoid\"` is imported on sphere and ellipsoid geoms only yet",
                        ));
                    }
                };
                let mut model = EllipsoidFluid::with_defaults(semi_axes);
                [model.blunt, model.slender, model.angular, model.kutta, model.magnus] = fluid.coefficients;
                link.fluid = Some(model);
                ellipsoids.push(format!("`{}` ({place})", link.name));
            }
            None => {
                link.extra_forces.push(inertia_box_force(link.mass, link.inertia));
                boxes.push(format!("`{}`", link.name));
            }
        }
    }
    let list = |links: &[String]| if links.is_empty() { "none".to_owned() } else { links.join(", ") };
    body.origins.push(format!(
        "water <- {option}: density {density}, viscosity {viscosity}; MuJoCo's inertia-box model on {}, its ellipsoid \
         model on {}; no buoyancy, no added mass",
        list(&boxes),
        list(&ellipsoids)
    ));
    Ok(())
}
