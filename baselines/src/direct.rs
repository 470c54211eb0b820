//! `direct`: the conventional pipeline of the paper's Fig. 1(a)(b), the floor every other
//! method should beat and the simplest example of a [`Retargeter`].
//!
//! - Arm: per demo frame, the observed human wrist pose mapped into the robot's frame
//!   ([`ArmMap`]: each human shoulder onto the robot's, offsets scaled by the arm-length
//!   ratio; the hand orientation copied, the human and robot hand frames share a convention)
//!   is solved by box-constrained IK on that arm, warm-started from the previous frame. No
//!   object awareness, no smoothing; a dropped hand detection repeats the last target.
//! - Hand: human finger flexion mapped linearly onto each actuator's range: MCP + PIP flexion
//!   over its human maximum (1.57 + 1.92 rad) to the finger actuator's range; thumb MCP + IP
//!   (0.98 + 1.40 rad) to the thumb pitch; thumb opposition (metacarpal angle out of the palm,
//!   up to 1.05 rad) to the thumb yaw.
//! - Timing: the robot first moves from home to the first frame's solution in
//!   [`APPROACH_TIME`] (minimum-jerk, joint space), then plays the frames at the demo's rate,
//!   interpolating joint targets linearly to the control rate.

use crate::human_map::{ArmMap, finger_angles, hand_frame};
use crate::retargeter::{MethodError, MethodInput, MethodOutput, Reference, Retargeter};
use nalgebra::{Isometry3, Point3};
use scenes::description::Side;
use scenes::human::{range, shoulder_index};
use scenes::ik::{IkOptions, IkTarget, solve};

/// Time to move from home to the first frame's configuration [s].
pub const APPROACH_TIME: f64 = 1.5;
/// Orientation weight of the wrist IK [m/rad] (an error of 0.2 rad weighs like 4 cm).
pub const ROTATION_WEIGHT: f64 = 0.2;

/// The direct-mapping method.
#[derive(Debug, Clone, Default)]
pub struct Direct;

impl Retargeter for Direct {
    fn id(&self) -> &'static str {
        "direct"
    }

    fn plan(&self, input: &MethodInput) -> Result<MethodOutput, MethodError> {
        let robot = input.robot;
        let demo = input.demo;
        let frames = demo.frames();
        if frames.is_empty() {
            return Err(MethodError::Missing {
                what: "frames".into(),
            });
        }
        let map = ArmMap::new(demo, robot).ok_or_else(|| MethodError::Missing {
            what: "arm keypoints".into(),
        })?;
        let (lo, hi) = robot.kinematics.dof_limits();
        let mut q = robot.home_configuration();
        let mut solutions: Vec<Vec<f64>> = Vec::with_capacity(frames.len());
        let mut reference = Reference::default();
        let mut last_target: [Option<Isometry3<f64>>; 2] = [None, None];
        let mut ik = crate::priority_ik::IkResidual::default();
        // The frames are played after the approach (see the module doc).
        let approach_s = (APPROACH_TIME / input.control_dt).round() * input.control_dt;
        let t_first = frames[0].t();
        for (i, f) in frames.iter().enumerate() {
            reference.times.push(approach_s + f.t() - t_first);
            reference.demo_frames.push(i);
            for side in Side::BOTH {
                let h = side.index();
                let c = robot.side(side);
                let target = f
                    .hand(side)
                    .and_then(|kp| hand_frame(kp, side))
                    .map(|w| {
                        Isometry3::from_parts(
                            map.point(side, &Point3::from(w.translation.vector))
                                .coords
                                .into(),
                            w.rotation,
                        )
                    })
                    .or(last_target[h]);
                let s = shoulder_index(side);
                let body = f.body();
                reference.arm_keypoints[h].push([
                    map.point(side, &body[s]),
                    map.point(side, &body[s + 1]),
                    map.point(side, &body[s + 2]),
                ]);
                let Some(target) = target else {
                    // No detection yet: the arm stays where it is.
                    reference.wrists[h].push(robot.link_pose(&q, c.hand_base));
                    continue;
                };
                last_target[h] = Some(target);
                reference.wrists[h].push(target);
                let sol = solve(
                    &robot.kinematics,
                    &c.arm_dofs,
                    &q,
                    &q,
                    &IkTarget {
                        link: c.hand_base,
                        link_t_frame: Isometry3::identity(),
                        world_t_frame: target,
                        rotation_weight: ROTATION_WEIGHT,
                    },
                    &IkOptions::default(),
                );
                ik.add_errors(sol.position_error, sol.rotation_error);
                q = sol.q;
                // Fingers: direct joint-angle mapping.
                if let Some(kp) = f.hand(side)
                    && let Some(frame) = hand_frame(kp, side)
                {
                    let a = finger_angles(kp, &frame);
                    let d = &c.hand_dofs;
                    let put = |q: &mut Vec<f64>, i: usize, v: f64| {
                        q[d[i]] = lo[d[i]] + v.clamp(0.0, 1.0) * (hi[d[i]] - lo[d[i]]);
                    };
                    put(&mut q, 0, a.thumb_opposition / range::THUMB_ABDUCTION[1]);
                    put(
                        &mut q,
                        1,
                        a.thumb_flexion / (range::THUMB_MCP[1] + range::THUMB_IP[1]),
                    );
                    for k in 0..4 {
                        put(
                            &mut q,
                            2 + k,
                            a.fingers[k] / (range::MCP[1] + range::PIP[1]),
                        );
                    }
                }
            }
            solutions.push(q.clone());
        }
        // Home → first solution, then the frames at the demo rate.
        let dt = input.control_dt;
        let home = robot.home_configuration();
        let mut targets = vec![];
        let approach_ticks = (APPROACH_TIME / dt).round() as usize;
        for k in 1..=approach_ticks {
            let s = scenes::script::min_jerk(k as f64 / approach_ticks as f64);
            targets.push(
                home.iter()
                    .zip(&solutions[0])
                    .map(|(a, b)| a + (b - a) * s)
                    .collect(),
            );
        }
        let t0 = frames[0].t();
        let t_end = frames[frames.len() - 1].t();
        let follow_ticks = ((t_end - t0) / dt).floor() as usize;
        let mut j = 0;
        for k in 0..=follow_ticks {
            let t = t0 + k as f64 * dt;
            while j + 1 < frames.len() - 1 && frames[j + 1].t() <= t {
                j += 1;
            }
            let (ta, tb) = (frames[j].t(), frames[(j + 1).min(frames.len() - 1)].t());
            let u = if tb > ta {
                ((t - ta) / (tb - ta)).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let (a, b) = (&solutions[j], &solutions[(j + 1).min(frames.len() - 1)]);
            targets.push(a.iter().zip(b).map(|(x, y)| x + (y - x) * u).collect());
        }
        Ok(MethodOutput {
            ik: Some(ik),
            plan: crate::retargeter::approach_and_follow(dt, targets, approach_ticks, vec![]),
            reference,
        })
    }
}
