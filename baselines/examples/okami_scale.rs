//! Development aid: runs the OKAMI-style baseline with OKAMI's finger scaling (1.2 / 1.8) and
//! with dex-retargeting's Inspire scaling (1.15 both) on trials of every task and prints the
//! outcomes (the `dex-scale` switch, which the CLI does not list yet).
//! `cargo run --release -p baselines --example okami_scale [TRIALS]`.

use baselines::okami::{Okami, OkamiParams};
use baselines::vector_hand::DEX_RETARGETING_INSPIRE_SCALE;
use baselines::{MethodInput, Retargeter};
use tasks::perception::{PerceptionConfig, observe_demo, observe_scene};

fn main() {
    let trials: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let robot = std::sync::Arc::new(scenes::robot::RobotModel::project_default());
    let d = tasks::demonstrator::Demonstrator::load("1").expect("demonstrator");
    let physics = scenes::config::PhysicsConfig::default();
    let variants = [
        ("okami-scale", OkamiParams::default()),
        (
            "dex-scale",
            OkamiParams {
                finger_scale: [DEX_RETARGETING_INSPIRE_SCALE; 2],
                ..OkamiParams::default()
            },
        ),
    ];
    for task in tasks::registry::all() {
        let demo = tasks::demo::synthesize(task.as_ref(), &d, 0).expect("demo");
        for (name, params) in &variants {
            let method = Okami {
                params: params.clone(),
            };
            let mut row = vec![];
            for trial in 0..trials {
                let layout = task.sample_layout(&robot, trial).expect("layout");
                let mut scene = task
                    .build(robot.clone(), physics.clone(), &layout)
                    .expect("scene");
                let od = observe_demo(&demo, trial, &PerceptionConfig::default());
                let os = observe_scene(task.as_ref(), &scene, "1", &PerceptionConfig::default());
                let out = method.plan(&MethodInput {
                    demo: &od,
                    scene: &os,
                    robot: &robot,
                    control_dt: physics.control_dt(),
                    ablations: &[],
                });
                let label = match out {
                    Err(e) => format!("plan_failed ({e})"),
                    Ok(out) => {
                        let log =
                            tasks::task::play(task.as_ref(), &mut scene, &out.plan).expect("play");
                        let o = task.evaluate(&scene, &log);
                        if o.success {
                            "success".into()
                        } else {
                            format!("{:?}", o.failure)
                        }
                    }
                };
                row.push(label);
            }
            println!("{} {name}: {}", task.id(), row.join(", "));
        }
    }
}
