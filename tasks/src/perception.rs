//! The perception model: what a method gets to see. It turns a [`HumanDemo`] into an
//! [`ObservedDemo`] (noisy hand and body keypoints with dropped frames, tracked object poses,
//! object point clouds from the RGB-D camera, contact events from the hand–object interaction
//! distance) and a trial's world into an [`ObservedScene`] (tracked object poses and segmented
//! point clouds of the new layout). Methods receive only these two types (their fields are
//! private, built only here), so a method cannot read a trial's ground truth.
//!
//! Noise figures and their sources ([`PerceptionConfig::default`]):
//! - hand articulation: 6 mm mean 3-D keypoint error, HaMeR's PA-MPJPE on FreiHAND (6.0 mm;
//!   7.7 mm on HO3D), independent per frame and keypoint;
//! - hand position: a per-hand offset shared by its 21 keypoints, an Ornstein–Uhlenbeck
//!   process with 2 cm per axis and 1 s correlation time (absolute wrist positions of
//!   monocular hand estimators are off by centimetres — 36 mm camera-space MPJPE for a metric
//!   method — and drift slowly; an RGB-D rig does better, so the middle of 1–3 cm);
//! - body keypoints (shoulders, elbows, wrists; SLAHMR-like): 2 cm per-frame error plus a
//!   3 cm, 2 s correlated offset of the whole body;
//! - dropped hand detections: 2 % of frames per hand (HaMeR's listed failure modes);
//! - object tracking: 7 mm translation (BundleSDF's 92.8 % ADD-S AUC ≈ 7 mm mean error) and
//!   3° rotation per axis, correlated over 0.5 s;
//! - point clouds: the camera's stereo depth noise (`scenes::camera::DepthNoise`), visible
//!   surface only.
//!
//! Contact threshold δ: the paper's text says 0.05 cm, below any tracker's precision (the
//! fingertip-to-surface distance measured from the figures above is off by ~9 mm RMS), so a
//! 0.5 mm threshold would almost never fire. The default is 2 cm (about two standard
//! deviations of that error); [`PAPER_CONTACT_THRESHOLD`] keeps the paper's value available.

use crate::demo::{DemoFrame, DemoObject, HumanDemo};
use crate::task::{Task, TaskScene};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use scenes::camera::{Camera, DepthImage, DepthNoise, render_without_robot};
use scenes::description::Side;
use scenes::human::{FINGERTIPS, HAND_KEYPOINTS};
use scenes::objects::ObjectShape;
use scenes::world::ShapeQuery;

/// The paper's stated contact threshold δ (0.05 cm) [m].
pub const PAPER_CONTACT_THRESHOLD: f64 = 0.0005;

/// Noise levels and thresholds (see the module doc for the sources). In a TOML file
/// ([`PerceptionConfig::load`]) a missing field keeps its default and an unknown one is an
/// error.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PerceptionConfig {
    /// No noise, no dropped frames: observations equal the truth.
    pub ideal: bool,
    /// Mean 3-D error of a hand keypoint's articulation [m].
    pub hand_keypoint_error: f64,
    /// Per-axis standard deviation [m] and correlation time [s] of a hand's position offset.
    pub hand_offset_sigma: f64,
    pub hand_offset_tau: f64,
    /// Per-frame body keypoint error, per axis [m].
    pub body_keypoint_sigma: f64,
    /// Per-axis standard deviation [m] and correlation time [s] of the body's offset.
    pub body_offset_sigma: f64,
    pub body_offset_tau: f64,
    /// Probability that a hand is not detected in a frame.
    pub hand_drop_rate: f64,
    /// Object tracking error: translation per axis [m], rotation per axis [rad], correlation
    /// time [s].
    pub object_translation_sigma: f64,
    pub object_rotation_sigma: f64,
    pub object_tau: f64,
    /// Contact threshold δ on the hand–object interaction distance [m].
    pub contact_threshold: f64,
    pub depth_noise: DepthNoise,
}

impl Default for PerceptionConfig {
    fn default() -> Self {
        Self {
            ideal: false,
            hand_keypoint_error: 0.006,
            hand_offset_sigma: 0.02,
            hand_offset_tau: 1.0,
            body_keypoint_sigma: 0.02,
            body_offset_sigma: 0.03,
            body_offset_tau: 2.0,
            hand_drop_rate: 0.02,
            object_translation_sigma: 0.007,
            object_rotation_sigma: 3f64.to_radians(),
            object_tau: 0.5,
            contact_threshold: 0.02,
            depth_noise: DepthNoise::default(),
        }
    }
}

/// A perception configuration that could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum PerceptionError {
    #[error("perception '{0}': expected default, ideal or the path of a TOML file")]
    Unknown(String),
    #[error("perception file {path}: {source}")]
    Read {
        path: String,
        source: std::io::Error,
    },
    #[error("perception file {path}: {message}")]
    Parse { path: String, message: String },
    #[error("perception file {path}: field `{field}` is {value}, expected {expected}")]
    Field {
        path: String,
        field: &'static str,
        value: f64,
        expected: &'static str,
    },
}

impl PerceptionConfig {
    /// Perfect perception (`--perception ideal`).
    pub fn ideal() -> Self {
        Self {
            ideal: true,
            ..Self::default()
        }
    }

    /// `default`, `ideal`, or the path of a TOML file (`--perception`): the file holds the
    /// fields of this struct at its top level (missing ones keep their defaults), or is a
    /// run's `config.toml`, whose `[perception]` table is read; so a noise sweep is a set of
    /// small files, and a run's noise can be repeated from its directory.
    pub fn load(spec: &str) -> Result<Self, PerceptionError> {
        match spec {
            "default" => return Ok(Self::default()),
            "ideal" => return Ok(Self::ideal()),
            _ => {}
        }
        let path = std::path::Path::new(spec);
        if !path.exists() && !spec.ends_with(".toml") {
            return Err(PerceptionError::Unknown(spec.into()));
        }
        let text = std::fs::read_to_string(path).map_err(|source| PerceptionError::Read {
            path: spec.into(),
            source,
        })?;
        Self::parse(&text, spec)
    }

    /// Parses and checks a perception file's TOML text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<Self, PerceptionError> {
        let parse_err = |message: String| PerceptionError::Parse {
            path: origin.into(),
            message: message.trim().replace('\n', " "),
        };
        let mut table: toml::Table = toml::from_str(text).map_err(|e| parse_err(e.to_string()))?;
        let prefix = match table.remove("perception") {
            Some(toml::Value::Table(t)) => {
                table = t;
                "perception."
            }
            Some(_) => return Err(parse_err("`perception` is not a table".into())),
            None => "",
        };
        let config: Self =
            serde_path_to_error::deserialize(toml::Value::Table(table)).map_err(|e| {
                let field = e.path().to_string();
                let message = e.into_inner().to_string();
                if field == "." {
                    parse_err(message)
                } else {
                    parse_err(format!("field `{prefix}{field}`: {message}"))
                }
            })?;
        config.validate(origin)?;
        Ok(config)
    }

    /// This configuration with every noise source multiplied by `scale`, for the robustness
    /// curve (`objr sweep`, issue 28): the hand keypoint error, the hand and body offsets, the
    /// body keypoint error, the hand-drop rate, the object tracking errors and the depth
    /// camera's subpixel disparity error. The correlation times, the contact threshold and the
    /// camera's geometry are not noise and stay. Scale 0 is [`PerceptionConfig::ideal`]; an
    /// ideal configuration stays ideal. The result may need [`PerceptionConfig::validate`]
    /// (a drop rate scaled to 1 or more is not a probability).
    pub fn scaled(&self, scale: f64) -> Self {
        if self.ideal || scale == 0.0 {
            return Self {
                ideal: true,
                ..self.clone()
            };
        }
        let mut c = self.clone();
        for v in [
            &mut c.hand_keypoint_error,
            &mut c.hand_offset_sigma,
            &mut c.body_keypoint_sigma,
            &mut c.body_offset_sigma,
            &mut c.hand_drop_rate,
            &mut c.object_translation_sigma,
            &mut c.object_rotation_sigma,
            &mut c.depth_noise.subpixel,
        ] {
            *v *= scale;
        }
        c
    }

    /// Checks every field's range; `origin` names the configuration in errors.
    pub fn validate(&self, origin: &str) -> Result<(), PerceptionError> {
        let fail = |field: &'static str, value: f64, expected: &'static str| {
            Err(PerceptionError::Field {
                path: origin.into(),
                field,
                value,
                expected,
            })
        };
        let at_least_zero = [
            ("hand_keypoint_error", self.hand_keypoint_error),
            ("hand_offset_sigma", self.hand_offset_sigma),
            ("body_keypoint_sigma", self.body_keypoint_sigma),
            ("body_offset_sigma", self.body_offset_sigma),
            ("object_translation_sigma", self.object_translation_sigma),
            ("object_rotation_sigma", self.object_rotation_sigma),
            ("depth_noise.subpixel", self.depth_noise.subpixel),
        ];
        for (field, v) in at_least_zero {
            if !(v.is_finite() && v >= 0.0) {
                return fail(field, v, "a finite number >= 0");
            }
        }
        let positive = [
            ("hand_offset_tau", self.hand_offset_tau),
            ("body_offset_tau", self.body_offset_tau),
            ("object_tau", self.object_tau),
            ("contact_threshold", self.contact_threshold),
            ("depth_noise.baseline", self.depth_noise.baseline),
            ("depth_noise.focal_native", self.depth_noise.focal_native),
        ];
        for (field, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return fail(field, v, "a finite number > 0");
            }
        }
        if !(0.0..1.0).contains(&self.hand_drop_rate) {
            return fail(
                "hand_drop_rate",
                self.hand_drop_rate,
                "a probability in [0, 1)",
            );
        }
        Ok(())
    }
}

/// An object as perception reports it.
#[derive(Debug, Clone, PartialEq)]
pub struct ObservedObject {
    name: String,
    shape: ObjectShape,
    pose: Isometry3<f64>,
    cloud: Vec<Point3<f64>>,
}

impl ObservedObject {
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The object's model (a model-based tracker knows it), in its own frame.
    pub fn shape(&self) -> &ObjectShape {
        &self.shape
    }
    /// Tracked pose in the world.
    pub fn pose(&self) -> &Isometry3<f64> {
        &self.pose
    }
    /// Segmented point cloud in the world (visible surface, depth noise).
    pub fn cloud(&self) -> &[Point3<f64>] {
        &self.cloud
    }
    /// Mean of the cloud (a single-view centroid, biased towards the camera), if any points.
    pub fn centroid(&self) -> Option<Point3<f64>> {
        (!self.cloud.is_empty()).then(|| {
            Point3::from(
                self.cloud
                    .iter()
                    .fold(Vector3::zeros(), |a, p| a + p.coords)
                    / self.cloud.len() as f64,
            )
        })
    }
}

/// One observed demonstration frame. Hand arrays are `[left, right]`.
#[derive(Debug, Clone, PartialEq)]
pub struct ObservedFrame {
    t: f64,
    body: Vec<Point3<f64>>,
    hands: [Option<Vec<Point3<f64>>>; 2],
    objects: Vec<Isometry3<f64>>,
    interaction: [f64; 2],
}

impl ObservedFrame {
    pub fn t(&self) -> f64 {
        self.t
    }
    /// Body keypoints (`scenes::human::BODY_KEYPOINTS`).
    pub fn body(&self) -> &[Point3<f64>] {
        &self.body
    }
    /// A hand's 21 keypoints, `None` where the detector dropped it.
    pub fn hand(&self, side: Side) -> Option<&[Point3<f64>]> {
        self.hands[crate::demo::hand_index(side)].as_deref()
    }
    /// Tracked object poses (order of [`ObservedDemo::objects`]).
    pub fn objects(&self) -> &[Isometry3<f64>] {
        &self.objects
    }
    /// Hand–object interaction distance: the smallest fingertip-to-surface distance to any
    /// movable object [m] (infinite when the hand was dropped).
    pub fn interaction(&self, side: Side) -> f64 {
        self.interaction[crate::demo::hand_index(side)]
    }
}

/// A hand–object contact interval found by thresholding the interaction distance at δ.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactEvent {
    pub hand: Side,
    pub object: String,
    /// First and last frame index in contact.
    pub start: usize,
    pub end: usize,
}

/// What a method sees of a demonstration.
#[derive(Debug, Clone, PartialEq)]
pub struct ObservedDemo {
    task: String,
    rate: f64,
    objects: Vec<ObservedObject>,
    frames: Vec<ObservedFrame>,
    contacts: Vec<ContactEvent>,
    contact_threshold: f64,
}

impl ObservedDemo {
    pub fn task(&self) -> &str {
        &self.task
    }
    pub fn rate(&self) -> f64 {
        self.rate
    }
    /// The demo's objects with their first-frame pose and cloud.
    pub fn objects(&self) -> &[ObservedObject] {
        &self.objects
    }
    pub fn frames(&self) -> &[ObservedFrame] {
        &self.frames
    }
    pub fn contacts(&self) -> &[ContactEvent] {
        &self.contacts
    }
    /// The δ the contact events were found with [m].
    pub fn contact_threshold(&self) -> f64 {
        self.contact_threshold
    }
    /// Index of a named object.
    pub fn object_index(&self, name: &str) -> Option<usize> {
        self.objects.iter().position(|o| o.name == name)
    }
}

/// What a method sees of a trial's world before it acts.
#[derive(Debug, Clone, PartialEq)]
pub struct ObservedScene {
    task: String,
    objects: Vec<ObservedObject>,
    image: DepthImage,
}

impl ObservedScene {
    pub fn task(&self) -> &str {
        &self.task
    }
    pub fn objects(&self) -> &[ObservedObject] {
        &self.objects
    }
    pub fn object(&self, name: &str) -> Option<&ObservedObject> {
        self.objects.iter().find(|o| o.name == name)
    }
    /// The head camera's depth image the clouds were segmented from (with its depth noise;
    /// the robot out of view), with the camera's intrinsics and pose. Its labels are all
    /// `None`: what each pixel shows is the simulator's truth, not an observation.
    pub fn depth_image(&self) -> &DepthImage {
        &self.image
    }
}

/// A seeded N(0, 1) source (Box–Muller on the ChaCha stream, so it is the same everywhere).
struct Normal(ChaCha8Rng);

impl Normal {
    fn sample(&mut self) -> f64 {
        let u1: f64 = 1.0 - self.0.random::<f64>();
        let u2: f64 = self.0.random::<f64>();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
    fn vec3(&mut self, sigma: f64) -> Vector3<f64> {
        Vector3::new(self.sample(), self.sample(), self.sample()) * sigma
    }
}

/// A 3-D Ornstein–Uhlenbeck process with stationary per-axis deviation `sigma`.
struct Ou {
    x: Vector3<f64>,
    a: f64,
    b: f64,
}

impl Ou {
    fn new(n: &mut Normal, sigma: f64, tau: f64, dt: f64) -> Self {
        let a = if tau > 0.0 { (-dt / tau).exp() } else { 0.0 };
        Self {
            x: n.vec3(sigma),
            a,
            b: sigma * (1.0 - a * a).sqrt(),
        }
    }
    fn step(&mut self, n: &mut Normal) -> Vector3<f64> {
        let v = self.x;
        self.x = self.x * self.a + n.vec3(self.b);
        v
    }
}

/// The seed of a trial's perception noise: (task, demonstrator, trial) only, so every
/// method of a paired comparison sees the same observations.
pub fn perception_seed(task: &str, demonstrator: &str, trial: u64) -> u64 {
    let h = crate::layout::fnv1a(format!("perception/{task}/{demonstrator}").as_bytes());
    crate::layout::trial_seed(&format!("{h:016x}"), trial)
}

fn rng(seed: u64, stream: u64) -> Normal {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    r.set_stream(stream);
    Normal(r)
}

fn perturb(pose: &Isometry3<f64>, dt: Vector3<f64>, dr: Vector3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(pose.translation.vector + dt),
        UnitQuaternion::from_scaled_axis(dr) * pose.rotation,
    )
}

/// Visible surface points of the demo objects from the camera at one frame: an object's
/// surface point is seen when the camera ray to it meets no other object or the table first.
fn visible_clouds(
    objects: &[DemoObject],
    queries: &[ShapeQuery],
    poses: &[Isometry3<f64>],
    camera: &Camera,
    config: &PerceptionConfig,
    noise: &mut Normal,
) -> Vec<Vec<Point3<f64>>> {
    let eye = Point3::from(camera.world_t_camera.translation.vector);
    let forward = camera.world_t_camera.rotation * Vector3::z();
    objects
        .iter()
        .enumerate()
        .map(|(o, obj)| {
            obj.surface
                .iter()
                .filter_map(|p| {
                    let w = poses[o] * p;
                    let d = w - eye;
                    let dist = d.norm();
                    let dir = d / dist;
                    let first = queries
                        .iter()
                        .zip(poses)
                        .filter_map(|(q, pose)| q.cast_ray(pose, &eye, &dir, dist + 0.01))
                        .fold(f64::INFINITY, f64::min);
                    if first < dist - 0.002 || w.z < -1e-3 {
                        return None;
                    }
                    if config.ideal {
                        return Some(w);
                    }
                    let z = d.dot(&forward);
                    let dz = config.depth_noise.sigma(z) * noise.sample();
                    Some(w + dir * (dz * dist / z))
                })
                .collect()
        })
        .collect()
}

fn interaction(
    hand: &[Point3<f64>],
    objects: &[DemoObject],
    queries: &[ShapeQuery],
    poses: &[Isometry3<f64>],
) -> (f64, Option<usize>) {
    let mut best = (f64::INFINITY, None);
    for (o, obj) in objects.iter().enumerate() {
        if !obj.movable {
            continue;
        }
        for &k in &FINGERTIPS {
            let d = queries[o].distance(&poses[o], &hand[k]);
            if d < best.0 {
                best = (d, Some(o));
            }
        }
    }
    best
}

/// Observes a demonstration for trial `trial` of a run.
pub fn observe_demo(demo: &HumanDemo, trial: u64, config: &PerceptionConfig) -> ObservedDemo {
    let seed = perception_seed(&demo.task, &demo.demonstrator.id, trial);
    let mut n = rng(seed, 1);
    let dt = 1.0 / demo.rate;
    let queries: Vec<ShapeQuery> = demo
        .objects
        .iter()
        .map(|o| ShapeQuery::new(&o.shape).expect("demo objects have valid shapes"))
        .collect();
    // Per-axis σ of a 3-D Gaussian whose mean norm is the stated mean error.
    let kp_sigma = config.hand_keypoint_error / (8.0 / std::f64::consts::PI).sqrt();
    let mut hand_ou: [Ou; 2] = std::array::from_fn(|_| {
        Ou::new(&mut n, config.hand_offset_sigma, config.hand_offset_tau, dt)
    });
    let mut body_ou = Ou::new(&mut n, config.body_offset_sigma, config.body_offset_tau, dt);
    let mut obj_ou: Vec<(Ou, Ou)> = demo
        .objects
        .iter()
        .map(|_| {
            (
                Ou::new(
                    &mut n,
                    config.object_translation_sigma,
                    config.object_tau,
                    dt,
                ),
                Ou::new(&mut n, config.object_rotation_sigma, config.object_tau, dt),
            )
        })
        .collect();
    let mut frames = Vec::with_capacity(demo.frames.len());
    for f in &demo.frames {
        frames.push(observe_frame(
            f,
            demo,
            &queries,
            config,
            kp_sigma,
            &mut n,
            &mut hand_ou,
            &mut body_ou,
            &mut obj_ou,
        ));
    }
    let first = &frames[0];
    let clouds = visible_clouds(
        &demo.objects,
        &queries,
        first.objects(),
        &Camera::head_mounted(),
        config,
        &mut n,
    );
    let objects = demo
        .objects
        .iter()
        .zip(clouds)
        .enumerate()
        .map(|(o, (obj, cloud))| ObservedObject {
            name: obj.name.clone(),
            shape: obj.shape.clone(),
            pose: first.objects[o],
            cloud,
        })
        .collect();
    let contacts = contact_events(demo, &frames, &queries, config.contact_threshold);
    ObservedDemo {
        task: demo.task.clone(),
        rate: demo.rate,
        objects,
        frames,
        contacts,
        contact_threshold: config.contact_threshold,
    }
}

#[allow(clippy::too_many_arguments)]
fn observe_frame(
    f: &DemoFrame,
    demo: &HumanDemo,
    queries: &[ShapeQuery],
    config: &PerceptionConfig,
    kp_sigma: f64,
    n: &mut Normal,
    hand_ou: &mut [Ou; 2],
    body_ou: &mut Ou,
    obj_ou: &mut [(Ou, Ou)],
) -> ObservedFrame {
    if config.ideal {
        let hands = f.hands.clone().map(Some);
        let interaction =
            std::array::from_fn(|h| interaction(&f.hands[h], &demo.objects, queries, &f.objects).0);
        return ObservedFrame {
            t: f.t,
            body: f.body.clone(),
            hands,
            objects: f.objects.clone(),
            interaction,
        };
    }
    let objects: Vec<Isometry3<f64>> = f
        .objects
        .iter()
        .zip(obj_ou.iter_mut())
        .map(|(p, (t, r))| perturb(p, t.step(n), r.step(n)))
        .collect();
    let b = body_ou.step(n);
    let body = f
        .body
        .iter()
        .map(|p| p + b + n.vec3(config.body_keypoint_sigma))
        .collect();
    let mut hands: [Option<Vec<Point3<f64>>>; 2] = [None, None];
    let mut inter = [f64::INFINITY; 2];
    for h in 0..2 {
        let off = hand_ou[h].step(n);
        let kp: Vec<Point3<f64>> = f.hands[h]
            .iter()
            .map(|p| p + off + n.vec3(kp_sigma))
            .collect();
        let dropped = n.0.random::<f64>() < config.hand_drop_rate;
        if !dropped {
            inter[h] = interaction(&kp, &demo.objects, queries, &objects).0;
            hands[h] = Some(kp);
        }
    }
    debug_assert!(hands.iter().flatten().all(|h| h.len() == HAND_KEYPOINTS));
    ObservedFrame {
        t: f.t,
        body,
        hands,
        objects,
        interaction: inter,
    }
}

/// Contact intervals: runs of frames where a hand's interaction distance is below δ, with
/// the object nearest to it; single dropped frames inside a run do not break it.
fn contact_events(
    demo: &HumanDemo,
    frames: &[ObservedFrame],
    queries: &[ShapeQuery],
    delta: f64,
) -> Vec<ContactEvent> {
    let mut out = vec![];
    for side in [Side::Left, Side::Right] {
        let h = crate::demo::hand_index(side);
        let mut open: Option<ContactEvent> = None;
        let mut gap = 0;
        for (i, f) in frames.iter().enumerate() {
            let near = f.hands[h].as_ref().and_then(|kp| {
                let (d, o) = interaction(kp, &demo.objects, queries, &f.objects);
                (d < delta).then_some(o).flatten()
            });
            let dropped = f.hands[h].is_none();
            match (&mut open, near) {
                (Some(ev), Some(o)) if demo.objects[o].name == ev.object => {
                    ev.end = i;
                    gap = 0;
                }
                (Some(_), None) if dropped && gap == 0 => gap = 1,
                _ => {
                    if let Some(ev) = open.take() {
                        out.push(ev);
                    }
                    gap = 0;
                    if let Some(o) = near {
                        open = Some(ContactEvent {
                            hand: side,
                            object: demo.objects[o].name.clone(),
                            start: i,
                            end: i,
                        });
                    }
                }
            }
        }
        out.extend(open);
    }
    out
}

/// Observes a trial's world at its start: each task object (roles except the water; each
/// distractor on its own) with a tracked pose (the task's pose of that role plus tracking
/// noise) and its segmented cloud from the head camera's depth image. The scene is observed
/// with the robot's arms out of the camera's view (as the demonstration's clouds are not
/// hidden by the human's body): at the home pose the hands hang in front of the head camera
/// and hid most of the table's right half (the mango, lemon, toy and medicine box often
/// returned 0–20 points, `cargo run --release -p tasks --example scene_clouds`), which no
/// experimenter would accept as a trial's start. Objects still hide each other and their
/// own far sides.
pub fn observe_scene(
    task: &dyn Task,
    scene: &TaskScene,
    demonstrator: &str,
    config: &PerceptionConfig,
) -> ObservedScene {
    let seed = perception_seed(task.id(), demonstrator, scene.layout.trial);
    let mut n = rng(seed, 2);
    let camera = Camera::head_mounted();
    let mut image = render_without_robot(&scene.world, &camera);
    if !config.ideal {
        image.add_noise(&config.depth_noise, &mut || n.sample());
    }
    let clouds = image.object_clouds();
    let (objects, poses) =
        crate::demo::scene_objects(task, scene, 0).expect("a built scene's shapes are valid");
    let mut observed = vec![];
    for (obj, pose) in objects.into_iter().zip(poses) {
        let bodies: Vec<usize> = match obj.name.strip_prefix("distractor_") {
            Some(i) => i
                .parse::<usize>()
                .ok()
                .and_then(|i| scene.roles.get("distractors").and_then(|d| d.get(i)))
                .into_iter()
                .copied()
                .collect(),
            None => scene.roles.get(&obj.name).cloned().unwrap_or_default(),
        };
        let cloud: Vec<Point3<f64>> = bodies
            .iter()
            .flat_map(|b| clouds.get(b).cloned().unwrap_or_default())
            .collect();
        let pose = if config.ideal {
            pose
        } else {
            perturb(
                &pose,
                n.vec3(config.object_translation_sigma),
                n.vec3(config.object_rotation_sigma),
            )
        };
        observed.push(ObservedObject {
            name: obj.name,
            shape: obj.shape,
            pose,
            cloud,
        });
    }
    // The image a method may see holds depth only: its per-pixel labels are the simulator's
    // truth of what each ray hit (the segmentation above used them, as a real pipeline's
    // segmenter stands in for them).
    let image = DepthImage {
        labels: vec![None; image.labels.len()],
        ..image
    };
    ObservedScene {
        task: task.id().into(),
        objects: observed,
        image,
    }
}

#[cfg(test)]
mod tests {

    #[test]
    fn scaling_multiplies_every_noise_source_and_keeps_the_rest() {
        let d = PerceptionConfig::default();
        assert_eq!(d.scaled(1.0), d);
        assert_eq!(d.scaled(0.0), PerceptionConfig::ideal());
        assert!(PerceptionConfig::ideal().scaled(2.0).ideal);
        let h = d.scaled(0.5);
        assert!(!h.ideal);
        let noise = |c: &PerceptionConfig| {
            [
                c.hand_keypoint_error,
                c.hand_offset_sigma,
                c.body_keypoint_sigma,
                c.body_offset_sigma,
                c.hand_drop_rate,
                c.object_translation_sigma,
                c.object_rotation_sigma,
                c.depth_noise.subpixel,
            ]
        };
        for (a, b) in noise(&h).iter().zip(noise(&d)) {
            assert_eq!(*a, 0.5 * b);
        }
        // What is not noise stays.
        assert_eq!(
            (h.hand_offset_tau, h.body_offset_tau, h.object_tau),
            (d.hand_offset_tau, d.body_offset_tau, d.object_tau)
        );
        assert_eq!(h.contact_threshold, d.contact_threshold);
        assert_eq!(h.depth_noise.baseline, d.depth_noise.baseline);
        assert_eq!(h.depth_noise.focal_native, d.depth_noise.focal_native);
        // Every serialized field is either scaled or kept: a new noise field must be added to
        // `scaled` (this count fails when the struct grows).
        let fields = toml::Table::try_from(&d).unwrap();
        let flat: usize = fields
            .values()
            .map(|v| v.as_table().map_or(1, |t| t.len()))
            .sum();
        assert_eq!(
            flat,
            1 + 8 + 3 + 1 + 2,
            "ideal, 8 scaled, 3 taus, threshold, camera"
        );
        // A drop rate scaled past 1 is refused by validation.
        let bad = PerceptionConfig {
            hand_drop_rate: 0.6,
            ..d
        }
        .scaled(2.0);
        assert!(bad.validate("test").is_err());
    }
    use super::*;

    #[test]
    fn ou_has_the_stated_deviation_and_memory() {
        let mut n = rng(7, 0);
        let mut p = Ou::new(&mut n, 0.02, 1.0, 1.0 / 30.0);
        let xs: Vec<Vector3<f64>> = (0..30_000).map(|_| p.step(&mut n)).collect();
        let var = xs.iter().map(|x| x.x * x.x).sum::<f64>() / xs.len() as f64;
        assert!((var.sqrt() - 0.02).abs() < 0.002, "σ {}", var.sqrt());
        // Lag-30 (1 s) autocorrelation ≈ e^-1.
        let c: f64 =
            xs.windows(31).map(|w| w[0].x * w[30].x).sum::<f64>() / (xs.len() - 30) as f64 / var;
        assert!((c - (-1f64).exp()).abs() < 0.08, "ρ(1 s) {c}");
    }

    #[test]
    fn a_perception_file_sets_its_fields_and_keeps_the_defaults_of_the_rest() {
        let c = PerceptionConfig::parse(
            "object_translation_sigma = 0.003\n[depth_noise]\nsubpixel = 0.2\n",
            "sweep.toml",
        )
        .unwrap();
        let expected = PerceptionConfig {
            object_translation_sigma: 0.003,
            depth_noise: DepthNoise {
                subpixel: 0.2,
                ..DepthNoise::default()
            },
            ..PerceptionConfig::default()
        };
        assert_eq!(c, expected);
        assert_eq!(
            PerceptionConfig::load("default").unwrap(),
            PerceptionConfig::default()
        );
        assert_eq!(
            PerceptionConfig::load("ideal").unwrap(),
            PerceptionConfig::ideal()
        );
        // A run's config.toml: its [perception] table, the other keys ignored.
        #[derive(serde::Serialize)]
        struct Run {
            trials: u64,
            methods: Vec<String>,
            perception: PerceptionConfig,
        }
        let text = toml::to_string(&Run {
            trials: 3,
            methods: vec!["direct".into()],
            perception: expected.clone(),
        })
        .unwrap();
        assert_eq!(
            PerceptionConfig::parse(&text, "config.toml").unwrap(),
            expected
        );
    }

    #[test]
    fn a_bad_perception_file_is_refused_naming_the_file_and_the_field() {
        let err = |text: &str| {
            PerceptionConfig::parse(text, "sweep.toml")
                .unwrap_err()
                .to_string()
        };
        for (text, field) in [
            ("object_sigma = 0.1", "object_sigma"),
            ("object_tau = \"slow\"", "object_tau"),
            (
                "[perception]\nobject_tau = \"slow\"",
                "perception.object_tau",
            ),
            ("[depth_noise]\nsubpixels = 0.1", "subpixels"),
            ("object_tau = 0.0", "object_tau"),
            ("hand_drop_rate = 1.0", "hand_drop_rate"),
            ("hand_offset_sigma = -0.01", "hand_offset_sigma"),
            ("[depth_noise]\nbaseline = 0.0", "depth_noise.baseline"),
            ("perception = 3", "perception"),
        ] {
            let e = err(text);
            assert!(e.contains("sweep.toml") && e.contains(field), "{text}: {e}");
            assert_eq!(e.lines().count(), 1, "{e}");
        }
        assert!(matches!(
            PerceptionConfig::load("psychic"),
            Err(PerceptionError::Unknown(_))
        ));
        assert!(matches!(
            PerceptionConfig::load("/no/such/noise.toml"),
            Err(PerceptionError::Read { .. })
        ));
    }

    #[test]
    fn seeds_depend_on_task_demonstrator_and_trial() {
        let s = perception_seed("fruit_place", "1", 0);
        assert_eq!(s, perception_seed("fruit_place", "1", 0));
        assert_ne!(s, perception_seed("fruit_place", "2", 0));
        assert_ne!(s, perception_seed("fruit_place", "1", 1));
        assert_ne!(s, perception_seed("pour_water", "1", 0));
    }
}
