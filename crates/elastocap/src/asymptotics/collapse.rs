//! The similarity collapse of the full solutions onto 𝓗 (paper eqs. 12–14) and the matching of
//! the inner solution to the singular outer solutions (eqs. 10, 15, 16), from the numerics.
//!
//! **Collapse.** Within the ansatz `H = A S 𝓗(ζ) + X²/2`, `ζ = (X − 1)/S` (eq. 12),
//! `u = H' = A 𝓗'(ζ) + X` and `u' = (A/S) 𝓗''(ζ) + 1`, so the scaled quantities to compare are
//!
//! $$ \frac{S\,(u'(X) - 1)}{A} \to \mathcal H''(\zeta), \qquad \frac{u(X) - X}{A} \to \mathcal H'(\zeta)
//!    \qquad (S \to 0,\ \zeta \text{ fixed}). $$
//!
//! The paper's stress collapse (eq. 14), `σ / [(2^{3/2}μ/π)(W/γ)^{1/2}] = S u'/A` (with
//! `σ = (2S/π) u'` in units `μℓ/R` and `(W/γ)^{1/2} = Aℓ/(√2 R)`), drops the `1` of the Hertz
//! curvature and differs from the first form by `S/A = O(S^{3/2})`. [`collapse`] returns both.
//! Measured (`docs/collapse-and-matching.md`): on `ζ ∈ [1e-3, 1e3]` both deviations vanish like
//! `S¹` — the stress deviation is largest at the edge (`≈ 1.87 S` for the cylinder at zero load,
//! `≈ 2.11 S` for the sphere), the slope deviation at the far end (`≈ 38 S`, sphere `≈ 48 S`, at
//! `ζ = 10³`, where outer corrections such as `−√(2(X−1))/A ≈ −(4/π) S ζ^{1/2}` dominate).
//!
//! **Matching.** The outer solutions `H₀' ≃ X − K (X − 1)^{-1/2}` of [`crate::asymptotics`] carry
//! `K_outer = (1 − F)/2^{3/2}` (cylinder) and `2^{3/2}(1 − F)/(3π)` (sphere); the inner solution
//! carries `K_inner = A S^{1/2}/π`. [`matching`] compares them on a solution; [`pull_off_at`] and
//! [`pull_off`] find the pull-off point of a material family `A = m S` under load control.

use crate::asymptotics::{self, FamilyPoint};
use crate::error::{Error, Result};
use crate::mesh::GridOptions;
use crate::model::{Indenter, Model};
use crate::physical::{Control, Material};
use crate::problem::{Condition, Cylinder, Geometry, Problem, TENSION_RANGE};
use crate::similarity;
use crate::solve::{log_space, solve, Response, SolverOptions};
use crate::sphere::Sphere;
use std::f64::consts::PI;

/// What the matching needs of a geometry: its singular outer solution at `S = 0`, the JKR law and
/// the exponent `d` of the physical load `f ∝ F ℓ^d` (at fixed material, `ℓ ∝ 1/S`).
pub trait OuterSolution: Geometry {
    /// `K_outer(F)` of `H₀' ≃ X − K (X − 1)^{-1/2}`.
    fn stress_intensity(&self, load: f64) -> f64;
    /// The outer slope `H₀'(X)` at gap `ξ = X − 1 > 0`.
    fn outer_slope(&self, gap: f64, load: f64) -> f64;
    /// The JKR law solved for `A` (eqs. 15, 16: `K_inner = K_outer`).
    fn jkr_adhesion(&self, tension: f64, load: f64) -> f64;
    /// The JKR pull-off point of the family `A = m S`.
    fn jkr_pull_off(&self, adhesion_per_tension: f64) -> FamilyPoint;
    /// The indenter of the geometry (for the physical-units searches).
    fn indenter(&self) -> Indenter;
    /// `d` in `f ∝ F ℓ^d`: 2 for the cylinder (`f = πμℓ²F/R`), 3 for the sphere
    /// (`f = 16μℓ³F/(3R)`).
    fn load_exponent(&self) -> i32;
}

impl OuterSolution for Cylinder {
    /// `(1 − F)/2^{3/2}` ([`asymptotics::cylinder_stress_intensity`]).
    fn stress_intensity(&self, load: f64) -> f64 {
        asymptotics::cylinder_stress_intensity(load)
    }
    /// [`asymptotics::cylinder_outer_slope`].
    fn outer_slope(&self, gap: f64, load: f64) -> f64 {
        asymptotics::cylinder_outer_slope(gap, load)
    }
    /// [`asymptotics::cylinder_jkr_adhesion`] (eq. 15).
    fn jkr_adhesion(&self, tension: f64, load: f64) -> f64 {
        asymptotics::cylinder_jkr_adhesion(tension, load)
    }
    /// [`asymptotics::cylinder_jkr_pull_off`] (`F_c = −3`).
    fn jkr_pull_off(&self, adhesion_per_tension: f64) -> FamilyPoint {
        asymptotics::cylinder_jkr_pull_off(adhesion_per_tension)
    }
    fn indenter(&self) -> Indenter {
        Indenter::Cylinder
    }
    fn load_exponent(&self) -> i32 {
        self.indenter().load_exponent()
    }
}

impl OuterSolution for Sphere {
    /// `2^{3/2}(1 − F)/(3π)` ([`asymptotics::sphere_stress_intensity`]).
    fn stress_intensity(&self, load: f64) -> f64 {
        asymptotics::sphere_stress_intensity(load)
    }
    /// [`asymptotics::sphere_outer_slope`].
    fn outer_slope(&self, gap: f64, load: f64) -> f64 {
        asymptotics::sphere_outer_slope(gap, load)
    }
    /// [`asymptotics::sphere_jkr_adhesion`] (eq. 16).
    fn jkr_adhesion(&self, tension: f64, load: f64) -> f64 {
        asymptotics::sphere_jkr_adhesion(tension, load)
    }
    /// [`asymptotics::sphere_jkr_pull_off`] (`F_c = −1`).
    fn jkr_pull_off(&self, adhesion_per_tension: f64) -> FamilyPoint {
        asymptotics::sphere_jkr_pull_off(adhesion_per_tension)
    }
    fn indenter(&self) -> Indenter {
        Indenter::Sphere
    }
    fn load_exponent(&self) -> i32 {
        self.indenter().load_exponent()
    }
}

/// The model's outer solution is its indenter's (the half-space's: the outer problem is JKR's).
impl OuterSolution for Model {
    fn stress_intensity(&self, load: f64) -> f64 {
        self.outer().stress_intensity(load)
    }
    fn outer_slope(&self, gap: f64, load: f64) -> f64 {
        self.outer().outer_slope(gap, load)
    }
    fn jkr_adhesion(&self, tension: f64, load: f64) -> f64 {
        self.outer().jkr_adhesion(tension, load)
    }
    fn jkr_pull_off(&self, adhesion_per_tension: f64) -> FamilyPoint {
        self.outer().jkr_pull_off(adhesion_per_tension)
    }
    fn indenter(&self) -> Indenter {
        self.indenter
    }
    fn load_exponent(&self) -> i32 {
        self.indenter.load_exponent()
    }
}

impl Model {
    fn outer(&self) -> &'static dyn OuterSolutionDyn {
        match self.indenter {
            Indenter::Cylinder => &Cylinder,
            Indenter::Sphere => &Sphere,
        }
    }
}

/// The object-safe part of [`OuterSolution`] (for the delegation of [`Model`]).
trait OuterSolutionDyn {
    fn stress_intensity(&self, load: f64) -> f64;
    fn outer_slope(&self, gap: f64, load: f64) -> f64;
    fn jkr_adhesion(&self, tension: f64, load: f64) -> f64;
    fn jkr_pull_off(&self, adhesion_per_tension: f64) -> FamilyPoint;
}

impl<G: OuterSolution> OuterSolutionDyn for G {
    fn stress_intensity(&self, load: f64) -> f64 {
        OuterSolution::stress_intensity(self, load)
    }
    fn outer_slope(&self, gap: f64, load: f64) -> f64 {
        OuterSolution::outer_slope(self, gap, load)
    }
    fn jkr_adhesion(&self, tension: f64, load: f64) -> f64 {
        OuterSolution::jkr_adhesion(self, tension, load)
    }
    fn jkr_pull_off(&self, adhesion_per_tension: f64) -> FamilyPoint {
        OuterSolution::jkr_pull_off(self, adhesion_per_tension)
    }
}

fn similarity_error(e: similarity::SimilarityError) -> Error {
    Error::Numerical(format!("similarity function: {e}"))
}

// ---------------------------------------------------------------------------------------------
// Collapse
// ---------------------------------------------------------------------------------------------

/// Where and at which state the collapse is evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollapseOptions {
    /// The state: load or adhesion number (default: zero load, the paper's Fig. 4).
    pub condition: Condition,
    /// Smallest ζ (> 0).
    pub zeta_min: f64,
    /// Largest ζ (≥ `zeta_min`).
    pub zeta_max: f64,
    /// Number of log-spaced points (≥ 1).
    pub points: usize,
}

impl Default for CollapseOptions {
    /// Zero load, `ζ ∈ [1e-3, 1e3]`, 121 points (20 per decade).
    fn default() -> Self {
        CollapseOptions {
            condition: Condition::Load(0.0),
            zeta_min: 1e-3,
            zeta_max: 1e3,
            points: 121,
        }
    }
}

/// One point of the collapse: the scaled numerical quantities and 𝓗', 𝓗'' at the same ζ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollapsePoint {
    /// `ζ = (X − 1)/S`.
    pub zeta: f64,
    /// `X − 1 = S ζ` (exact).
    pub gap: f64,
    /// `S (u' − 1)/A`, the scaled stress of the ansatz (→ 𝓗'').
    pub stress: f64,
    /// `S u'/A = σ / [(2^{3/2}μ/π)(W/γ)^{1/2}]`, the paper's scaled stress (eq. 14).
    pub paper_stress: f64,
    /// `(u − X)/A`, the scaled slope (→ 𝓗').
    pub slope: f64,
    /// `𝓗''(ζ)` ([`similarity::evaluate`]).
    pub h2: f64,
    /// `𝓗'(ζ)`.
    pub h1: f64,
    /// Estimated numerical error of `stress` (and of `paper_stress`): `S ΔH''/A`.
    pub stress_error: f64,
    /// Estimated numerical error of `slope`: `Δu/A`.
    pub slope_error: f64,
}

/// The collapse of one solution onto 𝓗, with the maximum deviations over the points.
#[derive(Clone, Debug, PartialEq)]
pub struct CollapseData {
    /// `"cylinder"` or `"sphere"`.
    pub geometry: &'static str,
    /// `S`.
    pub tension: f64,
    /// `A` of the solution.
    pub adhesion: f64,
    /// `F` of the solution.
    pub load: f64,
    /// The points, in increasing ζ.
    pub points: Vec<CollapsePoint>,
    /// `max |S(u' − 1)/A − 𝓗''|`.
    pub max_stress_deviation: f64,
    /// `max |S u'/A − 𝓗''|` (the paper's scaling, eq. 14).
    pub max_paper_stress_deviation: f64,
    /// `max |(u − X)/A − 𝓗'|`.
    pub max_slope_deviation: f64,
    /// `max` of the estimated numerical errors of the scaled stress.
    pub max_stress_error: f64,
    /// `max` of the estimated numerical errors of the scaled slope.
    pub max_slope_error: f64,
}

fn check_collapse_options(options: &CollapseOptions) -> Result<()> {
    let (lo, hi) = (options.zeta_min, options.zeta_max);
    if !(lo.is_finite() && lo > 0.0) {
        return Err(Error::InvalidParameter {
            name: "zeta_min (smallest similarity variable)",
            value: lo,
            range: "finite and > 0".into(),
        });
    }
    if !(hi.is_finite() && hi >= lo) {
        return Err(Error::InvalidParameter {
            name: "zeta_max (largest similarity variable)",
            value: hi,
            range: format!("finite and >= zeta_min = {lo:e}"),
        });
    }
    if options.points == 0 || options.points > 1_000_000 {
        return Err(Error::InvalidParameter {
            name: "points (number of collapse points)",
            value: options.points as f64,
            range: "in [1, 1000000]".into(),
        });
    }
    Ok(())
}

/// The collapse of the full solution of `geometry` at surface tension `S` onto 𝓗 (eq. 12–14),
/// on `options.points` log-spaced `ζ ∈ [ζ_min, ζ_max]`; see the [module documentation](self).
///
/// # Errors
/// [`Error::InvalidParameter`] for `S` outside [`TENSION_RANGE`], a bad ζ range or number of
/// points; [`Error::NoSolution`] for an impossible load or a solution with `A = 0` (nothing to
/// scale by); solver failures.
pub fn collapse_with<G: Geometry>(
    geometry: G,
    tension: f64,
    options: &CollapseOptions,
) -> Result<CollapseData> {
    check_collapse_options(options)?;
    let problem = Problem::new(geometry, tension, options.condition)?;
    let sol = solve(&problem, &SolverOptions::for_geometry(&geometry))?;
    let a = sol.adhesion;
    if a <= 0.0 {
        return Err(Error::NoSolution(format!(
            "the collapse scales by A, and A = {a} at S = {tension}"
        )));
    }
    let s = tension;
    let mut points = Vec::with_capacity(options.points);
    for zeta in log_space(options.zeta_min, options.zeta_max, options.points) {
        let p = sol.evaluate_gap(zeta * s)?;
        let e = sol.evaluate_error(&p);
        let v = similarity::evaluate(zeta).map_err(similarity_error)?;
        points.push(CollapsePoint {
            zeta,
            gap: p.gap,
            stress: s * (p.curvature - 1.0) / a,
            paper_stress: s * p.curvature / a,
            // u − X = (u − 1) − (X − 1), with X − 1 exact
            slope: ((p.slope - 1.0) - p.gap) / a,
            h2: v.h2,
            h1: v.h1,
            stress_error: s * e.curvature / a,
            slope_error: e.slope / a,
        });
    }
    let max = |f: &dyn Fn(&CollapsePoint) -> f64| points.iter().map(f).fold(0.0, f64::max);
    Ok(CollapseData {
        geometry: geometry.name(),
        tension,
        adhesion: a,
        load: sol.load,
        max_stress_deviation: max(&|p| (p.stress - p.h2).abs()),
        max_paper_stress_deviation: max(&|p| (p.paper_stress - p.h2).abs()),
        max_slope_deviation: max(&|p| (p.slope - p.h1).abs()),
        max_stress_error: max(&|p| p.stress_error),
        max_slope_error: max(&|p| p.slope_error),
        points,
    })
}

/// The collapse of the zero-load cylinder at `S` on `points` log-spaced `ζ ∈ [1e-3, 1e3]`
/// ([`collapse_with`] with the default [`CollapseOptions`] but `points`).
///
/// # Errors
/// As [`collapse_with`].
pub fn collapse(tension: f64, points: usize) -> Result<CollapseData> {
    collapse_with(
        Cylinder,
        tension,
        &CollapseOptions {
            points,
            ..CollapseOptions::default()
        },
    )
}

/// `(max |S(u' − 1)/A − 𝓗''|, max |(u − X)/A − 𝓗'|)` over `ζ ∈ [1e-3, 1e3]` (121 points) for the
/// zero-load cylinder at `S`: the deviations of the collapse, for the rate study.
///
/// # Errors
/// As [`collapse_with`].
pub fn collapse_deviation(tension: f64) -> Result<(f64, f64)> {
    let d = collapse(tension, CollapseOptions::default().points)?;
    Ok((d.max_stress_deviation, d.max_slope_deviation))
}

/// A power law `y = C x^p` fitted by least squares to `(ln x, ln y)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerLaw {
    /// The exponent `p`.
    pub exponent: f64,
    /// The prefactor `C`.
    pub prefactor: f64,
    /// The largest `|ln y − ln(C x^p)|` over the data (0 for an exact power law).
    pub max_log_residual: f64,
}

/// Least-squares fit of `y = C x^p` in logarithms.
///
/// # Errors
/// [`Error::InvalidParameter`] unless there are at least two points, all positive and finite,
/// with at least two distinct `x`.
pub fn fit_power_law(x: &[f64], y: &[f64]) -> Result<PowerLaw> {
    let bad = |value: f64| Error::InvalidParameter {
        name: "power-law data",
        value,
        range: "at least two points, positive and finite, with distinct x".into(),
    };
    if x.len() != y.len() || x.len() < 2 {
        return Err(bad(x.len() as f64));
    }
    if let Some(&v) = x.iter().chain(y).find(|v| !(v.is_finite() && **v > 0.0)) {
        return Err(bad(v));
    }
    let n = x.len() as f64;
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let mx = lx.iter().sum::<f64>() / n;
    let my = ly.iter().sum::<f64>() / n;
    let sxx: f64 = lx.iter().map(|a| (a - mx).powi(2)).sum();
    if sxx == 0.0 {
        return Err(bad(x[0]));
    }
    let sxy: f64 = lx.iter().zip(&ly).map(|(a, b)| (a - mx) * (b - my)).sum();
    let p = sxy / sxx;
    let lc = my - p * mx;
    let max_log_residual = lx
        .iter()
        .zip(&ly)
        .map(|(a, b)| (b - lc - p * a).abs())
        .fold(0.0, f64::max);
    Ok(PowerLaw {
        exponent: p,
        prefactor: lc.exp(),
        max_log_residual,
    })
}

/// The rate at which the collapse deviations vanish: power laws fitted to the maximum
/// deviations over `ζ ∈ [ζ_min, ζ_max]` against `S`.
#[derive(Clone, Debug, PartialEq)]
pub struct CollapseRate {
    /// The collapses, one per `S`.
    pub data: Vec<CollapseData>,
    /// Fit of `max |S(u' − 1)/A − 𝓗''|` against `S`.
    pub stress: PowerLaw,
    /// Fit of `max |S u'/A − 𝓗''|` against `S` (the paper's scaling).
    pub paper_stress: PowerLaw,
    /// Fit of `max |(u − X)/A − 𝓗'|` against `S`.
    pub slope: PowerLaw,
}

/// [`collapse_with`] at each `S` of `tensions` and power-law fits of the deviations.
///
/// # Errors
/// As [`collapse_with`] and [`fit_power_law`] (e.g. fewer than two values of `S`).
pub fn collapse_rate<G: Geometry>(
    geometry: G,
    tensions: &[f64],
    options: &CollapseOptions,
) -> Result<CollapseRate> {
    let data = tensions
        .iter()
        .map(|&s| collapse_with(geometry, s, options))
        .collect::<Result<Vec<_>>>()?;
    let fit = |f: &dyn Fn(&CollapseData) -> f64| {
        let y: Vec<f64> = data.iter().map(f).collect();
        fit_power_law(tensions, &y)
    };
    Ok(CollapseRate {
        stress: fit(&|d| d.max_stress_deviation)?,
        paper_stress: fit(&|d| d.max_paper_stress_deviation)?,
        slope: fit(&|d| d.max_slope_deviation)?,
        data,
    })
}

// ---------------------------------------------------------------------------------------------
// Matching
// ---------------------------------------------------------------------------------------------

/// The stress intensities of the inner and the outer solution for one numerical solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Matching {
    /// `S`.
    pub tension: f64,
    /// `A` (given or computed).
    pub adhesion: f64,
    /// `F` (given or computed).
    pub load: f64,
    /// `K_inner = A S^{1/2}/π` (eqs. 15, 16).
    pub k_inner: f64,
    /// `K_outer(F)` of the geometry.
    pub k_outer: f64,
    /// `K_inner/K_outer` (→ 1 as `S → 0`: the adhesion law).
    pub ratio: f64,
    /// Estimated absolute error of `ratio`, from the solver's error estimate.
    pub error_estimate: f64,
}

/// Solves `geometry` at `S` with `condition` and compares `K_inner = A S^{1/2}/π` with
/// `K_outer(F)`: the ratio tends to 1 as `S → 0` exactly when the numerics obey the JKR law
/// (eq. 15 for the cylinder, 16 for the sphere).
///
/// # Errors
/// As [`solve`]; [`Error::NoSolution`] at `F = 1` (`K_outer = 0`).
pub fn matching<G: OuterSolution>(
    geometry: G,
    tension: f64,
    condition: Condition,
) -> Result<Matching> {
    let problem = Problem::new(geometry, tension, condition)?;
    let sol = solve(&problem, &SolverOptions::for_geometry(&geometry))?;
    let k_outer = geometry.stress_intensity(sol.load);
    if k_outer == 0.0 {
        return Err(Error::NoSolution(
            "K_outer = 0 at F = 1: nothing to match".into(),
        ));
    }
    let k_inner = asymptotics::inner_stress_intensity(tension, sol.adhesion);
    let ratio = k_inner / k_outer;
    let relative = match condition {
        Condition::Load(_) => sol.error_estimate / sol.adhesion.max(f64::MIN_POSITIVE),
        Condition::Adhesion(_) => sol.error_estimate / (1.0 - sol.load).abs(),
    };
    Ok(Matching {
        tension,
        adhesion: sol.adhesion,
        load: sol.load,
        k_inner,
        k_outer,
        ratio,
        error_estimate: ratio.abs() * relative + 4.0 * f64::EPSILON * ratio.abs(),
    })
}

/// The pull-off point of a material family `(S, A) = (S, m S)` under load control, from the
/// numerics, with the JKR prediction for the same family.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PullOff {
    /// `S_c`, the material's surface tension number at pull-off.
    pub tension: f64,
    /// `A_c = m S_c`.
    pub adhesion: f64,
    /// `F_c`, the load at pull-off (the minimum of `f ∝ F S^{-d}` along the family, in the
    /// Hertz scaling at `ℓ_c`).
    pub load: f64,
    /// The material constant `m = A/S`.
    pub adhesion_per_tension: f64,
    /// Estimated absolute error of `adhesion_per_tension` where it is computed
    /// ([`pull_off_at`]; zero where it is given, [`pull_off`]): as for `error_estimate`.
    pub adhesion_per_tension_error: f64,
    /// Estimated absolute error of `load`: the difference to the same computation on the grid
    /// coarser by 4/3, the stencil's truncation (the difference to the stencil of twice the
    /// step) and the rounding of the loads propagated through the stencil.
    pub error_estimate: f64,
    /// The JKR pull-off of the same family (`F_c = −3` cylinder, `−1` sphere).
    pub jkr: FamilyPoint,
}

/// `(m, F_c)` at `S_c` on one grid: the `m` that makes `S_c` stationary for `φ = F S^{-d}`, from
/// `dF/dx = d F` (`x = ln S`) with `F = F_p + m S F_h`, i.e.
/// `m = (d F_p − F_p,x) / (S [F_h,x + (1 − d) F_h])`; derivatives by the five-point stencil
/// with step `delta` in `x` (at 0.01: truncation ~1e-10, rounding ~1e-11 relative). Also the
/// round-off floors of `m` and `F_c`: the loads' floors ([`Response::roundoff`]) propagated
/// through the stencil (whose weights sum to `18/(12 δ)` in magnitude) and the quotient.
fn pull_off_on_grid<G: OuterSolution>(
    geometry: G,
    tension: f64,
    grid: &GridOptions,
    delta: f64,
) -> Result<[f64; 4]> {
    let d = f64::from(geometry.load_exponent());
    let mut fp = [0.0; 5];
    let mut fh = [0.0; 5];
    let (mut floor_p, mut floor_h) = (0.0f64, 0.0f64);
    for (i, k) in (-2i32..=2).enumerate() {
        let s = tension * (f64::from(k) * delta).exp();
        let r = Response::new(geometry, s, grid)?;
        fp[i] = r.nonadhesive_load();
        fh[i] = r.load_per_adhesion();
        // roundoff(A) = 256 ε (|F_p terms| + |A| |F_h terms|)
        let (rp, r1) = (r.roundoff(0.0), r.roundoff(1.0));
        floor_p = floor_p.max(rp);
        floor_h = floor_h.max(r1 - rp);
    }
    let dx = |f: &[f64; 5]| (f[0] - 8.0 * f[1] + 8.0 * f[3] - f[4]) / (12.0 * delta);
    let (p, h) = (fp[2], fh[2]);
    let numerator = d * p - dx(&fp);
    let denominator = tension * (dx(&fh) + (1.0 - d) * h);
    let m = numerator / denominator;
    let f = p + m * tension * h;
    let stencil = 18.0 / (12.0 * delta);
    let numerator_floor = (d * floor_p + stencil * floor_p) + 4.0 * f64::EPSILON * numerator.abs();
    let denominator_floor = tension * (stencil + (1.0 - d).abs()) * floor_h;
    let m_floor = m.abs()
        * (numerator_floor / numerator.abs() + denominator_floor / denominator.abs())
        + 4.0 * f64::EPSILON * m.abs();
    let f_floor = floor_p
        + (tension * h).abs() * m_floor
        + (m * tension).abs() * floor_h
        + 4.0 * f64::EPSILON * (p.abs() + (m * tension * h).abs());
    Ok([m, f, m_floor, f_floor])
}

/// The pull-off point whose material has surface tension number `S_c` there: the material
/// constant `m = A/S` for which the physical load `f ∝ F S^{-d}` is stationary at `S_c` along
/// `A = m S`, and the load `F_c` there. With `x = ln S` and `F = F_p + m S F_h` (one
/// [`Response`] per `S`), stationarity `dF/dx = d F` gives
/// `m = (d F_p − F_p,x) / (S [F_h,x + (1 − d) F_h])` and `F_c = F_p + m S_c F_h`; the
/// `x`-derivatives come from the five-point stencil with step 0.01. The error estimates of `m`
/// and `F_c` are the differences to the same computation on the coarse grid (step × 4/3) and
/// with the stencil of step 0.02 (the truncation, ~1e-10, is the same on both grids; the wider
/// stencil's is 16 times larger), plus the rounding of the loads propagated through the stencil. That the stationary point is the minimum is checked in `tests/matching.rs`.
/// As `S_c → 0`, `F_c → −3` (cylinder) or `−1` (sphere) and `A_c S_c^{1/2}` follows eq. 15/16.
///
/// # Errors
/// [`Error::InvalidParameter`] unless `S_c ∈ [1e-6, 1]`; [`Error::NoSolution`] if no
/// positive `m` makes `S_c` a stationary point; solver failures.
pub fn pull_off_at<G: OuterSolution>(geometry: G, tension: f64) -> Result<PullOff> {
    crate::error::check_range(
        "S_c (surface tension number at pull-off)",
        tension,
        1e-6,
        1.0,
    )?;
    let options = SolverOptions::for_geometry(&geometry);
    let coarse = GridOptions {
        step: options.grid.step * options.coarse_ratio,
        ..options.grid
    };
    let [m, f, m_floor, f_floor] = pull_off_on_grid(geometry, tension, &options.grid, 0.01)?;
    let [m_coarse, f_coarse, ..] = pull_off_on_grid(geometry, tension, &coarse, 0.01)?;
    // the stencil's truncation is the same on both grids: estimated apart, by the stencil of
    // twice the step (whose O(δ⁴) truncation is 16 times larger)
    let [m_wide, f_wide, ..] = pull_off_on_grid(geometry, tension, &options.grid, 0.02)?;
    if !(m.is_finite() && m > 0.0) {
        return Err(Error::NoSolution(format!(
            "no material A/S > 0 has its pull-off at S = {tension} (A/S = {m})"
        )));
    }
    Ok(PullOff {
        tension,
        adhesion: m * tension,
        load: f,
        adhesion_per_tension: m,
        adhesion_per_tension_error: (m - m_coarse).abs() + (m - m_wide).abs() + m_floor,
        error_estimate: (f - f_coarse).abs() + (f - f_wide).abs() + f_floor,
        jkr: geometry.jkr_pull_off(m),
    })
}

/// The pull-off point of the material with `m = A/S = (2/π)(2W)^{1/2}Rμ/γ^{3/2}` under load
/// control: the one pull-off search of the library, [`crate::physical::pull_off`], on a
/// canonical material of that `m` (`R = μ = 1`, `(2W/γ)^{1/2} = 0.1`, `γ = 0.2/(π m)`; the
/// dimensionless family `(S, A) = (s/ℓ, a/ℓ)` depends on the material only through `m = a/s`).
/// `error_estimate` is the search's force error in units of the load scale at `ℓ_c`.
/// [`pull_off_at`] is the independent check: the stationarity condition at a given `S_c`.
///
/// # Errors
/// [`Error::InvalidParameter`] for a non-positive `m`; [`Error::NoSolution`] if the pull-off
/// lies outside `S ∈ [1e-6, 1]`; the search's errors.
pub fn pull_off<G: OuterSolution>(geometry: G, adhesion_per_tension: f64) -> Result<PullOff> {
    let m = adhesion_per_tension;
    if !(m.is_finite() && m > 0.0) {
        return Err(Error::InvalidParameter {
            name: "A/S (material adhesion-to-tension ratio)",
            value: m,
            range: "finite and > 0".into(),
        });
    }
    let outside = || {
        Error::NoSolution(format!(
            "the pull-off of A/S = {m} lies outside S in [1e-6, 1]"
        ))
    };
    let slope = 0.1;
    let gamma = 2.0 * slope / (PI * m);
    let material = Material::new(1.0, 1.0, gamma, 0.5 * slope * slope * gamma)?;
    let indenter = geometry.indenter();
    let options = crate::physical::Options {
        step: Some(SolverOptions::for_geometry(&geometry).grid.step),
        reference_length: None,
        layer: None,
    };
    let p = crate::physical::pull_off(indenter, &material, Control::Load, &options)
        .map_err(|_| outside())?;
    if p.liquid_asymptote || !(TENSION_RANGE.0..=1.0).contains(&p.tension_number) {
        return Err(outside());
    }
    let scale = material.load_scale(indenter, p.contact_size);
    Ok(PullOff {
        tension: p.tension_number,
        adhesion: p.adhesion_number,
        load: p.load_number,
        adhesion_per_tension: m,
        adhesion_per_tension_error: 0.0,
        error_estimate: p.force_error / scale,
        jkr: geometry.jkr_pull_off(m),
    })
}
