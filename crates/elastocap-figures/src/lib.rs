//! # elastocap-figures
//!
//! The five figures of Karpitschka, van Wijngaarden & Snoeijer, *Surface tension regularizes
//! the crack singularity of adhesive contacts*, recomputed from elastocap's numerics, and a
//! sixth beyond the paper (contact and pull-off on an elastic layer, docs/layers.md). The paper's
//! captions are the specification; each figure is written as
//!
//! * `figN.svg` — the master, drawn with plotters' SVG backend (text in DejaVu Sans, with
//!   `<tspan>`s for italics, superscripts and subscripts),
//! * `figN.png` — rendered from the SVG by resvg ([`PNG_WIDTH`] px wide) with the DejaVu Sans
//!   font embedded in this crate, so that no system font or C library is needed,
//! * `figN.csv` — every plotted series in long format,
//!   `figure,panel,series,x_name,x,y_name,y`,
//!
//! plus a gallery, `index.html` and `README.md`, showing all six with their captions.
//!
//! ```no_run
//! let written = elastocap_figures::write_all(std::path::Path::new("figures"), false)?;
//! for path in written {
//!     println!("wrote {}", path.display());
//! }
//! # Ok::<(), anyhow::Error>(())
//! ```
//!
//! The data behind each figure is available without rendering: [`fig1_data`] … [`fig6_data`]
//! return typed structures (the tests check the physics on them), [`Figure::series`] the
//! plotted series, [`figures`] everything rendered in memory.
//!
//! The drawing layer is reusable outside the paper's figures: [`plot`] is a small public API
//! for line and scatter charts in the same style ([`plot::Chart`] of [`plot::Panel`]s with
//! linear or log [`plot::Axis`]es and [`plot::Series`] — solid, dashed or dotted lines, markers,
//! error bars, legends, stacked or side-by-side panels), drawn to SVG and rendered to PNG with
//! [`svg_to_png`]. The command line's `--plot` options use it.

#![warn(missing_docs)]

mod fig1;
mod fig2;
mod fig3;
mod fig4;
mod fig5;
mod fig6;
mod output;
pub mod physical;
pub mod plot;
mod render;
mod text;

pub use fig1::{fig1_data, Fig1Data, ProfilePanel, SOFT_TENSION, STIFF_TENSION};
pub use fig2::{fig2_data, Fig2Data, Fig2Point};
pub use fig3::{
    fig3_data, jkr_stress, power_law_slope, Fig3Data, StressCurve, POWER_LAW_WINDOW, TENSIONS,
};
pub use fig4::{fig4_data, scale_curves, Fig4Data, ScaledCurve, COLLAPSE_WINDOW};
pub use fig5::{fig5_data, jkr_sphere_load, Fig5Data};
pub use fig6::{
    fig6_data, lubrication_inverse_adhesion, sphere_lubrication_inverse_adhesion,
    sphere_winkler_inverse_adhesion, thin_layer_pull_off_ratio, winkler_inverse_adhesion, Fig6Data,
    LayerCurve, PullOffCurve, ThinPullOff, LAYER_TENSIONS, PULL_OFF_OMEGAS, PULL_OFF_RATIOS,
};
pub use output::{gallery_section, write_all, FILE_NAMES};
pub use render::{font_faces, rendered_text_nodes, svg_to_png};

use anyhow::Result;

/// Width of the PNG renderings in pixels.
pub const PNG_WIDTH: u32 = 1920;

/// One plotted series: a panel of a figure (`"main"`, `"inset"`, `"a"`, …), a name, the two
/// quantities (plain text) and the points.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Panel of the figure the series is drawn in.
    pub panel: String,
    /// Name of the series (e.g. `"numerics S=1e-4"`).
    pub name: String,
    /// The abscissa, as plain text (e.g. `"(x-l)/l"`).
    pub x_name: String,
    /// The ordinate, as plain text.
    pub y_name: String,
    /// The points `(x, y)` in the order drawn.
    pub points: Vec<(f64, f64)>,
}

impl Series {
    pub(crate) fn new(
        panel: &str,
        name: impl Into<String>,
        x_name: &str,
        y_name: &str,
        points: Vec<(f64, f64)>,
    ) -> Self {
        Series {
            panel: panel.to_string(),
            name: name.into(),
            x_name: text::plain(x_name),
            y_name: text::plain(y_name),
            points,
        }
    }
}

/// A rendered figure.
#[derive(Clone, Debug)]
pub struct Figure {
    /// File stem, `"fig1"` … `"fig5"`.
    pub name: &'static str,
    /// A short title.
    pub title: &'static str,
    /// The caption (Markdown), adapted from the paper's with the parameters used.
    pub caption: String,
    /// The SVG document.
    pub svg: String,
    /// Every plotted series.
    pub series: Vec<Series>,
}

impl Figure {
    /// The CSV text: header `figure,panel,series,x_name,x,y_name,y`, one row per point.
    pub fn csv(&self) -> String {
        output::csv(self)
    }
    /// The PNG rendering ([`PNG_WIDTH`] px wide).
    pub fn png(&self) -> Result<Vec<u8>> {
        svg_to_png(&self.svg, PNG_WIDTH)
    }
}

/// Computes and draws all six figures in memory (the numerics and the SVG; PNGs are rendered
/// by [`Figure::png`] or [`write_all`]).
pub fn figures() -> Result<Vec<Figure>> {
    Ok(vec![
        fig1::figure(&fig1_data()?)?,
        fig2::figure(&fig2_data()?)?,
        fig3::figure(&fig3_data()?)?,
        fig4::figure(&fig4_data()?)?,
        fig5::figure(&fig5_data()?)?,
        fig6::figure(&fig6_data()?)?,
    ])
}

/// Formats a number for captions and legends: `1e-4` as `10^{−4}`, others with 3 significant
/// digits.
pub(crate) fn pretty(v: f64) -> String {
    let l = v.log10();
    if v > 0.0 && (l - l.round()).abs() < 1e-9 && !(-1.0..=2.0).contains(&l.round()) {
        plot::power_of_ten(l.round() as i32)
    } else if v.abs() >= 100.0 {
        format!("{v:.0}")
    } else {
        let digits = (2 - v.abs().log10().floor() as i32).clamp(0, 6) as usize;
        let s = format!("{v:.digits$}");
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        };
        plot::minus(&s)
    }
}

/// A compact form for CSV series names: `1e-4`, `0.01`, `1`.
pub(crate) fn short(v: f64) -> String {
    let l = v.log10();
    if v > 0.0 && (l - l.round()).abs() < 1e-9 && !(-2.0..=2.0).contains(&l.round()) {
        format!("1e{}", l.round() as i32)
    } else {
        format!("{v}")
    }
}

/// Computes and draws one figure, `n` = 1 … 6.
///
/// # Errors
/// `n` out of range, or a failure of the numerics.
pub fn figure_by_number(n: usize) -> Result<Figure> {
    match n {
        1 => fig1::figure(&fig1_data()?),
        2 => fig2::figure(&fig2_data()?),
        3 => fig3::figure(&fig3_data()?),
        4 => fig4::figure(&fig4_data()?),
        5 => fig5::figure(&fig5_data()?),
        6 => fig6::figure(&fig6_data()?),
        _ => anyhow::bail!(
            "no figure {n}: figures 1 to 5 are the paper's, 6 the contact on an elastic layer"
        ),
    }
}
