//! Global point-cloud registration as ORION uses it to put a demonstration's object into the
//! robot's scene (OKAMI's `okami/plan_generation/utils/o3d_utils.py` `global_registration`,
//! the ORION-lineage code, at de4edba; Open3D's pipeline): voxel down-sampling, PCA normals,
//! FPFH features, RANSAC over feature correspondences with the edge-length and distance
//! checkers, then multiscale point-to-point ICP.
//!
//! Parameters and sources ([`RegistrationParams::default`]):
//! - voxel 5 mm, FPFH radius 0.25 m with at most 100 neighbours, RANSAC on 3 correspondences,
//!   40 000 iterations with at most 500 validations, edge-length checker 0.9, correspondence
//!   distance 1.5 voxels: that code's defaults;
//! - ICP at correspondence distances 5, 1, 0.5 and 0.1 cm in turn, 50 iterations each: that
//!   code's `multiscale_icp` (on by default). It runs each scale after the first on the clouds
//!   down-sampled at the scale before, which leaves a 5–10 cm object 2–4 points at the 5 cm
//!   scale, and Kabsch on those turned a noise-free known transform 0.69 rad away; here every
//!   scale runs on the 5 mm clouds;
//! - where RANSAC accepts no candidate, the ICP starts from the identity: Open3D's RANSAC
//!   then returns its default result (the identity transform, fitness 0), and that code
//!   refines and returns it without a check ([`Registration::ransac`] says so);
//! - normals from at most 30 neighbours within two voxels (Open3D's tutorial ratio; that code
//!   uses a 0.1 m radius, which on a 5–10 cm object is the whole object).
//!
//! Adaptations: normals are oriented away from the cloud's centroid (Open3D leaves their sign
//! to the eigen solver; a closed-object heuristic keeps the features deterministic); neighbour
//! search is brute force (clouds are small after down-sampling); the RANSAC stream is seeded
//! from a hash of the two clouds, so a registration is a function of its inputs.

use crate::se3_fit::fit_rigid;
use nalgebra::{Isometry3, Matrix3, Point3, SymmetricEigen, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

/// Bins per FPFH angle feature (Open3D/PCL: 3 × 11 = 33 dimensions).
const FPFH_BINS: usize = 11;

/// Registration settings (see the module doc for each value's source).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegistrationParams {
    /// Voxel edge of the down-sampling [m].
    pub voxel: f64,
    /// Normal estimation radius [m] and neighbour cap.
    pub normal_radius: f64,
    pub normal_max_nn: usize,
    /// FPFH radius [m] and neighbour cap.
    pub feature_radius: f64,
    pub feature_max_nn: usize,
    /// Largest distance of an inlier correspondence [m].
    pub max_correspondence: f64,
    /// Edge-length checker similarity (0.9: edges agree within 10 %).
    pub edge_length_ratio: f64,
    pub ransac_iterations: usize,
    pub ransac_validations: usize,
    /// ICP iterations per scale and the correspondence distance of each scale [m].
    pub icp_iterations: usize,
    pub icp_distances: [f64; 4],
}

impl Default for RegistrationParams {
    fn default() -> Self {
        let voxel = 0.005;
        Self {
            voxel,
            normal_radius: 2.0 * voxel,
            normal_max_nn: 30,
            feature_radius: 0.25,
            feature_max_nn: 100,
            max_correspondence: 1.5 * voxel,
            edge_length_ratio: 0.9,
            ransac_iterations: 40_000,
            ransac_validations: 500,
            icp_iterations: 50,
            icp_distances: [0.05, 0.01, 0.005, 0.001],
        }
    }
}

/// A registration's result: `transform` maps source points onto the target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Registration {
    pub transform: Isometry3<f64>,
    /// Fraction of (down-sampled) source points with a target point within the inlier
    /// distance after ICP.
    pub fitness: f64,
    /// RMS distance of those inliers [m].
    pub rmse: f64,
    /// Whether RANSAC accepted a candidate; `false`: the ICP started from the identity.
    pub ransac: bool,
}

/// One point per occupied voxel (the mean of its points), in voxel-key order.
pub fn voxel_downsample(points: &[Point3<f64>], voxel: f64) -> Vec<Point3<f64>> {
    let mut cells: BTreeMap<[i64; 3], (Vector3<f64>, usize)> = BTreeMap::new();
    for p in points {
        let key = [0, 1, 2].map(|k| (p[k] / voxel).floor() as i64);
        let e = cells.entry(key).or_insert((Vector3::zeros(), 0));
        e.0 += p.coords;
        e.1 += 1;
    }
    cells
        .values()
        .map(|(s, n)| Point3::from(s / *n as f64))
        .collect()
}

/// Indices and squared distances of the at most `max_nn` nearest points within `radius` of
/// point `i` (itself included), nearest first.
fn neighbours(points: &[Point3<f64>], i: usize, radius: f64, max_nn: usize) -> Vec<(usize, f64)> {
    let r2 = radius * radius;
    let mut v: Vec<(usize, f64)> = points
        .iter()
        .enumerate()
        .map(|(j, q)| (j, (q - points[i]).norm_squared()))
        .filter(|(_, d)| *d <= r2)
        .collect();
    v.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
    v.truncate(max_nn);
    v
}

/// PCA normals (smallest-eigenvalue direction of the neighbourhood covariance), oriented away
/// from the cloud's centroid.
pub fn normals(points: &[Point3<f64>], radius: f64, max_nn: usize) -> Vec<Vector3<f64>> {
    let c = points.iter().fold(Vector3::zeros(), |a, p| a + p.coords) / points.len().max(1) as f64;
    (0..points.len())
        .map(|i| {
            let nb = neighbours(points, i, radius, max_nn);
            if nb.len() < 3 {
                return Vector3::z();
            }
            let m = nb
                .iter()
                .fold(Vector3::zeros(), |a, (j, _)| a + points[*j].coords)
                / nb.len() as f64;
            let mut cov = Matrix3::zeros();
            for (j, _) in &nb {
                let d = points[*j].coords - m;
                cov += d * d.transpose();
            }
            let e = SymmetricEigen::new(cov);
            let k = e.eigenvalues.imin();
            let mut n: Vector3<f64> = e.eigenvectors.column(k).into_owned();
            if n.dot(&(points[i].coords - c)) < 0.0 {
                n = -n;
            }
            n
        })
        .collect()
}

/// The Darboux pair feature (f1 angle, f2, f3) of Rusu's PFH, as Open3D computes it.
fn pair_feature(
    p1: &Point3<f64>,
    n1: &Vector3<f64>,
    p2: &Point3<f64>,
    n2: &Vector3<f64>,
) -> Option<[f64; 3]> {
    let mut d = p2 - p1;
    let f4 = d.norm();
    if f4 == 0.0 {
        return None;
    }
    let a1 = n1.dot(&d) / f4;
    let a2 = n2.dot(&d) / f4;
    let (m1, m2, f3) = if a1.abs().acos() > a2.abs().acos() {
        d = -d;
        (n2, n1, -a2)
    } else {
        (n1, n2, a1)
    };
    let v = d.cross(m1);
    let vn = v.norm();
    if vn == 0.0 {
        return None;
    }
    let v = v / vn;
    let w = m1.cross(&v);
    let f2 = v.dot(m2);
    let f1 = w.dot(m2).atan2(m1.dot(m2));
    Some([f1, f2, f3])
}

fn bin(x: f64, lo: f64, hi: f64) -> usize {
    (((x - lo) / (hi - lo) * FPFH_BINS as f64).floor() as isize).clamp(0, FPFH_BINS as isize - 1)
        as usize
}

/// FPFH features (33 dimensions per point): each point's simplified PFH plus the
/// distance-weighted SPFHs of its neighbours, each 11-bin block normalised to 100.
pub fn fpfh(
    points: &[Point3<f64>],
    normals: &[Vector3<f64>],
    radius: f64,
    max_nn: usize,
) -> Vec<[f64; 3 * FPFH_BINS]> {
    let nbs: Vec<Vec<(usize, f64)>> = (0..points.len())
        .map(|i| neighbours(points, i, radius, max_nn))
        .collect();
    let spfh: Vec<[f64; 3 * FPFH_BINS]> = (0..points.len())
        .map(|i| {
            let mut h = [0.0; 3 * FPFH_BINS];
            let nb = &nbs[i];
            if nb.len() <= 1 {
                return h;
            }
            let incr = 100.0 / (nb.len() - 1) as f64;
            for (j, _) in nb.iter().filter(|(j, _)| *j != i) {
                if let Some([f1, f2, f3]) =
                    pair_feature(&points[i], &normals[i], &points[*j], &normals[*j])
                {
                    h[bin(f1, -std::f64::consts::PI, std::f64::consts::PI)] += incr;
                    h[FPFH_BINS + bin(f2, -1.0, 1.0)] += incr;
                    h[2 * FPFH_BINS + bin(f3, -1.0, 1.0)] += incr;
                }
            }
            h
        })
        .collect();
    (0..points.len())
        .map(|i| {
            let mut f = [0.0; 3 * FPFH_BINS];
            let mut sum = [0.0; 3];
            for (j, d2) in nbs[i].iter().filter(|(j, _)| *j != i) {
                if *d2 == 0.0 {
                    continue;
                }
                for (k, fk) in f.iter_mut().enumerate() {
                    let v = spfh[*j][k] / d2;
                    sum[k / FPFH_BINS] += v;
                    *fk += v;
                }
            }
            for (k, fk) in f.iter_mut().enumerate() {
                let s = sum[k / FPFH_BINS];
                if s > 0.0 {
                    *fk *= 100.0 / s;
                }
                *fk += spfh[i][k];
            }
            f
        })
        .collect()
}

fn nearest(points: &[Point3<f64>], q: &Point3<f64>) -> (usize, f64) {
    points
        .iter()
        .enumerate()
        .map(|(j, p)| (j, (p - q).norm_squared()))
        .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a })
}

/// Fitness (inlier fraction of `src`) and inlier RMSE of `t` within `dist`.
fn evaluate(src: &[Point3<f64>], dst: &[Point3<f64>], t: &Isometry3<f64>, dist: f64) -> (f64, f64) {
    let mut n = 0usize;
    let mut se = 0.0;
    for p in src {
        let (_, d2) = nearest(dst, &(t * p));
        if d2 <= dist * dist {
            n += 1;
            se += d2;
        }
    }
    if n == 0 {
        return (0.0, f64::INFINITY);
    }
    (n as f64 / src.len() as f64, (se / n as f64).sqrt())
}

/// A seed from the clouds' coordinates (FNV-1a over their bits).
fn seed_of(a: &[Point3<f64>], b: &[Point3<f64>]) -> u64 {
    let mut bytes = Vec::with_capacity(8 * 3 * (a.len() + b.len()) + 8);
    for p in a
        .iter()
        .chain(std::iter::once(&Point3::new(f64::NAN, 0.0, 0.0)))
        .chain(b)
    {
        for k in 0..3 {
            bytes.extend_from_slice(&p[k].to_bits().to_le_bytes());
        }
    }
    tasks::layout::fnv1a(&bytes)
}

/// Point-to-point ICP from `init`: nearest target point within `dist`, Kabsch update.
pub fn icp(
    src: &[Point3<f64>],
    dst: &[Point3<f64>],
    init: &Isometry3<f64>,
    dist: f64,
    iterations: usize,
) -> Isometry3<f64> {
    let mut t = *init;
    for _ in 0..iterations {
        let mut a = vec![];
        let mut b = vec![];
        for p in src {
            let q = t * p;
            let (j, d2) = nearest(dst, &q);
            if d2 <= dist * dist {
                a.push(*p);
                b.push(dst[j]);
            }
        }
        if a.len() < 3 {
            break;
        }
        let w = vec![1.0; a.len()];
        let Some(next) = fit_rigid(&a, &b, &w) else {
            break;
        };
        let moved = (next.translation.vector - t.translation.vector).norm()
            + next.rotation.angle_to(&t.rotation);
        t = next;
        if moved < 1e-9 {
            break;
        }
    }
    t
}

/// Registers `source` onto `target`: `None` only when either cloud has fewer than three points
/// after down-sampling. Where RANSAC finds no candidate passing its checkers, the ICP starts
/// from the identity, as ORION's code does (see the module doc).
pub fn register(
    source: &[Point3<f64>],
    target: &[Point3<f64>],
    params: &RegistrationParams,
) -> Option<Registration> {
    let src = voxel_downsample(source, params.voxel);
    let dst = voxel_downsample(target, params.voxel);
    if src.len() < 3 || dst.len() < 3 {
        return None;
    }
    let ns = normals(&src, params.normal_radius, params.normal_max_nn);
    let nd = normals(&dst, params.normal_radius, params.normal_max_nn);
    let fs = fpfh(&src, &ns, params.feature_radius, params.feature_max_nn);
    let fd = fpfh(&dst, &nd, params.feature_radius, params.feature_max_nn);
    // Correspondences: each source point's nearest target point in feature space.
    let corr: Vec<(usize, usize)> = fs
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let j = fd
                .iter()
                .enumerate()
                .map(|(j, g)| {
                    (
                        j,
                        f.iter().zip(g).map(|(a, b)| (a - b) * (a - b)).sum::<f64>(),
                    )
                })
                .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a })
                .0;
            (i, j)
        })
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(seed_of(source, target));
    let mut best: Option<(Isometry3<f64>, f64, f64)> = None;
    let mut validations = 0;
    for _ in 0..params.ransac_iterations {
        if validations >= params.ransac_validations {
            break;
        }
        let pick: [usize; 3] = std::array::from_fn(|_| rng.random_range(0..corr.len()));
        if pick[0] == pick[1] || pick[1] == pick[2] || pick[0] == pick[2] {
            continue;
        }
        let a: Vec<Point3<f64>> = pick.iter().map(|&k| src[corr[k].0]).collect();
        let b: Vec<Point3<f64>> = pick.iter().map(|&k| dst[corr[k].1]).collect();
        // Edge-length checker.
        let ok = (0..3).all(|i| {
            let j = (i + 1) % 3;
            let (la, lb) = ((a[i] - a[j]).norm(), (b[i] - b[j]).norm());
            la >= params.edge_length_ratio * lb && lb >= params.edge_length_ratio * la
        });
        if !ok {
            continue;
        }
        let Some(t) = fit_rigid(&a, &b, &[1.0; 3]) else {
            continue;
        };
        // Distance checker.
        if a.iter()
            .zip(&b)
            .any(|(p, q)| (t * p - q).norm() > params.max_correspondence)
        {
            continue;
        }
        validations += 1;
        let (fit, rmse) = evaluate(&src, &dst, &t, params.max_correspondence);
        let better = match best {
            None => true,
            Some((_, bf, br)) => fit > bf || (fit == bf && rmse < br),
        };
        if better {
            best = Some((t, fit, rmse));
        }
    }
    let ransac = best.is_some();
    let mut t = best.map_or(Isometry3::identity(), |b| b.0);
    // Multiscale ICP, every scale on the down-sampled clouds (see the module doc).
    for &dist in &params.icp_distances {
        t = icp(&src, &dst, &t, dist, params.icp_iterations);
    }
    let (fitness, rmse) = evaluate(&src, &dst, &t, params.max_correspondence);
    Some(Registration {
        transform: t,
        fitness,
        rmse,
        ransac,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Surface points of an asymmetric box (with a notch) on a 4 mm grid.
    fn object() -> Vec<Point3<f64>> {
        let (a, b, c) = (0.09, 0.05, 0.03);
        let mut v = vec![];
        let s = 0.004;
        let n = |l: f64| (l / s).round() as i32;
        for i in 0..=n(a) {
            for j in 0..=n(b) {
                let (x, y) = (i as f64 * s, j as f64 * s);
                v.push(Point3::new(x, y, 0.0));
                // Top face with a raised step on one end (breaks the symmetry).
                let z = if x > 0.06 && y > 0.03 { c + 0.02 } else { c };
                v.push(Point3::new(x, y, z));
            }
        }
        for i in 0..=n(a) {
            for k in 0..=n(c) {
                let (x, z) = (i as f64 * s, k as f64 * s);
                v.push(Point3::new(x, 0.0, z));
                v.push(Point3::new(x, b, z));
            }
        }
        for j in 0..=n(b) {
            for k in 0..=n(c) {
                let (y, z) = (j as f64 * s, k as f64 * s);
                v.push(Point3::new(0.0, y, z));
                v.push(Point3::new(a, y, z));
            }
        }
        v
    }

    #[test]
    fn registration_recovers_a_known_transform_on_a_noise_free_cloud() {
        let src = object();
        let t = Isometry3::new(Vector3::new(0.35, -0.2, 0.05), Vector3::new(0.0, 0.0, 1.1));
        let dst: Vec<_> = src.iter().map(|p| t * p).collect();
        let r = register(&src, &dst, &RegistrationParams::default()).unwrap();
        let dt = (r.transform.translation.vector - t.translation.vector).norm();
        let da = r.transform.rotation.angle_to(&t.rotation);
        assert!(
            dt < 2e-3 && da < 0.03,
            "translation {dt} m, rotation {da} rad"
        );
        assert!(r.fitness > 0.95, "fitness {}", r.fitness);
        // Deterministic: the same clouds give the same result.
        assert_eq!(
            r,
            register(&src, &dst, &RegistrationParams::default()).unwrap()
        );
    }

    /// Where RANSAC accepts nothing, the ICP starts from the identity, as ORION's code does:
    /// an object 2 cm off is pulled towards its place by the 5 cm scale; one 30 cm off stays where the
    /// identity leaves it, with no fitness.
    #[test]
    fn without_a_ransac_candidate_the_icp_starts_from_the_identity() {
        let src = object();
        let no_ransac = RegistrationParams {
            ransac_iterations: 0,
            ..RegistrationParams::default()
        };
        let near = Isometry3::new(Vector3::new(0.02, 0.0, 0.0), Vector3::zeros());
        let dst: Vec<_> = src.iter().map(|p| near * p).collect();
        let r = register(&src, &dst, &no_ransac).unwrap();
        assert!(!r.ransac);
        // ICP slides along the box's faces slowly, so "pulled in" is: at least half-way.
        assert!(
            (r.transform.translation.vector - near.translation.vector).norm() < 0.01,
            "{:?}",
            r.transform
        );
        let far = Isometry3::new(Vector3::new(0.3, 0.0, 0.0), Vector3::zeros());
        let dst: Vec<_> = src.iter().map(|p| far * p).collect();
        let r = register(&src, &dst, &no_ransac).unwrap();
        assert!(!r.ransac && r.fitness == 0.0, "{r:?}");
        assert_eq!(r.transform, Isometry3::identity());
    }

    #[test]
    fn icp_refines_a_nearby_start() {
        // A 3 mm, 0.03 rad start error (less than the 4 mm point spacing, so the nearest
        // neighbours are the true correspondences and ICP lands on the exact transform).
        let src = object();
        let t = Isometry3::new(Vector3::new(0.003, 0.0, 0.0), Vector3::new(0.0, 0.0, 0.03));
        let dst: Vec<_> = src.iter().map(|p| t * p).collect();
        let f = icp(&src, &dst, &Isometry3::identity(), 0.02, 50);
        assert!((f.translation.vector - t.translation.vector).norm() < 1e-6);
        assert!(f.rotation.angle_to(&t.rotation) < 1e-6);
    }

    #[test]
    fn downsampling_keeps_one_point_per_voxel() {
        let p = vec![
            Point3::new(0.001, 0.001, 0.001),
            Point3::new(0.002, 0.002, 0.002),
            Point3::new(0.011, 0.0, 0.0),
        ];
        let d = voxel_downsample(&p, 0.005);
        assert_eq!(d.len(), 2);
        assert!((d[0] - Point3::new(0.0015, 0.0015, 0.0015)).norm() < 1e-12);
    }
}
