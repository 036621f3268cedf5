//! Typed errors of the engine core.

use crate::validate::SpecError;
use std::fmt;
use thiserror::Error;

/// A robot spec the engine cannot build.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum SpawnError {
    /// Two robots share a name.
    #[error("a robot named `{0}` already exists")]
    DuplicateRobot(String),
    /// A value that does not fit the engine's time step.
    #[error("{what}: {problem}")]
    Setting {
        /// The value.
        what: &'static str,
        /// What is wrong with it.
        problem: crate::Problem,
    },
    /// A link that starts through a face of the pool (with contacts on).
    #[error(
        "robot `{robot}`, link `{link}` starts {depth:.4} m through {face} of the pool: move the robot (its pose) into the water"
    )]
    OutsidePool {
        /// The robot.
        robot: String,
        /// The link.
        link: String,
        /// Which face.
        face: &'static str,
        /// How far through it, m.
        depth: f64,
    },
    /// A wave gait on a robot whose servoed joints are not listed from the head back along its
    /// body: the gait's first command would go to the wrong joint.
    #[error(
        "robot `{robot}`: its gait numbers the servoed joints from the head in the order they are listed, but they \
         are listed {given} while the body's run {spine} from the head back: list them head first"
    )]
    GaitOrder {
        /// The robot.
        robot: String,
        /// The servoed joints as listed (the first as many as the body has).
        given: String,
        /// The body's servoed joints from the head back.
        spine: String,
    },
    /// A link that starts inside another robot's link, with contacts on: the contact solver
    /// would throw them apart in one step.
    #[error(
        "robot `{robot}`, link `{link}` starts {depth:.4} m inside robot `{other_robot}`, link `{other_link}`: \
         move one of the robots (its pose) so that they do not overlap"
    )]
    Overlap {
        /// The robot being spawned.
        robot: String,
        /// Its link.
        link: String,
        /// The robot it overlaps.
        other_robot: String,
        /// That robot's link.
        other_link: String,
        /// How deep, m.
        depth: f64,
    },
    /// Two robots whose output files would collide ([`rules::robot_names_collide`](crate::rules::robot_names_collide)).
    #[error("robot `{name}` cannot share a pool with robot `{other}`: {why}")]
    RobotNamesCollide {
        /// The robot being added.
        name: String,
        /// The robot already there.
        other: String,
        /// Which files would collide.
        why: String,
    },
    /// The spec is not valid ([`RobotSpec::validate`](crate::RobotSpec::validate)): every error
    /// found, at least one.
    #[error("{}", invalid_text(.0))]
    Invalid(Vec<SpecError>),
    /// A link carries a force model the engine's table does not have (a plugin that was not
    /// registered).
    #[error("link `{link}` carries the force model `{model}`, which is not registered; registered: {}", known.join(", "))]
    UnknownForceModel {
        /// The link.
        link: String,
        /// The model's name.
        model: String,
        /// The names in the table.
        known: Vec<String>,
    },
    /// rapier refused the joint (it would close a loop in the multibody).
    #[error("rapier refused joint `{joint}` (it would close a loop)")]
    JointRejected {
        /// Joint name.
        joint: String,
    },
}

fn invalid_text(errors: &[SpecError]) -> String {
    match errors {
        [] => "the robot spec is not valid".to_owned(),
        [one] => one.to_string(),
        [first, rest @ ..] => format!("{first} (and {} more)", rest.len()),
    }
}

/// Why a run was judged diverged.
#[derive(Debug, Clone, PartialEq)]
pub enum DivergenceReason {
    /// A pose or velocity is NaN or infinite.
    NonFinite,
    /// rapier disabled the body (its quarantine of non-finite states).
    Disabled,
    /// The link's speed passed the bound.
    Speed {
        /// Speed, m/s.
        speed: f64,
        /// Bound, m/s.
        bound: f64,
    },
    /// The link's angular speed passed the bound.
    AngularSpeed {
        /// Angular speed, rad/s.
        speed: f64,
        /// Bound, rad/s.
        bound: f64,
    },
    /// The implicit added mass's matrix (its robot's mass and added mass in joint space) could not
    /// be solved, so the step's added-mass correction was not applied.
    SingularAddedMass,
}

impl fmt::Display for DivergenceReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DivergenceReason::NonFinite => write!(f, "its state is not finite"),
            DivergenceReason::Disabled => write!(f, "rapier disabled its body (non-finite state)"),
            DivergenceReason::Speed { speed, bound } => {
                write!(f, "its speed {speed:.3} m/s passed the bound {bound} m/s")
            }
            DivergenceReason::AngularSpeed { speed, bound } => {
                write!(f, "its angular speed {speed:.3} rad/s passed the bound {bound} rad/s")
            }
            DivergenceReason::SingularAddedMass => write!(
                f,
                "the added-mass correction's matrix is singular (a direction with neither mass nor added mass), \
                 so the step's added mass could not be applied"
            ),
        }
    }
}

/// A run that diverged: which robot and link, at which step and time, and why.
#[derive(Debug, Error, Clone, PartialEq)]
#[error("the run diverged: robot `{robot}`, link `{link}`, step {step}, t = {time:.6} s: {reason}")]
pub struct Divergence {
    /// Robot name.
    pub robot: String,
    /// Link name.
    pub link: String,
    /// The step after which it was seen.
    pub step: u64,
    /// Simulated time, s.
    pub time: f64,
    /// What was seen.
    pub reason: DivergenceReason,
}

/// Engine settings out of range.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum EngineError {
    /// A setting is not a positive finite number.
    #[error("{what} must be a positive finite number, got {value}")]
    NotPositive {
        /// The setting.
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A setting outside what the engine can run ([`rules`](crate::rules)).
    #[error("{what}: {problem}")]
    Setting {
        /// The setting.
        what: &'static str,
        /// What is wrong with it.
        problem: crate::Problem,
    },
}
