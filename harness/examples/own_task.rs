//! A task of your own, added without touching the project's crates: this one file, and the
//! one registry line in `main`. Every `objr` command takes it, the oracle and every method
//! included:
//!
//! ```sh
//! cargo run --release --example own_task -- scene --task lemon_on_tray --seed 0
//! cargo run --release --example own_task -- run --task lemon_on_tray --method direct,objretarget --trials 2 --out runs/lemon
//! ```
//!
//! **Lemon on tray.** *Task.* The right hand takes a lemon from the table and puts it onto a
//! tray. *Randomizations (per trial, seeded by task and trial).* Tray centre x ∈ [0.44,
//! 0.54] m, y ∈ [−0.05, 0.08] m, yaw ±0.3 rad; lemon x ∈ [0.34, 0.48] m, y ∈ [−0.38, −0.20] m,
//! yaw 90° ± 0.4 rad (bimanual_place's lemon region); the lemon is kept only if its grasp and
//! place are reachable. *Success (after the settle).* "lemon on tray": the lemon's centre lies
//! over the tray's inside (up to 4 cm above its floor), the hand has let go, and it is at rest.
//! The lemon, its grip and the predicates come from the project's library, so this file only
//! says what the task is. `harness/tests/own_task.rs` runs it through `objr scene` and
//! `objr run`. Measured (`scene --task lemon_on_tray --seed S --json`, S = 0…9): the oracle
//! completes all ten from the truth; `run --method direct,objretarget,okami,orion --trials 2`
//! plans every trial and, as on the built-in tasks at the default perception, completes none
//! (six drops, two missed grasps).

use nalgebra::{Isometry3, Point3};
use scenes::config::PhysicsConfig;
use scenes::description::Side;
use scenes::executor::EpisodeLog;
use scenes::library::{self, LEMON_SEMI_AXES, TRAY_CAVITY};
use scenes::robot::RobotModel;
use scenes::world::WorldError;
use std::process::ExitCode;
use std::sync::Arc;
use tasks::layout::{LayoutError, Placement, PlacementRequest};
use tasks::oracle::{self, Grip};
use tasks::success::{self, Outcome, Stage, at_rest, in_cavity, released};
use tasks::task::{self, Layout, Sampler, Step, Task, TaskScene};

/// Lift over the tray's 2 cm rim with margin [m].
const LIFT: f64 = 0.10;

/// The task.
pub struct LemonOnTray;

/// Where the lemon is put: its frame 1 cm above the tray's floor at the tray's centre.
fn target(tray: &Isometry3<f64>, lemon: &Isometry3<f64>) -> Isometry3<f64> {
    let p = tray * Point3::new(0.0, 0.0, 0.01);
    Isometry3::from_parts(p.coords.into(), lemon.rotation)
}

/// The right hand's lemon grip (bimanual_place's).
fn lemon_grip() -> Grip {
    tasks::bimanual_place::grip("lemon")
}

impl Task for LemonOnTray {
    fn id(&self) -> &'static str {
        "lemon_on_tray"
    }
    fn stage_names(&self) -> &'static [&'static str] {
        &["lemon on tray"]
    }
    fn sample_layout(&self, robot: &RobotModel, trial: u64) -> Result<Layout, LayoutError> {
        task::sample_with_retries(self.id(), trial, |s: &mut Sampler| {
            s.place(
                &[PlacementRequest {
                    name: "tray".into(),
                    radius: 0.16,
                    x: [0.44, 0.54],
                    y: [-0.05, 0.08],
                    yaw: [-0.3, 0.3],
                }],
                &task::anywhere,
            )?;
            let reach = |placed: &[Placement], p: &Placement| {
                oracle::feasible_heading(
                    robot,
                    Side::Right,
                    &p.pose,
                    &lemon_grip(),
                    &[oracle::Later::At(target(&placed[0].pose, &p.pose))],
                )
                .is_some()
            };
            s.place(
                &[PlacementRequest {
                    name: "lemon".into(),
                    radius: task::GRASP_CLEARANCE,
                    x: [0.34, 0.48],
                    y: [-0.38, -0.20],
                    yaw: [90f64.to_radians() - 0.4, 90f64.to_radians() + 0.4],
                }],
                &reach,
            )?;
            Ok(())
        })
    }
    fn build(
        &self,
        robot: Arc<RobotModel>,
        physics: PhysicsConfig,
        layout: &Layout,
    ) -> Result<TaskScene, WorldError> {
        TaskScene::build(robot, physics, layout, |b| {
            b.object("tray", library::tray(layout.pose("tray")))?;
            b.object("lemon", library::lemon(layout.pose("lemon")))?;
            Ok(())
        })
    }
    fn script(&self, layout: &Layout) -> Vec<Step> {
        let to = target(&layout.pose("tray"), &layout.pose("lemon"));
        vec![
            Step::Grasp {
                hand: Side::Right,
                object: "lemon".into(),
            },
            Step::Carry {
                hand: Side::Right,
                object: "lemon".into(),
                to,
                lift: LIFT,
                slack: 0.04,
            },
            Step::Release {
                hand: Side::Right,
                object: "lemon".into(),
            },
        ]
    }
    fn evaluate(&self, scene: &TaskScene, log: &EpisodeLog) -> Outcome {
        let (Some(last), None) = (log.frames.last(), &log.health) else {
            return Outcome::physics_invalid(self.stage_names());
        };
        let lemon = scene.object("lemon");
        let tray = last.objects[scene.object("tray")];
        let centre = (last.objects[lemon] * Point3::new(0.0, 0.0, LEMON_SEMI_AXES[2])).coords;
        let ok = in_cavity(&tray, &TRAY_CAVITY, &centre, 0.04)
            && released(last, lemon)
            && at_rest(&log.frames, lemon);
        Outcome::from_stages(
            vec![Stage {
                name: self.stage_names()[0].into(),
                success: ok,
            }],
            |_| {
                success::placement_failure(
                    &log.frames,
                    lemon,
                    &scene.layout.pose("tray").translation.vector,
                )
            },
        )
    }
    fn grip(&self, _object: &str) -> Grip {
        lemon_grip()
    }
}

/// The registry line.
pub const MINE: tasks::registry::Factory = || Box::new(LemonOnTray);

fn main() -> ExitCode {
    harness::cli::main_with(&harness::cli::Extensions {
        tasks: &[MINE],
        ..Default::default()
    })
}
