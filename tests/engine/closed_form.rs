//! docs/validation.md A1-A8: closed-form cases, each run through a shipped scene file and the engine.
//! Every expected value is a literal copied from docs/validation.md (or worked by hand in the scene's
//! comment); tolerances are docs/validation.md's.

use crate::support::{assert_close, engine, steps};
use nekton::core::LinkReport;

fn link<'a>(reports: &'a [LinkReport], robot: &str) -> &'a LinkReport {
    reports.iter().find(|r| r.robot == robot).unwrap_or_else(|| panic!("robot {robot} in the scene"))
}

#[test]
fn a1_released_spheres_start_with_the_added_mass_acceleration() {
    // docs/validation.md A1: a_z = -8.037 / -3.924 / +4.905 / +14.715 m/s^2, added mass 0.2618 kg, 0.5 %.
    let mut e = engine("scenes/a1_sphere_release.ron");
    let reports = e.link_reports();
    assert_close("A1 added mass", link(&reports, "steel").added_mass.translational.z, 0.2618, 0.005);
    steps(&mut e, 1);
    let dt = e.dt();
    for (robot, expected) in [("steel", -8.037), ("dense", -3.924), ("light", 4.905), ("shell", 14.715)] {
        let v = e.link_state(robot, "ball").expect("ball").linear_velocity;
        assert_close(&format!("A1 {robot} a_z"), v.z as f64 / dt, expected, 0.005);
        assert!(v.x == 0.0 && v.y == 0.0, "A1 {robot}: it only moves vertically");
    }
}

#[test]
fn a2_falling_sphere_follows_the_tanh_law() {
    // docs/validation.md A2: v(tau) = 1.4817 m/s, x(tau) = 0.2043 m at tau = 0.2421 s, 1 %.
    let mut e = engine("scenes/a2_falling_sphere.ron");
    steps(&mut e, 242); // t = 0.242 s, within 0.1 ms of tau
    let s = e.link_state("sphere", "ball").expect("ball");
    assert_close("A2 v(tau)", -s.linear_velocity.z as f64, 1.4817, 0.01);
    assert_close("A2 x(tau)", 1.0 - s.position.z as f64, 0.2043, 0.01);
}

/// The bob's angle from the vertical below the hinge, degrees, positive on the side it is
/// released from (-x: the scene pitches the robot +10 deg, which puts the hinge on the bob's +x).
fn pendulum_angle(e: &nekton::core::Engine, hinge: glam::DVec3) -> f64 {
    let p = e.link_state("pendulum", "bob").expect("bob").position.as_dvec3() - hinge;
    (-p.x).atan2(-p.z).to_degrees()
}

#[test]
fn a3_pendulum_period_and_decay() {
    // docs/validation.md A3: period 0.9931 s; amplitude 9.10 deg after one cycle, 5.03 deg after ten; 2 %.
    let mut e = engine("scenes/a3_pendulum.ron");
    // The hinge is the mount's anchor, 0.2 m from the bob along its pitched z axis.
    let start = e.link_state("pendulum", "bob").expect("bob");
    let hinge = start.position.as_dvec3() + start.rotation.as_dquat() * glam::DVec3::new(0.0, 0.0, 0.2);
    let mut peaks: Vec<(f64, f64)> = Vec::new();
    let (mut before, mut now) = (pendulum_angle(&e, hinge), pendulum_angle(&e, hinge));
    for _ in 0..10_500 {
        steps(&mut e, 1);
        let next = pendulum_angle(&e, hinge);
        if now > before && now >= next && now > 0.0 {
            peaks.push((e.time() - e.dt(), now));
        }
        (before, now) = (now, next);
    }
    assert!(peaks.len() >= 10, "A3: ten positive swings, got {}", peaks.len());
    let period = (peaks[9].0 - peaks[0].0) / 9.0;
    assert_close("A3 period", period, 0.9931, 0.02);
    assert_close("A3 amplitude after one cycle", peaks[0].1, 9.10, 0.02);
    assert_close("A3 amplitude after ten cycles", peaks[9].1, 5.03, 0.02);
}

#[test]
fn a4_lamb_factors_through_inspect() {
    // docs/validation.md A4, tolerance 0.001 absolute. The factors are read off the matrices the engine
    // built: k1 = m11 / (rho V), k2 = m22 / (rho V), k' = I55 / I_f, I_f = rho V (a^2 + b^2) / 5.
    let e = engine("scenes/a4_lamb_factors.ron");
    let reports = e.link_reports();
    for (robot, a, k1, k2, kp) in [
        ("ld2", 0.1, 0.2100, 0.7042, 0.2394),
        ("ld5", 0.25, 0.0591, 0.8943, 0.6999),
        ("ld10", 0.5, 0.0207, 0.9602, 0.8835),
    ] {
        let b: f64 = 0.05;
        let water = 1000.0 * 4.0 / 3.0 * std::f64::consts::PI * a * b * b;
        let inertia = water * (a * a + b * b) / 5.0;
        let m = &link(&reports, robot).added_mass;
        for (what, got, expected) in [
            ("k1", m.translational.x / water, k1),
            ("k2", m.translational.y / water, k2),
            ("k'", m.rotational.y / inertia, kp),
        ] {
            assert!((got - expected).abs() <= 0.001, "A4 {robot} {what}: got {got}, expected {expected} +- 0.001");
        }
    }
}

#[test]
fn a5_spheroid_matrix_by_lamb_and_by_the_integrals() {
    // docs/validation.md A5: Lamb's values for the spheroid, m11 = 0.154779 kg, m22 = m33 =
    // 2.341169 kg, I55 = I66 = 0.0238187 kg m^2, I44 = 0, each within 1e-4 relative by both routes;
    // the routes agree to 1e-4 relative.
    let e = engine("scenes/a5_spheroid_added_mass.ron");
    let reports = e.link_reports();
    let lamb = link(&reports, "lamb").added_mass;
    let integrals = link(&reports, "integrals").added_mass;
    for (route, m) in [("Lamb", lamb), ("integrals", integrals)] {
        assert_close(&format!("A5 m11 ({route})"), m.translational.x, 0.154_779, 1e-4);
        assert_close(&format!("A5 m22 ({route})"), m.translational.y, 2.341_169, 1e-4);
        assert_close(&format!("A5 m33 ({route})"), m.translational.z, 2.341_169, 1e-4);
        assert_close(&format!("A5 I55 ({route})"), m.rotational.y, 0.023_818_7, 1e-4);
        assert_close(&format!("A5 I66 ({route})"), m.rotational.z, 0.023_818_7, 1e-4);
        assert_eq!(m.rotational.x, 0.0, "A5 I44");
    }
    for i in 0..3 {
        assert_close("A5 routes agree (translation)", integrals.translational[i], lamb.translational[i], 1e-4);
    }
    assert_close("A5 routes agree (I55)", integrals.rotational.y, lamb.rotational.y, 1e-4);
}

#[test]
fn a6_labriform_body_on_the_papers_basis() {
    // docs/validation.md A6 (paper 002, Table II): I_z = 12.29e-4; added mass 0.07635 (x), 0.52574 (y);
    // added inertia 5.916e-4 about z; 0.5 %.
    let e = engine("scenes/a6_labriform_body.ron");
    let reports = e.link_reports();
    let body = link(&reports, "labriform");
    assert_close("A6 I_z", body.inertia.z, 12.29e-4, 0.005);
    assert_close("A6 added mass x", body.added_mass.translational.x, 0.07635, 0.005);
    assert_close("A6 added mass y", body.added_mass.translational.y, 0.52574, 0.005);
    assert_close("A6 added inertia z", body.added_mass.rotational.z, 5.916e-4, 0.005);
}

#[test]
fn a7_cylinder_roll_period() {
    // docs/validation.md A7: roll period 1.003 s, 1 %. The mount angle starts at its maximum (0) and swings
    // to -10 deg; its maxima are a period apart.
    let mut e = engine("scenes/a7_cylinder_roll.ron");
    let mut maxima = Vec::new();
    let angle = |e: &nekton::core::Engine| e.joint_state("cylinder", "mount").expect("mount").angle;
    let (mut before, mut now) = (f64::NEG_INFINITY, angle(&e));
    for _ in 0..4_500 {
        steps(&mut e, 1);
        let next = angle(&e);
        if now > before && now >= next && e.time() > 0.5 {
            maxima.push(e.time() - e.dt());
        }
        (before, now) = (now, next);
    }
    assert!(maxima.len() >= 3, "A7: three swings, got {maxima:?}");
    let period = (maxima[2] - maxima[0]) / 2.0;
    assert_close("A7 roll period", period, 1.003, 0.01);
    assert_close("A7 first period", maxima[0], 1.003, 0.01);
}

#[test]
fn a8_light_plate_accelerates_with_its_added_mass_normal_and_without_it_in_plane() {
    // docs/validation.md A8: F / (m + m_a) = 0.16667 m/s^2 normal, F / m = 1.0 m/s^2 in plane, 1 %.
    let mut e = engine("scenes/a8_light_plate.ron");
    steps(&mut e, 50);
    let v1 = e.link_state("plate", "fin").expect("fin").linear_velocity.as_dvec3();
    steps(&mut e, 40);
    let v2 = e.link_state("plate", "fin").expect("fin").linear_velocity.as_dvec3();
    assert_close("A8 normal acceleration", (v2.y - v1.y) / 0.04, 0.16667, 0.01);
    assert!(v2.x.abs() < 1e-9, "A8: no in-plane motion yet");
    steps(&mut e, 10); // the in-plane force acts from t = 0.1 s
    let v3 = e.link_state("plate", "fin").expect("fin").linear_velocity.as_dvec3();
    assert_close("A8 normal velocity after 0.1 s", v3.y, 0.16667 * 0.1, 0.01);
    // Right after the switch: moving diagonally, the plate then starts to turn broadside (the
    // Munk moment -v x (M11 v)), which is physics, so the in-plane check stays in the first 20 ms.
    steps(&mut e, 20);
    let v4 = e.link_state("plate", "fin").expect("fin").linear_velocity.as_dvec3();
    assert_close("A8 in-plane acceleration", (v4.x - v3.x) / 0.02, 1.0, 0.01);
    assert!(
        e.link_state("plate", "fin").expect("fin").angular_velocity.z < 0.0,
        "A8: the Munk moment turns it broadside"
    );
}

#[test]
fn a8_on_a_hinge_the_fin_turns_with_its_added_mass() {
    // tests/scenes/plate_on_hinge.ron: 38.62 rad/s^2 worked by hand in the scene, 1 %.
    let mut e = engine("tests/scenes/plate_on_hinge.ron");
    steps(&mut e, 10);
    let r1 = e.joint_state("plate", "mount").expect("mount").rate;
    steps(&mut e, 30);
    let r2 = e.joint_state("plate", "mount").expect("mount").rate;
    assert_close("hinged plate angular acceleration", (r2 - r1) / 0.03, 38.62, 0.01);
}

#[test]
fn a_pushed_chain_gains_exactly_the_momentum_of_the_push() {
    // tests/scenes/pushed_chain.ron: after 0.2 s of 0.01 N along y, the momentum including added
    // mass is (0, 0.002, 0) kg m/s; 0.5 %, and nothing along x beyond 1e-5 kg m/s.
    let mut e = engine("tests/scenes/pushed_chain.ron");
    steps(&mut e, 200);
    let mut momentum = glam::DVec3::ZERO;
    for r in e.link_reports() {
        let s = e.link_state("swimmer", &r.link).expect("link");
        let rotation = s.rotation.as_dquat();
        let mass = glam::DVec3::splat(r.mass) + r.added_mass.translational;
        momentum += rotation * (mass * (rotation.conjugate() * s.linear_velocity.as_dvec3()));
    }
    assert_close("pushed chain momentum", momentum.y, 0.002, 0.005);
    assert!(momentum.x.abs() < 1e-5 && momentum.z.abs() < 1e-5, "pushed chain: momentum {momentum:?}");
}
