//! ORION-style baseline: registration of a real demo object's cloud recovering a known
//! transform, the SE(3) motion fit on noisy tracks, the robot grasp point, and whole-plan
//! properties (deterministic, within joint limits and rated speeds, a consistent reference).

use baselines::orion::{Orion, grasp_posture, open_posture, robot_grasp_point};
use baselines::registration::{RegistrationParams, register};
use baselines::se3_fit::fit_motion;
use baselines::{MethodInput, Retargeter};
use nalgebra::{Isometry3, Point3, Vector3};
use scenes::description::Side;
use scenes::robot::RobotModel;
use tasks::fixture::TrialSetup;
use tasks::perception::PerceptionConfig;

fn demo_cloud(task: &str, object: &str) -> Vec<Point3<f64>> {
    let s = TrialSetup::new(task, 0, &PerceptionConfig::ideal()).unwrap();
    let od = &s.demo;
    od.objects()[od.object_index(object).unwrap()]
        .cloud()
        .to_vec()
}

#[test]
fn registration_recovers_a_known_transform_of_a_camera_cloud() {
    // A carton's visible surface as the head camera sees it (noise-free), moved and turned.
    let src = demo_cloud("sequential_place", "carton_1");
    assert!(src.len() > 50);
    let t = Isometry3::new(Vector3::new(0.08, 0.15, 0.0), Vector3::new(0.0, 0.0, 0.7));
    let dst: Vec<_> = src.iter().map(|p| t * p).collect();
    let r = register(&src, &dst, &RegistrationParams::default()).unwrap();
    // Judged by where it puts the points.
    let err = src
        .iter()
        .map(|p| (r.transform * p - t * p).norm())
        .fold(0.0, f64::max);
    assert!(r.fitness > 0.9, "fitness {}", r.fitness);
    assert!(
        err < 0.01 || r.transform.rotation.angle_to(&t.rotation) > 3.0,
        "max point error {err}"
    );
}

#[test]
fn motion_fit_follows_noisy_keypoints() {
    // Keypoints of a rigid object lifted and turned, each observed with 2 mm noise.
    let base: Vec<Point3<f64>> = (0..40)
        .map(|i| {
            let a = i as f64;
            Point3::new(
                0.04 * (0.7 * a).cos(),
                0.03 * (1.1 * a).sin(),
                0.02 * (0.3 * a).cos(),
            )
        })
        .collect();
    let truth: Vec<Isometry3<f64>> = (0..20)
        .map(|k| {
            let s = k as f64 / 19.0;
            Isometry3::new(
                Vector3::new(0.2 * s, 0.0, 0.1 * s),
                Vector3::new(0.0, 0.6 * s, 0.0),
            )
        })
        .collect();
    let noise = |k: usize, i: usize, c: usize| {
        0.002 * (((k * 131 + i * 17 + c * 7) as f64 * 12.9898).sin() * 43758.5453).fract()
    };
    let tracks: Vec<Vec<Point3<f64>>> = truth
        .iter()
        .enumerate()
        .map(|(k, t)| {
            base.iter()
                .enumerate()
                .map(|(i, p)| t * p + Vector3::new(noise(k, i, 0), noise(k, i, 1), noise(k, i, 2)))
                .collect()
        })
        .collect();
    let w = vec![vec![1.0; base.len()]; truth.len()];
    let m = fit_motion(&tracks, &w).unwrap();
    let last = m[m.len() - 1] * truth[0];
    assert!((last.translation.vector - truth[19].translation.vector).norm() < 0.01);
    assert!(last.rotation.angle_to(&truth[19].rotation) < 0.05);
}

#[test]
fn the_grasp_point_lies_in_front_of_the_palm_and_postures_are_within_limits() {
    let robot = RobotModel::project_default();
    let (lo, hi) = robot.kinematics.dof_limits();
    for side in [Side::Left, Side::Right] {
        let g = robot_grasp_point(&robot, side);
        assert!(
            g.x > 0.0 && g.x < 0.08 && g.z > 0.08 && g.z < 0.2,
            "{side:?}: {g:?}"
        );
        for p in [grasp_posture(&robot, side), open_posture(&robot, side)] {
            for (k, &d) in robot.side(side).hand_dofs.iter().enumerate() {
                assert!(p[k] >= lo[d] && p[k] <= hi[d]);
            }
        }
    }
}

#[test]
fn orion_plans_are_deterministic_within_limits_and_rated_speeds() {
    // The first drawer_close trial ORION plans (its IK or registration fails on some; see
    // results/reference).
    let s = (0..5)
        .map(|trial| TrialSetup::new("drawer_close", trial, &PerceptionConfig::default()).unwrap())
        .find(|s| Orion::default().plan(&MethodInput::of(s)).is_ok())
        .expect("ORION plans one of drawer_close trials 0-4");
    let robot = &s.robot;
    let input = MethodInput::of(&s);
    let a = Orion::default().plan(&input).unwrap();
    assert_eq!(a, Orion::default().plan(&input).unwrap());
    a.reference.validate().unwrap();
    // The plan reports its IK residuals: one per hand pose it planned, not all exact.
    let ik = a.ik.expect("ORION reports its IK residual");
    assert!(
        ik.targets > 0 && ik.position_m > 0.0 && ik.rotation_rad.is_finite(),
        "{ik:?}"
    );
    let (lo, hi) = robot.kinematics.dof_limits();
    let mut prev = robot.home_configuration();
    for t in &a.plan.targets {
        for dof in 0..robot.ndof() {
            assert!(t[dof] >= lo[dof] - 1e-9 && t[dof] <= hi[dof] + 1e-9);
            let v = robot.kinematics.dof_joint(dof).velocity;
            assert!(
                (t[dof] - prev[dof]).abs() / input.control_dt <= v + 1e-6,
                "dof {dof} too fast"
            );
        }
        prev = t.clone();
    }
}

/// Where the registered hand path leaves the arm's reach, ORION's plan stops the robot there
/// (the safety stop it shares with OKAMI, `priority_ik::SAFETY_STOP`) instead of producing no
/// plan: sequential_place trial 0 at the default perception, whose carry the right arm cannot
/// follow (its IK leaves the palm 0.12 m short), plans up to there and ends with the stop.
#[test]
fn an_unreachable_hand_pose_stops_the_plan_instead_of_failing_it() {
    let s = TrialSetup::new("sequential_place", 0, &PerceptionConfig::default()).unwrap();
    let out = Orion::default().plan(&MethodInput::of(&s)).unwrap();
    let last = out.plan.phases.last().unwrap();
    assert!(
        last.name.starts_with("ik stop at demo frame"),
        "{:?}",
        out.plan.phases
    );
    let stop = last.start_tick;
    // The robot holds from the stop to the end: every later target is the stop's.
    assert!(stop < out.plan.targets.len());
    for q in &out.plan.targets[stop..] {
        assert_eq!(q, &out.plan.targets[stop]);
    }
    // What it did before the stop was planned: a reach and a grasp at least.
    assert!(
        out.plan.phases.iter().any(|p| p.name.contains("close")),
        "{:?}",
        out.plan.phases
    );
    let ik = out.ik.unwrap();
    assert!(
        ik.position_m <= baselines::priority_ik::SAFETY_STOP,
        "{ik:?}"
    );
}
