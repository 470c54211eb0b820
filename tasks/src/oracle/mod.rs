//! The privileged oracle's motion primitives: a scripted grasp–carry–release controller that
//! reads the true object poses (it is a test fixture proving each task solvable and each
//! predicate right, never a method and never a table row). It produces joint targets with the
//! kinematic model's IK; the executor plays them with real contacts, so a grasp holds only if
//! friction holds it.
//!
//! Grasps ([`Grip`]): the side wrap measured in `scenes::scenario` (palm vertical against a
//! box, fingers curling round its far side; boxes up to ~45 mm thick) and the opposed-thumb
//! grasp ([`Grip::opposed`]) for round objects and the bottle (palm on the object, thumb
//! opposed, fingers just past contact, the object entering along the thumb's line). Motions:
//! free-space transfers at a safe height with curled fingers, straight approaches, carries
//! that keep the hand's orientation (with a little placing slack), pours by the wrist roll,
//! fist pushes, releases that rise out of containers. Straight segments fall back to joint-
//! space moves where the per-tick IK cannot follow the line, and free-space ones also where
//! it would spin a joint at more than twice its rated speed (a line past the wrist
//! singularity) or end next to a joint limit. Hand posture changes take at least the time the
//! fingers need at their rated speed (the executor would otherwise play them late).
//! [`run_script`] plays a task's steps closed-loop on the true poses.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use scenes::description::Side;
use scenes::robot::RobotModel;
use scenes::script::{PlanBuilder, ReachError};

/// Gap between the palm centre frame's origin and the surface the object rests against, along
/// the palm normal [m] (measured for the power grasp: the 29 mm box centre at 35 mm).
pub const PALM_SURFACE: f64 = 0.0205;
/// Where the grasped object's centre sits along the fingers (hand z) and across them (hand y)
/// in the hand-base frame [m] (power-grasp geometry: between the proximal and middle phalanges).
pub const GRIP_ALONG_FINGERS: f64 = 0.135;
pub const GRIP_ACROSS_FINGERS: f64 = -0.005;
/// Hand postures (thumb yaw, thumb pitch, index, middle, ring, pinky) [rad]: open with the
/// thumb a little bent (so it passes under the object; the side wrap opens it further where it
/// would come nearer the box than [`Grip::approach_clearance`]), and the power wrap's target (fingers
/// at their limit: each stops on the object and squeezes with its motor's stiffness).
pub const PRESHAPE: [f64; 6] = [0.0, 0.3, 0.0, 0.0, 0.0, 0.0];
/// How far a side grip's hand rises straight up after letting go [m] (clears the 10 cm drawer
/// walls).
const RETREAT_RISE: f64 = 0.12;
/// Hand posture for free-space travel: fingers curled to 1.2 rad, thumb along the index.
pub const COMPACT: [f64; 6] = [0.0, 0.0, 1.2, 1.2, 1.2, 1.2];
/// A fist for pushing: fingers at their limit, thumb folded beside the index.
pub const FIST: [f64; 6] = [0.0, 0.3, 1.47, 1.47, 1.47, 1.47];
/// The fist's front along the hand's z from the hand base (MCP joints at 0.137 m plus the
/// finger's half thickness) [m], and how far below the base the pushed point is met [m].
const FIST_FRONT: f64 = 0.147;
const FIST_CONTACT_DROP: f64 = 0.015;
/// Fully open (release: the thumb lifts off too, so backing away does not drag the object).
pub const OPEN: [f64; 6] = [0.0; 6];
pub const WRAP: [f64; 6] = [0.0, 0.6, 1.47, 1.47, 1.47, 1.47];
/// How far below the nominal place pose the hand goes [m]: the object sags and tilts a little
/// in the grip, so the hand presses it onto its support until it stands square.
const PLACE_PRESS: f64 = 0.01;
/// Height above the grasp and place poses that layouts check for reach [m] (the carries lift
/// 5–17 cm).
const CHECK_LIFT: f64 = 0.12;
/// Largest IK position error the oracle accepts on a path [m].
const REACH_TOLERANCE: f64 = 8e-3;
/// Free-space moves choose IK solutions at least this far from every joint limit when they
/// can [rad] (the Cartesian segments that follow then have room).
const JOINT_MARGIN: f64 = 0.3;
/// Peak joint speed of the oracle's joint-space moves [rad/s] (a third of the RM65's joint
/// speeds; calm motions keep the fingers from whipping).
const JOINT_SPEED: f64 = 1.0;
/// A straight free-space segment ([`Oracle::move_hand_base_free`]) is refused, and the move
/// made in joint space, where its per-tick IK commands an arm joint faster than this multiple
/// of the joint's rated (URDF) speed: the line then passes near a singularity (the wrist's,
/// joint 5 through 0, where joints 4 and 6 spin in opposite senses; bimanual trials 0 and 6
/// commanded 30–65 rad/s there, and the health monitor stopped them at 17 rad/s). Approaches,
/// lifts and places keep their lines: with the check on those too, a place fell back to a
/// joint-space move into another IK branch that swung both fruit up and out (bimanual trials
/// 5 and 8). Twice the rating, not once: ordinary lines reach 1.4× (tracked well), and
/// refusing those sent a drawer_close reach through a large joint-space reconfiguration
/// (trial 15: a finger speed spike).
const STRAIGHT_SPEED_FACTOR: f64 = 2.0;

/// The fastest arm joint of `sides` over the plan's ticks from `from` on, as a multiple of its
/// rated speed, with its configuration index.
fn peak_speed_ratio(
    robot: &RobotModel,
    plan: &PlanBuilder,
    from: usize,
    sides: &[Side],
) -> (f64, usize) {
    let t = plan.targets();
    let dt = plan.control_dt();
    let mut peak = (0.0, 0);
    for k in from.max(1)..t.len() {
        for s in sides {
            for &d in &robot.side(*s).arm_dofs {
                let r = (t[k][d] - t[k - 1][d]).abs() / dt / robot.kinematics.dof_joint(d).velocity;
                if r > peak.0 {
                    peak = (r, d);
                }
            }
        }
    }
    peak
}

/// Free-space transfers rise to at least this hand-base height [m] (the wrist then clears the
/// 105 mm cartons) and move at this peak speed [m/s].
const TRAVEL_HEIGHT: f64 = 0.20;
const TRAVEL_SPEED: f64 = 0.3;
/// Free-space moves end this far above the pre-grasp [m] (clear of the tallest objects).
const APPROACH_HEIGHT: f64 = 0.12;
/// Pre-grasp stand-off along the palm normal [m], and how high above the grasp it starts.
const STANDOFF: f64 = 0.08;
const STANDOFF_RISE: f64 = 0.03;

fn frame(x: Vector3<f64>, y: Vector3<f64>, z: Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(
        &[x, y, z],
    )))
}

mod grip;
mod planner;
mod script;

pub use grip::*;
pub use planner::*;
pub use script::*;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_upright_carry_takes_out_the_objects_tilt() {
        // The object tilted 0.15 rad about x in the hand, its origin 5 cm below the hand base.
        let object = Isometry3::from_parts(
            Translation3::new(0.4, -0.3, 0.05),
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.15),
        );
        let hand = Isometry3::from_parts(
            Translation3::new(0.42, -0.3, 0.10),
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.4),
        );
        let to = Isometry3::translation(0.5, -0.2, 0.0);
        for turn in [0.0, 0.5] {
            for upright in [false, true] {
                let moved = carried_hand(&hand, &object, &to, turn, upright);
                // Where the object arrives: the hand's motion applied to it.
                let arrived = moved * hand.inverse() * object;
                assert!((arrived.translation.vector - to.translation.vector).norm() < 1e-12);
                let tilt = (arrived.rotation * Vector3::z()).angle(&Vector3::z());
                if upright {
                    assert!(tilt < 1e-9, "still tilted {tilt} rad");
                } else {
                    assert!((tilt - 0.15).abs() < 1e-9, "tilt {tilt} rad changed");
                }
            }
        }
    }

    #[test]
    fn the_side_wraps_preshape_keeps_its_digits_clear_of_the_box() {
        use scenes::shape_query::ShapeQuery;
        let robot = RobotModel::project_default();
        let o = Oracle::new(&robot, 0.01, &robot.home_configuration());
        let at = Isometry3::new(Vector3::new(0.4, -0.3, 0.0), Vector3::z() * 0.3);
        for side in Side::BOTH {
            for (spec, grip) in [
                (
                    scenes::library::carton("carton", at),
                    crate::sequential_place::carton_grip(),
                ),
                (
                    scenes::library::medicine_box(at),
                    crate::drawer_close::box_grip(),
                ),
            ] {
                let shape = ShapeQuery::new(&spec.shape).unwrap();
                let c = grip
                    .approach_clearance
                    .expect("a side wrap clears its digits");
                let psi = headings(side, &at, &grip)[0];
                let g = grasp_pose(side, &at, &grip, psi);
                let cleared = o.clear_preshape(side, &g, &grip.preshape, &shape, &at, c);
                let dist = |p: &[f64; 6], d| o.digit_distance(side, &g, p, d, &shape, &at);
                for digit in 0..5 {
                    assert!(
                        dist(&cleared, digit) >= c,
                        "{} {side:?}: digit {digit} {:.4} m from the box",
                        spec.name,
                        dist(&cleared, digit)
                    );
                }
                // Only opened, and no more than needed: a step back towards the preshape
                // brings the thumb nearer than the clearance.
                assert!(cleared.iter().zip(&grip.preshape).all(|(a, b)| a <= b));
                if cleared[1] < grip.preshape[1] {
                    let mut back = cleared;
                    back[1] += CLEARANCE_STEP;
                    assert!(
                        dist(&back, 0) < c,
                        "{}: opened further than needed",
                        spec.name
                    );
                }
            }
        }
        // The carton (105 mm tall) is the case the clearance is for: the 0.3 rad thumb of the
        // plain preshape touches its face at the grasp pose.
        let grip = crate::sequential_place::carton_grip();
        let spec = scenes::library::carton("carton", at);
        let shape = ShapeQuery::new(&spec.shape).unwrap();
        let g = grasp_pose(
            Side::Right,
            &at,
            &grip,
            headings(Side::Right, &at, &grip)[0],
        );
        assert!(o.digit_distance(Side::Right, &g, &grip.preshape, 0, &shape, &at) < 1e-3);
    }

    #[test]
    fn a_palm_push_puts_the_palm_face_on_the_contact() {
        let robot = RobotModel::project_default();
        let contact = Vector3::new(0.45, -0.15, 0.07);
        let dir = Vector3::new(1.0, 0.2, 0.3);
        let d = Vector3::new(1.0, 0.2, 0.0).normalize();
        let b2p = base_t_palm(&robot, Side::Right);
        for sign in [1.0, -1.0] {
            let [before, at, after] =
                palm_push_poses(&robot, Side::Right, &contact, &dir, 0.15, sign);
            let palm = |b: &Isometry3<f64>| *b * b2p;
            let p = palm(&at);
            // Palm normal along the level push direction, fingers level and across it.
            assert!((p.rotation * Vector3::x() - d).norm() < 1e-9);
            let fingers = p.rotation * Vector3::z();
            assert!(fingers.z.abs() < 1e-9 && fingers.dot(&d).abs() < 1e-9);
            assert!((fingers - Vector3::z().cross(&d) * sign).norm() < 1e-9);
            // The palm face (half a palm thickness in front of its centre) 1 cm before the
            // contact, 8 cm before it at the start and the push distance past it at the end.
            let face = |b: &Isometry3<f64>| palm(b).translation.vector + d * PALM_HALF_THICKNESS;
            assert!((face(&at) - (contact - d * 0.01)).norm() < 1e-9);
            assert!((face(&before) - (contact - d * 0.08)).norm() < 1e-9);
            assert!((face(&after) - (contact + d * 0.15)).norm() < 1e-9);
        }
    }
}
