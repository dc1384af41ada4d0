//! `fit` on an elastic layer (`FitOptions::layer`): noise-free synthetic data from the direct
//! contact on a layer (`physical::contact_at_size`) recover the material, with and without a
//! fixed γ and with indentations; the half-space fit of the same data is far off; seeded 1 %
//! noise lands within 3 standard errors; the contact-size errors are propagated with the slope
//! that includes `T = t/ℓ`; bad thicknesses are refused naming the data point.

use elastocap::fit::{
    fit, fit_in, fit_with, model_curve_on, FitData, FitErrorBars, FitOptions, ResponseTable,
    Uncertainty,
};
use elastocap::model::layer::Base;
use elastocap::physical::{contact_at_size, Indenter, Layer, Material, Options};
use elastocap::Substrate;
use std::time::Instant;

#[path = "support/normal.rs"]
mod normal;
use normal::Normal;

/// R = 1 mm, μ = 1 kPa, γ = 30 mN/m, W = 1 mJ/m² on a 100 µm film; contact sizes 35–300 µm, so
/// that T = t/ℓ runs over 0.33 … 2.9 and S = πγ/(2μℓ) over 0.16 … 1.3.
fn material() -> Material {
    Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap()
}

const THICKNESS: f64 = 100e-6;

fn sizes() -> Vec<f64> {
    elastocap::log_space(35e-6, 300e-6, 8)
}

fn layer(base: Base) -> Layer {
    Layer {
        thickness: THICKNESS,
        base,
        poisson: 0.5,
    }
}

/// Loads (and indentations) of the direct contact on the layer at the sizes.
fn synthetic(indenter: Indenter, layer: Layer, indentation: bool) -> FitData {
    let m = material();
    let opts = Options {
        layer: Some(layer),
        ..Options::default()
    };
    let sizes = sizes();
    let contacts: Vec<_> = sizes
        .iter()
        .map(|&l| contact_at_size(indenter, &m, l, &opts).unwrap())
        .collect();
    FitData {
        load: contacts.iter().map(|c| c.load).collect(),
        contact_size: sizes,
        indentation: indentation.then(|| contacts.iter().map(|c| c.indentation).collect()),
    }
}

fn errors(r: &elastocap::fit::FitResult) -> [f64; 3] {
    let m = material();
    let t = &r.material;
    [
        (t.shear_modulus / m.shear_modulus - 1.0).abs(),
        (t.work_of_adhesion / m.work_of_adhesion - 1.0).abs(),
        (t.surface_tension / m.surface_tension - 1.0).abs(),
    ]
}

fn options(layer: Option<Layer>, gamma: Option<f64>) -> FitOptions {
    FitOptions {
        surface_tension: gamma,
        layer,
        ..FitOptions::default()
    }
}

/// The relative accuracy the noise-free fits reach (measured: 1e-12 … 5e-12 for γ and below
/// for μ, W: the fit's model is the direct contact's fine-grid solution, interpolated by its
/// Chebyshev panels to ~1e-12; the optimiser's tolerances do the rest).
const NOISE_FREE: f64 = 1e-10;

#[test]
fn noise_free_layer_data_recover_the_material() {
    for (indenter, base) in [
        (Indenter::Cylinder, Base::Bonded),
        (Indenter::Cylinder, Base::Sliding),
        (Indenter::Sphere, Base::Bonded),
        (Indenter::Sphere, Base::Sliding),
    ] {
        let lay = layer(base);
        let data = synthetic(indenter, lay, false);
        let start = Instant::now();
        let mut table = ResponseTable::with_layer(indenter, false, None, Some(lay)).unwrap();
        let free = fit_in(
            &mut table,
            1e-3,
            &data,
            &Uncertainty::default(),
            &options(Some(lay), None),
        )
        .unwrap();
        let t_free = start.elapsed().as_secs_f64();
        let fixed = fit_in(
            &mut table,
            1e-3,
            &data,
            &Uncertainty::default(),
            &options(Some(lay), Some(0.03)),
        )
        .unwrap();
        // the half-space model does not describe the data: γ free it ends at W > 2γ, γ fixed
        // it is off by far more than 1 %
        let half_free = fit(indenter, 1e-3, &data, &options(None, None));
        let half_fixed = fit(indenter, 1e-3, &data, &options(None, Some(0.03))).unwrap();
        println!(
            "{indenter:?} {base}: free {:.1e} ({} solves, {} coarse, {} evaluations, {t_free:.2} \
             s), fixed {:.1e} ({} solves), half-space {:?} / fixed {:?}",
            errors(&free).iter().fold(0.0f64, |a, &b| a.max(b)),
            free.solves,
            free.coarse_solves,
            free.evaluations,
            errors(&fixed).iter().fold(0.0f64, |a, &b| a.max(b)),
            fixed.solves,
            half_free.as_ref().map(errors),
            errors(&half_fixed),
        );
        for e in errors(&free) {
            assert!(e < NOISE_FREE, "{indenter:?} {base}: {:?}", errors(&free));
        }
        for e in &errors(&fixed)[..2] {
            assert!(*e < NOISE_FREE, "{indenter:?} {base}: {:?}", errors(&fixed));
        }
        assert!(half_free.map_or(true, |r| errors(&r).iter().any(|&e| e > 0.01)));
        assert!(errors(&half_fixed)[..2].iter().any(|&e| e > 0.01));
        assert_eq!(
            free.substrate,
            Substrate::Layer {
                thickness: THICKNESS,
                base,
                poisson: 0.5
            }
        );
        assert!(free.load_rms < 1e-9 * data.load.iter().fold(0.0f64, |a, &b| a.max(b.abs())));
    }
}

/// The sphere with indentations as well (both residual kinds weighted by their own variance),
/// γ free, on the sliding film (the bonded one, γ fixed and weighted by error bars:
/// `contact_size_errors_use_the_slopes_with_the_thickness`; γ free it recovers the material to
/// 2e-14 as well, measured, ~8 s).
#[test]
fn indentations_on_a_layer_recover_the_material() {
    for base in [Base::Sliding] {
        let lay = layer(base);
        let data = synthetic(Indenter::Sphere, lay, true);
        let start = Instant::now();
        let r = fit(Indenter::Sphere, 1e-3, &data, &options(Some(lay), None)).unwrap();
        println!(
            "sphere {base} with indentations: {:?} ({} solves, {} coarse, {:.2} s)",
            errors(&r),
            r.solves,
            r.coarse_solves,
            start.elapsed().as_secs_f64()
        );
        for e in errors(&r) {
            assert!(e < NOISE_FREE, "{base}: {:?}", errors(&r));
        }
        assert!(r.indentation_rms.unwrap() < 1e-9 * 300e-6 * 300e-6 / 1e-3);
    }
}

/// 1 % seeded noise on the loads (σ = 1 % of the largest load, the absolute scatter model the
/// fit assumes): the fit is at least as good as the truth (the optimum is found), the standard
/// errors are finite, and the truth lies within 3 standard errors. The standard errors scale
/// with the residuals' `s` (5 degrees of freedom: seed 3 of the cylinder has `s` 0.43 times
/// `σ`, and the reported errors put the truth 4.4 of them away); with the known `σ` in place of
/// `s` they test the covariance itself, which is what is asserted.
#[test]
fn noisy_layer_data_cover_the_truth() {
    for (indenter, base, seeds) in [
        (Indenter::Cylinder, Base::Bonded, [1u64, 2, 3]),
        (Indenter::Sphere, Base::Sliding, [4, 5, 6]),
    ] {
        let lay = layer(base);
        let clean = synthetic(indenter, lay, false);
        let mut table = ResponseTable::with_layer(indenter, false, None, Some(lay)).unwrap();
        let scale = clean.load.iter().fold(0.0f64, |a, &b| a.max(b.abs()));
        for seed in seeds {
            let mut rng = Normal(seed);
            let data = FitData {
                load: clean
                    .load
                    .iter()
                    .map(|&f| f + 0.01 * scale * rng.sample())
                    .collect(),
                ..clean.clone()
            };
            let r = fit_in(
                &mut table,
                1e-3,
                &data,
                &Uncertainty::default(),
                &options(Some(lay), None),
            )
            .unwrap();
            let m = material();
            let truth = [m.shear_modulus, m.work_of_adhesion, m.surface_tension];
            let z: Vec<f64> = r
                .parameters
                .iter()
                .zip(truth)
                .map(|(e, t)| {
                    assert!(e.standard_error.is_finite() && e.standard_error > 0.0);
                    (e.value - t) / e.standard_error
                })
                .collect();
            let sigma = 0.01 * scale;
            let s_fit = r.load_scatter.unwrap();
            let z_known: Vec<f64> = z.iter().map(|z| z * s_fit / sigma).collect();
            let noise_rms = (clean
                .load
                .iter()
                .zip(&data.load)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                / data.load.len() as f64)
                .sqrt();
            println!(
                "{indenter:?} {base} seed {seed}: z = {z:.2?} (with the known sigma \
                 {z_known:.2?}; {} solves), rms {:.4e} at the fit, {noise_rms:.4e} at the truth",
                r.solves, r.load_rms
            );
            assert!(r.load_rms <= noise_rms, "{} > {noise_rms}", r.load_rms);
            assert!(z_known.iter().all(|z| z.abs() < 3.0), "{z_known:?}");
        }
        println!(
            "{indenter:?} {base}: {} solves in the table",
            table.solves()
        );
    }
}

/// Contact-size error bars are propagated through `df/dℓ` and `dδ/dℓ` at fixed material, which
/// on a layer change `T = t/ℓ` too: the effective error bars `(σ² + (slope σ_ℓ)²)^{1/2}` of the
/// fit give the slopes of the direct contact (its central differences in `ln ℓ`) to 1e-6.
#[test]
fn contact_size_errors_use_the_slopes_with_the_thickness() {
    let indenter = Indenter::Sphere;
    let lay = layer(Base::Bonded);
    let m = material();
    let opts = Options {
        layer: Some(lay),
        ..Options::default()
    };
    let data = synthetic(indenter, lay, true);
    let contacts: Vec<_> = data
        .contact_size
        .iter()
        .map(|&l| contact_at_size(indenter, &m, l, &opts).unwrap())
        .collect();
    let sigma_p: Vec<f64> = data.load.iter().map(|f| 1e-3 * f.abs() + 1e-9).collect();
    let sigma_d: Vec<f64> = data
        .indentation
        .as_ref()
        .unwrap()
        .iter()
        .map(|d| 1e-3 * d.abs() + 1e-9)
        .collect();
    let sigma_l: Vec<f64> = data.contact_size.iter().map(|l| 0.01 * l).collect();
    let start = Instant::now();
    let r = fit_with(
        indenter,
        1e-3,
        &data,
        &Uncertainty {
            errors: FitErrorBars {
                load: Some(sigma_p.clone()),
                indentation: Some(sigma_d.clone()),
                contact_size: Some(sigma_l.clone()),
            },
            ..Uncertainty::default()
        },
        &options(Some(lay), Some(0.03)),
    )
    .unwrap();
    let sd = r.indentation_sigma.as_ref().unwrap();
    let mut worst: f64 = 0.0;
    for (i, c) in contacts.iter().enumerate() {
        let slope = (r.load_sigma[i].powi(2) - sigma_p[i].powi(2)).sqrt() / sigma_l[i];
        let rel = (slope / c.load_slope.abs() - 1.0).abs();
        assert!(rel < 1e-6, "point {i}: {slope} against {}", c.load_slope);
        let d_slope = (sd[i].powi(2) - sigma_d[i].powi(2)).sqrt() / sigma_l[i];
        let expected = c.indentation_slope.unwrap().abs();
        let d_rel = (d_slope / expected - 1.0).abs();
        assert!(d_rel < 1e-6, "point {i}: {d_slope} against {expected}");
        worst = worst.max(rel).max(d_rel);
    }
    for e in &errors(&r)[..2] {
        assert!(*e < NOISE_FREE, "{:?}", errors(&r));
    }
    println!(
        "contact-size errors: slopes to {worst:.1e}, {} solves, {} reweightings, {:.2} s",
        r.solves,
        r.reweightings,
        start.elapsed().as_secs_f64()
    );
}

/// Half-space-sized data for the checks that fail before any solve.
fn synthetic_sizes_only() -> FitData {
    FitData {
        load: vec![-1e-3, -5e-4, 1e-3, 5e-3, 2e-2],
        contact_size: sizes()[..5].to_vec(),
        indentation: None,
    }
}

/// A data point whose thickness number is outside [0.01, 1e4] is refused naming it, its size,
/// the thickness and the range; so is a bad layer.
#[test]
fn bad_thickness_numbers_are_refused() {
    let lay = layer(Base::Bonded);
    let mut data = synthetic(Indenter::Cylinder, lay, false);
    data.contact_size[2] = 2e-2; // T = 5e-3
    let e = fit(Indenter::Cylinder, 1e-3, &data, &options(Some(lay), None))
        .unwrap_err()
        .to_string();
    for needle in [
        "data point 3",
        "0.02",
        "T = t/l = 0.005",
        "t = 1e-4 m",
        "[0.01, 10000]",
    ] {
        assert!(e.contains(needle), "{needle:?} in {e}");
    }
    for (thickness, poisson, needle) in [
        (-1.0, 0.5, "t (layer thickness, m)"),
        (f64::NAN, 0.5, "t (layer thickness, m)"),
        (1e-4, 0.7, "nu"),
    ] {
        let bad = Layer {
            thickness,
            base: Base::Bonded,
            poisson,
        };
        let e = fit(Indenter::Cylinder, 1e-3, &data, &options(Some(bad), None))
            .unwrap_err()
            .to_string();
        assert!(e.contains(needle), "{needle:?} in {e}");
    }
    // a layer that is not the table's, a layer table asked without the contact size, and the
    // force-indentation fit (half-space only) on a layer table
    let mut half = ResponseTable::new(Indenter::Cylinder, false, None);
    let e = fit_in(
        &mut half,
        1e-3,
        &synthetic_sizes_only(),
        &Uncertainty::default(),
        &options(Some(lay), None),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("layer (fit options)"), "{e}");
    let mut on_layer = ResponseTable::with_layer(Indenter::Sphere, true, None, Some(lay)).unwrap();
    let e = on_layer.eval(0.1).unwrap_err().to_string();
    assert!(e.contains("eval_at"), "{e}");
    let force = elastocap::fit_force::ForceData {
        indentation: vec![0.0, 1e-6, 2e-6, 3e-6, 4e-6],
        force: vec![0.0, 1e-9, 3e-9, 6e-9, 1e-8],
        lines: None,
    };
    let e = elastocap::fit_force::fit_force_in(
        &mut on_layer,
        1e-3,
        &force,
        &elastocap::fit_force::FitForceOptions::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("not supported on a layer"), "{e}");
    assert_eq!(on_layer.solves(), 0);
    // the model curve names the size too
    let e = model_curve_on(
        Indenter::Cylinder,
        &material(),
        &[1e-4, 2e-2],
        false,
        None,
        Some(lay),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("0.02") && e.contains("[0.01, 10000]"), "{e}");
}

/// The model curve on a layer is the direct contact's load (one solve per size).
#[test]
fn the_model_curve_on_a_layer_is_the_direct_contact() {
    let lay = layer(Base::Sliding);
    let data = synthetic(Indenter::Sphere, lay, true);
    let curve = model_curve_on(
        Indenter::Sphere,
        &material(),
        &data.contact_size,
        true,
        None,
        Some(lay),
    )
    .unwrap();
    for (i, (f, d)) in curve.iter().enumerate() {
        assert!(
            (f / data.load[i] - 1.0).abs() < 1e-12,
            "{f} {}",
            data.load[i]
        );
        let di = data.indentation.as_ref().unwrap()[i];
        assert!((d.unwrap() / di - 1.0).abs() < 1e-12, "{d:?} {di}");
    }
}
