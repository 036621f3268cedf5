//! The shipped scenes a case runs (built into the library, so that `nekton validate` works from
//! any folder) and the steps of running them.

use crate::ValidateError;
use nekton_core::Engine;
use nekton_scene::{Assignment, LoadedScene, Registry, SceneSource, load_source_with};

/// Every scene a case runs: its path in the repository and its text.
const SCENES: [(&str, &str); 19] = [
    ("scenes/a1_sphere_release.ron", include_str!("../../../scenes/a1_sphere_release.ron")),
    ("scenes/a2_falling_sphere.ron", include_str!("../../../scenes/a2_falling_sphere.ron")),
    ("scenes/a3_pendulum.ron", include_str!("../../../scenes/a3_pendulum.ron")),
    ("scenes/a4_lamb_factors.ron", include_str!("../../../scenes/a4_lamb_factors.ron")),
    ("scenes/a5_spheroid_added_mass.ron", include_str!("../../../scenes/a5_spheroid_added_mass.ron")),
    ("scenes/a6_labriform_body.ron", include_str!("../../../scenes/a6_labriform_body.ron")),
    ("scenes/a7_cylinder_roll.ron", include_str!("../../../scenes/a7_cylinder_roll.ron")),
    ("scenes/a8_light_plate.ron", include_str!("../../../scenes/a8_light_plate.ron")),
    ("scenes/a9_lighthill_towed.ron", include_str!("../../../scenes/a9_lighthill_towed.ron")),
    ("scenes/a9_lighthill_towed_rig.ron", include_str!("../../../scenes/a9_lighthill_towed_rig.ron")),
    ("scenes/p000_three_link_fish.ron", include_str!("../../../scenes/p000_three_link_fish.ron")),
    ("scenes/p002_labriform_rower.ron", include_str!("../../../scenes/p002_labriform_rower.ron")),
    ("scenes/p003_anguilliform.ron", include_str!("../../../scenes/p003_anguilliform.ron")),
    ("scenes/p003_carangiform.ron", include_str!("../../../scenes/p003_carangiform.ron")),
    ("scenes/p003_combined.ron", include_str!("../../../scenes/p003_combined.ron")),
    ("scenes/p004_sealion.ron", include_str!("../../../scenes/p004_sealion.ron")),
    ("scenes/p004_sealion_pelvis.ron", include_str!("../../../scenes/p004_sealion_pelvis.ron")),
    ("scenes/p004_sealion_pitch_manoeuvre.ron", include_str!("../../../scenes/p004_sealion_pitch_manoeuvre.ron")),
    ("scenes/p004_sealion_yaw_manoeuvre.ron", include_str!("../../../scenes/p004_sealion_yaw_manoeuvre.ron")),
];

/// A shipped scene, with values set by path (`--set`'s assignments), read and built.
pub(crate) fn load(
    registry: &Registry,
    path: &'static str,
    sets: &[(&str, String)],
) -> Result<(LoadedScene, Engine), ValidateError> {
    let text = SCENES.iter().find(|(p, _)| *p == path).map(|(_, text)| *text).ok_or(ValidateError::NoScene { path })?;
    let assignments: Vec<Assignment> =
        sets.iter().map(|(p, v)| Assignment { path: (*p).to_owned(), value: v.clone() }).collect();
    let scene = load_source_with(&SceneSource::new(path, text), registry, &assignments)
        .map_err(|e| ValidateError::scene(path, &e))?;
    let engine = scene.build_engine().map_err(|e| ValidateError::scene(path, &e))?;
    Ok((scene, engine))
}

/// Steps `n` times; a divergence is the case's error.
pub(crate) fn steps(engine: &mut Engine, n: u64, path: &'static str) -> Result<(), ValidateError> {
    for _ in 0..n {
        engine.step().map_err(|e| ValidateError::Diverged { path, message: e.to_string() })?;
    }
    Ok(())
}

/// Runs a loaded scene for its duration.
pub(crate) fn run_through(scene: &LoadedScene, engine: &mut Engine, path: &'static str) -> Result<(), ValidateError> {
    steps(engine, (scene.duration / scene.settings.dt).round() as u64, path)
}

/// A shipped scene with values set, run for its duration.
pub(crate) fn run_scene(
    registry: &Registry,
    path: &'static str,
    sets: &[(&str, String)],
) -> Result<Engine, ValidateError> {
    let (scene, mut engine) = load(registry, path, sets)?;
    run_through(&scene, &mut engine, path)?;
    Ok(engine)
}
