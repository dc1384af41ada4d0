//! The physical commands on an elastic layer (`physical::Options::layer`, docs/layers.md):
//! consistency with the dimensionless solver at `T = t/ℓ`, the thick-layer limit (the
//! half-space), the contacts at a load and their loads, the pull-off under both controls, and
//! bad input.

use elastocap::model::layer::Base;
use elastocap::physical::*;
use elastocap::{solve, Condition, Model, Problem, SolverOptions, Substrate};

/// A soft gel: R = 1 mm, μ = 1 kPa, γ = 20 mN/m, W = 2 mJ/m² (γ/μ = 20 µm).
fn gel() -> Material {
    Material::new(1e-3, 1e3, 0.02, 0.002).unwrap()
}

fn on_layer(thickness: f64, base: Base, poisson: f64) -> Options {
    Options {
        layer: Some(Layer {
            thickness,
            base,
            poisson,
        }),
        ..Options::default()
    }
}

#[test]
fn a_contact_on_a_layer_is_the_dimensionless_solution_at_t_over_l() {
    let m = gel();
    let l = 120e-6;
    // T = 0.42, and 0.0125 (where the compressible bonded layer's default step depends on T,
    // `cylinder_layer::thin_layer_step`: the family takes it at each ℓ)
    for (t, indenter, base, nu) in [
        (50e-6, Indenter::Cylinder, Base::Bonded, 0.5),
        (50e-6, Indenter::Cylinder, Base::Bonded, 0.3),
        (50e-6, Indenter::Cylinder, Base::Sliding, 0.3),
        (50e-6, Indenter::Sphere, Base::Bonded, 0.5),
        (50e-6, Indenter::Sphere, Base::Sliding, 0.3),
        (1.5e-6, Indenter::Cylinder, Base::Bonded, 0.3),
        (1.5e-6, Indenter::Cylinder, Base::Bonded, 0.45),
    ] {
        let c = contact_at_size(indenter, &m, l, &on_layer(t, base, nu)).unwrap();
        let model = Model {
            indenter,
            substrate: Substrate::layer(t / l, base, nu).unwrap(),
        };
        let sol = solve(
            &Problem::new(
                model,
                m.tension_number(l),
                Condition::Adhesion(m.adhesion_number(l)),
            )
            .unwrap(),
            &SolverOptions::for_geometry(&model),
        )
        .unwrap();
        assert_eq!(c.load_number, sol.load);
        assert_eq!(c.indentation_number, sol.indentation());
        assert_eq!(c.load, sol.load * m.load_scale(indenter, l));
        // the layer is measured from its undisturbed surface: displacement control is defined
        assert!(c.indentation_slope.is_some());
    }
}

#[test]
fn a_thick_layer_is_the_half_space() {
    let m = gel();
    let l = 100e-6;
    let half = contact_at_size(Indenter::Cylinder, &m, l, &Options::default()).unwrap();
    let d = |t: f64| {
        let c =
            contact_at_size(Indenter::Cylinder, &m, l, &on_layer(t, Base::Bonded, 0.5)).unwrap();
        (c.load / half.load - 1.0).abs()
    };
    let (d2, d3) = (d(1e2 * l), d(1e3 * l));
    // the thick-layer correction is O((l/t)²)
    assert!(d3 < 1e-5, "{d3:e}");
    assert!(d2 > 30.0 * d3, "{d2:e} vs {d3:e}");
}

#[test]
fn contacts_at_a_load_carry_it_and_a_thin_layer_is_stiffer() {
    let m = gel();
    let o = on_layer(50e-6, Base::Bonded, 0.5);
    let half = contact_at_load(Indenter::Cylinder, &m, 0.0, &Options::default()).unwrap();
    let sols = contact_at_load(Indenter::Cylinder, &m, 0.0, &o).unwrap();
    assert!(!sols.branches.is_empty());
    for c in &sols.branches {
        let again = contact_at_size(Indenter::Cylinder, &m, c.contact_size, &o).unwrap();
        assert!(
            again.load.abs() < 1e-9 * again.load_slope.abs() * c.contact_size,
            "load {} at l = {}",
            again.load,
            c.contact_size
        );
    }
    let stable = sols.stable().unwrap();
    let stable_half = half.stable().unwrap();
    // the layer resists more: a smaller contact at zero load
    assert!(stable.contact_size < 0.9 * stable_half.contact_size);
}

#[test]
fn pull_off_on_a_layer_under_both_controls() {
    let m = gel();
    let o = on_layer(50e-6, Base::Bonded, 0.5);
    let load = pull_off(Indenter::Cylinder, &m, Control::Load, &o).unwrap();
    let disp = pull_off(Indenter::Cylinder, &m, Control::Displacement, &o).unwrap();
    assert!(load.force < 0.0 && disp.force < 0.0);
    // displacement control pulls off later, at a smaller force and contact
    assert!(disp.force > load.force, "{} vs {}", disp.force, load.force);
    assert!(disp.contact_size < load.contact_size);
    for p in [&load, &disp] {
        assert!(p.force_error > 0.0 && p.force_error < 1e-6 * p.force.abs());
    }
    // the force is the minimum of the load curve under load control
    let c = |l: f64| contact_at_size(Indenter::Cylinder, &m, l, &o).unwrap().load;
    let l = load.contact_size;
    assert!(c(0.97 * l) > load.force && c(1.03 * l) > load.force);
    // a thin bonded layer is stiffer than the half-space: it pulls off at a larger force
    let half = pull_off(Indenter::Cylinder, &m, Control::Load, &Options::default()).unwrap();
    assert!(
        load.force < 1.2 * half.force,
        "{} vs {}",
        load.force,
        half.force
    );
}

#[test]
fn bad_layers_are_refused() {
    let m = gel();
    for t in [0.0, -1e-6, f64::NAN, f64::INFINITY] {
        let e = contact_at_size(
            Indenter::Cylinder,
            &m,
            1e-4,
            &on_layer(t, Base::Bonded, 0.5),
        )
        .unwrap_err();
        assert!(e.to_string().contains("t (layer thickness, m)"), "{e}");
    }
    let e = contact_at_size(
        Indenter::Cylinder,
        &m,
        1e-4,
        &on_layer(1e-4, Base::Bonded, 0.495),
    )
    .unwrap_err();
    assert!(e.to_string().contains("Poisson"), "{e}");
    let o = Options {
        reference_length: Some(1.0),
        ..on_layer(1e-4, Base::Bonded, 0.5)
    };
    let e = contact_at_size(Indenter::Cylinder, &m, 1e-4, &o).unwrap_err();
    assert!(e.to_string().contains("only without a layer"), "{e}");
    // a contact size that makes t/l leave [0.01, 1e4]
    let e = contact_at_size(
        Indenter::Cylinder,
        &m,
        1e-2,
        &on_layer(1e-5, Base::Bonded, 0.5),
    )
    .unwrap_err();
    assert!(e.to_string().contains("t/l in [0.01, 1e4]"), "{e}");
    // a layer far thinner than the elastocapillary length (S/T = πγ/(2μt) large)
    let e = contact_at_size(
        Indenter::Cylinder,
        &Material::new(1e-3, 1e2, 0.05, 0.002).unwrap(),
        1e-3,
        &on_layer(1e-6, Base::Bonded, 0.3),
    )
    .unwrap_err();
    assert!(e.to_string().contains("too thin"), "{e}");
}

/// The pull-off against ω on a layer (`pull_off_against_omega_on`, the `pulloff-sweep
/// --thickness-ratio` of the CLI) depends on the material only through ω and `t/ℓ_*`: the gel
/// (R = 1 mm, μ = 1 kPa) on a layer of `t = 0.5 ℓ_*` and the sweep's canonical material
/// (R = μ = 1) at the gel's ω give the same `f_c/f_JKR` and `ℓ_c/ℓ_*` within their estimates,
/// for both geometries and both bases; a pull-off beyond S = 1e6 on a layer is refused (the
/// liquid asymptote is the half-space's), and a bad ratio is named.
#[test]
fn pull_off_against_omega_on_a_layer_depends_on_omega_and_t_over_l_star_only() {
    let m = gel();
    for (indenter, base) in [
        (Indenter::Cylinder, Base::Bonded),
        (Indenter::Cylinder, Base::Sliding),
        (Indenter::Sphere, Base::Bonded),
    ] {
        let l_star = m.reference_size(indenter);
        let ratio = 0.5;
        let o = on_layer(ratio * l_star, base, 0.5);
        let gel = pull_off(indenter, &m, Control::Load, &o).unwrap();
        let layer = ScaledLayer {
            thickness_ratio: ratio,
            base,
            poisson: 0.5,
        };
        let sweep =
            pull_off_against_omega_on(indenter, Control::Load, gel.omega, None, None, Some(layer))
                .unwrap();
        let (r_gel, r_sweep) = (
            gel.force / gel.jkr_force.abs(),
            sweep.force / sweep.jkr_force.abs(),
        );
        let allowed = (gel.force_error / gel.jkr_force.abs()
            + sweep.force_error / sweep.jkr_force.abs())
        .max(1e-14);
        assert!(
            (r_gel - r_sweep).abs() <= allowed,
            "{indenter:?} {base:?}: {r_gel} vs {r_sweep} (allowed {allowed:e})"
        );
        let sweep_l_star = 0.1 * gel.omega.sqrt();
        let (s_gel, s_sweep) = (gel.contact_size / l_star, sweep.contact_size / sweep_l_star);
        let allowed =
            gel.contact_size_error / l_star + sweep.contact_size_error / sweep_l_star + 1e-12;
        assert!(
            (s_gel - s_sweep).abs() <= allowed,
            "{indenter:?} {base:?}: contact {s_gel} vs {s_sweep} (allowed {allowed:e})"
        );
        // a thin layer changes the pull-off: not the half-space's number
        let half = pull_off_against_omega(indenter, Control::Load, gel.omega, None, None).unwrap();
        assert!((half.force / half.jkr_force.abs() - r_sweep).abs() > 1e3 * allowed);
    }
    // ω = 100: the cylinder's load-control pull-off lies beyond S = 1e6
    let layer = ScaledLayer {
        thickness_ratio: 1.0,
        base: Base::Bonded,
        poisson: 0.5,
    };
    let e = pull_off_against_omega_on(
        Indenter::Cylinder,
        Control::Load,
        100.0,
        None,
        None,
        Some(layer),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("not used on a layer"), "{e}");
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = pull_off_against_omega_on(
            Indenter::Cylinder,
            Control::Load,
            1.0,
            None,
            None,
            Some(ScaledLayer {
                thickness_ratio: bad,
                ..layer
            }),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("t/l_*"), "{e}");
    }
}

/// Two contacts that lie between two samples of the scan: just above the pull-off force the
/// unstable and the stable branch are ~1e-3 apart in `ln ℓ` around the pull-off size (the scan
/// steps 0.5), and only the refinement of the scan's minimum, sampled above the load, finds
/// them. At zero load the minimum is sampled below the load and is not refined: the roots are
/// the same, each bracketed by the samples (checked on the half-space's table, on a layer and
/// with a step given, where every value is a solve).
#[test]
fn contacts_hidden_between_two_samples_of_the_scan_are_found() {
    let m = gel();
    let stepped = Options {
        step: Some(0.3),
        ..Options::default()
    };
    for (indenter, o) in [
        (Indenter::Sphere, Options::default()),
        (Indenter::Sphere, on_layer(100e-6, Base::Bonded, 0.5)),
        (Indenter::Cylinder, on_layer(100e-6, Base::Sliding, 0.3)),
        (Indenter::Cylinder, stepped),
    ] {
        let p = pull_off(indenter, &m, Control::Load, &o).unwrap();
        let load = p.force * (1.0 - 1e-6);
        let sols = contact_at_load(indenter, &m, load, &o).unwrap();
        assert_eq!(sols.branches.len(), 2, "{indenter:?} {:?}", o.layer);
        let (small, large) = (&sols.branches[0], &sols.branches[1]);
        assert!(!small.stable_load_control && large.stable_load_control);
        assert!(small.contact_size < p.contact_size && large.contact_size > p.contact_size);
        // about (2e-6 f/(f'' ℓ²))^{1/2} ~ 1e-3 apart, both carrying the load
        let gap = (large.contact_size / small.contact_size).ln();
        assert!(gap > 1e-4 && gap < 1e-2, "{indenter:?}: gap {gap:e}");
        for c in [small, large] {
            assert!((c.load - load).abs() <= 1e-9 * load.abs(), "{c:?}");
        }
        // below the pull-off force: no contact, and the message says why
        let below = contact_at_load(indenter, &m, p.force * (1.0 + 1e-6), &o);
        assert!(below.is_err(), "{indenter:?}: {below:?}");
    }
}

/// The dimensionless solution at `(S, A)` on the layer `T = t/ℓ`, at the default step and on
/// the reference grid (finer and wider, [`SolverOptions::reference`]).
fn solved_at(
    indenter: Indenter,
    thickness: f64,
    base: Base,
    nu: f64,
    tension: f64,
    adhesion: f64,
) -> (elastocap::Solution<Model>, elastocap::Solution<Model>) {
    let model = Model {
        indenter,
        substrate: Substrate::layer(thickness, base, nu).unwrap(),
    };
    let problem = Problem::new(model, tension, Condition::Adhesion(adhesion)).unwrap();
    let options = SolverOptions::for_geometry(&model);
    (
        solve(&problem, &options).unwrap(),
        solve(&problem, &options.reference()).unwrap(),
    )
}

/// Issue 13: a load curve on a layer of at least [`CURVE_TABLE_MIN_POINTS`] contacts reads them
/// from interpolants of the family's own solves (`physical::family_table`). On four films (the
/// sphere on 50 µm bonded ν = 0.5, 200 µm sliding and 20 µm bonded ν = 0.3 gels, the cylinder
/// on 50 µm bonded ν = 0.3; 250 contacts each, enough for the table on every film's range),
/// at every 25th contact: the load number `F` and
/// the indentation number `δ̂` against a reference solved finer and wider at the same `ℓ`
/// ([`SolverOptions::reference`]) within the table's estimate, against the solve at the same
/// `ℓ` within a quarter of that solve's own estimate for the sphere (the interpolation adds
/// little: measured 0.025 on the README film) and within it for the cylinder (whose layered
/// values step with its grid, by about their discretisation error), and the table's estimates within a few times the solve's (median
/// ratio below 5; measured 2.0 for the loads on the README film, where the per-point estimates
/// scatter by 100× between neighbouring contacts and the table's carry their envelope).
#[test]
fn layered_curves_from_the_table_hold_their_estimates() {
    let m = gel();
    let curve = CurveOptions {
        points: 250,
        ..CurveOptions::default()
    };
    assert!(curve.points >= CURVE_TABLE_MIN_POINTS);
    for (indenter, t, base, nu) in [
        (Indenter::Sphere, 50e-6, Base::Bonded, 0.5),
        (Indenter::Sphere, 200e-6, Base::Sliding, 0.3),
        (Indenter::Sphere, 20e-6, Base::Bonded, 0.3),
        (Indenter::Cylinder, 50e-6, Base::Bonded, 0.3),
    ] {
        let options = on_layer(t, base, nu);
        let c = load_curve(indenter, &m, &curve, &options).unwrap();
        // the layered cylinder's grid steps with T: its values are smooth in ℓ only to about
        // their discretisation error, which the table's nodes carry
        let smooth = if indenter == Indenter::Sphere {
            0.25
        } else {
            1.0
        };
        let (mut worst, mut worst_solve, mut ratios) = (0.0f64, 0.0f64, Vec::new());
        for p in c.points.iter().step_by(25) {
            let l = p.contact_size;
            let (fine, reference) = solved_at(
                indenter,
                t / l,
                base,
                nu,
                p.tension_number,
                p.adhesion_number,
            );
            let unit = l * l / m.radius;
            let scale = m.load_scale(indenter, l);
            let (load_error, depth_error) = (p.load_error / scale, p.indentation_error / unit);
            let fine_depth_error = fine.evaluate_error(&fine.evaluate(0.0).unwrap()).height;
            for (value, estimate, reference, solved, solved_estimate, what) in [
                (
                    p.load_number,
                    load_error,
                    reference.load,
                    fine.load,
                    fine.error_estimate,
                    "F",
                ),
                (
                    p.indentation_number,
                    depth_error,
                    reference.indentation(),
                    fine.indentation(),
                    fine_depth_error,
                    "delta",
                ),
            ] {
                let at = format!("{indenter:?} t = {t:e} {base} nu {nu}, l = {l:e}: {what}");
                let r = (value - reference).abs() / estimate;
                worst = worst.max(r);
                assert!(
                    r <= 1.0,
                    "{at}: {value:e} against the reference {reference:e}, estimate {estimate:e}"
                );
                let s = (value - solved).abs() / solved_estimate;
                worst_solve = worst_solve.max(s);
                assert!(
                    s <= smooth,
                    "{at}: {value:e} against the solve {solved:e} ({s:.3} of its estimate \
                     {solved_estimate:e})"
                );
                ratios.push(estimate / solved_estimate);
            }
        }
        ratios.sort_by(f64::total_cmp);
        let median = ratios[ratios.len() / 2];
        eprintln!(
            "{indenter:?} t = {t:e} {base} nu {nu}: {} contacts, worst |table - reference|/estimate \
             {worst:.3}, |table - solve|/its estimate {worst_solve:.3}, median estimate ratio \
             table/solve {median:.2}",
            c.points.len()
        );
        assert!(median < 5.0, "median estimate ratio {median}");
        // the table, not a solve per contact (which would give the solves' values exactly)
        assert!(
            worst_solve > 0.0,
            "{indenter:?} t = {t:e}: the contacts were solved"
        );
    }
}

/// Issue 13: a force–indentation curve on a layer reads the contacts of a segment with at least
/// [`FORCE_CURVE_TABLE_MIN_TARGETS`] indentations from the family's interpolants. On the 50 µm
/// bonded gel film (sphere, 200 indentations from −2 to 20 µm) and the 50 µm bonded ν = 0.3
/// film (cylinder): at every tenth point, the force at the imposed indentation from a
/// reference solved finer and wider at the point's contact size, carried to the indentation by
/// the point's stiffness (`f_ref(ℓ_j) + k (δ_j − δ_ref(ℓ_j))`), within the point's
/// `force_error`; the same with the solver's default grid within a quarter of it.
#[test]
fn layered_force_curves_from_the_table_hold_their_estimates() {
    let m = gel();
    let curve = ForceCurveOptions {
        indentation_min: -2e-6,
        indentation_max: 20e-6,
        points: 200,
    };
    for (indenter, t, base, nu) in [
        (Indenter::Sphere, 50e-6, Base::Bonded, 0.5),
        (Indenter::Cylinder, 50e-6, Base::Bonded, 0.3),
    ] {
        // the progress counts the table's solves too (the bar moves while a segment's table
        // is built): done never falls and ends at the total, which exceeds the points by at
        // least one panel of the table (28 solves)
        let calls = std::sync::Mutex::new(Vec::new());
        let c = force_curve_threaded(indenter, &m, &curve, &on_layer(t, base, nu), 1, &|d, n| {
            calls.lock().unwrap().push((d, n))
        })
        .unwrap();
        assert!(c.points.len() > 100, "{}", c.points.len());
        let calls = calls.into_inner().unwrap();
        let &(last_done, last_total) = calls.last().unwrap();
        assert!(
            calls.windows(2).all(|w| w[1].0 >= w[0].0) && calls.iter().all(|&(d, n)| d <= n),
            "{indenter:?}: progress {calls:?}"
        );
        assert!(
            last_done == last_total && last_total >= c.points.len() + 28,
            "{indenter:?}: progress ends at {last_done} of {last_total}, {} points",
            c.points.len()
        );
        let (mut worst, mut worst_solve) = (0.0f64, 0.0f64);
        for p in c.points.iter().step_by(10) {
            let l = p.contact_size;
            let (fine, reference) = solved_at(
                indenter,
                t / l,
                base,
                nu,
                p.tension_number,
                p.adhesion_number,
            );
            let scale = m.load_scale(indenter, l);
            let unit = l * l / m.radius;
            let at_target = |sol: &elastocap::Solution<Model>| {
                sol.load * scale + p.stiffness * (p.indentation - sol.indentation() * unit)
            };
            let r = (p.force - at_target(&reference)).abs() / p.force_error;
            let s = (p.force - at_target(&fine)).abs() / p.force_error;
            let at = format!(
                "{indenter:?} t = {t:e} {base} nu {nu}, delta = {:e}",
                p.indentation
            );
            assert!(r <= 1.0, "{at}: {r:.3} of the estimate from the reference");
            assert!(s <= 0.25, "{at}: {s:.3} of the estimate from the solve");
            (worst, worst_solve) = (worst.max(r), worst_solve.max(s));
        }
        assert!(
            worst_solve > 0.0,
            "{indenter:?} t = {t:e}: the contacts were solved"
        );
        eprintln!(
            "{indenter:?} t = {t:e} {base} nu {nu}: {} points, worst |force - reference's|/estimate \
             {worst:.3}, against the solve {worst_solve:.3}",
            c.points.len()
        );
    }
}

/// The minimum near `t0 = ln ℓ` of `f` (load control) or of `δ` (displacement control) of the
/// family on a finer grid (`--step 0.15`), from a Chebyshev interpolant of 20 of its solves
/// over `t0 ± 0.2` (resolved to ~1e-20 there): its `ℓ`, force and indentation. The reference
/// of a pull-off's location and values that shares neither the solver's grid nor the pull-off
/// search's five-point derivatives (whose truncation moves the searched location by ~5e-11).
fn finer_minimum(
    indenter: Indenter,
    m: &Material,
    o: &Options,
    control: Control,
    t0: f64,
) -> (f64, f64, f64) {
    use std::f64::consts::PI;
    let finer = Options {
        step: Some(0.15),
        ..*o
    };
    let (n, w) = (20, 0.2);
    let contacts: Vec<Contact> = (0..n)
        .map(|i| {
            let x = (PI * (i as f64 + 0.5) / n as f64).cos();
            contact_at_size(indenter, m, (t0 + w * x).exp(), &finer).unwrap()
        })
        .collect();
    let series = |v: &dyn Fn(&Contact) -> f64| -> Vec<f64> {
        (0..n)
            .map(|k| {
                let s: f64 = (0..n)
                    .map(|i| v(&contacts[i]) * (PI * k as f64 * (i as f64 + 0.5) / n as f64).cos())
                    .sum();
                s * if k == 0 { 1.0 } else { 2.0 } / n as f64
            })
            .collect()
    };
    let derivative = |c: &[f64]| -> Vec<f64> {
        let mut d = vec![0.0; c.len() + 1];
        for k in (1..c.len()).rev() {
            d[k - 1] = d[k + 1] + 2.0 * k as f64 * c[k];
        }
        d[0] *= 0.5;
        d.truncate(c.len() - 1);
        d
    };
    let eval = |c: &[f64], x: f64| -> f64 {
        let (mut b1, mut b2) = (0.0, 0.0);
        for &ck in c.iter().skip(1).rev() {
            (b1, b2) = (2.0 * x * b1 - b2 + ck, b1);
        }
        x * b1 - b2 + c[0]
    };
    let load = series(&|c| c.load);
    let depth = series(&|c| c.indentation);
    let g = if control == Control::Load {
        &load
    } else {
        &depth
    };
    let (d1, d2) = (derivative(g), derivative(&derivative(g)));
    let mut x = 0.0;
    for _ in 0..60 {
        x -= eval(&d1, x) / eval(&d2, x);
    }
    assert!(
        x.abs() < 0.5,
        "the minimum lies outside the reference's interval: x = {x}"
    );
    ((t0 + w * x).exp(), eval(&load, x), eval(&depth, x))
}

/// The films of the pull-off tests: the README's (R = 1 mm, μ = 1 kPa, γ = 30 mN/m,
/// W = 1 mJ/m², 100 µm bonded incompressible) and the four of
/// [`layered_curves_from_the_table_hold_their_estimates`] ([`gel`]).
fn pull_off_films() -> [(Material, Indenter, f64, Base, f64); 5] {
    let readme = Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap();
    [
        (readme, Indenter::Sphere, 100e-6, Base::Bonded, 0.5),
        (gel(), Indenter::Sphere, 50e-6, Base::Bonded, 0.5),
        (gel(), Indenter::Sphere, 200e-6, Base::Sliding, 0.3),
        (gel(), Indenter::Sphere, 20e-6, Base::Bonded, 0.3),
        (gel(), Indenter::Cylinder, 50e-6, Base::Bonded, 0.3),
    ]
}

/// Issue 13: a layered load curve read from its table takes its pull-offs from the table's
/// interpolants too (`physical::pull_off::from_table`): the minimum of the fine grid's
/// interpolant, its location error from the coarse grid's. On the four films of
/// [`layered_curves_from_the_table_hold_their_estimates`] and the README's, under both
/// controls: the force, the contact size and the indentation within their estimates of the
/// finer grid's minimum ([`finer_minimum`]), the force within the sum of both estimates of
/// the searched pull-off ([`pull_off`]), and the estimates not far above the searched ones
/// (the contact size's at most 50×: measured ≤ 15×); and a range that leaves the load-controlled
/// pull-off out (`size_min` above it) gives the searched pull-off itself.
#[test]
fn layered_curve_pull_offs_from_the_table_hold_their_estimates() {
    let curve = CurveOptions {
        points: 200,
        ..CurveOptions::default()
    };
    for (m, indenter, t, base, nu) in pull_off_films() {
        let o = on_layer(t, base, nu);
        let c = load_curve(indenter, &m, &curve, &o).unwrap();
        let mut controls = vec![(Control::Load, c.pull_off_load.unwrap())];
        if indenter == Indenter::Sphere {
            controls.push((Control::Displacement, c.pull_off_displacement.unwrap()));
        }
        for (control, p) in controls {
            let at = format!("{indenter:?} t = {t:e} {base} nu {nu} {control:?}");
            let searched = pull_off(indenter, &m, control, &o).unwrap();
            assert_ne!(
                p, searched,
                "{at}: the pull-off was searched, not read from the table"
            );
            let (l, f, d) = finer_minimum(indenter, &m, &o, control, p.contact_size.ln());
            let (de, se) = (
                p.indentation_error.unwrap(),
                searched.indentation_error.unwrap(),
            );
            let ratios = [
                (p.force - f).abs() / p.force_error,
                (p.contact_size - l).abs() / p.contact_size_error,
                (p.indentation.unwrap() - d).abs() / de,
            ];
            eprintln!(
                "{at}: against the finer minimum {:.3} {:.3} {:.3} of the estimates \
                 (force, size, indentation); estimates / the searched {:.1} {:.1} {:.1}",
                ratios[0],
                ratios[1],
                ratios[2],
                p.force_error / searched.force_error,
                p.contact_size_error / searched.contact_size_error,
                de / se
            );
            for (r, what) in ratios.iter().zip(["force", "contact size", "indentation"]) {
                assert!(*r <= 1.0, "{at}: {what} off by {r:.3} of its estimate");
            }
            assert!(
                (p.force - searched.force).abs() <= p.force_error + searched.force_error,
                "{at}: {:e} against the searched {:e}",
                p.force,
                searched.force
            );
            assert!(
                p.force_error <= 50.0 * searched.force_error,
                "{at}: force estimate"
            );
            assert!(
                p.contact_size_error <= 50.0 * searched.contact_size_error,
                "{at}: size estimate"
            );
        }
        // the load-controlled pull-off outside the curve's range: searched
        let lc = c.pull_off_load.unwrap().contact_size;
        let outside = load_curve(
            indenter,
            &m,
            &CurveOptions {
                size_min: Some(2.0 * lc),
                ..curve
            },
            &o,
        )
        .unwrap();
        assert_eq!(
            outside.pull_off_load.unwrap(),
            pull_off(indenter, &m, Control::Load, &o).unwrap()
        );
    }
}

/// Issue 11/12: the searched load-controlled pull-off on a layer locates the root of the
/// solver's five-point derivative, which the truncation `η⁴f⁽⁵⁾/30` moves off the minimum (by
/// 5.5e-11 in `ln ℓ` on the 20 µm film, 3.2e-11 on the 200 µm sliding one, when the location
/// tolerance was 1.6e-11 and 1.3e-11): on the five films of
/// [`layered_curve_pull_offs_from_the_table_hold_their_estimates`], the contact size within its
/// estimate of the finer grid's minimum ([`finer_minimum`]), and the indentation there within
/// its estimate, under both controls (the force too).
#[test]
fn searched_pull_offs_hold_their_location_estimates() {
    for (m, indenter, t, base, nu) in pull_off_films() {
        let o = on_layer(t, base, nu);
        let controls: &[Control] = if indenter == Indenter::Sphere {
            &[Control::Load, Control::Displacement]
        } else {
            &[Control::Load]
        };
        for &control in controls {
            let p = pull_off(indenter, &m, control, &o).unwrap();
            let (l, f, d) = finer_minimum(indenter, &m, &o, control, p.contact_size.ln());
            let ratios = [
                (p.force - f).abs() / p.force_error,
                (p.contact_size - l).abs() / p.contact_size_error,
                (p.indentation.unwrap() - d).abs() / p.indentation_error.unwrap(),
            ];
            let at = format!("{indenter:?} t = {t:e} {base} nu {nu} {control:?}");
            eprintln!(
                "{at}: against the finer minimum {:.3} {:.3} {:.3} of the estimates (force, size, \
                 indentation); size estimate {:.1e} relative",
                ratios[0],
                ratios[1],
                ratios[2],
                p.contact_size_error / p.contact_size
            );
            for (r, what) in ratios.iter().zip(["force", "contact size", "indentation"]) {
                assert!(*r <= 1.0, "{at}: {what} off by {r:.3} of its estimate");
            }
        }
    }
}

/// Issue 13: a layered load curve with at least [`CURVE_TABLE_MIN_POINTS`] contacts but too
/// few for its table to pay (100 on the README film, whose range takes two panels: 112) solves
/// its contacts and searches its pull-offs ([`pull_off`] itself), on the same range as a
/// tabulated curve of the same family: both start from the scan grid's location of the
/// load-controlled pull-off and end at twice the zero-load size.
#[test]
fn layered_curves_share_their_range_with_or_without_the_table() {
    let m = Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap();
    let o = on_layer(100e-6, Base::Bonded, 0.5);
    let curve = |points| {
        load_curve(
            Indenter::Sphere,
            &m,
            &CurveOptions {
                points,
                ..CurveOptions::default()
            },
            &o,
        )
        .unwrap()
    };
    let (solved, tabulated) = (curve(100), curve(200));
    for (a, b) in [
        (&solved.points[0], &tabulated.points[0]),
        (
            solved.points.last().unwrap(),
            tabulated.points.last().unwrap(),
        ),
    ] {
        assert_eq!(a.contact_size, b.contact_size);
    }
    for (p, control) in [
        (solved.pull_off_load, Control::Load),
        (solved.pull_off_displacement, Control::Displacement),
    ] {
        assert_eq!(
            p.unwrap(),
            pull_off(Indenter::Sphere, &m, control, &o).unwrap()
        );
    }
    // a solve per contact: the solver's own values at the sizes
    let c = &solved.points[37];
    let direct = contact_at_size(Indenter::Sphere, &m, c.contact_size, &o).unwrap();
    assert_eq!((c.load, c.load_error), (direct.load, direct.load_error));
}

/// Issue 13, the wide check (ignored: about a minute; `--include-ignored`): on 72 films (the
/// README material and a stiffer one, μ = 100 kPa, W = 10 mJ/m²; both geometries; t = 2 µm …
/// 1 cm; bonded ν = 0.5 and 0.3, sliding ν = 0), the pull-offs of a 200-point curve, read from
/// its table where it holds them, agree with the searched ones within the sum of both
/// estimates (measured: within 0.106 of it over 135 table pull-offs; 9, the thin films'
/// displacement-controlled cylinder, were searched; the table's estimates 0.1–67× the
/// searched ones).
#[test]
#[ignore]
fn table_pull_offs_agree_with_the_searched_ones_on_many_films() {
    let materials = [
        Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap(),
        Material::new(1e-3, 1e5, 0.03, 1e-2).unwrap(),
    ];
    let curve = CurveOptions {
        points: 200,
        ..CurveOptions::default()
    };
    let (mut checked, mut tabulated) = (0, 0);
    for m in materials {
        for indenter in [Indenter::Sphere, Indenter::Cylinder] {
            for t in [2e-6, 1e-5, 5e-5, 3e-4, 1e-3, 1e-2] {
                for (base, nu) in [
                    (Base::Bonded, 0.5),
                    (Base::Bonded, 0.3),
                    (Base::Sliding, 0.0),
                ] {
                    let o = on_layer(t, base, nu);
                    let c = load_curve(indenter, &m, &curve, &o).unwrap();
                    for (p, control) in [
                        (c.pull_off_load, Control::Load),
                        (c.pull_off_displacement, Control::Displacement),
                    ] {
                        let at = format!("{indenter:?} t = {t:e} {base} nu {nu} {control:?}");
                        let p = p.unwrap_or_else(|| panic!("{at}: no pull-off"));
                        let q = pull_off(indenter, &m, control, &o).unwrap();
                        let (pd, qd) = (p.indentation.unwrap(), q.indentation.unwrap());
                        let (pe, qe) = (p.indentation_error.unwrap(), q.indentation_error.unwrap());
                        for (a, b, ea, eb, what) in [
                            (p.force, q.force, p.force_error, q.force_error, "force"),
                            (
                                p.contact_size,
                                q.contact_size,
                                p.contact_size_error,
                                q.contact_size_error,
                                "contact size",
                            ),
                            (pd, qd, pe, qe, "indentation"),
                        ] {
                            assert!(
                                (a - b).abs() <= ea + eb,
                                "{at}: {what} {a:e} against the searched {b:e} (estimates {ea:e}, \
                                 {eb:e})"
                            );
                        }
                        checked += 1;
                        tabulated += usize::from(p != q);
                    }
                }
            }
        }
    }
    eprintln!("{checked} pull-offs, {tabulated} from the table");
    assert!(
        tabulated >= checked * 9 / 10,
        "{tabulated} of {checked} from the table"
    );
}
