//! The engine handle (`nekton_run::Simulation`) through the real path: a scene file loaded with
//! its overrides, stepped, read into buffers, steered between steps, reset; the expected values
//! worked by hand in the scene's comments.

use crate::support::root;
use glam::DVec3;
use nekton::core::hydro::Wrench;
use nekton::core::{GaitParameter, JointState, LinkState, RobotSummary};
use nekton::run::{Perturbation, Simulation, SimulationError};
use nekton::scene::Assignment;

fn load(path: &str, sets: &[(&str, &str)]) -> Result<Simulation, SimulationError> {
    let sets: Vec<Assignment> =
        sets.iter().map(|(p, v)| Assignment { path: (*p).to_owned(), value: (*v).to_owned() }).collect();
    Simulation::load(&root().join(path).to_string_lossy(), &nekton::registry(), &sets)
}

fn held() -> Simulation {
    load("tests/scenes/held_commands.ron", &[]).expect("the scene loads")
}

fn joint_state(sim: &Simulation, robot: &str) -> JointState {
    let id = sim.robot(robot).expect("the robot");
    let mut out = [JointState::default()];
    sim.read_joints(id, &mut out).expect("one joint");
    out[0]
}

fn roots(sim: &Simulation) -> Vec<LinkState> {
    let mut out = vec![LinkState::default(); sim.robots().len()];
    sim.read_roots(&mut out).expect("one per robot");
    out
}

#[test]
fn a_held_torque_drives_a_motor_joint_as_tau_over_i() {
    let mut sim = held();
    let motor = sim.robot("motor").unwrap();
    let drive = sim.joint(motor, "drive").unwrap();
    sim.hold_joint_torque(drive, 1e-3).unwrap();
    sim.step(1000).unwrap();
    let state = joint_state(&sim, "motor");
    println!(
        "motor at t = {:.4} s: qd = {:.6}, q = {:.6}, torque {:.3e}",
        sim.time(),
        state.rate,
        state.angle,
        state.torque
    );
    // alpha t = 1.0 rad/s and alpha t^2 / 2 = 0.05 rad at 0.1 s (the scene's comment); the
    // semi-implicit step's angle is alpha dt^2 n (n + 1) / 2 = 0.05005.
    assert!((state.rate - 1.0).abs() < 1e-3, "{state:?}");
    assert!((state.angle - 0.05).abs() < 1e-4, "{state:?}");
    assert!((state.torque - 1e-3).abs() < 1e-9, "the motor applied the held torque: {state:?}");
}

#[test]
fn a_held_target_replaces_the_gaits_and_its_release_gives_the_joint_back() {
    let mut sim = held();
    let servo = sim.robot("servo").unwrap();
    let drive = sim.joint(servo, "drive").unwrap();
    sim.hold_joint_target(drive, 0.1, 0.0).unwrap();
    sim.step(5000).unwrap();
    let held = joint_state(&sim, "servo").angle;
    println!("servo held at 0.1 rad: q(0.5 s) = {held:.7} (critically damped: 0.0959572)");
    assert!((held - 0.0959572).abs() < 5e-5, "{held}");
    // The gait's 0.5 rad again: past 0.1 rad and on toward it within 0.5 s.
    sim.release_joint(drive);
    sim.step(5000).unwrap();
    let released = joint_state(&sim, "servo").angle;
    println!("released: q(1 s) = {released:.6} (toward the gait's 0.5)");
    assert!(released > 0.45 && released < 0.5, "{released}");
}

#[test]
fn a_held_load_accelerates_a_free_ball_with_its_added_mass() {
    let mut sim = held();
    let ball = sim.robot("ball").unwrap();
    let link = sim.link(ball, "ball").unwrap();
    let start = roots(&sim)[2].position;
    sim.hold_load(link, DVec3::new(0.3094395, 0.0, 0.0), DVec3::ZERO).unwrap();
    sim.step(5000).unwrap();
    let state = roots(&sim)[2];
    println!("ball at 0.5 s: v = {:.7} m/s, dx = {:.7} m", state.linear_velocity.x, state.position.x - start.x);
    assert!((f64::from(state.linear_velocity.x) - 0.05).abs() < 1e-5, "{state:?}");
    assert!((f64::from(state.position.x - start.x) - 0.0125).abs() < 1e-5, "{state:?}");
    // The wrench read back: the held load in the `applied` entry, everything else zero.
    let models: Vec<String> = sim.force_model_names().map(str::to_owned).collect();
    let mut wrenches = vec![Wrench::ZERO; models.len()];
    sim.read_wrenches(ball, &mut wrenches).unwrap();
    let applied = models.iter().position(|m| m == "applied").expect("an applied model");
    assert_eq!(wrenches[applied].force, DVec3::new(0.3094395, 0.0, 0.0));
    // Released, the ball coasts: no fluid force but its added mass, so no change of speed.
    sim.release_load(link);
    sim.step(1000).unwrap();
    let coasting = roots(&sim)[2].linear_velocity.x;
    assert!((f64::from(coasting) - 0.05).abs() < 1e-5, "{coasting}");
}

#[test]
fn a_gait_set_between_steps_runs_as_the_scene_with_it_set() {
    // The three-link fish at 1.5 Hz: set by --set before loading, or by the handle before the
    // first step, the same run bit for bit. The smooth start stays the scene's (one period of the
    // scene's 1 Hz, 1 s, when the scene gives none), so the --set gives it too.
    let frequency = [("robots[fish000].gait.frequency", "1.5"), ("robots[fish000].gait.ramp", "1.0")];
    let mut by_set = load("scenes/p000_three_link_fish.ron", &frequency).unwrap();
    let mut by_handle = load("scenes/p000_three_link_fish.ron", &[]).unwrap();
    let fish = by_handle.robot("fish000").unwrap();
    by_handle.set_gait(fish, GaitParameter::Frequency, 1.5).unwrap();
    by_set.step(2000).unwrap();
    by_handle.step(2000).unwrap();
    assert_eq!(roots(&by_set), roots(&by_handle));
    let bad = by_handle.set_gait(fish, GaitParameter::Frequency, f64::NAN).unwrap_err();
    assert_eq!(bad.to_string(), "robot `fish000`: gait frequency: expected a positive finite number, got NaN");
}

#[test]
fn a_reset_starts_over_and_a_seeded_reset_is_the_same_for_the_same_seed() {
    let mut sim = held();
    let start = roots(&sim);
    sim.hold_load(sim.link(sim.robot("ball").unwrap(), "ball").unwrap(), DVec3::X, DVec3::ZERO).unwrap();
    sim.step(100).unwrap();
    assert_ne!(roots(&sim), start);
    sim.reset().unwrap();
    assert_eq!((sim.steps(), roots(&sim)), (0, start.clone()), "back to the start");
    sim.step(100).unwrap();
    assert_eq!(roots(&sim)[2].linear_velocity.x, 0.0, "the held load went with the reset");

    let scale = Perturbation { position: 0.01, angle: 0.02, velocity: 0.03, ..Perturbation::default() };
    sim.reset_perturbed(7, &scale).unwrap();
    let seven = roots(&sim);
    sim.reset_perturbed(8, &scale).unwrap();
    let eight = roots(&sim);
    sim.reset_perturbed(7, &scale).unwrap();
    assert_eq!(roots(&sim), seven, "seed 7 twice");
    assert_ne!(seven[2], eight[2], "seeds 7 and 8");
    // The mounted arms start where the scene puts them; the free ball within the scales.
    assert_eq!(&seven[..2], &start[..2]);
    let moved = (seven[2].position - start[2].position).abs().max_element();
    let speed = seven[2].linear_velocity.abs().max_element();
    println!("seed 7: ball moved {moved:.5} m, starts at {speed:.5} m/s");
    assert!(moved > 0.0 && moved <= 0.01 + 1e-6, "{moved}");
    assert!(speed > 0.0 && speed <= 0.03 + 1e-6, "{speed}");
    let bad = sim.reset_perturbed(7, &Perturbation { velocity: -1.0, ..scale }).unwrap_err();
    assert!(bad.to_string().starts_with("perturbation velocity:"), "{bad}");
}

#[test]
fn a_divergence_is_an_error_naming_robot_link_step_and_time() {
    let mut sim = load("tests/scenes/diverging.ron", &[]).unwrap();
    let error = sim.step(1000).unwrap_err();
    assert!(matches!(error, SimulationError::Diverged(_)), "{error:?}");
    let message = error.to_string();
    println!("{message}");
    // 8.268 m/s a step passes 50 m/s at step 7 (the scene's comment).
    assert!(message.starts_with("the run diverged: robot `rocket`, link `ball`, step 7, t = 0.007000 s"), "{message}");
    assert_eq!(sim.steps(), 7, "it stopped there");
    assert!(sim.step(1).is_err(), "and stays stopped");
}

#[test]
fn bad_names_buffers_and_values_are_refused_with_what_was_expected() {
    let mut sim = held();
    let unknown = sim.robot("fish").unwrap_err().to_string();
    assert_eq!(unknown, "robot `fish` is not in the scene (there are: motor, servo, ball)");
    let ball = sim.robot("ball").unwrap();
    assert_eq!(sim.joint(ball, "tail").unwrap_err().to_string(), "joint `tail` of robot `ball` is not in the scene");
    let mut short = [LinkState::default(); 2];
    assert_eq!(
        sim.read_roots(&mut short).unwrap_err().to_string(),
        "root states: the buffer holds 2 entries, expected 3"
    );
    let motor = sim.robot("motor").unwrap();
    let drive = sim.joint(motor, "drive").unwrap();
    assert_eq!(
        sim.hold_joint_torque(drive, f64::INFINITY).unwrap_err().to_string(),
        "joint `drive` of robot `motor`: torque: expected a finite number, got inf"
    );
    assert!(sim.set_gait(motor, GaitParameter::Frequency, 1.0).unwrap_err().to_string().contains("has no gait"));
    let bad_set = load("tests/scenes/held_commands.ron", &[("dt", "-1.0")]).unwrap_err();
    println!("{bad_set}");
    assert!(matches!(bad_set, SimulationError::Scene(_)), "{bad_set:?}");
}

#[test]
fn the_summary_read_into_a_buffer_is_the_engines() {
    let mut sim =
        load("scenes/p000_three_link_fish.ron", &[("robots[fish000].metrics.settling", "2.0"), ("duration", "5.0")])
            .unwrap();
    sim.run_through().unwrap();
    let fish = sim.robot("fish000").unwrap();
    let mut summary = RobotSummary::default();
    sim.read_summary(fish, &mut summary);
    assert_eq!(summary, sim.summaries()[0]);
    assert!(summary.cycles > 0 && summary.forward_speed > 0.0, "{summary:?}");
}

#[test]
fn a_perturbed_reset_bends_and_turns_the_joints_and_sets_a_planar_root_moving() {
    // Gymnasium's Swimmer (the Python package's scene): a planar root and two hinges.
    let path = crate::support::root().join("python/py/nekton_sim/scenes/swimmer_mujoco.ron");
    let mut sim = Simulation::load(&path.to_string_lossy(), &nekton::registry(), &[]).unwrap();
    let scale =
        Perturbation { velocity: 0.05, joint_angle: 0.1, joint_rate: 0.2, turn_rate: 0.3, ..Perturbation::default() };
    sim.reset_perturbed(3, &scale).unwrap();
    let state = |sim: &Simulation| {
        let links: Vec<_> = ["torso", "mid", "back"].iter().map(|l| sim.link_state("swimmer", l).unwrap()).collect();
        let joints: Vec<_> =
            ["motor1_rot", "motor2_rot"].iter().map(|j| sim.joint_state("swimmer", j).unwrap()).collect();
        (links, joints)
    };
    let (links, joints) = state(&sim);
    let yaw = |l: &nekton::core::LinkState| f64::from(l.rotation.to_euler(glam::EulerRot::ZYX).0);
    for (k, joint) in joints.iter().enumerate() {
        println!("joint {k}: angle {:.5} rad, rate {:.5} rad/s", joint.angle, joint.rate);
        assert!(joint.angle != 0.0 && joint.angle.abs() <= 0.1, "{joint:?}");
        assert!(joint.rate != 0.0 && joint.rate.abs() <= 0.2, "{joint:?}");
        // The links are where the angles put them: each child turned by its joint from its parent.
        let bend = yaw(&links[k + 1]) - yaw(&links[k]);
        assert!((bend - joint.angle).abs() < 1e-6, "joint {k}: links {bend}, joint {}", joint.angle);
    }
    // The planar rates are those of the mount's point, the torso frame 1 m behind the torso's
    // centre (`mount_anchor`): v_a = v - w x r, r the centre's offset from it.
    let (w, r) = (links[0].angular_velocity.as_dvec3(), links[0].rotation.as_dquat() * glam::DVec3::X);
    let v = links[0].linear_velocity.as_dvec3() - w.cross(r);
    let w = w.z;
    println!("root: v = ({:.5}, {:.5}) m/s at the mount's point, turn {w:.5} rad/s", v.x, v.y);
    assert!(v.x != 0.0 && v.x.abs() <= 0.05 + 1e-6 && v.y.abs() <= 0.05 + 1e-6 && v.z.abs() < 1e-9, "{v}");
    assert!(w != 0.0 && w.abs() <= 0.3 + 1e-6, "{w}");
    sim.step(10).unwrap();
    let moved = state(&sim);
    sim.reset_perturbed(3, &scale).unwrap();
    sim.step(10).unwrap();
    assert_eq!(state(&sim), moved, "seed 3 twice, bit for bit");
    let bad = sim.reset_perturbed(3, &Perturbation { joint_angle: 2.0, ..scale }).unwrap_err();
    assert!(bad.to_string().starts_with("perturbation joint angle:"), "{bad}");
}
