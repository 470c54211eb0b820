//! `objr`: the objretarget-sim command line.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "objr",
    version,
    about = "Simulation harness for the ObjRetarget paper: robot, tasks, methods, metrics"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Check the robot and its physics: FK agreement, grasp scenarios, a dropped box.
    SelfCheck {
        /// Print one JSON object instead of the table.
        #[arg(long)]
        json: bool,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::SelfCheck { json } => match harness::selfcheck::run() {
            Ok(report) => {
                if json {
                    match serde_json::to_string(&report) {
                        Ok(s) => println!("{s}"),
                        Err(e) => {
                            eprintln!("objr: cannot encode the report: {e}");
                            return ExitCode::from(1);
                        }
                    }
                } else {
                    println!("{}", report.robot);
                    for c in &report.checks {
                        println!(
                            "[{}] {}: {} (required: {})",
                            if c.passed { "PASS" } else { "FAIL" },
                            c.name,
                            c.measured,
                            c.requirement
                        );
                    }
                    println!(
                        "self-check {} in {:.1} s",
                        if report.passed() { "passed" } else { "FAILED" },
                        report.wall_s
                    );
                }
                if report.passed() {
                    ExitCode::SUCCESS
                } else {
                    ExitCode::from(1)
                }
            }
            Err(e) => {
                eprintln!("objr: self-check could not run: {e}");
                ExitCode::from(1)
            }
        },
    }
}
