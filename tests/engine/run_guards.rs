//! `nekton run`'s guards on its outputs and flags (docs/cli_guards.md): a viewer that cannot be
//! reached leaves every existing CSV file as it was, an output that is the scene is refused, and
//! `--record-hz` on a run that records nothing is a warning, which `--deny-warnings` refuses.

use crate::bad_input::nekton;
use crate::support::root;
use std::path::{Path, PathBuf};

/// A fresh folder for one test.
fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nekton-run-guards-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    dir
}

fn shown(path: &Path) -> String {
    path.to_string_lossy().into_owned()
}

fn swimmer() -> String {
    shown(&root().join("scenes/swimmer.ron"))
}

/// Every file in `dir` with its bytes, sorted by name.
fn files(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut found: Vec<(PathBuf, Vec<u8>)> = std::fs::read_dir(dir)
        .expect("a listing")
        .map(|entry| {
            let path = entry.expect("an entry").path();
            let bytes = std::fs::read(&path).expect("a file");
            (path, bytes)
        })
        .collect();
    found.sort();
    found
}

/// A local port where nothing listens: one the system just gave out, closed again.
fn closed_port() -> u16 {
    let listener = std::net::TcpListener::bind("127.0.0.1:0").expect("a local port");
    listener.local_addr().expect("its address").port()
}

#[test]
fn a_viewer_that_does_not_answer_leaves_the_existing_csv_files_as_they_were() {
    let dir = temp("connect");
    let csv = shown(&dir.join("csv"));
    let (code, _, err) = nekton(&["run", &swimmer(), "--duration", "0.05", "--quiet", "--csv", &csv]);
    assert_eq!(code, Some(0), "{err}");
    let before = files(&dir.join("csv"));
    assert!(before.iter().any(|(path, bytes)| path.ends_with("swimmer.csv") && bytes.len() > 1000), "{before:?}");
    let url = format!("rerun+http://127.0.0.1:{}/proxy", closed_port());
    let scene = swimmer();
    for extra in [&[][..], &["--forces"][..]] {
        let mut args: Vec<&str> =
            vec!["run", &scene, "--duration", "0.05", "--quiet", "--csv", &csv, "--connect", &url];
        args.extend(extra);
        let (code, out, err) = nekton(&args);
        assert_eq!(code, Some(2), "{args:?}: {out}{err}");
        assert!(err.contains(&format!("cannot connect to {url}: nothing answers at 127.0.0.1:")), "{err}");
        assert_eq!(files(&dir.join("csv")), before, "{args:?}: every file as it was, none added");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_recording_or_csv_file_that_is_the_scene_is_refused_and_the_scene_kept() {
    let dir = temp("inputs");
    let scene = dir.join("copy.ron");
    std::fs::copy(root().join("scenes/swimmer.ron"), &scene).expect("copied");
    let text = std::fs::read(&scene).expect("read");
    let again = dir.join(".").join("copy.ron");
    let (code, out, err) = nekton(&["run", &shown(&scene), "--duration", "0.05", "--quiet", "--rrd", &shown(&again)]);
    assert_eq!(code, Some(2), "{out}{err}");
    assert!(
        err.contains(&format!(
            "cannot write {}: it is the input {}; give another path",
            again.display(),
            scene.display()
        )),
        "{err}"
    );
    assert!(!out.contains("simulated"), "nothing ran: {out}");
    assert_eq!(std::fs::read(&scene).expect("read"), text, "the scene is unchanged");
    // A scene where the run's CSV file of its robot goes.
    let joints = dir.join("swimmer_joints.csv");
    std::fs::rename(&scene, &joints).expect("renamed");
    let (code, out, err) = nekton(&["run", &shown(&joints), "--duration", "0.05", "--quiet", "--csv", &shown(&dir)]);
    assert_eq!(code, Some(2), "{out}{err}");
    assert!(err.contains(&format!("it is the input {}", joints.display())), "{err}");
    assert_eq!(files(&dir), [(joints, text)], "the scene is unchanged and nothing is added");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_recording_rate_on_a_run_that_records_nothing_is_a_warning() {
    let warning =
        "warning: --record-hz 50: has no effect: this run records nothing (give --csv, --rrd, --spawn or --connect)";
    let scene = swimmer();
    let run: [&str; 7] = ["run", &scene, "--duration", "0.01", "--quiet", "--record-hz", "50"];
    let (code, out, err) = nekton(&run);
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains(warning) && out.contains("simulated"), "{out}{err}");
    let (code, out, err) = nekton(&[&run[..], &["--deny-warnings"][..]].concat());
    assert_eq!(code, Some(2), "{out}{err}");
    assert!(err.contains(warning) && err.contains("error: 1 warning(s), refused by --deny-warnings"), "{err}");
    assert!(!out.contains("simulated"), "nothing ran: {out}");
    let dir = temp("record-hz");
    let csv = shown(&dir.join("csv"));
    let (code, _, err) = nekton(&[&run[..], &["--deny-warnings", "--csv", csv.as_str()][..]].concat());
    assert_eq!(code, Some(0), "a run that records takes the rate: {err}");
    assert!(!err.contains("warning"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
