//! The universal edge problem (paper eq. 13) solved with the kernel machinery of the contact
//! solver, independently of the closed form of [`crate::similarity`].
//!
//! With `w = 𝓗'`, eq. 13 reads `w'(ζ) = −PV∫_0^∞ w(ζ')/(ζ' − ζ) dζ'`, `w(0) = −1`. Integrating by
//! parts (`w` decays like `ζ^{-1/2}`, so the boundary term at infinity vanishes),
//!
//! $$ w'(\zeta) = w(0)\ln\zeta + \int_0^\infty w'(\zeta')\ln|\zeta - \zeta'|\,d\zeta', $$
//!
//! which is exactly the structure of the cylinder equation in the gap variable `ξ = X − 1`:
//! `S = 1`, no image term `ln(T + X)`, no contact term, edge stress `ln ξ` and the kernel
//! [`log_gap_weight`] alone. [`EdgeLayer`] is that third [`Geometry`]; the generic solver of
//! [`mod@crate::solve`] handles it unchanged with `S = 1` and `u(1⁺) = w(0) = −1`, i.e. `A = 2`, and
//! `ζ = X − 1` is the gap. [`solve_edge_layer`] does this on a grid whose uniform window covers
//! `ζ ∈ [e^{-20}, e^{20}] ≈ [2e-9, 5e8]`, and [`EdgeSolution`] reads off 𝓗' and 𝓗''.
//!
//! Measured accuracy against the closed form (`tests/edge.rs`, `docs/collapse-and-matching.md`):
//! see [`EdgeSolution::evaluate`].

use crate::error::{Error, Result};
use crate::kernel::{log_gap_weight, Abscissa, SincTables};
use crate::mesh::{Grid, GridOptions};
use crate::problem::{Condition, Geometry, LoadFunctional, Problem};
use crate::solve::{solve, Solution, SolverOptions};
use std::f64::consts::PI;

/// The half-line edge problem, eq. 13, as a [`Geometry`] (`X − 1 = ζ`, `S = 1`, `A = 2`).
///
/// * kernel: `Σ(X) = u(1⁺) ln|X − 1| + ∫_1^∞ u'(T) ln|T − X| dT`, the cylinder kernel without its
///   image term and without a contact region; outside, `S u' = Σ` is eq. 13 integrated by parts.
///   Inside (`X < 1`, i.e. `ζ = X − 1 ∈ [−1, 0)`) the same formula gives
///   `PV∫_0^∞ w(ζ')/(ζ − ζ') dζ'` there, the stress ahead of the edge in the inner problem
///   (computed with the trapezoidal weights of [`log_gap_weight`]; not verified);
/// * curvature operator: `κ = 0`;
/// * "load" functional: not a load (the inner problem has none: its stress is not integrable
///   at either end); instead the linear functional
///   `L = ∫_0^∞ w(ζ) e^{−pζ} dζ = w(0)/p + (1/p)∫_0^∞ w'(ζ) e^{−pζ} dζ`, the Laplace transform at
///   [`EdgeLayer::laplace_variable`] `p`, which for `A = 2` must equal
///   [`crate::similarity::laplace_h1`]`(p)`;
/// * height: **not meaningful** (the Flamant integral needs the stress on the whole line): it has
///   no [`Geometry::surface`], so `ProfilePoint::height` and the indentation are NaN;
/// * far field: [`Geometry::load_from_far_field`] returns the far-field coefficient
///   `−π (X−1)^{1/2} u(X)`, which tends to 1 (paper: `𝓗' ≃ −1/(πζ^{1/2})`), not the "load".
///
/// Any `S` and `A` are accepted: eq. 13 is invariant under `ξ = λζ` with `S = λ` (the
/// `ln λ` terms cancel by `w(0) = −∫w'`), and the problem is linear, so the solution is
/// `u(1 + ξ) = (A − 1) 𝓗'(ξ/S)` (`tests/edge.rs` checks this at `S = 10⁻³`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeLayer {
    /// The Laplace variable `p > 0` of the functional used as "load" (default 1).
    pub laplace_variable: f64,
}

impl Default for EdgeLayer {
    fn default() -> Self {
        EdgeLayer {
            laplace_variable: 1.0,
        }
    }
}

impl Geometry for EdgeLayer {
    fn name(&self) -> &'static str {
        "edge layer"
    }

    fn equation(&self) -> &'static str {
        "universal edge problem (paper eq. 13)"
    }

    /// Not a load: the Laplace transform of `𝓗'` at `p` (see the type).
    fn load_unit(&self) -> &'static str {
        "Laplace transform of H' at p (not a load)"
    }

    fn curvature_weight(&self, _x: f64) -> f64 {
        0.0
    }

    /// No contact region: 0.
    fn contact_stress(&self, _at: &Abscissa) -> f64 {
        0.0
    }

    /// `ln|X − 1|` (= `ln ζ` outside, `ln(1 − X)` inside).
    fn edge_stress(&self, at: &Abscissa) -> f64 {
        match *at {
            Abscissa::Inside { depth, .. } => depth.ln(),
            Abscissa::Outside { tau, .. } => tau,
        }
    }

    /// `(W_k, 0)` with `W_k` the weight of `∫ ρ ln|T − X| dt` ([`log_gap_weight`]).
    fn kernel_weights(
        &self,
        grid: &Grid,
        tables: &SincTables,
        at: &Abscissa,
        k: usize,
    ) -> (f64, f64) {
        (log_gap_weight(grid, tables, at, k), 0.0)
    }

    /// `L = (1/p)[u(1⁺) + h Σ_k e^{−p ξ_k} ρ_k]`, the Laplace transform
    /// `∫_0^∞ w e^{−pζ} dζ` integrated by parts (trapezoidal rule in t: the integrand is analytic
    /// in a strip and decays double-exponentially at both ends).
    fn load_functional(&self, _tension: f64, grid: &Grid) -> LoadFunctional {
        let p = self.laplace_variable;
        let weights = grid
            .gap
            .iter()
            .map(|&xi| grid.step * (-p * xi).exp() / p)
            .collect();
        LoadFunctional {
            contact: 0.0,
            edge: 1.0 / p,
            weights,
            slope_weights: Vec::new(),
        }
    }

    /// The far-field coefficient `−π (X − 1)^{1/2} u(X)` (→ 1 as `X → ∞`), not the "load".
    fn load_from_far_field(&self, x: f64, slope: f64) -> f64 {
        -PI * (x - 1.0).sqrt() * slope
    }
}

/// Grid options of [`solve_edge_layer`]: step 0.3 and margin 20, i.e. the uniform window of the
/// sinc grid is `τ = ln ζ ∈ [−20, 20]`, plus the default double-exponential tails (reach 45).
pub fn edge_grid_options() -> GridOptions {
    GridOptions {
        margin: 20.0,
        ..GridOptions::default()
    }
}

/// Solves eq. 13 numerically: the [`EdgeLayer`] problem at `S = 1`, `A = 2` (`u(1⁺) = 𝓗'(0) = −1`)
/// with the given grid, and the same on the grid coarser by `options.coarse_ratio` for error
/// estimates. `laplace_variable` is the `p` of the functional reported as `load`.
///
/// # Errors
/// [`Error::InvalidParameter`] for a non-positive or non-finite `p`; solver failures.
pub fn solve_edge_layer_with(
    options: &SolverOptions,
    laplace_variable: f64,
) -> Result<EdgeSolution> {
    if !(laplace_variable.is_finite() && laplace_variable > 0.0) {
        return Err(Error::InvalidParameter {
            name: "p (Laplace variable)",
            value: laplace_variable,
            range: "finite and > 0".into(),
        });
    }
    let geometry = EdgeLayer { laplace_variable };
    let problem = Problem::new(geometry, 1.0, Condition::Adhesion(2.0))?;
    let solution = solve(&problem, options)?;
    Ok(EdgeSolution { solution })
}

/// [`solve_edge_layer_with`] on the grid of [`edge_grid_options`] (165 unknowns), `p = 1`.
///
/// # Errors
/// Solver failures only.
pub fn solve_edge_layer() -> Result<EdgeSolution> {
    let options = SolverOptions {
        grid: edge_grid_options(),
        ..SolverOptions::default()
    };
    solve_edge_layer_with(&options, 1.0)
}

/// 𝓗' and 𝓗'' at one ζ from the numerical solution of eq. 13, with estimated errors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgePoint {
    /// ζ > 0.
    pub zeta: f64,
    /// `𝓗'(ζ) = u(1 + ζ)`.
    pub h1: f64,
    /// `𝓗''(ζ) = u'(1 + ζ)`.
    pub h2: f64,
    /// Estimated absolute error of `h1`: the difference to the coarse grid plus
    /// [`ROUNDOFF_FLOOR`].
    pub h1_error: f64,
    /// Estimated absolute error of `h2` (as for `h1`).
    pub h2_error: f64,
}

/// Absolute round-off floor added to the error estimates of [`EdgePoint`]: `100 ε` times the
/// edge value `|𝓗'(0)| = 1`. The coarse-grid difference does not see the rounding of the
/// collocation system, which leaves an absolute error of about 1e-14 in 𝓗' and 𝓗'' (measured
/// ≤ 1.3e-14 and ≤ 3e-14 on ζ ∈ [1e-8, 1e8]).
pub const ROUNDOFF_FLOOR: f64 = 100.0 * f64::EPSILON;

/// The numerical solution of eq. 13, wrapping the generic [`Solution`].
#[derive(Clone, Debug)]
pub struct EdgeSolution {
    solution: Solution<EdgeLayer>,
}

impl EdgeSolution {
    /// The underlying generic solution (`S = 1`, `A = 2`; its `load` is the Laplace transform
    /// `∫_0^∞ 𝓗' e^{−pζ} dζ`).
    pub fn solution(&self) -> &Solution<EdgeLayer> {
        &self.solution
    }

    /// The Laplace transform `∫_0^∞ 𝓗'(ζ) e^{−pζ} dζ` at the solution's `p` (its "load").
    pub fn laplace_transform(&self) -> f64 {
        self.solution.load
    }

    /// 𝓗' and 𝓗'' at `ζ > 0`.
    ///
    /// `𝓗' = u(1 + ζ)` comes from the sinc indefinite integral of the density (from the edge for
    /// `ζ ≤ 1`, from infinity beyond) and `𝓗'' = u'` from the Nyström identity `u' = Σ/S` for
    /// `ζ ≤ 1` and from the sinc interpolant of the density beyond (see
    /// [`Solution::evaluate_at`]). The errors are the differences to the solution on the coarse
    /// grid plus [`ROUNDOFF_FLOOR`].
    ///
    /// Measured against [`crate::similarity::evaluate`] on the grid of [`solve_edge_layer`]
    /// (`docs/collapse-and-matching.md`): for ζ ∈ [1e-8, 1e8] the absolute errors are below
    /// 2e-14 (𝓗') and 4e-14 (𝓗''); relative to the values, 𝓗' is good to 1e-10 up to
    /// ζ = 1e7 and to 4e-10 at ζ = 1e8 (where 𝓗' ≈ −3e-5), 𝓗'' to 1e-10 up to ζ = 1e4 and
    /// to a few 1e-9 beyond (≤ 6e-9 measured; 𝓗'' ≈ 2e-13 at ζ = 1e8). The absolute floor does
    /// not improve with a finer step, a wider window or iterative refinement (tried with
    /// compensated residuals): it is the rounding of the matrix entries
    /// (O(ln ζ) terms that cancel to the small far-field stress) amplified by the condition
    /// number of the collocation system.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] unless ζ is finite and > 0.
    pub fn evaluate(&self, zeta: f64) -> Result<EdgePoint> {
        let p = self.solution.evaluate_gap(zeta)?;
        let e = self.solution.evaluate_error(&p);
        Ok(EdgePoint {
            zeta,
            h1: p.slope,
            h2: p.curvature,
            h1_error: e.slope + ROUNDOFF_FLOOR,
            h2_error: e.curvature + ROUNDOFF_FLOOR,
        })
    }

    /// The far-field coefficient `−π ζ^{1/2} 𝓗'(ζ)` at ζ (→ 1 as ζ → ∞, paper: 𝓗' ≃ −1/(πζ^{1/2})).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] unless ζ is finite and > 0.
    pub fn far_field_coefficient(&self, zeta: f64) -> Result<f64> {
        Ok(-PI * zeta.sqrt() * self.evaluate(zeta)?.h1)
    }
}
