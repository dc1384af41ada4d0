//! Tests of `elastocap::similarity`: the Clausen function, the closed form of the universal
//! edge function 𝓗(ζ) (paper eqs. 12–14), its asymptotes and the integral equation itself.

use elastocap::similarity::{
    asymptote_coefficient, clausen2, evaluate, evaluate_with_error, evaluate_with_rule,
    far_field_series, h0, h1, h2, laplace_h1, log_constant, near_edge_series, Method,
    SimilarityError, TrapezoidRule, QUADRATURE_RANGE,
};
use std::f64::consts::PI;

/// Catalan's constant G = Cl₂(π/2) (mathematical constant).
const CATALAN: f64 = 0.915_965_594_177_219_015_054_603_514_932_384_110_774;
/// Cl₂(π/3), the maximum of the Clausen function (mathematical constant).
const CL2_PI_3: f64 = 1.014_941_606_409_653_625_021_202_554_274_520_285_94;
/// Euler–Mascheroni constant (mathematical constant).
const EULER_GAMMA: f64 = 0.577_215_664_901_532_860_606_512_090_082_402_431_04;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

fn logspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 10f64.powf(lo + (hi - lo) * i as f64 / (n - 1) as f64))
        .collect()
}

// ---------------------------------------------------------------------------------------------
// Clausen function
// ---------------------------------------------------------------------------------------------

#[test]
fn clausen_special_values() {
    assert!((clausen2(PI / 2.0) - CATALAN).abs() < 1e-15);
    assert!((clausen2(PI / 3.0) - CL2_PI_3).abs() < 1e-15);
    assert!((clausen2(2.0 * PI / 3.0) - 2.0 / 3.0 * CL2_PI_3).abs() < 1e-15);
    assert!(clausen2(PI).abs() < 1e-15);
    assert_eq!(clausen2(0.0), 0.0);
    // π/3 is the maximum: Cl₂'(θ) = −ln(2 sin(θ/2)) vanishes there.
    for d in [1e-3, 1e-2, 0.1] {
        assert!(clausen2(PI / 3.0 + d) < CL2_PI_3);
        assert!(clausen2(PI / 3.0 - d) < CL2_PI_3);
    }
    assert!(clausen2(f64::NAN).is_nan());
    assert!(clausen2(f64::INFINITY).is_nan());
}

#[test]
fn clausen_duplication_oddness_periodicity() {
    for i in 1..400 {
        let t = PI * i as f64 / 400.0;
        // Cl₂(2θ) = 2Cl₂(θ) − 2Cl₂(π − θ)
        let lhs = clausen2(2.0 * t);
        let rhs = 2.0 * clausen2(t) - 2.0 * clausen2(PI - t);
        assert!(
            (lhs - rhs).abs() < 2e-15,
            "duplication at {t}: {lhs} vs {rhs}"
        );
        assert_eq!(clausen2(-t), -clausen2(t));
        // periodicity; the shifted argument carries a rounding error of ~|θ+2πk|·1.1e-16,
        // amplified by |Cl₂'| = |ln(2 sin(θ/2))| ≤ 7 on this grid.
        for k in [-3.0, 1.0, 7.0] {
            let shifted = clausen2(t + 2.0 * PI * k);
            let tol = 1e-15 + 7.0 * 1.2e-16 * (t + 2.0 * PI * k).abs();
            assert!((shifted - clausen2(t)).abs() < tol, "period at {t}, k={k}");
        }
    }
}

#[test]
fn clausen_is_the_integral_of_minus_log_2sin() {
    // Cl₂'(θ) = −ln|2 sin(θ/2)|: Richardson-extrapolated central differences with step
    // δ = 3e-3·dist(θ, 2πℤ). Truncation ≈ (δ/dist)⁴·6/480 ≈ 1e-12; rounding ≈ 3·4e-16/δ
    // (absolute error of Cl₂ ≤ 4e-16) ≤ 1e-11 for dist ≥ 0.1.
    for i in 1..60 {
        let t = 0.1 + 6.0 * i as f64 / 60.0;
        let d = 3e-3 * t.min(2.0 * PI - t);
        let cd = |d: f64| (clausen2(t + d) - clausen2(t - d)) / (2.0 * d);
        let r = (4.0 * cd(d / 2.0) - cd(d)) / 3.0;
        let exact = -(2.0 * (t / 2.0).sin()).abs().ln();
        assert!((r - exact).abs() < 1e-11, "Cl2' at {t}: {r} vs {exact}");
    }
}

#[test]
// θ = 3.14159 is deliberately close to (but not) π.
#[allow(clippy::approx_constant)]
fn clausen_reference_values() {
    // Reference values computed independently with mpmath (`clsin(2, θ)` at 40 digits, for
    // the exact binary value of θ).
    let cases: [(f64, f64); 11] = [
        (1e-300, 6.917755278982137e-298),
        (1e-8, 1.9420680743952365e-7),
        (0.1, 0.3302723988828167),
        (1.0, 1.0139591323607684),
        (2.0, 0.7271460508632792),
        (2.5, 0.4335982032355328),
        (3.0, 0.09802620939130142),
        (3.14159, 1.8393282836264729e-6),
        (10.0, -0.3907164760868021),
        (-7.0, -0.9605982062453572),
        (1e10, -0.8547238281682354),
    ];
    for (t, v) in cases {
        let tol = if t.abs() < 1e-6 {
            1e-15 * v.abs()
        } else {
            5e-16
        };
        assert!(
            (clausen2(t) - v).abs() <= tol,
            "Cl2({t}) = {} vs {v}",
            clausen2(t)
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Domain and API
// ---------------------------------------------------------------------------------------------

#[test]
fn domain_errors() {
    for z in [-1.0, -1e-300, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = evaluate(z).unwrap_err();
        assert!(matches!(e, SimilarityError::InvalidZeta { .. }));
        let msg = e.to_string();
        assert!(msg.contains("zeta") && msg.contains(">= 0"), "{msg}");
        assert!(h0(z).is_err() && h1(z).is_err() && h2(z).is_err());
        assert!(near_edge_series(z, 2).is_err());
    }
    assert!(far_field_series(0.0, 1)
        .unwrap_err()
        .to_string()
        .contains("zeta > 0"));
    assert_eq!(
        near_edge_series(1e-3, 4),
        Err(SimilarityError::InvalidTerms { terms: 4 })
    );
    assert!(far_field_series(1e3, 0).is_err());
    let bad = TrapezoidRule {
        step: 0.0,
        ..TrapezoidRule::default()
    };
    assert!(matches!(
        evaluate_with_rule(1.0, &bad),
        Err(SimilarityError::InvalidRule { .. })
    ));
    assert!(matches!(
        evaluate_with_rule(1e-120, &TrapezoidRule::default()),
        Err(SimilarityError::OutsideQuadratureRange { .. })
    ));
    assert!(laplace_h1(0.0).is_err() && laplace_h1(f64::NAN).is_err());
}

#[test]
fn values_at_zero_and_outside_the_quadrature_range() {
    let v = evaluate(0.0).unwrap();
    assert_eq!((v.h, v.h1, v.h2), (0.0, -1.0, f64::INFINITY));
    let e = evaluate_with_error(1e-150).unwrap();
    assert_eq!(e.method, Method::NearEdgeSeries);
    let e = evaluate_with_error(1e150).unwrap();
    assert_eq!(e.method, Method::FarFieldSeries);
    // Continuity at the switch points: quadrature vs three-term series.
    let (lo, hi) = QUADRATURE_RANGE;
    let q = evaluate(lo).unwrap();
    let s = near_edge_series(lo, 3).unwrap();
    assert!(rel(q.h, s.h) < 1e-14 && rel(q.h1, s.h1) < 1e-14 && rel(q.h2, s.h2) < 1e-14);
    let q = evaluate(hi).unwrap();
    let s = far_field_series(hi, 3).unwrap();
    assert!(rel(q.h, s.h) < 1e-14 && rel(q.h1, s.h1) < 1e-14 && rel(q.h2, s.h2) < 1e-14);
    assert_eq!(evaluate_with_error(1.0).unwrap().method, Method::Quadrature);
}

#[test]
fn reference_values_from_mpmath() {
    // (ζ, 𝓗, 𝓗', 𝓗''): the closed form integrated independently with mpmath (`quad` in
    // x = tan φ, mpmath's own Clausen function, 30 digits), rounded to 20 digits.
    let cases = [
        (
            1e-10,
            -9.999999988098047e-11,
            -0.9999999976696095,
            22.30390535231491,
        ),
        (
            1e-2,
            -0.009733125992978651,
            -0.9517590222771685,
            3.7917122434553705,
        ),
        (
            1.0,
            -0.5124263366827608,
            -0.33896879680349046,
            0.1648657419442585,
        ),
        (
            1e2,
            -6.338070210785374,
            -0.031939518439537594,
            0.00016062283956136072,
        ),
        (
            1e10,
            -63661.977228006974,
            -3.183098862243213e-6,
            1.5915494315107874e-16,
        ),
    ];
    for (z, h, d1, d2) in cases {
        let v = evaluate(z).unwrap();
        assert!(rel(v.h, h) < 4e-15, "h({z}): {} vs {h}", v.h);
        assert!(rel(v.h1, d1) < 4e-15, "h1({z}): {} vs {d1}", v.h1);
        assert!(rel(v.h2, d2) < 4e-15, "h2({z}): {} vs {d2}", v.h2);
        assert_eq!(h0(z).unwrap(), v.h);
        assert_eq!(h1(z).unwrap(), v.h1);
        assert_eq!(h2(z).unwrap(), v.h2);
    }
}

// ---------------------------------------------------------------------------------------------
// Quadrature convergence
// ---------------------------------------------------------------------------------------------

#[test]
fn quadrature_converges() {
    let fine = TrapezoidRule {
        step: 1.0 / 16.0,
        tail_tolerance: 1e-25,
    };
    let mut worst = [0.0f64; 3];
    for z in logspace(-10.0, 10.0, 21) {
        let e = evaluate_with_error(z).unwrap();
        let v = e.values;
        let r = evaluate_with_rule(z, &fine).unwrap().values;
        // doubling the nodes (and widening the window) changes nothing beyond rounding
        let d = [rel(v.h, r.h), rel(v.h1, r.h1), rel(v.h2, r.h2)];
        for (w, x) in worst.iter_mut().zip(d) {
            *w = w.max(x);
        }
        assert!(d.iter().all(|&x| x < 1e-14), "ζ={z}: {d:?}");
        // the reported error estimate bounds the actual error
        assert!((v.h - r.h).abs() <= e.error.h, "ζ={z}");
        assert!((v.h1 - r.h1).abs() <= e.error.h1, "ζ={z}");
        assert!((v.h2 - r.h2).abs() <= e.error.h2, "ζ={z}");
        assert!(e.error.h1 < 1e-14 * v.h1.abs() && e.error.h2 < 1e-13 * v.h2.abs());
        // the default rule is the cached-table version of `TrapezoidRule::default()`
        let t = evaluate_with_rule(z, &TrapezoidRule::default())
            .unwrap()
            .values;
        assert_eq!((t.h, t.h1, t.h2), (v.h, v.h1, v.h2));
        // coarser steps: error decays like exp(−π²/h) (strip of analyticity |Im y| < π/2)
        for step in [0.5, 1.0 / 3.0, 0.25] {
            let c = evaluate_with_rule(
                z,
                &TrapezoidRule {
                    step,
                    tail_tolerance: 1e-25,
                },
            )
            .unwrap()
            .values;
            let bound = 1e3 * (-PI * PI / step).exp() + 4e-15;
            for (a, b) in [(c.h, r.h), (c.h1, r.h1), (c.h2, r.h2)] {
                assert!(rel(a, b) < bound, "ζ={z}, h={step}: {}", rel(a, b));
            }
            if step == 0.5 {
                // ... and the comparison is not vacuous: h = 1/2 is visibly worse
                assert!(rel(c.h1, r.h1) > 1e-11, "ζ={z}");
            }
        }
    }
    println!("max relative change h=1/8 → 1/16 (h, h1, h2): {worst:?}");
}

// ---------------------------------------------------------------------------------------------
// Boundary condition, far field, near edge
// ---------------------------------------------------------------------------------------------

#[test]
fn slope_at_the_edge_is_minus_one() {
    // The closed-form integral itself at ζ = 0 (not the exact value returned by `evaluate`).
    let e = evaluate_with_rule(0.0, &TrapezoidRule::default()).unwrap();
    assert!((e.values.h1 + 1.0).abs() < 4e-15, "{}", e.values.h1);
    // and the limit ζ → 0: 𝓗'(ζ) + 1 = ζ(1 + c − ln ζ) + O(ζ² ln² ζ)
    let c = 1.0 - EULER_GAMMA - PI.ln();
    for z in [1e-12, 1e-9, 1e-6] {
        let d = h1(z).unwrap() + 1.0;
        let lead = z * (1.0 + c - z.ln());
        assert!(
            rel(d, lead) < 2.0 * z * z.ln().powi(2) + 1e-15 / lead,
            "ζ={z}"
        );
    }
}

#[test]
fn far_field_coefficient_and_correction() {
    let a = asymptote_coefficient();
    assert!((a - 1.0).abs() < 1e-14, "{a}");
    for z in [1e3, 1e4, 1e6, 1e8, 1e10] {
        let v = evaluate(z).unwrap();
        let l = (4.0 * PI * z).ln();
        // −π√ζ 𝓗' − 1 = (ln(4πζ) + γ − 1)/(2π²ζ) + O(ζ⁻² ln² ζ)
        let corr = (l + EULER_GAMMA - 1.0) / (2.0 * PI * PI * z);
        let got = -PI * z.sqrt() * v.h1 - 1.0;
        assert!(rel(got, corr) < 0.1 * l / z + 1.5e-15 / corr, "h1 at ζ={z}");
        // 𝓗 + 2√ζ/π = (ln(4πζ) + γ + 1)/(π³√ζ) + …: in particular no constant term
        let corr0 = (l + EULER_GAMMA + 1.0) / (PI.powi(3) * z.sqrt());
        let got0 = v.h + 2.0 * z.sqrt() / PI;
        assert!(
            rel(got0, corr0) < 0.1 * l / z + 1.5e-15 * v.h.abs() / corr0,
            "h at ζ={z}"
        );
        // 𝓗'' = 1/(2πζ^{3/2}) [1 + (3(ln(4πζ)+γ) − 5)/(2π²ζ) + …]
        let corr2 = (3.0 * (l + EULER_GAMMA) - 5.0) / (2.0 * PI * PI * z);
        let got2 = 2.0 * PI * z.powf(1.5) * v.h2 - 1.0;
        assert!(
            rel(got2, corr2) < 0.2 * l / z + 1.5e-15 / corr2,
            "h2 at ζ={z}"
        );
    }
}

#[test]
fn far_field_series_orders() {
    // The error of the n-term series is (to leading order) the (n+1)-th term.
    for z in [1e3, 1e5, 1e7] {
        let q = evaluate(z).unwrap();
        let s: Vec<_> = (1..=3).map(|n| far_field_series(z, n).unwrap()).collect();
        let pairs = |v: &elastocap::similarity::SimilarityValues| [v.h, v.h1, v.h2];
        let (qv, s1, s2, s3) = (pairs(&q), pairs(&s[0]), pairs(&s[1]), pairs(&s[2]));
        for i in 0..3 {
            let t2 = s2[i] - s1[i];
            let t3 = s3[i] - s2[i];
            let l = z.ln();
            assert!(
                ((qv[i] - s1[i]) - t2).abs() < 0.2 * l / z * t2.abs(),
                "ζ={z} i={i}"
            );
            assert!(
                ((qv[i] - s2[i]) - t3).abs() < 0.5 * l / z * t3.abs() + 2e-15 * qv[i].abs(),
                "ζ={z} i={i}"
            );
        }
    }
}

#[test]
fn near_edge_log_law_and_constant() {
    let c = log_constant();
    let closed = 1.0 - EULER_GAMMA - PI.ln();
    assert!(
        (c - closed).abs() < 1e-14,
        "c = {c}, 1 − γ − ln π = {closed}"
    );
    for z in [1e-10, 1e-8, 1e-6, 1e-4] {
        let v = evaluate(z).unwrap();
        // 𝓗''(ζ) = −ln ζ + c + O(ζ ln² ζ)
        let d = v.h2 + z.ln() - c;
        assert!(d.abs() < z * z.ln().powi(2) + 1e-14 * v.h2, "ζ={z}: {d}");
        let s = near_edge_series(z, 2).unwrap();
        assert!((s.h2 - (-z.ln() + closed)).abs() < 1e-15 * s.h2);
    }
}

#[test]
fn near_edge_series_orders() {
    for z in [1e-6, 1e-4, 1e-3] {
        let q = evaluate(z).unwrap();
        let s2 = near_edge_series(z, 2).unwrap();
        let s3 = near_edge_series(z, 3).unwrap();
        let l3 = z.ln().abs().powi(3);
        assert!(rel(s3.h1, q.h1) < z.powi(3) * l3 + 1e-15, "h1 ζ={z}");
        assert!(rel(s3.h, q.h) < z.powi(3) * l3 + 1e-15, "h ζ={z}");
        assert!((s3.h2 - q.h2).abs() < z * z * l3 + 1e-14 * q.h2, "h2 ζ={z}");
        // the third term captures the error of the two-term series
        for (qa, a2, a3) in [
            (q.h, s2.h, s3.h),
            (q.h1, s2.h1, s3.h1),
            (q.h2, s2.h2, s3.h2),
        ] {
            let t3 = a3 - a2;
            assert!(
                ((qa - a2) - t3).abs() < 10.0 * z * z.ln().abs() * t3.abs(),
                "ζ={z}"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Consistency of h, h1, h2
// ---------------------------------------------------------------------------------------------

#[test]
fn derivatives_are_consistent() {
    // Richardson-extrapolated central differences (steps δ, δ/2) with δ = 3e-3·ζ. Truncation
    // error −δ⁴f⁽⁵⁾/480: for the far-field power law f ∝ ζ^{-1/2} this is
    // (3/2)(5/2)(7/2)(9/2)/480·(δ/ζ)⁴ ≈ 1e-11 relative (measured: ≤ 1.1e-11, and 1.3e-9 at
    // δ = 1e-2·ζ, i.e. the expected δ⁴ scaling); rounding ≈ 1e-16/(δ/ζ) ≈ 1e-13.
    for z in [1e-3, 0.1, 1.0, 10.0, 1e3, 1e6] {
        let d = 3e-3 * z;
        let cd = |f: &dyn Fn(f64) -> f64, d: f64| (f(z + d) - f(z - d)) / (2.0 * d);
        let rich = |f: &dyn Fn(f64) -> f64| (4.0 * cd(f, d / 2.0) - cd(f, d)) / 3.0;
        let f0 = |x: f64| h0(x).unwrap();
        let f1 = |x: f64| h1(x).unwrap();
        let v = evaluate(z).unwrap();
        assert!(
            rel(rich(&f0), v.h1) < 3e-11,
            "h' = h1 at {z}: {}",
            rel(rich(&f0), v.h1)
        );
        assert!(
            rel(rich(&f1), v.h2) < 3e-11,
            "h1' = h2 at {z}: {}",
            rel(rich(&f1), v.h2)
        );
    }
}

#[test]
fn laplace_transform_matches() {
    // ∫₀^∞ 𝓗'(ζ) e^{−pζ} dζ by the trapezoidal rule in s = ln ζ (integrand analytic for
    // |Im s| < π/2) against the Wiener–Hopf closed form.
    for p in [0.01, 0.3, 1.0, 10.0, 300.0] {
        let h = 1.0 / 8.0;
        let s_hi = (45.0_f64 / p).ln();
        let mut sum = 0.0;
        let mut k = (-40.0 / h) as i64;
        while k as f64 * h <= s_hi {
            let z = (k as f64 * h).exp();
            sum += h1(z).unwrap() * (-p * z).exp() * z;
            k += 1;
        }
        let num = h * sum;
        let exact = laplace_h1(p).unwrap();
        assert!(rel(num, exact) < 1e-14, "p={p}: {num} vs {exact}");
    }
    // limits: p ũ(p) → −1 (𝓗'(0) = −1) and √(πp) ũ(p) → −1 (far field)
    assert!((1e12 * laplace_h1(1e12).unwrap() + 1.0).abs() < 1e-10);
    assert!((PI.sqrt() * 1e-6 * laplace_h1(1e-12).unwrap() + 1.0).abs() < 1e-11);
}

// ---------------------------------------------------------------------------------------------
// The integral equation (paper eq. 13)
// ---------------------------------------------------------------------------------------------

/// Tanh–sinh rule on [a, b] with nodes at τ = (k + ½)h (no node at the midpoint).
fn tanh_sinh(a: f64, b: f64, h: f64, g: &dyn Fn(f64) -> f64) -> f64 {
    let mut sum = 0.0;
    let kmax = (3.2 / h) as i64;
    for k in -kmax - 1..=kmax {
        let tau = (k as f64 + 0.5) * h;
        let u = 0.5 * PI * tau.sinh();
        let w = 0.5 * PI * tau.cosh() / (2.0 * u.cosh().powi(2));
        if w == 0.0 {
            continue;
        }
        // endpoint distances without cancellation
        let t = if u < 0.0 {
            a + (b - a) / (1.0 + (-2.0 * u).exp())
        } else {
            b - (b - a) / (1.0 + (2.0 * u).exp())
        };
        if t <= a || t >= b {
            continue;
        }
        sum += w * g(t);
    }
    (b - a) * h * sum
}

/// −PV∫₀^∞ 𝓗'(t)/(t − ζ) dt with a quadrature step `h` for the tanh–sinh rules.
fn minus_pv_integral(z: f64, h: f64) -> f64 {
    let u = |t: f64| h1(t).unwrap();
    let uz = u(z);
    // PV∫₀^{2ζ} dt/(t−ζ) = 0, so subtract 𝓗'(ζ) there: regular integrand.
    let near = tanh_sinh(0.0, 2.0 * z, h, &|t| (u(t) - uz) / (t - z));
    // ∫_{2ζ}^{T}: t = ζ(1 + e^s), dt/(t − ζ) = ds.
    let t_max = 1e6 * z.max(1.0);
    let s_max = (t_max / z - 1.0).ln();
    let middle = tanh_sinh(0.0, s_max, h, &|s| u(z * (1.0 + s.exp())));
    // ∫_T^∞ with the two-term far field 𝓗' ≈ −1/(π√t) − (ln t + β)/(2π³ t^{3/2}),
    // β = ln 4π + γ − 1, done analytically (1/(t − ζ) expanded to O(ζ/t²) in the second term).
    let beta = (4.0 * PI).ln() + EULER_GAMMA - 1.0;
    let (st, sz) = (t_max.sqrt(), z.sqrt());
    let lead = -((st + sz) / (st - sz)).ln() / (PI * sz);
    let lt = t_max.ln();
    let second = -(2.0 / 3.0 * t_max.powf(-1.5) * (lt + beta + 2.0 / 3.0)
        + z * 0.4 * t_max.powf(-2.5) * (lt + beta + 0.4))
        / (2.0 * PI.powi(3));
    -(near + middle + lead + second)
}

#[test]
fn satisfies_the_integral_equation() {
    for z in [0.01, 0.3, 1.0, 5.0, 30.0] {
        let coarse = minus_pv_integral(z, 1.0 / 32.0);
        let fine = minus_pv_integral(z, 1.0 / 64.0);
        let v = h2(z).unwrap();
        println!(
            "ζ = {z}: 𝓗'' = {v:.16}, −PV∫ = {fine:.16}, difference {:.1e}",
            fine - v
        );
        // the test's own quadrature has converged ...
        assert!(
            (coarse - fine).abs() < 1e-13 * v.abs().max(1.0),
            "ζ={z}: {coarse} {fine}"
        );
        // ... and reproduces 𝓗''(ζ) = −PV∫ 𝓗'(ζ')/(ζ' − ζ) dζ'
        assert!(
            (fine - v).abs() < 1e-13 * v.abs().max(1.0),
            "ζ={z}: PV gives {fine}, h2 = {v}, diff {}",
            fine - v
        );
    }
}
