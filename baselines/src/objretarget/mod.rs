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
//! Ablations ([`config::SWITCHES`]): `arm-init` (refinement starts from the home
//! configuration at every frame), `hand-init` (the open hand outside contact and as the
//! polytope solve's start), `hand-geometry` (step 2 throughout), `arm-plane` (λ_p = 0),
//! `init-retarget` (= `arm-init` + `hand-init`), and our additions' `grip-closure`,
//! `thumb-preshape`, `palm-clearance`, `place-clearance`, `approach-clearance`,
//! `table-clearance` and `release-opening`.
//!
//! The reference returned for the metrics: the adapted hand-base path x_w^ref (wrists) and
//! the shoulder-mapped human shoulder, elbow and wrist (arm keypoints), at the plan times of
//! their frames.

pub mod adapt;
mod approach;
pub mod arm;
mod arm_search;
pub mod config;
pub mod grip;
mod hand_commands;
pub mod polytope;
mod schedule;

pub use schedule::schedule;

use crate::human_map::ArmMap;
use crate::retargeter::{MethodError, MethodInput, MethodOutput, Retargeter, Switch};
use crate::solver::LmReport;
use crate::vector_hand::{HandKinematics, VectorHand};
use adapt::Adapted;
use arm::ArmKinematics;
use config::{ObjRetargetConfig, SWITCHES};
use nalgebra::{Isometry3, Point3};
use scenes::description::Side;
use scenes::human::shoulder_index;
use scenes::robot::{RobotModel, SideChain};
use scenes::world::ShapeQuery;

const ID: &str = "objretarget";
/// Points sampled on each object's model surface for the contact detection.
const SURFACE_POINTS: usize = 2000;

/// The ObjRetarget method with its configuration (default: the full method).
#[derive(Debug, Clone, Default)]
pub struct ObjRetarget {
    pub config: ObjRetargetConfig,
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

/// One side's fixed inputs to the per-side stages ([`arm_search`], [`hand_commands`]).
struct SideInputs<'a> {
    robot: &'a RobotModel,
    side: Side,
    /// The side's index in the `[left, right]` arrays.
    h: usize,
    chain: &'a SideChain,
    hand: &'a HandKinematics,
    arm: ArmKinematics,
    home: &'a [f64],
    adapted: &'a Adapted,
    /// The demonstration's frame period [s].
    dt: f64,
}

fn missing(what: &str) -> MethodError {
    MethodError::Missing { what: what.into() }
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
    // Step 1.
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
    for side in Side::BOTH {
        let h = side.index();
        let hand = vh.hand(side);
        // Step 2, and the table clearance of the reference it needs.
        let init_hand =
            hand_commands::initial(&vh, robot, side, &adapted.keypoints[h], cfg.hand_init);
        lift[h] = arm_search::table_clearance(
            robot,
            hand,
            &init_hand,
            &adapted.contact[h],
            &mut adapted.base_ref[h],
        );
        let s = SideInputs {
            robot,
            side,
            h,
            chain: robot.side(side),
            hand,
            arm: ArmKinematics::new(robot, side),
            home: &home,
            adapted: &adapted,
            dt,
        };
        // Steps 3 and 4.
        let arm = arm_search::solve_arm(&s, cfg, &map, &init_hand, first_contact);
        if adapted.active[h] {
            start = start.max(arm.join);
        }
        for (k, q) in out_frames.iter_mut().enumerate() {
            for (i, &d) in s.chain.arm_dofs.iter().enumerate() {
                q[d] = arm.refinement.x[6 * k + i];
            }
        }
        let sh = shoulder_index(side);
        arm_keypoints[h] = frames
            .iter()
            .map(|f| {
                let body = f.body();
                [
                    map.point(side, &body[sh]),
                    map.point(side, &body[sh + 1]),
                    map.point(side, &body[sh + 2]),
                ]
            })
            .collect();
        // Step 5 and the scheduler's additions to the hand commands.
        let geo = hand_commands::ContactGeometry {
            demo,
            surfaces: &surfaces,
            arm_x: &arm.refinement.x,
            fingers: grip::FingerGeometry::new(robot, side),
        };
        let (commands, polytope) = hand_commands::contact_commands(&s, cfg, &geo, &init_hand);
        for (q, cmd) in out_frames.iter_mut().zip(&commands) {
            for (i, &d) in s.chain.hand_dofs.iter().enumerate() {
                q[d] = cmd[i];
            }
        }
        poly_frames[h] = polytope;
        if cfg.thumb_preshape {
            hand_commands::thumb_preshape(&s, &mut out_frames);
        }
        if cfg.approach_clearance {
            hand_commands::approach_clearance(&s, &geo, &mut out_frames);
        }
        if cfg.release_opening {
            hand_commands::release_opening(&s, &mut out_frames);
        }
        init_all[h] = arm.init;
        reports.push(arm.refinement);
    }
    let [left, right]: [LmReport; 2] = reports.try_into().expect("two sides");
    let (via, route) = approach::waypoint_and_route(robot, &home, &out_frames[start]);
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

impl Retargeter for ObjRetarget {
    fn id(&self) -> &'static str {
        ID
    }

    fn label(&self) -> &'static str {
        "ObjRetarget"
    }

    fn switches(&self) -> &'static [Switch] {
        &SWITCHES
    }

    fn set_switches(&mut self, switches: &[&str]) -> Result<(), String> {
        self.config.turn_off(switches)
    }

    fn plan(&self, input: &MethodInput) -> Result<MethodOutput, MethodError> {
        let r = retarget(input, &self.config)?;
        Ok(schedule(input, &r))
    }
}

#[cfg(test)]
mod tests {
    use super::arm_search::join_frame;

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
