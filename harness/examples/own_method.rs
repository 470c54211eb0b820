//! A retargeting method of your own, added without touching the project's crates: this one
//! file, and the one registry line in `main`. Every `objr` command takes it:
//!
//! ```sh
//! cargo run --release --example own_method -- run --task fruit_place --method slow_direct,direct --trials 2 --out runs/mine
//! cargo run --release --example own_method -- report runs/mine
//! ```
//!
//! `slow_direct` is `direct` (the paper's Fig. 1 conventional pipeline) played at half the
//! demonstration's speed: the same arm and finger targets, each held twice as long, which
//! gives the arms and the hand's controller more time to follow. Its switch `full-speed`
//! plays the demonstration at its own speed, which is `direct`'s plan. `harness/tests/
//! own_method.rs` runs it through `objr run` and `objr report`.

use baselines::direct::Direct;
use baselines::{MethodError, MethodInput, MethodOutput, Retargeter, Switch};
use std::process::ExitCode;

/// How much slower than the demonstration the plan is played.
pub const SLOW_DOWN: f64 = 2.0;

/// `direct`, slowed down by `factor`.
pub struct SlowDirect {
    factor: f64,
}

impl Default for SlowDirect {
    fn default() -> Self {
        Self { factor: SLOW_DOWN }
    }
}

impl Retargeter for SlowDirect {
    fn id(&self) -> &'static str {
        "slow_direct"
    }

    fn label(&self) -> &'static str {
        "Direct (half speed)"
    }

    fn switches(&self) -> &'static [Switch] {
        &[Switch {
            id: "full-speed",
            what: "the slow-down: the demonstration's own speed",
        }]
    }

    fn set_switches(&mut self, switches: &[&str]) -> Result<(), String> {
        for s in switches {
            match *s {
                "full-speed" => self.factor = 1.0,
                other => return Err(format!("slow_direct declares no switch '{other}'")),
            }
        }
        Ok(())
    }

    fn plan(&self, input: &MethodInput) -> Result<MethodOutput, MethodError> {
        let mut out = Direct.plan(input)?;
        if self.factor == 1.0 {
            return Ok(out);
        }
        let plan = &mut out.plan;
        // Direct's plan: an approach from home, then the demonstration from this tick on.
        let follow = plan.phases[1].start_tick;
        let frames = plan.targets.split_off(follow);
        let last = frames.len() - 1;
        let ticks = (last as f64 * self.factor).round() as usize;
        for k in 0..=ticks {
            let s = k as f64 / self.factor;
            let i = (s.floor() as usize).min(last);
            let u = s - i as f64;
            let (a, b) = (&frames[i], &frames[(i + 1).min(last)]);
            plan.targets
                .push(a.iter().zip(b).map(|(x, y)| x + (y - x) * u).collect());
        }
        // The reference is followed at the same slowed pace.
        let follow_s = follow as f64 * plan.control_dt;
        for t in &mut out.reference.times {
            if *t > follow_s {
                *t = follow_s + (*t - follow_s) * self.factor;
            }
        }
        Ok(out)
    }
}

/// The registry line.
pub const MINE: baselines::registry::Factory = || Box::new(SlowDirect::default());

fn main() -> ExitCode {
    harness::cli::main_with(&harness::cli::Extensions {
        methods: &[MINE],
        ..Default::default()
    })
}
