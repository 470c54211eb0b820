//! `objr scene`: build one trial's layout of a task, run the privileged oracle on it and report
//! the stages, the outcome and the timings (a look at a task, and the oracle's proof that the
//! layout is solvable).

use serde::Serialize;
use tasks::success::Outcome;

/// What `objr scene --json` prints.
#[derive(Debug, Clone, Serialize)]
pub struct SceneReport {
    pub task: String,
    /// The trial index whose layout was built (the layout seed derives from task and index).
    pub seed: u64,
    pub layout_seed: String,
    pub success: bool,
    pub stages: Vec<tasks::success::Stage>,
    pub failure: Option<&'static str>,
    pub sim_s: f64,
    pub wall_s: f64,
}

/// Why a scene could not be shown.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("unknown task '{0}' (expected one of: {1})")]
    UnknownTask(String, String),
    #[error(transparent)]
    Task(#[from] tasks::task::TaskError),
}

/// Runs the oracle on trial `seed` of `task`.
pub fn run(task: &str, seed: u64) -> Result<SceneReport, SceneError> {
    let t = tasks::registry::by_id(task)
        .ok_or_else(|| SceneError::UnknownTask(task.into(), tasks::registry::ids().join(", ")))?;
    let physics = scenes::config::PhysicsConfig::default();
    let run = tasks::task::run_oracle(t.as_ref(), seed, &physics)?;
    let Outcome {
        stages,
        success,
        failure,
    } = run.outcome;
    Ok(SceneReport {
        task: run.task,
        seed,
        layout_seed: format!("{:#018x}", run.seed),
        success,
        stages,
        failure: failure.map(|f| f.as_str()),
        sim_s: run.sim_s,
        wall_s: run.wall_s,
    })
}
