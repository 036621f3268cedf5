//! Computed-torque control through a scene (tests/scenes/computed_torque_arm.ron, the textbook
//! two-link arm): its feed-forward torques against the closed form, its tracking against PD
//! alone, and its located errors.

use crate::support::{engine, scene_text, steps, text};

const SCENE: &str = "tests/scenes/computed_torque_arm.ron";
const JOINTS: [&str; 2] = ["shoulder", "elbow"];

/// The gait's target angles at `t` (the scene's header): 0.5 sin(2 pi t), -0.6 cos(2 pi t).
fn targets(t: f64) -> [f64; 2] {
    let w = std::f64::consts::TAU;
    [0.5 * (w * t).sin(), -0.6 * (w * t).cos()]
}

/// The feed-forward torques at three instants are the textbook's `M(q) qdd + C(q, qd) qd + g(q)`,
/// worked by hand (`nekton_gait::inverse_dynamics`'s tests show every term):
///   t = 1.125 s: (1.851143, 0.361298) N m; t = 1.25 s: (0.948179, 0.094888); t = 1.5 s:
///   (2.005520, 0.294746).
/// The torque read after the step that ends at `t` was computed from the state at `t - dt` and the
/// change of the target rates over the step (the acceleration at `t - dt/2`), with dt = 1e-4 s.
/// Along this motion the torques change by at most about 2 pi * 1.2 = 7.5 N m/s, so they lag the
/// literals by at most 7.5e-4 N m; the joints' tracking error (below 1e-4 rad, asserted below)
/// adds at most 3e-4 (the torques change by less than 3 N m per rad). Tolerance: 1.5e-3 N m.
#[test]
fn computed_torque_feeds_forward_the_textbook_torques_of_a_two_link_arm() {
    let mut e = engine(SCENE);
    let mut done = 0;
    for (steps_to, expected) in
        [(11_250, [1.851143, 0.361298]), (12_500, [0.948179, 0.094888]), (15_000, [2.005520, 0.294746])]
    {
        steps(&mut e, steps_to - done);
        done = steps_to;
        let t = steps_to as f64 * 1e-4;
        for ((joint, want), target) in JOINTS.iter().zip(expected).zip(targets(t)) {
            let got = e.joint_target("ct", joint).expect("the joint").torque;
            assert!((got - want).abs() < 1.5e-3, "t = {t} s, {joint}: feed-forward {got} N m, textbook {want}");
            let angle = e.joint_state("ct", joint).expect("the joint").angle;
            assert!((angle - target).abs() < 1e-4, "t = {t} s, {joint}: at {angle} rad for {target}");
            // The PD arm gets no feed-forward.
            assert_eq!(e.joint_target("pd", joint).expect("the joint").torque, 0.0);
        }
    }
}

/// The RMS tracking error over both joints, from 1 s to 3 s, of each arm (PD and computed torque
/// on the fixed base, then on the sliding one), deg.
fn rms_errors() -> [f64; 4] {
    let mut e = engine(SCENE);
    let (mut sums, mut samples) = ([0.0; 4], 0);
    for n in 1..=30_000u64 {
        steps(&mut e, 1);
        let t = n as f64 * 1e-4;
        if t <= 1.0 {
            continue;
        }
        samples += 2;
        for (sum, robot) in sums.iter_mut().zip(["pd", "ct", "sliding_pd", "sliding_ct"]) {
            for (joint, target) in JOINTS.iter().zip(targets(t)) {
                *sum += (e.joint_state(robot, joint).expect("the joint").angle - target).powi(2);
            }
        }
    }
    sums.map(|s| (s / samples as f64).sqrt().to_degrees())
}

#[test]
fn computed_torque_tracks_at_least_ten_times_closer_than_pd_alone_with_the_same_gains() {
    let [pd, ct, sliding_pd, sliding_ct] = rms_errors();
    println!("RMS tracking error after 1 s: PD alone {pd:.3} deg, computed torque {ct:.4} deg");
    println!("on the sliding base: PD alone {sliding_pd:.3} deg, computed torque {sliding_ct:.4} deg");
    // The scene's gains were chosen for about 5 deg with PD alone.
    assert!((4.0..6.0).contains(&pd), "PD alone: {pd} deg RMS");
    assert!(ct <= pd / 10.0, "computed torque {ct} deg RMS against PD's {pd}");
    // With the base's motion solved, nothing is lost to the sliding base: its arm's remaining
    // error has the fixed arm's causes (the one-step lag), so it stays within twice the fixed
    // arm's. (Taken as held, the base's slide would leave the arm 0.17 deg off.)
    assert!(sliding_ct <= sliding_pd / 10.0, "sliding base: computed torque {sliding_ct} deg RMS, PD {sliding_pd}");
    assert!(sliding_ct <= 2.0 * ct, "sliding base: computed torque {sliding_ct} deg RMS, fixed base {ct}");
}

#[test]
fn computed_torque_without_a_servo_or_with_a_misspelt_name_is_located() {
    let scene = text(SCENE);
    let servo = "\n                     servo: (stiffness: 20.0, damping: 0.5, max_torque: 50.0)),";
    let gait = scene.lines().find(|l| l.contains("gait: PhaseLag")).expect("a gait");
    let no_servo = scene.replace(servo, "),").replace(&format!("{gait}\n"), "");
    let error = scene_text("arm.ron", &no_servo).map(|_| ()).expect_err("no servo").to_string();
    let line = no_servo.lines().position(|l| l.contains("control: ComputedTorque")).expect("there") + 1;
    assert!(error.contains(&format!("arm.ron:{line}:")), "{error}");
    assert!(error.contains("robots[ct].control") && error.contains("no servo"), "{error}");
    let misspelt = scene.replace("control: ComputedTorque", "control: ComputedTorques");
    let error = scene_text("arm.ron", &misspelt).map(|_| ()).expect_err("misspelt").to_string();
    let line = misspelt.lines().position(|l| l.contains("ComputedTorques")).expect("there") + 1;
    assert!(error.contains(&format!("arm.ron:{line}:")) && error.contains("Pd"), "{error}");
}
