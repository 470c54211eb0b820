//! `objr demo`: synthesise a task's human demonstration by a demonstrator and write it as a
//! demo file (`tasks::demo_file`), the same format users feed their own demonstrations in.

use crate::error::HarnessError;
use std::path::Path;
use tasks::demonstrator::Demonstrator;

/// What `objr demo` wrote.
#[derive(Debug, Clone)]
pub struct DemoSummary {
    pub task: String,
    pub demonstrator: String,
    pub frames: usize,
    pub duration_s: f64,
    pub objects: usize,
}

/// Synthesises `task` by `demonstrator` (a built-in id or a TOML profile) with `seed` and
/// writes it to `out`.
pub fn run(
    task: &str,
    demonstrator: &str,
    seed: u64,
    out: &Path,
) -> Result<DemoSummary, HarnessError> {
    let t = tasks::registry::by_id(task).ok_or_else(|| unknown_task(task))?;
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

/// The error of an unknown task id, listing the registered ones.
pub(crate) fn unknown_task(task: &str) -> HarnessError {
    HarnessError::BadInput(format!(
        "unknown task '{task}' (expected one of: {})",
        tasks::registry::ids().join(", ")
    ))
}
