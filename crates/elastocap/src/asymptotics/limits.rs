//! Closed-form limits of the contact problem, which the solver must reproduce.

use std::f64::consts::PI;

/// JKR adhesion law of the cylinder at `S → 0` (eqs. 11, 15):
/// `K = (1 − F)/2^{3/2} = A S^{1/2}/π`, i.e. `A = π (1 − F) / (2^{3/2} S^{1/2})`.
pub fn cylinder_jkr_adhesion(tension: f64, load: f64) -> f64 {
    PI * (1.0 - load) / (8f64.sqrt() * tension.sqrt())
}

/// Stress-intensity factor of the singular cylinder outer solution `u₀ ≃ X − K (X−1)^{-1/2}`:
/// `K = (1 − F)/2^{3/2}`.
pub fn cylinder_stress_intensity(load: f64) -> f64 {
    (1.0 - load) / 8f64.sqrt()
}

/// JKR pull-off load of the cylinder under load control, `F_c = −3`.
pub const CYLINDER_PULL_OFF_LOAD: f64 = -3.0;

// ---------------------------------------------------------------------------------------------
// Outer (S = 0) solutions, stress intensity and the JKR laws of both geometries
// ---------------------------------------------------------------------------------------------

/// `√(X² − 1)` for `X = 1 + ξ`, without cancellation near the edge.
fn sqrt_x2_minus_1(gap: f64) -> f64 {
    (gap * (2.0 + gap)).sqrt()
}

/// The singular outer solution of the cylinder at `S = 0` (paper eq. 10), outside the contact,
/// as a function of the gap `ξ = X − 1 > 0`:
///
/// $$ H_0'(X) = X - \sqrt{X^2-1} - \frac{1-F}{2\sqrt{X^2-1}}
///    = \frac{F}{2\sqrt{X^2-1}} - \frac{1}{2\sqrt{X^2-1}\,(X+\sqrt{X^2-1})^2} . $$
///
/// It is the Hertz slope `X − √(X²−1)` (load 1) plus a flat-punch slope `−c/√(X²−1)`
/// (`Σ = PV∫ u/(X−T) dT` of both vanishes for `X > 1`, and both have `u = X`, resp. 0, inside up
/// to a rigid shift); the far field `u ~ F/(2X)` fixes `c = (1 − F)/2`. Near the edge
/// `H₀' ≃ X − K (X−1)^{-1/2}` with `K = c/√2 = (1 − F)/2^{3/2}` ([`cylinder_stress_intensity`]).
/// The second form is evaluated (no cancellation far out, where `H₀' = O(X⁻³)` at `F = 0`).
pub fn cylinder_outer_slope(gap: f64, load: f64) -> f64 {
    let r = sqrt_x2_minus_1(gap);
    let s = 1.0 + gap + r;
    (load - 1.0 / (s * s)) / (2.0 * r)
}

/// `Σ_{n≥2} d_n z^n` with `d_n = b_n/(2n+1) + b_n/(2n−1) − (2/3) b_{n−1}`, `b_n = (2n)!/(4ⁿ(n!)²)`,
/// for `0 ≤ z ≤ 1/9` (40 terms: remainder below 1e-36 relative).
fn sphere_zero_load_series(z: f64) -> f64 {
    let mut sum = 0.0;
    let mut b_prev = 0.5; // b_1
    let mut power = z;
    for n in 2..=40 {
        let nf = f64::from(n);
        let b = b_prev * (2.0 * nf - 1.0) / (2.0 * nf);
        power *= z;
        sum += (b / (2.0 * nf + 1.0) + b / (2.0 * nf - 1.0) - 2.0 / 3.0 * b_prev) * power;
        b_prev = b;
    }
    sum
}

/// The sphere's outer slope at zero load for `X ≥ 3`,
/// `(2/π)[X arcsin(1/X) − √(X²−1)/X] − (4/(3π))/(X√(X²−1))`, by its series in `z = 1/X²` (the
/// two terms cancel to `−4/(15πX⁴) + …`).
fn sphere_zero_load_far(gap: f64) -> f64 {
    let x = 1.0 + gap;
    2.0 / PI * sphere_zero_load_series(1.0 / (x * x))
}

/// The flat-punch slope of the sphere per unit load deficit, `(4/(3π))/(X√(X²−1))`.
fn sphere_punch_slope(gap: f64) -> f64 {
    4.0 / (3.0 * PI) / ((1.0 + gap) * sqrt_x2_minus_1(gap))
}

/// The singular outer solution of the sphere at `S = 0` (the JKR field), outside the contact,
/// as a function of the gap `ξ = X − 1 > 0`:
///
/// $$ H_0'(X) = \frac2\pi\Big[X\arcsin\frac1X - \frac{\sqrt{X^2-1}}{X}\Big]
///    - \frac{4(1-F)}{3\pi}\,\frac{1}{X\sqrt{X^2-1}} . $$
///
/// The first term is the Hertz slope ([`sphere_hertz_slope`], load 1): the derivative of the
/// Hertz surface `H = −(1/π)[(2 − X²) arcsin(1/X) + √(X²−1)]`, continuous with `H = X²/2 − 1`
/// inside. The second is the slope of a flat punch, whose surface outside is
/// `(2/π) arcsin(1/X)` per unit indentation. With the far-field load `F = (3π/4) lim X² u`
/// (THEORY.md), Hertz carries 1 and a punch of depth `c` carries `−3c/2`, so `c = 2(1 − F)/3`.
/// Near the edge `H₀' ≃ X − K(X−1)^{-1/2}` with `K = 2c/(π√2) = 2^{3/2}(1 − F)/(3π)`
/// ([`sphere_stress_intensity`]). For `X < 3` evaluated as written; for `X ≥ 3` as
/// `F·(4/(3π))/(X√(X²−1))` plus the zero-load slope by its series in `1/X²` (it is `O(X⁻⁴)`),
/// which avoids the cancellation of the two terms far out.
pub fn sphere_outer_slope(gap: f64, load: f64) -> f64 {
    if gap < 2.0 {
        sphere_hertz_slope(gap) - (1.0 - load) * sphere_punch_slope(gap)
    } else {
        load * sphere_punch_slope(gap) + sphere_zero_load_far(gap)
    }
}

/// The Hertz slope of the sphere outside the contact, `(2/π)[X arcsin(1/X) − √(X²−1)/X]`
/// (= [`sphere_outer_slope`] at `F = 1`): 1 at the edge, `4/(3πX²)` far away. Directly for
/// `X < 3`, beyond as the punch slope plus the zero-load series (no cancellation either way).
pub fn sphere_hertz_slope(gap: f64) -> f64 {
    let x = 1.0 + gap;
    if gap < 2.0 {
        let r = sqrt_x2_minus_1(gap);
        2.0 / PI * (x * 1f64.atan2(r) - r / x)
    } else {
        sphere_punch_slope(gap) + sphere_zero_load_far(gap)
    }
}

/// Stress-intensity factor of the singular sphere outer solution `u₀ ≃ X − K (X−1)^{-1/2}`:
/// `K = 2^{3/2}(1 − F)/(3π)` (from the flat-punch term of [`sphere_outer_slope`]).
pub fn sphere_stress_intensity(load: f64) -> f64 {
    8f64.sqrt() * (1.0 - load) / (3.0 * PI)
}

/// The stress-intensity factor of the inner (similarity) solution, `K = A S^{1/2}/π`: the
/// far field `A 𝓗'(ζ) ≃ −A/(π ζ^{1/2})` of the edge layer written in `X − 1 = S ζ`
/// (eqs. 15, 16, left-hand sides).
pub fn inner_stress_intensity(tension: f64, adhesion: f64) -> f64 {
    adhesion * tension.sqrt() / PI
}

/// JKR adhesion law of the sphere at `S → 0` (eq. 16): `K = 2^{3/2}(1 − F)/(3π) = A S^{1/2}/π`,
/// i.e. `A = 2^{3/2}(1 − F)/(3 S^{1/2})`; at zero load `A S^{1/2} = (8/9)^{1/2}`.
pub fn sphere_jkr_adhesion(tension: f64, load: f64) -> f64 {
    8f64.sqrt() * (1.0 - load) / (3.0 * tension.sqrt())
}

/// The cylinder's JKR law (eq. 15) solved for the load: `F = 1 − 2^{3/2} A S^{1/2}/π`.
pub fn cylinder_jkr_load(tension: f64, adhesion: f64) -> f64 {
    1.0 - 8f64.sqrt() * adhesion * tension.sqrt() / PI
}

/// The sphere's JKR law (eq. 16) solved for the load: `F = 1 − (3/2^{3/2}) A S^{1/2}`.
pub fn sphere_jkr_load(tension: f64, adhesion: f64) -> f64 {
    1.0 - 3.0 / 8f64.sqrt() * adhesion * tension.sqrt()
}

/// JKR pull-off load of the sphere under load control, `F_c = −1` (`f_c = −(3/2)πWR`).
pub const SPHERE_PULL_OFF_LOAD: f64 = -1.0;

/// A point of the JKR family at fixed material: `S`, `A = (A/S)·S`, `F`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FamilyPoint {
    /// Surface tension number `S` (∝ 1/ℓ at fixed material).
    pub tension: f64,
    /// Adhesion number `A` (∝ 1/ℓ at fixed material).
    pub adhesion: f64,
    /// Load `F`.
    pub load: f64,
}

/// JKR pull-off of the cylinder under load control, for the material constant
/// `m = A/S = (2/π)(2W)^{1/2} R μ/γ^{3/2}`.
///
/// Along the family `A = m S` the JKR law reads `1 − F = (2^{3/2} m/π) S^{3/2}`, and the physical
/// load `f = π μ ℓ² F/R ∝ F/S²` (ℓ ∝ 1/S) is smallest where `d(F S^{-2})/dS = 0`, i.e. where
/// `(2^{3/2} m/π) S^{3/2} = 4`: `S_c = (√2 π/m)^{2/3}` and `F_c = −3` ([`CYLINDER_PULL_OFF_LOAD`]);
/// in physical terms `ℓ_c³ = W R²/(2πμ)`.
pub fn cylinder_jkr_pull_off(adhesion_per_tension: f64) -> FamilyPoint {
    let tension = (2f64.sqrt() * PI / adhesion_per_tension).powf(2.0 / 3.0);
    FamilyPoint {
        tension,
        adhesion: adhesion_per_tension * tension,
        load: CYLINDER_PULL_OFF_LOAD,
    }
}

/// JKR pull-off of the sphere under load control, for the material constant `m = A/S`.
///
/// Along `A = m S` the JKR law reads `1 − F = (3 m/2^{3/2}) S^{3/2}`, the physical load
/// `f = 16 μ ℓ³ F/(3R) ∝ F/S³` is smallest where `(3m/2^{3/2}) S^{3/2} = 2`:
/// `S_c = (2^{5/2}/(3m))^{2/3}` and `F_c = −1` ([`SPHERE_PULL_OFF_LOAD`]), i.e.
/// `f_c = −(3/2)πWR`.
pub fn sphere_jkr_pull_off(adhesion_per_tension: f64) -> FamilyPoint {
    let tension = (32f64.sqrt() / (3.0 * adhesion_per_tension)).powf(2.0 / 3.0);
    FamilyPoint {
        tension,
        adhesion: adhesion_per_tension * tension,
        load: SPHERE_PULL_OFF_LOAD,
    }
}
