//! The one validator of robot specs: [`RobotSpec::validate`] checks that the links form a tree
//! rooted at link 0, that every index is in range, that joint kinds fit their servos, that names
//! are unique once two-axis joints are expanded, and that every built value is physically valid
//! and representable in the f32 that rapier holds. It returns typed errors that name the robot,
//! the link, joint or load, and the field; the scene maps them to `file:line:col`. Every rule is
//! a function of [`rules`], which the scene and plugins call on their own parameters too.

mod bounds;
#[cfg(test)]
mod no_panic;
pub mod rules;
mod spec;

use glam::DVec3;
use std::fmt;
use thiserror::Error;

/// What is wrong with a value or with the shape of a robot.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Problem {
    /// Not a finite number.
    NotFinite(f64),
    /// Not a finite number > 0.
    NotPositive(f64),
    /// Not a finite number >= 0.
    Negative(f64),
    /// Positive, but outside what rapier's f32 holds as a normal number.
    OutsideF32(f64),
    /// Not three finite numbers.
    NotFiniteVector(DVec3),
    /// A component below zero.
    NegativeVector(DVec3),
    /// A component not above zero.
    NotPositiveVector(DVec3),
    /// Farther from the origin than [`rules::MAX_COORDINATE`].
    TooFar(DVec3),
    /// Larger in size than its bound (one of `rules::MAX_*`).
    TooLarge {
        /// The value (for a vector, its largest component in size).
        value: f64,
        /// The bound.
        max: f64,
        /// What both are measured in.
        unit: &'static str,
    },
    /// A direction that is zero (or whose length is not finite).
    ZeroAxis(DVec3),
    /// A capsule shorter than its two end caps.
    CapsuleTooShort {
        /// Total length, m.
        length: f64,
        /// Radius, m.
        radius: f64,
    },
    /// An orientation that is not a unit quaternion.
    NotUnitRotation,
    /// A robot without links.
    NoLinks,
    /// A count outside what the engine can run.
    CountOutOfRange {
        /// The count given.
        value: usize,
        /// Fewest allowed.
        min: usize,
        /// Most allowed.
        max: usize,
        /// What is counted.
        what: &'static str,
    },
    /// A number outside its allowed range.
    OutOfRange {
        /// The number given.
        value: f64,
        /// Smallest allowed.
        min: f64,
        /// Largest allowed.
        max: f64,
        /// Its unit.
        unit: &'static str,
    },
    /// A run shorter than one step.
    ShorterThanStep {
        /// The duration, s.
        duration: f64,
        /// The step, s.
        dt: f64,
    },
    /// A shape more slender than [`rules::MAX_ASPECT_RATIO`].
    TooSlender {
        /// Its longest half-extent over its shortest.
        ratio: f64,
    },
    /// Principal moments of inertia no body has: one larger than the sum of the other two.
    InertiaTriangle(DVec3),
    /// A recording rate above the step rate `1 / dt`.
    FasterThanTheStep {
        /// The rate asked, Hz.
        hz: f64,
        /// The step, s.
        dt: f64,
    },
    /// A recording of more than [`rules::MAX_SAMPLES`] samples.
    TooManySamples {
        /// The samples it would take.
        samples: u64,
    },
    /// A period shorter than [`rules::MIN_STEPS_PER_PERIOD`] steps.
    PeriodTooShort {
        /// The period, s.
        period: f64,
        /// The step, s.
        dt: f64,
    },
    /// A run of more than [`rules::MAX_STEPS`] steps.
    TooManySteps {
        /// The duration, s.
        duration: f64,
        /// The step, s.
        dt: f64,
    },
    /// An empty name.
    EmptyName,
    /// A name with a character or length that a file name, entity path or CSV column cannot take
    /// ([`rules::name`]).
    UnsafeName(String),
    /// A link index out of range.
    NoSuchLink {
        /// The index given.
        index: usize,
        /// How many links there are.
        count: usize,
    },
    /// The root (link 0) made a joint's child.
    RootAsChild {
        /// The root's name.
        root: String,
    },
    /// A joint from a link to itself.
    SelfJoint,
    /// A link that is the child of a second joint.
    TwoParents {
        /// The link.
        link: String,
        /// Its first parent joint.
        other: String,
    },
    /// A link no chain of joints joins to the root.
    NotConnected {
        /// The link.
        link: String,
        /// The root's name.
        root: String,
    },
    /// A name used twice (after two-axis joints are expanded, and with `mount` taken on a
    /// mounted robot).
    DuplicateName {
        /// The name.
        name: String,
        /// Where it is used first.
        first: String,
    },
    /// A servo on a joint that cannot take one.
    ServoNeedsRevolute {
        /// The joint's kind.
        kind: &'static str,
    },
    /// The two axes of a two-axis joint are parallel.
    ParallelAxes,
    /// A name that is no joint of the robot.
    NoSuchJoint {
        /// The name.
        name: String,
    },
    /// A start motion on a robot whose rig or prescribed motion sets its start.
    StartOnRig {
        /// The rig, described.
        mount: &'static str,
    },
    /// A mount anchor on a robot that is not on a planar mount.
    AnchorNeedsPlanarMount,
    /// A planar start motion on a robot that is not on a planar mount.
    PlanarStartNeedsPlanarMount,
    /// A mount armature of the wrong length for its mount.
    MountArmature {
        /// How many the mount has.
        count: usize,
        /// The mount, described.
        mount: &'static str,
        /// How many were given.
        given: usize,
    },
    /// A torque motor on a joint that cannot take one: it needs a revolute joint and a servo of
    /// no stiffness (which carries its damping, rotor inertia and torque limit).
    MotorNeeds {
        /// What it needs.
        needs: &'static str,
    },
    /// A torque motor's control range that is not finite with `lower < upper`, or beyond the
    /// bound.
    ControlRange {
        /// The range given.
        lower: f64,
        /// Its upper end.
        upper: f64,
        /// The bound on either end.
        bound: f64,
    },
    /// A range on a joint that cannot take one.
    RangeNeedsRevolute {
        /// The joint's kind.
        kind: &'static str,
    },
    /// A joint range that is not `-half_turn <= lower <= 0 <= upper <= half_turn`, `lower < upper`.
    JointRange {
        /// The range given.
        lower: f64,
        /// Its upper end.
        upper: f64,
        /// Half a turn in its unit (pi or 180).
        half_turn: f64,
        /// Its unit.
        unit: &'static str,
    },
    /// A joint of a robot whose towing rig imposes a wave, and that the wave cannot drive: it
    /// needs a servo on a revolute joint about the robot's up axis (the wave bends the body in
    /// the plane of its heading and lateral axes).
    NotDrivenByTheWave {
        /// What the joint lacks.
        lacks: &'static str,
    },
    /// A value that has no effect where it is (a warning, from
    /// [`RobotSpec::warnings`](crate::RobotSpec::warnings)): why.
    NoEffect {
        /// Why it has none.
        because: &'static str,
    },
    /// A gait on a robot whose joints its mount moves (a prescribed motion or a towing rig's
    /// wave): the gait would have no effect, or fight the mount.
    GaitWithMotion {
        /// The mount.
        mount: &'static str,
    },
    /// Computed torque on a robot it cannot drive.
    ComputedTorqueCannot {
        /// Why.
        because: &'static str,
    },
    /// An initial velocity on a robot that is not free (its mount holds its root).
    VelocityOnAMount,
    /// The acceleration form of added mass on a free robot of one link (which the bridge steps
    /// whole by Kirchhoff's equations).
    AccelerationFormOnAFreeBody,
    /// A link that a gait deploys or retracts without its retracted added mass.
    NoRetractedAddedMass {
        /// The link.
        link: String,
    },
    /// A fin whose normal is not at right angles to its span.
    NotPerpendicular,
    /// A fin without a strip of positive area.
    EmptyFin,
    /// A time interval that ends before it starts.
    Unordered {
        /// Start, s.
        start: f64,
        /// End, s.
        end: f64,
    },
}

fn vector(v: DVec3) -> String {
    format!("({}, {}, {})", number(v.x), number(v.y), number(v.z))
}

/// A number as a reader wants it: plain between 1e-4 and 1e9, in exponent form outside (so that
/// 1e-170 is not printed with 170 zeros).
fn number(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1.0e-4..1.0e9).contains(&v.abs()) { format!("{v:e}") } else { format!("{v}") }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Problem::NotFinite(v) => write!(f, "expected a finite number, got {v}"),
            Problem::NotPositive(v) => write!(f, "expected a positive finite number, got {}", number(*v)),
            Problem::Negative(v) => write!(f, "expected a finite number >= 0, got {}", number(*v)),
            Problem::OutsideF32(v) => write!(
                f,
                "expected a number that rapier's f32 holds (from {:e} to {:e}), got {}",
                f32::MIN_POSITIVE,
                f32::MAX,
                number(*v)
            ),
            Problem::NotFiniteVector(v) => write!(f, "expected three finite numbers, got {}", vector(*v)),
            Problem::NegativeVector(v) => write!(f, "expected three numbers >= 0, got {}", vector(*v)),
            Problem::NotPositiveVector(v) => write!(f, "expected three positive numbers, got {}", vector(*v)),
            Problem::TooFar(v) => write!(
                f,
                "expected a point within {} m of the origin on every axis (rapier's f32 resolves 1 mm there), got {}",
                rules::MAX_COORDINATE,
                vector(*v)
            ),
            Problem::TooLarge { value, max, unit } => write!(
                f,
                "expected at most {} {unit} in size (the engine's bound: docs/physics.md note 18), got {}",
                number(*max),
                number(*value)
            ),
            Problem::ZeroAxis(v) => write!(f, "expected a non-zero axis of finite length, got {}", vector(*v)),
            Problem::CapsuleTooShort { length, radius } => {
                write!(f, "expected a capsule length >= 2 radius = {}, got {length}", 2.0 * radius)
            }
            Problem::NotUnitRotation => write!(f, "expected a unit quaternion"),
            Problem::NoLinks => write!(f, "expected at least one link"),
            Problem::CountOutOfRange { value, min, max, what } => {
                write!(f, "expected {min} to {max} {what}, got {value}")
            }
            Problem::OutOfRange { value, min, max, unit } => {
                write!(f, "expected a number from {} to {} {unit}, got {}", number(*min), number(*max), number(*value))
            }
            Problem::ShorterThanStep { duration, dt } => {
                write!(
                    f,
                    "expected a duration of at least one step (dt = {} s), got {} s",
                    number(*dt),
                    number(*duration)
                )
            }
            Problem::TooSlender { ratio } => write!(
                f,
                "expected a shape whose longest half-extent is at most {} times its shortest, got {} times",
                number(rules::MAX_ASPECT_RATIO),
                number(*ratio)
            ),
            Problem::InertiaTriangle(i) => write!(
                f,
                "expected principal moments of inertia none of which exceeds the sum of the other two (a real \
                 body's), got {}",
                vector(*i)
            ),
            Problem::FasterThanTheStep { hz, dt } => write!(
                f,
                "expected at most one sample a step ({} Hz at dt = {} s), got {} Hz",
                number(1.0 / dt),
                number(*dt),
                number(*hz)
            ),
            Problem::TooManySamples { samples } => write!(
                f,
                "expected at most {} recorded samples, got {samples}: record less often (record_hz, --record-hz) or for less time",
                number(rules::MAX_SAMPLES)
            ),
            Problem::PeriodTooShort { period, dt } => write!(
                f,
                "expected a period of at least {} steps (dt = {} s), got {} s",
                rules::MIN_STEPS_PER_PERIOD,
                number(*dt),
                number(*period)
            ),
            Problem::TooManySteps { duration, dt } => write!(
                f,
                "expected at most {} steps, got {} s / {} s = {} steps",
                number(rules::MAX_STEPS),
                number(*duration),
                number(*dt),
                number((duration / dt).round())
            ),
            Problem::EmptyName => write!(f, "expected a non-empty name"),
            Problem::UnsafeName(name) => write!(
                f,
                "expected 1 to {} letters, digits, `_`, `-` or `.`, starting with a letter or digit (the name becomes a \
                 file name, an entity path and a CSV column), got `{}`",
                rules::MAX_NAME_LENGTH,
                name.escape_debug()
            ),
            Problem::NoSuchLink { index, count } => {
                write!(f, "refers to link {index}, but the robot has {count} links")
            }
            Problem::RootAsChild { root } => {
                write!(f, "`{root}` is the root link (the first listed) and cannot be a child")
            }
            Problem::SelfJoint => write!(f, "a joint cannot join a link to itself"),
            Problem::TwoParents { link, other } => write!(f, "`{link}` already has a parent joint, `{other}`"),
            Problem::NotConnected { link, root } => write!(f, "link `{link}` is not joined to the root link `{root}`"),
            Problem::DuplicateName { name, first } => write!(f, "the name `{name}` is already taken by {first}"),
            Problem::ServoNeedsRevolute { kind } => {
                write!(f, "a servo needs a revolute or two-axis joint, and this joint is {kind}")
            }
            Problem::ParallelAxes => write!(f, "the two axes of a two-axis joint must not be parallel"),
            Problem::NoSuchJoint { name } => write!(f, "no joint named `{name}`"),
            Problem::StartOnRig { mount } => write!(f, "a robot on a {mount} starts as its {mount} moves it"),
            Problem::AnchorNeedsPlanarMount => {
                write!(f, "only a planar mount takes a mount_anchor (a hinge mount's anchor is its own field)")
            }
            Problem::PlanarStartNeedsPlanarMount => {
                write!(f, "only a robot on a planar mount starts with planar rates")
            }
            Problem::MountArmature { count, mount, given } => {
                write!(f, "expected {count} armature values for {mount}, got {given}")
            }
            Problem::MotorNeeds { needs } => write!(f, "a torque motor needs {needs}"),
            Problem::ControlRange { lower, upper, bound } => write!(
                f,
                "expected (lower, upper) with -{bound:e} <= lower < upper <= {bound:e}, got ({lower}, {upper})"
            ),
            Problem::RangeNeedsRevolute { kind } => {
                write!(f, "a range needs a revolute joint, and this joint is {kind}")
            }
            Problem::JointRange { lower, upper, half_turn, unit } => write!(
                f,
                "expected (lower, upper) with -{ht} <= lower <= 0 <= upper <= {ht} {unit} and lower < upper (the joint \
                 starts at 0), got ({}, {})",
                number(*lower),
                number(*upper),
                ht = number(*half_turn)
            ),
            Problem::NotDrivenByTheWave { lacks } => write!(
                f,
                "the towing rig's wave drives every joint, so each needs a servo on a revolute joint about the robot's \
                 up axis (0, 0, 1) or (0, 0, -1); this one {lacks}"
            ),
            Problem::NoEffect { because } => write!(f, "has no effect: {because}"),
            Problem::VelocityOnAMount => {
                write!(f, "an initial velocity needs a free robot (`mount: Free`): this robot's mount holds its root")
            }
            Problem::ComputedTorqueCannot { because } => {
                write!(f, "computed torque drives a robot's servos, but {because}: use `control: Pd` (the default)")
            }
            Problem::GaitWithMotion { mount } => write!(
                f,
                "the {mount} moves this robot's joints, so a gait would have no effect: remove the gait (or the mount's wave)"
            ),
            Problem::AccelerationFormOnAFreeBody => write!(
                f,
                "the acceleration form is for a link of a jointed or mounted robot: a free robot of one link is \
                 stepped whole by Kirchhoff's equations (use `Kirchhoff`, or give the robot a mount)"
            ),
            Problem::NoRetractedAddedMass { link } => write!(
                f,
                "deploys or retracts link `{link}`, whose added mass with its fin folded is not given: set the \
                 link's `retracted_added_mass` (its `added_mass` is the deployed one)"
            ),
            Problem::NotPerpendicular => write!(f, "expected the fin's normal at right angles to its span axis"),
            Problem::EmptyFin => write!(f, "the fin has no strip of positive area"),
            Problem::Unordered { start, end } => write!(f, "expected a start before the end, got {start} and {end}"),
        }
    }
}

/// The part of a robot spec an error is in.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SpecPlace {
    /// The robot as a whole (its name, position, orientation).
    Robot,
    /// A link, by its index in the spec.
    Link {
        /// Index in the spec's links.
        index: usize,
        /// Its name.
        name: String,
    },
    /// A joint, by its index in the spec.
    Joint {
        /// Index in the spec's joints.
        index: usize,
        /// Its name.
        name: String,
    },
    /// How the root is held.
    Mount,
    /// A prescribed load, by its index.
    Load {
        /// Index in the spec's loads.
        index: usize,
    },
    /// The timed deployment or retraction of links.
    Deployment,
    /// How metrics are taken.
    Metrics,
}

impl fmt::Display for SpecPlace {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SpecPlace::Robot => write!(f, "robot"),
            SpecPlace::Link { name, .. } => write!(f, "link `{name}`"),
            SpecPlace::Joint { name, .. } => write!(f, "joint `{name}`"),
            SpecPlace::Mount => write!(f, "mount"),
            SpecPlace::Load { index } => write!(f, "loads[{index}]"),
            SpecPlace::Deployment => write!(f, "deployment"),
            SpecPlace::Metrics => write!(f, "metrics"),
        }
    }
}

/// A robot spec the engine cannot build faithfully: which robot, where in it, which field, and
/// what is wrong.
#[derive(Clone, Debug, Error, PartialEq)]
#[error("robot `{robot}`, {place}: {field}: {problem}")]
pub struct SpecError {
    /// The robot's name.
    pub robot: String,
    /// Where in the spec.
    pub place: SpecPlace,
    /// The field (`mass`, `shape.radius`, `servo.max_torque`, `drag[1]`, `parent`, ...).
    pub field: String,
    /// What is wrong.
    pub problem: Problem,
}
