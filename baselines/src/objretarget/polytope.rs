//! The polytope-cluster hand (paper §III-C, eq. 9–15): finger-wise contact detection on the
//! observed object point cloud, one tetrahedron per contacting finger, and the geometric
//! consistency solve over the hand's 6 actuators.
//!
//! - Contacts ([`detect_contacts`]): the demo object's camera cloud (first frame) is carried
//!   along its tracked pose; finger f touches when a cloud point lies within the demo's
//!   interaction threshold δ of its fingertip keypoint, and its contact region C_f is those
//!   points, c_f their centroid (eq. 9).
//! - Tetrahedron T_f = (palm centre, fingertip f, the adjacent fingertip, c_f); adjacent =
//!   thumb→index, index→middle, middle→ring, ring→pinky, pinky→ring ([`ADJACENT`]).
//! - `L_edge(T_f) = Σ_{6 edges} ‖(p_i^r − p_j^r) − (p_i^h − p_j^h)‖²` (eq. 12) with the human
//!   vertices carried by the contacted object's demo→trial map into the robot's world (so
//!   robot and human are compared in the object's frame), and `L_pose(T_f) = ‖R_rᵀ(c_f^r −
//!   p_0^r) − R_hᵀ(c_f^h − p_0^h)‖²` (eq. 13). The paper's "local hand frames" R_r, R_h are
//!   taken per tetrahedron from its three hand vertices (x from the palm centre to fingertip
//!   f, z normal to the palm–f–adjacent triangle): a frame built from palm keypoints alone
//!   would not depend on the actuators and the term would be constant in the hand solve.
//!   Robot contact points are the human ones carried to the trial object: c_f^r = c_f^h.
//! - Solve ([`PolytopeProblem`]): `Σ_f w_f (L_edge + λ L_pose) + λ_prev ‖q − q_prev‖²` over
//!   the actuators within their limits, the robot palm placed by the refined arm; λ_prev
//!   (dex-retargeting's 4e-3) holds the actuators no tetrahedron constrains.

use crate::solver::DenseProblem;
use crate::vector_hand::{HandKinematics, HandPoint};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix3xX, Point3, Rotation3, Vector3};
use scenes::human::FINGERTIPS;
use scenes::robot::RobotModel;

/// The fingertip adjacent to each finger's (thumb … pinky).
pub const ADJACENT: [usize; 5] = [1, 2, 3, 4, 3];

/// The six edges of a tetrahedron (vertex indices: 0 palm centre, 1 fingertip f, 2 adjacent
/// fingertip, 3 contact point).
const EDGES: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];

/// The contact centroid c_f of each finger within `radius` of some cloud point, if any.
pub fn detect_contacts(
    keypoints: &[Point3<f64>],
    cloud: &[Point3<f64>],
    radius: f64,
) -> [Option<Point3<f64>>; 5] {
    let r2 = radius * radius;
    std::array::from_fn(|f| {
        let tip = keypoints[FINGERTIPS[f]];
        let (sum, count) = cloud
            .iter()
            .filter(|p| (*p - tip).norm_squared() <= r2)
            .fold((Vector3::zeros(), 0usize), |(s, c), p| {
                (s + p.coords, c + 1)
            });
        (count > 0).then(|| Point3::from(sum / count as f64))
    })
}

/// The local frame of a tetrahedron's hand vertices: x from the palm centre to the fingertip,
/// z normal to the (palm, fingertip, adjacent fingertip) triangle, y = z × x.
pub fn local_frame(v: &[Point3<f64>; 4]) -> Option<Rotation3<f64>> {
    let x = (v[1] - v[0]).try_normalize(1e-12)?;
    let z = x.cross(&(v[2] - v[0])).try_normalize(1e-12)?;
    Some(Rotation3::from_basis_unchecked(&[x, z.cross(&x), z]))
}

/// L_edge of robot vertices `r` against human vertices `h` (eq. 12).
pub fn edge_loss(r: &[Point3<f64>; 4], h: &[Point3<f64>; 4]) -> f64 {
    EDGES
        .iter()
        .map(|&(i, j)| ((r[i] - r[j]) - (h[i] - h[j])).norm_squared())
        .sum()
}

/// L_pose of robot vertices `r` against human vertices `h` (eq. 13; frames from
/// [`local_frame`], 0 if a frame is degenerate).
pub fn pose_loss(r: &[Point3<f64>; 4], h: &[Point3<f64>; 4]) -> f64 {
    match (local_frame(r), local_frame(h)) {
        (Some(rr), Some(rh)) => {
            (rr.inverse() * (r[3] - r[0]) - rh.inverse() * (h[3] - h[0])).norm_squared()
        }
        _ => 0.0,
    }
}

/// One tetrahedron to match: finger, its adjacent finger, and the human vertices (in the
/// robot's hand-base frame).
#[derive(Debug, Clone, PartialEq)]
pub struct Tetrahedron {
    pub finger: usize,
    pub human: [Point3<f64>; 4],
}

/// The polytope-cluster solve of one frame, in the robot's hand-base frame.
pub struct PolytopeProblem<'a> {
    pub robot: &'a RobotModel,
    pub hand: &'a HandKinematics,
    pub tetrahedra: &'a [Tetrahedron],
    pub finger_weights: [f64; 5],
    pub lambda_pose: f64,
    pub lambda_previous: f64,
    pub previous: &'a [f64],
}

impl PolytopeProblem<'_> {
    /// The robot vertices of a tetrahedron at actuators `a` (contact point = the human's).
    pub fn robot_vertices(&self, a: &[f64], t: &Tetrahedron) -> [Point3<f64>; 4] {
        let p = self.hand.poses(self.robot, a);
        [
            self.hand.point(&p, HandPoint::PalmCenter),
            self.hand.point(&p, HandPoint::Tip(t.finger)),
            self.hand.point(&p, HandPoint::Tip(ADJACENT[t.finger])),
            t.human[3],
        ]
    }

    /// `Σ_f w_f (L_edge + λ L_pose)` at actuators `a` (without the previous-frame term).
    pub fn geometric_loss(&self, a: &[f64]) -> f64 {
        self.tetrahedra
            .iter()
            .map(|t| {
                let r = self.robot_vertices(a, t);
                self.finger_weights[t.finger]
                    * (edge_loss(&r, &t.human) + self.lambda_pose * pose_loss(&r, &t.human))
            })
            .sum()
    }
}

fn unit_jacobian(u: &Vector3<f64>, du: &Matrix3xX<f64>) -> (Vector3<f64>, Matrix3xX<f64>) {
    let l = u.norm();
    let x = u / l;
    (x, (Matrix3::identity() - x * x.transpose()) / l * du)
}

impl DenseProblem for PolytopeProblem<'_> {
    fn dim(&self) -> usize {
        self.hand.dofs.len()
    }
    fn residual_len(&self) -> usize {
        self.tetrahedra.len() * 21 + self.hand.dofs.len()
    }
    fn evaluate(&mut self, x: &[f64], r: &mut DVector<f64>, j: Option<&mut DMatrix<f64>>) -> f64 {
        let n = self.hand.dofs.len();
        let poses = self.hand.poses(self.robot, x);
        let mut j = j;
        if let Some(j) = j.as_deref_mut() {
            j.fill(0.0);
        }
        for (ti, t) in self.tetrahedra.iter().enumerate() {
            let pts = [
                HandPoint::PalmCenter,
                HandPoint::Tip(t.finger),
                HandPoint::Tip(ADJACENT[t.finger]),
            ];
            let mut v = [t.human[3]; 4];
            let mut jv: [Matrix3xX<f64>; 4] = std::array::from_fn(|_| Matrix3xX::zeros(n));
            for (k, hp) in pts.iter().enumerate() {
                v[k] = self.hand.point(&poses, *hp);
                if j.is_some() {
                    jv[k] = self.hand.point_jacobian(self.robot, &poses, *hp);
                }
            }
            let w = self.finger_weights[t.finger];
            let se = (2.0 * w).sqrt();
            let row0 = ti * 21;
            for (e, &(a, b)) in EDGES.iter().enumerate() {
                let d = (v[a] - v[b]) - (t.human[a] - t.human[b]);
                for k in 0..3 {
                    r[row0 + 3 * e + k] = se * d[k];
                }
                if let Some(j) = j.as_deref_mut() {
                    let jd = &jv[a] - &jv[b];
                    for k in 0..3 {
                        for c in 0..n {
                            j[(row0 + 3 * e + k, c)] = se * jd[(k, c)];
                        }
                    }
                }
            }
            let sp = (2.0 * w * self.lambda_pose).sqrt();
            let prow = row0 + 18;
            let (Some(rr), Some(rh)) = (local_frame(&v), local_frame(&t.human)) else {
                for k in 0..3 {
                    r[prow + k] = 0.0;
                }
                continue;
            };
            let vr = v[3] - v[0];
            let d = rr.inverse() * vr - rh.inverse() * (t.human[3] - t.human[0]);
            for k in 0..3 {
                r[prow + k] = sp * d[k];
            }
            if let Some(j) = j.as_deref_mut() {
                // Frame axes as functions of u = tip_f − p0, w = tip_adj − p0 (p0 and c fixed).
                let du = &jv[1] - &jv[0];
                let dw = &jv[2] - &jv[0];
                let (xa, dx) = unit_jacobian(&(v[1] - v[0]), &du);
                let wv = v[2] - v[0];
                let zt = xa.cross(&wv);
                let dzt = -wv.cross_matrix() * &dx + xa.cross_matrix() * &dw;
                let (za, dz) = unit_jacobian(&zt, &dzt);
                let dy = -xa.cross_matrix() * &dz + za.cross_matrix() * &dx;
                // d(axisᵀ vr) = vrᵀ d(axis) + axisᵀ d(vr), d(vr) = −J_p0 (0 for the fixed palm).
                let dvr = -&jv[0];
                for (k, (axis, dax)) in [(xa, &dx), (za.cross(&xa), &dy), (za, &dz)]
                    .iter()
                    .enumerate()
                {
                    for c in 0..n {
                        let g = vr.dot(&dax.column(c)) + axis.dot(&dvr.column(c));
                        j[(prow + k, c)] = sp * g;
                    }
                }
            }
        }
        let off = self.tetrahedra.len() * 21;
        let s = (2.0 * self.lambda_previous).sqrt();
        for k in 0..n {
            r[off + k] = s * (x[k] - self.previous[k]);
            if let Some(j) = j.as_deref_mut() {
                j[(off + k, k)] = s;
            }
        }
        0.5 * r.norm_squared()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::{LmOptions, minimize_dense};
    use nalgebra::{Isometry3, Vector3};
    use scenes::description::Side;

    fn p(x: f64, y: f64, z: f64) -> Point3<f64> {
        Point3::new(x, y, z)
    }

    #[test]
    fn edge_loss_hand_computed() {
        let h = [
            p(0., 0., 0.),
            p(0.1, 0., 0.),
            p(0., 0.1, 0.),
            p(0.05, 0.05, 0.03),
        ];
        // A translated copy has the same edges.
        let t = Vector3::new(0.3, -0.2, 0.5);
        let r = h.map(|v| v + t);
        assert!(edge_loss(&r, &h) < 1e-28);
        // Moving one vertex by d changes its three edges by d each: 3‖d‖².
        let mut r2 = h;
        r2[1] += Vector3::new(0.0, 0.01, 0.02);
        assert!((edge_loss(&r2, &h) - 3.0 * 5e-4).abs() < 1e-15);
    }

    #[test]
    fn pose_loss_hand_computed() {
        // Frame: x along the fingertip, z = x × adjacent = +z, y = +y: local = world.
        let h = [
            p(0., 0., 0.),
            p(1., 0., 0.),
            p(0., 1., 0.),
            p(0.2, 0.3, 0.4),
        ];
        let f = local_frame(&h).unwrap();
        assert!((f.matrix() - nalgebra::Matrix3::identity()).norm() < 1e-15);
        let mut r = h;
        r[3] = p(0.2, 0.3, 0.5);
        assert!((pose_loss(&r, &h) - 0.01).abs() < 1e-15);
        // The palm reference point moved by (0, 0, −0.1) gives the same relative offset.
        let mut r3 = r;
        r3[0] = p(0., 0., 0.1);
        r3[1] = p(1., 0., 0.1);
        r3[2] = p(0., 1., 0.1);
        assert!(pose_loss(&r3, &h) < 1e-28);
    }

    #[test]
    fn losses_are_invariant_to_a_global_rigid_transform() {
        let h = [
            p(0.01, 0.02, 0.0),
            p(0.11, 0.0, 0.05),
            p(0.02, 0.09, 0.06),
            p(0.06, 0.05, 0.09),
        ];
        let r = [
            p(0.0, 0.0, 0.01),
            p(0.12, 0.01, 0.04),
            p(0.0, 0.1, 0.07),
            p(0.07, 0.04, 0.1),
        ];
        let g = Isometry3::new(Vector3::new(0.4, -0.3, 0.2), Vector3::new(0.7, -1.1, 0.4));
        let (gr, gh) = (r.map(|v| g * v), h.map(|v| g * v));
        let (e, pl) = (edge_loss(&r, &h), pose_loss(&r, &h));
        assert!(e > 1e-4 && pl > 1e-5);
        assert!((edge_loss(&gr, &gh) - e).abs() < 1e-15);
        assert!((pose_loss(&gr, &gh) - pl).abs() < 1e-15);
        // L_pose is expressed in local frames: moving only the robot side leaves it too.
        assert!((pose_loss(&gr, &h) - pl).abs() < 1e-15);
    }

    #[test]
    fn contact_centroid_of_points_within_the_radius() {
        let mut kp = vec![Point3::origin(); 21];
        kp[8] = p(0.1, 0.0, 0.0);
        let cloud = [p(0.105, 0.0, 0.0), p(0.1, 0.01, 0.0), p(0.3, 0.0, 0.0)];
        let c = detect_contacts(&kp, &cloud, 0.02);
        let want = p(0.1025, 0.005, 0.0);
        assert!((c[1].unwrap() - want).norm() < 1e-15);
        assert!(c[2].is_none());
    }

    fn setup(side: Side) -> (RobotModel, HandKinematics) {
        let r = RobotModel::project_default();
        let h = HandKinematics::new(&r, side);
        (r, h)
    }

    /// Tetrahedra whose human vertices are the robot's at `truth`, contacts 1 cm off each tip.
    fn tetrahedra(r: &RobotModel, hand: &HandKinematics, truth: &[f64]) -> Vec<Tetrahedron> {
        let poses = hand.poses(r, truth);
        (0..5)
            .map(|f| {
                let tip = hand.point(&poses, HandPoint::Tip(f));
                Tetrahedron {
                    finger: f,
                    human: [
                        hand.point(&poses, HandPoint::PalmCenter),
                        tip,
                        hand.point(&poses, HandPoint::Tip(ADJACENT[f])),
                        tip + Vector3::new(0.01, 0.0, 0.0),
                    ],
                }
            })
            .collect()
    }

    #[test]
    fn gradient_matches_finite_differences() {
        let (r, hand) = setup(Side::Right);
        let tets = tetrahedra(&r, &hand, &[0.8, 0.3, 0.6, 0.7, 0.5, 0.9]);
        let prev = [0.2; 6];
        let mut prob = PolytopeProblem {
            robot: &r,
            hand: &hand,
            tetrahedra: &tets,
            finger_weights: [1.0, 0.5, 1.0, 2.0, 1.0],
            lambda_pose: 1.0,
            lambda_previous: 4e-3,
            previous: &prev,
        };
        let a = [0.4, 0.2, 0.3, 1.0, 0.2, 0.6];
        let m = prob.residual_len();
        let mut res = DVector::zeros(m);
        let mut j = DMatrix::zeros(m, 6);
        let c = prob.evaluate(&a, &mut res, Some(&mut j));
        let dq: f64 = a.iter().zip(&prev).map(|(x, y)| (x - y).powi(2)).sum();
        assert!((c - prob.geometric_loss(&a) - 4e-3 * dq).abs() < 1e-12);
        let g = j.tr_mul(&res);
        for k in 0..6 {
            let e = 1e-6;
            let mut ap = a;
            ap[k] += e;
            let mut am = a;
            am[k] -= e;
            let mut rr = DVector::zeros(m);
            let fd =
                (prob.evaluate(&ap, &mut rr, None) - prob.evaluate(&am, &mut rr, None)) / (2.0 * e);
            assert!(
                (fd - g[k]).abs() < 1e-7 * (1.0 + fd.abs()),
                "{k}: {fd} vs {}",
                g[k]
            );
        }
    }

    #[test]
    fn solve_recovers_the_demonstrated_geometry_within_limits() {
        for side in [Side::Left, Side::Right] {
            let (r, hand) = setup(side);
            let truth = [0.9, 0.35, 0.7, 0.8, 0.6, 1.0];
            let tets = tetrahedra(&r, &hand, &truth);
            let open = hand.open();
            let mut prob = PolytopeProblem {
                robot: &r,
                hand: &hand,
                tetrahedra: &tets,
                finger_weights: [1.0; 5],
                lambda_pose: 1.0,
                lambda_previous: 0.0,
                previous: &open,
            };
            let rep = minimize_dense(
                &mut prob,
                &open,
                &hand.lower,
                &hand.upper,
                &LmOptions::default(),
            );
            assert!(rep.cost < 1e-10, "{side:?}: {rep:?}");
            for (k, want) in truth.iter().enumerate() {
                assert!(rep.x[k] >= hand.lower[k] && rep.x[k] <= hand.upper[k]);
                assert!((rep.x[k] - want).abs() < 1e-3, "{side:?}: {:?}", rep.x);
            }
            // A demonstrated geometry the hand cannot make (contacts 5 cm inside the palm)
            // is solved within the limits all the same.
            let far: Vec<Tetrahedron> = tets
                .iter()
                .map(|t| {
                    let mut t = t.clone();
                    for v in &mut t.human[1..3] {
                        *v = Point3::new(v.x + 0.05, v.y, v.z - 0.15);
                    }
                    t
                })
                .collect();
            prob.tetrahedra = &far;
            let rep = minimize_dense(
                &mut prob,
                &open,
                &hand.lower,
                &hand.upper,
                &LmOptions::default(),
            );
            for k in 0..6 {
                assert!(rep.x[k] >= hand.lower[k] && rep.x[k] <= hand.upper[k]);
            }
        }
    }
}
