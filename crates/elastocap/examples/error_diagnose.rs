//! Diagnosis of the error battery: for every value outside its estimate, the true error
//! against two references (finer and wider; and finer and wider still), and the part of the
//! error due to each grid parameter (fine solution against solves that change only the step,
//! only the margin, only the reach). `cargo run --release -p elastocap --example error_diagnose`.

use elastocap::mesh::GridOptions;
use elastocap::{solve, Condition, Geometry, Indenter, Model, Problem, Solution, SolverOptions};

fn with(model: &Model, f: impl Fn(&mut GridOptions)) -> SolverOptions {
    let mut o = SolverOptions::for_geometry(model);
    f(&mut o.grid);
    o
}

fn main() {
    let only: Option<String> = std::env::args().nth(1);
    let tensions: Vec<f64> = (0..10)
        .map(|i| 10f64.powf(-6.0 + 12.0 * i as f64 / 9.0))
        .collect();
    let gaps: Vec<f64> = (0..43)
        .map(|i| 10f64.powf(-10.0 + 18.0 * i as f64 / 42.0))
        .collect();
    let inside = [0.0, 0.3, 0.9, 0.999];
    for indenter in Indenter::ALL {
        let model = Model::half_space(indenter);
        if only.as_deref().is_some_and(|o| o != model.name()) {
            continue;
        }
        let mut counts = std::collections::BTreeMap::<String, usize>::new();
        for &s in &tensions {
            let jkr = 1.0 / s.sqrt();
            for condition in [
                Condition::Adhesion(0.0),
                Condition::Adhesion(jkr),
                Condition::Load(0.0),
                Condition::Load(-0.5),
            ] {
                let p = Problem::new(model, s, condition).unwrap();
                let Ok(fine) = solve(&p, &SolverOptions::for_geometry(&model)) else {
                    continue;
                };
                let f0 = SolverOptions::for_geometry(&model).grid;
                let sol = |o: SolverOptions| solve(&p, &o).unwrap();
                let reference = sol(with(&model, |g| {
                    g.step *= 0.5;
                    g.margin += 3.0;
                    g.reach += 10.0
                }));
                let reference3 = sol(with(&model, |g| {
                    g.step /= 3.0;
                    g.margin += 6.0;
                    g.reach += 25.0
                }));
                let step_only = sol(with(&model, |g| g.step /= 3.0));
                let margin_only = sol(with(&model, |g| g.margin += 6.0));
                let reach_only = sol(with(&model, |g| g.reach += 25.0));
                let (a, b) = (fine.response().grid().map.a, fine.response().grid().map.b);
                let mut points: Vec<_> =
                    inside.iter().map(|&x| fine.evaluate(x).unwrap()).collect();
                points.extend(gaps.iter().map(|&g| fine.evaluate_gap(g).unwrap()));
                let at = |x: &Solution<Model>, q: &elastocap::ProfilePoint| {
                    if q.x < 1.0 {
                        x.evaluate(q.x).unwrap()
                    } else {
                        x.evaluate_gap(q.gap).unwrap()
                    }
                };
                let _ = f0;
                for q in points {
                    let e = fine.evaluate_error(&q);
                    let region = if q.x < 1.0 {
                        "inside"
                    } else if q.gap.ln() < a {
                        "left-tail"
                    } else if q.gap.ln() <= b {
                        "window"
                    } else {
                        "right-tail"
                    };
                    let r = at(&reference, &q);
                    let r3 = at(&reference3, &q);
                    let cs = at(&step_only, &q);
                    let cm = at(&margin_only, &q);
                    let cr = at(&reach_only, &q);
                    type Get = fn(&elastocap::ProfilePoint) -> f64;
                    let cols: [(&str, Get, f64); 4] = [
                        ("H", |p| p.height, e.height),
                        ("u", |p| p.slope, e.slope),
                        ("H2", |p| p.curvature, e.curvature),
                        ("stress", |p| p.stress, e.stress),
                    ];
                    for (name, get, est) in cols {
                        let v = get(&q);
                        let err = (v - get(&r)).abs();
                        if err > est {
                            let parts = [
                                (v - get(&cs)).abs(),
                                (v - get(&cm)).abs(),
                                (v - get(&cr)).abs(),
                            ];
                            let names = ["step", "margin", "reach"];
                            let mut imax = 0;
                            for i in 1..3 {
                                if parts[i] > parts[imax] {
                                    imax = i;
                                }
                            }
                            let sum: f64 = parts.iter().sum();
                            let src = if sum < 0.3 * err {
                                "other"
                            } else {
                                names[imax]
                            };
                            *counts.entry(format!("{region} {name} {src}")).or_default() += 1;
                            println!(
                                "{} S={s:.1e} {condition:?} X-1={:.2e} {region} {name}: v={v:.6e} err={err:.2e} est={est:.2e} ratio={:.1} | r-r3={:.2e} | step {:.2e} margin {:.2e} reach {:.2e}",
                                model.name(),
                                q.gap,
                                err / est,
                                (get(&r) - get(&r3)).abs(),
                                parts[0],
                                parts[1],
                                parts[2]
                            );
                        }
                    }
                }
            }
        }
        println!("{} counts:", model.name());
        for (k, v) in &counts {
            println!("  {k}: {v}");
        }
    }
}
