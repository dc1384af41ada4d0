//! Coverage of the fit's standard errors (issue 16): seeded synthetic data from the library's
//! own model at known `μ, W, γ`, with Gaussian scatter of a known kind; over many fits the true
//! value must lie within ±1σ and ±2σ of the estimate as often as a normal error says (60–76 %,
//! 90–99 %), and the median reported σ must match the empirical spread of the estimates
//! (0.7–1.4×).

use elastocap::fit::{
    fit_in, model_curve, Covariance, FitData, FitErrorBars, FitOptions, ResponseTable, Scatter,
    Uncertainty, HETEROSCEDASTICITY_WARNING_PROBABILITY,
};
use elastocap::physical::{Indenter, Material};

#[path = "support/normal.rs"]
mod normal;
use normal::Normal;

/// The kind of scatter added to the synthetic loads.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Noise {
    /// `level` times the largest |load|, the same at every point.
    Absolute,
    /// `level` times each |load|.
    Relative,
}

#[derive(Clone, Debug)]
struct Case {
    name: &'static str,
    indenter: Indenter,
    truth: Material,
    sizes: Vec<f64>,
    gamma_fixed: bool,
    noise: Noise,
    level: f64,
    /// The data carry their error bars (load_error = the true σ).
    error_columns: bool,
    /// Indentations with their scatter (sphere): relative level of the largest |δ|.
    indentation: Option<f64>,
    /// Scatter of the contact sizes (relative), with the contact_size_error column.
    size_noise: Option<f64>,
    covariance: Option<Covariance>,
    /// Fit with this scatter model instead of the matching one (no error columns).
    scatter: Option<Scatter>,
}

/// Coverage figures of one parameter.
#[derive(Clone, Copy, Debug)]
struct Coverage {
    within_1: f64,
    within_2: f64,
    sigma_ratio: f64,
    /// median reported relative standard error
    relative: f64,
}

struct Outcome {
    names: Vec<&'static str>,
    coverage: Vec<Coverage>,
    failures: usize,
    fits: usize,
    /// Fraction of the fits whose Glejser test warned of a growing scatter.
    heteroscedastic: f64,
    /// Fraction of the fits that flagged a parameter as undetermined.
    undetermined: f64,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn run(case: &Case, fits: usize, seed: u64) -> Outcome {
    let r = case.truth.radius;
    let with_d = case.indentation.is_some();
    let exact = model_curve(case.indenter, &case.truth, &case.sizes, with_d, None).unwrap();
    let top = exact.iter().fold(0.0f64, |a, e| a.max(e.0.abs()));
    let top_d = exact
        .iter()
        .fold(0.0f64, |a, e| a.max(e.1.unwrap_or(0.0).abs()));
    let gamma = case.truth.surface_tension;
    let truth = [case.truth.shear_modulus, case.truth.work_of_adhesion, gamma];
    let options = FitOptions {
        surface_tension: case.gamma_fixed.then_some(gamma),
        step: None,
        layer: None,
    };
    let mut table = ResponseTable::new(case.indenter, with_d, None);
    // the model slopes for the contact-size scatter: the loads at the observed sizes are
    // those of the true sizes
    let mut rng = Normal(seed);
    let mut estimates: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut failures = 0;
    let (mut heteroscedastic, mut undetermined) = (0, 0);
    for _ in 0..fits {
        let sigma: Vec<f64> = exact
            .iter()
            .map(|e| match case.noise {
                Noise::Absolute => case.level * top,
                Noise::Relative => case.level * e.0.abs(),
            })
            .collect();
        let load: Vec<f64> = exact
            .iter()
            .zip(&sigma)
            .map(|(e, s)| e.0 + s * rng.sample())
            .collect();
        let sigma_d: Option<Vec<f64>> = case.indentation.map(|lv| {
            exact
                .iter()
                .map(|e| match case.noise {
                    Noise::Absolute => lv * top_d,
                    Noise::Relative => lv * e.1.unwrap().abs(),
                })
                .collect()
        });
        let indentation = sigma_d.as_ref().map(|sd| {
            exact
                .iter()
                .zip(sd)
                .map(|(e, s)| e.1.unwrap() + s * rng.sample())
                .collect()
        });
        let sigma_l: Option<Vec<f64>> = case
            .size_noise
            .map(|lv| case.sizes.iter().map(|l| lv * l).collect());
        let contact_size: Vec<f64> = match &sigma_l {
            Some(sl) => case
                .sizes
                .iter()
                .zip(sl)
                .map(|(l, s)| l + s * rng.sample())
                .collect(),
            None => case.sizes.clone(),
        };
        let data = FitData {
            load,
            contact_size,
            indentation,
        };
        let uncertainty = if case.error_columns {
            Uncertainty {
                errors: FitErrorBars {
                    load: Some(sigma.clone()),
                    indentation: sigma_d.clone(),
                    contact_size: sigma_l.clone(),
                },
                scatter: None,
                covariance: case.covariance,
            }
        } else {
            Uncertainty {
                errors: FitErrorBars::default(),
                scatter: Some(case.scatter.unwrap_or(match case.noise {
                    Noise::Absolute => Scatter::Absolute,
                    Noise::Relative => Scatter::Relative,
                })),
                covariance: case.covariance,
            }
        };
        match fit_in(&mut table, r, &data, &uncertainty, &options) {
            Ok(f) => {
                heteroscedastic += f
                    .heteroscedasticity_p_value
                    .is_some_and(|p| p < HETEROSCEDASTICITY_WARNING_PROBABILITY)
                    as usize;
                undetermined += !f.undetermined.is_empty() as usize;
                estimates.push(
                    f.parameters
                        .iter()
                        .map(|e| (e.value, e.standard_error))
                        .collect(),
                )
            }
            Err(e) => {
                eprintln!("{}: {e}", case.name);
                failures += 1
            }
        }
    }
    let np = if case.gamma_fixed { 2 } else { 3 };
    let names = ["shear_modulus", "work_of_adhesion", "surface_tension"][..np].to_vec();
    let coverage = (0..np)
        .map(|k| {
            let t = truth[k];
            let m = estimates.len() as f64;
            let within = |z: f64| {
                estimates
                    .iter()
                    .filter(|e| (e[k].0 - t).abs() <= z * e[k].1)
                    .count() as f64
                    / m
            };
            let mean = estimates.iter().map(|e| e[k].0).sum::<f64>() / m;
            let sd = (estimates
                .iter()
                .map(|e| (e[k].0 - mean).powi(2))
                .sum::<f64>()
                / (m - 1.0))
                .sqrt();
            Coverage {
                within_1: within(1.0),
                within_2: within(2.0),
                sigma_ratio: median(estimates.iter().map(|e| e[k].1).collect()) / sd,
                relative: median(estimates.iter().map(|e| e[k].1 / e[k].0).collect()),
            }
        })
        .collect();
    Outcome {
        names,
        coverage,
        failures,
        fits,
        heteroscedastic: heteroscedastic as f64 / fits as f64,
        undetermined: undetermined as f64 / fits as f64,
    }
}

fn report(case: &Case, o: &Outcome) -> String {
    let mut s = format!("{:<44} {:>4} fits", case.name, o.fits);
    for (n, c) in o.names.iter().zip(&o.coverage) {
        s.push_str(&format!(
            " | {}: {:.1}% {:.1}% {:.2} ({:.1}%)",
            &n[..2],
            100.0 * c.within_1,
            100.0 * c.within_2,
            c.sigma_ratio,
            100.0 * c.relative
        ));
    }
    if o.failures > 0 {
        s.push_str(&format!(" | {} failed", o.failures));
    }
    if o.heteroscedastic > 0.0 {
        s.push_str(&format!(
            " | growing-scatter warning {:.1}%",
            100.0 * o.heteroscedastic
        ));
    }
    if o.undetermined > 0.0 {
        s.push_str(&format!(" | undetermined {:.1}%", 100.0 * o.undetermined));
    }
    s
}

fn check(case: &Case, o: &Outcome) {
    let text = report(case, o);
    assert!(o.failures == 0, "{text}");
    for c in &o.coverage {
        assert!((0.60..=0.76).contains(&c.within_1), "±1σ: {text}");
        assert!((0.90..=0.99).contains(&c.within_2), "±2σ: {text}");
        assert!((0.7..=1.4).contains(&c.sigma_ratio), "σ ratio: {text}");
    }
}

/// Sphere: R = 1 mm, μ = 1 kPa, γ = 50 mN/m, W = 2 mJ/m² (ω = 0.21), 20 contact radii from
/// 65 µm (unstable branch) through pull-off (≈ 100 µm) to 280 µm (10 times the pull-off
/// force).
fn sphere() -> (Material, Vec<f64>) {
    (
        Material::new(1e-3, 1e3, 0.05, 0.002).unwrap(),
        elastocap::log_space(6.5e-5, 2.8e-4, 20),
    )
}

/// Cylinder: R = 2 mm, μ = 1 kPa, γ = 30 mN/m, W = 1 mJ/m² (ω = 0.32), 15 half-widths from
/// 38 µm through pull-off to 400 µm (5 times the pull-off force per length).
fn cylinder() -> (Material, Vec<f64>) {
    (
        Material::new(2e-3, 1e3, 0.03, 0.001).unwrap(),
        elastocap::log_space(3.8e-5, 4e-4, 15),
    )
}

/// The battery: both geometries, γ free and fixed, absolute and relative scatter (1 %
/// of the largest load, or of each load), without error columns (the matching `scatter`) and
/// with them (`load_error` = the true σ); the default covariance of each. Then the sphere with
/// indentations (scatter 1 % of the largest, or of each), and with scattered contact radii
/// (0.3 %, `contact_size_error`, propagated through the slopes).
fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    for (geometry, indenter) in [
        ("sphere", Indenter::Sphere),
        ("cylinder", Indenter::Cylinder),
    ] {
        let (truth, sizes) = match indenter {
            Indenter::Sphere => sphere(),
            Indenter::Cylinder => cylinder(),
        };
        for gamma_fixed in [false, true] {
            for noise in [Noise::Absolute, Noise::Relative] {
                for error_columns in [false, true] {
                    out.push(Case {
                        name: name(geometry, gamma_fixed, noise, error_columns, ""),
                        indenter,
                        truth,
                        sizes: sizes.clone(),
                        gamma_fixed,
                        noise,
                        level: 0.01,
                        error_columns,
                        indentation: None,
                        size_noise: None,
                        covariance: None,
                        scatter: None,
                    });
                }
            }
        }
    }
    let (truth, sizes) = sphere();
    for noise in [Noise::Absolute, Noise::Relative] {
        for error_columns in [false, true] {
            out.push(Case {
                name: name("sphere", false, noise, error_columns, " + indentation"),
                indenter: Indenter::Sphere,
                truth,
                sizes: sizes.clone(),
                gamma_fixed: false,
                noise,
                level: 0.01,
                error_columns,
                indentation: Some(0.01),
                size_noise: None,
                covariance: None,
                scatter: None,
            });
        }
    }
    for gamma_fixed in [false, true] {
        out.push(Case {
            name: name(
                "sphere",
                gamma_fixed,
                Noise::Absolute,
                true,
                " + contact_size_error",
            ),
            indenter: Indenter::Sphere,
            truth,
            sizes: sizes.clone(),
            gamma_fixed,
            noise: Noise::Absolute,
            level: 0.005,
            error_columns: true,
            indentation: None,
            size_noise: Some(0.003),
            covariance: None,
            scatter: None,
        });
    }
    out
}

fn name(
    geometry: &str,
    gamma_fixed: bool,
    noise: Noise,
    error_columns: bool,
    extra: &str,
) -> &'static str {
    let s = format!(
        "{geometry}, gamma {}, {} scatter, {}{extra}",
        if gamma_fixed { "fixed" } else { "free" },
        if noise == Noise::Absolute {
            "absolute"
        } else {
            "relative"
        },
        if error_columns {
            "error columns"
        } else {
            "no error columns"
        }
    );
    Box::leak(s.into_boxed_str())
}

/// The fits of the battery run in the normal `cargo test` (per case; the issue asks ≥ 100).
const CI_FITS: usize = 500;

/// The fits per case of the full battery ([`full_battery`], run by hand).
const FULL_FITS: usize = 4000;

fn check_all(cases: impl Iterator<Item = Case>, fits: usize) {
    for case in cases {
        let o = run(&case, fits, 1);
        println!("{}", report(&case, &o));
        check(&case, &o);
    }
}

/// Both geometries' 8 cases of the issue (γ free and fixed, absolute and relative scatter,
/// with and without error columns), 500 fits each.
#[test]
fn coverage_of_the_sphere_fits() {
    check_all(
        cases()
            .into_iter()
            .filter(|c| c.indenter == Indenter::Sphere && c.indentation.is_none())
            .filter(|c| c.size_noise.is_none()),
        CI_FITS,
    );
}

#[test]
fn coverage_of_the_cylinder_fits() {
    check_all(
        cases()
            .into_iter()
            .filter(|c| c.indenter == Indenter::Cylinder),
        CI_FITS,
    );
}

/// The sphere with indentations (two kinds of residuals), and with scattered contact radii
/// whose error bars are propagated through the slopes.
#[test]
fn coverage_with_indentations_and_contact_size_errors() {
    check_all(
        cases()
            .into_iter()
            .filter(|c| c.indentation.is_some() || c.size_noise.is_some()),
        CI_FITS,
    );
}

/// The test can fail: relative scatter fitted with the absolute model (the finding, the
/// behaviour of `fit` before) gives error bars 2–3 times too small, and the coverage falls far
/// below the bounds; Glejser's test warns in a good part of those fits (and in almost none
/// with absolute scatter); the HC3 covariance of the same unweighted fits is much closer.
#[test]
fn the_wrong_scatter_model_is_caught() {
    let fits = 300;
    for geometry in [Indenter::Sphere, Indenter::Cylinder] {
        let base = cases()
            .into_iter()
            .find(|c| {
                c.indenter == geometry
                    && c.gamma_fixed
                    && c.noise == Noise::Relative
                    && !c.error_columns
            })
            .unwrap();
        let wrong = Case {
            scatter: Some(Scatter::Absolute),
            ..base.clone()
        };
        let o = run(&wrong, fits, 7);
        println!("as absolute: {}", report(&wrong, &o));
        let mu = o.coverage[0];
        assert!(
            mu.within_1 < 0.45 && mu.within_2 < 0.7 && mu.sigma_ratio < 0.5,
            "{mu:?}"
        );
        assert!(o.heteroscedastic > 0.2, "{}", o.heteroscedastic);
        let hc3 = Case {
            covariance: Some(Covariance::Hc3),
            ..wrong
        };
        let h = run(&hc3, fits, 7);
        println!("hc3: {}", report(&hc3, &h));
        assert!(h.coverage[0].sigma_ratio > 0.7, "{:?}", h.coverage[0]);
        // absolute scatter: the test stays quiet
        let right = cases()
            .into_iter()
            .find(|c| {
                c.indenter == geometry
                    && c.gamma_fixed
                    && c.noise == Noise::Absolute
                    && !c.error_columns
            })
            .unwrap();
        let o = run(&right, fits, 7);
        assert!(o.heteroscedastic < 0.03, "{}", o.heteroscedastic);
    }
}

/// The full battery, with many more fits per case, the HC3 covariance beside the default, and
/// the misspecified fits; prints every figure (`cargo test --release -p elastocap --test
/// fit_coverage -- --ignored --nocapture`).
#[test]
#[ignore]
fn full_battery() {
    let fits: usize = std::env::var("FITS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(FULL_FITS);
    let mut failed = Vec::new();
    for case in cases() {
        let t = std::time::Instant::now();
        let o = run(&case, fits, 11);
        println!("{} ({:.1} s)", report(&case, &o), t.elapsed().as_secs_f64());
        if std::panic::catch_unwind(|| check(&case, &o)).is_err() {
            failed.push(case.name);
        }
        let c = Case {
            covariance: Some(Covariance::Hc3),
            ..case.clone()
        };
        println!("    hc3: {}", report(&c, &run(&c, fits, 11)));
        if !case.error_columns && case.noise == Noise::Relative && case.indentation.is_none() {
            for covariance in [Covariance::Classical, Covariance::Hc3] {
                let c = Case {
                    scatter: Some(Scatter::Absolute),
                    covariance: Some(covariance),
                    ..case.clone()
                };
                println!(
                    "    as absolute, {}: {}",
                    covariance.name(),
                    report(&c, &run(&c, fits, 11))
                );
            }
        }
    }
    assert!(failed.is_empty(), "outside the bounds: {failed:?}");
}
