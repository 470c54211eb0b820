//! Reference physics scenarios: a scripted grasp, lift, carry and set-down of a 150 g box with
//! the right hand (a four-finger power wrap against the palm, or a thumb–index pinch), and a
//! box dropped on the table. The robot self-check, the grasp tests and the benchmarks run these.
//!
//! The script knows the box's true pose (it is a physics check, not a retargeting method).
//! Nothing holds the box but contacts: no joint, no teleport, no velocity clamp.

use crate::config::PhysicsConfig;
use crate::description::Side;
use crate::executor::{EpisodeLog, ExecOptions, HealthIssue, execute};
use crate::objects::ObjectSpec;
use crate::robot::RobotModel;
use crate::script::{PlanBuilder, ReachError};
use crate::world::{TableSpec, World, WorldError};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use std::sync::Arc;

/// Pass criteria of the issue's protocol, shared by the tests and the self-check.
/// The box must rise at least this much [m] (of the 15 cm lift; the fingers' compliance and
/// the arm's tracking lag take the rest) ...
pub const HOLD_MIN_RISE: f64 = 0.13;
/// ... and move less than this in the palm frame from lift to set-down [m].
pub const HOLD_MAX_SLIP: f64 = 0.01;
/// With friction 0.1 the grasp counts as failing if the box rises less than this [m] ...
pub const FAIL_MAX_RISE: f64 = 0.10;
/// ... or slips more than this [m].
pub const FAIL_MIN_SLIP: f64 = 0.02;

/// Which grasp.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Grasp {
    /// Four fingers wrap a 29 × 50 × 80 mm box against the palm (palm facing sideways).
    Power,
    /// Thumb tip and index tip squeeze a 20 × 40 × 60 mm box (fingers horizontal, index low).
    Pinch,
}

/// Settings of one grasp run.
#[derive(Debug, Clone, PartialEq)]
pub struct GraspScenario {
    pub grasp: Grasp,
    pub physics: PhysicsConfig,
    /// Friction coefficient of the box (the fingers use `physics.finger_friction`).
    pub box_friction: f64,
    /// Box mass [kg].
    pub box_mass: f64,
    /// Lift height [m].
    pub lift: f64,
    /// Carry distance along −y [m] and its duration [s] (peak speed = 1.875 · d / T).
    pub carry: f64,
    pub carry_time: f64,
    /// Shift of the box's start position on the table [m] (the script follows it).
    pub offset: [f64; 2],
    /// The hand controller the executor runs ([`crate::executor::ExecOptions::hand`]). `None`
    /// in the protocol: these scenarios check the contact physics (friction holds the box,
    /// low friction lets it go) with the finger motors pressing as their scripted angles make
    /// them; the controller's own grasps are tested in `scenes/tests/hand_controller.rs`.
    /// With the controller the low-friction pinch grips harder (the drives push up to their
    /// 1.7× ceiling before the force stop, as the real hand's overshoot does) and slides
    /// 18.7 mm instead of failing by the protocol's drop-or-20-mm criterion
    /// (docs/hand_controller.md).
    pub hand: Option<crate::rh56::Rh56Options>,
}

impl GraspScenario {
    /// The issue's protocol: 150 g box, lift 15 cm, carry 30 cm with a 0.31 m/s peak.
    pub fn new(grasp: Grasp) -> Self {
        Self {
            grasp,
            physics: PhysicsConfig::default(),
            box_friction: 1.0,
            box_mass: 0.15,
            lift: 0.15,
            carry: 0.30,
            carry_time: 1.8,
            offset: [0.0, 0.0],
            hand: None,
        }
    }

    /// The same with both finger and box friction set to `mu`.
    pub fn with_friction(mut self, mu: f64) -> Self {
        self.physics.finger_friction = mu;
        self.box_friction = mu;
        self
    }
}

/// What happened.
#[derive(Debug, Clone, PartialEq)]
pub struct GraspOutcome {
    /// Highest box centre rise above its start [m].
    pub max_rise: f64,
    /// Box displacement in the palm frame from the start of the lift to the end of the
    /// set-down (before the hand opens) [m].
    pub net_slip: f64,
    /// Summed displacement in the palm frame over lift, carry, hold and set-down [m].
    pub cumulative_slip: f64,
    /// Box position when the episode ended.
    pub final_position: Vector3<f64>,
    /// Where the script set the box down (its start moved by the carry).
    pub place_target: Vector3<f64>,
    pub health: Option<HealthIssue>,
    /// Simulated time [s].
    pub sim_time: f64,
    pub log: EpisodeLog,
}

impl GraspOutcome {
    /// The issue's success criterion: healthy, lifted, set down with < 1 cm slip.
    pub fn held(&self) -> bool {
        self.health.is_none() && self.max_rise > HOLD_MIN_RISE && self.net_slip < HOLD_MAX_SLIP
    }
    /// The low-friction criterion: a healthy episode in which the box dropped or slipped.
    pub fn failed_honestly(&self) -> bool {
        self.health.is_none() && (self.max_rise < FAIL_MAX_RISE || self.net_slip > FAIL_MIN_SLIP)
    }
}

/// A scenario that could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error(transparent)]
    World(#[from] WorldError),
    #[error(transparent)]
    Reach(#[from] ReachError),
    #[error(transparent)]
    Plan(#[from] crate::executor::PlanError),
}

fn frame(x: Vector3<f64>, y: Vector3<f64>, z: Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(
        &[x, y, z],
    )))
}

/// Builds the world, the box and the plan; the palm-frame box pose bookkeeping is left to
/// [`run_grasp`].
pub struct GraspSetup {
    pub world: World,
    pub plan: crate::executor::RobotPlan,
    pub box_id: usize,
    /// Plan tick where the lift starts and where the hand starts to open.
    pub lift_tick: usize,
    pub release_tick: usize,
    pub place_target: Vector3<f64>,
}

/// Sets up a grasp scenario (world with the box on the table, and the scripted plan).
pub fn setup_grasp(s: &GraspScenario) -> Result<GraspSetup, ScenarioError> {
    let robot = Arc::new(RobotModel::project_default());
    let q0 = robot.home_configuration();
    let mut world = World::new(robot.clone(), s.physics.clone(), TableSpec::default(), &q0)?;
    let side = Side::Right;
    // Box placement, hand orientation and the box pose in the hand-base frame. The power wrap
    // puts the box against the palm below the MCP line; the pinch puts its centre midway
    // between the thumb and index tips where they meet with opposing pads (yaw 1.308,
    // pitch ≈ 0.19, index ≈ 0.67 rad, found with the kinematic model).
    let (rot, hand_t_box, half, start_xy, yaw, preshape_pitch, closed) = match s.grasp {
        Grasp::Power => {
            let rot = frame(Vector3::y(), Vector3::z(), Vector3::x());
            // Box axes: world x = hand z, world y = hand x, world z = hand y.
            let hand_r_box = frame(Vector3::z(), Vector3::x(), Vector3::y());
            let t = Isometry3::from_parts(Translation3::new(0.035, -0.005, 0.135), hand_r_box);
            (
                rot,
                t,
                [0.025, 0.0145, 0.040],
                [0.45, -0.15],
                0.0,
                0.3,
                [0.0, 0.6, 1.47, 1.47, 1.47, 1.47],
            )
        }
        Grasp::Pinch => {
            let psi = std::f64::consts::FRAC_PI_4;
            let hz = Vector3::new(psi.cos(), psi.sin(), 0.0);
            let hy = -Vector3::z();
            let rot = frame(hy.cross(&hz), hy, hz);
            let d = Vector3::new(-0.65, 0.0, 0.76).normalize();
            let bz = -Vector3::y();
            let hand_r_box = frame(d, bz.cross(&d), bz);
            let t = Isometry3::from_parts(Translation3::new(0.076, 0.032, 0.158), hand_r_box);
            // Targets a little past contact: the motors squeeze with k·Δ instead of pushing
            // the box across the table at full torque before the other digit arrives.
            (
                rot,
                t,
                [0.010, 0.020, 0.030],
                [0.40, -0.08],
                1.308,
                0.0,
                [1.308, 0.40, 1.0, 0.0, 0.0, 0.0],
            )
        }
    };
    let box_rot = rot * hand_t_box.rotation;
    let box_center = Vector3::new(
        start_xy[0] + s.offset[0],
        start_xy[1] + s.offset[1],
        half[2],
    );
    let box_id = world.add_object(ObjectSpec::cuboid(
        "box",
        half,
        s.box_mass,
        s.box_friction,
        Isometry3::from_parts(Translation3::from(box_center), box_rot),
    ))?;
    let hand_pose = Isometry3::from_parts(
        Translation3::from(box_center - rot * hand_t_box.translation.vector),
        rot,
    );
    let kin = &robot.kinematics;
    let c = robot.side(side);
    let fk0 = kin.fk(&q0);
    let palm_goal = hand_pose * (fk0[c.hand_base].inverse() * fk0[c.palm_center]);
    let at = |p: Vector3<f64>| Isometry3::from_parts(Translation3::from(p), rot);
    // Approach direction: power from the palm side (hand −x), pinch from the open side
    // between thumb and index (box −y axis).
    let away = match s.grasp {
        Grasp::Power => -(rot * Vector3::x()),
        Grasp::Pinch => rot * (hand_t_box.rotation * Vector3::y()),
    };
    let g = palm_goal.translation.vector;
    let mut b = PlanBuilder::new(&robot, s.physics.control_dt(), &q0);
    b.reach_tolerance = 5e-3;
    let open = [yaw, preshape_pitch, 0.0, 0.0, 0.0, 0.0];
    b.phase("preshape").move_hand(side, &open, 0.5);
    b.phase("approach").move_palm_joint_space(
        side,
        at(g + away * 0.08 + Vector3::new(0.0, 0.0, 0.03)),
        1.5,
        "pre-grasp",
    )?;
    b.move_palm(side, at(g + away * 0.06), 0.5, "pre-grasp")?;
    b.move_palm(side, at(g), 1.0, "grasp")?;
    b.phase("close").move_hand(side, &closed, 0.8).hold(0.4);
    let lift_tick = b.build().targets.len();
    let up = g + Vector3::new(0.0, 0.0, s.lift);
    b.phase("lift").move_palm(side, at(up), 1.0, "lift")?;
    let carried = up - Vector3::new(0.0, s.carry, 0.0);
    b.phase("carry")
        .move_palm(side, at(carried), s.carry_time, "carry")?;
    b.phase("hold").hold(0.5);
    b.phase("lower").move_palm_joint_space(
        side,
        at(carried - Vector3::new(0.0, 0.0, s.lift)),
        1.0,
        "set-down",
    )?;
    let release_tick = b.build().targets.len();
    b.phase("release").move_hand(side, &open, 0.5);
    let plan = b.build();
    Ok(GraspSetup {
        world,
        plan,
        box_id,
        lift_tick,
        release_tick,
        place_target: box_center - Vector3::new(0.0, s.carry, 0.0),
    })
}

/// Runs a grasp scenario and measures lift and slip.
pub fn run_grasp(s: &GraspScenario) -> Result<GraspOutcome, ScenarioError> {
    let mut setup = setup_grasp(s)?;
    let opts = ExecOptions {
        record_every: 1,
        settle_time: 0.5,
        hand: s.hand,
        ..ExecOptions::default()
    };
    let log = execute(&mut setup.world, &setup.plan, &opts)?;
    let palm = setup.world.robot().right.palm_center;
    let frames = &log.frames;
    let rel = |k: usize| {
        frames[k].links[palm]
            .inverse_transform_point(&frames[k].objects[setup.box_id].translation.vector.into())
            .coords
    };
    // Frame k is recorded after tick k-1 (frame 0 is the start).
    let first = setup.lift_tick.min(frames.len() - 1);
    let last = setup.release_tick.min(frames.len() - 1);
    let z0 = frames[0].objects[setup.box_id].translation.z;
    let mut cumulative = 0.0;
    let mut max_rise: f64 = 0.0;
    for k in first + 1..=last {
        cumulative += (rel(k) - rel(k - 1)).norm();
    }
    for f in frames {
        max_rise = max_rise.max(f.objects[setup.box_id].translation.z - z0);
    }
    let final_position = frames
        .last()
        .map(|f| f.objects[setup.box_id].translation.vector)
        .unwrap_or_default();
    Ok(GraspOutcome {
        max_rise,
        net_slip: (rel(last) - rel(first)).norm(),
        cumulative_slip: cumulative,
        final_position,
        place_target: setup.place_target,
        health: log.health.clone(),
        sim_time: log.sim_time,
        log,
    })
}

/// One sample of a dropped box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DropSample {
    pub time: f64,
    pub speed: f64,
    pub spin: f64,
    /// Kinetic + gravitational potential energy [J] (the soft contact's elastic energy is not
    /// counted, so it can read up to ~1 mJ low while the box presses into the table).
    pub energy: f64,
}

/// A box dropped from `height` onto the table, sampled at the control rate over `duration`.
pub fn drop_box(
    physics: PhysicsConfig,
    height: f64,
    duration: f64,
) -> Result<Vec<DropSample>, ScenarioError> {
    let robot = Arc::new(RobotModel::project_default());
    let q0 = robot.home_configuration();
    let mut world = World::new(robot, physics, TableSpec::default(), &q0)?;
    let half = [0.03, 0.03, 0.06];
    let pose = Isometry3::from_parts(
        Translation3::new(0.55, 0.25, half[2] + height),
        UnitQuaternion::from_euler_angles(0.3, 0.2, 0.1),
    );
    let id = world.add_object(ObjectSpec::cuboid("box", half, 0.15, 0.8, pose))?;
    let m = world.object_mass(id);
    let steps = world.config().steps_per_control();
    let mut out = vec![];
    let n = (duration / world.config().control_dt()).round() as usize;
    for _ in 0..n {
        for _ in 0..steps {
            world.step();
        }
        let (v, w) = world.object_velocity(id);
        let energy = world.object_kinetic_energy(id) + m * 9.81 * world.object_com(id).z;
        out.push(DropSample {
            time: world.time(),
            speed: v.norm(),
            spin: w.norm(),
            energy,
        });
    }
    Ok(out)
}

/// Largest disagreement between the kinematic model and the Rapier multibodies over `n`
/// random configurations (seeded), after one physics step: (position [m], angle [rad]).
pub fn fk_agreement(seed: u64, n: usize) -> Result<(f64, f64), ScenarioError> {
    let robot = Arc::new(RobotModel::project_default());
    let (lo, hi) = robot.kinematics.dof_limits();
    // A small deterministic generator (SplitMix64): no RNG dependency in the library.
    let mut state = seed;
    let mut next = move || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (z ^ (z >> 31)) as f64 / u64::MAX as f64
    };
    let (mut dp, mut da) = (0.0f64, 0.0f64);
    for _ in 0..n {
        let q: Vec<f64> = lo
            .iter()
            .zip(&hi)
            .map(|(l, h)| l.max(-3.0) + (h.min(3.0) - l.max(-3.0)) * next())
            .collect();
        let mut w = World::new(
            robot.clone(),
            PhysicsConfig::default(),
            TableSpec::default(),
            &q,
        )?;
        w.step();
        let fk = robot.kinematics.fk_joint_values(&w.joint_values());
        for (l, want) in fk.iter().enumerate() {
            let got = w.link_pose(l);
            dp = dp.max((got.translation.vector - want.translation.vector).norm());
            da = da.max(got.rotation.angle_to(&want.rotation));
        }
    }
    Ok((dp, da))
}

/// The benchmark's busiest scene: the power grasp set up and played until the box is held
/// (just before the lift), plus nine 5 cm clutter boxes on the table: the robot, ten dynamic
/// objects and a grasp in progress.
pub fn grasp_in_progress_with_clutter() -> Result<World, ScenarioError> {
    let mut setup = setup_grasp(&GraspScenario::new(Grasp::Power))?;
    for i in 0..9 {
        let (x, y) = (0.30 + 0.09 * (i % 3) as f64, 0.05 + 0.09 * (i / 3) as f64);
        let spec = ObjectSpec::cuboid(
            &format!("clutter{i}"),
            [0.025, 0.025, 0.025],
            0.1,
            0.8,
            Isometry3::translation(x, y, 0.025),
        );
        setup.world.add_object(spec)?;
    }
    let grasped = crate::executor::RobotPlan {
        grasps: vec![],
        targets: setup.plan.targets[..setup.lift_tick].to_vec(),
        ..setup.plan.clone()
    };
    execute(&mut setup.world, &grasped, &ExecOptions::default())?;
    Ok(setup.world)
}
