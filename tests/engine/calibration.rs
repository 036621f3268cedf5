//! Issue 12, calibration: `nekton calibrate` recovers known coefficients of a shipped scene
//! (scenes/capsule_drop.ron) from a run of it, resumes from its journal bit for bit, and refuses
//! bad input with located errors.

use crate::bad_input::nekton;
use crate::support::{root, text};
use nekton::scene::{SceneSource, written_value};
use std::path::{Path, PathBuf};

const SCENE: &str = "scenes/capsule_drop.ron";
const CD: &str = "robots[drop].params.links[0].drag[0].cd[2]";
const ADDED: &str = "robots[drop].params.links[0].added_mass.translational[2]";
const OFFSET: &str = "robots[drop].params.links[0].buoyancy_offset[2]";

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nekton-calibrate-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    dir
}

/// The target: `nekton run --csv` of the scene as shipped (its true values).
fn target(dir: &Path) -> PathBuf {
    let (code, _, err) =
        nekton(&["run", &root().join(SCENE).to_string_lossy(), "--csv", &dir.to_string_lossy(), "--quiet"]);
    assert_eq!(code, Some(0), "{err}");
    dir.join("drop.csv")
}

/// The scene with the three coefficients perturbed: the cross-flow drag coefficient 1.0 -> 1.4
/// (+40 %), the cross-flow added mass 0.18 -> 0.117 kg (-35 %), the centre of buoyancy's height
/// above the centre of mass 4 -> 5.8 mm (+45 %).
pub(crate) fn perturbed(dir: &Path) -> PathBuf {
    let scene = text(SCENE)
        .replacen("cd: (0.3, 1.0, 1.0)", "cd: (0.3, 1.0, 1.4)", 1)
        .replacen("translational: (0.02, 0.18, 0.18)", "translational: (0.02, 0.18, 0.117)", 1)
        .replacen("buoyancy_offset: (0.0, 0.0, 0.004)", "buoyancy_offset: (0.0, 0.0, 0.0058)", 1);
    let path = dir.join("perturbed.ron");
    std::fs::write(&path, scene).expect("written");
    path
}

fn calibrate(scene: &Path, target: &Path, out: &Path, extra: &[&str]) -> (Option<i32>, String, String) {
    let fits = [format!("{CD}=0.5:2.0"), format!("{ADDED}=0.05:0.4"), format!("{OFFSET}=0.001:0.01")];
    let mut args = vec!["calibrate", scene.to_str().expect("utf-8"), "--target", target.to_str().expect("utf-8")];
    for fit in &fits {
        args.extend(["--fit", fit.as_str()]);
    }
    args.extend(["--out", out.to_str().expect("utf-8"), "--quiet"]);
    args.extend(extra);
    nekton(&args)
}

/// A fitted value in the fitted scene (the number before its comment).
fn fitted(scene: &str, path: &str) -> f64 {
    let value = written_value(&SceneSource::new("fitted.ron", scene), path).expect("the path").expect("written");
    value.split_whitespace().next().expect("a number").parse().expect("a number")
}

/// The root's positions of a `nekton run --csv` file, by row: (time, x, y, z).
fn positions(csv: &str) -> Vec<[f64; 4]> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let at = |name: &str| header.iter().position(|h| *h == name).expect("a column");
    let (t, x, y, z) = (at("time"), at("x"), at("y"), at("z"));
    lines
        .map(|l| {
            let cells: Vec<f64> = l.split(',').map(|c| c.parse().expect("a number")).collect();
            [cells[t], cells[x], cells[y], cells[z]]
        })
        .collect()
}

/// The recovery test (docs/calibration.md): from values 35-45 % off, CMA-ES (400 evaluations, about 6 s on
/// this machine's two cores) brings every value within 2 % of the truth, and the fitted scene,
/// run again, follows the target within 1 % of the target's path length (RMS of the position
/// error over the run).
#[test]
fn calibration_recovers_three_perturbed_coefficients_from_a_run_and_resumes_bit_for_bit() {
    let dir = temp("recovery");
    let target = target(&dir.join("target"));
    let scene = perturbed(&dir);
    let out = dir.join("fit");
    let (code, stdout, err) = calibrate(&scene, &target, &out, &["--budget", "400", "--seed", "1"]);
    assert_eq!(code, Some(0), "{err}");
    println!("{stdout}");
    let fitted_scene = std::fs::read_to_string(out.join("fitted.ron")).expect("the fitted scene");
    for (path, truth) in [(CD, 1.0), (ADDED, 0.18), (OFFSET, 0.004)] {
        let value = fitted(&fitted_scene, path);
        assert!((value - truth).abs() <= 0.02 * truth, "{path}: fitted {value}, true {truth}");
    }
    assert!(fitted_scene.contains("/* nekton calibrate: fitted to"), "each value says where it came from");
    // The fitted scene, run on its own, against the target.
    let fitted_path = dir.join("fitted.ron");
    std::fs::write(&fitted_path, &fitted_scene).expect("written");
    let rerun = dir.join("rerun");
    let (code, _, err) = nekton(&["run", &fitted_path.to_string_lossy(), "--csv", &rerun.to_string_lossy(), "--quiet"]);
    assert_eq!(code, Some(0), "{err}");
    let (want, got) = (
        positions(&std::fs::read_to_string(&target).expect("target")),
        positions(&std::fs::read_to_string(rerun.join("drop.csv")).expect("rerun")),
    );
    assert_eq!(want.len(), got.len());
    let length: f64 = want.windows(2).map(|w| (1..4).map(|k| (w[1][k] - w[0][k]).powi(2)).sum::<f64>().sqrt()).sum();
    let squares: f64 = want.iter().zip(&got).map(|(a, b)| (1..4).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>()).sum();
    let rms = (squares / want.len() as f64).sqrt();
    println!("the fitted scene against the target: RMS position error {rms:.2e} m on a path of {length:.4} m");
    assert!(rms < 0.01 * length, "RMS position error {rms} m against a path of {length} m");
    for file in ["report.md", "fit.png", "evaluations.csv"] {
        assert!(out.join(file).exists(), "{file}");
    }
    // The same command again replays every evaluation from the journal and fits the same values.
    let (code, again, err) = calibrate(&scene, &target, &out, &["--budget", "400", "--seed", "1"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("resuming: ") && err.contains(" evaluations replayed"), "{err}");
    let refit = std::fs::read_to_string(out.join("fitted.ron")).expect("the fitted scene");
    for path in [CD, ADDED, OFFSET] {
        assert_eq!(fitted(&refit, path).to_bits(), fitted(&fitted_scene, path).to_bits(), "{path}\n{again}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A calibration killed in the middle (SIGKILL, as a cluster's time limit does) and run again
/// with the same command picks up its journal and ends with the same values, bit for bit, as one
/// that was never stopped.
#[test]
fn calibration_killed_midway_resumes_to_the_same_fit() {
    let dir = temp("killed");
    let target = target(&dir.join("target"));
    let scene = perturbed(&dir);
    let (whole, cut) = (dir.join("whole"), dir.join("cut"));
    let budget = ["--budget", "200", "--seed", "3"];
    let (code, _, err) = calibrate(&scene, &target, &whole, &budget);
    assert_eq!(code, Some(0), "{err}");
    let fits = [format!("{CD}=0.5:2.0"), format!("{ADDED}=0.05:0.4"), format!("{OFFSET}=0.001:0.01")];
    let mut args: Vec<String> = vec!["calibrate".into(), scene.to_string_lossy().into(), "--target".into()];
    args.push(target.to_string_lossy().into());
    for fit in &fits {
        args.extend(["--fit".into(), fit.clone()]);
    }
    args.extend(["--out".into(), cut.to_string_lossy().into(), "--quiet".into()]);
    args.extend(budget.iter().map(|a| (*a).to_owned()));
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_nekton")).args(&args).spawn().expect("runs");
    let journal = cut.join("evaluations.csv");
    let started = std::time::Instant::now();
    while std::fs::read_to_string(&journal).map_or(0, |t| t.lines().count()) < 60 {
        assert!(started.elapsed().as_secs() < 60, "the calibration writes its journal");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().expect("killed");
    let _ = child.wait();
    assert!(!cut.join("fitted.ron").exists(), "killed before the end");
    let (code, _, err) = calibrate(&scene, &target, &cut, &budget);
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("resuming: "), "{err}");
    let read = |dir: &Path| std::fs::read_to_string(dir.join("fitted.ron")).expect("the fitted scene");
    let (a, b) = (read(&whole), read(&cut));
    for path in [CD, ADDED, OFFSET] {
        assert_eq!(fitted(&a, path).to_bits(), fitted(&b, path).to_bits(), "{path}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The target as a camera would have filmed it: its clock started 0.2 s into the drop, its axes
/// turned 25 deg about the vertical and its origin at (0.5, -0.3, 0.1) m in the world
/// (`p_camera = R_z(-25 deg) (p - origin)`), every tenth row from 0.2 s to 2.8 s, with x, y, z and
/// pitch (from the quaternion: `asin(-x_z)`, `x_z = 2 (qx qz - qw qy)`).
fn camera_target(run: &Path, path: &Path) {
    let text = std::fs::read_to_string(run).expect("the run");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let at = |name: &str| header.iter().position(|h| *h == name).expect("a column");
    let (s, c) = 25f64.to_radians().sin_cos();
    let mut out = String::from("time,x,y,z,pitch\n");
    for line in lines.skip(200).step_by(10).take(260) {
        let v: Vec<f64> = line.split(',').map(|c| c.parse().expect("a number")).collect();
        let (x, y, z) = (v[at("x")] - 0.5, v[at("y")] + 0.3, v[at("z")] - 0.1);
        let (qw, qx, qy, qz) = (v[at("qw")], v[at("qx")], v[at("qy")], v[at("qz")]);
        let pitch = (-(2.0 * (qx * qz - qw * qy))).asin().to_degrees();
        out.push_str(&format!("{},{},{},{z},{pitch}\n", v[at("time")] - 0.2, c * x + s * y, -s * x + c * y));
    }
    std::fs::write(path, out).expect("written");
}

/// The number after `label` in the report (up to the next space, comma or bracket).
fn reported(report: &str, label: &str) -> Vec<f64> {
    let line = report.lines().find(|l| l.contains(label)).unwrap_or_else(|| panic!("`{label}` in\n{report}"));
    line[line.find(label).expect("there") + label.len()..]
        .split([' ', ',', '(', ')'])
        .filter_map(|w| w.parse::<f64>().ok())
        .collect()
}

/// With `--align both` the fit finds the camera's clock and frame with the values: within 1 ms,
/// 0.01 deg and 1 mm, the values again within 2 %.
#[test]
fn calibration_aligns_a_camera_target_in_time_and_frame() {
    let dir = temp("camera");
    let run = target(&dir.join("target"));
    let camera = dir.join("camera.csv");
    camera_target(&run, &camera);
    let scene = perturbed(&dir);
    let out = dir.join("fit");
    let (code, stdout, err) = calibrate(&scene, &camera, &out, &["--align", "both", "--budget", "400"]);
    assert_eq!(code, Some(0), "{err}");
    println!("{stdout}");
    let report = std::fs::read_to_string(out.join("report.md")).expect("the report");
    let offset = reported(&report, "time offset (run time = target time + offset): ");
    assert!((offset[0] - 0.2).abs() < 1e-3, "{offset:?}");
    let frame = reported(&report, "target frame in the run's: turned ");
    assert!((frame[0] - 25.0).abs() < 0.01, "{frame:?}");
    for (got, want) in frame[1..4].iter().zip([0.5, -0.3, 0.1]) {
        assert!((got - want).abs() < 1e-3, "{frame:?}");
    }
    let fitted_scene = std::fs::read_to_string(out.join("fitted.ron")).expect("the fitted scene");
    for (path, truth) in [(CD, 1.0), (ADDED, 0.18), (OFFSET, 0.004)] {
        let value = fitted(&fitted_scene, path);
        assert!((value - truth).abs() <= 0.02 * truth, "{path}: fitted {value}, true {truth}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--objective cycles`: the swimmer's per-cycle table (its `_cycles.csv`, every metric) from a
/// run of the scene as shipped, and its head's axial drag coefficient fitted back from 40 % off
/// (0.05 -> 0.07) by CMA-ES in 80 evaluations (the start, 19 generations of 4 and 3 points of a
/// 20th): within 2 %.
#[test]
fn calibration_fits_a_per_cycle_table() {
    let dir = temp("cycles");
    let (code, _, err) = nekton(&[
        "run",
        &root().join("scenes/swimmer.ron").to_string_lossy(),
        "--csv",
        &dir.to_string_lossy(),
        "--quiet",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let scene = dir.join("swimmer.ron");
    let text = text("scenes/swimmer.ron");
    let head = text.find("name: \"head\"").expect("the head");
    let at = head + text[head..].find("cd: (0.05, 1.0, 1.0)").expect("its drag");
    let perturbed = format!("{}cd: (0.07, 1.0, 1.0){}", &text[..at], &text[at + "cd: (0.05, 1.0, 1.0)".len()..]);
    std::fs::write(&scene, perturbed).expect("written");
    let table = dir.join("swimmer_cycles.csv");
    let out = dir.join("fit");
    let path = "robots[swimmer].params.links[head].drag[0].cd[0]";
    let fit = format!("{path}=0.01:0.2");
    let (code, stdout, err) = nekton(&[
        "calibrate",
        &scene.to_string_lossy(),
        "--target",
        &table.to_string_lossy(),
        "--objective",
        "cycles",
        "--fit",
        &fit,
        "--budget",
        "80",
        "--out",
        &out.to_string_lossy(),
        "--quiet",
    ]);
    assert_eq!(code, Some(0), "{err}");
    println!("{stdout}");
    let fitted_scene = std::fs::read_to_string(out.join("fitted.ron")).expect("the fitted scene");
    let value = fitted(&fitted_scene, path);
    assert!((value - 0.05).abs() <= 0.02 * 0.05, "fitted {value}, true 0.05");
    let report = std::fs::read_to_string(out.join("report.md")).expect("the report");
    assert!(report.contains("`mean_speed` per cycle: table "), "{report}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--optimiser ga --pareto` with two terms (position and pitch): the front written to
/// `pareto.csv` is non-dominated (no member at least as good in both terms and better in one than
/// another), and the fitted scene takes its member of least weighted sum.
#[test]
fn calibration_writes_the_pareto_front_of_two_terms() {
    let dir = temp("pareto");
    let target = target(&dir.join("target"));
    let scene = perturbed(&dir);
    let out = dir.join("fit");
    let extra = ["--weights", "position=1,pitch=0.01", "--optimiser", "ga", "--pareto", "--budget", "800"];
    let (code, _, err) = calibrate(&scene, &target, &out, &extra);
    assert_eq!(code, Some(0), "{err}");
    let csv = std::fs::read_to_string(out.join("pareto.csv")).expect("the front");
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some(format!("{CD},{ADDED},{OFFSET},position,pitch,weighted").as_str()));
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|c| c.parse().expect("a number")).collect()).collect();
    assert!(rows.len() >= 2, "{csv}");
    for a in &rows {
        for b in &rows {
            let dominates = b[3] <= a[3] && b[4] <= a[4] && (b[3] < a[3] || b[4] < a[4]);
            assert!(!dominates, "{b:?} dominates {a:?}");
        }
    }
    let best = rows.iter().min_by(|a, b| a[5].total_cmp(&b[5])).expect("a member");
    let fitted_scene = std::fs::read_to_string(out.join("fitted.ron")).expect("the fitted scene");
    for (k, path) in [CD, ADDED, OFFSET].iter().enumerate() {
        assert_eq!(fitted(&fitted_scene, path).to_bits(), best[k].to_bits(), "{path}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn calibration_refuses_bad_input_with_located_errors() {
    let dir = temp("bad");
    let target = target(&dir.join("target"));
    let scene = root().join(SCENE);
    let run = |target: &Path, extra: &[&str]| {
        let mut args =
            vec!["calibrate", scene.to_str().expect("utf-8"), "--target", target.to_str().expect("utf-8"), "--quiet"];
        args.extend(["--out", dir.to_str().expect("utf-8")]);
        args.extend(extra);
        nekton(&args)
    };
    let line = |needle: &str| text(SCENE).lines().position(|l| l.contains(needle)).expect("in the scene") + 1;
    let times = dir.join("late.csv");
    std::fs::write(&times, "time,z\n10.0,1.0\n11.0,0.9\n").expect("written");
    let no_pitch = dir.join("z_only.csv");
    std::fs::write(&no_pitch, "time,z\n0.0,1.0\n1.0,0.9\n").expect("written");
    let cases: Vec<(Vec<String>, &Path, String)> = vec![
        (vec!["--fit".into(), format!("{CD}=2.0:0.5")], &target, "expected LO below HI".into()),
        (vec!["--fit".into(), format!("{CD}=0.5:abc")], &target, "expected bounds LO:HI of finite numbers".into()),
        (
            vec!["--fit".into(), "robots[drop].params.links[0].drag[0].cd[5]=0.5:2.0".into()],
            &target,
            format!("{SCENE}:{}:", line("cd: (0.3, 1.0, 1.0)")),
        ),
        (
            vec!["--fit".into(), "robots[fish].gait.frequency=0.5:2.0".into()],
            &target,
            "has no element named `fish`".into(),
        ),
        (
            vec!["--fit".into(), format!("{CD}=-1.0:2.0")],
            &target,
            // A value the fit sets is refused as the override it is, not at the scene's line.
            format!("--set {CD}=-1.0: robots[drop].params.links[0].drag[0]: expected drag coefficients >= 0"),
        ),
        (vec!["--fit".into(), format!("{CD}=1.5:2.0")], &target, "the scene's value 1 is outside the bounds".into()),
        (
            vec!["--fit".into(), format!("{CD}=0.5:2.0"), "--weights".into(), "pitch=1".into()],
            &no_pitch,
            "the objective's term `pitch` needs a column the target".into(),
        ),
        (
            vec!["--fit".into(), format!("{CD}=0.5:2.0")],
            &times,
            "the target's times 10 to 11 s do not fall within the run's 0 to 3 s".into(),
        ),
        (
            vec!["--fit".into(), format!("{CD}=0.5:2.0"), "--weights".into(), "speed=1".into()],
            &target,
            "no term `speed`".into(),
        ),
        (
            vec!["--fit".into(), format!("{CD}=0.5:2.0"), "--budget".into(), "0".into()],
            &target,
            "--budget 0: expected 1 to".into(),
        ),
        (
            vec!["--fit".into(), format!("{CD}=0.5:2.0"), "--window".into(), "0".into()],
            &target,
            "--window 0: expected".into(),
        ),
        (
            vec!["--fit".into(), format!("{CD}=0.5:2.0"), "--pareto".into()],
            &target,
            "--pareto needs --optimiser ga".into(),
        ),
        (
            vec!["--fit".into(), format!("{CD}=0.5:2.0"), "--max-offset".into(), "inf".into()],
            &target,
            "--max-offset inf: expected a time from 0 to".into(),
        ),
        (
            vec!["--fit".into(), format!("{CD}=0.5:2.0"), "--weights".into(), "position=-1".into()],
            &target,
            "expected a weight above 0".into(),
        ),
        (
            vec!["--fit".into(), format!("{CD}=0.5:2.0"), "--objective".into(), "cycles".into()],
            &target,
            "expected a `cycle` column".into(),
        ),
        (
            vec![
                "--fit".into(),
                format!("{CD}=0.5:2.0"),
                "--pareto".into(),
                "--optimiser".into(),
                "ga".into(),
                "--weights".into(),
                "z=1".into(),
            ],
            &target,
            "--pareto needs an objective of two or more terms".into(),
        ),
    ];
    for (extra, target, expected) in cases {
        let extra: Vec<&str> = extra.iter().map(String::as_str).collect();
        let (code, _, err) = run(target, &extra);
        assert_eq!(code, Some(2), "{extra:?}: {err}");
        assert!(err.contains(&expected), "{extra:?}: expected `{expected}` in\n{err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The rows of a `restarts.csv` after its header, as their cells.
fn restart_rows(dir: &Path) -> Vec<Vec<String>> {
    let list = std::fs::read_to_string(dir.join("restarts.csv")).expect("restarts.csv");
    list.lines().skip(1).map(|l| l.split(',').map(str::to_owned).collect()).collect()
}

#[test]
fn calibration_restarts_are_seeded_runs_and_merge_keeps_the_best() {
    // Restart I of N (`--shard I/N`) is the same calibration from seed S + I - 1: its fit is,
    // bit for bit, that of a plain run with that seed. `calibrate merge` keeps the restart of
    // least error (its fitted scene copied byte for byte) and lists all of them.
    let dir = temp("restarts");
    let target = target(&dir.join("target"));
    let scene = perturbed(&dir);
    let budget = ["--budget", "60"];
    for i in 1..=3 {
        let shard = format!("{i}/3");
        let (code, _, err) =
            calibrate(&scene, &target, &dir.join(format!("shards/{i}")), &[&budget[..], &["--shard", &shard]].concat());
        assert_eq!(code, Some(0), "restart {i}: {err}");
    }
    let (code, _, err) = calibrate(&scene, &target, &dir.join("seed2"), &[&budget[..], &["--seed", "2"]].concat());
    assert_eq!(code, Some(0), "{err}");
    let fitted_of = |d: &str| std::fs::read_to_string(dir.join(d).join("fitted.ron")).expect("fitted.ron");
    assert_eq!(fitted_of("shards/2"), fitted_of("seed2"), "restart 2 of 3 is the calibration from seed 2");
    let shards: Vec<String> = (1..=3).map(|i| dir.join(format!("shards/{i}")).to_string_lossy().into_owned()).collect();
    let merged = dir.join("merged");
    let mut args = vec!["calibrate", "merge"];
    args.extend(shards.iter().map(String::as_str));
    args.extend(["--out", merged.to_str().expect("utf-8")]);
    let (code, out, err) = nekton(&args);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("best of 3 restarts"), "{out}");
    let rows = restart_rows(&merged);
    assert_eq!(rows.len(), 3, "one row per restart");
    // dir, best, seed, evaluations, seconds, error, then the values.
    let seeds: Vec<&str> = rows.iter().map(|r| r[2].as_str()).collect();
    assert_eq!(seeds, ["1", "2", "3"]);
    let errors: Vec<f64> = rows.iter().map(|r| r[5].parse().expect("an error")).collect();
    let best = (0..3).min_by(|&a, &b| errors[a].total_cmp(&errors[b])).expect("three");
    let flags: Vec<&str> = rows.iter().map(|r| r[1].as_str()).collect();
    assert_eq!(flags.iter().filter(|f| **f == "1").count(), 1, "one best: {flags:?}");
    assert_eq!(flags[best], "1", "the least error is the best: {errors:?}");
    assert_eq!(fitted_of("merged"), fitted_of(&format!("shards/{}", best + 1)));
    // Refused: a folder without a finished restart, and a restart of another calibration.
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).expect("made");
    let (code, _, err) = nekton(&[
        "calibrate",
        "merge",
        &shards[0],
        empty.to_str().expect("utf-8"),
        "--out",
        &dir.join("m1").to_string_lossy(),
    ]);
    assert_eq!(code, Some(2));
    assert!(err.contains("no result.csv, so its restart has not finished"), "{err}");
    let other = dir.join("other");
    let fit = format!("{CD}=0.5:2.0");
    let (code, _, err) = nekton(&[
        "calibrate",
        scene.to_str().expect("utf-8"),
        "--target",
        target.to_str().expect("utf-8"),
        "--fit",
        &fit,
        "--budget",
        "20",
        "--out",
        other.to_str().expect("utf-8"),
        "--quiet",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let (code, _, err) = nekton(&[
        "calibrate",
        "merge",
        &shards[0],
        other.to_str().expect("utf-8"),
        "--out",
        &dir.join("m2").to_string_lossy(),
    ]);
    assert_eq!(code, Some(2));
    assert!(err.contains("is a restart of another calibration"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn calibration_restarts_as_a_slurm_job_array_are_written_with_every_argument() {
    // `--slurm N` checks the calibration, then writes the array (restart I into DIR/shards/I) and
    // the merge; each restart runs the same arguments, quoted.
    let dir = temp("slurm-script");
    let target = target(&dir.join("target"));
    let scene = perturbed(&dir);
    let job = dir.join("job");
    let (code, out, err) = calibrate(
        &scene,
        &target,
        &job,
        &["--budget", "60", "--weights", "position=2", "--slurm", "3", "--sbatch=--time=00:10:00"],
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("(3 restarts)"), "{out}");
    let array = std::fs::read_to_string(job.join("calibrate.sbatch")).expect("the array script");
    for part in [
        "#SBATCH --array=1-3",
        "#SBATCH --time=00:10:00",
        &format!("--fit '{CD}=0.5:2.0'"),
        "--weights 'position=2'",
        "--optimiser cmaes --seed 1 --budget 60",
        "--shard \"${SLURM_ARRAY_TASK_ID}/3\"",
    ] {
        assert!(array.contains(part), "the array script has `{part}`:\n{array}");
    }
    let merge = std::fs::read_to_string(job.join("merge.sbatch")).expect("the merge script");
    assert!(merge.contains("calibrate merge") && merge.contains("/shards/'*"), "{merge}");
    // A bad calibration writes no job.
    let bad = dir.join("bad");
    let (code, _, err) = calibrate(&scene, &target, &bad, &["--budget", "0", "--slurm", "3"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(!bad.join("calibrate.sbatch").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
