//! The CI regression suite (tier A of `objr check`): the committed `results/reference/` run
//! (the built-in tasks × the built-in methods, trials 0 and 1, demonstrator 1, default
//! perception) is run again here and must match trial for trial, every column but the
//! timings. A failure means behaviour changed: find out why, or, if the change is intended,
//! regenerate the reference with the command in README "CI regression". A task or method a
//! user registers is not part of the suite, so it does not change the reference.
//!
//! `cargo run --release -- run --task sequential_place,soft_place,drawer_close,fruit_place,pour_water,bimanual_place --method direct,objretarget,okami,orion --trials 2 --seed 0 --out results/reference`

use harness::check::check;
use harness::run::{DemoSource, RunConfig, RunOptions, resolve_ids, run};
use std::path::Path;

/// The built-in tasks and methods the suite covers, in the registries' order.
const TASKS: &str =
    "sequential_place,soft_place,drawer_close,fruit_place,pour_water,bimanual_place";
const METHODS: &str = "direct,objretarget,okami,orion";

/// The suite: what the regeneration command above runs.
fn suite() -> RunConfig {
    let tasks = resolve_ids(TASKS, &tasks::registry::ids(), "task").unwrap();
    let methods = resolve_ids(METHODS, &baselines::ids(), "method").unwrap();
    RunConfig {
        tasks,
        methods,
        ablate: vec![],
        demo: DemoSource::Synthetic {
            demonstrator: "1".into(),
        },
        perception: Default::default(),
        first_trial: 0,
        trials: 2,
        shard: (0, 1),
        layer_off: vec![],
    }
}

#[test]
fn the_reference_suite_reproduces_exactly() {
    let reference = Path::new(env!("CARGO_MANIFEST_DIR")).join("../results/reference");
    let out = std::env::temp_dir().join(format!("objr-reference-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let summary = run(
        &suite(),
        &RunOptions {
            out: out.clone(),
            threads,
            resume: false,
            progress: harness::progress::Progress::Off,
            record: false,
        },
    )
    .unwrap();
    let r = check(&reference, &out).unwrap();
    assert!(
        r.mismatches.is_empty() && r.missing.is_empty(),
        "behaviour changed against results/reference ({} compared):\n{}\nmissing: {:?}\n\
         If intended, regenerate the reference (README, CI regression).",
        r.compared,
        r.mismatches.join("\n"),
        r.missing
    );
    // The suite covers the reference and nothing is left unchecked.
    assert_eq!(
        r.compared,
        summary.rows.len(),
        "the reference lacks some suite trials"
    );
    // Passed: remove the scratch output (a failing test leaves it to inspect).
    let _ = std::fs::remove_dir_all(&out);
}

/// The README's regeneration command ("CI regression") is the suite's: the same tasks, methods,
/// trials and output directory.
#[test]
fn the_readme_regenerates_the_suite() {
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../README.md"))
            .unwrap()
            .replace("\\\n", " ");
    let words = |s: &str| s.split_whitespace().collect::<Vec<_>>().join(" ");
    let command = format!(
        "cargo run --release -- run --task {TASKS} --method {METHODS} --trials 2 --seed 0 --out results/reference"
    );
    assert!(
        words(&readme).contains(&command),
        "README's CI regression section does not give `{command}`"
    );
}
