//! One-shot wall times of the physical calls (the criterion versions are in
//! `benches/physical.rs`): `cargo run --release -p elastocap --example time_physical [sweep]`.

use elastocap::physical::{
    contact_at_load, load_curve, pull_off, pull_off_against_omega, Control, CurveOptions, Indenter,
    Material, Options,
};
use std::time::Instant;

fn main() {
    let sweep = std::env::args().any(|a| a == "sweep");
    let m = Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap();
    for indenter in [Indenter::Cylinder, Indenter::Sphere] {
        let o = match indenter {
            Indenter::Sphere => Options::default(),
            Indenter::Cylinder => Options {
                reference_length: Some(100.0 * m.reference_size(indenter)),
                ..Options::default()
            },
        };
        let time = |name: &str, f: &dyn Fn() -> String| {
            let t = Instant::now();
            let r = f();
            println!(
                "{:>9} {name:<28} {:9.1} ms  {r}",
                indenter.name(),
                t.elapsed().as_secs_f64() * 1e3
            );
        };
        if sweep {
            let omegas = elastocap::log_space(1e-4, 1e4, 50);
            for control in [Control::Load, Control::Displacement] {
                let ratio = (indenter == Indenter::Cylinder).then_some(100.0);
                time(&format!("pulloff_sweep_50 {}", control.name()), &|| {
                    let ok = omegas
                        .iter()
                        .map(|&w| pull_off_against_omega(indenter, control, w, ratio, None))
                        .filter(|r| r.is_ok())
                        .count();
                    format!("{ok} ok")
                });
            }
            continue;
        }
        time("contact_zero_load", &|| {
            let r = contact_at_load(indenter, &m, 0.0, &o).unwrap();
            format!(
                "{} branches, l = {:e}",
                r.branches.len(),
                r.branches[0].contact_size
            )
        });
        for control in [Control::Load, Control::Displacement] {
            time(&format!("pulloff {}", control.name()), &|| {
                let p = pull_off(indenter, &m, control, &o).unwrap();
                format!("f = {:.15e} +- {:.2e}", p.force, p.force_error)
            });
        }
        time("curve_200", &|| {
            let c = load_curve(
                indenter,
                &m,
                &CurveOptions {
                    points: 200,
                    ..Default::default()
                },
                &o,
            )
            .unwrap();
            format!("{} points", c.points.len())
        });
    }
}
