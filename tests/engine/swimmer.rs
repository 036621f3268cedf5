//! The shipped chain swimmer (scenes/swimmer.ron): it swims forward, its speed converges in dt,
//! and the same scene gives bit-identical CSV twice.

use crate::support::{relative_error, scene};
use nekton::core::Engine;
use nekton::run::{CsvRecorder, Recorder, RunControl, RunOutcome, run_scene};

/// Mean forward speed from t = 5 s to t = 10 s (whole 0.5 s gait cycles after a settling time of
/// ten cycles), with the scene's timestep replaced by `dt`.
fn settled_speed(dt: f64) -> (f64, f64) {
    let mut loaded = scene("scenes/swimmer.ron");
    loaded.settings.dt = dt;
    let mut engine: Engine = loaded.build_engine().expect("swimmer builds");
    let half = (5.0 / dt).round() as u64;
    let position = |e: &Engine| e.link_state("swimmer", "head").expect("head").position.as_dvec3();
    for _ in 0..half {
        engine.step().expect("no divergence");
    }
    let start = position(&engine);
    for _ in 0..half {
        engine.step().expect("no divergence");
    }
    let travelled = position(&engine) - start;
    let length = engine.summaries()[0].body_length;
    (travelled.x / 5.0, length)
}

#[test]
fn the_swimmer_swims_forward_and_its_speed_converges_with_dt() {
    // The mean speed changes by less than 1 % from dt = 1 ms to 0.5 ms and from 0.5 ms to 0.25 ms.
    // The floor, 0.15 BL/s (the swimmer makes 0.169), fails a swimmer that merely drifts (the
    // scene's gait off: 0); the scene is not tuned to any speed (docs/validation.md, "Other checks
    // in the suite").
    let (u1, length) = settled_speed(1e-3);
    let (u2, _) = settled_speed(5e-4);
    let (u3, _) = settled_speed(2.5e-4);
    println!(
        "swimmer settled speed: {u1:.6} / {u2:.6} / {u3:.6} m/s at dt = 1 / 0.5 / 0.25 ms; body length {length:.3} m"
    );
    assert!(u2 / length >= 0.15, "swims at {} BL/s, expected at least 0.15", u2 / length);
    let (first, second) = (relative_error(u1, u2), relative_error(u2, u3));
    println!("changes: {:.3} % then {:.3} %", first * 100.0, second * 100.0);
    assert!(first < 0.01, "1 ms -> 0.5 ms changed the speed by {:.3} %", first * 100.0);
    assert!(second < 0.01, "0.5 ms -> 0.25 ms changed the speed by {:.3} %", second * 100.0);
}

fn csv_run(dir: &std::path::Path) -> Vec<(String, Vec<u8>)> {
    let loaded = scene("scenes/swimmer.ron");
    let mut engine = loaded.build_engine().expect("swimmer builds");
    let mut csv = CsvRecorder::create(dir, &engine, false).expect("csv folder");
    let outcome =
        run_scene(&mut engine, 2.0, 1, &mut [&mut csv as &mut dyn Recorder], RunControl::default()).expect("runs");
    assert!(matches!(outcome, RunOutcome::Done(_)), "no divergence");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .expect("csv written")
        .map(|f| {
            let path = f.expect("entry").path();
            (path.file_name().expect("name").to_string_lossy().into_owned(), std::fs::read(&path).expect("read"))
        })
        .collect();
    files.sort();
    files
}

#[test]
fn the_same_scene_twice_gives_bit_identical_csv() {
    let base = std::env::temp_dir().join(format!("nekton-determinism-{}", std::process::id()));
    let (a, b) = (base.join("a"), base.join("b"));
    let first = csv_run(&a);
    let second = csv_run(&b);
    assert_eq!(first.len(), 3, "a robot file, a joints file and a cycles file");
    assert_eq!(second.len(), first.len(), "both runs wrote the same files");
    assert!(first[0].1.len() > 100_000, "two seconds of rows were written");
    for ((name_a, bytes_a), (name_b, bytes_b)) in first.iter().zip(&second) {
        assert_eq!(name_a, name_b);
        assert!(bytes_a == bytes_b, "{name_a} differs between two runs");
    }
    std::fs::remove_dir_all(&base).ok();
}

#[test]
fn csv_floats_read_back_to_the_engines_f32_state() {
    let dir = std::env::temp_dir().join(format!("nekton-csv-exact-{}", std::process::id()));
    let loaded = scene("scenes/swimmer.ron");
    let mut engine = loaded.build_engine().expect("swimmer builds");
    let mut csv = CsvRecorder::create(&dir, &engine, false).expect("csv folder");
    run_scene(&mut engine, 0.5, 1, &mut [&mut csv as &mut dyn Recorder], RunControl::default()).expect("runs");
    let head = engine.link_state("swimmer", "head").expect("head");
    let text = std::fs::read_to_string(dir.join("swimmer.csv")).expect("written");
    let last = text.lines().last().expect("rows");
    let fields: Vec<f32> = last.split(',').skip(2).map(|f| f.parse().expect("a float")).collect();
    assert_eq!(fields[0], head.position.x);
    assert_eq!(fields[1], head.position.y);
    assert_eq!(fields[3], head.rotation.w, "quaternion written w first");
    assert_eq!(fields[7], head.linear_velocity.x);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_forces_csv_has_every_model_of_every_link() {
    // `nekton run --csv DIR --forces` through the binary: one column block per force model
    // attached to a link, in the table's order; the head's weight is -m g = -0.150796 * 9.81 =
    // -1.47930876 N along z at every step, and a servo's torque reaches the fin (the child of j3).
    let dir = std::env::temp_dir().join(format!("nekton-forces-{}", std::process::id()));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_nekton"))
        .args(["run", "scenes/swimmer.ron", "--duration", "0.05", "--quiet", "--forces", "--csv"])
        .arg(&dir)
        .current_dir(crate::support::root())
        .output()
        .expect("the binary runs");
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(dir.join("swimmer_forces.csv")).expect("the forces file is written");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let models = |link: &str| -> Vec<&str> {
        header.iter().filter_map(|c| c.strip_prefix(&format!("{link}/"))?.strip_suffix("/fx")).collect()
    };
    assert_eq!(models("head"), ["weight", "buoyancy", "drag", "added_mass", "actuator"]);
    assert_eq!(models("fin"), ["weight", "buoyancy", "drag", "added_mass", "actuator"]);
    let weight_z = header.iter().position(|c| *c == "head/weight/fz").expect("a column");
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect()).collect();
    assert_eq!(rows.len(), 51, "steps 0 to 50");
    for row in &rows[1..] {
        assert!((row[weight_z] + 1.47930876).abs() < 1e-12, "head weight {}", row[weight_z]);
    }
    let fin_torque = header.iter().position(|c| *c == "fin/actuator/tz").expect("a column");
    assert!(rows.iter().any(|r| r[fin_torque] != 0.0), "the tail servo pushes the fin");
    std::fs::remove_dir_all(&dir).ok();
}
