//! Nekton's command line: `nekton run`, `check`, `inspect`, `sweep` (and `sweep merge`), `plot`,
//! `optimise-links`, `validate`, `calibrate`.
//!
//! The binary is glue: [`main_with`] parses the arguments and runs the command; every command
//! returns `Result<(), CliError>`, and `main_with` prints the error chain once and returns the
//! documented exit code (0 done, 1 the run failed, 2 bad input or usage, 130 interrupted). Each
//! command is a module with its own clap arguments. A lab's own binary registers its
//! morphologies and calls [`main_with`].

#![allow(clippy::print_stdout)]

/// Prints a line on stdout; when stdout is closed (`nekton inspect ... | head`), ends the process
/// quietly with success, as command-line tools do, instead of panicking.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::write_line(format_args!($($arg)*))
    };
}

mod args;
mod calibrate;
mod error;
mod inspect;
mod links;
mod plot;
mod run;
mod series;
mod slurm;
mod sweep;
mod validate;

pub use args::{Cli, Command};
pub use error::{CliError, EXIT_BAD_INPUT, EXIT_INTERRUPTED, EXIT_RUN_FAILED};
pub use run::{VIEWING_HZ, published_speeds, summary_table};

use clap::Parser;
use nekton_scene::Registry;
use std::process::ExitCode;

/// The demo scene shipped in the binary: `nekton run` with no scene runs it.
pub const DEMO_SCENE: &str = include_str!("../../../scenes/p000_three_link_fish.ron");

/// The name the demo scene goes by in messages.
pub const DEMO_SCENE_NAME: &str = "<demo: scenes/p000_three_link_fish.ron>";

/// Parses the process arguments and runs the command with the given morphologies.
#[must_use]
pub fn main_with(registry: Registry) -> ExitCode {
    let cli = Cli::parse();
    let ended = match cli.command.unwrap_or_default() {
        Command::Run(args) => run::command(&args, &registry),
        Command::Check(args) => inspect::check(&args, &registry),
        Command::Inspect(args) => inspect::inspect(&args, &registry),
        Command::Sweep(args) => sweep::command(&args, &registry),
        Command::Plot(args) => plot::command(&args),
        Command::Series(args) => series::command(&args),
        Command::OptimiseLinks(args) => links::command(&args, &registry),
        Command::Validate(args) => validate::command(&args, &registry),
        Command::Calibrate(args) => calibrate::command(&args, &registry),
        Command::Morphologies => {
            for (name, description) in registry.describe() {
                out!("{name:<16} {description}");
            }
            Ok(())
        }
    };
    match ended {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            error.report();
            ExitCode::from(error.code())
        }
    }
}

/// Writes one line on stdout (the `out!` macro's body).
fn write_line(args: std::fmt::Arguments<'_>) {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    if writeln!(stdout, "{args}").is_err() {
        std::process::exit(0);
    }
}

/// Prints the warnings on stderr, each as `warning: file:line:col: field: message` (a flag's as
/// `warning: --flag VALUE: message`); with `deny`, any of them refuses the command.
///
/// # Errors
/// With `deny`, how many warnings there were.
fn warn(warnings: &[impl std::fmt::Display], deny: bool) -> anyhow::Result<()> {
    for warning in warnings {
        eprintln!("warning: {warning}");
    }
    if deny && !warnings.is_empty() {
        anyhow::bail!("{} warning(s), refused by --deny-warnings", warnings.len());
    }
    Ok(())
}
