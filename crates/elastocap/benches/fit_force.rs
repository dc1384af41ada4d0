//! Benchmark of the force–indentation fit (issue 14: a 1000-point curve fitted for μ, γ, W and
//! the contact point in ≤ 2 s): `cargo bench -p elastocap --features bench --bench fit_force`.
//!
//! The curve: a retract segment of 1000 points on a colloidal probe R = 10 µm, μ = 10 kPa,
//! γ = 0.04 N/m, W = 2 mJ/m², δ₀ = 0.2 µm, from 1 µm down to above the pull-off, with seeded
//! Gaussian noise of 1 % of the largest force. `fit_force_1000` is the call a user makes (a fresh
//! response table, whose panels are built from the solver on demand); `fit_force_1000_warm`
//! fits with a table whose panels are already built (the optimisation alone, what remains once
//! the table is precomputed).

use criterion::{criterion_group, criterion_main, Criterion};

mod common;
use common::allocator;
use elastocap::fit::ResponseTable;
use elastocap::fit_force::{
    fit_force, fit_force_in, model_force, CurveSegment, FitForceOptions, ForceData, ForceParameters,
};
use elastocap::Indenter;
use std::hint::black_box;
use std::time::Duration;

fn curve() -> ForceData {
    let truth = ForceParameters {
        shear_modulus: 1e4,
        surface_tension: 0.04,
        work_of_adhesion: 2e-3,
        contact_point: 0.2e-6,
    };
    let ind: Vec<f64> = (0..1000)
        .map(|i| truth.contact_point + 1e-6 - 1.2e-6 * i as f64 / 999.0)
        .collect();
    let mut table = ResponseTable::new(Indenter::Sphere, true, None);
    let clean = model_force(&mut table, 10e-6, &truth, CurveSegment::Retract, &ind).unwrap();
    let sigma = 0.01 * clean.iter().fold(0.0f64, |a, f| a.max(f.abs()));
    let mut state = 42u64;
    let mut uniform = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    let force = clean
        .iter()
        .map(|f| {
            let (a, b) = (uniform(), uniform());
            f + sigma * (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
        })
        .collect();
    ForceData {
        indentation: ind,
        force,
        lines: None,
    }
}

fn bench(c: &mut Criterion) {
    let data = curve();
    let options = FitForceOptions {
        segment: CurveSegment::Retract,
        ..Default::default()
    };
    let mut group = c.benchmark_group("fit_force");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(10));
    group.bench_function("fit_force_1000", |b| {
        b.iter(|| fit_force(Indenter::Sphere, 10e-6, black_box(&data), &options).unwrap())
    });
    let mut table = ResponseTable::new(Indenter::Sphere, true, None);
    fit_force_in(&mut table, 10e-6, &data, &options).unwrap();
    group.bench_function("fit_force_1000_warm", |b| {
        b.iter(|| fit_force_in(&mut table, 10e-6, black_box(&data), &options).unwrap())
    });
    group.finish();
}

criterion_group!(benches, allocator, bench);
criterion_main!(benches);
