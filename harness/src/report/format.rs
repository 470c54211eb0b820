//! Text rendering shared by the tables: percentages, Wilson intervals, Markdown, LaTeX
//! (booktabs) and CSV.

use crate::stats::wilson;

pub(super) fn pct(k: u64, n: u64) -> String {
    if n == 0 {
        "–".into()
    } else {
        format!("{:.1}", 100.0 * k as f64 / n as f64)
    }
}

pub(super) fn interval(k: u64, n: u64) -> String {
    let (lo, hi) = wilson(k, n);
    format!("[{:.0}–{:.0}]", 100.0 * lo, 100.0 * hi)
}

/// A rendered table: Markdown, LaTeX (booktabs) and CSV.
pub(super) struct Table {
    pub(super) md: String,
    pub(super) tex: String,
    pub(super) csv: String,
}

pub(super) fn tex_escape(s: &str) -> String {
    s.replace('%', "\\%")
        .replace('_', "\\_")
        .replace('&', "\\&")
}

pub(super) fn md_table(header: &[String], rows: &[Vec<String>]) -> String {
    let mut s = format!("| {} |\n", header.join(" | "));
    s += &format!("|{}\n", "---|".repeat(header.len()));
    for r in rows {
        s += &format!("| {} |\n", r.join(" | "));
    }
    s
}

pub(super) fn tex_table(caption: &str, header: &[String], rows: &[Vec<String>]) -> String {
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

pub(super) fn csv_text(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut w = csv::Writer::from_writer(vec![]);
    w.write_record(header).expect("in-memory csv");
    for r in rows {
        w.write_record(r).expect("in-memory csv");
    }
    String::from_utf8(w.into_inner().expect("in-memory csv")).expect("utf-8")
}
