use elastocap::{solve_cylinder, Condition};
fn main() {
    for s in [1e-6, 1e-3, 1.0, 1e3, 1e6] {
        let a = solve_cylinder(s, Condition::Load(0.0)).unwrap();
        let f = solve_cylinder(s, Condition::Adhesion(3.0)).unwrap();
        println!("S={s:e} A(F=0)={:.15} est={:.1e} N={} decay={:.1e} | F(A=3)={:.15} est={:.1e} indent={:.12} {:.12}",
            a.adhesion, a.error_estimate, a.unknowns(), a.decay_residual, f.load, f.error_estimate, a.indentation(), f.indentation());
        for gap in [1e-3, 1.0, 1e3, 1e6] {
            let p = a.evaluate_gap(gap).unwrap();
            println!("   gap {gap:e}: H={:.12e} u={:.12e} u'={:.6e} sigma={:.6e}  Xu*2={:.10e}", p.height, p.slope, p.curvature, p.stress, 2.0*p.x*p.slope);
        }
    }
    // hertz-like
    let h = solve_cylinder(1e-6, Condition::Adhesion(0.0)).unwrap();
    println!("Hertz S=1e-6 F={:.12} indent={:.10}", h.load, h.indentation());
    for x in [0.0, 0.5, 0.9] { let p = h.evaluate(x).unwrap(); println!("  inside x={x} sigma={:.10} hertz={:.10}", p.stress, -2.0*(1.0f64-x*x).sqrt()); }
}
