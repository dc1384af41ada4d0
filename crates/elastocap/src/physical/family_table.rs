//! A family's contacts read from Chebyshev interpolants in `ln ℓ` of the solver's own points,
//! for the load curve and the force–indentation curve on a layer (where every point is a
//! solve): a curve of many contacts costs the interpolants' nodes instead of one solve (with its
//! error estimate) per contact.
//!
//! Along the family the load number `F(ℓ)` and the indentation number `δ̂(ℓ)` are smooth
//! functions of `t = ln ℓ` (on a layer `S = s/ℓ`, `A = a/ℓ` and `T = t/ℓ` all move with `ℓ`).
//! The table covers `[t_a, t_b]` with panels of [`NODES`] Chebyshev points (first kind), each a
//! full solve with its estimates `σ_F`, `σ_δ` ([`Family::point`]: the fine–coarse difference and
//! the round-off floor). At `t` the value is the panel's interpolant (barycentric form), and its
//! estimate bounds the two ways it can be wrong:
//!
//! $$ F(t) = \sum_i \ell_i(t) F_i, \qquad
//!    \sigma_F(t) = \sum_i |\ell_i(t)|\,\sigma_{F,i} + E_F, \qquad
//!    E_F = 2\,(|c_{n-1}| + |c_{n-2}|), $$
//!
//! the nodes' own errors carried through the interpolation (`ℓ_i` the Lagrange basis; `Σ|ℓ_i|`
//! is at most the Lebesgue constant, 3.08 for 28 points, and 1 at a node), and the interpolation
//! error of the exact function: with Chebyshev coefficients `c_k` that decay at least like
//! `2^{−k}` near the end, `2 Σ_{k ≥ n} |a_k| ≤ 2 |a_{n−1}|`, which the last two coefficients
//! bound. A panel is halved (down to a width of 1/16) until `E` is below a quarter of the
//! smallest node estimate on it (or at the rounding of its values, `64 ε` of their largest), so
//! that the interpolation adds at most that to the estimates; where halving stops reducing `E`
//! (below a quarter of the parent's), `E` is the noise of the values, and the panel is kept
//! with it. Tested here on synthetic families (resolved by halving; noise stops the halving)
//! and in `tests/physical_layer.rs` (`layered_curves_from_the_table_hold_their_estimates`,
//! `layered_force_curves_from_the_table_hold_their_estimates`): the table's contacts against
//! solves at the same sizes and against references solved finer and wider.
//!
//! **Minima** ([`FamilyTable::optimum`]: a load curve's pull-offs). The physical value
//! `g = G(t)u(t)` (`G` = `F` or `δ̂`, `u ∝ e^{pt}` its unit) of the fine grid's interpolant has
//! its minimum at `t_f`, the coarse grid's (the nodes' coarse references, interpolated alike)
//! at `t_c`; the location error is
//!
//! $$ \Delta t = |t_f - t_c| + \frac{(2E_f + E_c)\,(B_1 \tfrac{2}{b-a} + p)\,u}{g'' - E_f''} + 10^{-12}, $$
//!
//! the two grids' optima as the searched pull-off's estimate (`physical::pull_off`), and the
//! interpolation error of the slope of both interpolants (`B_1 = Σ_j 2^{−(j+1)} min(k², k/√(1−x²))`,
//! `k = n + j`, under the decay the value bound assumes; the rounding of the values is in the
//! tails), over the curvature less its own interpolation bound. The minimised value carries
//! the pointwise estimate (the minima of two functions within `σ` of each other are within
//! `σ`), the other value adds its slope times `Δt`. Tested on a synthetic family with known
//! minima (`the_minimum_of_the_interpolant_and_its_error`: estimate twice the true error) and on
//! five films against the minimum of a finer grid
//! (`layered_curve_pull_offs_from_the_table_hold_their_estimates`).

use super::family::{Family, Point};
use crate::error::Result;
use std::f64::consts::PI;

/// Chebyshev points per panel.
const NODES: usize = 28;
/// The widest panel in `ln ℓ`: half of a default load curve's range (ln 90 ≈ 4.5 on the README's
/// film, 4.8 for the cylinder there), so that such a curve takes two panels when they resolve it.
const WIDTH: f64 = 2.5;
/// The narrowest panel (halving stops there).
const MIN_WIDTH: f64 = 1.0 / 16.0;
/// A panel is kept when its interpolation error is below this fraction of the smallest node
/// estimate on it.
const TAIL_FRACTION: f64 = 0.25;

/// One panel: its nodes' values and estimates, and the interpolation errors `E`.
#[derive(Clone, Debug)]
struct Panel {
    a: f64,
    b: f64,
    /// The contact sizes of the nodes (`ℓ_i = e^{t_i}`, as solved).
    sizes: Vec<f64>,
    points: Vec<Point>,
    load_tail: f64,
    indentation_tail: f64,
}

/// The interpolants of one family on `[t_a, t_b]` (module docs).
#[derive(Clone, Debug)]
pub(super) struct FamilyTable {
    panels: Vec<Panel>,
}

/// `x_i = cos((2i + 1)π/(2n))` and the barycentric weights `(−1)^i sin((2i + 1)π/(2n))`.
fn nodes() -> ([f64; NODES], [f64; NODES]) {
    let mut x = [0.0; NODES];
    let mut w = [0.0; NODES];
    for i in 0..NODES {
        let theta = PI * (2 * i + 1) as f64 / (2 * NODES) as f64;
        x[i] = theta.cos();
        w[i] = if i % 2 == 0 { 1.0 } else { -1.0 } * theta.sin();
    }
    (x, w)
}

/// The Lagrange basis `ℓ_i(x)` at `x ∈ [−1, 1]` (the unit vector at a node).
fn lagrange(x: f64) -> [f64; NODES] {
    let (xs, ws) = nodes();
    let mut l = [0.0; NODES];
    if let Some(i) = xs.iter().position(|&xi| xi == x) {
        l[i] = 1.0;
        return l;
    }
    let mut sum = 0.0;
    for i in 0..NODES {
        l[i] = ws[i] / (x - xs[i]);
        sum += l[i];
    }
    for v in &mut l {
        *v /= sum;
    }
    l
}

/// `2 (|c_{n−1}| + |c_{n−2}|)` of the values at the nodes.
fn tail(values: &[f64]) -> f64 {
    let c = crate::numerics::roots::chebyshev_coefficients(values);
    let n = c.len();
    2.0 * (c[n - 1].abs() + c[n - 2].abs())
}

/// Whether a panel's interpolation error `tail` is small enough: below [`TAIL_FRACTION`] of
/// the smallest estimate of its nodes, or at the rounding of its values (`64 ε` of the largest).
fn resolved(tail: f64, values: &[f64], errors: &[f64]) -> bool {
    let floor = 64.0 * f64::EPSILON * values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let smallest = errors.iter().copied().fold(f64::INFINITY, f64::min);
    tail <= (TAIL_FRACTION * smallest).max(floor)
}

/// A panel still to solve: its ends in `t` and its parent's tails `(E_F, E_δ)` (none for the
/// first panels).
type Pending = (f64, f64, Option<(f64, f64)>);

/// The panels a table of `[t_a, t_b]` starts from (before any halving).
fn pieces(t_a: f64, t_b: f64) -> usize {
    (((t_b - t_a) / WIDTH).ceil() as usize).max(1)
}

/// Whether `points` contacts of `family` on `[t_a, t_b]` are to be read from a table: on a
/// layer (where every point is a solve), from `min_points` on, and where the table is cheaper
/// than the solves: they are at least twice its first panels' nodes (one halving of each), so
/// that it pays even where the family needs it.
pub(super) fn pays(family: &Family, t_a: f64, t_b: f64, points: usize, min_points: usize) -> bool {
    family.solves()
        && family.options.layer.is_some()
        && points >= min_points
        && points >= 2 * NODES * pieces(t_a, t_b)
}

impl FamilyTable {
    /// The table of `family` on `[t_a, t_b]` (`t = ln ℓ`, sizes in the family's range), the
    /// nodes of each panel solved on `threads` threads (the same table for any number);
    /// `progress(done, expected)` after each panel, `expected` growing as panels are halved.
    pub(super) fn build(
        family: &Family,
        t_a: f64,
        t_b: f64,
        threads: usize,
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<FamilyTable> {
        FamilyTable::build_with(t_a, t_b, threads, progress, &|l| {
            family.point(family.check_size(l)?)
        })
    }

    /// [`Self::build`] from the points `point(ℓ)`. A failed panel is halved unless halving has
    /// stopped paying: where its tail is not below a quarter of its parent's (an interpolation
    /// error falls by orders of magnitude when the panel is halved), the tail is the noise of
    /// the values (a family whose grid steps with `ℓ`), which more nodes would not remove; the
    /// panel is kept with that tail in its estimates.
    fn build_with(
        t_a: f64,
        t_b: f64,
        threads: usize,
        progress: &(dyn Fn(usize, usize) + Sync),
        point: &(dyn Fn(f64) -> Result<Point> + Sync),
    ) -> Result<FamilyTable> {
        let pieces = pieces(t_a, t_b);
        let edge = |k: usize| {
            if k == pieces {
                t_b
            } else {
                t_a + (t_b - t_a) * k as f64 / pieces as f64
            }
        };
        // panels still to solve, last first (a stack: the panels come out in order of t), each
        // with its parent's tails
        let mut pending: Vec<Pending> = (0..pieces)
            .rev()
            .map(|k| (edge(k), edge(k + 1), None))
            .collect();
        let mut panels = Vec::new();
        let mut solves = 0;
        let (xs, _) = nodes();
        while let Some((a, b, parent)) = pending.pop() {
            let sizes: Vec<f64> = xs
                .iter()
                .map(|&x| {
                    (0.5 * (a + b) + 0.5 * (b - a) * x)
                        .exp()
                        .clamp(t_a.exp(), t_b.exp())
                })
                .collect();
            let points =
                crate::numerics::parallel::map_in_order(&sizes, threads, |&l| point(l), &|_| {})
                    .into_iter()
                    .collect::<Result<Vec<Point>>>()?;
            solves += NODES;
            let loads: Vec<f64> = points.iter().map(|p| p.load_number).collect();
            let depths: Vec<f64> = points.iter().map(|p| p.indentation_number).collect();
            let (load_tail, indentation_tail) = (tail(&loads), tail(&depths));
            let load_errors: Vec<f64> = points.iter().map(|p| p.load_number_error).collect();
            let depth_errors: Vec<f64> =
                points.iter().map(|p| p.indentation_number_error).collect();
            let load_ok = resolved(load_tail, &loads, &load_errors);
            let depth_ok = resolved(indentation_tail, &depths, &depth_errors);
            // halving stalled: a failing tail not below a quarter of the parent's
            let stalled = parent.is_some_and(|(pl, pd)| {
                (!load_ok && load_tail >= 0.25 * pl) || (!depth_ok && indentation_tail >= 0.25 * pd)
            });
            let resolved_or_stalled = (load_ok && depth_ok) || stalled;
            if !resolved_or_stalled && b - a > MIN_WIDTH {
                let m = 0.5 * (a + b);
                let tails = Some((load_tail, indentation_tail));
                pending.push((m, b, tails));
                pending.push((a, m, tails));
            } else {
                panels.push(Panel {
                    a,
                    b,
                    sizes,
                    points,
                    load_tail,
                    indentation_tail,
                });
            }
            progress(solves, solves + NODES * pending.len());
        }
        Ok(FamilyTable { panels })
    }

    /// For each panel `[a, b]` the Chebyshev coefficients (in `t = ln ℓ`) of two functions of
    /// its nodes' contacts, `values(ℓ_i, point_i)` (e.g. the physical load and indentation, for
    /// a root search on the interpolants whose values [`Self::point`] then gives).
    pub(super) fn coefficients(
        &self,
        values: impl Fn(f64, &Point) -> (f64, f64),
    ) -> Vec<(f64, f64, Vec<f64>, Vec<f64>)> {
        self.panels
            .iter()
            .map(|p| {
                let (first, second): (Vec<f64>, Vec<f64>) = p
                    .sizes
                    .iter()
                    .zip(&p.points)
                    .map(|(&l, q)| values(l, q))
                    .unzip();
                (
                    p.a,
                    p.b,
                    crate::numerics::roots::chebyshev_coefficients(&first),
                    crate::numerics::roots::chebyshev_coefficients(&second),
                )
            })
            .collect()
    }

    /// `(F, δ̂, σ_F, σ_δ)` at `t = ln ℓ` in the table's range (module docs).
    fn interpolate(&self, t: f64) -> (f64, f64, f64, f64) {
        let panel = self
            .panels
            .iter()
            .find(|p| t <= p.b)
            .unwrap_or(&self.panels[self.panels.len() - 1]);
        let x = ((2.0 * t - panel.a - panel.b) / (panel.b - panel.a)).clamp(-1.0, 1.0);
        let basis = lagrange(x);
        let (mut load, mut load_error, mut depth, mut depth_error) = (0.0, 0.0, 0.0, 0.0);
        for (l_i, p) in basis.iter().zip(&panel.points) {
            load += l_i * p.load_number;
            load_error += l_i.abs() * p.load_number_error;
            depth += l_i * p.indentation_number;
            depth_error += l_i.abs() * p.indentation_number_error;
        }
        (
            load,
            depth,
            load_error + panel.load_tail,
            depth_error + panel.indentation_tail,
        )
    }

    /// The point at `ℓ` (`ln ℓ` in the table's range): `F`, `δ̂` interpolated with their
    /// estimates (module docs), `S`, `A` and the unknowns those of a solve at `ℓ`.
    pub(super) fn point(&self, family: &Family, l: f64) -> Point {
        let (load, depth, load_error, depth_error) = self.interpolate(l.ln());
        let (tension, adhesion) = family.numbers(l);
        Point {
            tension,
            adhesion,
            load_number: load,
            load_number_error: load_error,
            indentation_number: depth,
            indentation_number_error: depth_error,
            unknowns: family.unknowns_at(l, tension),
            coarse: None,
        }
    }
}

/// Which of a table's two numbers: the load number `F` or the indentation number `δ̂`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Number {
    Load,
    Indentation,
}

/// The minimum in `t = ln ℓ` of a physical value of a family read from its table (the load
/// `f = F·f_u(ℓ)` or the indentation `δ = δ̂·ℓ²/R`; [`FamilyTable::optimum`]): where it lies,
/// with a bound of its distance to the exact family's minimum, and the load and indentation
/// there with their estimates.
#[derive(Clone, Copy, Debug)]
pub(super) struct TableOptimum {
    /// `t` of the minimum of the fine grid's interpolant.
    pub(super) t: f64,
    /// Bound of `|t − t_exact|`.
    pub(super) location_error: f64,
    /// The physical load (N or N/m) and indentation (m) at `t`, each with its estimate: the
    /// table's pointwise estimate, and where the value is not stationary at the minimum its
    /// slope times the location error.
    pub(super) load: (f64, f64),
    pub(super) indentation: (f64, f64),
}

/// The bound of the `m`-th `x`-derivative (`m` ≤ 2) at `x` of a panel's interpolation error
/// per unit of its value bound `E`, under the decay the value bound assumes (module docs:
/// `|a_{n+j}| ≤ 2^{−(j+1)} E/2` beyond the last coefficient, the interpolant's aliased terms no
/// larger): `Σ_j 2^{−(j+1)} B_m(n + j, x)`, with `B_m(k, x)` the bound of `|T_k^{(m)}(x)|`:
/// `B_0 = 1`; `B_1 = min(k², k/√(1 − x²))` (Bernstein's inequality inside); `B_2 =
/// min(k²(k² − 1)/3, (k|x|/√(1 − x²) + k²)/(1 − x²))` (from `(1 − x²)T_k'' = xT_k' − k²T_k`).
/// At `x = 0` the slope's factor is `n + 1`, at the ends `n² + 2n + 3`.
fn tail_derivative_factor(m: usize, x: f64) -> f64 {
    let root = (1.0 - x * x).max(0.0).sqrt();
    (0..400)
        .map(|j| {
            let k = (NODES + j) as f64;
            let b = match m {
                0 => 1.0,
                1 => (k * k).min(k / root),
                _ => {
                    (k * k * (k * k - 1.0) / 3.0).min((k * x.abs() / root + k * k) / (root * root))
                }
            };
            b * 0.5f64.powi(j as i32 + 1)
        })
        .sum()
}

/// One number's interpolant on one panel in physical units, `g = G(t)u(t)` (`G` the number's
/// Chebyshev series, `u = e^{pt}·const` its unit, `p` = [`unit_power`]), with the series of
/// `G'` and `G''`.
struct PanelSeries<'a> {
    family: &'a Family,
    panel: &'a Panel,
    number: Number,
    series: [Vec<f64>; 3],
}

impl<'a> PanelSeries<'a> {
    /// `None` where the coarse values are asked for and a node has none.
    fn new(family: &'a Family, panel: &'a Panel, number: Number, coarse: bool) -> Option<Self> {
        let c = crate::numerics::roots::chebyshev_coefficients(&panel.values(number, coarse)?);
        let d1 = crate::numerics::roots::chebyshev_derivative(&c);
        let d2 = crate::numerics::roots::chebyshev_derivative(&d1);
        Some(PanelSeries {
            family,
            panel,
            number,
            series: [c, d1, d2],
        })
    }

    /// `(g, g', g'')` in `t` at `t` (clamped to the panel).
    fn at(&self, t: f64) -> [f64; 3] {
        let x = self.panel.x(t);
        let [g0, g1, g2] = self
            .series
            .each_ref()
            .map(|c| crate::numerics::roots::clenshaw(c, x));
        let dx = 2.0 / (self.panel.b - self.panel.a);
        let (g1, g2) = (g1 * dx, g2 * dx * dx);
        let p = unit_power(self.family, self.number);
        let u = unit(self.family, self.number, t.exp());
        [
            g0 * u,
            (g1 + p * g0) * u,
            (g2 + 2.0 * p * g1 + p * p * g0) * u,
        ]
    }
}

impl Panel {
    /// The fine (or coarse) values of one number at the nodes (`None` where a node has no
    /// coarse reference).
    fn values(&self, number: Number, coarse: bool) -> Option<Vec<f64>> {
        self.points
            .iter()
            .map(|p| match (coarse, number) {
                (false, Number::Load) => Some(p.load_number),
                (false, Number::Indentation) => Some(p.indentation_number),
                (true, Number::Load) => p.coarse.map(|c| c.0),
                (true, Number::Indentation) => p.coarse.map(|c| c.1),
            })
            .collect()
    }

    fn tail(&self, number: Number) -> f64 {
        match number {
            Number::Load => self.load_tail,
            Number::Indentation => self.indentation_tail,
        }
    }

    fn x(&self, t: f64) -> f64 {
        ((2.0 * t - self.a - self.b) / (self.b - self.a)).clamp(-1.0, 1.0)
    }
}

impl FamilyTable {
    fn panel_at(&self, t: f64) -> &Panel {
        self.panels
            .iter()
            .find(|p| t <= p.b)
            .unwrap_or(&self.panels[self.panels.len() - 1])
    }

    /// The minimum of the physical value of `number` over the table on the fine (or coarse)
    /// interpolant: the lowest of the roots of its slope where the slope turns from negative
    /// to positive inside a panel (64 samples per panel, then Brent's root finder on the
    /// polynomial), `None` where there is none, or where an end of the table or a panel's edge
    /// is lower (the minimum is not interior to one panel).
    fn minimum(&self, family: &Family, number: Number, coarse: bool) -> Option<f64> {
        const SAMPLES: usize = 64;
        let mut best: Option<(f64, f64)> = None;
        let mut lowest_edge = f64::INFINITY;
        for panel in &self.panels {
            let series = PanelSeries::new(family, panel, number, coarse)?;
            // `(g, g')` at `t`, read from this panel
            let at = |t: f64| -> (f64, f64) {
                let [g, slope, _] = series.at(t);
                (g, slope)
            };
            let samples: Vec<(f64, (f64, f64))> = (0..=SAMPLES)
                .map(|k| {
                    let t = panel.a + (panel.b - panel.a) * k as f64 / SAMPLES as f64;
                    (t, at(t))
                })
                .collect();
            lowest_edge = lowest_edge.min(samples[0].1 .0).min(samples[SAMPLES].1 .0);
            for w in samples.windows(2) {
                let ((ta, (_, da)), (tb, (_, db))) = (w[0], w[1]);
                if !(da < 0.0 && db >= 0.0) {
                    continue;
                }
                let mut slope = |t: f64| -> Result<f64> { Ok(at(t).1) };
                let root = if db == 0.0 {
                    tb
                } else {
                    crate::numerics::roots::brent_root(&mut slope, ta, tb, da, db, 1e-14).ok()?
                };
                let v = at(root).0;
                if best.is_none_or(|(_, bv)| v < bv) {
                    best = Some((root, v));
                }
            }
        }
        best.filter(|&(_, v)| v < lowest_edge).map(|(t, _)| t)
    }

    /// The minimum of the physical load (`control`: load) or indentation (displacement) of the
    /// family over the table ([`TableOptimum`]), `None` where it is not interior to a panel of
    /// the table (on the fine or the coarse interpolant), or the nodes have no coarse
    /// references. The location error is the distance of the fine and coarse interpolants'
    /// minima (the error of the fine grid's, as [`super::pull_off`] estimates it from the two
    /// grids' optima), plus the panel's interpolation error in the slope of both
    /// interpolants (twice the fine's and the coarse's, [`tail_derivative_factor`]; the tails
    /// carry the rounding of the values too), over the curvature (less its own interpolation
    /// bound), plus the root finder's `1e-12`. The value that is stationary
    /// there (the load under load control) carries the table's pointwise estimate at the
    /// larger of its values at `t` and `t ± Δt` (the exact minimum lies within `Δt`: the
    /// minima of two functions that differ by at most `σ` differ by at most `σ`); the other
    /// adds its slope times `Δt` and its curvature times `Δt²`.
    pub(super) fn optimum(&self, family: &Family, number: Number) -> Option<TableOptimum> {
        let t = self.minimum(family, number, false)?;
        let tc = self.minimum(family, number, true)?;
        let panel = self.panel_at(t);
        if self.panel_at(tc).a != panel.a {
            return None;
        }
        let x = panel.x(t);
        let dx = 2.0 / (panel.b - panel.a);
        let p = unit_power(family, number).abs();
        let u = unit(family, number, t.exp());
        let [_, _, curvature] = PanelSeries::new(family, panel, number, false)?.at(t);
        let coarse_panel_tail = tail(&panel.values(number, true)?);
        let tails = 2.0 * panel.tail(number) + coarse_panel_tail;
        let slope_tail = tails * (tail_derivative_factor(1, x) * dx + p) * u;
        let curvature_tail = panel.tail(number)
            * (tail_derivative_factor(2, x) * dx * dx
                + 2.0 * p * tail_derivative_factor(1, x) * dx
                + p * p)
            * u;
        let bent = curvature - curvature_tail;
        if bent.is_nan() || bent <= 0.0 {
            return None;
        }
        let location_error = (t - tc).abs() + slope_tail / bent + 1e-12;
        let value_at = |which: Number| -> Option<(f64, f64)> {
            let [v, slope, curv] = PanelSeries::new(family, panel, which, false)?.at(t);
            let estimate = [t - location_error, t, t + location_error]
                .iter()
                .map(|&s| self.estimate(family, which, s))
                .fold(0.0f64, f64::max);
            // the minimised value is stationary at the minimum; the other moves with `t`
            let moved = if which == number {
                0.0
            } else {
                slope.abs() * location_error + curv.abs() * location_error * location_error
            };
            Some((v, estimate + moved))
        };
        Some(TableOptimum {
            t,
            location_error,
            load: value_at(Number::Load)?,
            indentation: value_at(Number::Indentation)?,
        })
    }

    /// The table's pointwise estimate of the physical value of a number at `t` (module docs).
    fn estimate(&self, family: &Family, number: Number, t: f64) -> f64 {
        let (_, _, load_error, depth_error) = self.interpolate(t);
        let e = match number {
            Number::Load => load_error,
            Number::Indentation => depth_error,
        };
        e * unit(family, number, t.exp())
    }
}

/// The exponent `p` of a number's unit, `u ∝ ℓ^p = e^{pt}`: the load scale `∝ ℓ³` (sphere) or
/// `ℓ²` (cylinder), the indentation's `ℓ²/R`.
fn unit_power(family: &Family, number: Number) -> f64 {
    match (number, family.indenter) {
        (Number::Load, super::Indenter::Sphere) => 3.0,
        _ => 2.0,
    }
}

/// A number's physical unit at `ℓ`: the load scale, or `ℓ²/R` for the indentation (on a layer
/// the indentation has no reference length: `δ = δ̂ ℓ²/R`).
fn unit(family: &Family, number: Number, l: f64) -> f64 {
    match number {
        Number::Load => family.material.load_scale(family.indenter, l),
        Number::Indentation => l * l / family.material.radius,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A point of the synthetic family `F = e^{−t} sin t`, `δ̂ = cos 10t` with estimates `σ`,
    /// plus a deterministic noise of amplitude `noise` (a hash of `t`'s bits).
    fn synthetic(t: f64, sigma: f64, noise: f64) -> Point {
        let bits = t.to_bits().wrapping_mul(0x9e37_79b9_7f4a_7c15);
        let u = (bits >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        Point {
            tension: 1.0,
            adhesion: 1.0,
            load_number: (-t).exp() * t.sin() + noise * u,
            load_number_error: sigma,
            indentation_number: (10.0 * t).cos() + noise * u,
            indentation_number_error: sigma,
            unknowns: 0,
            coarse: None,
        }
    }

    /// Panels until the tail is below a quarter of the estimates, and values within their
    /// estimates: a smooth family on `t ∈ [0, 5]` with `σ` = 1e-12 (`cos 10t` needs panels of
    /// half the widest) is resolved by halving and interpolated within its estimates, which stay
    /// within 4σ (checked at 400 points against the exact functions).
    #[test]
    fn a_smooth_family_is_interpolated_within_its_estimates() {
        let sigma = 1e-12;
        let table = FamilyTable::build_with(0.0, 5.0, 1, &|_, _| {}, &|l| {
            Ok(synthetic(l.ln(), sigma, 0.0))
        })
        .unwrap();
        assert!(table.panels.len() > 2, "{} panels", table.panels.len());
        for p in &table.panels {
            assert!(p.load_tail <= 0.25 * sigma && p.indentation_tail <= 0.25 * sigma);
        }
        for i in 0..=400 {
            let t = 5.0 * i as f64 / 400.0;
            let (f, d, ef, ed) = table.interpolate(t);
            assert!((f - (-t).exp() * t.sin()).abs() <= ef, "t = {t}: F");
            assert!((d - (10.0 * t).cos()).abs() <= ed, "t = {t}: delta");
            assert!(
                ef <= 4.0 * sigma && ed <= 4.0 * sigma,
                "t = {t}: {ef:e} {ed:e}"
            );
        }
    }

    /// Noise in the values (within their estimates, up to `σ`, as a family whose grid steps
    /// with `ℓ`) makes tails of about `σ/2` that no halving removes: the halving stops once the
    /// tails stop falling, instead of at the narrowest panels (80 on this range), and the values
    /// stay within their estimates.
    #[test]
    fn noise_stops_the_halving() {
        let (sigma, noise) = (1e-12, 2e-12);
        let table = FamilyTable::build_with(0.0, 5.0, 1, &|_, _| {}, &|l| {
            Ok(synthetic(l.ln(), sigma, noise))
        })
        .unwrap();
        let tails = table
            .panels
            .iter()
            .filter(|p| p.indentation_tail > 0.25 * sigma)
            .count();
        assert!(
            tails > 0,
            "the noise's tails are below the criterion: nothing stalled"
        );
        assert!(table.panels.len() <= 8, "{} panels", table.panels.len());
        for i in 0..=400 {
            let t = 5.0 * i as f64 / 400.0;
            let (f, _, ef, _) = table.interpolate(t);
            assert!((f - (-t).exp() * t.sin()).abs() <= ef, "t = {t}");
        }
    }

    /// The minimum of a table's interpolant and its error ([`FamilyTable::optimum`]) on a
    /// synthetic family whose physical load `f = K((t − 1)² + 0.5)` (sphere units, `K` the load
    /// scale's factor) and indentation `δ = ((t − 1.4)² + 0.3)/R` have known minima at
    /// `t = 1` and `1.4`: the fine values carry a smooth error `ε sin 2t` (in the units of each),
    /// the coarse ones three times it, and each node's estimate is their difference. Under both
    /// controls the located minimum lies within its location error of the exact one, and that
    /// error is not far above the true one (here the fine minimum moves by `ε|cos 2t₀|` and the
    /// coarse one by three times that: the estimate is twice the true error plus the
    /// interpolation bounds); the load at the load's minimum is within its estimate of the
    /// exact minimum, and the force at the indentation's minimum within its estimate of the
    /// exact force there.
    #[test]
    fn the_minimum_of_the_interpolant_and_its_error() {
        use crate::physical::{Indenter, Material, Options};
        let m = Material::new(1e-3, 1e3, 0.02, 0.002).unwrap();
        let family = Family::new(Indenter::Sphere, &m, &Options::default()).unwrap();
        let eps = 1e-7;
        let exact = |t: f64| {
            let f = (t - 1.0).powi(2) + 0.5;
            let d = (t - 1.4).powi(2) + 0.3;
            (f, d)
        };
        let point = |t: f64, k: f64| {
            let (f, d) = exact(t);
            // numbers: F = f e^{−3t}, δ̂ = δ e^{−2t} (units ∝ e^{3t}, e^{2t}: the
            // constants cancel in the locations and are checked in the values below)
            (
                (f + k * eps * (2.0 * t).sin()) * (-3.0 * t).exp(),
                (d + k * eps * (2.0 * t).sin()) * (-2.0 * t).exp(),
            )
        };
        let table = FamilyTable::build_with(0.0, 2.4, 1, &|_, _| {}, &|l| {
            let t = l.ln();
            let (f, d) = point(t, 1.0);
            let (fc, dc) = point(t, 3.0);
            let floor = 1e-15;
            Ok(Point {
                tension: 1.0,
                adhesion: 1.0,
                load_number: f,
                load_number_error: (f - fc).abs() + floor * f.abs(),
                indentation_number: d,
                indentation_number_error: (d - dc).abs() + floor * d.abs(),
                unknowns: 0,
                coarse: Some((fc, dc)),
            })
        })
        .unwrap();
        let load_unit = |t: f64| unit(&family, Number::Load, t.exp()) * (-3.0 * t).exp();
        let depth_unit = |t: f64| unit(&family, Number::Indentation, t.exp()) * (-2.0 * t).exp();
        for (number, t0) in [(Number::Load, 1.0), (Number::Indentation, 1.4)] {
            let o = table.optimum(&family, number).unwrap();
            let error = (o.t - t0).abs();
            // the fine interpolant's minimum moves by ε|cos 2t₀| (g = (t − t₀)² + c + ε sin 2t
            // in the units of each)
            let shift = eps * (2.0 * t0).cos().abs();
            assert!(
                error <= o.location_error,
                "{number:?}: {error:e} > {:e}",
                o.location_error
            );
            assert!(
                (error - shift).abs() < 0.1 * shift,
                "{number:?}: moved by {error:e}, expected {shift:e}"
            );
            assert!(
                o.location_error < 3.0 * error,
                "{number:?}: location error {:e} for a true {error:e}",
                o.location_error
            );
            let (f_exact, d_exact) = exact(t0);
            let (force, depth) = (f_exact * load_unit(t0), d_exact * depth_unit(t0));
            let (f, fe) = o.load;
            let (d, de) = o.indentation;
            assert!(
                (f - force).abs() <= fe,
                "{number:?}: load {f:e} against {force:e} ± {fe:e}"
            );
            assert!(
                (d - depth).abs() <= de,
                "{number:?}: depth {d:e} against {depth:e} ± {de:e}"
            );
        }
    }

    /// The barycentric basis is the Lagrange basis: it sums to 1, reproduces a polynomial of
    /// degree `NODES − 1` to rounding, its Lebesgue function stays below `(2/π) ln n + 1`, and
    /// it is the unit vector at the nodes.
    #[test]
    fn the_basis_interpolates_polynomials() {
        let (xs, _) = nodes();
        let poly = |x: f64| (0..NODES).fold(0.0, |acc, k| acc * x + (k as f64 - 11.5) / 7.0);
        for i in 0..=200 {
            let x = -1.0 + i as f64 / 100.0;
            let l = lagrange(x);
            let sum: f64 = l.iter().sum();
            assert!((sum - 1.0).abs() < 1e-14, "x = {x}: {sum}");
            let p: f64 = l.iter().zip(&xs).map(|(li, &xi)| li * poly(xi)).sum();
            assert!(
                (p - poly(x)).abs() < 1e-12 * (1.0 + poly(x).abs()),
                "x = {x}"
            );
            // at most (2/π) ln n + 1 (3.12 for 28 points; 3.08 at the ends)
            let lebesgue: f64 = l.iter().map(|v| v.abs()).sum();
            let bound = 2.0 / PI * (NODES as f64).ln() + 1.0;
            assert!(lebesgue < bound, "x = {x}: {lebesgue}");
        }
        for (i, &x) in xs.iter().enumerate() {
            let l = lagrange(x);
            assert!(l
                .iter()
                .enumerate()
                .all(|(j, &v)| v == if i == j { 1.0 } else { 0.0 }));
        }
    }
}
