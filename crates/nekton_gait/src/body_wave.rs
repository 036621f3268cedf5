//! Lighthill's travelling body wave (`docs/physics.md` sections 4 and 7).

use std::f64::consts::TAU;

/// The lateral displacement of a swimming body, `xi` measured from the nose toward the tail:
/// `h(xi, t) = A(xi) sin(k xi - w t)`, `A(xi) = H + c1 xi + c2 xi^2`, `k = 2 pi / lambda`,
/// `w = 2 pi f`; the wave travels tail-ward at `c = w / k`. `H` alone gives the constant-amplitude
/// wave of Lighthill's small-amplitude theory; `c1`, `c2` the carangiform envelope of paper 000.
///
/// Source: Lighthill, "Note on the swimming of slender fish", J. Fluid Mech. 9 (1960); paper 000,
/// eq. 1 (written there as sin(kx + wt) with its own x: the physics kept is the tail-ward travel).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyWave {
    /// Constant part of the amplitude `H`, m.
    pub amplitude: f64,
    /// Linear envelope coefficient `c1` (dimensionless).
    pub c1: f64,
    /// Quadratic envelope coefficient `c2`, 1/m.
    pub c2: f64,
    /// Wavelength `lambda`, m.
    pub wavelength: f64,
    /// Frequency `f`, Hz.
    pub frequency: f64,
}

/// `h` and its derivatives at one point and time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WaveState {
    /// `h`, m.
    pub h: f64,
    /// `dh/dxi`.
    pub h_x: f64,
    /// `dh/dt`, m/s.
    pub h_t: f64,
    /// `d2h/dt2`, m/s^2.
    pub h_tt: f64,
    /// `d2h/dxi dt`, 1/s.
    pub h_xt: f64,
    /// `d3h/dxi dt2`, 1/s^2.
    pub h_xtt: f64,
}

impl WaveState {
    /// The turn `psi = atan(-dh/dxi)` of the body's tangent from the heading, rad: the angle of a
    /// link that lies along the wave pointing head-ward (`xi` runs tail-ward, so the slope seen
    /// from the heading is `-dh/dxi`), positive toward the lateral axis.
    #[must_use]
    pub fn tangent_angle(&self) -> f64 {
        (-self.h_x).atan()
    }

    /// `d psi / dt = -h_xt / (1 + h_x^2)`, rad/s.
    #[must_use]
    pub fn tangent_rate(&self) -> f64 {
        -self.h_xt / (1.0 + self.h_x * self.h_x)
    }

    /// `d2 psi / dt2 = -h_xtt / (1 + h_x^2) + 2 h_x h_xt^2 / (1 + h_x^2)^2`, rad/s^2.
    #[must_use]
    pub fn tangent_acceleration(&self) -> f64 {
        let slope2 = 1.0 + self.h_x * self.h_x;
        -self.h_xtt / slope2 + 2.0 * self.h_x * self.h_xt * self.h_xt / (slope2 * slope2)
    }
}

impl BodyWave {
    /// Wavenumber `k`, 1/m.
    #[must_use]
    pub fn wavenumber(&self) -> f64 {
        TAU / self.wavelength
    }

    /// Angular frequency `w`, rad/s.
    #[must_use]
    pub fn angular_frequency(&self) -> f64 {
        TAU * self.frequency
    }

    /// Wave speed `c = w / k`, m/s.
    #[must_use]
    pub fn speed(&self) -> f64 {
        self.angular_frequency() / self.wavenumber()
    }

    /// `h` and its derivatives at `xi` (m from the nose) and time `t`.
    #[must_use]
    pub fn at(&self, xi: f64, t: f64) -> WaveState {
        let (k, w) = (self.wavenumber(), self.angular_frequency());
        let a = self.amplitude + self.c1 * xi + self.c2 * xi * xi;
        let a_x = self.c1 + 2.0 * self.c2 * xi;
        let phase = k * xi - w * t;
        let (s, c) = phase.sin_cos();
        WaveState {
            h: a * s,
            h_x: a_x * s + a * k * c,
            h_t: -a * w * c,
            h_tt: -a * w * w * s,
            h_xt: -a_x * w * c + a * k * w * s,
            h_xtt: -a_x * w * w * s - a * k * w * w * c,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_finite_differences() {
        let wave = BodyWave { amplitude: 0.01, c1: 0.05, c2: 0.3, wavelength: 0.3, frequency: 2.0 };
        let (xi, t, d) = (0.17, 0.123, 1e-6);
        let s = wave.at(xi, t);
        let dx = |f: fn(&WaveState) -> f64| (f(&wave.at(xi + d, t)) - f(&wave.at(xi - d, t))) / (2.0 * d);
        let dt = |f: fn(&WaveState) -> f64| (f(&wave.at(xi, t + d)) - f(&wave.at(xi, t - d))) / (2.0 * d);
        assert!((dx(|w| w.h) - s.h_x).abs() < 1e-7);
        assert!((dt(|w| w.h) - s.h_t).abs() < 1e-7);
        assert!((dt(|w| w.h_t) - s.h_tt).abs() < 1e-6);
        assert!((dt(|w| w.h_x) - s.h_xt).abs() < 1e-6);
        assert!((dt(|w| w.h_xt) - s.h_xtt).abs() < 1e-5);
    }

    #[test]
    fn the_wave_travels_tail_ward_at_c() {
        // lambda = 0.3 m, f = 2 Hz: c = 0.6 m/s (docs/validation.md A9).
        let wave = BodyWave { amplitude: 0.01, c1: 0.0, c2: 0.0, wavelength: 0.3, frequency: 2.0 };
        assert!((wave.speed() - 0.6).abs() < 1e-12);
        assert!((wave.at(0.05, 0.1).h - wave.at(0.05 + 0.6 * 0.02, 0.12).h).abs() < 1e-12);
    }
}
