//! The least-squares fit (`elastocap::fit`): the interpolation table against the solver, and
//! synthetic data generated from known parameters with noise, which the fit must recover within
//! its reported standard errors.

use elastocap::fit::{fit, model_curve, FitData, FitOptions, ResponseTable};
use elastocap::physical::{contact_at_size, Indenter, Material, Options};
use elastocap::solve::Response;
use elastocap::{Cylinder, SolverOptions, Sphere};

/// A deterministic normal generator (64-bit LCG + Box–Muller).
struct Normal(u64);

impl Normal {
    fn uniform(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((self.0 >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn sample(&mut self) -> f64 {
        let (a, b) = (self.uniform(), self.uniform());
        (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
    }
}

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
