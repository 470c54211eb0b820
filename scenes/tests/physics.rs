//! Physics checks of the world and executor: joint tracking, a dropped box settling without
//! energy gain, bit-identical reruns, and the health monitor flagging broken scenes.

use nalgebra::{Isometry3, Vector3};
use scenes::config::PhysicsConfig;
use scenes::executor::{ExecOptions, HealthKind, HealthLimits, RobotPlan, execute};
use scenes::objects::ObjectSpec;
use scenes::scenario::{Grasp, GraspScenario, drop_box, run_grasp};
use scenes::world::World;

/// Joints lag their targets by at most two control ticks of motion at their peak speed (a
/// 16 Hz arm servo and the finger PD behind a 100 Hz target stream): bound = 2 · dt · peak.
const LAG_TICKS: f64 = 2.0;

#[test]
fn every_joint_tracks_a_smooth_trajectory() {
    let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
    let robot = w.robot().clone();
    let kin = &robot.kinematics;
    let q0 = robot.home_configuration();
    let dt = w.config().control_dt();
    let (lo, hi) = kin.dof_limits();
    // 3 s of sin²(πt) profiles (0 → 1 → 0 once a second): arm joints move 0.25 rad towards the
    // middle of their range, hand actuators sweep 40 % of their range (peak 1.85 rad/s on the
    // fingers, under the hand's 2 rad/s).
    let amplitude: Vec<f64> = (0..q0.len())
        .map(|d| match robot.dof_group(d) {
            scenes::robot::DofGroup::Hand(_) => 0.4 * (hi[d] - lo[d]),
            _ => 0.25 * (0.5 * (lo[d] + hi[d]) - q0[d]).signum(),
        })
        .collect();
    let n = (3.0 / dt) as usize;
    let targets: Vec<Vec<f64>> = (0..n)
        .map(|k| {
            let s = (std::f64::consts::PI * k as f64 * dt).sin().powi(2);
            (0..q0.len())
                .map(|d| match robot.dof_group(d) {
                    scenes::robot::DofGroup::Hand(_) => lo[d] + amplitude[d] * s,
                    _ => q0[d] + amplitude[d] * s,
                })
                .collect()
        })
        .collect();
    let plan = RobotPlan {
        grasps: vec![],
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
    // Independent joints against their targets; d/dt of A·sin²(πt) peaks at π·|A|.
    for (d, amp) in amplitude.iter().enumerate() {
        let bound = LAG_TICKS * dt * std::f64::consts::PI * amp.abs();
        let worst = log.frames[1..]
            .iter()
            .map(|f| (f.measured[d] - f.commanded[d]).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < bound,
            "{}: tracking error {worst:.4} rad > {bound:.4}",
            kin.dof_joint(d).name
        );
    }
    // The world follows the plan to the end; mimic joints are checked through the final state.
    let values = w.joint_values();
    let q_end = plan.targets.last().unwrap();
    for (j, jt) in kin.joints().iter().enumerate() {
        if let scenes::kinematics::JointDrive::Mimic { dof, .. } = jt.drive {
            let want = kin.joint_value(j, q_end);
            let bound = LAG_TICKS * dt * std::f64::consts::PI * amplitude[dof].abs() * 1.1;
            assert!(
                (values[j] - want).abs() < bound,
                "{}: {} vs {}",
                jt.name,
                values[j],
                want
            );
        }
    }
}

#[test]
fn dropped_box_settles_without_energy_gain() {
    let samples = drop_box(PhysicsConfig::default(), 0.05, 1.5).unwrap();
    // Energy never rises above its running minimum by more than 1 mJ (the soft contact's
    // uncounted elastic energy); the drop itself releases ~75 mJ.
    let start = samples[0].energy;
    let mut lowest = start;
    for s in &samples {
        assert!(
            s.energy <= lowest + 1e-3,
            "energy {} J above its minimum {} J at t = {:.2} s",
            s.energy,
            lowest,
            s.time
        );
        lowest = lowest.min(s.energy);
    }
    assert!(
        start - lowest > 0.05,
        "the box should lose its drop energy ({start} → {lowest} J)"
    );
    // At rest within 1 s of release, and no jitter afterwards.
    let after: Vec<_> = samples.iter().filter(|s| s.time >= 1.0).collect();
    assert!(!after.is_empty());
    for s in after {
        assert!(
            s.speed < 1e-3 && s.spin < 1e-2,
            "box still moving at {:.4} m/s, {:.4} rad/s at t = {:.2} s",
            s.speed,
            s.spin,
            s.time
        );
    }
}

/// The bottle (a composite: 16 wall plates and a floor disc) laid on its side on the table,
/// one of the rolls at which it sank: the deepest bottle–table contact over 3 s and whether it
/// is at rest at the end. A knocked-over bottle lies like this in pour_water.
fn lying_bottle(config: PhysicsConfig) -> (f64, f64, f64) {
    use nalgebra::{Translation3, UnitQuaternion};
    use scenes::world::Tag;
    let mut w = World::with_default_robot(config).unwrap();
    let lying = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2);
    // Resting on a wall plate: its outer face (30 mm inner radius + 3 mm wall) 4 mm up.
    let pose = Isometry3::from_parts(Translation3::new(0.6, 0.3, 0.037), lying);
    let b = w.add_object(scenes::library::bottle(pose)).unwrap();
    let mut deepest: f64 = 0.0;
    for _ in 0..1500 {
        w.step();
        for c in w.contacts() {
            if (c.a, c.b) == (Tag::Table, Tag::Object(b))
                || (c.a, c.b) == (Tag::Object(b), Tag::Table)
            {
                deepest = deepest.max(-c.points.iter().map(|p| p.distance).fold(0.0, f64::min));
            }
        }
    }
    let (v, omega) = w.object_velocity(b);
    (deepest, v.norm(), omega.norm())
}

#[test]
fn a_bottle_lying_on_its_side_rests_on_the_table() {
    let (deepest, speed, spin) = lying_bottle(PhysicsConfig::default());
    assert!(
        deepest < 2e-3,
        "the bottle sank {:.1} mm into the table",
        deepest * 1e3
    );
    assert!(
        speed < 1e-3 && spin < 1e-2,
        "still moving: {speed} m/s, {spin} rad/s"
    );
    // Why `contact_clustering` is off: with Rapier's default (on) the same bottle sinks.
    let clustered = PhysicsConfig {
        contact_clustering: true,
        ..PhysicsConfig::default()
    };
    let (deepest, _, _) = lying_bottle(clustered);
    assert!(
        deepest > 0.01,
        "with clustering the bottle sank only {:.1} mm",
        deepest * 1e3
    );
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
        grasps: vec![],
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

/// A 3 kg block dropped 25 cm onto the open right hand: the fingers are knocked far faster
/// than their actuators can move them.
fn anvil_on_the_hand(limits: HealthLimits) -> scenes::executor::EpisodeLog {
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
    execute(
        &mut w,
        &plan,
        &ExecOptions {
            health: limits,
            ..ExecOptions::default()
        },
    )
    .unwrap()
}

#[test]
fn health_monitor_flags_a_joint_velocity_spike() {
    // With the factor at 2× the knock (it passes 4.5× the finger rating) is flagged as a
    // joint-speed spike: the criterion works.
    let log = anvil_on_the_hand(HealthLimits {
        joint_velocity_factor: 2.0,
        ..HealthLimits::default()
    });
    let h = log.health.expect("flagged");
    assert_eq!(h.kind, HealthKind::JointVelocitySpike, "{h:?}");
}

#[test]
fn a_physical_knock_is_not_a_blow_up() {
    // The default monitor lets the same knock through (a physical event the solver handles:
    // no other health criterion trips either), so a method whose hand is struck is judged
    // by its task outcome, not labelled physics-invalid.
    let log = anvil_on_the_hand(HealthLimits::default());
    assert!(log.health.is_none(), "{:?}", log.health);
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
    let setup = scenes::scenario::setup_grasp(&GraspScenario::new(Grasp::Power)).unwrap();
    let carry = setup
        .plan
        .phases
        .iter()
        .find(|p| p.name == "carry")
        .unwrap()
        .start_tick;
    let hold = setup
        .plan
        .phases
        .iter()
        .find(|p| p.name == "hold")
        .unwrap()
        .start_tick;
    let o = run_grasp(&GraspScenario::new(Grasp::Power)).unwrap();
    assert!(o.health.is_none());
    let robot = scenes::robot::RobotModel::project_default();
    // Mid-carry (frame k is recorded after tick k − 1): the box touches right-hand links only,
    // at least three of them, with positive normal impulses and little penetration.
    let f = &o.log.frames[(carry + hold) / 2 + 1];
    let hand = robot.right.hand_base;
    assert!(
        f.contacts
            .iter()
            .all(|c| robot.kinematics.is_ancestor(hand, c.link)),
        "{:?}",
        f.contacts
    );
    assert!(f.contacts.len() >= 3, "{:?}", f.contacts);
    assert!(
        f.contacts
            .iter()
            .all(|c| c.normal_impulse > 0.0 && c.penetration < 0.005)
    );
}

#[test]
fn results_do_not_depend_on_the_thread_that_runs_them() {
    // Two scenarios run concurrently on two threads give the same bits as run one by one.
    let run = |g: Grasp| {
        let o = run_grasp(&GraspScenario::new(g)).unwrap();
        let f = o.log.frames.last().unwrap().clone();
        (f.objects, f.measured)
    };
    let sequential = (run(Grasp::Power), run(Grasp::Pinch));
    let (a, b) = std::thread::scope(|s| {
        let a = s.spawn(|| run(Grasp::Power));
        let b = s.spawn(|| run(Grasp::Pinch));
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!(sequential.0, a);
    assert_eq!(sequential.1, b);
}

/// Where a 5 mm water ball thrown at the fastest valid object speed (the health monitor's
/// `max_object_speed`) straight at the bottle's 3 mm wall ends up, for start positions spread
/// over one step's travel: `true` if every ball stayed on the near side of the wall.
fn fast_balls_stay_out(config: PhysicsConfig) -> bool {
    use scenes::library::{BOTTLE_CAVITY, Cavity, WATER_BALL_RADIUS, WATER_MASS, bottle};
    use scenes::objects::ObjectShape;
    let at = Isometry3::translation(0.6, 0.2, 0.0);
    let speed = HealthLimits::default().max_object_speed;
    let step = speed * config.dt;
    (0..10).all(|k| {
        let mut w = World::with_default_robot(config.clone()).unwrap();
        w.add_object(bottle(at)).unwrap();
        // 6 cm from the bottle's axis along -y, at mid-height, moving towards it.
        let start = 0.06 + step * k as f64 / 10.0;
        let mut ball = ObjectSpec::rigid(
            "ball",
            ObjectShape::Sphere {
                radius: WATER_BALL_RADIUS,
            },
            // One of pour water's 60 balls, with the water's μ 0.05 (`library::fill_with_water`).
            WATER_MASS / 60.0,
            0.05,
            Isometry3::translation(0.6, 0.2 - start, 0.1),
        );
        ball.linear_velocity = Vector3::new(0.0, speed, 0.0);
        let b = w.add_object(ball).unwrap();
        // It reaches the wall within four steps; by 40 ms it has bounced or passed.
        for _ in 0..20 {
            w.step();
        }
        let Cavity::Cylinder { radius, .. } = BOTTLE_CAVITY else {
            unreachable!("the bottle's cavity is a cylinder")
        };
        let local = at.inverse_transform_point(&w.object_pose(b).translation.vector.into());
        local.y < -radius
    })
}

/// The contact prediction distance covers one step's travel at the fastest valid speed, so a
/// water ball thrown that fast does not tunnel through the bottle's wall; with a tenth of the
/// distance, some do (the check can fail).
#[test]
fn contact_prediction_stops_the_fastest_valid_ball_at_a_wall() {
    let config = PhysicsConfig::default();
    assert!(config.prediction_distance >= HealthLimits::default().max_object_speed * config.dt);
    assert!(
        fast_balls_stay_out(config.clone()),
        "a ball passed the wall"
    );
    let short = PhysicsConfig {
        prediction_distance: config.prediction_distance / 10.0,
        ..config
    };
    assert!(
        !fast_balls_stay_out(short),
        "with a tenth of the prediction distance every ball still stopped: the test is not \
         sensitive to it"
    );
}
