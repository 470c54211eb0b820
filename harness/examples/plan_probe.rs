//! Plans trials without playing them and prints, per trial, whether the method planned, its
//! error or the phases that name a stop (OKAMI's IK stop), and the plan's duration: a quick
//! look at planning across tasks (no physics).
//!
//! `IDEAL=1 cargo run --release -p harness --example plan_probe -- METHOD[,METHOD] FIRST LAST`
//! (trials FIRST..=LAST of every task; IDEAL=1: noise-free perception).

use harness::trial::{TrialKey, plan_trial};
use std::sync::Arc;
use tasks::perception::PerceptionConfig;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (first, last): (u64, u64) = (a[2].parse().expect("FIRST"), a[3].parse().expect("LAST"));
    let robot = Arc::new(scenes::robot::RobotModel::project_default());
    let d = tasks::demonstrator::Demonstrator::load("1").expect("demonstrator");
    let perception = if std::env::var("IDEAL").is_ok() {
        PerceptionConfig::ideal()
    } else {
        PerceptionConfig::default()
    };
    for task in tasks::registry::all() {
        let demo = tasks::demo::synthesize(task.as_ref(), &d, 0).expect("demo");
        for m in a[1].split(',') {
            let method = baselines::registry::by_id(m).expect("method");
            let (mut planned, mut n) = (0, 0);
            for trial in first..=last {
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
                n += 1;
                match &p.planned {
                    Ok(out) => {
                        planned += 1;
                        let stops: Vec<&str> = out
                            .plan
                            .phases
                            .iter()
                            .map(|p| p.name.as_str())
                            .filter(|n| n.contains("stop"))
                            .collect();
                        println!(
                            "{} {} {trial}: planned {:.1} s {}",
                            task.id(),
                            m,
                            out.plan.duration(),
                            stops.join("; ")
                        );
                    }
                    Err(e) => println!("{} {} {trial}: {e}", task.id(), m),
                }
            }
            println!("== {} {m}: {planned}/{n} planned", task.id());
        }
    }
}
