//! A joint's range (tests/scenes/joint_range.ron, worked there): a driven arm stops at its end,
//! and a range that cannot be is refused at its field.

use crate::support::{scene_text, text};
use nekton::run::Simulation;

const SCENE: &str = "tests/scenes/joint_range.ron";

fn driven_arm(scene: &str) -> (f64, f64) {
    let mut sim = Simulation::new(scene_text("jr.ron", scene).unwrap()).unwrap();
    let arm = sim.robot("arm").unwrap();
    sim.hold_joint_torque(sim.joint(arm, "drive").unwrap(), 1e-4).unwrap();
    sim.run_through().unwrap();
    let joint = sim.joint_state("arm", "drive").unwrap();
    (joint.angle, joint.rate)
}

#[test]
fn a_driven_joint_stops_at_the_end_of_its_range() {
    let (angle, rate) = driven_arm(&text(SCENE));
    println!("t = 2 s: angle {angle:.6} rad (the range's end 0.5235988), rate {rate:.2e} rad/s");
    // 30 deg = pi / 6 = 0.5235988 rad. rapier's limit holds the angle there (measured 1e-6 rad
    // past); the joint's rate as read is one step's free acceleration, alpha dt = 1e-3 rad/s,
    // that the limit takes back in the next step, never more.
    let end = std::f64::consts::FRAC_PI_6;
    assert!((angle - end).abs() < 1e-4, "{angle}");
    assert!(rate.abs() <= 1.0e-3 * 1.001, "{rate}");
    // Without the range the same torque turns it to alpha t^2 / 2 = 2 rad.
    let (free, _) = driven_arm(&text(SCENE).replace(", range_deg: (-30.0, 30.0)", ""));
    assert!((free - 2.0).abs() < 0.01, "{free}");
}

#[test]
fn a_range_that_cannot_be_is_located() {
    for (range, expected) in [
        (
            "(10.0, 30.0)",
            "expected (lower, upper) with -180 <= lower <= 0 <= upper <= 180 deg and lower < upper (the joint starts at 0), got (10, 30)",
        ),
        ("(-200.0, 30.0)", "got (-200, 30)"),
        ("(0.0, 0.0)", "got (0, 0)"),
    ] {
        let edited = text(SCENE).replace("range_deg: (-30.0, 30.0)", &format!("range_deg: {range}"));
        let error = scene_text("jr.ron", &edited).map(|_| ()).expect_err("refused").to_string();
        assert!(error.contains("jr.ron:26:") && error.contains("robots[arm].params.joints[0].range_deg"), "{error}");
        assert!(error.contains(expected), "{error}");
    }
    let spherical = text(SCENE)
        .replace("kind: Revolute(axis: (0.0, 0.0, 1.0))", "kind: Spherical")
        .replace("servo: (stiffness: 0.0, damping: 0.0, max_torque: 1.0), ", "");
    let error = scene_text("jr.ron", &spherical).map(|_| ()).expect_err("refused").to_string();
    assert!(error.contains("range_deg: a range needs a revolute joint"), "{error}");
}

#[test]
fn a_joint_pressed_on_its_end_in_water_rests_there() {
    // The arm as a plate of 0.1 x 0.1 m swinging 0.05 m off the hinge, in water: its added mass
    // across the plate is the implicit joint-space correction's, which rapier's limit does not
    // see. Driven by 1e-2 N m into its 30 degree end, it comes to rest on it. Before the
    // correction was kept off a joint resting on its range (as off a contact), it turned the
    // joint on into the end at every step and the limit stopped it again: its rate read 0.0375
    // rad/s at 2 s, and it sat 4.5e-3 rad past the end at the worst.
    let scene = text(SCENE)
        .replace(
            "(name: \"arm\", shape: Box(half_extents: (0.02, 0.005, 0.005)), mass: 0.01,\n                     inertia: (1e-4, 1e-4, 1e-4), volume: 0.0, added_mass: Off)",
            "(name: \"arm\", shape: Plate(chord: 0.1, span: 0.1, thickness: 0.002), mass: 0.01,\n                     inertia: (1e-4, 1e-4, 1e-4), volume: 0.0)",
        )
        .replace("max_torque: 1.0", "max_torque: 10.0")
        .replace("child_anchor: (0.0, 0.0, 0.0)", "child_anchor: (-0.05, 0.0, 0.0)");
    assert!(scene.contains("Plate(") && scene.contains("(-0.05, 0.0, 0.0)"), "the edits took");
    let mut sim = Simulation::new(scene_text("jr.ron", &scene).unwrap()).unwrap();
    let arm = sim.robot("arm").unwrap();
    sim.hold_joint_torque(sim.joint(arm, "drive").unwrap(), 1e-2).unwrap();
    let mut furthest = 0.0f64;
    for _ in 0..2000 {
        sim.step(1).unwrap();
        furthest = furthest.max(sim.joint_state("arm", "drive").unwrap().angle);
    }
    let joint = sim.joint_state("arm", "drive").unwrap();
    let end = std::f64::consts::FRAC_PI_6;
    println!(
        "at 2 s: angle {:.7} rad, rate {:.2e} rad/s; furthest {:.2e} rad past the end",
        joint.angle,
        joint.rate,
        furthest - end
    );
    assert!((joint.angle - end).abs() < 1e-4, "{joint:?}");
    assert!(joint.rate.abs() < 1e-6, "{joint:?}");
    assert!(furthest - end < 2.5e-3, "{furthest}");
}
