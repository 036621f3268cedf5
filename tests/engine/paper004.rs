//! Paper 004's SEAMOUR: the flow-tank stroke and the two-segment foreflipper's passive hinge (its
//! cases C4-C6 run through the validation library: tests/engine/validation.rs).

use crate::support::scene;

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
