//! Product integration of the singular kernels in the sinc basis.
//!
//! The unknown of the solver is the density `ρ(t) = u'(X) dX/dt` (the surface slope's
//! derivative, i.e. the stress `S u'` outside the contact, times the Jacobian), expanded in sinc
//! functions `S_k(t) = sinc((t − t_k)/h)` on the grid of [`crate::mesh`]. Three exact integrals of
//! the sinc function make the quadrature spectrally accurate despite the singular kernels:
//!
//! * logarithmic kernel: $\int S_k(t')\ln|t - t'|\,dt' = h\,[\ln|t - t_k| - \operatorname{Ci}(\pi|t - t_k|/h)]$,
//!   which with the smooth factor $\ln|(e^{\varphi(t')} - e^{\varphi(t)})/(t' - t)|$ gives the weight
//!   $h\,[\ln|T_k - X| - \operatorname{Ci}(\pi|t - t_k|/h)]$ for $\int \rho \ln|T - X|\,dt'$;
//!   at `t = t_k` its limit is $h\,[\tau_k + \ln\varphi'_k - \gamma - \ln(\pi/h)]$.
//! * indefinite integral: $\int_{-\infty}^{t} S_k = h\,[\tfrac12 + \operatorname{Si}(\pi(t - t_k)/h)/\pi]$.
//! * smooth kernels: the trapezoidal rule $h\sum_k$, exponentially accurate for integrands analytic in a strip.

use crate::mesh::Grid;
use crate::special::{sici, EULER_GAMMA};
use std::f64::consts::PI;

/// Where a quantity is evaluated: inside the contact (`0 ≤ X < 1`) or outside, by its gap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Abscissa {
    /// `0 ≤ X ≤ 1`, inside the contact (the edge `X = 1` itself only where the quantity is
    /// finite there, e.g. the kernel and the displacement).
    Inside {
        /// The position X.
        x: f64,
        /// `1 − X`, kept exactly (the stress is log-singular in it).
        depth: f64,
    },
    /// `X > 1`, given by the gap `ξ = X − 1 > 0` (kept separately, since `X − 1` loses digits).
    Outside {
        /// `ξ = X − 1`.
        gap: f64,
        /// `τ = ln ξ`.
        tau: f64,
        /// The computational coordinate `t = φ⁻¹(τ)`.
        t: f64,
        /// The grid node at this point, if it is one.
        node: Option<usize>,
    },
}

impl Abscissa {
    /// The abscissa at grid node `j`.
    pub fn node(grid: &Grid, j: usize) -> Abscissa {
        Abscissa::Outside {
            gap: grid.gap[j],
            tau: grid.tau[j],
            t: grid.t[j],
            node: Some(j),
        }
    }

    /// The abscissa at gap `ξ = X − 1 > 0` on `grid`.
    pub fn outside(grid: &Grid, gap: f64) -> Abscissa {
        let tau = gap.ln();
        let t = grid.map.t_of_tau(tau);
        let k = (t / grid.step).round() as i64 - grid.first;
        let node = usize::try_from(k)
            .ok()
            .filter(|&k| k < grid.len() && (grid.t[k] - t).abs() <= 1e-12 * grid.step);
        match node {
            Some(j) => Abscissa::node(grid, j),
            None => Abscissa::Outside {
                gap,
                tau,
                t,
                node: None,
            },
        }
    }

    /// The abscissa `0 ≤ X ≤ 1` inside the contact.
    pub fn inside(x: f64) -> Abscissa {
        Abscissa::Inside { x, depth: 1.0 - x }
    }

    /// The position X.
    pub fn x(&self) -> f64 {
        match *self {
            Abscissa::Inside { x, .. } => x,
            Abscissa::Outside { gap, .. } => 1.0 + gap,
        }
    }
}

/// The Toeplitz tables `Ci(πn)` and `Si(πn)` for `n = 0 … N`, shared by all rows.
#[derive(Clone, Debug)]
pub struct SincTables {
    ci: Vec<f64>,
    si: Vec<f64>,
}

impl SincTables {
    /// Tables for a grid of `n` nodes.
    pub fn new(n: usize) -> SincTables {
        let mut ci = vec![f64::NEG_INFINITY; n + 1];
        let mut si = vec![0.0; n + 1];
        for m in 1..=n {
            let (s, c) = sici(PI * m as f64);
            si[m] = s;
            ci[m] = c;
        }
        SincTables { ci, si }
    }

    /// `Ci(π|t − t_k|/h)` for the target `t` (at node `j` if given) and node `k`.
    fn ci(&self, grid: &Grid, t: f64, node: Option<usize>, k: usize) -> f64 {
        match node {
            Some(j) => self.ci[j.abs_diff(k)],
            None => sici(PI * (t - grid.t[k]).abs() / grid.step).1,
        }
    }

    /// `Ci(πm)` (`m ≤ N`; `−∞` at `m = 0`).
    pub fn cosine_integral(&self, m: usize) -> f64 {
        self.ci[m]
    }

    /// Indefinite-integration weight `h [1/2 + Si(π(t − t_k)/h)/π]` of node k at `t`.
    pub fn integral_weight(&self, grid: &Grid, t: f64, node: Option<usize>, k: usize) -> f64 {
        let si = match node {
            Some(j) => {
                let s = self.si[j.abs_diff(k)];
                if j >= k {
                    s
                } else {
                    -s
                }
            }
            None => sici(PI * (t - grid.t[k]) / grid.step).0,
        };
        grid.step * (0.5 + si / PI)
    }
}

/// A tanh–sinh (double-exponential) rule on `(0, 1)`: nodes `T_i = 1/(1 + e^{−π sinh s_i})`,
/// `s_i = i δ`, with `1 − T_i` kept exactly, and weights `δ π cosh s_i T_i (1 − T_i)`. It
/// integrates functions with logarithmic endpoint singularities (the contact stress at the edge)
/// to double-exponential accuracy.
#[derive(Clone, Debug)]
pub struct TanhSinh {
    /// `(T_i, 1 − T_i, w_i)`.
    pub nodes: Vec<(f64, f64, f64)>,
}

impl TanhSinh {
    /// The rule with step `δ` on `s ∈ [−s_max, s_max]`.
    pub fn new(step: f64, s_max: f64) -> TanhSinh {
        let m = (s_max / step).ceil() as i64;
        let nodes = (-m..=m)
            .map(|i| {
                let s = i as f64 * step;
                let e = PI * s.sinh();
                let t = 1.0 / (1.0 + (-e).exp());
                let omt = 1.0 / (1.0 + e.exp());
                (t, omt, step * PI * s.cosh() * t * omt)
            })
            .collect();
        TanhSinh { nodes }
    }
}

impl TanhSinh {
    /// The [`Default`] rule, built once.
    pub fn default_rule() -> &'static TanhSinh {
        use std::sync::OnceLock;
        static RULE: OnceLock<TanhSinh> = OnceLock::new();
        RULE.get_or_init(TanhSinh::default)
    }

    /// The coarser rule of the error estimate: `δ = 2/15` (4/3 of the default), `s_max = 3.5`.
    pub fn coarse() -> TanhSinh {
        TanhSinh::new(0.4 / 3.0, 3.5)
    }
}

impl Default for TanhSinh {
    /// `δ = 1/10`, `s_max = 3.5` (71 nodes; `1 − T` down to 1e-22).
    fn default() -> Self {
        TanhSinh::new(0.1, 3.5)
    }
}

/// The product-integration weight of node `k` for `∫ w(t') ln|T(t') − X| dt'` (a density `w`
/// on the grid) at any abscissa.
///
/// Outside and off the node: `h [ln|T_k − X| − Ci(π|t − t_k|/h)]`, with
/// `ln|T_k − X| = ln|ξ_k − ξ|` (the gaps' difference is exact near the node, where it is small);
/// on the node,
/// the limit `h [τ_k + ln φ'_k − γ − ln(π/h)]`. Inside the contact the integrand is smooth and the
/// weight is the trapezoidal `h ln(T_k − X)`.
pub fn log_gap_weight(grid: &Grid, tables: &SincTables, at: &Abscissa, k: usize) -> f64 {
    log_gap_weight_with(grid, tables, at, k, f64::ln)
}

/// [`log_gap_weight`] with the logarithm `ln_gap` of `|ξ_k − ξ|` (outside, `k` apart from the
/// point): the sphere's weights take [`crate::special::fast_ln`], its node weights the values
/// of it they formed in a vectorised pass (`ln_gap` is given that `|ξ_k − ξ|`).
#[inline(always)]
pub fn log_gap_weight_with(
    grid: &Grid,
    tables: &SincTables,
    at: &Abscissa,
    k: usize,
    ln_gap: impl FnOnce(f64) -> f64,
) -> f64 {
    let h = grid.step;
    match *at {
        Abscissa::Outside {
            gap, tau, t, node, ..
        } => {
            let coincident = match node {
                Some(j) => j == k,
                None => (t - grid.t[k]).abs() <= 1e-9 * h,
            };
            if coincident {
                // limit t → t_k; evaluated with the target's own (τ, φ') for an off-grid point
                h * (tau + grid.map.dtau(t).ln() - EULER_GAMMA - (PI / h).ln())
            } else {
                // the two gaps are exact numbers: their difference is exact when they are
                // within a factor 2 (Sterbenz), and correctly rounded otherwise
                let log_gap = ln_gap((grid.gap[k] - gap).abs());
                h * (log_gap - tables.ci(grid, t, node, k))
            }
        }
        Abscissa::Inside { depth, .. } => h * (grid.gap[k] + depth).ln(),
    }
}

/// `T_k + X` and `T_k − X` for node `k` and an abscissa, without cancellation.
pub fn sum_and_difference(grid: &Grid, at: &Abscissa, k: usize) -> (f64, f64) {
    match *at {
        Abscissa::Outside { gap, .. } => (2.0 + grid.gap[k] + gap, grid.gap[k] - gap),
        Abscissa::Inside { x, depth } => (1.0 + grid.gap[k] + x, grid.gap[k] + depth),
    }
}

/// The weight of node `k` for the cylinder kernel `∫ ρ ln|T² − X²| dt`: [`log_gap_weight`] plus
/// the smooth image term `h ln(T_k + X)`.
pub fn log_kernel_weight(grid: &Grid, tables: &SincTables, at: &Abscissa, k: usize) -> f64 {
    let (sum, _) = sum_and_difference(grid, at, k);
    log_gap_weight(grid, tables, at, k) + grid.step * sum.ln()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::GridOptions;

    #[test]
    fn tanh_sinh_integrates_log_squared_singularity() {
        // ∫_0^1 ln²(1 − T) dT = 2
        let rule = TanhSinh::default();
        let sum: f64 = rule
            .nodes
            .iter()
            .map(|&(_, omt, w)| w * omt.ln().powi(2))
            .sum();
        assert!((sum - 2.0).abs() < 1e-13, "{sum}");
    }

    /// `∫_1^∞ v(T) ln|T² − X²| dT` for the Hertz slope `u = X − √(X²−1)` is known in closed
    /// form through the Hertz condition Σ(X) = 0 outside: it equals `−ln(X²−1) + 2 + X ln((X−1)/(X+1))`.
    #[test]
    fn log_kernel_integrates_hertz_exactly() {
        // a grid whose window [ln 1e-10 - 5, 5] holds the targets below 1e2 (the Hertz density
        // decays only like (X-1)^{1/2} at the edge, slower than any solution with S > 0)
        let grid = Grid::new(1e-10, &GridOptions::default());
        let tables = SincTables::new(grid.len());
        let rho: Vec<f64> = (0..grid.len())
            .map(|k| {
                let xi = grid.gap[k];
                let sq = (xi * (2.0 + xi)).sqrt();
                -1.0 / (sq * (sq + 1.0 + xi)) * grid.jacobian(k)
            })
            .collect();
        for gap in [1e-9, 1e-4, 0.3, 1.0, 7.5, 1e3, 1e8, 1e12] {
            {
                let at = Abscissa::outside(&grid, gap);
                let x = 1.0 + gap;
                let integral: f64 = (0..grid.len())
                    .map(|k| rho[k] * log_kernel_weight(&grid, &tables, &at, k))
                    .sum();
                let lnr = if gap < 1.0 {
                    gap.ln() - (2.0 + gap).ln()
                } else {
                    (-2.0 / (2.0 + gap)).ln_1p()
                };
                let exact = -(gap.ln() + (2.0 + gap).ln()) + 2.0 + x * lnr;
                // inside the window the rule is spectrally accurate; in the double-exponential
                // tails (here X - 1 > e^5) a target sees a coarse grid and the near-singular
                // kernel costs about two digits
                let tol = if gap < 5f64.exp() { 1e-12 } else { 1e-11 };
                let err = (integral - exact).abs() / (1.0 + exact.abs());
                assert!(err < tol, "gap {gap}: {integral} vs {exact}, error {err:e}");
            }
        }
    }
}
