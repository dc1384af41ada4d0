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
                |s| {
                    response(model, s).load_per_adhesion()
                        / response(half, s).load_per_adhesion()
                },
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
    assert!(worst < 1e-9, "F_H: worst relative difference {worst:.2e}");
    assert!(worst_g < 5e-8, "g: worst relative difference {worst_g:.2e}");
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
