//! The cylinder indenter (plane strain), paper eq. 9.

use crate::kernel::{log_kernel_weight, Abscissa, SincTables};
use crate::mesh::Grid;
use crate::problem::{Geometry, LoadFunctional, SurfaceDisplacement};
use std::f64::consts::PI;

/// The cylinder (plane strain), paper eq. 9:
/// $S u'(X) = -\int_1^\infty \frac{2T u(T)}{T^2 - X^2} dT - [2 + X\ln|\frac{X-1}{X+1}|]$.
///
/// Integrated by parts in `T`, with `u(∞) = 0`, the stress is
/// $\Sigma(X) = -2 - X\ln|\tfrac{X-1}{X+1}| + u(1^+)\ln|X^2 - 1| + \int_1^\infty u'(T)\ln|T^2 - X^2|\,dT$,
/// valid inside and outside the contact: a logarithmic kernel acting on the stress itself.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Cylinder;

/// `ln((X−1)/(X+1))` outside, by the gap, without cancellation.
fn log_ratio_outside(gap: f64, tau: f64) -> f64 {
    if gap < 1.0 {
        tau - (2.0 + gap).ln()
    } else {
        (-2.0 / (2.0 + gap)).ln_1p()
    }
}

/// `ln((1−X)/(1+X))` for `0 ≤ X < 1`, given `1 − X` too.
fn log_ratio_inside(x: f64, depth: f64) -> f64 {
    if x <= 0.5 {
        (-2.0 * x / (1.0 + x)).ln_1p()
    } else {
        depth.ln() - (1.0 + x).ln()
    }
}

impl Geometry for Cylinder {
    fn name(&self) -> &'static str {
        "cylinder"
    }

    fn equation(&self) -> &'static str {
        "local contact equation (paper eq. 9)"
    }

    fn load_unit(&self) -> &'static str {
        "f_2D R/(pi mu l^2)"
    }

    fn curvature_weight(&self, _x: f64) -> f64 {
        0.0
    }

    /// $\Sigma_c(X) = -2 - X \ln|\frac{X-1}{X+1}|$.
    fn contact_stress(&self, at: &Abscissa) -> f64 {
        match *at {
            Abscissa::Inside { x, depth } => -2.0 - x * log_ratio_inside(x, depth),
            Abscissa::Outside { gap, tau, .. } => -2.0 - (1.0 + gap) * log_ratio_outside(gap, tau),
        }
    }

    /// $E(X) = \ln|X^2 - 1|$.
    fn edge_stress(&self, at: &Abscissa) -> f64 {
        match *at {
            Abscissa::Inside { x, depth } => {
                if x <= 0.5 {
                    (-x * x).ln_1p()
                } else {
                    depth.ln() + (1.0 + x).ln()
                }
            }
            Abscissa::Outside { gap, tau, .. } => tau + (2.0 + gap).ln(),
        }
    }

    fn kernel_weights(
        &self,
        grid: &Grid,
        tables: &SincTables,
        at: &Abscissa,
        k: usize,
    ) -> (f64, f64) {
        (log_kernel_weight(grid, tables, at, k), 0.0)
    }

    /// $F = \frac{4S}{\pi^2}u(1^+) + \frac{4}{\pi^2}\big[1 + \int_1^\infty u \ln\frac{T+1}{T-1}dT\big]$
    /// (THEORY.md), integrated by parts with
    /// $Q(T) = (T+1)\ln(T+1) - (T-1)\ln(T-1)$ and the decay condition
    /// $u(1^+) = -\int_1^\infty u'$: $F = \frac{4}{\pi^2}[1 + S u(1^+) - \int_1^\infty u' (Q - 2\ln 2)]$.
    /// Subtracting $Q(1) = 2\ln 2$ removes a cancellation that costs three digits at S = 10⁻⁶.
    fn load_functional(&self, tension: f64, grid: &Grid) -> LoadFunctional {
        let c = 4.0 / (PI * PI);
        let weights = (0..grid.len())
            .map(|k| {
                let xi = grid.gap[k];
                let tail = if xi < 1.0 {
                    (2.0 + xi).ln() - grid.tau[k]
                } else {
                    (2.0 / xi).ln_1p()
                };
                let q_minus = 2.0 * (0.5 * xi).ln_1p() + xi * tail;
                -c * grid.step * q_minus
            })
            .collect();
        LoadFunctional {
            contact: c,
            edge: c * tension,
            weights,
            slope_weights: Vec::new(),
        }
    }

    fn surface(&self) -> Option<&dyn SurfaceDisplacement> {
        Some(self)
    }

    fn load_from_far_field(&self, x: f64, slope: f64) -> f64 {
        2.0 * x * slope
    }
}

impl SurfaceDisplacement for Cylinder {
    /// Flamant: `H(X) = −(1/π²) ∫_{−∞}^{∞} Σ(T) ln|X − T| dT`, from `u = −(1/π²) PV∫ Σ(T)/(X−T) dT`
    /// (the inverse of `Σ = PV∫ u(T)/(X−T) dT`). Its gauge is `H − (F/2) ln X → 0` as `X → ∞`,
    /// since `∫Σ dX = −π²F/2`: for `F = 0`, `H → 0` far away.
    fn prefactor(&self) -> f64 {
        -1.0 / (PI * PI)
    }

    /// `G(X,T) = ln|X² − T²|`.
    fn kernel_contact(&self, at: &Abscissa, t: f64, one_minus_t: f64) -> f64 {
        match *at {
            Abscissa::Inside { x, depth } => {
                // |X − T| = |(1 − T) − (1 − X)|, exact near the edge
                ((one_minus_t - depth).abs() * (x + t)).ln()
            }
            Abscissa::Outside { gap, .. } => ((gap + one_minus_t) * (1.0 + gap + t)).ln(),
        }
    }

    fn weight(&self, grid: &Grid, tables: &SincTables, at: &Abscissa, k: usize) -> f64 {
        log_kernel_weight(grid, tables, at, k)
    }

    fn gauge(&self) -> &'static str {
        crate::model::Indenter::Cylinder.height_gauge()
    }
}
