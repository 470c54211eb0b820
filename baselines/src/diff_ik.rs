//! OKAMI's weighted differential IK (its `retarget/solver/ik_solver.py` on pink): per step a
//! least-squares problem over one arm's joint velocities with weighted task residuals — palm
//! position, palm orientation, upper-arm and forearm orientation, posture — inside the joint
//! limits; each new palm target is approached through SE(3)-interpolated sub-targets with a
//! few solver steps each.
//!
//! Parameters ([`DiffIkParams::default`], source: OKAMI `configs/smpl_gr1_warp_dex.yaml` and
//! `ik_solver.py`): palm position cost 1.0, palm orientation 0.08, upper-arm (GR1 link Arm2)
//! and forearm (Arm4) orientation 0.01 each, posture 0.02; dt 0.01 s, 3 steps per sub-target,
//! 20 sub-targets per new target. Costs multiply the task residuals as pink's task `cost`
//! does (the objective is `Σ ‖cost · (J Δq − e)‖²`, gain 1).
//!
//! Adaptations: pink's QP (quadprog) is replaced by a bounded least-squares solve (normal
//! equations with joints that would leave their limits or exceed their rated speed × dt fixed
//! at the bound and the rest re-solved, a few active-set passes) with a 1e-6 Levenberg
//! damping for the rank-deficient 6-DoF arm; the RM65's upper arm is the chain's `shoulder`
//! link (after joint 2) and its forearm the `elbow` link (after joint 3); the posture target is
//! the robot's home configuration.

use nalgebra::{DMatrix, DVector, Isometry3, UnitQuaternion};
use scenes::robot::{RobotModel, SideChain};

/// Task costs and solver schedule (see the module doc for the sources).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DiffIkParams {
    pub palm_position: f64,
    pub palm_orientation: f64,
    pub upper_arm_orientation: f64,
    pub forearm_orientation: f64,
    pub posture: f64,
    /// Integration step of one solver step [s] (joint speed bound = rated speed × dt).
    pub dt: f64,
    pub steps_per_subtarget: usize,
    pub subtargets: usize,
    /// Levenberg damping of the normal equations (ours: numerical regularisation only).
    pub damping: f64,
}

impl Default for DiffIkParams {
    fn default() -> Self {
        Self {
            palm_position: 1.0,
            palm_orientation: 0.08,
            upper_arm_orientation: 0.01,
            forearm_orientation: 0.01,
            posture: 0.02,
            dt: 0.01,
            steps_per_subtarget: 3,
            subtargets: 20,
            damping: 1e-6,
        }
    }
}

/// What one arm is asked to follow at one instant (world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmTarget {
    /// Pose of the palm frame (the chain's `palm_center` link).
    pub palm: Isometry3<f64>,
    /// Orientation targets of the upper-arm and forearm links, if the human's are known.
    pub upper_arm: Option<UnitQuaternion<f64>>,
    pub forearm: Option<UnitQuaternion<f64>>,
}

/// Solves box-constrained least squares `min ‖A x − b‖² + damping ‖x‖²`, `lo ≤ x ≤ hi`, by
/// clamping violators to their bound and re-solving the free ones.
fn bounded_lsq(
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    lo: &[f64],
    hi: &[f64],
    damping: f64,
) -> DVector<f64> {
    let n = a.ncols();
    let mut x = DVector::zeros(n);
    let mut fixed = vec![false; n];
    for _ in 0..=n {
        let free: Vec<usize> = (0..n).filter(|&i| !fixed[i]).collect();
        if free.is_empty() {
            break;
        }
        // Residual with the fixed variables at their bounds.
        let mut rhs = b.clone();
        for i in (0..n).filter(|&i| fixed[i]) {
            rhs -= a.column(i) * x[i];
        }
        let af = a.select_columns(&free);
        let mut h = af.transpose() * &af;
        for k in 0..free.len() {
            h[(k, k)] += damping;
        }
        let g = af.transpose() * rhs;
        let Some(sol) = h.cholesky().map(|c| c.solve(&g)) else {
            break;
        };
        let mut violated = false;
        for (k, &i) in free.iter().enumerate() {
            x[i] = sol[k];
            if x[i] < lo[i] {
                x[i] = lo[i];
                fixed[i] = true;
                violated = true;
            } else if x[i] > hi[i] {
                x[i] = hi[i];
                fixed[i] = true;
                violated = true;
            }
        }
        if !violated {
            break;
        }
    }
    x
}

/// The weighted differential IK of one arm.
pub struct DiffIk<'a> {
    pub robot: &'a RobotModel,
    pub chain: &'a SideChain,
    pub params: DiffIkParams,
    /// Posture the regulariser pulls towards.
    pub posture: Vec<f64>,
}

impl<'a> DiffIk<'a> {
    /// The IK of `chain` with OKAMI's costs, posture = home.
    pub fn new(robot: &'a RobotModel, chain: &'a SideChain) -> Self {
        Self {
            robot,
            chain,
            params: DiffIkParams::default(),
            posture: robot.home_configuration(),
        }
    }

    /// One solver step towards `target` from `q` (updated in place).
    pub fn step(&self, q: &mut [f64], target: &ArmTarget) {
        let p = &self.params;
        let model = &self.robot.kinematics;
        let poses = model.fk(q);
        let dofs = &self.chain.arm_dofs;
        let n = dofs.len();
        let (lo, hi) = model.dof_limits();
        let mut rows: Vec<(Vec<f64>, f64)> = vec![];
        let palm = poses[self.chain.palm_center];
        let jp = model.jacobian(&poses, self.chain.palm_center, &nalgebra::Vector3::zeros());
        let ep = target.palm.translation.vector - palm.translation.vector;
        let er = (target.palm.rotation * palm.rotation.inverse()).scaled_axis();
        for k in 0..3 {
            rows.push((
                dofs.iter().map(|&d| p.palm_position * jp[(k, d)]).collect(),
                p.palm_position * ep[k],
            ));
        }
        for k in 0..3 {
            rows.push((
                dofs.iter()
                    .map(|&d| p.palm_orientation * jp[(3 + k, d)])
                    .collect(),
                p.palm_orientation * er[k],
            ));
        }
        for (link, rot, w) in [
            (
                self.chain.shoulder,
                target.upper_arm,
                p.upper_arm_orientation,
            ),
            (self.chain.elbow, target.forearm, p.forearm_orientation),
        ] {
            let Some(rot) = rot else { continue };
            let j = model.jacobian(&poses, link, &nalgebra::Vector3::zeros());
            let e = (rot * poses[link].rotation.inverse()).scaled_axis();
            for k in 0..3 {
                rows.push((dofs.iter().map(|&d| w * j[(3 + k, d)]).collect(), w * e[k]));
            }
        }
        for (c, &d) in dofs.iter().enumerate() {
            let mut r = vec![0.0; n];
            r[c] = p.posture;
            rows.push((r, p.posture * (self.posture[d] - q[d])));
        }
        let a = DMatrix::from_fn(rows.len(), n, |i, j| rows[i].0[j]);
        let b = DVector::from_iterator(rows.len(), rows.iter().map(|r| r.1));
        let mut dlo = vec![0.0; n];
        let mut dhi = vec![0.0; n];
        for (c, &d) in dofs.iter().enumerate() {
            let v = model.dof_joint(d).velocity * p.dt;
            dlo[c] = (lo[d] - q[d]).max(-v);
            dhi[c] = (hi[d] - q[d]).min(v);
        }
        let dq = bounded_lsq(&a, &b, &dlo, &dhi, p.damping);
        for (c, &d) in dofs.iter().enumerate() {
            q[d] = (q[d] + dq[c]).clamp(lo[d], hi[d]);
        }
    }

    /// Approaches a new target from the palm's current pose through the sub-targets (SE(3)
    /// interpolation), [`DiffIkParams::steps_per_subtarget`] steps each; returns the final palm
    /// position and orientation errors [m, rad].
    pub fn track(&self, q: &mut [f64], target: &ArmTarget) -> (f64, f64) {
        let start = self.robot.link_pose(q, self.chain.palm_center);
        let p = &self.params;
        for s in 1..=p.subtargets {
            let u = s as f64 / p.subtargets as f64;
            let sub = ArmTarget {
                palm: start.lerp_slerp(&target.palm, u),
                ..*target
            };
            for _ in 0..p.steps_per_subtarget {
                self.step(q, &sub);
            }
        }
        let palm = self.robot.link_pose(q, self.chain.palm_center);
        (
            (palm.translation.vector - target.palm.translation.vector).norm(),
            palm.rotation.angle_to(&target.palm.rotation),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;
    use scenes::description::Side;

    #[test]
    fn reaches_a_nearby_palm_pose_within_limits_and_holds_the_other_arm() {
        let robot = RobotModel::project_default();
        let chain = robot.side(Side::Right);
        let ik = DiffIk::new(&robot, chain);
        let mut q = robot.home_configuration();
        let q0 = q.clone();
        let home = robot.link_pose(&q, chain.palm_center);
        let goal = Isometry3::from_parts(
            (home.translation.vector + Vector3::new(0.05, -0.04, 0.06)).into(),
            UnitQuaternion::from_scaled_axis(Vector3::new(0.0, 0.0, 0.2)) * home.rotation,
        );
        let (pe, re) = ik.track(
            &mut q,
            &ArmTarget {
                palm: goal,
                upper_arm: None,
                forearm: None,
            },
        );
        assert!(pe < 0.01, "position error {pe}");
        assert!(re < 0.1, "rotation error {re}");
        let (lo, hi) = robot.kinematics.dof_limits();
        assert!(
            q.iter()
                .zip(lo.iter().zip(&hi))
                .all(|(v, (l, h))| v >= l && v <= h)
        );
        for &d in &robot.side(Side::Left).arm_dofs {
            assert_eq!(q[d], q0[d]);
        }
    }
}
