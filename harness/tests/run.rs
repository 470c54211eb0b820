//! The trial runner: results do not depend on the thread count, a resumed run equals an
//! uninterrupted one, shards add up to the whole run, bad input is refused.

use harness::run::{DemoSource, Row, RunConfig, RunOptions, read_csv, run};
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
    }
}

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("objr-run-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn opts(out: &std::path::Path, threads: usize, resume: bool) -> RunOptions {
    RunOptions {
        out: out.to_path_buf(),
        threads,
        resume,
        progress: false,
    }
}

fn stable(rows: &[Row]) -> Vec<Vec<String>> {
    rows.iter().map(|r| r.deterministic_part()).collect()
}

#[test]
fn thread_count_resume_and_shards_do_not_change_results() {
    let c = config(3);
    let one = dir("one");
    let two = dir("two");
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
    let resumed = dir("resumed");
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

    // Two shards together are the whole run, each a deterministic slice.
    let mut rows = vec![];
    for i in 0..2 {
        let mut ci = c.clone();
        ci.shard = (i, 2);
        rows.extend(
            run(&ci, &opts(&dir(&format!("shard{i}")), 1, false))
                .unwrap()
                .rows,
        );
    }
    rows.sort_by_key(|r| r.key());
    assert_eq!(stable(&rows), stable(&a.rows), "shards");
}

#[test]
fn the_cli_refuses_bad_input_with_one_line() {
    let out = dir("cli");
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
}
