//! Reading a URDF into a [`KinematicModel`]: links, joints, mimic couplings, limits, drives and
//! collision shapes, each error naming the file and the element.

use super::*;

impl KinematicModel {
    /// Builds the model from URDF text; `source_name` (a path or label) prefixes every error.
    pub fn from_urdf_str(text: &str, source_name: &str) -> Result<Self, KinematicsError> {
        let robot = urdf_rs::read_from_string(text).map_err(|e| KinematicsError::Parse {
            source_name: source_name.to_string(),
            message: e.to_string(),
        })?;
        Self::from_urdf(&robot, source_name)
    }

    /// Builds the model from a parsed urdf-rs robot.
    pub fn from_urdf(robot: &urdf_rs::Robot, source_name: &str) -> Result<Self, KinematicsError> {
        let sn = || source_name.to_string();
        let mut link_index = HashMap::new();
        let mut links = Vec::with_capacity(robot.links.len());
        for l in &robot.links {
            let mut collisions = vec![];
            for c in &l.collision {
                let shape = match &c.geometry {
                    urdf_rs::Geometry::Box { size } => Shape::Box {
                        half_extents: Vector3::new(size[0], size[1], size[2]) * 0.5,
                    },
                    urdf_rs::Geometry::Cylinder { radius, length } => Shape::Cylinder {
                        radius: *radius,
                        length: *length,
                    },
                    urdf_rs::Geometry::Capsule { radius, length } => Shape::Capsule {
                        radius: *radius,
                        length: *length,
                    },
                    urdf_rs::Geometry::Sphere { radius } => Shape::Sphere { radius: *radius },
                    urdf_rs::Geometry::Mesh { filename, .. } => {
                        return Err(KinematicsError::UnsupportedGeometry {
                            source_name: sn(),
                            link: l.name.clone(),
                            what: format!("mesh '{filename}'"),
                        });
                    }
                };
                let sizes: Vec<f64> = match shape {
                    Shape::Box { half_extents } => half_extents.iter().copied().collect(),
                    Shape::Cylinder { radius, length } | Shape::Capsule { radius, length } => {
                        vec![radius, length]
                    }
                    Shape::Sphere { radius } => vec![radius],
                };
                if sizes.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
                    return Err(KinematicsError::BadGeometry {
                        source_name: sn(),
                        link: l.name.clone(),
                        what: format!("{shape:?}"),
                    });
                }
                if !finite_pose(&c.origin) {
                    return Err(KinematicsError::BadOrigin {
                        source_name: sn(),
                        element: format!("link '{}' <collision>", l.name),
                    });
                }
                collisions.push((iso(&c.origin), shape));
            }
            let i = &l.inertial.inertia;
            let inertia = Matrix3::new(
                i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
            );
            let mass = l.inertial.mass.value;
            if !(mass.is_finite() && mass >= 0.0)
                || inertia.iter().any(|v| !v.is_finite())
                || [i.ixx, i.iyy, i.izz].iter().any(|v| *v < 0.0)
                || !finite_pose(&l.inertial.origin)
            {
                return Err(KinematicsError::BadInertial {
                    source_name: sn(),
                    link: l.name.clone(),
                    message: format!(
                        "mass {mass}, inertia and origin: expected finite values, mass ≥ 0 and ixx, iyy, izz ≥ 0"
                    ),
                });
            }
            link_index.insert(l.name.clone(), links.len());
            links.push(Link {
                name: l.name.clone(),
                parent_joint: None,
                inertial: Inertial {
                    mass,
                    com: iso(&l.inertial.origin),
                    inertia,
                },
                collisions: fuse_capsules(collisions),
            });
        }
        let mut joints = Vec::with_capacity(robot.joints.len());
        let mut joint_index = HashMap::new();
        for (ji, j) in robot.joints.iter().enumerate() {
            let find = |name: &str, role: &'static str| {
                link_index
                    .get(name)
                    .copied()
                    .ok_or_else(|| KinematicsError::UnknownLink {
                        source_name: sn(),
                        joint: j.name.clone(),
                        role,
                        link: name.to_string(),
                    })
            };
            let parent = find(&j.parent.link, "parent")?;
            let child = find(&j.child.link, "child")?;
            if let Some(prev) = links[child].parent_joint {
                return Err(KinematicsError::TwoParents {
                    source_name: sn(),
                    link: links[child].name.clone(),
                    first: robot.joints[prev].name.clone(),
                    second: j.name.clone(),
                });
            }
            links[child].parent_joint = Some(ji);
            let kind = match j.joint_type {
                urdf_rs::JointType::Fixed => JointKind::Fixed,
                urdf_rs::JointType::Revolute => JointKind::Revolute,
                urdf_rs::JointType::Continuous => JointKind::Continuous,
                urdf_rs::JointType::Prismatic => JointKind::Prismatic,
                ref other => {
                    return Err(KinematicsError::UnsupportedJoint {
                        source_name: sn(),
                        joint: j.name.clone(),
                        kind: format!("{other:?}").to_lowercase(),
                    });
                }
            };
            let a = Vector3::from(j.axis.xyz.0);
            let axis = Unit::try_new(a, 1e-12)
                .filter(|u| u.iter().all(|v| v.is_finite()))
                .ok_or_else(|| KinematicsError::BadAxis {
                    source_name: sn(),
                    joint: j.name.clone(),
                })?;
            if !finite_pose(&j.origin) {
                return Err(KinematicsError::BadOrigin {
                    source_name: sn(),
                    element: format!("joint '{}'", j.name),
                });
            }
            let (lower, upper) = match kind {
                JointKind::Revolute | JointKind::Prismatic => (j.limit.lower, j.limit.upper),
                _ => (f64::NEG_INFINITY, f64::INFINITY),
            };
            let limited = matches!(kind, JointKind::Revolute | JointKind::Prismatic);
            if limited && !(lower.is_finite() && upper.is_finite() && lower <= upper) {
                return Err(KinematicsError::BadLimit {
                    source_name: sn(),
                    joint: j.name.clone(),
                    lower,
                    upper,
                });
            }
            let pos = |v: f64| if v > 0.0 { v } else { f64::INFINITY };
            joint_index.insert(j.name.clone(), ji);
            joints.push(Joint {
                name: j.name.clone(),
                kind,
                parent,
                child,
                origin: iso(&j.origin),
                axis,
                lower,
                upper,
                velocity: pos(j.limit.velocity),
                effort: pos(j.limit.effort),
                drive: JointDrive::Fixed,
            });
        }
        let roots: Vec<usize> = (0..links.len())
            .filter(|&i| links[i].parent_joint.is_none())
            .collect();
        if roots.len() != 1 {
            return Err(KinematicsError::Root {
                source_name: sn(),
                found: roots.iter().map(|&i| links[i].name.clone()).collect(),
            });
        }
        // Topological order: breadth-first from the root (also rejects cycles: a cycle's links
        // would all have parents, so they are never reached and the count check fails).
        let mut children: Vec<Vec<usize>> = vec![vec![]; links.len()];
        for (ji, j) in joints.iter().enumerate() {
            children[j.parent].push(ji);
        }
        let mut order = Vec::with_capacity(joints.len());
        let mut frontier = vec![roots[0]];
        while let Some(l) = frontier.pop() {
            for &ji in children[l].iter().rev() {
                order.push(ji);
                frontier.push(joints[ji].child);
            }
        }
        if order.len() != joints.len() {
            return Err(KinematicsError::Root {
                source_name: sn(),
                found: vec!["(links in a cycle)".into()],
            });
        }
        // Independent coordinates in URDF order, then mimic laws resolved to them.
        let mut dofs = vec![];
        for (ji, j) in robot.joints.iter().enumerate() {
            if joints[ji].kind != JointKind::Fixed && j.mimic.is_none() {
                joints[ji].drive = JointDrive::Dof(dofs.len());
                dofs.push(ji);
            }
        }
        for (ji, j) in robot.joints.iter().enumerate() {
            let Some(m) = &j.mimic else { continue };
            if joints[ji].kind == JointKind::Fixed {
                continue;
            }
            let (mut mul, mut off) = (m.multiplier.unwrap_or(1.0), m.offset.unwrap_or(0.0));
            let mut src = m.joint.clone();
            let mut hops = 0;
            let dof = loop {
                let bad = || KinematicsError::BadMimic {
                    source_name: sn(),
                    joint: j.name.clone(),
                    mimicked: m.joint.clone(),
                };
                let &si = joint_index.get(&src).ok_or_else(bad)?;
                if joints[si].kind == JointKind::Fixed || hops > robot.joints.len() {
                    return Err(bad());
                }
                match &robot.joints[si].mimic {
                    None => {
                        break match joints[si].drive {
                            JointDrive::Dof(d) => d,
                            _ => return Err(bad()),
                        };
                    }
                    Some(m2) => {
                        // value = mul·(m2.mul·q + m2.off) + off
                        off += mul * m2.offset.unwrap_or(0.0);
                        mul *= m2.multiplier.unwrap_or(1.0);
                        src = m2.joint.clone();
                        hops += 1;
                    }
                }
            };
            joints[ji].drive = JointDrive::Mimic {
                dof,
                multiplier: mul,
                offset: off,
            };
        }
        for j in &joints {
            if j.kind != JointKind::Fixed {
                // The moving body is the child link plus everything welded to it.
                let mut mass = 0.0;
                let mut stack = vec![j.child];
                while let Some(l) = stack.pop() {
                    mass += links[l].inertial.mass;
                    stack.extend(
                        joints
                            .iter()
                            .filter(|c| c.parent == l && c.kind == JointKind::Fixed)
                            .map(|c| c.child),
                    );
                }
                if mass <= 0.0 {
                    return Err(KinematicsError::Massless {
                        source_name: sn(),
                        link: links[j.child].name.clone(),
                        joint: j.name.clone(),
                    });
                }
            }
        }
        Ok(Self {
            name: robot.name.clone(),
            links,
            joints,
            order,
            dofs,
            link_index,
            joint_index,
        })
    }
}
