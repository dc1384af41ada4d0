//! Fig. 6 (beyond the paper): an elastic layer of thickness t on a rigid base. (a, b) The
//! zero-load contact of the cylinder and the sphere, 1/A against the thickness number T = t/ℓ,
//! with the half-space limit and the thin-layer JKR asymptotes; (c, d) the pull-off force
//! under load control against t/ℓ_* for two ω, with the half-space values and the thin-layer
//! JKR pull-off laws (docs/layers.md).

use crate::plot::{self, draw_svg, Axes, AxisSpec, Corner, Glyph, LineStyle, Scale, BLACK, GREY};
use crate::{pretty, short, Figure, Series};
use anyhow::Result;
use elastocap::model::layer::Base;
use elastocap::{log_space, solve, Condition, Indenter, Model, Problem, SolverOptions, Substrate};
use std::f64::consts::PI;

/// The surface tension numbers of the curves.
pub const LAYER_TENSIONS: [f64; 3] = [1e-4, 1e-2, 1.0];
/// Range of the thickness number `T = t/ℓ`.
pub const THICKNESS_RANGE: (f64, f64) = (1e-2, 1e4);

/// One curve of Fig. 6: `(T, 1/A)` at zero load for one `S` and one layer.
#[derive(Clone, Debug, PartialEq)]
pub struct LayerCurve {
    /// `S`.
    pub tension: f64,
    /// `"bonded"` (ν = 1/2) or `"sliding"`.
    pub base: Base,
    /// `(T, 1/A)`.
    pub points: Vec<(f64, f64)>,
    /// The half-space's `1/A` at this `S` (the limit `T → ∞`).
    pub half_space: f64,
}

/// The data of Fig. 6.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig6Data {
    /// (a) The cylinder at zero load: three values of `S` × two layers (bonded incompressible,
    /// sliding).
    pub curves: Vec<LayerCurve>,
    /// Thin bonded incompressible layer, JKR (`S ≪ T ≪ 1`): `1/A = (15√2/√(3π)) S^{1/2} T^{3/2}`
    /// at the smallest `S`.
    pub lubrication: Vec<(f64, f64)>,
    /// Thin sliding layer (Winkler), JKR: `1/A = (3√2/(2√π)) S^{1/2} T^{1/2}` at the smallest `S`.
    pub winkler: Vec<(f64, f64)>,
    /// (b) The sphere at zero load, as (a).
    pub sphere_curves: Vec<LayerCurve>,
    /// The sphere's thin bonded incompressible law, `1/A = 16 (3/(2π))^{1/2} S^{1/2} T^{3/2}`.
    pub sphere_lubrication: Vec<(f64, f64)>,
    /// The sphere's thin sliding (Winkler) law, `1/A = 2 (2/π)^{1/2} S^{1/2} T^{1/2}`.
    pub sphere_winkler: Vec<(f64, f64)>,
    /// (c, d) The pull-off force under load control against the thickness in units of the JKR
    /// size, `t/ℓ_*`, for [`PULL_OFF_OMEGAS`] × both layers × both geometries.
    pub pull_off: Vec<PullOffCurve>,
    /// The thin-layer JKR pull-off laws ([`thin_layer_pull_off_ratio`]) at the smallest ω, per
    /// geometry and layer.
    pub thin_pull_off: Vec<ThinPullOff>,
}

/// The elastocapillary numbers ω of the pull-off panels.
pub const PULL_OFF_OMEGAS: [f64; 2] = [1e-2, 1.0];

/// The thickness ratios `t/ℓ_*` of the pull-off panels.
pub const PULL_OFF_RATIOS: [f64; 7] = [0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0];

/// One curve of the pull-off panels: `(t/ℓ_*, |f_c|/|f_JKR|)` under load control for one ω, one
/// geometry and one layer ([`elastocap::physical::pull_off_against_omega_on`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PullOffCurve {
    /// The geometry.
    pub indenter: Indenter,
    /// ω.
    pub omega: f64,
    /// `"bonded"` (ν = 1/2) or `"sliding"` (ν = 1/2).
    pub base: Base,
    /// `(t/ℓ_*, |f_c|/|f_JKR|)`, `f_JKR` the half-space JKR pull-off force.
    pub points: Vec<(f64, f64)>,
    /// The half-space's `|f_c|/|f_JKR|` at this ω (the limit `t → ∞`).
    pub half_space: f64,
}

/// A thin-layer JKR pull-off law: `(t/ℓ_*, |f_c|/|f_JKR|)`.
#[derive(Clone, Debug, PartialEq)]
pub struct ThinPullOff {
    /// The geometry.
    pub indenter: Indenter,
    /// The layer (ν = 1/2).
    pub base: Base,
    /// `(t/ℓ_*, |f_c|/|f_JKR|)`.
    pub points: Vec<(f64, f64)>,
}

/// The thin bonded incompressible layer's JKR law: `A S^{1/2} = π F_H/(2√2 g)` with the
/// lubrication laws `F_H = 2/(15πT³)`, `g = (3πT³)^{−1/2}` (docs/layers-derivation.md).
pub fn lubrication_inverse_adhesion(tension: f64, thickness: f64) -> f64 {
    15.0 * 2f64.sqrt() / (3.0 * PI).sqrt() * tension.sqrt() * thickness.powf(1.5)
}

/// The thin sliding layer's JKR law (Winkler, `P(0) = 2`): `F_H = 8/(3πT)`, `g = (4/(πT))^{1/2}`.
pub fn winkler_inverse_adhesion(tension: f64, thickness: f64) -> f64 {
    3.0 * 2f64.sqrt() / (2.0 * PI.sqrt()) * tension.sqrt() * thickness.sqrt()
}

/// The sphere's thin bonded incompressible law at zero load: `F = 3π/(512T³) −
/// (3/32)(3π/2)^{1/2} A S^{1/2}/T^{3/2}` (docs/layers-derivation.md §6.2) at `F = 0`.
pub fn sphere_lubrication_inverse_adhesion(tension: f64, thickness: f64) -> f64 {
    16.0 * (3.0 / (2.0 * PI)).sqrt() * tension.sqrt() * thickness.powf(1.5)
}

/// The sphere's thin sliding (Winkler, `P(0) = 2`) law at zero load: `F = 3πP(0)/(32T) −
/// (3/8)(πP(0)S/T)^{1/2} A` (§6.1) at `F = 0`.
pub fn sphere_winkler_inverse_adhesion(tension: f64, thickness: f64) -> f64 {
    2.0 * (2.0 / PI).sqrt() * tension.sqrt() * thickness.sqrt()
}

/// The JKR pull-off force under load control on a thin layer (`t ≪ ℓ`, no surface tension), in
/// units of the half-space JKR force, for the canonical material of
/// [`elastocap::physical::pull_off_against_omega`] and `t = ratio ℓ_*`, ν = 1/2. The laws of
/// docs/layers-derivation.md §6 are `f(a) = α a^p − β a^q`: bonded cylinder
/// `2μa⁵/(15Rt³) − a²(8μW/(3t³))^{1/2}`, sliding cylinder (Winkler, `k = 4μ/t`)
/// `2ka³/(3R) − 2a(2Wk)^{1/2}`, bonded sphere `πμa⁶/(32Rt³) − πa³(3μW/(8t³))^{1/2}`, sliding
/// sphere `πka⁴/(4R) − πa²(2Wk)^{1/2}`; their minimum is `f_c = β a_c^q (q/p − 1)` at
/// `a_c^{p−q} = qβ/(pα)`.
pub fn thin_layer_pull_off_ratio(indenter: Indenter, base: Base, omega: f64, ratio: f64) -> f64 {
    let (m, l_star) = elastocap::physical::omega_material(indenter, omega)
        .expect("the canonical material of a pull-off sweep at the figure's omega");
    let (r, mu, w) = (m.radius, m.shear_modulus, m.work_of_adhesion);
    let t = ratio * l_star;
    let k = 4.0 * mu / t;
    let (alpha, p, beta, q) = match (indenter, base) {
        (Indenter::Cylinder, Base::Bonded) => (
            2.0 * mu / (15.0 * r * t.powi(3)),
            5,
            (8.0 * mu * w / (3.0 * t.powi(3))).sqrt(),
            2,
        ),
        (Indenter::Cylinder, Base::Sliding) => {
            (2.0 * k / (3.0 * r), 3, 2.0 * (2.0 * w * k).sqrt(), 1)
        }
        (Indenter::Sphere, Base::Bonded) => (
            PI * mu / (32.0 * r * t.powi(3)),
            6,
            PI * (3.0 * mu * w / (8.0 * t.powi(3))).sqrt(),
            3,
        ),
        (Indenter::Sphere, Base::Sliding) => (PI * k / (4.0 * r), 4, PI * (2.0 * w * k).sqrt(), 2),
    };
    let a_c = (q as f64 * beta / (p as f64 * alpha)).powf(1.0 / (p - q) as f64);
    let f_c = beta * a_c.powi(q) * (q as f64 / p as f64 - 1.0);
    f_c.abs() / indenter.jkr_pull_off_force(mu, r, w).abs()
}

/// `(T, 1/A)` at zero load on a layer, per `S` and base, for one geometry.
fn zero_load_curves(indenter: Indenter, thicknesses: &[f64]) -> Result<Vec<LayerCurve>> {
    let half = Model::half_space(indenter);
    let mut curves = Vec::new();
    for (base, poisson) in [(Base::Bonded, 0.5), (Base::Sliding, 0.5)] {
        for s in LAYER_TENSIONS {
            let hs = solve(
                &Problem::new(half, s, Condition::Load(0.0))?,
                &SolverOptions::for_geometry(&half),
            )?;
            let mut points = Vec::new();
            for &t in thicknesses {
                let model = Model {
                    indenter,
                    substrate: Substrate::layer(t, base, poisson)?,
                };
                let sol = solve(
                    &Problem::new(model, s, Condition::Load(0.0))?,
                    &SolverOptions::for_geometry(&model),
                )?;
                points.push((t, 1.0 / sol.adhesion));
            }
            curves.push(LayerCurve {
                tension: s,
                base,
                points,
                half_space: 1.0 / hs.adhesion,
            });
        }
    }
    Ok(curves)
}

/// The pull-off curves of panels (c, d).
fn pull_off_curves() -> Result<Vec<PullOffCurve>> {
    use elastocap::physical::Control;
    use elastocap::physical::{pull_off_against_omega, pull_off_against_omega_on, ScaledLayer};
    let ratio = |p: &elastocap::physical::PullOff| (p.force / p.jkr_force).abs();
    let mut curves = Vec::new();
    for indenter in [Indenter::Cylinder, Indenter::Sphere] {
        for omega in PULL_OFF_OMEGAS {
            let half = pull_off_against_omega(indenter, Control::Load, omega, None, None)?;
            for base in [Base::Bonded, Base::Sliding] {
                let mut points = Vec::new();
                for thickness_ratio in PULL_OFF_RATIOS {
                    let layer = ScaledLayer {
                        thickness_ratio,
                        base,
                        poisson: 0.5,
                    };
                    let p = pull_off_against_omega_on(
                        indenter,
                        Control::Load,
                        omega,
                        None,
                        None,
                        Some(layer),
                    )?;
                    points.push((thickness_ratio, ratio(&p)));
                }
                curves.push(PullOffCurve {
                    indenter,
                    omega,
                    base,
                    points,
                    half_space: ratio(&half),
                });
            }
        }
    }
    Ok(curves)
}

/// Computes Fig. 6: 96 zero-load solutions on layers and three on the half-space per geometry,
/// and 56 pull-off searches on layers (about a minute: every layered solve is direct). The data
/// are a deterministic function of the constants above, so they are computed once per process
/// and cloned (a second [`crate::write_all`] or [`crate::figures`] does not recompute them).
pub fn fig6_data() -> Result<Fig6Data> {
    use std::sync::OnceLock;
    static DATA: OnceLock<Fig6Data> = OnceLock::new();
    if let Some(d) = DATA.get() {
        return Ok(d.clone());
    }
    let d = compute()?;
    Ok(DATA.get_or_init(|| d).clone())
}

/// [`fig6_data`], computed.
fn compute() -> Result<Fig6Data> {
    // four per decade where the layer matters, one per decade where it is the half-space
    let mut thicknesses = log_space(THICKNESS_RANGE.0, 10.0, 13);
    thicknesses.extend([1e2, 1e3, THICKNESS_RANGE.1]);
    let s = LAYER_TENSIONS[0];
    let thin = log_space(THICKNESS_RANGE.0, 1.0, 41);
    let law = |f: fn(f64, f64) -> f64| thin.iter().map(|&t| (t, f(s, t))).collect();
    let thin_ratios = log_space(PULL_OFF_RATIOS[0], 1.0, 21);
    let mut thin_pull_off = Vec::new();
    for indenter in [Indenter::Cylinder, Indenter::Sphere] {
        for base in [Base::Bonded, Base::Sliding] {
            thin_pull_off.push(ThinPullOff {
                indenter,
                base,
                points: thin_ratios
                    .iter()
                    .map(|&r| {
                        (
                            r,
                            thin_layer_pull_off_ratio(indenter, base, PULL_OFF_OMEGAS[0], r),
                        )
                    })
                    .collect(),
            });
        }
    }
    Ok(Fig6Data {
        curves: zero_load_curves(Indenter::Cylinder, &thicknesses)?,
        lubrication: law(lubrication_inverse_adhesion),
        winkler: law(winkler_inverse_adhesion),
        sphere_curves: zero_load_curves(Indenter::Sphere, &thicknesses)?,
        sphere_lubrication: law(sphere_lubrication_inverse_adhesion),
        sphere_winkler: law(sphere_winkler_inverse_adhesion),
        pull_off: pull_off_curves()?,
        thin_pull_off,
    })
}

const X_MAIN: &str = "$T$ = $t$/$ℓ$";
const Y_MAIN: &str = "1/$A$ = $ℓ$/[$R$(2$W$/$γ$)^{1/2}]";

const COLORS: [plot::Rgb; 3] = [plot::SEQUENCE[0], plot::SEQUENCE[2], plot::SEQUENCE[3]];

fn style(base: Base, color: plot::Rgb) -> LineStyle {
    match base {
        Base::Bonded => LineStyle::solid(color, 2.0),
        Base::Sliding => LineStyle::dashed(color, 2.0),
    }
}

/// The half-space limits, the thin-layer laws and the curves of a zero-load panel.
fn zero_load_panel(
    c: &plot::Canvas<'_>,
    axes: &Axes,
    curves: &[LayerCurve],
    lubrication: &[(f64, f64)],
    winkler: &[(f64, f64)],
) -> Result<()> {
    for (i, s) in LAYER_TENSIONS.iter().enumerate() {
        let hs = curves
            .iter()
            .find(|c| c.tension == *s)
            .map_or(f64::NAN, |c| c.half_space);
        axes.curve(
            c,
            &[(THICKNESS_RANGE.0, hs), (THICKNESS_RANGE.1, hs)],
            &LineStyle::dotted(COLORS[i], 1.6),
        )?;
    }
    axes.curve(c, lubrication, &LineStyle::solid(GREY, 1.4))?;
    axes.curve(c, winkler, &LineStyle::dashed(GREY, 1.4))?;
    for curve in curves {
        let i = LAYER_TENSIONS
            .iter()
            .position(|&s| s == curve.tension)
            .unwrap_or(0);
        axes.curve(c, &curve.points, &style(curve.base, COLORS[i]))?;
    }
    axes.frame(c)
}

/// The half-space limits, the thin-layer laws and the curves of a pull-off panel.
fn pull_off_panel(c: &plot::Canvas<'_>, axes: &Axes, d: &Fig6Data, ind: Indenter) -> Result<()> {
    let (lo, hi) = PULL_OFF_X;
    for (i, omega) in PULL_OFF_OMEGAS.iter().enumerate() {
        if let Some(curve) = d
            .pull_off
            .iter()
            .find(|k| k.indenter == ind && k.omega == *omega)
        {
            axes.curve(
                c,
                &[(lo, curve.half_space), (hi, curve.half_space)],
                &LineStyle::dotted(OMEGA_COLORS[i], 1.6),
            )?;
        }
    }
    for thin in d.thin_pull_off.iter().filter(|k| k.indenter == ind) {
        let line = match thin.base {
            Base::Bonded => LineStyle::solid(GREY, 1.4),
            Base::Sliding => LineStyle::dashed(GREY, 1.4),
        };
        axes.curve(c, &thin.points, &line)?;
    }
    for curve in d.pull_off.iter().filter(|k| k.indenter == ind) {
        let i = PULL_OFF_OMEGAS
            .iter()
            .position(|&w| w == curve.omega)
            .unwrap_or(0);
        axes.curve(c, &curve.points, &style(curve.base, OMEGA_COLORS[i]))?;
        let dots = plot::Marker::filled(plot::MarkerShape::Circle, OMEGA_COLORS[i], 3.2);
        axes.markers(c, &curve.points, &dots)?;
    }
    axes.frame(c)
}

/// The x range of the pull-off panels.
const PULL_OFF_X: (f64, f64) = (0.02, 50.0);
const X_PULL: &str = "$t$/$ℓ$_{*}";
const Y_PULL: &str = "|$f$_{c}|/|$f$_{JKR}|";
const OMEGA_COLORS: [plot::Rgb; 2] = [plot::SEQUENCE[1], plot::SEQUENCE[4]];

/// A panel's title beside its tag.
fn title(c: &plot::Canvas<'_>, axes: &Axes, text: &str) -> Result<()> {
    c.text(
        text,
        (axes.left + 44.0, axes.top - 8.0),
        16.0,
        plot::Anchor::LEFT_BOTTOM,
        false,
        BLACK,
    )
}

/// Draws Fig. 6.
pub(crate) fn figure(d: &Fig6Data) -> Result<Figure> {
    let svg = draw_svg(1200.0, 1060.0, |c| {
        let zero = |rect| {
            Axes::new(
                rect,
                AxisSpec::new(Scale::log(THICKNESS_RANGE.0, THICKNESS_RANGE.1), X_MAIN),
                AxisSpec::new(Scale::log(3e-5, 3.0), Y_MAIN),
            )
        };
        let a = zero((110.0, 44.0, 570.0, 470.0));
        zero_load_panel(c, &a, &d.curves, &d.lubrication, &d.winkler)?;
        a.tag(c, "(a)")?;
        title(c, &a, "cylinder, zero load")?;
        let b = zero((720.0, 44.0, 1180.0, 470.0));
        zero_load_panel(
            c,
            &b,
            &d.sphere_curves,
            &d.sphere_lubrication,
            &d.sphere_winkler,
        )?;
        b.tag(c, "(b)")?;
        title(c, &b, "sphere, zero load")?;
        let pull = |rect, y: Scale| {
            Axes::new(
                rect,
                AxisSpec::new(Scale::log(PULL_OFF_X.0, PULL_OFF_X.1), X_PULL),
                AxisSpec::new(y, Y_PULL),
            )
        };
        let cyl = pull((110.0, 590.0, 570.0, 990.0), Scale::lin(0.8, 5.0));
        pull_off_panel(c, &cyl, d, Indenter::Cylinder)?;
        cyl.tag(c, "(c)")?;
        title(c, &cyl, "cylinder, pull-off (load control)")?;
        let sph = pull((720.0, 590.0, 1180.0, 990.0), Scale::lin(0.6, 2.2));
        pull_off_panel(c, &sph, d, Indenter::Sphere)?;
        sph.tag(c, "(d)")?;
        title(c, &sph, "sphere, pull-off (load control)")?;
        let mut entries: Vec<(Glyph, String)> = LAYER_TENSIONS
            .iter()
            .zip(COLORS)
            .map(|(s, color)| {
                (
                    Glyph::Line(LineStyle::solid(color, 2.0)),
                    format!("$S$ = {}", pretty(*s)),
                )
            })
            .collect();
        entries.extend([
            (
                Glyph::Line(LineStyle::solid(BLACK, 2.0)),
                "bonded, $ν$ = 1/2".to_string(),
            ),
            (
                Glyph::Line(LineStyle::dashed(BLACK, 2.0)),
                "sliding base".to_string(),
            ),
            (
                Glyph::Line(LineStyle::dotted(BLACK, 1.6)),
                "half-space ($T$ → ∞)".to_string(),
            ),
            (
                Glyph::Line(LineStyle::solid(GREY, 1.4)),
                "thin, bonded: JKR + lubrication".to_string(),
            ),
            (
                Glyph::Line(LineStyle::dashed(GREY, 1.4)),
                "thin, sliding: JKR + Winkler".to_string(),
            ),
        ]);
        a.legend(
            c,
            &entries,
            Corner::LowerRight,
            (10.0, 10.0),
            plot::LEGEND_FONT,
        )?;
        let omegas: Vec<(Glyph, String)> = PULL_OFF_OMEGAS
            .iter()
            .zip(OMEGA_COLORS)
            .map(|(w, color)| {
                (
                    Glyph::Line(LineStyle::solid(color, 2.0)),
                    format!("$ω$ = {}", pretty(*w)),
                )
            })
            .chain([
                (
                    Glyph::Line(LineStyle::dotted(BLACK, 1.6)),
                    "half-space ($t$ → ∞)".to_string(),
                ),
                (
                    Glyph::Line(LineStyle::solid(GREY, 1.4)),
                    format!("thin, JKR ($ω$ = {})", pretty(PULL_OFF_OMEGAS[0])),
                ),
            ])
            .collect();
        cyl.legend(
            c,
            &omegas,
            Corner::UpperRight,
            (10.0, 10.0),
            plot::LEGEND_FONT,
        )?;
        Ok(())
    })?;

    let mut series = Vec::new();
    for (panel, curves, lubrication, winkler) in [
        ("main", &d.curves, &d.lubrication, &d.winkler),
        (
            "b",
            &d.sphere_curves,
            &d.sphere_lubrication,
            &d.sphere_winkler,
        ),
    ] {
        for curve in curves {
            series.push(Series::new(
                panel,
                format!("{} S={}", curve.base, short(curve.tension)),
                X_MAIN,
                Y_MAIN,
                curve.points.clone(),
            ));
        }
        for curve in curves.iter().filter(|c| c.base == Base::Bonded) {
            series.push(Series::new(
                panel,
                format!("half-space S={}", short(curve.tension)),
                X_MAIN,
                Y_MAIN,
                vec![
                    (THICKNESS_RANGE.0, curve.half_space),
                    (THICKNESS_RANGE.1, curve.half_space),
                ],
            ));
        }
        series.push(Series::new(
            panel,
            "thin bonded JKR (lubrication)",
            X_MAIN,
            Y_MAIN,
            lubrication.clone(),
        ));
        series.push(Series::new(
            panel,
            "thin sliding JKR (Winkler)",
            X_MAIN,
            Y_MAIN,
            winkler.clone(),
        ));
    }
    for (panel, ind) in [("c", Indenter::Cylinder), ("d", Indenter::Sphere)] {
        for curve in d.pull_off.iter().filter(|k| k.indenter == ind) {
            series.push(Series::new(
                panel,
                format!("{} omega={}", curve.base, short(curve.omega)),
                X_PULL,
                Y_PULL,
                curve.points.clone(),
            ));
            if curve.base == Base::Bonded {
                series.push(Series::new(
                    panel,
                    format!("half-space omega={}", short(curve.omega)),
                    X_PULL,
                    Y_PULL,
                    vec![
                        (PULL_OFF_X.0, curve.half_space),
                        (PULL_OFF_X.1, curve.half_space),
                    ],
                ));
            }
        }
        for thin in d.thin_pull_off.iter().filter(|k| k.indenter == ind) {
            series.push(Series::new(
                panel,
                format!("thin {} JKR omega={}", thin.base, short(PULL_OFF_OMEGAS[0])),
                X_PULL,
                Y_PULL,
                thin.points.clone(),
            ));
        }
    }
    Ok(Figure {
        name: "fig6",
        title: "Beyond the paper: contact and pull-off on an elastic layer",
        caption: format!(
            "An elastic layer of thickness *t* on a rigid base (not in the paper; \
             `docs/layers.md`): an incompressible layer bonded to its base (solid) and one that \
             slides on it (dashed), both with *ν* = 1/2. (a, b) Without external load, the \
             contact size in the scaling of *A*, 1/*A* = *ℓ*/[*R*(2*W*/*γ*)^{{1/2}}], against \
             the thickness number *T* = *t*/*ℓ* for *S* = {list}, the cylinder (a) and the \
             sphere (b); {n} values of *T* from 10^{{−2}} to 10^{{4}} per curve. Thick layers \
             reach the half-space (dotted, the paper's eq. 9 and its sphere analogue); thin \
             layers are stiffer and the contact shrinks. For *S* ≪ *T* ≪ 1 the JKR laws on a \
             thin layer hold (grey, at *S* = {s0}): lubrication on the bonded incompressible \
             layer, 1/*A* ∝ *S*^{{1/2}}*T*^{{3/2}}, a Winkler foundation on the sliding one, \
             1/*A* ∝ *S*^{{1/2}}*T*^{{1/2}} (`docs/layers-derivation.md` §6). (c, d) The \
             pull-off force under load control, in units of the half-space JKR force, against \
             the thickness in units of the JKR size *ℓ*_{{*}} (on a layer *f*_{{c}}/*f*_{{JKR}} \
             depends on *ω* and *t*/*ℓ*_{{*}} only; `elastocap pulloff-sweep \
             --thickness-ratio`), for *ω* = {omegas}: each point a full pull-off search on the \
             layer. Thick layers reach the half-space value at that *ω* (dotted); thin layers \
             raise the pull-off force, towards the thin-layer JKR laws (grey, at *ω* = {w0}): \
             the cylinder's grows like (*t*/*ℓ*_{{*}})^{{−1/2}} (bonded) or ^{{−1/4}} \
             (sliding), the sphere's tends to 2 (bonded) or 4/3 (sliding) times the JKR force. \
             *μ* is the layer's effective modulus *E*/(4(1 − *ν*^{{2}})).",
            list = LAYER_TENSIONS
                .iter()
                .map(|&s| pretty(s))
                .collect::<Vec<_>>()
                .join(", "),
            n = d.curves.first().map_or(0, |c| c.points.len()),
            s0 = pretty(LAYER_TENSIONS[0]),
            omegas = PULL_OFF_OMEGAS
                .iter()
                .map(|&w| pretty(w))
                .collect::<Vec<_>>()
                .join(", "),
            w0 = pretty(PULL_OFF_OMEGAS[0]),
        ),
        svg,
        series,
    })
}
