//! The rows a report is built from: the paper's task, method and metric lists, one
//! [`TrialRow`] per trials.csv line, the report's options, and the counts and means the tables
//! take from a set of rows.

use crate::error::RunError;
use crate::trial::TrialKey;
use crate::trials_csv::{COLUMNS, OldLayout, read_csv_any};
use std::collections::BTreeSet;
use std::path::Path;

/// The paper's task order (Table I).
pub const PAPER_TASKS: [&str; 6] = [
    "soft_place",
    "pour_water",
    "fruit_place",
    "drawer_close",
    "sequential_place",
    "bimanual_place",
];

/// Fig. 5's default tasks (the paper shows three without naming them).
pub const FIG5_TASKS: [&str; 3] = ["fruit_place", "pour_water", "drawer_close"];

/// The paper's Table I methods, in its column order.
pub const PAPER_METHODS: [&str; 3] = ["okami", "orion", "objretarget"];

/// The `trials.csv` metric columns the report reads, in [`TrialRow::metrics`] order.
pub const METRIC_COLUMNS: [&str; 9] = [
    "slip_m",
    "geom_consistency",
    "mpjpe_m",
    "quat_rad",
    "frechet_m",
    "elbow_plane_rad",
    "track_mpjpe_m",
    "track_quat_rad",
    "track_frechet_m",
];

/// One trial as the report reads it.
#[derive(Debug, Clone, PartialEq)]
pub struct TrialRow {
    pub key: TrialKey,
    pub success: bool,
    pub failure: String,
    /// The metric columns, in [`METRIC_COLUMNS`] order.
    pub metrics: [Option<f64>; METRIC_COLUMNS.len()],
}

fn col(name: &str) -> usize {
    COLUMNS
        .iter()
        .position(|c| *c == name)
        .expect("a trials.csv column")
}

/// Reads `DIR/trials.csv` into report rows; bad cells are errors naming the row and column.
pub fn load(dir: &Path) -> Result<Vec<TrialRow>, RunError> {
    load_any(dir).map(|l| l.0)
}

/// [`load`], also accepting the older layouts of `trials.csv` ([`OldLayout`]); the second
/// value says the file had the 25-column one ([`crate::run::COLUMNS_V1`]: its human-yardstick
/// cells are empty).
pub fn load_any(dir: &Path) -> Result<(Vec<TrialRow>, bool), RunError> {
    let path = dir.join("trials.csv");
    let (rows, older) = read_csv_any(&path)?;
    let bad = |i: usize, c: &str, v: &str, want: &str| {
        RunError::BadInput(format!(
            "{}: row {}: column {c} = '{v}': expected {want}",
            path.display(),
            i + 1
        ))
    };
    rows.iter()
        .enumerate()
        .map(|(i, r)| {
            let s = &r.0[col("success")];
            let success = match s.as_str() {
                "true" => true,
                "false" => false,
                _ => return Err(bad(i, "success", s, "true or false")),
            };
            let mut metrics = [None; METRIC_COLUMNS.len()];
            for (m, c) in metrics.iter_mut().zip(METRIC_COLUMNS) {
                let v = &r.0[col(c)];
                if !v.is_empty() {
                    *m = Some(
                        v.parse::<f64>()
                            .ok()
                            .filter(|x| x.is_finite())
                            .ok_or_else(|| bad(i, c, v, "a finite number or empty"))?,
                    );
                }
            }
            Ok(TrialRow {
                key: r.key().expect("read_csv_any checked the key"),
                success,
                failure: r.0[col("failure")].clone(),
                metrics,
            })
        })
        .collect::<Result<Vec<_>, _>>()
        .map(|rows| (rows, older == Some(OldLayout::V1)))
}

/// Success count of a set of rows.
pub(crate) fn successes(rows: &[&TrialRow]) -> (u64, u64) {
    (
        rows.iter().filter(|r| r.success).count() as u64,
        rows.len() as u64,
    )
}

/// Mean of metric `m` over rows with a value, physics-invalid trials excluded.
pub(super) fn metric_mean(rows: &[&TrialRow], m: usize) -> Option<(f64, usize)> {
    let v: Vec<f64> = rows
        .iter()
        .filter(|r| r.failure != "physics_invalid")
        .filter_map(|r| r.metrics[m])
        .collect();
    (!v.is_empty()).then(|| (v.iter().sum::<f64>() / v.len() as f64, v.len()))
}

/// What the report is built from.
#[derive(Debug, Clone)]
pub struct ReportOptions {
    /// The demonstrator of Tables I–III.
    pub demonstrator: String,
    /// Fig. 5's tasks.
    pub fig5_tasks: Vec<String>,
}

impl Default for ReportOptions {
    fn default() -> Self {
        Self {
            demonstrator: "1".into(),
            fig5_tasks: FIG5_TASKS.iter().map(|s| s.to_string()).collect(),
        }
    }
}

pub(super) fn method_label(m: &str) -> String {
    match m {
        "okami" => "OKAMI".into(),
        "orion" => "ORION".into(),
        "objretarget" => "ObjRetarget".into(),
        other => other.into(),
    }
}

pub(super) fn tasks_present(rows: &[TrialRow]) -> Vec<String> {
    let present: BTreeSet<&str> = rows.iter().map(|r| r.key.task.as_str()).collect();
    let mut out: Vec<String> = PAPER_TASKS
        .iter()
        .filter(|t| present.contains(*t))
        .map(|t| t.to_string())
        .collect();
    out.extend(
        present
            .iter()
            .filter(|t| !PAPER_TASKS.contains(t))
            .map(|t| t.to_string()),
    );
    out
}
