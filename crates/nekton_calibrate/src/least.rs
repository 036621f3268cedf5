//! The least of many evaluations, offered in any order from any thread.

use std::sync::{Mutex, PoisonError};

/// The least of the evaluations offered to it: the least value, a tie going to the point of least
/// bits (compared value by value), so that the order in which threads finish decides nothing and
/// the same evaluations give the same least, bit for bit. A NaN value is never the least. Each
/// point carries `T` beside it (the terms of its error, say), made only when it is the least so
/// far.
#[derive(Debug)]
pub struct Least<T> {
    slot: Mutex<Option<(f64, Vec<f64>, T)>>,
}

impl<T> Default for Least<T> {
    fn default() -> Self {
        Self { slot: Mutex::new(None) }
    }
}

impl<T> Least<T> {
    /// None offered yet.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Offers the evaluation `value` at `point`, with `extra()` beside it if it is the least so far.
    pub fn offer(&self, value: f64, point: &[f64], extra: impl FnOnce() -> T) {
        if value.is_nan() {
            return;
        }
        let mut slot = self.slot.lock().unwrap_or_else(PoisonError::into_inner);
        let least = match &*slot {
            None => true,
            Some((v, p, _)) => value < *v || (value == *v && bits(point).lt(bits(p))),
        };
        if least {
            *slot = Some((value, point.to_vec(), extra()));
        }
    }

    /// The least value, its point and what came with it; `None` if nothing but NaN was offered.
    #[must_use]
    pub fn into_inner(self) -> Option<(f64, Vec<f64>, T)> {
        self.slot.into_inner().unwrap_or_else(PoisonError::into_inner)
    }
}

fn bits(x: &[f64]) -> impl Iterator<Item = u64> {
    x.iter().map(|v| v.to_bits())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_least_is_the_same_whatever_the_order_and_ignores_nan() {
        let offers =
            [(2.0, [0.0, 1.0]), (1.0, [0.5, 0.5]), (f64::NAN, [9.0, 9.0]), (1.0, [0.25, 3.0]), (3.0, [1.0, 1.0])];
        let forward = Least::new();
        for (k, (v, p)) in offers.iter().enumerate() {
            forward.offer(*v, p, || k);
        }
        let backward = Least::new();
        for (k, (v, p)) in offers.iter().enumerate().rev() {
            backward.offer(*v, p, || k);
        }
        // 1.0 twice: the tie goes to the point of least bits, [0.25, 3.0] (0.25 < 0.5).
        assert_eq!(forward.into_inner(), Some((1.0, vec![0.25, 3.0], 3)));
        assert_eq!(backward.into_inner(), Some((1.0, vec![0.25, 3.0], 3)));
        let nothing: Least<()> = Least::new();
        nothing.offer(f64::NAN, &[1.0], || ());
        assert_eq!(nothing.into_inner(), None);
    }
}
