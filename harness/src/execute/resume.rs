//! `--resume`: which trials of a run directory are already done, after checking that they
//! were run by a build of the same sources, with the same perception model and through the
//! same execution layer (the trial keys name none of these).

use crate::atomic::io;
use crate::error::HarnessError;
use crate::provenance::Provenance;
use crate::trial::TrialKey;
use crate::trials_csv::{TrialRow, read_csv};
use std::collections::BTreeMap;
use std::path::Path;
use tasks::perception::PerceptionConfig;

/// The rows already in `dir` (its `trials.csv`, then its journal), by key. Refuses a
/// directory whose `provenance.json` names other sources than `provenance`, or whose
/// `config.toml` has another `[perception]` table or `layer_off` than this run's.
pub fn done_rows(
    dir: &Path,
    provenance: &Provenance,
    perception: &PerceptionConfig,
    layer: &scenes::layer::Layer,
) -> Result<BTreeMap<TrialKey, TrialRow>, HarnessError> {
    let csv_path = dir.join("trials.csv");
    let journal_path = super::journal::path(dir);
    check_sources(dir, provenance)?;
    let config_path = dir.join("config.toml");
    if (csv_path.exists() || journal_path.exists())
        && let Ok(text) = std::fs::read_to_string(&config_path)
    {
        check_config(&config_path.display().to_string(), &text, perception, layer)?;
    }
    let mut done = BTreeMap::new();
    if csv_path.exists() {
        for r in read_csv(&csv_path)? {
            done.insert(r.key(), r);
        }
    }
    if journal_path.exists() {
        let text = std::fs::read_to_string(&journal_path).map_err(|e| io(&journal_path, e))?;
        // A line cut short by the interruption is ignored (that trial runs again).
        for line in text.lines() {
            if let Ok(r) = serde_json::from_str::<TrialRow>(line) {
                done.insert(r.key(), r);
            }
        }
    }
    Ok(done)
}

/// The trials already there must come from a build of the same sources: a resumed directory
/// is one run, and its provenance is rewritten.
fn check_sources(dir: &Path, provenance: &Provenance) -> Result<(), HarnessError> {
    let prov_path = dir.join("provenance.json");
    let Ok(text) = std::fs::read_to_string(&prov_path) else {
        return Ok(());
    };
    let before: Provenance = serde_json::from_str(&text).map_err(|e| {
        HarnessError::BadInput(format!(
            "{}: not a provenance record: {e}",
            prov_path.display()
        ))
    })?;
    if !before.sources_fnv1a.is_empty() && before.sources_fnv1a != provenance.sources_fnv1a {
        return Err(HarnessError::BadInput(format!(
            "{}: field sources_fnv1a is {}, but this binary was built from sources {}: \
             its trials were run by another build; resume with that build or run into \
             a fresh directory",
            prov_path.display(),
            before.sources_fnv1a,
            provenance.sources_fnv1a
        )));
    }
    Ok(())
}

/// The same perception model and the same execution layer as the run being resumed.
fn check_config(
    origin: &str,
    text: &str,
    perception: &PerceptionConfig,
    layer: &scenes::layer::Layer,
) -> Result<(), HarnessError> {
    let before =
        PerceptionConfig::parse(text, origin).map_err(|e| HarnessError::BadInput(e.to_string()))?;
    if before != *perception {
        return Err(HarnessError::BadInput(format!(
            "{origin}: its [perception] table differs from this run's --perception \
             ({}); resume with the same perception or run into a fresh directory",
            perception_difference(&before, perception)
        )));
    }
    let table: toml::Table =
        toml::from_str(text).map_err(|e| HarnessError::BadInput(format!("{origin}: {e}")))?;
    let before_off: Vec<String> = match table.get("layer_off") {
        None => vec![],
        Some(v) => v.clone().try_into().map_err(|_| {
            HarnessError::BadInput(format!(
                "{origin}: field layer_off: expected a list of switch names"
            ))
        })?,
    };
    let before_layer = scenes::layer::Layer::with_off(&before_off)
        .map_err(|e| HarnessError::BadInput(format!("{origin}: field layer_off: {e}")))?;
    if before_layer != *layer {
        return Err(HarnessError::BadInput(format!(
            "{origin}: field layer_off is {:?}, this run's is {:?}; resume with the same \
             --layer-off or run into a fresh directory",
            before_layer.off(),
            layer.off()
        )));
    }
    Ok(())
}

/// The first field in which two perception configurations differ, as
/// `field: <a's value> there, <b's value> now`.
fn perception_difference(a: &PerceptionConfig, b: &PerceptionConfig) -> String {
    let flat = |c: &PerceptionConfig| -> Vec<(String, String)> {
        let mut out = vec![];
        let table = toml::Table::try_from(c).expect("a perception config serializes");
        for (k, v) in table {
            match v {
                toml::Value::Table(t) => out.extend(
                    t.into_iter()
                        .map(|(k2, v2)| (format!("{k}.{k2}"), v2.to_string())),
                ),
                v => out.push((k, v.to_string())),
            }
        }
        out
    };
    flat(a)
        .into_iter()
        .zip(flat(b))
        .find(|(x, y)| x != y)
        .map_or_else(String::new, |((k, x), (_, y))| {
            format!("{k}: {x} there, {y} now")
        })
}
