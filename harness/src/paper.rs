//! `objr paper`: every trial behind the paper's Tables I–III and Fig. 5 in one run directory,
//! then the report ([`crate::report`]).
//!
//! The plan (N trials per cell, trial indices S … S+N−1, default perception):
//! - Table I: all six tasks × the registered methods among OKAMI, ORION, ObjRetarget, plus
//!   `direct` (the floor), variant full, demonstrator 1;
//! - Tables II and III: ObjRetarget's variants that the tables show
//!   ([`crate::report::ablation_variants`]: `hand-init`, `hand-geometry,hand-init`,
//!   `arm-init`, `arm-plane`) on all six tasks, demonstrator 1 (the full variant is Table I's);
//! - Fig. 5: ObjRetarget full on the Fig. 5 tasks by demonstrators 2 and 3 (demonstrator 1 is
//!   Table I's).
//!
//! With N = 20 and all four methods that is 6·4·20 + 6·4·20 + 3·2·20 = 1,080 trials. A method
//! that is not registered is left out and the report says its cells are empty.

use crate::report::{ReportOptions, report};
use crate::run::{Demos, HarnessError, RunOptions, RunSummary, execute, synthetic_demos};
use crate::trial::TrialKey;
use serde::{Deserialize, Serialize};

/// Table I's methods, in the table's order (`direct` is the floor column).
pub const TABLE1_METHODS: [&str; 4] = ["okami", "orion", "objretarget", "direct"];
/// Fig. 5's extra demonstrators (demonstrator 1 comes from Table I).
pub const FIG5_DEMONSTRATORS: [&str; 2] = ["2", "3"];

/// The configuration of a paper run (written to `config.toml`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperConfig {
    pub trials: u64,
    pub first_trial: u64,
    pub methods: Vec<String>,
    pub fig5_tasks: Vec<String>,
    pub perception: tasks::perception::PerceptionConfig,
    /// This process's shard `(i, n)` of the plan (keys whose plan index is `i` mod `n`); the
    /// report is written only by an unsharded run or by `objr merge`.
    pub shard: (u64, u64),
}

impl PaperConfig {
    /// N trials from index `first_trial`, with every registered paper method.
    pub fn new(trials: u64, first_trial: u64, fig5_tasks: Vec<String>) -> Self {
        let registered = baselines::ids();
        Self {
            trials,
            first_trial,
            methods: TABLE1_METHODS
                .iter()
                .filter(|m| registered.contains(m))
                .map(|m| m.to_string())
                .collect(),
            fig5_tasks,
            perception: Default::default(),
            shard: (0, 1),
        }
    }
}

/// The paper's trial keys, in a fixed order.
pub fn plan(config: &PaperConfig) -> Vec<TrialKey> {
    let tasks = tasks::registry::ids();
    let trials = config.first_trial..config.first_trial + config.trials;
    let key =
        |task: &str, method: &str, variant: String, demonstrator: &str, trial: u64| TrialKey {
            task: task.into(),
            method: method.into(),
            variant,
            demonstrator: demonstrator.into(),
            trial,
        };
    let mut keys = vec![];
    for t in &tasks {
        for m in &config.methods {
            for i in trials.clone() {
                keys.push(key(t, m, "full".into(), "1", i));
            }
        }
    }
    if config.methods.iter().any(|m| m == "objretarget") {
        for name in crate::report::ablation_variants() {
            for t in &tasks {
                for i in trials.clone() {
                    keys.push(key(t, "objretarget", name.into(), "1", i));
                }
            }
        }
        for d in FIG5_DEMONSTRATORS {
            for t in &config.fig5_tasks {
                for i in trials.clone() {
                    keys.push(key(t, "objretarget", "full".into(), d, i));
                }
            }
        }
    }
    keys
}

/// Runs the paper's plan into `opts.out` and writes the report there.
pub fn run(config: &PaperConfig, opts: &RunOptions) -> Result<RunSummary, HarnessError> {
    for t in &config.fig5_tasks {
        if tasks::registry::by_id(t).is_none() {
            return Err(HarnessError::BadInput(format!(
                "--fig5-tasks: unknown task '{t}' (expected one of: {})",
                tasks::registry::ids().join(", ")
            )));
        }
    }
    let all: Vec<String> = tasks::registry::ids()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let mut demos: Demos = synthetic_demos(&all, "1")?.1;
    if config.methods.iter().any(|m| m == "objretarget") {
        for d in FIG5_DEMONSTRATORS {
            demos.extend(synthetic_demos(&config.fig5_tasks, d)?.1);
        }
    }
    let keys: Vec<TrialKey> = plan(config)
        .into_iter()
        .enumerate()
        .filter(|(i, _)| *i as u64 % config.shard.1 == config.shard.0)
        .map(|(_, k)| k)
        .collect();
    let text = toml::to_string(config).map_err(|e| HarnessError::Io(format!("config: {e}")))?;
    let summary = execute(
        &keys,
        &demos,
        &config.perception,
        &scenes::layer::Layer::default(),
        &text,
        opts,
    )?;
    if config.shard.1 > 1 {
        return Ok(summary);
    }
    report(
        &opts.out,
        &opts.out,
        &ReportOptions {
            demonstrator: "1".into(),
            fig5_tasks: config.fig5_tasks.clone(),
        },
    )?;
    Ok(summary)
}
