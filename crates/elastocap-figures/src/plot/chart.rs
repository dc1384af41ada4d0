//! Charts: line and scatter plots in the style of the paper's figures, for use outside them
//! (the command line's `--plot` options draw with this).
//!
//! A [`Chart`] is a grid of [`Panel`]s (one or more columns, rows of chosen relative heights,
//! optionally with shared x or y axes, e.g. data and fit over the residuals); a panel has two
//! [`Axis`]es (linear or logarithmic, automatic or fixed range), [`Series`] (a line with a
//! [`LineStyle`] — solid, dashed, dotted —, [`Marker`]s, vertical error bars), horizontal or
//! vertical [`ReferenceLine`]s and a legend, placed where it covers the least data unless a
//! corner is given. The chart is drawn as an SVG document ([`Chart::svg`], DejaVu Sans, rich
//! text as in the [module docs](super)) and rendered to PNG with the embedded font
//! ([`Chart::png`], [`crate::PNG_WIDTH`] px wide, via [`crate::svg_to_png`]).
//!
//! Sizes are logical pixels; the default width is 960 (the PNG is then rendered at twice that).
//! Tick positions are automatic (1, 2, 2.5, 5 × 10ⁿ on linear axes, decades on logarithmic ones,
//! thinned until the labels do not overlap); the frame is ticked inward on all four sides.
//!
//! ```
//! use elastocap_figures::plot::{Axis, Chart, LineStyle, Marker, MarkerShape, Panel, Series};
//! use elastocap_figures::plot::{BLACK, GREY, RED};
//!
//! let sizes: Vec<f64> = (1..=40).map(|i| f64::from(i) * 5.0).collect(); // µm
//! let hertz: Vec<(f64, f64)> = sizes.iter().map(|&a| (a, 1e-4 * a.powi(3))).collect();
//! let data: Vec<(f64, f64)> = hertz.iter().step_by(4).map(|&(a, p)| (a, p * 1.05)).collect();
//! let residuals: Vec<(f64, f64)> = data.iter().map(|&(a, p)| (a, 1e-4 * a.powi(3) - p)).collect();
//! let chart = Chart::new()
//!     .title("Hertz contact")
//!     .row_weights(&[3.0, 1.0])
//!     .share_x()
//!     .panel(
//!         Panel::new(Axis::linear("contact radius $a$ (µm)"), Axis::linear("load $P$ (µN)"))
//!             .series(Series::line("Hertz", hertz, LineStyle::solid(RED, 2.0)))
//!             .series(
//!                 Series::scatter("data", data, Marker::open(MarkerShape::Circle, BLACK, 4.0))
//!                     .with_y_errors(vec![20.0; 10]),
//!             ),
//!     )
//!     .panel(
//!         Panel::new(Axis::linear("contact radius $a$ (µm)"), Axis::linear("model − data (µN)"))
//!             .hline(0.0, LineStyle::solid(GREY, 1.0), "")
//!             .series(Series::scatter(
//!                 "",
//!                 residuals,
//!                 Marker::filled(MarkerShape::Circle, BLACK, 3.5),
//!             )),
//!     );
//! let svg = chart.svg()?;
//! assert!(svg.contains("contact radius"));
//! let png = chart.png()?;
//! assert_eq!(&png[1..4], b"PNG");
//! # Ok::<(), anyhow::Error>(())
//! ```

use super::{
    auto_ticks, draw_svg, legend_at, legend_size, minus, power_of_ten, Anchor, Axes, AxisSpec,
    Canvas, Glyph, LineStyle, Marker, Scale, Tick, BLACK, LABEL_FONT, LEGEND_FONT, TICK_FONT,
};
use crate::text;
use anyhow::{bail, Result};

/// Linear or logarithmic axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AxisScale {
    /// Linear.
    Linear,
    /// Base-10 logarithmic (non-positive values are not drawn).
    Log,
}

/// One axis of a panel: a label (rich text), the scale and an optional fixed range.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The label, in rich text, with the unit (e.g. `"load $f$ (µN)"`); empty for none.
    pub label: String,
    /// Linear or logarithmic.
    pub scale: AxisScale,
    /// `(min, max)`; `None` for a range from the data (padded by 5 % on linear axes, 4 % of
    /// the decades on logarithmic ones).
    pub range: Option<(f64, f64)>,
}

impl Axis {
    /// A linear axis with an automatic range.
    pub fn linear(label: impl Into<String>) -> Self {
        Axis {
            label: label.into(),
            scale: AxisScale::Linear,
            range: None,
        }
    }
    /// A logarithmic axis with an automatic range.
    pub fn log(label: impl Into<String>) -> Self {
        Axis {
            label: label.into(),
            scale: AxisScale::Log,
            range: None,
        }
    }
    /// A fixed range.
    pub fn with_range(mut self, min: f64, max: f64) -> Self {
        self.range = Some((min, max));
        self
    }
}

/// A data series: points drawn as a line, as markers, or both, with optional vertical error
/// bars. Points with a non-finite coordinate (or non-positive on a log axis) are not drawn and
/// break the line.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// The legend entry (rich text); empty for none.
    pub label: String,
    /// The points `(x, y)`, in drawing order.
    pub points: Vec<(f64, f64)>,
    /// The line through the points, if any.
    pub line: Option<LineStyle>,
    /// The marker at each point, if any.
    pub marker: Option<Marker>,
    /// Symmetric vertical error bars `y ± e`, one per point (non-finite or zero: none).
    pub y_errors: Option<Vec<f64>>,
    /// Whether the series counts for automatic axis ranges (`false` for guides and
    /// asymptotes that should not stretch the axes; they are clipped to the frame).
    pub in_range: bool,
}

impl Series {
    /// A line.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>, style: LineStyle) -> Self {
        Series {
            label: label.into(),
            points,
            line: Some(style),
            marker: None,
            y_errors: None,
            in_range: true,
        }
    }
    /// Markers only.
    pub fn scatter(label: impl Into<String>, points: Vec<(f64, f64)>, marker: Marker) -> Self {
        Series {
            label: label.into(),
            points,
            line: None,
            marker: Some(marker),
            y_errors: None,
            in_range: true,
        }
    }
    /// Adds markers (to a line).
    pub fn with_marker(mut self, marker: Marker) -> Self {
        self.marker = Some(marker);
        self
    }
    /// Adds a line (through markers).
    pub fn with_line(mut self, style: LineStyle) -> Self {
        self.line = Some(style);
        self
    }
    /// Adds symmetric vertical error bars, one per point.
    pub fn with_y_errors(mut self, errors: Vec<f64>) -> Self {
        self.y_errors = Some(errors);
        self
    }
    /// Excludes the series from the automatic axis ranges (a guide or an asymptote).
    pub fn reference(mut self) -> Self {
        self.in_range = false;
        self
    }
}

/// A straight line across the whole frame, drawn under the data; its value counts for the
/// automatic range of its axis.
#[derive(Clone, Debug, PartialEq)]
pub enum ReferenceLine {
    /// `y = value`.
    Horizontal {
        /// The ordinate.
        y: f64,
        /// Line style.
        style: LineStyle,
        /// Legend entry (rich text); empty for none.
        label: String,
    },
    /// `x = value`.
    Vertical {
        /// The abscissa.
        x: f64,
        /// Line style.
        style: LineStyle,
        /// Legend entry (rich text); empty for none.
        label: String,
    },
}

/// Where the legend of a panel goes (inside the frame).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum LegendPosition {
    /// Where it covers the least data (reference lines count a quarter): a corner (upper
    /// right on a tie, then upper left, lower right, lower left), else the middle of a side or
    /// the centre.
    #[default]
    Auto,
    /// Upper left corner.
    UpperLeft,
    /// Upper right corner.
    UpperRight,
    /// Lower left corner.
    LowerLeft,
    /// Lower right corner.
    LowerRight,
    /// No legend.
    Hidden,
}

/// One plot frame: two axes, the series, reference lines, a legend and an optional tag such as
/// `"(a)"` above its upper left corner.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// The abscissa.
    pub x: Axis,
    /// The ordinate.
    pub y: Axis,
    /// The series, drawn in order (later ones on top).
    pub series: Vec<Series>,
    /// Reference lines, drawn under the series.
    pub reference_lines: Vec<ReferenceLine>,
    /// The legend's place (entries: the labelled reference lines, then the labelled series).
    pub legend: LegendPosition,
    /// A tag above the frame, e.g. `"(a)"` (rich text); empty for none.
    pub tag: String,
}

impl Panel {
    /// An empty panel with two axes.
    pub fn new(x: Axis, y: Axis) -> Self {
        Panel {
            x,
            y,
            series: Vec::new(),
            reference_lines: Vec::new(),
            legend: LegendPosition::Auto,
            tag: String::new(),
        }
    }
    /// Adds a series.
    pub fn series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }
    /// Adds a horizontal reference line `y = value` (label empty for no legend entry).
    pub fn hline(mut self, y: f64, style: LineStyle, label: impl Into<String>) -> Self {
        self.reference_lines.push(ReferenceLine::Horizontal {
            y,
            style,
            label: label.into(),
        });
        self
    }
    /// Adds a vertical reference line `x = value` (label empty for no legend entry).
    pub fn vline(mut self, x: f64, style: LineStyle, label: impl Into<String>) -> Self {
        self.reference_lines.push(ReferenceLine::Vertical {
            x,
            style,
            label: label.into(),
        });
        self
    }
    /// Sets the legend's place.
    pub fn legend(mut self, position: LegendPosition) -> Self {
        self.legend = position;
        self
    }
    /// Sets the tag above the frame.
    pub fn tag(mut self, tag: impl Into<String>) -> Self {
        self.tag = tag.into();
        self
    }
}

/// A chart: an optional title (rich text; `\n` separates lines) over a grid of panels, filled
/// row by row.
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    /// The title; empty for none.
    pub title: String,
    /// Width in logical px (default 960; the PNG of [`Chart::png`] is 1920 px wide).
    pub width: f64,
    /// Height in logical px; `None` for one from the width and the rows.
    pub height: Option<f64>,
    /// Number of columns of the grid (default 1).
    pub columns: usize,
    /// Relative heights of the rows (empty: all equal).
    pub row_weights: Vec<f64>,
    /// The panels of a column share the x range; only the bottom one labels its x axis.
    pub share_x: bool,
    /// The panels of a row share the y range; only the leftmost one labels its y axis.
    pub share_y: bool,
    /// The panels, row by row.
    pub panels: Vec<Panel>,
}

impl Default for Chart {
    fn default() -> Self {
        Chart {
            title: String::new(),
            width: 960.0,
            height: None,
            columns: 1,
            row_weights: Vec::new(),
            share_x: false,
            share_y: false,
            panels: Vec::new(),
        }
    }
}

/// Smallest and largest width or height accepted (logical px).
const SIZE_RANGE: (f64, f64) = (200.0, 10_000.0);
/// Title font size (logical px).
const TITLE_FONT: f64 = 18.0;

impl Chart {
    /// An empty chart, 960 px wide, one column.
    pub fn new() -> Self {
        Chart::default()
    }
    /// Sets the title.
    pub fn title(mut self, title: impl Into<String>) -> Self {
        self.title = title.into();
        self
    }
    /// Sets the width (logical px); the height follows from the rows.
    pub fn width(mut self, width: f64) -> Self {
        self.width = width;
        self
    }
    /// Sets width and height (logical px).
    pub fn size(mut self, width: f64, height: f64) -> Self {
        self.width = width;
        self.height = Some(height);
        self
    }
    /// Sets the number of columns.
    pub fn columns(mut self, columns: usize) -> Self {
        self.columns = columns;
        self
    }
    /// Sets the relative heights of the rows.
    pub fn row_weights(mut self, weights: &[f64]) -> Self {
        self.row_weights = weights.to_vec();
        self
    }
    /// Shares the x axis down each column.
    pub fn share_x(mut self) -> Self {
        self.share_x = true;
        self
    }
    /// Shares the y axis along each row.
    pub fn share_y(mut self) -> Self {
        self.share_y = true;
        self
    }
    /// Adds a panel.
    pub fn panel(mut self, panel: Panel) -> Self {
        self.panels.push(panel);
        self
    }

    /// The SVG document.
    ///
    /// # Errors
    /// No panels, zero columns, a size outside `[200, 10000]` px, row weights that are not
    /// one positive number per row, an invalid fixed range (not finite, `min ≥ max`, or
    /// `min ≤ 0` on a log axis), a series with neither line nor marker, or error bars whose
    /// number differs from the points'.
    pub fn svg(&self) -> Result<String> {
        let layout = self.layout()?;
        draw_svg(self.width, layout.height, |c| self.draw(c, &layout))
    }

    /// The PNG rendering of [`Chart::svg`], [`crate::PNG_WIDTH`] px wide.
    pub fn png(&self) -> Result<Vec<u8>> {
        self.png_with_width(crate::PNG_WIDTH)
    }

    /// The PNG rendering of [`Chart::svg`], `width` px wide.
    pub fn png_with_width(&self, width: u32) -> Result<Vec<u8>> {
        crate::svg_to_png(&self.svg()?, width)
    }

    /// The SVG document and its PNG rendering ([`crate::PNG_WIDTH`] px wide).
    pub fn svg_and_png(&self) -> Result<(String, Vec<u8>)> {
        let svg = self.svg()?;
        let png = crate::svg_to_png(&svg, crate::PNG_WIDTH)?;
        Ok((svg, png))
    }

    fn rows(&self) -> usize {
        self.panels.len().div_ceil(self.columns.max(1))
    }

    fn validate(&self) -> Result<()> {
        if self.panels.is_empty() {
            bail!("chart: no panels");
        }
        if self.columns == 0 {
            bail!("chart: columns must be at least 1");
        }
        let ok = |v: f64| v.is_finite() && (SIZE_RANGE.0..=SIZE_RANGE.1).contains(&v);
        if !ok(self.width) || self.height.is_some_and(|h| !ok(h)) {
            bail!(
                "chart: width {} / height {:?} must be in [{}, {}] px",
                self.width,
                self.height,
                SIZE_RANGE.0,
                SIZE_RANGE.1
            );
        }
        if !self.row_weights.is_empty()
            && (self.row_weights.len() != self.rows()
                || self
                    .row_weights
                    .iter()
                    .any(|w| !(w.is_finite() && *w > 0.0)))
        {
            bail!(
                "chart: row weights {:?} must be one positive number per row ({} rows)",
                self.row_weights,
                self.rows()
            );
        }
        for (i, p) in self.panels.iter().enumerate() {
            for (name, axis) in [("x", &p.x), ("y", &p.y)] {
                if let Some((lo, hi)) = axis.range {
                    if !(lo.is_finite() && hi.is_finite() && lo < hi)
                        || (axis.scale == AxisScale::Log && lo <= 0.0)
                    {
                        bail!(
                            "chart: panel {i}: invalid {name} range [{lo}, {hi}] (finite, min < \
                             max, min > 0 on a log axis)"
                        );
                    }
                }
            }
            for s in &p.series {
                if s.line.is_none() && s.marker.is_none() {
                    bail!(
                        "chart: panel {i}: series '{}' has neither a line nor a marker",
                        s.label
                    );
                }
                if let Some(e) = &s.y_errors {
                    if e.len() != s.points.len() {
                        bail!(
                            "chart: panel {i}: series '{}' has {} error bars for {} points",
                            s.label,
                            e.len(),
                            s.points.len()
                        );
                    }
                }
            }
        }
        Ok(())
    }

    fn title_lines(&self) -> Vec<&str> {
        if self.title.trim().is_empty() {
            Vec::new()
        } else {
            self.title.lines().collect()
        }
    }

    /// Title font size: shrunk (down to 11 px) until every line fits the width.
    fn title_font(&self) -> f64 {
        let widest = self
            .title_lines()
            .iter()
            .map(|l| text::width(l, 1.0))
            .fold(0.0, f64::max);
        if widest <= 0.0 {
            return TITLE_FONT;
        }
        TITLE_FONT.min((self.width - 24.0) / widest).max(11.0)
    }

    fn title_height(&self) -> f64 {
        let n = self.title_lines().len();
        if n == 0 {
            0.0
        } else {
            10.0 + n as f64 * self.title_font() * 1.3
        }
    }

    /// Axis ranges, margins, frames and ticks of every panel.
    fn layout(&self) -> Result<Layout> {
        self.validate()?;
        let cols = self.columns;
        let rows = self.rows();
        let scales = self.scales();
        let weights: Vec<f64> = if self.row_weights.is_empty() {
            vec![1.0; rows]
        } else {
            self.row_weights.clone()
        };
        let show_x =
            |i: usize| !self.share_x || i / cols == rows - 1 || i + cols >= self.panels.len();
        let show_y = |i: usize| !self.share_y || i % cols == 0;
        // first guess of the frame sizes, then two passes of margins from the ticks
        let mut frame_w = (self.width / cols as f64 - 120.0).max(60.0);
        let max_weight = weights.iter().fold(0.0, |a: f64, &b| a.max(b));
        let mut frame_h: Vec<f64> = weights.iter().map(|w| 320.0 * w / max_weight).collect();
        let mut height = self.height.unwrap_or(600.0);
        let mut specs: Vec<(AxisSpec, AxisSpec)> = Vec::new();
        let mut lefts: Vec<f64> = Vec::new();
        let mut rights: Vec<f64> = Vec::new();
        let mut tops: Vec<f64> = Vec::new();
        let mut bottoms: Vec<f64> = Vec::new();
        for _pass in 0..3 {
            specs = self
                .panels
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    let (xs, ys) = scales[i];
                    let mut x = AxisSpec {
                        scale: xs,
                        label: p.x.label.clone(),
                        ticks: fit_ticks(&xs, frame_w, true, TICK_FONT),
                    };
                    let mut y = AxisSpec {
                        scale: ys,
                        label: p.y.label.clone(),
                        ticks: fit_ticks(&ys, frame_h[i / cols], false, TICK_FONT),
                    };
                    if !show_x(i) {
                        x.label.clear();
                        x.ticks.iter_mut().for_each(|t| t.label = None);
                    }
                    if !show_y(i) {
                        y.label.clear();
                        y.ticks.iter_mut().for_each(|t| t.label = None);
                    }
                    (x, y)
                })
                .collect();
            lefts = vec![14.0; cols];
            rights = vec![18.0; cols];
            tops = vec![0.0; rows];
            bottoms = vec![10.0; rows];
            for (i, (x, y)) in specs.iter().enumerate() {
                let (r, col) = (i / cols, i % cols);
                let tick_w = y
                    .ticks
                    .iter()
                    .filter_map(|t| t.label.as_ref())
                    .map(|l| text::width(l, TICK_FONT))
                    .fold(0.0, f64::max);
                let mut left: f64 = 14.0;
                if tick_w > 0.0 {
                    left = 6.0 + tick_w + 12.0;
                }
                if !y.label.is_empty() {
                    left = 6.0 + tick_w + 0.55 * LABEL_FONT + 4.0 + 0.7 * LABEL_FONT + 10.0;
                }
                lefts[col] = lefts[col].max(left);
                // a tick label centred at the right end of the frame sticks out
                for t in &x.ticks {
                    if let (Some(l), Some(u)) = (&t.label, x.scale.unit(t.value)) {
                        let over = text::width(l, TICK_FONT) / 2.0 - (1.0 - u) * frame_w;
                        rights[col] = rights[col].max(over + 8.0);
                    }
                }
                let has_x_ticks = x.ticks.iter().any(|t| t.label.is_some());
                let mut bottom = if has_x_ticks {
                    TICK_FONT * 1.45 + 8.0 + 8.0
                } else {
                    8.0
                };
                if !x.label.is_empty() {
                    bottom = if has_x_ticks {
                        TICK_FONT * 1.45 + 8.0
                    } else {
                        6.0
                    } + LABEL_FONT * 1.3
                        + 10.0;
                }
                bottoms[r] = f64::max(bottoms[r], bottom);
                let first_row_extra = if r == 0 { self.title_height() } else { 0.0 };
                let top = if !self.panels[i].tag.is_empty() {
                    LABEL_FONT * 1.2 + 14.0
                } else if r == 0 {
                    if self.title_lines().is_empty() {
                        16.0
                    } else {
                        8.0
                    }
                } else if self.share_x {
                    10.0
                } else {
                    18.0
                };
                tops[r] = f64::max(tops[r], top + first_row_extra);
            }
            frame_w = ((self.width - lefts.iter().sum::<f64>() - rights.iter().sum::<f64>())
                / cols as f64)
                .max(40.0);
            let margins: f64 = tops.iter().sum::<f64>() + bottoms.iter().sum::<f64>();
            let total_w: f64 = weights.iter().sum();
            match self.height {
                Some(h) => {
                    let avail = (h - margins).max(40.0 * rows as f64);
                    for r in 0..rows {
                        frame_h[r] = avail * weights[r] / total_w;
                    }
                    height = h;
                }
                None => {
                    let unit = (frame_w * if cols == 1 { 0.6 } else { 0.8 }).clamp(180.0, 560.0);
                    for r in 0..rows {
                        frame_h[r] = unit * weights[r] / max_weight;
                    }
                    height = (margins + frame_h.iter().sum::<f64>()).min(SIZE_RANGE.1);
                }
            }
        }
        let mut rects = Vec::new();
        for i in 0..self.panels.len() {
            let (r, col) = (i / cols, i % cols);
            let left = (0..col)
                .map(|k| lefts[k] + frame_w + rights[k])
                .sum::<f64>()
                + lefts[col];
            let top = (0..r)
                .map(|k| tops[k] + frame_h[k] + bottoms[k])
                .sum::<f64>()
                + tops[r];
            rects.push((left, top, left + frame_w, top + frame_h[r]));
        }
        Ok(Layout {
            height,
            rects,
            specs,
        })
    }

    /// The axis scales of every panel: fixed ranges, else from the data (shared along columns
    /// or rows when asked).
    fn scales(&self) -> Vec<(Scale, Scale)> {
        let cols = self.columns;
        let extents: Vec<(Extent, Extent)> = self.panels.iter().map(data_extent).collect();
        let merge = |a: Extent, b: Extent| match (a, b) {
            (Some(a), Some(b)) => Some((a.0.min(b.0), a.1.max(b.1))),
            (a, None) => a,
            (None, b) => b,
        };
        self.panels
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let mut ex = extents[i].0;
                let mut ey = extents[i].1;
                if self.share_x {
                    for (j, e) in extents.iter().enumerate() {
                        if j % cols == i % cols && self.panels[j].x.scale == p.x.scale {
                            ex = merge(ex, e.0);
                        }
                    }
                }
                if self.share_y {
                    for (j, e) in extents.iter().enumerate() {
                        if j / cols == i / cols && self.panels[j].y.scale == p.y.scale {
                            ey = merge(ey, e.1);
                        }
                    }
                }
                // a fixed range of a panel sharing the axis applies to its partners
                let fixed_x = if self.share_x {
                    self.panels
                        .iter()
                        .enumerate()
                        .filter(|(j, _)| j % cols == i % cols)
                        .find_map(|(_, q)| q.x.range)
                } else {
                    p.x.range
                };
                let fixed_y = if self.share_y {
                    self.panels
                        .iter()
                        .enumerate()
                        .filter(|(j, _)| j / cols == i / cols)
                        .find_map(|(_, q)| q.y.range)
                } else {
                    p.y.range
                };
                (
                    scale_for(&p.x, fixed_x.or(p.x.range), ex),
                    scale_for(&p.y, fixed_y.or(p.y.range), ey),
                )
            })
            .collect()
    }

    fn draw(&self, c: &Canvas<'_>, layout: &Layout) -> Result<()> {
        let lines = self.title_lines();
        if !lines.is_empty() {
            let font = self.title_font();
            for (k, line) in lines.iter().enumerate() {
                c.text(
                    line,
                    (self.width / 2.0, 10.0 + k as f64 * font * 1.3),
                    font,
                    Anchor::CENTER_TOP,
                    false,
                    BLACK,
                )?;
            }
        }
        for (i, panel) in self.panels.iter().enumerate() {
            let (x, y) = layout.specs[i].clone();
            let mut axes = Axes::new(layout.rects[i], x, y);
            // a y label longer than its frame is set smaller (down to 11 px)
            let room = axes.bottom - axes.top + 16.0;
            let long = text::width(&axes.y.label, LABEL_FONT);
            if long > room {
                axes.y_label_font = Some((LABEL_FONT * room / long).max(11.0));
            }
            draw_panel(c, &axes, panel)?;
        }
        Ok(())
    }
}

/// The computed geometry of a chart.
struct Layout {
    height: f64,
    rects: Vec<(f64, f64, f64, f64)>,
    specs: Vec<(AxisSpec, AxisSpec)>,
}

/// The extent `(min, max)` of drawable values, if any.
type Extent = Option<(f64, f64)>;

/// Whether a value can be drawn on an axis of this kind.
fn drawable(v: f64, scale: AxisScale) -> bool {
    v.is_finite() && (scale == AxisScale::Linear || v > 0.0)
}

fn include(e: &mut Option<(f64, f64)>, v: f64) {
    *e = Some(match *e {
        Some((lo, hi)) => (lo.min(v), hi.max(v)),
        None => (v, v),
    });
}

/// The extent of the data of a panel in x and in y (series counted for the range, error bars,
/// reference lines).
fn data_extent(p: &Panel) -> (Extent, Extent) {
    let (mut ex, mut ey) = (None, None);
    for s in p.series.iter().filter(|s| s.in_range) {
        for (k, &(x, y)) in s.points.iter().enumerate() {
            if !(drawable(x, p.x.scale) && drawable(y, p.y.scale)) {
                continue;
            }
            include(&mut ex, x);
            include(&mut ey, y);
            if let Some(e) = s.y_errors.as_ref().map(|e| e[k]) {
                if e.is_finite() && e > 0.0 {
                    for v in [y - e, y + e] {
                        if drawable(v, p.y.scale) {
                            include(&mut ey, v);
                        }
                    }
                }
            }
        }
    }
    for r in &p.reference_lines {
        match r {
            ReferenceLine::Horizontal { y, .. } if drawable(*y, p.y.scale) => include(&mut ey, *y),
            ReferenceLine::Vertical { x, .. } if drawable(*x, p.x.scale) => include(&mut ex, *x),
            _ => {}
        }
    }
    (ex, ey)
}

/// The scale of an axis: the fixed range, else the padded data extent (a default range when
/// there is no data).
fn scale_for(axis: &Axis, fixed: Option<(f64, f64)>, extent: Option<(f64, f64)>) -> Scale {
    let log = axis.scale == AxisScale::Log;
    if let Some((lo, hi)) = fixed {
        return Scale {
            min: lo,
            max: hi,
            log,
        };
    }
    match (extent, log) {
        (None, false) => Scale::lin(0.0, 1.0),
        (None, true) => Scale::log(1.0, 10.0),
        (Some((lo, hi)), false) => {
            let span = if hi > lo {
                hi - lo
            } else if lo != 0.0 {
                0.2 * lo.abs()
            } else {
                1.0
            };
            let mid = 0.5 * (lo + hi);
            let (lo, hi) = if hi > lo {
                (lo, hi)
            } else {
                (mid - span / 2.0, mid + span / 2.0)
            };
            Scale::lin(lo - 0.05 * span, hi + 0.05 * span)
        }
        (Some((lo, hi)), true) => {
            let (a, b) = (lo.log10(), hi.log10());
            let span = if b > a { b - a } else { 1.0 };
            let (a, b) = if b > a { (a, b) } else { (a - 0.5, b + 0.5) };
            Scale::log(10f64.powf(a - 0.04 * span), 10f64.powf(b + 0.04 * span))
        }
    }
}

/// A tick label for a value on a logarithmic axis, as a decimal number.
fn decimal_label(v: f64) -> String {
    let decimals = (-(v.log10().floor()) as i32).max(0) as usize;
    minus(&format!("{v:.decimals$}"))
}

/// Whether the labelled ticks of an axis of `length` px overlap.
fn overlapping(scale: &Scale, ticks: &[Tick], length: f64, horizontal: bool, font: f64) -> bool {
    let mut labelled: Vec<(f64, f64)> = ticks
        .iter()
        .filter_map(|t| {
            let l = t.label.as_ref()?;
            let u = scale.unit(t.value)?;
            (-1e-9..=1.0 + 1e-9)
                .contains(&u)
                .then(|| (u * length, text::width(l, font)))
        })
        .collect();
    labelled.sort_by(|a, b| a.0.total_cmp(&b.0));
    labelled.windows(2).any(|w| {
        let gap = w[1].0 - w[0].0;
        if horizontal {
            gap < (w[0].1 + w[1].1) / 2.0 + 10.0
        } else {
            gap < font * 1.35
        }
    })
}

/// Ticks of an axis of `length` px whose labels do not overlap: on a linear axis automatic
/// ticks with fewer labels until they fit; on a log axis every decade labelled (as powers of
/// ten, or as decimals when all lie in 0.01 … 1000), thinned to every 2nd, 3rd, … decade, and
/// the 2 … 9 subdivisions labelled too when fewer than two decades are in range.
fn fit_ticks(scale: &Scale, length: f64, horizontal: bool, font: f64) -> Vec<Tick> {
    let per_label = if horizontal { 95.0 } else { 55.0 };
    if !scale.log {
        // the most labels that do not overlap, at least two if possible
        let target = ((length / per_label).round() as usize).clamp(2, 8);
        let candidates = (1..=target).rev().chain(target + 1..=10);
        let mut fallback = None;
        for t in candidates {
            let ticks = auto_ticks(scale, t);
            if overlapping(scale, &ticks, length, horizontal, font) {
                continue;
            }
            if ticks.iter().filter(|t| t.label.is_some()).count() >= 2 {
                return ticks;
            }
            fallback.get_or_insert(ticks);
        }
        return fallback.unwrap_or_else(|| auto_ticks(scale, 1));
    }
    let mut ticks = auto_ticks(scale, 5);
    let in_range = |v: f64| v >= scale.min * (1.0 - 1e-9) && v <= scale.max * (1.0 + 1e-9);
    let decades: Vec<i32> = ticks
        .iter()
        .filter(|t| t.major && in_range(t.value))
        .map(|t| t.value.log10().round() as i32)
        .collect();
    let plain = decades.iter().all(|n| (-2..=3).contains(n));
    let label = |v: f64| {
        let n = v.log10().round() as i32;
        if plain || (v / 10f64.powi(n) - 1.0).abs() > 1e-9 {
            decimal_label(v)
        } else {
            power_of_ten(n)
        }
    };
    if decades.len() >= 2 {
        for every in 1..=decades.len() as i32 {
            for t in ticks.iter_mut() {
                let n = t.value.log10().round() as i32;
                t.label = (t.major && n.rem_euclid(every) == 0).then(|| label(t.value));
            }
            if !overlapping(scale, &ticks, length, horizontal, font) {
                break;
            }
        }
    } else {
        // less than two decades: label the subdivisions too, then thin
        if ticks.iter().all(|t| t.major) {
            // auto_ticks omits subdivisions beyond 10 decades, which cannot happen here
            ticks.clear();
        }
        let lo = scale.min.log10().floor() as i32;
        let hi = scale.max.log10().ceil() as i32;
        let mut values = Vec::new();
        for n in lo..=hi {
            for m in 1..10 {
                let v = f64::from(m) * 10f64.powi(n);
                if in_range(v) {
                    values.push((v, m == 1));
                }
            }
        }
        for keep in [1usize, 2, 3, 5, 10] {
            ticks = values
                .iter()
                .enumerate()
                .map(|(k, &(v, major))| Tick {
                    value: v,
                    label: (k % keep == 0 || major && keep <= 3).then(|| label(v)),
                    major,
                })
                .collect();
            if !overlapping(scale, &ticks, length, horizontal, font) {
                break;
            }
        }
    }
    ticks
}

/// The legend entries of a panel.
fn legend_entries(panel: &Panel) -> Vec<(Glyph, String)> {
    let mut entries = Vec::new();
    for r in &panel.reference_lines {
        let (ReferenceLine::Horizontal { style, label, .. }
        | ReferenceLine::Vertical { style, label, .. }) = r;
        if !label.is_empty() {
            entries.push((Glyph::Line(*style), label.clone()));
        }
    }
    for s in &panel.series {
        if s.label.is_empty() {
            continue;
        }
        let glyph = match (s.line, s.marker) {
            (Some(l), Some(m)) => Glyph::LineMarker(l, m),
            (Some(l), None) => Glyph::Line(l),
            (None, Some(m)) => Glyph::Marker(m),
            (None, None) => continue,
        };
        entries.push((glyph, s.label.clone()));
    }
    entries
}

/// Canvas points that a legend should not cover, with weights (data 1, reference lines ¼).
fn obstacles(axes: &Axes, panel: &Panel) -> Vec<((f64, f64), f64)> {
    fn sample(out: &mut Vec<((f64, f64), f64)>, line: &[(f64, f64)], weight: f64) {
        for w in line.windows(2) {
            let d = (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1);
            let n = (d / 3.0).ceil().max(1.0) as usize;
            for k in 0..=n {
                let t = k as f64 / n as f64;
                out.push((
                    (
                        w[0].0 + t * (w[1].0 - w[0].0),
                        w[0].1 + t * (w[1].1 - w[0].1),
                    ),
                    weight,
                ));
            }
        }
    }
    let mut out = Vec::new();
    for line in reference_segments(axes, panel) {
        for l in axes.clip(&line.0) {
            sample(&mut out, &l, 0.25);
        }
    }
    for s in &panel.series {
        if s.line.is_some() {
            for l in axes.clip(&s.points) {
                sample(&mut out, &l, 1.0);
            }
        }
        if s.marker.is_some() || s.y_errors.is_some() {
            for (k, &p) in s.points.iter().enumerate() {
                let e = s.y_errors.as_ref().map_or(0.0, |e| e[k]);
                let e = if e.is_finite() { e } else { 0.0 };
                for q in [(p.0, p.1 - e), p, (p.0, p.1 + e)] {
                    if let Some(at) = axes.at(q) {
                        out.push((at, 2.0));
                    }
                }
            }
        }
    }
    out
}

/// The reference lines of a panel as data segments across the frame, with their styles.
fn reference_segments(axes: &Axes, panel: &Panel) -> Vec<(Vec<(f64, f64)>, LineStyle)> {
    let (xs, ys) = (&axes.x.scale, &axes.y.scale);
    panel
        .reference_lines
        .iter()
        .map(|r| match r {
            ReferenceLine::Horizontal { y, style, .. } => {
                (vec![(xs.min, *y), (xs.max, *y)], *style)
            }
            ReferenceLine::Vertical { x, style, .. } => (vec![(*x, ys.min), (*x, ys.max)], *style),
        })
        .collect()
}

/// Vertical error bars with caps.
fn error_bars(c: &Canvas<'_>, axes: &Axes, s: &Series, errors: &[f64]) -> Result<()> {
    let color = s
        .marker
        .map(|m| m.color)
        .or(s.line.map(|l| l.color))
        .unwrap_or(BLACK);
    let style = LineStyle::solid(color, 1.1);
    let cap = s.marker.map_or(4.0, |m| (0.9 * m.radius).max(3.0));
    let inside = |p: (f64, f64)| {
        p.0 >= axes.left - 1e-6
            && p.0 <= axes.right + 1e-6
            && p.1 >= axes.top - 1e-6
            && p.1 <= axes.bottom + 1e-6
    };
    for (&(x, y), &e) in s.points.iter().zip(errors) {
        if !(e.is_finite() && e > 0.0 && x.is_finite() && y.is_finite()) {
            continue;
        }
        let mut lower = y - e;
        if axes.y.scale.log && lower <= 0.0 {
            lower = axes.y.scale.min * 1e-6; // clipped at the bottom of the frame
        }
        axes.curve(c, &[(x, lower), (x, y + e)], &style)?;
        for end in [lower, y + e] {
            if let Some(p) = axes.at((x, end)).filter(|&p| inside(p)) {
                c.polyline(&[(p.0 - cap, p.1), (p.0 + cap, p.1)], &style)?;
            }
        }
    }
    Ok(())
}

fn draw_panel(c: &Canvas<'_>, axes: &Axes, panel: &Panel) -> Result<()> {
    for (line, style) in reference_segments(axes, panel) {
        axes.curve(c, &line, &style)?;
    }
    for s in &panel.series {
        if let Some(errors) = &s.y_errors {
            error_bars(c, axes, s, errors)?;
        }
        if let Some(style) = &s.line {
            axes.curve(c, &s.points, style)?;
        }
        if let Some(m) = &s.marker {
            axes.markers(c, &s.points, m)?;
        }
    }
    axes.frame(c)?;
    if !panel.tag.is_empty() {
        axes.tag(c, &panel.tag)?;
    }
    let entries = legend_entries(panel);
    if entries.is_empty() {
        return Ok(());
    }
    let pad = (12.0, 12.0);
    let (w, h) = legend_size(&entries, LEGEND_FONT);
    // candidate places: (horizontal, vertical) in 0 = left/top, 1 = centre, 2 = right/bottom
    let origin = |(i, j): (u8, u8)| {
        let x = match i {
            0 => axes.left + pad.0,
            1 => 0.5 * (axes.left + axes.right - w),
            _ => axes.right - pad.0 - w,
        };
        let y = match j {
            0 => axes.top + pad.1,
            1 => 0.5 * (axes.top + axes.bottom - h),
            _ => axes.bottom - pad.1 - h,
        };
        (x, y)
    };
    let place = match panel.legend {
        LegendPosition::Hidden => return Ok(()),
        LegendPosition::UpperLeft => (0, 0),
        LegendPosition::UpperRight => (2, 0),
        LegendPosition::LowerLeft => (0, 2),
        LegendPosition::LowerRight => (2, 2),
        LegendPosition::Auto => {
            let points = obstacles(axes, panel);
            let covered = |place: (u8, u8)| -> f64 {
                let (x0, y0) = origin(place);
                let (x1, y1) = (x0 + w, y0 + h);
                points
                    .iter()
                    .filter(|((x, y), _)| {
                        *x >= x0 - 4.0 && *x <= x1 + 4.0 && *y >= y0 - 4.0 && *y <= y1 + 4.0
                    })
                    .map(|(_, w)| w)
                    .sum()
            };
            // corners first, then the middles of the sides, then the centre
            let mut best = ((2, 0), f64::INFINITY);
            for place in [
                (2, 0),
                (0, 0),
                (2, 2),
                (0, 2),
                (2, 1),
                (0, 1),
                (1, 0),
                (1, 2),
                (1, 1),
            ] {
                let score = covered(place);
                if score < best.1 {
                    best = (place, score);
                }
            }
            best.0
        }
    };
    legend_at(c, &entries, origin(place), LEGEND_FONT)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(ticks: &[Tick]) -> Vec<String> {
        ticks.iter().filter_map(|t| t.label.clone()).collect()
    }

    #[test]
    fn log_tick_labels() {
        // decimals within 0.01 … 1000, powers of ten beyond, thinned when crowded
        let t = fit_ticks(&Scale::log(0.8, 400.0), 800.0, true, TICK_FONT);
        assert_eq!(labels(&t), vec!["1", "10", "100"]);
        let t = fit_ticks(&Scale::log(1e-4, 1e4), 800.0, true, TICK_FONT);
        assert_eq!(labels(&t).len(), 9);
        assert_eq!(labels(&t)[0], "10^{−4}");
        let t = fit_ticks(&Scale::log(1e-4, 1e4), 200.0, true, TICK_FONT);
        assert!(labels(&t).len() < 9, "{:?}", labels(&t));
        // less than a decade: the subdivisions are labelled
        let t = fit_ticks(&Scale::log(0.55, 1.1), 400.0, false, TICK_FONT);
        assert!(labels(&t).contains(&"0.6".to_string()), "{:?}", labels(&t));
        assert!(labels(&t).contains(&"1".to_string()));
    }

    #[test]
    fn linear_ticks_do_not_overlap() {
        let s = Scale::lin(-0.0012345, 0.0098765);
        let t = fit_ticks(&s, 240.0, true, TICK_FONT);
        assert!(!overlapping(&s, &t, 240.0, true, TICK_FONT));
        assert!(labels(&t).len() >= 2);
    }

    #[test]
    fn ranges() {
        let p = Panel::new(Axis::linear("x"), Axis::log("y"))
            .series(Series::line(
                "",
                vec![(0.0, 1.0), (1.0, 100.0), (2.0, -1.0), (f64::NAN, 5.0)],
                LineStyle::solid(BLACK, 1.0),
            ))
            .series(Series::line("", vec![(10.0, 1e-9)], LineStyle::solid(BLACK, 1.0)).reference())
            .hline(1000.0, LineStyle::solid(BLACK, 1.0), "");
        let (ex, ey) = data_extent(&p);
        assert_eq!(ex, Some((0.0, 1.0)));
        assert_eq!(ey, Some((1.0, 1000.0)));
        let s = scale_for(&p.y, None, ey);
        assert!((s.min.log10() + 0.12).abs() < 1e-12 && (s.max.log10() - 3.12).abs() < 1e-12);
        let s = scale_for(&p.x, None, Some((2.0, 2.0)));
        assert!(s.min < 2.0 && s.max > 2.0);
    }
}
