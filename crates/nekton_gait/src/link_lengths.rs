//! The link-length ratio that fits a body wave best (paper 000, section II.B and Table 4): for `n`
//! links over the wave's oscillating span `L`, the lengths `l_1 .. l_n` (summing to `L`) that
//! minimise a fitting error over one period, by Nelder-Mead (argmin).
//!
//! The error is the magnitude of paper 000's eq. 8 linear error `|L_err| = |integral (y_f - y_s)
//! dxi|` (the default: minimised with rigid-body fitting it gives Table 4's ratios for two and
//! three links, 1:0.54 and 1:0.76:0.45 against the paper's 1:0.5 and 1:0.75:0.5, and its
//! rigid-body errors are near zero as the table's are), or its eq. 9 square error
//! `S_err = integral (y_f - y_s)^2 dxi` (which cannot vanish by cancellation), each averaged over
//! [`mean_errors`]' instants of a period.
//!
//! The lengths are searched through `n - 1` free numbers `u_i` (`u_n = 0`), `w = softmax(u)`, so
//! that every trial is a chain of the right span whose links are each at least `m = f_min L` long
//! (a link must hold its servo; [`MIN_FRACTION`]):
//! - free: `l_i = m + (L - n m) w_i`;
//! - decreasing (paper 000, section II: "the ratio of rigid segments in terms of length gets
//!   smaller from head to tail"): `l_k = m + (L - n m) sum_{j >= k} w_j / j`, so that
//!   `l_1 >= l_2 >= ... >= l_n` and `sum l_k = n m + (L - n m) sum_j w_j = L`.

use crate::body_wave::BodyWave;
use crate::fitting::{Fitting, mean_errors};
use argmin::core::{CostFunction, Error as ArgminError, Executor, State};
use argmin::solver::neldermead::NelderMead;
use thiserror::Error;

/// The shortest link, as a fraction of the span.
pub const MIN_FRACTION: f64 = 0.05;
/// Most links a chain may be optimised for.
pub const MAX_LINKS: usize = 12;
/// Instants of a period each error is averaged over.
pub const SAMPLES: usize = 64;
/// Most Nelder-Mead iterations.
const MAX_ITERATIONS: u64 = 2000;

/// The error the lengths minimise.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LinkError {
    /// The magnitude of paper 000's eq. 8, mean over a period.
    #[default]
    Linear,
    /// Paper 000's eq. 9, mean over a period.
    Square,
}

/// Which chains the search may try.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LinkOrder {
    /// Any lengths (each at least the shortest link).
    #[default]
    Free,
    /// Each link no longer than the one ahead of it.
    Decreasing,
}

/// Why lengths cannot be optimised.
#[derive(Debug, Error, PartialEq)]
#[non_exhaustive]
pub enum LinkLengthError {
    /// No links, or more than [`MAX_LINKS`].
    #[error("{links} links: expected 1 to {MAX_LINKS}")]
    Links {
        /// How many were asked for.
        links: usize,
    },
    /// A span that is not a positive finite length.
    #[error("a span of {span} m: expected a positive finite length")]
    Span {
        /// The span given.
        span: f64,
    },
    /// The optimiser failed.
    #[error("the optimiser failed: {0}")]
    Optimiser(String),
}

/// The best lengths found, with both of paper 000's errors for both fitting methods.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkOptimum {
    /// The lengths, head to tail, m (summing to the span).
    pub lengths: Vec<f64>,
    /// Mean `|L_err|` by curve fitting and by rigid-body fitting, m^2.
    pub linear: (f64, f64),
    /// Mean `S_err` by curve fitting and by rigid-body fitting, m^3.
    pub square: (f64, f64),
    /// Nelder-Mead iterations taken.
    pub iterations: u64,
}

/// The lengths of `u` (see the module's documentation).
fn lengths_of(u: &[f64], span: f64, order: LinkOrder) -> Vec<f64> {
    let n = u.len() + 1;
    let top = u.iter().copied().fold(0.0_f64, f64::max);
    let weights: Vec<f64> = u.iter().copied().chain(std::iter::once(0.0)).map(|x| (x - top).exp()).collect();
    let total: f64 = weights.iter().sum();
    let (shortest, free) = (MIN_FRACTION * span, span * (1.0 - n as f64 * MIN_FRACTION));
    match order {
        LinkOrder::Free => weights.iter().map(|w| shortest + free * w / total).collect(),
        LinkOrder::Decreasing => {
            (0..n).map(|k| shortest + free * (k..n).map(|j| weights[j] / total / (j + 1) as f64).sum::<f64>()).collect()
        }
    }
}

/// The cost of a trial: the chosen error of the chosen fitting.
struct Problem {
    wave: BodyWave,
    span: f64,
    order: LinkOrder,
    fitting: Fitting,
    error: LinkError,
}

impl Problem {
    fn error_of(&self, lengths: &[f64]) -> f64 {
        let (linear, square) = mean_errors(&self.wave, lengths, self.fitting, SAMPLES);
        match self.error {
            LinkError::Square => square,
            LinkError::Linear => linear,
        }
    }
}

impl CostFunction for Problem {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, u: &Self::Param) -> Result<Self::Output, ArgminError> {
        Ok(self.error_of(&lengths_of(u, self.span, self.order)))
    }
}

/// Both errors of both methods for these lengths: `((linear curve, rigid), (square curve, rigid))`.
#[must_use]
pub fn errors_of(wave: &BodyWave, lengths: &[f64]) -> ((f64, f64), (f64, f64)) {
    let (lc, sc) = mean_errors(wave, lengths, Fitting::Curve, SAMPLES);
    let (lr, sr) = mean_errors(wave, lengths, Fitting::RigidBody, SAMPLES);
    ((lc, lr), (sc, sr))
}

/// The `links` lengths over `span`, in `order`, that minimise `error` of `fitting` for `wave`,
/// starting from `u = 0` (equal links when free).
///
/// # Errors
/// No links or more than [`MAX_LINKS`], a span that is not positive and finite, or a failure of
/// the optimiser.
pub fn optimise_lengths(
    wave: &BodyWave,
    span: f64,
    links: usize,
    order: LinkOrder,
    (fitting, error): (Fitting, LinkError),
) -> Result<LinkOptimum, LinkLengthError> {
    if !(1..=MAX_LINKS).contains(&links) {
        return Err(LinkLengthError::Links { links });
    }
    if !(span.is_finite() && span > 0.0) {
        return Err(LinkLengthError::Span { span });
    }
    let problem = Problem { wave: *wave, span, order, fitting, error };
    let (lengths, iterations) = if links == 1 {
        (vec![span], 0)
    } else {
        // Equal links and, for each free number, a step of one (the softmax's natural scale).
        let start = vec![0.0; links - 1];
        let mut simplex = vec![start.clone()];
        for i in 0..links - 1 {
            let mut vertex = start.clone();
            vertex[i] = 1.0;
            simplex.push(vertex);
        }
        let failed = |e: ArgminError| LinkLengthError::Optimiser(e.to_string());
        let solver = NelderMead::new(simplex).with_sd_tolerance(1e-18).map_err(failed)?;
        let result =
            Executor::new(problem, solver).configure(|state| state.max_iters(MAX_ITERATIONS)).run().map_err(failed)?;
        let state = result.state();
        let best = state.get_best_param().cloned().unwrap_or_default();
        (lengths_of(&best, span, order), state.get_iter())
    };
    let (linear, square) = errors_of(wave, &lengths);
    Ok(LinkOptimum { lengths, linear, square, iterations })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wave() -> BodyWave {
        BodyWave { amplitude: 0.0, c1: 0.05, c2: 0.75, wavelength: 0.4, frequency: 1.0 }
    }

    #[test]
    fn trial_lengths_span_the_body_and_respect_the_shortest_link() {
        for u in [vec![0.0, 0.0], vec![40.0, -40.0], vec![-3.0, 7.0]] {
            for order in [LinkOrder::Free, LinkOrder::Decreasing] {
                let l = lengths_of(&u, 0.2, order);
                assert!((l.iter().sum::<f64>() - 0.2).abs() < 1e-15, "{l:?}");
                assert!(l.iter().all(|&x| x >= 0.2 * MIN_FRACTION - 1e-15), "{l:?}");
            }
            let l = lengths_of(&u, 0.2, LinkOrder::Decreasing);
            assert!(l.windows(2).all(|w| w[0] >= w[1]), "{l:?}");
        }
        // u = 0, free: equal links, 0.3 / 3 = 0.1 m each. Decreasing: w = 1/3 each, m = 0.015,
        // L - n m = 0.255: l_3 = 0.015 + 0.255 / 9 = 0.043333, l_2 = l_3 + 0.255 / 6 = 0.085833,
        // l_1 = l_2 + 0.255 / 3 = 0.170833.
        assert!(lengths_of(&[0.0, 0.0], 0.3, LinkOrder::Free).iter().all(|l| (l - 0.1).abs() < 1e-15));
        let d = lengths_of(&[0.0, 0.0], 0.3, LinkOrder::Decreasing);
        for (got, want) in d.iter().zip([0.170833, 0.085833, 0.043333]) {
            assert!((got - want).abs() < 1e-6, "{d:?}");
        }
    }

    #[test]
    fn the_optimum_beats_equal_links_and_every_nearby_ratio() {
        // Optimality checked from outside the optimiser: the found lengths' error is below that of
        // equal links and of every chain 5 mm away from it (moving length between two links).
        let span = 0.2;
        let best = optimise_lengths(&wave(), span, 3, LinkOrder::Free, (Fitting::RigidBody, LinkError::Square))
            .expect("optimises");
        let error = |l: &[f64]| mean_errors(&wave(), l, Fitting::RigidBody, SAMPLES).1;
        let found = error(&best.lengths);
        assert!((best.lengths.iter().sum::<f64>() - span).abs() < 1e-12);
        assert!(found < error(&[span / 3.0; 3]), "{best:?}");
        for (i, j) in [(0, 1), (1, 0), (0, 2), (2, 0), (1, 2), (2, 1)] {
            let mut nearby = best.lengths.clone();
            nearby[i] += 0.005;
            nearby[j] -= 0.005;
            if nearby[j] >= span * MIN_FRACTION {
                assert!(found <= error(&nearby), "{nearby:?} beats {best:?}");
            }
        }
        assert_eq!(best.square.1, found, "the reported rigid-body square error is the minimised one");
        // A brute-force grid of 5 mm over every 3-link chain of 0.2 m finds its best at
        // 0.080 : 0.055 : 0.065 m (2.09e-7 m^3): the search reaches the same basin, within a step.
        for (got, grid) in best.lengths.iter().zip([0.080, 0.055, 0.065]) {
            assert!((got - grid).abs() < 0.005, "{best:?}");
        }
        let decreasing =
            optimise_lengths(&wave(), span, 3, LinkOrder::Decreasing, (Fitting::RigidBody, LinkError::Square))
                .expect("optimises");
        assert!(decreasing.lengths.windows(2).all(|w| w[0] >= w[1]), "{decreasing:?}");
        assert!(decreasing.square.1 >= found, "a constrained search cannot beat the free one");
    }

    #[test]
    fn bad_requests_are_refused() {
        let how = (Fitting::Curve, LinkError::Square);
        assert_eq!(optimise_lengths(&wave(), 0.2, 0, LinkOrder::Free, how), Err(LinkLengthError::Links { links: 0 }));
        assert!(optimise_lengths(&wave(), 0.2, 13, LinkOrder::Free, how).is_err());
        assert!(optimise_lengths(&wave(), f64::NAN, 2, LinkOrder::Free, how).is_err());
        assert!(optimise_lengths(&wave(), -0.1, 2, LinkOrder::Free, how).is_err());
        let one =
            optimise_lengths(&wave(), 0.2, 1, LinkOrder::Free, (Fitting::Curve, LinkError::Linear)).expect("one link");
        assert_eq!(one.lengths, [0.2]);
    }
}
