//! Grip closure (ours, not in the paper): while a hand holds a carried object, each finger the
//! demonstration has in contact is closed from its commanded flexion until the robot finger's
//! surface meets the observed object (how hard it then presses is the execution layer's
//! grasp closure, `scenes::executor::GraspClosure`).
//!
//! Why: the polytope solve matches the tetrahedra of the human grasp, but the robot's 1-DoF
//! coupled fingers are longer and thicker than the human's and can only approximate the human
//! fingertip positions; measured on the noise-free demo layouts, the solved fingertips ended
//! 1–2 cm off the object (`cargo run --release -p baselines --example grasp_offsets TASK`),
//! so a position-controlled hand commanded there touched with no force and the object slid
//! out. The closure aims each finger's command at the observed object, computed from the
//! observed object points at the planned palm pose (no trial ground truth); the execution
//! layer then closes the hand on the real object under a force limit, as an Inspire hand is
//! closed, whether this aim fell short of it or not.
//!
//! The finger's surface is its phalanx polyline (link origins proximal → tip; the thumb's
//! proximal → intermediate → distal → tip) swept by the robot's finger collision radius
//! (`scenes::description::FINGER_RADIUS`); it meets the object when a point of the
//! polyline comes within that radius of an object point.

use crate::chain::Chain;
use nalgebra::Point3;
use scenes::description::{FINGER_RADIUS, Side};
use scenes::robot::RobotModel;

/// Flexion step of the closure scan [rad] (0.01 rad moves a fingertip ~1 mm).
pub const CLOSURE_STEP: f64 = 0.01;
/// Points sampled per phalanx segment of the polyline.
const SEGMENT_SAMPLES: usize = 4;
/// Object points farther than this from the palm centre are ignored [m] (a hand's reach).
const REACH: f64 = 0.25;

/// The robot's finger polylines over one hand's actuators, in the hand-base frame.
#[derive(Debug, Clone)]
pub struct FingerGeometry {
    chain: Chain,
    dofs: Vec<usize>,
    template: Vec<f64>,
    /// Link indices of each finger's polyline, thumb … pinky.
    links: [Vec<usize>; 5],
    palm: usize,
}

impl FingerGeometry {
    /// The finger geometry of one hand of `robot`.
    ///
    /// # Panics
    /// If the robot's hand lacks the project's finger links (a programming error: the robot
    /// model is the project's).
    pub fn new(robot: &RobotModel, side: Side) -> Self {
        let c = robot.side(side);
        let kin = &robot.kinematics;
        let base_name = &kin.links()[c.hand_base].name;
        let prefix = base_name.trim_end_matches("hand_base");
        let link = |n: &str| {
            kin.link_id(&format!("{prefix}{n}"))
                .unwrap_or_else(|| panic!("robot link {prefix}{n}"))
        };
        let links: [Vec<usize>; 5] = std::array::from_fn(|f| match f {
            0 => [
                "thumb_proximal",
                "thumb_intermediate",
                "thumb_distal",
                "thumb_tip",
            ]
            .iter()
            .map(|n| link(n))
            .collect(),
            _ => {
                let name = ["index", "middle", "ring", "pinky"][f - 1];
                ["proximal", "intermediate", "tip"]
                    .iter()
                    .map(|s| link(&format!("{name}_{s}")))
                    .collect()
            }
        });
        let mut targets: Vec<usize> = links.iter().flatten().copied().collect();
        targets.push(c.palm_center);
        Self {
            chain: Chain::new(kin, c.hand_base, &targets, &c.hand_dofs),
            dofs: c.hand_dofs.clone(),
            template: robot.zero_configuration(),
            links,
            palm: c.palm_center,
        }
    }

    fn poses(&self, robot: &RobotModel, a: &[f64]) -> crate::chain::ChainPoses {
        self.chain.poses_with(&robot.kinematics, |d| {
            match self.dofs.iter().position(|&h| h == d) {
                Some(k) => a[k],
                None => self.template[d],
            }
        })
    }

    /// Points along finger `f`'s polyline at actuators `a` (hand-base frame).
    pub fn finger_points(&self, robot: &RobotModel, a: &[f64], f: usize) -> Vec<Point3<f64>> {
        let p = self.poses(robot, a);
        let v: Vec<Point3<f64>> = self.links[f]
            .iter()
            .map(|&l| Point3::from(self.chain.link_pose(&p, l).translation.vector))
            .collect();
        let mut out = vec![];
        for w in v.windows(2) {
            for s in 0..SEGMENT_SAMPLES {
                let u = (s + 1) as f64 / SEGMENT_SAMPLES as f64;
                out.push(w[0] + (w[1] - w[0]) * u);
            }
        }
        out
    }

    /// The object points within reach of the palm (hand-base frame in, hand-base frame out).
    pub fn near_palm(&self, robot: &RobotModel, cloud: &[Point3<f64>]) -> Vec<Point3<f64>> {
        let p = self.poses(robot, &vec![0.0; self.dofs.len()]);
        let palm = Point3::from(self.chain.link_pose(&p, self.palm).translation.vector);
        cloud
            .iter()
            .filter(|q| (*q - palm).norm() <= REACH)
            .copied()
            .collect()
    }

    /// Whether finger `f` at actuators `a` meets an object point of `cloud`.
    pub fn touches(&self, robot: &RobotModel, a: &[f64], f: usize, cloud: &[Point3<f64>]) -> bool {
        let r2 = FINGER_RADIUS * FINGER_RADIUS;
        self.finger_points(robot, a, f)
            .iter()
            .any(|p| cloud.iter().any(|q| (q - p).norm_squared() <= r2))
    }

    /// How deep [m] the object points of `cloud` reach into finger `f` at actuators `a`: the
    /// largest `FINGER_RADIUS − distance` from a point to the finger's polyline (exact
    /// point–segment distances); ≤ 0 when no point is within the finger's surface.
    pub fn penetration(
        &self,
        robot: &RobotModel,
        a: &[f64],
        f: usize,
        cloud: &[Point3<f64>],
    ) -> f64 {
        let p = self.poses(robot, a);
        let v: Vec<Point3<f64>> = self.links[f]
            .iter()
            .map(|&l| Point3::from(self.chain.link_pose(&p, l).translation.vector))
            .collect();
        let mut nearest = f64::INFINITY;
        for q in cloud {
            for w in v.windows(2) {
                let d = w[1] - w[0];
                let u = ((q - w[0]).dot(&d) / d.norm_squared().max(1e-18)).clamp(0.0, 1.0);
                nearest = nearest.min((q - (w[0] + d * u)).norm());
            }
        }
        FINGER_RADIUS - nearest
    }

    /// The largest value ≤ `a[actuator]` (in `CLOSURE_STEP`s, down to `lower`) of `actuator`
    /// at which `cloud` reaches at most `depth` into finger `f` (`lower` if deeper even there).
    pub fn open_clear(
        &self,
        robot: &RobotModel,
        a: &[f64],
        (f, actuator): (usize, usize),
        lower: f64,
        depth: f64,
        cloud: &[Point3<f64>],
    ) -> f64 {
        let mut x = a.to_vec();
        while x[actuator] > lower && self.penetration(robot, &x, f, cloud) > depth {
            x[actuator] = (x[actuator] - CLOSURE_STEP).max(lower);
        }
        x[actuator]
    }

    /// The smallest value ≥ `a[actuator]` (in `CLOSURE_STEP`s, up to `upper`) of `actuator`
    /// at which finger `f` meets `cloud`; `None` if it does not within the limit.
    pub fn close_onto(
        &self,
        robot: &RobotModel,
        a: &[f64],
        f: usize,
        actuator: usize,
        upper: f64,
        cloud: &[Point3<f64>],
    ) -> Option<f64> {
        let mut x = a.to_vec();
        loop {
            if self.touches(robot, &x, f, cloud) {
                return Some(x[actuator]);
            }
            if x[actuator] >= upper {
                return None;
            }
            x[actuator] = (x[actuator] + CLOSURE_STEP).min(upper);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn setup() -> (RobotModel, FingerGeometry, Vec<f64>) {
        let robot = RobotModel::project_default();
        let g = FingerGeometry::new(&robot, Side::Right);
        let open = vec![0.0; 6];
        (robot, g, open)
    }

    #[test]
    fn an_object_in_front_of_the_fingers_is_met_at_the_flexion_where_the_finger_reaches_it() {
        let (robot, g, open) = setup();
        // A point the index passes through at 0.6 rad, 8 mm (one radius) off its polyline.
        let mut half = open.clone();
        half[2] = 0.6;
        let tip = *g.finger_points(&robot, &half, 1).last().unwrap();
        let cloud = vec![tip];
        let got = g.close_onto(&robot, &open, 1, 2, 1.47, &cloud).unwrap();
        assert!(got > 0.0 && got <= 0.6 + 1e-9, "met at {got}");
        // Closing from the meeting flexion touches at once; the open finger does not touch.
        assert!(g.touches(&robot, &half, 1, &cloud));
        assert!(!g.touches(&robot, &open, 1, &cloud));
        // Other fingers do not move the index.
        assert_eq!(g.finger_points(&robot, &open, 1), {
            let mut o = open.clone();
            o[4] = 1.0;
            g.finger_points(&robot, &o, 1)
        });
    }

    #[test]
    fn penetration_is_the_depth_of_the_deepest_point_and_open_clear_backs_out_of_it() {
        let (robot, g, open) = setup();
        let mut bent = open.clone();
        bent[2] = 0.6;
        // A point on the index polyline's mid-segment (between samples): depth = the radius.
        let pts = g.finger_points(&robot, &bent, 1);
        let mid = pts[1] + (pts[2] - pts[1]) * 0.5;
        let depth = g.penetration(&robot, &bent, 1, &[mid]);
        assert!((depth - FINGER_RADIUS).abs() < 1e-9, "depth {depth}");
        // 3 mm beyond the surface sideways (the finger bends in the hand's x–z plane).
        let away = mid + nalgebra::Vector3::new(0.0, FINGER_RADIUS + 0.003, 0.0);
        assert!(g.penetration(&robot, &bent, 1, &[away]) < 0.0);
        // Opening backs the finger out until the point is at most 2 mm deep; a finger the
        // point does not reach stays where it is.
        let x = g.open_clear(&robot, &bent, (1, 2), 0.0, 0.002, &[mid]);
        assert!(x < 0.6, "opened to {x}");
        let mut at = bent.clone();
        at[2] = x;
        assert!(g.penetration(&robot, &at, 1, &[mid]) <= 0.002);
        at[2] = x + CLOSURE_STEP;
        assert!(
            g.penetration(&robot, &at, 1, &[mid]) > 0.002,
            "not the largest clear value"
        );
        let far = [Point3::new(2.0, 2.0, 2.0)];
        assert_eq!(g.open_clear(&robot, &bent, (1, 2), 0.0, 0.002, &far), 0.6);
    }

    #[test]
    fn a_finger_that_cannot_reach_the_object_is_not_closed() {
        let (robot, g, open) = setup();
        let far = vec![Point3::new(2.0, 2.0, 2.0)];
        assert_eq!(g.close_onto(&robot, &open, 1, 2, 1.47, &far), None);
        assert!(g.near_palm(&robot, &far).is_empty());
    }
}
