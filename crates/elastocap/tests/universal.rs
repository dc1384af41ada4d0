//! The precomputed universal functions of the half-space (`src/universal`): the committed table
//! is the one the solver generates today, its interpolation bounds hold at random points of
//! every panel, its error estimates bound a reference solved finer and wider, and the physical
//! computations it serves agree with the same computations on the solver.

use elastocap::physical::{
    contact_at_load, load_curve, pull_off, Control, CurveOptions, Indenter, Material, Options,
};
use elastocap::solve::solve;
use elastocap::universal::{generate, half_space, sample, solver_options, NODES};
use elastocap::{log_space, sweep};
use elastocap::{Condition, Model, Problem};

const INDENTERS: [Indenter; 2] = [Indenter::Cylinder, Indenter::Sphere];

#[path = "support/normal.rs"]
mod normal;
use normal::Normal;

/// Regenerating the table from the solver gives the committed one: every coefficient within
/// 1/1000 of its series' interpolation bound (which is at least 16 ε times the series' size, so
/// that the rounding of another CPU's SIMD path passes, while any change of the solver's values
/// beyond the bound's thousandth fails: regenerate with
/// `cargo run --release -p elastocap --example universal_tables`).
#[test]
fn committed_tables_are_the_generated_ones() {
    for indenter in INDENTERS {
        let table = half_space(indenter).expect("the table is compiled in");
        let generated = generate(indenter).unwrap();
        assert_eq!(table.panels().len(), generated.len());
        for (p, q) in table.panels().iter().zip(&generated) {
            assert_eq!((p.lo, p.hi), (q.lo, q.hi));
            for j in 0..8 {
                for m in 0..NODES {
                    let d = (p.series[j][m] - q.series[j][m]).abs();
                    assert!(
                        d <= 1e-3 * p.interpolation[j],
                        "{} panel [{}, {}] series {j} coefficient {m}: committed {} generated {} \
                         (bound {}): the table is stale",
                        indenter.name(),
                        p.lo,
                        p.hi,
                        p.series[j][m],
                        q.series[j][m],
                        p.interpolation[j]
                    );
                }
                assert!(
                    (p.interpolation[j] - q.interpolation[j]).abs() <= 0.5 * q.interpolation[j],
                    "{} series {j}: bound {} vs {}",
                    indenter.name(),
                    p.interpolation[j],
                    q.interpolation[j]
                );
            }
        }
    }
}

/// At 4 seeded random points of every panel (not the nodes, not the midpoints the bounds were
/// measured at) the table is within its interpolation bound of the solver, for all eight series.
#[test]
fn interpolation_bounds_hold_at_random_points() {
    let mut rng = Normal(20261215);
    for indenter in INDENTERS {
        let table = half_space(indenter).unwrap();
        let mut worst = 0.0f64;
        for p in table.panels() {
            for _ in 0..4 {
                let lam = p.lo + (p.hi - p.lo) * rng.uniform();
                let (v, _) = sample(indenter, lam).unwrap();
                let d = p.deviation(lam, &v);
                for (j, (dj, bound)) in d.iter().zip(&p.interpolation).enumerate() {
                    worst = worst.max(dj / bound);
                    assert!(
                        dj <= bound,
                        "{} ln S = {lam}: series {j} off by {dj} > bound {bound}",
                        indenter.name(),
                    );
                }
            }
        }
        println!(
            "{}: largest |table - solver| / bound = {worst:.3}",
            indenter.name()
        );
    }
}

/// The table's estimates of `F` and `δ̂` bound the error against a reference solved finer (half
/// the step) and wider (margin + 3, tails 10 further): 13 values of S over [1e-6, 1e6] (off the
/// nodes) × A ∈ {0, 0.3, 1, 4}.
#[test]
fn estimates_bound_a_finer_wider_reference() {
    for indenter in INDENTERS {
        let table = half_space(indenter).unwrap();
        let model = Model::half_space(indenter);
        let reference = solver_options(indenter).reference();
        let (mut worst, mut checked) = (0.0f64, 0);
        for i in 0..13 {
            let s = 10f64.powf(-6.0 + i as f64 + 0.37 * (i % 3) as f64).min(1e6);
            let v = table.at(s).unwrap();
            for a in [0.0, 0.3, 1.0, 4.0] {
                let r = solve(
                    &Problem::new(model, s, Condition::Adhesion(a)).unwrap(),
                    &reference,
                )
                .unwrap();
                let pairs = [
                    ("F", v.load(a), v.load_error(a), r.load),
                    (
                        "indentation",
                        v.indentation(a),
                        v.indentation_error(a),
                        r.indentation(),
                    ),
                ];
                for (what, value, estimate, exact) in pairs {
                    let e = (value - exact).abs();
                    worst = worst.max(e / estimate);
                    checked += 1;
                    assert!(
                        e <= estimate,
                        "{} S = {s:e} A = {a}: {what} = {value} off the reference {exact} by \
                         {e:e} > estimate {estimate:e}",
                        indenter.name()
                    );
                }
            }
        }
        println!(
            "{}: {checked} values, largest error / estimate = {worst:.3}",
            indenter.name()
        );
    }
}

/// The physical computations served by the table agree with the same computations on the
/// solver (`step` given explicitly: the default step, solved directly), within their estimates:
/// the contact at zero load, the pull-off under both controls and a load curve.
#[test]
fn physical_results_agree_with_the_solver() {
    let materials = [
        Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap(),
        Material::new(1e-5, 1e3, 0.03, 1e-3).unwrap(),
    ];
    for indenter in INDENTERS {
        for m in &materials {
            let tabulated = Options {
                reference_length: (indenter == Indenter::Cylinder)
                    .then(|| 100.0 * m.reference_size(indenter)),
                ..Options::default()
            };
            let solved = Options {
                step: Some(solver_options(indenter).grid.step),
                ..tabulated
            };
            let close = |what: &str, a: f64, ea: f64, b: f64, eb: f64| {
                assert!(
                    (a - b).abs() <= ea + eb,
                    "{} {what}: table {a:e} ± {ea:e}, solver {b:e} ± {eb:e}",
                    indenter.name()
                );
            };
            let (a, b) = (
                contact_at_load(indenter, m, 0.0, &tabulated).unwrap(),
                contact_at_load(indenter, m, 0.0, &solved).unwrap(),
            );
            assert_eq!(a.branches.len(), b.branches.len());
            for (p, q) in a.branches.iter().zip(&b.branches) {
                close(
                    "contact size",
                    p.contact_size,
                    p.contact_size_error,
                    q.contact_size,
                    q.contact_size_error,
                );
                close(
                    "indentation",
                    p.indentation,
                    p.indentation_error,
                    q.indentation,
                    q.indentation_error,
                );
                assert_eq!(p.stable_load_control, q.stable_load_control);
            }
            for control in [Control::Load, Control::Displacement] {
                let (p, q) = (
                    pull_off(indenter, m, control, &tabulated).unwrap(),
                    pull_off(indenter, m, control, &solved).unwrap(),
                );
                close(
                    "pull-off force",
                    p.force,
                    p.force_error,
                    q.force,
                    q.force_error,
                );
                close(
                    "pull-off size",
                    p.contact_size,
                    p.contact_size_error,
                    q.contact_size,
                    q.contact_size_error,
                );
            }
            // an explicit range: the default one starts at the pull-off size, which the two
            // compute equally only to within its error
            let l_star = m.reference_size(indenter);
            let curve = CurveOptions {
                points: 12,
                size_min: Some(0.2 * l_star),
                size_max: Some(2.0 * l_star),
            };
            let (p, q) = (
                load_curve(indenter, m, &curve, &tabulated).unwrap(),
                load_curve(indenter, m, &curve, &solved).unwrap(),
            );
            assert_eq!(p.points.len(), q.points.len());
            for (x, y) in p.points.iter().zip(&q.points) {
                // the sizes of the grid are exact; the marked points' (the pull-offs, the
                // zero-load contact) are computed, to a root tolerance ~1e-12
                let dl = (x.contact_size - y.contact_size).abs();
                let size_errors =
                    x.contact_size_error + y.contact_size_error + 1e-11 * x.contact_size;
                close(
                    "curve size",
                    x.contact_size,
                    size_errors,
                    y.contact_size,
                    0.0,
                );
                close(
                    "curve load",
                    x.load,
                    x.load_error + x.load_slope.abs() * dl,
                    y.load,
                    y.load_error,
                );
                close(
                    "curve indentation",
                    x.indentation,
                    x.indentation_error + x.indentation_slope.map_or(0.0, f64::abs) * dl,
                    y.indentation,
                    y.indentation_error,
                );
            }
        }
    }
}

/// The tabulated sweep equals the solver's within the interpolation error (and its estimates are
/// the solver's to within a factor set by the panel-wide bounds), for both conditions.
#[test]
fn tabulated_sweep_matches_the_solver() {
    let tensions = log_space(1e-6, 1e6, 37);
    for indenter in INDENTERS {
        let table = half_space(indenter).unwrap();
        let model = Model::half_space(indenter);
        let options = solver_options(indenter);
        for condition in [
            Condition::Adhesion(0.7),
            Condition::Load(0.0),
            Condition::Load(-0.5),
        ] {
            let a = elastocap::universal::sweep(&table, &tensions, condition);
            let b = sweep(model, &tensions, condition, &options, 1, &|_| {});
            let (a, b) = match (a, b) {
                (Ok(a), Ok(b)) => (a, b),
                (Err(x), Err(y)) => {
                    assert_eq!(x.to_string(), y.to_string());
                    continue;
                }
                (x, y) => panic!("{x:?} vs {y:?}"),
            };
            for (p, q) in a.iter().zip(&b) {
                let what =
                    |x: &str| format!("{} {condition:?} S = {:e}: {x}", indenter.name(), p.tension);
                let (va, vb) = match condition {
                    Condition::Adhesion(_) => (p.load, q.load),
                    Condition::Load(_) => (p.adhesion, q.adhesion),
                };
                let scale = vb.abs().max(1.0);
                assert!(
                    (va - vb).abs() <= 1e-11 * scale,
                    "{}",
                    what(&format!("{va} vs {vb}"))
                );
                // δ̂ at a given F carries the cancellation of δ_p + A δ_h: within the estimates
                assert!(
                    (p.indentation - q.indentation).abs()
                        <= p.indentation_error + q.indentation_error,
                    "{}",
                    what(&format!(
                        "indentation {} ± {:e} vs {} ± {:e}",
                        p.indentation, p.indentation_error, q.indentation, q.indentation_error
                    ))
                );
                assert_eq!(p.unknowns, q.unknowns, "{}", what("unknowns"));
                // the estimates: at least the solver's less the interpolation error, and not
                // more than 10 times the solver's plus the panel's bounds
                for (x, y) in [
                    (p.error_estimate, q.error_estimate),
                    (p.indentation_error, q.indentation_error),
                ] {
                    assert!(
                        x >= 0.5 * y && x <= 10.0 * y + 1e-12 * scale,
                        "{}",
                        what(&format!("estimate {x:e} vs the solver's {y:e}"))
                    );
                }
            }
        }
    }
}
