//! Development aid: plans one trial with a method (noise-free perception with `IDEAL=1`) and
//! prints, every `EVERY` seconds (default 0.1) of the plan, each hand link that the planned
//! configuration puts within 3 mm of an observed object's model (at its observed trial pose,
//! so only meaningful before the object is moved) or of the table plane: the link, what it
//! meets and the signed gap [mm] (0 = touching or overlapping: parry gives no depth here).
//! Kinematic only (no physics): it shows where the plan itself asks a finger into something.
//! `cargo run --release -p baselines --example plan_clearance METHOD TASK TRIAL`.

use baselines::MethodInput;
use scenes::description::Side;
use scenes::world::ShapeQuery;
use tasks::fixture::TrialSetup;
use tasks::perception::PerceptionConfig;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let method = baselines::by_id(&args[1]).expect("method");
    let trial: u64 = args[3].parse().expect("trial");
    let pc = if std::env::var("IDEAL").is_ok() {
        PerceptionConfig::ideal()
    } else {
        PerceptionConfig::default()
    };
    let setup = TrialSetup::new(&args[2], trial, &pc).expect("trial");
    let (robot, os) = (&setup.robot, &setup.observed);
    let out = method.plan(&MethodInput::of(&setup)).expect("plan");
    let objects: Vec<(String, nalgebra::Isometry3<f64>, ShapeQuery)> = os
        .objects()
        .iter()
        .filter_map(|o| Some((o.name().to_string(), *o.pose(), ShapeQuery::new(o.shape())?)))
        .collect();
    let links = robot.kinematics.links();
    let step: f64 = std::env::var("EVERY")
        .map(|v| v.parse().unwrap())
        .unwrap_or(0.1);
    let every = ((step / out.plan.control_dt).round() as usize).max(1);
    for (tick, q) in out.plan.targets.iter().enumerate().step_by(every) {
        let poses = robot.kinematics.fk(q);
        let mut hits: Vec<String> = vec![];
        for side in [Side::Right, Side::Left] {
            let base = robot.side(side).hand_base;
            for (l, link) in links.iter().enumerate() {
                if !robot.kinematics.is_ancestor(base, l) {
                    continue;
                }
                for (off, shape) in &link.collisions {
                    let at = poses[l] * off;
                    let table = -shape.reach(&at, &-nalgebra::Vector3::z());
                    let mut near: Vec<(String, f64)> = vec![("table".into(), table)];
                    for (name, pose, q) in &objects {
                        if let Some(d) = q.primitive_distance(pose, &at, shape) {
                            near.push((name.clone(), d));
                        }
                    }
                    for (what, d) in near {
                        if d < 0.003 {
                            hits.push(format!("{}→{what} {:.0}", link.name, d * 1e3));
                        }
                    }
                }
            }
        }
        hits.dedup();
        if !hits.is_empty() {
            println!(
                "t={:6.2} {}",
                tick as f64 * out.plan.control_dt,
                hits.join(", ")
            );
        }
    }
}
