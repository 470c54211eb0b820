//! The human demonstrator's kinematic model: an upper body (pelvis, neck, head, shoulders,
//! elbows, wrists; each arm 7-DoF, solved analytically from the wrist pose and an elbow swivel
//! angle) and two hands with the 21 MANO-order keypoints driven by finger joint angles with
//! the human DIP–PIP coupling, scalable by hand size.
//!
//! Hand frame (both hands, the robot hand's convention so the two can be compared directly):
//! origin at the wrist keypoint, z towards the middle-finger MCP, x the palm normal (out of
//! the palm, towards what the hand holds), y = z × x (towards the index and thumb on the right
//! hand, towards the little finger on the left: the left hand is the right hand mirrored in y).
//!
//! Dimensions at scale 1 are an adult hand with wrist → middle fingertip 0.19 m. Phalanx
//! lengths follow the mean adult proportions of Buryanov & Kotiuk, "Proportions of hand
//! segments", Int. J. Morphol. 28(3), 2010 (rounded to the mm; the fingertip keypoint sits
//! 4 mm of pad beyond the distal bone); MCP and thumb-CMC positions are typical of the MANO
//! mean hand. DIP = 2/3 PIP is the coupling measured by Rijpkema & Girard (SIGGRAPH 1991).
//! Joint ranges are active ranges of motion (AAOS; Hume et al., J. Hand Surg. 1990).

use nalgebra::{Isometry3, Point3, Rotation3, Unit, Vector3};
use serde::{Deserialize, Serialize};

use crate::description::Side;

/// Hand keypoints per hand (MANO/MediaPipe order: 0 wrist, 1–4 thumb CMC, MCP, IP, tip, 5–8
/// index MCP, PIP, DIP, tip, 9–12 middle, 13–16 ring, 17–20 little).
pub const HAND_KEYPOINTS: usize = 21;
/// Fingertip keypoint indices, thumb to little finger.
pub const FINGERTIPS: [usize; 5] = [4, 8, 12, 16, 20];

/// Finger MCP positions in the right hand frame at scale 1 (index, middle, ring, little) [m].
const MCP: [[f64; 3]; 4] = [
    [0.0, 0.024, 0.093],
    [0.0, 0.0, 0.095],
    [0.0, -0.018, 0.088],
    [0.0, -0.035, 0.079],
];
/// Proximal, middle and distal (to the pad tip) phalanx lengths [m] (index … little).
const PHALANGES: [[f64; 3]; 4] = [
    [0.040, 0.022, 0.020],
    [0.045, 0.026, 0.021],
    [0.041, 0.026, 0.021],
    [0.033, 0.018, 0.020],
];
/// Rest spread of each finger about the palm normal [rad] (index … little).
const REST_SPREAD: [f64; 4] = [0.08, 0.0, -0.08, -0.16];
/// Thumb CMC position [m] and metacarpal, proximal, distal (to the pad tip) lengths [m].
const THUMB_CMC: [f64; 3] = [0.012, 0.022, 0.030];
const THUMB: [f64; 3] = [0.046, 0.031, 0.026];
/// The thumb flexes towards the palm and the little finger: its bending direction.
const THUMB_BEND: [f64; 3] = [1.0, -0.5, 0.0];
/// DIP flexion per unit PIP flexion (Rijpkema & Girard 1991).
pub const DIP_PIP_RATIO: f64 = 2.0 / 3.0;
/// Radius of a finger for touch tests [m] at scale 1 (a 16–18 mm wide adult finger).
pub const FINGER_RADIUS: f64 = 0.008;
/// Half the palm's thickness [m] at scale 1 (a 25–30 mm thick adult palm).
pub const PALM_HALF_THICKNESS: f64 = 0.013;

/// Active ranges of motion [rad].
pub mod range {
    /// Finger MCP flexion (negative = hyperextension).
    pub const MCP: [f64; 2] = [-0.35, 1.57];
    /// Finger MCP abduction about the palm normal, beyond the rest spread.
    pub const MCP_ABDUCTION: [f64; 2] = [-0.35, 0.35];
    /// Finger PIP flexion.
    pub const PIP: [f64; 2] = [0.0, 1.92];
    /// Thumb palmar abduction (out of the palm plane).
    pub const THUMB_ABDUCTION: [f64; 2] = [0.0, 1.05];
    /// Thumb metacarpal angle from the hand's z axis towards the index side, in the palm plane.
    pub const THUMB_RADIAL: [f64; 2] = [0.1, 1.2];
    /// Thumb MCP flexion.
    pub const THUMB_MCP: [f64; 2] = [0.0, 0.98];
    /// Thumb IP flexion.
    pub const THUMB_IP: [f64; 2] = [-0.17, 1.40];
    /// Elbow flexion (0 = straight).
    pub const ELBOW: [f64; 2] = [0.0, 2.6];
    /// Largest angle between the forearm and the hand's z axis (wrist flexion/deviation).
    pub const WRIST_BEND: f64 = 1.4;
}

/// One finger's joint angles [rad].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FingerPose {
    pub mcp: f64,
    pub abduction: f64,
    pub pip: f64,
}

/// The thumb's joint angles [rad].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ThumbPose {
    pub abduction: f64,
    pub radial: f64,
    pub mcp: f64,
    pub ip: f64,
}

/// A hand's joint angles (the DIPs follow the PIPs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HandPose {
    pub thumb: ThumbPose,
    /// Index, middle, ring, little.
    pub fingers: [FingerPose; 4],
}

impl HandPose {
    /// A relaxed open hand.
    pub fn open() -> Self {
        Self {
            thumb: ThumbPose {
                abduction: 0.25,
                radial: 0.75,
                mcp: 0.05,
                ip: 0.05,
            },
            fingers: [FingerPose {
                mcp: 0.05,
                abduction: 0.0,
                pip: 0.1,
            }; 4],
        }
    }

    /// Linear blend `(1 − s)·self + s·other`.
    pub fn lerp(&self, other: &HandPose, s: f64) -> HandPose {
        let l = |a: f64, b: f64| a + (b - a) * s;
        let mut out = *self;
        out.thumb = ThumbPose {
            abduction: l(self.thumb.abduction, other.thumb.abduction),
            radial: l(self.thumb.radial, other.thumb.radial),
            mcp: l(self.thumb.mcp, other.thumb.mcp),
            ip: l(self.thumb.ip, other.thumb.ip),
        };
        for (o, (a, b)) in out
            .fingers
            .iter_mut()
            .zip(self.fingers.iter().zip(&other.fingers))
        {
            *o = FingerPose {
                mcp: l(a.mcp, b.mcp),
                abduction: l(a.abduction, b.abduction),
                pip: l(a.pip, b.pip),
            };
        }
        out
    }

    /// Every angle inside its active range of motion.
    pub fn within_ranges(&self) -> bool {
        let inr = |v: f64, r: [f64; 2]| v >= r[0] - 1e-9 && v <= r[1] + 1e-9;
        inr(self.thumb.abduction, range::THUMB_ABDUCTION)
            && inr(self.thumb.radial, range::THUMB_RADIAL)
            && inr(self.thumb.mcp, range::THUMB_MCP)
            && inr(self.thumb.ip, range::THUMB_IP)
            && self.fingers.iter().all(|f| {
                inr(f.mcp, range::MCP)
                    && inr(f.abduction, range::MCP_ABDUCTION)
                    && inr(f.pip, range::PIP)
            })
    }
}

/// A hand of a given size (1 = the adult hand of the module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandModel {
    pub side: Side,
    pub scale: f64,
}

fn rotate(axis: &Vector3<f64>, angle: f64, v: &Vector3<f64>) -> Vector3<f64> {
    Rotation3::from_axis_angle(&Unit::new_normalize(*axis), angle) * v
}

impl HandModel {
    pub fn new(side: Side, scale: f64) -> Self {
        Self { side, scale }
    }

    /// The 21 keypoints in the hand frame.
    pub fn keypoints(&self, pose: &HandPose) -> [Point3<f64>; HAND_KEYPOINTS] {
        let s = self.scale;
        let mut k = [Point3::origin(); HAND_KEYPOINTS];
        // Thumb.
        let t = &pose.thumb;
        let cmc = Vector3::from(THUMB_CMC) * s;
        let m = Vector3::new(
            t.abduction.sin(),
            t.abduction.cos() * t.radial.sin(),
            t.abduction.cos() * t.radial.cos(),
        );
        let axis = m.cross(&Vector3::from(THUMB_BEND).normalize());
        let mcp = cmc + m * THUMB[0] * s;
        let ip = mcp + rotate(&axis, t.mcp, &m) * THUMB[1] * s;
        let tip = ip + rotate(&axis, t.mcp + t.ip, &m) * THUMB[2] * s;
        k[1] = cmc.into();
        k[2] = mcp.into();
        k[3] = ip.into();
        k[4] = tip.into();
        // Fingers.
        for (f, fp) in pose.fingers.iter().enumerate() {
            let base = Vector3::from(MCP[f]) * s;
            let d = rotate(&Vector3::x(), REST_SPREAD[f] + fp.abduction, &Vector3::z());
            let axis = d.cross(&Vector3::x());
            let dip_angle = DIP_PIP_RATIO * fp.pip;
            let [l1, l2, l3] = PHALANGES[f].map(|l| l * s);
            let pip = base + rotate(&axis, fp.mcp, &d) * l1;
            let dip = pip + rotate(&axis, fp.mcp + fp.pip, &d) * l2;
            let tip = dip + rotate(&axis, fp.mcp + fp.pip + dip_angle, &d) * l3;
            let i = 5 + 4 * f;
            k[i] = base.into();
            k[i + 1] = pip.into();
            k[i + 2] = dip.into();
            k[i + 3] = tip.into();
        }
        if self.side == Side::Left {
            for p in &mut k {
                p.y = -p.y;
            }
        }
        k
    }

    /// The keypoints in the world, for the hand frame at `world_t_hand`.
    pub fn world_keypoints(
        &self,
        world_t_hand: &Isometry3<f64>,
        pose: &HandPose,
    ) -> [Point3<f64>; HAND_KEYPOINTS] {
        self.keypoints(pose).map(|p| world_t_hand * p)
    }

    /// The bones as keypoint index pairs (parent, child), 20 of them.
    pub fn bones() -> [(usize, usize); 20] {
        let mut b = [(0, 0); 20];
        for f in 0..5 {
            let first = 1 + 4 * f;
            b[4 * f] = (0, first);
            for j in 0..3 {
                b[4 * f + 1 + j] = (first + j, first + j + 1);
            }
        }
        b
    }

    /// Points along one digit's bones (0 thumb … 4 little), `per_bone` per bone, for touch
    /// tests against an object.
    pub fn digit_samples(
        &self,
        keypoints: &[Point3<f64>; HAND_KEYPOINTS],
        digit: usize,
        per_bone: usize,
    ) -> Vec<Point3<f64>> {
        let first = 1 + 4 * digit;
        let mut out = vec![];
        for j in 0..3 {
            let (a, b) = (keypoints[first + j], keypoints[first + j + 1]);
            for i in 1..=per_bone {
                out.push(a + (b - a) * (i as f64 / per_bone as f64));
            }
        }
        out
    }

    /// Palm centre in the hand frame: mean of the wrist and the four finger MCPs (the
    /// project's convention).
    pub fn palm_centre(&self, keypoints: &[Point3<f64>; HAND_KEYPOINTS]) -> Point3<f64> {
        let sum = [0, 5, 9, 13, 17]
            .iter()
            .fold(Vector3::zeros(), |a, &i| a + keypoints[i].coords);
        Point3::from(sum / 5.0)
    }
}

/// Upper-body dimensions [m].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BodyDims {
    /// Acromion → elbow.
    pub upper_arm: f64,
    /// Elbow → wrist.
    pub forearm: f64,
    /// Half the distance between the shoulder joints.
    pub shoulder_half_width: f64,
    /// Pelvis → shoulder line (the trunk rotates about the pelvis when leaning).
    pub trunk: f64,
}

/// Body keypoint names, in order.
pub const BODY_KEYPOINTS: [&str; 9] = [
    "pelvis",
    "neck",
    "head",
    "left_shoulder",
    "left_elbow",
    "left_wrist",
    "right_shoulder",
    "right_elbow",
    "right_wrist",
];

/// Index of a side's shoulder in [`BODY_KEYPOINTS`] (elbow and wrist follow).
pub fn shoulder_index(side: Side) -> usize {
    match side {
        Side::Left => 3,
        Side::Right => 6,
    }
}

/// The elbow for a shoulder and wrist, on the circle of possible elbows, at `swivel` [rad]
/// from the lowest point of that circle (positive = away from the body on either side).
/// `None` when the wrist is out of reach.
pub fn elbow_position(
    side: Side,
    shoulder: &Point3<f64>,
    wrist: &Point3<f64>,
    dims: &BodyDims,
    swivel: f64,
) -> Option<Point3<f64>> {
    let sw = wrist - shoulder;
    let d = sw.norm();
    let (a, b) = (dims.upper_arm, dims.forearm);
    if d >= a + b || d <= (a - b).abs() || d < 1e-9 {
        return None;
    }
    let n = sw / d;
    let along = (a * a - b * b + d * d) / (2.0 * d);
    let r = (a * a - along * along).max(0.0).sqrt();
    let down = -Vector3::z();
    let u = (down - n * n.dot(&down))
        .try_normalize(1e-9)
        .unwrap_or_else(Vector3::x);
    let v = n.cross(&u);
    // v points to the body's left for a forward-reaching arm; outward is +v on the left side.
    let sign = match side {
        Side::Left => 1.0,
        Side::Right => -1.0,
    };
    let c = shoulder + n * along;
    Some(c + (u * swivel.cos() + v * (sign * swivel.sin())) * r)
}

/// Elbow flexion [rad] (0 = straight arm).
pub fn elbow_flexion(shoulder: &Point3<f64>, elbow: &Point3<f64>, wrist: &Point3<f64>) -> f64 {
    let u = shoulder - elbow;
    let f = wrist - elbow;
    std::f64::consts::PI - u.angle(&f)
}

/// Angle between the forearm and the hand's z axis [rad] (wrist flexion and deviation).
pub fn wrist_bend(elbow: &Point3<f64>, world_t_hand: &Isometry3<f64>) -> f64 {
    let forearm = world_t_hand.translation.vector - elbow.coords;
    forearm.angle(&(world_t_hand.rotation * Vector3::z()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dims() -> BodyDims {
        BodyDims {
            upper_arm: 0.31,
            forearm: 0.26,
            shoulder_half_width: 0.19,
            trunk: 0.5,
        }
    }

    #[test]
    fn bone_lengths_do_not_depend_on_the_joint_angles() {
        let h = HandModel::new(Side::Right, 1.0);
        let mut closed = HandPose::open();
        for f in &mut closed.fingers {
            f.mcp = 1.2;
            f.pip = 1.5;
            f.abduction = 0.2;
        }
        closed.thumb.mcp = 0.8;
        closed.thumb.ip = 1.0;
        let (a, b) = (h.keypoints(&HandPose::open()), h.keypoints(&closed));
        for (i, j) in HandModel::bones() {
            let la = (a[j] - a[i]).norm();
            let lb = (b[j] - b[i]).norm();
            assert!((la - lb).abs() < 1e-12, "bone {i}-{j}: {la} vs {lb}");
        }
        // The open hand's middle fingertip is 0.19 m from the wrist, the scale doubles it.
        let tip = a[12].coords.norm();
        assert!((tip - 0.19).abs() < 0.005, "{tip}");
        let big = HandModel::new(Side::Right, 1.2).keypoints(&HandPose::open());
        assert!((big[12].coords.norm() - 1.2 * tip).abs() < 1e-12);
    }

    #[test]
    fn flexion_curls_towards_the_palm_and_the_left_hand_mirrors_the_right() {
        let r = HandModel::new(Side::Right, 1.0);
        let mut pose = HandPose::open();
        pose.fingers[0].mcp = 1.0;
        let k = r.keypoints(&pose);
        assert!(
            k[8].x > 0.03,
            "index tip towards the palm normal: {:?}",
            k[8]
        );
        assert!(k[4].y > 0.03, "right thumb on the +y side: {:?}", k[4]);
        let l = HandModel::new(Side::Left, 1.0).keypoints(&pose);
        for (a, b) in k.iter().zip(&l) {
            assert_eq!((a.x, -a.y, a.z), (b.x, b.y, b.z));
        }
        // DIP follows PIP by 2/3.
        pose.fingers[1].pip = 0.9;
        let k = r.keypoints(&pose);
        let (p, d, t) = (k[10] - k[9], k[11] - k[10], k[12] - k[11]);
        assert!((p.angle(&d) - 0.9).abs() < 1e-9);
        assert!((d.angle(&t) - 0.6).abs() < 1e-9);
    }

    #[test]
    fn elbow_keeps_the_arm_lengths_and_swivels_outwards() {
        let d = dims();
        for side in [Side::Left, Side::Right] {
            let y = if side == Side::Left { 0.19 } else { -0.19 };
            let s = Point3::new(0.0, y, 0.35);
            let w = Point3::new(0.35, y, 0.10);
            let e0 = elbow_position(side, &s, &w, &d, 0.0).unwrap();
            let e1 = elbow_position(side, &s, &w, &d, 0.5).unwrap();
            for e in [e0, e1] {
                assert!(((e - s).norm() - 0.31).abs() < 1e-12);
                assert!(((w - e).norm() - 0.26).abs() < 1e-12);
            }
            // Swivel 0 hangs the elbow lowest; positive swivel moves it away from the body.
            assert!(e0.z < e1.z);
            assert!((e1.y - e0.y) * y > 0.0, "{side:?}: {e0:?} → {e1:?}");
            let flex = elbow_flexion(&s, &e0, &w);
            assert!(flex > 0.0 && flex < range::ELBOW[1]);
        }
        assert!(
            elbow_position(
                Side::Right,
                &Point3::origin(),
                &Point3::new(0.6, 0.0, 0.0),
                &d,
                0.0
            )
            .is_none()
        );
    }
}
