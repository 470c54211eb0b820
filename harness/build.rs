//! Records the compiler version and the fingerprint of the sources (`src/source_hash.rs`) for
//! run provenance.

#[path = "src/source_hash.rs"]
#[allow(dead_code)]
mod source_hash;

fn main() {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let v = std::process::Command::new(rustc)
        .arg("--version")
        .output()
        .ok()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into());
    println!("cargo:rustc-env=OBJR_RUSTC={v}");
    let manifest = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let root = std::path::Path::new(&manifest)
        .parent()
        .expect("the harness crate is inside the workspace");
    let h = source_hash::sources_fnv1a(root).unwrap_or_else(|_| "unknown".into());
    println!("cargo:rustc-env=OBJR_SOURCES_FNV1A={h}");
    // A directory is scanned recursively: any edit in a crate reruns this script.
    for c in source_hash::CRATES {
        println!("cargo:rerun-if-changed={}", root.join(c).display());
    }
    println!(
        "cargo:rerun-if-changed={}",
        root.join("Cargo.toml").display()
    );
    println!(
        "cargo:rerun-if-changed={}",
        root.join("Cargo.lock").display()
    );
}
