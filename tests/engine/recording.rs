//! Issue 4: a run recorded for the Rerun viewer, read back with rerun's own decoder.

use nekton::rerun::read_recording;
use std::process::Command;

#[test]
fn a_mixed_pool_recording_reads_back_with_the_engines_exact_poses() {
    let dir = std::env::temp_dir().join(format!("nekton-rrd-{}", std::process::id()));
    let rrd = dir.join("mixed.rrd");
    let csv = dir.join("csv");
    let out = Command::new(env!("CARGO_BIN_EXE_nekton"))
        .args(["run", "scenes/mixed_pool.ron", "--duration", "0.5", "--record-hz", "50", "--quiet", "--rrd"])
        .arg(&rrd)
        .arg("--csv")
        .arg(&csv)
        .current_dir(crate::support::root())
        .output()
        .expect("the binary runs");
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let recording = read_recording(&rrd).expect("rerun's decoder reads the file");

    for name in ["world/pool/floor", "world/pool/wall_1", "world/pool/wall_4", "world/pool/lid"] {
        let pool = &recording.entities[name];
        assert!(pool.static_components.contains("Boxes3D:half_sizes"), "{name}: {pool:?}");
    }
    let shape = &recording.entities["world/anguilliform/head/shape"];
    assert!(shape.static_components.contains("Capsules3D:radii"), "the head is a capsule: {shape:?}");

    // dt = 1 ms, 50 Hz: every 20th step from step 0 to step 500, 26 samples.
    let head = &recording.entities["world/anguilliform/head"];
    assert_eq!(head.timelines.iter().map(String::as_str).collect::<Vec<_>>(), ["sim_time", "step"]);
    assert_eq!(head.samples.len(), 26, "pose samples");
    assert_eq!(head.samples.iter().map(|s| s.step).collect::<Vec<_>>(), (0..=500).step_by(20).collect::<Vec<i64>>());
    let at = head.samples.iter().find(|s| s.step == 300).expect("step 300 was sampled");
    assert_eq!(at.time_ns, 300_000_000, "sim_time at step 300 is 0.3 s");

    // The CSV row of the same step: step,time,x,y,z,qw,qx,qy,qz,...
    let text = std::fs::read_to_string(csv.join("anguilliform.csv")).expect("csv written");
    let row: Vec<f32> = text
        .lines()
        .find(|l| l.starts_with("300,"))
        .expect("the CSV sampled step 300 too")
        .split(',')
        .map(|v| v.parse().expect("number"))
        .collect();
    assert_eq!(at.translation, Some([row[2], row[3], row[4]]), "position: the same f32 in both recorders");
    assert_eq!(at.quaternion, Some([row[6], row[7], row[8], row[5]]), "orientation (x, y, z, w)");

    for (path, component) in [
        ("world/anguilliform/l4/force/drag", "Arrows3D:vectors"),
        ("world/carangiform/l2/force/reactive", "Arrows3D:vectors"),
        ("world/rower/fin_left/force/fin", "Arrows3D:vectors"),
        ("world/seamour/trail", "LineStrips3D:strips"),
        ("plots/anguilliform/joints/j1/angle", "Scalars:scalars"),
        ("plots/anguilliform/joints/j1/target", "Scalars:scalars"),
        ("plots/anguilliform/joints/j1/torque", "Scalars:scalars"),
        ("plots/anguilliform/speed", "Scalars:scalars"),
        ("plots/anguilliform/power", "Scalars:scalars"),
        ("events", "TextLog:text"),
    ] {
        let entity = recording.entities.get(path).unwrap_or_else(|| panic!("{path} was logged"));
        assert!(entity.components.contains(component), "{path}: {:?}", entity.components);
    }
    let speed = &recording.entities["plots/anguilliform/speed"];
    assert_eq!(speed.samples.len(), 26, "scalars sample the same steps");
    let _ = std::fs::remove_dir_all(&dir);
}

fn nekton(args: &[&str], path_var: Option<&str>) -> (Option<i32>, String) {
    let mut command = Command::new(env!("CARGO_BIN_EXE_nekton"));
    command.args(args).current_dir(crate::support::root());
    if let Some(path) = path_var {
        command.env("PATH", path);
    }
    let out = command.output().expect("the binary runs");
    (out.status.code(), String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn spawning_without_a_viewer_on_path_says_how_to_get_one() {
    let (code, stderr) = nekton(&["run", "--spawn", "--duration", "0.01"], Some("/nonexistent"));
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("no `rerun` binary on PATH") && stderr.contains("rerun-sdk==0.36.3"), "{stderr}");
}

#[test]
fn a_recording_that_cannot_be_created_or_a_bad_viewer_url_is_named() {
    let (code, stderr) = nekton(&["run", "--rrd", "/nonexistent/dir/run.rrd", "--duration", "0.01"], None);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("cannot create the recording /nonexistent/dir/run.rrd"), "{stderr}");
    let (code, stderr) = nekton(&["run", "--connect", "http://localhost:9876", "--duration", "0.01"], None);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("cannot connect to http://localhost:9876"), "{stderr}");
}
