//! The CI regression suite (tier A of `objr check`, and tier B's statistical floors where a
//! reference has them): two committed runs, each run again here, must match trial for trial,
//! every column but the timings.
//!
//! - `results/reference/`: the built-in tasks × the built-in methods, trials 0 and 1,
//!   demonstrator 1, default perception.
//! - `results/reference-ideal/`: the same trials with noise-free perception, where trials
//!   succeed (grasps that hold, carries, placements), with `floors.toml`.
//!
//! A failure means behaviour changed: find out why, or, if the change is intended, regenerate
//! the reference with the commands in README "CI regression". A task or method a user registers
//! is not part of the suite, so it does not change the reference.
//!
//! `cargo run --release -- run --task sequential_place,soft_place,drawer_close,fruit_place,pour_water,bimanual_place --method direct,objretarget,okami,orion --trials 2 --seed 0 --out results/reference`
//! and the same with `--perception ideal --out results/reference-ideal`.

use harness::check::check;
use harness::run::{DemoSource, RunConfig, RunOptions, resolve_ids, run};
use std::path::Path;

/// The built-in tasks and methods the suite covers, in the registries' order.
const TASKS: &str =
    "sequential_place,soft_place,drawer_close,fruit_place,pour_water,bimanual_place";
const METHODS: &str = "direct,objretarget,okami,orion";

/// The suite: what the regeneration command above runs, at `perception`.
fn suite(perception: tasks::perception::PerceptionConfig) -> RunConfig {
    let tasks = resolve_ids(TASKS, &tasks::registry::ids(), "task").unwrap();
    let methods = resolve_ids(METHODS, &baselines::ids(), "method").unwrap();
    RunConfig {
        tasks,
        methods,
        ablate: vec![],
        demo: DemoSource::Synthetic {
            demonstrator: "1".into(),
        },
        perception,
        first_trial: 0,
        trials: 2,
        shard: (0, 1),
        layer_off: vec![],
    }
}

/// Runs the suite at `perception` and checks it against the committed `results/<dir>`.
fn reproduce(
    dir: &str,
    perception: tasks::perception::PerceptionConfig,
) -> harness::check::CheckReport {
    let reference = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("results")
        .join(dir);
    let out = std::env::temp_dir().join(format!("objr-{dir}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let summary = run(
        &suite(perception),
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
        "behaviour changed against results/{dir} ({} compared):\n{}\nmissing: {:?}\n\
         If intended, regenerate the reference (README, CI regression).",
        r.compared,
        r.mismatches.join("\n"),
        r.missing
    );
    // The suite covers the reference and nothing is left unchecked.
    assert_eq!(
        r.compared,
        summary.rows.len(),
        "results/{dir} lacks some suite trials"
    );
    // Passed: remove the scratch output (a failing test leaves it to inspect).
    let _ = std::fs::remove_dir_all(&out);
    r
}

/// Every floor the reference lists can fail (its required count is above 0) and is met.
fn assert_floors(dir: &str, r: &harness::check::CheckReport) {
    for f in &r.floors {
        assert!(
            f.required.is_some_and(|k| k > 0),
            "results/{dir}: a floor of 0 cannot fail: {f:?}"
        );
        assert!(
            f.passed(),
            "results/{dir}: below its statistical floor: {f:?}"
        );
    }
}

#[test]
fn the_reference_suite_reproduces_exactly() {
    // No floors today (every method completes 0-4 of 120 at this perception); any added later
    // are checked the same way as the noise-free suite's.
    let r = reproduce("reference", Default::default());
    assert_floors("reference", &r);
}

#[test]
fn the_noise_free_reference_suite_reproduces_exactly_and_holds_its_floors() {
    let r = reproduce(
        "reference-ideal",
        tasks::perception::PerceptionConfig::ideal(),
    );
    // The floors file is read and each floor is checked on this run's trials.
    assert!(
        !r.floors.is_empty(),
        "results/reference-ideal/floors.toml lists no floor"
    );
    assert_floors("reference-ideal", &r);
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
    for tail in [
        "--out results/reference",
        "--perception ideal --out results/reference-ideal",
    ] {
        let command = format!(
            "cargo run --release -- run --task {TASKS} --method {METHODS} --trials 2 --seed 0 {tail}"
        );
        assert!(
            words(&readme).contains(&command),
            "README's CI regression section does not give `{command}`"
        );
    }
}
