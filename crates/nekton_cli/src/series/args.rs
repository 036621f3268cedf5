//! Arguments of `nekton series` (clap derive: the doc comments are the help text).

use clap::Args;
use std::path::PathBuf;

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
