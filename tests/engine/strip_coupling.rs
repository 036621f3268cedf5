//! Issue 9, section 2: Lighthill's lateral added mass on a tapered link carries its force-moment
//! coupling `M12` into the joint-space solve, and the recorded added-mass wrench has its torque.

use crate::support::{assert_close, engine, steps};
use glam::DVec3;
use nekton::core::{Engine, ForceModelId};

/// The link's recorded added-mass force and torque, in its body frame.
fn body_wrench(e: &Engine) -> (DVec3, DVec3) {
    let wrench = e.link_wrench("tail", "blade").expect("blade").of(ForceModelId::ADDED_MASS);
    let back = e.link_state("tail", "blade").expect("blade").rotation_f64().conjugate();
    (back * wrench.force, back * wrench.torque)
}

#[test]
fn a_tapered_link_turns_with_its_coupled_added_inertia_and_records_its_moment() {
    // tests/scenes/tapered_link_on_hinge.ron, worked by hand in the scene: M_y = 0.6492625 kg,
    // S_y = 0.02513274 kg m, I_z = 2.387610e-3 kg m^2, the hinge b = 0.1 m ahead of the centre;
    // J = 5.187854e-3 kg m^2 about the hinge, so 5.187854e-2 N m turns it at 10 rad/s^2 (without
    // the coupling, 5.08 rad/s^2).
    //
    // What the water does beyond rapier's own inertia (the recorded `added_mass` model: the rest
    // M11 and the coupling M12; I_z is in rapier's inertia), in the link's frame, with the
    // centre's velocity v = (0, -b Omega, 0): the impulse P = M11 v + M12 omega =
    // (0, Omega (S_y - M_y b), 0), constant in the body frame, so F = -dP/dt - omega x P =
    // (Omega^2 k, -alpha k, 0) with k = S_y - M_y b = -0.03979351 kg m; the angular impulse of the
    // coupling L = M12^T v = (0, 0, -S_y b Omega), so T = -dL/dt = (0, 0, S_y b alpha); Kirchhoff's
    // -v x P is zero (v is along P).
    let mut e = engine("tests/scenes/tapered_link_on_hinge.ron");
    let report = e.link_reports().into_iter().find(|r| r.link == "blade").expect("blade");
    let m = report.added_mass;
    assert_close("M_y", m.translational.y, 0.649_262_5, 1e-6);
    assert_close("I_z", m.rotational.z, 2.387_610e-3, 1e-6);
    // M12[y][z] = S_y (yaw makes sway impulse), and nothing else.
    assert_close("S_y", m.coupling.col(2).y, 0.025_132_74, 1e-6);
    assert!(
        (m.coupling - glam::DMat3::from_cols(DVec3::ZERO, DVec3::ZERO, DVec3::new(0.0, m.coupling.col(2).y, 0.0)))
            .abs_diff_eq(glam::DMat3::ZERO, 1e-15)
    );
    steps(&mut e, 250);
    let rate = e.joint_state("tail", "mount").expect("the hinge").rate;
    // Omega = alpha t = 2.5 rad/s at 0.25 s.
    assert_close("rate at 0.25 s", rate, 2.5, 0.005);
    let (force, torque) = body_wrench(&e);
    println!("spinning up at {rate:.5} rad/s: force {force:.5} N, torque {torque:.5} N m");
    // Omega^2 k = -0.2487094 N; -alpha k = 0.3979351 N; S_y b alpha = 0.02513274 N m.
    assert_close("force along the link while spinning up", force.x, -0.248_709_4, 0.01);
    assert_close("force across the link while spinning up", force.y, 0.397_935_1, 0.01);
    assert_close("coupling torque while spinning up", torque.z, 0.025_132_74, 0.01);
    assert!(force.z.abs() < 1e-6 && torque.x.abs() < 1e-6 && torque.y.abs() < 1e-6, "{force} {torque}");

    steps(&mut e, 500);
    let rate = e.joint_state("tail", "mount").expect("the hinge").rate;
    assert_close("coasting rate", rate, 5.0, 0.005);
    let (force, torque) = body_wrench(&e);
    println!("coasting at {rate:.5} rad/s: force {force:.5} N, torque {torque:.5} N m");
    // Omega^2 k = 25 * -0.03979351 = -0.9948377 N along the link; nothing across, no torque.
    assert_close("force along the link while coasting", force.x, -0.994_837_7, 0.01);
    assert!(force.y.abs() < 5e-3 && torque.length() < 5e-4, "coasting: force {force}, torque {torque}");
}
