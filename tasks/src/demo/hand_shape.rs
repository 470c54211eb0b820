//! Hand shapes and poses of the demonstrator: rest poses, the preshape and closed hands, and
//! closing each digit onto an object until it touches.

use super::*;

/// The relaxed rest pose of a hand on the table in front of the demonstrator: palm down,
/// fingers forward.
pub(super) fn rest_pose(d: &Demonstrator, side: Side) -> Isometry3<f64> {
    let y = match side {
        Side::Left => 1.0,
        Side::Right => -1.0,
    } * (d.shoulder_half_width + 0.03);
    let rot = frame(-Vector3::z(), Vector3::x());
    Isometry3::from_parts(Translation3::new(0.14, y, 0.045), rot)
}

/// The hand rotation with palm normal `x` and finger direction `z` (made orthogonal).
pub(super) fn frame(x: Vector3<f64>, z: Vector3<f64>) -> UnitQuaternion<f64> {
    let x = x.normalize();
    let z = (z - x * x.dot(&z)).normalize();
    let y = z.cross(&x);
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_basis_unchecked(&[x, y, z]))
}

pub(super) fn up(p: &Isometry3<f64>, dz: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(p.translation.vector + Vector3::z() * dz),
        p.rotation,
    )
}

pub(super) fn shifted(p: &Isometry3<f64>, d: Vector3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(p.translation.vector + d), p.rotation)
}

/// Pre-shaped open hand (thumb abducted to oppose).
pub(super) fn preshape() -> HandPose {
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
pub(super) fn closed(style: GraspStyle) -> HandPose {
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
pub(super) fn blend_digit(
    pose: &HandPose,
    a: &HandPose,
    b: &HandPose,
    d: usize,
    s: f64,
) -> HandPose {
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
pub(super) fn hand_gap(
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
pub(super) fn object_gaps<'a>(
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
pub(super) fn clear_rest_pose(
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

pub(super) fn digit_gap(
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

pub(super) fn tip_gap(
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
pub(super) fn close_on(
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
pub(super) fn place_thumb(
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
