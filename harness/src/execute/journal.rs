//! `trials.journal.jsonl`: each finished trial's row, appended and flushed at once, so an
//! interrupted run loses no finished trial (`--resume` reads it back); removed when the run
//! has written its `trials.csv`.

use crate::atomic::io;
use crate::error::HarnessError;
use crate::trials_csv::TrialRow;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The journal's path in a run directory.
pub fn path(dir: &Path) -> PathBuf {
    dir.join("trials.journal.jsonl")
}

/// An open journal, shared by the run's workers.
pub struct Journal {
    path: PathBuf,
    file: Mutex<std::fs::File>,
}

impl Journal {
    /// Opens the journal of `dir` for appending (`fresh`: a stale one is removed first).
    pub fn open(dir: &Path, fresh: bool) -> Result<Self, HarnessError> {
        let path = path(dir);
        if fresh && path.exists() {
            std::fs::remove_file(&path).map_err(|e| io(&path, e))?;
        }
        let file = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&path)
            .map_err(|e| io(&path, e))?;
        Ok(Self {
            path,
            file: Mutex::new(file),
        })
    }

    /// Appends one finished trial's row as a JSON line and flushes it.
    pub fn append(&self, row: &TrialRow) -> Result<(), HarnessError> {
        let line = serde_json::to_string(row).map_err(|e| io(&self.path, e))?;
        let mut f = self.file.lock().expect("journal lock");
        writeln!(f, "{line}")
            .and_then(|_| f.flush())
            .map_err(|e| io(&self.path, e))
    }

    /// Removes the journal once `trials.csv` holds every row.
    pub fn remove(self) {
        let _ = std::fs::remove_file(&self.path);
    }
}
