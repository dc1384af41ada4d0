//! Least-squares fit of measured `(load, contact size[, indentation])` to the contact theory:
//! the shear modulus `μ`, the work of adhesion `W` and, unless given, the surface tension `γ`.
//!
//! **Model.** For each measured contact size `ℓ_i` the theory gives the load
//! `f(ℓ_i) = F(S_i, A_i) · 16μℓ_i³/(3R)` (sphere; `πμℓ_i²/R` cylinder) with
//! `S_i = πγ/(2μℓ_i)`, `A_i = (2WR²/(γℓ_i²))^{1/2}` and `F = F_p(S) + A F_h(S)` (the library's
//! linear response), and the indentation `δ(ℓ_i) = (ℓ_i²/R)(δ_p(S_i) + A_i δ_h(S_i))` (sphere;
//! `δ̂` is linear in `A` as well). The residuals are `f(ℓ_i) − P_i` (and `δ(ℓ_i) − δ_i`): the
//! contact size is taken as the controlled variable and the scatter is attributed to the load
//! (and indentation). With both kinds, each kind is weighted by the inverse of its own residual
//! variance (two passes: equal relative weights, then reweighted).
//!
//! **Numerics.** On the half-space `F_p, F_h` (and `δ_p, δ_h`) are universal functions of `S`
//! (on a layer see below): at the default
//! step they are the precomputed tables of [`crate::universal`] (half-decade Chebyshev panels
//! in `ln S`, within ~1e-13 relative of the solver, tested); with another step they are
//! interpolated in `ln S` by Chebyshev series on one-decade panels (16 nodes, built lazily from
//! the solver, relative accuracy ~1e-11 — tested). So each model evaluation is cheap and the
//! Jacobian is analytic. The minimisation is the Levenberg–Marquardt implementation of the
//! `levenberg-marquardt` crate (MINPACK's algorithm) in the parameters `ln μ, ln W, ln γ`,
//! started from the JKR linear fit (`P = μ·16ℓ³/(3R) − (μW)^{1/2}·4(2π)^{1/2}ℓ^{3/2}` for the
//! sphere, eq. 16) and, for a free `γ`, from several `γ`.
//!
//! **Weights.** How the residuals are weighted depends on the scatter model ([`Uncertainty`],
//! [`Scatter`]):
//!
//! * [`Scatter::ErrorBars`] (the default when error bars are given: `load_error`, with
//!   indentations `indentation_error`, optionally `contact_size_error`): the fit minimises
//!   `χ² = Σ eᵢᵀ Cᵢ⁻¹ eᵢ`, `eᵢ = (f(ℓᵢ) − Pᵢ, δ(ℓᵢ) − δᵢ)`. The indentation is a fitted observable
//!   like the load, so its error bar weights its own residual directly. The contact size is the
//!   controlled variable: its error is propagated through the model's local slopes (effective
//!   variance), `Cᵢ = diag(σ_P², σ_δ²) + σ_ℓ² (f', δ')(f', δ')ᵀ` with `f' = df/dℓ`, `δ' = dδ/dℓ`
//!   (the shared `σ_ℓ` correlates the two residuals of a point; `Cᵢ` is whitened by its
//!   Cholesky factor). The slopes depend on the parameters, so the fit is iterated with `Cᵢ` from
//!   the previous estimate until the parameters change by less than 1e-9 (relative).
//! * [`Scatter::Absolute`] (the default without error bars, as before): the same unknown
//!   standard deviation at every point; with indentations each kind is weighted by the inverse
//!   of its own residual variance (two passes: equal relative weights, then reweighted).
//! * [`Scatter::Relative`]: a standard deviation proportional to the model value,
//!   `σᵢ = s max(|f(ℓᵢ)|, 10⁻³ max_j |f(ℓ_j)|)` (the floor [`RELATIVE_SCATTER_FLOOR`] keeps a
//!   point at zero load from an infinite weight; the same for the indentation, with its own `s`);
//!   iteratively reweighted with the model values of the previous estimate (not the data, whose
//!   noise would bias the weights), to the same tolerance.
//!
//! **Errors.** The covariance of the log parameters `ln μ, ln W, ln γ`, from the whitened
//! residuals `r` and Jacobian `J` at the optimum ([`Covariance`]):
//!
//! * [`Covariance::ErrorBars`] (default with error bars): `(JᵀJ)⁻¹`, the error bars taken as the
//!   standard deviations; `χ²/dof` and its tail probability are reported, and a warning is given
//!   when `p < 0.001` or `p > 0.999`.
//! * [`Covariance::Classical`] (default without error bars): `s² (JᵀJ)⁻¹`, `s² = |r|²/(m − p)`:
//!   the scatter model's shape, with its scale from the residuals.
//! * [`Covariance::Hc3`]: the heteroscedasticity-consistent sandwich `B M B`, `B = (JᵀJ)⁻¹`,
//!   `M = Σ_k J_kᵀ J_k r_k²/(1 − h_k)²` with the leverages `h_k = J_k B J_kᵀ` (HC3, MacKinnon &
//!   White 1985), which assumes neither scatter model.
//!
//! The standard error of `μ` is `μ σ_{ln μ}` (and so on), the correlations are those of the log
//! parameters (the same, to first order, as of the parameters). A parameter whose relative
//! standard error exceeds 100 % is reported as not determined by the data
//! ([`FitResult::undetermined`], and a warning); a pair whose correlation exceeds 0.99 in
//! magnitude, as strongly correlated ([`FitResult::strong_correlations`], and a warning: the
//! data determine mainly a combination of the two, the linearised errors of each rest on a
//! nearly flat valley). With the absolute scatter model, a Glejser test (`|residual|` regressed
//! on `|model load|`) warns (p < 0.01) when the scatter grows with the load, i.e. looks
//! relative.
//!
//! **On an elastic layer** ([`FitOptions::layer`]: thickness `t`, base, Poisson ratio; the CLI's
//! `fit --thickness t [--base] [--poisson]`). The dimensionless solution depends on the
//! thickness number `T = t/ℓ` too, and `T_i = t/ℓ_i` is fixed by the data: at each data point
//! the functions `F_p, F_h` (and `δ_p, δ_h`) are still functions of `S` alone, at that point's
//! `T_i`. The table ([`ResponseTable::with_layer`]) holds, per `T_i`, one-decade Chebyshev
//! panels in `ln S` (16 nodes) built lazily from one factorisation of the layered solver's fine
//! grid per node (at the layer's default step: 0.2 on the bonded incompressible layer), so the
//! values and the gradients in `(ln μ, ln W, ln γ)` are as on the half-space. The slopes
//! `df/dℓ`, `dδ/dℓ` at fixed material (the contact-size errors' propagation) change `T` as well:
//! they add `−∂/∂ ln T` of the functions, a central difference of the solver in `ln T` (step
//! 1e-4; two factorisations per point and `S`, cached), computed only when contact-size errors
//! are given. Every data point needs `T_i ∈ [0.01, 1e4]` (an error names the point, its size,
//! `t` and the range). The starts are run on a coarse companion table (step × 2.5, 6 nodes per
//! panel; kept in the table for its next fit), whose best optimum that is a material (`W ≤ 2γ`)
//! the fine table refines (every start on the fine table only if that fails). Measured
//! (`tests/fit_layer.rs`, a 100 µm film under R = 1 mm, μ = 1 kPa, γ = 30 mN/m, W = 1 mJ/m²,
//! 8 contact sizes 35–300 µm, i.e. T = 2.9 … 0.33): noise-free loads of the direct contact give
//! μ, W, γ to ≤ 5e-12 relative (cylinder and sphere, bonded and sliding, γ free and fixed, also
//! with indentations), while the half-space fit of the same data is off by 170–750 % in μ (γ
//! fixed at the truth; γ free it ends at W > 2γ); the propagated slopes equal the direct
//! contact's to 1e-7. A fit costs ~550 factorisations, three quarters of them on the coarse
//! table (the README's bonded sphere, 9 points, γ free: 144 fine and 408 coarse, 2.0–2.2 s;
//! 540–630 with ~80 % coarse on the coarser table before 2026-12-24, when the benchmark
//! `physical_layer/fit/sphere` took 7.9 s on a shared machine).
//!
//! **Coverage** (`tests/fit_coverage.rs`): on seeded synthetic data from the model, the true
//! values lie within ±1σ and ±2σ of the estimates as often as a normal error says, for both
//! geometries, γ free and fixed, absolute and relative scatter, with and without error bars
//! (`docs/physical-units.md` gives the figures).

use crate::error::{Error, Result};
use crate::model::{Indenter, Model};
use crate::physical::{Layer, Material};
use crate::problem::{Condition, Geometry, Problem, TENSION_RANGE};
use crate::solve::{solve, Response, SolverOptions};
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};
use std::collections::HashMap;
use std::f64::consts::PI;

pub(crate) mod statistics;

/// Chebyshev nodes per one-decade panel of the interpolation table.
const PANEL_NODES: usize = 16;

/// Chebyshev nodes per one-decade panel of the coarse table of a layered fit's starts (its
/// interpolants only lead the starts into the basin the fine table refines; with step × 2 and
/// 8 nodes before 2026-12-23: the same optima, now in 0.74× the time of a film's sphere fit).
const COARSE_PANEL_NODES: usize = 6;

/// The step of the coarse table of a layered fit's starts, in units of the fine table's (0.5 at
/// the sphere's and the incompressible bonded layer's 0.2, capped at the largest step; its
/// values are good to ~1e-6 relative, far more than the starts need).
const COARSE_STEP_RATIO: f64 = 2.5;

/// One Chebyshev panel on `[a, b]` in `λ = ln S`: coefficients of several functions.
#[derive(Clone, Debug)]
struct Panel {
    a: f64,
    b: f64,
    /// coefficients, one vector per function
    coefficients: Vec<Vec<f64>>,
}

impl Panel {
    /// The panel of decade `k` (`λ ∈ [k ln 10, (k + 1) ln 10]`) of `nf` functions, from their
    /// values `direct(S)` at `n` Chebyshev points (first kind; `S` clamped to the solver's
    /// range).
    fn build(
        k: i32,
        n: usize,
        nf: usize,
        direct: &mut dyn FnMut(f64) -> Result<Vec<f64>>,
    ) -> Result<Panel> {
        let ln10 = std::f64::consts::LN_10;
        let (a, b) = (k as f64 * ln10, (k + 1) as f64 * ln10);
        let nodes = (0..n)
            .map(|i| {
                let x = (PI * (i as f64 + 0.5) / n as f64).cos();
                let lam = 0.5 * (a + b) + 0.5 * (b - a) * x;
                direct(lam.exp().clamp(TENSION_RANGE.0, TENSION_RANGE.1))
            })
            .collect::<Result<Vec<_>>>()?;
        let coefficients = (0..nf)
            .map(|j| {
                let f: Vec<f64> = nodes.iter().map(|v| v[j]).collect();
                crate::numerics::roots::chebyshev_coefficients(&f)
            })
            .collect();
        Ok(Panel { a, b, coefficients })
    }

    /// Value and `d/dλ` of function `j` at `λ`.
    fn eval(&self, j: usize, lam: f64) -> (f64, f64) {
        crate::numerics::roots::chebyshev_value_and_slope(
            &self.coefficients[j],
            self.a,
            self.b,
            lam,
        )
    }
}

/// The universal response functions of one geometry, interpolated in `ln S`:
/// `F_p, F_h` and, with indentation, `δ_p, δ_h` (module docs).
#[derive(Clone, Debug)]
pub struct ResponseTable {
    indenter: Indenter,
    indentation: bool,
    options: SolverOptions,
    panels: HashMap<i32, Panel>,
    /// At the default step: the precomputed tables of [`crate::universal`] (no panel is built).
    universal: Option<crate::universal::Table>,
    /// On a layer: the layer (then every value depends on `T = t/ℓ` too).
    layer: Option<Layer>,
    /// On a layer: the panels of each thickness number `T` (its bits) and decade.
    layer_panels: HashMap<(u64, i32), Panel>,
    /// On a layer: `∂/∂ ln T` of `[F_p, F_h, (δ_p, δ_h)]` at `(S, T)` (their bits), by central
    /// differences (for the slopes `df/dℓ`, `dδ/dℓ`).
    thickness_slopes: HashMap<(u64, u64), Vec<f64>>,
    /// Solver factorisations made so far (one per panel node, two per thickness slope).
    solves: usize,
    /// Chebyshev nodes per panel on a layer ([`PANEL_NODES`]; fewer on the coarse table of a
    /// layered fit's starts).
    nodes: usize,
    /// On a layer: the coarse companion table of the starts, kept with its panels between the
    /// fits of one table ([`fit_in`]).
    coarse: Option<Box<ResponseTable>>,
}

impl ResponseTable {
    /// An empty table (panels are built on demand).
    pub fn new(indenter: Indenter, indentation: bool, step: Option<f64>) -> ResponseTable {
        let options = match step {
            Some(h) => SolverOptions::with_step(h),
            None => SolverOptions::for_geometry(&Model::half_space(indenter)),
        };
        ResponseTable {
            universal: step
                .is_none()
                .then(|| crate::universal::half_space(indenter))
                .flatten(),
            ..ResponseTable::empty(indenter, indentation, options, None, PANEL_NODES)
        }
    }

    /// A table without panels and without the precomputed half-space functions.
    fn empty(
        indenter: Indenter,
        indentation: bool,
        options: SolverOptions,
        layer: Option<Layer>,
        nodes: usize,
    ) -> ResponseTable {
        ResponseTable {
            indenter,
            indentation,
            options,
            panels: HashMap::new(),
            universal: None,
            layer,
            layer_panels: HashMap::new(),
            thickness_slopes: HashMap::new(),
            solves: 0,
            nodes,
            coarse: None,
        }
    }

    /// An empty table of the indenter on a layer (`None`: the half-space, as [`Self::new`]).
    /// On a layer the functions depend on the thickness number `T = t/ℓ` too: the table holds,
    /// for each `T` asked for (a data point's), one-decade Chebyshev panels in `ln S` built
    /// lazily from the solver at the layer's default step (0.2 on the bonded incompressible
    /// layer, else the geometry's; `step` overrides it). Values are asked for with
    /// [`Self::eval_at`]. Errors: a thickness that is not finite and `> 0`, a Poisson ratio
    /// outside `[0, 0.49]` or 0.5, or a step outside [`crate::solve::STEP_RANGE`].
    pub fn with_layer(
        indenter: Indenter,
        indentation: bool,
        step: Option<f64>,
        layer: Option<Layer>,
    ) -> Result<ResponseTable> {
        let Some(layer) = layer else {
            return Ok(ResponseTable::new(indenter, indentation, step));
        };
        layer.validate()?;
        crate::physical::check_step(step)?;
        // the layer's default step depends on ν and the base, not on T
        let model = Model {
            indenter,
            substrate: layer.substrate_at(layer.thickness),
        };
        let options = SolverOptions::with_step(step.unwrap_or_else(|| model.default_step()));
        Ok(ResponseTable::empty(
            indenter,
            indentation,
            options,
            Some(layer),
            PANEL_NODES,
        ))
    }

    /// The coarse companion of a layer's table, for the search of the starts of a fit: step
    /// × [`COARSE_STEP_RATIO`] (at most the largest step) and [`COARSE_PANEL_NODES`] nodes per
    /// panel (coarser, about 1/8 of the cost: enough to find the basin of the optimum, which the
    /// fine table then refines).
    fn coarse(&self) -> ResponseTable {
        let step = (COARSE_STEP_RATIO * self.options.grid.step).min(crate::solve::STEP_RANGE.1);
        ResponseTable::empty(
            self.indenter,
            self.indentation,
            SolverOptions::with_step(step),
            self.layer,
            COARSE_PANEL_NODES,
        )
    }

    /// The layer of the table (`None`: the half-space).
    pub fn layer(&self) -> Option<Layer> {
        self.layer
    }

    /// The solver factorisations the table has made so far (0 for the precomputed half-space
    /// table): the cost of a fit on a layer.
    pub fn solves(&self) -> usize {
        self.solves
    }

    /// The indenter whose response the table holds.
    pub fn indenter(&self) -> Indenter {
        self.indenter
    }

    /// Whether the table holds the indentation functions `δ_p, δ_h` too.
    pub fn has_indentation(&self) -> bool {
        self.indentation
    }

    fn functions(&self) -> usize {
        if self.indentation {
            4
        } else {
            2
        }
    }

    /// `[F_p, F_h, (δ_p, δ_h)]` at `S` on the layer at thickness number `T`, from one
    /// factorisation of the solver's fine grid.
    fn direct_on_layer(&mut self, s: f64, t: f64) -> Result<Vec<f64>> {
        let layer = self.layer.expect("a layer table");
        let g = Model {
            indenter: self.indenter,
            substrate: crate::model::Substrate::Layer {
                thickness: t,
                base: layer.base,
                poisson: layer.poisson,
            },
        };
        self.solves += 1;
        if !self.indentation {
            let r = Response::new(g, s, &self.options.grid)?;
            return Ok(vec![r.nonadhesive_load(), r.load_per_adhesion()]);
        }
        let v = crate::solve::universal_sample(g, s, &self.options, false)?;
        Ok(v[..4].to_vec())
    }

    /// `[F_p, F_h, δ_p, δ_h]` at `S` from the solver.
    fn direct(&self, s: f64) -> Result<Vec<f64>> {
        let (g, o) = (Model::half_space(self.indenter), &self.options);
        if !self.indentation {
            let r = Response::new(g, s, &o.grid)?;
            return Ok(vec![r.nonadhesive_load(), r.load_per_adhesion()]);
        }
        let p0 = solve(&Problem::new(g, s, Condition::Adhesion(0.0))?, o)?;
        let p1 = solve(&Problem::new(g, s, Condition::Adhesion(1.0))?, o)?;
        Ok(vec![
            p0.load,
            p1.load - p0.load,
            p0.indentation(),
            p1.indentation() - p0.indentation(),
        ])
    }

    fn panel(&mut self, k: i32) -> Result<&Panel> {
        if !self.panels.contains_key(&k) {
            let nf = self.functions();
            let panel = Panel::build(k, PANEL_NODES, nf, &mut |s| self.direct(s))?;
            self.panels.insert(k, panel);
        }
        Ok(&self.panels[&k])
    }

    /// Values and `d/d ln S` of `[F_p, F_h, (δ_p, δ_h)]` at `S ∈ [1e-6, 1e6]`.
    pub fn eval(&mut self, s: f64) -> Result<Vec<(f64, f64)>> {
        check_tension(s)?;
        let nf = self.functions();
        if let Some(table) = &self.universal {
            let v = table.at(s)?;
            return Ok((0..nf).map(|j| (v.fine[j], v.fine_slope[j])).collect());
        }
        if self.layer.is_some() {
            return Err(Error::InvalidParameter {
                name: "contact size (of a layer's response table)",
                value: f64::NAN,
                range: "given: on a layer the functions depend on T = t/l too (eval_at)".into(),
            });
        }
        let lam = s.ln();
        let k = ((lam / std::f64::consts::LN_10).floor() as i32).clamp(-6, 5);
        let p = self.panel(k)?;
        Ok((0..nf).map(|j| p.eval(j, lam)).collect())
    }

    /// The thickness number `T = t/ℓ` of contact size `ℓ` on the table's layer (`None` on the
    /// half-space), checked against [`crate::model::cylinder_layer::THICKNESS_RANGE`].
    pub fn thickness_number(&self, contact_size: f64) -> Result<Option<f64>> {
        let Some(layer) = self.layer else {
            return Ok(None);
        };
        match layer.substrate_at(contact_size) {
            crate::model::Substrate::Layer { thickness, .. } => {
                let (lo, hi) = crate::model::cylinder_layer::THICKNESS_RANGE;
                if thickness.is_finite() && (lo..=hi).contains(&thickness) {
                    Ok(Some(thickness))
                } else {
                    Err(thickness_error(None, contact_size, &layer))
                }
            }
            crate::model::Substrate::HalfSpace => Ok(None),
        }
    }

    /// Values and `d/d ln S` (at fixed `T`) of `[F_p, F_h, (δ_p, δ_h)]` at `S ∈ [1e-6, 1e6]`
    /// and contact size `ℓ` (m): on the half-space as [`Self::eval`] (`ℓ` is not used), on a
    /// layer at `T = t/ℓ` (which must be in `[0.01, 1e4]`).
    pub fn eval_at(&mut self, s: f64, contact_size: f64) -> Result<Vec<(f64, f64)>> {
        let Some(t) = self.thickness_number(contact_size)? else {
            return self.eval(s);
        };
        check_tension(s)?;
        let nf = self.functions();
        let lam = s.ln();
        let k = ((lam / std::f64::consts::LN_10).floor() as i32).clamp(-6, 5);
        let key = (t.to_bits(), k);
        if !self.layer_panels.contains_key(&key) {
            let n = self.nodes;
            let panel = Panel::build(k, n, nf, &mut |s| self.direct_on_layer(s, t))?;
            self.layer_panels.insert(key, panel);
        }
        let p = &self.layer_panels[&key];
        Ok((0..nf).map(|j| p.eval(j, lam)).collect())
    }

    /// On a layer: `∂/∂ ln T` at fixed `S` of `[F_p, F_h, (δ_p, δ_h)]` at `S` and `T = t/ℓ`, by
    /// a central difference of the solver in `ln T` (step 1e-4, one-sided at the ends of the
    /// range; two factorisations, cached); `None` on the half-space.
    fn thickness_slope(&mut self, s: f64, contact_size: f64) -> Result<Option<Vec<f64>>> {
        let Some(t) = self.thickness_number(contact_size)? else {
            return Ok(None);
        };
        let key = (s.to_bits(), t.to_bits());
        if let Some(v) = self.thickness_slopes.get(&key) {
            return Ok(Some(v.clone()));
        }
        let (lo, hi) = crate::model::cylinder_layer::THICKNESS_RANGE;
        let eta: f64 = 1e-4;
        let (t_minus, t_plus) = ((t * (-eta).exp()).max(lo), (t * eta.exp()).min(hi));
        let plus = self.direct_on_layer(s, t_plus)?;
        let minus = self.direct_on_layer(s, t_minus)?;
        let d = (t_plus / t_minus).ln();
        let v: Vec<f64> = plus.iter().zip(&minus).map(|(p, m)| (p - m) / d).collect();
        self.thickness_slopes.insert(key, v.clone());
        Ok(Some(v))
    }
}

/// The error of a contact size whose thickness number `T = t/ℓ` is outside the solver's range
/// (data point `i`, 0-based, when known).
fn thickness_error(i: Option<usize>, contact_size: f64, layer: &Layer) -> Error {
    let (lo, hi) = crate::model::cylinder_layer::THICKNESS_RANGE;
    let f = crate::format::number;
    Error::InvalidParameter {
        name: "contact_size (data, m)",
        value: contact_size,
        range: format!(
            "in [t/{}, t/{}] = [{}, {}] m on this layer ({}T = t/l = {} with the layer \
             thickness t = {} m, outside the solver's range [{}, {}])",
            f(hi),
            f(lo),
            f(layer.thickness / hi),
            f(layer.thickness / lo),
            i.map_or(String::new(), |i| format!("data point {}: ", i + 1)),
            f(layer.thickness / contact_size),
            f(layer.thickness),
            f(lo),
            f(hi)
        ),
    }
}

/// `S` must be finite and in [`TENSION_RANGE`] (the tables' and the solver's range).
fn check_tension(s: f64) -> Result<()> {
    if s.is_finite() && (TENSION_RANGE.0..=TENSION_RANGE.1).contains(&s) {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name: "S (surface tension number)",
            value: s,
            range: "finite and in [1e-6, 1e6]".into(),
        })
    }
}

/// Measured data: load `P_i` (N or N/m), contact size `ℓ_i` (m), optionally indentation `δ_i`.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct FitData {
    /// Loads.
    pub load: Vec<f64>,
    /// Contact sizes.
    pub contact_size: Vec<f64>,
    /// Indentations (sphere only), if measured.
    pub indentation: Option<Vec<f64>>,
}

/// Optional error bars (standard deviations) of measured data: drawn by `elastocap fit --plot`,
/// and, given to [`fit_with`] in an [`Uncertainty`], the weights of the fit (module docs).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FitErrorBars {
    /// Column `load_error` (N or N/m).
    pub load: Option<Vec<f64>>,
    /// Column `indentation_error` (m).
    pub indentation: Option<Vec<f64>>,
    /// Column `contact_size_error` (m), propagated through the model's slopes.
    pub contact_size: Option<Vec<f64>>,
}

impl FitErrorBars {
    /// Whether no error bars are given.
    pub fn is_empty(&self) -> bool {
        self.load.is_none() && self.indentation.is_none() && self.contact_size.is_none()
    }

    /// The names of the columns given, e.g. `["load_error", "contact_size_error"]`.
    pub fn columns(&self) -> Vec<&'static str> {
        let mut c = Vec::new();
        if self.load.is_some() {
            c.push("load_error");
        }
        if self.indentation.is_some() {
            c.push("indentation_error");
        }
        if self.contact_size.is_some() {
            c.push("contact_size_error");
        }
        c
    }
}

/// Reads measured data from a table ([`crate::physical::table`]: CSV, also tab- or
/// semicolon-separated, `#` comments): a header with `load`, `contact_size` (`> 0`) and
/// optionally `indentation`, and the optional error-bar columns `load_error`,
/// `contact_size_error` and `indentation_error` (`>= 0`; `indentation_error` only with
/// `indentation`, else ignored); other columns are ignored. `name` names the source in the errors
/// ([`Error::InvalidData`], with line and column). A header without rows gives empty data.
///
/// The error bars are read as they may be drawn (`>= 0`); to weight a fit by them, read with
/// [`read_weighted_fit_data`], which checks them for that.
pub fn read_fit_data(text: &str, name: &str) -> Result<(FitData, FitErrorBars)> {
    read_table(text, name, false)
}

/// [`read_fit_data`] for a fit weighted by the error bars ([`Scatter::ErrorBars`]) if the
/// table has any: `load_error` and `indentation_error` must be `> 0` (a zero error bar would be
/// an infinite weight), `contact_size_error >= 0`; a header with any of them must have
/// `load_error`, and with `indentation` also `indentation_error` (each fitted column needs its
/// error bars). Errors name the line and the column. A table without error columns reads as
/// with [`read_fit_data`].
pub fn read_weighted_fit_data(text: &str, name: &str) -> Result<(FitData, FitErrorBars)> {
    read_table(text, name, true)
}

fn read_table(text: &str, name: &str, weighted: bool) -> Result<(FitData, FitErrorBars)> {
    use crate::physical::table::{Column, DataTable, Delimiter};
    let table = DataTable::parse(text, name, Delimiter::Auto)?;
    const HINT: &str = "the error bars weight the fit: each is a standard deviation > 0 \
                        (or fit without them, with a scatter model: --scatter absolute|relative)";
    let bar = |c: Column<'static>| {
        if weighted {
            c.positive().with_hint(HINT)
        } else {
            c.non_negative()
        }
    };
    let with_d = table.column_index("indentation")?.is_some();
    let mut columns = vec![
        Column::required("load"),
        Column::required("contact_size").positive(),
        Column::optional("indentation"),
        bar(Column::optional("load_error")),
        if weighted {
            Column::optional("contact_size_error")
                .non_negative()
                .with_hint("a standard deviation >= 0, propagated through the slopes")
        } else {
            Column::optional("contact_size_error").non_negative()
        },
    ];
    if with_d {
        columns.push(bar(Column::optional("indentation_error")));
    }
    let present = |c: &str| table.column_index(c).map(|i| i.is_some());
    let any = present("load_error")?
        || present("contact_size_error")?
        || (with_d && present("indentation_error")?);
    if weighted && any {
        let missing: Vec<&str> = [("load_error", true), ("indentation_error", with_d)]
            .into_iter()
            .filter(|(_, needed)| *needed)
            .map(|(c, _)| Ok((c, present(c)?)))
            .collect::<Result<Vec<_>>>()?
            .into_iter()
            .filter(|(_, p)| !p)
            .map(|(c, _)| c)
            .collect();
        if !missing.is_empty() {
            let given: Vec<&str> = ["load_error", "contact_size_error", "indentation_error"]
                .into_iter()
                .filter(|c| present(c).unwrap_or(false))
                .collect();
            return Err(table.error(
                Some(table.header_line()),
                None,
                format!(
                    "missing column {} in the header: a fit weighted by error bars ({} given) \
                     needs the error bars of every fitted column (load_error{}); or fit without \
                     them, with a scatter model (--scatter absolute|relative)",
                    missing.join(", "),
                    given.join(", "),
                    if with_d { ", indentation_error" } else { "" }
                ),
            ));
        }
    }
    let mut values = table.columns(&columns)?.into_iter();
    let mut next = || values.next().flatten();
    let load = next().unwrap_or_default();
    let contact_size = next().unwrap_or_default();
    let indentation = next();
    let load_error = next();
    let contact_size_error = next();
    let bars = FitErrorBars {
        load: load_error,
        indentation: next(),
        contact_size: contact_size_error,
    };
    Ok((
        FitData {
            load,
            contact_size,
            indentation,
        },
        bars,
    ))
}

/// Options of [`fit`].
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct FitOptions {
    /// Fixed surface tension `γ` (N/m); `None` fits it too.
    pub surface_tension: Option<f64>,
    /// Sinc step of the solver (default: the geometry's; on a layer the layer's, 0.2 on the
    /// bonded incompressible one).
    pub step: Option<f64>,
    /// An elastic layer on a rigid base instead of the half-space (cylinder and sphere): every
    /// data point's thickness number `T = t/ℓ_i` must be in `[0.01, 1e4]` (module docs).
    pub layer: Option<Layer>,
}

/// The floor of the relative scatter model, relative to the largest model value of its kind
/// (module docs).
pub const RELATIVE_SCATTER_FLOOR: f64 = 1e-3;

/// A relative standard error above which a parameter is reported as not determined.
pub const UNDETERMINED_RELATIVE_ERROR: f64 = 1.0;

/// A correlation magnitude above which two parameters are reported as not separately
/// determined.
pub const UNDETERMINED_CORRELATION: f64 = 0.99;

/// The χ² tail probability below which (or above one minus which) a fit with error bars warns.
pub const CHI2_WARNING_PROBABILITY: f64 = 1e-3;

/// The p-value of the Glejser test below which an absolute-scatter fit warns of a scatter that
/// grows with the load.
pub const HETEROSCEDASTICITY_WARNING_PROBABILITY: f64 = 0.01;

/// The scatter model of the data: what the weights of the fit assume (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Scatter {
    /// The same (unknown) standard deviation at every point, per kind: unweighted least squares.
    #[default]
    Absolute,
    /// A standard deviation proportional to the model value (with a floor).
    Relative,
    /// The standard deviations given as error bars ([`FitErrorBars`]).
    ErrorBars,
}

impl Scatter {
    /// Every scatter model.
    pub const ALL: [Scatter; 3] = [Scatter::Absolute, Scatter::Relative, Scatter::ErrorBars];

    /// `"absolute"`, `"relative"` or `"error_bars"` (the JSON key `scatter`).
    pub fn name(self) -> &'static str {
        match self {
            Scatter::Absolute => "absolute",
            Scatter::Relative => "relative",
            Scatter::ErrorBars => "error_bars",
        }
    }

    /// The model in words.
    pub fn description(self) -> &'static str {
        match self {
            Scatter::Absolute => "the same standard deviation at every point (unweighted)",
            Scatter::Relative => {
                "a standard deviation proportional to the model value, s max(|f|, 1e-3 max|f|)"
            }
            Scatter::ErrorBars => "the error bars of the data (chi-square fit)",
        }
    }
}

impl std::str::FromStr for Scatter {
    type Err = Error;

    /// `"absolute"`, `"relative"` or `"error_bars"` (case-insensitive, `-` for `_`).
    fn from_str(s: &str) -> Result<Scatter> {
        let t = s.trim().replace('-', "_");
        Scatter::ALL
            .into_iter()
            .find(|c| c.name().eq_ignore_ascii_case(&t))
            .ok_or_else(|| Error::InvalidName {
                name: "scatter",
                value: s.to_string(),
                expected: "absolute, relative (error_bars: with error bars)".into(),
            })
    }
}

/// How the covariance of the estimates is computed (module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Covariance {
    /// `s² (JᵀJ)⁻¹` of the weighted problem, `s² = χ²/(m − p)`.
    Classical,
    /// The HC3 heteroscedasticity-consistent sandwich.
    Hc3,
    /// `(JᵀJ)⁻¹`: the error bars taken as the standard deviations (only with error bars).
    ErrorBars,
}

impl Covariance {
    /// Every method.
    pub const ALL: [Covariance; 3] = [
        Covariance::Classical,
        Covariance::Hc3,
        Covariance::ErrorBars,
    ];

    /// `"classical"`, `"hc3"` or `"error_bars"` (the JSON key `covariance`).
    pub fn name(self) -> &'static str {
        match self {
            Covariance::Classical => "classical",
            Covariance::Hc3 => "hc3",
            Covariance::ErrorBars => "error_bars",
        }
    }

    /// The method in words.
    pub fn description(self) -> &'static str {
        match self {
            Covariance::Classical => "s^2 (J^T W J)^-1, s^2 = chi^2/(m - p)",
            Covariance::Hc3 => {
                "HC3 sandwich (J^T W J)^-1 (sum_k J_k^T J_k r_k^2/(1 - h_k)^2) (J^T W J)^-1"
            }
            Covariance::ErrorBars => "(J^T W J)^-1, the error bars as standard deviations",
        }
    }

    /// The default of a scatter model: [`Covariance::ErrorBars`] with error bars, else
    /// [`Covariance::Classical`].
    pub fn default_for(scatter: Scatter) -> Covariance {
        match scatter {
            Scatter::ErrorBars => Covariance::ErrorBars,
            Scatter::Absolute | Scatter::Relative => Covariance::Classical,
        }
    }
}

impl std::str::FromStr for Covariance {
    type Err = Error;

    /// `"classical"`, `"hc3"` or `"error_bars"` (case-insensitive, `-` for `_`).
    fn from_str(s: &str) -> Result<Covariance> {
        let t = s.trim().replace('-', "_");
        Covariance::ALL
            .into_iter()
            .find(|c| c.name().eq_ignore_ascii_case(&t))
            .ok_or_else(|| Error::InvalidName {
                name: "covariance",
                value: s.to_string(),
                expected: "classical, hc3, error_bars".into(),
            })
    }
}

/// The uncertainty model of a fit ([`fit_with`]): error bars, or a scatter model, and the
/// covariance method. The default is the absolute scatter model with the classical covariance
/// (the behaviour of [`fit`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Uncertainty {
    /// Error bars of the data; when any is given the fit is weighted by them
    /// ([`Scatter::ErrorBars`]): then `load` is required, and with indentations `indentation`.
    pub errors: FitErrorBars,
    /// The scatter model without error bars (`None`: [`Scatter::ErrorBars`] with error bars,
    /// else [`Scatter::Absolute`]). Giving [`Scatter::Absolute`] or [`Scatter::Relative`]
    /// together with error bars is an error.
    pub scatter: Option<Scatter>,
    /// The covariance method (`None`: [`Covariance::default_for`] the scatter model).
    pub covariance: Option<Covariance>,
}

impl Uncertainty {
    /// The scatter model and the covariance method used (errors: a scatter model with error
    /// bars, error bars without `load_error`, [`Covariance::ErrorBars`] without error bars).
    pub fn resolve(&self) -> Result<(Scatter, Covariance)> {
        let bars = !self.errors.is_empty();
        let invalid = |message: String| Error::InvalidData {
            source_name: "fit options".into(),
            line: None,
            column: None,
            message,
        };
        let scatter = match (self.scatter, bars) {
            (None, true) | (Some(Scatter::ErrorBars), true) => Scatter::ErrorBars,
            (None, false) => Scatter::Absolute,
            (Some(Scatter::ErrorBars), false) => {
                return Err(invalid(
                    "scatter error_bars needs error bars (load_error)".into(),
                ))
            }
            (Some(s), true) => {
                return Err(invalid(format!(
                    "scatter {} and error bars ({}) were both given: the error bars define the \
                     scatter; give one of them",
                    s.name(),
                    self.errors.columns().join(", ")
                )))
            }
            (Some(s), false) => s,
        };
        let covariance = self
            .covariance
            .unwrap_or_else(|| Covariance::default_for(scatter));
        if covariance == Covariance::ErrorBars && scatter != Scatter::ErrorBars {
            return Err(invalid(
                "covariance error_bars needs error bars (load_error); without them: classical \
                 or hc3"
                    .into(),
            ));
        }
        Ok((scatter, covariance))
    }
}

/// One fitted parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// The name, e.g. `"shear_modulus"`.
    pub name: &'static str,
    /// The estimate.
    pub value: f64,
    /// Its standard error.
    pub standard_error: f64,
}

/// The result of [`fit`].
#[derive(Clone, Debug, PartialEq)]
pub struct FitResult {
    /// The fitted material (with the given γ when it was fixed).
    pub material: Material,
    /// The fitted parameters in the order `shear_modulus, work_of_adhesion[, surface_tension]`.
    pub parameters: Vec<Estimate>,
    /// Correlation matrix of the parameters (same order).
    pub correlation: Vec<Vec<f64>>,
    /// Residuals of the load, `f(ℓ_i) − P_i`.
    pub load_residuals: Vec<f64>,
    /// Residuals of the indentation, `δ(ℓ_i) − δ_i`, if measured.
    pub indentation_residuals: Option<Vec<f64>>,
    /// Root-mean-square load residual.
    pub load_rms: f64,
    /// Root-mean-square indentation residual.
    pub indentation_rms: Option<f64>,
    /// Model loads at the measured sizes.
    pub model_load: Vec<f64>,
    /// Model indentations at the measured sizes.
    pub model_indentation: Option<Vec<f64>>,
    /// Residual evaluations of the optimiser.
    pub evaluations: usize,
    /// Warnings (e.g. a poorly determined parameter, the small-slope limit). A best fit with
    /// `W > 2γ` is an error, not a result.
    pub warnings: Vec<String>,
    /// The scatter model of the weights.
    pub scatter: Scatter,
    /// The covariance method of the standard errors and correlations.
    pub covariance: Covariance,
    /// The error-bar columns that weighted the fit (empty without error bars).
    pub error_columns: Vec<&'static str>,
    /// Degrees of freedom `m − p` (residuals minus parameters).
    pub dof: usize,
    /// With error bars: `χ² = Σ eᵢᵀ Cᵢ⁻¹ eᵢ` at the optimum.
    pub chi2: Option<f64>,
    /// With error bars: the probability of a χ² at least this large, `Q(dof/2, χ²/2)`.
    pub chi2_p_value: Option<f64>,
    /// Without error bars: the estimated scale `s` of the load scatter (N or N/m for the absolute
    /// model, a fraction of the load for the relative one), from the residuals (`m − p`).
    pub load_scatter: Option<f64>,
    /// The same for the indentation (m, or a fraction), if measured.
    pub indentation_scatter: Option<f64>,
    /// The standard deviation of each load residual that the fit assumed: the (effective) error
    /// bar, `s`, or `s max(|f|, floor)`.
    pub load_sigma: Vec<f64>,
    /// The same for the indentations, if measured.
    pub indentation_sigma: Option<Vec<f64>>,
    /// The parameters the data do not determine: a relative standard error above 100 % (each
    /// with a warning).
    pub undetermined: Vec<&'static str>,
    /// The pairs of parameters whose correlation exceeds 0.99 in magnitude (the data determine
    /// mainly a combination of the two; each pair with a warning), with the correlation.
    pub strong_correlations: Vec<(&'static str, &'static str, f64)>,
    /// The absolute scatter model: the p-value of Glejser's test of a load scatter that grows
    /// with the model load (small: the scatter looks relative).
    pub heteroscedasticity_p_value: Option<f64>,
    /// Reweighting passes (relative scatter, or error bars of the contact size).
    pub reweightings: usize,
    /// The substrate of the model: the half-space, or the layer (thickness in m).
    pub substrate: crate::model::Substrate,
    /// Solver factorisations of the fit (0 on the half-space at the default step, whose
    /// functions are precomputed; on a layer, 16 per panel of 16 nodes and two per slope of
    /// the thickness; with the coarse ones of [`Self::coarse_solves`]).
    pub solves: usize,
    /// Of [`Self::solves`], those of the coarse table on which a layered fit runs its starts
    /// (step × 2.5, 6 nodes per panel: each about 6× cheaper).
    pub coarse_solves: usize,
}

/// The least-squares problem for the crate's optimiser: residuals whitened per point.
struct Problem3<'a> {
    indenter: Indenter,
    radius: f64,
    data: &'a FitData,
    fixed_gamma: Option<f64>,
    table: &'a mut ResponseTable,
    whitening: Whitening,
    params: DVector<f64>,
    residuals: Option<DVector<f64>>,
    jacobian: Option<DMatrix<f64>>,
    failure: Option<Error>,
}

/// Per point `[a, b, c]`: the whitened residuals are `a e_P` (load) and `b e_P + c e_δ`
/// (indentation), `[[a, 0], [b, c]] = L⁻¹` of the residuals' covariance `L Lᵀ`.
type Whitening = Vec<[f64; 3]>;

/// The same weights `wl` (load) and `wd` (indentation) at every point.
fn uniform(n: usize, wl: f64, wd: f64) -> Whitening {
    vec![[wl, 0.0, wd]; n]
}

/// Model values and their derivatives with respect to `(ln μ, ln W, ln γ)` at one size (also
/// the force–indentation fit's, [`crate::physical::fit_force`]).
pub(crate) struct ModelPoint {
    /// `f(ℓ)`
    pub(crate) load: f64,
    /// `∂f/∂(ln μ, ln W, ln γ)` at fixed `ℓ`
    pub(crate) load_grad: [f64; 3],
    /// `df/dℓ`
    pub(crate) load_slope: f64,
    /// `δ(ℓ)` (sphere, with the indentation functions; else 0)
    pub(crate) indentation: f64,
    /// `∂δ/∂(ln μ, ln W, ln γ)` at fixed `ℓ`
    pub(crate) indentation_grad: [f64; 3],
    /// `dδ/dℓ`
    pub(crate) indentation_slope: f64,
}

/// [`ModelPoint`] of material `(μ, W, γ)` at contact size `l`, from the table, with the slopes
/// `df/dℓ`, `dδ/dℓ` ([`model_point_at`]).
pub(crate) fn model_point(
    table: &mut ResponseTable,
    indenter: Indenter,
    radius: f64,
    mat: (f64, f64, f64),
    l: f64,
) -> Result<ModelPoint> {
    model_point_at(table, indenter, radius, mat, l, true)
}

/// [`ModelPoint`] of material `(μ, W, γ)` at contact size `l`, from the table. The values and
/// the gradients in the material are at fixed `ℓ`: on a layer `T = t/ℓ` is fixed with it. The
/// slopes `d/dℓ` at fixed material change `S`, `A` and, on a layer, `T` too: there they need
/// `∂/∂ ln T` of the functions (two more factorisations per point and `S`, cached), computed only
/// with `slopes` (otherwise the slopes are NaN on a layer; on the half-space they cost nothing
/// and are always given).
pub(crate) fn model_point_at(
    table: &mut ResponseTable,
    indenter: Indenter,
    radius: f64,
    (mu, w, gamma): (f64, f64, f64),
    l: f64,
    slopes: bool,
) -> Result<ModelPoint> {
    let s = PI * gamma / (2.0 * mu * l);
    let a = radius * (2.0 * w / gamma).sqrt() / l;
    let v = table.eval_at(s, l)?;
    // on a layer, ∂/∂ ln T at fixed S (d ln T/d ln ℓ = −1)
    let dt = match (table.layer.is_some(), slopes) {
        (false, _) => None,
        (true, true) => table.thickness_slope(s, l)?,
        (true, false) => Some(vec![f64::NAN; v.len()]),
    };
    let ((fp, dfp), (fh, dfh)) = (v[0], v[1]);
    let (scale, power) = match indenter {
        Indenter::Sphere => (16.0 * mu * l.powi(3) / (3.0 * radius), 3.0),
        Indenter::Cylinder => (PI * mu * l * l / radius, 2.0),
    };
    let f = fp + a * fh;
    let df_dlam = dfp + a * dfh;
    // ∂ ln S: −1 (ln μ), 0 (ln W), +1 (ln γ); ∂ ln A: 0, 1/2, −1/2; scale ∝ μ
    let load = scale * f;
    let load_grad = [
        load - scale * df_dlam,
        scale * 0.5 * a * fh,
        scale * (df_dlam - 0.5 * a * fh),
    ];
    // ∂ ln ℓ: scale ∝ ℓ^power, ln S and ln A both −1 (and ln T −1 on a layer)
    let mut load_slope = (power * load - scale * (df_dlam + a * fh)) / l;
    if let Some(dt) = &dt {
        load_slope -= scale * (dt[0] + a * dt[1]) / l;
    }
    let (indentation, indentation_grad, indentation_slope) = if v.len() > 2 {
        let ((dp, ddp), (dh, ddh)) = (v[2], v[3]);
        let unit = l * l / radius;
        let d = dp + a * dh;
        let dd = ddp + a * ddh;
        let mut slope = (2.0 * unit * d - unit * (dd + a * dh)) / l;
        if let Some(dt) = &dt {
            slope -= unit * (dt[2] + a * dt[3]) / l;
        }
        (
            unit * d,
            [-unit * dd, unit * 0.5 * a * dh, unit * (dd - 0.5 * a * dh)],
            slope,
        )
    } else {
        (0.0, [0.0; 3], 0.0)
    };
    Ok(ModelPoint {
        load,
        load_grad,
        load_slope,
        indentation,
        indentation_grad,
        indentation_slope,
    })
}

impl<'a> Problem3<'a> {
    fn new(
        indenter: Indenter,
        radius: f64,
        data: &'a FitData,
        options: &FitOptions,
        table: &'a mut ResponseTable,
        params: &DVector<f64>,
        whitening: Whitening,
    ) -> Problem3<'a> {
        Problem3 {
            indenter,
            radius,
            data,
            fixed_gamma: options.surface_tension,
            table,
            whitening,
            params: params.clone(),
            residuals: None,
            jacobian: None,
            failure: None,
        }
    }

    fn material(&self, p: &DVector<f64>) -> (f64, f64, f64) {
        let gamma = self.fixed_gamma.unwrap_or_else(|| p[2].exp());
        (p[0].exp(), p[1].exp(), gamma)
    }

    fn evaluate(&mut self) -> Result<(DVector<f64>, DMatrix<f64>)> {
        let n = self.data.load.len();
        let with_d = self.data.indentation.is_some();
        let m = if with_d { 2 * n } else { n };
        let np = self.params.len();
        let mut r = DVector::zeros(m);
        let mut j = DMatrix::zeros(m, np);
        let mat = self.material(&self.params.clone());
        for i in 0..n {
            let l = self.data.contact_size[i];
            let mp = model_point_at(self.table, self.indenter, self.radius, mat, l, false)
                .map_err(|e| self.out_of_range(e, i, l, mat))?;
            let [a, b, c] = self.whitening[i];
            let el = mp.load - self.data.load[i];
            r[i] = el * a;
            for k in 0..np {
                j[(i, k)] = mp.load_grad[k] * a;
            }
            if let Some(d) = &self.data.indentation {
                let ed = mp.indentation - d[i];
                r[n + i] = if b == 0.0 { ed * c } else { b * el + c * ed };
                for k in 0..np {
                    j[(n + i, k)] = if b == 0.0 {
                        mp.indentation_grad[k] * c
                    } else {
                        b * mp.load_grad[k] + c * mp.indentation_grad[k]
                    };
                }
            }
        }
        Ok((r, j))
    }

    /// The message of a model point outside the solver's range.
    fn out_of_range(&self, e: Error, i: usize, l: f64, mat: (f64, f64, f64)) -> Error {
        match e {
            Error::InvalidParameter { value, .. } => {
                let f = crate::format::number;
                Error::Unsupported(format!(
                    "the fit reached S = pi gamma/(2 mu l) = {} at data point {} (contact_size \
                     = {} m) with mu = {} Pa, gamma = {} N/m, outside the solver's range [1e-6, \
                     1e6]: check the units of the data (contact sizes in m, loads in {})",
                    f(value),
                    i + 1,
                    f(l),
                    f(mat.0),
                    f(mat.2),
                    self.indenter.load_unit()
                ))
            }
            e => e,
        }
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem3<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.params.copy_from(x);
        match self.evaluate() {
            Ok((r, j)) => {
                self.residuals = Some(r);
                self.jacobian = Some(j);
            }
            Err(e) => {
                // outside the solver's range: a large residual makes the optimiser step back
                let m = self.residuals.as_ref().map(|r| r.len()).unwrap_or(0);
                self.residuals = Some(DVector::from_element(m.max(1), 1e10));
                self.jacobian = None;
                self.failure = Some(e);
            }
        }
    }

    fn params(&self) -> DVector<f64> {
        self.params.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        self.residuals.clone()
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        self.jacobian.clone()
    }
}

/// Whether the least-squares gradient vanishes at the current point
/// ([`statistics::stationary`]).
fn stationary(problem: &Problem3<'_>) -> bool {
    match (problem.residuals.as_ref(), problem.jacobian.as_ref()) {
        (Some(r), Some(j)) => statistics::stationary(r, j),
        _ => false,
    }
}

/// The JKR linear fit for a start: sphere `P = μ·16ℓ³/(3R) − (μW)^{1/2}·4(2π)^{1/2}ℓ^{3/2}`
/// (eq. 16), cylinder `P = μ·πℓ²/R − (μW)^{1/2}·(8π)^{1/2}ℓ^{1/2}` (eq. 15). Returns `(μ, W)`.
fn jkr_start(indenter: Indenter, radius: f64, data: &FitData) -> (f64, f64) {
    let basis = |l: f64| match indenter {
        Indenter::Sphere => (
            16.0 * l.powi(3) / (3.0 * radius),
            -4.0 * (2.0 * PI).sqrt() * l.powf(1.5),
        ),
        Indenter::Cylinder => (PI * l * l / radius, -(8.0 * PI).sqrt() * l.sqrt()),
    };
    let (mut a11, mut a12, mut a22, mut b1, mut b2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (&p, &l) in data.load.iter().zip(&data.contact_size) {
        let (x, y) = basis(l);
        // relative weighting by the Hertz scale of each point
        let wt = 1.0 / (x * x);
        a11 += wt * x * x;
        a12 += wt * x * y;
        a22 += wt * y * y;
        b1 += wt * x * p;
        b2 += wt * y * p;
    }
    let det = a11 * a22 - a12 * a12;
    let (c1, c2) = if det.abs() > 1e-300 {
        ((b1 * a22 - b2 * a12) / det, (a11 * b2 - a12 * b1) / det)
    } else {
        (b1 / a11, 0.0)
    };
    let mu = if c1 > 0.0 && c1.is_finite() {
        c1
    } else {
        // Hertz-like: the median of P/x
        let mut r: Vec<f64> = data
            .load
            .iter()
            .zip(&data.contact_size)
            .map(|(&p, &l)| (p / basis(l).0).abs())
            .collect();
        r.sort_by(f64::total_cmp);
        r[r.len() / 2].max(f64::MIN_POSITIVE)
    };
    let w = if c2 > 0.0 && c2.is_finite() {
        c2 * c2 / mu
    } else {
        1e-3 * mu * data.contact_size.iter().sum::<f64>() / data.contact_size.len() as f64
    };
    (mu, w)
}

fn validate(indenter: Indenter, radius: f64, data: &FitData, options: &FitOptions) -> Result<()> {
    if !(radius.is_finite() && radius > 0.0) {
        return Err(Error::InvalidParameter {
            name: "R (indenter radius, m)",
            value: radius,
            range: "finite and > 0".into(),
        });
    }
    if let Some(g) = options.surface_tension {
        if !(g.is_finite() && g > 0.0) {
            return Err(Error::InvalidParameter {
                name: "gamma (surface tension, N/m)",
                value: g,
                range: "finite and > 0".into(),
            });
        }
    }
    let n = data.load.len();
    let p = if options.surface_tension.is_some() {
        2
    } else {
        3
    };
    if data.contact_size.len() != n {
        return Err(Error::InvalidParameter {
            name: "contact_size (data column)",
            value: data.contact_size.len() as f64,
            range: format!("as many values as the load column ({n})"),
        });
    }
    if n < p + 1 {
        return Err(Error::InvalidParameter {
            name: "N (number of data points)",
            value: n as f64,
            range: format!("at least {} to fit {p} parameters with errors", p + 1),
        });
    }
    for (i, (&f, &l)) in data.load.iter().zip(&data.contact_size).enumerate() {
        if !f.is_finite() {
            return Err(Error::InvalidParameter {
                name: "load (data)",
                value: f,
                range: format!("finite (data point {})", i + 1),
            });
        }
        if !(l.is_finite() && l > 0.0) {
            return Err(Error::InvalidParameter {
                name: "contact_size (data, m)",
                value: l,
                range: format!("finite and > 0 (data point {})", i + 1),
            });
        }
    }
    if data.load.iter().all(|&f| f == 0.0) {
        return Err(Error::InvalidParameter {
            name: "load (data)",
            value: 0.0,
            range: "not zero at every point (loads that are all zero determine neither mu nor W: \
                    every contact size would be a zero-load contact)"
                .into(),
        });
    }
    if let Some(d) = &data.indentation {
        if indenter == Indenter::Cylinder {
            return Err(Error::InvalidParameter {
                name: "indentation (data)",
                value: f64::NAN,
                range: "not used for the cylinder, whose 2-D indentation needs a reference \
                        point (fit loads only)"
                    .into(),
            });
        }
        if d.len() != n {
            return Err(Error::InvalidParameter {
                name: "indentation (data column)",
                value: d.len() as f64,
                range: format!("as many values as the load column ({n})"),
            });
        }
        if let Some((i, &v)) = d.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(Error::InvalidParameter {
                name: "indentation (data, m)",
                value: v,
                range: format!("finite (data point {})", i + 1),
            });
        }
    }
    Ok(())
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt()
}

/// Checks the error bars of a weighted fit (lengths, finite, `> 0`; `contact_size_error >= 0`).
fn validate_errors(data: &FitData, errors: &FitErrorBars) -> Result<()> {
    let n = data.load.len();
    let invalid = |message: String| Error::InvalidData {
        source_name: "fit data".into(),
        line: None,
        column: None,
        message,
    };
    if errors.load.is_none() {
        return Err(invalid(format!(
            "load_error is missing: a fit weighted by error bars ({} given) needs the load \
             errors too; or fit without error bars, with a scatter model (absolute or relative)",
            errors.columns().join(", ")
        )));
    }
    match (&data.indentation, &errors.indentation) {
        (Some(_), None) => {
            return Err(invalid(
                "indentation_error is missing: a fit weighted by error bars needs the error bars \
                 of every fitted column (load_error, indentation_error); or fit without error \
                 bars, with a scatter model (absolute or relative)"
                    .into(),
            ))
        }
        (None, Some(_)) => {
            return Err(invalid(
                "indentation_error is given without indentation data".into(),
            ))
        }
        _ => {}
    }
    let columns: [(&'static str, &'static str, Option<&Vec<f64>>, bool); 3] = [
        (
            "load_error (data column)",
            "load_error (data)",
            errors.load.as_ref(),
            true,
        ),
        (
            "indentation_error (data column)",
            "indentation_error (data, m)",
            errors.indentation.as_ref(),
            true,
        ),
        (
            "contact_size_error (data column)",
            "contact_size_error (data, m)",
            errors.contact_size.as_ref(),
            false,
        ),
    ];
    for (column, name, values, positive) in columns {
        let Some(values) = values else { continue };
        if values.len() != n {
            return Err(Error::InvalidParameter {
                name: column,
                value: values.len() as f64,
                range: format!("as many values as the load column ({n})"),
            });
        }
        for (i, &v) in values.iter().enumerate() {
            let ok = v.is_finite() && if positive { v > 0.0 } else { v >= 0.0 };
            if !ok {
                return Err(Error::InvalidParameter {
                    name,
                    value: v,
                    range: format!(
                        "finite and {} (data point {}{})",
                        if positive { "> 0" } else { ">= 0" },
                        i + 1,
                        if positive {
                            "; an error bar is the standard deviation that weights its point \
                             by 1/error^2"
                        } else {
                            ""
                        }
                    ),
                });
            }
        }
    }
    Ok(())
}

/// Fits `μ, W` (and `γ` unless given) to measured loads at measured contact sizes (and
/// indentations), module docs, with the absolute scatter model and the classical covariance
/// (unweighted; [`fit_with`] for error bars and other models). `radius` is the indenter radius
/// `R` (m).
pub fn fit(
    indenter: Indenter,
    radius: f64,
    data: &FitData,
    options: &FitOptions,
) -> Result<FitResult> {
    fit_with(indenter, radius, data, &Uncertainty::default(), options)
}

/// [`fit`] with an uncertainty model: error bars, or a scatter model, and the covariance method
/// (module docs).
pub fn fit_with(
    indenter: Indenter,
    radius: f64,
    data: &FitData,
    uncertainty: &Uncertainty,
    options: &FitOptions,
) -> Result<FitResult> {
    let mut table = ResponseTable::with_layer(
        indenter,
        data.indentation.is_some(),
        options.step,
        options.layer,
    )?;
    fit_in(&mut table, radius, data, uncertainty, options)
}

/// [`fit_with`] on a given response table (of the indenter to fit, with the indentation
/// functions if the data have indentations), which keeps the panels it builds: many fits of one
/// geometry (e.g. of synthetic data) share it. `options.step` is not used: the table's step is;
/// nor `options.layer`: the table's layer is (a different layer given is an error).
pub fn fit_in(
    table: &mut ResponseTable,
    radius: f64,
    data: &FitData,
    uncertainty: &Uncertainty,
    options: &FitOptions,
) -> Result<FitResult> {
    let indenter = table.indenter();
    validate(indenter, radius, data, options)?;
    if options.layer.is_some() && options.layer != table.layer() {
        return Err(Error::InvalidParameter {
            name: "layer (fit options)",
            value: options.layer.map_or(f64::NAN, |l| l.thickness),
            range: "the layer of the response table (ResponseTable::with_layer)".into(),
        });
    }
    if let Some(layer) = table.layer() {
        // (the layer itself was checked when the table was made, ResponseTable::with_layer)
        for (i, &l) in data.contact_size.iter().enumerate() {
            table
                .thickness_number(l)
                .map_err(|_| thickness_error(Some(i), l, &layer))?;
        }
    }
    let solves_before = table.solves();
    let (scatter, covariance) = uncertainty.resolve()?;
    let errors = &uncertainty.errors;
    if scatter == Scatter::ErrorBars {
        validate_errors(data, errors)?;
    }
    if data.indentation.is_some() && !table.has_indentation() {
        return Err(Error::InvalidParameter {
            name: "indentation (data)",
            value: f64::NAN,
            range: "fitted with a response table that has the indentation functions \
                    (ResponseTable::new(_, true, _))"
                .into(),
        });
    }
    let (mu0, w0) = jkr_start(indenter, radius, data);
    let n = data.load.len();
    let with_d = data.indentation.is_some();
    let mean_l = data.contact_size.iter().sum::<f64>() / n as f64;
    // γ starts: fixed, or spread so that S at the mean size runs over 1e-3 … 10
    let gammas: Vec<f64> = match options.surface_tension {
        Some(g) => vec![g],
        None => [1e-3, 1e-2, 1e-1, 1.0, 10.0]
            .iter()
            .map(|s| (2.0 * mu0 * mean_l * s / PI).max(0.5 * w0))
            .collect(),
    };
    let load_scale = 1.0 / rms(&data.load).max(f64::MIN_POSITIVE);
    let ind_scale = data
        .indentation
        .as_ref()
        .map(|d| 1.0 / rms(d).max(f64::MIN_POSITIVE))
        .unwrap_or(0.0);
    let run = |table: &mut ResponseTable,
               start: DVector<f64>,
               whitening: Whitening|
     -> Result<(DVector<f64>, f64, usize)> {
        let mut problem = Problem3::new(indenter, radius, data, options, table, &start, whitening);
        problem.set_params(&start);
        if let Some(e) = problem.failure.take() {
            return Err(e);
        }
        let (problem, report) = LevenbergMarquardt::new()
            .with_patience(200)
            .minimize(problem);
        // Converged: MINPACK's own tests, or "no further improvement possible" at a point whose
        // gradient Jᵀr vanishes to rounding (the optimum is flat to machine precision). Running
        // out of evaluations, or stalling elsewhere, is an error: the standard errors are only
        // computed at a verified optimum.
        use levenberg_marquardt::TerminationReason as T;
        let converged = match &report.termination {
            t if t.was_successful() => true,
            T::NoImprovementPossible(_) => stationary(&problem),
            _ => false,
        };
        if !converged {
            return Err(Error::Numerical(format!(
                "the fit did not converge ({:?} after {} evaluations): the data may not \
                 determine the parameters (too few points, too little adhesion, or the wrong \
                 units)",
                report.termination, report.number_of_evaluations
            )));
        }
        Ok((
            problem.params.clone(),
            report.objective_function,
            report.number_of_evaluations,
        ))
    };
    // the first pass: the error bars (without the contact-size term), or equal relative weights
    let first = match scatter {
        Scatter::ErrorBars => {
            let el = errors.load.as_deref().unwrap_or(&[]);
            (0..n)
                .map(|i| {
                    let c = errors.indentation.as_ref().map_or(0.0, |e| 1.0 / e[i]);
                    [1.0 / el[i], 0.0, c]
                })
                .collect()
        }
        Scatter::Absolute | Scatter::Relative => uniform(n, load_scale, ind_scale),
    };
    let mut best: Option<(DVector<f64>, f64)> = None;
    let mut evaluations = 0;
    let mut last_error = None;
    let mut coarse_solves = 0;
    let starts: Vec<DVector<f64>> = gammas
        .iter()
        .map(|&g| {
            let mut start = vec![mu0.ln(), w0.ln()];
            if options.surface_tension.is_none() {
                start.push(g.ln());
            }
            DVector::from_vec(start)
        })
        .collect();
    // W ≤ 2γ at log parameters p (a material)
    let physical = |p: &DVector<f64>| {
        let gamma = options.surface_tension.unwrap_or_else(|| p[2].exp());
        p[1].exp() <= 2.0 * gamma
    };
    if table.layer().is_some() {
        // On a layer every start costs solves (panels at the S it visits, per data point): the
        // starts are run on a coarse table (step x 2.5, 6 nodes per panel: ~1/16 of the cost),
        // and the fine table refines the best that is a material (W <= 2 gamma); from every
        // start on the fine table only if that fails or ends at W > 2 gamma.
        let mut coarse = table
            .coarse
            .take()
            .unwrap_or_else(|| Box::new(table.coarse()));
        let coarse_before = coarse.solves();
        let mut start: Option<(DVector<f64>, f64, bool)> = None;
        for s in &starts {
            if let Ok((p, cost, ev)) = run(coarse.as_mut(), s.clone(), first.clone()) {
                evaluations += ev;
                let ok = physical(&p);
                if start
                    .as_ref()
                    .is_none_or(|b| (ok && !b.2) || (ok == b.2 && cost < b.1))
                {
                    start = Some((p, cost, ok));
                }
            }
        }
        coarse_solves = coarse.solves() - coarse_before;
        table.coarse = Some(coarse);
        if let Some((p, _, _)) = start {
            match run(table, p, first.clone()) {
                Ok((p, cost, ev)) => {
                    evaluations += ev;
                    if physical(&p) {
                        best = Some((p, cost));
                    }
                }
                Err(e) => last_error = Some(e),
            }
        }
    }
    if best.is_none() {
        for start in &starts {
            match run(table, start.clone(), first.clone()) {
                Ok((p, cost, ev)) => {
                    evaluations += ev;
                    if best.as_ref().is_none_or(|b| cost < b.1) {
                        best = Some((p, cost));
                    }
                }
                Err(e) => last_error = Some(e),
            }
        }
    }
    let (mut params, _) = best.ok_or_else(|| {
        last_error.unwrap_or_else(|| Error::Numerical("the fit did not converge".into()))
    })?;
    let mut whitening = first;
    let mut warnings = Vec::new();
    let mut reweightings = 0;
    let weights = Weights {
        indenter,
        radius,
        data,
        options,
        errors,
        scatter,
    };
    match scatter {
        Scatter::Absolute => {
            // second pass with both kinds weighted by their own residual variance
            if with_d {
                let (rl, rd) = residuals(table, indenter, radius, data, options, &params)?;
                let wl = 1.0 / rms(&rl).max(f64::MIN_POSITIVE);
                let wd = 1.0 / rms(rd.as_deref().unwrap_or(&[])).max(f64::MIN_POSITIVE);
                whitening = uniform(n, wl, wd);
                let (p, _, ev) = run(table, params.clone(), whitening.clone())?;
                evaluations += ev;
                params = p;
            }
        }
        Scatter::ErrorBars if errors.contact_size.is_none() => {}
        Scatter::Relative | Scatter::ErrorBars => {
            // reweighted with the model of the previous estimate until the estimate stays
            const PASSES: usize = 50;
            let mut change = f64::INFINITY;
            while reweightings < PASSES && change > 1e-9 {
                whitening = weights.whitening(table, &params)?.0;
                let (p, _, ev) = run(table, params.clone(), whitening.clone())?;
                evaluations += ev;
                reweightings += 1;
                change = (&p - &params).amax();
                params = p;
            }
            if change > 1e-9 {
                warnings.push(format!(
                    "the reweighting did not settle after {PASSES} passes (the last changed the \
                     log parameters by {change:.1e}): the weights may be poorly defined"
                ));
            }
        }
    }
    // the covariance, with the weights at the final estimate (the same as those of the last
    // pass to 1e-9 where reweighted)
    let sigmas = if matches!(scatter, Scatter::Absolute) {
        None
    } else {
        let (w, s) = weights.whitening(table, &params)?;
        whitening = w;
        Some(s)
    };
    let mut problem = Problem3::new(indenter, radius, data, options, table, &params, whitening);
    let (r, j) = problem.evaluate()?;
    let (mu, w, gamma) = problem.material(&params);
    let m = r.len();
    let np = params.len();
    let dof = m - np;
    let singular = || {
        Error::Numerical("the parameters are not determined by the data (singular J^T J)".into())
    };
    let bread = statistics::bread(&j).ok_or_else(singular)?;
    let cov = match covariance {
        Covariance::Classical => statistics::classical(&bread, &r),
        Covariance::ErrorBars => bread.clone(),
        Covariance::Hc3 => statistics::hc3(&bread, &j, &r).ok_or_else(|| {
            Error::Numerical(
                "the HC3 covariance needs every point's leverage below 1, and one point alone \
                 determines a parameter here: use the classical covariance, or more data"
                    .into(),
            )
        })?,
    };
    let values = [mu, w, gamma];
    let names = ["shear_modulus", "work_of_adhesion", "surface_tension"];
    let parameters: Vec<Estimate> = (0..np)
        .map(|k| Estimate {
            name: names[k],
            value: values[k],
            standard_error: values[k] * cov[(k, k)].max(0.0).sqrt(),
        })
        .collect();
    let correlation: Vec<Vec<f64>> = (0..np)
        .map(|a| {
            (0..np)
                .map(|b| cov[(a, b)] / (cov[(a, a)] * cov[(b, b)]).sqrt())
                .collect()
        })
        .collect();
    let (load_residuals, indentation_residuals) =
        residuals(table, indenter, radius, data, options, &params)?;
    let model_load: Vec<f64> = load_residuals
        .iter()
        .zip(&data.load)
        .map(|(r, p)| r + p)
        .collect();
    let model_indentation: Option<Vec<f64>> = indentation_residuals.as_ref().map(|rd| {
        rd.iter()
            .zip(data.indentation.as_deref().unwrap_or(&[]))
            .map(|(r, d)| r + d)
            .collect()
    });
    if w > 2.0 * gamma {
        // not a material (W = γ(1 + cos θ) ≤ 2γ): no result, a reason
        let f = crate::format::number;
        return Err(Error::NoSolution(format!(
            "the best fit has W = {} J/m^2 > 2 gamma = {} J/m^2, which no material has (W = \
             gamma (1 + cos theta)): the data are not consistent with the model{}",
            f(w),
            f(2.0 * gamma),
            if options.surface_tension.is_some() {
                " at this fixed gamma"
            } else {
                "; fixing gamma (--surface-tension) may help"
            }
        )));
    }
    // what the data do not determine
    let relative: Vec<f64> = (0..np)
        .map(|k| {
            let variance = cov[(k, k)];
            if variance >= 0.0 {
                variance.sqrt()
            } else {
                f64::NAN
            }
        })
        .collect();
    let identifiability = statistics::identifiability(
        &parameters,
        &values[..np],
        &relative,
        &correlation,
        if np == 3 {
            ", and a fixed surface tension (--surface-tension) would determine the others better"
        } else {
            ""
        },
    );
    warnings.extend(identifiability.warnings);
    let undetermined = identifiability.undetermined;
    let strong_correlations = identifiability.strong_correlations;
    // the scatter: χ² with error bars, the scale s without
    let residual_scale = |e: &[f64], shape: &[f64]| {
        let ss: f64 = e.iter().zip(shape).map(|(e, s)| (e / s).powi(2)).sum();
        (ss / e.len() as f64 * m as f64 / dof as f64).sqrt()
    };
    let (mut chi2, mut chi2_p_value) = (None, None);
    let (mut load_scatter, mut indentation_scatter) = (None, None);
    let mut heteroscedasticity_p_value = None;
    let (load_sigma, indentation_sigma) = match sigmas {
        Some(s) if scatter == Scatter::ErrorBars => {
            let x2 = r.norm_squared();
            let p = statistics::chi2_survival(x2, dof);
            chi2 = Some(x2);
            chi2_p_value = Some(p);
            let per_dof = x2 / dof as f64;
            if p < CHI2_WARNING_PROBABILITY {
                warnings.push(format!(
                    "chi^2/dof = {per_dof:.3} ({dof} degrees of freedom, p = {p:.1e}): the \
                     scatter exceeds the error bars (error bars too small, or a model that \
                     does not describe the data); the standard errors take the error bars as \
                     they are (covariance classical scales them by chi^2/dof)"
                ));
            } else if p > 1.0 - CHI2_WARNING_PROBABILITY {
                warnings.push(format!(
                    "chi^2/dof = {per_dof:.3} ({dof} degrees of freedom, p = {p:.4}): the \
                     scatter is much smaller than the error bars (error bars too large?); the \
                     standard errors take the error bars as they are"
                ));
            }
            s
        }
        _ => {
            let shape = |values: &[f64]| -> Vec<f64> {
                match scatter {
                    Scatter::Relative => relative_shape(values),
                    _ => vec![1.0; values.len()],
                }
            };
            let shape_l = shape(&model_load);
            let sl = residual_scale(&load_residuals, &shape_l);
            load_scatter = Some(sl);
            let shape_d = model_indentation.as_deref().map(shape);
            indentation_scatter = indentation_residuals
                .as_deref()
                .zip(shape_d.as_deref())
                .map(|(e, s)| residual_scale(e, s));
            if scatter == Scatter::Absolute {
                let z: Vec<f64> = model_load.iter().map(|f| f.abs()).collect();
                heteroscedasticity_p_value = statistics::glejser(&load_residuals, &z);
                if let Some(p) = heteroscedasticity_p_value
                    .filter(|&p| p < HETEROSCEDASTICITY_WARNING_PROBABILITY)
                {
                    warnings.push(format!(
                        "the load residuals grow with the load (Glejser test, p = {p:.1e}): the \
                         scatter looks relative, which the absolute scatter model assumes it is \
                         not; a relative scatter model (--scatter relative) weights the fit so, \
                         the hc3 covariance (--covariance hc3) gives standard errors that assume \
                         neither"
                    ));
                }
            }
            (
                shape_l.iter().map(|s| s * sl).collect(),
                shape_d
                    .zip(indentation_scatter)
                    .map(|(s, sd)| s.iter().map(|s| s * sd).collect()),
            )
        }
    };
    let material = Material::new(radius, mu, gamma, w)?;
    if let Some(msg) = material.small_slope_warning() {
        warnings.push(msg);
    }
    Ok(FitResult {
        material,
        parameters,
        correlation,
        load_rms: rms(&load_residuals),
        indentation_rms: indentation_residuals.as_deref().map(rms),
        load_residuals,
        indentation_residuals,
        model_load,
        model_indentation,
        evaluations,
        warnings,
        scatter,
        covariance,
        error_columns: if scatter == Scatter::ErrorBars {
            errors.columns()
        } else {
            Vec::new()
        },
        dof,
        chi2,
        chi2_p_value,
        load_scatter,
        indentation_scatter,
        load_sigma,
        indentation_sigma,
        undetermined,
        strong_correlations,
        heteroscedasticity_p_value,
        reweightings,
        substrate: table
            .layer()
            .map_or(crate::model::Substrate::HalfSpace, |l| l.substrate()),
        solves: table.solves() - solves_before + coarse_solves,
        coarse_solves,
    })
}

/// `max(|v_i|, floor · max_j |v_j|)`: the shape of the relative scatter model.
fn relative_shape(values: &[f64]) -> Vec<f64> {
    let top = values.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let floor = (RELATIVE_SCATTER_FLOOR * top).max(f64::MIN_POSITIVE);
    values.iter().map(|v| v.abs().max(floor)).collect()
}

/// The weights of the relative scatter model and of the error bars, at given parameters.
struct Weights<'a> {
    indenter: Indenter,
    radius: f64,
    data: &'a FitData,
    options: &'a FitOptions,
    errors: &'a FitErrorBars,
    scatter: Scatter,
}

impl Weights<'_> {
    /// The whitening at log parameters `p`, and the standard deviations `(σ_P, σ_δ)` of the
    /// residuals: relative, `s max(|f|, floor)` per kind with `s` from the residuals at `p`;
    /// error bars, `C_11^{1/2}` and `C_22^{1/2}` of the effective covariance (module docs).
    fn whitening(
        &self,
        table: &mut ResponseTable,
        p: &DVector<f64>,
    ) -> Result<(Whitening, Sigmas)> {
        let gamma = self.options.surface_tension.unwrap_or_else(|| p[2].exp());
        let mat = (p[0].exp(), p[1].exp(), gamma);
        let points = self
            .data
            .contact_size
            .iter()
            .map(|&l| {
                // the slopes weight the contact-size errors only
                let slopes = self.errors.contact_size.is_some();
                model_point_at(table, self.indenter, self.radius, mat, l, slopes)
            })
            .collect::<Result<Vec<_>>>()?;
        let n = points.len();
        let with_d = self.data.indentation.is_some();
        if self.scatter == Scatter::Relative {
            let f: Vec<f64> = points.iter().map(|q| q.load).collect();
            let shape_l = relative_shape(&f);
            let el: Vec<f64> = f.iter().zip(&self.data.load).map(|(f, p)| f - p).collect();
            let sl = rms_ratio(&el, &shape_l);
            let sigma_l: Vec<f64> = shape_l.iter().map(|s| s * sl).collect();
            let sigma_d = self.data.indentation.as_ref().map(|d| {
                let v: Vec<f64> = points.iter().map(|q| q.indentation).collect();
                let shape_d = relative_shape(&v);
                let ed: Vec<f64> = v.iter().zip(d).map(|(v, d)| v - d).collect();
                let sd = rms_ratio(&ed, &shape_d);
                shape_d.iter().map(|s| s * sd).collect::<Vec<f64>>()
            });
            let whitening = (0..n)
                .map(|i| {
                    let c = sigma_d.as_ref().map_or(0.0, |s| 1.0 / s[i]);
                    [1.0 / sigma_l[i], 0.0, c]
                })
                .collect();
            return Ok((whitening, (sigma_l, sigma_d)));
        }
        // error bars, with σ_ℓ through the slopes
        let el = self.errors.load.as_deref().unwrap_or(&[]);
        let mut whitening = Vec::with_capacity(n);
        let mut sigma_l = Vec::with_capacity(n);
        let mut sigma_d = Vec::with_capacity(if with_d { n } else { 0 });
        for (i, q) in points.iter().enumerate() {
            let sl = self.errors.contact_size.as_ref().map_or(0.0, |e| e[i]);
            // without contact-size errors the slopes are not computed (NaN on a layer)
            let (load_slope, indentation_slope) = if self.errors.contact_size.is_some() {
                (q.load_slope, q.indentation_slope)
            } else {
                (0.0, 0.0)
            };
            let c11 = el[i].powi(2) + (load_slope * sl).powi(2);
            let l11 = c11.sqrt();
            sigma_l.push(l11);
            if let (true, Some(ed)) = (with_d, &self.errors.indentation) {
                let c22 = ed[i].powi(2) + (indentation_slope * sl).powi(2);
                let c21 = load_slope * indentation_slope * sl * sl;
                let l21 = c21 / l11;
                let l22 = (c22 - l21 * l21).max(ed[i].powi(2) * 1e-300).sqrt();
                sigma_d.push(c22.sqrt());
                whitening.push([1.0 / l11, -l21 / (l11 * l22), 1.0 / l22]);
            } else {
                whitening.push([1.0 / l11, 0.0, 0.0]);
            }
        }
        Ok((whitening, (sigma_l, with_d.then_some(sigma_d))))
    }
}

/// The standard deviations of the load residuals and, if measured, of the indentation residuals.
type Sigmas = (Vec<f64>, Option<Vec<f64>>);

/// `(Σ (e_i/s_i)² / n)^{1/2}`, at least the smallest positive number.
fn rms_ratio(e: &[f64], shape: &[f64]) -> f64 {
    let ss: f64 = e.iter().zip(shape).map(|(e, s)| (e / s).powi(2)).sum();
    (ss / e.len().max(1) as f64).sqrt().max(f64::MIN_POSITIVE)
}

/// Unweighted residuals at parameters `p` (log parameters).
fn residuals(
    table: &mut ResponseTable,
    indenter: Indenter,
    radius: f64,
    data: &FitData,
    options: &FitOptions,
    p: &DVector<f64>,
) -> Result<(Vec<f64>, Option<Vec<f64>>)> {
    let gamma = options.surface_tension.unwrap_or_else(|| p[2].exp());
    let mat = (p[0].exp(), p[1].exp(), gamma);
    let mut rl = Vec::with_capacity(data.load.len());
    let mut rd = Vec::new();
    for (i, &l) in data.contact_size.iter().enumerate() {
        let mp = model_point_at(table, indenter, radius, mat, l, false)?;
        rl.push(mp.load - data.load[i]);
        if let Some(d) = &data.indentation {
            rd.push(mp.indentation - d[i]);
        }
    }
    Ok((rl, data.indentation.is_some().then_some(rd)))
}

/// [`model_curve`] on a substrate: on the half-space (`layer` `None`) the same; on a layer one
/// factorisation of the solver per size (at `T = t/ℓ`, each size its own thickness number),
/// the values of the fit's model ([`fit`] with [`FitOptions::layer`]). Errors: a size whose
/// `T` is outside `[0.01, 1e4]` (naming it), or outside the solver's range of `S`.
pub fn model_curve_on(
    indenter: Indenter,
    material: &Material,
    sizes: &[f64],
    indentation: bool,
    step: Option<f64>,
    layer: Option<Layer>,
) -> Result<Vec<(f64, Option<f64>)>> {
    let Some(layer) = layer else {
        return model_curve(indenter, material, sizes, indentation, step);
    };
    let mut table = ResponseTable::with_layer(indenter, indentation, step, Some(layer))?;
    let m = material;
    sizes
        .iter()
        .map(|&l| {
            let t = table
                .thickness_number(l)?
                .expect("a layer table has thickness numbers");
            let s = m.tension_number(l);
            check_tension(s).map_err(|_| Error::InvalidParameter {
                name: "S (surface tension number)",
                value: s,
                range: format!("finite and in [1e-6, 1e6] (contact size {l:e} m)"),
            })?;
            let a = m.adhesion_number(l);
            let v = table.direct_on_layer(s, t)?;
            let load = (v[0] + a * v[1]) * m.load_scale(indenter, l);
            let d = indentation.then(|| (v[2] + a * v[3]) * l * l / m.radius);
            Ok((load, d))
        })
        .collect()
}

/// The model load `f(ℓ)` (and indentation for the sphere) of a material at contact sizes `ℓ`,
/// from the table (for plotting a fitted curve cheaply).
pub fn model_curve(
    indenter: Indenter,
    material: &Material,
    sizes: &[f64],
    indentation: bool,
    step: Option<f64>,
) -> Result<Vec<(f64, Option<f64>)>> {
    let mut table = ResponseTable::new(indenter, indentation, step);
    let m = material;
    sizes
        .iter()
        .map(|&l| {
            let mp = model_point(
                &mut table,
                indenter,
                m.radius,
                (m.shear_modulus, m.work_of_adhesion, m.surface_tension),
                l,
            )?;
            Ok((mp.load, indentation.then_some(mp.indentation)))
        })
        .collect()
}
