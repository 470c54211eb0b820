//! Kinematic model of any URDF robot (f64, nalgebra): the link tree, forward kinematics of every
//! link, geometric Jacobians, joint limits and mimic joints.
//!
//! The configuration vector `q` holds one value per *independent* movable joint (revolute,
//! continuous or prismatic joints without `<mimic>`), in the order the joints appear in the URDF.
//! A mimic joint's value is `multiplier · q[source] + offset`; its motion is accumulated into the
//! source joint's Jacobian column, scaled by the multiplier.

use nalgebra::{
    Isometry3, Matrix3, Matrix6xX, Point3, Translation3, Unit, UnitQuaternion, Vector3,
};
use std::collections::HashMap;

/// A URDF that cannot be turned into a kinematic model. Each variant names the element at fault.
#[derive(Debug, thiserror::Error)]
pub enum KinematicsError {
    #[error("{source_name}: not a valid URDF: {message}")]
    Parse {
        source_name: String,
        message: String,
    },
    #[error(
        "{source_name}: joint '{joint}' names {role} link '{link}', which the URDF does not define"
    )]
    UnknownLink {
        source_name: String,
        joint: String,
        role: &'static str,
        link: String,
    },
    #[error(
        "{source_name}: link '{link}' is the child of more than one joint ('{first}' and '{second}')"
    )]
    TwoParents {
        source_name: String,
        link: String,
        first: String,
        second: String,
    },
    #[error(
        "{source_name}: expected exactly one root link (a link that is no joint's child), found {found:?}"
    )]
    Root {
        source_name: String,
        found: Vec<String>,
    },
    #[error(
        "{source_name}: joint '{joint}' has type {kind}, expected fixed, revolute, continuous or prismatic"
    )]
    UnsupportedJoint {
        source_name: String,
        joint: String,
        kind: String,
    },
    #[error("{source_name}: joint '{joint}' <axis xyz>: expected a finite, non-zero direction")]
    BadAxis { source_name: String, joint: String },
    #[error("{source_name}: {element} <origin>: expected finite xyz and rpy")]
    BadOrigin {
        source_name: String,
        element: String,
    },
    #[error("{source_name}: link '{link}' <collision> {what}: expected finite sizes > 0")]
    BadGeometry {
        source_name: String,
        link: String,
        what: String,
    },
    #[error(
        "{source_name}: link '{link}' moves (child of joint '{joint}') but has no mass: expected <inertial> with mass > 0"
    )]
    Massless {
        source_name: String,
        link: String,
        joint: String,
    },
    #[error(
        "{source_name}: joint '{joint}' <limit> lower {lower}, upper {upper}: expected finite values with lower ≤ upper"
    )]
    BadLimit {
        source_name: String,
        joint: String,
        lower: f64,
        upper: f64,
    },
    #[error(
        "{source_name}: joint '{joint}' <mimic joint='{mimicked}'>: expected the name of a movable joint"
    )]
    BadMimic {
        source_name: String,
        joint: String,
        mimicked: String,
    },
    #[error(
        "{source_name}: link '{link}' <collision> uses {what}, expected box, cylinder, sphere or capsule"
    )]
    UnsupportedGeometry {
        source_name: String,
        link: String,
        what: String,
    },
    #[error("{source_name}: link '{link}' <inertial>: {message}")]
    BadInertial {
        source_name: String,
        link: String,
        message: String,
    },
}

/// Type of a joint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    Fixed,
    Revolute,
    Continuous,
    Prismatic,
}

impl JointKind {
    /// Revolute or continuous.
    pub fn is_rotational(self) -> bool {
        matches!(self, JointKind::Revolute | JointKind::Continuous)
    }
}

/// How a joint's value is obtained from the configuration vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointDrive {
    /// Not movable.
    Fixed,
    /// An independent coordinate: `q[dof]`.
    Dof(usize),
    /// `multiplier · q[dof] + offset` (a URDF mimic joint, chains resolved to the independent source).
    Mimic {
        dof: usize,
        multiplier: f64,
        offset: f64,
    },
}

/// A collision primitive in its link's frame (a cylinder followed by the two spheres of its
/// radius on its end faces is read as the capsule they make). Cylinders and capsules lie along
/// the local z axis;
/// a capsule's `length` is the distance between its two hemisphere centres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    Box { half_extents: Vector3<f64> },
    Cylinder { radius: f64, length: f64 },
    Capsule { radius: f64, length: f64 },
    Sphere { radius: f64 },
}

impl Shape {
    /// The support function: the largest `direction · p` over the points `p` of the shape
    /// placed at `pose` (world units; `direction` need not be unit length). With `direction`
    /// = −z it is minus the shape's lowest height, the clearance check of a hand above a table.
    pub fn reach(&self, pose: &Isometry3<f64>, direction: &Vector3<f64>) -> f64 {
        let c = pose.translation.vector.dot(direction);
        // The direction in the shape's frame.
        let d = pose.rotation.inverse_transform_vector(direction);
        match *self {
            Shape::Box { half_extents } => c + d.abs().dot(&half_extents),
            Shape::Sphere { radius } => c + radius * d.norm(),
            Shape::Capsule { radius, length } => c + d.z.abs() * length / 2.0 + radius * d.norm(),
            Shape::Cylinder { radius, length } => {
                c + d.z.abs() * length / 2.0 + radius * (d.x * d.x + d.y * d.y).sqrt()
            }
        }
    }

    /// A point of the shape placed at `pose` where [`Shape::reach`] is attained (world
    /// frame): `direction · support_point = reach`. Where the support is a face or an edge
    /// (a component of the direction is zero in the shape's frame) it picks one of its points
    /// (the `+` side). Its velocity along `direction` is the rate of change of `reach`, which
    /// makes it the point a clearance gradient differentiates.
    pub fn support_point(&self, pose: &Isometry3<f64>, direction: &Vector3<f64>) -> Point3<f64> {
        let d = pose.rotation.inverse_transform_vector(direction);
        let sign = |v: f64| if v < 0.0 { -1.0 } else { 1.0 };
        let unit = |v: Vector3<f64>| {
            let n = v.norm();
            if n > 0.0 { v / n } else { Vector3::zeros() }
        };
        let local = match *self {
            Shape::Box { half_extents } => Vector3::new(
                sign(d.x) * half_extents.x,
                sign(d.y) * half_extents.y,
                sign(d.z) * half_extents.z,
            ),
            Shape::Sphere { radius } => radius * unit(d),
            Shape::Capsule { radius, length } => {
                Vector3::new(0.0, 0.0, sign(d.z) * length / 2.0) + radius * unit(d)
            }
            Shape::Cylinder { radius, length } => {
                Vector3::new(0.0, 0.0, sign(d.z) * length / 2.0)
                    + radius * unit(Vector3::new(d.x, d.y, 0.0))
            }
        };
        pose * Point3::from(local)
    }
}

/// Mass properties of a link, in its frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertial {
    pub mass: f64,
    /// Centre of mass and principal frame orientation.
    pub com: Isometry3<f64>,
    /// Inertia tensor about the com, in the `com` frame [kg·m²].
    pub inertia: Matrix3<f64>,
}

/// A link of the tree.
#[derive(Debug, Clone)]
pub struct Link {
    pub name: String,
    /// Joint whose child this link is (`None` for the root).
    pub parent_joint: Option<usize>,
    pub inertial: Inertial,
    pub collisions: Vec<(Isometry3<f64>, Shape)>,
}

/// A joint of the tree.
#[derive(Debug, Clone)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    pub parent: usize,
    pub child: usize,
    /// Pose of the joint frame (= the child link frame at zero motion) in the parent link frame.
    pub origin: Isometry3<f64>,
    /// Motion axis in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    pub lower: f64,
    pub upper: f64,
    /// Velocity limit [rad/s or m/s] (infinite if the URDF gives none).
    pub velocity: f64,
    /// Effort limit [N·m or N] (infinite if the URDF gives none).
    pub effort: f64,
    pub drive: JointDrive,
}

/// Kinematic tree built from a URDF.
#[derive(Debug, Clone)]
pub struct KinematicModel {
    pub name: String,
    links: Vec<Link>,
    joints: Vec<Joint>,
    /// Joints sorted so that every joint comes after the joint of its parent link.
    order: Vec<usize>,
    /// Joint index of each independent coordinate.
    dofs: Vec<usize>,
    link_index: HashMap<String, usize>,
    joint_index: HashMap<String, usize>,
}

fn finite_pose(p: &urdf_rs::Pose) -> bool {
    p.xyz.0.iter().chain(p.rpy.0.iter()).all(|v| v.is_finite())
}

fn iso(p: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = p.xyz.0;
    let [r, pi, ya] = p.rpy.0;
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, pi, ya),
    )
}

/// How far [m] a sphere's centre may lie from a cylinder's end-face centre, and its radius from
/// the cylinder's, for the three to be read as one capsule: the URDF text's 1e-9 m resolution
/// with room for the rounding of the origins' angles.
const CAPSULE_FUSE_TOLERANCE: f64 = 1e-7;

/// Reads a cylinder followed by two spheres of its radius centred on its two end faces as the
/// one capsule they make (their union is exactly that capsule): how a capsule is written in
/// URDF 1.0's own shapes (`description`), read back as one collider. Other shapes pass as they
/// are, in their order.
fn fuse_capsules(shapes: Vec<(Isometry3<f64>, Shape)>) -> Vec<(Isometry3<f64>, Shape)> {
    let end_sphere = |pose: &Isometry3<f64>,
                      radius: f64,
                      end: Point3<f64>,
                      s: &(Isometry3<f64>, Shape)| {
        matches!(s.1, Shape::Sphere { radius: r } if (r - radius).abs() <= CAPSULE_FUSE_TOLERANCE)
            && (s.0.translation.vector - (pose * end).coords).norm() <= CAPSULE_FUSE_TOLERANCE
    };
    let mut out = Vec::with_capacity(shapes.len());
    let mut i = 0;
    while i < shapes.len() {
        if let (Shape::Cylinder { radius, length }, Some(a), Some(b)) =
            (shapes[i].1, shapes.get(i + 1), shapes.get(i + 2))
        {
            let pose = &shapes[i].0;
            let top = Point3::new(0.0, 0.0, length * 0.5);
            let bottom = Point3::new(0.0, 0.0, -length * 0.5);
            if end_sphere(pose, radius, top, a) && end_sphere(pose, radius, bottom, b)
                || end_sphere(pose, radius, bottom, a) && end_sphere(pose, radius, top, b)
            {
                out.push((*pose, Shape::Capsule { radius, length }));
                i += 3;
                continue;
            }
        }
        out.push(shapes[i]);
        i += 1;
    }
    out
}

mod fk;
mod urdf;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::DEFAULT_URDF;
    use nalgebra::Point3;
    use rand::{Rng, SeedableRng};

    #[test]
    fn a_cylinder_and_its_two_end_spheres_are_read_as_one_capsule() {
        let pose = Isometry3::from_parts(
            Translation3::new(0.1, -0.02, 0.3),
            UnitQuaternion::from_euler_angles(0.3, -0.7, 1.1),
        );
        let cylinder = Shape::Cylinder {
            radius: 0.01,
            length: 0.05,
        };
        let sphere = |r: f64, z: f64| {
            (
                pose * Translation3::new(0.0, 0.0, z),
                Shape::Sphere { radius: r },
            )
        };
        let cube = (
            Isometry3::identity(),
            Shape::Box {
                half_extents: Vector3::repeat(0.01),
            },
        );
        let fused = fuse_capsules(vec![
            cube,
            (pose, cylinder),
            sphere(0.01, 0.025),
            sphere(0.01, -0.025),
            cube,
        ]);
        assert_eq!(fused.len(), 3);
        assert_eq!(
            fused[1],
            (
                pose,
                Shape::Capsule {
                    radius: 0.01,
                    length: 0.05
                }
            )
        );
        assert_eq!(fused[2], cube);
        // The spheres in the other order fuse too.
        let swapped = fuse_capsules(vec![
            (pose, cylinder),
            sphere(0.01, -0.025),
            sphere(0.01, 0.025),
        ]);
        assert!(matches!(swapped[..], [(_, Shape::Capsule { .. })]));
        // Not a capsule: a sphere of another radius, one off the end face, or only one sphere.
        for shapes in [
            vec![(pose, cylinder), sphere(0.012, 0.025), sphere(0.01, -0.025)],
            vec![(pose, cylinder), sphere(0.01, 0.026), sphere(0.01, -0.025)],
            vec![(pose, cylinder), sphere(0.01, 0.025), cube],
        ] {
            let n = shapes.len();
            let out = fuse_capsules(shapes.clone());
            assert_eq!(out, shapes, "fused {n} shapes that are no capsule");
        }
    }

    /// Points on a shape's surface in its frame, on a regular parameter grid.
    fn surface_samples(shape: &Shape) -> Vec<Vector3<f64>> {
        let mut out = vec![];
        let n = 48;
        for i in 0..=n {
            for j in 0..=n {
                let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
                let (th, ph) = (u * std::f64::consts::TAU, v * std::f64::consts::PI);
                match *shape {
                    Shape::Box { half_extents: h } => {
                        let a = 2.0 * u - 1.0;
                        let b = 2.0 * v - 1.0;
                        for s in [-1.0, 1.0] {
                            out.push(Vector3::new(s * h.x, a * h.y, b * h.z));
                            out.push(Vector3::new(a * h.x, s * h.y, b * h.z));
                            out.push(Vector3::new(a * h.x, b * h.y, s * h.z));
                        }
                    }
                    Shape::Sphere { radius: r } => out
                        .push(r * Vector3::new(ph.sin() * th.cos(), ph.sin() * th.sin(), ph.cos())),
                    Shape::Capsule {
                        radius: r,
                        length: l,
                    } => {
                        let s =
                            r * Vector3::new(ph.sin() * th.cos(), ph.sin() * th.sin(), ph.cos());
                        out.push(s + Vector3::z() * l / 2.0);
                        out.push(s - Vector3::z() * l / 2.0);
                    }
                    Shape::Cylinder {
                        radius: r,
                        length: l,
                    } => {
                        out.push(Vector3::new(r * th.cos(), r * th.sin(), (v - 0.5) * l));
                    }
                }
            }
        }
        out
    }

    #[test]
    fn shape_reach_is_the_support_function() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(5);
        let shapes = [
            Shape::Box {
                half_extents: Vector3::new(0.01, 0.02, 0.03),
            },
            Shape::Sphere { radius: 0.015 },
            Shape::Capsule {
                radius: 0.008,
                length: 0.04,
            },
            Shape::Cylinder {
                radius: 0.012,
                length: 0.05,
            },
        ];
        for shape in &shapes {
            let pts = surface_samples(shape);
            for _ in 0..20 {
                let pose = Isometry3::new(
                    Vector3::new(
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                        0.3,
                    ),
                    Vector3::new(
                        rng.random_range(-2.0..2.0),
                        rng.random_range(-2.0..2.0),
                        1.0,
                    ),
                );
                let dir = Vector3::new(
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                ) * 2.0;
                let reach = shape.reach(&pose, &dir);
                // The support point attains it.
                let sp = shape.support_point(&pose, &dir);
                assert!(
                    (sp.coords.dot(&dir) - reach).abs() < 1e-12,
                    "{shape:?}: support point {} vs reach {reach}",
                    sp.coords.dot(&dir)
                );
                // And lies on the shape (within the samples' spacing).
                let near = pts
                    .iter()
                    .map(|p| (pose * Point3::from(*p) - sp).norm())
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    near < 3e-3,
                    "{shape:?}: support point {near} m off the surface"
                );
                let best = pts
                    .iter()
                    .map(|p| (pose * Point3::from(*p)).coords.dot(&dir))
                    .fold(f64::NEG_INFINITY, f64::max);
                // No sample beyond the support; the grid's densest sample within its spacing.
                assert!(
                    best <= reach + 1e-12,
                    "{shape:?}: sample {best} > reach {reach}"
                );
                assert!(
                    best > reach - 2e-3 * dir.norm(),
                    "{shape:?}: {best} vs {reach}"
                );
            }
        }
        // A unit cube's top face at z = 1 + 0.5, rotated 45° about z: its lowest point.
        let cube = Shape::Box {
            half_extents: Vector3::repeat(0.5),
        };
        let pose = Isometry3::new(Vector3::new(0.0, 0.0, 1.0), Vector3::z() * 0.785);
        assert!((-cube.reach(&pose, &-Vector3::z()) - 0.5).abs() < 1e-12);
    }

    fn model() -> KinematicModel {
        KinematicModel::from_urdf_str(DEFAULT_URDF, "default").unwrap()
    }

    fn random_q(m: &KinematicModel, rng: &mut impl Rng) -> Vec<f64> {
        let (lo, hi) = m.dof_limits();
        lo.iter()
            .zip(&hi)
            .map(|(l, h)| rng.random_range(l.max(-3.0)..=h.min(3.0)))
            .collect()
    }

    #[test]
    fn counts_dofs_and_mimics() {
        let m = model();
        assert_eq!(m.ndof(), 24, "2 × (6 arm + 6 hand actuators)");
        let mimics = m
            .joints()
            .iter()
            .filter(|j| matches!(j.drive, JointDrive::Mimic { .. }))
            .count();
        assert_eq!(mimics, 12);
    }

    #[test]
    fn arm_reach_matches_datasheet() {
        // With the arm stretched (joint 2 = -offset... found numerically): the flange is at most
        // 256 + 210 + 144 = 610 mm from the shoulder (joint 2 axis point).
        let m = model();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let sh = m.link_id("left_link2").unwrap();
        let fl = m.link_id("left_link6").unwrap();
        let mut best: f64 = 0.0;
        for _ in 0..20000 {
            let q = random_q(&m, &mut rng);
            let p = m.fk(&q);
            best = best.max((p[fl].translation.vector - p[sh].translation.vector).norm());
        }
        assert!(best <= 0.610 + 1e-9, "reach {best}");
        assert!(
            best > 0.59,
            "random search should get near full reach, got {best}"
        );
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let m = model();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for name in [
            "left_index_tip",
            "right_thumb_tip",
            "right_link6",
            "left_palm_center",
        ] {
            let link = m.link_id(name).unwrap();
            let pt = Vector3::new(0.01, -0.02, 0.03);
            for _ in 0..5 {
                let q = random_q(&m, &mut rng);
                let poses = m.fk(&q);
                let jac = m.jacobian(&poses, link, &pt);
                let h = 1e-6;
                for d in 0..m.ndof() {
                    let mut qp = q.clone();
                    qp[d] += h;
                    let mut qm = q.clone();
                    qm[d] -= h;
                    let (pp, pm) = (m.fk(&qp)[link], m.fk(&qm)[link]);
                    let lin = (pp * nalgebra::Point3::from(pt) - pm * nalgebra::Point3::from(pt))
                        / (2.0 * h);
                    let dr = pp.rotation * pm.rotation.inverse();
                    let ang = dr.scaled_axis() / (2.0 * h);
                    for r in 0..3 {
                        assert!((lin[r] - jac[(r, d)]).abs() < 1e-6, "{name} lin dof {d}");
                        assert!(
                            (ang[r] - jac[(r + 3, d)]).abs() < 1e-6,
                            "{name} ang dof {d}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn open_hand_matches_inspire_distances() {
        let m = model();
        let q = vec![0.0; m.ndof()];
        let p = m.fk(&q);
        let base = p[m.link_id("right_hand_base").unwrap()];
        let tip = |n: &str| {
            base.inverse_transform_point(&p[m.link_id(n).unwrap()].translation.vector.into())
                .coords
        };
        let thumb = tip("right_thumb_tip");
        let index = tip("right_index_tip");
        // dex-urdf FK of the real hand: |base→thumb tip| = 169 mm, thumb–index 134 mm,
        // |base→index tip| = 216 mm (our intermediate joint sits at its -0.045 rad mimic offset).
        assert!(
            (thumb.norm() - 0.169).abs() < 0.002,
            "thumb {}",
            thumb.norm()
        );
        assert!(
            ((thumb - index).norm() - 0.134).abs() < 0.003,
            "thumb–index {}",
            (thumb - index).norm()
        );
        assert!(
            (index.norm() - 0.216).abs() < 0.003,
            "index {}",
            index.norm()
        );
        // Left hand is the mirror image: index at -y, thumb at -y.
        let lb = p[m.link_id("left_hand_base").unwrap()];
        let li = lb
            .inverse_transform_point(
                &p[m.link_id("left_index_tip").unwrap()]
                    .translation
                    .vector
                    .into(),
            )
            .coords;
        assert!((li.y + index.y).abs() < 1e-9 && (li.x - index.x).abs() < 1e-9);
    }

    #[test]
    fn thumb_meets_index_as_on_the_real_hand() {
        // dex-urdf facts: the thumb and index tips come within ~3 mm at (yaw 1.21, pitch 0.30,
        // index 0.81 rad), and are 61 mm apart fully closed at yaw max.
        let m = model();
        for side in ["left", "right"] {
            let dist = |yaw: f64, pitch: f64, index: f64| {
                let mut q = vec![0.0; m.ndof()];
                q[m.dof_of(&format!("{side}_thumb_proximal_yaw_joint"))
                    .unwrap()] = yaw;
                q[m.dof_of(&format!("{side}_thumb_proximal_pitch_joint"))
                    .unwrap()] = pitch;
                q[m.dof_of(&format!("{side}_index_proximal_joint")).unwrap()] = index;
                let p = m.fk(&q);
                let t = p[m.link_id(&format!("{side}_thumb_tip")).unwrap()]
                    .translation
                    .vector;
                let i = p[m.link_id(&format!("{side}_index_tip")).unwrap()]
                    .translation
                    .vector;
                (t - i).norm()
            };
            assert!(
                dist(1.21, 0.30, 0.81) < 0.008,
                "{side} pinch {}",
                dist(1.21, 0.30, 0.81)
            );
            assert!(
                (dist(1.308, 0.6, 1.47) - 0.061).abs() < 0.005,
                "{side} closed {}",
                dist(1.308, 0.6, 1.47)
            );
            // Fingers flex towards the palm normal (+x of the hand base).
            let mut q = vec![0.0; m.ndof()];
            q[m.dof_of(&format!("{side}_index_proximal_joint")).unwrap()] = 1.0;
            let p = m.fk(&q);
            let base = p[m.link_id(&format!("{side}_hand_base")).unwrap()];
            let tip = base.inverse_transform_point(
                &p[m.link_id(&format!("{side}_index_tip")).unwrap()]
                    .translation
                    .vector
                    .into(),
            );
            assert!(tip.x > 0.03, "{side} index flexes to +x: {tip:?}");
        }
    }

    #[test]
    fn bad_urdfs_name_the_element() {
        let cases = [
            (
                "<robot name='r'><link name='a'/><joint name='j' type='fixed'><parent link='a'/><child link='zz'/></joint></robot>",
                "'zz'",
            ),
            (
                "<robot name='r'><link name='a'/><link name='b'/></robot>",
                "exactly one root",
            ),
            (
                "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 0'/><limit lower='0' upper='1' effort='1' velocity='1'/></joint></robot>",
                "'j' <axis",
            ),
            (
                "<robot name='r'><link name='a'><collision><geometry><mesh filename='x.stl'/></geometry></collision></link></robot>",
                "mesh 'x.stl'",
            ),
            (
                "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/><limit lower='0' upper='1' effort='1' velocity='1'/><mimic joint='nope'/></joint></robot>",
                "mimic joint='nope'",
            ),
            ("not xml", "not a valid URDF"),
            (
                "<robot name='r'><link name='a'/><link name='b'><inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link><joint name='j' type='revolute'><parent link='a'/><child link='b'/><limit lower='nan' upper='1' effort='1' velocity='1'/></joint></robot>",
                "'j' <limit",
            ),
            (
                "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/><limit lower='0' upper='1' effort='1' velocity='1'/></joint></robot>",
                "no mass",
            ),
            (
                "<robot name='r'><link name='a'><collision><geometry><box size='0 1 1'/></geometry></collision></link></robot>",
                "expected finite sizes",
            ),
            (
                "<robot name='r'><link name='a'/><link name='b'/><joint name='j' type='fixed'><origin xyz='inf 0 0'/><parent link='a'/><child link='b'/></joint></robot>",
                "joint 'j' <origin>",
            ),
        ];
        for (text, needle) in cases {
            let e = KinematicModel::from_urdf_str(text, "case.urdf")
                .unwrap_err()
                .to_string();
            assert!(e.contains("case.urdf") && e.contains(needle), "{e}");
        }
    }
}
