//! Synthetic human demonstrations ([`HumanDemo`]): a demonstrator ([`Demonstrator`]) performs
//! a task's script ([`Step`]s, written in each task file) in the task's demo layout, and the
//! recording holds what a perfect motion-capture rig would see at 30 Hz: body keypoints, the
//! 2 × 21 hand keypoints, every object's pose, object surface points and the true per-finger
//! contact flags.
//!
//! How each step is performed (all paths minimum-jerk; transports bulge sideways/upwards by the
//! profile's curvature; the wrist carries the profile's tremor):
//! - Grasp: reach to a pre-grasp 8 cm back along the palm normal and 4 cm up with the hand
//!   pre-shaped (up, over and down instead of the direct move when that would pass within
//!   1 cm of an object), approach, then close each digit until it touches the object's collision shape
//!   (first the whole digit, then its distal joints until the pad touches). The hand meets the
//!   object as the task's grip says (side wrap for boxes, from above for fruit) at the heading
//!   the oracle prefers; power grasps put the palm on the object, pinch grasps hold it in the
//!   fingertips 1.5 cm off the palm.
//! - Carry: lift, transport, lower to the step's target; the object moves rigidly with the hand
//!   (kinematically: this is the recorded human world, not a robot trial).
//! - Pour: bring the object upright to where rolling the wrist by the step's angle puts its
//!   mouth over the target point, roll, hold, roll back.
//! - Release: open the hand, withdraw 7 cm along the palm normal and 5 cm up (in two legs,
//!   back and up in the order that keeps the hand off the objects, when the straight move
//!   would not).
//! - Push: reach (as a grasp reaches) to 8 cm before the contact point, flat palm on the
//!   contact point, push along the direction; the pushed object slides
//!   with the palm up to its joint's stop.
//! - Together: both hands' steps at once, stretched to the same duration. A one-hand step
//!   leaves the other hand where it is.
//!
//! Every hand starts on the table at a rest pose clear of the layout's objects (moved outwards
//! when the default one would be on an object) and, if it moved, returns there at the end
//! (up, over and down when needed).
//!
//! The arm is solved per frame: shoulders on a trunk that leans about the pelvis just enough
//! to keep each wrist within 92 % of the arm's length, the elbow on its swivel circle at the
//! profile's habitual angle, moved as little as needed to keep the wrist bend human.

use crate::demonstrator::{Demonstrator, GraspStyle};
use crate::layout::LayoutError;
use crate::oracle;
use crate::task::{Layout, Step, Task, TaskScene};
use nalgebra::{Isometry3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use scenes::config::PhysicsConfig;
use scenes::description::Side;
use scenes::human::{
    self, BODY_KEYPOINTS, BodyDims, FINGER_RADIUS, FINGERTIPS, FingerPose, HAND_KEYPOINTS,
    HandModel, HandPose, PALM_HALF_THICKNESS, ThumbPose,
};
use scenes::objects::{Mobility, ObjectShape, PoseSpec};
use scenes::robot::RobotModel;
use scenes::script::min_jerk;
use scenes::world::{ShapeQuery, WorldError};
use std::sync::Arc;

/// Frame rate of a demonstration [Hz] (a video's).
pub const DEMO_RATE: f64 = 30.0;
/// Demo layouts are the task's layouts for trial indices from here on (`DEMO_TRIAL + seed`),
/// far from the trial indices runs use, so a demonstration is never recorded in a trial's
/// own layout.
pub const DEMO_TRIAL: u64 = 1_000_000;
/// A digit counts as touching an object when its surface is this close [m] (the finger
/// radius is subtracted from the keypoint's distance).
pub const TOUCH_TOLERANCE: f64 = 0.002;
/// Surface points per object in the recording.
pub const SURFACE_POINTS: usize = 400;
/// Pre-grasp offset: back along the palm normal and up [m].
const PREGRASP_BACK: f64 = 0.08;
const PREGRASP_UP: f64 = 0.04;
/// A demonstrator's free-space hand moves (reaches, the return to rest) keep the hand at
/// least this far [m] from every object (see `Planner::move_margin`): a person reaching for
/// a bottle does not put their fingers through it on the way. A direct move that comes
/// closer goes up, over and down instead, at the smallest height of [`VIA_LIFTS`] that
/// clears.
const MOVE_CLEARANCE: f64 = 0.01;
const VIA_LIFTS: [f64; 6] = [0.05, 0.10, 0.15, 0.20, 0.25, 0.30];
/// Samples along a move for the clearance check.
const CLEARANCE_SAMPLES: usize = 24;
/// How much closer than at its start or end a move may bring the hand to an object it
/// starts or ends near [m] (the sampled path's tolerance).
const CLEARANCE_SLACK: f64 = 0.001;
/// The rest pose moves outwards by this step [m], at most [`REST_SHIFTS`] times, until the
/// resting hand clears every object of the layout.
const REST_STEP: f64 = 0.02;
const REST_SHIFTS: usize = 10;
/// Withdrawal after a release: back along the palm normal and up [m].
const RELEASE_BACK: f64 = 0.07;
const RELEASE_UP: f64 = 0.05;
/// Gap between the palm and the object in a pinch grasp [m] (scaled by hand size).
const PINCH_GAP: f64 = 0.015;
/// Where the held object's centre sits along the fingers in the hand frame [m] (scaled):
/// power at the proximal phalanges, pinch at the middle phalanges.
const POWER_ALONG: f64 = 0.12;
const PINCH_ALONG: f64 = 0.135;
/// Push: palm normal tipped down from the push direction [rad], and where along the hand
/// the heel of the palm meets the pushed surface [m] (scaled).
const PUSH_TILT: f64 = 0.6;
const PALM_HEEL: f64 = 0.025;
/// Shortest move, approach, finger-closing and release durations [s].
const MIN_MOVE: f64 = 0.4;
const APPROACH_TIME: f64 = 0.6;
const CLOSE_TIME: f64 = 0.5;
const OPEN_TIME: f64 = 0.4;
const ROLL_TIME: f64 = 1.2;
/// Pauses at the start, after a grasp closes and at the end [s].
const PAUSE: f64 = 0.5;
const SETTLE: f64 = 0.2;
/// Move durations: `MOVE_FACTOR · length / speed` (a minimum-jerk move's peak speed is
/// 1.875× its mean, so the peak is 1.25× the profile's speed).
const MOVE_FACTOR: f64 = 1.5;
/// The trunk leans so that each wrist stays within this fraction of the arm's length.
const REACH_FRACTION: f64 = 0.92;
/// Largest trunk lean [rad].
const MAX_LEAN: f64 = 0.7;

/// Index of a hand in `[left, right]` arrays.
pub fn hand_index(side: Side) -> usize {
    match side {
        Side::Left => 0,
        Side::Right => 1,
    }
}
/// The sides in `[left, right]` order.
pub const SIDES: [Side; 2] = [Side::Left, Side::Right];

/// An object of the demo scene.
#[derive(Debug, Clone, PartialEq)]
pub struct DemoObject {
    pub name: String,
    /// Collision shape in the object's frame.
    pub shape: ObjectShape,
    /// Whether it can move (fixed containers and cabinets cannot).
    pub movable: bool,
    /// Outer surface points in the object's frame [m].
    pub surface: Vec<Point3<f64>>,
}

/// What a stretch of the demonstration is, for one hand.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PhaseKind {
    Idle,
    Reach,
    Grasp,
    Transport,
    Pour,
    Release,
    Push,
    Retreat,
}

/// A labelled time span of one hand.
#[derive(Debug, Clone, PartialEq)]
pub struct DemoPhase {
    pub hand: Side,
    pub kind: PhaseKind,
    pub object: Option<String>,
    pub start: f64,
    pub end: f64,
}

/// One recorded instant. Hand arrays are `[left, right]`.
#[derive(Debug, Clone, PartialEq)]
pub struct DemoFrame {
    pub t: f64,
    /// [`BODY_KEYPOINTS`] in the world.
    pub body: Vec<Point3<f64>>,
    /// Hand frames (wrist keypoint, z to the middle MCP, x the palm normal) in the world.
    pub wrists: [Isometry3<f64>; 2],
    /// The 21 MANO-order keypoints of each hand in the world.
    pub hands: [Vec<Point3<f64>>; 2],
    /// Finger joint angles of each hand.
    pub hand_poses: [HandPose; 2],
    /// Every object's pose (same order as [`HumanDemo::objects`]).
    pub objects: Vec<Isometry3<f64>>,
    /// Whether each digit (thumb … little) touches an object.
    pub contacts: [[bool; 5]; 2],
}

/// A human demonstration of one task.
#[derive(Debug, Clone, PartialEq)]
pub struct HumanDemo {
    pub task: String,
    pub demonstrator: Demonstrator,
    pub seed: u64,
    /// The layout it was recorded in.
    pub layout: Layout,
    pub rate: f64,
    pub objects: Vec<DemoObject>,
    pub frames: Vec<DemoFrame>,
    pub phases: Vec<DemoPhase>,
}

impl HumanDemo {
    /// Index of a named object.
    pub fn object_index(&self, name: &str) -> Option<usize> {
        self.objects.iter().position(|o| o.name == name)
    }
}

/// A demonstration that could not be made.
#[derive(Debug, thiserror::Error)]
pub enum DemoError {
    #[error("task {task}: demo layout: {source}")]
    Layout { task: String, source: LayoutError },
    #[error("task {task}: demo scene: {source}")]
    World { task: String, source: WorldError },
    #[error("task {task}: object '{object}' has a degenerate shape")]
    Shape { task: String, object: String },
    #[error("task {task}: the script names object '{object}', which the scene does not have")]
    UnknownObject { task: String, object: String },
    #[error(
        "task {task}, demonstrator {demonstrator}: the {side:?} wrist cannot reach {at:?} at t = {t:.2} s even leaning"
    )]
    Unreachable {
        task: String,
        demonstrator: String,
        side: Side,
        at: [f64; 3],
        t: f64,
    },
}

/// The scene objects of a built task scene, as the demo sees them: one object per role
/// (several bodies of one role, such as the plush toy's balls, become one compound in the
/// role's frame), each distractor on its own; the water is not tracked. `surface_points` per
/// object are sampled (0 for none).
pub fn scene_objects(
    task: &dyn Task,
    scene: &TaskScene,
    surface_points: usize,
) -> Result<(Vec<DemoObject>, Vec<Isometry3<f64>>), DemoError> {
    let w = &scene.world;
    let mut objects = vec![];
    let mut poses = vec![];
    let mut add = |name: String, bodies: &[usize], frame: Isometry3<f64>| {
        let parts: Vec<(PoseSpec, ObjectShape)> = bodies
            .iter()
            .map(|&b| {
                let rel = frame.inverse() * w.object_pose(b);
                (PoseSpec::from(rel), w.object_spec(b).shape.clone())
            })
            .collect();
        let shape =
            if parts.len() == 1 && is_identity(&(frame.inverse() * w.object_pose(bodies[0]))) {
                parts[0].1.clone()
            } else {
                ObjectShape::Compound { parts }
            };
        let query = ShapeQuery::new(&shape).ok_or_else(|| DemoError::Shape {
            task: task.id().into(),
            object: name.clone(),
        })?;
        objects.push(DemoObject {
            movable: bodies
                .iter()
                .all(|&b| w.object_spec(b).mobility == Mobility::Dynamic),
            surface: query.surface_points(surface_points),
            shape,
            name,
        });
        poses.push(frame);
        Ok::<(), DemoError>(())
    };
    for (role, bodies) in &scene.roles {
        match role.as_str() {
            "water" => {}
            "distractors" => {
                for (i, &b) in bodies.iter().enumerate() {
                    add(format!("distractor_{i}"), &[b], w.object_pose(b))?;
                }
            }
            _ => {
                let frame = task.true_pose(&scene.roles, &scene.layout, w, role);
                add(role.clone(), bodies, frame)?;
            }
        }
    }
    Ok((objects, poses))
}

fn is_identity(i: &Isometry3<f64>) -> bool {
    i.translation.vector.norm() < 1e-9 && i.rotation.angle() < 1e-9
}

/// Wrist motion of a segment: to a pose, with a sideways bulge at mid-path.
#[derive(Debug, Clone, Copy)]
struct WristMove {
    to: Isometry3<f64>,
    bulge: Vector3<f64>,
}

#[derive(Debug, Clone, Copy)]
enum Event {
    Attach(usize),
    Detach,
    /// The object slides along `direction` with the palm, by at most `max` [m].
    Slide {
        object: usize,
        direction: Vector3<f64>,
        max: f64,
    },
}

#[derive(Debug, Clone)]
struct Segment {
    duration: f64,
    wrist: Option<WristMove>,
    fingers: Option<HandPose>,
    event: Option<Event>,
    phase: PhaseKind,
    object: Option<String>,
}

impl Segment {
    fn hold(duration: f64, phase: PhaseKind) -> Self {
        Self {
            duration,
            wrist: None,
            fingers: None,
            event: None,
            phase,
            object: None,
        }
    }
}

/// A hand's planned state at the end of its segments so far.
struct HandPlan {
    model: HandModel,
    segments: Vec<Segment>,
    wrist: Isometry3<f64>,
    fingers: HandPose,
    /// Held object and the hand-to-object transform.
    held: Option<(usize, Isometry3<f64>)>,
    rest: Isometry3<f64>,
}

impl HandPlan {
    fn duration(&self) -> f64 {
        self.segments.iter().map(|s| s.duration).sum()
    }
    fn push(&mut self, s: Segment) {
        if let Some(m) = s.wrist {
            self.wrist = m.to;
        }
        if let Some(f) = s.fingers {
            self.fingers = f;
        }
        // (`Planner::attach` records what an attach holds.)
        if let Some(Event::Detach) = s.event {
            self.held = None;
        }
        self.segments.push(s);
    }
}

struct Planner<'a> {
    task: &'a dyn Task,
    demonstrator: &'a Demonstrator,
    scene: &'a TaskScene,
    objects: &'a [DemoObject],
    queries: Vec<ShapeQuery>,
    /// Object poses at the end of the segments planned so far.
    poses: Vec<Isometry3<f64>>,
    hands: [HandPlan; 2],
}

/// The relaxed rest pose of a hand on the table in front of the demonstrator: palm down,
/// fingers forward.
fn rest_pose(d: &Demonstrator, side: Side) -> Isometry3<f64> {
    let y = match side {
        Side::Left => 1.0,
        Side::Right => -1.0,
    } * (d.shoulder_half_width + 0.03);
    let rot = frame(-Vector3::z(), Vector3::x());
    Isometry3::from_parts(Translation3::new(0.14, y, 0.045), rot)
}

/// The hand rotation with palm normal `x` and finger direction `z` (made orthogonal).
fn frame(x: Vector3<f64>, z: Vector3<f64>) -> UnitQuaternion<f64> {
    let x = x.normalize();
    let z = (z - x * x.dot(&z)).normalize();
    let y = z.cross(&x);
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_basis_unchecked(&[x, y, z]))
}

fn up(p: &Isometry3<f64>, dz: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(p.translation.vector + Vector3::z() * dz),
        p.rotation,
    )
}

fn shifted(p: &Isometry3<f64>, d: Vector3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(p.translation.vector + d), p.rotation)
}

/// Pre-shaped open hand (thumb abducted to oppose).
fn preshape() -> HandPose {
    HandPose {
        thumb: ThumbPose {
            abduction: 0.2,
            radial: 0.95,
            mcp: 0.05,
            ip: 0.05,
        },
        fingers: [FingerPose {
            mcp: 0.1,
            abduction: 0.0,
            pip: 0.15,
        }; 4],
    }
}

/// Where the digits close to when nothing stops them.
fn closed(style: GraspStyle) -> HandPose {
    match style {
        GraspStyle::Power => HandPose {
            thumb: ThumbPose {
                abduction: 0.85,
                radial: 0.25,
                mcp: 0.25,
                ip: 0.35,
            },
            fingers: [FingerPose {
                mcp: 1.4,
                abduction: 0.0,
                pip: 1.6,
            }; 4],
        },
        GraspStyle::Pinch => HandPose {
            thumb: ThumbPose {
                abduction: 1.0,
                radial: 0.2,
                mcp: 0.3,
                ip: 0.4,
            },
            fingers: [FingerPose {
                mcp: 1.1,
                abduction: 0.0,
                pip: 1.0,
            }; 4],
        },
    }
}

/// `pose` with digit `d` (0 thumb … 4 little) blended from `a` to `b` by `s`.
fn blend_digit(pose: &HandPose, a: &HandPose, b: &HandPose, d: usize, s: f64) -> HandPose {
    let mixed = a.lerp(b, s);
    let mut out = *pose;
    if d == 0 {
        out.thumb = mixed.thumb;
    } else {
        out.fingers[d - 1] = mixed.fingers[d - 1];
    }
    out
}

/// Distance from a digit's surface to an object [m] (keypoint samples minus the finger radius).
/// Smallest gap [m] between a hand (bones at the finger radius, palm points at the palm's
/// half thickness) and any of the objects (`queries` at `poses`) other than `except`.
fn hand_gap(
    model: &HandModel,
    wrist: &Isometry3<f64>,
    fingers: &HandPose,
    queries: &[ShapeQuery],
    poses: &[Isometry3<f64>],
    except: Option<usize>,
) -> f64 {
    object_gaps(model, wrist, fingers, queries, poses)
        .enumerate()
        .filter(|(o, _)| Some(*o) != except)
        .map(|(_, g)| g)
        .fold(f64::INFINITY, f64::min)
}

/// The gap [m] between a hand (as in [`hand_gap`]) and each object, in order; the hand's
/// keypoints are computed once.
fn object_gaps<'a>(
    model: &'a HandModel,
    wrist: &Isometry3<f64>,
    fingers: &HandPose,
    queries: &'a [ShapeQuery],
    poses: &'a [Isometry3<f64>],
) -> impl Iterator<Item = f64> + 'a {
    let kp = model.world_keypoints(wrist, fingers);
    let palm = [kp[0], kp[5], kp[9], kp[13], kp[17], model.palm_centre(&kp)];
    queries.iter().zip(poses).map(move |(q, at)| {
        let digits = (0..5).map(|d| digit_gap(model, &kp, d, q, at));
        let palm = palm
            .iter()
            .map(|p| q.distance(at, p) - PALM_HALF_THICKNESS * model.scale);
        digits.chain(palm).fold(f64::INFINITY, f64::min)
    })
}

/// The rest pose of a hand on the table ([`rest_pose`]), moved outwards in steps of
/// [`REST_STEP`] while the resting open hand is closer than [`MOVE_CLEARANCE`] to an object
/// of the layout (a person does not rest their hand on the lemon they are about to pick up).
fn clear_rest_pose(
    d: &Demonstrator,
    side: Side,
    model: &HandModel,
    queries: &[ShapeQuery],
    poses: &[Isometry3<f64>],
) -> Isometry3<f64> {
    let outwards = match side {
        Side::Left => Vector3::y(),
        Side::Right => -Vector3::y(),
    };
    let rest = rest_pose(d, side);
    (0..=REST_SHIFTS)
        .map(|i| shifted(&rest, outwards * (REST_STEP * i as f64)))
        .find(|p| hand_gap(model, p, &HandPose::open(), queries, poses, None) >= MOVE_CLEARANCE)
        .unwrap_or(rest)
}

fn digit_gap(
    model: &HandModel,
    keypoints: &[Point3<f64>; HAND_KEYPOINTS],
    d: usize,
    query: &ShapeQuery,
    at: &Isometry3<f64>,
) -> f64 {
    model
        .digit_samples(keypoints, d, 4)
        .iter()
        .map(|p| query.distance(at, p))
        .fold(f64::INFINITY, f64::min)
        - FINGER_RADIUS * model.scale
}

fn tip_gap(
    model: &HandModel,
    keypoints: &[Point3<f64>; HAND_KEYPOINTS],
    d: usize,
    query: &ShapeQuery,
    at: &Isometry3<f64>,
) -> f64 {
    query.distance(at, &keypoints[FINGERTIPS[d]]) - FINGER_RADIUS * model.scale
}

/// Closes each digit from `start` towards `target` until it touches the object (then its
/// distal joint on until the pad touches); returns the closed pose.
fn close_on(
    model: &HandModel,
    wrist: &Isometry3<f64>,
    start: &HandPose,
    target: &HandPose,
    query: &ShapeQuery,
    at: &Isometry3<f64>,
) -> HandPose {
    const STEPS: usize = 100;
    let kp = |p: &HandPose| model.world_keypoints(wrist, p);
    let mut pose = *start;
    for d in 1..5 {
        let mut touched = false;
        let base = pose;
        let gap = |s: f64| {
            let cand = blend_digit(&base, start, target, d, s);
            (cand, digit_gap(model, &kp(&cand), d, query, at))
        };
        for i in 0..=STEPS {
            let s1 = i as f64 / STEPS as f64;
            if gap(s1).1 <= 0.0 {
                touched = true;
                // The touching instant, to a hundredth of a step.
                let (mut lo, mut hi) = ((i as f64 - 1.0).max(0.0) / STEPS as f64, s1);
                for _ in 0..7 {
                    let mid = 0.5 * (lo + hi);
                    if gap(mid).1 <= 0.0 {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                pose = gap(lo).0;
                break;
            }
        }
        if !touched {
            pose = gap(1.0).0;
        }
        if !touched {
            continue;
        }
        // Curl the distal joint until the pad meets the surface.
        for _ in 0..STEPS {
            if tip_gap(model, &kp(&pose), d, query, at) <= TOUCH_TOLERANCE {
                break;
            }
            // Curl the distal joint; where that would push the digit into the object, open
            // the proximal joint a little as well (the finger wraps round the surface).
            let inside = |p: &HandPose| {
                model
                    .digit_samples(&kp(p), d, 4)
                    .iter()
                    .any(|x| query.distance(at, x) < 0.5 * FINGER_RADIUS * model.scale)
            };
            let curl = |p: &HandPose, back: f64| {
                let mut c = *p;
                if d == 0 {
                    c.thumb.ip = (c.thumb.ip + 0.02).min(human::range::THUMB_IP[1]);
                    c.thumb.mcp = (c.thumb.mcp - back).max(human::range::THUMB_MCP[0]);
                } else {
                    let f = &mut c.fingers[d - 1];
                    f.pip = (f.pip + 0.02).min(human::range::PIP[1]);
                    f.mcp = (f.mcp - back).max(human::range::MCP[0]);
                }
                c
            };
            let Some(next) = [0.0, 0.01, 0.02, 0.04, 0.06, 0.1, 0.15]
                .iter()
                .map(|&b| curl(&pose, b))
                .find(|c| *c != pose && !inside(c))
            else {
                break;
            };
            pose = next;
        }
    }
    place_thumb(model, wrist, &pose, target, query, at)
}

/// Puts the thumb's pad on the object where it can reach it: a coordinate search over the
/// four thumb angles (within their ranges) for the smallest pad gap without the thumb going
/// into the object, starting from the opposition target. Where no pose reaches, the thumb
/// stays at the closest one (and records no contact).
fn place_thumb(
    model: &HandModel,
    wrist: &Isometry3<f64>,
    pose: &HandPose,
    target: &HandPose,
    query: &ShapeQuery,
    at: &Isometry3<f64>,
) -> HandPose {
    use human::range;
    let r = FINGER_RADIUS * model.scale;
    let cost = |p: &HandPose| {
        let k = model.world_keypoints(wrist, p);
        let tip = tip_gap(model, &k, 0, query, at);
        let inside: f64 = model
            .digit_samples(&k, 0, 4)
            .iter()
            .map(|x| (r - query.distance(at, x)).max(0.0))
            .sum();
        let t = &p.thumb;
        let u = &target.thumb;
        let reg = (t.abduction - u.abduction).powi(2)
            + (t.radial - u.radial).powi(2)
            + (t.mcp - u.mcp).powi(2)
            + (t.ip - u.ip).powi(2);
        tip.max(0.0) + 20.0 * inside + 1e-4 * reg
    };
    let ranges = [
        range::THUMB_ABDUCTION,
        range::THUMB_RADIAL,
        range::THUMB_MCP,
        range::THUMB_IP,
    ];
    let get = |p: &HandPose, i: usize| match i {
        0 => p.thumb.abduction,
        1 => p.thumb.radial,
        2 => p.thumb.mcp,
        _ => p.thumb.ip,
    };
    let set = |p: &mut HandPose, i: usize, v: f64| match i {
        0 => p.thumb.abduction = v,
        1 => p.thumb.radial = v,
        2 => p.thumb.mcp = v,
        _ => p.thumb.ip = v,
    };
    let mut best = *pose;
    best.thumb = target.thumb;
    let mut best_cost = cost(&best);
    for step in [0.2, 0.1, 0.05, 0.02, 0.01, 0.005] {
        loop {
            let mut improved = false;
            for (i, rg) in ranges.iter().enumerate() {
                for sign in [-1.0, 1.0] {
                    let mut c = best;
                    set(&mut c, i, (get(&best, i) + sign * step).clamp(rg[0], rg[1]));
                    let cc = cost(&c);
                    if cc < best_cost - 1e-12 {
                        best = c;
                        best_cost = cc;
                        improved = true;
                    }
                }
            }
            if !improved {
                break;
            }
        }
    }
    best
}

impl Planner<'_> {
    fn object(&self, name: &str) -> Result<usize, DemoError> {
        self.objects
            .iter()
            .position(|o| o.name == name)
            .ok_or_else(|| DemoError::UnknownObject {
                task: self.task.id().into(),
                object: name.into(),
            })
    }

    fn move_time(&self, from: &Isometry3<f64>, to: &Isometry3<f64>) -> f64 {
        let l = (to.translation.vector - from.translation.vector).norm();
        let turn = (from.rotation.inverse() * to.rotation).angle() * 0.15;
        (MOVE_FACTOR * (l + turn) / self.demonstrator.speed).max(MIN_MOVE)
    }

    /// How well a move of hand `h` from `from` (wrist and fingers) to `to`, interpolated as
    /// [`Player::advance`] plays it, keeps clear of the objects it does not hold [m]: the
    /// smallest, over the move and the objects, of the hand's gap to the object minus the gap
    /// required of it. The move must keep [`MOVE_CLEARANCE`] from an object, or, from one the
    /// hand is already closer to at the start or must come closer to at the end (a withdrawal
    /// from a released object, a pre-push pose by the drawer), not come closer than that
    /// (within [`CLEARANCE_SLACK`]). Non-negative: the move clears. `relax[0]`, `relax[1]`:
    /// whether the start, the end is a pose the hand must take (then its gap may lower the
    /// requirement) rather than a waypoint the planner chose: a waypoint near an object does
    /// not excuse the move to it (measured: a reach's rise from the rest pose ended with the
    /// thumb 3 mm from an open drawer, and the demonstrator's tremor took it 2 mm into it).
    fn move_margin(
        &self,
        h: usize,
        from: (Isometry3<f64>, HandPose),
        to: &WristMove,
        fingers: Option<HandPose>,
        relax: [bool; 2],
    ) -> f64 {
        let (a, f0) = from;
        let f1 = fingers.unwrap_or(f0);
        let gaps = |w: &Isometry3<f64>, f: &HandPose, relax: bool| -> Vec<f64> {
            if relax {
                self.hand_gaps(h, w, f)
            } else {
                vec![f64::INFINITY; self.queries.len()]
            }
        };
        let gaps_start = gaps(&a, &f0, relax[0]);
        let gaps_end = gaps(&to.to, &f1, relax[1]);
        let required: Vec<f64> = gaps_start
            .iter()
            .zip(&gaps_end)
            .map(|(s, e)| MOVE_CLEARANCE.min(*s).min(*e) - CLEARANCE_SLACK)
            .collect();
        (1..CLEARANCE_SAMPLES)
            .map(|i| {
                let u = i as f64 / CLEARANCE_SAMPLES as f64;
                let p = a.translation.vector.lerp(&to.to.translation.vector, u)
                    + to.bulge * (std::f64::consts::PI * u).sin();
                let r = a.rotation.slerp(&to.to.rotation, u);
                let w = Isometry3::from_parts(Translation3::from(p), r);
                self.hand_gaps(h, &w, &f0.lerp(&f1, u))
                    .iter()
                    .zip(&required)
                    .map(|(g, r)| g - r)
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The gap [m] between hand `h` at `wrist` in posture `fingers` and each object at its
    /// planned pose (infinite for the object the hand holds).
    fn hand_gaps(&self, h: usize, wrist: &Isometry3<f64>, fingers: &HandPose) -> Vec<f64> {
        let held = self.hands[h].held.map(|(o, _)| o);
        object_gaps(
            &self.hands[h].model,
            wrist,
            fingers,
            &self.queries,
            &self.poses,
        )
        .enumerate()
        .map(|(o, g)| if Some(o) == held { f64::INFINITY } else { g })
        .collect()
    }

    /// A free-space move of hand `h` to `to` (the fingers going to `fingers` on the way): the
    /// direct move (with the profile's bulge) if it clears the objects ([`Self::move_margin`]),
    /// otherwise up, over and down: straight up from where the hand is, across to above `to`,
    /// straight down onto it, at the lowest of [`VIA_LIFTS`] whose three legs all clear (the
    /// clearest if none does).
    fn free_move(
        &self,
        h: usize,
        to: Isometry3<f64>,
        fingers: Option<HandPose>,
        phase: PhaseKind,
    ) -> Vec<Segment> {
        let start = (self.hands[h].wrist, self.hands[h].fingers);
        let leg = |from: &Isometry3<f64>, to: Isometry3<f64>, bulge: bool| Segment {
            fingers,
            ..self.mv_from(from, to, bulge, phase)
        };
        let margin = |from: (Isometry3<f64>, HandPose), seg: &Segment, relax: [bool; 2]| {
            seg.wrist.map_or(f64::INFINITY, |m| {
                self.move_margin(h, from, &m, seg.fingers, relax)
            })
        };
        let direct = leg(&start.0, to, true);
        let m = margin(start, &direct, [true, true]);
        if m >= 0.0 {
            return vec![direct];
        }
        let mut best = (m, vec![direct]);
        for lift in VIA_LIFTS {
            let (rise, over) = (up(&start.0, lift), up(&to, lift));
            // The fingers take their new posture on the first leg.
            let mut legs = vec![
                leg(&start.0, rise, false),
                leg(&rise, over, true),
                leg(&over, to, false),
            ];
            legs[1].fingers = None;
            legs[2].fingers = None;
            let after = fingers.unwrap_or(start.1);
            // The waypoints above the start and the goal do not relax the clearance.
            let m = margin(start, &legs[0], [true, false])
                .min(margin((rise, after), &legs[1], [false, false]))
                .min(margin((over, after), &legs[2], [false, true]));
            if m > best.0 {
                best = (m, legs);
            }
            if m >= 0.0 {
                break;
            }
        }
        best.1
    }

    /// The withdrawal after a release: back along the palm normal by [`RELEASE_BACK`] and up
    /// by [`RELEASE_UP`] in one straight move if that clears the objects
    /// ([`Self::move_margin`]; the hand starts at the released object) and ends at least
    /// [`MOVE_CLEARANCE`] from every object; otherwise the shortest two-leg withdrawal that
    /// does (first leg back by none, half or all of [`RELEASE_BACK`] and up, then the rest of
    /// the way back at a height from [`VIA_LIFTS`]; the clearest if none does): a hand that set
    /// a box down in a drawer under a cabinet draws back before it lifts out.
    fn withdrawal(&self, h: usize) -> Vec<Segment> {
        let (w, fingers) = (self.hands[h].wrist, self.hands[h].fingers);
        let back = -(w.rotation * Vector3::x()) * RELEASE_BACK;
        let at = |along: f64, height: f64| shifted(&w, back * along + Vector3::z() * height);
        let mut routes: Vec<Vec<Isometry3<f64>>> = vec![vec![at(1.0, RELEASE_UP)]];
        let heights: Vec<f64> = std::iter::once(RELEASE_UP).chain(VIA_LIFTS).collect();
        for along in [1.0, 0.5, 0.0] {
            for &first in &heights {
                for &last in heights.iter().filter(|&&l| l >= first) {
                    if along < 1.0 || first < last {
                        routes.push(vec![at(along, first), at(1.0, last)]);
                    }
                }
            }
        }
        let length = |r: &[Isometry3<f64>]| {
            std::iter::once(&w)
                .chain(r)
                .collect::<Vec<_>>()
                .windows(2)
                .map(|p| (p[1].translation.vector - p[0].translation.vector).norm())
                .sum::<f64>()
        };
        routes.sort_by(|a, b| length(a).total_cmp(&length(b)));
        let mut best: Option<(f64, Vec<Segment>)> = None;
        for route in routes {
            let mut from = w;
            let mut m = f64::INFINITY;
            let mut segs = vec![];
            for to in &route {
                let seg = self.mv_from(&from, *to, false, PhaseKind::Release);
                if let Some(mv) = seg.wrist {
                    m = m.min(self.move_margin(h, (from, fingers), &mv, None, [true, true]));
                }
                from = *to;
                segs.push(seg);
            }
            // The withdrawal ends clear of everything.
            let end = self
                .hand_gaps(h, &from, &fingers)
                .into_iter()
                .fold(f64::INFINITY, f64::min);
            m = m.min(end - MOVE_CLEARANCE);
            if m >= 0.0 {
                return segs;
            }
            if best.as_ref().is_none_or(|b| m > b.0) {
                best = Some((m, segs));
            }
        }
        best.expect("at least the direct route").1
    }

    /// A move from `from` to `to` over the profile's move time, with its bulge if `bulge`.
    fn mv_from(
        &self,
        from: &Isometry3<f64>,
        to: Isometry3<f64>,
        bulge: bool,
        phase: PhaseKind,
    ) -> Segment {
        Segment {
            duration: self.move_time(from, &to),
            wrist: Some(WristMove {
                to,
                bulge: if bulge {
                    self.bulge(from, &to)
                } else {
                    Vector3::zeros()
                },
            }),
            ..Segment::hold(0.0, phase)
        }
    }

    /// A sideways/upward bulge for a transport from `a` to `b`.
    fn bulge(&self, a: &Isometry3<f64>, b: &Isometry3<f64>) -> Vector3<f64> {
        let d = b.translation.vector - a.translation.vector;
        let l = d.norm();
        if l < 1e-6 {
            return Vector3::zeros();
        }
        let mut side = Vector3::z().cross(&(d / l));
        if side.x < 0.0 {
            side = -side;
        }
        (Vector3::z() * 0.7 + side * 0.3).normalize() * (self.demonstrator.path_curvature * l)
    }

    /// A move of hand `h` from where it is to `to` (see [`Self::mv_from`]).
    fn mv(&self, h: usize, to: Isometry3<f64>, bulge: bool, phase: PhaseKind) -> Segment {
        self.mv_from(&self.hands[h].wrist, to, bulge, phase)
    }

    fn plan_step(&mut self, step: &Step) -> Result<(), DemoError> {
        match step {
            Step::Together(steps) => {
                let t0 = self.hands.each_ref().map(|h| h.segments.len());
                for s in steps {
                    self.plan_step(s)?;
                }
                // Stretch each hand's new segments to the longest hand's.
                let durations: Vec<f64> = (0..2)
                    .map(|h| {
                        self.hands[h].segments[t0[h]..]
                            .iter()
                            .map(|s| s.duration)
                            .sum()
                    })
                    .collect();
                let longest = durations[0].max(durations[1]);
                for h in 0..2 {
                    if durations[h] > 1e-9 {
                        let k = longest / durations[h];
                        for s in &mut self.hands[h].segments[t0[h]..] {
                            s.duration *= k;
                        }
                    } else {
                        self.hands[h].push(Segment::hold(longest, PhaseKind::Idle));
                    }
                }
                return Ok(());
            }
            Step::Grasp { hand, object } => self.grasp(*hand, object)?,
            Step::Carry {
                hand,
                object,
                to,
                lift,
                ..
            } => self.carry(*hand, object, to, *lift)?,
            Step::Pour {
                hand,
                object,
                mouth,
                over,
                angle,
                hold,
            } => self.pour(*hand, object, mouth, over, *angle, *hold)?,
            Step::Release { hand, object } => self.release(*hand, object)?,
            Step::Push {
                hand,
                object,
                contact,
                direction,
                distance,
            } => self.push(*hand, object, contact, direction, *distance)?,
        }
        Ok(())
    }

    /// After a one-hand step inside a plan (not inside `Together`), the other hand waits.
    fn sync(&mut self) {
        let (a, b) = (self.hands[0].duration(), self.hands[1].duration());
        if a < b {
            self.hands[0].push(Segment::hold(b - a, PhaseKind::Idle));
        } else if b < a {
            self.hands[1].push(Segment::hold(a - b, PhaseKind::Idle));
        }
    }

    fn grasp(&mut self, side: Side, name: &str) -> Result<(), DemoError> {
        let h = hand_index(side);
        let o = self.object(name)?;
        let at = self.poses[o];
        let grip = self.task.grip(name);
        // Of the grip's headings, the one closest to the direction from the shoulder.
        let sh = self.shoulder_rest(side);
        let natural = (at.translation.y - sh.y).atan2(at.translation.x - sh.x);
        let off = |psi: f64| {
            (psi - natural + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI
        };
        let psi = oracle::headings(side, &at, &grip)
            .into_iter()
            .min_by(|a, b| off(*a).abs().total_cmp(&off(*b).abs()))
            .unwrap_or(natural);
        let rot = oracle::hand_orientation(side, grip.style, psi);
        let normal = rot * Vector3::x();
        let centre = Point3::from(at.translation.vector + Vector3::z() * grip.height);
        // How far the object's surface is from its grasp centre towards the palm.
        let q = &self.queries[o];
        let r = self.objects[o].shape.bounding_radius() + 0.05;
        let extent = q
            .cast_ray(&at, &(centre - normal * 2.0 * r), &normal, 4.0 * r)
            .map(|t| 2.0 * r - t)
            .unwrap_or(0.0)
            .max(0.0);
        let s = self.hands[h].model.scale;
        let (gap, along) = match self.demonstrator.grasp {
            GraspStyle::Power => (0.0, POWER_ALONG),
            GraspStyle::Pinch => (PINCH_GAP, PINCH_ALONG),
        };
        let local = Vector3::new(extent + PALM_HALF_THICKNESS * s + gap * s, 0.0, along * s);
        let wrist = Isometry3::from_parts(Translation3::from(centre.coords - rot * local), rot);
        let pre = shifted(&wrist, -normal * PREGRASP_BACK + Vector3::z() * PREGRASP_UP);
        for mut reach in self.free_move(h, pre, Some(preshape()), PhaseKind::Reach) {
            reach.object = Some(name.into());
            self.hands[h].push(reach);
        }
        let mut approach = self.mv(h, wrist, false, PhaseKind::Reach);
        approach.duration = approach.duration.max(APPROACH_TIME);
        approach.object = Some(name.into());
        self.hands[h].push(approach);
        let model = self.hands[h].model;
        let target = closed(self.demonstrator.grasp);
        let closed = close_on(&model, &wrist, &preshape(), &target, q, &at);
        self.hands[h].push(Segment {
            duration: CLOSE_TIME,
            wrist: None,
            fingers: Some(closed),
            event: None,
            phase: PhaseKind::Grasp,
            object: Some(name.into()),
        });
        self.attach(h, o);
        let mut settle = Segment::hold(SETTLE, PhaseKind::Grasp);
        settle.object = Some(name.into());
        self.hands[h].push(settle);
        Ok(())
    }

    fn attach(&mut self, h: usize, o: usize) {
        let x = self.hands[h].wrist.inverse() * self.poses[o];
        self.hands[h].push(Segment {
            event: Some(Event::Attach(o)),
            ..Segment::hold(0.0, PhaseKind::Grasp)
        });
        self.hands[h].held = Some((o, x));
    }

    fn held(&self, h: usize, name: &str) -> Result<(usize, Isometry3<f64>), DemoError> {
        let o = self.object(name)?;
        match self.hands[h].held {
            Some((held, x)) if held == o => Ok((o, x)),
            // Not holding it (a script without a grasp): hold it where the hand is.
            _ => Ok((o, self.hands[h].wrist.inverse() * self.poses[o])),
        }
    }

    fn carry(
        &mut self,
        side: Side,
        name: &str,
        to: &Isometry3<f64>,
        lift: f64,
    ) -> Result<(), DemoError> {
        let h = hand_index(side);
        let (o, x) = self.held(h, name)?;
        let from = self.poses[o];
        let xi = x.inverse();
        let waypoints = [(up(&from, lift), false), (up(to, lift), true), (*to, false)];
        for (obj, bulge) in waypoints {
            let mut seg = self.mv(h, obj * xi, bulge, PhaseKind::Transport);
            seg.object = Some(name.into());
            self.hands[h].push(seg);
        }
        self.poses[o] = *to;
        Ok(())
    }

    fn pour(
        &mut self,
        side: Side,
        name: &str,
        mouth: &Vector3<f64>,
        over: &Point3<f64>,
        angle: f64,
        hold: f64,
    ) -> Result<(), DemoError> {
        let h = hand_index(side);
        let (o, x) = self.held(h, name)?;
        let rot = self.hands[h].wrist.rotation;
        let shoulder = self.shoulder_rest(side);
        let mouth_in_hand = x * Point3::from(*mouth);
        let candidates = [angle, -angle].map(|a| {
            let rolled = rot * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), a);
            let t = over.coords - rolled * mouth_in_hand.coords;
            (
                Isometry3::from_parts(Translation3::from(t), rot),
                Isometry3::from_parts(Translation3::from(t), rolled),
            )
        });
        let (upright, rolled) = if (candidates[0].0.translation.vector - shoulder.coords).norm()
            <= (candidates[1].0.translation.vector - shoulder.coords).norm()
        {
            candidates[0]
        } else {
            candidates[1]
        };
        let mut seg = self.mv(h, upright, true, PhaseKind::Transport);
        seg.object = Some(name.into());
        self.hands[h].push(seg);
        for (to, duration) in [(rolled, ROLL_TIME), (rolled, hold), (upright, ROLL_TIME)] {
            let mut seg = self.mv(h, to, false, PhaseKind::Pour);
            seg.duration = duration;
            seg.object = Some(name.into());
            self.hands[h].push(seg);
        }
        self.poses[o] = upright * x;
        Ok(())
    }

    fn release(&mut self, side: Side, name: &str) -> Result<(), DemoError> {
        let h = hand_index(side);
        self.hands[h].push(Segment {
            event: Some(Event::Detach),
            object: Some(name.into()),
            ..Segment::hold(0.0, PhaseKind::Release)
        });
        self.hands[h].push(Segment {
            duration: OPEN_TIME,
            fingers: Some(HandPose::open()),
            object: Some(name.into()),
            ..Segment::hold(0.0, PhaseKind::Release)
        });
        for mut seg in self.withdrawal(h) {
            seg.object = Some(name.into());
            self.hands[h].push(seg);
        }
        Ok(())
    }

    fn push(
        &mut self,
        side: Side,
        name: &str,
        contact: &Point3<f64>,
        direction: &Vector3<f64>,
        distance: f64,
    ) -> Result<(), DemoError> {
        let h = hand_index(side);
        let o = self.object(name)?;
        let dir = direction.normalize();
        // Palm facing forward and tipped down, fingers up and forward: the heel of the palm
        // meets the contact point (a palm held vertical would need a 90° wrist extension).
        let (c, s) = (PUSH_TILT.cos(), PUSH_TILT.sin());
        let rot = frame(dir * c - Vector3::z() * s, dir * s + Vector3::z() * c);
        let model = self.hands[h].model;
        let flat = HandPose::open();
        let pc = model.palm_centre(&model.keypoints(&flat));
        let local = Vector3::new(
            PALM_HALF_THICKNESS * model.scale,
            pc.y,
            PALM_HEEL * model.scale,
        );
        let at = Isometry3::from_parts(Translation3::from(contact.coords - rot * local), rot);
        let pre = shifted(&at, -dir * PREGRASP_BACK);
        for mut reach in self.free_move(h, pre, Some(flat), PhaseKind::Reach) {
            reach.object = Some(name.into());
            self.hands[h].push(reach);
        }
        let mut approach = self.mv(h, at, false, PhaseKind::Reach);
        approach.duration = approach.duration.max(APPROACH_TIME);
        approach.object = Some(name.into());
        self.hands[h].push(approach);
        // The palm stops where the object's joint stops it.
        let room = self.slide_room(name, &dir).min(distance);
        let mut seg = self.mv(h, shifted(&at, dir * room), false, PhaseKind::Push);
        seg.event = Some(Event::Slide {
            object: o,
            direction: dir,
            max: room,
        });
        seg.object = Some(name.into());
        self.hands[h].push(seg);
        self.poses[o] = shifted(&self.poses[o], dir * room);
        let mut back = self.mv(
            h,
            shifted(&at, dir * (room - PREGRASP_BACK)),
            false,
            PhaseKind::Retreat,
        );
        back.event = Some(Event::Detach);
        back.object = Some(name.into());
        self.hands[h].push(back);
        Ok(())
    }

    /// How far an object on a prismatic joint can slide along `dir` before its stop.
    fn slide_room(&self, name: &str, dir: &Vector3<f64>) -> f64 {
        let w = &self.scene.world;
        let Some(&j) = self.scene.joints.get(name) else {
            return f64::INFINITY;
        };
        let spec = w.object_joint_spec(j);
        let scenes::objects::ObjectJointKind::Prismatic { limits, .. } = spec.kind else {
            return f64::INFINITY;
        };
        let axis =
            (w.object_pose(spec.parent) * spec.parent_anchor.to_isometry()).rotation * Vector3::x();
        let pos = w.object_joint_position(j);
        let along = axis.dot(dir);
        if along > 1e-6 {
            (limits[1] - pos) / along
        } else if along < -1e-6 {
            (pos - limits[0]) / -along
        } else {
            0.0
        }
        .max(0.0)
    }

    fn shoulder_rest(&self, side: Side) -> Point3<f64> {
        let d = self.demonstrator;
        let y = match side {
            Side::Left => d.shoulder_half_width,
            Side::Right => -d.shoulder_half_width,
        };
        Point3::new(d.shoulder_x, y, d.shoulder_height)
    }

    fn retreat(&mut self) {
        for h in 0..2 {
            let rest = self.hands[h].rest;
            if (self.hands[h].wrist.translation.vector - rest.translation.vector).norm() > 1e-6
                || self.hands[h].fingers != HandPose::open()
            {
                for seg in self.free_move(h, rest, Some(HandPose::open()), PhaseKind::Retreat) {
                    self.hands[h].push(seg);
                }
            }
        }
        self.sync();
        for h in 0..2 {
            self.hands[h].push(Segment::hold(PAUSE, PhaseKind::Idle));
        }
    }
}

/// An object sliding with the palm: which, its pose and the wrist position when the push
/// began, the direction and the largest slide [m].
type Slide = (usize, Isometry3<f64>, Vector3<f64>, Vector3<f64>, f64);

/// Where a hand is at one time while the segments play.
struct Player {
    wrist: Isometry3<f64>,
    fingers: HandPose,
    seg: usize,
    seg_start: f64,
    seg_wrist: Isometry3<f64>,
    seg_fingers: HandPose,
    held: Option<(usize, Isometry3<f64>)>,
    slide: Option<Slide>,
}

impl Player {
    /// Advances to time `t`, applying events; returns the phase and object of the segment.
    fn advance(
        &mut self,
        segs: &[Segment],
        t: f64,
        poses: &[Isometry3<f64>],
    ) -> (PhaseKind, Option<String>) {
        while self.seg < segs.len() && t >= self.seg_start + segs[self.seg].duration {
            // Finish the segment and start the next.
            let s = &segs[self.seg];
            if let Some(m) = s.wrist {
                self.wrist = m.to;
            }
            if let Some(f) = s.fingers {
                self.fingers = f;
            }
            self.seg_start += s.duration;
            self.seg += 1;
            self.start_segment(segs, poses);
        }
        if self.seg >= segs.len() {
            return (PhaseKind::Idle, None);
        }
        let s = &segs[self.seg];
        let u = if s.duration > 0.0 {
            min_jerk((t - self.seg_start) / s.duration)
        } else {
            1.0
        };
        if let Some(m) = s.wrist {
            let a = self.seg_wrist;
            let p = a.translation.vector.lerp(&m.to.translation.vector, u)
                + m.bulge * (std::f64::consts::PI * u).sin();
            let r = a.rotation.slerp(&m.to.rotation, u);
            self.wrist = Isometry3::from_parts(Translation3::from(p), r);
        }
        if let Some(f) = s.fingers {
            self.fingers = self.seg_fingers.lerp(&f, u);
        }
        (s.phase, s.object.clone())
    }

    fn start_segment(&mut self, segs: &[Segment], poses: &[Isometry3<f64>]) {
        self.seg_wrist = self.wrist;
        self.seg_fingers = self.fingers;
        let Some(s) = segs.get(self.seg) else {
            return;
        };
        match s.event {
            Some(Event::Attach(o)) => self.held = Some((o, self.wrist.inverse() * poses[o])),
            Some(Event::Detach) => {
                self.held = None;
                self.slide = None;
            }
            Some(Event::Slide {
                object,
                direction,
                max,
            }) => {
                self.slide = Some((
                    object,
                    poses[object],
                    self.wrist.translation.vector,
                    direction,
                    max,
                ))
            }
            None => {}
        }
    }
}

/// Makes the demonstration of `task` by `demonstrator` (`seed` picks the demo layout,
/// [`DEMO_TRIAL`] + seed, and the tremor's phases).
pub fn synthesize(
    task: &dyn Task,
    demonstrator: &Demonstrator,
    seed: u64,
) -> Result<HumanDemo, DemoError> {
    let robot = Arc::new(RobotModel::project_default());
    let layout = task
        .sample_layout(&robot, DEMO_TRIAL + seed)
        .map_err(|source| DemoError::Layout {
            task: task.id().into(),
            source,
        })?;
    let scene = task
        .build(robot, PhysicsConfig::default(), &layout)
        .map_err(|source| DemoError::World {
            task: task.id().into(),
            source,
        })?;
    let (objects, poses) = scene_objects(task, &scene, SURFACE_POINTS)?;
    let queries: Vec<ShapeQuery> = objects
        .iter()
        .map(|o| ShapeQuery::new(&o.shape).expect("checked in scene_objects"))
        .collect();
    let hand = |side: Side| {
        let model = HandModel::new(side, demonstrator.hand_scale);
        let rest = clear_rest_pose(demonstrator, side, &model, &queries, &poses);
        HandPlan {
            model,
            segments: vec![Segment::hold(PAUSE, PhaseKind::Idle)],
            wrist: rest,
            fingers: HandPose::open(),
            held: None,
            rest,
        }
    };
    let mut planner = Planner {
        task,
        demonstrator,
        scene: &scene,
        objects: &objects,
        queries: queries.clone(),
        poses: poses.clone(),
        hands: [hand(Side::Left), hand(Side::Right)],
    };
    for step in task.script(&layout) {
        planner.plan_step(&step)?;
        planner.sync();
    }
    planner.retreat();
    let hands = planner.hands;
    let total = hands[0].duration();

    // Play the segments at the frame rate.
    let mut players = hands.each_ref().map(|h| Player {
        wrist: h.rest,
        fingers: HandPose::open(),
        seg: 0,
        seg_start: 0.0,
        seg_wrist: h.rest,
        seg_fingers: HandPose::open(),
        held: None,
        slide: None,
    });
    for (p, h) in players.iter_mut().zip(&hands) {
        p.start_segment(&h.segments, &poses);
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(
        crate::layout::trial_seed(task.id(), DEMO_TRIAL + seed) ^ 0x7472_656d_6f72,
    );
    let phases_tremor: [[f64; 3]; 2] = std::array::from_fn(|_| {
        std::array::from_fn(|_| rng.random::<f64>() * std::f64::consts::TAU)
    });
    let body = demonstrator.body();
    let mut object_poses = poses.clone();
    let n = (total * DEMO_RATE).ceil() as usize + 1;
    let mut frames = Vec::with_capacity(n);
    let mut phases: Vec<DemoPhase> = vec![];
    let mut swivel = [demonstrator.elbow_swivel; 2];
    for i in 0..n {
        let t = i as f64 / DEMO_RATE;
        let mut wrists = [Isometry3::identity(); 2];
        for h in 0..2 {
            let (kind, object) = players[h].advance(&hands[h].segments, t, &object_poses);
            let tremor = tremor(demonstrator, &phases_tremor[h], t);
            let w = shifted(&players[h].wrist, tremor);
            wrists[h] = w;
            if let Some((o, x)) = players[h].held {
                object_poses[o] = w * x;
            }
            if let Some((o, start, w0, dir, max)) = players[h].slide {
                let along = (w.translation.vector - w0).dot(&dir).clamp(0.0, max);
                object_poses[o] = shifted(&start, dir * along);
            }
            match phases.iter_mut().rev().find(|p| p.hand == SIDES[h]) {
                Some(p) if p.kind == kind && p.object == object => p.end = t,
                _ => phases.push(DemoPhase {
                    hand: SIDES[h],
                    kind,
                    object,
                    start: t,
                    end: t,
                }),
            }
        }
        let hand_poses = [players[0].fingers, players[1].fingers];
        let hand_kp: [Vec<Point3<f64>>; 2] = std::array::from_fn(|h| {
            hands[h]
                .model
                .world_keypoints(&wrists[h], &hand_poses[h])
                .to_vec()
        });
        let contacts: [[bool; 5]; 2] = std::array::from_fn(|h| {
            let kp: [Point3<f64>; HAND_KEYPOINTS] =
                hand_kp[h].clone().try_into().expect("21 keypoints");
            std::array::from_fn(|d| {
                objects.iter().enumerate().any(|(o, obj)| {
                    obj.movable
                        && digit_gap(&hands[h].model, &kp, d, &queries[o], &object_poses[o])
                            <= TOUCH_TOLERANCE
                })
            })
        });
        let body_kp =
            body_keypoints(demonstrator, &body, &wrists, &mut swivel).ok_or_else(|| {
                let (side, at) = (0..2)
                    .map(|h| (SIDES[h], wrists[h].translation.vector))
                    .max_by(|a, b| a.1.x.total_cmp(&b.1.x))
                    .expect("two hands");
                DemoError::Unreachable {
                    task: task.id().into(),
                    demonstrator: demonstrator.id.clone(),
                    side,
                    at: at.into(),
                    t,
                }
            })?;
        frames.push(DemoFrame {
            t,
            body: body_kp,
            wrists,
            hands: hand_kp,
            hand_poses,
            objects: object_poses.clone(),
            contacts,
        });
    }
    Ok(HumanDemo {
        task: task.id().into(),
        demonstrator: demonstrator.clone(),
        seed,
        layout,
        rate: DEMO_RATE,
        objects,
        frames,
        phases,
    })
}

/// The wrist's tremor offset at `t` (three sinusoids at slightly different frequencies).
fn tremor(d: &Demonstrator, phase: &[f64; 3], t: f64) -> Vector3<f64> {
    let w = std::f64::consts::TAU * d.tremor_frequency * t;
    Vector3::new(
        (w + phase[0]).sin(),
        (1.13 * w + phase[1]).sin(),
        (0.89 * w + phase[2]).sin(),
    ) * d.tremor_amplitude
}

/// Body keypoints for the two wrists: the trunk leans just enough for both to be in reach,
/// each elbow swivels from the habit (and the previous frame) as little as keeps the wrist
/// bend human. `None` if a wrist is out of reach at the largest lean.
fn body_keypoints(
    d: &Demonstrator,
    body: &BodyDims,
    wrists: &[Isometry3<f64>; 2],
    swivel: &mut [f64; 2],
) -> Option<Vec<Point3<f64>>> {
    let pelvis = Point3::new(d.shoulder_x, 0.0, d.shoulder_height - d.trunk);
    let shoulder_at = |side: Side, lean: f64| {
        let y = match side {
            Side::Left => body.shoulder_half_width,
            Side::Right => -body.shoulder_half_width,
        };
        pelvis + Vector3::new(d.trunk * lean.sin(), y, d.trunk * lean.cos())
    };
    let reach = REACH_FRACTION * (body.upper_arm + body.forearm);
    let needs = |lean: f64| {
        (0..2).any(|h| {
            (wrists[h].translation.vector - shoulder_at(SIDES[h], lean).coords).norm() > reach
        })
    };
    let lean = if !needs(0.0) {
        0.0
    } else if needs(MAX_LEAN) {
        return None;
    } else {
        let (mut lo, mut hi) = (0.0, MAX_LEAN);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            if needs(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        hi
    };
    let mut kp = vec![Point3::origin(); BODY_KEYPOINTS.len()];
    kp[0] = pelvis;
    let left = shoulder_at(Side::Left, lean);
    let right = shoulder_at(Side::Right, lean);
    let neck = Point3::from((left.coords + right.coords) * 0.5);
    let trunk_dir = (neck - pelvis).normalize();
    kp[1] = neck;
    kp[2] = neck + trunk_dir * 0.25 * d.trunk;
    for h in 0..2 {
        let side = SIDES[h];
        let s = shoulder_at(side, lean);
        let w = Point3::from(wrists[h].translation.vector);
        let cost = |phi: f64| {
            let e = human::elbow_position(side, &s, &w, body, phi)?;
            let bend = human::wrist_bend(&e, &wrists[h]);
            let over = (bend - 0.8 * human::range::WRIST_BEND).max(0.0);
            Some(
                100.0 * over * over
                    + (phi - d.elbow_swivel).powi(2)
                    + 4.0 * (phi - swivel[h]).powi(2),
            )
        };
        let mut best = (f64::INFINITY, swivel[h]);
        for k in 0..=80 {
            let phi = -0.6 + 2.4 * k as f64 / 80.0;
            if let Some(c) = cost(phi)
                && c < best.0
            {
                best = (c, phi);
            }
        }
        swivel[h] = best.1;
        let e = human::elbow_position(side, &s, &w, body, best.1)?;
        let i = human::shoulder_index(side);
        kp[i] = s;
        kp[i + 1] = e;
        kp[i + 2] = w;
    }
    Some(kp)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_frame_is_right_handed_with_the_requested_axes() {
        let r = frame(-Vector3::z(), Vector3::new(1.0, 0.2, 0.0));
        assert!((r * Vector3::x() + Vector3::z()).norm() < 1e-12);
        assert!((r * Vector3::z()).x > 0.9);
        assert!((r.to_rotation_matrix().matrix().determinant() - 1.0).abs() < 1e-12);
    }
}
