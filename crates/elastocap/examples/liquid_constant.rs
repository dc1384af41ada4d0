//! The constant `c` of the cylinder's liquid asymptote `F_p = (4/π²)(S + 2 ln S + c) + …`
//! (`elastocap::physical::CYLINDER_LIQUID_CONSTANT`), reproduced inside the solver's range.
//!
//! `g(S) = (π²/4) F_p(S) − S − 2 ln S` tends to `c` with corrections of order `ln² S / S`; a least
//! squares fit of `g` on `{1, ln² S/S, ln S/S, 1/S}` and the same over `S²` on `S ∈ [S_lo, 1e6]` gives `c`, on two
//! grids (the default step and a finer one) and two ranges of S, so that the spread of the four
//! estimates is the error. The same for `F_h = −(4/π²)(S + 2 ln S + c − 1)`, whose `c` must agree.
//! `cargo run --release -p elastocap --example liquid_constant`.

use elastocap::mesh::GridOptions;
use elastocap::physical::CYLINDER_LIQUID_CONSTANT;
use elastocap::solve::Response;
use elastocap::Cylinder;
use std::f64::consts::PI;

/// Number of basis functions.
const K: usize = 7;

/// Least squares on the basis `{1, ln²S/S, ln S/S, 1/S, ln²S/S², ln S/S², 1/S²}`; returns the
/// constant term.
fn fit(points: &[(f64, f64)]) -> f64 {
    let basis = |s: f64| {
        let l = s.ln();
        let q = 1.0 / (s * s);
        [1.0, l * l / s, l / s, 1.0 / s, l * l * q, l * q, q]
    };
    // least squares by the SVD of nalgebra (a dependency of the library)
    let rows: Vec<f64> = points.iter().flat_map(|&(s, _)| basis(s)).collect();
    let a = nalgebra::DMatrix::from_row_slice(points.len(), K, &rows);
    let g = nalgebra::DVector::from_iterator(points.len(), points.iter().map(|p| p.1));
    let x = a.svd(true, true).solve(&g, 1e-14).expect("least squares");
    x[0]
}

fn main() {
    let mut estimates = Vec::new();
    for step in [0.3, 0.2] {
        let grid = GridOptions {
            step,
            ..GridOptions::default()
        };
        for s_lo in [1e2f64, 1e3] {
            let n = 40;
            let (mut gp, mut gh) = (Vec::new(), Vec::new());
            for i in 0..n {
                let s = s_lo * (1e6 / s_lo).powf(i as f64 / (n - 1) as f64);
                let r = Response::new(Cylinder, s, &grid).expect("solve");
                let base = s + 2.0 * s.ln();
                gp.push((s, 0.25 * PI * PI * r.nonadhesive_load() - base));
                gh.push((s, -0.25 * PI * PI * r.load_per_adhesion() - base + 1.0));
            }
            let (cp, ch) = (fit(&gp), fit(&gh));
            println!(
                "step {step}, S in [{s_lo:e}, 1e6]: c from F_p = {cp:.10}, from F_h = {ch:.10}"
            );
            estimates.extend([cp, ch]);
        }
    }
    let mean = estimates.iter().sum::<f64>() / estimates.len() as f64;
    let spread = estimates
        .iter()
        .map(|e| (e - mean).abs())
        .fold(0.0, f64::max);
    println!("c = {mean:.10} +- {spread:.1e} (spread of the estimates)");
    println!(
        "library constant {CYLINDER_LIQUID_CONSTANT}: difference {:.1e}",
        (CYLINDER_LIQUID_CONSTANT - mean).abs()
    );
}
