//! Benchmarks: `cargo bench -p elastocap --features bench`.
//!
//! One zero-load cylinder solve (fine + coarse grid, i.e. with its error estimate, as a user
//! gets it) for S ∈ {1e-6, 1e-3, 1, 1e3}, the same for the sphere, and a 1000-point cylinder
//! sweep over S ∈ [1e-6, 1e6]; the cylinder on three layers (`cylinder_layer_zero_load_solve`);
//! the sphere on the same layers (`sphere_layer_zero_load_solve`).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

mod common;
use common::allocator;
use elastocap::{solve, sweep, Condition, Cylinder, Problem, SolverOptions, Sphere};
use std::hint::black_box;
use std::time::Duration;

fn single_solve(c: &mut Criterion) {
    let mut group = c.benchmark_group("cylinder_zero_load_solve");
    for s in [1e-6, 1e-3, 1.0, 1e3] {
        let problem = Problem::cylinder(s, Condition::Load(0.0)).unwrap();
        group.bench_with_input(BenchmarkId::from_parameter(s), &problem, |b, p| {
            b.iter(|| {
                solve(black_box(p), &SolverOptions::default())
                    .unwrap()
                    .adhesion
            })
        });
    }
    group.finish();
}

fn sphere_solve(c: &mut Criterion) {
    let mut group = c.benchmark_group("sphere_zero_load_solve");
    let options = SolverOptions::for_geometry(&Sphere);
    for s in [1e-6, 1e-3, 1.0, 1e3] {
        let problem = Problem::sphere(s, Condition::Load(0.0)).unwrap();
        group.bench_with_input(BenchmarkId::from_parameter(s), &problem, |b, p| {
            b.iter(|| solve(black_box(p), &options).unwrap().adhesion)
        });
    }
    group.finish();
}

/// One zero-load solve of the cylinder on a layer (with its error estimate), at the default
/// step of each layer, next to the half-space at the same S (`docs/layers.md`); T from 0.1 to
/// the thickest supported layer, 1e4 (the longest grids).
fn layer_solve(c: &mut Criterion) {
    use elastocap::model::layer::Base;
    use elastocap::{Indenter, Model, Substrate};
    let mut group = c.benchmark_group("cylinder_layer_zero_load_solve");
    for (name, nu, base) in [
        ("bonded_nu0.5", 0.5, Base::Bonded),
        ("bonded_nu0.3", 0.3, Base::Bonded),
        ("sliding", 0.3, Base::Sliding),
    ] {
        for (t, s) in [(0.1, 1e-3), (1.0, 0.1), (100.0, 1.0), (1e4, 1.0)] {
            let model = Model {
                indenter: Indenter::Cylinder,
                substrate: Substrate::layer(t, base, nu).unwrap(),
            };
            let problem = Problem::new(model, s, Condition::Load(0.0)).unwrap();
            let options = SolverOptions::for_geometry(&model);
            group.bench_with_input(
                BenchmarkId::new(name, format!("T{t}_S{s}")),
                &problem,
                |b, p| b.iter(|| solve(black_box(p), &options).unwrap().adhesion),
            );
        }
    }
    group.finish();
}

fn sweep_1000(c: &mut Criterion) {
    let tensions = elastocap::log_space(1e-6, 1e6, 1000);
    let mut group = c.benchmark_group("cylinder_sweep");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(20));
    group.bench_function("1000_points_F0", |b| {
        b.iter(|| {
            sweep(
                Cylinder,
                black_box(&tensions),
                Condition::Load(0.0),
                &SolverOptions::default(),
                1,
                &|_| {},
            )
            .unwrap()
            .len()
        })
    });
    group.finish();
}

/// `sweep sphere` (100 values of S at zero load) as the CLI runs it: from the precomputed table
/// (`elastocap::universal::sweep`) and, for comparison, solved.
fn sphere_sweep_100(c: &mut Criterion) {
    let tensions = elastocap::log_space(1e-6, 1e6, 100);
    let table = elastocap::universal::half_space(elastocap::Indenter::Sphere).unwrap();
    let mut group = c.benchmark_group("sphere_sweep_100");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(10));
    group.bench_function("table", |b| {
        b.iter(|| {
            elastocap::universal::sweep(&table, black_box(&tensions), Condition::Load(0.0))
                .unwrap()
                .len()
        })
    });
    group.bench_function("solved", |b| {
        b.iter(|| {
            sweep(
                Sphere,
                black_box(&tensions),
                Condition::Load(0.0),
                &SolverOptions::for_geometry(&Sphere),
                1,
                &|_| {},
            )
            .unwrap()
            .len()
        })
    });
    group.finish();
}

/// One zero-load solve of the sphere on a layer (with its error estimate), the cases of
/// [`layer_solve`]. The sphere caches the discretisation of its layer's operator per grid (exact
/// bits of `T` and the grid): each iteration takes the next of eight problems with `T` and `S`
/// scaled by `1 + 0.001 k`, more than the cache holds, so every solve builds its operator, as a
/// family of physical points (contact size varying) does.
fn sphere_layer_solve(c: &mut Criterion) {
    use elastocap::model::layer::Base;
    use elastocap::{Indenter, Model, Substrate};
    let mut group = c.benchmark_group("sphere_layer_zero_load_solve");
    for (name, nu, base) in [
        ("bonded_nu0.5", 0.5, Base::Bonded),
        ("bonded_nu0.3", 0.3, Base::Bonded),
        ("sliding", 0.3, Base::Sliding),
    ] {
        for (t, s) in [(0.1, 1e-3), (1.0, 0.1), (100.0, 1.0)] {
            let problems: Vec<(Problem<Model>, SolverOptions)> = (0..8)
                .map(|k| {
                    let f = 1.0 + 0.001 * k as f64;
                    let model = Model {
                        indenter: Indenter::Sphere,
                        substrate: Substrate::layer(t * f, base, nu).unwrap(),
                    };
                    let problem = Problem::new(model, s * f, Condition::Load(0.0)).unwrap();
                    (problem, SolverOptions::for_geometry(&model))
                })
                .collect();
            let mut next = 0usize;
            group.bench_with_input(
                BenchmarkId::new(name, format!("T{t}_S{s}")),
                &problems,
                |b, ps| {
                    b.iter(|| {
                        let (p, o) = &ps[next % ps.len()];
                        next += 1;
                        solve(black_box(p), o).unwrap().adhesion
                    })
                },
            );
        }
    }
    group.finish();
}

criterion_group!(
    benches,
    allocator,
    single_solve,
    sphere_solve,
    layer_solve,
    sweep_1000,
    sphere_sweep_100,
    sphere_layer_solve
);
criterion_main!(benches);
