//! Complete elliptic integrals split into their logarithmic and analytic parts near `m → 1`,
//! for the singular-kernel quadrature of the sphere.
//!
//! With the complementary parameter `m₁ = 1 − m` (which the callers form without cancellation,
//! `m₁ = ((X − T)/(X + T))²`),
//!
//! $$ K(m) = b_K(m_1)\,\ln\frac{16}{m_1} + a_K(m_1), \qquad
//!    E(m) = b_E(m_1)\,\ln\frac{16}{m_1} + 1 + a_E(m_1), $$
//!
//! with `b_K = K(m₁)/π`, `b_E = (K(m₁) − E(m₁))/π` and `a_K`, `a_E` analytic, vanishing at
//! `m₁ = 0` (DLMF 19.12.1–2):
//! `b_K = ½ Σ c_n² m₁ⁿ`, `a_K = Σ c_n² α_n m₁ⁿ`, `b_E = ¼ Σ e_n m₁ⁿ⁺¹`,
//! `a_E = ½ Σ e_n β_n m₁ⁿ⁺¹`, where `c_n = (½)_n/n!`, `e_n = (½)_n(3/2)_n/(n!(n+1)!)`,
//! `α_n = −Σ_{j=1}^n 1/(j(2j−1))` and `β_n = α_n − 1/((2n+1)(2n+2))`.
//! Series for `m₁ < 0.3` (terms fall like `m₁ⁿ`), the `ellip` crate's `K`, `E` otherwise.

/// The split of `K(m)` and `E(m)`; the `b_E` and `a_E` parts are returned divided by `m₁`,
/// since the sphere kernel divides them by `X − T ∝ m₁^{1/2}`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LogSplit {
    /// `b_K(m₁) = K(m₁)/π`, the coefficient of `ln(16/m₁)` in `K(m)`.
    pub bk: f64,
    /// `a_K(m₁) = K(m) − b_K ln(16/m₁)`.
    pub ak: f64,
    /// `b_E(m₁)/m₁`.
    pub be_over_m1: f64,
    /// `a_E(m₁)/m₁ = (E(m) − 1 − b_E ln(16/m₁))/m₁`.
    pub ae_over_m1: f64,
}

/// Splits `K(m)` and `E(m)` for `0 ≤ m₁ = 1 − m ≤ 1` (both given, consistent).
pub fn log_split(m: f64, m1: f64) -> LogSplit {
    if m1 < 0.3 {
        return series(m1);
    }
    let (k, e) = ellip::ellipke(m).unwrap_or((f64::NAN, f64::NAN));
    // K(m₁), E(m₁) with m₁ → 1 (m → 0, far from the diagonal): from the split in m itself,
    // since m₁ = 1 − m rounds to 1 and K(1) = ∞.
    let (kc, ec) = if m < 0.3 {
        let c = series(m);
        let l = (16.0 / m).ln();
        (c.bk * l + c.ak, 1.0 + m * (c.be_over_m1 * l + c.ae_over_m1))
    } else {
        ellip::ellipke(m1).unwrap_or((f64::NAN, f64::NAN))
    };
    let l = (16.0 / m1).ln();
    let bk = kc / std::f64::consts::PI;
    let be = (kc - ec) / std::f64::consts::PI;
    LogSplit {
        bk,
        ak: k - bk * l,
        be_over_m1: be / m1,
        ae_over_m1: (e - 1.0 - be * l) / m1,
    }
}

/// Terms of the series: `m₁ⁿ` falls below 1e-19 by `n = 37` for `m₁ < 0.3`.
const SERIES_TERMS: usize = 48;

/// The coefficients of `m₁ⁿ` in `b_K`, `a_K`, `b_E/m₁` and `a_E/m₁`, `n = 1 … 47` (index n),
/// formed once by exactly the recurrences (and the same rounding) of the term-by-term sum.
#[derive(Debug)]
struct SeriesCoefficients {
    bk: [f64; SERIES_TERMS],
    ak: [f64; SERIES_TERMS],
    be: [f64; SERIES_TERMS],
    ae: [f64; SERIES_TERMS],
}

fn series_coefficients() -> &'static SeriesCoefficients {
    use std::sync::OnceLock;
    static COEFFICIENTS: OnceLock<SeriesCoefficients> = OnceLock::new();
    COEFFICIENTS.get_or_init(|| {
        let mut c = SeriesCoefficients {
            bk: [0.0; SERIES_TERMS],
            ak: [0.0; SERIES_TERMS],
            be: [0.0; SERIES_TERMS],
            ae: [0.0; SERIES_TERMS],
        };
        let (mut c2, mut e, mut alpha) = (1.0f64, 1.0f64, 0.0f64);
        for n in 1..SERIES_TERMS {
            let nf = n as f64;
            c2 *= ((nf - 0.5) / nf).powi(2);
            e *= (nf - 0.5) * (nf + 0.5) / (nf * (nf + 1.0));
            alpha -= 1.0 / (nf * (2.0 * nf - 1.0));
            let beta = alpha - 1.0 / ((2.0 * nf + 1.0) * (2.0 * nf + 2.0));
            // the products in the order of `0.5 * c2 * p`, `c2 * alpha * p`, … (left to right)
            c.bk[n] = 0.5 * c2;
            c.ak[n] = c2 * alpha;
            c.be[n] = 0.25 * e;
            c.ae[n] = 0.5 * e * beta;
        }
        c
    })
}

/// The series of the split, for `m₁ < 0.3`, summed term by term up to `m₁ⁿ < 1e-19`.
fn series(m1: f64) -> LogSplit {
    let c = series_coefficients();
    let (mut bk, mut ak, mut be, mut ae) = (0.5, 0.0, 0.25, -0.25);
    let mut p = 1.0; // m1^n
    for n in 1..SERIES_TERMS {
        p *= m1;
        bk += c.bk[n] * p;
        ak += c.ak[n] * p;
        be += c.be[n] * p;
        ae += c.ae[n] * p;
        if p < 1e-19 {
            break;
        }
    }
    LogSplit {
        bk,
        ak,
        be_over_m1: be,
        ae_over_m1: ae,
    }
}

#[cfg(test)]
#[allow(clippy::excessive_precision)] // reference values as mpmath printed them
mod tests {
    use super::*;

    // mpmath (30 digits): (m1, b_K, a_K, b_E/m1, a_E/m1)
    const TABLE: [(f64, f64, f64, f64, f64); 7] = [
        (
            1e-12,
            0.500000000000125,
            -2.500_000_013_005_202_6e-13,
            0.250_000_000_000_093_75,
            -0.250_000_000_000_203_17,
        ),
        (
            1e-3,
            0.500_125_070_361_365_5,
            -0.000_250_164_183_037_670_84,
            0.250_093_808_636_508_3,
            -0.250_203_265_731_999_5,
        ),
        (
            0.05,
            0.506_432_128_294_164_9,
            -0.012_925_830_139_204_704,
            0.254_839_544_296_608_85,
            -0.260_521_738_599_081,
        ),
        (
            0.0999,
            0.513_241_953_692_824_4,
            -0.026_742_728_159_219_436,
            0.259_996_640_817_431_46,
            -0.271_811_584_187_924_34,
        ),
        (
            0.1,
            0.513_256_022_189_171,
            -0.026_771_410_977_379_325,
            0.260_007_330_132_755_9,
            -0.271_835_066_617_886_6,
        ),
        (
            0.5,
            0.590_170_299_508_048_1,
            -0.191_299_718_469_738_22,
            0.320_493_998_913_858_43,
            -0.409_459_796_572_264_74,
        ),
        (
            0.99,
            1.176_357_908_389_871_3,
            -1.698_633_900_665_219_6,
            0.861_572_847_181_238_6,
            -1.824_858_435_735_242_3,
        ),
    ];

    /// Far from the diagonal (m → 0) the split stays finite and consistent with K(m), E(m).
    #[test]
    fn consistent_as_m_vanishes() {
        for m in [1e-30, 1e-12, 1e-3, 0.2, 0.31] {
            let m1 = 1.0 - m;
            let s = log_split(m, m1);
            let l = (16.0 / m1).ln();
            let (k, e) = ellip::ellipke(m).unwrap();
            assert!((s.bk * l + s.ak - k).abs() < 1e-14 * k, "K at m = {m}");
            let e_split = 1.0 + m1 * (s.be_over_m1 * l + s.ae_over_m1);
            assert!(
                (e_split - e).abs() < 1e-13 * e,
                "E at m = {m}: {e_split} vs {e}"
            );
            assert!(s.bk.is_finite() && s.ak.is_finite());
        }
    }

    #[test]
    fn matches_mpmath() {
        for &(m1, bk, ak, be, ae) in &TABLE {
            let s = log_split(1.0 - m1, m1);
            let close = |a: f64, b: f64| (a - b).abs() <= 2e-14 * b.abs().max(1e-3);
            assert!(close(s.bk, bk), "bk({m1}) {} vs {bk}", s.bk);
            assert!(
                (s.ak - ak).abs() <= 2e-14 * ak.abs().max(1.0),
                "ak({m1}) {} vs {ak}",
                s.ak
            );
            assert!(close(s.be_over_m1, be), "be({m1}) {} vs {be}", s.be_over_m1);
            assert!(close(s.ae_over_m1, ae), "ae({m1}) {} vs {ae}", s.ae_over_m1);
        }
    }
}
