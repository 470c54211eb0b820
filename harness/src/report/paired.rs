//! Paired comparisons: exact McNemar tests on success and paired metric differences
//! (bootstrap interval, Wilcoxon p) for every pair of methods and each ablation against the
//! full method, on the trials both ran.

use super::format::{csv_text, md_table};
use super::metric_tests::{
    CSV_COLUMNS as METRIC_TEST_COLUMNS, MetricTest, compare, csv_row, direction, format_p,
};
use super::rows::{ReportOptions, ReportRow};
use crate::stats::{BOOTSTRAP_RESAMPLES, mcnemar_exact};
use std::collections::{BTreeMap, BTreeSet};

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
pub fn paired(a_name: &str, a: &[&ReportRow], b_name: &str, b: &[&ReportRow]) -> Paired {
    let index: BTreeMap<(&str, &str, u64), &ReportRow> = b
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
pub(super) type Comparison<'a> = (String, Vec<&'a ReportRow>, String, Vec<&'a ReportRow>);

/// The comparisons the paired tests make: every pair of the given methods (variant full), then
/// ObjRetarget's full method against each of its variants present, at the table demonstrator.
pub(super) fn comparisons<'a>(
    rows: &'a [ReportRow],
    opts: &ReportOptions,
    methods: &[String],
) -> Vec<Comparison<'a>> {
    let select = |m: &str, v: &str| -> Vec<&ReportRow> {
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

pub(super) fn mcnemar_report(
    rows: &[ReportRow],
    opts: &ReportOptions,
    methods: &[String],
) -> (String, String) {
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

/// The paired metric differences (`metric_tests.{md,csv}`; see [`super::metric_tests`]).
pub(super) fn metric_tests_report(
    rows: &[ReportRow],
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
