//! ObjRetarget's solver costs (single thread, `cargo bench -p baselines`): one frame of the
//! polytope-cluster hand solve and of the vector hand retargeting (target ≤ 0.5 ms), and the
//! refinement of a 300-frame (10 s at 30 Hz) arm trajectory (target ≤ 20 ms).

use baselines::objretarget::arm::{ArmKinematics, RefineProblem, plane_weights};
use baselines::objretarget::polytope::{ADJACENT, PolytopeProblem, Tetrahedron};
use baselines::solver::{LmOptions, Smoothing, minimize_dense, minimize_trajectory};
use baselines::vector_hand::{HandKinematics, HandPoint, VectorHand, VectorHandConfig};
use nalgebra::{Isometry3, Point3, Vector3};
use scenes::description::Side;
use scenes::robot::RobotModel;

fn main() {
    divan::main();
}

fn tetrahedra(r: &RobotModel, hand: &HandKinematics, q: &[f64]) -> Vec<Tetrahedron> {
    let poses = hand.poses(r, q);
    (0..5)
        .map(|f| {
            let tip = hand.point(&poses, HandPoint::Tip(f));
            Tetrahedron {
                finger: f,
                human: [
                    hand.point(&poses, HandPoint::PalmCenter),
                    tip,
                    hand.point(&poses, HandPoint::Tip(ADJACENT[f])),
                    tip + Vector3::new(0.01, 0.0, 0.0),
                ],
            }
        })
        .collect()
}

/// Five contacting fingers, warm-started 0.1 rad from the demonstrated grasp (a frame in
/// the middle of a contact event).
#[divan::bench]
fn polytope_hand_frame(b: divan::Bencher) {
    let r = RobotModel::project_default();
    let hand = HandKinematics::new(&r, Side::Right);
    let tets = tetrahedra(&r, &hand, &[0.9, 0.35, 0.7, 0.8, 0.6, 1.0]);
    let start = [0.8, 0.25, 0.8, 0.7, 0.7, 0.9];
    let opts = baselines::objretarget::config::ObjRetargetConfig::default().hand_options;
    b.bench(|| {
        let mut p = PolytopeProblem {
            robot: &r,
            hand: &hand,
            tetrahedra: &tets,
            finger_weights: [1.0; 5],
            lambda_pose: 1.0,
            lambda_previous: 4e-3,
            previous: &start,
        };
        minimize_dense(&mut p, &start, &hand.lower, &hand.upper, &opts)
    });
}

/// The vector retargeting of a human hand closing on an object, from the previous frame.
#[divan::bench]
fn vector_hand_frame(b: divan::Bencher) {
    let r = RobotModel::project_default();
    let v = VectorHand::new(&r, VectorHandConfig::default());
    let mut pose = scenes::human::HandPose::open();
    for f in &mut pose.fingers {
        f.mcp = 0.8;
        f.pip = 0.9;
    }
    let kp = scenes::human::HandModel::new(Side::Right, 1.0)
        .world_keypoints(&Isometry3::identity(), &pose);
    let prev = [0.3, 0.2, 0.6, 0.6, 0.6, 0.6];
    b.bench(|| v.solve(&r, Side::Right, &kp, &prev));
}

/// 300 frames × 6 joints: the reference is the FK of a smooth joint trajectory, the start
/// that trajectory plus a 0.05 rad offset; arm-plane term on at full weight.
#[divan::bench(sample_count = 20)]
fn arm_refinement_300_frames(b: divan::Bencher) {
    let r = RobotModel::project_default();
    let side = Side::Right;
    let arm = ArmKinematics::new(&r, side);
    let home = r.home_configuration();
    let c = r.side(side);
    let n = 300;
    let truth: Vec<Vec<f64>> = (0..n)
        .map(|k| {
            let t = k as f64 / 30.0;
            arm.dofs
                .iter()
                .enumerate()
                .map(|(i, &d)| home[d] + 0.3 * (0.5 * t + i as f64).sin() * 0.5)
                .collect()
        })
        .collect();
    let reference: Vec<Isometry3<f64>> = truth
        .iter()
        .map(|q| arm.base_pose(&arm.poses(&r, &home, q)))
        .collect();
    let shoulder = Point3::from(r.link_position(&home, c.shoulder));
    let plane = plane_weights(&reference, &shoulder, &vec![f64::INFINITY; n], 1.0 / 30.0);
    let x0: Vec<f64> = truth.iter().flatten().map(|v| v + 0.05).collect();
    let cfg = baselines::objretarget::config::ObjRetargetConfig::default();
    let smoothing = Smoothing {
        velocity: cfg.lambda_s,
        acceleration: 0.0,
        dof_weights: vec![],
    };
    let opts: LmOptions = cfg.trajectory_options;
    b.bench(|| {
        let p = RefineProblem {
            robot: &r,
            arm: &arm,
            template: &home,
            reference: &reference,
            plane: &plane,
            lambda_r: cfg.lambda_r,
            lambda_p: cfg.lambda_p,
            lambda_table: cfg.lambda_table,
            table_margin: cfg.table_margin,
        };
        minimize_trajectory(&p, &smoothing, &x0, &arm.lower, &arm.upper, &opts)
    });
}
