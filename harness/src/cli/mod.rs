//! `objr`, the command line, as a library: [`main`] is the `objr` binary; [`main_with`] is
//! the same command line with methods and tasks of your own ([`Extensions`]) registered after
//! the built-in ones (`harness/examples/own_method.rs`, `own_task.rs`); [`run_args`] runs one
//! command line in-process, for tests. The flags are in `args.rs`; each subcommand's handler is here.

mod args;

use args::{Cli, Command, RunArgs, command};
use clap::FromArgMatches;
use std::process::ExitCode;

fn merge(dirs: &[std::path::PathBuf], out: &std::path::Path) -> ExitCode {
    match crate::merge::merge(dirs, out) {
        Ok(s) => {
            println!(
                "{}: {} trials from {} directories ({} duplicate rows identical and dropped)",
                out.join("trials.csv").display(),
                s.rows,
                dirs.len(),
                s.duplicates
            );
            ExitCode::SUCCESS
        }
        Err(e) => fail(e),
    }
}

/// A run directory the command reads must exist and hold a `trials.csv` (bad input if not).
fn run_dir(flag: &str, dir: &std::path::Path) -> Result<(), crate::run::HarnessError> {
    if dir.join("trials.csv").is_file() {
        Ok(())
    } else {
        Err(crate::run::HarnessError::BadInput(format!(
            "{flag} {}: expected a run directory holding trials.csv",
            dir.display()
        )))
    }
}

fn check(reference: &std::path::Path, run: &std::path::Path) -> ExitCode {
    if let Err(e) = run_dir("--reference", reference).and_then(|()| run_dir("--run", run)) {
        return fail(e);
    }
    let r = match crate::check::check(reference, run) {
        Ok(r) => r,
        Err(e) => return fail(e),
    };
    println!(
        "exact: {} reference trials compared, {} differ, {} missing from the run",
        r.compared,
        r.mismatches.len(),
        r.missing.len()
    );
    for m in r.mismatches.iter().take(20) {
        println!("  differs: {m}");
    }
    for m in r.missing.iter().take(20) {
        println!("  missing: {m}");
    }
    for f in &r.floors {
        println!(
            "floor {}/{}: {}/{} successes, required {} (baseline {}/{}) {}",
            f.floor.method,
            f.floor.variant,
            f.successes,
            f.trials,
            f.required
                .map_or("– (not run)".to_string(), |x| x.to_string()),
            f.floor.baseline_successes,
            f.floor.baseline_trials,
            if f.passed() { "ok" } else { "BELOW FLOOR" }
        );
    }
    if r.passed() {
        println!("check passed");
        ExitCode::SUCCESS
    } else {
        println!("check FAILED");
        ExitCode::from(1)
    }
}

fn replay(key: &str, mcap: &std::path::Path, run: Option<&std::path::Path>) -> ExitCode {
    match crate::replay::replay(key, mcap, run) {
        Ok(r) => {
            println!(
                "{key}: success {} {}; wrote {}",
                r.row.success,
                r.row.failure,
                mcap.display()
            );
            match r.differences {
                None => ExitCode::SUCCESS,
                Some(d) if d.is_empty() => {
                    println!("reproduces its trials.csv row exactly");
                    ExitCode::SUCCESS
                }
                Some(d) => {
                    for x in &d {
                        println!("  differs: {x}");
                    }
                    println!("does NOT reproduce its trials.csv row");
                    ExitCode::from(1)
                }
            }
        }
        Err(e) => fail(e),
    }
}

fn threads(t: Option<usize>) -> usize {
    t.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// Reports an error on stderr in one line and gives its exit code.
fn fail(e: crate::error::HarnessError) -> ExitCode {
    eprintln!("objr: {e}");
    ExitCode::from(e.exit_code())
}

fn split_list(s: &str) -> Vec<String> {
    s.split(',')
        .map(str::trim)
        .filter(|x| !x.is_empty())
        .map(String::from)
        .collect()
}

#[allow(clippy::too_many_arguments)]
fn sweep(
    task: &str,
    method: &str,
    scales: &str,
    trials: u64,
    seed: u64,
    demonstrator: &str,
    perception: &str,
    ceiling: bool,
    threads: usize,
    resume: bool,
    out: &std::path::Path,
) -> ExitCode {
    use crate::run::{HarnessError, resolve_ids};
    if trials == 0 {
        return fail(HarnessError::BadInput(
            "--trials 0: expected at least 1".into(),
        ));
    }
    if let Err(e) = crate::run::check_trial_range(seed, trials) {
        return fail(e);
    }
    let config = (|| {
        Ok::<_, HarnessError>(crate::sweep::SweepConfig {
            tasks: resolve_ids(task, &tasks::registry::ids(), "task")?,
            methods: resolve_ids(method, &baselines::ids(), "method")?,
            scales: crate::sweep::parse_scales(scales)?,
            first_trial: seed,
            trials,
            demonstrator: demonstrator.into(),
            perception: tasks::perception::PerceptionConfig::load(perception)
                .map_err(|e| HarnessError::BadInput(format!("--perception: {e}")))?,
            ceiling,
        })
    })();
    let config = match config {
        Ok(c) => c,
        Err(e) => return fail(e),
    };
    let opts = crate::run::RunOptions {
        out: out.to_path_buf(),
        threads,
        resume,
        progress: crate::progress::Progress::for_stderr(),
        record: false,
    };
    let t0 = std::time::Instant::now();
    match crate::sweep::run(&config, &opts) {
        Ok(points) => {
            for p in points.iter().filter(|p| p.task == "all") {
                let (r, lo, hi) = p.rate();
                println!(
                    "{:<12} x{:<4} {:>3}/{:<3} {:>5.1} % [{:.1}, {:.1}]",
                    p.method,
                    p.scale,
                    p.successes,
                    p.trials,
                    100.0 * r,
                    100.0 * lo,
                    100.0 * hi
                );
            }
            println!(
                "{}: fig6.csv, fig6.svg, fig6.png and report.md in {:.0} s",
                out.display(),
                t0.elapsed().as_secs_f64()
            );
            ExitCode::SUCCESS
        }
        Err(e) => fail(e),
    }
}

#[allow(clippy::too_many_arguments)]
fn paper(
    trials: u64,
    seed: u64,
    fig5_tasks: &str,
    methods: Option<&str>,
    perception: &str,
    threads_arg: Option<usize>,
    resume: bool,
    shard: Option<&str>,
    out: &std::path::Path,
) -> ExitCode {
    if trials == 0 {
        return fail(crate::run::HarnessError::BadInput(
            "--trials 0: expected at least 1".into(),
        ));
    }
    if let Err(e) = crate::run::check_trial_range(seed, trials) {
        return fail(e);
    }
    let mut config = crate::paper::PaperConfig::new(trials, seed, split_list(fig5_tasks));
    if let Some(m) = methods {
        let registered = baselines::ids();
        let asked = split_list(m);
        if let Some(bad) = asked.iter().find(|x| !registered.contains(&x.as_str())) {
            return fail(crate::run::HarnessError::BadInput(format!(
                "--methods: '{bad}' is not a registered method (expected some of: {})",
                registered.join(", ")
            )));
        }
        if asked.is_empty() {
            return fail(crate::run::HarnessError::BadInput(
                "--methods: expected at least one method".into(),
            ));
        }
        // The paper's methods in Table I's order, whatever order they were given in, then any
        // other registered method (a user's) in the order given.
        config.methods.retain(|x| asked.contains(x));
        for a in &asked {
            if !config.methods.contains(a) {
                config.methods.push(a.clone());
            }
        }
    }
    config.perception = match tasks::perception::PerceptionConfig::load(perception) {
        Ok(p) => p,
        Err(e) => {
            return fail(crate::run::HarnessError::BadInput(format!(
                "--perception: {e}"
            )));
        }
    };
    config.shard = match shard.map(crate::run::parse_shard).transpose() {
        Ok(Some(s)) => s,
        Ok(None) => match crate::run::shard_from_env() {
            Ok(s) => s.unwrap_or((0, 1)),
            Err(e) => return fail(e),
        },
        Err(e) => return fail(e),
    };
    let opts = crate::run::RunOptions {
        out: out.to_path_buf(),
        threads: threads(threads_arg),
        resume,
        progress: crate::progress::Progress::for_stderr(),
        record: false,
    };
    let t0 = std::time::Instant::now();
    match crate::paper::run(&config, &opts) {
        Ok(s) => {
            println!(
                "{}: {} trials ({} run, {} resumed) in {:.0} s; tables and figure in {}",
                out.join("trials.csv").display(),
                s.rows.len(),
                s.ran,
                s.skipped,
                t0.elapsed().as_secs_f64(),
                out.display()
            );
            ExitCode::SUCCESS
        }
        Err(e) => fail(e),
    }
}

fn report(
    dir: &std::path::Path,
    out: Option<&std::path::Path>,
    demonstrator: &str,
    fig5: &str,
) -> ExitCode {
    if let Err(e) = run_dir("report", dir) {
        return fail(e);
    }
    let opts = crate::report::ReportOptions {
        demonstrator: demonstrator.into(),
        fig5_tasks: split_list(fig5),
    };
    match crate::report::report(dir, out.unwrap_or(dir), &opts) {
        Ok(r) => {
            println!("{}", r.markdown);
            eprintln!(
                "wrote {} files to {}",
                r.files.len(),
                out.unwrap_or(dir).display()
            );
            ExitCode::SUCCESS
        }
        Err(e) => fail(e),
    }
}

fn run(a: RunArgs) -> ExitCode {
    use crate::run::*;
    let resolved = (|| -> Result<RunConfig, HarnessError> {
        let tasks = resolve_ids(&a.task, &tasks::registry::ids(), "task")?;
        let methods = resolve_ids(&a.method, &baselines::ids(), "method")?;
        let ablate = resolve_ablations(a.ablate.as_deref(), &methods)?;
        let perception = tasks::perception::PerceptionConfig::load(&a.perception)
            .map_err(|e| HarnessError::BadInput(format!("--perception: {e}")))?;
        if a.trials == 0 {
            return Err(HarnessError::BadInput(
                "--trials 0: expected at least 1".into(),
            ));
        }
        let shard = match &a.shard {
            Some(s) => parse_shard(s)?,
            None => shard_from_env()?.unwrap_or((0, 1)),
        };
        let demo = match &a.demo {
            Some(p) => DemoSource::File {
                path: p.display().to_string(),
            },
            None => DemoSource::Synthetic {
                demonstrator: a.demonstrator.clone(),
            },
        };
        crate::run::check_trial_range(a.seed, a.trials)?;
        let mut layer_off: Vec<String> = a
            .layer_off
            .as_deref()
            .unwrap_or("")
            .split(',')
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .map(String::from)
            .collect();
        layer_off.sort();
        layer_off.dedup();
        scenes::layer::Layer::with_off(&layer_off)
            .map_err(|e| HarnessError::BadInput(format!("--layer-off: {e}")))?;
        Ok(RunConfig {
            tasks,
            methods,
            ablate,
            demo,
            perception,
            first_trial: a.seed,
            trials: a.trials,
            shard,
            layer_off,
        })
    })();
    let config = match resolved {
        Ok(c) => c,
        Err(e) => {
            eprintln!("objr: {e}");
            return ExitCode::from(2);
        }
    };
    let threads = a
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let opts = RunOptions {
        out: a.out.clone(),
        threads,
        resume: a.resume,
        progress: crate::progress::Progress::for_stderr(),
        record: a.record,
    };
    match crate::run::run(&config, &opts) {
        Ok(s) => {
            let ok = s.rows.iter().filter(|r| r.success).count();
            println!(
                "{}: {} trials ({} run, {} resumed), {} succeeded",
                a.out.join("trials.csv").display(),
                s.rows.len(),
                s.ran,
                s.skipped,
                ok
            );
            ExitCode::SUCCESS
        }
        Err(e) => fail(e),
    }
}

fn demo(task: &str, demonstrator: &str, seed: u64, out: &std::path::Path) -> ExitCode {
    match crate::demo::run(task, demonstrator, seed, out) {
        Ok(s) => {
            println!(
                "wrote {}: {} by demonstrator {}, {} frames ({:.1} s), {} objects",
                out.display(),
                s.task,
                s.demonstrator,
                s.frames,
                s.duration_s,
                s.objects
            );
            ExitCode::SUCCESS
        }
        Err(e) => fail(e),
    }
}

fn scene(task: &str, seed: u64, json: bool, observed: Option<(&str, &str)>) -> ExitCode {
    let perception;
    let sees = match observed {
        None => crate::scene::OracleSees::Truth,
        Some((file, demonstrator)) => {
            perception = match tasks::perception::PerceptionConfig::load(file) {
                Ok(p) => p,
                Err(e) => {
                    eprintln!("objr: --perception: {e}");
                    return ExitCode::from(2);
                }
            };
            crate::scene::OracleSees::Observed {
                demonstrator,
                perception: &perception,
            }
        }
    };
    match crate::scene::run(task, seed, sees) {
        Ok(r) => {
            if json {
                match serde_json::to_string(&r) {
                    Ok(s) => println!("{s}"),
                    Err(e) => {
                        eprintln!("objr: cannot encode the report: {e}");
                        return ExitCode::from(1);
                    }
                }
            } else {
                println!(
                    "{} trial {} (layout seed {}){}",
                    r.task,
                    r.seed,
                    r.layout_seed,
                    if r.observed {
                        ", the oracle planning from observations"
                    } else {
                        ""
                    }
                );
                for s in &r.stages {
                    println!("  [{}] {}", if s.success { "ok" } else { "--" }, s.name);
                }
                println!(
                    "  {} {}; {:.1} s simulated in {:.1} s",
                    if r.success { "SUCCESS" } else { "FAILED" },
                    r.failure.unwrap_or(""),
                    r.sim_s,
                    r.wall_s
                );
                if let Some(e) = &r.plan_error {
                    println!("  the oracle could not plan from its observations: {e}");
                }
            }
            ExitCode::SUCCESS
        }
        Err(e) => fail(e),
    }
}

/// The `objr` binary: the command line of `std::env::args`.
pub fn main() -> ExitCode {
    run_args(std::env::args_os())
}

/// What a binary of your own adds to `objr`: methods and tasks, after the built-in ones.
#[derive(Default)]
pub struct Extensions<'a> {
    pub methods: &'a [baselines::registry::Factory],
    pub tasks: &'a [tasks::registry::Factory],
}

impl Extensions<'_> {
    /// Registers them ([`baselines::registry::install`], [`tasks::registry::install`]); an id
    /// that is already taken, or a registry already in use, is refused.
    pub fn install(&self) -> Result<(), String> {
        baselines::registry::install(self.methods)?;
        tasks::registry::install(self.tasks)
    }
}

/// `objr` with `extensions` registered after the built-in methods and tasks: a binary of your
/// own whose `main` calls this takes every command of `objr`, and `run`, `scene`, `paper`
/// and `report` know what it adds. An id that is already taken is bad input (exit 2).
pub fn main_with(extensions: &Extensions) -> ExitCode {
    if let Err(e) = extensions.install() {
        eprintln!("objr: {e}");
        return ExitCode::from(2);
    }
    main()
}

/// Runs one command line (`args[0]` is the program name). Bad flags exit 2 with clap's
/// message, `--help` and `--version` exit 0.
pub fn run_args<I, T>(args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match command()
        .try_get_matches_from(args)
        .and_then(|m| Cli::from_arg_matches(&m))
    {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    match cli.command {
        Command::Scene {
            task,
            seed,
            json,
            observed,
            perception,
            demonstrator,
        } => scene(
            &task,
            seed,
            json,
            observed.then_some((perception.as_str(), demonstrator.as_str())),
        ),
        Command::Demo {
            task,
            demonstrator,
            seed,
            out,
        } => demo(&task, &demonstrator, seed, &out),
        Command::Run(a) => run(a),
        Command::Paper {
            trials,
            seed,
            fig5_tasks,
            methods,
            perception,
            threads,
            resume,
            shard,
            out,
        } => paper(
            trials,
            seed,
            &fig5_tasks,
            methods.as_deref(),
            &perception,
            threads,
            resume,
            shard.as_deref(),
            &out,
        ),
        Command::Sweep {
            task,
            method,
            scales,
            trials,
            seed,
            demonstrator,
            perception,
            no_ceiling,
            threads: t,
            resume,
            out,
        } => sweep(
            &task,
            &method,
            &scales,
            trials,
            seed,
            &demonstrator,
            &perception,
            !no_ceiling,
            threads(t),
            resume,
            &out,
        ),
        Command::Merge { dirs, out } => merge(&dirs, &out),
        Command::Replay { key, mcap, run } => replay(&key, &mcap, run.as_deref()),
        Command::Check { reference, run } => check(&reference, &run),
        Command::Report {
            dir,
            out,
            demonstrator,
            fig5_tasks,
        } => report(&dir, out.as_deref(), &demonstrator, &fig5_tasks),
        Command::SelfCheck { json } => match crate::selfcheck::run() {
            Ok(report) => {
                if json {
                    match serde_json::to_string(&report) {
                        Ok(s) => println!("{s}"),
                        Err(e) => {
                            eprintln!("objr: cannot encode the report: {e}");
                            return ExitCode::from(1);
                        }
                    }
                } else {
                    println!("{}", report.robot);
                    for c in &report.checks {
                        println!(
                            "[{}] {}: {} (required: {})",
                            if c.passed { "PASS" } else { "FAIL" },
                            c.name,
                            c.measured,
                            c.requirement
                        );
                    }
                    println!(
                        "self-check {} in {:.1} s",
                        if report.passed() { "passed" } else { "FAILED" },
                        report.wall_s
                    );
                }
                if report.passed() {
                    ExitCode::SUCCESS
                } else {
                    ExitCode::from(1)
                }
            }
            Err(e) => {
                eprintln!("objr: self-check could not run: {e}");
                ExitCode::from(1)
            }
        },
    }
}
