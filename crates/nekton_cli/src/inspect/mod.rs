//! `nekton check` and `nekton inspect`.

mod args;

pub use args::SceneArg;

use crate::CliError;
use nekton_core::{ForceModels, LinkReport, Parameter, ParameterValue};
use nekton_hydro::Shape;
use nekton_scene::{LoadedScene, Registry, load_scene_with};

fn load_and_build(
    args: &SceneArg,
    registry: &Registry,
) -> Result<(LoadedScene, Vec<LinkReport>, ForceModels), CliError> {
    let scene = load_scene_with(&args.scene.to_string_lossy(), registry, &args.set).map_err(CliError::bad_input)?;
    let engine = scene.build_engine().map_err(CliError::bad_input)?;
    crate::warn(&scene.warnings, args.deny_warnings)?;
    let reports = engine.link_reports();
    Ok((scene, reports, engine.force_models().clone()))
}

/// `nekton check`: the scene loads and every robot builds.
pub(crate) fn check(args: &SceneArg, registry: &Registry) -> Result<(), CliError> {
    let (scene, links, _) = load_and_build(args, registry)?;
    out!(
        "{}: valid (scene version {}, {} robots, {} links, dt {} s, duration {} s)",
        args.scene.display(),
        nekton_scene::SCHEMA_VERSION,
        scene.robots.len(),
        links.len(),
        scene.settings.dt,
        scene.duration
    );
    Ok(())
}

fn shape_text(shape: &Shape) -> String {
    match *shape {
        Shape::Sphere { radius } => format!("sphere r = {radius} m"),
        Shape::Ellipsoid { semi_axes: r } => format!("ellipsoid semi-axes ({}, {}, {}) m", r.x, r.y, r.z),
        Shape::Box { half_extents: h } => format!("box half-extents ({}, {}, {}) m", h.x, h.y, h.z),
        Shape::Cylinder { radius, length } => format!("cylinder r = {radius} m, length {length} m (along x)"),
        Shape::Capsule { radius, length } => format!("capsule r = {radius} m, length {length} m (along x)"),
        Shape::Plate { chord, span, thickness } => {
            format!("plate chord {chord} m (x), span {span} m (z), thickness {thickness} m (normal y)")
        }
    }
}

/// `name = value unit`.
fn parameter_text(p: &Parameter) -> String {
    let with_unit = |text: String, unit: &str| if unit.is_empty() { text } else { format!("{text} {unit}") };
    let value = match &p.value {
        ParameterValue::Number(v, unit) => with_unit(format!("{v}"), unit),
        ParameterValue::Vector(v, unit) => with_unit(triple(*v), unit),
        ParameterValue::Text(t) => t.clone(),
    };
    format!("{} = {value}", p.name)
}

fn triple(v: glam::DVec3) -> String {
    format!("({:.6e}, {:.6e}, {:.6e})", v.x, v.y, v.z)
}

/// `nekton inspect`: per link, what the engine built.
pub(crate) fn inspect(args: &SceneArg, registry: &Registry) -> Result<(), CliError> {
    let (scene, links, table) = load_and_build(args, registry)?;
    out!(
        "scene {} : water density {} kg/m^3, viscosity {} Pa s",
        args.scene.display(),
        scene.settings.water.density,
        scene.settings.water.viscosity
    );
    for (robot, origins) in scene.robots.iter().zip(&scene.origins).filter(|(_, o)| !o.is_empty()) {
        out!("\n{} ({}): built from", robot.name, robot.morphology);
        for line in origins {
            out!("  {line}");
        }
    }
    out!(
        "\nall vectors in the link's body frame (x along the link, head-ward; y left; z up), about its centre of mass"
    );
    for l in &links {
        out!("\n{} / {}", l.robot, l.link);
        out!("  shape                {}", shape_text(&l.shape));
        out!("  mass                 {:.6} kg", l.mass);
        out!("  inertia              {} kg m^2", triple(l.inertia));
        out!("  added mass basis     {}", l.added_mass_basis);
        out!("  added mass M11 diag  {} kg", triple(l.added_mass.translational));
        out!("  added mass M22 diag  {} kg m^2", triple(l.added_mass.rotational));
        let c = l.added_mass.coupling;
        if c != glam::DMat3::ZERO {
            // Rows of M12: the impulse along x, y, z that a unit rotation about x, y, z makes.
            out!(
                "  added mass M12 rows  {} / {} / {} kg m (implicit in joint space)",
                triple(c.row(0)),
                triple(c.row(1)),
                triple(c.row(2))
            );
        }
        out!(
            "  isotropic part       {:.6e} kg in rapier's mass; anisotropic rest {} kg implicit in joint space",
            l.added_mass.isotropic_mass(),
            triple(l.added_mass.anisotropic_rest())
        );
        out!("  rapier mass          {:.6} kg (true + isotropic added)", l.rapier_mass);
        out!("  rapier inertia       {} kg m^2 (own + added)", triple(l.rapier_inertia));
        out!(
            "  volume               {:.6e} m^3 (buoyancy {:.6} N)",
            l.volume,
            l.volume * scene.settings.water.density * scene.settings.water.gravity
        );
        out!("  centre of buoyancy   {} m from the centre of mass", triple(l.buoyancy_offset));
        if l.prescribed {
            out!("  motion               prescribed (kinematic): forces are measured, not applied");
        }
        out!("  force models");
        for model in &l.models {
            out!("    {:<18} {}", model.name, table.info(model.id).description);
            for p in &model.parameters {
                out!("      {}", parameter_text(p));
            }
        }
    }
    Ok(())
}
