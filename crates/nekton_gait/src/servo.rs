//! The PD joint servo law.

/// PD (or PID) gains with a torque limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PdGains {
    /// Proportional gain, N m/rad.
    pub stiffness: f64,
    /// Derivative gain, N m s/rad.
    pub damping: f64,
    /// Torque limit, N m (applied symmetrically).
    pub max_torque: f64,
    /// Integral gain, N m/(rad s) (0: a PD servo). Its term `K_i integral (q* - q) dt` is held
    /// within the torque limit (no wind-up).
    pub integral: f64,
}

impl PdGains {
    /// `tau = clamp(K_p (q* - q) + K_d (qd* - qd), -tau_max, tau_max)`.
    #[must_use]
    pub fn torque(&self, angle: f64, rate: f64, target_angle: f64, target_rate: f64) -> f64 {
        let tau = self.stiffness * (target_angle - angle) + self.damping * (target_rate - rate);
        tau.clamp(-self.max_torque, self.max_torque)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pd_pulls_toward_the_target_and_saturates() {
        let g = PdGains { stiffness: 2.0, damping: 0.1, max_torque: 0.5, integral: 0.0 };
        assert!((g.torque(0.0, 0.0, 0.1, 1.0) - 0.3).abs() < 1e-15);
        assert_eq!(g.torque(0.0, 0.0, 10.0, 0.0), 0.5);
        assert_eq!(g.torque(0.0, 0.0, -10.0, 0.0), -0.5);
    }
}
