//! Points per object in the trial scenes' observed clouds (what a method can see), trials
//! FROM..TO of every task: `cargo run --release -p tasks --example scene_clouds [FROM] [TO]`.
//! With `PPM=1` it also writes each trial's head-camera label image, robot included, to
//! `/tmp/<task>_<trial>.ppm`.
use std::sync::Arc;
use tasks::perception::{PerceptionConfig, observe_scene};
fn main() {
    let a: Vec<u64> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let (from, to) = (
        a.first().copied().unwrap_or(0),
        a.get(1).copied().unwrap_or(3),
    );
    let robot = Arc::new(scenes::robot::RobotModel::project_default());
    for id in tasks::registry::ids() {
        let task = tasks::registry::by_id(id).unwrap();
        for trial in from..to {
            let layout = task.sample_layout(&robot, trial).unwrap();
            let scene = task
                .build(
                    robot.clone(),
                    scenes::config::PhysicsConfig::default(),
                    &layout,
                )
                .unwrap();
            let o = observe_scene(task.as_ref(), &scene, "1", &PerceptionConfig::ideal());
            let s: Vec<String> = o
                .objects()
                .iter()
                .map(|x| format!("{}={}", x.name(), x.cloud().len()))
                .collect();
            println!("{id} {trial}: {}", s.join(" "));
            if std::env::var("PPM").is_ok() {
                let cam = scenes::camera::Camera::head_mounted();
                let img = scenes::camera::render(&scene.world, &cam);
                let ppm = img.to_ppm(|l| scenes::camera::label_colour(&robot, l));
                std::fs::write(format!("/tmp/{id}_{trial}.ppm"), ppm).unwrap();
            }
        }
    }
}
