//! A Pareto front of several objectives by NSGA-II (K. Deb, A. Pratap, S. Agarwal, T. Meyarivan,
//! "A fast and elitist multiobjective genetic algorithm: NSGA-II", IEEE Trans. Evol. Comput. 6,
//! 2002), with the controlled elitism of MATLAB's `gamultiobj` that paper 004 ran: at most a
//! "Pareto fraction" of the population is kept from the first front (Deb and Goel 2001), so that
//! the others keep the search spread.
//!
//! Each generation: binary tournaments (lower rank wins, then larger crowding distance) choose
//! parents; with probability `crossover` a pair is crossed by simulated binary crossover (SBX,
//! index 15), otherwise copied; each value mutates with probability `1/n` by polynomial mutation
//! (index 20), both in the unit cube of the [`Bounds`] (Deb and Agrawal 1995). Parents and children
//! together are sorted into non-dominated fronts and the next population filled front by front,
//! a front that does not fit (or the first beyond its fraction) by crowding distance. The defaults
//! are paper 004's: 80 members, 50 generations, crossover 0.8, Pareto fraction 0.4.
//!
//! A start, if given, takes the first member's place in the first population (as `gamultiobj`'s
//! initial population can) and is evaluated first, on its own. With a single objective the
//! first front is the least of all evaluations: the least of parents and children is in their
//! first front, and the selection keeps at least one of it, so it is never lost. A budget, if
//! given, is never exceeded: the generation it ends in (the first population, if it is smaller)
//! is cut to its first members, as for CMA-ES (`minimise`): nothing follows, so nothing is lost
//! but the members cut.

use crate::{Bounds, CalibrateError};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// The genetic algorithm's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaSettings {
    /// Members of the population (even, at least 4).
    pub population: usize,
    /// Generations after the first.
    pub generations: usize,
    /// Probability that a pair of parents is crossed.
    pub crossover: f64,
    /// Most of the population kept from the first front, as a fraction.
    pub pareto_fraction: f64,
    /// The seed of every draw.
    pub seed: u64,
    /// Most evaluations, at least 1, if fewer than the generations make
    /// (`population * (generations + 1)`); none by default.
    pub budget: Option<usize>,
}

impl Default for GaSettings {
    /// Paper 004's (its section 2.4): population 80, 50 generations, crossover 0.8, Pareto
    /// fraction 0.4.
    fn default() -> Self {
        Self { population: 80, generations: 50, crossover: 0.8, pareto_fraction: 0.4, seed: 0, budget: None }
    }
}

/// A member of the front: its values and its objectives.
#[derive(Clone, Debug, PartialEq)]
pub struct Member {
    /// The values, within the bounds.
    pub x: Vec<f64>,
    /// The objectives there.
    pub objectives: Vec<f64>,
}

/// The first front of the final population of NSGA-II on `objectives` (each to be minimised)
/// over `bounds`, from `start` (in the first population) if given, sorted by the first
/// objective, and how many evaluations it took (within the settings' budget). A generation's
/// children are evaluated on all cores; the same seed gives the same front.
///
/// # Errors
/// [`CalibrateError::Settings`] for a population below 4 or odd, a crossover or Pareto fraction
/// outside [0, 1] (the fraction above 0), a budget of 0, or an objective that returns no values
/// or a varying number of them; [`CalibrateError::Start`] for a start outside the bounds.
pub fn pareto_front<F>(
    objectives: F,
    bounds: &Bounds,
    start: Option<&[f64]>,
    s: &GaSettings,
) -> Result<(Vec<Member>, usize), CalibrateError>
where
    F: Fn(&[f64]) -> Vec<f64> + Sync,
{
    if s.population < 4 || !s.population.is_multiple_of(2) {
        return Err(CalibrateError::Settings(format!("an even population of at least 4, got {}", s.population)));
    }
    let fraction_ok = s.pareto_fraction > 0.0 && s.pareto_fraction <= 1.0;
    if !((0.0..=1.0).contains(&s.crossover) && fraction_ok) {
        return Err(CalibrateError::Settings("a crossover in [0, 1] and a Pareto fraction in (0, 1]".to_owned()));
    }
    if s.budget == Some(0) {
        return Err(CalibrateError::Settings("a budget of at least one evaluation".to_owned()));
    }
    let budget = s.population.saturating_mul(s.generations.saturating_add(1)).min(s.budget.unwrap_or(usize::MAX));
    let n = bounds.len();
    let u0 = start.map(|x| bounds.to_unit(x)).transpose()?;
    // A point in unit coordinates in the box; the start is the start as given (the unit map there
    // and back may move it by a rounding).
    let in_box = |u: &[f64]| -> Vec<f64> {
        match (start, &u0) {
            (Some(x), Some(u0)) if u == u0.as_slice() => x.to_vec(),
            _ => {
                let mut x = Vec::with_capacity(n);
                bounds.from_unit(u, &mut x);
                x
            }
        }
    };
    let mut rng = ChaCha8Rng::seed_from_u64(s.seed);
    let evaluate = |units: Vec<Vec<f64>>| -> Vec<(Vec<f64>, Vec<f64>)> {
        units
            .into_par_iter()
            .map(|u| {
                let f = objectives(&in_box(u.as_slice()));
                (u, f)
            })
            .collect()
    };
    let mut first: Vec<Vec<f64>> = (0..s.population).map(|_| (0..n).map(|_| rng.r#gen::<f64>()).collect()).collect();
    first.truncate(budget);
    let mut population = match u0.clone() {
        // The start in the first draw's place, evaluated first and on its own.
        Some(u0) => {
            let mut population = evaluate(vec![u0]);
            population.extend(evaluate(first.split_off(1)));
            population
        }
        None => evaluate(first),
    };
    let count = population[0].1.len();
    if count == 0 || population.iter().any(|m| m.1.len() != count || m.1.iter().any(|v| v.is_nan())) {
        return Err(CalibrateError::Settings(
            "an objective that returns the same number of values, none NaN".to_owned(),
        ));
    }
    let mut evaluations = population.len();
    for _ in 0..s.generations {
        let room = budget - evaluations;
        if room == 0 {
            break;
        }
        let (rank, crowding) = rank_and_crowding(&population);
        let mut children = Vec::with_capacity(s.population);
        while children.len() < s.population {
            let a = &population[tournament(&rank, &crowding, &mut rng)].0;
            let b = &population[tournament(&rank, &crowding, &mut rng)].0;
            let (mut c, mut d) = (a.clone(), b.clone());
            if rng.r#gen::<f64>() < s.crossover {
                sbx(&mut c, &mut d, &mut rng);
            }
            mutate(&mut c, &mut rng);
            mutate(&mut d, &mut rng);
            children.push(c);
            children.push(d);
        }
        children.truncate(room);
        let children = evaluate(children);
        evaluations += children.len();
        if children.iter().any(|m| m.1.len() != count || m.1.iter().any(|v| v.is_nan())) {
            return Err(CalibrateError::Settings(
                "an objective that returns the same number of values, none NaN".to_owned(),
            ));
        }
        population.extend(children);
        population = select(population, s.population, s.pareto_fraction);
    }
    let fronts = fronts(&population);
    let mut front: Vec<Member> = fronts[0]
        .iter()
        .map(|&i| Member { x: in_box(population[i].0.as_slice()), objectives: population[i].1.clone() })
        .collect();
    front.sort_by(|p, q| p.objectives[0].total_cmp(&q.objectives[0]));
    Ok((front, evaluations))
}

/// `a` dominates `b`: no worse in every objective and better in one.
fn dominates(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(p, q)| p <= q) && a.iter().zip(b).any(|(p, q)| p < q)
}

/// The non-dominated fronts (indices), best first (Deb et al.'s fast sort).
fn fronts(population: &[(Vec<f64>, Vec<f64>)]) -> Vec<Vec<usize>> {
    let size = population.len();
    let mut dominated: Vec<Vec<usize>> = vec![Vec::new(); size];
    let mut count = vec![0usize; size];
    for i in 0..size {
        for j in 0..size {
            if i != j && dominates(&population[i].1, &population[j].1) {
                dominated[i].push(j);
            } else if i != j && dominates(&population[j].1, &population[i].1) {
                count[i] += 1;
            }
        }
    }
    let mut fronts = vec![(0..size).filter(|&i| count[i] == 0).collect::<Vec<_>>()];
    loop {
        let mut next = Vec::new();
        for &i in fronts.last().expect("at least one front") {
            for &j in &dominated[i] {
                count[j] -= 1;
                if count[j] == 0 {
                    next.push(j);
                }
            }
        }
        if next.is_empty() {
            return fronts;
        }
        next.sort_unstable();
        fronts.push(next);
    }
}

/// Each member's crowding distance within `front`: the sum over objectives of the normalised gap
/// between its neighbours; the ends of each objective's order are infinitely far.
fn crowding(population: &[(Vec<f64>, Vec<f64>)], front: &[usize]) -> Vec<f64> {
    let mut distance = vec![0.0; front.len()];
    let objectives = population[front[0]].1.len();
    let mut order: Vec<usize> = (0..front.len()).collect();
    for k in 0..objectives {
        let value = |i: usize| population[front[i]].1[k];
        order.sort_by(|&a, &b| value(a).total_cmp(&value(b)).then(a.cmp(&b)));
        let (lo, hi) = (value(order[0]), value(order[front.len() - 1]));
        distance[order[0]] = f64::INFINITY;
        distance[order[front.len() - 1]] = f64::INFINITY;
        if hi > lo {
            for w in 1..front.len().saturating_sub(1) {
                distance[order[w]] += (value(order[w + 1]) - value(order[w - 1])) / (hi - lo);
            }
        }
    }
    distance
}

/// Every member's front number and crowding distance.
fn rank_and_crowding(population: &[(Vec<f64>, Vec<f64>)]) -> (Vec<usize>, Vec<f64>) {
    let mut rank = vec![0; population.len()];
    let mut crowd = vec![0.0; population.len()];
    for (r, front) in fronts(population).iter().enumerate() {
        for (&i, d) in front.iter().zip(crowding(population, front)) {
            rank[i] = r;
            crowd[i] = d;
        }
    }
    (rank, crowd)
}

/// A binary tournament: the lower front wins, then the larger crowding distance.
fn tournament(rank: &[usize], crowding: &[f64], rng: &mut ChaCha8Rng) -> usize {
    let (a, b) = (rng.gen_range(0..rank.len()), rng.gen_range(0..rank.len()));
    let better = rank[a] < rank[b] || (rank[a] == rank[b] && crowding[a] > crowding[b]);
    if better { a } else { b }
}

/// Simulated binary crossover, index 15, value by value with probability 1/2, kept in [0, 1].
fn sbx(c: &mut [f64], d: &mut [f64], rng: &mut ChaCha8Rng) {
    const ETA: f64 = 15.0;
    for (p, q) in c.iter_mut().zip(d.iter_mut()) {
        if rng.r#gen::<f64>() < 0.5 {
            let u: f64 = rng.r#gen();
            let beta =
                if u <= 0.5 { (2.0 * u).powf(1.0 / (ETA + 1.0)) } else { (0.5 / (1.0 - u)).powf(1.0 / (ETA + 1.0)) };
            let (a, b) = (*p, *q);
            *p = (0.5 * ((1.0 + beta) * a + (1.0 - beta) * b)).clamp(0.0, 1.0);
            *q = (0.5 * ((1.0 - beta) * a + (1.0 + beta) * b)).clamp(0.0, 1.0);
        }
    }
}

/// Polynomial mutation, index 20, each value with probability 1/n, kept in [0, 1].
fn mutate(c: &mut [f64], rng: &mut ChaCha8Rng) {
    const ETA: f64 = 20.0;
    let p = 1.0 / c.len() as f64;
    for v in c.iter_mut() {
        if rng.r#gen::<f64>() < p {
            let u: f64 = rng.r#gen();
            let delta = if u < 0.5 {
                (2.0 * u).powf(1.0 / (ETA + 1.0)) - 1.0
            } else {
                1.0 - (2.0 * (1.0 - u)).powf(1.0 / (ETA + 1.0))
            };
            *v = (*v + delta).clamp(0.0, 1.0);
        }
    }
}

/// The next population of `size` from parents and children: front by front, at most
/// `fraction` of it from the first, a front that does not fit by crowding distance.
fn select(mut all: Vec<(Vec<f64>, Vec<f64>)>, size: usize, fraction: f64) -> Vec<(Vec<f64>, Vec<f64>)> {
    let fronts = fronts(&all);
    let first_most = ((fraction * size as f64).ceil() as usize).max(1);
    let mut keep = Vec::with_capacity(size);
    for (r, front) in fronts.iter().enumerate() {
        let room = size - keep.len();
        let limit = if r == 0 { room.min(first_most) } else { room };
        if front.len() <= limit {
            keep.extend_from_slice(front);
        } else {
            let distance = crowding(&all, front);
            let mut order: Vec<usize> = (0..front.len()).collect();
            order.sort_by(|&a, &b| distance[b].total_cmp(&distance[a]).then(a.cmp(&b)));
            keep.extend(order.iter().take(limit).map(|&i| front[i]));
        }
        if keep.len() == size {
            break;
        }
    }
    // If the first front's cap left room the later fronts could not fill, take the rest of it.
    if keep.len() < size {
        for &i in &fronts[0] {
            if keep.len() < size && !keep.contains(&i) {
                keep.push(i);
            }
        }
    }
    keep.sort_unstable();
    let mut taken: Vec<Option<(Vec<f64>, Vec<f64>)>> = all.drain(..).map(Some).collect();
    keep.iter().map(|&i| taken[i].take().expect("each member kept once")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    /// Two objectives of three values: distances to two points, so the front is the segment
    /// between them.
    fn two(x: &[f64]) -> Vec<f64> {
        let d = |c: [f64; 3]| x.iter().zip(c).map(|(v, c)| (v - c) * (v - c)).sum::<f64>();
        vec![d([0.2, 0.2, 0.2]), d([0.8, 0.6, 0.4])]
    }

    fn unit() -> Bounds {
        Bounds::new(vec![0.0; 3], vec![1.0; 3]).expect("valid")
    }

    #[test]
    fn the_budget_cuts_the_last_generation_or_the_first_population() {
        // 8 members and 5 generations make 48 evaluations; a budget cuts them anywhere.
        for (budget, made) in
            [(None, 48), (Some(1), 1), (Some(3), 3), (Some(8), 8), (Some(13), 13), (Some(47), 47), (Some(100), 48)]
        {
            let calls = Mutex::new(0usize);
            let counted = |x: &[f64]| {
                *calls.lock().expect("not poisoned") += 1;
                two(x)
            };
            let settings = GaSettings { population: 8, generations: 5, seed: 2, budget, ..GaSettings::default() };
            let (front, evaluations) =
                pareto_front(counted, &unit(), Some(&[0.5, 0.5, 0.5][..]), &settings).expect("runs");
            assert_eq!((evaluations, calls.into_inner().expect("not poisoned")), (made, made), "budget {budget:?}");
            assert!(!front.is_empty());
        }
        let zero = GaSettings { population: 8, budget: Some(0), ..GaSettings::default() };
        assert!(matches!(pareto_front(two, &unit(), None, &zero), Err(CalibrateError::Settings(_))));
    }

    #[test]
    fn the_start_is_evaluated_first_as_given_and_one_objective_keeps_the_least_of_all() {
        // The start is the one objective's least: the final front must still hold it, exactly.
        let start = [0.2, 0.2, 0.2];
        let seen = Mutex::new(Vec::new());
        let one = |x: &[f64]| {
            let f = vec![two(x)[0]];
            seen.lock().expect("not poisoned").push((x.to_vec(), f[0]));
            f
        };
        let settings = GaSettings { population: 8, generations: 5, seed: 4, ..GaSettings::default() };
        let (front, evaluations) = pareto_front(one, &unit(), Some(&start[..]), &settings).expect("runs");
        let seen = seen.into_inner().expect("not poisoned");
        assert_eq!((seen.len(), evaluations), (48, 48));
        assert_eq!(seen[0], (start.to_vec(), 0.0), "the start first, as given");
        assert!(front.iter().all(|m| m.objectives[0] == 0.0), "{front:?}");
        assert!(front.iter().any(|m| m.x == start), "{front:?}");
        // From elsewhere, the front's least is the least of every evaluation.
        let seen = Mutex::new(Vec::new());
        let one = |x: &[f64]| {
            let f = vec![two(x)[1]];
            seen.lock().expect("not poisoned").push(f[0]);
            f
        };
        let (front, _) = pareto_front(one, &unit(), Some(&start[..]), &settings).expect("runs");
        let least = seen.into_inner().expect("not poisoned").into_iter().fold(f64::INFINITY, f64::min);
        assert_eq!(front[0].objectives[0], least);
    }

    #[test]
    fn a_start_outside_the_bounds_is_refused() {
        let settings = GaSettings { population: 8, generations: 1, ..GaSettings::default() };
        assert!(matches!(
            pareto_front(two, &unit(), Some(&[0.5, 1.5, 0.5][..]), &settings),
            Err(CalibrateError::Start { .. })
        ));
    }
}
