//! Paired tests on metric differences (`metric_tests.csv`, and a section of `report.md`): for
//! every comparison the McNemar tests make (each pair of Table I methods, and ObjRetarget's
//! full method against each ablated variant) and every metric column, the mean paired
//! difference B − A over the trials both ran with a value (same task, demonstrator and trial
//! index, so the same layout and the same observations), its percentile bootstrap 95 %
//! interval ([`crate::stats::bootstrap_mean_interval`], seeded) and the Wilcoxon signed-rank
//! p-value ([`crate::stats::wilcoxon_signed_rank`]). `physics_invalid` trials are left out, as
//! in the tables.

use super::rows::{METRIC_COLUMNS, ReportRow};
use crate::stats::{
    BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED, bootstrap_mean_interval, wilcoxon_signed_rank,
};
use std::collections::BTreeMap;

/// One metric compared on paired trials.
#[derive(Debug, Clone, PartialEq)]
pub struct MetricTest {
    pub a: String,
    pub b: String,
    pub metric: &'static str,
    /// Pairs where both trials have a value.
    pub pairs: usize,
    pub mean_a: f64,
    pub mean_b: f64,
    /// Mean of B − A over the pairs.
    pub mean_diff: f64,
    /// Bootstrap 95 % interval of the mean difference.
    pub interval: (f64, f64),
    /// Non-zero differences the signed-rank test used, and its two-sided p.
    pub wilcoxon_n: usize,
    pub p_value: f64,
}

/// The paired values of metric `m` (index into [`METRIC_COLUMNS`]) of rows `a` and `b`,
/// matched on (task, demonstrator, trial), in `a`'s order.
pub fn paired_values(a: &[&ReportRow], b: &[&ReportRow], m: usize) -> Vec<(f64, f64)> {
    let valid = |r: &&&ReportRow| r.failure != "physics_invalid";
    let index: BTreeMap<(&str, &str, u64), &ReportRow> = b
        .iter()
        .filter(valid)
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
    a.iter()
        .filter(valid)
        .filter_map(|r| {
            let o = index.get(&(
                r.key.task.as_str(),
                r.key.demonstrator.as_str(),
                r.key.trial,
            ))?;
            Some((r.metrics[m]?, o.metrics[m]?))
        })
        .collect()
}

/// The test of metric `m` between `a` and `b`; `None` without a pair.
pub fn metric_test(
    a_name: &str,
    a: &[&ReportRow],
    b_name: &str,
    b: &[&ReportRow],
    m: usize,
) -> Option<MetricTest> {
    let pairs = paired_values(a, b, m);
    if pairs.is_empty() {
        return None;
    }
    let n = pairs.len() as f64;
    let diffs: Vec<f64> = pairs.iter().map(|(x, y)| y - x).collect();
    let interval = bootstrap_mean_interval(&diffs, BOOTSTRAP_SEED, BOOTSTRAP_RESAMPLES)?;
    let (wilcoxon_n, _, p_value) = wilcoxon_signed_rank(&diffs);
    Some(MetricTest {
        a: a_name.into(),
        b: b_name.into(),
        metric: METRIC_COLUMNS[m],
        pairs: pairs.len(),
        mean_a: pairs.iter().map(|p| p.0).sum::<f64>() / n,
        mean_b: pairs.iter().map(|p| p.1).sum::<f64>() / n,
        mean_diff: diffs.iter().sum::<f64>() / n,
        interval,
        wilcoxon_n,
        p_value,
    })
}

/// Every metric of one comparison (the metrics without a pair left out).
pub fn compare(a_name: &str, a: &[&ReportRow], b_name: &str, b: &[&ReportRow]) -> Vec<MetricTest> {
    (0..METRIC_COLUMNS.len())
        .filter_map(|m| metric_test(a_name, a, b_name, b, m))
        .collect()
}

/// The columns of `metric_tests.csv`.
pub const CSV_COLUMNS: [&str; 11] = [
    "a",
    "b",
    "metric",
    "pairs",
    "mean_a",
    "mean_b",
    "mean_diff",
    "ci_lo",
    "ci_hi",
    "wilcoxon_n",
    "p_value",
];

/// A p-value for reading: three decimals, or two significant digits below 0.001.
pub fn format_p(p: f64) -> String {
    if p < 0.001 {
        format!("{p:.1e}")
    } else {
        format!("{p:.3}")
    }
}

/// One `metric_tests.csv` row.
pub fn csv_row(t: &MetricTest) -> Vec<String> {
    vec![
        t.a.clone(),
        t.b.clone(),
        t.metric.into(),
        t.pairs.to_string(),
        format!("{:.6e}", t.mean_a),
        format!("{:.6e}", t.mean_b),
        format!("{:.6e}", t.mean_diff),
        format!("{:.6e}", t.interval.0),
        format!("{:.6e}", t.interval.1),
        t.wilcoxon_n.to_string(),
        format!("{:.6e}", t.p_value),
    ]
}

/// The fewest pairs for which [`direction`] gives a verdict: the smallest n at which the
/// two-sided signed-rank test can reach p < 0.05 at all (all signs alike: p = 2/2⁶ = 0.031;
/// with 5 pairs it is 0.0625), and below which a percentile bootstrap has too few distinct
/// resamples to mean much.
pub const MIN_PAIRS_FOR_VERDICT: usize = 6;

/// The verdict of one test: which way B moves the metric (the bootstrap interval of the mean
/// difference excludes 0), that the interval contains 0, or too few pairs to say. The
/// Wilcoxon p beside it tests the signs and ranks of the differences, not their mean, so with
/// skewed differences the two can disagree; both are reported.
pub fn direction(t: &MetricTest) -> &'static str {
    if t.pairs < MIN_PAIRS_FOR_VERDICT {
        "too few pairs"
    } else if t.interval.0 > 0.0 {
        "B higher"
    } else if t.interval.1 < 0.0 {
        "B lower"
    } else {
        "no measurable difference"
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trial::TrialKey;

    fn row(method: &str, trial: u64, mpjpe: Option<f64>, failure: &str) -> ReportRow {
        let mut metrics = [None; METRIC_COLUMNS.len()];
        metrics[2] = mpjpe;
        ReportRow {
            key: TrialKey {
                task: "fruit_place".into(),
                method: method.into(),
                variant: "full".into(),
                demonstrator: "1".into(),
                trial,
            },
            success: false,
            failure: failure.into(),
            metrics,
        }
    }

    #[test]
    fn pairs_on_trials_both_ran_with_a_value() {
        let a = [
            row("a", 0, Some(0.10), ""),
            row("a", 1, Some(0.20), ""),
            row("a", 2, Some(0.30), ""),
            row("a", 3, None, ""),
            row("a", 4, Some(0.50), "physics_invalid"),
            row("a", 5, Some(0.60), ""),
        ];
        let b = [
            row("b", 0, Some(0.12), ""),
            row("b", 2, Some(0.33), ""),
            row("b", 1, Some(0.25), ""),
            row("b", 3, Some(0.40), ""),
            row("b", 4, Some(0.50), ""),
            // trial 5 missing
        ];
        let ar: Vec<_> = a.iter().collect();
        let br: Vec<_> = b.iter().collect();
        assert_eq!(
            paired_values(&ar, &br, 2),
            [(0.10, 0.12), (0.20, 0.25), (0.30, 0.33)]
        );
        let t = metric_test("a", &ar, "b", &br, 2).unwrap();
        assert_eq!((t.metric, t.pairs, t.wilcoxon_n), ("mpjpe_m", 3, 3));
        assert!((t.mean_diff - 0.10 / 3.0).abs() < 1e-12, "{}", t.mean_diff);
        assert!(
            t.interval.0 >= 0.02 - 1e-12 && t.interval.1 <= 0.05 + 1e-12,
            "{:?}",
            t.interval
        );
        // Three positive differences: exact p = 2/8.
        assert!((t.p_value - 0.25).abs() < 1e-12);
        // Three pairs are too few for a verdict.
        assert_eq!(direction(&t), "too few pairs");
        // Metrics without any pair are left out of the comparison.
        assert_eq!(compare("a", &ar, "b", &br).len(), 1);
        assert_eq!(csv_row(&t).len(), CSV_COLUMNS.len());
    }

    #[test]
    fn a_consistent_shift_is_a_verdict() {
        let a: Vec<ReportRow> = (0..8)
            .map(|i| row("a", i, Some(0.1 + 0.01 * i as f64), ""))
            .collect();
        let b: Vec<ReportRow> = (0..8)
            .map(|i| {
                row(
                    "b",
                    i,
                    Some(0.12 + 0.01 * i as f64 + 0.001 * (i % 3) as f64),
                    "",
                )
            })
            .collect();
        let (ar, br): (Vec<_>, Vec<_>) = (a.iter().collect(), b.iter().collect());
        let t = metric_test("a", &ar, "b", &br, 2).unwrap();
        assert_eq!(direction(&t), "B higher");
        // All eight differences positive: p = 2/2⁸ = 0.0078 exactly, about 0.011 by the normal
        // approximation that tied differences call for.
        assert!(t.p_value < 0.02, "{}", t.p_value);
        let t = metric_test("b", &br, "a", &ar, 2).unwrap();
        assert_eq!(direction(&t), "B lower");
    }

    #[test]
    fn identical_metrics_show_no_difference() {
        let a: Vec<ReportRow> = (0..8)
            .map(|i| row("a", i, Some(0.1 + 0.01 * i as f64), ""))
            .collect();
        let b: Vec<ReportRow> = (0..8)
            .map(|i| row("b", i, Some(0.1 + 0.01 * i as f64), ""))
            .collect();
        let t = metric_test(
            "a",
            &a.iter().collect::<Vec<_>>(),
            "b",
            &b.iter().collect::<Vec<_>>(),
            2,
        )
        .unwrap();
        assert_eq!(
            (t.mean_diff, t.interval, t.wilcoxon_n, t.p_value),
            (0.0, (0.0, 0.0), 0, 1.0)
        );
        assert_eq!(direction(&t), "no measurable difference");
    }
}
