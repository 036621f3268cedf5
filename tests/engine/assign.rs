//! Issue 11, the paths of sweeps: `--set PATH=VALUE` sets any scene value (one the file writes,
//! one it leaves at its default, a plugin's parameter, a link's by index or name) before the
//! scene is read, so every check and error of the loader applies to it.

use crate::bad_input::{BASE, nekton};
use crate::support::root;
use nekton::scene::{Assignment, SceneSource, assign, load_scene_str, load_scene_with};

fn set(path: &str, value: &str) -> Assignment {
    Assignment { path: path.to_owned(), value: value.to_owned() }
}

#[test]
fn written_values_defaults_and_plugin_parameters_are_set_through_the_loader() {
    let scene = root().join("scenes/p000_three_link_fish.ron");
    let sets = [
        set("robots[fish000].gait.frequency", "1.5"),
        set("water.density", "1025.0"),
        set("robots[fish000].params.caudal_fin.mass", "0.03"),
    ];
    let loaded = load_scene_with(&scene.to_string_lossy(), &nekton::registry(), &sets).expect("valid");
    let period = loaded.robots[0].gait.as_ref().and_then(nekton::core::Gait::period).expect("a gait");
    assert!((period - 1.0 / 1.5).abs() < 1e-12, "the gait's period is {period} s");
    assert_eq!(loaded.settings.water.density, 1025.0, "a block the file leaves out is written in");
    let fin = loaded.robots[0].links.iter().find(|l| l.name == "caudal_fin").expect("the fish's fin");
    assert_eq!(fin.mass, 0.03);
    // A chain's link by name and by index; the base's tail (link 2) weighs 0.01 kg.
    for path in ["robots[fish].params.links[tail].mass", "robots[fish].params.links[2].mass"] {
        let text = assign(&SceneSource::new("base.ron", BASE), &[set(path, "0.02")]).expect("assigned");
        let loaded = load_scene_str(text, &nekton::registry()).expect("valid");
        assert_eq!(loaded.robots[0].links[2].mass, 0.02, "{path}");
    }
}

#[test]
fn a_path_or_value_the_scene_cannot_take_exits_2_with_its_place() {
    let scene = root().join("scenes/swimmer.ron");
    let scene = scene.to_string_lossy();
    // A misspelt field: written in, then refused by the loader, which lists the fields it knows.
    let (code, _, err) = nekton(&["check", &scene, "--set", "robots[swimmer].gait.fequency=1.0"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("Unexpected field named `fequency`") && err.contains("expected one of"), "{err}");
    // A robot that is not there: the names that are.
    let (code, _, err) = nekton(&["check", &scene, "--set", "robots[swim].gait.frequency=1.0"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("robots: has no element named `swim`; its names are `swimmer`"), "{err}");
    // A value out of range, located where it now stands.
    let (code, _, err) = nekton(&["check", &scene, "--set", "dt=0.5"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("dt: expected a number from 1e-6 to 0.1 s, got 0.5"), "{err}");
    // Not PATH=VALUE at all: a usage error.
    let (code, _, err) = nekton(&["check", &scene, "--set", "dt"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("expected PATH=VALUE"), "{err}");
    // And a run takes it: the swimmer at twice its frequency for 0.1 s.
    let (code, out, err) =
        nekton(&["run", &scene, "--quiet", "--set", "duration=0.1", "--set", "robots[swimmer].gait.frequency=4.0"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("simulated 0.100 s"), "{out}");
}
