//! Development aid: for one task's demonstration on its own layout (noise-free perception),
//! prints at each grasp/release hold frame of ObjRetarget the carried object's frame in the
//! human palm frame (hand frame at the palm centre) and in the robot's palm-centre frame at
//! the planned configuration [mm], and the planned hand command. `cargo run --release -p
//! baselines --example grasp_offsets TASK [TRIAL]` (default: the demo's own layout).

use baselines::MethodInput;
use baselines::human_map::hand_frame;
use baselines::objretarget::{adapt::palm_centre, config::ObjRetargetConfig, retarget};
use scenes::description::Side;
use tasks::fixture::TrialSetup;
use tasks::perception::PerceptionConfig;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    // Optional second argument: the trial layout (default: the demo's own layout).
    let trial: u64 = args
        .get(2)
        .map(|t| t.parse().expect("trial"))
        .unwrap_or(tasks::demo::DEMO_TRIAL);
    let setup = TrialSetup::new(&args[1], trial, &PerceptionConfig::ideal()).expect("trial");
    let (robot, od, os) = (&setup.robot, &setup.demo, &setup.observed);
    let input = MethodInput::of(&setup);
    let r = retarget(&input, &ObjRetargetConfig::default()).expect("retarget");
    let frames = od.frames();
    for &k in &r.holds {
        for side in Side::BOTH {
            let h = side.index();
            let Some(kp) = frames[k].hand(side) else {
                continue;
            };
            let mut hp = hand_frame(kp, side).unwrap();
            hp.translation.vector = palm_centre(kp).coords;
            let c = robot.side(side);
            let rp = robot.link_pose(&r.frames[k], c.palm_center);
            for (o, obj) in od.objects().iter().enumerate() {
                if obj.name().starts_with("distractor") {
                    continue;
                }
                let ho = hp.inverse() * frames[k].objects()[o];
                let d = ho.translation.vector.norm();
                if d > 0.2 {
                    continue;
                }
                // The object's trial pose: observed scene pose (first grasp only meaningful).
                let so = os.object(obj.name()).map(|s| *s.pose());
                let ro = so.map(|p| rp.inverse() * p);
                let hand: Vec<String> = c
                    .hand_dofs
                    .iter()
                    .map(|&dd| format!("{:.2}", r.frames[k][dd]))
                    .collect();
                let (lo, hi) = robot.kinematics.dof_limits();
                let arm: Vec<String> = c
                    .arm_dofs
                    .iter()
                    .map(|&dd| {
                        let q = r.frames[k][dd];
                        format!("{:.2}({:.2})", q, (q - lo[dd]).min(hi[dd] - q))
                    })
                    .collect();
                let rot = (r.base_ref[h][k].rotation.inverse()
                    * robot.link_pose(&r.frames[k], c.hand_base).rotation)
                    .angle();
                // Reachability of the reference hand-base pose: IK from 60 seeds.
                let target = scenes::ik::IkTarget {
                    link: c.hand_base,
                    link_t_frame: nalgebra::Isometry3::identity(),
                    world_t_frame: r.base_ref[h][k],
                    rotation_weight: 0.3,
                };
                let mut branches: Vec<Vec<f64>> = vec![];
                for j in 0..60u64 {
                    let mut seed = r.frames[k].clone();
                    for (i, &dd) in c.arm_dofs.iter().enumerate() {
                        let u = (((j * 7919 + i as u64 * 104729) % 1000) as f64) / 999.0;
                        let (l, hh) = (lo[dd].max(-3.1), hi[dd].min(3.1));
                        seed[dd] = l + (hh - l) * u;
                    }
                    let sol = scenes::ik::solve(
                        &robot.kinematics,
                        &c.arm_dofs,
                        &seed,
                        &seed,
                        &target,
                        &scenes::ik::IkOptions::default(),
                    );
                    if sol.converged {
                        let q: Vec<f64> = c.arm_dofs.iter().map(|&dd| sol.q[dd]).collect();
                        if branches.iter().all(|b| {
                            b.iter()
                                .zip(&q)
                                .map(|(a, b)| (a - b).abs())
                                .fold(0.0, f64::max)
                                > 0.3
                        }) {
                            branches.push(q);
                        }
                    }
                }
                for b in &branches {
                    println!("    reachable branch {:.2?}", b);
                }
                println!(
                    "    arm q(margin) [{}] orientation err {:.2} rad, table lift {:.0} mm",
                    arm.join(" "),
                    rot,
                    r.lift[h][k] * 1e3
                );
                println!(
                    "frame {k} {side:?} {}: human palm→obj {:.0?} | robot palm→obj(scene pose) {:.0?} | hand [{}] base_ref err {:.0} mm",
                    obj.name(),
                    (ho.translation.vector * 1e3).as_slice(),
                    ro.map(|x| x.translation.vector * 1e3)
                        .map(|v| [v.x, v.y, v.z]),
                    hand.join(" "),
                    (robot.link_position(&r.frames[k], c.hand_base)
                        - r.base_ref[h][k].translation.vector)
                        .norm()
                        * 1e3
                );
            }
        }
    }
}
