//! How fast do physical knocks drive the fingers? Drops a block on the open right hand (3 kg
//! from 25 cm and 50 cm, 10 kg from 50 cm) and reports, for several joint-speed factors of the
//! health monitor (all other checks unchanged), whether and why the episode is flagged. Used
//! to calibrate `HealthLimits::joint_velocity_factor` (see its doc).
//!
//! `cargo run --release -p scenes --example knock_probe`

use nalgebra::Isometry3;
use scenes::config::PhysicsConfig;
use scenes::executor::{ExecOptions, HealthLimits, execute};
use scenes::objects::ObjectSpec;
use scenes::script::PlanBuilder;
use scenes::world::World;

fn main() {
    for (mass, height) in [(3.0, 0.25), (3.0, 0.5), (10.0, 0.5)] {
        for factor in [2.0, 4.0, 10.0, 25.0] {
            let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
            let robot = w.robot().clone();
            let tip = w.link_pose(robot.right.fingertips[2]).translation.vector;
            w.add_object(ObjectSpec::cuboid(
                "block",
                [0.03, 0.03, 0.03],
                mass,
                0.8,
                Isometry3::translation(tip.x - 0.02, tip.y, tip.z + height),
            ))
            .unwrap();
            let mut b =
                PlanBuilder::new(&robot, w.config().control_dt(), &robot.home_configuration());
            b.hold(0.8);
            let opts = ExecOptions {
                health: HealthLimits {
                    joint_velocity_factor: factor,
                    ..Default::default()
                },
                ..Default::default()
            };
            let log = execute(&mut w, &b.build(), &opts).unwrap();
            println!(
                "{mass} kg from {height} m, factor {factor}: {}",
                log.health
                    .map(|h| format!("{:?}: {}", h.kind, h.detail))
                    .unwrap_or_else(|| "healthy".into())
            );
        }
    }
}
