//! Development aid for issue 32's question "does each module change the plan?": plans
//! ObjRetarget full and each of the paper's ablated variants on the same trials (same layouts
//! and observations, no physics) and prints, per trial and variant, at the demonstration frames
//! both plans follow, the joint-space distance between the variant's arm targets and the full plan's (mean and max over ticks, rad), the
//! mean distance between their commanded palm centres (m), and each
//! plan's commanded-arm MPJPE, elbow-plane angle and hand-base quaternion distance against
//! the mapped true human
//! (`harness::plan_compare`), then the means per variant.
//! `cargo run --release -p harness --example ablation_plans -- TASKS TRIALS [ideal|default]`
//! (TASKS: comma-separated ids or `all`; trials 0 … TRIALS−1). `DIAG=1`: also the full plan's
//! commanded and the human's shoulder, elbow, wrist and arm-plane normal at six samples;
//! `DOFS=1`: the largest difference of each arm joint.

use harness::plan_compare::{commanded_yardstick, joint_distance, palm_distance, used_arm_dofs};
use harness::run::variant;
use harness::trial::{TrialKey, plan_trial};
use std::sync::Arc;
use tasks::perception::PerceptionConfig;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let tasks: Vec<String> = if args[1] == "all" {
        tasks::registry::ids()
            .iter()
            .map(|s| s.to_string())
            .collect()
    } else {
        args[1].split(',').map(String::from).collect()
    };
    let trials: u64 = args[2].parse().expect("TRIALS");
    let perception = match args.get(3).map(String::as_str) {
        Some("ideal") => PerceptionConfig::ideal(),
        _ => PerceptionConfig::default(),
    };
    let robot = Arc::new(scenes::robot::RobotModel::project_default());
    let d = tasks::demonstrator::Demonstrator::load("1").expect("demonstrator");
    let mut variants: Vec<Vec<String>> = vec![vec![]];
    variants.extend(
        harness::report::ablation_variants()
            .iter()
            .map(|v| v.split(',').map(str::to_string).collect()),
    );
    // Per variant: (Σ mean distance, Σ max distance, Σ mpjpe, Σ elbow, n).
    let mut sums = vec![[0.0f64; 6]; variants.len()];
    println!(
        "task trial variant mean_dist_rad max_dist_rad mean_palm_dist_m cmd_mpjpe_m cmd_elbow_plane_rad cmd_quat_rad"
    );
    for t in &tasks {
        let task = tasks::registry::by_id(t).expect("task");
        let demo = tasks::demo::synthesize(task.as_ref(), &d, 0).expect("demo");
        let dofs = used_arm_dofs(&robot, &demo);
        let sides = harness::metrics::active_sides(&demo);
        for trial in 0..trials {
            let mut full: Option<(scenes::executor::RobotPlan, baselines::Reference)> = None;
            for (vi, v) in variants.iter().enumerate() {
                let key = TrialKey {
                    task: t.clone(),
                    method: "objretarget".into(),
                    variant: variant("objretarget", v),
                    demonstrator: "1".into(),
                    trial,
                };
                let switches: Vec<&str> = v.iter().map(String::as_str).collect();
                let method = baselines::configured("objretarget", &switches)
                    .expect("objretarget's switches")
                    .expect("objretarget");
                let p = plan_trial(
                    &key,
                    task.as_ref(),
                    method.as_ref(),
                    &demo,
                    &perception,
                    &robot,
                )
                .expect("trial");
                let Ok(out) = p.planned else {
                    println!("{t} {trial} {} plan_failed", key.variant);
                    continue;
                };
                let y = commanded_yardstick(&out.plan, &out.reference, &robot, &demo);
                if vi == 0 && std::env::var("DIAG").is_ok() {
                    use harness::metrics::yardstick::{
                        arm_plane_normal, human_points, true_arm_map,
                    };
                    let map = true_arm_map(&demo, &robot).unwrap();
                    let r = &out.reference;
                    for k in (0..r.times.len()).step_by(r.times.len() / 6 + 1) {
                        let tick = ((r.times[k] / out.plan.control_dt).round() as usize)
                            .min(out.plan.targets.len() - 1);
                        let poses = robot.kinematics.fk(&out.plan.targets[tick]);
                        for side in harness::metrics::active_sides(&demo) {
                            let c = robot.side(side);
                            let p = |l: usize| nalgebra::Point3::from(poses[l].translation.vector);
                            let h =
                                human_points(&demo.frames[r.demo_frames[k]], &map, side).unwrap();
                            let rob = [p(c.shoulder), p(c.elbow), p(c.wrist), p(c.palm_center)];
                            println!(
                                "  k {k} {side:?} robot s {:.3?} e {:.3?} w {:.3?} n {:.2?}\n        human s {:.3?} e {:.3?} w {:.3?} n {:.2?}",
                                rob[0].coords.as_slice(),
                                rob[1].coords.as_slice(),
                                rob[2].coords.as_slice(),
                                arm_plane_normal(&rob[0], &rob[1], &rob[2])
                                    .map(|n| [n.x, n.y, n.z]),
                                h[0].coords.as_slice(),
                                h[1].coords.as_slice(),
                                h[2].coords.as_slice(),
                                arm_plane_normal(&h[0], &h[1], &h[2]).map(|n| [n.x, n.y, n.z]),
                            );
                        }
                    }
                }
                let (mean, max, palm) = match &full {
                    Some(f) => {
                        let dist = joint_distance((&f.0, &f.1), (&out.plan, &out.reference), &dofs);
                        let n = dist.len().max(1) as f64;
                        let palm = palm_distance(
                            (&f.0, &f.1),
                            (&out.plan, &out.reference),
                            &robot,
                            &sides,
                        );
                        (
                            dist.iter().sum::<f64>() / n,
                            dist.iter().copied().fold(0.0, f64::max),
                            palm.iter().sum::<f64>() / palm.len().max(1) as f64,
                        )
                    }
                    None => (0.0, 0.0, 0.0),
                };
                let fmt = |x: Option<f64>| x.map(|v| format!("{v:.4}")).unwrap_or("-".into());
                println!(
                    "{t} {trial} {} {mean:.4} {max:.4} {palm:.4} {} {} {}",
                    key.variant,
                    fmt(y.mpjpe_m),
                    fmt(y.elbow_plane_rad),
                    fmt(y.quat_rad)
                );
                if let (Some(f), Ok(_)) = (&full, std::env::var("DOFS")) {
                    // The largest |Δq| of each used arm joint over the matched frames.
                    let per: Vec<String> = dofs
                        .iter()
                        .map(|&d| {
                            let m = joint_distance((&f.0, &f.1), (&out.plan, &out.reference), &[d])
                                .into_iter()
                                .fold(0.0, f64::max);
                            format!("{d}:{m:.2}")
                        })
                        .collect();
                    println!("  largest |Δq| per joint [rad]: {}", per.join(" "));
                }
                if let (Some(m), Some(e)) = (y.mpjpe_m, y.elbow_plane_rad) {
                    let s = &mut sums[vi];
                    s[0] += mean;
                    s[1] += max;
                    s[2] += m;
                    s[3] += e;
                    s[4] += 1.0;
                    s[5] += palm;
                }
                if vi == 0 {
                    full = Some((out.plan, out.reference));
                }
            }
        }
    }
    println!(
        "\nmeans: variant n mean_dist_rad max_dist_rad mean_palm_dist_m cmd_mpjpe_m cmd_elbow_plane_rad"
    );
    for (v, s) in variants.iter().zip(&sums) {
        let n = s[4].max(1.0);
        println!(
            "{} {} {:.4} {:.4} {:.4} {:.4} {:.4}",
            variant("objretarget", v),
            s[4],
            s[0] / n,
            s[1] / n,
            s[5] / n,
            s[2] / n,
            s[3] / n
        );
    }
}
