//! Measures what the health monitor's joint-speed criterion catches: runs trials of a method
//! with the joint-speed factor at several values (the other checks unchanged) and prints, per
//! trial, the first health issue and the outcome at each factor. If a trial flagged at 4× runs
//! to the end without any other issue once the factor is raised, the flagged event was a
//! physical knock, not a solver blow-up.
//!
//! `cargo run --release -p harness --example health_probe -- TASK|all METHOD FIRST N [factors…]`

use baselines::MethodInput;
use scenes::executor::{ExecOptions, HealthLimits, execute};
use tasks::fixture::TrialSetup;
use tasks::perception::PerceptionConfig;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let tasks_arg = a.get(1).cloned().unwrap_or_else(|| "all".into());
    let method = baselines::by_id(a.get(2).map_or("direct", String::as_str)).expect("method");
    let first: u64 = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(0);
    let n: u64 = a.get(4).and_then(|s| s.parse().ok()).unwrap_or(2);
    let factors: Vec<f64> = if a.len() > 5 {
        a[5..].iter().map(|s| s.parse().expect("factor")).collect()
    } else {
        vec![4.0, 10.0, 1e9]
    };
    let ids: Vec<&str> = if tasks_arg == "all" {
        tasks::registry::ids()
    } else {
        vec![tasks_arg.as_str()]
    };
    let d = tasks::demonstrator::Demonstrator::load("1").unwrap();
    let perception = PerceptionConfig::default();
    for id in ids {
        let task = tasks::registry::by_id(id).unwrap();
        let demo = tasks::demo::synthesize(task.as_ref(), &d, 0).unwrap();
        for trial in first..first + n {
            let setup = TrialSetup::with_demo(
                tasks::registry::by_id(id).unwrap(),
                demo.clone(),
                trial,
                &perception,
            )
            .unwrap();
            let Ok(out) = method.plan(&MethodInput::of(&setup)) else {
                println!("{id} {trial}: no plan");
                continue;
            };
            let mut line = format!("{id} {trial}:");
            for &f in &factors {
                let mut scene = setup.rebuild().unwrap();
                let log = execute(
                    &mut scene.world,
                    &out.plan,
                    &ExecOptions {
                        record_every: tasks::task::RECORD_EVERY,
                        settle_time: tasks::task::SETTLE_TIME,
                        health: HealthLimits {
                            joint_velocity_factor: f,
                            ..HealthLimits::default()
                        },
                        ..ExecOptions::default()
                    },
                )
                .unwrap();
                let outcome = task.evaluate(&scene, &log);
                let h = log
                    .health
                    .as_ref()
                    .map(|h| format!("{:?}@{:.2}s {}", h.kind, h.time, h.detail))
                    .unwrap_or_else(|| "healthy".into());
                line += &format!(
                    "\n   x{f:<6} {} {} | {h}",
                    outcome.success,
                    outcome.failure.map(|l| l.as_str()).unwrap_or("")
                );
            }
            println!("{line}");
        }
    }
}
