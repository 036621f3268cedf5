//! The shipped scenes a case runs (built into the library, so that `nekton validate` works from
//! any folder) and the steps of running them.

use crate::ValidateError;
use nekton_run::Simulation;
use nekton_scene::{Assignment, Registry, SceneSource};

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
) -> Result<Simulation, ValidateError> {
    let text = SCENES.iter().find(|(p, _)| *p == path).map(|(_, text)| *text).ok_or(ValidateError::NoScene { path })?;
    let assignments: Vec<Assignment> =
        sets.iter().map(|(p, v)| Assignment { path: (*p).to_owned(), value: v.clone() }).collect();
    Simulation::from_source(&SceneSource::new(path, text), registry, &assignments)
        .map_err(|e| ValidateError::scene(path, &e))
}

/// Steps `n` times; a divergence is the case's error.
pub(crate) fn steps(sim: &mut Simulation, n: u64, path: &'static str) -> Result<(), ValidateError> {
    sim.step(n).map_err(|e| ValidateError::Diverged { path, message: e.to_string() })
}

/// Runs a loaded scene for its duration.
pub(crate) fn run_through(sim: &mut Simulation, path: &'static str) -> Result<(), ValidateError> {
    steps(sim, sim.scene_steps(), path)
}

/// A shipped scene with values set, run for its duration.
pub(crate) fn run_scene(
    registry: &Registry,
    path: &'static str,
    sets: &[(&str, String)],
) -> Result<Simulation, ValidateError> {
    let mut sim = load(registry, path, sets)?;
    run_through(&mut sim, path)?;
    Ok(sim)
}
