//! Issue 14, magnitudes: every magnitude has an upper bound (`rules::MAX_*`, docs/physics.md's
//! note on bounds), so that a slip of a unit or an exponent is refused at its field, exit 2,
//! instead of diverging at the first steps (the fuzzer's exit-1 class: gravity, masses, drag,
//! gains of 1e9 to 1e300). line:col read off `bad_input::BASE` by hand.

use crate::bad_input::{BASE, broken, error_of, nekton};
use nekton::core::{Engine, EngineError, EngineSettings, Problem, Water};

/// The base scene with `field: value` inserted at its top level (after `duration: 1.0,`, line 4).
fn with_top(line: &str) -> String {
    broken("duration: 1.0,", &format!("duration: 1.0,\n    {line}"))
}

#[test]
fn gravity_and_water_beyond_their_bounds_are_refused() {
    let (line, col, field, message) = error_of(&with_top("gravity: 1.0e9,"));
    assert_eq!((line, col, field.as_str()), (5, 5, "gravity"));
    assert!(message.contains("expected at most 100 m/s^2") && message.contains("got 1e9"), "{message}");
    let (line, col, field, message) = error_of(&with_top("water: (density: 1.0e6),"));
    assert_eq!((line, col, field.as_str()), (5, 13, "water.density"));
    assert!(message.contains("at most 20000 kg/m^3"), "{message}");
    let (_, _, field, message) = error_of(&with_top("water: (current: (0.0, 1.0e3, 0.0)),"));
    assert_eq!(field, "water.current");
    assert!(message.contains("at most 100 m/s"), "{message}");
    // The engine holds library users to the same bounds.
    let settings = EngineSettings { water: Water { gravity: 1e300, ..Water::default() }, ..EngineSettings::default() };
    match Engine::new(settings) {
        Err(EngineError::Setting { what: "gravity", problem: Problem::TooLarge { max, .. } }) => assert_eq!(max, 100.0),
        other => panic!("expected gravity refused, got {:?}", other.err()),
    }
}

#[test]
fn a_mass_a_drag_and_a_gain_beyond_their_bounds_are_refused_at_their_fields() {
    // Line 13 is the tail link, line 16 the joint j1 (bad_input::BASE).
    let (line, col, field, message) = error_of(&broken("mass: 0.01", "mass: 1.0e9"));
    assert_eq!((line, col, field.as_str()), (13, 93, "robots[fish].params.links[2].mass"));
    assert!(message.contains("at most 100000 kg") || message.contains("at most 1e5 kg"), "{message}");
    let dragged = broken("mass: 0.01)", "mass: 0.01, drag: [Lumped(tangential: 1.0e300, normal: 1.0)])");
    let (line, _, field, message) = error_of(&dragged);
    assert_eq!((line, field.as_str()), (13, "robots[fish].params.links[2].drag[0]"));
    assert!(message.contains("kg/m") && message.contains("got 1e300"), "{message}");
    let servoed = broken(
        r#"child: "body", kind: Revolute(axis: (0.0, 0.0, 1.0))"#,
        r#"child: "body", kind: Revolute(axis: (0.0, 0.0, 1.0)), servo: (stiffness: 1.0e12, damping: 1.0, max_torque: 1.0)"#,
    );
    let (line, _, field, message) = error_of(&servoed);
    assert_eq!((line, field.as_str()), (16, "robots[fish].params.joints[0].servo.stiffness"));
    assert!(message.contains("N m/rad") && message.contains("got 1e12"), "{message}");
}

#[test]
fn a_bounded_value_exits_2_from_the_command_line() {
    let dir = std::env::temp_dir().join(format!("nekton-bounds-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("heavy.ron");
    std::fs::write(&path, with_top("gravity: 1.0e300,")).expect("written");
    let (code, _, err) = nekton(&["check", &path.to_string_lossy()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("heavy.ron:5:5: gravity: expected at most 100 m/s^2"), "{err}");
    assert!(BASE.contains("duration: 1.0,"));
}

#[test]
fn a_fin_law_beyond_its_bounds_is_refused_at_the_fin() {
    // A peak normal-force coefficient of 1e9 (plates have about 2) and an Oswald efficiency of 3
    // (at most 1): the engine's validator refuses both, at the link's fin.
    for law in [
        "FlatPlate(cn_max: 1.0e9, cd0: 0.1)",
        "ThinAirfoil(aspect_ratio: 4.0, cd0: 0.01, oswald: 3.0, stall_deg: 12.0, cn_max: 1.2)",
    ] {
        let fin = format!(
            "mass: 0.01, fin: (planform: Rectangle(span: 0.05, chord: 0.05), span_axis: (0.0, 1.0, 0.0), \
             normal: (0.0, 0.0, 1.0), law: {law}, strips: 4)),"
        );
        let (line, _, field, message) = error_of(&broken("mass: 0.01),", &fin));
        assert_eq!((line, field.as_str()), (13, "robots[fish].params.links[2].fin.law"), "{law}");
        assert!(message.contains("expected at most"), "{message}");
    }
}

#[test]
fn a_gait_angle_beyond_a_full_turn_is_refused() {
    // The fuzzer's swimmer with a 1e300 deg amplitude reached its servos as a 1e298 rad target.
    let text = std::fs::read_to_string(crate::support::root().join("scenes/swimmer.ron"))
        .expect("the swimmer")
        .replacen("amplitude_deg: 31.25", "amplitude_deg: 1.0e300", 1);
    let error = crate::support::scene_text("swimmer.ron", &text).map(|_| ()).expect_err("refused").to_string();
    assert!(error.contains("gait.amplitude_deg: expected at most 360 deg in size"), "{error}");
}
