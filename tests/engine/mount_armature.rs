//! A mount's armature (tests/scenes/mount_armature.ron, worked there) and its guards.

use crate::support::{scene_text, text};
use nekton::run::Simulation;

const SCENE: &str = "tests/scenes/mount_armature.ron";

#[test]
fn a_planar_mounts_armature_adds_to_each_of_its_degrees_of_freedom() {
    let mut sim = Simulation::new(scene_text("ma.ron", &text(SCENE)).unwrap()).unwrap();
    sim.run_through().unwrap();
    let puck = sim.link_state("puck", "puck").unwrap();
    let (vx, vy, w) =
        (f64::from(puck.linear_velocity.x), f64::from(puck.linear_velocity.y), f64::from(puck.angular_velocity.z));
    println!("t = 1 s: v = ({vx:.6}, {vy:.6}) m/s (0.5, 1), w = {w:.6} rad/s (0.5)");
    // A constant force on a constant mass: exact but for rapier's f32 velocity, rounded at each
    // of the 1000 steps (at most 6e-8 of it each: 6e-5 in all; 9e-6 measured).
    assert!((vx - 0.5).abs() < 6e-5 * 0.5, "{vx}");
    assert!((vy - 1.0).abs() < 6e-5, "{vy}");
    assert!((w - 0.5).abs() < 6e-5 * 0.5, "{w}");
}

#[test]
fn a_planar_mounts_anchor_is_where_its_armature_acts() {
    let mut sim = Simulation::new(scene_text("ma.ron", &text(SCENE)).unwrap()).unwrap();
    sim.step(100).unwrap();
    let swing = sim.link_state("swing", "puck").unwrap();
    let (vy, w) = (f64::from(swing.linear_velocity.y), f64::from(swing.angular_velocity.z));
    println!("t = 0.1 s: v_y = {vy:.8} m/s (0.00833333), w = {w:.8} rad/s (0.01666667)");
    // The linearisation about theta = 0 errs by about theta = 8e-4 of the values; f32 by less.
    assert!((vy - 0.00833333).abs() < 0.00833333 * 2e-3, "{vy}");
    assert!((w - 0.01666667).abs() < 0.01666667 * 2e-3, "{w}");
}

#[test]
fn an_armature_of_the_wrong_count_or_value_is_located() {
    for (armature, expected) in [
        ("[1.0, 0.0]", "mount_armature: expected 3 armature values for a planar mount (x, y, yaw), got 2"),
        ("[1.0, -1.0, 0.1]", "mount_armature[1]: expected a finite number >= 0, got -1"),
    ] {
        let edited = text(SCENE).replace("[1.0, 0.0, 0.1]", armature);
        let error = scene_text("ma.ron", &edited).map(|_| ()).expect_err("refused").to_string();
        assert!(error.contains("ma.ron:26:") && error.contains(expected), "{error}");
    }
    let free = text(SCENE).replacen("mount: Planar,", "mount: Free,", 1);
    let error = scene_text("ma.ron", &free).map(|_| ()).expect_err("refused").to_string();
    assert!(
        error.contains("expected 0 armature values for this mount (only a planar or a hinge mount takes one), got 3"),
        "{error}"
    );
}
