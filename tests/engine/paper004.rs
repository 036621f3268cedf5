//! Paper 004's SEAMOUR: the flow-tank stroke and the two-segment foreflipper's passive hinge (its
//! cases C4-C6 run through the validation library: tests/engine/validation.rs).

use crate::support::{edited, scene, scene_text};
use glam::DVec3;

/// `|n . v_hat|` of the left foreflipper over the characteristic stroke, dry: the shipped scene
/// held fixed, without gravity, its flippers without added mass or drag (so that nothing but the
/// servos moves them), sampled every 10 ms as `(t, |n . v_hat|)` where the flipper's centre moves
/// faster than 0.05 m/s; `n` its face normal, `v_hat` the direction its centre sweeps.
fn left_flipper_facing() -> Vec<(f64, f64)> {
    let text = edited(
        "scenes/p004_sealion.ron",
        "pose: (position: (0.0, 0.0, 1.22)),",
        "pose: (position: (0.0, 0.0, 1.22)),\n            mount: Fixed,",
    );
    let text = text.replacen("duration: 9.0,", "duration: 3.0,\n    gravity: 0.0,", 1);
    let text = text.replacen(
        "added_mass: 0.99,\n                              cd_normal: 1.28, cd_plane: 0.08,",
        "added_mass: 0.0,\n                              cd_normal: 0.0, cd_plane: 0.0,",
        1,
    );
    assert!(text.contains("added_mass: 0.0,\n                              cd_normal: 0.0"), "the flipper made dry");
    let loaded = scene_text("dry.ron", &text).expect("the dry stroke reads");
    let mut e = loaded.build_engine().expect("builds");
    let mut samples = Vec::new();
    for step in 1..=3000 {
        e.step().expect("no divergence");
        if step % 10 == 0 {
            let s = e.link_state("seamour", "fore_left").expect("the left flipper");
            let (n, v) = (s.rotation.as_dquat() * DVec3::Y, s.linear_velocity.as_dvec3());
            if v.length() > 0.05 {
                samples.push((e.time(), n.dot(v.normalize()).abs()));
            }
        }
    }
    samples
}

#[test]
fn the_foreflipper_paddles_broadside_and_recovers_feathered() {
    // The Simscape model's chain and zero pose (plugins/nekton_sealion) with its signs: in the
    // recovery, 0.36-0.65 s, the roll is held at 90 deg and the pitch at 0, so the yaw swings the
    // flipper forward in the horizontal plane with its face horizontal, edge-on to its motion:
    // |n . v_hat| = 0 by the kinematics. In the paddle, 1.15-1.40 s, the pitch is held at 83 deg
    // and the yaw sweeps the flipper from below the body back along it while the roll unwinds from
    // 45 deg to 0: by the kinematics |n . v_hat| is at least 0.89 there (the face at most 27 deg
    // from broadside, worked through the joint chain at 10 ms steps). The servos track within
    // 10 deg (the flow-tank test's bound is 12 with water), which moves either bound by at most
    // sin 10 deg = 0.17: recovery at most 0.17, paddle at least 0.89 - 0.17 = 0.72.
    let samples = left_flipper_facing();
    let within = |lo: f64, hi: f64| samples.iter().filter(move |(t, _)| *t >= lo && *t <= hi).map(|(_, c)| *c);
    let recovery = within(0.36, 0.65).fold(0.0, f64::max);
    let paddle = within(1.15, 1.40).fold(1.0, f64::min);
    println!("recovery: |n . v_hat| at most {recovery:.3}; paddle: at least {paddle:.3}");
    assert!(within(0.36, 0.65).count() >= 20 && within(1.15, 1.40).count() >= 20, "sampled both phases");
    assert!(recovery <= 0.17, "the recovery is not feathered: {recovery}");
    assert!(paddle >= 0.72, "the paddle is not broadside: {paddle}");
}

#[test]
fn the_flow_tank_stroke_is_tracked_and_the_passive_hinge_bends() {
    // tests/scenes/sealion_flow_tank.ron: the rig held fixed, the left foreflipper in two
    // segments. The servos follow the pchip tables within 12 deg (their peak rates reach
    // 400 deg/s); the passive hinge, driven by nothing but the water and the flipper's motion,
    // bends by more than 5 deg and its servo never saturates.
    let loaded = scene("tests/scenes/sealion_flow_tank.ron");
    let mut e = loaded.build_engine().expect("builds");
    let (mut worst, mut hinge, mut saturated) = (0.0f64, 0.0f64, false);
    for _ in 0..(loaded.duration / loaded.settings.dt).round() as u64 {
        e.step().expect("no divergence");
        for j in e.robot_reports()[0].joints.iter() {
            if ["fore_left_pitch", "fore_left_yaw", "fore_left_roll"].contains(&j.name.as_str()) {
                worst = worst.max((j.state.angle - j.target.angle).abs().to_degrees());
            }
            if j.name == "fore_left_hinge" {
                hinge = hinge.max(j.state.angle.abs().to_degrees());
                saturated |= j.state.saturated;
                assert_eq!(j.target.angle, 0.0, "no track drives the hinge");
            }
        }
    }
    println!("flow-tank stroke: worst tracking error {worst:.2} deg; passive hinge up to {hinge:.1} deg");
    assert!(worst < 12.0, "tracking error {worst} deg");
    assert!(hinge > 5.0 && !saturated, "the hinge bends ({hinge} deg) passively");
}

#[test]
fn a_trajectory_table_that_goes_back_in_time_is_located() {
    let text = std::fs::read_to_string(crate::support::root().join("scenes/p004_sealion.ron")).expect("shipped");
    let text = text.replacen("(0.92, 100.0), (1.07, 100.0)", "(1.07, 100.0), (0.92, 100.0)", 1);
    let error = crate::support::scene_text("s.ron", &text).map(|_| ()).expect_err("rejected").to_string();
    assert!(
        error.contains(
            "robots[seamour].gait.tracks[2]: the table is not increasing in time at row 2 (0.92 s after 1.07 s)"
        ),
        "{error}"
    );
}

#[test]
fn the_foreflipper_carries_the_rotational_added_inertia_of_its_plate() {
    // Strip theory for a plate of span L = 0.27 m with Table 1's 0.99 kg normal added mass: about
    // its chord (z at the zero pose), m_a L^2 / 12 = 0.99 0.27^2 / 12 = 6.014e-3 kg m^2 for a long
    // plate; the exact elliptic plate's end correction at this aspect ratio (3.9, docs/physics.md
    // 2.5) takes off about a tenth, so within 15 % below. About its span (feathering), a small but
    // nonzero term.
    let e = crate::support::engine("scenes/p004_sealion.ron");
    let report =
        e.link_reports().into_iter().find(|r| r.robot == "seamour" && r.link == "fore_left").expect("a flipper");
    let rotational = report.added_mass.rotational;
    println!("fore_left M22 diag {rotational:?} kg m^2");
    assert!(rotational.z <= 6.014e-3 && rotational.z >= 0.85 * 6.014e-3, "about the chord: {}", rotational.z);
    assert!(rotational.x > 0.0 && rotational.x < 0.1 * rotational.z, "about the span: {}", rotational.x);
    assert!((report.added_mass.translational.y - 0.99).abs() < 1e-12, "normal: {:?}", report.added_mass.translational);
}
