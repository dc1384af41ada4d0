//! Benchmarks of the library calls behind the physical CLI commands:
//! `cargo bench -p elastocap --features bench --bench physical`.
//!
//! Material R = 1 mm (and 10 µm), μ = 1 kPa, γ = 30 mN/m, W = 1 mJ/m², both geometries:
//! `contact` (`contact_at_load` at zero load and at 30 times the JKR pull-off force), `pulloff` (load and displacement control),
//! `curve` (`load_curve`, 200 points), `fit` (9 synthetic points, γ free) and `pulloff-sweep`
//! (`pull_off_against_omega` over 50 ω in [1e-4, 1e4], per control) and `force-curve`
//! (`force_curve`, 200 indentations). On a film (`physical_layer`): a bonded incompressible layer
//! t = 100 µm under the R = 1 mm material, `contact` at zero load, `pulloff` under load control
//! and `curve` (50 points), both geometries; `fit` (sphere, 9 points, γ free).

use criterion::{criterion_group, criterion_main, Criterion};

mod common;
use common::allocator;
use elastocap::fit::{fit, model_curve, FitData, FitOptions};
use elastocap::physical::{
    contact_at_load, contact_at_size, force_curve, load_curve, pull_off, pull_off_against_omega,
    pull_off_against_omega_on, Control, CurveOptions, ForceCurveOptions, Indenter, Layer, Material,
    Options, ScaledLayer,
};
use std::hint::black_box;
use std::time::Duration;

fn materials() -> [(&'static str, Material); 2] {
    [
        ("R1mm", Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap()),
        ("R10um", Material::new(1e-5, 1e3, 0.03, 1e-3).unwrap()),
    ]
}

/// Options of a geometry: the cylinder's displacement control needs a reference length.
fn options(indenter: Indenter, material: &Material) -> Options {
    match indenter {
        Indenter::Sphere => Options::default(),
        Indenter::Cylinder => Options {
            reference_length: Some(100.0 * material.reference_size(indenter)),
            ..Options::default()
        },
    }
}

fn commands(c: &mut Criterion) {
    let mut group = c.benchmark_group("physical");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(4));
    for indenter in [Indenter::Cylinder, Indenter::Sphere] {
        for (name, m) in materials() {
            let o = options(indenter, &m);
            let id = |what: &str| format!("{what}/{}/{name}", indenter.name());
            group.bench_function(id("contact_zero_load"), |b| {
                b.iter(|| contact_at_load(indenter, black_box(&m), 0.0, &o).unwrap())
            });
            // a large compressive load: 30 times the JKR pull-off force's magnitude
            let large = -30.0 * m.jkr_pull_off_force(indenter);
            group.bench_function(id("contact_large_load"), |b| {
                b.iter(|| contact_at_load(indenter, black_box(&m), large, &o).unwrap())
            });
            for control in [Control::Load, Control::Displacement] {
                group.bench_function(id(&format!("pulloff_{}", control.name())), |b| {
                    b.iter(|| pull_off(indenter, black_box(&m), control, &o).unwrap())
                });
            }
            let curve = CurveOptions {
                points: 200,
                ..CurveOptions::default()
            };
            group.bench_function(id("curve_200"), |b| {
                b.iter(|| load_curve(indenter, black_box(&m), &curve, &o).unwrap())
            });
        }
    }
    group.finish();
}

fn fits(c: &mut Criterion) {
    let mut group = c.benchmark_group("physical_fit");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(6));
    for indenter in [Indenter::Cylinder, Indenter::Sphere] {
        let (_, truth) = materials()[0];
        let l_star = truth.reference_size(indenter);
        let sizes = elastocap::log_space(0.3 * l_star, 1.5 * l_star, 9);
        let exact = model_curve(indenter, &truth, &sizes, false, None).unwrap();
        // a fixed, deterministic perturbation of 1% of the largest load
        let scale = exact.iter().map(|e| e.0.abs()).fold(0.0, f64::max);
        let data = FitData {
            load: exact
                .iter()
                .enumerate()
                .map(|(i, e)| e.0 + 0.01 * scale * ((i as f64 * 2.3).sin()))
                .collect(),
            contact_size: sizes,
            indentation: None,
        };
        group.bench_function(format!("fit_gamma_free/{}", indenter.name()), |b| {
            b.iter(|| fit(indenter, 1e-3, black_box(&data), &FitOptions::default()).unwrap())
        });
    }
    group.finish();
}

fn sweeps(c: &mut Criterion) {
    let mut group = c.benchmark_group("physical_sweep");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(10));
    let omegas = elastocap::log_space(1e-4, 1e4, 50);
    for indenter in [Indenter::Cylinder, Indenter::Sphere] {
        for control in [Control::Load, Control::Displacement] {
            let ratio = (indenter == Indenter::Cylinder).then_some(100.0);
            group.bench_function(
                format!("pulloff_sweep_50/{}/{}", indenter.name(), control.name()),
                |b| {
                    b.iter(|| {
                        omegas
                            .iter()
                            .map(|&w| pull_off_against_omega(indenter, control, w, ratio, None))
                            .filter(|r| r.is_ok())
                            .count()
                    })
                },
            );
        }
    }
    group.finish();
}

/// `force-curve`: 200 indentations from 1.2 × the minimum of δ to 4 × its magnitude (both
/// segments), sphere R = 1 mm, μ = 1 kPa, γ = 30 mN/m, W = 1 mJ/m², and the cylinder with
/// L = 100 ℓ_*.
fn force_curves(c: &mut Criterion) {
    let mut group = c.benchmark_group("physical_force_curve");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(10));
    let (_, m) = materials()[0];
    for indenter in [Indenter::Cylinder, Indenter::Sphere] {
        let o = options(indenter, &m);
        let d0 = pull_off(indenter, &m, Control::Displacement, &o)
            .unwrap()
            .indentation
            .unwrap();
        let curve = ForceCurveOptions {
            indentation_min: d0 - 0.2 * d0.abs(),
            indentation_max: 4.0 * d0.abs(),
            points: 200,
        };
        group.bench_function(format!("force_curve_200/{}", indenter.name()), |b| {
            b.iter(|| force_curve(indenter, black_box(&m), &curve, &o).unwrap())
        });
    }
    group.finish();
}

/// The commands on a film: a bonded incompressible layer of t = 100 µm (T = t/ℓ ≈ 0.5–2 at the
/// contacts of the R = 1 mm material), solved directly (no tables exist for layers).
fn layer_commands(c: &mut Criterion) {
    let mut group = c.benchmark_group("physical_layer");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(100))
        .measurement_time(Duration::from_secs(10));
    let (_, m) = materials()[0];
    let o = Options {
        layer: Some(Layer {
            thickness: 1e-4,
            base: elastocap::model::layer::Base::Bonded,
            poisson: 0.5,
        }),
        ..Options::default()
    };
    for indenter in [Indenter::Cylinder, Indenter::Sphere] {
        let id = |what: &str| format!("{what}/{}", indenter.name());
        group.bench_function(id("contact_zero_load"), |b| {
            b.iter(|| contact_at_load(indenter, black_box(&m), 0.0, &o).unwrap())
        });
        group.bench_function(id("pulloff_load"), |b| {
            b.iter(|| pull_off(indenter, black_box(&m), Control::Load, &o).unwrap())
        });
        group.bench_function(id("pulloff_displacement"), |b| {
            b.iter(|| pull_off(indenter, black_box(&m), Control::Displacement, &o).unwrap())
        });
        // 50 points: a solve per contact; 200: the family's table (`physical::family_table`)
        for points in [50, 200] {
            let curve = CurveOptions {
                points,
                ..CurveOptions::default()
            };
            group.bench_function(id(&format!("curve_{points}")), |b| {
                b.iter(|| load_curve(indenter, black_box(&m), &curve, &o).unwrap())
            });
        }
    }
    // the universal pull-off curve on a layer of t = l*/2 (`pulloff-sweep --thickness-ratio
    // 0.5 --points 50`, its default ω range), both geometries and controls
    let layer = ScaledLayer {
        thickness_ratio: 0.5,
        base: elastocap::model::layer::Base::Bonded,
        poisson: 0.5,
    };
    let omegas = elastocap::log_space(1e-4, 1e4, 50);
    for indenter in [Indenter::Cylinder, Indenter::Sphere] {
        for control in [Control::Load, Control::Displacement] {
            let id = format!("pulloff_sweep_50/{}/{}", indenter.name(), control.name());
            group.bench_function(id, |b| {
                b.iter(|| {
                    omegas
                        .iter()
                        .map(|&w| {
                            pull_off_against_omega_on(indenter, control, w, None, None, Some(layer))
                        })
                        .filter(|r| r.is_ok())
                        .count()
                })
            });
        }
    }
    // fit: 9 noise-free loads of the direct contact on the film (ℓ = 35–300 µm, T = 2.9–0.33),
    // γ free, both geometries; each iteration builds its table from scratch
    let fit_options = FitOptions {
        layer: o.layer,
        ..FitOptions::default()
    };
    for indenter in [Indenter::Cylinder, Indenter::Sphere] {
        let sizes = elastocap::log_space(35e-6, 300e-6, 9);
        let data = FitData {
            load: sizes
                .iter()
                .map(|&l| contact_at_size(indenter, &m, l, &o).unwrap().load)
                .collect(),
            contact_size: sizes,
            indentation: None,
        };
        group.bench_function(format!("fit/{}", indenter.name()), |b| {
            b.iter(|| fit(indenter, 1e-3, black_box(&data), &fit_options).unwrap())
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    allocator,
    commands,
    fits,
    sweeps,
    force_curves,
    layer_commands
);
criterion_main!(benches);
