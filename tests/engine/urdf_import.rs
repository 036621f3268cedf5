//! Robots imported from URDF files (plugins/nekton_import, docs/import.md): the shipped snake's
//! links and joints against its file's values, its swimming in the scene's water, and bad files
//! refused at their line and element.

use crate::support::{assert_close, byte_mutations, scene};
use nekton::core::JointKind;
use nekton::hydro::Shape;
use std::path::{Path, PathBuf};

fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nekton-urdf-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    dir
}

fn load_with(dir: &Path, urdf: &str) -> Result<nekton::scene::LoadedScene, nekton::scene::SceneError> {
    std::fs::write(dir.join("robot.urdf"), urdf).expect("written");
    let text = crate::support::text("scenes/snake_urdf.ron").replace("assets/snake.urdf", "robot.urdf");
    let path = dir.join("scene.ron");
    std::fs::write(&path, text).expect("written");
    nekton::scene::load_scene(&path.to_string_lossy(), &nekton::registry())
}

fn shipped() -> String {
    crate::support::text("scenes/assets/snake.urdf")
}

#[test]
// The range is the file's own text, 1.0471976 rad (60 degrees to 8 digits), not pi/3.
#[allow(clippy::approx_constant)]
fn the_shipped_snake_has_its_files_links_and_joints() {
    // Expected: the file's values (scenes/assets/snake.urdf), and its volume pi 0.03^2 0.2 =
    // 5.654867e-4 m^3 worked by hand (neutral: rho V = its mass).
    let loaded = scene("scenes/snake_urdf.ron");
    let spec = &loaded.robots[0];
    let names: Vec<&str> = spec.links.iter().map(|l| l.name.as_str()).collect();
    assert_eq!(names, ["head", "seg1", "seg2", "tail"]);
    for link in &spec.links {
        assert_eq!(link.shape, Shape::Cylinder { radius: 0.03, length: 0.2 }, "{}", link.name);
        assert_eq!(link.mass, 0.565487, "{}", link.name);
        assert_eq!(link.inertia.to_array(), [2.54469e-4, 2.01219e-3, 2.01219e-3], "{}", link.name);
        assert_close(&format!("{} volume", link.name), link.volume, 5.654867e-4, 1e-6);
        assert_eq!(link.drag.len(), 1);
        assert!(link.added_mass.translational.y > 0.0, "{}: the scene's water gives added mass", link.name);
    }
    for (k, joint) in spec.joints.iter().enumerate() {
        assert_eq!((joint.name.as_str(), joint.parent, joint.child), ([("j1"), ("j2"), ("j3")][k], k, k + 1));
        assert_eq!(joint.kind, JointKind::Revolute { axis: glam::DVec3::Z });
        assert_eq!(joint.parent_anchor, glam::DVec3::new(-0.1, 0.0, 0.0));
        assert_eq!(joint.child_anchor, glam::DVec3::new(0.1, 0.0, 0.0));
        assert_eq!(joint.range, Some([-1.0471976, 1.0471976]));
        let servo = joint.servo.expect("the scene's servo");
        assert_eq!((servo.stiffness, servo.damping, servo.max_torque), (2.0, 0.05, 2.0));
    }
    assert_eq!(spec.mount, nekton::core::Mount::Planar, "the scene's mount (a URDF root has none)");
}

#[test]
fn the_imported_snake_swims_forward_in_the_scenes_water() {
    // The head's forward travel from 5 s to 10 s (five whole 1 Hz cycles after five of settling).
    // The floor, 0.1 body lengths a second, fails a snake that merely drifts (the gait off: 0);
    // the scene is not tuned to any speed.
    let loaded = scene("scenes/snake_urdf.ron");
    let mut engine = loaded.build_engine().expect("builds");
    crate::support::steps(&mut engine, 5000);
    let start = engine.link_state("snake", "head").expect("head").position.as_dvec3();
    crate::support::steps(&mut engine, 5000);
    let end = engine.link_state("snake", "head").expect("head").position.as_dvec3();
    let speed = (end.x - start.x) / 5.0 / 0.8;
    println!("the snake swims at {speed:.4} BL/s");
    assert!(speed > 0.1, "swims at {speed} BL/s, expected at least 0.1");
}

#[test]
fn bad_urdf_files_are_refused_at_their_line_and_element() {
    let urdf = shipped();
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        ("malformed", urdf.replace("</robot>", "</robo>"), vec!["robot.urdf:", "malformed XML"]),
        (
            "no-parent",
            urdf.replace("<parent link=\"head\"/>", "<parent link=\"neck\"/>"),
            vec!["<joint name=\"j1\">", "joins link `neck`"],
        ),
        (
            "mesh",
            urdf.replacen("<cylinder radius=\"0.03\" length=\"0.2\"/>", "<mesh filename=\"fin.stl\"/>", 1),
            vec!["<collision>", "mesh geometries are not imported yet"],
        ),
        (
            "zero-mass",
            urdf.replacen("<mass value=\"0.565487\"/>", "<mass value=\"0\"/>", 1),
            vec!["<inertial>", "expected a positive mass"],
        ),
        (
            "prismatic",
            urdf.replacen("type=\"revolute\"", "type=\"prismatic\"", 1),
            vec!["<joint name=\"j1\">", "Prismatic joint"],
        ),
        (
            "turned",
            urdf.replacen("<origin xyz=\"-0.2 0 0\" rpy=\"0 0 0\"/>", "<origin xyz=\"-0.2 0 0\" rpy=\"0 0 0.3\"/>", 1),
            vec!["<joint name=\"j1\">", "turns the child link"],
        ),
        (
            "range",
            urdf.replacen("lower=\"-1.0471976\"", "lower=\"0.2\"", 1),
            vec!["<joint name=\"j1\">", "`limit` lower and upper"],
        ),
        (
            "not-urdf",
            urdf.replace("<robot name=\"snake\">", "<robotx name=\"snake\">").replace("</robot>", "</robotx>"),
            vec!["<robotx name=\"snake\">", "root element is <robot>"],
        ),
        (
            "axis",
            urdf.replacen("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 0\"/>", 1),
            vec!["<joint name=\"j1\">", "non-zero axis"],
        ),
        (
            "loop",
            urdf.replacen("<parent link=\"head\"/>", "<parent link=\"seg2\"/>", 1),
            vec!["<link name=\"seg1\">", "is not reached from the root link `head`"],
        ),
        (
            "along-z",
            urdf.replacen("rpy=\"0 1.5707963267948966 0\"", "rpy=\"0 0 0\"", 1),
            vec!["<collision>", "not along the link's x"],
        ),
    ];
    let dir = folder("bad");
    for (name, text, expected) in cases {
        assert_ne!(text, urdf, "case {name}: the edit applies");
        let error = load_with(&dir, &text).map(|_| ()).expect_err("refused").to_string();
        println!("{name}: {error}");
        assert!(error.contains("robots[snake].params.file"), "case {name}: {error}");
        for part in expected {
            assert!(error.contains(part), "case {name}: `{part}` in {error}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn mutated_urdf_files_are_refused_or_imported_and_never_panic() {
    // 300 copies of the shipped file with a few bytes deleted, duplicated or replaced (xorshift64,
    // seeded): each imports or is refused naming the robot; a panic fails the test.
    let urdf = shipped();
    let dir = folder("mutated");
    let (mut loaded, mut refused) = (0, 0);
    for text in byte_mutations(&urdf, 0x2545_f491_4f6c_dd1d, 300) {
        match load_with(&dir, &text) {
            Ok(_) => loaded += 1,
            Err(error) => {
                let error = error.to_string();
                assert!(error.contains("robots[snake]"), "{error}");
                refused += 1;
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    println!("mutated URDF files: {loaded} imported, {refused} refused");
    assert!(refused > 0 && loaded > 0, "the mutations reach both outcomes");
}

#[test]
fn a_urdf_robot_takes_mujocos_inertia_box_model_when_asked() {
    // `hydrodynamics: Mujoco` on a URDF robot: MuJoCo's inertia-box model on every link, no
    // buoyancy and no added mass (MuJoCo's water has neither).
    let text = crate::support::text("scenes/snake_urdf.ron").replace(
        "hydrodynamics: Nekton(drag: [Quadratic(cd: (0.1, 1.0, 1.0))], implicit_drag: true)",
        "hydrodynamics: Mujoco",
    );
    let dir = folder("mujoco-water");
    std::fs::write(dir.join("scene.ron"), text.replace("assets/snake.urdf", "robot.urdf")).expect("written");
    std::fs::write(dir.join("robot.urdf"), shipped()).expect("written");
    let loaded = nekton::scene::load_scene(&dir.join("scene.ron").to_string_lossy(), &nekton::registry())
        .unwrap_or_else(|e| panic!("loads: {e}"));
    let _ = std::fs::remove_dir_all(&dir);
    for link in &loaded.robots[0].links {
        let models: Vec<&str> = link.extra_forces.iter().map(|f| f.model()).collect();
        assert_eq!(models, ["inertia_box"], "{}", link.name);
        assert_eq!((link.volume, link.added_mass), (0.0, nekton::hydro::AddedMassMatrices::ZERO), "{}", link.name);
    }
}
