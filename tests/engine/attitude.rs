//! Angles continuous along a run: a body looping in pitch reads past 90 deg and on to a whole turn
//! in its cycles table and in a calibration's track of its run, its yaw not flipped.

use crate::support::engine;
use nekton::run::calibration::{Column, RunTrack};
use nekton::run::{RunControl, run_scene};

#[test]
fn a_body_looping_in_pitch_reads_a_whole_turn_in_its_cycles_and_its_track() {
    // tests/scenes/looping_body.ron, worked by hand there: 90 deg/s nose up from 4.545 deg at the
    // end of its push (0.1 s), cycles of 1 s. Measured, the rate creeps up by 0.008 deg/s a
    // second (rapier's gyroscopic step rescales the angular momentum to its length in f32 every
    // step, a bias of about 6e-8 a step), so the angles are held to 0.1 deg and the rates to
    // 0.05 deg/s; the angle read from the formulas alone would fold to 85.455 deg at the first
    // cycle's end and flip the yaw to 180.
    let mut e = engine("tests/scenes/looping_body.ron");
    let mut track = RunTrack::new("looper");
    run_scene(&mut e, 4.1, 1, &mut [&mut track], RunControl::default()).expect("the run");
    let cycles = &e.cycles()[0].1;
    assert_eq!(cycles.len(), 4, "{cycles:?}");
    for (cycle, expected) in cycles.iter().zip([94.545, 184.545, 274.545, 364.545]) {
        println!(
            "cycle {}: final pitch {:.4} deg (expected {expected}), yaw {:.2e} deg, mean pitch rate {:.4} deg/s",
            cycle.index, cycle.final_pitch_deg, cycle.final_yaw_deg, cycle.mean_pitch_rate_deg_s
        );
        assert!((cycle.final_pitch_deg - expected).abs() < 0.1, "{cycle:?}");
        assert!(cycle.final_yaw_deg.abs() < 0.01, "the yaw stays (not flipped past the vertical): {cycle:?}");
        assert!((cycle.mean_pitch_rate_deg_s - 90.0).abs() < 0.05, "{cycle:?}");
        assert!((cycle.max_pitch_rate_deg_s - 90.0).abs() < 0.05, "{cycle:?}");
    }
    // The track's pitch is the pose's (positive nose down): -184.545 deg at 2.1 s, its roll and
    // yaw level all the way.
    let pitch = track.at(Column::Pitch, 2.1).expect("sampled at 2.1 s");
    assert!((pitch + 184.545).abs() < 0.1, "pitch {pitch}");
    for t in [0.5, 1.2, 2.1, 3.0, 4.0] {
        let (roll, yaw) = (track.at(Column::Roll, t).expect("roll"), track.at(Column::Yaw, t).expect("yaw"));
        assert!(roll.abs() < 0.01 && yaw.abs() < 0.01, "at {t} s: roll {roll}, yaw {yaw}");
    }
}
