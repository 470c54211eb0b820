//! ObjRetarget's parameters and ablation switches, every weight a named constant with its
//! source: the paper's value where it gives one (it gives none of the λs or w_f; δ is the
//! perception model's, see `tasks::perception`), otherwise our reasoning, stated here.

use crate::retargeter::Switch;
use crate::solver::LmOptions;
use crate::vector_hand::VectorHandConfig;

/// The switches (the CLI's `--ablate`). The paper's four module ablations and their pair
/// `init-retarget` come first; `grip-closure`, `thumb-preshape`, `palm-clearance`,
/// `place-clearance`, `approach-clearance`, `table-clearance` and `release-opening` turn off
/// our seven additions (`super::grip`, the thumb preshape, the approach clearance and the
/// release opening of the module doc, `super::adapt`'s palm clearance and its place clearance,
/// `super::arm`'s table clearance), which are not the paper's, so their contribution can be
/// measured (the place clearance is part of the palm clearance: `palm-clearance` off turns it
/// off too).
pub const SWITCHES: [Switch; 12] = [
    Switch {
        id: "arm-init",
        what: "the arm initialization: the refinement starts from the home configuration at every frame",
    },
    Switch {
        id: "hand-init",
        what: "the hand initialization: the open hand outside contact and as the polytope solve's start",
    },
    Switch {
        id: "hand-geometry",
        what: "the polytope hand model: step 2's vector retargeting throughout",
    },
    Switch {
        id: "arm-plane",
        what: "the arm-plane term (lambda_p = 0)",
    },
    Switch {
        id: "init-retarget",
        what: "arm-init and hand-init together",
    },
    Switch {
        id: "grip-closure",
        what: "ours: closing each contacting finger onto the observed object while it is held",
    },
    Switch {
        id: "thumb-preshape",
        what: "ours: setting the thumb's yaw 1 s before a grasp",
    },
    Switch {
        id: "palm-clearance",
        what: "ours: backing the palm off objects the human palm only touched (with place-clearance)",
    },
    Switch {
        id: "place-clearance",
        what: "ours: sliding the carrying hand along its fingers until the hand base clears the tray's rim",
    },
    Switch {
        id: "approach-clearance",
        what: "ours: opening, before a grasp, the fingers the plan puts 2 mm into the object",
    },
    Switch {
        id: "table-clearance",
        what: "ours: keeping the arm links 1 cm above the table",
    },
    Switch {
        id: "release-opening",
        what: "ours: keeping the hand at least as open as its preshape after a release",
    },
];

/// λ_ori of L_ref [m²/rad²]: an orientation error of 0.2 rad weighs like 4 cm of position
/// (the project's IK weighting, `direct::ROTATION_WEIGHT` squared). Not given by the paper.
pub const LAMBDA_ORI: f64 = 0.04;
/// λ_tip of L_ref (per fingertip, five tips): fingertip consistency at a fifth of the wrist's
/// position weight each, so together the tips weigh like the wrist. Not given by the paper.
pub const LAMBDA_TIP: f64 = 0.2;
/// Warm-start pull of the per-frame initialization towards the previous frame [m²/rad²]
/// (the weight `scenes::ik` uses for its rest posture, 1e-3 rad⁻¹ per residual, squared is
/// 1e-6; we use a slightly stronger 1e-4 so consecutive frames stay on one IK branch).
pub const LAMBDA_WARM: f64 = 1e-4;
/// λ_R of L_task [m²/rad²]: as λ_ori.
pub const LAMBDA_R: f64 = 0.04;
/// λ_p of the arm-plane term: a fully flipped plane (1 − n·n_ref = 2) at full weight costs
/// 2e-3, like 4.5 cm of wrist error; a 90° deviation like 3 cm. The prior should win only
/// where the task leaves freedom (the 6-DoF arm tracking a 6-D pose has little). Not given by
/// the paper.
pub const LAMBDA_P: f64 = 1e-3;
/// λ_s of the smoothness term [m²/rad²] per frame at the demonstration's 30 Hz: with a
/// 0.5 m lever the term is a low-pass with corner 0.5/(Δt·√λ_s)/2π ≈ 7.5 Hz, above the
/// 1–3 Hz of human reaching, so it removes frame-to-frame jitter without lagging the motion.
pub const LAMBDA_S: f64 = 0.1;
/// Arm-plane weight law w(t) = w_v · w_c (ours; the paper says only "high in large, fast
/// motion, low in fine contact manipulation"): w_v = v⊥²/(v⊥² + V0²) with v⊥ the reference
/// wrist speed perpendicular to the shoulder–wrist line (the quantity that makes n_ref
/// defined), V0 = 0.1 m/s (a slow reach); w_c = min(1, d/D0) with d the hand–object
/// interaction distance of the frame, D0 = 0.1 m (about a hand length away).
pub const PLANE_SPEED_V0: f64 = 0.1;
/// See [`PLANE_SPEED_V0`].
pub const PLANE_CONTACT_D0: f64 = 0.1;
/// Half-window [frames] of the central difference that estimates the reference wrist velocity
/// (±3 frames = ±0.1 s at 30 Hz, so perception jitter does not swing n_ref).
pub const VELOCITY_HALF_WINDOW: usize = 3;
/// λ of L(T_f) = L_edge + λ L_pose: both are squared lengths [m²], weighted equally. Not given
/// by the paper.
pub const LAMBDA_POSE: f64 = 1.0;
/// w_f per finger (thumb … pinky): equal. Not given by the paper.
pub const FINGER_WEIGHTS: [f64; 5] = [1.0; 5];
/// Pull of the polytope solve towards the previous frame's hand command [m²/rad²]:
/// dex-retargeting's `normal_delta` 4e-3 (the same temporal regularization as the vector
/// retargeting), which also holds actuators no tetrahedron constrains.
pub const LAMBDA_HAND_PREVIOUS: f64 = 4e-3;
/// Object-pose adaptation: candidate anchors are blended with Shepard weights
/// 1/(d + ANCHOR_SOFTENING)^ANCHOR_POWER on their distance d (inverse-distance weighting,
/// Shepard 1968; the power 2 is the usual choice, the 1 cm softening keeps contact finite).
pub const ANCHOR_POWER: i32 = 2;
/// See [`ANCHOR_POWER`] [m].
pub const ANCHOR_SOFTENING: f64 = 0.01;
/// The distance [m] the shoulder-mapped demonstration counts as in the anchor blend: objects
/// nearer than this dominate, farther ones give way to the demonstration (15 cm, about a hand
/// length and a half: where a reach starts to aim at its object).
pub const FREE_SPACE_DISTANCE: f64 = 0.15;
/// An object counts as carried during a contact event when its tracked demo pose moves more
/// than this [m] over the event (three times the tracker's 7 mm noise would be 2 cm; moved
/// objects move decimetres, so 3 cm separates them).
pub const CARRY_MOTION: f64 = 0.03;
/// Height [m] above the table plane below which the reference lifts the hand (palm centre
/// and fingertips at the step-2 hand command): 1 cm, the order of the physics' contact
/// skin and the finger pads' thickness, so a resting hand hovers instead of pressing.
pub const TABLE_CLEARANCE: f64 = 0.01;
/// Palm clearance (ours, `super::adapt`): the gap [m] the robot's palm and wrist (the hand
/// base's collision shapes) keep from the objects' models where the human palm would put
/// them inside (the robot palm is 39 mm thick and 95 mm long, `scenes::description`; the
/// human palm 26 mm thick, `scenes::human::PALM_HALF_THICKNESS`). 2 mm: the palm ends at
/// the surface rather than pressing on it.
pub const PALM_CLEARANCE: f64 = 0.002;
/// Place clearance (ours, part of the palm clearance, `super::adapt`): a hand carrying an
/// object moves along its fingers' horizontal direction, in steps of this [m], up to
/// [`PLACE_SHIFT_MAX`], until its hand base clears the other objects (the container it puts
/// the object in), and these moves are spread to the frames around them at
/// [`PLACE_SHIFT_SPEED`].
pub const PLACE_SHIFT_STEP: f64 = 0.002;
/// See [`PLACE_SHIFT_STEP`] [m].
pub const PLACE_SHIFT_MAX: f64 = 0.04;
/// See [`PLACE_SHIFT_STEP`] [m/s].
pub const PLACE_SHIFT_SPEED: f64 = 0.1;
/// At most this many corrections per frame (see `adapt`).
pub const PALM_BACKOFF_ITERATIONS: usize = 4;
/// A correction shorter than this [m] ends the iteration.
pub const PALM_BACKOFF_TOLERANCE: f64 = 1e-4;
/// Table clearance (ours, `super::arm::RefineProblem`): the height [m] the arm's links
/// outside the hand keep above the table plane in the refinement. 1 cm, as
/// [`TABLE_CLEARANCE`] (the contact skin): the links pass over the table, not along it.
pub const ARM_TABLE_CLEARANCE: f64 = 0.01;
/// Weight of the table clearance's squared intrusion [1]: 100, so a link 1 cm too low costs
/// what a 10 cm miss of the reference does; the table is an obstacle the arm cannot pass
/// through (measured: drawer_close's demo layout put the right wrist link 7.5 cm into the
/// table for the fingers-up push, where the human's short wrist stays above it), not a
/// preference to trade against centimetres of tracking.
pub const LAMBDA_TABLE: f64 = 100.0;
/// Approach clearance (ours, see the `super` module doc): before a grasp the grasped object's
/// observed points may reach this far [m] into a finger (the grip closure's finger model,
/// `super::grip`): the finger on the object's surface, not through it.
pub const APPROACH_PENETRATION: f64 = 0.002;
/// A carried object has been lifted once its tracked demo pose moved this far from where its
/// contact event began [m] (a third of `CARRY_MOTION`); the grasp is where that motion began
/// (`adapt::Adapted::holds`).
pub const LIFT_MOTION: f64 = 0.01;
/// At each grasp (where the lift begins) and release (the event's last frame) of a carried
/// object the scheduler holds the arm while the hand moves to its command at
/// [`HOLD_HAND_SPEED`] of its rated speed, plus this
/// settle time [s] (the finger servos' step response, ~0.2 s at k = 5 N·m/rad with the URDF
/// inertias, rounded up).
pub const HOLD_SETTLE: f64 = 0.3;
/// During a grasp or release hold the hand moves at this fraction of its rated speed (ours;
/// the default of [`ObjRetargetConfig::hold_hand_speed`], in (0, 1]).
/// Fingers arriving at the rated speed shove the object they close on: measured on the
/// noise-free demo layouts (`IDEAL=1 method_trace objretarget TASK 1000000`), at the full
/// speed soft_place's closing fingers pushed the toy 2.6 cm out of the hand (missed grasp);
/// a real RH56 overshoots its force limit by up to +1618 % in fast contact (Correll lab
/// measurements), and the oracle's grips close over 0.8–1.5 s
/// (`tasks::oracle::Grip::close_time`). 0.3 (≈ 0.5 rad/s for the fingers) was chosen among
/// 1, 0.3 and 0.1 on those layouts (0.1 completed no further task).
pub const HOLD_HAND_SPEED: f64 = 0.3;
/// The refinement's start configurations are ranked first by how far beyond this [m] their
/// refined hand base misses the reference at the worst grasp or release frame, then by cost:
/// 1 cm, about the gap the grip closure can make up.
pub const HOLD_TOLERANCE: f64 = 0.01;
/// Time to move from home to the first frame's configuration [s] (at least, half of it for
/// each of its two legs; longer when a joint would exceed its rated speed).
pub const APPROACH_TIME: f64 = 1.5;
/// The approach ends with a descent onto the first frame from this much higher [m]: the
/// demonstrations start with the hands resting on the table next to the objects, and the
/// joint-space move from home (which may change IK branch) would otherwise sweep across them
/// (measured: fruit_place trial 1 knocked the mango over before the reach began).
pub const APPROACH_LIFT: f64 = 0.15;
/// The thumb preshape sets the thumb's yaw this long [s] before a grasp's contact event
/// begins: the 1-rad swing takes ~0.55 s at 0.9 × the 2 rad/s rating, so it is done before
/// the hand is within δ of the object, and the resting hand (on the table at the start of a
/// demonstration) keeps its thumb as the demonstration has it.
pub const PRESHAPE_LEAD: f64 = 1.0;
/// Fraction of each joint's rated speed the plan may use (the rest is the servo's margin).
pub const SPEED_MARGIN: f64 = 0.9;

/// Everything ObjRetarget can be told; `Default` is the full method.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjRetargetConfig {
    /// Arm refinement starts from the initialization trajectory (off: from the home
    /// configuration, "neutral", at every frame).
    pub arm_init: bool,
    /// Vector retargeting outside contact and as the polytope solve's start (off: the open
    /// hand).
    pub hand_init: bool,
    /// The polytope-cluster solve in contact (off: the initial hand retargeting throughout).
    pub hand_geometry: bool,
    /// The arm-plane term (off: λ_p = 0).
    pub arm_plane: bool,
    /// Close held fingers onto the observed object (`super::grip`; ours, off: the solved
    /// command only).
    pub grip_closure: bool,
    /// Set the thumb's yaw to its value at each hold from the end of the previous hold
    /// (ours, off: the yaw follows the hand modules throughout).
    pub thumb_preshape: bool,
    /// Back the robot palm off the objects where the human palm would put it inside them
    /// (ours, `adapt`; off: the robot palm centre at the human palm centre).
    pub palm_clearance: bool,
    /// Move a carrying hand along its fingers' horizontal direction until its hand base
    /// clears the other objects (ours, `adapt`, part of the palm clearance; off: the carrying
    /// hand keeps its grasp's offset from the human palm throughout).
    pub place_clearance: bool,
    /// Open fingers that the plan puts into the grasped object before the grasp (ours,
    /// `super` module doc; off: the hand modules' commands).
    pub approach_clearance: bool,
    /// Keep the arm's links above the table in the refinement (ours, `super::arm`; off:
    /// λ_table = 0, the paper's refinement).
    pub table_clearance: bool,
    /// After each release of a carried object keep the thumb's pitch and the fingers at
    /// least as open as the approach's preshape (ours, `super` module doc; off: the hand
    /// modules' commands).
    pub release_opening: bool,
    pub lambda_ori: f64,
    pub lambda_tip: f64,
    pub lambda_warm: f64,
    pub lambda_r: f64,
    pub lambda_p: f64,
    pub lambda_table: f64,
    pub table_margin: f64,
    pub lambda_s: f64,
    pub lambda_pose: f64,
    pub finger_weights: [f64; 5],
    pub lambda_hand_previous: f64,
    /// Fraction of the hand's rated speed during grasp and release holds
    /// ([`HOLD_HAND_SPEED`]), in (0, 1].
    pub hold_hand_speed: f64,
    pub vector_hand: VectorHandConfig,
    pub frame_options: LmOptions,
    pub trajectory_options: LmOptions,
    pub hand_options: LmOptions,
}

impl Default for ObjRetargetConfig {
    fn default() -> Self {
        Self {
            arm_init: true,
            hand_init: true,
            hand_geometry: true,
            arm_plane: true,
            grip_closure: true,
            thumb_preshape: true,
            palm_clearance: true,
            place_clearance: true,
            approach_clearance: true,
            table_clearance: true,
            release_opening: true,
            lambda_ori: LAMBDA_ORI,
            lambda_tip: LAMBDA_TIP,
            lambda_warm: LAMBDA_WARM,
            lambda_r: LAMBDA_R,
            lambda_p: LAMBDA_P,
            lambda_table: LAMBDA_TABLE,
            table_margin: ARM_TABLE_CLEARANCE,
            lambda_s: LAMBDA_S,
            lambda_pose: LAMBDA_POSE,
            finger_weights: FINGER_WEIGHTS,
            lambda_hand_previous: LAMBDA_HAND_PREVIOUS,
            hold_hand_speed: HOLD_HAND_SPEED,
            vector_hand: VectorHandConfig::default(),
            frame_options: LmOptions {
                max_iterations: 50,
                gradient_tolerance: 1e-10,
                relative_cost_tolerance: 1e-8,
                step_tolerance: 1e-8,
                initial_damping: 1e-3,
            },
            trajectory_options: LmOptions {
                max_iterations: 30,
                gradient_tolerance: 1e-10,
                relative_cost_tolerance: 1e-6,
                step_tolerance: 1e-7,
                initial_damping: 1e-3,
            },
            hand_options: LmOptions {
                max_iterations: 30,
                gradient_tolerance: 1e-10,
                relative_cost_tolerance: 1e-7,
                step_tolerance: 1e-7,
                initial_damping: 1e-3,
            },
        }
    }
}

impl ObjRetargetConfig {
    /// The full method with the given ablation switches turned off; unknown ids are an error
    /// naming them.
    pub fn with_ablations<S: AsRef<str>>(ablations: &[S]) -> Result<Self, String> {
        let mut c = Self::default();
        c.turn_off(ablations)?;
        Ok(c)
    }

    /// Turns the given ablation switches' parts off in this configuration; unknown ids are an
    /// error naming them.
    pub fn turn_off<S: AsRef<str>>(&mut self, ablations: &[S]) -> Result<(), String> {
        let c = self;
        for a in ablations {
            match a.as_ref() {
                "arm-init" => c.arm_init = false,
                "hand-init" => c.hand_init = false,
                "hand-geometry" => c.hand_geometry = false,
                "arm-plane" => c.arm_plane = false,
                "grip-closure" => c.grip_closure = false,
                "thumb-preshape" => c.thumb_preshape = false,
                "palm-clearance" => c.palm_clearance = false,
                "place-clearance" => c.place_clearance = false,
                "approach-clearance" => c.approach_clearance = false,
                "table-clearance" => c.table_clearance = false,
                "release-opening" => c.release_opening = false,
                "init-retarget" => {
                    c.arm_init = false;
                    c.hand_init = false;
                }
                other => {
                    return Err(format!(
                        "unknown ablation '{other}' (expected one of {})",
                        crate::retargeter::switch_ids(&SWITCHES).join(", ")
                    ));
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn switches_map_as_the_issue_defines() {
        let s = |v: &[&str]| ObjRetargetConfig::with_ablations(v);
        let full = s(&[]).unwrap();
        assert!(full.arm_init && full.hand_init && full.hand_geometry && full.arm_plane);
        let both = s(&["init-retarget"]).unwrap();
        assert!(!both.arm_init && !both.hand_init && both.hand_geometry && both.arm_plane);
        let t2 = s(&["hand-init", "hand-geometry"]).unwrap();
        assert!(t2.arm_init && !t2.hand_init && !t2.hand_geometry && t2.arm_plane);
        assert!(!s(&["arm-plane"]).unwrap().arm_plane);
        assert!(!s(&["arm-init"]).unwrap().arm_init);
        let g = s(&["grip-closure"]).unwrap();
        assert!(!g.grip_closure && g.arm_init && g.hand_init && g.hand_geometry && g.arm_plane);
        assert!(full.grip_closure && full.thumb_preshape);
        assert!(!s(&["thumb-preshape"]).unwrap().thumb_preshape);
        let place = s(&["place-clearance"]).unwrap();
        assert!(!place.place_clearance && place.palm_clearance);
        assert!(full.palm_clearance && !s(&["palm-clearance"]).unwrap().palm_clearance);
        assert!(full.table_clearance && !s(&["table-clearance"]).unwrap().table_clearance);
        assert!(full.release_opening && !s(&["release-opening"]).unwrap().release_opening);
        assert!(s(&["nope"]).unwrap_err().contains("'nope'"));
    }
}
