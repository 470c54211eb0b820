//! Physics and kinematics benchmarks (`cargo bench -p scenes`).
//!
//! Each physics benchmark iteration is 100 steps (0.2 s simulated at the default dt 1/500 s); divan's
//! `items/s` column is steps per second, so real-time factor = steps/s × dt.

use divan::counter::ItemsCount;
use nalgebra::{Isometry3, Vector3};
use scenes::config::PhysicsConfig;
use scenes::objects::ObjectSpec;
use scenes::robot::RobotModel;
use scenes::world::World;

const STEPS: usize = 100;

fn main() {
    divan::main();
}

/// FK of every link plus the palm-centre Jacobian (one arm's chain is a part of the tree).
#[divan::bench]
fn fk_and_jacobian(bencher: divan::Bencher) {
    let r = RobotModel::project_default();
    let q = r.home_configuration();
    bencher.bench_local(|| {
        let poses = r.kinematics.fk(divan::black_box(&q));
        r.kinematics
            .jacobian(&poses, r.right.palm_center, &Vector3::zeros())
    });
}

/// The full dual-arm robot alone, holding its home pose.
#[divan::bench(sample_count = 20)]
fn step_robot_alone(bencher: divan::Bencher) {
    let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
    bencher.counter(ItemsCount::new(STEPS)).bench_local(|| {
        for _ in 0..STEPS {
            w.step();
        }
    });
}

/// The robot, ten dynamic objects on the table, and the right hand holding a box it has
/// just grasped (contacts between four fingers, the thumb, the palm and the box).
#[divan::bench(sample_count = 20)]
fn step_robot_ten_objects_grasping(bencher: divan::Bencher) {
    let mut w = scenes::scenario::grasp_in_progress_with_clutter().unwrap();
    bencher.counter(ItemsCount::new(STEPS)).bench_local(|| {
        for _ in 0..STEPS {
            w.step();
        }
    });
}

/// One depth image from the head camera (212 × 120 rays) of the robot and a box.
#[divan::bench(sample_count = 20)]
fn render_head_camera(bencher: divan::Bencher) {
    let mut w = World::with_default_robot(PhysicsConfig::default()).unwrap();
    w.add_object(ObjectSpec::cuboid(
        "box",
        [0.03, 0.03, 0.05],
        0.15,
        0.8,
        Isometry3::translation(0.45, -0.1, 0.05),
    ))
    .unwrap();
    w.step();
    let cam = scenes::camera::Camera::head_mounted();
    bencher.bench_local(|| scenes::camera::render(&w, &cam));
}

/// Distance from 100 points on and off the lemon's convex hull (its surface points moved 0–18 mm
/// outward along the ray from the lemon's origin) to the hull (the query the
/// perception's interaction distances and the demonstrator's finger closure make on fruits);
/// `items/s` is queries per second.
#[divan::bench]
fn lemon_hull_distance(bencher: divan::Bencher) {
    let q = scenes::world::ShapeQuery::new(&scenes::library::lemon(Isometry3::identity()).shape)
        .unwrap();
    let id = Isometry3::identity();
    let points: Vec<nalgebra::Point3<f64>> = q
        .surface_points(100)
        .iter()
        .enumerate()
        .map(|(i, p)| p + p.coords.normalize() * (0.002 * (i % 10) as f64))
        .collect();
    bencher
        .counter(ItemsCount::new(points.len()))
        .bench_local(|| {
            points
                .iter()
                .map(|p| q.distance(&id, divan::black_box(p)))
                .sum::<f64>()
        });
}
