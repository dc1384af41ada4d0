//! The sphere (axisymmetric contact), THEORY.md: outside the contact
//!
//! $$ S\Big(u' + \frac{u}{X}\Big) = \int_0^\infty u(T)\Big[\frac{E(m)}{X-T} - \frac{K(m)}{X+T}\Big]dT,
//!    \qquad m = \frac{4XT}{(X+T)^2}, \quad 1 - m = \Big(\frac{X-T}{X+T}\Big)^2. $$
//!
//! The kernel is split as `k = k_cyl + k_r`: the cylinder kernel `1/(X−T) − 1/(X+T)` (handled
//! exactly as for the cylinder, integrated by parts into a log kernel on the density) and a
//! remainder that is only logarithmically singular,
//! `k_r = a(X,T) ln|X − T| + b(X,T)` with `a`, `b` smooth, from the split of
//! [`crate::elliptic`]:
//!
//! $$ a = -2\Big(\frac{b_E}{X-T} - \frac{b_K}{X+T}\Big), \quad
//!    b = \frac{b_E L + a_E}{X-T} - \frac{b_K L + a_K - 1}{X+T}, \quad L = \ln 16 + 2\ln(X+T). $$
//!
//! The remainder acts on the slope `u` itself (not on its derivative), so the sphere uses the
//! slope weights of [`Geometry::kernel_weights`]; its log singularity is integrated with the same
//! sinc product rule.
//!
//! The contact region's stress `Σ_c(1 + ξ)` and moment `M(ξ)` at the nodes are closed-form
//! cylinder parts plus remainder integrals over the contact that depend on `ξ` alone; a solve
//! reads the remainders from a committed Chebyshev table in `ln ξ`
//! ([`remainder_table_panels`]), within 1.1e-15 of `max(1, |cylinder part|)` of the direct
//! tanh–sinh rule ([`contact_moment`] and [`Geometry::contact_stress`] keep the direct rule for
//! points off the grid).

use crate::elliptic::{log_split, LogSplit};
use crate::kernel::{
    log_gap_weight, log_gap_weight_with, sum_and_difference, Abscissa, SincTables,
};
use crate::mesh::Grid;
use crate::numerics::avx2_dispatch;
use crate::problem::{Geometry, LoadFunctional, SurfaceDisplacement};
use crate::special::fast_ln;
use std::f64::consts::PI;

/// The sphere (axisymmetric), with the linearised Laplace pressure `γ∇²h`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Sphere;

/// `(a, b)` of the remainder kernel `k_r(X,T) = a ln|X − T| + b`, from `X`, `T`, `d = X − T`
/// and `s = X + T` (the last two formed without cancellation by the caller).
pub fn remainder_parts(x: f64, t: f64, d: f64, s: f64) -> (f64, f64) {
    remainder_parts_with_log(x, t, d, s, s.ln())
}

/// [`remainder_parts`] with `ln s` given (the kernel weights need it for the image term too).
fn remainder_parts_with_log(x: f64, t: f64, d: f64, s: f64, ln_s: f64) -> (f64, f64) {
    // m = 0: k(0,T) = E(0)/(−T) − K(0)/T = −π/T, so k_r(0,T) = (2 − π)/T; k_r(X,0) = 0
    if x == 0.0 {
        return (0.0, (2.0 - PI) / t);
    }
    if t == 0.0 {
        return (0.0, 0.0);
    }
    remainder_from_split(&remainder_split(x, t, d, s), d, s, ln_s)
}

/// The elliptic split of the remainder kernel at `(X, T)` (`X, T > 0`). It is symmetric: the
/// same numbers at `(T, X)` with `−d` and the same `s` (`4XT` is formed exactly alike, the
/// factor 4 being exact).
fn remainder_split(x: f64, t: f64, d: f64, s: f64) -> LogSplit {
    let m1 = (d / s).powi(2);
    let m = 4.0 * x * t / (s * s);
    log_split(m, m1)
}

/// `(a, b)` of [`remainder_parts`] from the split, `d = X − T`, `s = X + T` and `ln s`.
fn remainder_from_split(split: &LogSplit, d: f64, s: f64, ln_s: f64) -> (f64, f64) {
    let l = 16f64.ln() + 2.0 * ln_s;
    let ds2 = d / (s * s);
    let a = -2.0 * (split.be_over_m1 * ds2 - split.bk / s);
    let b = (split.be_over_m1 * l + split.ae_over_m1) * ds2 - (split.bk * l + split.ak - 1.0) / s;
    (a, b)
}

/// The cylinder part of the moment, `∫_0^1 X k_cyl dX = T ln(1 − 1/T²)` at `T = 1 + ξ`.
fn cylinder_moment(gap: f64) -> f64 {
    let t = 1.0 + gap;
    if gap < 1.0 {
        t * (gap.ln() + (2.0 + gap).ln() - 2.0 * gap.ln_1p())
    } else {
        t * (-1.0 / (t * t)).ln_1p()
    }
}

/// The remainder parts of `Σ_c(1 + ξ)` and of the moment `M(ξ)`: `∫_0^1 y k_r(1 + ξ, y) dy`
/// and `∫_0^1 x k_r(x, 1 + ξ) dx`, their logarithmic singularity at `ξ → 0` subtracted and
/// integrated in closed form, the rest by the tanh–sinh rule (`ξ > 0`; no rule node at 0).
fn contact_remainders(gap: f64) -> (f64, f64) {
    let rule = contact_rule();
    let x = 1.0 + gap;
    // the pair (X, 1): remainder_parts(X, 1, ξ, 2 + ξ) and remainder_parts(1, X, −ξ, 2 + ξ)
    let s1 = 2.0 + gap;
    let ln_s1 = s1.ln();
    let split1 = remainder_split(x, 1.0, gap, s1);
    let (a1, _) = remainder_from_split(&split1, gap, s1, ln_s1);
    let (a1m, _) = remainder_from_split(&split1, -gap, s1, ln_s1);
    let c = a1 * 1.0;
    let (mut sum, mut moment) = (0.0, 0.0);
    for &(y, omy, w) in rule {
        let d = gap + omy; // X − y (stress) and −(y − X) (moment)
        let s = x + y;
        let ln_s = s.ln();
        let ln_d = d.ln();
        let split = remainder_split(x, y, d, s);
        let (a, b) = remainder_from_split(&split, d, s, ln_s);
        sum += w * ((y * a - c) * ln_d + y * b);
        let (am, bm) = remainder_from_split(&split, -d, s, ln_s);
        moment += w * ((y * am - a1m) * ln_d + y * bm);
    }
    let log = log_integral_outside(gap);
    (sum + c * log, moment + a1m * log)
}

/// The range of `τ = ln ξ` on which [`remainder_table_panels`] tabulates the contact
/// remainders. Below it `ξ ≲ 1e-19` is lost against 1 in `X = 1 + ξ` and the remainders are
/// their values at the lower end to `O(ξ ln ξ)`, below 1e-17; above it they fall like `ξ⁻²`
/// (stress) and `ξ⁻¹` (moment) and are continued by these laws from the upper end (relative
/// error `O(1/ξ)`, below 3e-9 of remainders that are below 2e-9 of the moment, 3e-18 of the
/// stress).
pub const REMAINDER_TABLE_RANGE: (f64, f64) = (-44.0, 20.0);

/// Width in `τ` of a panel of the remainder table.
pub const REMAINDER_PANEL: f64 = 1.0;

/// Chebyshev points (first kind) per panel of the remainder table.
pub const REMAINDER_NODES: usize = 16;

#[rustfmt::skip]
#[path = "sphere_remainder_data.rs"]
mod remainder_data;

/// The Chebyshev coefficients of the contact remainders (`contact_remainders`: the stress
/// then the moment) in `τ = ln ξ` on the panels of width [`REMAINDER_PANEL`] over
/// [`REMAINDER_TABLE_RANGE`], from the direct rule at [`REMAINDER_NODES`] Chebyshev points each.
/// The same function at every node of every grid (it depends on `ξ` alone), which a solve
/// evaluated by the tanh–sinh rule at each node (~90 elliptic splits and 180 logarithms a node:
/// a quarter of a sphere solve); committed in `sphere_remainder_data.rs` and regenerated by
/// `cargo run --release -p elastocap --example sphere_remainder_table`. The module tests check
/// that the committed table is what this function generates, and that it is within 2e-15 of
/// `max(1, |cylinder part|)` of the direct rule at 4000 random points (the direct values' own
/// rounding is of that size), so that the solution's round-off floor covers it.
pub fn remainder_table_panels() -> Vec<[[f64; REMAINDER_NODES]; 2]> {
    let (lo, hi) = REMAINDER_TABLE_RANGE;
    let count = ((hi - lo) / REMAINDER_PANEL).round() as usize;
    let n = REMAINDER_NODES;
    (0..count)
        .map(|k| {
            let a = lo + REMAINDER_PANEL * k as f64;
            let b = a + REMAINDER_PANEL;
            let values: Vec<(f64, f64)> = (0..n)
                .map(|i| {
                    let x = (PI * (i as f64 + 0.5) / n as f64).cos();
                    contact_remainders((0.5 * (a + b) + 0.5 * (b - a) * x).exp())
                })
                .collect();
            let mut c = [[0.0; REMAINDER_NODES]; 2];
            for (f, cf) in c.iter_mut().enumerate() {
                let v: Vec<f64> = values
                    .iter()
                    .map(|p| if f == 0 { p.0 } else { p.1 })
                    .collect();
                cf.copy_from_slice(&crate::numerics::roots::chebyshev_coefficients(&v));
            }
            c
        })
        .collect()
}

/// The source of `sphere_remainder_data.rs`: the remainder table `panels`
/// ([`remainder_table_panels`]) and `(Σ_c, E)` at the nodes of the default tanh–sinh rule
/// (`rule`, [`crate::problem::contact_rule_stresses_of`] of the sphere).
pub fn render_tables(panels: &[[[f64; REMAINDER_NODES]; 2]], rule: &[(f64, f64)]) -> String {
    let mut out = String::from(
        "//! Generated by `cargo run --release -p elastocap --example sphere_remainder_table`: do \
         not edit.\n//! The contact remainders of the sphere in ln(X - 1) (see \
         `crate::model::sphere::remainder_table_panels`) and the contact's stresses at the nodes \
         of the default tanh-sinh rule.\n\n// the values are what they are: some lie near pi\n\
         #![allow(clippy::approx_constant)]\n\n",
    );
    out.push_str(&format!(
        "pub(super) static RULE_STRESSES: [(f64, f64); {}] = [\n",
        rule.len()
    ));
    for (a, b) in rule {
        out.push_str(&format!("    ({a:?}, {b:?}),\n"));
    }
    out.push_str("];\n\n");
    out.push_str(&format!(
        "pub(super) static PANELS: [[[f64; {REMAINDER_NODES}]; 2]; {}] = [\n",
        panels.len()
    ));
    for p in panels {
        out.push_str("    [\n");
        for series in p {
            let items: Vec<String> = series.iter().map(|c| format!("{c:?}")).collect();
            out.push_str(&format!("        [{}],\n", items.join(", ")));
        }
        out.push_str("    ],\n");
    }
    out.push_str("];\n");
    out
}

/// The contact remainders at `τ = ln ξ` from the committed table (Clenshaw), continued beyond its range as [`REMAINDER_TABLE_RANGE`] says.
fn tabulated_remainders(tau: f64) -> (f64, f64) {
    let panels = &remainder_data::PANELS;
    let (lo, hi) = REMAINDER_TABLE_RANGE;
    let (k, x) = if tau < lo {
        (0, -1.0)
    } else if tau >= hi {
        (panels.len() - 1, 1.0)
    } else {
        let k = (((tau - lo) / REMAINDER_PANEL) as usize).min(panels.len() - 1);
        let a = lo + REMAINDER_PANEL * k as f64;
        (k, (2.0 * (tau - a) - REMAINDER_PANEL) / REMAINDER_PANEL)
    };
    let [cs, cm] = &panels[k];
    let clenshaw = crate::numerics::roots::clenshaw;
    let (stress, moment) = (clenshaw(cs, x), clenshaw(cm, x));
    if tau >= hi {
        let decay = (hi - tau).exp();
        (stress * decay * decay, moment * decay)
    } else {
        (stress, moment)
    }
}

/// `Σ_c(X)` at a node `X = 1 + ξ` (as [`Geometry::contact_stress`]) and the moment
/// [`contact_moment`]`(ξ)`: the closed-form cylinder parts plus the remainders of the committed
/// table ([`remainder_table_panels`]; the remainders of the two share the pairs `(1 + ξ, y_i)` of
/// the contact rule, [`contact_remainders`]).
fn node_contact_stress_and_moment(at: &Abscissa) -> (f64, f64) {
    let Abscissa::Outside { gap, tau, .. } = *at else {
        unreachable!("a node lies outside the contact")
    };
    let (stress, moment) = tabulated_remainders(tau);
    (cylinder_contact(at) + stress, cylinder_moment(gap) + moment)
}

/// `k_r(X,T)`, away from `T = X`.
#[cfg(test)]
fn remainder(x: f64, t: f64, d: f64, s: f64) -> f64 {
    let (a, b) = remainder_parts(x, t, d, s);
    a * d.abs().ln() + b
}

/// A fine tanh–sinh rule on `(0, 1)` for the contact integrals: `(y, 1 − y, w)`.
fn contact_rule() -> &'static [(f64, f64, f64)] {
    use std::sync::OnceLock;
    static RULE: OnceLock<Vec<(f64, f64, f64)>> = OnceLock::new();
    RULE.get_or_init(|| crate::kernel::TanhSinh::new(1.0 / 12.0, 3.6).nodes)
}

/// `∫_0^1 f(T) k_r(X,T) dT` for an abscissa `X`, with `f` smooth on `[0,1]`: the logarithmic
/// singularity (at `T = X` inside, near `T = 1` just outside) is subtracted and integrated in
/// closed form, the rest by tanh–sinh rules (split at `T = X` inside).
pub fn contact_remainder(at: &Abscissa, f: &dyn Fn(f64) -> f64) -> f64 {
    let rule = contact_rule();
    match *at {
        Abscissa::Outside { gap, .. } => {
            let x = 1.0 + gap;
            // subtract a(X,1) f(1) ln(X − T)
            let (a1, _) = remainder_parts(x, 1.0, gap, 2.0 + gap);
            let c = a1 * f(1.0);
            let mut sum = 0.0;
            for &(t, omt, w) in rule {
                let d = gap + omt;
                let (a, b) = remainder_parts(x, t, d, x + t);
                sum += w * ((f(t) * a - c) * d.ln() + f(t) * b);
            }
            sum + c * log_integral_outside(gap)
        }
        Abscissa::Inside { x, depth } => {
            if x == 0.0 {
                // k_r(0,T) = (2 − π)/T: ∫ f k_r = (2 − π) ∫ f(T)/T dT, finite only if f(0) = 0
                let mut sum = 0.0;
                for &(t, _, w) in rule {
                    sum += w * f(t) / t;
                }
                return (2.0 - PI) * sum;
            }
            let (ax, _) = remainder_parts(x, x, 0.0, 2.0 * x);
            let c = ax * f(x);
            let mut sum = 0.0;
            // (0, X): T = X y, X − T = X (1 − y)
            for &(y, omy, w) in rule {
                let t = x * y;
                let d = x * omy;
                let (a, b) = remainder_parts(x, t, d, x + t);
                sum += x * w * ((f(t) * a - c) * d.ln() + f(t) * b);
            }
            // (X, 1): T = X + (1 − X) y, T − X = (1 − X) y, 1 − T = (1 − X)(1 − y)
            for &(y, _, w) in rule {
                let d = depth * y;
                let t = x + d;
                let (a, b) = remainder_parts(x, t, -d, x + t);
                sum += depth * w * ((f(t) * a - c) * d.ln() + f(t) * b);
            }
            let log_integral = x * x.ln() + depth * depth.ln() - 1.0;
            sum + c * log_integral
        }
    }
}

/// `∫_0^1 ln(1 + ξ − y) dy = (1+ξ) ln(1+ξ) − ξ ln ξ − 1`, without cancellation for large ξ.
fn log_integral_outside(gap: f64) -> f64 {
    if gap < 1.0 {
        (1.0 + gap) * gap.ln_1p() - gap * gap.ln() - 1.0
    } else {
        gap.ln() + (1.0 + gap) * (1.0 / gap).ln_1p() - 1.0
    }
}

/// The cylinder part of the contact stress, `−2 − X ln|(X−1)/(X+1)|`.
fn cylinder_contact(at: &Abscissa) -> f64 {
    crate::problem::Cylinder.contact_stress(at)
}

/// `M(T) = ∫_0^1 X k(X,T) dX` for `T = 1 + ξ > 1`: the stress inside the contact, weighted by X,
/// produced by a unit slope at T; `∫_0^1 Σ X dX = −2/3 + ∫_1^∞ u M dT`.
pub fn contact_moment(gap: f64) -> f64 {
    let t = 1.0 + gap;
    let cyl = cylinder_moment(gap);
    // remainder: ∫_0^1 X k_r(X,T) dX, log singular at X → 1 as T → 1
    let (a1, _) = remainder_parts(1.0, t, -gap, 2.0 + gap);
    let mut sum = 0.0;
    for &(x, omx, w) in contact_rule() {
        let d = -(gap + omx);
        let (a, b) = remainder_parts(x, t, d, x + t);
        sum += w * ((x * a - a1) * (-d).ln() + x * b);
    }
    cyl + sum + a1 * log_integral_outside(gap)
}

impl Geometry for Sphere {
    fn name(&self) -> &'static str {
        "sphere"
    }

    fn equation(&self) -> &'static str {
        "axisymmetric local contact equation (THEORY.md)"
    }

    fn load_unit(&self) -> &'static str {
        "3 f_3D R/(16 mu l^3)"
    }

    /// 0.2: at 0.3 the sphere is accurate to ~3e-9 at S = 1e-6, but the coarse grid of the
    /// error estimate (0.4) is not, and the estimate would show only 5e-7.
    fn default_step(&self) -> f64 {
        0.2
    }

    /// `κ = 1/X`: the curvature operator `S(u' + u/X)` of the linearised Laplace pressure.
    fn curvature_weight(&self, x: f64) -> f64 {
        1.0 / x
    }

    /// `Σ_c(X) = ∫_0^1 T k(X,T) dT`: the cylinder's closed form plus the remainder.
    fn contact_stress(&self, at: &Abscissa) -> f64 {
        cylinder_contact(at) + contact_remainder(at, &|t| t)
    }

    /// `ln|X² − 1|`, from integrating the cylinder part of the kernel by parts.
    fn edge_stress(&self, at: &Abscissa) -> f64 {
        crate::problem::Cylinder.edge_stress(at)
    }

    /// `W_k` as for the cylinder; `V_k = X'(t_k) [a ω_k + h b]` with `ω_k` the log weight of
    /// [`log_gap_weight`] (outside) or the trapezoidal weight of the smooth `k_r` (inside).
    fn kernel_weights(
        &self,
        grid: &Grid,
        tables: &SincTables,
        at: &Abscissa,
        k: usize,
    ) -> (f64, f64) {
        // the same numbers as `log_kernel_weight` and `remainder_parts`, with the logarithms
        // they share (ln(T_k + X), the log weight, ln|T_k − X|) formed once; outside, the two
        // of every pair by `fast_ln`, as the node weights form them in vectorised passes
        let h = grid.step;
        let (s, d) = sum_and_difference(grid, at, k); // T_k + X, T_k − X
        let outside = matches!(at, Abscissa::Outside { .. });
        let ln_s = if outside { fast_ln(s) } else { s.ln() };
        let x = at.x();
        let t = 1.0 + grid.gap[k];
        let (a, b) = remainder_parts_with_log(x, t, -d, s, ln_s);
        let (w, v) = match at {
            Abscissa::Outside { .. } => {
                let g = log_gap_weight_with(grid, tables, at, k, fast_ln);
                (g + h * ln_s, a * g + h * b)
            }
            Abscissa::Inside { .. } => {
                // log_gap_weight inside is h ln(T_k − X), T_k − X = d > 0
                let ln_d = d.abs().ln();
                (h * ln_d + h * ln_s, h * (a * ln_d + b))
            }
        };
        (w, v * grid.jacobian(k))
    }

    /// Committed ([`render_tables`], checked bit for bit against
    /// [`crate::problem::contact_rule_stresses_of`] by the module tests): `Σ_c` of the sphere
    /// costs two tanh–sinh sums of elliptic integrals per node, about 2 ms for the rule's 71
    /// nodes, which a process's first solve paid.
    fn contact_rule_stresses(&self) -> std::borrow::Cow<'static, [(f64, f64)]> {
        std::borrow::Cow::Borrowed(&remainder_data::RULE_STRESSES)
    }

    /// The node-to-node weights, one elliptic split, `ln(T + X)` and log weight per pair
    /// `{j, k}` (see `remainder_split`); the numbers are those of [`Self::kernel_weights`]
    /// (for `k < j` with `s` formed as for `(k, j)`).
    fn node_kernel_weights(&self, grid: &Grid, tables: &SincTables, w: &mut [f64], v: &mut [f64]) {
        node_kernel_weights(grid, tables, w, v);
    }

    /// `Σ_c` and the moment at the nodes from the table of their remainders (see
    /// `node_contact_stress_and_moment`).
    fn node_contact_terms(&self, tension: f64, grid: &Grid) -> (Vec<f64>, LoadFunctional) {
        let (contact, moments): (Vec<f64>, Vec<f64>) = (0..grid.len())
            .map(|j| node_contact_stress_and_moment(&Abscissa::node(grid, j)))
            .unzip();
        (contact, self.load_functional_from(tension, grid, &moments))
    }

    /// `F = (3/4) S u(1⁺) − (3/4)∫_0^1 Σ X dX = (3/4) S u(1⁺) + 1/2 − (3/4)∫_1^∞ u M dT`
    /// (THEORY.md, with `∫∫ X T k = −2/3` for the contact), `M` from [`contact_moment`].
    fn load_functional(&self, tension: f64, grid: &Grid) -> LoadFunctional {
        let moments: Vec<f64> = grid.gap.iter().map(|&g| contact_moment(g)).collect();
        self.load_functional_from(tension, grid, &moments)
    }

    fn surface(&self) -> Option<&dyn SurfaceDisplacement> {
        Some(self)
    }

    /// `F = (3π/4) lim X² u(X)`.
    fn load_from_far_field(&self, x: f64, slope: f64) -> f64 {
        0.75 * PI * x * x * slope
    }
}

avx2_dispatch! {
    /// The node-to-node weights of [`Sphere`]'s `node_kernel_weights` (AVX2 where the CPU has
    /// it: its elliptic splits run four-wide, bit for bit the baseline build's).
    fn node_kernel_weights(grid: &Grid, tables: &SincTables, w: &mut [f64], v: &mut [f64]) {
        let n = grid.len();
        let h = grid.step;
        // a row's two logarithms per pair, ln(T_k + X_j) and ln|ξ_k − ξ_j|, in a loop of
        // `fast_ln` that vectorises (the numbers of `kernel_weights`, which takes the same)
        let (mut ln_sum, mut ln_gap) = (vec![0.0; n], vec![0.0; n]);
        for j in 0..n {
            let at = Abscissa::node(grid, j);
            let x = 1.0 + grid.gap[j];
            for k in j..n {
                // ξ_k − ξ_j is log_gap_weight's difference; ln_gap[j] (zero's) is not used: the
                // node's own weight has no such logarithm
                let (s, d) = sum_and_difference(grid, &at, k);
                ln_sum[k] = fast_ln(s);
                ln_gap[k] = fast_ln(d.abs());
            }
            for k in j..n {
                let (s, d) = sum_and_difference(grid, &at, k); // T_k + X_j, T_k − X_j
                let ln_s = ln_sum[k];
                let t = 1.0 + grid.gap[k];
                let split = remainder_split(x, t, -d, s);
                let g = log_gap_weight_with(grid, tables, &at, k, |_| ln_gap[k]);
                let wk = g + h * ln_s;
                let (a, b) = remainder_from_split(&split, -d, s, ln_s);
                w[j * n + k] = wk;
                v[j * n + k] = (a * g + h * b) * grid.jacobian(k);
                if k != j {
                    let (a, b) = remainder_from_split(&split, d, s, ln_s);
                    w[k * n + j] = wk;
                    v[k * n + j] = (a * g + h * b) * grid.jacobian(j);
                }
            }
        }
    }
}

impl Sphere {
    /// The load functional from the moments `M(T_k)` at the nodes.
    fn load_functional_from(&self, tension: f64, grid: &Grid, moments: &[f64]) -> LoadFunctional {
        let slope_weights = (0..grid.len())
            .map(|k| -0.75 * grid.step * grid.jacobian(k) * moments[k])
            .collect();
        LoadFunctional {
            contact: 0.5,
            edge: 0.75 * tension,
            weights: vec![0.0; grid.len()],
            slope_weights,
        }
    }
}

impl SurfaceDisplacement for Sphere {
    /// Boussinesq: `h = (1/(4πμ)) ∫∫ σ/|x − y| dA`, i.e. `H(X) = (2/π²) ∫_0^∞ Σ(T) T K(m)/(X+T) dT`;
    /// gauge `H → 0` far away.
    fn prefactor(&self) -> f64 {
        2.0 / (PI * PI)
    }

    /// `G(X,T) = T K(m)/(X + T)`.
    fn kernel_contact(&self, at: &Abscissa, t: f64, one_minus_t: f64) -> f64 {
        let (x, d) = match *at {
            Abscissa::Inside { x, depth } => (x, one_minus_t - depth),
            Abscissa::Outside { gap, .. } => (1.0 + gap, gap + one_minus_t),
        };
        let s = x + t;
        let m1 = (d / s).powi(2);
        let split = log_split(4.0 * x * t / (s * s), m1);
        t / s * (split.bk * (16.0 / m1).ln() + split.ak)
    }

    /// `T_k K(m)/(X+T_k)` split as `−(2 T_k b_K/(X+T_k)) ln|T_k − X| + smooth`.
    fn weight(&self, grid: &Grid, tables: &SincTables, at: &Abscissa, k: usize) -> f64 {
        let (s, d) = sum_and_difference(grid, at, k);
        let x = at.x();
        let t = 1.0 + grid.gap[k];
        let split = log_split(4.0 * x * t / (s * s), (d / s).powi(2));
        let smooth = t / s * (split.bk * (16f64.ln() + 2.0 * s.ln()) + split.ak);
        let log_coefficient = -2.0 * t * split.bk / s;
        match at {
            Abscissa::Outside { .. } => {
                log_coefficient * log_gap_weight(grid, tables, at, k) + grid.step * smooth
            }
            Abscissa::Inside { .. } => grid.step * (log_coefficient * d.abs().ln() + smooth),
        }
    }

    fn gauge(&self) -> &'static str {
        crate::model::Indenter::Sphere.height_gauge()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The node-to-node weights (AVX2 where the CPU has it, their pairs' work shared) are
    /// [`Geometry::kernel_weights`] (the baseline build, one pair at a time): bit for bit on
    /// and above the diagonal, and below it within the rounding of `T_k + X_j` formed as
    /// `T_j + X_k` (1e-14 of the column's largest weight), on the grids of five S.
    #[test]
    fn node_weights_are_the_pairwise_weights() {
        for s in [1e-6, 1e-3, 1.0, 1e3, 1e6] {
            let grid = Sphere.grid(s, &crate::mesh::GridOptions::default());
            let n = grid.len();
            let tables = SincTables::new(n);
            let (mut w, mut v) = (vec![0.0; n * n], vec![0.0; n * n]);
            Sphere.node_kernel_weights(&grid, &tables, &mut w, &mut v);
            // below the diagonal: the rounding of `s`, amplified where `a g + h b` cancels,
            // so relative to the largest weight of the column
            let column =
                |k: usize, m: &[f64]| (0..n).fold(0.0f64, |c, j| c.max(m[j * n + k].abs()));
            for j in 0..n {
                let at = Abscissa::node(&grid, j);
                for k in 0..n {
                    let (wk, vk) = Sphere.kernel_weights(&grid, &tables, &at, k);
                    let (a, b) = (w[j * n + k], v[j * n + k]);
                    if k >= j {
                        assert_eq!(
                            (a.to_bits(), b.to_bits()),
                            (wk.to_bits(), vk.to_bits()),
                            "S {s}: ({j}, {k})"
                        );
                    } else {
                        let (cw, cv) = (column(k, &w), column(k, &v));
                        assert!(
                            (a - wk).abs() <= 1e-14 * cw && (b - vk).abs() <= 1e-14 * cv,
                            "S {s}: ({j}, {k}) {a:e} {wk:e} {b:e} {vk:e}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn remainder_table_is_generated_and_matches_the_direct_rule() {
        // the committed rule stresses and table are what the generator writes today
        let rule = crate::problem::contact_rule_stresses_of(&Sphere);
        assert_eq!(rule.len(), remainder_data::RULE_STRESSES.len());
        for (i, (p, q)) in rule
            .iter()
            .zip(remainder_data::RULE_STRESSES.iter())
            .enumerate()
        {
            assert_eq!(
                (p.0.to_bits(), p.1.to_bits()),
                (q.0.to_bits(), q.1.to_bits()),
                "rule node {i}"
            );
        }
        let panels = remainder_table_panels();
        assert_eq!(panels.len(), remainder_data::PANELS.len());
        for (k, (p, q)) in panels.iter().zip(remainder_data::PANELS.iter()).enumerate() {
            for f in 0..2 {
                for j in 0..REMAINDER_NODES {
                    assert_eq!(p[f][j].to_bits(), q[f][j].to_bits(), "panel {k}, series {f}, {j}: regenerate with `cargo run --release -p elastocap --example sphere_remainder_table`");
                }
            }
        }
        // 4000 random τ over the range, its panel ends and both continuations: within 2e-15 of
        // max(1, |cylinder part|), the size of the direct values' own rounding
        let (lo, hi) = REMAINDER_TABLE_RANGE;
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let ends = (0..=64).map(|k| (lo + k as f64).min(hi - 1e-12));
        let outside = (0..200).map(|k| {
            if k < 100 {
                -80.0 + 0.36 * k as f64
            } else {
                20.0 + 0.5 * (k - 100) as f64
            }
        });
        let taus: Vec<f64> = (0..4000)
            .map(|_| lo + (hi - lo) * next())
            .chain(ends)
            .chain(outside)
            .collect();
        let (mut worst_s, mut worst_m) = (0.0f64, 0.0f64);
        for tau in taus {
            let gap = tau.exp();
            let at = Abscissa::Outside {
                gap,
                tau,
                t: 0.0,
                node: None,
            };
            let (ts, tm) = tabulated_remainders(tau);
            let (ds, dm) = contact_remainders(gap);
            worst_s = worst_s.max((ts - ds).abs() / cylinder_contact(&at).abs().max(1.0));
            worst_m = worst_m.max((tm - dm).abs() / cylinder_moment(gap).abs().max(1.0));
        }
        println!("remainder table: stress {worst_s:.2e}, moment {worst_m:.2e}");
        assert!(
            worst_s < 2e-15 && worst_m < 2e-15,
            "{worst_s:e} {worst_m:e}"
        );
    }

    #[test]
    fn kernel_reproduces_the_half_laplacian_of_a_known_function() {
        let g = Grid::new(
            1e-3,
            &crate::mesh::GridOptions {
                step: Sphere.default_step(),
                ..Default::default()
            },
        );
        let tables = SincTables::new(g.len());
        let u = |t: f64| -t * (1.0 + t * t).powf(-1.5);
        let du = |t: f64| (2.0 * t * t - 1.0) * (1.0 + t * t).powf(-2.5);
        let rule = crate::kernel::TanhSinh::new(1.0 / 64.0, 4.0);
        for gap in [1e-8f64, 1e-4, 0.01, 0.5, 1.0, 3.0, 20.0, 1e3] {
            let j = g.tau.iter().position(|&t| t > gap.ln()).unwrap();
            for (at, tol) in [
                (Abscissa::outside(&g, gap), 1e-11),
                (Abscissa::node(&g, j), 1e-12),
            ] {
                let x = at.x();
                let Abscissa::Outside { gap: xi, .. } = at else {
                    unreachable!()
                };
                // ∫_0^1 u k_cyl dT, with u(1) ∫_0^1 k_cyl = u(1) [ln(X/ξ) − ln((X+1)/X)] subtracted
                let mut contact: f64 = rule
                    .nodes
                    .iter()
                    .map(|&(t, omt, w)| w * (u(t) - u(1.0)) * (1.0 / (xi + omt) - 1.0 / (x + t)))
                    .sum();
                contact += u(1.0) * ((x / xi).ln() - ((x + 1.0) / x).ln());
                contact += contact_remainder(&at, &u);
                let mut sum = contact + u(1.0) * Sphere.edge_stress(&at);
                for k in 0..g.len() {
                    let t = 1.0 + g.gap[k];
                    let (w, v) = Sphere.kernel_weights(&g, &tables, &at, k);
                    sum += w * du(t) * g.jacobian(k) + v * u(t);
                }
                let exact = PI * (1.0 + x * x).powf(-1.5);
                assert!((sum - exact).abs() < tol, "X − 1 = {xi}: {sum} vs {exact}");
            }
        }
    }

    /// The remainder split reproduces the full kernel away from the diagonal.
    #[test]
    fn remainder_matches_the_full_kernel() {
        for (x, t) in [
            (1.3, 0.2),
            (0.4, 2.5),
            (1.01, 1.0),
            (5.0, 4.9),
            (0.7, 0.69),
            (1e-9, 0.5),
        ] {
            let (d, s) = (x - t, x + t);
            let m = 4.0 * x * t / (s * s);
            let (k, e) = ellip::ellipke(m).unwrap();
            let full = e / d - k / s;
            let cyl = 1.0 / d - 1.0 / s;
            let r = remainder(x, t, d, s);
            assert!(
                (cyl + r - full).abs() < 1e-12 * full.abs().max(1.0),
                "({x},{t}): {} vs {full}",
                cyl + r
            );
        }
    }

    /// ∫_0^1 ∫_0^1 X T k dT dX = −2/3 (THEORY.md): the contact stress and its moment agree.
    #[test]
    fn contact_stress_moment_is_minus_two_thirds() {
        let rule = crate::kernel::TanhSinh::new(1.0 / 16.0, 3.6);
        let mut sum = 0.0;
        for &(x, omx, w) in &rule.nodes {
            sum += w * x * Sphere.contact_stress(&Abscissa::Inside { x, depth: omx });
        }
        assert!((sum + 2.0 / 3.0).abs() < 1e-10, "{sum}");
    }
}
