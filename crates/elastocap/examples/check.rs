use elastocap::{solve_cylinder, Condition};
fn main() {
    let jkr = std::f64::consts::PI / 8f64.sqrt();
    for s in [1e-6, 3e-6, 1e-5, 3e-5, 1e-4, 1e-3, 1e-2] {
        let h = solve_cylinder(s, Condition::Adhesion(0.0)).unwrap();
        let a = solve_cylinder(s, Condition::Load(0.0)).unwrap();
        let d = a.adhesion * s.sqrt() - jkr;
        println!("S={s:e} (F_hertz-1)/S={:.10} est={:.1e}  AS^.5-jkr={:.6e} ratio/S^.5={:.6} /S={:.6} /SlnS={:.6}",
            (h.load - 1.0) / s, h.error_estimate, d, d / s.sqrt(), d / s, d / (s * s.ln()));
    }
}
