//! Verification of the cylinder solver: convergence, the a-posteriori error estimate, and the
//! analytic limits of the paper (Hertz, JKR, liquid wetting, far field, edge singularity).

use elastocap::mesh::GridOptions;
use elastocap::solve::Response;
use elastocap::{solve, solve_cylinder, Condition, Cylinder, Problem, SolverOptions};
use std::f64::consts::{LN_10, LN_2, PI};

/// A much finer discretisation than the default (h = 0.12 instead of 0.3, wider window and
/// tails): the reference for "true" errors.
fn reference_grid() -> GridOptions {
    GridOptions {
        step: 0.12,
        margin: 8.0,
        stretch: 0.5,
        reach: 60.0,
    }
}

fn reference(s: f64) -> Response<Cylinder> {
    Response::new(Cylinder, s, &reference_grid()).unwrap()
}

fn jkr() -> f64 {
    PI / 8f64.sqrt()
}

/// Exponential convergence: the error falls like exp(−c/h); we require c ≥ 3 between h = 0.6
/// and h = 0.4, and 1e-11 (relative) at the default h = 0.3, over the whole range of S.
#[test]
fn converges_exponentially_in_the_step() {
    for s in [1e-6, 1e-4, 1e-2, 1.0, 1e2, 1e4, 1e6] {
        let r = reference(s);
        let (f_ref, a_ref) = (r.load(2.0), r.adhesion(0.0));
        let err = |h: f64| {
            let q = Response::new(
                Cylinder,
                s,
                &GridOptions {
                    step: h,
                    ..GridOptions::default()
                },
            )
            .unwrap();
            (
                (q.load(2.0) - f_ref).abs() / f_ref.abs().max(1.0),
                ((q.adhesion(0.0) - a_ref) / a_ref).abs(),
            )
        };
        let (e6, e4, e3) = (err(0.6), err(0.4), err(0.3));
        let floor = 1e-14;
        let rate = (-3.0f64 * (1.0 / 0.4 - 1.0 / 0.6)).exp();
        for (coarse, fine, what) in [(e6.0, e4.0, "F"), (e6.1, e4.1, "A")] {
            assert!(
                fine <= coarse * rate + floor,
                "S = {s}: error in {what} fell only from {coarse:e} to {fine:e}"
            );
        }
        assert!(
            e3.0 < 1e-11 && e3.1 < 1e-11,
            "S = {s}: default errors {e3:?}"
        );
    }
}

/// The estimate bounds the true error (against the reference solve) on a spread of inputs,
/// and is small enough to be useful (≤ 1e-9 relative, the accuracy we promise).
#[test]
fn error_estimate_bounds_the_true_error() {
    for s in [1e-6, 1e-4, 1e-2, 0.3, 1.0, 30.0, 1e3, 1e6] {
        let r = reference(s);
        for a in [0.0, 0.5, 3.0, 50.0] {
            let sol = solve_cylinder(s, Condition::Adhesion(a)).unwrap();
            let truth = (sol.load - r.load(a)).abs();
            assert!(
                truth <= sol.error_estimate,
                "S = {s}, A = {a}: true error {truth:e} > estimate {:e}",
                sol.error_estimate
            );
            assert!(sol.error_estimate <= 1e-9 * sol.load.abs().max(1.0));
            // and never below the round-off of the load's terms
            assert!(sol.error_estimate >= sol.response().roundoff(a));
        }
        for f in [-3.0, 0.0, 0.5] {
            let Ok(sol) = solve_cylinder(s, Condition::Load(f)) else {
                continue; // F above the non-adhesive load has no solution
            };
            let truth = (sol.adhesion - r.adhesion(f)).abs();
            assert!(
                truth <= sol.error_estimate,
                "S = {s}, F = {f}: true error {truth:e} > estimate {:e}",
                sol.error_estimate
            );
            assert!(sol.error_estimate <= 1e-9 * sol.adhesion.max(1.0));
        }
    }
}

/// Hertz: A = 0, S → 0 gives F → 1, with the first correction −(2/π²) S ln S + c S
/// (the coefficient of S ln S identified numerically; the test checks that the slope of
/// (F − 1)/S against ln S tends to −2/π², with an O(S) approach).
#[test]
fn hertz_limit_and_first_correction() {
    let f = |s: f64| solve_cylinder(s, Condition::Adhesion(0.0)).unwrap().load;
    assert!((f(1e-6) - 1.0).abs() < 4e-6);
    let g = |s: f64| (f(s) - 1.0) / s;
    let slope_6 = (g(1e-6) - g(1e-5)) / LN_10; // per unit of −ln S
    let slope_5 = (g(1e-5) - g(1e-4)) / LN_10;
    let exact = 2.0 / (PI * PI);
    assert!((slope_6 - exact).abs() < 5e-5, "{slope_6} vs {exact}");
    assert!((slope_5 - exact).abs() < 5e-4, "{slope_5} vs {exact}");
    // the deviation shrinks about tenfold per decade of S (an O(S) correction)
    let ratio = (slope_5 - exact) / (slope_6 - exact);
    assert!(ratio > 5.0 && ratio < 20.0, "{ratio}");
}

/// The Hertz fields at S → 0: contact stress σ = −2(1 − X²)^{1/2} (units μℓ/R) and the
/// indentation 1/4 + ln 2/2 in the gauge H − (F/2) ln X → 0.
#[test]
fn hertz_stress_and_indentation() {
    let sol = solve_cylinder(1e-6, Condition::Adhesion(0.0)).unwrap();
    for x in [0.0, 0.3, 0.6, 0.9] {
        let p = sol.evaluate(x).unwrap();
        let exact = -2.0 * (1.0 - x * x).sqrt();
        assert!(
            (p.stress - exact).abs() < 1e-5,
            "X = {x}: {} vs {exact}",
            p.stress
        );
    }
    let exact = 0.25 + 0.5 * LN_2;
    assert!((sol.indentation() - exact).abs() < 2e-6);
}

/// JKR at zero load (eq. 11): A S^{1/2} → π/2^{3/2}; the approach is
/// A S^{1/2} = (π/2^{3/2}) [1 − (3/(2π²)) S ln S + O(S)] (coefficient identified numerically).
#[test]
fn jkr_limit_at_zero_load_with_its_rate() {
    let d = |s: f64| {
        let a = solve_cylinder(s, Condition::Load(0.0)).unwrap().adhesion;
        (a * s.sqrt() / jkr() - 1.0) / s
    };
    let (d6, d5, d4) = (d(1e-6), d(1e-5), d(1e-4));
    assert!((d6 * 1e-6).abs() < 3e-6);
    let exact = 3.0 / (2.0 * PI * PI);
    let (slope_6, slope_5) = ((d6 - d5) / LN_10, (d5 - d4) / LN_10);
    assert!(
        (slope_6 - exact).abs() < 1e-4 * exact,
        "{slope_6} vs {exact}"
    );
    assert!(
        (slope_5 - exact).abs() < 1e-3 * exact,
        "{slope_5} vs {exact}"
    );
}

/// The JKR law at finite load (eq. 15): 1 − F = 2^{3/2} A S^{1/2}/π as S → 0.
#[test]
fn jkr_law_under_load() {
    let s = 1e-6;
    for f in [-2.0, -1.0, 0.5] {
        let a = solve_cylinder(s, Condition::Load(f)).unwrap().adhesion;
        let law = elastocap::asymptotics::cylinder_jkr_adhesion(s, f);
        assert!((a / law - 1.0).abs() < 2e-5, "F = {f}: A = {a}, law {law}");
    }
}

/// Liquid limit (S → ∞ at zero load): A → 1, as A = 1 + 1/S + O(1/S²) (the 1/S from
/// u(1) = −(1/S)∫_1^∞ g = −1/S with g the contact stress, whose integral is exactly −1).
#[test]
fn liquid_limit() {
    let a = |s: f64| solve_cylinder(s, Condition::Load(0.0)).unwrap().adhesion;
    let c = |s: f64| (a(s) - 1.0) * s - 1.0; // O(1/S)
    assert!(c(1e6).abs() < 1e-5);
    let ratio = c(1e4) / c(1e5);
    assert!((ratio - 10.0).abs() < 0.2, "{ratio}");
}

/// F from the load integral equals the far field 2 lim X u(X) (Richardson in 1/X²).
#[test]
fn far_field_load_matches_integral_load() {
    // the far field is reached at X ≫ max(S, 1)
    for (s, a) in [(0.1, 1.0), (1e-3, 0.0), (1.0, 2.0), (10.0, 2.0)] {
        let sol = solve_cylinder(s, Condition::Adhesion(a)).unwrap();
        let x = 1e2 * s.max(1.0);
        let f2 = sol.load_from_far_field(x).unwrap();
        let f3 = sol.load_from_far_field(10.0 * x).unwrap();
        let extrapolated = (100.0 * f3 - f2) / 99.0;
        assert!(
            (extrapolated - sol.load).abs() < 5e-8 * sol.load.abs().max(1.0),
            "S = {s}: {extrapolated} vs {}",
            sol.load
        );
    }
}

/// The contact law A(S) at zero load decreases monotonically from JKR to the liquid limit.
#[test]
fn adhesion_at_zero_load_is_monotone_in_s() {
    let tensions = elastocap::log_space(1e-6, 1e6, 97);
    let rows = elastocap::sweep(
        Cylinder,
        &tensions,
        Condition::Load(0.0),
        &SolverOptions::default(),
        1,
        &|_| {},
    )
    .unwrap();
    for w in rows.windows(2) {
        assert!(w[1].adhesion < w[0].adhesion, "{:?}", w);
    }
    assert!(rows.last().unwrap().adhesion > 1.0);
}

/// The equation holds between the collocation points: S u'(X) = Σ(X) at off-grid X, with u'
/// from the sinc interpolant and Σ from the kernel (Nyström) — two independent evaluations.
#[test]
fn equation_residual_between_nodes() {
    for (s, a) in [(1e-4, 20.0), (1.0, 1.5), (1e3, 1.0)] {
        let sol = solve_cylinder(s, Condition::Adhesion(a)).unwrap();
        for gap in [1.37, 3.1, 17.0, 123.0] {
            let at = elastocap::kernel::Abscissa::outside(sol.response().grid(), gap);
            let p = sol.evaluate_at(&at); // u' from the interpolant for X − 1 > 1
            let sigma = sol.stress_sigma(&at);
            let scale = a.max(1.0);
            assert!(
                (s * p.curvature - sigma).abs() < 1e-10 * scale,
                "S = {s}, X − 1 = {gap}: {} vs {sigma}",
                s * p.curvature
            );
        }
    }
}

/// Near the edge the stress is log-singular: S u' + A ln(X − 1) → constant (paper footnote).
#[test]
fn logarithmic_stress_singularity_at_the_edge() {
    let s = 1e-3;
    let sol = solve_cylinder(s, Condition::Load(0.0)).unwrap();
    let c = |xi: f64| sol.stress_sigma(&at_gap(&sol, xi)) + sol.adhesion * xi.ln();
    let (c1, c2, c3) = (c(1e-8 * s), c(1e-10 * s), c(1e-12 * s));
    assert!((c2 - c3).abs() < 0.1 * (c1 - c2).abs() + 1e-9 * sol.adhesion);
    assert!((c1 - c3).abs() < 1e-4 * sol.adhesion, "{c1} {c2} {c3}");
}

fn at_gap(sol: &elastocap::Solution<Cylinder>, xi: f64) -> elastocap::kernel::Abscissa {
    elastocap::kernel::Abscissa::outside(sol.response().grid(), xi)
}

/// Outside, S ≪ X − 1 ≪ 1: σ ∝ (X − 1)^{−3/2} (paper Fig. 3).
#[test]
fn minus_three_halves_stress_law() {
    let sol = solve_cylinder(1e-6, Condition::Load(0.0)).unwrap();
    let ln_sigma = |xi: f64| sol.evaluate_gap(xi).unwrap().stress.ln();
    let slope = (ln_sigma(2e-3) - ln_sigma(5e-4)) / 4f64.ln();
    assert!((slope + 1.5).abs() < 0.01, "{slope}");
}

/// The profile H: H' = u (centred differences), continuity at the edge, the gauge
/// H − (F/2) ln X → 0, and H = X²/2 + H(1) − 1/2 inside.
#[test]
fn height_profile_is_consistent() {
    let sol = solve_cylinder(0.1, Condition::Adhesion(1.0)).unwrap();
    for x in [0.5, 2.0, 10.0] {
        let d = 1e-4;
        let fd =
            (sol.evaluate(x + d).unwrap().height - sol.evaluate(x - d).unwrap().height) / (2.0 * d);
        assert!(
            (fd - sol.evaluate(x).unwrap().slope).abs() < 1e-8,
            "X = {x}"
        );
    }
    assert!((sol.evaluate_gap(1e-12).unwrap().height - sol.edge_height()).abs() < 1e-12);
    let far = sol.evaluate(1e4).unwrap();
    assert!((far.height - 0.5 * sol.load * 1e4f64.ln()).abs() < 1e-8);
    let inside = sol.evaluate(0.25).unwrap();
    assert!((inside.height - (0.03125 + sol.edge_height() - 0.5)).abs() < 1e-15);
}

/// A and F are two views of one solve: F(A) fed back as the load returns A.
#[test]
fn adhesion_and_load_round_trip() {
    for s in [1e-5, 0.2, 5e4] {
        for a in [0.0, 0.7, 12.0] {
            let f = solve_cylinder(s, Condition::Adhesion(a)).unwrap().load;
            let back = solve_cylinder(s, Condition::Load(f)).unwrap().adhesion;
            assert!(
                (back - a).abs() < 1e-12 * a.max(1.0),
                "S = {s}: {a} -> {f} -> {back}"
            );
        }
    }
}

/// Bit-identical results for identical inputs, and independent of the sweep's thread count.
#[test]
fn deterministic() {
    let p = Problem::cylinder(0.05, Condition::Load(-1.0)).unwrap();
    let a = solve(&p, &SolverOptions::default()).unwrap();
    let b = solve(&p, &SolverOptions::default()).unwrap();
    assert_eq!(a.adhesion.to_bits(), b.adhesion.to_bits());
    assert_eq!(a.error_estimate.to_bits(), b.error_estimate.to_bits());
    let tensions = elastocap::log_space(1e-3, 1e3, 9);
    let run = |threads| {
        elastocap::sweep(
            Cylinder,
            &tensions,
            Condition::Adhesion(1.0),
            &SolverOptions::default(),
            threads,
            &|_| {},
        )
        .unwrap()
    };
    assert_eq!(run(1), run(2));
}
