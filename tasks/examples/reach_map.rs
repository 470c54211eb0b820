//! Prints which table positions the right (or, with `left`, the left) hand can side-wrap a
//! box at (heading given in degrees, default 0), as a character map (development aid for
//! choosing layout regions).
use nalgebra::{Isometry3, Vector3};
use scenes::description::Side;
use scenes::robot::RobotModel;
use tasks::oracle::{Grip, grasp_pose, hand_reachable};
fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let side = if a.iter().any(|x| x == "left") {
        Side::Left
    } else {
        Side::Right
    };
    let psi: f64 = a.iter().find_map(|x| x.parse().ok()).unwrap_or(0.0);
    let lift: f64 = std::env::var("LIFT")
        .map(|v| v.parse().unwrap())
        .unwrap_or(0.0);
    let r = RobotModel::project_default();
    let grip = Grip::side(0.04, 0.05, None);
    println!("y → from -0.45 to 0.45 step 0.05; rows x from 0.25 to 0.70");
    for i in 0..10 {
        let x = 0.25 + 0.05 * i as f64;
        let mut line = format!("{x:.2} ");
        for j in 0..19 {
            let y = -0.45 + 0.05 * j as f64;
            let obj = Isometry3::translation(x, y, lift);
            let g = grasp_pose(side, &obj, &grip, psi.to_radians());
            let _ = Vector3::<f64>::zeros();
            // '#': reachable from the home branch (one local solve from home); '+': only from
            // another IK branch.
            let c = r.side(side);
            let palm = g * tasks::oracle::base_t_palm(&r, side);
            let t = scenes::ik::IkTarget {
                link: c.palm_center,
                link_t_frame: Isometry3::identity(),
                world_t_frame: palm,
                rotation_weight: 0.2,
            };
            let home = r.home_configuration();
            let sol = scenes::ik::solve(
                &r.kinematics,
                &c.arm_dofs,
                &home,
                &home,
                &t,
                &scenes::ik::IkOptions {
                    max_iterations: 300,
                    position_tolerance: 2e-3,
                    rotation_tolerance: 0.04,
                    ..Default::default()
                },
            );
            line.push(if sol.converged {
                '#'
            } else if hand_reachable(&r, side, &g) {
                '+'
            } else {
                '.'
            });
        }
        println!("{line}");
    }
}
