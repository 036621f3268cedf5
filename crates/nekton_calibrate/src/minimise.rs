//! Bounded minimisation: CMA-ES (with or without IPOP restarts) or Nelder-Mead, in the unit cube
//! of the [`Bounds`], seeded and reproducible, on an exact budget of evaluations whose first is
//! the start.

use crate::{Bounds, CalibrateError, Least};
use argmin::core::{CostFunction, Error as ArgminError, Executor};
use argmin::solver::neldermead::NelderMead;
use cmaes::{CMAESOptions, DVector, TerminationReason};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaChaRng;
use rayon::prelude::*;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// How to minimise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// CMA-ES from the start (Hansen 2016, the default parameters: population
    /// `4 + floor(3 ln n)`), its first step `step` in unit coordinates (a third of the box is a
    /// good first step when the start is a guess).
    CmaEs {
        /// First step, unit coordinates.
        step: f64,
    },
    /// CMA-ES restarted from random starts in the box, each restart with twice the population
    /// (IPOP, Auger and Hansen 2005), until the budget or the target: for objectives with many
    /// local minima.
    CmaEsRestarts,
    /// Nelder-Mead (argmin's) from a simplex of the start and the start moved a tenth of the box
    /// along each value.
    NelderMead,
}

/// What to minimise with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// The method.
    pub method: Method,
    /// Most evaluations of the objective, at least 1; the first is the start's. It is never
    /// exceeded: CMA-ES's last generation is cut to what is left (see [`minimise`]), Nelder-Mead
    /// evaluates nothing once it is spent.
    pub budget: usize,
    /// The seed of every random draw (CMA-ES): the same seed, the same fit, bit for bit.
    pub seed: u64,
    /// Stop as soon as the objective is at or below this.
    pub target: Option<f64>,
}

/// The best point found.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    /// The values, within the bounds.
    pub x: Vec<f64>,
    /// The objective there: the least over every evaluation, the start's included, so never
    /// above the start's.
    pub value: f64,
    /// How many times the objective was evaluated (at most the budget).
    pub evaluations: usize,
}

/// Minimises `objective` over `bounds` from `start` (within the bounds). The objective sees only
/// points inside the box; CMA-ES evaluates each generation on all cores (rayon), which changes no
/// bit of the result.
///
/// The start is evaluated first, as one evaluation of the budget, and the fit is the least of all
/// evaluations (a tie to the point of least bits, [`Least`]): a small budget, or a method that
/// wanders off, never reports a fit worse than the start.
///
/// The budget is exact. CMA-ES draws a whole generation at a time, so a generation that does not
/// fit in what is left is cut to its first points in the order drawn (the same on any number of
/// cores). Cutting, rather than refusing a budget that is not one plus whole generations (or one
/// below a generation), keeps the count the user pays for, each evaluation being a scene run:
/// nothing follows the last generation, so the update its missing points would have fed is never
/// used, and what the cut loses is only those points.
///
/// # Errors
/// [`CalibrateError::Start`] for a start outside the bounds, [`CalibrateError::Settings`] for a
/// budget of 0 or a step that is not in (0, 1], [`CalibrateError::Optimiser`] if the optimiser
/// fails or finds no point (an objective that is NaN everywhere it was evaluated).
pub fn minimise<F>(objective: F, bounds: &Bounds, start: &[f64], settings: &Settings) -> Result<Fit, CalibrateError>
where
    F: Fn(&[f64]) -> f64 + Sync,
{
    let u0 = bounds.to_unit(start)?;
    if settings.budget == 0 {
        return Err(CalibrateError::Settings("a budget of at least one evaluation (the start)".to_owned()));
    }
    if let Method::CmaEs { step } = settings.method
        && !(step > 0.0 && step <= 1.0)
    {
        return Err(CalibrateError::Settings(format!("a first step in (0, 1] of the box, got {step}")));
    }
    let evaluations = AtomicUsize::new(0);
    let least = Least::new();
    // Each point in unit coordinates, evaluated in the box; the start is the start as given (the
    // unit map there and back may move it by a rounding).
    let in_box = |u: &[f64]| {
        evaluations.fetch_add(1, Ordering::Relaxed);
        let mut x = Vec::with_capacity(u.len());
        if u == u0.as_slice() {
            x.extend_from_slice(start);
        } else {
            bounds.from_unit(u, &mut x);
        }
        let value = objective(&x);
        least.offer(value, &x, || ());
        value
    };
    let at_start = in_box(u0.as_slice());
    let rest = settings.budget - 1;
    let reached = settings.target.is_some_and(|target| at_start <= target);
    if rest > 0 && !reached {
        match settings.method {
            Method::CmaEs { step } => cma(&in_box, &u0, step, rest, settings)?,
            Method::CmaEsRestarts => restarted(&in_box, bounds.len(), rest, settings)?,
            Method::NelderMead => nelder_mead(&in_box, &u0, at_start, rest, settings)?,
        }
    }
    let (value, x, ()) = least.into_inner().ok_or_else(|| {
        CalibrateError::Optimiser("no point: the objective was NaN wherever it was evaluated".to_owned())
    })?;
    Ok(Fit { x, value, evaluations: evaluations.into_inner() })
}

/// CMA-ES from `u0` on at most `budget` evaluations.
fn cma<G: Fn(&[f64]) -> f64 + Sync>(
    f: &G,
    u0: &[f64],
    step: f64,
    budget: usize,
    s: &Settings,
) -> Result<(), CalibrateError> {
    let mut options = CMAESOptions::new(DVector::from_column_slice(u0), step).seed(s.seed);
    options.fun_target = s.target;
    generations(f, options, budget).map(|_| ())
}

/// How a run of CMA-ES ended.
struct Ended {
    /// The evaluations it made (fewer if a NaN stopped a generation midway).
    evaluations: usize,
    /// Why the `cmaes` crate stopped it; none if the budget did.
    reasons: Vec<TerminationReason>,
}

/// Runs CMA-ES generation by generation on at most `budget` evaluations of `f`, a generation on
/// all cores. The crate samples whole generations, so one that does not fit in what is left is
/// drawn with the objective only noting its points (on this thread, in the order drawn), and its
/// first points, as many as are left, are then evaluated on all cores.
fn generations<G: Fn(&[f64]) -> f64 + Sync>(
    f: &G,
    options: CMAESOptions,
    budget: usize,
) -> Result<Ended, CalibrateError> {
    let noting = AtomicBool::new(false);
    let noted: Mutex<Vec<Vec<f64>>> = Mutex::new(Vec::new());
    let objective = |u: &DVector<f64>| -> f64 {
        if noting.load(Ordering::Relaxed) {
            noted.lock().unwrap_or_else(std::sync::PoisonError::into_inner).push(u.as_slice().to_vec());
            // A stand-in: the update it feeds is never used, nothing follows the cut generation.
            return 0.0;
        }
        f(u.as_slice())
    };
    let mut cmaes = options.build(objective).map_err(|e| CalibrateError::Optimiser(format!("{e:?}")))?;
    let lambda = cmaes.parameters().lambda();
    let mut left = budget;
    while left >= lambda {
        left -= lambda;
        if let Some(data) = cmaes.next_parallel() {
            return Ok(Ended { evaluations: budget - left, reasons: data.reasons });
        }
    }
    if left > 0 {
        noting.store(true, Ordering::Relaxed);
        let _ = cmaes.next();
        let points = std::mem::take(&mut *noted.lock().unwrap_or_else(std::sync::PoisonError::into_inner));
        points.par_iter().take(left).for_each(|u| {
            f(u.as_slice());
        });
    }
    Ok(Ended { evaluations: budget, reasons: Vec::new() })
}

/// IPOP-CMA-ES on at most `budget` evaluations: the `cmaes` crate's `Restarter` with its `IPOP`
/// strategy, as its version 0.2.2 runs them (each run from a uniform random point of the unit
/// box with a first step of half the box, the population doubled at each restart, at most 10
/// runs, the same draws from the same seed), but run generation by generation: the crate checks
/// its budget only between runs, so that its last run could overshoot by thousands.
fn restarted<G: Fn(&[f64]) -> f64 + Sync>(f: &G, n: usize, budget: usize, s: &Settings) -> Result<(), CalibrateError> {
    const RUNS: usize = 10;
    let mut rng = ChaChaRng::seed_from_u64(s.seed);
    let mut left = budget;
    let mut multiplier = 1;
    for _ in 0..RUNS {
        if left == 0 {
            break;
        }
        let mean: Vec<f64> = (0..n).map(|_| rng.gen_range(0.0..=1.0)).collect();
        let seed: u64 = rng.r#gen();
        let mut options = CMAESOptions::new(DVector::from_vec(mean), 0.5).seed(seed);
        options.population_size *= multiplier;
        options.fun_target = s.target;
        let ended = generations(f, options, left)?;
        left -= ended.evaluations.min(left);
        let stop =
            |r: &TerminationReason| matches!(r, TerminationReason::FunTarget | TerminationReason::InvalidFunctionValue);
        if ended.reasons.iter().any(stop) {
            break;
        }
        multiplier *= 2;
    }
    Ok(())
}

/// The objective in unit coordinates, for argmin.
struct UnitProblem<'a, G> {
    f: &'a G,
}

impl<G: Fn(&[f64]) -> f64> CostFunction for UnitProblem<'_, G> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, u: &Self::Param) -> Result<Self::Output, ArgminError> {
        Ok((self.f)(u))
    }
}

/// Nelder-Mead from `u0` (already evaluated: `at_start`) on at most `budget` evaluations. It asks
/// for one point at a time, on one thread: the start, its simplex's first vertex, is not run
/// again, and once the budget is spent each point it asks for is worse than any (and not run), so
/// that it ends its iterations without another evaluation.
fn nelder_mead<G: Fn(&[f64]) -> f64 + Sync>(
    f: &G,
    u0: &[f64],
    at_start: f64,
    budget: usize,
    s: &Settings,
) -> Result<(), CalibrateError> {
    let failed = |e: ArgminError| CalibrateError::Optimiser(e.to_string());
    let mut simplex = vec![u0.to_vec()];
    for i in 0..u0.len() {
        let mut vertex = u0.to_vec();
        // A tenth of the box, inward from a face.
        vertex[i] += if vertex[i] > 0.9 { -0.1 } else { 0.1 };
        simplex.push(vertex);
    }
    let solver = NelderMead::new(simplex).with_sd_tolerance(0.0).map_err(failed)?;
    let asked = AtomicUsize::new(0);
    let within_budget = |u: &[f64]| {
        if u == u0 {
            return at_start;
        }
        if asked.fetch_add(1, Ordering::Relaxed) >= budget {
            return f64::INFINITY;
        }
        f(u)
    };
    // Each iteration asks for at least one new point, so that `budget` iterations spend it.
    let iterations = budget as u64;
    let target = s.target.unwrap_or(f64::NEG_INFINITY);
    Executor::new(UnitProblem { f: &within_budget }, solver)
        .configure(|state| state.max_iters(iterations).target_cost(target))
        .run()
        .map_err(failed)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const METHODS: [Method; 3] = [Method::CmaEs { step: 0.3 }, Method::CmaEsRestarts, Method::NelderMead];

    fn square() -> Bounds {
        Bounds::new(vec![-1.0, -1.0, -1.0], vec![1.0, 1.0, 1.0]).expect("valid")
    }

    /// A sphere about (0.3, -0.2, 0.1): its least is inside the box, away from every start below.
    fn shifted(x: &[f64]) -> f64 {
        x.iter().zip([0.3, -0.2, 0.1]).map(|(v, c)| (v - c) * (v - c)).sum()
    }

    /// Minimises `f` with each evaluation noted: the fit and every (point, value) evaluated.
    fn noted(f: impl Fn(&[f64]) -> f64 + Sync, start: &[f64], settings: &Settings) -> (Fit, Vec<(Vec<f64>, f64)>) {
        let seen = Mutex::new(Vec::new());
        let fit = minimise(
            |x: &[f64]| {
                let value = f(x);
                seen.lock().expect("not poisoned").push((x.to_vec(), value));
                value
            },
            &square(),
            start,
            settings,
        )
        .expect("runs");
        (fit, seen.into_inner().expect("not poisoned"))
    }

    #[test]
    fn a_budget_of_one_evaluates_the_start_alone_and_fits_it() {
        let start = [0.7, 0.4, -0.6];
        for method in METHODS {
            let (fit, seen) = noted(shifted, &start, &Settings { method, budget: 1, seed: 1, target: None });
            assert_eq!(seen, vec![(start.to_vec(), shifted(&start))], "{method:?}");
            assert_eq!((fit.x.as_slice(), fit.value, fit.evaluations), (&start[..], shifted(&start), 1), "{method:?}");
        }
    }

    #[test]
    fn every_budget_is_spent_exactly_and_never_exceeded() {
        // Three values: a CMA-ES generation is 4 + floor(3 ln 3) = 7 points, so 1 + 7 k budgets
        // are whole generations and the others cut one; no target, so nothing stops early.
        for method in METHODS {
            for budget in [1, 2, 3, 7, 8, 9, 14, 15, 16, 40, 61] {
                let (fit, seen) =
                    noted(shifted, &[0.7, 0.4, -0.6], &Settings { method, budget, seed: 3, target: None });
                assert_eq!((seen.len(), fit.evaluations), (budget, budget), "{method:?}, budget {budget}");
            }
        }
    }

    #[test]
    fn the_fit_is_the_least_of_every_evaluation_and_never_worse_than_the_start() {
        // From the least itself, any step is worse: the fit must be the start, at any budget.
        let at_least = [0.3, -0.2, 0.1];
        for method in METHODS {
            for budget in [2, 5, 9, 30] {
                let settings = Settings { method, budget, seed: 5, target: None };
                let (fit, seen) = noted(shifted, &at_least, &settings);
                assert_eq!((fit.x.as_slice(), fit.value), (&at_least[..], 0.0), "{method:?}, budget {budget}");
                assert!(seen[1..].iter().all(|(_, v)| *v > 0.0), "{method:?} moved away from the start");
            }
        }
        // From elsewhere, the fit is the least value evaluated, at its point.
        for method in METHODS {
            let (fit, seen) =
                noted(shifted, &[0.7, 0.4, -0.6], &Settings { method, budget: 50, seed: 2, target: None });
            let least = seen.iter().map(|(_, v)| *v).fold(f64::INFINITY, f64::min);
            assert_eq!(fit.value, least, "{method:?}");
            assert!(seen.iter().any(|(x, v)| *x == fit.x && *v == fit.value), "{method:?}");
            assert!(fit.value <= seen[0].1, "{method:?}: not above the start's");
        }
    }

    #[test]
    fn a_cut_generation_evaluates_the_same_points_on_one_core_or_two() {
        // 1 + 7 + 3: the second generation is cut to its first three points.
        let run = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("a pool");
            pool.install(|| {
                let (fit, mut seen) = noted(
                    shifted,
                    &[0.7, 0.4, -0.6],
                    &Settings { method: Method::CmaEs { step: 0.3 }, budget: 11, seed: 4, target: None },
                );
                seen.sort_by(|a, b| a.0.iter().map(|v| v.to_bits()).cmp(b.0.iter().map(|v| v.to_bits())));
                (fit, seen)
            })
        };
        let (one, two) = (run(1), run(2));
        assert_eq!(one.1.len(), 11);
        assert_eq!(one, two);
    }

    #[test]
    fn a_zero_budget_or_a_bad_step_is_refused_before_any_evaluation() {
        for settings in [
            Settings { method: Method::CmaEs { step: 0.3 }, budget: 0, seed: 0, target: None },
            Settings { method: Method::CmaEs { step: 0.0 }, budget: 10, seed: 0, target: None },
        ] {
            let calls = AtomicUsize::new(0);
            let f = |x: &[f64]| {
                calls.fetch_add(1, Ordering::Relaxed);
                shifted(x)
            };
            assert!(matches!(minimise(f, &square(), &[0.0; 3], &settings), Err(CalibrateError::Settings(_))));
            assert_eq!(calls.into_inner(), 0);
        }
    }
}
