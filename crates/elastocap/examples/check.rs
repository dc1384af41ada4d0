use elastocap::{solve_cylinder, Condition};
fn main() {
    for s in [1e-6, 1e-3, 1.0, 1e3, 1e6] {
        let a = solve_cylinder(s, Condition::Load(0.0)).unwrap();
        let f = solve_cylinder(s, Condition::Adhesion(3.0)).unwrap();
        println!("S={s:e} A(F=0)={:.15} est={:.1e} N={} decay={:.1e} | F(A=3)={:.15} est={:.1e} indent={:.6}",
            a.adhesion, a.error_estimate, a.unknowns(), a.decay_residual, f.load, f.error_estimate, a.indentation());
    }
}
