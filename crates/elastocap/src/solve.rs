//! Assembly, factorisation and solution of the discretised contact problem; the linear
//! response `u = u_p + A u_h`; the a-posteriori error estimate; sweeps.
//!
//! **Formulation.** The unknown is the density `ρ(t) = u'(X) dX/dt` on the sinc grid of
//! [`crate::mesh`]. The slope is recovered by integrating from the edge, `u(X) = u(1⁺) + ∫_1^X u'`,
//! so the edge condition `u(1⁺) = 1 − A` is built in exactly (a formulation in `u` itself leaves a
//! near-null mode, because the equation has a solution for every edge value). The equation is
//! collocated at the nodes `X_j`,
//!
//! $$ S\Big(\frac{\rho_j}{X'(t_j)} + \kappa_j u_j\Big) - \sum_k W_{jk}\rho_k
//!    = \Sigma_c(X_j) + u(1^+)\,E(X_j), $$
//!
//! a second-kind system for every `S > 0`. Each row is scaled by `max(1, |M_jj|)`.
//! Because the problem is linear in `(u, A)`, one factorisation and two right-hand sides
//! (`u(1⁺) = 1` with the contact, and `u(1⁺) = −1` alone) give the load `F = F_p + A F_h` for
//! every A, hence "given A, find F" and "given F, find A" alike.
//!
//! **Error estimate.** The method converges like `exp(−c/h)`. Every solve is repeated on a grid
//! coarser by [`SolverOptions::coarse_ratio`]; the difference of the two results bounds the error
//! of the fine one (by a wide margin, since the coarse error is larger by `exp(c(1/h − 1/h_c))`),
//! and a round-off floor is added.

use crate::error::{Error, Result};
use crate::kernel::{Abscissa, SincTables, TanhSinh};
use crate::linalg::Lu;
use crate::mesh::{Grid, GridOptions};
use crate::problem::{load_above_nonadhesive, Condition, Geometry, Problem};
use std::f64::consts::PI;

/// The accepted range of the sinc step `h`: checked by [`crate::physical::Options`], the CLI's
/// `--step` and the Python bindings' `step`.
pub const STEP_RANGE: (f64, f64) = (0.05, 0.6);

/// The weight of the solve's rounding in the round-off floors: a node's density is taken to be
/// uncertain by `SOLVE_NOISE · Σ_k |M_jk ρ_k|` (times the floors' 256 ε, i.e. 64 ε times the
/// magnitude of its row's terms). Measured by the error battery: the rounding of the density far
/// out and at large S (where `ρ_p + A ρ_h` cancels) reaches ~20 ε times that magnitude.
const SOLVE_NOISE: f64 = 0.25;

/// The largest gap `X − 1` (and `X`) at which a profile is evaluated: the kernels form `X²`,
/// which overflows past ~1e154 (the values would be NaN).
pub const MAX_GAP: f64 = 1e150;

/// Options of the solver.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverOptions {
    /// The fine grid.
    pub grid: GridOptions,
    /// Ratio `h_coarse / h` of the grid used for the error estimate.
    pub coarse_ratio: f64,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            grid: GridOptions::default(),
            coarse_ratio: 4.0 / 3.0,
        }
    }
}

impl SolverOptions {
    /// The default options of a geometry (its [`Geometry::default_step`]).
    pub fn for_geometry<G: Geometry>(geometry: &G) -> Self {
        SolverOptions::with_step(geometry.default_step())
    }

    /// A reference for checking these options' results and error estimates: solved finer
    /// (half the step) and wider (margin + 3, tails reaching 10 further), so that every
    /// truncation differs too (the error-bar battery, `tests/error_bars.rs`).
    pub fn reference(&self) -> SolverOptions {
        SolverOptions {
            grid: GridOptions {
                step: 0.5 * self.grid.step,
                margin: self.grid.margin + 3.0,
                reach: self.grid.reach + 10.0,
                ..self.grid
            },
            ..*self
        }
    }

    /// Options with sinc step `h` (the resolution), other settings default.
    pub fn with_step(step: f64) -> Self {
        let mut o = SolverOptions::default();
        o.grid.step = step;
        o
    }

    /// The grid of the error estimate of a geometry: coarser by [`Self::coarse_ratio`] and, so
    /// that the truncations of the grid show in the estimate too, shorter (tails reaching 4/5
    /// as far) and, on a layer, with a window margin [`LAYER_COARSE_MARGIN`] smaller.
    fn coarse<G: Geometry>(&self, geometry: &G) -> GridOptions {
        let layered = matches!(geometry.substrate(), crate::model::Substrate::Layer { .. });
        GridOptions {
            step: self.grid.step * self.coarse_ratio,
            reach: 0.8 * self.grid.reach,
            margin: if layered {
                self.grid.margin - LAYER_COARSE_MARGIN
            } else {
                self.grid.margin
            },
            ..self.grid
        }
    }
}

/// How much smaller the window margin of the coarse grid is on a layer ([`GridOptions::margin`]:
/// the window's left end, `min(ln S, 0, ln T) − margin` in `ln(X − 1)`).
///
/// On a layer the error of the window's truncation is of the size of the step's: on the sliding
/// cylinder at `T = 0.1`, `S = 0.0215`, `A` moves by 1.1e-9 when the margin grows by 3 and by
/// 1.3e-9 when the step halves (on the half-space the margin's part is 0.001–0.011 of the
/// estimate). It changes sign with the margin and falls about `e^{−1}` per unit of it. At the
/// default margin the coarse grid's error happened to be small where the fine one's was not:
/// with the same margin on both grids (and the far-field envelope of
/// [`Solution::evaluate_error_parts`]) 22 far-field values of the sliding `T = 1` cylinder at
/// `S = 0.0215`, `F = F_H/2` lay outside their estimate, up to 1.21× (`tests/error_bars.rs`,
/// `estimates_hold_in_a_layer_s_far_field`). One unit smaller,
/// the coarse grid's error is what the step `4h/3` typically gives there (`A` off by 4e-8,
/// against 9e-11 on the fine grid and 4.9e-10 on the coarse grid at the same margin), so the
/// layered estimates are more pessimistic: the layered battery's median estimate/true went from
/// 2.3e3 to 3.2e3, the far-field scan's from 38 to 5.5e2.
pub const LAYER_COARSE_MARGIN: f64 = 1.0;

/// The discretised problem at one `S`, solved for the two right-hand sides:
/// the particular response `u_p` (`u(1⁺) = 1`, contact `u = T`) and the homogeneous response
/// `u_h` (`u(1⁺) = −1`, nothing inside), so that `u = u_p + A u_h` and `F = F_p + A F_h`.
#[derive(Clone, Debug)]
pub struct Response<G: Geometry> {
    geometry: G,
    tension: f64,
    grid: Grid,
    tables: SincTables,
    particular: Vec<f64>,
    homogeneous: Vec<f64>,
    /// The uniform stress `Σ₀` of the two responses (the hydrostatic pressure of an
    /// incompressible bonded layer, fixed by its volume constraint; zero otherwise).
    pressure: (f64, f64),
    load_particular: f64,
    load_homogeneous: f64,
    /// Σ |terms| of F_p and F_h, for the round-off floor.
    load_magnitude: (f64, f64),
    /// The round-off scale of each node's density in the two responses: row j's
    /// `Σ_k |M_jk| |ρ_k| + |b_j|` (rows scaled to a diagonal of at most 1). The rounding of the solve perturbs every row by
    /// ε times the magnitude of its terms, and where the density is small (far out) or a
    /// difference of the two responses (`ρ_p + A ρ_h` near the liquid limit) this exceeds
    /// ε |ρ_j| by orders of magnitude.
    noise: (Vec<f64>, Vec<f64>),
    /// The sinc indefinite-integration matrix `U` (row-major): `u_k = e_k u(1⁺) + (U ρ)_k`.
    integration: Vec<f64>,
    /// `e_k`: 1 where the slope is integrated from the edge, 0 where from infinity.
    edge_indicator: Vec<f64>,
}

impl<G: Geometry> Response<G> {
    /// Assembles, factors and solves. `tension` is assumed validated.
    pub fn new(geometry: G, tension: f64, options: &GridOptions) -> Result<Self> {
        geometry.validate(tension)?;
        let grid = geometry.grid(tension, options);
        let n = grid.len();
        let tables = SincTables::new(n);
        // The slope at the nodes, u_k = e_k u(1⁺) + Σ_l U_kl ρ_l, by sinc indefinite integration
        // from the edge (e_k = 1) where X_k − 1 ≤ 1, and from infinity (e_k = 0, U = I − h)
        // beyond: far out u is tiny and multiplied by large Jacobians, so it must not carry the
        // (tiny) decay residual u(1⁺) + ∫ρ of the discrete solution.
        let edge_indicator: Vec<f64> = grid
            .tau
            .iter()
            .map(|&t| if t <= 0.0 { 1.0 } else { 0.0 })
            .collect();
        // the weights depend only on j − k (Toeplitz): tabulated once by the offset, the values
        // of `integral_weight` bit for bit
        let below: Vec<f64> = (0..n)
            .map(|m| tables.integral_weight(&grid, grid.t[m], Some(m), 0))
            .collect();
        let above: Vec<f64> = (0..n)
            .map(|m| tables.integral_weight(&grid, grid.t[0], Some(0), m))
            .collect();
        let mut integration: Vec<f64> = Vec::with_capacity(n * n);
        for j in 0..n {
            // from infinity beyond the edge region (w − 0 is w, bit for bit)
            let h = (1.0 - edge_indicator[j]) * grid.step;
            let row = below[..=j].iter().rev().chain(&above[1..n - j]);
            integration.extend(row.map(|&w| w - h));
        }
        // The kernel on the density (−W) and on the slope at the nodes (−V + S κ on the
        // diagonal); the slope acts through u = e u(1⁺) + U ρ, so the matrix is −W + C U (the
        // cylinder has no slope terms).
        let mut matrix = vec![0.0; n * n];
        let mut slope = vec![0.0; n * n];
        geometry.node_kernel_weights(&grid, &tables, &mut matrix, &mut slope);
        let mut any_slope = false;
        matrix.iter_mut().for_each(|m| *m = -*m);
        for c in slope.iter_mut() {
            any_slope |= *c != 0.0;
            *c = -*c;
        }
        for j in 0..n {
            let kappa = geometry.curvature_weight(1.0 + grid.gap[j]);
            slope[j * n + j] += tension * kappa;
            any_slope |= kappa != 0.0;
        }
        // the slope's edge terms Σ_k C_jk e_k, formed before the product scales the slope
        let slope_edge: Vec<f64> = if any_slope {
            slope
                .chunks_exact(n)
                .map(|row| row.iter().zip(&edge_indicator).map(|(c, e)| c * e).sum())
                .collect()
        } else {
            vec![0.0; n]
        };
        if any_slope {
            // a dense product (faer). The far tails' entries are subnormal (below 2.2e-308),
            // which slows a blocked kernel down by orders of magnitude: both operands are scaled
            // in place by powers of two (exact) so that their largest entries are ~2^500, the
            // product is formed in the normal range and scaled back once. The slope is not
            // needed after; the integration matrix is scaled back (exact, as its exponent is
            // never negative: its entries are weights of order h)
            let scale = |v: &mut [f64], floor: i32| -> i32 {
                let max = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                let e = if max > 0.0 {
                    (500 - max.log2().ceil() as i32).max(floor)
                } else {
                    0
                };
                let f = 2f64.powi(e);
                v.iter_mut().for_each(|x| *x *= f);
                e
            };
            let ea = scale(&mut slope, i32::MIN);
            let eb = scale(&mut integration, 0);
            let mut product = vec![0.0; n * n];
            crate::linalg::matmul_add(n, &mut product, &slope, &integration);
            // 2^-(ea+eb) in two factors (each representable)
            let (fa, fb) = (2f64.powi(-ea), 2f64.powi(-eb));
            integration.iter_mut().for_each(|x| *x *= fb);
            matrix
                .iter_mut()
                .zip(&product)
                .for_each(|(m, p)| *m += (p * fa) * fb);
        }
        let (contact_stresses, functional) = geometry.node_contact_terms(tension, &grid);
        let mut rhs = vec![vec![0.0; n], vec![0.0; n]];
        let mut row_scales = vec![1.0; n];
        for j in 0..n {
            let at = &Abscissa::node(&grid, j);
            let row = &mut matrix[j * n..(j + 1) * n];
            let slope_edge = slope_edge[j];
            row[j] += tension / grid.jacobian(j);
            let contact = contact_stresses[j];
            let edge = geometry.edge_stress(at);
            rhs[0][j] = contact + edge - slope_edge;
            rhs[1][j] = -(edge - slope_edge);
            let scale = 1.0 / row[j].abs().max(1.0);
            row.iter_mut().for_each(|m| *m *= scale);
            rhs[0][j] *= scale;
            rhs[1][j] *= scale;
            row_scales[j] = scale;
        }
        if matrix.iter().any(|m| !m.is_finite()) {
            return Err(Error::Numerical(format!(
                "non-finite matrix entry at S = {tension}"
            )));
        }
        let constraint = geometry.volume_constraint(&grid);
        // with a volume constraint: the density and pressure per unit volume target (the
        // sensitivity of the solution to the rounding of the constraint), and the magnitudes of
        // the constraint's terms in the two responses
        let mut volume_response: Option<Vec<f64>> = None;
        let (homogeneous, particular, pressure, given) = if let Some((row, target)) = &constraint {
            // bordered system: a uniform stress Σ₀ (the unknown n) balances the volume row
            let m = n + 1;
            let mut bordered = vec![0.0; m * m];
            for j in 0..n {
                bordered[j * m..j * m + n].copy_from_slice(&matrix[j * n..(j + 1) * n]);
            }
            bordered[(n - 1) * m + n] = -row_scales[n - 1];
            bordered[n * m..n * m + n].copy_from_slice(row);
            let mut rhs_b: Vec<Vec<f64>> = rhs
                .iter()
                .zip([*target, 0.0])
                .map(|(r, t)| {
                    let mut v = r.clone();
                    v.push(t);
                    v
                })
                .collect();
            let mut unit = vec![0.0; m];
            unit[n] = 1.0;
            rhs_b.push(unit);
            let lu = Lu::factor(m, &bordered);
            lu.solve_in_place(&mut rhs_b);
            volume_response = rhs_b.pop();
            let mut h = rhs_b.pop().unwrap_or_default();
            let mut p = rhs_b.pop().unwrap_or_default();
            let pressure = (p.pop().unwrap_or(f64::NAN), h.pop().unwrap_or(f64::NAN));
            // the last row balances Σ₀ too: move it to the right-hand sides for the noise below
            let given: Vec<Vec<f64>> = rhs
                .iter()
                .zip([pressure.0, pressure.1])
                .map(|(r, c)| {
                    let mut r = r.clone();
                    r[n - 1] += c * row_scales[n - 1];
                    r
                })
                .collect();
            (h, p, pressure, given)
        } else {
            let lu = Lu::factor(n, &matrix);
            let given = rhs.clone();
            lu.solve_in_place(&mut rhs);
            let homogeneous = rhs.pop().unwrap_or_default();
            let particular = rhs.pop().unwrap_or_default();
            (homogeneous, particular, (0.0, 0.0), given)
        };
        if !(pressure.0.is_finite() && pressure.1.is_finite()) {
            return Err(Error::Numerical(format!(
                "singular or ill-conditioned system at S = {tension}"
            )));
        }
        if particular
            .iter()
            .chain(homogeneous.iter())
            .any(|v| !v.is_finite())
        {
            return Err(Error::Numerical(format!(
                "singular or ill-conditioned system at S = {tension}"
            )));
        }
        let row_noise = |rho: &[f64], b: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|j| {
                    let row = &matrix[j * n..(j + 1) * n];
                    let sum: f64 = row.iter().zip(rho).map(|(m, r)| (m * r).abs()).sum();
                    sum + b[j].abs()
                })
                .collect()
        };
        let noise = (
            row_noise(&particular, &given[0]),
            row_noise(&homogeneous, &given[1]),
        );
        // fold the slope weights into density weights: v·u = u(1⁺) Σv + (vᵀ I) ρ
        let mut weights = functional.weights.clone();
        let mut edge_coefficient = functional.edge;
        for (l, &v) in functional.slope_weights.iter().enumerate() {
            edge_coefficient += v * edge_indicator[l];
            let irow = &integration[l * n..(l + 1) * n];
            weights.iter_mut().zip(irow).for_each(|(w, i)| *w += v * i);
        }
        let dot = |rho: &[f64]| -> (f64, f64) {
            rho.iter()
                .zip(&weights)
                .fold((0.0, 0.0), |(s, m), (r, w)| (s + r * w, m + (r * w).abs()))
        };
        let (wp, mp) = dot(&particular);
        let (wh, mh) = dot(&homogeneous);
        // the rounding of the volume constraint, ~256 ε Σ|c_k ρ_k|, moves F by dF/dV times it
        let volume_floor = match (&constraint, &volume_response) {
            (Some((row, _)), Some(v)) => {
                let per_volume = dot(&v[..n]).0
                    + geometry.load_per_pressure() * v.get(n).copied().unwrap_or(0.0);
                let magnitude =
                    |rho: &[f64]| -> f64 { row.iter().zip(rho).map(|(c, r)| (c * r).abs()).sum() };
                (
                    per_volume.abs() * magnitude(&particular),
                    per_volume.abs() * magnitude(&homogeneous),
                )
            }
            _ => (0.0, 0.0),
        };
        // a uniform stress Σ₀ inside the contact adds −(4/π²)·Σ₀… in the geometry's units
        let per_pressure = geometry.load_per_pressure();
        let load_particular =
            functional.contact + edge_coefficient + wp + per_pressure * pressure.0;
        let load_homogeneous = -edge_coefficient + wh + per_pressure * pressure.1;
        Ok(Response {
            geometry,
            tension,
            grid,
            tables,
            particular,
            homogeneous,
            pressure,
            load_particular,
            load_homogeneous,
            load_magnitude: (
                functional.contact.abs() + edge_coefficient.abs() + mp + volume_floor.0,
                edge_coefficient.abs() + mh + volume_floor.1,
            ),
            noise,
            integration,
            edge_indicator,
        })
    }

    /// Load at adhesion number `A`: `F = F_p + A F_h`.
    pub fn load(&self, adhesion: f64) -> f64 {
        self.load_particular + adhesion * self.load_homogeneous
    }

    /// Adhesion number at load `F`: `A = (F − F_p)/F_h`.
    pub fn adhesion(&self, load: f64) -> f64 {
        (load - self.load_particular) / self.load_homogeneous
    }

    /// The non-adhesive load `F_p = F(A = 0)`.
    pub fn nonadhesive_load(&self) -> f64 {
        self.load_particular
    }

    /// `dF/dA = F_h` (negative: adhesion pulls).
    pub fn load_per_adhesion(&self) -> f64 {
        self.load_homogeneous
    }

    /// Number of unknowns (grid nodes).
    pub fn unknowns(&self) -> usize {
        self.grid.len()
    }

    /// The grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// Round-off floor of `F`: `256 ε` times the sum of the magnitudes of the functional's
    /// terms, which covers the rounding of the (row-scaled, condition number ≲ 1e4) solve too.
    /// Where `F = F_p + A F_h` cancels (A ≈ 1 at S ≫ 1, the liquid limit), this floor is what
    /// limits the relative accuracy of F: its condition number is `(|F_p| + A|F_h|)/|F|`.
    pub fn roundoff(&self, adhesion: f64) -> f64 {
        256.0 * f64::EPSILON * (self.load_magnitude.0 + adhesion.abs() * self.load_magnitude.1)
    }
}

/// A solved contact: the numbers (`S`, `A`, `F`, error estimate) and the fields `H`, `u`, `σ`.
#[derive(Clone, Debug)]
pub struct Solution<G: Geometry> {
    /// The geometry.
    pub geometry: G,
    /// Surface tension number `S`.
    pub tension: f64,
    /// Adhesion number `A` (given or computed).
    pub adhesion: f64,
    /// Load `F` (given or computed), in units of the Hertz load.
    pub load: f64,
    /// What was given.
    pub given: Condition,
    /// Estimated absolute error of the computed quantity (`F` when `A` is given, `A` when `F` is).
    pub error_estimate: f64,
    /// The discrete solution's `|u(∞)|`, which the exact solution has zero: a check on the
    /// truncation of the grid (it is not part of the error estimate).
    pub decay_residual: f64,
    /// The round-off floor included in `error_estimate` (see [`Response::roundoff`]).
    roundoff_floor: f64,
    response: Response<G>,
    density: Vec<f64>,
    /// The round-off scale of each node's density (see [`Response`]'s `noise`), and of the
    /// node slopes: the magnitudes the round-off floors are computed from.
    density_noise: Vec<f64>,
    slope_noise: Vec<f64>,
    edge: f64,
    /// The uniform stress `Σ₀` of this solution (see [`Geometry::volume_constraint`]).
    pressure: f64,
    /// `u_k = e_k u(1⁺) + (U ρ)_k` at the nodes (as in the discrete equations).
    node_slopes: Vec<f64>,
    /// Whether the displacement's contact integral uses the coarser rule
    /// ([`TanhSinh::coarse`], for the coarse reference: its error then shows in the estimate).
    coarse_rule: bool,
    /// The stresses of the displacement integral and `H(1)`, formed on first use (a solve
    /// that needs only `A`, `F` and their error does not pay for them).
    height: std::sync::OnceLock<HeightData>,
    /// The same solution on the coarse grid, for pointwise error estimates.
    reference: Option<Box<Solution<G>>>,
    /// [`Geometry::density_potentials`] of the density, formed on first use.
    potentials: std::sync::OnceLock<Vec<Vec<f64>>>,
}

/// What the displacement integral needs: the stress on the contact quadrature and outside.
#[derive(Clone, Debug)]
struct HeightData {
    /// Contact quadrature `(T_i, 1 − T_i, w_i Σ(T_i))` for the displacement integral.
    contact_stress: Vec<(f64, f64, f64)>,
    /// Outside density `Σ dX/dt = S(ρ + κ u dX/dt)` for the displacement integral.
    outside_stress: Vec<f64>,
    /// The round-off scales of `contact_stress` (its third entries) and `outside_stress`.
    stress_noise: (Vec<f64>, Vec<f64>),
    /// `H(1)`.
    edge_height: f64,
    /// The magnitude of the terms of `H(1)` (its round-off scale).
    edge_height_magnitude: f64,
}

/// Estimated absolute errors of a [`ProfilePoint`]: the difference between the fine and the
/// coarse solution at the same point (as for the scalar error estimate).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfileError {
    /// Error of `H`.
    pub height: f64,
    /// Error of `u`.
    pub slope: f64,
    /// Error of `H''`.
    pub curvature: f64,
    /// Error of `σ`.
    pub stress: f64,
}

/// The two parts of a pointwise error estimate ([`Solution::evaluate_error_parts`]), whose sum
/// is [`Solution::evaluate_error`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfileErrorParts {
    /// The discretisation part: differences to the coarse reference.
    pub discretisation: ProfileError,
    /// The round-off floor.
    pub roundoff: ProfileError,
}

/// How many responses [`Response::recent`] keeps per thread.
const RECENT_RESPONSES: usize = 2;

/// The largest grid whose response [`Response::recent`] keeps (its `n × n` integration matrix:
/// 1.3 MB at 400 nodes).
const RECENT_NODES_MAX: usize = 400;

thread_local! {
    /// The responses [`Response::recent`] formed last on this thread, newest first, each with
    /// its key (geometry, `S`, grid options).
    static RECENT: std::cell::RefCell<Vec<(String, Box<dyn std::any::Any>)>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// The key of a response in [`RECENT`]: the geometry, the bits of `S` and the grid options.
fn recent_key<G: Geometry>(geometry: &G, tension: f64, options: &GridOptions) -> String {
    format!("{:?}|{:x}|{:?}", geometry, tension.to_bits(), options)
}

impl<G: Geometry + 'static> Response<G> {
    /// [`Response::new`], or a copy of the same response formed recently on this thread (the
    /// same geometry, `S` and grid options: bit-identical, a response is a deterministic
    /// function of them). The searches of [`crate::physical`] solve where they have just
    /// evaluated: a root's contact after Brent's iterates, the pull-off's point after its
    /// value. The last [`RECENT_RESPONSES`] grids of at most [`RECENT_NODES_MAX`] nodes are
    /// kept.
    pub(crate) fn recent(geometry: G, tension: f64, options: &GridOptions) -> Result<Self> {
        let key = recent_key(&geometry, tension, options);
        let hit = RECENT.with(|r| {
            r.borrow()
                .iter()
                .find(|(k, _)| *k == key)
                .and_then(|(_, v)| v.downcast_ref::<Response<G>>().cloned())
        });
        if let Some(response) = hit {
            return Ok(response);
        }
        let response = Response::new(geometry, tension, options)?;
        if response.unknowns() <= RECENT_NODES_MAX {
            RECENT.with(|r| {
                let mut r = r.borrow_mut();
                r.insert(0, (key, Box::new(response.clone())));
                r.truncate(RECENT_RESPONSES);
            });
        }
        Ok(response)
    }
}

/// Solves a validated problem with the given options.
pub fn solve<G: Geometry>(problem: &Problem<G>, options: &SolverOptions) -> Result<Solution<G>> {
    let s = problem.tension;
    let fine = Response::new(problem.geometry, s, &options.grid)?;
    let coarse = Response::new(problem.geometry, s, &options.coarse(&problem.geometry))?;
    solve_with(problem, fine, coarse)
}

/// [`solve`] with its two responses from [`Response::recent`] (for the searches of
/// [`crate::physical`], which revisit points).
pub(crate) fn solve_recent<G: Geometry + 'static>(
    problem: &Problem<G>,
    options: &SolverOptions,
) -> Result<Solution<G>> {
    let s = problem.tension;
    let fine = Response::recent(problem.geometry, s, &options.grid)?;
    let coarse = Response::recent(problem.geometry, s, &options.coarse(&problem.geometry))?;
    solve_with(problem, fine, coarse)
}

/// [`solve`] from its fine and coarse responses.
fn solve_with<G: Geometry>(
    problem: &Problem<G>,
    fine: Response<G>,
    coarse: Response<G>,
) -> Result<Solution<G>> {
    let s = problem.tension;
    let (adhesion, load, error_estimate, floor) = match problem.condition {
        Condition::Adhesion(a) => {
            let f = fine.load(a);
            let floor = fine.roundoff(a);
            (a, f, (f - coarse.load(a)).abs() + floor, floor)
        }
        Condition::Load(f) => {
            let a = fine.adhesion(f);
            if a < 0.0 {
                return Err(load_above_nonadhesive(f, fine.nonadhesive_load(), s));
            }
            let floor = fine.roundoff(a) / fine.load_homogeneous.abs();
            (a, f, (a - coarse.adhesion(f)).abs() + floor, floor)
        }
    };
    if !(load.is_finite() && adhesion.is_finite() && error_estimate.is_finite()) {
        return Err(Error::Numerical(format!("non-finite result at S = {s}")));
    }
    // the coarse reference of the pointwise estimates: its own A (or F) and a coarser rule for
    // the contact region, so that every error source differs between the two
    let (coarse_adhesion, coarse_load) = match problem.condition {
        Condition::Adhesion(a) => (a, coarse.load(a)),
        Condition::Load(f) => (coarse.adhesion(f), f),
    };
    let reference = Solution::assemble(
        coarse,
        problem.condition,
        coarse_adhesion,
        coarse_load,
        error_estimate,
        true,
    );
    let mut solution = Solution::assemble(
        fine,
        problem.condition,
        adhesion,
        load,
        error_estimate,
        false,
    );
    solution.reference = Some(Box::new(reference));
    solution.roundoff_floor = floor;
    Ok(solution)
}

/// The fine-grid solution of a validated problem given `A`, without the coarse solve of the
/// error estimate (its `error_estimate` is the round-off floor only): the same `F` and fields
/// as [`solve`], for callers that need only the value (e.g. difference quotients).
pub(crate) fn solve_fine_at_adhesion<G: Geometry + 'static>(
    geometry: G,
    tension: f64,
    adhesion: f64,
    options: &SolverOptions,
) -> Result<Solution<G>> {
    let fine = Response::recent(geometry, tension, &options.grid)?;
    let load = fine.load(adhesion);
    let floor = fine.roundoff(adhesion);
    if !(load.is_finite() && floor.is_finite()) {
        return Err(Error::Numerical(format!(
            "non-finite result at S = {tension}"
        )));
    }
    let mut solution = Solution::assemble(
        fine,
        Condition::Adhesion(adhesion),
        adhesion,
        load,
        floor,
        false,
    );
    solution.roundoff_floor = floor;
    Ok(solution)
}

/// The universal functions of one geometry at one `S` on one grid, for the precomputed tables
/// of [`crate::universal`]: `[F_p, F_h, δ_p, δ_h]` (`F = F_p + A F_h`, `δ̂ = δ_p + A δ_h`) and
/// the round-off magnitudes `[m_p, m_h, n_p, n_h]`: the load's (`Σ|terms|` of `F_p` and of
/// `F_h`, [`Response::roundoff`]) and those of `H(0)` (as [`Solution::evaluate_error_parts`]
/// takes them) of the particular and (an upper bound) of the homogeneous part, so that the
/// magnitude at `A` is at most `n_p + A n_h`. With `estimate_grid` the
/// grid is the coarse grid of [`solve`]'s error estimate (step × 4/3, tails 4/5 as far, the
/// coarser contact rule for `H`), otherwise the solver's own grid of `options`.
pub(crate) fn universal_sample<G: Geometry>(
    geometry: G,
    tension: f64,
    options: &SolverOptions,
    estimate_grid: bool,
) -> Result<[f64; 8]> {
    let grid = if estimate_grid {
        options.coarse(&geometry)
    } else {
        options.grid
    };
    let response = Response::new(geometry, tension, &grid)?;
    let (fp, fh) = (response.load_particular, response.load_homogeneous);
    let (mp, mh) = response.load_magnitude;
    let at_centre = |a: f64| {
        let sol = Solution::assemble(
            response.clone(),
            Condition::Adhesion(a),
            a,
            response.load(a),
            0.0,
            estimate_grid,
        );
        let (_, magnitude) = sol.evaluate_parts(&Abscissa::inside(0.0));
        (sol.indentation(), magnitude.height)
    };
    let (d0, m0) = at_centre(0.0);
    let (d1, _) = at_centre(1.0);
    // the homogeneous part's magnitude: m(A) ≤ m(0) + A m_h termwise, and
    // m_h ≤ (m(A) + m(0))/A at any A (taken large, so that the bound is tight)
    let big = 2f64.powi(30);
    let m_h = (at_centre(big).1 + m0) / big;
    let values = [fp, fh, d0, d1 - d0, mp, mh, m0, m_h];
    if values.iter().all(|v| v.is_finite()) {
        Ok(values)
    } else {
        Err(Error::Numerical(format!(
            "non-finite universal functions at S = {tension}"
        )))
    }
}

/// Solves the cylinder problem at surface tension number `tension` with default options.
pub fn solve_cylinder(
    tension: f64,
    condition: Condition,
) -> Result<Solution<crate::problem::Cylinder>> {
    solve(
        &Problem::cylinder(tension, condition)?,
        &SolverOptions::default(),
    )
}

/// Solves the sphere problem at surface tension number `tension` with default options.
pub fn solve_sphere(tension: f64, condition: Condition) -> Result<Solution<crate::sphere::Sphere>> {
    solve(
        &Problem::sphere(tension, condition)?,
        &SolverOptions::for_geometry(&crate::sphere::Sphere),
    )
}

/// One point of a profile. Lengths in units of `ℓ` (`X`), heights in `ℓ²/R` (`H`), stresses in
/// `μℓ/R`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProfilePoint {
    /// Position `X = x/ℓ`.
    pub x: f64,
    /// `X − 1`, kept exactly (negative inside the contact).
    pub gap: f64,
    /// Surface height `H(X)` (gauge: see [`Solution::height_gauge`]).
    pub height: f64,
    /// Slope `u = H'(X)`.
    pub slope: f64,
    /// Curvature `H''(X)` (`= 1` inside the contact, `u'` outside).
    pub curvature: f64,
    /// Normal stress `σ` in units of `μℓ/R`: `(2/π)Σ(X)`; outside, `σ = (2S/π)(u' + κu)`.
    pub stress: f64,
}

impl<G: Geometry> Solution<G> {
    fn assemble(
        response: Response<G>,
        given: Condition,
        adhesion: f64,
        load: f64,
        error_estimate: f64,
        coarse_rule: bool,
    ) -> Self {
        let grid = &response.grid;
        let density: Vec<f64> = response
            .particular
            .iter()
            .zip(&response.homogeneous)
            .map(|(p, h)| p + adhesion * h)
            .collect();
        let density_noise: Vec<f64> = response
            .particular
            .iter()
            .zip(&response.homogeneous)
            .zip(response.noise.0.iter().zip(&response.noise.1))
            .map(|((p, h), (np, nh))| {
                p.abs() + h.abs() * adhesion.abs() + SOLVE_NOISE * (np + adhesion.abs() * nh)
            })
            .collect();
        let edge = 1.0 - adhesion;
        let decay_residual = (edge + grid.step * density.iter().sum::<f64>()).abs();
        let mut solution = Solution {
            geometry: response.geometry,
            tension: response.tension,
            adhesion,
            load,
            given,
            error_estimate,
            decay_residual,
            roundoff_floor: 0.0,
            node_slopes: Vec::new(),
            density,
            density_noise,
            slope_noise: Vec::new(),
            edge,
            pressure: response.pressure.0 + adhesion * response.pressure.1,
            coarse_rule,
            height: std::sync::OnceLock::new(),
            reference: None,
            potentials: std::sync::OnceLock::new(),
            response,
        };
        solution.prepare_slopes();
        solution
    }

    /// `u` at the nodes.
    fn prepare_slopes(&mut self) {
        let n = self.density.len();
        self.node_slopes = (0..n)
            .map(|j| {
                let irow = &self.response.integration[j * n..(j + 1) * n];
                self.edge * self.response.edge_indicator[j]
                    + irow
                        .iter()
                        .zip(&self.density)
                        .map(|(i, r)| i * r)
                        .sum::<f64>()
            })
            .collect();
        let edge_noise = 1.0 + self.adhesion.abs();
        self.slope_noise = (0..n)
            .map(|j| {
                let irow = &self.response.integration[j * n..(j + 1) * n];
                edge_noise * self.response.edge_indicator[j]
                    + irow
                        .iter()
                        .zip(&self.density_noise)
                        .map(|(i, r)| (i * r).abs())
                        .sum::<f64>()
            })
            .collect();
    }

    /// The stress on the contact quadrature and outside, and `H(1)` (formed once, on demand).
    fn height_data(&self) -> &HeightData {
        self.height.get_or_init(|| self.compute_height())
    }

    fn compute_height(&self) -> HeightData {
        let g = self.geometry;
        let grid = &self.response.grid;
        // the default rule with the geometry's cached Σ_c, E at its nodes; the coarse rule
        // (coarse reference only) evaluates them
        let coarse = TanhSinh::coarse();
        let (rule, cached) = if self.coarse_rule {
            (&coarse, None)
        } else {
            (TanhSinh::default_rule(), Some(g.contact_rule_stresses()))
        };
        // a displacement integrated from the slope does not need the stress inside
        let needs_stress = g.surface().is_some();
        let (contact_stress, contact_noise): (Vec<_>, Vec<_>) = rule
            .nodes
            .iter()
            .filter(|_| needs_stress)
            .enumerate()
            .map(|(i, &(t, omt, w))| {
                let at = Abscissa::Inside { x: t, depth: omt };
                let (contact, edge) = match &cached {
                    Some(c) => c[i],
                    None => (g.contact_stress(&at), g.edge_stress(&at)),
                };
                let (sigma, magnitude) = self.stress_parts_with(&at, contact, edge);
                ((t, omt, w * sigma), w * magnitude)
            })
            .unzip();
        let outside_noise = (0..grid.len())
            .map(|k| {
                let kappa = g.curvature_weight(1.0 + grid.gap[k]);
                self.tension
                    * (self.density_noise[k] + kappa.abs() * self.slope_noise[k] * grid.jacobian(k))
            })
            .collect();
        let outside_stress = (0..grid.len())
            .map(|k| {
                let kappa = g.curvature_weight(1.0 + grid.gap[k]);
                let mut d = self.density[k];
                if kappa != 0.0 {
                    d += kappa * self.node_slopes[k] * grid.jacobian(k);
                }
                self.tension * d
            })
            .collect();
        let mut data = HeightData {
            contact_stress,
            outside_stress,
            stress_noise: (contact_noise, outside_noise),
            edge_height: 0.0,
            edge_height_magnitude: 0.0,
        };
        (data.edge_height, data.edge_height_magnitude) =
            self.displacement_parts_with(&data, &Abscissa::inside(1.0));
        data
    }

    /// [`Self::displacement_parts_with`] on this solution's (lazily formed) stresses.
    fn displacement_parts(&self, at: &Abscissa) -> (f64, f64) {
        self.displacement_parts_with(self.height_data(), at)
    }

    /// `H(X) = c_H ∫_0^∞ Σ(T) G(X,T) dT`, for `X = 1` (`Inside { x: 1 }`) or outside (NaN for a
    /// geometry without a surface displacement, [`Geometry::surface`]), and the sum of the
    /// magnitudes of its terms.
    fn displacement_parts_with(&self, data: &HeightData, at: &Abscissa) -> (f64, f64) {
        let Some(surface) = self.geometry.surface() else {
            if self.geometry.height_from_slope().is_some() {
                return self.height_from_slope(at);
            }
            return (f64::NAN, f64::NAN);
        };
        let grid = &self.response.grid;
        let mut magnitude = 0.0;
        let contact: f64 = data
            .contact_stress
            .iter()
            .zip(&data.stress_noise.0)
            .map(|(&(t, omt, ws), m)| {
                let g = surface.kernel_contact(at, t, omt);
                magnitude += (m * g).abs();
                ws * g
            })
            .sum();
        let outside: f64 = data
            .outside_stress
            .iter()
            .zip(&data.stress_noise.1)
            .enumerate()
            .map(|(k, (d, m))| {
                let w = surface.weight(grid, &self.response.tables, at, k);
                magnitude += (m * w).abs();
                d * w
            })
            .sum();
        let c = surface.prefactor();
        (c * (contact + outside), c.abs() * magnitude)
    }

    /// `H(X) = ∫_X^∞ (W − X) u'(W) dW = ∫_t^∞ ξ_W ρ − ξ ∫_t^∞ ρ` (`ξ = X − 1`) for a geometry
    /// whose displacement is integrated from the slope ([`Geometry::height_from_slope`]), at
    /// `X = 1` or outside, with the magnitude of its terms.
    fn height_from_slope(&self, at: &Abscissa) -> (f64, f64) {
        let grid = &self.response.grid;
        let weighted: Vec<f64> = self
            .density
            .iter()
            .zip(&grid.gap)
            .map(|(r, g)| r * g)
            .collect();
        let weighted_noise: Vec<f64> = self
            .density_noise
            .iter()
            .zip(&grid.gap)
            .map(|(r, g)| r * g)
            .collect();
        match *at {
            Abscissa::Outside { gap, t, node, .. } => {
                // integrate(.., from_left = false) is −∫_t^∞
                let (a, am) = self.integrate((&weighted, &weighted_noise), t, node, false);
                let density = (&self.density[..], &self.density_noise[..]);
                let (b, bm) = self.integrate(density, t, node, false);
                (-a + gap * b, am + gap * bm)
            }
            Abscissa::Inside { .. } => {
                let h = grid.step;
                (
                    h * weighted.iter().sum::<f64>(),
                    h * weighted_noise.iter().sum::<f64>(),
                )
            }
        }
    }

    /// The round-off floor included in [`Self::error_estimate`] (the rest is the difference to
    /// the coarse reference).
    pub fn error_estimate_roundoff(&self) -> f64 {
        self.roundoff_floor
    }

    /// The two parts of [`Self::edge_height_error`] (the pointwise estimate of `H` at the
    /// centre): `(discretisation, round-off)`.
    pub fn edge_height_error_parts(&self) -> (f64, f64) {
        let centre = self.evaluate_at(&Abscissa::inside(0.0));
        let parts = self.evaluate_error_parts(&centre);
        (parts.discretisation.height, parts.roundoff.height)
    }

    /// The uniform stress `Σ₀` that balances a volume constraint ([`Geometry::volume_constraint`];
    /// zero without one).
    pub fn pressure(&self) -> f64 {
        self.pressure
    }

    /// Edge slope `u(1⁺) = 1 − A`.
    pub fn edge_slope(&self) -> f64 {
        self.edge
    }

    /// Number of unknowns of the (fine) discretisation.
    pub fn unknowns(&self) -> usize {
        self.response.unknowns()
    }

    /// The linear response behind this solution (the same factorisation serves every A).
    pub fn response(&self) -> &Response<G> {
        &self.response
    }

    /// A description of the gauge of `H`.
    pub fn height_gauge(&self) -> &'static str {
        match (self.geometry.surface(), self.geometry.height_from_slope()) {
            (Some(s), _) => s.gauge(),
            (None, Some(gauge)) => gauge,
            (None, None) => "not defined (no surface displacement)",
        }
    }

    /// Height at the contact edge, `H(1) = c_H ∫_0^∞ Σ(T) G(1,T) dT`.
    pub fn edge_height(&self) -> f64 {
        self.height_data().edge_height
    }

    /// Indentation depth `δ = −H(0) = 1/2 − H(1)` in units of `ℓ²/R`, measured from the
    /// far-field reference of [`Self::height_gauge`] (for the 2-D cylinder with `F ≠ 0` the
    /// indentation is defined only relative to such a reference, since `H ~ (F/2) ln X`).
    pub fn indentation(&self) -> f64 {
        0.5 - self.edge_height()
    }

    /// The coarse reference of the error estimates (`None` for a solution without one): the
    /// same problem on the coarse grid, with its own `A` (or `F`) and its coarser contact rule.
    pub(crate) fn coarse_reference(&self) -> Option<&Solution<G>> {
        self.reference.as_deref()
    }

    /// Estimated absolute error of [`Self::edge_height`] and of [`Self::indentation`]
    /// (`δ = 1/2 − H(1)`): the pointwise estimate of `H` at the centre, `H(0) = H(1) − 1/2`.
    pub fn edge_height_error(&self) -> f64 {
        let centre = self.evaluate_at(&Abscissa::inside(0.0));
        self.evaluate_error(&centre).height
    }

    /// `Σ(X)`, the stress in units of `2μℓ/(πR)`, at any abscissa.
    pub fn stress_sigma(&self, at: &Abscissa) -> f64 {
        self.stress_parts(at).0
    }

    /// `Σ(X)` and the sum of the magnitudes of its terms (for its round-off floor).
    fn stress_parts(&self, at: &Abscissa) -> (f64, f64) {
        let g = &self.geometry;
        self.stress_parts_with(at, g.contact_stress(at), g.edge_stress(at))
    }

    /// [`Self::stress_parts`] with `Σ_c(X)` and `E(X)` given.
    fn stress_parts_with(&self, at: &Abscissa, contact: f64, edge_stress: f64) -> (f64, f64) {
        let g = &self.geometry;
        let grid = &self.response.grid;
        let mut sum = contact + self.edge * edge_stress;
        let mut magnitude = contact.abs() + (1.0 + self.adhesion.abs()) * edge_stress.abs();
        let potentials = self.potentials.get_or_init(|| {
            g.density_potentials(
                grid,
                &self.response.tables,
                &self.density,
                &self.density_noise,
            )
        });
        let (dense, dense_mag) = if potentials.is_empty() {
            (0.0, 0.0)
        } else {
            g.density_stress(grid, at, potentials, &self.density, &self.density_noise)
        };
        sum += dense + self.pressure;
        magnitude += dense_mag + self.pressure.abs();
        for (k, (rho, u)) in self.density.iter().zip(&self.node_slopes).enumerate() {
            let (w, v) = g.kernel_weights(grid, &self.response.tables, at, k);
            sum += rho * w + if v != 0.0 { u * v } else { 0.0 };
            magnitude += (self.density_noise[k] * w).abs();
            if v != 0.0 {
                magnitude += (self.slope_noise[k] * v).abs();
            }
        }
        (sum, magnitude)
    }

    /// `∫_{−∞}^{t} f` (from the left) or `−∫_t^∞ f` (from the right) for a density `f` on the grid.
    /// With the sum of the magnitudes of the terms, `f_mag` the magnitudes of `f`.
    fn integrate(
        &self,
        (f, f_mag): (&[f64], &[f64]),
        t: f64,
        node: Option<usize>,
        from_left: bool,
    ) -> (f64, f64) {
        let grid = &self.response.grid;
        let tables = &self.response.tables;
        let (mut sum, mut magnitude) = (0.0, 0.0);
        for (k, (fk, mk)) in f.iter().zip(f_mag).enumerate() {
            let w = tables.integral_weight(grid, t, node, k);
            let w = if from_left { w } else { w - grid.step };
            sum += fk * w;
            magnitude += (mk * w).abs();
        }
        (sum, magnitude)
    }

    /// Sinc interpolant `Σ_k f_k sinc((t − t_k)/h)` of a density on the grid.
    fn interpolate(&self, (f, f_mag): (&[f64], &[f64]), t: f64, node: Option<usize>) -> (f64, f64) {
        if let Some(j) = node {
            return (f[j], f_mag[j]);
        }
        let grid = &self.response.grid;
        let x = t / grid.step;
        let s = (PI * x).sin();
        let mut magnitude = 0.0;
        let terms = f.iter().zip(f_mag).enumerate().map(|(k, (fk, mk))| {
            let m = (grid.first + k as i64) as f64;
            let sign = if (grid.first + k as i64) % 2 == 0 {
                1.0
            } else {
                -1.0
            };
            // sin(π(x − m)) = (−1)^m sin(πx)
            let c = sign * s / (PI * (x - m));
            magnitude += (mk * c).abs();
            fk * c
        });
        let sum = terms.sum::<f64>();
        (sum, magnitude)
    }

    /// The profile at an abscissa.
    pub fn evaluate_at(&self, at: &Abscissa) -> ProfilePoint {
        self.evaluate_parts(at).0
    }

    /// The profile at an abscissa and, for each value, the sum of the magnitudes of the terms
    /// it is summed from (its round-off scale).
    fn evaluate_parts(&self, at: &Abscissa) -> (ProfilePoint, ProfileError) {
        self.evaluate_parts_with(at, true)
    }

    /// [`Self::evaluate_parts`], optionally without the displacement `H` (NaN then: its
    /// integral over the whole surface is the dearest part of a point).
    fn evaluate_parts_with(
        &self,
        at: &Abscissa,
        with_height: bool,
    ) -> (ProfilePoint, ProfileError) {
        // Σ by the kernel: used inside and near the edge only (far out the stress is the
        // interpolated density's), so formed only there
        match *at {
            Abscissa::Inside { x, depth } => {
                let (sigma, sigma_mag) = self.stress_parts(at);
                let stress = 2.0 / PI * sigma;
                (
                    ProfilePoint {
                        x,
                        gap: -depth,
                        height: 0.5 * x * x + self.edge_height() - 0.5,
                        slope: x,
                        curvature: 1.0,
                        stress,
                    },
                    ProfileError {
                        height: 0.5 * x * x + 0.5 + self.height_data().edge_height_magnitude,
                        slope: x,
                        curvature: 1.0,
                        stress: 2.0 / PI * sigma_mag,
                    },
                )
            }
            Abscissa::Outside { gap, tau, t, node } => {
                let x = 1.0 + gap;
                let from_left = tau <= 0.0;
                let density = (&self.density[..], &self.density_noise[..]);
                let (integral, integral_mag) = self.integrate(density, t, node, from_left);
                let (slope, slope_mag) = if from_left {
                    (
                        self.edge + integral,
                        1.0 + self.adhesion.abs() + integral_mag,
                    )
                } else {
                    (integral, integral_mag)
                };
                let kappa = self.geometry.curvature_weight(x);
                // Near the edge (τ ≤ 0) the Nyström value Σ/S is the accurate one; far out,
                // where Σ is a small difference of O(ln X) terms, the sinc interpolant of the
                // density is (its absolute error is divided by the Jacobian).
                let (curvature, stress, curvature_mag, stress_mag) = if tau <= 0.0 {
                    let (sigma, sigma_mag) = self.stress_parts(at);
                    let stress = 2.0 / PI * sigma;
                    let c_mag = sigma_mag / self.tension + kappa.abs() * slope_mag;
                    (
                        sigma / self.tension - kappa * slope,
                        stress,
                        c_mag,
                        2.0 / PI * sigma_mag,
                    )
                } else {
                    let jac = self.response.grid.map_jacobian(t);
                    let (v, v_mag) = self.interpolate(density, t, node);
                    let (v, v_mag) = (v / jac, v_mag / jac);
                    (
                        v,
                        2.0 / PI * self.tension * (v + kappa * slope),
                        v_mag,
                        2.0 / PI * self.tension * (v_mag + kappa.abs() * slope_mag),
                    )
                };
                let (height, height_mag) = if with_height {
                    self.displacement_parts(at)
                } else {
                    (f64::NAN, f64::NAN)
                };
                (
                    ProfilePoint {
                        x,
                        gap,
                        height,
                        slope,
                        curvature,
                        stress,
                    },
                    ProfileError {
                        height: height_mag,
                        slope: slope_mag,
                        curvature: curvature_mag,
                        stress: stress_mag,
                    },
                )
            }
        }
    }

    /// Estimated errors of [`Self::evaluate_at`] at the same abscissa (zero if this solution has
    /// no coarse reference): the sum of the two parts of [`Self::evaluate_error_parts`].
    pub fn evaluate_error(&self, point: &ProfilePoint) -> ProfileError {
        let parts = self.evaluate_error_parts(point);
        let (d, r) = (parts.discretisation, parts.roundoff);
        ProfileError {
            height: d.height + r.height,
            slope: d.slope + r.slope,
            curvature: d.curvature + r.curvature,
            stress: d.stress + r.stress,
        }
    }

    /// The two parts of the pointwise error estimate of [`Self::evaluate_at`] (zero if this
    /// solution has no coarse reference):
    ///
    /// - **discretisation**: the difference to the coarse reference (its own grid, step ×
    ///   [`SolverOptions::coarse_ratio`] and shorter tails; its own `A` when `F` is given; its
    ///   coarser contact rule), so that every error source differs between the two. Outside the
    ///   contact (for `u`, `H''` and `σ`, and for `H` where it is integrated from the slope;
    ///   the surface displacement's `H`, an integral over the whole surface, is smooth in the
    ///   point) it is the largest difference at the point and a quarter of a coarse step either
    ///   side of it in the computational variable `t`: the coarse interpolation error vanishes at
    ///   the coarse nodes, and a point near one of them would show the fine error only by the
    ///   difference of two nearly equal errors (measured: up to 4× short); a quarter step away
    ///   the coarse interpolation error is at least `sin(π/4)` of its amplitude. In the uniform
    ///   far region of a layered grid also `h` and `2h` either side (`envelope_shifts`: there
    ///   the two grids' errors are oscillations of their own grid scales, which beat);
    /// - **round-off**: `256 ε` times the magnitudes of the terms each value is summed from, on
    ///   both grids (as for the scalar estimate).
    pub fn evaluate_error_parts(&self, point: &ProfilePoint) -> ProfileErrorParts {
        let zero = ProfileError {
            height: 0.0,
            slope: 0.0,
            curvature: 0.0,
            stress: 0.0,
        };
        let Some(reference) = &self.reference else {
            return ProfileErrorParts {
                discretisation: zero,
                roundoff: zero,
            };
        };
        let abscissa = |grid: &Grid, p: &ProfilePoint| {
            if p.x < 1.0 {
                Abscissa::Inside {
                    x: p.x,
                    depth: -p.gap,
                }
            } else {
                Abscissa::outside(grid, p.gap)
            }
        };
        let fine_grid = &self.response.grid;
        let coarse_grid = &reference.response.grid;
        let at = abscissa(coarse_grid, point);
        let (r, mr) = reference.evaluate_parts(&at);
        let difference = |p: &ProfilePoint, r: &ProfilePoint| ProfileError {
            height: (p.height - r.height).abs(),
            slope: (p.slope - r.slope).abs(),
            curvature: (p.curvature - r.curvature).abs(),
            stress: (p.stress - r.stress).abs(),
        };
        let mut discretisation = difference(point, &r);
        if let Abscissa::Outside { t, .. } = abscissa(fine_grid, point) {
            // shifted in the fine grid's `t`; both grids are evaluated at the same gap (their
            // maps differ in the step, the reach and, on a layer, the left window's end)
            let sampled_h = self.geometry.surface().is_none();
            for shift in envelope_shifts(fine_grid, coarse_grid, point.gap) {
                let gap = fine_grid.map.tau(t + shift).exp();
                if !(gap > 0.0 && gap <= MAX_GAP) {
                    continue;
                }
                // H by the surface displacement is an integral over the whole surface, smooth
                // in the point (and the dearest part of it): sampled only where it is
                // integrated from the slope (a layer), like u
                let p = self
                    .evaluate_parts_with(&Abscissa::outside(fine_grid, gap), sampled_h)
                    .0;
                let q = reference
                    .evaluate_parts_with(&Abscissa::outside(coarse_grid, gap), sampled_h)
                    .0;
                let d = difference(&p, &q);
                if [d.slope, d.curvature, d.stress]
                    .iter()
                    .any(|v| !v.is_finite())
                {
                    continue;
                }
                let dh = if sampled_h && d.height.is_finite() {
                    d.height
                } else {
                    0.0
                };
                discretisation = ProfileError {
                    height: discretisation.height.max(dh),
                    slope: discretisation.slope.max(d.slope),
                    curvature: discretisation.curvature.max(d.curvature),
                    stress: discretisation.stress.max(d.stress),
                };
            }
        }
        // the round-off floor: 256 ε times the magnitudes of the terms each value is summed
        // from, on both grids
        let own = abscissa(fine_grid, point);
        let (_, m) = self.evaluate_parts(&own);
        let floor = |a: f64, b: f64| 256.0 * f64::EPSILON * (a + b);
        ProfileErrorParts {
            discretisation,
            roundoff: ProfileError {
                height: floor(m.height, mr.height),
                slope: floor(m.slope, mr.slope),
                curvature: floor(m.curvature, mr.curvature),
                stress: floor(m.stress, mr.stress),
            },
        }
    }

    /// The profile at `X ≥ 0` (`X ≠ 1`; the stress is log-singular at the edge). For points
    /// just outside the edge prefer [`Self::evaluate_gap`], which keeps `X − 1` exact.
    pub fn evaluate(&self, x: f64) -> Result<ProfilePoint> {
        if !(x.is_finite() && x >= 0.0 && x != 1.0 && x <= MAX_GAP) {
            return Err(Error::InvalidParameter {
                name: "X (position)",
                value: x,
                range: "0 <= X <= 1e150 and X != 1 (the kernels square X)".into(),
            });
        }
        if x < 1.0 {
            Ok(self.evaluate_at(&Abscissa::inside(x)))
        } else {
            self.evaluate_gap(x - 1.0)
        }
    }

    /// The profile outside the contact at gap `ξ = X − 1 > 0`.
    pub fn evaluate_gap(&self, gap: f64) -> Result<ProfilePoint> {
        if !(gap.is_finite() && gap > 0.0 && gap <= MAX_GAP) {
            return Err(Error::InvalidParameter {
                name: "X - 1 (gap)",
                value: gap,
                range: "> 0 and <= 1e150 (the kernels square X)".into(),
            });
        }
        Ok(self.evaluate_at(&Abscissa::outside(&self.response.grid, gap)))
    }

    /// A default profile of `points` points: a quarter uniformly inside `[0, 1)`, the rest
    /// log-spaced in the gap `X − 1 ∈ [10⁻⁴ min(S,1), 10³ max(S,1)]`.
    pub fn profile(&self, points: usize) -> Vec<ProfilePoint> {
        let inside = (points / 4).max(1).min(points);
        let outside = points - inside;
        let mut out = Vec::with_capacity(points);
        for i in 0..inside {
            let x = i as f64 / inside as f64;
            out.push(self.evaluate_at(&Abscissa::inside(x)));
        }
        let lo = (1e-4 * self.tension.min(1.0)).ln();
        let hi = (1e3 * self.tension.max(1.0)).ln();
        for i in 0..outside {
            let f = if outside > 1 {
                i as f64 / (outside - 1) as f64
            } else {
                0.5
            };
            let gap = (lo + f * (hi - lo)).exp();
            out.push(self.evaluate_at(&Abscissa::outside(&self.response.grid, gap)));
        }
        out
    }

    /// The load read off the far field at `X` (e.g. `2 X u(X)` for the cylinder), for checks.
    pub fn load_from_far_field(&self, x: f64) -> Result<f64> {
        let p = self.evaluate(x)?;
        let load = self.geometry.load_from_far_field(x, p.slope);
        if load.is_nan() {
            return Err(Error::Unsupported(
                "the surface of a layer decays exponentially: it has no far-field load law".into(),
            ));
        }
        Ok(load)
    }
}

/// One row of a sweep over `S`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepRow {
    /// `S`.
    pub tension: f64,
    /// `A`.
    pub adhesion: f64,
    /// `F`.
    pub load: f64,
    /// Error estimate of the computed quantity.
    pub error_estimate: f64,
    /// Indentation `δ`.
    pub indentation: f64,
    /// Estimated absolute error of `δ` ([`Solution::edge_height_error`]).
    pub indentation_error: f64,
    /// Number of unknowns.
    pub unknowns: usize,
}

/// `points` log-spaced values of S from `min` to `max` (inclusive).
pub fn log_space(min: f64, max: f64, points: usize) -> Vec<f64> {
    match points {
        0 => vec![],
        1 => vec![min],
        _ => {
            let (a, b) = (min.ln(), max.ln());
            (0..points)
                .map(|i| {
                    if i == 0 {
                        min
                    } else if i == points - 1 {
                        max
                    } else {
                        (a + (b - a) * i as f64 / (points - 1) as f64).exp()
                    }
                })
                .collect()
        }
    }
}

/// Solves the problem for each S in `tensions` with the fixed `condition` (validated first,
/// so a sweep fails before it starts rather than half-way). `threads > 1` splits the work over
/// scoped threads; the rows and their order do not depend on it. `progress` is called after
/// each point with the number done.
pub fn sweep<G: Geometry>(
    geometry: G,
    tensions: &[f64],
    condition: Condition,
    options: &SolverOptions,
    threads: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<SweepRow>> {
    let problems = tensions
        .iter()
        .map(|&s| Problem::new(geometry, s, condition))
        .collect::<Result<Vec<_>>>()?;
    let done = std::sync::atomic::AtomicUsize::new(0);
    let run = |p: &Problem<G>| -> Result<SweepRow> {
        let sol = solve(p, options)?;
        let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        progress(n);
        Ok(SweepRow {
            tension: sol.tension,
            adhesion: sol.adhesion,
            load: sol.load,
            error_estimate: sol.error_estimate,
            indentation: sol.indentation(),
            indentation_error: sol.edge_height_error(),
            unknowns: sol.unknowns(),
        })
    };
    let threads = threads.clamp(1, problems.len().max(1));
    if threads == 1 {
        return problems.iter().map(run).collect();
    }
    let chunk = problems.len().div_ceil(threads);
    let results: Vec<Result<Vec<SweepRow>>> = std::thread::scope(|scope| {
        let handles: Vec<_> = problems
            .chunks(chunk)
            .map(|c| scope.spawn(|| c.iter().map(run).collect::<Result<Vec<_>>>()))
            .collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err(Error::Numerical("a sweep thread panicked".into())))
            })
            .collect()
    });
    let mut rows = Vec::with_capacity(problems.len());
    for r in results {
        rows.extend(r?);
    }
    Ok(rows)
}

/// The shifts in the computational variable `t` at which [`Solution::evaluate_error_parts`]
/// samples the fine–coarse difference of a point outside the contact, besides the point itself.
///
/// - Everywhere a quarter of a coarse step either side: the coarse interpolation error vanishes
///   at the coarse nodes, and a quarter step away it is at least `sin(π/4)` of its amplitude.
/// - In the uniform region of a layered grid (`X − 1 > ℓ_s`, nodes `h ℓ_s` apart in `X`) also
///   `h` and `2h` either side (`h` the fine step). There the surface has decayed, and what is
///   left of either grid's error is an oscillation of about its own grid scale, periods `2h`
///   and `2rh` in `t` (`r` = [`SolverOptions::coarse_ratio`]). Shifted by `h` or `2h`, the fine
///   one has the magnitude it has at the point, while the coarse one's phase against it moves
///   by `π(1 − 1/r)` per `h` (π/4 at `r = 4/3`): the five samples see the coarse oscillation
///   over half its cycle, and at one of them it does not cancel the fine one. At a single point
///   it can: the difference beats with period `2rh/(r − 1)` (`8h`), and at a node of the beat
///   it is near zero with the fine error at full amplitude. Measured with the quarter steps
///   alone: 42 far-field values of the sliding `T = 0.1` cylinder and 120 of the sliding
///   `T = 1` one outside their estimate and the reference's, up to 6.5× (`tests/error_bars.rs`,
///   `estimates_hold_in_a_layer_s_far_field`); with these shifts 22, up to 1.21×, which
///   [`LAYER_COARSE_MARGIN`] accounts for; with that margin but without these shifts 2 of
///   12 000 values of the bonded incompressible `T = 0.1` cylinder at `S = 0.0215` (a dense
///   scan), which these shifts bring within.
fn envelope_shifts(fine: &Grid, coarse: &Grid, gap: f64) -> Vec<f64> {
    let quarter = 0.25 * coarse.step;
    let mut shifts = vec![-quarter, quarter];
    let linear = fine.map.linear;
    if linear > 0.0 && gap > linear {
        for k in [1.0, 2.0] {
            let d = k * fine.step;
            shifts.extend([-d, d]);
        }
    }
    shifts
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Indenter, Model, Substrate};

    fn same<G: Geometry>(a: &Response<G>, b: &Response<G>) -> bool {
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        bits(&a.particular) == bits(&b.particular)
            && bits(&a.homogeneous) == bits(&b.homogeneous)
            && bits(&a.integration) == bits(&b.integration)
            && a.load(0.7).to_bits() == b.load(0.7).to_bits()
            && a.roundoff(0.7).to_bits() == b.roundoff(0.7).to_bits()
    }

    /// A response from the memo is the response solved anew, bit for bit; a different `S` or
    /// grid is not served from it, and it keeps only the last two.
    #[test]
    fn recent_responses_are_the_new_ones_bit_for_bit() {
        let model = Model {
            indenter: Indenter::Sphere,
            substrate: Substrate::layer(2.0, crate::model::layer::Base::Sliding, 0.3).unwrap(),
        };
        let grid = SolverOptions::for_geometry(&model).grid;
        let fresh = Response::new(model, 0.1, &grid).unwrap();
        let first = Response::recent(model, 0.1, &grid).unwrap();
        let again = Response::recent(model, 0.1, &grid).unwrap();
        assert!(same(&fresh, &first) && same(&fresh, &again));
        let held = |s: f64, g: &GridOptions| {
            let key = recent_key(&model, s, g);
            RECENT.with(|r| r.borrow().iter().any(|(k, _)| *k == key))
        };
        assert!(held(0.1, &grid));
        // another S (one ulp away) and another grid are solved, not served
        let next = f64::from_bits(0.1f64.to_bits() + 1);
        let other = Response::recent(model, next, &grid).unwrap();
        assert!(same(&other, &Response::new(model, next, &grid).unwrap()));
        let coarse = SolverOptions::for_geometry(&model).coarse(&model);
        let c = Response::recent(model, 0.1, &coarse).unwrap();
        assert!(same(&c, &Response::new(model, 0.1, &coarse).unwrap()));
        // the memo holds the last two: 0.1 on the fine grid was pushed out
        assert!(held(0.1, &coarse) && held(next, &grid) && !held(0.1, &grid));
    }
}
