//! Prints, for trials 0..N of every task, the grasps a method's plan declares (side and plan
//! time) and the contact events the perception model observed in the demonstration, without
//! playing anything. It shows how perception noise splits a grasp: noise-free, ObjRetarget's
//! plans declare one grasp per carried object.
//!
//! `[IDEAL=1] cargo run --release -p harness --example plan_grasps -- METHOD N`

use harness::trial::{TrialKey, plan_trial};
use std::sync::Arc;
use tasks::perception::PerceptionConfig;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    if a.len() != 3 {
        eprintln!("usage: plan_grasps METHOD N");
        std::process::exit(2);
    }
    let method = baselines::registry::by_id(&a[1]).expect("a registered method");
    let n: u64 = a[2].parse().expect("N: a number of trials");
    let robot = Arc::new(scenes::robot::RobotModel::project_default());
    let d = tasks::demonstrator::Demonstrator::load("1").expect("demonstrator 1");
    let perception = if std::env::var("IDEAL").is_ok() {
        PerceptionConfig::ideal()
    } else {
        PerceptionConfig::default()
    };
    for task in tasks::registry::all() {
        let demo = tasks::demo::synthesize(task.as_ref(), &d, 0).expect("demo");
        for trial in 0..n {
            let key = TrialKey {
                task: task.id().into(),
                method: method.id().into(),
                variant: "full".into(),
                demonstrator: d.id.clone(),
                trial,
            };
            let p = plan_trial(
                &key,
                task.as_ref(),
                method.as_ref(),
                &demo,
                &perception,
                &robot,
                &[],
            )
            .expect("trial");
            let events: Vec<String> = p
                .observed_demo
                .contacts()
                .iter()
                .map(|e| format!("{:?}:{}:{}-{}", e.hand, e.object, e.start, e.end))
                .collect();
            let grasps = match p.planned {
                Ok(o) => o
                    .plan
                    .grasps
                    .iter()
                    .map(|g| {
                        let dt = o.plan.control_dt;
                        format!(
                            "{:?} {:.1}-{:.1} s",
                            g.side,
                            g.start_tick as f64 * dt,
                            g.end_tick as f64 * dt
                        )
                    })
                    .collect::<Vec<_>>()
                    .join(", "),
                Err(e) => format!("no plan: {e}"),
            };
            println!(
                "{} {trial}: grasps [{grasps}]; {} contact events [{}]",
                task.id(),
                events.len(),
                events.join(" ")
            );
        }
    }
}
