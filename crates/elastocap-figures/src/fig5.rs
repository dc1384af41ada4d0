//! Fig. 5: matching the inner similarity solution 𝓗' to the singular outer solutions H₀'/A of
//! the cylinder and the sphere at S = 10⁻⁴, at the pull-off load; inset: the sphere's JKR law.

use crate::plot::{
    self, draw_svg, Axes, AxisSpec, Corner, Glyph, LineStyle, Marker, MarkerShape, Scale, BLACK,
    BLUE, GREY, RED,
};
use crate::{Figure, Series};
use anyhow::Result;
use elastocap::asymptotics::{
    cylinder_jkr_adhesion, cylinder_outer_slope, sphere_jkr_adhesion, sphere_jkr_load,
    sphere_jkr_pull_off, sphere_outer_slope, CYLINDER_PULL_OFF_LOAD, SPHERE_PULL_OFF_LOAD,
};
use elastocap::collapse::pull_off_at;
use elastocap::{log_space, similarity, solve_cylinder, Condition, Cylinder};

/// Surface tension number of the matching.
pub const TENSION: f64 = 1e-4;
/// Range of ζ of the main panel.
const ZETA_RANGE: (f64, f64) = (1e-4, 1e5);

/// The data of Fig. 5. The main panel plots `−H'/A` (all slopes are negative outside the
/// contact) against `ζ = (X − 1)/S`.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig5Data {
    /// `S = 10⁻⁴`.
    pub tension: f64,
    /// Load of the cylinder's outer solution, its JKR pull-off value `F = −3`.
    pub cylinder_load: f64,
    /// Load of the 2-D numerics: the numerical pull-off load of the material whose pull-off is
    /// at `S` (`elastocap::collapse::pull_off_at`), close to −3.
    pub cylinder_pull_off_load: f64,
    /// `A` of the 2-D numerics at pull-off.
    pub cylinder_adhesion: f64,
    /// `A` of the cylinder's outer solution from the matching `K = A S^{1/2}/π` (eq. 15).
    pub cylinder_matched_adhesion: f64,
    /// Load of the sphere, its JKR pull-off value `F = −1`.
    pub sphere_load: f64,
    /// `A` of the sphere's outer solution from the matching (eq. 16).
    pub sphere_matched_adhesion: f64,
    /// `(ζ, −𝓗'(ζ))`.
    pub similarity: Vec<(f64, f64)>,
    /// `(ζ, −H₀'(X)/A)` for the cylinder (eq. 10 with `K = (1 − F)/2^{3/2}`).
    pub cylinder_outer: Vec<(f64, f64)>,
    /// `(ζ, −H₀'(X)/A)` for the sphere (`K = 2^{3/2}(1 − F)/(3π)`).
    pub sphere_outer: Vec<(f64, f64)>,
    /// `(ζ, −u(X)/A)` of the 2-D numerics.
    pub numerics: Vec<(f64, f64)>,
    /// Inset: `(f₃D/|f_c|, ℓ/ℓ_c)` from eq. 16 along a material family.
    pub jkr_law: Vec<(f64, f64)>,
    /// Inset: the pull-off point `(−1, 1)`.
    pub pull_off: (f64, f64),
}

/// The sphere's JKR law (eq. 16) scaled by the pull-off values:
/// `f₃D/|f_c| = L³ − 2 L^{3/2}` with `L = ℓ/ℓ_c`, `f_c = −(3/2)πWR`,
/// `ℓ_c³ = 9πWR²/(32μ)`.
pub fn jkr_sphere_load(l: f64) -> f64 {
    l.powi(3) - 2.0 * l.powf(1.5)
}

/// Computes Fig. 5 (one cylinder solve; the outer solutions and the JKR law in closed form).
pub fn fig5_data() -> Result<Fig5Data> {
    let s = TENSION;
    let cylinder_load = CYLINDER_PULL_OFF_LOAD;
    let sphere_load = SPHERE_PULL_OFF_LOAD;
    // the pull-off point of the material whose pull-off is at S (numerics: F_c ≈ −3)
    let pull = pull_off_at(Cylinder, s)?;
    let sol = solve_cylinder(s, Condition::Adhesion(pull.adhesion))?;
    let a_num = sol.adhesion;
    let a_cyl = cylinder_jkr_adhesion(s, cylinder_load);
    let a_sph = sphere_jkr_adhesion(s, sphere_load);
    let zetas = log_space(ZETA_RANGE.0, ZETA_RANGE.1, 9 * 24 + 1);
    let mut similarity = Vec::new();
    let mut cylinder_outer = Vec::new();
    let mut sphere_outer = Vec::new();
    let mut numerics = Vec::new();
    for &z in &zetas {
        let gap = s * z;
        similarity.push((z, -similarity::h1(z)?));
        cylinder_outer.push((z, -cylinder_outer_slope(gap, cylinder_load) / a_cyl));
        sphere_outer.push((z, -sphere_outer_slope(gap, sphere_load) / a_sph));
        numerics.push((z, -sol.evaluate_gap(gap)?.slope / a_num));
    }
    // the JKR law along the material family through the pull-off point at S = TENSION:
    // ℓ ∝ 1/S, f ∝ F/S³
    let family = sphere_jkr_pull_off(a_sph / s);
    let jkr_law = log_space(0.02, 1.0, 40)
        .into_iter()
        .chain(log_space(1.0, 2.0, 40).into_iter().skip(1))
        .map(|l| {
            let tension = family.tension / l;
            let load = sphere_jkr_load(tension, family.adhesion / family.tension * tension);
            (load * l.powi(3) / -SPHERE_PULL_OFF_LOAD, l)
        })
        .collect();
    Ok(Fig5Data {
        tension: s,
        cylinder_load,
        cylinder_pull_off_load: sol.load,
        cylinder_adhesion: a_num,
        cylinder_matched_adhesion: a_cyl,
        sphere_load,
        sphere_matched_adhesion: a_sph,
        similarity,
        cylinder_outer,
        sphere_outer,
        numerics,
        jkr_law,
        pull_off: (-1.0, 1.0),
    })
}

const X_MAIN: &str = "$ζ$ = ($x$ − $ℓ$)/($Sℓ$)";
const Y_MAIN: &str = "−ℋ′($ζ$),  −$H$′/$A$";
const X_INSET: &str = "$f$_{3D}/|$f$_{c}|";
const Y_INSET: &str = "$ℓ$/$ℓ$_{c}";

/// Draws Fig. 5.
pub(crate) fn figure(d: &Fig5Data) -> Result<Figure> {
    let inner = LineStyle::dashed(RED, 2.4);
    let cylinder = LineStyle::dashed(GREY, 2.0);
    let sphere = LineStyle::dotted(BLUE, 2.4);
    let numerics = LineStyle::solid(BLACK, 1.5);
    let svg = draw_svg(960.0, 720.0, |c| {
        let main = Axes::new(
            (110.0, 24.0, 932.0, 638.0),
            AxisSpec::new(Scale::log(ZETA_RANGE.0, ZETA_RANGE.1), X_MAIN),
            AxisSpec::new(Scale::log(1e-5, 3.0), Y_MAIN),
        );
        main.curve(c, &d.numerics, &numerics)?;
        main.curve(c, &d.cylinder_outer, &cylinder)?;
        main.curve(c, &d.sphere_outer, &sphere)?;
        main.curve(c, &d.similarity, &inner)?;
        main.frame(c)?;
        main.legend(
            c,
            &[
                (
                    Glyph::Line(inner),
                    "−ℋ′($ζ$): inner, similarity solution".to_string(),
                ),
                (
                    Glyph::Line(cylinder),
                    "−$H$_{0}′/$A$: outer, cylinder".to_string(),
                ),
                (
                    Glyph::Line(sphere),
                    "−$H$_{0}′/$A$: outer, sphere".to_string(),
                ),
                (
                    Glyph::Line(numerics),
                    format!(
                        "−$H$′/$A$: 2-D numerics ($S$ = 10^{{−4}}, $F$_{{2D}} = {})",
                        plot::minus(&format!("{:.3}", d.cylinder_pull_off_load))
                    ),
                ),
            ],
            Corner::UpperRight,
            (14.0, 14.0),
            plot::LEGEND_FONT,
        )?;

        let inset = Axes::new(
            (200.0, 388.0, 440.0, 560.0),
            AxisSpec::new(Scale::lin(-1.25, 2.0), X_INSET).with_target(4),
            AxisSpec::new(Scale::lin(0.0, 2.0), Y_INSET).with_target(2),
        )
        .inset_fonts();
        inset.clear_background(c, (62.0, 10.0, 10.0, 48.0))?;
        inset.curve(
            c,
            &[(0.0, 0.0), (0.0, 2.0)],
            &LineStyle::solid((200, 200, 200), 0.8),
        )?;
        inset.curve(c, &d.jkr_law, &LineStyle::solid(BLACK, 1.5))?;
        inset.markers(
            c,
            &[d.pull_off],
            &Marker::open(MarkerShape::Circle, BLACK, 5.0),
        )?;
        inset.frame(c)?;
        Ok(())
    })?;
    let series = vec![
        Series::new(
            "main",
            "inner -H'(zeta) similarity",
            X_MAIN,
            Y_MAIN,
            d.similarity.clone(),
        ),
        Series::new(
            "main",
            "outer cylinder -H0'/A (F=-3)",
            X_MAIN,
            Y_MAIN,
            d.cylinder_outer.clone(),
        ),
        Series::new(
            "main",
            "outer sphere -H0'/A (F=-1)",
            X_MAIN,
            Y_MAIN,
            d.sphere_outer.clone(),
        ),
        Series::new(
            "main",
            "2-D numerics -u/A (S=1e-4 at pull-off)",
            X_MAIN,
            Y_MAIN,
            d.numerics.clone(),
        ),
        Series::new(
            "inset",
            "JKR law eq. 16",
            X_INSET,
            Y_INSET,
            d.jkr_law.clone(),
        ),
        Series::new("inset", "pull-off", X_INSET, Y_INSET, vec![d.pull_off]),
    ];
    Ok(Figure {
        name: "fig5",
        title: "Matched asymptotics: the adhesion laws",
        caption: format!(
            "Matching the asymptotes of the similarity solution ℋ′ (red, dashed) to the \
             singular outer solutions *H*_{{0}}′/*A* for the cylinder (grey dashed) or the \
             sphere (blue dotted); all slopes are negative and plotted as −*H*′/*A* against \
             *ζ* = (*x* − *ℓ*)/(*Sℓ*). The solid black line shows the 2-D numerics: it follows \
             *H*_{{0}}′ on large scales, switching to ℋ′ on small scales. The matching was done \
             for *S* = 10^{{−4}}, with the external load at the critical value for pull-off: \
             *F*_{{2D}} = −3 for the cylinder's outer solution (*A* = {a_cyl:.2} from eq. 15) \
             and *F*_{{3D}} = −1 for the sphere's (*A* = {a_sph:.2} from eq. 16); the numerics \
             are at the numerical pull-off point of the material whose pull-off is at \
             *S* = 10^{{−4}}, *F*_{{2D}} = {f_num}, *A* = {a_num:.2}. On small scales the \
             outer solutions of both geometries share the asymptote 1/(π*ζ*^{{1/2}}) of the \
             inner one: the matching *K* = *AS*^{{1/2}}/π gives the adhesion laws. \
             Inset: *ℓ* against *f*_{{3D}} given by eq. 16, scaled by the critical values \
             *f*_{{c}} = −(3/2)π*WR* and *ℓ*_{{c}}, *f*_{{3D}}/|*f*_{{c}}| = (*ℓ*/*ℓ*_{{c}})^{{3}} − \
             2(*ℓ*/*ℓ*_{{c}})^{{3/2}}; the circle marks pull-off.",
            a_num = d.cylinder_adhesion,
            f_num = plot::minus(&format!("{:.4}", d.cylinder_pull_off_load)),
            a_cyl = d.cylinder_matched_adhesion,
            a_sph = d.sphere_matched_adhesion,
        ),
        svg,
        series,
    })
}
