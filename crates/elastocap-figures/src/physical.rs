//! Charts of the physical (SI-unit) results of `elastocap::physical` and `elastocap::fit`, in
//! the style of the paper's figures, built with the public chart API [`crate::plot`]: the load
//! curve ([`curve_chart`]), the pull-off force against the elastocapillary number
//! ([`sweep_chart`]) and a fit against its data ([`fit_chart`]). The command line's `--plot`
//! options of `curve`, `pulloff-sweep` and `fit` draw these.
//!
//! ```no_run
//! use elastocap::physical::{load_curve, CurveOptions, Indenter, Material, Options};
//! let m = Material::new(1e-3, 1e4, 0.05, 0.002)?;
//! let opts = Options::default();
//! let curve = load_curve(Indenter::Sphere, &m, &CurveOptions::default(), &opts)?;
//! let chart = elastocap_figures::physical::curve_chart(Indenter::Sphere, &m, &opts, &curve);
//! let (svg, png) = chart.svg_and_png()?;
//! # let _ = (svg, png);
//! # Ok::<(), anyhow::Error>(())
//! ```

use crate::plot::{
    Axis, Chart, LegendPosition, LineStyle, Marker, MarkerShape, Panel, Series, BLACK, BLUE, GREEN,
    GREY, ORANGE, RED,
};
use elastocap::fit::{FitData, FitResult};
use elastocap::physical::{
    omega, Contact, Control, ForceCurve, ForcePoint, Indenter, LoadCurve, Material, Options,
    PullOff,
};

/// The factor (a power of 1000) and SI prefix in which values up to `max_abs` read 1 … 999.
fn si_prefix(max_abs: f64) -> (f64, &'static str) {
    const PREFIXES: [&str; 9] = ["f", "p", "n", "µ", "m", "", "k", "M", "G"];
    if !(max_abs.is_finite() && max_abs > 0.0) {
        return (1.0, "");
    }
    let k = ((max_abs.log10() / 3.0 + 1e-9).floor() as i32).clamp(-5, 3);
    (10f64.powi(3 * k), PREFIXES[(k + 5) as usize])
}

/// The largest finite absolute value.
fn max_abs(values: impl IntoIterator<Item = f64>) -> f64 {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(0.0, |a, v| a.max(v.abs()))
}

/// `v` with `digits` significant digits, trailing zeros removed, a proper minus sign.
fn sig(v: f64, digits: i32) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let decimals = (digits - 1 - v.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    s.replace('-', "−")
}

/// A quantity with an SI prefix, e.g. `50 mN/m`.
fn quantity(v: f64, unit: &str) -> String {
    let (f, p) = si_prefix(v.abs());
    format!("{} {p}{unit}", sig(v / f, 3))
}

/// A dimensionless number: decimals in [1e-3, 1e4), else `m×10^{e}` (rich text).
fn number(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-3..1e4).contains(&v.abs()) {
        return sig(v, 3);
    }
    let e = v.abs().log10().floor() as i32;
    format!(
        "{}×10^{{{}}}",
        sig(v / 10f64.powi(e), 3),
        e.to_string().replace('-', "−")
    )
}

/// `Sphere` or `Cylinder` (titles).
fn geometry_title(ind: Indenter) -> &'static str {
    match ind {
        Indenter::Sphere => "Sphere",
        Indenter::Cylinder => "Cylinder",
    }
}

/// `R = …, μ = …, γ = …, W = …, ω = …` (rich text).
fn material_line(ind: Indenter, m: &Material) -> String {
    format!(
        "$R$ = {}, $μ$ = {}, $γ$ = {}, $W$ = {}, $ω$ = {}",
        quantity(m.radius, "m"),
        quantity(m.shear_modulus, "Pa"),
        quantity(m.surface_tension, "N/m"),
        quantity(m.work_of_adhesion, "J/m²"),
        number(omega(ind, m))
    )
}

/// The axis label of the contact size, in `prefix`m.
fn size_label(ind: Indenter, prefix: &str) -> String {
    match ind {
        Indenter::Sphere => format!("contact radius $ℓ$ ({prefix}m)"),
        Indenter::Cylinder => format!("contact half-width $ℓ$ ({prefix}m)"),
    }
}

/// The axis label of the load, in `prefix`N or `prefix`N/m.
fn load_label(ind: Indenter, prefix: &str) -> String {
    match ind {
        Indenter::Sphere => format!("load $f$ ({prefix}N)"),
        Indenter::Cylinder => format!("load per length $f$ ({prefix}N/m)"),
    }
}

/// `curve --plot`: the load against contact size and against indentation (two panels sharing
/// the load axis), the branches by their stability (stable under load control solid,
/// displacement-stable only dashed blue, unstable dashed), the pull-off points marked; when the
/// adhesive range is small on the whole curve a second row magnifies it. `opts` names the
/// cylinder's indentation gauge (`reference_length`).
pub fn curve_chart(ind: Indenter, m: &Material, opts: &Options, c: &LoadCurve) -> Chart {
    let (lf, lp) = si_prefix(max_abs(c.points.iter().map(|p| p.contact_size)));
    let (ff, fp) = si_prefix(max_abs(c.points.iter().map(|p| p.load)));
    let (df, dp) = si_prefix(max_abs(c.points.iter().map(|p| p.indentation)));
    let displacement_defined = c
        .points
        .iter()
        .any(|p| p.stable_displacement_control.is_some());
    // 0: stable under load control; 1: only under displacement control; 2: unstable
    let category = |p: &Contact| {
        if p.stable_load_control {
            0
        } else if p.stable_displacement_control == Some(true) {
            1
        } else {
            2
        }
    };
    let styles = [
        LineStyle::solid(BLACK, 2.2),
        LineStyle::dashed(BLUE, 2.0),
        LineStyle::dashed(BLACK, 1.8),
    ];
    let labels = [
        "stable under load control",
        "stable under displacement control only",
        if displacement_defined {
            "unstable under both controls"
        } else {
            "unstable under load control"
        },
    ];
    // runs of one category, each ending at the first point of the next (continuous lines)
    let mut runs: Vec<(usize, Vec<&Contact>)> = Vec::new();
    for p in &c.points {
        let k = category(p);
        match runs.last_mut() {
            Some((cat, run)) if *cat == k => run.push(p),
            last => {
                if let Some((_, run)) = last {
                    run.push(p);
                }
                runs.push((k, vec![p]));
            }
        }
    }
    let by_size = |p: &Contact| (p.contact_size / lf, p.load / ff);
    let by_indentation = |p: &Contact| (p.indentation / df, p.load / ff);
    let zero = LineStyle::solid(GREY, 0.8);
    let x_indentation = match (ind, opts.reference_length) {
        (Indenter::Sphere, _) => format!("indentation $δ$ ({dp}m)"),
        (Indenter::Cylinder, Some(l)) => format!(
            "indentation $δ$_{{L}} ({dp}m), far-field point at $L$ = {}",
            quantity(l, "m")
        ),
        (Indenter::Cylinder, None) => {
            format!("indentation $δ$ ({dp}m), moving gauge: no --reference-length")
        }
    };
    let pull_off_marks: Vec<(PullOff, Marker, &str)> = [
        (
            c.pull_off_load,
            Marker::filled(MarkerShape::Circle, RED, 5.5),
            "pull-off, load control",
        ),
        (
            c.pull_off_displacement,
            Marker::filled(MarkerShape::Square, BLUE, 5.5),
            "pull-off, displacement control",
        ),
    ]
    .into_iter()
    .filter_map(|(p, m, name)| p.map(|p| (p, m, name)))
    .collect();
    // one pair of panels (against size, against indentation), optionally zoomed
    let panels = |zoom: Option<(f64, f64)>, tags: [&str; 2]| -> (Panel, Panel) {
        let mut size_panel = Panel::new(
            Axis::linear(size_label(ind, lp)),
            Axis::linear(load_label(ind, fp)),
        )
        .hline(0.0, zero, "")
        .tag(tags[0]);
        let mut indentation_panel = Panel::new(
            Axis::linear(x_indentation.clone()),
            Axis::linear(load_label(ind, fp)),
        )
        .hline(0.0, zero, "")
        .tag(tags[1])
        .legend(LegendPosition::Hidden);
        if let Some((f_lo, f_hi)) = zoom {
            // the part of the curve below f_hi, with some room
            let inside: Vec<&Contact> = c.points.iter().filter(|p| p.load <= f_hi).collect();
            let range = |v: &dyn Fn(&Contact) -> f64| {
                let (a, b) = inside
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                        (a.min(v(p)), b.max(v(p)))
                    });
                let pad = 0.05 * (b - a).max(f64::MIN_POSITIVE);
                (a - pad, b + pad)
            };
            let (l0, l1) = range(&|p| p.contact_size / lf);
            let (d0, d1) = range(&|p| p.indentation / df);
            size_panel.x = size_panel.x.with_range(l0.max(0.0), l1);
            size_panel.y = size_panel.y.with_range(f_lo / ff, f_hi / ff);
            indentation_panel.x = indentation_panel.x.with_range(d0, d1);
            indentation_panel.y = indentation_panel.y.with_range(f_lo / ff, f_hi / ff);
            size_panel = size_panel.legend(LegendPosition::Hidden);
        }
        // legend order: stable, displacement-stable, unstable
        for k in 0..3 {
            let mut label = labels[k];
            for (_, run) in runs.iter().filter(|(cat, _)| *cat == k) {
                size_panel = size_panel.series(Series::line(
                    label,
                    run.iter().map(|p| by_size(p)).collect(),
                    styles[k],
                ));
                indentation_panel = indentation_panel.series(Series::line(
                    label,
                    run.iter().map(|p| by_indentation(p)).collect(),
                    styles[k],
                ));
                label = "";
            }
        }
        for (p, marker, name) in &pull_off_marks {
            let label = format!("{name}: $f$ = {}", quantity(p.force, ind.load_unit()));
            let on_curve = c.points.iter().find(|q| q.contact_size == p.contact_size);
            let (at_size, at_indentation) = match on_curve {
                Some(q) => (by_size(q), Some(by_indentation(q))),
                None => (
                    (p.contact_size / lf, p.force / ff),
                    p.indentation.map(|d| (d / df, p.force / ff)),
                ),
            };
            size_panel = size_panel.series(Series::scatter(label.clone(), vec![at_size], *marker));
            if let Some(q) = at_indentation {
                indentation_panel =
                    indentation_panel.series(Series::scatter(label, vec![q], *marker));
            }
        }
        (size_panel, indentation_panel)
    };
    // a second row zooms on the adhesive range when it is small on the whole curve
    let f_min = c
        .points
        .iter()
        .map(|p| p.load)
        .fold(f64::INFINITY, f64::min)
        .min(c.pull_off_load.map_or(f64::INFINITY, |p| p.force));
    let f_max = c
        .points
        .iter()
        .map(|p| p.load)
        .fold(f64::NEG_INFINITY, f64::max);
    let zoom = (f_min < 0.0 && f_max > 3.0 * f_min.abs())
        .then(|| (f_min - 0.12 * f_min.abs(), 0.6 * f_min.abs()));
    let mut chart = Chart::new()
        .title(format!(
            "{} load curve: {}",
            geometry_title(ind),
            material_line(ind, m)
        ))
        .width(1240.0)
        .columns(2)
        .share_y();
    let tags = if zoom.is_some() {
        ["(a) the whole curve", "(b)"]
    } else {
        ["", ""]
    };
    let (a, b) = panels(None, tags);
    chart = chart.panel(a).panel(b);
    if let Some(z) = zoom {
        let (a, b) = panels(Some(z), ["(c) the adhesive range, magnified", "(d)"]);
        chart = chart.panel(a).panel(b);
    }
    chart
}

/// `force-curve --plot`: the force against the indentation on every segment, stable under both
/// controls solid black, stable under displacement control only dashed blue, unstable under
/// displacement control dashed black; the pull-off points (load control: red circle,
/// displacement control: blue square) and the jump-in points (displacement control: green
/// triangle at δ = 0, load control: orange diamond at f = 0) marked, with their forces in the
/// legend.
pub fn force_curve_chart(ind: Indenter, m: &Material, opts: &Options, c: &ForceCurve) -> Chart {
    let (ff, fp) = si_prefix(max_abs(c.points.iter().map(|p| p.force)));
    let (df, dp) = si_prefix(max_abs(c.points.iter().map(|p| p.indentation)));
    // the vertices of the lines: the points and the marks on each segment (the pull-off under
    // displacement control ends one segment and starts the next), by contact size; the
    // category 0: stable under both controls; 1: under displacement control only; 2: unstable
    // under displacement control
    let pull_load = c.mark("pull_off_load").map(|m| m.contact_size);
    let category = |stable_displacement: bool, load_stable: bool| {
        if !stable_displacement {
            2
        } else if load_stable {
            0
        } else {
            1
        }
    };
    let mut runs: Vec<(usize, Vec<(f64, f64)>)> = Vec::new();
    for (k, seg) in c.segments.iter().enumerate() {
        let mut vertices: Vec<(f64, f64, f64, usize)> = c
            .points
            .iter()
            .filter(|p| p.segment == k)
            .map(|p: &ForcePoint| {
                let cat = category(p.stable_displacement_control, p.stable_load_control);
                (p.contact_size, p.indentation, p.force, cat)
            })
            .collect();
        if vertices.is_empty() {
            continue;
        }
        let (lo, hi) = (seg.contact_size_min, seg.contact_size_max);
        for mk in c
            .marks
            .iter()
            .filter(|m| m.in_range && m.kind != "jump_in_load")
        {
            let Some(d) = mk.indentation else { continue };
            let l = mk.contact_size;
            if l >= lo * (1.0 - 1e-9) && l <= hi * (1.0 + 1e-9) {
                let load_stable = pull_load.is_none_or(|pl| l >= pl);
                let cat = category(seg.stable_displacement_control, load_stable);
                vertices.push((l, d, mk.force, cat));
            }
        }
        vertices.sort_by(|a, b| a.0.total_cmp(&b.0));
        // runs of one category, each ending at the first vertex of the next (continuous lines)
        let mut seg_runs: Vec<(usize, Vec<(f64, f64)>)> = Vec::new();
        for v in vertices {
            let xy = (v.1 / df, v.2 / ff);
            match seg_runs.last_mut() {
                Some((cat, run)) if *cat == v.3 => run.push(xy),
                last => {
                    if let Some((_, run)) = last {
                        run.push(xy);
                    }
                    seg_runs.push((v.3, vec![xy]));
                }
            }
        }
        runs.extend(seg_runs);
    }
    let styles = [
        LineStyle::solid(BLACK, 2.2),
        LineStyle::dashed(BLUE, 2.0),
        LineStyle::dashed(BLACK, 1.8),
    ];
    let labels = [
        "stable under load and displacement control",
        "stable under displacement control only",
        "unstable under displacement control",
    ];
    let x_label = match (ind, opts.reference_length) {
        (Indenter::Cylinder, Some(l)) => format!(
            "indentation $δ$_{{L}} ({dp}m), far-field point at $L$ = {}",
            quantity(l, "m")
        ),
        _ => format!("indentation $δ$ ({dp}m)"),
    };
    let mut panel = Panel::new(Axis::linear(x_label), Axis::linear(load_label(ind, fp))).hline(
        0.0,
        LineStyle::solid(GREY, 0.8),
        "",
    );
    for k in 0..3 {
        let mut label = labels[k];
        for (_, run) in runs.iter().filter(|(cat, _)| *cat == k) {
            panel = panel.series(Series::line(label, run.clone(), styles[k]));
            label = "";
        }
    }
    let marks = [
        (
            "pull_off_load",
            Marker::filled(MarkerShape::Circle, RED, 5.5),
            "pull-off, load control",
        ),
        (
            "pull_off_displacement",
            Marker::filled(MarkerShape::Square, BLUE, 5.5),
            "pull-off, displacement control",
        ),
        (
            "jump_in_displacement",
            Marker::filled(MarkerShape::Triangle, GREEN, 6.0),
            "jump-in, displacement control",
        ),
        (
            "jump_in_load",
            Marker::filled(MarkerShape::Diamond, ORANGE, 6.0),
            "jump-in, load control",
        ),
    ];
    for (kind, marker, name) in marks {
        let Some(mark) = c.mark(kind) else { continue };
        let Some(d) = mark.indentation else { continue };
        if !mark.in_range {
            continue;
        }
        let label = format!("{name}: $f$ = {}", quantity(mark.force, ind.load_unit()));
        panel = panel.series(Series::scatter(
            label,
            vec![(d / df, mark.force / ff)],
            marker,
        ));
    }
    let material = if m.work_of_adhesion > 0.0 {
        material_line(ind, m)
    } else {
        format!(
            "$R$ = {}, $μ$ = {}, $γ$ = {}, $W$ = 0",
            quantity(m.radius, "m"),
            quantity(m.shear_modulus, "Pa"),
            quantity(m.surface_tension, "N/m")
        )
    };
    Chart::new()
        .title(format!(
            "{} force-indentation curve: {material}",
            geometry_title(ind)
        ))
        .width(900.0)
        .panel(panel)
}

/// The pull-off forces of one control along a sweep of ω, the input of [`sweep_chart`].
#[derive(Clone, Debug, PartialEq)]
pub struct SweepCurve {
    /// The control (load or displacement).
    pub control: Control,
    /// `(ω, pull-off)` in increasing ω; `None` where the pull-off was not computed (drawn as a
    /// gap and counted in the title).
    pub points: Vec<(f64, Option<PullOff>)>,
}

/// The liquid-limit ratio `f_liquid/f_JKR` of the sweep's canonical material at ω
/// (`elastocap::physical::pull_off_against_omega`); `None` if that material is invalid.
pub fn liquid_ratio(ind: Indenter, omega: f64) -> Option<f64> {
    let (m, _) = elastocap::physical::omega_material(ind, omega).ok()?;
    Some(m.liquid_pull_off_force(ind) / m.jkr_pull_off_force(ind))
}

/// `pulloff-sweep --plot`: `f_c/f_JKR` against ω for every curve (one per control), with the
/// JKR values and the liquid limit as references. `reference_ratio`: the cylinder's `L/ℓ_*` of
/// displacement control (named in the legend).
pub fn sweep_chart(ind: Indenter, reference_ratio: Option<f64>, curves: &[SweepCurve]) -> Chart {
    sweep_chart_on(ind, reference_ratio, None, curves)
}

/// [`sweep_chart`] with a line under the title naming the substrate (`pulloff-sweep
/// --thickness-ratio`: the layer, whose references stay the half-space's).
pub fn sweep_chart_on(
    ind: Indenter,
    reference_ratio: Option<f64>,
    substrate: Option<&str>,
    curves: &[SweepCurve],
) -> Chart {
    let ratio = |p: &PullOff| p.force / p.jkr_force;
    let values: Vec<f64> = curves
        .iter()
        .flat_map(|c| c.points.iter().filter_map(|(_, p)| p.as_ref().map(ratio)))
        .filter(|v| v.is_finite() && *v > 0.0)
        .chain([1.0])
        .collect();
    let (lo, hi) = values
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
    let y_label = "pull-off force $f$_{c}/$f$_{JKR}";
    let y = if hi / lo > 5.0 {
        Axis::log(y_label)
    } else {
        Axis::linear(y_label)
    };
    let mut panel = Panel::new(Axis::log("elastocapillary number $ω$"), y).hline(
        1.0,
        LineStyle::dashed(GREY, 1.4),
        "JKR, load control: 1",
    );
    let has = |c: Control| curves.iter().any(|k| k.control == c);
    let light_blue = (120, 160, 230);
    if ind == Indenter::Sphere {
        if has(Control::Displacement) {
            panel = panel.hline(
                5.0 / 9.0,
                LineStyle::dashed(light_blue, 1.4),
                "JKR, displacement control: 5/9",
            );
        }
        panel = panel.hline(
            2.0 / 3.0,
            LineStyle::dotted(GREY, 1.6),
            "liquid limit −π$WR$: 2/3",
        );
    } else if has(Control::Load) {
        let (w0, w1) = curves
            .iter()
            .flat_map(|c| c.points.iter().map(|(w, _)| *w))
            .fold((f64::INFINITY, 0.0f64), |(a, b), w| (a.min(w), b.max(w)));
        let liquid: Vec<(f64, f64)> = elastocap::log_space(w0, w1.max(w0), 120)
            .into_iter()
            .filter_map(|w| liquid_ratio(ind, w).map(|r| (w, r)))
            .collect();
        // only where it reaches into the plotted range
        if liquid.iter().any(|&(_, r)| r >= lo) {
            panel = panel.series(
                Series::line(
                    "liquid limit −2(2$γW$)^{1/2}",
                    liquid,
                    LineStyle::dotted(GREY, 1.6),
                )
                .reference(),
            );
        }
    }
    let mut notes = Vec::new();
    let mut liquid_labelled = false;
    for c in curves {
        let (color, shape, name) = match c.control {
            Control::Load => (BLACK, MarkerShape::Circle, "load control".to_string()),
            Control::Displacement => (
                BLUE,
                MarkerShape::Square,
                match (ind, reference_ratio) {
                    (Indenter::Cylinder, Some(r)) => {
                        format!("displacement control, $L$ = {}$ℓ$_{{*}}", sig(r, 3))
                    }
                    _ => "displacement control".to_string(),
                },
            ),
        };
        let points: Vec<(f64, f64)> = c
            .points
            .iter()
            .map(|(w, p)| (*w, p.as_ref().map_or(f64::NAN, ratio)))
            .collect();
        let missing = points.iter().filter(|p| !p.1.is_finite()).count();
        if missing > 0 {
            notes.push(format!(
                "{}: {missing} of {} values of $ω$ not computed (see the CSV)",
                c.control.name(),
                points.len()
            ));
        }
        panel = panel.series(
            Series::line(name, points, LineStyle::solid(color, 1.8))
                .with_marker(Marker::filled(shape, color, 3.4)),
        );
        let liquid: Vec<(f64, f64)> = c
            .points
            .iter()
            .filter_map(|(w, p)| p.filter(|p| p.liquid_asymptote).map(|p| (*w, ratio(&p))))
            .collect();
        if !liquid.is_empty() {
            let label = if liquid_labelled {
                ""
            } else {
                "load from the liquid asymptote ($S$ > 10^{6})"
            };
            liquid_labelled = true;
            panel = panel.series(Series::scatter(
                label,
                liquid,
                Marker::open(shape, color, 3.8),
            ));
        }
    }
    let mut title = format!(
        "{}: pull-off force against the elastocapillary number, scaled by the JKR value \
         $f$_{{JKR}} under load control",
        geometry_title(ind)
    );
    if let Some(substrate) = substrate {
        title.push('\n');
        title.push_str(substrate);
    }
    if !notes.is_empty() {
        title.push('\n');
        title.push_str(&notes.join("; "));
    }
    Chart::new().title(title).width(1000.0).panel(panel)
}

/// `fit --plot`: data (with error bars if given) against the fitted curve, over the residuals;
/// with measured indentations a second column for them.
///
/// `load_errors` and `indentation_errors` are the optional error bars (one per data point; the
/// CSV columns `load_error` and `indentation_error`); `sizes` and `model` the fitted curve
/// (`elastocap::fit::model_curve` at `sizes`). A surface tension that was not fitted (absent
/// from `r.parameters`) is shown as fixed.
pub fn fit_chart(
    ind: Indenter,
    data: &FitData,
    load_errors: Option<&[f64]>,
    indentation_errors: Option<&[f64]>,
    r: &FitResult,
    sizes: &[f64],
    model: &[(f64, Option<f64>)],
) -> Chart {
    let fixed_gamma = !r.parameters.iter().any(|e| e.name == "surface_tension");
    let (lf, lp) = si_prefix(max_abs(
        data.contact_size.iter().chain(sizes.iter()).copied(),
    ));
    let (lo, hi) = data
        .contact_size
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &l| (a.min(l), b.max(l)));
    let x_axis = || {
        let label = size_label(ind, lp);
        if hi / lo > 8.0 {
            Axis::log(label)
        } else {
            Axis::linear(label)
        }
    };
    let zero = LineStyle::solid(GREY, 0.9);
    // one column: measured values, fitted curve, residuals, error bars, quantity and unit
    struct Column<'a> {
        measured: &'a [f64],
        fitted: Vec<f64>,
        residuals: &'a [f64],
        errors: Option<&'a [f64]>,
        name: &'a str,
        symbol: &'a str,
        unit: &'a str,
    }
    let load_name = match ind {
        Indenter::Sphere => "load",
        Indenter::Cylinder => "load per length",
    };
    let mut columns = vec![Column {
        measured: &data.load,
        fitted: model.iter().map(|m| m.0).collect(),
        residuals: &r.load_residuals,
        errors: load_errors,
        name: load_name,
        symbol: "$f$",
        unit: ind.load_unit(),
    }];
    if let (Some(d), Some(res)) = (&data.indentation, &r.indentation_residuals) {
        columns.push(Column {
            measured: d,
            fitted: model.iter().map(|m| m.1.unwrap_or(f64::NAN)).collect(),
            residuals: res,
            errors: indentation_errors,
            name: "indentation",
            symbol: "$δ$",
            unit: "m",
        });
    }
    let mut top = Vec::new();
    let mut bottom = Vec::new();
    for col in &columns {
        let err = |i: usize| col.errors.map_or(0.0, |e| e[i]);
        let (vf, vp) =
            si_prefix(max_abs(col.fitted.iter().copied().chain(
                (0..col.measured.len()).map(|i| col.measured[i].abs() + err(i)),
            )));
        let (rf, rp) = si_prefix(max_abs(
            (0..col.residuals.len()).map(|i| col.residuals[i].abs() + err(i)),
        ));
        let data_label = if col.errors.is_some() {
            "data ± error"
        } else {
            "data"
        };
        let mut measured = Series::scatter(
            data_label,
            data.contact_size
                .iter()
                .zip(col.measured)
                .map(|(&l, &v)| (l / lf, v / vf))
                .collect(),
            Marker::open(MarkerShape::Circle, BLACK, 4.5),
        );
        let mut residuals = Series::scatter(
            "",
            data.contact_size
                .iter()
                .zip(col.residuals)
                .map(|(&l, &v)| (l / lf, v / rf))
                .collect(),
            Marker::filled(MarkerShape::Circle, BLACK, 3.6),
        );
        if let Some(e) = col.errors {
            measured = measured.with_y_errors(e.iter().map(|e| e / vf).collect());
            residuals = residuals.with_y_errors(e.iter().map(|e| e / rf).collect());
        }
        top.push(
            Panel::new(
                x_axis(),
                Axis::linear(format!("{} {} ({vp}{})", col.name, col.symbol, col.unit)),
            )
            .hline(0.0, zero, "")
            .series(Series::line(
                "fitted model",
                sizes
                    .iter()
                    .zip(&col.fitted)
                    .map(|(&l, &v)| (l / lf, v / vf))
                    .collect(),
                LineStyle::solid(RED, 2.0),
            ))
            .series(measured),
        );
        bottom.push(
            Panel::new(
                x_axis(),
                Axis::linear(format!("model − data ({rp}{})", col.unit)),
            )
            .hline(0.0, zero, "")
            .series(residuals)
            .legend(LegendPosition::Hidden),
        );
    }
    let estimates: Vec<String> = r
        .parameters
        .iter()
        .map(|e| {
            let (symbol, unit) = match e.name {
                "shear_modulus" => ("$μ$", "Pa"),
                "work_of_adhesion" => ("$W$", "J/m²"),
                "surface_tension" => ("$γ$", "N/m"),
                other => (other, ""),
            };
            let (f, p) = si_prefix(e.value.abs());
            format!(
                "{symbol} = {} ± {} {p}{unit}",
                sig(e.value / f, 4),
                sig(e.standard_error / f, 2)
            )
        })
        .collect();
    let mut line = estimates.join(", ");
    if fixed_gamma {
        line.push_str(&format!(
            ", $γ$ = {} (fixed)",
            quantity(r.material.surface_tension, "N/m")
        ));
    }
    line.push_str(&format!(
        "; rms residual {}",
        quantity(r.load_rms, ind.load_unit())
    ));
    if let Some(d) = r.indentation_rms {
        line.push_str(&format!(", {}", quantity(d, "m")));
    }
    let n = columns.len();
    let error_columns: Vec<&str> = [
        (load_errors.is_some(), "load_error"),
        (indentation_errors.is_some(), "indentation_error"),
    ]
    .into_iter()
    .filter_map(|(has, name)| has.then_some(name))
    .collect();
    let error_note = if error_columns.is_empty() {
        String::new()
    } else {
        format!("; error bars: column {}", error_columns.join(", "))
    };
    // on a layer the title names it (its thickness, base and Poisson ratio)
    let layer_note = match r.substrate {
        elastocap::model::Substrate::Layer {
            thickness,
            base,
            poisson,
        } => format!(
            "\non an elastic layer of thickness $t$ = {} on a rigid base ({base}, $ν$ = {})",
            quantity(thickness, "m"),
            sig(poisson, 3)
        ),
        elastocap::model::Substrate::HalfSpace => String::new(),
    };
    let mut chart = Chart::new()
        .title(format!(
            "Fit of {} points ({}, $R$ = {}){error_note}{layer_note}\n{line}",
            data.load.len(),
            ind.name(),
            quantity(r.material.radius, "m"),
        ))
        .width(if n == 1 { 960.0 } else { 1300.0 })
        .columns(n)
        .row_weights(&[3.0, 1.25])
        .share_x();
    for p in top.into_iter().chain(bottom) {
        chart = chart.panel(p);
    }
    chart
}

/// The chart of a force–indentation fit (`elastocap fit-force --plot`): the data against the
/// elastocapillary fit (solid) and the Hertz and JKR fits of the same data (dashed), over the
/// residuals of each. `curves` holds the fitted curves at the indentations `grid` (measured
/// indentations, m): `(name, forces)` per model, the elastocapillary one first.
pub fn fit_force_chart(
    data: &elastocap::fit_force::ForceData,
    r: &elastocap::fit_force::FitForceResult,
    grid: &[f64],
    curves: &[(&str, Vec<f64>)],
) -> Chart {
    let (xf, xp) = si_prefix(max_abs(data.indentation.iter().copied()));
    let (ff, fp) = si_prefix(max_abs(data.force.iter().copied()));
    let fits: Vec<&elastocap::fit_force::ForceFit> = std::iter::once(&r.elastocapillary)
        .chain(r.hertz.as_ref())
        .chain(r.jkr.as_ref())
        .collect();
    let (rf, rp) = si_prefix(max_abs(
        fits.iter().flat_map(|f| f.residuals.iter().copied()),
    ));
    let x_axis = || Axis::linear(format!("indentation $δ$ ({xp}m)"));
    let zero = LineStyle::solid(GREY, 0.9);
    let style = |name: &str| match name {
        "hertz" => (LineStyle::dashed(BLUE, 1.6), BLUE, MarkerShape::Square),
        "jkr" => (LineStyle::dashed(GREEN, 1.6), GREEN, MarkerShape::Triangle),
        _ => (LineStyle::solid(RED, 2.0), RED, MarkerShape::Circle),
    };
    let mut top = Panel::new(x_axis(), Axis::linear(format!("force $P$ ({fp}N)")))
        .hline(0.0, zero, "")
        .series(Series::scatter(
            "data",
            data.indentation
                .iter()
                .zip(&data.force)
                .map(|(&d, &p)| (d / xf, p / ff))
                .collect(),
            Marker::open(MarkerShape::Circle, BLACK, 4.0),
        ));
    for (name, forces) in curves {
        top = top.series(Series::line(
            format!("{name} fit"),
            grid.iter()
                .zip(forces)
                .map(|(&d, &p)| (d / xf, p / ff))
                .collect(),
            style(name).0,
        ));
    }
    let mut bottom =
        Panel::new(x_axis(), Axis::linear(format!("model − data ({rp}N)"))).hline(0.0, zero, "");
    for f in &fits {
        let (_, color, shape) = style(f.model.name());
        bottom = bottom.series(Series::scatter(
            f.model.name(),
            data.indentation
                .iter()
                .zip(&f.residuals)
                .map(|(&d, &v)| (d / xf, v / rf))
                .collect(),
            Marker::filled(shape, color, 3.0),
        ));
    }
    let line = |f: &elastocap::fit_force::ForceFit| {
        let parts: Vec<String> = f
            .parameters
            .iter()
            .map(|e| {
                let (symbol, unit) = match e.name {
                    "shear_modulus" => ("$μ$", "Pa"),
                    "work_of_adhesion" => ("$W$", "J/m²"),
                    "surface_tension" => ("$γ$", "N/m"),
                    _ => ("$δ$₀", "m"),
                };
                let (f, p) = si_prefix(e.value.abs().max(e.standard_error));
                format!(
                    "{symbol} = {} ± {} {p}{unit}",
                    sig(e.value / f, 4),
                    sig(e.standard_error / f, 2)
                )
            })
            .collect();
        format!("{}: {}", f.model.name(), parts.join(", "))
    };
    let title = format!(
        "Fit of {} points ({} segment, sphere, $R$ = {})\n{}",
        data.force.len(),
        r.segment.name(),
        quantity(r.radius, "m"),
        fits.iter().map(|f| line(f)).collect::<Vec<_>>().join("\n")
    );
    Chart::new()
        .title(title)
        .width(1000.0)
        .columns(1)
        .row_weights(&[3.0, 1.25])
        .share_x()
        .panel(top)
        .panel(bottom)
}
