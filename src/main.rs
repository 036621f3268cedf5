//! The `nekton` binary: registers the shipped morphologies and hands over to the CLI.

use std::process::ExitCode;

fn main() -> ExitCode {
    nekton::cli::main_with(nekton::registry())
}
