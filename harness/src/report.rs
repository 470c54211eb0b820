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
//!   ([`crate::metric_tests`]).
//!
//! Metric means are over the trials that have a value (a trial with no grasp has no slip)
//! and exclude `physics_invalid` trials (their episode was cut short); each cell says how many
//! trials it averages. Every artifact is written atomically.

use crate::metric_tests::{
    CSV_COLUMNS as METRIC_TEST_COLUMNS, MetricTest, compare, csv_row, direction, format_p,
};
use crate::run::{COLUMNS, RunError, read_csv_any, write_atomic};
use crate::stats::BOOTSTRAP_RESAMPLES;
use crate::trial::TrialKey;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The paper's task order (Table I).
pub const PAPER_TASKS: [&str; 6] = [
    "soft_place",
    "pour_water",
    "fruit_place",
    "drawer_close",
    "sequential_place",
    "bimanual_place",
];

/// Fig. 5's default tasks (the paper shows three without naming them).
pub const FIG5_TASKS: [&str; 3] = ["fruit_place", "pour_water", "drawer_close"];

/// The paper's Table I methods, in its column order.
pub const PAPER_METHODS: [&str; 3] = ["okami", "orion", "objretarget"];

pub use crate::stats::{mcnemar_exact, wilson};

/// The `trials.csv` metric columns the report reads, in [`TrialRow::metrics`] order.
pub const METRIC_COLUMNS: [&str; 9] = [
    "slip_m",
    "geom_consistency",
    "mpjpe_m",
    "quat_rad",
    "frechet_m",
    "elbow_plane_rad",
    "track_mpjpe_m",
    "track_quat_rad",
    "track_frechet_m",
];

/// One trial as the report reads it.
#[derive(Debug, Clone, PartialEq)]
pub struct TrialRow {
    pub key: TrialKey,
    pub success: bool,
    pub failure: String,
    /// The metric columns, in [`METRIC_COLUMNS`] order.
    pub metrics: [Option<f64>; METRIC_COLUMNS.len()],
}

fn col(name: &str) -> usize {
    COLUMNS
        .iter()
        .position(|c| *c == name)
        .expect("a trials.csv column")
}

/// Reads `DIR/trials.csv` into report rows; bad cells are errors naming the row and column.
pub fn load(dir: &Path) -> Result<Vec<TrialRow>, RunError> {
    load_any(dir).map(|l| l.0)
}

/// [`load`], also accepting the older 25-column `trials.csv` ([`crate::run::COLUMNS_V1`]);
/// the second value says the file had that layout (its human-yardstick cells are empty).
pub fn load_any(dir: &Path) -> Result<(Vec<TrialRow>, bool), RunError> {
    let path = dir.join("trials.csv");
    let (rows, older) = read_csv_any(&path)?;
    let bad = |i: usize, c: &str, v: &str, want: &str| {
        RunError::BadInput(format!(
            "{}: row {}: column {c} = '{v}': expected {want}",
            path.display(),
            i + 1
        ))
    };
    rows.iter()
        .enumerate()
        .map(|(i, r)| {
            let s = &r.0[col("success")];
            let success = match s.as_str() {
                "true" => true,
                "false" => false,
                _ => return Err(bad(i, "success", s, "true or false")),
            };
            let mut metrics = [None; METRIC_COLUMNS.len()];
            for (m, c) in metrics.iter_mut().zip(METRIC_COLUMNS) {
                let v = &r.0[col(c)];
                if !v.is_empty() {
                    *m = Some(
                        v.parse::<f64>()
                            .ok()
                            .filter(|x| x.is_finite())
                            .ok_or_else(|| bad(i, c, v, "a finite number or empty"))?,
                    );
                }
            }
            Ok(TrialRow {
                key: r.key().expect("read_csv_any checked the key"),
                success,
                failure: r.0[col("failure")].clone(),
                metrics,
            })
        })
        .collect::<Result<Vec<_>, _>>()
        .map(|rows| (rows, older))
}

/// Success count of a set of rows.
fn successes(rows: &[&TrialRow]) -> (u64, u64) {
    (
        rows.iter().filter(|r| r.success).count() as u64,
        rows.len() as u64,
    )
}

/// Mean of metric `m` over rows with a value, physics-invalid trials excluded.
fn metric_mean(rows: &[&TrialRow], m: usize) -> Option<(f64, usize)> {
    let v: Vec<f64> = rows
        .iter()
        .filter(|r| r.failure != "physics_invalid")
        .filter_map(|r| r.metrics[m])
        .collect();
    (!v.is_empty()).then(|| (v.iter().sum::<f64>() / v.len() as f64, v.len()))
}

fn pct(k: u64, n: u64) -> String {
    if n == 0 {
        "–".into()
    } else {
        format!("{:.1}", 100.0 * k as f64 / n as f64)
    }
}

fn interval(k: u64, n: u64) -> String {
    let (lo, hi) = wilson(k, n);
    format!("[{:.0}–{:.0}]", 100.0 * lo, 100.0 * hi)
}

/// A rendered table: Markdown, LaTeX (booktabs) and CSV.
struct Table {
    md: String,
    tex: String,
    csv: String,
}

fn tex_escape(s: &str) -> String {
    s.replace('%', "\\%")
        .replace('_', "\\_")
        .replace('&', "\\&")
}

fn md_table(header: &[String], rows: &[Vec<String>]) -> String {
    let mut s = format!("| {} |\n", header.join(" | "));
    s += &format!("|{}\n", "---|".repeat(header.len()));
    for r in rows {
        s += &format!("| {} |\n", r.join(" | "));
    }
    s
}

fn tex_table(caption: &str, header: &[String], rows: &[Vec<String>]) -> String {
    let mut s = format!(
        "% {caption}\n\\begin{{tabular}}{{l{}}}\n\\toprule\n",
        "c".repeat(header.len().saturating_sub(1))
    );
    s += &format!(
        "{} \\\\\n\\midrule\n",
        header
            .iter()
            .map(|h| tex_escape(h))
            .collect::<Vec<_>>()
            .join(" & ")
    );
    for r in rows {
        s += &format!(
            "{} \\\\\n",
            r.iter()
                .map(|c| tex_escape(c))
                .collect::<Vec<_>>()
                .join(" & ")
        );
    }
    s + "\\bottomrule\n\\end{tabular}\n"
}

fn csv_text(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut w = csv::Writer::from_writer(vec![]);
    w.write_record(header).expect("in-memory csv");
    for r in rows {
        w.write_record(r).expect("in-memory csv");
    }
    String::from_utf8(w.into_inner().expect("in-memory csv")).expect("utf-8")
}

/// The paper's data (copied into the repository from the paper's tables).
struct PaperValues {
    /// (task, method) → successes out of 20.
    table1: BTreeMap<(String, String), u64>,
    /// config → values.
    table2: BTreeMap<String, Vec<f64>>,
    table3: BTreeMap<String, Vec<f64>>,
}

/// The averages the paper prints in Table I [%] (ORION's 50.8 does not match its own per-task
/// counts, 62/120 = 51.7 %; both are shown).
const PAPER_TABLE1_AVERAGE: [(&str, f64); 3] =
    [("okami", 61.6), ("orion", 50.8), ("objretarget", 75.8)];

fn paper_values() -> PaperValues {
    let data = |text: &str| -> Vec<Vec<String>> {
        text.lines()
            .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
            .skip(1)
            .map(|l| l.split(',').map(|c| c.trim().to_string()).collect())
            .collect()
    };
    let mut table1 = BTreeMap::new();
    let t1 = include_str!("../data/paper_table1_success.csv");
    for r in data(t1) {
        for (m, v) in ["okami", "orion", "objretarget"].iter().zip(&r[1..]) {
            table1.insert(
                (r[0].clone(), m.to_string()),
                v.parse().expect("paper data"),
            );
        }
    }
    let nums = |text: &str| -> BTreeMap<String, Vec<f64>> {
        data(text)
            .into_iter()
            .map(|r| {
                (
                    r[0].clone(),
                    r[1..]
                        .iter()
                        .map(|v| v.parse().expect("paper data"))
                        .collect(),
                )
            })
            .collect()
    };
    PaperValues {
        table1,
        table2: nums(include_str!("../data/paper_table2_hand_ablation.csv")),
        table3: nums(include_str!("../data/paper_table3_arm_ablation.csv")),
    }
}

/// What the report is built from.
#[derive(Debug, Clone)]
pub struct ReportOptions {
    /// The demonstrator of Tables I–III.
    pub demonstrator: String,
    /// Fig. 5's tasks.
    pub fig5_tasks: Vec<String>,
}

impl Default for ReportOptions {
    fn default() -> Self {
        Self {
            demonstrator: "1".into(),
            fig5_tasks: FIG5_TASKS.iter().map(|s| s.to_string()).collect(),
        }
    }
}

fn method_label(m: &str) -> String {
    match m {
        "okami" => "OKAMI".into(),
        "orion" => "ORION".into(),
        "objretarget" => "ObjRetarget".into(),
        other => other.into(),
    }
}

fn tasks_present(rows: &[TrialRow]) -> Vec<String> {
    let present: BTreeSet<&str> = rows.iter().map(|r| r.key.task.as_str()).collect();
    let mut out: Vec<String> = PAPER_TASKS
        .iter()
        .filter(|t| present.contains(*t))
        .map(|t| t.to_string())
        .collect();
    out.extend(
        present
            .iter()
            .filter(|t| !PAPER_TASKS.contains(t))
            .map(|t| t.to_string()),
    );
    out
}

fn table1(rows: &[TrialRow], opts: &ReportOptions, paper: &PaperValues) -> (Table, Vec<String>) {
    let full: Vec<&TrialRow> = rows
        .iter()
        .filter(|r| r.key.variant == "full" && r.key.demonstrator == opts.demonstrator)
        .collect();
    let present: BTreeSet<&str> = full.iter().map(|r| r.key.method.as_str()).collect();
    let mut methods: Vec<String> = PAPER_METHODS
        .iter()
        .filter(|m| present.contains(*m))
        .map(|m| m.to_string())
        .collect();
    methods.extend(
        present
            .iter()
            .filter(|m| !PAPER_METHODS.contains(m))
            .map(|m| m.to_string()),
    );
    let tasks = tasks_present(rows);
    let mut header = vec!["Task".to_string()];
    for m in &methods {
        header.push(format!("{} sim (%, Wilson 95 %)", method_label(m)));
        if PAPER_METHODS.contains(&m.as_str()) {
            header.push(format!("{} paper", method_label(m)));
        }
    }
    let mut md_rows = vec![];
    let mut csv_rows = vec![];
    let mut pooled: BTreeMap<&str, (u64, u64)> = BTreeMap::new();
    for t in &tasks {
        let mut r = vec![t.clone()];
        for m in &methods {
            let cell: Vec<&TrialRow> = full
                .iter()
                .filter(|x| &x.key.task == t && &x.key.method == m)
                .copied()
                .collect();
            let (k, n) = successes(&cell);
            let e = pooled.entry(m.as_str()).or_default();
            e.0 += k;
            e.1 += n;
            r.push(if n == 0 {
                "–".into()
            } else {
                format!("{k}/{n} ({}) {}", pct(k, n), interval(k, n))
            });
            let p = paper.table1.get(&(t.clone(), m.clone()));
            if PAPER_METHODS.contains(&m.as_str()) {
                r.push(p.map(|v| format!("{v}/20")).unwrap_or_else(|| "–".into()));
            }
            let (lo, hi) = wilson(k, n);
            csv_rows.push(vec![
                t.clone(),
                m.clone(),
                k.to_string(),
                n.to_string(),
                format!("{lo:.4}"),
                format!("{hi:.4}"),
                p.map(|v| v.to_string()).unwrap_or_default(),
            ]);
        }
        md_rows.push(r);
    }
    let mut avg = vec!["Average".to_string()];
    for m in &methods {
        let (k, n) = pooled.get(m.as_str()).copied().unwrap_or((0, 0));
        avg.push(format!("{k}/{n} ({}) {}", pct(k, n), interval(k, n)));
        if PAPER_METHODS.contains(&m.as_str()) {
            let printed = PAPER_TABLE1_AVERAGE
                .iter()
                .find(|(x, _)| x == m)
                .map(|(_, v)| *v);
            let counted: u64 = PAPER_TASKS
                .iter()
                .filter_map(|t| paper.table1.get(&(t.to_string(), m.clone())))
                .sum();
            avg.push(match printed {
                Some(p) if (p - 100.0 * counted as f64 / 120.0).abs() > 0.1 => {
                    format!("{p:.1} (counts: {:.1})", 100.0 * counted as f64 / 120.0)
                }
                Some(p) => format!("{p:.1}"),
                None => "–".into(),
            });
        }
        let (lo, hi) = wilson(k, n);
        csv_rows.push(vec![
            "average".into(),
            m.clone(),
            k.to_string(),
            n.to_string(),
            format!("{lo:.4}"),
            format!("{hi:.4}"),
            String::new(),
        ]);
    }
    md_rows.push(avg);
    let caption = format!(
        "Table I: task success (variant full, demonstrator {}), simulated vs the paper's 20 real trials",
        opts.demonstrator
    );
    let mut md = format!("### {caption}\n\n");
    if methods.is_empty() {
        md += "No full-variant trials of this demonstrator in this run.\n";
    } else {
        md += &md_table(&header, &md_rows);
    }
    md += "\nCells: successes/trials (rate %) [Wilson 95 % interval, %]. With 20 trials a cell's \
           interval is about ±20 points: only gaps of 30–40 points separate methods.\n";
    (
        Table {
            tex: tex_table(&caption, &header, &md_rows),
            csv: csv_text(
                &[
                    "task",
                    "method",
                    "successes",
                    "trials",
                    "wilson_lo",
                    "wilson_hi",
                    "paper_successes_of_20",
                ],
                &csv_rows,
            ),
            md,
        },
        methods,
    )
}

/// An ablation table's rows: (paper config id, label, variant).
type AblationRows = [(&'static str, &'static str, &'static str); 3];

const TABLE2_ROWS: AblationRows = [
    ("wo_init_retarget", "W/o Init Retarget", "hand-init"),
    (
        "wo_hand_geometry",
        "W/o Hand Geom.",
        "hand-geometry,hand-init",
    ),
    ("full", "Ours", "full"),
];

const TABLE3_ROWS: AblationRows = [
    ("wo_init_retarget", "W/o Init Retarget", "arm-init"),
    ("wo_arm_plane_opt", "W/o Arm-Plane Opt", "arm-plane"),
    ("full", "Ours", "full"),
];

fn ablation_table(
    rows: &[TrialRow],
    opts: &ReportOptions,
    title: &str,
    spec: &AblationRows,
    metrics: &[(usize, &str, &str)],
    paper: &BTreeMap<String, Vec<f64>>,
) -> Table {
    let mut header = vec!["Configuration (variant)".to_string()];
    for (_, label, _) in metrics {
        header.push(format!("{label} sim"));
        header.push(format!("{label} paper"));
    }
    header.push("Success % sim [Wilson]".into());
    header.push("Success % paper".into());
    let mut md_rows = vec![];
    let mut csv_rows = vec![];
    let mut any = false;
    for (id, label, variant) in spec {
        let cell: Vec<&TrialRow> = rows
            .iter()
            .filter(|r| {
                r.key.method == "objretarget"
                    && r.key.variant == *variant
                    && r.key.demonstrator == opts.demonstrator
            })
            .collect();
        any |= !cell.is_empty();
        let p = paper.get(*id);
        let mut r = vec![format!("{label} ({variant})")];
        let mut c = vec![id.to_string(), variant.to_string()];
        for (i, (m, _, _)) in metrics.iter().enumerate() {
            match metric_mean(&cell, *m) {
                Some((v, n)) => {
                    r.push(format!("{v:.3} (n={n})"));
                    c.push(format!("{v:.6}"));
                    c.push(n.to_string());
                }
                None => {
                    r.push("–".into());
                    c.push(String::new());
                    c.push("0".into());
                }
            }
            let pv = p.and_then(|v| v.get(i)).copied();
            r.push(pv.map(|v| format!("{v:.3}")).unwrap_or_else(|| "–".into()));
            c.push(pv.map(|v| v.to_string()).unwrap_or_default());
        }
        let (k, n) = successes(&cell);
        r.push(if n == 0 {
            "–".into()
        } else {
            format!("{k}/{n} ({}) {}", pct(k, n), interval(k, n))
        });
        let ps = p.and_then(|v| v.get(metrics.len())).copied();
        r.push(ps.map(|v| format!("{v:.1}")).unwrap_or_else(|| "–".into()));
        c.extend([
            k.to_string(),
            n.to_string(),
            ps.map(|v| v.to_string()).unwrap_or_default(),
        ]);
        md_rows.push(r);
        csv_rows.push(c);
    }
    let mut md = format!("### {title}\n\n");
    if any {
        md += &md_table(&header, &md_rows);
        md += "\nMetric cells: mean over the trials with a value, physics-invalid trials \
               excluded (n = trials averaged); success pooled over the tasks run.\n";
    } else {
        md += "No ObjRetarget trials of these variants in this run.\n";
    }
    let mut csv_header: Vec<String> = vec!["config".into(), "variant".into()];
    for (_, _, key) in metrics {
        csv_header.push(format!("{key}_sim"));
        csv_header.push(format!("{key}_n"));
        csv_header.push(format!("{key}_paper"));
    }
    csv_header.extend([
        "successes".into(),
        "trials".into(),
        "success_pct_paper".into(),
    ]);
    let h: Vec<&str> = csv_header.iter().map(String::as_str).collect();
    Table {
        tex: tex_table(title, &header, &md_rows),
        csv: csv_text(&h, &csv_rows),
        md,
    }
}

/// One McNemar comparison: A vs B on their paired trials.
#[derive(Debug, Clone, PartialEq)]
pub struct Paired {
    pub a: String,
    pub b: String,
    pub pairs: usize,
    /// Trials A succeeded and B failed, and the reverse (trial keys of A's side).
    pub only_a: Vec<String>,
    pub only_b: Vec<String>,
    pub p_value: f64,
}

/// Pairs rows of `a` and `b` on (task, demonstrator, trial).
pub fn paired(a_name: &str, a: &[&TrialRow], b_name: &str, b: &[&TrialRow]) -> Paired {
    let index: BTreeMap<(&str, &str, u64), &TrialRow> = b
        .iter()
        .map(|r| {
            (
                (
                    r.key.task.as_str(),
                    r.key.demonstrator.as_str(),
                    r.key.trial,
                ),
                *r,
            )
        })
        .collect();
    let (mut only_a, mut only_b, mut pairs) = (vec![], vec![], 0);
    for r in a {
        let Some(o) = index.get(&(
            r.key.task.as_str(),
            r.key.demonstrator.as_str(),
            r.key.trial,
        )) else {
            continue;
        };
        pairs += 1;
        let id = format!("{}/{}/{}", r.key.task, r.key.demonstrator, r.key.trial);
        match (r.success, o.success) {
            (true, false) => only_a.push(id),
            (false, true) => only_b.push(id),
            _ => {}
        }
    }
    Paired {
        p_value: mcnemar_exact(only_a.len() as u64, only_b.len() as u64),
        a: a_name.into(),
        b: b_name.into(),
        pairs,
        only_a,
        only_b,
    }
}

/// One paired comparison: (A's name, A's rows, B's name, B's rows).
type Comparison<'a> = (String, Vec<&'a TrialRow>, String, Vec<&'a TrialRow>);

/// The comparisons the paired tests make: every pair of the given methods (variant full), then
/// ObjRetarget's full method against each of its variants present, at the table demonstrator.
fn comparisons<'a>(
    rows: &'a [TrialRow],
    opts: &ReportOptions,
    methods: &[String],
) -> Vec<Comparison<'a>> {
    let select = |m: &str, v: &str| -> Vec<&TrialRow> {
        rows.iter()
            .filter(|r| {
                r.key.method == m && r.key.variant == v && r.key.demonstrator == opts.demonstrator
            })
            .collect()
    };
    let mut out = vec![];
    for (i, a) in methods.iter().enumerate() {
        for b in &methods[i + 1..] {
            out.push((a.clone(), select(a, "full"), b.clone(), select(b, "full")));
        }
    }
    let variants: BTreeSet<&str> = rows
        .iter()
        .filter(|r| r.key.method == "objretarget" && r.key.variant != "full")
        .map(|r| r.key.variant.as_str())
        .collect();
    for v in variants {
        out.push((
            "objretarget/full".into(),
            select("objretarget", "full"),
            format!("objretarget/{v}"),
            select("objretarget", v),
        ));
    }
    out
}

fn mcnemar_report(rows: &[TrialRow], opts: &ReportOptions, methods: &[String]) -> (String, String) {
    let tests: Vec<Paired> = comparisons(rows, opts, methods)
        .iter()
        .map(|(a, ar, b, br)| paired(a, ar, b, br))
        .collect();
    let mut md = format!(
        "### Paired comparisons (exact McNemar, demonstrator {})\n\n",
        opts.demonstrator
    );
    let mut csv_rows = vec![];
    if tests.is_empty() {
        md += "Fewer than two methods or variants in this run.\n";
    } else {
        let header: Vec<String> = [
            "A",
            "B",
            "paired trials",
            "A only",
            "B only",
            "p (two-sided)",
            "discordant trials (task/demonstrator/trial)",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        let md_rows: Vec<Vec<String>> = tests
            .iter()
            .map(|t| {
                let list = |v: &[String]| {
                    if v.is_empty() {
                        "–".into()
                    } else {
                        v.join(" ")
                    }
                };
                vec![
                    t.a.clone(),
                    t.b.clone(),
                    t.pairs.to_string(),
                    t.only_a.len().to_string(),
                    t.only_b.len().to_string(),
                    format!("{:.3}", t.p_value),
                    format!("A: {}; B: {}", list(&t.only_a), list(&t.only_b)),
                ]
            })
            .collect();
        md += &md_table(&header, &md_rows);
        for t in &tests {
            csv_rows.push(vec![
                t.a.clone(),
                t.b.clone(),
                t.pairs.to_string(),
                t.only_a.len().to_string(),
                t.only_b.len().to_string(),
                format!("{:.6}", t.p_value),
                t.only_a.join(" "),
                t.only_b.join(" "),
            ]);
        }
    }
    let csv = csv_text(
        &[
            "a",
            "b",
            "pairs",
            "a_only",
            "b_only",
            "p_value",
            "a_only_trials",
            "b_only_trials",
        ],
        &csv_rows,
    );
    (md, csv)
}

/// The paired metric differences (`metric_tests.{md,csv}`; see [`crate::metric_tests`]).
fn metric_tests_report(
    rows: &[TrialRow],
    opts: &ReportOptions,
    methods: &[String],
) -> (String, String) {
    let tests: Vec<Vec<MetricTest>> = comparisons(rows, opts, methods)
        .iter()
        .map(|(a, ar, b, br)| compare(a, ar, b, br))
        .filter(|t| !t.is_empty())
        .collect();
    let mut md = format!(
        "### Paired metric differences (B − A, demonstrator {})\n\n\
         Per comparison and metric: the trials both ran with a value (same task, demonstrator \
         and trial index: the same layout and observations), the means, the mean paired \
         difference B − A with its percentile bootstrap 95 % interval ({} resamples, fixed \
         seed), and the two-sided Wilcoxon signed-rank p. The verdict follows the interval; \
         below 6 pairs there is none. `mpjpe_m`, `quat_rad`, `frechet_m` \
         and `elbow_plane_rad` measure the executed arm against the true human demonstration \
         mapped onto the robot by one fixed map; the `track_*` columns against the method's own \
         reference. An interval that contains 0 is reported as no measurable difference.\n\n",
        opts.demonstrator, BOOTSTRAP_RESAMPLES
    );
    if tests.is_empty() {
        md += "No paired metric values in this run.\n";
    }
    let header: Vec<String> = [
        "Metric",
        "Pairs",
        "A",
        "B",
        "B − A [95 % bootstrap]",
        "Wilcoxon p",
        "Verdict",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let mut csv_rows = vec![];
    for group in &tests {
        md += &format!("**{}** (A) vs **{}** (B)\n\n", group[0].a, group[0].b);
        let md_rows: Vec<Vec<String>> = group
            .iter()
            .map(|t| {
                vec![
                    format!("`{}`", t.metric),
                    t.pairs.to_string(),
                    format!("{:.4}", t.mean_a),
                    format!("{:.4}", t.mean_b),
                    format!(
                        "{:+.4} [{:+.4}, {:+.4}]",
                        t.mean_diff, t.interval.0, t.interval.1
                    ),
                    format_p(t.p_value),
                    direction(t).into(),
                ]
            })
            .collect();
        md += &md_table(&header, &md_rows);
        md += "\n";
        csv_rows.extend(group.iter().map(csv_row));
    }
    (md, csv_text(&METRIC_TEST_COLUMNS, &csv_rows))
}

/// Fig. 5's data: (task, demonstrator, successes, trials).
fn fig5_data(rows: &[TrialRow], opts: &ReportOptions) -> Vec<(String, String, u64, u64)> {
    let demonstrators: BTreeSet<&str> = rows
        .iter()
        .filter(|r| r.key.method == "objretarget" && r.key.variant == "full")
        .map(|r| r.key.demonstrator.as_str())
        .collect();
    let mut out = vec![];
    for t in &opts.fig5_tasks {
        for d in &demonstrators {
            let cell: Vec<&TrialRow> = rows
                .iter()
                .filter(|r| {
                    r.key.method == "objretarget"
                        && r.key.variant == "full"
                        && &r.key.task == t
                        && r.key.demonstrator == *d
                })
                .collect();
            let (k, n) = successes(&cell);
            if n > 0 {
                out.push((t.clone(), d.to_string(), k, n));
            }
        }
    }
    out
}

/// Draws Fig. 5 on any plotters backend.
fn draw_fig5<DB: plotters::prelude::DrawingBackend>(
    root: plotters::prelude::DrawingArea<DB, plotters::coord::Shift>,
    data: &[(String, String, u64, u64)],
    tasks: &[String],
) -> Result<(), String> {
    use plotters::prelude::*;
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    root.fill(&WHITE).map_err(e)?;
    let demonstrators: Vec<String> = data
        .iter()
        .map(|d| d.1.clone())
        .collect::<BTreeSet<_>>()
        .into_iter()
        .collect();
    let nd = demonstrators.len().max(1) as f64;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "ObjRetarget success per demonstrator (Wilson 95 %)",
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(48)
        .build_cartesian_2d(0.0..tasks.len().max(1) as f64, 0.0..125.0)
        .map_err(e)?;
    let labels = tasks.to_vec();
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(tasks.len().max(1) * 2 + 1)
        .x_label_formatter(&|x| {
            let i = (*x - 0.5).round();
            if (x - 0.5 - i).abs() < 1e-6 && i >= 0.0 {
                labels.get(i as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        })
        .y_labels(6)
        .y_label_formatter(&|y| {
            if *y <= 100.0 {
                format!("{y:.0}")
            } else {
                String::new()
            }
        })
        .y_desc("success (%)")
        .draw()
        .map_err(e)?;
    let palette = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
    ];
    for (di, d) in demonstrators.iter().enumerate() {
        let color = palette[di % palette.len()];
        let w = 0.8 / nd;
        let bars: Vec<(f64, f64, f64, f64)> = data
            .iter()
            .filter(|x| &x.1 == d)
            .filter_map(|(t, _, k, n)| {
                let ti = tasks.iter().position(|x| x == t)? as f64;
                let x0 = ti + 0.1 + di as f64 * w;
                let (lo, hi) = wilson(*k, *n);
                Some((x0, 100.0 * *k as f64 / *n as f64, 100.0 * lo, 100.0 * hi))
            })
            .collect();
        chart
            .draw_series(bars.iter().map(|&(x0, v, _, _)| {
                Rectangle::new([(x0, 0.0), (x0 + w * 0.9, v)], color.filled())
            }))
            .map_err(e)?
            .label(format!("demonstrator {d}"))
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 10, y + 5)], color.filled()));
        chart
            .draw_series(bars.iter().map(|&(x0, _, lo, hi)| {
                let xc = x0 + w * 0.45;
                PathElement::new(vec![(xc, lo), (xc, hi)], BLACK.stroke_width(2))
            }))
            .map_err(e)?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}

static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The font is compiled in; a failure here is a build defect.
        let _ =
            plotters::style::register_font("sans-serif", plotters::style::FontStyle::Normal, FONT);
    });
}

/// Fig. 5's size [px].
const FIG5_SIZE: (u32, u32) = (720, 420);

/// Fig. 5 as SVG text.
fn fig5_svg(data: &[(String, String, u64, u64)], tasks: &[String]) -> Result<String, String> {
    use plotters::prelude::*;
    register_font();
    let mut svg = String::new();
    draw_fig5(
        SVGBackend::with_string(&mut svg, FIG5_SIZE).into_drawing_area(),
        data,
        tasks,
    )?;
    Ok(svg)
}

/// Fig. 5 as a PNG file, drawn to `path.partial` and renamed into place.
fn fig5_png(
    data: &[(String, String, u64, u64)],
    tasks: &[String],
    path: &Path,
) -> Result<(), String> {
    use plotters::prelude::*;
    register_font();
    let tmp = path.with_extension("partial.png");
    draw_fig5(
        BitMapBackend::new(&tmp, FIG5_SIZE).into_drawing_area(),
        data,
        tasks,
    )?;
    std::fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))
}

/// The files `report` wrote.
#[derive(Debug, Clone)]
pub struct ReportFiles {
    pub files: Vec<String>,
    /// All tables as one Markdown document (also `report.md`).
    pub markdown: String,
}

/// Builds every table and the figure from `DIR/trials.csv` and writes them into `out`.
pub fn report(dir: &Path, out: &Path, opts: &ReportOptions) -> Result<ReportFiles, RunError> {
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
        fig5_svg(&f5, &opts.fig5_tasks).map_err(|e| RunError::Io(format!("fig5: {e}")))?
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
    std::fs::create_dir_all(out).map_err(|e| RunError::Io(format!("{}: {e}", out.display())))?;
    let mut files = vec![];
    if with_fig5 {
        fig5_png(&f5, &opts.fig5_tasks, &out.join("fig5.png"))
            .map_err(|e| RunError::Io(format!("fig5.png: {e}")))?;
        files.push("fig5.png".into());
    }
    let mut put = |name: &str, bytes: &[u8]| -> Result<(), RunError> {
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
    use super::*;

    fn row(task: &str, method: &str, variant: &str, trial: u64, success: bool) -> TrialRow {
        TrialRow {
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
        let refs: Vec<&TrialRow> = rows.iter().collect();
        assert_eq!(metric_mean(&refs, 0), Some((0.01, 1)));
        assert_eq!(metric_mean(&refs, 1), None);
    }
}
