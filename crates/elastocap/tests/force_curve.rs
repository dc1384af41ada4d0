//! Force–indentation curves (`elastocap::physical::force_curve`, issue 14): the Hertz, JKR and
//! liquid-like limits, the marked points, the stability and the input errors.

use elastocap::physical::{
    force_curve, ForceCurve, ForceCurveOptions, Indenter, Material, Options,
};
use std::f64::consts::PI;

fn opts(lo: f64, hi: f64, n: usize) -> ForceCurveOptions {
    ForceCurveOptions {
        indentation_min: lo,
        indentation_max: hi,
        points: n,
    }
}

fn sphere(m: &Material, lo: f64, hi: f64, n: usize) -> ForceCurve {
    force_curve(Indenter::Sphere, m, &opts(lo, hi, n), &Options::default()).unwrap()
}

/// γ → 0, W = 0: Hertz, `f = (16/3) μ R^{1/2} δ^{3/2}`. The relative deviation is the first
/// correction of surface tension, linear in `S = πγ/(2μℓ)`: `f/f_H − 1 = c S` with one `c` for
/// every point and both surface tensions (so the curve tends to Hertz as γ → 0), and the
/// remainder after it is below 1e-4 of the correction itself (O(S²) and the solver's error).
#[test]
fn hertz_limit_of_the_sphere() {
    let (r, mu) = (1e-3, 1e3);
    let mut coefficient = Vec::new();
    let mut worst_error = 0.0f64;
    for gamma in [6e-8, 2e-8] {
        let m = Material::non_adhesive(r, mu, gamma).unwrap();
        let c = sphere(&m, 1e-7, 9e-7, 9);
        assert_eq!(c.points.len(), 9, "{:?}", c.notes);
        assert_eq!(c.segments.len(), 1);
        assert!(
            c.marks.is_empty(),
            "no pull-off or jump-in without adhesion"
        );
        for p in &c.points {
            let hertz = 16.0 / 3.0 * mu * r.sqrt() * p.indentation.powf(1.5);
            coefficient.push(((p.force / hertz - 1.0) / p.tension_number, p.tension_number));
            worst_error = worst_error.max(p.force_error / hertz);
            assert!(p.stable_load_control && p.stable_displacement_control);
            assert!(p.tension_number < 1e-5);
        }
    }
    let mean = coefficient.iter().map(|c| c.0).sum::<f64>() / coefficient.len() as f64;
    let spread = coefficient
        .iter()
        .map(|c| ((c.0 - mean) * c.1).abs())
        .fold(0.0, f64::max);
    let max_dev = coefficient
        .iter()
        .map(|c| (c.0 * c.1).abs())
        .fold(0.0, f64::max);
    println!(
        "Hertz (sphere): f/f_H - 1 = c S, c = {mean:.5}, remainder {spread:.2e} (largest \
         deviation {max_dev:.2e}), largest relative force_error {worst_error:.2e}"
    );
    assert!(mean > 0.0 && mean < 1.0, "c = {mean}");
    // O(S²) ≤ 1e-10 and the solver's error: 1e-4 of the correction (measured: 1e-5)
    assert!(
        spread < 1e-4 * max_dev,
        "remainder {spread:e} of {max_dev:e}"
    );
    assert!(worst_error < 1e-9, "{worst_error:e}");
}

/// The JKR force at indentation `δ` on the branch of contacts `a > a_m` (stable under
/// displacement control) or `a < a_m`: `δ = a²/R − (πWa/(2μ))^{1/2}`,
/// `f = 16μa³/(3R) − (32πWμa³)^{1/2}` (E* = 4μ), with `a_m^{3/2} = k/4`, `k = (πWR²/(2μ))^{1/2}`.
fn jkr_force(r: f64, mu: f64, w: f64, delta: f64, large: bool) -> f64 {
    let k = (PI * w * r * r / (2.0 * mu)).sqrt();
    let a_m = (k / 4.0).powf(2.0 / 3.0);
    let d = |a: f64| a * a / r - (PI * w * a / (2.0 * mu)).sqrt();
    // bisection on the monotone branch
    let (mut lo, mut hi) = if large { (a_m, 1e3 * a_m) } else { (0.0, a_m) };
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        let below = d(mid) < delta;
        if below == large {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let a = 0.5 * (lo + hi);
    16.0 * mu * a.powi(3) / (3.0 * r) - (32.0 * PI * w * mu * a.powi(3)).sqrt()
}

/// γ → 0, W > 0: the JKR force–indentation law on both branches, and its marked points
/// (pull-off −(3/2)πWR under load control, −(5/6)πWR under displacement control, jump-in at
/// δ = 0: −(4/3)πWR). The curve depends on the material only through ω ∝ γ: the deviation (in
/// units of the JKR pull-off force) is the elastocapillary correction, which vanishes like
/// ω ln(1/ω) (as the pull-off's, docs/physical-units.md): the same multiple of it at two ω.
#[test]
fn jkr_limit_of_the_sphere() {
    let (r, w, gamma) = (1e-3, 1e-3, 5e-4);
    let mut deviations = Vec::new();
    for mu in [1e6, 1e7] {
        let m = Material::new(r, mu, gamma, w).unwrap();
        let omega = elastocap::physical::omega(Indenter::Sphere, &m);
        let k = (PI * w * r * r / (2.0 * mu)).sqrt();
        let a_m = (k / 4.0f64).powf(2.0 / 3.0);
        let d_min = (a_m * a_m - k * a_m.sqrt()) / r;
        let c = sphere(&m, 0.9 * d_min, -3.0 * d_min, 25);
        let fc = 1.5 * PI * w * r;
        let mut dev = 0.0f64;
        let mut on_unstable = 0;
        for p in &c.points {
            let large = p.stable_displacement_control;
            on_unstable += usize::from(!large);
            let f = jkr_force(r, mu, w, p.indentation, large);
            dev = dev.max((p.force - f).abs() / fc);
            assert!(p.force_error < 1e-6 * fc, "{p:?}");
        }
        assert!(
            on_unstable >= 3,
            "points on the unstable branch: {on_unstable}"
        );
        let mark = |kind: &str| {
            c.mark(kind)
                .unwrap_or_else(|| panic!("{kind}: {:?}", c.marks))
        };
        let marks = [
            ("pull_off_load", -1.5),
            ("pull_off_displacement", -5.0 / 6.0),
            ("jump_in_displacement", -4.0 / 3.0),
        ];
        let mut mark_dev = 0.0f64;
        for (kind, ratio) in marks {
            mark_dev = mark_dev.max((mark(kind).force / (PI * w * r) - ratio).abs() / 1.5);
        }
        assert_eq!(mark("jump_in_load").force, 0.0);
        println!(
            "JKR (sphere), omega = {omega:.3e}: largest |f - f_JKR|/|f_c| = {dev:.3e} \
             ({:.3} omega ln(1/omega)); marks {mark_dev:.3e}",
            dev / (omega * (1.0 / omega).ln())
        );
        assert!(
            dev < omega * (1.0 / omega).ln(),
            "{dev:e} at omega {omega:e}"
        );
        assert!(mark_dev < omega * (1.0 / omega).ln(), "{mark_dev:e}");
        deviations.push(dev / (omega * (1.0 / omega).ln()));
    }
    // convergence: the same coefficient of ω ln(1/ω) at both ω (measured 0.700 and 0.700)
    assert!(
        (deviations[0] / deviations[1] - 1.0).abs() < 0.05,
        "{deviations:?}"
    );
}

/// Large γ (S ≫ 1): the liquid-like limit, parametric in the contact size ℓ:
/// `f = 2πγℓ(ℓ/R − (2W/γ)^{1/2})` (the capillary pull at the contact line) and
/// `δ = ℓ²/(2R) + (f/(2πγ))(ln(2S/π) − γ_E)` (the membrane's logarithm matched to the
/// point-force response of a half-space with surface tension). Both to `4(1 + A) ln S / S` of
/// their scales `2πγℓ²/R` and `ℓ²/R` (the form of the bound of `liquid_load`).
#[test]
fn liquid_limit_of_the_sphere() {
    let (r, mu, w) = (1e-3f64, 1.0f64, 1e-4f64);
    let euler = 0.577_215_664_901_532_9;
    let mut worst = Vec::new();
    for gamma in [0.01f64, 0.1] {
        let m = Material::new(r, mu, gamma, w).unwrap();
        let a = r * (2.0 * w / gamma).sqrt();
        let c = sphere(&m, -a * a / r, 2.0 * a * a / r, 15);
        assert!(c.points.len() >= 15, "{:?}", c.notes);
        let mut ratio = 0.0f64;
        for p in &c.points {
            let (l, s, big_a) = (p.contact_size, p.tension_number, p.adhesion_number);
            assert!(s > 80.0, "S = {s}");
            let f = 2.0 * PI * gamma * l * (l / r - (2.0 * w / gamma).sqrt());
            let d = l * l / (2.0 * r) + f / (2.0 * PI * gamma) * ((2.0 * s / PI).ln() - euler);
            let bound = 4.0 * (1.0 + big_a) * s.ln() / s;
            let df = (p.force - f).abs() / (2.0 * PI * gamma * l * l / r);
            let dd = (p.indentation - d).abs() / (l * l / r);
            ratio = ratio.max(df / bound).max(dd / bound);
        }
        println!(
            "liquid (sphere), gamma = {gamma}: largest deviation / (4 (1 + A) ln S/S) = {ratio:.3}"
        );
        assert!(ratio < 1.0, "{ratio}");
        worst.push(ratio);
    }
}

/// γ → 0, W = 0, cylinder with a reference length `L`: `f = πμℓ²/R`,
/// `δ_L = (ℓ²/R)(1/4 + (1/2) ln(2L/ℓ))` (docs/physical-units.md), to `O(S)`: the deviations
/// divided by `S` agree between two surface tensions.
#[test]
fn hertz_limit_of_the_cylinder() {
    let (r, mu) = (1e-3, 1e3);
    let big_l = 1e-2;
    let mut coefficients = Vec::new();
    for gamma in [6e-8, 2e-8] {
        let m = Material::non_adhesive(r, mu, gamma).unwrap();
        let o = Options {
            reference_length: Some(big_l),
            ..Options::default()
        };
        let c = force_curve(Indenter::Cylinder, &m, &opts(2e-7, 2e-6, 7), &o).unwrap();
        assert_eq!(c.points.len(), 7, "{:?}", c.notes);
        let mut k = (0.0f64, 0.0f64);
        for p in &c.points {
            let l = p.contact_size;
            let f = PI * mu * l * l / r;
            let d = (l * l / r) * (0.25 + 0.5 * (2.0 * big_l / l).ln());
            let (ef, ed) = ((p.force / f - 1.0).abs(), (p.indentation / d - 1.0).abs());
            k = (
                k.0.max(ef / p.tension_number),
                k.1.max(ed / p.tension_number),
            );
            assert!(p.force_error < 1e-9 * f);
        }
        println!("Hertz (cylinder), gamma = {gamma}: deviations / S = {k:?}");
        coefficients.push(k);
    }
    for (a, b) in [
        (coefficients[0].0, coefficients[1].0),
        (coefficients[0].1, coefficients[1].1),
    ] {
        assert!(
            a < 10.0 && b < 10.0 && (a / b - 1.0).abs() < 0.1,
            "{coefficients:?}"
        );
    }
}

/// The points are consistent with the marks and the segments: the unstable (under displacement
/// control) segment ends at the displacement-controlled pull-off, load-control stability
/// changes at the load-controlled pull-off, and each segment is monotone.
#[test]
fn stability_and_marks_are_consistent() {
    let m = Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap();
    let pd = elastocap::physical::pull_off(
        Indenter::Sphere,
        &m,
        elastocap::physical::Control::Displacement,
        &Options::default(),
    )
    .unwrap();
    let d0 = pd.indentation.unwrap();
    let c = sphere(&m, 1.2 * d0, -2.0 * d0, 31);
    assert_eq!(c.segments.len(), 2, "{:?}", c.segments);
    let mark = c.mark("pull_off_displacement").unwrap();
    assert_eq!(mark.indentation, Some(d0));
    let boundary = c.segments[0].contact_size_max;
    assert!((boundary / pd.contact_size - 1.0).abs() < 1e-6);
    let pl = c.mark("pull_off_load").unwrap();
    for p in &c.points {
        assert_eq!(
            p.stable_displacement_control,
            p.contact_size > boundary,
            "{p:?}"
        );
        assert_eq!(
            p.stable_load_control,
            p.contact_size > pl.contact_size,
            "{p:?}"
        );
        assert!(
            p.force >= pl.force - pl.force_error,
            "below the pull-off force: {p:?}"
        );
    }
    for seg in 0..2 {
        let pts: Vec<_> = c.points.iter().filter(|p| p.segment == seg).collect();
        assert!(pts.len() >= 3);
        for w in pts.windows(2) {
            let up = w[1].indentation > w[0].indentation;
            assert_eq!(up, c.segments[seg].stable_displacement_control);
        }
    }
    // every grid indentation at or above the minimum of δ is carried by both segments
    let count = |lo: f64, hi: f64| {
        c.indentations
            .iter()
            .filter(|&&d| d >= lo && d <= hi)
            .count()
    };
    let carried = count(d0, c.segments[0].indentation_at_min) + count(d0, f64::INFINITY);
    assert_eq!(c.points.len(), carried, "{:?}", c.notes);
    // the jump-in under displacement control lies on the stable segment at δ = 0
    let j = c.mark("jump_in_displacement").unwrap();
    assert!(j.contact_size > boundary && j.force < 0.0);
}

fn message(r: elastocap::Result<ForceCurve>) -> String {
    r.unwrap_err().to_string()
}

#[test]
fn bad_input_names_the_parameter_and_its_range() {
    let m = Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap();
    let run = |lo: f64, hi: f64, n: usize| {
        message(force_curve(
            Indenter::Sphere,
            &m,
            &opts(lo, hi, n),
            &Options::default(),
        ))
    };
    let e = run(1e-6, 1e-7, 10);
    assert!(
        e.contains("delta_max (largest indentation, m)") && e.contains("above"),
        "{e}"
    );
    let e = run(f64::NAN, 1e-7, 10);
    assert!(
        e.contains("delta_min (smallest indentation, m) = NaN") && e.contains("finite"),
        "{e}"
    );
    let e = run(0.0, f64::INFINITY, 10);
    assert!(e.contains("delta_max") && e.contains("finite"), "{e}");
    let e = run(0.0, 1e-6, 1);
    assert!(
        e.contains("points (number of indentations)") && e.contains("[2, 100000]"),
        "{e}"
    );
    let e = Material::new(-1e-3, 1e3, 0.03, 1e-3)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("R (indenter radius, m)") && e.contains("> 0"),
        "{e}"
    );
    let e = Material::non_adhesive(1e-3, f64::NAN, 0.03)
        .unwrap_err()
        .to_string();
    assert!(e.contains("mu (shear modulus, Pa)"), "{e}");
    let e = message(force_curve(
        Indenter::Cylinder,
        &m,
        &opts(0.0, 1e-6, 10),
        &Options::default(),
    ));
    assert!(
        e.contains("L (reference length, m)") && e.contains("cylinder"),
        "{e}"
    );
}

/// On an elastic layer (a film, the usual sample): every point is the contact of its size, with
/// the indentation at the target to within its error estimate, and a thin layer is stiffer than
/// the half-space (a larger contact stiffness df/dδ at the same indentation).
#[test]
fn on_a_layer_the_points_are_contacts_and_a_thin_layer_is_stiffer() {
    use elastocap::model::layer::Base;
    let m = Material::new(1e-3, 1e3, 0.02, 0.002).unwrap();
    let layer = Options {
        layer: Some(elastocap::physical::Layer {
            thickness: 50e-6,
            base: Base::Sliding,
            poisson: 0.5,
        }),
        ..Options::default()
    };
    let t = std::time::Instant::now();
    let c = force_curve(Indenter::Sphere, &m, &opts(2e-6, 1e-5, 3), &layer).unwrap();
    println!("sphere on a layer, 3 points: {:?}", t.elapsed());
    let half = sphere(&m, 2e-6, 1e-5, 3);
    assert_eq!(c.points.len(), 3, "{:?}", c.notes);
    for (p, h) in c.points.iter().zip(&half.points) {
        let again =
            elastocap::physical::contact_at_size(Indenter::Sphere, &m, p.contact_size, &layer)
                .unwrap();
        let miss = (again.indentation - p.indentation).abs();
        assert!(
            miss <= again.indentation_error + 1e-12 * p.indentation,
            "{miss:e}"
        );
        assert!((again.load - p.force).abs() <= p.force_error, "{p:?}");
        assert_eq!(p.indentation, h.indentation);
        assert!(
            p.stiffness > 1.2 * h.stiffness,
            "layer {} vs half-space {}",
            p.stiffness,
            h.stiffness
        );
    }
}

/// γ → 0, W > 0, cylinder with a reference length `L`: JKR, parametric in the half-width ℓ:
/// `F = 1 − (8WR²/(πμℓ³))^{1/2}`, `f = F πμℓ²/R`, `δ_L = (ℓ²/R)(1/4 + (F/2) ln(2L/ℓ))`
/// (Hertz plus a flat punch; docs/physical-units.md). The deviations at the contact sizes of
/// the curve, in units of `|f_c| = 3(πμW²R/4)^{1/3}` and of the indentation at pull-off, are the
/// elastocapillary correction: the same multiple of `ω ln(1/ω)` at two ω (measured 4.1 and 4.4
/// for the force, 5.8 and 6.2 for the indentation: within 10 %).
#[test]
fn jkr_limit_of_the_cylinder() {
    let (r, w, gamma) = (1e-3, 1e-3, 5e-4);
    let mut coefficients = Vec::new();
    for mu in [1e6, 1e7] {
        let m = Material::new(r, mu, gamma, w).unwrap();
        let omega = elastocap::physical::omega(Indenter::Cylinder, &m);
        let big_l = 1e3 * m.reference_size(Indenter::Cylinder);
        let o = Options {
            reference_length: Some(big_l),
            ..Options::default()
        };
        let pd = elastocap::physical::pull_off(
            Indenter::Cylinder,
            &m,
            elastocap::physical::Control::Displacement,
            &o,
        )
        .unwrap();
        let d0 = pd.indentation.unwrap();
        let c = force_curve(Indenter::Cylinder, &m, &opts(0.9 * d0, -3.0 * d0, 21), &o).unwrap();
        assert!(c.points.len() >= 21, "{:?}", c.notes);
        let fc = 3.0 * (PI * mu * w * w * r / 4.0).cbrt();
        let (mut df, mut dd) = (0.0f64, 0.0f64);
        for p in &c.points {
            let l = p.contact_size;
            let big_f = 1.0 - (8.0 * w * r * r / (PI * mu * l.powi(3))).sqrt();
            let f = big_f * PI * mu * l * l / r;
            let d = (l * l / r) * (0.25 + 0.5 * big_f * (2.0 * big_l / l).ln());
            df = df.max((p.force - f).abs() / fc);
            dd = dd.max((p.indentation - d).abs() / d0.abs());
        }
        let scale = omega * (1.0 / omega).ln();
        println!(
            "JKR (cylinder), omega = {omega:.3e}: force {df:.3e} ({:.3} omega ln(1/omega)), \
             indentation {dd:.3e} ({:.3})",
            df / scale,
            dd / scale
        );
        assert!(
            df < 10.0 * scale && dd < 10.0 * scale,
            "{df:e} {dd:e} at {omega:e}"
        );
        coefficients.push((df / scale, dd / scale));
    }
    let (a, b) = (coefficients[0], coefficients[1]);
    assert!(
        (a.0 / b.0 - 1.0).abs() < 0.1 && (a.1 / b.1 - 1.0).abs() < 0.1,
        "{coefficients:?}"
    );
}

/// The error estimates hold: against a finer discretisation (step 0.15 instead of the sphere's
/// 0.2, 0.2 instead of the cylinder's 0.3) every force lies within its `force_error`, and the
/// estimate is not loose by more than a factor 1e4 at the largest difference.
#[test]
fn force_errors_hold_against_a_finer_grid() {
    let m = Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap();
    for (indenter, fine_step, reference) in [
        (Indenter::Sphere, 0.15, None),
        (Indenter::Cylinder, 0.2, Some(0.05)),
    ] {
        let base = Options {
            reference_length: reference,
            ..Options::default()
        };
        let finer = Options {
            step: Some(fine_step),
            ..base
        };
        let d0 = elastocap::physical::pull_off(
            indenter,
            &m,
            elastocap::physical::Control::Displacement,
            &base,
        )
        .unwrap()
        .indentation
        .unwrap();
        let o = opts(0.9 * d0, -3.0 * d0, 9);
        let (a, b) = (
            force_curve(indenter, &m, &o, &base).unwrap(),
            force_curve(indenter, &m, &o, &finer).unwrap(),
        );
        assert_eq!(a.points.len(), b.points.len());
        let (mut worst, mut at_largest) = (0.0f64, (0.0f64, 1.0f64));
        for (p, q) in a.points.iter().zip(&b.points) {
            assert_eq!((p.indentation, p.segment), (q.indentation, q.segment));
            let diff = (p.force - q.force).abs();
            worst = worst.max(diff / p.force_error);
            if diff > at_largest.0 {
                at_largest = (diff, p.force_error);
            }
        }
        println!(
            "{}: largest |f - f_finer| / force_error = {worst:.3}; at the largest difference \
             {:.2e} the estimate is {:.2e}",
            indenter.name(),
            at_largest.0,
            at_largest.1
        );
        assert!(worst <= 1.0, "{worst}");
        assert!(at_largest.1 < 1e4 * at_largest.0, "{at_largest:?}");
    }
}
