//! A robot's published speed (`reference`) printed beside its simulated one, the demo's among them,
//! and the tail-beat metrics only where a robot beats its tail.

use crate::bad_input::nekton;
use crate::support::{edited, scene_text, steps};

/// The demo (`nekton run` with no scene) is paper 000's fish: its summary row, and the line that
/// sets its speed beside the 0.25 m/s of the paper's Table 3 (1.0 Hz), held to C1's +-30 % band.
#[test]
fn the_demo_is_paper_000s_fish_beside_its_published_speed() {
    let (code, out, err) = nekton(&["run", "--quiet"]);
    assert_eq!(code, Some(0), "{err}");
    let row = out.lines().find(|l| l.starts_with("fish000 ")).unwrap_or_else(|| panic!("the fish's row: {out}"));
    let u: f64 = row.split_whitespace().nth(3).and_then(|w| w.parse().ok()).expect("U in the row");
    let difference = 100.0 * (u - 0.25) / 0.25;
    assert!(difference.abs() <= 30.0, "U {u} m/s is outside the +-30 % band of 0.25 m/s");
    let line = out.lines().find(|l| l.starts_with("fish000: U ")).unwrap_or_else(|| panic!("the reference: {out}"));
    let expected = format!(
        "fish000: U {u:.4} m/s, published 0.2500 m/s ({difference:+.1} %, within its +-30 % band): paper 000, Table 3"
    );
    assert!(line.starts_with(&expected), "{line}\nexpected it to start with\n{expected}");
    let st: f64 = row.split_whitespace().nth(6).and_then(|w| w.parse().ok()).expect("a Strouhal number");
    assert!((0.2..=0.4).contains(&st), "the demo cruises at St {st}, outside the 0.2-0.4 of swimming fish");
}

#[test]
fn a_run_that_sets_a_robots_value_shows_its_published_speed_without_comparing() {
    // The published 0.25 m/s is at the scene's 1.0 Hz: at 1.5 Hz, by name or by index, it is not
    // compared; a value of the water (not the robot's) leaves the comparison.
    for path in ["robots[fish000].gait.frequency", "robots[0].gait.frequency"] {
        let set = format!("{path}=1.5");
        let (code, out, err) = nekton(&["run", "--quiet", "--duration", "2", "--set", &set]);
        assert_eq!(code, Some(0), "{err}");
        let line = out.lines().find(|l| l.starts_with("fish000: U ")).unwrap_or_else(|| panic!("the reference: {out}"));
        assert!(line.contains(&format!("for the scene as written, not compared: this run set {path}")), "{line}");
    }
    let (code, out, err) = nekton(&["run", "--quiet", "--duration", "2", "--set", "water.density=1000"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("published 0.2500 m/s ("), "{out}");
}

#[test]
fn a_reference_that_is_not_a_source_and_a_speed_is_refused_at_its_field() {
    let scene = "scenes/p000_three_link_fish.ron";
    let written = "speed: 0.25, band: 0.3)";
    for (to, field, says) in [
        (
            "speed: -0.25, band: 0.3)",
            "robots[fish000].reference.speed",
            "expected a published forward speed in (0, 100] m/s, got -0.25",
        ),
        ("speed: 1e9, band: 0.3)", "robots[fish000].reference.speed", "got 1000000000"),
        ("speed: 0.25, band: 1.5)", "robots[fish000].reference.band", "expected a relative band in (0, 1]"),
        ("speed: 0.25, band: 0.0)", "robots[fish000].reference.band", "got 0"),
        ("speed: 0.25, band: 0.3, unit: \"m/s\")", "`unit`", "expected one of `source`, `speed`, or `band`"),
    ] {
        let error = scene_text("fish.ron", &edited(scene, written, to)).err().unwrap_or_else(|| panic!("{to} loaded"));
        let message = error.to_string();
        assert!(message.contains(field) && message.contains(says), "{to}: {message}");
        assert!(message.contains("fish.ron:"), "{to}: the place in the file is named: {message}");
    }
    let blank = edited(
        scene,
        "source: \"paper 000, Table 3: its own simulator's speed at 1.0 Hz, links optimised\"",
        "source: \"  \"",
    );
    let Err(error) = scene_text("fish.ron", &blank) else { panic!("a blank source is refused") };
    let message = error.to_string();
    assert!(
        message.contains("robots[fish000].reference.source") && message.contains("expected the number's source"),
        "{message}"
    );
}

#[test]
fn the_tail_beat_metrics_are_given_only_for_a_robot_that_beats_its_tail() {
    // The rower rows its pectoral fins (a Rowing gait): no Strouhal number, no A/L, unless its
    // scene says that it beats its tail; its speed is the same either way. 10 s at 0.5 ms: 6 s of
    // settling, then whole cycles of 0.66 s.
    let rower = "scenes/p002_labriform_rower.ron";
    let summary = |text: &str| {
        let mut e = scene_text("rower.ron", text).expect("loads").build_engine().expect("builds");
        steps(&mut e, 20_000);
        e.summaries().into_iter().next().expect("the rower")
    };
    let rows = summary(&crate::support::text(rower));
    assert!(rows.cycles > 0, "whole cycles after 6 s of settling: {rows:?}");
    assert_eq!((rows.strouhal, rows.amplitude_ratio), (None, None), "{rows:?}");
    let said = summary(&edited(rower, "metrics: (settling: 6.0)", "metrics: (settling: 6.0, tail_beat: true)"));
    assert!(said.strouhal.is_some() && said.amplitude_ratio.is_some(), "{said:?}");
    assert_eq!(said.forward_speed, rows.forward_speed, "the metrics change nothing of the run");
}
