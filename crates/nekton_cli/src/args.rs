//! Command-line arguments (clap derive: the doc comments are the help text).

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// Nekton: simulate bio-inspired underwater robots (robotic fish, fin rowers, flippered robots)
/// from RON scene files.
///
/// Exit codes: 0 done; 1 the run failed (it diverged: the message names robot, link, step and
/// time); 2 bad input or usage (the message names file:line:col and the field).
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

/// Arguments of `nekton validate`.
#[derive(Args, Debug, Clone)]
pub struct ValidateArgs {
    /// The folder for the report, DIR/validation_report.md (made if missing); without it, the
    /// report goes to stdout.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Only the cases whose ids include one of these (e.g. `A1,C3`).
    #[arg(long, value_name = "ID,...", value_delimiter = ',')]
    pub cases: Vec<String>,
}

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

/// Arguments of `nekton plot`.
#[derive(Args, Debug, Clone)]
pub struct PlotArgs {
    /// The sweep's folder (its results.csv); several draw their robots on the same axes.
    #[arg(required = true, value_name = "DIR")]
    pub dirs: Vec<PathBuf>,
    /// Along x: a swept path, as written in the sweep (`robots[fish].gait.frequency`), or a
    /// metric (`U`, to draw power against speed).
    #[arg(long, value_name = "PATH")]
    pub x: String,
    /// The metric along y: U, BL_per_s, St, A_over_L, Re, stride_length, P_plus, E_plus_per_m,
    /// COT or tow_force.
    #[arg(long, value_name = "METRIC", default_value = "U")]
    pub y: String,
    /// A second swept path: one line per robot and value of it.
    #[arg(long, value_name = "PATH")]
    pub by: Option<String>,
    /// Reference points drawn on the same axes (a paper's table, an experiment's points): a CSV
    /// with the header `x,y,label`, one marker series per label.
    #[arg(long, value_name = "FILE")]
    pub reference: Option<PathBuf>,
    /// The folder for the figure (default: the first sweep's folder).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// The name an axis or a legend gives a swept path or a metric, with its unit:
    /// `--label "robots[rower].gait.ratio=stroke ratio R_F"` (repeatable; default: the path, and
    /// each metric's own name and unit).
    #[arg(long, value_name = "PATH=NAME")]
    pub label: Vec<String>,
    /// The y axis spans the data only (default: it starts from zero, so that a change is drawn
    /// at its size).
    #[arg(long)]
    pub y_from_data: bool,
}

/// Arguments of `nekton series`.
#[derive(Args, Debug, Clone)]
pub struct SeriesArgs {
    /// The CSV files (a header row, then numbers), at most 8.
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
    /// A column to draw from every file (repeatable, at most 8), e.g. `added_mass/my`.
    #[arg(long, required = true, value_name = "COLUMN")]
    pub y: Vec<String>,
    /// The column along x.
    #[arg(long, value_name = "COLUMN", default_value = "time")]
    pub x: String,
    /// What the legend calls a file's or a column's lines: `--label run_a/seamour_moments.csv=Kirchhoff`,
    /// `--label added_mass/my="added mass"` (repeatable; default: the file's name and the column).
    #[arg(long, value_name = "KEY=NAME")]
    pub label: Vec<String>,
    /// The y axis's name, with its unit (default: the columns).
    #[arg(long, value_name = "NAME")]
    pub y_label: Option<String>,
    /// The x axis's name, with its unit (default: the column; `time, s` for time).
    #[arg(long, value_name = "NAME")]
    pub x_label: Option<String>,
    /// The figure's title (default: the y axis's name against the x axis's, without units).
    #[arg(long, value_name = "TEXT")]
    pub title: Option<String>,
    /// The figure's file name, without extension: letters, digits, `_`, `-`, `.`.
    #[arg(long, value_name = "NAME", default_value = "series")]
    pub name: String,
    /// The folder for the figure (default: the first file's folder).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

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

impl Default for Command {
    fn default() -> Self {
        Command::Run(RunArgs::default())
    }
}

/// Arguments of `nekton run`.
#[derive(Args, Debug, Default, Clone)]
pub struct RunArgs {
    /// Scene file (RON). Without one, the demo scene built into the binary runs.
    pub scene: Option<PathBuf>,
    /// Simulated duration in seconds, instead of the scene's.
    #[arg(long, value_name = "S")]
    pub duration: Option<f64>,
    /// Write CSV time series into this folder: <robot>.csv (time, pose, velocity of the root link)
    /// and <robot>_joints.csv (angle, target, torque per joint). See docs/reference.md for the columns.
    #[arg(long, value_name = "DIR")]
    pub csv: Option<PathBuf>,
    /// With --csv, also write <robot>_forces.csv: every force model's wrench on every link it is
    /// attached to (world frame, N and N m about the link's centre of mass), and
    /// <robot>_moments.csv: each model's force on the whole robot and its moment about the robot's
    /// centre of mass, in the root link's frame (forward, left, up; `my` > 0 pitches the nose down).
    #[arg(long, requires = "csv")]
    pub forces: bool,
    /// Record the run for the Rerun viewer into this .rrd file (open it with `rerun FILE`).
    #[arg(long, value_name = "FILE", group = "rerun_sink")]
    pub rrd: Option<PathBuf>,
    /// Stream the run to a new Rerun viewer (needs the `rerun` binary on PATH:
    /// `pip install rerun-sdk==0.36.3`).
    #[arg(long, group = "rerun_sink")]
    pub spawn: bool,
    /// Stream the run to a running Rerun viewer at this URL, e.g. rerun+http://127.0.0.1:9876/proxy.
    #[arg(long, value_name = "URL", group = "rerun_sink")]
    pub connect: Option<String>,
    /// With a Rerun recording: open the viewer on a camera that follows this robot instead of the
    /// whole pool (every robot has such a view among the 3D tabs either way).
    #[arg(long, value_name = "ROBOT", requires = "rerun_sink")]
    pub follow: Option<String>,
    /// Recording rate in Hz for CSV and Rerun alike (they sample the same steps), instead of the
    /// scene's. Default: every step, or 30 Hz when recording for Rerun.
    #[arg(long, value_name = "HZ")]
    pub record_hz: Option<f64>,
    /// No progress bar (it is also off when stderr is not a terminal).
    #[arg(long)]
    pub quiet: bool,
    /// Threads to step the pool on, 1 to 256 (default: every core for 8 robots or more, else 1).
    /// With contacts off the robots are split over this many rapier worlds stepped in parallel;
    /// with contacts on the pool is one world. The numbers are the same for every value.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Refuse the run (exit 2, nothing run) if it has warnings: values of the scene or flags that
    /// have no effect where they are (--record-hz on a run that records nothing). For scripted use.
    #[arg(long)]
    pub deny_warnings: bool,
    /// Set a scene value before reading it, e.g. `--set robots[fish].gait.frequency=1.5`,
    /// `--set water.density=1025`, `--set robots[fish].params.links[tail].mass=0.02` (RON text; a
    /// field the file leaves at its default is written in). Repeatable; applied in order.
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub set: Vec<nekton_scene::Assignment>,
}

impl RunArgs {
    /// The Rerun sink asked for, if any.
    #[must_use]
    pub fn sink(&self) -> Option<nekton_rerun::Sink> {
        if let Some(path) = &self.rrd {
            Some(nekton_rerun::Sink::File(path.clone()))
        } else if self.spawn {
            Some(nekton_rerun::Sink::Spawn)
        } else {
            self.connect.clone().map(nekton_rerun::Sink::Connect)
        }
    }
}

/// A scene file argument.
#[derive(Args, Debug, Clone)]
pub struct SceneArg {
    /// Scene file (RON).
    pub scene: PathBuf,
    /// Refuse the scene (exit 2) if it has warnings: values that have no effect where they are.
    #[arg(long)]
    pub deny_warnings: bool,
    /// Set a scene value before reading it (as `nekton run --set`). Repeatable.
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub set: Vec<nekton_scene::Assignment>,
}
