//! Arguments of `nekton validate` (clap derive: the doc comments are the help text).

use clap::Args;
use std::path::PathBuf;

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
