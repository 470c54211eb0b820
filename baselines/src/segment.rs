//! Temporal segmentation of an observed demonstration, shared by the OKAMI-style and
//! ORION-style baselines: tracked object keypoints ([`object_tracks`]), their speed signal
//! ([`smoothed_speed`]), kernel change-point detection on it ([`kernel_change_points`]) and
//! the typed segments ([`segment`]: per hand reach / manipulation / release / idle, with the
//! object in contact, whether it moved, its reference object and whether the arm moves).
//!
//! Sources: OKAMI's `tap_segmentation.py` and ORION's appendix B both detect changes in the
//! velocity statistics of tracked object points with ruptures' `KernelCPD` (RBF kernel,
//! `min_size` 2, penalty 10); OKAMI's `plan_inference` types each segment from hand–object
//! contact (a per-segment vote; reach when contact comes in the next segment, release when no
//! hand is in contact, else manipulation), picks the manipulated object by its track speed, the
//! reference object by object–object proximity at the segment's end, and moves the arm whose
//! hand moves more. ORION's keyframes are the same change points, with the hand–object contact
//! edges read between them.
//!
//! Adaptations (what the simulated observations allow): keypoint tracks are the first-frame
//! object cloud carried by the tracked object pose (the TAP model's role); the signal has one
//! channel per object (its mean keypoint speed over a 0.5 s window, [`SPEED_WINDOW`]) instead
//! of OKAMI's K-means clusters of frame-to-frame track speeds; the RBF bandwidth is the median
//! heuristic of ruptures' `CostRbf`, over the pairs of frames that differ (on a noise-free
//! signal ruptures' median is 0 and its unscaled fallback found no change point in metres); contact comes from the perception model's contact events
//! (fingertip–surface distance below δ, merged over short gaps) voted per segment, instead of
//! OKAMI's hand/object point counts; the task-relevant objects (OKAMI/ORION ask a VLM) are
//! those that moved and their references; speeds and distances are in metres instead of
//! pixels (thresholds [`MOVING_SPEED`], [`OBJECT_CONTACT_DISTANCE`]); both arms move in a
//! segment when their hands move comparably ([`BIMANUAL_RATIO`], for the bimanual task).

use nalgebra::{Isometry3, Point3};
use scenes::description::Side;
use tasks::perception::ObservedDemo;

/// ruptures `KernelCPD` penalty used by OKAMI (`pen=10`).
pub const CPD_PENALTY: f64 = 10.0;
/// ruptures `KernelCPD` minimum segment length used by OKAMI (`min_size=2`) [frames].
pub const CPD_MIN_SIZE: usize = 2;
/// Mean keypoint speed above which an object counts as moved in a segment [m/s]. OKAMI: 0.8
/// px/frame, ≈ 0.8 px × 0.6 m / 910 px × 30 Hz ≈ 1.6 cm/s at the head camera's range; that is
/// below the ~3 cm/s noise floor of the smoothed tracks ([`SPEED_WINDOW`]), so ours is 5 cm/s
/// (carries move at 15–40 cm/s).
pub const MOVING_SPEED: f64 = 0.05;
/// Two objects touch when a keypoint of one is this close to the other's keypoints [m]
/// (OKAMI: > 600 points of one cloud within 5 cm of the other).
pub const OBJECT_CONTACT_DISTANCE: f64 = 0.05;
/// Keypoints kept per object track (a deterministic subsample of its first-frame cloud).
pub const TRACK_POINTS: usize = 64;

/// Kernel change-point detection with an RBF kernel: the segmentation minimising the sum of
/// within-segment kernel costs plus `penalty` per change point, every segment at least
/// `min_size` long (exact dynamic programme, as ruptures' `KernelCPD.predict(pen=…)`). The
/// signal is used as given (OKAMI standardises tracks only to cluster them; its change-point
/// signal is the clusters' mean speed). Returns the change points (first frame of each new
/// segment).
pub fn kernel_change_points(signal: &[Vec<f64>], penalty: f64, min_size: usize) -> Vec<usize> {
    let n = signal.len();
    if n < 2 * min_size.max(1) {
        return vec![];
    }
    let z = signal;
    let d2 =
        |i: usize, j: usize| -> f64 { z[i].iter().zip(&z[j]).map(|(a, b)| (a - b).powi(2)).sum() };
    let mut all: Vec<f64> = Vec::with_capacity(n * (n - 1) / 2);
    for i in 0..n {
        for j in i + 1..n {
            all.push(d2(i, j));
        }
    }
    // The median heuristic over the pairs that differ: on a noise-free signal most frames
    // are exactly at rest, the median of all pairs is 0, and ruptures' fallback (no scaling)
    // would make the kernel depend on the signal's unit (in OKAMI's pixels per frame a carry
    // stands out; in metres per second it does not, and no change point was found). With
    // any noise no pair is exactly equal and this is ruptures' median.
    all.retain(|&d| d > 0.0);
    all.sort_by(|a, b| a.total_cmp(b));
    let med = all.get(all.len() / 2).copied().unwrap_or(0.0);
    let gamma = if med > 0.0 { 1.0 / med } else { 1.0 };
    // Prefix sums of the Gram matrix: s[a][b] = Σ_{i<a, j<b} k(i, j).
    let w = n + 1;
    let mut s = vec![0.0; w * w];
    for i in 0..n {
        for j in 0..n {
            let k = (-gamma * d2(i, j)).exp();
            s[(i + 1) * w + j + 1] = k + s[i * w + j + 1] + s[(i + 1) * w + j] - s[i * w + j];
        }
    }
    let block = |a: usize, b: usize| s[b * w + b] - s[a * w + b] - s[b * w + a] + s[a * w + a];
    let cost = |a: usize, b: usize| (b - a) as f64 - block(a, b) / (b - a) as f64;
    let mut best = vec![f64::INFINITY; n + 1];
    let mut prev = vec![0usize; n + 1];
    best[0] = -penalty;
    for b in min_size..=n {
        for a in 0..=b - min_size {
            if a != 0 && a < min_size {
                continue;
            }
            if !best[a].is_finite() {
                continue;
            }
            let c = best[a] + cost(a, b) + penalty;
            if c < best[b] {
                best[b] = c;
                prev[b] = a;
            }
        }
    }
    let mut cps = vec![];
    let mut b = n;
    while b > 0 {
        let a = prev[b];
        if a > 0 {
            cps.push(a);
        }
        b = a;
    }
    cps.reverse();
    cps
}

/// Deterministic subsample of at most `k` points (evenly strided).
fn subsample(points: &[Point3<f64>], k: usize) -> Vec<Point3<f64>> {
    if points.len() <= k {
        return points.to_vec();
    }
    (0..k).map(|i| points[i * points.len() / k]).collect()
}

/// Keypoint tracks of demo object `object`: its first-frame cloud (subsampled to
/// [`TRACK_POINTS`]) carried by the tracked pose, `tracks[frame][point]`.
pub fn object_tracks(demo: &ObservedDemo, object: usize) -> Vec<Vec<Point3<f64>>> {
    let o = &demo.objects()[object];
    let pts = subsample(o.cloud(), TRACK_POINTS);
    let inv0: Isometry3<f64> = o.pose().inverse();
    demo.frames()
        .iter()
        .map(|f| {
            let m = f.objects()[object] * inv0;
            pts.iter().map(|p| m * p).collect()
        })
        .collect()
}

/// The reference object of a manipulation ending at `frame`: among the other objects, the one
/// with the most keypoints within [`OBJECT_CONTACT_DISTANCE`] of the manipulated object's
/// keypoints (ties and no contact: the nearest centroid).
pub fn reference_object(
    tracks: &[Vec<Vec<Point3<f64>>>],
    manipulated: usize,
    frame: usize,
) -> Option<usize> {
    let m = &tracks[manipulated][frame];
    if m.is_empty() {
        return None;
    }
    let cm = m
        .iter()
        .fold(nalgebra::Vector3::zeros(), |a, p| a + p.coords)
        / m.len() as f64;
    let mut best: Option<(usize, usize, f64)> = None;
    for (o, t) in tracks.iter().enumerate() {
        if o == manipulated || t[frame].is_empty() {
            continue;
        }
        let close = t[frame]
            .iter()
            .filter(|p| m.iter().any(|q| (*p - q).norm() < OBJECT_CONTACT_DISTANCE))
            .count();
        let c = t[frame]
            .iter()
            .fold(nalgebra::Vector3::zeros(), |a, p| a + p.coords)
            / t[frame].len() as f64;
        let dist = (c - cm).norm();
        let better = match best {
            None => true,
            Some((_, bc, bd)) => close > bc || (close == bc && dist < bd),
        };
        if better {
            best = Some((o, close, dist));
        }
    }
    best.map(|b| b.0)
}

/// Step types (OKAMI's `plan_inference`), plus `Idle` for a hand that does nothing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepKind {
    Reach,
    Manipulation,
    Release,
    Idle,
}

/// One hand's role in one segment (demo frames `start..=end`).
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    pub kind: StepKind,
    pub hand: Side,
    pub start: usize,
    pub end: usize,
    /// Reach: the object the hand goes to; manipulation: the object in contact; release: the
    /// object let go.
    pub object: Option<usize>,
    /// Manipulation: whether the object moved in the segment (else the hand only holds it).
    pub moved: bool,
    /// Manipulation of a moved object: the object it touches at the segment's end.
    pub reference: Option<usize>,
    /// Whether this arm moves in the step (OKAMI's "moving arm").
    pub moving: bool,
}

/// The segmentation both baselines start from.
#[derive(Debug, Clone, PartialEq)]
pub struct Segmentation {
    /// Segment boundaries (the keyframes): `0 = b_0 < b_1 < … < b_m = last frame`; segment
    /// `i` is `b_i..=b_{i+1}`.
    pub boundaries: Vec<usize>,
    /// Change points of the object speed signal.
    pub change_points: Vec<usize>,
    /// Objects that moved in the demonstration or are the reference of one that did (the
    /// task-relevant objects).
    pub relevant: Vec<bool>,
    /// Per side `[left, right]`, one step per segment.
    pub steps: [Vec<Step>; 2],
}

/// Speeds are central differences over this many frames (0.5 s at 30 Hz). Ours: the
/// perception model's object tracks jitter ~2.5 mm per frame and axis (7 mm, 0.5 s
/// Ornstein–Uhlenbeck), so frame-to-frame speeds (~13 cm/s of noise) would hide a carry.
pub const SPEED_WINDOW: usize = 15;
/// Contact runs of a hand with one object separated by at most this many frames are one
/// contact (OKAMI smooths its per-frame contact labels with a 5-frame majority filter).
pub const CONTACT_MERGE_GAP: usize = 5;
/// A hand is in contact with an object over a segment when at least this fraction of the
/// segment's frames are contact frames (OKAMI's per-segment contact vote; majority).
pub const CONTACT_VOTE: f64 = 0.5;
/// OKAMI moves the arm with the larger hand displacement in a segment; the other arm also
/// moves when its displacement is at least this fraction of the larger one (ours, for the
/// bimanual task, where both hands move together).
pub const BIMANUAL_RATIO: f64 = 0.5;
/// A hand whose palm moves less than this over a segment does not move its arm [m] (ours).
pub const MIN_HAND_DISPLACEMENT: f64 = 0.02;

/// Mean keypoint speed from central differences over [`SPEED_WINDOW`] frames [m/s].
pub fn smoothed_speed(tracks: &[Vec<Point3<f64>>], rate: f64) -> Vec<f64> {
    let n = tracks.len();
    let h = SPEED_WINDOW / 2;
    (0..n)
        .map(|k| {
            let (a, b) = (k.saturating_sub(h), (k + h).min(n - 1));
            if b == a {
                return 0.0;
            }
            let m = tracks[k].len().max(1) as f64;
            tracks[b]
                .iter()
                .zip(&tracks[a])
                .map(|(p, q)| (p - q).norm())
                .sum::<f64>()
                / m
                * rate
                / (b - a) as f64
        })
        .collect()
}

/// The palm centre of observed hand keypoints per frame (the project's convention, the mean
/// of the wrist and the four finger MCPs, which is where the robot's `palm_center` link sits
/// on its own hand; OKAMI's palm point is the mean of the MCPs alone, matched to a virtual palm
/// frame on the robot), the last detection repeated over dropped frames.
pub fn palm_points(demo: &ObservedDemo, side: Side) -> Vec<Option<Point3<f64>>> {
    let mut last = None;
    demo.frames()
        .iter()
        .map(|f| {
            if let Some(kp) = f.hand(side) {
                let c = [0, 5, 9, 13, 17]
                    .iter()
                    .fold(nalgebra::Vector3::zeros(), |a, &i| a + kp[i].coords)
                    / 5.0;
                last = Some(Point3::from(c));
            }
            last
        })
        .collect()
}

/// Per hand and frame, the contact object (contact events merged over gaps of at most
/// [`CONTACT_MERGE_GAP`] frames, task-relevant objects only).
fn contact_frames(demo: &ObservedDemo, relevant: &[bool]) -> [Vec<Option<usize>>; 2] {
    let n = demo.frames().len();
    let mut out = [vec![None; n], vec![None; n]];
    for (h, side) in [Side::Left, Side::Right].into_iter().enumerate() {
        let mut ev: Vec<(usize, usize, usize)> = demo
            .contacts()
            .iter()
            .filter(|c| c.hand == side)
            .filter_map(|c| {
                demo.object_index(&c.object)
                    .map(|o| (c.start, c.end.min(n - 1), o))
            })
            .filter(|e| relevant[e.2])
            .collect();
        ev.sort();
        let mut merged: Vec<(usize, usize, usize)> = vec![];
        for e in ev {
            match merged.last_mut() {
                Some(m) if m.2 == e.2 && e.0 <= m.1 + CONTACT_MERGE_GAP + 1 => m.1 = m.1.max(e.1),
                _ => merged.push(e),
            }
        }
        for (a, b, o) in merged {
            for f in out[h].iter_mut().take(b + 1).skip(a) {
                *f = Some(o);
            }
        }
    }
    out
}

/// Segments the demonstration: boundaries at the kernel change points of the smoothed object
/// speeds ([`kernel_change_points`]); each segment typed per hand as OKAMI's `plan_inference`
/// does (manipulation when the hand's contact vote passes, reach when it passes in the next
/// segment, release when no contact follows a manipulation, idle otherwise), with the moving
/// arm(s), the object in contact, whether it moved and its reference object.
pub fn segment(demo: &ObservedDemo) -> Segmentation {
    let n = demo.frames().len();
    let no = demo.objects().len();
    let tracks: Vec<Vec<Vec<Point3<f64>>>> = (0..no).map(|o| object_tracks(demo, o)).collect();
    let speeds: Vec<Vec<f64>> = tracks
        .iter()
        .map(|t| smoothed_speed(t, demo.rate()))
        .collect();
    let with_cloud: Vec<usize> = (0..no)
        .filter(|&o| !demo.objects()[o].cloud().is_empty())
        .collect();
    let signal: Vec<Vec<f64>> = (0..n)
        .map(|k| with_cloud.iter().map(|&o| speeds[o][k]).collect())
        .collect();
    let change_points = if n > 0 && !with_cloud.is_empty() {
        kernel_change_points(&signal, CPD_PENALTY, CPD_MIN_SIZE)
    } else {
        vec![]
    };
    let mean =
        |o: usize, a: usize, b: usize| speeds[o][a..=b].iter().sum::<f64>() / (b - a + 1) as f64;
    let mut bounds = vec![0];
    bounds.extend(
        change_points
            .iter()
            .copied()
            .filter(|&c| c > 0 && c < n.saturating_sub(1)),
    );
    bounds.push(n.saturating_sub(1));
    bounds.dedup();
    let segs: Vec<(usize, usize)> = bounds.windows(2).map(|w| (w[0], w[1])).collect();
    // Task-relevant objects (the VLM's list in OKAMI/ORION): those that moved in a segment and
    // their references.
    let mut relevant = vec![false; no];
    for &(a, b) in &segs {
        for &o in &with_cloud {
            if mean(o, a, b) > MOVING_SPEED {
                relevant[o] = true;
            }
        }
    }
    let movers: Vec<usize> = (0..no).filter(|&o| relevant[o]).collect();
    for &o in &movers {
        for &(a, b) in &segs {
            if mean(o, a, b) > MOVING_SPEED
                && let Some(r) = reference_object(&tracks, o, b)
            {
                relevant[r] = true;
            }
        }
    }
    let contact = contact_frames(demo, &relevant);
    let palms = [
        palm_points(demo, Side::Left),
        palm_points(demo, Side::Right),
    ];
    let vote = |h: usize, a: usize, b: usize| -> Option<usize> {
        let mut counts = vec![0usize; no];
        for f in contact[h][a..=b].iter().flatten() {
            counts[*f] += 1;
        }
        let (o, c) = counts
            .iter()
            .enumerate()
            .max_by_key(|(o, c)| (**c, std::cmp::Reverse(*o)))?;
        (*c > 0 && *c as f64 >= CONTACT_VOTE * (b - a + 1) as f64).then_some(o)
    };
    let disp = |h: usize, a: usize, b: usize| -> f64 {
        match (palms[h][a], palms[h][b]) {
            (Some(p), Some(q)) => (q - p).norm(),
            _ => 0.0,
        }
    };
    let mut steps: [Vec<Step>; 2] = [vec![], vec![]];
    for (i, &(a, b)) in segs.iter().enumerate() {
        let d = [disp(0, a, b), disp(1, a, b)];
        let big = d[0].max(d[1]);
        for (h, side) in [Side::Left, Side::Right].into_iter().enumerate() {
            let here = vote(h, a, b);
            let next = segs.get(i + 1).and_then(|&(c, e)| vote(h, c, e));
            let last_held = steps[h]
                .iter()
                .rev()
                .find(|s| s.kind == StepKind::Manipulation)
                .and_then(|s| s.object);
            let after_contact = steps[h]
                .last()
                .is_some_and(|s| matches!(s.kind, StepKind::Manipulation | StepKind::Release));
            let (kind, object) = match (here, next) {
                (Some(o), _) => (StepKind::Manipulation, Some(o)),
                (None, Some(o)) => (StepKind::Reach, Some(o)),
                (None, None) if after_contact => (StepKind::Release, last_held),
                _ => (StepKind::Idle, None),
            };
            let moved = kind == StepKind::Manipulation
                && object.is_some_and(|o| mean(o, a, b) > MOVING_SPEED);
            let reference = if moved {
                object.and_then(|o| reference_object(&tracks, o, b))
            } else {
                None
            };
            let moving = kind != StepKind::Idle
                && d[h] >= MIN_HAND_DISPLACEMENT
                && d[h] >= BIMANUAL_RATIO * big;
            steps[h].push(Step {
                kind,
                hand: side,
                start: a,
                end: b,
                object,
                moved,
                reference,
                moving,
            });
        }
    }
    Segmentation {
        boundaries: bounds,
        change_points,
        relevant,
        steps,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn change_points_found_on_a_synthetic_velocity_signal() {
        // Still, moving, still: a speed profile with two regime changes and a little jitter.
        let mut sig = vec![];
        for k in 0..120 {
            let base = if (40..80).contains(&k) { 0.3 } else { 0.0 };
            let jitter = 0.01 * ((k as f64 * 12.9898).sin() * 43758.5453).fract();
            sig.push(vec![base + jitter]);
        }
        let cps = kernel_change_points(&sig, CPD_PENALTY, CPD_MIN_SIZE);
        assert_eq!(cps.len(), 2, "{cps:?}");
        assert!(
            (cps[0] as i32 - 40).abs() <= 1 && (cps[1] as i32 - 80).abs() <= 1,
            "{cps:?}"
        );
    }

    #[test]
    fn change_points_found_on_a_noise_free_signal_at_rest_most_of_the_time() {
        // Noise-free perception: the object is exactly still except for a 0.3 m/s carry, so
        // most pairs of frames are equal and the median of all pairwise distances is 0.
        let sig: Vec<Vec<f64>> = (0..120)
            .map(|k| vec![if (70..90).contains(&k) { 0.3 } else { 0.0 }])
            .collect();
        let cps = kernel_change_points(&sig, CPD_PENALTY, CPD_MIN_SIZE);
        assert_eq!(cps, vec![70, 90]);
    }

    #[test]
    fn a_constant_signal_has_no_change_point() {
        let sig = vec![vec![0.1, 0.2]; 50];
        assert!(kernel_change_points(&sig, CPD_PENALTY, CPD_MIN_SIZE).is_empty());
    }

    #[test]
    fn reference_is_the_object_touched_at_the_end() {
        let blob = |c: [f64; 3]| -> Vec<Point3<f64>> {
            (0..8)
                .map(|i| {
                    Point3::new(
                        c[0] + 0.01 * (i % 2) as f64,
                        c[1] + 0.01 * (i / 4) as f64,
                        c[2],
                    )
                })
                .collect()
        };
        let tracks = vec![
            vec![blob([0.0, 0.0, 0.0])],
            vec![blob([0.03, 0.0, 0.0])],
            vec![blob([0.5, 0.0, 0.0])],
        ];
        assert_eq!(reference_object(&tracks, 0, 0), Some(1));
    }
}
