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

/// Hertz limit: `F = 1` at `A = 0`, `S → 0`.
pub const HERTZ_LOAD: f64 = 1.0;

/// Liquid limit `S → ∞` at zero load: `A → 1` (the free surface leaves the indenter flat).
pub const LIQUID_ADHESION: f64 = 1.0;
