//! The world as it runs: motor targets, stepping, and what is read back (joints, links,
//! objects, contacts, ray casts).

use super::*;

impl World {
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
    pub(super) fn dof_motor(&self, dof: usize) -> Option<&MotorJoint> {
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

    pub(super) fn cast_ray_filtered(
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
