//! The layers' scalar results against a reference solved finer and wider, by hand (a wider scan
//! than the tests run: docs/layers.md, "accuracy and estimate").
//!
//! ```text
//! cargo run --release -p elastocap --example layer_scan -- cylinder 1e4,1e3,1e2,10,1,0.1,0.03,0.015,0.01
//! cargo run --release -p elastocap --example layer_scan -- sphere 1e4,1e2,1,0.1,0.03,0.01
//! ```
//!
//! For each thickness number `T` given, five layers (bonded ν = 0.5, 0.45, 0.3, 0; sliding) ×
//! `S` ∈ {1e-4, 1e-2, 1, 1e2, 1e4} × {`F = 0`, `A = 1`}: the computed number (`A` or `F`), its
//! difference to the reference (`SolverOptions::reference`: half the step, margin + 3, tails
//! reaching 10 further), its error estimate and their ratio (`OUTSIDE` above 1). Combinations
//! beyond the supported range are listed as skipped with the solver's message.

use elastocap::model::layer::Base;
use elastocap::{solve, Condition, Model, Problem, SolverOptions, Substrate};

mod scan_args;

fn main() {
    let (indenter, thicknesses) = scan_args::indenter_and_thicknesses("layer_scan");
    let layers = [
        (0.5, Base::Bonded),
        (0.45, Base::Bonded),
        (0.3, Base::Bonded),
        (0.0, Base::Bonded),
        (0.5, Base::Sliding),
    ];
    let (mut worst, mut worst_relative, mut checked, mut outside) = (0.0f64, 0.0f64, 0, 0);
    for &t in &thicknesses {
        for &(nu, base) in &layers {
            for s in [1e-4, 1e-2, 1.0, 1e2, 1e4] {
                for condition in [Condition::Load(0.0), Condition::Adhesion(1.0)] {
                    let case = format!("T={t:e} nu={nu} {base} S={s:e} {condition:?}");
                    let substrate = match Substrate::layer(t, base, nu) {
                        Ok(s) => s,
                        Err(e) => {
                            println!("skip {case}: {e}");
                            continue;
                        }
                    };
                    let model = Model {
                        indenter,
                        substrate,
                    };
                    let options = SolverOptions::for_geometry(&model);
                    let solved = Problem::new(model, s, condition)
                        .and_then(|p| Ok((solve(&p, &options)?, solve(&p, &options.reference())?)));
                    let (sol, reference) = match solved {
                        Ok(pair) => pair,
                        Err(e) => {
                            println!("skip {case}: {e}");
                            continue;
                        }
                    };
                    let (v, r) = match condition {
                        Condition::Load(_) => (sol.adhesion, reference.adhesion),
                        Condition::Adhesion(_) => (sol.load, reference.load),
                    };
                    let error = (v - r).abs();
                    let ratio = error / sol.error_estimate;
                    checked += 1;
                    worst = worst.max(ratio);
                    worst_relative = worst_relative.max(error / v.abs());
                    if ratio > 1.0 {
                        outside += 1;
                    }
                    println!(
                        "{case}: value {v:.12e} error {error:.2e} estimate {:.2e} relative {:.2e} \
                         ratio {ratio:.3} (reference's estimate {:.2e}){}",
                        sol.error_estimate,
                        error / v.abs(),
                        reference.error_estimate,
                        if ratio > 1.0 { "  OUTSIDE" } else { "" }
                    );
                }
            }
        }
    }
    println!(
        "{checked} checked, {outside} outside their estimate, worst error/estimate {worst:.3}, \
         worst relative error {worst_relative:.2e}"
    );
}
