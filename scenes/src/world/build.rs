//! Building the world: the table, the floor, the robot from its URDF, objects and object
//! joints.

use super::*;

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
            // Rapier scales its normalized distances by the length unit.
            p.normalized_prediction_distance =
                (config.prediction_distance / config.length_unit) as f32;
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

    pub(super) fn build_robot(&mut self, q0: &[f64]) -> Result<(), WorldError> {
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
    pub(super) fn set_configuration(&mut self, q: &[f64]) {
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
}
