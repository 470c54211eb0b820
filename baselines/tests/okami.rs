//! OKAMI-style baseline: the start-anchored similarity warp, the outlier replacement, the
//! finger re-mapping, the segmentation of a real demonstration, and whole-plan properties
//! (deterministic, within joint limits and rated speeds, a consistent reference).

use baselines::okami::{Okami, Warp, remap, replace_outliers, warp_trajectory};
use baselines::segment::{StepKind, segment};
use baselines::{MethodInput, Retargeter};
use nalgebra::{Isometry3, UnitQuaternion, Vector3};
use tasks::fixture::TrialSetup;
use tasks::perception::PerceptionConfig;

/// A curved palm path with turning orientation.
fn path() -> Vec<Isometry3<f64>> {
    (0..=40)
        .map(|i| {
            let s = i as f64 / 40.0;
            Isometry3::new(
                Vector3::new(
                    0.3 * s,
                    0.1 * (std::f64::consts::PI * s).sin(),
                    0.05 * s * s,
                ),
                Vector3::new(0.0, 0.3 * s, 0.8 * s),
            )
        })
        .collect()
}

#[test]
fn warp_maps_start_to_start_end_to_target_and_keeps_the_shape_up_to_similarity() {
    let p = path();
    let start = Isometry3::new(Vector3::new(0.4, -0.2, 0.2), Vector3::new(0.1, 0.2, -0.3));
    let goal = Isometry3::new(Vector3::new(0.55, 0.1, 0.05), Vector3::new(-0.4, 0.1, 1.0));
    let w = warp_trajectory(&p, &start, Warp::ToTarget(goal));
    assert_eq!(w.len(), p.len());
    let (w0, wn) = (w[0], w[w.len() - 1]);
    assert!((w0.translation.vector - start.translation.vector).norm() < 1e-12);
    assert!(w0.rotation.angle_to(&start.rotation) < 1e-9);
    assert!((wn.translation.vector - goal.translation.vector).norm() < 1e-12);
    assert!(wn.rotation.angle_to(&goal.rotation) < 1e-9);
    // Similarity: every pairwise distance scales by the chord ratio ...
    let s = (goal.translation.vector - start.translation.vector).norm()
        / (p[40].translation.vector - p[0].translation.vector).norm();
    for i in (0..p.len()).step_by(7) {
        for j in (0..p.len()).step_by(5) {
            let dp = (p[i].translation.vector - p[j].translation.vector).norm();
            let dw = (w[i].translation.vector - w[j].translation.vector).norm();
            assert!((dw - s * dp).abs() < 1e-12, "{i} {j}: {dw} vs {}", s * dp);
        }
    }
    // ... and angles between offsets are kept (a rotation, not a reflection: a triple
    // product keeps its sign).
    let off = |v: &[Isometry3<f64>], i: usize| v[i].translation.vector - v[0].translation.vector;
    let tp = |v: &[Isometry3<f64>]| off(v, 10).cross(&off(v, 20)).dot(&off(v, 30));
    assert!((tp(&w) - s.powi(3) * tp(&p)).abs() < 1e-12);
}

#[test]
fn orientation_corrections_blend_from_start_to_end() {
    let p = path();
    let start = Isometry3::new(Vector3::zeros(), Vector3::new(0.0, 0.0, 0.5));
    let goal = Isometry3::new(Vector3::new(0.2, 0.0, 0.0), Vector3::new(0.0, 0.6, 0.0));
    let w = warp_trajectory(&p, &start, Warp::ToTarget(goal));
    let c0 = start.rotation * p[0].rotation.inverse();
    let cn = goal.rotation * p[40].rotation.inverse();
    let mid = c0.slerp(&cn, 0.5) * p[20].rotation;
    assert!(w[20].rotation.angle_to(&mid) < 1e-9);
}

#[test]
fn translate_keeps_offsets() {
    let p = path();
    let start = Isometry3::new(Vector3::new(0.4, -0.2, 0.2), Vector3::zeros());
    let w = warp_trajectory(&p, &start, Warp::Translate);
    let c0: UnitQuaternion<f64> = start.rotation * p[0].rotation.inverse();
    for i in 0..p.len() {
        let d = p[i].translation.vector - p[0].translation.vector;
        assert!((w[i].translation.vector - start.translation.vector - d).norm() < 1e-12);
        assert!(w[i].rotation.angle_to(&(c0 * p[i].rotation)) < 1e-9);
    }
}

#[test]
fn outliers_are_replaced_by_interpolation_between_inliers() {
    let mut p: Vec<Isometry3<f64>> = (0..30)
        .map(|i| Isometry3::translation(0.01 * i as f64, 0.0, 0.0))
        .collect();
    let clean = p.clone();
    replace_outliers(&mut p);
    assert_eq!(p, clean, "a smooth path is unchanged");
    p[15] = Isometry3::translation(0.15, 0.3, 0.0);
    replace_outliers(&mut p);
    for (a, b) in p.iter().zip(&clean) {
        assert!((a.translation.vector - b.translation.vector).norm() < 1e-12);
    }
}

#[test]
fn remap_stretches_the_band_and_clips() {
    // Index proximal (actuator 2): band 17–35° (+10° offset) onto 0–75°.
    let lo = 0.0;
    let hi = 1.47;
    assert_eq!(remap(2, 0.0, lo, hi), 0.0);
    let mid = ((17.0 + 35.0) / 2.0 - 10.0f64).to_radians();
    assert!((remap(2, mid, lo, hi) - 37.5f64.to_radians()).abs() < 1e-12);
    assert!((remap(2, 1.0, lo, hi) - 75f64.to_radians()).abs() < 1e-12);
}

/// Trial `trial` of the task as `objr run` sets it up, at the default perception.
fn observed(task_id: &str, trial: u64) -> TrialSetup {
    TrialSetup::new(task_id, trial, &PerceptionConfig::default()).unwrap()
}

#[test]
fn a_pick_and_place_demo_segments_into_reach_manipulation_release() {
    let s = observed("fruit_place", 0);
    let od = &s.demo;
    let seg = segment(od);
    let right: Vec<StepKind> = seg.steps[1].iter().map(|s| s.kind).collect();
    assert_eq!(
        right,
        [StepKind::Reach, StepKind::Manipulation, StepKind::Release],
        "{:?}",
        seg.steps[1]
    );
    let manip = &seg.steps[1][1];
    let mango = od.object_index("mango").unwrap();
    let basket = od.object_index("fruit_basket").unwrap();
    assert_eq!(manip.object, Some(mango));
    assert!(manip.moved);
    assert_eq!(manip.reference, Some(basket));
    // The left hand does nothing.
    assert!(seg.steps[0].iter().all(|s| !s.moving));
}

#[test]
fn okami_plans_are_deterministic_within_limits_and_rated_speeds() {
    let s = observed("fruit_place", 0);
    let robot = &s.robot;
    let input = MethodInput::of(&s);
    let a = Okami::default().plan(&input).unwrap();
    let b = Okami::default().plan(&input).unwrap();
    assert_eq!(a, b);
    a.reference.validate().unwrap();
    // The plan reports its IK residuals: one per palm target it followed, not all exact.
    let ik = a.ik.expect("OKAMI reports its IK residual");
    assert!(
        ik.targets > 0 && ik.position_m > 0.0 && ik.rotation_rad.is_finite(),
        "{ik:?}"
    );
    let (lo, hi) = robot.kinematics.dof_limits();
    let mut prev = robot.home_configuration();
    for t in &a.plan.targets {
        for d in 0..robot.ndof() {
            assert!(
                t[d] >= lo[d] - 1e-9 && t[d] <= hi[d] + 1e-9,
                "dof {d} out of limits"
            );
            let v = robot.kinematics.dof_joint(d).velocity;
            assert!(
                (t[d] - prev[d]).abs() / input.control_dt <= v + 1e-6,
                "dof {d} too fast"
            );
        }
        prev = t.clone();
    }
    // The reference is the path the plan follows: the planned hand base at each sample's
    // plan time is near the reference wrist (the IK's residual only).
    let c = robot.side(scenes::description::Side::Right);
    let mut worst: f64 = 0.0;
    let mut sum = 0.0;
    for (k, t) in a.reference.times.iter().enumerate() {
        let tick = ((t / input.control_dt).round() as usize).min(a.plan.targets.len() - 1);
        let base = robot.link_pose(&a.plan.targets[tick], c.hand_base);
        let d = (base.translation.vector - a.reference.wrists[1][k].translation.vector).norm();
        worst = worst.max(d);
        sum += d;
    }
    let mean = sum / a.reference.times.len() as f64;
    assert!(
        mean < 0.03,
        "reference wrist {mean} m from the planned hand base on average"
    );
    // At most the safety stop's palm distance plus the wrist's lever (0.11 m) × 0.4 rad.
    assert!(
        worst < baselines::priority_ik::SAFETY_STOP + 0.05,
        "reference wrist {worst} m from the planned hand base"
    );
    // The ablation switches the re-mapping off (a different plan).
    let mut no_remap = Okami::default();
    no_remap.set_switches(&["no-remap"]).unwrap();
    let c = no_remap.plan(&input).unwrap();
    assert_ne!(a.plan, c.plan);
}
