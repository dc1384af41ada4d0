//! Fig. 1: contact profiles h(x) under the indenter, (a) a stiff contact (S ≪ 1, JKR regime)
//! with a zoom of the edge showing the wetting angle, (b) a soft contact (S ~ 1).

use crate::plot::{
    draw_svg, Anchor, Axes, AxisSpec, Canvas, Corner, Glyph, LineStyle, Scale, BLACK,
};
use crate::{pretty, short, Figure, Series};
use anyhow::Result;
use elastocap::{log_space, solve_cylinder, Condition};

/// S of the stiff contact, panel (a).
pub const STIFF_TENSION: f64 = 1e-2;
/// S of the soft contact, panel (b).
pub const SOFT_TENSION: f64 = 1.0;
/// Half-width of the plotted window, in units of ℓ.
const X_MAX: f64 = 2.5;

/// One panel: a zero-load cylinder contact.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfilePanel {
    /// Surface tension number `S`.
    pub tension: f64,
    /// Adhesion number `A` at zero load.
    pub adhesion: f64,
    /// Indentation `δ = −H(0)` (units `ℓ²/R`, far-field gauge `H → 0`).
    pub indentation: f64,
    /// Height at the edge, `H(1)`.
    pub edge_height: f64,
    /// The surface `(X, H(X))` for `X ∈ [−2.5, 2.5]` (symmetric), edge layer resolved.
    pub surface: Vec<(f64, f64)>,
    /// The indenter `(X, X²/2 − δ)` on the same window.
    pub indenter: Vec<(f64, f64)>,
    /// Zoom window `[X₀, X₁]` around the edge `X = 1` (`[1 − 2S, 1 + 6S]`).
    pub zoom: (f64, f64),
    /// The surface in the zoom window.
    pub zoom_surface: Vec<(f64, f64)>,
    /// The indenter in the zoom window.
    pub zoom_indenter: Vec<(f64, f64)>,
}

/// The data of Fig. 1.
#[derive(Clone, Debug, PartialEq)]
pub struct Fig1Data {
    /// (a) the stiff contact, `S` = [`STIFF_TENSION`].
    pub stiff: ProfilePanel,
    /// (b) the soft contact, `S` = [`SOFT_TENSION`].
    pub soft: ProfilePanel,
}

fn panel(s: f64) -> Result<ProfilePanel> {
    let sol = solve_cylinder(s, Condition::Load(0.0))?;
    let delta = sol.indentation();
    let parabola = |x: f64| 0.5 * x * x - delta;
    // right half: inside uniform, outside log-spaced in X − 1 (edge layer) merged with uniform
    let mut right: Vec<(f64, f64)> = (0..50)
        .map(|i| {
            let x = f64::from(i) / 50.0;
            (x, parabola(x))
        })
        .collect();
    right.push((1.0, sol.edge_height()));
    let mut gaps = log_space(1e-5 * s.min(1.0), X_MAX - 1.0, 120);
    gaps.extend((1..60).map(|i| f64::from(i) * (X_MAX - 1.0) / 60.0));
    gaps.sort_by(f64::total_cmp);
    gaps.dedup();
    for gap in gaps {
        let p = sol.evaluate_gap(gap)?;
        right.push((p.x, p.height));
    }
    let mut surface: Vec<(f64, f64)> = right.iter().rev().map(|&(x, h)| (-x, h)).collect();
    surface.extend(right.iter().skip(1).copied());
    let indenter = (0..=200)
        .map(|i| {
            let x = -X_MAX + 2.0 * X_MAX * f64::from(i) / 200.0;
            (x, parabola(x))
        })
        .collect();
    let zoom = (1.0 - 2.0 * s, 1.0 + 6.0 * s);
    let mut zoom_surface: Vec<(f64, f64)> = (0..20)
        .map(|i| {
            let x = zoom.0 + (1.0 - zoom.0) * f64::from(i) / 20.0;
            (x, parabola(x))
        })
        .collect();
    zoom_surface.push((1.0, sol.edge_height()));
    let mut zgaps = log_space(1e-5 * s, zoom.1 - 1.0, 60);
    zgaps.extend((1..40).map(|i| f64::from(i) * (zoom.1 - 1.0) / 40.0));
    zgaps.sort_by(f64::total_cmp);
    zgaps.dedup();
    for gap in zgaps {
        let p = sol.evaluate_gap(gap)?;
        zoom_surface.push((p.x, p.height));
    }
    let zoom_indenter = (0..=40)
        .map(|i| {
            let x = zoom.0 + (zoom.1 - zoom.0) * f64::from(i) / 40.0;
            (x, parabola(x))
        })
        .collect();
    Ok(ProfilePanel {
        tension: s,
        adhesion: sol.adhesion,
        indentation: delta,
        edge_height: sol.edge_height(),
        surface,
        indenter,
        zoom,
        zoom_surface,
        zoom_indenter,
    })
}

/// Computes Fig. 1 (two zero-load cylinder solutions).
pub fn fig1_data() -> Result<Fig1Data> {
    Ok(Fig1Data {
        stiff: panel(STIFF_TENSION)?,
        soft: panel(SOFT_TENSION)?,
    })
}

const X_LABEL: &str = "$x$/$ℓ$";
const Y_LABEL: &str = "$h R$/$ℓ$^{2}";
const SOLID: (u8, u8, u8) = (200, 222, 242);
const INDENTER: (u8, u8, u8) = (215, 215, 215);
const INDENTER_EDGE: (u8, u8, u8) = (90, 90, 90);

/// Draws the indenter (filled above its profile), the solid (filled below the surface) and the
/// surface.
fn draw_contact(
    c: &Canvas<'_>,
    axes: &Axes,
    surface: &[(f64, f64)],
    indenter: &[(f64, f64)],
    surface_width: f64,
) -> Result<()> {
    let (ymin, ymax) = (axes.y.scale.min, axes.y.scale.max);
    let mut solid = surface.to_vec();
    if let (Some(first), Some(last)) = (surface.first(), surface.last()) {
        solid.push((last.0, ymin));
        solid.push((first.0, ymin));
    }
    axes.fill(c, &solid, SOLID, 1.0)?;
    let mut body = indenter.to_vec();
    if let (Some(first), Some(last)) = (indenter.first(), indenter.last()) {
        body.push((last.0, ymax));
        body.push((first.0, ymax));
    }
    axes.fill(c, &body, INDENTER, 1.0)?;
    axes.curve(c, indenter, &LineStyle::solid(INDENTER_EDGE, 1.2))?;
    axes.curve(c, surface, &LineStyle::solid(BLACK, surface_width))?;
    Ok(())
}

/// Marks the wetting angle θ at the contact line of a zoom: tangents of the indenter and of the
/// free surface, and the arc between them through the elastic solid.
fn wetting_angle(c: &Canvas<'_>, axes: &Axes, p: &ProfilePanel) -> Result<()> {
    let edge = (1.0, p.edge_height);
    let span = p.zoom.1 - p.zoom.0;
    let Some(p0) = axes.at(edge) else {
        return Ok(());
    };
    // inward along the indenter (slope 1) and outward along the surface (slope 1 − A)
    let inward = (1.0 - 0.12 * span, p.edge_height - 0.12 * span);
    let outward = (
        1.0 + 0.12 * span,
        p.edge_height + (1.0 - p.adhesion) * 0.12 * span,
    );
    let (Some(pi), Some(po)) = (axes.at(inward), axes.at(outward)) else {
        return Ok(());
    };
    let dir = |q: (f64, f64)| {
        let (dx, dy) = (q.0 - p0.0, q.1 - p0.1);
        let n = dx.hypot(dy);
        (dx / n, dy / n)
    };
    let (d1, d2) = (dir(pi), dir(po));
    let tangent = LineStyle::dashed((60, 60, 60), 1.0);
    c.polyline(&[p0, (p0.0 + 70.0 * d2.0, p0.1 + 70.0 * d2.1)], &tangent)?;
    // angles in pixel space (y down): from the outward surface tangent to the inward indenter
    // tangent, counter-clockwise on screen = increasing angle, through "down" (the solid)
    let a2 = d2.1.atan2(d2.0);
    let mut a1 = d1.1.atan2(d1.0);
    if a1 < a2 {
        a1 += std::f64::consts::TAU;
    }
    let r = 26.0;
    let arc: Vec<(f64, f64)> = (0..=40)
        .map(|i| {
            let t = a2 + (a1 - a2) * f64::from(i) / 40.0;
            (p0.0 + r * t.cos(), p0.1 + r * t.sin())
        })
        .collect();
    c.polyline(&arc, &LineStyle::solid(BLACK, 1.1))?;
    let mid = 0.5 * (a1 + a2);
    c.text(
        "$θ$",
        (p0.0 + (r + 15.0) * mid.cos(), p0.1 + (r + 15.0) * mid.sin()),
        16.0,
        Anchor::CENTER,
        false,
        BLACK,
    )?;
    Ok(())
}

fn axes_for(rect: (f64, f64, f64, f64), y: (f64, f64)) -> Axes {
    Axes::new(
        rect,
        AxisSpec::new(Scale::lin(-X_MAX, X_MAX), X_LABEL).with_target(5),
        AxisSpec::new(Scale::lin(y.0, y.1), Y_LABEL).with_target(6),
    )
}

/// Draws Fig. 1.
pub(crate) fn figure(d: &Fig1Data) -> Result<Figure> {
    let svg = draw_svg(960.0, 1040.0, |c| {
        // (a) stiff contact
        let a = axes_for((100.0, 44.0, 930.0, 560.0), (-1.4, 1.2));
        draw_contact(c, &a, &d.stiff.surface, &d.stiff.indenter, 1.6)?;
        a.frame(c)?;
        a.tag(c, "(a)")?;
        c.text(
            &format!(
                "stiff contact, $γ$/$μ$ ≪ $ℓ$:  $S$ = {},  $A$ = {:.2}",
                pretty(d.stiff.tension),
                d.stiff.adhesion
            ),
            (a.left + 44.0, a.top - 8.0),
            16.0,
            Anchor::LEFT_BOTTOM,
            false,
            BLACK,
        )?;
        // zoom window in the main panel
        let p = &d.stiff;
        let zy = zoom_range(p);
        let (Some(z0), Some(z1)) = (a.at((p.zoom.0, zy.0)), a.at((p.zoom.1, zy.1))) else {
            anyhow::bail!("zoom window outside panel (a)");
        };
        let mark = LineStyle::solid(BLACK, 0.9);
        let (zx0, zy0, zx1, zy1) = (z0.0 - 3.0, z1.1 - 3.0, z1.0 + 3.0, z0.1 + 3.0);
        c.stroke_rect(zx0, zy0, zx1, zy1, &mark)?;
        let zoom = Axes::new(
            (700.0, 322.0, 912.0, 490.0),
            AxisSpec::new(Scale::lin(p.zoom.0, p.zoom.1), "$x$/$ℓ$").with_target(4),
            AxisSpec::new(Scale::lin(zy.0, zy.1), "").with_target(3),
        )
        .inset_fonts();
        let connector = LineStyle::solid((120, 120, 120), 0.7);
        c.polyline(&[(zx0, zy1), (zoom.left, zoom.top)], &connector)?;
        c.polyline(&[(zx1, zy1), (zoom.right, zoom.top)], &connector)?;
        zoom.clear_background(c, (52.0, 8.0, 16.0, 44.0))?;
        draw_contact(c, &zoom, &p.zoom_surface, &p.zoom_indenter, 1.8)?;
        wetting_angle(c, &zoom, p)?;
        zoom.frame(c)?;

        // (b) soft contact
        let b = axes_for((100.0, 650.0, 930.0, 970.0), (-0.6, 1.0));
        draw_contact(c, &b, &d.soft.surface, &d.soft.indenter, 1.6)?;
        b.frame(c)?;
        b.tag(c, "(b)")?;
        c.text(
            &format!(
                "soft contact, $γ$/$μ$ ~ $ℓ$:  $S$ = {},  $A$ = {:.2}",
                pretty(d.soft.tension),
                d.soft.adhesion
            ),
            (b.left + 44.0, b.top - 8.0),
            16.0,
            Anchor::LEFT_BOTTOM,
            false,
            BLACK,
        )?;
        b.legend(
            c,
            &[
                (Glyph::Patch(INDENTER), "rigid indenter".to_string()),
                (Glyph::Patch(SOLID), "elastic solid".to_string()),
                (
                    Glyph::Line(LineStyle::solid(BLACK, 1.6)),
                    "surface $h$($x$), numerics".to_string(),
                ),
            ],
            Corner::LowerRight,
            (10.0, 10.0),
            13.0,
        )?;
        Ok(())
    })?;
    let mut series = Vec::new();
    for (tag, p) in [("a", &d.stiff), ("b", &d.soft)] {
        let s = short(p.tension);
        series.push(Series::new(
            tag,
            format!("surface S={s}"),
            X_LABEL,
            Y_LABEL,
            p.surface.clone(),
        ));
        series.push(Series::new(
            tag,
            format!("indenter S={s}"),
            X_LABEL,
            Y_LABEL,
            p.indenter.clone(),
        ));
    }
    series.push(Series::new(
        "a-zoom",
        format!("surface S={}", short(d.stiff.tension)),
        X_LABEL,
        Y_LABEL,
        d.stiff.zoom_surface.clone(),
    ));
    series.push(Series::new(
        "a-zoom",
        format!("indenter S={}", short(d.stiff.tension)),
        X_LABEL,
        Y_LABEL,
        d.stiff.zoom_indenter.clone(),
    ));
    Ok(Figure {
        name: "fig1",
        title: "Adhesive contact between an elastic layer and a rigid indenter",
        caption: format!(
            "Adhesive contact between an elastic layer and a rigid (cylindrical) indenter at \
             zero load. (a) Stiff contact, the elasto-capillary length *γ*/*μ* is much smaller \
             than the contact size *ℓ* (*S* = {s_a}, *A* = {a_a:.2}). (b) Soft contact, *γ*/*μ* \
             is comparable to *ℓ* (*S* = {s_b}, *A* = {a_b:.2}). Profiles *h*(*x*) are solutions \
             of the local contact theory (eq. 9), in units of *ℓ*^{{2}}/*R* against *x*/*ℓ*, so \
             the vertical scale is stretched by *R*/*ℓ*. The upper case is in the classical JKR \
             regime, for which a narrow, universal zone of width ~*Sℓ* is governed by a \
             wetting angle *θ*, regularizing the crack singularity (inset: the edge region \
             {z0:.2} ≤ *x*/*ℓ* ≤ {z1:.2}, where the free surface leaves the indenter with the \
             slope jump *A*; the angle is stretched like the profile).",
            s_a = pretty(d.stiff.tension),
            a_a = d.stiff.adhesion,
            s_b = pretty(d.soft.tension),
            a_b = d.soft.adhesion,
            z0 = d.stiff.zoom.0,
            z1 = d.stiff.zoom.1,
        ),
        svg,
        series,
    })
}

/// Height range of the zoom: the surface and the indenter in the window, with a margin.
fn zoom_range(p: &ProfilePanel) -> (f64, f64) {
    let lo = p
        .zoom_surface
        .iter()
        .map(|q| q.1)
        .fold(f64::INFINITY, f64::min);
    let hi = p
        .zoom_indenter
        .iter()
        .map(|q| q.1)
        .fold(f64::NEG_INFINITY, f64::max);
    let m = 0.12 * (hi - lo);
    (lo - m, hi + m)
}
