//! What a method hands the executor: a [`RobotPlan`] (joint targets at the control rate and
//! its named [`Phase`]s), and the [`PlanError`] of a plan or option the executor refuses.
//! These sit below the world, which checks targets against its robot; playing a plan is
//! [`crate::executor`]'s.

use serde::{Deserialize, Serialize};

/// A named segment of a plan (reach, grasp, lift, …) starting at a control tick.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Phase {
    pub name: String,
    pub start_tick: usize,
}

/// A grasp the plan makes: from `start_tick` (where the hand begins to close on the object)
/// to `end_tick` (where it begins to open), `side`'s hand holds an object. The execution
/// layer's grasp closure ([`crate::executor::ExecOptions::grasp_closure`]) closes that hand
/// with a force limit in this window, so the plan need not name the angles at which the
/// fingers meet the object.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Grasp {
    pub side: crate::description::Side,
    pub start_tick: usize,
    pub end_tick: usize,
}

/// What a method returns: joint targets (one configuration vector per control tick, in the
/// robot model's configuration order), the phases it planned and the grasps it makes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotPlan {
    /// Time between consecutive targets [s].
    pub control_dt: f64,
    pub targets: Vec<Vec<f64>>,
    pub phases: Vec<Phase>,
    /// The grasps, in any order (none: the plan's finger angles are played as they are).
    #[serde(default)]
    pub grasps: Vec<Grasp>,
}

/// A plan the executor refuses to play.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PlanError {
    #[error("plan: control_dt {got} s: expected the world's control period {expected} s")]
    ControlDt { got: f64, expected: f64 },
    #[error("plan: tick {tick}: expected {expected} joint targets, got {got}")]
    Width {
        tick: usize,
        expected: usize,
        got: usize,
    },
    #[error("plan: tick {tick}, joint '{joint}': target {value} is not a finite number")]
    NonFinite {
        tick: usize,
        joint: String,
        value: f64,
    },
    #[error("plan: has no targets")]
    Empty,
    #[error(
        "plan: grasp {index}: ticks {start}..{end}: expected start < end <= {len} (the plan's ticks)"
    )]
    Grasp {
        index: usize,
        start: usize,
        end: usize,
        len: usize,
    },
    #[error("executor options: field '{field}' = {value}: expected {expected}")]
    Options {
        field: &'static str,
        value: String,
        expected: &'static str,
    },
}

impl RobotPlan {
    /// Duration [s].
    pub fn duration(&self) -> f64 {
        self.targets.len() as f64 * self.control_dt
    }
}
