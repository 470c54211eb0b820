//! **Bimanual place.**
//!
//! *Task.* The left hand grasps an apple and the right hand a lemon; both are lifted together
//! and set down at the same time on two target spots.
//!
//! *Randomizations (per trial, seeded by task and trial).* Apple x ∈ [0.34, 0.48] m, y ∈
//! [0.20, 0.38] m; lemon x ∈ [0.34, 0.48] m, y ∈ [−0.38, −0.20] m, yaw 90° ± 0.4 rad; the
//! two targets x ∈ [0.46, 0.56] m, y ∈ ±[0.06, 0.16] m; two distractors. Each fruit position
//! is kept only if its grasp, pre-grasp and target poses are reachable.
//!
//! *Targets.* Each target is a round mat fixed to the table (`library::target_mat`, 100 mm
//! across, 2 mm thick), an object like any other: the camera sees it and the tracker follows
//! it, so a method finds where a fruit goes from its observation. (Until the mats, the targets
//! were bare coordinates in the layout that no observation carried: no method could know where
//! to put the fruit, and a trial succeeded only where the demonstration's placement, carried
//! over from the fruit's start, happened to land within 4 cm of the trial's target.)
//!
//! *Success (after a 1 s settle).* Stage 1 "lifted together": in some recorded frame both
//! fruit are at least 5 cm above their starts while each touches a robot link. Stage 2 "apple
//! at target" and stage 3 "lemon at target": the fruit's centre is within 4 cm of its target
//! (horizontally) and rests there (centre less than 1 cm above its start height: on the mat,
//! 2 mm up, not on another object or held up). "Centre" is the fruit's centre, not its frame
//! (the upright fruit's bottom): until the mats the predicates read the frame, so a lemon
//! set down rolled about its long axis (as round that way as upright) counted as 1–2 cm up
//! and up to 2 cm to the side, and failed on its target.
//! Stage 4 "both released": no robot link touches either, both at rest. Failure labels:
//! missed grasp (stage 1, a fruit never lifted), dropped (stage 1 otherwise), placement labels
//! for stages 2–3, timeout for stage 4.

use crate::layout::{LayoutError, Placement, PlacementRequest};
use crate::oracle::{self, Grip, Style};
use crate::success::{self, FailureLabel, Outcome, Stage, at_rest, released};
use crate::task::{self, Layout, Sampler, Step, Task, TaskScene};
use nalgebra::{Isometry3, Point3, Vector3};
use scenes::config::PhysicsConfig;
use scenes::description::Side;
use scenes::executor::EpisodeLog;
use scenes::library::{
    self, APPLE_SEMI_AXES, LEMON_SEMI_AXES, TARGET_MAT_RADIUS, TARGET_MAT_THICKNESS,
};
use scenes::robot::RobotModel;
use scenes::world::WorldError;
use std::sync::Arc;

pub struct BimanualPlace;

/// Both fruit must be this far above their starts at the same time [m].
pub const LIFTED_TOGETHER: f64 = 0.05;
/// Target spot radius [m].
pub const TARGET_RADIUS: f64 = 0.04;
const LIFT: f64 = 0.10;
const FRUIT: [(&str, &str, Side); 2] = [
    ("apple", "target_left", Side::Left),
    ("lemon", "target_right", Side::Right),
];
/// Each fruit's centre height above its frame (its semi-axis along z) [m], in `FRUIT` order.
const FRUIT_SEMI_HEIGHT: [f64; 2] = [APPLE_SEMI_AXES[2], LEMON_SEMI_AXES[2]];

/// The oracle's grips.
pub fn grip(fruit: &str) -> Grip {
    let top = Style::Top {
        pitch: 25f64.to_radians(),
    };
    if fruit == "apple" {
        Grip::opposed(top, 2.0 * APPLE_SEMI_AXES[0], APPLE_SEMI_AXES[2], None)
    } else {
        let mut g = Grip::opposed(
            Style::Top {
                pitch: LEMON_PITCH.to_radians(),
            },
            2.0 * LEMON_SEMI_AXES[1],
            LEMON_SEMI_AXES[2],
            Some(Vector3::x()),
        );
        g.centre_in_hand = Vector3::from(LEMON_CENTRE);
        g.preshape = LEMON_PRESHAPE;
        g.closed = LEMON_CLOSED;
        g.release = LEMON_PRESHAPE;
        g.close_time = LEMON_CLOSE_TIME;
        g.reach_window = Some(LEMON_REACH_WINDOW.to_radians());
        g.carry_turn = LEMON_CARRY_TURN.to_radians();
        g
    }
}

/// The lemon's grip: the opposed grasp with its 70 mm axis along the fingers (squeezed end
/// to end, so it cannot roll in the grip as it does held across that axis), fingers tipped
/// down 40° and the lemon 16 cm out along them. The 25° apple grip put the thumb ~18 mm into
/// the table beside this smaller fruit (it jammed); here its open thumb clears the table by
/// ~7 mm and ~5 mm of the lemon's end (hand_geometry), the thumb meets the lemon at pitch
/// ≈ 0.17 and the fingers at 0.3–0.6, and both close gently just past contact, slowly.
const LEMON_PITCH: f64 = 40.0;
const LEMON_CENTRE: [f64; 3] = [0.056, 0.012, 0.16];
const LEMON_PRESHAPE: [f64; 6] = [1.308, 0.12, 0.0, 0.0, 0.0, 0.0];
const LEMON_CLOSED: [f64; 6] = [1.308, 0.35, 0.5, 0.45, 0.5, 0.7];
const LEMON_CLOSE_TIME: f64 = 1.5;
/// Lemon headings within this many degrees of the right arm's natural reach (fingers forward,
/// turned 30° outwards) come first, even turned further from the lemon's axis: with the fingers
/// pointing across the body (headings 0.7–1.3 rad) the lemon dropped or a pad glitched in 4 of
/// 6 trials, pointing outwards (−0.4 to −0.9 rad) the lemon failed in 1 of 14.
const LEMON_REACH_WINDOW: f64 = 60.0;
/// The lemon (round about its long axis, and end-to-end symmetric) may be turned about the
/// vertical on its carry by up to this many degrees, so that outward headings reach the spots
/// in front of the body.
const LEMON_CARRY_TURN: f64 = 90.0;

/// The fruit's pose set down on its target mat: the mat's centre, on its top face, with the
/// fruit's own rotation.
fn on_spot(spot: &Isometry3<f64>, fruit: &Isometry3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(
        (spot.translation.vector + Vector3::z() * TARGET_MAT_THICKNESS).into(),
        fruit.rotation,
    )
}

impl Task for BimanualPlace {
    fn id(&self) -> &'static str {
        "bimanual_place"
    }
    fn stage_names(&self) -> &'static [&'static str] {
        &[
            "lifted together",
            "apple at target",
            "lemon at target",
            "both released",
        ]
    }
    fn sample_layout(&self, robot: &RobotModel, trial: u64) -> Result<Layout, LayoutError> {
        task::sample_with_retries(self.id(), trial, |s: &mut Sampler| {
            s.place(
                &[
                    PlacementRequest {
                        name: "target_left".into(),
                        radius: TARGET_MAT_RADIUS,
                        x: [0.46, 0.56],
                        y: [0.06, 0.16],
                        yaw: [0.0, 0.0],
                    },
                    PlacementRequest {
                        name: "target_right".into(),
                        radius: TARGET_MAT_RADIUS,
                        x: [0.46, 0.56],
                        y: [-0.16, -0.06],
                        yaw: [0.0, 0.0],
                    },
                ],
                &task::anywhere,
            )?;
            for (k, (fruit, _, side)) in FRUIT.iter().enumerate() {
                let reach = move |placed: &[Placement], p: &Placement| {
                    oracle::feasible_heading(
                        robot,
                        *side,
                        &p.pose,
                        &grip(fruit),
                        &[oracle::Later::At(on_spot(&placed[k].pose, &p.pose))],
                    )
                    .is_some()
                };
                let y = if *side == Side::Left {
                    [0.20, 0.38]
                } else {
                    [-0.38, -0.20]
                };
                s.place(
                    &[PlacementRequest {
                        name: (*fruit).into(),
                        radius: task::GRASP_CLEARANCE,
                        x: [0.34, 0.48],
                        y,
                        yaw: [90f64.to_radians() - 0.4, 90f64.to_radians() + 0.4],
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
            b.object("apple", library::apple(layout.pose("apple")))?;
            b.object("lemon", library::lemon(layout.pose("lemon")))?;
            for spot in ["target_left", "target_right"] {
                b.object(spot, library::target_mat(spot, layout.pose(spot)))?;
            }
            Ok(())
        })
    }
    fn script(&self, layout: &Layout) -> Vec<Step> {
        let mut grasps = vec![];
        let mut carries = vec![];
        let mut releases = vec![];
        for (fruit, spot, side) in FRUIT {
            grasps.push(Step::Grasp {
                hand: side,
                object: fruit.into(),
            });
            carries.push(Step::Carry {
                hand: side,
                object: fruit.into(),
                to: on_spot(&layout.pose(spot), &layout.pose(fruit)),
                lift: LIFT,
                slack: 0.02,
            });
            releases.push(Step::Release {
                hand: side,
                object: fruit.into(),
            });
        }
        vec![
            Step::Together(grasps),
            Step::Together(carries),
            Step::Together(releases),
        ]
    }
    fn evaluate(&self, scene: &TaskScene, log: &EpisodeLog) -> Outcome {
        let (Some(last), None) = (log.frames.last(), &log.health) else {
            return Outcome::physics_invalid(self.stage_names());
        };
        let ids: Vec<usize> = FRUIT.iter().map(|(f, _, _)| scene.object(f)).collect();
        // A fruit's centre (its frame is at the bottom of the upright fruit: a lemon rolled
        // about its long axis, resting just as well, moves that point up and sideways).
        let centre = |f: &scenes::executor::Frame, k: usize| -> Vector3<f64> {
            (f.objects[ids[k]] * Point3::new(0.0, 0.0, FRUIT_SEMI_HEIGHT[k])).coords
        };
        let z0: Vec<f64> = (0..FRUIT.len())
            .map(|k| centre(&log.frames[0], k).z)
            .collect();
        let together = log.frames.iter().any(|f| {
            (0..FRUIT.len())
                .all(|k| centre(f, k).z - z0[k] >= LIFTED_TOGETHER && !released(f, ids[k]))
        });
        let mut stages = vec![Stage {
            name: self.stage_names()[0].into(),
            success: together,
        }];
        for (k, (_, spot, _)) in FRUIT.iter().enumerate() {
            let p = centre(last, k);
            let t = scene.layout.pose(spot).translation.vector;
            stages.push(Stage {
                name: self.stage_names()[1 + k].into(),
                success: (p - t).xy().norm() <= TARGET_RADIUS && p.z - z0[k] < 0.01,
            });
        }
        stages.push(Stage {
            name: self.stage_names()[3].into(),
            success: ids
                .iter()
                .all(|&i| released(last, i) && at_rest(&log.frames, i)),
        });
        Outcome::from_stages(stages, |k| match k {
            0 => {
                if ids
                    .iter()
                    .any(|&i| success::max_rise(&log.frames, i) < success::LIFTED)
                {
                    FailureLabel::MissedGrasp
                } else {
                    FailureLabel::Dropped
                }
            }
            1 | 2 => success::placement_failure(
                &log.frames,
                ids[k - 1],
                &scene.layout.pose(FRUIT[k - 1].1).translation.vector,
            ),
            _ => FailureLabel::Timeout,
        })
    }
    fn grip(&self, object: &str) -> Grip {
        grip(object)
    }
}
