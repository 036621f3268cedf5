//! Paper 000's three-link carangiform fish (scenes/p000_three_link_fish.ron): docs/validation.md C1, C2,
//! B1 and B2, with the scene's one set of coefficients for the whole sweep.

use crate::support::{relative_error, scene};
use nekton::core::{Gait, RobotSummary};
use nekton::gait::{BodyWave, Fitting, mean_errors};

/// The fish's summary at tail-beat frequency `f` (the scene's gait with its frequency replaced).
fn swim_at(f: f64) -> RobotSummary {
    let mut loaded = scene("scenes/p000_three_link_fish.ron");
    let Some(Gait::BodyWave { wave, .. }) = &mut loaded.robots[0].gait else { panic!("a body-wave gait") };
    wave.frequency = f;
    let mut engine = loaded.build_engine().expect("builds");
    for _ in 0..(loaded.duration / loaded.settings.dt).round() as u64 {
        engine.step().expect("no divergence");
    }
    engine.summaries().remove(0)
}

#[test]
fn c1_b1_b2_steady_speed_against_tail_beat_frequency() {
    // C1 (paper 000, Table 3, after link optimisation): 0.17 / 0.25 / 0.32 m/s at 0.5 / 1.0 /
    // 1.5 Hz; band +-50 % at 1.0 Hz, the others reported. B1: the fish swims with A/L in
    // [0.1, 0.3] (the case's precondition, asserted first so that B1 is checked at every
    // frequency), and then St is in [0.2, 0.4]. B2: speed rises monotonically with frequency.
    let paper = [(0.5, Some(0.17)), (0.75, None), (1.0, Some(0.25)), (1.25, None), (1.5, Some(0.32))];
    let mut speeds = Vec::new();
    for (f, expected) in paper {
        let s = swim_at(f);
        let (st, al) = (s.strouhal.expect("cycles"), s.amplitude_ratio.expect("cycles"));
        match expected {
            Some(u) => println!(
                "C1 f = {f} Hz: U = {:.4} m/s, paper {u} m/s, error {:+.1} %; St = {st:.3}, A/L = {al:.3}",
                s.forward_speed,
                100.0 * (s.forward_speed - u) / u
            ),
            None => println!("B2 f = {f} Hz: U = {:.4} m/s; St = {st:.3}, A/L = {al:.3}", s.forward_speed),
        }
        assert!(s.cycles >= 5, "whole cycles counted: {}", s.cycles);
        assert!((0.1..=0.3).contains(&al), "B1's precondition at {f} Hz: A/L = {al} outside [0.1, 0.3]");
        assert!((0.2..=0.4).contains(&st), "B1 at {f} Hz: St = {st} with A/L = {al}");
        speeds.push(s.forward_speed);
    }
    assert!(relative_error(speeds[2], 0.25) <= 0.5, "C1 at 1.0 Hz: {} m/s against 0.25 m/s +- 50 %", speeds[2]);
    assert!(speeds.windows(2).all(|w| w[1] > w[0]), "B2: speed rises with frequency: {speeds:?}");
}

#[test]
fn c2_rigid_body_fitting_errs_less_than_curve_fitting_for_one_to_four_links() {
    // C2 (paper 000, Table 4): for 1 to 4 links, the rigid-body method's linear and square
    // errors are lower than curve fitting's. The wave is the scene's; the link-length ratios are
    // Table 4's (1; 1:0.5; 1:0.75:0.5; 1:0.8:0.4:0.2) scaled to the scene's 0.2 m oscillating part.
    let loaded = scene("scenes/p000_three_link_fish.ron");
    let Some(Gait::BodyWave { wave, .. }) = &loaded.robots[0].gait else { panic!("a body-wave gait") };
    let wave: BodyWave = *wave;
    for ratios in [vec![1.0], vec![1.0, 0.5], vec![1.0, 0.75, 0.5], vec![1.0, 0.8, 0.4, 0.2]] {
        let total: f64 = ratios.iter().sum();
        let lengths: Vec<f64> = ratios.iter().map(|r| 0.2 * r / total).collect();
        let (lc, sc) = mean_errors(&wave, &lengths, Fitting::Curve, 64);
        let (lr, sr) = mean_errors(&wave, &lengths, Fitting::RigidBody, 64);
        println!(
            "C2 {} links: linear error {lc:.3e} (curve) / {lr:.3e} (rigid body); square {sc:.3e} / {sr:.3e} (m^2, m^3)",
            ratios.len()
        );
        assert!(lr < lc, "{} links: rigid-body linear error {lr} not below curve fitting's {lc}", ratios.len());
        assert!(sr < sc, "{} links: rigid-body square error {sr} not below curve fitting's {sc}", ratios.len());
    }
}
