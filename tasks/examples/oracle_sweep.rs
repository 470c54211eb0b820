//! Runs the privileged oracle on trials `FROM..=TO` of a task and prints, per trial, the
//! outcome, the failure label, the failed stages and any health issue, then the success count
//! (development aid). `oracle_sweep TASK [FROM] [TO]`
use scenes::config::PhysicsConfig;
use scenes::executor::ExecOptions;
use std::sync::Arc;
use tasks::task;

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let t = tasks::registry::by_id(&a[0]).expect("task id");
    let from: u64 = a.get(1).map(|s| s.parse().unwrap()).unwrap_or(0);
    let to: u64 = a.get(2).map(|s| s.parse().unwrap()).unwrap_or(19);
    let robot = Arc::new(scenes::robot::RobotModel::project_default());
    let mut ok = 0;
    for trial in from..=to {
        let layout = match t.sample_layout(&robot, trial) {
            Ok(l) => l,
            Err(e) => {
                println!("{trial:3} layout error: {e}");
                continue;
            }
        };
        let mut scene = t
            .build(robot.clone(), PhysicsConfig::default(), &layout)
            .unwrap();
        let steps = t.script(&layout);
        let task::TaskScene {
            world,
            roles,
            layout: sl,
            ..
        } = &mut scene;
        let run = tasks::oracle::run_script(
            &robot,
            world,
            &steps,
            &|w, n| t.true_pose(roles, sl, w, n),
            &|n| t.grip(n),
            &ExecOptions {
                record_every: 5,
                settle_time: task::SETTLE_TIME,
                ..Default::default()
            },
        );
        match run {
            Err(e) => println!("{trial:3} plan error: {e}"),
            Ok(run) => {
                let out = t.evaluate(&scene, &run.log);
                ok += usize::from(out.success);
                let failed: Vec<&str> = out
                    .stages
                    .iter()
                    .filter(|s| !s.success)
                    .map(|s| s.name.as_str())
                    .collect();
                println!(
                    "{trial:3} {} {:?} {:?} {}",
                    if out.success { "OK  " } else { "FAIL" },
                    out.failure,
                    failed,
                    run.log
                        .health
                        .map(|h| format!("{:?} t={:.2} {}", h.kind, h.time, h.detail))
                        .unwrap_or_default()
                );
            }
        }
    }
    println!("success {ok}/{}", to - from + 1);
}
