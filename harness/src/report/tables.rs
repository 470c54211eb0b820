//! Tables I–III: success per task and method, and the hand and arm ablations with their
//! metrics, each cell beside the paper's value.

use super::format::{Table, csv_text, interval, md_table, pct, tex_table};
use super::paper_values::{PAPER_TABLE1_AVERAGE, PaperValues};
use super::rows::{
    PAPER_METHODS, PAPER_TASKS, ReportOptions, ReportRow, method_label, metric_mean, successes,
    tasks_present,
};
use crate::stats::wilson;
use std::collections::{BTreeMap, BTreeSet};

pub(super) fn table1(
    rows: &[ReportRow],
    opts: &ReportOptions,
    paper: &PaperValues,
) -> (Table, Vec<String>) {
    let full: Vec<&ReportRow> = rows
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
            let cell: Vec<&ReportRow> = full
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
pub(super) type AblationRows = [(&'static str, &'static str, &'static str); 3];

pub(super) const TABLE2_ROWS: AblationRows = [
    ("wo_init_retarget", "W/o Init Retarget", "hand-init"),
    (
        "wo_hand_geometry",
        "W/o Hand Geom.",
        "hand-geometry,hand-init",
    ),
    ("full", "Ours", "full"),
];

pub(super) const TABLE3_ROWS: AblationRows = [
    ("wo_init_retarget", "W/o Init Retarget", "arm-init"),
    ("wo_arm_plane_opt", "W/o Arm-Plane Opt", "arm-plane"),
    ("full", "Ours", "full"),
];

/// ObjRetarget's ablated variants that Tables II and III show, in their order (what
/// `objr paper` runs besides the full method).
pub fn ablation_variants() -> Vec<&'static str> {
    TABLE2_ROWS
        .iter()
        .chain(&TABLE3_ROWS)
        .map(|r| r.2)
        .filter(|v| *v != "full")
        .collect()
}

pub(super) fn ablation_table(
    rows: &[ReportRow],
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
        let cell: Vec<&ReportRow> = rows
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
