//! Demo file format 2 (`objretarget-demo/2`): the message types as written, the conversion of
//! a [`HumanDemo`] into them ([`messages`]), and of read messages into the shared form the
//! reader checks (`into_v1`, the format-1 structs of the parent module).

use super::{DemonstratorInfo, FORMAT, Frame, Info, ObjectInfo, PhaseInfo, Units};
use crate::demo::HumanDemo;
use crate::layout::Placement;
use crate::task::Layout;
use nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitQuaternion};
use scenes::human::{BODY_KEYPOINTS, HandPose};
use scenes::objects::{ObjectShape, PoseSpec};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::BTreeMap;

/// A point `{x, y, z}` [m].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Xyz {
    x: f64,
    y: f64,
    z: f64,
}

impl From<&Point3<f64>> for Xyz {
    fn from(p: &Point3<f64>) -> Self {
        Self {
            x: p.x,
            y: p.y,
            z: p.z,
        }
    }
}

impl From<&[f64; 3]> for Xyz {
    fn from(p: &[f64; 3]) -> Self {
        Self {
            x: p[0],
            y: p[1],
            z: p[2],
        }
    }
}

impl Xyz {
    fn array(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct PlacementV2 {
    name: String,
    pose: PoseSpec,
    radius: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Param {
    name: String,
    value: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct LayoutV2 {
    task: String,
    trial: u64,
    seed: u64,
    placements: Vec<PlacementV2>,
    params: Vec<Param>,
}

/// A primitive shape in its part's frame (an [`ObjectShape`] that is not a compound).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub(super) enum PrimitiveV2 {
    Cuboid { half_extents: [f64; 3] },
    Sphere { radius: f64 },
    Cylinder { radius: f64, half_height: f64 },
    Capsule { radius: f64, half_height: f64 },
    ConvexHull { points: Vec<Xyz> },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct PartV2 {
    pose: PoseSpec,
    primitive: PrimitiveV2,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ObjectV2 {
    name: String,
    movable: bool,
    compound: bool,
    parts: Vec<PartV2>,
    surface: Vec<Xyz>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct InfoV2 {
    format: String,
    units: Units,
    task: String,
    demonstrator: DemonstratorInfo,
    seed: u64,
    rate_hz: f64,
    layout: LayoutV2,
    objects: Vec<ObjectV2>,
    phases: Vec<PhaseInfo>,
    body_keypoints: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct HandV2 {
    keypoints: Vec<Xyz>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct NamedPose {
    name: String,
    pose: PoseSpec,
}

/// Which fingertips touch an object.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Fingers {
    thumb: bool,
    index: bool,
    middle: bool,
    ring: bool,
    little: bool,
}

impl From<&[bool; 5]> for Fingers {
    fn from(c: &[bool; 5]) -> Self {
        Self {
            thumb: c[0],
            index: c[1],
            middle: c[2],
            ring: c[3],
            little: c[4],
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FrameV2 {
    t: f64,
    body: Vec<Xyz>,
    wrists: Vec<PoseSpec>,
    hands: Vec<HandV2>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    hand_poses: Option<Vec<HandPose>>,
    objects: Vec<NamedPose>,
    contacts: Vec<Fingers>,
}

pub(super) const IDENTITY: PoseSpec = PoseSpec {
    translation: [0.0; 3],
    rotation_xyzw: [0.0, 0.0, 0.0, 1.0],
};

/// A shape that is not a compound as a format-2 primitive.
pub(super) fn primitive_of(shape: &ObjectShape) -> Option<PrimitiveV2> {
    Some(match shape {
        ObjectShape::Cuboid { half_extents } => PrimitiveV2::Cuboid {
            half_extents: *half_extents,
        },
        ObjectShape::Sphere { radius } => PrimitiveV2::Sphere { radius: *radius },
        ObjectShape::Cylinder {
            radius,
            half_height,
        } => PrimitiveV2::Cylinder {
            radius: *radius,
            half_height: *half_height,
        },
        ObjectShape::Capsule {
            radius,
            half_height,
        } => PrimitiveV2::Capsule {
            radius: *radius,
            half_height: *half_height,
        },
        ObjectShape::ConvexHull { points } => PrimitiveV2::ConvexHull {
            points: points.iter().map(Xyz::from).collect(),
        },
        ObjectShape::Compound { .. } => return None,
    })
}

/// An object's shape as primitive parts in the object frame, and whether it is a compound: a
/// compound's parts (their poses as written; nested compounds flattened, poses composed), or
/// the one shape at the identity.
pub(super) fn shape_parts(shape: &ObjectShape) -> (bool, Vec<PartV2>) {
    fn nested(shape: &ObjectShape, at: Isometry3<f64>, out: &mut Vec<PartV2>) {
        match shape {
            ObjectShape::Compound { parts } => {
                for (pose, part) in parts {
                    nested(part, at * pose.to_isometry(), out);
                }
            }
            s => out.push(PartV2 {
                pose: PoseSpec::from(at),
                primitive: primitive_of(s).expect("not a compound"),
            }),
        }
    }
    match shape {
        ObjectShape::Compound { parts } => {
            let mut out = vec![];
            for (pose, part) in parts {
                match primitive_of(part) {
                    Some(primitive) => out.push(PartV2 {
                        pose: *pose,
                        primitive,
                    }),
                    None => nested(part, pose.to_isometry(), &mut out),
                }
            }
            (true, out)
        }
        s => (
            false,
            vec![PartV2 {
                pose: IDENTITY,
                primitive: primitive_of(s).expect("not a compound"),
            }],
        ),
    }
}

pub(super) fn primitive_shape(p: &PrimitiveV2) -> ObjectShape {
    match p {
        PrimitiveV2::Cuboid { half_extents } => ObjectShape::Cuboid {
            half_extents: *half_extents,
        },
        PrimitiveV2::Sphere { radius } => ObjectShape::Sphere { radius: *radius },
        PrimitiveV2::Cylinder {
            radius,
            half_height,
        } => ObjectShape::Cylinder {
            radius: *radius,
            half_height: *half_height,
        },
        PrimitiveV2::Capsule {
            radius,
            half_height,
        } => ObjectShape::Capsule {
            radius: *radius,
            half_height: *half_height,
        },
        PrimitiveV2::ConvexHull { points } => ObjectShape::ConvexHull {
            points: points.iter().map(|p| p.array()).collect(),
        },
    }
}

/// A format-2 object's shape: its one part (which must sit at the identity), or a compound.
pub(super) fn object_shape(o: &ObjectV2) -> Result<ObjectShape, String> {
    if o.compound {
        return Ok(ObjectShape::Compound {
            parts: o
                .parts
                .iter()
                .map(|p| (p.pose, primitive_shape(&p.primitive)))
                .collect(),
        });
    }
    match o.parts.as_slice() {
        [p] if p.pose == IDENTITY => Ok(primitive_shape(&p.primitive)),
        [_] => Err(
            "a single part of an object that is not compound must sit at the identity \
             pose (translation [0, 0, 0], rotation_xyzw [0, 0, 0, 1])"
                .into(),
        ),
        parts => Err(format!(
            "{} parts, expected 1 (or \"compound\": true)",
            parts.len()
        )),
    }
}

/// A layout pose as written (the quaternion unchecked; [`read`] checks it like every pose).
pub(super) fn placement_pose(p: &PoseSpec) -> Isometry3<f64> {
    let [x, y, z, w] = p.rotation_xyzw;
    Isometry3::from_parts(
        Translation3::from(nalgebra::Vector3::from(p.translation)),
        UnitQuaternion::new_unchecked(Quaternion::new(w, x, y, z)),
    )
}

impl InfoV2 {
    /// The info in the shared form the checks read; `Err(field, message)` names what is wrong.
    pub(super) fn into_v1(self) -> Result<Info, (String, String)> {
        let mut params = BTreeMap::new();
        for (i, p) in self.layout.params.into_iter().enumerate() {
            if params.insert(p.name.clone(), p.value).is_some() {
                return Err((
                    format!("layout.params[{i}].name"),
                    format!("'{}' appears twice", p.name),
                ));
            }
        }
        let mut objects = vec![];
        for (i, o) in self.objects.into_iter().enumerate() {
            let shape = object_shape(&o).map_err(|e| (format!("objects[{i}].parts"), e))?;
            objects.push(ObjectInfo {
                name: o.name,
                movable: o.movable,
                shape,
                surface: o.surface.into_iter().map(Xyz::array).collect(),
            });
        }
        Ok(Info {
            format: self.format,
            units: self.units,
            task: self.task,
            demonstrator: self.demonstrator,
            seed: self.seed,
            rate_hz: self.rate_hz,
            layout: Layout {
                task: self.layout.task,
                trial: self.layout.trial,
                seed: self.layout.seed,
                placements: self
                    .layout
                    .placements
                    .iter()
                    .map(|p| Placement {
                        name: p.name.clone(),
                        pose: placement_pose(&p.pose),
                        radius: p.radius,
                    })
                    .collect(),
                params,
            },
            objects,
            phases: self.phases,
            body_keypoints: self.body_keypoints,
        })
    }
}

impl FrameV2 {
    /// The frame in the shared form the checks read; `Err(field, message)` names what is wrong.
    pub(super) fn into_v1(self) -> Result<Frame, (String, String)> {
        let mut objects = BTreeMap::new();
        for (i, o) in self.objects.into_iter().enumerate() {
            if objects.insert(o.name.clone(), o.pose).is_some() {
                return Err((
                    format!("objects[{i}].name"),
                    format!("'{}' appears twice", o.name),
                ));
            }
        }
        Ok(Frame {
            t: self.t,
            body: self.body.into_iter().map(Xyz::array).collect(),
            wrists: self.wrists,
            hands: self
                .hands
                .into_iter()
                .map(|h| h.keypoints.into_iter().map(Xyz::array).collect())
                .collect(),
            hand_poses: self.hand_poses,
            objects,
            contacts: self
                .contacts
                .into_iter()
                .map(|c| [c.thumb, c.index, c.middle, c.ring, c.little])
                .collect(),
        })
    }
}

/// The JSON messages of a demo: info, then one frame message per frame.
pub(super) fn messages(demo: &HumanDemo) -> (Value, Vec<Value>) {
    let info = InfoV2 {
        format: FORMAT.into(),
        units: Units {
            length: "m".into(),
            angle: "rad".into(),
            time: "s".into(),
        },
        task: demo.task.clone(),
        demonstrator: DemonstratorInfo {
            id: demo.demonstrator.id.clone(),
            profile: demo.demonstrator.clone(),
        },
        seed: demo.seed,
        rate_hz: demo.rate,
        layout: LayoutV2 {
            task: demo.layout.task.clone(),
            trial: demo.layout.trial,
            seed: demo.layout.seed,
            placements: demo
                .layout
                .placements
                .iter()
                .map(|p| PlacementV2 {
                    name: p.name.clone(),
                    pose: PoseSpec::from(p.pose),
                    radius: p.radius,
                })
                .collect(),
            params: demo
                .layout
                .params
                .iter()
                .map(|(name, &value)| Param {
                    name: name.clone(),
                    value,
                })
                .collect(),
        },
        objects: demo
            .objects
            .iter()
            .map(|o| {
                let (compound, parts) = shape_parts(&o.shape);
                ObjectV2 {
                    name: o.name.clone(),
                    movable: o.movable,
                    compound,
                    parts,
                    surface: o.surface.iter().map(Xyz::from).collect(),
                }
            })
            .collect(),
        phases: demo
            .phases
            .iter()
            .map(|p| PhaseInfo {
                hand: p.hand,
                kind: p.kind,
                object: p.object.clone(),
                start: p.start,
                end: p.end,
            })
            .collect(),
        body_keypoints: BODY_KEYPOINTS.iter().map(|s| s.to_string()).collect(),
    };
    let frames = demo
        .frames
        .iter()
        .map(|f| {
            serde_json::to_value(FrameV2 {
                t: f.t,
                body: f.body.iter().map(Xyz::from).collect(),
                wrists: f.wrists.iter().map(|w| PoseSpec::from(*w)).collect(),
                hands: f
                    .hands
                    .iter()
                    .map(|h| HandV2 {
                        keypoints: h.iter().map(Xyz::from).collect(),
                    })
                    .collect(),
                hand_poses: Some(f.hand_poses.to_vec()),
                objects: demo
                    .objects
                    .iter()
                    .zip(&f.objects)
                    .map(|(o, p)| NamedPose {
                        name: o.name.clone(),
                        pose: PoseSpec::from(*p),
                    })
                    .collect(),
                contacts: f.contacts.iter().map(Fingers::from).collect(),
            })
            .expect("frames serialise")
        })
        .collect();
    (serde_json::to_value(info).expect("info serialises"), frames)
}
