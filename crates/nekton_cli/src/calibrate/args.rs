//! Arguments of `nekton calibrate` (clap derive: the doc comments are the help text).

use crate::args::MergeArgs;
use crate::args::SlurmJobArgs;
use clap::{Args, Subcommand};
use std::path::PathBuf;

/// How `nekton calibrate` compares a run with the target.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ObjectiveArg {
    /// Root-mean-square difference at the target's times.
    #[default]
    Rmse,
    /// Dynamic time warping within a Sakoe-Chiba band (`--window`), as paper 004.
    Dtw,
    /// Per-cycle metrics: the target is a table of cycles (`cycle` and any of the run's cycle
    /// metrics, e.g. `mean_speed,max_speed,final_pitch_deg`), each metric's RMS error over its
    /// cycles divided by the RMS of its values.
    Cycles,
}

/// The minimiser of `nekton calibrate`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum OptimiserArg {
    /// CMA-ES (Hansen), seeded; default budget 1000 evaluations.
    #[default]
    Cmaes,
    /// The genetic algorithm of paper 004 (NSGA-II with gamultiobj's Pareto fraction: population
    /// 80, crossover 0.8, Pareto fraction 0.4); default budget its 80 x (1 + 50) evaluations.
    Ga,
    /// Nelder-Mead; default budget 1000 evaluations.
    NelderMead,
}

/// What `nekton calibrate` aligns before it compares.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AlignArg {
    /// The target as it is: its times are the run's, its frame the world's.
    #[default]
    None,
    /// Fit the target's start time (within --max-offset).
    Time,
    /// Fit the target's horizontal frame: a turn about the vertical and a shift.
    Frame,
    /// Both.
    Both,
}

/// Arguments of `nekton calibrate`: a calibration, or with `merge`, the choosing among its
/// restarts.
#[derive(Args, Debug, Clone)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct CalibrateCommand {
    /// `merge`: keep the best of a calibration's restarts.
    #[command(subcommand)]
    pub action: Option<CalibrateAction>,
    /// The calibration.
    #[command(flatten)]
    pub calibrate: CalibrateArgs,
}

/// What `nekton calibrate` does besides calibrating.
#[derive(Subcommand, Debug, Clone)]
pub enum CalibrateAction {
    /// Keep the best of a calibration's restarts (`--shard I/N`, one folder each, any of them): its
    /// fitted scene, report and figure are copied into --out, and restarts.csv there lists every
    /// restart's error and values, checking that they are restarts of the same calibration.
    Merge(MergeArgs),
}

/// Arguments of `nekton calibrate`.
#[derive(Args, Debug, Clone)]
pub struct CalibrateArgs {
    /// Scene file (RON); its written values are the fit's start.
    #[arg(required = true)]
    pub scene: Option<PathBuf>,
    /// The measured trajectory: a CSV with a `time` column (s) and any of x, y, z (m, world),
    /// roll, pitch, yaw (deg), or qw, qx, qy, qz (`nekton run --csv`'s <robot>.csv); with
    /// `--objective cycles`, a table of cycles (`nekton run --csv`'s <robot>_cycles.csv, or a
    /// paper's).
    #[arg(long, value_name = "CSV", required = true)]
    pub target: Option<PathBuf>,
    /// A value to fit, its path as in `--set` and its bounds, e.g.
    /// `--fit robots[drop].params.links[0].buoyancy_offset[2]=0.001:0.01`. Repeatable.
    #[arg(long = "fit", value_name = "PATH=LO:HI", required = true)]
    pub fit: Vec<String>,
    /// The robot the target follows (needed when the scene has more than one).
    #[arg(long, value_name = "NAME")]
    pub robot: Option<String>,
    /// How a run is compared with the target.
    #[arg(long, value_enum, default_value_t)]
    pub objective: ObjectiveArg,
    /// Weights of the objective's terms: `position` (x, y, z together, m) and any column's name
    /// (x, y, z in m; roll, pitch, yaw in deg), e.g. `position=1,pitch=0.01`. Default: position=1
    /// and each angle column the target has at 0.01 (1 deg counts as 1 cm). With `--objective
    /// cycles`: the table's metrics, each 1 by default.
    #[arg(long, value_name = "TERM=W,...", value_delimiter = ',')]
    pub weights: Vec<String>,
    /// What to align before comparing.
    #[arg(long, value_enum, default_value_t)]
    pub align: AlignArg,
    /// With --align time or both (only), the largest start offset tried either way, 0 to 10000 s
    /// (default 0.5).
    #[arg(long, value_name = "S")]
    pub max_offset: Option<f64>,
    /// With --objective dtw (only), the Sakoe-Chiba band as a fraction of the target's rows, in
    /// (0, 1] (default 0.1).
    #[arg(long, value_name = "F")]
    pub window: Option<f64>,
    /// The minimiser.
    #[arg(long, value_enum, default_value_t)]
    pub optimiser: OptimiserArg,
    /// Evaluations (scene runs), 1 to 1000000, never exceeded: the first runs the scene at its
    /// written values, and the fit is the least error of them all, so never worse than the start
    /// (a generation the budget ends in is cut to fit). Default 1000, with --optimiser ga 4080.
    #[arg(long, value_name = "N")]
    pub budget: Option<usize>,
    /// With --optimiser ga and two or more terms: minimise the terms side by side (NSGA-II, as
    /// paper 004's gamultiobj) and write their Pareto front to DIR/pareto.csv; the fitted scene
    /// takes the front's member of least weighted sum.
    #[arg(long)]
    pub pareto: bool,
    /// The seed of every random draw: the same seed gives the same fit, bit for bit.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// The folder for the fitted scene, the report, the figure and the evaluations (made if
    /// missing; one that holds another calibration's evaluations is refused).
    #[arg(long, value_name = "DIR", required = true)]
    pub out: Option<PathBuf>,
    /// No progress bar (it is also off when stderr is not a terminal).
    #[arg(long)]
    pub quiet: bool,
    /// Run restart I of N: the same calibration from seed S + I - 1 (its minimiser's draws
    /// differ), for a cluster's job array; `nekton calibrate merge` keeps the best restart.
    #[arg(long, value_name = "I/N", conflicts_with = "slurm")]
    pub shard: Option<nekton_run::Shard>,
    /// Run nothing here: write DIR/calibrate.sbatch, a Slurm job array of N restarts (restart I
    /// into DIR/shards/I), and DIR/merge.sbatch, which keeps the best in DIR.
    #[arg(long, value_name = "N")]
    pub slurm: Option<usize>,
    /// The job's options.
    #[command(flatten)]
    pub job: SlurmJobArgs,
}

impl CalibrateArgs {
    /// The scene (clap requires it of a calibration).
    #[must_use]
    pub fn scene(&self) -> &std::path::Path {
        self.scene.as_deref().unwrap_or(std::path::Path::new(""))
    }

    /// The target (clap requires it of a calibration).
    #[must_use]
    pub fn target(&self) -> &std::path::Path {
        self.target.as_deref().unwrap_or(std::path::Path::new(""))
    }

    /// The output folder (clap requires it of a calibration).
    #[must_use]
    pub fn out(&self) -> &std::path::Path {
        self.out.as_deref().unwrap_or(std::path::Path::new(""))
    }

    /// `--max-offset`, or its default, 0.5 s.
    #[must_use]
    pub fn max_offset(&self) -> f64 {
        self.max_offset.unwrap_or(0.5)
    }

    /// `--window`, or its default, 0.1 of the rows.
    #[must_use]
    pub fn window(&self) -> f64 {
        self.window.unwrap_or(0.1)
    }

    /// The seed this run's minimiser draws from: `--seed`, plus `I - 1` for restart `--shard I/N`.
    #[must_use]
    pub fn restart_seed(&self) -> u64 {
        self.seed.wrapping_add(self.shard.map_or(0, |s| s.index as u64 - 1))
    }
}
