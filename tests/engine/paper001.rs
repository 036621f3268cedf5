//! Paper 001's BCF fish with pectoral fins (scenes/p001_bcf_fish.ron): it swims forward and its
//! joint torques are reported.

use crate::support::scene;

#[test]
fn the_001_fish_swims_forward_and_reports_its_joint_torques() {
    let loaded = scene("scenes/p001_bcf_fish.ron");
    let mut engine = loaded.build_engine().expect("builds");
    let mut peak = [0.0f64; 4];
    let mut work = 0.0;
    for _ in 0..(loaded.duration / loaded.settings.dt).round() as u64 {
        engine.step().expect("no divergence");
        let report = engine.robot_reports().remove(0);
        for (p, j) in peak.iter_mut().zip(&report.joints) {
            *p = p.max(j.state.torque.abs());
        }
        work = report.joints.iter().map(|j| j.metrics.positive_work).sum();
    }
    let s = engine.summaries().remove(0);
    println!(
        "001 fish: U = {:.4} m/s ({:.3} BL/s), St = {:.3}; peak |torque| per joint {peak:.4?} N m; positive work {work:.3} J",
        s.forward_speed,
        s.body_lengths_per_second,
        s.strouhal.unwrap_or(f64::NAN)
    );
    assert!(s.body_lengths_per_second > 0.1, "swims head first: {} BL/s", s.body_lengths_per_second);
    let names: Vec<String> = engine.robot_reports()[0].joints.iter().map(|j| j.name.clone()).collect();
    assert_eq!(names, ["j1", "j2", "pectoral_left", "pectoral_right"], "four actuated joints");
    assert!(peak[0] > 1e-3 && peak[1] > 1e-3, "the body joints work: {peak:?}");
    assert!(peak.iter().all(|&t| t <= 0.35 + 1e-9), "within the servo's 0.35 N m: {peak:?}");
    assert!(work > 0.0, "the servos do positive work");
}
