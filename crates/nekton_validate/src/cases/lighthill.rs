//! Case A9: Lighthill's small-amplitude thrust and power on a towed body (docs/validation.md A9):
//! `T = m H^2 k^2 (c^2 - U^2) / 4 = 0.014883 N`, `P = m U H^2 w (w - U k) / 2 = 0.0059532 W`,
//! `U T / P = (1 + U / c) / 2 = 0.75`, with every link's motion prescribed, and again on a towing
//! rig, the links dynamic.

use crate::run::{load, steps};
use crate::{Band, Check, ValidateError};
use glam::DVec3;
use nekton_core::{Engine, ForceModelId, LinkState};
use nekton_scene::Registry;

/// The tow speed of both scenes, m/s.
const U: f64 = 0.3;
/// The wave's period in both scenes, s.
const PERIOD: f64 = 0.5;

fn missing(what: String) -> ValidateError {
    ValidateError::Missing { what }
}

fn states(e: &Engine, robot: &str, names: &[String]) -> Result<Vec<LinkState>, ValidateError> {
    names.iter().map(|n| e.link_state(robot, n).ok_or_else(|| missing(format!("link `{robot}.{n}`")))).collect()
}

/// The water's forces on every link over the last step: the mean forward force and the mean rate
/// of work of the body on the water in the tow's frame, `-(F . (v - U e_x) + tau . w)`, with the
/// velocities `v(before, after)`.
fn water_work(
    e: &Engine,
    robot: &str,
    names: &[String],
    velocities: impl Fn(usize) -> (DVec3, DVec3),
) -> Result<(f64, f64), ValidateError> {
    let (mut thrust, mut power) = (0.0, 0.0);
    for (i, name) in names.iter().enumerate() {
        let w = e.link_wrench(robot, name).ok_or_else(|| missing(format!("the wrench of `{robot}.{name}`")))?;
        let water = w.of(ForceModelId::ADDED_MASS) + w.of(ForceModelId::REACTIVE);
        let (v, omega) = velocities(i);
        thrust += water.force.x;
        power -= water.force.dot(v - DVec3::new(U, 0.0, 0.0)) + water.torque.dot(omega);
    }
    Ok((thrust, power))
}

/// A9, prescribed: one cycle of settling, then the means over three.
fn prescribed(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    let path = "scenes/a9_lighthill_towed.ron";
    let mut e = load(registry, path, &[])?;
    let names: Vec<String> = e.link_reports().into_iter().map(|r| r.link).collect();
    let dt = e.dt();
    steps(&mut e, (PERIOD / dt).round() as u64, path)?;
    let cycles = (3.0 * PERIOD / dt).round() as u64;
    let (mut thrust, mut power) = (0.0, 0.0);
    for _ in 0..cycles {
        let before = states(&e, "towed", &names)?;
        steps(&mut e, 1, path)?;
        let (t, p) = water_work(&e, "towed", &names, |i| {
            (before[i].linear_velocity.as_dvec3(), before[i].angular_velocity.as_dvec3())
        })?;
        thrust += t;
        power += p;
    }
    let (thrust, power) = (thrust / cycles as f64, power / cycles as f64);
    Ok(vec![
        Check::new("A9", "prescribed: mean thrust, N", 0.01488, thrust, Band::Relative(0.05)),
        Check::new("A9", "prescribed: mean power, W", 0.005953, power, Band::Relative(0.05)),
        Check::new("A9", "prescribed: Froude efficiency U T / P", 0.75, U * thrust / power, Band::Relative(0.05)),
    ])
}

/// A9 on the towing rig: the same means with each step's mean velocity, the tow force, the
/// carriage's lag behind its sway target and the summary's tow force.
fn rig(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    let path = "scenes/a9_lighthill_towed_rig.ron";
    let mut e = load(registry, path, &[])?;
    let names: Vec<String> = (1..=40).map(|i| format!("l{i}")).collect();
    let dt = e.dt();
    steps(&mut e, (PERIOD / dt).round() as u64, path)?;
    let cycles = (3.0 * PERIOD / dt).round() as u64;
    let (mut thrust, mut power, mut tow, mut lag) = (0.0, 0.0, 0.0, 0.0_f64);
    for _ in 0..cycles {
        let before = states(&e, "rig", &names)?;
        steps(&mut e, 1, path)?;
        let after = states(&e, "rig", &names)?;
        let mean = |a: glam::Vec3, b: glam::Vec3| 0.5 * (a + b).as_dvec3();
        let (t, p) = water_work(&e, "rig", &names, |i| {
            (
                mean(before[i].linear_velocity, after[i].linear_velocity),
                mean(before[i].angular_velocity, after[i].angular_velocity),
            )
        })?;
        thrust += t;
        power += p;
        let carriage = e.carriage("rig").ok_or_else(|| missing("the rig's carriage".to_owned()))?;
        tow += carriage.tow_force();
        lag = lag.max((carriage.target[1] - f64::from(after[0].position.y)).abs());
    }
    let n = cycles as f64;
    let (thrust, power, tow) = (thrust / n, power / n, tow / n);
    let summary_tow = e.summaries().first().and_then(|s| s.tow_force).unwrap_or(f64::NAN);
    Ok(vec![
        Check::new("A9", "rig: mean thrust, N", 0.01488, thrust, Band::Relative(0.10)),
        Check::new("A9", "rig: mean power, W", 0.005953, power, Band::Relative(0.10)),
        // Over whole cycles the body's momentum comes back: the carriage holds back what the
        // water pushes, up to the step's O(dt) (0.8 % at 0.5 ms).
        Check::agrees(
            "A9",
            "rig: minus the mean tow force against the mean thrust, N",
            thrust,
            -tow,
            0.01,
            "momentum over whole cycles: the carriage holds back what the water pushes",
        ),
        // The carriage follows its sway target to 1 % of the wave's amplitude H = 0.01 m.
        Check::new("A9", "rig: worst sway lag behind the target, m", 1e-4, lag, Band::Below),
        Check::agrees(
            "A9",
            "rig: the summary's tow force against the mean of the steps', N",
            tow,
            summary_tow,
            1e-6,
            "one quantity two ways: the summary's mean and this case's",
        ),
    ])
}

/// A9, both ways.
pub(crate) fn a9(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    let mut checks = prescribed(registry)?;
    checks.extend(rig(registry)?);
    Ok(checks)
}
