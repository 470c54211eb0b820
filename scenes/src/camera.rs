//! A simulated RGB-D camera (Intel RealSense D435i depth stream): a pinhole model whose depth
//! image is ray-cast against the world's colliders, per-pixel labels of what each ray hit, a
//! stereo depth-noise model whose error grows with the square of the distance, and segmented
//! per-object point clouds in the world frame.
//!
//! Camera frame: z along the optical axis, x to the image's right, y down (the OpenCV/RealSense
//! convention). Depth values are z-depths [m]; 0 means no return.
//!
//! Sources: D435i datasheet (Intel RealSense D400 series): depth field of view 87° × 58°,
//! native depth resolution 1280 × 720, stereo baseline 50 mm, depth range 0.3–3 m (we keep
//! returns from 0.1 m, the minimum range at lower resolutions). Depth RMS error of a stereo
//! camera: σ_z = z² · s / (f · b) with subpixel disparity error s ≈ 0.08 px (Intel's depth
//! tuning white paper), f the focal length in native pixels and b the baseline: 2.4 mm at 1 m,
//! 9.5 mm at 2 m (the datasheet promises < 2 % at 2 m).

use crate::world::{Tag, World};
use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use std::collections::BTreeMap;

/// Pinhole intrinsics of a depth image.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Intrinsics {
    pub width: usize,
    pub height: usize,
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
    /// Returns nearer than this are dropped [m].
    pub min_depth: f64,
    /// Rays are cast this far [m].
    pub max_depth: f64,
}

/// D435i native depth width [px] and horizontal field of view [rad].
const D435I_NATIVE_WIDTH: f64 = 1280.0;
const D435I_HFOV_DEG: f64 = 87.0;

impl Intrinsics {
    /// The D435i depth stream at 848 × 480 (its 16:9 mode), focal length from the 87° horizontal
    /// field of view (the vertical one then comes out at 56.5°, datasheet 58° ± 1°).
    pub fn d435i_848x480() -> Self {
        let fx = 424.0 / (D435I_HFOV_DEG.to_radians() * 0.5).tan();
        Self {
            width: 848,
            height: 480,
            fx,
            fy: fx,
            cx: 424.0,
            cy: 240.0,
            min_depth: 0.1,
            max_depth: 3.0,
        }
    }

    /// The same camera at `1/factor` of the resolution (e.g. 4 → 212 × 120), for speed.
    pub fn downsampled(&self, factor: usize) -> Self {
        let f = factor.max(1) as f64;
        Self {
            width: self.width / factor.max(1),
            height: self.height / factor.max(1),
            fx: self.fx / f,
            fy: self.fy / f,
            cx: self.cx / f,
            cy: self.cy / f,
            ..*self
        }
    }

    /// Direction of pixel (u, v)'s centre in the camera frame, with z = 1.
    pub fn pixel_ray(&self, u: usize, v: usize) -> Vector3<f64> {
        Vector3::new(
            (u as f64 + 0.5 - self.cx) / self.fx,
            (v as f64 + 0.5 - self.cy) / self.fy,
            1.0,
        )
    }

    /// Horizontal and vertical field of view [rad].
    pub fn fov(&self) -> (f64, f64) {
        (
            2.0 * (self.width as f64 * 0.5 / self.fx).atan(),
            2.0 * (self.height as f64 * 0.5 / self.fy).atan(),
        )
    }
}

/// Stereo depth noise: σ_z = z² · subpixel / (focal_native · baseline). In a TOML table a
/// missing field keeps its default and an unknown one is an error.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DepthNoise {
    /// Stereo baseline [m] (D435i: 50 mm).
    pub baseline: f64,
    /// RMS subpixel disparity error [px] (Intel: ≈ 0.08 for well-textured scenes).
    pub subpixel: f64,
    /// Focal length at the native stereo resolution [px].
    pub focal_native: f64,
}

impl Default for DepthNoise {
    fn default() -> Self {
        Self {
            baseline: 0.050,
            subpixel: 0.08,
            focal_native: D435I_NATIVE_WIDTH * 0.5 / (D435I_HFOV_DEG.to_radians() * 0.5).tan(),
        }
    }
}

impl DepthNoise {
    /// RMS depth error at z-depth `z` [m].
    pub fn sigma(&self, z: f64) -> f64 {
        z * z * self.subpixel / (self.focal_native * self.baseline)
    }
}

/// A camera placed in the world.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    pub intrinsics: Intrinsics,
    pub world_t_camera: Isometry3<f64>,
}

impl Camera {
    /// A camera at `eye` looking at `target`, image "up" towards world +z.
    pub fn looking_at(intrinsics: Intrinsics, eye: Point3<f64>, target: Point3<f64>) -> Self {
        let z = (target - eye).normalize();
        let up = Vector3::z();
        let x = z.cross(&up).try_normalize(1e-9).unwrap_or_else(Vector3::x); // image right
        let y = z.cross(&x); // image down
        let rot =
            UnitQuaternion::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(
                nalgebra::Matrix3::from_columns(&[x, y, z]),
            ));
        Self {
            intrinsics,
            world_t_camera: Isometry3::from_parts(eye.coords.into(), rot),
        }
    }

    /// The project's default: a D435i on the robot's head, 0.7 m above the table at the torso,
    /// looking at the middle of the table front (0.45 m ahead), at 1/4 resolution (212 × 120).
    pub fn head_mounted() -> Self {
        Self::looking_at(
            Intrinsics::d435i_848x480().downsampled(4),
            Point3::new(0.0, 0.0, 0.70),
            Point3::new(0.45, 0.0, 0.0),
        )
    }
}

/// A rendered depth image with per-pixel labels (row-major, `v * width + u`).
#[derive(Debug, Clone, PartialEq)]
pub struct DepthImage {
    pub intrinsics: Intrinsics,
    pub world_t_camera: Isometry3<f64>,
    /// z-depth [m], 0 = no return.
    pub depth: Vec<f32>,
    /// What each pixel's ray hit.
    pub labels: Vec<Option<Tag>>,
}

/// Ray-casts a noise-free depth image of `world`. The world must have stepped at least once
/// since its last collider was added (ray queries use the broad phase of the last step).
pub fn render(world: &World, camera: &Camera) -> DepthImage {
    render_impl(world, camera, true)
}

/// [`render`] as if the robot were out of the camera's view: its links neither return depth
/// nor hide what lies behind them.
pub fn render_without_robot(world: &World, camera: &Camera) -> DepthImage {
    render_impl(world, camera, false)
}

fn render_impl(world: &World, camera: &Camera, robot: bool) -> DepthImage {
    let k = &camera.intrinsics;
    let origin = Point3::from(camera.world_t_camera.translation.vector);
    let mut depth = vec![0.0f32; k.width * k.height];
    let mut labels = vec![None; k.width * k.height];
    for v in 0..k.height {
        for u in 0..k.width {
            let d_cam = k.pixel_ray(u, v);
            let dir = camera.world_t_camera.rotation * d_cam;
            let reach = k.max_depth * d_cam.norm();
            let hit = if robot {
                world.cast_ray(&origin, &dir, reach)
            } else {
                world.cast_ray_without_robot(&origin, &dir, reach)
            };
            if let Some(hit) = hit {
                let z = hit.distance / d_cam.norm();
                if z >= k.min_depth {
                    depth[v * k.width + u] = z as f32;
                    labels[v * k.width + u] = Some(hit.tag);
                }
            }
        }
    }
    DepthImage {
        intrinsics: *k,
        world_t_camera: camera.world_t_camera,
        depth,
        labels,
    }
}

impl DepthImage {
    /// A binary PPM (P6) picture for a look at a scene: each pixel the colour `colour` gives
    /// its label, darker with depth (no return is black). Development aid: snapshots of trials.
    pub fn to_ppm(&self, colour: impl Fn(Option<Tag>) -> [u8; 3]) -> Vec<u8> {
        let (w, h) = (self.intrinsics.width, self.intrinsics.height);
        let mut out = format!("P6\n{w} {h}\n255\n").into_bytes();
        for (z, label) in self.depth.iter().zip(&self.labels) {
            let shade = if *z > 0.0 {
                (1.3 - *z as f64 * 1.2).clamp(0.2, 1.0)
            } else {
                0.0
            };
            out.extend(colour(*label).map(|c| (c as f64 * shade) as u8));
        }
        out
    }

    /// Adds stereo depth noise in place; `standard_normal` yields N(0, 1) samples (the caller
    /// owns the seeded generator, so the noise is deterministic per trial).
    pub fn add_noise(&mut self, noise: &DepthNoise, standard_normal: &mut dyn FnMut() -> f64) {
        for z in self.depth.iter_mut().filter(|z| **z > 0.0) {
            let zf = *z as f64;
            *z = (zf + noise.sigma(zf) * standard_normal()).max(0.0) as f32;
        }
    }

    /// World point of pixel (u, v), if it has a return.
    pub fn point(&self, u: usize, v: usize) -> Option<Point3<f64>> {
        let z = self.depth[v * self.intrinsics.width + u] as f64;
        (z > 0.0).then(|| self.world_t_camera * Point3::from(self.intrinsics.pixel_ray(u, v) * z))
    }

    /// Per-object point clouds in the world frame (object index → points).
    pub fn object_clouds(&self) -> BTreeMap<usize, Vec<Point3<f64>>> {
        let mut out: BTreeMap<usize, Vec<Point3<f64>>> = BTreeMap::new();
        for v in 0..self.intrinsics.height {
            for u in 0..self.intrinsics.width {
                if let Some(Tag::Object(i)) = self.labels[v * self.intrinsics.width + u]
                    && let Some(p) = self.point(u, v)
                {
                    out.entry(i).or_default().push(p);
                }
            }
        }
        out
    }
}

/// Snapshot colours for [`DepthImage::to_ppm`]: objects in four warm colours by index, each
/// finger of either hand its own colour, the rest of the robot blue, table and floor grey.
pub fn label_colour(robot: &crate::robot::RobotModel, label: Option<Tag>) -> [u8; 3] {
    match label {
        Some(Tag::Object(o)) => [
            [255, 40, 40],
            [200, 120, 60],
            [230, 200, 120],
            [120, 200, 90],
        ][o % 4],
        Some(Tag::Robot(l)) => {
            let n = &robot.kinematics.links()[l].name;
            [
                ("thumb", [60, 230, 60]),
                ("index", [250, 230, 50]),
                ("middle", [50, 230, 230]),
                ("ring", [230, 60, 230]),
                ("pinky", [255, 150, 0]),
            ]
            .iter()
            .find(|(f, _)| n.contains(f))
            .map(|(_, c)| *c)
            .unwrap_or([90, 90, 255])
        }
        Some(_) => [170, 170, 170],
        None => [0, 0, 0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::PhysicsConfig;
    use crate::objects::ObjectSpec;

    #[test]
    fn ppm_snapshot_has_one_shaded_pixel_per_ray() {
        let img = DepthImage {
            intrinsics: Intrinsics {
                width: 2,
                height: 2,
                ..Intrinsics::d435i_848x480()
            },
            world_t_camera: Isometry3::identity(),
            depth: vec![0.5, 0.0, 0.5, 2.0],
            labels: vec![Some(Tag::Table), None, Some(Tag::Floor), Some(Tag::Table)],
        };
        let (w, h) = (img.intrinsics.width, img.intrinsics.height);
        assert_eq!(w * h, 4);
        let ppm = img.to_ppm(|l| {
            if l == Some(Tag::Table) {
                [200, 100, 0]
            } else {
                [50, 50, 50]
            }
        });
        let header = format!("P6\n{w} {h}\n255\n");
        assert!(ppm.starts_with(header.as_bytes()));
        let px = &ppm[header.len()..];
        assert_eq!(px.len(), 12);
        assert_eq!(&px[0..3], &[140, 70, 0], "0.5 m: shade 0.7");
        assert_eq!(&px[3..6], &[0, 0, 0], "no return is black");
        assert_eq!(&px[9..12], &[40, 20, 0], "far: shade floor 0.2");
    }

    #[test]
    fn d435i_field_of_view_matches_the_datasheet() {
        let (h, v) = Intrinsics::d435i_848x480().fov();
        assert!((h.to_degrees() - 87.0).abs() < 0.01);
        assert!((v.to_degrees() - 58.0).abs() < 2.0, "{}", v.to_degrees());
        let s = DepthNoise::default();
        assert!((s.sigma(1.0) - 0.0024).abs() < 2e-4 && s.sigma(2.0) < 0.02 * 2.0);
    }

    #[test]
    fn depth_of_the_table_and_an_object_and_their_clouds() {
        let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
        let half = [0.04, 0.03, 0.05];
        let id = w
            .add_object(ObjectSpec::cuboid(
                "box",
                half,
                0.2,
                0.8,
                Isometry3::translation(0.6, 0.3, 0.05),
            ))
            .unwrap();
        w.step();
        // Straight down from 0.8 m above the table, away from the robot.
        let k = Intrinsics::d435i_848x480().downsampled(8);
        let cam = Camera::looking_at(
            k,
            Point3::new(0.6, 0.3, 0.8),
            Point3::new(0.6, 0.30001, 0.0),
        );
        let img = render(&w, &cam);
        let centre = (k.height / 2) * k.width + k.width / 2;
        assert_eq!(img.labels[centre], Some(Tag::Object(id)));
        assert!(
            (img.depth[centre] as f64 - 0.7).abs() < 2e-3,
            "box top at 0.7 m: {}",
            img.depth[centre]
        );
        // A pixel ~0.19 m off the box: the table top, 0.8 m down (z-depth is along the axis).
        let side = (k.height / 2) * k.width + k.width * 3 / 8;
        assert_eq!(img.labels[side], Some(Tag::Table));
        assert!(
            (img.depth[side] as f64 - 0.8).abs() < 2e-3,
            "{}",
            img.depth[side]
        );
        // Every box point lies on the box's top face (seen from above).
        let clouds = img.object_clouds();
        let pts = &clouds[&id];
        assert!(pts.len() > 10);
        for p in pts {
            assert!(
                (p.z - 0.1).abs() < 2e-3
                    && (p.x - 0.6).abs() <= half[0] + 2e-3
                    && (p.y - 0.3).abs() <= half[1] + 2e-3,
                "{p:?}"
            );
        }
        // Noise: deterministic given the sampler.
        let mut a = img.clone();
        let mut b = img.clone();
        let seq = |s: &mut u64| {
            *s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((*s >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 3.4
        };
        let (mut s1, mut s2) = (1u64, 1u64);
        a.add_noise(&DepthNoise::default(), &mut || seq(&mut s1));
        b.add_noise(&DepthNoise::default(), &mut || seq(&mut s2));
        assert_eq!(a.depth, b.depth);
        assert_ne!(a.depth, img.depth);
    }
}
