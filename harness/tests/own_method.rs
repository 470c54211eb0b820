//! A method of one's own, registered as `harness/examples/own_method.rs` registers it, runs
//! through `objr run` with its switch and shows in `objr report` under its label. One test:
//! the registry is installed once per process.

#[allow(dead_code)]
#[path = "../examples/own_method.rs"]
mod own_method;

use harness::run::read_csv;
use std::process::ExitCode;

fn objr(args: &[&str]) -> ExitCode {
    harness::cli::run_args(std::iter::once("objr").chain(args.iter().copied()))
}

#[test]
fn an_installed_method_runs_through_objr_run_and_report() {
    // An id taken twice, or one of a built-in method, is refused (and installs nothing).
    let e = baselines::registry::install(&[own_method::MINE, own_method::MINE]).unwrap_err();
    assert!(e.contains("'slow_direct' is registered twice"), "{e}");
    let e = baselines::registry::install(&[|| Box::new(baselines::direct::Direct)]).unwrap_err();
    assert!(e.contains("'direct' is registered twice"), "{e}");
    baselines::registry::install(&[own_method::MINE]).unwrap();
    // The registry is fixed once installed.
    let e = baselines::registry::install(&[own_method::MINE]).unwrap_err();
    assert!(e.contains("already fixed"), "{e}");
    assert!(baselines::ids().contains(&"slow_direct"));

    let dir = std::env::temp_dir().join(format!("objr-own-method-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let (full_dir, ablated_dir) = (dir.join("full"), dir.join("full-speed"));
    let run = |out: &std::path::Path, method: &str, extra: &[&str]| {
        let out = out.to_str().unwrap();
        let mut a = vec![
            "run",
            "--task",
            "fruit_place",
            "--method",
            method,
            "--trials",
            "1",
            "--threads",
            "2",
            "--out",
            out,
        ];
        a.extend_from_slice(extra);
        assert_eq!(objr(&a), ExitCode::SUCCESS, "objr {a:?}");
    };
    run(&full_dir, "slow_direct,direct", &[]);
    run(&ablated_dir, "slow_direct", &["--ablate", "full-speed"]);
    // An unknown switch of the method is bad input.
    assert_eq!(
        objr(&[
            "run",
            "--task",
            "fruit_place",
            "--method",
            "slow_direct",
            "--trials",
            "1",
            "--ablate",
            "no-such",
            "--out",
            ablated_dir.to_str().unwrap(),
        ]),
        ExitCode::from(2)
    );

    let mut rows = read_csv(&full_dir.join("trials.csv")).unwrap();
    rows.extend(read_csv(&ablated_dir.join("trials.csv")).unwrap());
    let row = |method: &str, variant: &str| {
        rows.iter()
            .find(|r| r.method == method && r.variant == variant)
            .unwrap_or_else(|| panic!("no {method}/{variant} row in {rows:?}"))
            .clone()
    };
    let (slow, full_speed, direct) = (
        row("slow_direct", "full"),
        row("slow_direct", "full-speed"),
        row("direct", "full"),
    );
    // At full speed the method is direct: the same trial, cell for cell, but for its key.
    assert_eq!(
        full_speed.deterministic_part()[3..],
        direct.deterministic_part()[3..]
    );
    // Slowed down, the same trial takes longer to play.
    assert!(
        slow.sim_s > direct.sim_s + 5.0,
        "slow {} s, direct {} s",
        slow.sim_s,
        direct.sim_s
    );

    // The report shows it in Table I under its label.
    assert_eq!(
        objr(&["report", full_dir.to_str().unwrap()]),
        ExitCode::SUCCESS
    );
    let table = std::fs::read_to_string(full_dir.join("table1.md")).unwrap();
    assert!(table.contains("Direct (half speed)"), "{table}");
    let _ = std::fs::remove_dir_all(&dir);
}
