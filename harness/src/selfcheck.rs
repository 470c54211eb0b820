//! The robot self-check: builds the robot, checks the kinematic model against the physics,
//! runs the reference grasp scenarios (and their low-friction counterparts, which must fail)
//! and a dropped box, and reports each check with its measured value.

use scenes::config::PhysicsConfig;
use scenes::description::Side;
use scenes::kinematics::JointDrive;
use scenes::robot::RobotModel;
use scenes::scenario::{
    FAIL_MAX_RISE, FAIL_MIN_SLIP, Grasp, GraspScenario, HOLD_MAX_SLIP, HOLD_MIN_RISE, drop_box,
    fk_agreement, run_grasp,
};
use std::time::Instant;

/// One line of the report.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Check {
    pub name: String,
    pub passed: bool,
    pub measured: String,
    pub requirement: String,
}

/// The whole report.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Report {
    pub robot: String,
    pub checks: Vec<Check>,
    pub wall_s: f64,
}

impl Report {
    pub fn passed(&self) -> bool {
        self.checks.iter().all(|c| c.passed)
    }
}

fn check(name: &str, passed: bool, measured: String, requirement: &str) -> Check {
    Check {
        name: name.to_string(),
        passed,
        measured,
        requirement: requirement.to_string(),
    }
}

/// Runs every check. Errors are setup failures (the robot or a scenario could not be built).
pub fn run() -> anyhow::Result<Report> {
    let t0 = Instant::now();
    let robot = RobotModel::project_default();
    let kin = &robot.kinematics;
    let mimics = kin
        .joints()
        .iter()
        .filter(|j| matches!(j.drive, JointDrive::Mimic { .. }))
        .count();
    let hand_mass: f64 = kin
        .links()
        .iter()
        .enumerate()
        .filter(|(l, _)| kin.is_ancestor(robot.side(Side::Right).hand_base, *l))
        .map(|(_, l)| l.inertial.mass)
        .sum();
    let summary = format!(
        "{}: {} links, {} independent joints, {} mimic joints, right hand {:.3} kg",
        kin.name,
        kin.links().len(),
        kin.ndof(),
        mimics,
        hand_mass
    );
    let mut checks = vec![];
    let (dp, da) = fk_agreement(1, 5)?;
    checks.push(check(
        "FK: kinematic model vs Rapier links",
        dp < 1e-3 && da < 1e-3,
        format!("{:.2e} m, {:.2e} rad", dp, da),
        "< 1 mm and < 1 mrad",
    ));
    for grasp in [Grasp::Power, Grasp::Pinch] {
        let t = Instant::now();
        let o = run_grasp(&GraspScenario::new(grasp))?;
        let wall = t.elapsed().as_secs_f64();
        let ok = o.held();
        checks.push(check(
            &format!("{grasp:?} grasp: lift 15 cm, carry 30 cm, set down"),
            ok,
            format!(
                "rise {:.3} m, slip {:.1} mm net / {:.1} mm cumulative, health {}, {:.1}× real time",
                o.max_rise,
                o.net_slip * 1e3,
                o.cumulative_slip * 1e3,
                o.health.as_ref().map_or("ok".into(), |h| format!("{:?}", h.kind)),
                o.sim_time / wall
            ),
            &format!("rise > {HOLD_MIN_RISE} m, net slip < {} mm, healthy", HOLD_MAX_SLIP * 1e3),
        ));
        let o = run_grasp(&GraspScenario::new(grasp).with_friction(0.1))?;
        let failed = o.failed_honestly();
        checks.push(check(
            &format!("{grasp:?} grasp at friction 0.1 fails"),
            failed,
            format!("rise {:.3} m, slip {:.1} mm", o.max_rise, o.net_slip * 1e3),
            &format!(
                "healthy episode, drops it (rise < {FAIL_MAX_RISE} m) or slips > {} mm",
                FAIL_MIN_SLIP * 1e3
            ),
        ));
    }
    let samples = drop_box(PhysicsConfig::default(), 0.05, 1.5)?;
    let settled = samples
        .iter()
        .filter(|s| s.time >= 1.0)
        .all(|s| s.speed < 1e-3 && s.spin < 1e-2);
    let mut lowest = f64::INFINITY;
    let mut gain: f64 = 0.0;
    for s in &samples {
        gain = gain.max(s.energy - lowest);
        lowest = lowest.min(s.energy);
    }
    checks.push(check(
        "box dropped 5 cm settles",
        settled && gain <= 1e-3,
        format!("largest rise above the running energy minimum {gain:.2e} J"),
        "at rest (< 1 mm/s, < 0.01 rad/s) 1 s after release; energy never 1 mJ above its minimum",
    ));
    Ok(Report {
        robot: summary,
        checks,
        wall_s: t0.elapsed().as_secs_f64(),
    })
}
