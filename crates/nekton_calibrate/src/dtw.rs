//! Dynamic time warping (Sakoe and Chiba 1978): the least total distance between two series when
//! either may be stretched in time, `D(i, j) = d(a_i, b_j) + min(D(i-1, j), D(i, j-1),
//! D(i-1, j-1))`, `D(0, 0) = d(a_0, b_0)`, the answer `D(n-1, m-1)`; `d` the Euclidean distance of
//! two samples (rows of `dims` columns). With a window `w`, only `|i - j| <= max(w, |n - m|)` is
//! allowed (the Sakoe-Chiba band, widened so that the ends can meet).
//!
//! The cost is the band's cells, [`dtw_cells`]: `n` rows of at most `2 band + 1` cells each, one
//! distance of two rows a cell, and nothing is done outside the band (without a window the band is
//! the whole `n x m` table). A band that is a fraction of the rows still grows as the rows
//! squared, so a caller bounds the cells (`nekton_run`'s objective refuses more than
//! [`MAX_DTW_CELLS`]).

use crate::CalibrateError;

/// Most cells of one comparison a caller should ask for: a bound for the objectives that run
/// [`dtw`] at every evaluation (1e8 distances of two rows, about 1.5 s of one core in the dev
/// build, measured through `nekton calibrate --objective dtw`).
pub const MAX_DTW_CELLS: u64 = 100_000_000;

/// The band's half width for series of `n` and `m` rows within `window` (none: the whole table).
fn band(n: usize, m: usize, window: Option<usize>) -> usize {
    window.map_or(usize::MAX, |w| w.max(n.abs_diff(m)))
}

/// The cells [`dtw`] fills for series of `n` and `m` rows within `window`: its cost.
#[must_use]
pub fn dtw_cells(n: usize, m: usize, window: Option<usize>) -> u64 {
    if n == 0 || m == 0 {
        return 0;
    }
    let band = band(n, m, window);
    (0..n).map(|i| ((i.saturating_add(band).min(m - 1) + 1).saturating_sub(i.saturating_sub(band))) as u64).sum()
}

/// The DTW distance between `a` and `b`, each a series of rows of `dims` values stored row after
/// row, within the window `window` (none: unconstrained).
///
/// # Errors
/// [`CalibrateError::Series`] for `dims` of 0, an empty series, a length that is not a whole
/// number of rows, or a value that is not finite.
pub fn dtw(a: &[f64], b: &[f64], dims: usize, window: Option<usize>) -> Result<f64, CalibrateError> {
    let rows = |s: &[f64], name: &str| -> Result<usize, CalibrateError> {
        if dims == 0 || s.is_empty() || !s.len().is_multiple_of(dims) {
            return Err(CalibrateError::Series(format!(
                "{name}: expected a non-empty series of rows of {dims} values, got {} values",
                s.len()
            )));
        }
        if s.iter().any(|v| !v.is_finite()) {
            return Err(CalibrateError::Series(format!("{name}: a value is not finite")));
        }
        Ok(s.len() / dims)
    };
    let (n, m) = (rows(a, "the first series")?, rows(b, "the second series")?);
    let band = band(n, m, window);
    let distance = |i: usize, j: usize| {
        let (x, y) = (&a[i * dims..(i + 1) * dims], &b[j * dims..(j + 1) * dims]);
        x.iter().zip(y).map(|(p, q)| (p - q) * (p - q)).sum::<f64>().sqrt()
    };
    // Two rows of the table suffice, and of each only its band is filled. A cell outside the band
    // is infinite: row i reads row i - 1 within that row's band or at the one cell right of it
    // (its band ends at most one cell sooner), which no row has written, since a band's end only
    // moves right; a row's own cell left of its band holds row i - 2's value, so it is not read.
    let mut previous = vec![f64::INFINITY; m];
    let mut current = vec![f64::INFINITY; m];
    for i in 0..n {
        let lo = i.saturating_sub(band);
        let hi = i.saturating_add(band).min(m - 1);
        for j in lo..=hi {
            let best = if i == 0 && j == 0 {
                0.0
            } else {
                let up = if i > 0 { previous[j] } else { f64::INFINITY };
                let left = if j > lo { current[j - 1] } else { f64::INFINITY };
                let diagonal = if i > 0 && j > 0 { previous[j - 1] } else { f64::INFINITY };
                up.min(left).min(diagonal)
            };
            current[j] = distance(i, j) + best;
        }
        std::mem::swap(&mut previous, &mut current);
    }
    Ok(previous[m - 1])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_four_by_four_example_worked_by_hand() {
        // a = 1 2 3 4, b = 1 3 4 4; |a_i - b_j|:
        //   0 2 3 3 / 1 1 2 2 / 2 0 1 1 / 3 1 0 0, and the cumulative table
        //   0 2 5 8 / 1 1 3 5 / 3 1 2 3 / 6 2 1 1: DTW = 1 (a's 2 and 3 both meet b's 3).
        let (a, b) = ([1.0, 2.0, 3.0, 4.0], [1.0, 3.0, 4.0, 4.0]);
        assert_eq!(dtw(&a, &b, 1, None).expect("valid"), 1.0);
        // A window of 0 allows the diagonal only: 0 + 1 + 1 + 0 = 2.
        assert_eq!(dtw(&a, &b, 1, Some(0)).expect("valid"), 2.0);
        // Symmetric, and zero against itself.
        assert_eq!(dtw(&b, &a, 1, None).expect("valid"), 1.0);
        assert_eq!(dtw(&a, &a, 1, Some(1)).expect("valid"), 0.0);
    }

    #[test]
    fn rows_of_two_columns_use_the_euclidean_distance() {
        // (0, 0) (3, 4) against (0, 0) (0, 0): the best path pairs (3, 4) with a (0, 0): 5.
        assert_eq!(dtw(&[0.0, 0.0, 3.0, 4.0], &[0.0, 0.0, 0.0, 0.0], 2, None).expect("valid"), 5.0);
        // Series of unequal lengths still meet at their ends under a window of 0.
        assert_eq!(dtw(&[0.0, 1.0, 2.0], &[0.0, 2.0], 1, Some(0)).expect("valid"), 1.0);
    }

    /// The whole table, as the equations write it: every cell, nothing reused.
    fn full_table(a: &[f64], b: &[f64], window: Option<usize>) -> f64 {
        let (n, m) = (a.len(), b.len());
        let band = window.map_or(usize::MAX, |w| w.max(n.abs_diff(m)));
        let mut d = vec![vec![f64::INFINITY; m]; n];
        for i in 0..n {
            for j in 0..m {
                if i.abs_diff(j) > band {
                    continue;
                }
                let best = if i == 0 && j == 0 {
                    0.0
                } else {
                    let up = if i > 0 { d[i - 1][j] } else { f64::INFINITY };
                    let left = if j > 0 { d[i][j - 1] } else { f64::INFINITY };
                    let diagonal = if i > 0 && j > 0 { d[i - 1][j - 1] } else { f64::INFINITY };
                    up.min(left).min(diagonal)
                };
                d[i][j] = ((a[i] - b[j]) * (a[i] - b[j])).sqrt() + best;
            }
        }
        d[n - 1][m - 1]
    }

    #[test]
    fn the_band_alone_gives_the_whole_tables_answer() {
        // Series of every length from 1 to 9 against 1 to 9, every window from 0 to 10 and none:
        // filling only the band gives the full table's value bit for bit, in the band's cells.
        let series =
            |len: usize, seed: f64| -> Vec<f64> { (0..len).map(|k| (seed * (k as f64 + 1.0)).sin()).collect() };
        for n in 1..=9 {
            for m in 1..=9 {
                let (a, b) = (series(n, 1.3), series(m, 0.7));
                for window in (0..=10).map(Some).chain([None]) {
                    let want = full_table(&a, &b, window);
                    assert_eq!(
                        dtw(&a, &b, 1, window).expect("valid").to_bits(),
                        want.to_bits(),
                        "{n} x {m}, {window:?}"
                    );
                    let band = window.map_or(usize::MAX, |w| w.max(n.abs_diff(m)));
                    let cells =
                        (0..n).flat_map(|i| (0..m).map(move |j| (i, j))).filter(|&(i, j)| i.abs_diff(j) <= band);
                    assert_eq!(dtw_cells(n, m, window), cells.count() as u64, "{n} x {m}, {window:?}");
                }
            }
        }
        // The cost: a band of 10 over 1000 rows is 1000 x 21 cells less the corners' 110.
        assert_eq!(dtw_cells(1000, 1000, Some(10)), 21_000 - 110);
        assert_eq!(dtw_cells(1000, 1000, None), 1_000_000);
    }

    #[test]
    fn series_that_cannot_be_compared_are_refused() {
        assert!(dtw(&[], &[1.0], 1, None).is_err());
        assert!(dtw(&[1.0, 2.0, 3.0], &[1.0, 2.0], 2, None).is_err());
        assert!(dtw(&[1.0, f64::NAN], &[1.0], 1, None).is_err());
        assert!(dtw(&[1.0], &[1.0], 0, None).is_err());
    }
}
