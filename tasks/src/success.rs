//! Staged success: the physical predicates tasks are judged by, on the final simulated state
//! after a settle time, and the failure labels a trial can end with.

use nalgebra::{Isometry3, Vector3};
use scenes::executor::Frame;
use scenes::library::Cavity;
use serde::{Deserialize, Serialize};

/// Why a trial failed (the first failing stage decides).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FailureLabel {
    /// The object was lifted, then fell before reaching its target.
    Dropped,
    /// The object was never lifted off its start.
    MissedGrasp,
    /// The object came to rest, but not in its target region.
    WrongRegion,
    /// Too little water reached the container.
    Spilled,
    /// The drawer stayed open.
    NotClosed,
    /// The object is still held (not released) or the plan ran out before the task was done.
    Timeout,
    /// The physics health monitor stopped the episode.
    PhysicsInvalid,
    /// The method produced no plan (e.g. its inverse kinematics failed); nothing was played.
    PlanFailed,
}

impl FailureLabel {
    /// The label as written in `trials.csv`.
    pub fn as_str(self) -> &'static str {
        match self {
            FailureLabel::Dropped => "dropped",
            FailureLabel::MissedGrasp => "missed_grasp",
            FailureLabel::WrongRegion => "wrong_region",
            FailureLabel::Spilled => "spilled",
            FailureLabel::NotClosed => "not_closed",
            FailureLabel::Timeout => "timeout",
            FailureLabel::PhysicsInvalid => "physics_invalid",
            FailureLabel::PlanFailed => "plan_failed",
        }
    }
}

/// One stage's result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stage {
    pub name: String,
    pub success: bool,
}

/// A trial's outcome: every stage, overall success, and the failure label if any.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    pub stages: Vec<Stage>,
    pub success: bool,
    pub failure: Option<FailureLabel>,
}

impl Outcome {
    /// Builds an outcome from stages in order; `label_for` names the failure of the first
    /// failing stage.
    pub fn from_stages(stages: Vec<Stage>, label_for: impl Fn(usize) -> FailureLabel) -> Self {
        let first_fail = stages.iter().position(|s| !s.success);
        Self {
            success: first_fail.is_none(),
            failure: first_fail.map(label_for),
            stages,
        }
    }

    /// The outcome of an episode the health monitor stopped: every stage failed.
    pub fn physics_invalid(stage_names: &[&str]) -> Self {
        Self::all_failed(stage_names, FailureLabel::PhysicsInvalid)
    }

    /// Every stage failed with `label` (nothing judged: no plan, or invalid physics).
    pub fn all_failed(stage_names: &[&str], label: FailureLabel) -> Self {
        Self {
            stages: stage_names
                .iter()
                .map(|n| Stage {
                    name: n.to_string(),
                    success: false,
                })
                .collect(),
            success: false,
            failure: Some(label),
        }
    }
}

/// Whether `point` (world) lies in `cavity` of a container at `container_pose`.
pub fn in_cavity(
    container_pose: &Isometry3<f64>,
    cavity: &Cavity,
    point: &Vector3<f64>,
    above_rim: f64,
) -> bool {
    cavity.contains(
        &container_pose
            .inverse_transform_point(&(*point).into())
            .coords,
        above_rim,
    )
}

/// Whether no robot link touches `object` in this recorded frame.
pub fn released(frame: &Frame, object: usize) -> bool {
    frame.contacts.iter().all(|c| c.object != object)
}

/// Tilt of a pose's z axis from the world's vertical [rad].
pub fn tilt(pose: &Isometry3<f64>) -> f64 {
    (pose.rotation * Vector3::z()).angle(&Vector3::z())
}

/// Fraction of `points` inside the cavity.
pub fn fraction_in_cavity(
    container_pose: &Isometry3<f64>,
    cavity: &Cavity,
    points: &[Vector3<f64>],
    above_rim: f64,
) -> f64 {
    if points.is_empty() {
        return 0.0;
    }
    points
        .iter()
        .filter(|p| in_cavity(container_pose, cavity, p, above_rim))
        .count() as f64
        / points.len() as f64
}

/// An object counts as lifted once it rose this much above its start [m].
pub const LIFTED: f64 = 0.02;
/// A lifted object that last left the hand farther than this from its target (horizontally)
/// was dropped; nearer, it was put in the wrong place [m].
pub const DROP_DISTANCE: f64 = 0.08;
/// Largest speed between the last two recorded frames for an object at rest [m/s].
pub const REST_SPEED: f64 = 0.02;

/// The failure label of a placement stage that failed, for `object` meant to end at `target`.
pub fn placement_failure(frames: &[Frame], object: usize, target: &Vector3<f64>) -> FailureLabel {
    let Some(last) = frames.last() else {
        return FailureLabel::Timeout;
    };
    if max_rise(frames, object) < LIFTED {
        return FailureLabel::MissedGrasp;
    }
    if !released(last, object) {
        return FailureLabel::Timeout;
    }
    let left_hand_at = frames
        .iter()
        .rev()
        .find(|f| !released(f, object))
        .map(|f| f.objects[object].translation.vector);
    match left_hand_at {
        Some(p) if (p - target).xy().norm() <= DROP_DISTANCE => FailureLabel::WrongRegion,
        _ => FailureLabel::Dropped,
    }
}

/// Whether `object` moved slower than [`REST_SPEED`] between the last two frames.
pub fn at_rest(frames: &[Frame], object: usize) -> bool {
    match frames {
        [.., a, b] => {
            let dt = (b.time - a.time).max(1e-9);
            (b.objects[object].translation.vector - a.objects[object].translation.vector).norm()
                / dt
                < REST_SPEED
        }
        _ => true,
    }
}

/// Largest height an object reached above its start over an episode [m] (lifted or not).
pub fn max_rise(frames: &[Frame], object: usize) -> f64 {
    let Some(z0) = frames.first().map(|f| f.objects[object].translation.z) else {
        return 0.0;
    };
    frames
        .iter()
        .map(|f| f.objects[object].translation.z - z0)
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenes::executor::LinkContact;
    use scenes::library::{CONTAINER_CAVITY, FRUIT_BASKET_CAVITY};

    fn frame(objects: Vec<Isometry3<f64>>, contacts: Vec<LinkContact>) -> Frame {
        Frame {
            time: 0.0,
            plan_time: 0.0,
            commanded: vec![],
            measured: vec![],
            links: vec![],
            objects,
            object_joints: vec![],
            hand_force: vec![],
            contacts,
        }
    }

    #[test]
    fn cavity_predicates_follow_the_container_pose() {
        let basket = Isometry3::new(Vector3::new(0.5, -0.2, 0.0), Vector3::z() * 0.7);
        // A mango centre 3 cm above the floor, inside; the same point 15 cm away, outside.
        let inside = basket * nalgebra::Point3::new(0.05, 0.02, 0.03);
        assert!(in_cavity(
            &basket,
            &FRUIT_BASKET_CAVITY,
            &inside.coords,
            0.0
        ));
        let outside = inside.coords + Vector3::new(0.15, 0.0, 0.0);
        assert!(!in_cavity(&basket, &FRUIT_BASKET_CAVITY, &outside, 0.0));
        let cup = Isometry3::translation(0.4, 0.1, 0.0);
        let water: Vec<Vector3<f64>> = (0..10)
            .map(|i| Vector3::new(0.4 + if i < 7 { 0.0 } else { 0.2 }, 0.1, 0.02))
            .collect();
        assert!((fraction_in_cavity(&cup, &CONTAINER_CAVITY, &water, 0.0) - 0.7).abs() < 1e-12);
    }

    #[test]
    fn release_tilt_and_rise() {
        let held = LinkContact {
            link: 3,
            object: 1,
            point: Vector3::zeros(),
            penetration: 0.0,
            normal_impulse: 0.01,
        };
        let f = frame(
            vec![Isometry3::identity(), Isometry3::identity()],
            vec![held],
        );
        assert!(!released(&f, 1) && released(&f, 0));
        assert!((tilt(&Isometry3::rotation(Vector3::x() * 0.3)) - 0.3).abs() < 1e-12);
        let frames = vec![
            frame(vec![Isometry3::translation(0.0, 0.0, 0.05)], vec![]),
            frame(vec![Isometry3::translation(0.0, 0.0, 0.20)], vec![]),
            frame(vec![Isometry3::translation(0.0, 0.0, 0.01)], vec![]),
        ];
        assert!((max_rise(&frames, 0) - 0.15).abs() < 1e-12);
    }

    #[test]
    fn outcome_labels_the_first_failing_stage() {
        let stages = vec![
            Stage {
                name: "box in drawer".into(),
                success: true,
            },
            Stage {
                name: "drawer closed".into(),
                success: false,
            },
        ];
        let o = Outcome::from_stages(stages, |i| {
            if i == 0 {
                FailureLabel::WrongRegion
            } else {
                FailureLabel::NotClosed
            }
        });
        assert!(!o.success);
        assert_eq!(o.failure, Some(FailureLabel::NotClosed));
        assert_eq!(o.failure.unwrap().as_str(), "not_closed");
        let ok = Outcome::from_stages(
            vec![Stage {
                name: "a".into(),
                success: true,
            }],
            |_| FailureLabel::Timeout,
        );
        assert!(ok.success && ok.failure.is_none());
        let bad = Outcome::physics_invalid(&["a", "b"]);
        assert!(!bad.success && bad.stages.iter().all(|s| !s.success));
    }
}
