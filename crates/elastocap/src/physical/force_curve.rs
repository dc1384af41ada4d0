//! Force–indentation curves (issue 14): the load `f` against the indentation `δ` on every branch
//! of the family `(S, A) = (s/ℓ, a/ℓ)`, as an AFM or a nanoindenter measures them.
//!
//! Along the family both the load `f(ℓ) = F(S, A)·16μℓ³/(3R)` (sphere; `πμℓ²/R` cylinder) and the
//! indentation `δ(ℓ) = δ̂(S, A) ℓ²/R` (module docs of [`crate::physical`]; the cylinder's `δ_L`
//! with a reference length) are functions of the contact size. A force–indentation curve is the
//! same family read at imposed indentations: for each `δ_j` of an equally spaced grid, every
//! contact with `δ(ℓ) = δ_j`. Where `δ(ℓ)` has a minimum (the pull-off under displacement
//! control) an indentation is carried by two contacts, the smaller unstable under displacement
//! control (`dδ/dℓ < 0`), the larger stable (`dδ/dℓ > 0`); a point is stable under load control
//! where `df/dℓ > 0`.
//!
//! Limits (tested in `tests/force_curve.rs`):
//!
//! * γ → 0, W = 0 (Hertz): sphere `f = (16/3) μ R^{1/2} δ^{3/2}` (`E* = 4μ`), cylinder
//!   `f = πμℓ²/R`, `δ_L = (ℓ²/R)(1/4 + (1/2) ln(2L/ℓ))`;
//! * γ → 0, W > 0 (JKR, sphere), parametric in the contact radius `a`:
//!   `f = 16μa³/(3R) − (32πWμa³)^{1/2}`, `δ = a²/R − (πWa/(2μ))^{1/2}`;
//! * S → ∞ (liquid-like, sphere): `f = 2πγℓ(ℓ/R − (2W/γ)^{1/2})` and
//!   `δ = ℓ²/(2R) + (f/(2πγ))(ln(2S/π) − γ_E)`, the membrane `h = (f/(2πγ)) ln(1/r)` matched to
//!   the point-force response of an elastic half-space with surface tension.
//!
//! **Method.** A log-spaced scan of `δ(ℓ)` over the solver's range (2 per e-fold, on the cheaper
//! scan grid) brackets the extrema of `δ`, which Brent's minimiser locates (1e-10 in `ln ℓ`, on
//! the solver's grid); they split the family into segments on which `δ` is monotone. On the part
//! of each segment where `δ` lies in the requested range, `f` and `δ` are interpolated in `ln ℓ`
//! by Chebyshev series (12 nodes per panel of width ≤ 1, halved until the last two coefficients
//! are below 1e-9 of the largest), from the solver's fine grid. The root `ℓ_j` of the interpolant
//! `δ(ℓ) = δ_j` (Brent, 1e-13 in `ln ℓ`) is then evaluated by the solver itself, with its error
//! estimates `σ_f`, `σ_δ` (the fine–coarse differences and round-off floors of
//! [`crate::solve::solve`] and [`crate::Solution::evaluate_error`]); the remaining mismatch
//! `δ(ℓ_j) − δ_j` (the interpolation error, ~1e-12 relative) is removed to first order with the
//! slope `k = df/dδ`:
//!
//! $$ f(δ_j) = f(ℓ_j) + k\,(δ_j − δ(ℓ_j)), \qquad
//!    σ_{f(δ_j)} = σ_f + |k|\,σ_δ + |k\,(δ_j − δ(ℓ_j))|. $$
//!
//! On a layer, a segment with at least [`FORCE_CURVE_TABLE_MIN_TARGETS`] indentations takes its
//! interpolants from the family's own solves instead (`physical::family_table`: panels of 28
//! points, each a solve with its estimates) and reads the contact at each root from them, its
//! `σ_f`, `σ_δ` the table's (the nodes' estimates carried through the interpolation, plus its
//! interpolation error): one solve per node rather than per indentation (a 200-point curve on
//! a 100 µm film: 4.9 s before, 1.4 s).
//!
//! The first two terms are the error of the load at a given indentation (the load's own error and
//! the indentation's, carried through the slope); the third bounds the linearisation. Near a
//! turning point of `δ` the slope `k` diverges and so does the error: the force is not a function
//! of the indentation there.
//!
//! **Marked points.** The pull-off under load control (the minimum of `f`) and under displacement
//! control (the minimum of `δ`) are [`pull_off`]'s, with its error estimates. The jump-in (the
//! rigid, ideal approach, no long-range forces): under displacement control the tip touches the
//! flat surface at `δ = 0` and the contact jumps to the stable contact with `δ(ℓ) = 0` (JKR:
//! `f = −(4/3)πWR`, i.e. 8/9 of the pull-off force); under load control it touches at `f = 0` and
//! jumps to the stable zero-load contact ([`contact_at_load`]). With `W = 0` there is no jump and
//! no pull-off.

use super::family::Family;
use super::*;
use crate::numerics::roots::{
    brent_min, brent_root, chebyshev_coefficients, chebyshev_tail, chebyshev_value_and_slope,
};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

/// Chebyshev nodes per panel of the interpolants of `f` and `δ` in `ln ℓ`.
const PANEL_NODES: usize = 12;
/// The widest panel in `ln ℓ`.
const PANEL_WIDTH: f64 = 1.0;
/// Relative size of the last two Chebyshev coefficients above which a panel is halved.
const PANEL_TAIL: f64 = 1e-9;
/// The narrowest panel (halving stops there).
const PANEL_MIN_WIDTH: f64 = 1.0 / 64.0;
/// From this many indentations on a segment, a curve on a layer reads its contacts from
/// interpolants of the family's own solves (`physical::family_table`) instead of solving each,
/// if they are also at least twice the table's first nodes on the segment (56 per 2.5 e-folds
/// of `ℓ`).
pub const FORCE_CURVE_TABLE_MIN_TARGETS: usize = 40;
/// The largest number of points of a curve.
pub const FORCE_CURVE_POINTS_MAX: usize = 100_000;

/// The requested indentations of [`force_curve`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceCurveOptions {
    /// Smallest indentation `δ_min` (m; negative = the indenter above the undisturbed surface).
    pub indentation_min: f64,
    /// Largest indentation `δ_max` (m), `> δ_min`.
    pub indentation_max: f64,
    /// Number of equally spaced indentations in `[δ_min, δ_max]` (at least 2).
    pub points: usize,
}

/// One point of a force–indentation curve: the force at an imposed indentation on one branch.
///
/// Serialised (the `force-curve` JSON, the Python `force_curve`) with the keys `S`, `A`, `F` for
/// the dimensionless numbers.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct ForcePoint {
    /// The indentation `δ_j` (m), positive into the solid (in the gauge of
    /// [`Contact::indentation`]).
    pub indentation: f64,
    /// The force `f(δ_j)` (N, or N/m for the cylinder); negative = tensile.
    pub force: f64,
    /// Estimated absolute error of the force at this indentation,
    /// `σ_f + |df/dδ| σ_δ + |df/dδ (δ_j − δ(ℓ_j))|` (module docs).
    pub force_error: f64,
    /// The solver's estimated absolute error `σ_f` of the load at the contact `ℓ_j`.
    pub load_error: f64,
    /// The solver's estimated absolute error `σ_δ` of the indentation at the contact `ℓ_j` (m).
    pub indentation_error: f64,
    /// The contact size `ℓ_j` (m): radius (sphere) or half-width (cylinder).
    pub contact_size: f64,
    /// Estimated absolute error of `ℓ_j` (m): `σ_δ/|dδ/dℓ|` plus the root's tolerance.
    pub contact_size_error: f64,
    /// The contact stiffness `df/dδ` (N/m, or N/m² for the cylinder), from the interpolants.
    pub stiffness: f64,
    /// `df/dℓ` (N/m, or N/m²).
    pub load_slope: f64,
    /// `dδ/dℓ` (dimensionless).
    pub indentation_slope: f64,
    /// Stable under load control: `df/dℓ > 0`.
    pub stable_load_control: bool,
    /// Stable under displacement control: `dδ/dℓ > 0` (the segment's direction).
    pub stable_displacement_control: bool,
    /// The segment of monotone `δ(ℓ)` the point lies on (0: the smallest contacts).
    pub segment: usize,
    /// `S = πγ/(2μℓ)`.
    #[serde(rename = "S")]
    pub tension_number: f64,
    /// `A = (2WR²/(γℓ²))^{1/2}`.
    #[serde(rename = "A")]
    pub adhesion_number: f64,
    /// `F`, the load in units of the Hertz load at `ℓ_j`.
    #[serde(rename = "F")]
    pub load_number: f64,
    /// The regime ([`regime`]).
    pub regime: Regime,
}

/// A segment of the family on which `δ(ℓ)` is monotone.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct Segment {
    /// Its smallest contact size (m).
    pub contact_size_min: f64,
    /// Its largest contact size (m).
    pub contact_size_max: f64,
    /// `δ` at its smallest contact (m).
    pub indentation_at_min: f64,
    /// `δ` at its largest contact (m).
    pub indentation_at_max: f64,
    /// Whether `δ` increases with `ℓ` (stable under displacement control).
    pub stable_displacement_control: bool,
}

/// A marked point of a force–indentation curve: a pull-off or a jump-in.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct Mark {
    /// `"pull_off_load"`, `"pull_off_displacement"`, `"jump_in_load"` or
    /// `"jump_in_displacement"`.
    pub kind: &'static str,
    /// `"load"` or `"displacement"`.
    pub control: &'static str,
    /// The force (N, or N/m).
    pub force: f64,
    /// Its estimated absolute error.
    pub force_error: f64,
    /// The indentation (m), where computed (not beyond `S = 1e6`).
    pub indentation: Option<f64>,
    /// Its estimated absolute error (m).
    pub indentation_error: Option<f64>,
    /// The contact size (m).
    pub contact_size: f64,
    /// Its estimated absolute error (m).
    pub contact_size_error: f64,
    /// Whether its indentation lies in the requested range `[δ_min, δ_max]`.
    pub in_range: bool,
}

/// A force–indentation curve ([`force_curve`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ForceCurve {
    /// The points, ordered by contact size (along the family); on a segment where `δ`
    /// decreases with `ℓ` the indentations are in decreasing order.
    pub points: Vec<ForcePoint>,
    /// The segments of monotone `δ(ℓ)` over the solver's range, smallest contacts first.
    pub segments: Vec<Segment>,
    /// The pull-off and jump-in points (those that exist for the material and control).
    pub marks: Vec<Mark>,
    /// The requested indentations.
    pub indentations: Vec<f64>,
    /// What was not computed (indentations whose contacts lie outside the solver's range), in
    /// words.
    pub notes: Vec<String>,
}

impl ForceCurve {
    /// The mark of a kind (`"pull_off_load"`, …), if present.
    pub fn mark(&self, kind: &str) -> Option<&Mark> {
        self.marks.iter().find(|m| m.kind == kind)
    }
}

/// A Chebyshev panel of `f` and `δ` on `[a, b]` in `t = ln ℓ`.
struct Panel {
    a: f64,
    b: f64,
    load: Vec<f64>,
    indentation: Vec<f64>,
}

impl Panel {
    /// The panels of `f`, `δ` on `[a, b]`: widths ≤ [`PANEL_WIDTH`], halved until resolved.
    /// The nodes of each panel are independent solves, on `threads` threads (the same values
    /// for any number).
    fn build(family: &Family, a: f64, b: f64, threads: usize) -> Result<Vec<Panel>> {
        let pieces = (((b - a) / PANEL_WIDTH).ceil() as usize).max(1);
        let mut out = Vec::new();
        for k in 0..pieces {
            let (pa, pb) = (
                a + (b - a) * k as f64 / pieces as f64,
                if k + 1 == pieces {
                    b
                } else {
                    a + (b - a) * (k + 1) as f64 / pieces as f64
                },
            );
            Panel::resolve(family, pa, pb, threads, &mut out)?;
        }
        Ok(out)
    }

    fn resolve(
        family: &Family,
        a: f64,
        b: f64,
        threads: usize,
        out: &mut Vec<Panel>,
    ) -> Result<()> {
        use std::f64::consts::PI;
        let n = PANEL_NODES;
        let nodes: Vec<usize> = (0..n).collect();
        let values = crate::numerics::parallel::map_in_order(
            &nodes,
            threads,
            |&i| {
                let x = (PI * (i as f64 + 0.5) / n as f64).cos();
                family.load_and_indentation((0.5 * (a + b) + 0.5 * (b - a) * x).exp())
            },
            &|_| {},
        )
        .into_iter()
        .collect::<Result<Vec<_>>>()?;
        let load = chebyshev_coefficients(&values.iter().map(|v| v.0).collect::<Vec<_>>());
        let indentation = chebyshev_coefficients(&values.iter().map(|v| v.1).collect::<Vec<_>>());
        if (chebyshev_tail(&load) > PANEL_TAIL || chebyshev_tail(&indentation) > PANEL_TAIL)
            && b - a > PANEL_MIN_WIDTH
        {
            let m = 0.5 * (a + b);
            Panel::resolve(family, a, m, threads, out)?;
            return Panel::resolve(family, m, b, threads, out);
        }
        out.push(Panel {
            a,
            b,
            load,
            indentation,
        });
        Ok(())
    }

    fn load(&self, t: f64) -> (f64, f64) {
        chebyshev_value_and_slope(&self.load, self.a, self.b, t)
    }

    fn indentation(&self, t: f64) -> (f64, f64) {
        chebyshev_value_and_slope(&self.indentation, self.a, self.b, t)
    }
}

fn check_options(curve: &ForceCurveOptions) -> Result<()> {
    let (lo, hi) = (curve.indentation_min, curve.indentation_max);
    if !lo.is_finite() {
        return Err(Error::InvalidParameter {
            name: "delta_min (smallest indentation, m)",
            value: lo,
            range: "finite".into(),
        });
    }
    if !hi.is_finite() || hi <= lo {
        return Err(Error::InvalidParameter {
            name: "delta_max (largest indentation, m)",
            value: hi,
            range: format!("finite and above delta_min = {}", crate::format::number(lo)),
        });
    }
    if curve.points < 2 || curve.points > FORCE_CURVE_POINTS_MAX {
        return Err(Error::InvalidParameter {
            name: "points (number of indentations)",
            value: curve.points as f64,
            range: format!("an integer in [2, {FORCE_CURVE_POINTS_MAX}]"),
        });
    }
    Ok(())
}

/// The equally spaced indentations `δ_j = (δ_min (N − 1 − j) + δ_max j)/(N − 1)`, `j = 0 … N − 1`.
pub fn indentation_grid(curve: &ForceCurveOptions) -> Vec<f64> {
    let (lo, hi, n) = (curve.indentation_min, curve.indentation_max, curve.points);
    (0..n)
        .map(|j| {
            if j + 1 == n {
                hi
            } else {
                (lo * (n - 1 - j) as f64 + hi * j as f64) / (n - 1) as f64
            }
        })
        .collect()
}

/// The force–indentation curve of a material (module docs): the force at every indentation of
/// the grid [`indentation_grid`] on every segment of monotone `δ(ℓ)`, each with its error
/// estimate and stability, and the pull-off and jump-in points. The work of adhesion may be zero
/// ([`Material::non_adhesive`]). The cylinder needs a fixed reference of its indentation
/// ([`Options::reference_length`], or a layer); the contacts of the cylinder with a reference
/// length `L` are limited to `ℓ ≤ L/10`.
pub fn force_curve(
    indenter: Indenter,
    material: &Material,
    curve: &ForceCurveOptions,
    options: &Options,
) -> Result<ForceCurve> {
    force_curve_threaded(indenter, material, curve, options, 1, &|_, _| {})
}

/// [`force_curve`] with its independent solves (the contact at each indentation of a segment,
/// the nodes of each interpolation panel) computed on `threads` threads, the results in their
/// serial order: the curve is bit-identical for every number of threads (1: the serial
/// computation). `progress(done, total)` is called after each point (an indentation on a
/// segment, the jump-in's included) and, on a layer, after each panel of a segment's table
/// (`family_table`), whose solves count as points: the total then grows as the table's panels
/// are halved, and ends at the points plus the tables' solves.
pub fn force_curve_threaded(
    indenter: Indenter,
    material: &Material,
    curve: &ForceCurveOptions,
    options: &Options,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<ForceCurve> {
    check_options(curve)?;
    let family = Family::new(indenter, material, options)?;
    if !family.fixed_reference() {
        return Err(Error::InvalidParameter {
            name: "L (reference length, m)",
            value: f64::NAN,
            range: "given for a force-indentation curve of the cylinder on the half-space: the \
                    2-D indentation grows like (f/(2 pi mu)) ln(L/l) and is defined only \
                    relative to a far-field point at a fixed distance L (e.g. the sample's \
                    thickness), at least 10 times the largest contact"
                .into(),
        });
    }
    let (lo, mut hi) = family.size_range();
    // the solver's adhesion numbers, A = a/ℓ ≤ 1e9
    let lo = lo.max(material.adhesion_length() / crate::problem::ADHESION_RANGE.1 * (1.0 + 1e-12));
    if let Some(big_l) = options.reference_length {
        hi = hi.min(big_l / REFERENCE_RATIO_MIN);
        if hi <= lo {
            return Err(Error::InvalidParameter {
                name: "L (reference length, m)",
                value: big_l,
                range: format!(
                    "above 10 times the smallest contact of the solver's range, {} m",
                    crate::format::number(REFERENCE_RATIO_MIN * lo)
                ),
            });
        }
    }
    let adhesive = material.work_of_adhesion > 0.0;
    let grid = indentation_grid(curve);
    let (t_lo, t_hi) = (lo.ln(), hi.ln());
    let clamp = |t: f64| t.exp().clamp(lo, hi);
    let fine_delta = |t: f64| family.load_and_indentation(clamp(t)).map(|v| v.1);
    // the scan (signs and brackets only) on the cheaper scan grid
    let scanner = family.scan_family();
    let scan_delta = |t: f64| match &scanner {
        Some(s) => s.load_and_indentation(clamp(t)).map(|v| v.1),
        None => fine_delta(t),
    };
    // the scan's points are independent: `scan`'s points and values on the threads
    let samples = crate::numerics::parallel::map_in_order(
        &super::branches::scan_points(t_lo, t_hi, 2.0),
        threads,
        |&t| Ok((t, scan_delta(t)?)),
        &|_| {},
    )
    .into_iter()
    .collect::<Result<Vec<(f64, f64)>>>()?;
    // the extrema of δ: Brent's minimiser on every local extremum of the scan (solver's grid)
    let mut cuts = vec![t_lo];
    for w in samples.windows(3) {
        let (a, b, c) = (w[0], w[1], w[2]);
        let is_min = b.1 < a.1 && b.1 <= c.1;
        let is_max = b.1 > a.1 && b.1 >= c.1;
        if is_min || is_max {
            let sign = if is_min { 1.0 } else { -1.0 };
            let (t, _) = brent_min(&mut |t| Ok(sign * fine_delta(t)?), a.0, c.0, 1e-10)?;
            if t > cuts[cuts.len() - 1] + 1e-9 && t < t_hi - 1e-9 {
                cuts.push(t);
            }
        }
    }
    cuts.push(t_hi);
    // the displacement-controlled pull-off, where it exists: the marked minimum of δ
    let mut marks = Vec::new();
    let mut notes = Vec::new();
    let in_range = |d: Option<f64>| d.is_some_and(|d| d >= grid[0] && d <= grid[grid.len() - 1]);
    if adhesive {
        // the two pull-offs are independent (on two of the threads)
        let controls = [Control::Load, Control::Displacement];
        let pulls = crate::numerics::parallel::map_in_order(
            &controls,
            threads,
            |&c| pull_off(indenter, material, c, options),
            &|_| {},
        );
        for (control, pull) in controls.into_iter().zip(pulls) {
            match pull {
                Ok(p) => marks.push(Mark {
                    kind: match control {
                        Control::Load => "pull_off_load",
                        Control::Displacement => "pull_off_displacement",
                    },
                    control: control.name(),
                    force: p.force,
                    force_error: p.force_error,
                    indentation: p.indentation,
                    indentation_error: p.indentation_error,
                    contact_size: p.contact_size,
                    contact_size_error: p.contact_size_error,
                    in_range: in_range(p.indentation),
                }),
                Err(e) => notes.push(format!(
                    "the pull-off under {} control was not computed: {e}",
                    control.name()
                )),
            }
        }
    }
    // the segments and their values at the ends (solver's grid)
    let mut segments = Vec::new();
    for w in cuts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (da, db) = (fine_delta(a)?, fine_delta(b)?);
        segments.push(Segment {
            contact_size_min: clamp(a),
            contact_size_max: clamp(b),
            indentation_at_min: da,
            indentation_at_max: db,
            stable_displacement_control: db > da,
        });
    }
    // the targets: the grid, and δ = 0 for the jump-in under displacement control
    let jump_segment = if adhesive {
        segments.iter().rposition(|s| {
            s.stable_displacement_control
                && s.indentation_at_min < 0.0
                && s.indentation_at_max > 0.0
        })
    } else {
        None
    };
    // the indentations of each segment: the grid's in its range, and δ = 0 for the jump-in
    let segment_targets: Vec<Vec<f64>> = segments
        .iter()
        .enumerate()
        .map(|(k, seg)| {
            let (dlo, dhi) = (
                seg.indentation_at_min.min(seg.indentation_at_max),
                seg.indentation_at_min.max(seg.indentation_at_max),
            );
            let mut targets: Vec<f64> = grid
                .iter()
                .copied()
                .filter(|&d| d >= dlo && d <= dhi)
                .collect();
            if jump_segment == Some(k) && !targets.contains(&0.0) {
                targets.push(0.0);
            }
            targets
        })
        .collect();
    // the points, and the solves of the segments' tables as they are built (the total grows
    // as their panels are halved)
    let total = AtomicUsize::new(segment_targets.iter().map(Vec::len).sum());
    let done = AtomicUsize::new(0);
    let mut points = Vec::new();
    for ((k, seg), targets) in segments.iter().enumerate().zip(segment_targets) {
        let (ta, tb) = (seg.contact_size_min.ln(), seg.contact_size_max.ln());
        let jump = jump_segment == Some(k);
        if targets.is_empty() {
            continue;
        }
        let (tmin, tmax) = targets
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &d| {
                (a.min(d), b.max(d))
            });
        // the part of the segment where δ lies in [tmin, tmax]: the segment's ends and the scan
        // samples inside it, the intervals whose δ overlaps the targets, widened by one interval
        // on each side (the scan grid's values are accurate to ~1e-7 only)
        let mut knots = vec![(ta, seg.indentation_at_min)];
        knots.extend(samples.iter().copied().filter(|s| s.0 > ta && s.0 < tb));
        knots.push((tb, seg.indentation_at_max));
        let overlaps = |i: usize| {
            let (d0, d1) = (knots[i].1, knots[i + 1].1);
            d0.min(d1) <= tmax && d0.max(d1) >= tmin
        };
        let first = (0..knots.len() - 1).find(|&i| overlaps(i)).unwrap_or(0);
        let last = (0..knots.len() - 1)
            .rev()
            .find(|&i| overlaps(i))
            .unwrap_or(knots.len() - 2);
        let pa = knots[first.saturating_sub(1)].0;
        let pb = knots[(last + 2).min(knots.len() - 1)].0;
        // on a layer with many targets, the interpolants of the family's own solves
        // (`family_table`): their nodes instead of a solve per target
        let table = if super::family_table::pays(
            &family,
            pa,
            pb,
            targets.len(),
            FORCE_CURVE_TABLE_MIN_TARGETS,
        ) {
            let (base_done, base_total) = (done.load(Relaxed), total.load(Relaxed));
            let solves = AtomicUsize::new(0);
            let table =
                super::family_table::FamilyTable::build(&family, pa, pb, threads, &|d, t| {
                    solves.store(d, Relaxed);
                    progress(base_done + d, base_total + t);
                })?;
            let solves = solves.load(Relaxed);
            done.fetch_add(solves, Relaxed);
            total.fetch_add(solves, Relaxed);
            Some(table)
        } else {
            None
        };
        let panels = match &table {
            Some(table) => table
                .coefficients(|l, p| {
                    let scale = family.material.load_scale(family.indenter, l);
                    (p.load_number * scale, family.indentation(l, p).0)
                })
                .into_iter()
                .map(|(a, b, load, indentation)| Panel {
                    a,
                    b,
                    load,
                    indentation,
                })
                .collect(),
            None => Panel::build(&family, pa, pb, threads)?,
        };
        let increasing = seg.stable_displacement_control;
        // the contacts at the indentations are independent: in the order of the targets for
        // any number of threads (the first error in that order, as the serial loop)
        let solved = crate::numerics::parallel::map_in_order(
            &targets,
            threads,
            |&target| {
                solve_target(
                    &family,
                    &panels,
                    table.as_ref(),
                    target,
                    increasing,
                    k,
                    (lo, hi),
                )
            },
            &|_| {
                let n = done.fetch_add(1, Relaxed) + 1;
                progress(n, total.load(Relaxed));
            },
        );
        for (&target, p) in targets.iter().zip(solved) {
            let Some(p) = p? else {
                notes.push(format!(
                    "the indentation {} m on segment {k} was not located (no panel brackets it)",
                    crate::format::number(target)
                ));
                continue;
            };
            if jump && target == 0.0 {
                marks.push(Mark {
                    kind: "jump_in_displacement",
                    control: "displacement",
                    force: p.force,
                    force_error: p.force_error,
                    indentation: Some(0.0),
                    indentation_error: Some(p.indentation_error),
                    contact_size: p.contact_size,
                    contact_size_error: p.contact_size_error,
                    in_range: in_range(Some(0.0)),
                });
            }
            if grid.contains(&target) {
                points.push(p);
            }
        }
    }
    points.sort_by(|p, q| p.contact_size.total_cmp(&q.contact_size));
    // the ends of the solver's range: indentations that the first or last segment would carry
    // beyond it
    if let (Some(first), Some(last)) = (segments.first(), segments.last()) {
        // towards vanishing contacts δ → 0 (JKR: δ ≈ −(πWℓ/(2μ))^{1/2}; liquid-like:
        // δ ≈ −ℓ(2W/γ)^{1/2} ln S): the indentations between δ(ℓ_min) and 0
        let d_end = first.indentation_at_min;
        let small: Vec<f64> = grid
            .iter()
            .copied()
            .filter(|&d| d > d_end.min(0.0) && d < d_end.max(0.0))
            .collect();
        if !small.is_empty() && first.contact_size_min <= lo {
            notes.push(format!(
                "{} indentations of the grid (from {} to {} m) may be carried by contacts below \
                 {} m ({}, outside the solver's range): not computed",
                small.len(),
                crate::format::number(small[0]),
                crate::format::number(small[small.len() - 1]),
                crate::format::number(lo),
                if options.layer.is_some() {
                    "S > 1e6, A > 1e9 or t/l > 1e4"
                } else {
                    "S > 1e6 or A > 1e9"
                }
            ));
        }
        let large = grid
            .iter()
            .filter(|&&d| d > last.indentation_at_max)
            .count();
        if large > 0 && last.stable_displacement_control {
            notes.push(format!(
                "{large} indentations of the grid above {} m need contacts above {} m (the end \
                 of the solver's range{}): not computed",
                crate::format::number(last.indentation_at_max),
                crate::format::number(hi),
                if options.reference_length.is_some() {
                    ", or L/10 for the reference length L"
                } else {
                    ""
                }
            ));
        }
    }
    if adhesive {
        // the jump-in under load control: the stable zero-load contact
        match contact_at_load(indenter, material, 0.0, options) {
            Ok(sol) => {
                if let Some(c) = sol.stable() {
                    marks.push(Mark {
                        kind: "jump_in_load",
                        control: "load",
                        force: 0.0,
                        force_error: c.load_error,
                        indentation: Some(c.indentation),
                        indentation_error: Some(c.indentation_error),
                        contact_size: c.contact_size,
                        contact_size_error: c.contact_size_error,
                        in_range: in_range(Some(c.indentation)),
                    });
                }
            }
            Err(e) => notes.push(format!(
                "the jump-in under load control (the zero-load contact) was not computed: {e}"
            )),
        }
        if jump_segment.is_none() {
            notes.push(
                "no stable contact with zero indentation in the solver's range: the jump-in \
                 under displacement control was not computed"
                    .into(),
            );
        }
    }
    marks.sort_by_key(|m| match m.kind {
        "jump_in_displacement" => 0,
        "jump_in_load" => 1,
        "pull_off_displacement" => 2,
        _ => 3,
    });
    Ok(ForceCurve {
        points,
        segments,
        marks,
        indentations: grid,
        notes,
    })
}

/// The contact of segment `segment` with `δ(ℓ) = target` (module docs): the interpolant's root,
/// evaluated by the solver and corrected to first order. `None` if no panel brackets it.
fn solve_target(
    family: &Family,
    panels: &[Panel],
    table: Option<&super::family_table::FamilyTable>,
    target: f64,
    increasing: bool,
    segment: usize,
    (lo, hi): (f64, f64),
) -> Result<Option<ForcePoint>> {
    // the panel whose δ range holds the target (δ is monotone on the segment)
    let mut found = None;
    for (i, p) in panels.iter().enumerate() {
        let (da, db) = (p.indentation(p.a).0 - target, p.indentation(p.b).0 - target);
        if da == 0.0 {
            found = Some((i, p.a));
            break;
        }
        if db == 0.0 {
            found = Some((i, p.b));
            break;
        }
        if da * db < 0.0 {
            let t = brent_root(
                &mut |t| Ok(p.indentation(t).0 - target),
                p.a,
                p.b,
                da,
                db,
                1e-13,
            )?;
            found = Some((i, t));
            break;
        }
    }
    let Some((i, t)) = found.or_else(|| {
        // at an end of the segment (an extremum of δ, where the interpolant may miss by
        // rounding): the nearest panel end
        let ends = [
            (0, panels[0].a),
            (panels.len() - 1, panels[panels.len() - 1].b),
        ];
        ends.into_iter()
            .map(|(i, t)| (i, t, (panels[i].indentation(t).0 - target).abs()))
            .filter(|e| e.2 <= 1e-9 * target.abs().max(panels[e.0].indentation(e.1).0.abs()))
            .min_by(|a, b| a.2.total_cmp(&b.2))
            .map(|(i, t, _)| (i, t))
    }) else {
        return Ok(None);
    };
    let panel = &panels[i];
    let l = t.exp().clamp(lo, hi);
    let (_, dfdt) = panel.load(t);
    let (_, dddt) = panel.indentation(t);
    let point = match table {
        Some(table) => table.point(family, l),
        None => family.point(l)?,
    };
    let (delta, delta_error) = family.indentation(l, &point);
    let scale = family.material.load_scale(family.indenter, l);
    let (load, load_error) = (point.load_number * scale, point.load_number_error * scale);
    let stiffness = dfdt / dddt;
    let mismatch = target - delta;
    let force = load + stiffness * mismatch;
    let force_error = load_error + stiffness.abs() * delta_error + (stiffness * mismatch).abs();
    let (load_slope, indentation_slope) = (dfdt / l, dddt / l);
    Ok(Some(ForcePoint {
        indentation: target,
        force,
        force_error,
        load_error,
        indentation_error: delta_error,
        contact_size: l,
        contact_size_error: delta_error / indentation_slope.abs()
            + (mismatch / indentation_slope).abs()
            + 1e-13 * l,
        stiffness,
        load_slope,
        indentation_slope,
        stable_load_control: load_slope > 0.0,
        stable_displacement_control: increasing,
        segment,
        tension_number: point.tension,
        adhesion_number: point.adhesion,
        load_number: point.load_number,
        regime: regime(point.tension, point.adhesion),
    }))
}
