//! `objr demo`: synthesise a task's human demonstration by a demonstrator and write it as a
//! demo file (`tasks::demo_file`), the same format users feed their own demonstrations in.

use std::path::Path;
use tasks::demonstrator::{Demonstrator, DemonstratorError};

/// What `objr demo` wrote.
#[derive(Debug, Clone)]
pub struct DemoSummary {
    pub task: String,
    pub demonstrator: String,
    pub frames: usize,
    pub duration_s: f64,
    pub objects: usize,
}

/// Why a demo could not be written.
#[derive(Debug, thiserror::Error)]
pub enum DemoCmdError {
    #[error("unknown task '{0}' (expected one of: {1})")]
    UnknownTask(String, String),
    #[error(transparent)]
    Demonstrator(#[from] DemonstratorError),
    #[error(transparent)]
    Synthesis(#[from] tasks::demo::DemoError),
    #[error(transparent)]
    File(#[from] tasks::demo_file::DemoFileError),
}

impl DemoCmdError {
    /// Bad input (exit 2) rather than a failure to make the demo (exit 1).
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            DemoCmdError::UnknownTask(..) | DemoCmdError::Demonstrator(_) | DemoCmdError::File(_)
        )
    }
}

/// Synthesises `task` by `demonstrator` (a built-in id or a TOML profile) with `seed` and
/// writes it to `out`.
pub fn run(
    task: &str,
    demonstrator: &str,
    seed: u64,
    out: &Path,
) -> Result<DemoSummary, DemoCmdError> {
    let t = tasks::registry::by_id(task)
        .ok_or_else(|| DemoCmdError::UnknownTask(task.into(), tasks::registry::ids().join(", ")))?;
    let d = Demonstrator::load(demonstrator)?;
    let demo = tasks::demo::synthesize(t.as_ref(), &d, seed)?;
    tasks::demo_file::write(out, &demo)?;
    Ok(DemoSummary {
        task: demo.task.clone(),
        demonstrator: d.id.clone(),
        frames: demo.frames.len(),
        duration_s: demo.frames.last().map(|f| f.t).unwrap_or(0.0),
        objects: demo.objects.len(),
    })
}
