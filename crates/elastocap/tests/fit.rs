//! The least-squares fit (`elastocap::fit`): the interpolation table against the solver, and
//! synthetic data generated from known parameters with noise, which the fit must recover within
//! its reported standard errors.

use elastocap::fit::{
    fit, fit_with, model_curve, Covariance, FitData, FitErrorBars, FitOptions, ResponseTable,
    Scatter, Uncertainty,
};
use elastocap::physical::{contact_at_size, Indenter, Material, Options};
use elastocap::solve::Response;
use elastocap::{Cylinder, SolverOptions, Sphere};

#[path = "support/normal.rs"]
mod normal;
use normal::Normal;

#[test]
fn table_interpolates_the_solver() {
    let mut cyl = ResponseTable::new(Indenter::Cylinder, false, None);
    for s in [1.3e-6, 4.7e-3, 0.9, 31.0, 7.7e5] {
        let r = Response::new(Cylinder, s, &SolverOptions::default().grid).unwrap();
        let v = cyl.eval(s).unwrap();
        let (fp, fh) = (r.nonadhesive_load(), r.load_per_adhesion());
        assert!((v[0].0 - fp).abs() < 1e-11 * fp.abs().max(1.0), "S={s}");
        assert!((v[1].0 - fh).abs() < 1e-11 * fh.abs().max(1.0), "S={s}");
        // the derivative against a central difference of the solver
        let d = |x: f64| Response::new(Cylinder, x, &SolverOptions::default().grid).unwrap();
        let e: f64 = 1e-4;
        let dfp =
            (d(s * e.exp()).nonadhesive_load() - d(s / e.exp()).nonadhesive_load()) / (2.0 * e);
        assert!(
            (v[0].1 - dfp).abs() < 1e-6 * dfp.abs().max(1.0),
            "S={s}: {} {dfp}",
            v[0].1
        );
    }
    let mut sph = ResponseTable::new(Indenter::Sphere, false, None);
    for s in [2.2e-4, 0.37] {
        let r = Response::new(Sphere, s, &SolverOptions::for_geometry(&Sphere).grid).unwrap();
        let v = sph.eval(s).unwrap();
        assert!((v[0].0 - r.nonadhesive_load()).abs() < 1e-11);
        assert!((v[1].0 - r.load_per_adhesion()).abs() < 1e-11 * r.load_per_adhesion().abs());
    }
    assert!(cyl.eval(2e6).is_err());
}

/// Synthetic sphere data: 20 contact sizes across the adhesive range, loads with Gaussian
/// noise (2% of the pull-off force). With γ fixed and with γ fitted too.
#[test]
fn sphere_fit_recovers_known_parameters() {
    let truth = Material::new(1e-3, 1e4, 0.05, 0.002).unwrap();
    let sizes = elastocap::log_space(2e-5, 2.5e-4, 20);
    let exact = model_curve(Indenter::Sphere, &truth, &sizes, true, None).unwrap();
    // the table reproduces the direct solver
    let c = contact_at_size(Indenter::Sphere, &truth, sizes[7], &Options::default()).unwrap();
    assert!((exact[7].0 - c.load).abs() < 1e-10 * c.load.abs());
    assert!((exact[7].1.unwrap() - c.indentation).abs() < 1e-10 * c.indentation.abs());
    let sigma = 2e-7;
    let mut rng = Normal(20_240_601);
    let data = FitData {
        load: exact.iter().map(|e| e.0 + sigma * rng.sample()).collect(),
        contact_size: sizes.clone(),
        indentation: None,
    };
    let fixed = fit(
        Indenter::Sphere,
        1e-3,
        &data,
        &FitOptions {
            surface_tension: Some(0.05),
            step: None,
            layer: None,
        },
    )
    .unwrap();
    assert_eq!(fixed.parameters.len(), 2);
    let truth_values = [1e4, 0.002, 0.05];
    for (e, t) in fixed.parameters.iter().zip(truth_values) {
        assert!(
            (e.value - t).abs() < 3.0 * e.standard_error,
            "{}: {} ± {} vs {t}",
            e.name,
            e.value,
            e.standard_error
        );
        assert!(e.standard_error < 0.01 * t);
    }
    // the residual scatter is the noise
    assert!(
        (fixed.load_rms / sigma - 1.0).abs() < 0.4,
        "{}",
        fixed.load_rms
    );
    let rho = fixed.correlation[0][1];
    assert!(rho.abs() <= 1.0 && (fixed.correlation[1][0] - rho).abs() < 1e-12);
    // γ free, with indentations (noise 2e-8 m)
    let data = FitData {
        indentation: Some(
            exact
                .iter()
                .map(|e| e.1.unwrap() + 2e-8 * rng.sample())
                .collect(),
        ),
        ..data
    };
    let free = fit(Indenter::Sphere, 1e-3, &data, &FitOptions::default()).unwrap();
    assert_eq!(free.parameters.len(), 3);
    for (e, t) in free.parameters.iter().zip(truth_values) {
        assert!(
            (e.value - t).abs() < 3.0 * e.standard_error,
            "{}: {} ± {} vs {t}",
            e.name,
            e.value,
            e.standard_error
        );
        assert!(e.standard_error < 0.05 * t, "{}", e.name);
    }
    assert_eq!(free.correlation.len(), 3);
    assert!(free.indentation_rms.unwrap() < 4e-8);
    assert!(free.warnings.is_empty(), "{:?}", free.warnings);
}

/// The cylinder (loads per unit length), γ fixed; repeated over several noise seeds, the
/// normalised errors (estimate − truth)/σ stay of order one.
#[test]
fn cylinder_fit_errors_are_calibrated() {
    let truth = Material::new(2e-3, 5e4, 0.03, 0.001).unwrap();
    let sizes = elastocap::log_space(3e-6, 4e-4, 15);
    let exact = model_curve(Indenter::Cylinder, &truth, &sizes, false, None).unwrap();
    let scale = exact.iter().map(|e| e.0.abs()).fold(0.0, f64::max);
    let mut chi2 = 0.0;
    let seeds = 12;
    for seed in 0..seeds {
        let mut rng = Normal(7 + seed);
        let data = FitData {
            load: exact
                .iter()
                .map(|e| e.0 + 1e-3 * scale * rng.sample())
                .collect(),
            contact_size: sizes.clone(),
            indentation: None,
        };
        let r = fit(
            Indenter::Cylinder,
            2e-3,
            &data,
            &FitOptions {
                surface_tension: Some(0.03),
                step: None,
                layer: None,
            },
        )
        .unwrap();
        for (e, t) in r.parameters.iter().zip([5e4, 0.001]) {
            let z = (e.value - t) / e.standard_error;
            assert!(z.abs() < 4.0, "{}: z = {z}", e.name);
            chi2 += z * z;
        }
    }
    // mean of z² over 24 values: 1 on average; generous bounds
    let mean = chi2 / (2 * seeds) as f64;
    assert!(mean > 0.3 && mean < 2.5, "{mean}");
}

#[test]
fn bad_data_is_refused() {
    let o = FitOptions::default();
    let few = FitData {
        load: vec![1.0, 2.0, 3.0],
        contact_size: vec![1e-4, 2e-4, 3e-4],
        indentation: None,
    };
    let e = fit(Indenter::Sphere, 1e-3, &few, &o).unwrap_err();
    assert!(e.to_string().contains("at least 4"), "{e}");
    let mismatched = FitData {
        load: vec![1.0; 5],
        contact_size: vec![1e-4; 4],
        indentation: None,
    };
    assert!(fit(Indenter::Sphere, 1e-3, &mismatched, &o).is_err());
    let negative = FitData {
        load: vec![1.0; 5],
        contact_size: vec![1e-4, -1e-4, 1e-4, 1e-4, 1e-4],
        indentation: None,
    };
    let e = fit(Indenter::Sphere, 1e-3, &negative, &o).unwrap_err();
    assert!(e.to_string().contains("data point 2"), "{e}");
    let cyl = FitData {
        indentation: Some(vec![0.0; 5]),
        ..FitData {
            load: vec![1.0; 5],
            contact_size: vec![1e-4; 5],
            indentation: None,
        }
    };
    assert!(fit(Indenter::Cylinder, 1e-3, &cyl, &o).is_err());
}

/// Degenerate data get a message that says what is wrong with the data, and a fit that does not
/// reach a verified optimum is an error (never a result with standard errors at a random point).
#[test]
fn degenerate_data_are_reported() {
    let zero = FitData {
        load: vec![0.0; 5],
        contact_size: vec![1e-4, 2e-4, 3e-4, 4e-4, 5e-4],
        indentation: None,
    };
    let e = fit(Indenter::Sphere, 1e-3, &zero, &FitOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("not zero at every point"), "{e}");
    // loads unrelated to any contact law (decreasing with the size): no optimum to verify, or
    // one the optimiser reports; never a panic
    let nonsense = FitData {
        load: vec![5e-6, -4e-6, 3e-6, -2e-6, 1e-6, -5e-7],
        contact_size: vec![1e-4, 2e-4, 3e-4, 4e-4, 5e-4, 6e-4],
        indentation: None,
    };
    if let Err(e) = fit(Indenter::Sphere, 1e-3, &nonsense, &FitOptions::default()) {
        let e = e.to_string();
        assert!(!e.is_empty() && !e.contains("singular"), "{e}");
    }
}

/// Synthetic sphere loads (and indentations) with a relative scatter of 1 %.
fn sphere_data(seed: u64, indentation: bool) -> (Material, FitData, Vec<f64>, Vec<f64>) {
    let truth = Material::new(1e-3, 1e3, 0.05, 0.002).unwrap();
    let sizes = elastocap::log_space(6.5e-5, 2.8e-4, 20);
    let exact = model_curve(Indenter::Sphere, &truth, &sizes, indentation, None).unwrap();
    let mut rng = Normal(seed);
    let sigma: Vec<f64> = exact.iter().map(|e| 0.01 * e.0.abs()).collect();
    let sigma_d: Vec<f64> = exact
        .iter()
        .map(|e| 0.01 * e.1.unwrap_or(0.0).abs())
        .collect();
    let data = FitData {
        load: exact
            .iter()
            .zip(&sigma)
            .map(|(e, s)| e.0 + s * rng.sample())
            .collect(),
        contact_size: sizes,
        indentation: indentation.then(|| {
            exact
                .iter()
                .zip(&sigma_d)
                .map(|(e, s)| e.1.unwrap() + s * rng.sample())
                .collect()
        }),
    };
    (truth, data, sigma, sigma_d)
}

fn bars(load: &[f64]) -> FitErrorBars {
    FitErrorBars {
        load: Some(load.to_vec()),
        ..FitErrorBars::default()
    }
}

/// The uncertainty models: the default is the previous fit, bit for bit; the error bars give a
/// χ² fit with the unscaled covariance; the relative model settles by reweighting; every
/// method is named.
#[test]
fn uncertainty_models_are_named_and_consistent() {
    let (_, data, sigma, _) = sphere_data(3, false);
    let o = FitOptions {
        surface_tension: Some(0.05),
        step: None,
        layer: None,
    };
    let plain = fit(Indenter::Sphere, 1e-3, &data, &o).unwrap();
    let default = fit_with(Indenter::Sphere, 1e-3, &data, &Uncertainty::default(), &o).unwrap();
    assert_eq!(plain, default);
    assert_eq!(
        (plain.scatter, plain.covariance),
        (Scatter::Absolute, Covariance::Classical)
    );
    assert!(plain.chi2.is_none() && plain.error_columns.is_empty());
    assert_eq!(plain.dof, 18);
    let s = plain.load_scatter.unwrap();
    assert!(plain.load_sigma.iter().all(|&v| v == s));
    // s is the residual standard deviation with m − p degrees of freedom
    let rss: f64 = plain.load_residuals.iter().map(|r| r * r).sum();
    assert!((s - (rss / 18.0).sqrt()).abs() < 1e-12 * s);
    // the relative scatter (1 % here) is seen by the test of a growing scatter
    assert!(plain.heteroscedasticity_p_value.unwrap() < 0.05);

    let weighted = Uncertainty {
        errors: bars(&sigma),
        ..Uncertainty::default()
    };
    let w = fit_with(Indenter::Sphere, 1e-3, &data, &weighted, &o).unwrap();
    assert_eq!(
        (w.scatter, w.covariance),
        (Scatter::ErrorBars, Covariance::ErrorBars)
    );
    assert_eq!(w.error_columns, vec!["load_error"]);
    assert_eq!(w.load_sigma, sigma);
    let chi2: f64 = w
        .load_residuals
        .iter()
        .zip(&sigma)
        .map(|(r, s)| (r / s).powi(2))
        .sum();
    assert!((w.chi2.unwrap() - chi2).abs() < 1e-9 * chi2);
    let p = w.chi2_p_value.unwrap();
    assert!(p > 1e-3 && p < 0.999, "{p}");
    assert!(w.load_scatter.is_none() && w.reweightings == 0);
    // the classical covariance of the same fit is the error-bar one scaled by χ²/dof
    let scaled = fit_with(
        Indenter::Sphere,
        1e-3,
        &data,
        &Uncertainty {
            covariance: Some(Covariance::Classical),
            ..weighted.clone()
        },
        &o,
    )
    .unwrap();
    let factor = (chi2 / 18.0).sqrt();
    for (a, b) in scaled.parameters.iter().zip(&w.parameters) {
        assert_eq!(a.value, b.value);
        assert!((a.standard_error - factor * b.standard_error).abs() < 1e-9 * a.standard_error);
    }
    // relative: reweighted to a fixed point near the χ² fit with the true weights
    let relative = Uncertainty {
        scatter: Some(Scatter::Relative),
        ..Uncertainty::default()
    };
    let r = fit_with(Indenter::Sphere, 1e-3, &data, &relative, &o).unwrap();
    assert_eq!(r.scatter, Scatter::Relative);
    assert!(
        r.reweightings >= 2 && r.reweightings < 20,
        "{}",
        r.reweightings
    );
    let s = r.load_scatter.unwrap();
    assert!(s > 0.005 && s < 0.02, "relative scatter {s}");
    for (a, b) in r.parameters.iter().zip(&w.parameters) {
        assert!(
            (a.value - b.value).abs() < 0.5 * b.standard_error,
            "{}",
            a.name
        );
        assert!((a.standard_error / b.standard_error - 1.0).abs() < 0.5);
    }
    // σ_i = s max(|f_i|, 1e-3 max |f|)
    let top = r.model_load.iter().fold(0.0f64, |a, f| a.max(f.abs()));
    for (sig, f) in r.load_sigma.iter().zip(&r.model_load) {
        let expected = s * f.abs().max(1e-3 * top);
        assert!(
            (sig - expected).abs() < 1e-12 * expected,
            "{sig} {expected}"
        );
    }
    // hc3 is named and differs from the classical one
    let h = fit_with(
        Indenter::Sphere,
        1e-3,
        &data,
        &Uncertainty {
            covariance: Some(Covariance::Hc3),
            ..relative
        },
        &o,
    )
    .unwrap();
    assert_eq!(h.covariance, Covariance::Hc3);
    assert_eq!(h.parameters[0].value, r.parameters[0].value);
    assert_ne!(
        h.parameters[0].standard_error,
        r.parameters[0].standard_error
    );
    // the names
    for s in Scatter::ALL {
        assert_eq!(s.name().parse::<Scatter>().unwrap(), s);
    }
    for c in Covariance::ALL {
        assert_eq!(c.name().parse::<Covariance>().unwrap(), c);
    }
    assert!("bootstrap"
        .parse::<Covariance>()
        .unwrap_err()
        .to_string()
        .contains("must be one of classical, hc3, error_bars"));
}

/// The contact-size error bars enter through the slope: `σ_eff² = σ_P² + (df/dℓ)² σ_ℓ²`
/// (df/dℓ checked against a central difference of the model).
#[test]
fn contact_size_errors_are_propagated_through_the_slope() {
    let (truth, data, sigma, _) = sphere_data(5, false);
    let sl: Vec<f64> = data.contact_size.iter().map(|l| 1e-3 * l).collect();
    let u = Uncertainty {
        errors: FitErrorBars {
            contact_size: Some(sl.clone()),
            ..bars(&sigma)
        },
        ..Uncertainty::default()
    };
    let o = FitOptions {
        surface_tension: Some(0.05),
        step: None,
        layer: None,
    };
    let r = fit_with(Indenter::Sphere, 1e-3, &data, &u, &o).unwrap();
    assert!(r.reweightings >= 1);
    assert_eq!(r.error_columns, vec!["load_error", "contact_size_error"]);
    for (i, &l) in data.contact_size.iter().enumerate() {
        let h = 1e-6 * l;
        let f =
            |x: f64| model_curve(Indenter::Sphere, &r.material, &[x], false, None).unwrap()[0].0;
        let slope = (f(l + h) - f(l - h)) / (2.0 * h);
        let expected = (sigma[i].powi(2) + (slope * sl[i]).powi(2)).sqrt();
        assert!(
            (r.load_sigma[i] - expected).abs() < 1e-6 * expected,
            "point {i}: {} vs {expected}",
            r.load_sigma[i]
        );
    }
    let _ = truth;
    // with indentations: both columns need their error bars; the indentation sigma includes
    // the slope of δ
    let (_, data, sigma, sigma_d) = sphere_data(6, true);
    let u = Uncertainty {
        errors: FitErrorBars {
            load: Some(sigma),
            indentation: Some(sigma_d.clone()),
            contact_size: Some(data.contact_size.iter().map(|l| 1e-3 * l).collect()),
        },
        ..Uncertainty::default()
    };
    let r = fit_with(Indenter::Sphere, 1e-3, &data, &u, &FitOptions::default()).unwrap();
    let sd = r.indentation_sigma.unwrap();
    assert!(sd.iter().zip(&sigma_d).all(|(a, b)| a >= b));
    assert!(r.chi2_p_value.unwrap() > 1e-3);
}

/// Error bars that cannot weight a fit, and options that contradict each other: errors naming
/// the column, the data point and the valid range.
#[test]
fn bad_error_bars_are_refused() {
    let (_, data, sigma, _) = sphere_data(7, false);
    let o = FitOptions::default();
    let err = |u: &Uncertainty, d: &FitData| {
        fit_with(Indenter::Sphere, 1e-3, d, u, &o)
            .unwrap_err()
            .to_string()
    };
    let with = |f: &dyn Fn(&mut Vec<f64>)| {
        let mut s = sigma.clone();
        f(&mut s);
        Uncertainty {
            errors: bars(&s),
            ..Uncertainty::default()
        }
    };
    let e = err(&with(&|s| s[2] = 0.0), &data);
    assert!(
        e.starts_with("invalid load_error (data) = 0: must be finite and > 0 (data point 3"),
        "{e}"
    );
    let e = err(&with(&|s| s[4] = -1e-7), &data);
    assert!(
        e.contains("= -1e-7: must be finite and > 0 (data point 5"),
        "{e}"
    );
    let e = err(&with(&|s| s[0] = f64::NAN), &data);
    assert!(
        e.contains("load_error (data) = NaN: must be finite and > 0 (data point 1"),
        "{e}"
    );
    let e = err(&with(&|s| s.truncate(19)), &data);
    assert!(
        e.starts_with(
            "invalid load_error (data column) = 19: must be as many values as the load column (20)"
        ),
        "{e}"
    );
    let e = err(
        &Uncertainty {
            errors: FitErrorBars {
                contact_size: Some(vec![-1e-6; 20]),
                ..bars(&sigma)
            },
            ..Uncertainty::default()
        },
        &data,
    );
    assert!(
        e.contains("contact_size_error (data, m) = -1e-6: must be finite and >= 0"),
        "{e}"
    );
    // no load errors
    let e = err(
        &Uncertainty {
            errors: FitErrorBars {
                contact_size: Some(vec![1e-6; 20]),
                ..FitErrorBars::default()
            },
            ..Uncertainty::default()
        },
        &data,
    );
    assert!(e.contains("load_error is missing"), "{e}");
    // indentations without their error bars, and error bars without indentations
    let (_, with_d, sigma_d, _) = sphere_data(8, true);
    let e = err(
        &Uncertainty {
            errors: bars(&sigma_d),
            ..Uncertainty::default()
        },
        &with_d,
    );
    assert!(e.contains("indentation_error is missing"), "{e}");
    let e = err(
        &Uncertainty {
            errors: FitErrorBars {
                indentation: Some(sigma.clone()),
                ..bars(&sigma)
            },
            ..Uncertainty::default()
        },
        &data,
    );
    assert!(
        e.contains("indentation_error is given without indentation data"),
        "{e}"
    );
    // contradicting options
    let e = err(
        &Uncertainty {
            scatter: Some(Scatter::Relative),
            ..with(&|_| {})
        },
        &data,
    );
    assert!(
        e.contains("scatter relative and error bars (load_error) were both given"),
        "{e}"
    );
    let e = err(
        &Uncertainty {
            covariance: Some(Covariance::ErrorBars),
            ..Uncertainty::default()
        },
        &data,
    );
    assert!(e.contains("covariance error_bars needs error bars"), "{e}");
    let e = err(
        &Uncertainty {
            scatter: Some(Scatter::ErrorBars),
            ..Uncertainty::default()
        },
        &data,
    );
    assert!(e.contains("scatter error_bars needs error bars"), "{e}");
}

/// What the data cannot tell: a relative standard error above 100 % marks a parameter as
/// undetermined, a correlation above 0.99 marks a pair; each with a warning. An improbable χ²
/// is a warning too.
#[test]
fn undetermined_parameters_and_improbable_chi2_are_reported() {
    // γ free from four noisy points deep in the Hertz regime: γ is not determined
    let truth = Material::new(1e-3, 1e3, 0.05, 0.002).unwrap();
    let sizes = elastocap::log_space(3e-4, 3.3e-4, 5);
    let exact = model_curve(Indenter::Sphere, &truth, &sizes, false, None).unwrap();
    let mut rng = Normal(11);
    let top = exact.iter().fold(0.0f64, |a, e| a.max(e.0.abs()));
    let data = FitData {
        load: exact
            .iter()
            .map(|e| e.0 + 0.01 * top * rng.sample())
            .collect(),
        contact_size: sizes,
        indentation: None,
    };
    let r = fit(Indenter::Sphere, 1e-3, &data, &FitOptions::default()).unwrap();
    assert_eq!(
        r.undetermined,
        vec!["shear_modulus", "work_of_adhesion", "surface_tension"]
    );
    for name in &r.undetermined {
        assert!(r
            .warnings
            .iter()
            .any(|w| w.starts_with(&format!("{name} is not determined by these data"))));
        let e = r.parameters.iter().find(|e| e.name == *name).unwrap();
        assert!(e.standard_error > e.value);
    }
    assert_eq!(r.strong_correlations.len(), 3);
    for (a, b, rho) in &r.strong_correlations {
        assert!(rho.abs() > 0.99);
        assert!(r
            .warnings
            .iter()
            .any(|w| w.starts_with(&format!("{a} and {b} are strongly correlated"))));
    }
    // in the report (the JSON)
    let doc = elastocap::report::FitReport::new(Indenter::Sphere, 1e-3, 5, false, &r);
    assert_eq!(doc.undetermined_parameters, r.undetermined);
    assert_eq!(
        doc.strong_correlations[0].parameters,
        ["shear_modulus", "work_of_adhesion"]
    );
    // error bars ten times too small: χ²/dof ~ 100, p ~ 0, a warning
    let (_, data, sigma, _) = sphere_data(9, false);
    let small: Vec<f64> = sigma.iter().map(|s| 0.1 * s).collect();
    let r = fit_with(
        Indenter::Sphere,
        1e-3,
        &data,
        &Uncertainty {
            errors: bars(&small),
            ..Uncertainty::default()
        },
        &FitOptions {
            surface_tension: Some(0.05),
            step: None,
            layer: None,
        },
    )
    .unwrap();
    assert!(r.chi2_p_value.unwrap() < 1e-10);
    assert!(
        r.warnings
            .iter()
            .any(|w| w.contains("the scatter exceeds the error bars")),
        "{:?}",
        r.warnings
    );
    // ... and ten times too large
    let large: Vec<f64> = sigma.iter().map(|s| 10.0 * s).collect();
    let r = fit_with(
        Indenter::Sphere,
        1e-3,
        &data,
        &Uncertainty {
            errors: bars(&large),
            ..Uncertainty::default()
        },
        &FitOptions {
            surface_tension: Some(0.05),
            step: None,
            layer: None,
        },
    )
    .unwrap();
    assert!(r.chi2_p_value.unwrap() > 0.999);
    assert!(r
        .warnings
        .iter()
        .any(|w| w.contains("much smaller than the error bars")));
}
