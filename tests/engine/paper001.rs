//! Paper 001's BCF fish with pectoral fins (scenes/p001_bcf_fish.ron): it swims forward under
//! computed torque, as the paper drives it, and its joint torques and tracking are reported beside
//! the same servos' PD alone.

use crate::support::{edited, scene_text};

/// What one run of the fish gives.
struct Run {
    speed: f64,
    body_lengths_per_second: f64,
    /// Peak |torque| per joint, N m.
    peak: [f64; 4],
    /// RMS of the angle error per joint after settling (20 s), deg.
    rms: [f64; 4],
    /// Positive work of all joints, J.
    work: f64,
    names: Vec<String>,
}

fn run(text: &str) -> Run {
    let loaded = scene_text("p001_bcf_fish.ron", text).expect("loads");
    let mut engine = loaded.build_engine().expect("builds");
    let (mut peak, mut sums, mut samples) = ([0.0f64; 4], [0.0f64; 4], 0);
    let dt = loaded.settings.dt;
    for n in 1..=(loaded.duration / dt).round() as u64 {
        engine.step().expect("no divergence");
        let report = engine.robot_reports().remove(0);
        assert_eq!(report.joints.len(), 4, "the fish's four actuated joints");
        for (p, j) in peak.iter_mut().zip(&report.joints) {
            *p = p.max(j.state.torque.abs());
        }
        if n as f64 * dt > 20.0 {
            samples += 1;
            for (sum, j) in sums.iter_mut().zip(&report.joints) {
                let target = engine.joint_target("fish001", &j.name).expect("the joint");
                *sum += (j.state.angle - target.angle).powi(2);
            }
        }
    }
    let report = engine.robot_reports().remove(0);
    let s = engine.summaries().remove(0);
    Run {
        speed: s.forward_speed,
        body_lengths_per_second: s.body_lengths_per_second,
        peak,
        rms: sums.map(|sum| (sum / samples as f64).sqrt().to_degrees()),
        work: report.joints.iter().map(|j| j.metrics.positive_work).sum(),
        names: report.joints.iter().map(|j| j.name.clone()).collect(),
    }
}

#[test]
fn the_001_fish_swims_forward_under_computed_torque_and_tracks_closer_than_pd_alone() {
    let path = "scenes/p001_bcf_fish.ron";
    let computed = run(&crate::support::text(path));
    let pd = run(&edited(path, "control: ComputedTorque,", "control: Pd,"));
    for (name, r) in [("computed torque", &computed), ("PD alone", &pd)] {
        println!(
            "001 fish, {name}: U = {:.4} m/s ({:.3} BL/s); peak |torque| per joint {:.4?} N m; RMS tracking error \
             after 20 s {:.3?} deg; positive work {:.3} J",
            r.speed, r.body_lengths_per_second, r.peak, r.rms, r.work
        );
    }
    assert_eq!(computed.names, ["j1", "j2", "pectoral_left", "pectoral_right"], "four actuated joints");
    for r in [&computed, &pd] {
        assert!(r.body_lengths_per_second > 0.1, "swims head first: {} BL/s", r.body_lengths_per_second);
        assert!(r.peak[0] > 1e-3 && r.peak[1] > 1e-3, "the body joints work: {:?}", r.peak);
        assert!(r.peak.iter().all(|&t| t <= 0.35 + 1e-9), "within the servo's 0.35 N m: {:?}", r.peak);
        assert!(r.work > 0.0, "the servos do positive work");
    }
    // The body joints follow the wave closer with the dynamics fed forward.
    for k in 0..2 {
        assert!(computed.rms[k] < pd.rms[k], "joint {k}: {:?} against PD's {:?}", computed.rms, pd.rms);
    }
}
