//! The paper's published values (Tables I–III), copied into the repository as CSV, for the
//! tables to show beside each simulated cell.

use std::collections::BTreeMap;

/// The paper's data (copied into the repository from the paper's tables).
pub(super) struct PaperValues {
    /// (task, method) → successes out of 20.
    pub(super) table1: BTreeMap<(String, String), u64>,
    /// config → values.
    pub(super) table2: BTreeMap<String, Vec<f64>>,
    pub(super) table3: BTreeMap<String, Vec<f64>>,
}

/// The averages the paper prints in Table I [%] (ORION's 50.8 does not match its own per-task
/// counts, 62/120 = 51.7 %; both are shown).
pub(super) const PAPER_TABLE1_AVERAGE: [(&str, f64); 3] =
    [("okami", 61.6), ("orion", 50.8), ("objretarget", 75.8)];

pub(super) fn paper_values() -> PaperValues {
    let data = |text: &str| -> Vec<Vec<String>> {
        text.lines()
            .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
            .skip(1)
            .map(|l| l.split(',').map(|c| c.trim().to_string()).collect())
            .collect()
    };
    let mut table1 = BTreeMap::new();
    let t1 = include_str!("../../data/paper_table1_success.csv");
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
        table2: nums(include_str!("../../data/paper_table2_hand_ablation.csv")),
        table3: nums(include_str!("../../data/paper_table3_arm_ablation.csv")),
    }
}
