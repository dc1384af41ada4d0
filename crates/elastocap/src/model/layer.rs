//! An elastic layer of finite thickness on a rigid base: its surface response and the real-space
//! kernels the solver integrates (docs/layers.md).
//!
//! **Multiplier.** A layer of thickness `t`, plane-strain modulus `E* = E/(1 − ν²)`, on a rigid
//! base, loaded by a normal surface pressure `p̂ cos kx` (or `p̂ J₀(kr)`: the same function serves
//! plane strain and axisymmetry), deflects by `w = 2 C(q) p̂ /(E*|k|)`, `q = |k| t`, with
//!
//! $$ C_{\rm bonded}(q) = \frac{\kappa\sinh 2q - 2q}{\kappa\cosh 2q + 2q^2 + (1+\kappa^2)/2},
//!    \qquad C_{\rm sliding}(q) = \frac{\cosh 2q - 1}{\sinh 2q + 2q}, \qquad \kappa = 3 - 4\nu. $$
//!
//! `C → 1` as `q → ∞` (the half-space). The stiffness is `P(q) = q/C(q)`, an even meromorphic
//! function: the half-space has `P = |q|`.
//!
//! **Kernels.** In the variables of the contact problem (lengths in units of the contact size
//! `ℓ`, `T = t/ℓ`, stress `Σ` as in [`crate::model::cylinder`]) the layer's stress is the
//! half-space stress plus `Σ_R = π ∫ L(X − Y) H(Y) dY` with `L(z) = ℒ(z/T)/T²` and
//!
//! $$ \mathcal L(w) = \frac1\pi\int_0^\infty \big[P(q) - q\big]\cos(qw)\,dq , $$
//!
//! where for the bonded incompressible layer, whose `P ~ (3/2)/q²` at `q → 0`, the part
//! `(3/2)/sinh² q` is taken out of `P − q` (it acts on the second antiderivative of `H` through
//! the localised kernel [`incompressible_kernel`]). `ℒ` is analytic in `|Im w| < 2` (because
//! `P(q) − q` decays like `e^{−2q}`) and, for `w > 0`, equal to `1/(πw²)` plus a sum of decaying
//! exponentials, one per pole in the upper half plane. The solver needs the repeated
//! antiderivatives `ℒ_n` (`ℒ_n' = ℒ_{n−1}`, `ℒ_n(0) = 0`, `n ≤ 4`): they are tabulated near
//! `w = 0` from the Fourier integral and given by the pole series beyond.

use crate::error::{Error, Result};
use crate::numerics::avx2_dispatch;
use num_complex::Complex64;
use std::collections::HashMap;
use std::f64::consts::PI;
use std::sync::{Mutex, OnceLock};

/// The interface of the layer with the rigid base.
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    serde::Serialize,
    serde::Deserialize,
    schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum Base {
    /// No slip at the base (a gel cast on glass).
    Bonded,
    /// Frictionless contact with the base.
    Sliding,
}

impl Base {
    /// `"bonded"` or `"sliding"`.
    pub fn name(&self) -> &'static str {
        match self {
            Base::Bonded => "bonded",
            Base::Sliding => "sliding",
        }
    }
}

impl std::fmt::Display for Base {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Base {
    type Err = Error;
    fn from_str(s: &str) -> Result<Base> {
        match s {
            "bonded" => Ok(Base::Bonded),
            "sliding" => Ok(Base::Sliding),
            _ => Err(Error::InvalidName {
                name: "base",
                value: s.to_string(),
                expected: "bonded, sliding".into(),
            }),
        }
    }
}

/// The supported Poisson ratios of a layer: `[0, 0.49]` and exactly `0.5`. Between, the layer is
/// nearly incompressible: its kernel decays over `~t/√(1 − 2ν)` and is not resolved at the
/// accuracy of the solver; `0.5` is the incompressible limit, solved exactly.
pub const POISSON_RANGE: (f64, f64) = (0.0, 0.5);
/// Largest compressible Poisson ratio (see [`POISSON_RANGE`]).
pub const POISSON_COMPRESSIBLE_MAX: f64 = 0.49;

/// Checks a layer's Poisson ratio against [`POISSON_RANGE`].
pub fn check_poisson(poisson: f64) -> Result<f64> {
    if poisson.is_finite()
        && ((POISSON_RANGE.0..=POISSON_COMPRESSIBLE_MAX).contains(&poisson) || poisson == 0.5)
    {
        Ok(poisson)
    } else {
        Err(Error::InvalidParameter {
            name: "nu (Poisson ratio of the layer)",
            value: poisson,
            range: "in [0, 0.49] or exactly 0.5 (incompressible)".into(),
        })
    }
}

/// `sinh x − x` without cancellation.
fn sinh_minus_x(x: f64) -> f64 {
    if x.abs() < 1.5 {
        let x2 = x * x;
        let mut term = x * x2 / 6.0;
        let mut sum = term;
        let mut k = 3.0;
        while term.abs() > 1e-18 * sum.abs() {
            term *= x2 / ((k + 1.0) * (k + 2.0));
            sum += term;
            k += 2.0;
        }
        sum
    } else {
        x.sinh() - x
    }
}

/// Power series coefficients (in `x = 2q`) of the numerator and denominator of
/// `P(q) − (3/2)/sinh² q` for the bonded incompressible layer, both divided by `x⁵`:
/// `Num = (x/2) sinh² x + (x³/4)(cosh x − 1) − 3(sinh x − x)`, `Den = (sinh x − x)(cosh x − 1)`.
fn incompressible_series() -> &'static (Vec<f64>, Vec<f64>) {
    static SERIES: OnceLock<(Vec<f64>, Vec<f64>)> = OnceLock::new();
    SERIES.get_or_init(|| {
        const N: usize = 64;
        let mut fact = vec![1.0f64; N + 1];
        for k in 1..=N {
            fact[k] = fact[k - 1] * k as f64;
        }
        let mut sinh_mx = vec![0.0; N];
        let mut cosh_m1 = vec![0.0; N];
        for k in 2..N {
            if k % 2 == 1 && k >= 3 {
                sinh_mx[k] = 1.0 / fact[k];
            }
            if k % 2 == 0 {
                cosh_m1[k] = 1.0 / fact[k];
            }
        }
        // sinh² x = (cosh 2x − 1)/2
        let mut sinh2 = vec![0.0; N];
        for (k, s) in sinh2.iter_mut().enumerate().skip(2).step_by(2) {
            *s = 0.5 * 2f64.powi(k as i32) / fact[k];
        }
        let mut num = vec![0.0; N];
        for k in 0..N - 1 {
            num[k + 1] += 0.5 * sinh2[k];
        }
        for k in 0..N - 3 {
            num[k + 3] += 0.25 * cosh_m1[k];
        }
        for k in 0..N {
            num[k] -= 3.0 * sinh_mx[k];
        }
        let mut den = vec![0.0; N];
        for i in 0..N {
            for j in 0..N - i {
                den[i + j] += sinh_mx[i] * cosh_m1[j];
            }
        }
        // both start at x⁵ (the x³ terms of num cancel exactly)
        let shift = |v: &[f64]| -> Vec<f64> { v[5..48].to_vec() };
        (shift(&num), shift(&den))
    })
}

/// Horner evaluation of `Σ c_k x^k`.
fn horner(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ck| acc * x + ck)
}

/// `γ_n(y) = Σ_j (−1)^j y^{2j}/(2j+n)!` (so `γ₀ = cos y`, `γ₁ = sin y / y`,
/// `γ₂ = (1 − cos y)/y²`, …) and `δ_n(y) = 1/n! − γ_n(y)`, without cancellation.
fn gamma_delta(n: usize, y: f64) -> (f64, f64) {
    const INV_FACT: [f64; 5] = [1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0];
    if y.abs() < 2.0 {
        let y2 = y * y;
        // δ_n = Σ_{j≥1} (−1)^{j+1} y^{2j}/(2j+n)!
        let mut term = 1.0;
        for k in 1..=n {
            term /= k as f64;
        }
        // term = 1/n!; next terms multiply by −y²/((n+2j−1)(n+2j))
        let mut delta = 0.0;
        let mut j = 1;
        loop {
            let a = (n + 2 * j - 1) as f64;
            let b = (n + 2 * j) as f64;
            term *= -y2 / (a * b);
            delta -= term;
            if term.abs() <= 1e-19 * delta.abs().max(1e-300) || j > 40 {
                break;
            }
            j += 1;
        }
        (INV_FACT[n] - delta, delta)
    } else {
        let (s, c) = y.sin_cos();
        let g = match n {
            0 => c,
            1 => s / y,
            2 => (1.0 - c) / (y * y),
            3 => (y - s) / (y * y * y),
            _ => (0.5 * y * y - 1.0 + c) / (y * y * y * y),
        };
        (g, INV_FACT[n] - g)
    }
}

/// One exponential term `Re[(c + d w) e^{a w}]` of the pole series of `ℒ₀`.
#[derive(Clone, Copy, Debug)]
struct Term {
    a: Complex64,
    c: Complex64,
    d: Complex64,
}

impl Term {
    /// The `n`-fold antiderivative `Re e^{aw}[(c + dw)/aⁿ − n d/a^{n+1}]`.
    fn eval(&self, n: usize, w: f64) -> f64 {
        let e = (self.a * w).exp();
        let an = self.a.powi(n as i32);
        let v = e * ((self.c + self.d * w) / an - self.d * (n as f64) / (an * self.a));
        v.re
    }
}

/// Chebyshev interpolants of `ℒ₀ … ℒ₄` (or of their exponential parts) on `[a, b]`.
#[derive(Clone, Debug)]
struct Panel {
    a: f64,
    b: f64,
    coef: [Vec<f64>; 5],
    /// `coef[0]` padded with zeros to [`PANEL_NODES`] (for [`LayerResponse::kernel0_sums`]).
    coef0: [f64; PANEL_NODES],
    /// Whether `coef[n]` (`n ≥ 1`) interpolates `ℒ_n(w)/wⁿ` rather than `ℒ_n` (the panel at
    /// `w = 0`, where `ℒ_n ~ ℒ₀(0) wⁿ/n!`): the values then keep their relative accuracy as
    /// `w → 0`, which the load and contact terms of a thick layer need (they multiply
    /// `ℒ_n(2/T)` by up to `T³`; an interpolant of `ℒ_n` itself is accurate only to ~1e-16
    /// absolute, and at `T = 1e4` that moved `F` by ~1e-8).
    scaled: bool,
}

/// The largest number of Chebyshev nodes of a [`Panel`].
const PANEL_NODES: usize = 24;

/// Zero coefficients: the table of an argument beyond the pole series (its value is exactly 0).
const NO_PANEL: [f64; PANEL_NODES] = [0.0; PANEL_NODES];

impl Panel {
    fn new(a: f64, b: f64, nodes: usize, f: &dyn Fn(f64) -> [f64; 5]) -> Panel {
        let values: Vec<[f64; 5]> = (0..nodes)
            .map(|i| {
                let x = (PI * (i as f64 + 0.5) / nodes as f64).cos();
                f(0.5 * (a + b) + 0.5 * (b - a) * x)
            })
            .collect();
        let coef: [Vec<f64>; 5] = std::array::from_fn(|m| {
            (0..nodes)
                .map(|k| {
                    let s: f64 = (0..nodes)
                        .map(|i| {
                            values[i][m] * (PI * k as f64 * (i as f64 + 0.5) / nodes as f64).cos()
                        })
                        .sum();
                    s * if k == 0 { 1.0 } else { 2.0 } / nodes as f64
                })
                .collect()
        });
        assert!(nodes <= PANEL_NODES);
        let mut coef0 = [0.0; PANEL_NODES];
        coef0[..nodes].copy_from_slice(&coef[0]);
        Panel {
            a,
            b,
            coef,
            coef0,
            scaled: false,
        }
    }

    fn eval(&self, n: usize, w: f64) -> f64 {
        let x = (2.0 * w - self.a - self.b) / (self.b - self.a);
        let c = &self.coef[n];
        let (mut b1, mut b2) = (0.0, 0.0);
        for &ck in c.iter().skip(1).rev() {
            let b0 = 2.0 * x * b1 - b2 + ck;
            b2 = b1;
            b1 = b0;
        }
        let v = x * b1 - b2 + c[0];
        if self.scaled && n > 0 {
            w.powi(n as i32) * v
        } else {
            v
        }
    }
}

/// The Gauss–Legendre rules on `[−1, 1]` the layers use (8, 12, 16, 48 and 128 points), each
/// computed once ([`gauss_legendre`]).
pub(crate) fn gauss_legendre_rule(n: usize) -> &'static [(f64, f64)] {
    const SIZES: [usize; 5] = [8, 12, 16, 48, 128];
    static RULES: [OnceLock<Vec<(f64, f64)>>; 5] = [const { OnceLock::new() }; 5];
    let k = SIZES
        .iter()
        .position(|&m| m == n)
        .expect("a Gauss-Legendre rule of the layers' sizes");
    RULES[k].get_or_init(|| gauss_legendre(n))
}

/// Gauss–Legendre nodes and weights on `[−1, 1]`.
pub(crate) fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

avx2_dispatch! {
    /// [`LayerResponse::kernel0_sums`] (AVX2 where the CPU has it, the baseline build's values).
    fn kernel0_sums(
        response: &LayerResponse,
        a: &[f64],
        b: &[f64],
        out: &mut [f64],
    ) {
        response.kernel0_sums_lanes(a, b, out)
    }
}

/// The surface response of a layer on a rigid base, for one `(ν, base)`: the multiplier and the
/// kernels `ℒ_n`, built once per `(ν, base)` ([`LayerResponse::get`]).
#[derive(Debug)]
pub struct LayerResponse {
    /// Poisson ratio `ν`.
    pub poisson: f64,
    /// The base.
    pub base: Base,
    kappa: f64,
    /// `p`: `P ~ p/q²` at `q → 0` (3/2 for the bonded incompressible layer, else 0).
    pole: f64,
    /// End of the near tables (start of the pole series).
    series_start: f64,
    terms: Vec<Term>,
    /// The tables of the real-space kernels `ℒ_n` (the cylinder's; the sphere on a layer does
    /// not use them), built and checked on first use ([`Self::kernel_tables`]).
    tables: OnceLock<KernelTables>,
    /// Distance from the real axis of the nearest pole of `P`: `ℒ` decays like `e^{−d w}`.
    pub kernel_decay: f64,
    /// Decay rate (in `x/t`) of the surface deflection with no surface tension: the zero of `P`
    /// nearest the real axis.
    pub deflection_decay: f64,
    /// `P(0)` (infinite for the bonded incompressible layer).
    pub stiffness_at_zero: f64,
    /// Distance from the real axis of the nearest singularity of `P(q) − q` in the complex `q`
    /// plane ([`Self::excess_analyticity`]).
    excess_analyticity: f64,
    /// The quadrature rule in `q` of [`Self::kernel_by_quadrature`], with `f` and `1/sinh² q`.
    rule: OnceLock<Vec<(f64, f64, f64, f64)>>,
}

/// The tables of `ℒ_n` of one response: near panels by quadrature, far panels of the pole
/// series, and the integration constants where they meet.
#[derive(Debug)]
struct KernelTables {
    near: Vec<Panel>,
    far: Vec<Panel>,
    /// Beyond this the exponential part of `ℒ_n` is below 1e-17 of its scale.
    series_end: f64,
    /// Integration constants `e_1 … e_4` of `ℒ_n` beyond [`LayerResponse::series_start`].
    constants: [f64; 5],
}

impl LayerResponse {
    /// The response of `(ν, base)`, built on first use and cached for the process (`ν` is
    /// checked by [`check_poisson`]; the sliding layer does not depend on `ν`).
    pub fn get(poisson: f64, base: Base) -> Result<&'static LayerResponse> {
        check_poisson(poisson)?;
        let nu = if base == Base::Sliding { 0.5 } else { poisson };
        type Cache = Mutex<HashMap<(u64, Base), &'static LayerResponse>>;
        static CACHE: OnceLock<Cache> = OnceLock::new();
        let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
        let key = (nu.to_bits(), base);
        if let Some(r) = cache.lock().map_err(|_| poisoned())?.get(&key) {
            return Ok(r);
        }
        let built = LayerResponse::build(nu, base)?;
        let mut map = cache.lock().map_err(|_| poisoned())?;
        Ok(*map.entry(key).or_insert_with(|| Box::leak(Box::new(built))))
    }

    /// `P(q) − q` for `q ≥ 0`.
    pub fn stiffness_excess(&self, q: f64) -> f64 {
        match self.base {
            Base::Bonded => {
                let k = self.kappa;
                if q == 0.0 {
                    return if k > 1.0 {
                        (1.0 + k) * (1.0 + k) / (4.0 * (k - 1.0))
                    } else {
                        f64::INFINITY
                    };
                }
                let e2 = (-2.0 * q).exp();
                let num = k * e2 + 2.0 * q * q + 2.0 * q + 0.5 * (1.0 + k * k);
                if q <= 1.0 {
                    let n = 2.0 * q * (k - 1.0) + k * sinh_minus_x(2.0 * q);
                    q * num / n
                } else {
                    q * num * e2 / (0.5 * k * (1.0 - e2 * e2) - 2.0 * q * e2)
                }
            }
            Base::Sliding => {
                if q == 0.0 {
                    return 2.0;
                }
                let e2 = (-2.0 * q).exp();
                let em = -(-2.0 * q).exp_m1();
                2.0 * q * e2 / em + 4.0 * q * q * e2 / (em * em)
            }
        }
    }

    /// The stiffness `P(q) = q/C(q)` (`q ≥ 0`).
    pub fn stiffness(&self, q: f64) -> f64 {
        q + self.stiffness_excess(q)
    }

    /// The compliance multiplier `C(q) = q/P(q)` (`q ≥ 0`).
    pub fn compliance(&self, q: f64) -> f64 {
        if q == 0.0 {
            return 0.0;
        }
        q / self.stiffness(q)
    }

    /// `f(q) = P(q) − q − p/sinh² q`, smooth on `[0, ∞)` and decaying like `q³ e^{−2q}`.
    fn regular_excess(&self, q: f64) -> f64 {
        if self.pole == 0.0 {
            return self.stiffness_excess(q);
        }
        if q < 1.0 {
            let (num, den) = incompressible_series();
            let x = 2.0 * q;
            horner(num, x) / horner(den, x) - q
        } else {
            let e2 = (-2.0 * q).exp();
            let s2 = 4.0 * e2 / ((1.0 - e2) * (1.0 - e2)); // 1/sinh² q
            self.stiffness_excess(q) - self.pole * s2
        }
    }

    /// `ℒ_n(w)` (`n ≤ 4`, any real `w`; `ℒ_n(−w) = (−1)ⁿ ℒ_n(w)`).
    pub fn kernel(&self, n: usize, w: f64) -> f64 {
        let sign = if w < 0.0 && n % 2 == 1 { -1.0 } else { 1.0 };
        sign * self.kernel_positive(n, w.abs())
    }

    /// `out[i] = ℒ₀(a[i]) + ℒ₀(b[i])`, bit-identical to `kernel(0, a[i]) + kernel(0, b[i])`:
    /// the layer's dense operator needs `ℒ₀` at every pair of nodes. Beyond the pole series
    /// `ℒ₀ = 1/(πw²)` needs no table; the other arguments are gathered eight at a time and
    /// their Clenshaw recurrences (each latency-bound) run interleaved. Every operation of a
    /// lane is that of `Panel::eval`: a table shorter than `PANEL_NODES` is padded with
    /// leading zeros, which keep its recurrence at exactly 0 until its first coefficient.
    pub fn kernel0_sums(&self, a: &[f64], b: &[f64], out: &mut [f64]) {
        kernel0_sums(self, a, b, out);
    }

    /// The body of [`Self::kernel0_sums`].
    #[inline(always)]
    fn kernel0_sums_lanes(&self, a: &[f64], b: &[f64], out: &mut [f64]) {
        const LANES: usize = 8;
        let m = out.len();
        assert!(a.len() == m && b.len() == m);
        // the values of a (slots 0..m) and of b (slots m..2m)
        let mut values = vec![0.0; 2 * m];
        let mut x = [0.0; LANES];
        let mut outer = [0.0; LANES];
        let mut beyond = [false; LANES];
        let mut slot = [0usize; LANES];
        let mut coef: [&[f64; PANEL_NODES]; LANES] = [&NO_PANEL; LANES];
        let mut pending = 0;
        let flush = |pending: usize,
                     x: &[f64; LANES],
                     coef: &[&[f64; PANEL_NODES]; LANES],
                     outer: &[f64; LANES],
                     beyond: &[bool; LANES],
                     slot: &[usize; LANES],
                     values: &mut [f64]| {
            let (mut b1, mut b2) = ([0.0; LANES], [0.0; LANES]);
            for k in (1..PANEL_NODES).rev() {
                for l in 0..LANES {
                    let b0 = 2.0 * x[l] * b1[l] - b2[l] + coef[l][k];
                    b2[l] = b1[l];
                    b1[l] = b0;
                }
            }
            for l in 0..pending {
                let u = x[l] * b1[l] - b2[l] + coef[l][0];
                values[slot[l]] = if beyond[l] { outer[l] + u } else { u };
            }
        };
        for (i, &w) in a.iter().chain(b).enumerate() {
            let w = w.abs();
            let (panel, v) = self.panel0(w);
            match panel {
                // the recurrence of no table is exactly 0, and v + 0 = v
                None => values[i] = v,
                Some(p) => {
                    x[pending] = (2.0 * w - p.a - p.b) / (p.b - p.a);
                    coef[pending] = &p.coef0;
                    outer[pending] = v;
                    beyond[pending] = w > self.series_start;
                    slot[pending] = i;
                    pending += 1;
                    if pending == LANES {
                        flush(pending, &x, &coef, &outer, &beyond, &slot, &mut values);
                        pending = 0;
                    }
                }
            }
        }
        if pending > 0 {
            flush(pending, &x, &coef, &outer, &beyond, &slot, &mut values);
        }
        for (i, o) in out.iter_mut().enumerate() {
            *o = values[i] + values[m + i];
        }
    }

    /// The table of `ℒ₀` at `w ≥ 0` (a near panel, or a far panel of the exponential part;
    /// `None` beyond the pole series) and the part `1/(πw²)` beyond the near tables, as in
    /// [`Self::kernel_positive`].
    fn panel0(&self, w: f64) -> (Option<&Panel>, f64) {
        let t = self.tables();
        if w <= self.series_start {
            let width = self.series_start / t.near.len() as f64;
            let i = ((w / width) as usize).min(t.near.len() - 1);
            return (Some(&t.near[i]), 0.0);
        }
        let v = self.algebraic(0, w) + self.polynomial(0, w);
        if w < t.series_end {
            let i = self.far_panel(w);
            (Some(&t.far[i]), v)
        } else {
            (None, v)
        }
    }

    /// The far panel `[2^i, 2^{i+1}] × series_start` holding `w > series_start`: `i` is the
    /// binary exponent of `w / series_start` (read off its bits; `log2` costs more).
    fn far_panel(&self, w: f64) -> usize {
        let r = w / self.series_start;
        let exponent = ((r.to_bits() >> 52) & 0x7ff) as usize;
        exponent
            .saturating_sub(1023)
            .min(self.tables().far.len() - 1)
    }

    fn kernel_positive(&self, n: usize, w: f64) -> f64 {
        let t = self.tables();
        if w <= self.series_start {
            let width = self.series_start / t.near.len() as f64;
            let i = ((w / width) as usize).min(t.near.len() - 1);
            return t.near[i].eval(n, w);
        }
        let mut v = self.algebraic(n, w) + self.polynomial(n, w);
        if w < t.series_end {
            let i = self.far_panel(w);
            v += t.far[i].eval(n, w);
        }
        v
    }

    /// The algebraic part of `ℒ_n` for `w > 0`: the antiderivatives of `1/(πw²)`.
    fn algebraic(&self, n: usize, w: f64) -> f64 {
        match n {
            0 => 1.0 / (PI * w * w),
            1 => -1.0 / (PI * w),
            2 => -w.ln() / PI,
            3 => -(w * w.ln() - w) / PI,
            _ => -(0.5 * w * w * w.ln() - 0.75 * w * w) / PI,
        }
    }

    /// The polynomial part `R_n` beyond the near tables (integration constants).
    fn polynomial(&self, n: usize, w: f64) -> f64 {
        let u = w - self.series_start;
        let e = &self.tables().constants;
        match n {
            0 => 0.0,
            1 => e[1],
            2 => e[2] + e[1] * u,
            3 => e[3] + e[2] * u + e[1] * u * u / 2.0,
            _ => e[4] + e[3] * u + e[2] * u * u / 2.0 + e[1] * u.powi(3) / 6.0,
        }
    }

    /// The exponential (pole-series) part of `ℒ_n` at `w > 0`.
    fn exponential(&self, n: usize, w: f64) -> f64 {
        self.terms.iter().map(|t| t.eval(n, w)).sum()
    }

    /// `ℒ₀ … ℒ₄` at `w ≥ 0` by Gauss–Legendre quadrature of the Fourier integrals (for the
    /// near tables and for checks): `ℒ_n = (1/π)∫ f(q) wⁿ γ_n(qw) dq`.
    pub fn kernel_by_quadrature(&self, w: f64) -> [f64; 5] {
        self.quadrature_sums(w, true)
    }

    /// `(1/π)∫ f(q) wⁿ γ_n(qw) dq` for `n = 0 … 4`, or without the `wⁿ` (`powers` false): the
    /// sums of [`Self::kernel_by_quadrature`] and [`Self::scaled_kernel_by_quadrature`].
    fn quadrature_sums(&self, w: f64, powers: bool) -> [f64; 5] {
        let mut out = [0.0; 5];
        for &(q, weight, f, _) in self.q_rule() {
            let y = q * w;
            let mut wn = 1.0;
            for (n, o) in out.iter_mut().enumerate() {
                let (g, _) = gamma_delta(n, y);
                *o += weight * wn * f * g;
                if powers {
                    wn *= w;
                }
            }
        }
        out.map(|v| v / PI)
    }

    /// `ℒ_n(w)/wⁿ = (1/π)∫ f(q) γ_n(qw) dq` for `n = 0 … 4` (`w ≥ 0`; at `w = 0` the Taylor
    /// coefficients `ℒ₀(0)/n!`), by the quadrature of [`Self::kernel_by_quadrature`].
    fn scaled_kernel_by_quadrature(&self, w: f64) -> [f64; 5] {
        self.quadrature_sums(w, false)
    }

    /// The distance `d` from the real axis of the nearest singularity of `P(q) − q` (complex
    /// `q`): `P − q` is analytic in the strip `|Im q| < d`, which sets how wide a
    /// Gauss–Legendre panel in `q` may be (the sphere's Fourier–Bessel rule,
    /// [`crate::model::layer_axisymmetric`]). It is the nearest of the poles of `P` that the
    /// kernel's pole series is made of (`pole_terms`). Bonded: the zeros of `κ sinh 2q − 2q`
    /// (the denominator of [`Self::stiffness_excess`]); for `κ > 1` the nearest is `q = i y/2`
    /// with `κ sin y = y`, `y ∈ (0, π)` (0.2416 at ν = 0.49, 0.8829 at ν = 0.3, 1.1394 at
    /// ν = 0); for `κ = 1` (ν = 1/2) the zero at `q = 0` is the removable `P ~ (3/2)/q²`,
    /// cancelled in the sums by `J₀ − 1` (module docs of `layer_axisymmetric`), and the nearest
    /// are the complex zeros of `sinh z = z`, `z = ±2.7687 + 7.4977i`: `d` = 3.7488. Sliding:
    /// the zeros of `1 − e^{−2q}`, `q = iπn`: `d = π`.
    pub fn excess_analyticity(&self) -> f64 {
        self.excess_analyticity
    }

    /// The coefficient `p` of `P ~ p/q²` (3/2 for the bonded incompressible layer, else 0): the
    /// part `p/sinh² q` of `P − q` acts through [`incompressible_kernel`] (docs/layers.md).
    pub fn pole(&self) -> f64 {
        self.pole
    }

    /// The quadrature rule in `q` with `f(q)` and `1/sinh² q` at its nodes.
    fn q_rule(&self) -> &[(f64, f64, f64, f64)] {
        // built in `build` (stored in a OnceLock per response)
        self.rule.get_or_init(|| {
            let gl = gauss_legendre(16);
            let mut edges = vec![0.0];
            let mut e = 2f64.powi(-16);
            while e < 0.25 {
                edges.push(e);
                e *= 2.0;
            }
            let mut e = 0.25;
            while e < 40.0 + 1e-9 {
                edges.push(e);
                e += 0.25;
            }
            let mut rule = Vec::with_capacity(edges.len() * 16);
            for pair in edges.windows(2) {
                let (a, b) = (pair[0], pair[1]);
                for &(x, wt) in &gl {
                    let q = 0.5 * (a + b) + 0.5 * (b - a) * x;
                    let w = 0.5 * (b - a) * wt;
                    let s2 = if self.pole == 0.0 {
                        0.0
                    } else {
                        let s = q.sinh();
                        1.0 / (s * s)
                    };
                    rule.push((q, w, self.regular_excess(q), s2));
                }
            }
            rule
        })
    }
}

impl LayerResponse {
    /// Builds the response of `(ν, base)`: the poles of `P`, the near tables by quadrature, the
    /// pole series beyond, and the check that the two agree where they meet.
    fn build(poisson: f64, base: Base) -> Result<LayerResponse> {
        let kappa = 3.0 - 4.0 * poisson;
        let pole = if base == Base::Bonded && poisson == 0.5 {
            1.5
        } else {
            0.0
        };
        let mut r = LayerResponse {
            poisson,
            base,
            kappa,
            pole,
            series_start: 1.5,
            terms: Vec::new(),
            tables: OnceLock::new(),
            kernel_decay: 0.0,
            deflection_decay: 0.0,
            stiffness_at_zero: 0.0,
            excess_analyticity: 0.0,
            rule: OnceLock::new(),
        };
        r.stiffness_at_zero = r.stiffness_excess(0.0);
        r.terms = pole_terms(base, kappa)?;
        // the poles of P itself (before the incompressible layer's split adds those of
        // p/sinh² q, which P − q does not have): Im q = −Re a of each term
        r.excess_analyticity = r
            .terms
            .iter()
            .map(|t| -t.a.re)
            .fold(f64::INFINITY, f64::min);
        if pole != 0.0 {
            // −p/sinh² q in f: double poles at iπn, each giving p w e^{−πnw}
            r.terms.extend((1..=24).map(|n| Term {
                a: Complex64::new(-PI * n as f64, 0.0),
                c: Complex64::new(0.0, 0.0),
                d: Complex64::new(pole, 0.0),
            }));
        }
        r.kernel_decay = r
            .terms
            .iter()
            .map(|t| -t.a.re)
            .fold(f64::INFINITY, f64::min);
        r.deflection_decay = deflection_decay(base, kappa)?;
        Ok(r)
    }

    /// The tables of `ℒ_n`, built on first use (a few ms of quadrature) and checked: the near
    /// tables and the pole series beyond must agree where they meet. The cylinder on a layer
    /// asks for them when it is made ([`crate::model::cylinder_layer::CylinderOnLayer::new`]),
    /// so that a failed check is its error; the sphere on a layer never needs them.
    pub fn kernel_tables(&self) -> Result<()> {
        if self.tables.get().is_none() {
            let built = self.build_tables()?;
            let _ = self.tables.set(built);
        }
        Ok(())
    }

    /// The tables of `ℒ_n` (built here if [`Self::kernel_tables`] was not called first; their
    /// check then cannot fail the caller, and a failed check makes every kernel value NaN,
    /// which the solver refuses as a non-finite matrix).
    fn tables(&self) -> &KernelTables {
        self.tables.get_or_init(|| {
            self.build_tables().unwrap_or_else(|_| {
                let nan = Panel {
                    a: 0.0,
                    b: self.series_start,
                    coef: std::array::from_fn(|_| vec![f64::NAN]),
                    coef0: [f64::NAN; PANEL_NODES],
                    scaled: false,
                };
                KernelTables {
                    near: vec![nan.clone()],
                    far: vec![nan],
                    series_end: f64::INFINITY,
                    constants: [f64::NAN; 5],
                }
            })
        })
    }

    /// Builds the tables of [`Self::kernel_tables`].
    fn build_tables(&self) -> Result<KernelTables> {
        let r = self;
        let (poisson, base) = (self.poisson, self.base);
        // near tables: [0, 1.5] in three panels (ℒ is analytic in |Im w| < 2)
        let panels = 3;
        let width = r.series_start / panels as f64;
        let near: Vec<Panel> = (0..panels)
            .map(|i| {
                if i == 0 {
                    // ℒ_n/wⁿ at the panel of w = 0 (`Panel::scaled`)
                    let mut p = Panel::new(0.0, width, 22, &|w| r.scaled_kernel_by_quadrature(w));
                    p.scaled = true;
                    p
                } else {
                    Panel::new(i as f64 * width, (i + 1) as f64 * width, 22, &|w| {
                        r.kernel_by_quadrature(w)
                    })
                }
            })
            .collect();
        // the pole series beyond, on panels doubling in length, up to where it is negligible
        let scale = r
            .terms
            .iter()
            .map(|t| (t.c.norm() + t.d.norm()) / t.a.norm().min(1.0).powi(5))
            .fold(1.0, f64::max);
        let series_end = (scale.ln() + 42.0) / r.kernel_decay;
        let mut a = r.series_start;
        let mut far = Vec::new();
        while a < series_end {
            far.push(Panel::new(a, 2.0 * a, 24, &|w| {
                std::array::from_fn(|n| r.exponential(n, w))
            }));
            a *= 2.0;
        }
        let w = r.series_start;
        let last = &near[panels - 1];
        let constants: [f64; 5] = std::array::from_fn(|m| {
            if m == 0 {
                0.0
            } else {
                last.eval(m, w) - r.algebraic(m, w) - r.exponential(m, w)
            }
        });
        let near0 = last.eval(0, w);
        let series0 = r.algebraic(0, w) + r.exponential(0, w);
        if (near0 - series0).abs() > 1e-11 * (1.0 + near0.abs()) {
            return Err(Error::Numerical(format!(
                "layer kernel (nu = {poisson}, {base}): the pole series ({series0}) and the \
                 quadrature ({near0}) disagree at w = {w}"
            )));
        }
        Ok(KernelTables {
            near,
            far,
            series_end: a,
            constants,
        })
    }
}

/// The exponential terms of `ℒ₀` for `w > 0`, from the poles of `P` in the upper half plane.
///
/// Bonded: simple poles at the zeros of `N(q) = κ sinh 2q − 2q`: a pole `q` in the first
/// quadrant, with its mirror `−q̄`, gives `−2 Im(r e^{iqw})`, `r = q D(q)/N'(q)`; an imaginary
/// pole `iy` (κ > 1) gives `Re(i r e^{−yw})`. Sliding, `P = q coth q + q²/sinh² q`: double poles
/// at `iπn`, each giving `πn(πnw − 3) e^{−πnw}`.
fn pole_terms(base: Base, kappa: f64) -> Result<Vec<Term>> {
    const POLES: usize = 24;
    let i = Complex64::new(0.0, 1.0);
    match base {
        Base::Sliding => Ok((1..=POLES)
            .map(|n| {
                let n = n as f64;
                Term {
                    a: Complex64::new(-PI * n, 0.0),
                    c: Complex64::new(-3.0 * PI * n, 0.0),
                    d: Complex64::new(PI * PI * n * n, 0.0),
                }
            })
            .collect()),
        Base::Bonded => {
            let d_of =
                |q: Complex64| kappa * (2.0 * q).cosh() + 2.0 * q * q + 0.5 * (1.0 + kappa * kappa);
            let dn_of = |q: Complex64| 2.0 * kappa * (2.0 * q).cosh() - 2.0;
            let mut terms = Vec::new();
            if kappa > 1.0 {
                // κ sin ζ = ζ, ζ ∈ (0, π): the imaginary zero z = iζ of κ sinh z − z
                let zeta = bisect(|z| kappa * z.sin() - z, 1e-300, PI);
                let q = i * (0.5 * zeta);
                let r = q * d_of(q) / dn_of(q);
                terms.push(Term {
                    a: i * q,
                    c: i * r,
                    d: Complex64::new(0.0, 0.0),
                });
            }
            let mut last_im = 0.0;
            for n in 1..=POLES {
                let nf = n as f64;
                let mut z =
                    Complex64::new(((4.0 * nf + 1.0) * PI / kappa).ln(), (2.0 * nf + 0.5) * PI);
                let mut converged = false;
                for _ in 0..60 {
                    let dz = (kappa * z.sinh() - z) / (kappa * z.cosh() - 1.0);
                    z -= dz;
                    if dz.norm() <= 1e-15 * z.norm() {
                        converged = true;
                        break;
                    }
                }
                if !converged || z.im <= last_im + 1.0 || z.re <= 0.0 {
                    return Err(Error::Numerical(format!(
                        "layer kernel: zero {n} of {kappa} sinh z = z not found (at {z})"
                    )));
                }
                last_im = z.im;
                let q = 0.5 * z;
                let r = q * d_of(q) / dn_of(q);
                terms.push(Term {
                    a: i * q,
                    c: 2.0 * i * r,
                    d: Complex64::new(0.0, 0.0),
                });
            }
            Ok(terms)
        }
    }
}

/// The decay rate (in `x/t`) of the layer's surface deflection without surface tension: the
/// zero of `P` nearest the real axis (bonded: `D(iy) = κ cos 2y − 2y² + (1+κ²)/2 = 0`; sliding:
/// `sinh z + z = 0`, `z = 2q`, whose first zero is `2.2507 + 4.2124i`).
fn deflection_decay(base: Base, kappa: f64) -> Result<f64> {
    match base {
        Base::Bonded => Ok(bisect(
            |y| kappa * (2.0 * y).cos() - 2.0 * y * y + 0.5 * (1.0 + kappa * kappa),
            0.0,
            2.0,
        )),
        Base::Sliding => {
            let mut z = Complex64::new(2.25, 4.21);
            for _ in 0..60 {
                let dz = (z.sinh() + z) / (z.cosh() + 1.0);
                z -= dz;
                if dz.norm() < 1e-15 {
                    break;
                }
            }
            Ok(0.5 * z.im)
        }
    }
}

/// A root of `f` in `[a, b]` (`f(a) > 0 > f(b)` or the reverse), by bisection to full precision.
fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let fa = f(a);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m == a || m == b {
            break;
        }
        if (f(m) > 0.0) == (fa > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// `M(w) = (1/π)∫_0^∞ q² cos(qw)/sinh² q dq = (π/2)(x cosh x − sinh x)/sinh³ x`, `x = πw/2`: the
/// kernel of the bonded incompressible layer's `q²/sinh² q` (even, `M(0) = π/6`, `∫M = 1`,
/// decaying like `π² |w| e^{−π|w|}`).
pub fn incompressible_kernel(w: f64) -> f64 {
    let x = 0.5 * PI * w.abs();
    if x > 300.0 {
        return 0.0;
    }
    if x < 0.5 {
        // x cosh x − sinh x = Σ_{n≥1} 2n x^{2n+1}/(2n+1)!, sinh x = x Σ x^{2n}/(2n+1)!
        let x2 = x * x;
        // num = (x cosh x − sinh x)/x³ = Σ_{n≥1} 2n x^{2n−2}/(2n+1)!, sh = sinh x / x
        let (mut num, mut sh) = (0.0, 1.0);
        let mut term = 1.0; // x^{2n−2}/(2n+1)! · (2n)(2n+1) … built up below
        for n in 1..12 {
            // term = x^{2n−2}/(2n+1)!
            term /= (2 * n) as f64 * (2 * n + 1) as f64;
            if n > 1 {
                term *= x2;
            }
            num += 2.0 * n as f64 * term;
            sh += term * x2;
        }
        return 0.5 * PI * num / (sh * sh * sh);
    }
    let e = (-2.0 * x).exp();
    // cosh/sinh = (1 + e)/(1 − e), 1/sinh² = 4e/(1 − e)²
    let coth = (1.0 + e) / (1.0 - e);
    let csch2 = 4.0 * e / ((1.0 - e) * (1.0 - e));
    0.5 * PI * (x * coth - 1.0) * csch2
}

/// `∫_0^w M = sinh_minus_x(πw)/(4 sinh²(πw/2))` (odd, `→ ±1/2`).
pub fn incompressible_kernel_integral(w: f64) -> f64 {
    let x = 0.5 * PI * w.abs();
    let sign = w.signum();
    if x > 300.0 {
        return 0.5 * sign;
    }
    if x == 0.0 {
        return 0.0;
    }
    if x < 10.0 {
        let s = x.sinh();
        return sign * sinh_minus_x(2.0 * x) / (4.0 * s * s);
    }
    let e = (-2.0 * x).exp();
    // (sinh 2x − 2x)/(4 sinh² x) = [(1 − e²)/2 − 2x e]/(1 − e)²
    sign * (0.5 * (1.0 - e * e) - 2.0 * x * e) / ((1.0 - e) * (1.0 - e))
}

fn poisoned() -> Error {
    Error::Numerical("the layer kernel cache is poisoned (a panic in another thread)".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cases() -> Vec<(f64, Base)> {
        vec![
            (0.0, Base::Bonded),
            (0.3, Base::Bonded),
            (0.45, Base::Bonded),
            (0.49, Base::Bonded),
            (0.5, Base::Bonded),
            (0.5, Base::Sliding),
        ]
    }

    /// The strip of analyticity of `P − q` against mpmath's zeros of `κ sinh z − z` (the
    /// imaginary ones `z = iy`, `κ sin y = y`, for ν = 0, 0.2, 0.3, 0.4, 0.45, 0.49, and the
    /// first complex one for ν = 1/2), the bonded denominator `κ sinh 2q − 2q` vanishing there
    /// (as `κ sin 2d = 2d`), and the sliding layer's `iπ`.
    #[test]
    fn excess_analyticity_is_the_nearest_pole() {
        for (nu, y) in [
            (0.0, 2.278_862_660_075_828),
            (0.2, 2.000_237_158_599_492),
            (0.3, 1.765_862_664_169_832),
            (0.4, 1.372_589_846_084_879),
            (0.45, 1.026_738_291_370_97),
            (0.49, 0.483_197_441_998_164_8),
        ] {
            let r = LayerResponse::get(nu, Base::Bonded).unwrap();
            let d = r.excess_analyticity();
            assert!(
                (d - 0.5 * y).abs() < 1e-12,
                "nu {nu}: {d} against {}",
                0.5 * y
            );
            let k = 3.0 - 4.0 * nu;
            assert!((k * (2.0 * d).sin() - 2.0 * d).abs() < 1e-14, "nu {nu}");
        }
        // the first complex zero of sinh z = z, 2.768 678 + 7.497 676 28i (mpmath)
        let d = LayerResponse::get(0.5, Base::Bonded)
            .unwrap()
            .excess_analyticity();
        assert!((d - 0.5 * 7.497_676_277_776_385).abs() < 1e-12, "{d}");
        let d = LayerResponse::get(0.3, Base::Sliding)
            .unwrap()
            .excess_analyticity();
        assert_eq!(d, PI);
    }

    /// `kernel0_sums` (eight interleaved lanes, compiled for AVX2 where the CPU has it) is
    /// `kernel(0, a) + kernel(0, b)` bit for bit: arguments of both signs on the near tables,
    /// the far panels, beyond the pole series and at the panels' ends, in lengths that leave
    /// every remainder of a lane group.
    #[test]
    fn kernel_sums_are_the_scalar_kernels_bit_for_bit() {
        for (nu, base) in cases() {
            let r = LayerResponse::get(nu, base).unwrap();
            let end = r.tables().series_end;
            let mut w: Vec<f64> = (0..389)
                .map(|i| {
                    let u = (i as f64 * 0.618_033_988_749_895).fract();
                    let sign = if i % 3 == 0 { -1.0 } else { 1.0 };
                    sign * (1e-3 * (u * (4.0 * end / 1e-3).ln()).exp())
                })
                .collect();
            w.extend([0.0, 0.5, 1.0, 1.5, 3.0, 6.0, end, 2.0 * end, -1.5]);
            for m in [w.len(), 1, 7, 8, 9, 17] {
                let (a, b) = (&w[..m], &w[w.len() - m..]);
                let mut out = vec![0.0; m];
                r.kernel0_sums(a, b, &mut out);
                for i in 0..m {
                    let scalar = r.kernel(0, a[i]) + r.kernel(0, b[i]);
                    assert_eq!(
                        out[i].to_bits(),
                        scalar.to_bits(),
                        "nu {nu} {base}: w = {}, {}: {} vs {scalar}",
                        a[i],
                        b[i],
                        out[i]
                    );
                }
            }
        }
    }

    /// At small `w` the antiderivatives `ℒ_n ~ ℒ₀(0) wⁿ/n!` keep their relative accuracy (the
    /// near panel at 0 interpolates `ℒ_n/wⁿ`, `Panel::scaled`): within 1e-13 of the quadrature
    /// down to `w = 1e-8`, where an interpolant of `ℒ_n` itself (accurate to ~1e-16 absolute) is
    /// off by orders of magnitude for `n ≥ 2`; the thick layer's load functional multiplies
    /// `ℒ₄(2/T)` by `T²`.
    #[test]
    fn near_kernels_keep_their_relative_accuracy_at_small_w() {
        for (nu, base) in cases() {
            let r = LayerResponse::get(nu, base).unwrap();
            let width = r.series_start / r.tables().near.len() as f64;
            let mut worst: f64 = 0.0;
            for &w in &[1e-8, 1e-6, 2e-4, 1e-2, 0.1, 0.3, 0.9 * width] {
                let direct = r.kernel_by_quadrature(w);
                for (n, &d) in direct.iter().enumerate().skip(1) {
                    let v = r.kernel(n, w);
                    let err = ((v - d) / d).abs();
                    worst = worst.max(err);
                    assert!(
                        err < 1e-13,
                        "nu {nu} {base}: L_{n}({w}) = {v:e} vs quadrature {d:e} ({err:.1e})"
                    );
                }
            }
            eprintln!("nu {nu} {base}: worst relative {worst:.1e}");
        }
    }

    #[test]
    fn tables_and_pole_series_agree_with_quadrature() {
        for (nu, base) in cases() {
            let r = LayerResponse::get(nu, base).unwrap();
            let mut worst: f64 = 0.0;
            for &w in &[0.0, 0.1, 0.37, 0.9, 1.49, 1.51, 2.0, 3.3, 5.0, 8.0] {
                let direct = r.kernel_by_quadrature(w);
                for (n, &d) in direct.iter().enumerate() {
                    let v = r.kernel(n, w);
                    let err = (v - d).abs() / (1.0 + d.abs());
                    worst = worst.max(err);
                    assert!(
                        err < 1e-12,
                        "nu {nu} {base}: L_{n}({w}) = {v} vs quadrature {d}"
                    );
                }
            }
            eprintln!(
                "nu {nu} {base}: worst {worst:.1e}, decay {:.4}, deflection decay {:.4}, P(0) {:.4}, end {:.1}",
                r.kernel_decay, r.deflection_decay, r.stiffness_at_zero, r.tables().series_end
            );
        }
    }
}

#[cfg(test)]
mod incompressible_tests {
    use super::*;

    /// `M` and `∫M` against Gauss–Legendre quadrature of their Fourier integrals.
    #[test]
    fn incompressible_kernel_matches_its_fourier_integral() {
        let gl = gauss_legendre(20);
        for &w in &[0.0, 1e-3, 0.2, 0.31, 0.7, 1.5, 3.0, 6.0, 12.0] {
            let (mut m, mut g) = (0.0, 0.0);
            for i in 0..400 {
                let (a, b) = (i as f64 * 0.1, (i + 1) as f64 * 0.1);
                for &(x, wt) in &gl {
                    let q = 0.5 * (a + b) + 0.5 * (b - a) * x;
                    let wq = 0.5 * (b - a) * wt;
                    let s = if q == 0.0 { 1.0 } else { q / q.sinh() };
                    m += wq * s * s * (q * w).cos();
                    // ∫_0^w cos(qs) ds = sin(qw)/q
                    g += wq * s * s * if q == 0.0 { w } else { (q * w).sin() / q };
                }
            }
            let (m, g) = (m / PI, g / PI);
            assert!(
                (incompressible_kernel(w) - m).abs() < 1e-14,
                "M({w}) = {} vs {m}",
                incompressible_kernel(w)
            );
            assert!(
                (incompressible_kernel_integral(w) - g).abs() < 1e-14,
                "G1({w}) = {} vs {g}",
                incompressible_kernel_integral(w)
            );
            assert!((incompressible_kernel(-w) - m).abs() < 1e-14);
        }
    }
}
