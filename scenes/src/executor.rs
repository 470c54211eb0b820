//! Playing a [`RobotPlan`] in the world: joint position targets at the control rate, the
//! physics at its finer step, the health monitor after every step, and an [`EpisodeLog`] of
//! what happened (link and object poses, contacts, commanded vs measured joints).
//!
//! The privileged oracle (tasks) and every retargeting method share this one executor.

pub use crate::plan::{Grasp, Phase, PlanError, RobotPlan};

use crate::world::{Tag, World};
use nalgebra::{Isometry3, Vector3};
use serde::{Deserialize, Serialize};

/// Checking a plan needs the world; the plan's types live below it ([`crate::plan`]).
impl RobotPlan {
    /// Checks the plan against the world's robot and control rate.
    pub fn validate(&self, world: &World) -> Result<(), PlanError> {
        let expected = world.config().control_dt();
        if !self.control_dt.is_finite() || (self.control_dt - expected).abs() > 1e-9 {
            return Err(PlanError::ControlDt {
                got: self.control_dt,
                expected,
            });
        }
        if self.targets.is_empty() {
            return Err(PlanError::Empty);
        }
        for (index, g) in self.grasps.iter().enumerate() {
            if !(g.start_tick < g.end_tick && g.end_tick <= self.targets.len()) {
                return Err(PlanError::Grasp {
                    index,
                    start: g.start_tick,
                    end: g.end_tick,
                    len: self.targets.len(),
                });
            }
        }
        let kin = &world.robot().kinematics;
        for (tick, t) in self.targets.iter().enumerate() {
            if t.len() != kin.ndof() {
                return Err(PlanError::Width {
                    tick,
                    expected: kin.ndof(),
                    got: t.len(),
                });
            }
            if let Some((d, v)) = t.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(PlanError::NonFinite {
                    tick,
                    joint: kin.dof_joint(d).name.clone(),
                    value: *v,
                });
            }
        }
        Ok(())
    }
}

/// Thresholds of the physics health monitor. A trial whose physics crosses one is labelled
/// physics-invalid instead of being scored.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HealthLimits {
    /// Deepest allowed contact penetration [m]. Measured grasps peak at 1–7 mm; 2 cm means the
    /// solver lost a contact.
    pub max_penetration: f64,
    /// Fastest plausible object speed [m/s]: the RM65 TCP tops out at 1.8 m/s, and nothing on
    /// a table falls faster than ~4 m/s from table height.
    pub max_object_speed: f64,
    /// Fastest plausible object spin, as the speed of its surface (spin × the radius of its
    /// bounding sphere) [m/s]: spinning this fast, a point of it moves faster than anything
    /// on a table does. (A plain spin limit flagged 5 mm water balls knocked about in a
    /// falling bottle: 73 rad/s is only 0.37 m/s at their surface.)
    pub max_surface_speed: f64,
    /// A joint faster than this multiple of its URDF velocity limit is a blow-up. The motors
    /// alone reach at most ~2.7× (a finger target jumping its whole range); physical knocks
    /// reach more but were measured below 10×: a 3–10 kg block dropped 25–50 cm onto the open
    /// hand drives a finger past 7× but never past 10× (`cargo run --release -p scenes
    /// --example knock_probe`),
    /// and every one of `direct`'s trials flagged at the former 4× (fingers struck against
    /// objects and the table at 8–20 rad/s, wrist joint 6 at 4.3×) stayed ≤ 10× and ran to the
    /// end with no other health issue (`cargo run --release -p harness --example health_probe
    /// -- all direct 0 2 4 10 30 1e9`). 25× keeps a 2.5× margin above every knock measured;
    /// solver failures also show up as non-finite states, deep penetration or object energy.
    pub joint_velocity_factor: f64,
}

impl Default for HealthLimits {
    fn default() -> Self {
        Self {
            max_penetration: 0.02,
            max_object_speed: 5.0,
            max_surface_speed: 5.0,
            joint_velocity_factor: 25.0,
        }
    }
}

/// What the health monitor found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HealthKind {
    NonFinite,
    Penetration,
    /// An object moving or spinning faster than anything on a table can (its kinetic energy
    /// beyond ½·m·v_max²): the solver injected energy.
    EnergySpike,
    JointVelocitySpike,
}

/// The first health violation of an episode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HealthIssue {
    pub kind: HealthKind,
    /// Simulated time [s].
    pub time: f64,
    pub detail: String,
}

/// Checks the world's current state; `None` if healthy.
pub fn check_health(world: &World, limits: &HealthLimits) -> Option<HealthIssue> {
    let t = world.time();
    let issue = |kind, detail: String| {
        Some(HealthIssue {
            kind,
            time: t,
            detail,
        })
    };
    let kin = &world.robot().kinematics;
    for (i, _) in (0..world.num_objects()).map(|i| (i, ())) {
        let p = world.object_pose(i);
        let (v, w) = world.object_velocity(i);
        let name = &world.object_spec(i).name;
        if !(p.translation.vector.iter().all(|x| x.is_finite())
            && v.iter().chain(w.iter()).all(|x| x.is_finite()))
        {
            return issue(
                HealthKind::NonFinite,
                format!("object '{name}' state is not finite"),
            );
        }
        if v.norm() > limits.max_object_speed {
            return issue(
                HealthKind::EnergySpike,
                format!("object '{name}' speed {:.2} m/s", v.norm()),
            );
        }
        let r = world.object_spec(i).shape.bounding_radius();
        if w.norm() * r > limits.max_surface_speed {
            return issue(
                HealthKind::EnergySpike,
                format!(
                    "object '{name}' spin {:.1} rad/s (surface {:.2} m/s)",
                    w.norm(),
                    w.norm() * r
                ),
            );
        }
    }
    if world.quarantined() {
        return issue(
            HealthKind::NonFinite,
            "Rapier quarantined a body with a non-finite pose".into(),
        );
    }
    for (j, jt) in kin.joints().iter().enumerate() {
        if jt.kind == crate::kinematics::JointKind::Fixed {
            continue;
        }
        let (q, qd) = (world.joint_value(j), world.joint_velocity(j));
        if !(q.is_finite() && qd.is_finite()) {
            return issue(
                HealthKind::NonFinite,
                format!("joint '{}' state is not finite", jt.name),
            );
        }
        let lim = jt.velocity * limits.joint_velocity_factor;
        if qd.abs() > lim {
            return issue(
                HealthKind::JointVelocitySpike,
                format!(
                    "joint '{}' at {:.2} (limit {:.2} ×{})",
                    jt.name, qd, jt.velocity, limits.joint_velocity_factor
                ),
            );
        }
    }
    for c in world.contacts() {
        let deepest = c.points.iter().map(|p| p.distance).fold(0.0, f64::min);
        if -deepest > limits.max_penetration {
            return issue(
                HealthKind::Penetration,
                format!("{:?}–{:?} penetrate {:.1} mm", c.a, c.b, -deepest * 1e3),
            );
        }
    }
    None
}

/// Contacts between one robot link and one object at one record time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LinkContact {
    /// Kinematic link index.
    pub link: usize,
    /// Object index.
    pub object: usize,
    /// Mean contact point (world) [m].
    pub point: Vector3<f64>,
    /// Deepest penetration [m] (≥ 0).
    pub penetration: f64,
    /// Summed normal impulse of the last step [N·s].
    pub normal_impulse: f64,
}

/// One recorded instant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    pub time: f64,
    /// Plan time this instant has reached [s]: the plan's cursor (how many of its targets
    /// have been sent) × its control period. It equals `time` − the first frame's `time`
    /// while the plan plays tick by tick, stands still while the execution layer waits for
    /// the hand ([`ExecOptions::wait_for_hand`]) and stays where the grasp check stopped the
    /// plan ([`ExecOptions::grasp_check`]). The arm metrics compare the plan's reference
    /// with the frame that reached its sample's plan time.
    pub plan_time: f64,
    pub commanded: Vec<f64>,
    pub measured: Vec<f64>,
    /// World pose of every robot link.
    pub links: Vec<Isometry3<f64>>,
    /// World pose of every object.
    pub objects: Vec<Isometry3<f64>>,
    /// Position of every object joint (e.g. the drawer's slide) [m or rad].
    pub object_joints: Vec<f64>,
    pub contacts: Vec<LinkContact>,
    /// Force reading of every hand actuator (left hand's [`crate::robot::SideChain::hand_dofs`],
    /// then the right's): its motor torque as a fraction of its rated effort, what the RH56
    /// firmware reads as `FORCE_ACT` ([`crate::rh56`]).
    #[serde(default)]
    pub hand_force: Vec<f64>,
}

/// Everything recorded while playing a plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EpisodeLog {
    pub frames: Vec<Frame>,
    /// The first health violation; the episode stops there.
    pub health: Option<HealthIssue>,
    /// Simulated time at the end [s].
    pub sim_time: f64,
    /// Where the execution layer's grasp check stopped the plan ([`ExecOptions::grasp_check`]);
    /// `None`: the plan played to its end (or the health monitor stopped it).
    #[serde(default)]
    pub aborted: Option<GraspAbort>,
}

/// The execution layer's grasp check stopped the plan: `side`'s hand closed on nothing in one
/// of the plan's grasps ([`ExecOptions::grasp_check`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GraspAbort {
    /// The hand that closed on nothing.
    pub side: crate::description::Side,
    /// The plan's tick where the check stopped it.
    pub tick: usize,
    /// Simulated time of the stop [s].
    pub time: f64,
}

/// Executor settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ExecOptions {
    /// Record a frame every this many control ticks (1 = at the control rate).
    pub record_every: usize,
    /// Keep stepping with the last targets for this long after the plan ends [s] (settle time
    /// before success is judged).
    pub settle_time: f64,
    pub health: HealthLimits,
    /// Run the health monitor every this many physics steps.
    pub health_every: usize,
    /// Actuators move at most at their rated speed (each joint's URDF velocity limit: the
    /// RM65 joint speeds of RealMan's datasheet, the Inspire RH56 finger speed), as the real
    /// servos do: a target further than one tick's travel is approached at that speed, and
    /// the velocity feed-forward is clamped to it. Plans within the ratings play exactly as
    /// written. Off only to test the raw motor response.
    pub actuator_speed_limits: bool,
    /// The hand's own controller ([`crate::rh56`]), on by default: each hand actuator stops
    /// and holds where its force reading reaches the limit, as the RH56 firmware does. `None`:
    /// the finger motors alone follow the targets with their rated effort and no force stop
    /// (the self-check's grasp scenarios run so, [`crate::scenario::GraspScenario::hand`]).
    /// See docs/hand_controller.md.
    pub hand: Option<crate::rh56::Rh56Options>,
    /// Execution layer: the plan waits for the hand. While the plan holds a hand actuator's
    /// target and the drive, still moving, is behind it by more than a tick of its travel (the
    /// drive is slower than the plan assumed), the plan's clock stops: the arm holds its
    /// target and the fingers catch up, or stop on their force limit. Streamed hand targets
    /// (new every tick) are not waited for. So a grasp closes before the lift, and
    /// a release opens before the withdrawal, whatever speed the plan assumed for the hand.
    /// A robot program waits on the hand's status the same way (the RH56's `STATUS`: 2
    /// position reached, 3 force reached). Needs [`Self::hand`]; at most [`MAX_HAND_WAIT`] at a
    /// time.
    pub wait_for_hand: bool,
    /// Execution layer: the grasp closure. In each of the plan's [`RobotPlan::grasps`], every
    /// closing actuator of that hand (the thumb's bend and the four fingers; not the thumb's
    /// rotation, which places the thumb) is commanded towards its closed limit with the force
    /// limit [`GraspClosure::force_limit`]: along the plan's own target at the plan's pace
    /// (within the rated speed); once there, on at [`GraspClosure::approach_speed`] until its
    /// force reading shows the touch ([`GraspClosure::touch`]), and from the touch on at
    /// [`GraspClosure::speed`]. The controller's force stop then ends the closure where the
    /// finger holds the object, whether the plan's angle fell short of it or inside it, as a
    /// robot program closes the RH56 ("close until `FORCE_SET`"; Tan, Xie, Correll's hybrid
    /// closure: the known part fast, the last part slow; here the part a plan does not know
    /// ends at the sensed touch). While a closer of a grasp has not touched, the plan may wait
    /// for it ([`Self::wait_for_hand`]) as long as a whole stroke at the approach speed takes,
    /// plus [`MAX_HAND_WAIT`]; once all have touched, the wait ends at [`MAX_HAND_WAIT`] from
    /// its start (a finger that never reaches its limit, because the object gives way, does
    /// not hold the arm: docs/hand_controller.md). At the end of the grasp the plan's targets (and the rated limit)
    /// take over again. Needs [`Self::hand`]; a plan with no grasps plays its finger angles as
    /// they are.
    pub grasp_closure: Option<GraspClosure>,
    /// Execution layer: the thumb is placed first. In each of the plan's grasps the thumb's
    /// rotation (the actuator that places the thumb, which the closure leaves to the plan) is
    /// commanded from the grasp's first tick to the angle the plan holds the object with (its
    /// target on the grasp's last tick), at its rated speed, while the closers approach at the
    /// closure's slower speed; a plan whose thumb already holds that angle plays as before.
    /// This follows the "Thumb Reflex" grasp of Tan, Xie, Correll's RH56DFX controller
    /// (`correlllab/rh56_controller`, `grasp_executor.py`: at the grasp pose the thumb is
    /// positioned first, then the fingers close) and the pre-grasp thumb placement of PAL's REEM
    /// hand grasp controller. Without it, a plan that turns the thumb during the grasp (OKAMI's
    /// retargeted thumb follows the human's, who opposes it as the lift begins) swings the thumb
    /// into an object the fingers are already closing on. Thumb Reflex's 0.5 s wait before the
    /// fingers close is not modelled: holding the closers until the thumb had arrived and then
    /// 0.5 s measured worse (docs/hand_controller.md). Needs [`Self::grasp_closure`].
    #[serde(default = "on")]
    pub thumb_first: bool,
    /// Execution layer: the grasp check. In each of the plan's grasps (a run of ticks in a
    /// grasp window of that side), once every closer of the hand is at its closed limit
    /// (commanded there and measured within one control tick's rated travel of it) and its
    /// force reading has not shown the touch ([`GraspClosure::touch`]) in the grasp, and
    /// this has held for as long as the reading lags ([`crate::rh56::Rh56Options::latency`],
    /// so a touch in the last ticks is seen), the hand holds nothing, and the plan stops:
    /// both arms and hands hold their last command for the settle time, and the log says
    /// where ([`EpisodeLog::aborted`]). It is the distinction the RH56 reports itself (a drive
    /// ends in `STATUS` 2, position reached, or 3, force reached: a hand whose closers all
    /// reach the closed position closed on air), read here from the force reading against
    /// the closure's touch threshold. A grasp that touched anything (the object, the table,
    /// another object) carries on as before; the policy on an empty grasp is to stop, not to
    /// retry. Not checked: a hold lost later in the carry, closers that reach the limit only
    /// on the grasp's last ticks, and the settle time. Needs [`Self::grasp_closure`], which
    /// drives the closers to the closed limit.
    #[serde(default = "on")]
    pub grasp_check: bool,
}

fn on() -> bool {
    true
}

/// Settings of the execution layer's grasp closure ([`ExecOptions::grasp_closure`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GraspClosure {
    /// Force limit of each closing actuator during a grasp, as a fraction of its rated force
    /// (`FORCE_SET` / 1000). 0.5: half the rating, a firm hold that leaves the drive headroom
    /// for the overshoot (a choice, not a published figure).
    pub force_limit: f64,
    /// Closing speed from the touch on, as a fraction of the rated speed (`SPEED_SET` / 1000).
    /// 0.025: the slow phase of Tan, Xie, Correll's hybrid closure on a real RH56DFX (speed
    /// 25), at which they measured the force stop's overshoot at +4.8 % of the limit (+115 %
    /// at 250, +211 % at full speed). 0.05 rad/s for a finger (its URDF speed is 2 rad/s).
    pub speed: f64,
    /// Closing speed beyond the plan's own target until the touch, as a fraction of the rated
    /// speed. 0.1 (`SPEED_SET` 100), a choice between Tan, Xie, Correll's measured points (50:
    /// +65 % overshoot at limit 500; 250: +115 %). 0.2 rad/s for a finger: the index's whole
    /// stroke (1.47 rad) takes 7.4 s, and the touch is sensed one latency late, so the finger
    /// presses k · v · 66 ms ≈ 0.07 N·m (7 % of the index's rating) before it slows.
    pub approach_speed: f64,
    /// The force reading that shows the finger has touched, as a fraction of the rated force:
    /// 0.1 (`FORCE_ACT` 100), above what a finger closing freely at the approach speed reads
    /// (0.01–0.02, docs/hand_controller.md) and below the force limit.
    pub touch: f64,
}

impl Default for GraspClosure {
    fn default() -> Self {
        Self {
            force_limit: 0.5,
            speed: 0.025,
            approach_speed: 0.1,
            touch: 0.1,
        }
    }
}

impl GraspClosure {
    /// Checks the settings.
    pub fn validate(&self) -> Result<(), PlanError> {
        let bad = |field: &'static str, value: f64, expected: &'static str| {
            Err(PlanError::Options {
                field,
                value: value.to_string(),
                expected,
            })
        };
        if !(self.force_limit.is_finite() && self.force_limit > 0.0) {
            return bad(
                "grasp_closure.force_limit",
                self.force_limit,
                "a number > 0",
            );
        }
        if !(self.speed.is_finite() && self.speed > 0.0 && self.speed <= 1.0) {
            return bad(
                "grasp_closure.speed",
                self.speed,
                "a fraction of the rated speed in (0, 1]",
            );
        }
        if !(self.approach_speed.is_finite()
            && self.approach_speed > 0.0
            && self.approach_speed <= 1.0)
        {
            return bad(
                "grasp_closure.approach_speed",
                self.approach_speed,
                "a fraction of the rated speed in (0, 1]",
            );
        }
        if !(self.touch.is_finite() && self.touch > 0.0 && self.touch < self.force_limit) {
            return bad(
                "grasp_closure.touch",
                self.touch,
                "a fraction of the rated force in (0, force_limit)",
            );
        }
        Ok(())
    }
}

/// The longest the plan waits for the hand at once [s]: twice the slowest full stroke of the
/// real hand (the RH56DFX thumb bend's, 0.95 s at the vendor's rated speed), so a drive that
/// cannot finish does not stall a plan.
pub const MAX_HAND_WAIT: f64 = 2.0;

impl Default for ExecOptions {
    fn default() -> Self {
        Self {
            record_every: 2,
            settle_time: 0.0,
            health: HealthLimits::default(),
            health_every: 1,
            actuator_speed_limits: true,
            hand: Some(crate::rh56::Rh56Options::default()),
            wait_for_hand: true,
            grasp_closure: Some(GraspClosure::default()),
            thumb_first: true,
            grasp_check: true,
        }
    }
}

fn record(world: &World, commanded: &[f64], plan_time: f64) -> Frame {
    let mut contacts: Vec<LinkContact> = vec![];
    for c in world.contacts() {
        let (link, object) = match (c.a, c.b) {
            (Tag::Robot(l), Tag::Object(o)) | (Tag::Object(o), Tag::Robot(l)) => (l, o),
            _ => continue,
        };
        let n = c.points.len() as f64;
        let point = c.points.iter().map(|p| p.point).sum::<Vector3<f64>>() / n;
        let penetration = -c.points.iter().map(|p| p.distance).fold(0.0, f64::min);
        let normal_impulse = c.points.iter().map(|p| p.normal_impulse).sum();
        match contacts
            .iter_mut()
            .find(|x| x.link == link && x.object == object)
        {
            Some(x) => {
                x.penetration = x.penetration.max(penetration);
                x.normal_impulse += normal_impulse;
            }
            None => contacts.push(LinkContact {
                link,
                object,
                point,
                penetration,
                normal_impulse,
            }),
        }
    }
    Frame {
        time: world.time(),
        plan_time,
        commanded: commanded.to_vec(),
        measured: world.configuration(),
        links: world.link_poses(),
        objects: (0..world.num_objects())
            .map(|i| world.object_pose(i))
            .collect(),
        object_joints: (0..world.num_object_joints())
            .map(|j| world.object_joint_position(j))
            .collect(),
        contacts,
        hand_force: crate::rh56::hand_readings(world),
    }
}

/// Plays `plan` in `world` and records the episode. Stops early at the first health issue.
pub fn execute(
    world: &mut World,
    plan: &RobotPlan,
    opts: &ExecOptions,
) -> Result<EpisodeLog, PlanError> {
    plan.validate(world)?;
    if let Some(h) = &opts.hand {
        h.validate()?;
    }
    if let Some(g) = &opts.grasp_closure {
        g.validate()?;
    }
    let steps = world.config().steps_per_control();
    let dt = plan.control_dt;
    let settle_ticks = (opts.settle_time / dt).round() as usize;
    let n = plan.targets.len();
    let mut frames = vec![record(world, &plan.targets[0], 0.0)];
    let mut health = None;
    let mut step_count = 0usize;
    let speed: Vec<f64> = {
        let kin = &world.robot().kinematics;
        (0..kin.ndof())
            .map(|d| {
                let v = kin.dof_joint(d).velocity;
                if opts.actuator_speed_limits && v > 0.0 && v.is_finite() {
                    v
                } else {
                    f64::INFINITY
                }
            })
            .collect()
    };
    // What the actuators are commanded: the plan's targets, approached at rated speed from
    // where the motors were last sent (a plan that continues another carries on smoothly).
    let mut command = world.commanded().to_vec();
    let mut hand = opts
        .hand
        .map(|h| crate::rh56::Rh56Controller::new(world, h));
    // The plan's cursor: it advances one target per control tick, except while the execution
    // layer waits for the hand ([`ExecOptions::wait_for_hand`]); `tick` counts control ticks.
    let mut cursor = 0usize;
    let mut waited = 0usize;
    let max_wait = (MAX_HAND_WAIT / dt).round() as usize;
    let mut tick = 0usize;
    // The grasp closure's actuators: each hand's closing ones (all but the thumb's rotation,
    // the first of `hand_dofs`), with the side they belong to.
    let closers: Vec<(crate::description::Side, usize)> = match (&opts.grasp_closure, &hand) {
        (Some(_), Some(_)) if !plan.grasps.is_empty() => crate::description::Side::BOTH
            .iter()
            .flat_map(|&s| {
                let dofs = &world.robot().side(s).hand_dofs;
                dofs.iter()
                    .skip(1)
                    .map(move |&d| (s, d))
                    .collect::<Vec<_>>()
            })
            .collect(),
        _ => vec![],
    };
    let closed_limit = world.robot().kinematics.dof_limits().1;
    let in_grasp = |s: crate::description::Side, k: usize| {
        plan.grasps
            .iter()
            .any(|g| g.side == s && g.start_tick <= k && k < g.end_tick)
    };
    // The target of tick `k` as the layer sends it: in a grasp, each closer aims at its closed
    // limit.
    // The thumb-first placement: each side's thumb rotation, in a grasp, at the plan's target
    // on the grasp's last tick.
    let placers: Vec<(crate::description::Side, usize)> = if opts.thumb_first && !closers.is_empty()
    {
        crate::description::Side::BOTH
            .iter()
            .map(|&s| (s, world.robot().side(s).hand_dofs[0]))
            .collect()
    } else {
        vec![]
    };
    let goal_of = |k: usize| -> std::borrow::Cow<'_, [f64]> {
        let mut g = std::borrow::Cow::Borrowed(plan.targets[k].as_slice());
        for &(s, d) in &closers {
            if in_grasp(s, k) {
                g.to_mut()[d] = closed_limit[d];
            }
        }
        for &(s, d) in &placers {
            if let Some(gr) = plan
                .grasps
                .iter()
                .find(|g| g.side == s && g.start_tick <= k && k < g.end_tick)
            {
                g.to_mut()[d] = plan.targets[gr.end_tick - 1][d];
            }
        }
        g
    };

    let mut grasping = vec![false; closers.len()];
    // Whether each closer has touched in its current grasp (its force reading reached the
    // closure's `touch`).
    let mut touched = vec![false; closers.len()];
    // How much longer the plan may wait while a grasp's closer has not touched: a whole stroke
    // at the approach speed.
    let stroke_ticks = match &opts.grasp_closure {
        Some(gc) => {
            let (lo, hi) = world.robot().kinematics.dof_limits();
            closers
                .iter()
                .map(|&(_, d)| {
                    let v = world.robot().kinematics.dof_joint(d).velocity * gc.approach_speed;
                    ((hi[d] - lo[d]) / v / dt).ceil() as usize
                })
                .max()
                .unwrap_or(0)
        }
        None => 0,
    };
    // Whether the plan's cursor stood still the tick before (the plan waited for the hand).
    let mut paused = false;
    // The grasp check's stop: where it stopped the plan, and the command held from then on.
    let mut stop: Option<(GraspAbort, Vec<f64>)> = None;
    let check = opts.grasp_check && opts.grasp_closure.is_some() && !closers.is_empty();
    // How many ticks in a row each side's hand has looked empty, and how many it must: the
    // force reading's lag and the tick it is taken in.
    let mut empty_ticks = [0usize; 2];
    let empty_needed = hand.as_ref().map_or(1, |h| h.lag_ticks() + 1);
    // Each side's closers, as indices into `closers`.
    let closers_of: [Vec<usize>; 2] = crate::description::Side::BOTH
        .map(|s| (0..closers.len()).filter(|&i| closers[i].0 == s).collect());
    // The plan time a frame has reached: the cursor's, or where the grasp check stopped it.
    let reached = |cursor: usize, stop: &Option<(GraspAbort, Vec<f64>)>| {
        stop.as_ref().map_or(cursor, |(a, _)| a.tick) as f64 * dt
    };
    'outer: while cursor < n + settle_ticks {
        if check && stop.is_none() && cursor < n {
            let k = cursor;
            let kin = &world.robot().kinematics;
            let closed = |i: usize| {
                let d = closers[i].1;
                grasping[i] && !touched[i] && command[d] >= closed_limit[d] - 1e-9
            };
            let mut empty = None;
            for s in crate::description::Side::BOTH {
                let mine = &closers_of[s.index()];
                let looks_empty =
                    in_grasp(s, k) && !mine.is_empty() && mine.iter().all(|&i| closed(i)) && {
                        let measured = world.configuration();
                        mine.iter().all(|&i| {
                            let d = closers[i].1;
                            let travel = kin.dof_joint(d).velocity * dt;
                            (measured[d] - closed_limit[d]).abs() <= travel
                        })
                    };
                let t = &mut empty_ticks[s.index()];
                *t = if looks_empty { *t + 1 } else { 0 };
                if *t >= empty_needed && empty.is_none() {
                    empty = Some(s);
                }
            }
            if let Some(side) = empty {
                let at = GraspAbort {
                    side,
                    tick: cursor,
                    time: world.time(),
                };
                stop = Some((at, command.clone()));
                cursor = n;
            }
        }
        let k = cursor.min(n - 1);
        let goal = match &stop {
            Some((_, h)) => std::borrow::Cow::Borrowed(h.as_slice()),
            None => goal_of(k),
        };
        let q: &[f64] = &goal;
        // What the rate limit moves each command towards, at `speed_now`: the target, except
        // for a grasp's closers, which follow the plan's own target at its own pace and,
        // once there, go on towards the closed limit at the guarded speed.
        let mut rate_goal = std::borrow::Cow::Borrowed(q);
        let mut speed_now = std::borrow::Cow::Borrowed(&speed);
        // Whether a closer of a grasp has not touched yet.
        let mut untouched = false;
        if let (Some(gc), Some(h), None) = (&opts.grasp_closure, hand.as_mut(), &stop) {
            for (i, &(s, d)) in closers.iter().enumerate() {
                let active = in_grasp(s, k);
                if active != grasping[i] {
                    grasping[i] = active;
                    touched[i] = false;
                    h.set_force_limit(d, active.then_some(gc.force_limit));
                }
                if !active {
                    continue;
                }
                touched[i] |= h.reading(d) >= gc.touch;
                let own = plan.targets[k][d];
                if command[d] < own - 1e-9 {
                    rate_goal.to_mut()[d] = own;
                } else if touched[i] {
                    speed_now.to_mut()[d] = speed[d] * gc.speed;
                } else {
                    speed_now.to_mut()[d] = speed[d] * gc.approach_speed;
                }
                untouched |= !touched[i];
            }
        }
        // Velocity feed-forward: central difference of the targets (zero while settling or
        // while the plan waits).
        let mut qd: Vec<f64> = if cursor >= n - 1 || n < 2 || paused {
            vec![0.0; q.len()]
        } else {
            let prev = &plan.targets[k.saturating_sub(1)];
            let next = &plan.targets[k + 1];
            let span = if k == 0 { dt } else { 2.0 * dt };
            next.iter().zip(prev).map(|(a, b)| (a - b) / span).collect()
        };
        for d in 0..q.len() {
            let v = speed_now[d];
            let step = v * dt;
            let gap = rate_goal[d] - command[d];
            if gap.abs() <= step {
                command[d] = rate_goal[d];
                qd[d] = qd[d].clamp(-v, v);
            } else {
                command[d] += step * gap.signum();
                qd[d] = v * gap.signum();
            }
        }
        let mut behind = false;
        if let Some(h) = hand.as_mut() {
            h.tick(world, q, &mut command, &mut qd);
            let previous = (k > 0).then(|| goal_of(k - 1));
            behind = opts.wait_for_hand
                && cursor < n
                && h.behind(world, q, previous.as_deref(), &command);
        }
        // A wait that ran out is not started again until the hand has caught up. While a
        // grasp's closer has not touched, the wait may also last a whole stroke at the
        // approach speed.
        let limit = max_wait + if untouched { stroke_ticks } else { 0 };
        paused = behind && waited < limit;
        if paused {
            waited += 1;
        } else {
            if !behind {
                waited = 0;
            }
            cursor += 1;
        }
        if let Err(e) = world.set_targets(&command, &qd) {
            if let Some(h) = hand.take() {
                h.release(world);
            }
            return Err(e);
        }
        for _ in 0..steps {
            world.step();
            step_count += 1;
            if step_count.is_multiple_of(opts.health_every.max(1))
                && let Some(h) = check_health(world, &opts.health)
            {
                health = Some(h);
                frames.push(record(world, q, reached(cursor, &stop)));
                break 'outer;
            }
        }
        if (tick + 1).is_multiple_of(opts.record_every.max(1)) {
            frames.push(record(world, q, reached(cursor, &stop)));
        }
        tick += 1;
    }
    if let Some(h) = hand.take() {
        h.release(world);
    }
    Ok(EpisodeLog {
        frames,
        health,
        sim_time: world.time(),
        aborted: stop.map(|(a, _)| a),
    })
}
