//! The box each fitted value lives in, and the map between it and the unit cube.

use crate::CalibrateError;

/// Lower and upper bounds, one pair per fitted value.
#[derive(Clone, Debug, PartialEq)]
pub struct Bounds {
    lo: Vec<f64>,
    hi: Vec<f64>,
}

impl Bounds {
    /// Bounds from their lower and upper ends.
    ///
    /// # Errors
    /// [`CalibrateError::BoundCount`] for none or unequal lengths, [`CalibrateError::Bounds`] for a
    /// pair that is not finite with `lo < hi`.
    pub fn new(lo: Vec<f64>, hi: Vec<f64>) -> Result<Self, CalibrateError> {
        if lo.is_empty() || lo.len() != hi.len() {
            return Err(CalibrateError::BoundCount { lo: lo.len(), hi: hi.len() });
        }
        for (index, (&l, &h)) in lo.iter().zip(&hi).enumerate() {
            if !(l.is_finite() && h.is_finite() && l < h) {
                return Err(CalibrateError::Bounds { index, lo: l, hi: h });
            }
        }
        Ok(Self { lo, hi })
    }

    /// How many values.
    #[must_use]
    pub fn len(&self) -> usize {
        self.lo.len()
    }

    /// Never: bounds hold at least one value.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.lo.is_empty()
    }

    /// A point of the box in unit coordinates, `(x - lo) / (hi - lo)`.
    ///
    /// # Errors
    /// [`CalibrateError::Start`] for a point outside the box or of the wrong length.
    pub fn to_unit(&self, x: &[f64]) -> Result<Vec<f64>, CalibrateError> {
        let inside =
            x.len() == self.len() && x.iter().zip(self.lo.iter().zip(&self.hi)).all(|(v, (l, h))| l <= v && v <= h);
        if !inside {
            return Err(CalibrateError::Start { start: x.to_vec() });
        }
        Ok(x.iter().zip(self.lo.iter().zip(&self.hi)).map(|(v, (l, h))| (v - l) / (h - l)).collect())
    }

    /// The point of the box at unit coordinates `u`, each folded into `[0, 1]` first (a mirror at
    /// each face: 1.2 is 0.8, -0.3 is 0.3, 2.5 is 0.5), so that any `u` maps inside the box.
    pub fn from_unit(&self, u: &[f64], x: &mut Vec<f64>) {
        x.clear();
        x.extend(u.iter().zip(self.lo.iter().zip(&self.hi)).map(|(&v, (l, h))| l + fold(v) * (h - l)));
    }
}

/// `v` folded into `[0, 1]` by mirrors at 0 and 1 (period 2); a value that is not finite is 0.5.
fn fold(v: f64) -> f64 {
    if !v.is_finite() {
        return 0.5;
    }
    let r = v.rem_euclid(2.0);
    if r > 1.0 { 2.0 - r } else { r }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_are_checked_and_fold_a_point_back_in() {
        assert!(matches!(Bounds::new(vec![1.0], vec![1.0]), Err(CalibrateError::Bounds { index: 0, .. })));
        assert!(matches!(
            Bounds::new(vec![0.0, f64::NAN], vec![1.0, 2.0]),
            Err(CalibrateError::Bounds { index: 1, .. })
        ));
        assert!(matches!(Bounds::new(vec![], vec![]), Err(CalibrateError::BoundCount { .. })));
        let b = Bounds::new(vec![0.0, -1.0], vec![10.0, 1.0]).expect("valid");
        assert_eq!(b.to_unit(&[5.0, 0.5]).expect("inside"), vec![0.5, 0.75]);
        assert!(b.to_unit(&[11.0, 0.0]).is_err());
        let mut x = Vec::new();
        // 1.2 folds to 0.8 (8.0), -0.3 to 0.3 (-1 + 0.6 = -0.4), 2.5 to 0.5.
        b.from_unit(&[1.2, -0.3], &mut x);
        assert!((x[0] - 8.0).abs() < 1e-12 && (x[1] + 0.4).abs() < 1e-12, "{x:?}");
        b.from_unit(&[2.5, f64::INFINITY], &mut x);
        assert!((x[0] - 5.0).abs() < 1e-12 && x[1].abs() < 1e-12, "{x:?}");
    }
}
