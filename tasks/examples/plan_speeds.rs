//! Runs the privileged oracle on one trial and prints, per plan phase, each arm's peak
//! commanded joint speed (and which joint), plus every tick whose commanded arm joint speed
//! exceeds `FAST` rad/s (default 3), and per phase every actuator (arm or hand) the plan
//! commands faster than its rated (URDF) speed, as a multiple of it with the number of such
//! ticks (development aid). `plan_speeds TASK TRIAL`
use scenes::config::PhysicsConfig;
use scenes::executor::ExecOptions;
use std::sync::Arc;
use tasks::task;

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let t = tasks::registry::by_id(&a[0]).expect("task id");
    let trial: u64 = a.get(1).map(|s| s.parse().unwrap()).unwrap_or(0);
    let fast: f64 = std::env::var("FAST")
        .map(|v| v.parse().unwrap())
        .unwrap_or(3.0);
    let robot = Arc::new(scenes::robot::RobotModel::project_default());
    let layout = t.sample_layout(&robot, trial).unwrap();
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
    )
    .unwrap();
    let plan = &run.plan;
    let dt = plan.control_dt;
    let arms = [("L", &robot.left.arm_dofs), ("R", &robot.right.arm_dofs)];
    let phase_at = |tick: usize| {
        plan.phases
            .iter()
            .rev()
            .find(|p| p.start_tick <= tick)
            .map(|p| p.name.as_str())
            .unwrap_or("-")
    };
    let mut peak: Vec<(String, [(f64, usize); 2])> = vec![];
    for k in 1..plan.targets.len() {
        let ph = phase_at(k).to_string();
        if peak.last().map(|p| p.0 != ph).unwrap_or(true) {
            peak.push((ph.clone(), [(0.0, 0); 2]));
        }
        for (ai, (name, dofs)) in arms.iter().enumerate() {
            for (j, &d) in dofs.iter().enumerate() {
                let v = (plan.targets[k][d] - plan.targets[k - 1][d]) / dt;
                let e = &mut peak.last_mut().unwrap().1[ai];
                if v.abs() > e.0 {
                    *e = (v.abs(), j + 1);
                }
                if v.abs() > fast {
                    println!(
                        "t {:6.2} {ph:20} {name} joint{} {v:+.2} rad/s (q {:.3})",
                        k as f64 * dt,
                        j + 1,
                        plan.targets[k][d]
                    );
                }
            }
        }
    }
    // Every dof (arm and hand, mimic joints included) against its rated speed.
    let kin = &robot.kinematics;
    let mut over: Vec<(String, f64, String, usize)> = vec![];
    for k in 1..plan.targets.len() {
        let ph = phase_at(k).to_string();
        for d in 0..kin.ndof() {
            let rated = kin.dof_joint(d).velocity;
            if !(rated > 0.0 && rated.is_finite()) {
                continue;
            }
            let r = (plan.targets[k][d] - plan.targets[k - 1][d]).abs() / dt / rated;
            if r > 1.0 + 1e-9 {
                let name = &kin.dof_joint(d).name;
                match over.iter_mut().find(|o| o.0 == ph && &o.2 == name) {
                    Some(o) => {
                        o.1 = o.1.max(r);
                        o.3 += 1
                    }
                    None => over.push((ph.clone(), r, name.clone(), 1)),
                }
            }
        }
    }
    for (ph, r, j, n) in &over {
        println!("over rating: {ph:20} {j:28} {r:.2}x ({n} ticks)");
    }
    for (ph, p) in &peak {
        println!(
            "{ph:22} L {:.2} (j{}) R {:.2} (j{})",
            p[0].0, p[0].1, p[1].0, p[1].1
        );
    }
    if let Some(h) = &run.log.health {
        println!("HEALTH {h:?}");
    }
    println!("{:?}", t.evaluate(&scene, &run.log).failure);
}
