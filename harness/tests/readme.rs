//! The README's terminal example runs as shown: every `$ ` line of its `console` blocks is run
//! (`target/release/objr` is this build's `objr`, `/tmp/objr-ex` a scratch directory, and
//! `cargo build` is what built it), and what it prints must be the lines the README shows
//! under it. The one figure that may differ is a wall-clock time ("… s simulated in 6.7 s").
//!
//! The README's other commands are checked where they belong: "Add your own method" by
//! `own_method.rs` (the example's method through `objr run` and `objr report`), "Add your own
//! task" by `own_task.rs` (the example's task through `objr scene` and `objr run`), the reference
//! regeneration command by `tests/tests/reference.rs`, and `cargo test` by CI itself. The
//! paper run (an hour) is run by hand; `objr paper --trials 1` is what the reference's
//! regeneration and this test exercise of it.

use std::path::Path;
use std::process::Command;

/// The README's console blocks: (command, the lines it prints) in order.
fn console_commands(readme: &str) -> Vec<(String, Vec<String>)> {
    let mut out: Vec<(String, Vec<String>)> = vec![];
    let mut inside = false;
    for line in readme.lines() {
        if !inside {
            inside = line.trim() == "```console";
            continue;
        }
        if line.trim() == "```" {
            inside = false;
        } else if let Some(cmd) = line.strip_prefix("$ ") {
            out.push((cmd.to_string(), vec![]));
        } else if let Some((_, lines)) = out.last_mut() {
            lines.push(line.to_string());
        }
    }
    out
}

/// A printed line with its wall-clock time cut off.
fn without_wall_time(line: &str) -> String {
    match line.find(" simulated in ") {
        Some(i) => line[..i + " simulated in".len()].to_string(),
        None => line.to_string(),
    }
}

#[test]
fn the_readme_example_prints_what_the_readme_shows() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let commands = console_commands(&readme);
    assert!(
        commands.iter().any(|(c, _)| c.contains("objr run")),
        "no objr run in the README's console blocks: {commands:?}"
    );
    let scratch = std::env::temp_dir().join(format!("objr-readme-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&scratch);
    let objr = env!("CARGO_BIN_EXE_objr");
    for (cmd, expected) in &commands {
        if cmd.starts_with("cargo build") {
            continue;
        }
        let line = cmd
            .replace("target/release/objr", objr)
            .replace("/tmp/objr-ex", scratch.to_str().unwrap());
        let out = Command::new("sh")
            .arg("-c")
            .arg(&line)
            .current_dir(&root)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "`{cmd}` failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let printed: Vec<String> = String::from_utf8(out.stdout)
            .unwrap()
            .replace(scratch.to_str().unwrap(), "/tmp/objr-ex")
            .lines()
            .map(without_wall_time)
            .collect();
        let shown: Vec<String> = expected.iter().map(|l| without_wall_time(l)).collect();
        assert_eq!(printed, shown, "`{cmd}` prints other lines than the README");
    }
    let _ = std::fs::remove_dir_all(&scratch);
}

/// The replay the README shows ("Replay and recording") reproduces its row of the run it
/// names and writes the recording.
#[test]
fn the_readme_replay_reproduces_its_row() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    // The first inline `objr replay …` with a real key (the CLI table shows its synopsis).
    let cmd = readme
        .split('`')
        .find(|c| c.starts_with("objr replay ") && !c.starts_with("objr replay KEY"))
        .expect("a replay example");
    let mcap = std::env::temp_dir().join(format!("objr-readme-{}.mcap", std::process::id()));
    let args: Vec<String> = cmd
        .split_whitespace()
        .skip(1)
        .map(|a| {
            if a == "trial.mcap" {
                mcap.display().to_string()
            } else {
                a.to_string()
            }
        })
        .collect();
    let out = Command::new(env!("CARGO_BIN_EXE_objr"))
        .args(&args)
        .current_dir(&root)
        .output()
        .unwrap();
    let printed = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && printed.contains("reproduces its trials.csv row exactly"),
        "`{cmd}`: {printed}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(std::fs::metadata(&mcap).unwrap().len() > 0);
    let _ = std::fs::remove_file(&mcap);
}

#[test]
fn the_parser_reads_commands_and_their_lines() {
    let text = "x\n```console\n$ a b\none\ntwo\n$ c\n```\n$ not\n```sh\n$ no\n```\n";
    assert_eq!(
        console_commands(text),
        vec![
            (
                "a b".to_string(),
                vec!["one".to_string(), "two".to_string()]
            ),
            ("c".to_string(), vec![]),
        ]
    );
    assert_eq!(
        without_wall_time("  SUCCESS ; 22.1 s simulated in 6.7 s"),
        "  SUCCESS ; 22.1 s simulated in"
    );
}
