//! **Drawer close.**
//!
//! *Task.* The right hand puts a medicine box into the open drawer of a small cabinet, then
//! pushes the drawer shut with the flat palm.
//!
//! *Randomizations (per trial, seeded by task and trial).* Cabinet centre x ∈ [0.46, 0.51] m,
//! y ∈ [−0.16, −0.08] m, yaw ±0.15 rad (front towards the robot); drawer opening ∈
//! [0.13, 0.17] m; medicine box x ∈ [0.28, 0.38] m, y ∈ [−0.48, −0.38] m, yaw 90° ± 20°; two
//! distractors. The cabinet is kept only if the push that closes its drawer is reachable both
//! as the oracle makes it (a fist) and as the demonstrations show it (a flat palm), the box
//! only if its grasp and its place in the drawer are. Why so near: measured with the
//! `push_reach` example, a flat-palm push reaches the closed drawer only for cabinets at
//! x ≤ 0.48–0.52 m (the right shoulder is 0.37 m above the table); the box's range keeps it
//! clear of the cabinet and the open drawer.
//!
//! *Success (after a 1 s settle).* Stage 1 "box in drawer": the box's bottom (1 cm up its
//! axis) lies inside the drawer's cavity, released, at rest. Stage 2 "drawer closed": the
//! drawer is within 1 cm of its closed stop. Failure labels: stage 1 as for any placement;
//! stage 2 not closed.

use crate::layout::{LayoutError, Placement, PlacementRequest};
use crate::oracle::{self, Grip};
use crate::success::{self, FailureLabel, Outcome, Stage, at_rest, in_cavity, released};
use crate::task::{self, Layout, Sampler, Step, Task, TaskScene};
use nalgebra::{Isometry3, Point3, Vector3};
use scenes::config::PhysicsConfig;
use scenes::description::Side;
use scenes::executor::EpisodeLog;
use scenes::library::{self, DRAWER_CAVITY, MEDICINE_BOX_SIZE};
use scenes::robot::RobotModel;
use scenes::world::WorldError;
use std::sync::Arc;

pub struct DrawerClose;

/// The drawer counts as closed within this distance of its stop [m].
pub const CLOSED_WITHIN: f64 = 0.01;
/// How far the push goes past the drawer's travel [m]: to the stop and 5 mm on (the cabinet
/// front then takes the push).
pub const PUSH_PAST_STOP: f64 = 0.005;
/// Lift over the drawer's rim (cabinet floor 12 mm + 1 mm + 100 mm walls) with margin [m].
const LIFT: f64 = 0.16;
/// Cabinet half depth [m] (its front is this far towards −x from its centre).
const CABINET_HALF_DEPTH: f64 = 0.15;
/// The drawer frame (bottom centre) x in the cabinet frame when closed, and its floor height.
const DRAWER_CLOSED_X: f64 = -0.015;
const DRAWER_Z: f64 = 0.013;

/// The oracle's grip: side wrap of the box's 30 mm side, 4 cm up.
pub fn box_grip() -> Grip {
    Grip::side(MEDICINE_BOX_SIZE[0], 0.04, Some(Vector3::x()))
}

/// Where along the drawer's exposed part (0 = its inner front, 1 = the cabinet front) the box
/// is put. Not the middle (0.5): with the cabinet within palm reach, carrying the box that
/// near the torso at the carry's lift height needs the right elbow past its limit, and the
/// oracle's joint-space fallback sagged the box onto the drawer's wall (oracle 10/20 at 0.5,
/// 15/20 at 0.75, trials 0–19).
const PLACE_ALONG: f64 = 0.75;

/// Where the box goes: `PLACE_ALONG` the drawer's exposed part, on its floor.
fn target(cabinet: &Isometry3<f64>, opening: f64, boxp: &Isometry3<f64>) -> Isometry3<f64> {
    let (inner_front, floor) = match DRAWER_CAVITY {
        library::Cavity::Box { half, floor, .. } => (DRAWER_CLOSED_X - opening - half[0], floor),
        library::Cavity::Cylinder { .. } => unreachable!("the drawer is a box"),
    };
    let x = inner_front + PLACE_ALONG * (-CABINET_HALF_DEPTH - inner_front);
    let p = cabinet * Point3::new(x, 0.0, DRAWER_Z + floor);
    Isometry3::from_parts(p.coords.into(), boxp.rotation)
}

/// Where the palm meets the drawer front (its outer face, mid-height) and the push direction,
/// for a cabinet at `cabinet` with its drawer `opening` [m] open.
pub fn push(cabinet: &Isometry3<f64>, opening: f64) -> (Point3<f64>, Vector3<f64>) {
    let front = DRAWER_CLOSED_X - opening - 0.135;
    (
        cabinet * Point3::new(front, 0.0, DRAWER_Z + 0.06),
        cabinet.rotation * Vector3::x(),
    )
}

impl Task for DrawerClose {
    fn id(&self) -> &'static str {
        "drawer_close"
    }
    fn stage_names(&self) -> &'static [&'static str] {
        &["box in drawer", "drawer closed"]
    }
    fn sample_layout(&self, robot: &RobotModel, trial: u64) -> Result<Layout, LayoutError> {
        task::sample_with_retries(self.id(), trial, |s: &mut Sampler| {
            let opening = s.param("drawer_opening", 0.13, 0.17);
            s.place(
                &[PlacementRequest {
                    name: "cabinet".into(),
                    radius: 0.23,
                    x: [0.46, 0.51],
                    y: [-0.16, -0.08],
                    yaw: [-0.15, 0.15],
                }],
                &|_, p| {
                    // The push that closes the drawer must be reachable both as the oracle
                    // makes it (a fist) and as the demonstrations show it (a flat palm).
                    let (contact, dir) = push(&p.pose, opening);
                    oracle::chain_reachable(
                        robot,
                        Side::Right,
                        &oracle::push_poses(
                            Side::Right,
                            &contact.coords,
                            &dir,
                            opening + PUSH_PAST_STOP,
                        ),
                    ) && oracle::palm_push_reachable(
                        robot,
                        Side::Right,
                        &contact.coords,
                        &dir,
                        opening + PUSH_PAST_STOP,
                    )
                },
            )?;
            // The open drawer's footprint, kept clear of everything placed later.
            let cab = s.placed()[0].pose;
            let (front, _) = push(&cab, opening);
            let mid = (front.coords + cab.translation.vector) * 0.5;
            s.fixed(Placement {
                name: "open_drawer".into(),
                pose: Isometry3::translation(mid.x, mid.y, 0.0),
                radius: 0.19,
            });
            let reach = move |placed: &[Placement], p: &Placement| {
                oracle::feasible_heading(
                    robot,
                    Side::Right,
                    &p.pose,
                    &box_grip(),
                    &[oracle::Later::At(target(&placed[0].pose, opening, &p.pose))],
                )
                .is_some()
            };
            s.place(
                &[PlacementRequest {
                    name: "medicine_box".into(),
                    radius: task::GRASP_CLEARANCE,
                    x: [0.28, 0.38],
                    y: [-0.48, -0.38],
                    yaw: [90f64.to_radians() - 0.35, 90f64.to_radians() + 0.35],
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
            let (c, d, j) = library::add_cabinet(
                &mut b.world,
                layout.pose("cabinet"),
                layout.param("drawer_opening"),
            )?;
            b.group("cabinet", vec![c]);
            b.group("drawer", vec![d]);
            b.joint("drawer", j);
            b.object(
                "medicine_box",
                library::medicine_box(layout.pose("medicine_box")),
            )?;
            Ok(())
        })
    }
    fn script(&self, layout: &Layout) -> Vec<Step> {
        let cab = layout.pose("cabinet");
        let opening = layout.param("drawer_opening");
        let (contact, direction) = push(&cab, opening);
        vec![
            Step::Grasp {
                hand: Side::Right,
                object: "medicine_box".into(),
            },
            Step::Carry {
                hand: Side::Right,
                object: "medicine_box".into(),
                to: target(&cab, opening, &layout.pose("medicine_box")),
                lift: LIFT,
                slack: 0.03,
            },
            Step::Release {
                hand: Side::Right,
                object: "medicine_box".into(),
            },
            Step::Push {
                hand: Side::Right,
                object: "drawer".into(),
                contact,
                direction,
                distance: opening + PUSH_PAST_STOP,
            },
        ]
    }
    fn evaluate(&self, scene: &TaskScene, log: &EpisodeLog) -> Outcome {
        let (Some(last), None) = (log.frames.last(), &log.health) else {
            return Outcome::physics_invalid(self.stage_names());
        };
        let b = scene.object("medicine_box");
        let drawer = last.objects[scene.object("drawer")];
        let bottom = (last.objects[b] * Point3::new(0.0, 0.0, 0.01)).coords;
        let in_drawer = in_cavity(&drawer, &DRAWER_CAVITY, &bottom, 0.0)
            && released(last, b)
            && at_rest(&log.frames, b);
        let closed = last.object_joints[scene.joints["drawer"]] <= CLOSED_WITHIN;
        Outcome::from_stages(
            vec![
                Stage {
                    name: self.stage_names()[0].into(),
                    success: in_drawer,
                },
                Stage {
                    name: self.stage_names()[1].into(),
                    success: closed,
                },
            ],
            |k| {
                if k == 0 {
                    let t = target(
                        &scene.layout.pose("cabinet"),
                        scene.layout.param("drawer_opening"),
                        &scene.layout.pose("medicine_box"),
                    );
                    success::placement_failure(&log.frames, b, &t.translation.vector)
                } else {
                    FailureLabel::NotClosed
                }
            },
        )
    }
    fn grip(&self, _object: &str) -> Grip {
        box_grip()
    }
}
