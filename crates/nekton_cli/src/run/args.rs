//! Arguments of `nekton run` (clap derive: the doc comments are the help text).

use clap::Args;
use std::path::PathBuf;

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
    /// Whether a Rerun recording is asked for (`--rrd`, `--spawn` or `--connect`).
    #[must_use]
    pub fn records(&self) -> bool {
        self.rrd.is_some() || self.spawn || self.connect.is_some()
    }
}
