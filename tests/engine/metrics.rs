//! The Measure set's metrics through scene files, against hand-worked numbers.

use crate::support::{assert_close, engine, steps};

#[test]
fn cycle_metrics_of_a_flapping_tail() {
    // tests/scenes/flapping_tail.ron: tail excursion 0.1 m; positive work 3.6437e-3 J per cycle,
    // net 0; 2 %. Settling is three periods (3 s): cycles from 3 s to 8 s.
    let mut e = engine("tests/scenes/flapping_tail.ron");
    steps(&mut e, 8000);
    let (_, cycles) = e.cycles().remove(0);
    assert_eq!(cycles.len(), 5, "five whole cycles from 3 s to 8 s");
    assert!((cycles[0].start - 3.0).abs() < 1.5e-3 && (cycles[4].end - 8.0).abs() < 1.5e-3, "{cycles:?}");
    for c in &cycles {
        assert_close("tail excursion", c.tail_excursion, 0.1, 0.02);
        assert_close("positive work per cycle", c.positive_work, 3.6437e-3, 0.02);
        assert!(c.net_work.abs() < 0.02 * 3.6437e-3, "net work per cycle {}", c.net_work);
        assert!(c.surge == 0.0 && c.heave == 0.0, "the base is fixed");
    }
    let summary = &e.summaries()[0];
    assert_eq!(summary.cycles, 5);
    assert_close("A/L", summary.amplitude_ratio.expect("cycles"), 0.1 / summary.body_length, 0.02);
    assert_close("mean positive power", summary.mean_positive_power, 3.6437e-3, 0.02);
    assert!(summary.strouhal.is_none(), "no Strouhal number without forward speed");
}

#[test]
fn forward_speed_over_whole_cycles_after_settling() {
    // tests/scenes/towed_sphere.ron: U = 0.504627 m/s, 1 %; five 1 s cycles from 8 s to 13 s.
    let mut e = engine("tests/scenes/towed_sphere.ron");
    steps(&mut e, 13_000);
    let summary = &e.summaries()[0];
    assert_eq!(summary.cycles, 5);
    assert_close("towed sphere forward speed", summary.forward_speed, 0.504627, 0.01);
    let (_, cycles) = e.cycles().remove(0);
    for c in &cycles {
        assert_close("cycle surge", c.surge, 0.504627, 0.01);
        assert_close("cycle mean speed", c.mean_speed, 0.504627, 0.01);
        // The mass literal 0.523599 is 2.2e-7 kg over rho V: the sphere sinks by about 1e-4 m in 13 s.
        assert!(c.heave.abs() < 1e-4 && c.final_pitch_deg.abs() < 1e-3 && c.final_yaw_deg.abs() < 1e-3, "{c:?}");
    }
}
