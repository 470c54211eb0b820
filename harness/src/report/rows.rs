//! The rows a report is built from: the paper's task, method and metric lists, one
//! [`ReportRow`] (the report's view of a [`TrialRow`]) per trials.csv line, the report's options, and the counts and means the tables
//! take from a set of rows.

use crate::error::HarnessError;
use crate::trial::TrialKey;
use crate::trials_csv::{OldLayout, TrialRow, read_csv_any};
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

/// The `trials.csv` metric columns the report reads, in [`ReportRow::metrics`] order.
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
pub struct ReportRow {
    pub key: TrialKey,
    pub success: bool,
    pub failure: String,
    /// The metric columns, in [`METRIC_COLUMNS`] order.
    pub metrics: [Option<f64>; METRIC_COLUMNS.len()],
}

impl ReportRow {
    /// The report's view of a `trials.csv` row.
    pub fn of(r: &TrialRow) -> Self {
        Self {
            key: r.key(),
            success: r.success,
            failure: r.failure.clone(),
            metrics: [
                r.slip_m,
                r.geom_consistency,
                r.mpjpe_m,
                r.quat_rad,
                r.frechet_m,
                r.elbow_plane_rad,
                r.track_mpjpe_m,
                r.track_quat_rad,
                r.track_frechet_m,
            ],
        }
    }
}

/// Reads `DIR/trials.csv` into report rows; bad cells are errors naming the row and column.
pub fn load(dir: &Path) -> Result<Vec<ReportRow>, HarnessError> {
    load_any(dir).map(|l| l.0)
}

/// [`load`], also accepting the older layouts of `trials.csv` ([`OldLayout`]); the second
/// value says the file had the 25-column one ([`crate::run::COLUMNS_V1`]: its human-yardstick
/// cells are empty).
pub fn load_any(dir: &Path) -> Result<(Vec<ReportRow>, bool), HarnessError> {
    let (rows, older) = read_csv_any(&dir.join("trials.csv"))?;
    Ok((
        rows.iter().map(ReportRow::of).collect(),
        older == Some(OldLayout::V1),
    ))
}

/// Success count of a set of rows.
pub(crate) fn successes(rows: &[&ReportRow]) -> (u64, u64) {
    (
        rows.iter().filter(|r| r.success).count() as u64,
        rows.len() as u64,
    )
}

/// Mean of metric `m` over rows with a value, physics-invalid trials excluded.
pub(super) fn metric_mean(rows: &[&ReportRow], m: usize) -> Option<(f64, usize)> {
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

/// A method's name in the tables: the registry's label ([`baselines::Retargeter::label`]),
/// or the id of a method this build does not register.
pub(super) fn method_label(m: &str) -> String {
    baselines::registry::label(m)
}

pub(super) fn tasks_present(rows: &[ReportRow]) -> Vec<String> {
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
