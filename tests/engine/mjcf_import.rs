//! Robots imported from MJCF files (plugins/nekton_import, docs/import.md): the shipped Swimmer file
//! against the values MuJoCo 4.0.1 compiles for Gymnasium's, Gymnasium's own file giving the same
//! robot, the parity run against MuJoCo, a sphere's `fluidshape`, torque motors, and bad files
//! refused at their place.

use crate::support::{assert_close, byte_mutations, root, scene, scene_text};
use nekton::core::{Engine, JointKind, Mount, RobotSpec, TorqueMotor};
use nekton::scene::LoadedScene;
use std::path::{Path, PathBuf};

/// A folder of its own under the temporary directory, emptied.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nekton-mjcf-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    dir
}

/// The shipped scene's text with its robot's file replaced by `xml` (written beside it as
/// `robot.xml`), loaded from `dir`.
fn load_with(dir: &Path, xml: &str, scene_text_in: &str) -> Result<LoadedScene, nekton::scene::SceneError> {
    std::fs::write(dir.join("robot.xml"), xml).expect("written");
    let path = dir.join("scene.ron");
    std::fs::write(&path, scene_text_in).expect("written");
    nekton::scene::load_scene(&path.to_string_lossy(), &nekton::registry())
}

/// The shipped Swimmer scene pointing at `robot.xml`.
fn swimmer_scene_text() -> String {
    crate::support::text("scenes/swimmer_mjcf.ron").replace("assets/swimmer.xml", "robot.xml")
}

fn refused(name: &str, xml: &str) -> String {
    let dir = folder(name);
    let error = load_with(&dir, xml, &swimmer_scene_text()).map(|_| ()).expect_err("refused").to_string();
    let _ = std::fs::remove_dir_all(&dir);
    error
}

fn shipped_xml() -> String {
    crate::support::text("scenes/assets/swimmer.xml")
}

#[test]
fn the_shipped_swimmer_file_builds_mujocos_swimmer() {
    // Expected: MuJoCo 4.0.1's compiled model of Gymnasium's swimmer.xml (body_mass,
    // body_inertia, dof_armature), and the file's facts (docs/import.md).
    let loaded = scene("scenes/swimmer_mjcf.ron");
    let spec: &RobotSpec = &loaded.robots[0];
    assert_eq!(spec.mount, Mount::Planar);
    assert_eq!(spec.mount_armature, vec![0.1, 0.1, 0.1]);
    assert_eq!(spec.mount_anchor, glam::DVec3::new(-1.0, 0.0, 0.0));
    let names: Vec<&str> = spec.links.iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["torso", "mid", "back"]);
    for link in &spec.links {
        assert_close(&format!("{} mass", link.name), link.mass, 35.60471674, 1e-8);
        assert_close(&format!("{} axial moment", link.name), link.inertia.x, 0.17383479, 1e-7);
        assert_close(&format!("{} transverse moment", link.name), link.inertia.y, 3.91756604, 1e-8);
        assert_close(&format!("{} transverse moment", link.name), link.inertia.z, 3.91756604, 1e-8);
        assert_eq!(link.volume, 0.0, "MuJoCo's water has no buoyancy");
        assert_eq!(link.added_mass, nekton::hydro::AddedMassMatrices::ZERO);
        let models: Vec<&str> = link.extra_forces.iter().map(|f| f.model()).collect();
        assert_eq!(models, ["inertia_box"], "{}", link.name);
    }
    let joints: Vec<(&str, usize, usize)> = spec.joints.iter().map(|j| (j.name.as_str(), j.parent, j.child)).collect();
    assert_eq!(joints, [("motor1_rot", 0, 1), ("motor2_rot", 1, 2)]);
    for joint in &spec.joints {
        assert_eq!(joint.kind, JointKind::Revolute { axis: glam::DVec3::Z });
        assert_eq!(joint.parent_anchor, glam::DVec3::new(-0.5, 0.0, 0.0));
        assert_eq!(joint.child_anchor, glam::DVec3::new(0.5, 0.0, 0.0));
        let [lower, upper] = joint.range.expect("a range");
        assert_close("range", upper, 1.7453292519943295, 1e-12);
        assert_close("range", -lower, 1.7453292519943295, 1e-12);
        assert_eq!(joint.motor, Some(TorqueMotor { gear: 150.0, control_range: [-1.0, 1.0] }));
        let servo = joint.servo.expect("a servo carrying the motor's limits");
        assert_eq!((servo.stiffness, servo.damping, servo.max_torque, servo.rotor_inertia), (0.0, 0.0, 150.0, 0.1));
    }
    let origins = loaded.origins[0].join("\n");
    for part in ["assets/swimmer.xml:21:5: <body name=\"torso\">", "<motor name=\"motor1\">", "<option>"] {
        assert!(origins.contains(part), "{part} in\n{origins}");
    }
}

#[test]
fn a_torque_motor_applies_its_gear_times_its_clamped_control() {
    // The shipped Swimmer with its root's three joints taken out (a root without joints is welded:
    // `Mount::Fixed`); a table holds motor1's control at 2 (clamped to
    // the control range's 1: 150 N m) and motor2's is 0. From rest, the first step's joint
    // accelerations are M^-1 tau with the two-joint chain's joint-space mass matrix, worked by
    // hand (m = 35.60471674 kg and I_c = 3.91756604 kg m^2 per capsule, MuJoCo's; mid's centre
    // 0.5 m from motor1_rot, back's 1.5 m from it and 0.5 m from motor2_rot; armature 0.1):
    // M11 = (I_c + m 0.25) + (I_c + m 2.25) + 0.1 = 96.9469, M12 = I_c + m 1.5 x 0.5 = 30.6211,
    // M22 = I_c + m 0.25 + 0.1 = 12.9187, det = 314.781, so qdd1 = 150 M22 / det = 6.15607 rad/s^2.
    // (The water's drag is zero at rest, and gravity's torque is about the horizontal, which the
    // hinges about z hold.)
    let xml = shipped_xml().replace(
        "<joint name=\"slider1\" type=\"slide\" axis=\"1 0 0\"/>\n      <joint name=\"slider2\" type=\"slide\" axis=\"0 1 0\"/>\n      <joint name=\"free_body_rot\" type=\"hinge\" axis=\"0 0 1\"/>\n",
        "",
    );
    assert!(!xml.contains("\"slider1\""), "the edit applies");
    let scene_ron = swimmer_scene_text().replace(
        "gait: PhaseLag(amplitude_deg: 28.64789, frequency: 2.0, phase_lag_deg: 45.0, ramp: 5.0)",
        "gait: Tables(tracks: [(joint: \"motor1_rot\", rows: [(0.0, 114.59156), (1.0, 114.59156)])])",
    );
    let dir = folder("motor");
    let loaded = load_with(&dir, &xml, &scene_ron).unwrap_or_else(|e| panic!("loads: {e}"));
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(loaded.robots[0].mount, Mount::Fixed);
    let mut engine: Engine = loaded.build_engine().expect("builds");
    let dt = loaded.settings.dt;
    engine.step().expect("a step");
    let first = engine.joint_state("swimmer", "motor1_rot").expect("motor1_rot");
    let second = engine.joint_state("swimmer", "motor2_rot").expect("motor2_rot");
    let (rate, torque) = (first.rate, first.torque);
    println!("motor1_rot after one step: rate {rate:.6} rad/s, torque {torque:.6} N m");
    assert_close("the motor's torque: gear x clamp(2, -1, 1)", torque, 150.0, 1e-12);
    assert_close("first-step acceleration", rate / dt, 6.15607, 1e-4);
    assert!(second.torque.abs() < 1e-12, "the other motor's control is 0");
}

#[test]
fn a_sphere_with_an_ellipsoid_fluidshape_falls_at_mujocos_terminal_speed() {
    // A steel sphere (r = 1 cm, mass 0.0326726 kg) on a free joint in MuJoCo's water (density
    // 1000, viscosity 0.001) through `fluidshape="ellipsoid"` with MuJoCo's default coefficients,
    // and no buoyancy (MuJoCo's water has none). Terminal speed worked by hand: the weight
    // 0.0326726 x 9.81 = 0.320518 N balances the blunt drag rho C_blunt pi r^2 v^2 = 0.157080 v^2
    // plus Stokes 3 pi D mu v = 1.88496e-4 v: v_t = 1.42786 m/s.
    let xml = r#"<mujoco model="ball">
  <option density="1000" viscosity="0.001"/>
  <worldbody>
    <body name="ball">
      <freejoint/>
      <geom type="sphere" size="0.01" mass="0.0326726" fluidshape="ellipsoid"/>
    </body>
  </worldbody>
</mujoco>
"#;
    let scene_ron = r#"(version: 1, dt: 0.001, duration: 3.0, water: (density: 1000.0, viscosity: 0.001),
 robots: [(name: "sphere", morphology: "mjcf", pose: (position: (0.0, 0.0, 5.0)), params: (file: "robot.xml"))])"#;
    let dir = folder("sphere");
    let loaded = load_with(&dir, xml, scene_ron).unwrap_or_else(|e| panic!("loads: {e}"));
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(loaded.robots[0].mount, Mount::Free);
    let mut engine = loaded.build_engine().expect("builds");
    crate::support::steps(&mut engine, 3000);
    let v = engine.link_state("sphere", "ball").expect("ball").linear_velocity;
    assert_close("terminal speed", -v.z as f64, 1.42786, 0.005);
}

#[test]
fn bad_files_are_refused_at_their_line_and_element() {
    let xml = shipped_xml();
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        ("malformed", xml.replace("</worldbody>", "</world>"), vec!["robot.xml:", "malformed XML"]),
        (
            "joint-type",
            xml.replace("type=\"hinge\" axis=\"0 0 1\" range", "type=\"spiral\" axis=\"0 0 1\" range"),
            vec!["<joint name=\"motor1_rot\">", "spiral"],
        ),
        (
            "no-parent",
            xml.replace("<worldbody>", "<worldbody>\n    <joint name=\"loose\" type=\"hinge\"/>"),
            vec!["robot.xml:21:5: <joint name=\"loose\">", "joins a body to its parent"],
        ),
        (
            "zero-mass",
            xml.replace("<geom name=\"mid_capsule\" fromto", "<geom name=\"mid_capsule\" mass=\"0\" fromto"),
            vec!["<body name=\"mid\">", "expected a positive mass, got 0 kg"],
        ),
        (
            "mesh",
            xml.replace(
                "<geom name=\"back_capsule\" fromto=\"0 0 0 -1 0 0\"/>",
                "<geom name=\"back_capsule\" type=\"mesh\" mesh=\"fin\"/>",
            ),
            vec!["<geom name=\"back_capsule\">", "mesh geoms are not imported yet"],
        ),
        (
            "include",
            xml.replace("<worldbody>", "<include file=\"other.xml\"/>\n  <worldbody>"),
            vec!["<include>", "inline the included file"],
        ),
        (
            "along-z",
            xml.replace(
                "fromto=\"0 0 0 -1 0 0\"/>\n        <joint name=\"motor1_rot\"",
                "fromto=\"0 0 0 0 0 -1\"/>\n        <joint name=\"motor1_rot\"",
            ),
            vec!["<geom name=\"mid_capsule\">", "runs along (0, 0, -1)"],
        ),
        (
            "water",
            xml.replace("density=\"4000\"", "density=\"1000\""),
            vec!["robot.xml:15:3: <option>", "is not the scene's", "write `water: (density: 1000, viscosity: 0.1)`"],
        ),
        (
            "range",
            xml.replace("range=\"-100 100\"/>\n        <body", "range=\"10 100\"/>\n        <body"),
            vec!["<joint name=\"motor1_rot\">", "`range` (in radians)"],
        ),
        (
            "motor-range",
            xml.replace(
                "gear=\"150\" ctrlrange=\"-1 1\"/>\n    <motor name=\"motor2\"",
                "gear=\"150\"/>\n    <motor name=\"motor2\"",
            ),
            vec!["<motor name=\"motor1\">", "expected a limited `ctrlrange`"],
        ),
    ];
    for (name, text, expected) in cases {
        assert_ne!(text, xml, "case {name}: the edit applies");
        let error = refused(name, &text);
        println!("{name}: {error}");
        assert!(error.contains("robots[swimmer].params.file"), "case {name}: {error}");
        for part in expected {
            assert!(error.contains(part), "case {name}: `{part}` in {error}");
        }
    }
}

#[test]
fn a_file_is_read_from_inside_the_scenes_folder_only_and_bounded() {
    let dir = folder("paths");
    std::fs::write(dir.join("robot.xml"), shipped_xml()).expect("written");
    let scene_at = |file: &str| {
        let text = swimmer_scene_text().replace("robot.xml", file);
        let path = dir.join("scene.ron");
        std::fs::write(&path, text).expect("written");
        nekton::scene::load_scene(&path.to_string_lossy(), &nekton::registry())
            .map(|_| ())
            .expect_err("refused")
            .to_string()
    };
    let missing = scene_at("absent.xml");
    assert!(missing.contains("absent.xml: cannot read"), "{missing}");
    let up = scene_at("../robot.xml");
    assert!(up.contains("no `..`"), "{up}");
    let absolute = scene_at(&dir.join("robot.xml").to_string_lossy());
    assert!(absolute.contains("no root"), "{absolute}");
    std::fs::write(dir.join("huge.xml"), vec![b' '; 8 * 1024 * 1024 + 1]).expect("written");
    let huge = scene_at("huge.xml");
    assert!(huge.contains("is 8388609 bytes; at most 8388608"), "{huge}");
    let mounted = std::fs::read_to_string(root().join("scenes/swimmer_mjcf.ron"))
        .expect("there")
        .replace("morphology: \"mjcf\",", "morphology: \"mjcf\", mount: Free,")
        .replace("assets/swimmer.xml", "robot.xml");
    std::fs::write(dir.join("scene.ron"), mounted).expect("written");
    let error = nekton::scene::load_scene(&dir.join("scene.ron").to_string_lossy(), &nekton::registry())
        .map(|_| ())
        .expect_err("refused")
        .to_string();
    assert!(error.contains("robots[swimmer].mount") && error.contains("sets the mount from its input"), "{error}");
    let _ = std::fs::remove_dir_all(&dir);
    let text_only =
        scene_text("inline.ron", &swimmer_scene_text()).map(|_| ()).expect_err("no file beside").to_string();
    assert!(text_only.contains("robot.xml: cannot read"), "{text_only}");
}

/// Gymnasium's swimmer.xml, from the installed package (the pinned gymnasium of
/// tests/crosscheck/requirements.txt).
fn gymnasium_swimmer() -> PathBuf {
    let out = std::process::Command::new("python3")
        .args(["-c", "import gymnasium, os; print(os.path.join(os.path.dirname(gymnasium.__file__), 'envs', 'mujoco', 'assets', 'swimmer.xml'))"])
        .output()
        .expect("python3 runs");
    assert!(out.status.success(), "gymnasium is installed: {}", String::from_utf8_lossy(&out.stderr));
    PathBuf::from(String::from_utf8(out.stdout).expect("utf-8").trim())
}

/// Gymnasium's own file, copied beside a scene (a scene reads files inside its folder only),
/// gives the robot the shipped file gives, value for value.
#[test]
#[ignore = "needs python3 with gymnasium==1.4.0 (pip install -r tests/crosscheck/requirements.txt)"]
fn mujoco_crosscheck_gymnasiums_swimmer_file_is_the_shipped_one() {
    let dir = folder("gymnasium");
    let theirs = std::fs::read_to_string(gymnasium_swimmer()).expect("gymnasium's swimmer.xml");
    let loaded = load_with(&dir, &theirs, &swimmer_scene_text()).unwrap_or_else(|e| panic!("imports: {e}"));
    let _ = std::fs::remove_dir_all(&dir);
    let ours = scene("scenes/swimmer_mjcf.ron");
    let (a, b) = (&loaded.robots[0], &ours.robots[0]);
    assert_eq!((a.mount, &a.mount_armature, a.mount_anchor), (b.mount, &b.mount_armature, b.mount_anchor));
    assert_eq!(a.joints, b.joints);
    assert_eq!(a.links.len(), b.links.len());
    for (x, y) in a.links.iter().zip(&b.links) {
        assert_eq!((&x.name, x.shape, x.mass, x.inertia, x.volume), (&y.name, y.shape, y.mass, y.inertia, y.volume));
        let models =
            |l: &nekton::core::LinkSpec| l.extra_forces.iter().map(|f| f.model().to_owned()).collect::<Vec<_>>();
        assert_eq!(models(x), models(y));
    }
    let warnings: Vec<String> = loaded.warnings.iter().map(ToString::to_string).collect();
    assert!(warnings.iter().any(|w| w.contains("<geom name=\"floor\">") && w.contains("not imported")), "{warnings:?}");
}

/// One engine's run: the torso capsule's head (its body point (1.5, 0, 0), 0.5 m ahead of its
/// centre) at the start and every 0.1 s, and the robot's centre of mass at half the run and at its
/// end (x, y).
struct Run {
    heads: Vec<[f64; 2]>,
    mid: [f64; 2],
    end: [f64; 2],
}

impl Run {
    /// The mean forward speed over the second half of the 20 s run, m/s.
    fn speed(&self) -> f64 {
        (self.end[0] - self.mid[0]) / 10.0
    }
}

/// Nekton's run at `dt`.
fn nekton_run(loaded: &LoadedScene, dt: f64) -> Run {
    let mut loaded = loaded.clone();
    loaded.settings.dt = dt;
    let mut engine = loaded.build_engine().expect("builds");
    let masses: Vec<f64> = loaded.robots[0].links.iter().map(|l| l.mass).collect();
    let com = |e: &Engine| {
        let mut sum = glam::DVec3::ZERO;
        for (link, m) in ["torso", "mid", "back"].iter().zip(&masses) {
            sum += *m * e.link_state("swimmer", link).expect("link").position.as_dvec3();
        }
        let c = sum / masses.iter().sum::<f64>();
        [c.x, c.y]
    };
    let steps = (loaded.duration / dt).round() as u64;
    let every = (0.1 / dt).round() as u64;
    let head = |e: &Engine| {
        let s = e.link_state("swimmer", "torso").expect("torso");
        let head = s.position.as_dvec3() + s.rotation_f64() * glam::DVec3::new(0.5, 0.0, 0.0);
        [head.x, head.y]
    };
    let (mut heads, mut mid) = (vec![head(&engine)], [0.0; 2]);
    for k in 1..=steps {
        engine.step().unwrap_or_else(|e| panic!("{e}"));
        if k % every == 0 {
            heads.push(head(&engine));
        }
        if k == steps / 2 {
            mid = com(&engine);
        }
    }
    Run { heads, mid, end: com(&engine) }
}

/// The largest distance between two head paths, each from its own start (the engines place the
/// robot differently: MuJoCo its root body's origin at the world's, Nekton its root's centre of
/// mass), as a share of the first's length.
fn path_gap(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    assert_eq!(a.len(), b.len(), "paths sampled alike");
    let length: f64 = a.windows(2).map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1])).sum();
    let (a0, b0) = (a[0], b[0]);
    let gap = |p: &[f64; 2], q: &[f64; 2]| ((p[0] - a0[0]) - (q[0] - b0[0])).hypot((p[1] - a0[1]) - (q[1] - b0[1]));
    a.iter().zip(b).map(|(p, q)| gap(p, q)).fold(0.0, f64::max) / length
}

/// Parity with MuJoCo 4.0.1 on Gymnasium's own swimmer.xml imported as is: the shipped scene's
/// open-loop control (two 2 Hz sinusoids of 0.5, 45 degrees apart, started over 5 s) for 20 s.
/// Each engine's converged run (halving its step moves the head by less than 0.2 % of the path)
/// against the other's: the head's path within 1 % of its length, the mean forward speed over the
/// second 10 s within 2 %. Both engines at the file's own 10 ms are reported too.
#[test]
#[ignore = "needs python3 with mujoco==4.0.1 and gymnasium==1.4.0 (pip install -r tests/crosscheck/requirements.txt)"]
fn mujoco_crosscheck_swimmer_import() {
    let xml = gymnasium_swimmer();
    let dir = folder("parity");
    let loaded = load_with(&dir, &std::fs::read_to_string(&xml).expect("read"), &swimmer_scene_text())
        .unwrap_or_else(|e| panic!("imports: {e}"));
    let _ = std::fs::remove_dir_all(&dir);
    let script = root().join("tests/crosscheck/mujoco_swimmer_run.py");
    let dts = ["0.01", "0.005", "0.0025"];
    let out = std::process::Command::new("python3")
        .arg(&script)
        .arg(&xml)
        .args(["20", "0.5", "2", "45", "5"])
        .args(dts)
        .output()
        .expect("python3 runs");
    assert!(out.status.success(), "the MuJoCo script failed: {}", String::from_utf8_lossy(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let runs = json["runs"].as_array().expect("runs");
    let point = |v: &serde_json::Value| [v[0].as_f64().expect("x"), v[1].as_f64().expect("y")];
    let mujoco: Vec<(Run, f64)> = runs
        .iter()
        .map(|r| {
            let heads = r["heads"].as_array().expect("heads").iter().map(point).collect();
            let run = Run { heads, mid: point(&r["com_mid"]), end: point(&r["com_end"]) };
            (run, r["largest_joint_angle"].as_f64().expect("angle"))
        })
        .collect();
    let nekton: Vec<(f64, Run)> =
        [0.01, 0.0002, 0.0001, 0.00005].iter().map(|&dt| (dt, nekton_run(&loaded, dt))).collect();
    let last = |run: &Run| *run.heads.last().expect("a head");
    for (dt, run) in &nekton {
        let head = last(run);
        println!("Nekton dt {dt}: head at 20 s ({:.5}, {:.5}), forward speed {:.6} m/s", head[0], head[1], run.speed());
    }
    for (dt, (run, angle)) in dts.iter().zip(&mujoco) {
        let head = last(run);
        println!(
            "MuJoCo dt {dt}: head at 20 s ({:.5}, {:.5}), forward speed {:.6} m/s, largest joint angle {:.2} deg",
            head[0],
            head[1],
            run.speed(),
            angle.to_degrees()
        );
        assert!(angle.to_degrees() < 95.0, "the joints stay off their range's ends");
    }
    let nekton_halving = path_gap(&nekton[3].1.heads, &nekton[2].1.heads);
    let mujoco_halving = path_gap(&mujoco[2].0.heads, &mujoco[1].0.heads);
    println!(
        "halving the step moves the head by {:.4} % (Nekton, 0.1 -> 0.05 ms), {:.4} % (MuJoCo, 5 -> 2.5 ms) of the path",
        nekton_halving * 100.0,
        mujoco_halving * 100.0
    );
    assert!(nekton_halving < 0.002, "Nekton converged at 0.05 ms");
    assert!(mujoco_halving < 0.002, "MuJoCo converged at 2.5 ms");
    let (n, m) = (&nekton[3].1, &mujoco[2].0);
    let gap = path_gap(&m.heads, &n.heads);
    let (u_n, u_m) = (n.speed(), m.speed());
    let speed_gap = (u_n - u_m).abs() / u_m.abs();
    let (n10, m10) = (&nekton[0].1, &mujoco[0].0);
    let at_file_step = path_gap(&m10.heads, &n10.heads);
    let speed_at_file_step = (n10.speed() - m10.speed()).abs() / m10.speed().abs();
    println!(
        "converged: head path {:.4} % of its length apart, forward speed {u_n:.6} (Nekton) vs {u_m:.6} (MuJoCo) m/s, \
         {:.3} %; both at the file's 10 ms: path {:.4} %, speed {:.3} %",
        gap * 100.0,
        speed_gap * 100.0,
        at_file_step * 100.0,
        speed_at_file_step * 100.0
    );
    assert!(u_m > 0.03, "the control swims the Swimmer forward in MuJoCo ({u_m} m/s)");
    assert!(gap < 0.01, "head paths {:.4} % apart", gap * 100.0);
    assert!(speed_gap < 0.02, "speeds {:.3} % apart", speed_gap * 100.0);
}

#[test]
fn a_chain_joints_torque_motor_is_refused_where_it_cannot_act() {
    // A chain joint takes the same motor as an import makes: `motor: (gear, control_range)` with a
    // servo of stiffness 0 carrying its limits.
    let base = r#"(version: 1, dt: 0.001, duration: 1.0, robots: [(name: "arm", morphology: "chain", mount: Fixed, CONTROL
  params: (links: [(name: "a", shape: Sphere(radius: 0.05), mass: 1.0), (name: "b", shape: Capsule(radius: 0.02, length: 0.3), mass: 0.5)],
  joints: [(name: "j", parent: "a", child: "b", kind: Revolute(axis: (0.0, 0.0, 1.0)), parent_anchor: (-0.05, 0.0, 0.0),
   child_anchor: (0.15, 0.0, 0.0), SERVO motor: (gear: 2.0, control_range: RANGE))]))])"#;
    let load = |control: &str, servo: &str, range: &str| {
        let text = base.replace("CONTROL", control).replace("SERVO", servo).replace("RANGE", range);
        scene_text("motor.ron", &text).map(|_| ()).err().map(|e| e.to_string())
    };
    let servo = "servo: (stiffness: 0.0, damping: 0.01, max_torque: 2.0),";
    assert_eq!(load("", servo, "(-1.0, 1.0)"), None, "a motor with a servo of stiffness 0 loads");
    let cases = [
        ("", "", "(-1.0, 1.0)", "robots[arm].params.joints[0].motor", "a torque motor needs a servo"),
        (
            "",
            "servo: (stiffness: 1.0, damping: 0.0, max_torque: 2.0),",
            "(-1.0, 1.0)",
            "joints[0].servo.stiffness",
            "a servo of stiffness 0",
        ),
        ("", servo, "(1.0, -1.0)", "joints[0].motor.control_range", "lower < upper"),
        (
            "control: ComputedTorque,",
            servo,
            "(-1.0, 1.0)",
            "robots[arm].control",
            "a torque motor drives one of its joints",
        ),
    ];
    for (control, servo, range, field, message) in cases {
        let error = load(control, servo, range).expect("refused");
        assert!(error.contains(field) && error.contains(message), "{field} / {message}: {error}");
    }
}

#[test]
fn mutated_files_are_refused_or_imported_and_never_panic() {
    // 300 copies of the shipped file, each with a few bytes deleted, duplicated or replaced (a
    // seeded generator, xorshift64): each loads or is refused with an error naming the file, and
    // none panics (a panic fails the test).
    let xml = shipped_xml();
    let dir = folder("mutated");
    let (mut loaded, mut refused) = (0, 0);
    for text in byte_mutations(&xml, 0x9e37_79b9_7f4a_7c15, 300) {
        match load_with(&dir, &text, &swimmer_scene_text()) {
            Ok(_) => loaded += 1,
            Err(error) => {
                let error = error.to_string();
                assert!(error.contains("robots[swimmer]"), "{error}");
                refused += 1;
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    println!("mutated files: {loaded} imported, {refused} refused");
    assert!(refused > 0 && loaded > 0, "the mutations reach both outcomes");
}

#[test]
fn the_imported_swimmer_takes_nektons_water_when_asked() {
    // scenes/swimmer_mjcf_nekton_water.ron: the same file with `hydrodynamics: Nekton(...)`. Each
    // capsule displaces its volume, pi 0.1^2 1.0 + 4/3 pi 0.1^3 = 0.0356047 m^3 (worked by hand),
    // carries the scene's one drag law, implicit, and its shape's added mass, and no MuJoCo model;
    // the file's water equals the scene's, so nothing is warned; the robot swims 1 s.
    let loaded = scene("scenes/swimmer_mjcf_nekton_water.ron");
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings.iter().map(ToString::to_string).collect::<Vec<_>>());
    for link in &loaded.robots[0].links {
        assert_close(&format!("{} volume", link.name), link.volume, 0.0356047, 1e-6);
        assert_eq!(link.drag.len(), 1, "{}", link.name);
        assert!(link.implicit_drag, "{}", link.name);
        assert!(link.extra_forces.is_empty() && link.fluid.is_none(), "{}: no MuJoCo model", link.name);
        let lateral = link.added_mass.translational.y;
        assert!(lateral > link.mass, "{}: lateral added mass {lateral} kg, more than the capsule's own", link.name);
    }
    let mut engine = loaded.build_engine().expect("builds");
    crate::support::steps(&mut engine, 10_000);
}

#[test]
fn nektons_water_warns_of_the_file_water_and_fluidshape_it_does_not_use() {
    let xml = shipped_xml().replace("density=\"4000\"", "density=\"1000\"").replace(
        "<geom name=\"back_capsule\" fromto=\"0 0 0 -1 0 0\"/>",
        "<geom name=\"back_capsule\" fromto=\"0 0 0 -1 0 0\" fluidshape=\"ellipsoid\"/>",
    );
    let scene_ron =
        crate::support::text("scenes/swimmer_mjcf_nekton_water.ron").replace("assets/swimmer.xml", "robot.xml");
    let dir = folder("unused-water");
    let loaded = load_with(&dir, &xml, &scene_ron).unwrap_or_else(|e| panic!("loads: {e}"));
    let _ = std::fs::remove_dir_all(&dir);
    let warnings: Vec<String> = loaded.warnings.iter().map(ToString::to_string).collect();
    assert_eq!(warnings.len(), 2, "{warnings:?}");
    assert!(warnings[0].contains("<geom name=\"back_capsule\">: `fluidshape`: not used"), "{warnings:?}");
    assert!(
        warnings[1].contains("<option>: the file's water (density 1000, viscosity 0.1), not the scene's"),
        "{warnings:?}"
    );
}

/// The cross-check's ellipsoids as an MJCF chain (tests/scenes/assets/ellipsoid_chain.xml, every
/// geom `fluidshape="ellipsoid"`, a position servo on the hinge) imported and run against MuJoCo
/// 4.0.1 running the same file with the same control: each converged (halving the step moves the
/// head by less than 0.2 % of its path), the head's path within 1 % of its length and its mean
/// speed over 5-10 s within 2 %: the Swimmer's parity, for MuJoCo's other fluid model.
#[test]
#[ignore = "needs python3 with mujoco==4.0.1 (pip install -r tests/crosscheck/requirements.txt)"]
fn mujoco_crosscheck_ellipsoid_chain_import() {
    let xml = root().join("tests/scenes/assets/ellipsoid_chain.xml");
    let out = std::process::Command::new("python3")
        .arg(root().join("tests/crosscheck/mujoco_chain_run.py"))
        .arg(&xml)
        .args(["head", "10", "0.5235987755982988", "2", "1", "0.002", "0.001"])
        .output()
        .expect("python3 runs");
    assert!(out.status.success(), "the MuJoCo script failed: {}", String::from_utf8_lossy(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let point = |v: &serde_json::Value| [v[0].as_f64().expect("x"), v[1].as_f64().expect("y")];
    let mujoco: Vec<Vec<[f64; 2]>> = json["runs"]
        .as_array()
        .expect("runs")
        .iter()
        .map(|r| r["points"].as_array().expect("points").iter().map(point).collect())
        .collect();
    let loaded = scene("tests/scenes/ellipsoid_chain_mjcf.ron");
    let nekton_points = |dt: f64| {
        let mut loaded = loaded.clone();
        loaded.settings.dt = dt;
        let mut engine = loaded.build_engine().expect("builds");
        let at = |e: &Engine| {
            let p = e.link_state("chain", "head").expect("head").position.as_dvec3();
            [p.x, p.y]
        };
        let (steps, every) = ((10.0 / dt).round() as u64, (0.1 / dt).round() as u64);
        let mut points = vec![at(&engine)];
        for k in 1..=steps {
            engine.step().unwrap_or_else(|e| panic!("{e}"));
            if k % every == 0 {
                points.push(at(&engine));
            }
        }
        points
    };
    let nekton: Vec<Vec<[f64; 2]>> = [0.00025, 0.000125].iter().map(|&dt| nekton_points(dt)).collect();
    let speed = |p: &[[f64; 2]]| (p[100][0] - p[50][0]) / 5.0;
    let (n, m) = (&nekton[1], &mujoco[1]);
    let nekton_halving = path_gap(&nekton[1], &nekton[0]);
    let mujoco_halving = path_gap(&mujoco[1], &mujoco[0]);
    let gap = path_gap(m, n);
    let speed_gap = (speed(n) - speed(m)).abs() / speed(m).abs();
    println!(
        "ellipsoid chain: halving moves the head {:.4} % (Nekton, 0.25 -> 0.125 ms) and {:.4} % (MuJoCo RK4, 2 -> 1 ms) of \
         its path; head paths {:.4} % apart, speed over 5-10 s {:.6} (Nekton) vs {:.6} (MuJoCo) m/s, {:.3} %",
        nekton_halving * 100.0,
        mujoco_halving * 100.0,
        gap * 100.0,
        speed(n),
        speed(m),
        speed_gap * 100.0
    );
    assert!(nekton_halving < 0.002 && mujoco_halving < 0.002, "each engine converged");
    assert!(gap < 0.01, "head paths {:.4} % apart", gap * 100.0);
    assert!(speed_gap < 0.02, "speeds {:.3} % apart", speed_gap * 100.0);
}
