//! A fingerprint of the sources a binary is built from: FNV-1a over every file of the library
//! crates (`scenes`, `tasks`, `baselines`, `harness`, without their `tests/`, `examples/` and
//! `benches/`), of `vendor/` (the patched parry and rapier) and the workspace's `Cargo.toml` and
//! `Cargo.lock`, in sorted path order, each as
//! its relative path, its length and its bytes. The build script records it in the binary
//! (this file is also its `#[path]` module, so both use one function); `run::provenance`
//! compares it with the tree's at run time, so a binary built from other sources than the
//! checkout it runs in (a stale build, an experiment since reverted) is recorded as such
//! instead of passing for the commit.

use std::path::{Path, PathBuf};

/// The directories whose files go into the binary: our library crates and `vendor/`.
pub const CRATES: [&str; 5] = ["scenes", "tasks", "baselines", "harness", "vendor"];
/// Directories of a crate that are not compiled into the binary.
const SKIPPED: [&str; 4] = ["tests", "examples", "benches", "target"];

fn fnv1a(h: &mut u64, bytes: &[u8]) {
    for &b in bytes {
        *h ^= u64::from(b);
        *h = h.wrapping_mul(0x0100_0000_01b3);
    }
}

fn walk(dir: &Path, top: bool, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    for entry in std::fs::read_dir(dir)? {
        let entry = entry?;
        let path = entry.path();
        let name = entry.file_name();
        let name = name.to_string_lossy();
        if name.starts_with('.') {
            continue;
        }
        if entry.file_type()?.is_dir() {
            if !(top && SKIPPED.contains(&name.as_ref())) {
                walk(&path, false, out)?;
            }
        } else {
            out.push(path);
        }
    }
    Ok(())
}

/// The files fingerprinted under the workspace `root`, sorted.
pub fn source_files(root: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut files = vec![root.join("Cargo.toml"), root.join("Cargo.lock")];
    for c in CRATES {
        walk(&root.join(c), true, &mut files)?;
    }
    files.sort();
    Ok(files)
}

/// The fingerprint (16 hex digits) of the workspace at `root`; an error when a file cannot be
/// read (e.g. no checkout there).
pub fn sources_fnv1a(root: &Path) -> std::io::Result<String> {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for f in source_files(root)? {
        let rel = f.strip_prefix(root).unwrap_or(&f);
        let bytes = std::fs::read(&f)?;
        fnv1a(&mut h, rel.to_string_lossy().replace('\\', "/").as_bytes());
        fnv1a(&mut h, &(bytes.len() as u64).to_le_bytes());
        fnv1a(&mut h, &bytes);
    }
    Ok(format!("{h:016x}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tree(dir: &Path) {
        for c in CRATES {
            std::fs::create_dir_all(dir.join(c).join("src")).unwrap();
            std::fs::create_dir_all(dir.join(c).join("tests")).unwrap();
            std::fs::write(dir.join(c).join("src/lib.rs"), format!("// {c}\n")).unwrap();
            std::fs::write(dir.join(c).join("tests/t.rs"), "// test\n").unwrap();
        }
        std::fs::write(dir.join("Cargo.toml"), "[workspace]\n").unwrap();
        std::fs::write(dir.join("Cargo.lock"), "# lock\n").unwrap();
    }

    #[test]
    fn the_fingerprint_follows_compiled_files_only() {
        let dir = std::env::temp_dir().join(format!("objr-source-hash-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        tree(&dir);
        let a = sources_fnv1a(&dir).unwrap();
        assert_eq!(a, sources_fnv1a(&dir).unwrap(), "deterministic");
        // Tests are not in the binary: editing one keeps the fingerprint.
        std::fs::write(dir.join("baselines/tests/t.rs"), "// changed\n").unwrap();
        assert_eq!(a, sources_fnv1a(&dir).unwrap());
        // A source edit changes it, and undoing the edit restores it.
        std::fs::write(dir.join("baselines/src/lib.rs"), "// edited\n").unwrap();
        let b = sources_fnv1a(&dir).unwrap();
        assert_ne!(a, b);
        std::fs::write(dir.join("baselines/src/lib.rs"), "// baselines\n").unwrap();
        assert_eq!(a, sources_fnv1a(&dir).unwrap());
        // A new file (e.g. a module) changes it; so does the lock file.
        std::fs::write(dir.join("tasks/src/new.rs"), "").unwrap();
        assert_ne!(a, sources_fnv1a(&dir).unwrap());
        std::fs::remove_file(dir.join("tasks/src/new.rs")).unwrap();
        std::fs::write(dir.join("Cargo.lock"), "# other\n").unwrap();
        assert_ne!(a, sources_fnv1a(&dir).unwrap());
        // No checkout: an error, not a fingerprint.
        assert!(sources_fnv1a(&dir.join("missing")).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
