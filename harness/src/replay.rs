//! `objr replay KEY --mcap F [--run DIR]`: re-runs one trial from its key
//! (`task/method/variant/demonstrator/trial`, as in `trials.csv` and the reports) and writes
//! its recording ([`crate::record`]). With `--run DIR` the run's configuration (perception,
//! demonstration source) is used and the new row is compared with the row in
//! `DIR/trials.csv`: every column but the timings must be identical.

use crate::merge::AnyConfig;
use crate::run::{DemoSource, HarnessError, TrialRow, provenance, read_csv};
use crate::trial::{TrialKey, run_trial_episode};
use std::path::Path;
use std::sync::Arc;

/// Parses a trial key `task/method/variant/demonstrator/trial`.
pub fn parse_key(s: &str) -> Result<TrialKey, HarnessError> {
    let bad = |why: &str| {
        HarnessError::BadInput(format!(
            "trial key '{s}': {why} (expected task/method/variant/demonstrator/trial, e.g. fruit_place/direct/full/1/0)"
        ))
    };
    let parts: Vec<&str> = s.split('/').collect();
    let [task, method, variant, demonstrator, trial] = parts[..] else {
        return Err(bad("not five fields"));
    };
    if tasks::registry::by_id(task).is_none() {
        return Err(bad(&format!("unknown task '{task}'")));
    }
    let Some(m) = baselines::by_id(method) else {
        return Err(bad(&format!("unknown method '{method}'")));
    };
    if variant != "full" {
        for v in variant.split(',') {
            if !m.switches().iter().any(|s| s.id == v) {
                return Err(bad(&format!("method {method} has no ablation '{v}'")));
            }
        }
    }
    Ok(TrialKey {
        task: task.into(),
        method: method.into(),
        variant: variant.into(),
        demonstrator: demonstrator.into(),
        trial: trial
            .parse()
            .map_err(|_| bad(&format!("trial '{trial}' is not a number")))?,
    })
}

/// What a replay gave.
#[derive(Debug, Clone)]
pub struct Replayed {
    pub row: TrialRow,
    /// With `--run`: the columns that differ from the recorded row (empty = reproduced).
    pub differences: Option<Vec<String>>,
}

/// Replays `key` and writes `mcap`.
pub fn replay(key: &str, mcap: &Path, run_dir: Option<&Path>) -> Result<Replayed, HarnessError> {
    let key = parse_key(key)?;
    let (perception, demo, layer_off) = match run_dir.map(AnyConfig::read).transpose()? {
        Some(AnyConfig::Run(c)) => {
            let demo = match &c.demo {
                DemoSource::File { path } => tasks::demo_file::read(Path::new(path))
                    .map_err(|e| HarnessError::BadInput(e.to_string()))?,
                DemoSource::Synthetic { demonstrator } => synthesize(&key, demonstrator)?,
            };
            (c.perception, demo, c.layer_off)
        }
        Some(AnyConfig::Paper(c)) => (c.perception, synthesize(&key, &key.demonstrator)?, vec![]),
        None => (
            Default::default(),
            synthesize(&key, &key.demonstrator)?,
            vec![],
        ),
    };
    let layer = scenes::layer::Layer::with_off(&layer_off).map_err(|e| {
        HarnessError::BadInput(format!(
            "{}: layer_off: {e}",
            run_dir.map_or_else(String::new, |d| d.join("config.toml").display().to_string())
        ))
    })?;
    if demo.task != key.task || demo.demonstrator.id != key.demonstrator {
        return Err(HarnessError::BadInput(format!(
            "trial {key}: the run's demonstration is {} by demonstrator {}",
            demo.task, demo.demonstrator.id
        )));
    }
    let task = tasks::registry::by_id(&key.task).expect("checked");
    let method = baselines::configured(&key.method, &key.switches())
        .map_err(|e| HarnessError::BadInput(format!("trial {key}: variant: {e}")))?
        .expect("checked");
    let robot = Arc::new(scenes::robot::RobotModel::project_default());
    let conditions = crate::trial::Conditions {
        perception: &perception,
        layer,
    };
    let (result, episode) = run_trial_episode(
        &key,
        task.as_ref(),
        method.as_ref(),
        &demo,
        &robot,
        &conditions,
    )
    .map_err(|e| HarnessError::Io(e.to_string()))?;
    let row = TrialRow::from_result(&result);
    let differences = match run_dir {
        Some(dir) => {
            let rows = read_csv(&dir.join("trials.csv"))?;
            let old = rows.iter().find(|r| r.key() == key).ok_or_else(|| {
                HarnessError::BadInput(format!(
                    "{}: no row for trial {key}",
                    dir.join("trials.csv").display()
                ))
            })?;
            Some(old.differences(&row, "recorded", "replayed"))
        }
        None => None,
    };
    match episode {
        Some(ep) => crate::record::write(mcap, &key, &row, &ep, &provenance())
            .map_err(|e| HarnessError::Io(format!("{}: {e}", mcap.display())))?,
        None => {
            return Err(HarnessError::BadInput(format!(
                "trial {key}: the method produced no plan ({}); nothing to record",
                result.plan_error.unwrap_or_default()
            )));
        }
    }
    Ok(Replayed { row, differences })
}

fn synthesize(key: &TrialKey, demonstrator: &str) -> Result<tasks::demo::HumanDemo, HarnessError> {
    let (_, demos) = crate::run::synthetic_demos(std::slice::from_ref(&key.task), demonstrator)?;
    demos
        .into_values()
        .next()
        .ok_or_else(|| HarnessError::Io("no demonstration".into()))
}
