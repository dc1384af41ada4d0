//! The sphere on an elastic layer (docs/layers.md): the limits it must reproduce and checks that
//! can fail (the counterpart of `tests/layer.rs` for the cylinder).
//!
//! 1. JKR on a layer (S → 0) against the independent classical solver of
//!    `support/layer_classical.rs` (Gauss–Legendre collocation of the axisymmetric S = 0 contact
//!    problem, itself checked against published values): `F → F_H(T)` and
//!    `dF/dA / (dF/dA)_half-space → g(T)`, extrapolated in S.
//! 2. T → ∞: the half-space sphere, with the classical approach rate.
//! 3. Thin layers: the axisymmetric Winkler and lubrication laws, with the edge constants of the
//!    plane problem (the edge layer is locally plane).
//! 4. Liquid limit: `A → 1` at zero load as S grows.
//! 5. The load from the stress equals the load functional; the incompressible layer keeps its
//!    volume; the surface decays exponentially.
//! 6. Convergence in the step, and error estimates that bound a reference solved finer and wider.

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
        indenter: Indenter::Sphere,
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

/// Extrapolates `f(S)` to `S = 0` from `S, 2S, 4S` with the basis `{1, S, S ln S}` (as for the
/// cylinder, `tests/layer.rs`).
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

const LAYERS: [(f64, Base); 3] = [
    (0.5, Base::Bonded),
    (0.3, Base::Bonded),
    (0.3, Base::Sliding),
];

#[test]
fn jkr_limit_agrees_with_the_classical_layer_solver() {
    let half = Model::half_space(Indenter::Sphere);
    let (mut worst, mut worst_g): (f64, f64) = (0.0, 0.0);
    for (nu, base) in LAYERS {
        for t in [0.3, 1.0, 3.0] {
            let model = layer(t, nu, base);
            let classical = layer_classical::sphere(t, nu, classical_base(base));
            let hertz = extrapolate(|s| response(model, s).nonadhesive_load(), 1e-6);
            let g = extrapolate(
                |s| response(model, s).load_per_adhesion() / response(half, s).load_per_adhesion(),
                1e-6,
            );
            let (e1, e2) = (
                (hertz / classical.hertz_load - 1.0).abs(),
                (g / classical.punch_factor - 1.0).abs(),
            );
            eprintln!(
                "nu {nu} {base} T {t}: F_H {hertz:.12} vs {:.12} ({e1:.1e}), g {g:.12} vs {:.12} ({e2:.1e})",
                classical.hertz_load, classical.punch_factor
            );
            worst = worst.max(e1);
            worst_g = worst_g.max(e2);
        }
    }
    // measured: F_H 4.8e-11, g 4.7e-11 (the extrapolation's neglected O(S²) terms)
    assert!(worst < 1e-10, "F_H: worst relative difference {worst:.2e}");
    assert!(
        worst_g < 1e-10,
        "g: worst relative difference {worst_g:.2e}"
    );
}

#[test]
fn thick_layer_approaches_the_half_space() {
    let half = Model::half_space(Indenter::Sphere);
    for (nu, base) in LAYERS {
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
            // the thick-layer correction of a sphere is O(1/T³) (a volume response ~V/T³)
            assert!(d4 < 1e-9, "T = 1e4: {d4:.2e}");
            assert!(d2 > 300.0 * d3, "rate: T = 1e2 {d2:.2e}, 1e3 {d3:.2e}");
            // slope and stress near and inside the contact
            for gap in [1e-3, 0.1, 2.0] {
                let a = sol.evaluate_gap(gap).unwrap();
                let b = hs.evaluate_gap(gap).unwrap();
                assert!(
                    (a.slope - b.slope).abs() < 1e-9 * (1.0 + b.slope.abs()),
                    "gap {gap}: slope {} vs {}",
                    a.slope,
                    b.slope
                );
                assert!(
                    (a.stress - b.stress).abs() < 1e-9 * (1.0 + b.stress.abs()),
                    "gap {gap}: stress {} vs {}",
                    a.stress,
                    b.stress
                );
            }
            for x in [0.0, 0.5, 0.99] {
                let a = sol.evaluate(x).unwrap();
                let b = hs.evaluate(x).unwrap();
                assert!(
                    (a.stress - b.stress).abs() < 1e-9 * (1.0 + b.stress.abs()),
                    "X {x}: stress {} vs {}",
                    a.stress,
                    b.stress
                );
            }
        }
    }
}

/// Thin layers without surface tension (S = 1e-6, A = 0). On a compressible layer the Winkler
/// law: the stress is `(π P(0)/T) H`, `H = (r² − 1)/2` inside, so
/// `F_H = −(3/4)∫_0^1 Σ r dr = 3π P(0)/(32 T)`; on the incompressible bonded layer lubrication:
/// `∇²Σ = −(3π/(2T³)) H` with `Σ = Σ' = 0` at the edge and `∫ H r dr = 0`, so
/// `Σ = −(3π/(64 T³))(1 − r²)²` and `F_H = 3π/(512 T³)`. The edge layer is the plane one (the
/// edge is straight on the scale T), so the outer solution sees the edge moved by `λT` with the
/// cylinder's `λ` (`tests/layer.rs`): `F_H ∝ (1 + 4λT)` (Winkler, `F ∝ a⁴`) and `(1 + 6λT)`
/// (lubrication, `F ∝ a⁶`), up to `O(T²)`.
#[test]
fn thin_layers_follow_the_axisymmetric_winkler_and_lubrication_laws() {
    for (nu, base, lambda, incompressible) in [
        (0.0, Base::Bonded, 0.183125, false),
        (0.3, Base::Bonded, 0.122071, false),
        (0.3, Base::Sliding, 0.177132, false),
        (0.5, Base::Bonded, 1.459081, true),
    ] {
        let p0 = LayerResponse::get(nu, base).unwrap().stiffness_at_zero;
        let law = |t: f64| {
            if incompressible {
                3.0 * PI / (512.0 * t.powi(3)) * (1.0 + 6.0 * lambda * t)
            } else {
                3.0 * PI * p0 / (32.0 * t) * (1.0 + 4.0 * lambda * t)
            }
        };
        let rel = |t: f64| {
            let f = response(layer(t, nu, base), 1e-6).nonadhesive_load();
            (f / law(t) - 1.0).abs()
        };
        let (r1, r2) = (rel(0.02), rel(0.01));
        eprintln!("nu {nu} {base}: T 0.02 {r1:.2e}, T 0.01 {r2:.2e}");
        assert!(r2 < 5e-3, "T 0.01: {r2:.2e}");
        // second order: halving T divides the remainder by about 4
        assert!(r1 / r2 > 2.5 && r1 / r2 < 6.0, "rate {:.2}", r1 / r2);
    }
}

/// Young's law does not see elasticity: at zero load `A → 1` as S grows, `|1 − A| = O(1/S)`.
#[test]
fn liquid_limit_for_every_base_and_poisson_ratio() {
    for (nu, base) in LAYERS {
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
    for (nu, base) in LAYERS {
        for (t, s) in [(0.1, 0.01), (1.0, 0.1), (30.0, 3.0)] {
            let model = layer(t, nu, base);
            let sol = solve(
                &Problem::new(model, s, Condition::Adhesion(0.4)).unwrap(),
                &SolverOptions::for_geometry(&model),
            )
            .unwrap();
            // F = (3/4)[S u(1⁺) − ∫_0^1 Σ r dr] (THEORY.md)
            let integral: f64 = rule
                .nodes
                .iter()
                .map(|&(x, omx, w)| w * x * sol.stress_sigma(&Abscissa::Inside { x, depth: omx }))
                .sum();
            let from_stress = 0.75 * (s * sol.edge_slope() - integral);
            let d = (from_stress - sol.load).abs() / sol.load.abs().max(1.0);
            assert!(
                d < 1e-9,
                "nu {nu} {base} T {t}: {from_stress} vs {}",
                sol.load
            );
            // volume ∫_0^∞ H r dr: zero for the incompressible bonded layer
            let grid = sol.response().grid();
            let inside: f64 = rule
                .nodes
                .iter()
                .map(|&(x, _, w)| w * x * (0.5 * x * x - 0.5 + sol.edge_height()))
                .sum();
            let outside: f64 = (0..grid.len())
                .map(|k| {
                    let r = 1.0 + grid.gap[k];
                    grid.step * grid.jacobian(k) * r * sol.evaluate_gap(grid.gap[k]).unwrap().height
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

/// On a bonded layer the deflection decays like `K₀(d r/T) ~ e^{−d r/T}/√r`.
#[test]
fn bonded_surface_decays_exponentially() {
    for (nu, base) in [(0.5, Base::Bonded), (0.3, Base::Bonded)] {
        let t = 1.0;
        let model = layer(t, nu, base);
        let r = LayerResponse::get(nu, base).unwrap();
        let sol = solve(
            &Problem::new(model, 1e-3, Condition::Adhesion(0.3)).unwrap(),
            &SolverOptions::for_geometry(&model),
        )
        .unwrap();
        // √r |H| over a period
        let h = |gap: f64| ((1.0 + gap).sqrt() * sol.evaluate_gap(gap).unwrap().height).abs();
        let envelope = |a: f64| {
            (0..80)
                .map(|i| h(a + i as f64 * 0.1 * t))
                .fold(0.0, f64::max)
        };
        let d = r.deflection_decay;
        let (e1, e2) = (envelope(3.0 * t / d), envelope(13.0 * t / d));
        let rate = (e1 / e2).ln() / (10.0 * t / d);
        eprintln!("nu {nu} {base}: envelope decay rate {rate:.4} (deflection decay {d:.4})");
        assert!((rate / d - 1.0).abs() < 0.05, "rate {rate} vs {d}");
    }
}

#[test]
fn converges_in_the_step_and_the_estimate_bounds_a_finer_wider_reference() {
    for (nu, base) in LAYERS {
        for (t, s) in [(0.05, 1e-3), (1.0, 1e-2), (1.0, 10.0), (300.0, 0.3)] {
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
                eprintln!(
                    "nu {nu} {base} T {t} S {s} {cond:?}: error {err:.2e}, estimate {:.2e}",
                    sol.error_estimate
                );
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

#[test]
fn too_thin_a_layer_for_its_surface_tension_is_refused() {
    let e = Problem::new(layer(0.01, 0.3, Base::Bonded), 1e4, Condition::Load(0.0))
        .unwrap_err()
        .to_string();
    assert!(e.contains("S/T") && e.contains("too thin"), "{e}");
}

#[test]
#[ignore]
fn probe() {
    use std::time::Instant;
    let half = Model::half_space(Indenter::Sphere);
    for (nu, base) in LAYERS {
        for t in [0.3, 1.0, 10.0, 1e3] {
            for s in [1e-3, 0.1, 3.0] {
                let m = layer(t, nu, base);
                let mut row = format!("nu {nu} {base} T {t} S {s}:");
                for step in [0.2, 0.15, 0.1] {
                    let o = GridOptions {
                        step,
                        ..Default::default()
                    };
                    let t0 = Instant::now();
                    match Response::new(m, s, &o) {
                        Ok(r) => {
                            let n = r.unknowns();
                            let f0 = r.nonadhesive_load();
                            row += &format!(
                                " h{step}: n {n} F0 {f0:.14} ({:.0} ms)",
                                t0.elapsed().as_secs_f64() * 1e3
                            );
                        }
                        Err(e) => row += &format!(" err {e}"),
                    }
                }
                let hs = response(half, s).nonadhesive_load();
                row += &format!(" | half {hs:.14}");
                eprintln!("{row}");
            }
        }
    }
}

#[test]
#[ignore]
fn timing() {
    use elastocap::model::layer_axisymmetric::AxisymmetricLayer;
    use std::time::Instant;
    for (nu, base) in LAYERS {
        let m = layer(1.0, nu, base);
        let o = GridOptions {
            step: 0.2,
            ..Default::default()
        };
        let grid = m.grid(0.1, &o);
        let l = AxisymmetricLayer::new(1.0, nu, base).unwrap();
        let t0 = Instant::now();
        let d = l.on_grid(&grid).unwrap();
        let t1 = t0.elapsed();
        let w = d.node_weights();
        let t2 = t0.elapsed();
        let r = Response::new(m, 0.1, &o).unwrap();
        let t3 = t0.elapsed();
        let r2 = Response::new(m, 0.1, &o).unwrap();
        let t4 = t0.elapsed();
        let hs = Response::new(Model::half_space(Indenter::Sphere), 0.1, &o).unwrap();
        let t5 = t0.elapsed();
        eprintln!(
            "nu {nu} {base}: n {} N {} last gap {:.1}: table {:?}, weights {:?}, response {:?}, cached response {:?}, half-space {:?} ({} {} {})",
            grid.len(),
            d.rule_len(),
            grid.gap.last().unwrap(),
            t1,
            t2 - t1,
            t3 - t2,
            t4 - t3,
            t5 - t4,
            w.n,
            r.nonadhesive_load(),
            r2.nonadhesive_load() + hs.nonadhesive_load()
        );
    }
}
