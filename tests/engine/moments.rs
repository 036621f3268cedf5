//! The whole-robot wrench by force model (`<robot>_moments.csv` of `nekton run --csv --forces`)
//! and `nekton series`, which draws it: through the binary.

use crate::bad_input::nekton;

/// The row of a CSV after its first (the initial state, before any force was computed), as
/// (column, value) pairs: the wrenches of the first step.
fn first_step(path: &std::path::Path) -> Vec<(String, f64)> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().expect("a header").split(',').map(str::to_owned).collect();
    let row: Vec<f64> = lines.nth(1).expect("a row").split(',').map(|c| c.parse().expect("a number")).collect();
    header.into_iter().zip(row).collect()
}

fn value(row: &[(String, f64)], column: &str) -> f64 {
    row.iter().find(|(c, _)| c == column).unwrap_or_else(|| panic!("no column {column}")).1
}

#[test]
fn the_moments_file_gives_each_models_moment_about_the_robots_centre_of_mass() {
    // scenes/p004_sealion_coast.ron at its start: every segment neutral, the main body's centre
    // of buoyancy 19.59 mm above its centre of mass along its z axis, the body 5 deg nose up. The
    // buoyancy's moment about the robot's centre of mass is then the main body's buoyancy, 7.010
    // kg x 9.81 m/s^2 = 68.7681 N, times 0.01959 m sin 5 deg: 0.1174133 N m about the left axis,
    // nose down (the segments' own buoyancy acts at their centres of mass, where their weight
    // does, and the weights sum to no moment about the centre of mass). The servos' torques act
    // on two links each, equal and opposite: no moment on the robot.
    let dir = std::env::temp_dir().join(format!("nekton-moments-{}", std::process::id()));
    let dir_text = dir.to_string_lossy().into_owned();
    let (code, out, err) = nekton(&[
        "run",
        "scenes/p004_sealion_coast.ron",
        "--duration",
        "0.01",
        "--csv",
        &dir_text,
        "--forces",
        "--quiet",
    ]);
    assert_eq!(code, Some(0), "{out} {err}");
    let row = first_step(&dir.join("seamour_moments.csv"));
    let buoyancy = value(&row, "buoyancy/my");
    println!("buoyancy's pitching moment at the start: {buoyancy:.7} N m (0.1174133)");
    assert!((buoyancy - 0.1174133).abs() < 1e-3 * 0.1174133, "buoyancy {buoyancy}");
    let weight = value(&row, "weight/fz").abs();
    for axis in ["mx", "my", "mz"] {
        assert!(value(&row, &format!("weight/{axis}")).abs() < 1e-9 * weight, "weight {axis}");
        assert!(value(&row, &format!("actuator/{axis}")).abs() < 1e-9 * weight, "actuator {axis}");
    }
    // `nekton series` draws its columns; an unknown column, a name that is not a file name and a
    // label of nothing drawn are refused, naming what is wrong.
    let moments = dir.join("seamour_moments.csv").to_string_lossy().into_owned();
    let (code, out, err) =
        nekton(&["series", &moments, "--y", "added_mass/my", "--y", "buoyancy/my", "--name", "coast"]);
    assert_eq!(code, Some(0), "{out} {err}");
    for figure in ["coast.png", "coast.svg"] {
        assert!(std::fs::metadata(dir.join(figure)).is_ok_and(|m| m.len() > 1000), "{figure}");
    }
    let (code, _, err) = nekton(&["series", &moments, "--y", "munk/my"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("no column `munk/my`: its columns are step, time, weight/fx"), "{err}");
    let (code, _, err) = nekton(&["series", &moments, "--y", "drag/my", "--name", "../up"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("--name ../up"), "{err}");
    let (code, _, err) = nekton(&["series", &moments, "--y", "drag/my", "--label", "lift/my=lift"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("has no effect: `lift/my` is none of the files and none of the --y columns"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
