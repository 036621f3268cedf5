//! The built-in `linear_damping` model, registered as a plugin's is, against its closed forms
//! (tests/scenes/linear_damping.ron, worked there), shown by `inspect`, and its guards.

use crate::support::{edited, root, scene_text};
use nekton::run::Simulation;

const SCENE: &str = "tests/scenes/linear_damping.ron";

#[test]
fn linear_damping_decays_a_coasting_ball_and_holds_a_driven_arm_at_tau_over_d() {
    let mut sim = Simulation::load(&root().join(SCENE).to_string_lossy(), &nekton::registry(), &[]).unwrap();
    let arm = sim.robot("arm").unwrap();
    sim.hold_joint_torque(sim.joint(arm, "drive").unwrap(), 1e-4).unwrap();
    sim.run_through().unwrap();
    let ball = sim.link_state("ball", "ball").unwrap();
    let (v, x) = (f64::from(ball.linear_velocity.x), f64::from(ball.position.x));
    let w = sim.joint_state("arm", "drive").unwrap().rate;
    println!(
        "t = {:.4} s: ball v = {v:.8} m/s (0.03678794), x = {x:.8} m (0.06321206); arm w = {w:.7} rad/s (0.6321206)",
        sim.time()
    );
    // The explicit step's own error: (1 - dt / tau)^n against e^(-t / tau), 5e-5 relative at
    // dt = 1e-4 s; rapier's f32 positions round at 1e-7 m near 1 m.
    assert!((v - 0.03678794).abs() < 0.03678794 * 2e-4, "{v}");
    assert!((x - 0.06321206).abs() < 1e-5, "{x}");
    assert!((w - 0.6321206).abs() < 0.6321206 * 2e-4, "{w}");
    // The model's entry holds the last step's damping force, -D_v v at that step's start, when
    // v was higher by v dt / tau = 3.7e-6 m/s: 1.1e-5 N more than -D_v v now.
    let id = sim.force_models().find("linear_damping").expect("in the table");
    let entry = sim.link_wrench("ball", "ball").unwrap().of(id);
    assert!((entry.force.x + 3.094395 * v).abs() < 2e-5, "{entry:?}");
}

#[test]
fn inspect_lists_linear_damping_with_its_coefficients() {
    let reports = scene_text("ld.ron", &crate::support::text(SCENE)).unwrap().build_engine().unwrap().link_reports();
    let ball = reports.iter().find(|r| r.link == "ball").unwrap();
    let model = ball.models.iter().find(|m| m.name == "linear_damping").expect("attached");
    let shown: Vec<String> = model.parameters.iter().map(|p| format!("{} = {:?}", p.name, p.value)).collect();
    assert_eq!(
        shown,
        ["D_v = Vector(DVec3(3.094395, 0.0, 0.0), \"N s/m\")", "D_w = Vector(DVec3(0.0, 0.0, 0.0), \"N m s/rad\")"]
    );
}

#[test]
fn a_negative_or_unbounded_damping_is_located() {
    for (from, to, expected) in [
        (
            "linear: (3.094395, 0.0, 0.0)",
            "linear: (-1.0, 0.0, 0.0)",
            "robots[ball].attach[0].params.linear: expected three numbers >= 0",
        ),
        ("angular: (0.0, 0.0, 1e-4)", "angular: (0.0, 0.0, 1e9)", "robots[arm].attach[0].params.angular:"),
        (
            "params: (linear: (3.094395, 0.0, 0.0))",
            "params: (linear: (3.094395, 0.0, 0.0), quadratic: 1.0)",
            "quadratic",
        ),
    ] {
        let error = scene_text("ld.ron", &edited(SCENE, from, to)).unwrap_err().to_string();
        println!("{error}");
        assert!(error.starts_with("ld.ron:") && error.contains(expected), "{error}");
    }
}
