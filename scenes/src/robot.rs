//! The robot as the rest of the project sees it: a [`KinematicModel`] plus named chains (each
//! arm's joints, each hand's actuators, shoulder/elbow/wrist points for the arm-plane term,
//! palm centre and fingertips), resolved from link and joint names.
//!
//! Names default to the project's URDF; a user with another dual-arm robot supplies a
//! [`RobotNames`] for theirs.

use crate::description::{DEFAULT_URDF, FINGERS, Side};
use crate::kinematics::{JointDrive, KinematicModel, KinematicsError};
use nalgebra::{Isometry3, Vector3};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Link and joint names of one arm with its hand.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SideNames {
    /// Arm joints, shoulder to wrist.
    pub arm_joints: Vec<String>,
    /// Hand actuators (independent hand joints), in the project's order:
    /// thumb yaw, thumb pitch, index, middle, ring, pinky.
    pub hand_actuators: Vec<String>,
    /// Links whose origins are the shoulder, elbow and wrist points (arm-plane term, MPJPE).
    pub shoulder: String,
    pub elbow: String,
    pub wrist: String,
    /// Flange (last arm link) and hand base links.
    pub flange: String,
    pub hand_base: String,
    /// Palm centre frame.
    pub palm_center: String,
    /// Fingertip frames: thumb, index, middle, ring, pinky.
    pub fingertips: Vec<String>,
}

/// Names of both sides.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotNames {
    pub left: SideNames,
    pub right: SideNames,
}

impl RobotNames {
    /// Names used by the project's URDF.
    pub fn project_default() -> Self {
        let side = |s: Side| {
            let p = s.prefix();
            let mut hand = vec![
                format!("{p}_thumb_proximal_yaw_joint"),
                format!("{p}_thumb_proximal_pitch_joint"),
            ];
            hand.extend(FINGERS.iter().map(|f| format!("{p}_{f}_proximal_joint")));
            let mut tips = vec![format!("{p}_thumb_tip")];
            tips.extend(FINGERS.iter().map(|f| format!("{p}_{f}_tip")));
            SideNames {
                arm_joints: (1..=6).map(|i| format!("{p}_joint{i}")).collect(),
                hand_actuators: hand,
                shoulder: format!("{p}_link2"),
                elbow: format!("{p}_link3"),
                wrist: format!("{p}_link5"),
                flange: format!("{p}_link6"),
                hand_base: format!("{p}_hand_base"),
                palm_center: format!("{p}_palm_center"),
                fingertips: tips,
            }
        };
        Self {
            left: side(Side::Left),
            right: side(Side::Right),
        }
    }
}

/// Resolved indices of one side.
#[derive(Debug, Clone, PartialEq)]
pub struct SideChain {
    pub side: Side,
    /// Configuration indices of the arm joints.
    pub arm_dofs: Vec<usize>,
    /// Configuration indices of the hand actuators.
    pub hand_dofs: Vec<usize>,
    pub shoulder: usize,
    pub elbow: usize,
    pub wrist: usize,
    pub flange: usize,
    pub hand_base: usize,
    pub palm_center: usize,
    /// Thumb, index, middle, ring, pinky tip links.
    pub fingertips: Vec<usize>,
}

/// What a configuration index drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DofGroup {
    Arm(Side),
    Hand(Side),
    Other,
}

/// A robot model with named chains.
#[derive(Debug, Clone)]
pub struct RobotModel {
    pub kinematics: KinematicModel,
    pub names: RobotNames,
    pub left: SideChain,
    pub right: SideChain,
    /// The URDF text the model was built from (kept for provenance and recording; the world
    /// builds its bodies from `kinematics`, which was parsed from this text).
    pub urdf: Arc<str>,
}

/// A name in [`RobotNames`] that the URDF does not define.
#[derive(Debug, thiserror::Error)]
pub enum RobotModelError {
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    #[error("{source_name}: robot names: {what} '{name}' is not {expected} in the URDF")]
    Name {
        source_name: String,
        what: String,
        name: String,
        expected: &'static str,
    },
}

impl RobotModel {
    /// The project's dual RM65-B + Inspire robot.
    pub fn project_default() -> Self {
        Self::from_urdf(
            DEFAULT_URDF,
            "scenes/robots/realman_dual_inspire.urdf",
            RobotNames::project_default(),
        )
        .expect("the committed URDF is valid (tested)")
    }

    /// Any URDF with the given names.
    pub fn from_urdf(
        urdf: &str,
        source_name: &str,
        names: RobotNames,
    ) -> Result<Self, RobotModelError> {
        let kin = KinematicModel::from_urdf_str(urdf, source_name)?;
        let resolve = |s: Side, n: &SideNames| -> Result<SideChain, RobotModelError> {
            let link = |what: &str, name: &str| {
                kin.link_id(name).ok_or_else(|| RobotModelError::Name {
                    source_name: source_name.to_string(),
                    what: format!("{} {what}", s.prefix()),
                    name: name.to_string(),
                    expected: "a link",
                })
            };
            let dof = |what: &str, name: &str| {
                kin.dof_of(name).ok_or_else(|| RobotModelError::Name {
                    source_name: source_name.to_string(),
                    what: format!("{} {what}", s.prefix()),
                    name: name.to_string(),
                    expected: "an independent movable joint",
                })
            };
            Ok(SideChain {
                side: s,
                arm_dofs: n
                    .arm_joints
                    .iter()
                    .map(|j| dof("arm joint", j))
                    .collect::<Result<_, _>>()?,
                hand_dofs: n
                    .hand_actuators
                    .iter()
                    .map(|j| dof("hand actuator", j))
                    .collect::<Result<_, _>>()?,
                shoulder: link("shoulder", &n.shoulder)?,
                elbow: link("elbow", &n.elbow)?,
                wrist: link("wrist", &n.wrist)?,
                flange: link("flange", &n.flange)?,
                hand_base: link("hand base", &n.hand_base)?,
                palm_center: link("palm centre", &n.palm_center)?,
                fingertips: n
                    .fingertips
                    .iter()
                    .map(|t| link("fingertip", t))
                    .collect::<Result<_, _>>()?,
            })
        };
        let left = resolve(Side::Left, &names.left)?;
        let right = resolve(Side::Right, &names.right)?;
        Ok(Self {
            kinematics: kin,
            names,
            left,
            right,
            urdf: Arc::from(urdf),
        })
    }

    pub fn side(&self, s: Side) -> &SideChain {
        match s {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }

    pub fn ndof(&self) -> usize {
        self.kinematics.ndof()
    }

    /// What configuration index `dof` drives.
    pub fn dof_group(&self, dof: usize) -> DofGroup {
        for s in Side::BOTH {
            let c = self.side(s);
            if c.arm_dofs.contains(&dof) {
                return DofGroup::Arm(s);
            }
            if c.hand_dofs.contains(&dof) {
                return DofGroup::Hand(s);
            }
        }
        DofGroup::Other
    }

    /// The group of a joint (mimic joints belong to their source's group).
    pub fn joint_group(&self, joint: usize) -> DofGroup {
        match self.kinematics.joints()[joint].drive {
            JointDrive::Fixed => DofGroup::Other,
            JointDrive::Dof(d) | JointDrive::Mimic { dof: d, .. } => self.dof_group(d),
        }
    }

    /// A configuration with every joint at 0 clamped into its limits.
    pub fn zero_configuration(&self) -> Vec<f64> {
        let (lo, hi) = self.kinematics.dof_limits();
        lo.iter()
            .zip(&hi)
            .map(|(l, h)| 0.0f64.clamp(*l, *h))
            .collect()
    }

    /// A start pose with elbows out and the open hands above the table front, palms down. Used as the default initial configuration.
    pub fn home_configuration(&self) -> Vec<f64> {
        let mut q = self.zero_configuration();
        for s in Side::BOTH {
            let c = self.side(s);
            let arm = HOME_ARM;
            for (k, &d) in c.arm_dofs.iter().enumerate() {
                q[d] = arm[k]
                    * if k == 0 || k == 3 || k == 5 {
                        s.sign()
                    } else {
                        1.0
                    };
            }
        }
        q
    }

    /// World pose of a link at configuration `q`.
    pub fn link_pose(&self, q: &[f64], link: usize) -> Isometry3<f64> {
        self.kinematics.fk(q)[link]
    }

    /// World position of a link origin at `q`.
    pub fn link_position(&self, q: &[f64], link: usize) -> Vector3<f64> {
        self.link_pose(q, link).translation.vector
    }
}

/// Home arm joint angles [rad] for the left arm (the right arm mirrors joints 1, 4 and 6):
/// among the IK solutions found from many seeds that put the palm centre at (0.38, ±0.18,
/// 0.18) m facing down with the fingers forward, the one whose closest joint is farthest from
/// its limit (joint 5, 0.19 rad from it: this arm's table-front poses are near its limits),
/// taken in its wrist-flipped form (q4 + π, −q5, q6 + π: the same hand pose, checked by a
/// test) so joint 4 starts 2.5 rad from its limits instead of 0.55 rad: from the unflipped
/// form, carrying motions drove joint 4 into its limit.
const HOME_ARM: [f64; 6] = [-2.62, 1.637, 2.051, 0.593, -2.039, 1.081];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_names_resolve() {
        let r = RobotModel::project_default();
        assert_eq!(r.left.arm_dofs.len(), 6);
        assert_eq!(r.right.hand_dofs.len(), 6);
        assert_eq!(r.left.fingertips.len(), 5);
        let mut all: Vec<usize> = [&r.left, &r.right]
            .iter()
            .flat_map(|c| c.arm_dofs.iter().chain(&c.hand_dofs).copied())
            .collect();
        all.sort();
        assert_eq!(
            all,
            (0..24).collect::<Vec<_>>(),
            "every dof belongs to exactly one chain"
        );
    }

    /// The home pose: palms 0.18 m above the table front at y = ±0.18 m, facing down, and
    /// joint 4 in its wrist-flipped form, far from its limits.
    #[test]
    fn home_puts_the_palms_down_at_the_table_front() {
        let r = RobotModel::project_default();
        let q = r.home_configuration();
        let (lo, hi) = r.kinematics.dof_limits();
        for s in Side::BOTH {
            let c = r.side(s);
            let p = r.link_pose(&q, c.palm_center);
            let want = Vector3::new(0.38, 0.18 * s.sign(), 0.18);
            assert!(
                (p.translation.vector - want).norm() < 0.01,
                "{s:?} palm at {p}"
            );
            let normal = p.rotation * Vector3::x();
            assert!(normal.z < -0.9, "{s:?} palm normal {normal}");
            let j4 = c.arm_dofs[3];
            assert!(q[j4] - lo[j4] > 2.0 && hi[j4] - q[j4] > 2.0);
        }
    }

    #[test]
    fn unknown_name_is_reported() {
        let mut n = RobotNames::project_default();
        n.left.elbow = "nope".into();
        let e = RobotModel::from_urdf(DEFAULT_URDF, "x.urdf", n)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("x.urdf") && e.contains("left elbow") && e.contains("'nope'"),
            "{e}"
        );
    }
}
