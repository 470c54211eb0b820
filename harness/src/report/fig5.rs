//! Fig. 5: ObjRetarget's success per demonstrator with Wilson whiskers, drawn as SVG and
//! PNG (plotters, with the font the repository ships).

use super::rows::{ReportOptions, ReportRow, successes};
use crate::stats::wilson;
use std::collections::BTreeSet;
use std::path::Path;

/// Fig. 5's data: (task, demonstrator, successes, trials).
pub(super) fn fig5_data(
    rows: &[ReportRow],
    opts: &ReportOptions,
) -> Vec<(String, String, u64, u64)> {
    let demonstrators: BTreeSet<&str> = rows
        .iter()
        .filter(|r| r.key.method == "objretarget" && r.key.variant == "full")
        .map(|r| r.key.demonstrator.as_str())
        .collect();
    let mut out = vec![];
    for t in &opts.fig5_tasks {
        for d in &demonstrators {
            let cell: Vec<&ReportRow> = rows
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
pub(super) fn draw_fig5<DB: plotters::prelude::DrawingBackend>(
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

/// Fig. 5's size [px].
pub(super) const FIG5_SIZE: (u32, u32) = (720, 420);

/// Fig. 5 as SVG text.
pub(super) fn fig5_svg(
    data: &[(String, String, u64, u64)],
    tasks: &[String],
) -> Result<String, String> {
    super::figure::svg(FIG5_SIZE, |area| draw_fig5(area, data, tasks))
}

/// Fig. 5 as a PNG file, written atomically.
pub(super) fn fig5_png(
    data: &[(String, String, u64, u64)],
    tasks: &[String],
    path: &Path,
) -> Result<(), String> {
    super::figure::png(FIG5_SIZE, path, |area| draw_fig5(area, data, tasks))
}
