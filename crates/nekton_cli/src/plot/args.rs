//! Arguments of `nekton plot` (clap derive: the doc comments are the help text).

use clap::Args;
use std::path::PathBuf;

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
