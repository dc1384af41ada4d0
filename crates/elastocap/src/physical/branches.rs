//! Every contact that carries a load (the branches and their stability) and the load curve.

use super::family::SCAN_MARGIN;
use super::*;
use crate::numerics::roots::Chebyshev;

/// The name of [`Error::InvalidParameter`] for a contact size outside the family's range (a
/// curve's `size_min` or `size_max`, a contact size given): front ends match it to name the
/// flag the user typed (the CLI's `curve`).
pub const CONTACT_SIZE: &str = "l (contact size, m)";

/// The name of [`Error::InvalidParameter`] for a curve whose smallest contact size is not below
/// its largest.
pub const SMALLEST_CONTACT_SIZE: &str = "l_min (smallest contact size, m)";

/// Chebyshev nodes of the interpolant that locates an extremum of the load scan.
const EXTREMUM_NODES: usize = 10;

/// The contact of size `ℓ` (m): `S = πγ/(2μℓ)`, `A = (2WR²/(γℓ²))^{1/2}`, then `F` from the
/// solver, `f = F·16μℓ³/(3R)` (sphere) or `F·πμℓ²/R` (cylinder), `δ = δ̂ℓ²/R` (module docs), and
/// the stability from `df/dℓ`, `dδ/dℓ`. `ℓ` must lie in [`Material::size_range`].
pub fn contact_at_size(
    indenter: Indenter,
    material: &Material,
    contact_size: f64,
    options: &Options,
) -> Result<Contact> {
    let family = Family::new(indenter, material, options)?;
    family.check_size(contact_size)?;
    family.contact(contact_size)
}

/// All contacts carrying the load `P` (N, or N/m), in increasing contact size.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadSolutions {
    /// The imposed load.
    pub load: f64,
    /// Every solution in the solver's range, smallest contact first.
    pub branches: Vec<Contact>,
    /// Index in `branches` of the stable branch with the largest contact (the one a load-
    /// controlled experiment follows), if any.
    pub selected: Option<usize>,
    /// Branches that exist outside the solver's range (`S > 1e6` or `S < 1e-6`), in words.
    pub notes: Vec<String>,
}

impl LoadSolutions {
    /// The stable branch with the largest contact.
    pub fn stable(&self) -> Option<&Contact> {
        self.selected.map(|i| &self.branches[i])
    }
}

/// What is given of a physical contact: the load or the contact size.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Given {
    /// The load `P` (N, or N/m for the cylinder).
    Load(f64),
    /// The contact size `ℓ` (m).
    ContactSize(f64),
}

impl Given {
    /// `"load"` or `"contact_size"` (the `given` of the JSON).
    pub fn name(&self) -> &'static str {
        match self {
            Given::Load(_) => "load",
            Given::ContactSize(_) => "contact_size",
        }
    }
}

/// The contacts of a material at a given load ([`contact_at_load`]: every branch) or contact
/// size ([`contact_at_size`]: the one contact, selected).
pub fn contacts(
    indenter: Indenter,
    material: &Material,
    given: Given,
    options: &Options,
) -> Result<LoadSolutions> {
    match given {
        Given::Load(p) => contact_at_load(indenter, material, p, options),
        Given::ContactSize(l) => {
            let c = contact_at_size(indenter, material, l, options)?;
            Ok(LoadSolutions {
                load: c.load,
                branches: vec![c],
                selected: Some(0),
                notes: Vec::new(),
            })
        }
    }
}

/// A log-spaced scan of `g(ln ℓ)`.
pub(super) fn scan(
    t_lo: f64,
    t_hi: f64,
    per_unit: f64,
    g: &mut dyn FnMut(f64) -> Result<f64>,
) -> Result<Vec<(f64, f64)>> {
    scan_points(t_lo, t_hi, per_unit)
        .into_iter()
        .map(|t| Ok((t, g(t)?)))
        .collect()
}

/// The points `t` of [`scan`]: `per_unit` per unit of `t` (at least 3), both ends included.
pub(super) fn scan_points(t_lo: f64, t_hi: f64, per_unit: f64) -> Vec<f64> {
    let n = (((t_hi - t_lo) * per_unit).ceil() as usize).max(2);
    (0..=n)
        .map(|i| {
            if i == n {
                t_hi
            } else {
                t_lo + (t_hi - t_lo) * i as f64 / n as f64
            }
        })
        .collect()
}

/// The contacts that carry the load `P`: every `ℓ` in the solver's range with `f(ℓ) = P`, found
/// by a log-spaced scan (2 per e-fold), a Brent refinement of every local extremum of the scan
/// that could hide two roots (a minimum above `P`, a maximum below it) and Brent root finding
/// in every bracket. Each carries its stability (`df/dℓ > 0` under load
/// control). Roots to relative 1e-12 in `ℓ`.
pub fn contact_at_load(
    indenter: Indenter,
    material: &Material,
    load: f64,
    options: &Options,
) -> Result<LoadSolutions> {
    if !load.is_finite() {
        return Err(Error::InvalidParameter {
            name: "P (load)",
            value: load,
            range: "finite".into(),
        });
    }
    let family = Family::new(indenter, material, options)?;
    let (lo, hi) = family.size_range();
    let (t_lo, t_hi) = (lo.ln(), hi.ln());
    let mut g = |t: f64| family.load(t.exp().clamp(lo, hi), false).map(|f| f - load);
    // the scan on the cheaper scan grid where its sign is certain (the solver's grid elsewhere):
    // it only brackets. The ends of every bracket keep their scan-grid values: outside the
    // margin their signs are the solver's (within it they were solved), and Brent's root finder
    // needs of its bracket's ends only the signs; its iterates, which locate the root, are the
    // solver's
    let scanner = family.scan_family();
    let cheap = |t: f64| -> Option<f64> {
        let f = scanner.as_ref()?.load(t.exp().clamp(lo, hi), false).ok()?;
        let v = f - load;
        (v.abs() > SCAN_MARGIN * (f.abs() + load.abs())).then_some(v)
    };
    let samples = scan(t_lo, t_hi, 2.0, &mut |t| cheap(t).map_or_else(|| g(t), Ok))?;
    // refine the local extrema of the scan behind which two roots can hide between two
    // samples: a minimum whose sample is above zero or a maximum whose sample is below (the
    // true extremum, beyond the sample, may cross zero). A minimum sampled at or below zero
    // (a maximum at or above) already has every crossing beside it bracketed by the samples:
    // refining it would add a point, never a root
    let mut extra = Vec::new();
    for w in samples.windows(3) {
        let (a, b, c) = (w[0], w[1], w[2]);
        let is_min = b.1 <= a.1 && b.1 <= c.1 && b.1 > 0.0;
        let is_max = b.1 >= a.1 && b.1 >= c.1 && b.1 < 0.0;
        if is_min || is_max {
            let sign = if is_min { 1.0 } else { -1.0 };
            // located on a Chebyshev interpolant of the window (scan grid) where it resolves
            // `g`, the value there from the solver's grid
            let mut h = |t: f64| match &scanner {
                Some(c) => c.load(t.exp().clamp(lo, hi), false).map(|f| f - load),
                None => g(t),
            };
            let cheb = Chebyshev::new(&mut h, a.0, c.0, EXTREMUM_NODES)?;
            if cheb.tail() <= 1e-6 {
                let (t, _) = brent_min(&mut |t| Ok(sign * cheb.eval(t)), a.0, c.0, 1e-10)?;
                extra.push((t, g(t)?));
            } else {
                let (t, v) = brent_min(&mut |t| Ok(sign * g(t)?), a.0, c.0, 1e-10)?;
                extra.push((t, sign * v));
            }
        }
    }
    let mut samples: Vec<(f64, f64)> = samples.into_iter().chain(extra).collect();
    samples.sort_by(|p, q| p.0.total_cmp(&q.0));
    samples.dedup_by(|p, q| (p.0 - q.0).abs() < 1e-13);
    let mut roots = Vec::new();
    for w in samples.windows(2) {
        let ((ta, ga), (tb, gb)) = (w[0], w[1]);
        if ga == 0.0 {
            roots.push(ta);
        } else if ga * gb < 0.0 {
            roots.push(brent_root(&mut g, ta, tb, ga, gb, 1e-13)?);
        }
    }
    if let Some(&(t, v)) = samples.last() {
        if v == 0.0 {
            roots.push(t);
        }
    }
    roots.dedup_by(|p, q| (*p - *q).abs() < 1e-12);
    let mut branches = roots
        .iter()
        .map(|&t| family.contact(t.exp().clamp(lo, hi)))
        .collect::<Result<Vec<_>>>()?;
    // the load is given, ℓ is computed: its error is the load's over the slope, plus the root
    // tolerance (1e-13 in ln ℓ); the indentation inherits it through dδ/dℓ
    for c in &mut branches {
        let dl = c.load_error / c.load_slope.abs() + 1e-13 * c.contact_size;
        c.contact_size_error = dl;
        if let Some(d) = c.indentation_slope {
            c.indentation_error += d.abs() * dl;
        }
    }
    branches.sort_by(|p, q| p.contact_size.total_cmp(&q.contact_size));
    let mut notes = Vec::new();
    // beyond the small-contact end (S > 1e6): the liquid asymptote tells whether f reaches P
    let first = samples[0].1 + load;
    // on a layer the ends of the range may be the thickness number's (t/l in [0.01, 1e4])
    let (small_end, large_end) = if options.layer.is_some() {
        (
            "S > 1e6 or t/l > 1e4, outside the solver's range",
            "S < 1e-6 or t/l < 0.01, outside the solver's range",
        )
    } else {
        (
            "S > 1e6, outside the solver's range",
            "S < 1e-6, outside the solver's range",
        )
    };
    if options.layer.is_none() {
        let below = family.load(lo * 1e-3, true)?;
        if (first - load) * (below - load) < 0.0 {
            notes.push(format!(
                "a further (unstable) branch lies at a contact size below {lo:e} m \
                 ({small_end}): not computed"
            ));
        }
    }
    let last = samples[samples.len() - 1].1;
    if last < 0.0 {
        notes.push(format!(
            "a (stable) branch lies at a contact size above {hi:e} m ({large_end}): not \
             computed"
        ));
    }
    let selected = branches
        .iter()
        .enumerate()
        .rev()
        .find(|(_, c)| c.stable_load_control)
        .map(|(i, _)| i);
    if branches.is_empty() {
        // the smallest sample, on the solver's grid
        let t_min = samples
            .iter()
            .min_by(|p, q| p.1.total_cmp(&q.1))
            .map(|p| p.0)
            .expect("non-empty scan");
        let min = g(t_min)? + load;
        let why = if last < 0.0 {
            format!(
                "the load {load:e} {} needs a contact size above {hi:e} m ({large_end})",
                indenter.load_unit()
            )
        } else if notes.is_empty() {
            format!(
                "the load {load:e} {} is below the pull-off force (the minimum load over the \
                 family, about {min:e}): no contact",
                indenter.load_unit()
            )
        } else {
            format!(
                "the load {load:e} {} is carried only by contacts outside the solver's range \
                 (contact sizes below {lo:e} m, {small_end})",
                indenter.load_unit()
            )
        };
        return Err(Error::NoSolution(why));
    }
    Ok(LoadSolutions {
        load,
        branches,
        selected,
        notes,
    })
}

/// From this many contacts on, the load curve on a layer reads its contacts from interpolants
/// of the family (`physical::family_table`, about 50–100 solves for a default range) instead of
/// solving each one, if they are also at least twice the table's first nodes (56 for a range of
/// up to 2.5 e-folds in `ℓ`, 112 up to 5: the default range on the README's film is 4.5).
pub const CURVE_TABLE_MIN_POINTS: usize = 80;

/// Options of [`load_curve`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveOptions {
    /// Smallest contact size (m); default `max(ℓ_min, ℓ_c/30)` with `ℓ_c` the load-controlled
    /// pull-off size (on a layer, from [`CURVE_TABLE_MIN_POINTS`] contacts on, as the scan grid
    /// locates it: within ~1e-5 of the pull-off's, whose own size the curve marks).
    pub size_min: Option<f64>,
    /// Largest contact size (m); default `min(ℓ_max, 2 ℓ₀)` with `ℓ₀` the zero-load size (where
    /// every contact is a solve, located on the scan grid: within ~1e-5 on a layer).
    pub size_max: Option<f64>,
    /// Number of log-spaced points (the pull-off points are added).
    pub points: usize,
}

impl Default for CurveOptions {
    fn default() -> Self {
        CurveOptions {
            size_min: None,
            size_max: None,
            points: 121,
        }
    }
}

/// A load curve: contacts along the family, in increasing size, with the pull-off points. The
/// slopes `df/dℓ`, `dδ/dℓ` of its points are differences between neighbouring points.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadCurve {
    /// The contacts, smallest first; each marked stable or unstable.
    pub points: Vec<Contact>,
    /// Pull-off under load control (minimum of `f`), if it lies in the range.
    pub pull_off_load: Option<PullOff>,
    /// Pull-off under displacement control (minimum of `δ`), if defined and in the range.
    pub pull_off_displacement: Option<PullOff>,
}

/// The load against contact size and indentation over the adhesive range (see
/// [`CurveOptions`]), each point with `f`, `δ`, `S`, `A`, `F` and its stability under load
/// (`df/dℓ > 0`) and displacement control (`dδ/dℓ > 0`). Each contact is the solver's at its
/// size (on the half-space read from the precomputed universal functions); on a layer, from
/// [`CURVE_TABLE_MIN_POINTS`] contacts on, they are read from Chebyshev interpolants in `ln ℓ`
/// of the family's own solves, each with an estimate that carries the nodes' estimates and the
/// interpolation error (`physical::family_table`; 56 solves for the 202 contacts of a
/// 200-point curve on a 100 µm film instead of 202), and so are its pull-offs, the minima of
/// those interpolants with their estimates (`physical::pull_off::from_table`).
pub fn load_curve(
    indenter: Indenter,
    material: &Material,
    curve: &CurveOptions,
    options: &Options,
) -> Result<LoadCurve> {
    load_curve_threaded(indenter, material, curve, options, 1, &|_, _| {})
}

/// [`load_curve`] with its contacts (independent solves, one per contact size) computed on
/// `threads` threads, the results in the order of the sizes: the curve is bit-identical for
/// every number of threads (1: the serial computation). `progress(done, total)` is called
/// after each contact of the curve.
pub fn load_curve_threaded(
    indenter: Indenter,
    material: &Material,
    curve: &CurveOptions,
    options: &Options,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<LoadCurve> {
    let family = Family::new(indenter, material, options)?;
    let (lo, _) = family.size_range();
    if curve.points < 2 || curve.points > 100_000 {
        return Err(Error::InvalidParameter {
            name: "points",
            value: curve.points as f64,
            range: "in [2, 100000]".into(),
        });
    }
    if let Some(c) = tabulated_curve(&family, curve, threads, progress)? {
        return Ok(c);
    }
    // the two pull-offs are independent (on two of the threads)
    let controls = curve_controls(&family);
    let mut pulls = crate::numerics::parallel::map_in_order(
        controls,
        threads,
        |&c| pull_off(indenter, material, c, options).ok(),
        &|_| {},
    )
    .into_iter();
    let pull_load = pulls
        .next()
        .flatten()
        .filter(|p| !p.liquid_asymptote && p.contact_size >= lo);
    let pull_disp = pulls.next().flatten();
    let (l_min, l_max) = curve_range(&family, curve, pull_load.map(|p| p.contact_size))?;
    let sizes = curve_sizes(l_min, l_max, curve.points, &[pull_load, pull_disp]);
    let total = sizes.len();
    let points = if super::family_table::pays(
        &family,
        l_min.ln(),
        l_max.ln(),
        total,
        CURVE_TABLE_MIN_POINTS,
    ) {
        // on a layer, from the interpolants of the family's own solves (module docs of
        // `family_table`): their nodes instead of one solve per contact
        let table = super::family_table::FamilyTable::build(
            &family,
            l_min.ln(),
            l_max.ln(),
            threads,
            progress,
        )?;
        tabulated_points(&family, &table, &sizes)?
    } else {
        solved_points(&family, &sizes, threads, progress)?
    };
    Ok(with_slopes(points, pull_load, pull_disp))
}

/// The contacts at `sizes`, each solved: independent, in the order of the sizes for any number
/// of threads (the first error in that order, as the serial loop).
fn solved_points(
    family: &Family,
    sizes: &[f64],
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<Contact>> {
    let total = sizes.len();
    crate::numerics::parallel::map_in_order(
        sizes,
        threads,
        |&l| family.contact_with(l, false),
        &|done| progress(done, total),
    )
    .into_iter()
    .collect()
}

/// The pull-offs a load curve marks: under load control, and under displacement control where
/// the indentation has a fixed reference.
fn curve_controls(family: &Family) -> &'static [Control] {
    if family.fixed_reference() {
        &[Control::Load, Control::Displacement]
    } else {
        &[Control::Load]
    }
}

/// The range of a load curve ([`CurveOptions`]), from the load-controlled pull-off size `l_c`
/// where it is known.
fn curve_range(family: &Family, curve: &CurveOptions, l_c: Option<f64>) -> Result<(f64, f64)> {
    let (lo, hi) = family.size_range();
    let (indenter, material) = (family.indenter, &family.material);
    let l_min = match curve.size_min {
        Some(l) => family.check_size(l)?,
        None => l_c
            .map(|l| l / 30.0)
            .unwrap_or(material.reference_size(indenter) * 1e-3)
            .max(lo),
    };
    let l_max = match curve.size_max {
        Some(l) => family.check_size(l)?,
        None => {
            let start = l_c.unwrap_or(l_min).max(l_min);
            zero_load_size(family, start)
                .map(|l0| 2.0 * l0)
                .unwrap_or(material.reference_size(indenter) * 2.0)
                .min(hi)
        }
    };
    if l_min >= l_max {
        return Err(Error::InvalidParameter {
            name: SMALLEST_CONTACT_SIZE,
            value: l_min,
            range: format!("below the largest contact size {l_max:e}"),
        });
    }
    Ok((l_min, l_max))
}

/// The contact sizes of a load curve: `points` log-spaced in `[l_min, l_max]` and the pull-off
/// sizes inside, in increasing order.
fn curve_sizes(l_min: f64, l_max: f64, points: usize, pulls: &[Option<PullOff>]) -> Vec<f64> {
    let mut sizes = crate::solve::log_space(l_min, l_max, points);
    for p in pulls.iter().flatten() {
        if p.contact_size > l_min && p.contact_size < l_max {
            sizes.push(p.contact_size);
        }
    }
    sizes.sort_by(f64::total_cmp);
    sizes.dedup();
    sizes
}

/// The contacts at `sizes` read from a family's table.
fn tabulated_points(
    family: &Family,
    table: &super::family_table::FamilyTable,
    sizes: &[f64],
) -> Result<Vec<Contact>> {
    sizes
        .iter()
        .map(|&l| {
            family.check_reference(l)?;
            Ok(family.contact_of(l, &table.point(family, l)))
        })
        .collect()
}

/// A load curve on a layer of at least [`CURVE_TABLE_MIN_POINTS`] contacts (issue 13): the
/// range starts from the load-controlled pull-off size as the scan grid locates it
/// ([`super::pull_off::scan_location`], within ~1e-5 of the pull-off's); where the table pays
/// ([`super::family_table::pays`]) it is built over the range and gives the contacts and the
/// pull-offs, the minima of its interpolants ([`super::pull_off::from_table`]: the coarse
/// grid's interpolant gives their error, as the coarse grid's search does for [`pull_off`])
/// instead of two searches of ~25 solves each; a pull-off the table does not hold, and every
/// pull-off and contact where it does not pay, is searched and solved as before. `None` (the
/// caller searches the pull-offs, then takes the range from them) on the half-space, for fewer
/// contacts, or where the scan grid does not locate the pull-off.
fn tabulated_curve(
    family: &Family,
    curve: &CurveOptions,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Option<LoadCurve>> {
    if !(family.solves()
        && family.options.layer.is_some()
        && curve.points >= CURVE_TABLE_MIN_POINTS)
    {
        return Ok(None);
    }
    let (lo, _) = family.size_range();
    let Some(t_c) = super::pull_off::scan_location(family, Control::Load)? else {
        return Ok(None);
    };
    let l_c = Some(t_c.exp()).filter(|&l| l >= lo);
    let (l_min, l_max) = curve_range(family, curve, l_c)?;
    let controls = curve_controls(family);
    let table = super::family_table::pays(
        family,
        l_min.ln(),
        l_max.ln(),
        curve.points + controls.len(),
        CURVE_TABLE_MIN_POINTS,
    )
    .then(|| {
        super::family_table::FamilyTable::build(family, l_min.ln(), l_max.ln(), threads, progress)
    })
    .transpose()?;
    // a pull-off the table does not hold is searched: the two independent (on two of the
    // threads), as in [`load_curve_threaded`]
    let pulls = crate::numerics::parallel::map_in_order(
        controls,
        threads,
        |&c| {
            table
                .as_ref()
                .and_then(|t| super::pull_off::from_table(family, t, c))
                .or_else(|| pull_off(family.indenter, &family.material, c, &family.options).ok())
        },
        &|_| {},
    );
    let pull_load = pulls[0].filter(|p| !p.liquid_asymptote && p.contact_size >= lo);
    let pull_disp = pulls.get(1).copied().flatten();
    let sizes = curve_sizes(l_min, l_max, curve.points, &[pull_load, pull_disp]);
    let points = match &table {
        Some(table) => tabulated_points(family, table, &sizes)?,
        None => solved_points(family, &sizes, threads, progress)?,
    };
    Ok(Some(with_slopes(points, pull_load, pull_disp)))
}

/// The curve from its contacts: the slopes `df/dℓ`, `dδ/dℓ` from the neighbours (central
/// inside, one-sided at the ends) and each contact's stability, the pull-off points marked by
/// the side they bound.
fn with_slopes(
    mut points: Vec<Contact>,
    pull_load: Option<PullOff>,
    pull_disp: Option<PullOff>,
) -> LoadCurve {
    // slopes from the neighbours (central inside, one-sided at the ends)
    let n = points.len();
    let slopes: Vec<(f64, Option<f64>)> = (0..n)
        .map(|i| {
            let (a, b) = (&points[i.saturating_sub(1)], &points[(i + 1).min(n - 1)]);
            let dl = b.contact_size - a.contact_size;
            let d = a
                .indentation_slope
                .map(|_| (b.indentation - a.indentation) / dl);
            ((b.load - a.load) / dl, d)
        })
        .collect();
    for (c, (ls, ds)) in points.iter_mut().zip(slopes) {
        c.load_slope = ls;
        c.indentation_slope = ds;
        c.stable_load_control = ls > 0.0;
        c.stable_displacement_control = ds.map(|d| d > 0.0);
        // the turning points themselves are marginal: marked by the side they bound
        if let Some(p) = &pull_load {
            c.stable_load_control = c.contact_size >= p.contact_size;
        }
        if let Some(p) = &pull_disp {
            c.stable_displacement_control = Some(c.contact_size >= p.contact_size);
        }
    }
    LoadCurve {
        points,
        pull_off_load: pull_load,
        pull_off_displacement: pull_disp,
    }
}

/// The zero-load contact size on the stable branch, searching upward from `start`: where a
/// curve's default range ends (twice it). Where every value is a solve (a layer, or a given
/// step) it is located on the family's scan grid (`Family::scan_family`: on a layer its load is
/// within ~1e-5 of its scale; the solver grid's 10 solves were ~60 ms of a 200-point film
/// curve's 0.7 s): the range end moves by about that much, and the curve's values are solved
/// or tabulated on the solver's grid as before. A tabulated family has no scan grid.
fn zero_load_size(family: &Family, start: f64) -> Option<f64> {
    let scan = family.scan_family();
    let family = scan.as_ref().unwrap_or(family);
    let (_, hi) = family.size_range();
    let mut g = |t: f64| family.load(t.exp(), false);
    let mut t0 = start.ln();
    let mut g0 = g(t0).ok()?;
    if g0 >= 0.0 {
        return None;
    }
    loop {
        let t1 = (t0 + 0.5).min(hi.ln());
        let g1 = g(t1).ok()?;
        if g1 >= 0.0 {
            return brent_root(&mut g, t0, t1, g0, g1, 1e-12).ok().map(f64::exp);
        }
        if t1 >= hi.ln() {
            return None;
        }
        (t0, g0) = (t1, g1);
    }
}
