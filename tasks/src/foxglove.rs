//! Foxglove-ready MCAP with JSON messages, in one place for the demo files
//! ([`crate::demo_file`]) and the trial recordings (`harness::record`): the official JSON
//! schemas (`foxglove.SceneUpdate`, `FrameTransforms`, `RawImage`, `CameraCalibration`,
//! `PointCloud`), builders for their messages, and [`JsonMcap`], an MCAP writer (lz4 chunks)
//! that logs JSON values at simulation time and renames its file into place only when
//! complete.
//!
//! Foxglove recognises a schema by its exact name with encoding `jsonschema` and messages
//! with encoding `json`, and decodes each channel through the schema embedded in the file.
//! So the Foxglove channels embed the official schemas verbatim (`tasks/schemas/foxglove/`),
//! and the project's own channels are checked against what the viewer's parser decodes
//! ([`viewer_decodable`]). The tests validate every message against its schema with the
//! `jsonschema` crate.

use nalgebra::{Isometry3, Translation3};
use scenes::camera::Intrinsics;
use scenes::objects::ObjectShape;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The official `foxglove.SceneUpdate` schema, verbatim from `@foxglove/schemas` 2.1.0 (MIT;
/// `tasks/schemas/foxglove/README.md`).
pub fn scene_update_schema() -> Value {
    vendored(include_str!("../schemas/foxglove/SceneUpdate.json"))
}

/// The official `foxglove.FrameTransforms` schema (an array of `foxglove.FrameTransform`:
/// timestamp, parent and child frame ids, translation, rotation; translation applied before
/// rotation), verbatim from `@foxglove/schemas` 2.1.0.
pub fn frame_transforms_schema() -> Value {
    vendored(include_str!("../schemas/foxglove/FrameTransforms.json"))
}

/// The official `foxglove.RawImage` schema, verbatim from `@foxglove/schemas` 2.1.0.
pub fn raw_image_schema() -> Value {
    vendored(include_str!("../schemas/foxglove/RawImage.json"))
}

/// The official `foxglove.CameraCalibration` schema, verbatim from `@foxglove/schemas` 2.1.0.
pub fn camera_calibration_schema() -> Value {
    vendored(include_str!("../schemas/foxglove/CameraCalibration.json"))
}

/// The official `foxglove.PointCloud` schema, verbatim from `@foxglove/schemas` 2.1.0.
pub fn point_cloud_schema() -> Value {
    vendored(include_str!("../schemas/foxglove/PointCloud.json"))
}

/// All the vendored official schemas.
pub fn official_schemas() -> Vec<Value> {
    vec![
        scene_update_schema(),
        frame_transforms_schema(),
        raw_image_schema(),
        camera_calibration_schema(),
        point_cloud_schema(),
    ]
}

fn vendored(text: &str) -> Value {
    serde_json::from_str(text).expect("a vendored Foxglove schema is JSON")
}

/// Checks that `schema` stays inside what Foxglove's JSON-schema parser (`parseJsonSchema` in
/// Foxglove Studio and its open-source fork Lichtblick) decodes: the root and every nested
/// object has `"type": "object"` and lists its `properties`; every field has a `type` among
/// boolean, string, number, integer, object and array, or is an enumeration (a `oneOf` of
/// numeric `const`s); a string's `contentEncoding` is absent or base64; every array has
/// `items` of a type among boolean, string (without encoding), number, integer and object, so
/// no array holds arrays. Returns the path and reason of the first field that would not decode.
pub fn viewer_decodable(schema: &Value) -> Result<(), String> {
    object_decodable(schema, "$")
}

fn object_decodable(schema: &Value, path: &str) -> Result<(), String> {
    if schema.get("type").and_then(Value::as_str) != Some("object") {
        return Err(format!("{path}: expected \"type\": \"object\""));
    }
    let Some(props) = schema.get("properties").and_then(Value::as_object) else {
        return Err(format!("{path}: an object without properties"));
    };
    for (k, sub) in props {
        field_decodable(sub, &format!("{path}.{k}"))?;
    }
    Ok(())
}

fn field_decodable(schema: &Value, path: &str) -> Result<(), String> {
    if let Some(options) = schema.get("oneOf").and_then(Value::as_array) {
        return if options
            .iter()
            .all(|o| o.get("const").is_some_and(Value::is_number))
        {
            Ok(())
        } else {
            Err(format!(
                "{path}: a oneOf that is not an enumeration of numeric consts"
            ))
        };
    }
    match schema.get("type").and_then(Value::as_str) {
        None => Err(format!("{path}: no type")),
        Some("boolean" | "number" | "integer") => Ok(()),
        Some("string") => match schema.get("contentEncoding").and_then(Value::as_str) {
            None | Some("base64") => Ok(()),
            Some(e) => Err(format!(
                "{path}: contentEncoding '{e}' (only base64 decodes)"
            )),
        },
        Some("object") => object_decodable(schema, path),
        Some("array") => {
            let Some(items) = schema.get("items") else {
                return Err(format!("{path}: an array without items"));
            };
            let at = format!("{path}[]");
            match items.get("type").and_then(Value::as_str) {
                Some("array") => Err(format!("{path}: an array of arrays")),
                Some("boolean" | "number" | "integer") => Ok(()),
                Some("string") if items.get("contentEncoding").is_none() => Ok(()),
                Some("string") => Err(format!("{at}: an encoded string in an array")),
                Some("object") => object_decodable(items, &at),
                Some(t) => Err(format!("{at}: item type '{t}'")),
                None => Err(format!("{at}: no type")),
            }
        }
        Some(t) => Err(format!("{path}: type '{t}'")),
    }
}

/// Standard base64 (RFC 4648, with padding), as the Foxglove schemas' `contentEncoding`.
pub fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(ALPHABET[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// A `foxglove.RawImage` of a depth image as `16UC1` in millimetres (0 = no return), the
/// encoding of ROS depth images, in the camera's optical frame `frame_id`.
pub fn depth_image(t: f64, frame_id: &str, width: usize, height: usize, depth_m: &[f32]) -> Value {
    let mut data = Vec::with_capacity(depth_m.len() * 2);
    for &z in depth_m {
        let mm = (f64::from(z) * 1000.0)
            .round()
            .clamp(0.0, f64::from(u16::MAX)) as u16;
        data.extend(mm.to_le_bytes());
    }
    json!({"timestamp": stamp(t), "frame_id": frame_id, "width": width, "height": height,
        "encoding": "16UC1", "step": 2 * width, "data": base64(&data)})
}

/// The `foxglove.CameraCalibration` of a pinhole camera without distortion. Foxglove and ROS
/// put pixel centres at integer coordinates, [`Intrinsics`] at half-integers, so the
/// principal point moves by half a pixel.
pub fn camera_calibration(t: f64, frame_id: &str, k: &Intrinsics) -> Value {
    let (cx, cy) = (k.cx - 0.5, k.cy - 0.5);
    json!({"timestamp": stamp(t), "frame_id": frame_id, "width": k.width, "height": k.height,
        "distortion_model": "plumb_bob", "D": [0.0, 0.0, 0.0, 0.0, 0.0],
        "K": [k.fx, 0.0, cx, 0.0, k.fy, cy, 0.0, 0.0, 1.0],
        "R": [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        "P": [k.fx, 0.0, cx, 0.0, 0.0, k.fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0]})
}

/// A `foxglove.PointCloud` in `frame_id`: fields `x`, `y`, `z` and `label` (float32 each;
/// colour the cloud by `label` in the viewer), one point per `(point, label)`.
pub fn point_cloud(t: f64, frame_id: &str, points: &[([f64; 3], f32)]) -> Value {
    const FLOAT32: u32 = 7;
    let mut data = Vec::with_capacity(points.len() * 16);
    for (p, label) in points {
        for c in p {
            data.extend((*c as f32).to_le_bytes());
        }
        data.extend(label.to_le_bytes());
    }
    let fields: Vec<Value> = ["x", "y", "z", "label"]
        .iter()
        .enumerate()
        .map(|(i, n)| json!({"name": n, "offset": 4 * i, "type": FLOAT32}))
        .collect();
    json!({"timestamp": stamp(t), "frame_id": frame_id, "pose": pose(&Isometry3::identity()),
        "point_stride": 16, "fields": fields, "data": base64(&data)})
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

    /// The first violation of `value` against `schema`, by the `jsonschema` crate.
    fn check(schema: &Value, value: &Value) -> Result<(), String> {
        let v = jsonschema::validator_for(schema).map_err(|e| e.to_string())?;
        v.validate(value)
            .map_err(|e| format!("{}: {e}", e.instance_path()))
    }

    #[test]
    fn the_official_schemas_are_named_and_decodable() {
        let titles: Vec<String> = official_schemas()
            .iter()
            .map(|s| {
                viewer_decodable(s).unwrap();
                s["title"].as_str().unwrap().to_string()
            })
            .collect();
        assert_eq!(
            titles,
            [
                "foxglove.SceneUpdate",
                "foxglove.FrameTransforms",
                "foxglove.RawImage",
                "foxglove.CameraCalibration",
                "foxglove.PointCloud"
            ]
        );
    }

    #[test]
    fn what_this_module_writes_validates_against_the_official_schemas() {
        check(&scene_update_schema(), &scene_update(vec![one_entity()])).unwrap();
        let t = transform(0.5, "world", "link", &Isometry3::translation(0.1, 0.2, 0.3));
        check(&frame_transforms_schema(), &json!({"transforms": [t]})).unwrap();
        let k = Intrinsics::d435i_848x480().downsampled(4);
        let depth = vec![0.5f32; k.width * k.height];
        check(
            &raw_image_schema(),
            &depth_image(0.0, "camera", k.width, k.height, &depth),
        )
        .unwrap();
        check(
            &camera_calibration_schema(),
            &camera_calibration(0.0, "camera", &k),
        )
        .unwrap();
        check(
            &point_cloud_schema(),
            &point_cloud(0.0, "world", &[([0.1, 0.2, 0.3], 1.0)]),
        )
        .unwrap();
        // The validator is not vacuous: a message missing a required field fails.
        let mut e = one_entity();
        e.as_object_mut().unwrap().remove("frame_locked");
        let err = check(&scene_update_schema(), &scene_update(vec![e])).unwrap_err();
        assert!(err.contains("/entities/0"), "{err}");
    }

    #[test]
    fn base64_matches_rfc_4648() {
        // RFC 4648 §10 test vectors.
        for (plain, coded) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(plain.as_bytes()), coded);
        }
        assert_eq!(base64(&[0xff, 0xfe, 0x00]), "//4A");
    }

    #[test]
    fn a_depth_image_is_millimetres_little_endian() {
        let v = depth_image(0.0, "camera", 2, 1, &[1.234, 0.0]);
        // 1234 = 0x04d2, little-endian d2 04, then 0.
        assert_eq!(v["data"], base64(&[0xd2, 0x04, 0, 0]));
        assert_eq!(v["step"], 4);
    }

    #[test]
    fn the_calibration_projects_each_pixel_ray_onto_its_pixel() {
        // Foxglove puts pixel (u, v)'s centre at integer (u, v); `pixel_ray` is the ray
        // through that centre, so K must project it there.
        let k = Intrinsics::d435i_848x480().downsampled(4);
        let c = camera_calibration(0.0, "camera", &k);
        let m: Vec<f64> = c["K"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        for (u, v) in [(0, 0), (17, 93), (k.width - 1, k.height - 1)] {
            let r = k.pixel_ray(u, v);
            let pu = (m[0] * r.x + m[1] * r.y + m[2] * r.z) / r.z;
            let pv = (m[3] * r.x + m[4] * r.y + m[5] * r.z) / r.z;
            assert!(
                (pu - u as f64).abs() < 1e-9 && (pv - v as f64).abs() < 1e-9,
                "pixel ({u}, {v}) projects to ({pu}, {pv})"
            );
        }
    }

    #[test]
    fn what_the_viewer_cannot_decode_is_refused() {
        let ok = json!({"type": "object", "properties": {
            "p": {"type": "array", "items": {"type": "object", "properties": {
                "x": {"type": "number"}}}},
            "k": {"oneOf": [{"const": 0}, {"const": 1}]},
            "b": {"type": "string", "contentEncoding": "base64"}}});
        viewer_decodable(&ok).unwrap();
        let field = |f: Value| json!({"type": "object", "properties": {"f": f}});
        for (bad, why) in [
            (field(json!({"type": "array"})), "without items"),
            (
                field(
                    json!({"type": "array", "items": {"type": "array", "items": {"type": "number"}}}),
                ),
                "array of arrays",
            ),
            (field(json!({"type": "object"})), "without properties"),
            (field(json!({})), "no type"),
            (field(json!({"const": "m"})), "no type"),
            (field(json!({"type": "null"})), "type 'null'"),
            (
                field(json!({"oneOf": [{"const": "a"}, {"const": "b"}]})),
                "numeric consts",
            ),
            (
                field(json!({"type": "string", "contentEncoding": "base16"})),
                "contentEncoding",
            ),
            (
                json!({"type": "array", "items": {"type": "number"}}),
                "\"object\"",
            ),
        ] {
            let err = viewer_decodable(&bad).unwrap_err();
            assert!(err.contains(why), "{err}");
        }
    }
}
