//! The towing rig (`mount: Towed`): what it refuses, and a robot towed without a wave. The
//! line:col literals were read off the scene text by hand (line 1 is the `(` of bad_input's BASE,
//! with the mount inserted as line 9).

use crate::bad_input::{broken, error_of};
use crate::support::{assert_close, scene_text};

const WAVE: &str = "mount: Towed(speed: 0.3, wave: Some((amplitude: 0.01, wavelength: 0.3, frequency: 2.0))),";
const SERVO: &str = "servo: (stiffness: 10.0, damping: 0.1, max_torque: 1.0)";

/// The base scene towed with a wave, its joints' servos as given.
fn towed(mount: &str, j1_servo: bool, j2_servo: bool) -> String {
    let servo = |on: bool| if on { format!(", {SERVO}") } else { String::new() };
    broken("morphology: \"chain\",", &format!("morphology: \"chain\",\n            {mount}"))
        .replacen(
            r#"child: "body", kind: Revolute(axis: (0.0, 0.0, 1.0))"#,
            &format!(r#"child: "body", kind: Revolute(axis: (0.0, 0.0, 1.0)){}"#, servo(j1_servo)),
            1,
        )
        .replacen(
            r#"child: "tail", kind: Revolute(axis: (0.0, 0.0, 1.0))"#,
            &format!(r#"child: "tail", kind: Revolute(axis: (0.0, 0.0, 1.0)){}"#, servo(j2_servo)),
            1,
        )
}

#[test]
fn a_towed_robot_with_every_joint_servoed_is_valid() {
    scene_text("towed.ron", &towed(WAVE, true, true)).expect("valid").build_engine().expect("builds");
}

#[test]
fn a_joint_the_wave_cannot_drive_is_refused_at_its_entry() {
    let (line, col, field, message) = error_of(&towed(WAVE, true, false));
    assert_eq!((line, col), (18, 21));
    assert_eq!(field, "robots[fish].params.joints[1].servo");
    assert!(message.contains("needs a servo") && message.contains("has none"), "{message}");
    let sideways = towed(WAVE, true, true).replacen("(0.0, 0.0, 1.0)", "(0.0, 1.0, 0.0)", 1);
    let (line, col, field, message) = error_of(&sideways);
    assert_eq!((line, col), (17, 65));
    assert_eq!(field, "robots[fish].params.joints[0].kind");
    assert!(message.contains("turns about another axis"), "{message}");
}

#[test]
fn a_gait_on_a_robot_whose_mount_moves_its_joints_is_refused() {
    let gait = "gait: PhaseLag(amplitude_deg: 20.0, frequency: 1.0, phase_lag_deg: 30.0),";
    for mount in [WAVE, "mount: Prescribed(speed: 0.3, wave: (amplitude: 0.01, wavelength: 0.3, frequency: 2.0)),"] {
        let text = towed(&format!("{mount}\n            {gait}"), true, true);
        let (line, col, field, message) = error_of(&text);
        assert_eq!((line, col, field.as_str()), (10, 13, "robots[fish].gait"), "{mount}");
        assert!(message.contains("a gait would have no effect"), "{message}");
    }
}

#[test]
fn a_tow_speed_that_is_not_a_number_is_refused() {
    let (line, col, field, message) = error_of(&towed(&WAVE.replacen("0.3", "NaN", 1), true, true));
    assert_eq!((line, col, field.as_str()), (9, 13, "robots[fish].mount.speed"));
    assert!(message.contains("finite"), "{message}");
}

#[test]
fn towed_without_a_wave_the_carriage_holds_sway_and_yaw_and_reports_drag() {
    // The base fish, joints free (no servo, no gait), its head a sphere with C_D = 0.47, towed
    // straight at U = 0.3 m/s: the carriage holds sway and yaw at zero, so the root runs along x
    // at U, and at steady speed it pulls against the head's drag alone,
    // 1/2 rho C_D pi r^2 U^2 = 0.5 * 1000 * 0.47 * (pi 0.05^2 = 7.854e-3) * 0.09 = 0.16611 N.
    let text = towed("mount: Towed(speed: 0.3),", false, false).replacen(
        r#"shape: Sphere(radius: 0.05), mass: 0.5)"#,
        r#"shape: Sphere(radius: 0.05), mass: 0.5, drag: [Quadratic(cd: (0.47, 0.47, 0.47))])"#,
        1,
    );
    let mut e = scene_text("towed.ron", &text).expect("valid").build_engine().expect("builds");
    while e.time() < 1.0 - 0.5 * e.dt() {
        e.step().expect("towing a fish does not diverge");
    }
    let root = e.link_state("fish", "head").expect("the head");
    assert_close("towed distance", f64::from(root.position.x), 0.3, 1e-3);
    assert!(f64::from(root.position.y).abs() < 1e-6 && root.angular_velocity.length() < 1e-5, "{root:?}");
    let tow = e.carriage("fish").expect("towed").tow_force();
    assert_close("tow force against the head's drag", tow, 0.16611, 1e-3);
    // The summary's mean over the run (no gait, no cycles) includes the first steps, where the
    // carriage takes the robot from rest at U; it is the steady force within 1 %.
    let summary = &e.summaries()[0];
    assert_close("summary tow force", summary.tow_force.expect("towed"), 0.16611, 0.01);
}

#[test]
fn a_wave_faster_than_the_step_resolves_is_refused() {
    // 400 Hz at dt = 1 ms: 2.5 steps a period, below the 10 a servo needs to follow it (the wave
    // is slow enough for MAX_SPEED: 400 Hz x 0.05 m = 20 m/s). It was only the gait's and the
    // metrics' periods that were checked.
    let fast = "mount: Towed(speed: 0.3, wave: Some((amplitude: 0.001, wavelength: 0.05, frequency: 400.0))),";
    let error = scene_text("towed.ron", &towed(fast, true, true))
        .and_then(|scene| scene.build_engine().map(|_| ()))
        .expect_err("refused")
        .to_string();
    assert!(error.contains("mount.wave") && error.contains("at least 10 steps"), "{error}");
}
