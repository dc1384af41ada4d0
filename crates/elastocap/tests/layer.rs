//! The cylinder on an elastic layer (docs/layers.md): the limits it must reproduce and checks that
//! can fail.
//!
//! 1. JKR on a layer (S → 0) against the independent classical solver of
//!    `support/layer_classical.rs` (Gauss–Chebyshev collocation of the S = 0 contact problem):
//!    `F → F_H(T)` and `dF/dA / (dF/dA)_half-space → g(T)`, extrapolated in S.
//! 2. T → ∞: the half-space solution, with the classical approach rate `O(1/T²)`.
//! 3. Thin layers: the Winkler and lubrication laws with their first corrections.
//! 4. Liquid limit: `A → 1` at zero load as S grows, for every base and ν.
//! 5. The load from the stress equals the load functional; the incompressible layer keeps its
//!    volume; the surface decays exponentially.
//! 6. The multiplier against the independent implementation of the support module.
//! 7. Convergence in the step, and error estimates that bound a reference solved finer and wider.
//! 8. Bad input.

#[path = "support/layer_classical.rs"]
mod layer_classical;

use elastocap::kernel::{Abscissa, TanhSinh};
use elastocap::mesh::GridOptions;
use elastocap::model::layer::{Base, LayerResponse};
use elastocap::problem::{Condition, Geometry, Problem};
use elastocap::solve::{solve, Response, SolverOptions};
use elastocap::{Indenter, Model, Substrate};
use std::f64::consts::PI;

fn layer(thickness: f64, poisson: f64, base: Base) -> Model {
    Model {
        indenter: Indenter::Cylinder,
        substrate: Substrate::layer(thickness, base, poisson).unwrap(),
    }
}

fn classical_base(base: Base) -> layer_classical::Base {
    match base {
        Base::Bonded => layer_classical::Base::Bonded,
        Base::Sliding => layer_classical::Base::Sliding,
    }
}

fn response(model: Model, tension: f64) -> Response<Model> {
    let options = GridOptions {
        step: model.default_step(),
        ..GridOptions::default()
    };
    Response::new(model, tension, &options).unwrap()
}

/// Extrapolates `f(S)` to `S = 0` from `S, 2S, 4S` with the basis `{1, S, S ln S}` (the
/// measured approach of the JKR limit: `f(S) − f(0) = S(a + b ln S)` to 0.2 % of the correction
/// over `S ∈ [1e-6, 1e-3]`).
fn extrapolate(f: impl Fn(f64) -> f64, s: f64) -> f64 {
    let xs = [s, 2.0 * s, 4.0 * s];
    let a: Vec<[f64; 4]> = xs.iter().map(|&x| [1.0, x, x * x.ln(), f(x)]).collect();
    let det = |c: usize| {
        let col = |r: usize, k: usize| if k == c { a[r][3] } else { a[r][k] };
        col(0, 0) * (col(1, 1) * col(2, 2) - col(1, 2) * col(2, 1))
            - col(0, 1) * (col(1, 0) * col(2, 2) - col(1, 2) * col(2, 0))
            + col(0, 2) * (col(1, 0) * col(2, 1) - col(1, 1) * col(2, 0))
    };
    det(0) / det(usize::MAX)
}

#[test]
fn jkr_limit_agrees_with_the_classical_layer_solver() {
    let half = Model::half_space(Indenter::Cylinder);
    let (mut worst, mut worst_g): (f64, f64) = (0.0, 0.0);
    for (nu, base) in [
        (0.5, Base::Bonded),
        (0.3, Base::Bonded),
        (0.3, Base::Sliding),
    ] {
        for t in [0.3, 1.0, 3.0] {
            let model = layer(t, nu, base);
            let classical = layer_classical::cylinder(t, nu, classical_base(base));
            let hertz = extrapolate(|s| response(model, s).nonadhesive_load(), 1e-6);
            let g = extrapolate(
                |s| {
                    response(model, s).load_per_adhesion()
                        / Response::new(half, s, &GridOptions::default())
                            .unwrap()
                            .load_per_adhesion()
                },
                1e-6,
            );
            let (e1, e2) = (
                (hertz / classical.hertz_load - 1.0).abs(),
                (g / classical.punch_factor - 1.0).abs(),
            );
            worst_g = worst_g.max(e2);
            eprintln!(
                "nu {nu} {base} T {t}: F_H {hertz:.12} vs {:.12} ({e1:.1e}), g {g:.12} vs {:.12} ({e2:.1e})",
                classical.hertz_load, classical.punch_factor
            );
            worst = worst.max(e1);
        }
    }
    // F_H: measured 1e-11 (the extrapolation's neglected terms are O(S²)); g, a ratio of the
    // small dF/dA ~ √S, whose extrapolation is limited by its own rounding: measured 2e-8
    assert!(worst < 1e-10, "F_H: worst relative difference {worst:.2e}");
    assert!(worst_g < 5e-8, "g: worst relative difference {worst_g:.2e}");
}

#[test]
fn thick_layer_approaches_the_half_space() {
    let half = Model::half_space(Indenter::Cylinder);
    for (nu, base) in [
        (0.5, Base::Bonded),
        (0.3, Base::Bonded),
        (0.3, Base::Sliding),
    ] {
        for (s, cond) in [(0.1, Condition::Adhesion(0.5)), (3.0, Condition::Load(0.0))] {
            let hs = solve(
                &Problem::new(half, s, cond).unwrap(),
                &SolverOptions::default(),
            )
            .unwrap();
            let value = |t: f64| {
                let m = layer(t, nu, base);
                let sol = solve(
                    &Problem::new(m, s, cond).unwrap(),
                    &SolverOptions::for_geometry(&m),
                )
                .unwrap();
                match cond {
                    Condition::Adhesion(_) => (sol.load, hs.load, sol),
                    Condition::Load(_) => (sol.adhesion, hs.adhesion, sol),
                }
            };
            let (v2, h, _) = value(1e2);
            let (v3, _, _) = value(1e3);
            let (v4, _, sol) = value(1e4);
            let d = |v: f64| (v / h - 1.0).abs();
            let (d2, d3, d4) = (d(v2), d(v3), d(v4));
            eprintln!("nu {nu} {base} S {s} {cond:?}: T 1e2 {d2:.2e}, 1e3 {d3:.2e}, 1e4 {d4:.2e}");
            // the classical thick-layer correction is O(1/T²) (1e-8 at T = 1e4, within the
            // solver's accuracy of a few 1e-9 there)
            assert!(d4 < 3e-8, "T = 1e4: {d4:.2e}");
            // at least quadratic (faster at large S with the load given)
            assert!(d2 > 30.0 * d3, "rate: T = 1e2 {d2:.2e}, 1e3 {d3:.2e}");
            // slope and stress near and inside the contact
            for gap in [1e-3, 0.1, 2.0] {
                let a = sol.evaluate_gap(gap).unwrap();
                let b = hs.evaluate_gap(gap).unwrap();
                assert!(
                    (a.slope - b.slope).abs() < 1e-7 * (1.0 + b.slope.abs()),
                    "gap {gap}: slope {} vs {}",
                    a.slope,
                    b.slope
                );
                assert!(
                    (a.stress - b.stress).abs() < 1e-7 * (1.0 + b.stress.abs()),
                    "gap {gap}: stress {} vs {}",
                    a.stress,
                    b.stress
                );
            }
            for x in [0.0, 0.5, 0.99] {
                let a = sol.evaluate(x).unwrap();
                let b = hs.evaluate(x).unwrap();
                assert!(
                    (a.stress - b.stress).abs() < 1e-7 * (1.0 + b.stress.abs()),
                    "X {x}: stress {} vs {}",
                    a.stress,
                    b.stress
                );
            }
        }
    }
}

/// Thin layers without surface tension (S = 1e-6, A = 0): the Winkler law
/// `F_H = (4 P(0)/(3πT))(1 + 3λT)` and the incompressible lubrication law
/// `F_H = (2/(15πT³))(1 + 5λ_Π T)` (docs/layers-derivation.md, with the edge constants `λ` of its
/// Wiener–Hopf analysis); the remainder is `O(T²)`.
#[test]
fn thin_layers_follow_the_winkler_and_lubrication_laws() {
    for (nu, base, lambda, incompressible) in [
        (0.0, Base::Bonded, 0.183125, false),
        (0.3, Base::Bonded, 0.122071, false),
        (0.3, Base::Sliding, 0.177132, false),
        (0.5, Base::Bonded, 1.459081, true),
    ] {
        let p0 = LayerResponse::get(nu, base).unwrap().stiffness_at_zero;
        let law = |t: f64| {
            if incompressible {
                2.0 / (15.0 * PI * t.powi(3)) * (1.0 + 5.0 * lambda * t)
            } else {
                4.0 * p0 / (3.0 * PI * t) * (1.0 + 3.0 * lambda * t)
            }
        };
        let rel = |t: f64| {
            let f = response(layer(t, nu, base), 1e-6).nonadhesive_load();
            (f / law(t) - 1.0).abs()
        };
        let (r1, r2) = (rel(0.02), rel(0.01));
        eprintln!("nu {nu} {base}: T 0.02 {r1:.2e}, T 0.01 {r2:.2e}");
        // second order: halving T divides the remainder by about 4 (S ln S adds ~1e-5)
        assert!(r2 < 5e-3, "T 0.01: {r2:.2e}");
        assert!(r1 / r2 > 2.5 && r1 / r2 < 6.0, "rate {:.2}", r1 / r2);
    }
}

/// Young's law does not see elasticity: at zero load `A → 1` as S grows, with `|1 − A| = O(1/S)`
/// (from above on the incompressible bonded layer, from below on the others).
#[test]
fn liquid_limit_for_every_base_and_poisson_ratio() {
    for (nu, base) in [
        (0.5, Base::Bonded),
        (0.3, Base::Bonded),
        (0.3, Base::Sliding),
    ] {
        for t in [1e2, 1e4] {
            let model = layer(t, nu, base);
            let gap = |s: f64| {
                let sol = solve(
                    &Problem::new(model, s, Condition::Load(0.0)).unwrap(),
                    &SolverOptions::for_geometry(&model),
                )
                .unwrap();
                1.0 - sol.adhesion
            };
            let (g2, g3) = (gap(1e2), gap(1e3));
            eprintln!("nu {nu} {base} T {t}: 1 - A = {g2:.3e} (S 1e2), {g3:.3e} (S 1e3)");
            assert!(g3.abs() < 1e-2, "1 - A = {g3:e} at S = 1e3");
            assert!(g2 / g3 > 6.0 && g2 / g3 < 14.0, "rate {:.2}", g2 / g3);
        }
    }
}

#[test]
fn load_from_the_stress_equals_the_load_functional_and_volume_is_kept() {
    let rule = TanhSinh::new(0.05, 3.8);
    for (nu, base) in [
        (0.5, Base::Bonded),
        (0.3, Base::Bonded),
        (0.3, Base::Sliding),
    ] {
        for (t, s) in [(0.1, 0.01), (1.0, 0.1), (30.0, 3.0)] {
            let model = layer(t, nu, base);
            let sol = solve(
                &Problem::new(model, s, Condition::Adhesion(0.4)).unwrap(),
                &SolverOptions::for_geometry(&model),
            )
            .unwrap();
            // F = (4/π²)[S u(1⁺) − ∫_0^1 Σ dX] (paper eq. 6)
            let integral: f64 = rule
                .nodes
                .iter()
                .map(|&(x, omx, w)| w * sol.stress_sigma(&Abscissa::Inside { x, depth: omx }))
                .sum();
            let from_stress = 4.0 / (PI * PI) * (s * sol.edge_slope() - integral);
            let d = (from_stress - sol.load).abs() / sol.load.abs().max(1.0);
            assert!(
                d < 1e-9,
                "nu {nu} {base} T {t}: {from_stress} vs {}",
                sol.load
            );
            // volume ∫_0^∞ H: zero for the incompressible bonded layer
            let grid = sol.response().grid();
            let inside: f64 = rule
                .nodes
                .iter()
                .map(|&(x, _, w)| w * (0.5 * x * x - 0.5 + sol.edge_height()))
                .sum();
            let outside: f64 = (0..grid.len())
                .map(|k| {
                    grid.step * grid.jacobian(k) * sol.evaluate_gap(grid.gap[k]).unwrap().height
                })
                .sum();
            if nu == 0.5 && base == Base::Bonded {
                assert!(
                    (inside + outside).abs() < 1e-9 * inside.abs(),
                    "T {t}: volume {} ({inside} inside)",
                    inside + outside
                );
            } else {
                assert!((inside + outside).abs() > 1e-3 * inside.abs());
            }
        }
    }
}

#[test]
fn bonded_surface_decays_exponentially() {
    // bonded: a pure exponential (the zero of P on the imaginary axis); the sliding base's
    // slowest mode oscillates (q = 1.125 + 2.106i) and is checked by its magnitude below
    for (nu, base) in [
        (0.5, Base::Bonded),
        (0.3, Base::Bonded),
        (0.0, Base::Bonded),
    ] {
        let t = 1.0;
        let model = layer(t, nu, base);
        let r = LayerResponse::get(nu, base).unwrap();
        let sol = solve(
            &Problem::new(model, 1e-3, Condition::Adhesion(0.3)).unwrap(),
            &SolverOptions::for_geometry(&model),
        )
        .unwrap();
        let h = |gap: f64| sol.evaluate_gap(gap).unwrap().height.abs();
        // the envelope of |H| over a period decays like e^{−d ξ/T}, d the decay rate at S ≈ 0
        let envelope = |a: f64| {
            (0..80)
                .map(|i| h(a + i as f64 * 0.1 * t))
                .fold(0.0, f64::max)
        };
        // over ten decay lengths from three (|H| falls to ~1e-6 of its edge value)
        let d = r.deflection_decay;
        let (e1, e2) = (envelope(3.0 * t / d), envelope(13.0 * t / d));
        let rate = (e1 / e2).ln() / (10.0 * t / d);
        eprintln!(
            "nu {nu} {base}: envelope decay rate {rate:.4} (deflection decay {:.4})",
            r.deflection_decay
        );
        assert!(
            (rate / r.deflection_decay - 1.0).abs() < 0.05,
            "rate {rate} vs {}",
            r.deflection_decay
        );
    }
}

#[test]
fn sliding_surface_decays_like_its_oscillating_mode() {
    let model = layer(1.0, 0.3, Base::Sliding);
    let sol = solve(
        &Problem::new(model, 1e-3, Condition::Adhesion(0.3)).unwrap(),
        &SolverOptions::for_geometry(&model),
    )
    .unwrap();
    let h = |gap: f64| sol.evaluate_gap(gap).unwrap().height;
    // successive extrema half a period (π/1.125) apart fall by e^{−2.106 π/1.125} = 2.8e-3
    let (a, b) = (h(1.0), h(1.0 + PI / 1.1254));
    let ratio = (b / a).abs();
    assert!(
        b * a < 0.0,
        "opposite signs half a period apart: {a:e}, {b:e}"
    );
    assert!(ratio > 1.5e-3 && ratio < 5e-3, "ratio {ratio:.3e}");
}

#[test]
fn multiplier_matches_the_independent_implementation() {
    let mut worst: f64 = 0.0;
    for (nu, base) in [
        (0.0, Base::Bonded),
        (0.3, Base::Bonded),
        (0.45, Base::Bonded),
        (0.5, Base::Bonded),
        (0.3, Base::Sliding),
    ] {
        let r = LayerResponse::get(nu, base).unwrap();
        for i in 0..24 {
            let q = 1e-3 * 1.6f64.powi(i);
            let a = r.compliance(q);
            let b = layer_classical::compliance(q, nu, classical_base(base));
            worst = worst.max((a / b - 1.0).abs());
        }
    }
    assert!(worst < 1e-13, "worst {worst:.2e}");
}

#[test]
fn converges_in_the_step_and_the_estimate_bounds_a_finer_wider_reference() {
    for (nu, base) in [
        (0.5, Base::Bonded),
        (0.3, Base::Bonded),
        (0.3, Base::Sliding),
    ] {
        for (t, s) in [
            (0.01, 1e-4),
            (0.05, 1e-3),
            (1.0, 1e-2),
            (1.0, 10.0),
            (300.0, 0.3),
            (1e4, 1.0),
        ] {
            let model = layer(t, nu, base);
            for cond in [Condition::Adhesion(0.5), Condition::Load(0.0)] {
                let p = Problem::new(model, s, cond).unwrap();
                let options = SolverOptions::for_geometry(&model);
                let sol = solve(&p, &options).unwrap();
                let r = solve(&p, &options.reference()).unwrap();
                let (v, rv) = match cond {
                    Condition::Adhesion(_) => (sol.load, r.load),
                    Condition::Load(_) => (sol.adhesion, r.adhesion),
                };
                let err = (v - rv).abs();
                assert!(
                    err <= sol.error_estimate,
                    "nu {nu} {base} T {t} S {s} {cond:?}: error {err:.2e} > estimate {:.2e}",
                    sol.error_estimate
                );
                assert!(
                    err <= 1e-8 * v.abs().max(1.0),
                    "nu {nu} {base} T {t} S {s} {cond:?}: relative error {:.2e}",
                    err / v.abs()
                );
                // a coarser step is worse: the error falls as the step falls
                let coarse = solve(&p, &SolverOptions::with_step(1.5 * options.grid.step)).unwrap();
                let cv = match cond {
                    Condition::Adhesion(_) => coarse.load,
                    Condition::Load(_) => coarse.adhesion,
                };
                assert!(
                    (cv - rv).abs() > err,
                    "no convergence: {:.2e} vs {err:.2e}",
                    (cv - rv).abs()
                );
            }
        }
    }
}

/// On a thick layer the contact region's terms are integrated, not differenced
/// (`CylinderOnLayer::contact_integrals`): the load does not depend on the last bits of `T`.
/// With the antiderivatives' closed form, which cancels like `T³`, the loads at `T = 1e4` and
/// a few ulps below it were up to 3.5e-8 apart on the incompressible bonded layer (5e-11 at
/// ν = 0.3), above their own error estimates (4e-10); now within 3e-13.
#[test]
fn thick_layer_loads_do_not_depend_on_the_last_bits_of_the_thickness() {
    for (nu, base, s) in [
        (0.5, Base::Bonded, 1.0),
        (0.5, Base::Bonded, 100.0),
        (0.3, Base::Bonded, 1.0),
        (0.3, Base::Sliding, 1.0),
    ] {
        let loads: Vec<f64> = (0..6)
            .map(|k| {
                let model = layer(1e4 * (1.0 - 1e-15 * k as f64), nu, base);
                let p = Problem::new(model, s, Condition::Adhesion(1.0)).unwrap();
                solve(&p, &SolverOptions::for_geometry(&model))
                    .unwrap()
                    .load
            })
            .collect();
        let spread = loads
            .iter()
            .fold(0.0f64, |m, f| m.max((f - loads[0]).abs()));
        assert!(
            spread < 2e-12 * loads[0].abs(),
            "nu {nu} {base} S {s}: loads {loads:?} spread {spread:.2e}"
        );
    }
}

#[test]
fn bad_layers_are_rejected_with_the_parameter_and_its_range() {
    for (t, nu, what) in [
        (0.0, 0.5, "T (thickness number"),
        (-1.0, 0.5, "T (thickness number"),
        (f64::NAN, 0.5, "T (thickness number"),
        (f64::INFINITY, 0.5, "T (thickness number"),
        (1e-3, 0.5, "T (thickness number"),
        (1.0, 0.6, "nu (Poisson ratio"),
        (1.0, -0.1, "nu (Poisson ratio"),
        (1.0, 0.495, "nu (Poisson ratio"),
        (1.0, f64::NAN, "nu (Poisson ratio"),
    ] {
        let e = Substrate::layer(t, Base::Bonded, nu)
            .unwrap_err()
            .to_string();
        assert!(e.contains(what), "{e}");
    }
    // a layer far thinner than the elastocapillary length
    let e = Problem::new(layer(0.01, 0.3, Base::Bonded), 1e4, Condition::Load(0.0))
        .unwrap_err()
        .to_string();
    assert!(e.contains("S/T") && e.contains("too thin"), "{e}");
}

/// The edge layer is universal where `S ≪ T`: on the layer as on the half-space, the scaled
/// stress `S(u'(1 + Sζ) − 1)/A` collapses onto the similarity function `𝓗''(ζ)`, with a deviation
/// that falls like S (the half-space's: 1.86 S, docs/collapse-and-matching.md).
#[test]
fn edge_layer_collapses_onto_the_similarity_function_on_a_layer() {
    let half = Model::half_space(Indenter::Cylinder);
    for (nu, base) in [(0.5, Base::Bonded), (0.3, Base::Sliding)] {
        let model = layer(1.0, nu, base);
        let deviation = |m: Model, s: f64| {
            let sol = solve(
                &Problem::new(m, s, Condition::Load(0.0)).unwrap(),
                &SolverOptions::for_geometry(&m),
            )
            .unwrap();
            [0.1, 1.0, 10.0]
                .iter()
                .map(|&zeta| {
                    let p = sol.evaluate_gap(s * zeta).unwrap();
                    let scaled = s * (p.curvature - 1.0) / sol.adhesion;
                    (scaled - elastocap::similarity::h2(zeta).unwrap()).abs()
                })
                .fold(0.0, f64::max)
        };
        let (d3, d4) = (deviation(model, 1e-3), deviation(model, 1e-4));
        let h4 = deviation(half, 1e-4);
        eprintln!("nu {nu} {base}: deviation S 1e-3 {d3:.2e}, 1e-4 {d4:.2e} (half-space {h4:.2e})");
        assert!(d4 < 2e-3, "{d4:e}");
        assert!(d3 / d4 > 5.0 && d3 / d4 < 20.0, "rate {:.2}", d3 / d4);
        // the layer's own correction to the inner problem is small where S ≪ T
        assert!(d4 < 3.0 * h4 + 1e-5, "layer {d4:e} vs half-space {h4:e}");
    }
}
