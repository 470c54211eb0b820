//! The `objr` binary: help works, bad input exits 2 with one line and no panic.

use std::process::Command;

fn objr(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_objr"))
        .args(args)
        .output()
        .expect("objr runs")
}

#[test]
fn help_lists_the_self_check() {
    let o = objr(&["--help"]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("self-check"));
}

/// `objr run --help` lists the registered tasks and methods and every switch each method
/// declares, with what it takes out (from the registries, not a hand-written list).
#[test]
fn run_help_lists_the_registries() {
    let o = objr(&["run", "--help"]);
    assert!(o.status.success());
    // Words only: clap may wrap the lines to the terminal's width.
    let words = |s: &str| s.split_whitespace().collect::<Vec<_>>().join(" ");
    let help = words(&String::from_utf8_lossy(&o.stdout));
    for t in tasks::registry::ids() {
        assert!(help.contains(t), "{t} missing from:\n{help}");
    }
    for m in baselines::all() {
        assert!(help.contains(m.id()), "{} missing from:\n{help}", m.id());
        for s in m.switches() {
            let line = words(&format!("{} ({}): {}", s.id, m.id(), s.what));
            assert!(help.contains(&line), "`{line}` missing from:\n{help}");
        }
    }
}

#[test]
fn unknown_command_exits_2_without_panic() {
    let o = objr(&["no-such-command"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn scene_with_an_unknown_task_exits_2_and_names_the_ids() {
    let o = objr(&["scene", "--task", "juggling", "--seed", "0"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("'juggling'") && err.contains("fruit_place"),
        "{err}"
    );
    let o = objr(&["scene", "--task", "fruit_place", "--seed", "minus-one"]);
    assert_eq!(o.status.code(), Some(2));
}

/// `objr scene --json` prints one JSON object with the contract's fields (fruit place, trial 0,
/// which the oracle solves; see the tasks tests).
#[test]
fn scene_json_has_the_contract_fields() {
    let o = objr(&["scene", "--task", "fruit_place", "--seed", "0", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(out.trim().lines().count(), 1);
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["task"], "fruit_place");
    assert_eq!(v["seed"], 0);
    assert_eq!(v["success"], true);
    assert!(v["failure"].is_null());
    let stages = v["stages"].as_array().unwrap();
    assert_eq!(stages[0]["name"], "mango in basket");
    assert_eq!(stages[0]["success"], true);
    assert!(v["sim_s"].as_f64().unwrap() > 5.0);
    assert!(v["wall_s"].as_f64().unwrap() > 0.0);
    assert_eq!(v["observed"], false);
    assert!(v["plan_error"].is_null());
}

/// `objr scene --observed`: noise-free it is the oracle's own run; a bad demonstrator, or
/// `--perception` without `--observed`, exits 2 naming the flag.
#[test]
fn scene_observed_reports_its_view_and_refuses_bad_input() {
    let json = |args: &[&str]| -> serde_json::Value {
        let o = objr(args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_str(String::from_utf8_lossy(&o.stdout).trim()).unwrap()
    };
    let base = ["scene", "--task", "fruit_place", "--seed", "0", "--json"];
    let truth = json(&base);
    let seen = json(&[&base[..], &["--observed", "--perception", "ideal"]].concat());
    assert_eq!(seen["observed"], true);
    assert_eq!(
        (&seen["success"], &seen["stages"], &seen["sim_s"]),
        (&truth["success"], &truth["stages"], &truth["sim_s"])
    );
    for (args, says) in [
        (
            &["--observed", "--demonstrator", "nobody"][..],
            "--demonstrator",
        ),
        (&["--perception", "ideal"][..], "--observed"),
    ] {
        let o = objr(&[&base[..], args].concat());
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}

#[test]
fn demo_writes_a_readable_file_and_rejects_bad_profiles() {
    let dir = std::env::temp_dir().join(format!("objr-cli-demo-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("pour.mcap");
    let o = objr(&[
        "demo",
        "--task",
        "pour_water",
        "--demonstrator",
        "3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let demo = tasks::demo_file::read(&out).unwrap();
    assert_eq!(demo.task, "pour_water");
    assert_eq!(demo.demonstrator.id, "3");
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "name = \"x\"\nhand_scale = 5.0\n").unwrap();
    let o = objr(&[
        "demo",
        "--task",
        "pour_water",
        "--demonstrator",
        bad.to_str().unwrap(),
        "--out",
        dir.join("x.mcap").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("bad.toml"), "{err}");
    assert!(!dir.join("x.mcap").exists(), "nothing written on bad input");
    // Passed: remove the scratch output (a failing test leaves it to inspect).
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_and_check_of_a_missing_run_directory_exit_2() {
    let missing = std::env::temp_dir().join("objr-cli-no-such-run");
    let missing = missing.to_str().expect("utf-8 temp dir");
    for args in [
        vec!["report", missing],
        vec!["check", "--reference", missing, "--run", missing],
    ] {
        let o = objr(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains("trials.csv"), "{err}");
    }
}

#[test]
fn trials_past_the_last_trial_index_exit_2() {
    let out = std::env::temp_dir().join("objr-cli-overflow");
    let max = u64::MAX.to_string();
    let o = objr(&[
        "run",
        "--task",
        "fruit_place",
        "--method",
        "direct",
        "--trials",
        &max,
        "--seed",
        &max,
        "--out",
        out.to_str().expect("utf-8 temp dir"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--seed") && err.contains("--trials"), "{err}");
    assert!(!out.join("trials.csv").exists());
}

#[test]
fn paper_with_an_unregistered_method_exits_2_and_names_the_registered_ones() {
    let out = std::env::temp_dir().join(format!("objr-cli-paper-{}", std::process::id()));
    let o = objr(&[
        "paper",
        "--methods",
        "okami,juggler",
        "--trials",
        "1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("'juggler'") && err.contains("direct") && err.contains("objretarget"),
        "{err}"
    );
    assert!(!out.join("trials.csv").exists());
}

#[test]
fn layer_switches_are_checked_recorded_and_replayed() {
    let out = std::env::temp_dir().join(format!("objr-cli-layer-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let dir = out.to_str().unwrap();
    // Noise-free fruit_place trial 0 of OKAMI plays differently with these two switches off
    // (checked below), so a replay that ignored the run's switches would not reproduce the row.
    let base = [
        "run",
        "--task",
        "fruit_place",
        "--method",
        "okami",
        "--perception",
        "ideal",
        "--trials",
        "1",
        "--threads",
        "1",
        "--out",
        dir,
    ];
    let o = objr(&[&base[..], &["--layer-off", "squeeze"]].concat());
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("'squeeze'") && err.contains("grasp-closure"),
        "{err}"
    );
    assert!(!out.join("trials.csv").exists());
    let o = objr(&[&base[..], &["--layer-off", "wait-for-hand,grasp-closure"]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let config = std::fs::read_to_string(out.join("config.toml")).unwrap();
    assert!(
        config.contains(r#"layer_off = ["grasp-closure", "wait-for-hand"]"#),
        "{config}"
    );
    // A replay under the run's configuration plays through the same layer: the row matches.
    let mcap = out.join("replayed.mcap");
    let o = objr(&[
        "replay",
        "fruit_place/okami/full/1/0",
        "--mcap",
        mcap.to_str().unwrap(),
        "--run",
        dir,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let whole = out.join("whole");
    let whole_dir = whole.to_str().unwrap();
    let mut args = base.to_vec();
    *args.last_mut().unwrap() = whole_dir;
    assert!(objr(&args).status.success());
    let rows = |d: &std::path::Path| std::fs::read_to_string(d.join("trials.csv")).unwrap();
    let sim_s = |csv: &str| -> String {
        let mut lines = csv.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let col = header.iter().position(|c| *c == "sim_s").unwrap();
        lines
            .next()
            .unwrap()
            .split(',')
            .nth(col)
            .unwrap()
            .to_string()
    };
    assert_ne!(
        sim_s(&rows(&out)),
        sim_s(&rows(&whole)),
        "the switches changed nothing in this trial"
    );
    let _ = std::fs::remove_dir_all(&out);
}

/// `objr sweep`: one run directory per scale, each with the scaled perception, and the
/// figure's files, whose points count the trials each scale ran.
#[test]
fn sweep_runs_every_scale_and_writes_fig6() {
    let out = std::env::temp_dir().join(format!("objr-sweep-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let args = [
        "sweep",
        "--task",
        "fruit_place",
        "--method",
        "direct",
        "--scales",
        "0,1",
        "--trials",
        "1",
        "--out",
        out.to_str().unwrap(),
    ];
    let o = objr(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in ["fig6.csv", "fig6.svg", "fig6.png", "report.md"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let config = |s: &str| {
        let text = std::fs::read_to_string(out.join(s).join("config.toml")).unwrap();
        text.parse::<toml::Table>().unwrap()["perception"].clone()
    };
    let ideal = tasks::perception::PerceptionConfig::ideal();
    let default = tasks::perception::PerceptionConfig::default();
    assert_eq!(config("scale-0"), toml::Value::try_from(&ideal).unwrap());
    assert_eq!(config("scale-1"), toml::Value::try_from(&default).unwrap());
    let csv = std::fs::read_to_string(out.join("fig6.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "method,task,scale,successes,trials,rate,wilson_lo,wilson_hi"
    );
    // Per scale: fruit_place's point and the pooled one, each over the one trial, for the
    // method and then for the ceiling (the oracle planning from observations).
    assert_eq!(lines.len(), 1 + 2 * 2 * 2, "{csv}");
    let expected = [
        ("direct", "fruit_place", "0"),
        ("direct", "all", "0"),
        ("direct", "fruit_place", "1"),
        ("direct", "all", "1"),
        ("oracle-observed", "fruit_place", "0"),
        ("oracle-observed", "all", "0"),
        ("oracle-observed", "fruit_place", "1"),
        ("oracle-observed", "all", "1"),
    ];
    for (line, key) in lines[1..].iter().zip(expected) {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!((cells[0], cells[1], cells[2]), key, "{line}");
        assert_eq!(cells[4], "1", "{line}");
    }
    for s in ["scale-0", "scale-1"] {
        let oracle = std::fs::read_to_string(out.join(s).join("oracle.csv")).unwrap();
        assert!(
            oracle.starts_with(
                "task,demonstrator,trial,success,failure,plan_error,sim_s\nfruit_place,1,0,"
            ),
            "{oracle}"
        );
    }
    // Rerunning with --resume runs nothing new (the rows keep their timing columns) and gives
    // the same points.
    let rows = |s: &str| {
        ["trials.csv", "oracle.csv"].map(|f| std::fs::read_to_string(out.join(s).join(f)).unwrap())
    };
    let before = [rows("scale-0"), rows("scale-1")];
    let o = objr(&[&args[..], &["--resume"]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!([rows("scale-0"), rows("scale-1")], before);
    assert_eq!(std::fs::read_to_string(out.join("fig6.csv")).unwrap(), csv);
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn sweep_with_bad_scales_or_an_ideal_perception_exits_2() {
    for (args, says) in [
        (vec!["--scales", "0,x"], "--scales"),
        (vec!["--scales", "1,1"], "twice"),
        (vec!["--perception", "ideal"], "ideal"),
        (vec!["--task", "juggling"], "juggling"),
    ] {
        let mut a = vec!["sweep", "--out", "/nonexistent/never-written"];
        a.extend(args);
        let o = objr(&a);
        assert_eq!(o.status.code(), Some(2), "{a:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.lines().count() == 1 && err.contains(says),
            "{a:?}: {err}"
        );
    }
}
