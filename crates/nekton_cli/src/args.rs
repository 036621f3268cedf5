//! The command line's top level (clap derive: the doc comments are the help text): the commands,
//! each with its own arguments in its module (`run::RunArgs`, `sweep::SweepArgs`, ...), and the
//! arguments two commands share (a Slurm job's, a merge's).

use crate::calibrate::CalibrateCommand;
use crate::inspect::SceneArg;
use crate::links::LinksArgs;
use crate::plot::PlotArgs;
use crate::run::RunArgs;
use crate::series::SeriesArgs;
use crate::sweep::SweepCommand;
use crate::validate::ValidateArgs;
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// Nekton: simulate bio-inspired underwater robots (robotic fish, fin rowers, flippered robots)
/// from RON scene files.
///
/// Exit codes: 0 done; 1 the run failed (it diverged: the message names robot, link, step and
/// time); 2 bad input or usage (the message names file:line:col and the field); 130 interrupted.
#[derive(Parser, Debug)]
#[command(name = "nekton", version, about, long_about)]
pub struct Cli {
    /// What to do (default: `run` the demo scene).
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Run a scene and print a per-robot summary (distance, mean speed, body lengths per second).
    Run(RunArgs),
    /// Validate a scene without running it.
    Check(SceneArg),
    /// Print what the engine builds for each link: mass properties, added-mass matrices and their
    /// basis, volume and centre of buoyancy, force models.
    Inspect(SceneArg),
    /// Run a scene at every point of a grid of values set by path, in parallel, writing one row
    /// per point and robot to DIR/results.csv and DIR/results.jsonl; or a slice of them
    /// (`--shard`), or a Slurm job array of slices (`--slurm`); `sweep merge` joins slices.
    Sweep(SweepCommand),
    /// Draw a finished sweep's metric against a swept value (PNG and SVG, in the sweep's folder),
    /// one line per robot, or per robot and value of a second swept value.
    Plot(PlotArgs),
    /// Draw columns of run CSV files (`nekton run --csv`) against time or another column (PNG and
    /// SVG): one line per file and column, e.g. each force model's pitching moment from
    /// `<robot>_moments.csv`, or two runs' speeds on the same axes.
    Series(SeriesArgs),
    /// Find the link-length ratio that fits a robot's body wave best (paper 000's eq. 8 linear
    /// error, or eq. 9's square error), for 1 to N links over the robot's own span, and print it
    /// in paper 000's Table 4 layout beside the robot's own lengths.
    OptimiseLinks(LinksArgs),
    /// Run the validation cases (docs/validation.md) and write a Markdown report: case, quantity,
    /// source, expected, simulated, error, band, verdict. Exit 1 if any check fails.
    Validate(ValidateArgs),
    /// Fit a scene's unknown values to a measured trajectory of one of its robots (a CSV of time
    /// and any of x, y, z, roll, pitch, yaw, or a run's own CSV): writes DIR/fitted.ron (the
    /// scene with the fitted values, each commented), DIR/report.md (errors, values, their spread
    /// and correlations) and DIR/fit.png (target against the start and the fitted run); a rerun
    /// with the same arguments resumes from DIR/evaluations.csv.
    Calibrate(CalibrateCommand),
    /// List the registered morphologies.
    Morphologies,
}

/// The options of a Slurm job that `--slurm` writes (a sweep's or a calibration's).
#[derive(Args, Debug, Clone, Default)]
pub struct SlurmJobArgs {
    /// With --slurm, submit both scripts (`sbatch`), the merge to start after every array task
    /// ends.
    #[arg(long, requires = "slurm")]
    pub submit: bool,
    /// With --slurm, the cores of each array task (its points run on that many threads).
    #[arg(long, value_name = "C", requires = "slurm", default_value_t = 1)]
    pub cpus_per_task: usize,
    /// With --slurm, an option for both scripts' `#SBATCH` lines, e.g. `--sbatch=--partition=short`
    /// or `--sbatch=--time=02:00:00`. Repeatable.
    #[arg(long = "sbatch", value_name = "OPTION", requires = "slurm", allow_hyphen_values = true)]
    pub sbatch: Vec<String>,
}

/// Arguments of `nekton sweep merge`.
#[derive(Args, Debug, Clone)]
pub struct MergeArgs {
    /// The folders: a sweep's shards, one for each of 1/N to N/N, or a calibration's restarts; in
    /// any order.
    #[arg(required = true, value_name = "DIR")]
    pub dirs: Vec<PathBuf>,
    /// The folder for the joined results (made if missing; one that already has results is refused).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

impl Default for Command {
    fn default() -> Self {
        Command::Run(RunArgs::default())
    }
}
