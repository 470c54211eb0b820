//! Running a list of trial keys into a run directory: the input check, the resume check
//! ([`resume`]), the journal ([`journal`]) and the pool of workers, then `trials.csv` in key
//! order, `config.toml` and `provenance.json`.

pub mod journal;
pub mod resume;

use crate::atomic::{io, write_atomic};
use crate::error::HarnessError;
use crate::provenance::{Provenance, provenance};

use crate::trial::{Conditions, TrialKey, run_trial_episode};
use crate::trials_csv::{TrialRow, write_csv};
use journal::Journal;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;
use tasks::demo::HumanDemo;
use tasks::perception::PerceptionConfig;

/// Options of a run that do not change its results.
#[derive(Debug, Clone)]
pub struct RunOptions {
    pub out: PathBuf,
    pub threads: usize,
    pub resume: bool,
    /// How progress is shown on stderr (it never changes the results).
    pub progress: crate::progress::Progress,
    /// Write one MCAP recording per trial into `out/mcap/` ([`crate::record`]).
    pub record: bool,
}

/// What a run did.
#[derive(Debug, Clone)]
pub struct RunSummary {
    pub rows: Vec<TrialRow>,
    pub ran: usize,
    pub skipped: usize,
}

/// The demonstrations of a plan, by (task, demonstrator id).
pub type Demos = BTreeMap<(String, String), HumanDemo>;

/// Runs `keys` (skipping those already done with `--resume`), writing `trials.csv` (rows in
/// key order), `config.toml` (`config_text`) and `provenance.json` into `opts.out`. A resume
/// into a directory whose `provenance.json` names other sources than this binary's
/// (`sources_fnv1a`), or whose `config.toml` has another `[perception]` table than
/// `perception`, is refused.
pub fn execute(
    keys: &[TrialKey],
    demos: &Demos,
    perception: &PerceptionConfig,
    layer: &scenes::layer::Layer,
    config_text: &str,
    opts: &RunOptions,
) -> Result<RunSummary, HarnessError> {
    check_keys(keys, demos)?;
    std::fs::create_dir_all(&opts.out).map_err(|e| io(&opts.out, e))?;
    let prov_record = provenance();
    let mut done = if opts.resume {
        resume::done_rows(&opts.out, &prov_record, perception, layer)?
    } else {
        BTreeMap::new()
    };
    let todo: Vec<TrialKey> = keys
        .iter()
        .filter(|k| !done.contains_key(k))
        .cloned()
        .collect();
    write_atomic(&opts.out.join("config.toml"), config_text.as_bytes())?;
    if prov_record.binary_matches_tree == Some(false) {
        eprintln!(
            "warning: this binary was built from other sources than the checkout at {} \
             (provenance.json records binary_matches_tree = false): rebuild before a run \
             whose results are meant to be the commit's",
            prov_record.git_commit
        );
    }
    let prov = serde_json::to_string_pretty(&prov_record).map_err(|e| io(&opts.out, e))?;
    write_atomic(&opts.out.join("provenance.json"), prov.as_bytes())?;

    let journal = Journal::open(&opts.out, !opts.resume)?;
    let results = run_pool(
        &todo,
        demos,
        &Conditions {
            perception,
            layer: *layer,
        },
        &journal,
        &prov_record,
        opts,
    )?;
    let ran = todo.len();
    for (key, r) in todo.into_iter().zip(results) {
        done.insert(key, r?);
    }
    let rows: Vec<TrialRow> = keys.iter().filter_map(|k| done.get(k).cloned()).collect();
    write_csv(&opts.out.join("trials.csv"), &rows)?;
    journal.remove();
    Ok(RunSummary {
        skipped: keys.len() - ran,
        ran,
        rows,
    })
}

/// Every key names a registered task and method, a variant of switches the method declares,
/// and a demonstration the run has.
fn check_keys(keys: &[TrialKey], demos: &Demos) -> Result<(), HarnessError> {
    for k in keys {
        if tasks::registry::by_id(&k.task).is_none() {
            return Err(HarnessError::BadInput(format!("trial {k}: unknown task")));
        }
        match baselines::configured(&k.method, &k.switches()) {
            Ok(Some(_)) => {}
            Ok(None) => return Err(HarnessError::BadInput(format!("trial {k}: unknown method"))),
            Err(e) => return Err(HarnessError::BadInput(format!("trial {k}: variant: {e}"))),
        }
        if !demos.contains_key(&(k.task.clone(), k.demonstrator.clone())) {
            return Err(HarnessError::BadInput(format!(
                "trial {k}: no demonstration of {} by demonstrator {}",
                k.task, k.demonstrator
            )));
        }
    }
    Ok(())
}

/// Runs `todo` on `opts.threads` workers (each trial single-threaded, so the results do not
/// depend on the count), journalling and recording each trial as it finishes; the results
/// come back in `todo`'s order.
fn run_pool(
    todo: &[TrialKey],
    demos: &Demos,
    conditions: &Conditions,
    journal: &Journal,
    prov_record: &Provenance,
    opts: &RunOptions,
) -> Result<Vec<Result<TrialRow, HarnessError>>, HarnessError> {
    let robot = Arc::new(scenes::robot::RobotModel::project_default());
    let mcap_dir = opts.out.join("mcap");
    if opts.record {
        std::fs::create_dir_all(&mcap_dir).map_err(|e| io(&mcap_dir, e))?;
    }
    let progress = crate::progress::Reporter::new(opts.progress, todo.len());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.threads.max(1))
        .build()
        .map_err(|e| HarnessError::Io(format!("thread pool: {e}")))?;
    let results = pool.install(|| {
        use rayon::prelude::*;
        todo.par_iter()
            .map(|key| {
                let task = tasks::registry::by_id(&key.task).expect("checked ids");
                let method = baselines::configured(&key.method, &key.switches())
                    .expect("checked switches")
                    .expect("checked ids");
                let demo = demos
                    .get(&(key.task.clone(), key.demonstrator.clone()))
                    .expect("a demonstration for every key");
                let (r, episode) = run_trial_episode(
                    key,
                    task.as_ref(),
                    method.as_ref(),
                    demo,
                    &robot,
                    conditions,
                )
                .map_err(Box::new)?;
                let row = TrialRow::from_result(&r);
                if opts.record
                    && let Some(ep) = &episode
                {
                    let path = mcap_dir.join(crate::record::file_name(key));
                    crate::record::write(&path, key, &row, ep, prov_record)
                        .map_err(|e| io(&path, e))?;
                }
                journal.append(&row)?;
                progress.trial_done(r.outcome.success);
                Ok(row)
            })
            .collect()
    });
    progress.finish();
    Ok(results)
}
