//! Grips and reach: where a hand holds an object ([`Grip`], [`grasp_pose`], headings), the
//! approach, pre-grasp and push poses, and the reachability predicates that layout sampling
//! uses ([`feasible_heading`], [`feasible_grasp`], [`chain_reachable`]).

use super::*;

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
    /// With a distance [m]: at the grasp pose (where the approach ends), each digit of the
    /// preshape opens (in steps of [`CLEARANCE_STEP`]) until it is at least this far from the
    /// object's shape ([`Oracle::clear_preshape`]), so that the palm, not a digit, meets the
    /// object first. The path from the pre-grasp is not checked. `None`: the preshape as given
    /// (the opposed grasp's thumb meets the object by design).
    pub approach_clearance: Option<f64>,
}

/// The side wrap's approach clearance [m]: about the default object-tracking error (7 mm per
/// axis, 11 mm in 3-D on average; `PerceptionConfig::default`), so that a digit preshaped
/// from an observed pose that far off still passes clear of the box. From the truth, on
/// sequential_place trial 3, the thumb of [`PRESHAPE`] (pitch 0.3 rad) already touched the
/// 105 mm carton's face at the grasp pose, and with a 2–3 mm error it tipped the carton before
/// the fingers closed (docs/findings.md).
pub const SIDE_APPROACH_CLEARANCE: f64 = 0.01;
/// How far a digit opens per step while it is cleared [rad]: fine enough that the digit ends
/// within one step (about 3 mm at the thumb's tip, 6 cm from its pitch axis) of the least
/// opening that clears, coarse enough to take a few distance queries per grasp.
pub const CLEARANCE_STEP: f64 = 0.05;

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
            approach_clearance: Some(SIDE_APPROACH_CLEARANCE),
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
            approach_clearance: None,
        }
    }
}

/// Opposed grasp: the object's centre 12 mm towards the index side of the palm centre line,
/// 3.5 mm clear of the palm (measured best for the apple: centre (0.062, 0.012, 0.145)).
pub(super) const OPPOSED_ACROSS: f64 = 0.012;
pub(super) const OPPOSED_CLEARANCE: f64 = 0.0035;
/// Opposed grasp: along the fingers, the centre sits 4 mm beyond the thumb-line fit (0.1011 +
/// 0.559 s), which puts the apple's at the measured 0.145.
pub(super) const OPPOSED_ALONG: f64 = 0.105;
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

pub(super) fn mirror(side: Side, a: Vector3<f64>) -> Vector3<f64> {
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
pub(super) const PUSH_START_BACK: f64 = 0.08;
pub(super) const PUSH_TOUCH_BACK: f64 = 0.01;

pub(super) fn push_path(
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
pub(super) fn natural_heading(side: Side) -> f64 {
    match side {
        Side::Right => -30f64.to_radians(),
        Side::Left => 30f64.to_radians(),
    }
}

pub(super) fn wrap_angle(a: f64) -> f64 {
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
pub(super) fn grasp_chain_reachable(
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
pub(super) fn continuation(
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
