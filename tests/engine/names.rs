//! Issue 14, names: every robot, link and joint name is safe where it becomes a file name, an
//! entity path or a CSV column, and no two robots' output files collide; refused at the name's
//! place in the file (line:col read off `bad_input::BASE` by hand), exit 2, nothing written.

use crate::bad_input::{BASE, broken, error_of, nekton};

const RULE: &str = "expected 1 to 64 letters, digits, `_`, `-` or `.`, starting with a letter or digit";

/// The base scene with a second robot, a copy of the first renamed `name` (its block starts on
/// line 21; its name is on line 22, column 13).
fn with_second_robot(name: &str) -> String {
    let start = BASE.find("        (\n            name").expect("robot block");
    let end = BASE.find("    ],\n)").expect("end of robots");
    let block = BASE[start..end].replacen("name: \"fish\"", &format!("name: \"{name}\""), 1);
    format!("{}{}{}", &BASE[..end], block, &BASE[end..])
}

#[test]
fn a_robot_name_that_is_a_path_is_refused() {
    for bad in ["../x", "..", "a/b", ".hidden", "two words", "comma,fish", "-dash", "ｆｉｓｈ"] {
        let (line, col, field, message) = error_of(&broken("name: \"fish\"", &format!("name: \"{bad}\"")));
        assert_eq!((line, col), (7, 13), "{bad}: the robot's name");
        assert_eq!(field, format!("robots[{bad}].name"));
        assert!(message.contains(RULE) && message.contains(&format!("got `{bad}`")), "{bad}: {message}");
    }
    let long = "f".repeat(65);
    let (line, col, _, message) = error_of(&broken("name: \"fish\"", &format!("name: \"{long}\"")));
    assert_eq!((line, col), (7, 13));
    assert!(message.contains(RULE), "{message}");
    // 64 is the limit, and allowed.
    let longest = "f".repeat(64);
    crate::support::scene_text("ok.ron", &broken("name: \"fish\"", &format!("name: \"{longest}\""))).expect("64 bytes");
}

#[test]
fn link_and_joint_names_that_would_break_paths_or_columns_are_refused_at_their_field() {
    let text = broken("name: \"head\"", "name: \"head/neck\"").replacen("parent: \"head\"", "parent: \"head/neck\"", 1);
    let (line, col, field, message) = error_of(&text);
    assert_eq!((line, col), (11, 22), "the link's name");
    assert_eq!(field, "robots[fish].params.links[0].name");
    assert!(message.contains(RULE) && message.contains("got `head/neck`"), "{message}");

    // A joint name with a comma would split the joints file's header.
    let (line, col, field, message) = error_of(&broken("name: \"j1\"", "name: \"j1,x\""));
    assert_eq!((line, col), (16, 22), "the joint's name");
    assert_eq!(field, "robots[fish].params.joints[0].name");
    assert!(message.contains("got `j1,x`"), "{message}");
}

#[test]
fn robots_whose_files_would_collide_are_refused() {
    // fish.csv and fish_joints.csv are the first robot's; a robot named fish_joints would write
    // the same fish_joints.csv.
    for (second, says) in [
        ("fish_joints", "`fish_joints`'s fish_joints.csv would be robot `fish`'s _joints file"),
        ("fish_cycles", "_cycles file"),
        ("fish_forces", "_forces file"),
        ("FISH", "`FISH` and `fish` differ only in case"),
    ] {
        let (line, col, field, message) = error_of(&with_second_robot(second));
        assert_eq!((line, col), (22, 13), "{second}: the second robot's name");
        assert_eq!(field, format!("robots[{second}].name"));
        assert!(message.contains(says) && message.contains("bad.ron:6:9"), "{second}: {message}");
    }
    // A name that only starts like another is fine.
    crate::support::scene_text("ok.ron", &with_second_robot("fish_b")).expect("fish and fish_b");
}

#[test]
fn nothing_is_written_outside_the_csv_folder() {
    let root = std::env::temp_dir().join(format!("nekton-names-{}", std::process::id()));
    let out = root.join("out");
    std::fs::create_dir_all(&out).expect("folder");
    let scene = out.join("escape.ron");
    std::fs::write(&scene, broken("name: \"fish\"", "name: \"../x\"")).expect("written");
    let (code, _, err) = nekton(&["run", &scene.to_string_lossy(), "--csv", &out.to_string_lossy()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("robots[../x].name"), "{err}");
    let outside: Vec<_> = std::fs::read_dir(&root).expect("listed").map(|e| e.expect("entry").file_name()).collect();
    assert_eq!(outside, vec![std::ffi::OsString::from("out")], "nothing beside the folder");
    let inside: Vec<_> = std::fs::read_dir(&out).expect("listed").map(|e| e.expect("entry").file_name()).collect();
    assert_eq!(inside, vec![std::ffi::OsString::from("escape.ron")], "nothing run");
    std::fs::remove_dir_all(&root).ok();
}
