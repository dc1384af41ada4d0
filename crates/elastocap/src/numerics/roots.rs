//! Scalar root finding and minimisation (Brent's methods), for the searches along a material's
//! family of contacts (branches, pull-off, fits).

use crate::error::{Error, Result};

/// Brent's minimiser (golden section with parabolic steps) on `[a, b]`, to absolute tolerance
/// `tol` plus `1.5e-8 |x|`. Returns `(x, g(x))`.
pub(crate) fn brent_min(
    g: &mut dyn FnMut(f64) -> Result<f64>,
    a: f64,
    b: f64,
    tol: f64,
) -> Result<(f64, f64)> {
    const CGOLD: f64 = 0.381_966_011_250_105_1;
    let (mut a, mut b) = (a.min(b), a.max(b));
    let mut x = a + CGOLD * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = g(x)?;
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..200 {
        let xm = 0.5 * (a + b);
        let tol1 = 1.5e-8 * x.abs() + tol;
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            } else {
                q = -q;
            }
            let e_old = e;
            e = d;
            if p.abs() < (0.5 * q * e_old).abs() && p > q * (a - x) && p < q * (b - x) {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol1.copysign(xm - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { a - x } else { b - x };
            d = CGOLD * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = g(u)?;
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    Ok((x, fx))
}

/// Brent's root finder on a bracket `[a, b]` with `g(a) g(b) < 0`, to absolute tolerance `tol`.
pub(crate) fn brent_root(
    g: &mut dyn FnMut(f64) -> Result<f64>,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    tol: f64,
) -> Result<f64> {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    if fa * fb > 0.0 {
        return Err(Error::Numerical(format!(
            "root not bracketed in [{a}, {b}]"
        )));
    }
    let (mut c, mut fc) = (b, fb);
    let (mut d, mut e) = (b - a, b - a);
    for _ in 0..200 {
        if (fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0) {
            (c, fc) = (a, fa);
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            (a, b, c) = (b, c, b);
            (fa, fb, fc) = (fb, fc, fb);
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            let min1 = 3.0 * xm * q - (tol1 * q).abs();
            let min2 = (e * q).abs();
            if 2.0 * p < min1.min(min2) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        (a, fa) = (b, fb);
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = g(b)?;
    }
    Ok(b)
}

/// A Chebyshev interpolant of a smooth `g` on `[a, b]` from `n` values at the Chebyshev points
/// of the first kind: a cheap stand-in for `g` that only locates (minima, roots) before the
/// caller polishes with `g` itself.
#[derive(Clone, Debug)]
pub(crate) struct Chebyshev {
    a: f64,
    b: f64,
    coefficients: Vec<f64>,
}

impl Chebyshev {
    /// The interpolant of `g` on `[a, b]` with `n` nodes (deterministic: the nodes depend only
    /// on `a`, `b`, `n`).
    pub(crate) fn new(
        g: &mut dyn FnMut(f64) -> Result<f64>,
        a: f64,
        b: f64,
        n: usize,
    ) -> Result<Chebyshev> {
        use std::f64::consts::PI;
        let values = (0..n)
            .map(|i| {
                let x = (PI * (i as f64 + 0.5) / n as f64).cos();
                g(0.5 * (a + b) + 0.5 * (b - a) * x)
            })
            .collect::<Result<Vec<_>>>()?;
        let coefficients = chebyshev_coefficients(&values);
        Ok(Chebyshev { a, b, coefficients })
    }

    /// The size of the last two coefficients relative to the largest non-constant one (a
    /// measure of the interpolation error of the variation of `g`).
    pub(crate) fn tail(&self) -> f64 {
        chebyshev_tail(&self.coefficients)
    }

    /// The interpolant at `t` (Clenshaw).
    pub(crate) fn eval(&self, t: f64) -> f64 {
        clenshaw(&self.coefficients, chebyshev_x(self.a, self.b, t))
    }
}

/// The coefficients `c_m` of the Chebyshev series through `values` at the Chebyshev points of
/// the first kind `x_i = cos(π(i + 1/2)/n)`: `c_m = (2 − δ_{m0})/n Σ_i f_i cos(π m (i + 1/2)/n)`.
pub(crate) fn chebyshev_coefficients(values: &[f64]) -> Vec<f64> {
    use std::f64::consts::PI;
    let n = values.len();
    (0..n)
        .map(|m| {
            let sum: f64 = (0..n)
                .map(|i| values[i] * (PI * m as f64 * (i as f64 + 0.5) / n as f64).cos())
                .sum();
            sum * if m == 0 { 1.0 } else { 2.0 } / n as f64
        })
        .collect()
}

/// The size of the last two coefficients relative to the largest non-constant one (a measure
/// of the interpolation error of the variation).
pub(crate) fn chebyshev_tail(c: &[f64]) -> f64 {
    let n = c.len();
    let scale = c[1..].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if scale == 0.0 {
        return 0.0;
    }
    (c[n - 1].abs() + c[n - 2].abs()) / scale
}

/// `t ∈ [a, b]` mapped to `x ∈ [−1, 1]`.
fn chebyshev_x(a: f64, b: f64, t: f64) -> f64 {
    (2.0 * t - a - b) / (b - a)
}

/// `Σ_m c_m T_m(x)` (Clenshaw).
pub(crate) fn clenshaw(c: &[f64], x: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in c.iter().skip(1).rev() {
        let b0 = 2.0 * x * b1 - b2 + ck;
        b2 = b1;
        b1 = b0;
    }
    x * b1 - b2 + c[0]
}

/// `d/dx` of the Chebyshev series `Σ c_k T_k(x)` (the convention of [`chebyshev_coefficients`]
/// and [`clenshaw`]: `c_0` unhalved), as a series of the same convention:
/// `c'_{k−1} = c'_{k+1} + 2k c_k`, with the first coefficient halved (`[0]` for a constant).
pub(crate) fn chebyshev_derivative(c: &[f64]) -> Vec<f64> {
    let n = c.len();
    if n < 2 {
        return vec![0.0];
    }
    let mut d = vec![0.0; n + 1];
    for k in (1..n).rev() {
        d[k - 1] = d[k + 1] + 2.0 * k as f64 * c[k];
    }
    d[0] *= 0.5;
    d.truncate(n - 1);
    d
}

/// Value and `d/dt` of the Chebyshev series `c` on `[a, b]` at `t` (Clenshaw on the series and
/// on its derivative series, [`chebyshev_derivative`]).
pub(crate) fn chebyshev_value_and_slope(c: &[f64], a: f64, b: f64, t: f64) -> (f64, f64) {
    let x = chebyshev_x(a, b, t);
    let dvalue = clenshaw(&chebyshev_derivative(c), x);
    (clenshaw(c, x), dvalue * 2.0 / (b - a))
}
