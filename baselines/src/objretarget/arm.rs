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
//!   per frame and the problem stays block-banded. w(t) is [`plane_weights`]'s law. Ours, not
//!   the paper's (switch `table-clearance`): `λ_table Σ_links max(0, h − z_low)²` keeps the
//!   arm's links outside the hand `h` above the table plane (z_low a link's lowest collision
//!   point, `scenes::kinematics::Shape::support_point`); the robot's 144 mm flange behind
//!   the palm goes where the human's short wrist did not (drawer_close's fingers-up push
//!   planned the wrist link 7.5 cm into the table).
//!
//! Jacobians are analytic: point Jacobians from [`crate::chain`], the SO(3) log through the
//! inverse right Jacobian, the plane normal through the cross product and normalisation
//! (tests compare them with finite differences).

use super::config::{PLANE_CONTACT_D0, PLANE_SPEED_V0, VELOCITY_HALF_WINDOW};
use crate::chain::{Chain, ChainPoses};
use crate::solver::{DenseProblem, TrajectoryProblem};
use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Matrix3xX, Point3, Vector3};
use scenes::description::Side;
use scenes::kinematics::Shape;
use scenes::robot::RobotModel;

/// Chain targets of an arm: shoulder, elbow, wrist, hand base, then the five fingertips.
const SHOULDER: usize = 0;
const ELBOW: usize = 1;
const WRIST: usize = 2;
const BASE: usize = 3;
const TIP0: usize = 4;

/// A link's collision shapes (origin in the link frame, shape).
pub type LinkShapes = Vec<(Isometry3<f64>, Shape)>;

/// One arm's kinematics from the world root over its 6 joints.
#[derive(Debug, Clone)]
pub struct ArmKinematics {
    /// Which arm.
    pub side: Side,
    /// Root → shoulder, elbow, wrist, hand base and fingertips over the arm joints.
    pub chain: Chain,
    /// Configuration indices of the arm joints.
    pub dofs: Vec<usize>,
    /// Joint limits (URDF).
    pub lower: Vec<f64>,
    /// See `lower`.
    pub upper: Vec<f64>,
    /// The arm's links with collision shapes between its first joint and the hand base (the
    /// hand excluded): chain target index and the link's shapes, for the table clearance.
    pub clearance: Vec<(usize, LinkShapes)>,
}

impl ArmKinematics {
    /// The kinematics of one arm of `robot`.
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
        let kin = &robot.kinematics;
        let arm_base = kin.dof_joint(c.arm_dofs[0]).parent;
        let mut clearance = vec![];
        for (l, link) in kin.links().iter().enumerate() {
            if l != arm_base
                && kin.is_ancestor(arm_base, l)
                && !kin.is_ancestor(c.hand_base, l)
                && !link.collisions.is_empty()
            {
                clearance.push((targets.len(), link.collisions.clone()));
                targets.push(l);
            }
        }
        let (lo, hi) = kin.dof_limits();
        Self {
            side,
            chain: Chain::new(kin, root, &targets, &c.arm_dofs),
            dofs: c.arm_dofs.clone(),
            lower: c.arm_dofs.iter().map(|&d| lo[d]).collect(),
            upper: c.arm_dofs.iter().map(|&d| hi[d]).collect(),
            clearance,
        }
    }

    /// Poses at arm joints `x` with the other coordinates from `template`.
    pub fn poses(&self, robot: &RobotModel, template: &[f64], x: &[f64]) -> ChainPoses {
        self.chain.poses_with(&robot.kinematics, |d| {
            match self.dofs.iter().position(|&a| a == d) {
                Some(k) => x[k],
                None => template[d],
            }
        })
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

    /// Per clearance link: its lowest collision point (the support point along −z) and the
    /// chain target carrying it.
    pub fn lowest_points(&self, p: &ChainPoses) -> Vec<(usize, Point3<f64>)> {
        let down = -Vector3::z();
        self.clearance
            .iter()
            .map(|(k, shapes)| {
                let pose = self.chain.target_pose(p, *k);
                let low = shapes
                    .iter()
                    .map(|(o, s)| s.support_point(&(pose * o), &down))
                    .min_by(|a, b| a.z.total_cmp(&b.z))
                    .expect("clearance links have shapes");
                (*k, low)
            })
            .collect()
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
    /// Weight of the table clearance (ours): `λ_table Σ_links max(0, h − z_low)²` over the
    /// arm's links outside the hand, z_low a link's lowest collision point above the table
    /// plane (the world's z = 0); 0 switches it off.
    pub lambda_table: f64,
    /// h: the height [m] the links keep above the table.
    pub table_margin: f64,
}

impl RefineProblem<'_> {
    /// The frame's table clearance term Σ_links max(0, h − z_low)² (unweighted).
    pub fn table_term(&self, q: &[f64]) -> f64 {
        let p = self.arm.poses(self.robot, self.template, q);
        self.arm
            .lowest_points(&p)
            .iter()
            .map(|(_, pt)| (self.table_margin - pt.z).max(0.0).powi(2))
            .sum()
    }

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
        9 + self.arm.clearance.len()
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
        // Table clearance: one hinge residual √(2λ) max(0, h − z_low) per link; its gradient
        // is the support point's velocity (the lowest point moves with its link).
        let s = (2.0 * self.lambda_table).sqrt();
        for (i, (k, pt)) in self.arm.lowest_points(&p).into_iter().enumerate() {
            let gap = self.table_margin - pt.z;
            let active = s > 0.0 && gap > 0.0;
            r[9 + i] = if active { s * gap } else { 0.0 };
            if let (true, Some(j)) = (active, j.as_deref_mut()) {
                let (jl, _) = self.arm.chain.jacobian(kin, &p, k, &pt);
                for c in 0..6 {
                    j[(9 + i, c)] = -s * jl[(2, c)];
                }
            }
        }
        0.5 * r.norm_squared()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::{LmOptions, Smoothing, minimize_trajectory};
    use nalgebra::UnitQuaternion;
    use scenes::ik::{IkOptions, IkTarget, solve};

    #[test]
    fn plane_normal_and_loss_hand_computed() {
        let pts = [
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(1.0, 1.0, 0.0),
        ];
        let (n, _) = plane_normal(&pts, None).unwrap();
        assert!((n - Vector3::z()).norm() < 1e-15);
        // 1 − n·n_ref: 0 aligned, 1 at 90°, 2 flipped.
        for (nr, want) in [
            (Vector3::z(), 0.0),
            (Vector3::x(), 1.0),
            (-Vector3::z(), 2.0),
        ] {
            assert!(((1.0 - n.dot(&nr)) - want).abs() < 1e-15);
            // ½‖n − n_ref‖² is the same number (the residual form the solver uses).
            assert!((0.5 * (n - nr).norm_squared() - want).abs() < 1e-15);
        }
        let straight = [pts[0], pts[1], Point3::new(2.0, 0.0, 0.0)];
        assert!(plane_normal(&straight, None).is_none());
    }

    #[test]
    fn inverse_right_jacobian_matches_finite_differences_of_the_log() {
        let r = UnitQuaternion::from_scaled_axis(Vector3::new(0.9, -1.3, 0.4));
        let phi = r.scaled_axis();
        let j = right_jacobian_inverse(&phi);
        for k in 0..3 {
            let mut w = Vector3::zeros();
            w[k] = 1e-6;
            let fd = ((r * UnitQuaternion::from_scaled_axis(w)).scaled_axis()
                - (r * UnitQuaternion::from_scaled_axis(-w)).scaled_axis())
                / 2e-6;
            assert!((fd - j.column(k)).norm() < 1e-7, "{k}");
        }
    }

    #[test]
    fn weight_law_is_high_in_fast_free_motion_and_low_near_contact_or_at_rest() {
        let dt = 1.0 / 30.0;
        let shoulder = Point3::new(0.0, 0.0, 0.3);
        // Sideways at 0.5 m/s, 0.4 m in front of the shoulder.
        let path: Vec<Isometry3<f64>> = (0..30)
            .map(|k| Isometry3::translation(0.4, -0.2 + 0.5 * k as f64 * dt, 0.3))
            .collect();
        let far = vec![f64::INFINITY; 30];
        let w = plane_weights(&path, &shoulder, &far, dt);
        let (nr, wt) = w[15];
        assert!(wt > 0.95, "{wt}");
        assert!((nr - Vector3::z()).norm() < 1e-12, "{nr}");
        let touching = vec![0.005; 30];
        assert!(plane_weights(&path, &shoulder, &touching, dt)[15].1 < 0.05);
        let rest = vec![Isometry3::translation(0.4, 0.0, 0.3); 30];
        assert_eq!(plane_weights(&rest, &shoulder, &far, dt)[15].1, 0.0);
    }

    type Evaluate<'a> = dyn FnMut(&[f64], Option<&mut DMatrix<f64>>) -> (f64, DVector<f64>) + 'a;

    fn fd_check(f: &mut Evaluate, x: &[f64]) {
        let n = x.len();
        let (_, r) = f(x, None);
        let mut j = DMatrix::zeros(r.len(), n);
        let (_, r) = f(x, Some(&mut j));
        let g = j.tr_mul(&r);
        for k in 0..n {
            let e = 1e-6;
            let mut xp = x.to_vec();
            xp[k] += e;
            let mut xm = x.to_vec();
            xm[k] -= e;
            let fd = (f(&xp, None).0 - f(&xm, None).0) / (2.0 * e);
            assert!(
                (fd - g[k]).abs() < 1e-6 * (1.0 + fd.abs()),
                "dof {k}: fd {fd} vs analytic {}",
                g[k]
            );
        }
    }

    #[test]
    fn init_and_refinement_gradients_match_finite_differences() {
        let robot = RobotModel::project_default();
        let side = Side::Right;
        let arm = ArmKinematics::new(&robot, side);
        let home = robot.home_configuration();
        let x: Vec<f64> = arm
            .dofs
            .iter()
            .enumerate()
            .map(|(i, &d)| home[d] + 0.1 * i as f64 - 0.2)
            .collect();
        let target = Isometry3::new(Vector3::new(0.4, -0.2, 0.25), Vector3::new(0.3, 2.0, -0.4));
        let tips: [Point3<f64>; 5] =
            std::array::from_fn(|f| Point3::new(0.5, -0.2 + 0.02 * f as f64, 0.2));
        let prev: Vec<f64> = arm.dofs.iter().map(|&d| home[d]).collect();
        let mut f = |q: &[f64], j: Option<&mut DMatrix<f64>>| {
            let mut p = InitProblem {
                robot: &robot,
                arm: &arm,
                template: &home,
                wrist: target,
                tips,
                lambda_ori: 0.04,
                lambda_tip: 0.2,
                lambda_warm: 1e-2,
                previous: &prev,
            };
            let mut r = DVector::zeros(p.residual_len());
            let c = p.evaluate(q, &mut r, j);
            (c, r)
        };
        fd_check(&mut f, &x);
        let reference = [target];
        let plane = [(Vector3::new(0.2, 0.3, 0.9).normalize(), 0.8)];
        // Without the table term, and with it active on every link (a 2 m margin).
        for table in [(0.0, 0.0), (3.0, 2.0)] {
            let mut g = |q: &[f64], j: Option<&mut DMatrix<f64>>| {
                let p = RefineProblem {
                    robot: &robot,
                    arm: &arm,
                    template: &home,
                    reference: &reference,
                    plane: &plane,
                    lambda_r: 0.04,
                    lambda_p: 0.5,
                    lambda_table: table.0,
                    table_margin: table.1,
                };
                let mut r = DVector::zeros(p.residual_len());
                let c = p.evaluate_frame(0, q, &mut r, j);
                let (pos, rot, pl) = p.terms(0, q);
                let tt = p.table_term(q);
                assert!((c - (pos + 0.04 * rot + 0.5 * pl + table.0 * tt)).abs() < 1e-12);
                (c, r)
            };
            fd_check(&mut g, &x);
        }
    }

    /// A straight sideways wrist path tracked in position only (the arm has three spare
    /// degrees of freedom), initialised with the elbow flipped to the other side of the
    /// shoulder–wrist line halfway along (a branch jump of the per-frame solutions). Plain
    /// tracking keeps the flip; the arm-plane term turns the flipped frames back (counted as
    /// frames whose arm-plane normal points against n_ref).
    #[test]
    fn the_arm_plane_term_reduces_elbow_flips() {
        let robot = RobotModel::project_default();
        let side = Side::Right;
        let c = robot.side(side);
        let arm = ArmKinematics::new(&robot, side);
        let home = robot.home_configuration();
        let dt = 1.0 / 30.0;
        let n = 40;
        let start = robot.link_pose(&home, c.hand_base);
        let reference: Vec<Isometry3<f64>> = (0..n)
            .map(|k| {
                let mut p = start;
                p.translation.vector += Vector3::new(0.05, 0.15, 0.1) * (k as f64 / n as f64);
                p
            })
            .collect();
        let shoulder = Point3::from(robot.link_position(&home, c.shoulder));
        let plane = plane_weights(&reference, &shoulder, &vec![f64::INFINITY; n], dt);
        // Position-only IK along the path from home, and from a flipped elbow.
        let track = |seed: &[f64], k: usize| {
            let t = IkTarget {
                link: c.hand_base,
                link_t_frame: Isometry3::identity(),
                world_t_frame: reference[k],
                rotation_weight: 0.0,
            };
            solve(
                &robot.kinematics,
                &c.arm_dofs,
                seed,
                seed,
                &t,
                &IkOptions::default(),
            )
            .q
        };
        let normal_sign = |q: &[f64], k: usize| {
            let mut full = home.clone();
            for (i, &d) in c.arm_dofs.iter().enumerate() {
                full[d] = q[i];
            }
            let p = arm.poses(&robot, &home, q);
            let _ = full;
            plane_normal(&arm.arm_points(&p), None)
                .map(|(nn, _)| nn.dot(&plane[k].0))
                .unwrap_or(0.0)
        };
        let arm_q = |q: &[f64]| c.arm_dofs.iter().map(|&d| q[d]).collect::<Vec<f64>>();
        let mut a = home.clone();
        let first: Vec<Vec<f64>> = (0..n)
            .map(|k| {
                a = track(&a, k);
                arm_q(&a)
            })
            .collect();
        // A flipped elbow at the midpoint: the deterministic seed walk, first converged
        // solution whose plane normal has the other sign.
        let mid = n / 2;
        let s0 = normal_sign(&first[mid], mid).signum();
        let (lo, hi) = robot.kinematics.dof_limits();
        let mut flipped = None;
        for k in 1..200 {
            let mut seed = home.clone();
            for (i, &d) in c.arm_dofs.iter().enumerate() {
                let u = ((k * 7 + i * 13 + k * k * 3) % 23) as f64 / 22.0;
                seed[d] = lo[d].max(-3.1) + (hi[d].min(3.1) - lo[d].max(-3.1)) * u;
            }
            let q = track(&seed, mid);
            let err =
                (robot.link_position(&q, c.hand_base) - reference[mid].translation.vector).norm();
            if err < 1e-4 && normal_sign(&arm_q(&q), mid).signum() != s0 {
                assert!(s0 > 0.0, "the home branch bends along n_ref");
                flipped = Some(q);
                break;
            }
        }
        let mut b = flipped.expect("a flipped-elbow solution exists");
        let mut init = first.clone();
        for (k, slot) in init.iter_mut().enumerate().skip(mid) {
            b = track(&b, k);
            *slot = arm_q(&b);
        }
        let flips = |x: &[f64]| {
            (0..n)
                .filter(|&k| normal_sign(&x[6 * k..6 * k + 6], k) < 0.0)
                .count()
        };
        let x0: Vec<f64> = init.iter().flatten().copied().collect();
        let before = flips(&x0);
        assert!(before >= n / 2 - 1, "{before}");
        let smoothing = Smoothing {
            velocity: 0.1,
            acceleration: 0.0,
            dof_weights: vec![],
        };
        let opts = LmOptions {
            max_iterations: 100,
            ..LmOptions::default()
        };
        let run = |lambda_p: f64| {
            let p = RefineProblem {
                robot: &robot,
                arm: &arm,
                template: &home,
                reference: &reference,
                plane: &plane,
                lambda_r: 0.0,
                lambda_p,
                lambda_table: 0.0,
                table_margin: 0.0,
            };
            let rep = minimize_trajectory(&p, &smoothing, &x0, &arm.lower, &arm.upper, &opts);
            for (i, v) in rep.x.iter().enumerate() {
                assert!(*v >= arm.lower[i % 6] && *v <= arm.upper[i % 6]);
            }
            flips(&rep.x)
        };
        let plain = run(0.0);
        let with_plane = run(super::super::config::LAMBDA_P);
        let strong = run(0.1);
        // Measured: 20 frames bent against n_ref in the initialization; plain tracking 31
        // (smoothing drags the junction), the default λ_p 30, λ_p = 0.1 8. A fully flipped
        // elbow sits near the loss's unstable stationary point (n = −n_ref, zero gradient), so
        // the default weight turns it back only slowly.
        assert!(
            with_plane < plain,
            "frames bent against n_ref: plain {plain}, λ_p {with_plane}"
        );
        assert!(2 * strong < plain, "plain {plain}, λ_p = 0.1: {strong}");
    }
}
