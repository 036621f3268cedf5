//! Issue 11, sweeps: `nekton sweep` runs a scene at every point of a grid in-process and in
//! parallel; each row is what a single run of that point gives, bit for bit, and a point that
//! diverges is recorded as failed while the others run.

use crate::bad_input::nekton;
use crate::support::root;
use nekton::scene::{Assignment, load_scene_with};

fn out_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("nekton-sweep-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// The U column of results.csv (the header's `U`), by point.
fn speeds(csv: &str) -> Vec<(usize, f64)> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let u = header.iter().position(|c| *c == "U").expect("a U column");
    lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            (cells[0].parse().expect("a point"), cells[u].parse().expect("a speed"))
        })
        .collect()
}

#[test]
fn a_sweep_gives_each_point_what_its_own_run_gives() {
    let dir = out_dir("grid");
    let scene = root().join("scenes/swimmer.ron");
    let (code, out, err) = nekton(&[
        "sweep",
        &scene.to_string_lossy(),
        "--set",
        "duration=2.0",
        "--set",
        "robots[swimmer].gait.frequency=1.5,2.5",
        "--out",
        &dir.to_string_lossy(),
        "--quiet",
    ]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("2 points, 0 failed"), "{out}");
    let csv = std::fs::read_to_string(dir.join("results.csv")).expect("results.csv");
    let mut rows = speeds(&csv);
    rows.sort_by_key(|r| r.0);
    assert_eq!(rows.len(), 2, "{csv}");
    for (point, frequency) in [(0, "1.5"), (1, "2.5")] {
        let sets = [
            Assignment { path: "duration".to_owned(), value: "2.0".to_owned() },
            Assignment { path: "robots[swimmer].gait.frequency".to_owned(), value: frequency.to_owned() },
        ];
        let scene = load_scene_with(&scene.to_string_lossy(), &nekton::registry(), &sets).expect("the point reads");
        let mut engine = scene.build_engine().expect("builds");
        crate::support::steps(&mut engine, 2000);
        let alone = engine.summaries()[0].forward_speed;
        assert_eq!(rows[point].1, alone, "point {point} against its own run");
    }
    assert_eq!(std::fs::read_to_string(dir.join("results.jsonl")).expect("jsonl").lines().count(), 2);
    let record = std::fs::read_to_string(dir.join("sweep.ron")).expect("the sweep's record");
    assert!(record.contains("scene_fnv1a64:") && record.contains("engine: \"nekton ") && record.contains("command:"));
    // Another sweep into the same folder: refused, nothing overwritten.
    let (code, _, err) =
        nekton(&["sweep", &scene.to_string_lossy(), "--set", "duration=1.0", "--out", &dir.to_string_lossy()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("holds the results of another sweep"), "{err}");
    // The same sweep after losing point 1's row (as if it had been stopped): it resumes with point
    // 1 only, and its row is the same as before.
    let kept: Vec<&str> = csv.lines().filter(|l| !l.starts_with("1,")).collect();
    std::fs::write(dir.join("results.csv"), format!("{}\n", kept.join("\n"))).expect("rewritten");
    let (scene_arg, out_arg) = (scene.to_string_lossy(), dir.to_string_lossy());
    let args = ["sweep", &scene_arg, "--set", "duration=2.0", "--set", "robots[swimmer].gait.frequency=1.5,2.5"];
    let (code, out, err) = nekton(&[&args[..], &["--out", &out_arg, "--quiet"]].concat());
    assert_eq!(code, Some(0), "{err}");
    assert!(
        err.contains("resuming: 1 of 2 points are done already") && out.contains("1 points, 0 failed"),
        "{out} {err}"
    );
    let mut again = speeds(&std::fs::read_to_string(dir.join("results.csv")).expect("results.csv"));
    again.sort_by_key(|r| r.0);
    assert_eq!(again, rows, "the resumed point's row is the one it had");
    // A folder whose results.csv has other columns (an older version's): refused, not appended to.
    let now = std::fs::read_to_string(dir.join("results.csv")).expect("results.csv");
    let older = now.replacen(",Re,stride_length,", ",", 1);
    std::fs::write(dir.join("results.csv"), &older).expect("rewritten");
    let (code, _, err) = nekton(&[&args[..], &["--out", &out_arg, "--quiet"]].concat());
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("has other columns than this version of nekton writes"), "{err}");
    assert_eq!(std::fs::read_to_string(dir.join("results.csv")).expect("results.csv"), older, "untouched");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_diverging_point_is_recorded_as_failed_and_the_sweep_goes_on() {
    // tests/scenes/diverging.ron: 100 N on a 10 g ball passes the 50 m/s bound at step 7; 1e-3 N
    // does not, in its second.
    let dir = out_dir("failed");
    let scene = root().join("tests/scenes/diverging.ron");
    let (code, out, err) = nekton(&[
        "sweep",
        &scene.to_string_lossy(),
        "--set",
        "robots[rocket].loads[0].force=(100.0, 0.0, 0.0),(0.001, 0.0, 0.0)",
        "--out",
        &dir.to_string_lossy(),
        "--quiet",
    ]);
    assert_eq!(code, Some(1), "{out} {err}");
    assert!(out.contains("2 points, 1 failed"), "{out}");
    assert!(
        err.contains("point 0 (robots[rocket].loads[0].force=(100.0, 0.0, 0.0)) failed") && err.contains("step 7"),
        "{err}"
    );
    let csv = std::fs::read_to_string(dir.join("results.csv")).expect("results.csv");
    assert!(csv.lines().any(|l| l.starts_with("0,") && l.contains(",failed,")), "{csv}");
    assert!(csv.lines().any(|l| l.starts_with("1,") && l.contains(",ok,")), "{csv}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_sweep_that_cannot_start_exits_2_before_any_point_runs() {
    let dir = out_dir("bad");
    let scene = root().join("scenes/swimmer.ron");
    for (set, said) in [
        ("robots[swimmer].gait.frequency=1:2:0", "a positive step"),
        ("robots[swimmer].gait.frequency=0:1e9:1e-3", "more than 100000"),
        ("robots[swimer].gait.frequency=1,2", "has no element named `swimer`; its names are `swimmer`"),
        ("robots[swimmer].gait.frequency=1,-2", "point 1 (robots[swimmer].gait.frequency=-2)"),
    ] {
        let (code, _, err) =
            nekton(&["sweep", &scene.to_string_lossy(), "--set", set, "--out", &dir.to_string_lossy()]);
        assert_eq!(code, Some(2), "{set}: {err}");
        assert!(err.contains(said), "{set}: {err}");
        assert!(!dir.join("results.csv").exists(), "nothing ran for {set}");
    }
}

#[test]
fn shipped_sweep_files_read_and_a_sweep_file_is_its_command_line() {
    // Every file in sweeps/ reads and checks all its points (`--dry-run` runs nothing).
    for (file, points) in [
        ("p000_frequency", 7),
        ("p000_links_paper", 11),
        ("p000_links_optimised", 11),
        ("p000_links_equal", 11),
        ("p000_links_equal_fin_area_kept", 11),
        ("p002_stroke_ratio", 9),
        ("p003_anguilliform_frequency", 11),
        ("p003_carangiform_frequency", 11),
        ("swimmer_mjcf_waters", 5),
        ("swimmer_mjcf_waters_nekton", 5),
    ] {
        let path = root().join(format!("sweeps/{file}.ron"));
        let dir = out_dir(&format!("dry-{file}"));
        let (code, out, err) =
            nekton(&["sweep", "--from", &path.to_string_lossy(), "--out", &dir.to_string_lossy(), "--dry-run"]);
        assert_eq!(code, Some(0), "{file}: {err}");
        assert!(out.contains(&format!("{points} points read and checked")), "{file}: {out}");
        assert!(!dir.exists(), "{file}: a dry run writes nothing");
    }
    let shipped = std::fs::read_dir(root().join("sweeps")).expect("sweeps/").count();
    assert_eq!(shipped, 10, "every shipped sweep file is checked above");
    // A sweep file is the same sweep as its command line: its folder resumes the other's.
    let dir = out_dir("from");
    let scene = root().join("scenes/swimmer.ron");
    let sets = ["duration=1.0", "robots[swimmer].gait.frequency=1.5,2.5"];
    let (code, _, err) = nekton(&[
        "sweep",
        &scene.to_string_lossy(),
        "--set",
        sets[0],
        "--set",
        sets[1],
        "--out",
        &dir.to_string_lossy(),
        "--quiet",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let file = dir.with_extension("ron");
    std::fs::write(&file, format!("(scene: {:?}, set: [{:?}, {:?}])", scene.to_string_lossy(), sets[0], sets[1]))
        .expect("written");
    let (code, out, err) =
        nekton(&["sweep", "--from", &file.to_string_lossy(), "--out", &dir.to_string_lossy(), "--quiet"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("resuming: 2 of 2 points are done already") && out.contains("0 points"), "{out} {err}");
    // A sweep file that does not read: located, exit 2.
    for (text, said) in [
        ("(scene: \"s.ron\", set: [\"x=1\"], zipp: true)".to_owned(), ":1:"),
        ("(scene: \"s.ron\", set: [])".to_owned(), "`set` is empty"),
        ("(set: [\"x=1\"])".to_owned(), "scene"),
    ] {
        std::fs::write(&file, &text).expect("written");
        let (code, _, err) = nekton(&["sweep", "--from", &file.to_string_lossy(), "--out", &dir.to_string_lossy()]);
        assert_eq!(code, Some(2), "{text}: {err}");
        assert!(err.contains(&file.to_string_lossy().into_owned()) && err.contains(said), "{text}: {err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_file(&file);
}
