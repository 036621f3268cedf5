//! Issue 11, sweeps beyond one machine: `--shard I/N` runs one of N disjoint slices of a sweep,
//! `nekton sweep merge` joins the slices' folders, and `--slurm N` writes (and with `--submit`
//! submits) a Slurm job array of the slices and a merge job. In every case the joined folder holds
//! what the same sweep run in one process holds, point for point (all but the wall time).

use crate::bad_input::nekton;
use crate::support::root;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A fresh folder under the system's temporary one.
fn out_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nekton-shards-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// Five points of the swimmer, one second each.
const SETS: [&str; 4] = ["--set", "duration=1.0", "--set", "robots[swimmer].gait.frequency=1,1.5,2,2.5,3"];

fn swimmer() -> String {
    root().join("scenes/swimmer.ron").to_string_lossy().into_owned()
}

/// `nekton sweep` of the swimmer's five points with `extra`, into `dir`.
fn sweep(dir: &Path, extra: &[&str]) -> (Option<i32>, String, String) {
    let (scene, out) = (swimmer(), dir.to_string_lossy().into_owned());
    nekton(&[&["sweep", scene.as_str()], &SETS[..], &["--out", out.as_str(), "--quiet"], extra].concat())
}

/// A folder's rows without their wall times, in point order: results.csv's lines and
/// results.jsonl's objects.
fn rows(dir: &Path) -> (Vec<String>, Vec<serde_json::Value>) {
    let csv = std::fs::read_to_string(dir.join("results.csv")).expect("results.csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let wall = header.iter().position(|c| *c == "wall_s").expect("a wall_s column");
    let mut csv: Vec<String> = lines
        .map(|l| {
            let mut cells: Vec<&str> = l.split(',').collect();
            cells.remove(wall);
            cells.join(",")
        })
        .collect();
    csv.sort_by_key(|l| l.split(',').next().and_then(|p| p.parse::<usize>().ok()));
    let jsonl = std::fs::read_to_string(dir.join("results.jsonl")).expect("results.jsonl");
    let mut jsonl: Vec<serde_json::Value> = jsonl
        .lines()
        .map(|l| {
            let mut row: serde_json::Value = serde_json::from_str(l).expect("a JSON row");
            row.as_object_mut().expect("an object").remove("wall_s").expect("a wall time");
            row
        })
        .collect();
    jsonl.sort_by_key(|r| r["point"].as_u64());
    (csv, jsonl)
}

#[test]
fn shards_merged_hold_what_one_process_holds() {
    let base = out_dir("merge");
    let whole = base.join("whole");
    let (code, _, err) = sweep(&whole, &[]);
    assert_eq!(code, Some(0), "{err}");
    let shard = |i: usize| base.join(format!("shard{i}"));
    for i in 1..=3 {
        let (code, out, err) = sweep(&shard(i), &["--shard", &format!("{i}/3")]);
        assert_eq!(code, Some(0), "{err}");
        // Points 0..5 round robin over 3 shards: 1/3 has 0 and 3, 2/3 has 1 and 4, 3/3 has 2.
        let held = if i == 3 { 1 } else { 2 };
        assert!(out.contains(&format!("{held} points, 0 failed")), "shard {i}/3: {out}");
    }
    let merged = base.join("merged");
    let dirs: Vec<String> = [3, 1, 2].iter().map(|&i| shard(i).to_string_lossy().into_owned()).collect();
    let merge_args = |out: &Path| {
        let mut args: Vec<String> = vec!["sweep".into(), "merge".into()];
        args.extend(dirs.iter().cloned());
        args.extend(["--out".into(), out.to_string_lossy().into_owned()]);
        args
    };
    let args = merge_args(&merged);
    let (code, out, err) = nekton(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("merged 3 shards: 5 points, 0 failed"), "{out}");
    let (csv, jsonl) = rows(&merged);
    assert_eq!(csv.len(), 5, "{csv:?}");
    assert_eq!(rows(&whole), (csv, jsonl), "the merged rows against the sweep in one process");
    // The merged folder is the whole sweep's: the same sweep there finds every point done.
    let (code, out, err) = sweep(&merged, &[]);
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("resuming: 5 of 5 points are done already") && out.contains("0 points"), "{out} {err}");
    // Merging again into a folder with results: refused, nothing overwritten.
    let (code, _, err) = nekton(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("already holds results"), "{err}");
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn a_merge_refuses_shards_that_are_not_one_whole_sweep() {
    let base = out_dir("refuse");
    let shard = |i: usize| base.join(format!("shard{i}")).to_string_lossy().into_owned();
    for i in 1..=2 {
        let (code, _, err) = sweep(Path::new(&shard(i)), &["--shard", &format!("{i}/2")]);
        assert_eq!(code, Some(0), "{err}");
    }
    let other = base.join("other").to_string_lossy().into_owned();
    let (code, _, err) =
        nekton(&["sweep", &swimmer(), "--set", "duration=0.5", "--shard", "2/2", "--out", &other, "--quiet"]);
    assert_eq!(code, Some(0), "{err}");
    let out = base.join("out").to_string_lossy().into_owned();
    let merge = |dirs: &[&str]| nekton(&[&["sweep", "merge"], dirs, &["--out", out.as_str()]].concat());
    for (dirs, said) in [
        (vec![shard(1)], "missing shards: 2/2".to_owned()),
        (vec![shard(1), shard(1)], "both hold shard 1/2".to_owned()),
        (vec![shard(1), other.clone()], "hold different sweeps".to_owned()),
        (vec![base.join("nowhere").to_string_lossy().into_owned()], "cannot read".to_owned()),
    ] {
        let dirs: Vec<&str> = dirs.iter().map(String::as_str).collect();
        let (code, _, err) = merge(&dirs);
        assert_eq!(code, Some(2), "{dirs:?}: {err}");
        assert!(err.contains(&said), "{dirs:?}: {err}");
    }
    // A shard that lost a point's row (a job that timed out): the merge names the point.
    let csv = Path::new(&shard(2)).join("results.csv");
    let text = std::fs::read_to_string(&csv).expect("results.csv");
    let kept: Vec<&str> = text.lines().filter(|l| !l.starts_with("3,")).collect();
    std::fs::write(&csv, format!("{}\n", kept.join("\n"))).expect("rewritten");
    let (code, _, err) = merge(&[&shard(1), &shard(2)]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("(shard 2/2) lacks points 3: run its command again"), "{err}");
    assert!(!Path::new(&out).join("results.csv").exists(), "nothing written");
    // The same shard rerun resumes with that point; a whole sweep into a shard's folder is refused.
    let (code, out_text, err) = sweep(Path::new(&shard(2)), &["--shard", "2/2"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("resuming: 1 of 2 points") && out_text.contains("1 points, 0 failed"), "{out_text} {err}");
    let (code, _, err) = sweep(Path::new(&shard(2)), &[]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("holds shard 2/2 of this sweep, not the whole sweep"), "{err}");
    for bad in ["0/2", "3/2", "1/0", "1-2"] {
        let (code, _, err) = sweep(&base.join("bad"), &["--shard", bad]);
        assert_eq!(code, Some(2), "{bad}: {err}");
        assert!(err.contains("expected I/N"), "{bad}: {err}");
    }
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn a_failed_point_merges_as_failed() {
    // tests/scenes/diverging.ron: 100 N on a 10 g ball diverges at step 7; 1e-3 N runs.
    let base = out_dir("failed");
    let scene = root().join("tests/scenes/diverging.ron").to_string_lossy().into_owned();
    let set = "robots[rocket].loads[0].force=(100.0, 0.0, 0.0),(0.001, 0.0, 0.0)";
    let shard = |i: usize| base.join(format!("shard{i}")).to_string_lossy().into_owned();
    for (i, code) in [(1, 1), (2, 0)] {
        let shard_arg = format!("{i}/2");
        let args = ["sweep", &scene, "--set", set, "--shard", &shard_arg, "--out", &shard(i), "--quiet"];
        let (got, out, err) = nekton(&args);
        assert_eq!(got, Some(code), "{out} {err}");
    }
    let out = base.join("out").to_string_lossy().into_owned();
    let (code, said, err) = nekton(&["sweep", "merge", &shard(1), &shard(2), "--out", &out]);
    assert_eq!(code, Some(0), "{err}");
    assert!(said.contains("2 points, 1 failed"), "{said}");
    let (csv, _) = rows(Path::new(&out));
    assert!(csv[0].starts_with("0,") && csv[0].contains(",failed,") && csv[0].contains("step 7"), "{csv:?}");
    let _ = std::fs::remove_dir_all(&base);
}

/// Runs a written job script with bash as Slurm would run one array task (or the merge).
fn run_script(script: &Path, task: Option<usize>) {
    let mut bash = Command::new("bash");
    bash.arg(script).env("SLURM_CPUS_PER_TASK", "1");
    if let Some(task) = task {
        bash.env("SLURM_ARRAY_TASK_ID", task.to_string());
    }
    let out = bash.output().expect("bash runs");
    assert!(out.status.success(), "{}: {}", script.display(), String::from_utf8_lossy(&out.stderr));
}

#[test]
fn slurm_scripts_run_the_shards_and_the_merge() {
    let base = out_dir("slurm");
    let whole = base.join("whole");
    let (code, _, err) = sweep(&whole, &[]);
    assert_eq!(code, Some(0), "{err}");
    let job = base.join("job");
    let (code, out, err) = sweep(&job, &["--slurm", "2", "--sbatch=--time=00:10:00"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("(5 points in 2 shards)") && out.contains("sbatch --dependency=afterany:$job"), "{out}");
    let array = std::fs::read_to_string(job.join("sweep.sbatch")).expect("the array script");
    for line in ["#SBATCH --array=1-2\n", "#SBATCH --cpus-per-task=1\n", "#SBATCH --time=00:10:00\n"] {
        assert!(array.contains(line), "{line} in {array}");
    }
    assert!(array.contains("--shard \"${SLURM_ARRAY_TASK_ID}/2\""), "{array}");
    assert!(!job.join("results.csv").exists(), "--slurm runs nothing here");
    // Submitting into a folder that has its scripts already (a job may be queued or running):
    // refused before sbatch is asked, so that no second array writes the same shards' folders.
    let (code, _, err) = sweep(&job, &["--slurm", "2", "--sbatch=--time=00:10:00", "--submit"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("already holds this sweep's job scripts, perhaps submitted"), "{err}");
    // Each array task as Slurm would start it, then the merge.
    for task in 1..=2 {
        run_script(&job.join("sweep.sbatch"), Some(task));
    }
    run_script(&job.join("merge.sbatch"), None);
    assert_eq!(rows(&job), rows(&whole), "the job's rows against the sweep in one process");
    // The same job again: the scripts are the same, but the folder now holds results.
    let (code, _, err) = sweep(&job, &["--slurm", "2"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("already holds results"), "{err}");
    let spaced = base.join("a b");
    for (extra, said) in [
        (vec!["--slurm", "0"], "expected between 1 and 10000 shards"),
        (vec!["--slurm", "6"], "the sweep has 5 points, fewer than the shards"),
        (vec!["--slurm", "2", "--cpus-per-task", "0"], "--cpus-per-task 0: expected between 1 and 1024"),
        (vec!["--slurm", "2", "--sbatch", "partition=short"], "expected one long sbatch option"),
        (vec!["--slurm", "2", "--sbatch=--comment=a\nb"], "expected one long sbatch option"),
    ] {
        let (code, _, err) = sweep(&base.join("refused"), &extra);
        assert_eq!(code, Some(2), "{extra:?}: {err}");
        assert!(err.contains(said), "{extra:?}: {err}");
    }
    let (code, _, err) = sweep(&spaced, &["--slurm", "2"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("may not hold blanks"), "{err}");
    let (code, _, err) = sweep(&base.join("refused"), &["--slurm", "2", "--shard", "1/2"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("cannot be used with"), "{err}");
    let _ = std::fs::remove_dir_all(&base);
}

/// On a real Slurm cluster: `.ci/run` starts a one-node cluster on localhost
/// (`tests/slurm/cluster.sh`) and exports `SLURM_CONF`; this submits a 4-shard sweep with
/// `--submit`, waits for the merge job, and checks the merged rows against the sweep in one
/// process.
#[test]
#[ignore = "needs a Slurm cluster: .ci/run starts one (tests/slurm/cluster.sh)"]
fn slurm_cluster_runs_a_sharded_sweep() {
    assert!(std::env::var_os("SLURM_CONF").is_some(), "SLURM_CONF names the cluster's slurm.conf");
    let base = out_dir("cluster");
    let whole = base.join("whole");
    let (code, _, err) = sweep(&whole, &[]);
    assert_eq!(code, Some(0), "{err}");
    let job = base.join("job");
    let (code, out, err) = sweep(&job, &["--slurm", "4", "--submit"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("submitted job array") && out.contains("(5 points in 4 shards)"), "{out}");
    let started = std::time::Instant::now();
    // The merge writes the record last, after the rows.
    while !job.join("sweep.ron").exists() {
        assert!(
            started.elapsed().as_secs() < 300,
            "the merge did not finish in 300 s; the jobs' output is in {}",
            job.join("slurm").display()
        );
        std::thread::sleep(std::time::Duration::from_millis(500));
    }
    let shards = std::fs::read_dir(job.join("shards")).expect("the shards' folders").count();
    assert_eq!(shards, 4, "one folder per array task");
    assert_eq!(rows(&job), rows(&whole), "the cluster's rows against the sweep in one process");
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn per_point_time_series_are_what_run_writes_and_merge_with_their_shards() {
    // `--csv` writes each point's CSV files (those of `nekton run --csv`) into DIR/points/<point>:
    // byte for byte what a run of that point writes; a merge takes its shards' time series along.
    let base = out_dir("series");
    let whole = base.join("whole");
    let (code, _, err) = sweep(&whole, &["--csv", "--record-hz", "100"]);
    assert_eq!(code, Some(0), "{err}");
    let alone = base.join("alone").to_string_lossy().into_owned();
    let run = ["run", &swimmer(), "--set", "duration=1.0", "--set", "robots[swimmer].gait.frequency=2"];
    let (code, _, err) = nekton(&[&run[..], &["--csv", &alone, "--record-hz", "100", "--quiet"]].concat());
    assert_eq!(code, Some(0), "{err}");
    for file in ["swimmer.csv", "swimmer_joints.csv", "swimmer_cycles.csv"] {
        let point = std::fs::read(whole.join("points/2").join(file)).expect("point 2's series");
        assert_eq!(point, std::fs::read(Path::new(&alone).join(file)).expect("the run's"), "{file}");
    }
    // 1 s at 100 Hz: 101 samples and the header.
    let rows = std::fs::read_to_string(whole.join("points/0/swimmer.csv")).expect("point 0").lines().count();
    assert_eq!(rows, 102);
    let shard = |i: usize| base.join(format!("shard{i}"));
    for i in 1..=2 {
        let (code, _, err) = sweep(&shard(i), &["--csv", "--record-hz", "100", "--shard", &format!("{i}/2")]);
        assert_eq!(code, Some(0), "{err}");
    }
    let merged = base.join("merged");
    let (s1, s2, m) = (
        shard(1).to_string_lossy().into_owned(),
        shard(2).to_string_lossy().into_owned(),
        merged.to_string_lossy().into_owned(),
    );
    let (code, _, err) = nekton(&["sweep", "merge", &s1, &s2, "--out", &m]);
    assert_eq!(code, Some(0), "{err}");
    for point in 0..5 {
        let file = format!("points/{point}/swimmer.csv");
        assert_eq!(std::fs::read(merged.join(&file)).ok(), std::fs::read(whole.join(&file)).ok(), "{file}");
    }
    // Guards: a rate faster than the step, the recording flags without --csv.
    for (extra, said) in [
        (vec!["--csv", "--record-hz", "5000"], "--record-hz 5000"),
        (vec!["--forces"], "--csv"),
        (vec!["--record-hz", "10"], "--csv"),
    ] {
        let (code, _, err) = sweep(&base.join("refused"), &extra);
        assert_eq!(code, Some(2), "{extra:?}: {err}");
        assert!(err.contains(said), "{extra:?}: {err}");
    }
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
#[ignore = "needs a Slurm cluster: .ci/run starts a one-node cluster (tests/slurm/cluster.sh) and runs it"]
fn slurm_cluster_runs_calibration_restarts() {
    // `nekton calibrate --slurm 2 --submit`: two restarts as a job array, then the merge, which
    // keeps the best; restart 1 is the same fit as the calibration run here from seed 1.
    assert!(std::env::var_os("SLURM_CONF").is_some(), "SLURM_CONF names the cluster's slurm.conf");
    let base = out_dir("cluster-calibration");
    let scene = root().join("scenes/capsule_drop.ron").to_string_lossy().into_owned();
    let target = base.join("target");
    let (code, _, err) = nekton(&["run", &scene, "--csv", &target.to_string_lossy(), "--quiet"]);
    assert_eq!(code, Some(0), "{err}");
    let target = target.join("drop.csv").to_string_lossy().into_owned();
    let calibrate = |out: &Path, extra: &[&str]| {
        let out = out.to_string_lossy().into_owned();
        let mut args = vec!["calibrate", &scene, "--target", &target];
        args.extend(["--fit", "robots[drop].params.links[0].buoyancy_offset[2]=0.001:0.01", "--budget", "30"]);
        args.extend(["--out", &out, "--quiet"]);
        args.extend(extra);
        nekton(&args)
    };
    let here = base.join("here");
    let (code, _, err) = calibrate(&here, &[]);
    assert_eq!(code, Some(0), "{err}");
    let job = base.join("job");
    let (code, out, err) = calibrate(&job, &["--slurm", "2", "--submit"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("submitted job array") && out.contains("(2 restarts)"), "{out}");
    let started = std::time::Instant::now();
    while !job.join("restarts.csv").exists() {
        assert!(
            started.elapsed().as_secs() < 300,
            "the merge did not finish in 300 s; the jobs' output is in {}",
            job.join("slurm").display()
        );
        std::thread::sleep(std::time::Duration::from_millis(500));
    }
    let list = std::fs::read_to_string(job.join("restarts.csv")).expect("the list");
    assert_eq!(list.lines().count(), 3, "a header and two restarts:\n{list}");
    let fitted = |d: &Path| std::fs::read_to_string(d.join("fitted.ron")).expect("fitted.ron");
    assert_eq!(fitted(&job.join("shards/1")), fitted(&here), "restart 1 on the cluster is the fit from seed 1 here");
    let _ = std::fs::remove_dir_all(&base);
}
