use elastocap::{solve, Condition, Indenter, Model, Problem, SolverOptions};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let s: f64 = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(1e-6);
    let n: usize = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(200);
    let model = Model::from(Indenter::Sphere);
    let o = SolverOptions::for_geometry(&model);
    let mut acc = 0.0;
    for k in 0..n {
        let f = 1.0 + 0.001 * k as f64;
        let r = solve(
            &Problem::new(model, s * f, Condition::Load(0.0)).unwrap(),
            &o,
        )
        .unwrap();
        acc += r.adhesion;
        if k == 0 {
            eprintln!("unknowns {}", r.unknowns());
        }
    }
    println!("{acc}");
}
