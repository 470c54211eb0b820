//! Development aid: prints each task's observed demonstration as the OKAMI/ORION baselines
//! segment it (contact events, steps, change points, cloud sizes) and the observed scene's
//! objects. `cargo run --release -p baselines --example demo_steps [TASK] [TRIAL]`.

use baselines::segment::segment;
use tasks::fixture::TrialSetup;
use tasks::perception::PerceptionConfig;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let trial: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(0);
    for id in tasks::registry::ids() {
        if args.get(1).is_some_and(|t| t != id) {
            continue;
        }
        let setup = TrialSetup::new(id, trial, &PerceptionConfig::default()).expect("trial");
        let (task, obs) = (&setup.task, &setup.demo);
        println!(
            "== {} ({} frames at {} Hz)",
            task.id(),
            obs.frames().len(),
            obs.rate()
        );
        for (i, o) in obs.objects().iter().enumerate() {
            println!(
                "  demo object {i} {}: {} cloud points",
                o.name(),
                o.cloud().len()
            );
        }
        for c in obs.contacts() {
            println!("  contact {:?} {} {}..{}", c.hand, c.object, c.start, c.end);
        }
        let seg = segment(obs);
        // The human palm point and grasp point relative to the grasped object's cloud centroid
        // at each reach's end.
        for (h, st) in seg.steps.iter().enumerate() {
            let side = [
                scenes::description::Side::Left,
                scenes::description::Side::Right,
            ][h];
            let palms = baselines::segment::palm_points(obs, side);
            for s in st
                .iter()
                .filter(|s| s.kind == baselines::segment::StepKind::Reach)
            {
                let Some(o) = s.object else { continue };
                let ob = &obs.objects()[o];
                let c = ob
                    .centroid()
                    .map(|c| obs.frames()[s.end].objects()[o] * (ob.pose().inverse() * c));
                if let (Some(c), Some(p)) = (c, palms[s.end]) {
                    if let Some(kp) = obs.frames()[s.end].hand(side)
                        && let Some(fr) = baselines::human_map::hand_frame(kp, side)
                    {
                        let x = fr.rotation * nalgebra::Vector3::x();
                        let z = fr.rotation * nalgebra::Vector3::z();
                        let to_obj = (c.coords - fr.translation.vector).normalize();
                        println!(
                            "  hand x (palm normal) {:.2?} z {:.2?} x.(object - wrist) {:.2}",
                            x.as_slice(),
                            z.as_slice(),
                            x.dot(&to_obj)
                        );
                    }
                    let d = p - c;
                    let tip = obs.frames()[s.end]
                        .hand(side)
                        .map(|kp| (kp[4].coords + kp[8].coords) * 0.5 - c.coords);
                    println!(
                        "  reach end {} palm - centroid [{:.3} {:.3} {:.3}] grasp pt - centroid {:?} centroid z {:.3}",
                        s.end,
                        d.x,
                        d.y,
                        d.z,
                        tip.map(|t| [t.x, t.y, t.z]),
                        c.z
                    );
                }
            }
        }
        for o in 0..obs.objects().len() {
            let sp = baselines::segment::smoothed_speed(
                &baselines::segment::object_tracks(obs, o),
                obs.rate(),
            );
            let v: Vec<String> = sp
                .iter()
                .step_by(10)
                .map(|x| format!("{:.0}", x * 100.0))
                .collect();
            println!("  speed cm/s {o}: {}", v.join(" "));
        }
        println!("  change points {:?}", seg.change_points);
        println!("  relevant {:?}", seg.relevant);
        for (h, st) in seg.steps.iter().enumerate() {
            for s in st {
                if s.kind != baselines::segment::StepKind::Idle {
                    println!(
                        "  step {h} {:?} {}..{} object {:?} moved {} reference {:?} moving {}",
                        s.kind, s.start, s.end, s.object, s.moved, s.reference, s.moving
                    );
                }
            }
        }
        let sc = &setup.observed;
        for o in sc.objects() {
            println!(
                "  scene object {}: {} cloud points, centroid {:?}",
                o.name(),
                o.cloud().len(),
                o.centroid().map(|c| [c.x, c.y, c.z])
            );
        }
    }
}
