//! NSGA-II with paper 004's settings (80 members, 50 generations, crossover 0.8, Pareto fraction
//! 0.4) on ZDT1 (E. Zitzler, K. Deb, L. Thiele, "Comparison of multiobjective evolutionary
//! algorithms: empirical results", Evolutionary Computation 8, 2000): `f1 = x1`,
//! `g = 1 + 9 sum_{i >= 2} x_i / (n - 1)`, `f2 = g (1 - sqrt(f1 / g))` on `[0, 1]^n`, whose
//! Pareto front is `g = 1`, `f2 = 1 - sqrt(f1)` for `f1` in [0, 1].

#![allow(clippy::print_stdout)] // the test prints the front it reached

use nekton_calibrate::{Bounds, GaSettings, pareto_front};

fn zdt1(x: &[f64]) -> Vec<f64> {
    let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (x.len() - 1) as f64;
    vec![x[0], g * (1.0 - (x[0] / g).sqrt())]
}

#[test]
fn nsga2_with_the_papers_settings_reaches_and_spans_the_zdt1_front() {
    let bounds = Bounds::new(vec![0.0; 5], vec![1.0; 5]).expect("valid");
    // Three seeds, so that one lucky draw proves nothing.
    for seed in 1..=3 {
        let (front, evaluations) =
            pareto_front(zdt1, &bounds, None, &GaSettings { seed, ..GaSettings::default() }).expect("runs");
        let worst = front.iter().map(|m| m.objectives[1] - (1.0 - m.objectives[0].sqrt())).fold(0.0, f64::max);
        let gap = front.windows(2).map(|w| w[1].objectives[0] - w[0].objectives[0]).fold(0.0, f64::max);
        let (lo, hi) = (front[0].objectives[0], front[front.len() - 1].objectives[0]);
        println!(
            "seed {seed}: {} members on the front after {evaluations} evaluations: f2 at most {worst:.4} above the true front, f1 from {lo:.3} to {hi:.3}, widest gap {gap:.3}",
            front.len()
        );
        assert_eq!(evaluations, 80 * 51);
        // Within 0.1 of the true front everywhere, a hundredth of f2's range over random points
        // (0 to about 10), spanning it (f1 from below 0.05 to above 0.95) without a gap wider than
        // a tenth. (The paper's 4080 evaluations do not take every seed within 0.05: seed 3
        // reaches 0.054; docs/calibration.md gives the three seeds' distances.)
        assert!(worst <= 0.1, "{worst}");
        assert!(lo <= 0.05 && hi >= 0.95 && gap <= 0.1, "{lo} {hi} {gap}");
        assert!(front.len() >= 10, "{} members", front.len());
    }
}

#[test]
fn the_same_seed_gives_the_same_front() {
    let bounds = Bounds::new(vec![0.0; 3], vec![1.0; 3]).expect("valid");
    let settings = GaSettings { population: 20, generations: 10, seed: 9, ..GaSettings::default() };
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a pool")
            .install(|| pareto_front(zdt1, &bounds, None, &settings).expect("runs"))
    };
    assert_eq!(run(1), run(2));
    let odd = GaSettings { population: 7, ..settings };
    assert!(pareto_front(zdt1, &bounds, None, &odd).is_err());
}
