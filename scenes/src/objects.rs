//! Physical description of a manipulated or static object: shape, mass, friction, start pose.
//! The task object library (cartons, baskets, drawer, …) is built from these.

use nalgebra::{Isometry3, Point3, Vector3};
use serde::{Deserialize, Serialize};

/// A collision shape of an object, in the object's frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ObjectShape {
    Cuboid {
        half_extents: [f64; 3],
    },
    Sphere {
        radius: f64,
    },
    /// Cylinder along the object's z axis.
    Cylinder {
        radius: f64,
        half_height: f64,
    },
    /// Capsule along the object's z axis (half height of the segment between the sphere centres).
    Capsule {
        radius: f64,
        half_height: f64,
    },
    /// Convex hull of points [m].
    ConvexHull {
        points: Vec<[f64; 3]>,
    },
    /// Several shapes rigidly joined (a tray, a basket with real walls).
    Compound {
        parts: Vec<(PoseSpec, ObjectShape)>,
    },
}

/// A pose in files and specs: translation [m] and quaternion `x, y, z, w`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PoseSpec {
    pub translation: [f64; 3],
    pub rotation_xyzw: [f64; 4],
}

impl From<Isometry3<f64>> for PoseSpec {
    fn from(i: Isometry3<f64>) -> Self {
        let q = i.rotation.quaternion();
        Self {
            translation: i.translation.vector.into(),
            rotation_xyzw: [q.i, q.j, q.k, q.w],
        }
    }
}

impl ObjectShape {
    /// Radius of a sphere about the shape frame's origin that holds the whole shape [m].
    pub fn bounding_radius(&self) -> f64 {
        match self {
            ObjectShape::Cuboid { half_extents: h } => Vector3::from(*h).norm(),
            ObjectShape::Sphere { radius } => *radius,
            ObjectShape::Cylinder {
                radius,
                half_height,
            } => radius.hypot(*half_height),
            ObjectShape::Capsule {
                radius,
                half_height,
            } => radius + half_height,
            ObjectShape::ConvexHull { points } => points
                .iter()
                .map(|p| Vector3::from(*p).norm())
                .fold(0.0, f64::max),
            ObjectShape::Compound { parts } => parts
                .iter()
                .map(|(pose, shape)| {
                    Vector3::from(pose.translation).norm() + shape.bounding_radius()
                })
                .fold(0.0, f64::max),
        }
    }
}

impl PoseSpec {
    pub fn to_isometry(&self) -> Isometry3<f64> {
        let [x, y, z, w] = self.rotation_xyzw;
        Isometry3::from_parts(
            Vector3::from(self.translation).into(),
            nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z)),
        )
    }
}

/// How an object moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mobility {
    Dynamic,
    Fixed,
}

/// Everything the world needs to create an object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObjectSpec {
    pub name: String,
    pub shape: ObjectShape,
    /// Total mass [kg] (ignored for fixed objects).
    pub mass: f64,
    pub friction: f64,
    pub restitution: f64,
    /// Linear and angular velocity damping [1/s]: physical damping with a stated reason only
    /// (e.g. water does not bounce); 0 for ordinary rigid objects.
    pub linear_damping: f64,
    pub angular_damping: f64,
    pub mobility: Mobility,
    /// Start pose in the world.
    pub pose: Isometry3<f64>,
    /// Start linear velocity [m/s].
    pub linear_velocity: Vector3<f64>,
}

impl ObjectSpec {
    /// A dynamic object at rest, without restitution or damping.
    pub fn rigid(
        name: &str,
        shape: ObjectShape,
        mass: f64,
        friction: f64,
        pose: Isometry3<f64>,
    ) -> Self {
        Self {
            name: name.to_string(),
            shape,
            mass,
            friction,
            restitution: 0.0,
            linear_damping: 0.0,
            angular_damping: 0.0,
            mobility: Mobility::Dynamic,
            pose,
            linear_velocity: Vector3::zeros(),
        }
    }

    /// A dynamic box at rest, centred at `pose`.
    pub fn cuboid(
        name: &str,
        half_extents: [f64; 3],
        mass: f64,
        friction: f64,
        pose: Isometry3<f64>,
    ) -> Self {
        Self::rigid(
            name,
            ObjectShape::Cuboid { half_extents },
            mass,
            friction,
            pose,
        )
    }
}

/// An object spec the world cannot build.
#[derive(Debug, thiserror::Error)]
#[error("object '{object}': field '{field}' = {value}: expected {expected}")]
pub struct ObjectError {
    pub object: String,
    pub field: &'static str,
    pub value: String,
    pub expected: &'static str,
}

impl ObjectSpec {
    /// Checks sizes, mass and coefficients.
    pub fn validate(&self) -> Result<(), ObjectError> {
        let err = |field, value: String, expected| ObjectError {
            object: self.name.clone(),
            field,
            value,
            expected,
        };
        if self.mobility == Mobility::Dynamic && !(self.mass.is_finite() && self.mass > 0.0) {
            return Err(err("mass", self.mass.to_string(), "a finite mass > 0 kg"));
        }
        for (f, v) in [
            ("friction", self.friction),
            ("restitution", self.restitution),
            ("linear_damping", self.linear_damping),
            ("angular_damping", self.angular_damping),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(err(f, v.to_string(), "a finite number ≥ 0"));
            }
        }
        let t = self.pose.translation.vector;
        let q = self.pose.rotation.coords;
        if t.iter()
            .chain(q.iter())
            .chain(self.linear_velocity.iter())
            .any(|v| !v.is_finite())
        {
            return Err(err("pose", format!("{:?}", self.pose), "finite numbers"));
        }
        fn shape_ok(s: &ObjectShape) -> Result<(), String> {
            let pos = |v: f64| v.is_finite() && v > 0.0;
            match s {
                ObjectShape::Cuboid { half_extents } if half_extents.iter().all(|&v| pos(v)) => {
                    Ok(())
                }
                ObjectShape::Sphere { radius } if pos(*radius) => Ok(()),
                ObjectShape::Cylinder {
                    radius,
                    half_height,
                }
                | ObjectShape::Capsule {
                    radius,
                    half_height,
                } if pos(*radius) && pos(*half_height) => Ok(()),
                ObjectShape::ConvexHull { points }
                    if points.len() >= 4 && points.iter().flatten().all(|v| v.is_finite()) =>
                {
                    Ok(())
                }
                ObjectShape::Compound { parts } if !parts.is_empty() => {
                    parts.iter().try_for_each(|(_, p)| shape_ok(p))
                }
                other => Err(format!("{other:?}")),
            }
        }
        shape_ok(&self.shape)
            .map_err(|v| err("shape", v, "positive finite sizes (hull: ≥ 4 points)"))
    }
}

/// Points on the surface of an ellipsoid (for convex-hull fruit), deterministic.
pub fn ellipsoid_points(semi_axes: [f64; 3], rings: usize, per_ring: usize) -> Vec<[f64; 3]> {
    let mut pts = vec![[0.0, 0.0, semi_axes[2]], [0.0, 0.0, -semi_axes[2]]];
    for i in 1..rings {
        let th = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..per_ring {
            let ph = 2.0 * std::f64::consts::PI * j as f64 / per_ring as f64;
            let p = Point3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos());
            pts.push([p.x * semi_axes[0], p.y * semi_axes[1], p.z * semi_axes[2]]);
        }
    }
    pts
}

/// How two objects are joined.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ObjectJointKind {
    /// Slides along the anchor frames' x axis between `limits` [m] (the child's anchor relative
    /// to the parent's), against a dry friction force `friction` [N] (a zero-velocity motor
    /// that can push back with at most that force: drawer runners).
    Prismatic { limits: [f64; 2], friction: f64 },
    /// Welded with a compliant spring of `natural_frequency` [Hz] and `damping_ratio` (cells of
    /// a soft object).
    Compliant {
        natural_frequency: f64,
        damping_ratio: f64,
    },
}

/// A joint between two objects of the world (by object index).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ObjectJointSpec {
    pub parent: usize,
    pub child: usize,
    /// Joint frame in the parent object's frame and in the child object's frame.
    pub parent_anchor: PoseSpec,
    pub child_anchor: PoseSpec,
    pub kind: ObjectJointKind,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounding_radius_holds_each_shape() {
        let b = ObjectShape::Cuboid {
            half_extents: [0.03, 0.04, 0.12],
        };
        assert!((b.bounding_radius() - 0.13).abs() < 1e-12);
        let c = ObjectShape::Compound {
            parts: vec![(
                PoseSpec {
                    translation: [0.0, 0.0, 0.05],
                    rotation_xyzw: [0.0, 0.0, 0.0, 1.0],
                },
                ObjectShape::Sphere { radius: 0.02 },
            )],
        };
        assert!((c.bounding_radius() - 0.07).abs() < 1e-12);
        let h = ObjectShape::ConvexHull {
            points: vec![[0.0, 0.0, 0.0], [0.0, 0.3, 0.4]],
        };
        assert!((h.bounding_radius() - 0.5).abs() < 1e-12);
    }
}
