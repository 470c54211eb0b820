//! Building joint-target plans from Cartesian waypoints: minimum-jerk palm motions solved with
//! per-tick IK, hand posture blends, holds and named phases. Used by the privileged oracle and
//! by tests; methods may use it too.

use crate::description::Side;
use crate::executor::{Phase, RobotPlan};
use crate::ik::{self, IkOptions, IkTarget};
use crate::robot::RobotModel;
use nalgebra::{Isometry3, Translation3};

/// Minimum-jerk time scaling s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ on τ ∈ [0, 1].
pub fn min_jerk(tau: f64) -> f64 {
    let t = tau.clamp(0.0, 1.0);
    t * t * t * (10.0 - 15.0 * t + 6.0 * t * t)
}

/// A waypoint the IK could not reach.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error(
    "plan builder: {side:?} arm cannot reach segment '{segment}' at tick {tick}: position error {position_error:.4} m, rotation error {rotation_error:.4} rad"
)]
pub struct ReachError {
    pub side: Side,
    pub segment: String,
    pub tick: usize,
    pub position_error: f64,
    pub rotation_error: f64,
}

/// IK restarts tried by joint-space moves.
const RESTARTS: usize = 40;

/// Accumulates a plan tick by tick from the robot's current configuration.
#[derive(Debug, Clone)]
pub struct PlanBuilder<'a> {
    robot: &'a RobotModel,
    control_dt: f64,
    q: Vec<f64>,
    targets: Vec<Vec<f64>>,
    phases: Vec<Phase>,
    /// Weight of orientation in the IK residual [m/rad].
    pub rotation_weight: f64,
    /// Position tolerance under which an IK result is accepted [m].
    pub reach_tolerance: f64,
    /// If set, joint-space moves pick the IK solution farthest from the joint limits (up to
    /// this margin [rad]) instead of the one closest to the current configuration.
    pub prefer_margin: Option<f64>,
    /// Joint-space moves are stretched in time so no joint's peak speed exceeds this [rad/s]
    /// (minimum-jerk peak = 1.875 · Δq / T).
    pub max_joint_speed: f64,
}

impl<'a> PlanBuilder<'a> {
    pub fn new(robot: &'a RobotModel, control_dt: f64, q0: &[f64]) -> Self {
        Self {
            robot,
            control_dt,
            q: q0.to_vec(),
            targets: vec![],
            phases: vec![],
            rotation_weight: 0.2,
            reach_tolerance: 2e-3,
            prefer_margin: None,
            max_joint_speed: f64::INFINITY,
        }
    }

    /// The configuration at the end of the plan so far.
    pub fn configuration(&self) -> &[f64] {
        &self.q
    }

    /// Time between consecutive targets [s].
    pub fn control_dt(&self) -> f64 {
        self.control_dt
    }

    /// The targets planned so far, one configuration per control tick.
    pub fn targets(&self) -> &[Vec<f64>] {
        &self.targets
    }

    /// World pose of a link at the end of the plan so far.
    pub fn link_pose(&self, link: usize) -> Isometry3<f64> {
        self.robot.kinematics.fk(&self.q)[link]
    }

    /// Starts a named phase at the next tick.
    pub fn phase(&mut self, name: &str) -> &mut Self {
        self.phases.push(Phase {
            name: name.to_string(),
            start_tick: self.targets.len(),
        });
        self
    }

    fn ticks(&self, duration: f64) -> usize {
        (duration / self.control_dt).round().max(1.0) as usize
    }

    fn reach_error(&self, side: Side, segment: &str, sol: &ik::IkSolution) -> ReachError {
        ReachError {
            side,
            segment: segment.to_string(),
            tick: self.targets.len(),
            position_error: sol.position_error,
            rotation_error: sol.rotation_error,
        }
    }

    /// IK settings for the goal of a joint-space move: converged within the reach tolerance
    /// (capped at 2 mm, 0.02 rad: a grasp goal must be accurate).
    fn goal_options(&self) -> IkOptions {
        IkOptions {
            max_iterations: 300,
            position_tolerance: self.reach_tolerance.min(2e-3),
            rotation_tolerance: (10.0 * self.reach_tolerance).min(0.02),
            ..IkOptions::default()
        }
    }

    /// Holds the current targets for `duration` seconds.
    pub fn hold(&mut self, duration: f64) -> &mut Self {
        for _ in 0..self.ticks(duration) {
            self.targets.push(self.q.clone());
        }
        self
    }

    /// Moves `link_t_frame` of `link` (on arm `side`) to `goal` along a straight line with a
    /// minimum-jerk profile (orientation slerped), solving IK each tick; the hand holds.
    pub fn move_frame(
        &mut self,
        side: Side,
        link: usize,
        link_t_frame: Isometry3<f64>,
        goal: Isometry3<f64>,
        duration: f64,
        segment: &str,
    ) -> Result<&mut Self, ReachError> {
        let kin = &self.robot.kinematics;
        let arm = self.robot.side(side).arm_dofs.clone();
        let start = kin.fk(&self.q)[link] * link_t_frame;
        let n = self.ticks(duration);
        let opts = IkOptions::default();
        for k in 1..=n {
            let s = min_jerk(k as f64 / n as f64);
            let p = start.translation.vector.lerp(&goal.translation.vector, s);
            let r = start.rotation.slerp(&goal.rotation, s);
            let target = IkTarget {
                link,
                link_t_frame,
                world_t_frame: Isometry3::from_parts(Translation3::from(p), r),
                rotation_weight: self.rotation_weight,
            };
            let sol = ik::solve(kin, &arm, &self.q, &self.q, &target, &opts);
            if sol.position_error > self.reach_tolerance
                || sol.rotation_error > 20.0 * self.reach_tolerance
            {
                return Err(self.reach_error(side, segment, &sol));
            }
            self.q = sol.q;
            self.targets.push(self.q.clone());
        }
        Ok(self)
    }

    /// Moves `link_t_frame` of `link` to `goal` by a minimum-jerk motion in joint space (for
    /// free-space moves): IK from the current configuration and from deterministic restarts,
    /// keeping the converged solution closest to the current arm configuration.
    pub fn move_frame_joint_space(
        &mut self,
        side: Side,
        link: usize,
        link_t_frame: Isometry3<f64>,
        goal: Isometry3<f64>,
        duration: f64,
        segment: &str,
    ) -> Result<&mut Self, ReachError> {
        let kin = &self.robot.kinematics;
        let arm = self.robot.side(side).arm_dofs.clone();
        let target = IkTarget {
            link,
            link_t_frame,
            world_t_frame: goal,
            rotation_weight: self.rotation_weight,
        };
        let opts = self.goal_options();
        let solved = match self.prefer_margin {
            Some(m) => {
                ik::solve_multistart_with_margin(kin, &arm, &self.q, &target, &opts, RESTARTS, m)
            }
            None => ik::solve_multistart(kin, &arm, &self.q, &target, &opts, RESTARTS),
        };
        let q_goal = match solved {
            Ok(sol) => sol.q,
            Err(miss) => return Err(self.reach_error(side, segment, &miss)),
        };
        Ok(self.move_joints(&arm, &q_goal, duration))
    }

    /// [`Self::move_frame_joint_space`] for the palm centre.
    pub fn move_palm_joint_space(
        &mut self,
        side: Side,
        goal: Isometry3<f64>,
        duration: f64,
        segment: &str,
    ) -> Result<&mut Self, ReachError> {
        let link = self.robot.side(side).palm_center;
        self.move_frame_joint_space(side, link, Isometry3::identity(), goal, duration, segment)
    }

    /// Moves the palm centre of `side` to `goal`.
    pub fn move_palm(
        &mut self,
        side: Side,
        goal: Isometry3<f64>,
        duration: f64,
        segment: &str,
    ) -> Result<&mut Self, ReachError> {
        let link = self.robot.side(side).palm_center;
        self.move_frame(side, link, Isometry3::identity(), goal, duration, segment)
    }

    /// Moves the configuration indices `dofs` to their values in `goal` (a full configuration)
    /// with a minimum-jerk profile in joint space.
    pub fn move_joints(&mut self, dofs: &[usize], goal: &[f64], duration: f64) -> &mut Self {
        let start = self.q.clone();
        let span = dofs
            .iter()
            .map(|&d| (goal[d] - start[d]).abs())
            .fold(0.0, f64::max);
        let n = self.ticks(duration.max(1.875 * span / self.max_joint_speed));
        for k in 1..=n {
            let s = min_jerk(k as f64 / n as f64);
            for &d in dofs {
                self.q[d] = start[d] + (goal[d] - start[d]) * s;
            }
            self.targets.push(self.q.clone());
        }
        self
    }

    /// Moves the palm centres of several arms at once, each along its straight minimum-jerk
    /// path to its goal (bimanual motions), solving IK per arm each tick.
    pub fn move_palms(
        &mut self,
        goals: &[(Side, Isometry3<f64>)],
        duration: f64,
        segment: &str,
    ) -> Result<&mut Self, ReachError> {
        let kin = &self.robot.kinematics;
        let fk = kin.fk(&self.q);
        let starts: Vec<Isometry3<f64>> = goals
            .iter()
            .map(|(s, _)| fk[self.robot.side(*s).palm_center])
            .collect();
        let n = self.ticks(duration);
        let opts = IkOptions::default();
        for k in 1..=n {
            let s = min_jerk(k as f64 / n as f64);
            for ((side, goal), start) in goals.iter().zip(&starts) {
                let c = self.robot.side(*side);
                let p = start.translation.vector.lerp(&goal.translation.vector, s);
                let r = start.rotation.slerp(&goal.rotation, s);
                let target = IkTarget {
                    link: c.palm_center,
                    link_t_frame: Isometry3::identity(),
                    world_t_frame: Isometry3::from_parts(Translation3::from(p), r),
                    rotation_weight: self.rotation_weight,
                };
                let sol = ik::solve(kin, &c.arm_dofs, &self.q, &self.q, &target, &opts);
                if sol.position_error > self.reach_tolerance
                    || sol.rotation_error > 20.0 * self.reach_tolerance
                {
                    return Err(self.reach_error(*side, segment, &sol));
                }
                self.q = sol.q;
            }
            self.targets.push(self.q.clone());
        }
        Ok(self)
    }

    /// Moves the palm centres of several arms at once by a joint-space minimum-jerk motion
    /// (free space): each arm's goal by multistart IK, closest to its current configuration.
    pub fn move_palms_joint_space(
        &mut self,
        goals: &[(Side, Isometry3<f64>)],
        duration: f64,
        segment: &str,
    ) -> Result<&mut Self, ReachError> {
        let kin = &self.robot.kinematics;
        let opts = self.goal_options();
        let mut goal_q = self.q.clone();
        let mut dofs = vec![];
        for (side, goal) in goals {
            let c = self.robot.side(*side);
            let target = IkTarget {
                link: c.palm_center,
                link_t_frame: Isometry3::identity(),
                world_t_frame: *goal,
                rotation_weight: self.rotation_weight,
            };
            let solved = match self.prefer_margin {
                Some(m) => ik::solve_multistart_with_margin(
                    kin,
                    &c.arm_dofs,
                    &self.q,
                    &target,
                    &opts,
                    RESTARTS,
                    m,
                ),
                None => ik::solve_multistart(kin, &c.arm_dofs, &self.q, &target, &opts, RESTARTS),
            };
            match solved {
                Ok(sol) => {
                    for &d in &c.arm_dofs {
                        goal_q[d] = sol.q[d];
                    }
                    dofs.extend(c.arm_dofs.iter().copied());
                }
                Err(miss) => return Err(self.reach_error(*side, segment, &miss)),
            }
        }
        Ok(self.move_joints(&dofs, &goal_q, duration))
    }

    /// Blends the hand actuators of `side` to `hand` (one value per actuator) with a
    /// minimum-jerk profile.
    pub fn move_hand(&mut self, side: Side, hand: &[f64], duration: f64) -> &mut Self {
        let dofs = self.robot.side(side).hand_dofs.clone();
        let start: Vec<f64> = dofs.iter().map(|&d| self.q[d]).collect();
        let n = self.ticks(duration);
        for k in 1..=n {
            let s = min_jerk(k as f64 / n as f64);
            for (i, &d) in dofs.iter().enumerate() {
                self.q[d] = start[i] + (hand[i] - start[i]) * s;
            }
            self.targets.push(self.q.clone());
        }
        self
    }

    /// The finished plan.
    pub fn build(&self) -> RobotPlan {
        RobotPlan {
            grasps: vec![],
            control_dt: self.control_dt,
            targets: self.targets.clone(),
            phases: self.phases.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_jerk_is_smooth_and_monotone() {
        assert_eq!(min_jerk(0.0), 0.0);
        assert_eq!(min_jerk(1.0), 1.0);
        assert!((min_jerk(0.5) - 0.5).abs() < 1e-12);
        let mut prev = 0.0;
        for i in 1..=100 {
            let v = min_jerk(i as f64 / 100.0);
            assert!(v >= prev);
            prev = v;
        }
    }

    #[test]
    fn straight_palm_move_ends_at_the_goal() {
        let r = RobotModel::project_default();
        let q0 = r.home_configuration();
        let mut b = PlanBuilder::new(&r, 0.01, &q0);
        let start = b.link_pose(r.right.palm_center);
        let goal = Isometry3::from_parts(
            Translation3::from(start.translation.vector + nalgebra::Vector3::new(0.05, 0.0, -0.05)),
            start.rotation,
        );
        b.move_palm(Side::Right, goal, 1.0, "test").unwrap();
        let end = b.link_pose(r.right.palm_center);
        assert!((end.translation.vector - goal.translation.vector).norm() < 2e-3);
        assert_eq!(b.build().targets.len(), 100);
    }
}
