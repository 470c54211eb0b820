//! `trials.csv`: its columns ([`COLUMNS`], and the older [`COLUMNS_V1`] it still reads), one
//! [`Row`] per trial as written, and reading and writing the file with errors that name the
//! row and column.

use crate::atomic::{io, write_atomic};
use crate::error::RunError;
use crate::trial::{TrialKey, TrialResult};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The column names of `trials.csv`.
pub const COLUMNS: [&str; 31] = [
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
    "ik_position_m",
    "ik_rotation_rad",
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
        let ik = r.ik.filter(|i| i.targets > 0);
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
            metric(ik.map(|i| i.position_m)),
            metric(ik.map(|i| i.rotation_rad)),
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

/// The `trials.csv` columns written before the IK residuals (29 columns: today's without
/// `ik_position_m` and `ik_rotation_rad`).
pub const COLUMNS_V2: [&str; 29] = [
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

/// An older layout of `trials.csv` that reports still read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OldLayout {
    /// [`COLUMNS_V1`]: tracking errors under the plain names, no human-yardstick columns.
    V1,
    /// [`COLUMNS_V2`]: no IK residual columns.
    V2,
}

impl OldLayout {
    fn columns(self) -> &'static [&'static str] {
        match self {
            Self::V1 => &COLUMNS_V1,
            Self::V2 => &COLUMNS_V2,
        }
    }

    /// A row of this layout in today's: each column taken from the old one of the same name
    /// (for [`Self::V1`], its tracking errors moved to the `track_*` names and the
    /// human-yardstick columns empty); columns the layout lacks are empty.
    fn upgrade(self, old: Vec<String>) -> Vec<String> {
        let cols = self.columns();
        COLUMNS
            .iter()
            .map(|c| {
                let from = match (self, *c) {
                    (Self::V1, "mpjpe_m" | "quat_rad" | "frechet_m" | "elbow_plane_rad") => None,
                    (Self::V1, "track_mpjpe_m") => Some("mpjpe_m"),
                    (Self::V1, "track_quat_rad") => Some("quat_rad"),
                    (Self::V1, "track_frechet_m") => Some("frechet_m"),
                    (_, other) => Some(other),
                };
                from.and_then(|f| cols.iter().position(|v| *v == f))
                    .map(|i| old[i].clone())
                    .unwrap_or_default()
            })
            .collect()
    }
}

/// Reads the rows of an existing `trials.csv` (for `--resume`, `merge` and `check`): only
/// today's layout, since a resumed or merged run must not mix rows measured two ways.
pub fn read_csv(path: &Path) -> Result<Vec<Row>, RunError> {
    read_csv_with(path, false).map(|r| r.0)
}

/// Reads a `trials.csv` for a report: today's layout, or an older one ([`OldLayout`])
/// converted to today's (the second value names it then).
pub fn read_csv_any(path: &Path) -> Result<(Vec<Row>, Option<OldLayout>), RunError> {
    read_csv_with(path, true)
}

fn read_csv_with(path: &Path, allow_old: bool) -> Result<(Vec<Row>, Option<OldLayout>), RunError> {
    let mut r = csv::Reader::from_path(path).map_err(|e| io(path, e))?;
    let header: Vec<String> = r
        .headers()
        .map_err(|e| io(path, e))?
        .iter()
        .map(String::from)
        .collect();
    let old = [OldLayout::V1, OldLayout::V2]
        .into_iter()
        .find(|l| header == l.columns());
    if let Some(l) = old
        && !allow_old
    {
        let what = match l {
            OldLayout::V1 => {
                "before the human-yardstick arm metrics (25 columns, no elbow_plane_rad or \
                 track_* columns)"
            }
            OldLayout::V2 => {
                "before the IK residuals (29 columns, no ik_position_m or ik_rotation_rad)"
            }
        };
        return Err(RunError::BadInput(format!(
            "{}: written by an objr {what}: run it again into a new directory (objr report \
             still reads it)",
            path.display()
        )));
    }
    if header != COLUMNS && old.is_none() {
        return Err(RunError::BadInput(format!(
            "{}: header {:?}, expected {:?}",
            path.display(),
            header,
            COLUMNS
        )));
    }
    let width = old.map_or(COLUMNS.len(), |l| l.columns().len());
    let mut rows = vec![];
    for (i, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| io(path, e))?;
        let cells: Vec<String> = rec.iter().map(String::from).collect();
        let ok_width = cells.len() == width;
        let row = Row(match old {
            Some(l) if ok_width => l.upgrade(cells),
            _ => cells,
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
    Ok((rows, old))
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A 29-column `trials.csv` (before the IK residuals): a report reads it with the IK cells
    /// empty and every other cell where it was; a resume or merge refuses it, saying why.
    #[test]
    fn a_file_without_the_ik_residuals_is_read_for_reports_only() {
        let dir = std::env::temp_dir().join(format!("objr-v2-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("trials.csv");
        let cell = |c: &str| match c {
            "trial" => "3".to_string(),
            "ik_position_m" | "ik_rotation_rad" => unreachable!(),
            other => format!("{other}-value"),
        };
        let row: Vec<String> = COLUMNS_V2.iter().map(|c| cell(c)).collect();
        std::fs::write(
            &path,
            format!("{}\n{}\n", COLUMNS_V2.join(","), row.join(",")),
        )
        .unwrap();
        let (rows, old) = read_csv_any(&path).unwrap();
        assert_eq!(old, Some(OldLayout::V2));
        for (c, v) in COLUMNS.iter().zip(&rows[0].0) {
            if c.starts_with("ik_") {
                assert_eq!(v, "", "{c}");
            } else {
                assert_eq!(*v, cell(c), "{c}");
            }
        }
        let e = read_csv(&path).unwrap_err().to_string();
        assert!(e.contains("before the IK residuals"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
