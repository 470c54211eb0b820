//! Physics checks of the world and executor: joint tracking, a dropped box settling without
//! energy gain, bit-identical reruns, and the health monitor flagging broken scenes.

use nalgebra::{Isometry3, Vector3};
use scenes::config::PhysicsConfig;
use scenes::executor::{ExecOptions, HealthKind, RobotPlan, execute};
use scenes::objects::ObjectSpec;
use scenes::scenario::{Grasp, GraspScenario, drop_box, run_grasp};
use scenes::world::World;

/// Joints lag their targets by at most two control ticks of motion at the trajectory's peak
/// speed (a 16 Hz servo behind a 100 Hz target stream): bound = 2 · dt · peak speed [rad].
const LAG_TICKS: f64 = 2.0;

#[test]
fn every_joint_tracks_a_smooth_trajectory() {
    let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
    let robot = w.robot().clone();
    let q0 = robot.home_configuration();
    let dt = w.config().control_dt();
    let (lo, hi) = robot.kinematics.dof_limits();
    // 3 s of sinusoids: 0.25 rad on arm joints (towards the middle of their range), the whole
    // hand range on the actuators at 0.5 Hz.
    let n = (3.0 / dt) as usize;
    let targets: Vec<Vec<f64>> = (0..n)
        .map(|k| {
            let t = k as f64 * dt;
            let s = (std::f64::consts::PI * t).sin().powi(2); // 0 → 1 → 0 smoothly, 0.5 Hz
            (0..q0.len())
                .map(|d| {
                    let mid = 0.5 * (lo[d] + hi[d]);
                    match robot.dof_group(d) {
                        scenes::robot::DofGroup::Hand(_) => lo[d] + (hi[d] - lo[d]) * 0.4 * s,
                        _ => q0[d] + 0.25 * s * (mid - q0[d]).signum(),
                    }
                })
                .collect()
        })
        .collect();
    let plan = RobotPlan {
        control_dt: dt,
        targets,
        phases: vec![],
    };
    let log = execute(
        &mut w,
        &plan,
        &ExecOptions {
            record_every: 1,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(log.health.is_none(), "{:?}", log.health);
    let (mut arm_err, mut hand_err) = (0.0f64, 0.0f64);
    let mut worst = vec![0.0f64; q0.len()];
    for f in &log.frames[1..] {
        for d in 0..q0.len() {
            let e = (f.measured[d] - f.commanded[d]).abs();
            worst[d] = worst[d].max(e);
            match robot.dof_group(d) {
                scenes::robot::DofGroup::Hand(_) => hand_err = hand_err.max(e),
                _ => arm_err = arm_err.max(e),
            }
        }
    }
    eprintln!(
        "per-dof worst {:?}",
        worst
            .iter()
            .map(|v| (v * 1e3).round() / 1e3)
            .collect::<Vec<_>>()
    );
    // Peak speeds of the sin² profiles: amplitude · π.
    let arm_bound = LAG_TICKS * dt * 0.25 * std::f64::consts::PI;
    let hand_bound = LAG_TICKS * dt * 0.4 * 1.47 * std::f64::consts::PI;
    assert!(
        arm_err < arm_bound,
        "arm tracking error {arm_err} rad > {arm_bound}"
    );
    assert!(
        hand_err < hand_bound,
        "hand tracking error {hand_err} rad > {hand_bound}"
    );
    eprintln!("max tracking error: arm {arm_err:.5} rad, hand {hand_err:.5} rad");
}

#[test]
fn dropped_box_settles_without_energy_gain() {
    let samples = drop_box(PhysicsConfig::default(), 0.05, 1.5).unwrap();
    // Energy never rises (beyond solver noise of 1 mJ) from one control tick to the next.
    for w in samples.windows(2) {
        assert!(
            w[1].2 <= w[0].2 + 1e-3,
            "energy rose from {} to {} J at t = {:.2} s",
            w[0].2,
            w[1].2,
            w[1].0
        );
    }
    // At rest within 1 s of release, and no jitter afterwards.
    let after: Vec<_> = samples.iter().filter(|s| s.0 >= 1.0).collect();
    assert!(!after.is_empty());
    for s in after {
        assert!(
            s.1 < 1e-3,
            "box still moving at {:.4} m/s at t = {:.2} s",
            s.1,
            s.0
        );
    }
}

#[test]
fn reruns_are_bit_identical() {
    let a = run_grasp(&GraspScenario::new(Grasp::Power)).unwrap();
    let b = run_grasp(&GraspScenario::new(Grasp::Power)).unwrap();
    let (fa, fb) = (a.log.frames.last().unwrap(), b.log.frames.last().unwrap());
    assert_eq!(a.log.frames.len(), b.log.frames.len());
    for (x, y) in fa.objects.iter().zip(&fb.objects) {
        assert_eq!(
            x.translation.vector.as_slice(),
            y.translation.vector.as_slice()
        );
        assert_eq!(x.rotation.coords.as_slice(), y.rotation.coords.as_slice());
    }
    assert_eq!(fa.measured, fb.measured);
}

fn idle_plan(w: &World, seconds: f64) -> RobotPlan {
    let q = w.configuration();
    let dt = w.config().control_dt();
    RobotPlan {
        control_dt: dt,
        targets: vec![q; (seconds / dt) as usize],
        phases: vec![],
    }
}

#[test]
fn health_monitor_flags_an_object_buried_in_the_table() {
    let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
    // A box spawned 4 cm deep into the table top: the solver's depenetration is violent.
    w.add_object(ObjectSpec::cuboid(
        "buried",
        [0.05, 0.05, 0.05],
        0.2,
        0.8,
        Isometry3::translation(0.5, 0.2, 0.01),
    ))
    .unwrap();
    let plan = idle_plan(&w, 0.5);
    let log = execute(&mut w, &plan, &ExecOptions::default()).unwrap();
    let h = log.health.expect("flagged");
    assert!(
        matches!(h.kind, HealthKind::Penetration | HealthKind::EnergySpike),
        "{h:?}"
    );
}

#[test]
fn health_monitor_flags_an_energy_spike() {
    let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
    let mut spec = ObjectSpec::cuboid(
        "thrown",
        [0.02, 0.02, 0.02],
        0.1,
        0.8,
        Isometry3::translation(0.5, 0.3, 0.2),
    );
    spec.linear_velocity = Vector3::new(0.0, 0.0, 12.0);
    w.add_object(spec).unwrap();
    let plan = idle_plan(&w, 0.2);
    let log = execute(&mut w, &plan, &ExecOptions::default()).unwrap();
    assert_eq!(log.health.expect("flagged").kind, HealthKind::EnergySpike);
}

#[test]
fn health_monitor_flags_a_joint_velocity_spike() {
    // A 3 kg block dropped 25 cm onto the open right hand whacks the fingers far beyond any
    // speed their actuators can produce.
    let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
    let robot = w.robot().clone();
    let tip = w.link_pose(robot.right.fingertips[2]).translation.vector;
    w.add_object(ObjectSpec::cuboid(
        "anvil",
        [0.03, 0.03, 0.03],
        3.0,
        0.8,
        Isometry3::translation(tip.x - 0.02, tip.y, tip.z + 0.25),
    ))
    .unwrap();
    let plan = idle_plan(&w, 0.5);
    let log = execute(&mut w, &plan, &ExecOptions::default()).unwrap();
    let h = log.health.expect("flagged");
    assert_eq!(h.kind, HealthKind::JointVelocitySpike, "{h:?}");
}

#[test]
fn healthy_idle_scene_is_not_flagged() {
    let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
    w.add_object(ObjectSpec::cuboid(
        "box",
        [0.03, 0.03, 0.03],
        0.15,
        0.8,
        Isometry3::translation(0.5, 0.2, 0.03),
    ))
    .unwrap();
    let plan = idle_plan(&w, 1.0);
    let log = execute(&mut w, &plan, &ExecOptions::default()).unwrap();
    assert!(log.health.is_none(), "{:?}", log.health);
}

#[test]
fn malformed_plans_are_rejected_with_the_tick_and_joint() {
    let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
    let mut plan = idle_plan(&w, 0.1);
    plan.targets[3][7] = f64::NAN;
    let e = execute(&mut w, &plan, &ExecOptions::default())
        .unwrap_err()
        .to_string();
    let name = w.robot().kinematics.dof_joint(7).name.clone();
    assert!(e.contains("tick 3") && e.contains(&name), "{e}");
    plan.targets[3].pop();
    let e = execute(&mut w, &plan, &ExecOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("tick 3") && e.contains("expected 24"), "{e}");
}

#[test]
fn rays_hit_the_table_and_objects_at_the_right_distance() {
    let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
    let id = w
        .add_object(ObjectSpec::cuboid(
            "box",
            [0.03, 0.03, 0.05],
            0.15,
            0.8,
            Isometry3::translation(0.6, 0.3, 0.05),
        ))
        .unwrap();
    w.step();
    let down = Vector3::new(0.0, 0.0, -1.0);
    let hit = w
        .cast_ray(&nalgebra::Point3::new(0.6, -0.4, 0.5), &down, 2.0)
        .expect("table");
    assert_eq!(hit.tag, scenes::world::Tag::Table);
    assert!((hit.distance - 0.5).abs() < 1e-4, "{hit:?}");
    let hit = w
        .cast_ray(&nalgebra::Point3::new(0.6, 0.3, 0.5), &down, 2.0)
        .expect("box");
    assert_eq!(hit.tag, scenes::world::Tag::Object(id));
    assert!((hit.distance - 0.4).abs() < 2e-3, "{hit:?}");
    assert!(
        w.cast_ray(&nalgebra::Point3::new(0.6, 0.3, 0.5), &-down, 2.0)
            .is_none()
    );
}

#[test]
fn a_held_box_is_in_contact_with_the_fingers() {
    let o = run_grasp(&GraspScenario::new(Grasp::Power)).unwrap();
    let robot = scenes::robot::RobotModel::project_default();
    // Mid-carry: the box touches right-hand links only, with positive normal impulses.
    let f = &o.log.frames[o.log.frames.len() * 6 / 10];
    let hand = robot.right.hand_base;
    let touching: Vec<_> = f
        .contacts
        .iter()
        .filter(|c| robot.kinematics.is_ancestor(hand, c.link))
        .collect();
    assert!(touching.len() >= 3, "{:?}", f.contacts);
    assert!(
        touching
            .iter()
            .all(|c| c.normal_impulse > 0.0 && c.penetration < 0.005)
    );
}
