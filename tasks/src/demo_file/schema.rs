//! The JSON schemas of the demo file's own channels, `objr.DemoInfo` and `objr.DemoFrame`
//! (format 2): closed, and inside what Foxglove's JSON-schema parser decodes.

use super::FORMAT;
use scenes::human::HAND_KEYPOINTS;
use serde_json::{Value, json};
pub(super) fn number() -> Value {
    json!({"type": "number"})
}

pub(super) fn string() -> Value {
    json!({"type": "string"})
}

/// A closed object schema: every property listed is required unless named in `optional`.
pub(super) fn object(props: Value, optional: &[&str]) -> Value {
    let required: Vec<&String> = props
        .as_object()
        .expect("properties are an object")
        .keys()
        .filter(|k| !optional.contains(&k.as_str()))
        .collect();
    json!({"type": "object", "properties": props, "required": required,
        "additionalProperties": false})
}

pub(super) fn array(items: Value) -> Value {
    json!({"type": "array", "items": items})
}

pub(super) fn sized(items: Value, n: usize) -> Value {
    json!({"type": "array", "items": items, "minItems": n, "maxItems": n})
}

pub(super) fn xyz() -> Value {
    object(json!({"x": number(), "y": number(), "z": number()}), &[])
}

pub(super) fn pose_schema() -> Value {
    object(
        json!({"translation": sized(number(), 3), "rotation_xyzw": sized(number(), 4)}),
        &[],
    )
}

pub(super) fn one_of_strings(values: &[&str]) -> Value {
    json!({"type": "string", "enum": values})
}

/// `objr.DemoInfo`, format 2.
pub(super) fn info_schema() -> Value {
    let profile = object(
        json!({"name": string(), "hand_scale": number(), "upper_arm": number(),
            "forearm": number(), "shoulder_half_width": number(), "shoulder_height": number(),
            "shoulder_x": number(), "trunk": number(), "speed": number(),
            "path_curvature": number(), "elbow_swivel": number(),
            "grasp": one_of_strings(&["power", "pinch"]), "tremor_amplitude": number(),
            "tremor_frequency": number()}),
        &[],
    );
    let primitive = json!({"type": "object", "required": ["kind"],
        "additionalProperties": false, "properties": {
        "kind": one_of_strings(&["cuboid", "sphere", "cylinder", "capsule", "convex_hull"]),
        "half_extents": sized(number(), 3), "radius": number(), "half_height": number(),
        "points": array(xyz())}});
    let mut schema = object(
        json!({
            "format": {"type": "string", "const": FORMAT},
            "units": object(json!({"length": {"type": "string", "const": "m"},
                "angle": {"type": "string", "const": "rad"},
                "time": {"type": "string", "const": "s"}}), &[]),
            "task": string(),
            "demonstrator": object(json!({"id": string(), "profile": profile}), &[]),
            "seed": {"type": "integer", "minimum": 0},
            "rate_hz": number(),
            "layout": object(json!({"task": string(),
                "trial": {"type": "integer", "minimum": 0},
                "seed": {"type": "integer", "minimum": 0},
                "placements": array(object(json!({"name": string(), "pose": pose_schema(),
                    "radius": number()}), &[])),
                "params": array(object(json!({"name": string(), "value": number()}), &[]))}),
                &[]),
            "objects": array(object(json!({"name": string(), "movable": {"type": "boolean"},
                "compound": {"type": "boolean"},
                "parts": array(object(json!({"pose": pose_schema(), "primitive": primitive}),
                    &[])),
                "surface": array(xyz())}), &[])),
            "phases": array(object(json!({
                "hand": one_of_strings(&["left", "right"]),
                "kind": one_of_strings(&["idle", "reach", "grasp", "transport", "pour",
                    "release", "push", "retreat"]),
                "object": string(), "start": number(), "end": number()}), &["object"])),
            "body_keypoints": array(string())
        }),
        &[],
    );
    schema["$schema"] = json!("https://json-schema.org/draft/2020-12/schema");
    schema["title"] = json!("objr.DemoInfo");
    schema["description"] = json!(format!(
        "A human demonstration's metadata, format {FORMAT} (units m, rad, s; world z up)."
    ));
    schema
}

/// `objr.DemoFrame`, format 2.
pub(super) fn frame_schema() -> Value {
    let finger = object(
        json!({"mcp": number(), "abduction": number(), "pip": number()}),
        &[],
    );
    let hand_pose = object(
        json!({"thumb": object(json!({"abduction": number(), "radial": number(),
                "mcp": number(), "ip": number()}), &[]),
            "fingers": sized(finger, 4)}),
        &[],
    );
    let fingers = object(
        json!({"thumb": {"type": "boolean"}, "index": {"type": "boolean"},
            "middle": {"type": "boolean"}, "ring": {"type": "boolean"},
            "little": {"type": "boolean"}}),
        &[],
    );
    let mut schema = object(
        json!({
            "t": number(),
            "body": array(xyz()),
            "wrists": sized(pose_schema(), 2),
            "hands": sized(object(json!({"keypoints": sized(xyz(), HAND_KEYPOINTS)}), &[]), 2),
            "hand_poses": sized(hand_pose, 2),
            "objects": array(object(json!({"name": string(), "pose": pose_schema()}), &[])),
            "contacts": sized(fingers, 2)
        }),
        &["hand_poses"],
    );
    schema["$schema"] = json!("https://json-schema.org/draft/2020-12/schema");
    schema["title"] = json!("objr.DemoFrame");
    schema["description"] = json!(format!(
        "One demonstration frame, format {FORMAT} (m, rad, s; hands [left, right]; MANO \
         keypoint order)."
    ));
    schema
}

/// The schemas of the demo file's own channels (`objr.DemoInfo`, `objr.DemoFrame`).
pub fn schemas() -> [Value; 2] {
    [info_schema(), frame_schema()]
}
