//! Development aid: for drawer_close's cabinet centre at x (2 cm steps) and y, yaw 0, opening
//! 0.15 m, whether the oracle's fist push (`F`) and a flat-palm push (`P`, the gesture the
//! demonstrations show, fingers level to either side) can close the drawer with the right
//! arm, as the layout's reach check judges (`oracle::chain_reachable`). `cargo run --release
//! -p tasks --example push_reach`.
use nalgebra::Isometry3;
use scenes::description::Side;
use tasks::{drawer_close, oracle};

fn main() {
    let robot = scenes::robot::RobotModel::project_default();
    let opening = 0.15;
    for y in [-0.24, -0.20, -0.16, -0.12, -0.08, -0.04, 0.0] {
        let mut line = format!("y {y:+.2}:");
        for i in 0..=16 {
            let x = 0.40 + 0.02 * i as f64;
            let cabinet = Isometry3::translation(x, y, 0.0);
            let (contact, dir) = drawer_close::push(&cabinet, opening);
            let contact = contact.coords;
            let fist = oracle::chain_reachable(
                &robot,
                Side::Right,
                &oracle::push_poses(
                    Side::Right,
                    &contact,
                    &dir,
                    opening + drawer_close::PUSH_PAST_STOP,
                ),
            );
            let palm = oracle::palm_push_reachable(
                &robot,
                Side::Right,
                &contact,
                &dir,
                opening + drawer_close::PUSH_PAST_STOP,
            );
            line += &format!(
                " {x:.2}:{}{}",
                if fist { "F" } else { "-" },
                if palm { "P" } else { "-" }
            );
        }
        println!("{line}");
    }
}
