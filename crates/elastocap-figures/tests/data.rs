//! The physics of the figures, checked on their data (not on pixels).

use elastocap::{collapse, similarity, solve_cylinder, Condition};
use elastocap_figures::*;
use std::f64::consts::PI;

/// Fig. 1: the surface follows the indenter inside the contact, leaves it at the edge with the
/// slope jump A, and decays far away (gauge H → 0); the stiff case is the JKR regime.
#[test]
fn fig1_profiles() {
    let d = fig1_data().unwrap();
    for p in [&d.stiff, &d.soft] {
        // symmetric, and on the indenter inside the contact
        let first = p.surface.first().unwrap();
        let last = p.surface.last().unwrap();
        assert_eq!(first.0, -last.0);
        assert_eq!(first.1, last.1);
        for &(x, h) in &p.surface {
            if x.abs() < 1.0 {
                assert!((h - (0.5 * x * x - p.indentation)).abs() < 1e-14, "{x}");
            } else {
                // outside, the surface lies below the indenter
                assert!(
                    h <= 0.5 * x * x - p.indentation + 1e-12,
                    "S={} X={x}",
                    p.tension
                );
            }
        }
        assert!((p.edge_height - (0.5 - p.indentation)).abs() < 1e-14);
        assert!(last.1.abs() < 0.05, "far field {}", last.1);
        // slope jump at the edge: u(1⁺) = 1 − A, from the zoom's first outside points
        let outside: Vec<_> = p.zoom_surface.iter().filter(|q| q.0 > 1.0).collect();
        let slope = (outside[1].1 - outside[0].1) / (outside[1].0 - outside[0].0);
        assert!(
            (slope - (1.0 - p.adhesion)).abs() < 0.02 * p.adhesion,
            "S={}: {slope} vs {}",
            p.tension,
            1.0 - p.adhesion
        );
    }
    // (a) is in the JKR regime: A S^{1/2} close to π/2^{3/2}; (b) is not
    let jkr = PI / 8f64.sqrt();
    assert!((d.stiff.adhesion * d.stiff.tension.sqrt() / jkr - 1.0).abs() < 0.02);
    assert!((d.soft.adhesion * d.soft.tension.sqrt() / jkr - 1.0).abs() > 0.3);
    assert!(d.stiff.tension < 0.05 && d.soft.tension >= 0.5);
    // the zoom window is the edge layer, a few S wide
    assert!((d.stiff.zoom.1 - d.stiff.zoom.0 - 8.0 * d.stiff.tension).abs() < 1e-12);
}

/// Fig. 2 meets both asymptotes: JKR 1/A = 2^{3/2} S^{1/2}/π at small S, and the liquid limit
/// 1/A → 1 (A = 1 + 1/S + …) at large S; the sweep covers S ∈ [1e-5, 1e3].
#[test]
fn fig2_asymptotes() {
    let d = fig2_data().unwrap();
    let first = d.points.first().unwrap();
    let last = d.points.last().unwrap();
    assert!(first.tension <= 1e-5 && last.tension >= 1e3);
    let jkr = |s: f64| 8f64.sqrt() * s.sqrt() / PI;
    // relative correction (3/(2π²)) S ln S: 2e-5 at S = 1e-5
    assert!((first.inverse_adhesion / jkr(first.tension) - 1.0).abs() < 1e-4);
    // liquid limit: A − 1 ≈ 1/S
    assert!((last.inverse_adhesion - 1.0).abs() < 2e-3);
    assert!(((last.adhesion - 1.0) * last.tension - 1.0).abs() < 0.01);
    // the plotted JKR line is the asymptote, the numerics lie below it and rise monotonically
    for &(s, y) in &d.jkr {
        assert!((y - jkr(s)).abs() < 1e-15 * y.max(1.0));
    }
    for w in d.points.windows(2) {
        assert!(w[1].inverse_adhesion > w[0].inverse_adhesion);
    }
    for p in &d.points {
        assert!(p.inverse_adhesion < jkr(p.tension) && p.inverse_adhesion < 1.0);
        assert!(p.error_estimate < 1e-9 * p.adhesion);
    }
    assert_eq!(d.profiles.len(), 4);
}

/// Fig. 3: the −3/2 law in its window, the logarithmic zone at the edge, the JKR stress of the
/// inset against the solver at S = 1e-6.
#[test]
fn fig3_power_law_and_log_zone() {
    let d = fig3_data().unwrap();
    assert_eq!(
        d.curves.iter().map(|c| c.tension).collect::<Vec<_>>(),
        TENSIONS.to_vec()
    );
    // The fitted slope of the plotted S = 1e-4 curve in S ≪ X − 1 ≪ 1 (X − 1 ∈ [1e-3, 1e-2]):
    // −1.531. The window is bounded on both sides by the corrections, the outer one
    // σ ∝ ξ^{-3/2}(1 − 4ξ + …) (from H₀' at zero load, ξ = X − 1) and the inner one
    // O(ln ζ/ζ); tolerance 0.04.
    assert!(
        (d.fitted_slope + 1.5).abs() < 0.04,
        "fitted slope {}",
        d.fitted_slope
    );
    // ... and the law is −3/2: at S = 1e-6 the same fit on [1e-4, 1e-3] gives −1.5045
    let sol = solve_cylinder(1e-6, Condition::Load(0.0)).unwrap();
    let pts: Vec<(f64, f64)> = elastocap::log_space(1e-4, 1e-3, 25)
        .into_iter()
        .map(|g| (g, sol.evaluate_gap(g).unwrap().stress))
        .collect();
    let slope = power_law_slope(&pts, 1e-4, 1e-3);
    assert!((slope + 1.5).abs() < 0.01, "S = 1e-6: {slope}");
    // the guide is exactly −3/2
    let g = &d.guide;
    let slope = (g[1].1 / g[0].1).ln() / (g[1].0 / g[0].0).ln();
    assert!((slope + 1.5).abs() < 1e-12);
    for c in &d.curves {
        // positive (plotted on log axes)
        assert!(c.points.iter().all(|p| p.1 > 0.0), "S={}", c.tension);
        // logarithmic zone: dσ/d ln(X − 1) → −(2/π) A at the edge (S u' ≈ −A ln(X − 1))
        let (a, b) = (c.points[0], c.points[6]);
        let rate = (b.1 - a.1) / (b.0 / a.0).ln();
        let expected = -2.0 / PI * c.adhesion;
        assert!(
            (rate / expected - 1.0).abs() < 0.02,
            "S={}: {rate} vs {expected}",
            c.tension
        );
    }
    // JKR contact stress of the inset against the solver at S = 1e-6, away from the edge
    let sol = solve_cylinder(1e-6, Condition::Load(0.0)).unwrap();
    for x in [0.0, 0.2, 0.4, 0.6, 0.8, 0.9] {
        let s = sol.evaluate(x).unwrap().stress;
        let j = jkr_stress(x);
        assert!((s - j).abs() < 1e-4 * j.abs().max(1.0), "X={x}: {s} vs {j}");
    }
    // zero load: −(1/π) ∫ σ dX over the contact vanishes for the JKR stress
    let n = 200_000;
    let integral: f64 = (0..n)
        .map(|i| {
            // X = sin θ removes the end-point singularity
            let t = (f64::from(i) + 0.5) / f64::from(n) * PI / 2.0;
            jkr_stress(t.sin()) * t.cos()
        })
        .sum::<f64>()
        * (PI / 2.0)
        / f64::from(n);
    assert!(integral.abs() < 1e-9, "{integral}");
    assert!(d.inset_jkr.iter().filter(|p| p.0 > 1.0).all(|p| p.1 == 0.0));
}

/// Fig. 4: the scaled profiles collapse on 𝓗'' within the deviation measured for the collapse
/// (`elastocap::collapse`, ≈ 1.87 S at the edge for the zero-load cylinder), which falls like S.
#[test]
fn fig4_collapse() {
    let d = fig4_data().unwrap();
    for &(z, h2) in &d.similarity {
        assert_eq!(h2, similarity::h2(z).unwrap());
    }
    let mut previous = 0.0;
    for c in &d.curves {
        let measured = collapse::collapse(c.tension, 121).unwrap();
        assert!(
            c.deviation <= 1.01 * measured.max_paper_stress_deviation + 1e-12,
            "S={}: {} vs collapse {}",
            c.tension,
            c.deviation,
            measured.max_paper_stress_deviation
        );
        assert!(
            c.deviation <= 2.0 * c.tension,
            "S={}: {}",
            c.tension,
            c.deviation
        );
        assert!(c.deviation > previous, "the deviation grows with S");
        previous = c.deviation;
        // the scaled stress is S u'/A: the stress of Fig. 3 times π/(2A)
        let p = solve_cylinder(c.tension, Condition::Load(0.0))
            .unwrap()
            .evaluate_gap(c.tension)
            .unwrap();
        let at_one = c
            .points
            .iter()
            .find(|q| (q.0 - 1.0).abs() < 1e-9)
            .expect("ζ = 1 is on the grid");
        assert!((at_one.1 - c.tension * p.curvature / c.adhesion).abs() < 1e-12);
    }
    // S = 1e-4 is on 𝓗'' to 0.2 % where 𝓗'' = O(1)
    let c = &d.curves[0];
    for &(z, v) in c.points.iter().filter(|q| q.0 >= 1e-2 && q.0 <= 1.0) {
        let h2 = similarity::h2(z).unwrap();
        assert!((v / h2 - 1.0).abs() < 2e-3, "ζ={z}: {v} vs {h2}");
    }
}

/// Fig. 5: the inner and outer solutions share the asymptote 1/(π ζ^{1/2}) (the matching
/// K = A S^{1/2}/π), the numerics follow 𝓗' on small scales and H₀' on large ones, and the
/// inset is the JKR law with pull-off at (−1, 1).
#[test]
fn fig5_matching() {
    let d = fig5_data().unwrap();
    assert_eq!(d.tension, 1e-4);
    // numerical pull-off close to the JKR value −3
    assert!(
        (d.cylinder_pull_off_load + 3.0).abs() < 0.02,
        "{}",
        d.cylinder_pull_off_load
    );
    assert!((d.cylinder_adhesion / d.cylinder_matched_adhesion - 1.0).abs() < 0.01);
    let asymptote = |z: f64| 1.0 / (PI * z.sqrt());
    // outer solutions: → the inner asymptote as X → 1 (ζ small at fixed S)
    for outer in [&d.cylinder_outer, &d.sphere_outer] {
        let (z, v) = outer[0];
        assert!(
            (v / asymptote(z) - 1.0).abs() < 1e-3,
            "{v} vs {}",
            asymptote(z)
        );
    }
    // inner solution: −𝓗' → 1/(π ζ^{1/2}) at large ζ
    let (z, v) = *d.similarity.last().unwrap();
    assert!((v / asymptote(z) - 1.0).abs() < 1e-4);
    assert!((d.similarity[0].1 - 1.0).abs() < 1e-3);
    // numerics: on 𝓗' for ζ ≤ 1 (up to X/A), on the cylinder's H₀'/A for ζ ≥ 1e3
    for ((&(z, num), &(_, inner)), &(_, outer)) in
        d.numerics.iter().zip(&d.similarity).zip(&d.cylinder_outer)
    {
        if z <= 1.0 {
            assert!((num - inner).abs() < 2.0 / d.cylinder_adhesion, "ζ={z}");
        }
        if z >= 1e3 {
            assert!((num / outer - 1.0).abs() < 0.02, "ζ={z}: {num} vs {outer}");
        }
    }
    // inset: the JKR law, minimum −1 at ℓ = ℓ_c
    assert_eq!(d.pull_off, (-1.0, 1.0));
    for &(f, l) in &d.jkr_law {
        assert!((f - jkr_sphere_load(l)).abs() < 1e-12, "ℓ/ℓc={l}: {f}");
        assert!(f >= -1.0 - 1e-12);
    }
    assert!((jkr_sphere_load(1.0) + 1.0).abs() < 1e-15);
}

/// The power-law fit recovers an exact power law.
#[test]
fn power_law_fit() {
    let pts: Vec<(f64, f64)> = (0..20)
        .map(|i| {
            let x = 10f64.powf(-3.0 + 0.1 * f64::from(i));
            (x, 7.0 * x.powf(-1.5))
        })
        .collect();
    assert!((power_law_slope(&pts, 1e-3, 1e-1) + 1.5).abs() < 1e-12);
}

/// Fig. 6 (the contact on a layer): thick layers reach the half-space, thin ones the JKR laws on
/// a thin layer (lubrication, Winkler), and a thicker layer always gives a larger contact; both
/// geometries. The pull-off panels: thick layers give the half-space's pull-off at each ω, a
/// thinner layer always pulls off at a larger force, and the thinnest approach the thin-layer
/// JKR laws (the gap to the law shrinks as the layer thins).
#[test]
fn fig6_layers() {
    use elastocap::model::layer::Base;
    use elastocap::Indenter;
    let d = fig6_data().unwrap();
    assert_eq!(d.curves.len(), 6);
    assert_eq!(d.sphere_curves.len(), 6);
    for (indenter, curves) in [
        (Indenter::Cylinder, &d.curves),
        (Indenter::Sphere, &d.sphere_curves),
    ] {
        for c in curves {
            let (t_last, last) = *c.points.last().unwrap();
            assert_eq!(t_last, 1e4);
            assert!(
                (last / c.half_space - 1.0).abs() < 1e-6,
                "{indenter:?} {} S {}: {last} vs {}",
                c.base,
                c.tension,
                c.half_space
            );
            for w in c.points.windows(2) {
                // to the solver's accuracy (1e-8; ~2e-9 at T = 1e4 on the incompressible layer)
                assert!(
                    w[1].1 >= w[0].1 * (1.0 - 1e-8),
                    "{indenter:?} {} S {}: {w:?}",
                    c.base,
                    c.tension
                );
            }
            if c.tension == LAYER_TENSIONS[0] {
                // T = 0.01: measured 4.3 % (cylinder) and 5.0 % (sphere) from the lubrication
                // law, 0.4 and 0.5 % from Winkler's
                let (t, v) = c.points[0];
                let (law, tol) = match (indenter, c.base) {
                    (Indenter::Cylinder, Base::Bonded) => {
                        (lubrication_inverse_adhesion(c.tension, t), 0.06)
                    }
                    (Indenter::Cylinder, Base::Sliding) => {
                        (winkler_inverse_adhesion(c.tension, t), 0.01)
                    }
                    (Indenter::Sphere, Base::Bonded) => {
                        (sphere_lubrication_inverse_adhesion(c.tension, t), 0.06)
                    }
                    (Indenter::Sphere, Base::Sliding) => {
                        (sphere_winkler_inverse_adhesion(c.tension, t), 0.01)
                    }
                };
                assert!(
                    (v / law - 1.0).abs() < tol,
                    "{indenter:?} {} T {t}: {v} vs {law}",
                    c.base
                );
            }
        }
    }
    assert_eq!(
        d.pull_off.len(),
        2 * 2 * PULL_OFF_OMEGAS.len(),
        "both geometries and bases per omega"
    );
    for c in &d.pull_off {
        let tag = format!("{:?} {} omega {}", c.indenter, c.base, c.omega);
        let (_, last) = *c.points.last().unwrap();
        // t = 30 l_*: the half-space to 1e-4 (measured)
        assert!(
            (last / c.half_space - 1.0).abs() < 1e-3,
            "{tag}: {last} vs {}",
            c.half_space
        );
        for w in c.points.windows(2) {
            assert!(w[1].1 < w[0].1 * (1.0 + 1e-8), "{tag}: {w:?}");
        }
        if c.omega == PULL_OFF_OMEGAS[0] {
            let gap = |i: usize| {
                let (r, v) = c.points[i];
                (v / thin_layer_pull_off_ratio(c.indenter, c.base, c.omega, r) - 1.0).abs()
            };
            assert!(
                gap(0) < gap(1) && gap(1) < gap(2),
                "{tag}: {} {} {}",
                gap(0),
                gap(1),
                gap(2)
            );
            // the cylinder's are close at t = 0.03 l_*: measured 0.9 % (bonded), 0.002 %
            // (sliding)
            if c.indenter == Indenter::Cylinder {
                assert!(gap(0) < 0.02, "{tag}: {}", gap(0));
            }
        }
    }
    // the thin-layer laws: the sphere's tend to 2 and 4/3 of the JKR force
    for thin in &d.thin_pull_off {
        if thin.indenter == Indenter::Sphere {
            let want = match thin.base {
                Base::Bonded => 2.0,
                Base::Sliding => 4.0 / 3.0,
            };
            for &(_, v) in &thin.points {
                assert!((v - want).abs() < 1e-12, "{v} vs {want}");
            }
        }
    }
}
