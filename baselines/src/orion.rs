//! `orion`: the ORION-style baseline (Zhu, Lim, Stone, Zhu 2024, "Vision-based Manipulation
//! from Single Human Video with Open-World Object Graphs"; summarised in the project's
//! reference notes §2 and §8), adapted to the dexterous hand as the ObjRetarget paper's
//! Experimental Setup describes: the gripper trajectory becomes a palm trajectory and the IK
//! includes the hand pose and joint constraints.
//!
//! Pipeline, as in ORION:
//! 1. **Keyframes** ([`crate::segment::segment`]): kernel change points of the tracked object
//!    keypoint speeds; between keyframes, the hand–object contact edge (a per-segment vote on
//!    the observed contact events). A run of segments in which a hand contacts one object is
//!    one grasp: the contact edge turns on at its first keyframe and off after its last.
//! 2. **Correspondence** ([`crate::registration::register`]): the demo's cloud of the grasped
//!    object (at the grasp's first keyframe) is registered onto the scene's cloud of it by
//!    FPFH + RANSAC, then ICP; likewise the reference object (the one the grasped object
//!    touches at the grasp's end). Registration is geometric only, so a symmetric object's
//!    orientation is ambiguous (ORION's stated limitation) and shows in the plan.
//! 3. **Predicted keypoints**: the grasped object's demo keypoint tracks are carried into the
//!    scene by its registration, and shifted, in proportion to the path travelled, so that
//!    they end where the reference object's registration puts the demo's final keypoint
//!    centroid (our reading of "warp the keypoint trajectories into the robot workspace": the
//!    pick is relative to the object, the place relative to the reference object; rotations
//!    come from the grasped object's registration alone, since a symmetric reference's
//!    registered orientation is arbitrary).
//! 4. **SE(3) object motion** ([`crate::se3_fit::fit_motion`]): per consecutive frame pair,
//!    rotation first, then rotation and translation (ORION's two stages, in closed form).
//! 5. **End-effector path**: the grasp frame — the midpoint of the human's thumb and index
//!    tips (ORION's hand node) with the hand's orientation, at the grasp's first keyframe,
//!    carried by the registration — composed with the object motion. For the Inspire hand the
//!    path becomes a palm (hand-base) path through the robot's own grasp point: the midpoint of
//!    its thumb and index tips in the fixed grasp posture.
//! 6. **Execution**: a reaching primitive (ORION's) — joint-space move to a pre-grasp on the
//!    human's approach path ([`REACH_LEAD`] before contact, carried by the registration), then
//!    a straight Cartesian approach — IK with the full hand pose and joint limits per frame
//!    (box-constrained LM, [`scenes::ik::solve`], warm-started), the hand closing to a fixed
//!    grasp posture ([`grasp_posture`]) when the contact edge turns on and opening when it
//!    turns off, a short withdrawal along the human's, and ORION's reset to the home
//!    configuration before the next step. Position has priority: where the hand pose is out
//!    of the arm's reach, the orientation weight is relaxed within a bound
//!    ([`crate::priority_ik`]). A palm the IK leaves more than
//!    [`crate::priority_ik::SAFETY_STOP`] from its target stops the robot there, as OKAMI's
//!    does (the plan's last phase says so); the plan reports its largest residuals.
//!
//! Adaptations: keypoint tracks are the first-frame demo cloud carried by the tracked pose;
//! the SE(3) fit is closed-form (see [`crate::se3_fit`]), without ORION's rotation smoothness
//! term; ORION's false-positive mask filter (GROOT) is not needed (segmentation is given);
//! the reaching primitive's pre-grasp lead, the withdrawal and the IK tolerances are ours
//! (ORION publishes no values); joint waypoints move at most [`crate::timeline::SPEED_FRACTION`]
//! of the rated speeds (ORION: ≤ 0.5 rad between waypoints for its impedance controller);
//! palm poses are kept above the workspace floor ([`crate::timeline::PALM_FLOOR`]).

use crate::human_map::{ArmMap, hand_frame};
use crate::priority_ik::{IkResidual, Relaxation, SAFETY_STOP, STOP_HOLD, relax};
use crate::registration::{RegistrationParams, register};
use crate::retargeter::{MethodError, MethodInput, MethodOutput, Retargeter};
use crate::se3_fit::{VISIBLE_WEIGHT, fit_motion};
use crate::segment::{Segmentation, StepKind, object_tracks, segment};
use crate::timeline::{Timeline, above_floor};
use nalgebra::{Isometry3, Point3, Translation3, Vector3};
use scenes::description::Side;
use scenes::human::shoulder_index;
use scenes::ik::{IkOptions, IkTarget, solve};
use scenes::robot::RobotModel;

/// Where the pose IK stopped the robot: the demo frame, the arm and how far its palm was left
/// from the target [m].
#[derive(Debug, Clone, Copy)]
struct Stop {
    frame: usize,
    side: Side,
    position_error: f64,
}

/// The reaching primitive's pre-grasp: the human's grasp frame this long before contact [s]
/// (ours: the last part of the human's approach).
pub const REACH_LEAD: f64 = 0.4;
/// After letting go, the hand follows the human's withdrawal for this long [s] before the
/// reset (ours).
pub const WITHDRAW_TIME: f64 = 0.5;
/// Orientation weight of the pose IK [m/rad] (as `direct`: 0.2 rad weighs like 4 cm).
pub const ROTATION_WEIGHT: f64 = 0.2;
/// The warm-started pose IK is taken without restarts when its palm is within this of the
/// target [m] ...
pub const IK_POSITION: f64 = 0.05;
/// ... and turned at most this [rad] from it (the bound of the orientation relaxation,
/// [`crate::priority_ik::Relaxation::max_rotation`], 45°). Ours (ORION publishes none).
pub const IK_ROTATION: f64 = std::f64::consts::FRAC_PI_4;
/// Restarts of the pose IK where the warm-started solve does not reach (ours).
pub const IK_RESTARTS: usize = 12;
/// Time of a joint-space reach or reset at least [s] (ours; slowed further by the rated
/// speeds).
pub const PRIMITIVE_TIME: f64 = 1.5;

/// The fixed grasp posture (a gripper's "close"): every hand actuator at its closing
/// (upper) limit; fingers stop on the object.
pub fn grasp_posture(robot: &RobotModel, side: Side) -> Vec<f64> {
    let (_, hi) = robot.kinematics.dof_limits();
    robot.side(side).hand_dofs.iter().map(|&d| hi[d]).collect()
}

/// The open posture: fingers and thumb pitch open, the thumb already rotated into opposition
/// (as a gripper's jaws face each other), so closing only flexes.
pub fn open_posture(robot: &RobotModel, side: Side) -> Vec<f64> {
    let (lo, hi) = robot.kinematics.dof_limits();
    let d = &robot.side(side).hand_dofs;
    d.iter()
        .enumerate()
        .map(|(k, &j)| if k == 0 { hi[j] } else { lo[j] })
        .collect()
}

/// The robot's grasp point in its hand-base frame: the midpoint of the thumb and index tips in
/// the grasp posture.
pub fn robot_grasp_point(robot: &RobotModel, side: Side) -> Vector3<f64> {
    let c = robot.side(side);
    let mut q = robot.home_configuration();
    for (k, &d) in c.hand_dofs.iter().enumerate() {
        q[d] = grasp_posture(robot, side)[k];
    }
    let p = robot.kinematics.fk(&q);
    let base = p[c.hand_base].inverse();
    let t = base * Point3::from(p[c.fingertips[0]].translation.vector);
    let i = base * Point3::from(p[c.fingertips[1]].translation.vector);
    (t.coords + i.coords) * 0.5
}

/// The ORION-style method.
#[derive(Debug, Clone, Default)]
pub struct Orion {
    pub registration: RegistrationParams,
}

/// One grasp: a hand's contact with one object over keyframe segments `first..=last`.
#[derive(Debug, Clone)]
struct Grasp {
    hand: usize,
    first: usize,
    last: usize,
    start: usize,
    end: usize,
    object: usize,
    /// Planned hand-base poses for demo frames `start..=end`.
    path: Vec<Isometry3<f64>>,
    /// Pre-grasp and withdrawal hand-base poses.
    pregrasp: Isometry3<f64>,
    withdraw: Vec<Isometry3<f64>>,
}

fn fail(what: String) -> MethodError {
    MethodError::Missing { what }
}

impl Orion {
    /// Registers demo object `o` (its cloud carried to `frame`) onto the scene's cloud of it.
    fn register_object(
        &self,
        input: &MethodInput,
        o: usize,
        frame: usize,
    ) -> Result<Isometry3<f64>, MethodError> {
        let demo = input.demo;
        let obj = &demo.objects()[o];
        let name = obj.name();
        let m = demo.frames()[frame].objects()[o] * obj.pose().inverse();
        let src: Vec<Point3<f64>> = obj.cloud().iter().map(|p| m * p).collect();
        let dst = input
            .scene
            .object(name)
            .map(|s| s.cloud().to_vec())
            .unwrap_or_default();
        register(&src, &dst, &self.registration)
            .map(|r| r.transform)
            .ok_or_else(|| MethodError::Registration {
                object: name.into(),
                detail: format!(
                    "{} demo and {} scene points gave no registration",
                    src.len(),
                    dst.len()
                ),
            })
    }

    /// The human grasp frame (thumb–index tip midpoint, hand orientation) at a frame, the
    /// nearest detected frame used where the hand was dropped.
    fn human_grasp_frame(input: &MethodInput, side: Side, k: usize) -> Option<Isometry3<f64>> {
        let frames = input.demo.frames();
        let n = frames.len();
        (0..n).find_map(|d| {
            [k.checked_sub(d), (k + d < n).then_some(k + d)]
                .into_iter()
                .flatten()
                .find_map(|j| {
                    let kp = frames[j].hand(side)?;
                    let f = hand_frame(kp, side)?;
                    let g = (kp[4].coords + kp[8].coords) * 0.5;
                    Some(Isometry3::from_parts(Translation3::from(g), f.rotation))
                })
        })
    }

    fn grasps(&self, input: &MethodInput, seg: &Segmentation) -> Result<Vec<Grasp>, MethodError> {
        let demo = input.demo;
        let robot = input.robot;
        let n = demo.frames().len();
        let rate = demo.rate();
        let mut out = vec![];
        for side in Side::BOTH {
            let h = side.index();
            let steps = &seg.steps[h];
            // The floor applies to the palm centre (hand-base poses carry it along).
            let c = robot.side(side);
            let home = robot.kinematics.fk(&robot.home_configuration());
            let base_t_palm = home[c.hand_base].inverse() * home[c.palm_center];
            let above_floor =
                |base: Isometry3<f64>| above_floor(base * base_t_palm) * base_t_palm.inverse();
            let grasp_t_base = Isometry3::from_parts(
                Translation3::from(robot_grasp_point(robot, side)),
                nalgebra::UnitQuaternion::identity(),
            )
            .inverse();
            let mut i = 0;
            while i < steps.len() {
                let st = &steps[i];
                let Some(o) = st.object.filter(|_| st.kind == StepKind::Manipulation) else {
                    i += 1;
                    continue;
                };
                let mut j = i;
                while j + 1 < steps.len()
                    && steps[j + 1].kind == StepKind::Manipulation
                    && steps[j + 1].object == Some(o)
                {
                    j += 1;
                }
                let (start, end) = (steps[i].start, steps[j].end);
                let block = &steps[i..=j];
                i = j + 1;
                // Only grasps of an object that moves are ORION steps (a hand resting against
                // a static object is no action in the object graph).
                if !block.iter().any(|s| s.moved) {
                    continue;
                }
                let reference = block.iter().filter_map(|s| s.reference).next_back();
                let t_obj = self.register_object(input, o, start)?;
                let t_ref = match reference {
                    Some(r) => {
                        let tr = self.register_object(input, r, end)?;
                        Some(tr)
                    }
                    None => None,
                };
                // Predicted keypoints: demo tracks carried by the blended registration.
                let tracks = object_tracks(demo, o);
                let cent: Vec<Vector3<f64>> = (start..=end)
                    .map(|k| {
                        tracks[k].iter().fold(Vector3::zeros(), |a, p| a + p.coords)
                            / tracks[k].len().max(1) as f64
                    })
                    .collect();
                let mut along = vec![0.0];
                for w in cent.windows(2) {
                    along.push(along.last().copied().unwrap_or(0.0) + (w[1] - w[0]).norm());
                }
                let total = along.last().copied().unwrap_or(0.0).max(1e-9);
                // The end position relative to the reference: the demo's final keypoint
                // centroid carried by the reference's registration instead of the object's.
                let c_end = Point3::from(cent[cent.len() - 1]);
                let shift = t_ref
                    .map(|tr| tr * c_end - t_obj * c_end)
                    .unwrap_or_else(Vector3::zeros);
                let predicted: Vec<Vec<Point3<f64>>> = (start..=end)
                    .map(|k| {
                        let u = along[k - start] / total;
                        tracks[k].iter().map(|p| t_obj * p + shift * u).collect()
                    })
                    .collect();
                let weights: Vec<Vec<f64>> = predicted
                    .iter()
                    .map(|p| vec![VISIBLE_WEIGHT; p.len()])
                    .collect();
                let motion = fit_motion(&predicted, &weights).ok_or_else(|| {
                    fail(format!(
                        "three keypoints of '{}' to fit its motion",
                        demo.objects()[o].name()
                    ))
                })?;
                let g0 = Self::human_grasp_frame(input, side, start)
                    .ok_or_else(|| fail("a hand detection".into()))?;
                let g_scene = t_obj * g0;
                let path: Vec<Isometry3<f64>> = motion
                    .iter()
                    .map(|m| above_floor(m * g_scene * grasp_t_base))
                    .collect();
                let lead = (REACH_LEAD * rate).round() as usize;
                let pre_h =
                    Self::human_grasp_frame(input, side, start.saturating_sub(lead)).unwrap_or(g0);
                // The pre-grasp keeps the grasp orientation (a straight approach).
                let pre = Isometry3::from_parts(
                    Translation3::from((t_obj * pre_h).translation.vector),
                    g_scene.rotation,
                );
                let pregrasp = above_floor(pre * grasp_t_base);
                let last_t = t_ref.unwrap_or(t_obj);
                let wn = (WITHDRAW_TIME * rate).round() as usize;
                let last_g = motion[motion.len() - 1] * g_scene;
                let g_end_demo = Self::human_grasp_frame(input, side, end).unwrap_or(g0);
                let withdraw: Vec<Isometry3<f64>> = (end + 1..=(end + wn).min(n - 1))
                    .filter_map(|k| Self::human_grasp_frame(input, side, k))
                    .map(|g| {
                        // The human's withdrawal displacement applied to the grasp frame.
                        let d =
                            last_t * g.translation.vector - last_t * g_end_demo.translation.vector;
                        let p = Isometry3::from_parts(
                            Translation3::from(last_g.translation.vector + d),
                            last_g.rotation,
                        );
                        above_floor(p * grasp_t_base)
                    })
                    .collect();
                out.push(Grasp {
                    hand: h,
                    first: i - block.len(),
                    last: i - 1,
                    start,
                    end,
                    object: o,
                    path,
                    pregrasp,
                    withdraw,
                });
            }
        }
        Ok(out)
    }
}

impl Retargeter for Orion {
    fn id(&self) -> &'static str {
        "orion"
    }

    fn label(&self) -> &'static str {
        "ORION"
    }

    fn plan(&self, input: &MethodInput) -> Result<MethodOutput, MethodError> {
        let demo = input.demo;
        let robot = input.robot;
        let n = demo.frames().len();
        if n < 2 {
            return Err(fail("frames".into()));
        }
        let map = ArmMap::new(demo, robot).ok_or_else(|| fail("arm keypoints".into()))?;
        let seg = segment(demo);
        let grasps = self.grasps(input, &seg)?;
        let home = robot.home_configuration();
        let mut tl = Timeline::new(robot, input.control_dt, home.clone());
        let arm_kp = |k: usize| -> [[Point3<f64>; 3]; 2] {
            let b = demo.frames()[k].body();
            Side::BOTH.map(|side| {
                let s = shoulder_index(side);
                [
                    map.point(side, &b[s]),
                    map.point(side, &b[s + 1]),
                    map.point(side, &b[s + 2]),
                ]
            })
        };
        let base_now =
            |q: &[f64], h: usize| robot.link_pose(q, robot.side(Side::BOTH[h]).hand_base);
        tl.sample(0, [base_now(&home, 0), base_now(&home, 1)], arm_kp(0));
        let opts = IkOptions::default();
        let relaxation = Relaxation::default();
        let residual = std::cell::Cell::new(IkResidual::default());
        let ik = |q: &[f64],
                  h: usize,
                  target: &Isometry3<f64>,
                  frame: usize,
                  multistart: bool|
         -> Result<Vec<f64>, Stop> {
            let c = robot.side(Side::BOTH[h]);
            let pose_ik = |rotation_weight: f64| {
                let t = IkTarget {
                    link: c.hand_base,
                    link_t_frame: Isometry3::identity(),
                    world_t_frame: *target,
                    rotation_weight,
                };
                let local = solve(&robot.kinematics, &c.arm_dofs, q, q, &t, &opts);
                let ok = |s: &scenes::ik::IkSolution| {
                    s.position_error <= IK_POSITION && s.rotation_error <= IK_ROTATION
                };
                // The warm-started solve first; where it is stuck (or for a free-space
                // reach), deterministic restarts, the solution nearest the current
                // configuration.
                let sol = if multistart || !ok(&local) {
                    scenes::ik::solve_multistart(
                        &robot.kinematics,
                        &c.arm_dofs,
                        q,
                        &t,
                        &opts,
                        IK_RESTARTS,
                    )
                    .unwrap_or_else(|e| e)
                } else {
                    local
                };
                let (pe, re) = (sol.position_error, sol.rotation_error);
                (sol.q, pe, re)
            };
            // Position first: the orientation weight is relaxed where the pose is out of
            // reach (crate::priority_ik).
            let sol = relax(ROTATION_WEIGHT, &relaxation, pose_ik);
            if sol.position_error > SAFETY_STOP {
                return Err(Stop {
                    frame,
                    side: Side::BOTH[h],
                    position_error: sol.position_error,
                });
            }
            let mut r = residual.get();
            r.add(&sol);
            residual.set(r);
            Ok(sol.value)
        };
        let set_hand = |q: &mut Vec<f64>, h: usize, posture: &[f64]| {
            for (k, &d) in robot.side(Side::BOTH[h]).hand_dofs.iter().enumerate() {
                q[d] = posture[k];
            }
        };
        let nseg = seg.steps[0].len();
        // The steps in order, until the IK stops the robot (a safety stop).
        let stopped = (|| -> Result<(), Stop> {
            for i in 0..nseg {
                let (a, b) = (seg.steps[0][i].start, seg.steps[0][i].end);
                let starting: Vec<&Grasp> = grasps.iter().filter(|g| g.first == i).collect();
                let active: Vec<&Grasp> = grasps
                    .iter()
                    .filter(|g| g.first <= i && i <= g.last)
                    .collect();
                let ending: Vec<&Grasp> = grasps.iter().filter(|g| g.last == i).collect();
                if !starting.is_empty() {
                    // Reaching primitive: open hand, joint-space move to the pre-grasp, straight
                    // approach, close (all hands starting a grasp here together).
                    let names: Vec<&str> = starting
                        .iter()
                        .map(|g| demo.objects()[g.object].name())
                        .collect();
                    tl.phase(&format!("keyframe {i}: reach {}", names.join("+")));
                    let mut goal = tl.q.clone();
                    for g in &starting {
                        set_hand(&mut goal, g.hand, &open_posture(robot, Side::BOTH[g.hand]));
                        goal = ik(&goal, g.hand, &g.pregrasp, g.start, true)?;
                    }
                    tl.move_to(&goal, PRIMITIVE_TIME);
                    let steps = 20;
                    let mut q = tl.q.clone();
                    let froms: Vec<Isometry3<f64>> = starting.iter().map(|g| g.pregrasp).collect();
                    for s in 1..=steps {
                        let u = scenes::script::min_jerk(s as f64 / steps as f64);
                        for (g, from) in starting.iter().zip(&froms) {
                            let p = from.lerp_slerp(&g.path[0], u);
                            q = ik(&q, g.hand, &p, g.start, false)?;
                        }
                        tl.move_to(&q, PRIMITIVE_TIME / steps as f64);
                    }
                    tl.phase(&format!("keyframe {i}: close"));
                    let mut goal = tl.q.clone();
                    for g in &starting {
                        set_hand(&mut goal, g.hand, &grasp_posture(robot, Side::BOTH[g.hand]));
                        tl.grasp_begin(Side::BOTH[g.hand]);
                    }
                    tl.move_to(&goal, 0.0);
                }
                if !active.is_empty() {
                    tl.phase(&format!("keyframe {i}: follow"));
                    for k in a.max(1)..=b {
                        let mut q = tl.q.clone();
                        let mut wrists = [base_now(&q, 0), base_now(&q, 1)];
                        let mut any = false;
                        for g in &active {
                            if k < g.start || k > g.end {
                                continue;
                            }
                            let p = g.path[k - g.start];
                            q = ik(&q, g.hand, &p, k, false)?;
                            wrists[g.hand] = p;
                            any = true;
                        }
                        if any {
                            tl.move_to(&q, 1.0 / demo.rate());
                            tl.sample(k, wrists, arm_kp(k));
                        }
                    }
                }
                if !ending.is_empty() {
                    tl.phase(&format!("keyframe {i}: release"));
                    let mut goal = tl.q.clone();
                    for g in &ending {
                        set_hand(&mut goal, g.hand, &open_posture(robot, Side::BOTH[g.hand]));
                        tl.grasp_end(Side::BOTH[g.hand]);
                    }
                    tl.move_to(&goal, 0.0);
                    let wn = ending.iter().map(|g| g.withdraw.len()).max().unwrap_or(0);
                    for s in 0..wn {
                        let mut q = tl.q.clone();
                        for g in &ending {
                            if let Some(p) = g.withdraw.get(s) {
                                // A withdrawal the arm cannot follow ends early (reset next).
                                if let Ok(next) = ik(&q, g.hand, p, g.end, false) {
                                    q = next;
                                }
                            }
                        }
                        tl.move_to(&q, 1.0 / demo.rate());
                    }
                    // ORION's reset to the home configuration before the next step.
                    tl.phase(&format!("keyframe {i}: reset"));
                    let mut goal = tl.q.clone();
                    for g in &ending {
                        for &d in &robot.side(Side::BOTH[g.hand]).arm_dofs {
                            goal[d] = home[d];
                        }
                    }
                    tl.move_to(&goal, PRIMITIVE_TIME);
                }
            }
            Ok(())
        })()
        .err();
        if let Some(stop) = stopped {
            // The safety stop: the robot holds where the IK could still follow.
            tl.phase(&format!(
                "ik stop at demo frame {} ({:?} palm {:.3} m from its target)",
                stop.frame, stop.side, stop.position_error
            ));
            tl.hold(STOP_HOLD);
        }
        let (plan, reference) = tl.finish();
        reference
            .validate()
            .map_err(|detail| MethodError::Reference { detail })?;
        Ok(MethodOutput {
            plan,
            reference,
            ik: Some(residual.get()),
        })
    }
}
