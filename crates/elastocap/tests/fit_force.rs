//! The force–indentation fit (`elastocap::fit_force`, issue 14 item 2): recovery of noise-free
//! synthetic data (from the table and from the full solver), coverage of the standard errors
//! over seeded noisy curves, the side-by-side Hertz fit against an independent fit, the γ → 0
//! limit, unidentifiable set-ups and bad data.

use elastocap::fit::ResponseTable;
use elastocap::fit_force::{
    fit_force, fit_force_in, model_force, read_force_data, CurveSegment, FitForceOptions,
    ForceColumns, ForceData, ForceParameters,
};
use elastocap::physical::{force_curve, ForceCurveOptions, Indenter, Material, Options};

#[path = "support/normal.rs"]
mod normal;
use normal::Normal;

const RADIUS: f64 = 10e-6;

/// A soft gel in the elastocapillary crossover: `S = πγ/(2μℓ) ≈ 2` at the largest contact.
fn gel() -> ForceParameters {
    ForceParameters {
        shear_modulus: 1e4,
        surface_tension: 0.04,
        work_of_adhesion: 2e-3,
        contact_point: 0.2e-6,
    }
}

fn table() -> ResponseTable {
    ResponseTable::new(Indenter::Sphere, true, None)
}

/// Retract indentations (measured, with the contact point) from 1 µm + δ₀ down below the
/// pull-off.
fn retract_grid(n: usize, d0: f64) -> Vec<f64> {
    (0..n)
        .map(|i| d0 + 1e-6 - 1.6e-6 * i as f64 / (n - 1) as f64)
        .collect()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// (a) Noise-free data from the model itself (the table) are recovered to the optimiser's
/// tolerance, and noise-free data from the full solver (`force_curve`) to the table's accuracy.
#[test]
fn noise_free_curves_are_recovered() {
    let mut t = table();
    let truth = gel();
    let ind = retract_grid(80, truth.contact_point);
    let force = model_force(&mut t, RADIUS, &truth, CurveSegment::Retract, &ind).unwrap();
    let off = force.iter().filter(|&&f| f == 0.0).count();
    assert!(off > 3 && off < 40, "{off} points beyond the pull-off");
    let data = ForceData {
        indentation: ind.clone(),
        force,
        lines: None,
    };
    let options = FitForceOptions {
        segment: CurveSegment::Retract,
        ..Default::default()
    };
    let r = fit_force_in(&mut t, RADIUS, &data, &options).unwrap();
    let e = &r.elastocapillary;
    let v = e.values;
    println!("table data: {v:?}, rms {:.2e}", e.rms);
    assert!(rel(v.shear_modulus, truth.shear_modulus) < 1e-7);
    assert!(rel(v.surface_tension, truth.surface_tension) < 1e-7);
    assert!(rel(v.work_of_adhesion, truth.work_of_adhesion) < 1e-7);
    assert!((v.contact_point - truth.contact_point).abs() < 1e-7 * 1.6e-6);
    // the solver's curve (no table): stable displacement-control points, δ ≥ pull-off
    let m = Material::new(
        RADIUS,
        truth.shear_modulus,
        truth.surface_tension,
        truth.work_of_adhesion,
    )
    .unwrap();
    let c = force_curve(
        Indenter::Sphere,
        &m,
        &ForceCurveOptions {
            indentation_min: -0.2e-6,
            indentation_max: 1e-6,
            points: 61,
        },
        &Options::default(),
    )
    .unwrap();
    let pts: Vec<_> = c
        .points
        .iter()
        .filter(|p| p.stable_displacement_control)
        .collect();
    assert!(pts.len() > 50);
    let worst = pts
        .iter()
        .map(|p| p.force_error / p.force.abs().max(1e-12))
        .fold(0.0, f64::max);
    let data = ForceData {
        indentation: pts
            .iter()
            .map(|p| p.indentation + truth.contact_point)
            .collect(),
        force: pts.iter().map(|p| p.force).collect(),
        lines: None,
    };
    let r = fit_force_in(&mut t, RADIUS, &data, &options).unwrap();
    let v = r.elastocapillary.values;
    let dev = [
        rel(v.shear_modulus, truth.shear_modulus),
        rel(v.surface_tension, truth.surface_tension),
        rel(v.work_of_adhesion, truth.work_of_adhesion),
        (v.contact_point - truth.contact_point).abs() / 1.2e-6,
    ];
    println!(
        "solver data: deviations {dev:?}, largest relative force_error of the data \
         {worst:.1e}, rms {:.2e} N",
        r.elastocapillary.rms
    );
    for d in dev {
        assert!(d < 1e-9, "{dev:?}");
    }
}

struct Coverage {
    worst_gradient: f64,
    within2: [usize; 4],
    fits: usize,
    failures: usize,
}

/// The coverage run: `n` seeded curves of 100 points, absolute noise 1 % of the largest force.
fn coverage(n: usize, seed: u64) -> Coverage {
    let mut t = table();
    let truth = gel();
    // in contact down to 0.2 µm below the contact point, above the pull-off (δ_c ≈ −0.27 µm)
    let ind: Vec<f64> = (0..100)
        .map(|i| truth.contact_point + 1e-6 - 1.2e-6 * i as f64 / 99.0)
        .collect();
    let clean = model_force(&mut t, RADIUS, &truth, CurveSegment::Retract, &ind).unwrap();
    let sigma = 0.01 * clean.iter().fold(0.0f64, |a, f| a.max(f.abs()));
    let options = FitForceOptions {
        segment: CurveSegment::Retract,
        ..Default::default()
    };
    let mut out = Coverage {
        worst_gradient: 0.0,
        within2: [0; 4],
        fits: 0,
        failures: 0,
    };
    let names = [
        "shear_modulus",
        "surface_tension",
        "work_of_adhesion",
        "contact_point",
    ];
    let true_values = [
        truth.shear_modulus,
        truth.surface_tension,
        truth.work_of_adhesion,
        truth.contact_point,
    ];
    for k in 0..n {
        let mut g = Normal(seed + 7919 * k as u64);
        let data = ForceData {
            indentation: ind.clone(),
            force: clean.iter().map(|f| f + sigma * g.sample()).collect(),
            lines: None,
        };
        match fit_force_in(&mut t, RADIUS, &data, &options) {
            Ok(r) => {
                out.fits += 1;
                out.worst_gradient = out.worst_gradient.max(r.elastocapillary.gradient_cosine);
                if std::env::var("FIT_FORCE_DEBUG").is_ok() {
                    let z: Vec<String> = names
                        .iter()
                        .enumerate()
                        .map(|(j, name)| {
                            let e = r.elastocapillary.estimate(name).unwrap();
                            format!("{:+.2}", (e.value - true_values[j]) / e.standard_error)
                        })
                        .collect();
                    println!("curve {k}: z {z:?} {:?}", r.elastocapillary.values);
                }
                for (j, name) in names.iter().enumerate() {
                    let e = r.elastocapillary.estimate(name).unwrap();
                    if (e.value - true_values[j]).abs() <= 2.0 * e.standard_error {
                        out.within2[j] += 1;
                    }
                }
            }
            Err(e) => {
                println!("curve {k}: {e}");
                out.failures += 1;
            }
        }
    }
    out
}

/// (b) Over 100 seeded noisy curves the true μ, γ, W and δ₀ lie within the reported 2σ in
/// 90–99 % of the fits, and every fit converges.
#[test]
fn coverage_of_the_standard_errors() {
    let start = std::time::Instant::now();
    let c = coverage(100, 2026);
    let pct: Vec<f64> = c
        .within2
        .iter()
        .map(|&w| 100.0 * w as f64 / c.fits as f64)
        .collect();
    println!(
        "coverage (2 sigma) of mu, gamma, W, delta0 over {} fits: {pct:?} % ({} failures, \
         {:.1} s; largest gradient cosine {:.1e})",
        c.fits,
        c.failures,
        start.elapsed().as_secs_f64(),
        c.worst_gradient
    );
    assert_eq!(c.failures, 0);
    assert!(c.worst_gradient <= elastocap::fit_force::GRADIENT_TOLERANCE);
    for p in pct {
        assert!((90.0..=99.0).contains(&p), "{p}");
    }
}

/// An independent Hertz fit: Gauss–Newton on `P = (16/3) μ R^{1/2} (δ − δ₀)₊^{3/2}` in
/// `(μ, δ₀)` from the linearisation of `P^{2/3}`, with the classical standard errors.
fn hertz_gauss_newton(ind: &[f64], force: &[f64]) -> ([f64; 2], [f64; 2]) {
    // linearisation over the loaded points
    let pts: Vec<(f64, f64)> = ind
        .iter()
        .zip(force)
        .filter(|(_, &p)| p > 0.1 * force.iter().cloned().fold(0.0, f64::max))
        .map(|(&d, &p)| (d, p.powf(2.0 / 3.0)))
        .collect();
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let k = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
        / pts.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
    let c = 16.0 / 3.0 * RADIUS.sqrt();
    let (mut mu, mut d0) = ((k.powf(1.5)) / c, mx - my / k);
    let mut jtj = [[0.0; 2]; 2];
    let mut ss = 0.0;
    for _ in 0..100 {
        let (mut a, mut b) = ([[0.0; 2]; 2], [0.0; 2]);
        ss = 0.0;
        for (&d, &p) in ind.iter().zip(force) {
            let x = (d - d0).max(0.0);
            let f = c * mu * x.powf(1.5);
            let j = [c * x.powf(1.5), -1.5 * c * mu * x.sqrt()];
            let r = p - f;
            ss += r * r;
            for u in 0..2 {
                b[u] += j[u] * r;
                for v in 0..2 {
                    a[u][v] += j[u] * j[v];
                }
            }
        }
        let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        let step = [
            (b[0] * a[1][1] - b[1] * a[0][1]) / det,
            (a[0][0] * b[1] - a[1][0] * b[0]) / det,
        ];
        mu += step[0];
        d0 += step[1];
        jtj = a;
        if step[0].abs() < 1e-15 * mu && step[1].abs() < 1e-18 {
            break;
        }
    }
    let s2 = ss / (ind.len() - 2) as f64;
    let det = jtj[0][0] * jtj[1][1] - jtj[0][1] * jtj[1][0];
    (
        [mu, d0],
        [(s2 * jtj[1][1] / det).sqrt(), (s2 * jtj[0][0] / det).sqrt()],
    )
}

/// Noisy Hertz data (an approach curve with 30 points before contact).
fn hertz_data(mu: f64, d0: f64) -> ForceData {
    let mut g = Normal(99);
    let ind: Vec<f64> = (0..120)
        .map(|i| -0.3e-6 + 1.3e-6 * i as f64 / 119.0)
        .collect();
    let force: Vec<f64> = ind
        .iter()
        .map(|&d| {
            16.0 / 3.0 * mu * RADIUS.sqrt() * (d - d0).max(0.0).powf(1.5) + 2e-11 * g.sample()
        })
        .collect();
    ForceData {
        indentation: ind,
        force,
        lines: None,
    }
}

/// (c) The side-by-side Hertz fit agrees with the independent Gauss–Newton fit, and (d) with
/// γ → 0 (fixed, W = 0) the elastocapillary fit approaches it, its deviation shrinking in
/// proportion to γ (the first correction is linear in S).
#[test]
fn hertz_fit_and_the_small_gamma_limit() {
    let (mu, d0) = (1e4, 0.05e-6);
    let data = hertz_data(mu, d0);
    let ([gm, gd], [gsm, gsd]) = hertz_gauss_newton(&data.indentation, &data.force);
    let mut t = table();
    let mut previous: Option<f64> = None;
    for gamma in [1e-4, 1e-5, 1e-6] {
        let r = fit_force_in(
            &mut t,
            RADIUS,
            &data,
            &FitForceOptions {
                surface_tension: Some(gamma),
                work_of_adhesion: Some(0.0),
                ..Default::default()
            },
        )
        .unwrap();
        let h = r.hertz.as_ref().unwrap();
        let hm = h.estimate("shear_modulus").unwrap();
        let hd = h.estimate("contact_point").unwrap();
        assert!(rel(hm.value, gm) < 1e-9, "{} {gm}", hm.value);
        assert!((hd.value - gd).abs() < 1e-9 * 1.3e-6, "{} {gd}", hd.value);
        assert!(rel(hm.standard_error, gsm) < 1e-6);
        assert!(rel(hd.standard_error, gsd) < 1e-6);
        assert!(r.jkr.is_none(), "JKR with W = 0 fixed is Hertz");
        let e = r.elastocapillary.values;
        let dev = rel(e.shear_modulus, hm.value);
        println!(
            "gamma {gamma:e}: mu {} vs Hertz {} ({dev:.2e})",
            e.shear_modulus, hm.value
        );
        assert!(
            e.shear_modulus < hm.value,
            "surface tension stiffens: a smaller mu"
        );
        if let Some(p) = previous {
            let ratio = p / dev;
            assert!((8.0..12.5).contains(&ratio), "deviation ratio {ratio}");
        }
        previous = Some(dev);
    }
    assert!(previous.unwrap() < 1e-3);
}

/// (e) Unidentifiable set-ups: γ free on a curve in the Hertz regime (S ≈ 1e-4) is not
/// returned with meaningless error bars: the result lists surface_tension as undetermined, with
/// a warning (fit.rs's convention), while μ stays determined.
#[test]
fn unidentifiable_surface_tension_is_reported() {
    let data = hertz_data(1e4, 0.05e-6);
    let r = fit_force(
        Indenter::Sphere,
        RADIUS,
        &data,
        &FitForceOptions {
            work_of_adhesion: Some(0.0),
            ..Default::default()
        },
    );
    // a result, with γ flagged (not an error: μ and δ₀ are still determined)
    let r = r.unwrap();
    let e = &r.elastocapillary;
    println!("{:?}\n{:?}", e.parameters, e.warnings);
    assert!(
        e.undetermined.contains(&"surface_tension"),
        "{:?}",
        e.parameters
    );
    assert!(e
        .warnings
        .iter()
        .any(|w| w.starts_with("surface_tension is not determined")));
    assert!(!e.undetermined.contains(&"shear_modulus"));
}

/// (e) μ and γ free on a liquid-like curve (S ≈ 1e3: the force is that of a liquid membrane,
/// nearly independent of μ): μ is reported as undetermined and the pair as strongly correlated.
#[test]
fn liquid_like_curve_does_not_determine_mu() {
    let mut t = table();
    let truth = ForceParameters {
        shear_modulus: 10.0,
        surface_tension: 0.04,
        work_of_adhesion: 0.0,
        contact_point: 0.0,
    };
    let ind: Vec<f64> = (0..60)
        .map(|i| -0.1e-6 + 1.1e-6 * i as f64 / 59.0)
        .collect();
    let clean = model_force(&mut t, RADIUS, &truth, CurveSegment::Approach, &ind).unwrap();
    let top = clean.iter().cloned().fold(0.0, f64::max);
    let mut g = Normal(5);
    let data = ForceData {
        indentation: ind,
        force: clean.iter().map(|f| f + 0.02 * top * g.sample()).collect(),
        lines: None,
    };
    let r = fit_force_in(
        &mut t,
        RADIUS,
        &data,
        &FitForceOptions {
            work_of_adhesion: Some(0.0),
            ..Default::default()
        },
    );
    let r = r.unwrap();
    let e = &r.elastocapillary;
    println!("{:?}\n{:?}", e.parameters, e.warnings);
    assert!(
        e.undetermined.contains(&"shear_modulus"),
        "{:?}",
        e.parameters
    );
    assert!(e
        .strong_correlations
        .iter()
        .any(|c| c.0 == "shear_modulus" && c.1 == "surface_tension" && c.2.abs() > 0.99));
    assert!(!e.undetermined.contains(&"surface_tension"));
}

fn read(text: &str, segment: CurveSegment) -> Result<ForceData, String> {
    read_force_data(text, "c.csv", &ForceColumns::default(), segment).map_err(|e| e.to_string())
}

/// (f) Bad data: clear errors, with line and column where they apply.
#[test]
fn bad_data_are_clear_errors() {
    let e = read("", CurveSegment::Approach).unwrap_err();
    assert!(e.contains("empty file"), "{e}");
    let e = read("# only a comment\n", CurveSegment::Approach).unwrap_err();
    assert!(e.contains("empty file"), "{e}");
    let e = read("indentation,force\n", CurveSegment::Approach).unwrap_err();
    assert!(e.contains("no data rows"), "{e}");
    let e = read(
        "indentation,force\n1e-7,1e-9\n2e-7,nan\n",
        CurveSegment::Approach,
    )
    .unwrap_err();
    assert!(e.contains("line 3, column force"), "{e}");
    let e = read("depth,load\n1e-7,1e-9\n", CurveSegment::Approach).unwrap_err();
    assert!(
        e.contains("line 1") && e.contains("missing column indentation, force"),
        "{e}"
    );
    // --columns by name and by number
    let text = "# t\nz,f_nN\n0,0\n10,1\n20,3\n30,6\n20,2\n";
    let cols = ForceColumns {
        indentation: "1".into(),
        force: "f_nN".into(),
        indentation_scale: 1e-9,
        force_scale: 1e-9,
    };
    let d = read_force_data(text, "c.csv", &cols, CurveSegment::Approach).unwrap();
    assert_eq!(d.indentation.len(), 4);
    assert!((d.force[3] - 6e-9).abs() < 1e-23);
    assert_eq!(d.lines.as_deref(), Some(&[3, 4, 5, 6][..]));
    let r = read_force_data(text, "c.csv", &cols, CurveSegment::Retract).unwrap();
    assert_eq!(r.indentation, vec![30.0 * 1e-9, 20.0 * 1e-9]);
    let bad = ForceColumns {
        indentation: "3".into(),
        ..cols.clone()
    };
    let e = read_force_data(text, "c.csv", &bad, CurveSegment::Approach)
        .unwrap_err()
        .to_string();
    assert!(e.contains("column 3 does not exist"), "{e}");
    // non-monotone indentation within a split segment
    let e = read(
        "indentation,force\n0,0\n2e-7,1e-9\n1e-7,2e-9\n3e-7,3e-9\n1e-7,1e-9\n",
        CurveSegment::Approach,
    )
    .unwrap_err();
    assert!(
        e.contains("line 4, column indentation") && e.contains("decreases"),
        "{e}"
    );
    // a segment flag matching no data: the split, and a segment column
    let e = read(
        "indentation,force\n0,0\n1e-7,1e-9\n2e-7,3e-9\n",
        CurveSegment::Retract,
    )
    .unwrap_err();
    assert!(
        e.contains("line 4, column indentation: no retract data") && e.contains("last row"),
        "{e}"
    );
    let e = read(
        "indentation,force,segment\n0,0,approach\n1e-7,1e-9,approach\n",
        CurveSegment::Retract,
    )
    .unwrap_err();
    assert!(
        e.contains("column segment") && e.contains("no row has segment retract"),
        "{e}"
    );
    let e = read(
        "indentation,force,segment\n0,0,approach\n1e-7,1e-9,pull\n",
        CurveSegment::Approach,
    )
    .unwrap_err();
    assert!(
        e.contains("line 3, column segment") && e.contains("'pull'"),
        "{e}"
    );
    // with a segment column, the order does not matter
    let d = read(
        "indentation,force,segment\n2e-7,3e-9,approach\n0,0,approach\n1e-7,1e-9,retract\n",
        CurveSegment::Approach,
    )
    .unwrap();
    assert_eq!(d.indentation, vec![2e-7, 0.0]);
    // the fit's checks: one point, a negative radius, the cylinder, NaN
    let one = ForceData {
        indentation: vec![1e-7],
        force: vec![1e-9],
        lines: Some(vec![2]),
    };
    let e = fit_force(Indenter::Sphere, RADIUS, &one, &FitForceOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("number of data points"), "{e}");
    let data = hertz_data(1e4, 0.0);
    let e = fit_force(Indenter::Sphere, -1e-6, &data, &FitForceOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("R (indenter radius, m)") && e.contains("> 0"),
        "{e}"
    );
    let e = fit_force(
        Indenter::Cylinder,
        RADIUS,
        &data,
        &FitForceOptions::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("sphere only"), "{e}");
    let mut nan = data.clone();
    nan.force[7] = f64::NAN;
    nan.lines = Some((10..130).collect());
    let e = fit_force(Indenter::Sphere, RADIUS, &nan, &FitForceOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("data point 8, line 17"), "{e}");
    let flat = ForceData {
        indentation: vec![1e-7, 2e-7, 3e-7, 4e-7, 5e-7, 6e-7],
        force: vec![-1e-9; 6],
        lines: None,
    };
    let e = fit_force(Indenter::Sphere, RADIUS, &flat, &FitForceOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("positive at some points"), "{e}");
}
