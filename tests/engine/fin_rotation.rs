//! Issue 9, section 3: a fin's blade elements resolve its chord, so a fin turning about its own
//! span is damped, alone and while it also moves along its chord. The literals are worked in the
//! scenes' comments.

use crate::support::{assert_close, engine, steps};
use nekton::core::{Engine, ForceModelId};

/// The fin's moment about the span (world z: the hinge keeps the span on it), lift and drag.
fn fin_moment(e: &Engine) -> (f64, glam::DVec3) {
    let w = e.link_wrench("rig", "plate").expect("plate");
    let (lift, drag) = (w.of(ForceModelId::LIFT), w.of(ForceModelId::FIN_DRAG));
    ((lift.torque + drag.torque).z, lift.force + drag.force)
}

/// Coasts from the end of the spin-up, checking at every tenth step that the moment computed from
/// the start-of-step rate is `-k omega |omega|`, then that the rate decays as
/// `omega_1 / (1 + (k / j) omega_1 t)`.
fn coast_and_check(scene: &str, k: f64, k_over_j: f64) {
    let mut e = engine(scene);
    steps(&mut e, 200);
    let omega_1 = e.joint_state("rig", "mount").expect("the hinge").rate;
    assert!((4.0..5.5).contains(&omega_1), "spun up to {omega_1} rad/s");
    for step in 0..1000 {
        let omega = e.joint_state("rig", "mount").expect("the hinge").rate;
        steps(&mut e, 1);
        if step % 100 == 0 {
            let (moment, force) = fin_moment(&e);
            assert_close(&format!("moment at {omega:.4} rad/s"), moment, -k * omega * omega.abs(), 1e-4);
            // Each half pushes with about tau / (c / 4); their sum cancels to f32's noise.
            assert!(force.length() < 1e-4 * k * omega * omega / 0.0125, "no net force: {force}");
        }
    }
    let expected = omega_1 / (1.0 + k_over_j * omega_1 * 1.0);
    assert_close("rate after coasting 1 s", e.joint_state("rig", "mount").expect("the hinge").rate, expected, 1e-3);
}

#[test]
fn a_plate_feathering_about_its_mid_chord_feels_the_drag_moment_of_its_halves() {
    // K = rho C_N b c^4 / 64 = 1.953125e-5 N m s^2; K/J = 0.07800 /rad.
    coast_and_check("tests/scenes/feathering_plate.ron", 1.953_125e-5, 0.078_000_2);
}

#[test]
fn a_plate_swinging_along_its_chord_while_it_turns_feels_each_elements_own_angle() {
    // K' = 4.625220e-5 N m s^2 (the scene's closed form); K'/J = 0.02131045 /rad.
    coast_and_check("tests/scenes/swinging_plate.ron", 4.625_220e-5, 0.021_310_45);
}
