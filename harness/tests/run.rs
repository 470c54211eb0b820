//! The trial runner: results do not depend on the thread count, a resumed run equals an
//! uninterrupted one, shards add up to the whole run and merge into it, `check` catches a
//! doctored reference, bad input is refused.

use harness::check::check;
use harness::merge::merge;
use harness::run::{DemoSource, RunConfig, RunOptions, TrialRow, read_csv, run, write_csv};
use std::path::PathBuf;
use tasks::perception::PerceptionConfig;

fn config(trials: u64) -> RunConfig {
    RunConfig {
        tasks: vec!["fruit_place".into()],
        methods: vec!["direct".into()],
        ablate: vec![],
        demo: DemoSource::Synthetic {
            demonstrator: "2".into(),
        },
        perception: PerceptionConfig::default(),
        first_trial: 0,
        trials,
        shard: (0, 1),
        layer_off: vec![],
    }
}

/// Test `test`'s scratch root: every directory it writes is under it, and a passing test
/// removes it at its end (a failing one leaves its output to inspect).
fn root(test: &str) -> PathBuf {
    std::env::temp_dir().join(format!("objr-run-{}-{test}", std::process::id()))
}

/// An empty (not yet created) output directory `name` under test `test`'s root.
fn dir(test: &str, name: &str) -> PathBuf {
    let d = root(test).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(root(test)).unwrap();
    d
}

fn opts(out: &std::path::Path, threads: usize, resume: bool) -> RunOptions {
    RunOptions {
        out: out.to_path_buf(),
        threads,
        resume,
        progress: harness::progress::Progress::Off,
        record: false,
    }
}

fn stable(rows: &[TrialRow]) -> Vec<Vec<String>> {
    rows.iter().map(|r| r.deterministic_part()).collect()
}

#[test]
fn thread_count_resume_and_shards_do_not_change_results() {
    const T: &str = "determinism";
    let c = config(3);
    let one = dir(T, "one");
    let two = dir(T, "two");
    let a = run(&c, &opts(&one, 1, false)).unwrap();
    let b = run(&c, &opts(&two, 2, false)).unwrap();
    assert_eq!(a.rows.len(), 3);
    assert_eq!(stable(&a.rows), stable(&b.rows), "1 vs 2 threads");
    assert_eq!(
        stable(&read_csv(&one.join("trials.csv")).unwrap()),
        stable(&a.rows)
    );
    for f in ["config.toml", "provenance.json"] {
        assert!(one.join(f).exists(), "{f}");
    }
    assert!(!one.join("trials.journal.jsonl").exists());

    // Interrupted after one trial (its journal line written, a second line cut short), then
    // resumed: the same rows as the uninterrupted run.
    let resumed = dir(T, "resumed");
    let first = run(&config(1), &opts(&resumed, 1, false)).unwrap();
    std::fs::remove_file(resumed.join("trials.csv")).unwrap();
    let line = serde_json::to_string(&first.rows[0]).unwrap();
    std::fs::write(
        resumed.join("trials.journal.jsonl"),
        format!("{line}\n{}", &line[..line.len() / 2]),
    )
    .unwrap();
    let r = run(&c, &opts(&resumed, 2, true)).unwrap();
    assert_eq!((r.ran, r.skipped), (2, 1));
    assert_eq!(stable(&r.rows), stable(&a.rows), "resumed");
    // Resuming with another perception model is refused, naming the file and the field.
    let mut ideal = c.clone();
    ideal.perception = PerceptionConfig::ideal();
    let e = run(&ideal, &opts(&resumed, 1, true))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("config.toml") && e.contains("ideal: false there, true now"),
        "{e}"
    );
    // … and so is resuming through another execution layer.
    let mut no_closure = c.clone();
    no_closure.layer_off = vec!["grasp-closure".into()];
    let e = run(&no_closure, &opts(&resumed, 1, true))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("config.toml") && e.contains("layer_off") && e.contains("grasp-closure"),
        "{e}"
    );
    // Resuming trials another build ran is refused, naming the file and the field.
    let prov_path = resumed.join("provenance.json");
    let text = std::fs::read_to_string(&prov_path).unwrap();
    let mut prov: serde_json::Value = serde_json::from_str(&text).unwrap();
    prov["sources_fnv1a"] = "0123456789abcdef".into();
    std::fs::write(&prov_path, prov.to_string()).unwrap();
    let e = run(&c, &opts(&resumed, 1, true)).unwrap_err().to_string();
    assert!(
        e.contains("provenance.json") && e.contains("sources_fnv1a"),
        "{e}"
    );

    // Two shards together are the whole run, each a deterministic slice; `merge` writes
    // the unsharded run's trials.csv and config.
    let mut rows = vec![];
    let shard_dirs: Vec<PathBuf> = (0..2).map(|i| dir(T, &format!("shard{i}"))).collect();
    for (i, d) in shard_dirs.iter().enumerate() {
        let mut ci = c.clone();
        ci.shard = (i as u64, 2);
        rows.extend(run(&ci, &opts(d, 1, false)).unwrap().rows);
    }
    rows.sort_by_key(|r| r.key());
    assert_eq!(stable(&rows), stable(&a.rows), "shards");
    let merged = dir(T, "merged");
    let m = merge(&shard_dirs, &merged).unwrap();
    assert_eq!((m.rows, m.duplicates), (3, 0));
    assert_eq!(
        stable(&read_csv(&merged.join("trials.csv")).unwrap()),
        stable(&a.rows),
        "merged"
    );
    assert_eq!(
        std::fs::read_to_string(merged.join("config.toml")).unwrap(),
        std::fs::read_to_string(one.join("config.toml")).unwrap()
    );
    // A shard run twice (a replaced pod) is fine; a missing shard, a shard that reports a
    // trial differently, or another build's shard is refused.
    let again = vec![
        shard_dirs[0].clone(),
        shard_dirs[1].clone(),
        shard_dirs[0].clone(),
    ];
    assert_eq!(merge(&again, &dir(T, "again")).unwrap().duplicates, 2);
    let e = merge(&shard_dirs[..1], &dir(T, "half"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("expected all of 0/2"), "{e}");
    let doctored = dir(T, "doctored");
    std::fs::create_dir_all(&doctored).unwrap();
    for f in ["config.toml", "provenance.json"] {
        std::fs::copy(shard_dirs[0].join(f), doctored.join(f)).unwrap();
    }
    let mut rs = read_csv(&shard_dirs[0].join("trials.csv")).unwrap();
    rs[0].success = !rs[0].success;
    write_csv(&doctored.join("trials.csv"), &rs).unwrap();
    let e = merge(
        &[
            shard_dirs[0].clone(),
            shard_dirs[1].clone(),
            doctored.clone(),
        ],
        &dir(T, "bad-merge"),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("differs between"), "{e}");
    let p = std::fs::read_to_string(doctored.join("provenance.json")).unwrap();
    std::fs::write(
        doctored.join("provenance.json"),
        p.replace("\"rustc\": \"", "\"rustc\": \"other "),
    )
    .unwrap();
    write_csv(
        &doctored.join("trials.csv"),
        &read_csv(&shard_dirs[0].join("trials.csv")).unwrap(),
    )
    .unwrap();
    let e = merge(
        &[doctored.clone(), shard_dirs[1].clone()],
        &dir(T, "bad-prov"),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("provenance"), "{e}");

    // `check`: the 2-thread run matches the 1-thread run exactly; a doctored reference (one
    // outcome flipped, one trial the run lacks) fails with both named.
    let ok = check(&one, &two).unwrap();
    assert!(ok.passed() && ok.compared == 3, "{ok:?}");
    let reference = dir(T, "reference");
    std::fs::create_dir_all(&reference).unwrap();
    let mut rs = read_csv(&one.join("trials.csv")).unwrap();
    rs[1].success = !rs[1].success;
    let mut extra = rs[2].clone();
    extra.trial = 99;
    rs.push(extra);
    write_csv(&reference.join("trials.csv"), &rs).unwrap();
    let bad = check(&reference, &two).unwrap();
    assert!(!bad.passed());
    assert_eq!(bad.mismatches.len(), 1, "{:?}", bad.mismatches);
    assert!(
        bad.mismatches[0].contains("success"),
        "{:?}",
        bad.mismatches
    );
    assert_eq!(bad.missing.len(), 1);
    assert!(bad.missing[0].ends_with("/99"), "{:?}", bad.missing);
    // Floors: direct's baseline recorded as 3/3 at alpha 0.01 needs 3/3 of 3 trials.
    std::fs::copy(one.join("trials.csv"), reference.join("trials.csv")).unwrap();
    let successes = a.rows.iter().filter(|r| r.success).count();
    std::fs::write(
        reference.join("floors.toml"),
        "alpha = 0.01\n[[floor]]\nmethod = \"direct\"\nvariant = \"full\"\nbaseline_successes = 3\nbaseline_trials = 3\n",
    )
    .unwrap();
    let f = check(&reference, &two).unwrap();
    assert_eq!(f.floors.len(), 1);
    assert_eq!(f.floors[0].required, Some(3));
    assert_eq!(f.passed(), successes == 3);
    let _ = std::fs::remove_dir_all(root(T));
}

#[test]
fn the_cli_refuses_bad_input_with_one_line() {
    let out = dir("cli", "out");
    let o = out.to_str().unwrap();
    for args in [
        vec!["--task", "juggling", "--method", "all"],
        vec!["--task", "fruit_place", "--method", "telepathy"],
        vec![
            "--task",
            "fruit_place",
            "--method",
            "all",
            "--ablate",
            "everything",
        ],
        vec![
            "--task",
            "fruit_place",
            "--method",
            "direct",
            "--ablate",
            "arm-init",
        ],
        vec![
            "--task",
            "fruit_place",
            "--method",
            "all",
            "--perception",
            "psychic",
        ],
        vec!["--task", "fruit_place", "--method", "all", "--shard", "3/2"],
        vec![
            "--task",
            "fruit_place",
            "--method",
            "all",
            "--demonstrator",
            "9",
        ],
    ] {
        let mut full = vec!["run"];
        full.extend(&args);
        full.extend(["--trials", "1", "--seed", "0", "--out", o]);
        let r = std::process::Command::new(env!("CARGO_BIN_EXE_objr"))
            .args(&full)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    let r = std::process::Command::new(env!("CARGO_BIN_EXE_objr"))
        .args([
            "run",
            "--task",
            "fruit_place",
            "--method",
            "all",
            "--trials",
            "-3",
            "--out",
            o,
        ])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    // A perception file: a bad field is refused naming the file and the field; a good one
    // is the run's perception, recorded in its config.toml.
    std::fs::create_dir_all(&out).unwrap();
    let noise = out.join("noise.toml");
    std::fs::write(&noise, "object_tau = -0.5\n").unwrap();
    let r = std::process::Command::new(env!("CARGO_BIN_EXE_objr"))
        .args(["run", "--task", "fruit_place", "--method", "direct"])
        .arg("--perception")
        .arg(&noise)
        .args(["--trials", "1", "--out", o])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("noise.toml") && err.contains("object_tau"),
        "{err}"
    );
    std::fs::write(&noise, "object_translation_sigma = 0.003\n").unwrap();
    let ran = out.join("sweep");
    let r = std::process::Command::new(env!("CARGO_BIN_EXE_objr"))
        .args(["run", "--task", "fruit_place", "--method", "direct"])
        .arg("--perception")
        .arg(&noise)
        .args(["--trials", "1", "--out"])
        .arg(&ran)
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let recorded = PerceptionConfig::load(ran.join("config.toml").to_str().unwrap()).unwrap();
    assert_eq!(
        recorded,
        PerceptionConfig {
            object_translation_sigma: 0.003,
            ..PerceptionConfig::default()
        }
    );
    let bad = out.join("bad.mcap");
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(&bad, "not an mcap").unwrap();
    let r = std::process::Command::new(env!("CARGO_BIN_EXE_objr"))
        .args(["run", "--task", "fruit_place", "--method", "all", "--demo"])
        .arg(&bad)
        .args(["--trials", "1", "--out", o])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert!(err.contains("bad.mcap"), "{err}");
    let _ = std::fs::remove_dir_all(root("cli"));
}
