//! Rigid fits to corresponding point sets: the weighted Kabsch/Umeyama solution
//! ([`fit_rigid`]) and ORION's per-step SE(3) object motion fitted to tracked keypoints
//! ([`fit_motion`]).
//!
//! ORION (appendix, "Implementation of SE(3) optimization"; OKAMI's `LieBundleOptimization`)
//! fits, for each pair of consecutive frames, a rotation `R_t` and translation `t_t` such that
//! the centroid-centred keypoints of frame `t` rotated by `R_t` plus `t_t` match frame `t + 1`,
//! residuals weighted 1.0 for visible and 0.1 for occluded keypoints, and optimises it by
//! gradient descent in two stages (rotation only, then rotation and translation) because the
//! joint descent leaves the rotation stuck near its initial value. Here each stage is solved in
//! closed form, which is that objective's exact minimiser: stage 1 the rotation from the
//! weighted, centred point sets (Kabsch, SVD), stage 2 the translation given that rotation.
//! ORION's smoothness term on consecutive relative rotations is not used (adaptation: without
//! it the fit is the per-pair least-squares motion, which the tests check exactly).

use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};

/// Weight of a visible keypoint's residual (ORION/OKAMI `LieBundleOptimization`).
pub const VISIBLE_WEIGHT: f64 = 1.0;
/// Weight of an occluded keypoint's residual (same source).
pub const OCCLUDED_WEIGHT: f64 = 0.1;

/// Weighted centroid of points (`None` when the weights sum to zero or lengths differ).
fn centroid(p: &[Point3<f64>], w: &[f64]) -> Option<Point3<f64>> {
    let sw: f64 = w.iter().sum();
    if p.len() != w.len() || sw <= 0.0 {
        return None;
    }
    Some(Point3::from(
        p.iter()
            .zip(w)
            .fold(Vector3::zeros(), |a, (p, w)| a + p.coords * *w)
            / sw,
    ))
}

/// Stage 1: the rotation that best maps the centred `src` onto the centred `dst` (weighted
/// Kabsch via SVD, with the reflection case corrected).
pub fn fit_rotation(src: &[Point3<f64>], dst: &[Point3<f64>], w: &[f64]) -> Option<Rotation3<f64>> {
    if src.len() != dst.len() || src.len() != w.len() || src.is_empty() {
        return None;
    }
    let cs = centroid(src, w)?;
    let cd = centroid(dst, w)?;
    let mut h = Matrix3::zeros();
    for ((s, d), w) in src.iter().zip(dst).zip(w) {
        h += (s - cs) * (d - cd).transpose() * *w;
    }
    let svd = h.svd(true, true);
    let (u, vt) = (svd.u?, svd.v_t?);
    let mut d = Matrix3::identity();
    if (vt.transpose() * u.transpose()).determinant() < 0.0 {
        d[(2, 2)] = -1.0;
    }
    let r = vt.transpose() * d * u.transpose();
    Some(Rotation3::from_matrix_unchecked(r))
}

/// The rigid transform `T` minimising `Σ w_i ‖T·src_i − dst_i‖²`: stage 1 the rotation
/// ([`fit_rotation`]), stage 2 the translation given it (the weighted centroid difference).
pub fn fit_rigid(src: &[Point3<f64>], dst: &[Point3<f64>], w: &[f64]) -> Option<Isometry3<f64>> {
    let r = fit_rotation(src, dst, w)?;
    let cs = centroid(src, w)?;
    let cd = centroid(dst, w)?;
    let t = cd.coords - r * cs.coords;
    Some(Isometry3::from_parts(
        Translation3::from(t),
        UnitQuaternion::from_rotation_matrix(&r),
    ))
}

/// ORION's object motion over a step: `tracks[k][i]` is keypoint `i` at the step's frame `k`,
/// `weights[k][i]` its residual weight ([`VISIBLE_WEIGHT`] or [`OCCLUDED_WEIGHT`]). Returns,
/// per frame, the motion from the step's first frame (`motion[0]` = identity), composed from
/// the consecutive-frame fits. `None` if a frame has fewer than three weighted keypoints.
pub fn fit_motion(
    tracks: &[Vec<Point3<f64>>],
    weights: &[Vec<f64>],
) -> Option<Vec<Isometry3<f64>>> {
    if tracks.is_empty() || tracks.len() != weights.len() {
        return None;
    }
    let mut out = vec![Isometry3::identity()];
    for k in 1..tracks.len() {
        let w: Vec<f64> = weights[k - 1]
            .iter()
            .zip(&weights[k])
            .map(|(a, b)| a.min(*b))
            .collect();
        if w.iter().filter(|w| **w > 0.0).count() < 3 {
            return None;
        }
        let step = fit_rigid(&tracks[k - 1], &tracks[k], &w)?;
        out.push(step * out[k - 1]);
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cloud() -> Vec<Point3<f64>> {
        (0..30)
            .map(|i| {
                let a = i as f64 * 0.7;
                Point3::new(
                    0.05 * a.cos(),
                    0.03 * (1.3 * a).sin(),
                    0.02 * (i % 5) as f64,
                )
            })
            .collect()
    }

    #[test]
    fn kabsch_recovers_a_known_transform() {
        let src = cloud();
        let t = Isometry3::new(Vector3::new(0.3, -0.1, 0.2), Vector3::new(0.4, -1.1, 2.0));
        let dst: Vec<_> = src.iter().map(|p| t * p).collect();
        let w = vec![1.0; src.len()];
        let f = fit_rigid(&src, &dst, &w).unwrap();
        assert!((f.translation.vector - t.translation.vector).norm() < 1e-9);
        assert!(f.rotation.angle_to(&t.rotation) < 1e-9);
    }

    #[test]
    fn fit_motion_composes_consecutive_fits() {
        let src = cloud();
        let steps: Vec<Isometry3<f64>> = (0..6)
            .map(|k| {
                Isometry3::new(
                    Vector3::new(0.02 * k as f64, 0.01, -0.005 * k as f64),
                    Vector3::new(0.0, 0.0, 0.3 * k as f64),
                )
            })
            .collect();
        let tracks: Vec<Vec<Point3<f64>>> = steps
            .iter()
            .map(|t| src.iter().map(|p| t * p).collect())
            .collect();
        // Half the keypoints occluded in frame 3: the fit still holds (they are exact).
        let weights: Vec<Vec<f64>> = (0..6)
            .map(|k| {
                (0..src.len())
                    .map(|i| {
                        if k == 3 && i % 2 == 0 {
                            OCCLUDED_WEIGHT
                        } else {
                            VISIBLE_WEIGHT
                        }
                    })
                    .collect()
            })
            .collect();
        let m = fit_motion(&tracks, &weights).unwrap();
        for (k, mk) in m.iter().enumerate() {
            let expect = steps[k] * steps[0].inverse();
            assert!((mk.translation.vector - expect.translation.vector).norm() < 1e-9);
            assert!(mk.rotation.angle_to(&expect.rotation) < 1e-9, "frame {k}");
        }
    }

    #[test]
    fn a_fit_with_too_few_points_is_none() {
        let p = vec![Point3::origin(), Point3::new(1.0, 0.0, 0.0)];
        assert!(fit_motion(&[p.clone(), p], &[vec![1.0; 2], vec![1.0; 2]]).is_none());
    }
}
