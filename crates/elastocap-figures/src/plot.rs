//! Plotting: a small public API for line and scatter charts in the style of the paper's figures
//! ([`Chart`], [`Panel`], [`Axis`], [`Series`]; see the [`chart`] module for an example), and
//! the drawing layer underneath it, which also draws the five figures.
//!
//! The drawing layer (crate-private) is a canvas on plotters' SVG backend in logical pixels
//! (drawn at `SUPERSAMPLE` = 4 times the resolution, since plotters rounds coordinates to
//! integers), and axes of our own: linear or logarithmic scales, clipping in data space, inward
//! ticks on all four sides, rich-text tick and axis labels, legends and inset frames.
//!
//! Text in labels, titles and legends is *rich text*: `$…$` toggles italics (for symbols),
//! `^{…}` is a superscript, `_{…}` a subscript (not nested); everything else is literal Unicode
//! (Greek letters, `µ`, `−`, …, all in the embedded DejaVu Sans). Example:
//! `"load $f$ (µN)"`, `"$f$_{c}/|$f$_{JKR}|"`.

pub mod chart;

pub use chart::{Axis, AxisScale, Chart, LegendPosition, Panel, ReferenceLine, Series};

use crate::text::{self, RICH, SVG_FAMILY};
use anyhow::{anyhow, Result};
use plotters::coord::Shift;
use plotters::element::{Circle, DashedPathElement, PathElement, Polygon, Text};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Internal units per logical pixel of the SVG (plotters works in integer coordinates).
pub(crate) const SUPERSAMPLE: f64 = 4.0;

/// Tick-label font size (logical px).
pub const TICK_FONT: f64 = 15.0;
/// Axis-label font size (logical px).
pub const LABEL_FONT: f64 = 17.0;
/// Legend font size (logical px).
pub const LEGEND_FONT: f64 = 14.0;

/// An opaque colour, `(red, green, blue)`.
pub type Rgb = (u8, u8, u8);

/// Black.
pub const BLACK: Rgb = (0, 0, 0);
/// Mid grey (reference lines, asymptotes).
pub const GREY: Rgb = (140, 140, 140);
/// Red.
pub const RED: Rgb = (214, 39, 40);
/// Blue.
pub const BLUE: Rgb = (31, 90, 200);
/// Orange.
pub const ORANGE: Rgb = (230, 120, 0);
/// Green.
pub const GREEN: Rgb = (30, 140, 60);

/// Five colours from the viridis map (dark to light, the lightest cut off to stay readable),
/// one per value of S in Figs. 3 and 4; a sequence for ordered families of curves.
pub const SEQUENCE: [Rgb; 5] = [
    (68, 1, 84),
    (59, 82, 139),
    (33, 145, 140),
    (53, 183, 121),
    (170, 200, 40),
];

/// Dash pattern of a line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Dash {
    /// A continuous line.
    Solid,
    /// Dashes of `on` px separated by `off` px (scaled with the line width).
    Dashed {
        /// Length of a dash (logical px at width 1.5).
        on: f64,
        /// Length of a gap (logical px at width 1.5).
        off: f64,
    },
    /// Round dots every `spacing` px (scaled with the line width).
    Dotted {
        /// Distance between dots (logical px at width 1.5).
        spacing: f64,
    },
}

/// How a curve is stroked: colour, width (logical px) and dash pattern.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineStyle {
    /// Colour.
    pub color: Rgb,
    /// Width in logical px (the PNG is rendered at twice the logical size).
    pub width: f64,
    /// Dash pattern.
    pub dash: Dash,
}

impl LineStyle {
    /// A solid line.
    pub const fn solid(color: Rgb, width: f64) -> Self {
        LineStyle {
            color,
            width,
            dash: Dash::Solid,
        }
    }
    /// A dashed line (dashes 7 px, gaps 4.5 px at width 1.5).
    pub const fn dashed(color: Rgb, width: f64) -> Self {
        LineStyle {
            color,
            width,
            dash: Dash::Dashed { on: 7.0, off: 4.5 },
        }
    }
    /// A dotted line (round dots every 4.2 px at width 1.5).
    pub const fn dotted(color: Rgb, width: f64) -> Self {
        LineStyle {
            color,
            width,
            dash: Dash::Dotted { spacing: 4.2 },
        }
    }
}

/// The shape of a point marker.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkerShape {
    /// A circle of the marker's radius.
    Circle,
    /// A square of about the same area as the circle.
    Square,
    /// A square standing on a corner.
    Diamond,
    /// A triangle pointing up.
    Triangle,
}

/// A point marker: shape, colour, size, and filled or open (an open marker has a white
/// interior, so that lines do not show through).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Marker {
    /// Shape.
    pub shape: MarkerShape,
    /// Colour (fill, or outline of an open marker).
    pub color: Rgb,
    /// Radius in logical px.
    pub radius: f64,
    /// Filled, or an outline.
    pub filled: bool,
}

impl Marker {
    /// A filled marker.
    pub const fn filled(shape: MarkerShape, color: Rgb, radius: f64) -> Self {
        Marker {
            shape,
            color,
            radius,
            filled: true,
        }
    }
    /// An open marker (outline on white).
    pub const fn open(shape: MarkerShape, color: Rgb, radius: f64) -> Self {
        Marker {
            shape,
            color,
            radius,
            filled: false,
        }
    }
}

/// What a legend entry shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Glyph {
    Line(LineStyle),
    Marker(Marker),
    /// A line with a marker in its middle.
    LineMarker(LineStyle, Marker),
    Patch(Rgb),
}

fn rgba(c: Rgb, alpha: f64) -> RGBAColor {
    RGBColor(c.0, c.1, c.2).mix(alpha)
}

fn px(v: f64) -> i32 {
    (v * SUPERSAMPLE).round() as i32
}

fn pt(p: (f64, f64)) -> (i32, i32) {
    (px(p.0), px(p.1))
}

/// Where a text is anchored.
#[derive(Clone, Copy)]
pub(crate) struct Anchor(pub HPos, pub VPos);

impl Anchor {
    pub const CENTER_TOP: Anchor = Anchor(HPos::Center, VPos::Top);
    pub const CENTER: Anchor = Anchor(HPos::Center, VPos::Center);
    pub const RIGHT_CENTER: Anchor = Anchor(HPos::Right, VPos::Center);
    pub const LEFT_CENTER: Anchor = Anchor(HPos::Left, VPos::Center);
    pub const LEFT_BOTTOM: Anchor = Anchor(HPos::Left, VPos::Bottom);
}

/// A drawing surface in logical pixels.
pub(crate) struct Canvas<'a> {
    root: DrawingArea<SVGBackend<'a>, Shift>,
}

/// Draws a figure of `width × height` logical px and returns the SVG document (rich text
/// expanded, displayed size set to the logical size).
pub(crate) fn draw_svg(
    width: f64,
    height: f64,
    draw: impl FnOnce(&Canvas<'_>) -> Result<()>,
) -> Result<String> {
    let mut buffer = String::new();
    {
        let size = (px(width) as u32, px(height) as u32);
        let root = SVGBackend::with_string(&mut buffer, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
        let canvas = Canvas { root };
        draw(&canvas)?;
        canvas.root.present().map_err(|e| anyhow!("{e}"))?;
    }
    let header = format!(
        "<svg width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\"",
        px(width),
        px(height),
        px(width),
        px(height)
    );
    let logical = format!(
        "<svg width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {} {}\" \
         stroke-linejoin=\"round\" font-family=\"{SVG_FAMILY}\"",
        px(width),
        px(height)
    );
    if !buffer.contains(&header) {
        return Err(anyhow!("unexpected SVG header from plotters"));
    }
    let svg = buffer.replacen(&header, &logical, 1);
    Ok(text::expand_rich_text(&svg))
}

impl Canvas<'_> {
    /// A polyline with a line style.
    pub fn polyline(&self, points: &[(f64, f64)], style: &LineStyle) -> Result<()> {
        if points.len() < 2 {
            return Ok(());
        }
        let coords: Vec<(i32, i32)> = points.iter().map(|&p| pt(p)).collect();
        let shape = ShapeStyle {
            color: rgba(style.color, 1.0),
            filled: false,
            stroke_width: px(style.width).max(1) as u32,
        };
        let result = match style.dash {
            Dash::Solid => self.root.draw(&PathElement::new(coords, shape)),
            Dash::Dashed { on, off } => {
                let scale = style.width.max(1.0) / 1.5;
                self.root.draw(&DashedPathElement::new(
                    coords,
                    px(on * scale),
                    px(off * scale),
                    shape,
                ))
            }
            Dash::Dotted { spacing } => {
                return self.dots(points, spacing * style.width.max(1.0) / 1.5, style);
            }
        };
        result.map_err(|e| anyhow!("{e}"))
    }

    /// Round dots every `spacing` px along a polyline.
    fn dots(&self, points: &[(f64, f64)], spacing: f64, style: &LineStyle) -> Result<()> {
        let radius = (0.62 * style.width).max(0.6);
        let mut carry = 0.0; // distance from the last dot
        let mut first = true;
        for w in points.windows(2) {
            let (a, b) = (w[0], w[1]);
            let d = (b.0 - a.0).hypot(b.1 - a.1);
            if first {
                self.dot(a, radius, style.color)?;
                first = false;
            }
            let mut s = spacing - carry;
            while s <= d {
                let t = s / d;
                self.dot(
                    (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)),
                    radius,
                    style.color,
                )?;
                s += spacing;
            }
            carry = d - (s - spacing);
        }
        Ok(())
    }

    fn dot(&self, c: (f64, f64), radius: f64, color: Rgb) -> Result<()> {
        self.root
            .draw(&Circle::new(
                pt(c),
                px(radius).max(1) as u32,
                ShapeStyle {
                    color: rgba(color, 1.0),
                    filled: true,
                    stroke_width: 0,
                },
            ))
            .map_err(|e| anyhow!("{e}"))
    }

    /// A marker at a point.
    pub fn marker(&self, c: (f64, f64), m: &Marker) -> Result<()> {
        if m.shape != MarkerShape::Circle {
            return self.polygon_marker(c, m);
        }
        let style = if m.filled {
            ShapeStyle {
                color: rgba(m.color, 1.0),
                filled: true,
                stroke_width: 0,
            }
        } else {
            ShapeStyle {
                color: rgba(m.color, 1.0),
                filled: false,
                stroke_width: px(1.3) as u32,
            }
        };
        if !m.filled {
            // a white disc under open markers, so that lines do not show through
            self.root
                .draw(&Circle::new(
                    pt(c),
                    px(m.radius) as u32,
                    ShapeStyle {
                        color: rgba((255, 255, 255), 1.0),
                        filled: true,
                        stroke_width: 0,
                    },
                ))
                .map_err(|e| anyhow!("{e}"))?;
        }
        self.root
            .draw(&Circle::new(pt(c), px(m.radius) as u32, style))
            .map_err(|e| anyhow!("{e}"))
    }

    /// Square, diamond and triangle markers: a polygon, filled or outlined on white.
    fn polygon_marker(&self, c: (f64, f64), m: &Marker) -> Result<()> {
        let r = m.radius;
        let vertices: Vec<(f64, f64)> = match m.shape {
            MarkerShape::Square => {
                let a = 0.886 * r; // same area as the circle
                vec![(-a, -a), (a, -a), (a, a), (-a, a)]
            }
            MarkerShape::Diamond => {
                let a = 1.2 * r;
                vec![(0.0, -a), (a, 0.0), (0.0, a), (-a, 0.0)]
            }
            MarkerShape::Triangle => {
                let a = 1.3 * r;
                let h = a * 3f64.sqrt() / 2.0;
                vec![(0.0, -a), (h, a / 2.0), (-h, a / 2.0)]
            }
            MarkerShape::Circle => unreachable!("circles are drawn by `marker`"),
        };
        let pts: Vec<(f64, f64)> = vertices.iter().map(|v| (c.0 + v.0, c.1 + v.1)).collect();
        if m.filled {
            self.polygon(&pts, m.color, 1.0)
        } else {
            self.polygon(&pts, (255, 255, 255), 1.0)?;
            let mut closed = pts.clone();
            closed.push(pts[0]);
            self.polyline(&closed, &LineStyle::solid(m.color, 1.3))
        }
    }

    /// A filled polygon.
    pub fn polygon(&self, points: &[(f64, f64)], color: Rgb, alpha: f64) -> Result<()> {
        if points.len() < 3 {
            return Ok(());
        }
        let coords: Vec<(i32, i32)> = points.iter().map(|&p| pt(p)).collect();
        self.root
            .draw(&Polygon::new(coords, rgba(color, alpha).filled()))
            .map_err(|e| anyhow!("{e}"))
    }

    /// A filled rectangle.
    pub fn fill_rect(&self, x0: f64, y0: f64, x1: f64, y1: f64, color: Rgb) -> Result<()> {
        self.polygon(&[(x0, y0), (x1, y0), (x1, y1), (x0, y1)], color, 1.0)
    }

    /// The outline of a rectangle.
    pub fn stroke_rect(&self, x0: f64, y0: f64, x1: f64, y1: f64, style: &LineStyle) -> Result<()> {
        self.polyline(&[(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)], style)
    }

    /// Rich text (see [`crate::text`]) at a point.
    pub fn text(
        &self,
        markup: &str,
        at: (f64, f64),
        size: f64,
        anchor: Anchor,
        rotate: bool,
        color: Rgb,
    ) -> Result<()> {
        // plotters writes font-size = size/1.24 (in internal units)
        let font = FontDesc::new(
            FontFamily::Name(SVG_FAMILY),
            size * SUPERSAMPLE * 1.24,
            FontStyle::Normal,
        );
        let rgb = RGBColor(color.0, color.1, color.2);
        let mut style = TextStyle::from(font)
            .color(&rgb)
            .pos(Pos::new(anchor.0, anchor.1));
        if rotate {
            style = style.transform(FontTransform::Rotate270);
        }
        self.root
            .draw(&Text::new(format!("{RICH}{markup}"), pt(at), style))
            .map_err(|e| anyhow!("{e}"))
    }
}

/// A linear or logarithmic scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Scale {
    pub min: f64,
    pub max: f64,
    pub log: bool,
}

impl Scale {
    pub const fn lin(min: f64, max: f64) -> Self {
        Scale {
            min,
            max,
            log: false,
        }
    }
    pub const fn log(min: f64, max: f64) -> Self {
        Scale {
            min,
            max,
            log: true,
        }
    }
    /// Position in `[0, 1]` (outside for values out of range), `None` if not representable.
    pub fn unit(&self, v: f64) -> Option<f64> {
        if !v.is_finite() {
            return None;
        }
        if self.log {
            if v <= 0.0 {
                return None;
            }
            Some((v.log10() - self.min.log10()) / (self.max.log10() - self.min.log10()))
        } else {
            Some((v - self.min) / (self.max - self.min))
        }
    }
}

/// A tick mark, with an optional label.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Tick {
    pub value: f64,
    pub label: Option<String>,
    pub major: bool,
}

/// `10^{n}` with a proper minus sign.
pub(crate) fn power_of_ten(n: i32) -> String {
    format!("10^{{{}}}", minus(&n.to_string()))
}

/// Replaces ASCII hyphens used as minus signs by U+2212.
pub(crate) fn minus(s: &str) -> String {
    s.replace('-', "−")
}

/// Automatic ticks: every decade on a log scale (labelled every `label_every` decades), minor
/// ticks at 2…9 when there are at most 10 decades; on a linear scale about `target` labelled
/// ticks at 1, 2, 2.5 or 5 × 10ⁿ with minor subdivisions.
pub(crate) fn auto_ticks(scale: &Scale, target: usize) -> Vec<Tick> {
    let mut ticks = Vec::new();
    if scale.log {
        let lo = scale.min.log10();
        let hi = scale.max.log10();
        let decades = (hi - lo).round() as i32;
        let every = if decades > 14 {
            3
        } else if decades > 8 {
            2
        } else {
            1
        };
        let first = (lo - 1e-9).ceil() as i32;
        let last = (hi + 1e-9).floor() as i32;
        for n in (first - 1)..=last {
            let v = 10f64.powi(n);
            if n >= first {
                ticks.push(Tick {
                    value: v,
                    label: (n.rem_euclid(every) == 0).then(|| power_of_ten(n)),
                    major: true,
                });
            }
            if decades <= 10 {
                for m in 2..10 {
                    let w = v * f64::from(m);
                    if w >= scale.min * (1.0 - 1e-12) && w <= scale.max * (1.0 + 1e-12) {
                        ticks.push(Tick {
                            value: w,
                            label: None,
                            major: false,
                        });
                    }
                }
            }
        }
    } else {
        let span = scale.max - scale.min;
        let raw = span / target.max(1) as f64;
        let mag = 10f64.powf(raw.log10().floor());
        let (step, minor) = [(1.0, 5.0), (2.0, 4.0), (2.5, 5.0), (5.0, 5.0), (10.0, 5.0)]
            .into_iter()
            .map(|(m, sub)| (m * mag, sub))
            .find(|(s, _)| *s >= raw * 0.999)
            .unwrap_or((10.0 * mag, 5.0));
        // 2.5 × 10ⁿ needs one more decimal than 10ⁿ (0.25, 2.5), none from 25 on
        let decimals = (-(step.log10().floor()) as i32
            + i32::from((step / 10f64.powf(step.log10().floor()) - 2.5).abs() < 1e-9))
        .max(0) as usize;
        let minor_step = step / minor;
        let first = (scale.min / minor_step - 1e-9).ceil() as i64;
        let last = (scale.max / minor_step + 1e-9).floor() as i64;
        for k in first..=last {
            let v = k as f64 * minor_step;
            let major = ((v / step) - (v / step).round()).abs() < 1e-6;
            let v = if v.abs() < 1e-12 * span { 0.0 } else { v };
            ticks.push(Tick {
                value: v,
                label: major.then(|| minus(&format!("{v:.decimals$}"))),
                major,
            });
        }
    }
    ticks
}

/// One axis: scale, label and ticks.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct AxisSpec {
    pub scale: Scale,
    pub label: String,
    pub ticks: Vec<Tick>,
}

impl AxisSpec {
    /// An axis with automatic ticks.
    pub fn new(scale: Scale, label: &str) -> Self {
        AxisSpec {
            scale,
            label: label.to_string(),
            ticks: auto_ticks(&scale, 5),
        }
    }
    /// Automatic ticks aiming at `target` labels (linear scales).
    pub fn with_target(mut self, target: usize) -> Self {
        self.ticks = auto_ticks(&self.scale, target);
        self
    }
}

/// A corner of an axes box, for legends and labels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Corner {
    UpperLeft,
    UpperRight,
    LowerRight,
}

/// A plot frame at a rectangle of the canvas (logical px) with two axes.
#[derive(Clone, Debug)]
pub(crate) struct Axes {
    pub left: f64,
    pub top: f64,
    pub right: f64,
    pub bottom: f64,
    pub x: AxisSpec,
    pub y: AxisSpec,
    /// Font sizes of tick labels and axis labels (smaller in insets).
    pub tick_font: f64,
    pub label_font: f64,
    /// Font size of the y label if not `label_font` (a long label on a short frame).
    pub y_label_font: Option<f64>,
}

impl Axes {
    /// Axes filling `(left, top)–(right, bottom)`.
    pub fn new(rect: (f64, f64, f64, f64), x: AxisSpec, y: AxisSpec) -> Self {
        Axes {
            left: rect.0,
            top: rect.1,
            right: rect.2,
            bottom: rect.3,
            x,
            y,
            tick_font: TICK_FONT,
            label_font: LABEL_FONT,
            y_label_font: None,
        }
    }

    /// Smaller fonts, for insets.
    pub fn inset_fonts(mut self) -> Self {
        self.tick_font = 13.0;
        self.label_font = 14.0;
        self
    }

    /// Unit coordinates of a data point, `None` if not representable (log of ≤ 0, NaN).
    fn unit(&self, p: (f64, f64)) -> Option<(f64, f64)> {
        Some((self.x.scale.unit(p.0)?, self.y.scale.unit(p.1)?))
    }

    fn to_canvas(&self, u: (f64, f64)) -> (f64, f64) {
        (
            self.left + u.0 * (self.right - self.left),
            self.bottom - u.1 * (self.bottom - self.top),
        )
    }

    /// Canvas position of a data point (not clipped).
    pub fn at(&self, p: (f64, f64)) -> Option<(f64, f64)> {
        self.unit(p).map(|u| self.to_canvas(u))
    }

    /// The data curve clipped to the frame, as canvas polylines.
    pub fn clip(&self, points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
        let mut lines: Vec<Vec<(f64, f64)>> = Vec::new();
        let mut current: Vec<(f64, f64)> = Vec::new();
        let mut prev: Option<(f64, f64)> = None;
        for &p in points {
            let u = self.unit(p);
            match (prev, u) {
                (Some(a), Some(b)) => {
                    if let Some((c0, c1, cut0, cut1)) = clip_segment(a, b) {
                        if cut0 || current.is_empty() {
                            if current.len() > 1 {
                                lines.push(std::mem::take(&mut current));
                            }
                            current.clear();
                            current.push(self.to_canvas(c0));
                        }
                        current.push(self.to_canvas(c1));
                        if cut1 {
                            lines.push(std::mem::take(&mut current));
                        }
                    } else if current.len() > 1 {
                        lines.push(std::mem::take(&mut current));
                    } else {
                        current.clear();
                    }
                }
                _ => {
                    if current.len() > 1 {
                        lines.push(std::mem::take(&mut current));
                    }
                    current.clear();
                }
            }
            prev = u;
        }
        if current.len() > 1 {
            lines.push(current);
        }
        lines
    }

    /// Draws a data curve, clipped to the frame.
    pub fn curve(&self, c: &Canvas<'_>, points: &[(f64, f64)], style: &LineStyle) -> Result<()> {
        for line in self.clip(points) {
            c.polyline(&line, style)?;
        }
        Ok(())
    }

    /// Draws markers at data points inside the frame.
    pub fn markers(&self, c: &Canvas<'_>, points: &[(f64, f64)], m: &Marker) -> Result<()> {
        for &p in points {
            if let Some(u) = self.unit(p) {
                if (-1e-9..=1.0 + 1e-9).contains(&u.0) && (-1e-9..=1.0 + 1e-9).contains(&u.1) {
                    c.marker(self.to_canvas(u), m)?;
                }
            }
        }
        Ok(())
    }

    /// Fills a polygon given in data coordinates whose vertices are clamped to the frame (exact
    /// for regions bounded by the frame and curves that stay inside it horizontally).
    pub fn fill(
        &self,
        c: &Canvas<'_>,
        points: &[(f64, f64)],
        color: Rgb,
        alpha: f64,
    ) -> Result<()> {
        let pts: Vec<(f64, f64)> = points
            .iter()
            .filter_map(|&p| self.unit(p))
            .map(|(u, v)| self.to_canvas((u.clamp(0.0, 1.0), v.clamp(0.0, 1.0))))
            .collect();
        c.polygon(&pts, color, alpha)
    }

    /// A white background under the frame (for insets), extended by `pad` px on every side
    /// and by the room of the tick labels on the left and the bottom.
    pub fn clear_background(&self, c: &Canvas<'_>, pad: (f64, f64, f64, f64)) -> Result<()> {
        c.fill_rect(
            self.left - pad.0,
            self.top - pad.1,
            self.right + pad.2,
            self.bottom + pad.3,
            (255, 255, 255),
        )
    }

    /// Frame, ticks on all four sides (inward), tick labels left and below, axis labels.
    pub fn frame(&self, c: &Canvas<'_>) -> Result<()> {
        let frame = LineStyle::solid(BLACK, 1.1);
        let tick = LineStyle::solid(BLACK, 0.9);
        let (major, minor) = (6.5, 3.5);
        let mut ylabel_width: f64 = 0.0;
        for t in &self.x.ticks {
            let Some(u) = self.x.scale.unit(t.value) else {
                continue;
            };
            if !(-1e-9..=1.0 + 1e-9).contains(&u) {
                continue;
            }
            let x = self.left + u * (self.right - self.left);
            let len = if t.major { major } else { minor };
            c.polyline(&[(x, self.bottom), (x, self.bottom - len)], &tick)?;
            c.polyline(&[(x, self.top), (x, self.top + len)], &tick)?;
            if let Some(label) = &t.label {
                c.text(
                    label,
                    (x, self.bottom + 5.0),
                    self.tick_font,
                    Anchor::CENTER_TOP,
                    false,
                    BLACK,
                )?;
            }
        }
        for t in &self.y.ticks {
            let Some(u) = self.y.scale.unit(t.value) else {
                continue;
            };
            if !(-1e-9..=1.0 + 1e-9).contains(&u) {
                continue;
            }
            let y = self.bottom - u * (self.bottom - self.top);
            let len = if t.major { major } else { minor };
            c.polyline(&[(self.left, y), (self.left + len, y)], &tick)?;
            c.polyline(&[(self.right, y), (self.right - len, y)], &tick)?;
            if let Some(label) = &t.label {
                ylabel_width = ylabel_width.max(text::width(label, self.tick_font));
                c.text(
                    label,
                    (self.left - 6.0, y + 0.5),
                    self.tick_font,
                    Anchor::RIGHT_CENTER,
                    false,
                    BLACK,
                )?;
            }
        }
        c.stroke_rect(self.left, self.top, self.right, self.bottom, &frame)?;
        let has_x_labels = self.x.ticks.iter().any(|t| t.label.is_some());
        let x_offset = if has_x_labels {
            self.tick_font * 1.45 + 8.0
        } else {
            6.0
        };
        if !self.x.label.is_empty() {
            c.text(
                &self.x.label,
                ((self.left + self.right) / 2.0, self.bottom + x_offset),
                self.label_font,
                Anchor::CENTER_TOP,
                false,
                BLACK,
            )?;
        }
        if !self.y.label.is_empty() {
            let font = self.y_label_font.unwrap_or(self.label_font);
            c.text(
                &self.y.label,
                (
                    self.left - 6.0 - ylabel_width - 0.55 * font - 4.0,
                    (self.top + self.bottom) / 2.0,
                ),
                font,
                Anchor::CENTER,
                true,
                BLACK,
            )?;
        }
        Ok(())
    }

    /// A legend box in a corner of the frame (inset by `pad` px from the frame).
    pub fn legend(
        &self,
        c: &Canvas<'_>,
        entries: &[(Glyph, String)],
        corner: Corner,
        pad: (f64, f64),
        font: f64,
    ) -> Result<(f64, f64, f64, f64)> {
        let (x0, y0, x1, y1) = self.legend_box(entries, corner, pad, font);
        legend_at(c, entries, (x0, y0), font)?;
        Ok((x0, y0, x1, y1))
    }

    /// Where [`Axes::legend`] puts its box, `(x0, y0, x1, y1)`.
    pub fn legend_box(
        &self,
        entries: &[(Glyph, String)],
        corner: Corner,
        pad: (f64, f64),
        font: f64,
    ) -> (f64, f64, f64, f64) {
        let (w, h) = legend_size(entries, font);
        let (x0, y0) = match corner {
            Corner::UpperLeft => (self.left + pad.0, self.top + pad.1),
            Corner::UpperRight => (self.right - pad.0 - w, self.top + pad.1),
            Corner::LowerRight => (self.right - pad.0 - w, self.bottom - pad.1 - h),
        };
        (x0, y0, x0 + w, y0 + h)
    }

    /// A panel tag such as "(a)" above the upper left corner of the frame.
    pub fn tag(&self, c: &Canvas<'_>, tag: &str) -> Result<()> {
        c.text(
            tag,
            (self.left, self.top - 8.0),
            LABEL_FONT,
            Anchor::LEFT_BOTTOM,
            false,
            BLACK,
        )
    }
}

/// Row height, sample length and inner padding of a legend at font size `font`.
fn legend_metrics(font: f64) -> (f64, f64, f64) {
    (font * 1.55, 34.0, 8.0)
}

/// Width and height of a legend box.
pub(crate) fn legend_size(entries: &[(Glyph, String)], font: f64) -> (f64, f64) {
    let (row, sample, inner) = legend_metrics(font);
    let text_w = entries
        .iter()
        .map(|(_, l)| text::width(l, font))
        .fold(0.0, f64::max);
    let w = inner + sample + 8.0 + text_w + inner;
    let h = inner * 0.6 + row * entries.len() as f64 + inner * 0.6;
    (w, h)
}

/// Draws a legend box with its upper left corner at `at`.
pub(crate) fn legend_at(
    c: &Canvas<'_>,
    entries: &[(Glyph, String)],
    at: (f64, f64),
    font: f64,
) -> Result<()> {
    let (row, sample, inner) = legend_metrics(font);
    let (w, h) = legend_size(entries, font);
    let (x0, y0) = at;
    c.fill_rect(x0, y0, x0 + w, y0 + h, (255, 255, 255))?;
    c.stroke_rect(
        x0,
        y0,
        x0 + w,
        y0 + h,
        &LineStyle::solid((190, 190, 190), 0.8),
    )?;
    for (i, (glyph, label)) in entries.iter().enumerate() {
        let y = y0 + inner * 0.6 + row * (i as f64 + 0.5);
        let (sx0, sx1) = (x0 + inner, x0 + inner + sample);
        match glyph {
            Glyph::Line(style) => c.polyline(&[(sx0, y), (sx1, y)], style)?,
            Glyph::Marker(m) => c.marker(((sx0 + sx1) / 2.0, y), m)?,
            Glyph::LineMarker(style, m) => {
                c.polyline(&[(sx0, y), (sx1, y)], style)?;
                c.marker(((sx0 + sx1) / 2.0, y), m)?;
            }
            Glyph::Patch(color) => {
                c.fill_rect(sx0 + 4.0, y - 0.32 * row, sx1 - 4.0, y + 0.32 * row, *color)?
            }
        }
        c.text(
            label,
            (sx1 + 8.0, y + 0.5),
            font,
            Anchor::LEFT_CENTER,
            false,
            BLACK,
        )?;
    }
    Ok(())
}

/// A clipped segment: end points and whether each end was cut.
type Clipped = ((f64, f64), (f64, f64), bool, bool);

/// Liang–Barsky clipping of the segment `a–b` (unit coordinates) to `[0, 1]²`: the clipped end
/// points and whether each end was cut.
fn clip_segment(a: (f64, f64), b: (f64, f64)) -> Option<Clipped> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0: f64 = 0.0;
    let mut t1: f64 = 1.0;
    for (p, q) in [(-dx, a.0), (dx, 1.0 - a.0), (-dy, a.1), (dy, 1.0 - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| (a.0 + t * dx, a.1 + t * dy);
    Some((at(t0), at(t1), t0 > 0.0, t1 < 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping() {
        assert_eq!(
            clip_segment((-1.0, 0.5), (0.5, 0.5)),
            Some(((0.0, 0.5), (0.5, 0.5), true, false))
        );
        assert_eq!(clip_segment((-1.0, 2.0), (-0.5, 3.0)), None);
        let axes = Axes::new(
            (0.0, 0.0, 100.0, 100.0),
            AxisSpec::new(Scale::lin(0.0, 1.0), ""),
            AxisSpec::new(Scale::log(1e-2, 1.0), ""),
        );
        let lines = axes.clip(&[(0.1, 0.1), (0.5, 10.0), (0.9, 0.1), (1.0, -1.0)]);
        assert_eq!(lines.len(), 2);
        assert_eq!(lines[0][0], (10.0, 50.0));
    }

    #[test]
    fn ticks() {
        let t = auto_ticks(&Scale::log(1e-5, 1e3), 5);
        let labels: Vec<_> = t.iter().filter_map(|t| t.label.clone()).collect();
        assert_eq!(labels.first().unwrap(), "10^{−5}");
        assert_eq!(labels.len(), 9);
        let t = auto_ticks(&Scale::lin(-2.5, 4.0), 6);
        let labels: Vec<_> = t.iter().filter_map(|t| t.label.clone()).collect();
        assert_eq!(labels, vec!["−2", "0", "2", "4"]);
        let t = auto_ticks(&Scale::lin(0.98, 1.06), 4);
        let labels: Vec<_> = t.iter().filter_map(|t| t.label.clone()).collect();
        assert_eq!(labels, vec!["0.98", "1.00", "1.02", "1.04", "1.06"]);
        let t = auto_ticks(&Scale::lin(-60.0, 60.0), 5);
        let labels: Vec<_> = t.iter().filter_map(|t| t.label.clone()).collect();
        assert_eq!(labels, vec!["−50", "−25", "0", "25", "50"]);
        let t = auto_ticks(&Scale::lin(0.0, 1.2), 5);
        let labels: Vec<_> = t.iter().filter_map(|t| t.label.clone()).collect();
        assert_eq!(labels, vec!["0.00", "0.25", "0.50", "0.75", "1.00"]);
    }
}
