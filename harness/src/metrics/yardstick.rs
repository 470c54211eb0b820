//! The arm metrics' yardstick, which no method or variant can change: the true human
//! demonstration mapped onto the robot by one fixed map ([`ArmMap::from_bodies`]: each human
//! shoulder onto the robot's, offsets scaled by the arm-length ratio, built from the true
//! demonstration's body keypoints). The matched points are shoulder, elbow, wrist and palm
//! centre ([`ArmPoints`]); the end-effector orientation is the human hand frame, which shares
//! the robot hand base's axis convention and needs no map. docs/harness.md, "Metrics", gives
//! the paper's sentence beside each definition.

use baselines::human_map::ArmMap;
use nalgebra::{Point3, Vector3};
use scenes::description::Side;
use scenes::human::{HAND_KEYPOINTS, shoulder_index};
use scenes::robot::RobotModel;
use tasks::demo::{DemoFrame, HumanDemo, hand_index};

/// Shoulder, elbow, wrist and palm-centre positions of one arm [m]: the points MPJPE matches.
/// On the robot they are the origins of the `shoulder`, `elbow`, `wrist` and `palm_center`
/// links; on the human the body keypoints of shoulder, elbow and wrist and the palm centre of
/// the hand keypoints ([`palm_centre`]).
pub type ArmPoints = [Point3<f64>; 4];

/// The smallest sine of the angle between upper arm and forearm at which the arm plane
/// (through shoulder, elbow and wrist) counts as defined: below it (an arm within ~2.9° of
/// straight) the plane's normal is dominated by keypoint noise, and the sample is skipped.
pub const MIN_PLANE_SINE: f64 = 0.05;

/// The palm centre of 21 MANO-order hand keypoints: the mean of the wrist and the four finger
/// bases (index, middle, ring, little MCP), the human counterpart of the robot's
/// `palm_center` link. `None` unless there are 21 keypoints.
pub fn palm_centre(kp: &[Point3<f64>]) -> Option<Point3<f64>> {
    if kp.len() != HAND_KEYPOINTS {
        return None;
    }
    let sum = [0, 5, 9, 13, 17]
        .iter()
        .fold(Vector3::zeros(), |a, &i| a + kp[i].coords);
    Some(Point3::from(sum / 5.0))
}

/// The map of the true demonstration (see the module doc).
pub fn true_arm_map(demo: &HumanDemo, robot: &RobotModel) -> Option<ArmMap> {
    ArmMap::from_bodies(demo.frames.iter().map(|f| f.body.as_slice()), robot)
}

/// The human's arm points of one demonstration frame, mapped onto the robot; `None` if the
/// frame lacks the body or hand keypoints.
pub fn human_points(frame: &DemoFrame, map: &ArmMap, side: Side) -> Option<ArmPoints> {
    let s = shoulder_index(side);
    let body = frame.body.get(s..s + 3)?;
    let palm = palm_centre(&frame.hands[hand_index(side)])?;
    Some([
        map.point(side, &body[0]),
        map.point(side, &body[1]),
        map.point(side, &body[2]),
        map.point(side, &palm),
    ])
}

/// The unit normal of the arm plane through shoulder `s`, elbow `e` and wrist `w`, oriented
/// as `(e − s) × (w − e)`; `None` when the arm is straighter than [`MIN_PLANE_SINE`] allows.
pub fn arm_plane_normal(s: &Point3<f64>, e: &Point3<f64>, w: &Point3<f64>) -> Option<Vector3<f64>> {
    let (a, b) = (e - s, w - e);
    let c = a.cross(&b);
    let scale = a.norm() * b.norm();
    (scale > 0.0 && c.norm() >= MIN_PLANE_SINE * scale).then(|| c / c.norm())
}

/// The elbow-plane angle between two arms [rad], in [0, π]: the angle between their oriented
/// arm-plane normals ([`arm_plane_normal`]). An elbow swung about the shoulder–wrist line by α
/// gives α; an elbow flipped to the other side of that line gives π. `None` if either arm is
/// straight.
pub fn elbow_plane_angle(a: &ArmPoints, b: &ArmPoints) -> Option<f64> {
    let na = arm_plane_normal(&a[0], &a[1], &a[2])?;
    let nb = arm_plane_normal(&b[0], &b[1], &b[2])?;
    Some(na.cross(&nb).norm().atan2(na.dot(&nb)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Unit};

    fn pt(x: f64, y: f64, z: f64) -> Point3<f64> {
        Point3::new(x, y, z)
    }

    #[test]
    fn palm_centre_is_the_mean_of_wrist_and_finger_bases() {
        let mut kp = vec![pt(9.0, 9.0, 9.0); HAND_KEYPOINTS];
        for (k, i) in [0, 5, 9, 13, 17].into_iter().enumerate() {
            kp[i] = pt(k as f64, 0.0, 1.0);
        }
        assert_eq!(palm_centre(&kp), Some(pt(2.0, 0.0, 1.0)));
        assert_eq!(palm_centre(&kp[..20]), None);
    }

    #[test]
    fn elbow_plane_angle_of_a_swung_and_a_flipped_elbow() {
        let (s, w) = (pt(0.0, 0.0, 0.0), pt(0.5, 0.0, 0.0));
        let arm = [s, pt(0.25, 0.0, -0.1), w, w];
        assert_eq!(elbow_plane_angle(&arm, &arm), Some(0.0));
        // Swing the elbow about the shoulder–wrist line by 0.4 rad: the planes are 0.4 apart.
        let axis = Unit::new_normalize(w - s);
        let swung = Rotation3::from_axis_angle(&axis, 0.4) * arm[1];
        let got = elbow_plane_angle(&arm, &[s, swung, w, w]).unwrap();
        assert!((got - 0.4).abs() < 1e-12, "{got}");
        // The elbow on the other side of the line: π.
        let flipped = [s, pt(0.25, 0.0, 0.1), w, w];
        let got = elbow_plane_angle(&arm, &flipped).unwrap();
        assert!((got - std::f64::consts::PI).abs() < 1e-12, "{got}");
        // A straight arm has no plane.
        let straight = [s, pt(0.25, 0.0, 0.0), w, w];
        assert_eq!(elbow_plane_angle(&arm, &straight), None);
    }
}
