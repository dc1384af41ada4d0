//! Prints the tables of `docs/collapse-and-matching.md`: the numerical solution of eq. 13 against
//! the closed form, the collapse deviation against S, and the matching to the outer solutions.
//!
//! `cargo run --release -p elastocap --example collapse_matching`
use elastocap::asymptotics::{cylinder_outer_slope, inner_stress_intensity};
use elastocap::collapse::{
    collapse_with, fit_power_law, matching, pull_off_at, CollapseData, CollapseOptions,
    OuterSolution,
};
use elastocap::edge::{edge_grid_options, solve_edge_layer, solve_edge_layer_with};
use elastocap::solve::SolverOptions;
use elastocap::{similarity, solve, Condition, Cylinder, Geometry, Problem, Sphere};
use std::f64::consts::PI;

fn edge_layer() {
    println!("## 1. Eq. 13 from the contact solver (EdgeLayer) vs the closed form\n");
    let t = std::time::Instant::now();
    let sol = solve_edge_layer().unwrap();
    println!(
        "solve: {} unknowns, {:.1} ms (fine + coarse grid)\n",
        sol.solution().unknowns(),
        t.elapsed().as_secs_f64() * 1e3
    );
    println!("| ζ | 𝓗' (numerics) | abs. error | rel. error | 𝓗'' (numerics) | abs. error | rel. error |");
    println!("|---|---|---|---|---|---|---|");
    let (mut w1, mut w2, mut a1, mut a2) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for i in 0..=160 {
        let z = 10f64.powf(-8.0 + 0.1 * i as f64);
        let p = sol.evaluate(z).unwrap();
        let r = similarity::evaluate(z).unwrap();
        let (e1, e2) = ((p.h1 - r.h1).abs(), (p.h2 - r.h2).abs());
        (a1, a2) = (a1.max(e1), a2.max(e2));
        (w1, w2) = (w1.max(e1 / r.h1.abs()), w2.max(e2 / r.h2));
        if i % 10 == 0 {
            println!(
                "| 1e{} | {:.15e} | {e1:.1e} | {:.1e} | {:.15e} | {e2:.1e} | {:.1e} |",
                -8 + i / 10,
                p.h1,
                e1 / r.h1.abs(),
                p.h2,
                e2 / r.h2
            );
        }
    }
    println!("\nmax over 161 points in [1e-8, 1e8]: |Δ𝓗'| = {a1:.1e} (relative {w1:.1e}), |Δ𝓗''| = {a2:.1e} (relative {w2:.1e})\n");
    let options = SolverOptions {
        grid: edge_grid_options(),
        ..SolverOptions::default()
    };
    println!("| p | ∫𝓗' e^(−pζ) dζ (numerics) | relative difference to laplace_h1 |");
    println!("|---|---|---|");
    for p in [1e-3, 1.0, 1e3] {
        let s = solve_edge_layer_with(&options, p).unwrap();
        let exact = similarity::laplace_h1(p).unwrap();
        println!(
            "| {p:e} | {:.16e} | {:.1e} |",
            s.laplace_transform(),
            ((s.laplace_transform() - exact) / exact).abs()
        );
    }
    let c = sol.evaluate(1e-12).unwrap().h2 + 1e-12f64.ln();
    println!(
        "\nnear-edge constant from the numerics, 𝓗''(1e-12) + ln 1e-12 = {c:.12} (1 − γ − ln π = {:.12})",
        similarity::log_constant()
    );
    println!(
        "far-field coefficient from the numerics, −π√ζ 𝓗'(ζ) at ζ = 1e8: {:.12}\n",
        sol.far_field_coefficient(1e8).unwrap()
    );
}

fn collapse_table<G: Geometry>(g: G) -> Vec<CollapseData> {
    println!(
        "### {}, zero load, ζ ∈ [1e-3, 1e3] (121 points)\n",
        g.name()
    );
    println!("| S | A | max\\|S(u'−1)/A − 𝓗''\\| | ÷S | local exponent | max\\|Su'/A − 𝓗''\\| | max\\|(u−X)/A − 𝓗'\\| | ÷S | local exponent | numerical error (stress, slope) |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let mut out: Vec<CollapseData> = Vec::new();
    for k in 0..=12 {
        let s = 10f64.powf(-6.0 + 0.5 * k as f64);
        let d = collapse_with(g, s, &CollapseOptions::default()).unwrap();
        let local = |f: &dyn Fn(&CollapseData) -> f64| match out.last() {
            Some(prev) => format!("{:.3}", (f(&d) / f(prev)).ln() / (s / prev.tension).ln()),
            None => "–".into(),
        };
        println!(
            "| {s:.2e} | {:.5} | {:.3e} | {:.3} | {} | {:.3e} | {:.3e} | {:.2} | {} | {:.0e}, {:.0e} |",
            d.adhesion,
            d.max_stress_deviation,
            d.max_stress_deviation / s,
            local(&|x| x.max_stress_deviation),
            d.max_paper_stress_deviation,
            d.max_slope_deviation,
            d.max_slope_deviation / s,
            local(&|x| x.max_slope_deviation),
            d.max_stress_error,
            d.max_slope_error
        );
        out.push(d);
    }
    let fit = |f: &dyn Fn(&CollapseData) -> f64| {
        let x: Vec<f64> = out[..5].iter().map(|d| d.tension).collect();
        let y: Vec<f64> = out[..5].iter().map(f).collect();
        fit_power_law(&x, &y).unwrap()
    };
    let (fs, fp, fl) = (
        fit(&|d| d.max_stress_deviation),
        fit(&|d| d.max_paper_stress_deviation),
        fit(&|d| d.max_slope_deviation),
    );
    println!(
        "\nleast-squares fit over S ∈ [1e-6, 1e-4]: stress ∝ S^{:.4} (prefactor {:.4}), paper form ∝ S^{:.4}, slope ∝ S^{:.4} (prefactor {:.2})\n",
        fs.exponent, fs.prefactor, fp.exponent, fl.exponent, fl.prefactor
    );
    out
}

fn composite() {
    println!("### Composite expansion u₀(X) + A𝓗'(ζ) + K(X−1)^(−1/2), K = A S^(1/2)/π (cylinder, F = 0)\n");
    println!("| S | max over X−1 ∈ [1e-3 S, 10] of \\|u − u_composite\\|/A |");
    println!("|---|---|");
    for s in [1e-6, 1e-5, 1e-4, 1e-3, 1e-2] {
        let sol = solve(
            &Problem::cylinder(s, Condition::Load(0.0)).unwrap(),
            &SolverOptions::default(),
        )
        .unwrap();
        let a = sol.adhesion;
        let k = inner_stress_intensity(s, a);
        let lo = (1e-3 * s).ln();
        let hi = 10f64.ln();
        let mut worst = 0.0f64;
        for i in 0..=200 {
            let gap = (lo + (hi - lo) * i as f64 / 200.0).exp();
            let u = sol.evaluate_gap(gap).unwrap().slope;
            let comp = cylinder_outer_slope(gap, 0.0)
                + a * similarity::h1(gap / s).unwrap()
                + k / gap.sqrt();
            worst = worst.max((u - comp).abs() / a);
        }
        println!("| {s:.0e} | {worst:.2e} |");
    }
    println!();
}

fn outer_vs_solver<G: OuterSolution>(g: G, loads: [f64; 3]) {
    println!(
        "### {}: relative difference of u to the outer slope H₀'(X; F)\n",
        g.name()
    );
    println!("| F | X − 1 | S = 1e-4 | S = 1e-5 | S = 1e-6 |");
    println!("|---|---|---|---|---|");
    for f in loads {
        let sols: Vec<_> = [1e-4, 1e-5, 1e-6]
            .iter()
            .map(|&s| {
                solve(
                    &Problem::new(g, s, Condition::Load(f)).unwrap(),
                    &SolverOptions::for_geometry(&g),
                )
                .unwrap()
            })
            .collect();
        for gap in [0.1, 1.0, 10.0] {
            let o = g.outer_slope(gap, f);
            let d: Vec<String> = sols
                .iter()
                .map(|s| format!("{:.2e}", (s.evaluate_gap(gap).unwrap().slope - o) / o))
                .collect();
            println!("| {f} | {gap} | {} |", d.join(" | "));
        }
    }
    println!();
}

fn matching_table() {
    println!("### K_inner/K_outer − 1 at fixed load\n");
    println!("| S | cylinder F = 0 | cylinder F = −3 | sphere F = 0 | sphere F = −1 |");
    println!("|---|---|---|---|---|");
    for k in 0..=5 {
        let s = 10f64.powi(-6 + k);
        let r = |m: f64| format!("{:.4e}", m - 1.0);
        println!(
            "| {s:.0e} | {} | {} | {} | {} |",
            r(matching(Cylinder, s, Condition::Load(0.0)).unwrap().ratio),
            r(matching(Cylinder, s, Condition::Load(-3.0)).unwrap().ratio),
            r(matching(Sphere, s, Condition::Load(0.0)).unwrap().ratio),
            r(matching(Sphere, s, Condition::Load(-1.0)).unwrap().ratio),
        );
    }
    println!();
}

fn pull_off_table<G: OuterSolution>(g: G, f_jkr: f64) {
    println!(
        "### {}: pull-off under load control (minimum of f ∝ F S^(−{}) along A = m S)\n",
        g.name(),
        g.load_exponent()
    );
    println!("| S_c | m = A/S | F_c | F_c − ({f_jkr}) | ÷(S_c ln S_c) | A_c S_c^(1/2) | S_c/S_c(JKR) − 1 | error estimate of F_c |");
    println!("|---|---|---|---|---|---|---|---|");
    for k in 0..=5 {
        let s = 10f64.powi(-6 + k);
        let p = pull_off_at(g, s).unwrap();
        println!(
            "| {s:.0e} | {:.6e} | {:.10} | {:.4e} | {:.4} | {:.7} | {:.2e} | {:.0e} |",
            p.adhesion_per_tension,
            p.load,
            p.load - f_jkr,
            (p.load - f_jkr) / (s * s.ln()),
            p.adhesion * s.sqrt(),
            s / p.jkr.tension - 1.0,
            p.error_estimate
        );
    }
    println!();
}

fn main() {
    edge_layer();
    println!("## 2. Collapse\n");
    collapse_table(Cylinder);
    collapse_table(Sphere);
    println!("## 3. Matching\n");
    outer_vs_solver(Cylinder, [0.0, -3.0, 0.5]);
    outer_vs_solver(Sphere, [0.0, -1.0, 0.5]);
    composite();
    matching_table();
    pull_off_table(Cylinder, -3.0);
    pull_off_table(Sphere, -1.0);
    println!(
        "JKR limits: √2π = {:.7}, 2^(5/2)/3 = {:.7}",
        2f64.sqrt() * PI,
        32f64.sqrt() / 3.0
    );
}
