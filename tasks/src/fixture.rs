//! One trial set up the way `objr run` sets it up, for tests and examples: the project's
//! robot, a demonstrator's demonstration of the task (demo seed 0), the trial's layout and
//! world, and what the perception model lets a method see of both. The harness's own trial
//! (`harness::trial::plan_trial`) makes the same calls with the same seeds, so a method given
//! [`TrialSetup::demo`] and [`TrialSetup::observed`] plans what it plans in that trial.

use crate::demo::HumanDemo;
use crate::demonstrator::Demonstrator;
use crate::perception::{
    ObservedDemo, ObservedScene, PerceptionConfig, observe_demo, observe_scene,
};
use crate::task::{Layout, Task, TaskScene};
use scenes::config::PhysicsConfig;
use scenes::robot::RobotModel;
use std::sync::Arc;

/// Why a trial could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum FixtureError {
    #[error("unknown task '{0}'")]
    Task(String),
    #[error(transparent)]
    Demonstrator(#[from] crate::demonstrator::DemonstratorError),
    #[error(transparent)]
    Demo(#[from] crate::demo::DemoError),
    #[error(transparent)]
    Layout(#[from] crate::layout::LayoutError),
    #[error(transparent)]
    World(#[from] scenes::world::WorldError),
}

/// A trial, built and observed.
pub struct TrialSetup {
    pub task: Box<dyn Task>,
    pub robot: Arc<RobotModel>,
    pub physics: PhysicsConfig,
    /// The demonstrator's demonstration (demo seed 0, in its own demo layout).
    pub human: HumanDemo,
    pub layout: Layout,
    /// The trial's world at its layout, before anything has moved.
    pub scene: TaskScene,
    /// What a method sees of the demonstration.
    pub demo: ObservedDemo,
    /// What a method sees of the trial scene.
    pub observed: ObservedScene,
}

impl TrialSetup {
    /// Trial `trial` of `task` with demonstrator 1, seen through `perception`.
    pub fn new(
        task: &str,
        trial: u64,
        perception: &PerceptionConfig,
    ) -> Result<Self, FixtureError> {
        Self::with_demonstrator(task, "1", trial, perception)
    }

    /// Trial `trial` of `task` with `demonstrator` (a built-in id or a profile path).
    pub fn with_demonstrator(
        task: &str,
        demonstrator: &str,
        trial: u64,
        perception: &PerceptionConfig,
    ) -> Result<Self, FixtureError> {
        let task = crate::registry::by_id(task).ok_or_else(|| FixtureError::Task(task.into()))?;
        let d = Demonstrator::load(demonstrator)?;
        let human = crate::demo::synthesize(task.as_ref(), &d, 0)?;
        Self::with_demo(task, human, trial, perception)
    }

    /// Trial `trial` of `task` with a demonstration already made (or read from a demo file).
    pub fn with_demo(
        task: Box<dyn Task>,
        human: HumanDemo,
        trial: u64,
        perception: &PerceptionConfig,
    ) -> Result<Self, FixtureError> {
        let robot = Arc::new(RobotModel::project_default());
        let physics = PhysicsConfig::default();
        let layout = task.sample_layout(&robot, trial)?;
        let scene = task.build(robot.clone(), physics.clone(), &layout)?;
        let demo = observe_demo(&human, trial, perception);
        let observed = observe_scene(task.as_ref(), &scene, &human.demonstrator.id, perception);
        Ok(Self {
            task,
            robot,
            physics,
            human,
            layout,
            scene,
            demo,
            observed,
        })
    }

    /// The same trial's world built again, for playing a plan in a fresh scene.
    pub fn rebuild(&self) -> Result<TaskScene, FixtureError> {
        Ok(self
            .task
            .build(self.robot.clone(), self.physics.clone(), &self.layout)?)
    }

    /// The control period a plan must use [s].
    pub fn control_dt(&self) -> f64 {
        self.physics.control_dt()
    }
}
