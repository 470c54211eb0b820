//! `objr scene`: build one trial's layout of a task, run the privileged oracle on it and report
//! the stages, the outcome and the timings (a look at a task, and the oracle's proof that the
//! layout is solvable). With `--observed` the oracle plans from the perception model's
//! observations of the trial instead of its truth (`tasks::perception::ObservedView`): the
//! ceiling of what the execution layer makes of observation error.

use crate::error::HarnessError;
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
    /// Whether the oracle planned from observations (`--observed`) rather than the truth.
    pub observed: bool,
    /// Why the oracle could not plan a step, from the truth or from what it observed (the
    /// trial is then `plan_failed`).
    pub plan_error: Option<String>,
}

/// What the oracle plans from: the truth, or `demonstrator`'s trial as `perception` observes it.
#[derive(Debug, Clone, Copy)]
pub enum OracleSees<'a> {
    Truth,
    Observed {
        demonstrator: &'a str,
        perception: &'a tasks::perception::PerceptionConfig,
    },
}

/// Runs the oracle on trial `seed` of `task`.
pub fn run(task: &str, seed: u64, sees: OracleSees) -> Result<SceneReport, HarnessError> {
    let t = tasks::registry::by_id(task).ok_or_else(|| crate::demo::unknown_task(task))?;
    let physics = scenes::config::PhysicsConfig::default();
    let t0 = std::time::Instant::now();
    let played = match sees {
        OracleSees::Truth => tasks::task::run_oracle(t.as_ref(), seed, &physics),
        OracleSees::Observed {
            demonstrator,
            perception,
        } => {
            // The demonstrator id seeds the observation noise, as in `objr run`.
            let id = tasks::demonstrator::Demonstrator::load(demonstrator)
                .map_err(|e| HarnessError::BadInput(format!("--demonstrator: {e}")))?
                .id;
            tasks::perception::run_observed_oracle(t.as_ref(), seed, &physics, &id, perception)
        }
    };
    let observed = matches!(sees, OracleSees::Observed { .. });
    let run = match played {
        Ok(run) => run,
        // A step the oracle cannot plan (out of reach, or no reachable grasp heading; from the
        // truth or from what it observed) is the trial's outcome, as a method's plan failure
        // is. An invalid plan (a bug) is still an error.
        Err(
            e @ tasks::task::TaskError::Oracle {
                source:
                    tasks::oracle::OracleError::NoHeading { .. } | tasks::oracle::OracleError::Reach(_),
                ..
            },
        ) => {
            return Ok(SceneReport {
                task: t.id().into(),
                seed,
                layout_seed: format!("{:#018x}", tasks::layout::trial_seed(t.id(), seed)),
                success: false,
                stages: t
                    .stage_names()
                    .iter()
                    .map(|n| tasks::success::Stage {
                        name: (*n).into(),
                        success: false,
                    })
                    .collect(),
                failure: Some(tasks::success::FailureLabel::PlanFailed.as_str()),
                sim_s: 0.0,
                wall_s: t0.elapsed().as_secs_f64(),
                observed,
                plan_error: Some(e.to_string()),
            });
        }
        Err(e) => return Err(e.into()),
    };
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
        observed,
        plan_error: None,
    })
}
