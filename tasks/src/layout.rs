//! Seeded, randomized object layouts: per-trial seeds that depend on (task, trial index) only
//! (so every method faces the same layouts, a paired comparison), and a rejection sampler that
//! places objects on the table inside the camera's view and the robot's reach, without
//! overlap, with a bounded number of tries and a clear error when it cannot.

use nalgebra::{Isometry3, Point3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use scenes::camera::Camera;

/// 64-bit FNV-1a hash of `bytes` (stable across platforms and releases, unlike `std`'s hasher).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// A stable 64-bit seed from a task id and a trial index (FNV-1a over the id's bytes, mixed
/// with the index by SplitMix64). Stable across Rust versions and platforms, unlike `std`'s
/// hashers.
pub fn trial_seed(task: &str, trial: u64) -> u64 {
    let h = fnv1a(task.as_bytes());
    let mut z = h ^ trial.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The trial's layout generator.
pub fn layout_rng(task: &str, trial: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(trial_seed(task, trial))
}

/// What to place: a footprint (circle of `radius` around the object's frame) inside an
/// axis-aligned region of the table top, with a yaw range.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacementRequest {
    pub name: String,
    /// Footprint radius [m] (the object's largest horizontal half-extent).
    pub radius: f64,
    pub x: [f64; 2],
    pub y: [f64; 2],
    /// Yaw about z [rad].
    pub yaw: [f64; 2],
}

/// A placed object: its pose on the table (frame at the bottom centre).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Placement {
    pub name: String,
    pub pose: Isometry3<f64>,
    pub radius: f64,
}

/// A layout that could not be sampled.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum LayoutError {
    #[error(
        "layout: '{name}': no valid pose in {tries} tries ({overlap} overlapped, {out_of_view} out of the camera's view, {unreachable} unreachable); widen its region or relax the checks"
    )]
    Exhausted {
        name: String,
        tries: usize,
        overlap: usize,
        out_of_view: usize,
        unreachable: usize,
    },
    #[error(
        "layout: '{name}': region x {x:?}, y {y:?}, yaw {yaw:?}: expected finite ranges with min ≤ max and a radius > 0"
    )]
    BadRequest {
        name: String,
        x: [f64; 2],
        y: [f64; 2],
        yaw: [f64; 2],
    },
}

/// Checks every candidate must pass (besides not overlapping the objects placed before it).
pub struct LayoutChecks<'a> {
    /// Clearance between footprints [m].
    pub clearance: f64,
    /// The object's centre (at `view_height` above the table) must project inside this
    /// camera's image, `view_margin` pixels from its border.
    pub camera: Option<&'a Camera>,
    pub view_height: f64,
    pub view_margin: f64,
    /// Task-specific reachability (e.g. IK of the grasp and place poses).
    pub reachable: &'a dyn Fn(&Placement) -> bool,
    /// Tries per object.
    pub max_tries: usize,
}

/// Whether a world point projects inside the camera's image with a margin [px].
pub fn in_view(camera: &Camera, p: &Point3<f64>, margin: f64) -> bool {
    let c = camera.world_t_camera.inverse_transform_point(p);
    let k = &camera.intrinsics;
    if c.z <= k.min_depth || c.z > k.max_depth {
        return false;
    }
    let u = k.fx * c.x / c.z + k.cx;
    let v = k.fy * c.y / c.z + k.cy;
    u >= margin && v >= margin && u <= k.width as f64 - margin && v <= k.height as f64 - margin
}

/// Whether the palm centre of `side` can reach `world_t_palm` (position within 2 mm,
/// orientation within 40 mrad), trying IK from the home pose and deterministic restarts. The
/// building block of task reachability checks (grasp and place poses).
pub fn palm_reachable(
    robot: &scenes::robot::RobotModel,
    side: scenes::description::Side,
    world_t_palm: &Isometry3<f64>,
) -> bool {
    use scenes::ik::{IkOptions, IkTarget, solve_multistart};
    let chain = robot.side(side);
    let target = IkTarget {
        link: chain.palm_center,
        link_t_frame: Isometry3::identity(),
        world_t_frame: *world_t_palm,
        rotation_weight: 0.2,
    };
    let opts = IkOptions {
        max_iterations: 200,
        position_tolerance: 2e-3,
        rotation_tolerance: 0.04,
        ..IkOptions::default()
    };
    solve_multistart(
        &robot.kinematics,
        &chain.arm_dofs,
        &robot.home_configuration(),
        &target,
        &opts,
        REACH_RESTARTS,
    )
    .is_ok()
}

/// IK restarts per reachability query.
const REACH_RESTARTS: usize = 20;

/// Places the requests in order (earlier ones are placed first and never moved), each by
/// rejection sampling. Deterministic for a given generator state.
pub fn sample_layout(
    requests: &[PlacementRequest],
    rng: &mut impl Rng,
    checks: &LayoutChecks,
) -> Result<Vec<Placement>, LayoutError> {
    sample_more(&[], requests, rng, checks)
}

/// [`sample_layout`] around `existing` placements (kept clear of, never moved); returns the
/// new placements only.
pub fn sample_more(
    existing: &[Placement],
    requests: &[PlacementRequest],
    rng: &mut impl Rng,
    checks: &LayoutChecks,
) -> Result<Vec<Placement>, LayoutError> {
    let mut placed: Vec<Placement> = existing.to_vec();
    for r in requests {
        let ok = |a: [f64; 2]| a.iter().all(|v| v.is_finite()) && a[0] <= a[1];
        if !(ok(r.x) && ok(r.y) && ok(r.yaw) && r.radius.is_finite() && r.radius > 0.0) {
            return Err(LayoutError::BadRequest {
                name: r.name.clone(),
                x: r.x,
                y: r.y,
                yaw: r.yaw,
            });
        }
        let (mut overlap, mut out_of_view, mut unreachable) = (0, 0, 0);
        let mut found = None;
        for _ in 0..checks.max_tries.max(1) {
            let x = r.x[0] + (r.x[1] - r.x[0]) * rng.random::<f64>();
            let y = r.y[0] + (r.y[1] - r.y[0]) * rng.random::<f64>();
            let yaw = r.yaw[0] + (r.yaw[1] - r.yaw[0]) * rng.random::<f64>();
            let cand = Placement {
                name: r.name.clone(),
                pose: Isometry3::new(Vector3::new(x, y, 0.0), Vector3::z() * yaw),
                radius: r.radius,
            };
            let c = cand.pose.translation.vector;
            if placed.iter().any(|p| {
                (p.pose.translation.vector - c).xy().norm() < p.radius + r.radius + checks.clearance
            }) {
                overlap += 1;
                continue;
            }
            if let Some(cam) = checks.camera
                && !in_view(
                    cam,
                    &Point3::new(c.x, c.y, checks.view_height),
                    checks.view_margin,
                )
            {
                out_of_view += 1;
                continue;
            }
            if !(checks.reachable)(&cand) {
                unreachable += 1;
                continue;
            }
            found = Some(cand);
            break;
        }
        match found {
            Some(p) => placed.push(p),
            None => {
                return Err(LayoutError::Exhausted {
                    name: r.name.clone(),
                    tries: checks.max_tries.max(1),
                    overlap,
                    out_of_view,
                    unreachable,
                });
            }
        }
    }
    Ok(placed.split_off(existing.len()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn req(name: &str, x: [f64; 2]) -> PlacementRequest {
        PlacementRequest {
            name: name.into(),
            radius: 0.05,
            x,
            y: [-0.3, 0.3],
            yaw: [-0.5, 0.5],
        }
    }

    fn checks<'a>(
        reach: &'a dyn Fn(&Placement) -> bool,
        cam: Option<&'a Camera>,
    ) -> LayoutChecks<'a> {
        LayoutChecks {
            clearance: 0.01,
            camera: cam,
            view_height: 0.03,
            view_margin: 4.0,
            reachable: reach,
            max_tries: 200,
        }
    }

    #[test]
    fn seeds_depend_on_task_and_trial_only_and_are_stable() {
        assert_eq!(trial_seed("fruit_place", 3), trial_seed("fruit_place", 3));
        assert_ne!(trial_seed("fruit_place", 3), trial_seed("fruit_place", 4));
        assert_ne!(trial_seed("fruit_place", 3), trial_seed("pour_water", 3));
        // A golden value (computed independently from the FNV-1a + SplitMix64 definition): the
        // seed, hence every committed layout, must not change with the Rust version or platform.
        assert_eq!(trial_seed("fruit_place", 0), 0xea55_3b84_627b_370f);
        let reach = |_: &Placement| true;
        let r = [req("a", [0.3, 0.6]), req("b", [0.3, 0.6])];
        let l1 = sample_layout(&r, &mut layout_rng("t", 1), &checks(&reach, None)).unwrap();
        let l2 = sample_layout(&r, &mut layout_rng("t", 1), &checks(&reach, None)).unwrap();
        let l3 = sample_layout(&r, &mut layout_rng("t", 2), &checks(&reach, None)).unwrap();
        assert_eq!(l1, l2, "same seed, same layout");
        assert_ne!(l1, l3, "different seed, different layout");
    }

    #[test]
    fn placements_respect_regions_clearance_view_and_reach() {
        let cam = Camera::head_mounted();
        let reach = |p: &Placement| p.pose.translation.y < 0.2;
        let r: Vec<_> = (0..5).map(|i| req(&format!("o{i}"), [0.3, 0.6])).collect();
        for trial in 0..20 {
            let l = sample_layout(&r, &mut layout_rng("t", trial), &checks(&reach, Some(&cam)))
                .unwrap();
            for (i, a) in l.iter().enumerate() {
                let t = a.pose.translation.vector;
                assert!((0.3..=0.6).contains(&t.x) && t.y < 0.2);
                assert!(in_view(&cam, &Point3::new(t.x, t.y, 0.03), 4.0));
                for b in &l[i + 1..] {
                    assert!((b.pose.translation.vector - t).xy().norm() >= 0.11 - 1e-12);
                }
            }
        }
    }

    #[test]
    fn reachability_uses_the_robot_model() {
        let r = scenes::robot::RobotModel::project_default();
        let home = r.home_configuration();
        let palm = r.link_pose(&home, r.right.palm_center);
        assert!(palm_reachable(&r, scenes::description::Side::Right, &palm));
        let far = Isometry3::from_parts(Vector3::new(1.5, -0.2, 0.1).into(), palm.rotation);
        assert!(!palm_reachable(&r, scenes::description::Side::Right, &far));
    }

    #[test]
    fn impossible_layouts_say_why() {
        let never = |_: &Placement| false;
        let e = sample_layout(
            &[req("mango", [0.3, 0.6])],
            &mut layout_rng("t", 0),
            &checks(&never, None),
        )
        .unwrap_err();
        assert_eq!(
            e,
            LayoutError::Exhausted {
                name: "mango".into(),
                tries: 200,
                overlap: 0,
                out_of_view: 0,
                unreachable: 200
            }
        );
        assert!(e.to_string().contains("'mango'") && e.to_string().contains("200 unreachable"));
        let always = |_: &Placement| true;
        // Two 10 cm discs cannot share a 5 cm square.
        let tight = [
            PlacementRequest {
                y: [0.0, 0.05],
                ..req("a", [0.4, 0.45])
            },
            PlacementRequest {
                y: [0.0, 0.05],
                ..req("b", [0.4, 0.45])
            },
        ];
        let e = sample_layout(&tight, &mut layout_rng("t", 0), &checks(&always, None)).unwrap_err();
        assert!(
            matches!(e, LayoutError::Exhausted { ref name, overlap: 200, .. } if name == "b"),
            "{e}"
        );
        let bad = PlacementRequest {
            x: [0.6, 0.3],
            ..req("c", [0.0, 0.0])
        };
        assert!(matches!(
            sample_layout(&[bad], &mut layout_rng("t", 0), &checks(&always, None)),
            Err(LayoutError::BadRequest { .. })
        ));
    }
}
