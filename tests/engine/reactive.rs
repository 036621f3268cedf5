//! docs/validation.md A9: Lighthill's thrust on a towed body with prescribed motion, through
//! scenes/a9_lighthill_towed.ron, and on a towing rig through scenes/a9_lighthill_towed_rig.ron.

use crate::support::{assert_close, engine};
use nekton::core::ForceModelId;

#[test]
fn a9_towed_body_thrust_power_and_efficiency() {
    // docs/validation.md A9: mean thrust 0.01488 N, mean power 0.005953 W, Froude efficiency 0.75; 5 %.
    // Thrust: the time-mean forward component of the summed reactive force (each link's added-mass
    // force on the known motion, plus the trailing-edge force); power: the mean rate of work of
    // the body on the water in the frame of the tow, -<sum F . (v - U e_x) + tau . omega>.
    let mut e = engine("scenes/a9_lighthill_towed.ron");
    let names: Vec<String> = e.link_reports().into_iter().map(|r| r.link).collect();
    let (u, dt) = (0.3, e.dt());
    let settle = (0.5 / dt).round() as u64; // one cycle
    let cycles = (1.5 / dt).round() as u64; // three cycles
    for _ in 0..settle {
        e.step().expect("prescribed motion does not diverge");
    }
    let (mut thrust, mut power) = (0.0, 0.0);
    for _ in 0..cycles {
        let states: Vec<_> = names.iter().map(|n| e.link_state("towed", n).expect("link")).collect();
        e.step().expect("steps");
        for (name, state) in names.iter().zip(&states) {
            let w = e.link_wrench("towed", name).expect("link");
            let reactive = w.of(ForceModelId::ADDED_MASS) + w.of(ForceModelId::REACTIVE);
            let v = state.linear_velocity.as_dvec3() - glam::DVec3::new(u, 0.0, 0.0);
            thrust += reactive.force.x;
            power -= reactive.force.dot(v) + reactive.torque.dot(state.angular_velocity.as_dvec3());
        }
    }
    let (thrust, power) = (thrust / cycles as f64, power / cycles as f64);
    assert_close("A9 mean thrust", thrust, 0.01488, 0.05);
    assert_close("A9 mean power", power, 0.005953, 0.05);
    assert_close("A9 Froude efficiency", u * thrust / power, 0.75, 0.05);
}

/// Means over the rig's three cycles after one of settling.
struct RigMeans {
    thrust: f64,
    power: f64,
    tow: f64,
    worst_sway_lag: f64,
    /// The run summary's tow force.
    summary_tow: Option<f64>,
}

/// Runs the rig of scenes/a9_lighthill_towed_rig.ron (robot `rig`, links l1..l40, joints
/// j1..j39, towed at 0.3 m/s, period 0.5 s) and takes its means: thrust and power of the water's
/// forces (added mass and trailing edge), the tow force, and the carriage's worst lag behind its
/// sway target. Each step's power is taken with the step's mean velocity `(v_0 + v_1) / 2`.
fn run_rig(mut e: nekton::core::Engine) -> RigMeans {
    let names: Vec<String> = (1..=40).map(|i| format!("l{i}")).collect();
    let (u, dt) = (glam::DVec3::new(0.3, 0.0, 0.0), e.dt());
    let settle = (0.5 / dt).round() as u64;
    let cycles = (1.5 / dt).round() as u64;
    for _ in 0..settle {
        e.step().expect("the rig does not diverge");
    }
    let links =
        |e: &nekton::core::Engine| -> Vec<_> { names.iter().map(|n| e.link_state("rig", n).expect("link")).collect() };
    let mean = |a: glam::Vec3, b: glam::Vec3| 0.5 * (a + b).as_dvec3();
    let mut m = RigMeans { thrust: 0.0, power: 0.0, tow: 0.0, worst_sway_lag: 0.0, summary_tow: None };
    for _ in 0..cycles {
        let before = links(&e);
        e.step().expect("steps");
        let after = links(&e);
        for (name, (s0, s1)) in names.iter().zip(before.iter().zip(&after)) {
            let w = e.link_wrench("rig", name).expect("link");
            let water = w.of(ForceModelId::ADDED_MASS) + w.of(ForceModelId::REACTIVE);
            let v = mean(s0.linear_velocity, s1.linear_velocity) - u;
            let omega = mean(s0.angular_velocity, s1.angular_velocity);
            m.thrust += water.force.x;
            m.power -= water.force.dot(v) + water.torque.dot(omega);
        }
        let carriage = e.carriage("rig").expect("a towed robot has a carriage");
        m.tow += carriage.tow_force();
        let sway = f64::from(after[0].position.y);
        m.worst_sway_lag = m.worst_sway_lag.max((carriage.target[1] - sway).abs());
    }
    let n = cycles as f64;
    let summary_tow = e.summaries()[0].tow_force;
    RigMeans { thrust: m.thrust / n, power: m.power / n, tow: m.tow / n, summary_tow, ..m }
}

#[test]
fn a9_through_the_free_swimming_path_on_a_towing_rig() {
    // docs/validation.md A9 again (mean thrust 0.01488 N, mean power 0.005953 W), now within the
    // 10 % the towed rig is held to: the links are dynamic, the carriage surges at U and sways
    // and yaws the root with the wave, the joints' servos follow the wave, and the added mass is
    // the implicit one free swimmers get.
    let e = engine("scenes/a9_lighthill_towed_rig.ron");
    let m = run_rig(e);
    println!("A9 rig: worst sway lag {:.3e} m", m.worst_sway_lag);
    assert_close("A9 rig mean thrust", m.thrust, 0.01488, 0.10);
    assert_close("A9 rig mean power", m.power, 0.005953, 0.10);
    // Over whole cycles the body's momentum comes back, so the carriage holds back what the
    // water pushes: the tow force is minus the thrust, up to the step's O(dt) (measured: 0.8 %
    // at dt = 0.5 ms, 0.3 % at 0.25 ms; 1 % allowed).
    assert_close("A9 rig tow force against thrust", -m.tow, m.thrust, 0.01);
    // The carriage follows its sway target to 1 % of the wave's amplitude (H = 0.01 m).
    assert!(m.worst_sway_lag < 1e-4, "sway lag {} m", m.worst_sway_lag);
    // The summary's tow force is the mean over the same three cycles (settling 0.5 s in the scene).
    assert_close("A9 rig summary tow force", m.summary_tow.expect("a towed robot reports it"), m.tow, 1e-6);
}
