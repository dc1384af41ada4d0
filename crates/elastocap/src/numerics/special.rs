//! Special functions that no well-kept crate provides in the form we need: the sine and cosine
//! integrals, which are the exact product-integration weights of the sinc basis.
//!
//! $$\operatorname{Si}(x) = \int_0^x \frac{\sin t}{t}\,dt, \qquad
//!   \operatorname{Ci}(x) = \gamma + \ln x + \int_0^x \frac{\cos t - 1}{t}\,dt .$$

/// The Euler–Mascheroni constant γ.
pub const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Sine and cosine integrals `(Si(x), Ci(x))`, to about 1e-15 (absolute for |value| < 1).
///
/// Power series for `x < 2`; for `x ≥ 2` the continued fraction of the exponential integral
/// `E₁(ix) = −Ci(x) + i(Si(x) − π/2)`, evaluated by the modified Lentz method.
/// `Si` is odd, so `sici(-x).0 == -sici(x).0`; `Ci(x)` is returned for `|x|` (its real part).
/// At `x = 0`, `Ci` is `-∞`.
pub fn sici(x: f64) -> (f64, f64) {
    let sign = if x < 0.0 { -1.0 } else { 1.0 };
    let x = x.abs();
    if x == 0.0 {
        return (0.0, f64::NEG_INFINITY);
    }
    if x < 2.0 {
        let (si, cin) = series(x);
        (sign * si, EULER_GAMMA + x.ln() - cin)
    } else {
        let (si, ci) = continued_fraction(x);
        (sign * si, ci)
    }
}

/// `(Si(x), Cin(x))` with `Cin(x) = ∫₀ˣ (1 − cos t)/t dt`, by their Maclaurin series
/// `Si = Σ (−1)ⁿ x^{2n+1}/((2n+1)(2n+1)!)`, `Cin = Σ_{n≥1} (−1)^{n+1} x^{2n}/(2n (2n)!)`.
fn series(x: f64) -> (f64, f64) {
    let mut si = 0.0;
    let mut cin = 0.0;
    let mut power = x; // x^k / k!, k = 1, 2, 3, ...
    let mut k = 1u32;
    let mut sign = 1.0;
    while k < 40 {
        si += sign * power / f64::from(k);
        power *= x / f64::from(k + 1);
        cin += sign * power / f64::from(k + 1);
        power *= x / f64::from(k + 2);
        sign = -sign;
        k += 2;
    }
    (si, cin)
}

fn continued_fraction(x: f64) -> (f64, f64) {
    // Lentz evaluation of E1(ix) = 1/(1+ix- 1/(3+ix- 4/(5+ix- ...))) · e^{-ix}
    let tiny = 1e-300;
    let mut b = (1.0, x);
    let mut c = (1.0 / tiny, 0.0);
    let mut d = cinv(b);
    let mut h = d;
    for i in 2..200 {
        let a = -((i - 1) as f64).powi(2);
        b.0 += 2.0;
        d = cinv(cadd(cscale(d, a), b));
        c = cadd(b, cscale(cinv(c), a));
        let del = cmul(c, d);
        h = cmul(h, del);
        if (del.0 - 1.0).abs() + del.1.abs() < 1e-16 {
            break;
        }
    }
    let (s, co) = x.sin_cos();
    let h = cmul((co, -s), h);
    (std::f64::consts::FRAC_PI_2 + h.1, -h.0)
}

#[inline]
fn cadd(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 + b.0, a.1 + b.1)
}
#[inline]
fn cscale(a: (f64, f64), s: f64) -> (f64, f64) {
    (a.0 * s, a.1 * s)
}
#[inline]
fn cmul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}
#[inline]
fn cinv(a: (f64, f64)) -> (f64, f64) {
    // Smith's algorithm, safe against overflow
    if a.0.abs() >= a.1.abs() {
        let r = a.1 / a.0;
        let den = a.0 + a.1 * r;
        (1.0 / den, -r / den)
    } else {
        let r = a.0 / a.1;
        let den = a.0 * r + a.1;
        (r / den, -1.0 / den)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference values from mpmath (50 digits) `si(x)`, `ci(x)`, rounded to 17 digits.
    const TABLE: [(f64, f64, f64); 8] = [
        (1e-8, 1.0e-8, -17.843_465_079_050_833),
        (0.5, 0.493_107_418_043_066_97, -0.177_784_078_806_612_68),
        (1.0, 0.946_083_070_367_183, 0.337_403_922_900_968_14),
        (1.999, 1.604_958_110_393_612_9, 0.423_188_726_794_006_2),
        (2.0, 1.605_412_976_802_694_8, 0.422_980_828_774_865),
        (
            std::f64::consts::PI,
            1.851_937_051_982_466_2,
            0.073_667_912_046_425_49,
        ),
        (10.0, 1.658_347_594_218_874, -0.045_456_433_004_455_37),
        (1000.0, 1.570_233_121_968_771_3, 0.000_826_315_511_090_578_8),
    ];

    #[test]
    fn matches_reference_table() {
        for &(x, si, ci) in &TABLE {
            let (s, c) = sici(x);
            assert!(
                (s - si).abs() <= 1e-15 * si.abs().max(1.0),
                "Si({x}) = {s} vs {si}"
            );
            assert!(
                (c - ci).abs() <= 1e-15 * ci.abs().max(1.0),
                "Ci({x}) = {c} vs {ci}"
            );
        }
    }
}
