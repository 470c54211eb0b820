//! `objr sweep`: success against perception-noise scale, the robustness curve (Fig. 6,
//! issue 28).
//!
//! Each scale `s` is one ordinary run ([`crate::run::run`]) into `DIR/scale-<s>/` (its own
//! `trials.csv`, `config.toml` and `provenance.json`) with the base perception's every noise
//! source multiplied by `s` ([`PerceptionConfig::scaled`]; scale 0 is noise-free). The same
//! trial keys run at every scale, so the points are paired: a trial's layout and demonstration
//! are the same at every scale, and only the observation noise grows. The figure pools the
//! tasks: a point is one method at one scale over every task and trial. `DIR/fig6.csv` also
//! holds each task's own point.
//!
//! The ceiling line ([`crate::ceiling`], on unless `--no-ceiling`): the privileged oracle
//! planning from the same observations at each scale, `DIR/scale-<s>/oracle.csv`, drawn as
//! `oracle-observed`.
//!
//! Written into `DIR`: `fig6.csv`, `fig6.svg`, `fig6.png` and `report.md`, each atomically.
//! With `--resume` the trials already in a scale's directory are kept, so an interrupted sweep
//! goes on, and a sweep with more scales or trials adds only the new ones.

use crate::atomic::write_atomic;
use crate::error::HarnessError;
pub use crate::report::fig6::SweepPoint;
use crate::report::rows::{ReportRow, load};
use crate::run::{DemoSource, RunConfig, RunOptions};
use std::path::{Path, PathBuf};
use tasks::perception::PerceptionConfig;

/// The scales of issue 28's curve: noise-free, half, the default, 1.5× and twice.
pub const DEFAULT_SCALES: [f64; 5] = [0.0, 0.5, 1.0, 1.5, 2.0];

/// What a sweep runs.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepConfig {
    pub tasks: Vec<String>,
    pub methods: Vec<String>,
    /// Noise scales, each finite and ≥ 0, no two equal.
    pub scales: Vec<f64>,
    pub first_trial: u64,
    pub trials: u64,
    /// Built-in demonstrator id or the path of a profile.
    pub demonstrator: String,
    /// The perception every scale multiplies (not ideal).
    pub perception: PerceptionConfig,
    /// Whether to run the ceiling line ([`crate::ceiling`]) as well.
    pub ceiling: bool,
}

/// The directory of scale `s`: `DIR/scale-<s>`, with `s` written as Rust prints it
/// (`scale-0`, `scale-0.5`, `scale-1`, `scale-1.5`).
pub fn scale_dir(out: &Path, scale: f64) -> PathBuf {
    out.join(format!("scale-{scale}"))
}

/// Parses `--scales` (comma-separated numbers).
pub fn parse_scales(arg: &str) -> Result<Vec<f64>, HarnessError> {
    let mut out: Vec<f64> = vec![];
    for part in arg.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let s: f64 = part.parse().map_err(|_| {
            HarnessError::BadInput(format!(
                "--scales: '{part}' is not a number (expected comma-separated scales >= 0, \
                 e.g. 0,0.5,1,1.5,2)"
            ))
        })?;
        if !(s.is_finite() && s >= 0.0) {
            return Err(HarnessError::BadInput(format!(
                "--scales: {part}: expected a finite scale >= 0"
            )));
        }
        if out.contains(&s) {
            return Err(HarnessError::BadInput(format!(
                "--scales: {part} is given twice"
            )));
        }
        out.push(s);
    }
    if out.is_empty() {
        return Err(HarnessError::BadInput(
            "--scales: expected at least one scale".into(),
        ));
    }
    Ok(out)
}

impl SweepConfig {
    /// The run of scale `scale`.
    fn run_config(&self, scale: f64) -> Result<RunConfig, HarnessError> {
        let perception = self.perception.scaled(scale);
        perception
            .validate(&format!("the perception scaled by {scale}"))
            .map_err(|e| HarnessError::BadInput(format!("--scales: {e}")))?;
        Ok(RunConfig {
            tasks: self.tasks.clone(),
            methods: self.methods.clone(),
            ablate: vec![],
            demo: DemoSource::Synthetic {
                demonstrator: self.demonstrator.clone(),
            },
            perception,
            first_trial: self.first_trial,
            trials: self.trials,
            shard: (0, 1),
            layer_off: vec![],
        })
    }

    /// Checks what no run would: a sweep of an ideal perception has nothing to scale.
    fn validate(&self) -> Result<(), HarnessError> {
        if self.perception.ideal {
            return Err(HarnessError::BadInput(
                "--perception ideal: a sweep scales the perception's noise, and ideal has none \
                 (scale 0 is the noise-free point)"
                    .into(),
            ));
        }
        if self.scales.is_empty() {
            return Err(HarnessError::BadInput(
                "--scales: expected at least one scale".into(),
            ));
        }
        Ok(())
    }
}

/// Runs every scale into `opts.out/scale-<s>/` and writes the figure, its CSV and
/// `report.md` into `opts.out`. Returns the points (per task and pooled).
pub fn run(config: &SweepConfig, opts: &RunOptions) -> Result<Vec<SweepPoint>, HarnessError> {
    config.validate()?;
    // Every scale's configuration is checked before the first trial runs.
    let runs: Vec<RunConfig> = config
        .scales
        .iter()
        .map(|&s| config.run_config(s))
        .collect::<Result<_, _>>()?;
    for (i, (&scale, rc)) in config.scales.iter().zip(&runs).enumerate() {
        let o = RunOptions {
            out: scale_dir(&opts.out, scale),
            ..opts.clone()
        };
        if opts.progress != crate::progress::Progress::Off {
            // Each scale's own progress follows this line.
            eprintln!(
                "objr sweep: scale {scale} ({} of {}) into {}",
                i + 1,
                config.scales.len(),
                o.out.display()
            );
        }
        crate::run::run(rc, &o)?;
        if config.ceiling {
            let id = demonstrator_id(config)?;
            if opts.progress != crate::progress::Progress::Off {
                eprintln!(
                    "objr sweep: scale {scale}: the oracle planning from observations ({} trials)",
                    config.tasks.len() as u64 * config.trials
                );
            }
            let run = crate::ceiling::CeilingRun {
                tasks: &config.tasks,
                first_trial: config.first_trial,
                trials: config.trials,
                demonstrator: &id,
                perception: &rc.perception,
            };
            crate::ceiling::run_scale(&run, &o.out, opts.threads, opts.resume, opts.progress)?;
        }
    }
    let points = points(config, &opts.out)?;
    write(config, &points, &opts.out)?;
    Ok(points)
}

/// The points of a finished sweep, read from its scale directories: for each method and
/// scale, each task's (in `config.tasks` order) and then all tasks' (`task` = `all`).
pub fn points(config: &SweepConfig, out: &Path) -> Result<Vec<SweepPoint>, HarnessError> {
    let trials = config.first_trial..config.first_trial + config.trials;
    let mut rows_by_scale: Vec<Vec<ReportRow>> = vec![];
    for &s in &config.scales {
        let rows: Vec<ReportRow> = load(&scale_dir(out, s))?
            .into_iter()
            .filter(|r| {
                r.key.variant == "full"
                    && trials.contains(&r.key.trial)
                    && config.tasks.contains(&r.key.task)
                    && config.methods.contains(&r.key.method)
            })
            .collect();
        rows_by_scale.push(rows);
    }
    let mut points = vec![];
    for m in &config.methods {
        for (&scale, rows) in config.scales.iter().zip(&rows_by_scale) {
            let outcomes: Vec<(&str, bool)> = rows
                .iter()
                .filter(|r| &r.key.method == m)
                .map(|r| (r.key.task.as_str(), r.success))
                .collect();
            push_points(&mut points, m, scale, &config.tasks, &outcomes);
        }
    }
    if config.ceiling {
        let id = demonstrator_id(config)?;
        for &scale in &config.scales {
            let rows = crate::ceiling::load(&scale_dir(out, scale))?;
            let outcomes: Vec<(&str, bool)> = rows
                .iter()
                .filter(|r| trials.contains(&r.trial) && r.demonstrator == id)
                .map(|r| (r.task.as_str(), r.success))
                .collect();
            push_points(
                &mut points,
                crate::ceiling::CEILING,
                scale,
                &config.tasks,
                &outcomes,
            );
        }
    }
    Ok(points)
}

/// Appends one line's points at `scale`: each task's (in `tasks` order, from the `(task,
/// success)` outcomes) and then all of them pooled (`task` = `all`, over the tasks listed).
fn push_points(
    points: &mut Vec<SweepPoint>,
    method: &str,
    scale: f64,
    tasks: &[String],
    outcomes: &[(&str, bool)],
) {
    let point = |task: &str, cell: &[&(&str, bool)]| SweepPoint {
        method: method.into(),
        task: task.into(),
        scale,
        successes: cell.iter().filter(|o| o.1).count() as u64,
        trials: cell.len() as u64,
    };
    let listed: Vec<&(&str, bool)> = outcomes
        .iter()
        .filter(|o| tasks.iter().any(|t| t == o.0))
        .collect();
    for t in tasks {
        let cell: Vec<&(&str, bool)> = listed.iter().copied().filter(|o| o.0 == t).collect();
        points.push(point(t, &cell));
    }
    points.push(point("all", &listed));
}

/// The id of the sweep's demonstrator (a built-in id or a profile's).
fn demonstrator_id(config: &SweepConfig) -> Result<String, HarnessError> {
    Ok(
        tasks::demonstrator::Demonstrator::load(&config.demonstrator)
            .map_err(|e| HarnessError::BadInput(e.to_string()))?
            .id,
    )
}

/// The lines of the figure and the report: the methods, then the ceiling if it ran.
fn lines(config: &SweepConfig) -> Vec<String> {
    let mut v = config.methods.clone();
    if config.ceiling {
        v.push(crate::ceiling::CEILING.into());
    }
    v
}

/// `fig6.csv`: one line per point.
pub fn csv(points: &[SweepPoint]) -> String {
    let mut s = String::from("method,task,scale,successes,trials,rate,wilson_lo,wilson_hi\n");
    for p in points {
        let (r, lo, hi) = if p.trials > 0 {
            p.rate()
        } else {
            (f64::NAN, f64::NAN, f64::NAN)
        };
        let cell = |x: f64| {
            if x.is_nan() {
                String::new()
            } else {
                format!("{x:.4}")
            }
        };
        s.push_str(&format!(
            "{},{},{},{},{},{},{},{}\n",
            p.method,
            p.task,
            p.scale,
            p.successes,
            p.trials,
            cell(r),
            cell(lo),
            cell(hi)
        ));
    }
    s
}

/// `report.md`: the pooled table (methods × scales) and each task's.
pub fn markdown(config: &SweepConfig, points: &[SweepPoint]) -> String {
    let mut s = String::from("# Success against perception-noise scale (Fig. 6)\n\n");
    s.push_str(&format!(
        "Every noise source of the perception model multiplied by the scale (1 = the default \
         perception, 0 = noise-free); trials {}–{} of {}, demonstrator {}, variant full. Each \
         cell: successes / trials, the rate and its Wilson 95 % interval. The same trials run \
         at every scale. Each scale's run is in `scale-<s>/`.\n\n![Fig. 6](fig6.svg)\n",
        config.first_trial,
        config.first_trial + config.trials.max(1) - 1,
        config.tasks.join(", "),
        config.demonstrator,
    ));
    let mut groups = vec!["all".to_string()];
    groups.extend(config.tasks.iter().cloned());
    for g in &groups {
        s.push_str(&if g == "all" {
            "\n## All tasks\n\n".to_string()
        } else {
            format!("\n## {g}\n\n")
        });
        s.push_str("| method |");
        for sc in &config.scales {
            s.push_str(&format!(" ×{sc} |"));
        }
        s.push_str("\n|---|");
        s.push_str(&"---|".repeat(config.scales.len()));
        s.push('\n');
        for m in &lines(config) {
            s.push_str(&format!("| {m} |"));
            for sc in &config.scales {
                let p = points
                    .iter()
                    .find(|p| &p.method == m && &p.task == g && p.scale == *sc);
                match p {
                    Some(p) if p.trials > 0 => {
                        let (r, lo, hi) = p.rate();
                        s.push_str(&format!(
                            " {}/{} ({:.0} %, [{:.0}, {:.0}]) |",
                            p.successes,
                            p.trials,
                            100.0 * r,
                            100.0 * lo,
                            100.0 * hi
                        ));
                    }
                    _ => s.push_str(" – |"),
                }
            }
            s.push('\n');
        }
    }
    if config.ceiling {
        s.push_str(
            "\n`oracle-observed` is the ceiling: the privileged oracle (object-specific grasps, \
             closed-loop script) planning from the same observations as the methods, on the \
             same trials (`scale-<s>/oracle.csv`). Its script is written from the observed \
             layout, and each look at an object sees it with the model's tracking error.\n",
        );
    } else {
        s.push_str("\nThe ceiling line (the oracle planning from observations) was not run.\n");
    }
    s
}

/// Writes `fig6.csv`, `fig6.svg`, `fig6.png` and `report.md` into `out`.
pub fn write(config: &SweepConfig, points: &[SweepPoint], out: &Path) -> Result<(), HarnessError> {
    std::fs::create_dir_all(out)
        .map_err(|e| HarnessError::Io(format!("{}: {e}", out.display())))?;
    write_atomic(&out.join("fig6.csv"), csv(points).as_bytes())?;
    let pooled: Vec<&SweepPoint> = points.iter().filter(|p| p.task == "all").collect();
    let svg = crate::report::fig6::svg(&pooled, &lines(config))
        .map_err(|e| HarnessError::Io(format!("fig6.svg: {e}")))?;
    write_atomic(&out.join("fig6.svg"), svg.as_bytes())?;
    crate::report::fig6::png(&pooled, &lines(config), &out.join("fig6.png"))
        .map_err(|e| HarnessError::Io(format!("fig6.png: {e}")))?;
    write_atomic(&out.join("report.md"), markdown(config, points).as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_parse_and_bad_ones_are_named() {
        assert_eq!(
            parse_scales("0, 0.5,1,1.5,2").unwrap(),
            DEFAULT_SCALES.to_vec()
        );
        for (arg, says) in [
            ("0,x", "'x' is not a number"),
            ("-1", "expected a finite scale >= 0"),
            ("inf", "expected a finite scale >= 0"),
            ("1,1", "given twice"),
            ("", "at least one"),
        ] {
            let e = parse_scales(arg).unwrap_err();
            assert!(
                e.is_bad_input() && e.to_string().contains(says),
                "{arg}: {e}"
            );
        }
    }

    #[test]
    fn scale_directories_are_named_by_the_scale() {
        let d = Path::new("r");
        assert_eq!(scale_dir(d, 0.0), Path::new("r/scale-0"));
        assert_eq!(scale_dir(d, 0.5), Path::new("r/scale-0.5"));
        assert_eq!(scale_dir(d, 2.0), Path::new("r/scale-2"));
    }

    #[test]
    fn an_ideal_base_or_an_invalid_scaled_perception_is_refused() {
        let base = SweepConfig {
            tasks: vec!["fruit_place".into()],
            methods: vec!["direct".into()],
            scales: vec![0.0, 1.0],
            first_trial: 0,
            trials: 1,
            demonstrator: "1".into(),
            perception: PerceptionConfig::ideal(),
            ceiling: false,
        };
        assert!(base.validate().unwrap_err().to_string().contains("ideal"));
        let drop = SweepConfig {
            perception: PerceptionConfig {
                hand_drop_rate: 0.4,
                ..Default::default()
            },
            scales: vec![1.0, 3.0],
            ..base
        };
        drop.validate().unwrap();
        assert!(drop.run_config(1.0).is_ok());
        let e = drop.run_config(3.0).unwrap_err();
        assert!(
            e.is_bad_input() && e.to_string().contains("hand_drop_rate"),
            "{e}"
        );
    }

    #[test]
    fn the_csv_and_the_report_hold_every_point() {
        let config = SweepConfig {
            tasks: vec!["a".into(), "b".into()],
            methods: vec!["m".into()],
            scales: vec![0.0, 1.0],
            first_trial: 0,
            trials: 4,
            demonstrator: "1".into(),
            perception: Default::default(),
            ceiling: true,
        };
        let p = |task: &str, scale: f64, successes: u64, trials: u64| SweepPoint {
            method: "m".into(),
            task: task.into(),
            scale,
            successes,
            trials,
        };
        let mut points = vec![
            p("a", 0.0, 4, 4),
            p("b", 0.0, 2, 4),
            p("all", 0.0, 6, 8),
            p("a", 1.0, 0, 4),
            p("b", 1.0, 0, 0),
            p("all", 1.0, 0, 4),
        ];
        let c = csv(&points);
        let lines: Vec<&str> = c.lines().collect();
        assert_eq!(lines.len(), 7);
        assert!(lines[3].starts_with("m,all,0,6,8,0.7500,"), "{}", lines[3]);
        // A point without trials has no rate.
        assert_eq!(lines[5], "m,b,1,0,0,,,");
        let md = markdown(&config, &points);
        assert!(md.contains("| m | 6/8 (75 %, ["), "{md}");
        assert!(
            md.contains("| m | 2/4 (50 %, [") && md.contains(" – |"),
            "{md}"
        );
        // The ceiling is a line of its own in every table, and the report says what it is.
        points.push(SweepPoint {
            method: crate::ceiling::CEILING.into(),
            ..p("all", 1.0, 3, 4)
        });
        let md = markdown(&config, &points);
        assert!(md.contains("| oracle-observed | – | 3/4 (75 %, ["), "{md}");
        assert!(md.contains("is the ceiling"), "{md}");
        let md = markdown(
            &SweepConfig {
                ceiling: false,
                ..config
            },
            &points,
        );
        assert!(
            !md.contains("| oracle-observed |") && md.contains("was not run"),
            "{md}"
        );
    }
}
