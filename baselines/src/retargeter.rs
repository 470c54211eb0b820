//! The [`Retargeter`] trait every method implements: what it says of itself (its id, its
//! label in the tables and the [`Switch`]es it declares), what it is given ([`MethodInput`]:
//! only observations, never the trial's world) and what it returns ([`MethodOutput`]: a robot
//! plan and the reference it was asked to follow, for the metrics). The registry is
//! [`crate::registry`].

use nalgebra::{Isometry3, Point3};
use scenes::robot::RobotModel;
use tasks::perception::{ObservedDemo, ObservedScene};

/// What a method sees: the observed demonstration, the observed trial scene, the robot model
/// and the control period its plan must use. Nothing here can reach the trial's true state.
/// (The run's switches are set on the method itself, [`Retargeter::set_switches`].)
pub struct MethodInput<'a> {
    pub demo: &'a ObservedDemo,
    pub scene: &'a ObservedScene,
    pub robot: &'a RobotModel,
    pub control_dt: f64,
}

impl<'a> MethodInput<'a> {
    /// What a method is given in a trial set up by [`tasks::fixture::TrialSetup`].
    pub fn of(setup: &'a tasks::fixture::TrialSetup) -> Self {
        Self {
            demo: &setup.demo,
            scene: &setup.observed,
            robot: &setup.robot,
            control_dt: setup.control_dt(),
        }
    }
}

/// The reference a method was asked to follow, one sample per demonstration frame it used:
/// the wrist (hand-base) poses and the arm keypoints (shoulder, elbow, wrist) in the robot's
/// world frame, per side `[left, right]`. The arm metrics (MPJPE, quaternion, Fréchet) compare
/// the executed robot against this; the hand metric (geometric consistency) compares the
/// robot's contacts at `times[k]` with the human's at demonstration frame `demo_frames[k]`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Reference {
    /// Plan time of each sample [s]: time since the plan's first tick at which the robot is
    /// meant to be at this sample (a method that retimes the demonstration says so here; a
    /// sample of a frame the plan does not follow, such as ObjRetarget's resting frames before
    /// its join frame, is placed where the plan takes up the demonstration, so the metrics
    /// count the robot's distance from it there).
    pub times: Vec<f64>,
    /// The demonstration frame index each sample follows (non-decreasing).
    pub demo_frames: Vec<usize>,
    pub wrists: [Vec<Isometry3<f64>>; 2],
    pub arm_keypoints: [Vec<[Point3<f64>; 3]>; 2],
}

impl Reference {
    /// Checks the lengths agree and times/frames never go backwards (what the metrics assume).
    pub fn validate(&self) -> Result<(), String> {
        let n = self.times.len();
        if self.demo_frames.len() != n
            || self.wrists.iter().any(|w| w.len() != n)
            || self.arm_keypoints.iter().any(|a| a.len() != n)
        {
            return Err(format!(
                "reference lengths differ: {n} times, {} demo frames, wrists {}/{}, arm keypoints {}/{}",
                self.demo_frames.len(),
                self.wrists[0].len(),
                self.wrists[1].len(),
                self.arm_keypoints[0].len(),
                self.arm_keypoints[1].len()
            ));
        }
        if self.times.iter().any(|t| !t.is_finite())
            || self.times.windows(2).any(|w| w[1] < w[0])
            || self.demo_frames.windows(2).any(|w| w[1] < w[0])
        {
            return Err("reference times or demo frames go backwards".into());
        }
        Ok(())
    }
}

/// A method's result.
#[derive(Debug, Clone, PartialEq)]
pub struct MethodOutput {
    pub plan: scenes::executor::RobotPlan,
    pub reference: Reference,
    /// The largest residuals of the method's arm IK over the plan's hand targets, for a
    /// method that reports them (`trials.csv` `ik_position_m`, `ik_rotation_rad`).
    pub ik: Option<crate::priority_ik::IkResidual>,
}

/// A plan of two phases, as `direct` and ObjRetarget play theirs: `approach` from tick 0 (home
/// to where the method takes up the demonstration) and `follow` from `approach_ticks` on.
pub fn approach_and_follow(
    control_dt: f64,
    targets: Vec<Vec<f64>>,
    approach_ticks: usize,
    grasps: Vec<scenes::executor::Grasp>,
) -> scenes::executor::RobotPlan {
    use scenes::executor::Phase;
    scenes::executor::RobotPlan {
        grasps,
        control_dt,
        targets,
        phases: vec![
            Phase {
                name: "approach".into(),
                start_tick: 0,
            },
            Phase {
                name: "follow".into(),
                start_tick: approach_ticks,
            },
        ],
    }
}

/// Why a method produced no plan (a labelled trial outcome, not a harness error). The
/// harness writes it to `trials.csv` `plan_error` after the method's id ("okami: …"), so a
/// method's errors do not name it themselves.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MethodError {
    #[error("inverse kinematics failed at demo frame {frame} ({side:?} arm): {detail}")]
    Ik {
        frame: usize,
        side: scenes::description::Side,
        detail: String,
    },
    #[error("the observation has no {what}")]
    Missing { what: String },
    /// The demo and scene clouds of an object could not be registered (ORION's "missed
    /// tracking").
    #[error("registration of '{object}' failed: {detail}")]
    Registration { object: String, detail: String },
    #[error("invalid reference: {detail}")]
    Reference { detail: String },
}

/// A switch a method declares for `objr run --ablate`: its id and what turning it on takes
/// out of the method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Switch {
    pub id: &'static str,
    pub what: &'static str,
}

/// The ids of these switches, in order.
pub fn switch_ids(switches: &[Switch]) -> Vec<&'static str> {
    switches.iter().map(|s| s.id).collect()
}

/// A retargeting method. Its configuration lives on the value: the registry makes a fresh
/// one, the harness sets the run's switches on it once ([`set_switches`](Self::set_switches)),
/// then asks it for plans.
pub trait Retargeter: Send + Sync {
    /// Its id in the CLI and `trials.csv`.
    fn id(&self) -> &'static str;
    /// Its name in the tables and reports (default: its id).
    fn label(&self) -> &'static str {
        self.id()
    }
    /// The switches it declares for `--ablate` (default: none).
    fn switches(&self) -> &'static [Switch] {
        &[]
    }
    /// Sets the switches of the run's variant: each is one of [`switches`](Self::switches)
    /// (the harness checks that before), sorted; none is the full method. Called once, before
    /// any plan. The default accepts no switch.
    fn set_switches(&mut self, switches: &[&str]) -> Result<(), String> {
        match switches.first() {
            None => Ok(()),
            Some(s) => Err(format!("{} declares no switch '{s}'", self.id())),
        }
    }
    /// Turns the observations into a robot plan.
    fn plan(&self, input: &MethodInput) -> Result<MethodOutput, MethodError>;
}
