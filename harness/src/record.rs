//! Trial recordings: one Foxglove-ready MCAP per trial (`objr replay KEY --mcap F`, `objr run
//! --record`), written atomically, JSON-encoded with self-contained schemas
//! ([`tasks::foxglove`]). Log times are simulation time from the plan's start, so a replayed
//! trial gives the same messages.
//!
//! Channels:
//! - `/scene` (`foxglove.SceneUpdate`, once): every robot link's collision primitives and
//!   every object's shape, frame-locked to their frames;
//! - `/tf` (`foxglove.FrameTransforms`, every logged frame up to [`RECORD_RATE`]; task
//!   episodes are logged at 20 Hz): world → each robot link (by link name) and world →
//!   `object/<name>`;
//! - `/contacts` (`foxglove.SceneUpdate`): robot–object contact points (red; larger when
//!   deeper);
//! - `/reference` (`foxglove.SceneUpdate`, per reference sample): the reference arm
//!   keypoints (the human's, mapped; green), the robot's at that time (blue) and the line
//!   between each pair (what MPJPE averages), the reference wrist (yellow);
//! - `/metrics` (`objr.TrialFrame`): per frame contact count, deepest penetration, summed
//!   normal impulse — for the Plot panel;
//! - `/trial` (`objr.TrialRow`, once at the end): the trial's `trials.csv` row (without the
//!   `*_wall_s` timings, so a replay writes a byte-identical file);
//! - metadata `provenance`: the trial key and seed plus the build's provenance.
//!
//! What the method was given, beside what was true (all at t = 0 but the demo keypoints):
//! - `/camera/depth` (`foxglove.RawImage`, 16UC1 in mm) and `/camera/calibration`
//!   (`foxglove.CameraCalibration`): the head camera's depth image, with its noise, that the
//!   object clouds were segmented from, in frame [`CAMERA_FRAME`] (on `/tf`);
//! - `/observed/clouds` (`foxglove.PointCloud`, world frame): the segmented object clouds,
//!   field `label` the object's index in `/observed/objects`;
//! - `/observed/objects` (`foxglove.SceneUpdate`): each object's shape at its observed pose
//!   (cyan), beside the true ones of `/scene`;
//! - `/observed/demo` (`foxglove.SceneUpdate`, per reference sample): the observed hand
//!   keypoints of the demonstration frame the sample follows (magenta), carried to the trial
//!   layout: by the observed displacement of the object of the hand's current or next contact
//!   event (observed trial pose times the inverse of its observed demo pose at the event's
//!   start), so a reach and grasp line up with the trial's object; a hand with no event is
//!   left where it was;
//! - `/plan` (`foxglove.SceneUpdate`): each side's palm-centre path of the plan's joint
//!   targets by forward kinematics (left blue, right red).

use crate::provenance::Provenance;
use crate::trial::{Episode, TrialKey};
use crate::trials_csv::{TrialRow, columns};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};
use scenes::kinematics::Shape;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::Path;
use tasks::foxglove as fox;

/// Highest rate of the transform, contact and metrics channels [Hz].
pub const RECORD_RATE: f64 = 30.0;

/// The head camera's optical frame (x right, y down, z forward), a child of `world`.
pub const CAMERA_FRAME: &str = "head_camera";

fn trial_frame_schema() -> Value {
    json!({"$schema": "https://json-schema.org/draft/2020-12/schema", "title": "objr.TrialFrame",
        "type": "object", "properties": {"t": {"type": "number"},
        "contacts": {"type": "integer"}, "max_penetration_m": {"type": "number"},
        "normal_impulse_ns": {"type": "number"}}})
}

fn trial_row_schema() -> Value {
    let props: serde_json::Map<String, Value> = columns()
        .iter()
        .filter(|c| !c.ends_with("_wall_s"))
        .map(|c| (c.to_string(), json!({"type": "string"})))
        .collect();
    json!({"$schema": "https://json-schema.org/draft/2020-12/schema", "title": "objr.TrialRow",
        "type": "object", "properties": props})
}

fn at(p: &Point3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(p.coords), UnitQuaternion::identity())
}

/// A file name for a trial key (`/` and `,` replaced).
pub fn file_name(key: &TrialKey) -> String {
    format!("{key}.mcap").replace(['/', ','], "_")
}

/// Writes the recording of one played trial.
pub fn write(
    path: &Path,
    key: &TrialKey,
    row: &TrialRow,
    episode: &Episode,
    provenance: &Provenance,
) -> Result<(), String> {
    let world = &episode.scene.world;
    let robot = world.robot();
    let kin = &robot.kinematics;
    let log = &episode.log;
    let t0 = log.frames.first().map_or(0.0, |f| f.time);
    let mut w = fox::JsonMcap::create(path)?;
    let scene_schema = fox::scene_update_schema();

    // Static geometry, frame-locked.
    let mut entities = vec![];
    let link_color = fox::color(0.7, 0.7, 0.75, 0.9);
    for link in kin.links() {
        if link.collisions.is_empty() {
            continue;
        }
        let mut prims = fox::Primitives::new();
        for (pose, shape) in &link.collisions {
            match shape {
                Shape::Box { half_extents: h } => fox::primitive(
                    &mut prims,
                    "cubes",
                    pose,
                    [2.0 * h.x, 2.0 * h.y, 2.0 * h.z],
                    &link_color,
                ),
                Shape::Cylinder { radius, length } | Shape::Capsule { radius, length } => {
                    fox::primitive(
                        &mut prims,
                        "cylinders",
                        pose,
                        [2.0 * radius, 2.0 * radius, *length],
                        &link_color,
                    )
                }
                Shape::Sphere { radius } => {
                    fox::primitive(&mut prims, "spheres", pose, [2.0 * radius; 3], &link_color)
                }
            }
        }
        entities.push(fox::entity(
            0.0,
            &link.name,
            &format!("robot/{}", link.name),
            true,
            &prims,
        ));
    }
    let object_color = fox::color(0.9, 0.6, 0.2, 0.85);
    let names: Vec<String> = (0..world.num_objects())
        .map(|i| format!("object/{}", world.object_spec(i).name))
        .collect();
    for (i, name) in names.iter().enumerate() {
        let mut prims = fox::Primitives::new();
        fox::shape_primitives(
            &world.object_spec(i).shape,
            &Isometry3::identity(),
            &object_color,
            &mut prims,
        );
        entities.push(fox::entity(0.0, name, name, true, &prims));
    }
    w.put(
        "/scene",
        &scene_schema,
        0.0,
        &json!({"deletions": [], "entities": entities}),
    )?;

    // Transforms, contacts and per-frame metrics at the record rate.
    let tf_schema = fox::frame_transforms_schema();
    let frame_schema = trial_frame_schema();
    let camera_pose = episode.observed_scene.depth_image().world_t_camera;
    let mut next = t0;
    for f in &log.frames {
        if f.time + 1e-9 < next {
            continue;
        }
        next += 1.0 / RECORD_RATE;
        let t = f.time - t0;
        let mut tfs: Vec<Value> = kin
            .links()
            .iter()
            .zip(&f.links)
            .map(|(l, p)| fox::transform(t, "world", &l.name, p))
            .collect();
        tfs.extend(
            names
                .iter()
                .zip(&f.objects)
                .map(|(n, p)| fox::transform(t, "world", n, p)),
        );
        tfs.push(fox::transform(t, "world", CAMERA_FRAME, &camera_pose));
        w.put("/tf", &tf_schema, t, &json!({"transforms": tfs}))?;
        let mut prims = fox::Primitives::new();
        for c in &f.contacts {
            let s = 0.008 + c.penetration.clamp(0.0, 0.02);
            fox::primitive(
                &mut prims,
                "spheres",
                &at(&Point3::from(c.point)),
                [s; 3],
                &fox::color(1.0, 0.1, 0.1, 1.0),
            );
        }
        w.put(
            "/contacts",
            &scene_schema,
            t,
            &json!({"deletions": [], "entities": [fox::entity(t, "world", "contacts", false, &prims)]}),
        )?;
        w.put(
            "/metrics",
            &frame_schema,
            t,
            &json!({"t": t, "contacts": f.contacts.len(),
                "max_penetration_m": f.contacts.iter().map(|c| c.penetration).fold(0.0, f64::max),
                "normal_impulse_ns": f.contacts.iter().map(|c| c.normal_impulse).sum::<f64>()}),
        )?;
    }

    // Reference vs robot keypoints.
    let r = &episode.reference;
    let last = log.frames.last().map_or(0.0, |f| f.time - t0);
    for (k, &tau) in r.times.iter().enumerate() {
        let Some(f) = crate::metrics::frame_at(log, tau) else {
            break;
        };
        let mut reference = fox::Primitives::new();
        let mut robot_prims = fox::Primitives::new();
        let mut pairs: Vec<nalgebra::Vector3<f64>> = vec![];
        let mut ref_lines: Vec<nalgebra::Vector3<f64>> = vec![];
        let mut robot_lines: Vec<nalgebra::Vector3<f64>> = vec![];
        for side in scenes::description::Side::BOTH {
            let h = side.index();
            let c = robot.side(side);
            if let Some(kp) = r.arm_keypoints[h].get(k) {
                let rk: Vec<Point3<f64>> = [c.shoulder, c.elbow, c.wrist]
                    .iter()
                    .map(|&l| Point3::from(f.links[l].translation.vector))
                    .collect();
                for j in 0..3 {
                    fox::primitive(
                        &mut reference,
                        "spheres",
                        &at(&kp[j]),
                        [0.025; 3],
                        &fox::color(0.2, 0.9, 0.3, 1.0),
                    );
                    fox::primitive(
                        &mut robot_prims,
                        "spheres",
                        &at(&rk[j]),
                        [0.025; 3],
                        &fox::color(0.2, 0.4, 1.0, 1.0),
                    );
                    pairs.extend([kp[j].coords, rk[j].coords]);
                }
                for j in 0..2 {
                    ref_lines.extend([kp[j].coords, kp[j + 1].coords]);
                    robot_lines.extend([rk[j].coords, rk[j + 1].coords]);
                }
            }
            if let Some(wp) = r.wrists[h].get(k) {
                fox::primitive(
                    &mut reference,
                    "cubes",
                    wp,
                    [0.03, 0.03, 0.01],
                    &fox::color(1.0, 0.9, 0.1, 1.0),
                );
            }
        }
        let arr = |v: Vec<nalgebra::Vector3<f64>>| -> Vec<[f64; 3]> {
            v.iter().map(|p| [p.x, p.y, p.z]).collect()
        };
        reference.entry("lines").or_default().extend([
            fox::line_list(&arr(ref_lines), &fox::color(0.2, 0.9, 0.3, 1.0), 3.0),
            fox::line_list(&arr(pairs), &fox::color(1.0, 1.0, 1.0, 0.8), 1.0),
        ]);
        robot_prims.entry("lines").or_default().push(fox::line_list(
            &arr(robot_lines),
            &fox::color(0.2, 0.4, 1.0, 1.0),
            3.0,
        ));
        // Drawn when the robot reached the sample's plan time, beside the robot of that frame.
        let t = f.time - t0;
        w.put(
            "/reference",
            &scene_schema,
            t,
            &json!({"deletions": [], "entities": [
                fox::entity(t, "world", "reference", false, &reference),
                fox::entity(t, "world", "robot_arm", false, &robot_prims)]}),
        )?;
    }

    observations(&mut w, episode)?;

    // The row without its wall-clock timings, so a replay writes an identical file.
    let cells = row.cells();
    let row_value: serde_json::Map<String, Value> = columns()
        .iter()
        .zip(cells.iter().cloned())
        .filter(|(c, _)| !c.ends_with("_wall_s"))
        .map(|(c, v)| (c.to_string(), json!(v)))
        .collect();
    w.put(
        "/trial",
        &trial_row_schema(),
        last,
        &Value::Object(row_value),
    )?;
    let mut meta = BTreeMap::new();
    meta.insert("trial_key".to_string(), key.to_string());
    let seed = columns()
        .iter()
        .position(|c| c == "seed")
        .expect("a seed column");
    meta.insert("seed".to_string(), cells[seed].clone());
    meta.insert("git_commit".to_string(), provenance.git_commit.clone());
    meta.insert(
        "git_dirty".to_string(),
        // MCAP metadata are strings: "true", "false", or "unknown" outside a git checkout.
        provenance
            .git_dirty
            .map_or_else(|| "unknown".to_string(), |d| d.to_string()),
    );
    meta.insert(
        "cargo_lock_fnv1a".to_string(),
        provenance.cargo_lock_fnv1a.clone(),
    );
    meta.insert("rustc".to_string(), provenance.rustc.clone());
    meta.insert("features".to_string(), provenance.features.join(","));
    meta.insert(
        "crate_version".to_string(),
        provenance.crate_version.clone(),
    );
    w.metadata("provenance", meta)?;
    w.finish()
}

/// The channels of what the method was given: depth image, clouds, observed poses, the
/// observed demonstration carried to the trial layout, and the plan's palm paths.
fn observations(w: &mut fox::JsonMcap, episode: &Episode) -> Result<(), String> {
    let image = episode.observed_scene.depth_image();
    let k = &image.intrinsics;
    w.put(
        "/camera/depth",
        &fox::raw_image_schema(),
        0.0,
        &fox::depth_image(0.0, CAMERA_FRAME, k.width, k.height, &image.depth),
    )?;
    w.put(
        "/camera/calibration",
        &fox::camera_calibration_schema(),
        0.0,
        &fox::camera_calibration(0.0, CAMERA_FRAME, k),
    )?;
    let scene = &episode.observed_scene;
    let points: Vec<([f64; 3], f32)> = scene
        .objects()
        .iter()
        .enumerate()
        .flat_map(|(i, o)| o.cloud().iter().map(move |p| ([p.x, p.y, p.z], i as f32)))
        .collect();
    w.put(
        "/observed/clouds",
        &fox::point_cloud_schema(),
        0.0,
        &fox::point_cloud(0.0, "world", &points),
    )?;
    let scene_schema = fox::scene_update_schema();
    let observed_color = fox::color(0.1, 0.85, 0.95, 0.45);
    let entities: Vec<Value> = scene
        .objects()
        .iter()
        .map(|o| {
            let mut prims = fox::Primitives::new();
            fox::shape_primitives(o.shape(), o.pose(), &observed_color, &mut prims);
            fox::entity(
                0.0,
                "world",
                &format!("observed/{}", o.name()),
                false,
                &prims,
            )
        })
        .collect();
    w.put(
        "/observed/objects",
        &scene_schema,
        0.0,
        &json!({"deletions": [], "entities": entities}),
    )?;

    // The plan's palm paths.
    let kin = &episode.scene.world.robot().kinematics;
    let robot = episode.scene.world.robot();
    let plan = &episode.plan;
    let every = ((1.0 / RECORD_RATE) / plan.control_dt).round().max(1.0) as usize;
    let mut prims = fox::Primitives::new();
    for (side, c) in [
        (
            scenes::description::Side::Left,
            fox::color(0.2, 0.5, 1.0, 1.0),
        ),
        (
            scenes::description::Side::Right,
            fox::color(1.0, 0.3, 0.3, 1.0),
        ),
    ] {
        let palm = robot.side(side).palm_center;
        let path: Vec<Value> = plan
            .targets
            .iter()
            .step_by(every)
            .chain(plan.targets.last())
            .map(|q| {
                let p = kin.fk(q)[palm].translation.vector;
                json!({"x": p.x, "y": p.y, "z": p.z})
            })
            .collect();
        // Type 0: a line strip.
        prims.entry("lines").or_default().push(json!({"type": 0,
            "pose": fox::pose(&Isometry3::identity()), "thickness": 2.0,
            "scale_invariant": true, "points": path, "color": c,
            "colors": [], "indices": []}));
    }
    w.put(
        "/plan",
        &scene_schema,
        0.0,
        &json!({"deletions": [], "entities": [fox::entity(0.0, "world", "plan/palm_paths", false, &prims)]}),
    )?;

    // The observed demonstration, carried to the trial layout, at the reference samples.
    let demo = &episode.observed_demo;
    let carry = |side: scenes::description::Side, frame: usize| -> Isometry3<f64> {
        let events: Vec<_> = demo.contacts().iter().filter(|e| e.hand == side).collect();
        let event = events
            .iter()
            .find(|e| e.end >= frame)
            .or(events.last())
            .copied();
        event
            .and_then(|e| {
                let i = demo.object_index(&e.object)?;
                let at_start = demo.frames().get(e.start)?.objects().get(i)?;
                let trial = scene.object(&e.object)?.pose();
                Some(trial * at_start.inverse())
            })
            .unwrap_or_else(Isometry3::identity)
    };
    let r = &episode.reference;
    let hand_color = fox::color(0.95, 0.2, 0.85, 1.0);
    for (&tau, &frame) in r.times.iter().zip(&r.demo_frames) {
        let Some(f) = demo.frames().get(frame) else {
            break;
        };
        let mut prims = fox::Primitives::new();
        let mut bones: Vec<[f64; 3]> = vec![];
        for side in scenes::description::Side::BOTH {
            let Some(kp) = f.hand(side) else { continue };
            let t = carry(side, frame);
            let kp: Vec<Point3<f64>> = kp.iter().map(|p| t * p).collect();
            for p in &kp {
                fox::primitive(&mut prims, "spheres", &at(p), [0.008; 3], &hand_color);
            }
            for (a, b) in scenes::human::HandModel::bones() {
                bones.push(kp[a].coords.into());
                bones.push(kp[b].coords.into());
            }
        }
        prims
            .entry("lines")
            .or_default()
            .push(fox::line_list(&bones, &hand_color, 2.0));
        w.put(
            "/observed/demo",
            &scene_schema,
            tau,
            &json!({"deletions": [], "entities": [fox::entity(tau, "world", "observed/demo_hands", false, &prims)]}),
        )?;
    }
    Ok(())
}
