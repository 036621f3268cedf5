//! Arguments of `nekton optimise-links` (clap derive: the doc comments are the help text).

use clap::Args;
use std::path::PathBuf;

/// Which of paper 000's errors the lengths minimise.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default)]
pub enum ErrorArg {
    /// Eq. 8's linear error, its magnitude, mean over a period (Table 4's criterion).
    #[default]
    Linear,
    /// Eq. 9, the square error, mean over a period.
    Square,
}

/// Which fitting method the lengths are optimised for.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum FittingArg {
    /// Paper 000's rigid-body fitting.
    RigidBody,
    /// Link ends on the curve.
    Curve,
}

/// Arguments of `nekton optimise-links`.
#[derive(Args, Debug, Clone)]
pub struct LinksArgs {
    /// Scene file (RON) with a robot whose gait is a body wave.
    pub scene: PathBuf,
    /// The robot (default: the first with a body-wave gait).
    #[arg(long, value_name = "NAME")]
    pub robot: Option<String>,
    /// The numbers of links to optimise for, e.g. `1,2,3,4` (Table 4's rows), each 1 to 12.
    #[arg(long, value_name = "N,...", value_delimiter = ',', default_value = "1,2,3,4")]
    pub links: Vec<usize>,
    /// The error minimised.
    #[arg(long, value_enum, default_value_t = ErrorArg::Linear)]
    pub error: ErrorArg,
    /// The fitting method the lengths are optimised for (default: the gait's own).
    #[arg(long, value_enum)]
    pub fitting: Option<FittingArg>,
    /// Only chains whose links get shorter from head to tail (paper 000's design rule).
    #[arg(long)]
    pub decreasing: bool,
    /// Set a scene value before reading it (as `nekton run --set`). Repeatable.
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub set: Vec<nekton_scene::Assignment>,
}
