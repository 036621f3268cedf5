//! Upper bounds on magnitudes. Each is generous for any robot in water (ten times and more the
//! largest a lab or an AUV builds) and keeps the forces it makes, at the speeds the engine allows,
//! far inside rapier's f32: a value beyond one is a slip (a unit, an exponent), not a robot, and
//! unrefused it only diverges at the first steps. Re-exported by [`rules`](super::rules).

use super::Problem;
use glam::DVec3;
use nekton_hydro::fin::CoefficientLaw;

/// Strongest gravity, m/s^2: ten times the Earth's.
pub const MAX_GRAVITY: f64 = 100.0;

/// Densest fluid, kg/m^3 (mercury is 1.35e4).
pub const MAX_DENSITY: f64 = 2.0e4;

/// Most viscous fluid, Pa s (glycerol is 1.4, honey about 10).
pub const MAX_VISCOSITY: f64 = 1.0e3;

/// Fastest current, tow or wave speed, m/s: twice the default divergence bound of 50 m/s.
pub const MAX_SPEED: f64 = 100.0;

/// Heaviest link, kg, its added mass included: 100 t.
pub const MAX_MASS: f64 = 1.0e5;

/// Largest volume a link displaces, m^3: ten times what the heaviest link displaces in water.
pub const MAX_VOLUME: f64 = 1.0e3;

/// Largest moment of inertia of a link, kg m^2, its added inertia included: 100 t at 10 m.
pub const MAX_INERTIA: f64 = 1.0e7;

/// Largest quantity per metre, kg/m: a drag factor `1/2 rho C_D A` (water, C_D = 2, 100 m^2), a
/// lumped resistance, or an added mass per length.
pub const MAX_PER_METRE: f64 = 1.0e5;

/// Largest dimensionless coefficient (drag, lift, MuJoCo's fluid coefficients): plates have 2.
pub const MAX_COEFFICIENT: f64 = 1.0e3;

/// Largest servo gain (stiffness N m/rad, damping N m s/rad, integral N m/(rad s)) or torque
/// limit (N m): the papers' servos have at most 1e2, the towed rig's 1e4; a gain of 1e9 on a
/// light link leaves rapier's f32 joint-space matrix without the link's own inertia.
pub const MAX_GAIN: f64 = 1.0e6;

/// Fastest servo motor, rad/s (a no-load speed): about 100 000 rev/min, ten times a hobby
/// servo's motor before its gearbox.
pub const MAX_JOINT_SPEED: f64 = 1.0e4;

/// Widest servo deadband, rad: a quarter turn (hobby servos have under a degree).
pub const MAX_DEADBAND: f64 = std::f64::consts::FRAC_PI_2;

/// Largest prescribed load, N or N m: 100 t at ten times the Earth's gravity.
pub const MAX_LOAD: f64 = 1.0e7;

/// Largest angle of a gait (an amplitude, a phase lag, an offset, a table's angle), degrees: a
/// full turn.
pub const MAX_ANGLE_DEG: f64 = 360.0;

/// A finite number whose size is at most `max` (`unit` names what it is measured in).
///
/// # Errors
/// [`Problem::NotFinite`] or [`Problem::TooLarge`].
pub fn bounded(value: f64, max: f64, unit: &'static str) -> Result<f64, Problem> {
    if !value.is_finite() {
        return Err(Problem::NotFinite(value));
    }
    if value.abs() <= max { Ok(value) } else { Err(Problem::TooLarge { value, max, unit }) }
}

/// A finite number from 0 to `max`.
///
/// # Errors
/// [`Problem::Negative`] or [`Problem::TooLarge`].
pub fn bounded_non_negative(value: f64, max: f64, unit: &'static str) -> Result<f64, Problem> {
    super::rules::non_negative(value)?;
    bounded(value, max, unit)
}

/// A finite number above 0 and at most `max`.
///
/// # Errors
/// [`Problem::NotPositive`] or [`Problem::TooLarge`].
pub fn bounded_positive(value: f64, max: f64, unit: &'static str) -> Result<f64, Problem> {
    super::rules::positive(value)?;
    bounded(value, max, unit)
}

/// Three finite numbers, each at most `max` in size.
///
/// # Errors
/// [`Problem::NotFiniteVector`] or [`Problem::TooLarge`] (its largest component).
pub fn bounded_vector(v: DVec3, max: f64, unit: &'static str) -> Result<DVec3, Problem> {
    super::rules::finite_vector(v)?;
    let largest = v.abs().max_element();
    if largest <= max { Ok(v) } else { Err(Problem::TooLarge { value: largest, max, unit }) }
}

/// Three finite numbers from 0 to `max`.
///
/// # Errors
/// [`Problem::NotFiniteVector`], [`Problem::NegativeVector`] or [`Problem::TooLarge`].
pub fn bounded_non_negative_vector(v: DVec3, max: f64, unit: &'static str) -> Result<DVec3, Problem> {
    super::rules::non_negative_vector(v)?;
    bounded_vector(v, max, unit)
}

/// Most rows of a coefficient or trajectory table, and most strips of a drag law: each is looked
/// up or summed every step.
pub const MAX_TABLE_ROWS: usize = 10_000;

/// A blade-element fin's coefficient law: coefficients from 0 (signed in a table) to
/// [`MAX_COEFFICIENT`], an aspect ratio up to `MAX_ASPECT_RATIO`, an Oswald efficiency in (0, 1],
/// a stall angle in (0, pi/2], a table of at most [`MAX_TABLE_ROWS`] rows (aspect ratio: the
/// rules' `MAX_ASPECT_RATIO`).
///
/// # Errors
/// The first value out of its range.
pub fn fin_law(law: &CoefficientLaw) -> Result<(), Problem> {
    let coefficient = |v: f64| bounded_non_negative(v, MAX_COEFFICIENT, "").map(|_| ());
    match law {
        CoefficientLaw::FlatPlate { cn_max, cd0 } => {
            coefficient(*cn_max)?;
            coefficient(*cd0)
        }
        CoefficientLaw::ThinAirfoil { aspect_ratio, cd0, oswald, stall, cn_max } => {
            bounded_positive(*aspect_ratio, super::rules::MAX_ASPECT_RATIO, "")?;
            coefficient(*cd0)?;
            bounded_positive(*oswald, 1.0, "")?;
            bounded_positive(*stall, std::f64::consts::FRAC_PI_2, "rad")?;
            coefficient(*cn_max)
        }
        CoefficientLaw::Labriform | CoefficientLaw::LabriformAsPrinted => Ok(()),
        CoefficientLaw::Sided { front, back } => {
            fin_law(front)?;
            fin_law(back)
        }
        CoefficientLaw::Scaled { law, factor } => {
            coefficient(*factor)?;
            fin_law(law)
        }
        CoefficientLaw::Table(rows) => {
            super::rules::count(rows.len(), 1, MAX_TABLE_ROWS, "table rows")?;
            rows.iter().try_for_each(|&(alpha, cl, cd)| {
                super::rules::finite(alpha)?;
                bounded(cl, MAX_COEFFICIENT, "")?;
                bounded(cd, MAX_COEFFICIENT, "").map(|_| ())
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_refuse_what_is_beyond_them_and_take_what_is_at_them() {
        assert_eq!(bounded(-100.0, MAX_GRAVITY, "m/s^2"), Ok(-100.0));
        assert_eq!(
            bounded(1e9, MAX_GRAVITY, "m/s^2"),
            Err(Problem::TooLarge { value: 1e9, max: 100.0, unit: "m/s^2" })
        );
        assert_eq!(bounded(f64::NAN, 1.0, "m").map_err(|p| matches!(p, Problem::NotFinite(_))), Err(true));
        assert_eq!(bounded_non_negative(-1.0, 1.0, "kg"), Err(Problem::Negative(-1.0)));
        assert_eq!(bounded_positive(0.0, 1.0, "kg"), Err(Problem::NotPositive(0.0)));
        let v = DVec3::new(1.0, -2e6, 3.0);
        assert_eq!(bounded_vector(v, 1e5, "N"), Err(Problem::TooLarge { value: 2e6, max: 1e5, unit: "N" }));
        assert_eq!(bounded_non_negative_vector(v, 1e7, "N"), Err(Problem::NegativeVector(v)));
    }
}
