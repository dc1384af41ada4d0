//! Property tests of the public solver API: validity of results over the whole supported range
//! of `S`, the linear (affine) structure `F = F_p + A F_h`, the A ↔ F round trip, finite
//! profiles, and validation of bad inputs (an `Err` naming the parameter, never a panic).

use elastocap::problem::{ADHESION_RANGE, LOAD_LIMIT, TENSION_RANGE};
use elastocap::{solve, solve_cylinder, Condition, Error, Problem, SolverOptions};
use proptest::prelude::*;
use std::f64::consts::PI;

/// Few cases: one solve costs about a millisecond (two grids), a profile somewhat more.
/// No regression files are written into the source tree.
fn config() -> ProptestConfig {
    ProptestConfig {
        failure_persistence: None,
        ..ProptestConfig::with_cases(48)
    }
}

/// `S` log-uniform over the supported range `[1e-6, 1e6]`, endpoints included now and then.
fn tension() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => (-6.0f64..=6.0).prop_map(|e| 10f64.powf(e).clamp(TENSION_RANGE.0, TENSION_RANGE.1)),
        1 => Just(TENSION_RANGE.0),
        1 => Just(TENSION_RANGE.1),
    ]
}

/// `A ∈ [0, 1e3]`: uniform over the whole interval, uniform near the physically common values
/// `A = O(1)`, and zero.
fn adhesion() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => 0.0f64..=1e3,
        4 => 0.0f64..=3.0,
        1 => Just(0.0),
    ]
}

/// Relative closeness with an absolute floor.
fn close(a: f64, b: f64, rel: f64, abs: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()) + abs
}

proptest! {
    #![proptest_config(config())]

    /// Given A, the load is finite and its error estimate is finite, positive and small.
    #[test]
    fn given_adhesion_gives_finite_load_with_small_error(s in tension(), a in adhesion()) {
        let sol = solve_cylinder(s, Condition::Adhesion(a)).unwrap();
        prop_assert!(sol.load.is_finite(), "F = {}", sol.load);
        prop_assert_eq!(sol.tension, s);
        prop_assert_eq!(sol.adhesion, a);
        prop_assert_eq!(sol.given, Condition::Adhesion(a));
        prop_assert_eq!(sol.edge_slope(), 1.0 - a);
        let e = sol.error_estimate;
        prop_assert!(e.is_finite() && e > 0.0, "error estimate {e}");
        prop_assert!(
            e <= 1e-8 * sol.load.abs().max(1.0),
            "error estimate {e:e} too large for F = {} at S = {s:e}, A = {a}",
            sol.load
        );
        prop_assert!(sol.unknowns() > 0);
        prop_assert!(sol.indentation().is_finite());
        prop_assert!(sol.decay_residual.is_finite());
    }

    /// `F(A)` is affine: the load at the midpoint is the mean of the loads, up to round-off of
    /// the terms `F_p + A F_h`; and adhesion pulls (`F` decreases with `A`).
    #[test]
    fn load_is_affine_and_decreasing_in_adhesion(
        s in tension(), a1 in adhesion(), a2 in adhesion()
    ) {
        let f = |a: f64| solve_cylinder(s, Condition::Adhesion(a)).unwrap();
        let (s1, s2, sm) = (f(a1), f(a2), f(0.5 * (a1 + a2)));
        let r = s1.response();
        let scale = r.nonadhesive_load().abs() + a1.max(a2) * r.load_per_adhesion().abs();
        let defect = sm.load - 0.5 * (s1.load + s2.load);
        prop_assert!(
            defect.abs() <= 1e-13 * scale + 1e-300,
            "F(mid) - mean = {defect:e} (scale {scale:e}) at S = {s:e}, A = {a1}, {a2}"
        );
        // the slope dF/dA reported by the response is the one the solutions show
        if (a2 - a1).abs() > 1e-3 {
            let slope = (s2.load - s1.load) / (a2 - a1);
            prop_assert!(
                close(slope, r.load_per_adhesion(), 1e-9, 0.0),
                "secant {slope} vs dF/dA {}", r.load_per_adhesion()
            );
        }
        prop_assert!(r.load_per_adhesion() < 0.0, "dF/dA = {}", r.load_per_adhesion());
        if a1 < a2 {
            prop_assert!(s1.load > s2.load, "F({a1}) = {} <= F({a2}) = {}", s1.load, s2.load);
        }
        prop_assert_eq!(r.nonadhesive_load(), f(0.0).load);
    }

    /// A → F → A returns A within the reported error estimates.
    #[test]
    fn adhesion_load_round_trip(s in tension(), a in adhesion()) {
        let by_a = solve_cylinder(s, Condition::Adhesion(a)).unwrap();
        let by_f = solve_cylinder(s, Condition::Load(by_a.load)).unwrap();
        prop_assert_eq!(by_f.load, by_a.load);
        prop_assert_eq!(by_f.given, Condition::Load(by_a.load));
        prop_assert!(by_f.adhesion >= 0.0);
        let dfda = by_a.response().load_per_adhesion().abs();
        let tol = by_f.error_estimate + by_a.error_estimate / dfda;
        prop_assert!(
            (by_f.adhesion - a).abs() <= tol,
            "A = {a} -> F = {} -> A = {} (tolerance {tol:e}) at S = {s:e}",
            by_a.load, by_f.adhesion
        );
        let e = by_f.error_estimate;
        prop_assert!(e.is_finite() && e > 0.0 && e <= 1e-8 * a.max(1.0), "error of A {e:e}");
        prop_assert_eq!(by_f.edge_slope(), 1.0 - by_f.adhesion);
    }

    /// F → A → F for any load at most the non-adhesive load (A ≥ 0 then).
    #[test]
    fn load_adhesion_round_trip(s in tension(), below in 0.0f64..=1.0, log_depth in -3.0f64..=3.0) {
        let fp = solve_cylinder(s, Condition::Adhesion(0.0)).unwrap().load;
        // a load from F(A=0) down to well into the tensile side
        let f = fp - below * 10f64.powf(log_depth) * fp.abs().max(1.0);
        let by_f = solve_cylinder(s, Condition::Load(f)).unwrap();
        prop_assert!(by_f.adhesion >= 0.0 && by_f.adhesion.is_finite());
        prop_assert_eq!(by_f.load, f);
        let by_a = solve_cylinder(s, Condition::Adhesion(by_f.adhesion)).unwrap();
        let dfda = by_a.response().load_per_adhesion().abs();
        let tol = by_a.error_estimate + by_f.error_estimate * dfda;
        prop_assert!(
            (by_a.load - f).abs() <= tol,
            "F = {f} -> A = {} -> F = {} (tolerance {tol:e}) at S = {s:e}",
            by_f.adhesion, by_a.load
        );
    }

    /// The error estimate is honest: the default solution and a twice finer one, each within
    /// its own estimate of the truth, differ by at most the sum of the two estimates.
    ///
    /// Slack: the estimates' round-off floor counts only the load functional, not the
    /// round-off of the linear solve, and near S = 1e-6 the two solutions differ by up to
    /// ~150 ulp of the terms `|F_p| + A |F_h|` when the truncation error is below that (seen:
    /// 3.3e-14 against estimates 1.3e-14 + 7.5e-15 at S = 4.7e-6, A = 151). The slack is
    /// 1e-13 of those terms, far below the truncation errors the estimate must cover.
    #[test]
    fn error_estimate_bounds_the_error_of_a_finer_grid(s in tension(), a in adhesion()) {
        let problem = Problem::cylinder(s, Condition::Adhesion(a)).unwrap();
        let sol = solve(&problem, &SolverOptions::default()).unwrap();
        let fine_step = 0.5 * SolverOptions::default().grid.step;
        let fine = solve(&problem, &SolverOptions::with_step(fine_step)).unwrap();
        prop_assert!(fine.unknowns() > sol.unknowns());
        let r = sol.response();
        let roundoff = 1e-13 * (r.nonadhesive_load().abs() + a * r.load_per_adhesion().abs());
        let difference = (sol.load - fine.load).abs();
        prop_assert!(
            difference <= sol.error_estimate + fine.error_estimate + roundoff,
            "|F(h) - F(h/2)| = {difference:e} > estimates {:e} + {:e} (+ {roundoff:e}) \
             at S = {s:e}, A = {a}",
            sol.error_estimate, fine.error_estimate
        );
    }

    /// Profiles have the requested length, are finite (with finite error estimates), and
    /// inside the contact they are the indenter: `u = X`, `H'' = 1`, `H = X²/2 + H(1) − 1/2`.
    #[test]
    fn profile_points_are_finite(s in tension(), a in adhesion(), points in 2usize..40) {
        let sol = solve_cylinder(s, Condition::Adhesion(a)).unwrap();
        let profile = sol.profile(points);
        prop_assert_eq!(profile.len(), points);
        let mut inside = 0;
        let mut last_x = f64::NEG_INFINITY;
        for p in &profile {
            for (name, v) in [
                ("x", p.x), ("gap", p.gap), ("height", p.height), ("slope", p.slope),
                ("curvature", p.curvature), ("stress", p.stress),
            ] {
                prop_assert!(v.is_finite(), "{name} = {v} at {p:?} (S = {s:e}, A = {a})");
            }
            let e = sol.evaluate_error(p);
            for v in [e.height, e.slope, e.curvature, e.stress] {
                prop_assert!(v.is_finite() && v >= 0.0, "error {e:?} at {p:?}");
            }
            prop_assert!(p.x > last_x, "profile not increasing in X");
            last_x = p.x;
            prop_assert!(p.x != 1.0 && p.x >= 0.0);
            prop_assert!(close(p.gap, p.x - 1.0, 1e-12, 1e-15), "gap {} at X = {}", p.gap, p.x);
            if p.x < 1.0 {
                inside += 1;
                prop_assert_eq!(p.slope, p.x);
                prop_assert_eq!(p.curvature, 1.0);
                let h = 0.5 * p.x * p.x + sol.edge_height() - 0.5;
                prop_assert!(close(p.height, h, 1e-12, 1e-12), "H = {} vs {h}", p.height);
            }
        }
        prop_assert!(inside >= 1 && inside < points, "{inside} inside points of {points}");
        // the profile starts at the centre of the contact, where H = −indentation
        prop_assert_eq!(profile[0].x, 0.0);
        prop_assert!(close(profile[0].height, -sol.indentation(), 1e-12, 1e-12));
    }

    /// Invalid S (≤ 0, below or above the range, NaN, ±∞) is an error naming S and the range.
    #[test]
    fn invalid_tension_is_an_error_naming_s(
        s in prop_oneof![
            -1e9f64..=0.0,
            Just(-0.0),
            (-30.0f64..-6.0001).prop_map(|e| 10f64.powf(e)),
            (6.0001f64..300.0).prop_map(|e| 10f64.powf(e)),
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            Just(f64::MIN_POSITIVE),
            Just(f64::MAX),
        ],
        c in prop_oneof![adhesion().prop_map(Condition::Adhesion), (-5.0f64..0.5).prop_map(Condition::Load)],
    ) {
        let err = solve_cylinder(s, c).unwrap_err();
        prop_assert!(
            matches!(err, Error::InvalidParameter { name, .. } if name.starts_with("S (")),
            "{err:?}"
        );
        let msg = err.to_string();
        prop_assert!(msg.contains("S ("), "{msg}");
        prop_assert!(msg.contains("1e-6") && msg.contains("1e6"), "no range in: {msg}");
        prop_assert!(Problem::cylinder(s, c).is_err());
    }

    /// Invalid A (negative, NaN, ±∞, above the range) is an error naming A.
    #[test]
    fn invalid_adhesion_is_an_error_naming_a(
        s in tension(),
        a in prop_oneof![
            -1e12f64..-1e-300,
            Just(-f64::MIN_POSITIVE),
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            (9.0001f64..300.0).prop_map(|e| 10f64.powf(e)),
        ],
    ) {
        let err = solve_cylinder(s, Condition::Adhesion(a)).unwrap_err();
        prop_assert!(
            matches!(err, Error::InvalidParameter { name, .. } if name.starts_with("A (")),
            "{err:?}"
        );
        let msg = err.to_string();
        prop_assert!(msg.contains("A (") && !msg.contains("S ("), "{msg}");
        prop_assert!(msg.contains("1e9"), "no range in: {msg}");
    }

    /// Invalid F (NaN, ±∞, beyond ±1e12) is an error naming F.
    #[test]
    fn invalid_load_is_an_error_naming_f(
        s in tension(),
        f in prop_oneof![
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            (12.0001f64..300.0).prop_map(|e| 10f64.powf(e)),
            (12.0001f64..300.0).prop_map(|e| -(10f64.powf(e))),
        ],
    ) {
        let err = solve_cylinder(s, Condition::Load(f)).unwrap_err();
        prop_assert!(
            matches!(err, Error::InvalidParameter { name, .. } if name.starts_with("F (")),
            "{err:?}"
        );
        let msg = err.to_string();
        prop_assert!(msg.contains("F (") && !msg.contains("S ("), "{msg}");
        prop_assert!(msg.contains("1e12"), "no range in: {msg}");
    }

    /// A load above the non-adhesive load F(A=0) would need A < 0: no solution, naming F and
    /// the bound.
    #[test]
    fn load_above_nonadhesive_load_is_an_error(
        s in tension(), log_excess in -9.0f64..=3.0
    ) {
        let fp = solve_cylinder(s, Condition::Adhesion(0.0)).unwrap().load;
        let f = fp + 10f64.powf(log_excess) * fp.abs().max(1.0);
        prop_assume!(f > fp && f <= LOAD_LIMIT);
        let err = solve_cylinder(s, Condition::Load(f)).unwrap_err();
        prop_assert!(matches!(err, Error::NoSolution(_)), "{err:?}");
        let msg = err.to_string();
        prop_assert!(msg.contains("F ("), "{msg}");
        prop_assert!(msg.contains("F(A=0)"), "bound not named: {msg}");
    }
}

/// The boundaries of the ranges are valid, just outside them is not.
#[test]
fn range_boundaries() {
    for s in [TENSION_RANGE.0, TENSION_RANGE.1] {
        assert!(solve_cylinder(s, Condition::Adhesion(ADHESION_RANGE.0)).is_ok());
        assert!(solve_cylinder(s, Condition::Load(-LOAD_LIMIT)).is_ok());
    }
    let below = TENSION_RANGE.0 * (1.0 - 1e-12);
    let above = TENSION_RANGE.1 * (1.0 + 1e-12);
    for s in [below, above] {
        let e = solve_cylinder(s, Condition::Adhesion(1.0)).unwrap_err();
        assert!(e.to_string().contains("S ("), "{e}");
    }
    assert!(solve_cylinder(1.0, Condition::Adhesion(ADHESION_RANGE.1)).is_ok());
    let e = solve_cylinder(1.0, Condition::Adhesion(-1e-300)).unwrap_err();
    assert!(e.to_string().contains("A ("), "{e}");
    let e = solve_cylinder(1.0, Condition::Load(LOAD_LIMIT * (1.0 + 1e-12))).unwrap_err();
    assert!(e.to_string().contains("F ("), "{e}");
    // the exact non-adhesive load is allowed and gives A = 0
    let fp = solve_cylinder(1.0, Condition::Adhesion(0.0)).unwrap().load;
    let sol = solve_cylinder(1.0, Condition::Load(fp)).unwrap();
    assert!(
        sol.adhesion.abs() <= sol.error_estimate,
        "A = {}",
        sol.adhesion
    );
}

/// The limits of THEORY.md ("Limits a solver must reproduce"), at the ends of the range.
#[test]
fn known_limits() {
    // Hertz: F → 1 at A = 0 as S → 0 (the correction is O(S))
    let hertz = solve_cylinder(1e-6, Condition::Adhesion(0.0)).unwrap();
    assert!((hertz.load - 1.0).abs() < 1e-5, "F = {}", hertz.load);
    // JKR at zero load: A S^{1/2} → π/2^{3/2}
    let jkr = solve_cylinder(1e-6, Condition::Load(0.0)).unwrap();
    let k = jkr.adhesion * 1e-3;
    assert!(close(k, PI / 8f64.sqrt(), 1e-4, 0.0), "A S^1/2 = {k}");
    // liquid: A → 1 at zero load as S → ∞ (the correction is O(1/S))
    let liquid = solve_cylinder(1e6, Condition::Load(0.0)).unwrap();
    assert!(
        (liquid.adhesion - 1.0).abs() < 1e-5,
        "A = {}",
        liquid.adhesion
    );
}
