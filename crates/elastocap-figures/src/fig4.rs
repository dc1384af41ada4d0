//! Fig. 4: the similarity function 𝓗''(ζ) with the stress profiles of Fig. 3 scaled by eq. 14.

use crate::fig3::{fig3_data, Fig3Data};
use crate::plot::{self, draw_svg, Axes, AxisSpec, Corner, Glyph, LineStyle, Scale, RED};
use crate::{pretty, short, Figure, Series};
use anyhow::Result;
use elastocap::{log_space, similarity};
use std::f64::consts::PI;

/// Window of ζ in which the collapse is measured ([`ScaledCurve::deviation`]): the window of
/// `elastocap::collapse` (the similarity issue's measurement), `ζ ∈ [10⁻³, 10³]`.
pub const COLLAPSE_WINDOW: (f64, f64) = (1e-3, 1e3);

/// One stress profile of Fig. 3 in the similarity variables.
#[derive(Clone, Debug, PartialEq)]
pub struct ScaledCurve {
    /// Surface tension number `S`.
    pub tension: f64,
    /// Adhesion number `A`.
    pub adhesion: f64,
    /// `(ζ, σ/[(2^{3/2}μ/π)(W/γ)^{1/2}])` with `ζ = (X − 1)/S`; the scaled stress is
    /// `πσR/(2Aμℓ) = S u'(X)/A`.
    pub points: Vec<(f64, f64)>,
    /// Largest deviation `|scaled − 𝓗''|` for ζ in [`COLLAPSE_WINDOW`] (absolute, as
    /// `elastocap::collapse::CollapseData::max_paper_stress_deviation`).
    pub deviation: f64,
}

/// The data of Fig. 4.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig4Data {
    /// `(ζ, 𝓗''(ζ))`, ζ log-spaced over `[10⁻³, 10⁵]`.
    pub similarity: Vec<(f64, f64)>,
    /// The five profiles of Fig. 3, scaled by eq. 14.
    pub curves: Vec<ScaledCurve>,
}

/// Scales the stress curves of Fig. 3 by eq. 14.
///
/// Eq. 14, `σ = (2^{3/2}μ/π)(W/γ)^{1/2} 𝓗''(ζ)`, with `(W/γ)^{1/2} = Aℓ/(2^{1/2}R)` (eq. 8)
/// reads `σR/(μℓ) = (2A/π) 𝓗''(ζ)`; outside the contact `σR/(μℓ) = (2S/π) u'(X)`, so the
/// scaled stress is `S u'(X)/A`. (The similarity form `H = A S 𝓗(ζ) + X²/2` gives
/// `𝓗'' = S(u' − 1)/A`, which differs by `S/A = O(S^{3/2})`.)
pub fn scale_curves(d: &Fig3Data) -> Result<Vec<ScaledCurve>> {
    d.curves
        .iter()
        .map(|curve| {
            let s = curve.tension;
            let points: Vec<(f64, f64)> = curve
                .points
                .iter()
                .map(|&(gap, stress)| (gap / s, PI * stress / (2.0 * curve.adhesion)))
                .collect();
            let mut deviation: f64 = 0.0;
            for &(zeta, v) in &points {
                if zeta >= COLLAPSE_WINDOW.0 * (1.0 - 1e-12)
                    && zeta <= COLLAPSE_WINDOW.1 * (1.0 + 1e-12)
                {
                    let h2 = similarity::h2(zeta)?;
                    deviation = deviation.max((v - h2).abs());
                }
            }
            Ok(ScaledCurve {
                tension: s,
                adhesion: curve.adhesion,
                points,
                deviation,
            })
        })
        .collect()
}

/// Computes Fig. 4 (the numerics of Fig. 3 and 𝓗'' from its closed form).
pub fn fig4_data() -> Result<Fig4Data> {
    let d3 = fig3_data()?;
    let curves = scale_curves(&d3)?;
    let similarity = log_space(1e-3, 1e5, 8 * 24 + 1)
        .into_iter()
        .map(|z| Ok((z, similarity::h2(z)?)))
        .collect::<Result<Vec<_>>>()?;
    Ok(Fig4Data { similarity, curves })
}

const X_MAIN: &str = "$ζ$ = ($x$ − $ℓ$)/($Sℓ$)";
const Y_MAIN: &str = "$σ$ / [2^{3/2}$μ$($W$/$γ$)^{1/2}/π]";

/// Draws Fig. 4.
pub(crate) fn figure(d: &Fig4Data) -> Result<Figure> {
    let similarity_style = LineStyle::dashed(RED, 2.4);
    let svg = draw_svg(960.0, 720.0, |c| {
        let main = Axes::new(
            (110.0, 24.0, 932.0, 638.0),
            AxisSpec::new(Scale::log(1e-3, 1e5), X_MAIN),
            AxisSpec::new(Scale::log(1e-8, 1e2), Y_MAIN),
        );
        for (curve, color) in d.curves.iter().zip(plot::SEQUENCE) {
            main.curve(c, &curve.points, &LineStyle::solid(color, 1.6))?;
        }
        main.curve(c, &d.similarity, &similarity_style)?;
        main.frame(c)?;
        let mut entries = vec![(
            Glyph::Line(similarity_style),
            "ℋ″($ζ$), similarity solution".to_string(),
        )];
        for (curve, color) in d.curves.iter().zip(plot::SEQUENCE) {
            entries.push((
                Glyph::Line(LineStyle::solid(color, 2.0)),
                format!("$S$ = {}", pretty(curve.tension)),
            ));
        }
        main.legend(
            c,
            &entries,
            Corner::UpperRight,
            (14.0, 14.0),
            plot::LEGEND_FONT,
        )?;
        Ok(())
    })?;
    let mut series = vec![Series::new(
        "main",
        "similarity H''(zeta)",
        X_MAIN,
        Y_MAIN,
        d.similarity.clone(),
    )];
    for curve in &d.curves {
        series.push(Series::new(
            "main",
            format!("scaled numerics S={}", short(curve.tension)),
            X_MAIN,
            Y_MAIN,
            curve.points.clone(),
        ));
    }
    let deviations = d
        .curves
        .iter()
        .map(|c| format!("{:.2} *S*", c.deviation / c.tension))
        .collect::<Vec<_>>()
        .join(", ");
    Ok(Figure {
        name: "fig4",
        title: "Universality of the edge region",
        caption: format!(
            "The similarity function ℋ″(*ζ*) describing the crack region (red, dashed; closed \
             form of eq. 13). Superimposed are the stress profiles of Fig. 3, scaled according \
             to eq. 14, *σ*/[2^{{3/2}}*μ*(*W*/*γ*)^{{1/2}}/π] = *S u*′(*X*)/*A* against \
             *ζ* = (*x* − *ℓ*)/(*Sℓ*), confirming the self-similarity for *S* ≪ 1: the largest \
             deviation |*S u*′/*A* − ℋ″| for {lo} ≤ *ζ* ≤ {hi} (at the edge) is {deviations} for \
             *S* = 10^{{−4}}, 10^{{−3}}, 10^{{−2}}, 10^{{−1}}, 1, vanishing like *S* as measured \
             for the collapse in `elastocap::collapse`. Far from the edge (*x* − *ℓ* ≳ *ℓ*) the profiles \
             leave the similarity solution, which is an edge-layer (inner) solution.",
            lo = pretty(COLLAPSE_WINDOW.0),
            hi = pretty(COLLAPSE_WINDOW.1),
        ),
        svg,
        series,
    })
}
