//! `objr merge DIR… --out DIR`: combines the run directories of shards into the directory an
//! unsharded run would have written. Refuses shards whose provenance (commit, dirty flag,
//! Cargo.lock, rustc, features) or configuration (apart from the shard) differ, keys that two
//! shards report differently, and an incomplete or overfull set of keys; a key run twice with
//! identical results (a Kubernetes pod replaced and re-run) is kept once. Writes
//! `trials.csv` in plan order, `config.toml` (shard 0/1), `provenance.json`, and for a paper
//! run the report.

use crate::paper::PaperConfig;
use crate::run::{
    HarnessError, Provenance, RunConfig, TrialRow, read_csv, write_atomic, write_csv,
};
use crate::trial::TrialKey;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// A run directory's configuration, either kind.
#[derive(Debug, Clone, PartialEq)]
pub enum AnyConfig {
    Run(RunConfig),
    Paper(PaperConfig),
}

impl AnyConfig {
    /// Reads `DIR/config.toml`.
    pub fn read(dir: &Path) -> Result<Self, HarnessError> {
        let path = dir.join("config.toml");
        let text = std::fs::read_to_string(&path)
            .map_err(|e| HarnessError::BadInput(format!("{}: {e}", path.display())))?;
        if let Ok(c) = toml::from_str::<RunConfig>(&text) {
            return Ok(AnyConfig::Run(c));
        }
        toml::from_str::<PaperConfig>(&text)
            .map(AnyConfig::Paper)
            .map_err(|e| {
                HarnessError::BadInput(format!(
                    "{}: neither an `objr run` nor an `objr paper` configuration: {e}",
                    path.display()
                ))
            })
    }

    fn shard(&self) -> (u64, u64) {
        match self {
            AnyConfig::Run(c) => c.shard,
            AnyConfig::Paper(c) => c.shard,
        }
    }

    fn unsharded(&self) -> Self {
        match self {
            AnyConfig::Run(c) => AnyConfig::Run(RunConfig {
                shard: (0, 1),
                ..c.clone()
            }),
            AnyConfig::Paper(c) => AnyConfig::Paper(PaperConfig {
                shard: (0, 1),
                ..c.clone()
            }),
        }
    }

    fn to_toml(&self) -> Result<String, HarnessError> {
        match self {
            AnyConfig::Run(c) => toml::to_string(c),
            AnyConfig::Paper(c) => toml::to_string(c),
        }
        .map_err(|e| HarnessError::Io(format!("config: {e}")))
    }

    /// The whole plan's keys (every shard). A run's demonstrator id is taken from its rows.
    fn plan(&self, rows: &[TrialRow]) -> Result<Vec<TrialKey>, HarnessError> {
        match self {
            AnyConfig::Paper(c) => Ok(crate::paper::plan(c)),
            AnyConfig::Run(c) => {
                let ids: BTreeSet<String> = rows
                    .iter()
                    .map(|r| r.key())
                    .map(|k| k.demonstrator)
                    .collect();
                if ids.len() > 1 {
                    return Err(HarnessError::BadInput(format!(
                        "the shards name several demonstrators ({}) for one run",
                        ids.into_iter().collect::<Vec<_>>().join(", ")
                    )));
                }
                let id = match (ids.into_iter().next(), &c.demo) {
                    (Some(id), _) => id,
                    (None, crate::run::DemoSource::Synthetic { demonstrator }) => {
                        tasks::demonstrator::Demonstrator::load(demonstrator)
                            .map_err(|e| HarnessError::BadInput(e.to_string()))?
                            .id
                    }
                    (None, crate::run::DemoSource::File { .. }) => return Ok(vec![]),
                };
                Ok(crate::run::plan(c, &id))
            }
        }
    }
}

fn read_provenance(dir: &Path) -> Result<Provenance, HarnessError> {
    let path = dir.join("provenance.json");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| HarnessError::BadInput(format!("{}: {e}", path.display())))?;
    serde_json::from_str(&text).map_err(|e| {
        HarnessError::BadInput(format!("{}: not a provenance record: {e}", path.display()))
    })
}

/// What a merge wrote.
#[derive(Debug, Clone)]
pub struct MergeSummary {
    pub rows: usize,
    pub duplicates: usize,
}

/// Merges `dirs` into `out`.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<MergeSummary, HarnessError> {
    if dirs.is_empty() {
        return Err(HarnessError::BadInput(
            "merge: no run directories given".into(),
        ));
    }
    let mut first: Option<(PathBuf, Provenance, AnyConfig)> = None;
    let mut rows: BTreeMap<TrialKey, (TrialRow, PathBuf)> = BTreeMap::new();
    let mut all_rows = vec![];
    let mut duplicates = 0;
    let mut shards = BTreeSet::new();
    for d in dirs {
        let prov = read_provenance(d)?;
        let config = AnyConfig::read(d)?;
        shards.insert(config.shard());
        match &first {
            None => first = Some((d.clone(), prov, config.clone())),
            Some((d0, p0, c0)) => {
                if &prov != p0 {
                    return Err(HarnessError::BadInput(format!(
                        "provenance of {} differs from {}: {:?} vs {:?}",
                        d.display(),
                        d0.display(),
                        prov,
                        p0
                    )));
                }
                if config.unsharded() != c0.unsharded() {
                    return Err(HarnessError::BadInput(format!(
                        "configuration of {} differs from {} (beyond the shard)",
                        d.display(),
                        d0.display()
                    )));
                }
            }
        }
        for r in read_csv(&d.join("trials.csv"))? {
            let key = r.key();
            match rows.get(&key) {
                Some((old, from)) => {
                    if old.deterministic_part() != r.deterministic_part() {
                        return Err(HarnessError::BadInput(format!(
                            "trial {key} differs between {} and {}",
                            from.display(),
                            d.display()
                        )));
                    }
                    duplicates += 1;
                }
                None => {
                    all_rows.push(r.clone());
                    rows.insert(key, (r, d.clone()));
                }
            }
        }
    }
    let (_, prov, config) = first.expect("at least one directory");
    let n = config.shard().1;
    let expected: BTreeSet<(u64, u64)> = (0..n).map(|i| (i, n)).collect();
    if shards != expected {
        return Err(HarnessError::BadInput(format!(
            "shards given: {}; expected all of 0/{n} … {}/{n}",
            shards
                .iter()
                .map(|(i, n)| format!("{i}/{n}"))
                .collect::<Vec<_>>()
                .join(", "),
            n - 1
        )));
    }
    let plan = config.plan(&all_rows)?;
    let planned: BTreeSet<&TrialKey> = plan.iter().collect();
    let missing: Vec<String> = plan
        .iter()
        .filter(|k| !rows.contains_key(*k))
        .map(|k| k.to_string())
        .collect();
    let extra: Vec<String> = rows
        .keys()
        .filter(|k| !planned.contains(k))
        .map(|k| k.to_string())
        .collect();
    if !missing.is_empty() || !extra.is_empty() {
        return Err(HarnessError::BadInput(format!(
            "incomplete merge: {} planned trials missing (first: {}), {} not in the plan (first: {})",
            missing.len(),
            missing.first().map_or("–", String::as_str),
            extra.len(),
            extra.first().map_or("–", String::as_str)
        )));
    }
    std::fs::create_dir_all(out)
        .map_err(|e| HarnessError::Io(format!("{}: {e}", out.display())))?;
    let ordered: Vec<TrialRow> = plan.iter().map(|k| rows[k].0.clone()).collect();
    write_csv(&out.join("trials.csv"), &ordered)?;
    let merged = config.unsharded();
    write_atomic(&out.join("config.toml"), merged.to_toml()?.as_bytes())?;
    let p = serde_json::to_string_pretty(&prov).map_err(|e| HarnessError::Io(e.to_string()))?;
    write_atomic(&out.join("provenance.json"), p.as_bytes())?;
    if let AnyConfig::Paper(c) = &merged {
        crate::report::report(
            out,
            out,
            &crate::report::ReportOptions {
                demonstrator: "1".into(),
                fig5_tasks: c.fig5_tasks.clone(),
            },
        )?;
    }
    Ok(MergeSummary {
        rows: ordered.len(),
        duplicates,
    })
}
