//! The sweep's ceiling line (issue 28): the privileged oracle planning from the same
//! observations the methods get (`tasks::perception::ObservedView`), on the same trials, at
//! each noise scale. It shows how much observation error the execution layer absorbs when
//! the plan itself is object-specific.
//!
//! Each scale's directory holds `oracle.csv` (one row per task and trial, in the sweep's
//! task order, written atomically). With `--resume` its rows are kept and only missing ones
//! run. An oracle that cannot plan a step from what it observed (a place target out of reach
//! of the observed grasp, or no reachable grasp heading) is a `plan_failed` trial, as a
//! method's plan failure is; any other oracle error (an invalid plan: a bug) stops the run.

use crate::atomic::{io, write_atomic};
use crate::error::HarnessError;
use crate::progress::{Progress, Reporter};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;
use tasks::oracle::OracleError;
use tasks::perception::PerceptionConfig;
use tasks::success::FailureLabel;
use tasks::task::TaskError;

/// The ceiling's name in `fig6.csv`, the figure and the report.
pub const CEILING: &str = "oracle-observed";
/// Its file in each scale's directory.
pub const FILE: &str = "oracle.csv";

/// One oracle trial (deterministic: no wall times).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CeilingRow {
    pub task: String,
    /// Whose trial's observations (the demonstrator id of the methods' trial keys).
    pub demonstrator: String,
    pub trial: u64,
    pub success: bool,
    /// The failure label, empty on success.
    pub failure: String,
    /// The oracle's planning error when it had none to play (`plan_failed`).
    pub plan_error: String,
    pub sim_s: f64,
}

/// What one scale's ceiling runs.
pub struct CeilingRun<'a> {
    pub tasks: &'a [String],
    pub first_trial: u64,
    pub trials: u64,
    /// The demonstrator id whose trials' observations are used (their noise seed).
    pub demonstrator: &'a str,
    pub perception: &'a PerceptionConfig,
}

/// One trial of the observed oracle.
fn trial(run: &CeilingRun, task: &str, trial: u64) -> Result<CeilingRow, HarnessError> {
    let t = tasks::registry::by_id(task)
        .ok_or_else(|| HarnessError::BadInput(format!("unknown task '{task}'")))?;
    let physics = scenes::config::PhysicsConfig::default();
    match tasks::perception::run_observed_oracle(
        t.as_ref(),
        trial,
        &physics,
        run.demonstrator,
        run.perception,
    ) {
        Ok(r) => Ok(CeilingRow {
            task: task.into(),
            demonstrator: run.demonstrator.into(),
            trial,
            success: r.outcome.success,
            failure: r.outcome.failure.map(|f| f.as_str()).unwrap_or("").into(),
            plan_error: String::new(),
            sim_s: r.sim_s,
        }),
        Err(
            e @ TaskError::Oracle {
                source: OracleError::NoHeading { .. } | OracleError::Reach(_),
                ..
            },
        ) => Ok(CeilingRow {
            task: task.into(),
            demonstrator: run.demonstrator.into(),
            trial,
            success: false,
            failure: FailureLabel::PlanFailed.as_str().into(),
            plan_error: e.to_string(),
            sim_s: 0.0,
        }),
        Err(e) => Err(HarnessError::Io(e.to_string())),
    }
}

/// Reads a scale's `oracle.csv` (none yet: no rows).
pub fn load(dir: &Path) -> Result<Vec<CeilingRow>, HarnessError> {
    let path = dir.join(FILE);
    if !path.exists() {
        return Ok(vec![]);
    }
    let mut reader = csv::Reader::from_path(&path).map_err(|e| io(&path, e))?;
    reader
        .deserialize()
        .enumerate()
        .map(|(i, r)| {
            r.map_err(|e| {
                HarnessError::BadInput(format!(
                    "{}: row {}: {e} (expected the columns task, demonstrator, trial, success, \
                     failure, plan_error, sim_s)",
                    path.display(),
                    i + 1
                ))
            })
        })
        .collect()
}

/// Runs the ceiling's trials of one scale into `dir/oracle.csv` on `threads` threads (the
/// rows do not depend on it), keeping the rows already there when `resume` (matched on task,
/// demonstrator and trial), and shows the trials to run as `progress` says. Returns the rows
/// of `run`'s trials.
pub fn run_scale(
    run: &CeilingRun,
    dir: &Path,
    threads: usize,
    resume: bool,
    progress: Progress,
) -> Result<Vec<CeilingRow>, HarnessError> {
    std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
    let mut done: BTreeMap<(String, String, u64), CeilingRow> = BTreeMap::new();
    if resume {
        for r in load(dir)? {
            done.insert((r.task.clone(), r.demonstrator.clone(), r.trial), r);
        }
    }
    let trials = run.first_trial..run.first_trial + run.trials;
    let keys: Vec<(String, String, u64)> = run
        .tasks
        .iter()
        .flat_map(|t| {
            trials
                .clone()
                .map(move |i| (t.clone(), run.demonstrator.to_string(), i))
        })
        .collect();
    let todo: Vec<&(String, String, u64)> = keys.iter().filter(|k| !done.contains_key(k)).collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.max(1))
        .build()
        .map_err(|e| HarnessError::Io(format!("thread pool: {e}")))?;
    let reporter = Reporter::new(progress, todo.len());
    let fresh: Vec<Result<CeilingRow, HarnessError>> = pool.install(|| {
        use rayon::prelude::*;
        todo.par_iter()
            .map(|(t, _, i)| {
                let r = trial(run, t, *i);
                reporter.trial_done(r.as_ref().is_ok_and(|r| r.success));
                r
            })
            .collect()
    });
    reporter.finish();
    for r in fresh {
        let r = r?;
        done.insert((r.task.clone(), r.demonstrator.clone(), r.trial), r);
    }
    // The file: this run's trials in the sweep's order, then any others kept from before.
    let mut rows: Vec<CeilingRow> = keys.iter().filter_map(|k| done.remove(k)).collect();
    let mine = rows.len();
    rows.extend(done.into_values());
    let mut w = csv::Writer::from_writer(vec![]);
    for r in &rows {
        w.serialize(r).map_err(|e| io(&dir.join(FILE), e))?;
    }
    let bytes = w.into_inner().map_err(|e| io(&dir.join(FILE), e))?;
    write_atomic(&dir.join(FILE), &bytes)?;
    rows.truncate(mine);
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scale_s_rows_are_written_read_back_and_kept_on_resume() {
        let dir = std::env::temp_dir().join(format!("objr-ceiling-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let tasks = vec!["drawer_close".to_string()];
        let ideal = PerceptionConfig::ideal();
        let run = CeilingRun {
            tasks: &tasks,
            first_trial: 0,
            trials: 1,
            demonstrator: "1",
            perception: &ideal,
        };
        let rows = run_scale(&run, &dir, 1, false, Progress::Off).unwrap();
        assert_eq!(rows.len(), 1);
        assert_eq!(
            (
                rows[0].task.as_str(),
                rows[0].demonstrator.as_str(),
                rows[0].trial
            ),
            ("drawer_close", "1", 0)
        );
        // Noise-free, the observed oracle is the oracle: the same outcome as `objr scene`.
        let truth = tasks::task::run_oracle(
            tasks::registry::by_id("drawer_close").unwrap().as_ref(),
            0,
            &scenes::config::PhysicsConfig::default(),
        )
        .unwrap();
        assert_eq!(rows[0].success, truth.outcome.success);
        assert_eq!(rows[0].sim_s, truth.sim_s);
        assert_eq!(load(&dir).unwrap(), rows);
        // Resumed: nothing reruns. A row edited on disk stays as it is.
        let mut edited = rows.clone();
        edited[0].sim_s = -1.0;
        let mut w = csv::Writer::from_path(dir.join(FILE)).unwrap();
        w.serialize(&edited[0]).unwrap();
        w.flush().unwrap();
        drop(w);
        assert_eq!(
            run_scale(&run, &dir, 1, true, Progress::Off).unwrap(),
            edited
        );
        // Another demonstrator's trial is not the kept row: it runs, and both rows stay.
        let other = CeilingRun {
            demonstrator: "2",
            ..run
        };
        let rows2 = run_scale(&other, &dir, 1, true, Progress::Off).unwrap();
        assert_eq!(rows2.len(), 1);
        assert_eq!(rows2[0].demonstrator, "2");
        assert_ne!(rows2[0].sim_s, -1.0);
        assert_eq!(load(&dir).unwrap().len(), 2);
        // A broken file is bad input naming the file.
        std::fs::write(dir.join(FILE), "task,trial\nx,notanumber\n").unwrap();
        let e = load(&dir).unwrap_err();
        assert!(e.is_bad_input() && e.to_string().contains(FILE), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
