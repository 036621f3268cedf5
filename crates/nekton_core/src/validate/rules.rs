//! The rules every value of a robot is held to, each written once.
//! [`RobotSpec::validate`](crate::RobotSpec::validate) applies them to a whole robot; the scene's
//! checker and the plugins call the same functions on their parameters, so that their errors
//! name the place in the file.

use super::Problem;
pub use super::bounds::{
    MAX_ANGLE_DEG, MAX_COEFFICIENT, MAX_DEADBAND, MAX_DENSITY, MAX_GAIN, MAX_GRAVITY, MAX_INERTIA, MAX_JOINT_SPEED,
    MAX_LOAD, MAX_MASS, MAX_PER_METRE, MAX_SPEED, MAX_TABLE_ROWS, MAX_VISCOSITY, MAX_VOLUME, bounded,
    bounded_non_negative, bounded_non_negative_vector, bounded_positive, bounded_vector, fin_law,
};
use glam::DVec3;
use nekton_gait::{BodyWave, PdGains};
use nekton_hydro::Shape;

/// Farthest a position or anchor may be from the origin along any axis, m. rapier holds poses in
/// f32, whose spacing at 10 km is 1 mm: beyond it a link's position cannot resolve its own size.
pub const MAX_COORDINATE: f64 = 1.0e4;

/// Most strips of one blade-element fin: each costs 3 to 6 coefficient-law evaluations per step,
/// and 1000 already resolve a fin's span far below any coefficient's uncertainty.
pub const MAX_STRIPS: usize = 1000;

/// Most links of one robot, a two-axis joint's intermediate link counted: a fish, an eel or a sea
/// lion has tens. A step's cost grows with the cube of a robot's joints (rapier's multibody and the
/// dense added-mass solve): a chain of 200 links with implicit added mass steps in 0.17 s on the
/// 2-core machine this was measured on (rapier alone 0.03 s), 400 links in 2.9 s. With
/// [`MAX_SCENE_CUBED_LINKS`] this keeps a step, the longest a Ctrl-C waits, under a second.
pub const MAX_LINKS: usize = 200;

/// Most of the robots' link counts cubed, summed, in one scene (their dense joint-space solves
/// cost about that): five robots at [`MAX_LINKS`], which step in about 0.85 s.
pub const MAX_SCENE_CUBED_LINKS: usize = 5 * MAX_LINKS * MAX_LINKS * MAX_LINKS;

/// Most links of all the robots of one scene: small robots cost about 4 us per link and step on
/// one core (100 four-link chains with implicit added mass: 1.7 ms), so 100 000 links step in
/// about 0.4 s and take about 200 MB (2 kB per link).
pub const MAX_SCENE_LINKS: usize = 100_000;

/// Largest ratio of a shape's longest half-extent to its shortest: the added-mass integrals of an
/// ellipsoid of 1000 m by 1 um overflow, and a link 1e4 times longer than thick is a line, not a
/// body (a 1 m eel 0.1 mm thick stays inside).
pub const MAX_ASPECT_RATIO: f64 = 1.0e4;

/// Most vertices of a fin's polygon outline (each strip crosses every edge).
pub const MAX_POLYGON_POINTS: usize = 1000;

/// Shortest time step, s: rapier holds it in f32, and below a microsecond a run of a few seconds
/// takes millions of steps for no gain at the speeds of swimming robots.
pub const MIN_DT: f64 = 1.0e-6;

/// Longest time step, s: explicit forces (drag, fins, the Munk moment) need steps far below the
/// robots' time scales (a tail beat of 0.2 s and more).
pub const MAX_DT: f64 = 0.1;

/// Most solver iterations per step (rapier's `num_solver_iterations`): a step's cost grows with
/// them, and the engine's multibodies need one.
pub const MAX_SOLVER_ITERATIONS: usize = 100;

/// Most threads (and partitions) one engine steps its pool on.
pub const MAX_THREADS: usize = 256;

/// Fewest steps in a gait's period or a metric's cycle: below it a servo tracks a few samples of
/// the stroke, not the stroke.
pub const MIN_STEPS_PER_PERIOD: f64 = 10.0;

/// Most steps in one run (`duration / dt`): at the engine's speed about a day of one core.
pub const MAX_STEPS: f64 = 1.0e9;

/// Most samples one run records (CSV rows per robot, Rerun samples): 1e8 rows of a robot's CSV
/// are already some 20 GB.
pub const MAX_SAMPLES: f64 = 1.0e8;

/// Longest name of a robot, link or joint, in bytes.
pub const MAX_NAME_LENGTH: usize = 64;

/// The suffix of a robot's joint file, `<robot>_joints.csv`.
pub const JOINTS_FILE: &str = "_joints";
/// The suffix of a robot's cycle table, `<robot>_cycles.csv`.
pub const CYCLES_FILE: &str = "_cycles";
/// The suffix of a robot's per-model wrench file, `<robot>_forces.csv`.
pub const FORCES_FILE: &str = "_forces";
/// The suffix of a robot's per-model whole-robot wrench file, `<robot>_moments.csv`.
pub const MOMENTS_FILE: &str = "_moments";
/// What a run appends to a robot's name for the files it writes beside `<robot>.csv` (the CSV
/// recorder of `nekton_run` names its files with these).
pub const ROBOT_FILE_SUFFIXES: [&str; 4] = [JOINTS_FILE, CYCLES_FILE, FORCES_FILE, MOMENTS_FILE];

/// A name given to a robot, link or joint: 1 to [`MAX_NAME_LENGTH`] ASCII letters, digits, `_`,
/// `-` or `.`, the first a letter or digit. Names become file names (`<robot>.csv`), Rerun entity
/// paths (`world/<robot>/<link>`) and CSV columns, so a `/` or `\`, a leading `.` (`..`), a `,`,
/// a quote or a space would make a path outside the output folder, another entity or a broken
/// column. The names the engine makes itself (`mount`, a two-axis joint's `<name>.1`, `<name>.2`,
/// `<name>.stage`, which plugins use too) are held unique with the given ones by the validator.
///
/// # Errors
/// [`Problem::EmptyName`] or [`Problem::UnsafeName`].
pub fn name(name: &str) -> Result<(), Problem> {
    let mut chars = name.chars();
    let Some(first) = chars.next() else { return Err(Problem::EmptyName) };
    let allowed = |c: char| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.');
    if name.len() > MAX_NAME_LENGTH || !first.is_ascii_alphanumeric() || !chars.all(allowed) {
        return Err(Problem::UnsafeName(name.to_owned()));
    }
    Ok(())
}

/// Why two robots' names cannot share a run's output folder: the same name once case is ignored
/// (a case-insensitive file system keeps one `<robot>.csv`), or one's name is the other's plus one
/// of [`ROBOT_FILE_SUFFIXES`] (robot `a_joints`'s `a_joints.csv` is robot `a`'s joint file). `None`
/// when they can.
#[must_use]
pub fn robot_names_collide(a: &str, b: &str) -> Option<String> {
    // Compared without allocating: a scene's robots are compared pairwise.
    if a.eq_ignore_ascii_case(b) {
        return Some(format!("`{a}` and `{b}` differ only in case, and would write the same files"));
    }
    for (short, long) in [(a, b), (b, a)] {
        let Some((head, tail)) = long.get(..short.len()).zip(long.get(short.len()..)) else { continue };
        if let Some(suffix) = ROBOT_FILE_SUFFIXES.iter().find(|s| tail.eq_ignore_ascii_case(s))
            && head.eq_ignore_ascii_case(short)
        {
            return Some(format!("robot `{long}`'s {long}.csv would be robot `{short}`'s {suffix} file"));
        }
    }
    None
}

/// The robot names of a scene so far, each with a value (where it was defined), so that a new
/// name is checked against all of them in constant time: only the names it could collide with
/// under [`robot_names_collide`] are looked up (its lowercase form, with one of
/// [`ROBOT_FILE_SUFFIXES`] removed, or added).
#[derive(Debug, Clone)]
pub struct RobotNames<T> {
    by_lowercase: std::collections::HashMap<String, (String, T)>,
}

impl<T> Default for RobotNames<T> {
    fn default() -> Self {
        Self { by_lowercase: std::collections::HashMap::new() }
    }
}

impl<T> RobotNames<T> {
    /// The earlier robot `name` is the same as, with its value.
    #[must_use]
    pub fn same(&self, name: &str) -> Option<&T> {
        self.by_lowercase.get(&name.to_ascii_lowercase()).filter(|(other, _)| other == name).map(|(_, value)| value)
    }

    /// An earlier robot whose output files `name`'s would collide with: its name, its value and
    /// why.
    #[must_use]
    pub fn collision(&self, name: &str) -> Option<(&str, &T, String)> {
        let lower = name.to_ascii_lowercase();
        let shorter = ROBOT_FILE_SUFFIXES.iter().filter_map(|s| lower.strip_suffix(s).map(str::to_owned));
        let longer = ROBOT_FILE_SUFFIXES.iter().map(|s| format!("{lower}{s}"));
        std::iter::once(lower.clone()).chain(shorter).chain(longer).find_map(|key| {
            let (other, value) = self.by_lowercase.get(&key)?;
            robot_names_collide(name, other).map(|why| (other.as_str(), value, why))
        })
    }

    /// Adds a name (one that neither [`same`](Self::same) nor [`collision`](Self::collision)
    /// found).
    pub fn insert(&mut self, name: &str, value: T) {
        self.by_lowercase.insert(name.to_ascii_lowercase(), (name.to_owned(), value));
    }
}

/// A count within `min..=max` (`what` names the things counted in the error).
///
/// # Errors
/// [`Problem::CountOutOfRange`].
pub fn count(value: usize, min: usize, max: usize, what: &'static str) -> Result<usize, Problem> {
    if (min..=max).contains(&value) { Ok(value) } else { Err(Problem::CountOutOfRange { value, min, max, what }) }
}

/// The strips of one fin: 1 to [`MAX_STRIPS`].
///
/// # Errors
/// [`Problem::CountOutOfRange`].
pub fn strips(value: usize) -> Result<usize, Problem> {
    count(value, 1, MAX_STRIPS, "strips")
}

/// Solver iterations per step: 1 to [`MAX_SOLVER_ITERATIONS`].
///
/// # Errors
/// [`Problem::CountOutOfRange`].
pub fn solver_iterations(value: usize) -> Result<usize, Problem> {
    count(value, 1, MAX_SOLVER_ITERATIONS, "solver iterations")
}

/// Threads an engine steps its pool on: 1 to [`MAX_THREADS`].
///
/// # Errors
/// [`Problem::CountOutOfRange`].
pub fn threads(value: usize) -> Result<usize, Problem> {
    count(value, 1, MAX_THREADS, "threads")
}

/// A time step in [`MIN_DT`, `MAX_DT`], s.
///
/// # Errors
/// [`Problem::OutOfRange`].
pub fn time_step(dt: f64) -> Result<f64, Problem> {
    if dt.is_finite() && (MIN_DT..=MAX_DT).contains(&dt) {
        Ok(dt)
    } else {
        Err(Problem::OutOfRange { value: dt, min: MIN_DT, max: MAX_DT, unit: "s" })
    }
}

/// A run's duration for time step `dt`: positive, at least one step, and at most [`MAX_STEPS`]
/// steps. Returns the number of steps, `duration / dt` rounded.
///
/// # Errors
/// [`Problem::NotPositive`], [`Problem::ShorterThanStep`] or [`Problem::TooManySteps`].
pub fn run_steps(duration: f64, dt: f64) -> Result<u64, Problem> {
    positive(duration)?;
    let steps = (duration / dt).round();
    if steps < 1.0 {
        return Err(Problem::ShorterThanStep { duration, dt });
    }
    if steps > MAX_STEPS {
        return Err(Problem::TooManySteps { duration, dt });
    }
    Ok(steps as u64)
}

/// A period (a gait's, a metric's cycle) of at least [`MIN_STEPS_PER_PERIOD`] steps of `dt`.
///
/// # Errors
/// [`Problem::PeriodTooShort`].
pub fn period_in_steps(period: f64, dt: f64) -> Result<f64, Problem> {
    if period >= MIN_STEPS_PER_PERIOD * dt { Ok(period) } else { Err(Problem::PeriodTooShort { period, dt }) }
}

/// A recording rate the step can give: positive and at most one sample a step (`hz dt <= 1`).
///
/// # Errors
/// [`Problem::NotPositive`] or [`Problem::FasterThanTheStep`].
pub fn record_rate(hz: f64, dt: f64) -> Result<f64, Problem> {
    positive(hz)?;
    if hz * dt > 1.0 + 1e-9 { Err(Problem::FasterThanTheStep { hz, dt }) } else { Ok(hz) }
}

/// The samples a run of `steps` steps records every `every` steps (the first included): at most
/// [`MAX_SAMPLES`].
///
/// # Errors
/// [`Problem::TooManySamples`].
pub fn recorded_samples(steps: u64, every: u64) -> Result<u64, Problem> {
    let samples = steps / every.max(1) + 1;
    if samples as f64 > MAX_SAMPLES { Err(Problem::TooManySamples { samples }) } else { Ok(samples) }
}

/// A finite number.
///
/// # Errors
/// [`Problem::NotFinite`].
pub fn finite(value: f64) -> Result<f64, Problem> {
    if value.is_finite() { Ok(value) } else { Err(Problem::NotFinite(value)) }
}

/// A finite number > 0.
///
/// # Errors
/// [`Problem::NotPositive`].
pub fn positive(value: f64) -> Result<f64, Problem> {
    if value.is_finite() && value > 0.0 { Ok(value) } else { Err(Problem::NotPositive(value)) }
}

/// A finite number >= 0.
///
/// # Errors
/// [`Problem::Negative`].
pub fn non_negative(value: f64) -> Result<f64, Problem> {
    if value.is_finite() && value >= 0.0 { Ok(value) } else { Err(Problem::Negative(value)) }
}

/// A positive number that rapier's f32 holds as a normal number (masses, inertias, lengths).
///
/// # Errors
/// [`Problem::NotPositive`], or [`Problem::OutsideF32`] below 1.2e-38 or above 3.4e38.
pub fn f32_positive(value: f64) -> Result<f64, Problem> {
    positive(value)?;
    let held = value as f32;
    if held.is_finite() && held >= f32::MIN_POSITIVE { Ok(value) } else { Err(Problem::OutsideF32(value)) }
}

/// Three finite numbers.
///
/// # Errors
/// [`Problem::NotFiniteVector`].
pub fn finite_vector(v: DVec3) -> Result<DVec3, Problem> {
    if v.is_finite() { Ok(v) } else { Err(Problem::NotFiniteVector(v)) }
}

/// Three finite numbers, each >= 0.
///
/// # Errors
/// [`Problem::NotFiniteVector`] or [`Problem::NegativeVector`].
pub fn non_negative_vector(v: DVec3) -> Result<DVec3, Problem> {
    finite_vector(v)?;
    if v.min_element() >= 0.0 { Ok(v) } else { Err(Problem::NegativeVector(v)) }
}

/// Three positive numbers, each held by f32 as a normal number.
///
/// # Errors
/// [`Problem::NotFiniteVector`], [`Problem::NotPositiveVector`] or [`Problem::OutsideF32`].
pub fn f32_positive_vector(v: DVec3) -> Result<DVec3, Problem> {
    finite_vector(v)?;
    if v.min_element() <= 0.0 {
        return Err(Problem::NotPositiveVector(v));
    }
    for x in v.to_array() {
        f32_positive(x)?;
    }
    Ok(v)
}

/// A point within [`MAX_COORDINATE`] of the origin on every axis.
///
/// # Errors
/// [`Problem::NotFiniteVector`] or [`Problem::TooFar`].
pub fn coordinate(v: DVec3) -> Result<DVec3, Problem> {
    finite_vector(v)?;
    if v.abs().max_element() <= MAX_COORDINATE { Ok(v) } else { Err(Problem::TooFar(v)) }
}

/// A direction: finite, not zero, and not so long or short that normalising it loses it;
/// returned normalised.
///
/// # Errors
/// [`Problem::NotFiniteVector`] or [`Problem::ZeroAxis`].
pub fn axis(v: DVec3) -> Result<DVec3, Problem> {
    finite_vector(v)?;
    let length = v.length();
    if length.is_finite() && length > 1e-12 { Ok(v.normalize()) } else { Err(Problem::ZeroAxis(v)) }
}

/// A joint's range `(lower, upper)` in a unit whose half turn is `half_turn` (pi rad, 180 deg):
/// finite, within half a turn each way, `lower < upper`, and the rest angle 0 inside.
pub fn joint_range(lower: f64, upper: f64, half_turn: f64, unit: &'static str) -> Result<[f64; 2], Problem> {
    let inside = |x: f64| x.is_finite() && x.abs() <= half_turn;
    if inside(lower) && inside(upper) && lower <= 0.0 && upper >= 0.0 && lower < upper {
        Ok([lower, upper])
    } else {
        Err(Problem::JointRange { lower, upper, half_turn, unit })
    }
}

/// Servo gains: stiffness, damping and integral gain >= 0, a positive torque limit, each at most
/// [`MAX_GAIN`]; a no-load speed (if any) at most [`MAX_JOINT_SPEED`] and at least
/// `max_torque / MAX_GAIN` (its line's slope a damping within the damping's bound); a rotor
/// inertia from 0 to [`MAX_INERTIA`]; a deadband from 0 to [`MAX_DEADBAND`]. The error names the
/// field.
///
/// # Errors
/// The field (`stiffness`, `damping`, `max_torque`, `integral`, `no_load_speed`,
/// `rotor_inertia`, `deadband`) and its problem.
pub fn servo(gains: &PdGains) -> Result<(), (&'static str, Problem)> {
    bounded_non_negative(gains.stiffness, MAX_GAIN, "N m/rad").map_err(|p| ("stiffness", p))?;
    bounded_non_negative(gains.damping, MAX_GAIN, "N m s/rad").map_err(|p| ("damping", p))?;
    bounded_positive(gains.max_torque, MAX_GAIN, "N m").map_err(|p| ("max_torque", p))?;
    bounded_non_negative(gains.integral, MAX_GAIN, "N m/(rad s)").map_err(|p| ("integral", p))?;
    if let Some(speed) = gains.no_load_speed {
        bounded_positive(speed, MAX_JOINT_SPEED, "rad/s").map_err(|p| ("no_load_speed", p))?;
        // The torque-speed line's slope `max_torque / no_load_speed` becomes the joint's implicit
        // damping when the motor is at its line (docs/physics.md 7.10): it is held to the
        // damping's own bound, so the no-load speed is at least `max_torque / MAX_GAIN`.
        let slowest = gains.max_torque / MAX_GAIN;
        if speed < slowest {
            return Err((
                "no_load_speed",
                Problem::OutOfRange { value: speed, min: slowest, max: MAX_JOINT_SPEED, unit: "rad/s" },
            ));
        }
    }
    bounded_non_negative(gains.rotor_inertia, MAX_INERTIA, "kg m^2").map_err(|p| ("rotor_inertia", p))?;
    bounded_non_negative(gains.deadband, MAX_DEADBAND, "rad").map_err(|p| ("deadband", p))?;
    Ok(())
}

/// A body wave: amplitude and wavelength (above 0) within [`MAX_COORDINATE`], envelope
/// coefficients within [`MAX_COEFFICIENT`], a positive frequency, and a wave speed within
/// [`MAX_SPEED`] (reported at `frequency`). The error names the field.
///
/// # Errors
/// The field (`amplitude`, `c1`, `c2`, `wavelength`, `frequency`) and its problem.
pub fn wave(wave: &BodyWave) -> Result<(), (&'static str, Problem)> {
    bounded(wave.amplitude, MAX_COORDINATE, "m").map_err(|p| ("amplitude", p))?;
    bounded(wave.c1, MAX_COEFFICIENT, "").map_err(|p| ("c1", p))?;
    bounded(wave.c2, MAX_COEFFICIENT, "1/m").map_err(|p| ("c2", p))?;
    bounded_positive(wave.wavelength, MAX_COORDINATE, "m").map_err(|p| ("wavelength", p))?;
    positive(wave.frequency).map_err(|p| ("frequency", p))?;
    bounded(wave.speed(), MAX_SPEED, "m/s").map_err(|p| ("frequency", p))?;
    Ok(())
}

/// The water and gravity: density above 0 and at most [`MAX_DENSITY`], viscosity from 0 to
/// [`MAX_VISCOSITY`], each current component at most [`MAX_SPEED`], gravity from 0 to
/// [`MAX_GRAVITY`]. The error names the field (`density`, `viscosity`, `current`, `gravity`).
///
/// # Errors
/// The field and its problem.
pub fn water(water: &crate::Water) -> Result<(), (&'static str, Problem)> {
    bounded_positive(water.density, MAX_DENSITY, "kg/m^3").map_err(|p| ("density", p))?;
    bounded_non_negative(water.viscosity, MAX_VISCOSITY, "Pa s").map_err(|p| ("viscosity", p))?;
    bounded_vector(water.current, MAX_SPEED, "m/s").map_err(|p| ("current", p))?;
    bounded_non_negative(water.gravity, MAX_GRAVITY, "m/s^2").map_err(|p| ("gravity", p))?;
    Ok(())
}

/// A shape every model can use: each dimension positive and held by f32, a capsule at least as
/// long as its two end caps. The error names the shape's field.
///
/// # Errors
/// The field (`radius`, `semi_axes`, ...) and its problem.
pub fn shape(shape: &Shape) -> Result<(), (&'static str, Problem)> {
    sizes(shape)?;
    let h = shape.half_extents();
    let ratio = h.max_element() / h.min_element();
    if ratio > MAX_ASPECT_RATIO {
        let field = match shape {
            Shape::Sphere { .. } => "radius",
            Shape::Ellipsoid { .. } => "semi_axes",
            Shape::Box { .. } => "half_extents",
            Shape::Cylinder { .. } | Shape::Capsule { .. } => "radius",
            Shape::Plate { .. } => "thickness",
        };
        return Err((field, Problem::TooSlender { ratio }));
    }
    Ok(())
}

/// Principal moments of inertia of a real body: each held by f32 and at most [`MAX_INERTIA`], and
/// none larger than the sum of the other two (the triangle inequality `I_x <= I_y + I_z` and its
/// permutations, equality for a flat body, with a relative slack of 1e-6 for rounding).
///
/// # Errors
/// What [`f32_positive_vector`] refuses, [`Problem::TooLarge`] or [`Problem::InertiaTriangle`].
pub fn inertia(i: DVec3) -> Result<DVec3, Problem> {
    f32_positive_vector(i)?;
    bounded_vector(i, MAX_INERTIA, "kg m^2")?;
    let sum = i.x + i.y + i.z;
    if i.max_element() > (sum - i.max_element()) * (1.0 + 1e-6) {
        return Err(Problem::InertiaTriangle(i));
    }
    Ok(i)
}

/// Each size of a shape positive, held by f32 and at most [`MAX_COORDINATE`] (a capsule at least
/// as long as its caps).
fn sizes(shape: &Shape) -> Result<(), (&'static str, Problem)> {
    let scalar = |field, value| {
        f32_positive(value).and_then(|v| bounded(v, MAX_COORDINATE, "m")).map(|_| ()).map_err(|p| (field, p))
    };
    let vector = |field, value| {
        f32_positive_vector(value)
            .and_then(|v| bounded_vector(v, MAX_COORDINATE, "m"))
            .map(|_| ())
            .map_err(|p| (field, p))
    };
    match *shape {
        Shape::Sphere { radius } => scalar("radius", radius),
        Shape::Ellipsoid { semi_axes } => vector("semi_axes", semi_axes),
        Shape::Box { half_extents } => vector("half_extents", half_extents),
        Shape::Cylinder { radius, length } => scalar("radius", radius).and_then(|()| scalar("length", length)),
        Shape::Capsule { radius, length } => {
            scalar("radius", radius)?;
            scalar("length", length)?;
            if length < 2.0 * radius {
                return Err(("length", Problem::CapsuleTooShort { length, radius }));
            }
            Ok(())
        }
        Shape::Plate { chord, span, thickness } => {
            scalar("chord", chord)?;
            scalar("span", span)?;
            scalar("thickness", thickness)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_no_load_speed_whose_line_is_steeper_than_any_damping_is_refused() {
        // 0.353 N m over 1e-300 rad/s would be a damping of 3.5e299 N m s/rad (the fuzzer's
        // rower diverged on it at its first step); 0.353 / 1e6 = 3.53e-7 rad/s is the slowest.
        let mut gains = PdGains::pd(0.5, 0.02, 0.353);
        gains.no_load_speed = Some(1e-300);
        let (field, problem) = servo(&gains).expect_err("refused");
        assert_eq!(field, "no_load_speed");
        assert!(matches!(problem, Problem::OutOfRange { min, .. } if (min - 3.53e-7).abs() < 1e-15), "{problem:?}");
        gains.no_load_speed = Some(3.6e-7);
        assert!(servo(&gains).is_ok());
    }

    #[test]
    fn names_are_safe_as_file_names_entity_paths_and_columns() {
        for good in ["fish000", "fin_left", "j1", "A-2", "x", "head_yaw.stage", &"n".repeat(MAX_NAME_LENGTH)] {
            assert_eq!(name(good), Ok(()), "{good}");
        }
        assert_eq!(name(""), Err(Problem::EmptyName));
        for bad in
            ["../x", "..", ".x", "a/b", "_x", "-x", "a b", "a,b", "a\"b", "é", "a\\b", &"n".repeat(MAX_NAME_LENGTH + 1)]
        {
            assert_eq!(name(bad), Err(Problem::UnsafeName(bad.to_owned())), "{bad}");
        }
    }

    #[test]
    fn robot_names_are_checked_against_every_earlier_one() {
        let mut names = RobotNames::default();
        for (k, name) in ["fish", "eel", "Ray_cycles"].iter().enumerate() {
            names.insert(name, k);
        }
        assert_eq!(names.same("eel"), Some(&1));
        assert_eq!(names.same("Eel"), None);
        assert_eq!(names.collision("Eel").map(|(other, k, _)| (other, *k)), Some(("eel", 1)));
        assert_eq!(names.collision("fish_joints").map(|(other, k, _)| (other, *k)), Some(("fish", 0)));
        assert_eq!(names.collision("ray").map(|(other, k, _)| (other, *k)), Some(("Ray_cycles", 2)));
        assert!(names.collision("fish_b").is_none() && names.collision("ray_joints").is_none());
    }

    #[test]
    fn robot_names_collide_when_their_files_would() {
        assert!(robot_names_collide("fish", "Fish").is_some());
        assert!(robot_names_collide("fish", "fish_joints").is_some());
        assert!(robot_names_collide("fish_cycles", "fish").is_some());
        assert!(robot_names_collide("FISH_forces", "fish").is_some());
        assert_eq!(robot_names_collide("fish", "fish_b"), None);
        assert_eq!(robot_names_collide("fish", "fish_joints2"), None);
        assert_eq!(robot_names_collide("a", "b"), None);
    }

    #[test]
    fn numbers_must_be_what_their_quantity_allows() {
        assert_eq!(positive(0.5), Ok(0.5));
        assert_eq!(positive(0.0), Err(Problem::NotPositive(0.0)));
        assert!(matches!(positive(f64::NAN), Err(Problem::NotPositive(v)) if v.is_nan()));
        assert_eq!(non_negative(0.0), Ok(0.0));
        assert_eq!(non_negative(-1e-300), Err(Problem::Negative(-1e-300)));
        assert_eq!(finite(f64::INFINITY), Err(Problem::NotFinite(f64::INFINITY)));
        // 1e-39 is positive in f64 but a subnormal (or zero) in rapier's f32; 1e39 overflows it.
        assert_eq!(f32_positive(1e-39), Err(Problem::OutsideF32(1e-39)));
        assert_eq!(f32_positive(1e39), Err(Problem::OutsideF32(1e39)));
        assert_eq!(f32_positive(1.2e-38), Ok(1.2e-38));
    }

    #[test]
    fn vectors_axes_and_points() {
        assert_eq!(axis(DVec3::new(0.0, 0.0, 2.0)), Ok(DVec3::Z));
        assert_eq!(axis(DVec3::ZERO), Err(Problem::ZeroAxis(DVec3::ZERO)));
        // Its length overflows f64: there is no direction left to take.
        let huge = DVec3::splat(1e300);
        assert_eq!(axis(huge), Err(Problem::ZeroAxis(huge)));
        assert_eq!(coordinate(DVec3::new(1e4, -1e4, 0.0)), Ok(DVec3::new(1e4, -1e4, 0.0)));
        assert_eq!(coordinate(DVec3::new(0.0, 2e4, 0.0)), Err(Problem::TooFar(DVec3::new(0.0, 2e4, 0.0))));
        assert_eq!(non_negative_vector(DVec3::new(0.0, -1.0, 0.0)), Err(Problem::NegativeVector(DVec3::NEG_Y)));
    }

    #[test]
    fn shapes_name_their_bad_field() {
        assert_eq!(shape(&Shape::Sphere { radius: 0.01 }), Ok(()));
        assert_eq!(shape(&Shape::Capsule { radius: 0.02, length: 0.0 }), Err(("length", Problem::NotPositive(0.0))));
        assert_eq!(
            shape(&Shape::Capsule { radius: 0.02, length: 0.03 }),
            Err(("length", Problem::CapsuleTooShort { length: 0.03, radius: 0.02 }))
        );
        let flat = DVec3::new(0.1, 1e-170, 0.1);
        assert_eq!(shape(&Shape::Ellipsoid { semi_axes: flat }), Err(("semi_axes", Problem::OutsideF32(1e-170))));
    }
}
