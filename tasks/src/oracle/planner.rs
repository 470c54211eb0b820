//! The oracle planner ([`Oracle`]): transfers, approaches, grasps, carries, pours, pushes and
//! releases as joint targets, from the true poses it is given.

use super::*;
use scenes::shape_query::ShapeQuery;

/// An object held by a hand: where the hand base is relative to the object's frame at grasp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Held {
    pub side: Side,
    /// Object pose when grasped.
    pub object: Isometry3<f64>,
    /// Hand-base pose when grasped.
    pub hand: Isometry3<f64>,
    /// The posture the hand opens to on release.
    pub open: [f64; 6],
    /// Carries turn the object (and the hand) by this about the vertical [rad] (see
    /// [`feasible_grasp`]).
    pub turn: f64,
    /// The grip's approach offset (hand frame, mirrored for the side): the release backs out
    /// along it; `None`: up off the support, then back along the palm normal.
    pub back_out: Option<Vector3<f64>>,
    /// The grip's [`Grip::upright`].
    pub upright: bool,
}

impl Held {
    /// Hand-base pose that puts the held object's frame at `object_to` (the object's pose
    /// relative to the hand is assumed unchanged: the oracle does not re-observe).
    pub fn hand_for(&self, object_to: &Isometry3<f64>) -> Isometry3<f64> {
        *object_to * self.object.inverse() * self.hand
    }
}

/// Why the oracle could not plan.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum OracleError {
    #[error(
        "oracle: no reachable heading to grasp '{object}' with the {side:?} hand (object at {at:.3?}, tilt {tilt:.2} rad)"
    )]
    NoHeading {
        object: String,
        side: Side,
        at: [f64; 3],
        tilt: f64,
    },
    #[error(transparent)]
    Reach(#[from] ReachError),
    #[error(transparent)]
    Plan(#[from] scenes::executor::PlanError),
}

/// The plan under construction, with the oracle's primitives.
pub struct Oracle<'a> {
    pub robot: &'a RobotModel,
    pub plan: PlanBuilder<'a>,
}

impl<'a> Oracle<'a> {
    pub fn new(robot: &'a RobotModel, control_dt: f64, q0: &[f64]) -> Self {
        let mut plan = PlanBuilder::new(robot, control_dt, q0);
        plan.reach_tolerance = REACH_TOLERANCE;
        plan.prefer_margin = Some(JOINT_MARGIN);
        plan.max_joint_speed = JOINT_SPEED;
        Self { robot, plan }
    }

    /// Refuses a straight free-space line that ends with an arm joint nearer than
    /// [`JOINT_MARGIN`] to its limit where the joint-space move would end with that room (the
    /// Cartesian segments that follow need it: bimanual trial 12's reach to the apple ended
    /// with the left arm's joint 1 0.26 rad from its limit, the carry could not follow its
    /// line from there, and its joint-space fallback swung the apple 1 m up and out of the
    /// hand).
    pub(super) fn check_room(
        &self,
        straight: &PlanBuilder,
        side: Side,
        goal: Isometry3<f64>,
        duration: f64,
    ) -> Result<(), String> {
        let room = |q: &[f64]| {
            let (lo, hi) = self.robot.kinematics.dof_limits();
            self.robot
                .side(side)
                .arm_dofs
                .iter()
                .map(|&d| (q[d] - lo[d]).min(hi[d] - q[d]))
                .fold(f64::INFINITY, f64::min)
        };
        let r = room(straight.configuration());
        if r >= JOINT_MARGIN {
            return Ok(());
        }
        let mut joint = self.plan.clone();
        let ok = joint
            .move_palm_joint_space(side, goal, duration, "check")
            .is_ok();
        let rj = room(joint.configuration());
        if ok && rj >= JOINT_MARGIN {
            Err(format!(
                "the line ends {r:.2} rad from a joint limit, a joint-space move {rj:.2} rad"
            ))
        } else {
            Ok(())
        }
    }

    /// Refuses a planned straight segment (ticks from `from` on) that drives an arm joint
    /// faster than [`STRAIGHT_SPEED_FACTOR`] × its rated speed.
    pub(super) fn check_speed(
        &self,
        plan: &PlanBuilder,
        from: usize,
        sides: &[Side],
    ) -> Result<(), String> {
        let (r, d) = peak_speed_ratio(self.robot, plan, from, sides);
        if r > STRAIGHT_SPEED_FACTOR {
            Err(format!(
                "joint '{}' would move at {r:.1} × its rated speed",
                self.robot.kinematics.dof_joint(d).name
            ))
        } else {
            Ok(())
        }
    }

    /// Blends the hand of `side` to `posture` in `duration` or, where that would drive an
    /// actuator faster than its rated speed (the RH56's 2 rad/s), in the time the
    /// minimum-jerk profile (peak speed 1.875 × distance / duration) needs at that speed. The
    /// executor moves actuators at most at their ratings, so a faster hand move lags its plan
    /// (curling to COMPACT in 0.5 s asked for 2.25×, the lemon's 1.31 rad thumb yaw 2.45×).
    pub fn move_hand(&mut self, side: Side, posture: &[f64; 6], duration: f64) {
        let q = self.plan.configuration();
        let kin = &self.robot.kinematics;
        let needed = self
            .robot
            .side(side)
            .hand_dofs
            .iter()
            .zip(posture)
            .map(|(&d, p)| 1.875 * (p - q[d]).abs() / kin.dof_joint(d).velocity)
            .fold(duration, f64::max);
        self.plan.move_hand(side, posture, needed);
    }

    pub(super) fn palm_goal(&self, side: Side, hand: &Isometry3<f64>) -> Isometry3<f64> {
        *hand * base_t_palm(self.robot, side)
    }

    /// Moves the hand base of `side` to `hand` along a straight minimum-jerk path.
    pub fn move_hand_base(
        &mut self,
        side: Side,
        hand: &Isometry3<f64>,
        duration: f64,
        segment: &str,
    ) -> Result<(), ReachError> {
        let g = self.palm_goal(side, hand);
        // Near a limit the per-tick IK can lag the line; a joint-space move to the goal (nearly
        // straight over these short segments) is the fallback.
        self.straight_else_joint(
            |p| {
                p.move_palm(side, g, duration, segment)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            },
            |_, _, _| Ok(()),
            |p| {
                p.move_palm_joint_space(side, g, duration, segment)
                    .map(|_| ())
            },
        )
    }

    /// The plan `straight` makes on a copy of the plan (its ticks from the second argument of
    /// `accept` on) if it succeeds and `accept` passes it, else the joint-space move `joint`
    /// on the plan itself: the oracle's moves are straight where the arm can follow the line.
    fn straight_else_joint(
        &mut self,
        straight: impl FnOnce(&mut PlanBuilder<'a>) -> Result<(), String>,
        accept: impl FnOnce(&Self, &PlanBuilder<'a>, usize) -> Result<(), String>,
        joint: impl FnOnce(&mut PlanBuilder<'a>) -> Result<(), ReachError>,
    ) -> Result<(), ReachError> {
        let mut line = self.plan.clone();
        let from = line.targets().len();
        match straight(&mut line).and_then(|()| accept(self, &line, from)) {
            Ok(()) => self.plan = line,
            Err(_) => joint(&mut self.plan)?,
        }
        Ok(())
    }

    /// Moves the hand base of `side` through free space to `goal`: straight up to the travel
    /// height, across (turning to the goal's orientation) and down, so neither the hand nor
    /// the wrist sweeps low over the table (joint-space paths between distant poses do).
    pub fn transfer(&mut self, side: Side, goal: &Isometry3<f64>) -> Result<(), ReachError> {
        let here = self.plan.link_pose(self.robot.side(side).hand_base);
        let z = here
            .translation
            .z
            .max(goal.translation.z)
            .max(TRAVEL_HEIGHT);
        let at = |p: &Isometry3<f64>, r: UnitQuaternion<f64>| {
            Isometry3::from_parts(Translation3::new(p.translation.x, p.translation.y, z), r)
        };
        let up = at(&here, here.rotation);
        let across = at(goal, goal.rotation);
        let d_up = z - here.translation.z;
        let d_across = (across.translation.vector - up.translation.vector).norm();
        let turn = here.rotation.angle_to(&goal.rotation);
        let d_down = z - goal.translation.z;
        if d_up > 1e-3 {
            self.move_hand_base(
                side,
                &up,
                (1.875 * d_up / TRAVEL_SPEED).max(0.4),
                "transfer",
            )?;
        }
        let t_across = (1.875 * d_across / TRAVEL_SPEED).max(0.6);
        let mut high = Oracle {
            robot: self.robot,
            plan: self.plan.clone(),
        };
        // Turn to the goal's orientation where the hand is (raised), then move across: turning
        // while crossing swept the 20 cm fingers-to-wrist length through tall objects.
        let turned = at(&here, goal.rotation);
        let via_height = high
            .move_hand_base_free(
                side,
                &turned,
                (1.875 * turn / JOINT_SPEED).max(0.6),
                "transfer",
            )
            .and_then(|_| high.move_hand_base_free(side, &across, t_across, "transfer"))
            .and_then(|_| {
                if d_down > 1e-3 {
                    high.move_hand_base(
                        side,
                        goal,
                        (1.875 * d_down / TRAVEL_SPEED).max(0.4),
                        "transfer",
                    )
                } else {
                    Ok(())
                }
            });
        match via_height {
            Ok(()) => self.plan = high.plan,
            // The goal's orientation may be out of reach at the travel height: go there
            // directly from above the start instead.
            Err(_) => self.move_hand_base_free(side, goal, t_across, "transfer")?,
        }
        Ok(())
    }

    /// Moves the hand base of `side` to `hand` in free space: straight if the arm can follow
    /// the line within its rated joint speeds ([`STRAIGHT_SPEED_FACTOR`]), else by a
    /// joint-space motion.
    pub fn move_hand_base_free(
        &mut self,
        side: Side,
        hand: &Isometry3<f64>,
        duration: f64,
        segment: &str,
    ) -> Result<(), ReachError> {
        let g = self.palm_goal(side, hand);
        // A straight line if the arm can follow it, else a joint-space move.
        self.straight_else_joint(
            |p| {
                p.move_palm(side, g, duration, segment)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            },
            |o, line, from| {
                o.check_speed(line, from, &[side])
                    .and_then(|()| o.check_room(line, side, g, duration))
            },
            |p| {
                p.move_palm_joint_space(side, g, duration, segment)
                    .map(|_| ())
            },
        )
    }

    /// Preshape, approach from the palm side, close: a grasp of the object at `object` with
    /// `grip`. With the object's `shape` and a grip's [`Grip::approach_clearance`], the
    /// preshape's digits first open until they clear the object at the grasp pose
    /// ([`Oracle::clear_preshape`]).
    pub fn grasp(
        &mut self,
        side: Side,
        name: &str,
        object: &Isometry3<f64>,
        grip: &Grip,
        psi: f64,
        shape: Option<&ShapeQuery>,
    ) -> Result<Held, OracleError> {
        let g = grasp_pose(side, object, grip, psi);
        let preshape = match (grip.approach_clearance, shape) {
            (Some(c), Some(shape)) => {
                self.clear_preshape(side, &g, &grip.preshape, shape, object, c)
            }
            _ => grip.preshape,
        };
        self.plan.phase(&format!("reach {name}"));
        // Travel with the fingers curled (a 21 cm open hand turning near the table knocked
        // tall objects over), open to the preshape above the pre-grasp, then go straight
        // down to it: a joint-space path from far away can sweep low over the table.
        self.move_hand(side, &COMPACT, 0.5);
        let pre = pregrasp_for(side, grip, &g);
        let above = above_pregrasp(grip, &pre);
        self.transfer(side, &above)?;
        self.move_hand(side, &preshape, 0.5);
        self.move_hand_base(side, &pre, 0.8, "pre-grasp")?;
        if grip.approach_from.is_none() {
            self.move_hand_base(
                side,
                &approach(grip.style, &g, 0.75 * STANDOFF, 0.0),
                0.5,
                "pre-grasp",
            )?;
        }
        self.move_hand_base(side, &g, 1.0, "grasp")?;
        self.plan.phase(&format!("grasp {name}"));
        self.move_hand(side, &grip.closed, grip.close_time);
        self.plan.hold(0.4);
        Ok(Held {
            side,
            object: *object,
            hand: g,
            open: grip.release,
            turn: 0.0,
            back_out: grip.approach_from.map(|a| mirror(side, a)),
            upright: grip.upright,
        })
    }

    /// `preshape` with each digit opened, [`CLEARANCE_STEP`] at a time down to its lower
    /// limit, until the digit is at least `clearance` from the object (`shape` at `object`)
    /// with the hand base of `side` at the grasp pose `g` ([`Oracle::digit_distance`]). The
    /// thumb opens its pitch, then its yaw; a finger its one actuator.
    pub fn clear_preshape(
        &self,
        side: Side,
        g: &Isometry3<f64>,
        preshape: &[f64; 6],
        shape: &ShapeQuery,
        object: &Isometry3<f64>,
        clearance: f64,
    ) -> [f64; 6] {
        let (lo, _) = self.robot.kinematics.dof_limits();
        let dofs = &self.robot.side(side).hand_dofs;
        let mut posture = *preshape;
        for digit in 0..5 {
            let actuators: &[usize] = if digit == 0 { &[1, 0] } else { &[digit + 1] };
            for &a in actuators {
                while posture[a] > lo[dofs[a]]
                    && self.digit_distance(side, g, &posture, digit, shape, object) < clearance
                {
                    posture[a] = (posture[a] - CLEARANCE_STEP).max(lo[dofs[a]]);
                }
            }
        }
        posture
    }

    /// Distance [m] from the links of `digit` (0 thumb, 1 index … 4 pinky: the links from
    /// its tip up to the hand base) to the object (`shape` at `object`) with the hand of
    /// `side` in `posture` and its base at `g`; 0 where they overlap.
    pub fn digit_distance(
        &self,
        side: Side,
        g: &Isometry3<f64>,
        posture: &[f64; 6],
        digit: usize,
        shape: &ShapeQuery,
        object: &Isometry3<f64>,
    ) -> f64 {
        let robot = self.robot;
        let chain = robot.side(side);
        let kin = &robot.kinematics;
        let mut q = self.plan.configuration().to_vec();
        for (&d, &p) in chain.hand_dofs.iter().zip(posture) {
            q[d] = p;
        }
        let poses = kin.fk(&q);
        let base = poses[chain.hand_base];
        let mut nearest = f64::INFINITY;
        let mut link = chain.fingertips[digit];
        while link != chain.hand_base {
            let at = g * base.inverse() * poses[link];
            for (off, prim) in &kin.links()[link].collisions {
                if let Some(d) = shape.primitive_distance(object, &(at * off), prim) {
                    nearest = nearest.min(d);
                }
            }
            let Some(j) = kin.links()[link].parent_joint else {
                panic!(
                    "the {side:?} fingertip link {} does not descend from the hand base",
                    kin.links()[chain.fingertips[digit]].name
                );
            };
            link = kin.joints()[j].parent;
        }
        nearest
    }

    /// Lifts each held object by its `lift`, carries it above its `to` and lowers it there
    /// (position; each hand keeps its orientation so the objects stay upright). Several
    /// entries move together (bimanual), timed by the longest path.
    pub fn carry(
        &mut self,
        moves: &[(Held, Isometry3<f64>, f64, f64)],
        name: &str,
        speed: f64,
    ) -> Result<(), ReachError> {
        // Where the arm cannot put the object exactly at its target (the object sits in the
        // hand a little off its planned place), it may put it up to the step's slack nearer
        // the arm's shoulder or to either side.
        let mut first_err = None;
        for shift in shifts(moves.iter().map(|m| m.3).fold(f64::INFINITY, f64::min)) {
            let mut attempt = Oracle {
                robot: self.robot,
                plan: self.plan.clone(),
            };
            match attempt.carry_shifted(moves, name, speed, shift) {
                Ok(()) => {
                    self.plan = attempt.plan;
                    return Ok(());
                }
                Err(e) => {
                    first_err.get_or_insert(e);
                }
            }
        }
        Err(first_err.expect("at least the unshifted attempt ran"))
    }

    pub(super) fn carry_shifted(
        &mut self,
        moves: &[(Held, Isometry3<f64>, f64, f64)],
        name: &str,
        speed: f64,
        shift: [f64; 2],
    ) -> Result<(), ReachError> {
        let mut lifts = vec![];
        let mut overs = vec![];
        let mut downs = vec![];
        let (mut t_lift, mut t_carry) = (0.6f64, 0.6f64);
        for (held, to, lift, _) in moves {
            let side = held.side;
            let here = self.plan.link_pose(self.robot.side(side).hand_base);
            // Shift axes: towards the arm's shoulder and across.
            let shoulder = self
                .plan
                .link_pose(self.robot.side(side).shoulder)
                .translation
                .vector;
            let d = super::script::place_shift(&shoulder, to, shift);
            let carried = carried_hand(&held.hand, &held.object, to, held.turn, held.upright);
            let target = Isometry3::from_parts(
                Translation3::from(carried.translation.vector + d - Vector3::z() * PLACE_PRESS),
                carried.rotation,
            );
            let up = Vector3::z() * *lift;
            let lift_to = Isometry3::from_parts(
                Translation3::from(here.translation.vector + up),
                held.hand.rotation,
            );
            let over = Isometry3::from_parts(
                Translation3::from(target.translation.vector + up),
                target.rotation,
            );
            let dist = (over.translation.vector - lift_to.translation.vector).norm();
            t_lift = t_lift.max(lift / speed);
            t_carry = t_carry.max(1.875 * dist / speed);
            lifts.push((side, self.palm_goal(side, &lift_to)));
            overs.push((side, self.palm_goal(side, &over)));
            downs.push((side, self.palm_goal(side, &target)));
        }
        self.plan.phase(&format!("lift {name}"));
        self.palms_straight_or_joint(&lifts, t_lift, "lift")?;
        self.plan.phase(&format!("carry {name}"));
        // Straight if the arm can follow the line at this height, else a joint-space move
        // (free space above everything).
        self.palms_straight_or_joint(&overs, t_carry, "carry")?;
        self.plan.phase(&format!("place {name}"));
        self.palms_straight_or_joint(&downs, t_lift, "place")?;
        self.plan.hold(0.3);
        Ok(())
    }

    /// Several palms along straight lines if the arms can follow them, else joint space.
    pub(super) fn palms_straight_or_joint(
        &mut self,
        goals: &[(Side, Isometry3<f64>)],
        duration: f64,
        segment: &str,
    ) -> Result<(), ReachError> {
        self.straight_else_joint(
            |p| {
                p.move_palms(goals, duration, segment)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            },
            |_, _, _| Ok(()),
            |p| {
                p.move_palms_joint_space(goals, duration, segment)
                    .map(|_| ())
            },
        )
    }

    /// Pours from the held object: lifts it, carries it upright to where the wrist roll puts
    /// its mouth over `over` (see [`pour_hand_poses`]), rolls in four steps, holds, rolls back.
    #[allow(clippy::too_many_arguments)]
    pub fn pour(
        &mut self,
        held: &Held,
        name: &str,
        mouth: &Vector3<f64>,
        over: &nalgebra::Point3<f64>,
        angle: f64,
        hold: f64,
    ) -> Result<(), ReachError> {
        let side = held.side;
        let (upright, rolled) = pour_hand_poses(&held.hand, &held.object, mouth, over, angle);
        let here = self.plan.link_pose(self.robot.side(side).hand_base);
        let lift = Isometry3::from_parts(
            Translation3::from(here.translation.vector + Vector3::z() * POUR_LIFT),
            here.rotation,
        );
        let above = Isometry3::from_parts(
            Translation3::new(
                upright.translation.x,
                upright.translation.y,
                upright.translation.z.max(lift.translation.z),
            ),
            upright.rotation,
        );
        self.plan.phase(&format!("lift {name}"));
        self.move_hand_base(side, &lift, 0.8, "lift")?;
        self.plan.phase(&format!("carry {name}"));
        let d = (above.translation.vector - lift.translation.vector).norm();
        self.move_hand_base_free(side, &above, (1.875 * d / CARRY_SPEED).max(0.8), "carry")?;
        self.move_hand_base(side, &upright, 0.6, "carry")?;
        self.plan.phase(&format!("pour {name}"));
        let segments = 4;
        for k in 1..=segments {
            let r = upright
                .rotation
                .slerp(&rolled.rotation, k as f64 / segments as f64);
            let pose = Isometry3::from_parts(upright.translation, r);
            self.move_hand_base(side, &pose, POUR_TIME / segments as f64, "pour")?;
        }
        self.plan.hold(hold);
        self.plan.phase(&format!("unpour {name}"));
        for k in (0..segments).rev() {
            let r = upright
                .rotation
                .slerp(&rolled.rotation, k as f64 / segments as f64);
            let pose = Isometry3::from_parts(upright.translation, r);
            self.move_hand_base(side, &pose, POUR_TIME / segments as f64, "unpour")?;
        }
        Ok(())
    }

    /// Pushes with the front of the fist (fingers curled, palm down, knuckles leading) from
    /// `contact` (a point on the pushed face) along `direction` by `distance`, then backs off.
    /// The palm-down, fingers-forward pose is the arm's most comfortable one at the table
    /// front; a flat vertical palm facing forward was unreachable there.
    pub fn push(
        &mut self,
        side: Side,
        name: &str,
        contact: &Vector3<f64>,
        direction: &Vector3<f64>,
        distance: f64,
    ) -> Result<(), ReachError> {
        // The curled fingers' backs face forward FIST_FRONT along the hand's z and span the
        // first ~35 mm below the hand base; the contact is met 15 mm below the base.
        let d = Vector3::new(direction.x, direction.y, 0.0).normalize();
        let [pre, touch, end] = push_poses(side, contact, direction, distance);
        self.plan.phase(&format!("reach {name}"));
        self.move_hand(side, &FIST, 0.6);
        self.transfer(side, &pre)?;
        self.move_hand_base(side, &touch, 0.6, "pre-push")?;
        self.plan.phase(&format!("push {name}"));
        self.move_hand_base(side, &end, (distance / 0.08).max(1.0), "push")?;
        self.plan.phase(&format!("withdraw {name}"));
        let back = Isometry3::from_parts(
            Translation3::from(end.translation.vector - d * 0.08),
            end.rotation,
        );
        self.move_hand_base(side, &back, 0.6, "withdraw")?;
        Ok(())
    }

    /// Opens the hand and backs the palm away from the object, then up.
    pub fn release(&mut self, held: &Held, name: &str) -> Result<(), ReachError> {
        let side = held.side;
        let c = self.robot.side(side);
        let here = self.plan.link_pose(c.hand_base);
        self.plan.phase(&format!("release {name}"));
        self.move_hand(side, &held.open, 0.6);
        self.plan.hold(0.3);
        if let Some(a) = held.back_out {
            let back = Isometry3::from_parts(
                Translation3::from(
                    here.translation.vector - here.rotation * a + Vector3::z() * PLACE_PRESS,
                ),
                here.rotation,
            );
            self.move_hand_base(side, &back, 0.8, "retreat")?;
            let up = Isometry3::from_parts(
                Translation3::from(back.translation.vector + Vector3::z() * 0.08),
                here.rotation,
            );
            self.move_hand_base(side, &up, 0.6, "retreat")?;
            return Ok(());
        }
        // Straight up first, out of any container the object was put in (backing off sideways
        // inside the drawer jammed the fingers against its wall), then back.
        let lifted = pregrasp(&here, 0.0, RETREAT_RISE);
        self.move_hand_base(side, &lifted, 0.8, "retreat")?;
        let back = pregrasp(&here, 0.08, RETREAT_RISE);
        self.move_hand_base(side, &back, 0.6, "retreat")?;
        Ok(())
    }
}
