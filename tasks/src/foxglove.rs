//! Foxglove-ready MCAP with JSON messages, in one place for the demo files
//! ([`crate::demo_file`]) and the trial recordings (`harness::record`): self-contained JSON
//! schemas named as Foxglove expects (`foxglove.SceneUpdate`, `foxglove.FrameTransforms`),
//! primitives for object shapes, and [`JsonMcap`], an MCAP writer (lz4 chunks) that logs
//! JSON values at simulation time and renames its file into place only when complete.
//!
//! Foxglove recognises a schema by its exact name with encoding `jsonschema` and messages
//! with encoding `json`; schemas must not use external `$ref`s, so they are inlined here
//! (the subset of fields this project writes).

use nalgebra::{Isometry3, Translation3};
use scenes::objects::ObjectShape;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn vec3_schema() -> Value {
    json!({"type": "object", "properties": {
        "x": {"type": "number"}, "y": {"type": "number"}, "z": {"type": "number"}}})
}

fn quat_schema() -> Value {
    json!({"type": "object", "properties": {"x": {"type": "number"}, "y": {"type": "number"},
        "z": {"type": "number"}, "w": {"type": "number"}}})
}

fn time_schema() -> Value {
    json!({"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}})
}

/// The subset of `foxglove.SceneUpdate` this project writes.
pub fn scene_update_schema() -> Value {
    let vec3 = vec3_schema();
    let pose =
        json!({"type": "object", "properties": {"position": vec3, "orientation": quat_schema()}});
    let color = json!({"type": "object", "properties": {"r": {"type": "number"},
        "g": {"type": "number"}, "b": {"type": "number"}, "a": {"type": "number"}}});
    let prim =
        json!({"type": "object", "properties": {"pose": pose, "size": vec3, "color": color}});
    let time = time_schema();
    json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "foxglove.SceneUpdate",
        "type": "object",
        "properties": {
            "deletions": {"type": "array"},
            "entities": {"type": "array", "items": {"type": "object", "properties": {
                "timestamp": time, "frame_id": {"type": "string"}, "id": {"type": "string"},
                "lifetime": time, "frame_locked": {"type": "boolean"},
                "metadata": {"type": "array"}, "arrows": {"type": "array"},
                "cubes": {"type": "array", "items": prim},
                "spheres": {"type": "array", "items": prim},
                "cylinders": {"type": "array", "items": prim},
                "lines": {"type": "array", "items": {"type": "object", "properties": {
                    "type": {"type": "integer"}, "pose": pose, "thickness": {"type": "number"},
                    "scale_invariant": {"type": "boolean"}, "points": {"type": "array", "items": vec3},
                    "color": color, "colors": {"type": "array"}, "indices": {"type": "array"}}}},
                "triangles": {"type": "array"}, "texts": {"type": "array"},
                "models": {"type": "array"}}}}
        }
    })
}

/// `foxglove.FrameTransforms`: an array of `foxglove.FrameTransform` (timestamp, parent and
/// child frame ids, translation, rotation; translation applied before rotation).
pub fn frame_transforms_schema() -> Value {
    json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "foxglove.FrameTransforms",
        "type": "object",
        "properties": {"transforms": {"type": "array", "items": {"type": "object", "properties": {
            "timestamp": time_schema(), "parent_frame_id": {"type": "string"},
            "child_frame_id": {"type": "string"}, "translation": vec3_schema(),
            "rotation": quat_schema()}}}}
    })
}

/// A Foxglove time `{sec, nsec}` from seconds.
pub fn stamp(t: f64) -> Value {
    let ns = (t.max(0.0) * 1e9).round() as u64;
    json!({"sec": ns / 1_000_000_000, "nsec": ns % 1_000_000_000})
}

/// A Foxglove pose `{position, orientation}`.
pub fn pose(p: &Isometry3<f64>) -> Value {
    let t = p.translation.vector;
    let q = p.rotation.quaternion();
    json!({"position": {"x": t.x, "y": t.y, "z": t.z},
           "orientation": {"x": q.i, "y": q.j, "z": q.k, "w": q.w}})
}

/// A `foxglove.FrameTransform` from `parent` to `child` at time `t`.
pub fn transform(t: f64, parent: &str, child: &str, p: &Isometry3<f64>) -> Value {
    let v = p.translation.vector;
    let q = p.rotation.quaternion();
    json!({"timestamp": stamp(t), "parent_frame_id": parent, "child_frame_id": child,
        "translation": {"x": v.x, "y": v.y, "z": v.z},
        "rotation": {"x": q.i, "y": q.j, "z": q.k, "w": q.w}})
}

/// An RGBA colour.
pub fn color(r: f64, g: f64, b: f64, a: f64) -> Value {
    json!({"r": r, "g": g, "b": b, "a": a})
}

/// Primitive lists of a scene entity, by field (`cubes`, `spheres`, `cylinders`, `lines`).
pub type Primitives = BTreeMap<&'static str, Vec<Value>>;

/// Adds one primitive (`cubes`, `spheres` or `cylinders`) of full size `size` at `at`.
pub fn primitive(
    out: &mut Primitives,
    kind: &'static str,
    at: &Isometry3<f64>,
    size: [f64; 3],
    c: &Value,
) {
    let mut prim = json!({"pose": pose(at),
        "size": {"x": size[0], "y": size[1], "z": size[2]}, "color": c.clone()});
    if kind == "cylinders" {
        // Foxglove cylinders taper by these factors (0 would draw a cone or nothing).
        prim["bottom_scale"] = json!(1.0);
        prim["top_scale"] = json!(1.0);
    }
    out.entry(kind).or_default().push(prim);
}

/// The primitives drawing an object shape placed at `at`. A convex hull is drawn as the
/// ellipsoid filling its bounding box (the fruit are ellipsoid hulls); a capsule as its
/// cylinder.
pub fn shape_primitives(shape: &ObjectShape, at: &Isometry3<f64>, c: &Value, out: &mut Primitives) {
    match shape {
        ObjectShape::Cuboid { half_extents: h } => {
            primitive(out, "cubes", at, h.map(|v| 2.0 * v), c)
        }
        ObjectShape::Sphere { radius: r } => primitive(out, "spheres", at, [2.0 * r; 3], c),
        ObjectShape::Cylinder {
            radius: r,
            half_height: h,
        }
        | ObjectShape::Capsule {
            radius: r,
            half_height: h,
        } => primitive(out, "cylinders", at, [2.0 * r, 2.0 * r, 2.0 * h], c),
        ObjectShape::ConvexHull { points } => {
            let mut lo = [f64::INFINITY; 3];
            let mut hi = [f64::NEG_INFINITY; 3];
            for p in points {
                for k in 0..3 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
            let centre = Translation3::new(
                0.5 * (lo[0] + hi[0]),
                0.5 * (lo[1] + hi[1]),
                0.5 * (lo[2] + hi[2]),
            );
            primitive(
                out,
                "spheres",
                &(at * centre),
                [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]],
                c,
            );
        }
        ObjectShape::Compound { parts } => {
            for (p, s) in parts {
                shape_primitives(s, &(at * p.to_isometry()), c, out);
            }
        }
    }
}

/// A line list (pairs of points) in the entity's frame.
pub fn line_list(points: &[[f64; 3]], c: &Value, thickness: f64) -> Value {
    let pts: Vec<Value> = points
        .iter()
        .map(|p| json!({"x": p[0], "y": p[1], "z": p[2]}))
        .collect();
    json!({"type": 2, "pose": pose(&Isometry3::identity()), "thickness": thickness,
        "scale_invariant": true, "points": pts, "color": c, "colors": [], "indices": []})
}

/// A `foxglove.SceneEntity`: `frame_locked` entities follow their frame as transforms arrive.
pub fn entity(t: f64, frame_id: &str, id: &str, frame_locked: bool, prims: &Primitives) -> Value {
    let get = |k: &str| prims.get(k).cloned().unwrap_or_default();
    json!({"timestamp": stamp(t), "frame_id": frame_id, "id": id,
        "lifetime": {"sec": 0, "nsec": 0}, "frame_locked": frame_locked, "metadata": [],
        "arrows": [], "triangles": [], "texts": [], "models": [],
        "cubes": get("cubes"), "spheres": get("spheres"), "cylinders": get("cylinders"),
        "lines": get("lines")})
}

/// An MCAP file of JSON channels, written to `<path>.partial` and renamed into place by
/// [`JsonMcap::finish`] (dropped unfinished, the partial file is removed).
pub struct JsonMcap {
    path: PathBuf,
    tmp: PathBuf,
    writer: Option<mcap::Writer<std::io::BufWriter<std::fs::File>>>,
    channels: BTreeMap<String, (u16, u32)>,
}

impl JsonMcap {
    /// Starts the file.
    pub fn create(path: &Path) -> Result<Self, String> {
        let tmp = path.with_extension("mcap.partial");
        let file = std::fs::File::create(&tmp).map_err(|e| e.to_string())?;
        let writer = mcap::WriteOptions::new()
            .compression(Some(mcap::Compression::Lz4))
            .create(std::io::BufWriter::new(file))
            .map_err(|e| e.to_string())?;
        Ok(Self {
            path: path.to_path_buf(),
            tmp,
            writer: Some(writer),
            channels: BTreeMap::new(),
        })
    }

    /// Logs `value` on `topic` at simulation time `t` [s]; the channel and its schema (named
    /// by the schema's `title`) are registered on first use.
    pub fn put(
        &mut self,
        topic: &str,
        schema: &Value,
        t: f64,
        value: &Value,
    ) -> Result<(), String> {
        let w = self.writer.as_mut().expect("not finished");
        let (ch, seq) = match self.channels.get_mut(topic) {
            Some(c) => c,
            None => {
                let name = schema["title"].as_str().unwrap_or(topic).to_string();
                let sid = w
                    .add_schema(&name, "jsonschema", schema.to_string().as_bytes())
                    .map_err(|e| e.to_string())?;
                let ch = w
                    .add_channel(sid, topic, "json", &BTreeMap::new())
                    .map_err(|e| e.to_string())?;
                self.channels.entry(topic.to_string()).or_insert((ch, 0))
            }
        };
        let ns = (t.max(0.0) * 1e9).round() as u64;
        w.write_to_known_channel(
            &mcap::records::MessageHeader {
                channel_id: *ch,
                sequence: *seq,
                log_time: ns,
                publish_time: ns,
            },
            value.to_string().as_bytes(),
        )
        .map_err(|e| e.to_string())?;
        *seq += 1;
        Ok(())
    }

    /// Adds a metadata record.
    pub fn metadata(
        &mut self,
        name: &str,
        entries: BTreeMap<String, String>,
    ) -> Result<(), String> {
        self.writer
            .as_mut()
            .expect("not finished")
            .write_metadata(&mcap::records::Metadata {
                name: name.into(),
                metadata: entries,
            })
            .map_err(|e| e.to_string())
    }

    /// Writes the summary and footer and renames the file into place.
    pub fn finish(mut self) -> Result<(), String> {
        let mut w = self.writer.take().expect("not finished");
        w.finish().map_err(|e| e.to_string())?;
        drop(w);
        std::fs::rename(&self.tmp, &self.path).map_err(|e| e.to_string())
    }
}

impl Drop for JsonMcap {
    fn drop(&mut self) {
        if let Some(w) = self.writer.take() {
            drop(w);
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}
