//! Property tests of the sphere, as `properties.rs` has them for the cylinder: finite results
//! with small error estimates over the whole range of `S`, the affine structure
//! `F = F_p + A F_h`, the A ↔ F round trip within the estimates, finite profiles that are the
//! indenter inside the contact, and bad input as an error naming the parameter.

use elastocap::problem::TENSION_RANGE;
use elastocap::{solve_sphere, Condition, Error};
use proptest::prelude::*;

/// Fewer cases than the cylinder's: a sphere solve costs a few milliseconds (two grids).
fn config() -> ProptestConfig {
    ProptestConfig {
        failure_persistence: None,
        ..ProptestConfig::with_cases(24)
    }
}

fn tension() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => (-6.0f64..=6.0).prop_map(|e| 10f64.powf(e).clamp(TENSION_RANGE.0, TENSION_RANGE.1)),
        1 => Just(TENSION_RANGE.0),
        1 => Just(TENSION_RANGE.1),
    ]
}

fn adhesion() -> impl Strategy<Value = f64> {
    prop_oneof![4 => 0.0f64..=1e3, 4 => 0.0f64..=3.0, 1 => Just(0.0)]
}

proptest! {
    #![proptest_config(config())]

    /// Given A, F is finite and its estimate small against the terms `|F_p| + A|F_h|` (where
    /// F itself cancels, A ≈ 1 at S ≫ 1, the relative error of F is that of the terms).
    #[test]
    fn given_adhesion_gives_finite_load_with_small_error(s in tension(), a in adhesion()) {
        let sol = solve_sphere(s, Condition::Adhesion(a)).unwrap();
        prop_assert!(sol.load.is_finite());
        let r = sol.response();
        let scale = r.nonadhesive_load().abs() + a * r.load_per_adhesion().abs();
        let e = sol.error_estimate;
        prop_assert!(e.is_finite() && e > 0.0 && e <= 1e-8 * scale.max(1.0),
            "estimate {e:e} for F = {} (terms {scale:e}) at S = {s:e}, A = {a}", sol.load);
        prop_assert!(sol.indentation().is_finite());
    }

    /// F(A) is affine and decreasing: adhesion pulls.
    #[test]
    fn load_is_affine_and_decreasing_in_adhesion(s in tension(), a1 in adhesion(), a2 in adhesion()) {
        let f = |a: f64| solve_sphere(s, Condition::Adhesion(a)).unwrap();
        let (s1, s2, sm) = (f(a1), f(a2), f(0.5 * (a1 + a2)));
        let r = s1.response();
        let scale = r.nonadhesive_load().abs() + a1.max(a2) * r.load_per_adhesion().abs();
        prop_assert!((sm.load - 0.5 * (s1.load + s2.load)).abs() <= 1e-13 * scale);
        prop_assert!(r.load_per_adhesion() < 0.0);
        if a1 < a2 {
            prop_assert!(s1.load > s2.load);
        }
    }

    /// A → F → A returns A within the reported error estimates.
    #[test]
    fn adhesion_load_round_trip(s in tension(), a in adhesion()) {
        let by_a = solve_sphere(s, Condition::Adhesion(a)).unwrap();
        let by_f = solve_sphere(s, Condition::Load(by_a.load)).unwrap();
        let dfda = by_a.response().load_per_adhesion().abs();
        let tol = by_f.error_estimate + by_a.error_estimate / dfda;
        prop_assert!((by_f.adhesion - a).abs() <= tol,
            "A = {a} -> A = {} (tolerance {tol:e}) at S = {s:e}", by_f.adhesion);
    }

    /// Profiles are finite with finite estimates, and the indenter inside the contact.
    #[test]
    fn profile_points_are_finite(s in tension(), a in adhesion(), points in 2usize..30) {
        let sol = solve_sphere(s, Condition::Adhesion(a)).unwrap();
        let profile = sol.profile(points);
        prop_assert_eq!(profile.len(), points);
        for p in &profile {
            let e = sol.evaluate_error(p);
            prop_assert!(p.height.is_finite() && p.slope.is_finite() && p.stress.is_finite());
            prop_assert!(e.height.is_finite() && e.slope.is_finite() && e.stress.is_finite());
            if p.x < 1.0 {
                prop_assert_eq!(p.slope, p.x);
                prop_assert_eq!(p.curvature, 1.0);
            }
        }
    }

    /// S outside the range (or not finite) is an error naming S, never a panic.
    #[test]
    fn invalid_tension_is_an_error_naming_s(
        s in prop_oneof![-1e6f64..=0.0, 1e6f64 * 1.001..=1e300, Just(f64::NAN), Just(f64::INFINITY)]
    ) {
        match solve_sphere(s, Condition::Load(0.0)) {
            Err(Error::InvalidParameter { name, .. }) => prop_assert!(name.starts_with("S ")),
            other => prop_assert!(false, "S = {s}: {other:?}"),
        }
    }
}
