//! The world's settings from the scene file: water, gravity, step, pool, solver, duration and
//! recording rate.

use super::file::SceneFile;
use crate::checker::Checker;
use crate::checker::vec3;
use crate::error::{Collected, SceneError};
use nekton_core::{EngineSettings, PoolSpec, Water, rules};

/// What the scene sets besides its robots.
pub(super) struct Settings {
    pub engine: EngineSettings,
    pub duration: f64,
    pub record_hz: Option<f64>,
    /// Settings that have no effect (a pool with contacts off).
    pub warnings: Vec<SceneError>,
}

/// The checked settings, every one of their errors reported at once; `top` checks the file's
/// top-level fields, `water` its `water` block.
pub(super) fn read(file: &SceneFile<'_>, top: &Checker<'_>, water: &Checker<'_>) -> Result<Settings, SceneError> {
    let mut errors = Collected::new();
    let at_top = |key: &str, result| at(top, key, result);
    let density =
        errors.take(water.rule("density", rules::bounded_positive(file.water.density, rules::MAX_DENSITY, "kg/m^3")));
    let viscosity = errors
        .take(water.rule("viscosity", rules::bounded_non_negative(file.water.viscosity, rules::MAX_VISCOSITY, "Pa s")));
    let current =
        errors.take(water.rule("current", rules::bounded_vector(vec3(file.water.current), rules::MAX_SPEED, "m/s")));
    let gravity =
        errors.take(at_top("gravity", rules::bounded_non_negative(file.gravity, rules::MAX_GRAVITY, "m/s^2")));
    let pool = match file.pool {
        Some(p) => {
            let size = errors.take(top.finite_vec("pool", p.size).map_err(SceneError::unprefixed));
            match size {
                Some(size) if size.min_element() <= 0.0 => {
                    let message = format!("expected a positive pool size, got {:?}", p.size);
                    errors.take::<()>(Err(top.error("pool", message).unprefixed()));
                    None
                }
                Some(size) => Some(PoolSpec { size, walls: p.walls, lid: p.lid }),
                None => None,
            }
        }
        None => None,
    };
    let dt = errors.take(at_top("dt", rules::time_step(file.dt)));
    let solver_iterations = errors.take(
        top.rule("solver.iterations", rules::solver_iterations(file.solver.iterations)).map_err(SceneError::unprefixed),
    );
    let max_speed = errors.take(at_top("solver", rules::positive(file.solver.max_speed)));
    let max_angular_speed = errors.take(at_top("solver", rules::positive(file.solver.max_angular_speed)));
    let duration = errors.take(at_top("duration", rules::positive(file.duration)));
    if let (Some(duration), Some(dt)) = (duration, dt) {
        errors.take(at(top, "duration", rules::run_steps(duration, dt)));
    }
    let record_hz = match (file.record_hz, dt) {
        (Some(hz), Some(dt)) => errors.take(at_top("record_hz", rules::record_rate(hz, dt))),
        _ => None,
    };
    let mut warnings = Vec::new();
    if pool.is_some() && file.contacts == Some(false) {
        let message = "the pool has no effect with contacts off: its floor and walls are colliders only";
        warnings.push(top.error("pool", message).unprefixed());
    }
    errors.finish()?;
    let (Some(dt), Some(density), Some(viscosity), Some(current), Some(gravity)) =
        (dt, density, viscosity, current, gravity)
    else {
        return Err(top.error("", "a setting was left unchecked (a bug: please report it)"));
    };
    let (Some(solver_iterations), Some(max_speed), Some(max_angular_speed), Some(duration)) =
        (solver_iterations, max_speed, max_angular_speed, duration)
    else {
        return Err(top.error("", "a setting was left unchecked (a bug: please report it)"));
    };
    let engine = EngineSettings {
        dt,
        water: Water { density, viscosity, current, gravity },
        solver_iterations,
        max_speed,
        max_angular_speed,
        pool,
        contacts: file.contacts.unwrap_or(pool.is_some()),
        // How a run is stepped, not what it simulates: the command line's to choose.
        threads: 1,
    };
    Ok(Settings { engine, duration, record_hz, warnings })
}

/// A top-level field's rule, its error without the leading `.` of its path.
fn at<T>(top: &Checker<'_>, key: &str, result: Result<T, nekton_core::Problem>) -> Result<T, SceneError> {
    top.rule(key, result).map_err(SceneError::unprefixed)
}
