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
