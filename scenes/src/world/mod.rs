//! The Rapier world: table, floor, the robot built from its URDF (one reduced-coordinate
//! multibody per arm with its hand, position motors on every joint, mimic joints as motors with
//! proportional targets), objects, contacts and ray casts.
//!
//! Kinematics run in f64; Rapier runs in f32; the conversions live in [`crate::shape_query`].
//!
//! `build` holds the construction (the robot from its URDF, objects, object joints); `state`
//! the motors, stepping and everything read back (joints, links, objects, contacts, rays).

use crate::config::{ConfigError, MimicModel, PhysicsConfig};
use crate::kinematics::{JointDrive, JointKind};
use crate::objects::{Mobility, ObjectError, ObjectJointKind, ObjectJointSpec, ObjectSpec};
use crate::robot::{DofGroup, RobotModel};
use nalgebra::{Isometry3, Matrix3, Point3, Vector3};
use rapier3d::prelude::*;
use std::sync::Arc;

pub use crate::shape_query::ShapeQuery;
use crate::shape_query::{
    align_x, collider_for, iso64, object_shape, pose32, shape_frame, v32, v64,
};

mod build;
mod state;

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

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::UnitQuaternion;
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
