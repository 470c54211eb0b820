//! `provenance.json`: which code, lock file and toolchain a run came from, and whether the
//! checkout it ran in holds exactly the sources the binary was built from.

use serde::{Deserialize, Serialize};

/// Provenance of a run (`provenance.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    pub crate_version: String,
    pub git_commit: String,
    pub git_dirty: Option<bool>,
    /// FNV-1a of the Cargo.lock this binary was built with.
    pub cargo_lock_fnv1a: String,
    pub rustc: String,
    pub features: Vec<String>,
    /// Fingerprint of the sources the binary was built from ([`crate::source_hash`]).
    #[serde(default)]
    pub sources_fnv1a: String,
    /// Whether the checkout the run started in has exactly those sources (`None`: no
    /// checkout where the binary was built). `false`: `git_commit` and `git_dirty` describe
    /// the tree, not the code that ran (a stale or experimental build).
    #[serde(default)]
    pub binary_matches_tree: Option<bool>,
}

pub fn provenance() -> Provenance {
    let dir = env!("CARGO_MANIFEST_DIR");
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .arg("-C")
            .arg(dir)
            .args(args)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    let lock = include_str!("../../Cargo.lock");
    let h = tasks::layout::fnv1a(lock.as_bytes());
    Provenance {
        crate_version: env!("CARGO_PKG_VERSION").into(),
        git_commit: git(&["rev-parse", "HEAD"]).unwrap_or_else(|| "unknown".into()),
        // Tracked files only: a run directory inside the checkout (results/paper) is untracked
        // output, not a modified source.
        git_dirty: git(&["status", "--porcelain", "--untracked-files=no"]).map(|s| !s.is_empty()),
        cargo_lock_fnv1a: format!("{h:016x}"),
        rustc: env!("OBJR_RUSTC").into(),
        features: vec!["scenes/enhanced-determinism".into()],
        sources_fnv1a: env!("OBJR_SOURCES_FNV1A").into(),
        binary_matches_tree: std::path::Path::new(dir)
            .parent()
            .and_then(|root| crate::source_hash::sources_fnv1a(root).ok())
            .map(|tree| tree == env!("OBJR_SOURCES_FNV1A")),
    }
}
