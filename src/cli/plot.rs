//! Plots of the command line (plotters): line charts with curves, marks and
//! legends, and colour maps over two parameters with a colour bar and
//! contour lines. Every plot is written as PNG or SVG by the file's
//! extension ([`format_of`]).
//!
//! Values are given in SI units. Each axis is a [`Quantity`] (a name and its
//! SI unit) and shows its values with the engineering prefix that suits the
//! unit and the range ([`engineering`]): stiffnesses of 1.2e6 N/m are drawn
//! as 1.2 on an axis labelled `ky1 (MN/m)`, amplitudes of 4e-3 m as 4 mm.
//!
//! A line chart, e.g. a bifurcation diagram with one branch per hunting
//! body, the linear V_B marked and a legend beside the chart:
//!
//! ```ignore
//! use plot::{Curve, Figure, Legend, LineChart, Mark, Quantity};
//! let chart = LineChart {
//!     title: "coach: hunting".into(),
//!     x: Quantity::new("speed V", "m/s"),
//!     y: Quantity::new("lateral amplitude", "m"),
//!     curves: vec![Curve::line("wheelset 1", branch1), Curve::points("decayed", dead).colour(7)],
//!     marks: vec![Mark::vertical(76.5, "linear V_B = 76.5 m/s")],
//! };
//! plot::write_figure(path, &Figure { charts: vec![chart], legend: Legend::Side, legend_title: "bodies that hunt".into() })?;
//! ```
//!
//! A curving sweep is the same with `x: Quantity::new("curve radius R", "m")`
//! and one curve per wheelset. A map: [`Map`] and [`write_map`].

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

// ---------------------------------------------------------------- files

/// The two formats a plot is written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Portable network graphics (a bitmap).
    Png,
    /// Scalable vector graphics.
    Svg,
}

/// The format of a plot file by its extension (`.png` or `.svg`, any
/// case); the error names `option` (e.g. `--plot`) and the allowed endings.
pub fn format_of(option: &str, path: &Path) -> Result<Format, String> {
    match path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase).as_deref() {
        Some("png") => Ok(Format::Png),
        Some("svg") => Ok(Format::Svg),
        _ => Err(format!("{option} {}: the file name must end in .png or .svg (the plot's format)", path.display())),
    }
}

/// Something drawn on a drawing area of any backend.
trait Drawing {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static;
}

/// Draws `what` into `path` (`size` in pixels) in the format of its extension.
fn save(path: &Path, size: (u32, u32), what: &impl Drawing) -> Result<(), String> {
    let result = match format_of("plot", path)? {
        Format::Svg => {
            let root = SVGBackend::new(path, size).into_drawing_area();
            what.draw(&root).and_then(|_| root.present().map_err(err))
        }
        Format::Png => {
            let root = BitMapBackend::new(path, size).into_drawing_area();
            what.draw(&root).and_then(|_| root.present().map_err(err))
        }
    };
    result.map_err(|e| format!("cannot write plot {}: {e}", path.display()))
}

fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

// ---------------------------------------------------------------- units

/// A quantity on an axis or a colour bar: its name (e.g. `ky1`, `speed V`)
/// and its SI unit as the vehicle files write it (`N/m`, `N.m/rad`, `m/s`;
/// empty for a pure number).
#[derive(Debug, Clone, PartialEq)]
pub struct Quantity {
    /// What is shown.
    pub name: String,
    /// SI unit; empty: dimensionless (or already part of the name).
    pub unit: String,
}

impl Quantity {
    /// `name` in `unit`.
    pub fn new(name: impl Into<String>, unit: impl Into<String>) -> Quantity {
        Quantity { name: name.into(), unit: unit.into() }
    }

    /// The scale for values up to `max_abs` and the axis label, e.g. `ky1 (MN/m)`.
    fn scaled(&self, max_abs: f64) -> (Scale, String) {
        let scale = engineering(&self.unit, max_abs);
        let label = if scale.unit.is_empty() { self.name.clone() } else { format!("{} ({})", self.name, scale.unit) };
        (scale, label)
    }
}

/// How SI values are shown: `shown = value / factor`, in `unit`.
#[derive(Debug, Clone, PartialEq)]
pub struct Scale {
    /// Power of ten (or 1000 for tonnes) the SI value is divided by.
    pub factor: f64,
    /// The unit shown, with its prefix and typographic signs (`kN·s/m`, `m/s²`).
    pub unit: String,
}

/// The engineering prefix for values of `unit` up to `max_abs` in size:
/// the largest power of a thousand not above `max_abs`, among those that
/// suit the unit (k, M, G before newtons and watts; m, µ before metres,
/// radians and seconds alone; tonnes for kilograms; none for speeds and
/// rates such as `m/s`, `1/s`, `m/s2`). Signs are typeset: `N.s/m` is shown
/// `N·s/m`, `m/s2` `m/s²`.
///
/// ```ignore
/// assert_eq!(engineering("N/m", 2.0e6), Scale { factor: 1e6, unit: "MN/m".into() });
/// assert_eq!(engineering("m", 4e-3).unit, "mm");
/// ```
pub fn engineering(unit: &str, max_abs: f64) -> Scale {
    let split = unit.find(['.', '/']).unwrap_or(unit.len());
    let (head, rest) = unit.split_at(split);
    let whole = rest.is_empty();
    // (exponents allowed, symbol per exponent)
    let choices: &[(i32, &str)] = match head {
        "N" | "W" => &[(0, ""), (3, "k"), (6, "M"), (9, "G")],
        "m" | "rad" | "s" if whole => &[(-6, "µ"), (-3, "m"), (0, "")],
        "kg" => &[(0, "kg"), (3, "t")],
        _ => &[(0, "")],
    };
    let wanted = if max_abs.is_finite() && max_abs > 0.0 { 3 * (max_abs.log10() / 3.0).floor() as i32 } else { 0 };
    let (exp, prefix) = choices.iter().rev().find(|(e, _)| *e <= wanted).copied().unwrap_or(choices[0]);
    let shown = if head == "kg" { format!("{prefix}{rest}") } else { format!("{prefix}{head}{rest}") };
    Scale { factor: 10f64.powi(exp), unit: typeset_unit(&shown) }
}

/// `N.m2` → `N·m²`, `m/s2` → `m/s²`.
fn typeset_unit(unit: &str) -> String {
    let mut out = String::new();
    let mut prev_letter = false;
    for c in unit.chars() {
        match c {
            '.' => out.push('·'),
            '2' if prev_letter => out.push('²'),
            '3' if prev_letter => out.push('³'),
            _ => out.push(c),
        }
        prev_letter = c.is_alphabetic();
    }
    out
}

/// A tick label for `v` on an axis spanning `span` (same units): as few
/// decimals as the ticks' spacing needs, no trailing zeros, no `-0`.
pub fn tick_label(v: f64, span: f64) -> String {
    let step = if span.is_finite() && span > 0.0 { span / 10.0 } else { v.abs().max(1.0) };
    let decimals = (1 - step.log10().floor() as i32).clamp(0, 9) as usize;
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    }
    if s == "-0" { "0".into() } else { s }
}

/// Up to about `count` round levels (1, 2 or 5 × 10^k apart) inside `[lo, hi]`.
pub fn nice_levels(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite() && hi > lo && count > 0) {
        return Vec::new();
    }
    let raw = (hi - lo) / count as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0].into_iter().map(|m| m * mag).find(|s| *s >= raw).unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).filter(|l| *l > lo && *l < hi).collect()
}

// ---------------------------------------------------------------- colours

/// Twelve colours that stay apart on white and in print (index cycles).
const PALETTE: [RGBColor; 12] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(90, 90, 90),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(0, 0, 128),
    RGBColor(128, 0, 0),
];

/// The colour of palette index `i`.
fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

// ---------------------------------------------------------------- line charts

/// How a curve is drawn.
#[allow(dead_code)] // the styles the bifurcation and curving diagrams use, not all of them here yet
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// A solid line through the points.
    Line,
    /// A dashed line.
    Dashed,
    /// A dot at each point.
    Points,
    /// A solid line with a dot at each point.
    LinePoints,
}

/// One curve of a line chart. Points are in SI units (the axes' units).
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Legend text (empty: not in the legend).
    pub name: String,
    /// (x, y) points; non-finite ones are left out.
    pub points: Vec<(f64, f64)>,
    /// Line, dashes or dots.
    pub style: Style,
    /// Palette index; `None`: the curve's position in its chart.
    pub colour: Option<usize>,
}

impl Curve {
    /// A solid line.
    pub fn line(name: impl Into<String>, points: Vec<(f64, f64)>) -> Curve {
        Curve { name: name.into(), points, style: Style::Line, colour: None }
    }
    /// Dots at the points.
    #[allow(dead_code)] // for the bifurcation diagram's decayed points
    pub fn points(name: impl Into<String>, points: Vec<(f64, f64)>) -> Curve {
        Curve { name: name.into(), points, style: Style::Points, colour: None }
    }
    /// The same curve drawn in another style.
    pub fn style(mut self, style: Style) -> Curve {
        self.style = style;
        self
    }
    /// The same curve in palette colour `index` (the same index gives the
    /// same colour in every chart of a figure).
    pub fn colour(mut self, index: usize) -> Curve {
        self.colour = Some(index);
        self
    }
}

/// A labelled reference drawn over a chart in black.
#[derive(Debug, Clone, PartialEq)]
pub enum Mark {
    /// A dashed vertical line at x, e.g. a critical speed.
    Vertical {
        /// Position, SI.
        x: f64,
        /// Text beside its top.
        label: String,
    },
    /// A dashed horizontal line at y, e.g. a flange clearance or a limit.
    Horizontal {
        /// Position, SI.
        y: f64,
        /// Text above its right end.
        label: String,
    },
    /// A ringed point, e.g. where a root crosses the imaginary axis.
    Point {
        /// Position, SI.
        x: f64,
        /// Position, SI.
        y: f64,
        /// Text beside it.
        label: String,
    },
}

impl Mark {
    /// A vertical line at `x`.
    pub fn vertical(x: f64, label: impl Into<String>) -> Mark {
        Mark::Vertical { x, label: label.into() }
    }
    /// A horizontal line at `y`.
    pub fn horizontal(y: f64, label: impl Into<String>) -> Mark {
        Mark::Horizontal { y, label: label.into() }
    }
    /// A ringed point.
    pub fn point(x: f64, y: f64, label: impl Into<String>) -> Mark {
        Mark::Point { x, y, label: label.into() }
    }
}

/// A chart of curves against two axes.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Caption above the chart.
    pub title: String,
    /// Horizontal axis.
    pub x: Quantity,
    /// Vertical axis.
    pub y: Quantity,
    /// The curves, drawn in order (later ones on top).
    pub curves: Vec<Curve>,
    /// Reference lines and points, drawn over the curves.
    pub marks: Vec<Mark>,
}

/// Where the legend of a figure goes.
#[allow(dead_code)] // every placement is part of the interface of the plots
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Legend {
    /// In a corner of each chart, listing that chart's named curves.
    Inside(Corner),
    /// In a panel right of the charts, listing every name once (for many
    /// curves that share names and colours across the charts).
    Side,
    /// No legend.
    Off,
}

/// A corner of a chart.
#[allow(dead_code)] // every corner is part of the interface of the plots
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Corner {
    /// Top left.
    UpperLeft,
    /// Top right.
    UpperRight,
    /// Bottom left.
    LowerLeft,
    /// Bottom right.
    LowerRight,
}

/// Charts stacked vertically, with one kind of legend.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The charts, top to bottom.
    pub charts: Vec<LineChart>,
    /// Where the names of the curves are listed.
    pub legend: Legend,
    /// A heading over a side legend (empty: none).
    pub legend_title: String,
}

/// Writes `figure` into `path` (.png or .svg): 1000 pixels wide (plus 430
/// for a side legend), 420 high per chart.
pub fn write_figure(path: &Path, figure: &Figure) -> Result<(), String> {
    let side = if figure.legend == Legend::Side { 430 } else { 0 };
    save(path, (1000 + side, 420 * figure.charts.len().max(1) as u32), figure)
}

/// The range of `values` (finite ones) with 5 % room on each side.
fn padded_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 0.5 * lo.abs().max(1e-12) };
    (lo - pad, hi + pad)
}

/// The x and y values a chart must show: its curves and its marks.
fn chart_extent(chart: &LineChart) -> (Vec<f64>, Vec<f64>) {
    let mut xs: Vec<f64> = chart.curves.iter().flat_map(|c| c.points.iter().map(|p| p.0)).collect();
    let mut ys: Vec<f64> = chart.curves.iter().flat_map(|c| c.points.iter().map(|p| p.1)).collect();
    for m in &chart.marks {
        match m {
            Mark::Vertical { x, .. } => xs.push(*x),
            Mark::Horizontal { y, .. } => ys.push(*y),
            Mark::Point { x, y, .. } => {
                xs.push(*x);
                ys.push(*y);
            }
        }
    }
    (xs, ys)
}

fn max_abs(values: &[f64]) -> f64 {
    values.iter().filter(|v| v.is_finite()).fold(0.0f64, |m, v| m.max(v.abs()))
}

impl Drawing for Figure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(err)?;
        let (charts_area, legend_area) = if self.legend == Legend::Side {
            let (w, _) = root.dim_in_pixel();
            let (a, b) = root.split_horizontally(w as i32 - 430);
            (a, Some(b))
        } else {
            (root.clone(), None)
        };
        let areas = charts_area.split_evenly((self.charts.len().max(1), 1));
        for (k, (chart, area)) in self.charts.iter().zip(areas.iter()).enumerate() {
            let inside = match self.legend {
                Legend::Inside(c) => Some(c),
                _ => None,
            };
            draw_line_chart(area, chart, inside, k)?;
        }
        if let Some(area) = legend_area {
            draw_side_legend(&area, &self.charts, &self.legend_title)?;
        }
        Ok(())
    }
}

/// One line chart on `area`, its legend in `corner` if given.
fn draw_line_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &LineChart,
    corner: Option<Corner>,
    _index: usize,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let (xs, ys) = chart_extent(chart);
    let (sx, x_label) = chart.x.scaled(max_abs(&xs));
    let (sy, y_label) = chart.y.scaled(max_abs(&ys));
    let (x0, x1) = padded_range(xs.iter().map(|x| x / sx.factor));
    let (y0, y1) = padded_range(ys.iter().map(|y| y / sy.factor));
    let mut c = ChartBuilder::on(area)
        .caption(&chart.title, ("sans-serif", 19))
        .margin(12)
        .margin_right(24)
        .x_label_area_size(48)
        .y_label_area_size(78)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    let (xspan, yspan) = (x1 - x0, y1 - y0);
    let fx = move |v: &f64| tick_label(*v, xspan);
    let fy = move |v: &f64| tick_label(*v, yspan);
    c.configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .axis_desc_style(("sans-serif", 16))
        .label_style(("sans-serif", 14))
        .max_light_lines(1)
        .light_line_style(RGBColor(242, 242, 242))
        .bold_line_style(RGBColor(220, 220, 220))
        .draw()
        .map_err(err)?;
    for (i, curve) in chart.curves.iter().enumerate() {
        let col = colour(curve.colour.unwrap_or(i));
        let pts: Vec<(f64, f64)> =
            curve.points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()).map(|p| (p.0 / sx.factor, p.1 / sy.factor)).collect();
        let named = !curve.name.is_empty() && corner.is_some();
        let style = curve.style;
        let line = match style {
            Style::Line | Style::LinePoints => Some(c.draw_series(LineSeries::new(pts.iter().copied(), col.stroke_width(2))).map_err(err)?),
            Style::Dashed => Some(c.draw_series(DashedLineSeries::new(pts.iter().copied(), 8, 5, col.stroke_width(2))).map_err(err)?),
            Style::Points => None,
        };
        if let Some(a) = line
            && named
        {
            label_curve(a, &curve.name, style, col);
        }
        if matches!(style, Style::Points | Style::LinePoints) {
            let a = c.draw_series(pts.iter().map(|p| Circle::new(*p, 3, col.filled()))).map_err(err)?;
            if named && style == Style::Points {
                label_curve(a, &curve.name, style, col);
            }
        }
    }
    for m in &chart.marks {
        draw_mark(&mut c, m, (sx.factor, sy.factor), (x0, x1, y0, y1))?;
    }
    if let Some(corner) = corner
        && chart.curves.iter().any(|c| !c.name.is_empty())
    {
        let pos = match corner {
            Corner::UpperLeft => SeriesLabelPosition::UpperLeft,
            Corner::UpperRight => SeriesLabelPosition::UpperRight,
            Corner::LowerLeft => SeriesLabelPosition::LowerLeft,
            Corner::LowerRight => SeriesLabelPosition::LowerRight,
        };
        c.configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(120, 120, 120))
            .label_font(("sans-serif", 14))
            .position(pos)
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

/// Names a drawn curve in its chart's legend, with a sample of its style.
fn label_curve<DB: DrawingBackend>(a: &mut plotters::chart::SeriesAnno<DB>, name: &str, style: Style, col: RGBColor) {
    a.label(name);
    match style {
        Style::Line | Style::LinePoints => a.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2))),
        Style::Dashed => {
            a.legend(move |(x, y)| plotters::element::DashedPathElement::new(vec![(x, y), (x + 20, y)], 6, 4, col.stroke_width(2)))
        }
        Style::Points => a.legend(move |(x, y)| Circle::new((x + 10, y), 3, col.filled())),
    };
}

/// A sample of a curve's style at (x, y) (pixels of `area`), 20 pixels long.
fn draw_swatch<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, (x, y): (i32, i32), style: Style, col: RGBColor) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    match style {
        Style::Line => area.draw(&PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2))),
        Style::LinePoints => {
            area.draw(&PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2))).map_err(err)?;
            area.draw(&Circle::new((x + 10, y), 3, col.filled()))
        }
        Style::Dashed => area.draw(&plotters::element::DashedPathElement::new(vec![(x, y), (x + 20, y)], 6, 4, col.stroke_width(2))),
        Style::Points => area.draw(&Circle::new((x + 10, y), 3, col.filled())),
    }
    .map_err(err)
}

/// The chart type of every plot here: f64 on both axes.
type Chart2d<'a, DB> = ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>;

/// Draws one mark; `factor` divides SI values, `view` is the chart's (x0, x1, y0, y1).
fn draw_mark<DB: DrawingBackend>(c: &mut Chart2d<DB>, m: &Mark, factor: (f64, f64), view: (f64, f64, f64, f64)) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let (x0, x1, y0, y1) = view;
    let font = ("sans-serif", 14).into_font().color(&BLACK);
    // Labels in the right third of a chart go left of their mark.
    let h = |x: f64| if x > x0 + 0.67 * (x1 - x0) { (HPos::Right, -5) } else { (HPos::Left, 5) };
    match m {
        Mark::Vertical { x, label } => {
            let x = x / factor.0;
            c.draw_series(DashedLineSeries::new(vec![(x, y0), (x, y1)], 7, 4, BLACK.stroke_width(1))).map_err(err)?;
            if !label.is_empty() {
                let (hp, dx) = h(x);
                let text = Text::new(label.clone(), (dx, 6), font.pos(Pos::new(hp, VPos::Top)));
                c.draw_series(std::iter::once(EmptyElement::at((x, y1)) + text)).map_err(err)?;
            }
        }
        Mark::Horizontal { y, label } => {
            let y = y / factor.1;
            c.draw_series(DashedLineSeries::new(vec![(x0, y), (x1, y)], 7, 4, BLACK.stroke_width(1))).map_err(err)?;
            if !label.is_empty() {
                let text = Text::new(label.clone(), (-6, -4), font.pos(Pos::new(HPos::Right, VPos::Bottom)));
                c.draw_series(std::iter::once(EmptyElement::at((x1, y)) + text)).map_err(err)?;
            }
        }
        Mark::Point { x, y, label } => {
            let (x, y) = (x / factor.0, y / factor.1);
            let (hp, dx) = h(x);
            let ring = Circle::new((0, 0), 7, BLACK.stroke_width(2));
            let text = Text::new(label.clone(), (2 * dx, -8), font.pos(Pos::new(hp, VPos::Bottom)));
            c.draw_series(std::iter::once(EmptyElement::at((x, y)) + ring + text)).map_err(err)?;
        }
    }
    Ok(())
}

/// The side panel: every named curve of the charts once, in order of appearance.
fn draw_side_legend<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, charts: &[LineChart], title: &str) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let mut entries: Vec<(&str, Style, RGBColor)> = Vec::new();
    for chart in charts {
        for (i, curve) in chart.curves.iter().enumerate() {
            if !curve.name.is_empty() && !entries.iter().any(|e| e.0 == curve.name) {
                entries.push((&curve.name, curve.style, colour(curve.colour.unwrap_or(i))));
            }
        }
    }
    let (_, height) = area.dim_in_pixel();
    let row = ((height as i32 - 60) / entries.len().max(1) as i32).clamp(12, 24);
    let size = (row - 6).clamp(11, 15);
    let font = ("sans-serif", size).into_font().color(&BLACK);
    if !title.is_empty() {
        area.draw(&Text::new(title.to_string(), (8, 14), ("sans-serif", 15).into_font().color(&BLACK))).map_err(err)?;
    }
    for (k, (name, style, col)) in entries.iter().enumerate() {
        let y = 40 + k as i32 * row;
        draw_swatch(area, (8, y), *style, *col)?;
        area.draw(&Text::new(name.to_string(), (36, y - size / 2 - 1), font.clone())).map_err(err)?;
    }
    Ok(())
}

// ---------------------------------------------------------------- the first API

/// One curve of a [`Chart`]: name, points, and whether to draw markers
/// instead of a line (the first form of [`Curve`]).
pub struct Series {
    /// Legend text (empty: none).
    pub name: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Draw as points.
    pub markers: bool,
}

/// A chart whose axis labels carry their units in the text (the first form
/// of [`LineChart`]: no marks, no scaling).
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

impl From<&Chart> for LineChart {
    fn from(c: &Chart) -> LineChart {
        LineChart {
            title: c.title.clone(),
            x: Quantity::new(c.x_label.clone(), ""),
            y: Quantity::new(c.y_label.clone(), ""),
            curves: c
                .series
                .iter()
                .map(|s| Curve {
                    name: s.name.clone(),
                    points: s.points.clone(),
                    style: if s.markers { Style::Points } else { Style::Line },
                    colour: None,
                })
                .collect(),
            marks: Vec::new(),
        }
    }
}

/// Writes the charts stacked vertically into `path` (.svg or .png), each
/// with its legend in the upper right corner.
pub fn write(path: &Path, charts: &[Chart]) -> Result<(), String> {
    write_figure(
        path,
        &Figure {
            charts: charts.iter().map(LineChart::from).collect(),
            legend: Legend::Inside(Corner::UpperRight),
            legend_title: String::new(),
        },
    )
}

// ---------------------------------------------------------------- colour maps

/// How a map colours its values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shading {
    /// Viridis from the lowest value (dark blue) to the highest (yellow).
    Sequential,
    /// Symmetric about zero: blue below, white at zero, red above (a
    /// stability margin: negative stable, positive unstable).
    Diverging,
}

/// A contour line of a map.
#[derive(Debug, Clone, PartialEq)]
pub struct Contour {
    /// The value it follows, SI.
    pub level: f64,
    /// Text written on it.
    pub label: String,
}

/// A quantity over a grid of two parameters, drawn as coloured cells with a
/// colour bar, contour lines and marked cells.
#[derive(Debug, Clone, PartialEq)]
pub struct Map {
    /// Caption.
    pub title: String,
    /// Horizontal parameter.
    pub x: Quantity,
    /// Its values, increasing, SI.
    pub x_values: Vec<f64>,
    /// Vertical parameter.
    pub y: Quantity,
    /// Its values, increasing, SI.
    pub y_values: Vec<f64>,
    /// What the colours show (the colour bar's label).
    pub value: Quantity,
    /// `values[j * x_values.len() + i]` at `(x_values[i], y_values[j])`, SI;
    /// NaN where there is none (drawn white).
    pub values: Vec<f64>,
    /// Colour scale.
    pub shading: Shading,
    /// What a white cell means (under the colour bar), if any is white.
    pub missing: String,
    /// Contour lines.
    pub contours: Vec<Contour>,
    /// Cells drawn with a cross (same order as `values`; empty: none).
    pub marked: Vec<bool>,
    /// What a cross means.
    pub marked_label: String,
    /// Reference points and lines over the map (e.g. the vehicle's nominal
    /// parameters), SI.
    pub marks: Vec<Mark>,
    /// A line under the colour bar on how to read it (empty: none).
    pub note: String,
}

/// Writes `map` into `path` (.png or .svg), 1000 × 760 pixels.
pub fn write_map(path: &Path, map: &Map) -> Result<(), String> {
    let (nx, ny) = (map.x_values.len(), map.y_values.len());
    if nx < 2 || ny < 2 || map.values.len() != nx * ny || !(map.marked.is_empty() || map.marked.len() == nx * ny) {
        return Err(format!("map {}: needs at least 2 × 2 cells and one value (and mark) per cell", map.title));
    }
    if !(increasing(&map.x_values) && increasing(&map.y_values)) {
        return Err(format!("map {}: the parameter values must increase", map.title));
    }
    save(path, (1000, 760), map)
}

fn increasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[1] > w[0]) && v.iter().all(|x| x.is_finite())
}

/// The cell edges around increasing centres: halfway between neighbours,
/// the outer ones as far out as the inner ones are.
fn cell_edges(c: &[f64]) -> Vec<f64> {
    let n = c.len();
    let mut e = Vec::with_capacity(n + 1);
    e.push(c[0] - 0.5 * (c[1] - c[0]));
    e.extend(c.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    e.push(c[n - 1] + 0.5 * (c[n - 1] - c[n - 2]));
    e
}

/// The value range the colours span.
fn colour_range(map: &Map) -> (f64, f64) {
    let finite = map.values.iter().copied().filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    match map.shading {
        Shading::Diverging => {
            let m = lo.abs().max(hi.abs()).max(1e-300);
            (-m, m)
        }
        Shading::Sequential if hi > lo => (lo, hi),
        Shading::Sequential => (lo - 0.5 * lo.abs().max(1e-12), hi + 0.5 * hi.abs().max(1e-12)),
    }
}

/// The colour of `v` in `[lo, hi]`.
fn shade(shading: Shading, lo: f64, hi: f64, v: f64) -> RGBColor {
    if !v.is_finite() {
        return WHITE;
    }
    match shading {
        Shading::Sequential => ViridisRGB::get_color_normalized(v.clamp(lo, hi), lo, hi),
        Shading::Diverging => {
            let t = (v / hi).clamp(-1.0, 1.0);
            let (end, t) = if t < 0.0 { ((33.0, 102.0, 172.0), -t) } else { ((178.0, 24.0, 43.0), t) };
            let mix = |a: f64| (255.0 + (a - 255.0) * t).round() as u8;
            RGBColor(mix(end.0), mix(end.1), mix(end.2))
        }
    }
}

/// The contour of `values` (on the grid of centres `xs` × `ys`, as in
/// [`Map::values`]) at `level`, by marching squares: straight segments
/// between the points where the linear interpolation along a grid line
/// reaches the level. Squares with a NaN corner have none; a saddle is
/// resolved by the square's mean.
pub fn contour_segments(xs: &[f64], ys: &[f64], values: &[f64], level: f64) -> Vec<[(f64, f64); 2]> {
    let nx = xs.len();
    let at = |i: usize, j: usize| values[j * nx + i];
    let mut out = Vec::new();
    for j in 0..ys.len().saturating_sub(1) {
        for i in 0..nx.saturating_sub(1) {
            // Corners counter-clockwise from (i, j).
            let p = [(xs[i], ys[j]), (xs[i + 1], ys[j]), (xs[i + 1], ys[j + 1]), (xs[i], ys[j + 1])];
            let v = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
            if v.iter().any(|v| !v.is_finite()) {
                continue;
            }
            // Crossings on the edges k = corner k → corner k+1.
            let mut cross: Vec<(usize, (f64, f64))> = Vec::new();
            for k in 0..4 {
                let (a, b) = (v[k], v[(k + 1) % 4]);
                if (a < level) != (b < level) {
                    let t = (level - a) / (b - a);
                    let (pa, pb) = (p[k], p[(k + 1) % 4]);
                    cross.push((k, (pa.0 + t * (pb.0 - pa.0), pa.1 + t * (pb.1 - pa.1))));
                }
            }
            match cross.len() {
                2 => out.push([cross[0].1, cross[1].1]),
                4 => {
                    // Saddle: the centre's side decides which corners join.
                    let centre_below = v.iter().sum::<f64>() / 4.0 < level;
                    let corner0_below = v[0] < level;
                    let (a, b, c, d) = (cross[0].1, cross[1].1, cross[2].1, cross[3].1);
                    if centre_below == corner0_below {
                        out.push([a, b]);
                        out.push([c, d]);
                    } else {
                        out.push([d, a]);
                        out.push([b, c]);
                    }
                }
                _ => {}
            }
        }
    }
    out
}

/// Splits `text` into lines of at most about `width` characters at spaces.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        match lines.last_mut() {
            Some(l) if l.chars().count() + 1 + word.chars().count() <= width => {
                l.push(' ');
                l.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

impl Drawing for Map {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE).map_err(err)?;
        let body = root.titled(&self.title, ("sans-serif", 19)).map_err(err)?;
        let (w, _) = body.dim_in_pixel();
        let (main, bar) = body.split_horizontally(w as i32 - 200);
        let (lo, hi) = colour_range(self);
        let (sv, value_label) = self.value.scaled(lo.abs().max(hi.abs()));
        self.draw_cells(&main, (lo, hi))?;
        self.draw_colour_bar(&bar, (lo, hi), &sv, &value_label)
    }
}

impl Map {
    /// The cells, contour lines and crosses with the axes.
    fn draw_cells<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, (lo, hi): (f64, f64)) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        let (ex, ey) = (cell_edges(&self.x_values), cell_edges(&self.y_values));
        let (sx, x_label) = self.x.scaled(max_abs(&ex));
        let (sy, y_label) = self.y.scaled(max_abs(&ey));
        let (x0, x1) = (ex[0] / sx.factor, ex[ex.len() - 1] / sx.factor);
        let (y0, y1) = (ey[0] / sy.factor, ey[ey.len() - 1] / sy.factor);
        let mut c = ChartBuilder::on(area)
            .margin(14)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        let (xspan, yspan) = (x1 - x0, y1 - y0);
        let fx = move |v: &f64| tick_label(*v, xspan);
        let fy = move |v: &f64| tick_label(*v, yspan);
        c.configure_mesh()
            .disable_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .axis_desc_style(("sans-serif", 16))
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(err)?;
        let nx = self.x_values.len();
        let cells = (0..self.values.len()).map(|k| {
            let (i, j) = (k % nx, k / nx);
            let col = shade(self.shading, lo, hi, self.values[k]);
            Rectangle::new([(ex[i] / sx.factor, ey[j] / sy.factor), (ex[i + 1] / sx.factor, ey[j + 1] / sy.factor)], col.filled())
        });
        c.draw_series(cells).map_err(err)?;
        let crosses = self.marked.iter().enumerate().filter(|(_, m)| **m).map(|(k, _)| {
            let (i, j) = (k % nx, k / nx);
            Cross::new((self.x_values[i] / sx.factor, self.y_values[j] / sy.factor), 5, BLACK.stroke_width(2))
        });
        c.draw_series(crosses).map_err(err)?;
        let scaled = |p: (f64, f64)| (p.0 / sx.factor, p.1 / sy.factor);
        for (n, contour) in self.contours.iter().enumerate() {
            let segs = contour_segments(&self.x_values, &self.y_values, &self.values, contour.level);
            c.draw_series(segs.iter().map(|s| PathElement::new(vec![scaled(s[0]), scaled(s[1])], BLACK.stroke_width(2)))).map_err(err)?;
            self.label_contour(&mut c, &segs, contour, n, &scaled)?;
        }
        for m in &self.marks {
            draw_mark(&mut c, m, (sx.factor, sy.factor), (x0, x1, y0, y1))?;
        }
        Ok(())
    }

    /// Writes a contour's label on one of its segments: the one nearest to
    /// the n-th of as many points along the map's diagonal as there are
    /// contours (the centre for one contour), away from the edges, so that
    /// the labels of neighbouring levels do not overlap.
    fn label_contour<DB: DrawingBackend>(
        &self,
        c: &mut Chart2d<DB>,
        segs: &[[(f64, f64); 2]],
        contour: &Contour,
        n: usize,
        scaled: &dyn Fn((f64, f64)) -> (f64, f64),
    ) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        use plotters::style::text_anchor::{HPos, Pos, VPos};
        if segs.is_empty() || contour.label.is_empty() {
            return Ok(());
        }
        let (xr, yr) = (c.x_range(), c.y_range());
        let (w, h) = (xr.end - xr.start, yr.end - yr.start);
        let t = (n + 1) as f64 / (self.contours.len() + 1) as f64;
        let target = (xr.start + t * w, yr.start + t * h);
        let inner = |p: &(f64, f64)| {
            let (u, v) = ((p.0 - xr.start) / w, (p.1 - yr.start) / h);
            (0.12..0.88).contains(&u) && (0.06..0.94).contains(&v)
        };
        let mids: Vec<(f64, f64)> = segs.iter().map(|s| scaled(((s[0].0 + s[1].0) / 2.0, (s[0].1 + s[1].1) / 2.0))).collect();
        let dist = |p: &(f64, f64)| ((p.0 - target.0) / w).powi(2) + ((p.1 - target.1) / h).powi(2);
        let pick = |pool: &mut dyn Iterator<Item = &(f64, f64)>| pool.min_by(|a, b| dist(a).total_cmp(&dist(b))).copied();
        let at = pick(&mut mids.iter().filter(|p| inner(p))).or_else(|| pick(&mut mids.iter())).expect("segments were given");
        let font = ("sans-serif", 14).into_font().color(&BLACK).pos(Pos::new(HPos::Center, VPos::Center));
        let (tw, th) = c.plotting_area().estimate_text_size(&contour.label, &font).map_err(err)?;
        let (hw, hh) = (tw as i32 / 2 + 3, th as i32 / 2 + 2);
        let back = Rectangle::new([(-hw, -hh), (hw, hh)], WHITE.mix(0.85).filled());
        c.draw_series(std::iter::once(EmptyElement::at(at) + back + Text::new(contour.label.clone(), (0, 0), font))).map_err(err)?;
        Ok(())
    }

    /// The colour bar with its values, the contour levels on it, and what
    /// white cells and crosses mean.
    fn draw_colour_bar<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        (lo, hi): (f64, f64),
        sv: &Scale,
        label: &str,
    ) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        let (w, h) = area.dim_in_pixel();
        let notes = !self.missing.is_empty() && self.values.iter().any(|v| !v.is_finite())
            || self.marked.iter().any(|m| *m)
            || !self.note.is_empty();
        let (bar_area, note_area) = area.split_vertically(h as i32 - if notes { 130 } else { 0 });
        let (l, hh) = (lo / sv.factor, hi / sv.factor);
        let mut c = ChartBuilder::on(&bar_area)
            .margin_top(14)
            .margin_bottom(64)
            .margin_left(16)
            .margin_right(10)
            .right_y_label_area_size(90)
            .build_cartesian_2d(0.0..1.0, l..hh)
            .map_err(err)?;
        let span = hh - l;
        let fy = move |v: &f64| tick_label(*v, span);
        c.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(label)
            .y_label_formatter(&fy)
            .axis_desc_style(("sans-serif", 16))
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(err)?;
        let bands = 200;
        let band = |k: usize| l + span * k as f64 / bands as f64;
        c.draw_series((0..bands).map(|k| {
            let mid = 0.5 * (band(k) + band(k + 1)) * sv.factor;
            Rectangle::new([(0.0, band(k)), (1.0, band(k + 1))], shade(self.shading, lo, hi, mid).filled())
        }))
        .map_err(err)?;
        c.draw_series(
            self.contours
                .iter()
                .map(|ct| PathElement::new(vec![(0.0, ct.level / sv.factor), (1.0, ct.level / sv.factor)], BLACK.stroke_width(2))),
        )
        .map_err(err)?;
        c.draw_series(std::iter::once(Rectangle::new([(0.0, l), (1.0, hh)], BLACK.stroke_width(1)))).map_err(err)?;
        if notes {
            let font = ("sans-serif", 13).into_font().color(&BLACK);
            let mut y = 4;
            let chars = ((w as i32 - 40) / 7).max(10) as usize;
            if !self.missing.is_empty() && self.values.iter().any(|v| !v.is_finite()) {
                note_area.draw(&Rectangle::new([(16, y), (32, y + 16)], BLACK.stroke_width(1))).map_err(err)?;
                for line in wrap(&self.missing, chars) {
                    note_area.draw(&Text::new(line, (38, y + 1), font.clone())).map_err(err)?;
                    y += 16;
                }
                y += 10;
            }
            if self.marked.iter().any(|m| *m) {
                note_area.draw(&Cross::new((24, y + 8), 5, BLACK.stroke_width(2))).map_err(err)?;
                for line in wrap(&self.marked_label, chars) {
                    note_area.draw(&Text::new(line, (38, y + 1), font.clone())).map_err(err)?;
                    y += 16;
                }
                y += 10;
            }
            for line in wrap(&self.note, chars + 3) {
                note_area.draw(&Text::new(line, (16, y + 1), font.clone())).map_err(err)?;
                y += 16;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Prefixes by hand: 2e6 N/m is 2 MN/m; 4e-3 m is 4 mm; 5e4 N·s/m is
    /// 50 kN·s/m; 3.1e7 N·m/rad is 31 MN·m/rad; speeds keep m/s; 3.2e4 kg is
    /// 32 t; a pure number has no unit.
    #[test]
    fn engineering_prefixes() {
        let e = |u: &str, v: f64| engineering(u, v);
        assert_eq!(e("N/m", 2.0e6), Scale { factor: 1e6, unit: "MN/m".into() });
        assert_eq!(e("N/m", 999.0), Scale { factor: 1.0, unit: "N/m".into() });
        assert_eq!(e("m", 4e-3), Scale { factor: 1e-3, unit: "mm".into() });
        assert_eq!(e("N.s/m", 5e4), Scale { factor: 1e3, unit: "kN·s/m".into() });
        assert_eq!(e("N.m/rad", 3.1e7), Scale { factor: 1e6, unit: "MN·m/rad".into() });
        assert_eq!(e("m/s", 76.5), Scale { factor: 1.0, unit: "m/s".into() });
        assert_eq!(e("m/s2", 1e4), Scale { factor: 1.0, unit: "m/s²".into() });
        assert_eq!(e("kg", 3.2e4), Scale { factor: 1e3, unit: "t".into() });
        assert_eq!(e("kg.m2", 1.97e6), Scale { factor: 1e3, unit: "t·m²".into() });
        assert_eq!(e("", 1e6), Scale { factor: 1.0, unit: String::new() });
        assert_eq!(e("N", 0.0).factor, 1.0);
        assert_eq!(e("N", f64::NAN).factor, 1.0);
    }

    /// Tick labels carry the decimals their spacing needs and no more.
    #[test]
    fn tick_labels() {
        assert_eq!(tick_label(1.0, 8.0), "1");
        assert_eq!(tick_label(1.5, 8.0), "1.5");
        assert_eq!(tick_label(0.30000000000000004, 1.0), "0.3");
        assert_eq!(tick_label(-1e-17, 1.0), "0");
        assert_eq!(tick_label(250.0, 500.0), "250");
        assert_eq!(tick_label(0.0025, 0.01), "0.0025");
    }

    /// Round levels: 38.7…79.2 m/s gives 40, 50, 60, 70 (step 10 for
    /// about six levels over 40.5); 0…1 with five gives 0.2 apart.
    #[test]
    fn round_levels() {
        assert_eq!(nice_levels(38.7, 79.2, 6), vec![40.0, 50.0, 60.0, 70.0]);
        let l = nice_levels(0.0, 1.0, 5);
        assert_eq!(l.len(), 4);
        for (a, b) in l.iter().zip([0.2, 0.4, 0.6, 0.8]) {
            assert!((a - b).abs() < 1e-12, "{l:?}");
        }
        assert!(nice_levels(1.0, 1.0, 5).is_empty());
        assert!(nice_levels(0.0, f64::NAN, 5).is_empty());
    }

    /// On a field linear in x and y, linear interpolation along the grid
    /// lines is exact: every end of every contour segment of
    /// f = 2x + 3y at 7 lies on the line 2x + 3y = 7, and the segments
    /// join up into one line across the grid (its length is the line's
    /// chord through the grid, by hand). NaN cells leave a gap.
    #[test]
    fn contours_of_a_linear_field() {
        let xs: Vec<f64> = (0..11).map(|i| i as f64 * 0.5).collect(); // 0..5
        let ys: Vec<f64> = (0..9).map(|j| j as f64 * 0.25).collect(); // 0..2
        let mut values: Vec<f64> = ys.iter().flat_map(|y| xs.iter().map(move |x| 2.0 * x + 3.0 * y)).collect();
        let segs = contour_segments(&xs, &ys, &values, 7.0);
        assert!(!segs.is_empty());
        for s in &segs {
            for p in s {
                assert!((2.0 * p.0 + 3.0 * p.1 - 7.0).abs() < 1e-12, "{p:?}");
            }
        }
        // The line runs from (3.5, 0) to (0.5, 2): length sqrt(9 + 4).
        let length: f64 = segs.iter().map(|s| (s[1].0 - s[0].0).hypot(s[1].1 - s[0].1)).sum();
        assert!((length - 13f64.sqrt()).abs() < 1e-12, "{length}");
        // A missing value removes the segments of the four squares around it.
        let k = 4 * xs.len() + 3; // (x = 1.5, y = 1): 2·1.5 + 3·1 = 6, next to the line
        values[k] = f64::NAN;
        let gap = contour_segments(&xs, &ys, &values, 7.0);
        assert!(gap.len() < segs.len());
    }

    /// A saddle (corners above, below, above, below) gives two segments,
    /// each joining two edge midpoints of the unit square.
    #[test]
    fn saddle_gives_two_segments() {
        let xs = [0.0, 1.0];
        let ys = [0.0, 1.0];
        let segs = contour_segments(&xs, &ys, &[1.0, -1.0, -1.0, 1.0], 0.0);
        assert_eq!(segs.len(), 2);
        for s in &segs {
            for p in s {
                let on_edge_mid =
                    [(0.5, 0.0), (1.0, 0.5), (0.5, 1.0), (0.0, 0.5)].iter().any(|m| (p.0 - m.0).abs() + (p.1 - m.1).abs() < 1e-12);
                assert!(on_edge_mid, "{p:?}");
            }
        }
    }

    #[test]
    fn formats_by_extension() {
        assert_eq!(format_of("--plot", Path::new("a/map.PNG")), Ok(Format::Png));
        assert_eq!(format_of("--plot", Path::new("map.svg")), Ok(Format::Svg));
        let e = format_of("--plot", Path::new("map.jpg")).unwrap_err();
        assert!(e.contains("--plot map.jpg") && e.contains(".png or .svg"), "{e}");
        assert!(format_of("--plot", Path::new("map")).is_err());
    }

    /// Cell edges sit halfway between centres; the outer ones as far out.
    #[test]
    fn edges_between_centres() {
        assert_eq!(cell_edges(&[1.0, 2.0, 4.0]), vec![0.5, 1.5, 3.0, 5.0]);
    }

    /// The diverging scale is white at zero and saturates at the ends; the
    /// sequential one runs from viridis' first colour to its last.
    #[test]
    fn shading_ends() {
        assert_eq!(shade(Shading::Diverging, -2.0, 2.0, 0.0), RGBColor(255, 255, 255));
        assert_eq!(shade(Shading::Diverging, -2.0, 2.0, 2.0), RGBColor(178, 24, 43));
        assert_eq!(shade(Shading::Diverging, -2.0, 2.0, -5.0), RGBColor(33, 102, 172));
        assert_eq!(shade(Shading::Sequential, 1.0, 3.0, 1.0), ViridisRGB::get_color(0.0));
        assert_eq!(shade(Shading::Sequential, 1.0, 3.0, 3.0), ViridisRGB::get_color(1.0));
        assert_eq!(shade(Shading::Sequential, 1.0, 3.0, f64::NAN), WHITE);
    }
}
