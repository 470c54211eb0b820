//! The arm: initialization retargeting (paper eq. 1–3) and trajectory refinement with the
//! task-adaptive arm-plane term (eq. 4–8), as residuals for the shared solvers.
//!
//! - [`InitProblem`]: one frame, the arm's 6 joints, `L_ref = L_pos + λ_ori L_ori + λ_tip
//!   L_tip + λ_warm ‖q − q_prev‖²` against the shoulder-mapped demonstration (hand-base
//!   position, hand-frame orientation, the five fingertips with the hand at its retargeted
//!   command). The paper fits an encoder/decoder network whose decoder output is the joint
//!   vector; with an unconstrained decoder the optimum of eq. 2 is the per-frame optimum of
//!   eq. 1, so we solve eq. 1 per frame directly (warm-started, within limits), the honest
//!   equivalent without training data.
//! - [`RefineProblem`]: the whole trajectory of one arm, per frame `L_task = ‖p_w − p_ref‖² +
//!   λ_R ‖log(R_refᵀ R_w)‖²` (hand base against the object-adapted reference) plus `λ_p w(t)
//!   (1 − n·n_ref)` (written as `½ λ_p w ‖n − n_ref‖²`, equal for unit vectors), with
//!   `λ_s Σ‖q_t − q_{t−1}‖²` as the solver's smoothing term. n is the shoulder–elbow–wrist
//!   normal of the robot; n_ref = (p_w − p_s) × ṗ_w is evaluated on the reference hand-base
//!   path (the wrist the robot is asked to follow) and the robot's shoulder, so it is fixed
//!   per frame and the problem stays block-banded. w(t) is [`plane_weights`]'s law.
//!
//! Jacobians are analytic: point Jacobians from [`crate::chain`], the SO(3) log through the
//! inverse right Jacobian, the plane normal through the cross product and normalisation
//! (tests compare them with finite differences).

use super::config::{PLANE_CONTACT_D0, PLANE_SPEED_V0, VELOCITY_HALF_WINDOW};
use crate::chain::{Chain, ChainPoses};
use crate::solver::{DenseProblem, TrajectoryProblem};
use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Matrix3xX, Point3, Vector3};
use scenes::description::Side;
use scenes::robot::RobotModel;

/// Chain targets of an arm: shoulder, elbow, wrist, hand base, then the five fingertips.
const SHOULDER: usize = 0;
const ELBOW: usize = 1;
const WRIST: usize = 2;
const BASE: usize = 3;
const TIP0: usize = 4;

/// One arm's kinematics from the world root over its 6 joints.
#[derive(Debug, Clone)]
pub struct ArmKinematics {
    pub side: Side,
    pub chain: Chain,
    pub dofs: Vec<usize>,
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
}

impl ArmKinematics {
    pub fn new(robot: &RobotModel, side: Side) -> Self {
        let c = robot.side(side);
        let root = robot
            .kinematics
            .links()
            .iter()
            .position(|l| l.parent_joint.is_none())
            .expect("a tree has a root");
        let mut targets = vec![c.shoulder, c.elbow, c.wrist, c.hand_base];
        targets.extend(&c.fingertips);
        let (lo, hi) = robot.kinematics.dof_limits();
        Self {
            side,
            chain: Chain::new(&robot.kinematics, root, &targets, &c.arm_dofs),
            dofs: c.arm_dofs.clone(),
            lower: c.arm_dofs.iter().map(|&d| lo[d]).collect(),
            upper: c.arm_dofs.iter().map(|&d| hi[d]).collect(),
        }
    }

    /// Poses at arm joints `x` with the other coordinates from `template`.
    pub fn poses(&self, robot: &RobotModel, template: &[f64], x: &[f64]) -> ChainPoses {
        let mut q = template.to_vec();
        for (k, &d) in self.dofs.iter().enumerate() {
            q[d] = x[k];
        }
        self.chain.poses(&robot.kinematics, &q)
    }

    fn point(&self, p: &ChainPoses, k: usize) -> Point3<f64> {
        Point3::from(self.chain.target_pose(p, k).translation.vector)
    }

    /// Shoulder, elbow, wrist positions.
    pub fn arm_points(&self, p: &ChainPoses) -> [Point3<f64>; 3] {
        [
            self.point(p, SHOULDER),
            self.point(p, ELBOW),
            self.point(p, WRIST),
        ]
    }

    /// The hand-base pose.
    pub fn base_pose(&self, p: &ChainPoses) -> Isometry3<f64> {
        *self.chain.target_pose(p, BASE)
    }
}

/// The inverse right Jacobian of SO(3) at φ: `dφ = J_r⁻¹(φ)·ω_body` for `R·exp(ω_body)`.
pub fn right_jacobian_inverse(phi: &Vector3<f64>) -> Matrix3<f64> {
    let t = phi.norm();
    let k = phi.cross_matrix();
    if t < 1e-6 {
        return Matrix3::identity() + 0.5 * k + (1.0 / 12.0) * k * k;
    }
    let c = 1.0 / (t * t) - (1.0 + t.cos()) / (2.0 * t * t.sin());
    Matrix3::identity() + 0.5 * k + c * k * k
}

/// Orientation error `log(R_refᵀ R)` and its Jacobian from the world angular Jacobian.
fn rotation_residual(
    reference: &Isometry3<f64>,
    pose: &Isometry3<f64>,
    ang: &Matrix3xX<f64>,
) -> (Vector3<f64>, Matrix3xX<f64>) {
    let e = reference.rotation.inverse() * pose.rotation;
    let phi = e.scaled_axis();
    let jac =
        right_jacobian_inverse(&phi) * pose.rotation.inverse().to_rotation_matrix().matrix() * ang;
    (phi, jac)
}

fn put(
    r: &mut DVector<f64>,
    j: &mut Option<&mut DMatrix<f64>>,
    row: usize,
    s: f64,
    e: &Vector3<f64>,
    je: &Matrix3xX<f64>,
) {
    for k in 0..3 {
        r[row + k] = s * e[k];
    }
    if let Some(j) = j.as_deref_mut() {
        for k in 0..3 {
            for c in 0..je.ncols() {
                j[(row + k, c)] = s * je[(k, c)];
            }
        }
    }
}

/// One frame of the initialization retargeting (see the module doc).
pub struct InitProblem<'a> {
    pub robot: &'a RobotModel,
    pub arm: &'a ArmKinematics,
    /// Full configuration for the coordinates other than this arm's (the hand's command).
    pub template: &'a [f64],
    /// Shoulder-mapped demonstration wrist (hand-frame) pose.
    pub wrist: Isometry3<f64>,
    /// Shoulder-mapped demonstration fingertips (thumb … little).
    pub tips: [Point3<f64>; 5],
    pub lambda_ori: f64,
    pub lambda_tip: f64,
    pub lambda_warm: f64,
    pub previous: &'a [f64],
}

impl DenseProblem for InitProblem<'_> {
    fn dim(&self) -> usize {
        6
    }
    fn residual_len(&self) -> usize {
        3 + 3 + 15 + 6
    }
    fn evaluate(&mut self, x: &[f64], r: &mut DVector<f64>, j: Option<&mut DMatrix<f64>>) -> f64 {
        let kin = &self.robot.kinematics;
        let p = self.arm.poses(self.robot, self.template, x);
        let base = self.arm.base_pose(&p);
        let mut j = j;
        if let Some(j) = j.as_deref_mut() {
            j.fill(0.0);
        }
        let bp = Point3::from(base.translation.vector);
        let (lin, ang) = self.arm.chain.jacobian(kin, &p, BASE, &bp);
        let e = base.translation.vector - self.wrist.translation.vector;
        put(r, &mut j, 0, 2f64.sqrt(), &e, &lin);
        let (phi, jphi) = rotation_residual(&self.wrist, &base, &ang);
        put(r, &mut j, 3, (2.0 * self.lambda_ori).sqrt(), &phi, &jphi);
        for f in 0..5 {
            let tp = self.arm.point(&p, TIP0 + f);
            let (jl, _) = self.arm.chain.jacobian(kin, &p, TIP0 + f, &tp);
            let e = tp - self.tips[f];
            put(
                r,
                &mut j,
                6 + 3 * f,
                (2.0 * self.lambda_tip).sqrt(),
                &e,
                &jl,
            );
        }
        let s = (2.0 * self.lambda_warm).sqrt();
        for k in 0..6 {
            r[21 + k] = s * (x[k] - self.previous[k]);
            if let Some(j) = j.as_deref_mut() {
                j[(21 + k, k)] = s;
            }
        }
        0.5 * r.norm_squared()
    }
}

/// The arm-plane normal of shoulder, elbow and wrist points and its Jacobian from theirs;
/// `None` when the arm is straight (no plane).
pub fn plane_normal(
    pts: &[Point3<f64>; 3],
    jac: Option<&[Matrix3xX<f64>; 3]>,
) -> Option<(Vector3<f64>, Option<Matrix3xX<f64>>)> {
    let a = pts[1] - pts[0];
    let b = pts[2] - pts[1];
    let c = a.cross(&b);
    let len = c.norm();
    if len < 1e-9 {
        return None;
    }
    let n = c / len;
    let jn = jac.map(|j| {
        let ja = &j[1] - &j[0];
        let jb = &j[2] - &j[1];
        let dc = -b.cross_matrix() * ja + a.cross_matrix() * jb;
        (Matrix3::identity() - n * n.transpose()) / len * dc
    });
    Some((n, jn))
}

/// The reference normals and adaptive weights w(t) of the arm-plane term along a reference
/// hand-base path (see `config::PLANE_SPEED_V0`): `n_ref(t) = (p_w − p_s) × ṗ_w` normalised
/// (ṗ_w a central difference over ±`VELOCITY_HALF_WINDOW` frames), `w = w_v · w_c`,
/// `w_v = v⊥²/(v⊥² + V0²)`, `w_c = min(1, d/D0)`; `w = 0` where n_ref is undefined.
pub fn plane_weights(
    reference: &[Isometry3<f64>],
    shoulder: &Point3<f64>,
    interaction: &[f64],
    dt: f64,
) -> Vec<(Vector3<f64>, f64)> {
    let n = reference.len();
    (0..n)
        .map(|t| {
            let a = t.saturating_sub(VELOCITY_HALF_WINDOW);
            let b = (t + VELOCITY_HALF_WINDOW).min(n - 1);
            if b == a {
                return (Vector3::zeros(), 0.0);
            }
            let v = (reference[b].translation.vector - reference[a].translation.vector)
                / ((b - a) as f64 * dt);
            let r = reference[t].translation.vector - shoulder.coords;
            let c = r.cross(&v);
            let rn = r.norm();
            if c.norm() < 1e-9 || rn < 1e-9 {
                return (Vector3::zeros(), 0.0);
            }
            let vp = c.norm() / rn;
            let wv = vp * vp / (vp * vp + PLANE_SPEED_V0 * PLANE_SPEED_V0);
            let d = interaction.get(t).copied().unwrap_or(f64::INFINITY);
            let wc = (d / PLANE_CONTACT_D0).clamp(0.0, 1.0);
            (c / c.norm(), wv * wc)
        })
        .collect()
}

/// The trajectory refinement of one arm (see the module doc).
pub struct RefineProblem<'a> {
    pub robot: &'a RobotModel,
    pub arm: &'a ArmKinematics,
    pub template: &'a [f64],
    /// Object-adapted reference hand-base poses x_w^ref(t).
    pub reference: &'a [Isometry3<f64>],
    /// n_ref(t) and w(t).
    pub plane: &'a [(Vector3<f64>, f64)],
    pub lambda_r: f64,
    pub lambda_p: f64,
}

impl RefineProblem<'_> {
    /// The frame's terms separately: (L_task position, L_task rotation, L_plane = w(1 − n·n_ref)).
    pub fn terms(&self, t: usize, q: &[f64]) -> (f64, f64, f64) {
        let p = self.arm.poses(self.robot, self.template, q);
        let base = self.arm.base_pose(&p);
        let e = base.translation.vector - self.reference[t].translation.vector;
        let phi = (self.reference[t].rotation.inverse() * base.rotation).scaled_axis();
        let (nr, w) = self.plane[t];
        let plane = plane_normal(&self.arm.arm_points(&p), None)
            .map(|(n, _)| w * (1.0 - n.dot(&nr)))
            .unwrap_or(0.0);
        (e.norm_squared(), phi.norm_squared(), plane)
    }
}

impl TrajectoryProblem for RefineProblem<'_> {
    fn frames(&self) -> usize {
        self.reference.len()
    }
    fn dofs(&self) -> usize {
        6
    }
    fn residual_len(&self) -> usize {
        9
    }
    fn evaluate_frame(
        &self,
        t: usize,
        x: &[f64],
        r: &mut DVector<f64>,
        j: Option<&mut DMatrix<f64>>,
    ) -> f64 {
        let kin = &self.robot.kinematics;
        let p = self.arm.poses(self.robot, self.template, x);
        let base = self.arm.base_pose(&p);
        let mut j = j;
        if let Some(j) = j.as_deref_mut() {
            j.fill(0.0);
        }
        let want_j = j.is_some();
        let bp = Point3::from(base.translation.vector);
        let (lin, ang) = self.arm.chain.jacobian(kin, &p, BASE, &bp);
        let e = base.translation.vector - self.reference[t].translation.vector;
        put(r, &mut j, 0, 2f64.sqrt(), &e, &lin);
        let (phi, jphi) = rotation_residual(&self.reference[t], &base, &ang);
        put(r, &mut j, 3, (2.0 * self.lambda_r).sqrt(), &phi, &jphi);
        let (nr, w) = self.plane[t];
        let s = (self.lambda_p * w).sqrt();
        let pts = self.arm.arm_points(&p);
        let jacs = want_j.then(|| {
            [SHOULDER, ELBOW, WRIST].map(|k| self.arm.chain.jacobian(kin, &p, k, &pts[k]).0)
        });
        match (s > 0.0)
            .then(|| plane_normal(&pts, jacs.as_ref()))
            .flatten()
        {
            Some((n, jn)) => {
                let jn = jn.unwrap_or_else(|| Matrix3xX::zeros(6));
                put(r, &mut j, 6, s, &(n - nr), &jn);
            }
            None => put(r, &mut j, 6, 0.0, &Vector3::zeros(), &Matrix3xX::zeros(6)),
        }
        0.5 * r.norm_squared()
    }
}
