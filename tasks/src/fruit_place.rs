//! **Fruit place.**
//!
//! *Task.* The right hand takes a mango from the table and puts it into a fruit basket.
//!
//! *Randomizations (per trial, seeded by task and trial).* Fruit basket centre x ∈
//! [0.44, 0.54] m, y ∈ [−0.05, 0.08] m, yaw ±0.3 rad; mango x ∈ [0.33, 0.50] m, y ∈
//! [−0.40, −0.20] m, yaw ±0.4 rad around lying across the arm's reach; two distractors. The
//! mango position is kept only if its grasp, pre-grasp and place poses are reachable.
//!
//! *Success (after a 1 s settle).* "mango in basket": the mango's centre lies inside the
//! basket's cavity (up to 2 cm over the rim), the hand has let go and it is at rest. Failure
//! labels: missed grasp, timeout, dropped (left the hand > 8 cm from the basket centre),
//! wrong region.

use crate::layout::{LayoutError, Placement, PlacementRequest};
use crate::oracle::{self, Grip, Style};
use crate::success::{self, Outcome, Stage, at_rest, in_cavity, released};
use crate::task::{self, Layout, Sampler, Step, Task, TaskScene};
use nalgebra::{Isometry3, Point3, Vector3};
use scenes::config::PhysicsConfig;
use scenes::description::Side;
use scenes::executor::EpisodeLog;
use scenes::library::{self, FRUIT_BASKET_CAVITY, MANGO_SEMI_AXES};
use scenes::robot::RobotModel;
use scenes::world::WorldError;
use std::sync::Arc;

pub struct FruitPlace;

/// Lift over the 8 cm basket wall with margin [m].
const LIFT: f64 = 0.14;

/// The oracle's grip on the mango.
pub fn mango_grip() -> Grip {
    Grip::opposed(
        Style::Top {
            pitch: 32f64.to_radians(),
        },
        2.0 * MANGO_SEMI_AXES[1],
        MANGO_SEMI_AXES[2],
        Some(Vector3::y()),
    )
}

/// Where the mango is put: its frame 2 cm above the basket floor at the basket centre.
fn target(basket: &Isometry3<f64>, mango: &Isometry3<f64>) -> Isometry3<f64> {
    let p = basket * Point3::new(0.0, 0.0, 0.02);
    Isometry3::from_parts(p.coords.into(), mango.rotation)
}

impl Task for FruitPlace {
    fn id(&self) -> &'static str {
        "fruit_place"
    }
    fn stage_names(&self) -> &'static [&'static str] {
        &["mango in basket"]
    }
    fn sample_layout(&self, robot: &RobotModel, trial: u64) -> Result<Layout, LayoutError> {
        task::sample_with_retries(self.id(), trial, |s: &mut Sampler| {
            s.place(
                &[PlacementRequest {
                    name: "fruit_basket".into(),
                    radius: 0.17,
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
                    &mango_grip(),
                    &[oracle::Later::At(target(&placed[0].pose, &p.pose))],
                )
                .is_some()
            };
            s.place(
                &[PlacementRequest {
                    name: "mango".into(),
                    radius: task::GRASP_CLEARANCE,
                    x: [0.33, 0.50],
                    y: [-0.40, -0.20],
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
            b.object(
                "fruit_basket",
                library::fruit_basket(layout.pose("fruit_basket")),
            )?;
            b.object("mango", library::mango(layout.pose("mango")))?;
            Ok(())
        })
    }
    fn script(&self, layout: &Layout) -> Vec<Step> {
        let to = target(&layout.pose("fruit_basket"), &layout.pose("mango"));
        vec![
            Step::Grasp {
                hand: Side::Right,
                object: "mango".into(),
            },
            Step::Carry {
                hand: Side::Right,
                object: "mango".into(),
                to,
                lift: LIFT,
                slack: 0.04,
            },
            Step::Release {
                hand: Side::Right,
                object: "mango".into(),
            },
        ]
    }
    fn evaluate(&self, scene: &TaskScene, log: &EpisodeLog) -> Outcome {
        let (Some(last), None) = (log.frames.last(), &log.health) else {
            return Outcome::physics_invalid(self.stage_names());
        };
        let m = scene.object("mango");
        let basket = last.objects[scene.object("fruit_basket")];
        let centre = (last.objects[m] * Point3::new(0.0, 0.0, MANGO_SEMI_AXES[2])).coords;
        let ok = in_cavity(&basket, &FRUIT_BASKET_CAVITY, &centre, 0.02)
            && released(last, m)
            && at_rest(&log.frames, m);
        Outcome::from_stages(
            vec![Stage {
                name: self.stage_names()[0].into(),
                success: ok,
            }],
            |_| {
                success::placement_failure(
                    &log.frames,
                    m,
                    &scene.layout.pose("fruit_basket").translation.vector,
                )
            },
        )
    }
    fn grip(&self, _object: &str) -> Grip {
        mango_grip()
    }
}
