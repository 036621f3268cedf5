//! Smooth start of a gait.

/// The smoothstep ramp `s(u) = 3u^2 - 2u^3`, `u = t / T` clamped to [0, 1], and its time
/// derivative `ds/dt = 6 u (1 - u) / T`: it starts and ends with zero slope, so that a gait
/// multiplied by it starts from rest without a jump in angle or rate. `T <= 0` means no ramp.
#[must_use]
pub fn smoothstep(t: f64, duration: f64) -> (f64, f64) {
    if duration <= 0.0 || t >= duration {
        return (1.0, 0.0);
    }
    if t <= 0.0 {
        return (0.0, 0.0);
    }
    let u = t / duration;
    (u * u * (3.0 - 2.0 * u), 6.0 * u * (1.0 - u) / duration)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramp_rises_from_zero_to_one_with_zero_end_slopes() {
        assert_eq!(smoothstep(0.0, 2.0), (0.0, 0.0));
        assert_eq!(smoothstep(1.0, 2.0), (0.5, 0.75));
        assert_eq!(smoothstep(2.0, 2.0), (1.0, 0.0));
        assert_eq!(smoothstep(5.0, 0.0), (1.0, 0.0));
    }
}
