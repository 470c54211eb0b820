//! Sweeps physics settings over the reference grasp scenarios and prints slip, lift and speed.
//! `cargo run --release -p scenes --example settings_sweep`
use scenes::config::PhysicsConfig;
use scenes::scenario::{Grasp, GraspScenario, run_grasp};

fn main() {
    let base = PhysicsConfig::default();
    let variants: Vec<(&str, PhysicsConfig)> = vec![
        (
            "dt 1/500, 4 substeps, 1 pgs",
            PhysicsConfig {
                dt: 1.0 / 500.0,
                solver_iterations: 4,
                pgs_iterations: 1,
                ..base.clone()
            },
        ),
        (
            "dt 1/500, 1 substep, 4 pgs",
            PhysicsConfig {
                dt: 1.0 / 500.0,
                solver_iterations: 1,
                pgs_iterations: 4,
                ..base.clone()
            },
        ),
        (
            "dt 1/500, 1 substep, 8 pgs",
            PhysicsConfig {
                dt: 1.0 / 500.0,
                solver_iterations: 1,
                pgs_iterations: 8,
                ..base.clone()
            },
        ),
        (
            "dt 1/400, 1 substep, 4 pgs",
            PhysicsConfig {
                dt: 1.0 / 400.0,
                solver_iterations: 1,
                pgs_iterations: 4,
                ..base.clone()
            },
        ),
        (
            "dt 1/300, 1 substep, 4 pgs",
            PhysicsConfig {
                dt: 1.0 / 300.0,
                solver_iterations: 1,
                pgs_iterations: 4,
                ..base.clone()
            },
        ),
        (
            "dt 1/200, 1 substep, 8 pgs",
            PhysicsConfig {
                dt: 1.0 / 200.0,
                solver_iterations: 1,
                pgs_iterations: 8,
                ..base.clone()
            },
        ),
        (
            "dt 1/100, 1 substep, 8 pgs",
            PhysicsConfig {
                dt: 1.0 / 100.0,
                solver_iterations: 1,
                pgs_iterations: 8,
                ..base.clone()
            },
        ),
        (
            "dt 1/500, 1 substep, 4 pgs, mimic as coupled linkage",
            PhysicsConfig {
                dt: 1.0 / 500.0,
                solver_iterations: 1,
                pgs_iterations: 4,
                mimic: scenes::config::MimicModel::Coupled,
                ..base.clone()
            },
        ),
    ];
    println!("| settings | grasp | rise m | net slip mm | cum slip mm | health | wall s | RTF |");
    println!("|---|---|---|---|---|---|---|---|");
    for (name, cfg) in variants {
        for (g, off) in [Grasp::Power, Grasp::Pinch]
            .into_iter()
            .flat_map(|g| [[0.0, 0.0], [0.01, -0.01], [-0.01, 0.01]].map(|o| (g, o)))
        {
            let s = GraspScenario {
                physics: cfg.clone(),
                offset: off,
                ..GraspScenario::new(g)
            };
            let t = std::time::Instant::now();
            match run_grasp(&s) {
                Ok(o) => {
                    let wall = t.elapsed().as_secs_f64();
                    println!(
                        "| {name} | {g:?} {off:?} | {:.3} | {:.1} | {:.1} | {} | {:.2} | {:.1} |",
                        o.max_rise,
                        o.net_slip * 1e3,
                        o.cumulative_slip * 1e3,
                        o.health
                            .as_ref()
                            .map_or("ok".to_string(), |h| format!("{:?}", h.kind)),
                        wall,
                        o.sim_time / wall
                    );
                }
                Err(e) => println!("| {name} | {g:?} {off:?} | error: {e} |"),
            }
        }
    }
}
