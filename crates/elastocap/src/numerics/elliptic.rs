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
//! The series are summed directly for `m₁ < 0.05` and re-expanded about the centres of four
//! panels up to `m₁ = 0.72`; beyond, the roles of `m` and `m₁` are exchanged ([`log_split`]),
//! so that no `K` or `E` is evaluated otherwise (the `ellip` crate's are the tests' reference).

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
///
/// For `m₁ ≤ 0.7` the four parts are power series in `m₁`: summed directly for `m₁ < 0.05`,
/// re-expanded about the centres of four panels on `[0.05, 0.72]` beyond (`taylor_panels`).
/// For `m₁ > 0.7` (`m < 0.3`) the same series at `m` give `K(m₁)`, `E(m₁)` (the split with the
/// roles exchanged) and `K(m) = π b_K(m)`, `E(m) = π(b_K(m) − m b_E(m)/m)` (DLMF 19.12.1–2 with
/// `b_K(m) = K(m)/π`, `b_E(m) = (K(m) − E(m))/π`), from which the parts at `m₁` follow exactly as
/// from `K` and `E` themselves.
#[inline]
pub fn log_split(m: f64, m1: f64) -> LogSplit {
    if m1 <= 0.7 {
        return series(m1);
    }
    // far from the diagonal: K(m₁), E(m₁) from the split in m itself
    let c = series(m);
    let (k, e) = (PI * c.bk, PI * (c.bk - m * c.be_over_m1));
    from_complete(k, e, complementary(&c, m), m1)
}

/// `(K(m₁), E(m₁))` from the split `c` at `m` (the roles of `m` and `m₁` exchanged), for
/// `m → 0` where `m₁ = 1 − m` rounds to 1 and `K(1) = ∞`.
#[inline]
fn complementary(c: &LogSplit, m: f64) -> (f64, f64) {
    let l = (16.0 / m).ln();
    (c.bk * l + c.ak, 1.0 + m * (c.be_over_m1 * l + c.ae_over_m1))
}

/// The split at `m₁` from `K(m)`, `E(m)` and `(K(m₁), E(m₁))`: `b_K = K(m₁)/π`,
/// `b_E = (K(m₁) − E(m₁))/π`, and the analytic parts by subtraction.
#[inline]
fn from_complete(k: f64, e: f64, (kc, ec): (f64, f64), m1: f64) -> LogSplit {
    let l = (16.0 / m1).ln();
    let bk = kc / PI;
    let be = (kc - ec) / PI;
    LogSplit {
        bk,
        ak: k - bk * l,
        be_over_m1: be / m1,
        ae_over_m1: (e - 1.0 - be * l) / m1,
    }
}

/// The split from the `ellip` crate's `K`, `E` (for `m₁ ≥ 0.3`), the reference of the tests.
#[cfg(test)]
fn log_split_ellip(m: f64, m1: f64) -> LogSplit {
    let (k, e) = ellip::ellipke(m).unwrap_or((f64::NAN, f64::NAN));
    let complete = if m < 0.3 {
        complementary(&series_direct(m), m)
    } else {
        ellip::ellipke(m1).unwrap_or((f64::NAN, f64::NAN))
    };
    from_complete(k, e, complete, m1)
}

use std::f64::consts::PI;

/// Terms of the direct series: `m₁ⁿ` falls below 1e-19 by `n = 37` for `m₁ < 0.3`.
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

/// The series of the split at `0 ≤ x ≤ 0.72`: summed directly below [`DIRECT_MAX`], from the
/// panel of [`taylor_panels`] that holds `x` beyond.
#[inline]
fn series(x: f64) -> LogSplit {
    if x < DIRECT_MAX {
        return series_direct(x);
    }
    let panels = taylor_panels();
    let p = panels
        .iter()
        .find(|p| x <= p.hi)
        .unwrap_or(&panels[panels.len() - 1]);
    p.eval(x)
}

/// Below this `m₁` the power series is summed directly (`m₁ⁿ < 1e-19` by `n = 15`).
const DIRECT_MAX: f64 = 0.05;

/// Coefficients of the power series kept for the re-expansions (`0.72ⁿ n²⁴/24!` is below 1e-60
/// at `n = 600`).
const RE_EXPANSION_TERMS: usize = 600;

/// Largest `|m₁ − c|/(1 − c)` on a panel of centre `c`: the re-expanded series converge like
/// this ratio to the power `k` (the singularity of the parts is at `m₁ = 1`).
const PANEL_RATIO: f64 = 0.1;

/// Taylor terms of a panel (`0.1¹⁹ = 1e-19`).
const PANEL_TERMS: usize = 19;

/// The split re-expanded about `c`: `f(x) = Σ_k b_k (x − c)^k` for `x ∈ [lo, hi]`, each of the
/// four parts' coefficients summed exactly from the power series (`b_k = Σ_n a_n C(n,k)
/// c^{n−k}`, terms of one sign, so without cancellation).
#[derive(Debug)]
struct TaylorPanel {
    hi: f64,
    c: f64,
    /// `[b_K, a_K, b_E/m₁, a_E/m₁]` coefficients of `(x − c)^k`, index `k` (interleaved, so
    /// that the four Horner recurrences run side by side).
    coefficients: [[f64; 4]; PANEL_TERMS],
}

impl TaylorPanel {
    #[inline]
    fn eval(&self, x: f64) -> LogSplit {
        let u = x - self.c;
        let mut acc = [0.0f64; 4];
        for b in self.coefficients.iter().rev() {
            for (a, &b) in acc.iter_mut().zip(b) {
                *a = *a * u + b;
            }
        }
        LogSplit {
            bk: acc[0],
            ak: acc[1],
            be_over_m1: acc[2],
            ae_over_m1: acc[3],
        }
    }
}

/// Panels covering `[DIRECT_MAX, 0.72]`, each with `|x − c| ≤ PANEL_RATIO (1 − c)`, built once.
fn taylor_panels() -> &'static [TaylorPanel] {
    use std::sync::OnceLock;
    static PANELS: OnceLock<Vec<TaylorPanel>> = OnceLock::new();
    PANELS.get_or_init(|| {
        let a = power_series_coefficients();
        let mut panels = Vec::new();
        let mut lo = DIRECT_MAX;
        while lo < 0.7 {
            let c = (lo + PANEL_RATIO) / (1.0 + PANEL_RATIO);
            let hi = 2.0 * c - lo;
            let mut coefficients = [[0.0; 4]; PANEL_TERMS];
            for (f, series) in a.iter().enumerate() {
                for (k, row) in coefficients.iter_mut().enumerate() {
                    // Σ_{n≥k} a_n C(n,k) c^{n−k}, C(n,k) c^{n−k} by its ratio in n
                    let (mut w, mut sum) = (1.0f64, 0.0f64);
                    for (n, &an) in series.iter().enumerate().skip(k) {
                        if n > k {
                            w *= n as f64 / (n - k) as f64 * c;
                        }
                        sum += an * w;
                    }
                    row[f] = sum;
                }
            }
            panels.push(TaylorPanel {
                hi,
                c,
                coefficients,
            });
            lo = hi;
        }
        panels
    })
}

/// The power-series coefficients `a_n` (`n = 0 … RE_EXPANSION_TERMS − 1`) of `b_K`, `a_K`,
/// `b_E/m₁`, `a_E/m₁`, by the recurrences of [`series_direct`].
fn power_series_coefficients() -> [Vec<f64>; 4] {
    let mut a: [Vec<f64>; 4] = Default::default();
    a[0].push(0.5);
    a[1].push(0.0);
    a[2].push(0.25);
    a[3].push(-0.25);
    let (mut c2, mut e, mut alpha) = (1.0f64, 1.0f64, 0.0f64);
    for n in 1..RE_EXPANSION_TERMS {
        let nf = n as f64;
        c2 *= ((nf - 0.5) / nf).powi(2);
        e *= (nf - 0.5) * (nf + 0.5) / (nf * (nf + 1.0));
        alpha -= 1.0 / (nf * (2.0 * nf - 1.0));
        let beta = alpha - 1.0 / ((2.0 * nf + 1.0) * (2.0 * nf + 2.0));
        a[0].push(0.5 * c2);
        a[1].push(c2 * alpha);
        a[2].push(0.25 * e);
        a[3].push(0.5 * e * beta);
    }
    a
}

/// The series of the split, for `m₁ < 0.3`, summed term by term up to `m₁ⁿ < 1e-19`.
#[inline]
fn series_direct(m1: f64) -> LogSplit {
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

    // mpmath (40 digits) at the panels and across the exchange at m₁ = 0.7: (m1, b_K, a_K,
    // b_E/m1, a_E/m1)
    const PANEL_TABLE: [(f64, f64, f64, f64, f64); 30] = [
        (
            0.3,
            0.54554795518139078113,
            -0.094041874178447669584,
            0.2849153421798013266,
            -0.32741482822109528114,
        ),
        (
            0.31,
            0.54742450651304650172,
            -0.098035631991347265223,
            0.28638514333576747726,
            -0.3307455648039809131,
        ),
        (
            0.35,
            0.55524404006751223079,
            -0.11477244291656594652,
            0.29253539226097812637,
            -0.34474051457568193274,
        ),
        (
            0.4,
            0.56580198882886397926,
            -0.13760758188157335193,
            0.30090409092482732423,
            -0.36392883105414435009,
        ),
        (
            0.45,
            0.57737718947881989772,
            -0.16294470317534807185,
            0.31016254301236357938,
            -0.38534368436173807849,
        ),
        (
            0.48,
            0.58489166673348191077,
            -0.17955625324990378785,
            0.3162186888503332645,
            -0.39945291631605980044,
        ),
        (
            0.5,
            0.59017029950804811302,
            -0.19129971846973822063,
            0.32049399891385843469,
            -0.40945979657226473652,
        ),
        (
            0.55,
            0.60444657206010312969,
            -0.22335833783078259723,
            0.3321421362259718726,
            -0.43691135986099245218,
        ),
        (
            0.6,
            0.62056668854834497913,
            -0.26005819634167836493,
            0.34544034749119847905,
            -0.46857022781276630442,
        ),
        (
            0.65,
            0.63903841770522366686,
            -0.30272694585600853334,
            0.36086102228445076454,
            -0.50567791264115688811,
        ),
        (
            0.7,
            0.66060860338498079332,
            -0.35332905195876159149,
            0.37910369460626177175,
            -0.55008246808445994778,
        ),
        (
            0.7000001,
            0.6606086503024740177,
            -0.35332916288912779835,
            0.37910373455241246751,
            -0.55008256588439122656,
        ),
        (
            0.72,
            0.67034417006493867337,
            -0.37642549466757156109,
            0.38741694862844936765,
            -0.57048715972753390872,
        ),
        (
            0.75,
            0.68644025030917508235,
            -0.41494269550933803759,
            0.40126552534888676432,
            -0.60469822235586200679,
        ),
        (
            0.76066842435946,
            0.69266776641522231032,
            -0.42995127166162458489,
            0.40665728494853357016,
            -0.61808891470578048261,
        ),
        (
            0.8,
            0.7184907706737919843,
            -0.49278239134763000014,
            0.42920722124031701664,
            -0.674496102092229535,
        ),
        (
            0.85,
            0.76044756585349487087,
            -0.59673873701721193722,
            0.46646280173663429514,
            -0.76897520675422836073,
        ),
        (
            0.9,
            0.8206322071711853999,
            -0.74929648650232519719,
            0.52107943082824894659,
            -0.9099094431720968149,
        ),
        (
            0.95,
            0.92575249853646417609,
            -1.0232123786741493063,
            0.61915076521082099914,
            -1.1684367622172863845,
        ),
        (
            0.99,
            1.1763579083898711608,
            -1.6986339006652192549,
            0.86157284718123851575,
            -1.8248584357352419632,
        ),
        (
            0.999,
            1.5409803543494080082,
            -2.7028572560974583045,
            1.2232026866688451256,
            -2.821687260187489577,
        ),
        (
            0.999999,
            2.6400785773813565472,
            -5.7490580100600930395,
            2.3217697725053811304,
            -5.8665185037643295072,
        ),
        (
            0.999999999,
            3.7394814006192301316,
            -8.7972476349341843645,
            3.4211715160664477011,
            -8.9147052387419850006,
        ),
        (
            0.06,
            0.5077641811706051566,
            -0.015617934407330594697,
            0.25584562481048678845,
            -0.26271801880400381184,
        ),
        (
            0.1,
            0.51325602218917096162,
            -0.02677141097737932612,
            0.26000733013275588222,
            -0.27183506661788657821,
        ),
        (
            0.17,
            0.52355816688055185093,
            -0.047925377132604525272,
            0.26787347742992532953,
            -0.28920452252774548418,
        ),
        (
            0.2,
            0.52827459878165026382,
            -0.057708035461996285701,
            0.27150009457742593,
            -0.29727102411556570409,
        ),
        (
            0.25,
            0.53659100357468218753,
            -0.075103599950091723805,
            0.27793309896334051782,
            -0.31166715331052833122,
        ),
        (
            0.29,
            0.5437008929794996335,
            -0.090119610348801751977,
            0.28347098302535310404,
            -0.3241470286754696619,
        ),
        (
            0.2978,
            0.54513910166436178386,
            -0.093172918914524856535,
            0.28459542755554029551,
            -0.32669058228899122796,
        ),
    ];

    /// Against mpmath on the panels and beyond the exchange: within 1e-15 of
    /// `max(|part|, 1)` (measured 7.8e-16; the `ellip` path reaches 8.5e-15 at the same points).
    #[test]
    fn panels_and_exchange_match_mpmath() {
        let (mut worst, mut worst_ellip) = (0.0f64, 0.0f64);
        for &(m1, bk, ak, be, ae) in &PANEL_TABLE {
            let m = 1.0 - m1;
            for (split, w) in [
                (log_split(m, m1), &mut worst),
                (log_split_ellip(m, m1), &mut worst_ellip),
            ] {
                for (a, b) in [
                    (split.bk, bk),
                    (split.ak, ak),
                    (split.be_over_m1, be),
                    (split.ae_over_m1, ae),
                ] {
                    *w = w.max((a - b).abs() / b.abs().max(1.0));
                }
            }
        }
        eprintln!("worst {worst:e}, ellip {worst_ellip:e}");
        assert!(worst <= 1e-15, "{worst:e}");
    }

    /// The panels and the exchanged series agree with the direct series (`m₁ < 0.3`, within
    /// 2e-15 of `max(|part|, 1)`) and with the `ellip` crate's `K`, `E` (beyond, within 1.5e-14:
    /// that path's own error against mpmath reaches 8.5e-15, [`panels_and_exchange_match_mpmath`])
    /// at 4000 points.
    #[test]
    fn agrees_with_the_direct_series_and_ellip() {
        let mut worst = 0.0f64;
        for i in 1..4000 {
            // uniform in m₁ and, near both ends, logarithmic
            let m1 = if i % 2 == 0 {
                i as f64 / 4000.0
            } else if i % 4 == 1 {
                10f64.powf(-12.0 * i as f64 / 4000.0)
            } else {
                1.0 - 10f64.powf(-12.0 * i as f64 / 4000.0)
            };
            let m = 1.0 - m1;
            let (reference, tolerance) = if m1 < 0.3 {
                (series_direct(m1), 2e-15)
            } else {
                (log_split_ellip(m, m1), 1.5e-14)
            };
            let s = log_split(m, m1);
            for (a, b) in [
                (s.bk, reference.bk),
                (s.ak, reference.ak),
                (s.be_over_m1, reference.be_over_m1),
                (s.ae_over_m1, reference.ae_over_m1),
            ] {
                let e = (a - b).abs() / b.abs().max(1.0);
                if m1 < 0.3 {
                    worst = worst.max(e);
                }
                assert!(e <= tolerance, "m1 = {m1}: {a} vs {b} ({e:e})");
            }
        }
        eprintln!("worst against the direct series {worst:e}");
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
