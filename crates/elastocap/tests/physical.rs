//! The physical-units layer (`elastocap::physical`): validation, the mapping of E and ν, ω and
//! θ, contacts at a size and at a load (all branches with their stability), the load curve,
//! the liquid asymptote, and the pull-off force: JKR at small ω under load and displacement
//! control, the liquid limits at large ω, and its accuracy against a finer discretisation.

use elastocap::physical::*;
use elastocap::solve::Response;
use elastocap::{solve, Condition, Cylinder, Error, Problem, SolverOptions, Sphere};
use std::f64::consts::PI;

fn material() -> Material {
    Material::new(1e-3, 1e4, 0.05, 0.002).unwrap()
}

fn invalid_name(e: Error) -> &'static str {
    match e {
        Error::InvalidParameter { name, .. } => name,
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
}

#[test]
fn validation_names_the_parameter_and_range() {
    assert!(invalid_name(Material::new(-1.0, 1.0, 1.0, 1.0).unwrap_err()).starts_with("R "));
    assert!(invalid_name(Material::new(1.0, f64::NAN, 1.0, 1.0).unwrap_err()).starts_with("mu"));
    assert!(invalid_name(Material::new(1.0, 1.0, 0.0, 1.0).unwrap_err()).starts_with("gamma"));
    assert!(
        invalid_name(Material::new(1.0, 1.0, 1.0, f64::INFINITY).unwrap_err()).starts_with("W")
    );
    let e = Material::new(1.0, 1.0, 1.0, 2.5).unwrap_err();
    assert!(e.to_string().contains("at most 2 gamma"), "{e}");
    assert!(Material::new(1.0, 1.0, 1.0, 2.0).is_ok()); // θ = 0
    let e = Material::from_youngs_modulus(1.0, 3.0, 0.6, 1.0, 1.0).unwrap_err();
    assert!(invalid_name(e).starts_with("nu"));
    let e = contact_at_size(Indenter::Sphere, &material(), 1e3, &Options::default()).unwrap_err();
    assert!(e.to_string().contains("contact size") && e.to_string().contains("[1e-6, 1e6]"));
    let e = pull_off(
        Indenter::Cylinder,
        &material(),
        Control::Displacement,
        &Options::default(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("reference length"), "{e}");
    let sphere_l = Options {
        reference_length: Some(1.0),
        ..Options::default()
    };
    assert!(contact_at_size(Indenter::Sphere, &material(), 1e-4, &sphere_l).is_err());
}

#[test]
fn youngs_modulus_maps_through_the_plane_strain_modulus() {
    // ν = 1/2: μ = E/3 exactly; otherwise E*/4 = E/(4(1 − ν²))
    let m = Material::from_youngs_modulus(1.0, 3e4, 0.5, 0.1, 0.01).unwrap();
    assert!((m.shear_modulus - 1e4).abs() < 1e-9);
    let mu = effective_shear_modulus(1e4, 0.3).unwrap();
    assert!((mu - 1e4 / (4.0 * 0.91)).abs() < 1e-9);
}

#[test]
fn omega_theta_and_dimensionless_numbers() {
    let m = material();
    for ind in [Indenter::Sphere, Indenter::Cylinder] {
        let w = omega(ind, &m);
        let l_star = m.reference_size(ind);
        // S = (π/2) ω ℓ_*/ℓ and A = c ω^{-1/2} ℓ_*/ℓ
        assert!((m.tension_number(l_star) - 0.5 * PI * w).abs() < 1e-12 * w);
        let a = m.adhesion_number(l_star);
        assert!((a - ind.adhesion_coefficient() / w.sqrt()).abs() < 1e-12 * a);
    }
    let (mu, r, g, w): (f64, f64, f64, f64) = (1e4, 1e-3, 0.05, 0.002);
    let direct = g * (mu * r).powf(-2.0 / 3.0) * (9.0 * PI * w / 4.0).powf(-1.0 / 3.0);
    assert!((omega(Indenter::Sphere, &material()) - direct).abs() < 1e-12 * direct);
    let theta = wetting_angle(&m);
    assert!((g * (1.0 + theta.cos()) - w).abs() < 1e-15);
    assert_eq!(regime(1e-3, 10.0), Regime::Jkr);
    assert_eq!(regime(1e-3, 0.1), Regime::Hertz);
    assert_eq!(regime(1.0, 1.0), Regime::Crossover);
    assert_eq!(regime(50.0, 1.0), Regime::Liquid);
    assert!(m.small_slope_warning().is_none());
    let sticky = Material::new(1e-3, 1e4, 0.05, 0.02).unwrap();
    assert!(sticky.small_slope_warning().unwrap().contains("not small"));
}

#[test]
fn contact_at_size_matches_the_dimensionless_solver() {
    let m = material();
    let l = 6e-5;
    for ind in [Indenter::Sphere, Indenter::Cylinder] {
        let c = contact_at_size(ind, &m, l, &Options::default()).unwrap();
        let (s, a) = (m.tension_number(l), m.adhesion_number(l));
        let sol = match ind {
            Indenter::Sphere => {
                let p = Problem::sphere(s, Condition::Adhesion(a)).unwrap();
                let sol = solve(&p, &SolverOptions::for_geometry(&Sphere)).unwrap();
                (sol.load, sol.indentation())
            }
            Indenter::Cylinder => {
                let p = Problem::cylinder(s, Condition::Adhesion(a)).unwrap();
                let sol = solve(&p, &SolverOptions::default()).unwrap();
                (sol.load, sol.indentation())
            }
        };
        // with the step given the family is the solver's, bit for bit
        let step = elastocap::universal::solver_options(ind).grid.step;
        let solved = Options {
            step: Some(step),
            ..Options::default()
        };
        let d = contact_at_size(ind, &m, l, &solved).unwrap();
        assert_eq!(d.load_number, sol.0);
        assert!((d.load - sol.0 * m.load_scale(ind, l)).abs() <= 1e-15 * d.load.abs());
        assert!((d.indentation - sol.1 * l * l / m.radius).abs() <= 1e-15 * d.indentation.abs());
        // by default it is the precomputed table of the same solver (src/universal), within its
        // interpolation error (~1e-14 relative here)
        assert!((c.load_number - sol.0).abs() <= 1e-13 * sol.0.abs());
        assert!((c.indentation_number - sol.1).abs() <= 1e-13 * sol.1.abs());
        assert!(c.load_error < 1e-9 * c.load.abs());
        assert!(d.load_error < 1e-9 * d.load.abs());
        // the slope agrees with a wider difference
        let f = |x: f64| {
            contact_at_size(ind, &m, x, &Options::default())
                .unwrap()
                .load
        };
        let wide = (f(l * 1.001) - f(l / 1.001)) / (l * 1.001 - l / 1.001);
        assert!(
            (c.load_slope - wide).abs() < 1e-5 * wide.abs(),
            "{} {wide}",
            c.load_slope
        );
    }
}

#[test]
fn contact_at_load_finds_both_branches_and_their_stability() {
    let m = material();
    let o = Options::default();
    let ind = Indenter::Cylinder;
    let p = pull_off(ind, &m, Control::Load, &o).unwrap();
    // above the pull-off force and tensile: two contacts, the larger stable
    let load = 0.5 * p.force;
    let r = contact_at_load(ind, &m, load, &o).unwrap();
    assert_eq!(r.branches.len(), 2, "{r:?}");
    let (small, large) = (&r.branches[0], &r.branches[1]);
    assert!(small.contact_size < p.contact_size && p.contact_size < large.contact_size);
    assert!(!small.stable_load_control && large.stable_load_control);
    assert_eq!(r.selected, Some(1));
    for b in &r.branches {
        assert!((b.load - load).abs() < 1e-10 * load.abs(), "{}", b.load);
        // the round trip through the size
        let c = contact_at_size(ind, &m, b.contact_size, &o).unwrap();
        assert!((c.load - load).abs() < 1e-10 * load.abs());
    }
    // compressive: one stable contact; below the pull-off force: none
    let r = contact_at_load(ind, &m, -3.0 * p.force, &o).unwrap();
    assert_eq!(r.branches.len(), 1);
    assert!(r.branches[0].stable_load_control);
    let e = contact_at_load(ind, &m, 1.01 * p.force, &o).unwrap_err();
    assert!(e.to_string().contains("below the pull-off force"), "{e}");
    // the sphere: stability under displacement control too (sphere: dδ/dℓ defined)
    let sp = contact_at_load(Indenter::Sphere, &m, 0.0, &o).unwrap();
    assert_eq!(sp.branches.len(), 1);
    let c = &sp.branches[0];
    assert!(c.load.abs() < 1e-12 * m.jkr_pull_off_force(Indenter::Sphere).abs());
    assert_eq!(c.stable_displacement_control, Some(true));
    assert!(c.stable_load_control);
}

/// Under displacement control the branch between the minimum of δ and the minimum of f is
/// stable although unstable under load control.
#[test]
fn load_curve_marks_the_branches() {
    let m = material();
    let o = Options {
        reference_length: Some(0.05),
        ..Options::default()
    };
    let ind = Indenter::Cylinder;
    let c = load_curve(
        ind,
        &m,
        &CurveOptions {
            points: 60,
            ..CurveOptions::default()
        },
        &o,
    )
    .unwrap();
    let pl = c.pull_off_load.unwrap();
    let pd = c.pull_off_displacement.unwrap();
    assert!(pd.contact_size < pl.contact_size);
    assert!(c
        .points
        .windows(2)
        .all(|w| w[0].contact_size < w[1].contact_size));
    let min = c
        .points
        .iter()
        .map(|p| p.load)
        .fold(f64::INFINITY, f64::min);
    assert_eq!(min, pl.force.min(min));
    assert!((min - pl.force).abs() < 1e-9 * pl.force.abs());
    let mut between = 0;
    for p in &c.points {
        assert_eq!(p.stable_load_control, p.contact_size >= pl.contact_size);
        let d = p.stable_displacement_control.unwrap();
        assert_eq!(d, p.contact_size >= pd.contact_size);
        if d && !p.stable_load_control {
            between += 1;
        }
        // the finite-difference slopes agree with the marks away from the turning points
        if (p.contact_size / pl.contact_size).ln().abs() > 0.05 {
            assert_eq!(p.load_slope > 0.0, p.stable_load_control);
        }
    }
    assert!(between > 0);
    // the curve spans the adhesive range: from near zero tension to compression
    assert!(c.points.first().unwrap().load < 0.0 && c.points.last().unwrap().load > 0.0);
}

/// The liquid asymptote agrees with the solver at S = 1e5 … 1e6 within its bound, and the bound
/// is not loose by more than a factor 10 at S = 1e6.
#[test]
fn liquid_asymptote_is_within_its_bound() {
    for s in [1e5, 1e6] {
        for (name, fp, fh) in [
            {
                let r =
                    Response::new(Sphere, s, &SolverOptions::for_geometry(&Sphere).grid).unwrap();
                ("sphere", r.nonadhesive_load(), r.load_per_adhesion())
            },
            {
                let r = Response::new(Cylinder, s, &SolverOptions::default().grid).unwrap();
                ("cylinder", r.nonadhesive_load(), r.load_per_adhesion())
            },
        ] {
            let ind = if name == "sphere" {
                Indenter::Sphere
            } else {
                Indenter::Cylinder
            };
            let (lp, lh, b) = liquid_load(ind, s);
            assert!(
                (fp - lp).abs() <= b,
                "{name} S={s}: {} > {b}",
                (fp - lp).abs()
            );
            assert!(
                (fh - lh).abs() <= b,
                "{name} S={s}: {} > {b}",
                (fh - lh).abs()
            );
            if s == 1e6 {
                assert!((fp - lp).abs() > 0.1 * b, "{name}: bound loose");
            }
        }
    }
}

/// The sphere's liquid constants: `F_p − (3/4)S → 1/2 − (3/4)∫_1^∞ M(T)/T dT = 2`, i.e.
/// `∫_1^∞ M(T)/T dT = −2`, with `M` the contact moment of the load functional.
#[test]
fn sphere_liquid_constant_from_the_contact_moment() {
    let h = 0.005;
    let mut sum = 0.0;
    let mut tau = -40.0;
    while tau <= 40.0 {
        let gap = f64::exp(tau);
        sum += h * elastocap::sphere::contact_moment(gap) / (1.0 + gap) * gap;
        tau += h;
    }
    assert!((sum + 2.0).abs() < 1e-6, "{sum}");
}

fn ratio(ind: Indenter, control: Control, w: f64, reference: Option<f64>) -> PullOff {
    pull_off_against_omega(ind, control, w, reference, None).unwrap()
}

/// JKR at small ω: sphere −(3/2)πWR (load) and −(5/6)πWR (displacement); cylinder
/// −3(πμW²R/4)^{1/3} (load); the deviation shrinks with ω (like S ln S).
#[test]
fn pull_off_reaches_jkr_at_small_omega() {
    let c6 = ratio(Indenter::Cylinder, Control::Load, 1e-6, None);
    let c4 = ratio(Indenter::Cylinder, Control::Load, 1e-4, None);
    assert!((c6.force / c6.jkr_force - 1.0).abs() < 1e-6);
    assert!((c4.force / c4.jkr_force - 1.0).abs() < 1e-4);
    assert!((c6.force / c6.jkr_force - 1.0).abs() < 0.05 * (c4.force / c4.jkr_force - 1.0).abs());
    // JKR ℓ_c³ = WR²/(2πμ), i.e. ℓ_c/ℓ_* = 32^{-1/3}
    let m = Material::new(1.0, 1.0, 1e-6, 1e-8).unwrap();
    assert!(omega(Indenter::Cylinder, &m) < 1e-3);
    let p = pull_off(Indenter::Cylinder, &m, Control::Load, &Options::default()).unwrap();
    let jkr_l = (m.work_of_adhesion / (2.0 * PI * m.shear_modulus)).cbrt();
    assert!((p.contact_size / jkr_l - 1.0).abs() < 5e-3);
    assert!((p.force / (-3.0 * (PI * 1e-16 / 4.0).cbrt()) - 1.0).abs() < 1e-3);
    let s6 = ratio(Indenter::Sphere, Control::Load, 1e-6, None);
    assert!(
        (s6.force / s6.jkr_force - 1.0).abs() < 1e-5,
        "{}",
        s6.force / s6.jkr_force
    );
    assert!(s6.force_error < 1e-8 * s6.force.abs());
    let d6 = ratio(Indenter::Sphere, Control::Displacement, 1e-6, None);
    // (5/6)/(3/2) = 5/9
    assert!(
        (d6.force / d6.jkr_force - 5.0 / 9.0).abs() < 1e-5,
        "{}",
        d6.force / d6.jkr_force
    );
    assert!(d6.force_error < 1e-8 * d6.force.abs());
}

/// The cylinder under displacement control with a reference point at distance L: JKR
/// `δ_L = (ℓ²/R)[1/4 + (F/2) ln(2L/ℓ)]` (Hertz plus flat punch in the library's gauge) with
/// `F = 1 − (8WR²/(πμℓ³))^{1/2}`, minimised over ℓ independently here.
#[test]
fn cylinder_displacement_control_reaches_jkr() {
    let w = 1e-6;
    let ratio_l = 100.0;
    let p = ratio(Indenter::Cylinder, Control::Displacement, w, Some(ratio_l));
    // the canonical material of pull_off_against_omega
    let gamma = 0.1 * w.powf(1.5);
    let l_star = gamma / w;
    let wa = l_star.powi(3) * PI / 16.0;
    let (r, mu, big_l) = (1.0, 1.0, ratio_l * l_star);
    let q = (8.0 * wa * r * r / (PI * mu)).sqrt();
    let load = |l: f64| 1.0 - q * l.powf(-1.5);
    let delta = |l: f64| l * l / r * (0.25 + 0.5 * load(l) * (2.0 * big_l / l).ln());
    // golden section on the JKR δ
    let (mut a, mut b) = (0.05 * l_star, 0.6 * l_star);
    for _ in 0..200 {
        let c = b - 0.618_033_988_749_895 * (b - a);
        let d = a + 0.618_033_988_749_895 * (b - a);
        if delta(c) < delta(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let l_d = 0.5 * (a + b);
    let f_jkr = PI * mu * l_d * l_d / r * load(l_d);
    assert!(
        (p.contact_size / l_d - 1.0).abs() < 1e-4,
        "{} {l_d}",
        p.contact_size
    );
    assert!((p.force / f_jkr - 1.0).abs() < 1e-5, "{} {f_jkr}", p.force);
}

/// Large ω (soft, liquid-like): the sphere's pull-off tends to −πWR at ℓ_c → (R/2)(2W/γ)^{1/2}
/// (beyond S = 1e6 through the liquid asymptote), the cylinder's to −2(2γW)^{1/2} at a contact
/// size that vanishes like exp(−S/(2A)).
#[test]
fn pull_off_reaches_the_liquid_limits_at_large_omega() {
    for (w, tol, liquid) in [(1e3, 1e-5, false), (1e4, 1e-6, true)] {
        let p = ratio(Indenter::Sphere, Control::Load, w, None);
        let gamma = 0.1 * w.powf(1.5);
        let wa = (gamma / w).powi(3) * 4.0 / (9.0 * PI);
        let m = Material::new(1.0, 1.0, gamma, wa).unwrap();
        let f_liq = m.liquid_pull_off_force(Indenter::Sphere);
        assert!(
            (p.force / f_liq - 1.0).abs() < tol,
            "omega {w}: {}",
            p.force / f_liq
        );
        assert_eq!(p.liquid_asymptote, liquid);
        let l_liq = 0.5 * m.adhesion_length();
        assert!((p.contact_size / l_liq - 1.0).abs() < 1e-2);
        assert!(p.force_error < 1e-8 * p.force.abs());
    }
    // the cylinder: interior minimum at ω = 1, the liquid limit at ω = 10
    let c1 = ratio(Indenter::Cylinder, Control::Load, 1.0, None);
    assert!(!c1.liquid_asymptote);
    let c = ratio(Indenter::Cylinder, Control::Load, 10.0, None);
    assert!(c.liquid_asymptote);
    let gamma = 0.1 * 10f64.powf(1.5);
    let wa = (gamma / 10.0).powi(3) * PI / 16.0;
    let f_liq = -2.0 * (2.0 * gamma * wa).sqrt();
    assert!((c.force / f_liq - 1.0).abs() < 1e-12);
    assert!(c.force <= f_liq * (1.0 - 4.0 * f64::EPSILON));
    assert!(c.tension_number > 1e15);
    // displacement control of the sphere approaches the same limit slowly (the indentation is
    // dominated by the logarithmic membrane field); beyond S = 1e6 it is an error naming it
    let d = ratio(Indenter::Sphere, Control::Displacement, 100.0, None);
    let r = d.force / d.jkr_force.abs() / (-2.0 / 3.0);
    assert!(r > 0.97 && r < 1.0, "{r}");
    let e = pull_off_against_omega(Indenter::Sphere, Control::Displacement, 1e4, None, None)
        .unwrap_err();
    assert!(e.to_string().contains("S > 1e6"), "{e}");
}

/// The pull-off agrees with a finer discretisation within its error estimate, and the estimate
/// is below 1e-8 relative.
#[test]
fn pull_off_accuracy_against_a_finer_grid() {
    let m = material();
    for (ind, control, reference, fine_step) in [
        (Indenter::Cylinder, Control::Load, None, 0.2),
        (Indenter::Cylinder, Control::Displacement, Some(0.05), 0.2),
        (Indenter::Sphere, Control::Load, None, 0.15),
        (Indenter::Sphere, Control::Displacement, None, 0.15),
    ] {
        let o = Options {
            reference_length: reference,
            ..Options::default()
        };
        let p = pull_off(ind, &m, control, &o).unwrap();
        let q = pull_off(
            ind,
            &m,
            control,
            &Options {
                step: Some(fine_step),
                ..o
            },
        )
        .unwrap();
        let diff = (p.force - q.force).abs();
        assert!(
            diff <= p.force_error,
            "{} {}: |{} - {}| = {diff:e} > {:e}",
            ind.name(),
            control.name(),
            p.force,
            q.force,
            p.force_error
        );
        assert!(p.force_error < 1e-8 * p.force.abs());
        let name = format!("{} {}", ind.name(), control.name());
        assert!(
            (p.contact_size - q.contact_size).abs() <= p.contact_size_error,
            "{name}: l {} vs {} (error {:e})",
            p.contact_size,
            q.contact_size,
            p.contact_size_error
        );
        // the indentation at pull-off, with its estimate (issue 11)
        let (d, e, dq) = (
            p.indentation.unwrap(),
            p.indentation_error.unwrap(),
            q.indentation.unwrap(),
        );
        assert!(
            (d - dq).abs() <= e && e < 1e-9 * d.abs(),
            "{name}: delta {d} vs {dq} (error {e:e})"
        );
    }
}

/// Inputs that are valid one by one but whose derived scales the solver cannot cover are
/// reported in terms of the inputs the user gave (not of S, A or l), before any computation.
#[test]
fn derived_quantities_are_reported_by_the_inputs() {
    let opts = Options::default();
    let message = |r: elastocap::Result<()>| r.unwrap_err().to_string();
    // a material far too stiff for elastocapillarity: A > 1e9 everywhere
    let stiff = Material::new(1e-3, 1e300, 0.03, 1e-3).unwrap();
    let e = message(contact_at_load(Indenter::Sphere, &stiff, 0.0, &opts).map(|_| ()));
    assert!(e.contains("mu = 1e300 Pa") && e.contains("JKR"), "{e}");
    assert!(!e.contains("A (adhesion number)"), "{e}");
    // a radius below the smallest contact the solver covers
    let tiny = Material::new(1e-300, 1e3, 0.03, 1e-3).unwrap();
    let e = message(pull_off(Indenter::Sphere, &tiny, Control::Load, &opts).map(|_| ()));
    assert!(e.contains("R = 1e-300 m") && e.contains("l << R"), "{e}");
    // an elastocapillary length that overflows
    let extreme = Material::new(1.0, 1e-300, 1e300, 1e300).unwrap();
    let e = message(contact_at_load(Indenter::Cylinder, &extreme, 0.0, &opts).map(|_| ()));
    assert!(e.contains("gamma = 1e300 N/m") && !e.contains("NaN"), "{e}");
    // omega beyond its range names omega
    let e = message(
        pull_off_against_omega(Indenter::Sphere, Control::Load, 1e300, None, None).map(|_| ()),
    );
    assert!(e.contains("omega (elastocapillary number) = 1e300"), "{e}");
    assert!(!e.contains("gamma"), "{e}");
}

/// A fit of data whose contact sizes are in µm instead of m names the data point and the units.
#[test]
fn fit_with_wrong_units_names_the_data() {
    use elastocap::fit::{fit, FitData, FitOptions};
    let data = FitData {
        load: vec![1e-6, 2e-6, 3e-6, 4e-6, 5e-6],
        contact_size: vec![10.0, 12.0, 14.0, 16.0, 18.0],
        indentation: None,
    };
    let options = FitOptions {
        surface_tension: Some(0.03),
        step: None,
        layer: None,
    };
    let e = fit(Indenter::Sphere, 1e-5, &data, &options)
        .unwrap_err()
        .to_string();
    assert!(e.contains("check the units of the data"), "{e}");
    assert!(e.contains("contact_size = "), "{e}");
}

/// Where the load is given, ℓ is computed and carries an error estimate: a finer grid's ℓ lies
/// within the two estimates, for both geometries and loads on both branches; where ℓ is given
/// its error is zero.
#[test]
fn contact_size_error_bounds_a_finer_grid() {
    let m = Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap();
    for ind in [Indenter::Sphere, Indenter::Cylinder] {
        let fine = Options {
            step: Some(
                0.5 * Options::default()
                    .step
                    .unwrap_or(if ind == Indenter::Sphere { 0.2 } else { 0.3 }),
            ),
            reference_length: None,
            layer: None,
        };
        let p = pull_off(ind, &m, Control::Load, &Options::default()).unwrap();
        for load in [0.0, 0.5 * p.force] {
            let a = contact_at_load(ind, &m, load, &Options::default()).unwrap();
            let b = contact_at_load(ind, &m, load, &fine).unwrap();
            assert_eq!(a.branches.len(), b.branches.len());
            for (x, y) in a.branches.iter().zip(&b.branches) {
                let d = (x.contact_size - y.contact_size).abs();
                assert!(x.contact_size_error > 0.0);
                assert!(
                    d <= x.contact_size_error + y.contact_size_error,
                    "{ind:?} P = {load:e}: |dl| = {d:e} > {:e} + {:e}",
                    x.contact_size_error,
                    y.contact_size_error
                );
                assert!(x.contact_size_error < 1e-8 * x.contact_size, "{x:?}");
            }
        }
        let c = contact_at_size(ind, &m, 2e-4, &Options::default()).unwrap();
        assert_eq!(c.contact_size_error, 0.0);
    }
}
