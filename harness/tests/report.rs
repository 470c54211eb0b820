//! `objr report` on a hand-made trials.csv with known counts: the tables hold the counts,
//! the Wilson intervals and the paper's values; the figure files are real SVG/PNG; bad cells
//! are refused naming the row and column.

use harness::report::{ReportOptions, report};
use harness::run::{TrialRow, columns, write_csv};
use std::path::PathBuf;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("objr-report-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn row(
    task: &str,
    method: &str,
    variant: &str,
    dem: &str,
    trial: u64,
    ok: bool,
    slip: &str,
) -> TrialRow {
    TrialRow {
        task: task.into(),
        method: method.into(),
        variant: variant.into(),
        demonstrator: dem.into(),
        trial,
        success: ok,
        failure: if ok { "" } else { "missed_grasp" }.into(),
        slip_m: slip.parse().ok(),
        ..TrialRow::example()
    }
}

/// okami succeeds on trials < 10 of every task, objretarget on trials < 15, both 20 trials
/// of fruit_place and pour_water; objretarget's `hand-init` variant on trials < 5 with a slip
/// of 0.03 m (0.01 m for the full method); demonstrator 2 on fruit_place: trials < 18.
fn rows() -> Vec<TrialRow> {
    let mut out = vec![];
    for task in ["fruit_place", "pour_water"] {
        for t in 0..20 {
            out.push(row(task, "okami", "full", "1", t, t < 10, ""));
            out.push(row(task, "objretarget", "full", "1", t, t < 15, "1e-2"));
            out.push(row(task, "objretarget", "hand-init", "1", t, t < 5, "3e-2"));
        }
    }
    for t in 0..20 {
        out.push(row(
            "fruit_place",
            "objretarget",
            "full",
            "2",
            t,
            t < 18,
            "1e-2",
        ));
    }
    out
}

#[test]
fn tables_hold_counts_intervals_and_paper_values() {
    let d = dir("tables");
    write_csv(&d.join("trials.csv"), &rows()).unwrap();
    let r = report(&d, &d, &ReportOptions::default()).unwrap();
    for f in [
        "table1.md",
        "table1.tex",
        "table1.csv",
        "table2.md",
        "table2.tex",
        "table2.csv",
        "table3.md",
        "table3.tex",
        "table3.csv",
        "fig5.svg",
        "fig5.png",
        "fig5.csv",
        "mcnemar.md",
        "mcnemar.csv",
        "metric_tests.csv",
        "report.md",
    ] {
        assert!(r.files.iter().any(|x| x == f), "{f} not written");
        assert!(d.join(f).metadata().unwrap().len() > 0, "{f} empty");
    }
    let t1 = std::fs::read_to_string(d.join("table1.md")).unwrap();
    // fruit_place: okami 10/20 (paper 14), objretarget 15/20 (paper 16); Wilson of 10/20 is
    // [29.9, 70.1] %, of 15/20 [53.1, 88.8] %.
    let fruit = t1.lines().find(|l| l.starts_with("| fruit_place")).unwrap();
    assert_eq!(
        fruit,
        "| fruit_place | 10/20 (50.0) [30–70] | 14/20 | 15/20 (75.0) [53–89] | 16/20 |"
    );
    let avg = t1.lines().find(|l| l.starts_with("| Average")).unwrap();
    assert!(
        avg.contains("20/40 (50.0)") && avg.contains("30/40 (75.0)"),
        "{avg}"
    );
    let csv = std::fs::read_to_string(d.join("table1.csv")).unwrap();
    assert!(
        csv.contains("fruit_place,okami,10,20,0.2993,0.7007,14"),
        "{csv}"
    );

    let t2 = std::fs::read_to_string(d.join("table2.md")).unwrap();
    let wo_init = t2.lines().find(|l| l.contains("(hand-init)")).unwrap();
    assert!(
        wo_init.contains("0.030 (n=40) | 0.025") && wo_init.contains("10/40 (25.0)"),
        "{wo_init}"
    );
    let full = t2.lines().find(|l| l.starts_with("| Ours")).unwrap();
    assert!(full.contains("0.010 (n=40) | 0.012"), "{full}");

    // Paired test objretarget vs okami: trials 10..15 of both tasks are objretarget-only
    // (10 discordant pairs, none the other way): p = 2 / 2^10.
    let mc = std::fs::read_to_string(d.join("mcnemar.csv")).unwrap();
    let line = mc
        .lines()
        .find(|l| l.starts_with("okami,objretarget"))
        .unwrap();
    assert!(
        line.starts_with("okami,objretarget,40,0,10,0.001953,"),
        "{line}"
    );
    assert!(line.contains("fruit_place/1/10"), "{line}");

    // Paired slip: hand-init 0.03 against full 0.01 on all 40 trials: +0.02, an interval of
    // one point, and 40 tied positive differences: W⁺ = 820 of mean 410 and tie-corrected
    // variance 40·41·81/24 − (40³ − 40)/48 = 4202.5, z = 6.32, p ≈ 2.5·10⁻¹⁰.
    let mt = std::fs::read_to_string(d.join("metric_tests.csv")).unwrap();
    assert!(
        mt.starts_with("a,b,metric,pairs,mean_a,mean_b,mean_diff,ci_lo,ci_hi,wilcoxon_n,p_value\n")
    );
    let line = mt
        .lines()
        .find(|l| l.starts_with("objretarget/full,objretarget/hand-init,slip_m,"))
        .unwrap();
    assert!(
        line.starts_with(
            "objretarget/full,objretarget/hand-init,slip_m,40,1.000000e-2,3.000000e-2,2.000000e-2,2.000000e-2,2.000000e-2,40,"
        ),
        "{line}"
    );
    let p: f64 = line.rsplit(',').next().unwrap().parse().unwrap();
    assert!((2.4e-10..2.6e-10).contains(&p), "{p}");
    let md = std::fs::read_to_string(d.join("report.md")).unwrap();
    assert!(md.contains("### Paired metric differences"), "{md}");
    assert!(
        md.contains(
            "| `slip_m` | 40 | 0.0100 | 0.0300 | +0.0200 [+0.0200, +0.0200] | 2.5e-10 | B higher |"
        ),
        "{md}"
    );

    let fig = std::fs::read_to_string(d.join("fig5.csv")).unwrap();
    assert!(fig.contains("fruit_place,2,18,20"), "{fig}");
    assert!(fig.contains("fruit_place,1,15,20"), "{fig}");
    let svg = std::fs::read_to_string(d.join("fig5.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("demonstrator 2"));
    let png = std::fs::read(d.join("fig5.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert!(!d.join("fig5.partial.png").exists());
    // Passed: remove the scratch output (a failing test leaves it to inspect).
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_bad_cell_is_refused_with_its_row_and_column() {
    let d = dir("bad");
    let r = rows();
    let slip = columns().iter().position(|c| c == "slip_m").unwrap();
    let mut text = columns().join(",") + "\n";
    for (i, row) in r.iter().enumerate() {
        let mut cells = row.cells();
        if i == 4 {
            cells[slip] = "lots".into();
        }
        text += &(cells.join(",") + "\n");
    }
    std::fs::write(d.join("trials.csv"), text).unwrap();
    let e = report(&d, &d, &ReportOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("row 5") && e.contains("slip_m") && e.contains("'lots'"),
        "{e}"
    );
    assert!(
        !d.join("table1.md").exists(),
        "nothing written on bad input"
    );
    // Passed: remove the scratch output (a failing test leaves it to inspect).
    let _ = std::fs::remove_dir_all(&d);
}

/// A `trials.csv` of the 25-column layout written before the human yardstick: the report still
/// reads it, shows its arm errors as the tracking columns they were, and says so.
#[test]
fn an_older_trials_csv_is_reported_with_its_tracking_errors() {
    let d = dir("v1");
    let v1 = harness::run::COLUMNS_V1;
    let mut text = v1.join(",") + "\n";
    for t in 0..8 {
        let mut cells = vec![String::new(); v1.len()];
        let mut set = |c: &str, x: String| {
            cells[v1.iter().position(|k| *k == c).unwrap()] = x;
        };
        set("task", "fruit_place".into());
        set("method", if t < 4 { "okami" } else { "orion" }.into());
        set("variant", "full".into());
        set("demonstrator", "1".into());
        set("trial", (t % 4).to_string());
        set("seed", "0x0000000000000000".into());
        set("success", "false".into());
        set("success_once", "false".into());
        set("stage_1", "false".into());
        set("failure", "missed_grasp".into());
        set("sim_s", "12.0000".into());
        set("stage_names", "mango in basket".into());
        set("health", "ok".into());
        for w in ["plan_wall_s", "sim_wall_s", "total_wall_s"] {
            set(w, "1.000".into());
        }
        set("mpjpe_m", format!("{}e-1", 1 + t));
        text += &(cells.join(",") + "\n");
    }
    std::fs::write(d.join("trials.csv"), text).unwrap();
    // A resume or merge refuses it, naming why.
    let e = harness::run::read_csv(&d.join("trials.csv"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("before the human-yardstick") && e.contains("trials.csv"),
        "{e}"
    );
    report(&d, &d, &ReportOptions::default()).unwrap();
    let md = std::fs::read_to_string(d.join("report.md")).unwrap();
    assert!(
        md.starts_with("> This `trials.csv` was written before"),
        "{md}"
    );
    // orion's old mpjpe is 0.4 above okami's on each of the 4 paired trials.
    let mt = std::fs::read_to_string(d.join("metric_tests.csv")).unwrap();
    assert!(
        mt.contains("okami,orion,track_mpjpe_m,4,2.500000e-1,6.500000e-1,4.000000e-1,"),
        "{mt}"
    );
    assert!(!mt.contains(",mpjpe_m,"), "{mt}");
    let _ = std::fs::remove_dir_all(&d);
}

/// `--fig5-tasks ''` (an ablation run has no Fig. 5 trials): no figure files, no Fig. 5
/// section, and the tables as usual.
#[test]
fn no_fig5_tasks_writes_no_figure() {
    let d = dir("nofig5");
    write_csv(&d.join("trials.csv"), &rows()).unwrap();
    let opts = ReportOptions {
        fig5_tasks: vec![],
        ..ReportOptions::default()
    };
    let r = report(&d, &d, &opts).unwrap();
    for f in ["fig5.svg", "fig5.png", "fig5.csv"] {
        assert!(!r.files.iter().any(|x| x == f), "{f} listed");
        assert!(!d.join(f).exists(), "{f} written");
    }
    assert!(!r.markdown.contains("Fig. 5"), "{}", r.markdown);
    assert!(r.markdown.contains("Table I"), "{}", r.markdown);
    assert!(d.join("table3.md").exists());
}
