//! Steps the benchmark's busiest scene (robot, ten objects, a held box) for profiling, e.g.
//! `valgrind --tool=callgrind target/release/examples/profile_step`.
use nalgebra::Isometry3;
use scenes::executor::{ExecOptions, RobotPlan, execute};
use scenes::objects::ObjectSpec;
use scenes::scenario::{Grasp, GraspScenario, setup_grasp};

fn main() {
    let n: usize = match std::env::var("N") {
        Ok(v) => match v.parse() {
            Ok(n) => n,
            Err(_) => {
                eprintln!("profile_step: N = '{v}': expected a whole number of steps");
                std::process::exit(2);
            }
        },
        Err(_) => 500,
    };
    let mut setup = setup_grasp(&GraspScenario::new(Grasp::Power)).unwrap();
    for i in 0..9 {
        let (x, y) = (0.30 + 0.09 * (i % 3) as f64, 0.05 + 0.09 * (i / 3) as f64);
        let spec = ObjectSpec::cuboid(
            &format!("clutter{i}"),
            [0.025, 0.025, 0.025],
            0.1,
            0.8,
            Isometry3::translation(x, y, 0.025),
        );
        setup.world.add_object(spec).unwrap();
    }
    let grasped = RobotPlan {
        targets: setup.plan.targets[..setup.lift_tick].to_vec(),
        ..setup.plan.clone()
    };
    execute(&mut setup.world, &grasped, &ExecOptions::default()).unwrap();
    let mut w = setup.world;
    let t = std::time::Instant::now();
    for _ in 0..n {
        w.step();
    }
    println!(
        "mean {:.1} us/step",
        t.elapsed().as_secs_f64() / n as f64 * 1e6
    );
}
