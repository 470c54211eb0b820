//! A task of one's own, registered as `harness/examples/own_task.rs` registers it: the oracle
//! solves it through `objr scene --json`, and `objr run` plays a method on it. One test: the
//! registry is installed once per process.

#[allow(dead_code)]
#[path = "../examples/own_task.rs"]
mod own_task;

use harness::run::read_csv;
use std::process::ExitCode;

fn objr(args: &[&str]) -> ExitCode {
    harness::cli::run_args(std::iter::once("objr").chain(args.iter().copied()))
}

#[test]
fn an_installed_task_runs_through_objr_scene_and_run() {
    // A built-in id is refused.
    let e = tasks::registry::install(&[|| Box::new(tasks::fruit_place::FruitPlace)]).unwrap_err();
    assert!(e.contains("'fruit_place' is registered twice"), "{e}");
    harness::cli::Extensions {
        tasks: &[own_task::MINE],
        ..Default::default()
    }
    .install()
    .unwrap();
    assert!(tasks::registry::ids().contains(&"lemon_on_tray"));

    // The privileged oracle solves trial 0 (its success is checked physically).
    let report =
        harness::scene::run("lemon_on_tray", 0, harness::scene::OracleSees::Truth).unwrap();
    assert!(
        report.success,
        "the oracle does not solve lemon_on_tray trial 0: {:?} {:?}",
        report.failure, report.plan_error
    );
    assert_eq!(report.stages[0].name, "lemon on tray");

    // A method runs on it through objr run; its row has the task's stage.
    let dir = std::env::temp_dir().join(format!("objr-own-task-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = dir.to_str().unwrap();
    assert_eq!(
        objr(&[
            "run",
            "--task",
            "lemon_on_tray",
            "--method",
            "direct",
            "--trials",
            "1",
            "--out",
            out
        ]),
        ExitCode::SUCCESS
    );
    let rows = read_csv(&dir.join("trials.csv")).unwrap();
    assert_eq!(rows.len(), 1);
    assert_eq!(rows[0].task, "lemon_on_tray");
    assert_eq!(rows[0].stage_names, "lemon on tray");
    assert!(rows[0].sim_s > 0.0, "{:?}", rows[0]);
    let _ = std::fs::remove_dir_all(&dir);
}
