//! Issue 11: the pointwise error estimates against a reference solved finer (half step) and
//! wider (margin + 3, reach + 10): [`SolverOptions::reference`]. Every profile column (H, u,
//! H'', σ) and the derived numbers (the computed F given A or A given F, the indentation δ and
//! the edge height H(1)), both geometries, 10 S from 1e-6 to 1e6 × 6 conditions (A = 0, 1/√S,
//! 10; F = 0, −1/2, half the non-adhesive load) × (4 points inside + 43 gaps X − 1 from 1e-10 to
//! 1e8). About 10 s.
//!
//! Measured (printed with `--nocapture`):
//! - cylinder: 11280 profile values, 0 outside their estimate, worst true/estimate 0.76,
//!   median estimate/true 2.8e2; 180 derived numbers, 0 outside, worst 0.005, median 4.2e3;
//! - sphere: 11280 profile values, 0 outside, worst true/estimate 0.48, median estimate/true
//!   2.1e3; 180 derived numbers, 0 outside, worst 0.054, median 2.8e3.
//!
//! Where the true error is above the round-off floor (3627 cylinder, 159 sphere profile values;
//! no derived number: their true errors are below their floors) the estimate is within 100× of
//! it for 2054 of 3627 (cylinder) and 90 of 159 (sphere) values; the widest are 6.3e3× (cylinder,
//! u near the edge at S = 1e-2, F = −1/2) and 2.1e2× (sphere). The estimate is one coarse grid's
//! difference, and the coarse/fine error ratio `exp(κ (1 − 1/r)/h)` (r = 4/3) ranges from ~4
//! (the tails' interpolation, κ ≈ 1.7) to ~6000 (the edge layer, κ ≈ 10): no single ratio r
//! bounds the first and stays within 100× of the second (measured: r = 1.2 leaves two cylinder
//! values outside, 1.39×, and 281 above 100×; r = 1.15 14 outside). The test asserts what holds:
//! none outside, and the widest ratios as measured (1e4 cylinder, 400 sphere).
//!
//! A third grid does not mend this pointwise (tried 2026-12-23 on this battery, not kept): with
//! `d₁`, `d₂` the differences to grids of step `4h/3` and `2h` (tails 4/5 and 3/5, equally spaced
//! in `1/h` and in reach, so that one exponential source extrapolates geometrically, `e ≈ d₁²/d₂`)
//! and the estimate `d₁ (d₁/d₂)^θ`, θ = 1 leaves 1539 cylinder and 121 sphere values outside
//! (worst 113×), θ = 1/2 still 267 cylinder values (worst 17×), and with the reduction floored at
//! 1/10 still 60 (worst 5.5×): at many points the two differences are not one geometric sequence
//! (the tails' error grows faster than the step's when the reach is cut, and the error changes
//! sign). The medians would barely move anyway: 99 % of the sphere's values (and all derived
//! numbers but three) have true errors below their round-off floors, where the estimate is the
//! floor, `256 ε` times the magnitudes of the terms; the median estimate/true is that floor's
//! margin over the actual rounding (e.g. the edge height at S = 1e6, sphere: error 1.9e-10,
//! floor 2.7e-5, the terms of `H(1)` cancelling by ten orders), not the discretisation estimate's.
//!
//! `DUMP_OUTSIDE=1` prints every value outside its estimate.

use elastocap::{
    solve, Condition, Indenter, Model, Problem, ProfileError, ProfilePoint, Solution, SolverOptions,
};

fn reference_options(model: &Model) -> SolverOptions {
    SolverOptions::for_geometry(model).reference()
}

/// The figures of one tally of values against their estimates.
#[derive(Default, Debug)]
struct Tally {
    checked: usize,
    outside: usize,
    worst: f64,
    worst_at: String,
    /// estimate / true error, where the true error is not zero
    ratios: Vec<f64>,
    /// values outside their estimate before the reference's own estimate is allowed for (the
    /// layer battery, see [`estimates_on_a_layer`]); equal to `outside` where none is allowed
    outside_raw: usize,
    /// the largest true error / (estimate + the reference's estimate)
    worst_allowing: f64,
    /// values whose true error exceeds their round-off floor
    above_floor: usize,
    /// of those, the largest estimate / true error
    widest: f64,
    widest_at: String,
    /// of those, how many estimates exceed 100× the true error
    wide: usize,
}

impl Tally {
    /// One value against the reference, with the two parts of its estimate and the reference's
    /// own estimated error `allowance` (zero but on a layer): a value is outside
    /// only if its difference to the reference exceeds both estimates together (then it is
    /// outside its own whatever the reference's error within its estimate).
    fn add_allowing(
        &mut self,
        value: f64,
        reference: f64,
        (difference, floor): (f64, f64),
        allowance: f64,
        at: &str,
    ) {
        let estimate = difference + floor;
        let err = (value - reference).abs();
        assert!(
            estimate.is_finite() && estimate >= 0.0 && floor >= 0.0 && allowance >= 0.0,
            "{at}: estimate {estimate}, allowance {allowance}"
        );
        self.checked += 1;
        if err > estimate {
            self.outside_raw += 1;
        }
        self.worst_allowing = self
            .worst_allowing
            .max(err / (estimate + allowance).max(f64::MIN_POSITIVE));
        if err > estimate + allowance {
            self.outside += 1;
            if std::env::var("DUMP_OUTSIDE").is_ok() {
                eprintln!(
                    "OUTSIDE {:.2} {at}: error {err:e} estimate {estimate:e} (reference's \
                     {allowance:e})",
                    err / estimate
                );
            }
        }
        let r = err / estimate.max(f64::MIN_POSITIVE);
        if r > self.worst {
            self.worst = r;
            self.worst_at = format!("{at}: error {err:e}, estimate {estimate:e}");
        }
        if err > 0.0 {
            self.ratios.push(estimate / err);
        }
        if err > floor {
            self.above_floor += 1;
            let w = estimate / err;
            if w > 100.0 {
                self.wide += 1;
            }
            if w > self.widest {
                self.widest = w;
                self.widest_at =
                    format!("{at}: error {err:e}, estimate {estimate:e} (floor {floor:e})");
            }
        }
    }

    /// Every profile column of `value` (H, u, H'', σ) against the reference's, with its
    /// estimate's two parts and the reference's estimate `allowance` ([`Self::add_allowing`]).
    fn add_profile(
        &mut self,
        value: &ProfilePoint,
        reference: &ProfilePoint,
        estimate: &elastocap::ProfileErrorParts,
        allowance: &ProfileError,
        at: &str,
    ) {
        type Column = fn(&ProfilePoint) -> f64;
        type Error = fn(&ProfileError) -> f64;
        let columns: [(&str, Column, Error); 4] = [
            ("H", |p| p.height, |e| e.height),
            ("u", |p| p.slope, |e| e.slope),
            ("H''", |p| p.curvature, |e| e.curvature),
            ("stress", |p| p.stress, |e| e.stress),
        ];
        for (name, v, e) in columns {
            self.add_allowing(
                v(value),
                v(reference),
                parts(estimate, e),
                e(allowance),
                &format!("{at} {name}"),
            );
        }
    }

    fn median(&mut self) -> f64 {
        self.ratios.sort_by(f64::total_cmp);
        self.ratios[self.ratios.len() / 2]
    }

    fn report(&mut self, what: &str) -> String {
        let median = self.median();
        format!(
            "{what}: {} checked, {} outside their estimate and the reference's ({} outside their \
             own), worst true/(estimate + the reference's) {:.3}, worst true/estimate {:.3} ({}); \
             median estimate/true {:.3e}; {} with the \
             true error above the round-off floor, widest estimate/true among them {:.3e} ({}), \
             {} of them above 100",
            self.checked,
            self.outside,
            self.outside_raw,
            self.worst_allowing,
            self.worst,
            self.worst_at,
            median,
            self.above_floor,
            self.widest,
            self.widest_at,
            self.wide
        )
    }
}

fn parts(e: &elastocap::ProfileErrorParts, get: fn(&ProfileError) -> f64) -> (f64, f64) {
    (get(&e.discretisation), get(&e.roundoff))
}

/// Profile and derived-number tallies of one geometry over `tensions × conditions × points`.
fn battery(
    model: Model,
    tensions: &[f64],
    conditions: &dyn Fn(f64, f64) -> Vec<Condition>,
    gaps: &[f64],
    allow_reference: bool,
) -> (Tally, Tally) {
    let allow = |e: f64| if allow_reference { e } else { 0.0 };
    let indenter = model.indenter;
    let (mut profile, mut scalar) = (Tally::default(), Tally::default());
    for &s in tensions {
        let nonadhesive = solve(
            &Problem::new(model, s, Condition::Adhesion(0.0)).unwrap(),
            &SolverOptions::for_geometry(&model),
        )
        .unwrap()
        .load;
        for condition in conditions(s, nonadhesive) {
            let p = Problem::new(model, s, condition).unwrap();
            let fine = solve(&p, &SolverOptions::for_geometry(&model)).unwrap();
            let reference = solve(&p, &reference_options(&model)).unwrap();
            let tag = format!(
                "{} {:?} S = {s:e} {condition:?}",
                indenter.name(),
                model.substrate
            );
            let computed = |x: &Solution<Model>| match condition {
                Condition::Adhesion(_) => x.load,
                Condition::Load(_) => x.adhesion,
            };
            // the computed scalar (F or A), the indentation and the edge height
            let floor = fine.error_estimate_roundoff();
            scalar.add_allowing(
                computed(&fine),
                computed(&reference),
                (fine.error_estimate - floor, floor),
                allow(reference.error_estimate),
                &format!("{tag} computed"),
            );
            let edge = fine.edge_height_error_parts();
            assert_eq!(edge.0 + edge.1, fine.edge_height_error());
            let reference_edge = allow(reference.edge_height_error());
            scalar.add_allowing(
                fine.indentation(),
                reference.indentation(),
                edge,
                reference_edge,
                &format!("{tag} indentation"),
            );
            scalar.add_allowing(
                fine.edge_height(),
                reference.edge_height(),
                edge,
                reference_edge,
                &format!("{tag} edge height"),
            );
            let mut points: Vec<ProfilePoint> = [0.0, 0.3, 0.9, 0.999]
                .iter()
                .map(|&x| fine.evaluate(x).unwrap())
                .collect();
            points.extend(gaps.iter().map(|&g| fine.evaluate_gap(g).unwrap()));
            for q in points {
                let e = fine.evaluate_error_parts(&q);
                let total = fine.evaluate_error(&q);
                assert_eq!(total.height, e.discretisation.height + e.roundoff.height);
                let r = if q.x < 1.0 {
                    reference.evaluate(q.x).unwrap()
                } else {
                    reference.evaluate_gap(q.gap).unwrap()
                };
                let at = format!("{tag} X - 1 = {:e}", q.gap);
                let re = if allow_reference {
                    reference.evaluate_error(&r)
                } else {
                    ProfileError {
                        height: 0.0,
                        slope: 0.0,
                        curvature: 0.0,
                        stress: 0.0,
                    }
                };
                profile.add_profile(&q, &r, &e, &re, &at);
            }
        }
    }
    (profile, scalar)
}

fn log_points(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 10f64.powf(lo + (hi - lo) * i as f64 / (n - 1) as f64))
        .collect()
}

/// What every tally must satisfy: no value outside its estimate, and where the true error is
/// above the round-off floor the estimate within `widest` times it (module docs: the target of
/// 100× is not reached by the cylinder's and the sphere's fastest-converging values).
fn check(name: &str, tally: &mut Tally, widest: f64) {
    let report = tally.report(name);
    eprintln!("{report}");
    assert_eq!(tally.outside, 0, "{report}");
    assert!(tally.widest <= widest, "{report}");
}

/// The battery of issue 11: 10 S from 1e-6 to 1e6 × 6 conditions (A = 0, 1/√S, 10; F = 0,
/// −1/2, half the non-adhesive load) × (4 points inside + 43 gaps X − 1 from 1e-10 to 1e8), both geometries, every
/// profile column (H, u, H'', σ) and the derived numbers (the computed F or A, the
/// indentation, the edge height) against [`SolverOptions::reference`].
#[test]
fn estimates_hold_on_the_battery() {
    let tensions = log_points(-6.0, 6.0, 10);
    let gaps = log_points(-10.0, 8.0, 43);
    let conditions = |s: f64, nonadhesive: f64| {
        vec![
            Condition::Adhesion(0.0),
            Condition::Adhesion(1.0 / s.sqrt()),
            Condition::Adhesion(10.0),
            Condition::Load(0.0),
            Condition::Load(-0.5),
            Condition::Load(0.5 * nonadhesive),
        ]
    };
    for indenter in [Indenter::Cylinder, Indenter::Sphere] {
        let model = Model::half_space(indenter);
        let (mut profile, mut scalar) = battery(model, &tensions, &conditions, &gaps, false);
        assert_eq!(profile.checked, 10 * 6 * 47 * 4);
        assert_eq!(scalar.checked, 10 * 6 * 3);
        let widest = match indenter {
            Indenter::Cylinder => 1e4,
            Indenter::Sphere => 400.0,
        };
        check(
            &format!("{} profile", indenter.name()),
            &mut profile,
            widest,
        );
        check(&format!("{} derived", indenter.name()), &mut scalar, widest);
    }
}

/// The same on a layer: the cylinder at T = t/ℓ = 0.1, 1, 10 and the sphere at T = 1, 10, each
/// on the bonded incompressible and the sliding compressible layer, 4 S from 1e-3 to 10 × 4
/// conditions × (4 inside + 30 gaps from 1e-8 to 1e4). About a minute, so ignored in the
/// default run (`-- --ignored --nocapture` prints the figures).
///
/// Far out (X − 1 ≳ 30 T) a layer's surface has decayed to the rounding of its dense
/// correction, ~1e-12 of u(1⁺) and more on the longer grid of the reference: there the
/// reference is *less* accurate than the solution it checks (measured on the bonded T = 10
/// cylinder at X − 1 = 574: u = 5e-15 at the default step, −1.3e-12 on the reference; its grid
/// ends at 580). So a value counts as outside its estimate only when its difference to the
/// reference exceeds its own estimate and the reference's together (then it is outside its own
/// whatever the reference's error within the reference's estimate); the count without that
/// allowance is reported too.
///
/// Measured: the 480 derived numbers within their estimates (worst 0.18); of the 21760 profile
/// values (13056 cylinder, 8704 sphere) 7 lie outside their own estimate alone (the far field
/// at the rounding level, where the reference's error dominates: the worst u of the bonded
/// incompressible T = 0.1 cylinder at S = 10, X − 1 = 12.7, 7.1×), none outside both. Until
/// session 16, 17 and 2: the sliding T = 1 cylinder at S = 0.0215, F = F_H/2, X − 1 = 12.7, H''
/// and σ 1.16× their estimate, where the error at the default step is the window margin's
/// (it changes sign with the margin: A's error 9e-11 at margin 5, −1e-10 at 4.5, 2e-11 at 6)
/// and the coarse grid at the same margin happened to agree; the coarse grid of a layer now
/// has a margin one smaller (`elastocap::solve::LAYER_COARSE_MARGIN`), which bounds it and
/// makes the layered estimates more pessimistic (median estimate/true 2.3e3 → 3.2e3), and the
/// far field's difference is sampled wider ([`estimates_hold_in_a_layer_s_far_field`]).
#[test]
#[ignore]
fn estimates_on_a_layer() {
    use elastocap::model::layer::Base;
    let tensions = log_points(-3.0, 1.0, 4);
    let gaps = log_points(-8.0, 4.0, 30);
    let conditions = |s: f64, nonadhesive: f64| {
        vec![
            Condition::Adhesion(0.0),
            Condition::Adhesion(1.0 / s.sqrt()),
            Condition::Load(0.0),
            Condition::Load(0.5 * nonadhesive),
        ]
    };
    let (mut profile, mut scalar) = (Tally::default(), Tally::default());
    let cases = [
        (Indenter::Cylinder, 0.1),
        (Indenter::Cylinder, 1.0),
        (Indenter::Cylinder, 10.0),
        (Indenter::Sphere, 1.0),
        (Indenter::Sphere, 10.0),
    ];
    for (indenter, thickness) in cases {
        for (base, poisson) in [(Base::Bonded, 0.5), (Base::Sliding, 0.3)] {
            let model = Model {
                indenter,
                substrate: elastocap::Substrate::Layer {
                    thickness,
                    base,
                    poisson,
                },
            };
            let (p, q) = battery(model, &tensions, &conditions, &gaps, true);
            for (into, from) in [(&mut profile, p), (&mut scalar, q)] {
                into.checked += from.checked;
                into.outside += from.outside;
                into.outside_raw += from.outside_raw;
                into.worst_allowing = into.worst_allowing.max(from.worst_allowing);
                if from.worst > into.worst {
                    (into.worst, into.worst_at) = (from.worst, from.worst_at);
                }
                into.ratios.extend(from.ratios);
                into.above_floor += from.above_floor;
                into.wide += from.wide;
                if from.widest > into.widest {
                    (into.widest, into.widest_at) = (from.widest, from.widest_at);
                }
            }
        }
    }
    let report = profile.report("layer profile");
    eprintln!("{report}");
    let derived = scalar.report("layer derived");
    eprintln!("{derived}");
    assert_eq!(scalar.outside, 0, "{derived}");
    assert_eq!(profile.outside, 0, "{report}");
}

/// A layer's far field sampled densely (the batteries sample 30–43 gaps): the uniform region of
/// the grid (`X − 1 > ℓ_s = 1.2 T`) out to `30 T`, where the surface has decayed to the
/// rounding, 600 gaps per case, every profile column within its estimate and the reference's.
/// Before session 16 (the difference to the coarse grid sampled a quarter coarse step either
/// side, the same window margin on both grids) 162 of the 9600 values lay outside, up to 6.5×:
/// 42 of the sliding `T = 0.1` cylinder at `S = 1` and 120 of the sliding `T = 1` cylinder at
/// `S = 0.0215`, `F = F_H/2` (the case of the two outside in [`estimates_on_a_layer`]); with
/// the difference also sampled `h` and `2h` either side alone 22, up to 1.21×; with the smaller
/// coarse margin alone none here, but 2 of 384 000 in a wider scan
/// (`elastocap::solve::LAYER_COARSE_MARGIN`). About 10 s.
#[test]
fn estimates_hold_in_a_layer_s_far_field() {
    use elastocap::model::layer::Base;
    let cases = [
        (0.1, Base::Sliding, 0.3, 1.0, Condition::Load(0.0)),
        (0.1, Base::Sliding, 0.3, 1.0, Condition::Adhesion(1.0)),
        (0.1, Base::Bonded, 0.5, 1.0, Condition::Load(0.0)),
        (
            1.0,
            Base::Sliding,
            0.3,
            2.1544346900318832e-2,
            Condition::Load(0.7351889506744607),
        ),
    ];
    let mut tally = Tally::default();
    for (thickness, base, poisson, s, condition) in cases {
        let model = Model {
            indenter: Indenter::Cylinder,
            substrate: elastocap::Substrate::layer(thickness, base, poisson).unwrap(),
        };
        let p = Problem::new(model, s, condition).unwrap();
        let fine = solve(&p, &SolverOptions::for_geometry(&model)).unwrap();
        let reference = solve(&p, &reference_options(&model)).unwrap();
        let tag = format!("T = {thickness} {base:?} ν = {poisson} S = {s:e} {condition:?}");
        // from ℓ_s to where the surface has decayed to the rounding (~30 T)
        let (lo, hi) = (1.2 * thickness, 30.0 * thickness);
        for i in 0..600 {
            let gap = lo + (hi - lo) * i as f64 / 599.0;
            let q = fine.evaluate_gap(gap).unwrap();
            let e = fine.evaluate_error_parts(&q);
            let r = reference.evaluate_gap(gap).unwrap();
            let re = reference.evaluate_error(&r);
            let at = format!("{tag} X - 1 = {gap:e}");
            tally.add_profile(&q, &r, &e, &re, &at);
        }
    }
    let report = tally.report("layer far field");
    eprintln!("{report}");
    assert_eq!(tally.checked, 4 * 600 * 4);
    assert_eq!(tally.outside, 0, "{report}");
}

/// Past the representable range (`X²` overflows) `evaluate` and `evaluate_gap` refuse with a
/// message naming the range, instead of returning NaN; up to it the values are finite.
#[test]
fn evaluation_refuses_gaps_past_the_representable_range() {
    let sol = elastocap::solve_sphere(1.0, Condition::Load(0.0)).unwrap();
    let p = sol.evaluate_gap(1e150).unwrap();
    assert!(
        p.height.is_finite() && p.slope.is_finite() && p.stress.is_finite(),
        "{p:?}"
    );
    for gap in [1e151, 1e160, 1e300] {
        let e = sol.evaluate_gap(gap).unwrap_err().to_string();
        assert!(e.contains("1e150"), "{e}");
        assert!(sol.evaluate(gap).is_err());
    }
    let cyl = elastocap::solve_cylinder(1.0, Condition::Load(0.0)).unwrap();
    assert!(cyl.evaluate_gap(1e200).is_err());
    assert!(cyl.evaluate_gap(1e150).unwrap().height.is_finite());
}
