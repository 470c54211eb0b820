//! Development aid: plans one trial with a method, prints (objretarget) its join frame and approach route length, the plan's phases (right/left palm
//! positions at each phase start), plays it and prints every 0.25 s (`EVERY=s`) the palm positions, each task object's position, its
//! offset in the nearer palm-centre frame [mm] and the links touching it (normal impulse,
//! mN·s), the right hand's lowest collision point above the table [mm] and its link (`low`), with `HAND=1` the right hand's planned, commanded (slew-limited) and measured actuators, with `ARM=1` the right arm's commanded − measured joints and its lowest point outside the hand, with `JOINTS=1` its measured joints; always each object's tilt from upright [deg]; with `DEMO=1` the demonstration's task objects at the frame the plan follows (each also in the human palm frame, to compare with the robot's `in palm`), the human's and both robot hands' fingertip heights, the human right palm centre, the robot's right palm rotation against the human's and its palm normal and finger axis in the world, with `TIP=z` each object's point at height z [m] in its frame (a bottle's mouth: `TIP=0.2`), with `CONTACT=1` each touching link's mean contact point relative to the object's origin (world axes, mm), then the health
//! issue and the outcome. `IDEAL=1`: noise-free perception, `PERCEPTION=default|ideal|file.toml`: as `objr run --perception`, `ZERO=hand_offset,keypoint,body,drop,object,depth`: those noise sources off (`ZERO_IN=demo` or `scene`: in that observation only), `OBJ_T=m OBJ_R=rad`: the object tracking deviations, `ABLATE=a,b`: ablation switches, `DISTR=1`: the first distractor too (`distractors`), `REC1=1`: every control tick (10 ms; `EVERY` below the episode log's 50 ms). `cargo run --release -p baselines --example
//! method_trace METHOD TASK TRIAL`.

use baselines::MethodInput;
use tasks::fixture::TrialSetup;
use tasks::perception::{PerceptionConfig, observe_scene};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let trial: u64 = args[3].parse().expect("trial");
    let base = || match std::env::var("PERCEPTION") {
        Ok(spec) => PerceptionConfig::load(&spec).unwrap_or_else(|e| panic!("PERCEPTION: {e}")),
        Err(_) if std::env::var("IDEAL").is_ok() => PerceptionConfig::ideal(),
        Err(_) => PerceptionConfig::default(),
    };
    let mut pc = base();
    // ZERO=a,b: these noise sources off (to see what each does): hand_offset, keypoint,
    // body, drop, object, depth.
    for z in std::env::var("ZERO").unwrap_or_default().split(',') {
        match z {
            "hand_offset" => pc.hand_offset_sigma = 0.0,
            "keypoint" => pc.hand_keypoint_error = 0.0,
            "body" => {
                pc.body_keypoint_sigma = 0.0;
                pc.body_offset_sigma = 0.0
            }
            "drop" => pc.hand_drop_rate = 0.0,
            "object" => {
                pc.object_translation_sigma = 0.0;
                pc.object_rotation_sigma = 0.0
            }
            "depth" => pc.depth_noise.subpixel = 0.0,
            "" => {}
            other => panic!("ZERO: unknown noise source {other}"),
        }
    }
    // OBJ_T=m, OBJ_R=rad: the object tracking error's per-axis deviations.
    if let Ok(v) = std::env::var("OBJ_T") {
        pc.object_translation_sigma = v.parse().expect("OBJ_T [m]");
    }
    if let Ok(v) = std::env::var("OBJ_R") {
        pc.object_rotation_sigma = v.parse().expect("OBJ_R [rad]");
    }
    // ZERO_IN=demo|scene: apply ZERO to that observation only (the other keeps every source).
    let full = base();
    let (pd, ps) = match std::env::var("ZERO_IN").as_deref() {
        Ok("demo") => (pc.clone(), full),
        Ok("scene") => (full, pc.clone()),
        Ok(other) => panic!("ZERO_IN: demo or scene, not {other}"),
        Err(_) => (pc.clone(), pc.clone()),
    };
    let setup = TrialSetup::new(&args[2], trial, &pd).expect("trial");
    let (task, robot, od, demo) = (&setup.task, &setup.robot, &setup.demo, &setup.human);
    let mut scene = setup.rebuild().expect("scene");
    let os = observe_scene(task.as_ref(), &scene, "1", &ps);
    let input = MethodInput {
        scene: &os,
        ..MethodInput::of(&setup)
    };
    for e in od.contacts() {
        println!(
            "contact event {:?} {} frames {}..={} (t {:.2}..{:.2})",
            e.hand,
            e.object,
            e.start,
            e.end,
            od.frames()[e.start].t(),
            od.frames()[e.end].t()
        );
    }
    for o in os.objects() {
        let c = o.centroid();
        println!(
            "scene {} centroid {:?} pose {:?}",
            o.name(),
            c.map(|c| [c.x, c.y, c.z]),
            o.pose().translation.vector.as_slice()
        );
    }
    // ABLATE=a,b: the method's ablation switches.
    let ablations: Vec<String> = std::env::var("ABLATE")
        .map(|v| v.split(',').map(str::to_string).collect())
        .unwrap_or_default();
    let switches: Vec<&str> = ablations.iter().map(String::as_str).collect();
    let method = baselines::configured(&args[1], &switches)
        .expect("the method's switches")
        .expect("method");
    if args[1] == "objretarget" {
        let r = baselines::objretarget::retarget(
            &input,
            &baselines::objretarget::config::ObjRetargetConfig::with_ablations(&ablations)
                .expect("ablations"),
        )
        .expect("retarget");
        println!(
            "objretarget joins at frame {} (t {:.2}), approach route {} waypoints",
            r.start,
            r.times[r.start],
            r.approach_route.len()
        );
    }
    let out = method.plan(&input).expect("plan");
    let palm =
        |q: &[f64], s: scenes::description::Side| robot.link_position(q, robot.side(s).palm_center);
    for p in &out.plan.phases {
        let q = &out.plan.targets[p.start_tick.min(out.plan.targets.len() - 1)];
        let r = palm(q, scenes::description::Side::Right);
        let l = palm(q, scenes::description::Side::Left);
        let hand: Vec<String> = robot
            .side(scenes::description::Side::Right)
            .hand_dofs
            .iter()
            .map(|&d| format!("{:.2}", q[d]))
            .collect();
        println!("  right hand at phase start [{}]", hand.join(" "));
        println!(
            "phase {:5} t={:6.2} {}: R palm [{:.3} {:.3} {:.3}] L palm [{:.3} {:.3} {:.3}]",
            p.start_tick,
            p.start_tick as f64 * 0.01,
            p.name,
            r.x,
            r.y,
            r.z,
            l.x,
            l.y,
            l.z
        );
    }
    let r = &out.reference;
    for k in (0..r.times.len()).step_by((r.times.len() / 8).max(1)) {
        let tick =
            ((r.times[k] / out.plan.control_dt).round() as usize).min(out.plan.targets.len() - 1);
        let c = robot.side(scenes::description::Side::Right);
        let b = robot.link_pose(&out.plan.targets[tick], c.hand_base);
        let w = r.wrists[1][k];
        let kp = r.arm_keypoints[1][k];
        let sh = robot.link_position(&out.plan.targets[tick], c.shoulder);
        println!(
            "ref k {k} t {:.2} frame {}: ref wrist {:.3?} plan base {:.3?} | ref shoulder {:.3?} robot shoulder {:.3?}",
            r.times[k],
            r.demo_frames[k],
            w.translation.vector.as_slice(),
            b.translation.vector.as_slice(),
            kp[0].coords.as_slice(),
            sh.as_slice()
        );
    }
    // REC1=1: record every control tick (10 ms) instead of the episode log's rate.
    let log = if std::env::var_os("REC1").is_some() {
        scenes::executor::execute(
            &mut scene.world,
            &out.plan,
            &scenes::executor::ExecOptions {
                record_every: 1,
                settle_time: tasks::task::SETTLE_TIME,
                ..Default::default()
            },
        )
        .expect("execute")
    } else {
        tasks::task::play(task.as_ref(), &mut scene, &out.plan).expect("play")
    };
    let names: Vec<String> = robot
        .kinematics
        .links()
        .iter()
        .map(|l| l.name.clone())
        .collect();
    // Each role's first body (its pose is printed; contacts with any of the role's bodies are
    // listed: a plush toy's balls).
    let roles: Vec<(String, usize)> = scene
        .roles
        .iter()
        .filter(|(r, v)| {
            !v.is_empty()
                && (std::env::var_os("DISTR").is_some() || r.as_str() != "distractors")
                && r.as_str() != "water"
        })
        .map(|(r, v)| (r.clone(), v[0]))
        .collect();
    let step: f64 = std::env::var("EVERY")
        .map(|v| v.parse().unwrap())
        .unwrap_or(0.25);
    let mut next = 0.0;
    for (fi, f) in log.frames.iter().enumerate() {
        if f.time + 1e-9 < next && fi + 1 < log.frames.len() {
            continue;
        }
        next = f.time + step;
        let r = palm(&f.measured, scenes::description::Side::Right);
        let tick =
            ((f.time / out.plan.control_dt).round() as usize).min(out.plan.targets.len() - 1);
        let pr = palm(&out.plan.targets[tick], scenes::description::Side::Right);
        let mut line = format!(
            "t={:6.2} plan [{:.3} {:.3} {:.3}] R palm [{:.3} {:.3} {:.3}]",
            f.time, pr.x, pr.y, pr.z, r.x, r.y, r.z,
        );
        // The right hand's lowest collision point above the table [mm] and its link.
        let rc = robot.side(scenes::description::Side::Right);
        // The lowest collision point above the table [m] of the links `keep` accepts, and its link.
        let lowest = |keep: &dyn Fn(usize) -> bool| {
            robot
                .kinematics
                .links()
                .iter()
                .enumerate()
                .filter(|(l, _)| keep(*l))
                .flat_map(|(l, link)| {
                    let pose = f.links[l];
                    link.collisions
                        .iter()
                        .map(move |(o, s)| (-s.reach(&(pose * o), &-nalgebra::Vector3::z()), l))
                })
                .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a })
        };
        let (low, low_link) = lowest(&|l| robot.kinematics.is_ancestor(rc.hand_base, l));
        line += &format!(
            " low {:.0} {}",
            low * 1e3,
            names[low_link].trim_start_matches("right_")
        );
        // ARM=1: the right arm's commanded − measured joints [rad].
        if std::env::var_os("ARM").is_some() {
            let e: Vec<String> = robot
                .side(scenes::description::Side::Right)
                .arm_dofs
                .iter()
                .map(|&d| format!("{:+.2}", f.commanded[d] - f.measured[d]))
                .collect();
            line += &format!(" arm err [{}]", e.join(" "));
            // The right arm's lowest collision point above the table outside the hand [mm].
            let base = robot
                .kinematics
                .dof_joint(robot.side(scenes::description::Side::Right).arm_dofs[0])
                .parent;
            let (alow, alink) = lowest(&|l| {
                robot.kinematics.is_ancestor(base, l)
                    && !robot.kinematics.is_ancestor(rc.hand_base, l)
            });
            line += &format!(" arm low {:.0} {}", alow * 1e3, names[alink]);
        }
        // JOINTS=1: the right arm's measured joints [rad].
        if std::env::var_os("JOINTS").is_some() {
            let q: Vec<String> = robot
                .side(scenes::description::Side::Right)
                .arm_dofs
                .iter()
                .map(|&d| format!("{:+.2}", f.measured[d]))
                .collect();
            line += &format!(" arm q [{}]", q.join(" "));
        }
        // HAND=1: the right hand's commanded / measured actuators.
        if std::env::var_os("HAND").is_some() {
            let hd = &robot.side(scenes::description::Side::Right).hand_dofs;
            let c: Vec<String> = hd
                .iter()
                .map(|&d| format!("{:.2}", f.commanded[d]))
                .collect();
            let m: Vec<String> = hd
                .iter()
                .map(|&d| format!("{:.2}", f.measured[d]))
                .collect();
            let pt: Vec<String> = hd
                .iter()
                .map(|&d| format!("{:.2}", out.plan.targets[tick][d]))
                .collect();
            line += &format!(
                " hand plan [{}] cmd [{}] meas [{}]",
                pt.join(" "),
                c.join(" "),
                m.join(" ")
            );
        }
        for (role, i) in &roles {
            let p = f.objects[*i].translation.vector;
            let own = &scene.roles[role.as_str()];
            let touch: Vec<String> = f
                .contacts
                .iter()
                .filter(|c| own.contains(&c.object))
                .map(|c| {
                    let n = names[c.link]
                        .trim_start_matches("right_")
                        .trim_start_matches("left_");
                    if std::env::var("CONTACT").is_ok() {
                        let d = (c.point - p) * 1e3;
                        format!(
                            "{n}:{:.0}@[{:.0} {:.0} {:.0}]",
                            c.normal_impulse * 1e3,
                            d.x,
                            d.y,
                            d.z
                        )
                    } else {
                        format!("{n}:{:.0}", c.normal_impulse * 1e3)
                    }
                })
                .collect();
            let side = if p.y < 0.0 { &robot.right } else { &robot.left };
            let h = f.links[side.palm_center].inverse() * f.objects[*i];
            let v = h.translation.vector * 1e3;
            if let Ok(z) = std::env::var("TIP") {
                let z: f64 = z.parse().expect("TIP: a height in metres");
                let t = f.objects[*i] * nalgebra::Point3::new(0.0, 0.0, z);
                line += &format!(" tip [{:.3} {:.3} {:.3}]", t.x, t.y, t.z);
            }
            let tilt = (f.objects[*i].rotation * nalgebra::Vector3::z())
                .angle(&nalgebra::Vector3::z())
                .to_degrees();
            line += &format!(
                " | {role} [{:.3} {:.3} {:.3}] tilt {tilt:.0} in palm [{:.0} {:.0} {:.0}] {}",
                p.x,
                p.y,
                p.z,
                v.x,
                v.y,
                v.z,
                touch.join(",")
            );
        }
        // DEMO=1: the demonstration's objects (true poses; with TIP, their point at z) at the
        // frame the plan follows now.
        if std::env::var_os("DEMO").is_some() {
            let rt = &out.reference.times;
            let k = rt.partition_point(|&x| x <= f.time).saturating_sub(1);
            let j = out.reference.demo_frames[k].min(demo.frames.len() - 1);
            line += &format!("\n    demo frame {j}:");
            for (o, obj) in demo.objects.iter().enumerate() {
                if obj.name.starts_with("distractor") {
                    continue;
                }
                let x = demo.frames[j].objects[o];
                let p = x.translation.vector;
                line += &format!(" {} [{:.3} {:.3} {:.3}]", obj.name, p.x, p.y, p.z);
                if let Ok(z) = std::env::var("TIP") {
                    let t = x * nalgebra::Point3::new(0.0, 0.0, z.parse::<f64>().unwrap());
                    line += &format!(" tip [{:.3} {:.3} {:.3}]", t.x, t.y, t.z);
                }
                // The object in the right hand frame, robot (hand base) against human
                // (wrist): the rotation between the two [deg].
                if let Some((_, i)) = roles.iter().find(|(r, _)| r == &obj.name) {
                    let rh = robot.side(scenes::description::Side::Right).hand_base;
                    let r = f.links[rh].inverse() * f.objects[*i];
                    let hm = demo.frames[j].wrists[1].inverse() * x;
                    line += &format!(
                        " in-hand rot diff {:.1} deg",
                        r.rotation.angle_to(&hm.rotation).to_degrees()
                    );
                    // The object in the human palm frame (the wrist frame's rotation at the
                    // palm centre, as `adapt` places the robot palm) [mm], to compare with
                    // the robot's `in palm` above.
                    let s = if x.translation.y < 0.0 { 1 } else { 0 };
                    let kp = &demo.frames[j].hands[s];
                    let pc = baselines::objretarget::adapt::palm_centre(kp);
                    let palm = nalgebra::Isometry3::from_parts(
                        nalgebra::Translation3::from(pc.coords),
                        demo.frames[j].wrists[s].rotation,
                    );
                    let v = (palm.inverse() * x).translation.vector * 1e3;
                    line += &format!(" in human palm [{:.0} {:.0} {:.0}]", v.x, v.y, v.z);
                }
            }
            // The fingertips' heights above the table [mm], thumb … little: the human's at
            // the followed frame, then both robot hands' now.
            let tips = |s: usize| -> String {
                let h: Vec<String> = scenes::human::FINGERTIPS
                    .iter()
                    .map(|&k| format!("{:.0}", demo.frames[j].hands[s][k].z * 1e3))
                    .collect();
                let side = if s == 0 { &robot.left } else { &robot.right };
                let r: Vec<String> = side
                    .fingertips
                    .iter()
                    .map(|&l| format!("{:.0}", f.links[l].translation.vector.z * 1e3))
                    .collect();
                format!("human [{}] robot [{}]", h.join(" "), r.join(" "))
            };
            line += &format!("\n    tips z L {} | R {}", tips(0), tips(1));
            let hp = baselines::objretarget::adapt::palm_centre(&demo.frames[j].hands[1]);
            line += &format!(" | human R palm [{:.3} {:.3} {:.3}]", hp.x, hp.y, hp.z);
            let rp = f.links[robot.right.palm_center].rotation;
            line += &format!(
                " rot robot vs human palm {:.1} deg",
                rp.angle_to(&demo.frames[j].wrists[1].rotation).to_degrees()
            );
            let ax = |v: nalgebra::Vector3<f64>| {
                let w = rp * v;
                format!("[{:.2} {:.2} {:.2}]", w.x, w.y, w.z)
            };
            line += &format!(
                ", robot R palm normal {} fingers {}",
                ax(nalgebra::Vector3::x()),
                ax(nalgebra::Vector3::z())
            );
        }
        println!("{line}");
    }
    println!("health {:?}", log.health);
    // pour_water: the fraction of the water in the container at the end.
    if let (Some(last), "pour_water") = (log.frames.last(), task.id()) {
        println!(
            "water in the container {:.2}",
            tasks::pour_water::poured_fraction(&scene, last)
        );
    }
    println!("outcome {:?}", task.evaluate(&scene, &log));
}
