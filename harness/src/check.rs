//! `objr check --reference DIR --run DIR`: the CI regression gate, in two tiers.
//!
//! - **Exact (tier A)**: every trial of the reference present in the run must match its row
//!   exactly (every column but the `*_wall_s` timings). The build is deterministic (Rapier's
//!   `enhanced-determinism`, seeds from trial identity, no thread-order effects), so any
//!   difference means behaviour changed: re-bless the reference (README, "CI regression") or
//!   find out why. Reference trials the run lacks are failures too.
//! - **Statistical floors (tier B)**, when the reference directory has `floors.toml`: for
//!   each listed (method, variant), the run's pooled successes must reach the one-sided exact
//!   binomial floor of the baseline rate recorded there: the largest k with
//!   P[X < k | n, p₀] ≤ α (X ~ Binomial(n, p₀), n = the run's trials of that cell, p₀ =
//!   baseline successes / baseline trials). Floors are chosen before the run (α and the
//!   baseline are in the file); a cell the run did not include is reported as not checked.
//!
//! `floors.toml`:
//! ```toml
//! alpha = 0.01
//! [[floor]]
//! method = "objretarget"
//! variant = "full"
//! baseline_successes = 91
//! baseline_trials = 120
//! ```

use crate::report::load;
use crate::run::{HarnessError, TrialRow, read_csv};
use crate::trial::TrialKey;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// One statistical floor.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Floor {
    pub method: String,
    pub variant: String,
    pub baseline_successes: u64,
    pub baseline_trials: u64,
}

/// `floors.toml`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Floors {
    /// False-alarm probability per floor when the true rate equals the baseline.
    pub alpha: f64,
    #[serde(default)]
    pub floor: Vec<Floor>,
}

/// ln C(n, k).
fn ln_choose(n: u64, k: u64) -> f64 {
    (1..=k)
        .map(|i| ((n - k + i) as f64).ln() - (i as f64).ln())
        .sum()
}

/// P[X ≤ k] for X ~ Binomial(n, p).
pub fn binomial_cdf(k: u64, n: u64, p: f64) -> f64 {
    if p <= 0.0 {
        return 1.0;
    }
    if p >= 1.0 {
        return if k >= n { 1.0 } else { 0.0 };
    }
    (0..=k.min(n))
        .map(|i| (ln_choose(n, i) + i as f64 * p.ln() + (n - i) as f64 * (1.0 - p).ln()).exp())
        .sum::<f64>()
        .min(1.0)
}

/// The one-sided floor: the largest k with P[X < k] = P[X ≤ k − 1] ≤ α.
pub fn floor_successes(n: u64, p: f64, alpha: f64) -> u64 {
    let mut k = 0;
    while k < n && binomial_cdf(k, n, p) <= alpha {
        k += 1;
    }
    k
}

/// A floor's verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct FloorResult {
    pub floor: Floor,
    pub successes: u64,
    pub trials: u64,
    /// Required successes (`None`: the run has no trial of this cell).
    pub required: Option<u64>,
}

impl FloorResult {
    pub fn passed(&self) -> bool {
        self.required.is_none_or(|r| self.successes >= r)
    }
}

/// What `check` found.
#[derive(Debug, Clone, Default)]
pub struct CheckReport {
    /// Reference trials compared exactly.
    pub compared: usize,
    /// Differences: trial key and what differs.
    pub mismatches: Vec<String>,
    /// Reference trials missing from the run.
    pub missing: Vec<String>,
    pub floors: Vec<FloorResult>,
}

impl CheckReport {
    pub fn passed(&self) -> bool {
        self.mismatches.is_empty()
            && self.missing.is_empty()
            && self.floors.iter().all(|f| f.passed())
    }
}

fn by_key(rows: Vec<TrialRow>) -> BTreeMap<TrialKey, TrialRow> {
    rows.into_iter().map(|r| (r.key(), r)).collect()
}

/// Compares `run` with `reference`.
pub fn check(reference: &Path, run: &Path) -> Result<CheckReport, HarnessError> {
    let reference_rows = by_key(read_csv(&reference.join("trials.csv"))?);
    let run_rows = by_key(read_csv(&run.join("trials.csv"))?);
    let mut report = CheckReport::default();
    for (key, want) in &reference_rows {
        let Some(got) = run_rows.get(key) else {
            report.missing.push(key.to_string());
            continue;
        };
        report.compared += 1;
        let diffs = want.differences(got, "reference", "run");
        if !diffs.is_empty() {
            report
                .mismatches
                .push(format!("{key}: {}", diffs.join("; ")));
        }
    }
    let floors_path = reference.join("floors.toml");
    if floors_path.exists() {
        let text = std::fs::read_to_string(&floors_path)
            .map_err(|e| HarnessError::BadInput(format!("{}: {e}", floors_path.display())))?;
        let floors: Floors = toml::from_str(&text)
            .map_err(|e| HarnessError::BadInput(format!("{}: {e}", floors_path.display())))?;
        if !(floors.alpha > 0.0 && floors.alpha < 1.0) {
            return Err(HarnessError::BadInput(format!(
                "{}: alpha = {}: expected 0 < alpha < 1",
                floors_path.display(),
                floors.alpha
            )));
        }
        let rows = load(run)?;
        for f in floors.floor {
            if f.baseline_trials == 0 || f.baseline_successes > f.baseline_trials {
                return Err(HarnessError::BadInput(format!(
                    "{}: floor {}/{}: baseline {}/{}: expected 0 ≤ successes ≤ trials, trials > 0",
                    floors_path.display(),
                    f.method,
                    f.variant,
                    f.baseline_successes,
                    f.baseline_trials
                )));
            }
            let cell: Vec<_> = rows
                .iter()
                .filter(|r| r.key.method == f.method && r.key.variant == f.variant)
                .collect();
            let n = cell.len() as u64;
            let k = cell.iter().filter(|r| r.success).count() as u64;
            let p0 = f.baseline_successes as f64 / f.baseline_trials as f64;
            report.floors.push(FloorResult {
                required: (n > 0).then(|| floor_successes(n, p0, floors.alpha)),
                successes: k,
                trials: n,
                floor: f,
            });
        }
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floors_match_the_computed_exact_binomial_table() {
        // The harness research report's n = 20 floors at ≤ 1 % false alarm.
        for (p, want) in [(0.95, 16), (0.90, 14), (0.80, 12), (0.70, 9), (0.50, 5)] {
            assert_eq!(floor_successes(20, p, 0.01), want, "p = {p}");
        }
        // ≤ 0.1 %.
        for (p, want) in [(0.95, 15), (0.90, 13), (0.80, 10), (0.70, 7), (0.50, 3)] {
            assert_eq!(floor_successes(20, p, 0.001), want, "p = {p}");
        }
        assert_eq!(floor_successes(20, 0.0, 0.01), 0);
    }

    #[test]
    fn binomial_cdf_on_hand_computed_cases() {
        assert!((binomial_cdf(0, 3, 0.5) - 0.125).abs() < 1e-12);
        assert!((binomial_cdf(1, 3, 0.5) - 0.5).abs() < 1e-12);
        assert!((binomial_cdf(3, 3, 0.5) - 1.0).abs() < 1e-12);
        assert_eq!(binomial_cdf(2, 3, 1.0), 0.0);
    }
}
