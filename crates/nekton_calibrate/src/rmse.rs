//! The root-mean-square difference of two series sampled at the same instants,
//! `sqrt(sum_k |a_k - b_k|^2 / n)` over the `n` rows (`|.|` the Euclidean norm of a row).

use crate::CalibrateError;

/// The RMSE between `a` and `b`, rows of `dims` values stored row after row, of equal length.
///
/// # Errors
/// [`CalibrateError::Series`] for `dims` of 0, empty or unequal series, a partial row, or a value
/// that is not finite.
pub fn rmse(a: &[f64], b: &[f64], dims: usize) -> Result<f64, CalibrateError> {
    if dims == 0 || a.is_empty() || a.len() != b.len() || !a.len().is_multiple_of(dims) {
        return Err(CalibrateError::Series(format!(
            "expected two non-empty series of equal length in rows of {dims} values, got {} and {} values",
            a.len(),
            b.len()
        )));
    }
    if a.iter().chain(b).any(|v| !v.is_finite()) {
        return Err(CalibrateError::Series("a value is not finite".to_owned()));
    }
    let sum: f64 = a.iter().zip(b).map(|(p, q)| (p - q) * (p - q)).sum();
    Ok((sum / (a.len() / dims) as f64).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rmse_by_hand() {
        // Rows (0, 0) and (3, 4) against zero: sqrt((0 + 25) / 2) = 3.5355339.
        let e = rmse(&[0.0, 0.0, 3.0, 4.0], &[0.0; 4], 2).expect("valid");
        assert!((e - 3.535_533_905_932_737_6).abs() < 1e-15, "{e}");
        assert!(rmse(&[1.0], &[1.0, 2.0], 1).is_err());
    }
}
