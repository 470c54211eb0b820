//! Foxglove-ready MCAP with JSON messages, in one place for the demo files
//! ([`crate::demo_file`]) and the trial recordings (`harness::record`): the official JSON
//! schemas `foxglove.SceneUpdate` and `foxglove.FrameTransforms`,
//! primitives for object shapes, and [`JsonMcap`], an MCAP writer (lz4 chunks) that logs
//! JSON values at simulation time and renames its file into place only when complete.
//!
//! Foxglove recognises a schema by its exact name with encoding `jsonschema` and messages
//! with encoding `json`, and decodes each channel through the schema embedded in the file.
//! So the Foxglove channels embed the official schemas verbatim (`tasks/schemas/foxglove/`),
//! and the project's own channels are checked against what the viewer's parser decodes
//! ([`viewer_decodable`]); [`validate`] checks a message against its schema.

use nalgebra::{Isometry3, Translation3};
use scenes::objects::ObjectShape;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The official `foxglove.SceneUpdate` schema, verbatim from `@foxglove/schemas` 2.1.0 (MIT;
/// `tasks/schemas/foxglove/README.md`).
pub fn scene_update_schema() -> Value {
    serde_json::from_str(include_str!("../schemas/foxglove/SceneUpdate.json"))
        .expect("the vendored SceneUpdate schema is JSON")
}

/// The official `foxglove.FrameTransforms` schema (an array of `foxglove.FrameTransform`:
/// timestamp, parent and child frame ids, translation, rotation; translation applied before
/// rotation), verbatim from `@foxglove/schemas` 2.1.0.
pub fn frame_transforms_schema() -> Value {
    serde_json::from_str(include_str!("../schemas/foxglove/FrameTransforms.json"))
        .expect("the vendored FrameTransforms schema is JSON")
}

/// Checks `value` against `schema` for the JSON Schema keywords that the Foxglove schemas and
/// this project's use: `type`, `properties`, `required`, `items`, `minItems`, `maxItems`,
/// `oneOf`, `const`, `minimum`, `maximum` (annotations and `contentEncoding` are not checked).
/// Returns the path and reason of the first violation.
pub fn validate(schema: &Value, value: &Value) -> Result<(), String> {
    validate_at(schema, value, "$")
}

fn validate_at(schema: &Value, v: &Value, path: &str) -> Result<(), String> {
    if let Some(t) = schema.get("type").and_then(Value::as_str) {
        let ok = match t {
            "object" => v.is_object(),
            "array" => v.is_array(),
            "string" => v.is_string(),
            "number" => v.is_number(),
            "integer" => v.is_i64() || v.is_u64(),
            "boolean" => v.is_boolean(),
            "null" => v.is_null(),
            _ => return Err(format!("{path}: unknown schema type '{t}'")),
        };
        if !ok {
            return Err(format!("{path}: expected {t}, found {v}"));
        }
    }
    if let Some(c) = schema.get("const")
        && c != v
    {
        return Err(format!("{path}: expected {c}, found {v}"));
    }
    if let Some(n) = v.as_f64() {
        if let Some(lo) = schema.get("minimum").and_then(Value::as_f64)
            && n < lo
        {
            return Err(format!("{path}: {n} is below the minimum {lo}"));
        }
        if let Some(hi) = schema.get("maximum").and_then(Value::as_f64)
            && n > hi
        {
            return Err(format!("{path}: {n} is above the maximum {hi}"));
        }
    }
    if let Some(options) = schema.get("oneOf").and_then(Value::as_array) {
        let matching = options
            .iter()
            .filter(|o| validate_at(o, v, path).is_ok())
            .count();
        if matching != 1 {
            return Err(format!(
                "{path}: {v} matches {matching} of the oneOf options, expected exactly 1"
            ));
        }
    }
    if let Some(o) = v.as_object() {
        for r in schema
            .get("required")
            .and_then(Value::as_array)
            .into_iter()
            .flatten()
        {
            let name = r.as_str().unwrap_or_default();
            if !o.contains_key(name) {
                return Err(format!("{path}: required field '{name}' missing"));
            }
        }
        if let Some(props) = schema.get("properties").and_then(Value::as_object) {
            for (k, sub) in props {
                if let Some(x) = o.get(k) {
                    validate_at(sub, x, &format!("{path}.{k}"))?;
                }
            }
        }
    }
    if let Some(a) = v.as_array() {
        let len = a.len() as u64;
        if let Some(lo) = schema.get("minItems").and_then(Value::as_u64)
            && len < lo
        {
            return Err(format!("{path}: {len} items, expected at least {lo}"));
        }
        if let Some(hi) = schema.get("maxItems").and_then(Value::as_u64)
            && len > hi
        {
            return Err(format!("{path}: {len} items, expected at most {hi}"));
        }
        if let Some(items) = schema.get("items") {
            for (i, x) in a.iter().enumerate() {
                validate_at(items, x, &format!("{path}[{i}]"))?;
            }
        }
    }
    Ok(())
}

/// Checks that `schema` stays inside what Foxglove's JSON-schema parser (`parseJsonSchema` in
/// Foxglove Studio and its open-source fork Lichtblick) decodes: every field has a `type` (or
/// is an enumeration, a `oneOf` of `const`s), every object lists its `properties`, every array
/// has `items`, and no array holds arrays. Returns the path and reason of the first field that
/// would not decode.
pub fn viewer_decodable(schema: &Value) -> Result<(), String> {
    decodable_at(schema, "$")
}

fn decodable_at(schema: &Value, path: &str) -> Result<(), String> {
    if let Some(options) = schema.get("oneOf").and_then(Value::as_array) {
        return if options.iter().all(|o| o.get("const").is_some()) {
            Ok(())
        } else {
            Err(format!(
                "{path}: a oneOf that is not an enumeration of consts"
            ))
        };
    }
    match schema.get("type").and_then(Value::as_str) {
        None => Err(format!("{path}: no type")),
        Some("object") => {
            let Some(props) = schema.get("properties").and_then(Value::as_object) else {
                return Err(format!("{path}: an object without properties"));
            };
            for (k, sub) in props {
                decodable_at(sub, &format!("{path}.{k}"))?;
            }
            Ok(())
        }
        Some("array") => {
            let Some(items) = schema.get("items") else {
                return Err(format!("{path}: an array without items"));
            };
            if items.get("type").and_then(Value::as_str) == Some("array") {
                return Err(format!("{path}: an array of arrays"));
            }
            decodable_at(items, &format!("{path}[]"))
        }
        Some(_) => Ok(()),
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    fn scene_update(entities: Vec<Value>) -> Value {
        json!({"deletions": [], "entities": entities})
    }

    fn one_entity() -> Value {
        let mut prims = Primitives::new();
        let c = color(1.0, 0.0, 0.0, 1.0);
        primitive(
            &mut prims,
            "cubes",
            &Isometry3::identity(),
            [0.1, 0.2, 0.3],
            &c,
        );
        primitive(
            &mut prims,
            "cylinders",
            &Isometry3::identity(),
            [0.1, 0.1, 0.3],
            &c,
        );
        primitive(&mut prims, "spheres", &Isometry3::identity(), [0.1; 3], &c);
        prims
            .entry("lines")
            .or_default()
            .push(line_list(&[[0.0; 3], [1.0, 0.0, 0.0]], &c, 2.0));
        entity(1.25, "world", "thing", true, &prims)
    }

    #[test]
    fn the_official_schemas_are_named_and_decodable() {
        let s = scene_update_schema();
        assert_eq!(s["title"], "foxglove.SceneUpdate");
        viewer_decodable(&s).unwrap();
        let f = frame_transforms_schema();
        assert_eq!(f["title"], "foxglove.FrameTransforms");
        viewer_decodable(&f).unwrap();
    }

    #[test]
    fn what_this_module_writes_validates_against_the_official_schemas() {
        validate(&scene_update_schema(), &scene_update(vec![one_entity()])).unwrap();
        let t = transform(0.5, "world", "link", &Isometry3::translation(0.1, 0.2, 0.3));
        validate(&frame_transforms_schema(), &json!({"transforms": [t]})).unwrap();
    }

    #[test]
    fn validation_names_the_first_violation() {
        let s = scene_update_schema();
        let mut e = one_entity();
        e.as_object_mut().unwrap().remove("frame_locked");
        let err = validate(&s, &scene_update(vec![e])).unwrap_err();
        assert!(
            err.contains("$.entities[0]") && err.contains("'frame_locked'"),
            "{err}"
        );
        let mut e = one_entity();
        e["lines"][0]["type"] = json!(7);
        let err = validate(&s, &scene_update(vec![e])).unwrap_err();
        assert!(err.contains("$.entities[0].lines[0].type"), "{err}");
        let mut e = one_entity();
        e["timestamp"]["nsec"] = json!(1_500_000_000u64);
        let err = validate(&s, &scene_update(vec![e])).unwrap_err();
        assert!(err.contains("maximum"), "{err}");
        let mut e = one_entity();
        e["id"] = json!(3);
        let err = validate(&s, &scene_update(vec![e])).unwrap_err();
        assert!(err.contains("$.entities[0].id: expected string"), "{err}");
    }

    #[test]
    fn what_the_viewer_cannot_decode_is_refused() {
        let ok = json!({"type": "object", "properties": {
            "p": {"type": "array", "items": {"type": "object", "properties": {
                "x": {"type": "number"}}}}}});
        viewer_decodable(&ok).unwrap();
        for (bad, why) in [
            (
                json!({"type": "object", "properties": {"a": {"type": "array"}}}),
                "without items",
            ),
            (
                json!({"type": "object", "properties": {"a": {"type": "array",
                    "items": {"type": "array", "items": {"type": "number"}}}}}),
                "array of arrays",
            ),
            (
                json!({"type": "object", "properties": {"o": {"type": "object"}}}),
                "without properties",
            ),
            (
                json!({"type": "object", "properties": {"n": {}}}),
                "no type",
            ),
        ] {
            let err = viewer_decodable(&bad).unwrap_err();
            assert!(err.contains(why), "{err}");
        }
    }
}
