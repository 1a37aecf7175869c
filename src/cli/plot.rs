//! Line plots for the CLI (plotters), PNG or SVG by the file's extension.

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// One curve: name, points, and whether to draw markers instead of a line.
pub struct Series {
    /// Legend text (empty: none).
    pub name: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Draw as points.
    pub markers: bool,
}

/// A chart: title, axis labels and curves.
pub struct Chart {
    /// Title.
    pub title: String,
    /// x axis label.
    pub x_label: String,
    /// y axis label.
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 0.5 * lo.abs().max(1.0) };
    (lo - pad, hi + pad)
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, charts: &[Chart]) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let areas = root.split_evenly((charts.len(), 1));
    for (chart, area) in charts.iter().zip(areas.iter()) {
        let (x0, x1) = range(chart.series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
        let (y0, y1) = range(chart.series.iter().flat_map(|s| s.points.iter().map(|p| p.1)));
        let mut c = ChartBuilder::on(area)
            .caption(&chart.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| e.to_string())?;
        c.configure_mesh().x_desc(&chart.x_label).y_desc(&chart.y_label).draw().map_err(|e| e.to_string())?;
        for (i, s) in chart.series.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            if s.markers {
                let a = c.draw_series(s.points.iter().map(|p| Circle::new(*p, 2, color.filled()))).map_err(|e| e.to_string())?;
                if !s.name.is_empty() {
                    a.label(&s.name).legend(move |(x, y)| Circle::new((x + 10, y), 3, color.filled()));
                }
            } else {
                let a = c.draw_series(LineSeries::new(s.points.iter().copied(), color.stroke_width(2))).map_err(|e| e.to_string())?;
                if !s.name.is_empty() {
                    a.label(&s.name).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
                }
            }
        }
        if chart.series.iter().any(|s| !s.name.is_empty()) {
            c.configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .map_err(|e| e.to_string())?;
        }
    }
    root.present().map_err(|e| e.to_string())
}

/// Writes the charts stacked vertically into `path` (.svg or .png).
pub fn write(path: &Path, charts: &[Chart]) -> Result<(), String> {
    let size = (1000, 420 * charts.len() as u32);
    let svg = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg"));
    let result = if svg {
        draw(&SVGBackend::new(path, size).into_drawing_area(), charts)
    } else {
        draw(&BitMapBackend::new(path, size).into_drawing_area(), charts)
    };
    result.map_err(|e| format!("cannot write plot {}: {e}", path.display()))
}
