//! A robot that starts moving: `pose.velocity`, in the robot's own frame as posed
//! (tests/scenes/coasting_chain.ron, its expected values worked there), and its guards.

use crate::support::{edited, engine, scene_text, steps};
use glam::DVec3;

#[test]
fn a_chain_started_moving_keeps_its_velocity_in_the_world() {
    let mut e = engine("tests/scenes/coasting_chain.ron");
    let expected = DVec3::new(0.0, 0.1, 0.02);
    for link in ["head", "tail"] {
        let v = e.link_state("coaster", link).expect("a link").linear_velocity.as_dvec3();
        assert!((v - expected).length() < 1e-6, "{link} starts at {v:?}");
    }
    steps(&mut e, 1000);
    let head = e.link_state("coaster", "head").expect("the head");
    let moved = head.position.as_dvec3() - DVec3::new(0.0, 0.0, 0.5);
    // rapier keeps positions in f32: each of the 1000 steps rounds the 0.5 m height by up to half
    // an ulp there (3e-8 m), so the sum may drift by 3e-5 m.
    assert!((moved - DVec3::new(0.0, 0.1, 0.02)).length() < 5e-5, "the head moved {moved:?}");
    let bend = e.joint_state("coaster", "hinge").expect("the hinge").angle;
    assert!(bend.abs() < 1e-6, "the chain bent by {bend} rad");
}

#[test]
fn a_one_link_robot_started_moving_coasts_at_its_velocity() {
    // A free sphere without drag in a fluid without gravity keeps its velocity: 0.1 m/s along y
    // for 1 s is 0.1 m (its added mass changes nothing in a straight line). A one-link robot is a
    // single rigid body, not a multibody, and started at rest before its velocity was set on it.
    let text = r#"(version: 1, gravity: 0.0, duration: 1.0, robots: [(name: "ball", morphology: "chain",
        pose: (position: (0.0, 0.0, 1.0), velocity: (0.0, 0.1, 0.0)),
        params: (links: [(name: "ball", shape: Sphere(radius: 0.05), mass: 0.5)]))])"#;
    let mut e = scene_text("one_link_velocity.ron", text).expect("the scene loads").build_engine().expect("builds");
    let v = e.link_state("ball", "ball").expect("the ball").linear_velocity.as_dvec3();
    assert!((v - DVec3::new(0.0, 0.1, 0.0)).length() < 1e-7, "starts at {v:?}");
    steps(&mut e, 1000);
    let moved = e.link_state("ball", "ball").expect("the ball").position.as_dvec3() - DVec3::new(0.0, 0.0, 1.0);
    assert!((moved - DVec3::new(0.0, 0.1, 0.0)).length() < 1e-5, "moved {moved:?}");
}

#[test]
fn an_initial_velocity_on_a_mounted_robot_or_too_fast_is_located() {
    for (mount_or_speed, expected) in [
        (
            "pose: (position: (0.0, 0.0, 0.5), yaw_deg: 90.0, velocity: (0.1, 0.0, 0.02)),\n            mount: Fixed,",
            "needs a free robot",
        ),
        ("pose: (position: (0.0, 0.0, 0.5), yaw_deg: 90.0, velocity: (1000.0, 0.0, 0.02)),", "at most 100"),
    ] {
        let text = edited(
            "tests/scenes/coasting_chain.ron",
            "pose: (position: (0.0, 0.0, 0.5), yaw_deg: 90.0, velocity: (0.1, 0.0, 0.02)),",
            mount_or_speed,
        );
        let error = scene_text("coasting.ron", &text).map(|_| ()).expect_err(expected).to_string();
        let line = text.lines().position(|l| l.contains("pose: (position")).expect("in the text") + 1;
        assert!(error.starts_with(&format!("coasting.ron:{line}:")), "{error}");
        assert!(error.contains("robots[coaster].pose.velocity") && error.contains(expected), "{error}");
    }
}
