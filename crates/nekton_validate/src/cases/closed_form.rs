//! Cases A1-A8: closed-form numbers (docs/validation.md, section A). Each expected value is the
//! literal the case's section gives, with its tolerance.

use crate::run::{load, steps};
use crate::{Band, Check, ValidateError};
use nekton_core::{Engine, LinkReport, LinkState};
use nekton_scene::Registry;

/// Rel, the relative band.
const fn rel(r: f64) -> Band {
    Band::Relative(r)
}

fn report<'a>(reports: &'a [LinkReport], robot: &str) -> Result<&'a LinkReport, ValidateError> {
    reports.iter().find(|r| r.robot == robot).ok_or(ValidateError::Missing { what: format!("robot `{robot}`") })
}

fn state(e: &Engine, robot: &str, link: &str) -> Result<LinkState, ValidateError> {
    e.link_state(robot, link).ok_or(ValidateError::Missing { what: format!("link `{robot}.{link}`") })
}

fn joint_angle(e: &Engine, robot: &str) -> Result<f64, ValidateError> {
    e.joint_state(robot, "mount").map(|j| j.angle).ok_or(ValidateError::Missing { what: format!("`{robot}.mount`") })
}

/// A1: released spheres start with `a_z = (rho V - m) g / (m + m_a)`.
pub(crate) fn a1(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    let path = "scenes/a1_sphere_release.ron";
    let mut e = load(registry, path, &[])?;
    let reports = e.link_reports();
    let mut checks = vec![Check::new(
        "A1",
        "added mass of the sphere, kg",
        0.2618,
        report(&reports, "steel")?.added_mass.translational.z,
        rel(0.005),
    )];
    steps(&mut e, 1, path)?;
    let dt = e.dt();
    for (robot, expected) in [("steel", -8.037), ("dense", -3.924), ("light", 4.905), ("shell", 14.715)] {
        let v = state(&e, robot, "ball")?.linear_velocity;
        checks.push(Check::new(
            "A1",
            format!("{robot}: first step's a_z, m/s^2"),
            expected,
            f64::from(v.z) / dt,
            rel(0.005),
        ));
        checks.push(Check::holds("A1", format!("{robot}: moves only vertically"), v.x == 0.0 && v.y == 0.0));
    }
    Ok(checks)
}

/// A2: a sphere falling with quadratic drag follows the tanh law.
pub(crate) fn a2(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    let path = "scenes/a2_falling_sphere.ron";
    let mut e = load(registry, path, &[])?;
    steps(&mut e, 242, path)?; // t = 0.242 s, within 0.1 ms of tau = 0.2421 s
    let s = state(&e, "sphere", "ball")?;
    Ok(vec![
        Check::new("A2", "v(tau), m/s", 1.4817, -f64::from(s.linear_velocity.z), rel(0.01)),
        Check::new("A2", "fallen x(tau), m", 0.2043, 1.0 - f64::from(s.position.z), rel(0.01)),
    ])
}

/// The `i`-th of `found`, or not-a-number (a check of it then fails) when there are fewer.
fn nth<T: Copy>(found: &[T], i: usize, none: T) -> T {
    found.get(i).copied().unwrap_or(none)
}

/// A3: a pendulum in water: period and amplitude decay.
pub(crate) fn a3(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    a3_with(registry, &[])
}

/// A3 on the shipped scene with values set. A run with fewer than ten swings fails: the count is a
/// check of its own, and the period and amplitudes of swings that did not happen are not numbers.
pub(crate) fn a3_with(registry: &Registry, sets: &[(&str, String)]) -> Result<Vec<Check>, ValidateError> {
    let path = "scenes/a3_pendulum.ron";
    let mut e = load(registry, path, sets)?;
    // The hinge is the mount's anchor, 0.2 m from the bob along its pitched z axis; the angle is
    // from the vertical below it, positive on the side the bob is released from.
    let start = state(&e, "pendulum", "bob")?;
    let hinge = start.position.as_dvec3() + start.rotation.as_dquat() * glam::DVec3::new(0.0, 0.0, 0.2);
    let angle = |e: &Engine| -> Result<f64, ValidateError> {
        let p = state(e, "pendulum", "bob")?.position.as_dvec3() - hinge;
        Ok((-p.x).atan2(-p.z).to_degrees())
    };
    let mut peaks: Vec<(f64, f64)> = Vec::new();
    let (mut before, mut now) = (angle(&e)?, angle(&e)?);
    for _ in 0..10_500 {
        steps(&mut e, 1, path)?;
        let next = angle(&e)?;
        if now > before && now >= next && now > 0.0 {
            peaks.push((e.time() - e.dt(), now));
        }
        (before, now) = (now, next);
    }
    let (first, tenth) = (nth(&peaks, 0, (f64::NAN, f64::NAN)), nth(&peaks, 9, (f64::NAN, f64::NAN)));
    Ok(vec![
        Check::holds("A3", "at least ten positive swings in 10.5 s", peaks.len() >= 10),
        Check::new("A3", "period, s", 0.9931, (tenth.0 - first.0) / 9.0, rel(0.02)),
        Check::new("A3", "amplitude after one cycle, deg", 9.10, first.1, rel(0.02)),
        Check::new("A3", "amplitude after ten cycles, deg", 5.03, tenth.1, rel(0.02)),
    ])
}

/// A4: Lamb's k-factors read off the matrices the engine built.
pub(crate) fn a4(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    let e = load(registry, "scenes/a4_lamb_factors.ron", &[])?;
    let reports = e.link_reports();
    let mut checks = Vec::new();
    for (robot, a, k1, k2, kp) in [
        ("ld2", 0.1, 0.2100, 0.7042, 0.2394),
        ("ld5", 0.25, 0.0591, 0.8943, 0.6999),
        ("ld10", 0.5, 0.0207, 0.9602, 0.8835),
    ] {
        // k1 = m11 / (rho V), k2 = m22 / (rho V), k' = I55 / I_f with I_f = rho V (a^2 + b^2) / 5.
        let b: f64 = 0.05;
        let water = 1000.0 * 4.0 / 3.0 * std::f64::consts::PI * a * b * b;
        let inertia = water * (a * a + b * b) / 5.0;
        let m = &report(&reports, robot)?.added_mass;
        for (what, got, expected) in [
            ("k1", m.translational.x / water, k1),
            ("k2", m.translational.y / water, k2),
            ("k'", m.rotational.y / inertia, kp),
        ] {
            checks.push(Check::new("A4", format!("{robot}: {what}"), expected, got, Band::Absolute(0.001)));
        }
    }
    Ok(checks)
}

/// A5: the spheroid's added-mass matrix by Lamb's factors and by the integrals.
pub(crate) fn a5(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    let e = load(registry, "scenes/a5_spheroid_added_mass.ron", &[])?;
    let reports = e.link_reports();
    let mut checks = Vec::new();
    for (route, robot) in [("Lamb", "lamb"), ("integrals", "integrals")] {
        let m = report(&reports, robot)?.added_mass;
        for (what, got, expected) in [
            ("m11, kg", m.translational.x, 0.154_779),
            ("m22, kg", m.translational.y, 2.341_169),
            ("m33, kg", m.translational.z, 2.341_169),
            ("I55, kg m^2", m.rotational.y, 0.023_818_7),
            ("I66, kg m^2", m.rotational.z, 0.023_818_7),
        ] {
            checks.push(Check::new("A5", format!("{what} ({route})"), expected, got, rel(1e-4)));
        }
        checks.push(Check::holds("A5", format!("I44 = 0 ({route})"), m.rotational.x == 0.0));
    }
    Ok(checks)
}

/// A6: the labriform robot's body on paper 002's basis (its Table II).
pub(crate) fn a6(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    let e = load(registry, "scenes/a6_labriform_body.ron", &[])?;
    let reports = e.link_reports();
    let body = report(&reports, "labriform")?;
    Ok(vec![
        Check::new("A6", "I_z, kg m^2", 12.29e-4, body.inertia.z, rel(0.005)),
        Check::new("A6", "added mass along x, kg", 0.07635, body.added_mass.translational.x, rel(0.005)),
        Check::new("A6", "added mass along y, kg", 0.52574, body.added_mass.translational.y, rel(0.005)),
        Check::new("A6", "added inertia about z, kg m^2", 5.916e-4, body.added_mass.rotational.z, rel(0.005)),
    ])
}

/// A7: the roll period of a floating cylinder.
pub(crate) fn a7(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    a7_with(registry, &[])
}

/// A7 on the shipped scene with values set; fewer than three swings fail, as in A3.
pub(crate) fn a7_with(registry: &Registry, sets: &[(&str, String)]) -> Result<Vec<Check>, ValidateError> {
    let path = "scenes/a7_cylinder_roll.ron";
    let mut e = load(registry, path, sets)?;
    // The mount angle starts at its maximum (0) and swings to -10 deg; its maxima are a period apart.
    let mut maxima = Vec::new();
    let (mut before, mut now) = (f64::NEG_INFINITY, joint_angle(&e, "cylinder")?);
    for _ in 0..4_500 {
        steps(&mut e, 1, path)?;
        let next = joint_angle(&e, "cylinder")?;
        if now > before && now >= next && e.time() > 0.5 {
            maxima.push(e.time() - e.dt());
        }
        (before, now) = (now, next);
    }
    let (first, third) = (nth(&maxima, 0, f64::NAN), nth(&maxima, 2, f64::NAN));
    Ok(vec![
        Check::holds("A7", "at least three swings in 4.5 s", maxima.len() >= 3),
        Check::new("A7", "roll period, s", 1.003, (third - first) / 2.0, rel(0.01)),
        Check::new("A7", "first period, s", 1.003, first, rel(0.01)),
    ])
}

/// A8: a light plate accelerates with its added mass normal to it and without it in its plane.
pub(crate) fn a8(registry: &Registry) -> Result<Vec<Check>, ValidateError> {
    let path = "scenes/a8_light_plate.ron";
    let mut e = load(registry, path, &[])?;
    let velocity = |e: &Engine| state(e, "plate", "fin").map(|s| s.linear_velocity.as_dvec3());
    steps(&mut e, 50, path)?;
    let v1 = velocity(&e)?;
    steps(&mut e, 40, path)?;
    let v2 = velocity(&e)?;
    steps(&mut e, 10, path)?; // the in-plane force acts from t = 0.1 s
    let v3 = velocity(&e)?;
    // Right after the switch the plate starts to turn broadside (the Munk moment), which is
    // physics: the in-plane check stays in the first 20 ms.
    steps(&mut e, 20, path)?;
    let v4 = velocity(&e)?;
    let turning = state(&e, "plate", "fin")?.angular_velocity.z < 0.0;
    Ok(vec![
        Check::new("A8", "normal acceleration F / (m + m_a), m/s^2", 0.16667, (v2.y - v1.y) / 0.04, rel(0.01)),
        Check::holds("A8", "no in-plane motion before the in-plane force", v2.x.abs() < 1e-9),
        Check::new("A8", "normal velocity after 0.1 s, m/s", 0.016667, v3.y, rel(0.01)),
        Check::new("A8", "in-plane acceleration F / m, m/s^2", 1.0, (v4.x - v3.x) / 0.02, rel(0.01)),
        Check::holds("A8", "the Munk moment turns it broadside", turning),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The number of checks of `checks` that fail.
    fn failures(checks: &[Check]) -> usize {
        checks.iter().filter(|k| k.passed() == Some(false)).count()
    }

    #[test]
    fn a_pendulum_released_at_rest_fails_a3() {
        // Released hanging straight down, it never swings: the swing count and every number read
        // off the swings fail (four checks).
        let registry = Registry::with_builtins();
        let checks = a3_with(&registry, &[("robots[pendulum].pose.pitch_deg", "0.0".to_owned())]).expect("runs");
        assert_eq!(failures(&checks), 4, "{checks:#?}");
    }

    #[test]
    fn a_cylinder_released_upright_fails_a7() {
        let registry = Registry::with_builtins();
        let checks = a7_with(&registry, &[("robots[cylinder].pose.roll_deg", "0.0".to_owned())]).expect("runs");
        assert_eq!(failures(&checks), 3, "{checks:#?}");
    }
}
