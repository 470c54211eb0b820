//! Trial metrics beyond success, each one function with its definition in its doc comment:
//! object slip ([`slip_path_length`], [`slip_distance`]), geometric consistency of the contact
//! tetrahedra ([`tetrahedron_error`], [`geometric_consistency`]), MPJPE ([`mpjpe`]), end-effector
//! quaternion distance ([`quaternion_distance`]), the discrete Fréchet distance
//! ([`discrete_frechet`]) and the elbow-plane angle ([`yardstick::elbow_plane_angle`]);
//! [`evaluate`] computes all of them for one played episode.
//!
//! Conventions (also in docs/harness.md, "Metrics"):
//! - Two yardsticks for the arm. The paper's columns (`mpjpe_m`, `quat_rad`, `frechet_m`) and
//!   `elbow_plane_rad` compare the executed robot with the *true human demonstration* mapped
//!   onto the robot by one fixed map that no method or variant can change ([`yardstick`]). The
//!   tracking columns (`track_mpjpe_m`, `track_quat_rad`, `track_frechet_m`) compare it with the
//!   [`Reference`] the method itself was asked to follow: they say how well execution followed
//!   the plan's intent, not how human-like the motion was.
//! - Both are sampled at the reference's samples: plan time τ is episode time
//!   `frames[0].time + τ`, the recorded frame nearest to it is used (task episodes are logged at
//!   20 Hz: every `tasks::task::RECORD_EVERY` = 5 control ticks of 10 ms), and the human frame
//!   of a sample is the demonstration frame the method says the sample follows
//!   (`Reference::demo_frames`, non-decreasing). Samples after the episode's end (a run the
//!   health monitor or the execution layer's grasp check stopped) are dropped; a stopped run's
//!   arm metrics therefore cover less of the reference, the last second of it with the robot
//!   standing still, and do not compare with a full run's.
//! - Only the arms the human used (any demonstration phase other than idle) count.
//! - Slip and geometric consistency are computed from the simulated state only (contacts,
//!   link and object poses); the human side of geometric consistency is the true
//!   demonstration (the metric asks how well the robot preserved what the human did).
//! - A metric with nothing to measure (no grasp, no human contact, no sample) is `None` and
//!   its `trials.csv` cell is empty.

pub mod yardstick;

use baselines::Reference;
use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use scenes::description::Side;
use scenes::executor::{EpisodeLog, Frame};
use scenes::human::{FINGERTIPS, HAND_KEYPOINTS};
use scenes::objects::Mobility;
use scenes::world::{ShapeQuery, World};
use std::collections::BTreeMap;
use tasks::demo::{HumanDemo, PhaseKind};

/// Highest rate at which the object's path in the hand frame is sampled for slip [Hz]: the
/// demonstration rate. Summing displacements at a much finer rate would add up contact
/// micro-vibration into "slip" the object never made. (Task episodes are logged at 20 Hz, so
/// there every logged frame is used.)
pub const SLIP_SAMPLE_RATE: f64 = 30.0;

/// The geodesic angle between two orientations [rad], in [0, π]: the rotation angle of
/// `a⁻¹ b`, computed as `2·atan2(‖vec‖, |w|)` of that quaternion (the absolute value makes `q`
/// and `−q`, the same rotation, agree; atan2 stays accurate for small angles where
/// `2·acos|⟨a,b⟩|` loses precision).
pub fn quaternion_distance(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> f64 {
    let d = a.inverse() * b;
    2.0 * d.imag().norm().atan2(d.w.abs())
}

/// The discrete Fréchet distance between two polylines [m] (Eiter & Mannila 1994): the
/// smallest, over monotone couplings of the two point sequences, of the largest coupled
/// Euclidean distance. Iterative dynamic programme over one row at a time (O(|p|·|q|) time,
/// O(|q|) memory), no recursion. `None` if either is empty.
pub fn discrete_frechet(p: &[Point3<f64>], q: &[Point3<f64>]) -> Option<f64> {
    if p.is_empty() || q.is_empty() {
        return None;
    }
    let mut row = vec![0.0f64; q.len()];
    for (i, a) in p.iter().enumerate() {
        let mut diag = 0.0; // c(i-1, j-1)
        for (j, b) in q.iter().enumerate() {
            let d = (a - b).norm();
            let up = row[j]; // c(i-1, j)
            let c = match (i, j) {
                (0, 0) => d,
                (0, _) => row[j - 1].max(d),
                (_, 0) => up.max(d),
                _ => up.min(diag).min(row[j - 1]).max(d),
            };
            diag = up;
            row[j] = c;
        }
    }
    row.last().copied()
}

/// Shoulder, elbow and wrist positions of one arm [m] (a method's [`Reference`] keypoints).
pub type ArmKeypoints = [Point3<f64>; 3];

/// N robot points and the N reference points they are matched with, in the same order.
pub type PointPair<const N: usize> = ([Point3<f64>; N], [Point3<f64>; N]);

/// Mean per-joint position error [m]: the mean, over every sample and matched point, of the
/// Euclidean distance between robot and reference points. No alignment is applied: both are
/// in the robot's world frame (the reference is a human arm already mapped onto the robot's
/// shoulder). `None` without samples.
pub fn mpjpe<const N: usize>(pairs: &[PointPair<N>]) -> Option<f64> {
    if pairs.is_empty() || N == 0 {
        return None;
    }
    let sum: f64 = pairs
        .iter()
        .map(|(r, h)| r.iter().zip(h).map(|(a, b)| (a - b).norm()).sum::<f64>())
        .sum();
    Some(sum / (N * pairs.len()) as f64)
}

/// The arithmetic mean of a metric's samples; `None` without samples.
pub fn mean(v: &[f64]) -> Option<f64> {
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

/// Path length [m] of an object reference point expressed in the hand frame over one
/// continuous grasp: Σ ‖p_ho(t_i) − p_ho(t_{i−1})‖ with p_ho = hand⁻¹ · p_object. A rigidly
/// held object gives 0 whatever the hand does; an object sliding 1 cm through the fingers
/// gives 1 cm.
pub fn slip_path_length(samples: &[(Isometry3<f64>, Point3<f64>)]) -> f64 {
    samples
        .windows(2)
        .map(|w| {
            let a = w[0].0.inverse_transform_point(&w[0].1);
            let b = w[1].0.inverse_transform_point(&w[1].1);
            (b - a).norm()
        })
        .sum()
}

/// One contact tetrahedron T_f (paper §III, polytope clusters): palm centre, the fingertip of
/// finger f, the fingertip of its neighbour, and the object contact point c_f, with the hand's
/// local frame rotation and the hand's length scale (wrist → middle-finger base) [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tetrahedron {
    pub palm: Point3<f64>,
    pub tip: Point3<f64>,
    pub adjacent: Point3<f64>,
    pub contact: Point3<f64>,
    pub hand_rotation: UnitQuaternion<f64>,
    pub scale: f64,
}

impl Tetrahedron {
    fn vertices(&self) -> [Point3<f64>; 4] {
        [self.palm, self.tip, self.adjacent, self.contact]
    }
}

/// The geometric-consistency error of a robot tetrahedron against the human's, dimensionless:
/// the normalised edge-length error (mean over the six edges of |ℓ_r/s_r − ℓ_h/s_h|, lengths
/// divided by each hand's scale) plus the relative-pose error ‖R_rᵀ(c_r − p_r)/s_r −
/// R_hᵀ(c_h − p_h)/s_h‖ (the contact point in each hand's frame relative to its palm centre,
/// scale-normalised). Both parts are invariant to a rigid motion of either hand with its
/// object, and to scaling either side.
pub fn tetrahedron_error(robot: &Tetrahedron, human: &Tetrahedron) -> f64 {
    let (vr, vh) = (robot.vertices(), human.vertices());
    let mut edge = 0.0;
    for i in 0..4 {
        for j in i + 1..4 {
            edge +=
                ((vr[i] - vr[j]).norm() / robot.scale - (vh[i] - vh[j]).norm() / human.scale).abs();
        }
    }
    let rel = |t: &Tetrahedron| t.hand_rotation.inverse() * (t.contact - t.palm) / t.scale;
    edge / 6.0 + (rel(robot) - rel(human)).norm()
}

/// The finger whose tip closes finger f's tetrahedron: thumb→index, index→middle,
/// middle→ring, ring→little, little→ring.
pub fn adjacent_finger(f: usize) -> usize {
    if f == 4 { 3 } else { f + 1 }
}

/// The metrics of one trial (`None` = nothing to measure; see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Metrics {
    pub slip_m: Option<f64>,
    pub geom_consistency: Option<f64>,
    /// MPJPE against the mapped true human arm (shoulder, elbow, wrist at the hand base, palm)
    /// [m].
    pub mpjpe_m: Option<f64>,
    /// Hand-base orientation against the true human hand frame [rad].
    pub quat_rad: Option<f64>,
    /// Fréchet distance of the palm path against the mapped true human palm path [m].
    pub frechet_m: Option<f64>,
    /// Mean elbow-plane angle against the mapped true human arm [rad].
    pub elbow_plane_rad: Option<f64>,
    /// MPJPE (shoulder, elbow, wrist) against the method's own reference [m].
    pub track_mpjpe_m: Option<f64>,
    /// Hand-base orientation against the method's own reference wrist [rad].
    pub track_quat_rad: Option<f64>,
    /// Fréchet distance of the hand-base path against the method's own reference wrist path [m].
    pub track_frechet_m: Option<f64>,
}

/// Everything [`evaluate`] reads: the played episode, the world after it (robot model and
/// object shapes), the task's roles, the true demonstration and the method's reference.
pub struct MetricInput<'a> {
    pub log: &'a EpisodeLog,
    pub world: &'a World,
    pub roles: &'a BTreeMap<String, Vec<usize>>,
    pub demo: &'a HumanDemo,
    pub reference: &'a Reference,
}

/// Sides the human used: any phase other than idle.
pub fn active_sides(demo: &HumanDemo) -> Vec<Side> {
    Side::BOTH
        .into_iter()
        .filter(|&s| {
            demo.phases
                .iter()
                .any(|p| p.hand == s && p.kind != PhaseKind::Idle)
        })
        .collect()
}

/// The recorded frame nearest to plan time `tau`, if the episode reached it (what the
/// metrics and the recordings compare at each reference sample). Frames are matched by the
/// plan time they reached ([`Frame::plan_time`]), not by episode time. While the execution
/// layer waits for the hand, the plan's clock stands still until the hand has caught up with
/// the plan (or the wait ran out); of the frames that share the nearest plan time, the last
/// is taken, the one where the plan went on. Without waits this is the frame nearest to
/// episode time `frames[0].time + tau` (on a tie, the earlier).
pub fn frame_at(log: &EpisodeLog, tau: f64) -> Option<&Frame> {
    let last = log.frames.last()?;
    if tau > last.plan_time + 1e-9 {
        return None;
    }
    let f = &log.frames;
    let i = f.partition_point(|x| x.plan_time < tau);
    let nearest = match (i.checked_sub(1), f.get(i)) {
        (Some(a), Some(b)) if (tau - f[a].plan_time) <= (b.plan_time - tau) => f[a].plan_time,
        (Some(a), None) => f[a].plan_time,
        _ => f[i].plan_time,
    };
    let pick = f.partition_point(|x| x.plan_time <= nearest) - 1;
    f.get(pick)
}

/// The links of one hand (the hand base and everything below it) and of its thumb.
struct HandLinks {
    all: Vec<bool>,
    thumb: Vec<bool>,
}

fn hand_links(world: &World, side: Side) -> HandLinks {
    let robot = world.robot();
    let kin = &robot.kinematics;
    let c = robot.side(side);
    let n = kin.links().len();
    let all: Vec<bool> = (0..n).map(|l| kin.is_ancestor(c.hand_base, l)).collect();
    let thumb: Vec<bool> = (0..n)
        .map(|l| l != c.hand_base && all[l] && kin.is_ancestor(l, c.fingertips[0]))
        .collect();
    HandLinks { all, thumb }
}

/// True if the hand holds a body of the role in this frame: a thumb link and another link of
/// the same hand (finger or palm) both touch bodies of the role (opposition).
fn grasps(frame: &Frame, hand: &HandLinks, bodies: &[usize]) -> bool {
    let mut thumb = false;
    let mut other = false;
    for c in &frame.contacts {
        if c.link < hand.all.len() && hand.all[c.link] && bodies.contains(&c.object) {
            if hand.thumb[c.link] {
                thumb = true;
            } else {
                other = true;
            }
        }
    }
    thumb && other
}

/// Object slip distance [m]: for every movable role (the water excluded) and hand, the path
/// length ([`slip_path_length`]) of the role's reference point (the mean position of its
/// bodies: the body itself for a rigid object, the plush toy's centroid) in the hand-base
/// frame while the hand grasps it ([`grasps`]: thumb plus another hand link on the object),
/// sampled at [`SLIP_SAMPLE_RATE`]; a sampling interval counts as grasped when at least half
/// of its recorded frames show the grasp. Summed over grasps, roles and hands: the
/// cumulative displacement of the object relative to the hand. `None` if nothing was ever
/// grasped.
pub fn slip_distance(
    log: &EpisodeLog,
    world: &World,
    roles: &BTreeMap<String, Vec<usize>>,
) -> Option<f64> {
    let robot = world.robot();
    let period = 1.0 / SLIP_SAMPLE_RATE;
    let mut total = 0.0;
    let mut any = false;
    for side in Side::BOTH {
        let hand = hand_links(world, side);
        let base = robot.side(side).hand_base;
        for (role, bodies) in roles {
            if role == "water"
                || bodies.is_empty()
                || bodies
                    .iter()
                    .any(|&b| world.object_spec(b).mobility != Mobility::Dynamic)
            {
                continue;
            }
            let sample = |f: &Frame| {
                let p = bodies
                    .iter()
                    .map(|&b| f.objects[b].translation.vector)
                    .sum::<Vector3<f64>>()
                    / bodies.len() as f64;
                (f.links[base], Point3::from(p))
            };
            let mut run: Vec<(Isometry3<f64>, Point3<f64>)> = vec![];
            let (mut held, mut seen) = (0usize, 0usize);
            let mut next = log.frames.first().map(|f| f.time).unwrap_or(0.0);
            for f in &log.frames {
                seen += 1;
                held += grasps(f, &hand, bodies) as usize;
                if f.time + 1e-9 < next {
                    continue;
                }
                next += period;
                if 2 * held >= seen && held > 0 {
                    any = true;
                    run.push(sample(f));
                } else {
                    total += slip_path_length(&run);
                    run.clear();
                }
                held = 0;
                seen = 0;
            }
            total += slip_path_length(&run);
        }
    }
    any.then_some(total)
}

/// The human tetrahedra of demonstration frame `j`, hand `h`, per touching finger: the
/// contact point is the nearest surface point of the demo object nearest to the fingertip.
fn human_tetrahedra(
    demo: &HumanDemo,
    queries: &[Option<ShapeQuery>],
    j: usize,
    h: usize,
) -> Vec<(usize, String, Tetrahedron)> {
    let frame = &demo.frames[j];
    let kp = &frame.hands[h];
    if kp.len() != HAND_KEYPOINTS {
        return vec![];
    }
    let Some(palm) = yardstick::palm_centre(kp) else {
        return vec![];
    };
    let scale = (kp[9] - kp[0]).norm();
    let mut out = vec![];
    for f in 0..5 {
        if !frame.contacts[h][f] {
            continue;
        }
        let tip = kp[FINGERTIPS[f]];
        let nearest = queries
            .iter()
            .enumerate()
            .filter_map(|(i, q)| q.as_ref().map(|q| (i, q.distance(&frame.objects[i], &tip))))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let Some((i, _)) = nearest else { continue };
        let q = queries[i].as_ref().expect("filtered");
        out.push((
            f,
            demo.objects[i].name.clone(),
            Tetrahedron {
                palm,
                tip,
                adjacent: kp[FINGERTIPS[adjacent_finger(f)]],
                contact: q.nearest_point(&frame.objects[i], &tip),
                hand_rotation: frame.wrists[h].rotation,
                scale,
            },
        ));
    }
    out
}

/// The robot hand's length scale [m]: hand base → the middle finger's proximal joint, at the
/// home configuration (the robot counterpart of the human wrist → middle MCP).
fn robot_hand_scale(world: &World, side: Side) -> Option<f64> {
    let robot = world.robot();
    let kin = &robot.kinematics;
    let j = kin.joint_id(&format!("{}_middle_proximal_joint", side.prefix()))?;
    let poses = kin.fk(&robot.home_configuration());
    let base = poses[robot.side(side).hand_base].translation.vector;
    Some((poses[kin.joints()[j].child].translation.vector - base).norm())
}

/// Geometric consistency (dimensionless, lower is better): the mean [`tetrahedron_error`]
/// over every reference sample, used hand and finger in contact in the human demonstration
/// at that sample's frame. The robot tetrahedron uses the same finger, its neighbour, the
/// palm-centre link, the hand-base orientation and, as the contact point, the point of the
/// same object (by role) nearest to the robot fingertip in the simulated state, so a finger
/// that failed to reach the object is penalised by its distance. `None` if the human never
/// touched anything within the executed samples.
pub fn geometric_consistency(input: &MetricInput) -> Option<f64> {
    let demo = input.demo;
    let world = input.world;
    let robot = world.robot();
    let queries: Vec<Option<ShapeQuery>> = demo
        .objects
        .iter()
        .map(|o| ShapeQuery::new(&o.shape))
        .collect();
    let body_queries: BTreeMap<usize, ShapeQuery> = input
        .roles
        .values()
        .flatten()
        .filter_map(|&b| ShapeQuery::new(&world.object_spec(b).shape).map(|q| (b, q)))
        .collect();
    let sides = active_sides(demo);
    let scales: Vec<Option<f64>> = Side::BOTH
        .iter()
        .map(|&s| robot_hand_scale(world, s))
        .collect();
    let (mut sum, mut n) = (0.0, 0usize);
    let r = input.reference;
    for (&tau, &j) in r.times.iter().zip(&r.demo_frames) {
        let Some(frame) = frame_at(input.log, tau) else {
            break;
        };
        if j >= demo.frames.len() {
            continue;
        }
        for &side in &sides {
            let h = side.index();
            let Some(scale) = scales[h] else { continue };
            let c = robot.side(side);
            for (f, role, human) in human_tetrahedra(demo, &queries, j, h) {
                let Some(bodies) = input.roles.get(&role) else {
                    continue;
                };
                let tip = Point3::from(frame.links[c.fingertips[f]].translation.vector);
                let contact = bodies
                    .iter()
                    .filter_map(|b| {
                        let q = body_queries.get(b)?;
                        let p = q.nearest_point(&frame.objects[*b], &tip);
                        Some(((p - tip).norm(), p))
                    })
                    .min_by(|a, b| a.0.total_cmp(&b.0));
                let Some((_, contact)) = contact else {
                    continue;
                };
                let robot_t = Tetrahedron {
                    palm: Point3::from(frame.links[c.palm_center].translation.vector),
                    tip,
                    adjacent: Point3::from(
                        frame.links[c.fingertips[adjacent_finger(f)]]
                            .translation
                            .vector,
                    ),
                    contact,
                    hand_rotation: frame.links[c.hand_base].rotation,
                    scale,
                };
                sum += tetrahedron_error(&robot_t, &human);
                n += 1;
            }
        }
    }
    (n > 0).then(|| sum / n as f64)
}

/// All metrics of one trial.
pub fn evaluate(input: &MetricInput) -> Metrics {
    let robot = input.world.robot();
    let r = input.reference;
    let demo = input.demo;
    let sides = active_sides(demo);
    let map = yardstick::true_arm_map(demo, robot);
    let mut track_pairs = vec![];
    let mut track_angles = vec![];
    let mut track_frechet = vec![];
    let mut human_pairs = vec![];
    let mut human_angles = vec![];
    let mut human_frechet = vec![];
    let mut plane_angles = vec![];
    for &side in &sides {
        let h = side.index();
        let c = robot.side(side);
        let (mut robot_path, mut ref_path) = (vec![], vec![]);
        let (mut robot_palm, mut human_palm) = (vec![], vec![]);
        for (k, &tau) in r.times.iter().enumerate() {
            let Some(frame) = frame_at(input.log, tau) else {
                break;
            };
            let p = |l: usize| Point3::from(frame.links[l].translation.vector);
            let base = frame.links[c.hand_base];
            if let Some(kp) = r.arm_keypoints[h].get(k) {
                track_pairs.push(([p(c.shoulder), p(c.elbow), p(c.wrist)], *kp));
            }
            if let Some(w) = r.wrists[h].get(k) {
                track_angles.push(quaternion_distance(&base.rotation, &w.rotation));
                robot_path.push(Point3::from(base.translation.vector));
                ref_path.push(Point3::from(w.translation.vector));
            }
            let human = map.as_ref().and_then(|m| {
                let f = demo.frames.get(*r.demo_frames.get(k)?)?;
                Some((yardstick::human_points(f, m, side)?, f.wrists[h].rotation))
            });
            if let Some((human, wrist)) = human {
                let rob = yardstick::robot_points(&frame.links, c);
                human_pairs.push((rob, human));
                human_angles.push(quaternion_distance(&base.rotation, &wrist));
                robot_palm.push(rob[3]);
                human_palm.push(human[3]);
                let plane = yardstick::robot_plane_points(&frame.links, c);
                if let Some(a) = yardstick::elbow_plane_angle(&plane, &human[..3]) {
                    plane_angles.push(a);
                }
            }
        }
        if let Some(d) = discrete_frechet(&robot_path, &ref_path) {
            track_frechet.push(d);
        }
        if let Some(d) = discrete_frechet(&robot_palm, &human_palm) {
            human_frechet.push(d);
        }
    }
    Metrics {
        slip_m: slip_distance(input.log, input.world, input.roles),
        geom_consistency: geometric_consistency(input),
        mpjpe_m: mpjpe(&human_pairs),
        quat_rad: mean(&human_angles),
        frechet_m: mean(&human_frechet),
        elbow_plane_rad: mean(&plane_angles),
        track_mpjpe_m: mpjpe(&track_pairs),
        track_quat_rad: mean(&track_angles),
        track_frechet_m: mean(&track_frechet),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn pt(x: f64, y: f64, z: f64) -> Point3<f64> {
        Point3::new(x, y, z)
    }

    /// A log whose frames are 0.1 s apart in episode time, starting at 5 s, with the given
    /// plan times.
    fn log_with_plan_times(plan_times: &[f64]) -> EpisodeLog {
        EpisodeLog {
            frames: plan_times
                .iter()
                .enumerate()
                .map(|(i, &p)| Frame {
                    time: 5.0 + 0.1 * i as f64,
                    plan_time: p,
                    commanded: vec![],
                    measured: vec![],
                    links: vec![],
                    objects: vec![],
                    object_joints: vec![],
                    contacts: vec![],
                    hand_force: vec![],
                })
                .collect(),
            health: None,
            sim_time: 5.0 + 0.1 * plan_times.len().saturating_sub(1) as f64,
            aborted: None,
        }
    }

    #[test]
    fn frames_are_matched_by_the_plan_time_they_reached_not_by_episode_time() {
        // The plan waits for the hand at plan time 0.2 s for three frames (0.3 s of episode
        // time), then goes on.
        let log = log_with_plan_times(&[0.0, 0.1, 0.2, 0.2, 0.2, 0.2, 0.3, 0.4]);
        let index = |tau: f64| {
            let f = frame_at(&log, tau).expect("reached");
            log.frames.iter().position(|g| std::ptr::eq(g, f)).unwrap()
        };
        assert_eq!(index(0.0), 0);
        assert_eq!(index(0.1), 1);
        // The wait's last frame, where the hand had caught up and the plan went on, not the
        // first that reached the waited-at plan time.
        assert_eq!(index(0.2), 5);
        // After the wait the robot is 0.3 s behind: plan time 0.3 s is frame 6 (episode time
        // 5.6 s), where episode-time matching would take frame 3.
        assert_eq!(index(0.3), 6);
        assert_eq!(index(0.4), 7);
        // Between samples: the nearer, and the earlier on a tie.
        assert_eq!(index(0.34), 6);
        assert_eq!(index(0.36), 7);
        // Between the wait and the next plan time: the plan's clock passed 0.24 s between
        // the wait's last frame and the next one.
        assert_eq!(index(0.24), 5);
        assert_eq!(index(0.26), 6);
        // Past the last plan time reached: not reached, even though the episode lasted 0.7 s.
        assert!(frame_at(&log, 0.45).is_none());
        assert!(frame_at(&log_with_plan_times(&[]), 0.0).is_none());
    }

    #[test]
    fn quaternion_distance_is_the_rotation_angle_and_ignores_the_sign() {
        let a = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.3);
        let b = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 1.0);
        assert!((quaternion_distance(&a, &b) - 0.7).abs() < 1e-12);
        // −b is the same rotation.
        let neg_b = UnitQuaternion::new_unchecked(-b.into_inner());
        assert!((quaternion_distance(&a, &neg_b) - 0.7).abs() < 1e-12);
        // A half turn about x from identity: π.
        let c = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), PI);
        assert!((quaternion_distance(&UnitQuaternion::identity(), &c) - PI).abs() < 1e-12);
        // Tiny angles keep their precision (acos would give 0 or ~1e-8 noise here).
        let d = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 1e-9);
        let got = quaternion_distance(&UnitQuaternion::identity(), &d);
        assert!((got - 1e-9).abs() < 1e-20, "{got}");
        assert_eq!(quaternion_distance(&a, &a), 0.0);
    }

    #[test]
    fn frechet_on_hand_computed_cases() {
        // Two parallel segments 1 apart: 1.
        let p = [pt(0., 0., 0.), pt(1., 0., 0.), pt(2., 0., 0.)];
        let q = [pt(0., 1., 0.), pt(1., 1., 0.), pt(2., 1., 0.)];
        assert_eq!(discrete_frechet(&p, &q), Some(1.0));
        // Identical curves: 0. Different sampling of the same line: the largest gap a
        // monotone coupling cannot avoid (q's single midpoint vs p's ends → 1.0).
        assert_eq!(discrete_frechet(&p, &p), Some(0.0));
        let r = [pt(1., 0., 0.)];
        assert_eq!(discrete_frechet(&p, &r), Some(1.0));
        // Eiter–Mannila example shape: q goes out and back (a spike of 3 at x = 1); the
        // Fréchet distance sees the spike, the mean distance would not.
        let spike = [pt(0., 0., 0.), pt(1., 3., 0.), pt(2., 0., 0.)];
        assert_eq!(discrete_frechet(&p, &spike), Some(3.0));
        // Order matters: p reversed against p is the distance between the ends (2).
        let rev: Vec<_> = p.iter().rev().copied().collect();
        assert_eq!(discrete_frechet(&p, &rev), Some(2.0));
        assert_eq!(discrete_frechet(&p, &[]), None);
        // Symmetric.
        assert_eq!(discrete_frechet(&spike, &p), Some(3.0));
    }

    #[test]
    fn frechet_is_iterative_on_long_paths() {
        // 5,000 × 5,000 points would overflow a recursive implementation's stack.
        let p: Vec<_> = (0..5000).map(|i| pt(i as f64 * 1e-3, 0., 0.)).collect();
        let q: Vec<_> = (0..5000).map(|i| pt(i as f64 * 1e-3, 0.02, 0.)).collect();
        let d = discrete_frechet(&p, &q).unwrap();
        assert!((d - 0.02).abs() < 1e-12, "{d}");
    }

    #[test]
    fn mpjpe_on_a_hand_computed_case() {
        let r = [pt(0., 0., 0.), pt(0., 0., 0.3), pt(0., 0., 0.6)];
        let h = [pt(0., 0., 0.), pt(0.03, 0.04, 0.3), pt(0., 0., 0.5)];
        // (0 + 0.05 + 0.1) / 3
        let got = mpjpe(&[(r, h)]).unwrap();
        assert!((got - 0.05).abs() < 1e-12, "{got}");
        // Averages over samples too.
        let got = mpjpe(&[(r, h), (r, r)]).unwrap();
        assert!((got - 0.025).abs() < 1e-12, "{got}");
        assert_eq!(mpjpe::<3>(&[]), None);
    }

    #[test]
    fn slip_is_zero_for_a_rigid_hold_and_the_sliding_distance_otherwise() {
        // The hand turns and moves; the object moves with it rigidly.
        let grip = Vector3::new(0.0, 0.0, 0.1);
        let rigid: Vec<_> = (0..20)
            .map(|i| {
                let t = i as f64 * 0.1;
                let hand = Isometry3::new(Vector3::new(0.3, t * 0.2, 0.1), Vector3::z() * t);
                (hand, hand * Point3::from(grip))
            })
            .collect();
        assert!(slip_path_length(&rigid) < 1e-12);
        // The object slides 1 cm along the hand's y axis over the grasp, back and forth
        // (0.5 cm out, 0.5 cm back): the cumulative path is 1 cm although the net is 0.
        let sliding: Vec<_> = (0..=10)
            .map(|i| {
                let s = if i <= 5 { i } else { 10 - i } as f64 * 1e-3;
                let hand = Isometry3::new(Vector3::new(0.3, i as f64 * 0.05, 0.1), Vector3::x());
                (hand, hand * Point3::from(grip + Vector3::new(0.0, s, 0.0)))
            })
            .collect();
        let got = slip_path_length(&sliding);
        assert!((got - 0.01).abs() < 1e-12, "{got}");
        assert_eq!(slip_path_length(&sliding[..1]), 0.0);
    }

    fn tetra(at: &Isometry3<f64>, scale: f64) -> Tetrahedron {
        let p = |x: f64, y: f64, z: f64| at * (Point3::new(x, y, z) * scale);
        Tetrahedron {
            palm: p(0.0, 0.0, 0.05),
            tip: p(0.06, 0.01, 0.15),
            adjacent: p(0.06, -0.01, 0.16),
            contact: p(0.07, 0.0, 0.14),
            hand_rotation: at.rotation,
            scale: scale * 0.09,
        }
    }

    #[test]
    fn tetrahedron_error_is_invariant_to_rigid_motion_and_scale() {
        let h = tetra(&Isometry3::identity(), 1.0);
        assert_eq!(tetrahedron_error(&h, &h), 0.0);
        let moved = Isometry3::new(Vector3::new(0.4, -0.2, 0.9), Vector3::new(0.3, 1.1, -0.4));
        let r = tetra(&moved, 1.3);
        assert!(tetrahedron_error(&r, &h) < 1e-12);
    }

    #[test]
    fn tetrahedron_error_on_a_hand_computed_case() {
        let h = tetra(&Isometry3::identity(), 1.0);
        // Move the robot's contact point 9 mm along the hand's x axis (a tenth of the
        // scale): the pose term is 0.1; the three edges to the contact change length.
        let mut r = h;
        r.contact += Vector3::new(0.009, 0.0, 0.0);
        let edges: f64 = [h.palm, h.tip, h.adjacent]
            .iter()
            .map(|v| ((r.contact - v).norm() - (h.contact - v).norm()).abs() / 0.09)
            .sum();
        let want = edges / 6.0 + 0.1;
        let got = tetrahedron_error(&r, &h);
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
        assert!(got > 0.1);
    }

    /// A hand-made episode: the right hand at home holds a box with thumb and index tips for
    /// one second; in the second half the box slides 1 cm along world x.
    fn held_box_episode(thumb: bool) -> (EpisodeLog, World, BTreeMap<String, Vec<usize>>) {
        use scenes::executor::LinkContact;
        let mut world =
            World::with_default_robot(scenes::config::PhysicsConfig::default()).unwrap();
        let c = world.robot().right.clone();
        let hand = world.link_pose(c.hand_base);
        let start = hand * Point3::new(0.05, 0.0, 0.1);
        let b = world
            .add_object(scenes::objects::ObjectSpec::cuboid(
                "box",
                [0.02, 0.02, 0.02],
                0.1,
                0.8,
                Isometry3::translation(start.x, start.y, start.z),
            ))
            .unwrap();
        let links = world.link_poses();
        let frames = (0..=250)
            .map(|i| {
                let t = i as f64 / 250.0;
                let dx = 0.02 * (t - 0.5).max(0.0);
                let mut contacts = vec![LinkContact {
                    link: c.fingertips[1],
                    object: b,
                    point: start.coords,
                    penetration: 0.0,
                    normal_impulse: 0.1,
                }];
                if thumb {
                    contacts.push(LinkContact {
                        link: c.fingertips[0],
                        ..contacts[0]
                    });
                }
                Frame {
                    time: t,
                    plan_time: t,
                    commanded: vec![],
                    measured: vec![],
                    links: links.clone(),
                    objects: vec![Isometry3::translation(start.x + dx, start.y, start.z)],
                    object_joints: vec![],
                    hand_force: vec![],
                    contacts,
                }
            })
            .collect();
        let log = EpisodeLog {
            frames,
            health: None,
            sim_time: 1.0,
            aborted: None,
        };
        (log, world, BTreeMap::from([("box".to_string(), vec![b])]))
    }

    #[test]
    fn slip_distance_of_a_box_sliding_in_a_grasp() {
        let (log, world, roles) = held_box_episode(true);
        let got = slip_distance(&log, &world, &roles).unwrap();
        assert!((got - 0.01).abs() < 1e-9, "{got}");
        // Without the thumb there is no opposition, hence no grasp and no slip to report.
        let (log, world, roles) = held_box_episode(false);
        assert_eq!(slip_distance(&log, &world, &roles), None);
    }

    #[test]
    fn adjacent_fingers() {
        assert_eq!(
            (0..5).map(adjacent_finger).collect::<Vec<_>>(),
            [1, 2, 3, 4, 3]
        );
    }
}
