//! Bad input: each mistake gives a located error (file:line:col, the field path) and exit code 2,
//! and nothing panics. The line:col literals below were read off the scene text by hand.

use crate::support::scene_text;
use nekton::scene::SceneError;
use std::process::Command;

/// A valid three-link scene; every test breaks one thing in it. Line numbers start at 1 on `(`.
pub(crate) const BASE: &str = r#"(
    version: 1,
    dt: 0.001,
    duration: 1.0,
    robots: [
        (
            name: "fish",
            morphology: "chain",
            params: (
                links: [
                    (name: "head", shape: Sphere(radius: 0.05), mass: 0.5),
                    (name: "body", shape: Capsule(radius: 0.02, length: 0.1), mass: 0.1),
                    (name: "tail", shape: Plate(chord: 0.05, span: 0.05, thickness: 0.002), mass: 0.01),
                ],
                joints: [
                    (name: "j1", parent: "head", child: "body", kind: Revolute(axis: (0.0, 0.0, 1.0))),
                    (name: "j2", parent: "body", child: "tail", kind: Revolute(axis: (0.0, 0.0, 1.0))),
                ],
            ),
        ),
    ],
)
"#;

pub(crate) fn broken(from: &str, to: &str) -> String {
    assert!(BASE.contains(from), "the base scene contains {from}");
    BASE.replacen(from, to, 1)
}

/// Loads the text, expecting an error; returns (line, col, field, message).
pub(crate) fn error_of(text: &str) -> (usize, usize, String, String) {
    let error = scene_text("bad.ron", text).map(|_| ()).expect_err("the scene is rejected");
    let shown = error.to_string();
    assert!(shown.starts_with("bad.ron:"), "the message names the file: {shown}");
    match error {
        SceneError::Invalid { location, field, message } => (location.line, location.col, field, message),
        SceneError::Syntax { location, message } => (location.line, location.col, String::new(), message),
        other => panic!("expected a located error, got {other}"),
    }
}

#[test]
fn the_base_scene_is_valid() {
    let scene = scene_text("base.ron", BASE).expect("valid");
    scene.build_engine().expect("builds");
}

#[test]
fn negative_mass() {
    let (line, col, field, message) = error_of(&broken("mass: 0.01", "mass: -0.01"));
    assert_eq!((line, col), (13, 93));
    assert_eq!(field, "robots[fish].params.links[2].mass");
    assert!(message.contains("positive") && message.contains("-0.01"), "{message}");
}

#[test]
fn zero_mass() {
    let (line, col, field, _) = error_of(&broken("mass: 0.01", "mass: 0.0"));
    assert_eq!((line, col, field.as_str()), (13, 93, "robots[fish].params.links[2].mass"));
}

#[test]
fn zero_length_link() {
    let (line, col, field, message) = error_of(&broken("length: 0.1", "length: 0.0"));
    assert_eq!((line, col), (12, 36));
    assert_eq!(field, "robots[fish].params.links[1].shape.length");
    assert!(message.contains("positive"), "{message}");
}

#[test]
fn nan_and_infinite_numbers() {
    for bad in ["NaN", "inf", "-inf"] {
        let (line, col, field, message) = error_of(&broken("mass: 0.01", &format!("mass: {bad}")));
        assert_eq!((line, col, field.as_str()), (13, 93, "robots[fish].params.links[2].mass"), "{bad}");
        assert!(message.contains("finite"), "{bad}: {message}");
    }
}

#[test]
fn joint_whose_parent_does_not_exist() {
    let (line, col, field, message) = error_of(&broken(r#"parent: "head""#, r#"parent: "hed""#));
    assert_eq!((line, col), (16, 34));
    assert_eq!(field, "robots[fish].params.joints[0].parent");
    assert!(message.contains("`hed`") && message.contains("`head`, `body`, `tail`"), "{message}");
}

#[test]
fn two_robots_with_the_same_name() {
    // The robot block runs from line 6 to line 20; a copy follows it from line 21.
    let start = BASE.find("        (\n            name").expect("robot block");
    let end = BASE.find("    ],\n)").expect("end of robots");
    let block = &BASE[start..end];
    let text = format!("{}{}{}", &BASE[..end], block, &BASE[end..]);
    let (line, col, field, message) = error_of(&text);
    assert_eq!((line, col), (22, 13), "the second robot's name");
    assert_eq!(field, "robots[fish].name");
    assert!(message.contains("bad.ron:6:9"), "names where the first one is: {message}");
}

#[test]
fn unknown_field() {
    let (line, col, _, message) = error_of(&broken(r#"(name: "head","#, r#"(name: "head", colour: "red","#));
    assert_eq!((line, col), (11, 36));
    assert!(message.contains("colour") && message.contains("mass"), "names the field and the expected ones: {message}");
}

#[test]
fn wrong_type() {
    let (line, col, _, message) = error_of(&broken("mass: 0.5", r#"mass: "heavy""#));
    assert_eq!((line, col), (11, 71));
    assert!(message.to_lowercase().contains("expected"), "{message}");
}

#[test]
fn unknown_morphology_lists_the_registered_ones() {
    let (line, col, field, message) = error_of(&broken(r#"morphology: "chain""#, r#"morphology: "fsh""#));
    assert_eq!((line, col, field.as_str()), (8, 13, "robots[fish].morphology"));
    assert!(
        message.contains("`fsh`") && message.contains("registered: chain, fish, labriform, mjcf, sealion, urdf"),
        "{message}"
    );
}

#[test]
fn unsupported_version() {
    let (line, col, field, message) = error_of(&broken("version: 1", "version: 7"));
    assert_eq!((line, col, field.as_str()), (2, 5, "version"));
    assert!(message.contains('7') && message.contains('1'), "{message}");
}

#[test]
fn syntax_error_is_located() {
    let (line, col, _, _) = error_of(&broken("dt: 0.001,", "dt: 0.001"));
    assert_eq!((line, col), (4, 5), "the missing comma shows at the next field");
}

pub(crate) fn nekton(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_nekton")).args(args).output().expect("the binary runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn missing_file_exits_2_and_names_it() {
    let (code, _, err) = nekton(&["run", "no/such/scene.ron"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("no/such/scene.ron"), "{err}");
}

#[test]
fn a_bad_scene_exits_2_with_its_location() {
    let path = std::env::temp_dir().join(format!("nekton-bad-{}.ron", std::process::id()));
    std::fs::write(&path, broken("mass: 0.01", "mass: -0.01")).expect("written");
    let shown = path.to_string_lossy().into_owned();
    for command in ["run", "check", "inspect"] {
        let (code, _, err) = nekton(&[command, &shown]);
        assert_eq!(code, Some(2), "{command}");
        assert!(err.contains(&format!("{shown}:13:93: robots[fish].params.links[2].mass")), "{command}: {err}");
        assert!(!err.contains("panicked"), "{command}: {err}");
    }
    std::fs::remove_file(&path).ok();
}

#[test]
fn bad_usage_exits_2() {
    let (code, _, _) = nekton(&["run", "--duration", "-1", "scenes/swimmer.ron"]);
    assert_eq!(code, Some(2));
    let (code, _, _) = nekton(&["frobnicate"]);
    assert_eq!(code, Some(2));
}

#[test]
fn a_diverging_run_exits_1_names_the_place_and_keeps_its_csv() {
    // tests/scenes/diverging.ron: the bound is passed at step 7, t = 0.007 s (worked in the scene).
    let dir = std::env::temp_dir().join(format!("nekton-diverged-{}", std::process::id()));
    let scene = crate::support::root().join("tests/scenes/diverging.ron");
    let (code, out, err) = nekton(&["run", &scene.to_string_lossy(), "--csv", &dir.to_string_lossy()]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("robot `rocket`, link `ball`, step 7, t = 0.007000 s"), "{err}");
    assert!(err.contains("CSV written so far is kept"), "{err}");
    assert!(out.contains("rocket"), "the summary of what ran is printed: {out}");
    let rows = std::fs::read_to_string(dir.join("rocket.csv")).expect("kept").lines().count();
    assert_eq!(rows, 1 + 8, "the header, steps 0 to 6, and the diverged step 7");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_demo_runs_with_no_scene() {
    let (code, out, _) = nekton(&["run", "--duration", "0.5"]);
    assert_eq!(code, Some(0));
    assert!(out.contains("fish000") && out.contains("BL/s") && out.contains("published 0.2500 m/s"), "{out}");
}

#[test]
fn a_servo_on_a_joint_that_cannot_take_one_is_refused_at_its_field() {
    // The engine's validator refuses it (it used to be dropped at spawn), at the joint's entry.
    let text = broken(
        r#"(name: "j2", parent: "body", child: "tail", kind: Revolute(axis: (0.0, 0.0, 1.0))),"#,
        r#"(name: "j2", parent: "body", child: "tail", kind: Spherical, servo: (stiffness: 1.0, damping: 0.1, max_torque: 1.0)),"#,
    );
    let (line, col, field, message) = error_of(&text);
    assert_eq!((line, col), (17, 82));
    assert_eq!(field, "robots[fish].params.joints[1].servo");
    assert!(message.contains("revolute or two-axis") && message.contains("spherical"), "{message}");
}

#[test]
fn a_link_joined_to_nothing_is_located_at_its_name() {
    let text = broken(r#"(name: "j2", parent: "body", child: "tail", kind: Revolute(axis: (0.0, 0.0, 1.0))),"#, "");
    let (line, col, field, message) = error_of(&text);
    assert_eq!((line, col), (13, 22));
    assert_eq!(field, "robots[fish].params.links[2].name");
    assert_eq!(message, "link `tail` is not joined to the root link `head`");
}

#[test]
fn a_plugin_built_link_is_named_by_its_name() {
    // The fish morphology builds its links from its parameters: a buoyancy offset of 20 km is
    // finite (the fish accepts it) but beyond what rapier's f32 resolves, so the validator refuses
    // the built head; the error names the link by name and points at the parameter the offset
    // came from (a field of the same name in the robot's `params`).
    let text = std::fs::read_to_string(crate::support::root().join("scenes/p000_three_link_fish.ron"))
        .expect("the scene")
        .replacen("buoyancy_offset: 0.01", "buoyancy_offset: 2.0e4", 1);
    let error = scene_text("fish.ron", &text).map(|_| ()).expect_err("refused").to_string();
    let line = text.lines().position(|l| l.contains("buoyancy_offset: 2.0e4")).expect("replaced") + 1;
    assert!(error.starts_with(&format!("fish.ron:{line}:17: robots[fish000].links[head].buoyancy_offset:")), "{error}");
    assert!(error.contains("within 10000 m"), "{error}");
}

#[test]
fn every_error_of_a_scene_is_reported_at_once() {
    // Issue 14: two errors in one robot that its validator finds (an unsafe name, an inertia no
    // body has) and one in a second robot (an unsafe name of its own). A robot with errors is not
    // compared with the robots after it (its name may be the error).
    let text = broken("name: \"head\"", "name: \"head/x\"")
        .replacen("parent: \"head\"", "parent: \"head/x\"", 1)
        .replacen("mass: 0.1)", "mass: 0.1, inertia: (1.0, 0.1, 0.1))", 1);
    let end = text.find("    ],\n)").expect("end of robots");
    let second = BASE[BASE.find("        (\n            name").expect("block")..BASE.find("    ],\n)").expect("end")]
        .replacen("name: \"fish\"", "name: \"x/y\"", 1);
    let text = format!("{}{}{}", &text[..end], second, &text[end..]);
    let error = scene_text("bad.ron", &text).map(|_| ()).expect_err("rejected");
    let shown = error.to_string();
    let lines: Vec<&str> = shown.lines().collect();
    assert_eq!(lines.len(), 3, "{shown}");
    assert!(lines[0].starts_with("bad.ron:11:22: robots[fish].params.links[0].name"), "{shown}");
    assert!(lines[1].starts_with("error: bad.ron:12:") && lines[1].contains("links[1].inertia"), "{shown}");
    assert!(lines[2].starts_with("error: bad.ron:22:13: robots[x/y].name"), "{shown}");
    assert_eq!(error.location().map(|l| (l.line, l.col)), Some((11, 22)), "the first error's place");
    // The binary prints each with `error: ` and exits 2.
    let path = std::env::temp_dir().join(format!("nekton-many-{}.ron", std::process::id()));
    std::fs::write(&path, &text).expect("written");
    let (code, _, err) = nekton(&["check", &path.to_string_lossy()]);
    assert_eq!(code, Some(2));
    assert_eq!(err.lines().filter(|l| l.starts_with("error: ")).count(), 3, "{err}");
    std::fs::remove_file(&path).ok();
}

#[test]
fn every_error_of_the_settings_and_of_a_plugins_parameters_is_reported_at_once() {
    // Issue 14: the settings (a dt beyond 0.1 s and a negative gravity, lines 3 and 5) used to
    // stop at the first; so did a plugin's parameters (the rower's body length and fin span).
    let text = broken("dt: 0.001,", "dt: 0.5,\n    gravity: -9.81,");
    let shown = scene_text("bad.ron", &text).map(|_| ()).expect_err("rejected").to_string();
    let lines: Vec<&str> = shown.lines().collect();
    assert_eq!(lines.len(), 2, "{shown}");
    assert!(lines[0].starts_with("bad.ron:4:5: gravity:"), "{shown}");
    assert!(lines[1].starts_with("error: bad.ron:3:5: dt:"), "{shown}");
    let rower = crate::support::edited("scenes/p002_labriform_rower.ron", "length: 0.185", "length: -0.185").replacen(
        "fin: (span: 0.05",
        "fin: (span: NaN",
        1,
    );
    let shown = scene_text("rower.ron", &rower).map(|_| ()).expect_err("rejected").to_string();
    assert!(
        shown.contains("robots[rower].params.body.length") && shown.contains("robots[rower].params.fin.span"),
        "{shown}"
    );
    // A length already refused is not checked again against the width.
    assert_eq!(shown.lines().count(), 2, "{shown}");
}

#[test]
fn a_wave_gait_on_joints_listed_tail_first_is_refused() {
    // Issue 14: the base fish's two joints, servoed, listed tail first; a phase-lag wave gives
    // its first command to the first listed joint, which would be the tail's.
    // Laid out head to tail along x (the base's joints have no anchors, so its links overlap).
    let j1 = r#"(name: "j1", parent: "head", child: "body", kind: Revolute(axis: (0.0, 0.0, 1.0)), parent_anchor: (-0.05, 0.0, 0.0), child_anchor: (0.05, 0.0, 0.0), servo: (stiffness: 1.0, damping: 0.1, max_torque: 1.0)),"#;
    let j2 = r#"(name: "j2", parent: "body", child: "tail", kind: Revolute(axis: (0.0, 0.0, 1.0)), parent_anchor: (-0.05, 0.0, 0.0), child_anchor: (0.025, 0.0, 0.0), servo: (stiffness: 1.0, damping: 0.1, max_torque: 1.0)),"#;
    let joints = |first: &str, second: &str| {
        broken(
            r#"(name: "j1", parent: "head", child: "body", kind: Revolute(axis: (0.0, 0.0, 1.0))),"#,
            &format!("{first}\n                    {second}"),
        )
        .replacen(r#"(name: "j2", parent: "body", child: "tail", kind: Revolute(axis: (0.0, 0.0, 1.0))),"#, "", 1)
        .replacen("morphology: \"chain\",", "morphology: \"chain\",\n            gait: PhaseLag(amplitude_deg: 20.0, frequency: 1.0, phase_lag_deg: 45.0),", 1)
    };
    let scene = scene_text("order.ron", &joints(j2, j1)).expect("it reads");
    let error = scene.build_engine().map(|_| ()).expect_err("refused").to_string();
    assert!(error.contains("robots[fish]"), "{error}");
    assert!(error.contains("listed `j2`, `j1` while the body's run `j1`, `j2` from the head back"), "{error}");
    scene_text("order.ron", &joints(j1, j2)).expect("head first reads").build_engine().expect("and builds");
}
