//! The Rapier world: table, floor, the robot built from its URDF (one reduced-coordinate
//! multibody per arm with its hand, position motors on every joint, mimic joints as motors with
//! proportional targets), objects, contacts and ray casts.
//!
//! Kinematics run in f64; Rapier runs in f32. This module is the only place that converts.

use crate::config::{ConfigError, MimicModel, PhysicsConfig};
use crate::kinematics::{JointDrive, JointKind, Shape};
use crate::objects::{
    Mobility, ObjectError, ObjectJointKind, ObjectJointSpec, ObjectShape, ObjectSpec,
};
use crate::robot::{DofGroup, RobotModel};
use nalgebra::{Isometry3, Matrix3, Point3, UnitQuaternion, Vector3};
use rapier3d::prelude::*;
use std::sync::Arc;

/// Collision groups.
const G_ENV: Group = Group::GROUP_1;
const G_TORSO: Group = Group::GROUP_2;
const G_LEFT: Group = Group::GROUP_3;
const G_RIGHT: Group = Group::GROUP_4;
const G_OBJECT: Group = Group::GROUP_5;

/// The floor (`World::new`): a slab this many metres out from its centre each way, centred
/// under the table (whose x range is 0.10–0.90 m) at `FLOOR_CENTRE_X`, `FLOOR_SLAB` thick.
/// 100 m: a can knocked off the table rolls on (Rapier has no rolling resistance), and at
/// 0.6 m/s it stays on the floor for the longest episode of the paper run (158 s). (Rapier's
/// own examples use grounds of this size.)
const FLOOR_HALF: f64 = 100.0;
const FLOOR_CENTRE_X: f64 = 0.5;
const FLOOR_SLAB: f64 = 0.1;

/// What a collider belongs to (stored in the collider's `user_data`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Tag {
    /// A robot link (kinematic model link index).
    Robot(usize),
    /// An object (index in the world's object list).
    Object(usize),
    Table,
    Floor,
}

impl Tag {
    fn encode(self) -> u128 {
        match self {
            Tag::Robot(i) => (1u128 << 64) | i as u128,
            Tag::Object(i) => (2u128 << 64) | i as u128,
            Tag::Table => 3u128 << 64,
            Tag::Floor => 4u128 << 64,
        }
    }
    fn decode(v: u128) -> Option<Self> {
        let i = (v & u64::MAX as u128) as usize;
        match v >> 64 {
            1 => Some(Tag::Robot(i)),
            2 => Some(Tag::Object(i)),
            3 => Some(Tag::Table),
            4 => Some(Tag::Floor),
            _ => None,
        }
    }
}

/// The table: a fixed box whose top is the world's z = 0 plane.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TableSpec {
    /// Near and far edge along x [m].
    pub x_range: [f64; 2],
    /// Half width along y [m].
    pub half_width: f64,
    /// Top plate thickness [m].
    pub thickness: f64,
    /// Height of the top above the floor [m] (a standard 0.75 m lab table).
    pub height: f64,
}

impl Default for TableSpec {
    fn default() -> Self {
        Self {
            x_range: [0.10, 0.90],
            half_width: 0.60,
            thickness: 0.04,
            height: 0.75,
        }
    }
}

/// Where a URDF link lives in Rapier: its body, and the link frame in the body frame.
#[derive(Debug, Clone, Copy)]
struct LinkBody {
    body: RigidBodyHandle,
    body_t_link: Isometry3<f64>,
}

/// A robot joint in Rapier.
#[derive(Debug, Clone, Copy)]
struct MotorJoint {
    /// Kinematic joint index.
    joint: usize,
    handle: MultibodyJointHandle,
    axis: JointAxis,
    /// Target = multiplier · q[dof] + offset.
    dof: usize,
    multiplier: f64,
    offset: f64,
    stiffness: f64,
    damping: f64,
    /// A mimic joint held to its source by a coupling constraint: no motor of its own.
    coupled: bool,
}

/// One touching point of a contact pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPoint {
    /// World position [m] (on the first collider's surface).
    pub point: Vector3<f64>,
    /// Signed distance [m]; negative = penetration.
    pub distance: f64,
    /// Normal impulse of the last step [N·s].
    pub normal_impulse: f64,
}

/// Touching contacts between two tagged colliders.
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    pub a: Tag,
    pub b: Tag,
    /// World normal, from `a` towards `b`.
    pub normal: Vector3<f64>,
    pub points: Vec<ContactPoint>,
}

/// A ray hit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayHit {
    pub tag: Tag,
    pub distance: f64,
    pub normal: Vector3<f64>,
}

/// A world that cannot be built.
#[derive(Debug, thiserror::Error)]
pub enum WorldError {
    #[error(transparent)]
    Config(#[from] ConfigError),
    #[error(transparent)]
    Object(#[from] ObjectError),
    #[error("world: {0}")]
    Robot(String),
}

struct ObjectEntry {
    spec: ObjectSpec,
    body: RigidBodyHandle,
}

struct ObjectJointEntry {
    spec: ObjectJointSpec,
}

/// The simulated world.
pub struct World {
    pw: PhysicsWorld,
    config: PhysicsConfig,
    robot: Arc<RobotModel>,
    links: Vec<LinkBody>,
    motors: Vec<MotorJoint>,
    /// Per kinematic joint: index into `motors`.
    joint_motor: Vec<Option<usize>>,
    /// Motor index of each configuration index's source joint.
    dof_motor: Vec<Option<usize>>,
    /// Last (target, velocity) sent to each motor (a change wakes a sleeping arm).
    last_command: Vec<Option<(f32, f32)>>,
    /// The configuration last passed to [`World::set_targets`].
    commanded: Vec<f64>,
    objects: Vec<ObjectEntry>,
    object_joints: Vec<ObjectJointEntry>,
    time: f64,
    steps: u64,
    /// Rapier neutralised a non-finite body in some step (sticky).
    quarantined: bool,
}

fn pose32(i: &Isometry3<f64>) -> Pose {
    Pose::from(i.cast::<f32>())
}

fn iso64(p: &Pose) -> Isometry3<f64> {
    Isometry3::<f32>::from(*p).cast::<f64>()
}

fn v32(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x as f32, v.y as f32, v.z as f32)
}

fn v64(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x as f64, v.y as f64, v.z as f64)
}

/// Rotation taking the x axis onto `axis` (Rapier's free joint axis is the local x axis).
fn align_x(axis: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::rotation_between(&Vector3::x(), axis).unwrap_or_else(|| {
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI)
    })
}

fn collider_for(shape: &Shape) -> ColliderBuilder {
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
fn primitive_collider(world_t_shape: &Isometry3<f64>, shape: &Shape) -> (Collider, Pose) {
    (
        collider_for(shape).build(),
        pose32(&(world_t_shape * shape_frame(shape))),
    )
}

/// Rapier cylinders lie along y; URDF cylinders along z.
fn shape_frame(shape: &Shape) -> Isometry3<f64> {
    match shape {
        Shape::Cylinder { .. } => Isometry3::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2),
        _ => Isometry3::identity(),
    }
}

/// Flattens an object shape into primitive parts (poses in the object frame): Rapier
/// compounds cannot nest, and its cylinders lie along y where ours lie along z.
fn shape_parts(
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

fn object_shape(s: &ObjectShape) -> Option<SharedShape> {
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
fn closest_on_triangle(p: &Vector3<f64>, t: &[Vector3<f64>; 3]) -> Vector3<f64> {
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

impl World {
    /// Builds the world with the robot at `q0` (its configuration vector), at rest.
    pub fn new(
        robot: Arc<RobotModel>,
        config: PhysicsConfig,
        table: TableSpec,
        q0: &[f64],
    ) -> Result<Self, WorldError> {
        config.validate()?;
        let table_ok = table.x_range.iter().all(|v| v.is_finite())
            && table.x_range[1] > table.x_range[0]
            && table.half_width.is_finite()
            && table.half_width > 0.0
            && table.thickness.is_finite()
            && table.thickness > 0.0
            && table.height.is_finite()
            && table.height > table.thickness;
        if !table_ok {
            return Err(WorldError::Robot(format!(
                "table {table:?}: expected finite sizes, x_range[1] > x_range[0], half_width and thickness > 0, height > thickness"
            )));
        }
        if q0.len() != robot.ndof() || q0.iter().any(|v| !v.is_finite()) {
            return Err(WorldError::Robot(format!(
                "initial configuration: expected {} finite values, got {:?}",
                robot.ndof(),
                q0
            )));
        }
        let mut pw = PhysicsWorld::new();
        pw.gravity = Vector::new(0.0, 0.0, -9.81);
        {
            let p = &mut pw.integration_parameters;
            p.dt = config.dt as f32;
            p.num_solver_iterations = config.solver_iterations;
            p.num_internal_pgs_iterations = config.pgs_iterations;
            p.num_internal_stabilization_iterations = config.stabilization_iterations;
            p.contact_softness = SpringCoefficients::new(
                config.contact_hz as f32,
                config.contact_damping_ratio as f32,
            );
            p.static_contact_softness = SpringCoefficients::new(
                config.static_contact_hz as f32,
                config.contact_damping_ratio as f32,
            );
            p.contact_recycling = config.contact_recycling;
            p.contact_clustering = config.contact_clustering;
            p.length_unit = config.length_unit as f32;
        }
        // Table and floor.
        let env_groups =
            InteractionGroups::new(G_ENV, G_LEFT | G_RIGHT | G_OBJECT, InteractionTestMode::And);
        let tx = (table.x_range[0] + table.x_range[1]) * 0.5;
        let thx = (table.x_range[1] - table.x_range[0]) * 0.5;
        let tb = pw.insert_body(
            RigidBodyBuilder::fixed().pose(pose32(&Isometry3::translation(
                tx,
                0.0,
                -table.thickness * 0.5,
            ))),
        );
        pw.insert_collider(
            ColliderBuilder::cuboid(
                thx as f32,
                table.half_width as f32,
                (table.thickness * 0.5) as f32,
            )
            .friction(config.table_friction as f32)
            .collision_groups(env_groups)
            .user_data(Tag::Table.encode()),
            Some(tb),
        );
        // The floor. It was 6 × 6 m: a can knocked off the table rolled off its edge and
        // fell until the health monitor saw 5 m/s and called the trial physics-invalid
        // (`DISTR=1 method_trace objretarget sequential_place 16`; most of the paper run's
        // physics-invalid trials were that). Its size changes no contact pair on the table.
        let fb = pw.insert_body(
            RigidBodyBuilder::fixed().pose(pose32(&Isometry3::translation(
                FLOOR_CENTRE_X,
                0.0,
                -table.height - 0.5 * FLOOR_SLAB,
            ))),
        );
        pw.insert_collider(
            ColliderBuilder::cuboid(
                FLOOR_HALF as f32,
                FLOOR_HALF as f32,
                (0.5 * FLOOR_SLAB) as f32,
            )
            .friction(config.table_friction as f32)
            .collision_groups(env_groups)
            .user_data(Tag::Floor.encode()),
            Some(fb),
        );

        let mut world = Self {
            pw,
            config,
            robot: robot.clone(),
            links: vec![],
            motors: vec![],
            joint_motor: vec![None; robot.kinematics.joints().len()],
            dof_motor: vec![None; robot.kinematics.ndof()],
            last_command: vec![],
            commanded: vec![],
            objects: vec![],
            object_joints: vec![],
            time: 0.0,
            steps: 0,
            quarantined: false,
        };
        world.build_robot(q0)?;
        Ok(world)
    }

    /// The project's robot at its home configuration on the default table.
    pub fn with_default_robot(config: PhysicsConfig) -> Result<Self, WorldError> {
        let robot = Arc::new(RobotModel::project_default());
        let q0 = robot.home_configuration();
        Self::new(robot, config, TableSpec::default(), &q0)
    }

    fn build_robot(&mut self, q0: &[f64]) -> Result<(), WorldError> {
        let robot = self.robot.clone();
        let kin = &robot.kinematics;
        let poses = kin.fk(q0);
        let nl = kin.links().len();
        // Which links are fixed to the world (root, or connected to it only by fixed joints).
        let mut world_fixed = vec![false; nl];
        let root = (0..nl)
            .find(|&l| kin.links()[l].parent_joint.is_none())
            .unwrap_or(0);
        world_fixed[root] = true;
        for &j in kin.topological_joints() {
            let jt = &kin.joints()[j];
            if jt.kind == JointKind::Fixed && world_fixed[jt.parent] {
                world_fixed[jt.child] = true;
            }
        }
        // Side of every link, for collision groups.
        let group_of = |link: usize| -> Group {
            for s in crate::description::Side::BOTH {
                let c = robot.side(s);
                let base_of_arm = c.arm_dofs.first().map(|&d| kin.dof_joint(d).parent);
                if let Some(b) = base_of_arm
                    && kin.is_ancestor(b, link)
                {
                    return if s == crate::description::Side::Left {
                        G_LEFT
                    } else {
                        G_RIGHT
                    };
                }
            }
            G_TORSO
        };
        let hand_links: Vec<bool> = (0..nl)
            .map(|l| {
                crate::description::Side::BOTH
                    .iter()
                    .any(|&s| kin.is_ancestor(robot.side(s).hand_base, l))
            })
            .collect();
        // Create bodies in topological order.
        let mut links: Vec<Option<LinkBody>> = vec![None; nl];
        let mut mass: Vec<Option<MassProperties>> = vec![None; nl];
        let gravity_comp = self.config.robot_gravity_compensation;
        let make_body = |pw: &mut PhysicsWorld, link: usize, fixed: bool| -> RigidBodyHandle {
            let rb = if fixed {
                RigidBodyBuilder::fixed()
            } else {
                RigidBodyBuilder::dynamic()
            };
            let mut rb = rb.pose(pose32(&poses[link])).can_sleep(false);
            if gravity_comp {
                rb = rb.gravity_scale(0.0);
            }
            pw.insert_body(rb)
        };
        let root_body = make_body(&mut self.pw, root, true);
        links[root] = Some(LinkBody {
            body: root_body,
            body_t_link: Isometry3::identity(),
        });
        let mut body_link: Vec<(RigidBodyHandle, usize)> = vec![(root_body, root)];
        for &j in kin.topological_joints() {
            let jt = &kin.joints()[j];
            let child = jt.child;
            let lb = if jt.kind == JointKind::Fixed && !world_fixed[child] {
                let parent = links[jt.parent].expect("parents first");
                LinkBody {
                    body: parent.body,
                    body_t_link: parent.body_t_link * jt.origin,
                }
            } else {
                let h = make_body(&mut self.pw, child, world_fixed[child]);
                body_link.push((h, child));
                LinkBody {
                    body: h,
                    body_t_link: Isometry3::identity(),
                }
            };
            links[child] = Some(lb);
        }
        let links: Vec<LinkBody> = links
            .into_iter()
            .map(|l| l.expect("tree is connected"))
            .collect();
        // Colliders and mass properties.
        for (li, link) in kin.links().iter().enumerate() {
            let lb = links[li];
            let own = group_of(li);
            let filter = match own {
                g if g == G_LEFT => G_ENV | G_RIGHT | G_OBJECT,
                g if g == G_RIGHT => G_ENV | G_LEFT | G_OBJECT,
                _ => G_OBJECT,
            };
            let friction = if hand_links[li] {
                self.config.finger_friction
            } else {
                self.config.arm_friction
            };
            for (origin, shape) in &link.collisions {
                let pose = lb.body_t_link * origin * shape_frame(shape);
                let c = collider_for(shape)
                    .position(pose32(&pose))
                    .density(0.0)
                    .friction(friction as f32)
                    .collision_groups(InteractionGroups::new(
                        own,
                        filter,
                        InteractionTestMode::And,
                    ))
                    .user_data(Tag::Robot(li).encode());
                self.pw.insert_collider(c, Some(lb.body));
            }
            let inr = &link.inertial;
            if inr.mass > 0.0 {
                let r = inr.com.rotation.to_rotation_matrix();
                let i_link: Matrix3<f64> = r.matrix() * inr.inertia * r.matrix().transpose();
                let i32m = i_link.cast::<f32>();
                let mp = MassProperties::with_inertia_matrix(
                    v32(&inr.com.translation.vector),
                    inr.mass as f32,
                    rapier3d::math::Matrix::from_cols_array(&[
                        i32m[(0, 0)],
                        i32m[(1, 0)],
                        i32m[(2, 0)],
                        i32m[(0, 1)],
                        i32m[(1, 1)],
                        i32m[(2, 1)],
                        i32m[(0, 2)],
                        i32m[(1, 2)],
                        i32m[(2, 2)],
                    ]),
                )
                .transform_by(&pose32(&lb.body_t_link));
                let (_, owner) = body_link
                    .iter()
                    .find(|(h, _)| *h == lb.body)
                    .copied()
                    .expect("body");
                mass[owner] = Some(match mass[owner] {
                    Some(m) => m + mp,
                    None => mp,
                });
            }
        }
        for &(h, l) in &body_link {
            if let Some(mp) = mass[l]
                && let Some(b) = self.pw.bodies.get_mut(h)
                && b.is_dynamic()
            {
                b.set_additional_mass_properties(mp, true);
            }
        }
        // Joints: one multibody per arm (each arm's base is its own fixed body).
        for &j in kin.topological_joints() {
            let jt = &kin.joints()[j];
            if jt.kind == JointKind::Fixed {
                continue;
            }
            let parent = links[jt.parent];
            let child = links[jt.child];
            let a = align_x(&jt.axis.into_inner());
            let frame1 =
                parent.body_t_link * jt.origin * Isometry3::from_parts(Default::default(), a);
            let frame2 = Isometry3::from_parts(Default::default(), a);
            let (mask, axis) = if jt.kind.is_rotational() {
                (JointAxesMask::LOCKED_REVOLUTE_AXES, JointAxis::AngX)
            } else {
                (JointAxesMask::LOCKED_PRISMATIC_AXES, JointAxis::LinX)
            };
            let group = robot.joint_group(j);
            let gains = match group {
                DofGroup::Hand(_) => self.config.finger,
                _ => self.config.arm,
            };
            let (dof, multiplier, offset) = match jt.drive {
                JointDrive::Dof(d) => (d, 1.0, 0.0),
                JointDrive::Mimic {
                    dof,
                    multiplier,
                    offset,
                } => (dof, multiplier, offset),
                JointDrive::Fixed => unreachable!(),
            };
            let target = multiplier * q0[dof] + offset;
            let coupled = matches!(jt.drive, JointDrive::Mimic { .. })
                && self.config.mimic == MimicModel::Coupled;
            let mut b = GenericJointBuilder::new(mask)
                .local_frame1(pose32(&frame1))
                .local_frame2(pose32(&frame2))
                .contacts_enabled(false);
            if !coupled {
                b = b
                    .motor_model(
                        axis,
                        if gains.force_based {
                            MotorModel::ForceBased
                        } else {
                            MotorModel::AccelerationBased
                        },
                    )
                    .motor_position(
                        axis,
                        target as f32,
                        gains.stiffness as f32,
                        gains.damping as f32,
                    );
                if jt.effort.is_finite() {
                    b = b.motor_max_force(axis, jt.effort as f32);
                }
            }
            // A coupled joint's range follows from its source's limits through the linkage; a
            // second limit on it would over-constrain the multibody.
            if jt.lower.is_finite() && jt.upper.is_finite() && !coupled {
                b = b.limits(axis, [jt.lower as f32, jt.upper as f32]);
            }
            let handle = self
                .pw
                .multibody_joints
                .insert(parent.body, child.body, b.build(), true)
                .ok_or_else(|| {
                    WorldError::Robot(format!(
                        "joint '{}': Rapier rejected the multibody joint",
                        jt.name
                    ))
                })?;
            self.joint_motor[j] = Some(self.motors.len());
            self.motors.push(MotorJoint {
                joint: j,
                handle,
                axis,
                dof,
                multiplier,
                offset,
                stiffness: gains.stiffness,
                damping: gains.damping,
                coupled,
            });
        }
        // Mimic linkages: q_mimic − multiplier · q_source − offset = 0 in reduced coordinates.
        for m in self.motors.iter().filter(|m| m.coupled) {
            let src_joint = kin.joint_id(&kin.dof_joint(m.dof).name).expect("dof joint");
            let src = self.joint_motor[src_joint].map(|i| self.motors[i].handle);
            let Some(src) = src else {
                return Err(WorldError::Robot(format!(
                    "mimic joint '{}': its source has no Rapier joint",
                    kin.joints()[m.joint].name
                )));
            };
            let (Some((_, l1)), Some((_, l2))) = (
                self.pw.multibody_joints.get(src),
                self.pw.multibody_joints.get(m.handle),
            ) else {
                return Err(WorldError::Robot(
                    "mimic coupling: joint not in a multibody".into(),
                ));
            };
            let slot = if m.axis == JointAxis::AngX { 3 } else { 0 };
            let (mb, _) = self.pw.multibody_joints.get_mut(m.handle).expect("joint");
            mb.add_dof_coupling(MultibodyDofCoupling {
                link1: l1,
                dof1: 0,
                axis1: slot,
                link2: l2,
                dof2: 0,
                axis2: slot,
                coeff: m.multiplier as f32,
                offset: m.offset as f32,
            });
        }
        self.links = links;
        self.last_command = vec![None; self.motors.len()];
        self.dof_motor = (0..kin.ndof())
            .map(|d| {
                kin.joint_id(&kin.dof_joint(d).name)
                    .and_then(|j| self.joint_motor[j])
            })
            .collect();
        // Self-contacts off, then move every multibody to q0.
        let mut seen = vec![];
        for m in &self.motors {
            let Some(link_id) = self
                .pw
                .multibody_joints
                .rigid_body_link(self.links[kin.joints()[m.joint].child].body)
                .copied()
            else {
                continue;
            };
            if seen.contains(&link_id.multibody) {
                continue;
            }
            seen.push(link_id.multibody);
        }
        for mbi in seen {
            let mb = self
                .pw
                .multibody_joints
                .get_multibody_mut(mbi)
                .expect("multibody");
            mb.set_self_contacts_enabled(false);
            mb.forward_kinematics(&self.pw.bodies, true);
        }
        self.set_configuration(q0);
        Ok(())
    }

    /// Puts the robot at configuration `q` with zero velocity, motor targets at `q`. For world
    /// construction and resets only: it moves robot links, never objects.
    fn set_configuration(&mut self, q: &[f64]) {
        let kin = &self.robot.kinematics;
        let mut per_mb: Vec<(MultibodyIndex, Vec<(usize, f64)>)> = vec![];
        for m in &self.motors {
            let (mb, link_id) = self.pw.multibody_joints.get(m.handle).expect("joint");
            let link = mb.link(link_id).expect("link");
            let cur = link.joint().coords()[if m.axis == JointAxis::AngX { 3 } else { 0 }] as f64;
            let target = kin.joint_value(m.joint, q);
            let child = self.links[kin.joints()[m.joint].child].body;
            let mbi = self
                .pw
                .multibody_joints
                .rigid_body_link(child)
                .expect("link")
                .multibody;
            let entry = match per_mb.iter_mut().find(|(i, _)| *i == mbi) {
                Some(e) => e,
                None => {
                    per_mb.push((mbi, vec![]));
                    per_mb.last_mut().expect("pushed")
                }
            };
            entry.1.push((link.assembly_id(), target - cur));
        }
        for (mbi, disps) in per_mb {
            let mb = self
                .pw
                .multibody_joints
                .get_multibody_mut(mbi)
                .expect("multibody");
            let mut disp = vec![0.0f32; mb.ndofs()];
            for (a, d) in disps {
                disp[a] = d as f32;
            }
            mb.apply_displacements(&disp);
            mb.forward_kinematics(&self.pw.bodies, true);
            mb.update_rigid_bodies(&mut self.pw.bodies, true);
            mb.generalized_velocity_mut().fill(0.0);
        }
        let zero = vec![0.0; q.len()];
        // Lengths were checked by `World::new`.
        let _ = self.set_targets(q, &zero);
    }

    /// Adds an object; returns its index.
    pub fn add_object(&mut self, spec: ObjectSpec) -> Result<usize, WorldError> {
        spec.validate()?;
        let shape = object_shape(&spec.shape).ok_or_else(|| ObjectError {
            object: spec.name.clone(),
            field: "shape",
            value: "degenerate convex hull".into(),
            expected: "points spanning a volume",
        })?;
        let idx = self.objects.len();
        let rb = match spec.mobility {
            Mobility::Dynamic => RigidBodyBuilder::dynamic()
                .linear_damping(spec.linear_damping as f32)
                .angular_damping(spec.angular_damping as f32)
                .linvel(v32(&spec.linear_velocity)),
            Mobility::Fixed => RigidBodyBuilder::fixed(),
        }
        .pose(pose32(&spec.pose));
        let body = self.pw.insert_body(rb);
        let mut c = ColliderBuilder::new(shape)
            .friction(spec.friction as f32)
            .restitution(spec.restitution as f32)
            .collision_groups(InteractionGroups::new(
                G_OBJECT,
                Group::ALL,
                InteractionTestMode::And,
            ))
            .user_data(Tag::Object(idx).encode());
        if spec.mobility == Mobility::Dynamic {
            c = c.mass(spec.mass as f32);
        }
        self.pw.insert_collider(c, Some(body));
        self.objects.push(ObjectEntry { spec, body });
        Ok(idx)
    }

    /// Joins two objects (an impulse joint: objects are not part of the robot's multibodies);
    /// returns the joint's index. The two objects do not collide with each other.
    pub fn add_object_joint(&mut self, spec: ObjectJointSpec) -> Result<usize, WorldError> {
        let n = self.objects.len();
        let bad = |field: &'static str, value: String, expected: &'static str| {
            WorldError::Object(ObjectError {
                object: format!("joint {}–{}", spec.parent, spec.child),
                field,
                value,
                expected,
            })
        };
        if spec.parent >= n || spec.child >= n || spec.parent == spec.child {
            return Err(bad(
                "parent/child",
                format!("{}/{}", spec.parent, spec.child),
                "two different existing object indices",
            ));
        }
        for (f, a) in [
            ("parent_anchor", &spec.parent_anchor),
            ("child_anchor", &spec.child_anchor),
        ] {
            let q = a.rotation_xyzw;
            let norm = q.iter().map(|v| v * v).sum::<f64>().sqrt();
            if a.translation.iter().chain(q.iter()).any(|v| !v.is_finite())
                || (norm - 1.0).abs() > 1e-6
            {
                return Err(bad(
                    f,
                    format!("{a:?}"),
                    "finite numbers and a unit quaternion",
                ));
            }
        }
        let (f1, f2) = (
            spec.parent_anchor.to_isometry(),
            spec.child_anchor.to_isometry(),
        );
        let joint: GenericJoint = match spec.kind {
            ObjectJointKind::Prismatic { limits, friction } => {
                if !(limits.iter().all(|v| v.is_finite())
                    && limits[0] <= limits[1]
                    && friction.is_finite()
                    && friction >= 0.0)
                {
                    return Err(bad(
                        "kind",
                        format!("{:?}", spec.kind),
                        "finite limits with lower ≤ upper and friction ≥ 0 N",
                    ));
                }
                let mut j = GenericJointBuilder::new(JointAxesMask::LOCKED_PRISMATIC_AXES)
                    .local_frame1(pose32(&f1))
                    .local_frame2(pose32(&f2))
                    .limits(JointAxis::LinX, [limits[0] as f32, limits[1] as f32])
                    .contacts_enabled(false)
                    .build();
                // Dry friction: drive the slide velocity to zero with at most `friction` newtons.
                j.set_motor_model(JointAxis::LinX, MotorModel::ForceBased)
                    .set_motor_velocity(JointAxis::LinX, 0.0, 1.0e3)
                    .set_motor_max_force(JointAxis::LinX, friction as f32);
                j
            }
            ObjectJointKind::Compliant {
                natural_frequency,
                damping_ratio,
            } => {
                if !(natural_frequency.is_finite()
                    && natural_frequency > 0.0
                    && damping_ratio.is_finite()
                    && damping_ratio >= 0.0)
                {
                    return Err(bad(
                        "kind",
                        format!("{:?}", spec.kind),
                        "a natural frequency > 0 Hz and a damping ratio ≥ 0",
                    ));
                }
                GenericJointBuilder::new(JointAxesMask::LOCKED_FIXED_AXES)
                    .local_frame1(pose32(&f1))
                    .local_frame2(pose32(&f2))
                    .softness(SpringCoefficients::new(
                        natural_frequency as f32,
                        damping_ratio as f32,
                    ))
                    .contacts_enabled(false)
                    .build()
            }
        };
        let (b1, b2) = (
            self.objects[spec.parent].body,
            self.objects[spec.child].body,
        );
        self.pw.insert_impulse_joint(b1, b2, joint);
        self.object_joints.push(ObjectJointEntry { spec });
        Ok(self.object_joints.len() - 1)
    }

    /// Number of object joints.
    pub fn num_object_joints(&self) -> usize {
        self.object_joints.len()
    }

    /// The spec an object joint was added with.
    pub fn object_joint_spec(&self, joint: usize) -> &ObjectJointSpec {
        &self.object_joints[joint].spec
    }

    /// Position of an object joint: for a prismatic joint, the slide [m] of the child's anchor
    /// along the parent anchor's x axis; for a compliant weld, how far it is stretched [m].
    pub fn object_joint_position(&self, joint: usize) -> f64 {
        let s = &self.object_joints[joint].spec;
        let a1 = self.object_pose(s.parent) * s.parent_anchor.to_isometry();
        let a2 = self.object_pose(s.child) * s.child_anchor.to_isometry();
        let d = a2.translation.vector - a1.translation.vector;
        match s.kind {
            ObjectJointKind::Prismatic { .. } => d.dot(&(a1.rotation * Vector3::x())),
            ObjectJointKind::Compliant { .. } => d.norm(),
        }
    }

    /// The configuration the motors were last told to reach (configuration vector).
    pub fn commanded(&self) -> &[f64] {
        &self.commanded
    }

    /// Sets joint position targets (configuration vector) and velocity feed-forward.
    /// Mimic joints get `multiplier · target + offset`.
    ///
    /// Robot bodies never sleep (see docs/physics.md: letting them sleep put holding
    /// arms to sleep, and even a stricter idle-arm policy went with more slipped grasps). A
    /// changed target still wakes a sleeping body, should one ever sleep.
    pub fn set_targets(&mut self, q: &[f64], qd: &[f64]) -> Result<(), crate::plan::PlanError> {
        let n = self.robot.ndof();
        for v in [q, qd] {
            if v.len() != n {
                return Err(crate::plan::PlanError::Width {
                    tick: 0,
                    expected: n,
                    got: v.len(),
                });
            }
        }
        self.commanded = q.to_vec();
        let kin = &self.robot.kinematics;
        for (mi, m) in self.motors.iter().enumerate() {
            let target = m.multiplier * q[m.dof] + m.offset;
            let vel = m.multiplier * qd[m.dof];
            let cmd = (target as f32, vel as f32);
            if m.coupled {
                continue;
            }
            if self.last_command[mi] != Some(cmd) {
                self.last_command[mi] = Some(cmd);
                let body = self.links[kin.joints()[m.joint].child].body;
                if self.pw.bodies.get(body).is_some_and(|b| b.is_sleeping()) {
                    self.pw.wake_up(body, true);
                }
            }
            if let Some((mb, link_id)) = self.pw.multibody_joints.get_mut(m.handle)
                && let Some(link) = mb.link_mut(link_id)
            {
                link.joint.data.set_motor(
                    m.axis,
                    target as f32,
                    vel as f32,
                    m.stiffness as f32,
                    m.damping as f32,
                );
            }
        }
        Ok(())
    }

    /// The motor of configuration index `dof` (its source joint's), if it has one.
    fn dof_motor(&self, dof: usize) -> Option<&MotorJoint> {
        self.dof_motor
            .get(dof)
            .copied()
            .flatten()
            .map(|mi| &self.motors[mi])
    }

    /// The torque [N·m] (force [N] for a prismatic joint) that the position motor of
    /// configuration index `dof` applies now: Rapier's force-based motor law
    /// `τ = k (q* − q) + c (q̇* − q̇)`, clipped at the motor's force limit. For a hand actuator
    /// this is the drive's own force reading (the RH56 firmware's `FORCE_ACT`). 0 for a dof
    /// without a motor or with an acceleration-based one (whose spring is no torque).
    pub fn dof_motor_torque(&self, dof: usize) -> f64 {
        let Some(m) = self.dof_motor(dof) else {
            return 0.0;
        };
        let Some((mb, link_id)) = self.pw.multibody_joints.get(m.handle) else {
            return 0.0;
        };
        let Some(motor) = mb.link(link_id).and_then(|l| l.joint.data.motor(m.axis)) else {
            return 0.0;
        };
        if motor.model != MotorModel::ForceBased {
            return 0.0;
        }
        let j = m.joint;
        let tau = motor.stiffness as f64 * (motor.target_pos as f64 - self.joint_value(j))
            + motor.damping as f64 * (motor.target_vel as f64 - self.joint_velocity(j));
        let max = motor.max_force as f64;
        tau.clamp(-max, max)
    }

    /// Sets the force limit [N·m] of the position motor of configuration index `dof` (its
    /// source joint's; mimic joints keep theirs). A hand drive that stops and locks holds
    /// more than it can push with (see [`crate::rh56`]).
    pub fn set_dof_motor_max_force(&mut self, dof: usize, max_force: f64) {
        let Some(&m) = self.dof_motor(dof) else {
            return;
        };
        if let Some((mb, link_id)) = self.pw.multibody_joints.get_mut(m.handle)
            && let Some(link) = mb.link_mut(link_id)
        {
            link.joint
                .data
                .set_motor_max_force(m.axis, max_force as f32);
        }
    }

    /// Advances the physics by one step.
    pub fn step(&mut self) {
        self.pw.step();
        self.quarantined |= !self.pw.quarantine().is_empty();
        self.steps += 1;
        self.time = self.steps as f64 * self.config.dt;
    }

    /// Number of robot link bodies that are asleep (diagnostics).
    pub fn sleeping_robot_bodies(&self) -> usize {
        let mut hs: Vec<RigidBodyHandle> = self.links.iter().map(|l| l.body).collect();
        hs.sort_by_key(|h| h.into_raw_parts());
        hs.dedup();
        hs.iter()
            .filter(|h| self.pw.bodies.get(**h).is_some_and(|b| b.is_sleeping()))
            .count()
    }

    /// Turns on Rapier's per-stage timers (for profiling; off by default).
    pub fn enable_profiling(&mut self) {
        self.pw.physics_pipeline.counters.enable();
    }

    /// Rapier's per-stage timings of the last step (when profiling is on).
    pub fn profile_report(&self) -> String {
        self.pw.physics_pipeline.counters.to_string()
    }

    /// Whether Rapier has quarantined a body whose state went non-finite (since construction).
    pub fn quarantined(&self) -> bool {
        self.quarantined
    }

    /// Simulated time [s].
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn config(&self) -> &PhysicsConfig {
        &self.config
    }
    pub fn robot(&self) -> &Arc<RobotModel> {
        &self.robot
    }

    /// Measured value of kinematic joint `j` (0 for fixed joints).
    pub fn joint_value(&self, j: usize) -> f64 {
        let Some(mi) = self.joint_motor[j] else {
            return 0.0;
        };
        let m = &self.motors[mi];
        let (mb, link_id) = self.pw.multibody_joints.get(m.handle).expect("joint");
        mb.link(link_id).expect("link").joint().coords()
            [if m.axis == JointAxis::AngX { 3 } else { 0 }] as f64
    }

    /// Measured velocity of kinematic joint `j`.
    pub fn joint_velocity(&self, j: usize) -> f64 {
        let Some(mi) = self.joint_motor[j] else {
            return 0.0;
        };
        let m = &self.motors[mi];
        let (mb, link_id) = self.pw.multibody_joints.get(m.handle).expect("joint");
        let a = mb.link(link_id).expect("link").assembly_id();
        mb.generalized_velocity()[a] as f64
    }

    /// Measured value of every kinematic joint (mimic joints as simulated, not by their law).
    pub fn joint_values(&self) -> Vec<f64> {
        (0..self.joint_motor.len())
            .map(|j| self.joint_value(j))
            .collect()
    }

    /// Measured configuration vector (independent joints).
    pub fn configuration(&self) -> Vec<f64> {
        let kin = &self.robot.kinematics;
        (0..kin.ndof())
            .map(|d| self.joint_value(kin.joint_id(&kin.dof_joint(d).name).expect("dof joint")))
            .collect()
    }

    /// World pose of a robot link. For multibody links this is the multibody's own forward
    /// kinematics of its joint coordinates (the reduced-coordinate state): in rare steps with
    /// violent contacts Rapier 0.36 leaves a link's rigid-body pose a few mm off it.
    pub fn link_pose(&self, link: usize) -> Isometry3<f64> {
        let lb = self.links[link];
        if let Some(li) = self.pw.multibody_joints.rigid_body_link(lb.body)
            && let Some(l) = self
                .pw
                .multibody_joints
                .get_multibody(li.multibody)
                .and_then(|mb| mb.link(li.id))
        {
            return iso64(l.local_to_world()) * lb.body_t_link;
        }
        iso64(self.pw.bodies[lb.body].position()) * lb.body_t_link
    }

    /// World pose of a robot link from its Rapier rigid body (the pose its colliders use).
    pub fn link_body_pose(&self, link: usize) -> Isometry3<f64> {
        let lb = self.links[link];
        iso64(self.pw.bodies[lb.body].position()) * lb.body_t_link
    }

    /// World poses of every robot link.
    pub fn link_poses(&self) -> Vec<Isometry3<f64>> {
        (0..self.links.len()).map(|l| self.link_pose(l)).collect()
    }

    pub fn num_objects(&self) -> usize {
        self.objects.len()
    }
    pub fn object_spec(&self, i: usize) -> &ObjectSpec {
        &self.objects[i].spec
    }
    /// Index of the object with this name.
    pub fn object_id(&self, name: &str) -> Option<usize> {
        self.objects.iter().position(|o| o.spec.name == name)
    }
    pub fn object_pose(&self, i: usize) -> Isometry3<f64> {
        iso64(self.pw.bodies[self.objects[i].body].position())
    }
    /// Linear and angular velocity of an object's centre of mass (world frame).
    pub fn object_velocity(&self, i: usize) -> (Vector3<f64>, Vector3<f64>) {
        let b = &self.pw.bodies[self.objects[i].body];
        (v64(b.linvel()), v64(b.angvel()))
    }
    /// Kinetic energy of an object [J].
    pub fn object_kinetic_energy(&self, i: usize) -> f64 {
        self.pw.bodies[self.objects[i].body].kinetic_energy() as f64
    }
    /// Mass of an object as simulated [kg].
    pub fn object_mass(&self, i: usize) -> f64 {
        self.pw.bodies[self.objects[i].body].mass() as f64
    }
    /// World position of an object's centre of mass.
    pub fn object_com(&self, i: usize) -> Vector3<f64> {
        v64(self.pw.bodies[self.objects[i].body].center_of_mass())
    }

    /// Every touching contact (distance ≤ 0) that involves the robot or an object.
    pub fn contacts(&self) -> Vec<Contact> {
        let mut out = vec![];
        for pair in self.pw.narrow_phase.contact_pairs() {
            if !pair.has_any_active_contact() {
                continue;
            }
            let (Some(c1), Some(c2)) = (
                self.pw.colliders.get(pair.collider1),
                self.pw.colliders.get(pair.collider2),
            ) else {
                continue;
            };
            let (Some(a), Some(b)) = (Tag::decode(c1.user_data), Tag::decode(c2.user_data)) else {
                continue;
            };
            for m in pair.manifolds() {
                let points: Vec<ContactPoint> = m
                    .points
                    .iter()
                    .filter(|p| p.dist <= 0.0)
                    .map(|p| ContactPoint {
                        point: v64(c1.position().transform_point(p.local_p1)),
                        distance: p.dist as f64,
                        normal_impulse: p.data.impulse as f64,
                    })
                    .collect();
                if !points.is_empty() {
                    out.push(Contact {
                        a,
                        b,
                        normal: v64(m.data.normal),
                        points,
                    });
                }
            }
        }
        out.sort_by_key(|c| (c.a, c.b));
        out
    }

    /// Contact manifolds deeper than `depth` [m], each compared with a fresh exact contact
    /// query between the same two shapes at their current poses (development aid: tells a
    /// deep manifold left by the narrow phase from a real overlap).
    pub fn deep_contacts(&self, depth: f64) -> Vec<String> {
        let mut out = vec![];
        for pair in self.pw.narrow_phase.contact_pairs() {
            let (Some(c1), Some(c2)) = (
                self.pw.colliders.get(pair.collider1),
                self.pw.colliders.get(pair.collider2),
            ) else {
                continue;
            };
            for m in pair.manifolds() {
                let deepest = m.points.iter().map(|p| p.dist).fold(0.0f32, f32::min);
                if (-deepest as f64) <= depth {
                    continue;
                }
                let fresh = rapier3d::parry::query::contact(
                    c1.position(),
                    c1.shape(),
                    c2.position(),
                    c2.shape(),
                    0.0,
                );
                out.push(format!(
                    "{:?} ({:?}) – {:?} ({:?}): manifold {:.1} mm over {} points, normal {:?}; exact query: {:?}",
                    Tag::decode(c1.user_data),
                    c1.shape().shape_type(),
                    Tag::decode(c2.user_data),
                    c2.shape().shape_type(),
                    -deepest * 1e3,
                    m.points.len(),
                    m.data.normal,
                    fresh.map(|c| c.map(|c| format!("{:.1} mm", -c.dist * 1e3))),
                ));
            }
        }
        out
    }

    /// Casts a ray from `origin` along `dir` (normalised here); the nearest hit within `max_dist`.
    /// The query uses the broad phase as of the last step: colliders added since then are
    /// not seen until the world has stepped once.
    pub fn cast_ray(
        &self,
        origin: &Point3<f64>,
        dir: &Vector3<f64>,
        max_dist: f64,
    ) -> Option<RayHit> {
        self.cast_ray_filtered(origin, dir, max_dist, true)
    }

    /// [`World::cast_ray`] that passes through the robot's links (what a camera sees of the
    /// scene when the robot is out of its view).
    pub fn cast_ray_without_robot(
        &self,
        origin: &Point3<f64>,
        dir: &Vector3<f64>,
        max_dist: f64,
    ) -> Option<RayHit> {
        self.cast_ray_filtered(origin, dir, max_dist, false)
    }

    fn cast_ray_filtered(
        &self,
        origin: &Point3<f64>,
        dir: &Vector3<f64>,
        max_dist: f64,
        robot: bool,
    ) -> Option<RayHit> {
        let d = dir.try_normalize(1e-12)?;
        let ray = Ray::new(v32(&origin.coords), v32(&d));
        let not_robot = |_: ColliderHandle, c: &Collider| {
            !matches!(Tag::decode(c.user_data), Some(Tag::Robot(_)))
        };
        let filter = if robot {
            QueryFilter::default()
        } else {
            QueryFilter::default().predicate(&not_robot)
        };
        let (h, hit) = self
            .pw
            .cast_ray_and_get_normal(&ray, max_dist as f32, true, filter)?;
        let tag = Tag::decode(self.pw.colliders.get(h)?.user_data)?;
        Some(RayHit {
            tag,
            distance: hit.time_of_impact as f64,
            normal: v64(hit.normal),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn random_q(robot: &RobotModel, rng: &mut impl Rng) -> Vec<f64> {
        let (lo, hi) = robot.kinematics.dof_limits();
        lo.iter()
            .zip(&hi)
            .map(|(l, h)| rng.random_range(l.max(-3.0)..=h.min(3.0)))
            .collect()
    }

    /// A can rolling across the floor beyond where the old 6 × 6 m floor ended stays on it
    /// (on the old floor it rolled off the edge and fell, ending trials physics-invalid at
    /// the 5 m/s health limit).
    #[test]
    fn a_can_rolling_off_the_old_floor_stays_on_the_floor() {
        let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
        let floor = -TableSpec::default().height;
        let r = 0.035; // `library::distractor(0)`: the mug-sized cylinder
        // On its side (its axis along x), 0.5 m inside the old floor's edge at y = −3 m,
        // rolling out at 1 m/s.
        let pose = Isometry3::from_parts(
            nalgebra::Translation3::new(1.0, -2.5, floor + r + 0.002),
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), std::f64::consts::FRAC_PI_2),
        );
        let i = w.add_object(crate::library::distractor(0, pose)).unwrap();
        let body = w.objects[i].body;
        w.pw.bodies[body].set_linvel(Vector::new(0.0, -1.0, 0.0), true);
        w.pw.bodies[body].set_angvel(Vector::new(1.0 / r as f32, 0.0, 0.0), true);
        let mut fastest: f64 = 0.0;
        for _ in 0..3000 {
            w.step();
            fastest = fastest.max(w.object_velocity(i).0.norm());
        }
        let p = w.object_com(i);
        assert!(
            p.y < -3.5 && (p.z - (floor + r)).abs() < 0.005 && fastest < 1.5,
            "the can at {p:?} (floor at {floor} m), fastest {fastest:.2} m/s"
        );
    }

    /// At rest at home (no violent contacts), the rigid bodies that carry the colliders agree
    /// with the kinematic model too.
    #[test]
    fn collider_bodies_agree_with_fk_at_rest() {
        let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
        for _ in 0..100 {
            w.step();
        }
        let robot = w.robot().clone();
        let fk = robot.kinematics.fk_joint_values(&w.joint_values());
        for (l, want) in fk.iter().enumerate() {
            let got = w.link_body_pose(l);
            let dp = (got.translation.vector - want.translation.vector).norm();
            assert!(
                dp < 1e-3,
                "link {} body pose off by {dp} m",
                robot.kinematics.links()[l].name
            );
        }
    }

    /// The kinematic model and the Rapier multibodies agree link by link at random
    /// configurations, at construction and after one physics step held by the motors.
    #[test]
    fn fk_agrees_with_rapier_links() {
        let robot = Arc::new(RobotModel::project_default());
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for _ in 0..5 {
            let q = random_q(&robot, &mut rng);
            let mut w = World::new(
                robot.clone(),
                PhysicsConfig::default(),
                TableSpec::default(),
                &q,
            )
            .unwrap();
            let fk = robot.kinematics.fk(&q);
            for (l, want) in fk.iter().enumerate() {
                let got = w.link_pose(l);
                let dp = (got.translation.vector - want.translation.vector).norm();
                let da = got.rotation.angle_to(&want.rotation);
                assert!(
                    dp < 1e-4 && da < 1e-3,
                    "link {} at build: dp {dp} da {da}",
                    robot.kinematics.links()[l].name
                );
            }
            let meas = w.configuration();
            for d in 0..q.len() {
                assert!(
                    (meas[d] - q[d]).abs() < 1e-4,
                    "dof {d}: {} vs {}",
                    meas[d],
                    q[d]
                );
            }
            w.step();
            let fk = robot.kinematics.fk_joint_values(&w.joint_values());
            for (l, want) in fk.iter().enumerate() {
                let got = w.link_pose(l);
                let dp = (got.translation.vector - want.translation.vector).norm();
                assert!(
                    dp < 1e-4,
                    "link {} after a step: {dp} m",
                    robot.kinematics.links()[l].name
                );
            }
        }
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
