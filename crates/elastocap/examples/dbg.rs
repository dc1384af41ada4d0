use elastocap::{solve_cylinder, Condition};
fn main() {
    let sol = solve_cylinder(0.1, Condition::Adhesion(1.0)).unwrap();
    println!("F={}", sol.load);
    for x in [1e2, 1e3, 1e4, 1e5, 1e6] {
        let p = sol.evaluate(x).unwrap();
        println!("X={x:e} 2Xu-F={:.3e} H-(F/2)lnX={:.3e} err_u={:.1e}", 2.0*x*p.slope - sol.load, p.height - 0.5*sol.load*x.ln(), sol.evaluate_error(&p).slope);
    }
    for x in [0.5f64, 2.0, 10.0] {
        let d = 1e-4;
        let hp = sol.evaluate(x + d).unwrap().height; let hm = sol.evaluate(x - d).unwrap().height;
        println!("X={x} FD={:.3e}", (hp - hm)/(2.0*d) - sol.evaluate(x).unwrap().slope);
    }
    for g in [1e-4, 1e-8, 1e-12] { println!("H(1+{g:e}) - H(1) = {:.3e}", sol.evaluate_gap(g).unwrap().height - sol.edge_height()); }
    let s = 1e-6; let sol = solve_cylinder(s, Condition::Load(0.0)).unwrap();
    for g in [1e-4, 1e-3, 1e-2] {
        let a = sol.evaluate_gap(g).unwrap().stress; let b = sol.evaluate_gap(g*1.01).unwrap().stress;
        println!("slope at {g:e}: {:.5}", (b.abs().ln() - a.abs().ln())/1.01f64.ln());
    }
    for g in [1e-8, 1e-10, 1e-12, 1e-14] {
        let p = sol.evaluate_gap(g * s).unwrap();
        println!("Sigma + A ln xi at {g:e}S: {:.10}", p.stress * std::f64::consts::PI / 2.0 + sol.adhesion * (g*s).ln());
    }
}
