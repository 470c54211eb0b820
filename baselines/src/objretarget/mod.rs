//! `objretarget`: the paper's method (ObjRetarget, §III, eq. 1–15) as a [`Retargeter`], every
//! module switchable for the ablation tables.
//!
//! Pipeline, per arm and hand, on the demonstration's frames (30 Hz):
//! 1. [`adapt`]: object-pose adaptation. The demonstrated palm path is re-expressed in the
//!    frames of the objects approached or carried, at the trial's observed poses, blending
//!    between objects in free space: the reference x_w^ref(t) of the robot's hand base;
//!    the robot palm is first backed off the objects the human palm would put it into
//!    (palm clearance, ours, see [`adapt`]).
//! 2. Hand initial retargeting ([`crate::vector_hand`], dex-retargeting's vector method):
//!    wrist → fingertip and thumb → fingertip vectors, scale 1.15, Huber β = 2 cm, previous
//!    frame pull, joint limits, warm-started.
//! 3. [`arm`] initialization retargeting, per frame: `L_pos + λ_ori L_ori + λ_tip L_tip` against
//!    the shoulder-mapped demonstration (`human_map::ArmMap`: each human shoulder onto the
//!    robot's, offsets scaled by the arm-length ratio), fingertips with the hand at step 2's
//!    command, warm-started, limits. **Adaptation:** the paper trains an encoder/decoder
//!    network for this; an unconstrained decoder's optimum is the per-frame optimum, which we
//!    compute directly with the shared bounded LM (no training data exists here). Solved
//!    from several start configurations, each at an anchor frame and warm-started forwards
//!    and backwards from it: home at the first frame and the IK branches at the grasp and
//!    release frames and four spread frames (on soft_place the branch nearest home could not
//!    reach the grasp within joint 2's limit). Step 4 refines each and keeps, in order: the
//!    smallest miss of the worst grasp/release frame beyond `config::HOLD_TOLERANCE` (misses
//!    within `HOLD_TOLERANCE` of the smallest count as equal), a trajectory on the home
//!    start's branch, the lowest cost; a trajectory on another branch only if the approach
//!    to it keeps every arm point above the lower of the move's ends (a reconfiguring swing
//!    otherwise sweeps the table): the straight joint-space move, or else the route through
//!    the raised arm (`approach_route`). Measured on soft_place's demo layout: the home
//!    branch holds joint 1 at its +3.1 rad limit through the carry and released the toy 11 cm
//!    short of the basket (wrong region); the branch with joint 1 near zero reaches both the
//!    grasp and the release at a lower cost, and its straight approach dipped below the table.
//! 4. [`arm`] trajectory refinement of all frames of each arm: `Σ_t [L_task + λ_p w(t) L_plane +
//!    λ_s ‖Δq‖²]`, joint limits as a box, solved by the banded projected Gauss–Newton/LM of
//!    [`crate::solver`] from step 3's trajectory. **Choices the paper leaves open:** n_ref is
//!    evaluated on the reference path (so the problem stays banded); w(t) is
//!    `config::PLANE_SPEED_V0`'s law (speed term × contact-distance term).
//!    **Addition:** where the hand at its step-2 command would put its palm centre or a
//!    fingertip below `config::TABLE_CLEARANCE` above the table plane (z = 0 by the world's
//!    convention, not an observation of the trial), the reference is lifted by the
//!    difference: the human's hand rests on the table at the start and end of every
//!    demonstration, and the robot's larger hand placed at the human palm would press into it
//!    (the paper's method has no collision terms). Inside a contact event only the palm
//!    centre counts: the fingers there take step 5's commands, not step 2's (the human's
//!    fingertips are on the object). Step 2's fingertips lifted bimanual_place's right palm
//!    up to 16 mm above the human's at the lemon grasp (the robot fingertips closed 11–14 mm
//!    above the table where the human's were at 0–9 mm) and fruit_place's by 8–9 mm.
//! 5. [`polytope`] hand in contact: finger-wise contacts from the demo object's point cloud
//!    (the camera's cloud carried along the track, plus points on the tracked model's surface:
//!    the paper reconstructs the object surface; one camera view alone misses the fingers
//!    behind the object),
//!    tetrahedra (palm centre, fingertip, adjacent fingertip, contact centroid), `Σ_f w_f
//!    (L_edge + λ L_pose)` over the 6 actuators within limits, with the robot palm where the
//!    refined arm puts it and the human vertices carried to the trial object. **Choice:** the
//!    local frames of L_pose are per tetrahedron (see `polytope`). **Addition (grip closure,
//!    [`grip`]):** while a carried object is held (from its grasp frame to the end of its
//!    contact event), each contacting finger is closed from its solved command until the
//!    robot finger meets the observed object at the planned palm pose: the solved robot
//!    fingertips ended 1–2 cm off the object (the robot's coupled fingers only approximate the
//!    human tips). The same window is each of the plan's grasps
//!    ([`scenes::executor::Grasp`]), in which the shared execution layer closes the hand
//!    under a force limit; the method no longer adds an angle "squeeze" of its own.
//! 6. Scheduler: one clock for both arms and hands. Arms follow step 4. Each hand follows
//!    step 2 outside contact and step 5 inside each contact event of the demo (the perception
//!    model's events: interaction distance below δ), switching back after release, for every
//!    event. The plan joins the demonstration at the latest of the used arms' join frames,
//!    each the first frame where that arm's refined hand base is within `JOIN_TOLERANCE` of
//!    the reference (`join_frame`; frame 0 whenever the robot can take the human's resting
//!    pose, and when no frame before the first contact event is within it): the frames before
//!    it are skipped (in the [`Reference`] they are sampled when the plan joins). The robot
//!    first moves from home to the join frame in joint space (min-jerk legs: through the
//!    raised-arm route where a side needs one, to the join frame's configuration with the
//!    hand bases `config::APPROACH_LIFT` higher (tilted by up to `VIA_MAX_TILT` where its
//!    orientation cannot rise), then down onto it; together at least `config::APPROACH_TIME`,
//!    longer if a joint would exceed its rated speed), then plays the frames, uniformly slowed if an arm joint would exceed `SPEED_MARGIN` of its rated
//!    speed (the [`Reference`] times say so); hand commands are slew-limited at that fraction
//!    of their rated speed. At each grasp (the frame a carried object's lift begins, see
//!    [`adapt::Adapted::holds`]) and release of a carried object the arm holds while the hand
//!    reaches its command at `ObjRetargetConfig::hold_hand_speed` (default
//!    `config::HOLD_HAND_SPEED`) of that speed (ours: fingers arriving
//!    at full speed shoved the object) plus `config::HOLD_SETTLE` (the demonstration's hand
//!    closes and lifts within a few frames; the robot's fingers cannot), and the reference
//!    times include the holds.
//!    **Addition (thumb preshape):** the thumb's yaw (its swing across the palm; its pitch is
//!    what closes it on the object) takes its value at each grasp from `config::PRESHAPE_LEAD`
//!    before the grasp's contact event begins: swung while the object is already between the digits, the Inspire thumb shoved the
//!    mango 2 cm aside (the oracle's grips preshape the yaw for the same reason).
//!    **Addition (approach clearance):** from `config::PRESHAPE_LEAD` before a grasp's
//!    contact event to its grasp frame, each finger the plan puts more than
//!    `config::APPROACH_PENETRATION` into the grasped object's observed points (the cloud
//!    and model surface the grip closure uses, at the planned palm) is opened in
//!    `grip::CLOSURE_STEP`s until it is not (the thumb's pitch first, then its yaw); the hand
//!    closes onto the object during the grasp's hold. The robot's fingers are longer and
//!    thicker than the human's: following the human's preshape, the opposed thumb went
//!    1 cm and more into the bottle (pour_water) before the grasp and shoved it 2–3 cm.
//!    **Addition (release opening):** from each release of a carried object (the end of its
//!    contact event, where the scheduler holds the arm while the hand opens) for
//!    `config::PRESHAPE_LEAD`, or until the side's next contact event, the thumb's pitch and
//!    the four fingers are commanded at least as open as just before the grasp (the
//!    approach's preshape, which passed around the object; the thumb's yaw is left, as its
//!    swing shoves what it touches). The human's fingers at the release frame are off the
//!    object; the robot's, retargeted from them, still wrapped it: on pour_water's demo
//!    layout the middle finger (0.31 rad) and the thumb kept the bottle while the arm withdrew,
//!    dragged it 4 cm, lifted it 6 cm and let it fall over (`IDEAL=1 HAND=1 method_trace
//!    objretarget pour_water 1000000`).
//!
//! The additions are ours, not the paper's, and switchable (`grip-closure`,
//! `thumb-preshape`, `approach-clearance`, `release-opening`, `palm-clearance` and
//! `place-clearance` of [`adapt`] and `table-clearance` of [`arm`]) so their
//! contribution can be measured. On drawer_close's noise-free demo layout the full method
//! completes the task; with `approach-clearance` off the box is not grasped, with
//! `palm-clearance` off the drawer is not closed, with `table-clearance` off the trial ends
//! physics-invalid, while `grip-closure` or `thumb-preshape` off still completes it
//! (`IDEAL=1 ABLATE=… method_trace objretarget drawer_close 1000000`). On fruit_place's
//! (completed since the grasp hold moved to where the lift begins) `thumb-preshape` off
//! drops the mango; each of the other additions off still completes it (the place clearance
//! does not move fruit_place's hand). On sequential_place's, `place-clearance` off puts the
//! first carton down with the hand base on the tray's rim and it tips over (see [`adapt`]).
//!
//! Ablations ([`config::ABLATIONS`]): `arm-init` (refinement starts from the home
//! configuration at every frame), `hand-init` (the open hand outside contact and as the
//! polytope solve's start), `hand-geometry` (step 2 throughout), `arm-plane` (λ_p = 0),
//! `init-retarget` (= `arm-init` + `hand-init`), and our additions' `grip-closure`,
//! `thumb-preshape`, `palm-clearance`, `place-clearance`, `approach-clearance`,
//! `table-clearance` and `release-opening`. Switches of other methods are ignored.
//!
//! The reference returned for the metrics: the adapted hand-base path x_w^ref (wrists) and
//! the shoulder-mapped human shoulder, elbow and wrist (arm keypoints), at the plan times of
//! their frames.

pub mod adapt;
pub mod arm;
pub mod config;
pub mod grip;
pub mod polytope;

use crate::human_map::{ArmMap, SIDES, side_index};
use crate::retargeter::{MethodError, MethodInput, MethodOutput, Reference, Retargeter};
use crate::solver::{LmReport, Smoothing, minimize_dense, minimize_trajectory};
use crate::vector_hand::{HandKinematics, HandPoint, VectorHand};
use arm::{ArmKinematics, InitProblem, RefineProblem, plane_weights};
use config::{
    ABLATIONS, APPROACH_LIFT, APPROACH_PENETRATION, APPROACH_TIME, HOLD_SETTLE, HOLD_TOLERANCE,
    ObjRetargetConfig, PRESHAPE_LEAD, SPEED_MARGIN, TABLE_CLEARANCE,
};
use nalgebra::{Isometry3, Point3};
use polytope::{ADJACENT, PolytopeProblem, Tetrahedron, detect_contacts};
use scenes::description::Side;
use scenes::executor::{Phase, RobotPlan};
use scenes::human::{FINGERTIPS, shoulder_index};
use scenes::ik::{IkOptions, IkTarget, solve};
use scenes::robot::RobotModel;
use scenes::world::ShapeQuery;

const ID: &str = "objretarget";
/// Seeds tried for each key frame's IK branches.
const INIT_RESTARTS: usize = 40;
/// Per-joint steps of the seeds' low-discrepancy sequence (fractional parts of √2, √3, √5,
/// √7, √11, √13).
const SEED_STEPS: [f64; 6] = [
    0.414_213_562,
    0.732_050_808,
    0.236_067_977,
    0.645_751_311,
    0.316_624_790,
    0.605_551_275,
];
/// At most this many start configurations (home first, then distinct IK branches of the
/// mapped and adapted wrist at the grasp and release frames and four spread frames) ...
const MAX_STARTS: usize = 16;
/// ... and at most this many per key frame.
const STARTS_PER_FRAME: usize = 3;
/// Two trajectories are on the same IK branch when their first frames differ by at most
/// this in every joint [rad] (distinct branches differ by about π in some joint).
const SAME_BRANCH: f64 = 0.8;
/// The approach's straight joint-space move counts as sweeping low when an arm point goes
/// this much [m] below the lowest point of both its ends.
const APPROACH_DIP: f64 = 0.01;
/// Hand-base distance [m] from the reference within which a refined trajectory has joined
/// the demonstration (`join_frame`). 2 cm: the bound the tests hold the grasp and release
/// frames to; twice `config::HOLD_TOLERANCE`, far below the 10 cm of an out-of-reach
/// resting pose.
const JOIN_TOLERANCE: f64 = 0.02;
/// Largest position error [m] of the approach waypoint's IK that is still used.
const VIA_TOLERANCE: f64 = 0.03;
/// When the waypoint cannot be reached at the first frame's hand orientation, its IK is
/// retried with the orientation weight scaled by this, and the tilted waypoint is used if
/// its orientation is within `VIA_MAX_TILT` [rad]. Measured: bimanual_place's right arm
/// starts with joints 4 and 5 at their limits, where the hand cannot rise 15 cm at the same
/// orientation (4.7 cm short); without a waypoint the approach came in sideways and low and
/// knocked the lemon. Scaled by 0.1 it rises to within 2 mm, tilted 0.43 rad.
const VIA_ROTATION_RELAX: f64 = 0.1;
const VIA_MAX_TILT: f64 = 0.6;
/// Points sampled on each object's model surface for the contact detection.
const SURFACE_POINTS: usize = 2000;

/// The ObjRetarget method. `config: None` = the full method with the run's ablation switches.
#[derive(Debug, Clone, Default)]
pub struct ObjRetarget {
    pub config: Option<ObjRetargetConfig>,
}

/// What the method computed, per frame of the demonstration (before timing).
#[derive(Debug, Clone)]
pub struct Retargeted {
    /// Full robot configuration per frame.
    pub frames: Vec<Vec<f64>>,
    /// Demo times of the frames [s].
    pub times: Vec<f64>,
    /// Object-adapted reference hand-base poses per side.
    pub base_ref: [Vec<Isometry3<f64>>; 2],
    /// Shoulder-mapped human shoulder, elbow, wrist per side and frame.
    pub arm_keypoints: [Vec<[Point3<f64>; 3]>; 2],
    /// Arm initialization trajectory per side (6 joints per frame).
    pub init: [Vec<Vec<f64>>; 2],
    /// The refinement solve per side.
    pub refinement: [LmReport; 2],
    /// Frames whose hand command came from the polytope solve, per side.
    pub polytope_frames: [Vec<usize>; 2],
    /// Frames where the scheduler holds the arm for the hand (grasps and releases).
    pub holds: Vec<usize>,
    /// Per side and frame: whether the hand carries an object (`adapt::Adapted::carry`),
    /// which makes the plan's grasps.
    pub carry: [Vec<bool>; 2],
    /// Table-clearance lift of the reference per side and frame [m].
    pub lift: [Vec<f64>; 2],
    /// The approach's waypoint: the join frame's (`start`) configuration with each hand base
    /// `config::APPROACH_LIFT` higher (same IK branch).
    pub approach_via: Vec<f64>,
    /// Configurations the approach passes from home before `approach_via`: the raised-arm
    /// route of a side whose straight move there would sweep low (`approach_route`).
    pub approach_route: Vec<Vec<f64>>,
    /// The frame the plan joins the demonstration at (see `join_frame`); the plan follows
    /// the frames from here.
    pub start: usize,
    /// Fraction of the hand's rated speed during the holds (`ObjRetargetConfig::hold_hand_speed`).
    pub hold_hand_speed: f64,
}

fn missing(what: &str) -> MethodError {
    MethodError::Missing {
        method: ID,
        what: what.into(),
    }
}

/// Runs steps 1–5 of the module doc.
pub fn retarget(input: &MethodInput, cfg: &ObjRetargetConfig) -> Result<Retargeted, MethodError> {
    let robot = input.robot;
    let demo = input.demo;
    let frames = demo.frames();
    if frames.len() < 2 {
        return Err(missing("frames (at least two)"));
    }
    let n = frames.len();
    let map = ArmMap::new(demo, robot).ok_or_else(|| missing("arm keypoints"))?;
    let mut adapted = adapt::adapt(
        demo,
        input.scene,
        robot,
        &map,
        cfg.palm_clearance,
        cfg.place_clearance,
    )
    .map_err(|e| missing(&e.0))?;
    let home = robot.home_configuration();
    let dt = 1.0 / demo.rate();
    let vh = VectorHand::new(robot, cfg.vector_hand.clone());
    // The objects' reconstructed surfaces (the tracker's model), object frame.
    let surfaces: Vec<Vec<Point3<f64>>> = demo
        .objects()
        .iter()
        .map(|o| {
            ShapeQuery::new(o.shape())
                .map(|q| q.surface_points(SURFACE_POINTS))
                .unwrap_or_default()
        })
        .collect();
    let mut out_frames = vec![home.clone(); n];
    let mut init_all: [Vec<Vec<f64>>; 2] = [vec![], vec![]];
    let mut reports: Vec<LmReport> = vec![];
    let mut poly_frames: [Vec<usize>; 2] = [vec![], vec![]];
    let mut arm_keypoints: [Vec<[Point3<f64>; 3]>; 2] = [vec![], vec![]];
    let mut lift: [Vec<f64>; 2] = [vec![], vec![]];
    // The first frame either hand is in a contact event or holds (the latest a plan may join).
    let first_contact = (0..n)
        .find(|&k| adapted.contact.iter().any(|c| c[k].is_some()))
        .unwrap_or(0)
        .min(adapted.holds.first().copied().unwrap_or(n));
    let mut start = 0;
    for side in SIDES {
        let h = side_index(side);
        let c = robot.side(side);
        let hand: &HandKinematics = vh.hand(side);
        let kps = &adapted.keypoints[h];
        // Step 2: initial hand commands.
        let mut init_hand: Vec<Vec<f64>> = Vec::with_capacity(n);
        let mut prev = hand.open();
        for kp in kps {
            let cmd = if cfg.hand_init {
                vh.solve(robot, side, kp, &prev)
                    .map(|s| s.actuators)
                    .unwrap_or_else(|| prev.clone())
            } else {
                hand.open()
            };
            prev = cmd.clone();
            init_hand.push(cmd);
        }
        // Table clearance: lift the reference where the hand at its step-2 command would dip
        // below the table plane (see the module doc). In a contact event the fingers take the
        // polytope solve's and the grip's commands instead (the human's fingertips are on the
        // object there), so only the palm centre counts.
        lift[h] = vec![0.0; n];
        for (k, x) in adapted.base_ref[h].iter_mut().enumerate() {
            let poses = hand.poses(robot, &init_hand[k]);
            let tips = if adapted.contact[h][k].is_some() {
                0
            } else {
                5
            };
            let lowest = std::iter::once(HandPoint::PalmCenter)
                .chain((0..tips).map(HandPoint::Tip))
                .map(|p| (*x * hand.point(&poses, p)).z)
                .fold(f64::INFINITY, f64::min);
            if lowest < TABLE_CLEARANCE {
                x.translation.vector.z += TABLE_CLEARANCE - lowest;
                lift[h][k] = TABLE_CLEARANCE - lowest;
            }
        }
        // Step 3: arm initialization.
        let arm = ArmKinematics::new(robot, side);
        let template_at = |k: usize| {
            let mut q = home.clone();
            for (i, &d) in c.hand_dofs.iter().enumerate() {
                q[d] = init_hand[k][i];
            }
            q
        };
        let home_arm: Vec<f64> = c.arm_dofs.iter().map(|&d| home[d]).collect();
        let templates: Vec<Vec<f64>> = (0..n).map(template_at).collect();
        let tips: Vec<[Point3<f64>; 5]> = kps
            .iter()
            .map(|kp| std::array::from_fn(|f| map.point(side, &kp[FINGERTIPS[f]])))
            .collect();
        // The whole initialization from one start configuration at an anchor frame: the
        // anchor solved from the start, then warm-started forwards to the last frame and
        // backwards to the first. Returns it and Σ_k L_ref.
        let run_init = |anchor: usize, start: &[f64]| -> (Vec<Vec<f64>>, f64) {
            let mut out: Vec<Vec<f64>> = vec![vec![]; n];
            let mut total = 0.0;
            let order = (anchor..n).chain((0..anchor).rev());
            let mut prev_arm = start.to_vec();
            for k in order {
                if k + 1 == anchor {
                    prev_arm = out[anchor].clone();
                }
                let mut p = InitProblem {
                    robot,
                    arm: &arm,
                    template: &templates[k],
                    wrist: adapted.mapped_wrist[h][k],
                    tips: tips[k],
                    lambda_ori: cfg.lambda_ori,
                    lambda_tip: cfg.lambda_tip,
                    lambda_warm: if k == anchor { 0.0 } else { cfg.lambda_warm },
                    previous: &prev_arm,
                };
                let rep = minimize_dense(
                    &mut p,
                    &prev_arm,
                    &arm.lower,
                    &arm.upper,
                    &cfg.frame_options,
                );
                total += rep.cost;
                prev_arm = rep.x.clone();
                out[k] = rep.x;
            }
            (out, total)
        };
        // Start configurations: home (anchored at the first frame) and the distinct IK
        // branches of the key frames (the deterministic seeds of
        // `scenes::ik::solve_multistart`), each anchored at its frame; the refinement keeps
        // the one with the lowest refined cost (a warm-started local solve cannot change
        // branch, and the branch nearest home may run into a joint limit before a grasp).
        let mut starts: Vec<(usize, Vec<f64>)> = vec![(0, home_arm.clone())];
        let (lo, hi) = robot.kinematics.dof_limits();
        // The grasp and release frames first (where the hand must be where the reference
        // says), then frames spread over the demonstration.
        let mut key_frames: Vec<usize> = adapted.holds.clone();
        key_frames.extend([0, n / 4, n / 2, 3 * n / 4]);
        'search: for &kf in &key_frames {
            for goal in [adapted.mapped_wrist[h][kf], adapted.base_ref[h][kf]] {
                let target = IkTarget {
                    link: c.hand_base,
                    link_t_frame: Isometry3::identity(),
                    world_t_frame: goal,
                    rotation_weight: crate::direct::ROTATION_WEIGHT,
                };
                for k in 1..INIT_RESTARTS {
                    let mut seed = templates[kf].clone();
                    for (i, &d) in c.arm_dofs.iter().enumerate() {
                        // Additive recurrence (Kronecker sequence) over the joint ranges: the
                        // irrational steps √2, √3, √5, … cover the 6-D box evenly.
                        let u = (0.5 + k as f64 * SEED_STEPS[i]).fract();
                        let (l, hh) = (lo[d].max(-3.1), hi[d].min(3.1));
                        seed[d] = l + (hh - l) * u;
                    }
                    let s = solve(
                        &robot.kinematics,
                        &c.arm_dofs,
                        &seed,
                        &seed,
                        &target,
                        &IkOptions::default(),
                    );
                    if !s.converged {
                        continue;
                    }
                    let q: Vec<f64> = c.arm_dofs.iter().map(|&d| s.q[d]).collect();
                    let distinct = starts.iter().filter(|o| o.0 == kf).all(|(_, o)| {
                        o.iter()
                            .zip(&q)
                            .map(|(a, b)| (a - b).abs())
                            .fold(0.0, f64::max)
                            > 0.3
                    });
                    if distinct && starts.iter().filter(|o| o.0 == kf).count() < STARTS_PER_FRAME {
                        starts.push((kf, q));
                        if starts.len() >= MAX_STARTS {
                            break 'search;
                        }
                    }
                }
            }
        }
        // Step 4: refinement, from each start's initialization (or, with `arm-init` off,
        // from home at every frame); the lowest refined cost wins.
        let shoulder = Point3::from(robot.link_position(&home, c.shoulder));
        let plane = plane_weights(&adapted.base_ref[h], &shoulder, &adapted.interaction[h], dt);
        let refine = RefineProblem {
            robot,
            arm: &arm,
            template: &home,
            reference: &adapted.base_ref[h],
            plane: &plane,
            lambda_r: cfg.lambda_r,
            lambda_p: if cfg.arm_plane { cfg.lambda_p } else { 0.0 },
            lambda_table: if cfg.table_clearance {
                cfg.lambda_table
            } else {
                0.0
            },
            table_margin: cfg.table_margin,
        };
        let smoothing = Smoothing {
            velocity: cfg.lambda_s,
            acceleration: 0.0,
            dof_weights: vec![],
        };
        // The candidate's worst hand-base position error at the holds beyond
        // `config::HOLD_TOLERANCE`: a trajectory that misses a grasp or release by more than
        // `HOLD_TOLERANCE` beyond the best candidate's miss loses to the ones that make them,
        // whatever its cost elsewhere (the rest poses at the start and end of a demonstration
        // are often out of the robot's reach and dominate the sum).
        // A trajectory `x`'s hand-base distance from the reference at frame k [m].
        let base_error = |x: &[f64], k: usize| -> f64 {
            let mut q = home.clone();
            for (i, &d) in c.arm_dofs.iter().enumerate() {
                q[d] = x[6 * k + i];
            }
            (robot.link_position(&q, c.hand_base) - adapted.base_ref[h][k].translation.vector)
                .norm()
        };
        let hold_miss = |x: &[f64]| -> f64 {
            adapted
                .holds
                .iter()
                .map(|&k| (base_error(x, k) - HOLD_TOLERANCE).max(0.0))
                .fold(0.0, f64::max)
        };
        let candidates: Vec<Vec<Vec<f64>>> = if cfg.arm_init {
            starts.iter().map(|(a, st)| run_init(*a, st).0).collect()
        } else {
            vec![vec![home_arm.clone(); n]]
        };
        // (init, refinement, hold miss).
        let mut solved: Vec<(Vec<Vec<f64>>, LmReport, f64)> = vec![];
        for init in candidates {
            let x0: Vec<f64> = init.iter().flatten().copied().collect();
            let rep = minimize_trajectory(
                &refine,
                &smoothing,
                &x0,
                &arm.lower,
                &arm.upper,
                &cfg.trajectory_options,
            );
            let miss = hold_miss(&rep.x);
            solved.push((init, rep, miss));
        }
        // Ranking: the smallest hold miss first (within `HOLD_TOLERANCE` of the smallest);
        // among those, a trajectory on the home
        // candidate's branch (its first frame within `SAME_BRANCH` of the home candidate's)
        // before one that reconfigures the arm on the way from home (a branch change swings
        // the whole arm through the workspace: measured, it swept distractors off the table);
        // then the lowest cost.
        let home_first: Vec<f64> = solved[0].1.x[..6].to_vec();
        let other_branch = |x: &[f64]| {
            x[..6]
                .iter()
                .zip(&home_first)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
                > SAME_BRANCH
        };
        // A candidate on another branch is admissible only when the approach to it (home →
        // above its join frame, straight in joint space or through the raised arm) keeps
        // every arm point above the lower of the move's ends (less `APPROACH_DIP`): a
        // reconfiguring swing that sweeps the table knocked objects off it (ObjRetarget's
        // paper run at 38c7f64: 40 of 120 trials physics-invalid, 19 with `arm-init` off).
        // The frame the robot joins the demonstration at (see `join_frame`).
        let join = |x: &[f64]| -> usize { join_frame(|k| base_error(x, k), first_contact) };
        // A route through the raised arm (`approach_route`) counts as keeping above.
        let sweeps = |x: &[f64]| -> bool {
            let j = join(x);
            let mut first = home.clone();
            for (i, &d) in c.arm_dofs.iter().enumerate() {
                first[d] = x[6 * j + i];
            }
            let mut above = first.clone();
            lift_arm(robot, side, &first, &mut above);
            !approach_route(robot, side, &home, &above).1
        };
        let solved: Vec<(Vec<Vec<f64>>, LmReport, f64)> = solved
            .into_iter()
            .enumerate()
            .filter(|(i, c)| *i == 0 || !other_branch(&c.1.x) || !sweeps(&c.1.x))
            .map(|(_, c)| c)
            .collect();
        let min_miss = solved.iter().map(|c| c.2).fold(f64::INFINITY, f64::min);
        let mut best: Option<(Vec<Vec<f64>>, LmReport, f64)> = None;
        for cand in solved {
            let key = |c: &(Vec<Vec<f64>>, LmReport, f64)| {
                (
                    c.2 > min_miss + HOLD_TOLERANCE,
                    other_branch(&c.1.x),
                    c.1.cost,
                )
            };
            if best.as_ref().is_none_or(|b| key(&cand) < key(b)) {
                best = Some(cand);
            }
        }
        let (init, rep, _) = best.expect("one candidate at least");
        if adapted.active[h] {
            start = start.max(join(&rep.x));
        }
        for (k, q) in out_frames.iter_mut().enumerate() {
            for (i, &d) in c.arm_dofs.iter().enumerate() {
                q[d] = rep.x[6 * k + i];
            }
        }
        // The demo object `o`'s observed points at frame k (demo world): the camera's cloud
        // carried along its track plus the tracked model's surface.
        let object_points = |k: usize, o: usize| -> Vec<Point3<f64>> {
            let obj = &demo.objects()[o];
            let carry = frames[k].objects()[o] * obj.pose().inverse();
            let mut cloud: Vec<Point3<f64>> = obj.cloud().iter().map(|p| carry * p).collect();
            cloud.extend(surfaces[o].iter().map(|p| frames[k].objects()[o] * p));
            cloud
        };
        // Demo world → the planned hand base at frame k, through a contact map `delta`.
        let to_hand_base = |k: usize, delta: &Isometry3<f64>| -> Isometry3<f64> {
            let arm_q: Vec<f64> = rep.x[6 * k..6 * k + 6].to_vec();
            arm.base_pose(&arm.poses(robot, &home, &arm_q)).inverse() * delta
        };
        // Step 5 + scheduler: hand commands.
        let fingers = grip::FingerGeometry::new(robot, side);
        let s = shoulder_index(side);
        let mut last_poly: Option<(usize, Vec<f64>)> = None;
        for k in 0..n {
            let body = frames[k].body();
            arm_keypoints[h].push([
                map.point(side, &body[s]),
                map.point(side, &body[s + 1]),
                map.point(side, &body[s + 2]),
            ]);
            let mut cmd = init_hand[k].clone();
            if let Some((o, delta)) = adapted.contact[h][k] {
                let cloud = object_points(k, o);
                let kp = &kps[k];
                let contacts = detect_contacts(kp, &cloud, demo.contact_threshold());
                let to_base = to_hand_base(k, &delta);
                let p0 = to_base * adapt::palm_centre(kp);
                let tetrahedra: Vec<Tetrahedron> = contacts
                    .iter()
                    .enumerate()
                    .filter_map(|(f, c)| {
                        c.map(|c| Tetrahedron {
                            finger: f,
                            human: [
                                p0,
                                to_base * kp[FINGERTIPS[f]],
                                to_base * kp[FINGERTIPS[ADJACENT[f]]],
                                to_base * c,
                            ],
                        })
                    })
                    .collect();
                if cfg.hand_geometry && !tetrahedra.is_empty() {
                    let start = match &last_poly {
                        Some((j, q)) if *j + 1 == k => q.clone(),
                        _ => init_hand[k].clone(),
                    };
                    let mut p = PolytopeProblem {
                        robot,
                        hand,
                        tetrahedra: &tetrahedra,
                        finger_weights: cfg.finger_weights,
                        lambda_pose: cfg.lambda_pose,
                        lambda_previous: cfg.lambda_hand_previous,
                        previous: &start,
                    };
                    let sol =
                        minimize_dense(&mut p, &start, &hand.lower, &hand.upper, &cfg.hand_options);
                    last_poly = Some((k, sol.x.clone()));
                    cmd = sol.x;
                    poly_frames[h].push(k);
                }
                // Grip closure (whichever hand module made the command): while a carried
                // object is held, each finger the demonstration has in contact is closed onto
                // the observed object (`grip`). How hard it then presses is the execution
                // layer's grasp closure (the plan's grasps, `schedule`).
                let held: Vec<Point3<f64>> = if cfg.grip_closure && adapted.grip[h][k] {
                    let cl: Vec<Point3<f64>> = cloud.iter().map(|p| to_base * p).collect();
                    fingers.near_palm(robot, &cl)
                } else {
                    vec![]
                };
                let solved = cmd.clone();
                for t in &tetrahedra {
                    let a = if t.finger == 0 { 1 } else { t.finger + 1 };
                    if !held.is_empty()
                        && let Some(x) =
                            fingers.close_onto(robot, &solved, t.finger, a, hand.upper[a], &held)
                    {
                        cmd[a] = x;
                    }
                }
            }
            for (i, &d) in c.hand_dofs.iter().enumerate() {
                out_frames[k][d] = cmd[i];
            }
        }
        // Thumb preshape (ours): the thumb's yaw of each hold, from `PRESHAPE_LEAD` before its
        // contact event (not before the side's previous hold ends) to the end of the hold.
        if cfg.thumb_preshape {
            let yaw = c.hand_dofs[0];
            let mut from = 0;
            let mut k = 0;
            while k < n {
                if adapted.grip[h][k] {
                    let value = out_frames[k][yaw];
                    let mut end = k;
                    while end < n && adapted.grip[h][end] {
                        end += 1;
                    }
                    // From `config::PRESHAPE_LEAD` before the contact event begins.
                    let mut start = k;
                    while start > from && adapted.contact[h][start - 1].is_some() {
                        start -= 1;
                    }
                    let lead = (PRESHAPE_LEAD / dt).round() as usize;
                    let begin = start.saturating_sub(lead).max(from);
                    for q in &mut out_frames[begin..end] {
                        q[yaw] = value;
                    }
                    from = end;
                    k = end;
                } else {
                    k += 1;
                }
            }
        }
        // Approach clearance (ours): before each grasp the fingers stay out of the object
        // (the grip closure's finger and object model, see the module doc).
        if cfg.approach_clearance {
            let lead = (PRESHAPE_LEAD / dt).round() as usize;
            let mut from = 0;
            for g in 0..n {
                if !adapted.grip[h][g] || (g > 0 && adapted.grip[h][g - 1]) {
                    continue;
                }
                let mut start = g;
                while start > from && adapted.contact[h][start - 1].is_some() {
                    start -= 1;
                }
                let Some((o, delta)) = adapted.contact[h][start] else {
                    continue;
                };
                let begin = start.saturating_sub(lead).max(from);
                for (k, q) in out_frames.iter_mut().enumerate().take(g).skip(begin) {
                    let to_base = to_hand_base(k, &delta);
                    let cloud: Vec<Point3<f64>> =
                        object_points(k, o).iter().map(|p| to_base * p).collect();
                    let cloud = fingers.near_palm(robot, &cloud);
                    let mut cmd: Vec<f64> = c.hand_dofs.iter().map(|&d| q[d]).collect();
                    for f in 0..5 {
                        // The thumb opens its pitch first, then swings its yaw back.
                        let actuators: &[usize] = if f == 0 { &[1, 0] } else { &[f + 1] };
                        for &a in actuators {
                            cmd[a] = fingers.open_clear(
                                robot,
                                &cmd,
                                (f, a),
                                hand.lower[a],
                                APPROACH_PENETRATION,
                                &cloud,
                            );
                        }
                    }
                    for (i, &d) in c.hand_dofs.iter().enumerate() {
                        q[d] = cmd[i];
                    }
                }
                from = g;
            }
        }
        // Release opening (ours): from each release of a carried object until
        // `PRESHAPE_LEAD` later (or the side's next contact event), the thumb's pitch and the
        // fingers stay at least as open as they were just before the grasp (the approach's
        // preshape, which passed around the object).
        if cfg.release_opening {
            let lead = (PRESHAPE_LEAD / dt).round() as usize;
            let mut g = 0;
            while g < n {
                if !adapted.grip[h][g] || (g > 0 && adapted.grip[h][g - 1]) {
                    g += 1;
                    continue;
                }
                let preshape: Vec<f64> = c
                    .hand_dofs
                    .iter()
                    .map(|&d| out_frames[g.saturating_sub(1)][d])
                    .collect();
                let mut release = g;
                while release < n && adapted.grip[h][release] {
                    release += 1;
                }
                let mut k = release;
                while k < n && k <= release + lead {
                    let event_starts = k > release
                        && adapted.contact[h][k].is_some()
                        && adapted.contact[h][k - 1].is_none();
                    if adapted.grip[h][k] || event_starts {
                        break;
                    }
                    for (i, &d) in c.hand_dofs.iter().enumerate().skip(1) {
                        out_frames[k][d] = out_frames[k][d].min(preshape[i]);
                    }
                    k += 1;
                }
                g = release;
            }
        }
        init_all[h] = init;
        reports.push(rep);
    }
    let [left, right]: [LmReport; 2] = reports.try_into().expect("two sides");
    // Approach waypoint above the join frame, in its branch (the home → join frame move may
    // change IK branch; ending it with a vertical descent keeps that swing off the table and
    // its objects).
    let mut via = out_frames[start].clone();
    for side in SIDES {
        lift_arm(robot, side, &out_frames[start], &mut via);
    }
    // Each side's route from home to the waypoint (`approach_route`), merged: a side with a
    // shorter route waits at home. The ranking checked each candidate's route to its own join
    // frame with the hand open; the waypoint played is at the common join frame (the latest
    // of the sides') with the hand as planned there, so its route is found again here, and
    // where none keeps above, the higher of the straight move and the route is taken.
    let routes: Vec<Vec<Vec<f64>>> = SIDES
        .iter()
        .map(|&side| approach_route(robot, side, &home, &via).0)
        .collect();
    let legs = routes.iter().map(Vec::len).max().unwrap_or(0);
    let route: Vec<Vec<f64>> = (0..legs)
        .map(|i| {
            let mut q = home.clone();
            for (&side, r) in SIDES.iter().zip(&routes) {
                if let Some(w) = r.get(i) {
                    for &d in &robot.side(side).arm_dofs {
                        q[d] = w[d];
                    }
                }
            }
            q
        })
        .collect();
    Ok(Retargeted {
        frames: out_frames,
        times: frames.iter().map(|f| f.t()).collect(),
        base_ref: adapted.base_ref,
        arm_keypoints,
        init: init_all,
        refinement: [left, right],
        polytope_frames: poly_frames,
        holds: adapted.holds,
        carry: adapted.carry,
        lift,
        approach_route: route,
        start,
        approach_via: via,
        hold_hand_speed: cfg.hold_hand_speed,
    })
}

/// The lowest point [m] of an arm (elbow, wrist, hand base, palm centre, fingertips) along
/// the straight joint-space move from `a` to `b`, sampled.
fn lowest_on_move(robot: &RobotModel, side: Side, a: &[f64], b: &[f64]) -> f64 {
    const SAMPLES: usize = 40;
    let c = robot.side(side);
    let mut points = vec![c.elbow, c.wrist, c.hand_base, c.palm_center];
    points.extend(&c.fingertips);
    let mut low = f64::INFINITY;
    for k in 0..=SAMPLES {
        let u = k as f64 / SAMPLES as f64;
        let q: Vec<f64> = a.iter().zip(b).map(|(x, y)| x + (y - x) * u).collect();
        let poses = robot.kinematics.fk(&q);
        for &l in &points {
            low = low.min(poses[l].translation.vector.z);
        }
    }
    low
}

/// The frame a refined arm trajectory joins the demonstration at: the first frame whose hand
/// base is within `JOIN_TOLERANCE` of the reference (`err(k)`, metres), searched up to
/// `latest` (the first contact event); frame 0 when none is. The demonstrations start with
/// the human hand resting on the table, a pose the robot's arm may reach only on some IK
/// branches: on another branch the refined trajectory sits up to 10 cm off the reference
/// there (joints at their limits) until the hand lifts off, and following those frames put
/// the robot's open fingers onto the object about to be grasped (soft_place's demo layout:
/// the toy shoved 5 cm).
fn join_frame(err: impl Fn(usize) -> f64, latest: usize) -> usize {
    (0..=latest)
        .find(|&k| err(k) <= JOIN_TOLERANCE)
        .unwrap_or(0)
}

/// The lowest point [m] of `side`'s arm along the joint-space polyline through `path`.
fn lowest_on_path(robot: &RobotModel, side: Side, path: &[&[f64]]) -> f64 {
    path.windows(2)
        .map(|w| lowest_on_move(robot, side, w[0], w[1]))
        .fold(f64::INFINITY, f64::min)
}

/// Waypoints (full configurations, only `side`'s arm changed) for the joint-space move from
/// `home` to `above` (the waypoint above a trajectory's join frame), and whether the move
/// keeps every arm point above the lower of its ends less `APPROACH_DIP`: none when the
/// straight move does; otherwise the reconfiguring route that first raises the arm along its
/// base axis (joints 2 and 3 to zero, the others as at home), turns joint 1 and the wrist
/// there, then comes down, if that route keeps above, and else the higher of the two (the
/// flag then false). A swing between IK branches (joint 1 by ~π) through the workspace sweeps
/// the table; with the upper arm and forearm straight along the base axis, turning joint 1
/// only spins the arm about itself.
fn approach_route(
    robot: &RobotModel,
    side: Side,
    home: &[f64],
    above: &[f64],
) -> (Vec<Vec<f64>>, bool) {
    let ends =
        lowest_on_move(robot, side, home, home).min(lowest_on_move(robot, side, above, above));
    let floor = ends - APPROACH_DIP;
    let straight = lowest_on_move(robot, side, home, above);
    if straight >= floor {
        return (vec![], true);
    }
    let arm = &robot.side(side).arm_dofs;
    let raised = |from: &[f64]| {
        let mut q = home.to_vec();
        for (i, &d) in arm.iter().enumerate() {
            q[d] = if i == 1 || i == 2 { 0.0 } else { from[d] };
        }
        q
    };
    let route = vec![raised(home), raised(above)];
    let path: Vec<&[f64]> = std::iter::once(home)
        .chain(route.iter().map(Vec::as_slice))
        .chain(std::iter::once(above))
        .collect();
    let low = lowest_on_path(robot, side, &path);
    if low >= floor {
        (route, true)
    } else if low > straight {
        (route, false)
    } else {
        (vec![], false)
    }
}

/// Sets `side`'s arm in `out` to the configuration whose hand base is `APPROACH_LIFT` above
/// where `q` puts it (IK from `q`, so on `q`'s branch; kept when within `VIA_TOLERANCE`, at
/// `q`'s hand orientation if possible, otherwise tilted by up to `VIA_MAX_TILT`, see
/// `VIA_ROTATION_RELAX`). Unchanged (no waypoint) when neither reaches.
fn lift_arm(robot: &RobotModel, side: Side, q: &[f64], out: &mut [f64]) {
    let c = robot.side(side);
    let mut goal = robot.link_pose(q, c.hand_base);
    goal.translation.vector.z += APPROACH_LIFT;
    for (relax, max_tilt) in [(1.0, f64::INFINITY), (VIA_ROTATION_RELAX, VIA_MAX_TILT)] {
        let target = IkTarget {
            link: c.hand_base,
            link_t_frame: Isometry3::identity(),
            world_t_frame: goal,
            rotation_weight: crate::direct::ROTATION_WEIGHT * relax,
        };
        let sol = solve(
            &robot.kinematics,
            &c.arm_dofs,
            q,
            q,
            &target,
            &IkOptions::default(),
        );
        // A waypoint need not be exact: within a few centimetres of the lifted pose is enough.
        if sol.converged || (sol.position_error < VIA_TOLERANCE && sol.rotation_error < max_tilt) {
            let (lo, hi) = robot.kinematics.dof_limits();
            for &d in &c.arm_dofs {
                out[d] = sol.q[d].clamp(lo[d], hi[d]);
            }
            return;
        }
    }
}

/// Step 6: the plan on one clock (see the module doc) and the reference at plan times.
pub fn schedule(input: &MethodInput, r: &Retargeted) -> MethodOutput {
    let robot = input.robot;
    let dt = input.control_dt;
    let kin = &robot.kinematics;
    let home = robot.home_configuration();
    let arm_dofs: Vec<usize> = SIDES
        .iter()
        .flat_map(|&s| robot.side(s).arm_dofs.clone())
        .collect();
    let hand_dofs: Vec<usize> = SIDES
        .iter()
        .flat_map(|&s| robot.side(s).hand_dofs.clone())
        .collect();
    let rated = |d: usize| kin.dof_joint(d).velocity * SPEED_MARGIN;
    // Uniform slow-down so every arm joint stays within its rated speed.
    let mut scale: f64 = 1.0;
    for w in r.frames[r.start..]
        .windows(2)
        .zip(r.times[r.start..].windows(2))
    {
        let ((a, b), t) = ((&w.0[0], &w.0[1]), w.1);
        let step = (t[1] - t[0]).max(1e-9);
        for &d in &arm_dofs {
            scale = scale.max((b[d] - a[d]).abs() / (step * rated(d)));
        }
    }
    // Approach: home → (the raised-arm route) → the waypoint above the join frame → the join
    // frame, min-jerk in joint space (a min-jerk move peaks at 1.875 × its mean speed).
    let leg = |from: &[f64], to: &[f64]| -> usize {
        let mut time = 0.5 * APPROACH_TIME;
        for &d in arm_dofs.iter().chain(&hand_dofs) {
            time = time.max(1.875 * (to[d] - from[d]).abs() / rated(d));
        }
        (time / dt).ceil() as usize
    };
    let mut targets: Vec<Vec<f64>> = Vec::new();
    let mut from = home.clone();
    for to in r
        .approach_route
        .iter()
        .chain([&r.approach_via, &r.frames[r.start]])
    {
        let ticks = leg(&from, to);
        for k in 1..ticks {
            let s = scenes::script::min_jerk(k as f64 / ticks as f64);
            targets.push(from.iter().zip(to).map(|(a, b)| a + (b - a) * s).collect());
        }
        targets.push(to.clone());
        from = to.clone();
    }
    let approach_ticks = targets.len();
    // The plan follows the frames from the join frame on.
    let t0 = r.times[r.start];
    let t_end = r.times[r.times.len() - 1];
    let n = r.frames.len();
    // Holds: (demo time, duration) — the hand's move from the previous hold (or the start)
    // to this frame's command at its rated speed, plus the settle time.
    let mut holds: Vec<(f64, f64)> = vec![];
    let mut prev_frame = r.start;
    for &k in &r.holds {
        let mut need: f64 = 0.0;
        for &d in &hand_dofs {
            let span = (r.frames[prev_frame..=k].iter().map(|q| q[d]))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v), hi.max(v))
                });
            need = need.max((span.1 - span.0) / rated(d));
        }
        holds.push((r.times[k], need / r.hold_hand_speed + HOLD_SETTLE));
        prev_frame = k;
    }
    let total_hold: f64 = holds.iter().map(|h| h.1).sum();
    // Plan time since the follow phase began → (demo time, whether a hold is on); the hand
    // speed and the plan's demo time share these hold windows (`Reference::times` below is
    // the inverse map).
    let to_demo = |tau: f64| {
        let mut acc = 0.0;
        for &(th, dur) in &holds {
            let at = (th - t0) * scale + acc;
            if tau < at {
                break;
            }
            if tau < at + dur {
                return (th, true);
            }
            acc += dur;
        }
        (t0 + (tau - acc) / scale, false)
    };
    let follow_ticks = (((t_end - t0) * scale + total_hold) / dt).floor() as usize;
    let mut j = r.start;
    // Per side, whether each tick is in a grasp (the frame it plays carries an object).
    let mut gripping: [Vec<bool>; 2] = [vec![false; approach_ticks], vec![false; approach_ticks]];
    for k in 0..=follow_ticks {
        let (t, in_hold) = to_demo(k as f64 * dt);
        let t = t.min(t_end);
        while j + 2 < n && r.times[j + 1] <= t {
            j += 1;
        }
        let (ta, tb) = (r.times[j], r.times[j + 1]);
        let u = ((t - ta) / (tb - ta).max(1e-12)).clamp(0.0, 1.0);
        let frame = if u >= 1.0 { j + 1 } else { j };
        for (h, g) in gripping.iter_mut().enumerate() {
            g.push(r.carry[h].get(frame).copied().unwrap_or(false));
        }
        let (a, b) = (&r.frames[j], &r.frames[j + 1]);
        let mut q: Vec<f64> = a.iter().zip(b).map(|(x, y)| x + (y - x) * u).collect();
        // Hand slew limit, slower during a hold.
        let speed = if in_hold { r.hold_hand_speed } else { 1.0 };
        if let Some(last) = targets.last() {
            for &d in &hand_dofs {
                let m = rated(d) * speed * dt;
                q[d] = last[d] + (q[d] - last[d]).clamp(-m, m);
            }
        }
        targets.push(q);
    }
    let approach_s = approach_ticks as f64 * dt;
    let reference = Reference {
        // The plan time a frame is reached: its scaled demo time plus every hold before it
        // (a hold at the frame itself starts when the frame is reached; `to_demo`'s inverse).
        times: r
            .times
            .iter()
            .map(|&t| {
                // Frames before the join frame: when the plan joins (the robot is not there).
                let t = t.max(t0);
                let held: f64 = holds.iter().filter(|h| h.0 < t).map(|h| h.1).sum();
                approach_s + (t - t0) * scale + held
            })
            .collect(),
        demo_frames: (0..n).collect(),
        wrists: r.base_ref.clone(),
        arm_keypoints: r.arm_keypoints.clone(),
    };
    let mut grasps = vec![];
    for (h, g) in gripping.iter().enumerate() {
        let mut k = 0;
        while k < g.len() {
            if g[k] {
                let start = k;
                while k < g.len() && g[k] {
                    k += 1;
                }
                grasps.push(scenes::executor::Grasp {
                    side: SIDES[h],
                    start_tick: start,
                    end_tick: k.min(targets.len()),
                });
            } else {
                k += 1;
            }
        }
    }
    MethodOutput {
        ik: None,
        plan: RobotPlan {
            grasps,
            control_dt: dt,
            targets,
            phases: vec![
                Phase {
                    name: "approach".into(),
                    start_tick: 0,
                },
                Phase {
                    name: "follow".into(),
                    start_tick: approach_ticks,
                },
            ],
        },
        reference,
    }
}

impl Retargeter for ObjRetarget {
    fn id(&self) -> &'static str {
        ID
    }

    fn ablations(&self) -> &'static [&'static str] {
        &ABLATIONS
    }

    fn plan(&self, input: &MethodInput) -> Result<MethodOutput, MethodError> {
        let cfg = match &self.config {
            Some(c) => c.clone(),
            None => {
                let mine: Vec<String> = input
                    .ablations
                    .iter()
                    .filter(|a| ABLATIONS.contains(&a.as_str()))
                    .cloned()
                    .collect();
                ObjRetargetConfig::with_ablations(&mine).map_err(|e| missing(&e))?
            }
        };
        let r = retarget(input, &cfg)?;
        Ok(schedule(input, &r))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn join_frame_is_the_first_tracked_frame_up_to_the_first_contact() {
        let errs = [0.10, 0.09, 0.03, 0.015, 0.0, 0.05];
        assert_eq!(join_frame(|k| errs[k], 5), 3);
        // Tracked from the start: frame 0.
        assert_eq!(join_frame(|k| [0.0, 0.1][k], 1), 0);
        // Not tracked before the first contact: frame 0 (the plan follows every frame).
        assert_eq!(join_frame(|k| errs[k], 2), 0);
    }
}
