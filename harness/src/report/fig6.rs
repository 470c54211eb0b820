//! Fig. 6: success against perception-noise scale, one line per method with Wilson whiskers,
//! drawn as SVG and PNG (plotters, with the font the repository ships), and the point type it
//! draws (`objr sweep` computes the points).

use crate::stats::wilson;
use std::path::Path;

/// One point of the curve: a method at a scale, over one task or (`task` = `all`) every task.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    pub method: String,
    pub task: String,
    pub scale: f64,
    pub successes: u64,
    pub trials: u64,
}

impl SweepPoint {
    /// The success rate and its Wilson 95 % interval.
    pub fn rate(&self) -> (f64, f64, f64) {
        let (lo, hi) = wilson(self.successes, self.trials);
        (self.successes as f64 / self.trials as f64, lo, hi)
    }
}

/// Fig. 6's size [px].
const SIZE: (u32, u32) = (720, 420);

/// Draws Fig. 6 on any plotters backend: `points` are the pooled points, `methods` the
/// line order.
fn draw<DB: plotters::prelude::DrawingBackend>(
    root: plotters::prelude::DrawingArea<DB, plotters::coord::Shift>,
    points: &[&SweepPoint],
    methods: &[String],
) -> Result<(), String> {
    use plotters::prelude::*;
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    root.fill(&WHITE).map_err(e)?;
    let max_scale = points.iter().map(|p| p.scale).fold(1.0, f64::max);
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Success against perception-noise scale (Wilson 95 %)",
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(48)
        .build_cartesian_2d(-0.05 * max_scale..1.05 * max_scale, 0.0..105.0)
        .map_err(e)?;
    chart
        .configure_mesh()
        .y_labels(6)
        .y_label_formatter(&|y| format!("{y:.0}"))
        .x_desc("noise scale (1 = default perception)")
        .y_desc("success (%)")
        .draw()
        .map_err(e)?;
    let palette = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
    ];
    let n = methods.len().max(1) as f64;
    for (mi, m) in methods.iter().enumerate() {
        let color = palette[mi % palette.len()];
        // Lines are nudged apart sideways so that equal points stay visible.
        let dx = (mi as f64 - (n - 1.0) / 2.0) * 0.012 * max_scale;
        let mut line: Vec<(f64, f64, f64, f64)> = points
            .iter()
            .filter(|p| &p.method == m && p.trials > 0)
            .map(|p| {
                let (r, lo, hi) = p.rate();
                (p.scale + dx, 100.0 * r, 100.0 * lo, 100.0 * hi)
            })
            .collect();
        line.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart
            .draw_series(LineSeries::new(
                line.iter().map(|&(x, y, _, _)| (x, y)),
                color.stroke_width(2),
            ))
            .map_err(e)?
            .label(m.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
            });
        chart
            .draw_series(
                line.iter()
                    .map(|&(x, y, _, _)| Circle::new((x, y), 4, color.filled())),
            )
            .map_err(e)?;
        chart
            .draw_series(line.iter().map(|&(x, _, lo, hi)| {
                PathElement::new(vec![(x, lo), (x, hi)], color.stroke_width(1))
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

/// Fig. 6 as SVG text.
pub(crate) fn svg(points: &[&SweepPoint], methods: &[String]) -> Result<String, String> {
    super::figure::svg(SIZE, |area| draw(area, points, methods))
}

/// Fig. 6 as a PNG file, written atomically.
pub(crate) fn png(points: &[&SweepPoint], methods: &[String], path: &Path) -> Result<(), String> {
    super::figure::png(SIZE, path, |area| draw(area, points, methods))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_svg_names_every_method() {
        let p = |method: &str, scale: f64, successes: u64| SweepPoint {
            method: method.into(),
            task: "all".into(),
            scale,
            successes,
            trials: 10,
        };
        let points = [p("alpha", 0.0, 9), p("alpha", 1.0, 3), p("beta", 0.0, 5)];
        let refs: Vec<&SweepPoint> = points.iter().collect();
        let s = svg(&refs, &["alpha".into(), "beta".into()]).unwrap();
        assert!(s.starts_with("<svg") && s.contains("alpha") && s.contains("beta"));
    }
}
