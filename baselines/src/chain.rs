//! Forward kinematics and point Jacobians of a few links only, relative to a base link, for the
//! per-frame and trajectory solvers: the hand's fingertips in its hand-base frame (over the 6
//! actuators, mimic joints following their sources) or an arm's shoulder, elbow, wrist and hand
//! base in the world (over the arm's 6 joints). It evaluates only the joints on the paths from
//! the base to the wanted links, so a solve does not pay for the whole dual-arm tree.

use nalgebra::{Isometry3, Matrix3xX, Point3, Vector3};
use scenes::kinematics::{JointDrive, KinematicModel};

/// The joints between a base link and some target links, and which solved variable each
/// moves.
#[derive(Debug, Clone, PartialEq)]
pub struct Chain {
    base: usize,
    /// Joints on the paths from `base` to the targets, parents first.
    joints: Vec<usize>,
    /// Target links.
    targets: Vec<usize>,
    /// Per target: indices into `joints` of its path joints that move a solved variable, with
    /// (column, multiplier).
    paths: Vec<Vec<(usize, usize, f64)>>,
    /// Configuration indices of the solved variables (the Jacobian columns).
    dofs: Vec<usize>,
    /// Per joint of `joints`: the slot of its parent link in [`ChainPoses`] (0 is the base;
    /// joint `k`'s child is slot `k + 1`).
    parent_slot: Vec<usize>,
    /// Per target: its slot.
    target_slot: Vec<usize>,
}

/// Poses of a chain's links at one configuration (relative to its base): the base, then the
/// child link of each of the chain's joints, in the chain's order.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainPoses {
    poses: Vec<Isometry3<f64>>,
}

impl Chain {
    /// The chain from `base` to each of `targets`, differentiated with respect to `dofs`.
    ///
    /// # Panics
    /// If a target is not below `base` in the tree (a programming error).
    pub fn new(model: &KinematicModel, base: usize, targets: &[usize], dofs: &[usize]) -> Self {
        let mut on_path = vec![false; model.joints().len()];
        for &t in targets {
            let mut cur = t;
            while cur != base {
                let j = model.links()[cur]
                    .parent_joint
                    .unwrap_or_else(|| panic!("link {cur} is not below link {base}"));
                on_path[j] = true;
                cur = model.joints()[j].parent;
            }
        }
        let joints: Vec<usize> = model
            .topological_joints()
            .iter()
            .copied()
            .filter(|&j| on_path[j])
            .collect();
        let paths = targets
            .iter()
            .map(|&t| {
                let mut out = vec![];
                let mut cur = t;
                while cur != base {
                    let j = model.links()[cur].parent_joint.expect("checked above");
                    let (dof, mult) = match model.joints()[j].drive {
                        JointDrive::Fixed => (None, 0.0),
                        JointDrive::Dof(d) => (Some(d), 1.0),
                        JointDrive::Mimic {
                            dof, multiplier, ..
                        } => (Some(dof), multiplier),
                    };
                    if let Some(col) = dof.and_then(|d| dofs.iter().position(|&x| x == d)) {
                        let k = joints.iter().position(|&x| x == j).expect("on the path");
                        out.push((k, col, mult));
                    }
                    cur = model.joints()[j].parent;
                }
                out
            })
            .collect();
        // A link's slot: 0 for the base, k + 1 for the child of joint k.
        let slot_of = |link: usize| -> usize {
            if link == base {
                0
            } else {
                1 + joints
                    .iter()
                    .position(|&j| model.joints()[j].child == link)
                    .expect("a chain link is the child of a chain joint")
            }
        };
        let parent_slot = joints
            .iter()
            .map(|&j| slot_of(model.joints()[j].parent))
            .collect();
        let target_slot = targets.iter().map(|&t| slot_of(t)).collect();
        Self {
            base,
            joints,
            targets: targets.to_vec(),
            paths,
            dofs: dofs.to_vec(),
            parent_slot,
            target_slot,
        }
    }

    /// The base link.
    pub fn base(&self) -> usize {
        self.base
    }

    /// The target links, in the order given.
    pub fn targets(&self) -> &[usize] {
        &self.targets
    }

    /// The solved variables (configuration indices), in column order.
    pub fn dofs(&self) -> &[usize] {
        &self.dofs
    }

    /// Poses relative to the base at configuration `q` (full length).
    pub fn poses(&self, model: &KinematicModel, q: &[f64]) -> ChainPoses {
        self.poses_with(model, |d| q[d])
    }

    /// Poses relative to the base where degree of freedom `d` has the value `q(d)` (the same
    /// numbers as [`Self::poses`] of the configuration `q` describes, without building it).
    pub fn poses_with(&self, model: &KinematicModel, q: impl Fn(usize) -> f64) -> ChainPoses {
        let mut poses = Vec::with_capacity(self.joints.len() + 1);
        poses.push(Isometry3::identity());
        for (k, &j) in self.joints.iter().enumerate() {
            // `KinematicModel::joint_value`, with `q` read through the closure.
            let v = match model.joints()[j].drive {
                JointDrive::Fixed => 0.0,
                JointDrive::Dof(d) => q(d),
                JointDrive::Mimic {
                    dof,
                    multiplier,
                    offset,
                } => multiplier * q(dof) + offset,
            };
            let pose = poses[self.parent_slot[k]] * model.joint_transform(j, v);
            poses.push(pose);
        }
        ChainPoses { poses }
    }

    /// `base_T_target` of target `k`.
    pub fn target_pose<'a>(&self, p: &'a ChainPoses, k: usize) -> &'a Isometry3<f64> {
        &p.poses[self.target_slot[k]]
    }

    /// `base_T_link` of `link`, one of the targets.
    ///
    /// # Panics
    /// If `link` is not a target (a programming error).
    pub fn link_pose<'a>(&self, p: &'a ChainPoses, link: usize) -> &'a Isometry3<f64> {
        let k = self
            .targets
            .iter()
            .position(|&t| t == link)
            .unwrap_or_else(|| panic!("link {link} is not a target of the chain"));
        self.target_pose(p, k)
    }

    /// Linear (rows 0–2 of the result's first matrix) and angular (second) Jacobian, in the base
    /// frame, of the point `point` (given in the base frame) carried by target `k`, with
    /// respect to the chain's dofs.
    pub fn jacobian(
        &self,
        model: &KinematicModel,
        p: &ChainPoses,
        k: usize,
        point: &Point3<f64>,
    ) -> (Matrix3xX<f64>, Matrix3xX<f64>) {
        let n = self.dofs.len();
        let mut lin = Matrix3xX::zeros(n);
        let mut ang = Matrix3xX::zeros(n);
        for &(jk, col, mult) in &self.paths[k] {
            let jt = &model.joints()[self.joints[jk]];
            let frame = &p.poses[jk + 1];
            let a: Vector3<f64> = frame.rotation * jt.axis.into_inner();
            if jt.kind.is_rotational() {
                let l = a.cross(&(point.coords - frame.translation.vector));
                for r in 0..3 {
                    lin[(r, col)] += mult * l[r];
                    ang[(r, col)] += mult * a[r];
                }
            } else {
                for r in 0..3 {
                    lin[(r, col)] += mult * a[r];
                }
            }
        }
        (lin, ang)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenes::robot::RobotModel;

    #[test]
    fn chain_poses_and_jacobians_agree_with_the_full_model() {
        let r = RobotModel::project_default();
        let kin = &r.kinematics;
        let mut q = r.home_configuration();
        for (k, &d) in r.right.hand_dofs.iter().enumerate() {
            q[d] = 0.1 + 0.07 * k as f64;
        }
        let c = &r.right;
        let chain = Chain::new(kin, c.hand_base, &c.fingertips, &c.hand_dofs);
        let p = chain.poses(kin, &q);
        let full = kin.fk(&q);
        let base = full[c.hand_base];
        for (k, &t) in c.fingertips.iter().enumerate() {
            let want = base.inverse() * full[t];
            let got = chain.target_pose(&p, k);
            assert!((want.translation.vector - got.translation.vector).norm() < 1e-12);
            let tip = Point3::from(got.translation.vector);
            let (lin, _) = chain.jacobian(kin, &p, k, &tip);
            let jf = kin.jacobian(&full, t, &Vector3::zeros());
            for (col, &d) in c.hand_dofs.iter().enumerate() {
                let w = base.rotation.inverse() * Vector3::new(jf[(0, d)], jf[(1, d)], jf[(2, d)]);
                for row in 0..3 {
                    assert!(
                        (lin[(row, col)] - w[row]).abs() < 1e-12,
                        "tip {k} col {col}"
                    );
                }
            }
        }
        // An arm chain from the root.
        let root = kin
            .links()
            .iter()
            .position(|l| l.parent_joint.is_none())
            .unwrap();
        let arm = Chain::new(kin, root, &[c.hand_base], &c.arm_dofs);
        let pa = arm.poses(kin, &q);
        let pose = arm.target_pose(&pa, 0);
        assert!((pose.translation.vector - base.translation.vector).norm() < 1e-12);
        let (lin, ang) = arm.jacobian(kin, &pa, 0, &Point3::from(base.translation.vector));
        let jf = kin.jacobian(&full, c.hand_base, &Vector3::zeros());
        for (col, &d) in c.arm_dofs.iter().enumerate() {
            for row in 0..3 {
                assert!((lin[(row, col)] - jf[(row, d)]).abs() < 1e-12);
                assert!((ang[(row, col)] - jf[(row + 3, d)]).abs() < 1e-12);
            }
        }
    }
}
