//! The harness's one error type, [`HarnessError`]: bad input (exit code 2) or a failure while
//! running (exit code 1), for every command.

/// Bad input or a failure while running.
#[derive(Debug, thiserror::Error)]
pub enum HarnessError {
    /// A flag, id or file the user gave is not what was expected (the message names it).
    #[error("{0}")]
    BadInput(String),
    /// Reading or writing a file failed.
    #[error("{0}")]
    Io(String),
    /// A trial could not run at all (not a task failure: those are labelled rows).
    #[error(transparent)]
    Trial(#[from] Box<crate::trial::TrialError>),
    /// A demonstrator profile could not be read.
    #[error(transparent)]
    Demonstrator(#[from] tasks::demonstrator::DemonstratorError),
    /// A demo file could not be read or written.
    #[error(transparent)]
    DemoFile(#[from] tasks::demo_file::DemoFileError),
    /// A demonstration could not be synthesised.
    #[error(transparent)]
    Synthesis(#[from] tasks::demo::DemoError),
    /// A task's oracle run failed.
    #[error(transparent)]
    Task(#[from] tasks::task::TaskError),
}

impl HarnessError {
    /// Bad input (exit code 2) rather than a failure while running (exit code 1).
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            HarnessError::BadInput(_) | HarnessError::Demonstrator(_) | HarnessError::DemoFile(_)
        )
    }

    /// The process exit code for this error: 2 for bad input, 1 otherwise.
    pub fn exit_code(&self) -> u8 {
        if self.is_bad_input() { 2 } else { 1 }
    }
}
