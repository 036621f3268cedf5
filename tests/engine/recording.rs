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
    let fin = &recording.entities["world/rower/fin_left/fin"];
    assert!(fin.static_components.contains("LineStrips3D:strips"), "the fin's strips are outlined: {fin:?}");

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
        // The rower's fins row broadside (drag only); SEAMOUR's flippers also lift.
        ("world/rower/fin_left/force/fin_drag", "Arrows3D:vectors"),
        ("world/seamour/fore_left/force/lift", "Arrows3D:vectors"),
        ("world/seamour/trail/0", "LineStrips3D:strips"),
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
    // What made the recording, and what the run printed, at its last step.
    let scene = &recording.entities["scene"];
    assert!(scene.static_components.contains("TextDocument:text"), "the scene file is kept: {scene:?}");
    let summary = recording.entities["summary"].samples.last().expect("the summary is logged").clone();
    assert_eq!(summary.step, 500, "at the last step");
    let table = summary.text.expect("text");
    assert!(table.contains("simulated 0.500 s") && table.contains("seamour "), "{table}");
    let fin_arrow = &recording.entities["world/rower/fin_left/force/fin_drag"];
    assert!(fin_arrow.static_components.contains("Arrows3D:colors"), "arrows are coloured by model: {fin_arrow:?}");

    // The layout: the pool in 3D without weight and buoyancy, a tab per robot, series by unit,
    // the time axis in simulated seconds.
    let layout = |component: &str| recording.blueprint.get(component).cloned().unwrap_or_default();
    assert_eq!(layout("TimePanelBlueprint:timeline"), ["sim_time"]);
    let tabs = layout("ContainerBlueprint:display_name");
    for robot in ["fish000", "fish001", "rower", "anguilliform", "carangiform", "combined", "seamour"] {
        assert!(tabs.iter().any(|t| t == robot), "a tab for {robot}: {tabs:?}");
    }
    let views = layout("ViewBlueprint:display_name");
    for view in
        ["pool", "events", "summary", "scene", "speed (m/s)", "joint angle and target (rad)", "joint torque (N m)"]
    {
        assert!(views.iter().any(|v| v == view), "a view {view}: {views:?}");
    }
    // A 3D view per robot whose camera follows it (its follow frame: the root's position).
    for robot in ["fish000", "rower", "seamour"] {
        assert!(views.iter().any(|v| *v == format!("follow {robot}")), "a view following {robot}: {views:?}");
        let follow = &recording.entities[&format!("world/follow/{robot}")];
        assert!(follow.components.contains("Transform3D:translation"), "{robot}'s follow frame: {follow:?}");
    }
    // St and A/L only for the five robots that beat their tails (not the rower, not the sea lion),
    // each panel saying when its first value comes.
    let tail_panels: Vec<&String> = views.iter().filter(|v| v.starts_with("St and A/L")).collect();
    assert_eq!(tail_panels.len(), 5, "{tail_panels:?}");
    assert!(views.iter().any(|v| v == "St and A/L (cycles after 20 s)"), "fish000 settles 20 s: {views:?}");
    let queries = layout("ViewContents:query");
    for query in [
        "+ /world/**",
        "- /world/anguilliform/head/force/weight",
        "- /world/anguilliform/head/force/buoyancy",
        "+ /world/fish000/**",
        "- /world/fish000/trail/**",
        "+ $origin/joints/j1/angle",
        "+ $origin/joints/j1/target",
    ] {
        assert!(queries.iter().any(|q| q == query), "query {query}: {queries:?}");
    }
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
fn spawning_without_a_display_says_what_to_do_instead() {
    // A `rerun` on PATH (it never runs), no display named.
    let bin = std::env::temp_dir().join(format!("nekton-no-display-{}", std::process::id()));
    std::fs::create_dir_all(&bin).expect("temp folder");
    let stand_in = bin.join("rerun");
    write_script(&stand_in, "#!/bin/sh\nexit 1\n");
    let out = Command::new(env!("CARGO_BIN_EXE_nekton"))
        .args(["run", "--spawn", "--duration", "0.01"])
        .env("PATH", &bin)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET")
        .current_dir(crate::support::root())
        .output()
        .expect("the binary runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("no display") && stderr.contains("rerun --serve-web FILE"), "{stderr}");
    let _ = std::fs::remove_dir_all(&bin);
}

#[test]
fn a_recording_that_cannot_be_created_or_a_bad_viewer_url_is_named() {
    // A folder that cannot exist: its parent is a file.
    let (code, stderr) = nekton(&["run", "--rrd", "Cargo.toml/run.rrd", "--duration", "0.01"], None);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("cannot create the folder of the recording Cargo.toml/run.rrd"), "{stderr}");
    let (code, stderr) = nekton(&["run", "--connect", "http://localhost:9876", "--duration", "0.01"], None);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("cannot connect to http://localhost:9876"), "{stderr}");
    // A viewer URL where nothing listens fails at once instead of waiting for it.
    let port = std::net::TcpListener::bind("127.0.0.1:0").expect("a free port").local_addr().expect("addr").port();
    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
    let (code, stderr) = nekton(&["run", "--connect", &url, "--duration", "0.01"], None);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains(&format!("nothing answers at 127.0.0.1:{port}")), "{stderr}");
}

#[test]
fn the_combined_robots_switch_and_fin_deployment_are_logged_as_events() {
    let dir = std::env::temp_dir().join(format!("nekton-rrd-events-{}", std::process::id()));
    let rrd = dir.join("combined.rrd");
    let out = Command::new(env!("CARGO_BIN_EXE_nekton"))
        .args(["run", "scenes/p003_combined.ron", "--duration", "32.5", "--record-hz", "10", "--quiet", "--rrd"])
        .arg(&rrd)
        .current_dir(crate::support::root())
        .output()
        .expect("the binary runs");
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let recording = read_recording(&rrd).expect("rerun's decoder reads the file");
    let events: Vec<(i64, String)> =
        recording.entities["events"].samples.iter().filter_map(|s| Some((s.step, s.text.clone()?))).collect();
    // The scene: the switch starts at 30 s and blends over 2 s; dt = 1 ms, samples every 100 steps.
    let at = |needle: &str| events.iter().find(|(_, t)| t.contains(needle)).map(|(step, _)| *step);
    assert_eq!(at("gait switch starts"), Some(30_000), "{events:?}");
    assert_eq!(at("deploying l4 over 2 s"), Some(30_000), "{events:?}");
    assert_eq!(at("gait switch complete"), Some(32_000), "{events:?}");
    // 326 samples (steps 0, 100, ..., 32500); the trail's segments hold 100 samples and share
    // their end points: segment 0 is sent at samples 0..=100, then 100 samples per segment.
    let trail: Vec<(&str, usize)> = recording
        .entities
        .iter()
        .filter(|(k, _)| k.starts_with("world/combined/trail/"))
        .map(|(k, e)| (k.as_str(), e.samples.len()))
        .collect();
    assert_eq!(
        trail,
        [
            ("world/combined/trail/0", 101),
            ("world/combined/trail/1", 100),
            ("world/combined/trail/2", 100),
            ("world/combined/trail/3", 25)
        ],
        "trail segments"
    );
    for k in 0..4 {
        let segment = &recording.entities[&format!("world/combined/trail/{k}")];
        assert!(segment.static_components.contains("LineStrips3D:colors"), "segment {k} in the robot's colour");
    }
    let cycles: Vec<&String> = recording.entities.keys().filter(|k| k.contains("/cycle/")).collect();
    assert_eq!(cycles.len(), 3, "mean_speed, surge and positive_work per cycle: {cycles:?}");
    assert!(recording.entities.keys().any(|k| k.ends_with("/metrics/U")), "the whole-cycle speed is plotted");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--connect` against a real Rerun server: `rerun --serve-grpc --save FILE` (the binary of the
/// pinned rerun-sdk, headless) receives the stream and saves it; the saved file is read back.
/// Needs `rerun` 0.36.3 on PATH: .ci/run installs it and runs
/// `cargo test --test engine rerun_viewer -- --ignored`.
#[test]
#[ignore = "needs the rerun binary 0.36.3 on PATH (pip install -r tests/crosscheck/requirements.txt)"]
fn rerun_viewer_connect() {
    use std::os::unix::process::CommandExt;
    let dir = std::env::temp_dir().join(format!("nekton-rrd-connect-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp folder");
    let saved = dir.join("received.rrd");
    let port = std::net::TcpListener::bind("127.0.0.1:0").expect("a free port").local_addr().expect("addr").port();
    // In its own process group: `rerun` may be a launcher (pip's) that starts the real binary as
    // its child, and both must go at the end.
    let mut server = Command::new("rerun")
        .args(["--serve-grpc", "--port", &port.to_string(), "--save"])
        .arg(&saved)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .process_group(0)
        .spawn()
        .expect("the rerun binary starts");
    let listening = (0..100).any(|_| {
        std::thread::sleep(std::time::Duration::from_millis(100));
        std::net::TcpStream::connect(("127.0.0.1", port)).is_ok()
    });
    assert!(listening, "the rerun server listens on port {port}");
    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
    let out = Command::new(env!("CARGO_BIN_EXE_nekton"))
        .args(["run", "scenes/swimmer.ron", "--duration", "0.5", "--quiet", "--connect", &url])
        .current_dir(crate::support::root())
        .output()
        .expect("the binary runs");
    // The server writes what it received as it arrives; give it a moment after the run's flush.
    let samples = head_samples_arriving(&saved, 16);
    kill_process_group(server.id());
    let _ = server.wait();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    // Default viewing rate 30 Hz at dt = 1 ms: every 33rd step, steps 0 to 495.
    assert_eq!(samples, 16, "the server received every pose sample");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--spawn` through the SDK's own spawning: a stand-in `rerun` first on PATH (a script that
/// starts the real binary of the pinned rerun-sdk as a headless server on the port the SDK asks
/// for, saving what it receives) plays the viewer; the saved file is read back. Needs `rerun`
/// 0.36.3 on PATH and port 9876 free: .ci/run runs it with `cargo test --test engine rerun_viewer
/// -- --ignored`.
#[test]
#[ignore = "needs the rerun binary 0.36.3 on PATH (pip install -r tests/crosscheck/requirements.txt)"]
fn rerun_viewer_spawn() {
    // The SDK spawns on port 9876, and streams to whatever already listens there instead.
    let free = std::net::TcpListener::bind("127.0.0.1:9876").is_ok();
    assert!(free, "port 9876 is in use (a running Rerun viewer?): this test needs it free");
    let dir = std::env::temp_dir().join(format!("nekton-rrd-spawn-{}", std::process::id()));
    let bin = dir.join("bin");
    std::fs::create_dir_all(&bin).expect("temp folder");
    let (saved, pid_file) = (dir.join("spawned.rrd"), dir.join("viewer.pid"));
    let path = std::env::var_os("PATH").expect("PATH is set");
    let real = std::env::split_paths(&path).map(|d| d.join("rerun")).find(|p| p.is_file()).expect("rerun on PATH");
    let script = format!(
        "#!/bin/sh\nfor arg in \"$@\"; do\n  case \"$arg\" in\n    --version) exec '{real}' --version ;;\n    \
         --port=*) port=\"${{arg#--port=}}\" ;;\n  esac\ndone\necho $$ > '{pid}'\n\
         exec '{real}' --serve-grpc --port \"$port\" --save '{saved}' > /dev/null 2>&1\n",
        real = real.display(),
        pid = pid_file.display(),
        saved = saved.display()
    );
    let stand_in = bin.join("rerun");
    write_script(&stand_in, &script);
    let mut paths = vec![bin.clone()];
    paths.extend(std::env::split_paths(&path));
    let out = Command::new(env!("CARGO_BIN_EXE_nekton"))
        .args(["run", "scenes/swimmer.ron", "--duration", "0.5", "--quiet", "--spawn"])
        .env("PATH", std::env::join_paths(paths).expect("PATH"))
        // The stand-in needs no display, but nekton asks for one before spawning a viewer.
        .env("DISPLAY", ":0")
        .current_dir(crate::support::root())
        .output()
        .expect("the binary runs");
    let samples = head_samples_arriving(&saved, 16);
    // The SDK starts the viewer as a session leader: its process group holds every process of it.
    let spawned = std::fs::read_to_string(&pid_file);
    if let Ok(pid) = spawned.as_deref().map(str::trim).map(str::parse::<u32>) {
        kill_process_group(pid.expect("a pid"));
    }
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(spawned.is_ok(), "nekton started the `rerun` on PATH");
    // Default viewing rate 30 Hz at dt = 1 ms: every 33rd step, steps 0 to 495.
    assert_eq!(samples, 16, "the spawned viewer received every pose sample");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Ends every process of the group `pid` leads.
fn kill_process_group(pid: u32) {
    let _ = Command::new("kill").args(["-TERM", "--", &format!("-{pid}")]).status();
}

/// Ctrl-C ends a run between steps: the summary of what ran, exit 130, and both recordings
/// flushed up to the last step (its state sampled even off the recording grid).
#[test]
fn an_interrupted_run_keeps_its_recordings() {
    let dir = std::env::temp_dir().join(format!("nekton-rrd-interrupt-{}", std::process::id()));
    let (rrd, csv) = (dir.join("run.rrd"), dir.join("csv"));
    let child = Command::new(env!("CARGO_BIN_EXE_nekton"))
        .args(["run", "scenes/mixed_pool.ron", "--duration", "120", "--record-hz", "50", "--quiet", "--rrd"])
        .arg(&rrd)
        .arg("--csv")
        .arg(&csv)
        .current_dir(crate::support::root())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the binary runs");
    std::thread::sleep(std::time::Duration::from_secs(2));
    let signalled = Command::new("kill").args(["-INT", &child.id().to_string()]).status().expect("kill runs");
    assert!(signalled.success());
    let out = child.wait_with_output().expect("the run ends");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{stderr}");
    assert!(String::from_utf8_lossy(&out.stdout).contains("anguilliform"), "the summary is printed");

    let text = std::fs::read_to_string(csv.join("anguilliform.csv")).expect("csv written");
    let last_row = text.lines().last().expect("rows");
    let last_step: i64 = last_row.split(',').next().expect("step").parse().expect("a step");
    assert!(last_step > 0 && last_step < 120_000, "stopped early, at step {last_step}");
    // dt = 1 ms: the message's time is the last step's.
    let message = format!("interrupted at t = {:.3} s", last_step as f64 * 0.001);
    assert!(stderr.contains(&message) && stderr.contains("are kept"), "{message}: {stderr}");
    let recording = read_recording(&rrd).expect("the recording is complete and readable");
    let head = &recording.entities["world/anguilliform/head"];
    assert_eq!(head.samples.last().map(|s| s.step), Some(last_step), "both recorders end at the same step");
    assert_eq!(head.samples.len(), text.lines().count() - 1, "the same samples as the CSV rows");
    assert!(csv.join("anguilliform_cycles.csv").is_file(), "the cycles table is written");
    let events = &recording.entities["events"].samples;
    let last = events.last().expect("events");
    assert_eq!(last.step, last_step, "{events:?}");
    assert!(last.text.as_deref().is_some_and(|t| t.starts_with("run interrupted at t = ")), "{events:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// An executable shell script at `path`.
fn write_script(path: &std::path::Path, text: &str) {
    use std::os::unix::fs::PermissionsExt;
    std::fs::write(path, text).expect("script written");
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o755)).expect("executable");
}

/// The swimmer's head samples in a file a Rerun server writes as data arrives: polled for up to
/// 10 s until there are `want` of them.
fn head_samples_arriving(saved: &std::path::Path, want: usize) -> usize {
    let mut samples = 0;
    for _ in 0..50 {
        std::thread::sleep(std::time::Duration::from_millis(200));
        if let Ok(recording) = read_recording(saved) {
            samples = recording.entities.get("world/swimmer/head").map_or(0, |e| e.samples.len());
            if samples == want {
                break;
            }
        }
    }
    samples
}

#[test]
fn following_a_robot_the_scene_has_not_got_is_refused_and_leaves_no_recording() {
    let dir = std::env::temp_dir().join(format!("nekton-rrd-follow-{}", std::process::id()));
    let rrd = dir.join("pool.rrd");
    let run = |follow: &str| {
        Command::new(env!("CARGO_BIN_EXE_nekton"))
            .args(["run", "scenes/mixed_pool.ron", "--duration", "0.02", "--quiet", "--follow", follow, "--rrd"])
            .arg(&rrd)
            .current_dir(crate::support::root())
            .output()
            .expect("the binary runs")
    };
    let out = run("fish");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--follow fish: the scene has no robot of that name; its robots are fish000, fish001, rower"),
        "{err}"
    );
    assert!(!rrd.exists(), "a refused run leaves no recording");
    let out = run("seamour");
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let recording = read_recording(&rrd).expect("the recording reads back");
    let views = recording.blueprint.get("ViewBlueprint:display_name").cloned().unwrap_or_default();
    assert!(views.iter().any(|v| v == "follow seamour") && views.iter().any(|v| v == "pool"), "{views:?}");
    let _ = std::fs::remove_dir_all(&dir);
}
