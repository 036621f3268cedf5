//! The minimisers on the standard test functions, each with its known minimum (Jamil and Yang,
//! "A literature survey of benchmark functions for global optimisation problems", 2013): sphere
//! and Rosenbrock (minimum 0 at the origin and at (1, ..., 1)), Rastrigin (0 at the origin, with
//! a local minimum near every point of the integer grid), within a stated budget and tolerance.

#![allow(clippy::print_stdout)] // each test prints what it reached

use nekton_calibrate::{Bounds, Fit, Method, Settings, minimise};

fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum()
}

fn rosenbrock(x: &[f64]) -> f64 {
    x.windows(2).map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2)).sum()
}

fn rastrigin(x: &[f64]) -> f64 {
    10.0 * x.len() as f64 + x.iter().map(|v| v * v - 10.0 * (2.0 * std::f64::consts::PI * v).cos()).sum::<f64>()
}

fn boxed(n: usize, lo: f64, hi: f64) -> Bounds {
    Bounds::new(vec![lo; n], vec![hi; n]).expect("valid bounds")
}

fn settings(method: Method, budget: usize, seed: u64) -> Settings {
    Settings { method, budget, seed, target: Some(1e-12) }
}

fn report(name: &str, fit: &Fit) {
    println!("{name}: f = {:.3e} after {} evaluations at {:?}", fit.value, fit.evaluations, fit.x);
}

#[test]
fn cma_es_reaches_the_sphere_and_rosenbrock_minima() {
    let cma = Method::CmaEs { step: 0.3 };
    let fit =
        minimise(sphere, &boxed(5, -5.0, 5.0), &[3.0, -2.0, 4.0, 1.0, -4.0], &settings(cma, 6000, 1)).expect("runs");
    report("sphere 5-D", &fit);
    assert!(fit.value <= 1e-10 && fit.x.iter().all(|v| v.abs() < 1e-4) && fit.evaluations <= 6000, "{fit:?}");
    let fit =
        minimise(rosenbrock, &boxed(4, -2.0, 2.0), &[-1.2, 1.0, -1.2, 1.0], &settings(cma, 20_000, 1)).expect("runs");
    report("Rosenbrock 4-D", &fit);
    assert!(fit.value <= 1e-8 && fit.x.iter().all(|v| (v - 1.0).abs() < 1e-3) && fit.evaluations <= 20_000, "{fit:?}");
}

#[test]
fn cma_es_with_restarts_finds_rastrigins_global_minimum_from_every_seed() {
    // Five seeds, so that one lucky draw proves nothing.
    for seed in 1..=5 {
        let fit =
            minimise(rastrigin, &boxed(2, -5.12, 5.12), &[3.0, 3.0], &settings(Method::CmaEsRestarts, 30_000, seed))
                .expect("runs");
        report(&format!("Rastrigin 2-D, seed {seed}"), &fit);
        assert!(
            fit.value <= 1e-8 && fit.x.iter().all(|v| v.abs() < 1e-4) && fit.evaluations <= 30_000,
            "seed {seed}: {fit:?}"
        );
    }
}

#[test]
fn nelder_mead_reaches_the_sphere_and_rosenbrock_minima() {
    let fit = minimise(sphere, &boxed(3, -5.0, 5.0), &[3.0, -2.0, 4.0], &settings(Method::NelderMead, 4000, 0))
        .expect("runs");
    report("Nelder-Mead sphere 3-D", &fit);
    assert!(fit.value <= 1e-10, "{fit:?}");
    let fit =
        minimise(rosenbrock, &boxed(2, -2.0, 2.0), &[-1.2, 1.0], &settings(Method::NelderMead, 4000, 0)).expect("runs");
    report("Nelder-Mead Rosenbrock 2-D", &fit);
    assert!(fit.value <= 1e-8 && fit.x.iter().all(|v| (v - 1.0).abs() < 1e-3), "{fit:?}");
}

#[test]
fn the_same_seed_gives_the_same_fit_bit_for_bit_on_one_core_or_two() {
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("a pool");
        pool.install(|| {
            minimise(rastrigin, &boxed(3, -5.12, 5.12), &[1.0, 2.0, -3.0], &settings(Method::CmaEsRestarts, 5000, 7))
                .expect("runs")
        })
    };
    let (one, two, again) = (run(1), run(2), run(2));
    assert_eq!(
        one.x.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        two.x.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    assert_eq!((one.value.to_bits(), one.evaluations), (two.value.to_bits(), two.evaluations));
    assert_eq!(two, again);
}

#[test]
fn every_point_the_objective_sees_is_inside_the_bounds() {
    let bounds = boxed(2, 1.0, 2.0);
    let outside = std::sync::atomic::AtomicUsize::new(0);
    // The minimum of the unbounded function (at 0) is outside: the fit stops at the corner.
    let f = |x: &[f64]| {
        if x.iter().any(|v| !(1.0..=2.0).contains(v)) {
            outside.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        }
        sphere(x)
    };
    let fit = minimise(f, &bounds, &[1.5, 1.5], &settings(Method::CmaEs { step: 0.5 }, 3000, 3)).expect("runs");
    assert_eq!(outside.load(std::sync::atomic::Ordering::Relaxed), 0);
    assert!((fit.value - 2.0).abs() < 1e-6, "{fit:?}");
}

#[test]
fn a_start_outside_the_bounds_or_a_zero_budget_is_refused() {
    let cma = Method::CmaEs { step: 0.3 };
    assert!(minimise(sphere, &boxed(2, 0.0, 1.0), &[2.0, 0.5], &settings(cma, 100, 0)).is_err());
    assert!(minimise(sphere, &boxed(2, 0.0, 1.0), &[0.5, 0.5], &settings(cma, 0, 0)).is_err());
    assert!(minimise(sphere, &boxed(2, 0.0, 1.0), &[0.5, 0.5], &settings(Method::CmaEs { step: 0.0 }, 10, 0)).is_err());
}
