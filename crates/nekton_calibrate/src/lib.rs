//! Calibration maths for Nekton, pure (no ECS, no rapier): fitting a scene's unknown coefficients
//! to a measured trajectory is minimising a trajectory error over a box of values.
//!
//! - [`Bounds`]: the box `lo <= x <= hi` each fitted value lives in; the minimisers work in the
//!   unit cube and map into it, folding a step that leaves it back in (so every value an
//!   objective sees is within its bounds).
//! - [`minimise`]: CMA-ES (Hansen's covariance matrix adaptation, with IPOP restarts: each restart
//!   doubles the population; Auger and Hansen 2005) through the `cmaes` crate, or Nelder-Mead
//!   through `argmin`; seeded, so that the same seed gives the same fit bit for bit, with the
//!   population evaluated on all cores (CMA-ES) without changing a bit. The start is the first
//!   evaluation, the fit the [`Least`] of all of them (never worse than the start), and the
//!   budget of evaluations is never exceeded (CMA-ES's last generation is cut to fit).
//! - [`dtw`]: dynamic time warping between two multi-column series with a Sakoe-Chiba window, the
//!   error paper 004 fitted its model with; it fills only the window's band, [`dtw_cells`] cells.
//! - [`rmse`]: the root-mean-square difference of two series sampled at the same instants.
//! - [`pareto_front`]: NSGA-II for two or more objectives, with `gamultiobj`'s Pareto fraction and
//!   paper 004's settings as the defaults, its first population holding the start if given, its
//!   evaluations within a budget if given.
//!
//! The objectives that run scenes live in `nekton_run::calibration`, the command in `nekton_cli`;
//! `docs/calibration.md` states the methods and their sources.

mod bounds;
mod dtw;
mod error;
mod least;
mod minimise;
mod nsga2;
mod rmse;

pub use bounds::Bounds;
pub use dtw::{MAX_DTW_CELLS, dtw, dtw_cells};
pub use error::CalibrateError;
pub use least::Least;
pub use minimise::{Fit, Method, Settings, minimise};
pub use nsga2::{GaSettings, Member, pareto_front};
pub use rmse::rmse;
