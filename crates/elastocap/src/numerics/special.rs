//! Special functions that no well-kept crate provides in the form we need: the sine and cosine
//! integrals, which are the exact product-integration weights of the sinc basis, and a
//! logarithm whose loops vectorise ([`fast_ln`]).
//!
//! $$\operatorname{Si}(x) = \int_0^x \frac{\sin t}{t}\,dt, \qquad
//!   \operatorname{Ci}(x) = \gamma + \ln x + \int_0^x \frac{\cos t - 1}{t}\,dt .$$

/// The Euler–Mascheroni constant γ.
pub const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// `ln x` for positive finite `x` (normal or subnormal) by fdlibm's algorithm (that of FreeBSD's
/// and musl's `log`, error below 1 ulp) without its branches for special arguments, so that a
/// loop of it vectorises (the sphere's node weights take two per node pair,
/// [`crate::model::sphere`]): `x = 2^k (1 + f)` with `√2/2 ≤ 1 + f < √2`, `s = f/(2 + f)`,
///
/// $$ \ln x = k \ln 2 + f - \tfrac{f^2}{2} + s\Big(\tfrac{f^2}{2} + R(s^2)\Big), $$
///
/// `R` fdlibm's minimax polynomial of degree 7 in `s²`, `ln 2` in two parts. Every operation
/// is rounded as written (no fused or reassociated one), so the scalar and the AVX2 builds give
/// the same bits. Zero, negative, infinite and NaN arguments give unspecified values.
#[inline(always)]
pub fn fast_ln(x: f64) -> f64 {
    const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
    const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
    const LG1: f64 = f64::from_bits(0x3fe5_5555_5555_5593);
    const LG2: f64 = f64::from_bits(0x3fd9_9999_9997_fa04);
    const LG3: f64 = f64::from_bits(0x3fd2_4924_9422_9359);
    const LG4: f64 = f64::from_bits(0x3fcc_71c5_1d8e_78af);
    const LG5: f64 = f64::from_bits(0x3fc7_4664_96cb_03de);
    const LG6: f64 = f64::from_bits(0x3fc3_9a09_d078_c69f);
    const LG7: f64 = f64::from_bits(0x3fc2_f112_df3e_5244);
    // subnormals scaled into the normal range by 2^54
    let small = x < f64::MIN_POSITIVE;
    let x = if small {
        x * f64::from_bits(0x4350_0000_0000_0000)
    } else {
        x
    };
    let shift = if small { 54.0 } else { 0.0 };
    // the high word plus 0x3ff00000 − 0x3fe6a09e: its exponent field is then k + 1023, and the
    // mantissa with the high word 0x3fe6a09e added back is 1 + f in [√2/2, √2)
    let u = x.to_bits().wrapping_add((0x3ff0_0000 - 0x3fe6_a09e) << 32);
    let exponent = u >> 52;
    let f = f64::from_bits((u & 0x000f_ffff_ffff_ffff) + (0x3fe6_a09e << 32)) - 1.0;
    // k exactly, without an integer conversion: 2^52 + e, less 2^52 + 1023
    let k = f64::from_bits(0x4330_0000_0000_0000 | exponent) - 4_503_599_627_371_519.0 - shift;
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2 + w * (LG4 + w * LG6));
    let t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
    let r = t2 + t1;
    s * (hfsq + r) + k * LN2_LO - hfsq + f + k * LN2_HI
}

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

    /// [`fast_ln`] against the platform's `ln` (itself within about half an ulp) at 200 000
    /// log-uniform points from the subnormals to 1e300, at the ends of the reduction interval
    /// and at powers of two: never more than 1 ulp apart (measured: the largest difference), and
    /// against mpmath values.
    #[test]
    fn fast_ln_is_the_logarithm_to_an_ulp() {
        let ulp = |v: f64| {
            let b = v.abs().to_bits();
            f64::from_bits(b + 1) - f64::from_bits(b)
        };
        let mut worst = 0.0f64;
        let mut differ = 0usize;
        let mut check = |x: f64| {
            let (a, b) = (fast_ln(x), x.ln());
            let d = if a == b { 0.0 } else { (a - b).abs() / ulp(b) };
            differ += usize::from(d > 0.0);
            worst = worst.max(d);
            assert!(d <= 1.0, "x = {x:e}: {a:e} against {b:e}");
        };
        // a fixed sequence: the golden ratio's fractional parts
        let mut u = 0.5f64;
        for _ in 0..200_000 {
            u = (u + 0.618_033_988_749_894_9).fract();
            check(10f64.powf(-315.0 + 615.0 * u));
        }
        for e in -1074..1024 {
            let p = 2f64.powi(e);
            for x in [
                p,
                p * std::f64::consts::FRAC_1_SQRT_2,
                p * std::f64::consts::SQRT_2,
            ] {
                if x.is_finite() && x > 0.0 {
                    check(x);
                    check(f64::from_bits(x.to_bits() + 1));
                    check(f64::from_bits(x.to_bits() - 1));
                }
            }
        }
        check(1.0);
        assert_eq!(fast_ln(1.0), 0.0);
        eprintln!("fast_ln: {differ} values differ from ln, by at most {worst} ulp");
        // mpmath (40 digits) of the doubles, rounded to 20 (ln 2 and ln 10: the constants)
        #[allow(clippy::excessive_precision)]
        for (x, v) in [
            (2.0, std::f64::consts::LN_2),
            (10.0, std::f64::consts::LN_10),
            (1e-300, -690.77552789821370518),
            (5e-324, -744.44007192138126231),
            (1.0000001, 9.9999995058387045178e-8),
            (0.7, -0.35667494393873244235),
            (1e300, 690.77552789821370526),
        ] {
            assert!(
                (fast_ln(x) - v).abs() <= ulp(v),
                "{x}: {} against {v}",
                fast_ln(x)
            );
        }
    }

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
