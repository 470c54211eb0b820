//! **Soft place.**
//!
//! *Task.* The right hand grasps a plush toy (a soft lattice of welded balls that squashes in
//! the grip) and puts it into a basket.
//!
//! *Randomizations (per trial, seeded by task and trial).* Basket centre x ∈ [0.46, 0.56] m,
//! y ∈ [−0.04, 0.08] m, yaw ±0.25 rad; toy x ∈ [0.30, 0.42] m, y ∈ [−0.32, −0.18] m, yaw
//! −30° ± 0.3 rad; two distractors. The toy position is kept only if its grasp, pre-grasp and
//! place poses are reachable. The toy's two-ball axis faces the right hand's natural reach
//! (−30°), so the grasp heading need not turn far from it, and the toy lies close enough to
//! the middle that the right shoulder joint (joint 1) stays off its +3.1 rad limit: further
//! out (y < −0.3) grasps end with joint 1 at the limit, the straight lift fails, and the
//! joint-space fallback swings the arm to another IK branch and flings the toy.
//!
//! *Success (after a 1 s settle).* "toy in basket": at least 75 % of the toy's balls lie inside
//! the basket's cavity (up to 3 cm over the rim: a toy may stick out), no hand link touches any
//! ball, and the toy is at rest. Failure labels: missed grasp (no ball lifted 2 cm), timeout,
//! dropped, wrong region.

use crate::layout::{LayoutError, Placement, PlacementRequest};
use crate::oracle::{self, Grip, Style};
use crate::success::{self, Outcome, Stage, at_rest, fraction_in_cavity, released};
use crate::task::{self, Layout, Sampler, Step, Task, TaskScene};
use nalgebra::{Isometry3, Point3, Vector3};
use scenes::config::PhysicsConfig;
use scenes::description::Side;
use scenes::executor::EpisodeLog;
use scenes::library::{self, BASKET_CAVITY, PLUSH_BALL_RADIUS};
use scenes::robot::RobotModel;
use scenes::world::{World, WorldError};
use std::collections::BTreeMap;
use std::sync::Arc;

pub struct SoftPlace;

/// Lift over the 12 cm basket wall with margin [m].
const LIFT: f64 = 0.17;
/// Fraction of the toy's balls that must end in the basket.
pub const IN_BASKET_FRACTION: f64 = 0.75;

/// The oracle's grip on the toy: the opposed grasp across its two-ball (80 mm) side, which
/// the soft lattice lets the fingers squeeze.
pub fn toy_grip() -> Grip {
    let mut g = Grip::opposed(
        Style::Top {
            pitch: 32f64.to_radians(),
        },
        4.0 * PLUSH_BALL_RADIUS,
        2.0 * PLUSH_BALL_RADIUS,
        Some(Vector3::x()),
    );
    // The soft lattice wants a gentler, slower squeeze (the apple's raised an energy spike),
    // and sits 2 mm further from the palm and 4 mm deeper along the fingers than the
    // diameter rule puts it (grasp_probe: 7/10; the rule's centre lets the curling fingers
    // push the toy back out under the thumb). Across the fingers it sits 14 mm further
    // towards the index than the apple (26 mm): the opposed thumb pushes the 100 mm-wide
    // toy towards the pinky, and from the apple's 12 mm it slid out sideways (first contact
    // on the middle finger, then ring, pinky: oracle sweep 14/20 missed or dropped). Measured
    // over soft_place trials 0–39: 24 mm 34/40, 26 mm 40/40, 27–28 mm 38–39/40, 33 mm
    // 14/20, 36 mm 6/20 (dropped).
    g.centre_in_hand = Vector3::new(0.066, 0.026, 0.15);
    g.closed = [1.308, 0.2, 0.5, 0.5, 0.5, 0.5];
    g.close_time = 1.5;
    g
}

fn target(basket: &Isometry3<f64>, toy: &Isometry3<f64>) -> Isometry3<f64> {
    let p = basket * Point3::new(0.0, 0.0, 0.03);
    Isometry3::from_parts(p.coords.into(), toy.rotation)
}

impl Task for SoftPlace {
    fn id(&self) -> &'static str {
        "soft_place"
    }
    fn stage_names(&self) -> &'static [&'static str] {
        &["toy in basket"]
    }
    fn sample_layout(&self, robot: &RobotModel, trial: u64) -> Result<Layout, LayoutError> {
        task::sample_with_retries(self.id(), trial, |s: &mut Sampler| {
            s.place(
                &[PlacementRequest {
                    name: "basket".into(),
                    radius: 0.19,
                    x: [0.46, 0.56],
                    y: [-0.04, 0.08],
                    yaw: [-0.25, 0.25],
                }],
                &task::anywhere,
            )?;
            let reach = |placed: &[Placement], p: &Placement| {
                oracle::feasible_heading(
                    robot,
                    Side::Right,
                    &p.pose,
                    &toy_grip(),
                    &[oracle::Later::At(target(&placed[0].pose, &p.pose))],
                )
                .is_some()
            };
            s.place(
                &[PlacementRequest {
                    name: "toy".into(),
                    radius: task::GRASP_CLEARANCE,
                    x: [0.30, 0.42],
                    y: [-0.32, -0.18],
                    yaw: [-30f64.to_radians() - 0.3, -30f64.to_radians() + 0.3],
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
            b.object("basket", library::basket(layout.pose("basket")))?;
            let toy = library::add_plush(&mut b.world, layout.pose("toy"))?;
            b.group("toy", toy);
            Ok(())
        })
    }
    fn script(&self, layout: &Layout) -> Vec<Step> {
        let to = target(&layout.pose("basket"), &layout.pose("toy"));
        vec![
            Step::Grasp {
                hand: Side::Right,
                object: "toy".into(),
            },
            Step::Carry {
                hand: Side::Right,
                object: "toy".into(),
                to,
                lift: LIFT,
                slack: 0.04,
            },
            Step::Release {
                hand: Side::Right,
                object: "toy".into(),
            },
        ]
    }
    fn evaluate(&self, scene: &TaskScene, log: &EpisodeLog) -> Outcome {
        let (Some(last), None) = (log.frames.last(), &log.health) else {
            return Outcome::physics_invalid(self.stage_names());
        };
        let balls = scene.group("toy");
        let basket = last.objects[scene.object("basket")];
        let centres: Vec<Vector3<f64>> = balls
            .iter()
            .map(|&b| last.objects[b].translation.vector)
            .collect();
        let inside = fraction_in_cavity(&basket, &BASKET_CAVITY, &centres, 0.03);
        let ok = inside >= IN_BASKET_FRACTION
            && balls.iter().all(|&b| released(last, b))
            && balls.iter().all(|&b| at_rest(&log.frames, b));
        Outcome::from_stages(
            vec![Stage {
                name: self.stage_names()[0].into(),
                success: ok,
            }],
            |_| {
                // The ball that rose most stands for the toy.
                let b = *balls
                    .iter()
                    .max_by(|a, b| {
                        success::max_rise(&log.frames, **a)
                            .total_cmp(&success::max_rise(&log.frames, **b))
                    })
                    .unwrap_or(&balls[0]);
                success::placement_failure(
                    &log.frames,
                    b,
                    &scene.layout.pose("basket").translation.vector,
                )
            },
        )
    }
    fn grip(&self, _object: &str) -> Grip {
        toy_grip()
    }
    fn true_pose(
        &self,
        roles: &BTreeMap<String, Vec<usize>>,
        layout: &Layout,
        world: &World,
        object: &str,
    ) -> Isometry3<f64> {
        if object != "toy" {
            return world.object_pose(roles[object][0]);
        }
        // The toy's frame (the lattice's bottom centre) from its first ball's true position,
        // turned as it was laid out.
        let toy = layout.pose("toy");
        let first = world.object_pose(roles["toy"][0]).translation.vector;
        let offset = toy.rotation * Vector3::new(-0.02, -0.03, PLUSH_BALL_RADIUS);
        Isometry3::from_parts((first - offset).into(), toy.rotation)
    }
}
