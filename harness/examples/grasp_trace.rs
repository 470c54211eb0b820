//! Traces one trial's grasps: the plan's grasp windows and, every EVERY seconds, the grasping
//! side's palm centre and hand actuators (plan target, command, measured, force reading) and the
//! objects.
//!
//! `IDEAL=1 EVERY=0.25 cargo run --release -p harness --example grasp_trace -- METHOD TASK TRIAL`
//! (IDEAL=1: noise-free perception). Runs with the RH56 controller and the grasp closure on;
//! NOHAND=1 turns the controller off, NOCLOSE=1 the grasp closure.

use harness::trial::{TrialKey, plan_trial};
use scenes::executor::{ExecOptions, execute};
use std::sync::Arc;
use tasks::perception::PerceptionConfig;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let method = baselines::registry::by_id(&a[1]).expect("method");
    let task = tasks::registry::by_id(&a[2]).expect("task");
    let trial: u64 = a[3].parse().expect("trial");
    let every: f64 = std::env::var("EVERY")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0.25);
    let robot = Arc::new(scenes::robot::RobotModel::project_default());
    let d = tasks::demonstrator::Demonstrator::load("1").unwrap();
    let perception = if std::env::var("IDEAL").is_ok() {
        PerceptionConfig::ideal()
    } else {
        PerceptionConfig::default()
    };
    let demo = tasks::demo::synthesize(task.as_ref(), &d, 0).unwrap();
    let key = TrialKey {
        task: task.id().into(),
        method: method.id().into(),
        variant: "full".into(),
        demonstrator: d.id.clone(),
        trial,
    };
    let planned = plan_trial(
        &key,
        task.as_ref(),
        method.as_ref(),
        &demo,
        &perception,
        &robot,
    )
    .expect("trial");
    let out = planned.planned.expect("plan");
    let mut scene = planned.scene;
    let dt = out.plan.control_dt;
    for g in &out.plan.grasps {
        println!(
            "grasp {:?} {:.2}..{:.2} s",
            g.side,
            g.start_tick as f64 * dt,
            g.end_tick as f64 * dt
        );
    }
    for p in &out.plan.phases {
        println!("phase {:.2} s {}", p.start_tick as f64 * dt, p.name);
    }
    let log = execute(
        &mut scene.world,
        &out.plan,
        &ExecOptions {
            record_every: 1,
            settle_time: tasks::task::SETTLE_TIME,
            hand: std::env::var("NOHAND").is_err().then(Default::default),
            grasp_closure: std::env::var("NOCLOSE").is_err().then(Default::default),
            ..ExecOptions::default()
        },
    )
    .unwrap();
    let outcome = task.evaluate(&scene, &log);
    let sides: Vec<scenes::description::Side> = out.plan.grasps.iter().map(|g| g.side).collect();
    let mut next = 0.0;
    for f in &log.frames {
        if f.time + 1e-9 < next {
            continue;
        }
        next += every;
        let mut line = format!("t {:6.2}", f.time);
        for s in scenes::description::Side::BOTH {
            if !sides.contains(&s) {
                continue;
            }
            let off = if s == scenes::description::Side::Left {
                0
            } else {
                6
            };
            let dofs = &robot.side(s).hand_dofs;
            let palm = f.links[robot.side(s).palm_center].translation.vector;
            line += &format!(" | palm {:.3},{:.3},{:.3}", palm.x, palm.y, palm.z);
            line += &format!(" | {:?} cmd/meas/F:", s);
            for (i, &dd) in dofs.iter().enumerate() {
                line += &format!(
                    " {:.2}/{:.2}/{:.2}",
                    f.commanded[dd],
                    f.measured[dd],
                    f.hand_force[off + i]
                );
            }
        }
        for (i, o) in f.objects.iter().enumerate() {
            let t = o.translation.vector;
            line += &format!(" | o{i} {:.3},{:.3},{:.3}", t.x, t.y, t.z);
        }
        let nc = f.contacts.len();
        line += &format!(" | contacts {nc}");
        println!("{line}");
    }
    println!(
        "outcome: success {} failure {:?}",
        outcome.success,
        outcome.failure.map(|l| l.as_str())
    );
}
