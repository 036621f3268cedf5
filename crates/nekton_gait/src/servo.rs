//! The joint servo law: PD (or PID) gains, and the limits of the motor behind them.
//!
//! A geared DC motor driven at its full supply voltage `+-V` gives the torque
//! `tau = +-tau_stall - (tau_stall / omega_0) qd` at the joint rate `qd` (its current is
//! `(+-V - k qd) / R`: the back-EMF grows with speed), so a servo's torque lies between those two
//! lines: below `tau_stall` and falling to 0 at the no-load speed while it drives the joint the way
//! it turns, above `tau_stall` while it brakes against the motion (the back-EMF then adds to the
//! supply). Datasheets give `tau_stall` ("stall torque") and `omega_0` ("speed, s/60 deg, no
//! load"): `omega_0 = (pi / 3) / t_60`.

/// A servo: PD (or PID) gains on the angle error, with its motor's torque and speed limits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PdGains {
    /// Proportional gain, N m/rad.
    pub stiffness: f64,
    /// Derivative gain, N m s/rad.
    pub damping: f64,
    /// Torque limit (the motor's stall torque), N m, applied symmetrically.
    pub max_torque: f64,
    /// Integral gain, N m/(rad s) (0: a PD servo). Its term `K_i integral (q* - q) dt` is held
    /// within the torque limit (no wind-up).
    pub integral: f64,
    /// The motor's no-load speed `omega_0`, rad/s (`None`: no speed limit, the torque limit
    /// alone). With it, the torque in the direction `s = +-1` is at most
    /// `max_torque (1 - s qd / omega_0)`.
    pub no_load_speed: Option<f64>,
    /// The rotor's inertia reflected through the gearbox (MuJoCo's and rapier's armature), kg m^2:
    /// it adds to the joint's own inertia.
    pub rotor_inertia: f64,
    /// Deadband, rad: the proportional and integral terms act on the angle error beyond it, and
    /// not at all within it.
    pub deadband: f64,
}

impl PdGains {
    /// A PD servo with a torque limit only: no integral term, no speed limit, no rotor inertia,
    /// no deadband.
    #[must_use]
    pub const fn pd(stiffness: f64, damping: f64, max_torque: f64) -> Self {
        Self { stiffness, damping, max_torque, integral: 0.0, no_load_speed: None, rotor_inertia: 0.0, deadband: 0.0 }
    }

    /// The angle error the proportional and integral terms see: `e - clamp(e, -b, b)` with `b` the
    /// deadband (`e` itself for no deadband).
    #[must_use]
    pub fn beyond_deadband(&self, error: f64) -> f64 {
        error - error.clamp(-self.deadband, self.deadband)
    }

    /// The largest torque the motor gives in the direction of sign `direction` (+-1) at the joint
    /// rate `rate`: on its line, `max_torque (1 - direction rate / omega_0)` (less than
    /// `max_torque` driving the joint the way it turns, negative past the no-load speed, more
    /// braking against the motion), or `max_torque` without a no-load speed.
    #[must_use]
    pub fn available_torque(&self, direction: f64, rate: f64) -> f64 {
        match self.no_load_speed {
            Some(omega_0) => self.max_torque * (1.0 - direction * rate / omega_0),
            None => self.max_torque,
        }
    }

    /// The torque the PD demand `tau` becomes at the joint rate `rate`: `tau` itself within
    /// [`Self::available_torque`] in its direction, that bound (with the demand's sign) beyond it.
    #[must_use]
    pub fn limit(&self, tau: f64, rate: f64) -> f64 {
        let direction = if tau < 0.0 { -1.0 } else { 1.0 };
        let available = self.available_torque(direction, rate);
        if tau.abs() > available { direction * available } else { tau }
    }

    /// The explicit servo law, `tau = K_p (e - clamp(e, -b, b)) + K_d (qd* - qd)` with
    /// `e = q* - q`, limited by [`Self::limit`].
    #[must_use]
    pub fn torque(&self, angle: f64, rate: f64, target_angle: f64, target_rate: f64) -> f64 {
        let tau = self.stiffness * self.beyond_deadband(target_angle - angle) + self.damping * (target_rate - rate);
        self.limit(tau, rate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pd_pulls_toward_the_target_and_saturates() {
        let g = PdGains::pd(2.0, 0.1, 0.5);
        assert!((g.torque(0.0, 0.0, 0.1, 1.0) - 0.3).abs() < 1e-15);
        assert_eq!(g.torque(0.0, 0.0, 10.0, 0.0), 0.5);
        assert_eq!(g.torque(0.0, 0.0, -10.0, 0.0), -0.5);
    }

    #[test]
    fn the_torque_speed_lines_bound_a_motoring_and_a_braking_servo() {
        // tau_stall 0.4 N m, omega_0 5 rad/s: at 2 rad/s the motor gives 0.4 (1 - 2/5) = 0.24 N m
        // forward, and 0.4 (1 + 2/5) = 0.56 N m against the motion.
        let g = PdGains { no_load_speed: Some(5.0), ..PdGains::pd(100.0, 0.0, 0.4) };
        assert!((g.torque(0.0, 2.0, 1.0, 0.0) - 0.24).abs() < 1e-15);
        assert!((g.torque(0.0, -2.0, -1.0, 0.0) + 0.24).abs() < 1e-15);
        assert!((g.torque(0.0, 2.0, -1.0, 0.0) + 0.56).abs() < 1e-15);
        // Without a no-load speed the stall torque bounds both.
        assert_eq!(PdGains::pd(100.0, 0.0, 0.4).torque(0.0, 2.0, 1.0, 0.0), 0.4);
        // Past the no-load speed the line turns negative: the motor brakes, 0.4 (1 - 6/5) = -0.08.
        assert!((g.torque(0.0, 6.0, 1.0, 0.0) + 0.08).abs() < 1e-15);
        // A demand within the line is left alone: 100 * 0.001 = 0.1 N m.
        assert!((g.torque(0.0, 2.0, 0.001, 0.0) - 0.1).abs() < 1e-15);
    }

    #[test]
    fn a_deadband_hides_small_errors_and_shifts_large_ones() {
        let g = PdGains { deadband: 0.02, ..PdGains::pd(2.0, 0.0, 1.0) };
        assert_eq!(g.torque(0.0, 0.0, 0.015, 0.0), 0.0);
        // 2 (0.1 - 0.02) = 0.16 N m, and the mirror image.
        assert!((g.torque(0.0, 0.0, 0.1, 0.0) - 0.16).abs() < 1e-15);
        assert!((g.torque(0.0, 0.0, -0.1, 0.0) + 0.16).abs() < 1e-15);
    }
}
