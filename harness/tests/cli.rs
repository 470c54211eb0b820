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

#[test]
fn unknown_command_exits_2_without_panic() {
    let o = objr(&["no-such-command"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("panicked"), "{err}");
}
