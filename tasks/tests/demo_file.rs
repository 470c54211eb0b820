//! The demo file format: a written demo reads back identical, and a corpus of malformed files
//! each gets its own clear error (no panic).

use serde_json::{Value, json};
use std::path::PathBuf;
use tasks::demo::{HumanDemo, synthesize};
use tasks::demo_file::{self, json_messages, write_messages};
use tasks::demonstrator::Demonstrator;

fn demo() -> HumanDemo {
    let task = tasks::registry::by_id("bimanual_place").unwrap();
    synthesize(task.as_ref(), &Demonstrator::built_in("2"), 0).unwrap()
}

/// Test `test`'s scratch directory (the tests run in parallel: one each).
fn dir(test: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("objr-demo-file-{}-{test}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn a_written_demo_reads_back_identical() {
    let demo = demo();
    let path = dir("round_trip").join("round_trip.mcap");
    demo_file::write(&path, &demo).unwrap();
    assert!(!path.with_extension("mcap.partial").exists());
    let back = demo_file::read(&path).unwrap();
    assert_eq!(back.objects, demo.objects);
    assert_eq!(back.layout, demo.layout);
    assert_eq!(back.demonstrator, demo.demonstrator);
    assert_eq!(back.phases, demo.phases);
    for (a, b) in back.frames.iter().zip(&demo.frames) {
        assert_eq!(a.body, b.body, "body at {}", b.t);
        assert_eq!(a.hands, b.hands, "hands at {}", b.t);
        assert_eq!(a.wrists, b.wrists, "wrists at {}", b.t);
        assert_eq!(a.objects, b.objects, "objects at {}", b.t);
        assert_eq!(a, b, "frame at {}", b.t);
    }
    assert_eq!(back, demo);
    // The viewer channel is there too, with Foxglove's official schema. Every message of
    // every channel matches its channel's schema, and every schema is one the viewer's parser
    // decodes.
    let bytes = std::fs::read(&path).unwrap();
    let mut scene = 0;
    let mut checked = std::collections::BTreeMap::<String, usize>::new();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        let schema = m.channel.schema.as_ref().unwrap();
        let sv: Value = serde_json::from_slice(&schema.data).unwrap();
        if let Err(e) = tasks::foxglove::viewer_decodable(&sv) {
            panic!("{} ({}): not decodable: {e}", m.channel.topic, schema.name);
        }
        let v: Value = serde_json::from_slice(&m.data).unwrap();
        let validator = jsonschema::validator_for(&sv).unwrap();
        if let Err(e) = validator.validate(&v) {
            panic!(
                "{} ({}): {} {e}",
                m.channel.topic,
                schema.name,
                e.instance_path()
            );
        }
        *checked.entry(schema.name.clone()).or_default() += 1;
        if m.channel.topic == demo_file::SCENE_TOPIC {
            assert_eq!(schema.name, "foxglove.SceneUpdate");
            assert_eq!(sv, tasks::foxglove::scene_update_schema());
            assert!(v["entities"].as_array().unwrap().len() > 2);
            scene += 1;
        }
    }
    assert_eq!(scene, demo.frames.len());
    assert_eq!(checked["objr.DemoInfo"], 1);
    assert_eq!(checked["objr.DemoFrame"], demo.frames.len());
    // Passed: remove the scratch output (a failing test leaves it to inspect).
    let _ = std::fs::remove_dir_all(path.parent().unwrap());
}

#[test]
fn the_demo_schemas_are_closed_and_catch_a_malformed_message() {
    let demo = demo();
    let (info, frames) = json_messages(&demo);
    let [info_schema, frame_schema] = demo_file::schemas();
    let ok = |s: &Value, v: &Value| jsonschema::validator_for(s).unwrap().is_valid(v);
    assert!(ok(&info_schema, &info) && ok(&frame_schema, &frames[0]));
    let mut f = frames[0].clone();
    f["hands"][0]["keypoints"][0] = json!([0.0, 0.0, 0.0]);
    assert!(!ok(&frame_schema, &f), "a format-1 point");
    let mut f = frames[0].clone();
    f["extra"] = json!(1);
    assert!(!ok(&frame_schema, &f), "an unknown field");
    let mut i = info.clone();
    i["demonstrator"]["profile"]["grasp"] = json!("hook");
    assert!(!ok(&info_schema, &i), "an unknown grasp style");
}

/// The format-1 messages of what `json_messages` gives in format 2 (points as arrays, hands as
/// arrays of points, name-keyed objects and parameters, contacts as boolean arrays, shapes and
/// layout as the crate's own serde forms).
fn format_1(demo: &HumanDemo, info: &Value, frames: &[Value]) -> (Value, Vec<Value>) {
    let point = |p: &Value| json!([p["x"], p["y"], p["z"]]);
    let points = |v: &Value| Value::Array(v.as_array().unwrap().iter().map(point).collect());
    let mut i = info.clone();
    i["format"] = json!("objretarget-demo/1");
    i["layout"] = serde_json::to_value(&demo.layout).unwrap();
    i["objects"] = Value::Array(
        demo.objects
            .iter()
            .map(|o| {
                json!({"name": o.name, "movable": o.movable,
                    "shape": serde_json::to_value(&o.shape).unwrap(),
                    "surface": o.surface.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>()})
            })
            .collect(),
    );
    let fs = frames
        .iter()
        .map(|f| {
            let mut g = f.clone();
            g["body"] = points(&f["body"]);
            g["hands"] = Value::Array(
                f["hands"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|h| points(&h["keypoints"]))
                    .collect(),
            );
            g["objects"] = Value::Object(
                f["objects"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|o| (o["name"].as_str().unwrap().to_string(), o["pose"].clone()))
                    .collect(),
            );
            g["contacts"] = Value::Array(
                f["contacts"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|c| json!([c["thumb"], c["index"], c["middle"], c["ring"], c["little"]]))
                    .collect(),
            );
            g
        })
        .collect();
    (i, fs)
}

#[test]
fn a_format_1_file_still_reads() {
    let demo = demo();
    let (info, frames) = json_messages(&demo);
    let (i1, f1) = format_1(&demo, &info, &frames);
    let d = dir("format_1");
    let path = d.join("format_1.mcap");
    write_messages(&path, Some(&i1), Some(&f1), &[]).unwrap();
    assert_eq!(demo_file::read(&path).unwrap(), demo);
    let _ = std::fs::remove_dir_all(&d);
}

/// A malformed variant of a good file: its name, how to doctor the messages, and the words
/// its error must contain.
type Doctor = fn(&mut Option<Value>, &mut Option<Vec<Value>>);

#[test]
fn malformed_files_each_get_their_own_error() {
    let demo = demo();
    let (info, frames) = json_messages(&demo);
    let d = dir("malformed");
    let cases: Vec<(&str, Doctor, &[&str])> = vec![
        ("no_info", |i, _| *i = None, &["/demo/info", "missing"]),
        ("no_frames", |_, f| *f = None, &["/demo/frame", "missing"]),
        (
            "nan_keypoint",
            |_, f| {
                // JSON has no NaN: encoders write null (serde_json does) or an invalid literal.
                f.as_mut().unwrap()[5]["hands"][1]["keypoints"][3] =
                    json!({"x": 0.1, "y": null, "z": 0.2});
            },
            &["frame 5", "hands"],
        ),
        (
            "twenty_keypoints",
            |_, f| {
                f.as_mut().unwrap()[2]["hands"][0]["keypoints"]
                    .as_array_mut()
                    .unwrap()
                    .pop();
            },
            &["frame 2", "hands[0]", "20 keypoints, expected 21"],
        ),
        (
            "time_backwards",
            |_, f| {
                let fr = f.as_mut().unwrap();
                fr[7]["t"] = fr[5]["t"].clone();
            },
            &["frame 7", "field t", "must increase"],
        ),
        (
            "wrong_rate",
            |i, _| {
                i.as_mut().unwrap()["rate_hz"] = json!(25.0);
            },
            &["frame 1", "field t", "1/rate_hz"],
        ),
        (
            "unknown_object",
            |_, f| {
                let o = f.as_mut().unwrap()[3]["objects"].as_array_mut().unwrap();
                let mut p = o[0].clone();
                p["name"] = json!("banana");
                o.push(p);
            },
            &["frame 3", "objects.banana", "unknown object id"],
        ),
        (
            "missing_object",
            |_, f| {
                f.as_mut().unwrap()[4]["objects"]
                    .as_array_mut()
                    .unwrap()
                    .retain(|o| o["name"] != "lemon");
            },
            &["frame 4", "objects.lemon", "missing"],
        ),
        (
            "millimetres",
            |i, _| {
                i.as_mut().unwrap()["units"]["length"] = json!("mm");
            },
            &["field units", "expected length 'm'"],
        ),
        (
            "bad_quaternion",
            |_, f| {
                f.as_mut().unwrap()[9]["wrists"][1]["rotation_xyzw"] = json!([0.0, 0.0, 0.0, 2.0]);
            },
            &["frame 9", "wrists[1]", "unit quaternion"],
        ),
        (
            "old_format",
            |i, _| {
                i.as_mut().unwrap()["format"] = json!("objretarget-demo/0");
            },
            &["field format", "expected 'objretarget-demo/2'"],
        ),
        (
            "duplicate_object",
            |_, f| {
                let o = f.as_mut().unwrap()[6]["objects"].as_array_mut().unwrap();
                let p = o[1].clone();
                o.push(p);
            },
            &["frame 6", "objects[", "appears twice"],
        ),
        (
            "two_parts_not_compound",
            |i, _| {
                let o = &mut i.as_mut().unwrap()["objects"][0];
                let p = o["parts"][0].clone();
                o["parts"].as_array_mut().unwrap().push(p);
                o["compound"] = json!(false);
            },
            &["objects[0].parts", "2 parts, expected 1"],
        ),
        (
            "bad_placement",
            |i, _| {
                i.as_mut().unwrap()["layout"]["placements"][0]["pose"]["rotation_xyzw"] =
                    json!([0.0, 0.0, 0.0, 0.0]);
            },
            &["layout.placements[0].pose", "unit quaternion"],
        ),
        (
            "negative_radius",
            |i, _| {
                i.as_mut().unwrap()["layout"]["placements"][1]["radius"] = json!(-0.05);
            },
            &["layout.placements[1].radius", "> 0"],
        ),
        (
            "unknown_primitive",
            |i, _| {
                i.as_mut().unwrap()["objects"][0]["parts"][0]["primitive"]["kind"] = json!("torus");
            },
            &["objects[0].parts[0].primitive", "torus"],
        ),
        (
            "missing_field",
            |_, f| {
                f.as_mut().unwrap()[0]
                    .as_object_mut()
                    .unwrap()
                    .remove("contacts");
            },
            &["frame 0", "contacts"],
        ),
        (
            "bad_profile",
            |i, _| {
                i.as_mut().unwrap()["demonstrator"]["profile"]["forearm"] = json!(2.0);
            },
            &["field demonstrator", "forearm"],
        ),
        (
            "body_keypoints",
            |_, f| {
                f.as_mut().unwrap()[1]["body"]
                    .as_array_mut()
                    .unwrap()
                    .truncate(5);
            },
            &["frame 1", "field body", "expected 9"],
        ),
    ];
    assert!(cases.len() >= 10);
    for (name, doctor, words) in cases {
        let (mut i, mut f) = (Some(info.clone()), Some(frames.clone()));
        doctor(&mut i, &mut f);
        let path = d.join(format!("{name}.mcap"));
        write_messages(&path, i.as_ref(), f.as_deref(), &[]).unwrap();
        let e = demo_file::read(&path).expect_err(name).to_string();
        assert!(e.contains(&format!("{name}.mcap")), "{name}: {e}");
        for w in words {
            assert!(e.contains(w), "{name}: '{w}' not in: {e}");
        }
    }
    // Not an MCAP at all, and a truncated one.
    let junk = d.join("junk.mcap");
    std::fs::write(&junk, b"this is not an mcap file").unwrap();
    let e = demo_file::read(&junk).unwrap_err().to_string();
    assert!(
        e.contains("junk.mcap") && e.contains("not a readable MCAP"),
        "{e}"
    );
    let good = d.join("good.mcap");
    demo_file::write(&good, &demo).unwrap();
    let bytes = std::fs::read(&good).unwrap();
    let cut = d.join("truncated.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    let e = demo_file::read(&cut).unwrap_err().to_string();
    assert!(e.contains("truncated.mcap") && e.contains("MCAP"), "{e}");
    let e = demo_file::read(&d.join("absent.mcap"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("absent.mcap"), "{e}");
    // Passed: remove the scratch output (a failing test leaves it to inspect).
    let _ = std::fs::remove_dir_all(&d);
}
