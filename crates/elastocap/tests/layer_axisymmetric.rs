//! The sphere's layer correction `Σ_R` (`elastocap::model::layer_axisymmetric`) against two
//! references that share nothing with it but the multiplier `P(q)`:
//!
//! 1. **Hankel**: `Σ_R(r) = (π/T³)∫_0^∞ (P(q) − q) q J₀(qr/T) Ĥ(q/T) dq` with the Hankel
//!    transform `Ĥ` in closed form (Gaussians, the contact's shape) or by quadrature of a finite
//!    integral, on Gauss–Legendre rules of their own (32 points, other panels and another `q_max`
//!    than the library's).
//! 2. **Abel** (projection–slice, no Bessel function): `Σ_R = A⁻¹[G]`,
//!    `G' = (π/T²)∫ ℒ̄((x − y)/T) (A[H])'(y) dy`, with the cylinder's kernel `ℒ` of
//!    `LayerResponse::kernel` plus the incompressible part `ℒ_p` in closed form, the Abel
//!    transforms of the test functions in closed form, and adaptive quadrature.
//!
//! The library is exercised both on functions (outside part on Gauss–Legendre nodes) and on the
//! solver's sinc grid (`Grid::layered`, the dense matrix and the weights at any radius), with a
//! convergence study in the step, the thick-layer rate, the volume weights, and a check that the
//! comparisons do see a wrong operator.
//!
//! The four comparisons with the adaptive references take minutes and are `#[ignore]`d (run
//! them with `-- --ignored`); `cargo test` runs the rest, and `tests/sphere_layer.rs` checks the
//! operator inside the solver (the JKR limit against the classical layer solver to 5e-11).

use elastocap::mesh::GridOptions;
use elastocap::model::cylinder_layer::CylinderOnLayer;
use elastocap::model::layer::{Base, LayerResponse};
use elastocap::model::layer_axisymmetric::{
    bessel_contact_factors, bessel_j0, gauss_legendre_panels, AxisymmetricLayer, Discretisation,
};
use elastocap::problem::Geometry;
use std::f64::consts::PI;

// ---------------------------------------------------------------------------------------------
// quadrature

/// Gauss–Legendre nodes and weights on `[−1, 1]` (Newton on the three-term recurrence).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

fn gl32() -> &'static [(f64, f64)] {
    static R: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
    R.get_or_init(|| gauss_legendre(32))
}

fn gl16() -> &'static [(f64, f64)] {
    static R: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
    R.get_or_init(|| gauss_legendre(16))
}

/// `∫_a^b f` with 32-point panels no wider than `width`.
fn panels(f: &dyn Fn(f64) -> f64, a: f64, b: f64, width: f64) -> f64 {
    let n = ((b - a) / width).ceil().max(1.0) as usize;
    let h = (b - a) / n as f64;
    let mut sum = 0.0;
    for p in 0..n {
        let lo = a + p as f64 * h;
        for &(x, w) in gl32() {
            sum += 0.5 * h * w * f(lo + 0.5 * h * (1.0 + x));
        }
    }
    sum
}

/// `(∫, ∫|·|)` over `[a, b]` with 16 points.
fn gl16_panel(f: &dyn Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    gl16().iter().fold((0.0, 0.0), |(s, t), &(x, w)| {
        let v = h * w * f(m + h * x);
        (s + v, t + v.abs())
    })
}

/// Adaptive Gauss–Legendre: a panel is accepted when 16 points on it and 16 on each half agree
/// to `tol` (absolute, halved with each bisection) or to `noise` times the panel's sum of
/// magnitudes (the integrand's own relative error: `ℒ` is tabulated to ~1e-14, so a quadrature
/// of it cannot be refined below that).
fn adaptive(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64, noise: f64) -> f64 {
    #[allow(clippy::too_many_arguments)]
    fn rec(
        f: &dyn Fn(f64) -> f64,
        a: f64,
        b: f64,
        whole: f64,
        tol: f64,
        noise: f64,
        depth: u32,
    ) -> f64 {
        let m = 0.5 * (a + b);
        let ((l, la), (r, ra)) = (gl16_panel(f, a, m), gl16_panel(f, m, b));
        if (l + r - whole).abs() <= tol.max(noise * (la + ra)) || depth > 24 {
            return l + r;
        }
        rec(f, a, m, l, 0.5 * tol, noise, depth + 1) + rec(f, m, b, r, 0.5 * tol, noise, depth + 1)
    }
    let n = 4;
    let h = (b - a) / n as f64;
    (0..n)
        .map(|i| {
            let (lo, hi) = (a + i as f64 * h, a + (i + 1) as f64 * h);
            rec(f, lo, hi, gl16_panel(f, lo, hi).0, tol / n as f64, noise, 0)
        })
        .sum()
}

// ---------------------------------------------------------------------------------------------
// test functions

/// A radial test displacement with its transforms.
#[derive(Clone, Copy, Debug)]
enum Profile {
    /// `e^{−a r²}` (volume `1/(2a)`).
    Gauss { a: f64 },
    /// `(1 − a r²) e^{−a r²}` (zero volume).
    FreeGauss { a: f64 },
    /// The contact's shape `(r² − 1)/2 + c` for `r < 1`, `c e^{−b(r² − 1)}` outside (a kink at
    /// the edge, as with adhesion).
    Contact { c: f64, b: f64 },
    /// The contact's shape inside, `c e^{−b(r − 1)}` outside (the exponential decay of a
    /// layer's surface; no closed-form projection, so not for the Abel reference).
    ContactExp { c: f64, b: f64 },
}

impl Profile {
    fn name(&self) -> String {
        match *self {
            Profile::Gauss { a } => format!("gauss a={a}"),
            Profile::FreeGauss { a } => format!("free gauss a={a}"),
            Profile::Contact { c, b } => format!("contact c={c:.4} b={b:.3}"),
            Profile::ContactExp { c, b } => format!("contact-exp c={c:.4} b={b:.3}"),
        }
    }

    /// The contact form with zero volume: `c = b/(4(b + 1))`.
    fn free_contact(b: f64) -> Profile {
        Profile::Contact {
            c: b / (4.0 * (b + 1.0)),
            b,
        }
    }

    /// The exponential contact form with zero volume.
    fn free_contact_exp(b: f64) -> Profile {
        Profile::ContactExp {
            c: 0.125 / (0.5 + 1.0 / b + 1.0 / (b * b)),
            b,
        }
    }

    fn height(&self, r: f64) -> f64 {
        match *self {
            Profile::ContactExp { c, b } => {
                if r < 1.0 {
                    0.5 * (r * r - 1.0) + c
                } else {
                    c * (-b * (r - 1.0)).exp()
                }
            }
            Profile::Gauss { a } => (-a * r * r).exp(),
            Profile::FreeGauss { a } => (1.0 - a * r * r) * (-a * r * r).exp(),
            Profile::Contact { c, b } => {
                if r < 1.0 {
                    0.5 * (r * r - 1.0) + c
                } else {
                    c * (-b * (r * r - 1.0)).exp()
                }
            }
        }
    }

    /// `∫_0^∞ H s ds`.
    fn volume(&self) -> f64 {
        match *self {
            Profile::Gauss { a } => 0.5 / a,
            Profile::FreeGauss { .. } => 0.0,
            Profile::Contact { c, b } => -0.125 + 0.5 * c + 0.5 * c / b,
            Profile::ContactExp { c, b } => -0.125 + 0.5 * c + c * (1.0 / b + 1.0 / (b * b)),
        }
    }

    /// Beyond this radius `H` is below 1e-20.
    fn end(&self) -> f64 {
        match *self {
            Profile::Gauss { a } | Profile::FreeGauss { a } => (50.0 / a).sqrt(),
            Profile::Contact { b, .. } => (1.0 + 50.0 / b).sqrt(),
            Profile::ContactExp { b, .. } => 1.0 + 50.0 / b,
        }
    }

    /// `Ĥ(k) = ∫_0^∞ H(s) J₀(ks) s ds`: closed forms, and for the contact's outside part the
    /// full Gaussian's transform minus the finite integral over `[0, 1]`.
    fn hankel(&self, k: f64) -> f64 {
        match *self {
            Profile::Gauss { a } => (-k * k / (4.0 * a)).exp() / (2.0 * a),
            Profile::FreeGauss { a } => k * k * (-k * k / (4.0 * a)).exp() / (8.0 * a * a),
            Profile::ContactExp { c, b } if k <= (0.5 * b).min(1.0) => {
                // the moment series as below; M_n outside = c Σ_j C(2n+1, j) j!/b^{j+1}
                let mut sum = self.volume();
                let mut coef = 1.0;
                for n in 1..60u32 {
                    let nf = f64::from(n);
                    coef *= -0.25 * k * k / (nf * nf);
                    let inside = c / (2.0 * nf + 2.0) - 1.0 / ((2.0 * nf + 2.0) * (2.0 * nf + 4.0));
                    let m = 2 * n + 1;
                    let (mut term, mut outside) = (1.0 / b, 1.0 / b);
                    for j in 1..=m {
                        term *= f64::from(m - j + 1) / b;
                        outside += term;
                    }
                    let add = coef * (inside + c * outside);
                    sum += add;
                    if add.abs() < 1e-20 * sum.abs().max(1e-300) {
                        break;
                    }
                }
                sum
            }
            Profile::ContactExp { c, b } => {
                // the outside part directly over [1, 1 + 46/b] (where it lives)
                let [j1x, j2x2, ..] = bessel_contact_factors(k);
                let inside = c * j1x - j2x2;
                let width = (3.0 / k.max(1.0)).min(0.25).min(2.0 / b);
                let outside = panels(
                    &|s| (-b * (s - 1.0)).exp() * bessel_j0(k * s) * s,
                    1.0,
                    1.0 + 46.0 / b,
                    width,
                );
                inside + c * outside
            }
            Profile::Contact { c, b } if k <= 1.0 => {
                // Σ_n (−1)ⁿ (k/2)^{2n}/(n!)² M_n, M_n = ∫ H s^{2n+1} ds, from n = 1 on plus V:
                // no cancellation of the O(1) parts at small k
                let mut sum = self.volume();
                let mut coef = 1.0; // (−1)ⁿ (k/2)^{2n}/(n!)²
                for n in 1..40u32 {
                    let nf = f64::from(n);
                    coef *= -0.25 * k * k / (nf * nf);
                    let inside = c / (2.0 * nf + 2.0) - 1.0 / ((2.0 * nf + 2.0) * (2.0 * nf + 4.0));
                    // (c/2) Σ_j n!/(n−j)! / b^{j+1}
                    let (mut term, mut outside) = (1.0 / b, 1.0 / b);
                    for j in 1..=n {
                        term *= f64::from(n - j + 1) / b;
                        outside += term;
                    }
                    let add = coef * (inside + 0.5 * c * outside);
                    sum += add;
                    if add.abs() < 1e-20 * sum.abs().max(1e-300) {
                        break;
                    }
                }
                sum
            }
            Profile::Contact { c, b } => {
                let [j1x, j2x2, ..] = bessel_contact_factors(k);
                let inside = c * j1x - j2x2;
                let full = c * b.exp() * (-k * k / (4.0 * b)).exp() / (2.0 * b);
                let width = (3.0 / k.max(1.0)).min(0.25);
                let part = panels(
                    &|s| c * (-b * (s * s - 1.0)).exp() * bessel_j0(k * s) * s,
                    0.0,
                    1.0,
                    width,
                );
                inside + full - part
            }
        }
    }

    /// `(A[H])'(y)` for `y ≥ 0` (odd in `y`).
    fn abel_derivative(&self, y: f64) -> f64 {
        match *self {
            Profile::Gauss { a } => -2.0 * a * y * (PI / a).sqrt() * (-a * y * y).exp(),
            Profile::FreeGauss { a } => {
                (PI / a).sqrt() * (-a * y * y).exp() * (2.0 * a * a * y.powi(3) - 3.0 * a * y)
            }
            Profile::Contact { c, b } => {
                let k = 2.0 * c * (PI * b).sqrt() * y;
                if y < 1.0 {
                    let v = (1.0 - y * y).sqrt();
                    2.0 * y * v - k * erfcx_scaled(b * (1.0 - y * y))
                } else {
                    -k * (-b * (y * y - 1.0)).exp()
                }
            }
            Profile::ContactExp { .. } => unreachable!("no closed-form projection"),
        }
    }

    fn kinked(&self) -> bool {
        matches!(self, Profile::Contact { .. } | Profile::ContactExp { .. })
    }

    fn edge_height(&self) -> Option<f64> {
        match *self {
            Profile::Contact { c, .. } | Profile::ContactExp { c, .. } => Some(c),
            _ => None,
        }
    }
}

/// `e^β erfc(√β)` for `β ≥ 0` (β ≤ 4): `e^β − (2√β/√π) Σ_n (2β)^n/(2n+1)!!`.
fn erfcx_scaled(beta: f64) -> f64 {
    let x = beta.sqrt();
    let (mut term, mut sum) = (1.0, 1.0);
    for n in 1..200 {
        term *= 2.0 * beta / (2 * n + 1) as f64;
        sum += term;
        if term < 1e-18 * sum {
            break;
        }
    }
    beta.exp() - 2.0 * x / PI.sqrt() * sum
}

// ---------------------------------------------------------------------------------------------
// references

/// The Hankel reference at the radii `rs`: `(π/T³)∫ (P − q) q J₀(qr/T) [Ĥ(q/T) − V] dq`
/// (the `− V` only on the incompressible layer, where `V = 0` here), 32-point panels up to
/// `q = 34` of width `min(0.25, 6T/(r + 3))`.
fn hankel_reference(
    layer: &AxisymmetricLayer,
    profile: Profile,
    rs: &[f64],
    cache: &mut Vec<(f64, f64, f64)>,
) -> Vec<f64> {
    let t = layer.thickness;
    let r_max = rs.iter().fold(1.0f64, |m, &r| m.max(r));
    let width = (6.0 * t / (r_max + 3.0)).min(0.25);
    if cache.is_empty() {
        let n = (34.0 / width).ceil() as usize;
        let h = 34.0 / n as f64;
        for p in 0..n {
            for &(x, w) in gl32() {
                let q = p as f64 * h + 0.5 * h * (1.0 + x);
                cache.push((q, 0.5 * h * w, profile.hankel(q / t)));
            }
        }
    }
    let vol = if layer.conserves_volume() {
        profile.volume()
    } else {
        0.0
    };
    rs.iter()
        .map(|&r| {
            let mut sum = 0.0;
            for &(q, w, hk) in cache.iter() {
                let ex = layer.response.stiffness_excess(q);
                sum += w * ex * q * bessel_j0(q * r / t) * (hk - vol);
            }
            PI / t.powi(3) * sum
        })
        .collect()
}

/// `ℒ_p(w) = −(p/π)[(π|w|/2) coth(π|w|/2) − 1]`, the regularised 1-D kernel of `p/sinh² q`.
fn ell_p(p: f64, w: f64) -> f64 {
    if p == 0.0 {
        return 0.0;
    }
    let x = 0.5 * PI * w.abs();
    let v = if x < 0.5 {
        // x coth x − 1 = Σ_{n≥1} 2^{2n} B_{2n} x^{2n}/(2n)!
        let x2 = x * x;
        x2 / 3.0 - x2 * x2 / 45.0 + 2.0 * x2.powi(3) / 945.0 - x2.powi(4) / 4725.0
            + 2.0 * x2.powi(5) / 93555.0
            - 1382.0 * x2.powi(6) / 638512875.0
            + 4.0 * x2.powi(7) / 18243225.0
            - 3617.0 * x2.powi(8) / 162820783125.0
    } else {
        x / x.tanh() - 1.0
    };
    -p / PI * v
}

/// The Abel (projection–slice) reference at the radii `rs`; `magnitude` (of `Σ_R`) sets the
/// absolute tolerances of the adaptive quadratures (1e-15 for `G'`, 1e-13 for `Σ_R`).
fn abel_reference(
    layer: &AxisymmetricLayer,
    profile: Profile,
    rs: &[f64],
    magnitude: f64,
) -> Vec<f64> {
    let t = layer.thickness;
    let resp: &LayerResponse = layer.response;
    let p = resp.pole();
    let ell = |w: f64| resp.kernel(0, w) + ell_p(p, w);
    let y_end = profile.end();
    // G'(x) = (π/T²) ∫_0^Y [ℒ̄((x−y)/T) − ℒ̄((x+y)/T)] (A[H])'(y) dy
    let g_prime = |x: f64| {
        let f = |y: f64| (ell((x - y) / t) - ell((x + y) / t)) * profile.abel_derivative(y);
        let tol = 1e-15 * magnitude;
        let mut cuts = vec![0.0, y_end];
        if profile.kinked() {
            cuts.push(1.0);
        }
        if x < y_end {
            cuts.push(x);
            cuts.push((x - 3.0 * t).max(0.0));
            cuts.push((x + 3.0 * t).min(y_end));
        }
        cuts.sort_by(|a, b| a.partial_cmp(b).unwrap());
        cuts.dedup();
        let mut sum = 0.0;
        for w in cuts.windows(2) {
            let (a, b) = (w[0], w[1]);
            if b <= a {
                continue;
            }
            if profile.kinked() && b == 1.0 {
                // y = 1 − u²: the √(1 − y) branch point of the projection at the edge
                let (ua, ub) = ((1.0 - b).sqrt(), (1.0 - a).sqrt());
                sum += adaptive(&|u| 2.0 * u * f(1.0 - u * u), ua, ub, tol, 1e-14);
            } else {
                sum += adaptive(&f, a, b, tol, 1e-14);
            }
        }
        PI / (t * t) * sum
    };
    rs.iter()
        .map(|&r| {
            // Σ_R(r) = −(1/π)∫_0^∞ G'(r cosh α) dα; G' decays like x⁻³
            let x_far = 1e6 * (1.0 + t) * (1.0 + y_end);
            let alpha_end = (x_far / r).acosh();
            let f = |a: f64| g_prime(r * a.cosh());
            // breakpoints where x = r cosh α passes the scales 1, T, y_end
            let mut cuts = vec![0.0, alpha_end];
            for x in [1.0, y_end, t, 10.0 * t, 100.0 * t] {
                if x > r {
                    cuts.push((x / r).acosh());
                }
            }
            cuts.sort_by(|a, b| a.partial_cmp(b).unwrap());
            cuts.dedup();
            let mut sum = 0.0;
            for w in cuts.windows(2) {
                // G' carries the cancellation ~1/T of the broad kernel against the profile
                let noise = (1e-13 * t).max(1e-12);
                sum += adaptive(&f, w[0], w[1], 1e-13 * magnitude, noise);
            }
            -sum / PI
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// the library on functions

/// `Σ_R` by the library with the outside part on Gauss–Legendre nodes (the contact form: nodes
/// on `[1, end]` plus the closed-form contact; otherwise nodes on `[0, end]`).
fn library_on_function(layer: &AxisymmetricLayer, profile: Profile, rs: &[f64]) -> Vec<f64> {
    let t = layer.thickness;
    let start = if profile.kinked() { 1.0 } else { 0.0 };
    let (nodes, weights) = gauss_legendre_panels(start, profile.end(), (1.5 * t).min(0.5));
    let reach = rs.iter().fold(profile.end(), |m, &r| m.max(r));
    let d = layer.discretise(&nodes, &weights, reach).unwrap();
    let heights: Vec<f64> = nodes.iter().map(|&s| profile.height(s)).collect();
    let edge = profile.edge_height();
    rs.iter().map(|&r| d.stress_at(r, &heights, edge)).collect()
}

fn radii(t: f64) -> Vec<f64> {
    let mut rs = vec![0.05, 0.3, 0.6, 0.9, 0.99];
    for g in [
        1e-6, 1e-3, 0.01, 0.05, 0.1, 0.2, 0.4, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0,
    ] {
        rs.push(1.0 + g);
    }
    for m in [0.5, 2.0, 5.0, 10.0, 20.0] {
        rs.push(1.0 + m * t);
    }
    rs.sort_by(|a, b| a.partial_cmp(b).unwrap());
    rs.dedup();
    rs
}

fn layers() -> Vec<(f64, Base)> {
    vec![
        (0.0, Base::Bonded),
        (0.3, Base::Bonded),
        (0.5, Base::Bonded),
        (0.0, Base::Sliding),
        (0.3, Base::Sliding),
        (0.5, Base::Sliding),
    ]
}

fn profiles(layer: &AxisymmetricLayer) -> Vec<Profile> {
    let mut v = vec![Profile::FreeGauss { a: 1.0 }, Profile::free_contact(1.0)];
    if !layer.conserves_volume() {
        v.push(Profile::Gauss { a: 1.0 });
        v.push(Profile::Contact { c: 0.3, b: 1.0 });
    }
    v
}

/// `max |a − b| / max |b|`.
fn relative(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

/// The rounding floor of `Σ_R` relative to `max|Σ_R|`: the response to the rounding of the
/// volume (sums of ~10³ terms: ~1e-15 of `∫|H| s ds`), `1e-15 (π/T³) ∫(P − q) q dq ∫|H| s ds`.
/// It matters only for a zero-volume profile on a thick compressible layer, where `Σ_R ~ T⁻⁵`
/// is the small remainder of a volume response `~T⁻³` (`~1e-15 T²` relative: 1e-9 at T = 1000).
fn rounding_floor(layer: &AxisymmetricLayer, profile: Profile, max_stress: f64) -> f64 {
    if layer.conserves_volume() {
        return 0.0;
    }
    let t = layer.thickness;
    let i1 = panels(&|q| layer.response.stiffness_excess(q) * q, 0.0, 40.0, 0.25);
    let mass = panels(&|s| profile.height(s).abs() * s, 0.0, profile.end(), 0.05);
    1e-15 * PI / t.powi(3) * i1 * mass / max_stress
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

// ---------------------------------------------------------------------------------------------
// tests

/// Analytic profiles: the library (on Gauss–Legendre nodes) against the Hankel reference at 23
/// radii inside and outside the contact, T ∈ {0.1, 1, 10, 1000}, six layers: within 1e-10 of
/// `max|Σ_R|` (plus the rounding floor of [`rounding_floor`]).
#[test]
#[ignore = "minutes (adaptive quadrature references): cargo test --test layer_axisymmetric -- --ignored"]
fn functions_match_the_hankel_reference() {
    let mut worst: f64 = 0.0;
    let mut failures = Vec::new();
    for (nu, base) in layers() {
        for t in [0.1, 1.0, 10.0, 1000.0] {
            let layer = AxisymmetricLayer::new(t, nu, base).unwrap();
            let rs = radii(t);
            for profile in profiles(&layer) {
                let lib = library_on_function(&layer, profile, &rs);
                let reference = hankel_reference(&layer, profile, &rs, &mut Vec::new());
                let err = relative(&lib, &reference);
                let scale = max_abs(&reference);
                let floor = rounding_floor(&layer, profile, scale);
                eprintln!(
                    "hankel  nu {nu} {base:7} T {t:6}: {:28} max|Σ_R| {scale:9.3e}  rel err \
                     {err:.1e} (floor {floor:.0e})",
                    profile.name()
                );
                if floor < 1e-12 {
                    worst = worst.max(err);
                }
                if err >= 1e-10 + 10.0 * floor {
                    failures.push(format!(
                        "nu {nu} {base} T {t} {}: {err:.2e}",
                        profile.name()
                    ));
                }
            }
        }
    }
    eprintln!("worst relative error against the Hankel reference (floor < 1e-12): {worst:.2e}");
    assert!(failures.is_empty(), "{failures:#?}");
}

/// Analytic profiles against the Abel reference (projection–slice with the cylinder's `ℒ`, no
/// Bessel function) at 6 of the radii, T ∈ {0.1, 1, 10}, the compressible layers (the sliding
/// layer does not depend on ν). Left to the Hankel reference: T = 1000, where the real-space
/// convolution of the broad kernel with the narrow profile cancels to 1/T (V ≠ 0) or 1/T³
/// (V = 0) and the adaptive quadrature of the reference cannot converge below that noise; and
/// the incompressible layer, whose `ℒ_p` grows linearly, so that its convolution with the
/// zero-volume projection cancels likewise and the reference takes minutes.
#[test]
#[ignore = "minutes (adaptive quadrature references): cargo test --test layer_axisymmetric -- --ignored"]
fn functions_match_the_abel_reference() {
    let mut worst: f64 = 0.0;
    let mut failures = Vec::new();
    for (nu, base) in [
        (0.0, Base::Bonded),
        (0.3, Base::Bonded),
        (0.5, Base::Sliding),
    ] {
        for t in [0.1, 1.0, 10.0] {
            let layer = AxisymmetricLayer::new(t, nu, base).unwrap();
            let rs: Vec<f64> = radii(t).into_iter().step_by(4).collect();
            for profile in [
                Profile::Gauss { a: 1.0 },
                Profile::Contact { c: 0.3, b: 1.0 },
            ] {
                let lib = library_on_function(&layer, profile, &rs);
                let reference = abel_reference(&layer, profile, &rs, max_abs(&lib));
                let err = relative(&lib, &reference);
                eprintln!(
                    "abel    nu {nu} {base:7} T {t:6}: {:28} rel err {err:.1e}",
                    profile.name()
                );
                worst = worst.max(err);
                if err >= 1e-10 {
                    failures.push(format!(
                        "nu {nu} {base} T {t} {}: {err:.2e}",
                        profile.name()
                    ));
                }
            }
        }
    }
    eprintln!("worst relative error against the Abel reference: {worst:.2e}");
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The grid of the solver for the layer (as the cylinder's, `Grid::layered`), with `S`.
fn grid_for(t: f64, nu: f64, base: Base, step: f64) -> elastocap::mesh::Grid {
    let geometry = CylinderOnLayer::new(t, nu, base).unwrap();
    let options = GridOptions {
        step,
        ..GridOptions::default()
    };
    geometry.grid(0.01, &options)
}

/// The contact profile on the grid: the exponential outside part (as a layer's surface decays),
/// made to decay before the grid's end. (A Gaussian `e^{−b e^{2τ}}` is analytic only in
/// `|Im τ| < π/4` of the grid's logarithmic variable and converges like `e^{−π²/(2h)}`;
/// `e^{−b e^τ}` in `|Im τ| < π/2`, like `e^{−π²/h}`.)
fn grid_profile(grid: &elastocap::mesh::Grid, volume_free: bool) -> Profile {
    let end = *grid.gap.last().unwrap();
    let b = (55.0 / end).max(1.0);
    if volume_free {
        Profile::free_contact_exp(b)
    } else {
        Profile::ContactExp { c: 0.3, b }
    }
}

/// `Σ_R` at every node and at the radii `rs` through the dense weights, and the same from the
/// Hankel reference, for the contact profile on the solver's grid.
fn grid_case(
    layer: &AxisymmetricLayer,
    grid: &elastocap::mesh::Grid,
    profile: Profile,
    rs: &[f64],
) -> (f64, f64, usize) {
    let d: Discretisation = layer.on_grid(grid).unwrap();
    let c = profile.edge_height().unwrap();
    let h: Vec<f64> = d.nodes().iter().map(|&s| profile.height(s)).collect();
    let w = d.node_weights();
    let n = w.n;
    let at_nodes: Vec<f64> = (0..n)
        .map(|j| {
            let row = &w.matrix[j * n..(j + 1) * n];
            row.iter().zip(&h).map(|(a, b)| a * b).sum::<f64>() + w.edge[j] * c + w.own[j]
        })
        .collect();
    // every node up to where H is negligible, at least 20 of them
    let nodes: Vec<usize> = (0..n).filter(|&j| d.nodes()[j] < profile.end()).collect();
    let pick: Vec<usize> = nodes
        .iter()
        .copied()
        .step_by((nodes.len() / 24).max(1))
        .collect();
    assert!(pick.len() >= 20, "{} nodes", pick.len());
    let node_radii: Vec<f64> = pick.iter().map(|&j| d.nodes()[j]).collect();
    let mut cache = Vec::new();
    let all: Vec<f64> = node_radii.iter().chain(rs).copied().collect();
    let reference = hankel_reference(layer, profile, &all, &mut cache);
    let lib: Vec<f64> = pick
        .iter()
        .map(|&j| at_nodes[j])
        .chain(rs.iter().map(|&r| d.stress_at(r, &h, Some(c))))
        .collect();
    let k = pick.len();
    (
        relative(&lib[..k], &reference[..k]),
        relative(&lib[k..], &reference[k..]),
        n,
    )
}

/// The solver's grid: the dense matrix at the nodes and the weights at radii inside and outside
/// the contact, against the Hankel reference (≥ 20 nodes), at the default step 0.3 (0.2 on the
/// incompressible layer, as for the cylinder).
#[test]
#[ignore = "minutes (adaptive quadrature references): cargo test --test layer_axisymmetric -- --ignored"]
fn grid_weights_match_the_reference() {
    for (nu, base) in layers() {
        for t in [0.1, 1.0, 10.0, 1000.0] {
            let layer = AxisymmetricLayer::new(t, nu, base).unwrap();
            let step = if layer.conserves_volume() { 0.2 } else { 0.3 };
            let grid = grid_for(t, nu, base, step);
            let profile = grid_profile(&grid, layer.conserves_volume());
            let rs = [0.0, 0.4, 0.95, 1.0 + 1e-4, 1.3, 1.0 + t];
            let (e_nodes, e_radii, n) = grid_case(&layer, &grid, profile, &rs);
            eprintln!(
                "grid    nu {nu} {base:7} T {t:6}: n {n:3} {:28} nodes {e_nodes:.1e}  radii {e_radii:.1e}",
                profile.name()
            );
            assert!(e_nodes < 1e-10 && e_radii < 1e-10, "nu {nu} {base} T {t}");
        }
    }
}

/// Convergence in the step of the grid: the error falls as the step shrinks, like `e^{−c/h}`.
#[test]
#[ignore = "minutes (adaptive quadrature references): cargo test --test layer_axisymmetric -- --ignored"]
fn grid_converges_with_the_step() {
    for (nu, base) in [
        (0.3, Base::Bonded),
        (0.5, Base::Bonded),
        (0.5, Base::Sliding),
    ] {
        for t in [0.1, 1.0, 1000.0] {
            let layer = AxisymmetricLayer::new(t, nu, base).unwrap();
            let mut errors = Vec::new();
            for step in [0.8, 0.6, 0.45, 0.3, 0.2] {
                let grid = grid_for(t, nu, base, step);
                // the profile of the finest grid, for all steps
                let profile = grid_profile(&grid_for(t, nu, base, 0.2), layer.conserves_volume());
                let (e, _, n) = grid_case(&layer, &grid, profile, &[0.5]);
                errors.push((step, n, e));
            }
            let text: Vec<String> = errors
                .iter()
                .map(|(h, n, e)| format!("h {h} n {n}: {e:.1e}"))
                .collect();
            eprintln!("step    nu {nu} {base:7} T {t:6}: {}", text.join(", "));
            for w in errors.windows(2) {
                assert!(
                    w[1].2 < w[0].2 || w[1].2 < 1e-12,
                    "nu {nu} {base} T {t}: {errors:?}"
                );
            }
            assert!(errors[0].2 > 10.0 * errors[4].2, "{errors:?}");
            assert!(errors[4].2 < 1e-10, "{errors:?}");
        }
    }
}

/// Thick layers: `T³ Σ_R → π V ∫(P − q) q dq` (V ≠ 0) and `T⁵ Σ_R → π Ĥ₂ ∫(P − q) q³ dq`
/// (V = 0, `Ĥ₂ = −¼∫H s³ ds`), each with a remainder `O(T⁻²)`.
#[test]
fn thick_layers_approach_the_half_space_at_the_rate_of_the_multiplier() {
    for (nu, base) in layers() {
        let resp = LayerResponse::get(nu, base).unwrap();
        let moment = |m: i32| panels(&|q| resp.stiffness_excess(q) * q.powi(m), 0.0, 40.0, 0.25);
        let probe = [0.0, 0.5, 2.0];
        let mut cases = vec![(Profile::FreeGauss { a: 1.0 }, 5)];
        if resp.pole() == 0.0 {
            cases.push((Profile::Gauss { a: 1.0 }, 3));
        }
        for (profile, power) in cases {
            let limit = match profile {
                // ∫ H s³ ds of (1 − r²)e^{−r²} = 1/2 − 1 = −1/2: Ĥ₂ = 1/8
                Profile::FreeGauss { a: _ } => PI * 0.125 * moment(3),
                _ => PI * profile.volume() * moment(1),
            };
            let mut dev = Vec::new();
            for t in [1e2, 1e3, 1e4] {
                let layer = AxisymmetricLayer::new(t, nu, base).unwrap();
                let s = library_on_function(&layer, profile, &probe);
                let d = s
                    .iter()
                    .map(|v| (v * t.powi(power) / limit - 1.0).abs())
                    .fold(0.0f64, f64::max);
                dev.push(d);
            }
            eprintln!(
                "thick   nu {nu} {base:7} {:16}: |T^{power} Σ_R/limit − 1| at T = 1e2, 1e3, 1e4: \
                 {:.2e} {:.2e} {:.2e}",
                profile.name(),
                dev[0],
                dev[1],
                dev[2]
            );
            assert!(dev[0] < 0.05, "{dev:?}");
            assert!(dev[1] < dev[0] / 50.0 && dev[2] < dev[1] / 50.0, "{dev:?}");
        }
    }
}

/// The volume weights integrate `∫ H s ds` with the kernel's quadrature.
#[test]
fn volume_weights_integrate_the_volume() {
    for t in [0.1, 1.0, 1000.0] {
        let layer = AxisymmetricLayer::new(t, 0.5, Base::Bonded).unwrap();
        let grid = grid_for(t, 0.5, Base::Bonded, 0.2);
        let d = layer.on_grid(&grid).unwrap();
        for profile in [grid_profile(&grid, true), grid_profile(&grid, false)] {
            let c = profile.edge_height().unwrap();
            let (v, a, b) = d.volume_weights();
            let vol: f64 = v
                .iter()
                .zip(d.nodes())
                .map(|(w, &s)| w * profile.height(s))
                .sum::<f64>()
                + a * c
                + b;
            assert!(
                (vol - profile.volume()).abs() < 1e-13,
                "T {t}: {vol} vs {}",
                profile.name()
            );
        }
    }
}

/// The comparisons see a wrong operator: dropping the contact's own term, or the layer of
/// another Poisson ratio, is off by far more than the tolerance.
#[test]
fn the_references_detect_a_wrong_operator() {
    let t = 1.0;
    let layer = AxisymmetricLayer::new(t, 0.3, Base::Bonded).unwrap();
    let other = AxisymmetricLayer::new(t, 0.0, Base::Bonded).unwrap();
    let profile = Profile::Contact { c: 0.3, b: 1.0 };
    let rs = radii(t);
    let reference = hankel_reference(&layer, profile, &rs, &mut Vec::new());
    let abel = abel_reference(&layer, profile, &rs, max_abs(&reference));
    assert!(relative(&abel, &reference) < 1e-10);
    let wrong = library_on_function(&other, profile, &rs);
    assert!(relative(&wrong, &reference) > 1e-3);
    // the contact's shape missing
    let (nodes, weights) = gauss_legendre_panels(1.0, profile.end(), 0.5);
    let d = layer.discretise(&nodes, &weights, 30.0).unwrap();
    let h: Vec<f64> = nodes.iter().map(|&s| profile.height(s)).collect();
    let no_shape: Vec<f64> = rs
        .iter()
        .map(|&r| {
            let w = d.weights_at(r);
            w.row.iter().zip(&h).map(|(a, b)| a * b).sum::<f64>() + w.edge * 0.3
        })
        .collect();
    assert!(relative(&no_shape, &reference) > 1e-3);
    assert!(relative(&no_shape, &abel) > 1e-3);
}

/// The cost of the dense weights for n = 250 nodes (`cargo test --release -p elastocap --test
/// layer_axisymmetric -- --ignored --nocapture`).
#[test]
#[ignore]
fn timing_of_the_dense_weights() {
    for (nu, base) in [(0.3, Base::Bonded), (0.5, Base::Bonded)] {
        for t in [0.1, 1.0, 10.0, 1000.0] {
            let layer = AxisymmetricLayer::new(t, nu, base).unwrap();
            // a grid of about 250 nodes: the solver's, with its step chosen for the count
            let mut step = 0.3;
            let mut grid = grid_for(t, nu, base, step);
            for _ in 0..30 {
                let ratio = grid.len() as f64 / 250.0;
                if (ratio - 1.0).abs() < 0.01 {
                    break;
                }
                step *= ratio;
                grid = grid_for(t, nu, base, step);
            }
            let start = std::time::Instant::now();
            let mut reps = 0;
            let mut d = layer.on_grid(&grid).unwrap();
            let mut w = d.node_weights();
            while start.elapsed().as_secs_f64() < 1.0 || reps < 3 {
                d = layer.on_grid(&grid).unwrap();
                w = d.node_weights();
                reps += 1;
            }
            let per = start.elapsed().as_secs_f64() / reps as f64;
            let t0 = std::time::Instant::now();
            let _ = layer.on_grid(&grid).unwrap();
            let table = t0.elapsed().as_secs_f64();
            eprintln!(
                "timing  nu {nu} {base:7} T {t:6}: n {} (step {step:.3}), rule N {}, table {:.1} ms, total {:.1} ms",
                w.n,
                d.rule_len(),
                1e3 * table,
                1e3 * per
            );
        }
    }
}
