//! The six tasks end to end: layouts are seeded and stable, the staged predicates judge the
//! simulated state (an idle robot scores nothing, an object released mid-air fails, an open
//! drawer fails its stage, a knocked-over bottle fails), and the oracle's runs are
//! bit-identical. The oracle's success over 20 layouts per task is a CLI measurement
//! (docs/oracle.md), not a test.

use nalgebra::{Isometry3, Point3, Vector3};
use scenes::config::PhysicsConfig;
use scenes::robot::RobotModel;
use std::sync::Arc;
use tasks::success::FailureLabel;
use tasks::task::{self, Step, Task};

fn robot() -> Arc<RobotModel> {
    Arc::new(RobotModel::project_default())
}

#[test]
fn every_task_has_a_stable_seeded_layout() {
    let r = robot();
    assert_eq!(
        tasks::registry::ids(),
        [
            "sequential_place",
            "soft_place",
            "drawer_close",
            "fruit_place",
            "pour_water",
            "bimanual_place"
        ]
    );
    for t in tasks::registry::all() {
        let a = t.sample_layout(&r, 3).unwrap();
        let b = t.sample_layout(&r, 3).unwrap();
        let c = t.sample_layout(&r, 4).unwrap();
        assert_eq!(a, b, "{}: same trial, same layout", t.id());
        assert_ne!(
            a.placements,
            c.placements,
            "{}: another trial differs",
            t.id()
        );
        assert_eq!(a.seed, tasks::layout::trial_seed(t.id(), 3));
        // Nothing overlaps (the open drawer's footprint is the cabinet's own, in front of it).
        for (i, p) in a.placements.iter().enumerate() {
            for q in &a.placements[i + 1..] {
                if p.name == "cabinet" && q.name == "open_drawer" {
                    continue;
                }
                let d = (p.pose.translation.vector - q.pose.translation.vector)
                    .xy()
                    .norm();
                assert!(
                    d >= p.radius + q.radius,
                    "{}: {} overlaps {}",
                    t.id(),
                    p.name,
                    q.name
                );
            }
        }
        assert!(tasks::registry::by_id(t.id()).is_some());
    }
    assert!(tasks::registry::by_id("juggling").is_none());
}

/// An idle robot leaves every task undone: no stage that needs the robot succeeds.
#[test]
fn an_idle_robot_scores_nothing() {
    let r = robot();
    let physics = PhysicsConfig::default();
    for t in tasks::registry::all() {
        let layout = t.sample_layout(&r, 0).unwrap();
        let mut scene = t.build(r.clone(), physics.clone(), &layout).unwrap();
        let plan = task::idle_plan(&r, physics.control_dt(), 1.0);
        let log = task::play(t.as_ref(), &mut scene, &plan).unwrap();
        let o = t.evaluate(&scene, &log);
        assert!(log.health.is_none(), "{}: {:?}", t.id(), log.health);
        assert!(!o.success, "{}: idle robot succeeded", t.id());
        assert!(
            !o.stages[0].success,
            "{}: idle robot passed '{}'",
            t.id(),
            o.stages[0].name
        );
        let label = o.failure.unwrap();
        assert!(
            matches!(label, FailureLabel::MissedGrasp | FailureLabel::Spilled),
            "{}: idle robot labelled {label:?}",
            t.id()
        );
    }
}

/// Each role's true pose (what the oracle and the demo frames read) lies at that role's
/// bodies, not at another object's (soft_place once gave the toy's pose for the basket).
#[test]
fn true_poses_belong_to_their_roles() {
    let r = robot();
    for t in tasks::registry::all() {
        let layout = t.sample_layout(&r, 0).unwrap();
        let scene = t
            .build(r.clone(), PhysicsConfig::default(), &layout)
            .unwrap();
        for (role, bodies) in &scene.roles {
            if role == "water" || role == "distractors" {
                continue;
            }
            let p = t
                .true_pose(&scene.roles, &scene.layout, &scene.world, role)
                .translation
                .vector;
            // Within 10 cm of one of its bodies (the toy's frame is its lattice's bottom
            // centre, a few cm from its balls; single-body roles are at their body).
            let near = bodies
                .iter()
                .any(|&b| (scene.world.object_pose(b).translation.vector - p).norm() < 0.10);
            assert!(
                near,
                "{} {role}: true pose {p:?} is away from its bodies",
                t.id()
            );
        }
    }
}

/// The mango let go 15 cm above the table next to its start, instead of in the basket,
/// falls: the task fails as dropped (the oracle's own run of this layout succeeds; see
/// `the_oracle_is_deterministic_and_solves_fruit_place`).
#[test]
fn releasing_the_mango_mid_air_fails() {
    let t = tasks::registry::by_id("fruit_place").unwrap();
    let run = task::run_oracle_with(t.as_ref(), 0, &PhysicsConfig::default(), |steps| {
        steps
            .into_iter()
            .map(|s| match s {
                Step::Carry {
                    hand, object, to, ..
                } => Step::Carry {
                    hand,
                    object,
                    // Back over the table near the start, 15 cm up.
                    to: Isometry3::from_parts(
                        (to.translation.vector + Vector3::new(-0.05, -0.18, 0.15)).into(),
                        to.rotation,
                    ),
                    lift: 0.0,
                    slack: 0.0,
                },
                s => s,
            })
            .collect()
    })
    .unwrap();
    assert!(!run.outcome.success);
    assert_eq!(run.outcome.failure, Some(FailureLabel::Dropped), "{run:?}");
}

fn drawer_scene(opening: f64) -> (Box<dyn Task>, task::TaskScene) {
    let r = robot();
    let t = tasks::registry::by_id("drawer_close").unwrap();
    let mut layout = t.sample_layout(&r, 1).unwrap();
    layout.params.insert("drawer_opening".into(), opening);
    let scene = t.build(r, PhysicsConfig::default(), &layout).unwrap();
    (t, scene)
}

/// The drawer scene with a medicine box lying in the drawer (put there by the test, not by a
/// robot); the predicates look for the role's object, so the role points at the new box.
fn drawer_with_box(opening: f64) -> (Box<dyn Task>, task::TaskScene) {
    let (t, mut scene) = drawer_scene(opening);
    let d = scene.object("drawer");
    let drawer = scene.world.object_pose(d);
    let spot = drawer * Point3::new(-0.05, 0.0, 0.01);
    scene
        .world
        .add_object(scenes::library::medicine_box(Isometry3::from_parts(
            spot.coords.into(),
            drawer.rotation,
        )))
        .unwrap();
    let b = scene.world.num_objects() - 1;
    scene.roles.insert("medicine_box".into(), vec![b]);
    scene.world.step();
    (t, scene)
}

/// A medicine box lying in the drawer (put there by the test, not by a robot): with the drawer
/// left open stage 2 fails as not closed; with the drawer shut both stages pass.
#[test]
fn an_open_drawer_fails_stage_two() {
    for (opening, closed) in [(0.15, false), (0.0, true)] {
        let (t, mut scene) = drawer_with_box(opening);
        let r = scene.world.robot().clone();
        let plan = task::idle_plan(&r, scene.world.config().control_dt(), 1.0);
        let log = task::play(t.as_ref(), &mut scene, &plan).unwrap();
        let o = t.evaluate(&scene, &log);
        assert!(o.stages[0].success, "box in drawer: {o:?}");
        assert_eq!(o.stages[1].success, closed, "opening {opening}: {o:?}");
        assert_eq!(o.success, closed);
        if !closed {
            assert_eq!(o.failure, Some(FailureLabel::NotClosed));
        }
    }
}

/// Success-once vs success-at-end: the box lies in the shut drawer (a success), then the
/// recorded drawer is pulled open again in the last frames: judged at its end the episode
/// fails stage 2, but its goal held earlier; with the drawer open throughout it never held.
#[test]
fn success_once_sees_a_goal_that_held_before_the_end() {
    for (opening, once) in [(0.0, true), (0.15, false)] {
        let (t, mut scene) = drawer_with_box(opening);
        let r = scene.world.robot().clone();
        let plan = task::idle_plan(&r, scene.world.config().control_dt(), 1.0);
        let mut log = task::play(t.as_ref(), &mut scene, &plan).unwrap();
        let j = scene.joints["drawer"];
        let n = log.frames.len();
        for f in &mut log.frames[n - 3..] {
            f.object_joints[j] = 0.15;
        }
        let o = t.evaluate(&scene, &log);
        assert!(!o.success && !o.stages[1].success, "{o:?}");
        assert_eq!(
            task::success_once(t.as_ref(), &scene, &log),
            once,
            "opening {opening}"
        );
    }
}

/// A bottle lying on its side with its water spilled on the table fails both stages. (The
/// state is written into the recorded frames: knocking a full bottle over in the simulation
/// sinks its 3 mm rim 2 cm into the table on impact, which the health monitor flags; see the
/// findings in docs/oracle.md.)
#[test]
fn a_tipped_bottle_fails() {
    let r = robot();
    let t = tasks::registry::by_id("pour_water").unwrap();
    let layout = t.sample_layout(&r, 0).unwrap();
    let mut scene = t
        .build(r.clone(), PhysicsConfig::default(), &layout)
        .unwrap();
    let plan = task::idle_plan(&r, scene.world.config().control_dt(), 0.5);
    let mut log = task::play(t.as_ref(), &mut scene, &plan).unwrap();
    assert!(log.health.is_none(), "{:?}", log.health);
    let upright = t.evaluate(&scene, &log);
    assert!(
        upright.stages[1].success && !upright.stages[0].success,
        "untouched: upright, nothing poured: {upright:?}"
    );
    let b = scene.object("bottle");
    let start = log.frames[0].objects[b];
    let lying = Isometry3::from_parts(
        (start.translation.vector + Vector3::new(0.0, 0.0, 0.033)).into(),
        nalgebra::UnitQuaternion::from_axis_angle(&Vector3::y_axis(), std::f64::consts::FRAC_PI_2)
            * start.rotation,
    );
    let water: Vec<usize> = scene.group("water").to_vec();
    for f in log.frames.iter_mut().rev().take(2) {
        f.objects[b] = lying;
        for (k, &i) in water.iter().enumerate() {
            f.objects[i] = Isometry3::translation(
                start.translation.x + 0.10 + 0.01 * (k % 10) as f64,
                start.translation.y + 0.01 * (k / 10) as f64,
                0.005,
            );
        }
    }
    let o = t.evaluate(&scene, &log);
    assert!(!o.stages[0].success && !o.stages[1].success, "{o:?}");
    // Its frame rose 3 cm as it fell on its side, so the label is the spill, not a miss.
    assert_eq!(o.failure, Some(FailureLabel::Spilled), "{o:?}");
}

/// bimanual_place judges a fruit by its centre, not its frame (the upright fruit's bottom):
/// a lemon resting on its mat rolled 60° about its long axis (as round that way as upright;
/// its frame then sits 13 mm up and 23 mm aside) is at its target, as is one lying upright;
/// one resting 5 cm beside the mat is not. (The states are written into the recorded frames.)
#[test]
fn a_rolled_lemon_on_its_mat_is_at_target() {
    use scenes::library::{LEMON_SEMI_AXES, TARGET_MAT_THICKNESS};
    let r = robot();
    let t = tasks::registry::by_id("bimanual_place").unwrap();
    let layout = t.sample_layout(&r, 0).unwrap();
    let mut scene = t
        .build(r.clone(), PhysicsConfig::default(), &layout)
        .unwrap();
    let plan = task::idle_plan(&r, scene.world.config().control_dt(), 0.5);
    let log = task::play(t.as_ref(), &mut scene, &plan).unwrap();
    assert!(log.health.is_none(), "{:?}", log.health);
    let lemon = scene.object("lemon");
    let mat = layout.pose("target_right").translation.vector;
    let yaw = log.frames[0].objects[lemon].rotation;
    let resting = |roll: f64, aside: f64| {
        let rot = yaw * nalgebra::UnitQuaternion::from_axis_angle(&Vector3::x_axis(), roll);
        let centre = mat + Vector3::new(aside, 0.0, TARGET_MAT_THICKNESS + LEMON_SEMI_AXES[2]);
        let frame = centre - rot * Vector3::new(0.0, 0.0, LEMON_SEMI_AXES[2]);
        let mut log = log.clone();
        for f in log.frames.iter_mut().rev().take(2) {
            f.objects[lemon] = Isometry3::from_parts(frame.into(), rot);
        }
        t.evaluate(&scene, &log)
    };
    let rolled = resting(60f64.to_radians(), 0.0);
    assert!(rolled.stages[2].success, "rolled on the mat: {rolled:?}");
    assert!(resting(0.0, 0.0).stages[2].success, "upright on the mat");
    let beside = resting(60f64.to_radians(), 0.05);
    assert!(!beside.stages[2].success, "5 cm aside: {beside:?}");
    // The apple was never moved: not at its target.
    assert!(!rolled.stages[1].success);
}

/// The oracle run of a trial is bit-identical when repeated, and it solves this layout (a
/// regression guard; the 20-layout rate is measured by `objr scene`, see docs/oracle.md).
#[test]
fn the_oracle_is_deterministic_and_solves_fruit_place() {
    let t = tasks::registry::by_id("fruit_place").unwrap();
    let a = task::run_oracle(t.as_ref(), 0, &PhysicsConfig::default()).unwrap();
    let b = task::run_oracle(t.as_ref(), 0, &PhysicsConfig::default()).unwrap();
    assert_eq!(a.final_poses, b.final_poses, "bit-identical final poses");
    assert_eq!(a.outcome, b.outcome);
    assert!(a.outcome.success, "{a:?}");
}

/// Regression guards for the tasks the oracle solves on (nearly) every layout: one trial each
/// of drawer close and sequential place, with every stage.
#[test]
fn the_oracle_solves_drawer_close_and_sequential_place() {
    for id in ["drawer_close", "sequential_place"] {
        let t = tasks::registry::by_id(id).unwrap();
        let run = task::run_oracle(t.as_ref(), 0, &PhysicsConfig::default()).unwrap();
        assert!(
            run.outcome.success && run.outcome.stages.iter().all(|s| s.success),
            "{id}: {run:?}"
        );
    }
}
