//! A servo's motor limits through a scene (tests/scenes/servo_limits.ron, every expected value
//! worked by hand there): the torque-speed line with a rotor inertia, and a deadband.

use crate::support::{assert_close, engine, steps};

/// The step's backward Euler on the line is `qd_n = omega_0 (1 - r^n)`, `r = 1 / (1 + dt/T)`, and its
/// angle `q_n = dt sum qd_k = dt omega_0 (n - (T/dt) (1 - r^n))`: at dt/T = 2.5e-3 the rate is
/// 7.3e-4 below the exact one at t = T and 2.0e-4 at 3T, the angle 1.27e-3 above at T, and the
/// torque, `tau_s` times the small `1 - qd/omega_0`, 3.7e-3 above at 3T. The tolerances leave a
/// factor of 1.5 to 3 on each.
#[test]
fn a_saturated_servo_follows_its_torque_speed_line_with_its_rotor_inertia() {
    let mut e = engine("tests/scenes/servo_limits.ron");
    steps(&mut e, 400);
    let state = e.joint_state("motor", "drive").expect("joint");
    assert!(state.saturated, "the servo is on its line at 0.04 s: {state:?}");
    assert_close("rate at 0.04 s", state.rate, 1.264241, 2e-3);
    assert_close("angle at 0.04 s", state.angle, 0.029430, 2e-3);
    steps(&mut e, 800);
    let state = e.joint_state("motor", "drive").expect("joint");
    assert_close("rate at 0.12 s", state.rate, 1.900426, 5e-4);
    assert_close("angle at 0.12 s", state.angle, 0.163983, 2e-3);
    assert_close("torque at 0.12 s", state.torque, 4.978707e-4, 1e-2);
}

#[test]
fn a_deadband_leaves_the_joint_short_of_its_target_by_the_band() {
    let mut e = engine("tests/scenes/servo_limits.ron");
    steps(&mut e, 20_000);
    let state = e.joint_state("deadband", "drive").expect("joint");
    assert!((state.angle - 0.08).abs() < 1e-5, "settles at 0.1 - 0.02 rad: {state:?}");
    assert!(state.torque.abs() < 1e-7, "no torque at rest on the band's edge: {state:?}");
}

#[test]
fn a_motor_limit_out_of_range_is_located_at_its_field() {
    let text = crate::support::text("tests/scenes/servo_limits.ron");
    for (from, to, field, expected) in [
        ("no_load_speed: 2.0", "no_load_speed: 0.0", "no_load_speed", "positive"),
        ("rotor_inertia: 1e-4", "rotor_inertia: -1e-4", "rotor_inertia", ">= 0"),
        ("deadband: 0.02", "deadband: 2.0", "deadband", "at most"),
    ] {
        let broken = text.replacen(from, to, 1);
        let error = crate::support::scene_text("limits.ron", &broken).map(|_| ()).expect_err(to).to_string();
        let line = broken.lines().position(|l| l.contains(to)).expect("in the text") + 1;
        assert!(error.starts_with(&format!("limits.ron:{line}:")), "{to}: {error}");
        assert!(error.contains(&format!("params.joints[0].servo.{field}")), "{to}: {error}");
        assert!(error.contains(expected), "{to}: {error}");
    }
}
