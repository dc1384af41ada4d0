//! The layers' pointwise profile estimates against a reference solved finer and wider, densely
//! (a wider scan than `tests/error_bars.rs` runs: docs/layers.md, "accuracy and estimate").
//!
//! ```text
//! cargo run --release -p elastocap --example profile_scan -- cylinder 0.01,0.1,1,10,1e4
//! cargo run --release -p elastocap --example profile_scan -- sphere 0.1,1,100
//! ```
//!
//! For each thickness number `T` given, five layers (bonded ν = 0.5, 0.45, 0.3; sliding ν = 0.3,
//! 0) × `S` ∈ {1e-4, 1e-2, 1, 1e2} × {`F = 0`, `A = 1/√S`}, 800 gaps (400 log-spaced in
//! `X − 1` ∈ [1e-8, 100], 400 uniform in [1.2T, 30T], the grid's uniform far region) × every
//! column (H, u, H'', σ): a value counts as outside when its difference to the reference
//! (`SolverOptions::reference`) exceeds its estimate and the reference's together (as in
//! `tests/error_bars.rs`). Prints the cases with values outside, then the count and the median
//! estimate/true. Session 16 (2026-12-24): cylinder 588 800 values, sphere 352 000, none
//! outside (medians 4.7e2 and 7.9e3); about 13 and 12 minutes.

use elastocap::model::layer::Base;
use elastocap::{solve, Condition, Model, Problem, SolverOptions, Substrate};

mod scan_args;

fn main() {
    let (indenter, thicknesses) = scan_args::indenter_and_thicknesses("profile_scan");
    let layers = [
        (Base::Bonded, 0.5),
        (Base::Bonded, 0.45),
        (Base::Bonded, 0.3),
        (Base::Sliding, 0.3),
        (Base::Sliding, 0.0),
    ];
    let (mut checked, mut outside, mut ratios) = (0usize, 0usize, Vec::new());
    for &t in &thicknesses {
        for (base, poisson) in layers {
            for s in [1e-4f64, 1e-2, 1.0, 1e2] {
                let substrate = match Substrate::layer(t, base, poisson) {
                    Ok(v) => v,
                    Err(e) => {
                        println!("skip T={t:e} {base:?} nu={poisson}: {e}");
                        continue;
                    }
                };
                let model = Model {
                    indenter,
                    substrate,
                };
                for condition in [Condition::Load(0.0), Condition::Adhesion(1.0 / s.sqrt())] {
                    let tag = format!("T={t:e} {base:?} nu={poisson} S={s:e} {condition:?}");
                    let problem = match Problem::new(model, s, condition) {
                        Ok(p) => p,
                        Err(e) => {
                            println!("skip {tag}: {e}");
                            continue;
                        }
                    };
                    let options = SolverOptions::for_geometry(&model);
                    let (fine, reference) = match (
                        solve(&problem, &options),
                        solve(&problem, &options.reference()),
                    ) {
                        (Ok(f), Ok(r)) => (f, r),
                        (Err(e), _) | (_, Err(e)) => {
                            println!("skip {tag}: {e}");
                            continue;
                        }
                    };
                    let near = (0..400).map(|i| 10f64.powf(-8.0 + 10.0 * i as f64 / 399.0));
                    let far = (0..400).map(|i| 1.2 * t + 28.8 * t * i as f64 / 399.0);
                    let (mut out_here, mut worst) = (0usize, (0.0f64, String::new()));
                    for gap in near.chain(far) {
                        let (Ok(q), Ok(r)) = (fine.evaluate_gap(gap), reference.evaluate_gap(gap))
                        else {
                            continue;
                        };
                        let (e, re) = (fine.evaluate_error(&q), reference.evaluate_error(&r));
                        let columns = [
                            ("H", q.height, r.height, e.height, re.height),
                            ("u", q.slope, r.slope, e.slope, re.slope),
                            ("H''", q.curvature, r.curvature, e.curvature, re.curvature),
                            ("stress", q.stress, r.stress, e.stress, re.stress),
                        ];
                        for (name, v, w, estimate, allowance) in columns {
                            let err = (v - w).abs();
                            checked += 1;
                            if err > estimate + allowance {
                                out_here += 1;
                            }
                            let ratio = err / (estimate + allowance).max(f64::MIN_POSITIVE);
                            if ratio > worst.0 {
                                worst = (
                                    ratio,
                                    format!("X-1={gap:.4e} {name}: error {err:.2e} estimate {estimate:.2e}"),
                                );
                            }
                            if err > 0.0 {
                                ratios.push(estimate / err);
                            }
                        }
                    }
                    outside += out_here;
                    if out_here > 0 {
                        println!(
                            "OUTSIDE {tag}: {out_here} values, worst {:.2} at {}",
                            worst.0, worst.1
                        );
                    }
                }
            }
        }
    }
    ratios.sort_by(f64::total_cmp);
    let median = ratios.get(ratios.len() / 2).copied().unwrap_or(f64::NAN);
    println!("{checked} checked, {outside} outside their estimate and the reference's, median estimate/true {median:.3e}");
}
