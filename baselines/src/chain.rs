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
    links: usize,
}

/// Poses of a chain's links at one configuration (relative to its base).
#[derive(Debug, Clone, PartialEq)]
pub struct ChainPoses {
    /// `base_T_link` for every link of the model (identity for links off the chain).
    pub poses: Vec<Isometry3<f64>>,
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
        Self {
            base,
            joints,
            targets: targets.to_vec(),
            paths,
            dofs: dofs.to_vec(),
            links: model.links().len(),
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
        let mut poses = vec![Isometry3::identity(); self.links];
        for &j in &self.joints {
            let jt = &model.joints()[j];
            poses[jt.child] = poses[jt.parent] * model.joint_transform(j, model.joint_value(j, q));
        }
        ChainPoses { poses }
    }

    /// `base_T_target` of target `k`.
    pub fn target_pose<'a>(&self, p: &'a ChainPoses, k: usize) -> &'a Isometry3<f64> {
        &p.poses[self.targets[k]]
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
            let frame = &p.poses[jt.child];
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
