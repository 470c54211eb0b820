//! `okami`: the OKAMI-style baseline (Li et al., CoRL 2024; public code
//! `UT-Austin-RPL/OKAMI`, summarised in the project's reference notes §1 and §8), on the
//! RealMan dual arm with Inspire hands.
//!
//! Pipeline, as in OKAMI:
//! 1. **Plan** ([`crate::segment::segment`]): kernel change points of the tracked object
//!    speeds split the demonstration; each segment is typed per hand from hand–object contact
//!    (reach / manipulation / release), with the manipulated object, its reference object and
//!    the moving arm (the hand that moves more; the other arm is held).
//! 2. **Object localisation**: every object's position in the robot's scene is its observed
//!    point cloud's **centroid** ([`tasks::perception::ObservedObject::centroid`]); no
//!    orientation is estimated. In the demonstration the object centroid is its first-frame
//!    cloud centroid carried by the tracked pose.
//! 3. **Targets**: a reach ends at the scene object centroid plus the demo's palm-to-object
//!    offset at the reach's end, with the demo's final palm orientation; a manipulation of a
//!    moved object ends at the reference object's scene centroid plus the demo's
//!    object-to-reference translation plus [`MANIPULATION_LIFT`] (OKAMI's `object_localizer`:
//!    +5 cm in z), plus the demo's palm-to-object offset; steps without a reference object
//!    (holds, releases) are translated.
//! 4. **Warp** ([`warp_trajectory`], OKAMI `trajectory_generator.warp_trajectory`): the demo
//!    palm path of the step is similarity-warped, anchored at the robot's current palm pose
//!    (chord scale, minimal chord rotation, SLERP-blended start/end orientation corrections),
//!    then outliers are replaced ([`replace_outliers`]: window 5, 0.1 m / 0.5 rad steps).
//! 5. **Arm IK** ([`crate::diff_ik`]): OKAMI's weighted differential IK per frame of the warped
//!    path (palm position 1.0, palm orientation 0.08, upper-arm and forearm orientation 0.01
//!    following the human's arm segments, posture 0.02), 20 interpolated sub-targets × 3 steps.
//!    Position has priority: a frame whose palm the IK leaves more than 1 cm from its target
//!    is solved again with the palm orientation cost relaxed within a bound
//!    ([`crate::priority_ik`]; the plan reports its largest residuals).
//! 6. **Fingers** ([`crate::vector_hand`]): dex-retargeting's vector optimiser over the six
//!    Inspire actuators with OKAMI's seven vectors (hand base → the five distal finger joints,
//!    thumb → index and thumb → middle; OKAMI's human "tips" are SMPL-H's distal joints, here
//!    MANO keypoints 3, 7, 11, 15, 19), scaling 1.2 (left) / 1.8 (right), output low-pass
//!    α = 0.2, and optionally ([`OkamiParams::remap`], on by default as in OKAMI's config;
//!    ablation `no-remap` turns it off) OKAMI's `GR1DexRetargetFilter` re-mapping ([`remap`]).
//!    Ablation `dex-scale` uses dex-retargeting's Inspire scaling 1.15 on both hands instead:
//!    with OKAMI's 1.8 the right hand's targets are longer than the Inspire fingers can be
//!    when curled, so its raw solution stays within ~0.1 rad of open on a human power grasp
//!    (measured on the fruit_place demo, ideal perception) and even the re-mapping leaves
//!    the fingers open.
//!    During a reach the fingers are held; once the reach has arrived they move open-loop to
//!    the end-of-reach retargeted pose; during manipulation they follow the retargeted pose per
//!    frame; a release opens them linearly (OKAMI: over 5 commands at 20 Hz, here at least that
//!    and no faster than the fingers' rated speed).
//!
//! Adaptations (each named where it is implemented): the palm frame is the robot's
//! `palm_center` link and the human palm point the same construction on the human hand (mean
//! of the wrist and the four MCPs; OKAMI matches the MCP mean to a virtual palm frame 12 cm
//! along GR1's hand); the human's palm orientation is the keypoint hand frame (shared convention with the
//! robot hand base, so no T-pose calibration); the upper-arm/forearm orientation targets are
//! frames on the human's shoulder–elbow and elbow–wrist segments, calibrated once so that the
//! first demo frame maps onto the robot's home links (OKAMI calibrates against a T-pose);
//! OKAMI's hand-tuned top/side grasp rotation tweaks and world offsets (GR1-specific) are not
//! applied; the plan plays the demo's frames at the demo's rate, slowed where a joint would
//! exceed its rated speed ([`crate::timeline`]) instead of OKAMI's 20 Hz ×2 up-sampled joint
//! commands and its joint post-filter; both arms move in a segment where both hands move
//! comparably (bimanual); warped palm poses are kept above a workspace floor
//! ([`crate::timeline::PALM_FLOOR`]); a reach that starts with the hand still closed from a manipulation
//! first opens it (the segment holds both the release and the next reach); a palm the IK
//! leaves more than [`SAFETY_STOP`] from its target stops the robot there (the plan's last phase
//! says so); the band remap is
//! applied to the Inspire actuators in degrees with their URDF ranges as the output limits.

use crate::diff_ik::{ArmTarget, DiffIk, DiffIkParams};
use crate::human_map::{ArmMap, hand_frame};
use crate::priority_ik::{IkResidual, Relaxation, SAFETY_STOP, STOP_HOLD, relax};
use crate::retargeter::{MethodError, MethodInput, MethodOutput, Retargeter, Switch};
use crate::segment::{Segmentation, Step, StepKind, palm_points, segment};
use crate::timeline::{Timeline, above_floor};
use crate::vector_hand::{
    DEX_RETARGETING_INSPIRE_SCALE, HandPoint, VectorHand, VectorHandConfig, VectorPair,
};
use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use scenes::description::Side;
use scenes::human::shoulder_index;
use tasks::perception::ObservedDemo;

/// OKAMI's `object_localizer`: a manipulation's goal point is raised this much in z [m].
pub const MANIPULATION_LIFT: f64 = 0.05;
/// `warp_trajectory`'s outlier window [frames] and step thresholds [m, rad].
pub const OUTLIER_WINDOW: usize = 5;
pub const OUTLIER_STEP: f64 = 0.1;
pub const OUTLIER_ROTATION: f64 = 0.5;
/// OKAMI's finger scaling factors `[left, right]` (`smpl_gr1_warp_dex.yaml`).
pub const FINGER_SCALE: [f64; 2] = [1.2, 1.8];
/// dex-retargeting's output low-pass α in OKAMI's config.
pub const FINGER_LOW_PASS: f64 = 0.2;
/// OKAMI's release: all fingers open linearly over this many commands at its 20 Hz control.
pub const RELEASE_COMMANDS: usize = 5;
pub const OKAMI_CONTROL_DT: f64 = 0.05;
/// `GR1DexRetargetFilter`: offset added to every output [deg].
pub const REMAP_OFFSET_DEG: f64 = 10.0;
/// `GR1DexRetargetFilter` bands `[band_lo, band_hi, out_lo, out_hi]` [deg] per actuator in
/// the project's order (thumb yaw ("rotation"), thumb pitch ("bend"), index, middle, ring,
/// pinky).
pub const REMAP_BANDS_DEG: [[f64; 4]; 6] = [
    [10.0, 15.0, 0.0, 30.0],
    [20.0, 35.0, 0.0, 90.0],
    [17.0, 35.0, 0.0, 75.0],
    [17.0, 35.0, 0.0, 75.0],
    [17.0, 35.0, 0.0, 75.0],
    [25.0, 45.0, 0.0, 75.0],
];
/// `GR1DexRetargetFilter` clips its output to [0, π/2] [rad].
pub const REMAP_CLIP: f64 = std::f64::consts::FRAC_PI_2;

/// OKAMI's seven finger vectors: hand base → distal joints of thumb, index, middle, ring,
/// pinky (MANO 3, 7, 11, 15, 19 ↔ robot tips), thumb → index, thumb → middle.
pub fn okami_vectors() -> Vec<VectorPair> {
    let p = |h0: usize, h1: usize, r0: HandPoint, r1: HandPoint| VectorPair {
        human: (h0, h1),
        robot: (r0, r1),
        weight: 1.0,
    };
    vec![
        p(0, 3, HandPoint::Base, HandPoint::Tip(0)),
        p(0, 7, HandPoint::Base, HandPoint::Tip(1)),
        p(0, 11, HandPoint::Base, HandPoint::Tip(2)),
        p(0, 15, HandPoint::Base, HandPoint::Tip(3)),
        p(0, 19, HandPoint::Base, HandPoint::Tip(4)),
        p(3, 7, HandPoint::Tip(0), HandPoint::Tip(1)),
        p(3, 11, HandPoint::Tip(0), HandPoint::Tip(2)),
    ]
}

/// OKAMI's output re-mapping of one actuator value [rad] (`GR1DexRetargetFilter`: +10°,
/// the band stretched linearly onto the output range, clipped to [0, π/2]), then clipped to
/// the actuator's limits.
pub fn remap(actuator: usize, value: f64, lo: f64, hi: f64) -> f64 {
    let [b0, b1, o0, o1] = REMAP_BANDS_DEG[actuator];
    let x = value.to_degrees() + REMAP_OFFSET_DEG;
    let y = o0 + (x - b0) / (b1 - b0) * (o1 - o0);
    y.clamp(o0, o1)
        .to_radians()
        .clamp(0.0, REMAP_CLIP)
        .clamp(lo, hi)
}

/// Settings of the method (see the module doc for each source).
#[derive(Debug, Clone, PartialEq)]
pub struct OkamiParams {
    pub diff_ik: DiffIkParams,
    pub finger_scale: [f64; 2],
    pub finger_low_pass: f64,
    pub remap: bool,
}

impl Default for OkamiParams {
    fn default() -> Self {
        Self {
            diff_ik: DiffIkParams::default(),
            finger_scale: FINGER_SCALE,
            finger_low_pass: FINGER_LOW_PASS,
            remap: true,
        }
    }
}

/// The OKAMI-style method.
#[derive(Debug, Clone, Default)]
pub struct Okami {
    pub params: OkamiParams,
}

/// Which way [`warp_trajectory`] maps a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Warp {
    /// Start to the robot's pose, end to the target (similarity on positions).
    ToTarget(Isometry3<f64>),
    /// Start to the robot's pose, the rest translated (and rotated by the start correction).
    Translate,
}

/// OKAMI's `warp_trajectory`: maps the reference palm poses `path` (P_0 … P_N) so that P_0
/// lands on `start` and, for [`Warp::ToTarget`], P_N on the target G: positions
/// `S + s·R_min·(P_i − P_0)` with `s = ‖G − S‖ / ‖P_N − P_0‖` and `R_min` the minimal rotation
/// taking the chord `P_N − P_0` onto `G − S`; orientations `SLERP(C_0, C_N, i/N)·R_{P_i}` with
/// `C_0 = R_S R_{P_0}⁻¹`, `C_N = R_G R_{P_N}⁻¹`. A chord shorter than 1 mm is translated
/// (scale 1, no rotation) towards the target's offset.
pub fn warp_trajectory(
    path: &[Isometry3<f64>],
    start: &Isometry3<f64>,
    warp: Warp,
) -> Vec<Isometry3<f64>> {
    let n = path.len();
    if n == 0 {
        return vec![];
    }
    let p0 = path[0].translation.vector;
    let pn = path[n - 1].translation.vector;
    let s = start.translation.vector;
    let c0 = start.rotation * path[0].rotation.inverse();
    let (scale, rot, cn) = match warp {
        Warp::Translate => (1.0, UnitQuaternion::identity(), c0),
        Warp::ToTarget(g) => {
            let chord = pn - p0;
            let new = g.translation.vector - s;
            let cn = g.rotation * path[n - 1].rotation.inverse();
            if chord.norm() < 1e-3 {
                (1.0, UnitQuaternion::identity(), cn)
            } else {
                let r = UnitQuaternion::rotation_between(&chord, &new).unwrap_or_else(|| {
                    // Antiparallel chords: a half turn about any perpendicular axis.
                    let axis = chord.cross(&Vector3::x()).try_normalize(1e-9).unwrap_or(
                        chord
                            .cross(&Vector3::y())
                            .try_normalize(1e-9)
                            .unwrap_or(Vector3::z()),
                    );
                    UnitQuaternion::from_scaled_axis(axis * std::f64::consts::PI)
                });
                (new.norm() / chord.norm(), r, cn)
            }
        }
    };
    (0..n)
        .map(|i| {
            let u = if n > 1 {
                i as f64 / (n - 1) as f64
            } else {
                1.0
            };
            let pos = s + rot * ((path[i].translation.vector - p0) * scale);
            let corr = c0.slerp(&cn, u);
            Isometry3::from_parts(Translation3::from(pos), corr * path[i].rotation)
        })
        .collect()
}

/// OKAMI's outlier smoothing: a frame is an outlier when any consecutive step inside the
/// [`OUTLIER_WINDOW`]-frame window centred on it moves more than [`OUTLIER_STEP`] or turns more
/// than [`OUTLIER_ROTATION`]; runs of outliers are replaced by SE(3) interpolation between
/// the inliers bracketing them. The first and last frames are kept.
pub fn replace_outliers(path: &mut [Isometry3<f64>]) {
    let n = path.len();
    if n < 3 {
        return;
    }
    let bad_step: Vec<bool> = (1..n)
        .map(|i| {
            (path[i].translation.vector - path[i - 1].translation.vector).norm() > OUTLIER_STEP
                || path[i].rotation.angle_to(&path[i - 1].rotation) > OUTLIER_ROTATION
        })
        .collect();
    let h = OUTLIER_WINDOW / 2;
    let outlier: Vec<bool> = (0..n)
        .map(|i| {
            if i == 0 || i == n - 1 {
                return false;
            }
            let (a, b) = (i.saturating_sub(h), (i + h).min(n - 1));
            (a + 1..=b).any(|k| bad_step[k - 1])
        })
        .collect();
    let mut i = 1;
    while i < n - 1 {
        if !outlier[i] {
            i += 1;
            continue;
        }
        let a = i - 1;
        let mut b = i;
        while outlier[b] {
            b += 1;
        }
        let (pa, pb) = (path[a], path[b]);
        for (k, p) in path.iter_mut().enumerate().take(b).skip(a + 1) {
            *p = pa.lerp_slerp(&pb, (k - a) as f64 / (b - a) as f64);
        }
        i = b;
    }
}

/// A frame on an arm segment: z along `a → b`, x the arm-plane normal (`(b − a) × (c − b)`),
/// `None` when degenerate.
fn segment_frame(a: &Point3<f64>, b: &Point3<f64>, c: &Point3<f64>) -> Option<UnitQuaternion<f64>> {
    let z = (b - a).try_normalize(1e-9)?;
    let x = z.cross(&(c - b)).try_normalize(1e-6)?;
    let y = z.cross(&x);
    Some(UnitQuaternion::from_rotation_matrix(
        &Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z])),
    ))
}

/// Per-frame human observations the method uses, dropped detections filled with the last one.
pub(crate) struct HumanTracks {
    /// Palm pose (MCP mean, hand-frame orientation) per side and frame.
    pub palm: [Vec<Option<Isometry3<f64>>>; 2],
    /// Keypoints per side and frame (last detection repeated).
    pub hand: [Vec<Option<Vec<Point3<f64>>>>; 2],
}

impl HumanTracks {
    pub(crate) fn new(demo: &ObservedDemo) -> Self {
        let mut palm: [Vec<Option<Isometry3<f64>>>; 2] = [vec![], vec![]];
        let mut hand: [Vec<Option<Vec<Point3<f64>>>>; 2] = [vec![], vec![]];
        for side in Side::BOTH {
            let h = side.index();
            let points = palm_points(demo, side);
            let (mut last_r, mut last_kp) = (None, None);
            for (k, f) in demo.frames().iter().enumerate() {
                if let Some(kp) = f.hand(side) {
                    if let Some(fr) = hand_frame(kp, side) {
                        last_r = Some(fr.rotation);
                    }
                    last_kp = Some(kp.to_vec());
                }
                palm[h].push(match (points[k], last_r) {
                    (Some(p), Some(r)) => {
                        Some(Isometry3::from_parts(Translation3::from(p.coords), r))
                    }
                    _ => None,
                });
                hand[h].push(last_kp.clone());
            }
        }
        Self { palm, hand }
    }
}

/// Demo object centroids per object and frame (first-frame cloud centroid carried by the
/// tracked pose).
pub(crate) fn demo_centroids(demo: &ObservedDemo) -> Vec<Vec<Option<Point3<f64>>>> {
    (0..demo.objects().len())
        .map(|o| {
            let c0 = demo.objects()[o].centroid();
            let inv0 = demo.objects()[o].pose().inverse();
            demo.frames()
                .iter()
                .map(|f| c0.map(|c| f.objects()[o] * (inv0 * c)))
                .collect()
        })
        .collect()
}

fn missing(what: String) -> MethodError {
    MethodError::Missing { what }
}

impl Okami {
    /// Retargeted finger actuators per side and frame (vector retargeting warm-started from
    /// the previous raw solution, low-pass filtered output, optional re-mapping).
    fn fingers(&self, input: &MethodInput, human: &HumanTracks) -> [Vec<Vec<f64>>; 2] {
        let robot = input.robot;
        let (lo, hi) = robot.kinematics.dof_limits();
        let mut out: [Vec<Vec<f64>>; 2] = [vec![], vec![]];
        for side in Side::BOTH {
            let h = side.index();
            let vh = VectorHand::new(
                robot,
                VectorHandConfig {
                    vectors: okami_vectors(),
                    scale: self.params.finger_scale[h],
                    ..VectorHandConfig::default()
                },
            );
            let kin = vh.hand(side);
            let dofs = &robot.side(side).hand_dofs;
            let mut raw = kin.open();
            let mut filtered = kin.open();
            for kp in &human.hand[h] {
                if let Some(kp) = kp
                    && let Some(sol) = vh.solve(robot, side, kp, &raw)
                {
                    raw = sol.actuators;
                }
                for k in 0..raw.len() {
                    filtered[k] += self.params.finger_low_pass * (raw[k] - filtered[k]);
                }
                let cmd: Vec<f64> = (0..filtered.len())
                    .map(|k| {
                        if self.params.remap {
                            remap(k, filtered[k], lo[dofs[k]], hi[dofs[k]])
                        } else {
                            filtered[k]
                        }
                    })
                    .collect();
                out[h].push(cmd);
            }
        }
        out
    }
}

impl Retargeter for Okami {
    fn id(&self) -> &'static str {
        "okami"
    }

    fn label(&self) -> &'static str {
        "OKAMI"
    }

    fn switches(&self) -> &'static [Switch] {
        &[
            Switch {
                id: "no-remap",
                what: "its finger band re-mapping",
            },
            Switch {
                id: "dex-scale",
                what: "its Inspire finger scale: dex-retargeting's 1.15 instead",
            },
        ]
    }

    fn set_switches(&mut self, switches: &[&str]) -> Result<(), String> {
        for s in switches {
            match *s {
                "no-remap" => self.params.remap = false,
                "dex-scale" => self.params.finger_scale = [DEX_RETARGETING_INSPIRE_SCALE; 2],
                other => return Err(format!("okami declares no switch '{other}'")),
            }
        }
        Ok(())
    }

    fn plan(&self, input: &MethodInput) -> Result<MethodOutput, MethodError> {
        self.plan_with(input)
    }
}

impl Okami {
    fn plan_with(&self, input: &MethodInput) -> Result<MethodOutput, MethodError> {
        let demo = input.demo;
        let robot = input.robot;
        let n = demo.frames().len();
        if n < 2 {
            return Err(missing("frames".into()));
        }
        let map = ArmMap::new(demo, robot).ok_or_else(|| missing("arm keypoints".into()))?;
        let seg: Segmentation = segment(demo);
        let human = HumanTracks::new(demo);
        let fingers = self.fingers(input, &human);
        let centroids = demo_centroids(demo);
        let scene_centroid = |o: usize| -> Result<Point3<f64>, MethodError> {
            let name = demo.objects()[o].name();
            input
                .scene
                .object(name)
                .and_then(|s| s.centroid())
                .ok_or_else(|| missing(format!("point cloud of '{name}' in the scene")))
        };
        let iks: [DiffIk; 2] = Side::BOTH.map(|s| {
            let mut ik = DiffIk::new(robot, robot.side(s));
            ik.params = self.params.diff_ik;
            ik
        });
        // Upper-arm / forearm orientation targets, calibrated on frame 0 against home.
        let home = robot.home_configuration();
        let home_poses = robot.kinematics.fk(&home);
        let arm_frames =
            |side: Side, k: usize| -> (Option<UnitQuaternion<f64>>, Option<UnitQuaternion<f64>>) {
                let b = demo.frames()[k].body();
                let s = shoulder_index(side);
                (
                    segment_frame(&b[s], &b[s + 1], &b[s + 2]),
                    segment_frame(&b[s + 1], &b[s + 2], &b[s]),
                )
            };
        let mut calib = [(None, None); 2];
        for side in Side::BOTH {
            let h = side.index();
            let c = robot.side(side);
            let (u0, f0) = arm_frames(side, 0);
            calib[h] = (
                u0.map(|u| u.inverse() * home_poses[c.shoulder].rotation),
                f0.map(|f| f.inverse() * home_poses[c.elbow].rotation),
            );
        }
        let base_t_palm: [Isometry3<f64>; 2] = Side::BOTH.map(|s| {
            let c = robot.side(s);
            home_poses[c.hand_base].inverse() * home_poses[c.palm_center]
        });
        let arm_kp = |k: usize| -> [[Point3<f64>; 3]; 2] {
            let b = demo.frames()[k].body();
            Side::BOTH.map(|side| {
                let s = shoulder_index(side);
                [
                    map.point(side, &b[s]),
                    map.point(side, &b[s + 1]),
                    map.point(side, &b[s + 2]),
                ]
            })
        };
        let mut tl = Timeline::new(robot, input.control_dt, home.clone());
        let palm_now =
            |q: &[f64], h: usize| robot.link_pose(q, robot.side(Side::BOTH[h]).palm_center);
        let wrists_of =
            |palms: [Isometry3<f64>; 2]| [0, 1].map(|h| palms[h] * base_t_palm[h].inverse());
        tl.sample(
            0,
            wrists_of([palm_now(&home, 0), palm_now(&home, 1)]),
            arm_kp(0),
        );
        let mut closed = [false; 2];
        let relaxation = Relaxation::default();
        let mut residual = IkResidual::default();
        let nseg = seg.steps[0].len();
        let mut stopped: Option<(usize, Side, f64)> = None;
        'segments: for i in 0..nseg {
            let steps: [&Step; 2] = [&seg.steps[0][i], &seg.steps[1][i]];
            let (a, b) = (steps[0].start, steps[0].end);
            tl.phase(&format!(
                "segment {i}: {:?}/{:?}",
                steps[0].kind, steps[1].kind
            ));
            // Release: open linearly first (also a reach that starts with the hand closed).
            let mut goal = tl.q.clone();
            let mut open_any = false;
            for h in 0..2 {
                if closed[h] && matches!(steps[h].kind, StepKind::Release | StepKind::Reach) {
                    tl.grasp_end(Side::BOTH[h]);
                    let c = robot.side(Side::BOTH[h]);
                    let (lo, _) = robot.kinematics.dof_limits();
                    for &d in &c.hand_dofs {
                        goal[d] = lo[d];
                    }
                    closed[h] = false;
                    open_any = true;
                }
            }
            if open_any {
                tl.move_to(&goal, RELEASE_COMMANDS as f64 * OKAMI_CONTROL_DT);
            }
            // Arm paths: warped palm poses for each moving arm.
            let mut paths: [Option<Vec<Isometry3<f64>>>; 2] = [None, None];
            for h in 0..2 {
                let st = steps[h];
                if !st.moving {
                    continue;
                }
                let path: Option<Vec<Isometry3<f64>>> = (a..=b).map(|k| human.palm[h][k]).collect();
                let Some(path) = path else { continue };
                let start = palm_now(&tl.q, h);
                let end_palm = path[path.len() - 1];
                let warp = match (st.kind, st.object, st.reference, st.moved) {
                    (StepKind::Reach, Some(o), _, _) => {
                        let dc = centroids[o][b].ok_or_else(|| {
                            missing(format!(
                                "cloud of '{}' in the demo",
                                demo.objects()[o].name()
                            ))
                        })?;
                        let g = scene_centroid(o)? + (end_palm.translation.vector - dc.coords);
                        Warp::ToTarget(Isometry3::from_parts(
                            Translation3::from(g.coords),
                            end_palm.rotation,
                        ))
                    }
                    (StepKind::Manipulation, Some(o), Some(r), true) => {
                        let (Some(dc), Some(dr)) = (centroids[o][b], centroids[r][b]) else {
                            return Err(missing(format!(
                                "cloud of '{}' in the demo",
                                demo.objects()[r].name()
                            )));
                        };
                        let goal_obj =
                            scene_centroid(r)? + (dc - dr) + Vector3::z() * MANIPULATION_LIFT;
                        let g = goal_obj + (end_palm.translation.vector - dc.coords);
                        Warp::ToTarget(Isometry3::from_parts(
                            Translation3::from(g.coords),
                            end_palm.rotation,
                        ))
                    }
                    _ => Warp::Translate,
                };
                let mut w = warp_trajectory(&path, &start, warp);
                replace_outliers(&mut w);
                let w: Vec<Isometry3<f64>> = w.into_iter().map(above_floor).collect();
                paths[h] = Some(w);
            }
            // Follow the frames.
            for k in a + 1..=b {
                let mut q = tl.q.clone();
                let mut palms = [palm_now(&q, 0), palm_now(&q, 1)];
                for h in 0..2 {
                    let side = Side::BOTH[h];
                    let c = robot.side(side);
                    if let Some(p) = &paths[h] {
                        let (u, f) = arm_frames(side, k);
                        let target = ArmTarget {
                            palm: p[k - a],
                            upper_arm: u.zip(calib[h].0).map(|(u, c)| u * c),
                            forearm: f.zip(calib[h].1).map(|(f, c)| f * c),
                        };
                        // Position first: where the palm pose is out of reach, the palm
                        // orientation cost is relaxed within a bound (crate::priority_ik).
                        let sol = relax(iks[h].params.palm_orientation, &relaxation, |w| {
                            let ik = DiffIk {
                                params: DiffIkParams {
                                    palm_orientation: w,
                                    ..iks[h].params
                                },
                                posture: iks[h].posture.clone(),
                                ..iks[h]
                            };
                            let mut qq = q.clone();
                            let (pe, re) = ik.track(&mut qq, &target);
                            (qq, pe, re)
                        });
                        let pe = sol.position_error;
                        if pe > SAFETY_STOP {
                            stopped = Some((k, side, pe));
                            break;
                        }
                        residual.add(&sol);
                        q = sol.value;
                        palms[h] = p[k - a];
                    }
                    if steps[h].kind == StepKind::Manipulation {
                        for (j, &d) in c.hand_dofs.iter().enumerate() {
                            q[d] = fingers[h][k][j];
                        }
                        if !closed[h] {
                            tl.grasp_begin(side);
                        }
                        closed[h] = true;
                    }
                }
                if stopped.is_some() {
                    break 'segments;
                }
                tl.move_to(&q, 1.0 / demo.rate());
                tl.sample(k, wrists_of(palms), arm_kp(k));
            }
            // Reach arrived: fingers close open-loop to the end-of-reach pose.
            let mut goal = tl.q.clone();
            let mut close_any = false;
            for h in 0..2 {
                if steps[h].kind == StepKind::Reach {
                    for (j, &d) in robot.side(Side::BOTH[h]).hand_dofs.iter().enumerate() {
                        goal[d] = fingers[h][b][j];
                    }
                    // The execution layer's grasp closure takes over from here (the plan
                    // says where it grasps; OKAMI's fingers close at the reach's end).
                    tl.grasp_begin(Side::BOTH[h]);
                    closed[h] = true;
                    close_any = true;
                }
            }
            if close_any {
                tl.move_to(&goal, 0.0);
            }
        }
        if let Some((k, side, pe)) = stopped {
            // The safety stop: the robot holds where the IK could still follow.
            tl.phase(&format!(
                "ik stop at demo frame {k} ({side:?} palm {pe:.3} m from its target)"
            ));
            tl.hold(STOP_HOLD);
        }
        let (plan, reference) = tl.finish();
        reference
            .validate()
            .map_err(|detail| MethodError::Reference { detail })?;
        Ok(MethodOutput {
            plan,
            reference,
            ik: Some(residual),
        })
    }
}
