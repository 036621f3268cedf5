//! Pure gait kinematics and control laws for Nekton: no ECS, no rapier.
//!
//! - [`body_wave`]: Lighthill's travelling body wave and its derivatives.
//! - [`cpg`]: a central pattern generator of coupled phase oscillators.
//! - [`fitting`]: fitting rigid links to a body wave (curve and rigid-body fitting).
//! - [`inverse_dynamics`]: recursive Newton-Euler over a link tree, floating base included (the
//!   feed-forward of computed-torque control).
//! - [`link_lengths`]: the link-length ratio that fits a body wave best (Nelder-Mead).
//! - [`phase_lag`]: phase-lag undulation of a chain's joints (`docs/physics.md` section 7).
//! - [`serpenoid`]: Hirose's serpenoid curve as a joint gait.
//! - [`table`]: trajectory tables (time, angle) through a shape-preserving cubic.
//! - [`servo`]: the PD joint servo law with a torque limit.
//! - [`rowing`]: the rowing stroke of a pectoral fin with power/recovery ratio.
//! - [`ramp`]: the smooth start that keeps targets from jumping at t = 0.

pub mod body_wave;
pub mod cpg;
pub mod fitting;
pub mod inverse_dynamics;
pub mod link_lengths;
pub mod phase_lag;
pub mod ramp;
pub mod rowing;
pub mod serpenoid;
pub mod servo;
pub mod table;

pub use body_wave::{BodyWave, WaveState};
pub use cpg::{Cpg, CpgParams};
pub use fitting::{FittedChain, Fitting, fit, mean_errors};
pub use inverse_dynamics::{Dof, DofMotion, InverseDynamics, InverseDynamicsError, SpatialInertia, TreeLink};
pub use link_lengths::{LinkError, LinkLengthError, LinkOptimum, LinkOrder, errors_of, optimise_lengths};
pub use phase_lag::{Envelope, PhaseLagWave};
pub use rowing::RowingStroke;
pub use serpenoid::Serpenoid;
pub use servo::PdGains;
pub use table::{Trajectory, TrajectoryError};

/// A joint command: target angle (rad) and target rate (rad/s).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointCommand {
    /// Target angle, rad.
    pub angle: f64,
    /// Target rate, rad/s.
    pub rate: f64,
}
