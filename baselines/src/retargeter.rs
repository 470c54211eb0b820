//! The [`Retargeter`] trait every method implements, what it is given ([`MethodInput`]: only
//! observations, never the trial's world) and what it returns ([`MethodOutput`]: a robot plan
//! and the reference it was asked to follow, for the metrics), and the method registry.

use nalgebra::{Isometry3, Point3};
use scenes::robot::RobotModel;
use tasks::perception::{ObservedDemo, ObservedScene};

/// What a method sees: the observed demonstration, the observed trial scene, the robot model
/// and the control period its plan must use. Nothing here can reach the trial's true state.
pub struct MethodInput<'a> {
    pub demo: &'a ObservedDemo,
    pub scene: &'a ObservedScene,
    pub robot: &'a RobotModel,
    pub control_dt: f64,
    /// Ablation switches the run asked for (ids as in the CLI); methods ignore unknown ones
    /// only if they document it.
    pub ablations: &'a [String],
}

/// The reference a method was asked to follow, sampled at the demonstration's frames: the
/// wrist (hand-base) poses and the arm keypoints (shoulder, elbow, wrist) mapped into the
/// robot's frame, per side `[left, right]`. The arm metrics (MPJPE, quaternion, Fréchet) compare
/// the robot against this.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Reference {
    pub times: Vec<f64>,
    pub wrists: [Vec<Isometry3<f64>>; 2],
    pub arm_keypoints: [Vec<[Point3<f64>; 3]>; 2],
}

/// A method's result.
#[derive(Debug, Clone, PartialEq)]
pub struct MethodOutput {
    pub plan: scenes::executor::RobotPlan,
    pub reference: Reference,
}

/// Why a method produced no plan (a labelled trial outcome, not a harness error).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MethodError {
    #[error("{method}: inverse kinematics failed at demo frame {frame} ({side:?} arm): {detail}")]
    Ik {
        method: &'static str,
        frame: usize,
        side: scenes::description::Side,
        detail: String,
    },
    #[error("{method}: the observation has no {what}")]
    Missing { method: &'static str, what: String },
}

/// A retargeting method.
pub trait Retargeter: Send + Sync {
    /// Its id in the CLI and `trials.csv`.
    fn id(&self) -> &'static str;
    /// The ablation switches it understands.
    fn ablations(&self) -> &'static [&'static str] {
        &[]
    }
    /// Turns the observations into a robot plan.
    fn plan(&self, input: &MethodInput) -> Result<MethodOutput, MethodError>;
}

/// Every registered method (add yours here).
pub fn all() -> Vec<Box<dyn Retargeter>> {
    vec![Box::new(crate::direct::Direct)]
}

pub fn ids() -> Vec<&'static str> {
    all().iter().map(|m| m.id()).collect()
}

pub fn by_id(id: &str) -> Option<Box<dyn Retargeter>> {
    all().into_iter().find(|m| m.id() == id)
}
