//! Development aid: plans one trial with a method, prints the plan's phases (right/left palm
//! positions at each phase start), plays it and prints every 0.25 s the palm positions, the
//! moving objects and the health issue. `cargo run --release -p baselines --example
//! method_trace METHOD TASK TRIAL`.

use baselines::MethodInput;
use tasks::perception::{PerceptionConfig, observe_demo, observe_scene};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let method = baselines::by_id(&args[1]).expect("method");
    let task = tasks::task::by_id(&args[2]).expect("task");
    let trial: u64 = args[3].parse().expect("trial");
    let robot = std::sync::Arc::new(scenes::robot::RobotModel::project_default());
    let d = tasks::demonstrator::Demonstrator::load("1").expect("demonstrator");
    let demo = tasks::demo::synthesize(task.as_ref(), &d, 0).expect("demo");
    let physics = scenes::config::PhysicsConfig::default();
    let layout = task.sample_layout(&robot, trial).expect("layout");
    let mut scene = task
        .build(robot.clone(), physics.clone(), &layout)
        .expect("scene");
    let pc = if std::env::var("IDEAL").is_ok() {
        PerceptionConfig::ideal()
    } else {
        PerceptionConfig::default()
    };
    let od = observe_demo(&demo, trial, &pc);
    let os = observe_scene(task.as_ref(), &scene, "1", &pc);
    for o in os.objects() {
        let c = o.centroid();
        println!(
            "scene {} centroid {:?} pose {:?}",
            o.name(),
            c.map(|c| [c.x, c.y, c.z]),
            o.pose().translation.vector.as_slice()
        );
    }
    let out = method
        .plan(&MethodInput {
            demo: &od,
            scene: &os,
            robot: &robot,
            control_dt: physics.control_dt(),
            ablations: &[],
        })
        .expect("plan");
    let palm =
        |q: &[f64], s: scenes::description::Side| robot.link_position(q, robot.side(s).palm_center);
    for p in &out.plan.phases {
        let q = &out.plan.targets[p.start_tick.min(out.plan.targets.len() - 1)];
        let r = palm(q, scenes::description::Side::Right);
        let l = palm(q, scenes::description::Side::Left);
        let hand: Vec<String> = robot
            .side(scenes::description::Side::Right)
            .hand_dofs
            .iter()
            .map(|&d| format!("{:.2}", q[d]))
            .collect();
        println!("  right hand at phase start [{}]", hand.join(" "));
        println!(
            "phase {:5} t={:6.2} {}: R palm [{:.3} {:.3} {:.3}] L palm [{:.3} {:.3} {:.3}]",
            p.start_tick,
            p.start_tick as f64 * 0.01,
            p.name,
            r.x,
            r.y,
            r.z,
            l.x,
            l.y,
            l.z
        );
    }
    let r = &out.reference;
    for k in (0..r.times.len()).step_by((r.times.len() / 8).max(1)) {
        let tick =
            ((r.times[k] / out.plan.control_dt).round() as usize).min(out.plan.targets.len() - 1);
        let c = robot.side(scenes::description::Side::Right);
        let b = robot.link_pose(&out.plan.targets[tick], c.hand_base);
        let w = r.wrists[1][k];
        let kp = r.arm_keypoints[1][k];
        let sh = robot.link_position(&out.plan.targets[tick], c.shoulder);
        println!(
            "ref k {k} t {:.2} frame {}: ref wrist {:.3?} plan base {:.3?} | ref shoulder {:.3?} robot shoulder {:.3?}",
            r.times[k],
            r.demo_frames[k],
            w.translation.vector.as_slice(),
            b.translation.vector.as_slice(),
            kp[0].coords.as_slice(),
            sh.as_slice()
        );
    }
    let log = tasks::task::play(task.as_ref(), &mut scene, &out.plan).expect("play");
    let every = (0.25
        / (log.frames.get(1).map(|f| f.time).unwrap_or(0.01) - log.frames[0].time).max(1e-3))
    .round()
    .max(1.0) as usize;
    for f in log.frames.iter().step_by(every) {
        let r = palm(&f.measured, scenes::description::Side::Right);
        let objs: Vec<String> = f
            .objects
            .iter()
            .map(|o| {
                format!(
                    "[{:.2} {:.2} {:.2}]",
                    o.translation.x, o.translation.y, o.translation.z
                )
            })
            .collect();
        let tick =
            ((f.time / out.plan.control_dt).round() as usize).min(out.plan.targets.len() - 1);
        let pr = palm(&out.plan.targets[tick], scenes::description::Side::Right);
        println!(
            "t={:6.2} plan [{:.3} {:.3} {:.3}] R palm [{:.3} {:.3} {:.3}] contacts {} objs {}",
            f.time,
            pr.x,
            pr.y,
            pr.z,
            r.x,
            r.y,
            r.z,
            f.contacts.len(),
            objs.join(" ")
        );
    }
    println!("health {:?}", log.health);
    println!("outcome {:?}", task.evaluate(&scene, &log));
}
