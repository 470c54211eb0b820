//! Temporal segmentation of an observed demonstration, shared by the OKAMI-style and
//! ORION-style baselines: tracked object keypoints ([`object_tracks`]), their speed signal,
//! kernel change-point detection on it ([`kernel_change_points`]), and steps from hand–object
//! contact edges ([`contact_steps`]: reach / manipulation / release per hand, with the
//! manipulated and reference objects).
//!
//! Sources: OKAMI's `tap_segmentation.py` and ORION's appendix B both detect changes in the
//! velocity statistics of tracked object points with ruptures' `KernelCPD` (RBF kernel,
//! `min_size` 2, penalty 10) on standardised signals; OKAMI's `plan_inference` types segments
//! from hand–object contact (reach before a contact, manipulation during it, release after)
//! and picks the manipulated object by its track speed and the reference object by
//! object–object proximity at the segment's end.
//!
//! Adaptations (what the simulated observations allow): keypoint tracks are the first-frame
//! object cloud carried by the tracked object pose (the TAP model's role); the signal has one
//! channel per object (its mean keypoint speed) instead of OKAMI's K-means clusters of tracks;
//! the RBF bandwidth is the median heuristic of ruptures' `CostRbf` on the standardised signal;
//! contact comes from the perception model's contact events (fingertip–surface distance below
//! δ) instead of OKAMI's hand/object point counts; speeds and distances are in metres instead
//! of pixels (thresholds [`MOVING_SPEED`], [`OBJECT_CONTACT_DISTANCE`]).

use nalgebra::{Isometry3, Point3};
use scenes::description::Side;
use tasks::perception::ObservedDemo;

/// ruptures `KernelCPD` penalty used by OKAMI (`pen=10`).
pub const CPD_PENALTY: f64 = 10.0;
/// ruptures `KernelCPD` minimum segment length used by OKAMI (`min_size=2`) [frames].
pub const CPD_MIN_SIZE: usize = 2;
/// Mean keypoint speed above which an object counts as moved in a step [m/s] (OKAMI: 0.8
/// px/frame; ≈ 0.8 px × 0.6 m / 910 px × 30 Hz ≈ 1.6 cm/s at the head camera's range,
/// rounded up to 2 cm/s to stay above the 7 mm, 0.5 s tracking noise).
pub const MOVING_SPEED: f64 = 0.02;
/// Two objects touch when a keypoint of one is this close to the other's keypoints [m]
/// (OKAMI: > 600 points of one cloud within 5 cm of the other).
pub const OBJECT_CONTACT_DISTANCE: f64 = 0.05;
/// Keypoints kept per object track (a deterministic subsample of its first-frame cloud).
pub const TRACK_POINTS: usize = 64;

/// Kernel change-point detection with an RBF kernel: the segmentation minimising the sum of
/// within-segment kernel costs plus `penalty` per change point, every segment at least
/// `min_size` long (exact dynamic programme, as ruptures' `KernelCPD.predict(pen=…)`). Channels
/// are standardised first. Returns the change points (first frame of each new segment).
pub fn kernel_change_points(signal: &[Vec<f64>], penalty: f64, min_size: usize) -> Vec<usize> {
    let n = signal.len();
    if n < 2 * min_size.max(1) {
        return vec![];
    }
    let d = signal[0].len();
    let mut z: Vec<Vec<f64>> = signal.to_vec();
    for c in 0..d {
        let m = signal.iter().map(|s| s[c]).sum::<f64>() / n as f64;
        let v = signal.iter().map(|s| (s[c] - m).powi(2)).sum::<f64>() / n as f64;
        let sd = v.sqrt();
        for row in z.iter_mut() {
            row[c] = if sd > 1e-12 { (row[c] - m) / sd } else { 0.0 };
        }
    }
    let d2 =
        |i: usize, j: usize| -> f64 { z[i].iter().zip(&z[j]).map(|(a, b)| (a - b).powi(2)).sum() };
    let mut all: Vec<f64> = Vec::with_capacity(n * (n - 1) / 2);
    for i in 0..n {
        for j in i + 1..n {
            all.push(d2(i, j));
        }
    }
    all.sort_by(|a, b| a.total_cmp(b));
    let med = all[all.len() / 2];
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

/// Mean keypoint speed per frame [m/s] (frame 0 repeats frame 1's).
pub fn track_speed(tracks: &[Vec<Point3<f64>>], rate: f64) -> Vec<f64> {
    let n = tracks.len();
    let mut v: Vec<f64> = (1..n)
        .map(|k| {
            let m = tracks[k].len().max(1) as f64;
            tracks[k]
                .iter()
                .zip(&tracks[k - 1])
                .map(|(a, b)| (a - b).norm())
                .sum::<f64>()
                / m
                * rate
        })
        .collect();
    if let Some(&f) = v.first() {
        v.insert(0, f);
    }
    v
}

/// The speed signal of every object with a cloud, one channel per object, `[frame][object]`.
pub fn speed_signal(demo: &ObservedDemo) -> Vec<Vec<f64>> {
    let n = demo.frames().len();
    let chans: Vec<Vec<f64>> = (0..demo.objects().len())
        .filter(|&o| !demo.objects()[o].cloud().is_empty())
        .map(|o| track_speed(&object_tracks(demo, o), demo.rate()))
        .collect();
    (0..n)
        .map(|k| chans.iter().map(|c| c[k]).collect())
        .collect()
}

/// Step types (OKAMI's `plan_inference`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepKind {
    Reach,
    Manipulation,
    Release,
}

/// One step of one hand over demo frames `start..=end`.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    pub kind: StepKind,
    pub hand: Side,
    pub start: usize,
    pub end: usize,
    /// Reach: the object the hand goes to; manipulation: the manipulated object (the contact's
    /// object when it moved, else `None`); release: the object let go.
    pub object: Option<usize>,
    /// Manipulation: the object the manipulated one touches at the step's end (its reference).
    pub reference: Option<usize>,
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

/// Reach / manipulation / release steps per hand from the demo's contact events: for each
/// contact of a hand (in time order), a reach from the hand's previous step end (or frame 0)
/// to the contact start, the manipulation over the contact, and a release from its end to the
/// hand's next contact (or the last frame). Steps come sorted by start frame, then hand.
pub fn contact_steps(demo: &ObservedDemo) -> Vec<Step> {
    let n = demo.frames().len();
    if n == 0 {
        return vec![];
    }
    let tracks: Vec<Vec<Vec<Point3<f64>>>> = (0..demo.objects().len())
        .map(|o| object_tracks(demo, o))
        .collect();
    let mut steps = vec![];
    for side in [Side::Left, Side::Right] {
        let mut ev: Vec<_> = demo.contacts().iter().filter(|c| c.hand == side).collect();
        ev.sort_by_key(|c| c.start);
        let mut from = 0;
        for (k, c) in ev.iter().enumerate() {
            let obj = demo.object_index(&c.object);
            let end = c.end.min(n - 1);
            steps.push(Step {
                kind: StepKind::Reach,
                hand: side,
                start: from,
                end: c.start,
                object: obj,
                reference: None,
            });
            let moved = obj.filter(|&o| {
                let sp = track_speed(&tracks[o][c.start..=end], demo.rate());
                sp.iter().sum::<f64>() / sp.len().max(1) as f64 > MOVING_SPEED
            });
            steps.push(Step {
                kind: StepKind::Manipulation,
                hand: side,
                start: c.start,
                end,
                object: moved,
                reference: moved.and_then(|o| reference_object(&tracks, o, end)),
            });
            let next = ev.get(k + 1).map(|c| c.start).unwrap_or(n - 1);
            steps.push(Step {
                kind: StepKind::Release,
                hand: side,
                start: end,
                end: next.max(end),
                object: obj,
                reference: None,
            });
            from = next.max(end);
        }
    }
    steps.sort_by_key(|s| (s.start, s.hand == Side::Right));
    steps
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
