//! What calibration refuses.

use thiserror::Error;

/// A calibration input that cannot be used.
#[derive(Debug, Error, PartialEq)]
pub enum CalibrateError {
    /// Bounds of different lengths, none, or a pair that is not finite with `lo < hi`.
    #[error("bounds of value {index}: expected finite numbers with lo < hi, got {lo}:{hi}")]
    Bounds {
        /// Which value.
        index: usize,
        /// Its lower bound.
        lo: f64,
        /// Its upper bound.
        hi: f64,
    },
    /// No values to fit, or bounds of unequal lengths.
    #[error("expected as many lower as upper bounds, and at least one: got {lo} and {hi}")]
    BoundCount {
        /// How many lower bounds.
        lo: usize,
        /// How many upper bounds.
        hi: usize,
    },
    /// A start outside its bounds, or of the wrong length.
    #[error("the start {start:?} is not within the bounds (or not one value per bound)")]
    Start {
        /// The start given.
        start: Vec<f64>,
    },
    /// Series that cannot be compared.
    #[error("series: {0}")]
    Series(String),
    /// Settings that cannot be run (a budget of 0, a population below 2).
    #[error("settings: {0}")]
    Settings(String),
    /// The optimiser failed.
    #[error("the optimiser failed: {0}")]
    Optimiser(String),
}
