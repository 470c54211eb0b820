//! Shape queries on an object's collision shape in f64 (nearest point, signed distance, ray
//! casts, shape–shape distance and contact), the f64 ↔ f32 conversions between the kinematics
//! and Rapier, and the building of colliders from shapes, which the world and the queries share.

use crate::kinematics::Shape;
use crate::objects::ObjectShape;
use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use rapier3d::prelude::*;
use std::sync::Arc;

pub(crate) fn pose32(i: &Isometry3<f64>) -> Pose {
    Pose::from(i.cast::<f32>())
}

pub(crate) fn iso64(p: &Pose) -> Isometry3<f64> {
    Isometry3::<f32>::from(*p).cast::<f64>()
}

pub(crate) fn v32(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x as f32, v.y as f32, v.z as f32)
}

pub(crate) fn v64(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x as f64, v.y as f64, v.z as f64)
}

/// Rotation taking the x axis onto `axis` (Rapier's free joint axis is the local x axis).
pub(crate) fn align_x(axis: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::rotation_between(&Vector3::x(), axis).unwrap_or_else(|| {
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI)
    })
}

pub(crate) fn collider_for(shape: &Shape) -> ColliderBuilder {
    match *shape {
        Shape::Box { half_extents: h } => {
            ColliderBuilder::cuboid(h.x as f32, h.y as f32, h.z as f32)
        }
        Shape::Sphere { radius } => ColliderBuilder::ball(radius as f32),
        Shape::Capsule { radius, length } => {
            ColliderBuilder::capsule_z((length * 0.5) as f32, radius as f32)
        }
        Shape::Cylinder { radius, length } => {
            ColliderBuilder::cylinder((length * 0.5) as f32, radius as f32)
        }
    }
}

/// A robot collision primitive as the world builds it, and its parry pose for `world_t_shape`.
pub(crate) fn primitive_collider(
    world_t_shape: &Isometry3<f64>,
    shape: &Shape,
) -> (Collider, Pose) {
    (
        collider_for(shape).build(),
        pose32(&(world_t_shape * shape_frame(shape))),
    )
}

/// Rapier cylinders lie along y; URDF cylinders along z.
pub(crate) fn shape_frame(shape: &Shape) -> Isometry3<f64> {
    match shape {
        Shape::Cylinder { .. } => Isometry3::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2),
        _ => Isometry3::identity(),
    }
}

/// Flattens an object shape into primitive parts (poses in the object frame): Rapier
/// compounds cannot nest, and its cylinders lie along y where ours lie along z.
pub(crate) fn shape_parts(
    s: &ObjectShape,
    pose: Isometry3<f64>,
    out: &mut Vec<(Pose, SharedShape)>,
) -> Option<()> {
    let z_up = Isometry3::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2);
    match s {
        ObjectShape::Cuboid { half_extents: h } => out.push((
            pose32(&pose),
            SharedShape::cuboid(h[0] as f32, h[1] as f32, h[2] as f32),
        )),
        ObjectShape::Sphere { radius } => {
            out.push((pose32(&pose), SharedShape::ball(*radius as f32)))
        }
        ObjectShape::Cylinder {
            radius,
            half_height,
        } => out.push((
            pose32(&(pose * z_up)),
            SharedShape::cylinder(*half_height as f32, *radius as f32),
        )),
        ObjectShape::Capsule {
            radius,
            half_height,
        } => out.push((
            pose32(&pose),
            SharedShape::capsule_z(*half_height as f32, *radius as f32),
        )),
        ObjectShape::ConvexHull { points } => {
            let pts: Vec<Vector> = points
                .iter()
                .map(|p| Vector::new(p[0] as f32, p[1] as f32, p[2] as f32))
                .collect();
            out.push((pose32(&pose), SharedShape::convex_hull(&pts)?))
        }
        ObjectShape::Compound { parts } => {
            for (p, part) in parts {
                shape_parts(part, pose * p.to_isometry(), out)?;
            }
        }
    }
    Some(())
}

pub(crate) fn object_shape(s: &ObjectShape) -> Option<SharedShape> {
    let mut parts = vec![];
    shape_parts(s, Isometry3::identity(), &mut parts)?;
    if parts.len() == 1
        && matches!(
            s,
            ObjectShape::Cuboid { .. }
                | ObjectShape::Sphere { .. }
                | ObjectShape::Capsule { .. }
                | ObjectShape::ConvexHull { .. }
        )
    {
        return parts.pop().map(|(_, sh)| sh);
    }
    Some(SharedShape::compound(parts))
}

/// Geometric queries on an object's collision shape outside any world (the human
/// demonstration touches objects kinematically; perception measures distances to them).
/// Runs on the same Rapier/parry shape the world would build, in f32 like the world.
/// Primitives are exact. A convex hull's point queries ([`Self::distance`],
/// [`Self::nearest_point`], [`Self::surface_points`]) run on its boundary triangles in f64
/// ([`HullFaces`]). They were written when parry 0.31.1's GJK projected the lemon hull's own
/// surface points up to 19 mm inside it (its simplex tolerance, now patched in
/// `vendor/parry3d`; `shape_query_tests::parry_gjk_is_exact_on_fruit_hulls`): before, the
/// demonstrator's fingers closed into the fruits, the camera's fruit clouds kept only the
/// points whose projection happened to stay near the surface and the methods' fruit models
/// were about a quarter smaller than the fruits. The shape–shape queries
/// ([`Self::primitive_distance`], [`Self::primitive_contact`]) run parry's GJK (exact on hulls
/// with the patch).
#[derive(Clone)]
pub struct ShapeQuery {
    shape: SharedShape,
    hull: Option<Arc<HullFaces>>,
}

/// A convex hull's boundary triangles with their outward planes (object frame, f64), for
/// exact point queries.
#[derive(Debug)]
struct HullFaces {
    triangles: Vec<[Vector3<f64>; 3]>,
    /// Outward unit normal n and offset d of each triangle's plane: n·x ≤ d inside.
    planes: Vec<(Vector3<f64>, f64)>,
    /// Centroid and bounding radius of each triangle (for [`Self::nearest`]'s culling).
    spheres: Vec<(Vector3<f64>, f64)>,
}

impl HullFaces {
    /// The boundary of the convex hull of `points`; `None` if it is degenerate.
    fn new(points: &[Vector]) -> Option<Self> {
        let (v, idx) = rapier3d::parry::transformation::convex_hull(points);
        let v: Vec<Vector3<f64>> = v.into_iter().map(v64).collect();
        if v.len() < 4 || idx.len() < 4 {
            return None;
        }
        let centre = v.iter().fold(Vector3::zeros(), |a, p| a + p) / v.len() as f64;
        let mut triangles = vec![];
        let mut planes = vec![];
        let mut spheres = vec![];
        for [a, b, c] in idx {
            let t = [v[a as usize], v[b as usize], v[c as usize]];
            let Some(mut n) = (t[1] - t[0]).cross(&(t[2] - t[0])).try_normalize(1e-18) else {
                continue;
            };
            if n.dot(&(t[0] - centre)) < 0.0 {
                n = -n;
            }
            planes.push((n, n.dot(&t[0])));
            let c = (t[0] + t[1] + t[2]) / 3.0;
            let r = t.iter().map(|v| (v - c).norm()).fold(0.0, f64::max);
            spheres.push((c, r));
            triangles.push(t);
        }
        Some(Self {
            triangles,
            planes,
            spheres,
        })
    }

    /// Whether the object-frame point `p` is inside the hull (or on it).
    fn contains(&self, p: &Vector3<f64>) -> bool {
        self.planes.iter().all(|(n, d)| n.dot(p) <= *d)
    }

    /// The boundary point nearest to the object-frame point `p` (inside or outside): the
    /// nearest point of the first triangle of least distance, exactly what a search over every
    /// triangle returns ([`Self::nearest_brute`], to the bit; tested). The triangle with the
    /// nearest centroid gives a first distance d₀; a triangle is then skipped when a lower
    /// bound of its distance (to its plane, or to its bounding sphere) exceeds d₀ by more
    /// than rounding could account for (a relative 5·10⁻¹⁰ plus 10⁻¹² m), so no triangle
    /// that could tie with or beat d₀ is skipped.
    fn nearest(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let mut first = 0;
        let mut first_c = f64::INFINITY;
        for (i, (c, _)) in self.spheres.iter().enumerate() {
            let d = (c - p).norm_squared();
            if d < first_c {
                first_c = d;
                first = i;
            }
        }
        let d0 = (closest_on_triangle(p, &self.triangles[first]) - p).norm_squared();
        let reach = (d0 * (1.0 + 1e-9) + 1e-24).sqrt();
        let mut best = self.triangles[0][0];
        let mut best_d = f64::INFINITY;
        for ((t, (n, off)), (c, r)) in self.triangles.iter().zip(&self.planes).zip(&self.spheres) {
            if (n.dot(p) - off).abs() > reach || (c - p).norm_squared() > (r + reach).powi(2) {
                continue;
            }
            let q = closest_on_triangle(p, t);
            let d = (q - p).norm_squared();
            if d < best_d {
                best_d = d;
                best = q;
            }
        }
        best
    }

    /// [`Self::nearest`] by a search over every triangle (its reference in the tests).
    #[cfg(test)]
    fn nearest_brute(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let mut best = self.triangles[0][0];
        let mut best_d = f64::INFINITY;
        for t in &self.triangles {
            let q = closest_on_triangle(p, t);
            let d = (q - p).norm_squared();
            if d < best_d {
                best_d = d;
                best = q;
            }
        }
        best
    }
}

/// The point of triangle `t` nearest to `p` (Ericson, *Real-Time Collision Detection*, 5.1.5).
pub(crate) fn closest_on_triangle(p: &Vector3<f64>, t: &[Vector3<f64>; 3]) -> Vector3<f64> {
    let [a, b, c] = *t;
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(&ap), ac.dot(&ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(&bp), ac.dot(&bp));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(&cp), ac.dot(&cp));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

impl std::fmt::Debug for ShapeQuery {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ShapeQuery")
    }
}

impl ShapeQuery {
    /// The query shape of `shape`; `None` if a convex hull is degenerate.
    pub fn new(shape: &ObjectShape) -> Option<Self> {
        let shape = object_shape(shape)?;
        let hull = match shape.as_convex_polyhedron() {
            Some(c) => Some(Arc::new(HullFaces::new(c.points())?)),
            None => None,
        };
        Some(Self { shape, hull })
    }

    /// Distance [m] from `point` to the shape placed at `world_t_object`; 0 inside.
    pub fn distance(&self, world_t_object: &Isometry3<f64>, point: &Point3<f64>) -> f64 {
        if let Some(h) = &self.hull {
            let p = (world_t_object.inverse() * point).coords;
            return if h.contains(&p) {
                0.0
            } else {
                (h.nearest(&p) - p).norm()
            };
        }
        self.shape
            .distance_to_point(&pose32(world_t_object), v32(&point.coords), true) as f64
    }

    /// Distance [m] between the shape placed at `world_t_object` and a robot collision
    /// primitive (a URDF `<collision>` shape) placed at `world_t_primitive`; 0 where they
    /// overlap. Runs parry's shape–shape distance on the shapes the world would build;
    /// `None` if parry has no distance query for the pair.
    pub fn primitive_distance(
        &self,
        world_t_object: &Isometry3<f64>,
        world_t_primitive: &Isometry3<f64>,
        primitive: &Shape,
    ) -> Option<f64> {
        let (collider, pose) = primitive_collider(world_t_primitive, primitive);
        rapier3d::parry::query::distance(
            &pose32(world_t_object),
            self.shape.as_ref(),
            &pose,
            collider.shape(),
        )
        .ok()
        .map(|d| d.distance.max(0.0) as f64)
    }

    /// The closest approach of a robot collision primitive placed at `world_t_primitive` to the
    /// shape placed at `world_t_object`, if they are within `prediction` [m]: the signed
    /// distance (negative: penetration depth) and the unit normal pointing from the shape
    /// towards the primitive (world frame), from parry's contact query. `None` beyond
    /// `prediction` (or for a shape pair parry cannot query; every object shape this crate
    /// builds against every URDF primitive is supported, see the tests).
    pub fn primitive_contact(
        &self,
        world_t_object: &Isometry3<f64>,
        world_t_primitive: &Isometry3<f64>,
        primitive: &Shape,
        prediction: f64,
    ) -> Option<(f64, Vector3<f64>)> {
        let (collider, pose) = primitive_collider(world_t_primitive, primitive);
        rapier3d::parry::query::contact(
            &pose32(world_t_object),
            self.shape.as_ref(),
            &pose,
            collider.shape(),
            prediction as f32,
        )
        .ok()
        .flatten()
        .map(|c| (c.dist as f64, v64(c.normal1)))
    }

    /// The point of the shape's surface (placed at `world_t_object`) nearest to `point`, in
    /// the world frame (for a point inside, the nearest surface point, not the point itself).
    pub fn nearest_point(
        &self,
        world_t_object: &Isometry3<f64>,
        point: &Point3<f64>,
    ) -> Point3<f64> {
        if let Some(h) = &self.hull {
            let p = (world_t_object.inverse() * point).coords;
            return world_t_object * Point3::from(h.nearest(&p));
        }
        let proj = self
            .shape
            .project_point(&pose32(world_t_object), v32(&point.coords), false);
        Point3::from(v64(proj.point))
    }

    /// Distance along the ray from `origin` in direction `dir` (normalised here) to the
    /// shape's surface, if it is hit within `max_dist` [m] (a ray starting inside hits at 0).
    pub fn cast_ray(
        &self,
        world_t_object: &Isometry3<f64>,
        origin: &Point3<f64>,
        dir: &Vector3<f64>,
        max_dist: f64,
    ) -> Option<f64> {
        let d = dir.try_normalize(1e-12)?;
        let ray = Ray::new(v32(&origin.coords), v32(&d));
        self.shape
            .cast_ray(&pose32(world_t_object), &ray, max_dist as f32, true)
            .map(|t| t as f64)
    }

    /// Points on the shape's outer surface in the object frame: rays from a sphere of
    /// `n` directions (a Fibonacci lattice) around the shape, cast towards its centre.
    pub fn surface_points(&self, n: usize) -> Vec<Point3<f64>> {
        let aabb = self.shape.compute_local_aabb();
        let centre = Vector3::new(
            ((aabb.mins.x + aabb.maxs.x) * 0.5) as f64,
            ((aabb.mins.y + aabb.maxs.y) * 0.5) as f64,
            ((aabb.mins.z + aabb.maxs.z) * 0.5) as f64,
        );
        let half = Vector3::new(
            ((aabb.maxs.x - aabb.mins.x) * 0.5) as f64,
            ((aabb.maxs.y - aabb.mins.y) * 0.5) as f64,
            ((aabb.maxs.z - aabb.mins.z) * 0.5) as f64,
        );
        let r = half.norm() + 0.01;
        let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
        let id = Isometry3::identity();
        (0..n)
            .filter_map(|i| {
                let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
                let rho = (1.0 - z * z).max(0.0).sqrt();
                let a = golden * i as f64;
                let dir = Vector3::new(rho * a.cos(), rho * a.sin(), z);
                let origin = Point3::from(centre + dir * r);
                let hit = origin - dir * self.cast_ray(&id, &origin, &-dir, 2.0 * r)?;
                // Snap onto the surface as the point queries see it (the f32 ray cast ends
                // within micrometres of it).
                Some(self.nearest_point(&id, &hit))
            })
            .collect()
    }
}

#[cfg(test)]
mod shape_query_tests {
    use super::*;

    #[test]
    fn nearest_point_of_a_posed_box() {
        let q = ShapeQuery::new(&ObjectShape::Cuboid {
            half_extents: [0.02, 0.03, 0.05],
        })
        .unwrap();
        let pose = Isometry3::new(Vector3::new(0.3, -0.1, 0.2), Vector3::z() * 0.5);
        // 4 cm outside the +x face (in the box frame), and 5 mm inside it.
        for (local, expect) in [
            (Point3::new(0.06, 0.01, 0.02), Point3::new(0.02, 0.01, 0.02)),
            (
                Point3::new(0.015, 0.01, 0.02),
                Point3::new(0.02, 0.01, 0.02),
            ),
        ] {
            let got = q.nearest_point(&pose, &(pose * local));
            assert!((got - pose * expect).norm() < 1e-6, "{got:?}");
        }
    }

    #[test]
    fn primitive_distance_between_posed_shapes() {
        // An upright cylinder (r 3 cm) at the origin; a box 2 cm thick (x), its centre on the
        // x axis: clear, touching, overlapping. A URDF cylinder (along its z) lying along
        // world x beside it, and a capsule above it.
        let q = ShapeQuery::new(&ObjectShape::Cylinder {
            radius: 0.03,
            half_height: 0.06,
        })
        .unwrap();
        let obj = Isometry3::translation(0.2, 0.1, 0.0);
        let plate = Shape::Box {
            half_extents: Vector3::new(0.01, 0.02, 0.02),
        };
        for (x, expect) in [(0.05, 0.01), (0.04, 0.0), (0.03, 0.0)] {
            let at = obj * Isometry3::new(Vector3::new(x, 0.0, 0.0), Vector3::z() * 0.0);
            let d = q.primitive_distance(&obj, &at, &plate).unwrap();
            assert!((d - expect).abs() < 1e-5, "box at {x}: {d} vs {expect}");
        }
        let rod = Shape::Cylinder {
            radius: 0.005,
            length: 0.2,
        };
        let beside = obj
            * Isometry3::new(
                Vector3::new(0.0, 0.05, 0.0),
                Vector3::y() * std::f64::consts::FRAC_PI_2,
            );
        let d = q.primitive_distance(&obj, &beside, &rod).unwrap();
        assert!((d - 0.015).abs() < 1e-5, "rod: {d}");
        let cap = Shape::Capsule {
            radius: 0.01,
            length: 0.05,
        };
        let above = obj * Isometry3::translation(0.0, 0.0, 0.06 + 0.01 + 0.025 + 0.02);
        let d = q.primitive_distance(&obj, &above, &cap).unwrap();
        assert!((d - 0.02).abs() < 1e-5, "capsule: {d}");
    }

    #[test]
    fn primitive_contact_gives_depth_and_normal() {
        // A 2 cm thick plate pressed 5 mm into an upright cylinder's side, and 1 cm clear.
        let plate = Shape::Box {
            half_extents: Vector3::new(0.01, 0.02, 0.02),
        };
        let obj = Isometry3::new(Vector3::new(0.2, 0.1, 0.0), Vector3::z() * 0.3);
        let cyl = ShapeQuery::new(&ObjectShape::Cylinder {
            radius: 0.03,
            half_height: 0.06,
        })
        .unwrap();
        let (d, n) = cyl
            .primitive_contact(
                &obj,
                &(obj * Isometry3::translation(0.035, 0.0, 0.0)),
                &plate,
                0.0,
            )
            .unwrap();
        assert!((d + 0.005).abs() < 1e-5, "depth {d}");
        assert!(
            (n - obj.rotation * Vector3::x()).norm() < 1e-4,
            "normal {n:?}"
        );
        let far = obj * Isometry3::translation(0.05, 0.0, 0.0);
        assert!(cyl.primitive_contact(&obj, &far, &plate, 0.005).is_none());
        let (d, _) = cyl.primitive_contact(&obj, &far, &plate, 0.02).unwrap();
        assert!((d - 0.01).abs() < 1e-5, "gap {d}");
        // Every object shape of the library answers the query (compounds, hulls, primitives).
        use crate::library as lib;
        let id = Isometry3::identity();
        let specs = [
            lib::carton("carton", id),
            lib::tray(id),
            lib::basket(id),
            lib::fruit_basket(id),
            lib::medicine_box(id),
            lib::mango(id),
            lib::apple(id),
            lib::lemon(id),
            lib::container(id),
            lib::bottle(id),
            lib::distractor(0, id),
            lib::distractor(1, id),
        ];
        for spec in specs {
            let q = ShapeQuery::new(&spec.shape).unwrap();
            let at = spec.pose;
            assert!(
                q.primitive_contact(&at, &at, &plate, 0.0).is_some(),
                "{}: a plate at the object's origin overlaps or is unsupported",
                spec.name
            );
        }
    }

    #[test]
    fn surface_points_lie_on_the_surface() {
        let shapes = [
            ObjectShape::Cuboid {
                half_extents: [0.02, 0.03, 0.05],
            },
            ObjectShape::ConvexHull {
                points: crate::objects::ellipsoid_points([0.04, 0.03, 0.05], 8, 12)
                    .into_iter()
                    .map(|p| [p[0], p[1], p[2] + 0.05])
                    .collect(),
            },
            ObjectShape::Cylinder {
                radius: 0.03,
                half_height: 0.06,
            },
        ];
        let pose = Isometry3::new(Vector3::new(0.3, -0.1, 0.02), Vector3::new(0.1, 0.2, 1.0));
        for s in &shapes {
            let q = ShapeQuery::new(s).unwrap();
            let pts = q.surface_points(200);
            assert!(pts.len() > 150, "{s:?}");
            let centre = pts.iter().fold(Vector3::zeros(), |a, p| a + p.coords) / pts.len() as f64;
            for p in &pts {
                let d = q.distance(&Isometry3::identity(), p);
                assert!(d < 1e-4, "{d} at {p:?}");
                let d = q.distance(&pose, &(pose * p));
                assert!(d < 1e-4, "posed: {d} at {p:?}");
                // On the surface, not inside it: 1 mm further out from the centre is outside
                // (by at most 1 mm).
                let out = p + (p.coords - centre).normalize() * 1e-3;
                let d = q.distance(&pose, &(pose * out));
                assert!(
                    d > 1e-5 && d < 1e-3 + 1e-5,
                    "{s:?}: 1 mm out of {p:?} is {d} m out"
                );
            }
        }
    }

    /// A convex hull's point queries are exact: on a cube given as a hull, distances and
    /// nearest points are the cube's; every surface point of an ellipsoid hull (8 rings × 16)
    /// lies between its facets' inner bound and the ellipsoid.
    #[test]
    fn hull_point_queries_are_exact() {
        let h = 0.03;
        let mut corners = vec![];
        for x in [-h, h] {
            for y in [-h, h] {
                for z in [-h, h] {
                    corners.push([x, y, z]);
                }
            }
        }
        let q = ShapeQuery::new(&ObjectShape::ConvexHull { points: corners }).unwrap();
        let pose = Isometry3::new(Vector3::new(0.3, -0.1, 0.02), Vector3::new(0.1, 0.2, 1.0));
        for (local, want_d, want_p) in [
            ([0.05, 0.01, 0.0], 0.02, [h, 0.01, 0.0]),
            ([0.05, 0.05, 0.05], 0.02 * 3f64.sqrt(), [h, h, h]),
            (
                [0.0, -0.04, 0.035],
                (0.01f64.powi(2) + 0.005f64.powi(2)).sqrt(),
                [0.0, -h, h],
            ),
            ([0.01, 0.0, 0.025], 0.0, [0.01, 0.0, h]),
        ] {
            let p = pose * Point3::from(local);
            let d = q.distance(&pose, &p);
            assert!(
                (d - want_d).abs() < 1e-6,
                "{local:?}: distance {d}, not {want_d}"
            );
            let n = pose.inverse() * q.nearest_point(&pose, &p);
            assert!(
                (n.coords - Vector3::from(want_p)).norm() < 1e-6,
                "{local:?}: nearest {n:?}"
            );
        }
        for p in q.surface_points(300) {
            let m = p.x.abs().max(p.y.abs()).max(p.z.abs());
            assert!((m - h).abs() < 1e-5, "cube surface point {p:?}");
        }
        let semi = [0.035, 0.027, 0.027];
        let pts: Vec<[f64; 3]> = crate::objects::ellipsoid_points(semi, 8, 16);
        let q = ShapeQuery::new(&ObjectShape::ConvexHull { points: pts }).unwrap();
        let inner = (std::f64::consts::PI / 8.0).cos() * (std::f64::consts::PI / 16.0).cos();
        for p in q.surface_points(2000) {
            let r = ((p.x / semi[0]).powi(2) + (p.y / semi[1]).powi(2) + (p.z / semi[2]).powi(2))
                .sqrt();
            assert!(
                r > inner - 1e-3 && r < 1.0 + 1e-4,
                "{p:?}: {r} of the ellipsoid"
            );
        }
    }

    /// The culled nearest-point search returns exactly (to the bit) what the search over
    /// every triangle returns: fruit hulls (near their surface, inside, far away) and a cube,
    /// whose coplanar triangles and right-angled edges make ties.
    #[test]
    fn hull_nearest_culling_matches_the_full_search() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let h = 0.03;
        let cube: Vec<[f64; 3]> = (0..8)
            .map(|i| [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64])
            .map(|c| c.map(|v| (2.0 * v - 1.0) * h))
            .collect();
        let shapes = [
            crate::library::lemon(Isometry3::identity()).shape,
            crate::library::apple(Isometry3::identity()).shape,
            ObjectShape::ConvexHull { points: cube },
        ];
        let mut checked = 0;
        for shape in &shapes {
            let q = ShapeQuery::new(shape).unwrap();
            let hull = q.hull.as_ref().unwrap();
            let mut points: Vec<Vector3<f64>> = vec![];
            for s in q.surface_points(400) {
                for off in [0.0, 1e-9, 1e-4, 0.002, 0.01, 0.05] {
                    let dir = Vector3::new(
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                    );
                    points.push(s.coords + dir * off);
                }
            }
            for _ in 0..2000 {
                points.push(Vector3::new(
                    rng.random_range(-0.6..0.6),
                    rng.random_range(-0.6..0.6),
                    rng.random_range(-0.6..0.6),
                ));
            }
            // Points exactly above the cube's edges and corners (equidistant faces).
            for x in [-0.05, -h, 0.0, h, 0.05] {
                for y in [-0.05, -h, 0.0, h, 0.05] {
                    for z in [-0.05, h, 0.05] {
                        points.push(Vector3::new(x, y, z));
                    }
                }
            }
            for p in &points {
                let (a, b) = (hull.nearest(p), hull.nearest_brute(p));
                assert!(
                    a.iter()
                        .zip(b.iter())
                        .all(|(u, v)| u.to_bits() == v.to_bits()),
                    "{p:?}: culled {a:?}, full {b:?}"
                );
                checked += 1;
            }
        }
        assert!(checked > 10_000);
    }

    /// parry's GJK on fruit hulls, in the point queries and in the contact manifolds Rapier's
    /// narrow phase builds, is exact to the hulls' faceting with the patched parry
    /// (vendor/parry3d/PATCH.md). The release stopped GJK on a segment whenever three
    /// support points spanned less than ~33 × 33 mm: distances 5 mm out read up to 18 mm,
    /// manifold normals came out up to 85° off and depths up to 12 mm off. If this fails
    /// after a parry update, keep the patch.
    #[test]
    fn parry_gjk_is_exact_on_fruit_hulls() {
        use rapier3d::parry::query::PersistentQueryDispatcher;
        use rapier3d::parry::query::{ContactManifold, DefaultQueryDispatcher};
        for spec in [
            crate::library::lemon(Isometry3::identity()),
            crate::library::apple(Isometry3::identity()),
        ] {
            let ObjectShape::ConvexHull { points } = &spec.shape else {
                panic!("fruits are hulls")
            };
            let centre = points
                .iter()
                .fold(Vector3::zeros(), |a, p| a + Vector3::from(*p))
                / points.len() as f64;
            let semi: Vec<f64> = (0..3)
                .map(|k| {
                    points
                        .iter()
                        .map(|p| (p[k] - centre[k]).abs())
                        .fold(0.0, f64::max)
                })
                .collect();
            let q = ShapeQuery::new(&spec.shape).unwrap();
            let id = Isometry3::identity();
            let cube = Cuboid::new(Vector::splat(0.005));
            for s in q.surface_points(200) {
                let d = s.coords - centre;
                // The smooth ellipsoid's outward normal at s.
                let n = Vector3::new(
                    d.x / semi[0].powi(2),
                    d.y / semi[1].powi(2),
                    d.z / semi[2].powi(2),
                )
                .normalize();
                for delta in [0.005, 0.001, -0.002] {
                    let p = s + n * delta;
                    let exact = q.distance(&id, &p);
                    let gjk = q
                        .shape
                        .distance_to_point(&pose32(&id), v32(&p.coords), true)
                        as f64;
                    assert!(
                        (gjk - exact).abs() < 5e-5,
                        "{}: parry's distance {gjk} m to {p:?}, not {exact} m",
                        spec.name
                    );
                }
                // A 10 mm cube, one face 0.5 mm into the surface, square to n.
                let rot = UnitQuaternion::rotation_between(&Vector3::z(), &n).unwrap();
                let at = Isometry3::from_parts((s.coords + n * 0.0045).into(), rot);
                let mut manifolds: Vec<ContactManifold<(), ()>> = vec![];
                DefaultQueryDispatcher
                    .contact_manifolds(
                        &pose32(&at),
                        q.shape.as_ref(),
                        &cube,
                        0.002,
                        &mut manifolds,
                        &mut None,
                    )
                    .unwrap();
                let m = manifolds.first().expect("touching");
                let normal = v64(m.local_n1);
                let depth = m
                    .points
                    .iter()
                    .map(|c| c.dist as f64)
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    normal.angle(&n).to_degrees() < 10.0 && depth > -0.002 && depth < -0.0002,
                    "{}: manifold at {s:?}: normal {normal:?} vs {n:?}, depth {depth} m (0.5 mm in)",
                    spec.name
                );
            }
        }
    }
}
#[cfg(test)]
mod pose_conversion_tests {
    use super::*;
    #[test]
    fn pose32_rotates_like_nalgebra() {
        let pose = Isometry3::new(Vector3::new(0.3, -0.1, 0.02), Vector3::new(0.1, 0.2, 1.0));
        let p = Vector3::new(0.01, 0.02, 0.03);
        let a = pose * Point3::from(p);
        let b = pose32(&pose) * v32(&p);
        assert!((v64(b) - a.coords).norm() < 1e-6, "{a:?} vs {b:?}");
    }
}
