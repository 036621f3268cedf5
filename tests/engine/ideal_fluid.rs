//! Issue 9: added mass exact on articulated links and in ideal fluid. Every check runs a scene
//! through the engine and reads back what it did; the invariants are those Kirchhoff's equations
//! guarantee (no force on a body whose fluid impulse stays zero, conserved impulse and energy in
//! ideal fluid).

use crate::support::{assert_close, engine, steps};
use glam::DVec3;
use nekton::core::{Engine, ForceModelId};

/// The impulse of body and fluid, sum of (m I + R M11 R^T) v, and the kinetic energy
/// 1/2 sum (m v^2 + v_b . M11 v_b + w_b . (I + M22) w_b) of a robot's links.
fn impulse_and_energy(e: &Engine, robot: &str) -> (DVec3, f64) {
    let (mut impulse, mut energy) = (DVec3::ZERO, 0.0);
    for r in e.link_reports().into_iter().filter(|r| r.robot == robot) {
        let s = e.link_state(robot, &r.link).expect("link");
        let rotation = s.rotation_f64();
        let (v, w) =
            (rotation.conjugate() * s.linear_velocity.as_dvec3(), rotation.conjugate() * s.angular_velocity.as_dvec3());
        let m11 = r.added_mass.translational;
        impulse += rotation * ((DVec3::splat(r.mass) + m11) * v);
        energy +=
            0.5 * (r.mass * v.length_squared() + v.dot(m11 * v) + w.dot((r.inertia + r.added_mass.rotational) * w));
    }
    (impulse, energy)
}

#[test]
fn a_plate_moving_edge_on_along_a_tilted_hinge_feels_no_added_mass_force() {
    // tests/scenes/tilted_hinge_plate.ron: spun up to 5.0 rad/s (worked by hand in the scene, 1 %),
    // then coasting; its fluid impulse is zero, so the recorded added-mass force must be too
    // (below 1e-5 N; an acceleration form without the hinge circle's velocity product records
    // 0.02706 N).
    let mut e = engine("tests/scenes/tilted_hinge_plate.ron");
    steps(&mut e, 300);
    let rate = e.joint_state("plate", "mount").expect("the hinge").rate;
    assert_close("tilted hinge coasting rate", rate, 5.0, 0.01);
    let mut worst: f64 = 0.0;
    for _ in 0..100 {
        e.step().expect("steps");
        let force = e.link_wrench("plate", "fin").expect("fin").of(ForceModelId::ADDED_MASS).force;
        worst = worst.max(force.length());
    }
    println!("tilted hinge: largest added-mass force while coasting {worst:.3e} N");
    assert!(worst < 1e-5, "an edge-on plate felt {worst} N of added-mass force");
}

/// The largest relative change of a robot's impulse (against the one at `from_step`, relative to
/// its size) and of its kinetic energy, sampled every 100 steps to `until_step`; the energy at the
/// start and end.
fn drift(path: &str, robot: &str, from_step: u64, until_step: u64) -> (f64, f64, f64, f64) {
    let mut e = engine(path);
    steps(&mut e, from_step);
    let (p0, e0) = impulse_and_energy(&e, robot);
    let (mut dp, mut de) = (0.0_f64, 0.0_f64);
    let mut last = e0;
    while e.steps() < until_step {
        steps(&mut e, 100);
        let (p, en) = impulse_and_energy(&e, robot);
        dp = dp.max((p - p0).length() / p0.length());
        de = de.max((en - e0).abs() / e0);
        last = en;
    }
    (dp, de, e0, last)
}

#[test]
fn a_free_chain_in_ideal_fluid_keeps_its_impulse_and_energy() {
    // tests/scenes/free_chain_ideal.ron, from the end of the push over 10 s at dt = 1 ms. The
    // bound, 0.5 % on each, is set by rapier's own step, not by the added mass: the same chain
    // without water (tests/scenes/free_chain_vacuum.ron) keeps them to a few 0.1 % (printed below),
    // since rapier's multibody step is first order and runs in f32.
    let (dp, de, e0, e1) = drift("tests/scenes/free_chain_ideal.ron", "chain", 100, 10_100);
    let (vp, ve, _, _) = drift("tests/scenes/free_chain_vacuum.ron", "chain", 100, 10_100);
    println!("free chain over 10 s: impulse drift {dp:.3e}, energy drift {de:.3e} ({e0:.6e} J -> {e1:.6e} J)");
    println!("the same chain in vacuum: impulse drift {vp:.3e}, energy drift {ve:.3e}");
    assert!(dp < 5e-3 && de < 5e-3, "impulse drift {dp}, energy drift {de}");
}

#[test]
fn a_free_body_in_ideal_fluid_keeps_its_impulse_and_energy() {
    // tests/scenes/free_link_ideal.ron, from the end of the push over 10 s at dt = 1 ms. Its
    // impulse is kept by the impulse form up to f32 round-off (1e-4 bounds it); its energy, which
    // the Munk moment trades between translation and turning, by a step whose error stays
    // bounded rather than growing (0.5 %).
    let (dp, de, e0, e1) = drift("tests/scenes/free_link_ideal.ron", "box", 500, 10_500);
    println!("free link over 10 s: impulse drift {dp:.3e}, energy drift {de:.3e} ({e0:.6e} J -> {e1:.6e} J)");
    assert!(dp < 1e-4 && de < 5e-3, "impulse drift {dp}, energy drift {de}");
}

/// A single link's kinetic energy with its added mass, its impulse and its angular impulse about
/// the origin (body and fluid; the link has no coupling).
fn free_link_invariants(e: &Engine, robot: &str, link: &str) -> (f64, DVec3, DVec3, DVec3) {
    let r = e.link_reports().into_iter().find(|r| r.robot == robot && r.link == link).expect("the link");
    let s = e.link_state(robot, link).expect("the link's state");
    let rotation = s.rotation_f64();
    let (v, w) =
        (rotation.conjugate() * s.linear_velocity.as_dvec3(), rotation.conjugate() * s.angular_velocity.as_dvec3());
    let mass = DVec3::splat(r.mass) + r.added_mass.translational;
    let inertia = r.inertia + r.added_mass.rotational;
    let impulse = rotation * (mass * v);
    let position = s.position.as_dvec3();
    let energy = 0.5 * (v.dot(mass * v) + w.dot(inertia * w));
    (energy, impulse, position.cross(impulse) + rotation * (inertia * w), position)
}

#[test]
fn a_free_ellipsoid_in_ideal_fluid_keeps_its_energy_and_impulses_to_rounding() {
    // tests/scenes/free_ellipsoid_ideal.ron, from the end of the push over 200 s at dt = 1 ms.
    // The midpoint step keeps all three exactly in exact arithmetic; what is left is the
    // rounding of rapier's f32 state, 2e5 roundings of about 6e-8, sqrt(2e5) 6e-8 = 2.7e-5 as a
    // random walk; 1e-4 bounds it (the explicit Munk moment gained 1.4e-4 of the impulse in 20 s).
    // The angular impulse is measured against the size of its terms, |x| |p| + |R L|.
    let mut e = engine("tests/scenes/free_ellipsoid_ideal.ron");
    steps(&mut e, 200);
    let (e0, p0, h0, _) = free_link_invariants(&e, "body", "hull");
    let (mut de, mut dp, mut dh) = (0.0_f64, 0.0_f64, 0.0_f64);
    for _ in 0..200 {
        steps(&mut e, 1000);
        let (energy, p, h, x) = free_link_invariants(&e, "body", "hull");
        de = de.max((energy - e0).abs() / e0);
        dp = dp.max((p - p0).length() / p0.length());
        dh = dh.max((h - h0).length() / (x.length() * p0.length() + h0.length()));
    }
    println!("free ellipsoid over 200 s: energy {de:.3e}, impulse {dp:.3e}, angular impulse {dh:.3e} (of {e0:.6e} J)");
    assert!(de < 1e-4 && dp < 1e-4 && dh < 1e-4, "energy {de:e}, impulse {dp:e}, angular impulse {dh:e}");
}

#[test]
fn a_wave_driven_chain_never_outruns_its_body_wave() {
    // tests/scenes/eel_ideal_fluid.ron: the wave travels at c = f lambda = 1 Hz * 0.54 m =
    // 0.54 m/s (worked in the scene); no whole cycle after settling may average more.
    let mut e = engine("tests/scenes/eel_ideal_fluid.ron");
    steps(&mut e, 20_000);
    let cycles = &e.cycles()[0].1;
    let fastest = cycles.iter().map(|c| c.surge / (c.end - c.start)).fold(f64::NEG_INFINITY, f64::max);
    let summary = &e.summaries()[0];
    println!(
        "eel in ideal fluid: U = {:.4} m/s over {} cycles, fastest cycle {fastest:.4} m/s, wave 0.54 m/s",
        summary.forward_speed, summary.cycles
    );
    assert!(cycles.len() >= 10, "whole cycles: {}", cycles.len());
    assert!(summary.forward_speed > 0.0, "it swims head first");
    assert!(fastest < 0.54, "a cycle at {fastest} m/s outran the 0.54 m/s wave");
}

#[test]
fn fins_unfolding_in_ideal_fluid_keep_the_impulse_and_slow_the_body() {
    // tests/scenes/deploying_fin.ron, worked by hand there: 0.04 N s of impulse, 0.1 m/s with the
    // fins folded, 0.04 / 0.8 = 0.05 m/s once they are out. Fins whose added mass stayed folded
    // would keep 0.1 m/s.
    let mut e = engine("tests/scenes/deploying_fin.ron");
    let lateral = |e: &Engine| {
        let v = |link| e.link_state("pair", link).expect("link").linear_velocity.as_dvec3();
        (v("a"), v("b"))
    };
    for (n, phase, speed) in [(400, "fins folded", 0.1), (1600, "fins out", 0.05)] {
        steps(&mut e, n);
        let (p, _) = impulse_and_energy(&e, "pair");
        assert_close(&format!("impulse, {phase}"), p.y, 0.04, 1e-5);
        let (a, b) = lateral(&e);
        assert_close(&format!("front bar, {phase}"), a.y, speed, 1e-5);
        assert_close(&format!("rear bar, {phase}"), b.y, speed, 1e-5);
        if n == 1600 {
            assert!(a.x.abs() < 1e-7 && b.x.abs() < 1e-7, "the pair moved along its bars: {a:?} {b:?}");
        }
    }
}
