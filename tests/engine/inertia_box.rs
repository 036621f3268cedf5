//! The built-in `inertia_box` model (MuJoCo's inertia-box fluid model) against its closed form
//! (tests/scenes/inertia_box.ron, worked there), shown by `inspect`, and its guard.

use crate::support::{root, scene_text, text};
use nekton::run::Simulation;

const SCENE: &str = "tests/scenes/inertia_box.ron";

#[test]
fn the_inertia_box_slows_a_coasting_brick_as_its_closed_form() {
    let mut sim = Simulation::load(&root().join(SCENE).to_string_lossy(), &nekton::registry(), &[]).unwrap();
    sim.run_through().unwrap();
    let brick = sim.link_state("brick", "brick").unwrap();
    let (v, x) = (f64::from(brick.linear_velocity.x), f64::from(brick.position.x));
    println!("t = {:.4} s: brick v = {v:.7} m/s (0.1974164), x = {x:.7} m (0.4290646)", sim.time());
    // The explicit step's own error, bounded by dt |v'(0)| = 1e-4 (c + k) / m = 3.05e-4 m/s in
    // v and by t times that in x (the drag's rate falls as the brick slows).
    assert!((v - 0.1974164).abs() < 3.05e-4, "{v}");
    assert!((x - 0.4290646).abs() < 3.05e-4, "{x}");
    assert!(brick.linear_velocity.y.abs() < 1e-6 && brick.linear_velocity.z.abs() < 1e-6, "{brick:?}");
}

#[test]
fn inspect_lists_the_inertia_box_with_its_sides() {
    let reports = scene_text("ib.ron", &text(SCENE)).unwrap().build_engine().unwrap().link_reports();
    let brick = reports.iter().find(|r| r.link == "brick").unwrap();
    // `added_mass: Off`: no added mass at all (inspect used to show an identity M12 here).
    assert_eq!(brick.added_mass, nekton::hydro::AddedMassMatrices::ZERO);
    let model = brick.models.iter().find(|m| m.name == "inertia_box").expect("attached");
    let sides = match &model.parameters[0].value {
        nekton::core::ParameterValue::Vector(v, unit) => (*v, *unit),
        other => panic!("{other:?}"),
    };
    assert!((sides.0 - glam::DVec3::new(0.4, 0.2, 0.1)).abs().max_element() < 1e-12, "{sides:?}");
    assert_eq!(sides.1, "m");
}

#[test]
fn params_on_the_inertia_box_are_located() {
    let edited = text(SCENE).replace(r#"links: ["brick"])"#, r#"links: ["brick"], params: (sides: 1.0))"#);
    let error = scene_text("ib.ron", &edited).map(|_| ()).expect_err("refused").to_string();
    assert!(error.contains("ib.ron:24:") && error.contains("robots[brick].attach[0].params"), "{error}");
    assert!(error.contains("takes no params"), "{error}");
}
