//! Prints the convergence table of the cylinder solver: error against the number of unknowns.
//! `cargo run --release -p elastocap --example convergence`
use elastocap::mesh::GridOptions;
use elastocap::solve::Response;
use elastocap::Cylinder;

fn main() {
    let reference_grid = GridOptions {
        step: 0.12,
        margin: 8.0,
        stretch: 0.5,
        reach: 60.0,
    };
    println!("| S | h | unknowns | error in F (A = 2) | rel. error in A (F = 0) |");
    println!("|---|---|---|---|---|");
    for s in [1e-6, 1e-3, 1.0, 1e3, 1e6] {
        let r = Response::new(Cylinder, s, &reference_grid).unwrap();
        let (f_ref, a_ref) = (r.load(2.0), r.adhesion(0.0));
        for h in [0.6, 0.5, 0.4, 0.3, 0.25, 0.2] {
            let g = GridOptions {
                step: h,
                ..GridOptions::default()
            };
            let q = Response::new(Cylinder, s, &g).unwrap();
            println!(
                "| {s:e} | {h} | {} | {:.1e} | {:.1e} |",
                q.unknowns(),
                (q.load(2.0) - f_ref).abs(),
                ((q.adhesion(0.0) - a_ref) / a_ref).abs()
            );
        }
    }
}
