//! **Sequential place.**
//!
//! *Task.* The right hand puts two drink cartons onto a tray, one after the other: carton 1
//! into the tray's left half, then carton 2 into its right half.
//!
//! *Randomizations (per trial, seeded by task and trial).* Tray centre x ∈ [0.50, 0.56] m,
//! y ∈ [−0.22, −0.17] m, yaw ±0.2 rad; carton 1 x ∈ [0.33, 0.41] m, y ∈ [−0.47, −0.42] m;
//! carton 2 beside it on its left, 10–13 cm away, x within ±3 cm; both yaw 90° ± 20° (the
//! 40 mm side faces the arm); two distractors anywhere on the table front.
//! (Regions: where the right hand's side wrap reaches, mapped with `examples/reach_map.rs`.)
//! Every carton position is kept only if its grasp, pre-grasp and place poses are reachable.
//!
//! *Success (after a 1 s settle).* Stage 1 "carton 1 on tray": carton 1's bottom (1 cm up
//! its axis) lies inside the tray's cavity, the hand has let go and it is at rest; stage 2 the
//! same for carton 2. Failure labels: missed grasp (never lifted 2 cm), timeout (still held),
//! dropped (left the hand more than 8 cm from its slot), wrong region.

use crate::layout::{LayoutError, Placement, PlacementRequest};
use crate::oracle::{self, Grip};
use crate::success::{self, Outcome, Stage, at_rest, in_cavity, released};
use crate::task::{self, Layout, Sampler, Step, Task, TaskScene};
use nalgebra::{Isometry3, Point3, Vector3};
use scenes::config::PhysicsConfig;
use scenes::description::Side;
use scenes::executor::EpisodeLog;
use scenes::library::{self, CARTON_SIZE, TRAY_CAVITY};
use scenes::robot::RobotModel;
use scenes::world::WorldError;
use std::sync::Arc;

pub struct SequentialPlace;

const CARTONS: [&str; 2] = ["carton_1", "carton_2"];
/// Slots in the tray frame: far half first (the hand carrying carton 2 then stays clear of
/// carton 1).
const SLOTS: [[f64; 2]; 2] = [[0.0, 0.05], [0.0, -0.05]];
/// Carton footprint radius (its half diagonal 33 mm, rounded up) [m] and how far carton 2
/// stands to the left of carton 1 (centre to centre) [m].
const CARTON_RADIUS: f64 = 0.035;
const CARTON_GAP: [f64; 2] = [0.10, 0.13];
/// Lift: the carried carton's bottom clears the other carton (105 mm) [m].
const LIFT: f64 = 0.15;

/// The oracle's grip: side wrap of the 40 mm side, 5 cm up, the carton 1 cm nearer the wrist
/// than the box of the reference power grasp (closing pushes the taller carton towards the
/// wrist until it tilts against the hand base; starting it there, trials 0–19 went from 9 to
/// 13 of 20).
pub fn carton_grip() -> Grip {
    let mut g = Grip::side(CARTON_SIZE[0], 0.05, Some(Vector3::x()));
    g.centre_in_hand.z = 0.125;
    g
}

fn slot(tray: &Isometry3<f64>, i: usize, carton_yaw: &Isometry3<f64>) -> Isometry3<f64> {
    let p = tray * Point3::new(SLOTS[i][0], SLOTS[i][1], TRAY_CAVITY_FLOOR);
    Isometry3::from_parts(p.coords.into(), carton_yaw.rotation)
}

const TRAY_CAVITY_FLOOR: f64 = match TRAY_CAVITY {
    library::Cavity::Box { floor, .. } | library::Cavity::Cylinder { floor, .. } => floor,
};

fn point_up(pose: &Isometry3<f64>, z: f64) -> Vector3<f64> {
    (pose * Point3::new(0.0, 0.0, z)).coords
}

impl Task for SequentialPlace {
    fn id(&self) -> &'static str {
        "sequential_place"
    }
    fn stage_names(&self) -> &'static [&'static str] {
        &["carton_1 on tray", "carton_2 on tray"]
    }
    fn sample_layout(&self, robot: &RobotModel, trial: u64) -> Result<Layout, LayoutError> {
        task::sample_with_retries(self.id(), trial, |s: &mut Sampler| {
            s.place(
                &[PlacementRequest {
                    name: "tray".into(),
                    radius: 0.155,
                    x: [0.50, 0.56],
                    y: [-0.22, -0.17],
                    yaw: [-0.2, 0.2],
                }],
                &task::anywhere,
            )?;
            // Carton 1 on the right, carton 2 beside it to the left: the hand wraps each from its
            // right (−y) side, so taking the right one first keeps the hand clear of the other.
            for (i, c) in CARTONS.iter().enumerate() {
                let reach = move |placed: &[Placement], p: &Placement| {
                    let tray = placed[0].pose;
                    oracle::feasible_heading(
                        robot,
                        Side::Right,
                        &p.pose,
                        &carton_grip(),
                        &[oracle::Later::At(slot(&tray, i, &p.pose))],
                    )
                    .is_some()
                };
                let (x, y) = match s.placed().iter().find(|p| p.name == CARTONS[0]) {
                    None => ([0.33, 0.41], [-0.47, -0.42]),
                    Some(first) => {
                        let f = first.pose.translation.vector;
                        (
                            [f.x - 0.03, f.x + 0.03],
                            [f.y + CARTON_GAP[0], f.y + CARTON_GAP[1]],
                        )
                    }
                };
                s.place(
                    &[PlacementRequest {
                        name: (*c).into(),
                        radius: CARTON_RADIUS,
                        x,
                        y,
                        yaw: [90f64.to_radians() - 0.35, 90f64.to_radians() + 0.35],
                    }],
                    &reach,
                )?;
            }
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
            for c in CARTONS {
                b.object(c, library::carton(c, layout.pose(c)))?;
            }
            Ok(())
        })
    }
    fn script(&self, layout: &Layout) -> Vec<Step> {
        let tray = layout.pose("tray");
        let mut steps = vec![];
        for (i, c) in CARTONS.iter().enumerate() {
            steps.push(Step::Grasp {
                hand: Side::Right,
                object: (*c).into(),
            });
            steps.push(Step::Carry {
                hand: Side::Right,
                object: (*c).into(),
                to: slot(&tray, i, &layout.pose(c)),
                lift: LIFT,
                slack: 0.03,
            });
            steps.push(Step::Release {
                hand: Side::Right,
                object: (*c).into(),
            });
        }
        steps
    }
    fn evaluate(&self, scene: &TaskScene, log: &EpisodeLog) -> Outcome {
        let Some(last) = log.frames.last() else {
            return Outcome::physics_invalid(self.stage_names());
        };
        if log.health.is_some() {
            return Outcome::physics_invalid(self.stage_names());
        }
        let tray = last.objects[scene.object("tray")];
        let stages: Vec<Stage> = CARTONS
            .iter()
            .zip(self.stage_names())
            .map(|(c, name)| {
                let i = scene.object(c);
                let on = in_cavity(&tray, &TRAY_CAVITY, &point_up(&last.objects[i], 0.01), 0.0);
                Stage {
                    name: (*name).into(),
                    success: on && released(last, i) && at_rest(&log.frames, i),
                }
            })
            .collect();
        Outcome::from_stages(stages, |k| {
            let c = scene.object(CARTONS[k]);
            let target = slot(
                &scene.layout.pose("tray"),
                k,
                &scene.layout.pose(CARTONS[k]),
            );
            success::placement_failure(&log.frames, c, &target.translation.vector)
        })
    }
    fn grip(&self, _object: &str) -> Grip {
        carton_grip()
    }
}
