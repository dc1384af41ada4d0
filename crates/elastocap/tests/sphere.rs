//! Verification of the sphere solver (axisymmetric, THEORY.md): convergence, error estimate,
//! Hertz, JKR (eq. 16), liquid limit, far-field load, Hertz fields, edge structure.

use elastocap::mesh::GridOptions;
use elastocap::solve::Response;
use elastocap::{solve_sphere, Condition, Sphere};
use std::f64::consts::PI;

fn reference(s: f64) -> Response<Sphere> {
    let grid = GridOptions {
        step: 0.12,
        margin: 8.0,
        stretch: 0.5,
        reach: 60.0,
    };
    Response::new(Sphere, s, &grid).unwrap()
}

fn jkr_zero_load() -> f64 {
    (8.0f64 / 9.0).sqrt()
}

/// Exponential convergence in the step, and 1e-8 relative (the floor of the issue) or better at
/// the default step over S ∈ [1e-6, 1e6].
#[test]
fn converges_exponentially() {
    for s in [1e-6, 1e-3, 1.0, 1e3, 1e6] {
        let r = reference(s);
        // the non-adhesive load F(A=0) and A at zero load: separately, since the errors of
        // the two responses can cancel in a combination
        let (f_ref, a_ref) = (r.load(0.0), r.adhesion(0.0));
        let err = |h: f64| {
            let q = Response::new(
                Sphere,
                s,
                &GridOptions {
                    step: h,
                    ..GridOptions::default()
                },
            )
            .unwrap();
            (
                (q.load(0.0) - f_ref).abs() / f_ref.abs().max(1.0),
                ((q.adhesion(0.0) - a_ref) / a_ref).abs(),
            )
        };
        let (e6, e4, e2) = (err(0.6), err(0.4), err(0.2));
        let rate = (-3.0f64 * (1.0 / 0.4 - 1.0 / 0.6)).exp();
        assert!(e4.0 <= e6.0 * rate + 1e-13, "S = {s}: F {e6:?} -> {e4:?}");
        assert!(e4.1 <= e6.1 * rate + 1e-13, "S = {s}: A {e6:?} -> {e4:?}");
        assert!(
            e2.0 < 1e-10 && e2.1 < 1e-10,
            "S = {s}: default errors {e2:?}"
        );
    }
}

/// The reported estimate bounds the true error and shows the 1e-8 accuracy.
#[test]
fn error_estimate_bounds_the_true_error() {
    for s in [1e-6, 1e-3, 0.1, 1.0, 1e2, 1e6] {
        let r = reference(s);
        for a in [0.0, 1.0, 30.0] {
            let sol = solve_sphere(s, Condition::Adhesion(a)).unwrap();
            let truth = (sol.load - r.load(a)).abs();
            assert!(
                truth <= sol.error_estimate,
                "S = {s}, A = {a}: {truth:e} > {:e}",
                sol.error_estimate
            );
            // relative to |F|, except where F = F_p + A F_h cancels (A ≈ 1, S ≫ 1): there
            // double precision itself limits F to the round-off floor of its terms
            let floor = sol.response().roundoff(a);
            assert!(
                sol.error_estimate <= (1e-8 * sol.load.abs().max(1.0)).max(1.01 * floor),
                "S = {s}, A = {a}: estimate {:e}",
                sol.error_estimate
            );
        }
        for f in [-1.0, 0.0, 0.5] {
            let Ok(sol) = solve_sphere(s, Condition::Load(f)) else {
                continue;
            };
            let truth = (sol.adhesion - r.adhesion(f)).abs();
            assert!(
                truth <= sol.error_estimate,
                "S = {s}, F = {f}: {truth:e} > {:e}",
                sol.error_estimate
            );
            assert!(
                sol.error_estimate <= 1e-8 * sol.adhesion.max(1.0),
                "S = {s}, F = {f}: estimate {:e}",
                sol.error_estimate
            );
        }
    }
}

/// Hertz: A = 0, S → 0 gives F → 1; the fields are the Hertz fields: contact stress
/// Σ = −4(1 − X²)^{1/2}, i.e. σ = −(8/π)(1 − X²)^{1/2} in units μℓ/R, and indentation
/// δ = ℓ²/R (= 1 in units ℓ²/R, gauge H → 0 far away).
///
/// At S = 1e-6 the deviations from Hertz are the physical first correction, of order S ln S
/// (measured: F − 1 = 4.9e-6, stress 6.2e-6, indentation 3.1e-6 at S = 1e-6, and 8.6, 8.4, 8.5
/// times that at S = 1e-5, the ratio of S |ln S| being 8.3): the test bounds them by 1e-5 and
/// checks that they fall like S ln S.
#[test]
fn hertz_limit() {
    let deviations = |s: f64| {
        let sol = solve_sphere(s, Condition::Adhesion(0.0)).unwrap();
        let mut stress = 0.0f64;
        for x in [0.0, 0.4, 0.8] {
            let p = sol.evaluate(x).unwrap();
            stress = stress.max((p.stress + 8.0 / PI * (1.0 - x * x).sqrt()).abs());
        }
        // outside, the far field (3π/4) X² u → F (its 1/X truncation at X = 1e3: 3e-7)
        let ff = sol.load_from_far_field(1e3).unwrap();
        assert!((ff - sol.load).abs() < 1e-6, "{ff} vs {}", sol.load);
        [
            (sol.load - 1.0).abs(),
            stress,
            (sol.indentation() - 1.0).abs(),
        ]
    };
    let (d6, d5) = (deviations(1e-6), deviations(1e-5));
    let rate = (1e-5 * 1e-5f64.ln()) / (1e-6 * 1e-6f64.ln());
    for (name, (a, b)) in ["F", "stress", "indentation"]
        .iter()
        .zip(d6.iter().zip(&d5))
    {
        assert!(*a < 1e-5, "{name}: {a:e}");
        let r = b / a;
        assert!(
            (0.8 * rate..1.2 * rate).contains(&r),
            "{name}: ratio {r} vs {rate}"
        );
    }
}

/// JKR for the sphere at zero load, A S^{1/2} → (8/9)^{1/2}, and eq. 16 under load,
/// 1 − F = (3/(2√2)) A S^{1/2}, with an approach that vanishes as S → 0.
#[test]
fn jkr_law() {
    let dev = |s: f64, f: f64| {
        let a = solve_sphere(s, Condition::Load(f)).unwrap().adhesion;
        (3.0 / (2.0 * 2f64.sqrt())) * a * s.sqrt() / (1.0 - f) - 1.0
    };
    let d6 = dev(1e-6, 0.0);
    let d4 = dev(1e-4, 0.0);
    assert!(d6.abs() < 1e-5, "{d6}");
    assert!(
        d6.abs() < 0.02 * d4.abs(),
        "{d6} vs {d4}: the deviation must fall with S"
    );
    let a = solve_sphere(1e-6, Condition::Load(0.0)).unwrap().adhesion;
    assert!((a * 1e-3 / jkr_zero_load() - 1.0).abs() < 1e-5);
    for f in [-0.8, -0.5, 0.5] {
        assert!(dev(1e-6, f).abs() < 5e-5, "F = {f}: {}", dev(1e-6, f));
    }
}

/// Liquid limit at zero load: A → 1 as S → ∞, like 1 + c/S with c = 2/3, from the exact
/// liquid asymptote of the load (`physical::liquid_load`: F_p = (3/4)S + 2, F_h = −(3/4)S −
/// 3/2, so A = F_p/(−F_h) = 1 + (2/3)/S + O(1/S²)). Measured: (A − 1)S − 2/3 = −5.7e-5, −5.7e-6,
/// −5.7e-7 at S = 1e4, 1e5, 1e6.
#[test]
fn liquid_limit() {
    let a = |s: f64| solve_sphere(s, Condition::Load(0.0)).unwrap().adhesion;
    for s in [1e4, 1e5, 1e6] {
        let c = (a(s) - 1.0) * s;
        assert!(
            (c - 2.0 / 3.0).abs() < 1.0 / s,
            "S = {s:e}: (A - 1) S = {c}"
        );
    }
}

/// The far-field load (3π/4) lim X² u equals the integral load (Richardson in 1/X).
#[test]
fn far_field_load() {
    for (s, a) in [(0.1, 1.0), (1e-3, 0.0), (1.0, 2.0)] {
        let sol = solve_sphere(s, Condition::Adhesion(a)).unwrap();
        let x = 1e2 * s.max(1.0);
        let f2 = sol.load_from_far_field(x).unwrap();
        let f3 = sol.load_from_far_field(10.0 * x).unwrap();
        let extrapolated = (100.0 * f3 - f2) / 99.0;
        // the Richardson extrapolation in 1/X leaves O(1/X²): measured ≤ 4.1e-9
        assert!(
            (extrapolated - sol.load).abs() < 1e-8 * sol.load.abs().max(1.0),
            "S = {s}: {f2} {f3} {extrapolated} vs {}",
            sol.load
        );
    }
}

/// The edge region collapses on the universal 𝓗 of the cylinder (the edge is quasi 1-D):
/// (u − X)/A → 𝓗'(ζ), ζ = (X − 1)/S, with a deviation that falls as S → 0.
#[test]
fn edge_collapses_on_the_similarity_function() {
    let dev = |s: f64| {
        let sol = solve_sphere(s, Condition::Load(0.0)).unwrap();
        let mut worst = 0.0f64;
        for zeta in [1e-2, 0.1, 1.0, 10.0, 100.0] {
            let p = sol.evaluate_gap(zeta * s).unwrap();
            let scaled = (p.slope - p.x) / sol.adhesion;
            let h1 = elastocap::similarity::h1(zeta).unwrap();
            worst = worst.max((scaled - h1).abs());
        }
        worst
    };
    // measured 1.50e-4, 1.51e-3, 1.53e-2 at S = 1e-5, 1e-4, 1e-3: linear in S
    let (d5, d4, d3) = (dev(1e-5), dev(1e-4), dev(1e-3));
    assert!(d5 < 2e-4, "{d5}");
    for (a, b) in [(d5, d4), (d4, d3)] {
        assert!(
            (8.0..12.0).contains(&(b / a)),
            "{a} -> {b}: not linear in S"
        );
    }
}

/// The logarithmic stress singularity at the edge carries the coefficient A:
/// Σ + A ln(X − 1) → constant, as for the cylinder.
#[test]
fn logarithmic_edge_singularity() {
    let s = 1e-3;
    let sol = solve_sphere(s, Condition::Load(0.0)).unwrap();
    let grid = sol.response().grid();
    let c = |xi: f64| {
        sol.stress_sigma(&elastocap::kernel::Abscissa::outside(grid, xi)) + sol.adhesion * xi.ln()
    };
    // measured 7.9e-7 (2.6e-8 of A), the discretisation deep in the grid's tail
    assert!(
        (c(1e-10 * s) - c(1e-12 * s)).abs() < 3e-6,
        "{}",
        sol.adhesion
    );
}

/// A → F → A round trip and determinism.
#[test]
fn round_trip_and_determinism() {
    for s in [1e-5, 0.3, 1e4] {
        let f = solve_sphere(s, Condition::Adhesion(2.5)).unwrap().load;
        let back = solve_sphere(s, Condition::Load(f)).unwrap();
        assert!((back.adhesion - 2.5).abs() < 1e-11, "S = {s}");
        let again = solve_sphere(s, Condition::Load(f)).unwrap();
        assert_eq!(back.adhesion.to_bits(), again.adhesion.to_bits());
    }
}
