//! The RH56 hand controller (`scenes::rh56`) in physics: a finger closing on a rigid block stops
//! at its force limit (within the latency's overshoot) and holds; a grasp with a limit set
//! holds a box against gravity; a finger closing on nothing reaches its target; the execution
//! layer's grasp closure closes a finger the plan left open until it holds at the grasp's
//! force limit; its grasp check stops a plan whose hand closed on nothing.

use scenes::executor::{ExecOptions, GraspClosure, RobotPlan, execute};
use scenes::rh56::{Rh56Options, hand_dofs};
use scenes::scenario::{Grasp, GraspScenario, run_grasp, setup_grasp};

/// Index of the right index finger's actuator in [`hand_dofs`] order (left hand first; each
/// hand: thumb yaw, thumb pitch, index, middle, ring, pinky).
const RIGHT_INDEX: usize = 6 + 2;

/// The power-grasp script up to the start of its closure, then the closed targets streamed in
/// `close_time` [s] (0: one step command; the executor plays targets within the drive's speed
/// as written), held for `hold` [s].
fn closing_plan(
    s: &GraspScenario,
    close_time: f64,
    hold: f64,
) -> (scenes::world::World, RobotPlan, usize) {
    let setup = setup_grasp(s).expect("setup");
    let close = close_tick(&setup.plan);
    let mut targets = setup.plan.targets[..close].to_vec();
    let from = targets.last().expect("ticks").clone();
    let to = setup.plan.targets[setup.lift_tick - 1].clone();
    let n = (close_time / setup.plan.control_dt).round() as usize;
    for k in 1..=n {
        let a = k as f64 / n as f64;
        targets.push(from.iter().zip(&to).map(|(x, y)| x + a * (y - x)).collect());
    }
    for _ in 0..(hold / setup.plan.control_dt) as usize {
        targets.push(to.clone());
    }
    let plan = RobotPlan {
        grasps: vec![],
        control_dt: setup.plan.control_dt,
        targets,
        phases: vec![],
    };
    (setup.world, plan, close)
}

/// The first tick of the power-grasp script's closure.
fn close_tick(plan: &RobotPlan) -> usize {
    plan.phases
        .iter()
        .find(|p| p.name == "close")
        .expect("close phase")
        .start_tick
}

/// Plays `plan` with the hand controller at `opts`, recording every control tick.
fn play_with_controller(
    world: &mut scenes::world::World,
    plan: &RobotPlan,
    opts: Rh56Options,
) -> scenes::executor::EpisodeLog {
    execute(
        world,
        plan,
        &ExecOptions {
            record_every: 1,
            hand: Some(opts),
            ..ExecOptions::default()
        },
    )
    .expect("plays")
}

fn heavy_block() -> GraspScenario {
    // 50 kg: seven newtons at a fingertip do not move it, so it is a rigid block.
    GraspScenario {
        box_mass: 50.0,
        ..GraspScenario::new(Grasp::Power)
    }
}

/// The overshoot the model allows past the limit: the command goes on for the reaction
/// latency (plus the control tick in which the reading is taken) at the closing speed, against
/// the motor's spring, as a fraction of the index drive's rated effort.
fn overshoot_bound(world: &scenes::world::World, speed: f64, opts: &Rh56Options) -> f64 {
    let d = world
        .robot()
        .side(scenes::description::Side::Right)
        .hand_dofs[2];
    let rated = world.robot().kinematics.dof_joint(d).effort;
    let k = world.config().finger.stiffness;
    let dt = world.config().control_dt();
    k * speed * (opts.latency + 2.0 * dt) / rated
}

#[test]
fn a_finger_closing_on_a_rigid_block_stops_at_its_force_limit_and_holds() {
    // One step command at a tenth of the rated speed (SPEED_SET 100).
    let opts = Rh56Options {
        force_limit: 0.4,
        speed: 0.1,
        ..Rh56Options::default()
    };
    let s = heavy_block();
    let (mut world, plan, close) = closing_plan(&s, 0.0, 8.0);
    let index_dof = hand_dofs(world.robot())[RIGHT_INDEX];
    let target = plan.targets.last().unwrap()[index_dof];
    let speed = world.robot().kinematics.dof_joint(index_dof).velocity * opts.speed;
    let bound = overshoot_bound(&world, speed, &opts);
    let log = play_with_controller(&mut world, &plan, opts);
    assert!(log.health.is_none(), "{:?}", log.health);
    let reading: Vec<f64> = log
        .frames
        .iter()
        .map(|f| f.hand_force[RIGHT_INDEX])
        .collect();
    let peak = reading.iter().cloned().fold(f64::MIN, f64::max);
    assert!(
        peak >= opts.force_limit,
        "the index never reached its limit: peak {peak:.3}"
    );
    assert!(
        peak <= opts.force_limit + bound,
        "the index pressed with {peak:.3} of its rated force, past the limit {} + the \
         latency's overshoot {bound:.3}",
        opts.force_limit
    );
    // It stopped short of its target (the block is in the way) and stays there.
    let last = log.frames.last().unwrap();
    assert!(
        last.measured[index_dof] < target - 0.2,
        "index at {:.3} rad, target {target:.3}",
        last.measured[index_dof]
    );
    // Holding: over the last second the index neither moves nor squeezes harder.
    let hold_from = log.frames.len() - 100;
    let q_hold = log.frames[hold_from].measured[index_dof];
    for f in &log.frames[hold_from..] {
        assert!(
            (f.measured[index_dof] - q_hold).abs() < 2e-3,
            "index moved while holding: {:.4} vs {q_hold:.4} rad at {:.2} s",
            f.measured[index_dof],
            f.time
        );
        assert!(f.hand_force[RIGHT_INDEX] <= peak + 1e-6);
    }
    // It never pressed before the closure started.
    assert!(reading[..close].iter().all(|r| *r < opts.force_limit));
}

#[test]
fn a_fast_closure_overshoots_more_than_a_slow_one() {
    // The RH56DFX's measured overshoot grows with the closing speed (Tan, Xie, Correll); the
    // model's comes from the reaction latency, so it must too.
    let opts = Rh56Options {
        force_limit: 0.3,
        ..Rh56Options::default()
    };
    let peak = |close_time: f64| {
        let (mut world, plan, _) = closing_plan(&heavy_block(), close_time, 1.0);
        let log = play_with_controller(&mut world, &plan, opts);
        log.frames
            .iter()
            .map(|f| f.hand_force[RIGHT_INDEX])
            .fold(f64::MIN, f64::max)
    };
    let (slow, fast) = (peak(6.0), peak(0.8));
    assert!(
        fast > slow + 0.05,
        "peak at a 0.8 s closure {fast:.3} vs a 6 s closure {slow:.3}"
    );
}

#[test]
fn a_finger_closing_on_nothing_reaches_its_target() {
    // The arm stays at home, away from the box: the force reading of free motion must not
    // stop a finger.
    let setup = setup_grasp(&heavy_block()).expect("setup");
    let mut world = setup.world;
    let q0 = world.robot().home_configuration();
    let mut closed = q0.clone();
    let right = world
        .robot()
        .side(scenes::description::Side::Right)
        .hand_dofs
        .clone();
    for (&d, q) in right.iter().zip([1.2, 0.6, 1.47, 1.47, 1.47, 1.47]) {
        closed[d] = q;
    }
    let dt = setup.plan.control_dt;
    let mut targets = vec![q0; 10];
    targets.extend(std::iter::repeat_n(closed.clone(), (1.5 / dt) as usize));
    let plan = RobotPlan {
        grasps: vec![],
        control_dt: dt,
        targets,
        phases: vec![],
    };
    let log = play_with_controller(
        &mut world,
        &plan,
        Rh56Options {
            force_limit: 0.3,
            ..Rh56Options::default()
        },
    );
    let last = log.frames.last().unwrap();
    for (i, &d) in right.iter().enumerate() {
        assert!(
            (last.measured[d] - closed[d]).abs() < 0.03,
            "right hand actuator {i} at {:.3}, target {:.3}",
            last.measured[d],
            closed[d]
        );
    }
}

#[test]
fn a_grasp_with_a_force_limit_holds_the_box_against_gravity() {
    let s = GraspScenario {
        hand: Some(Rh56Options {
            force_limit: 0.5,
            ..Rh56Options::default()
        }),
        ..GraspScenario::new(Grasp::Power)
    };
    let out = run_grasp(&s).expect("runs");
    assert!(
        out.held(),
        "rise {:.3} m, slip {:.4} m, health {:?}",
        out.max_rise,
        out.net_slip,
        out.health
    );
    // And the index never squeezed past its limit by more than the latency's overshoot at
    // the script's closing speed (the closure plays 1.47 rad in 0.8 s).
    let setup = setup_grasp(&s).expect("setup");
    let bound = overshoot_bound(&setup.world, 1.47 / 0.8, &s.hand.unwrap());
    for f in &out.log.frames {
        let r = f.hand_force[RIGHT_INDEX];
        assert!(
            r <= 0.5 + bound,
            "index reading {r:.3} at {:.2} s, past the limit 0.5 + {bound:.3}",
            f.time
        );
    }
}

/// A plan that closes the thumb faster than its drive can, then ends: its episode, with and
/// without the execution layer's wait for the hand.
fn thumb_jump(wait_for_hand: bool) -> (scenes::executor::EpisodeLog, RobotPlan, usize) {
    let setup = setup_grasp(&heavy_block()).expect("setup");
    let mut world = setup.world;
    let q0 = world.robot().home_configuration();
    let pitch = world
        .robot()
        .side(scenes::description::Side::Right)
        .hand_dofs[1];
    let mut closed = q0.clone();
    closed[pitch] = 0.6;
    let dt = setup.plan.control_dt;
    let mut targets = vec![q0; 10];
    targets.extend(std::iter::repeat_n(closed, 10));
    let plan = RobotPlan {
        grasps: vec![],
        control_dt: dt,
        targets,
        phases: vec![],
    };
    let log = execute(
        &mut world,
        &plan,
        &ExecOptions {
            record_every: 1,
            hand: Some(Rh56Options::default()),
            wait_for_hand,
            ..ExecOptions::default()
        },
    )
    .expect("plays");
    (log, plan, pitch)
}

#[test]
fn the_plan_waits_for_a_hand_slower_than_it_assumed() {
    // The thumb bend's 0.6 rad stroke at its rated speed takes longer than the 0.2 s the plan
    // gives it.
    let (waited, plan, pitch) = thumb_jump(true);
    let (rushed, _, _) = thumb_jump(false);
    assert!(
        (rushed.sim_time - plan.duration()).abs() < 1e-9,
        "without the wait the plan plays in its own time: {} s vs {} s",
        rushed.sim_time,
        plan.duration()
    );
    assert!(
        waited.sim_time > plan.duration() + 0.05,
        "the plan did not wait for the thumb: {} s for a {} s plan",
        waited.sim_time,
        plan.duration()
    );
    let end = |l: &scenes::executor::EpisodeLog| l.frames.last().unwrap().measured[pitch];
    assert!(end(&waited) > 0.55, "thumb at {:.3} rad", end(&waited));
    assert!(end(&rushed) < 0.3, "thumb at {:.3} rad", end(&rushed));
    // Each frame records the plan time it reached: episode time without the wait; with it,
    // the plan's clock stands still while the plan waits and never passes the plan's end.
    let t0 = rushed.frames[0].time;
    for f in &rushed.frames {
        assert!(
            (f.plan_time - (f.time - t0)).abs() < 1e-9,
            "{} vs {}",
            f.plan_time,
            f.time
        );
    }
    let still = waited
        .frames
        .windows(2)
        .filter(|w| w[1].plan_time == w[0].plan_time)
        .count();
    assert!(still > 0, "the plan time never stood still");
    let t0 = waited.frames[0].time;
    for f in &waited.frames {
        assert!(f.plan_time <= f.time - t0 + 1e-9);
    }
    let reached = waited.frames.last().unwrap().plan_time;
    assert!(
        (reached - rushed.frames.last().unwrap().plan_time).abs() < 1e-9,
        "both reach the plan's end: {reached} s"
    );
}

/// The power-grasp script up to its closure, then the fingers held at their preshape (the
/// plan names no closing angle) for `hold` [s], inside one grasp of the right hand; played
/// with the grasp closure `closure`.
fn preshape_grasp(
    closure: Option<GraspClosure>,
    hold: f64,
) -> (scenes::world::World, scenes::executor::EpisodeLog, usize) {
    preshape_grasp_with(
        ExecOptions {
            record_every: 1,
            hand: Some(Rh56Options::default()),
            grasp_closure: closure,
            ..ExecOptions::default()
        },
        hold,
    )
}

/// [`preshape_grasp`] under any executor options.
fn preshape_grasp_with(
    opts: ExecOptions,
    hold: f64,
) -> (scenes::world::World, scenes::executor::EpisodeLog, usize) {
    preshape_grasp_turning(opts, hold, 0.0)
}

/// [`preshape_grasp_with`], with the plan turning the right thumb's rotation by `turn` [rad]
/// on the grasp's last tick (as a plan does that opposes the thumb late).
fn preshape_grasp_turning(
    opts: ExecOptions,
    hold: f64,
    turn: f64,
) -> (scenes::world::World, scenes::executor::EpisodeLog, usize) {
    let (world, log, close, _) =
        preshape_grasp_in(opts, hold, turn, &heavy_block(), &heavy_block());
    (world, log, close)
}

/// The heavy block's scenario with its box [`BOX_AWAY`] from its usual place: the plan made for
/// the usual place closes the hand on nothing there.
fn block_away() -> GraspScenario {
    GraspScenario {
        offset: BOX_AWAY,
        ..heavy_block()
    }
}

/// How far [`block_away`] moves the box [m]: 9 cm along +y (the other arm's side), beside the hand,
/// so that no link of the closing hand touches it (the test checks that), where the
/// scenario's own script still reaches every waypoint (`setup_grasp` builds the world only
/// then).
const BOX_AWAY: [f64; 2] = [0.0, 0.09];

/// [`preshape_grasp_turning`]'s plan made for the scenario `plan_for`, played in the world of
/// `scene`; also returns the plan.
fn preshape_grasp_in(
    opts: ExecOptions,
    hold: f64,
    turn: f64,
    plan_for: &GraspScenario,
    scene: &GraspScenario,
) -> (
    scenes::world::World,
    scenes::executor::EpisodeLog,
    usize,
    RobotPlan,
) {
    let setup = setup_grasp(plan_for).expect("setup");
    let close = close_tick(&setup.plan);
    let mut targets = setup.plan.targets[..close].to_vec();
    let last = targets.last().expect("ticks").clone();
    targets.extend(std::iter::repeat_n(
        last,
        (hold / setup.plan.control_dt) as usize,
    ));
    let rotation = thumb_rotation(&setup.world);
    targets.last_mut().expect("ticks")[rotation] += turn;
    let plan = RobotPlan {
        grasps: vec![scenes::executor::Grasp {
            side: scenes::description::Side::Right,
            start_tick: close,
            end_tick: targets.len(),
        }],
        control_dt: setup.plan.control_dt,
        targets,
        phases: vec![],
    };
    let mut world = setup_grasp(scene).expect("setup").world;
    let log = execute(&mut world, &plan, &opts).expect("plays");
    (world, log, close, plan)
}

#[test]
fn each_switch_of_the_execution_layer_changes_the_episode() {
    use scenes::layer::{Layer, SWITCHES};
    let opts = |layer: Layer| {
        layer.apply(ExecOptions {
            record_every: 1,
            ..ExecOptions::default()
        })
    };
    let measured = |l: &scenes::executor::EpisodeLog| -> Vec<Vec<f64>> {
        l.frames.iter().map(|f| f.measured.clone()).collect()
    };
    // The plan turns the thumb late, so that placing it first changes the episode too.
    let (_, all_on, _) = preshape_grasp_turning(opts(Layer::default()), 1.5, 0.3);
    // The grasp check acts only where a hand closes on nothing: its episode is the same
    // grasp with the box away from the hand.
    let (_, empty_on, _, _) = preshape_grasp_in(
        opts(Layer::default()),
        1.5,
        0.3,
        &heavy_block(),
        &block_away(),
    );
    for name in SWITCHES {
        let layer = Layer::with_off(&[name.to_string()]).unwrap();
        let (all_on, off) = if name == "grasp-check" {
            let (_, off, _, _) =
                preshape_grasp_in(opts(layer), 1.5, 0.3, &heavy_block(), &block_away());
            (&empty_on, off)
        } else {
            (&all_on, preshape_grasp_turning(opts(layer), 1.5, 0.3).1)
        };
        assert!(
            measured(&off) != measured(all_on),
            "turning off '{name}' left the episode unchanged"
        );
    }
}

/// The grasp check: where the hand closes on nothing, the plan stops once every closer has run
/// its whole stroke untouched, and the robot holds still for the settle time; with the check
/// off the same plan plays to its end; a hand that closes on the block carries on.
#[test]
fn a_grasp_that_closes_on_nothing_stops_the_plan() {
    let settle = 0.5;
    let opts = |grasp_check: bool| ExecOptions {
        record_every: 1,
        settle_time: settle,
        grasp_check,
        ..ExecOptions::default()
    };
    let (world, log, close, plan) =
        preshape_grasp_in(opts(true), 1.5, 0.0, &heavy_block(), &block_away());
    let stop = log.aborted.expect("the empty grasp stopped the plan");
    assert_eq!(stop.side, scenes::description::Side::Right);
    assert!(
        stop.tick >= close && stop.tick < plan.targets.len(),
        "{stop:?}"
    );
    let touch = log
        .frames
        .iter()
        .find_map(|f| f.contacts.first().map(|c| (f.time, *c)));
    assert!(
        touch.is_none(),
        "the robot touched the box: {touch:?}, link {:?}",
        touch.map(|(_, c)| world.robot().kinematics.links()[c.link].name.clone())
    );
    // Every closer of the right hand is closed at the stop.
    let at_stop = log
        .frames
        .iter()
        .find(|f| f.time >= stop.time)
        .expect("a frame at the stop");
    let dofs = &world
        .robot()
        .side(scenes::description::Side::Right)
        .hand_dofs;
    let closed = world.robot().kinematics.dof_limits().1;
    for &d in &dofs[1..] {
        assert!(
            (at_stop.measured[d] - closed[d]).abs() < 0.03,
            "dof {d} at {:.3} of {:.3} rad",
            at_stop.measured[d],
            closed[d]
        );
    }
    // The episode ends one settle time after the stop, and nothing moves meanwhile.
    assert!(
        (log.sim_time - (stop.time + settle)).abs() < 2.0 * plan.control_dt,
        "ended at {:.3} s, stopped at {:.3} s",
        log.sim_time,
        stop.time
    );
    let last = log.frames.last().expect("frames");
    let moved = at_stop
        .measured
        .iter()
        .zip(&last.measured)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(moved < 0.01, "a joint moved {moved:.4} rad after the stop");
    // The plan's clock stays where the check stopped it.
    let stopped_at = stop.tick as f64 * plan.control_dt;
    for f in log.frames.iter().filter(|f| f.time >= stop.time) {
        assert!((f.plan_time - stopped_at).abs() < 1e-9, "{} s", f.plan_time);
    }

    let (_, played, _, _) = preshape_grasp_in(opts(false), 1.5, 0.0, &heavy_block(), &block_away());
    assert!(played.aborted.is_none());
    assert!(
        played.sim_time > log.sim_time + 1.0,
        "without the check the plan plays on: {:.2} s against {:.2} s",
        played.sim_time,
        log.sim_time
    );

    let (_, held, _, _) = preshape_grasp_in(opts(true), 1.5, 0.0, &heavy_block(), &heavy_block());
    assert!(held.aborted.is_none(), "{:?}", held.aborted);
}

/// The right thumb's rotation actuator (the first of the hand's actuators).
fn thumb_rotation(world: &scenes::world::World) -> usize {
    world
        .robot()
        .side(scenes::description::Side::Right)
        .hand_dofs[0]
}

#[test]
fn the_thumb_is_placed_at_the_grasp_angle_before_the_fingers_close() {
    let opts = |thumb_first: bool| ExecOptions {
        record_every: 1,
        thumb_first,
        ..ExecOptions::default()
    };
    let turn = 0.3;
    let (world, first, close) = preshape_grasp_turning(opts(true), 1.5, turn);
    let (_, late, _) = preshape_grasp_turning(opts(false), 1.5, turn);
    let rotation = thumb_rotation(&world);
    let index = hand_dofs(world.robot())[RIGHT_INDEX];
    let start = first.frames[close].measured[rotation];
    // 0.4 s into the grasp (the rotation's rated speed covers 0.3 rad in 0.15 s): placed with
    // the switch, still where it was without it.
    let t = close + (0.4 / world.config().control_dt()) as usize;
    let placed = first.frames[t].measured[rotation];
    assert!(
        (placed - (start + turn)).abs() < 0.03,
        "thumb rotation {placed:.3} rad at 0.4 s, expected {:.3}",
        start + turn
    );
    let unplaced = late.frames[t].measured[rotation];
    assert!(
        (unplaced - start).abs() < 0.01,
        "without the switch the thumb turned to {unplaced:.3} rad (from {start:.3})"
    );
    // The index has moved less than the thumb by then: the thumb is placed first.
    let index_moved = first.frames[t].measured[index] - first.frames[close].measured[index];
    assert!(
        index_moved < placed - start,
        "the index moved {index_moved:.3} rad while the thumb turned {:.3}",
        placed - start
    );
}

#[test]
fn the_grasp_closure_closes_a_finger_the_plan_left_open_to_its_force_limit() {
    // SPEED_SET 250 beyond the plan's target (the default, 25, takes longer to get there):
    // the bound below follows the speed.
    let closure = GraspClosure {
        speed: 0.25,
        ..GraspClosure::default()
    };
    let (world, with, close) = preshape_grasp(Some(closure), 4.0);
    let (_, without, _) = preshape_grasp(None, 4.0);
    assert!(with.health.is_none(), "{:?}", with.health);
    let index_dof = hand_dofs(world.robot())[RIGHT_INDEX];
    let speed = world.robot().kinematics.dof_joint(index_dof).velocity * closure.speed;
    let bound = overshoot_bound(&world, speed, &Rh56Options::default());
    let peak = |l: &scenes::executor::EpisodeLog| {
        l.frames
            .iter()
            .map(|f| f.hand_force[RIGHT_INDEX])
            .fold(f64::MIN, f64::max)
    };
    // Without the closure the plan's open fingers press on nothing.
    assert!(
        peak(&without) < 0.1,
        "the index pressed with {:.3} of its rating without the closure",
        peak(&without)
    );
    // With it the index closes onto the block, stops at the grasp's force limit within the
    // overshoot of its guarded speed, and holds there.
    let p = peak(&with);
    assert!(
        p >= closure.force_limit && p <= closure.force_limit + bound,
        "index peak {p:.3}: expected the limit {} up to its overshoot {bound:.3}",
        closure.force_limit
    );
    let start = with.frames[close].measured[index_dof];
    let end = with.frames.last().unwrap().measured[index_dof];
    assert!(
        end > start + 0.2,
        "the index did not close: {start:.3} -> {end:.3} rad"
    );
    let hold_from = with.frames.len() - 100;
    let q_hold = with.frames[hold_from].measured[index_dof];
    for f in &with.frames[hold_from..] {
        assert!((f.measured[index_dof] - q_hold).abs() < 2e-3);
    }
}

/// The closure's two speeds: a finger the plan leaves open approaches at the approach speed
/// until its force reading shows the touch, then goes on at the guarded speed to the limit.
#[test]
fn the_grasp_closure_slows_from_approach_to_guarded_speed_at_the_touch() {
    let closure = GraspClosure::default();
    let (world, log, close) = preshape_grasp(Some(closure), 6.0);
    assert!(log.health.is_none(), "{:?}", log.health);
    let d = hand_dofs(world.robot())[RIGHT_INDEX];
    let rated = world.robot().kinematics.dof_joint(d).velocity;
    let q = |i: usize| log.frames[i].measured[d];
    let t = |i: usize| log.frames[i].time;
    let touch = (close..log.frames.len())
        .find(|&i| log.frames[i].hand_force[RIGHT_INDEX] >= closure.touch)
        .expect("the index touches the block");
    // Free approach: from the grasp's start to the touch, at the approach speed (the drive
    // lags its command by a few ticks at the start).
    let free = (q(touch) - q(close)) / (t(touch) - t(close));
    let approach = rated * closure.approach_speed;
    assert!(
        free > 0.7 * approach && free < 1.05 * approach,
        "approach at {free:.3} rad/s, expected about {approach:.3}"
    );
    // From a latency after the touch to the force stop, at most the guarded speed.
    let lag = (Rh56Options::default().latency / world.config().control_dt()).ceil() as usize;
    let from = touch + lag + 2;
    let stop = (from..log.frames.len())
        .find(|&i| log.frames[i].hand_force[RIGHT_INDEX] >= closure.force_limit)
        .expect("the index reaches its force limit");
    let guarded = rated * closure.speed;
    // The slow phase lasts long enough to measure (3.8 s when this was written).
    assert!(
        stop > from + 50,
        "the force stop came {} ticks after the touch",
        stop - from
    );
    let v = (q(stop) - q(from)) / (t(stop) - t(from));
    assert!(
        v <= 1.1 * guarded,
        "after the touch at {v:.3} rad/s, expected at most {guarded:.3}"
    );
    let bound = overshoot_bound(&world, approach, &Rh56Options::default());
    let peak = log
        .frames
        .iter()
        .map(|f| f.hand_force[RIGHT_INDEX])
        .fold(f64::MIN, f64::max);
    assert!(
        peak >= closure.force_limit && peak <= closure.force_limit + bound,
        "index peak {peak:.3}: expected the limit {} up to {bound:.3} above it",
        closure.force_limit
    );
}

#[test]
fn a_grasp_outside_the_plan_is_refused() {
    let setup = setup_grasp(&heavy_block()).expect("setup");
    let mut plan = setup.plan.clone();
    plan.grasps = vec![scenes::executor::Grasp {
        side: scenes::description::Side::Left,
        start_tick: 5,
        end_tick: plan.targets.len() + 1,
    }];
    let err = plan.validate(&setup.world).unwrap_err();
    assert!(
        matches!(err, scenes::executor::PlanError::Grasp { index: 0, .. }),
        "{err:?}"
    );
}
