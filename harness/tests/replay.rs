//! Replay by trial key: a replayed trial reproduces its `trials.csv` row and writes the same
//! MCAP bytes as `run --record`; the file passes the mcap crate's reader and has every
//! channel, including what the method was given; every message matches its channel's schema
//! (by the `jsonschema` crate), the viewer can decode every schema, and Foxglove's are the
//! official ones; bad keys are refused.

use harness::replay::{parse_key, replay};
use harness::run::{DemoSource, RunConfig, RunOptions, run};
use std::collections::BTreeMap;

#[test]
fn a_replayed_trial_reproduces_its_row_and_recording() {
    let out = std::env::temp_dir().join(format!("objr-replay-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let config = RunConfig {
        tasks: vec!["drawer_close".into()],
        methods: vec!["direct".into()],
        ablate: vec![],
        demo: DemoSource::Synthetic {
            demonstrator: "1".into(),
        },
        perception: Default::default(),
        first_trial: 3,
        trials: 1,
        shard: (0, 1),
        layer_off: vec![],
    };
    let opts = RunOptions {
        out: out.clone(),
        threads: 1,
        resume: false,
        progress: harness::progress::Progress::Off,
        record: true,
    };
    run(&config, &opts).unwrap();
    let key = "drawer_close/direct/full/1/3";
    let recorded = out.join("mcap").join("drawer_close_direct_full_1_3.mcap");
    let replayed = out.join("replayed.mcap");
    let r = replay(key, &replayed, Some(&out)).unwrap();
    assert_eq!(
        r.differences,
        Some(vec![]),
        "the replay differs from its row"
    );
    let a = std::fs::read(&recorded).unwrap();
    let b = std::fs::read(&replayed).unwrap();
    assert!(a == b, "replay MCAP differs from the recorded one");

    let mut topics: BTreeMap<String, usize> = BTreeMap::new();
    let mut schemas: BTreeMap<String, serde_json::Value> = BTreeMap::new();
    let mut validators: BTreeMap<String, jsonschema::Validator> = BTreeMap::new();
    let mut depth_pixels = 0;
    let mut cloud_points = 0;
    for m in mcap::MessageStream::new(&b).unwrap() {
        let m = m.unwrap();
        assert_eq!(m.channel.message_encoding, "json");
        let v: serde_json::Value = serde_json::from_slice(&m.data).unwrap();
        assert!(v.is_object());
        // Every message matches the schema embedded for its channel, and the viewer can decode
        // that schema; Foxglove's own are the official ones, verbatim.
        let schema = m.channel.schema.as_ref().unwrap();
        assert_eq!(schema.encoding, "jsonschema");
        let sv = schemas
            .entry(schema.name.clone())
            .or_insert_with(|| serde_json::from_slice(&schema.data).unwrap());
        let validator = validators
            .entry(schema.name.clone())
            .or_insert_with(|| jsonschema::validator_for(sv).unwrap());
        if let Err(e) = validator.validate(&v) {
            panic!(
                "{} ({}): {} {e}",
                m.channel.topic,
                schema.name,
                e.instance_path()
            );
        }
        // The base64 payloads hold what their headers say.
        let bytes = |v: &serde_json::Value| {
            let b64 = v["data"].as_str().unwrap();
            b64.len() / 4 * 3 - b64.chars().rev().take_while(|&c| c == '=').count()
        };
        if m.channel.topic == "/camera/depth" {
            assert_eq!(v["encoding"], "16UC1");
            let (w, h) = (v["width"].as_u64().unwrap(), v["height"].as_u64().unwrap());
            assert_eq!(bytes(&v) as u64, 2 * w * h);
            depth_pixels = w * h;
        }
        if m.channel.topic == "/observed/clouds" {
            cloud_points = bytes(&v) / v["point_stride"].as_u64().unwrap() as usize;
        }
        *topics.entry(m.channel.topic.clone()).or_default() += 1;
        if m.channel.topic == "/tf" {
            let schema = m.channel.schema.as_ref().unwrap();
            assert_eq!(schema.name, "foxglove.FrameTransforms");
            assert!(v["transforms"].as_array().unwrap().len() > 20);
        }
    }
    for t in [
        "/scene",
        "/tf",
        "/contacts",
        "/reference",
        "/metrics",
        "/trial",
        "/camera/depth",
        "/camera/calibration",
        "/observed/clouds",
        "/observed/objects",
        "/observed/demo",
        "/plan",
    ] {
        assert!(
            topics.get(t).copied().unwrap_or(0) > 0,
            "{t} missing: {topics:?}"
        );
    }
    for (name, schema) in &schemas {
        if let Err(e) = tasks::foxglove::viewer_decodable(schema) {
            panic!("{name}: {e}");
        }
    }
    for official in tasks::foxglove::official_schemas() {
        let name = official["title"].as_str().unwrap();
        assert_eq!(schemas[name], official, "{name} is not the official schema");
    }
    assert!(
        depth_pixels > 20_000 && cloud_points > 100,
        "{depth_pixels} px, {cloud_points} points"
    );
    assert_eq!(topics["/scene"], 1);
    assert_eq!(topics["/trial"], 1);
    let summary = mcap::Summary::read(&b).unwrap().unwrap();
    assert!(!summary.channels.is_empty());
    // Passed: remove the scratch output (a failing test leaves it to inspect).
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn bad_keys_are_refused() {
    for k in [
        "fruit_place/direct/full/1",
        "juggling/direct/full/1/0",
        "fruit_place/telepathy/full/1/0",
        "fruit_place/direct/arm-init/1/0",
        "fruit_place/direct/full/1/x",
    ] {
        let e = parse_key(k).unwrap_err().to_string();
        assert!(e.contains(k), "{e}");
    }
    assert_eq!(parse_key("fruit_place/direct/full/2/7").unwrap().trial, 7);
}
