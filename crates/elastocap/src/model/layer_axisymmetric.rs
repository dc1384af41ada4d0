//! The sphere (axisymmetric) on an elastic layer of thickness `T = t/ℓ` on a rigid base: the
//! layer's correction `Σ_R` to the half-space stress, as a dense operator on the surface
//! displacement `H(r)` (docs/layers.md; the plane-strain analogue is
//! [`crate::model::cylinder_layer`]). This module is the building block of the sphere-on-layer
//! solver, [`crate::model::sphere_layer`].
//!
//! # The operator
//!
//! Lengths are in units of the contact radius `ℓ`; `H(r)` is radial, with the layer's gauge
//! `H(∞) = 0`. The half-space stress is `π(−Δ)^{1/2} H` (2-D multiplier `π|k|`); on the layer
//! it is `π P(|k|T)/T` ([`LayerResponse::stiffness`]), so the correction has the multiplier
//!
//! $$ m(k) = \frac{\pi}{T}\big[P(kT) - kT\big], \qquad
//!    \Sigma_R(r) = \int_0^\infty m(k)\,\hat H(k)\,J_0(kr)\,k\,dk, \qquad
//!    \hat H(k) = \int_0^\infty H(s)\,J_0(ks)\,s\,ds . $$
//!
//! **Projection–slice.** The Abel transform `A[H](x) = 2∫_{|x|}^∞ H(r) r dr/√(r² − x²)` has the
//! 1-D Fourier transform `2π Ĥ(|k|)`, so every radial multiplier is the cylinder's 1-D operator
//! conjugated by `A`:
//!
//! $$ \Sigma_R = A^{-1}\Big[\pi\!\int\! L(x-y)\,A\lbrack H\rbrack(y)\,dy\Big], \qquad
//!    A^{-1}\lbrack G\rbrack(r) = -\frac1\pi\int_r^\infty \frac{G'(x)\,dx}{\sqrt{x^2-r^2}}, $$
//!
//! with the cylinder's kernel `L(z) = ℒ(z/T)/T²` ([`LayerResponse::kernel`]). For the bonded
//! incompressible layer (`P ~ (3/2)/q²`), the part `p/sinh² q` of `P − q` (`p = 3/2`) has the
//! regularised 1-D kernel `ℒ_p(w) = −(p/π)[(πw/2) coth(πw/2) − 1]` (equivalently
//! `−(πp/T⁴) M ∗ Ψ₁` on `Ψ₁'' = A[H]`, and `Ψ₁ = A[Ψ]` with `ΔΨ = H`: the Abel transform
//! commutes with the Laplacian), and the volume constraint is the 1-D one on the projection,
//! `∫ A[H] dx = 2π ∫ H r dr = 0`. The inverse transform needs `G'`; it is taken on the kernel,
//! never on data: `G' = π L ∗ (A[H])'`, or `L' ∗ A[H]`.
//!
//! **Pair kernel.** With `J₀(kr) = (2/π)∫_r^∞ sin(kx) dx/√(x² − r²)` and
//! `J₀(ks) = (2/π)∫_0^s cos(ky) dy/√(s² − y²)`, `Σ_R(r) = ∫_0^∞ k(r, s) H(s) s ds` with
//!
//! $$ k(r,s) = \int_0^\infty m(k) J_0(kr) J_0(ks)\,k\,dk
//!    = -2\int_0^\infty\!d\alpha\int_0^\pi\!d\varphi\; L'(r\cosh\alpha - s\cos\varphi), $$
//!
//! the double Abel transform of the cylinder's kernel. It is analytic in `s` for
//! `|Im s| < 2T` (because `m` decays like `(kT)³e^{−2kT}`), so on the solver's grid the outside
//! integral is a trapezoidal sum, `Σ_R(r_j) ≈ Σ_k w_k s_k k(r_j, s_k) H_k`, exponentially
//! accurate like the cylinder's. In the Abel form every pair `(r, s)` costs a 2-D integral,
//! concentrated in an angle `~T/√(rs)` when `|r − s| ≲ T ≪ r`; in the Fourier–Bessel form the
//! kernel is separable: one Gauss–Legendre rule in `q = kT` serves all pairs,
//!
//! $$ k(r_j, s_l) = \frac{\pi}{T^3}\sum_i W_i\, J_0(q_i r_j/T)\,J_0(q_i s_l/T), \qquad
//!    W_i = \omega_i\,[P(q_i) - q_i]\,q_i , $$
//!
//! a product `B D Bᵀ` of an `n × N` table of `J₀` ([`bessel_j0`]). This is what is implemented;
//! the Abel form (with `ℒ` and no Bessel function) is the independent check of the tests
//! (`tests/layer_axisymmetric.rs`), together with Hankel quadrature of analytic transforms.
//! The rule is made of equal Gauss–Legendre panels on `[0, q_max]` (`q_max` = 25, where
//! `q⁴e^{−2q}` is below 1e-16). The integrand oscillates with frequency `(r + s)/T`, so a
//! panel of width `Δq` sees a half phase `R Δq/T` for radii up to `R`, and its width is also
//! limited by the strip of analyticity of `P − q` ([`LayerResponse::excess_analyticity`]:
//! `d` = 0.24 at ν = 0.49, 0.88 at ν = 0.3, 3.75 incompressible, π sliding). Two panel kinds,
//! whichever has fewer nodes: 48 points with half phases up to 45 and widths up to 1.0 at
//! ν = 0.49 (`panel_max`), `N = 48⌈q_max R/(45T)⌉ ≈ 27 R/T`; or 128 points with half
//! phases up to 170, `N ≈ 19 R/T` (0.7 of the nodes), on every layer whose strip allows
//! panels of that width (on the thickest layers the widest panel decides: 1200 nodes at
//! ν = 0.49, 256 on the incompressible layer). Until 2026-12-24 every rule had 48-point panels
//! no wider than 1 (at least 1200 nodes). Building the weights costs `n N` Bessel functions and
//! `n² N/2` multiply-adds. The constants keep a margin that was measured: for 48-point panels,
//! the pair kernel at 5400 pairs (six layers, T = 0.1, 1, 10, radii to 60T, the rule sized to
//! the pair, the tightest case) is the same as with half phases of 20 and `q_max` = 34 to the
//! rounding of the sums (≤ 5e-14 of the largest value on the incompressible layer, 4e-15 on
//! the others) for half phases up to 55 and `q_max` down to 22; it departs at 65 (1e-11) and
//! at 20 (1e-14). The test `rule_is_the_finer_rule_to_rounding` checks the rule as chosen
//! (128-point panels on all its 30 cases) against 48-point panels with half phases of 20 and
//! `q_max` = 34: 1.17e-13 of the largest entry at half phases of 170 (the rounding of the
//! incompressible layer's sums at T = 0.01; 9.8e-14 with the 48-point rule), 1.6e-13 at 195,
//! and it fails at 211 (as do `rule_is_converged`'s bounds), where `J₂₅₆` is 1e-10.
//!
//! **Accuracy** (`tests/layer_axisymmetric.rs`): against Hankel quadrature of closed-form
//! transforms and against the Abel form, 1e-15 … 5e-13 of `max|Σ_R|` for T ∈ {0.1, 1, 10, 1000}
//! and every layer; on the solver's grid the trapezoidal sums converge like `e^{−c/h}` and reach
//! 1e-14 at the default steps (5e-13 at T = 1000, step 0.3). One floor is intrinsic: on a
//! compressible layer the response to the volume `V` is `~V/T³` and a zero-volume profile's
//! `Σ_R ~ T⁻⁵`, so the rounding of `V` costs `~1e-15 T²` of it (1e-9 at T = 1000).
//!
//! **Incompressible layer.** There `m ~ (3π/2)/(T³k²)` and `k(r, s)` diverges logarithmically:
//! a uniform pressure does not deform the layer, and `Σ_R` exists only for a displacement of
//! zero volume, `V = ∫ H s ds = 0`. The library applies the multiplier to `Ĥ(k) − V`, i.e.
//! uses the kernel `k̂(r, s) = ∫ m(k) k J₀(kr)[J₀(ks) − 1] dk` (convergent; a logarithmic
//! kernel, analytic like the others: no second antiderivative `Ψ` is needed). It gives `Σ_R`
//! exactly when `V = 0`, and for `V ≠ 0` the stress of `H` less its volume as a point load at the
//! origin, which removes the infinite uniform pressure and keeps the rounding of `V` from being
//! amplified by the volume response (`~ln(r/T)/T³`, against `Σ_R ~ T⁻⁵` for thick layers). The
//! solver imposes `V = 0` with [`Discretisation::volume_weights`] and balances it with a uniform
//! pressure, as the cylinder does. The sums use `e = J₀ − 1` ([`bessel_j0_minus_1`]):
//! `J₀(kr)[J₀(ks) − 1] = e_r e_s + e_s`, again a symmetric product plus column sums.
//!
//! **Contact region.** For `r < 1`, `H = (r² − 1)/2 + H(1)`: `Ĥ_c(k) = H(1) J₁(k)/k − J₂(k)/k²`
//! and `V_c = H(1)/2 − 1/8`, in closed form; the stress is
//! `Σ_R(r) = Σ_k C_{rk} H_k + c(r) H(1) + d(r)` at any `r`, inside or outside.
//!
//! **Limits.** As `T → ∞` at fixed `H`, `Σ_R(r) = (π V/T³) ∫_0^∞ (P − q) q dq + O(T⁻⁵)`; with
//! `V = 0` (the incompressible layer), `Σ_R → (π Ĥ₂/T⁵) ∫_0^∞ (P − q) q³ dq`,
//! `Ĥ₂ = −¼∫ H s³ ds`.

use crate::error::{Error, Result};
use crate::mesh::Grid;
use crate::model::layer::{gauss_legendre_rule, Base, LayerResponse};
use crate::numerics::avx2_dispatch;
use std::f64::consts::PI;
use std::sync::OnceLock;

/// Upper end of the rule in `q = kT`: `P(q) − q` decays like `q³e^{−2q}` (`q⁴e^{−2q}` is below
/// 1e-16 here; measured: the kernel is unchanged to rounding from 22 on, module docs).
pub const Q_MAX: f64 = 25.0;

/// Gauss–Legendre points per panel of the rule in `q` (the narrow panels; [`WIDE_PANEL_POINTS`]
/// for the wide ones, whichever kind takes fewer nodes, [`AxisymmetricLayer::rule`]).
const PANEL_POINTS: usize = 48;

/// Gauss–Legendre points per wide panel: per node they integrate a larger phase
/// ([`WIDE_PANEL_PHASE`]/128 = 1.33 against 45/48 = 0.94), so that where the strip of
/// analyticity of `P − q` allows panels of width ≳ 2 (every layer but the nearly incompressible
/// compressible ones) the rule has ~0.7 of the nodes.
const WIDE_PANEL_POINTS: usize = 128;

/// The half phase `(r + s) Δq/(2T)` of the oscillation on one panel of the rule in `q`: 48-point
/// Gauss–Legendre integrates `cos(ω x)` on `[−1, 1]` with an error `~J₉₆(ω)`, about 1e-21 at
/// `ω = 45` (Debye: `J_ν(ν sech α) ~ e^{−ν(α − tanh α)}`), which leaves a margin for the smooth
/// factor (measured: the kernel is unchanged to rounding up to 55, module docs).
const PANEL_PHASE: f64 = 45.0;

/// The half phase of a wide panel: `J₂₅₆(170)` = 1.0e-26, below the narrow panels' `J₉₆(45)` =
/// 3.0e-23 (mpmath).
const WIDE_PANEL_PHASE: f64 = 170.0;

/// The step from which a grid's rule is the relaxed one ([`RELAXED_Q_MAX`],
/// `RELAXED_PANEL_PHASE`): at steps ≥ 0.35 the sinc discretisation's own error is ~1e-7 or
/// more (the scan grid of step × 2 that only brackets, the coarse starts of a layered fit),
/// and the full rule's 1e-18 would cost three times the Bessel functions for nothing. The
/// solver's default step (0.2) and the coarse grid of its estimate (0.27) keep the full rule.
pub const RELAXED_RULE_STEP: f64 = 0.35;

/// Upper end of the relaxed rule in `q`: the tail of `∫ (P − q) q J₀ J₀ dq` beyond it is below
/// `q⁴e^{−2q}/2` ≈ 4e-10 of the layer's scale.
pub const RELAXED_Q_MAX: f64 = 16.0;

/// Half phase of the relaxed rule's panels: 48 points integrate `cos(ω x)` with an error
/// `~J₉₆(ω)`, about 1e-14 at `ω = 55` (Debye's form, as for [`PANEL_PHASE`]).
const RELAXED_PANEL_PHASE: f64 = 55.0;

/// Half phase of the relaxed rule's wide panels: `J₂₅₆(190)` = 6.6e-18, below `J₉₆(55)` =
/// 4.4e-16.
const RELAXED_WIDE_PANEL_PHASE: f64 = 190.0;

/// The convergence of a panel for the smooth factor: `p` Gauss–Legendre points on a panel of
/// half-width `a` converge like `ρ^{−2p}` for a singularity at distance `d` from it, with
/// `ln ρ = asinh(d/a)`; the panels are kept to `2p asinh(d/a) ≥ 44.7` (`ρ^{−2p}` ≤ 4e-20),
/// which is what 48 points on a panel of width 1 give for the nearest pole of `P`, `0.2416 i`
/// at ν = 0.49 (the narrowest strip of the supported layers,
/// [`LayerResponse::excess_analyticity`]).
const PANEL_CONVERGENCE: f64 = 44.7;

/// The widest panel of `points` Gauss–Legendre points for a strip of analyticity of half-width
/// `d` ([`PANEL_CONVERGENCE`]): 1.0 for 48 points at ν = 0.49, 2.76 for 128; 15.5 and 42.8 on
/// the incompressible layer (`d` = 3.75), 13.0 and 36 on the sliding one (`d` = π).
fn panel_max(points: usize, d: f64) -> f64 {
    2.0 * d / (PANEL_CONVERGENCE / (2.0 * points as f64)).sinh()
}

/// `Σ (−1)^k (x²/4)^k / (k! (k+n)!) / 2ⁿ = J_n(x)/xⁿ` from the term `skip` on (`|x| ≤ 2`).
fn bessel_series(n: u32, x: f64, skip: usize) -> f64 {
    let y = -0.25 * x * x;
    let mut term = 1.0 / (2f64.powi(n as i32) * (1..=n).map(f64::from).product::<f64>());
    let mut sum = 0.0;
    for k in 0..60usize {
        if k >= skip {
            sum += term;
            if term.abs() <= 1e-18 * sum.abs() {
                break;
            }
        }
        term *= y / ((k + 1) as f64 * (k + 1 + n as usize) as f64);
    }
    sum
}

/// `(J₀(x), J₁(x))` for `x ≥ 0`, to about 1e-16 absolute (relative to the envelope
/// `min(1, √(2/(πx)))`; the argument `x` itself is taken as exact).
///
/// Power series for `x ≤ 2`; Miller's backward recurrence from order `2⌈(x + 40)/2⌉` (where
/// `J_M(x) < 1e-17`), normalised by `J₀ + 2Σ J_{2k} = 1`, for `2 < x ≤ 20`; Hankel's asymptotic
/// expansion beyond (its smallest term is `~e^{−2x}`), with `cos(x − π/4) = (cos x + sin x)/√2`
/// so that no rounded `π/4` is subtracted. Measured against mpmath at 818 points in `[0, 3000]`:
/// at most 2.4e-16 (series), 3.5e-16 (recurrence) and 0.45e-16 of the envelope (asymptotic). No
/// crate of the workspace provides `J₀`, and this is all the module needs.
pub fn bessel_j01(x: f64) -> (f64, f64) {
    let x = x.abs();
    if x <= 2.0 {
        return (bessel_series(0, x, 0), x * bessel_series(1, x, 0));
    }
    if x <= 20.0 {
        let m = 2 * ((x + 40.0) / 2.0).ceil() as usize;
        let two_over_x = 2.0 / x;
        let (mut jp, mut j) = (0.0f64, 1e-30f64);
        let mut norm = 0.0;
        for k in (1..=m).rev() {
            let jm = k as f64 * two_over_x * j - jp;
            jp = j;
            j = jm;
            // j = J_{k−1}
            if (k - 1) % 2 == 0 && k > 1 {
                norm += 2.0 * j;
            }
        }
        norm += j;
        return (j / norm, jp / norm);
    }
    let (s, c) = x.sin_cos();
    let scale = (1.0 / (PI * x)).sqrt();
    let (p0, q0) = hankel_pq(0.0, x);
    let (p1, q1) = hankel_pq(1.0, x);
    // cos(x − π/4) = (c + s)/√2, sin(x − π/4) = (s − c)/√2;
    // cos(x − 3π/4) = (s − c)/√2, sin(x − 3π/4) = −(s + c)/√2
    let j0 = scale * (p0 * (c + s) - q0 * (s - c));
    let j1 = scale * (p1 * (s - c) + q1 * (s + c));
    (j0, j1)
}

/// Hankel's asymptotic series `(P_ν(x), Q_ν(x))` of `J_ν = √(2/(πx)) (P_ν cos ω − Q_ν sin ω)`,
/// `ω = x − νπ/2 − π/4`, summed to the smallest term (`~e^{−2x}`) or 1e-18.
fn hankel_pq(nu: f64, x: f64) -> (f64, f64) {
    let mu = 4.0 * nu * nu;
    let (mut p, mut q) = (1.0, 0.0);
    let mut term = 1.0;
    for k in 1..80usize {
        let odd = (2 * k - 1) as f64;
        let next = term * (mu - odd * odd) / (8.0 * k as f64 * x);
        if next.abs() >= term.abs() {
            break;
        }
        term = next;
        match k % 4 {
            1 => q += term,
            2 => p -= term,
            3 => q -= term,
            _ => p += term,
        }
        if term.abs() < 1e-18 {
            break;
        }
    }
    (p, q)
}

/// Where the piecewise Chebyshev approximation of `J₀` ([`bessel_j0`]) starts: the power series
/// serves below.
const CHEBYSHEV_START: f64 = 2.0;

/// Intervals of the piecewise Chebyshev approximation: `[2 + 2i, 4 + 2i]`, `i < CHEBYSHEV_PIECES`
/// (up to `x = 130`; Hankel's expansion with a fixed number of terms serves beyond).
const CHEBYSHEV_PIECES: usize = 64;

/// The end of the Chebyshev pieces.
const CHEBYSHEV_END: f64 = CHEBYSHEV_START + 2.0 * CHEBYSHEV_PIECES as f64;

/// Coefficients per Chebyshev piece (degree 15): on a piece of half-width 1 the coefficients of
/// `J₀` decay like `2J_k(1) ~ 2^{1−k}/k!`, `~1e-18` at `k = 16`.
const CHEBYSHEV_LEN: usize = 16;

/// Terms of the power series `J₀(x) = Σ_k (−x²/4)^k/(k!)²` for `x ≤ 2` (`1/(14!)² = 1.3e-22`).
const SERIES_LEN: usize = 14;

/// Terms of each of Hankel's `P₀(x) = Σ_k (−1)^k a_{2k} x^{−2k}` and
/// `Q₀(x) = −Σ_k (−1)^k a_{2k+1} x^{−2k−1}`, `a_k = ((2k−1)!!)²/(k! 8^k)`, for `x ≥ 130`: the
/// first term left out, `a_{10}/130^{10}`, is 8e-20.
const HANKEL_LEN: usize = 5;

/// Terms of Hankel's `P₀`, `Q₀` kept by the rows of the rule ([`j0_row_panels`]) on panels
/// whose arguments start at [`HANKEL_PANEL_START`] or beyond: the error of the series to `k`
/// terms of each, against mpmath's `J₀` and `Y₀`, is below 3e-17 of the envelope for
/// `x ≥ 25, 30, 40, 60, 130` with `k = 9, 8, 7, 6, 5` ([`hankel_terms`]).
const HANKEL_PANEL_LEN: usize = 9;

/// The smallest argument of a panel that takes Hankel's expansion in [`j0_row_panels`].
const HANKEL_PANEL_START: f64 = 25.0;

/// Terms of Hankel's expansion for arguments from `x` on (`x ≥` [`HANKEL_PANEL_START`]; see
/// [`HANKEL_PANEL_LEN`]).
fn hankel_terms(x: f64) -> usize {
    if x > CHEBYSHEV_END {
        HANKEL_LEN
    } else if x >= 60.0 {
        6
    } else if x >= 40.0 {
        7
    } else if x >= 30.0 {
        8
    } else {
        HANKEL_PANEL_LEN
    }
}

/// `π/4` in three parts of 33, 33 and 53 bits (`π/4 − Σ ≈ −5e-38`): `m·PIO4_HI` and `m·PIO4_MID`
/// are exact for integers `m < 2^20`, so `x − m π/4` is reduced without cancellation error.
const PIO4_HI: f64 = 0.785_398_163_367_062_8; // 0x3fe921fb54400000
const PIO4_MID: f64 = 3.038_550_253_151_983e-11; // 0x3dc0b4611a600000
const PIO4_LO: f64 = 1.011_133_124_397_975_3e-21; // 0x3b93198a2e037073

/// The tables of the fast `J₀` ([`bessel_j0`]), built once from the accurate [`bessel_j01`].
struct J0Tables {
    /// `1/(k!)²`.
    series: [f64; SERIES_LEN],
    /// Chebyshev coefficients `c_k` of `J₀(3 + 2i + t) = Σ_k c_k T_k(t)`, `t ∈ [−1, 1]`, with `c_0`
    /// already halved.
    chebyshev: Vec<[f64; CHEBYSHEV_LEN]>,
    /// `(−1)^k a_{2k}` and `−(−1)^k a_{2k+1}`: `P₀ = Σ p_k y^k`, `Q₀ = Σ q_k y^k / x`,
    /// `y = x^{−2}`, to [`HANKEL_PANEL_LEN`] terms ([`j0_row_panels`] from `x ≥ 25`), of which
    /// [`bessel_j0`] beyond 130 takes the first [`HANKEL_LEN`].
    hankel: ([f64; HANKEL_PANEL_LEN], [f64; HANKEL_PANEL_LEN]),
}

/// Sample points per Chebyshev piece: four times the coefficients kept, so that the discrete
/// transform is a least-squares fit that averages the rounding of the reference values (≲ 3.5e-16)
/// rather than interpolating it.
const CHEBYSHEV_SAMPLES: usize = 4 * CHEBYSHEV_LEN;

fn j0_tables() -> &'static J0Tables {
    static TABLES: OnceLock<J0Tables> = OnceLock::new();
    TABLES.get_or_init(|| {
        let mut series = [0.0; SERIES_LEN];
        let mut factorial = 1.0f64;
        for (k, c) in series.iter_mut().enumerate() {
            if k > 0 {
                factorial *= k as f64;
            }
            *c = 1.0 / (factorial * factorial);
        }
        let m = CHEBYSHEV_SAMPLES;
        // cos(π p/(2m)) with the integer p reduced to [0, m] first: cos(k θ_j) for k up to 15
        // from a rounded k θ_j would carry errors up to 5e-15
        let cos_quarter = |p: usize| {
            let p = p % (4 * m);
            let (p, sign) = if p > 2 * m {
                (4 * m - p, 1.0)
            } else {
                (p, 1.0)
            };
            let (p, sign) = if p > m { (2 * m - p, -sign) } else { (p, sign) };
            sign * (PI * p as f64 / (2 * m) as f64).cos()
        };
        let chebyshev = (0..CHEBYSHEV_PIECES)
            .map(|i| {
                let centre = CHEBYSHEV_START + 1.0 + 2.0 * i as f64;
                // J₀(c + t_j) from the sample at the rounded x_j = c ⊕ t_j, moved by the exact
                // δ_j = t_j − (x_j − c) along J₀' = −J₁ (|δ_j| ≤ 2^{−46} at c ≤ 129: the rounding
                // of x_j would otherwise cost |J₁| δ_j, up to 2e-15 of the envelope)
                let values: Vec<f64> = (0..m)
                    .map(|j| {
                        let t = cos_quarter(2 * j + 1);
                        let x = centre + t;
                        let (j0, j1) = bessel_j01(x);
                        j0 - j1 * (t - (x - centre))
                    })
                    .collect();
                let mut c = [0.0; CHEBYSHEV_LEN];
                for (k, ck) in c.iter_mut().enumerate() {
                    let sum: f64 = values
                        .iter()
                        .enumerate()
                        .map(|(j, v)| v * cos_quarter(k * (2 * j + 1)))
                        .sum();
                    *ck = 2.0 * sum / m as f64;
                }
                c[0] *= 0.5;
                // to the monomial basis (Horner is more accurate than Clenshaw near t = ±1): the
                // coefficients of T_k are integers, exact in f64 for k < 16
                let mut t_prev = [0.0f64; CHEBYSHEV_LEN];
                let mut t_cur = [0.0f64; CHEBYSHEV_LEN];
                t_prev[0] = 1.0;
                t_cur[1] = 1.0;
                let mut terms = vec![t_prev, t_cur];
                for _ in 2..CHEBYSHEV_LEN {
                    let mut next = [0.0f64; CHEBYSHEV_LEN];
                    for j in 0..CHEBYSHEV_LEN {
                        let up = if j > 0 { 2.0 * t_cur[j - 1] } else { 0.0 };
                        next[j] = up - t_prev[j];
                    }
                    t_prev = t_cur;
                    t_cur = next;
                    terms.push(next);
                }
                let mut monomial = [0.0f64; CHEBYSHEV_LEN];
                for (j, mj) in monomial.iter_mut().enumerate() {
                    // smallest terms first
                    *mj = (0..CHEBYSHEV_LEN).rev().map(|k| c[k] * terms[k][j]).sum();
                }
                monomial
            })
            .collect();
        let (mut p, mut q) = ([0.0; HANKEL_PANEL_LEN], [0.0; HANKEL_PANEL_LEN]);
        let mut a = 1.0f64;
        for k in 0..2 * HANKEL_PANEL_LEN {
            if k > 0 {
                let odd = (2 * k - 1) as f64;
                a *= odd * odd / (8.0 * k as f64);
            }
            let sign = if (k / 2) % 2 == 0 { 1.0 } else { -1.0 };
            if k % 2 == 0 {
                p[k / 2] = sign * a;
            } else {
                q[k / 2] = -sign * a;
            }
        }
        J0Tables {
            series,
            chebyshev,
            hankel: (p, q),
        }
    })
}

/// `(cos(x − π/4), sin(x − π/4))` for `0 ≤ x < 2^19`: `x = (2n + 1)π/4 + r`, `|r| ≤ π/4`, and
/// Taylor polynomials of `cos r`, `sin r` (to `r^18`, `r^17`: the first terms left out are below
/// 1e-19 at `π/4`).
#[inline(always)]
fn cos_sin_shifted(x: f64) -> (f64, f64) {
    // n = round(2x/π − 1/2) = ⌊2x/π⌋ (x > 0), kept in floating point (exact below 2^52, and
    // without a conversion to an integer, so that lanes of it vectorise)
    let n = (x * std::f64::consts::FRAC_2_PI).trunc();
    let m = 2.0 * n + 1.0;
    let r = ((x - m * PIO4_HI) - m * PIO4_MID) - m * PIO4_LO;
    let z = r * r;
    // 1/k! for the even and odd k
    const C: [f64; 9] = [
        -1.0 / 2.0,
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40_320.0,
        -1.0 / 3_628_800.0,
        1.0 / 479_001_600.0,
        -1.0 / 87_178_291_200.0,
        1.0 / 20_922_789_888_000.0,
        -1.0 / 6_402_373_705_728_000.0,
    ];
    const S: [f64; 8] = [
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5_040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
        -1.0 / 1_307_674_368_000.0,
        1.0 / 355_687_428_096_000.0,
    ];
    let mut c = C[8];
    for &k in C[..8].iter().rev() {
        c = c * z + k;
    }
    let cos = 1.0 + z * c;
    let mut s = S[7];
    for &k in S[..7].iter().rev() {
        s = s * z + k;
    }
    let sin = r + r * z * s;
    // the quadrant n mod 4 without branches: (cos, sin), (−sin, cos), (−cos, −sin), (sin, −cos)
    // (exact selections and sign changes, the same values as a `match`, which keeps the lanes
    // of `j0_row` from vectorising: 15.3 against 12.0 ns per entry with AVX2)
    let quadrant = n - 4.0 * (0.25 * n).trunc();
    let odd = quadrant == 1.0 || quadrant == 3.0;
    let (a, b) = if odd { (sin, cos) } else { (cos, sin) };
    let first = if quadrant == 1.0 || quadrant == 2.0 {
        -a
    } else {
        a
    };
    let second = if quadrant >= 2.0 { -b } else { b };
    (first, second)
}

/// `J₀(x)` by the tables (the body of [`bessel_j0`]); `x ≥ 0`.
#[inline]
fn j0_with(tables: &J0Tables, x: f64) -> f64 {
    if x <= CHEBYSHEV_START {
        let y = -0.25 * x * x;
        let mut s = tables.series[SERIES_LEN - 1];
        for &c in tables.series[..SERIES_LEN - 1].iter().rev() {
            s = s * y + c;
        }
        return s;
    }
    if x <= CHEBYSHEV_END {
        let i = (((x - CHEBYSHEV_START) * 0.5) as usize).min(CHEBYSHEV_PIECES - 1);
        let t = x - (CHEBYSHEV_START + 1.0 + 2.0 * i as f64);
        let c = &tables.chebyshev[i];
        let mut p = c[CHEBYSHEV_LEN - 1];
        for &ck in c[..CHEBYSHEV_LEN - 1].iter().rev() {
            p = p * t + ck;
        }
        return p;
    }
    let inv = 1.0 / x;
    let y = inv * inv;
    let (hp, hq) = (
        &tables.hankel.0[..HANKEL_LEN],
        &tables.hankel.1[..HANKEL_LEN],
    );
    let (mut p, mut q) = (hp[HANKEL_LEN - 1], hq[HANKEL_LEN - 1]);
    for k in (0..HANKEL_LEN - 1).rev() {
        p = p * y + hp[k];
        q = q * y + hq[k];
    }
    let (c, s) = cos_sin_shifted(x);
    (std::f64::consts::FRAC_2_PI * inv).sqrt() * (p * c - q * inv * s)
}

/// Hankel's `P₀`, `Q₀·x` at `y = x^{−2}` for `L` arguments with the coefficients `hp`, `hq`
/// (one length): Horner term by term across the lanes, so that the inner loop over the lanes
/// vectorises and the `L` chains overlap.
#[inline(always)]
fn hankel_pq_lanes<const L: usize>(y: &[f64; L], hp: &[f64], hq: &[f64]) -> ([f64; L], [f64; L]) {
    let terms = hp.len();
    let (mut p, mut q) = ([hp[terms - 1]; L], [hq[terms - 1]; L]);
    for k in (0..terms - 1).rev() {
        for l in 0..L {
            p[l] = p[l] * y[l] + hp[k];
            q[l] = q[l] * y[l] + hq[k];
        }
    }
    (p, q)
}

/// Lanes of [`j0_row`]: independent evaluations interleaved, so that their Horner chains overlap.
const LANES: usize = 8;

/// Which form of [`j0_with`] serves `x`: 0 the power series, 1 the Chebyshev pieces, 2 Hankel.
#[inline]
fn j0_form(x: f64) -> u8 {
    if x <= CHEBYSHEV_START {
        0
    } else if x <= CHEBYSHEV_END {
        1
    } else {
        2
    }
}

/// [`j0_with`] (or, with `minus_one`, [`j0_minus_1_with`]) at [`LANES`] arguments that share
/// one form: the same operations on each argument, interleaved (bit-identical to the scalar
/// forms; [`LANES`] independent Horner chains keep the floating-point units busy where one chain
/// waits on its own latency).
#[inline(always)]
fn j0_lanes(tables: &J0Tables, x: &[f64; LANES], minus_one: bool) -> [f64; LANES] {
    let form = j0_form(x[0]);
    if x.iter().any(|&v| j0_form(v) != form) {
        return x.map(|v| {
            if minus_one {
                j0_minus_1_with(tables, v)
            } else {
                j0_with(tables, v)
            }
        });
    }
    match form {
        0 => {
            let y = x.map(|v| -0.25 * v * v);
            let mut s = [tables.series[SERIES_LEN - 1]; LANES];
            let first = usize::from(minus_one);
            for &c in tables.series[first..SERIES_LEN - 1].iter().rev() {
                for l in 0..LANES {
                    s[l] = s[l] * y[l] + c;
                }
            }
            if minus_one {
                for l in 0..LANES {
                    s[l] *= y[l];
                }
            }
            s
        }
        1 => {
            let mut t = [0.0; LANES];
            let mut c = [&tables.chebyshev[0]; LANES];
            for l in 0..LANES {
                let i = (((x[l] - CHEBYSHEV_START) * 0.5) as usize).min(CHEBYSHEV_PIECES - 1);
                t[l] = x[l] - (CHEBYSHEV_START + 1.0 + 2.0 * i as f64);
                c[l] = &tables.chebyshev[i];
            }
            let mut p = [0.0; LANES];
            for l in 0..LANES {
                p[l] = c[l][CHEBYSHEV_LEN - 1];
            }
            for k in (0..CHEBYSHEV_LEN - 1).rev() {
                for l in 0..LANES {
                    p[l] = p[l] * t[l] + c[l][k];
                }
            }
            if minus_one {
                p.map(|v| v - 1.0)
            } else {
                p
            }
        }
        _ => {
            let inv = x.map(|v| 1.0 / v);
            let y = inv.map(|v| v * v);
            let (p, q) = hankel_pq_lanes(
                &y,
                &tables.hankel.0[..HANKEL_LEN],
                &tables.hankel.1[..HANKEL_LEN],
            );
            let mut out = [0.0; LANES];
            for l in 0..LANES {
                let (c, s) = cos_sin_shifted(x[l]);
                out[l] =
                    (std::f64::consts::FRAC_2_PI * inv[l]).sqrt() * (p[l] * c - q[l] * inv[l] * s);
                if minus_one {
                    out[l] -= 1.0;
                }
            }
            out
        }
    }
}

avx2_dispatch! {
    /// Appends `J₀(q_i s/T)` (or `J₀ − 1`) for every `q_i` to `out`: [`j0_lanes`] on groups of
    /// consecutive arguments, the scalar form on the rest (bit-identical to it throughout).
    fn j0_row(
        tables: &J0Tables,
        q: &[f64],
        s: f64,
        t: f64,
        minus_one: bool,
        out: &mut Vec<f64>,
    ) {
        j0_row_lanes(tables, q, s, t, minus_one, out)
    }
}

/// The body of [`j0_row`].
#[inline(always)]
fn j0_row_lanes(tables: &J0Tables, q: &[f64], s: f64, t: f64, minus_one: bool, out: &mut Vec<f64>) {
    let chunks = q.chunks_exact(LANES);
    let rest = chunks.remainder();
    for c in chunks {
        let x: [f64; LANES] = std::array::from_fn(|l| c[l] * s / t);
        out.extend_from_slice(&j0_lanes(tables, &x, minus_one));
    }
    out.extend(rest.iter().map(|&qi| {
        if minus_one {
            j0_minus_1_with(tables, qi * s / t)
        } else {
            j0_with(tables, qi * s / t)
        }
    }));
}

avx2_dispatch! {
    /// Appends `J₀(q_i s/T)` (or `J₀ − 1`) at the nodes of `rule` to `out`. A panel whose
    /// arguments all lie beyond [`HANKEL_PANEL_START`] takes Hankel's expansion (to
    /// [`hankel_terms`] terms, 5 beyond 130 as [`bessel_j0`], up to 9 from 25) with its phase by
    /// angle addition: on panel `p` the arguments are `x = A_p + B g_k` (`g_k` the
    /// Gauss–Legendre nodes on `[−1, 1]`, `B = h s/(2T)` the row's half panel phase, `A_p` the
    /// panel's centre times `s/T`), so `cos(x − π/4)` and `sin(x − π/4)` are `cos(A_p − π/4)`,
    /// `sin(A_p − π/4)` (one reduction per panel) rotated by `cos(B g_k)`, `sin(B g_k)` (one
    /// pair per panel point, per row, by [`cos_sin_shifted`] turned back by π/4), and `1/x`,
    /// `√(2/(πx))` are the rule's `1/q_i`, `√(2/(π q_i))` times `T/s`, `√(T/s)`: no reduction,
    /// division or square root per entry. The values differ from [`j0_with`] at `x` by the
    /// rounding of the phase, `~ε x` times the envelope, as `x = q_i s/T` itself is rounded, and
    /// below 130 by the error of `j0_with`'s Chebyshev pieces
    /// (`panel_rows_match_the_scalar_forms`). The other panels are [`j0_row`]'s lanes, bit for
    /// bit.
    fn j0_row_panels(
        tables: &J0Tables,
        rule: &Rule,
        s: f64,
        t: f64,
        minus_one: bool,
        out: &mut Vec<f64>,
    ) {
        if rule.points == WIDE_PANEL_POINTS {
            j0_row_by_panels::<WIDE_PANEL_POINTS>(tables, rule, s, t, minus_one, out)
        } else {
            j0_row_by_panels::<PANEL_POINTS>(tables, rule, s, t, minus_one, out)
        }
    }
}

/// The body of [`j0_row_panels`] for panels of `P` points (`P` = `rule.points`).
#[inline(always)]
fn j0_row_by_panels<const P: usize>(
    tables: &J0Tables,
    rule: &Rule,
    s: f64,
    t: f64,
    minus_one: bool,
    out: &mut Vec<f64>,
) {
    debug_assert_eq!(rule.points, P);
    let nodes = gauss_legendre_rule(P);
    let half_phase = 0.5 * rule.width * s / t;
    let (ratio, root) = (t / s, (t / s).sqrt());
    // cos(B g_k), sin(B g_k), formed for the first Hankel panel of the row
    let (mut cos_turn, mut sin_turn) = ([0.0f64; P], [0.0f64; P]);
    let mut turned = false;
    for (p, q) in rule.q.chunks_exact(P).enumerate() {
        // the panel's smallest argument (the Gauss–Legendre nodes run from +1 to −1)
        let start = q[0].min(q[P - 1]) * s / t;
        if start < HANKEL_PANEL_START {
            j0_row_lanes(tables, q, s, t, minus_one, out);
            continue;
        }
        let terms = hankel_terms(start);
        let (hp, hq) = (&tables.hankel.0[..terms], &tables.hankel.1[..terms]);
        if !turned {
            // (cos x, sin x) from cos(x − π/4), sin(x − π/4) turned by π/4: a branch-free loop
            // that vectorises (libm's `sin_cos` here took 6 % of a layered solve with 128-point
            // panels); |x| < 2^19, and sin(−x) = −sin x
            for k in 0..P {
                let g = nodes[k].0;
                let (c, sn) = cos_sin_shifted(half_phase * g.abs());
                cos_turn[k] = (c - sn) * std::f64::consts::FRAC_1_SQRT_2;
                let sin = (c + sn) * std::f64::consts::FRAC_1_SQRT_2;
                sin_turn[k] = if g < 0.0 { -sin } else { sin };
            }
            turned = true;
        }
        let centre = (p as f64 + 0.5) * rule.width * s / t;
        let (ca, sa) = cos_sin_shifted(centre);
        let range = p * P..(p + 1) * P;
        let (inverse, amplitude) = (&rule.inverse[range.clone()], &rule.amplitude[range]);
        let inv: [f64; P] = std::array::from_fn(|k| inverse[k] * ratio);
        let y: [f64; P] = std::array::from_fn(|k| inv[k] * inv[k]);
        let (pk, qk) = hankel_pq_lanes(&y, hp, hq);
        let mut values = [0.0; P];
        for k in 0..P {
            let (cb, sb) = (cos_turn[k], sin_turn[k]);
            let c = ca * cb - sa * sb;
            let sn = sa * cb + ca * sb;
            let v = amplitude[k] * root * (pk[k] * c - qk[k] * inv[k] * sn);
            values[k] = if minus_one { v - 1.0 } else { v };
        }
        out.extend_from_slice(&values);
    }
}

/// `J₀` at every `q_i s/T` (`j0_row`; for the module's tests and benchmarks).
pub fn bessel_j0_row(q: &[f64], s: f64, t: f64, minus_one: bool) -> Vec<f64> {
    let mut out = Vec::with_capacity(q.len());
    j0_row(j0_tables(), q, s, t, minus_one, &mut out);
    out
}

/// `J₀(x)` to about 2e-16 of the envelope `min(1, √(2/(πx)))`, fast (the `n × N` tables of the
/// layer's operator are made of it): the power series `Σ (−x²/4)^k/(k!)²` (14 terms) for
/// `x ≤ 2`; for `2 < x ≤ 130` Chebyshev polynomials of degree 15 on pieces `[2 + 2i, 4 + 2i]`,
/// fitted once (least squares on 64 Chebyshev points per piece) to the accurate [`bessel_j01`];
/// beyond, Hankel's expansion `J₀ = √(2/(πx)) [P₀ cos(x − π/4) − Q₀ sin(x − π/4)]` with five
/// terms of each of `P₀`, `Q₀` in `1/x²` and `x − π/4` reduced by a three-part `π/4`. Checked
/// against [`bessel_j01`] and mpmath (module tests).
pub fn bessel_j0(x: f64) -> f64 {
    j0_with(j0_tables(), x.abs())
}

/// `J₀(x) − 1`, without cancellation at small `x` (the series from its second term for `x ≤ 2`).
pub fn bessel_j0_minus_1(x: f64) -> f64 {
    j0_minus_1_with(j0_tables(), x.abs())
}

#[inline]
fn j0_minus_1_with(tables: &J0Tables, x: f64) -> f64 {
    if x <= CHEBYSHEV_START {
        let y = -0.25 * x * x;
        let mut s = tables.series[SERIES_LEN - 1];
        for &c in tables.series[1..SERIES_LEN - 1].iter().rev() {
            s = s * y + c;
        }
        return s * y;
    }
    j0_with(tables, x) - 1.0
}

/// `(J₁(x)/x, J₂(x)/x²)`, and the same minus their values `1/2`, `1/8` at `x = 0`, without
/// cancellation: the Hankel transform of the contact's shape is `H(1)J₁(k)/k − J₂(k)/k²`.
pub fn bessel_contact_factors(x: f64) -> [f64; 4] {
    if x.abs() <= 2.0 {
        [
            bessel_series(1, x, 0),
            bessel_series(2, x, 0),
            bessel_series(1, x, 1),
            bessel_series(2, x, 1),
        ]
    } else {
        let (j0, j1) = bessel_j01(x);
        let a = j1 / x;
        let b = (2.0 * a - j0) / (x * x);
        [a, b, a - 0.5, b - 0.125]
    }
}

/// Gauss–Legendre nodes and weights on `[a, b]` in panels no wider than `width` (24 points
/// each), for outside parts given as functions ([`AxisymmetricLayer::discretise`]).
pub fn gauss_legendre_panels(a: f64, b: f64, width: f64) -> (Vec<f64>, Vec<f64>) {
    let panels = ((b - a) / width).ceil().max(1.0) as usize;
    let h = (b - a) / panels as f64;
    let mut nodes = Vec::with_capacity(panels * PANEL_POINTS);
    let mut weights = Vec::with_capacity(panels * PANEL_POINTS);
    for p in 0..panels {
        let lo = a + p as f64 * h;
        for &(x, w) in gauss_legendre_rule(PANEL_POINTS) {
            nodes.push(lo + 0.5 * h * (1.0 + x));
            weights.push(0.5 * h * w);
        }
    }
    (nodes, weights)
}

/// The rule in `q = kT` for radii up to `reach`: nodes `q_i` and `W_i = ω_i (P(q_i) − q_i) q_i`.
#[derive(Clone, Debug)]
struct Rule {
    q: Vec<f64>,
    w: Vec<f64>,
    /// The width of its panels (`points` nodes each, from `q = 0`).
    width: f64,
    /// Gauss–Legendre points per panel ([`PANEL_POINTS`] or [`WIDE_PANEL_POINTS`]).
    points: usize,
    /// `1/q_i` and `√(2/(π q_i))`: Hankel's expansion at `x = q_i r/T` from per-row factors
    /// ([`j0_row_panels`]).
    inverse: Vec<f64>,
    amplitude: Vec<f64>,
    reach: f64,
    /// The relaxed rule ([`RELAXED_RULE_STEP`]).
    relaxed: bool,
}

/// The layer under an axisymmetric indenter: `Σ_R` for a given `T`, `ν` and base.
#[derive(Clone, Copy, Debug)]
pub struct AxisymmetricLayer {
    /// `T = t/ℓ`.
    pub thickness: f64,
    /// The layer's response (`ν`, base).
    pub response: &'static LayerResponse,
}

impl AxisymmetricLayer {
    /// The layer of thickness number `T` (in [`crate::model::cylinder_layer::THICKNESS_RANGE`])
    /// with Poisson ratio `ν` and `base`.
    pub fn new(thickness: f64, poisson: f64, base: Base) -> Result<AxisymmetricLayer> {
        let (lo, hi) = crate::model::cylinder_layer::THICKNESS_RANGE;
        crate::error::check_range("T (thickness number t/l)", thickness, lo, hi)?;
        Ok(AxisymmetricLayer {
            thickness,
            response: LayerResponse::get(poisson, base)?,
        })
    }

    /// Whether the layer is the bonded incompressible one (`P ~ p/q²`): its kernel is
    /// regularised and its displacement must have zero volume (module docs).
    pub fn conserves_volume(&self) -> bool {
        self.response.pole() != 0.0
    }

    /// The multiplier `m(k) = π(P(kT) − kT)/T` of `Σ_R` on `Ĥ(k)`.
    pub fn multiplier(&self, k: f64) -> f64 {
        PI / self.thickness * self.response.stiffness_excess(k.abs() * self.thickness)
    }

    /// The rule in `q` for radii (of nodes and of evaluation points) up to `reach`; `relaxed`:
    /// the cheaper rule of the coarse steps ([`RELAXED_RULE_STEP`]). Of the two panel kinds
    /// (48 points with half phases [`PANEL_PHASE`], 128 with [`WIDE_PANEL_PHASE`], each no
    /// wider than [`panel_max`] allows for the layer's strip of analyticity), the one with
    /// fewer nodes; the narrow one on a tie.
    fn rule(&self, reach: f64, relaxed: bool) -> Rule {
        let (q_max, phase, wide_phase) = if relaxed {
            (RELAXED_Q_MAX, RELAXED_PANEL_PHASE, RELAXED_WIDE_PANEL_PHASE)
        } else {
            (Q_MAX, PANEL_PHASE, WIDE_PANEL_PHASE)
        };
        let nodes = |points: usize, phase: f64| points * self.panels(reach, q_max, points, phase).0;
        let (points, phase) = if nodes(WIDE_PANEL_POINTS, wide_phase) < nodes(PANEL_POINTS, phase) {
            (WIDE_PANEL_POINTS, wide_phase)
        } else {
            (PANEL_POINTS, phase)
        };
        let mut rule = self.rule_with(reach, q_max, points, phase);
        rule.relaxed = relaxed;
        rule
    }

    /// The number and width of the panels of `points` nodes on `[0, q_max]`: half phases at
    /// most `phase` for radii up to `reach`, widths at most [`panel_max`].
    fn panels(&self, reach: f64, q_max: f64, points: usize, phase: f64) -> (usize, f64) {
        let reach = reach.max(1.0);
        let d = self.response.excess_analyticity();
        let width = (phase * self.thickness / reach).min(panel_max(points, d));
        let panels = (q_max / width).ceil() as usize;
        (panels, q_max / panels as f64)
    }

    /// The rule up to `q_max` in panels of `points` Gauss–Legendre nodes with half phases at most
    /// `phase` ([`Self::panels`]), for radii up to `reach`.
    fn rule_with(&self, reach: f64, q_max: f64, points: usize, phase: f64) -> Rule {
        let reach = reach.max(1.0);
        let (panels, h) = self.panels(reach, q_max, points, phase);
        let mut q = Vec::with_capacity(panels * points);
        let mut w = Vec::with_capacity(panels * points);
        for p in 0..panels {
            let lo = p as f64 * h;
            for &(x, wt) in gauss_legendre_rule(points) {
                let qi = lo + 0.5 * h * (1.0 + x);
                q.push(qi);
                w.push(0.5 * h * wt * self.response.stiffness_excess(qi) * qi);
            }
        }
        let inverse = q.iter().map(|&qi| 1.0 / qi).collect();
        let amplitude = q
            .iter()
            .map(|&qi| (std::f64::consts::FRAC_2_PI / qi).sqrt())
            .collect();
        Rule {
            q,
            w,
            width: h,
            points,
            inverse,
            amplitude,
            reach,
            relaxed: false,
        }
    }

    /// The basis function of the sums at `q r/T`: `J₀`, or `J₀ − 1` on the incompressible layer.
    fn basis(&self, x: f64) -> f64 {
        if self.conserves_volume() {
            bessel_j0_minus_1(x)
        } else {
            bessel_j0(x)
        }
    }

    /// The pair kernel `k(r, s)` (`k̃` on the incompressible layer), so that
    /// `Σ_R(r) = ∫_0^∞ k(r, s) H(s) s ds`; one rule per call (for checks and single values).
    pub fn kernel(&self, r: f64, s: f64) -> f64 {
        let rule = self.rule(r.max(s), false);
        let t = self.thickness;
        let (mut sum, mut as_) = (0.0, 0.0);
        for (&q, &w) in rule.q.iter().zip(&rule.w) {
            let (br, bs) = (self.basis(q * r / t), self.basis(q * s / t));
            sum += w * br * bs;
            as_ += w * bs;
        }
        if self.conserves_volume() {
            // J₀(kr)[J₀(ks) − 1] = e_r e_s + e_s
            sum += as_;
        }
        PI / t.powi(3) * sum
    }

    /// The discretisation of `Σ_R` on outside nodes `s_k` (radii, any positive values) with
    /// quadrature weights `w_k` (so that `∫ F(s) ds ≈ Σ_k w_k F(s_k)` for the outside part),
    /// for evaluation points up to the radius `reach` (at least the largest node; farther points
    /// cost a new rule, see [`Discretisation::weights_at`]).
    pub fn discretise(&self, nodes: &[f64], weights: &[f64], reach: f64) -> Result<Discretisation> {
        self.discretise_with(nodes, weights, reach, false)
    }

    /// Whether a grid of sinc step `step` uses the relaxed rule ([`RELAXED_RULE_STEP`]).
    pub fn relaxed_at(step: f64) -> bool {
        step >= RELAXED_RULE_STEP
    }

    /// [`Self::discretise`], with the relaxed rule of the coarse steps if `relaxed`
    /// ([`RELAXED_RULE_STEP`]).
    pub fn discretise_with(
        &self,
        nodes: &[f64],
        weights: &[f64],
        reach: f64,
        relaxed: bool,
    ) -> Result<Discretisation> {
        if nodes.len() != weights.len() {
            return Err(Error::Numerical(format!(
                "axisymmetric layer: {} nodes but {} weights",
                nodes.len(),
                weights.len()
            )));
        }
        if let Some(bad) = nodes.iter().find(|s| !(s.is_finite() && **s > 0.0)) {
            return Err(Error::Numerical(format!(
                "axisymmetric layer: node radius {bad} is not positive and finite"
            )));
        }
        let largest = nodes.iter().fold(1.0f64, |m, &s| m.max(s));
        Ok(self.discretise_on(nodes, weights, self.rule(largest.max(reach), relaxed)))
    }

    /// [`Self::discretise_with`] on a given rule (nodes and weights checked by the caller).
    fn discretise_on(&self, nodes: &[f64], weights: &[f64], rule: Rule) -> Discretisation {
        let basis = self.basis_table(&rule, nodes);
        // the column sums, which only the incompressible layer's kernel takes
        let a = if self.conserves_volume() {
            basis
                .chunks_exact(rule.q.len().max(1))
                .map(|row| dot(row, &rule.w))
                .collect()
        } else {
            Vec::new()
        };
        let (contact, moment) = rule
            .q
            .iter()
            .map(|&q| {
                let [j1x, j2x2, j1x_m, j2x2_m] = bessel_contact_factors(q / self.thickness);
                if self.conserves_volume() {
                    ((j1x_m, j2x2_m), j1x)
                } else {
                    ((j1x, j2x2), j1x)
                }
            })
            .unzip();
        Discretisation {
            layer: *self,
            rule,
            nodes: nodes.to_vec(),
            weights: weights.to_vec(),
            basis,
            a,
            contact,
            moment,
        }
    }

    /// [`Self::discretise`] on the solver's sinc grid: nodes `r_k = 1 + ξ_k`, trapezoidal
    /// weights `h X'_k` in the grid's `t` (as [`crate::model::cylinder_layer`] uses them); the
    /// relaxed rule at steps from [`RELAXED_RULE_STEP`] on.
    pub fn on_grid(&self, grid: &Grid) -> Result<Discretisation> {
        let nodes: Vec<f64> = grid.gap.iter().map(|&xi| 1.0 + xi).collect();
        let weights: Vec<f64> = (0..grid.len())
            .map(|k| grid.step * grid.jacobian(k))
            .collect();
        let reach = nodes.iter().fold(1.0f64, |m, &s| m.max(s));
        self.discretise_with(&nodes, &weights, reach, Self::relaxed_at(grid.step))
    }

    /// `n × N` row-major table of the basis at `q_i s_l/T`.
    fn basis_table(&self, rule: &Rule, radii: &[f64]) -> Vec<f64> {
        let t = self.thickness;
        let tables = j0_tables();
        let mut table = Vec::with_capacity(radii.len() * rule.q.len());
        for &s in radii {
            j0_row_panels(tables, rule, s, t, self.conserves_volume(), &mut table);
        }
        table
    }
}

/// `Σ a_i b_i` with four accumulators (vectorisable; the order is fixed, so results are
/// reproducible).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0f64; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        acc[0] += x[0] * y[0];
        acc[1] += x[1] * y[1];
        acc[2] += x[2] * y[2];
        acc[3] += x[3] * y[3];
    }
    let tail: f64 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// The dense weights of `Σ_R` at the nodes:
/// `Σ_R(r_j) ≈ Σ_k matrix[j n + k] H_k + edge[j] H(1) + own[j]`.
#[derive(Clone, Debug)]
pub struct NodeWeights {
    /// Number of nodes `n`.
    pub n: usize,
    /// `C[j, k] = w_k s_k k(r_j, s_k)`, row-major `n × n`.
    pub matrix: Vec<f64>,
    /// `c_j`: the coefficient of `H(1)` (the contact region's uniform part).
    pub edge: Vec<f64>,
    /// `d_j`: the stress of the contact region's shape `(r² − 1)/2`.
    pub own: Vec<f64>,
}

/// The weights of `Σ_R` at one radius: `Σ_R(r) ≈ Σ_k row[k] H_k + edge H(1) + own`.
#[derive(Clone, Debug)]
pub struct PointWeights {
    /// `w_k s_k k(r, s_k)`.
    pub row: Vec<f64>,
    /// The coefficient of `H(1)`.
    pub edge: f64,
    /// The stress of the contact's shape.
    pub own: f64,
}

/// `Σ_R` discretised on a set of outside nodes ([`AxisymmetricLayer::discretise`]): the rule in
/// `q`, the table of `J₀` (or `J₀ − 1`) at the nodes, and their sums.
#[derive(Clone, Debug)]
pub struct Discretisation {
    layer: AxisymmetricLayer,
    rule: Rule,
    nodes: Vec<f64>,
    weights: Vec<f64>,
    basis: Vec<f64>,
    /// `a_l = Σ_i W_i (J₀ − 1)(q_i s_l/T)` on the incompressible layer (empty on the others,
    /// which do not use it).
    a: Vec<f64>,
    /// `(f₁, f₂)` of the contact region at each node of the rule: `Ĥ_c = H(1) f₁ − f₂`
    /// (`J₁(k)/k`, `J₂(k)/k²`, less `1/2`, `1/8` on the incompressible layer, where the kernel
    /// acts on `Ĥ − V`).
    contact: Vec<(f64, f64)>,
    /// `J₁(k)/k` at each node of the rule (`∫_0^1 J₀(kr) r dr`, [`Self::moment_weights`]).
    moment: Vec<f64>,
}

impl Discretisation {
    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether there are no nodes.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Number of nodes `N` of the rule in `q` (the inner dimension of the product).
    pub fn rule_len(&self) -> usize {
        self.rule.q.len()
    }

    /// The node radii.
    pub fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    /// The same discretisation (nodes, weights, the full or relaxed rule) with a rule reaching
    /// `reach` (`O(n N)` Bessel functions: for points beyond [`Self::reach`]).
    pub fn wider(&self, reach: f64) -> Discretisation {
        self.layer
            .discretise_with(&self.nodes, &self.weights, reach, self.rule.relaxed)
            .expect("the nodes were checked")
    }

    fn scale(&self) -> f64 {
        PI / self.layer.thickness.powi(3)
    }

    /// The contact terms `(c, d)` at a radius whose basis row is `b`.
    fn contact_terms(&self, b: &[f64]) -> (f64, f64) {
        let ([c], [d]) = self.contact_sums([b]);
        (self.scale() * c, self.scale() * d)
    }

    /// The sums of [`Self::contact_terms`] (before the scale) of `R` basis rows, each row's in
    /// the rule's order, the rows' sums interleaved so that they do not wait on one another.
    fn contact_sums<const R: usize>(&self, rows: [&[f64]; R]) -> ([f64; R], [f64; R]) {
        let inc = self.layer.conserves_volume();
        let (mut c, mut d) = ([0.0; R], [0.0; R]);
        for (i, (&w, &(f1, f2))) in self.rule.w.iter().zip(&self.contact).enumerate() {
            for r in 0..R {
                let bi = rows[r][i];
                if inc {
                    // J₀(kr)(Ĥ_c − V_c) = (1 + e_r)(Ĥ_c − V_c), e = J₀ − 1
                    c[r] += w * (bi * f1 + f1);
                    d[r] -= w * (bi * f2 + f2);
                } else {
                    c[r] += w * bi * f1;
                    d[r] -= w * bi * f2;
                }
            }
        }
        (c, d)
    }

    /// The basis scaled by the rule's weights times `scale` ([`Self::scale`]; the left factor
    /// `B D` of [`Self::node_weights`]: the same products `b (scale w)` as element by element) and
    /// [`Self::contact_terms`] of every node's row, in one pass over the basis, four rows at a
    /// time ([`Self::contact_sums`]: each row's two sums in the same order as one row's, bit for
    /// bit).
    fn scaled_rows_and_contact_terms(&self, scale: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        const ROWS: usize = 4;
        let (n, nq) = (self.len(), self.rule_len());
        let (mut edge, mut own) = (vec![0.0; n], vec![0.0; n]);
        if nq == 0 {
            return (Vec::new(), edge, own);
        }
        let weights: Vec<f64> = self.rule.w.iter().map(|&w| scale * w).collect();
        let mut scaled = Vec::with_capacity(self.basis.len());
        let mut blocks = self.basis.chunks_exact(ROWS * nq);
        for (k, block) in blocks.by_ref().enumerate() {
            let rows: [&[f64]; ROWS] = std::array::from_fn(|r| &block[r * nq..(r + 1) * nq]);
            for row in rows {
                scaled.extend(row.iter().zip(&weights).map(|(&b, &w)| b * w));
            }
            let (c, d) = self.contact_sums(rows);
            for r in 0..ROWS {
                (edge[k * ROWS + r], own[k * ROWS + r]) = (scale * c[r], scale * d[r]);
            }
        }
        let done = n - blocks.remainder().len() / nq;
        for (j, row) in blocks.remainder().chunks_exact(nq).enumerate() {
            scaled.extend(row.iter().zip(&weights).map(|(&b, &w)| b * w));
            (edge[done + j], own[done + j]) = self.contact_terms(row);
        }
        (scaled, edge, own)
    }

    /// The dense weights at the nodes themselves (the nodes are also the evaluation points):
    /// one `n × N × n` product, half of it by symmetry.
    pub fn node_weights(&self) -> NodeWeights {
        let n = self.len();
        let nq = self.rule_len();
        let scale = self.scale();
        let inc = self.layer.conserves_volume();
        // (B D) Bᵀ by one dense product (faer), scaled by π/T³; the scaled rows and the contact
        // terms in one pass over the basis
        let (scaled, edge, own) = self.scaled_rows_and_contact_terms(scale);
        let mut kernel = vec![0.0; n * n];
        // one triangle (half the multiply-adds), mirrored: exactly symmetric
        crate::linalg::matmul_transpose_upper_add(n, nq, &mut kernel, &scaled, &self.basis);
        for j in 0..n {
            for l in j + 1..n {
                kernel[l * n + j] = kernel[j * n + l];
            }
        }
        if inc {
            // J₀(kr)[J₀(ks) − 1] = e_r e_s + e_s: the column sums a_l
            for row in kernel.chunks_exact_mut(n.max(1)) {
                for (k, &a) in row.iter_mut().zip(&self.a) {
                    *k += scale * a;
                }
            }
        }
        let mut matrix = kernel;
        for row in matrix.chunks_exact_mut(n.max(1)) {
            for ((m, &s), &w) in row.iter_mut().zip(&self.nodes).zip(&self.weights) {
                *m *= w * s;
            }
        }
        NodeWeights {
            n,
            matrix,
            edge,
            own,
        }
    }

    /// The weights of `Σ_R` at any radius `r ≥ 0` (inside or outside the contact). Beyond the
    /// discretisation's reach a finer rule is built for this call (`O(n N)` Bessel functions).
    pub fn weights_at(&self, r: f64) -> PointWeights {
        if r > self.rule.reach {
            return self.wider(r).weights_at(r);
        }
        let t = self.layer.thickness;
        let nq = self.rule_len();
        // the same form of the basis as the nodes' rows (`basis_table`)
        let mut b = Vec::with_capacity(nq);
        j0_row_panels(
            j0_tables(),
            &self.rule,
            r,
            t,
            self.layer.conserves_volume(),
            &mut b,
        );
        let scaled: Vec<f64> = b.iter().zip(&self.rule.w).map(|(b, w)| b * w).collect();
        let inc = self.layer.conserves_volume();
        let scale = self.scale();
        let row = (0..self.len())
            .map(|l| {
                let mut v = dot(&scaled, &self.basis[l * nq..(l + 1) * nq]);
                if inc {
                    v += self.a[l];
                }
                scale * v * self.weights[l] * self.nodes[l]
            })
            .collect();
        let (edge, own) = self.contact_terms(&b);
        PointWeights { row, edge, own }
    }

    /// `Σ_R(r)` for the displacement `H_k` at the nodes and, if given, the contact region
    /// `H = (r² − 1)/2 + H(1)` for `r < 1` (without it, `H = 0` for `r < 1` unless nodes lie
    /// there: a general radial function can be given on nodes covering `[0, ∞)`).
    pub fn stress_at(&self, r: f64, heights: &[f64], edge_height: Option<f64>) -> f64 {
        let w = self.weights_at(r);
        let mut sum = dot(&w.row, heights);
        if let Some(h1) = edge_height {
            sum += w.edge * h1 + w.own;
        }
        sum
    }

    /// The largest radius the rule in `q` resolves (evaluation points farther out need a new
    /// rule, [`Self::weights_at`]).
    pub fn reach(&self) -> f64 {
        self.rule.reach
    }

    /// The weights of `∫ g(k) m(k) [Ĥ(k) (− V)] k dk` for an evaluation factor `g` given at the
    /// nodes of the rule: `J₀(kr)` gives `Σ_R(r)`, `J₁(k)/k` gives `∫_0^1 Σ_R r dr`.
    fn weights_of(&self, g: &[f64]) -> PointWeights {
        let nq = self.rule_len();
        let scaled: Vec<f64> = g.iter().zip(&self.rule.w).map(|(g, w)| g * w).collect();
        let scale = self.scale();
        let row = (0..self.len())
            .map(|l| {
                let v = dot(&scaled, &self.basis[l * nq..(l + 1) * nq]);
                scale * v * self.weights[l] * self.nodes[l]
            })
            .collect();
        let (mut edge, mut own) = (0.0, 0.0);
        for (&sg, &(f1, f2)) in scaled.iter().zip(&self.contact) {
            edge += sg * f1;
            own -= sg * f2;
        }
        PointWeights {
            row,
            edge: scale * edge,
            own: scale * own,
        }
    }

    /// The weights of the moment `∫_0^1 Σ_R(r) r dr` (the layer's part of the load of a
    /// sphere): `weights_of` with `∫_0^1 J₀(kr) r dr = J₁(k)/k`.
    pub fn moment_weights(&self) -> PointWeights {
        self.weights_of(&self.moment)
    }

    /// The transform of a displacement on the rule, premultiplied by the weights:
    /// `a_i = (π/T³) W_i [Σ_l b(q_i s_l/T) w_l s_l H_l + f₁ H(1) − f₂]`, so that
    /// `Σ_R(r) = Σ_i J₀(q_i r/T) a_i` at any `r` up to [`Self::reach`]
    /// ([`Self::stress_from_transform`]); with the sums of the magnitudes of the terms from the
    /// round-off scales `heights_noise`, `edge_noise`.
    pub fn transform(
        &self,
        heights: &[f64],
        heights_noise: &[f64],
        edge_height: f64,
        edge_noise: f64,
    ) -> (Vec<f64>, Vec<f64>) {
        let nq = self.rule_len();
        let scale = self.scale();
        let mut a = vec![0.0; nq];
        let mut m = vec![0.0; nq];
        for l in 0..self.len() {
            let ws = self.weights[l] * self.nodes[l];
            let (h, hm) = (ws * heights[l], (ws * heights_noise[l]).abs());
            let b = &self.basis[l * nq..(l + 1) * nq];
            for ((ai, mi), &bi) in a.iter_mut().zip(m.iter_mut()).zip(b) {
                *ai += bi * h;
                *mi += (bi * hm).abs();
            }
        }
        for (i, &(f1, f2)) in self.contact.iter().enumerate() {
            let w = scale * self.rule.w[i];
            m[i] = (w * (m[i] + (f1 * edge_noise).abs() + f2.abs())).abs();
            a[i] = w * (a[i] + f1 * edge_height - f2);
        }
        (a, m)
    }

    /// `Σ_R(r) = Σ_i J₀(q_i r/T) a_i` from [`Self::transform`], with its magnitude; `None`
    /// beyond [`Self::reach`], where the rule does not resolve `J₀(q r/T)`.
    pub fn stress_from_transform(&self, r: f64, a: &[f64], noise: &[f64]) -> Option<(f64, f64)> {
        if r > self.rule.reach {
            return None;
        }
        let t = self.layer.thickness;
        let (mut sum, mut mag) = (0.0, 0.0);
        for ((&q, &ai), &mi) in self.rule.q.iter().zip(a).zip(noise) {
            let j = bessel_j0(q * r / t);
            sum += j * ai;
            mag += (j * mi).abs();
        }
        Some((sum, mag))
    }

    /// The volume `V = ∫_0^∞ H s ds = Σ_k v_k H_k + H(1)/2 − 1/8` with the quadrature of the
    /// kernel: `(v_k, 1/2, −1/8)`. The incompressible layer needs `V = 0` (module docs).
    pub fn volume_weights(&self) -> (Vec<f64>, f64, f64) {
        let v = self
            .nodes
            .iter()
            .zip(&self.weights)
            .map(|(s, w)| s * w)
            .collect();
        (v, 0.5, -0.125)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `J_n(x) = (1/π)∫_0^π cos(nθ − x sin θ) dθ` by the trapezoidal rule (compensated sum),
    /// exact up to rounding for `N > x/2 + 30` points (the error is `~J_{2N}(x)`); the rounding
    /// of `x sin θ` leaves `~x·1e-16/√N`.
    fn bessel_by_integral(n: i32, x: f64) -> f64 {
        let m = (x / 2.0 + 40.0) as usize;
        let h = PI / m as f64;
        let (mut sum, mut c) = (0.0f64, 0.0f64);
        for i in 0..=m {
            let th = i as f64 * h;
            let w = if i == 0 || i == m { 0.5 } else { 1.0 };
            let y = w * (n as f64 * th - x * th.sin()).cos() - c;
            let t = sum + y;
            c = (t - sum) - y;
            sum = t;
        }
        sum * h / PI
    }

    #[test]
    #[allow(clippy::excessive_precision)] // the mpmath values, quoted to 18 digits as printed
    fn bessel_functions_match_the_integral_representation() {
        let mut worst = [0.0f64; 3];
        let mut x = 0.0;
        // (beyond x ~ 200 the rounding of x sin θ makes the reference the noisier one: there the
        // table below and the comparison with the recurrence decide)
        while x < 200.0 {
            let (j0, j1) = bessel_j01(x);
            let e0 = (j0 - bessel_by_integral(0, x)).abs();
            let e1 = (j1 - bessel_by_integral(1, x)).abs();
            let region = if x <= 2.0 {
                0
            } else if x <= 20.0 {
                1
            } else {
                2
            };
            worst[region] = worst[region].max(e0).max(e1);
            // absolute; the reference carries ~x·1e-16/√N of rounding (N = x/2 + 40)
            let tol = 1e-15 + 3e-16 * x / (0.5 * x + 40.0).sqrt();
            assert!(e0 < tol && e1 < tol, "x = {x}: J0 {e0:.1e}, J1 {e1:.1e}");
            x += if x < 30.0 { 0.0137 } else { 0.137 };
        }
        eprintln!(
            "worst absolute J0/J1 error (series, Miller, Hankel): {:.2e} {:.2e} {:.2e}",
            worst[0], worst[1], worst[2]
        );
        // the asymptotic expansion against Miller's recurrence from far up (x in [20, 40]; the
        // recurrence's own error, ~4e-16 absolute, sets the tolerance)
        for i in 0..200 {
            let x = 20.0 + 0.1 * i as f64;
            let m = 2 * ((x + 60.0) / 2.0).ceil() as usize;
            let (mut jp, mut j, mut norm) = (0.0f64, 1e-30f64, 0.0f64);
            for k in (1..=m).rev() {
                let jm = 2.0 * k as f64 / x * j - jp;
                jp = j;
                j = jm;
                if (k - 1) % 2 == 0 && k > 1 {
                    norm += 2.0 * j;
                }
            }
            norm += j;
            let (a, b) = bessel_j01(x);
            assert!(
                (a - j / norm).abs() < 8e-16 && (b - jp / norm).abs() < 8e-16,
                "x = {x}: {a} vs {}, {b} vs {}",
                j / norm,
                jp / norm
            );
        }
        // values from mpmath (40 digits, rounded to 18)
        for &(x, j0, j1) in &[
            (0.5, 0.938469807240812904, 0.242268457674873886),
            (1.0, 0.765197686557966551, 0.440050585744933516),
            (2.0, 0.223890779141235668, 0.576724807756873387),
            (3.75, -0.401406054936174335, 0.0332293491296797285),
            (10.0, -0.245935764451348335, 0.0434727461688614367),
            (19.5, 0.178853827040172893, -0.0208770701480975223),
            (20.5, 0.115096960253674762, 0.136254688193395737),
            (24.75, 0.0620957917320076898, -0.14663042728184799),
            (25.25, 0.124142086036339093, -0.0965392097194813861),
            (57.125, 0.103217850438205744, -0.0212329091086969932),
            (1000.5, 0.0194865599871301374, 0.016027715373203338),
            (2999.75, -0.00450468632383101633, 0.0138532045357715753),
        ] {
            let (a, b) = bessel_j01(x);
            assert!(
                (a - j0).abs() < 4e-16 && (b - j1).abs() < 4e-16,
                "{x}: {a} {b}"
            );
        }
    }

    /// The envelope `min(1, √(2/(πx)))` of `J₀`, the scale of its absolute errors.
    fn envelope(x: f64) -> f64 {
        (2.0 / (PI * x.max(1e-300))).sqrt().min(1.0)
    }

    /// The fast `J₀` ([`bessel_j0`]) against the accurate [`bessel_j01`] (its reference, itself
    /// within 3.5e-16 of mpmath) at 60 000 points in `[0, 3000]`, against the integral
    /// representation and against mpmath.
    #[test]
    #[allow(clippy::excessive_precision)] // the mpmath values, quoted to 18 digits as printed
    fn fast_bessel_j0_matches_the_accurate_one() {
        let mut worst = [0.0f64; 3];
        let mut worst_m1 = 0.0f64;
        for i in 0..60_000 {
            // irregular steps: dense up to 150 (series and Chebyshev pieces), sparse beyond
            let x = if i < 30_000 {
                i as f64 * 0.005_013_7
            } else {
                150.0 + (i - 30_000) as f64 * 0.095_173
            };
            // absolute: the reference carries up to 4.5e-16 (2e-15 of the envelope near x = 15);
            // the comparison with mpmath below is the sharper one
            let e = (bessel_j0(x) - bessel_j01(x).0).abs();
            let region = if x <= CHEBYSHEV_START {
                0
            } else if x <= CHEBYSHEV_END {
                1
            } else {
                2
            };
            worst[region] = worst[region].max(e);
            let reference = if x <= 2.0 {
                bessel_series(0, x, 1)
            } else {
                bessel_j01(x).0 - 1.0
            };
            let em1 = (bessel_j0_minus_1(x) - reference).abs();
            // relative near 0, where J₀ − 1 ~ −x²/4
            let scale = (0.25 * x * x).clamp(1e-300, 1.0);
            worst_m1 = worst_m1.max(em1 / scale);
            assert!(
                e < 8e-16 && em1 < 8e-16 * scale,
                "x = {x}: {e:.2e}, J0 - 1 {em1:.2e}"
            );
            assert_eq!(bessel_j0(-x), bessel_j0(x));
        }
        eprintln!(
            "fast J0 against bessel_j01 (series, Chebyshev, Hankel), absolute: {:.2e} {:.2e} \
             {:.2e}; J0 - 1 {:.2e} relative",
            worst[0], worst[1], worst[2], worst_m1
        );
        let mut x = 0.0;
        while x < 200.0 {
            let e = (bessel_j0(x) - bessel_by_integral(0, x)).abs();
            let tol = 1e-15 + 3e-16 * x / (0.5 * x + 40.0).sqrt();
            assert!(e < tol, "x = {x}: {e:.1e}");
            x += if x < 30.0 { 0.0137 } else { 0.137 };
        }
        // mpmath (40 digits, rounded to 18), as for bessel_j01
        let mut worst_mp = 0.0f64;
        for &(x, j0) in &[
            (0.5, 0.938469807240812904),
            (1.0, 0.765197686557966551),
            (2.0, 0.223890779141235668),
            (3.75, -0.401406054936174335),
            (10.0, -0.245935764451348335),
            (19.5, 0.178853827040172893),
            (20.5, 0.115096960253674762),
            (24.75, 0.0620957917320076898),
            (25.25, 0.124142086036339093),
            (57.125, 0.103217850438205744),
            (1000.5, 0.0194865599871301374),
            (2999.75, -0.00450468632383101633),
            // random points over the pieces (mpmath, 40 digits)
            (2.674922, -0.131279374511495927),
            (3.043981, -0.274600826062841338),
            (3.257398, -0.334523463348659957),
            (3.303853, -0.345143423973945818),
            (3.632834, -0.394678209977832648),
            (4.715285, -0.265040700174987231),
            (7.82899, 0.20949171063539149),
            (8.582401, 0.0194256079841468472),
            (9.805622, -0.232794152117112724),
            (11.133843, -0.146216867901328992),
            (11.645876, -0.0339502573614659343),
            (13.716821, 0.201861713688587357),
            (25.12409, 0.111004225972342101),
            (33.61822, 0.0215989955992472727),
            (44.55629, 0.116796744775123367),
            (51.85702, 0.0768957436628985334),
            (63.63485, 0.100007545018515987),
            (66.69711, -0.0974992540665003427),
            (83.48132, 0.0462218339412165828),
            (89.01765, 0.0815867102472546778),
            (110.95373, -0.0740599867565467586),
            (114.43153, 0.0636768829615973194),
            (124.24798, -0.0422482896808183596),
            (127.38806, 0.0418092044679281306),
            (468.0637, -0.0251797789647032303),
            (544.0121, -0.0329778723122951565),
            (648.6847, 0.023322939516599698),
            (1015.3428, -0.0246480932937878697),
            (1799.1925, 0.00289954617817974708),
            (2472.2827, -0.00951386625266837478),
        ] {
            let e = (bessel_j0(x) - j0).abs();
            worst_mp = worst_mp.max(e / envelope(x));
            assert!(e < 4e-16, "{x}: {e:.2e}");
        }
        eprintln!("fast J0 against mpmath: {worst_mp:.2e} of the envelope");
    }

    /// The reduction of `x − π/4` and the Taylor polynomials against the library's `sin`, `cos`
    /// of the exact identity `cos(x − π/4) = (cos x + sin x)/√2` (20 000 points up to 2e5).
    #[test]
    fn shifted_cos_sin_match_the_library() {
        let mut worst = 0.0f64;
        let r = std::f64::consts::FRAC_1_SQRT_2;
        let (mut turned, mut small) = (0.0f64, 0.0f64);
        let xs = (0..20_000)
            .map(|i| 20.0 + i as f64 * 9.876_543)
            .chain((0..20_000).map(|i| i as f64 * 1.000_123e-3));
        for x in xs {
            let (c, s) = cos_sin_shifted(x);
            let (sx, cx) = x.sin_cos();
            let e = (c - r * (cx + sx)).abs().max((s - r * (sx - cx)).abs());
            worst = worst.max(e);
            assert!(e < 4e-16, "x = {x}: {e:.2e}");
            if x < 20.0 {
                small = small.max(e);
            }
            // turned back by π/4, as the rotations of `j0_row_panels` take it: cos x, sin x
            let e = ((c - s) * r - cx).abs().max(((c + s) * r - sx).abs());
            turned = turned.max(e);
            assert!(e < 4e-16, "x = {x}: {e:.2e} turned");
        }
        eprintln!("shifted cos/sin: {worst:.2e} ({small:.2e} below 20); turned back: {turned:.2e}");
    }

    #[test]
    fn small_argument_forms_agree_with_the_direct_ones() {
        for &x in &[1e-8, 1e-3, 0.3, 1.0, 1.9, 2.0] {
            let (j0, j1) = bessel_j01(x);
            let e = bessel_j0_minus_1(x);
            assert!((e - (j0 - 1.0)).abs() < 2e-16, "{x}");
            assert!((e + 0.25 * x * x).abs() <= 0.02 * x.powi(4) + 1e-300, "{x}");
            let [a, b, am, bm] = bessel_contact_factors(x);
            assert!(
                (a - j1 / x).abs() < 2.3e-16 && (am - (a - 0.5)).abs() < 2.3e-16,
                "{x}"
            );
            let j2 = 2.0 * j1 / x - j0;
            assert!((b - j2 / (x * x)).abs() < 4e-16 / (x * x));
            assert!((bm - (b - 0.125)).abs() < 1e-16);
        }
        // continuity across the switches at 2 and 20 (x and the next double)
        for &x in &[2.0f64, 20.0] {
            let up = f64::from_bits(x.to_bits() + 1);
            let (l, r) = (bessel_j01(x), bessel_j01(up));
            let dx = up - x;
            let (d0, d1) = (-l.1 * dx, (l.0 - l.1 / x) * dx);
            assert!(
                (r.0 - l.0 - d0).abs() < 5e-16 && (r.1 - l.1 - d1).abs() < 5e-16,
                "{x}"
            );
            let [a, b, ..] = bessel_contact_factors(x);
            let [c, d, ..] = bessel_contact_factors(up);
            assert!((a - c).abs() < 2e-15 && (b - d).abs() < 2e-15, "{x}");
        }
    }

    /// The rule in `q` converges: a rule for a reach 1.6 times larger (finer panels) gives the
    /// same kernel to 1e-14 of its largest value.
    #[test]
    fn rows_are_the_scalar_forms_bit_for_bit() {
        // arguments through all three forms and across their boundaries, rows of every length
        // modulo the lanes, T ≠ 1 so that the division rounds
        let tables = j0_tables();
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for len in [1, 7, 8, 9, 100, 2117] {
            let q: Vec<f64> = (0..len).map(|_| 28.0 * next()).collect();
            for &(s, t) in &[(1.0, 0.37), (1.7, 0.013), (45.0, 1.3), (3.0, 1e4)] {
                for minus_one in [false, true] {
                    let row = bessel_j0_row(&q, s, t, minus_one);
                    for (&qi, &v) in q.iter().zip(&row) {
                        let x = qi * s / t;
                        let w = if minus_one {
                            j0_minus_1_with(tables, x)
                        } else {
                            j0_with(tables, x)
                        };
                        assert_eq!(v.to_bits(), w.to_bits(), "x = {x}, minus_one {minus_one}");
                    }
                }
            }
        }
        // a sorted row (as the rule's) crosses each boundary once
        let q: Vec<f64> = (0..3000).map(|i| i as f64 * 0.05).collect();
        let row = bessel_j0_row(&q, 1.0, 1.0, false);
        assert!(q
            .iter()
            .zip(&row)
            .all(|(&x, &v)| v.to_bits() == j0_with(tables, x).to_bits()));
    }

    /// The rows of the rule ([`j0_row_panels`]) against the scalar forms at `x = q_i s/T`: bit
    /// for bit on the panels below [`CHEBYSHEV_END`], within the rounding of the phase beyond
    /// (`ε x` times the envelope `√(2/(πx))`, as `x` itself is rounded), for rules of both
    /// kinds and every reach, rows from inside the contact to the reach.
    #[test]
    fn panel_rows_match_the_scalar_forms() {
        let tables = j0_tables();
        let (mut worst, mut worst_fit, mut hankel) = (0.0f64, 0.0f64, 0usize);
        for &t in &[0.01, 0.1, 1.0, 10.0, 1000.0] {
            let layer = AxisymmetricLayer::new(t, 0.3, Base::Bonded).unwrap();
            for &(reach, relaxed) in &[
                (1.0 + 50.0 * t, false),
                (1.0 + 50.0 * t, true),
                (3.0, false),
            ] {
                let rule = layer.rule(reach, relaxed);
                for i in 0..=40 {
                    let s = 0.05 + (reach - 0.05) * (i as f64 / 40.0).powi(2);
                    for minus_one in [false, true] {
                        let mut row = Vec::new();
                        j0_row_panels(tables, &rule, s, t, minus_one, &mut row);
                        assert_eq!(row.len(), rule.q.len());
                        for (k, (&q, &v)) in rule.q.iter().zip(&row).enumerate() {
                            let x = q * s / t;
                            let w = if minus_one {
                                j0_minus_1_with(tables, x)
                            } else {
                                j0_with(tables, x)
                            };
                            let panel = k - k % rule.points;
                            let first = rule.q[panel].min(rule.q[panel + rule.points - 1]) * s / t;
                            if first < HANKEL_PANEL_START {
                                assert_eq!(v.to_bits(), w.to_bits(), "x = {x}");
                            } else {
                                hankel += 1;
                                let envelope = (std::f64::consts::FRAC_2_PI / x).sqrt();
                                // the phase's rounding, and where `j0_with` takes the Chebyshev
                                // pieces (x ≤ 130) their fit's error, ≲ 2e-16 of the envelope
                                let fit = if x <= CHEBYSHEV_END { 4e-16 } else { 0.0 };
                                let r = (v - w).abs() / ((f64::EPSILON * x + fit) * envelope);
                                worst = worst.max(r);
                                if x <= CHEBYSHEV_END {
                                    worst_fit = worst_fit.max((v - w).abs() / envelope);
                                }
                                assert!(r <= 4.0, "x = {x}: {v:e} against {w:e} ({r:.2})");
                            }
                        }
                    }
                }
            }
        }
        eprintln!(
            "panel rows: {hankel} Hankel entries, worst {worst:.3} of (ε x + fit) times the \
             envelope; against the Chebyshev pieces {worst_fit:.2e} of the envelope"
        );
        assert!(hankel > 100_000, "{hankel}");
    }

    /// 40 radii from 1 to `reach`, denser near 1 (the rule tests' node set).
    fn spread_nodes(reach: f64) -> Vec<f64> {
        (0..40)
            .map(|i| 1.0 + (reach - 1.0) * (i as f64 / 39.0).powi(2))
            .collect()
    }

    /// The largest `|a − b|` of two node-weight matrices, and the largest `|a|`.
    fn largest_difference(a: &NodeWeights, b: &NodeWeights) -> (f64, f64) {
        let scale = a.matrix.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let err = a
            .matrix
            .iter()
            .zip(&b.matrix)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        (err, scale)
    }

    /// Runs `check(layer, nodes, weights, reach)` on six layers (ν = 0, 0.3, 0.49, 0.5 bonded,
    /// both sliding) × T = 0.01 … 1000, with [`spread_nodes`] to the reach of the solver's
    /// longest grids, `1 + 50 T`.
    fn for_rule_cases(mut check: impl FnMut(&AxisymmetricLayer, &[f64], &[f64], f64)) {
        for &(nu, base) in &[
            (0.0, Base::Bonded),
            (0.3, Base::Bonded),
            (0.49, Base::Bonded),
            (0.5, Base::Bonded),
            (0.5, Base::Sliding),
            (0.0, Base::Sliding),
        ] {
            for &t in &[0.01, 0.1, 1.0, 10.0, 1000.0] {
                let layer = AxisymmetricLayer::new(t, nu, base).unwrap();
                let reach = 1.0 + 50.0 * t;
                let nodes = spread_nodes(reach);
                let weights = vec![1.0; nodes.len()];
                check(&layer, &nodes, &weights, reach);
            }
        }
    }

    /// The relaxed rule of the coarse steps against the full one, on the node sets of
    /// `rule_is_converged` and the reach of the solver's longest grids (50 T): its error is
    /// the tail beyond `q = 16` (~4e-10 of the layer's scale), far below the ~1e-7 of the
    /// discretisation at the steps that use it.
    #[test]
    fn relaxed_rule_is_within_its_tail_of_the_full_one() {
        let mut worst = 0.0f64;
        for_rule_cases(|layer, nodes, weights, reach| {
            let full = layer.discretise(nodes, weights, reach).unwrap();
            let relaxed = layer.discretise_with(nodes, weights, reach, true).unwrap();
            assert!(relaxed.rule_len() < full.rule_len());
            let (err, scale) = largest_difference(&full.node_weights(), &relaxed.node_weights());
            worst = worst.max(err / scale);
            // measured: 1.2e-12 … 1.6e-10 (T = 1000, bonded ν = 0.5)
            assert!(
                err < 1e-9 * scale,
                "nu {} {} T {}: {err:.2e} of {scale:.2e}",
                layer.response.poisson,
                layer.response.base,
                layer.thickness
            );
        });
        assert!(
            worst > 1e-12,
            "the rules differ by their tails: {worst:.2e}"
        );
    }

    /// The rule's two constants against a finer rule (half phases of 20 instead of
    /// [`PANEL_PHASE`], `q_max` = 34 instead of [`Q_MAX`]): the same operator to the rounding of
    /// its sums, on six layers from T = 0.01 to 1000 with nodes reaching 50T. Fails with half
    /// phases of 65 (checked: 1e-11 of the largest pair kernel) or `q_max` = 20.
    #[test]
    fn rule_is_the_finer_rule_to_rounding() {
        let mut worst = 0.0f64;
        for_rule_cases(|layer, nodes, weights, reach| {
            let ours = layer.discretise(nodes, weights, reach).unwrap();
            let finer = layer.discretise_on(
                nodes,
                weights,
                layer.rule_with(reach, 34.0, PANEL_POINTS, 20.0),
            );
            assert!(ours.rule_len() < finer.rule_len());
            let (err, scale) = largest_difference(&ours.node_weights(), &finer.node_weights());
            // the rounding of two sums of different lengths: measured up to 1.3e-14 of the
            // largest entry (9.8e-14 on the incompressible layer at T = 0.01), the same with
            // the earlier constants (half phases of 30, q_max = 28: 1.2e-14 and 9.8e-14); half
            // phases of 65 give 2.5e-11, q_max = 20 gives 2e-14 … 1.3e-13
            let tol = if layer.conserves_volume() {
                2e-13
            } else {
                2e-14
            };
            worst = worst.max(err / scale);
            assert!(
                err < tol * scale,
                "nu {} {} T {}: {err:.2e} of {scale:.2e}",
                layer.response.poisson,
                layer.response.base,
                layer.thickness
            );
        });
        eprintln!("rule against the finer rule: worst {worst:.2e} of the largest entry");
    }

    #[test]
    fn rule_is_converged() {
        for &(nu, base) in &[
            (0.0, Base::Bonded),
            (0.5, Base::Bonded),
            (0.5, Base::Sliding),
        ] {
            for &t in &[0.1, 1.0, 1000.0] {
                let layer = AxisymmetricLayer::new(t, nu, base).unwrap();
                let reach = 1.0 + 30.0 * t;
                let nodes = spread_nodes(reach);
                let weights = vec![1.0; nodes.len()];
                let disc = layer.discretise(&nodes, &weights, reach).unwrap();
                let a = disc.node_weights();
                let b = layer
                    .discretise(&nodes, &weights, 1.6 * reach)
                    .unwrap()
                    .node_weights();
                let (err, scale) = largest_difference(&a, &b);
                // the incompressible layer's sums have terms up to `|W| ~ (3/2)/q` near q = 0:
                // their rounding, 2e-14 of the largest entry at T = 0.1 whatever the rule
                // (measured 4.7e-10, 5.3e-10, 5.6e-10 of 2.6e4 with panels of width ≤ 0.5 or 1
                // and half phases 15 or 30), is the floor there. On the other layers the two
                // rules' sums round differently by up to 6.4e-15 of the largest entry with half
                // phases of 30 and q_max = 28, 1.1e-14 with the present 45 and 25 (T = 1000;
                // 2.3e-14 incompressible with either): the rounding, not the rule, since either
                // set of constants is ~1.3e-14 from a much finer rule
                // (`rule_is_the_finer_rule_to_rounding`); the bound keeps a margin of 2
                let tol = if layer.conserves_volume() {
                    5e-14
                } else {
                    2e-14
                };
                assert!(
                    err < tol * scale,
                    "nu {nu} {base} T {t}: {err:.2e} of {scale:.2e}"
                );
                // symmetric kernel: C[j,k]/(w_k s_k) = C[k,j]/(w_j s_j), less the incompressible
                // layer's column sums (its kernel J₀(kr)[J₀(ks) − 1] = e_r e_s + e_s)
                let n = a.n;
                let column = |k: usize| {
                    if layer.conserves_volume() {
                        PI / t.powi(3) * disc.a[k]
                    } else {
                        0.0
                    }
                };
                for j in 0..n {
                    for k in 0..n {
                        let x = a.matrix[j * n + k] / nodes[k] - column(k);
                        let y = a.matrix[k * n + j] / nodes[j] - column(j);
                        assert!(
                            (x - y).abs() <= 1e-15 * scale,
                            "nu {nu} {base} T {t}: C[{j},{k}] {x:e} vs {y:e}"
                        );
                    }
                }
            }
        }
    }
}
