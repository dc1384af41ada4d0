//! The error-bar battery: every profile column and every scalar of a default solve against a
//! reference solved finer and wider, both geometries, A and F given, 10 values of S from 1e-6
//! to 1e6 and 43 gaps from 1e-10 to 1e8 (plus points inside the contact). Prints the count
//! checked, the values outside their estimate, the worst ratio true/estimate and the median
//! estimate/true. `cargo run --release -p elastocap --example error_battery`.

use elastocap::{solve, Condition, Geometry, Indenter, Model, Problem, SolverOptions};

fn reference_options(model: &Model) -> SolverOptions {
    SolverOptions::for_geometry(model).reference()
}

#[derive(Default)]
struct Stats {
    by_column: std::collections::BTreeMap<String, usize>,
    checked: usize,
    exceeded: usize,
    worst: f64,
    worst_at: String,
    ratios: Vec<f64>,
}

impl Stats {
    fn add(&mut self, value: f64, reference: f64, estimate: f64, at: String) {
        let err = (value - reference).abs();
        self.checked += 1;
        let r = err / estimate.max(f64::MIN_POSITIVE);
        if err > estimate {
            self.exceeded += 1;
            let column = at.rsplit(' ').next().unwrap_or("").to_string();
            *self.by_column.entry(column).or_default() += 1;
        }
        if r > self.worst {
            self.worst = r;
            self.worst_at = format!("{at}: err {err:.2e} est {estimate:.2e}");
        }
        if err > 0.0 {
            self.ratios.push(estimate / err);
        }
    }
}

fn main() {
    let tensions: Vec<f64> = (0..10)
        .map(|i| 10f64.powf(-6.0 + 12.0 * i as f64 / 9.0))
        .collect();
    let gaps: Vec<f64> = (0..43)
        .map(|i| 10f64.powf(-10.0 + 18.0 * i as f64 / 42.0))
        .collect();
    let inside = [0.0, 0.3, 0.9, 0.999];
    for indenter in Indenter::ALL {
        let model = Model::half_space(indenter);
        let mut stats = Stats::default();
        let mut scalar = Stats::default();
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
                let reference = solve(&p, &reference_options(&model)).unwrap();
                let tag = format!("{} S={s:.0e} {condition:?}", indenter.name());
                let computed = |x: &elastocap::Solution<Model>| match condition {
                    Condition::Adhesion(_) => x.load,
                    Condition::Load(_) => x.adhesion,
                };
                scalar.add(
                    computed(&fine),
                    computed(&reference),
                    fine.error_estimate,
                    tag.clone(),
                );
                let mut points: Vec<_> =
                    inside.iter().map(|&x| fine.evaluate(x).unwrap()).collect();
                points.extend(gaps.iter().map(|&g| fine.evaluate_gap(g).unwrap()));
                for q in points {
                    let e = fine.evaluate_error(&q);
                    let r = if q.x < 1.0 {
                        reference.evaluate(q.x).unwrap()
                    } else {
                        reference.evaluate_gap(q.gap).unwrap()
                    };
                    let at = format!("{tag} X-1={:.1e}", q.gap);
                    stats.add(q.height, r.height, e.height, format!("{at} H"));
                    stats.add(q.slope, r.slope, e.slope, format!("{at} u"));
                    stats.add(q.curvature, r.curvature, e.curvature, format!("{at} H2"));
                    stats.add(q.stress, r.stress, e.stress, format!("{at} stress"));
                }
            }
        }
        for (name, st) in [("profile", &mut stats), ("scalar", &mut scalar)] {
            st.ratios.sort_by(f64::total_cmp);
            let median = st
                .ratios
                .get(st.ratios.len() / 2)
                .copied()
                .unwrap_or(f64::NAN);
            println!(
                "{} {name}: {} checked, {} outside the estimate, worst true/estimate {:.3} ({}), \
                 median estimate/true {:.3e}",
                model.name(),
                st.checked,
                st.exceeded,
                st.worst,
                st.worst_at,
                median
            );
            if !st.by_column.is_empty() {
                println!("  outside by column: {:?}", st.by_column);
            }
        }
    }
}
