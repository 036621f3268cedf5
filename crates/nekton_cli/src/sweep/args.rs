//! Arguments of `nekton sweep` (clap derive: the doc comments are the help text).

use crate::args::MergeArgs;
use crate::args::SlurmJobArgs;
use clap::{Args, Subcommand};
use std::path::PathBuf;

/// Arguments of `nekton sweep`: a sweep, or with `merge`, the joining of its shards.
#[derive(Args, Debug, Clone)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct SweepCommand {
    /// `merge`: join shard folders into one.
    #[command(subcommand)]
    pub action: Option<SweepAction>,
    /// The sweep.
    #[command(flatten)]
    pub sweep: SweepArgs,
}

/// What `nekton sweep` does besides sweeping.
#[derive(Subcommand, Debug, Clone)]
pub enum SweepAction {
    /// Join the folders of a sweep's shards (`--shard I/N`, one per I) into one folder, its rows in
    /// point order, checking that they come from the same scene and values and that every point is
    /// there.
    Merge(MergeArgs),
}

/// Arguments of a sweep.
#[derive(Args, Debug, Clone)]
pub struct SweepArgs {
    /// Scene file (RON).
    #[arg(required_unless_present = "from", conflicts_with = "from")]
    pub scene: Option<PathBuf>,
    /// A sweep file (RON): `(scene: "FILE", set: ["PATH=VALUES", ...], zip: false)`, the scene's
    /// path relative to the sweep file; any --set adds to its values.
    #[arg(long, value_name = "SWEEP")]
    pub from: Option<PathBuf>,
    /// A swept value: `PATH=v1,v2,...` or `PATH=lo:hi:step` (PATH as for `run --set`, each value
    /// RON text). Several make a grid, the last fastest.
    #[arg(long = "set", value_name = "PATH=VALUES", required_unless_present = "from")]
    pub set: Vec<String>,
    /// Read and check every point, print how many there are, run nothing.
    #[arg(long, conflicts_with = "slurm")]
    pub dry_run: bool,
    /// Pair the values of every --set (each needs as many) instead of taking their grid.
    #[arg(long)]
    pub zip: bool,
    /// The folder for the results (made if missing; a folder that already has results is refused).
    #[arg(long, value_name = "DIR", required = true)]
    pub out: Option<PathBuf>,
    /// No progress bar (it is also off when stderr is not a terminal).
    #[arg(long)]
    pub quiet: bool,
    /// Also write each point's time series, the CSV files of `nekton run --csv`, into
    /// DIR/points/<point>/.
    #[arg(long)]
    pub csv: bool,
    /// With --csv, the sampling rate in Hz instead of each point's scene's (default: every step).
    #[arg(long, value_name = "HZ", requires = "csv")]
    pub record_hz: Option<f64>,
    /// With --csv, also <robot>_forces.csv (every force model's wrench on every link) and
    /// <robot>_moments.csv (each model's force and moment on the whole robot).
    #[arg(long, requires = "csv")]
    pub forces: bool,
    /// Run only the I-th of N disjoint slices of the points (point k is in slice k mod N + 1), for
    /// a cluster's job array; join the slices' folders with `nekton sweep merge`.
    #[arg(long, value_name = "I/N", conflicts_with = "slurm")]
    pub shard: Option<nekton_run::Shard>,
    /// Run nothing here: write DIR/sweep.sbatch, a Slurm job array of N shards (shard I into
    /// DIR/shards/I), and DIR/merge.sbatch, which joins them into DIR.
    #[arg(long, value_name = "N")]
    pub slurm: Option<usize>,
    /// The job's options.
    #[command(flatten)]
    pub job: SlurmJobArgs,
}
