//! Does a module change the plan? Two plans of the same trial (the same layout and
//! observations, for example ObjRetarget full and one ablated variant) compared before any
//! physics, at every demonstration frame both follow: the joint-space distance between their
//! arm targets ([`joint_distance`]) and between their commanded palm centres
//! ([`palm_distance`]), and each plan's commanded arm against the true human demonstration
//! mapped onto the robot ([`commanded_yardstick`]: MPJPE, the elbow-plane angle and the
//! hand-base quaternion distance, the same
//! definitions as the executed metrics in [`crate::metrics`]). A module whose removal leaves
//! the plans within numerical noise of each other cannot move any metric of the executed
//! trial; one that changes the plans but not the executed metrics is hidden by execution.

use crate::metrics::yardstick::{self, ArmPoints};
use crate::metrics::{active_sides, mean, mpjpe, quaternion_distance};
use baselines::Reference;
use scenes::executor::RobotPlan;
use scenes::robot::RobotModel;
use std::collections::BTreeMap;
use tasks::demo::HumanDemo;

/// The tick of each demonstration frame a plan follows: for every frame in the reference's
/// `demo_frames`, the plan's tick nearest to the plan time of its first sample (within the plan).
pub fn frame_ticks(plan: &RobotPlan, reference: &Reference) -> BTreeMap<usize, usize> {
    let mut out = BTreeMap::new();
    if plan.targets.is_empty() || plan.control_dt <= 0.0 {
        return out;
    }
    for (&tau, &j) in reference.times.iter().zip(&reference.demo_frames) {
        let tick = ((tau / plan.control_dt).round() as usize).min(plan.targets.len() - 1);
        out.entry(j).or_insert(tick);
    }
    out
}

/// The two plans' targets at each demonstration frame both follow ([`frame_ticks`]), in frame
/// order: the plans are compared where they reproduce the same human instant, so a plan that
/// only starts later is not counted as different.
fn matched_targets<'a>(
    a: (&'a RobotPlan, &Reference),
    b: (&'a RobotPlan, &Reference),
) -> Vec<(&'a [f64], &'a [f64])> {
    let (ta, tb) = (frame_ticks(a.0, a.1), frame_ticks(b.0, b.1));
    ta.iter()
        .filter_map(|(j, &ka)| {
            let kb = *tb.get(j)?;
            Some((a.0.targets[ka].as_slice(), b.0.targets[kb].as_slice()))
        })
        .collect()
}

/// The per-frame joint-space distance ‖q_a − q_b‖₂ [rad] over the configuration indices
/// `dofs`, at every demonstration frame both plans follow ([`frame_ticks`]).
pub fn joint_distance(
    a: (&RobotPlan, &Reference),
    b: (&RobotPlan, &Reference),
    dofs: &[usize],
) -> Vec<f64> {
    matched_targets(a, b)
        .into_iter()
        .map(|(qa, qb)| {
            dofs.iter()
                .map(|&d| (qa[d] - qb[d]).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .collect()
}

/// The per-frame distance between the two plans' commanded palm centres [m] (forward
/// kinematics of each target; the largest over `sides`) at every demonstration frame both
/// follow. Unlike [`joint_distance`] it does not count a joint turned by a full revolution,
/// which leaves the arm where it was.
pub fn palm_distance(
    a: (&RobotPlan, &Reference),
    b: (&RobotPlan, &Reference),
    robot: &RobotModel,
    sides: &[scenes::description::Side],
) -> Vec<f64> {
    matched_targets(a, b)
        .into_iter()
        .map(|(qa, qb)| {
            let (pa, pb) = (robot.kinematics.fk(qa), robot.kinematics.fk(qb));
            sides
                .iter()
                .map(|&s| {
                    let l = robot.side(s).palm_center;
                    (pa[l].translation.vector - pb[l].translation.vector).norm()
                })
                .fold(0.0, f64::max)
        })
        .collect()
}

/// The arm configuration indices of the sides the human used.
pub fn used_arm_dofs(robot: &RobotModel, demo: &HumanDemo) -> Vec<usize> {
    active_sides(demo)
        .into_iter()
        .flat_map(|s| robot.side(s).arm_dofs.clone())
        .collect()
}

/// A plan's commanded arm against the mapped true human arm and hand frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CommandedYardstick {
    /// MPJPE over shoulder, elbow, wrist and palm centre [m].
    pub mpjpe_m: Option<f64>,
    /// Mean elbow-plane angle [rad] over the samples where both arms are bent.
    pub elbow_plane_rad: Option<f64>,
    /// Mean angle between the commanded hand base and the true human hand frame [rad].
    pub quat_rad: Option<f64>,
}

/// The commanded arm of `plan` (its target at the tick nearest to each reference sample's
/// plan time, through forward kinematics) against the true human arm at the sample's
/// demonstration frame, mapped by [`yardstick::true_arm_map`]; the human's used arms only.
pub fn commanded_yardstick(
    plan: &RobotPlan,
    reference: &Reference,
    robot: &RobotModel,
    demo: &HumanDemo,
) -> CommandedYardstick {
    let none = CommandedYardstick {
        mpjpe_m: None,
        elbow_plane_rad: None,
        quat_rad: None,
    };
    let Some(map) = yardstick::true_arm_map(demo, robot) else {
        return none;
    };
    if plan.targets.is_empty() || plan.control_dt <= 0.0 {
        return none;
    }
    let sides = active_sides(demo);
    let mut pairs: Vec<(ArmPoints, ArmPoints)> = vec![];
    let mut angles = vec![];
    let mut quats = vec![];
    for (k, &tau) in reference.times.iter().enumerate() {
        let tick = ((tau / plan.control_dt).round() as usize).min(plan.targets.len() - 1);
        let poses = robot.kinematics.fk(&plan.targets[tick]);
        let Some(frame) = reference
            .demo_frames
            .get(k)
            .and_then(|&j| demo.frames.get(j))
        else {
            continue;
        };
        for &side in &sides {
            let c = robot.side(side);
            let Some(human) = yardstick::human_points(frame, &map, side) else {
                continue;
            };
            let rob = yardstick::robot_points(&poses, c);
            let plane = yardstick::robot_plane_points(&poses, c);
            if let Some(a) = yardstick::elbow_plane_angle(&plane, &human[..3]) {
                angles.push(a);
            }
            pairs.push((rob, human));
            let wrist = frame.wrists[side.index()].rotation;
            quats.push(quaternion_distance(&poses[c.hand_base].rotation, &wrist));
        }
    }
    CommandedYardstick {
        mpjpe_m: mpjpe(&pairs),
        elbow_plane_rad: mean(&angles),
        quat_rad: mean(&quats),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use baselines::{MethodInput, Retargeter};
    use std::sync::Arc;
    use tasks::fixture::TrialSetup;
    use tasks::perception::PerceptionConfig;

    /// The direct method's plan of fruit_place trial 0 (noise-free), with its demonstration.
    fn direct_plan() -> (Arc<RobotModel>, HumanDemo, baselines::MethodOutput) {
        let s = TrialSetup::new("fruit_place", 0, &PerceptionConfig::ideal()).unwrap();
        let out = baselines::direct::Direct
            .plan(&MethodInput::of(&s))
            .unwrap();
        (s.robot, s.human, out)
    }

    /// Turning the first shoulder joint of the used arm by δ for the whole plan swings the arm
    /// plane about that joint's axis by δ (the RM65's shoulder and elbow joints are parallel,
    /// so their plane's normal is perpendicular to joint 1's axis): the elbow-plane metric
    /// moves, by at most δ (triangle inequality on the sphere), and so does MPJPE.
    #[test]
    fn a_swung_arm_plane_moves_the_commanded_elbow_plane_metric() {
        let (robot, demo, out) = direct_plan();
        let base = commanded_yardstick(&out.plan, &out.reference, &robot, &demo);
        let (e0, m0) = (base.elbow_plane_rad.unwrap(), base.mpjpe_m.unwrap());
        let delta = 0.3;
        let mut swung = out.plan.clone();
        let j1: Vec<usize> = active_sides(&demo)
            .into_iter()
            .map(|s| robot.side(s).arm_dofs[0])
            .collect();
        for q in &mut swung.targets {
            for &d in &j1 {
                q[d] += delta;
            }
        }
        let moved = commanded_yardstick(&swung, &out.reference, &robot, &demo);
        let (e1, m1) = (moved.elbow_plane_rad.unwrap(), moved.mpjpe_m.unwrap());
        assert!((e1 - e0).abs() > 0.05, "elbow plane {e0} → {e1}");
        assert!((e1 - e0).abs() <= delta + 1e-9, "elbow plane {e0} → {e1}");
        assert!(m1 > m0 + 0.01, "MPJPE {m0} → {m1}");
        // The plans differ by δ per tick in joint space; the palm moves by centimetres.
        let (a, b) = ((&out.plan, &out.reference), (&swung, &out.reference));
        let d = joint_distance(a, b, &used_arm_dofs(&robot, &demo));
        assert!(!d.is_empty());
        assert!(
            d.iter()
                .all(|x| (x - delta * (j1.len() as f64).sqrt()).abs() < 1e-12)
        );
        let p = palm_distance(a, b, &robot, &active_sides(&demo));
        assert!(
            p.iter().all(|x| *x > 0.01),
            "{:?}",
            p.iter().copied().fold(f64::MAX, f64::min)
        );
        // The same plan against itself: no distance.
        let same = palm_distance(a, a, &robot, &active_sides(&demo));
        assert!(!same.is_empty() && same.iter().all(|x| *x == 0.0));
    }

    fn plan(targets: Vec<Vec<f64>>) -> RobotPlan {
        RobotPlan {
            grasps: vec![],
            control_dt: 0.01,
            targets,
            phases: vec![],
        }
    }

    fn reference(times: &[f64], frames: &[usize]) -> Reference {
        Reference {
            times: times.to_vec(),
            demo_frames: frames.to_vec(),
            ..Default::default()
        }
    }

    #[test]
    fn plans_are_compared_at_the_demonstration_frames_both_follow() {
        let a = plan(vec![
            vec![0.0, 0.0, 5.0],
            vec![0.3, 0.4, 5.0],
            vec![0.0, 1.0, 9.0],
        ]);
        // b follows the same frames one tick later (it starts later): compared frame by frame.
        let b = plan(vec![
            vec![7.0, 7.0, 7.0],
            vec![0.0, 0.0, 1.0],
            vec![0.0, 0.0, 1.0],
        ]);
        let ra = reference(&[0.0, 0.01, 0.02], &[4, 5, 6]);
        let rb = reference(&[0.01, 0.02, 0.02], &[4, 5, 6]);
        assert_eq!(
            frame_ticks(&b, &rb),
            BTreeMap::from([(4, 1), (5, 2), (6, 2)])
        );
        // Only dofs 0 and 1 count.
        assert_eq!(
            joint_distance((&a, &ra), (&b, &rb), &[0, 1]),
            [0.0, 0.5, 1.0]
        );
        assert_eq!(
            joint_distance((&a, &ra), (&a, &ra), &[0, 1, 2]),
            [0.0, 0.0, 0.0]
        );
        // Frames only one plan follows are left out; a plan without targets matches nothing.
        let rc = reference(&[0.0], &[6]);
        assert_eq!(joint_distance((&a, &ra), (&a, &rc), &[1]), [1.0]);
        assert!(joint_distance((&a, &ra), (&plan(vec![]), &ra), &[0]).is_empty());
    }
}
