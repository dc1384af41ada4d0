//! Matched asymptotics (paper eqs. 10, 15, 16): the closed-form outer solutions at S = 0, their
//! agreement with the solvers away from the edge, K_inner = A S^{1/2}/π against K_outer(F), and
//! the JKR adhesion laws at zero load and at pull-off, all from the numerics as S → 0.

use elastocap::asymptotics::{
    cylinder_jkr_adhesion, cylinder_jkr_load, cylinder_jkr_pull_off, cylinder_outer_slope,
    cylinder_stress_intensity, sphere_hertz_slope, sphere_jkr_adhesion, sphere_jkr_load,
    sphere_jkr_pull_off, sphere_outer_slope, sphere_stress_intensity, CYLINDER_PULL_OFF_LOAD,
    SPHERE_PULL_OFF_LOAD,
};
use elastocap::collapse::{matching, pull_off, pull_off_at, OuterSolution, PullOff};
use elastocap::mesh::GridOptions;
use elastocap::physical::Material;
use elastocap::solve::Response;
use elastocap::{
    solve_cylinder, solve_sphere, Condition, Cylinder, Geometry, Indenter, Model, Sphere,
};
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// `(a, b)` of `r = a S ln S + b S` through the values at S = 1e-6 and 1e-5.
fn s_log_s_fit(r6: f64, r5: f64) -> (f64, f64) {
    let (l6, l5) = (1e-6f64.ln(), 1e-5f64.ln());
    let (y6, y5) = (r6 / 1e-6, r5 / 1e-5);
    let a = (y6 - y5) / (l6 - l5);
    (a, y6 - a * l6)
}

// ---------------------------------------------------------------------------------------------
// Closed forms
// ---------------------------------------------------------------------------------------------

/// The outer slopes against an independent evaluation of the defining formulas with mpmath
/// (80 digits at the binary values of the gaps, rounded to the nearest f64; far out the zero-load slopes are O(X⁻³), O(X⁻⁴)): `X − √(X²−1) − (1−F)/(2√(X²−1))` and
/// `(2/π)[X asin(1/X) − √(X²−1)/X] − 4(1−F)/(3π X √(X²−1))`.
#[test]
fn outer_slopes_reference_values() {
    // (gap, cylinder F=0, cylinder F=−3, sphere F=0, sphere F=−1, sphere F=1)
    let cases: [(f64, [f64; 5]); 6] = [
        (
            1e-09,
            [
                -11179.339929424223,
                -44720.359583535814,
                -9489.167290639654,
                -18979.334524339305,
                0.9999430599965313,
            ],
        ),
        (
            0.3,
            [
                -0.1325916517206535,
                -1.9383794480071916,
                -0.07347042298475379,
                -0.4664961377936742,
                0.31955529182416664,
            ],
        ),
        (
            9.0,
            [
                -0.00012626182916015112,
                -0.15088193411804196,
                -8.580102028613662e-06,
                -0.004274093069836153,
                0.004256932865778926,
            ],
        ),
        (
            9.5,
            [
                -0.00010896750693015401,
                -0.1436184294774121,
                -7.051784248335697e-06,
                -0.0038741824091051524,
                0.003860078840608481,
            ],
        ),
        (
            1000.0,
            [
                -1.246258731288594e-10,
                -0.0014985023708824238,
                -8.454404330409155e-14,
                -4.2356592266332606e-07,
                4.235657535752395e-07,
            ],
        ),
        (
            100000000.0,
            [
                -1.2499999625000009e-25,
                -1.4999999850000003e-08,
                -8.488263292037215e-34,
                -4.244131730901241e-17,
                4.244131730901241e-17,
            ],
        ),
    ];
    for (gap, v) in cases {
        let got = [
            cylinder_outer_slope(gap, 0.0),
            cylinder_outer_slope(gap, -3.0),
            sphere_outer_slope(gap, 0.0),
            sphere_outer_slope(gap, -1.0),
            sphere_hertz_slope(gap),
        ];
        for (g, e) in got.iter().zip(v) {
            assert!(rel(*g, e) < 1e-14, "gap {gap}: {g} vs {e}");
        }
    }
}

/// Limits of the outer slopes: the far-field loads (cylinder `2X u → F`, sphere
/// `(3π/4)X² u → F`), the stress intensity `K = lim (X − u)(X − 1)^{1/2}`, Hertz at the edge.
#[test]
fn outer_slope_limits() {
    for f in [-3.0, -1.0, 0.0, 0.5] {
        let x = 1e7;
        assert!((2.0 * x * cylinder_outer_slope(x - 1.0, f) - f).abs() < 1e-12);
        assert!((0.75 * PI * x * x * sphere_outer_slope(x - 1.0, f) - f).abs() < 1e-12);
        let gap = 1e-14;
        let kc = (1.0 + gap - cylinder_outer_slope(gap, f)) * gap.sqrt();
        let ks = (1.0 + gap - sphere_outer_slope(gap, f)) * gap.sqrt();
        assert!(rel(kc, cylinder_stress_intensity(f)) < 1e-6, "{kc}");
        assert!(rel(ks, sphere_stress_intensity(f)) < 1e-6, "{ks}");
    }
    assert!((sphere_hertz_slope(1e-16) - 1.0).abs() < 1e-7);
    // the JKR laws are the matching condition K_outer(F) = A S^{1/2}/π, in both directions
    for (s, f) in [(1e-4, 0.0), (1e-2, -2.0)] {
        let a = cylinder_jkr_adhesion(s, f);
        assert!(rel(a * s.sqrt() / PI, cylinder_stress_intensity(f)) < 1e-15);
        assert!((cylinder_jkr_load(s, a) - f).abs() < 1e-14);
        let a = sphere_jkr_adhesion(s, f);
        assert!(rel(a * s.sqrt() / PI, sphere_stress_intensity(f)) < 1e-15);
        assert!((sphere_jkr_load(s, a) - f).abs() < 1e-14);
    }
    // zero load: A S^{1/2} = π/2^{3/2} (eq. 11), (8/9)^{1/2} (eq. 16)
    assert!(rel(cylinder_jkr_adhesion(1.0, 0.0), PI / 8f64.sqrt()) < 1e-15);
    assert!(rel(sphere_jkr_adhesion(1.0, 0.0), (8.0f64 / 9.0).sqrt()) < 1e-15);
}

/// The JKR pull-off formulas: along the JKR family A = m S the physical load f ∝ F S^{-d} is
/// minimal at the returned S_c with F_c = −3 (cylinder, d = 2), −1 (sphere, d = 3); in physical
/// units ℓ_c³ = WR²/(2πμ) for the cylinder and f_c = −(3/2)πWR for the sphere.
#[test]
fn jkr_pull_off_closed_forms() {
    let m = 1e5;
    for (d, point, law) in [
        (
            2,
            cylinder_jkr_pull_off(m),
            &(|s: f64| cylinder_jkr_load(s, m * s)) as &dyn Fn(f64) -> f64,
        ),
        (3, sphere_jkr_pull_off(m), &|s: f64| {
            sphere_jkr_load(s, m * s)
        }),
    ] {
        let phi = |s: f64| law(s) / s.powi(d);
        let s = point.tension;
        assert!(phi(s) < phi(s * 1.001) && phi(s) < phi(s * 0.999));
        assert!((law(s) - point.load).abs() < 1e-12);
        assert_eq!(point.adhesion, m * s);
    }
    assert_eq!(cylinder_jkr_pull_off(m).load, CYLINDER_PULL_OFF_LOAD);
    assert_eq!(sphere_jkr_pull_off(m).load, SPHERE_PULL_OFF_LOAD);
    // a material: μ = 1e6 Pa, γ = 0.05 N/m, W = 0.08 J/m², R = 1e-3 m
    let (mu, gamma, w, r): (f64, f64, f64, f64) = (1e6, 0.05, 0.08, 1e-3);
    let m = 2.0 / PI * (2.0 * w).sqrt() * r * mu / gamma.powf(1.5);
    let ell = |s: f64| PI * gamma / (2.0 * mu * s);
    let lc = ell(cylinder_jkr_pull_off(m).tension);
    assert!(rel(lc.powi(3), w * r * r / (2.0 * PI * mu)) < 1e-12);
    let ls = ell(sphere_jkr_pull_off(m).tension);
    let f = 16.0 * mu * ls.powi(3) * SPHERE_PULL_OFF_LOAD / (3.0 * r);
    assert!(rel(f, -1.5 * PI * w * r) < 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Outer solutions against the solvers
// ---------------------------------------------------------------------------------------------

/// Away from the edge (X − 1 = 0.1 … 10 ≫ S) the full solutions approach the closed-form outer
/// slopes: relative difference below 5e-5 at S = 1e-6 (measured ≤ 3.9e-5), falling by a factor
/// 6 to 12 per decade of S (like S ln S). This verifies the outer formulas for both geometries
/// and the sphere solver's far field.
#[test]
fn outer_slopes_match_the_solvers() {
    fn check<G: OuterSolution>(g: G, loads: [f64; 3]) {
        for f in loads {
            let solve = |s: f64| {
                let p = elastocap::Problem::new(g, s, Condition::Load(f)).unwrap();
                elastocap::solve(&p, &elastocap::SolverOptions::for_geometry(&g)).unwrap()
            };
            let (s5, s6) = (solve(1e-5), solve(1e-6));
            for gap in [0.1, 1.0, 10.0] {
                let outer = g.outer_slope(gap, f);
                let d5 = rel(s5.evaluate_gap(gap).unwrap().slope, outer);
                let d6 = rel(s6.evaluate_gap(gap).unwrap().slope, outer);
                assert!(d6 < 5e-5, "{} F = {f}, gap {gap}: {d6:e}", g.name());
                assert!(
                    d5 / d6 > 6.0 && d5 / d6 < 12.0,
                    "{} F = {f}, gap {gap}: {d5:e} -> {d6:e}",
                    g.name()
                );
            }
        }
    }
    check(Cylinder, [0.0, -3.0, 0.5]);
    check(Sphere, [0.0, -1.0, 0.5]);
}

// ---------------------------------------------------------------------------------------------
// Stress intensities and the adhesion laws
// ---------------------------------------------------------------------------------------------

/// K_inner/K_outer → 1 as S → 0, at fixed load, with the rate a S ln S + O(S). The coefficient
/// follows from F = F_p + A F_h with F_p = 1 + β S ln S + O(S) and
/// F_h = −κ S^{1/2}(1 + α S ln S + O(S)): a = −α + β/(1 − F). The identified constants
/// β = −2/π², α = −1/(2π²) (cylinder; README) and β = −3/π², α = −1/π² (sphere) give
/// a = −(3 + F)/(2π²(1 − F)) and a = −(2 + F)/(π²(1 − F)); checked at three loads each, and
/// β for both geometries directly.
#[test]
fn stress_intensities_match_with_rate_s_ln_s() {
    let p2 = PI * PI;
    for f in [0.5, 0.0, -3.0] {
        let r = |s| matching(Cylinder, s, Condition::Load(f)).unwrap();
        let (r6, r5) = (r(1e-6), r(1e-5));
        assert!((r6.ratio - 1.0).abs() < 1e-5, "F = {f}: {}", r6.ratio);
        assert!(r6.error_estimate < 1e-3 * (r6.ratio - 1.0).abs());
        let (a, _) = s_log_s_fit(r6.ratio - 1.0, r5.ratio - 1.0);
        let expected = -(3.0 + f) / (2.0 * p2 * (1.0 - f));
        assert!(
            (a - expected).abs() < 1e-3 * expected.abs().max(0.1),
            "F = {f}: {a}"
        );
    }
    for f in [0.5, 0.0, -1.0] {
        let r = |s| matching(Sphere, s, Condition::Load(f)).unwrap();
        let (r6, r5) = (r(1e-6), r(1e-5));
        assert!((r6.ratio - 1.0).abs() < 1e-5, "F = {f}: {}", r6.ratio);
        let (a, _) = s_log_s_fit(r6.ratio - 1.0, r5.ratio - 1.0);
        let expected = -(2.0 + f) / (p2 * (1.0 - f));
        assert!(
            (a - expected).abs() < 1e-3 * expected.abs().max(0.1),
            "F = {f}: {a}"
        );
    }
    // β: the Hertz correction F(A = 0) − 1
    let hertz_c = |s| solve_cylinder(s, Condition::Adhesion(0.0)).unwrap().load - 1.0;
    let hertz_s = |s| solve_sphere(s, Condition::Adhesion(0.0)).unwrap().load - 1.0;
    let (bc, _) = s_log_s_fit(hertz_c(1e-6), hertz_c(1e-5));
    let (bs, _) = s_log_s_fit(hertz_s(1e-6), hertz_s(1e-5));
    assert!(rel(bc, -2.0 / p2) < 1e-3, "{bc}");
    assert!(rel(bs, -3.0 / p2) < 1e-3, "{bs}");
}

/// Eqs. 11/15/16 at zero load from the numerics: A S^{1/2} → π/2^{3/2} (cylinder) and
/// (8/9)^{1/2} (sphere), to 5e-6 at S = 1e-6.
#[test]
fn jkr_laws_at_zero_load() {
    let s = 1e-6;
    let ac = solve_cylinder(s, Condition::Load(0.0)).unwrap().adhesion;
    let asph = solve_sphere(s, Condition::Load(0.0)).unwrap().adhesion;
    assert!(rel(ac, cylinder_jkr_adhesion(s, 0.0)) < 5e-6, "{ac}");
    assert!(rel(asph, sphere_jkr_adhesion(s, 0.0)) < 5e-6, "{asph}");
}

/// φ(S) = F/S^d along the family A = m S, on the default grid of the geometry.
fn family_load<G: Geometry>(g: G, m: f64, s: f64, step: f64) -> f64 {
    let grid = GridOptions {
        step,
        ..GridOptions::default()
    };
    let r = Response::new(g, s, &grid).unwrap();
    r.load(m * s)
}

/// `(m, F_c)` at `S_c` as [`pull_off_at`] computes them, on a grid of `step` with a stencil of
/// step `delta` in `ln S` (a reference: finer in both).
fn stationary_point<G: Geometry + Copy>(
    g: G,
    d: i32,
    s_c: f64,
    step: f64,
    delta: f64,
) -> (f64, f64) {
    let grid = GridOptions {
        step,
        ..GridOptions::default()
    };
    let (mut fp, mut fh) = ([0.0; 5], [0.0; 5]);
    for (i, k) in (-2i32..=2).enumerate() {
        let r = Response::new(g, s_c * (f64::from(k) * delta).exp(), &grid).unwrap();
        (fp[i], fh[i]) = (r.nonadhesive_load(), r.load_per_adhesion());
    }
    let dx = |f: &[f64; 5]| (f[0] - 8.0 * f[1] + 8.0 * f[3] - f[4]) / (12.0 * delta);
    let d = f64::from(d);
    let m = (d * fp[2] - dx(&fp)) / (s_c * (dx(&fh) + (1.0 - d) * fh[2]));
    (m, fp[2] + m * s_c * fh[2])
}

fn check_pull_off<G: OuterSolution>(g: G, step: f64, f_c: f64, jkr_k: f64, coefficient: f64) {
    let d = g.load_exponent();
    let points: Vec<PullOff> = [1e-6, 1e-5, 1e-4]
        .iter()
        .map(|&s| pull_off_at(g, s).unwrap())
        .collect();
    for p in &points {
        let s = p.tension;
        // a minimum of the physical load f ∝ F S^{-d} along the family
        let phi = |x: f64| family_load(g, p.adhesion_per_tension, s * x, step) / (s * x).powi(d);
        assert!(phi(1.0) < phi(1.01) && phi(1.0) < phi(0.99), "S_c = {s}");
        assert!((phi(1.0) * s.powi(d) - p.load).abs() < 1e-12 * p.load.abs());
        // the adhesion law holds at pull-off too: K_inner = K_outer(F_c), A_c S_c^{1/2} → K
        assert!(rel(g.jkr_adhesion(s, p.load), p.adhesion) < 1e-5 * (s / 1e-6).sqrt() * 10.0);
        assert!(p.error_estimate < 1e-7, "{p:?}");
        // m and F_c within their estimates of a reference finer in the grid and the stencil
        let (m_ref, f_ref) = stationary_point(g, d, s, 0.6 * step, 0.005);
        assert!(
            (p.adhesion_per_tension - m_ref).abs() <= p.adhesion_per_tension_error
                && p.adhesion_per_tension_error < 1e-6 * m_ref,
            "S_c = {s}: m {} vs {m_ref} (error {:e})",
            p.adhesion_per_tension,
            p.adhesion_per_tension_error
        );
        assert!(
            (p.load - f_ref).abs() <= p.error_estimate,
            "S_c = {s}: F_c {} vs {f_ref} (error {:e})",
            p.load,
            p.error_estimate
        );
        // the JKR pull-off of the same material
        assert!(rel(p.jkr.tension, s) < 2.0 * s, "{p:?}");
    }
    let p6 = &points[0];
    assert!((p6.load - f_c).abs() < 2e-5, "{p6:?}");
    assert!(rel(p6.adhesion * p6.tension.sqrt(), jkr_k) < 1e-5);
    // F_c − F_c(JKR) = a S ln S + O(S), a = 6/π² (cylinder), 7/(3π²) (sphere): derived from
    // the expansions of F_p and F_h above
    let (a, _) = s_log_s_fit(points[0].load - f_c, points[1].load - f_c);
    assert!(rel(a, coefficient) < 3e-3, "{a} vs {coefficient}");
}

/// Pull-off of the cylinder under load control: the minimum of f ∝ F ℓ² along the material
/// family tends to F_c = −3 as the material's S_c → 0 (|F_c + 3| ≈ 1.05e-5 at S_c = 1e-6), with
/// A_c S_c^{1/2} → 2^{1/2}π (eq. 15 at F = −3).
#[test]
fn cylinder_pull_off_approaches_jkr() {
    let p2 = PI * PI;
    check_pull_off(Cylinder, 0.3, -3.0, 2f64.sqrt() * PI, 6.0 / p2);
}

/// Pull-off of the sphere: the minimum of f ∝ F ℓ³ tends to F_c = −1 (f_c = −(3/2)πWR), with
/// A_c S_c^{1/2} → 2^{5/2}/3 (eq. 16 at F = −1).
#[test]
fn sphere_pull_off_approaches_jkr() {
    let p2 = PI * PI;
    check_pull_off(Sphere, 0.2, -1.0, 32f64.sqrt() / 3.0, 7.0 / (3.0 * p2));
}

/// `pull_off(m)` (the library's one pull-off search, `physical::pull_off`, on a canonical
/// material of that `m`) reproduces the stationarity method `pull_off_at` (the collapse
/// module's earlier pull-off): at the `S_c` found by the search, `pull_off_at` gives back `m`
/// and `F_c` within the error estimates, for both geometries.
#[test]
fn pull_off_of_a_material() {
    for (g, m) in [
        (Model::half_space(Indenter::Cylinder), 1e6),
        (Model::half_space(Indenter::Cylinder), 3e3),
        (Model::half_space(Indenter::Sphere), 1e7),
        (Model::half_space(Indenter::Sphere), 2e3),
    ] {
        let p = pull_off(g, m).unwrap();
        assert_eq!(p.adhesion_per_tension, m);
        assert!(rel(p.adhesion, m * p.tension) < 1e-12, "{p:?}");
        let q = pull_off_at(g, p.tension).unwrap();
        // F is stationary in S along the family: the location error enters m to first order
        // and F_c only to second order
        assert!(rel(q.adhesion_per_tension, m) < 1e-6, "{p:?} {q:?}");
        let bound = p.error_estimate + q.error_estimate;
        assert!((q.load - p.load).abs() <= bound, "{p:?} {q:?}");
        assert!(p.error_estimate < 1e-8 * p.load.abs(), "{p:?}");
        assert!(rel(p.tension, p.jkr.tension) < 0.05);
        // and it is the physical pull-off of any material with that m
        let slope = 0.05;
        let gamma = 2.0 * slope / (PI * m) * 7.0;
        let material = Material::new(7.0, 1.0, gamma, 0.5 * slope * slope * gamma).unwrap();
        let f = elastocap::physical::pull_off(
            g.indenter,
            &material,
            elastocap::physical::Control::Load,
            &Default::default(),
        )
        .unwrap();
        let scale = material.load_scale(g.indenter, f.contact_size);
        assert!(
            (f.force / scale - p.load).abs() <= 2.0 * bound,
            "{f:?} {p:?}"
        );
    }
    assert!(pull_off(Cylinder, -1.0).is_err());
    assert!(pull_off(Cylinder, 1e-3).is_err()); // S_c would be ≫ 1
    assert!(pull_off_at(Cylinder, 1e-8).is_err());
}
