//! The edge problem (paper eq. 13) solved by the contact solver's own machinery
//! (`elastocap::edge::EdgeLayer`), against the independent closed form of
//! `elastocap::similarity`: one validates the other.

use elastocap::edge::{edge_grid_options, solve_edge_layer, solve_edge_layer_with, EdgeLayer};
use elastocap::similarity;
use elastocap::{solve, Condition, Error, Problem, SolverOptions};
use std::f64::consts::PI;

/// Euler–Mascheroni constant (mathematical constant).
const EULER_GAMMA: f64 = 0.577_215_664_901_532_860_606_512_090_082_402_431;

fn log_points(lo: f64, hi: f64, per_decade: usize) -> Vec<f64> {
    let n = ((hi - lo) * per_decade as f64).round() as usize;
    (0..=n)
        .map(|i| 10f64.powf(lo + (hi - lo) * i as f64 / n as f64))
        .collect()
}

/// 𝓗' and 𝓗'' from the numerics agree with the closed form over ζ ∈ [1e-8, 1e8]: to 1e-13
/// absolute everywhere (measured ≤ 1.3e-14 and ≤ 3e-14); relative to the values, 𝓗' to 1e-10
/// up to ζ = 1e7 and 1e-9 at 1e8 (where 𝓗' ≈ −3e-5 and the absolute floor ~1e-14 shows),
/// 𝓗'' to 1e-10 up to ζ = 1e4 and 2e-8 at 1e8 (where 𝓗'' ≈ 2e-13). The reported error
/// estimates bound the actual errors.
#[test]
fn agrees_with_the_closed_form() {
    let sol = solve_edge_layer().unwrap();
    let (mut worst1, mut worst2) = (0.0f64, 0.0f64);
    for zeta in log_points(-8.0, 8.0, 8) {
        let p = sol.evaluate(zeta).unwrap();
        let r = similarity::evaluate(zeta).unwrap();
        let (e1, e2) = ((p.h1 - r.h1).abs(), (p.h2 - r.h2).abs());
        assert!(e1 < 1e-13 && e2 < 1e-13, "ζ = {zeta}: {e1:e} {e2:e}");
        let tol1 = if zeta <= 1e7 { 1e-10 } else { 1e-9 };
        let tol2 = if zeta <= 1e4 { 1e-10 } else { 2e-8 };
        assert!(
            e1 < tol1 * r.h1.abs(),
            "ζ = {zeta}: 𝓗' relative {:e}",
            e1 / r.h1.abs()
        );
        assert!(
            e2 < tol2 * r.h2.abs(),
            "ζ = {zeta}: 𝓗'' relative {:e}",
            e2 / r.h2
        );
        assert!(
            e1 <= p.h1_error,
            "ζ = {zeta}: {e1:e} > estimate {:e}",
            p.h1_error
        );
        assert!(
            e2 <= p.h2_error,
            "ζ = {zeta}: {e2:e} > estimate {:e}",
            p.h2_error
        );
        worst1 = worst1.max(e1 / r.h1.abs());
        worst2 = worst2.max(e2 / r.h2);
    }
    println!("max relative error: 𝓗' {worst1:.1e}, 𝓗'' {worst2:.1e}");
}

/// The edge condition 𝓗'(0) = −1 is exact, the numerical solution decays, and it has the
/// structure of eq. 13: 𝓗'' > 0 and 𝓗' increasing from −1 to 0.
#[test]
fn edge_value_and_decay() {
    let sol = solve_edge_layer().unwrap();
    assert_eq!(sol.solution().edge_slope(), -1.0);
    assert!(sol.solution().decay_residual < 1e-12);
    assert!((sol.evaluate(1e-15).unwrap().h1 + 1.0).abs() < 1e-13);
    let mut last = -1.0;
    for zeta in log_points(-6.0, 6.0, 2) {
        let p = sol.evaluate(zeta).unwrap();
        assert!(p.h2 > 0.0 && p.h1 > last && p.h1 < 0.0, "ζ = {zeta}");
        last = p.h1;
    }
}

/// The "load" of the edge layer is the Laplace transform ∫ 𝓗' e^{−pζ} dζ, which the Wiener–Hopf
/// solution gives in closed form (`similarity::laplace_h1`): agreement to 1e-14 for p from 1e-3
/// to 1e4 (measured ≤ 5e-15).
#[test]
fn laplace_transform_matches_the_wiener_hopf_solution() {
    let options = SolverOptions {
        grid: edge_grid_options(),
        ..SolverOptions::default()
    };
    for p in [1e-3, 0.1, 1.0, 10.0, 1e4] {
        let sol = solve_edge_layer_with(&options, p).unwrap();
        let exact = similarity::laplace_h1(p).unwrap();
        let got = sol.laplace_transform();
        assert!(
            ((got - exact) / exact).abs() < 1e-14,
            "p = {p}: {got} vs {exact}"
        );
        assert!((got - exact).abs() <= sol.solution().error_estimate);
    }
}

/// The two constants of the asymptotes, from the numerics: the near-edge law
/// 𝓗'' = −ln ζ + c + O(ζ ln² ζ) with c = 1 − γ − ln π, and the far field
/// −π ζ^{1/2} 𝓗' = 1 + (ln(4πζ) + γ − 1)/(2π²ζ) + O(ζ⁻² ln² ζ) (the coefficient 1 of the paper
/// and its logarithmic correction).
#[test]
fn asymptotic_constants_from_the_numerics() {
    let sol = solve_edge_layer().unwrap();
    let c = 1.0 - EULER_GAMMA - PI.ln();
    // at ζ = 1e-12 the next term ζ ln² ζ is 8e-10
    let zeta = 1e-12;
    let near = sol.evaluate(zeta).unwrap().h2 + zeta.ln();
    assert!(
        (near - c).abs() < 2e-9,
        "c from the numerics: {near} vs {c}"
    );
    assert!((similarity::log_constant() - c).abs() < 1e-14);
    for zeta in [1e4, 1e6, 1e8] {
        let coefficient = sol.far_field_coefficient(zeta).unwrap();
        let correction = ((4.0 * PI * zeta).ln() + EULER_GAMMA - 1.0) / (2.0 * PI * PI * zeta);
        let next = 10.0 * zeta.ln().powi(2) / (zeta * zeta);
        assert!(
            (coefficient - 1.0 - correction).abs() < next + 1e-9,
            "ζ = {zeta}: {coefficient} − 1 vs {correction}"
        );
        // the far-field reading of the geometry is the same number
        let far = sol.solution().load_from_far_field(1.0 + zeta).unwrap();
        assert!((far - coefficient).abs() < 1e-8 * coefficient);
    }
    assert!((similarity::asymptote_coefficient() - 1.0).abs() < 1e-14);
}

/// Any S and A: by the invariance ξ = Sζ and linearity, u(1 + ξ) = (A − 1) 𝓗'(ξ/S).
#[test]
fn scaling_in_s_and_linearity_in_a() {
    let s = 1e-3;
    let problem = Problem::new(EdgeLayer::default(), s, Condition::Adhesion(3.0)).unwrap();
    let options = SolverOptions {
        grid: edge_grid_options(),
        ..SolverOptions::default()
    };
    let sol = solve(&problem, &options).unwrap();
    for zeta in [1e-4, 0.3, 1.0, 20.0, 1e4] {
        let u = sol.evaluate_gap(zeta * s).unwrap().slope;
        let exact = 2.0 * similarity::h1(zeta).unwrap();
        assert!((u - exact).abs() < 1e-12, "ζ = {zeta}: {u} vs {exact}");
    }
}

/// Bad input is an `Err` naming the parameter; the height of the edge layer is NaN by design.
#[test]
fn validation_and_meaningless_fields() {
    let sol = solve_edge_layer().unwrap();
    for z in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            sol.evaluate(z),
            Err(Error::InvalidParameter { .. })
        ));
    }
    let options = SolverOptions::default();
    for p in [0.0, -1.0, f64::NAN] {
        let e = solve_edge_layer_with(&options, p).unwrap_err();
        assert!(e.to_string().contains("Laplace"), "{e}");
    }
    assert!(sol.solution().edge_height().is_nan());
    assert!(sol.solution().evaluate_gap(1.0).unwrap().height.is_nan());
}
