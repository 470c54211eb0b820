//! The demonstration file format: an MCAP file with JSON-encoded channels, each with a
//! self-contained JSON schema, so a real video pipeline can feed its own demonstrations and
//! Foxglove opens the same file as a 3-D scene and decodes every channel. [`write`] writes a
//! [`HumanDemo`] atomically; [`read`] checks everything and names the channel, frame and field
//! of the first problem.
//!
//! Format [`FORMAT`] (`objretarget-demo/2`). Units: m, rad, s; world frame z up, origin on the
//! table top under the torso; a point is `{x, y, z}`; a pose is `{translation: [x, y, z],
//! rotation_xyzw: [x, y, z, w]}`; hand arrays are `[left, right]`; keypoints in MANO order.
//! - `/demo/info` (schema `objr.DemoInfo`, one message at t = 0): `format`, `units`
//!   (`{"length":"m","angle":"rad","time":"s"}`), `task`, `demonstrator` (id and the full
//!   profile), `seed`, `rate_hz`, `layout` (task, trial, seed, `placements` `[{name, pose,
//!   radius}]`, `params` `[{name, value}]`), `objects` (`[{name, movable, compound, parts,
//!   surface}]`: the shape as primitive parts `[{pose, primitive: {kind, ...}}]` in the object
//!   frame, one part at the identity unless `compound`; surface points in the object frame),
//!   `phases` (`[{hand, kind, object?, start, end}]`, [s]), `body_keypoints` (names).
//! - `/demo/frame` (schema `objr.DemoFrame`, one message per frame, log time = t): `t`, `body`
//!   (one point per body keypoint), `wrists` (two poses: the hand frames, z to the middle MCP,
//!   x the palm normal), `hands` (two `{keypoints: [21 points]}`), `hand_poses` (finger joint
//!   angles, optional for files from a video pipeline: missing means unknown), `objects`
//!   (`[{name, pose}]`, every object of `info` once), `contacts` (two `{thumb, index, middle,
//!   ring, little}` booleans).
//! - `/demo/scene` (schema `foxglove.SceneUpdate`): spheres for the keypoints, lines for the
//!   bones, primitives for the objects — for viewing only; [`read`] ignores it.
//!
//! Every schema stays inside what the viewer's parser decodes
//! ([`crate::foxglove::viewer_decodable`]: no arrays of arrays, no maps). [`read`] also reads
//! format 1 (`objretarget-demo/1`: points as `[x, y, z]`, `hands` as 2 × 21 points, `objects`
//! and `layout.params` as name-keyed maps, `contacts` as 2 × 5 booleans, shapes as
//! [`ObjectShape`] values), which the viewer could not decode.

use crate::demo::{DemoFrame, DemoObject, DemoPhase, HumanDemo, PhaseKind};
use crate::demonstrator::Demonstrator;
use crate::foxglove as fox;
use crate::task::Layout;
use nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitQuaternion};
use scenes::description::Side;
use scenes::human::{BODY_KEYPOINTS, HAND_KEYPOINTS, HandModel, HandPose};
use scenes::objects::{ObjectShape, PoseSpec};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::Path;

mod format2;
mod schema;

use format2::{FrameV2, InfoV2, messages};
pub use schema::schemas;
use schema::{frame_schema, info_schema};

/// The format version this build writes (and reads).
pub const FORMAT: &str = "objretarget-demo/2";
/// The earlier format version this build still reads.
pub const FORMAT_1: &str = "objretarget-demo/1";
pub const INFO_TOPIC: &str = "/demo/info";
pub const FRAME_TOPIC: &str = "/demo/frame";
pub const SCENE_TOPIC: &str = "/demo/scene";
/// Frame-time tolerance against `1 / rate_hz` [s].
const TIME_TOLERANCE: f64 = 1e-3;

/// A problem with a demo file: where it is and what was expected.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {place}: {message}")]
pub struct DemoFileError {
    pub path: String,
    /// "channel /demo/frame, frame 12, field hands[1][3]" and the like.
    pub place: String,
    pub message: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Units {
    length: String,
    angle: String,
    time: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct ObjectInfo {
    name: String,
    movable: bool,
    shape: ObjectShape,
    surface: Vec<[f64; 3]>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PhaseInfo {
    hand: Side,
    kind: PhaseKind,
    /// Format 1 wrote `null` for no object; format 2 leaves the field out. Both read.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    object: Option<String>,
    start: f64,
    end: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct DemonstratorInfo {
    id: String,
    profile: Demonstrator,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Info {
    format: String,
    units: Units,
    task: String,
    demonstrator: DemonstratorInfo,
    seed: u64,
    rate_hz: f64,
    layout: Layout,
    objects: Vec<ObjectInfo>,
    phases: Vec<PhaseInfo>,
    body_keypoints: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Frame {
    t: f64,
    body: Vec<[f64; 3]>,
    wrists: Vec<PoseSpec>,
    hands: Vec<Vec<[f64; 3]>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    hand_poses: Option<Vec<HandPose>>,
    objects: BTreeMap<String, PoseSpec>,
    contacts: Vec<[bool; 5]>,
}

fn scene_update(demo: &HumanDemo, f: &DemoFrame) -> Value {
    let ns = (f.t * 1e9).round() as u64;
    let stamp = json!({"sec": ns / 1_000_000_000, "nsec": ns % 1_000_000_000});
    let v = |p: &Point3<f64>| json!({"x": p.x, "y": p.y, "z": p.z});
    let mut entities = vec![];
    let mut spheres = vec![];
    let mut points = vec![];
    let identity = fox::pose(&Isometry3::identity());
    for (h, kp) in f.hands.iter().enumerate() {
        let color = if h == 0 {
            json!({"r": 0.2, "g": 0.5, "b": 1.0, "a": 1.0})
        } else {
            json!({"r": 1.0, "g": 0.3, "b": 0.3, "a": 1.0})
        };
        for (k, p) in kp.iter().enumerate() {
            let touching = scenes::human::FINGERTIPS
                .iter()
                .position(|&t| t == k)
                .is_some_and(|d| f.contacts[h][d]);
            let s = if touching { 0.014 } else { 0.008 };
            spheres.push(json!({"pose": fox::pose(&Isometry3::from_parts(
                Translation3::from(p.coords), UnitQuaternion::identity())),
                "size": {"x": s, "y": s, "z": s}, "color": color.clone()}));
        }
        for (a, b) in HandModel::bones() {
            points.push(v(&kp[a]));
            points.push(v(&kp[b]));
        }
    }
    for p in &f.body {
        spheres.push(json!({"pose": fox::pose(&Isometry3::from_parts(
            Translation3::from(p.coords), UnitQuaternion::identity())),
            "size": {"x": 0.03, "y": 0.03, "z": 0.03}, "color": {"r": 0.3, "g": 0.9, "b": 0.4, "a": 1.0}}));
    }
    for s in [3usize, 6] {
        for (a, b) in [(0, 1), (1, 2)] {
            points.push(v(&f.body[s + a]));
            points.push(v(&f.body[s + b]));
        }
    }
    entities.push(
        json!({"timestamp": stamp, "frame_id": "world", "id": "human",
        "lifetime": {"sec": 0, "nsec": 0}, "frame_locked": false, "metadata": [],
        "arrows": [], "cubes": [], "cylinders": [], "triangles": [], "texts": [], "models": [],
        "spheres": spheres,
        "lines": [{"type": 2, "pose": identity, "thickness": 2.0, "scale_invariant": true,
                   "points": points, "color": {"r": 1.0, "g": 1.0, "b": 1.0, "a": 1.0},
                   "colors": [], "indices": []}]}),
    );
    for (o, obj) in demo.objects.iter().enumerate() {
        let mut prims = BTreeMap::new();
        fox::shape_primitives(
            &obj.shape,
            &f.objects[o],
            &fox::color(0.9, 0.6, 0.2, 0.8),
            &mut prims,
        );
        let get = |k: &str| prims.get(k).cloned().unwrap_or_default();
        entities.push(json!({"timestamp": stamp, "frame_id": "world",
            "id": format!("object/{}", obj.name), "lifetime": {"sec": 0, "nsec": 0},
            "frame_locked": false, "metadata": [], "arrows": [], "lines": [], "triangles": [],
            "texts": [], "models": [], "cubes": get("cubes"), "spheres": get("spheres"),
            "cylinders": get("cylinders")}));
    }
    json!({"deletions": [], "entities": entities})
}

fn mcap_err(path: &Path, e: impl std::fmt::Display) -> DemoFileError {
    DemoFileError {
        path: path.display().to_string(),
        place: "file".into(),
        message: e.to_string(),
    }
}

/// Writes raw JSON messages as a demo file (also used by tests to make malformed files).
/// Each frame is logged at its `t` (0 if absent or not a number); `scene` adds viewer
/// messages.
pub fn write_messages(
    path: &Path,
    info: Option<&Value>,
    frames: Option<&[Value]>,
    scene: &[Value],
) -> Result<(), DemoFileError> {
    let result = (|| -> Result<(), String> {
        let mut w = fox::JsonMcap::create(path)?;
        if let Some(info) = info {
            w.put(INFO_TOPIC, &info_schema(), 0.0, info)?;
        }
        if let Some(frames) = frames {
            for f in frames {
                w.put(
                    FRAME_TOPIC,
                    &frame_schema(),
                    f["t"].as_f64().unwrap_or(0.0),
                    f,
                )?;
            }
        }
        let schema = fox::scene_update_schema();
        for (i, sc) in scene.iter().enumerate() {
            let t = frames
                .and_then(|f| f.get(i))
                .and_then(|f| f["t"].as_f64())
                .unwrap_or(0.0);
            w.put(SCENE_TOPIC, &schema, t, sc)?;
        }
        let mut meta = BTreeMap::new();
        meta.insert("format".to_string(), FORMAT.to_string());
        w.metadata("objretarget_demo", meta)?;
        w.finish()
    })();
    result.map_err(|e| mcap_err(path, e))
}

/// Writes a demonstration (atomically: a partial file is renamed into place when complete).
pub fn write(path: &Path, demo: &HumanDemo) -> Result<(), DemoFileError> {
    let (info, frames) = messages(demo);
    let scene: Vec<Value> = demo.frames.iter().map(|f| scene_update(demo, f)).collect();
    write_messages(path, Some(&info), Some(&frames), &scene)
}

struct Checker<'a> {
    path: &'a Path,
}

impl Checker<'_> {
    fn err(&self, place: String, message: impl Into<String>) -> DemoFileError {
        DemoFileError {
            path: self.path.display().to_string(),
            place,
            message: message.into(),
        }
    }
    fn finite(&self, place: impl Fn() -> String, v: &[f64]) -> Result<(), DemoFileError> {
        if v.iter().all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(self.err(
                place(),
                format!("{v:?} is not finite (expected numbers in m)"),
            ))
        }
    }
    fn pose(
        &self,
        place: impl Fn() -> String,
        p: &PoseSpec,
    ) -> Result<Isometry3<f64>, DemoFileError> {
        self.finite(&place, &p.translation)?;
        self.finite(&place, &p.rotation_xyzw)?;
        let [x, y, z, w] = p.rotation_xyzw;
        let n = (x * x + y * y + z * z + w * w).sqrt();
        if (n - 1.0).abs() > 1e-3 {
            return Err(self.err(
                place(),
                format!("rotation_xyzw has norm {n:.4}, expected a unit quaternion (x, y, z, w)"),
            ));
        }
        let q = Quaternion::new(w, x, y, z);
        // Unit to f32 rounding (poses read from the physics are): kept bit for bit, so a
        // written file reads back identical;
        // otherwise normalised.
        let rotation = if (n - 1.0).abs() < 1e-6 {
            UnitQuaternion::new_unchecked(q)
        } else {
            UnitQuaternion::from_quaternion(q)
        };
        Ok(Isometry3::from_parts(
            Translation3::from(nalgebra::Vector3::from(p.translation)),
            rotation,
        ))
    }
}

fn points(v: &[[f64; 3]]) -> Vec<Point3<f64>> {
    v.iter().map(|p| Point3::from(*p)).collect()
}

/// Parses one JSON message; on failure, the path of the offending field and the message.
fn parse<T: serde::de::DeserializeOwned>(data: &[u8]) -> Result<T, (String, String)> {
    let mut de = serde_json::Deserializer::from_slice(data);
    serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let field = if path == "." {
            "(message)".to_string()
        } else {
            path
        };
        (field, e.into_inner().to_string())
    })
}

/// Reads and checks a demo file (format 2, or format 1).
pub fn read(path: &Path) -> Result<HumanDemo, DemoFileError> {
    let c = Checker { path };
    let bytes = std::fs::read(path).map_err(|e| mcap_err(path, e))?;
    let mut info_data: Option<Vec<u8>> = None;
    let mut frame_data: Vec<Vec<u8>> = vec![];
    let stream = mcap::MessageStream::new(&bytes)
        .map_err(|e| c.err("file".into(), format!("not a readable MCAP file ({e})")))?;
    for m in stream {
        let m = m.map_err(|e| c.err("file".into(), format!("not a readable MCAP file ({e})")))?;
        let topic = m.channel.topic.as_str();
        if topic != INFO_TOPIC && topic != FRAME_TOPIC {
            continue;
        }
        if m.channel.message_encoding != "json" {
            return Err(c.err(
                format!("channel {topic}"),
                format!(
                    "message encoding '{}', expected 'json'",
                    m.channel.message_encoding
                ),
            ));
        }
        if topic == INFO_TOPIC {
            info_data = Some(m.data.into_owned());
        } else {
            frame_data.push(m.data.into_owned());
        }
    }
    let info_data = info_data.ok_or_else(|| {
        c.err(
            format!("channel {INFO_TOPIC}"),
            "missing (expected one info message)",
        )
    })?;
    let at_info_err =
        |(field, e): (String, String)| c.err(format!("channel {INFO_TOPIC}, field {field}"), e);
    // The format decides how the rest reads.
    #[derive(Deserialize)]
    struct Format {
        format: String,
    }
    let format = parse::<Format>(&info_data).map_err(at_info_err)?.format;
    let info: Info = match format.as_str() {
        FORMAT => parse::<InfoV2>(&info_data)
            .and_then(InfoV2::into_v1)
            .map_err(at_info_err)?,
        FORMAT_1 => parse(&info_data).map_err(at_info_err)?,
        other => {
            return Err(c.err(
                format!("channel {INFO_TOPIC}, field format"),
                format!("'{other}', expected '{FORMAT}' (or the older '{FORMAT_1}')"),
            ));
        }
    };
    let mut frames: Vec<(usize, Frame)> = vec![];
    for (k, data) in frame_data.iter().enumerate() {
        let f = if format == FORMAT {
            parse::<FrameV2>(data).and_then(FrameV2::into_v1)
        } else {
            parse::<Frame>(data)
        }
        .map_err(|(field, e)| {
            c.err(
                format!("channel {FRAME_TOPIC}, frame {k}, field {field}"),
                e,
            )
        })?;
        frames.push((k, f));
    }
    let at_info = |field: &str| format!("channel {INFO_TOPIC}, field {field}");
    let u = &info.units;
    if (u.length.as_str(), u.angle.as_str(), u.time.as_str()) != ("m", "rad", "s") {
        return Err(c.err(
            at_info("units"),
            format!("{u:?}, expected length 'm', angle 'rad', time 's'"),
        ));
    }
    if !(info.rate_hz.is_finite() && (1.0..=1000.0).contains(&info.rate_hz)) {
        return Err(c.err(
            at_info("rate_hz"),
            format!("{}, expected 1–1000 Hz", info.rate_hz),
        ));
    }
    if info.body_keypoints != BODY_KEYPOINTS {
        return Err(c.err(
            at_info("body_keypoints"),
            format!("{:?}, expected {:?}", info.body_keypoints, BODY_KEYPOINTS),
        ));
    }
    let mut info = info;
    for (i, p) in info.layout.placements.iter_mut().enumerate() {
        let at = || at_info(&format!("layout.placements[{i}].pose"));
        p.pose = c.pose(at, &PoseSpec::from(p.pose))?;
        if !(p.radius.is_finite() && p.radius > 0.0) {
            return Err(c.err(
                at_info(&format!("layout.placements[{i}].radius")),
                format!("{}, expected a footprint radius > 0 m", p.radius),
            ));
        }
    }
    let mut demonstrator = info.demonstrator.profile.clone();
    demonstrator.id = info.demonstrator.id.clone();
    demonstrator
        .validate()
        .map_err(|e| c.err(at_info("demonstrator"), e.to_string()))?;
    let mut objects = vec![];
    for (i, o) in info.objects.iter().enumerate() {
        for p in &o.surface {
            c.finite(|| at_info(&format!("objects[{i}].surface")), p)?;
        }
        if scenes::world::ShapeQuery::new(&o.shape).is_none() {
            return Err(c.err(at_info(&format!("objects[{i}].shape")), "degenerate shape"));
        }
        objects.push(DemoObject {
            name: o.name.clone(),
            shape: o.shape.clone(),
            movable: o.movable,
            surface: points(&o.surface),
        });
    }
    if frames.is_empty() {
        return Err(c.err(
            format!("channel {FRAME_TOPIC}"),
            "missing or empty (expected one message per frame)",
        ));
    }
    let dt = 1.0 / info.rate_hz;
    let mut out = vec![];
    for (k, f) in &frames {
        let at = |field: &str| format!("channel {FRAME_TOPIC}, frame {k}, field {field}");
        c.finite(|| at("t"), &[f.t])?;
        if let Some(prev) = out.last().map(|p: &DemoFrame| p.t) {
            if f.t <= prev {
                return Err(c.err(at("t"), format!("{} after {prev}: time must increase", f.t)));
            }
            if (f.t - prev - dt).abs() > TIME_TOLERANCE {
                return Err(c.err(
                    at("t"),
                    format!(
                        "{} s after the previous frame, expected 1/rate_hz = {dt:.4} s",
                        f.t - prev
                    ),
                ));
            }
        }
        if f.body.len() != BODY_KEYPOINTS.len() {
            return Err(c.err(
                at("body"),
                format!(
                    "{} keypoints, expected {}",
                    f.body.len(),
                    BODY_KEYPOINTS.len()
                ),
            ));
        }
        for (i, p) in f.body.iter().enumerate() {
            c.finite(|| at(&format!("body[{i}]")), p)?;
        }
        if f.wrists.len() != 2 || f.hands.len() != 2 || f.contacts.len() != 2 {
            return Err(c.err(
                at("wrists/hands/contacts"),
                "expected two of each ([left, right])",
            ));
        }
        let mut hands: [Vec<Point3<f64>>; 2] = [vec![], vec![]];
        for (h, kp) in f.hands.iter().enumerate() {
            if kp.len() != HAND_KEYPOINTS {
                return Err(c.err(
                    at(&format!("hands[{h}]")),
                    format!("{} keypoints, expected {HAND_KEYPOINTS}", kp.len()),
                ));
            }
            for (i, p) in kp.iter().enumerate() {
                c.finite(|| at(&format!("hands[{h}][{i}]")), p)?;
            }
            hands[h] = points(kp);
        }
        let wrists = [
            c.pose(|| at("wrists[0]"), &f.wrists[0])?,
            c.pose(|| at("wrists[1]"), &f.wrists[1])?,
        ];
        let hand_poses = match &f.hand_poses {
            Some(hp) if hp.len() == 2 => [hp[0], hp[1]],
            Some(_) => return Err(c.err(at("hand_poses"), "expected two ([left, right])")),
            None => [HandPose::open(); 2],
        };
        for name in f.objects.keys() {
            if !objects.iter().any(|o| &o.name == name) {
                return Err(c.err(
                    at(&format!("objects.{name}")),
                    "unknown object id (not in /demo/info objects)",
                ));
            }
        }
        let mut poses = vec![];
        for o in &objects {
            let p = f.objects.get(&o.name).ok_or_else(|| {
                c.err(
                    at(&format!("objects.{}", o.name)),
                    "missing (every object of /demo/info needs a pose)",
                )
            })?;
            poses.push(c.pose(|| at(&format!("objects.{}", o.name)), p)?);
        }
        out.push(DemoFrame {
            t: f.t,
            body: points(&f.body),
            wrists,
            hands,
            hand_poses,
            objects: poses,
            contacts: [f.contacts[0], f.contacts[1]],
        });
    }
    Ok(HumanDemo {
        task: info.task,
        demonstrator,
        seed: info.seed,
        layout: info.layout,
        rate: info.rate_hz,
        objects,
        frames: out,
        phases: info
            .phases
            .into_iter()
            .map(|p| DemoPhase {
                hand: p.hand,
                kind: p.kind,
                object: p.object,
                start: p.start,
                end: p.end,
            })
            .collect(),
    })
}

/// The raw JSON messages a demo would be written as (for tests that doctor a file).
pub fn json_messages(demo: &HumanDemo) -> (Value, Vec<Value>) {
    messages(demo)
}
