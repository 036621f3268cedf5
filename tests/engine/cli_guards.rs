//! The command line's guards (`docs/cli_guards.md`), one test per input that got through
//! without one: each is refused through the binary (exit 2, the message naming the input and
//! what it must be) before anything is written.

use crate::bad_input::nekton;
use crate::refused_outputs::contents;
use crate::support::root;
use std::path::{Path, PathBuf};

/// A fresh folder for one test.
fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nekton-guards-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    dir
}

fn shown(path: &Path) -> String {
    path.to_string_lossy().into_owned()
}

/// Runs `nekton args` expecting a refusal: exit 2, the message holding every one of `said`, and
/// `dir` holding exactly what it held before.
fn refused(dir: &Path, args: &[&str], said: &[&str]) {
    let before = contents(dir);
    let (code, out, err) = nekton(args);
    assert_eq!(code, Some(2), "{args:?}: {out}{err}");
    for words in said {
        assert!(err.contains(words), "{args:?}: expected `{words}` in\n{err}");
    }
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    assert_eq!(contents(dir), before, "{args:?}: nothing is written ({err})");
}

#[test]
fn a_zipped_sweep_is_held_to_the_points_bound() {
    // A list has no bound of its own; zipped, its 100 001 values were 100 001 points, each read
    // and checked (a minute) before anything ran. A sweep file holds it: a command line of 100 001
    // values is longer than the system takes.
    let dir = temp("zip");
    let values = std::iter::repeat_n("1.5", 100_001).collect::<Vec<_>>().join(",");
    let file = dir.join("sweep.ron");
    let scene = shown(&root().join("scenes/swimmer.ron"));
    std::fs::write(&file, format!("(scene: {scene:?}, set: [\"robots[swimmer].gait.frequency={values}\"], zip: true)"))
        .expect("a sweep file");
    let (file, out) = (shown(&file), shown(&dir.join("out")));
    refused(
        &dir,
        &["sweep", "--from", &file, "--out", &out, "--quiet"],
        &["the sweep has 100001 points, more than 100000: split it"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_plot_of_a_cell_that_is_not_finite_is_refused_before_a_figure_is_made() {
    // `inf` made an infinite axis: the plot hung with both figures made and empty; NaN was drawn
    // without a word.
    let dir = temp("plot");
    let sweep = dir.join("sweep");
    std::fs::create_dir(&sweep).expect("a sweep's folder");
    let header = "point,robots[swimmer].gait.frequency,robot,status,U,BL_per_s,St,A_over_L,Re,stride_length,\
                  P_plus,E_plus_per_m,COT,tow_force,wall_s,message";
    let csv = sweep.join("results.csv");
    let x = "robots[swimmer].gait.frequency";
    for (rows, line, column, cell) in [
        ("0,1.5,swimmer,ok,inf,0.16,,,,,,,,,0.1,\n", 2, "U", "inf"),
        ("0,1.5,swimmer,ok,0.05,0.16,,,,,,,,,0.1,\n1,2.0,swimmer,ok,NaN,0.19,,,,,,,,,0.1,\n", 3, "U", "NaN"),
        ("0,-inf,swimmer,ok,0.05,0.16,,,,,,,,,0.1,\n", 2, x, "-inf"),
    ] {
        std::fs::write(&csv, format!("{header}\n{rows}")).expect("a sweep's results");
        let place = format!("{}:{line}: {column}: expected a finite number, got `{cell}`", csv.display());
        refused(&dir, &["plot", &shown(&sweep), "--x", x], &[&place]);
    }
    // A failed point's cells are not drawn, so they are not read.
    let (ok, failed) = ("0,1.5,swimmer,ok,0.05,0.16,,,,,,,,,0.1,", "1,2.0,swimmer,failed,inf,,,,,,,,,,0.1,diverged");
    std::fs::write(&csv, format!("{header}\n{ok}\n{failed}\n")).expect("a sweep's results");
    let (code, _, err) = nekton(&["plot", &shown(&sweep), "--x", x]);
    assert_eq!(code, Some(0), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A value of scenes/capsule_drop.ron to fit (its written value, 0.004, is inside the bounds).
const FIT: &str = "robots[drop].params.links[0].buoyancy_offset[2]=0.001:0.01";

/// `nekton calibrate` of scenes/capsule_drop.ron against `target` into `out`, two evaluations, with
/// `extra`.
fn calibrate_args<'a>(scene: &'a str, target: &'a str, out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec!["calibrate", scene, "--target", target, "--fit", FIT, "--budget", "2", "--out", out, "--quiet"];
    args.extend_from_slice(extra);
    args
}

/// The capsule's scene and a trajectory of two rows in `dir`.
fn capsule_and_target(dir: &Path) -> (String, String) {
    let target = dir.join("target.csv");
    std::fs::write(&target, "time,z\n0.0,0.0\n1.0,-0.01\n").expect("a target");
    (shown(&root().join("scenes/capsule_drop.ron")), shown(&target))
}

#[test]
fn a_calibrate_merge_takes_each_restart_once_and_never_writes_into_a_calibration() {
    // `merge r1 r1` listed r1 as two restarts; `merge r1 --out r1` and `merge r1 --out r2`
    // replaced that folder's fitted scene, report, figure and result.
    let dir = temp("merge");
    let (scene, target) = capsule_and_target(&dir);
    let (r1, r2) = (dir.join("r1"), dir.join("r2"));
    for out in [&r1, &r2] {
        let (code, _, err) = nekton(&calibrate_args(&scene, &target, &shown(out), &[]));
        assert_eq!(code, Some(0), "{err}");
    }
    let result = std::fs::read_to_string(r1.join("result.csv")).expect("r1's result");
    let merged = shown(&dir.join("merged"));
    let (r1_arg, r2_arg) = (shown(&r1), shown(&r2));
    // The same folder twice, under one name or two.
    refused(
        &dir,
        &["calibrate", "merge", &r1_arg, &r1_arg, "--out", &merged],
        &[&format!("{r1_arg} and {r1_arg} are the same restart folder: give each restart once")],
    );
    let again = shown(&dir.join(".").join("r1"));
    refused(
        &dir,
        &["calibrate", "merge", &r1_arg, &r2_arg, &again, "--out", &merged],
        &[&format!("{r1_arg} and {again} are the same restart folder")],
    );
    // Into one of the restarts merged, or into another calibration's folder.
    refused(
        &dir,
        &["calibrate", "merge", &r1_arg, &r2_arg, "--out", &shown(&dir.join("r2").join("."))],
        &["is the restart folder", &r2_arg, "the merge would replace its files; give another --out"],
    );
    refused(
        &dir,
        &["calibrate", "merge", &r2_arg, "--out", &r1_arg],
        &[&format!("--out {r1_arg} holds a calibration (evaluations.csv): the merge would replace its files")],
    );
    assert_eq!(std::fs::read_to_string(r1.join("result.csv")).expect("r1's result"), result, "r1 is as it was");
    let (code, _, err) = nekton(&["calibrate", "merge", &r1_arg, &r2_arg, "--out", &merged]);
    assert_eq!(code, Some(0), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn calibrate_window_and_max_offset_are_checked_for_every_objective_and_refused_where_they_do_nothing() {
    // `--objective cycles --window NaN --max-offset=-5` ran: neither was checked, and both went
    // into the journal's key and the Slurm job's command.
    let dir = temp("window");
    let (scene, target) = capsule_and_target(&dir);
    let table = dir.join("cycles.csv");
    std::fs::write(&table, "cycle,mean_speed\n0,0.1\n").expect("a table of cycles");
    let (table, out) = (shown(&table), shown(&dir.join("out")));
    let cycles = ["--objective", "cycles"];
    for (target, extra, said) in [
        (
            &table,
            [&cycles[..], &["--window", "NaN", "--max-offset=-5"]].concat(),
            "--window NaN: expected a fraction of the rows in (0, 1]",
        ),
        (&table, [&cycles[..], &["--max-offset=-5"]].concat(), "--max-offset -5: expected a time from 0 to 10000 s"),
        (
            &table,
            [&cycles[..], &["--window", "0.2"]].concat(),
            "--window 0.2 has no effect with --objective cycles: it is the band of --objective dtw",
        ),
        (
            &table,
            [&cycles[..], &["--max-offset", "1"]].concat(),
            "--max-offset 1 has no effect without --align time or both",
        ),
        (&target, ["--window", "0.2"].to_vec(), "--window 0.2 has no effect with --objective rmse"),
        (
            &target,
            ["--objective", "dtw", "--window", "inf"].to_vec(),
            "--window inf: expected a fraction of the rows in (0, 1]",
        ),
        (&target, ["--max-offset", "1"].to_vec(), "--max-offset 1 has no effect without --align time or both"),
        (
            &target,
            ["--align", "frame", "--max-offset", "1"].to_vec(),
            "--max-offset 1 has no effect without --align time or both",
        ),
        (
            &target,
            ["--align", "time", "--max-offset", "NaN"].to_vec(),
            "--max-offset NaN: expected a time from 0 to 10000 s",
        ),
    ] {
        refused(&dir, &calibrate_args(&scene, target, &out, &extra), &[said]);
    }
    // Where they have an effect they are taken.
    for extra in [["--objective", "dtw", "--window", "0.5"], ["--align", "time", "--max-offset", "0.2"]] {
        let (code, _, err) = nekton(&calibrate_args(&scene, &target, &out, &extra));
        assert_eq!(code, Some(0), "{extra:?}: {err}");
        let _ = std::fs::remove_dir_all(dir.join("out"));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_table_of_cycles_is_held_to_a_trajectorys_row_bound() {
    // A trajectory stops at 1 000 000 rows; a table of cycles had no bound, and its check for a
    // cycle given twice was quadratic.
    let dir = temp("cycle-rows");
    let (scene, _) = capsule_and_target(&dir);
    let mut text = String::from("cycle,mean_speed\n");
    for k in 0..=1_000_000 {
        text.push_str(&format!("{k},0.1\n"));
    }
    let table = dir.join("cycles.csv");
    std::fs::write(&table, text).expect("a table of 1 000 001 cycles");
    let (table, out) = (shown(&table), shown(&dir.join("out")));
    refused(
        &dir,
        &calibrate_args(&scene, &table, &out, &["--objective", "cycles"]),
        &[&format!("{table}:1000002:1: more than 1000000 rows")],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_dtw_whose_band_holds_more_than_1e8_cells_is_refused() {
    // DTW's cost is its band's cells at every comparison: 10 001 rows within a band of all of
    // them (`--window 1`) are 100 020 001.
    let dir = temp("dtw");
    let (scene, _) = capsule_and_target(&dir);
    let mut text = String::from("time,z\n");
    for k in 0..=10_000 {
        text.push_str(&format!("{:.4},0.0\n", k as f64 * 1e-4));
    }
    let target = dir.join("target.csv");
    std::fs::write(&target, text).expect("a target of 10 001 rows");
    let (target, out) = (shown(&target), shown(&dir.join("out")));
    refused(
        &dir,
        &calibrate_args(&scene, &target, &out, &["--objective", "dtw", "--window", "1"]),
        &["--objective dtw: the target's 10001 rows within a band of 10001 rows fill 100020001 cells a comparison, \
           more than 100000000: give a smaller --window or a coarser target (fewer rows)"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}
