//! Development aid: registers each demo object's first-frame cloud onto the trial scene's
//! cloud as the ORION-style baseline does and prints how far the result is from the tracked
//! poses' relation (a diagnostic only; the method never reads the poses).
//! `cargo run --release -p baselines --example registration_check [TRIAL]`.

use baselines::registration::{RegistrationParams, register};
use tasks::fixture::TrialSetup;
use tasks::perception::PerceptionConfig;

fn main() {
    let trial: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    for id in tasks::registry::ids() {
        let setup = TrialSetup::new(id, trial, &PerceptionConfig::default()).expect("trial");
        let (task, od, os) = (&setup.task, &setup.demo, &setup.observed);
        for o in od.objects() {
            let Some(s) = os.object(o.name()) else {
                continue;
            };
            let truth = s.pose() * o.pose().inverse();
            match register(o.cloud(), s.cloud(), &RegistrationParams::default()) {
                Some(r) => {
                    let t = r.transform;
                    // Error at the object's centre.
                    let c = o.pose().translation.vector;
                    let e =
                        (t * nalgebra::Point3::from(c) - truth * nalgebra::Point3::from(c)).norm();
                    println!(
                        "{} {}: {}/{} pts, fitness {:.2}, centre error {:.3} m, rotation error {:.2} rad",
                        task.id(),
                        o.name(),
                        o.cloud().len(),
                        s.cloud().len(),
                        r.fitness,
                        e,
                        t.rotation.angle_to(&truth.rotation)
                    );
                }
                None => println!(
                    "{} {}: {}/{} pts, no registration",
                    task.id(),
                    o.name(),
                    o.cloud().len(),
                    s.cloud().len()
                ),
            }
        }
    }
}
