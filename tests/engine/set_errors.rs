//! `--set` errors in their place: an override the scene cannot take is named
//! by its own text (`--set PATH=VALUE: column N of the value: ...`), never by a line of the scene
//! file, which is as it was written; a value the scene's rules refuse keeps its field path. The
//! column literals below were counted by hand in the override's path or value.

use crate::bad_input::{BASE, broken, nekton};
use crate::support::{root, text};
use nekton::run::{SweepAxis, load_points, points};
use nekton::scene::{Assignment, SceneError, SceneSource, SetPlace, load_source_with};

fn set(path: &str, value: &str) -> Assignment {
    Assignment { path: path.to_owned(), value: value.to_owned() }
}

/// The error of loading `text` (named `name`) with the overrides.
fn refused(name: &str, text: &str, sets: &[Assignment]) -> SceneError {
    load_source_with(&SceneSource::new(name, text), &nekton::registry(), sets).map(|_| ()).expect_err("refused")
}

/// The override's error as (which override, its place, field path, message, as shown); panics
/// on any other error.
fn set_error(error: SceneError) -> (usize, Option<SetPlace>, String, String, String) {
    let shown = error.to_string();
    match error {
        SceneError::Set { index, at, field, message, .. } => (index, at, field, message, shown),
        other => panic!("expected the override's error, got {other}"),
    }
}

fn in_value(line: u32, col: u32) -> Option<SetPlace> {
    Some(SetPlace { in_value: true, line, col })
}

fn in_path(col: u32) -> Option<SetPlace> {
    Some(SetPlace { in_value: false, line: 1, col })
}

#[test]
fn an_unclosed_bracket_is_named_at_the_values_end_not_at_a_scene_line() {
    // The example: `(0.0, 0.0` is 9 characters; it ends at column 10.
    let (index, at, field, message, shown) =
        set_error(refused("base.ron", BASE, &[set("robots[fish].pose.position", "(0.0, 0.0")]));
    assert_eq!((index, at, field.as_str()), (0, in_value(1, 10), ""));
    assert_eq!(message, "the value ends with the `(` at column 1 not closed");
    assert_eq!(
        shown,
        "--set robots[fish].pose.position=(0.0, 0.0: column 10 of the value: the value ends with the `(` at column 1 not closed"
    );
    assert!(!shown.contains("base.ron"), "{shown}");
    // The innermost bracket left open is named: the second `(` is at column 14, the end at 18.
    let (_, at, _, message, _) =
        set_error(refused("base.ron", BASE, &[set("robots[fish].pose.position", "[(0.0, 1.0), (2.0")]));
    assert_eq!(at, in_value(1, 18));
    assert!(message.contains("the `(` at column 14 not closed"), "{message}");
    // A string left open: `"fi` ends at column 4.
    let (_, at, _, message, _) = set_error(refused("base.ron", BASE, &[set("robots[fish].name", "\"fi")]));
    assert_eq!(at, in_value(1, 4));
    assert!(message.contains("inside the string that opens at column 1"), "{message}");
    // A value over two lines: `(0.0,` then ` 0.0`, which ends at column 5 of line 2.
    let (_, at, _, _, shown) =
        set_error(refused("base.ron", BASE, &[set("robots[fish].pose.position", "(0.0,\n 0.0")]));
    assert_eq!(at, in_value(2, 5));
    assert!(
        shown.starts_with("--set robots[fish].pose.position=(0.0,\\n 0.0: line 2, column 5 of the value"),
        "{shown}"
    );
}

#[test]
fn a_value_that_is_not_ron_is_named_at_its_column() {
    // `1.0,`: the comma, column 4, is left over after the value.
    let (_, at, field, message, shown) = set_error(refused("base.ron", BASE, &[set("dt", "1.0,")]));
    assert_eq!((at, field.as_str()), (in_value(1, 4), ""));
    assert!(message.contains("trailing characters"), "{message}");
    assert!(shown.starts_with("--set dt=1.0,: column 4 of the value: "), "{shown}");
    // Columns count characters: in `"é",` the comma is the 4th.
    let (_, at, _, _, _) = set_error(refused("base.ron", BASE, &[set("dt", "\"é\",")]));
    assert_eq!(at, in_value(1, 4));
}

#[test]
fn a_value_of_the_wrong_type_is_named_at_its_column() {
    let (_, at, field, message, shown) = set_error(refused("base.ron", BASE, &[set("dt", "\"fast\"")]));
    assert_eq!((at, field.as_str()), (in_value(1, 1), ""));
    assert!(message.contains("Expected float"), "{message}");
    assert!(shown.starts_with("--set dt=\"fast\": column 1 of the value: "), "{shown}");
    // Inside a robot's gait, read by its own parser.
    let swimmer = text("scenes/swimmer.ron");
    let (_, at, _, message, shown) =
        set_error(refused("swimmer.ron", &swimmer, &[set("robots[swimmer].gait.frequency", "\"fast\"")]));
    assert_eq!(at, in_value(1, 1));
    assert!(message.contains("Expected float") && !shown.contains("swimmer.ron"), "{shown}");
}

#[test]
fn a_path_that_addresses_nothing_is_named_at_its_column() {
    // A robot that is not there: the key `fsh` starts at column 8.
    let (_, at, field, message, shown) =
        set_error(refused("base.ron", BASE, &[set("robots[fsh].pose.position", "(0.0, 0.0, 0.5)")]));
    assert_eq!((at, field.as_str()), (in_path(8), "robots"));
    assert!(message.contains("has no element named `fsh`; its names are `fish`"), "{message}");
    assert!(shown.starts_with("--set robots[fsh].pose.position=(0.0, 0.0, 0.5): column 8 of the path: robots: "));
    // A misspelt field, written in and refused by the gait's reader: `fequency` at column 22.
    let swimmer = text("scenes/swimmer.ron");
    let (_, at, _, message, shown) =
        set_error(refused("swimmer.ron", &swimmer, &[set("robots[swimmer].gait.fequency", "1.0")]));
    assert_eq!(at, in_path(22));
    assert!(message.contains("Unexpected field named `fequency`") && message.contains("expected one of"), "{message}");
    assert!(!shown.contains("swimmer.ron"), "{shown}");
    // A number has no fields: `x` at column 4.
    let (_, at, field, message, _) = set_error(refused("base.ron", BASE, &[set("dt.x", "1.0")]));
    assert_eq!((at, field.as_str()), (in_path(4), "dt"));
    assert!(message.contains("`dt` is `0.001`, which has no fields"), "{message}");
}

#[test]
fn a_path_written_wrong_is_named_at_its_column() {
    for (path, col, said) in [
        ("robots[fish]..pose", 14, "expected a field's name"),
        ("robots[fish.pose", 7, "expected a `]` to close this `[`"),
        ("robots[].pose", 8, "expected a key inside `[ ]`"),
        ("robots[fish].pöse", 15, "expected a field's name (letters, digits and `_`)"),
        ("robots[fish].pose[0][1]", 21, "expected `.` and the next field"),
        ("robots[fish].", 14, "expected a field's name"),
    ] {
        let (_, at, field, message, shown) = set_error(refused("base.ron", BASE, &[set(path, "1.0")]));
        assert_eq!(at, in_path(col), "{path}");
        assert_eq!(field, "", "{path}");
        assert!(message.contains(said) && message.contains("robots[fish].gait.frequency"), "{path}: {message}");
        assert!(shown.starts_with(&format!("--set {path}=1.0: column {col} of the path: ")), "{shown}");
    }
}

#[test]
fn a_value_the_rules_refuse_keeps_its_field_and_names_the_override() {
    // The tail by name; the rule names it by index.
    let (index, at, field, message, shown) = set_error(refused(
        "base.ron",
        BASE,
        &[set("dt", "0.0005"), set("robots[fish].params.links[tail].mass", "-0.01")],
    ));
    assert_eq!((index, at, field.as_str()), (1, None, "robots[fish].params.links[2].mass"));
    assert!(message.contains("-0.01"), "{message}");
    assert!(
        shown.starts_with("--set robots[fish].params.links[tail].mass=-0.01: robots[fish].params.links[2].mass: "),
        "{shown}"
    );
    assert!(!shown.contains("base.ron"), "{shown}");
    let (_, at, field, message, _) = set_error(refused("base.ron", BASE, &[set("dt", "0.5")]));
    assert_eq!((at, field.as_str()), (None, "dt"));
    assert!(message.contains("expected a number from 1e-6 to 0.1 s, got 0.5"), "{message}");
    // A field the file leaves at its default, written in: the rule's error is about the value.
    let (_, at, field, _, _) = set_error(refused("base.ron", BASE, &[set("gravity", "-1.0")]));
    assert_eq!((at, field.as_str()), (None, "gravity"));
}

#[test]
fn the_files_own_error_stays_at_its_place_in_the_file() {
    // The tail's mass is wrong in the file (line 13, column 93); an override earlier on the same
    // line writes a longer chord, which must not move the error.
    let text = broken("mass: 0.01", "mass: -0.01");
    let error = refused("bad.ron", &text, &[set("robots[fish].params.links[2].shape.chord", "0.0500000")]);
    let shown = error.to_string();
    match error {
        SceneError::Invalid { location, field, .. } => {
            assert_eq!((location.file.as_str(), location.line, location.col), ("bad.ron", 13, 93), "{shown}");
            assert_eq!(field, "robots[fish].params.links[2].mass");
        }
        other => panic!("expected the file's error, got {other}"),
    }
}

#[test]
fn a_pose_set_outside_the_pool_names_the_override() {
    let scene = text("tests/scenes/floor_contact.ron");
    let sets = [set("robots[sphere].pose.position", "(5.0, 0.0, 0.3)")];
    let loaded = load_source_with(&SceneSource::new("floor.ron", scene), &nekton::registry(), &sets).expect("reads");
    let (index, at, field, message, shown) =
        set_error(loaded.build_engine().map(|_| ()).expect_err("outside the pool"));
    assert_eq!((index, at, field.as_str()), (0, None, "robots[sphere].pose"));
    assert!(message.contains("the wall at +x"), "{message}");
    assert!(shown.starts_with("--set robots[sphere].pose.position=(5.0, 0.0, 0.3): robots[sphere].pose: "), "{shown}");
}

#[test]
fn no_override_text_panics() {
    let long_value = "[".repeat(100_000);
    let deep = format!("{}{}", "[".repeat(1000), "]".repeat(1000));
    let long_path = format!("{}b", "a.".repeat(10_000));
    let cases = [
        ("dt", ""),
        ("", "1.0"),
        ("=", "1.0"),
        ("dt", "="),
        ("dt", "ü"),
        ("dt", "\u{0}"),
        ("dt", "'"),
        ("dt", "/* open"),
        ("dt", "r#\"raw"),
        ("dt", "1.0 // a comment"),
        ("dt", "(]"),
        ("dt", long_value.as_str()),
        ("dt", deep.as_str()),
        (long_path.as_str(), "1.0"),
        ("robots[físh].pose.position", "(0.0, 0.0, 0.5)"),
        ("robots[fish", "1.0"),
        ("robots[0].params.links[99].mass", "1.0"),
        ("robots[fish].params.links[tail].mass.x", "1.0"),
    ];
    for (path, value) in cases {
        let error = refused("base.ron", BASE, &[set(path, value)]);
        let shown = error.to_string();
        assert!(shown.starts_with("--set "), "{shown}");
        assert!(shown.chars().count() < 1000, "a long override is cut: {} characters", shown.chars().count());
    }
    let (_, at, _, message, shown) = set_error(refused("base.ron", BASE, &[set("dt", &long_value)]));
    assert_eq!(at, in_value(1, 100_001));
    assert!(message.contains("the `[` at column 100000 not closed"), "{message}");
    assert!(shown.contains("... (100003 characters)"), "{shown}");
    let (_, _, _, message, _) = set_error(refused("base.ron", BASE, &[set("dt", &deep)]));
    assert!(message.contains("128 levels"), "{message}");
    // And the binary: the usage errors of `--set` without both parts, exit 2.
    let scene = root().join("scenes/swimmer.ron");
    let scene = scene.to_string_lossy();
    for bad in ["dt", "dt=", "=1.0", "="] {
        let (code, _, err) = nekton(&["check", &scene, "--set", bad]);
        assert_eq!(code, Some(2), "{bad}: {err}");
        assert!(err.contains("expected PATH=VALUE") && !err.contains("panicked"), "{bad}: {err}");
    }
}

#[test]
fn the_binary_names_the_override_and_exits_2() {
    let scene = root().join("scenes/swimmer.ron");
    let scene = scene.to_string_lossy();
    for command in ["run", "check"] {
        let (code, _, err) = nekton(&[command, &scene, "--set", "robots[swimmer].pose.position=(0.0, 0.0"]);
        assert_eq!(code, Some(2), "{command}: {err}");
        assert!(
            err.contains(
                "error: --set robots[swimmer].pose.position=(0.0, 0.0: column 10 of the value: \
                 the value ends with the `(` at column 1 not closed"
            ),
            "{command}: {err}"
        );
        assert!(!err.contains("swimmer.ron:") && !err.contains("panicked"), "{command}: {err}");
    }
    // The fin is link 3 of the swimmer.
    let (code, _, err) = nekton(&["check", &scene, "--set", "robots[swimmer].params.links[fin].mass=-0.0048"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains(
            "error: --set robots[swimmer].params.links[fin].mass=-0.0048: robots[swimmer].params.links[3].mass: "
        ),
        "{err}"
    );
    assert!(!err.contains("swimmer.ron:"), "{err}");
}

#[test]
fn a_sweeps_value_is_named_by_its_point_and_its_line_in_the_sweep_file() {
    // In-process: point 1's value.
    let axis: SweepAxis = "robots[fish].params.links[tail].mass=0.01,-0.01".parse().expect("an axis");
    let points = points(&[axis], false).expect("two points");
    let error = load_points(&SceneSource::new("base.ron", BASE), &nekton::registry(), &points)
        .map(|_| ())
        .expect_err("point 1 is refused");
    let shown = error.to_string();
    assert!(
        shown.starts_with(
            "point 1 (robots[fish].params.links[tail].mass=-0.01): --set robots[fish].params.links[tail].mass=-0.01: \
             robots[fish].params.links[2].mass: "
        ),
        "{shown}"
    );
    assert!(!shown.contains("base.ron"), "{shown}");
    // From a sweep file: its second value is on line 5, from column 9; `(2.0` ends at column 5.
    let file = std::env::temp_dir().join(format!("nekton-set-errors-{}.ron", std::process::id()));
    let scene = root().join("scenes/swimmer.ron");
    let sweep = format!(
        "(\n    scene: {:?},\n    set: [\n        \"duration=0.5\",\n        \"robots[swimmer].gait.frequency=1.0,(2.0\",\n    ],\n)\n",
        scene.to_string_lossy()
    );
    std::fs::write(&file, sweep).expect("written");
    let from = file.to_string_lossy().into_owned();
    let out = std::env::temp_dir().join(format!("nekton-set-errors-out-{}", std::process::id()));
    let (code, _, err) = nekton(&["sweep", "--from", &from, "--out", &out.to_string_lossy(), "--dry-run"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains(&format!("error: {from}:5:9: the sweep file's value `robots[swimmer].gait.frequency=1.0,(2.0`")),
        "{err}"
    );
    assert!(
        err.contains(
            "point 1 (duration=0.5 robots[swimmer].gait.frequency=(2.0): --set robots[swimmer].gait.frequency=(2.0: \
             column 5 of the value: the value ends with the `(` at column 1 not closed"
        ),
        "{err}"
    );
    assert!(!err.contains("swimmer.ron:") && !err.contains("panicked"), "{err}");
    assert!(!out.exists(), "nothing was written");
    let _ = std::fs::remove_file(&file);
}
