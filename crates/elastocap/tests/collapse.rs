//! The similarity collapse (paper eqs. 12–14): the full solutions, scaled as the ansatz
//! H = A S 𝓗(ζ) + X²/2 prescribes, approach 𝓗'' and 𝓗' as S → 0, and the deviations vanish
//! like S¹.

use elastocap::collapse::{
    collapse, collapse_deviation, collapse_rate, collapse_with, fit_power_law, CollapseOptions,
};
use elastocap::{similarity, Condition, Cylinder, Error, Sphere};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

/// Cylinder at zero load, ζ ∈ [1e-3, 1e3]: both deviations (stress S(u' − 1)/A − 𝓗'' and slope
/// (u − X)/A − 𝓗') fall like S^p with p = 1 ± 0.01 for S from 1e-6 to 1e-4 (measured
/// p = 1.0000 and 1.0064; at S = 1e-3 the far end ζ = 1e3 is X − 1 = 1, outside the layer, and the
/// slope deviation grows faster); the deviations are far above the numerical error.
#[test]
fn cylinder_collapse_deviation_vanishes_linearly_in_s() {
    let tensions = [1e-6, 1e-5, 1e-4];
    let rate = collapse_rate(Cylinder, &tensions, &CollapseOptions::default()).unwrap();
    for (what, fit) in [
        ("stress", rate.stress),
        ("paper stress", rate.paper_stress),
        ("slope", rate.slope),
    ] {
        assert!(
            (fit.exponent - 1.0).abs() < 0.01,
            "{what}: exponent {}",
            fit.exponent
        );
        assert!(fit.max_log_residual < 0.01, "{what}: {fit:?}");
    }
    // the (conservative, coarse-grid) numerical error estimates are at most 1% of the deviation
    for d in &rate.data {
        let (e, dev) = (d.max_stress_error, d.max_stress_deviation);
        assert!(e < 1e-2 * dev, "S = {}: {e:e} vs {dev:e}", d.tension);
        let (e, dev) = (d.max_slope_error, d.max_slope_deviation);
        assert!(e < 1e-2 * dev, "S = {}: {e:e} vs {dev:e}", d.tension);
    }
    // at S = 1e-6 the collapse is good to a few 1e-6 in the stress, 1e-4 in the slope
    let d = &rate.data[0];
    let (ds, dl) = (d.max_stress_deviation, d.max_slope_deviation);
    assert!(ds < 3e-6 && dl < 1e-4, "{ds:e} {dl:e}");
    // the stress deviation is largest at the edge end, the slope deviation at the far end
    let worst = |f: &dyn Fn(&elastocap::collapse::CollapsePoint) -> f64| {
        d.points
            .iter()
            .max_by(|a, b| f(a).total_cmp(&f(b)))
            .unwrap()
            .zeta
    };
    assert_eq!(worst(&|p| (p.stress - p.h2).abs()), 1e-3);
    assert_eq!(worst(&|p| (p.slope - p.h1).abs()), 1e3);
    // `collapse_deviation` is the same measurement
    let (ds, dl) = collapse_deviation(1e-4).unwrap();
    assert_eq!(
        (ds, dl),
        (
            rate.data[2].max_stress_deviation,
            rate.data[2].max_slope_deviation
        )
    );
}

/// The paper's scaling S u'/A (eq. 14) differs from the ansatz's S(u' − 1)/A by exactly S/A,
/// which is O(S^{3/2}): the two collapses are the same to leading order.
#[test]
fn paper_scaling_differs_by_s_over_a() {
    let d = collapse(1e-4, 31).unwrap();
    let offset = d.tension / d.adhesion;
    for p in &d.points {
        // the two are formed separately, `S H''/A` and `S (H'' − 1)/A`, each rounded to within
        // 2ε of its value: their difference is the offset to within 4ε of the larger (at
        // ζ = 1e-3 that is 6e-9 of the offset; a relative 1e-9 would ask more than the
        // arithmetic holds)
        let bound = 4.0 * f64::EPSILON * p.paper_stress.abs().max(p.stress.abs());
        let off = (p.paper_stress - p.stress - offset).abs();
        assert!(off <= bound, "{off:e} > {bound:e}: {p:?}");
    }
    assert!(offset < 1e-2 * d.max_stress_deviation);
}

/// The sphere's edge is quasi one-dimensional: the same 𝓗, and the same S¹ rate.
#[test]
fn sphere_collapses_on_the_same_function() {
    let rate = collapse_rate(Sphere, &[1e-6, 1e-5, 1e-4], &CollapseOptions::default()).unwrap();
    for fit in [rate.stress, rate.slope] {
        assert!((fit.exponent - 1.0).abs() < 0.01, "{fit:?}");
    }
    let d = rate.data[0].max_stress_deviation;
    assert!(d < 3e-6, "{d:e}");
}

/// Under load (at the cylinder's JKR pull-off load F = −3) the collapse holds as well.
#[test]
fn collapse_under_load() {
    let options = CollapseOptions {
        condition: Condition::Load(-3.0),
        ..CollapseOptions::default()
    };
    let d5 = collapse_with(Cylinder, 1e-5, &options).unwrap();
    let d4 = collapse_with(Cylinder, 1e-4, &options).unwrap();
    assert!(d5.max_stress_deviation < 1e-4);
    let ratio = d4.max_stress_deviation / d5.max_stress_deviation;
    assert!(ratio > 8.0 && ratio < 12.0, "{ratio}");
}

/// The data handed to the CLI: log-spaced ζ with exact end points, the similarity values at
/// the same ζ, the gap X − 1 = S ζ, and the state of the solution.
#[test]
fn collapse_data_layout() {
    let d = collapse(1e-2, 7).unwrap();
    assert_eq!(d.geometry, "cylinder");
    assert_eq!(d.load, 0.0);
    assert_eq!(d.points.len(), 7);
    assert_eq!(d.points[0].zeta, 1e-3);
    assert_eq!(d.points[6].zeta, 1e3);
    for (i, p) in d.points.iter().enumerate() {
        assert!(close(p.zeta, 10f64.powi(i as i32 - 3), 1e-12));
        assert!(close(p.gap, 1e-2 * p.zeta, 1e-15));
        let v = similarity::evaluate(p.zeta).unwrap();
        assert_eq!((p.h1, p.h2), (v.h1, v.h2));
        assert!(p.stress.is_finite() && p.slope.is_finite());
    }
    let max = d
        .points
        .iter()
        .map(|p| (p.stress - p.h2).abs())
        .fold(0.0, f64::max);
    assert_eq!(max, d.max_stress_deviation);
    let single = collapse(1e-2, 1).unwrap();
    assert_eq!(single.points.len(), 1);
}

#[test]
fn invalid_input() {
    assert!(matches!(
        collapse(0.0, 10),
        Err(Error::InvalidParameter { .. })
    ));
    assert!(matches!(
        collapse(1e-3, 0),
        Err(Error::InvalidParameter { .. })
    ));
    for (lo, hi) in [
        (0.0, 1.0),
        (1.0, 0.5),
        (1e-3, f64::INFINITY),
        (f64::NAN, 1.0),
    ] {
        let o = CollapseOptions {
            zeta_min: lo,
            zeta_max: hi,
            ..CollapseOptions::default()
        };
        let e = collapse_with(Cylinder, 1e-3, &o).unwrap_err();
        assert!(e.to_string().contains("zeta"), "{e}");
    }
    // nothing to scale by at A = 0
    let o = CollapseOptions {
        condition: Condition::Adhesion(0.0),
        ..CollapseOptions::default()
    };
    assert!(matches!(
        collapse_with(Cylinder, 1e-3, &o),
        Err(Error::NoSolution(_))
    ));
}

#[test]
fn power_law_fit() {
    let x = [1e-3, 1e-2, 0.1, 1.0];
    let y: Vec<f64> = x.iter().map(|v: &f64| 2.5 * v.powf(1.5)).collect();
    let f = fit_power_law(&x, &y).unwrap();
    assert!((f.exponent - 1.5).abs() < 1e-12 && close(f.prefactor, 2.5, 1e-12));
    assert!(f.max_log_residual < 1e-12);
    assert!(fit_power_law(&[1.0], &[1.0]).is_err());
    assert!(fit_power_law(&[1.0, 1.0], &[1.0, 2.0]).is_err());
    assert!(fit_power_law(&[1.0, 2.0], &[1.0, -2.0]).is_err());
}
