//! Orientation angles that stay continuous along a run.
//!
//! The Z-Y-X angles `(roll, pitch, yaw)` of `R = R_z(yaw) R_y(pitch) R_x(roll)` have two solutions
//! for every orientation: `(roll, pitch, yaw)` with the pitch in `[-90, 90]` deg, as `asin` and
//! `atan2` give it, and `(roll + 180, 180 - pitch, yaw + 180)` (for either sign convention of the
//! pitch), since `R_z(y + pi) R_y(pi - p) R_x(r + pi) = R_z(y) R_y(p) R_x(r)`. Taken from the
//! formulas alone, a body that pitches through the vertical folds back at 90 deg while its yaw and
//! roll jump by 180 deg, and every angle wraps at +-180 deg. Along a run each sample takes the
//! solution, and the whole turns, nearest the sample before: a body looping in pitch reads 0, 90,
//! 180, 270, 360 deg, its yaw and roll unchanged.

/// The continuous Z-Y-X angles of a run's samples, degrees.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContinuousAngles {
    last: Option<[f64; 3]>,
}

/// `value` plus the whole turns that bring it nearest `to`, degrees.
fn nearest(value: f64, to: f64) -> f64 {
    value - 360.0 * ((value - to) / 360.0).round()
}

impl ContinuousAngles {
    /// No sample yet.
    #[must_use]
    pub const fn new() -> Self {
        Self { last: None }
    }

    /// This sample's `(roll, pitch, yaw)` (as the formulas give them, the pitch in
    /// `[-90, 90]`), as the solution and turns nearest the sample before; the first sample as it
    /// is.
    pub fn next(&mut self, [roll, pitch, yaw]: [f64; 3]) -> [f64; 3] {
        let chosen = match self.last {
            None => [roll, pitch, yaw],
            Some(last) => {
                let place = |angles: [f64; 3]| -> [f64; 3] { std::array::from_fn(|i| nearest(angles[i], last[i])) };
                let distance = |a: &[f64; 3]| -> f64 { (0..3).map(|i| (a[i] - last[i]).abs()).sum() };
                let (first, second) = (place([roll, pitch, yaw]), place([roll + 180.0, 180.0 - pitch, yaw + 180.0]));
                if distance(&second) < distance(&first) { second } else { first }
            }
        };
        self.last = Some(chosen);
        chosen
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DQuat, DVec3};

    /// Nose-up pitch, roll and yaw of a rotation by the formulas: `asin(x_z)`, `atan2(y_z, z_z)`,
    /// `atan2(x_y, x_x)`, degrees.
    fn formulas(r: DQuat) -> [f64; 3] {
        let (x, y, z) = (r * DVec3::X, r * DVec3::Y, r * DVec3::Z);
        [y.z.atan2(z.z).to_degrees(), x.z.clamp(-1.0, 1.0).asin().to_degrees(), x.y.atan2(x.x).to_degrees()]
    }

    #[test]
    fn a_body_looping_in_pitch_reads_a_whole_turn() {
        // Nose up about -y (the left axis is +y: a turn about -y lifts the nose), 0.73 deg a
        // sample (never exactly vertical, where yaw and roll are not defined), 1000 samples: two
        // loops; a yaw of 30 deg held all the while.
        let mut angles = ContinuousAngles::new();
        for k in 0..=1000 {
            let up = 0.73 * f64::from(k);
            let r = DQuat::from_rotation_z(30_f64.to_radians()) * DQuat::from_rotation_y(-up.to_radians());
            let got = angles.next(formulas(r));
            assert!((got[1] - up).abs() < 1e-7, "sample {k}: pitch {} for {up}", got[1]);
            assert!(got[0].abs() < 1e-7 && (got[2] - 30.0).abs() < 1e-7, "sample {k}: roll and yaw {got:?}");
        }
    }

    #[test]
    fn a_yaw_past_half_a_turn_keeps_counting() {
        let mut angles = ContinuousAngles::new();
        for k in 0..=400 {
            let got = angles.next(formulas(DQuat::from_rotation_z(f64::from(k).to_radians())));
            assert!((got[2] - f64::from(k)).abs() < 1e-9 && got[1].abs() < 1e-9, "sample {k}: {got:?}");
        }
    }

    #[test]
    fn a_barrel_roll_is_a_roll_not_a_pitch() {
        // Rolling about the nose through 180 deg: the level nose keeps the pitch at 0.
        let mut angles = ContinuousAngles::new();
        for k in 0..=360 {
            let got = angles.next(formulas(DQuat::from_rotation_x(f64::from(k).to_radians())));
            assert!(got[1].abs() < 1e-9 && (got[0] - f64::from(k)).abs() < 1e-9, "sample {k}: {got:?}");
        }
    }
}
