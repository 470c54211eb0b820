//! The steps a task is made of, in terms of its objects ([`Step`]): what a human demonstrator
//! does and what the privileged oracle reproduces. Below both the tasks (`crate::task`, which
//! re-exports it) and the oracle (`crate::oracle`), so neither imports the other for it.

use nalgebra::{Isometry3, Point3, Vector3};
use scenes::description::Side;

/// One step of a task, in terms of its objects: what a human demonstrator does and what the
/// oracle reproduces. Poses are world poses of the object's frame at the end of the step.
#[derive(Debug, Clone, PartialEq)]
pub enum Step {
    /// Reach for the object with this hand and grasp it.
    Grasp { hand: Side, object: String },
    /// Lift the held object by `lift` [m], carry it and lower it to `to`, or anywhere within
    /// `slack` [m] of it horizontally (the room the target region leaves).
    Carry {
        hand: Side,
        object: String,
        to: Isometry3<f64>,
        lift: f64,
        slack: f64,
    },
    /// Pour from the held object: bring it upright to where rolling the wrist by `angle`
    /// [rad] puts its `mouth` (a point in the object's frame) at `over` (world), roll, hold
    /// for `hold` [s] and roll back upright.
    Pour {
        hand: Side,
        object: String,
        mouth: Vector3<f64>,
        over: Point3<f64>,
        angle: f64,
        hold: f64,
    },
    /// Open the hand and withdraw it.
    Release { hand: Side, object: String },
    /// Push the object from `contact` (world point on its surface) along `direction` (unit,
    /// horizontal) by `distance` [m] (the oracle pushes with the front of its fist).
    Push {
        hand: Side,
        object: String,
        contact: Point3<f64>,
        direction: Vector3<f64>,
        distance: f64,
    },
    /// Steps done by the two hands at the same time.
    Together(Vec<Step>),
}
