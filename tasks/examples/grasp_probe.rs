//! Probe: one oracle grasp of a library object (grasp, lift 15 cm, carry 15 cm, set down,
//! release), printing rise, where it ended and the health. A development aid for choosing
//! grips: `grasp_probe OBJECT side|top PITCH_DEG CX CY CZ HEIGHT [CLOSED×6] [PRESHAPE×6]`.
use nalgebra::{Isometry3, Vector3};
use scenes::config::PhysicsConfig;
use scenes::description::Side;
use scenes::executor::{ExecOptions, execute};
use scenes::library as lib;
use scenes::robot::RobotModel;
use scenes::world::{TableSpec, World};
use std::sync::Arc;
use tasks::oracle::{Grip, Oracle, PRESHAPE, Style, WRAP, feasible_heading};

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let f = |i: usize| a[i].parse::<f64>().unwrap();
    let name = a[0].as_str();
    let style = if a[1] == "side" {
        Style::Side
    } else {
        Style::Top {
            pitch: f(2).to_radians(),
        }
    };
    let closed: [f64; 6] = if a.len() >= 13 {
        std::array::from_fn(|k| f(7 + k))
    } else {
        WRAP
    };
    let preshape: [f64; 6] = if a.len() >= 19 {
        std::array::from_fn(|k| f(13 + k))
    } else {
        PRESHAPE
    };
    let yaw: f64 = std::env::var("YAW")
        .map(|v| v.parse().unwrap())
        .unwrap_or(0.0);
    let (x0, y0) = (
        std::env::var("X")
            .map(|v| v.parse().unwrap())
            .unwrap_or(0.45),
        std::env::var("Y")
            .map(|v| v.parse().unwrap())
            .unwrap_or(-0.15),
    );
    let axis = std::env::var("AXIS")
        .ok()
        .map(|v| if v == "x" { Vector3::x() } else { Vector3::y() });
    let grip = Grip {
        signed: false,
        axis_tolerance: 0.0,
        approach_from: std::env::var("APP").ok().map(|v| {
            let w: Vec<f64> = v.split(',').map(|x| x.parse().unwrap()).collect();
            Vector3::new(w[0], w[1], w[2])
        }),
        reach_window: None,
        carry_turn: 0.0,
        upright: false,
        close_time: 0.8,
        release: preshape,
        style,
        centre_in_hand: Vector3::new(f(3), f(4), f(5)),
        height: f(6),
        palm_axis: axis,
        preshape,
        closed,
        // The probe plays the preshape it is given.
        approach_clearance: None,
    };
    let robot = Arc::new(RobotModel::project_default());
    let q0 = robot.home_configuration();
    let at = Isometry3::new(Vector3::new(x0, y0, 0.0), Vector3::z() * yaw.to_radians());
    let to = Isometry3::translation(x0, y0 - 0.15, 0.0);
    let mut world = World::new(
        robot.clone(),
        PhysicsConfig::default(),
        TableSpec::default(),
        &q0,
    )
    .unwrap();
    let ids: Vec<usize> = match name {
        "carton" => vec![world.add_object(lib::carton("carton", at)).unwrap()],
        "medicine_box" => vec![world.add_object(lib::medicine_box(at)).unwrap()],
        "mango" => vec![world.add_object(lib::mango(at)).unwrap()],
        "apple" => vec![world.add_object(lib::apple(at)).unwrap()],
        "lemon" => vec![world.add_object(lib::lemon(at)).unwrap()],
        "bottle" => {
            let b = world.add_object(lib::bottle(at)).unwrap();
            let mut v = vec![b];
            v.extend(lib::fill_with_water(&mut world, b, 60).unwrap());
            v
        }
        _ => lib::add_plush(&mut world, at).unwrap(),
    };
    let obj = at;
    let side = if std::env::var("LEFT").is_ok() {
        Side::Left
    } else {
        Side::Right
    };
    let Some(psi) = feasible_heading(&robot, side, &obj, &grip, &[tasks::oracle::Later::At(to)])
    else {
        println!("{name}: no heading");
        return;
    };
    let mut o = Oracle::new(&robot, world.config().control_dt(), &q0);
    let res = (|| -> Result<(), tasks::oracle::OracleError> {
        let h = o.grasp(side, name, &obj, &grip, psi, None)?;
        o.carry(&[(h, to, 0.15, 0.0)], name, 0.25)?;
        o.release(&h, name)?;
        Ok(())
    })();
    if let Err(e) = res {
        println!("{name}: plan failed: {e}");
        return;
    }
    let plan = o.plan.build();
    let t = std::time::Instant::now();
    let snaps: Vec<f64> = std::env::var("SNAP")
        .map(|v| v.split(',').map(|x| x.parse().unwrap()).collect())
        .unwrap_or_default();
    let mut cut = 0usize;
    for &ts in &snaps {
        let k = ((ts / plan.control_dt) as usize).min(plan.targets.len() - 1);
        let part = scenes::executor::RobotPlan {
            grasps: vec![],
            control_dt: plan.control_dt,
            targets: plan.targets[cut..=k].to_vec(),
            phases: vec![],
        };
        execute(&mut world, &part, &ExecOptions::default()).unwrap();
        cut = k + 1;
        {
            let ch = robot.side(side);
            let fkp = robot.kinematics.fk(&plan.targets[k]);
            for (nm, l) in [
                ("hand_base", ch.hand_base),
                ("thumb_tip", ch.fingertips[0]),
                ("index_tip", ch.fingertips[1]),
            ] {
                println!(
                    "t {ts}: {nm} sim {:.3?} plan {:.3?}",
                    world.link_pose(l).translation.vector,
                    fkp[l].translation.vector
                );
            }
            println!(
                "t {ts}: object {:.3?} q_hand sim {:.2?} plan {:.2?}",
                world.object_pose(ids[0]).translation.vector,
                ch.hand_dofs
                    .iter()
                    .map(|&d| world.joint_value(d))
                    .collect::<Vec<_>>(),
                ch.hand_dofs
                    .iter()
                    .map(|&d| plan.targets[k][d])
                    .collect::<Vec<_>>()
            );
        }
        let c = world.object_pose(ids[0]).translation.vector + Vector3::z() * 0.05;
        let hand = world
            .link_pose(robot.side(side).hand_base)
            .translation
            .vector;
        let focus = (c + hand) * 0.5;
        for (vi, off) in [
            Vector3::new(0.0, -0.45, 0.05),
            Vector3::new(0.45, 0.0, 0.05),
            Vector3::new(0.01, 0.0, 0.5),
            Vector3::new(-0.4, -0.3, 0.25),
        ]
        .iter()
        .enumerate()
        {
            let cam = scenes::camera::Camera::looking_at(
                scenes::camera::Intrinsics::d435i_848x480().downsampled(2),
                (focus + off).into(),
                focus.into(),
            );
            let img = scenes::camera::render(&world, &cam);
            let out = img.to_ppm(|label| scenes::camera::label_colour(&robot, label));
            std::fs::create_dir_all("/tmp/probe").unwrap();
            std::fs::write(format!("/tmp/probe/snap_{ts:.1}_{vi}.ppm"), out).unwrap();
        }
    }
    let rest = scenes::executor::RobotPlan {
        grasps: vec![],
        control_dt: plan.control_dt,
        targets: plan.targets[cut.min(plan.targets.len() - 1)..].to_vec(),
        phases: vec![],
    };
    let log = execute(
        &mut world,
        &rest,
        &ExecOptions {
            settle_time: 0.5,
            ..Default::default()
        },
    )
    .unwrap();
    if std::env::var("TRACE").is_ok() {
        let names: Vec<String> = robot
            .kinematics
            .links()
            .iter()
            .map(|l| l.name.clone())
            .collect();
        for (k, fr) in log.frames.iter().enumerate() {
            if k % 25 != 0 {
                continue;
            }
            let tick = (k * 2).min(plan.targets.len().saturating_sub(1));
            let ph = plan
                .phases
                .iter()
                .rev()
                .find(|p| p.start_tick <= tick)
                .map(|p| p.name.as_str())
                .unwrap_or("-");
            let p = fr.objects[ids[0]].translation.vector;
            let cs: Vec<String> = fr
                .contacts
                .iter()
                .filter(|c| c.object == ids[0])
                .map(|c| names[c.link].trim_start_matches("right_").to_string())
                .collect();
            println!(
                "{:5.2} {:18} obj {:.3} {:.3} {:.3} tilt {:.2} {:?}",
                fr.time,
                ph,
                p.x,
                p.y,
                p.z,
                tasks::success::tilt(&fr.objects[ids[0]]),
                cs
            );
        }
    }
    let rise = tasks::success::max_rise(&log.frames, ids[0]);
    let fin = world.object_pose(ids[0]).translation.vector;
    println!(
        "{name}: psi {:.0}°, rise {:.3}, final {:.3?} (target {:.3?}), tilt {:.2}, health {:?}, sim {:.1}s wall {:.1}s",
        psi.to_degrees(),
        rise,
        fin,
        to.translation.vector,
        tasks::success::tilt(&world.object_pose(ids[0])),
        log.health.map(|h| h.kind),
        log.sim_time,
        t.elapsed().as_secs_f64()
    );
}
