//! The `mjcf` morphology: a robot read from a MuJoCo MJCF file, built as Nekton's own links and
//! joints.
//!
//! ```ron
//! (name: "swimmer", morphology: "mjcf",
//!  params: (file: "assets/swimmer.xml", root: "torso", hydrodynamics: Mujoco)),
//! ```
//!
//! The file is parsed by mjcf-rs (the parser under rapier3d-mjcf: default classes and
//! `childclass` applied, angles in radians) and, for what mjcf-rs does not keep (lines, the
//! `<option>` water, `fluidshape`), by a pass of our own over the same text with roxmltree.

mod build;
mod geometry;
mod prepass;
mod water;

use crate::error::ImportError;
use crate::{Hydrodynamics, nekton_water, source, xml};
use nekton_scene::Checker;
use nekton_scene::prelude::*;
use serde::Deserialize;

/// The `mjcf` morphology.
pub struct Mjcf;

/// The robot's parameters.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MjcfParams {
    /// The MJCF file, relative to the scene's folder.
    file: String,
    /// The robot's root body (default: the file's only top-level body).
    #[serde(default)]
    root: Option<String>,
    /// Whose water acts on it.
    #[serde(default)]
    hydrodynamics: Hydrodynamics,
}

impl Morphology for Mjcf {
    fn name(&self) -> &str {
        "mjcf"
    }

    fn description(&self) -> &str {
        "a robot imported from a MuJoCo MJCF file (params: file, root, hydrodynamics)"
    }

    fn build(&self, params: &RawValue, ctx: &PluginContext<'_>) -> Result<RobotBody, SceneError> {
        let p: MjcfParams = ctx.source.parse(params)?;
        let c = ctx.checker(params);
        let located = |e: ImportError| c.error("file", e.to_string());
        let file = source::read(&ctx.source.path, &p.file).map_err(located)?;
        let places = prepass::read(&file).map_err(located)?;
        let model = mjcf_rs::Model::from_str(&file.text, &file.folder).map_err(|e| located(parser_error(&file, &e)))?;
        let mut imported = build::build(&file, &places, &model, p.root.as_deref()).map_err(located)?;
        match &p.hydrodynamics {
            Hydrodynamics::Mujoco => water::mujoco(&mut imported, &places.water, &ctx.water, &file).map_err(located)?,
            Hydrodynamics::Nekton { drag, implicit_drag } => {
                let unused = |what: &str| format!("{what}: not used (hydrodynamics: Nekton, the scene's water)");
                for (_, place) in imported.fluids.iter().flatten() {
                    imported.body.warnings.push(unused(&format!("{place}: `fluidshape`")));
                }
                let water = &places.water;
                let scene_water = (ctx.water.density, ctx.water.viscosity, ctx.water.current);
                if let Some(option) = &water.place
                    && (water.density, water.viscosity, water.wind) != scene_water
                {
                    imported.body.warnings.push(unused(&format!(
                        "{option}: the file's water (density {}, viscosity {}), not the scene's",
                        water.density, water.viscosity
                    )));
                }
                let checker = Checker::new(ctx.source, params, format!("{}.hydrodynamics", ctx.path));
                nekton_water(&mut imported.body, drag, *implicit_drag, &checker, ctx.water.density)?;
            }
        }
        Ok(imported.body)
    }
}

/// mjcf-rs's error, placed at the first element it names.
fn parser_error(file: &source::XmlFile, error: &mjcf_rs::ParseError) -> ImportError {
    use mjcf_rs::ParseError as E;
    let place = match error {
        E::BadAttribute { tag, attr, .. } => xml::find(file, tag, Some(attr), None),
        E::BadAttributeValue { tag, attr, value, .. } => xml::find(file, tag, Some(attr), Some(value)),
        E::UnknownClass { tag, class } => xml::find(file, tag, Some("class"), Some(class)),
        _ => None,
    };
    ImportError::Parser { file: file.name.clone(), place, message: error.to_string() }
}
