//! Energy accounted for: in ideal fluid (no drag), whatever the servos and loads put into a robot
//! is its kinetic energy, body and fluid; with drag on, the drag's dissipation enters the balance
//! too. The balance is the step's: it closes to the step's error, which shrinks with the step.

use crate::support::scene_text;
use nekton::core::{Engine, ForceModelId};

/// The kinetic energy of a robot's links, body and fluid:
/// 1/2 sum (m v^2 + v_b . M11 v_b + w_b . (I + M22) w_b), with `M11`, `M22` the links' diagonal
/// added-mass matrices (ellipsoids: no coupling `M12`) and `v_b`, `w_b` in each link's frame.
fn kinetic_energy(e: &Engine, robot: &str) -> f64 {
    let mut energy = 0.0;
    for r in e.link_reports().into_iter().filter(|r| r.robot == robot) {
        let s = e.link_state(robot, &r.link).expect("link");
        let rotation = s.rotation_f64();
        let (v, w) =
            (rotation.conjugate() * s.linear_velocity.as_dvec3(), rotation.conjugate() * s.angular_velocity.as_dvec3());
        energy += 0.5
            * (r.mass * v.length_squared()
                + v.dot(r.added_mass.translational * v)
                + w.dot((r.inertia + r.added_mass.rotational) * w));
    }
    energy
}

/// One run's account, J: the change of kinetic energy, the servos' work `sum tau qd dt` (each
/// step's torque at the step's mean rate), the drag's work (each link's recorded drag wrench at
/// the step's mean velocity), and the servos' gross work `sum |tau qd| dt`, the scale.
struct Account {
    change: f64,
    servos: f64,
    drag: f64,
    gross: f64,
}

impl Account {
    /// What the balance leaves unaccounted for, as a share of the gross work.
    fn residual(&self) -> f64 {
        (self.change - self.servos - self.drag) / self.gross
    }
}

/// Runs `scene` (its text) for `seconds` at step `dt`, from `settle` s on, accounting as it goes.
fn account(text: &str, dt: f64, settle: f64, seconds: f64) -> Account {
    let text = text.replacen("dt: 0.001,", &format!("dt: {dt:e},"), 1);
    let loaded = scene_text("energy.ron", &text).expect("loads");
    let mut e = loaded.build_engine().expect("builds");
    let joints: Vec<String> = e.robot_reports()[0].joints.iter().map(|j| j.name.clone()).collect();
    let links: Vec<String> = e.link_reports().into_iter().map(|r| r.link).collect();
    for _ in 0..(settle / dt).round() as u64 {
        e.step().expect("steps");
    }
    let start = kinetic_energy(&e, "chain");
    let (mut servos, mut drag, mut gross) = (0.0, 0.0, 0.0);
    let rates =
        |e: &Engine| -> Vec<f64> { joints.iter().map(|j| e.joint_state("chain", j).expect("joint").rate).collect() };
    let velocities = |e: &Engine| -> Vec<(glam::DVec3, glam::DVec3)> {
        links
            .iter()
            .map(|l| {
                let s = e.link_state("chain", l).expect("link");
                (s.linear_velocity.as_dvec3(), s.angular_velocity.as_dvec3())
            })
            .collect()
    };
    let (mut before, mut moving) = (rates(&e), velocities(&e));
    for _ in 0..(seconds / dt).round() as u64 {
        e.step().expect("steps");
        let (after, moved) = (rates(&e), velocities(&e));
        for (k, j) in joints.iter().enumerate() {
            let power = e.joint_state("chain", j).expect("joint").torque * 0.5 * (before[k] + after[k]);
            servos += power * dt;
            gross += power.abs() * dt;
        }
        for (k, l) in links.iter().enumerate() {
            let w = e.link_wrench("chain", l).expect("wrench").of(ForceModelId::DRAG);
            let (v, omega) = (0.5 * (moving[k].0 + moved[k].0), 0.5 * (moving[k].1 + moved[k].1));
            drag += (w.force.dot(v) + w.torque.dot(omega)) * dt;
        }
        (before, moving) = (after, moved);
    }
    Account { change: kinetic_energy(&e, "chain") - start, servos, drag, gross }
}

/// The shipped scene, its links given drag (the demo swimmer's coefficients) or not, its root fixed
/// or free, its servos' damping scaled.
fn variant(drag: bool, fixed: bool, damping: f64) -> String {
    let mut text = crate::support::text("tests/scenes/servoed_chain_ideal.ron");
    if drag {
        for mass in ["0.150796)", "0.0784142)", "0.0316673)", "0.0100531)"] {
            let with = format!("{}, drag: [Quadratic(cd: (0.05, 1.0, 1.0))])", &mass[..mass.len() - 1]);
            text = text.replacen(mass, &with, 1);
        }
    }
    if fixed {
        text =
            text.replacen("pose: (position: (0.0, 0.0, 0.5)),", "pose: (position: (0.0, 0.0, 0.5)), mount: Fixed,", 1);
    }
    text.replace("damping: 0.02,", &format!("damping: {},", 0.02 * damping))
}

/// The account of one variant at `dt`, printed: 0.5 s of settling, then three gait cycles.
fn printed(what: &str, text: &str, dt: f64) -> f64 {
    let a = account(text, dt, 0.5, 1.5);
    println!(
        "{what}, dt {dt:e}: kinetic energy {:+.6e} J, servo work {:+.6e} J, drag work {:+.6e} J (gross servo work \
         {:.4e} J): unaccounted {:+.3e} of the gross",
        a.change,
        a.servos,
        a.drag,
        a.gross,
        a.residual()
    );
    a.residual()
}

#[test]
fn on_a_fixed_base_the_servos_and_the_drag_account_for_the_energy_to_first_order_in_dt() {
    // The chain's head held: with a first-order step (rapier's semi-implicit Euler, the servos'
    // backward Euler) what the balance leaves over must halve with the step. Measured: 2.1e-5,
    // 1.4e-5, 8.3e-6 of the gross servo work in ideal fluid, 1.15e-4, 5.9e-5, 3.1e-5 with drag.
    for drag in [false, true] {
        let text = variant(drag, true, 1.0);
        let what = if drag { "fixed base, drag" } else { "fixed base, ideal fluid" };
        let residuals: Vec<f64> = [1e-3, 5e-4, 2.5e-4].iter().map(|&dt| printed(what, &text, dt)).collect();
        assert!(residuals[0].abs() < 1e-3, "{what}: {residuals:?} of the gross work unaccounted at 1 ms");
        for pair in residuals.windows(2) {
            assert!(pair[1].abs() <= 0.75 * pair[0].abs(), "{what}: halving the step does not shrink {residuals:?}");
        }
    }
}

#[test]
fn a_free_servoed_chain_gains_the_servos_work_less_the_drags_and_loses_nothing_to_its_damping() {
    // Free, the balance closes at 1 and 0.5 ms within 1e-3 of the gross servo work, in ideal fluid
    // and with drag, and with the servos' damping ten times the scene's: what the damper takes is
    // in the servos' work (its torque times the rate), not lost beside it. Below 0.5 ms the
    // unaccounted share stops shrinking (1e-3 at 0.25 ms, in no order; docs/physics.md 2.8).
    for (drag, damping) in [(false, 1.0), (true, 1.0), (false, 10.0)] {
        let text = variant(drag, false, damping);
        let what = format!("free, {}, damping x{damping}", if drag { "drag" } else { "ideal fluid" });
        for dt in [1e-3, 5e-4] {
            let residual = printed(&what, &text, dt);
            assert!(residual.abs() < 1e-3, "{what}: {residual} of the gross work unaccounted at dt {dt}");
        }
    }
}
