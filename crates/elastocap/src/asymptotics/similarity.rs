//! The universal edge solution 𝓗(ζ) of the paper's eqs. 12–14.
//!
//! Near the contact edge the profile takes the similarity form
//! $H(X) = A S\,\mathcal H(\zeta) + X^2/2$, $\zeta = (X-1)/S$ (eq. 12), where $\mathcal H$ solves
//! (eq. 13)
//!
//! $$ \mathcal H''(\zeta) = -\,\mathrm{PV}\!\int_0^\infty \frac{\mathcal H'(\zeta')}{\zeta'-\zeta}\,d\zeta',
//!    \qquad \zeta > 0, \qquad \mathcal H'(0) = -1, $$
//!
//! with $\mathcal H(0) = 0$ fixing the additive constant. The Wiener–Hopf solution (derived in
//! `docs/similarity.md`) has the Laplace transform
//!
//! $$ \int_0^\infty \mathcal H'(\zeta)\,e^{-p\zeta}\,d\zeta
//!    = -\frac{1}{\sqrt p\,(p^2+\pi^2)^{1/4}\,e^{E(\arctan(p/\pi))}}, \qquad
//!    E(\varphi) = \frac{\mathrm{Cl}_2(2\varphi)+\mathrm{Cl}_2(\pi-2\varphi)}{2\pi}, $$
//!
//! ([`laplace_h1`]) and, inverting along the branch cut, the real-space closed form
//!
//! $$ \mathcal H'(\zeta) = -\frac1\pi\int_0^{\pi/2}
//!    \exp\!\Big[-\pi\zeta\tan\varphi + E(\varphi)\Big]\frac{d\varphi}{\sqrt{\sin\varphi}}. $$
//!
//! # Numerical method
//! With $x = \tan\varphi$ and $y = \ln x$ the three functions become integrals over the whole
//! real $y$ line of $f(x)\,x^{\alpha}$ times a cut-off, with
//! $f(x) = e^{E(\arctan x)}\,x^{1/2}(1+x^2)^{-3/4}$:
//!
//! $$ \mathcal H'  = -\frac1\pi\int_{-\infty}^{\infty} f\,e^{-\pi\zeta x}\,dy,\qquad
//!    \mathcal H'' = \int_{-\infty}^{\infty} f\,x\,e^{-\pi\zeta x}\,dy,\qquad
//!    \mathcal H   = -\frac1{\pi^2}\int_{-\infty}^{\infty} \frac{f}{x}\,\big(1-e^{-\pi\zeta x}\big)\,dy. $$
//!
//! In $y$ the integrands are analytic in the strip $|\operatorname{Im} y| < \pi/2$ (the
//! $\varphi\ln\varphi$ singularities of the Clausen terms at $\varphi = 0, \pi/2$ and the
//! $1/\sqrt{\sin\varphi}$ end point are mapped to $y = \mp\infty$, where the integrands decay
//! exponentially), so the plain trapezoidal rule converges like $e^{-\pi^2/h}$ in the step $h$.
//! The default rule uses $h = 1/8$ on a cached node table and reports the difference to the
//! embedded $2h$ rule as an error estimate ([`evaluate_with_error`]); [`evaluate_with_rule`]
//! takes any step for convergence studies. For $\zeta < 10^{-100}$ and $\zeta > 10^{100}$ the
//! three-term asymptotic series (error below $10^{-190}$ relative) are used instead.
//!
//! # Asymptotes
//! * far field ([`far_field_series`]):
//!   $\mathcal H'(\zeta) = -\dfrac{1}{\pi\sqrt\zeta} -
//!   \dfrac{\ln(4\pi\zeta)+\gamma-1}{2\pi^3\zeta^{3/2}} + O(\zeta^{-5/2}\ln^2\zeta)$ and
//!   $\mathcal H(\zeta) = -\dfrac{2\sqrt\zeta}{\pi} +
//!   \dfrac{\ln(4\pi\zeta)+\gamma+1}{\pi^3\sqrt\zeta} + \dots$ (no constant term);
//! * near edge ([`near_edge_series`]): $\mathcal H''(\zeta) = -\ln\zeta + c + O(\zeta\ln^2\zeta)$
//!   with $c = 1-\gamma-\ln\pi$ ([`log_constant`] computes it by quadrature).

use std::f64::consts::{LN_2, PI, TAU};
use std::sync::OnceLock;

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Euler–Mascheroni constant γ (`std::f64::consts::EGAMMA` is not stable yet).
const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// The three-part split of 2π used for argument reduction: 2π = HI + MID + LO to ~160 bits.
const TAU_HI: f64 = TAU;
const TAU_MID: f64 = 2.449_293_598_294_706_4e-16;
const TAU_LO: f64 = -5.989_539_619_436_679e-33;

/// Domain and parameter errors of this module.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum SimilarityError {
    /// The similarity variable is negative, NaN or infinite (or zero where the function is
    /// singular there).
    #[error("invalid zeta = {zeta}: expected {requirement}")]
    InvalidZeta {
        /// The offending value.
        zeta: f64,
        /// The valid range, in words.
        requirement: &'static str,
    },
    /// The Laplace variable of [`laplace_h1`] is not finite and positive.
    #[error("invalid Laplace variable p = {p}: expected a finite p > 0")]
    InvalidLaplaceVariable {
        /// The offending value.
        p: f64,
    },
    /// An asymptotic series was asked for an unsupported number of terms.
    #[error("invalid number of series terms {terms}: expected 1, 2 or 3")]
    InvalidTerms {
        /// The offending value.
        terms: usize,
    },
    /// A [`TrapezoidRule`] with out-of-range parameters.
    #[error("invalid trapezoid rule: {reason}")]
    InvalidRule {
        /// What is wrong.
        reason: &'static str,
    },
    /// [`evaluate_with_rule`] only integrates for ζ = 0 or ζ inside [`QUADRATURE_RANGE`].
    #[error("zeta = {zeta} is outside the quadrature range 1e-100 <= zeta <= 1e100 (use `evaluate`, which switches to the asymptotic series there)")]
    OutsideQuadratureRange {
        /// The offending value.
        zeta: f64,
    },
}

const ZETA_REQUIREMENT: &str = "a finite zeta >= 0";
const ZETA_POSITIVE_REQUIREMENT: &str = "a finite zeta > 0";

/// Range of ζ > 0 in which [`evaluate`] integrates the closed form numerically; outside it the
/// asymptotic series are used, whose truncation error there is below 1e-190 relative.
pub const QUADRATURE_RANGE: (f64, f64) = (1e-100, 1e100);

/// 𝓗 and its first two derivatives at one point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SimilarityValues {
    /// The similarity variable ζ = (X − 1)/S ≥ 0.
    pub zeta: f64,
    /// $\mathcal H(\zeta)$, normalised by $\mathcal H(0) = 0$.
    pub h: f64,
    /// $\mathcal H'(\zeta)$, with $\mathcal H'(0) = -1$.
    pub h1: f64,
    /// $\mathcal H''(\zeta)$ (the scaled stress of eq. 14); $+\infty$ at ζ = 0.
    pub h2: f64,
}

/// Absolute error estimates accompanying a [`SimilarityValues`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ErrorEstimate {
    /// Estimated absolute error of `h`.
    pub h: f64,
    /// Estimated absolute error of `h1`.
    pub h1: f64,
    /// Estimated absolute error of `h2`.
    pub h2: f64,
}

/// How a value was obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Method {
    /// ζ = 0: the exact values 𝓗 = 0, 𝓗' = −1, 𝓗'' = +∞.
    Exact,
    /// Trapezoidal quadrature of the closed form in y = ln tan φ.
    Quadrature,
    /// Three-term near-edge series ([`near_edge_series`]), used for ζ < 1e-100.
    NearEdgeSeries,
    /// Three-term far-field series ([`far_field_series`]), used for ζ > 1e100.
    FarFieldSeries,
}

/// A value with its error estimate and provenance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// The values of 𝓗, 𝓗', 𝓗''.
    pub values: SimilarityValues,
    /// Absolute error estimates. For quadrature: |S_h − S_2h| (the difference to the embedded
    /// rule of twice the step, which estimates the error of S_2h and hence, generously, that of S_h)
    /// plus a rounding and tail-truncation allowance. For the series: the size of the last
    /// term kept.
    pub error: ErrorEstimate,
    /// How the values were obtained.
    pub method: Method,
    /// Number of quadrature nodes used (0 for the exact values and the series).
    pub nodes: usize,
}

/// Trapezoidal rule in the variable $y = \ln\tan\varphi$.
///
/// The integrands are analytic in $|\operatorname{Im} y| < \pi/2$, so the discretisation error
/// decays like $e^{-\pi^2/h}$ (≈ 7e-18 already at h = 1/4; the default h = 1/8 is a safety factor of 2). The line is
/// truncated to $y \in [-2L - \ln(1+\pi\zeta),\ \max(L, \ln(1.5L/(\pi\zeta)))]$ with
/// $L = \ln(1/\text{tail\_tolerance})$; the neglected tails are then below
/// ≈ `tail_tolerance` relative.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrapezoidRule {
    /// Step h in y, 0 < h ≤ 1.
    pub step: f64,
    /// Relative size of the neglected tails, 1e-100 ≤ tail_tolerance ≤ 1e-6.
    pub tail_tolerance: f64,
}

impl Default for TrapezoidRule {
    /// h = 1/8, tails 1e-18: the rule used (with a cached node table) by [`evaluate`].
    fn default() -> Self {
        Self {
            step: DEFAULT_STEP,
            tail_tolerance: DEFAULT_TAIL,
        }
    }
}

impl TrapezoidRule {
    fn validate(&self) -> Result<(), SimilarityError> {
        if !(self.step.is_finite() && self.step > 0.0 && self.step <= 1.0) {
            return Err(SimilarityError::InvalidRule {
                reason: "step must be finite with 0 < step <= 1",
            });
        }
        if !(self.tail_tolerance >= 1e-100 && self.tail_tolerance <= 1e-6) {
            return Err(SimilarityError::InvalidRule {
                reason: "tail_tolerance must satisfy 1e-100 <= tail_tolerance <= 1e-6",
            });
        }
        Ok(())
    }

    /// Node-index window [k_lo, k_hi] (nodes y_k = k h) for this ζ ≥ 0.
    fn window(&self, zeta: f64) -> (i64, i64) {
        let l = -self.tail_tolerance.ln();
        let y_lo = -2.0 * l - (PI * zeta).ln_1p();
        let y_hi = if zeta > 0.0 {
            l.max((1.5 * l / (PI * zeta)).ln())
        } else {
            l
        };
        (
            (y_lo / self.step).ceil() as i64,
            (y_hi / self.step).floor() as i64,
        )
    }
}

const DEFAULT_STEP: f64 = 0.125;
const DEFAULT_TAIL: f64 = 1e-18;
/// Node table of the default rule covers y ∈ [TABLE_Y_MIN, TABLE_Y_MAX], enough for every ζ in
/// [`QUADRATURE_RANGE`] with the default tail tolerance (needed: [−314.3, 233.2]).
const TABLE_Y_MIN: f64 = -320.0;
const TABLE_Y_MAX: f64 = 240.0;

// ---------------------------------------------------------------------------------------------
// Clausen function
// ---------------------------------------------------------------------------------------------

/// Number of terms of the Bernoulli series kept on [0, 2π/3] (last term < 3e-17).
const CL2_TERMS: usize = 16;

/// ζ(2k) for k ≥ 1: closed forms up to k = 5, direct summation (n ≤ 40, tail < 2e-19) beyond.
const fn zeta_even(k: usize) -> f64 {
    let p2 = PI * PI;
    match k {
        1 => p2 / 6.0,
        2 => p2 * p2 / 90.0,
        3 => p2 * p2 * p2 / 945.0,
        4 => p2 * p2 * p2 * p2 / 9450.0,
        5 => p2 * p2 * p2 * p2 * p2 / 93555.0,
        _ => {
            let mut sum = 0.0;
            let mut n = 40;
            while n >= 1 {
                let inv2 = 1.0 / ((n * n) as f64);
                let mut term = 1.0;
                let mut j = 0;
                while j < k {
                    term *= inv2;
                    j += 1;
                }
                sum += term;
                n -= 1;
            }
            sum
        }
    }
}

/// Coefficients $c_k = \zeta(2k)/\big(k(2k+1)(2\pi)^{2k}\big) = |B_{2k}|/\big(2k\,(2k+1)!\big)$.
const fn cl2_coefficients() -> [f64; CL2_TERMS] {
    let mut c = [0.0; CL2_TERMS];
    let mut k = 1;
    let mut tau_pow = 1.0;
    while k <= CL2_TERMS {
        tau_pow *= TAU * TAU;
        c[k - 1] = zeta_even(k) / ((k * (2 * k + 1)) as f64 * tau_pow);
        k += 1;
    }
    c
}

const CL2_COEFFS: [f64; CL2_TERMS] = cl2_coefficients();

/// Bernoulli series $\mathrm{Cl}_2(\theta) = \theta - \theta\ln\theta + \sum_k c_k\theta^{2k+1}$,
/// for 0 ≤ θ ≤ 2π/3 (the series converges for θ < 2π; here its ratio is ≤ 1/9).
fn cl2_series(theta: f64) -> f64 {
    if theta == 0.0 {
        return 0.0;
    }
    let t2 = theta * theta;
    let mut poly = 0.0;
    for &c in CL2_COEFFS.iter().rev() {
        poly = poly * t2 + c;
    }
    theta - theta * theta.ln() + theta * t2 * poly
}

/// $\mathrm{Cl}_2$ on [0, π]: the series on [0, 2π/3], and on (2π/3, π] the duplication
/// formula in the form $\mathrm{Cl}_2(\pi - x) = \mathrm{Cl}_2(x) - \tfrac12\mathrm{Cl}_2(2x)$,
/// $x = \pi - \theta < \pi/3$.
fn cl2_0_pi(theta: f64) -> f64 {
    const TWO_PI_THIRDS: f64 = 2.0 * PI / 3.0;
    if theta <= TWO_PI_THIRDS {
        cl2_series(theta)
    } else {
        let x = (PI - theta).max(0.0);
        cl2_series(x) - 0.5 * cl2_series(2.0 * x)
    }
}

/// Reduces θ modulo 2π to [−π, π] with a three-part (fused multiply–add) split of 2π.
fn reduce_two_pi(theta: f64) -> f64 {
    let mut r = theta;
    // A second pass is needed only for |θ| ≳ 2^53, where the quotient is inexact.
    for _ in 0..3 {
        if r.abs() <= PI {
            break;
        }
        let n = (r / TAU).round();
        r = (-n).mul_add(TAU_HI, r);
        r = (-n).mul_add(TAU_MID, r);
        r = (-n).mul_add(TAU_LO, r);
    }
    r
}

/// The Clausen function
/// $\mathrm{Cl}_2(\theta) = -\int_0^\theta \ln\lvert 2\sin(t/2)\rvert\,dt
///  = \sum_{n\ge1} \sin(n\theta)/n^2$ (odd, 2π-periodic, maximum
/// $\mathrm{Cl}_2(\pi/3) = 1.01494160640965\ldots$, $\mathrm{Cl}_2(\pi/2) = G$ Catalan's constant).
///
/// Method: reduction to [0, π] by periodicity and oddness; there the Bernoulli series
/// $\mathrm{Cl}_2(\theta) = \theta - \theta\ln\theta +
/// \sum_{k\ge1} \frac{|B_{2k}|}{2k\,(2k+1)!}\theta^{2k+1}$ on [0, 2π/3] and the duplication
/// formula $\mathrm{Cl}_2(2\theta) = 2\mathrm{Cl}_2(\theta) - 2\mathrm{Cl}_2(\pi-\theta)$ to reach
/// (2π/3, π]. Absolute accuracy ≈ 1e-16 for |θ| ≤ π; the argument reduction adds ≈ 2e-16 for
/// |θ| up to ~1e17 and about 4e-33·|θ| beyond. Returns NaN for non-finite θ (like `f64::sin`).
pub fn clausen2(theta: f64) -> f64 {
    if !theta.is_finite() {
        return f64::NAN;
    }
    let r = reduce_two_pi(theta);
    let a = r.abs().min(PI);
    if r < 0.0 {
        -cl2_0_pi(a)
    } else {
        cl2_0_pi(a)
    }
}

// ---------------------------------------------------------------------------------------------
// The closed form
// ---------------------------------------------------------------------------------------------

/// $E(\varphi) = [\mathrm{Cl}_2(2\varphi) + \mathrm{Cl}_2(\pi - 2\varphi)]/(2\pi)$ at
/// $\varphi = \arctan x$, with both angles computed without cancellation (E(x) = E(1/x)).
fn exponent_e(x: f64) -> f64 {
    let (t1, t2) = if x <= 1.0 {
        let t = 2.0 * x.atan();
        (t, PI - t)
    } else {
        let t = 2.0 * x.recip().atan();
        (PI - t, t)
    };
    (cl2_0_pi(t1) + cl2_0_pi(t2)) / TAU
}

/// Node values at y: x = e^y and $f = e^{E}\,x^{1/2}(1+x^2)^{-3/4}$ (overflow-free form).
fn node_at(y: f64) -> (f64, f64) {
    let x = y.exp();
    let e = exponent_e(x).exp();
    let f = if x <= 1.0 {
        e * x.sqrt() * (1.0 + x * x).powf(-0.75)
    } else {
        let r = x.recip();
        e * r * (1.0 + r * r).powf(-0.75)
    };
    (x, f)
}

struct NodeTable {
    k_min: i64,
    x: Vec<f64>,
    f: Vec<f64>,
}

fn node_table() -> &'static NodeTable {
    static TABLE: OnceLock<NodeTable> = OnceLock::new();
    TABLE.get_or_init(|| {
        let k_min = (TABLE_Y_MIN / DEFAULT_STEP).round() as i64;
        let k_max = (TABLE_Y_MAX / DEFAULT_STEP).round() as i64;
        let (x, f) = (k_min..=k_max)
            .map(|k| node_at(k as f64 * DEFAULT_STEP))
            .unzip();
        NodeTable { k_min, x, f }
    })
}

/// Neumaier (compensated) summation: the rounding error of a sum of ~10³ terms stays at the
/// level of the individual terms' errors instead of growing with the number of terms.
#[derive(Default, Clone, Copy)]
struct CompensatedSum {
    sum: f64,
    comp: f64,
}

impl CompensatedSum {
    fn add(&mut self, x: f64) {
        let t = self.sum + x;
        if self.sum.abs() >= x.abs() {
            self.comp += (self.sum - t) + x;
        } else {
            self.comp += (x - t) + self.sum;
        }
        self.sum = t;
    }

    fn value(self) -> f64 {
        self.sum + self.comp
    }
}

/// Trapezoid sums over nodes k_lo..=k_hi (y_k = k h), fine rule and embedded 2h rule.
fn trapezoid(
    zeta: f64,
    rule: &TrapezoidRule,
    node: impl Fn(i64) -> (f64, f64),
) -> (SimilarityValues, ErrorEstimate, usize) {
    let (k_lo, k_hi) = rule.window(zeta);
    let a = PI * zeta;
    let mut fine = [CompensatedSum::default(); 3];
    let mut coarse = [CompensatedSum::default(); 3];
    for k in k_lo..=k_hi {
        let (x, f) = node(k);
        let t = a * x;
        let e = (-t).exp();
        let one_minus_e = if t < 0.5 { -(-t).exp_m1() } else { 1.0 - e };
        let terms = [f / x * one_minus_e, f * e, f * x * e];
        for (acc, term) in fine.iter_mut().zip(terms) {
            acc.add(term);
        }
        if k % 2 == 0 {
            for (acc, term) in coarse.iter_mut().zip(terms) {
                acc.add(term);
            }
        }
    }
    let [s0, s1, s2] = fine.map(CompensatedSum::value);
    let [c0, c1, c2] = coarse.map(CompensatedSum::value);
    let h = rule.step;
    let nodes = (k_hi - k_lo + 1).max(0) as usize;
    let h0 = -h / (PI * PI) * s0;
    let h1 = -h / PI * s1;
    let h2 = if zeta > 0.0 { h * s2 } else { f64::INFINITY };
    let allowance = |v: f64| (rule.tail_tolerance + 4.0 * f64::EPSILON) * v.abs();
    let err = ErrorEstimate {
        h: (h0 + 2.0 * h / (PI * PI) * c0).abs() + allowance(h0),
        h1: (h1 + 2.0 * h / PI * c1).abs() + allowance(h1),
        h2: if zeta > 0.0 {
            (h2 - 2.0 * h * c2).abs() + allowance(h2)
        } else {
            f64::INFINITY
        },
    };
    (
        SimilarityValues {
            zeta,
            h: h0,
            h1,
            h2,
        },
        err,
        nodes,
    )
}

fn check_zeta(zeta: f64) -> Result<(), SimilarityError> {
    if zeta.is_finite() && zeta >= 0.0 {
        Ok(())
    } else {
        Err(SimilarityError::InvalidZeta {
            zeta,
            requirement: ZETA_REQUIREMENT,
        })
    }
}

fn exact_at_zero() -> SimilarityValues {
    SimilarityValues {
        zeta: 0.0,
        h: 0.0,
        h1: -1.0,
        h2: f64::INFINITY,
    }
}

/// 𝓗, 𝓗', 𝓗'' at ζ with an error estimate.
///
/// For 1e-100 ≤ ζ ≤ 1e100 ([`QUADRATURE_RANGE`]) the closed form is integrated with the
/// default [`TrapezoidRule`] (h = 1/8 in y = ln tan φ, ≈ 1000–1200 nodes for
/// 1e-10 ≤ ζ ≤ 1e10, ≈ 14 µs); demonstrated accuracy ≈ 1.5e-15 relative for
/// 1e-10 ≤ ζ ≤ 1e10 (see `tests/similarity.rs`). ζ = 0 gives the exact
/// values 𝓗 = 0, 𝓗' = −1, 𝓗'' = +∞; below and above the quadrature range the three-term
/// series are used.
///
/// # Errors
/// [`SimilarityError::InvalidZeta`] unless ζ is finite and ≥ 0.
pub fn evaluate_with_error(zeta: f64) -> Result<Evaluation, SimilarityError> {
    check_zeta(zeta)?;
    if zeta == 0.0 {
        return Ok(Evaluation {
            values: exact_at_zero(),
            error: ErrorEstimate {
                h: 0.0,
                h1: 0.0,
                h2: 0.0,
            },
            method: Method::Exact,
            nodes: 0,
        });
    }
    if zeta < QUADRATURE_RANGE.0 || zeta > QUADRATURE_RANGE.1 {
        let near = zeta < QUADRATURE_RANGE.0;
        let (full, fewer) = if near {
            (near_edge_series(zeta, 3)?, near_edge_series(zeta, 2)?)
        } else {
            (far_field_series(zeta, 3)?, far_field_series(zeta, 2)?)
        };
        return Ok(Evaluation {
            values: full,
            error: ErrorEstimate {
                h: (full.h - fewer.h).abs(),
                h1: (full.h1 - fewer.h1).abs(),
                h2: (full.h2 - fewer.h2).abs(),
            },
            method: if near {
                Method::NearEdgeSeries
            } else {
                Method::FarFieldSeries
            },
            nodes: 0,
        });
    }
    let table = node_table();
    let (values, error, nodes) = trapezoid(zeta, &TrapezoidRule::default(), |k| {
        let i = (k - table.k_min) as usize;
        (table.x[i], table.f[i])
    });
    Ok(Evaluation {
        values,
        error,
        method: Method::Quadrature,
        nodes,
    })
}

/// 𝓗(ζ), 𝓗'(ζ), 𝓗''(ζ) (paper eqs. 12–14) from the closed form; see [`evaluate_with_error`].
///
/// # Errors
/// [`SimilarityError::InvalidZeta`] unless ζ is finite and ≥ 0.
pub fn evaluate(zeta: f64) -> Result<SimilarityValues, SimilarityError> {
    evaluate_with_error(zeta).map(|e| e.values)
}

/// $\mathcal H(\zeta) = -\frac1{\pi^2}\int_0^{\pi/2} e^{E(\varphi)}
/// \frac{1-e^{-\pi\zeta\tan\varphi}}{\tan\varphi}\frac{d\varphi}{\sqrt{\sin\varphi}}$, with
/// $\mathcal H(0) = 0$ (the ζ-integral of [`h1`] taken under the φ-integral).
///
/// # Errors
/// [`SimilarityError::InvalidZeta`] unless ζ is finite and ≥ 0.
pub fn h0(zeta: f64) -> Result<f64, SimilarityError> {
    evaluate(zeta).map(|v| v.h)
}

/// $\mathcal H'(\zeta) = -\frac1\pi\int_0^{\pi/2} \exp[-\pi\zeta\tan\varphi + E(\varphi)]
/// \frac{d\varphi}{\sqrt{\sin\varphi}}$, $E(\varphi) = [\mathrm{Cl}_2(2\varphi) +
/// \mathrm{Cl}_2(\pi-2\varphi)]/(2\pi)$; $\mathcal H'(0) = -1$.
///
/// # Errors
/// [`SimilarityError::InvalidZeta`] unless ζ is finite and ≥ 0.
pub fn h1(zeta: f64) -> Result<f64, SimilarityError> {
    evaluate(zeta).map(|v| v.h1)
}

/// $\mathcal H''(\zeta) = \int_0^{\pi/2} \tan\varphi\,\exp[-\pi\zeta\tan\varphi + E(\varphi)]
/// \frac{d\varphi}{\sqrt{\sin\varphi}}$ (differentiated under the integral); $+\infty$ at ζ = 0,
/// where it diverges like $-\ln\zeta$.
///
/// # Errors
/// [`SimilarityError::InvalidZeta`] unless ζ is finite and ≥ 0.
pub fn h2(zeta: f64) -> Result<f64, SimilarityError> {
    evaluate(zeta).map(|v| v.h2)
}

/// Integrates the closed form with an explicit [`TrapezoidRule`] (nodes computed afresh, no
/// table; for convergence studies). At ζ = 0 the 𝓗' integral is still evaluated (it must
/// give −1), while 𝓗 = 0 and 𝓗'' = +∞ are set exactly.
///
/// # Errors
/// [`SimilarityError::InvalidZeta`] unless ζ is finite and ≥ 0,
/// [`SimilarityError::OutsideQuadratureRange`] for 0 < ζ < 1e-100 or ζ > 1e100,
/// [`SimilarityError::InvalidRule`] for a bad rule.
pub fn evaluate_with_rule(zeta: f64, rule: &TrapezoidRule) -> Result<Evaluation, SimilarityError> {
    check_zeta(zeta)?;
    rule.validate()?;
    if zeta != 0.0 && (zeta < QUADRATURE_RANGE.0 || zeta > QUADRATURE_RANGE.1) {
        return Err(SimilarityError::OutsideQuadratureRange { zeta });
    }
    let step = rule.step;
    let (values, error, nodes) = trapezoid(zeta, rule, |k| node_at(k as f64 * step));
    Ok(Evaluation {
        values,
        error,
        method: Method::Quadrature,
        nodes,
    })
}

/// The Wiener–Hopf solution in Laplace space,
/// $\tilde u(p) = \int_0^\infty \mathcal H'(\zeta)e^{-p\zeta}d\zeta
///  = -\big[\sqrt p\,(p^2+\pi^2)^{1/4} e^{E(\arctan(p/\pi))}\big]^{-1}$, p > 0
/// (see `docs/similarity.md`). $p\tilde u \to -1$ as p → ∞ is $\mathcal H'(0) = -1$;
/// $\tilde u \simeq -1/\sqrt{\pi p}$ as p → 0 is the far field $-1/(\pi\sqrt\zeta)$.
///
/// # Errors
/// [`SimilarityError::InvalidLaplaceVariable`] unless p is finite and > 0.
pub fn laplace_h1(p: f64) -> Result<f64, SimilarityError> {
    if !(p.is_finite() && p > 0.0) {
        return Err(SimilarityError::InvalidLaplaceVariable { p });
    }
    let e = exponent_e(p / PI).exp();
    // sqrt(p) (p² + π²)^{1/4}, overflow-free.
    let d = if p <= PI {
        p.sqrt() * (p * p + PI * PI).powf(0.25)
    } else {
        let r = PI / p;
        p * (1.0 + r * r).powf(0.25)
    };
    Ok(-1.0 / (d * e))
}

/// The near-edge constant $c = \lim_{\zeta\to0}[\mathcal H''(\zeta) + \ln\zeta]$, computed by
/// quadrature: with $q(x) = e^{E(\arctan x)}x^{1/2}(1+x^2)^{-3/4}$ (so that
/// $\mathcal H''(\zeta) = \int_0^\infty q(x)e^{-\pi\zeta x}dx$, $q \sim 1/x$ at infinity) and
/// $\int_0^\infty e^{-\pi\zeta x}dx/(1+x) = -\gamma - \ln(\pi\zeta) + o(1)$,
///
/// $$ c = -\gamma - \ln\pi + \int_0^\infty \Big[q(x) - \frac1{1+x}\Big]dx . $$
///
/// The integral is done with the trapezoidal rule (h = 1/8) in y = ln x on [−60, 50]. The
/// Wiener–Hopf solution gives the integral exactly 1, i.e. $c = 1 - \gamma - \ln\pi
/// = -0.721945550750933\ldots$ (the test compares the two to 1e-14).
pub fn log_constant() -> f64 {
    let h = DEFAULT_STEP;
    let (k_lo, k_hi) = ((-60.0 / h) as i64, (50.0 / h) as i64);
    let mut sum = 0.0;
    for k in k_lo..=k_hi {
        let y = k as f64 * h;
        let x = y.exp();
        // x [q(x) − 1/(1+x)], written without cancellation for x > 1.
        let term = if x <= 1.0 {
            node_at(y).1 * x - x / (1.0 + x)
        } else {
            let r = x.recip();
            (exponent_e(x) - 0.75 * (r * r).ln_1p()).exp_m1() + 1.0 / (1.0 + x)
        };
        sum += term;
    }
    h * sum - EULER_GAMMA - PI.ln()
}

/// The far-field coefficient $\lim_{\zeta\to\infty} -\pi\sqrt\zeta\,\mathcal H'(\zeta)$
/// (= 1, the $-1/(\pi\sqrt\zeta)$ of the paper), computed as $-\pi\sqrt\zeta\,\mathcal H'(\zeta)$
/// by quadrature at ζ = 1e24, where the first correction
/// $(\ln(4\pi\zeta)+\gamma-1)/(2\pi^2\zeta)$ is 3e-24.
pub fn asymptote_coefficient() -> f64 {
    let zeta = 1e24;
    let v = evaluate(zeta).expect("1e24 is a valid zeta");
    -PI * zeta.sqrt() * v.h1
}

// ---------------------------------------------------------------------------------------------
// Asymptotic series
// ---------------------------------------------------------------------------------------------

/// Γ(ν), ψ(ν), ψ'(ν) for ν = nu2/2 (half-integers, or integers ≥ 1), by recurrence from
/// ν = 1/2 or 1.
fn gamma_psi(nu2: i32) -> (f64, f64, f64) {
    let (mut g, mut psi, mut psi1, mut n2) = if nu2.rem_euclid(2) == 1 {
        (PI.sqrt(), -EULER_GAMMA - 2.0 * LN_2, PI * PI / 2.0, 1)
    } else {
        (1.0, -EULER_GAMMA, PI * PI / 6.0, 2)
    };
    while n2 < nu2 {
        let nu = f64::from(n2) / 2.0;
        g *= nu;
        psi += 1.0 / nu;
        psi1 -= 1.0 / (nu * nu);
        n2 += 2;
    }
    while n2 > nu2 {
        let nu_m1 = f64::from(n2) / 2.0 - 1.0;
        g /= nu_m1;
        psi -= 1.0 / nu_m1;
        psi1 += 1.0 / (nu_m1 * nu_m1);
        n2 -= 2;
    }
    (g, psi, psi1)
}

/// Inverse-Laplace correspondence (Watson's lemma) of $p^{-\nu}(r_0 + r_1\ln p + r_2\ln^2 p)$:
/// $\frac{\zeta^{\nu-1}}{\Gamma(\nu)}\big[r_0 + r_1 D + r_2(D^2 - \psi'(\nu))\big]$,
/// $D = \psi(\nu) - \ln\zeta$, ν = nu2/2 (never a non-positive integer here).
fn inverse_laplace_term(nu2: i32, r: [f64; 3], zeta: f64) -> f64 {
    debug_assert!(nu2 > 0 || nu2 % 2 != 0);
    let (g, psi, psi1) = gamma_psi(nu2);
    let nu = f64::from(nu2) / 2.0;
    let d = psi - zeta.ln();
    zeta.powf(nu - 1.0) / g * (r[0] + r[1] * d + r[2] * (d * d - psi1))
}

fn check_terms(terms: usize) -> Result<(), SimilarityError> {
    if (1..=3).contains(&terms) {
        Ok(())
    } else {
        Err(SimilarityError::InvalidTerms { terms })
    }
}

/// Near-edge (ζ → 0) expansion, from the large-p expansion of [`laplace_h1`],
/// $\tilde u(p) = -\frac1p + \frac{a+\ln p}{p^2} + \frac{\pi^2/4 - (a+\ln p)^2/2}{p^3} +
/// O(p^{-4}\ln^3 p)$, $a = 1 - \ln\pi$, keeping `terms` (1..=3) of these. Term by term:
///
/// * 𝓗' $= -1 + \zeta(1 + c - \ln\zeta) + \frac{\zeta^2}2\big[\frac{\pi^2}4 - \frac{a^2}2 -
///   a(\psi_3 - \ln\zeta) - \frac12((\psi_3-\ln\zeta)^2 - \psi_3')\big]$, error
///   $O(\zeta^3\ln^3\zeta)$;
/// * 𝓗'' $= [\,0\,] + [-\ln\zeta + c] + \zeta\big[\frac{\pi^2}4 - \frac{a^2}2 - a(\psi_2-\ln\zeta) -
///   \frac12((\psi_2-\ln\zeta)^2-\psi_2')\big]$ (one term fewer: `terms = 2` is the log law,
///   `terms = 1` gives 0), error $O(\zeta^2\ln^3\zeta)$;
/// * 𝓗 $= -\zeta + \frac{\zeta^2}2(a + \psi_3 - \ln\zeta) + \frac{\zeta^3}6[\dots]_{\psi_4}$,
///   error $O(\zeta^4\ln^3\zeta)$,
///
/// with $c = 1 - \gamma - \ln\pi$, $\psi_n = \psi(n)$, $\psi'_n = \psi'(n)$. At ζ = 0 the exact
/// values (𝓗'' = +∞ for terms ≥ 2) are returned.
///
/// # Errors
/// [`SimilarityError::InvalidZeta`] unless ζ is finite and ≥ 0;
/// [`SimilarityError::InvalidTerms`] unless 1 ≤ terms ≤ 3.
pub fn near_edge_series(zeta: f64, terms: usize) -> Result<SimilarityValues, SimilarityError> {
    check_zeta(zeta)?;
    check_terms(terms)?;
    if zeta == 0.0 {
        let mut v = exact_at_zero();
        if terms == 1 {
            v.h2 = 0.0;
        }
        return Ok(v);
    }
    let a = 1.0 - PI.ln();
    let q = [
        [-1.0, 0.0, 0.0],
        [a, 1.0, 0.0],
        [PI * PI / 4.0 - a * a / 2.0, -a, -0.5],
    ];
    let mut v = SimilarityValues {
        zeta,
        h: 0.0,
        h1: 0.0,
        h2: 0.0,
    };
    for (n, &qn) in (1..).zip(q.iter()).take(terms) {
        v.h1 += inverse_laplace_term(2 * n, qn, zeta);
        v.h += inverse_laplace_term(2 * n + 2, qn, zeta);
        if n >= 2 {
            v.h2 += inverse_laplace_term(2 * n - 2, qn, zeta);
        }
    }
    Ok(v)
}

/// Far-field (ζ → ∞) expansion, from the small-p expansion of [`laplace_h1`],
/// $\tilde u(p) = -\pi^{-1/2}p^{-1/2}\big[1 - \frac{p}{\pi^2}(b - \ln p) +
/// p^2\big(\frac{(b-\ln p)^2}{2\pi^4} - \frac1{4\pi^2}\big)\big] + O(p^{5/2}\ln^3p)$,
/// $b = 1 + \ln\pi$, keeping `terms` (1..=3) of these. The first two terms are
///
/// * 𝓗' $= -\frac1{\pi\sqrt\zeta} - \frac{\ln(4\pi\zeta)+\gamma-1}{2\pi^3\zeta^{3/2}}$
///   (next: $O(\zeta^{-5/2}\ln^2\zeta)$);
/// * 𝓗 $= -\frac{2\sqrt\zeta}\pi + \frac{\ln(4\pi\zeta)+\gamma+1}{\pi^3\sqrt\zeta}$ — there is no
///   constant term, the Laplace transform having no $1/p$ pole;
/// * 𝓗'' $= \frac1{2\pi\zeta^{3/2}} + \frac{3(\ln(4\pi\zeta)+\gamma) - 5}{4\pi^3\zeta^{5/2}}$;
///
/// the third term ($\zeta^{-5/2}\ln^2\zeta$ in 𝓗') follows from the same correspondence
/// $p^{-\nu}\ln^j p \leftrightarrow \zeta^{\nu-1}/\Gamma(\nu)\times$(polynomial in
/// $\psi(\nu)-\ln\zeta$).
///
/// # Errors
/// [`SimilarityError::InvalidZeta`] unless ζ is finite and > 0;
/// [`SimilarityError::InvalidTerms`] unless 1 ≤ terms ≤ 3.
pub fn far_field_series(zeta: f64, terms: usize) -> Result<SimilarityValues, SimilarityError> {
    if !(zeta.is_finite() && zeta > 0.0) {
        return Err(SimilarityError::InvalidZeta {
            zeta,
            requirement: ZETA_POSITIVE_REQUIREMENT,
        });
    }
    check_terms(terms)?;
    let s = 1.0 / PI.sqrt();
    let b = 1.0 + PI.ln();
    let p2 = PI * PI;
    let p4 = p2 * p2;
    let r = [
        [-s, 0.0, 0.0],
        [s * b / p2, -s / p2, 0.0],
        [
            -s * (b * b / (2.0 * p4) - 1.0 / (4.0 * p2)),
            s * b / p4,
            -s / (2.0 * p4),
        ],
    ];
    let mut v = SimilarityValues {
        zeta,
        h: 0.0,
        h1: 0.0,
        h2: 0.0,
    };
    for (m, &rm) in (0..).zip(r.iter()).take(terms) {
        v.h1 += inverse_laplace_term(1 - 2 * m, rm, zeta);
        v.h += inverse_laplace_term(3 - 2 * m, rm, zeta);
        v.h2 += inverse_laplace_term(-1 - 2 * m, rm, zeta);
    }
    Ok(v)
}
