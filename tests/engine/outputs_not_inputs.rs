//! No output is an input, and no file has two writers: each command that writes files checks every
//! one of them against every file it reads, and against each other, before anything is made
//! (`Outputs::check_apart`). One test per command, each with an input placed where an output goes:
//! exit 2, the message naming both, the input unchanged byte for byte and nothing written.

use crate::bad_input::nekton;
use crate::refused_outputs::{SETS, contents, sweep_args};
use crate::support::root;
use std::path::{Path, PathBuf};

/// A fresh folder for one test.
fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nekton-not-inputs-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    dir
}

fn shown(path: &Path) -> String {
    path.to_string_lossy().into_owned()
}

/// A shipped scene copied to `to` (its folders made).
fn copy_scene(name: &str, to: &Path) {
    if let Some(dir) = to.parent() {
        std::fs::create_dir_all(dir).expect("a folder");
    }
    std::fs::copy(root().join("scenes").join(name), to).expect("a scene copied");
}

/// Runs `nekton args` expecting a refusal: exit 2, the message holding every one of `said`, every
/// one of `inputs` as it was, byte for byte, and `dir` holding exactly what it held before.
fn refused(dir: &Path, args: &[&str], said: &[String], inputs: &[&Path]) {
    let before = contents(dir);
    let read = || inputs.iter().map(|p| std::fs::read(p).expect("an input")).collect::<Vec<_>>();
    let kept = read();
    let (code, out, err) = nekton(args);
    assert_eq!(code, Some(2), "{args:?}: {out}{err}");
    for words in said {
        assert!(err.contains(words.as_str()), "{args:?}: expected `{words}` in\n{err}");
    }
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    assert!(read() == kept, "{args:?}: every input is as it was ({err})");
    assert_eq!(contents(dir), before, "{args:?}: nothing is written ({err})");
}

/// The message of an output that is an input.
fn is_the_input(output: &Path, input: &Path) -> String {
    format!("cannot write {}: it is the input {}; give another path", output.display(), input.display())
}

#[test]
fn a_run_whose_recording_is_one_of_its_csv_files_is_refused() {
    // `--rrd DIR/swimmer.csv --csv DIR` ran with two writers on one file: the recording's bytes
    // and the CSV rows interleaved.
    let dir = temp("run");
    let scene = dir.join("swimmer.ron");
    copy_scene("swimmer.ron", &scene);
    let csv = dir.join("csv");
    let (scene_arg, csv_arg) = (shown(&scene), shown(&csv));
    let rrd = csv.join("swimmer.csv");
    let rrd_arg = shown(&rrd);
    let said = format!("--rrd and --csv both write {}; give one of them another path", rrd.display());
    refused(
        &dir,
        &["run", &scene_arg, "--duration", "0.05", "--quiet", "--rrd", &rrd_arg, "--csv", &csv_arg],
        &[said],
        &[&scene],
    );
    // The files there already, the recording named another way.
    let (code, _, err) = nekton(&["run", &scene_arg, "--duration", "0.05", "--quiet", "--csv", &csv_arg]);
    assert_eq!(code, Some(0), "{err}");
    let cycles = csv.join("swimmer_cycles.csv");
    let again = dir.join(".").join("csv").join("swimmer_cycles.csv");
    let again_arg = shown(&again);
    let said = format!(
        "--rrd and --csv both write one file, {} and {}; give one of them another path",
        again.display(),
        cycles.display()
    );
    refused(
        &dir,
        &["run", &scene_arg, "--duration", "0.05", "--quiet", "--rrd", &again_arg, "--csv", &csv_arg],
        &[said],
        &[&scene, &cycles, &csv.join("swimmer.csv"), &csv.join("swimmer_joints.csv")],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_sweep_whose_record_results_time_series_or_script_is_its_scene_or_sweep_file_is_refused() {
    // A scene where a point's time series goes was replaced by it; one at the record's place was
    // refused as a record that does not read, one at a script's as another sweep's script.
    let dir = temp("sweep");
    for (name, extra) in
        [("sweep.ron", &[][..]), ("points/0/swimmer.csv", &["--csv"][..]), ("merge.sbatch", &["--slurm", "2"][..])]
    {
        let out = dir.join(format!("out-{}", name.replace('/', "-")));
        let scene = out.join(name);
        copy_scene("swimmer.ron", &scene);
        let (scene_arg, out_arg) = (shown(&scene), shown(&out));
        refused(&dir, &sweep_args(&scene_arg, &out_arg, extra), &[is_the_input(&scene, &scene)], &[&scene]);
    }
    // A sweep file where the results go.
    let scene = dir.join("swimmer.ron");
    copy_scene("swimmer.ron", &scene);
    let out = dir.join("out-from");
    std::fs::create_dir(&out).expect("a results folder");
    let file = out.join("results.csv");
    let set = [SETS[1], SETS[3]];
    std::fs::write(&file, format!("(scene: {:?}, set: {set:?})", shown(&scene))).expect("a sweep file");
    let (file_arg, out_arg) = (shown(&file), shown(&out));
    refused(
        &dir,
        &["sweep", "--from", &file_arg, "--out", &out_arg, "--quiet"],
        &[is_the_input(&file, &file)],
        &[&file, &scene],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[cfg(unix)]
#[test]
fn a_sweep_merge_whose_time_series_copies_are_a_shards_own_files_is_refused() {
    // A merged folder whose `points` links to a shard's: each copy truncated its own source.
    let dir = temp("sweep-merge");
    let scene = dir.join("swimmer.ron");
    copy_scene("swimmer.ron", &scene);
    let scene_arg = shown(&scene);
    let shards: Vec<PathBuf> = (1..=2).map(|i| dir.join(format!("shard{i}"))).collect();
    for (i, shard) in shards.iter().enumerate() {
        let slice = format!("{}/2", i + 1);
        let shard_arg = shown(shard);
        let (code, _, err) = nekton(&sweep_args(&scene_arg, &shard_arg, &["--csv", "--shard", &slice]));
        assert_eq!(code, Some(0), "{err}");
    }
    let merged = dir.join("merged");
    std::fs::create_dir(&merged).expect("a folder for the merge");
    std::os::unix::fs::symlink(shards[0].join("points"), merged.join("points")).expect("a link");
    let series: Vec<PathBuf> = std::fs::read_dir(shards[0].join("points").join("0"))
        .expect("point 0's time series")
        .map(|e| e.expect("an entry").path())
        .collect();
    assert!(!series.is_empty(), "shard 1 holds point 0's time series");
    let inputs: Vec<&Path> = series.iter().map(PathBuf::as_path).collect();
    let (first, second, merged_arg) = (shown(&shards[0]), shown(&shards[1]), shown(&merged));
    refused(
        &dir,
        &["sweep", "merge", &first, &second, "--out", &merged_arg],
        &[
            format!("cannot write {}", merged.join("points").join("0").display()),
            format!("it is the input {}", shards[0].join("points").join("0").display()),
        ],
        &inputs,
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A finished sweep's results, by hand: two points of the swimmer.
const RESULTS: &str = "point,robots[swimmer].gait.frequency,robot,status,U,BL_per_s,St,A_over_L,Re,stride_length,\
                       P_plus,E_plus_per_m,COT,tow_force,wall_s,message\n\
                       0,1.5,swimmer,ok,0.05,0.16,,,,,,,,,0.1,\n\
                       1,2.0,swimmer,ok,0.06,0.19,,,,,,,,,0.1,\n";

#[test]
fn a_plot_whose_figure_is_its_reference_is_refused() {
    // A reference where the SVG goes was drawn over by the figure it was drawn in.
    let dir = temp("plot");
    let sweep = dir.join("sweep");
    std::fs::create_dir(&sweep).expect("a sweep's folder");
    std::fs::write(sweep.join("results.csv"), RESULTS).expect("a finished sweep's results");
    let x = "robots[swimmer].gait.frequency";
    let sweep_arg = shown(&sweep);
    let svg = sweep.join("U_vs_robots_swimmer__gait_frequency.svg");
    std::fs::write(&svg, "x,y,label\n1.5,0.05,paper\n").expect("a reference");
    let svg_arg = shown(&svg);
    refused(&dir, &["plot", &sweep_arg, "--x", x, "--reference", &svg_arg], &[is_the_input(&svg, &svg)], &[&svg]);
    // The PNG, in another folder.
    let figures = dir.join("figures");
    let png = figures.join("U_vs_robots_swimmer__gait_frequency.png");
    std::fs::create_dir(&figures).expect("a folder for the figures");
    std::fs::write(&png, "x,y,label\n2.0,0.06,paper\n").expect("a reference");
    let (png_arg, figures_arg) = (shown(&png), shown(&figures));
    refused(
        &dir,
        &["plot", &sweep_arg, "--x", x, "--reference", &png_arg, "--out", &figures_arg],
        &[is_the_input(&png, &png)],
        &[&png, &sweep.join("results.csv")],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A value of scenes/capsule_drop.ron to fit (its written value, 0.004, is inside the bounds).
const FIT: &str = "robots[drop].params.links[0].buoyancy_offset[2]=0.001:0.01";

/// A trajectory of two rows for the capsule.
const TARGET: &str = "time,z\n0.0,0.0\n1.0,-0.01\n";

/// `nekton calibrate` of `scene` against `target` into `out`, two evaluations, with `extra`.
fn calibrate_args<'a>(scene: &'a str, target: &'a str, out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec!["calibrate", scene, "--target", target, "--fit", FIT, "--budget", "2", "--out", out, "--quiet"];
    args.extend_from_slice(extra);
    args
}

#[test]
fn a_calibration_whose_result_fitted_scene_or_script_is_its_target_or_scene_is_refused() {
    // `--target OUT/result.csv` ran its fit and replaced the target with its result.
    let dir = temp("calibrate");
    let scene = dir.join("capsule_drop.ron");
    copy_scene("capsule_drop.ron", &scene);
    let target = dir.join("target.csv");
    std::fs::write(&target, TARGET).expect("a target");
    let (scene_arg, target_arg) = (shown(&scene), shown(&target));
    // The target where the result goes, and where the job's merge script goes.
    for (name, extra) in [("result.csv", &[][..]), ("merge.sbatch", &["--slurm", "2"][..])] {
        let out = dir.join(format!("out-{name}"));
        std::fs::create_dir(&out).expect("a calibration's folder");
        let placed = out.join(name);
        std::fs::write(&placed, TARGET).expect("a target");
        let (placed_arg, out_arg) = (shown(&placed), shown(&out));
        refused(
            &dir,
            &calibrate_args(&scene_arg, &placed_arg, &out_arg, extra),
            &[is_the_input(&placed, &placed)],
            &[&placed, &scene],
        );
    }
    // The scene where the fitted scene goes.
    let out = dir.join("out-fitted");
    let placed = out.join("fitted.ron");
    copy_scene("capsule_drop.ron", &placed);
    let (placed_arg, out_arg) = (shown(&placed), shown(&out));
    refused(
        &dir,
        &calibrate_args(&placed_arg, &target_arg, &out_arg, &[]),
        &[is_the_input(&placed, &placed)],
        &[&placed, &target],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[cfg(unix)]
#[test]
fn a_calibrate_merge_whose_copy_is_a_restarts_own_file_is_refused() {
    // A merged folder whose report.md is a hard link to a restart's: the copy truncated its source.
    let dir = temp("calibrate-merge");
    let scene = dir.join("capsule_drop.ron");
    copy_scene("capsule_drop.ron", &scene);
    let target = dir.join("target.csv");
    std::fs::write(&target, TARGET).expect("a target");
    let (scene_arg, target_arg) = (shown(&scene), shown(&target));
    let (r1, r2) = (dir.join("r1"), dir.join("r2"));
    for restart in [&r1, &r2] {
        let (code, _, err) = nekton(&calibrate_args(&scene_arg, &target_arg, &shown(restart), &[]));
        assert_eq!(code, Some(0), "{err}");
    }
    let merged = dir.join("merged");
    std::fs::create_dir(&merged).expect("a folder for the merge");
    let report = r1.join("report.md");
    std::fs::hard_link(&report, merged.join("report.md")).expect("a link");
    let (r1_arg, r2_arg, merged_arg) = (shown(&r1), shown(&r2), shown(&merged));
    refused(
        &dir,
        &["calibrate", "merge", &r1_arg, &r2_arg, "--out", &merged_arg],
        &[is_the_input(&merged.join("report.md"), &report)],
        &[&report, &r1.join("fitted.ron"), &r1.join("result.csv")],
    );
    let _ = std::fs::remove_dir_all(&dir);
}
