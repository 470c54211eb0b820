//! The harness's error: bad input (exit code 2) or a failure while running (exit code 1).

/// Bad input or an infrastructure failure.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error("{0}")]
    BadInput(String),
    #[error("{0}")]
    Io(String),
    #[error(transparent)]
    Trial(#[from] Box<crate::trial::TrialError>),
}

impl RunError {
    pub fn is_bad_input(&self) -> bool {
        matches!(self, RunError::BadInput(_))
    }
}
