//! Fig. 2: the contact width against surface tension at zero load, 1/A against S.

use crate::plot::{
    self, draw_svg, Axes, AxisSpec, Corner, Glyph, LineStyle, Marker, MarkerShape, Scale, BLACK,
    GREY,
};
use crate::{pretty, short, Figure, Series};
use anyhow::Result;
use elastocap::{log_space, solve_cylinder, Condition};
use std::f64::consts::PI;

/// Range of S of the sweep.
pub(crate) const TENSION_RANGE: (f64, f64) = (1e-5, 1e3);
/// The values of S of the inset's profiles.
pub(crate) const PROFILE_TENSIONS: [f64; 4] = [1e-3, 1e-1, 10.0, 1e3];

/// One zero-load solution of the sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fig2Point {
    /// Surface tension number `S`.
    pub tension: f64,
    /// Adhesion number `A` at zero load.
    pub adhesion: f64,
    /// `1/A = ℓ/(R(2W/γ)^{1/2})`, the contact width in the scaling of `A`.
    pub inverse_adhesion: f64,
    /// Estimated absolute error of `A`.
    pub error_estimate: f64,
}

/// The data of Fig. 2.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig2Data {
    /// The zero-load sweep over `S ∈ [1e-5, 1e3]`, 4 points per decade.
    pub points: Vec<Fig2Point>,
    /// The JKR asymptote `1/A = 2^{3/2} S^{1/2}/π` (eq. 11) on the same range.
    pub jkr: Vec<(f64, f64)>,
    /// The liquid limit `1/A = 1`.
    pub liquid: Vec<(f64, f64)>,
    /// Inset: profiles `(S, [(X, H(X))])`, `X ∈ [0, 3]`, for S = 10⁻³, 0.1, 10, 10³.
    pub profiles: Vec<(f64, Vec<(f64, f64)>)>,
}

/// The JKR asymptote of Fig. 2, `1/A = 2^{3/2} S^{1/2}/π`.
pub(crate) fn jkr_inverse_adhesion(tension: f64) -> f64 {
    8f64.sqrt() * tension.sqrt() / PI
}

/// `(X, H)` on `[0, x_max]`, resolving the edge layer: uniform inside, log-spaced in `X − 1`
/// outside from `1e-4 min(S, 1)`.
pub(crate) fn height_profile<G: elastocap::Geometry>(
    sol: &elastocap::Solution<G>,
    x_max: f64,
    inside: usize,
    outside: usize,
) -> Result<Vec<(f64, f64)>> {
    let mut out = Vec::with_capacity(inside + outside + 1);
    for i in 0..inside {
        let x = i as f64 / inside as f64;
        out.push((x, sol.evaluate(x)?.height));
    }
    out.push((1.0, sol.edge_height()));
    for gap in log_space(1e-4 * sol.tension.min(1.0), x_max - 1.0, outside) {
        let p = sol.evaluate_gap(gap)?;
        out.push((p.x, p.height));
    }
    Ok(out)
}

/// Computes Fig. 2: 33 zero-load cylinder solutions and four profiles.
pub fn fig2_data() -> Result<Fig2Data> {
    let decades = (TENSION_RANGE.1 / TENSION_RANGE.0).log10().round() as usize;
    let mut points = Vec::new();
    for s in log_space(TENSION_RANGE.0, TENSION_RANGE.1, 4 * decades + 1) {
        let sol = solve_cylinder(s, Condition::Load(0.0))?;
        points.push(Fig2Point {
            tension: s,
            adhesion: sol.adhesion,
            inverse_adhesion: 1.0 / sol.adhesion,
            error_estimate: sol.error_estimate,
        });
    }
    let line = log_space(TENSION_RANGE.0, TENSION_RANGE.1, 161);
    let jkr = line.iter().map(|&s| (s, jkr_inverse_adhesion(s))).collect();
    let liquid = vec![(TENSION_RANGE.0, 1.0), (TENSION_RANGE.1, 1.0)];
    let mut profiles = Vec::new();
    for s in PROFILE_TENSIONS {
        let sol = solve_cylinder(s, Condition::Load(0.0))?;
        profiles.push((s, height_profile(&sol, 3.0, 40, 120)?));
    }
    Ok(Fig2Data {
        points,
        jkr,
        liquid,
        profiles,
    })
}

const X_MAIN: &str = "$S$ = π$γ$/(2$μℓ$)";
const Y_MAIN: &str = "1/$A$ = $ℓ$/[$R$(2$W$/$γ$)^{1/2}]";
const X_INSET: &str = "$X$ = $x$/$ℓ$";
const Y_INSET: &str = "$H$ = $hR$/$ℓ$^{2}";

pub(crate) const PROFILE_COLORS: [plot::Rgb; 4] = [
    plot::SEQUENCE[0],
    plot::SEQUENCE[1],
    plot::SEQUENCE[2],
    plot::SEQUENCE[3],
];

/// Draws Fig. 2.
pub(crate) fn figure(d: &Fig2Data) -> Result<Figure> {
    let svg = draw_svg(960.0, 720.0, |c| {
        let main = Axes::new(
            (110.0, 24.0, 932.0, 638.0),
            AxisSpec::new(Scale::log(TENSION_RANGE.0, TENSION_RANGE.1), X_MAIN),
            AxisSpec::new(Scale::log(1e-3, 3.0), Y_MAIN),
        );
        main.curve(c, &d.liquid, &LineStyle::dashed(GREY, 1.6))?;
        main.curve(c, &d.jkr, &LineStyle::solid(BLACK, 1.6))?;
        let circles = Marker::open(MarkerShape::Circle, BLACK, 4.6);
        let pts: Vec<(f64, f64)> = d
            .points
            .iter()
            .map(|p| (p.tension, p.inverse_adhesion))
            .collect();
        main.markers(c, &pts, &circles)?;
        main.frame(c)?;
        main.legend(
            c,
            &[
                (
                    Glyph::Marker(circles),
                    "numerics, eq. 9, zero load".to_string(),
                ),
                (
                    Glyph::Line(LineStyle::solid(BLACK, 1.6)),
                    "JKR: 1/$A$ = 2^{3/2}$S$^{1/2}/π".to_string(),
                ),
                (
                    Glyph::Line(LineStyle::dashed(GREY, 1.6)),
                    "liquid wetting: $A$ = 1".to_string(),
                ),
            ],
            Corner::UpperLeft,
            (14.0, 130.0),
            plot::LEGEND_FONT,
        )?;

        // inset: profiles
        let inset = Axes::new(
            (672.0, 318.0, 912.0, 540.0),
            AxisSpec::new(Scale::lin(0.0, 3.0), X_INSET).with_target(3),
            AxisSpec::new(Scale::lin(-0.55, 0.35), Y_INSET).with_target(4),
        )
        .inset_fonts();
        inset.clear_background(c, (70.0, 10.0, 10.0, 46.0))?;
        for ((_, profile), color) in d.profiles.iter().zip(PROFILE_COLORS) {
            inset.curve(c, profile, &LineStyle::solid(color, 1.5))?;
        }
        inset.frame(c)?;
        let entries: Vec<(Glyph, String)> = d
            .profiles
            .iter()
            .zip(PROFILE_COLORS)
            .map(|((s, _), color)| {
                (
                    Glyph::Line(LineStyle::solid(color, 1.8)),
                    format!("$S$ = {}", pretty(*s)),
                )
            })
            .collect();
        inset.legend(c, &entries, Corner::LowerRight, (6.0, 6.0), 12.0)?;
        Ok(())
    })?;

    let mut series = vec![
        Series::new(
            "main",
            "numerics (zero load)",
            X_MAIN,
            Y_MAIN,
            d.points
                .iter()
                .map(|p| (p.tension, p.inverse_adhesion))
                .collect(),
        ),
        Series::new(
            "main",
            "JKR 2^(3/2) S^(1/2)/pi",
            X_MAIN,
            Y_MAIN,
            d.jkr.clone(),
        ),
        Series::new("main", "liquid limit A=1", X_MAIN, Y_MAIN, d.liquid.clone()),
    ];
    for (s, profile) in &d.profiles {
        series.push(Series::new(
            "inset",
            format!("profile S={}", short(*s)),
            X_INSET,
            Y_INSET,
            profile.clone(),
        ));
    }
    Ok(Figure {
        name: "fig2",
        title: "Contact width against surface tension at zero load",
        caption: format!(
            "Numerical solutions of the local contact equation (eq. 9) without external load \
             (*f*_{{2D}} = 0), {n} values of *S* from 10^{{−5}} to 10^{{3}} (circles). The contact \
             width *ℓ*, made dimensionless with the scaling of *A*, 1/*A* = *ℓ*/[*R*(2*W*/*γ*)^{{1/2}}], \
             against the surface tension *γ*, made dimensionless with the scaling of *S*, \
             *S* = π*γ*/(2*μℓ*). For small *S* the JKR scaling 1/*A* = 2^{{3/2}}*S*^{{1/2}}/π \
             (solid line, eq. 11) is recovered; for large *S* the width saturates at the \
             liquid-wetting value *A* = 1 (dashed). Inset: the profiles *H*(*X*) = *hR*/*ℓ*^{{2}} \
             at *S* = {list} (far-field gauge *H* → 0).",
            n = d.points.len(),
            list = PROFILE_TENSIONS
                .iter()
                .map(|&s| pretty(s))
                .collect::<Vec<_>>()
                .join(", "),
        ),
        svg,
        series,
    })
}
