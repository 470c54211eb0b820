//! Queries of a [`KinematicModel`]: its links, joints and degrees of freedom, joint limits and
//! values, forward kinematics and geometric Jacobians.

use super::*;

impl KinematicModel {
    pub fn links(&self) -> &[Link] {
        &self.links
    }
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }
    /// Number of independent coordinates.
    pub fn ndof(&self) -> usize {
        self.dofs.len()
    }
    /// The joint behind independent coordinate `dof`.
    pub fn dof_joint(&self, dof: usize) -> &Joint {
        &self.joints[self.dofs[dof]]
    }
    pub fn link_id(&self, name: &str) -> Option<usize> {
        self.link_index.get(name).copied()
    }
    pub fn joint_id(&self, name: &str) -> Option<usize> {
        self.joint_index.get(name).copied()
    }
    /// Index of the independent coordinate driving the named joint (`None` for fixed or mimic).
    pub fn dof_of(&self, joint_name: &str) -> Option<usize> {
        match self.joints[self.joint_id(joint_name)?].drive {
            JointDrive::Dof(d) => Some(d),
            _ => None,
        }
    }
    /// Joints in topological order (parents first).
    pub fn topological_joints(&self) -> &[usize] {
        &self.order
    }
    /// Lower and upper limits of every independent coordinate.
    pub fn dof_limits(&self) -> (Vec<f64>, Vec<f64>) {
        self.dofs
            .iter()
            .map(|&j| (self.joints[j].lower, self.joints[j].upper))
            .unzip()
    }

    /// Value of joint `j` at configuration `q` (0 for fixed joints).
    pub fn joint_value(&self, j: usize, q: &[f64]) -> f64 {
        match self.joints[j].drive {
            JointDrive::Fixed => 0.0,
            JointDrive::Dof(d) => q[d],
            JointDrive::Mimic {
                dof,
                multiplier,
                offset,
            } => multiplier * q[dof] + offset,
        }
    }

    /// Pose of the child frame of joint `j` relative to its parent link for joint value `v`.
    pub fn joint_transform(&self, j: usize, v: f64) -> Isometry3<f64> {
        let jt = &self.joints[j];
        match jt.kind {
            JointKind::Fixed => jt.origin,
            JointKind::Revolute | JointKind::Continuous => {
                jt.origin * UnitQuaternion::from_axis_angle(&jt.axis, v)
            }
            JointKind::Prismatic => jt.origin * Translation3::from(jt.axis.into_inner() * v),
        }
    }

    /// Forward kinematics: `world_T_link` for every link (the root link's frame is the world).
    ///
    /// # Panics
    /// If `q.len() != self.ndof()` (a programming error, not input data).
    pub fn fk(&self, q: &[f64]) -> Vec<Isometry3<f64>> {
        assert_eq!(q.len(), self.ndof(), "configuration length");
        let values: Vec<f64> = (0..self.joints.len())
            .map(|j| self.joint_value(j, q))
            .collect();
        self.fk_joint_values(&values)
    }

    /// Forward kinematics from one value per joint (mimic laws not applied: e.g. measured
    /// values of a simulated hand whose mimic joints lag their source).
    pub fn fk_joint_values(&self, values: &[f64]) -> Vec<Isometry3<f64>> {
        assert_eq!(values.len(), self.joints.len(), "one value per joint");
        let mut poses = vec![Isometry3::identity(); self.links.len()];
        for &j in &self.order {
            let jt = &self.joints[j];
            poses[jt.child] = poses[jt.parent] * self.joint_transform(j, values[j]);
        }
        poses
    }

    /// Geometric Jacobian of a point fixed in `link` (given in the link frame), with respect to
    /// every independent coordinate: rows 0–2 linear velocity, rows 3–5 angular velocity, both
    /// in the world frame. `poses` must be `self.fk(q)` for the same `q`.
    pub fn jacobian(
        &self,
        poses: &[Isometry3<f64>],
        link: usize,
        point: &Vector3<f64>,
    ) -> Matrix6xX<f64> {
        let mut jac = Matrix6xX::zeros(self.ndof());
        let p = poses[link] * nalgebra::Point3::from(*point);
        let mut cur = link;
        while let Some(j) = self.links[cur].parent_joint {
            let jt = &self.joints[j];
            let (col, scale) = match jt.drive {
                JointDrive::Fixed => (None, 0.0),
                JointDrive::Dof(d) => (Some(d), 1.0),
                JointDrive::Mimic {
                    dof, multiplier, ..
                } => (Some(dof), multiplier),
            };
            if let Some(c) = col {
                let frame = &poses[jt.child];
                let a = frame.rotation * jt.axis.into_inner();
                if jt.kind.is_rotational() {
                    let lin = a.cross(&(p.coords - frame.translation.vector));
                    for r in 0..3 {
                        jac[(r, c)] += scale * lin[r];
                        jac[(r + 3, c)] += scale * a[r];
                    }
                } else {
                    for r in 0..3 {
                        jac[(r, c)] += scale * a[r];
                    }
                }
            }
            cur = jt.parent;
        }
        jac
    }

    /// True if `ancestor` is on the path from the root to `link` (or is `link`).
    pub fn is_ancestor(&self, ancestor: usize, link: usize) -> bool {
        let mut cur = link;
        loop {
            if cur == ancestor {
                return true;
            }
            match self.links[cur].parent_joint {
                Some(j) => cur = self.joints[j].parent,
                None => return false,
            }
        }
    }
}
