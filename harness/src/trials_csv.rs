//! `trials.csv`: its columns ([`COLUMNS`], and the older [`COLUMNS_V1`] it still reads), one
//! [`Row`] per trial as written, and reading and writing the file with errors that name the
//! row and column.

use crate::atomic::{io, write_atomic};
use crate::error::RunError;
use crate::trial::{TrialKey, TrialResult};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The column names of `trials.csv`.
pub const COLUMNS: [&str; 29] = [
    "task",
    "method",
    "variant",
    "demonstrator",
    "trial",
    "seed",
    "success",
    "success_once",
    "stage_1",
    "stage_2",
    "stage_3",
    "stage_4",
    "failure",
    "slip_m",
    "geom_consistency",
    "mpjpe_m",
    "quat_rad",
    "frechet_m",
    "elbow_plane_rad",
    "track_mpjpe_m",
    "track_quat_rad",
    "track_frechet_m",
    "sim_s",
    "stage_names",
    "plan_error",
    "health",
    "plan_wall_s",
    "sim_wall_s",
    "total_wall_s",
];

/// A metric cell: six significant digits in scientific notation (a stable, exact-enough text
/// form for comparing runs), empty when there was nothing to measure.
fn metric(v: Option<f64>) -> String {
    v.map(|x| format!("{x:.6e}")).unwrap_or_default()
}

/// One `trials.csv` row (strings as written).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row(pub Vec<String>);

impl Row {
    pub fn key(&self) -> Option<TrialKey> {
        Some(TrialKey {
            task: self.0.first()?.clone(),
            method: self.0.get(1)?.clone(),
            variant: self.0.get(2)?.clone(),
            demonstrator: self.0.get(3)?.clone(),
            trial: self.0.get(4)?.parse().ok()?,
        })
    }

    /// The row of a trial result.
    pub fn from_result(r: &TrialResult) -> Self {
        let stage = |i: usize| {
            r.outcome
                .stages
                .get(i)
                .map(|s| s.success.to_string())
                .unwrap_or_default()
        };
        let names: Vec<&str> = r.outcome.stages.iter().map(|s| s.name.as_str()).collect();
        Row(vec![
            r.key.task.clone(),
            r.key.method.clone(),
            r.key.variant.clone(),
            r.key.demonstrator.clone(),
            r.key.trial.to_string(),
            format!("{:#018x}", r.seed),
            r.outcome.success.to_string(),
            r.success_once.to_string(),
            stage(0),
            stage(1),
            stage(2),
            stage(3),
            r.outcome.failure.map(|f| f.as_str()).unwrap_or("").into(),
            metric(r.metrics.slip_m),
            metric(r.metrics.geom_consistency),
            metric(r.metrics.mpjpe_m),
            metric(r.metrics.quat_rad),
            metric(r.metrics.frechet_m),
            metric(r.metrics.elbow_plane_rad),
            metric(r.metrics.track_mpjpe_m),
            metric(r.metrics.track_quat_rad),
            metric(r.metrics.track_frechet_m),
            format!("{:.4}", r.sim_s),
            names.join(";"),
            r.plan_error.clone().unwrap_or_default(),
            match &r.health {
                Some(h) => format!("{:?} at {:.2} s: {}", h.kind, h.time, h.detail),
                None => "ok".into(),
            },
            format!("{:.3}", r.plan_wall_s),
            format!("{:.3}", r.sim_wall_s),
            format!("{:.3}", r.plan_wall_s + r.sim_wall_s),
        ])
    }

    /// The columns (timings aside) where `other` differs from this row, as
    /// "column: <self_name> 'a', <other_name> 'b'".
    pub fn differences(&self, other: &Row, self_name: &str, other_name: &str) -> Vec<String> {
        COLUMNS
            .iter()
            .zip(self.0.iter().zip(&other.0))
            .filter(|(c, (a, b))| !c.ends_with("_wall_s") && a != b)
            .map(|(c, (a, b))| format!("{c}: {self_name} '{a}', {other_name} '{b}'"))
            .collect()
    }

    /// The row without its timing (`*_wall_s`) columns: what must be identical across runs.
    pub fn deterministic_part(&self) -> Vec<String> {
        self.0
            .iter()
            .zip(COLUMNS)
            .filter(|(_, c)| !c.ends_with("_wall_s"))
            .map(|(v, _)| v.clone())
            .collect()
    }
}

/// The `trials.csv` columns written before the arm metrics got the human yardstick (issue 32):
/// 25 columns, whose `mpjpe_m`, `quat_rad` and `frechet_m` were the tracking errors that are
/// now `track_*`.
pub const COLUMNS_V1: [&str; 25] = [
    "task",
    "method",
    "variant",
    "demonstrator",
    "trial",
    "seed",
    "success",
    "success_once",
    "stage_1",
    "stage_2",
    "stage_3",
    "stage_4",
    "failure",
    "slip_m",
    "geom_consistency",
    "mpjpe_m",
    "quat_rad",
    "frechet_m",
    "sim_s",
    "stage_names",
    "plan_error",
    "health",
    "plan_wall_s",
    "sim_wall_s",
    "total_wall_s",
];

/// A [`COLUMNS_V1`] row in today's layout: its tracking errors under the `track_*` names,
/// the human-yardstick columns empty.
fn upgrade_v1(old: Vec<String>) -> Vec<String> {
    COLUMNS
        .iter()
        .map(|c| {
            let from = match *c {
                "mpjpe_m" | "quat_rad" | "frechet_m" | "elbow_plane_rad" => None,
                "track_mpjpe_m" => Some("mpjpe_m"),
                "track_quat_rad" => Some("quat_rad"),
                "track_frechet_m" => Some("frechet_m"),
                other => Some(other),
            };
            from.and_then(|f| COLUMNS_V1.iter().position(|v| *v == f))
                .map(|i| old[i].clone())
                .unwrap_or_default()
        })
        .collect()
}

/// Reads the rows of an existing `trials.csv` (for `--resume`, `merge` and `check`): only
/// today's layout, since a resumed or merged run must not mix rows measured two ways.
pub fn read_csv(path: &Path) -> Result<Vec<Row>, RunError> {
    read_csv_with(path, false).map(|r| r.0)
}

/// Reads a `trials.csv` for a report: today's layout, or the older [`COLUMNS_V1`] one
/// converted by moving its tracking errors to the `track_*` columns (the second value is
/// `true` then, and the human-yardstick columns are empty).
pub fn read_csv_any(path: &Path) -> Result<(Vec<Row>, bool), RunError> {
    read_csv_with(path, true)
}

fn read_csv_with(path: &Path, allow_v1: bool) -> Result<(Vec<Row>, bool), RunError> {
    let mut r = csv::Reader::from_path(path).map_err(|e| io(path, e))?;
    let header: Vec<String> = r
        .headers()
        .map_err(|e| io(path, e))?
        .iter()
        .map(String::from)
        .collect();
    let v1 = header == COLUMNS_V1;
    if v1 && !allow_v1 {
        return Err(RunError::BadInput(format!(
            "{}: written by an objr before the human-yardstick arm metrics (25 columns, no \
             elbow_plane_rad or track_* columns): run it again into a new directory (objr report \
             still reads it)",
            path.display()
        )));
    }
    if header != COLUMNS && !v1 {
        return Err(RunError::BadInput(format!(
            "{}: header {:?}, expected {:?}",
            path.display(),
            header,
            COLUMNS
        )));
    }
    let width = if v1 { COLUMNS_V1.len() } else { COLUMNS.len() };
    let mut rows = vec![];
    for (i, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| io(path, e))?;
        let cells: Vec<String> = rec.iter().map(String::from).collect();
        let ok_width = cells.len() == width;
        let row = Row(if v1 && ok_width {
            upgrade_v1(cells)
        } else {
            cells
        });
        if row.key().is_none() || !ok_width {
            return Err(RunError::BadInput(format!(
                "{}: row {}: not a trial row (expected {} columns with a numeric trial)",
                path.display(),
                i + 1,
                width
            )));
        }
        rows.push(row);
    }
    Ok((rows, v1))
}

/// Writes rows as `trials.csv` (atomically).
pub fn write_csv(path: &Path, rows: &[Row]) -> Result<(), RunError> {
    let mut w = csv::Writer::from_writer(vec![]);
    w.write_record(COLUMNS).map_err(|e| io(path, e))?;
    for r in rows {
        w.write_record(&r.0).map_err(|e| io(path, e))?;
    }
    let bytes = w.into_inner().map_err(|e| io(path, e))?;
    write_atomic(path, &bytes)
}
