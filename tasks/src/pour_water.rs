//! **Pour water.**
//!
//! *Task.* The right hand picks up a bottle holding water (60 damped balls), pours into a cup
//! (rolling the wrist so the mouth tips over the cup) and puts the bottle back where it stood.
//!
//! *Randomizations (per trial, seeded by task and trial).* Container (cup) x ∈ [0.50, 0.56] m,
//! y ∈ [−0.22, −0.14] m; bottle x ∈ [0.34, 0.44] m, y ∈ [−0.46, −0.34] m; two distractors.
//! The bottle's frame is turned so its x axis points at the cup (it is round; the frame names
//! the pouring direction). The bottle position is kept only if its grasp, pour and return
//! poses are reachable.
//!
//! *Success (after a 1 s settle).* Stage 1 "water in container": at least 50 % of the water
//! balls lie inside the cup's cavity. Stage 2 "bottle returned upright": the bottle stands
//! within 15° of vertical, within 5 cm of its start, released and at rest. Failure labels:
//! spilled (stage 1); stage 2 as for any placement (a bottle knocked over counts as dropped
//! or wrong region).

use crate::layout::{LayoutError, Placement, PlacementRequest};
use crate::oracle::{self, Grip, Style};
use crate::success::{
    self, FailureLabel, Outcome, Stage, at_rest, fraction_in_cavity, released, tilt,
};
use crate::task::{self, Layout, Sampler, Step, Task, TaskScene};
use nalgebra::{Isometry3, Point3, Vector3};
use scenes::config::PhysicsConfig;
use scenes::description::Side;
use scenes::executor::{EpisodeLog, Frame};
use scenes::library::{self, CONTAINER_CAVITY};
use scenes::robot::RobotModel;
use scenes::world::WorldError;
use std::sync::Arc;

pub struct PourWater;

/// Water balls in the bottle.
pub const WATER_BALLS: usize = 60;
/// Fraction of the water that must reach the cup.
pub const POURED_FRACTION: f64 = 0.5;
/// Largest tilt [rad] and distance from its start [m] of the returned bottle.
pub const UPRIGHT_TILT: f64 = 0.26;
pub const RETURN_DISTANCE: f64 = 0.05;
/// Pouring tilt [rad] and how long it is held [s].
const POUR_ANGLE: f64 = 1.9;
const POUR_HOLD: f64 = 1.5;
/// The bottle's mouth (the centre of its open top) in its frame [m], and where the pour puts
/// it: this far above the cup's rim, over its centre [m].
const MOUTH: [f64; 3] = [0.0, 0.0, 0.20];
const MOUTH_OVER_RIM: f64 = 0.03;
/// Bottle outer diameter [m] (60 mm inside, 3 mm walls).
const BOTTLE_DIAMETER: f64 = 0.066;

/// The oracle's grip: side wrap 7 cm up, palm on the side away from the cup.
pub fn bottle_grip() -> Grip {
    let mut g = Grip::opposed(Style::Side, BOTTLE_DIAMETER, 0.07, Some(Vector3::x()));
    g.signed = true;
    g.axis_tolerance = 0.0;
    // The stage asks for the bottle back upright (see `Grip::upright`).
    g.upright = true;
    g
}

/// The fraction of the water balls inside the container's cavity at `frame` (stage 1 asks
/// for at least [`POURED_FRACTION`]).
pub fn poured_fraction(scene: &TaskScene, frame: &Frame) -> f64 {
    let cup = frame.objects[scene.object("container")];
    let water: Vec<Vector3<f64>> = scene
        .group("water")
        .iter()
        .map(|&i| frame.objects[i].translation.vector)
        .collect();
    fraction_in_cavity(&cup, &CONTAINER_CAVITY, &water, 0.0)
}

/// The bottle's start pose: at its placement, x axis towards the cup.
fn bottle_pose(layout: &Layout) -> Isometry3<f64> {
    let b = layout.pose("bottle").translation.vector;
    let c = layout.pose("container").translation.vector;
    let d = c - b;
    Isometry3::new(b, Vector3::z() * d.y.atan2(d.x))
}

/// Where the tilted bottle's mouth goes: over the cup's centre, a little above its rim.
fn pour_point(container: &Isometry3<f64>) -> Point3<f64> {
    let rim = match CONTAINER_CAVITY {
        library::Cavity::Box { rim, .. } | library::Cavity::Cylinder { rim, .. } => rim,
    };
    container * Point3::new(0.0, 0.0, rim + MOUTH_OVER_RIM)
}

impl Task for PourWater {
    fn id(&self) -> &'static str {
        "pour_water"
    }
    fn stage_names(&self) -> &'static [&'static str] {
        &["water in container", "bottle returned upright"]
    }
    fn sample_layout(&self, robot: &RobotModel, trial: u64) -> Result<Layout, LayoutError> {
        task::sample_with_retries(self.id(), trial, |s: &mut Sampler| {
            s.place(
                &[PlacementRequest {
                    name: "container".into(),
                    radius: 0.06,
                    x: [0.50, 0.56],
                    y: [-0.22, -0.14],
                    yaw: [0.0, 0.0],
                }],
                &task::anywhere,
            )?;
            let reach = |placed: &[Placement], p: &Placement| {
                let c = placed[0].pose;
                let d = c.translation.vector - p.pose.translation.vector;
                let b = Isometry3::new(p.pose.translation.vector, Vector3::z() * d.y.atan2(d.x));
                oracle::feasible_heading(
                    robot,
                    Side::Right,
                    &b,
                    &bottle_grip(),
                    &[
                        oracle::Later::Pour {
                            mouth: MOUTH.into(),
                            over: pour_point(&c),
                            angle: POUR_ANGLE,
                        },
                        oracle::Later::At(b),
                    ],
                )
                .is_some()
            };
            s.place(
                &[PlacementRequest {
                    name: "bottle".into(),
                    radius: task::GRASP_CLEARANCE,
                    x: [0.34, 0.44],
                    y: [-0.46, -0.34],
                    yaw: [0.0, 0.0],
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
            b.object("container", library::container(layout.pose("container")))?;
            let bottle = b.object("bottle", library::bottle(bottle_pose(layout)))?;
            let water = library::fill_with_water(&mut b.world, bottle, WATER_BALLS)?;
            b.group("water", water);
            Ok(())
        })
    }
    fn script(&self, layout: &Layout) -> Vec<Step> {
        let b = bottle_pose(layout);
        let c = layout.pose("container");
        vec![
            Step::Grasp {
                hand: Side::Right,
                object: "bottle".into(),
            },
            Step::Pour {
                hand: Side::Right,
                object: "bottle".into(),
                mouth: MOUTH.into(),
                over: pour_point(&c),
                angle: POUR_ANGLE,
                hold: POUR_HOLD,
            },
            Step::Carry {
                hand: Side::Right,
                object: "bottle".into(),
                to: b,
                lift: 0.03,
                // The bottle may come back within 3 cm of where it stood (the stage allows 5).
                slack: 0.03,
            },
            Step::Release {
                hand: Side::Right,
                object: "bottle".into(),
            },
        ]
    }
    fn evaluate(&self, scene: &TaskScene, log: &EpisodeLog) -> Outcome {
        let (Some(last), None) = (log.frames.last(), &log.health) else {
            return Outcome::physics_invalid(self.stage_names());
        };
        let poured = poured_fraction(scene, last) >= POURED_FRACTION;
        let b = scene.object("bottle");
        let start = bottle_pose(&scene.layout);
        let bp = last.objects[b];
        let returned = tilt(&bp) <= UPRIGHT_TILT
            && (bp.translation.vector - start.translation.vector)
                .xy()
                .norm()
                <= RETURN_DISTANCE
            && released(last, b)
            && at_rest(&log.frames, b);
        Outcome::from_stages(
            vec![
                Stage {
                    name: self.stage_names()[0].into(),
                    success: poured,
                },
                Stage {
                    name: self.stage_names()[1].into(),
                    success: returned,
                },
            ],
            |k| {
                if k == 0 {
                    if success::max_rise(&log.frames, b) < success::LIFTED {
                        FailureLabel::MissedGrasp
                    } else {
                        FailureLabel::Spilled
                    }
                } else {
                    success::placement_failure(&log.frames, b, &start.translation.vector)
                }
            },
        )
    }
    fn grip(&self, _object: &str) -> Grip {
        bottle_grip()
    }
}
