//! A small workload for profiling (`valgrind --tool=callgrind`): one sphere solve at S = 1e-3,
//! F = 0 with its error estimate (the default options of the geometry), and optionally a
//! cylinder solve. `cargo run --release -p elastocap --example profile_solve [sphere|cylinder] [S]`.

use elastocap::{solve, Condition, Cylinder, Problem, SolverOptions, Sphere};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let which = args.get(1).map(String::as_str).unwrap_or("sphere");
    let s: f64 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(1e-3);
    let reps: usize = args.get(3).and_then(|a| a.parse().ok()).unwrap_or(1);
    for _ in 0..reps {
        let a = match which {
            "cylinder" => {
                solve(
                    &Problem::cylinder(s, Condition::Load(0.0)).unwrap(),
                    &SolverOptions::for_geometry(&Cylinder),
                )
                .unwrap()
                .adhesion
            }
            _ => {
                solve(
                    &Problem::sphere(s, Condition::Load(0.0)).unwrap(),
                    &SolverOptions::for_geometry(&Sphere),
                )
                .unwrap()
                .adhesion
            }
        };
        println!("{which} S = {s:e}: A = {a:.17e}");
        if which == "check" {
            for s in [1e-6, 1e-3, 1.0, 1e3] {
                for (name, sol) in [
                    (
                        "sphere",
                        solve(
                            &Problem::new(
                                elastocap::Model::from(elastocap::Indenter::Sphere),
                                s,
                                Condition::Load(0.0),
                            )
                            .unwrap(),
                            &SolverOptions::for_geometry(&Sphere),
                        )
                        .unwrap(),
                    ),
                    (
                        "cylinder",
                        solve(
                            &Problem::new(
                                elastocap::Model::from(elastocap::Indenter::Cylinder),
                                s,
                                Condition::Adhesion(1.0),
                            )
                            .unwrap(),
                            &SolverOptions::for_geometry(&Cylinder),
                        )
                        .unwrap(),
                    ),
                ] {
                    let p = sol.evaluate(0.0).unwrap();
                    let e = sol.evaluate_error(&p);
                    println!(
                        "{name} {s:e}: A {:e} F {:e} err {:e} ind {:e} h_err {:e} sigma0 {:e}",
                        sol.adhesion,
                        sol.load,
                        sol.error_estimate,
                        sol.indentation(),
                        e.height,
                        p.stress
                    );
                }
            }
        }
    }
}
