//! `objr report DIR`: the paper's tables and figure from a run directory's `trials.csv`, each
//! cell beside the paper's value, with Wilson 95 % intervals on every success rate and paired
//! McNemar tests between methods (discordant trial keys listed).
//!
//! - Table I (`table1.*`): success per task × method (variant `full`, the table
//!   demonstrator), with the pooled average row. Methods in the paper's order (OKAMI, ORION,
//!   ObjRetarget), then any other method present (`direct`, user methods).
//! - Table II (`table2.*`): ObjRetarget's hand ablation, pooled over the tasks present: rows
//!   `hand-init` ("W/o Init Retarget"), `hand-geometry,hand-init` ("W/o Hand Geom.", the paper's
//!   cumulative "further removing"), `full`; slip, geometric consistency, success.
//! - Table III (`table3.*`): the arm ablation: `arm-init`, `arm-plane`, `full`; MPJPE,
//!   quaternion distance, Fréchet distance, success.
//! - Fig. 5 (`fig5.svg`, `fig5.png`, `fig5.csv`): ObjRetarget's success per demonstrator on
//!   three tasks (default fruit_place, pour_water, drawer_close; the paper does not name them),
//!   bars with Wilson whiskers. With no Fig. 5 tasks (`--fig5-tasks ''`, an ablation run) the
//!   figure and its section are left out.
//! - `mcnemar.md`/`.csv`: every pair of Table I methods, and each ablation against the full
//!   method, on the trials both ran (same task, demonstrator and trial index).
//! - `metric_tests.csv` (and its section of `report.md`): the same comparisons on every metric
//!   column, as mean paired differences with bootstrap intervals and Wilcoxon p-values
//!   ([`metric_tests`]).
//!
//! Metric means are over the trials that have a value (a trial with no grasp has no slip)
//! and exclude `physics_invalid` trials (their episode was cut short); each cell says how many
//! trials it averages. Every artifact is written atomically.

mod fig5;
pub(crate) mod fig6;
mod figure;
mod format;
pub mod metric_tests;
mod paired;
mod paper_values;
pub(crate) mod rows;
mod tables;

pub use crate::stats::{mcnemar_exact, wilson};
pub use paired::{Paired, paired};
pub use rows::{
    FIG5_TASKS, METRIC_COLUMNS, PAPER_METHODS, PAPER_TASKS, ReportOptions, ReportRow, load,
    load_any,
};

use crate::atomic::write_atomic;
use crate::error::HarnessError;
use fig5::{fig5_data, fig5_png, fig5_svg};
use format::{csv_text, interval, md_table, pct};
use paired::{mcnemar_report, metric_tests_report};
use paper_values::paper_values;
use std::path::Path;
pub use tables::ablation_variants;
use tables::{TABLE2_ROWS, TABLE3_ROWS, ablation_table, table1};

/// The files `report` wrote.
#[derive(Debug, Clone)]
pub struct ReportFiles {
    pub files: Vec<String>,
    /// All tables as one Markdown document (also `report.md`).
    pub markdown: String,
}

/// Builds every table and the figure from `DIR/trials.csv` and writes them into `out`.
pub fn report(dir: &Path, out: &Path, opts: &ReportOptions) -> Result<ReportFiles, HarnessError> {
    let (rows, older) = load_any(dir)?;
    let paper = paper_values();
    let (t1, methods) = table1(&rows, opts, &paper);
    let t2 = ablation_table(
        &rows,
        opts,
        &format!(
            "Table II: hand–object geometric consistency ablation (ObjRetarget, demonstrator {})",
            opts.demonstrator
        ),
        &TABLE2_ROWS,
        &[
            (0, "Slip (m)", "slip_m"),
            (1, "Geom. consistency", "geom_consistency"),
        ],
        &paper.table2,
    );
    let mut t3 = ablation_table(
        &rows,
        opts,
        &format!(
            "Table III: arm initialization and arm-plane ablation (ObjRetarget, demonstrator {})",
            opts.demonstrator
        ),
        &TABLE3_ROWS,
        &[
            (2, "MPJPE (m)", "mpjpe_m"),
            (3, "Quat (rad)", "quat_rad"),
            (4, "Fréchet (m)", "frechet_m"),
        ],
        &paper.table3,
    );
    t3.md += "MPJPE (shoulder, elbow, wrist, palm), Quat (hand base) and Fréchet (palm path): the \
              executed arm against the true human demonstration mapped onto the robot by one \
              fixed map, the same for every variant. The elbow-plane angle and the tracking \
              errors against each variant's own reference are in `metric_tests.csv`.\n";
    let (mc_md, mc_csv) = mcnemar_report(&rows, opts, &methods);
    let (mt_md, mt_csv) = metric_tests_report(&rows, opts, &methods);
    let f5 = fig5_data(&rows, opts);
    // No Fig. 5 tasks (`--fig5-tasks ''`): no figure, no section.
    let with_fig5 = !opts.fig5_tasks.is_empty();
    let svg = if with_fig5 {
        fig5_svg(&f5, &opts.fig5_tasks).map_err(|e| HarnessError::Io(format!("fig5: {e}")))?
    } else {
        String::new()
    };
    let f5_csv = csv_text(
        &[
            "task",
            "demonstrator",
            "successes",
            "trials",
            "wilson_lo",
            "wilson_hi",
        ],
        &f5.iter()
            .map(|(t, d, k, n)| {
                let (lo, hi) = wilson(*k, *n);
                vec![
                    t.clone(),
                    d.clone(),
                    k.to_string(),
                    n.to_string(),
                    format!("{lo:.4}"),
                    format!("{hi:.4}"),
                ]
            })
            .collect::<Vec<_>>(),
    );
    let mut f5_md = format!(
        "### Fig. 5: ObjRetarget success per demonstrator ({})\n\n![Fig. 5](fig5.svg)\n\n",
        opts.fig5_tasks.join(", ")
    );
    if !with_fig5 {
        f5_md.clear();
    } else if f5.is_empty() {
        f5_md += "No ObjRetarget full-variant trials on these tasks in this run.\n";
    } else {
        let header: Vec<String> = ["Task", "Demonstrator", "Success [Wilson 95 %]"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        let r: Vec<Vec<String>> = f5
            .iter()
            .map(|(t, d, k, n)| {
                vec![
                    t.clone(),
                    d.clone(),
                    format!("{k}/{n} ({}) {}", pct(*k, *n), interval(*k, *n)),
                ]
            })
            .collect();
        f5_md += &md_table(&header, &r);
    }
    let sections = [t1.md.as_str(), &t2.md, &t3.md, &f5_md, &mc_md, &mt_md];
    let mut markdown = sections
        .iter()
        .filter(|s| !s.is_empty())
        .copied()
        .collect::<Vec<_>>()
        .join("\n");
    if older {
        markdown = format!(
            "> This `trials.csv` was written before the arm metrics were measured against the \
             mapped true human (25 columns): its `mpjpe_m`, `quat_rad` and `frechet_m` were the \
             tracking errors, shown here as `track_*`, and Table III's arm columns are empty. \
             Run it again to fill them.\n\n{markdown}"
        );
    }
    std::fs::create_dir_all(out)
        .map_err(|e| HarnessError::Io(format!("{}: {e}", out.display())))?;
    let mut files = vec![];
    if with_fig5 {
        fig5_png(&f5, &opts.fig5_tasks, &out.join("fig5.png"))
            .map_err(|e| HarnessError::Io(format!("fig5.png: {e}")))?;
        files.push("fig5.png".into());
    }
    let mut put = |name: &str, bytes: &[u8]| -> Result<(), HarnessError> {
        write_atomic(&out.join(name), bytes)?;
        files.push(name.to_string());
        Ok(())
    };
    for (i, t) in [&t1, &t2, &t3].iter().enumerate() {
        put(&format!("table{}.md", i + 1), t.md.as_bytes())?;
        put(&format!("table{}.tex", i + 1), t.tex.as_bytes())?;
        put(&format!("table{}.csv", i + 1), t.csv.as_bytes())?;
    }
    if with_fig5 {
        put("fig5.svg", svg.as_bytes())?;
        put("fig5.csv", f5_csv.as_bytes())?;
    }
    put("mcnemar.md", mc_md.as_bytes())?;
    put("mcnemar.csv", mc_csv.as_bytes())?;
    put("metric_tests.csv", mt_csv.as_bytes())?;
    put("report.md", markdown.as_bytes())?;
    Ok(ReportFiles { files, markdown })
}

#[cfg(test)]
mod tests {
    use super::rows::metric_mean;
    use super::*;
    use crate::trial::TrialKey;

    fn row(task: &str, method: &str, variant: &str, trial: u64, success: bool) -> ReportRow {
        ReportRow {
            key: TrialKey {
                task: task.into(),
                method: method.into(),
                variant: variant.into(),
                demonstrator: "1".into(),
                trial,
            },
            success,
            failure: if success { "" } else { "missed_grasp" }.into(),
            metrics: {
                let mut m = [None; METRIC_COLUMNS.len()];
                m[0] = Some(0.01 * trial as f64);
                m
            },
        }
    }

    #[test]
    fn pairing_lists_the_discordant_trials() {
        let a = [
            row("fruit_place", "okami", "full", 0, true),
            row("fruit_place", "okami", "full", 1, true),
            row("fruit_place", "okami", "full", 2, false),
            row("fruit_place", "okami", "full", 3, true),
        ];
        let b = [
            row("fruit_place", "orion", "full", 0, true),
            row("fruit_place", "orion", "full", 1, false),
            row("fruit_place", "orion", "full", 2, true),
            // trial 3 missing: not paired
        ];
        let p = paired(
            "okami",
            &a.iter().collect::<Vec<_>>(),
            "orion",
            &b.iter().collect::<Vec<_>>(),
        );
        assert_eq!(p.pairs, 3);
        assert_eq!(p.only_a, ["fruit_place/1/1"]);
        assert_eq!(p.only_b, ["fruit_place/1/2"]);
        assert_eq!(p.p_value, 1.0);
    }

    #[test]
    fn metric_means_skip_empty_cells_and_physics_invalid_trials() {
        let mut rows = [
            row("fruit_place", "objretarget", "full", 1, true),
            row("fruit_place", "objretarget", "full", 3, false),
            row("fruit_place", "objretarget", "full", 9, false),
        ];
        rows[2].failure = "physics_invalid".into();
        rows[1].metrics[0] = None;
        let refs: Vec<&ReportRow> = rows.iter().collect();
        assert_eq!(metric_mean(&refs, 0), Some((0.01, 1)));
        assert_eq!(metric_mean(&refs, 1), None);
    }
}
