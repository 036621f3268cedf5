//! Gait fields that silence a joint: every combination of a gait's fields that would
//! leave a driven joint without motion, or cancel two motions, is refused or warned at its field
//! (`docs/physics.md` section 7.14, `crates/nekton_scene/src/gait/silence.rs`), through the real
//! path: scene text, loaded. The line:col literals were counted by hand on [`BASE`]: its gait is
//! on line 9 and starts at column 19; a table's track `i` is on line `10 + i` from column 17.

use crate::bad_input::error_of;
use crate::support::{root, scene, scene_text};

/// Two links behind a head, both joints servoed, head first; `GAIT` is replaced by the gait.
const BASE: &str = r#"(
    version: 1,
    dt: 0.001,
    duration: 1.0,
    robots: [
        (
            name: "fish",
            morphology: "chain",
            gait: GAIT,
            params: (
                links: [
                    (name: "head", shape: Sphere(radius: 0.05), mass: 0.5),
                    (name: "body", shape: Capsule(radius: 0.02, length: 0.1), mass: 0.1),
                    (name: "tail", shape: Plate(chord: 0.05, span: 0.05, thickness: 0.002), mass: 0.01),
                ],
                joints: [
                    (name: "j1", parent: "head", child: "body", kind: Revolute(axis: (0.0, 0.0, 1.0)),
                     parent_anchor: (-0.05, 0.0, 0.0), child_anchor: (0.05, 0.0, 0.0),
                     servo: (stiffness: 1.0, damping: 0.1, max_torque: 1.0)),
                    (name: "j2", parent: "body", child: "tail", kind: Revolute(axis: (0.0, 0.0, 1.0)),
                     parent_anchor: (-0.05, 0.0, 0.0), child_anchor: (0.025, 0.0, 0.0),
                     servo: (stiffness: 1.0, damping: 0.1, max_torque: 1.0)),
                ],
            ),
        ),
    ],
)
"#;

/// The base scene with `gait`.
fn with_gait(gait: &str) -> String {
    BASE.replacen("GAIT", gait, 1)
}

/// The base scene with the second joint's servo removed: one driven joint, `j1`.
fn one_driven_joint(gait: &str) -> String {
    let servo = concat!(
        "child_anchor: (0.025, 0.0, 0.0),\n",
        "                     servo: (stiffness: 1.0, damping: 0.1, max_torque: 1.0)),"
    );
    assert!(BASE.contains(servo), "the base scene's second servo");
    with_gait(gait).replacen(servo, "child_anchor: (0.025, 0.0, 0.0)),", 1)
}

/// A table gait, one track a line: track `i` on line `10 + i`, from column 17.
fn tables(tracks: &[&str]) -> String {
    let lines: String = tracks.iter().map(|t| format!("                {t},\n")).collect();
    with_gait(&format!("Tables(tracks: [\n{lines}            ])"))
}

/// The scene's warnings as (line, col, field, message); it must load.
fn warnings_of(text: &str) -> Vec<(usize, usize, String, String)> {
    let loaded = scene_text("gait.ron", text).unwrap_or_else(|e| panic!("a warning is not an error: {e}"));
    loaded.warnings.into_iter().map(|w| (w.location.line, w.location.col, w.field, w.message)).collect()
}

/// The scene's one warning.
fn warning_of(text: &str) -> (usize, usize, String, String) {
    let mut found = warnings_of(text);
    assert_eq!(found.len(), 1, "{found:?}");
    found.remove(0)
}

// Refused.

#[test]
fn a_table_without_tracks_is_refused() {
    let (line, col, field, message) = error_of(&with_gait("Tables(tracks: [])"));
    assert_eq!((line, col, field.as_str()), (9, 26, "robots[fish].gait.tracks"));
    assert!(message.contains("expected at least one track"), "{message}");
}

#[test]
fn a_second_track_on_one_joint_is_refused() {
    // The two would add up, and here cancel: j1 would never move.
    let (line, col, field, message) = error_of(&tables(&[
        r#"(joint: "j1", rows: [(0.0, 0.0), (0.5, 20.0), (1.0, 0.0)])"#,
        r#"(joint: "j1", scale: -1.0, rows: [(0.0, 0.0), (0.5, 20.0), (1.0, 0.0)])"#,
    ]));
    assert_eq!((line, col, field.as_str()), (11, 18, "robots[fish].gait.tracks[1].joint"));
    assert!(message.contains("joint `j1` already has a track (tracks[0])"), "{message}");
}

#[test]
fn a_row_before_zero_seconds_is_refused() {
    let (line, col, field, message) = error_of(&tables(&[r#"(joint: "j1", rows: [(-0.5, 10.0), (0.5, 20.0)])"#]));
    assert_eq!((line, col, field.as_str()), (10, 31, "robots[fish].gait.tracks[0].rows"));
    assert!(message.contains("row 0 is at -0.5 s") && message.contains("never reached"), "{message}");
}

#[test]
fn a_period_shorter_than_its_table_is_refused() {
    let (line, col, field, message) =
        error_of(&tables(&[r#"(joint: "j2", period: 0.4, rows: [(0.0, 0.0), (0.5, 20.0), (1.0, 0.0)])"#]));
    assert_eq!((line, col, field.as_str()), (10, 31, "robots[fish].gait.tracks[0].period"));
    assert!(message.contains("0.4 s is shorter than the table, whose rows run to 1 s"), "{message}");
}

#[test]
fn zero_cycles_of_a_periodic_track_are_refused() {
    let (line, col, field, message) =
        error_of(&tables(&[r#"(joint: "j1", period: 1.0, cycles: 0, rows: [(0.0, 0.0), (0.5, 20.0), (1.0, 10.0)])"#]));
    assert_eq!((line, col, field.as_str()), (10, 44, "robots[fish].gait.tracks[0].cycles"));
    assert!(message.contains("0 repeats play nothing"), "{message}");
}

#[test]
fn a_serpenoid_with_a_whole_number_of_waves_per_joint_is_refused() {
    // Two driven joints, two waves: the amplitude 2 alpha_0 sin(2 pi / 2) is 0.
    let (line, col, field, message) = error_of(&with_gait("Serpenoid(winding_deg: 30.0, waves: 2.0, frequency: 1.0)"));
    assert_eq!((line, col, field.as_str()), (9, 48, "robots[fish].gait.waves"));
    assert!(message.contains("2 waves on 2 driven joints"), "{message}");
    // One wave on two joints moves them (sin(pi / 2) = 1).
    assert!(warnings_of(&with_gait("Serpenoid(winding_deg: 30.0, waves: 1.0, frequency: 1.0)")).is_empty());
}

#[test]
fn two_cpg_changes_at_one_time_are_refused() {
    let cpg = "Cpg(frequency: 1.0, amplitude_deg: 20.0, phase_lag_deg: 45.0, changes: [(at: 0.5, frequency: 2.0, \
               amplitude_deg: 20.0), (at: 0.5, frequency: 1.5, amplitude_deg: 10.0)])";
    let (line, col, field, message) = error_of(&with_gait(cpg));
    assert_eq!((line, col, field.as_str()), (9, 81, "robots[fish].gait.changes[1].at"));
    assert!(message.contains("changes[0] is never applied"), "{message}");
}

#[test]
fn a_link_deployed_and_retracted_at_once_is_refused() {
    let switch = "Switch(from: PhaseLag(amplitude_deg: 20.0, frequency: 1.0, phase_lag_deg: 45.0), \
                  to: PhaseLag(amplitude_deg: 10.0, frequency: 1.0, phase_lag_deg: 45.0), at: 0.5, blend: 0.2, \
                  deploy: [\"tail\"], retract: [\"tail\"])";
    let (line, col, field, message) = error_of(&with_gait(switch));
    assert_eq!((line, col, field.as_str()), (9, 211, "robots[fish].gait.retract[0]"));
    assert!(message.contains("`tail` is deploy[0] too"), "{message}");
}

// Refused by the older rules, listed here because they too would leave a joint still.

#[test]
fn a_phase_lag_without_frequency_is_refused() {
    let (line, col, field, _) =
        error_of(&with_gait("PhaseLag(amplitude_deg: 20.0, frequency: 0.0, phase_lag_deg: 45.0)"));
    assert_eq!((line, col, field.as_str()), (9, 49, "robots[fish].gait.frequency"));
}

#[test]
fn a_track_on_a_joint_without_a_servo_is_refused() {
    let (line, col, field, message) =
        error_of(&one_driven_joint(r#"Tables(tracks: [(joint: "j2", rows: [(0.0, 0.0), (1.0, 20.0)])])"#));
    assert_eq!((line, col, field.as_str()), (9, 26, "robots[fish].gait.tracks[0]"));
    assert!(message.contains("no servoed joint named `j2`; they are j1"), "{message}");
}

#[test]
fn a_table_with_two_rows_at_one_time_is_refused() {
    let (line, col, field, message) =
        error_of(&with_gait(r#"Tables(tracks: [(joint: "j1", rows: [(0.0, 0.0), (0.5, 20.0), (0.5, 10.0)])])"#));
    assert_eq!((line, col, field.as_str()), (9, 26, "robots[fish].gait.tracks[0]"));
    assert!(message.contains("not increasing in time at row 2 (0.5 s after 0.5 s)"), "{message}");
}

// Warned: a legitimate way to hold joints still, with fields then without effect.

#[test]
fn a_phase_lag_of_zero_amplitude_is_warned() {
    let (line, col, field, message) =
        warning_of(&with_gait("PhaseLag(amplitude_deg: 0.0, frequency: 1.0, phase_lag_deg: 45.0)"));
    assert_eq!((line, col, field.as_str()), (9, 28, "robots[fish].gait.amplitude_deg"));
    assert!(message.contains("the wave moves no joint"), "{message}");
}

#[test]
fn weights_of_zero_on_every_driven_joint_are_warned() {
    let gait = "PhaseLag(amplitude_deg: 20.0, frequency: 1.0, phase_lag_deg: 45.0, weights: [0.0, 0.0])";
    let (line, col, field, message) = warning_of(&with_gait(gait));
    assert_eq!((line, col, field.as_str()), (9, 86, "robots[fish].gait.weights"));
    assert!(message.contains("every driven joint's weight is 0"), "{message}");
    // A weight of 0 on one joint holds it straight, as weights are for: no warning.
    assert!(warnings_of(&with_gait(&gait.replace("[0.0, 0.0]", "[0.0, 1.0]"))).is_empty());
}

#[test]
fn a_serpenoid_without_winding_is_warned() {
    let (line, col, field, message) = warning_of(&with_gait("Serpenoid(winding_deg: 0.0, waves: 1.0, frequency: 1.0)"));
    assert_eq!((line, col, field.as_str()), (9, 29, "robots[fish].gait.winding_deg"));
    assert!(message.contains("the curve moves no joint"), "{message}");
}

#[test]
fn a_body_wave_without_an_envelope_is_warned() {
    // amplitude, c1 and c2 all left at 0: the warning is at the gait, where amplitude would go.
    let (line, col, field, message) = warning_of(&with_gait("BodyWave(wavelength: 0.4, frequency: 1.0)"));
    assert_eq!((line, col, field.as_str()), (9, 19, "robots[fish].gait.amplitude"));
    assert!(message.contains("amplitude, c1 and c2 are all 0"), "{message}");
}

#[test]
fn a_rowing_stroke_of_zero_amplitude_is_warned() {
    let (line, col, field, message) =
        warning_of(&with_gait("Rowing(amplitude_deg: 0.0, frequency: 1.0, ratio: 3.0, start_deg: 10.0)"));
    assert_eq!((line, col, field.as_str()), (9, 26, "robots[fish].gait.amplitude_deg"));
    assert!(message.contains("the stroke moves no joint"), "{message}");
}

#[test]
fn a_mirrored_stroke_on_one_joint_is_warned() {
    let (line, col, field, message) =
        warning_of(&one_driven_joint("Rowing(amplitude_deg: 40.0, frequency: 1.0, ratio: 3.0, mirror: true)"));
    assert_eq!((line, col, field.as_str()), (9, 75, "robots[fish].gait.mirror"));
    assert!(message.contains("the robot has one driven joint"), "{message}");
}

#[test]
fn a_cpg_that_never_gains_amplitude_is_warned() {
    let (line, col, field, message) =
        warning_of(&with_gait("Cpg(frequency: 1.0, amplitude_deg: 0.0, phase_lag_deg: 45.0)"));
    assert_eq!((line, col, field.as_str()), (9, 39, "robots[fish].gait.amplitude_deg"));
    assert!(message.contains("no change raises it"), "{message}");
    // Starting at rest and swimming from 0.5 s is a gait: no warning.
    let later = "Cpg(frequency: 1.0, amplitude_deg: 0.0, phase_lag_deg: 45.0, changes: [(at: 0.5, frequency: 1.0, \
                 amplitude_deg: 20.0)])";
    assert!(warnings_of(&with_gait(later)).is_empty());
}

#[test]
fn a_track_of_scale_zero_is_warned() {
    let (line, col, field, message) =
        warning_of(&tables(&[r#"(joint: "j1", scale: 0.0, rows: [(0.0, 0.0), (0.5, 20.0), (1.0, 0.0)])"#]));
    assert_eq!((line, col, field.as_str()), (10, 31, "robots[fish].gait.tracks[0].scale"));
    assert!(message.contains("holds joint `j1` at zero, as no track would"), "{message}");
}

#[test]
fn a_track_of_zero_angles_is_warned() {
    let (line, col, field, message) = warning_of(&tables(&[
        r#"(joint: "j1", rows: [(0.0, 10.0), (1.0, 0.0)])"#,
        r#"(joint: "j2", rows: [(0.0, 0.0), (1.0, 0.0)])"#,
    ]));
    assert_eq!((line, col, field.as_str()), (11, 31, "robots[fish].gait.tracks[1].rows"));
    assert!(message.contains("every angle is 0: the track holds joint `j2` at zero"), "{message}");
    // A constant angle that is not 0 is a pose (tests/scenes/servo_limits.ron): no warning.
    assert!(warnings_of(&tables(&[r#"(joint: "j1", rows: [(0.0, 30.0), (1.0, 30.0)])"#])).is_empty());
}

#[test]
fn a_period_longer_than_its_rows_is_warned() {
    let (line, col, field, message) =
        warning_of(&tables(&[r#"(joint: "j1", period: 2.0, rows: [(0.0, 0.0), (0.5, 20.0), (1.0, 10.0)])"#]));
    assert_eq!((line, col, field.as_str()), (10, 31, "robots[fish].gait.tracks[0].period"));
    assert!(message.contains("the rows cover 0 s to 1 s of the 2 s period"), "{message}");
    assert!(message.contains("held still for 1 s of every cycle"), "{message}");
    assert!(message.contains("jumps from the last row's 10 deg to the first row's 0 deg"), "{message}");
}

#[test]
fn cycles_without_a_period_are_warned() {
    let (line, col, field, message) =
        warning_of(&tables(&[r#"(joint: "j1", cycles: 3, rows: [(0.0, 0.0), (0.5, 20.0), (1.0, 0.0)])"#]));
    assert_eq!((line, col, field.as_str()), (10, 31, "robots[fish].gait.tracks[0].cycles"));
    assert!(message.contains("has no effect: the track has no period"), "{message}");
}

#[test]
fn a_switch_complete_at_the_first_step_is_warned() {
    let switch = "Switch(from: PhaseLag(amplitude_deg: 20.0, frequency: 1.0, phase_lag_deg: 45.0), \
                  to: PhaseLag(amplitude_deg: 10.0, frequency: 1.0, phase_lag_deg: 45.0), at: 0.0, blend: 0.0)";
    let (line, col, field, message) = warning_of(&with_gait(switch));
    assert_eq!((line, col, field.as_str()), (9, 26, "robots[fish].gait.from"));
    assert!(message.contains("the switch is complete by the first step"), "{message}");
}

#[test]
fn no_shipped_scene_trips_a_gait_rule() {
    // Every scene this repository ships loads; the only gait warnings are those of
    // tests/scenes/deploying_fin.ron, whose switch holds its hinge straight on purpose.
    let mut gait_warnings = Vec::new();
    for dir in ["scenes", "tests/scenes"] {
        let mut paths: Vec<_> = std::fs::read_dir(root().join(dir))
            .expect("the folder")
            .map(|e| e.expect("an entry").path())
            .filter(|p| p.extension().is_some_and(|x| x == "ron"))
            .collect();
        paths.sort();
        for path in paths {
            let name = format!("{dir}/{}", path.file_name().expect("a name").to_string_lossy());
            for w in scene(&name).warnings.iter().filter(|w| w.field.contains(".gait")) {
                gait_warnings.push(format!("{name}: {}", w.field));
            }
        }
    }
    assert_eq!(
        gait_warnings,
        [
            "tests/scenes/deploying_fin.ron: robots[pair].gait.from.amplitude_deg",
            "tests/scenes/deploying_fin.ron: robots[pair].gait.to.amplitude_deg"
        ]
    );
}
