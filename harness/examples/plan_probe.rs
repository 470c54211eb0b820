//! Plans trials without playing them and prints, per trial, whether the method planned, its
//! error or the phases that name a stop (OKAMI's IK stop), and the plan's duration: a quick
//! look at planning across tasks (no physics). With GRASPS=1 it also prints the grasps the plan
//! declares (side and plan time) and the contact events perception observed in the
//! demonstration, which shows how perception noise splits a grasp.
//!
//! `[IDEAL=1] [GRASPS=1] cargo run --release -p harness --example plan_probe -- METHOD[,METHOD]
//! FIRST LAST` (trials FIRST..=LAST of every task; IDEAL=1: noise-free perception).

use harness::trial::{TrialKey, plan_trial};
use std::sync::Arc;
use tasks::perception::PerceptionConfig;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (first, last): (u64, u64) = (a[2].parse().expect("FIRST"), a[3].parse().expect("LAST"));
    let grasps = std::env::var("GRASPS").is_ok();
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
                        if grasps {
                            let dt = out.plan.control_dt;
                            let g: Vec<String> = out
                                .plan
                                .grasps
                                .iter()
                                .map(|g| {
                                    let (a, b) = (g.start_tick as f64, g.end_tick as f64);
                                    format!("{:?} {:.1}-{:.1} s", g.side, a * dt, b * dt)
                                })
                                .collect();
                            let events: Vec<String> = p
                                .observed_demo
                                .contacts()
                                .iter()
                                .map(|e| format!("{:?}:{}:{}-{}", e.hand, e.object, e.start, e.end))
                                .collect();
                            println!(
                                "  grasps [{}]; {} contact events [{}]",
                                g.join(", "),
                                events.len(),
                                events.join(" ")
                            );
                        }
                    }
                    Err(e) => println!("{} {} {trial}: {e}", task.id(), m),
                }
            }
            println!("== {} {m}: {planned}/{n} planned", task.id());
        }
    }
}
