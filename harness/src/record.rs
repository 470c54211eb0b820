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

use crate::provenance::Provenance;
use crate::trial::{Episode, TrialKey};
use crate::trials_csv::{COLUMNS, Row};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};
use scenes::kinematics::Shape;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::Path;
use tasks::foxglove as fox;

/// Highest rate of the transform, contact and metrics channels [Hz].
pub const RECORD_RATE: f64 = 30.0;

fn trial_frame_schema() -> Value {
    json!({"$schema": "https://json-schema.org/draft/2020-12/schema", "title": "objr.TrialFrame",
        "type": "object", "properties": {"t": {"type": "number"},
        "contacts": {"type": "integer"}, "max_penetration_m": {"type": "number"},
        "normal_impulse_ns": {"type": "number"}}})
}

fn trial_row_schema() -> Value {
    let props: serde_json::Map<String, Value> = COLUMNS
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
    row: &Row,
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
        for side in tasks::demo::SIDES {
            let h = tasks::demo::hand_index(side);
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
        w.put(
            "/reference",
            &scene_schema,
            tau,
            &json!({"deletions": [], "entities": [
                fox::entity(tau, "world", "reference", false, &reference),
                fox::entity(tau, "world", "robot_arm", false, &robot_prims)]}),
        )?;
    }

    // The row without its wall-clock timings, so a replay writes an identical file.
    let row_value: serde_json::Map<String, Value> = COLUMNS
        .iter()
        .zip(&row.0)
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
    meta.insert("seed".to_string(), row.0[5].clone());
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
