//! Trajectory tables: a joint angle through given `(time, angle)` corners, repeated with a
//! period, interpolated by a shape-preserving cubic (Fritsch-Carlson "pchip": monotone between
//! corners, no overshoot, continuous in angle and rate).
//!
//! Source: Fritsch and Carlson, "Monotone piecewise cubic interpolation", SIAM J. Numer. Anal.
//! 17 (1980); the slopes are MATLAB's `pchip` (weighted harmonic means inside, the
//! three-point formula at the ends).

use crate::JointCommand;

/// One joint's trajectory: strictly increasing times from 0 to the period, angles in rad.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    times: Vec<f64>,
    angles: Vec<f64>,
    slopes: Vec<f64>,
}

/// Why a table cannot be used.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TrajectoryError {
    /// Fewer than two rows.
    TooShort,
    /// Times not strictly increasing (the row index).
    NotIncreasing(usize),
    /// A value is not finite (the row index).
    NotFinite(usize),
}

impl Trajectory {
    /// A trajectory through the rows `(time, angle)`.
    pub fn new(rows: &[(f64, f64)]) -> Result<Self, TrajectoryError> {
        if rows.len() < 2 {
            return Err(TrajectoryError::TooShort);
        }
        for (i, r) in rows.iter().enumerate() {
            if !(r.0.is_finite() && r.1.is_finite()) {
                return Err(TrajectoryError::NotFinite(i));
            }
            if i > 0 && r.0 <= rows[i - 1].0 {
                return Err(TrajectoryError::NotIncreasing(i));
            }
        }
        let times: Vec<f64> = rows.iter().map(|r| r.0).collect();
        let angles: Vec<f64> = rows.iter().map(|r| r.1).collect();
        let n = rows.len();
        let h: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
        let delta: Vec<f64> = (0..n - 1).map(|k| (angles[k + 1] - angles[k]) / h[k]).collect();
        let mut slopes = vec![0.0; n];
        if n == 2 {
            slopes = vec![delta[0]; 2];
        } else {
            for k in 1..n - 1 {
                if delta[k - 1] * delta[k] > 0.0 {
                    let (w1, w2) = (2.0 * h[k] + h[k - 1], h[k] + 2.0 * h[k - 1]);
                    slopes[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
                }
            }
            let end = |h0: f64, h1: f64, d0: f64, d1: f64| {
                let d = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
                if d.signum() != d0.signum() {
                    0.0
                } else if d0.signum() != d1.signum() && d.abs() > 3.0 * d0.abs() {
                    3.0 * d0
                } else {
                    d
                }
            };
            slopes[0] = end(h[0], h[1], delta[0], delta[1]);
            slopes[n - 1] = end(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
        }
        Ok(Self { times, angles, slopes })
    }

    /// The angle and rate at `t` (held at the ends).
    #[must_use]
    pub fn at(&self, t: f64) -> JointCommand {
        let n = self.times.len();
        if t <= self.times[0] {
            return JointCommand { angle: self.angles[0], rate: 0.0 };
        }
        if t >= self.times[n - 1] {
            return JointCommand { angle: self.angles[n - 1], rate: 0.0 };
        }
        let k = self.times.partition_point(|&x| x <= t) - 1;
        let h = self.times[k + 1] - self.times[k];
        let s = (t - self.times[k]) / h;
        let (y0, y1, m0, m1) = (self.angles[k], self.angles[k + 1], self.slopes[k] * h, self.slopes[k + 1] * h);
        let (s2, s3) = (s * s, s * s * s);
        let angle =
            (2.0 * s3 - 3.0 * s2 + 1.0) * y0 + (s3 - 2.0 * s2 + s) * m0 + (-2.0 * s3 + 3.0 * s2) * y1 + (s3 - s2) * m1;
        let rate = ((6.0 * s2 - 6.0 * s) * y0
            + (3.0 * s2 - 4.0 * s + 1.0) * m0
            + (-6.0 * s2 + 6.0 * s) * y1
            + (3.0 * s2 - 2.0 * s) * m1)
            / h;
        JointCommand { angle, rate }
    }

    /// The last time of the table, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.times[self.times.len() - 1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_through_its_corners_without_overshoot() {
        let t = Trajectory::new(&[(0.0, 0.0), (0.36, 1.5), (0.65, 1.5), (1.01, 0.75), (1.4, 0.0), (3.0, 0.0)])
            .expect("valid");
        for (time, angle) in [(0.0, 0.0), (0.36, 1.5), (0.65, 1.5), (1.01, 0.75), (3.0, 0.0)] {
            assert!((t.at(time).angle - angle).abs() < 1e-12, "at {time}");
        }
        // Flat between two equal corners (monotone: no bump), and within [0, 90 deg] throughout.
        for i in 0..3000 {
            let a = t.at(i as f64 * 1e-3).angle;
            assert!((-1e-12..=1.5 + 1e-12).contains(&a), "{a} at {i} ms");
        }
        assert!((t.at(0.5).angle - 1.5).abs() < 1e-12);
    }

    #[test]
    fn rate_is_the_derivative_and_continuous() {
        let t = Trajectory::new(&[(0.0, 0.0), (0.4, 0.0), (0.6, 1.43), (0.99, 1.43), (1.0, 0.5)]).expect("valid");
        let h = 1e-7;
        for time in [0.45, 0.5, 0.7, 0.995] {
            let numeric = (t.at(time + h).angle - t.at(time - h).angle) / (2.0 * h);
            assert!((numeric - t.at(time).rate).abs() < 1e-4 * numeric.abs().max(1.0), "at {time}");
        }
        let (a, b) = (t.at(0.6 - 1e-9).rate, t.at(0.6 + 1e-9).rate);
        assert!((a - b).abs() < 1e-5);
    }

    #[test]
    fn times_must_increase() {
        assert_eq!(Trajectory::new(&[(0.0, 0.0), (0.5, 1.0), (0.5, 2.0)]), Err(TrajectoryError::NotIncreasing(2)));
        assert_eq!(Trajectory::new(&[(0.0, 0.0)]), Err(TrajectoryError::TooShort));
    }
}
