//! Issue 14, counts and the step: every count the engine loops over is bounded by a named limit,
//! the time step is one rapier's f32 and the robots' time scales allow, and a run is at least one
//! step and at most `rules::MAX_STEPS`; refused at the field (line:col read off `bad_input::BASE`
//! by hand), exit 2, before anything is built. Each of these used to hang, abort or run nothing.

use crate::bad_input::{BASE, broken, error_of, nekton};
use crate::support::{edited, root};
use nekton::core::{Engine, EngineError, EngineSettings};

#[test]
fn a_time_step_rapier_cannot_hold_or_the_forces_cannot_follow_is_refused() {
    // 1e-50 became 0 in rapier's f32 and the run never advanced; 0.2 s is beyond MAX_DT.
    for (dt, shown) in [("1e-50", "got 1e-50"), ("0.2", "got 0.2"), ("0.0000005", "got 5e-7")] {
        let (line, col, field, message) = error_of(&broken("dt: 0.001", &format!("dt: {dt}")));
        assert_eq!((line, col, field.as_str()), (3, 5, "dt"), "{dt}");
        assert!(message.contains("expected a number from 1e-6 to 0.1 s") && message.contains(shown), "{message}");
    }
}

#[test]
fn a_run_shorter_than_a_step_or_longer_than_the_step_limit_is_refused() {
    // dt 0.05 s for 0.01 s: zero steps (it used to run nothing and exit 0).
    let text = broken("dt: 0.001", "dt: 0.05").replacen("duration: 1.0", "duration: 0.01", 1);
    let (line, col, field, message) = error_of(&text);
    assert_eq!((line, col, field.as_str()), (4, 5, "duration"));
    assert!(message.contains("at least one step (dt = 0.05 s), got 0.01 s"), "{message}");
    // 1e4 s at 1e-6 s: 1e10 steps.
    let text = broken("dt: 0.001", "dt: 0.000001").replacen("duration: 1.0", "duration: 10000.0", 1);
    let (line, _, field, message) = error_of(&text);
    assert_eq!((line, field.as_str()), (4, "duration"));
    assert!(message.contains("expected at most 1e9 steps") && message.contains("= 1e10 steps"), "{message}");
    // The same limit on --duration, before anything runs.
    let scene = root().join("scenes/a4_lamb_factors.ron");
    let (code, _, err) = nekton(&["run", &scene.to_string_lossy(), "--duration", "1e7", "--quiet"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--duration 10000000: expected at most 1e9 steps"), "{err}");
}

#[test]
fn solver_iterations_are_bounded_and_zero_is_not_silently_one() {
    // 1e9 iterations made one step that never ended (Ctrl-C is read between steps); 0 became 1.
    for (iterations, shown) in [("1000000000", "got 1000000000"), ("0", "got 0")] {
        let text = broken("dt: 0.001,", &format!("dt: 0.001,\n    solver: (iterations: {iterations}),"));
        let (line, _, field, message) = error_of(&text);
        assert_eq!((line, field.as_str()), (4, "solver.iterations"), "{iterations}");
        assert!(message.contains("expected 1 to 100 solver iterations") && message.contains(shown), "{message}");
    }
    // Through the library, too.
    let settings = EngineSettings { solver_iterations: 1_000_000_000, ..EngineSettings::default() };
    match Engine::new(settings) {
        Err(EngineError::Setting { what: "solver iterations", .. }) => {}
        other => panic!("expected the setting refused, got {:?}", other.map(|_| "an engine")),
    }
    let settings = EngineSettings { dt: 1e-50, ..EngineSettings::default() };
    assert!(matches!(Engine::new(settings), Err(EngineError::Setting { what: "dt", .. })));
}

#[test]
fn a_fin_with_more_strips_than_the_limit_is_refused_before_it_is_built() {
    // 1e11 strips looped, then asked for terabytes; the chain's fin and the labriform plugin's.
    let fin = "mass: 0.01, fin: (planform: Rectangle(span: 0.05, chord: 0.05), span_axis: (0.0, 1.0, 0.0), \
               normal: (0.0, 0.0, 1.0), law: FlatPlate(cn_max: 2.0), strips: 100000000000)),";
    let text = broken("mass: 0.01),", fin);
    let (line, _, field, message) = error_of(&text);
    assert_eq!(line, 13, "the tail link");
    assert_eq!(field, "robots[fish].params.links[2].fin.strips");
    assert!(message.contains("expected 1 to 1000 strips, got 100000000000"), "{message}");

    let rower = edited("scenes/p002_labriform_rower.ron", "strips: 10", "strips: 1000000000");
    let (_, _, field, message) = error_of(&rower);
    assert_eq!(field, "robots[rower].params.fin.strips");
    assert!(message.contains("expected 1 to 1000 strips, got 1000000000"), "{message}");

    // A polygon outline of more points than the limit.
    let points: Vec<String> = (0..1001).map(|i| format!("({}, {})", i as f64 * 1e-4, (i % 2) as f64 * 0.01)).collect();
    let fin = format!(
        "mass: 0.01, fin: (planform: Polygon(points: [{}]), span_axis: (0.0, 1.0, 0.0), normal: (0.0, 0.0, 1.0), \
         law: FlatPlate(cn_max: 2.0))),",
        points.join(", ")
    );
    let (_, _, field, message) = error_of(&broken("mass: 0.01),", &fin));
    assert_eq!(field, "robots[fish].params.links[2].fin.planform");
    assert!(message.contains("expected 3 to 1000 polygon points, got 1001"), "{message}");
}

#[test]
fn tiny_and_huge_numbers_are_shown_in_exponent_form() {
    // A semi-axis of 1e-170 (which hung the added-mass quadrature) is refused as below f32's
    // range, and the message shows it as 1e-170, not as 170 zeros.
    let text = broken("Sphere(radius: 0.05)", "Sphere(radius: 1e-170)");
    let (_, _, _, message) = error_of(&text);
    assert!(message.ends_with("got 1e-170"), "{message}");
    let (_, _, _, message) = error_of(&broken("mass: 0.5", "mass: -1e300"));
    assert!(message.ends_with("got -1e300"), "{message}");
    assert!(BASE.contains("mass: 0.5"));
}

#[test]
fn a_gait_or_metric_period_of_fewer_than_ten_steps_is_refused() {
    let fish = "scenes/p000_three_link_fish.ron";
    // 200 Hz at dt 1 ms: 5 steps a period.
    let text = edited(fish, "frequency: 1.0, fitting", "frequency: 200.0, fitting");
    let (_, _, field, message) = error_of(&text);
    assert_eq!(field, "robots[fish000].gait");
    assert!(message.contains("expected a period of at least 10 steps (dt = 0.001 s), got 0.005 s"), "{message}");
    // The switch's first gait counts too (p003_combined switches from 1 Hz to 1 Hz).
    let (_, _, field, message) = error_of(&edited(
        "scenes/p003_combined.ron",
        "from: PhaseLag(amplitude_deg: 60.0, frequency: 1.0,",
        "from: PhaseLag(amplitude_deg: 60.0, frequency: 500.0,",
    ));
    assert_eq!(field, "robots[combined].gait");
    assert!(message.contains("got 0.002 s"), "{message}");
    // A metric cycle of 5 ms.
    let text = edited(fish, "metrics: (settling: 20.0)", "metrics: (settling: 20.0, period: 0.005)");
    let (_, _, field, message) = error_of(&text);
    assert_eq!(field, "robots[fish000].metrics.period");
    assert!(message.contains("got 0.005 s"), "{message}");
}

#[test]
fn a_recording_faster_than_the_step_or_larger_than_the_sample_limit_is_refused() {
    // 5 kHz at dt 1 ms used to be every step, silently.
    let (line, col, field, message) = error_of(&broken("duration: 1.0,", "duration: 1.0,\n    record_hz: 5000.0,"));
    assert_eq!((line, col, field.as_str()), (5, 5, "record_hz"));
    assert!(message.contains("expected at most one sample a step (1000 Hz at dt = 0.001 s), got 5000 Hz"), "{message}");
    let scene = root().join("scenes/a4_lamb_factors.ron");
    let scene = scene.to_string_lossy();
    let (code, _, err) = nekton(&["run", &scene, "--record-hz", "5000", "--quiet"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--record-hz 5000: expected at most one sample a step"), "{err}");
    // 1e5 s at 1 ms, every step into a CSV: 1e8 + 1 samples (it would be some 20 GB a robot).
    let out = std::env::temp_dir().join(format!("nekton-samples-{}", std::process::id()));
    let (code, _, err) = nekton(&["run", &scene, "--duration", "100000", "--csv", &out.to_string_lossy(), "--quiet"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("expected at most 100000000 recorded samples, got 100000001"), "{err}");
    assert!(!out.exists(), "nothing written");
}

/// A chain of `n` capsule links with lateral added mass and servos, waving: the cost the link
/// limits bound (every link's added mass implicit, a dense solve in the robot's joints).
fn long_chain(n: usize) -> String {
    let links: Vec<String> = (1..=n)
        .map(|i| {
            format!(
                "(name: \"l{i}\", shape: Capsule(radius: 0.01, length: 0.05), mass: 0.03, \
                 added_mass: Lateral(depth: (0.02, 0.02)))"
            )
        })
        .collect();
    let joints: Vec<String> = (1..n)
        .map(|i| {
            format!(
                "(name: \"j{i}\", parent: \"l{i}\", child: \"l{}\", kind: Revolute(axis: (0.0, 0.0, 1.0)), \
                 parent_anchor: (-0.025, 0.0, 0.0), child_anchor: (0.025, 0.0, 0.0), \
                 servo: (stiffness: 1.0, damping: 0.01, max_torque: 1.0))",
                i + 1
            )
        })
        .collect();
    format!(
        "(\n    version: 1,\n    gravity: 0.0,\n    dt: 0.001,\n    duration: 600.0,\n    robots: [(\n        name: \"long\",\n        \
         morphology: \"chain\",\n        pose: (position: (0.0, 0.0, 0.5)),\n        \
         gait: PhaseLag(amplitude_deg: 10.0, frequency: 1.0, phase_lag_deg: 10.0),\n        \
         params: (links: [{}], joints: [{}]),\n    )],\n)\n",
        links.join(",\n"),
        joints.join(",\n")
    )
}

#[test]
fn a_robot_or_a_scene_with_more_links_than_a_step_can_afford_is_refused() {
    // 201 links: beyond MAX_LINKS (200), at the robot's params.
    let error = crate::support::scene_text("long.ron", &long_chain(201)).map(|_| ()).expect_err("refused").to_string();
    assert!(error.contains("robots[long].params: expected 1 to 200 links, got 201"), "{error}");
    // Six robots of 200 links: 6 x 200^3 = 48 000 000 links cubed, beyond MAX_SCENE_CUBED_LINKS
    // (40 000 000, five such robots); the sixth is refused.
    let mut engine = Engine::new(EngineSettings::default()).expect("an empty pool");
    let scene = crate::support::scene_text("long.ron", &long_chain(200)).expect("200 links are allowed");
    for k in 0..6 {
        let mut spec = scene.robots[0].clone();
        spec.name = format!("long{k}");
        spec.position.y = k as f64;
        let result = engine.spawn_robot(spec);
        if k < 5 {
            result.expect("five robots of 200 links");
        } else {
            let error = result.expect_err("the sixth is refused").to_string();
            assert!(
                error.contains("expected 1 to 40000000 robots' link counts cubed, summed, in the scene (the cost of their dense solves), got 48000000"),
                "{error}"
            );
        }
    }
}

#[test]
fn many_small_robots_are_bounded_by_their_links_not_by_their_count() {
    // 3000 four-link chains (12 000 links) cost about a 50-link chain's step per 100 of them, far
    // below a second: allowed (the bound is 100 000 links and the cubed sum 40 000 000, here
    // 3000 x 64 = 192 000). Their names are checked against each other as they come.
    let mut engine = Engine::new(EngineSettings::default()).expect("an empty pool");
    let scene = crate::support::scene_text("long.ron", &long_chain(4)).expect("4 links");
    for k in 0..3000 {
        let mut spec = scene.robots[0].clone();
        spec.name = format!("chain{k}");
        spec.position.y = k as f64;
        engine.spawn_robot(spec).unwrap_or_else(|e| panic!("chain {k}: {e}"));
    }
    let mut spec = scene.robots[0].clone();
    spec.name = "CHAIN17_joints".to_owned();
    let error = engine.spawn_robot(spec).expect_err("collides with chain17").to_string();
    assert!(error.contains("chain17"), "{error}");
}

#[test]
#[ignore = "a timed check (not CI's pass/fail): scripts/long_checks.sh runs it and writes docs/long_checks.md"]
fn ctrl_c_stops_a_run_at_the_link_limit_within_a_second() {
    // A robot at MAX_LINKS, its added mass implicit. Once the run is under way (its CSV exists),
    // SIGINT must end it, summary printed, exit 130, within a second: the longest a step may take
    // at the limits. The chain is held still (no gait): a step costs the same still or moving,
    // and driven, a chain of 100 or more of these links diverges within its first 20 steps
    // (docs/physics.md 2.9), which would end the run before the signal.
    let dir = std::env::temp_dir().join(format!("nekton-latency-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let scene = dir.join("long.ron");
    let gait = "gait: PhaseLag(amplitude_deg: 10.0, frequency: 1.0, phase_lag_deg: 10.0),";
    let still = long_chain(200);
    assert!(still.contains(gait), "the chain's gait");
    std::fs::write(&scene, still.replacen(gait, "", 1)).expect("written");
    let csv = dir.join("csv");
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_nekton"))
        .args(["run", &scene.to_string_lossy(), "--quiet", "--csv"])
        .arg(&csv)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let started = std::time::Instant::now();
    while !csv.join("long.csv").is_file() {
        assert!(started.elapsed().as_secs() < 60, "the run did not start within a minute");
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    std::thread::sleep(std::time::Duration::from_millis(500));
    let signalled = std::process::Command::new("kill").args(["-INT", &child.id().to_string()]).status();
    let sent = std::time::Instant::now();
    assert!(signalled.expect("kill runs").success());
    let out = child.wait_with_output().expect("the run ends");
    let latency = sent.elapsed().as_secs_f64();
    println!("Ctrl-C latency at {} links: {latency:.3} s", 200);
    assert_eq!(out.status.code(), Some(130), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("long"), "the summary is printed");
    assert!(latency < 1.0, "the run took {latency} s to stop");
    let _ = std::fs::remove_dir_all(&dir);
}
