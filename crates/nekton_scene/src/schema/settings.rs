//! The world's settings from the scene file: water, gravity, step, pool, solver, duration and
//! recording rate.

use super::file::SceneFile;
use crate::checker::Checker;
use crate::checker::vec3;
use crate::error::SceneError;
use nekton_core::{EngineSettings, PoolSpec, Water, rules};

/// What the scene sets besides its robots.
pub(super) struct Settings {
    pub engine: EngineSettings,
    pub duration: f64,
    pub record_hz: Option<f64>,
    /// Settings that have no effect (a pool with contacts off).
    pub warnings: Vec<SceneError>,
}

/// The checked settings; `top` checks the file's top-level fields, `water` its `water` block.
pub(super) fn read(file: &SceneFile<'_>, top: &Checker<'_>, water: &Checker<'_>) -> Result<Settings, SceneError> {
    let field = |result: Result<f64, SceneError>| result.map_err(SceneError::unprefixed);
    let water = Water {
        density: water.rule("density", rules::bounded_positive(file.water.density, rules::MAX_DENSITY, "kg/m^3"))?,
        viscosity: water
            .rule("viscosity", rules::bounded_non_negative(file.water.viscosity, rules::MAX_VISCOSITY, "Pa s"))?,
        current: water.rule("current", rules::bounded_vector(vec3(file.water.current), rules::MAX_SPEED, "m/s"))?,
        gravity: field(top.rule("gravity", rules::bounded_non_negative(file.gravity, rules::MAX_GRAVITY, "m/s^2")))?,
    };
    let pool = match file.pool {
        Some(p) => {
            let size = top.finite_vec("pool", p.size).map_err(SceneError::unprefixed)?;
            if size.min_element() <= 0.0 {
                return Err(top.error("pool", format!("expected a positive pool size, got {:?}", p.size)).unprefixed());
            }
            Some(PoolSpec { size, walls: p.walls, lid: p.lid })
        }
        None => None,
    };
    let dt = top.rule("dt", rules::time_step(file.dt)).map_err(SceneError::unprefixed)?;
    let engine = EngineSettings {
        dt,
        water,
        solver_iterations: top
            .rule("solver.iterations", rules::solver_iterations(file.solver.iterations))
            .map_err(SceneError::unprefixed)?,
        max_speed: field(top.positive("solver", file.solver.max_speed))?,
        max_angular_speed: field(top.positive("solver", file.solver.max_angular_speed))?,
        pool,
        contacts: file.contacts.unwrap_or(pool.is_some()),
    };
    let duration = field(top.positive("duration", file.duration))?;
    top.rule("duration", rules::run_steps(duration, dt)).map_err(SceneError::unprefixed)?;
    let record_hz = match file.record_hz {
        Some(hz) => Some(top.rule("record_hz", rules::record_rate(hz, dt)).map_err(SceneError::unprefixed)?),
        None => None,
    };
    let mut warnings = Vec::new();
    if pool.is_some() && file.contacts == Some(false) {
        let message = "the pool has no effect with contacts off: its floor and walls are colliders only";
        warnings.push(top.error("pool", message).unprefixed());
    }
    Ok(Settings { engine, duration, record_hz, warnings })
}
