//! ObjRetarget end to end on noise-free observations (`PerceptionConfig::ideal()`) of a task's
//! demonstration, with the trial scene at the demonstration's own layout: the refined wrist
//! tracks the object-adapted reference, the plan stays within joint limits and rated speeds,
//! is deterministic, and every ablation switch changes it. (Executing plans in the simulator
//! is `objr run`, not a test here: see the README.)

use baselines::objretarget::{ObjRetarget, config::ObjRetargetConfig, retarget};
use baselines::{MethodInput, Retargeter};
use scenes::description::Side;
use scenes::robot::RobotModel;
use std::sync::Arc;
use tasks::perception::{
    ObservedDemo, ObservedScene, PerceptionConfig, observe_demo, observe_scene,
};

struct Setup {
    robot: Arc<RobotModel>,
    demo: ObservedDemo,
    scene: ObservedScene,
    dt: f64,
}

fn setup(task_id: &str) -> Setup {
    let task = tasks::task::by_id(task_id).unwrap();
    let d = tasks::demonstrator::Demonstrator::load("1").unwrap();
    let robot = Arc::new(RobotModel::project_default());
    let physics = scenes::config::PhysicsConfig::default();
    let human = tasks::demo::synthesize(task.as_ref(), &d, 0).unwrap();
    let pc = PerceptionConfig::ideal();
    let demo = observe_demo(&human, 0, &pc);
    // The demonstration's own layout (demo seed 0).
    let layout = task.sample_layout(&robot, tasks::demo::DEMO_TRIAL).unwrap();
    let built = task.build(robot.clone(), physics.clone(), &layout).unwrap();
    let scene = observe_scene(task.as_ref(), &built, "1", &pc);
    Setup {
        robot,
        demo,
        scene,
        dt: physics.control_dt(),
    }
}

fn input<'a>(s: &'a Setup, ablations: &'a [String]) -> MethodInput<'a> {
    MethodInput {
        demo: &s.demo,
        scene: &s.scene,
        robot: &s.robot,
        control_dt: s.dt,
        ablations,
    }
}

/// Tolerance of the wrist tracking on the demo layout: mean hand-base position error below
/// 1 cm and 95 % of frames below 3 cm for the arm that does the task (the right arm). The
/// RM65-B cannot take every demonstrated wrist orientation within its limits, and the
/// refinement trades a few centimetres of position for orientation there.
#[test]
fn wrist_tracks_the_adapted_reference_on_the_demo_layout() {
    let s = setup("pour_water");
    let none: Vec<String> = vec![];
    let r = retarget(&input(&s, &none), &ObjRetargetConfig::default()).unwrap();
    let c = s.robot.side(Side::Right);
    let mut errs: Vec<f64> = r
        .frames
        .iter()
        .zip(&r.base_ref[1])
        .map(|(q, x)| (s.robot.link_position(q, c.hand_base) - x.translation.vector).norm())
        .collect();
    let mean = errs.iter().sum::<f64>() / errs.len() as f64;
    errs.sort_by(f64::total_cmp);
    let p95 = errs[errs.len() * 95 / 100];
    assert!(
        mean < 0.01 && p95 < 0.03,
        "mean {mean:.4} m, 95th percentile {p95:.4} m"
    );
    // On the demo layout the adapted reference is the demonstration itself near the objects:
    // while the right hand holds the bottle, the reference palm is the human palm.
    assert!(
        !r.polytope_frames[1].is_empty(),
        "the polytope hand was used in contact"
    );
}

#[test]
fn plan_respects_limits_and_rated_speeds_and_is_deterministic() {
    let s = setup("fruit_place");
    let none: Vec<String> = vec![];
    let m = ObjRetarget::default();
    let a = m.plan(&input(&s, &none)).unwrap();
    let b = m.plan(&input(&s, &none)).unwrap();
    assert_eq!(a, b, "same input, same plan");
    a.reference.validate().unwrap();
    let kin = &s.robot.kinematics;
    let (lo, hi) = kin.dof_limits();
    for q in &a.plan.targets {
        for d in 0..q.len() {
            assert!(q[d] >= lo[d] && q[d] <= hi[d], "dof {d}: {}", q[d]);
        }
    }
    for w in a.plan.targets.windows(2) {
        for (d, (a, b)) in w[0].iter().zip(&w[1]).enumerate() {
            let v = (b - a).abs() / s.dt;
            assert!(
                v <= kin.dof_joint(d).velocity * 1.0001,
                "dof {d}: {v} rad/s"
            );
        }
    }
    // The reference's last sample is within the plan.
    assert!(*a.reference.times.last().unwrap() <= a.plan.duration() + 1e-9);
}

#[test]
fn every_ablation_switch_changes_the_plan() {
    let s = setup("fruit_place");
    let m = ObjRetarget::default();
    let plan = |abl: &[&str]| {
        let v: Vec<String> = abl.iter().map(|x| x.to_string()).collect();
        m.plan(&input(&s, &v)).unwrap().plan
    };
    let full = plan(&[]);
    let mut seen = vec![full.clone()];
    for sw in [
        &["arm-init"][..],
        &["hand-init"],
        &["hand-geometry"],
        &["arm-plane"],
        &["init-retarget"],
        &["hand-init", "hand-geometry"],
    ] {
        let p = plan(sw);
        for other in &seen {
            assert_ne!(&p, other, "{sw:?} gives a plan another variant gave");
        }
        seen.push(p);
    }
    // Switches of other methods are ignored.
    assert_eq!(plan(&["some-other-switch"]), full);
    assert_eq!(m.ablations(), baselines::objretarget::config::ABLATIONS);
}
