//! Phase-lag undulation (`docs/physics.md` section 7).

use crate::JointCommand;
use crate::ramp::smoothstep;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// How the amplitude grows along the body.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Envelope {
    /// Lateral undulation: `g(i) = 1` on every joint.
    #[default]
    Lateral,
    /// Eel-like: `g(i) = i / (n + 2)` for joint `i` of `n` from the head, rising toward the tail.
    /// Kelasidi et al. write `(n_l - i')/(n_l + 1)` with the links numbered from the tail and
    /// `n_l = n + 1` the number of links; renumbered from the head (`i = n_l - i'`) that is
    /// `i / (n_l + 1) = i / (n + 2)`.
    EelLike,
}

/// Phase-lag undulation of `n` joints numbered from the head (1) to the tail (n):
/// `phi_i(t) = s(t) alpha g(i) sin(w t - (i - 1) delta) + phi_0`, `w = 2 pi f`, so that the wave
/// runs tail-ward; `s(t)` is the smooth start of [`smoothstep`] over `ramp` seconds.
///
/// Source: Kelasidi et al., "Modeling of underwater snake robots", ICRA 2014, eq. 22.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhaseLagWave {
    /// Joint amplitude `alpha`, rad.
    pub amplitude: f64,
    /// Frequency `f`, Hz.
    pub frequency: f64,
    /// Phase lag between neighbouring joints `delta`, rad (positive: the wave runs tail-ward).
    pub phase_lag: f64,
    /// Offset `phi_0`, rad (a non-zero offset turns the robot).
    pub offset: f64,
    /// Amplitude envelope along the body.
    pub envelope: Envelope,
    /// Duration of the smooth start, s.
    pub ramp: f64,
}

impl PhaseLagWave {
    /// The command of joint `i` (1-based, from the head) of `n` at time `t`.
    #[must_use]
    pub fn command(&self, i: usize, n: usize, t: f64) -> JointCommand {
        let g = match self.envelope {
            Envelope::Lateral => 1.0,
            Envelope::EelLike => i as f64 / (n as f64 + 2.0),
        };
        let w = TAU * self.frequency;
        let phase = w * t - (i as f64 - 1.0) * self.phase_lag;
        let (s, ds) = smoothstep(t, self.ramp);
        let a = self.amplitude * g;
        JointCommand {
            angle: s * a * phase.sin() + s * self.offset,
            rate: ds * a * phase.sin() + s * a * w * phase.cos() + ds * self.offset,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wave() -> PhaseLagWave {
        PhaseLagWave {
            amplitude: 0.3,
            frequency: 1.0,
            phase_lag: 0.5,
            offset: 0.0,
            envelope: Envelope::Lateral,
            ramp: 0.0,
        }
    }

    #[test]
    fn the_wave_travels_tail_ward() {
        // Joint 2 reaches the crest that joint 1 had, delta / w seconds later.
        let w = wave();
        let delay = 0.5 / TAU;
        let t = 0.1;
        assert!((w.command(1, 4, t).angle - w.command(2, 4, t + delay).angle).abs() < 1e-12);
    }

    #[test]
    fn rate_is_the_derivative_of_angle() {
        let w = PhaseLagWave { ramp: 1.0, offset: 0.1, envelope: Envelope::EelLike, ..wave() };
        let (t, h) = (0.37, 1e-6);
        let numeric = (w.command(3, 4, t + h).angle - w.command(3, 4, t - h).angle) / (2.0 * h);
        assert!((numeric - w.command(3, 4, t).rate).abs() < 1e-6);
    }

    #[test]
    fn eel_envelope_grows_toward_the_tail() {
        let w = PhaseLagWave { envelope: Envelope::EelLike, phase_lag: 0.0, ..wave() };
        // Four joints, five links: Kelasidi's (5 - i')/6 for i' = 4..1 from the tail, i.e.
        // 1/6 .. 4/6 from the head.
        let t = 0.25; // sin = 1
        assert!((w.command(1, 4, t).angle - 0.3 / 6.0).abs() < 1e-12);
        assert!((w.command(4, 4, t).angle - 0.3 * 4.0 / 6.0).abs() < 1e-12);
    }
}
