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
        }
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
