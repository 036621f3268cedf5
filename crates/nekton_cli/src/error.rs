//! The command line's one error: what went wrong, as a chain of messages, and the exit code it
//! ends the process with. Every command returns `Result<(), CliError>`; `main_with` prints the
//! chain and exits, in one place.

/// Exit code: bad input or usage.
pub const EXIT_BAD_INPUT: u8 = 2;
/// Exit code: the run failed (diverged, a check failed, a point failed).
pub const EXIT_RUN_FAILED: u8 = 1;
/// Exit code of a run stopped by Ctrl-C or SIGTERM (128 + SIGINT, as shells report it).
pub const EXIT_INTERRUPTED: u8 = 130;

/// Why a command ended without success.
#[derive(Debug)]
pub struct CliError {
    /// The message chain (`None`: the command has shown what failed with its results).
    error: Option<anyhow::Error>,
    /// The exit code.
    code: u8,
}

impl CliError {
    /// Bad input or usage (exit 2).
    pub fn bad_input(error: impl Into<anyhow::Error>) -> Self {
        Self { error: Some(error.into()), code: EXIT_BAD_INPUT }
    }

    /// The run failed (exit 1).
    pub fn run_failed(error: impl Into<anyhow::Error>) -> Self {
        Self { error: Some(error.into()), code: EXIT_RUN_FAILED }
    }

    /// Stopped by a signal (exit 130).
    pub fn interrupted(error: impl Into<anyhow::Error>) -> Self {
        Self { error: Some(error.into()), code: EXIT_INTERRUPTED }
    }

    /// A run that failed in a way the command printed with its results (the failed checks of
    /// `nekton validate`, the failed points of a sweep): exit 1, nothing more said.
    #[must_use]
    pub fn shown() -> Self {
        Self { error: None, code: EXIT_RUN_FAILED }
    }

    /// The exit code.
    #[must_use]
    pub fn code(&self) -> u8 {
        self.code
    }

    /// Prints the chain on stderr: `error: ...`, then each cause as `  caused by: ...`.
    pub fn report(&self) {
        let Some(error) = &self.error else { return };
        eprintln!("error: {error}");
        for cause in error.chain().skip(1) {
            eprintln!("  caused by: {cause}");
        }
    }
}

/// Bad input is what most errors are: a file, a flag or a scene that cannot be used.
impl From<anyhow::Error> for CliError {
    fn from(error: anyhow::Error) -> Self {
        Self::bad_input(error)
    }
}
