//! Fig. 3: the stress outside the contact at zero load for five values of S; inset: the stress
//! on the contact scale, S = 1 against JKR (S = 0).

use crate::plot::{
    self, draw_svg, Anchor, Axes, AxisSpec, Corner, Glyph, LineStyle, Scale, BLACK, GREY,
};
use crate::{pretty, short, Figure, Series};
use anyhow::Result;
use elastocap::{log_space, solve_cylinder, Condition};

/// The values of S of Figs. 3 and 4.
pub const TENSIONS: [f64; 5] = [1e-4, 1e-3, 1e-2, 1e-1, 1.0];
/// Window of `X − 1` in which the −3/2 law is fitted for the smallest S (`S ≪ X − 1 ≪ 1`;
/// at S = 10⁻⁴ this is ζ ∈ [10, 100]).
pub const POWER_LAW_WINDOW: (f64, f64) = (1e-3, 1e-2);

/// The stress outside the contact for one S.
#[derive(Clone, Debug, PartialEq)]
pub struct StressCurve {
    /// Surface tension number `S`.
    pub tension: f64,
    /// Adhesion number `A` at zero load.
    pub adhesion: f64,
    /// `(X − 1, σR/(μℓ))`, `X − 1` log-spaced from `10⁻³ S` to 10 (24 points per decade).
    pub points: Vec<(f64, f64)>,
}

/// The data of Fig. 3.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig3Data {
    /// One curve per S of [`TENSIONS`].
    pub curves: Vec<StressCurve>,
    /// The −3/2 guide line (drawn dashed, below the smallest-S curve).
    pub guide: Vec<(f64, f64)>,
    /// The slope fitted to the smallest-S curve in [`POWER_LAW_WINDOW`].
    pub fitted_slope: f64,
    /// Inset: `(X, σR/(μℓ))` for `X ∈ [0, 2]` at S = 1, inside and outside the contact.
    pub inset_tension: Vec<(f64, f64)>,
    /// Inset: the JKR stress (S = 0, zero load): `−2(1 − X²)^{1/2} + (1 − X²)^{−1/2}` inside,
    /// 0 outside.
    pub inset_jkr: Vec<(f64, f64)>,
}

/// The JKR (S = 0) contact stress of the cylinder at zero load, in units of `μℓ/R`: the Hertz
/// stress `−2(1 − X²)^{1/2}` plus the flat-punch stress `c(1 − X²)^{−1/2}` with `c = 1` from the
/// zero-load condition `F = −(1/π)∫σ dX = 1 − c = 0`; zero outside the contact.
pub fn jkr_stress(x: f64) -> f64 {
    if x.abs() < 1.0 {
        let r = ((1.0 - x) * (1.0 + x)).sqrt();
        -2.0 * r + 1.0 / r
    } else {
        0.0
    }
}

/// Least-squares slope of `ln y` against `ln x` over the points with `x ∈ [lo, hi]`.
pub fn power_law_slope(points: &[(f64, f64)], lo: f64, hi: f64) -> f64 {
    let sel: Vec<(f64, f64)> = points
        .iter()
        .filter(|(x, y)| *x >= lo && *x <= hi && *y > 0.0)
        .map(|(x, y)| (x.ln(), y.ln()))
        .collect();
    let n = sel.len() as f64;
    let mx = sel.iter().map(|p| p.0).sum::<f64>() / n;
    let my = sel.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = sel.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = sel.iter().map(|p| (p.0 - mx).powi(2)).sum();
    sxy / sxx
}

/// Computes Fig. 3 (five zero-load solves and one at S = 1 for the inset).
pub fn fig3_data() -> Result<Fig3Data> {
    let mut curves = Vec::new();
    for s in TENSIONS {
        let sol = solve_cylinder(s, Condition::Load(0.0))?;
        let lo = 1e-3 * s;
        let decades = (10.0 / lo).log10();
        let n = (24.0 * decades).round() as usize + 1;
        let mut points = Vec::with_capacity(n);
        for gap in log_space(lo, 10.0, n) {
            let p = sol.evaluate_gap(gap)?;
            points.push((gap, p.stress));
        }
        curves.push(StressCurve {
            tension: s,
            adhesion: sol.adhesion,
            points,
        });
    }
    let smallest = &curves[0];
    let fitted_slope = power_law_slope(&smallest.points, POWER_LAW_WINDOW.0, POWER_LAW_WINDOW.1);
    // guide: slope −3/2 through a point a factor 6 below the curve at X − 1 = 10⁻²
    let anchor = smallest
        .points
        .iter()
        .min_by(|a, b| {
            (a.0.ln() - 0.01f64.ln())
                .abs()
                .total_cmp(&(b.0.ln() - 0.01f64.ln()).abs())
        })
        .copied()
        .unwrap_or((0.01, 1e-2));
    let guide = [1e-3, 1e-1]
        .iter()
        .map(|&g| (g, anchor.1 / 6.0 * (g / anchor.0).powf(-1.5)))
        .collect();

    // inset: S = 1 on the contact scale
    let sol = solve_cylinder(1.0, Condition::Load(0.0))?;
    let mut inset_tension = Vec::new();
    let mut inset_jkr = Vec::new();
    for i in 0..60 {
        let x = 0.95 * f64::from(i) / 60.0;
        inset_tension.push((x, sol.evaluate(x)?.stress));
        inset_jkr.push((x, jkr_stress(x)));
    }
    for d in log_space(0.05, 1e-7, 50) {
        let x = 1.0 - d;
        inset_tension.push((x, sol.evaluate(x)?.stress));
        inset_jkr.push((x, jkr_stress(x)));
    }
    inset_jkr.push((1.0, f64::INFINITY));
    inset_jkr.push((1.0, 0.0));
    inset_jkr.push((2.0, 0.0));
    for gap in log_space(1e-7, 1.0, 60) {
        let p = sol.evaluate_gap(gap)?;
        inset_tension.push((p.x, p.stress));
    }
    Ok(Fig3Data {
        curves,
        guide,
        fitted_slope,
        inset_tension,
        inset_jkr,
    })
}

pub(crate) const X_MAIN: &str = "($x$ − $ℓ$)/$ℓ$";
pub(crate) const Y_MAIN: &str = "$σR$/($μℓ$)";
const X_INSET: &str = "$x$/$ℓ$";
const Y_INSET: &str = "$σR$/($μℓ$)";

/// Draws Fig. 3.
pub(crate) fn figure(d: &Fig3Data) -> Result<Figure> {
    let svg = draw_svg(960.0, 720.0, |c| {
        let main = Axes::new(
            (110.0, 24.0, 932.0, 638.0),
            AxisSpec::new(Scale::log(1e-7, 10.0), X_MAIN),
            AxisSpec::new(Scale::log(1e-10, 1e4), Y_MAIN),
        );
        for (curve, color) in d.curves.iter().zip(plot::SEQUENCE) {
            main.curve(c, &curve.points, &LineStyle::solid(color, 1.7))?;
        }
        let guide = LineStyle::dashed(BLACK, 1.4);
        main.curve(c, &d.guide, &guide)?;
        if let Some(mid) = main.at((1e-2, d.guide[0].1 * (1e-2f64 / d.guide[0].0).powf(-1.5))) {
            c.text(
                "−3/2",
                (mid.0 - 6.0, mid.1 + 6.0),
                plot::LEGEND_FONT + 1.0,
                Anchor(
                    plotters::style::text_anchor::HPos::Right,
                    plotters::style::text_anchor::VPos::Top,
                ),
                false,
                BLACK,
            )?;
        }
        main.frame(c)?;
        let mut entries: Vec<(Glyph, String)> = d
            .curves
            .iter()
            .zip(plot::SEQUENCE)
            .map(|(curve, color)| {
                (
                    Glyph::Line(LineStyle::solid(color, 2.0)),
                    format!("$S$ = {}", pretty(curve.tension)),
                )
            })
            .collect();
        entries.push((Glyph::Line(guide), "slope −3/2".to_string()));
        main.legend(
            c,
            &entries,
            Corner::UpperRight,
            (14.0, 14.0),
            plot::LEGEND_FONT,
        )?;

        let inset = Axes::new(
            (190.0, 400.0, 450.0, 570.0),
            AxisSpec::new(Scale::lin(0.0, 2.0), X_INSET).with_target(4),
            AxisSpec::new(Scale::lin(-2.5, 5.0), Y_INSET).with_target(4),
        )
        .inset_fonts();
        inset.clear_background(c, (72.0, 10.0, 10.0, 46.0))?;
        inset.curve(
            c,
            &[(0.0, 0.0), (2.0, 0.0)],
            &LineStyle::solid((200, 200, 200), 0.8),
        )?;
        inset.curve(c, &d.inset_jkr, &LineStyle::solid(GREY, 1.8))?;
        inset.curve(c, &d.inset_tension, &LineStyle::solid(BLACK, 1.5))?;
        inset.frame(c)?;
        inset.legend(
            c,
            &[
                (
                    Glyph::Line(LineStyle::solid(BLACK, 1.5)),
                    "$S$ = 1".to_string(),
                ),
                (
                    Glyph::Line(LineStyle::solid(GREY, 1.8)),
                    "JKR, $S$ = 0".to_string(),
                ),
            ],
            Corner::UpperRight,
            (6.0, 6.0),
            12.0,
        )?;
        Ok(())
    })?;

    let mut series: Vec<Series> = d
        .curves
        .iter()
        .map(|curve| {
            Series::new(
                "main",
                format!("numerics S={}", short(curve.tension)),
                X_MAIN,
                Y_MAIN,
                curve.points.clone(),
            )
        })
        .collect();
    series.push(Series::new(
        "main",
        "slope -3/2 guide",
        X_MAIN,
        Y_MAIN,
        d.guide.clone(),
    ));
    series.push(Series::new(
        "inset",
        "numerics S=1",
        X_INSET,
        Y_INSET,
        d.inset_tension.clone(),
    ));
    series.push(Series::new(
        "inset",
        "JKR S=0",
        X_INSET,
        Y_INSET,
        d.inset_jkr
            .iter()
            .copied()
            .filter(|p| p.1.is_finite())
            .collect(),
    ));
    Ok(Figure {
        name: "fig3",
        title: "Stress outside the contact",
        caption: format!(
            "Stress profiles *σ* (in units of *μℓ*/*R*) outside the contact with *f*_{{2D}} = 0, \
             for *S* = 10^{{−4}}, 10^{{−3}}, 10^{{−2}}, 10^{{−1}}, 1, against the distance to the \
             edge (*x* − *ℓ*)/*ℓ*. The stress exhibits a −3/2 scaling (dashed line; the slope \
             fitted to the *S* = 10^{{−4}} curve for {lo} < (*x* − *ℓ*)/*ℓ* < {hi} is {slope:.3}), \
             regularized by a logarithmic zone as *x* → *ℓ*, for *x* − *ℓ* ≲ *Sℓ*. Inset: the \
             stress on the scale of the contact, inside and outside. Grey: the JKR profile \
             (*S* = 0, −2(1 − *X*^{{2}})^{{1/2}} + (1 − *X*^{{2}})^{{−1/2}} inside, zero outside); \
             black: *S* = 1, with its weak logarithmic singularity at the edge.",
            lo = pretty(POWER_LAW_WINDOW.0),
            hi = pretty(POWER_LAW_WINDOW.1),
            slope = d.fitted_slope,
        )
        .replace("-1.", "−1."),
        svg,
        series,
    })
}
