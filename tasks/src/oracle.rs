//! The privileged oracle's motion primitives: a scripted grasp–carry–release controller that
//! reads the true object poses (it is a test fixture proving each task solvable and each
//! predicate right, never a method and never a table row). It produces joint targets with the
//! kinematic model's IK; the executor plays them with real contacts, so a grasp holds only if
//! friction holds it.
//!
//! Grasps ([`Grip`]): the side wrap measured in `scenes::scenario` (palm vertical against a
//! box, fingers curling round its far side; boxes up to ~45 mm thick) and the opposed-thumb
//! grasp ([`Grip::opposed`]) for round objects and the bottle (palm on the object, thumb
//! opposed, fingers just past contact, the object entering along the thumb's line). Motions:
//! free-space transfers at a safe height with curled fingers, straight approaches, carries
//! that keep the hand's orientation (with a little placing slack), pours by the wrist roll,
//! fist pushes, releases that rise out of containers. Straight segments fall back to joint-
//! space moves where the per-tick IK cannot follow the line, and free-space ones also where
//! it would spin a joint at more than twice its rated speed (a line past the wrist
//! singularity) or end next to a joint limit. Hand posture changes take at least the time the
//! fingers need at their rated speed (the executor would otherwise play them late).
//! [`run_script`] plays a task's steps closed-loop on the true poses.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use scenes::description::Side;
use scenes::robot::RobotModel;
use scenes::script::{PlanBuilder, ReachError};

/// Gap between the palm centre frame's origin and the surface the object rests against, along
/// the palm normal [m] (measured for the power grasp: the 29 mm box centre at 35 mm).
pub const PALM_SURFACE: f64 = 0.0205;
/// Where the grasped object's centre sits along the fingers (hand z) and across them (hand y)
/// in the hand-base frame [m] (power-grasp geometry: between the proximal and middle phalanges).
pub const GRIP_ALONG_FINGERS: f64 = 0.135;
pub const GRIP_ACROSS_FINGERS: f64 = -0.005;
/// Hand postures (thumb yaw, thumb pitch, index, middle, ring, pinky) [rad]: open with the
/// thumb a little bent (so it passes under the object), and the power wrap's target (fingers
/// at their limit: each stops on the object and squeezes with its motor's stiffness).
pub const PRESHAPE: [f64; 6] = [0.0, 0.3, 0.0, 0.0, 0.0, 0.0];
/// How far a side grip's hand rises straight up after letting go [m] (clears the 10 cm drawer
/// walls).
const RETREAT_RISE: f64 = 0.12;
/// Hand posture for free-space travel: fingers curled to 1.2 rad, thumb along the index.
pub const COMPACT: [f64; 6] = [0.0, 0.0, 1.2, 1.2, 1.2, 1.2];
/// A fist for pushing: fingers at their limit, thumb folded beside the index.
pub const FIST: [f64; 6] = [0.0, 0.3, 1.47, 1.47, 1.47, 1.47];
/// The fist's front along the hand's z from the hand base (MCP joints at 0.137 m plus the
/// finger's half thickness) [m], and how far below the base the pushed point is met [m].
const FIST_FRONT: f64 = 0.147;
const FIST_CONTACT_DROP: f64 = 0.015;
/// Fully open (release: the thumb lifts off too, so backing away does not drag the object).
pub const OPEN: [f64; 6] = [0.0; 6];
pub const WRAP: [f64; 6] = [0.0, 0.6, 1.47, 1.47, 1.47, 1.47];
/// How far below the nominal place pose the hand goes [m]: the object sags and tilts a little
/// in the grip, so the hand presses it onto its support until it stands square.
const PLACE_PRESS: f64 = 0.01;
/// Height above the grasp and place poses that layouts check for reach [m] (the carries lift
/// 5–17 cm).
const CHECK_LIFT: f64 = 0.12;
/// Largest IK position error the oracle accepts on a path [m].
const REACH_TOLERANCE: f64 = 8e-3;
/// Free-space moves choose IK solutions at least this far from every joint limit when they
/// can [rad] (the Cartesian segments that follow then have room).
const JOINT_MARGIN: f64 = 0.3;
/// Peak joint speed of the oracle's joint-space moves [rad/s] (a third of the RM65's joint
/// speeds; calm motions keep the fingers from whipping).
const JOINT_SPEED: f64 = 1.0;
/// A straight free-space segment ([`Oracle::move_hand_base_free`]) is refused, and the move
/// made in joint space, where its per-tick IK commands an arm joint faster than this multiple
/// of the joint's rated (URDF) speed: the line then passes near a singularity (the wrist's,
/// joint 5 through 0, where joints 4 and 6 spin in opposite senses; bimanual trials 0 and 6
/// commanded 30–65 rad/s there, and the health monitor stopped them at 17 rad/s). Approaches,
/// lifts and places keep their lines: with the check on those too, a place fell back to a
/// joint-space move into another IK branch that swung both fruit up and out (bimanual trials
/// 5 and 8). Twice the rating, not once: ordinary lines reach 1.4× (tracked well), and
/// refusing those sent a drawer_close reach through a large joint-space reconfiguration
/// (trial 15: a finger speed spike).
const STRAIGHT_SPEED_FACTOR: f64 = 2.0;

/// The fastest arm joint of `sides` over the plan's ticks from `from` on, as a multiple of its
/// rated speed, with its configuration index.
fn peak_speed_ratio(
    robot: &RobotModel,
    plan: &PlanBuilder,
    from: usize,
    sides: &[Side],
) -> (f64, usize) {
    let t = plan.targets();
    let dt = plan.control_dt();
    let mut peak = (0.0, 0);
    for k in from.max(1)..t.len() {
        for s in sides {
            for &d in &robot.side(*s).arm_dofs {
                let r = (t[k][d] - t[k - 1][d]).abs() / dt / robot.kinematics.dof_joint(d).velocity;
                if r > peak.0 {
                    peak = (r, d);
                }
            }
        }
    }
    peak
}

/// Free-space transfers rise to at least this hand-base height [m] (the wrist then clears the
/// 105 mm cartons) and move at this peak speed [m/s].
const TRAVEL_HEIGHT: f64 = 0.20;
const TRAVEL_SPEED: f64 = 0.3;
/// Free-space moves end this far above the pre-grasp [m] (clear of the tallest objects).
const APPROACH_HEIGHT: f64 = 0.12;
/// Pre-grasp stand-off along the palm normal [m], and how high above the grasp it starts.
const STANDOFF: f64 = 0.08;
const STANDOFF_RISE: f64 = 0.03;

fn frame(x: Vector3<f64>, y: Vector3<f64>, z: Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(
        &[x, y, z],
    )))
}

/// How the hand meets the object.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    /// Palm vertical against the object's side, fingers horizontal, index up.
    Side,
    /// Palm facing down onto the object, fingers forward and tipped down by `pitch` [rad],
    /// thumb opposing the fingers across the object.
    Top { pitch: f64 },
}

/// How to grasp an object.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grip {
    pub style: Style,
    /// The grasp centre in the right hand's hand-base frame [m] (mirrored in y for the left).
    pub centre_in_hand: Vector3<f64>,
    /// Height of the grasp centre above the object's frame origin (its bottom) [m].
    pub height: f64,
    /// For boxes: the object-frame horizontal axis the palm normal (side) or the finger
    /// direction (top) must lie along, either sign; `None` for round objects (any heading).
    pub palm_axis: Option<Vector3<f64>>,
    /// Hand posture while approaching, and once closed.
    pub preshape: [f64; 6],
    pub closed: [f64; 6],
    /// With `palm_axis`: only its positive sign (the palm normal points along +axis).
    pub signed: bool,
    /// How far the heading may turn from `palm_axis` [rad], in 15° steps, nearest first
    /// (0 for boxes; elongated round objects take ±45°).
    pub axis_tolerance: f64,
    /// Where the final straight approach starts, as the object's offset from its grasp place
    /// in the right hand's hand-base frame (y mirrored for the left) [m]; `None`: the style's
    /// default (side: back along the palm normal; top: from above). The release backs out the
    /// same way.
    pub approach_from: Option<Vector3<f64>>,
    /// With `palm_axis`: headings more than this [rad] from the arm's natural reach direction
    /// (see [`headings`]) are tried only after all nearer ones, whatever their turn from the
    /// axis; `None`: nearest the axis first.
    pub reach_window: Option<f64>,
    /// How far a carry may turn the object about the vertical [rad], in 15° steps, where the
    /// grasp's carries are out of reach without a turn (0: the hand keeps its orientation).
    pub carry_turn: f64,
    /// Carries set the object down upright: the hand turns about the object's origin by the
    /// tilt the object was read back with (its z axis off the vertical), so a bottle that
    /// tilted in the hand during the pour stands on its floor instead of its rim (measured on
    /// pour_water trial 0: 0.15 rad in the hand after the pour; set down that way it stood on
    /// its rim and rocked against the opening fingers, which then still touched it).
    pub upright: bool,
    /// Closing time [s].
    pub close_time: f64,
    /// Posture the hand opens to on release.
    pub release: [f64; 6],
}

impl Grip {
    /// The side wrap of an object `across` thick (palm to finger pads) at `height`.
    pub fn side(across: f64, height: f64, palm_axis: Option<Vector3<f64>>) -> Self {
        Self {
            style: Style::Side,
            centre_in_hand: Vector3::new(
                PALM_SURFACE + 0.5 * across,
                GRIP_ACROSS_FINGERS,
                GRIP_ALONG_FINGERS,
            ),
            height,
            palm_axis,
            preshape: PRESHAPE,
            closed: WRAP,
            signed: false,
            axis_tolerance: 0.0,
            approach_from: None,
            reach_window: None,
            carry_turn: 0.0,
            upright: false,
            close_time: 0.8,
            release: OPEN,
        }
    }

    /// The opposed-thumb grasp of a round object `diameter` wide, centre `height` above its
    /// bottom: palm on the object, thumb (opposed, nearly straight) against the near side with
    /// its middle segment, finger pads on the far side at the equator, fingers closing just
    /// past contact. `style` Top tips the fingers down by the pitch (fruit, toy); Side wraps a
    /// vertical cylinder (bottle). Found with `examples/grasp_probe.rs` (10/10 apple lifts
    /// over ten shifted and turned starts): the object slides in along the thumb's line
    /// ([`OPPOSED_APPROACH`]), since a thumb crossing its path shoves it away.
    pub fn opposed(
        style: Style,
        diameter: f64,
        height: f64,
        palm_axis: Option<Vector3<f64>>,
    ) -> Self {
        let r = 0.5 * diameter;
        // Centre on the thumb's line (hand frame x = 0.0033 + 0.829 s, z = 0.1011 + 0.559 s
        // for a contact s along the thumb at yaw 1.308, pitch ≈ 0), with the palm touching.
        let x = PALM_SURFACE + r + OPPOSED_CLEARANCE;
        let s = (x - 0.0033) / 0.829;
        Self {
            style,
            centre_in_hand: Vector3::new(x, OPPOSED_ACROSS, OPPOSED_ALONG + 0.559 * s),
            height,
            palm_axis,
            preshape: [1.308, 0.05, 0.0, 0.0, 0.0, 0.0],
            closed: [1.308, 0.3, 0.6, 0.6, 0.6, 0.6],
            signed: false,
            axis_tolerance: if palm_axis.is_some() {
                45f64.to_radians()
            } else {
                0.0
            },
            approach_from: Some(OPPOSED_APPROACH),
            reach_window: None,
            carry_turn: 0.0,
            upright: false,
            close_time: 0.8,
            release: [1.308, 0.05, 0.0, 0.0, 0.0, 0.0],
        }
    }
}

/// Opposed grasp: the object's centre 12 mm towards the index side of the palm centre line,
/// 3.5 mm clear of the palm (measured best for the apple: centre (0.062, 0.012, 0.145)).
const OPPOSED_ACROSS: f64 = 0.012;
const OPPOSED_CLEARANCE: f64 = 0.0035;
/// Opposed grasp: along the fingers, the centre sits 4 mm beyond the thumb-line fit (0.1011 +
/// 0.559 s), which puts the apple's at the measured 0.145.
const OPPOSED_ALONG: f64 = 0.105;
/// Opposed grasp approach: the hand starts 5 cm back along the palm normal and 3.4 cm back
/// along the fingers, so the object enters along the thumb.
pub const OPPOSED_APPROACH: Vector3<f64> = Vector3::new(0.05, 0.0, 0.034);

/// World orientation of the hand base for `style` with the fingers heading `psi` [rad] about
/// the vertical. Side: the palm normal is the heading turned +90° (right hand) or −90° (left),
/// index up on both. Top: palm down, fingers along the heading tipped down by the pitch.
pub fn hand_orientation(side: Side, style: Style, psi: f64) -> UnitQuaternion<f64> {
    let h = Vector3::new(psi.cos(), psi.sin(), 0.0);
    match style {
        Style::Side => {
            let x = match side {
                Side::Right => Vector3::new(-psi.sin(), psi.cos(), 0.0),
                Side::Left => Vector3::new(psi.sin(), -psi.cos(), 0.0),
            };
            frame(x, h.cross(&x), h)
        }
        Style::Top { pitch } => {
            let z = h * pitch.cos() - Vector3::z() * pitch.sin();
            let x = -(Vector3::z() * pitch.cos() + h * pitch.sin());
            frame(x, z.cross(&x), z)
        }
    }
}

/// The hand-base pose that grasps an object at `object` with `grip` at heading `psi`.
pub fn grasp_pose(side: Side, object: &Isometry3<f64>, grip: &Grip, psi: f64) -> Isometry3<f64> {
    let rot = hand_orientation(side, grip.style, psi);
    let centre = object.translation.vector + Vector3::z() * grip.height;
    let c = grip.centre_in_hand;
    let c = match side {
        Side::Right => c,
        Side::Left => Vector3::new(c.x, -c.y, c.z),
    };
    Isometry3::from_parts(Translation3::from(centre - rot * c), rot)
}

/// Candidate headings for a grip on an object, best first: the palm normal along `palm_axis`
/// (both signs) or every 30°, ordered by how close the fingers point to the arm's natural
/// reach direction (forward, turned 30° towards the arm's own side).
pub fn headings(side: Side, object: &Isometry3<f64>, grip: &Grip) -> Vec<f64> {
    let natural = match side {
        Side::Right => -30f64.to_radians(),
        Side::Left => 30f64.to_radians(),
    };
    let mut cands: Vec<f64> = match grip.palm_axis {
        Some(a) => {
            let n = object.rotation * a;
            let palm = n.y.atan2(n.x);
            // Side, right hand: palm normal = heading + 90°, so heading = palm − 90° (left:
            // + 90°); top: the fingers run along the axis.
            let off = match (grip.style, side) {
                (Style::Top { .. }, _) => 0.0,
                (Style::Side, Side::Right) => -std::f64::consts::FRAC_PI_2,
                (Style::Side, Side::Left) => std::f64::consts::FRAC_PI_2,
            };
            let base: Vec<f64> = if grip.signed {
                vec![palm + off]
            } else {
                vec![palm + off, palm + off + std::f64::consts::PI]
            };
            let step = 15f64.to_radians();
            let n = (grip.axis_tolerance / step + 1e-9).floor() as i32;
            // Nearest the axis first; ties by the natural reach (the stable sort below keeps
            // the axis order because it sorts by |k| first).
            let mut v: Vec<(i32, f64)> = vec![];
            for k in -n..=n {
                for b in &base {
                    v.push((k.abs(), b + k as f64 * step));
                }
            }
            let wrap = |a: f64| {
                (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI)
                    - std::f64::consts::PI
            };
            let outside = |c: f64| {
                grip.reach_window
                    .is_some_and(|w| wrap(c - natural).abs() > w)
            };
            v.sort_by(|a, b| {
                outside(a.1).cmp(&outside(b.1)).then(a.0.cmp(&b.0)).then(
                    wrap(a.1 - natural)
                        .abs()
                        .total_cmp(&wrap(b.1 - natural).abs()),
                )
            });
            return v.into_iter().map(|(_, c)| wrap(c)).collect();
        }
        None => (0..12)
            .map(|k| natural + k as f64 * 30f64.to_radians())
            .collect(),
    };
    let wrap = |a: f64| {
        (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI
    };
    for c in &mut cands {
        *c = wrap(*c);
    }
    cands.sort_by(|a, b| wrap(a - natural).abs().total_cmp(&wrap(b - natural).abs()));
    cands
}

/// Whether the palm-centre pose of `hand_base` pose `pose` is reachable by `side`'s arm.
pub fn hand_reachable(robot: &RobotModel, side: Side, pose: &Isometry3<f64>) -> bool {
    let palm = *pose * base_t_palm(robot, side);
    crate::layout::palm_reachable(robot, side, &palm)
}

/// The palm-centre frame in the hand-base frame.
pub fn base_t_palm(robot: &RobotModel, side: Side) -> Isometry3<f64> {
    let fk = robot.kinematics.fk(&robot.home_configuration());
    let c = robot.side(side);
    fk[c.hand_base].inverse() * fk[c.palm_center]
}

/// Pre-grasp hand pose for `style`: side grasps back off along the palm normal by `standoff`
/// and rise by `rise`; top grasps come straight down from `standoff + rise` above.
pub fn approach(style: Style, pose: &Isometry3<f64>, standoff: f64, rise: f64) -> Isometry3<f64> {
    match style {
        Style::Side => pregrasp(pose, standoff, rise),
        Style::Top { .. } => Isometry3::from_parts(
            Translation3::from(pose.translation.vector + Vector3::z() * (standoff + rise)),
            pose.rotation,
        ),
    }
}

/// The pre-grasp hand pose of a grip: its `approach_from` offset (mirrored for the left hand),
/// or the style's default.
pub fn pregrasp_for(side: Side, grip: &Grip, g: &Isometry3<f64>) -> Isometry3<f64> {
    match grip.approach_from {
        None => approach(grip.style, g, STANDOFF, STANDOFF_RISE),
        Some(a) => {
            let a = mirror(side, a);
            Isometry3::from_parts(
                Translation3::from(g.translation.vector - g.rotation * a),
                g.rotation,
            )
        }
    }
}

/// Where free-space moves end before the straight descent to the pre-grasp: well above it for
/// side grips (so the hand comes down beside the object), a little above it for grips with an
/// approach offset (their pre-grasp is already above and behind the object).
pub fn above_pregrasp(grip: &Grip, pre: &Isometry3<f64>) -> Isometry3<f64> {
    let dz = if grip.approach_from.is_some() {
        0.04
    } else {
        APPROACH_HEIGHT
    };
    Isometry3::from_parts(
        Translation3::from(pre.translation.vector + Vector3::z() * dz),
        pre.rotation,
    )
}

fn mirror(side: Side, a: Vector3<f64>) -> Vector3<f64> {
    match side {
        Side::Right => a,
        Side::Left => Vector3::new(a.x, -a.y, a.z),
    }
}

/// Hand pose backed off along the palm normal by `standoff` and raised by `rise`.
pub fn pregrasp(pose: &Isometry3<f64>, standoff: f64, rise: f64) -> Isometry3<f64> {
    let n = pose.rotation * Vector3::x();
    Isometry3::from_parts(
        Translation3::from(pose.translation.vector - n * standoff + Vector3::z() * rise),
        pose.rotation,
    )
}

/// Where a push starts (its hand this far [m] back from the contact), touches (this far back)
/// and ends (the push distance past the contact), from the hand-base pose for a touch point.
const PUSH_START_BACK: f64 = 0.08;
const PUSH_TOUCH_BACK: f64 = 0.01;

fn push_path(
    base_at: impl Fn(Vector3<f64>) -> Isometry3<f64>,
    contact: &Vector3<f64>,
    d: &Vector3<f64>,
    distance: f64,
) -> [Isometry3<f64>; 3] {
    [
        base_at(*contact - d * PUSH_START_BACK),
        base_at(*contact - d * PUSH_TOUCH_BACK),
        base_at(*contact + d * distance),
    ]
}

/// Hand-base poses of a fist push (see [`Oracle::push`]): before, at and after the push.
pub fn push_poses(
    side: Side,
    contact: &Vector3<f64>,
    direction: &Vector3<f64>,
    distance: f64,
) -> [Isometry3<f64>; 3] {
    let d = Vector3::new(direction.x, direction.y, 0.0).normalize();
    let rot = hand_orientation(side, Style::Top { pitch: 0.0 }, d.y.atan2(d.x));
    let base_at = |touch: Vector3<f64>| {
        Isometry3::from_parts(
            Translation3::from(touch - d * FIST_FRONT + Vector3::z() * FIST_CONTACT_DROP),
            rot,
        )
    };
    push_path(base_at, contact, &d, distance)
}

/// Half the robot palm's thickness [m]: the palm centre lies this far behind the palm face
/// (the palm collision box of `scenes::description`, 39 mm thick).
pub const PALM_HALF_THICKNESS: f64 = scenes::description::PALM_BOX[0] * 0.5;

/// Hand-base poses of a flat-palm push (the push the human demonstrations show): the palm
/// face on `contact`, its normal along the horizontal push direction, the fingers level and
/// pointing to the hand's `finger_sign` side of it (+1: to the left of the push direction);
/// before, at and after the push, as [`push_poses`].
pub fn palm_push_poses(
    robot: &RobotModel,
    side: Side,
    contact: &Vector3<f64>,
    direction: &Vector3<f64>,
    distance: f64,
    finger_sign: f64,
) -> [Isometry3<f64>; 3] {
    let d = Vector3::new(direction.x, direction.y, 0.0).normalize();
    let z = Vector3::z().cross(&d) * finger_sign;
    let rot = frame(d, z.cross(&d), z);
    let palm_t_base = base_t_palm(robot, side).inverse();
    let base_at = |touch: Vector3<f64>| {
        Isometry3::from_parts(Translation3::from(touch - d * PALM_HALF_THICKNESS), rot)
            * palm_t_base
    };
    push_path(base_at, contact, &d, distance)
}

/// Whether a flat-palm push ([`palm_push_poses`], the fingers to either side) can be made
/// through the whole `distance`, as [`chain_reachable`] judges.
pub fn palm_push_reachable(
    robot: &RobotModel,
    side: Side,
    contact: &Vector3<f64>,
    direction: &Vector3<f64>,
    distance: f64,
) -> bool {
    [1.0, -1.0].iter().any(|&s| {
        chain_reachable(
            robot,
            side,
            &palm_push_poses(robot, side, contact, direction, distance, s),
        )
    })
}

/// Whether the arm can go through `poses` (hand-base poses) the way the oracle plans: the
/// first by a free-space IK solve with room to the limits, each next one by a local solve from
/// the previous solution (as the straight segments do), so an arm that would have to switch IK
/// branch in the middle of a carry is caught.
pub fn chain_reachable(robot: &RobotModel, side: Side, poses: &[Isometry3<f64>]) -> bool {
    use scenes::ik::{IkOptions, IkTarget, solve, solve_multistart_with_margin};
    let c = robot.side(side);
    let b2p = base_t_palm(robot, side);
    let opts = IkOptions {
        max_iterations: 300,
        position_tolerance: 2e-3,
        rotation_tolerance: 0.04,
        ..IkOptions::default()
    };
    let target = |p: &Isometry3<f64>| IkTarget {
        link: c.palm_center,
        link_t_frame: Isometry3::identity(),
        world_t_frame: *p * b2p,
        rotation_weight: 0.2,
    };
    let mut q = robot.home_configuration();
    for (k, p) in poses.iter().enumerate() {
        let sol = if k == 0 {
            match solve_multistart_with_margin(
                &robot.kinematics,
                &c.arm_dofs,
                &q,
                &target(p),
                &opts,
                20,
                JOINT_MARGIN,
            ) {
                Ok(s) => s,
                Err(_) => return false,
            }
        } else {
            let s = solve(&robot.kinematics, &c.arm_dofs, &q, &q, &target(p), &opts);
            if !s.converged {
                return false;
            }
            s
        };
        q = sol.q;
    }
    true
}

/// Where a script takes a grasped object next.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Later {
    /// Carried (upright, the hand keeping its orientation) to this object pose.
    At(Isometry3<f64>),
    /// Poured: see [`crate::step::Step::Pour`].
    Pour {
        mouth: Vector3<f64>,
        over: nalgebra::Point3<f64>,
        angle: f64,
    },
}

/// The first heading from which the grasp and every later pose of the object (the hand
/// following it rigidly) can be reached the way the oracle moves: above the pre-grasp, down to
/// it, in to the grasp, up, then each carry target (from above) or pour (upright, then rolled)
/// in turn. Carries keep the hand's orientation (the layouts' reach check).
pub fn feasible_heading(
    robot: &RobotModel,
    side: Side,
    object: &Isometry3<f64>,
    grip: &Grip,
    later: &[Later],
) -> Option<f64> {
    headings(side, object, grip)
        .into_iter()
        .find(|&psi| grasp_chain_reachable(robot, side, object, grip, later, psi, 0.0))
}

/// The oracle's candidate headings and carry turns (see [`Held::turn`]), best first: the
/// headings inside the grip's reach window ([`Grip::reach_window`]) with no turn, then with
/// ever larger turns up to [`Grip::carry_turn`], then every heading with no turn.
pub fn grasp_candidates(side: Side, object: &Isometry3<f64>, grip: &Grip) -> Vec<(f64, f64)> {
    let hs = headings(side, object, grip);
    let natural = natural_heading(side);
    let inside = |psi: f64| {
        grip.reach_window
            .is_none_or(|w| wrap_angle(psi - natural).abs() <= w)
    };
    let step = 15f64.to_radians();
    let n = (grip.carry_turn / step + 1e-9).floor() as i32;
    let mut turns = vec![0.0];
    for k in 1..=n {
        turns.extend([k as f64 * step, -(k as f64) * step]);
    }
    let mut v = vec![];
    for &turn in &turns {
        v.extend(hs.iter().filter(|&&p| inside(p)).map(|&p| (p, turn)));
    }
    v.extend(hs.iter().filter(|&&p| !inside(p)).map(|&p| (p, 0.0)));
    v
}

/// The first of [`grasp_candidates`] whose grasp and later steps pass the reach check of
/// [`feasible_heading`] (carries turned by the candidate's turn).
pub fn feasible_grasp(
    robot: &RobotModel,
    side: Side,
    object: &Isometry3<f64>,
    grip: &Grip,
    later: &[Later],
) -> Option<(f64, f64)> {
    grasp_candidates(side, object, grip)
        .into_iter()
        .find(|&(psi, turn)| grasp_chain_reachable(robot, side, object, grip, later, psi, turn))
}

/// The arm's natural reach direction: forward, turned 30° towards the arm's own side [rad].
fn natural_heading(side: Side) -> f64 {
    match side {
        Side::Right => -30f64.to_radians(),
        Side::Left => 30f64.to_radians(),
    }
}

fn wrap_angle(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI
}

/// A carry's hand pose: the hand at grasp `hand` (object then at `object`) moved with the object
/// to `to`'s position and turned by `turn` about the vertical through the object's frame; with
/// `upright`, first turned about the object's origin so the object's z axis is vertical (see
/// [`Grip::upright`]).
pub fn carried_hand(
    hand: &Isometry3<f64>,
    object: &Isometry3<f64>,
    to: &Isometry3<f64>,
    turn: f64,
    upright: bool,
) -> Isometry3<f64> {
    let mut r = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), turn);
    if upright
        && let Some(fix) =
            UnitQuaternion::rotation_between(&(object.rotation * Vector3::z()), &Vector3::z())
    {
        r *= fix;
    }
    Isometry3::from_parts(
        Translation3::from(
            to.translation.vector + r * (hand.translation.vector - object.translation.vector),
        ),
        r * hand.rotation,
    )
}

/// Whether the grasp at heading `psi` and the later steps (carries turned by `turn`) pass
/// [`chain_reachable`].
fn grasp_chain_reachable(
    robot: &RobotModel,
    side: Side,
    object: &Isometry3<f64>,
    grip: &Grip,
    later: &[Later],
    psi: f64,
    turn: f64,
) -> bool {
    let g = grasp_pose(side, object, grip, psi);
    let pre = pregrasp_for(side, grip, &g);
    let mut chain = vec![above_pregrasp(grip, &pre), pre];
    chain.extend(continuation(&g, object, later, turn));
    chain_reachable(robot, side, &chain)
}

/// The hand poses after a grasp at hand pose `g` (the object at `object`) that the reach checks
/// follow: the grasp, lifted, then each carry target (from above, turned by `turn`) or pour.
fn continuation(
    g: &Isometry3<f64>,
    object: &Isometry3<f64>,
    later: &[Later],
    turn: f64,
) -> Vec<Isometry3<f64>> {
    let up = |p: &Isometry3<f64>, dz: f64| {
        Isometry3::from_parts(
            Translation3::from(p.translation.vector + Vector3::z() * dz),
            p.rotation,
        )
    };
    let g = *g;
    let mut chain = vec![g, up(&g, CHECK_LIFT)];
    for l in later {
        match l {
            Later::At(to) => {
                let moved = carried_hand(&g, object, to, turn, false);
                chain.push(up(&moved, CHECK_LIFT));
                chain.push(moved);
            }
            Later::Pour { mouth, over, angle } => {
                let (upright, rolled) = pour_hand_poses(&g, object, mouth, over, *angle);
                chain.push(upright);
                chain.push(rolled);
            }
        }
    }
    chain
}

/// The hand-base poses of a pour with the hand at `hand` holding the object at `object`:
/// upright, placed so that rolling the hand about its own z axis (the wrist roll, the RM65's
/// joint 6) by `angle` puts the object's `mouth` at `over`; and rolled. The roll's sign tips
/// the mouth away from the palm (the side the object is held on).
pub fn pour_hand_poses(
    hand: &Isometry3<f64>,
    object: &Isometry3<f64>,
    mouth: &Vector3<f64>,
    over: &nalgebra::Point3<f64>,
    angle: f64,
) -> (Isometry3<f64>, Isometry3<f64>) {
    let m = (hand.inverse() * (object * nalgebra::Point3::from(*mouth))).coords;
    let roll = |a: f64| UnitQuaternion::from_axis_angle(&Vector3::z_axis(), a);
    // The mouth should end further out along the palm normal (hand x) than it starts.
    let sign = if (roll(angle) * m).x >= (roll(-angle) * m).x {
        1.0
    } else {
        -1.0
    };
    let r = roll(sign * angle);
    let rolled_rot = hand.rotation * r;
    let p = over.coords - rolled_rot * m;
    (
        Isometry3::from_parts(Translation3::from(p), hand.rotation),
        Isometry3::from_parts(Translation3::from(p), rolled_rot),
    )
}

/// An object held by a hand: where the hand base is relative to the object's frame at grasp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Held {
    pub side: Side,
    /// Object pose when grasped.
    pub object: Isometry3<f64>,
    /// Hand-base pose when grasped.
    pub hand: Isometry3<f64>,
    /// The posture the hand opens to on release.
    pub open: [f64; 6],
    /// Carries turn the object (and the hand) by this about the vertical [rad] (see
    /// [`feasible_grasp`]).
    pub turn: f64,
    /// The grip's approach offset (hand frame, mirrored for the side): the release backs out
    /// along it; `None`: up off the support, then back along the palm normal.
    pub back_out: Option<Vector3<f64>>,
    /// The grip's [`Grip::upright`].
    pub upright: bool,
}

impl Held {
    /// Hand-base pose that puts the held object's frame at `object_to` (the object's pose
    /// relative to the hand is assumed unchanged: the oracle does not re-observe).
    pub fn hand_for(&self, object_to: &Isometry3<f64>) -> Isometry3<f64> {
        *object_to * self.object.inverse() * self.hand
    }
}

/// Why the oracle could not plan.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum OracleError {
    #[error(
        "oracle: no reachable heading to grasp '{object}' with the {side:?} hand (object at {at:.3?}, tilt {tilt:.2} rad)"
    )]
    NoHeading {
        object: String,
        side: Side,
        at: [f64; 3],
        tilt: f64,
    },
    #[error(transparent)]
    Reach(#[from] ReachError),
    #[error(transparent)]
    Plan(#[from] scenes::executor::PlanError),
}

/// The plan under construction, with the oracle's primitives.
pub struct Oracle<'a> {
    pub robot: &'a RobotModel,
    pub plan: PlanBuilder<'a>,
}

impl<'a> Oracle<'a> {
    pub fn new(robot: &'a RobotModel, control_dt: f64, q0: &[f64]) -> Self {
        let mut plan = PlanBuilder::new(robot, control_dt, q0);
        plan.reach_tolerance = REACH_TOLERANCE;
        plan.prefer_margin = Some(JOINT_MARGIN);
        plan.max_joint_speed = JOINT_SPEED;
        Self { robot, plan }
    }

    /// Refuses a straight free-space line that ends with an arm joint nearer than
    /// [`JOINT_MARGIN`] to its limit where the joint-space move would end with that room (the
    /// Cartesian segments that follow need it: bimanual trial 12's reach to the apple ended
    /// with the left arm's joint 1 0.26 rad from its limit, the carry could not follow its
    /// line from there, and its joint-space fallback swung the apple 1 m up and out of the
    /// hand).
    fn check_room(
        &self,
        straight: &PlanBuilder,
        side: Side,
        goal: Isometry3<f64>,
        duration: f64,
    ) -> Result<(), String> {
        let room = |q: &[f64]| {
            let (lo, hi) = self.robot.kinematics.dof_limits();
            self.robot
                .side(side)
                .arm_dofs
                .iter()
                .map(|&d| (q[d] - lo[d]).min(hi[d] - q[d]))
                .fold(f64::INFINITY, f64::min)
        };
        let r = room(straight.configuration());
        if r >= JOINT_MARGIN {
            return Ok(());
        }
        let mut joint = self.plan.clone();
        let ok = joint
            .move_palm_joint_space(side, goal, duration, "check")
            .is_ok();
        let rj = room(joint.configuration());
        if ok && rj >= JOINT_MARGIN {
            Err(format!(
                "the line ends {r:.2} rad from a joint limit, a joint-space move {rj:.2} rad"
            ))
        } else {
            Ok(())
        }
    }

    /// Refuses a planned straight segment (ticks from `from` on) that drives an arm joint
    /// faster than [`STRAIGHT_SPEED_FACTOR`] × its rated speed.
    fn check_speed(&self, plan: &PlanBuilder, from: usize, sides: &[Side]) -> Result<(), String> {
        let (r, d) = peak_speed_ratio(self.robot, plan, from, sides);
        if r > STRAIGHT_SPEED_FACTOR {
            Err(format!(
                "joint '{}' would move at {r:.1} × its rated speed",
                self.robot.kinematics.dof_joint(d).name
            ))
        } else {
            Ok(())
        }
    }

    /// Blends the hand of `side` to `posture` in `duration` or, where that would drive an
    /// actuator faster than its rated speed (the RH56's 2 rad/s), in the time the
    /// minimum-jerk profile (peak speed 1.875 × distance / duration) needs at that speed. The
    /// executor moves actuators at most at their ratings, so a faster hand move lags its plan
    /// (curling to COMPACT in 0.5 s asked for 2.25×, the lemon's 1.31 rad thumb yaw 2.45×).
    pub fn move_hand(&mut self, side: Side, posture: &[f64; 6], duration: f64) {
        let q = self.plan.configuration();
        let kin = &self.robot.kinematics;
        let needed = self
            .robot
            .side(side)
            .hand_dofs
            .iter()
            .zip(posture)
            .map(|(&d, p)| 1.875 * (p - q[d]).abs() / kin.dof_joint(d).velocity)
            .fold(duration, f64::max);
        self.plan.move_hand(side, posture, needed);
    }

    fn palm_goal(&self, side: Side, hand: &Isometry3<f64>) -> Isometry3<f64> {
        *hand * base_t_palm(self.robot, side)
    }

    /// Moves the hand base of `side` to `hand` along a straight minimum-jerk path.
    pub fn move_hand_base(
        &mut self,
        side: Side,
        hand: &Isometry3<f64>,
        duration: f64,
        segment: &str,
    ) -> Result<(), ReachError> {
        let g = self.palm_goal(side, hand);
        let mut straight = self.plan.clone();
        let res = straight
            .move_palm(side, g, duration, segment)
            .map(|_| ())
            .map_err(|e| e.to_string());
        match res {
            Ok(()) => self.plan = straight,
            Err(_) => {
                // Near a limit the per-tick IK can lag the line; a joint-space move to the goal
                // (nearly straight over these short segments) is the fallback.
                self.plan
                    .move_palm_joint_space(side, g, duration, segment)?;
            }
        }
        Ok(())
    }

    /// Moves the hand base of `side` through free space to `goal`: straight up to the travel
    /// height, across (turning to the goal's orientation) and down, so neither the hand nor
    /// the wrist sweeps low over the table (joint-space paths between distant poses do).
    pub fn transfer(&mut self, side: Side, goal: &Isometry3<f64>) -> Result<(), ReachError> {
        let here = self.plan.link_pose(self.robot.side(side).hand_base);
        let z = here
            .translation
            .z
            .max(goal.translation.z)
            .max(TRAVEL_HEIGHT);
        let at = |p: &Isometry3<f64>, r: UnitQuaternion<f64>| {
            Isometry3::from_parts(Translation3::new(p.translation.x, p.translation.y, z), r)
        };
        let up = at(&here, here.rotation);
        let across = at(goal, goal.rotation);
        let d_up = z - here.translation.z;
        let d_across = (across.translation.vector - up.translation.vector).norm();
        let turn = here.rotation.angle_to(&goal.rotation);
        let d_down = z - goal.translation.z;
        if d_up > 1e-3 {
            self.move_hand_base(
                side,
                &up,
                (1.875 * d_up / TRAVEL_SPEED).max(0.4),
                "transfer",
            )?;
        }
        let t_across = (1.875 * d_across / TRAVEL_SPEED).max(0.6);
        let mut high = Oracle {
            robot: self.robot,
            plan: self.plan.clone(),
        };
        // Turn to the goal's orientation where the hand is (raised), then move across: turning
        // while crossing swept the 20 cm fingers-to-wrist length through tall objects.
        let turned = at(&here, goal.rotation);
        let via_height = high
            .move_hand_base_free(
                side,
                &turned,
                (1.875 * turn / JOINT_SPEED).max(0.6),
                "transfer",
            )
            .and_then(|_| high.move_hand_base_free(side, &across, t_across, "transfer"))
            .and_then(|_| {
                if d_down > 1e-3 {
                    high.move_hand_base(
                        side,
                        goal,
                        (1.875 * d_down / TRAVEL_SPEED).max(0.4),
                        "transfer",
                    )
                } else {
                    Ok(())
                }
            });
        match via_height {
            Ok(()) => self.plan = high.plan,
            // The goal's orientation may be out of reach at the travel height: go there
            // directly from above the start instead.
            Err(_) => self.move_hand_base_free(side, goal, t_across, "transfer")?,
        }
        Ok(())
    }

    /// Moves the hand base of `side` to `hand` in free space: straight if the arm can follow
    /// the line within its rated joint speeds ([`STRAIGHT_SPEED_FACTOR`]), else by a
    /// joint-space motion.
    pub fn move_hand_base_free(
        &mut self,
        side: Side,
        hand: &Isometry3<f64>,
        duration: f64,
        segment: &str,
    ) -> Result<(), ReachError> {
        let g = self.palm_goal(side, hand);
        // A straight line if the arm can follow it, else a joint-space move.
        let mut straight = self.plan.clone();
        let from = straight.targets().len();
        let res = straight
            .move_palm(side, g, duration, segment)
            .map(|_| ())
            .map_err(|e| e.to_string())
            .and_then(|()| self.check_speed(&straight, from, &[side]))
            .and_then(|()| self.check_room(&straight, side, g, duration));
        match res {
            Ok(()) => self.plan = straight,
            Err(_) => {
                self.plan
                    .move_palm_joint_space(side, g, duration, segment)?;
            }
        }
        Ok(())
    }

    /// Preshape, approach from the palm side, close: a side wrap of the object at `object`.
    pub fn grasp(
        &mut self,
        side: Side,
        name: &str,
        object: &Isometry3<f64>,
        grip: &Grip,
        psi: f64,
    ) -> Result<Held, OracleError> {
        let g = grasp_pose(side, object, grip, psi);
        self.plan.phase(&format!("reach {name}"));
        // Travel with the fingers curled (a 21 cm open hand turning near the table knocked
        // tall objects over), open to the preshape above the pre-grasp, then go straight
        // down to it: a joint-space path from far away can sweep low over the table.
        self.move_hand(side, &COMPACT, 0.5);
        let pre = pregrasp_for(side, grip, &g);
        let above = above_pregrasp(grip, &pre);
        self.transfer(side, &above)?;
        self.move_hand(side, &grip.preshape, 0.5);
        self.move_hand_base(side, &pre, 0.8, "pre-grasp")?;
        if grip.approach_from.is_none() {
            self.move_hand_base(
                side,
                &approach(grip.style, &g, 0.75 * STANDOFF, 0.0),
                0.5,
                "pre-grasp",
            )?;
        }
        self.move_hand_base(side, &g, 1.0, "grasp")?;
        self.plan.phase(&format!("grasp {name}"));
        self.move_hand(side, &grip.closed, grip.close_time);
        self.plan.hold(0.4);
        Ok(Held {
            side,
            object: *object,
            hand: g,
            open: grip.release,
            turn: 0.0,
            back_out: grip.approach_from.map(|a| mirror(side, a)),
            upright: grip.upright,
        })
    }

    /// Lifts each held object by its `lift`, carries it above its `to` and lowers it there
    /// (position; each hand keeps its orientation so the objects stay upright). Several
    /// entries move together (bimanual), timed by the longest path.
    pub fn carry(
        &mut self,
        moves: &[(Held, Isometry3<f64>, f64, f64)],
        name: &str,
        speed: f64,
    ) -> Result<(), ReachError> {
        // Where the arm cannot put the object exactly at its target (the object sits in the
        // hand a little off its planned place), it may put it up to the step's slack nearer
        // the arm's shoulder or to either side.
        let mut first_err = None;
        for shift in shifts(moves.iter().map(|m| m.3).fold(f64::INFINITY, f64::min)) {
            let mut attempt = Oracle {
                robot: self.robot,
                plan: self.plan.clone(),
            };
            match attempt.carry_shifted(moves, name, speed, shift) {
                Ok(()) => {
                    self.plan = attempt.plan;
                    return Ok(());
                }
                Err(e) => {
                    first_err.get_or_insert(e);
                }
            }
        }
        Err(first_err.expect("at least the unshifted attempt ran"))
    }

    fn carry_shifted(
        &mut self,
        moves: &[(Held, Isometry3<f64>, f64, f64)],
        name: &str,
        speed: f64,
        shift: [f64; 2],
    ) -> Result<(), ReachError> {
        let mut lifts = vec![];
        let mut overs = vec![];
        let mut downs = vec![];
        let (mut t_lift, mut t_carry) = (0.6f64, 0.6f64);
        for (held, to, lift, _) in moves {
            let side = held.side;
            let here = self.plan.link_pose(self.robot.side(side).hand_base);
            // Shift axes: towards the arm's shoulder and across.
            let shoulder = self
                .plan
                .link_pose(self.robot.side(side).shoulder)
                .translation
                .vector;
            let back = (shoulder - to.translation.vector).xy();
            let back = if back.norm() > 1e-9 {
                back.normalize()
            } else {
                nalgebra::Vector2::new(-1.0, 0.0)
            };
            let across = nalgebra::Vector2::new(-back.y, back.x);
            let d = back * shift[0] + across * shift[1];
            let carried = carried_hand(&held.hand, &held.object, to, held.turn, held.upright);
            let target = Isometry3::from_parts(
                Translation3::from(
                    carried.translation.vector + Vector3::new(d.x, d.y, -PLACE_PRESS),
                ),
                carried.rotation,
            );
            let up = Vector3::z() * *lift;
            let lift_to = Isometry3::from_parts(
                Translation3::from(here.translation.vector + up),
                held.hand.rotation,
            );
            let over = Isometry3::from_parts(
                Translation3::from(target.translation.vector + up),
                target.rotation,
            );
            let dist = (over.translation.vector - lift_to.translation.vector).norm();
            t_lift = t_lift.max(lift / speed);
            t_carry = t_carry.max(1.875 * dist / speed);
            lifts.push((side, self.palm_goal(side, &lift_to)));
            overs.push((side, self.palm_goal(side, &over)));
            downs.push((side, self.palm_goal(side, &target)));
        }
        self.plan.phase(&format!("lift {name}"));
        self.palms_straight_or_joint(&lifts, t_lift, "lift")?;
        self.plan.phase(&format!("carry {name}"));
        // Straight if the arm can follow the line at this height, else a joint-space move
        // (free space above everything).
        self.palms_straight_or_joint(&overs, t_carry, "carry")?;
        self.plan.phase(&format!("place {name}"));
        self.palms_straight_or_joint(&downs, t_lift, "place")?;
        self.plan.hold(0.3);
        Ok(())
    }

    /// Several palms along straight lines if the arms can follow them, else joint space.
    fn palms_straight_or_joint(
        &mut self,
        goals: &[(Side, Isometry3<f64>)],
        duration: f64,
        segment: &str,
    ) -> Result<(), ReachError> {
        let mut straight = self.plan.clone();
        let res = straight
            .move_palms(goals, duration, segment)
            .map(|_| ())
            .map_err(|e| e.to_string());
        match res {
            Ok(()) => self.plan = straight,
            Err(_) => {
                self.plan.move_palms_joint_space(goals, duration, segment)?;
            }
        }
        Ok(())
    }

    /// Pours from the held object: lifts it, carries it upright to where the wrist roll puts
    /// its mouth over `over` (see [`pour_hand_poses`]), rolls in four steps, holds, rolls back.
    #[allow(clippy::too_many_arguments)]
    pub fn pour(
        &mut self,
        held: &Held,
        name: &str,
        mouth: &Vector3<f64>,
        over: &nalgebra::Point3<f64>,
        angle: f64,
        hold: f64,
    ) -> Result<(), ReachError> {
        let side = held.side;
        let (upright, rolled) = pour_hand_poses(&held.hand, &held.object, mouth, over, angle);
        let here = self.plan.link_pose(self.robot.side(side).hand_base);
        let lift = Isometry3::from_parts(
            Translation3::from(here.translation.vector + Vector3::z() * POUR_LIFT),
            here.rotation,
        );
        let above = Isometry3::from_parts(
            Translation3::new(
                upright.translation.x,
                upright.translation.y,
                upright.translation.z.max(lift.translation.z),
            ),
            upright.rotation,
        );
        self.plan.phase(&format!("lift {name}"));
        self.move_hand_base(side, &lift, 0.8, "lift")?;
        self.plan.phase(&format!("carry {name}"));
        let d = (above.translation.vector - lift.translation.vector).norm();
        self.move_hand_base_free(side, &above, (1.875 * d / CARRY_SPEED).max(0.8), "carry")?;
        self.move_hand_base(side, &upright, 0.6, "carry")?;
        self.plan.phase(&format!("pour {name}"));
        let segments = 4;
        for k in 1..=segments {
            let r = upright
                .rotation
                .slerp(&rolled.rotation, k as f64 / segments as f64);
            let pose = Isometry3::from_parts(upright.translation, r);
            self.move_hand_base(side, &pose, POUR_TIME / segments as f64, "pour")?;
        }
        self.plan.hold(hold);
        self.plan.phase(&format!("unpour {name}"));
        for k in (0..segments).rev() {
            let r = upright
                .rotation
                .slerp(&rolled.rotation, k as f64 / segments as f64);
            let pose = Isometry3::from_parts(upright.translation, r);
            self.move_hand_base(side, &pose, POUR_TIME / segments as f64, "unpour")?;
        }
        Ok(())
    }

    /// Pushes with the front of the fist (fingers curled, palm down, knuckles leading) from
    /// `contact` (a point on the pushed face) along `direction` by `distance`, then backs off.
    /// The palm-down, fingers-forward pose is the arm's most comfortable one at the table
    /// front; a flat vertical palm facing forward was unreachable there.
    pub fn push(
        &mut self,
        side: Side,
        name: &str,
        contact: &Vector3<f64>,
        direction: &Vector3<f64>,
        distance: f64,
    ) -> Result<(), ReachError> {
        // The curled fingers' backs face forward FIST_FRONT along the hand's z and span the
        // first ~35 mm below the hand base; the contact is met 15 mm below the base.
        let d = Vector3::new(direction.x, direction.y, 0.0).normalize();
        let [pre, touch, end] = push_poses(side, contact, direction, distance);
        self.plan.phase(&format!("reach {name}"));
        self.move_hand(side, &FIST, 0.6);
        self.transfer(side, &pre)?;
        self.move_hand_base(side, &touch, 0.6, "pre-push")?;
        self.plan.phase(&format!("push {name}"));
        self.move_hand_base(side, &end, (distance / 0.08).max(1.0), "push")?;
        self.plan.phase(&format!("withdraw {name}"));
        let back = Isometry3::from_parts(
            Translation3::from(end.translation.vector - d * 0.08),
            end.rotation,
        );
        self.move_hand_base(side, &back, 0.6, "withdraw")?;
        Ok(())
    }

    /// Opens the hand and backs the palm away from the object, then up.
    pub fn release(&mut self, held: &Held, name: &str) -> Result<(), ReachError> {
        let side = held.side;
        let c = self.robot.side(side);
        let here = self.plan.link_pose(c.hand_base);
        self.plan.phase(&format!("release {name}"));
        self.move_hand(side, &held.open, 0.6);
        self.plan.hold(0.3);
        if let Some(a) = held.back_out {
            let back = Isometry3::from_parts(
                Translation3::from(
                    here.translation.vector - here.rotation * a + Vector3::z() * PLACE_PRESS,
                ),
                here.rotation,
            );
            self.move_hand_base(side, &back, 0.8, "retreat")?;
            let up = Isometry3::from_parts(
                Translation3::from(back.translation.vector + Vector3::z() * 0.08),
                here.rotation,
            );
            self.move_hand_base(side, &up, 0.6, "retreat")?;
            return Ok(());
        }
        // Straight up first, out of any container the object was put in (backing off sideways
        // inside the drawer jammed the fingers against its wall), then back.
        let lifted = pregrasp(&here, 0.0, RETREAT_RISE);
        self.move_hand_base(side, &lifted, 0.8, "retreat")?;
        let back = pregrasp(&here, 0.08, RETREAT_RISE);
        self.move_hand_base(side, &back, 0.6, "retreat")?;
        Ok(())
    }
}

/// What the oracle did: the plan it played (all segments) and the recorded episode.
pub struct ScriptRun {
    pub plan: scenes::executor::RobotPlan,
    pub log: scenes::executor::EpisodeLog,
}

/// Plays a task script closed-loop with the privileged true object poses: each step (or group
/// of simultaneous steps) is planned from the robot's commanded configuration and the objects'
/// true poses at that moment, then played with real contacts; a grasped object's offset in the
/// hand is read back after the grasp, so carries put it where it should go. `pose(world,
/// object)` gives an object's true pose and `grip(object)` how to hold it. Grasps take the
/// first heading from which the grasp and the object's later carry targets are reachable.
/// Stops at the first health issue; ends with `settle_time` of holding still.
pub fn run_script(
    robot: &RobotModel,
    world: &mut scenes::world::World,
    steps: &[crate::step::Step],
    pose: &dyn Fn(&scenes::world::World, &str) -> Isometry3<f64>,
    grip: &dyn Fn(&str) -> Grip,
    opts: &scenes::executor::ExecOptions,
) -> Result<ScriptRun, OracleError> {
    use crate::step::Step;
    use scenes::executor::{EpisodeLog, ExecOptions, RobotPlan, execute};
    let dt = world.config().control_dt();
    let mut q = robot.home_configuration();
    let mut held: Vec<(String, Held)> = vec![];
    let mut all = RobotPlan {
        grasps: vec![],
        control_dt: dt,
        targets: vec![],
        phases: vec![],
    };
    let mut log = EpisodeLog {
        frames: vec![],
        health: None,
        sim_time: world.time(),
    };
    let flat: Vec<&Step> = steps
        .iter()
        .flat_map(|s| match s {
            Step::Together(v) => v.iter().collect::<Vec<_>>(),
            s => vec![s],
        })
        .collect();
    let held_by = |held: &[(String, Held)], name: &str| -> Option<Held> {
        held.iter().find(|(n, _)| n == name).map(|(_, h)| *h)
    };
    let segment_opts = ExecOptions {
        settle_time: 0.0,
        ..*opts
    };
    let play = |plan: RobotPlan,
                world: &mut scenes::world::World,
                all: &mut RobotPlan,
                log: &mut EpisodeLog|
     -> Result<bool, OracleError> {
        if plan.targets.is_empty() {
            return Ok(true);
        }
        let offset = all.targets.len();
        all.phases
            .extend(plan.phases.iter().map(|p| scenes::executor::Phase {
                name: p.name.clone(),
                start_tick: p.start_tick + offset,
            }));
        all.targets.extend(plan.targets.iter().cloned());
        let seg = execute(world, &plan, &segment_opts)?;
        let skip = usize::from(!log.frames.is_empty());
        log.frames.extend(seg.frames.into_iter().skip(skip));
        log.sim_time = seg.sim_time;
        log.health = seg.health;
        Ok(log.health.is_none())
    };
    for step in steps {
        let group: Vec<&Step> = match step {
            Step::Together(v) => v.iter().collect(),
            s => vec![s],
        };
        let mut o = Oracle::new(robot, dt, &q);
        // Carries in one group move together; everything else runs in order.
        let carries: Vec<(Held, Isometry3<f64>, f64, f64)> = group
            .iter()
            .filter_map(|s| match s {
                Step::Carry {
                    object,
                    to,
                    lift,
                    slack,
                    ..
                } => held_by(&held, object).map(|h| (h, *to, *lift, *slack)),
                _ => None,
            })
            .collect();
        if !carries.is_empty() {
            o.carry(&carries, "objects", CARRY_SPEED)?;
        }
        for s in &group {
            match s {
                Step::Grasp { hand, object } => {
                    let p = pose(world, object);
                    let g = grip(object);
                    let targets = later_steps(&flat, object);
                    // The true pose can differ a little from the layout's (the object settled,
                    // or was nudged); if the full chain no longer passes, the grasp alone will do
                    // and the carry finds its own way (straight or joint space).
                    let (psi, turn) = feasible_grasp(robot, *hand, &p, &g, &targets)
                        .or_else(|| feasible_heading(robot, *hand, &p, &g, &[]).map(|h| (h, 0.0)))
                        .ok_or_else(|| OracleError::NoHeading {
                            object: object.clone(),
                            side: *hand,
                            at: p.translation.vector.into(),
                            tilt: crate::success::tilt(&p),
                        })?;
                    let mut h = o.grasp(*hand, object, &p, &g, psi)?;
                    h.turn = turn;
                    held.retain(|(n, _)| n != object);
                    held.push((object.clone(), h));
                }
                Step::Carry { .. } | Step::Together(_) => {}
                Step::Pour {
                    object,
                    mouth,
                    over,
                    angle,
                    hold,
                    ..
                } => {
                    if let Some(h) = held_by(&held, object) {
                        o.pour(&h, object, mouth, over, *angle, *hold)?;
                    }
                }
                Step::Release { object, hand } => {
                    if let Some(h) = held_by(&held, object) {
                        o.release(&h, object)?;
                        held.retain(|(n, _)| n != object);
                    } else {
                        o.move_hand(*hand, &OPEN, 0.5);
                    }
                }
                Step::Push {
                    hand,
                    object,
                    contact,
                    direction,
                    distance,
                } => {
                    o.push(*hand, object, &contact.coords, direction, *distance)?;
                }
            }
        }
        let plan = o.plan.build();
        if let Some(last) = plan.targets.last() {
            q = last.clone();
        }
        if !play(plan, world, &mut all, &mut log)? {
            return Ok(ScriptRun { plan: all, log });
        }
        // Read back where each held object really is relative to its commanded hand.
        let fk = robot.kinematics.fk(&q);
        for (name, h) in held.iter_mut() {
            h.object = pose(world, name);
            h.hand = fk[robot.side(h.side).hand_base];
        }
    }
    let mut hold = PlanBuilder::new(robot, dt, &q);
    hold.phase("settle").hold(opts.settle_time.max(dt));
    play(hold.build(), world, &mut all, &mut log)?;
    Ok(ScriptRun { plan: all, log })
}

/// Place shifts tried within `slack` [m]: none first, then 1 cm steps towards the shoulder
/// (first component) and across (second).
fn shifts(slack: f64) -> Vec<[f64; 2]> {
    let mut v = vec![[0.0, 0.0]];
    let mut r = 0.01;
    while r <= slack + 1e-9 {
        v.extend([[r, 0.0], [0.0, r], [0.0, -r], [r, r], [r, -r]]);
        r += 0.01;
    }
    v
}

/// Where a script takes an object after grasping it, in order.
pub fn later_steps(steps: &[&crate::step::Step], object: &str) -> Vec<Later> {
    use crate::step::Step;
    steps
        .iter()
        .filter_map(|s| match s {
            Step::Carry { object: o, to, .. } if o == object => Some(Later::At(*to)),
            Step::Pour {
                object: o,
                mouth,
                over,
                angle,
                ..
            } if o == object => Some(Later::Pour {
                mouth: *mouth,
                over: *over,
                angle: *angle,
            }),
            _ => None,
        })
        .collect()
}

/// A pour lifts the object this much before carrying it over [m] and rolls over this long [s]
/// (a calm pour).
const POUR_LIFT: f64 = 0.06;
const POUR_TIME: f64 = 2.0;

/// Peak carrying speed of the oracle [m/s] (a calm human pace; the grasp tests carry at 0.31).
pub const CARRY_SPEED: f64 = 0.25;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_upright_carry_takes_out_the_objects_tilt() {
        // The object tilted 0.15 rad about x in the hand, its origin 5 cm below the hand base.
        let object = Isometry3::from_parts(
            Translation3::new(0.4, -0.3, 0.05),
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.15),
        );
        let hand = Isometry3::from_parts(
            Translation3::new(0.42, -0.3, 0.10),
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.4),
        );
        let to = Isometry3::translation(0.5, -0.2, 0.0);
        for turn in [0.0, 0.5] {
            for upright in [false, true] {
                let moved = carried_hand(&hand, &object, &to, turn, upright);
                // Where the object arrives: the hand's motion applied to it.
                let arrived = moved * hand.inverse() * object;
                assert!((arrived.translation.vector - to.translation.vector).norm() < 1e-12);
                let tilt = (arrived.rotation * Vector3::z()).angle(&Vector3::z());
                if upright {
                    assert!(tilt < 1e-9, "still tilted {tilt} rad");
                } else {
                    assert!((tilt - 0.15).abs() < 1e-9, "tilt {tilt} rad changed");
                }
            }
        }
    }

    #[test]
    fn a_palm_push_puts_the_palm_face_on_the_contact() {
        let robot = RobotModel::project_default();
        let contact = Vector3::new(0.45, -0.15, 0.07);
        let dir = Vector3::new(1.0, 0.2, 0.3);
        let d = Vector3::new(1.0, 0.2, 0.0).normalize();
        let b2p = base_t_palm(&robot, Side::Right);
        for sign in [1.0, -1.0] {
            let [before, at, after] =
                palm_push_poses(&robot, Side::Right, &contact, &dir, 0.15, sign);
            let palm = |b: &Isometry3<f64>| *b * b2p;
            let p = palm(&at);
            // Palm normal along the level push direction, fingers level and across it.
            assert!((p.rotation * Vector3::x() - d).norm() < 1e-9);
            let fingers = p.rotation * Vector3::z();
            assert!(fingers.z.abs() < 1e-9 && fingers.dot(&d).abs() < 1e-9);
            assert!((fingers - Vector3::z().cross(&d) * sign).norm() < 1e-9);
            // The palm face (half a palm thickness in front of its centre) 1 cm before the
            // contact, 8 cm before it at the start and the push distance past it at the end.
            let face = |b: &Isometry3<f64>| palm(b).translation.vector + d * PALM_HALF_THICKNESS;
            assert!((face(&at) - (contact - d * 0.01)).norm() < 1e-9);
            assert!((face(&before) - (contact - d * 0.08)).norm() < 1e-9);
            assert!((face(&after) - (contact + d * 0.15)).norm() < 1e-9);
        }
    }
}
