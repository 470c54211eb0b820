//! Per-frame inverse kinematics on the kinematic model: box-constrained damped
//! Levenberg–Marquardt on a subset of the configuration (e.g. one arm), for a pose or position
//! target of a point fixed in a link.
//!
//! Used by the privileged oracle and by every method's per-frame IK. The residual is
//! `[p − p*; w_R · log(R R*ᵀ)]` (world frame) plus an optional pull towards a rest posture.

use crate::kinematics::KinematicModel;
use nalgebra::{DMatrix, DVector, Isometry3, Point3, Vector3};

/// What to reach.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkTarget {
    /// Link carrying the controlled frame.
    pub link: usize,
    /// The controlled frame in the link frame.
    pub link_t_frame: Isometry3<f64>,
    /// Desired world pose of the controlled frame.
    pub world_t_frame: Isometry3<f64>,
    /// Weight of the orientation residual [m/rad]; 0 = position only.
    pub rotation_weight: f64,
}

/// Solver settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkOptions {
    pub max_iterations: usize,
    /// Converged when the position error is below this [m] ...
    pub position_tolerance: f64,
    /// ... and the orientation error below this [rad].
    pub rotation_tolerance: f64,
    /// Weight of `q − q_rest` in the residual (small: resolves redundancy and singularities).
    pub posture_weight: f64,
}

impl Default for IkOptions {
    fn default() -> Self {
        Self {
            max_iterations: 100,
            position_tolerance: 1e-4,
            rotation_tolerance: 1e-3,
            posture_weight: 1e-3,
        }
    }
}

/// The result of one solve.
#[derive(Debug, Clone, PartialEq)]
pub struct IkSolution {
    /// Full configuration (dofs outside the solved subset are the seed's).
    pub q: Vec<f64>,
    pub position_error: f64,
    pub rotation_error: f64,
    pub converged: bool,
    pub iterations: usize,
}

fn residual(
    model: &KinematicModel,
    q: &[f64],
    dofs: &[usize],
    t: &IkTarget,
    rest: &[f64],
    w_post: f64,
) -> (DVector<f64>, DMatrix<f64>, f64, f64) {
    let poses = model.fk(q);
    let frame = poses[t.link] * t.link_t_frame;
    let dp = frame.translation.vector - t.world_t_frame.translation.vector;
    let rot_err = (frame.rotation * t.world_t_frame.rotation.inverse()).scaled_axis();
    let jac = model.jacobian(&poses, t.link, &t.link_t_frame.translation.vector);
    let n = dofs.len();
    let mut r = DVector::zeros(6 + n);
    let mut j = DMatrix::zeros(6 + n, n);
    for k in 0..3 {
        r[k] = dp[k];
        r[3 + k] = t.rotation_weight * rot_err[k];
    }
    for (c, &d) in dofs.iter().enumerate() {
        for k in 0..3 {
            j[(k, c)] = jac[(k, d)];
            j[(3 + k, c)] = t.rotation_weight * jac[(3 + k, d)];
        }
        r[6 + c] = w_post * (q[d] - rest[d]);
        j[(6 + c, c)] = w_post;
    }
    (r, j, dp.norm(), rot_err.norm())
}

/// Solves for the `dofs` of `seed` so the target frame reaches its pose; `rest` is the posture
/// the regulariser pulls towards (usually the seed). Joint limits are never violated.
pub fn solve(
    model: &KinematicModel,
    dofs: &[usize],
    seed: &[f64],
    rest: &[f64],
    target: &IkTarget,
    opts: &IkOptions,
) -> IkSolution {
    let (lo, hi) = model.dof_limits();
    let mut q = seed.to_vec();
    for &d in dofs {
        q[d] = q[d].clamp(lo[d], hi[d]);
    }
    let (mut r, mut j, mut pe, mut re) =
        residual(model, &q, dofs, target, rest, opts.posture_weight);
    let mut cost = r.norm_squared();
    let mut lambda = 1e-3;
    let mut it = 0;
    let done = |pe: f64, re: f64| {
        pe < opts.position_tolerance
            && (target.rotation_weight == 0.0 || re < opts.rotation_tolerance)
    };
    while it < opts.max_iterations && !done(pe, re) {
        it += 1;
        let jt = j.transpose();
        let mut a = &jt * &j;
        let g = &jt * &r;
        for k in 0..dofs.len() {
            a[(k, k)] += lambda * (1.0 + a[(k, k)]);
        }
        let Some(step) = a.cholesky().map(|c| c.solve(&(-g))) else {
            lambda *= 10.0;
            continue;
        };
        let mut qn = q.clone();
        for (c, &d) in dofs.iter().enumerate() {
            qn[d] = (q[d] + step[c]).clamp(lo[d], hi[d]);
        }
        let (rn, jn, pen, ren) = residual(model, &qn, dofs, target, rest, opts.posture_weight);
        let cn = rn.norm_squared();
        if cn < cost {
            q = qn;
            r = rn;
            j = jn;
            pe = pen;
            re = ren;
            cost = cn;
            lambda = (lambda / 3.0).max(1e-9);
        } else {
            lambda *= 4.0;
            if lambda > 1e8 {
                break;
            }
        }
    }
    IkSolution {
        converged: done(pe, re),
        q,
        position_error: pe,
        rotation_error: re,
        iterations: it,
    }
}

/// Solves from the current configuration and from `restarts − 1` deterministic seeds spread
/// over each joint's range, and returns the converged solution closest to `current` on the
/// `dofs` (for free-space moves, where the IK branch may change); `Err` holds the solve that
/// came closest when none converged.
pub fn solve_multistart(
    model: &KinematicModel,
    dofs: &[usize],
    current: &[f64],
    target: &IkTarget,
    opts: &IkOptions,
    restarts: usize,
) -> Result<IkSolution, IkSolution> {
    let (lo, hi) = model.dof_limits();
    let mut best: Option<(f64, IkSolution)> = None;
    let mut closest: Option<IkSolution> = None;
    for k in 0..restarts.max(1) {
        let mut seed = current.to_vec();
        if k > 0 {
            // A deterministic low-discrepancy walk over each joint's range (clipped to ±3.1 rad).
            for (i, &d) in dofs.iter().enumerate() {
                let u = ((k * 7 + i * 13 + k * k * 3) % 23) as f64 / 22.0;
                let (l, h) = (lo[d].max(-3.1), hi[d].min(3.1));
                seed[d] = l + (h - l) * u;
            }
        }
        let sol = solve(model, dofs, &seed, &seed, target, opts);
        if sol.converged {
            let dist: f64 = dofs.iter().map(|&d| (sol.q[d] - current[d]).powi(2)).sum();
            if best.as_ref().is_none_or(|(b, _)| dist < *b) {
                best = Some((dist, sol));
            }
        } else if closest
            .as_ref()
            .is_none_or(|c| sol.position_error < c.position_error)
        {
            closest = Some(sol);
        }
    }
    match (best, closest) {
        (Some((_, s)), _) => Ok(s),
        (None, Some(c)) => Err(c),
        (None, None) => unreachable!("at least one solve ran"),
    }
}

/// [`solve_multistart`], but prefers converged solutions at least `enough` [rad] from every
/// joint limit on `dofs` (the closest to `current` among them); only if none has that much
/// room, the closest overall. For free-space moves that start Cartesian motions, so those do
/// not begin next to a limit.
pub fn solve_multistart_with_margin(
    model: &KinematicModel,
    dofs: &[usize],
    current: &[f64],
    target: &IkTarget,
    opts: &IkOptions,
    restarts: usize,
    enough: f64,
) -> Result<IkSolution, IkSolution> {
    let (lo, hi) = model.dof_limits();
    let mut roomy: Option<(f64, IkSolution)> = None;
    let mut any: Option<(f64, IkSolution)> = None;
    let mut closest: Option<IkSolution> = None;
    for k in 0..restarts.max(1) {
        let mut seed = current.to_vec();
        if k > 0 {
            for (i, &d) in dofs.iter().enumerate() {
                let u = ((k * 7 + i * 13 + k * k * 3) % 23) as f64 / 22.0;
                let (l, h) = (lo[d].max(-3.1), hi[d].min(3.1));
                seed[d] = l + (h - l) * u;
            }
        }
        let sol = solve(model, dofs, &seed, &seed, target, opts);
        if sol.converged {
            let margin = dofs
                .iter()
                .map(|&d| (sol.q[d] - lo[d]).min(hi[d] - sol.q[d]))
                .fold(f64::INFINITY, f64::min);
            let dist: f64 = dofs.iter().map(|&d| (sol.q[d] - current[d]).powi(2)).sum();
            if margin >= enough && roomy.as_ref().is_none_or(|(d, _)| dist < *d) {
                roomy = Some((dist, sol.clone()));
            }
            if any.as_ref().is_none_or(|(d, _)| dist < *d) {
                any = Some((dist, sol));
            }
        } else if closest
            .as_ref()
            .is_none_or(|c| sol.position_error < c.position_error)
        {
            closest = Some(sol);
        }
    }
    match (roomy, any, closest) {
        (Some((_, s)), _, _) | (None, Some((_, s)), _) => Ok(s),
        (None, None, Some(c)) => Err(c),
        (None, None, None) => unreachable!("at least one solve ran"),
    }
}

/// World position of a point given in a link frame.
pub fn point_in_world(
    model: &KinematicModel,
    q: &[f64],
    link: usize,
    p: &Vector3<f64>,
) -> Vector3<f64> {
    (model.fk(q)[link] * Point3::from(*p)).coords
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::RobotModel;
    use nalgebra::UnitQuaternion;

    #[test]
    fn reaches_a_reachable_pose_within_limits() {
        let r = RobotModel::project_default();
        let kin = &r.kinematics;
        let mut truth = r.home_configuration();
        let arm = &r.right.arm_dofs;
        for (k, &d) in arm.iter().enumerate() {
            truth[d] += [0.3, -0.2, -0.4, 0.5, 0.3, 0.2][k];
        }
        let goal = kin.fk(&truth)[r.right.palm_center];
        let seed = r.home_configuration();
        let t = IkTarget {
            link: r.right.palm_center,
            link_t_frame: Isometry3::identity(),
            world_t_frame: goal,
            rotation_weight: 0.2,
        };
        let s = solve(kin, arm, &seed, &seed, &t, &IkOptions::default());
        assert!(s.converged, "{s:?}");
        let (lo, hi) = kin.dof_limits();
        for (d, v) in s.q.iter().enumerate() {
            assert!(*v >= lo[d] && *v <= hi[d]);
            // Only the requested dofs moved.
            if !arm.contains(&d) {
                assert_eq!(*v, seed[d]);
            }
        }
    }

    #[test]
    fn unreachable_target_is_reported_not_converged() {
        let r = RobotModel::project_default();
        let seed = r.home_configuration();
        let far = Isometry3::from_parts(
            Vector3::new(2.0, 0.0, 0.5).into(),
            UnitQuaternion::identity(),
        );
        let t = IkTarget {
            link: r.left.palm_center,
            link_t_frame: Isometry3::identity(),
            world_t_frame: far,
            rotation_weight: 0.0,
        };
        let s = solve(
            &r.kinematics,
            &r.left.arm_dofs,
            &seed,
            &seed,
            &t,
            &IkOptions::default(),
        );
        assert!(!s.converged);
        assert!(s.position_error > 1.0);
    }
}
