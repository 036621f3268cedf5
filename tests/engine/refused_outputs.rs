//! No output before every output is known to be possible: a command one of whose outputs cannot
//! be made (a folder where a file goes, a file where a folder goes) exits 2 naming it and leaves nothing
//! behind, because every output is made before any is written and what was made is removed when
//! one cannot be.

use crate::bad_input::nekton;
use crate::support::root;
use std::path::{Path, PathBuf};

/// A fresh folder for one test.
fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nekton-refused-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    dir
}

/// Every file and folder under `dir`, relative to it, sorted.
pub(crate) fn contents(dir: &Path) -> Vec<PathBuf> {
    fn walk(dir: &Path, base: &Path, found: &mut Vec<PathBuf>) {
        for entry in std::fs::read_dir(dir).expect("a listing") {
            let path = entry.expect("an entry").path();
            found.push(path.strip_prefix(base).expect("below the base").to_path_buf());
            if path.is_dir() {
                walk(&path, base, found);
            }
        }
    }
    let mut found = Vec::new();
    walk(dir, dir, &mut found);
    found.sort();
    found
}

/// Runs `nekton args` expecting a refusal: exit 2, the message naming `named`, and `dir` holding
/// exactly what it held before.
fn refused(dir: &Path, args: &[&str], named: &Path) {
    let before = contents(dir);
    let (code, out, err) = nekton(args);
    assert_eq!(code, Some(2), "{args:?}: {out}{err}");
    assert!(err.contains(&named.display().to_string()), "{args:?}: the message names {}: {err}", named.display());
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    assert_eq!(contents(dir), before, "{args:?}: nothing is left behind ({err})");
}

fn shown(path: &Path) -> String {
    path.to_string_lossy().into_owned()
}

fn swimmer() -> String {
    shown(&root().join("scenes/swimmer.ron"))
}

/// Two points of the swimmer, half a second each.
pub(crate) const SETS: [&str; 4] = ["--set", "duration=0.5", "--set", "robots[swimmer].gait.frequency=1.5,2.0"];

/// `nekton sweep` of the swimmer's two points into `out`, with `extra`.
pub(crate) fn sweep_args<'a>(scene: &'a str, out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec!["sweep", scene];
    args.extend(SETS);
    args.extend(["--out", out, "--quiet"]);
    args.extend_from_slice(extra);
    args
}

#[test]
fn a_run_whose_recording_is_a_folder_writes_no_csv() {
    let dir = temp("run-rrd");
    let (csv, rrd) = (dir.join("csv"), dir.join("run.rrd"));
    std::fs::create_dir(&rrd).expect("a folder where the recording goes");
    let (scene, csv_arg, rrd_arg) = (swimmer(), shown(&csv), shown(&rrd));
    refused(&dir, &["run", &scene, "--duration", "0.05", "--quiet", "--csv", &csv_arg, "--rrd", &rrd_arg], &rrd);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_run_whose_csv_folder_or_file_cannot_be_made_writes_nothing() {
    let dir = temp("run-csv");
    let (csv, rrd) = (dir.join("csv"), dir.join("run.rrd"));
    std::fs::write(&csv, "").expect("a file where the CSV folder goes");
    let (scene, csv_arg, rrd_arg) = (swimmer(), shown(&csv), shown(&rrd));
    refused(&dir, &["run", &scene, "--duration", "0.05", "--quiet", "--csv", &csv_arg, "--rrd", &rrd_arg], &csv);
    // A folder where one of the robot's files goes: its other files are not left either.
    std::fs::remove_file(&csv).expect("removed");
    let joints = csv.join("swimmer_joints.csv");
    std::fs::create_dir_all(&joints).expect("a folder where a CSV file goes");
    refused(&dir, &["run", &scene, "--duration", "0.05", "--quiet", "--csv", &csv_arg], &joints);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_sweep_whose_points_folder_or_results_folder_is_a_file_writes_nothing() {
    let dir = temp("sweep");
    let out = dir.join("out");
    std::fs::create_dir(&out).expect("a results folder");
    std::fs::write(out.join("points"), "").expect("a file where the points' folder goes");
    let (scene, out_arg) = (swimmer(), shown(&out));
    refused(&dir, &sweep_args(&scene, &out_arg, &["--csv"]), &out.join("points"));
    let file = dir.join("file");
    std::fs::write(&file, "").expect("a file where the results' folder goes");
    let file_arg = shown(&file);
    refused(&dir, &sweep_args(&scene, &file_arg, &[]), &file);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_sweep_job_whose_merge_script_is_a_folder_writes_no_script() {
    let dir = temp("sweep-slurm");
    let job = dir.join("job");
    let merge = job.join("merge.sbatch");
    std::fs::create_dir_all(&merge).expect("a folder where the merge script goes");
    let (scene, job_arg) = (swimmer(), shown(&job));
    refused(&dir, &sweep_args(&scene, &job_arg, &["--slurm", "2"]), &merge);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_merge_whose_second_point_folder_is_a_file_copies_nothing() {
    let dir = temp("sweep-merge");
    let scene = swimmer();
    let shards: Vec<String> = (1..=2).map(|i| shown(&dir.join(format!("shard{i}")))).collect();
    for (i, shard) in shards.iter().enumerate() {
        let slice = format!("{}/2", i + 1);
        let (code, _, err) = nekton(&sweep_args(&scene, shard, &["--csv", "--shard", &slice]));
        assert_eq!(code, Some(0), "{err}");
    }
    let merged = dir.join("merged");
    std::fs::create_dir_all(merged.join("points")).expect("a folder for the points");
    let point = merged.join("points").join("1");
    std::fs::write(&point, "").expect("a file where point 1's folder goes");
    let merged_arg = shown(&merged);
    refused(&dir, &["sweep", "merge", &shards[0], &shards[1], "--out", &merged_arg], &point);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_plot_whose_svg_is_a_folder_draws_no_png() {
    let dir = temp("plot");
    let sweep = dir.join("sweep");
    std::fs::create_dir(&sweep).expect("a sweep's folder");
    let header = "point,robots[swimmer].gait.frequency,robot,status,U,BL_per_s,St,A_over_L,Re,stride_length,\
                  P_plus,E_plus_per_m,COT,tow_force,wall_s,message";
    let rows = "0,1.5,swimmer,ok,0.05,0.16,,,,,,,,,0.1,\n1,2.0,swimmer,ok,0.06,0.19,,,,,,,,,0.1,\n";
    std::fs::write(sweep.join("results.csv"), format!("{header}\n{rows}")).expect("a finished sweep's results");
    let svg = sweep.join("U_vs_robots_swimmer__gait_frequency.svg");
    std::fs::create_dir(&svg).expect("a folder where the SVG goes");
    let sweep_arg = shown(&sweep);
    let x = "robots[swimmer].gait.frequency";
    refused(&dir, &["plot", &sweep_arg, "--x", x], &svg);
    let file = dir.join("file");
    std::fs::write(&file, "").expect("a file where the figures' folder goes");
    let file_arg = shown(&file);
    refused(&dir, &["plot", &sweep_arg, "--x", x, "--out", &file_arg], &file);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_validation_whose_report_is_a_folder_runs_no_case() {
    let dir = temp("validate");
    let out = dir.join("report");
    let report = out.join("validation_report.md");
    std::fs::create_dir_all(&report).expect("a folder where the report goes");
    let out_arg = shown(&out);
    refused(&dir, &["validate", "--out", &out_arg], &report);
    let file = dir.join("file");
    std::fs::write(&file, "").expect("a file where the report's folder goes");
    let file_arg = shown(&file);
    refused(&dir, &["validate", "--out", &file_arg], &file);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A value of scenes/capsule_drop.ron to fit (its written value, 0.004, is inside the bounds).
const FIT: &str = "robots[drop].params.links[0].buoyancy_offset[2]=0.001:0.01";

/// `nekton calibrate` of scenes/capsule_drop.ron against `target` into `out`, with `extra`.
fn calibrate_args<'a>(scene: &'a str, target: &'a str, out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args =
        vec!["calibrate", scene, "--target", target, "--fit", FIT, "--budget", "30", "--out", out, "--quiet"];
    args.extend_from_slice(extra);
    args
}

#[test]
fn a_calibration_whose_folder_is_a_file_or_whose_merge_script_or_figure_is_a_folder_writes_nothing() {
    let dir = temp("calibrate");
    let target = dir.join("target.csv");
    std::fs::write(&target, "time,z\n0.0,0.0\n1.0,-0.01\n").expect("a target");
    let (scene, target_arg) = (shown(&root().join("scenes/capsule_drop.ron")), shown(&target));
    let file = dir.join("file");
    std::fs::write(&file, "").expect("a file where the calibration's folder goes");
    let file_arg = shown(&file);
    refused(&dir, &calibrate_args(&scene, &target_arg, &file_arg, &[]), &file);
    let job = dir.join("job");
    let merge = job.join("merge.sbatch");
    std::fs::create_dir_all(&merge).expect("a folder where the merge script goes");
    let job_arg = shown(&job);
    refused(&dir, &calibrate_args(&scene, &target_arg, &job_arg, &["--slurm", "2"]), &merge);
    // The figure the fit's end draws is checked before the journal is opened: no evaluation runs.
    let fit = dir.join("fit");
    let figure = fit.join("fit.png");
    std::fs::create_dir_all(&figure).expect("a folder where the figure goes");
    let fit_arg = shown(&fit);
    refused(&dir, &calibrate_args(&scene, &target_arg, &fit_arg, &[]), &figure);
    let _ = std::fs::remove_dir_all(&dir);
}
