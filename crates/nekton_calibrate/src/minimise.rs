//! Bounded minimisation: CMA-ES (with or without IPOP restarts) or Nelder-Mead, in the unit cube
//! of the [`Bounds`], seeded and reproducible.

use crate::{Bounds, CalibrateError};
use argmin::core::{CostFunction, Error as ArgminError, Executor, State};
use argmin::solver::neldermead::NelderMead;
use cmaes::restart::{IPOP, RestartOptions, RestartStrategy};
use cmaes::{CMAESOptions, DVector};
use std::sync::atomic::{AtomicUsize, Ordering};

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
    /// Most evaluations of the objective (CMA-ES); Nelder-Mead stops after `budget / 2`
    /// iterations, each of which costs one to `n + 2` evaluations.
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
    /// The objective there.
    pub value: f64,
    /// How many times the objective was evaluated.
    pub evaluations: usize,
}

/// Minimises `objective` over `bounds` from `start` (within the bounds). The objective sees only
/// points inside the box; CMA-ES evaluates each generation on all cores (rayon), which changes no
/// bit of the result.
///
/// # Errors
/// [`CalibrateError::Start`] for a start outside the bounds, [`CalibrateError::Settings`] for a
/// budget of 0 or a step that is not in (0, 1], [`CalibrateError::Optimiser`] if the optimiser
/// fails or finds no point (an objective that is NaN everywhere).
pub fn minimise<F>(objective: F, bounds: &Bounds, start: &[f64], settings: &Settings) -> Result<Fit, CalibrateError>
where
    F: Fn(&[f64]) -> f64 + Sync,
{
    let u0 = bounds.to_unit(start)?;
    if settings.budget == 0 {
        return Err(CalibrateError::Settings("a budget of at least one evaluation".to_owned()));
    }
    let evaluations = AtomicUsize::new(0);
    let in_box = |u: &[f64]| {
        evaluations.fetch_add(1, Ordering::Relaxed);
        let mut x = Vec::with_capacity(u.len());
        bounds.from_unit(u, &mut x);
        objective(&x)
    };
    let (best, value) = match settings.method {
        Method::CmaEs { step } => cma(&in_box, &u0, step, settings)?,
        Method::CmaEsRestarts => restarted(&in_box, bounds.len(), settings)?,
        Method::NelderMead => nelder_mead(&in_box, &u0, settings)?,
    };
    let mut x = Vec::with_capacity(best.len());
    bounds.from_unit(&best, &mut x);
    Ok(Fit { x, value, evaluations: evaluations.load(Ordering::Relaxed) })
}

fn cma<G: Fn(&[f64]) -> f64 + Sync>(
    f: &G,
    u0: &[f64],
    step: f64,
    s: &Settings,
) -> Result<(Vec<f64>, f64), CalibrateError> {
    if !(step > 0.0 && step <= 1.0) {
        return Err(CalibrateError::Settings(format!("a first step in (0, 1] of the box, got {step}")));
    }
    let mut options = CMAESOptions::new(DVector::from_column_slice(u0), step).seed(s.seed).max_function_evals(s.budget);
    if let Some(target) = s.target {
        options = options.fun_target(target);
    }
    let objective = |u: &DVector<f64>| f(u.as_slice());
    let mut cmaes = options.build(objective).map_err(|e| CalibrateError::Optimiser(format!("{e:?}")))?;
    let data = cmaes.run_parallel();
    let best = data.overall_best.ok_or_else(|| CalibrateError::Optimiser(format!("no point: {:?}", data.reasons)))?;
    Ok((best.point.as_slice().to_vec(), best.value))
}

fn restarted<G: Fn(&[f64]) -> f64 + Sync>(f: &G, n: usize, s: &Settings) -> Result<(Vec<f64>, f64), CalibrateError> {
    let mut options = RestartOptions::new(n, 0.0..=1.0, RestartStrategy::IPOP(IPOP::default()))
        .seed(s.seed)
        .max_function_evals(s.budget);
    if let Some(target) = s.target {
        options = options.fun_target(target);
    }
    let restarter = options.build().map_err(|e| CalibrateError::Optimiser(format!("{e:?}")))?;
    let objective = |u: &DVector<f64>| f(u.as_slice());
    let results = restarter.run_parallel_with_reuse(objective);
    let best = results.best.ok_or_else(|| CalibrateError::Optimiser(format!("no point: {:?}", results.reason)))?;
    Ok((best.point.as_slice().to_vec(), best.value))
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

fn nelder_mead<G: Fn(&[f64]) -> f64 + Sync>(
    f: &G,
    u0: &[f64],
    s: &Settings,
) -> Result<(Vec<f64>, f64), CalibrateError> {
    let failed = |e: ArgminError| CalibrateError::Optimiser(e.to_string());
    let mut simplex = vec![u0.to_vec()];
    for i in 0..u0.len() {
        let mut vertex = u0.to_vec();
        // A tenth of the box, inward from a face.
        vertex[i] += if vertex[i] > 0.9 { -0.1 } else { 0.1 };
        simplex.push(vertex);
    }
    let solver = NelderMead::new(simplex).with_sd_tolerance(0.0).map_err(failed)?;
    // Each iteration costs one to n + 2 evaluations; the budget bounds the iterations.
    let iterations = (s.budget / 2).max(1) as u64;
    let target = s.target.unwrap_or(f64::NEG_INFINITY);
    let result = Executor::new(UnitProblem { f }, solver)
        .configure(|state| state.max_iters(iterations).target_cost(target))
        .run()
        .map_err(failed)?;
    let state = result.state();
    let best = state.get_best_param().cloned().ok_or_else(|| CalibrateError::Optimiser("no point".to_owned()))?;
    Ok((best, state.get_best_cost()))
}
