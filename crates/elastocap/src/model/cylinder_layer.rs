//! The cylinder (plane strain) on an elastic layer of thickness `T = t/ℓ` on a rigid base
//! (docs/layers.md).
//!
//! The layer's stress is the half-space stress of [`Cylinder`] plus a correction with the
//! multiplier `π(P(kT) − kT)/T` on `Ĥ` ([`crate::model::layer`]). With the layer's gauge
//! `H(∞) = 0` (its surface far away is undisturbed) the displacement outside is
//! `H(Y) = ∫_Y^∞ (W − Y) u'(W) dW`, and inside `(Y² − 1)/2 + H(1)`. The correction is
//!
//! $$ \Sigma_R(X) = \frac{\pi}{T^2}\int \mathcal L\Big(\frac{X-Y}{T}\Big) H(Y)\,dY
//!    - \frac{\pi p}{T^4}\int M\Big(\frac{X-Y}{T}\Big)\Psi(Y)\,dY, $$
//!
//! where the second term is the bonded incompressible layer's part `p/sinh² q` (`p = 3/2`),
//! acting on the second antiderivative `Ψ'' = H`, `Ψ(Y) = ∫_Y^∞ (W − Y)³/6 u'(W) dW`, through the
//! localised kernel `M` ([`incompressible_kernel`]); that layer conserves volume, a constraint
//! balanced by a uniform pressure ([`Geometry::volume_constraint`]). Both kernels are smooth on
//! the scale `T`; the grid ([`crate::mesh::Grid::layered`]) resolves it wherever the solution
//! is not negligible, so the integrals over the nodes are trapezoidal sums, with `H_k`, `Ψ_k`
//! integrated from the right by sinc indefinite integration. The contact region's part is in
//! closed form (antiderivatives of `ℒ`) or by Gauss–Legendre panels (`M`). The load adds
//! `−(2/π²)∫_{−1}^1 Σ_R dX` to the half-space functional (paper eq. 6).

use crate::error::{Error, Result};
use crate::kernel::{log_kernel_weight, Abscissa, SincTables};
use crate::mesh::{Grid, GridOptions};
use crate::model::layer::{
    gauss_legendre_rule, incompressible_kernel, incompressible_kernel_integral, Base, LayerResponse,
};
use crate::problem::{Geometry, LoadFunctional};
use crate::Cylinder;
use std::f64::consts::PI;

/// Supported range of the thickness number `T = t/ℓ`.
pub const THICKNESS_RANGE: (f64, f64) = (1e-2, 1e4);

/// The thickness number from which the contact region's terms of `ℒ` are integrated by
/// Gauss–Legendre rather than by the closed form of their antiderivatives
/// (`CylinderOnLayer::contact_integrals`), which cancels like `T³`.
pub const GAUSS_CONTACT_THICKNESS: f64 = 1.0;

/// The default step on a compressible bonded layer: 0.3 from `T = 0.02` on, falling linearly in
/// `ln T` to 0.25 at `T = 0.01`. On the thinnest layers the contact's edge region of width ~`T`
/// lies inside the logarithmic part of the grid, where a structure of scale `T` converges like
/// `e^{−π²/(2h)}` (the strip `π/2` of `e^{−e^τ/T}` in `τ = ln(X − 1)`), and its weight grows
/// steeply as `T` falls: at `S = 1e-4`, zero load, ν = 0.45, `A` (≈ 1e3) was off by 5.3e-9
/// relative at `T = 0.015`, 1.1e-8 at 0.012 and 3.2e-8 at 0.01 with the step 0.3 (2.1e-8 at
/// ν = 0.3, within their estimates), and is 7.4e-10 (ν = 0.3: 5.2e-10) at `T = 0.01` with 0.25,
/// against a solve at 0.1 (measured; the sliding layer and ν = 0 stay below 7e-9 at 0.3 even at
/// `S = 1e-6`). Continuous in `T`, so that a family's grid still moves continuously with `ℓ`,
/// and confined to `T < 0.02`, because a step that varies along a family moves its nodes'
/// alignment and its values are less smooth in `ℓ` (a 200-point curve whose table reached
/// `T = 0.026` needed twice the solves with a ramp from `T = 0.1`); it costs ~1.35× at `T = 0.01`.
pub fn thin_layer_step(thickness: f64) -> f64 {
    0.3 - 0.05 * ((0.02 / thickness).ln() / std::f64::consts::LN_2).clamp(0.0, 1.0)
}

/// The largest number of nodes of the uniform part of a layer's grid: a layer much thinner than
/// the elastocapillary length (`S/T` large) decays slowly and needs more.
pub const MAX_LAYER_NODES: usize = 900;

/// The cylinder on a layer.
#[derive(Clone, Copy, Debug)]
pub struct CylinderOnLayer {
    /// `T = t/ℓ`.
    pub thickness: f64,
    /// Poisson ratio `ν` as given (the sliding layer's response does not depend on it).
    pub poisson: f64,
    /// The layer's response (`ν`, base).
    pub response: &'static LayerResponse,
}

impl CylinderOnLayer {
    /// The cylinder on a layer of thickness number `T` with Poisson ratio `ν` and `base`.
    pub fn new(thickness: f64, poisson: f64, base: Base) -> Result<CylinderOnLayer> {
        let layer = CylinderOnLayer::without_kernel_tables(thickness, poisson, base)?;
        layer.response.kernel_tables()?;
        Ok(layer)
    }

    /// [`Self::new`] without building the tables of the real-space kernels `ℒ_n`
    /// ([`LayerResponse::kernel_tables`]): for the sphere on a layer, which takes from this only
    /// its grid, decay rate and checks.
    pub(crate) fn without_kernel_tables(
        thickness: f64,
        poisson: f64,
        base: Base,
    ) -> Result<CylinderOnLayer> {
        crate::error::check_range(
            "T (thickness number t/l)",
            thickness,
            THICKNESS_RANGE.0,
            THICKNESS_RANGE.1,
        )?;
        Ok(CylinderOnLayer {
            thickness,
            poisson,
            response: LayerResponse::get(poisson, base)?,
        })
    }

    /// The linear scale of the grid: nodes `h ℓ_s = 0.36 T` apart at the default step, which
    /// resolves `ℒ` (analytic in `|Im w| < 2`: trapezoidal error `~e^{−4π T/(h ℓ_s)}`).
    pub fn linear_scale(&self) -> f64 {
        1.2 * self.thickness
    }

    /// The decay rate (per unit `X`) of the surface deflection outside the contact at surface
    /// tension number `S`, a lower bound: the zero of `P` nearest the real axis without tension,
    /// and `(S/πT) q² + P(q) = 0` for a membrane on a soft foundation, `q ≈ i√(P(0)/s)`, or on an
    /// incompressible layer `|q| ≈ (3/(2s))^{1/4}` at 45°.
    pub fn decay_rate(&self, tension: f64) -> f64 {
        let r = self.response;
        let s = tension / (PI * self.thickness);
        let mut d = r.deflection_decay;
        if r.stiffness_at_zero.is_finite() {
            d = d.min((r.stiffness_at_zero / s).sqrt());
        }
        if r.base == Base::Bonded {
            d = d.min(0.7 * (1.5 / s).powf(0.25));
        }
        0.9 * d / self.thickness
    }

    /// The gap beyond which the grid is cut: `0.7 reach` decay lengths.
    pub(crate) fn extent(&self, tension: f64, options: &GridOptions) -> f64 {
        0.7 * options.reach / self.decay_rate(tension)
    }

    /// Checks that the grid at `S` stays within [`MAX_LAYER_NODES`].
    pub fn check_tension(&self, tension: f64) -> Result<()> {
        let o = GridOptions::default();
        let nodes = self.extent(tension, &o) / (o.step * self.linear_scale());
        if nodes > MAX_LAYER_NODES as f64 {
            return Err(Error::Unsupported(format!(
                "S (surface tension number) = {} on a layer of T = {}: S/T = {} makes the \
                 surface decay over {} contact sizes, which needs {:.0} grid nodes (at most {}); \
                 the layer is too thin for this surface tension",
                crate::format::exact(tension),
                crate::format::exact(self.thickness),
                crate::format::number(tension / self.thickness),
                crate::format::number(1.0 / self.decay_rate(tension)),
                nodes,
                MAX_LAYER_NODES
            )));
        }
        Ok(())
    }

    /// `ℒ_n(w)` (the part without `p/sinh² q`, see [`crate::model::layer`]).
    fn ell(&self, n: usize, w: f64) -> f64 {
        self.response.kernel(n, w)
    }

    /// `p/T⁴` of the bonded incompressible layer's `Σ_p = −(πp/T⁴)∫ M((X−Y)/T) Ψ(Y) dY`.
    fn incompressible(&self) -> f64 {
        self.response.pole() / self.thickness.powi(4)
    }

    /// `(X − 1, X + 1)` of an abscissa, formed without cancellation.
    fn offsets(at: &Abscissa) -> (f64, f64) {
        match *at {
            Abscissa::Inside { x, depth } => (-depth, 1.0 + x),
            Abscissa::Outside { gap, .. } => (gap, 2.0 + gap),
        }
    }

    /// The weights of `H_k` and `Ψ_k` (node `k`) in `Σ_R` at an abscissa:
    /// `(π/T²) h X'_k [ℒ₀((X−Y_k)/T) + ℒ₀((X+Y_k)/T)]` and
    /// `−(πp/T⁴) h X'_k [M((X−Y_k)/T) + M((X+Y_k)/T)]`.
    fn node_weights(&self, grid: &Grid, at: &Abscissa, k: usize) -> (f64, f64) {
        let (m, p) = Self::offsets(at);
        let xi = grid.gap[k];
        let t = self.thickness;
        let (zd, zs) = ((m - xi) / t, (p + xi) / t);
        let hj = grid.step * grid.jacobian(k);
        let f = PI / (t * t) * hj * (self.ell(0, zd) + self.ell(0, zs));
        let c = self.incompressible();
        let g = if c == 0.0 {
            0.0
        } else {
            -PI * c * hj * (localised_kernel(zd) + localised_kernel(zs))
        };
        (f, g)
    }

    /// The coefficients of `H(1)` and `Ψ(1)` in `Σ_R` at an abscissa, and the stress of the
    /// contact region's own shape (`(Y² − 1)/2` in `H`, `(Y⁴ − 1)/24 − (Y² − 1)/4` in `Ψ`).
    fn contact_terms(&self, at: &Abscissa) -> (f64, f64, f64) {
        let (m, p) = Self::offsets(at);
        let t = self.thickness;
        let (zm, zp) = (m / t, p / t);
        // f part: ∫_{−1}^1 L(X−Y)[(Y²−1)/2 + H(1)] dY = (1/T²)[I_in + H(1) J]
        let (j, i_in) = if t >= GAUSS_CONTACT_THICKNESS {
            self.contact_integrals(at.x())
        } else {
            (
                t * (self.ell(1, zp) - self.ell(1, zm)),
                -t * t * (self.ell(2, zp) + self.ell(2, zm))
                    + t * t * t * (self.ell(3, zp) - self.ell(3, zm)),
            )
        };
        let mut edge_h = PI / (t * t) * j;
        let mut own = PI / (t * t) * i_in;
        let mut edge_psi = 0.0;
        let c = self.incompressible();
        if c != 0.0 {
            let q0 = t * (incompressible_kernel_integral(zp) - incompressible_kernel_integral(zm));
            let (q2, q4) = self.contact_moments(at.x());
            edge_psi = -PI * c * q0;
            edge_h += -PI * c * q2;
            own += -PI * c * q4;
        }
        (edge_h, edge_psi, own)
    }

    /// `J = ∫_{−1}^1 ℒ₀((X−Y)/T) dY` and `I_in = ∫_{−1}^1 ℒ₀((X−Y)/T) (Y² − 1)/2 dY` by
    /// Gauss–Legendre on `[−1, 1]`, for `T ≥` [`GAUSS_CONTACT_THICKNESS`]: `ℒ₀((X − Y)/T)` is
    /// analytic in `|Im Y| < 2T`, so `p` points err by `~ρ^{−2p}`, `ρ = 2T + √(4T² + 1)`: 16
    /// points below `T = 4` (8e-21 at `T = 1`), 8 from there (5e-20 at `T = 4`). The
    /// antiderivatives' closed form `T(ℒ₁(z₊) − ℒ₁(z₋))`,
    /// `−T²(ℒ₂(z₊) + ℒ₂(z₋)) + T³(ℒ₃(z₊) − ℒ₃(z₋))` (`z± = (X ± 1)/T`) cancels like `T³`
    /// (measured against this rule, far from the contact: 2.5e-9 of `I_in` at `T = 1`, 2.3e-8
    /// at `T = 3`; 6.5e-2 absolute at `T = 1e4`, the contact stress `π I_in/T²` by 2e-9): at
    /// `T = 1e4` that rounding of the far rows' contact stress moved `F`
    /// by up to 3.5e-8 from one bit of `T` to the next on the incompressible bonded layer
    /// (5e-11 at ν = 0.3), above the error estimates, which the two grids' common formula
    /// hid. Below `T = 1` the closed form moves `F` by ~3e-14 relative (measured) and costs no
    /// quadrature. The values of `ℒ₀` are taken eight at a time
    /// ([`LayerResponse::kernel0_sums`] of each argument with itself, halved: the values of
    /// `ℒ₀` bit for bit).
    fn contact_integrals(&self, x: f64) -> (f64, f64) {
        let t = self.thickness;
        let rule = if t < 4.0 {
            gauss_legendre_rule(16)
        } else {
            gauss_legendre_rule(8)
        };
        let mut z = [0.0; 16];
        let mut twice = [0.0; 16];
        let (z, twice) = (&mut z[..rule.len()], &mut twice[..rule.len()]);
        for (zi, &(y, _)) in z.iter_mut().zip(rule) {
            *zi = (x - y) / t;
        }
        self.response.kernel0_sums(z, z, twice);
        let (mut j, mut i_in) = (0.0, 0.0);
        for (&(y, w), &l2) in rule.iter().zip(twice.iter()) {
            let wt = w * (0.5 * l2);
            j += wt;
            i_in += wt * 0.5 * (y * y - 1.0);
        }
        (j, i_in)
    }

    /// `∫_{−1}^1 M((X−Y)/T) (Y² − 1)/2 dY` and `∫_{−1}^1 M((X−Y)/T)[(Y⁴−1)/24 − (Y²−1)/4] dY`,
    /// by 12-point Gauss–Legendre panels of width `min(T, 1)` where `M` is not negligible
    /// (`|X − Y| < 13 T`). `M((X − Y)/T)` is analytic in `|Im Y| < 2T`, 4 half-widths of a panel
    /// or more: the rule's error is `~(4 + √17)^{−24} ≈ 6e-22`, far below rounding.
    fn contact_moments(&self, x: f64) -> (f64, f64) {
        let t = self.thickness;
        let lo = (x - 13.0 * t).max(-1.0);
        let hi = (x + 13.0 * t).min(1.0);
        if lo >= hi {
            return (0.0, 0.0);
        }
        let panels = ((hi - lo) / t.min(1.0)).ceil().max(1.0) as usize;
        let width = (hi - lo) / panels as f64;
        let (mut q2, mut q4) = (0.0, 0.0);
        for i in 0..panels {
            let a = lo + i as f64 * width;
            for &(u, w) in gauss_legendre_rule(12) {
                let y = a + 0.5 * width * (1.0 + u);
                let wt = 0.5 * width * w * incompressible_kernel((x - y) / t);
                let y2 = y * y;
                q2 += wt * 0.5 * (y2 - 1.0);
                q4 += wt * ((y2 * y2 - 1.0) / 24.0 - 0.25 * (y2 - 1.0));
            }
        }
        (q2, q4)
    }

    /// `H_k = ∫_{t_k}^∞ (ξ − ξ_k) ρ dt` and `Ψ_k = ∫_{t_k}^∞ (ξ − ξ_k)³/6 ρ dt` at the nodes,
    /// and the same sums of magnitudes from `noise`.
    fn potentials(
        &self,
        grid: &Grid,
        tables: &SincTables,
        density: &[f64],
        noise: &[f64],
    ) -> [Vec<f64>; 4] {
        let n = grid.len();
        let psi = self.incompressible() != 0.0;
        let right = RightIntegral::new(grid, tables);
        let mut out = [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        for k in 0..n {
            let (mut acc, xk) = ([0.0; 4], grid.gap[k]);
            for (l, (&r, &m)) in density.iter().zip(noise).enumerate() {
                let ir = right.at(k, l);
                let d = grid.gap[l] - xk;
                acc[0] += ir * d * r;
                acc[2] += (ir * d * m).abs();
                if psi {
                    let d3 = d * d * d / 6.0;
                    acc[1] += ir * d3 * r;
                    acc[3] += (ir * d3 * m).abs();
                }
            }
            for (o, a) in out.iter_mut().zip(acc) {
                o[k] = a;
            }
        }
        out
    }
}

impl CylinderOnLayer {
    /// `R_m = ∫_{−1}^1 poly_m(Y) T[G₁((1−Y)/T) + G₁(Y/T)] dY` for `poly = 1, (Y²−1)/2,
    /// (Y⁴−1)/24 − (Y²−1)/4` (`G₁ = ∫M`): the load of `Ψ` inside the contact.
    fn contact_double_moments(&self) -> (f64, f64, f64) {
        let t = self.thickness;
        let panels = (2.0 / t.min(1.0)).ceil() as usize;
        let width = 2.0 / panels as f64;
        let (mut r0, mut r2, mut r4) = (0.0, 0.0, 0.0);
        for i in 0..panels {
            let a = -1.0 + i as f64 * width;
            for &(u, w) in gauss_legendre_rule(12) {
                let y = a + 0.5 * width * (1.0 + u);
                let g = t
                    * (incompressible_kernel_integral((1.0 - y) / t)
                        + incompressible_kernel_integral(y / t));
                let wt = 0.5 * width * w * g;
                let y2 = y * y;
                r0 += wt;
                r2 += wt * 0.5 * (y2 - 1.0);
                r4 += wt * ((y2 * y2 - 1.0) / 24.0 - 0.25 * (y2 - 1.0));
            }
        }
        (r0, r2, r4)
    }
}

/// The weights `I_r[k, l] = h − h[1/2 + Si(π(t_k − t_l)/h)/π]` of sinc indefinite integration
/// from the right, a Toeplitz matrix: tabulated once per grid by the offset `k − l` (the values
/// of [`SincTables::integral_weight`], bit for bit).
struct RightIntegral {
    /// `I_r` at `k ≥ l`, by `k − l`.
    below: Vec<f64>,
    /// `I_r` at `k < l`, by `l − k`.
    above: Vec<f64>,
}

impl RightIntegral {
    fn new(grid: &Grid, tables: &SincTables) -> RightIntegral {
        let n = grid.len();
        let weight =
            |k: usize, l: usize| grid.step - tables.integral_weight(grid, grid.t[k], Some(k), l);
        RightIntegral {
            below: (0..n).map(|m| weight(m, 0)).collect(),
            above: (0..n).map(|m| weight(0, m)).collect(),
        }
    }

    /// `I_r[k, l]`.
    #[inline]
    fn at(&self, k: usize, l: usize) -> f64 {
        if k >= l {
            self.below[k - l]
        } else {
            self.above[l - k]
        }
    }
}

/// [`log_kernel_weight`] of node `k` at node `j ≠ k` (symmetric):
/// `h [max(τ_j, τ_k) + ln((1 − e^{−|τ_k − τ_j|})(2 + ξ_j + ξ_k)) − Ci(π|j − k|)]`, the gap's
/// and the image's logarithms taken as one (equal to rounding).
fn pair_log_kernel(grid: &Grid, tables: &SincTables, j: usize, k: usize) -> f64 {
    let (tj, tk) = (grid.tau[j], grid.tau[k]);
    let gap = -(-(tk - tj).abs()).exp_m1();
    let sum = 2.0 + grid.gap[j] + grid.gap[k];
    grid.step * (tj.max(tk) + (gap * sum).ln() - tables.cosine_integral(j.abs_diff(k)))
}

/// `1/6` (a product is cheaper than a division in the `n²` loops).
const SIXTH: f64 = 1.0 / 6.0;

/// `M(w)` where it matters, exactly 0 beyond `|w| = 13` (where `|M| < 1e-16 M(0)`), so that
/// the products over the Ψ part can skip the far pairs.
fn localised_kernel(w: f64) -> f64 {
    if w.abs() > 13.0 {
        0.0
    } else {
        incompressible_kernel(w)
    }
}

impl Geometry for CylinderOnLayer {
    fn name(&self) -> &'static str {
        "cylinder"
    }

    fn equation(&self) -> &'static str {
        "local contact equation on an elastic layer (docs/layers.md)"
    }

    fn load_unit(&self) -> &'static str {
        Cylinder.load_unit()
    }

    fn substrate(&self) -> crate::model::Substrate {
        crate::model::Substrate::Layer {
            thickness: self.thickness,
            base: self.response.base,
            poisson: self.poisson,
        }
    }

    fn validate(&self, tension: f64) -> Result<()> {
        self.check_tension(tension)
    }

    fn grid(&self, tension: f64, options: &GridOptions) -> Grid {
        Grid::layered(
            tension,
            self.thickness,
            self.linear_scale(),
            self.extent(tension, options),
            options,
        )
    }

    /// 0.3, and 0.2 on the bonded incompressible layer: its volume constraint and the kernel of
    /// its `p/sinh² q` converge more slowly (at 0.3 the error reaches ~5e-7 relative in `A` at
    /// small `S`; at 0.2 it is below ~3e-9 over the supported range). On a thin compressible
    /// bonded layer ([`thin_layer_step`]) from 0.3 at `T = 0.02` down to 0.25 at `T = 0.01`.
    fn default_step(&self) -> f64 {
        if self.response.pole() != 0.0 {
            0.2
        } else if self.response.base == Base::Bonded {
            thin_layer_step(self.thickness)
        } else {
            0.3
        }
    }

    fn curvature_weight(&self, _x: f64) -> f64 {
        0.0
    }

    fn contact_stress(&self, at: &Abscissa) -> f64 {
        Cylinder.contact_stress(at) + self.contact_terms(at).2
    }

    fn edge_stress(&self, at: &Abscissa) -> f64 {
        Cylinder.edge_stress(at)
    }

    /// The half-space weights only: the layer's correction is a dense operator on the density
    /// ([`Geometry::density_stress`]).
    fn kernel_weights(
        &self,
        grid: &Grid,
        tables: &SincTables,
        at: &Abscissa,
        k: usize,
    ) -> (f64, f64) {
        (log_kernel_weight(grid, tables, at, k), 0.0)
    }

    fn density_potentials(
        &self,
        grid: &Grid,
        tables: &SincTables,
        density: &[f64],
        noise: &[f64],
    ) -> Vec<Vec<f64>> {
        self.potentials(grid, tables, density, noise).into()
    }

    fn density_stress(
        &self,
        grid: &Grid,
        at: &Abscissa,
        potentials: &[Vec<f64>],
        density: &[f64],
        noise: &[f64],
    ) -> (f64, f64) {
        let [h, psi, h_mag, psi_mag] = [
            &potentials[0],
            &potentials[1],
            &potentials[2],
            &potentials[3],
        ];
        let (mut sum, mut mag) = (0.0, 0.0);
        for k in 0..grid.len() {
            let (f, g) = self.node_weights(grid, at, k);
            sum += f * h[k] + g * psi[k];
            mag += (f * h_mag[k]).abs() + (g * psi_mag[k]).abs();
        }
        let (edge_h, edge_psi, _) = self.contact_terms(at);
        let step = grid.step;
        for (k, (r, m)) in density.iter().zip(noise).enumerate() {
            let xi = grid.gap[k];
            let c = step * (edge_h * xi + edge_psi * xi * xi * xi / 6.0);
            sum += c * r;
            mag += (c * m).abs();
        }
        (sum, mag)
    }

    /// The half-space weights plus the layer's: `C_f B_H + C_p B_Ψ` (the node weights of `H_k`
    /// and `Ψ_k` times their integration from the right, `B_H[k,l] = I_r[k,l](ξ_l − ξ_k)`,
    /// `B_Ψ[k,l] = I_r[k,l](ξ_l − ξ_k)³/6`), and the terms of `H(1)` and `Ψ(1)`.
    fn node_kernel_weights(&self, grid: &Grid, tables: &SincTables, w: &mut [f64], v: &mut [f64]) {
        let n = grid.len();
        let psi = self.incompressible() != 0.0;
        let mut cf = vec![0.0; n * n];
        let mut cp = vec![0.0; if psi { n * n } else { 0 }];
        let mut bh = vec![0.0; n * n];
        let mut bp = vec![0.0; if psi { n * n } else { 0 }];
        let t = self.thickness;
        let c = self.incompressible();
        let rows: Vec<(f64, f64)> = (0..n)
            .map(|j| {
                let (edge_h, edge_psi, _) = self.contact_terms(&Abscissa::node(grid, j));
                (edge_h, edge_psi)
            })
            .collect();
        let (mut zd, mut zs, mut ell) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let right = RightIntegral::new(grid, tables);
        // `ξ_k³/6` of the terms of `Ψ(1)`
        let cubes: Vec<f64> = grid.gap.iter().map(|&x| x * x * x / 6.0).collect();
        for j in 0..n {
            let at = Abscissa::node(grid, j);
            let (xj, (edge_h, edge_psi)) = (grid.gap[j], rows[j]);
            // the half-space's log kernel is symmetric off the diagonal (`ln|T_k − X_j|`,
            // `Ci(π|t_j − t_k|/h)` and the image `ln(T_k + X_j)`): formed once per pair
            w[j * n + j] = log_kernel_weight(grid, tables, &at, j);
            for k in j + 1..n {
                let l = pair_log_kernel(grid, tables, j, k);
                w[j * n + k] = l;
                w[k * n + j] = l;
            }
            for k in 0..n {
                let xi = grid.gap[k];
                w[j * n + k] += grid.step * (edge_h * xi + edge_psi * cubes[k]);
                let ir = right.at(j, k);
                let d = xi - xj;
                bh[j * n + k] = ir * d;
                if psi {
                    bp[j * n + k] = ir * (d * d * d) * SIXTH;
                }
            }
            // the kernels of the pair {j, k} are symmetric: formed once, weighted by h X'_k
            let (zd, zs, ell) = (&mut zd[..n - j], &mut zs[..n - j], &mut ell[..n - j]);
            for (k, (d, s)) in (j..n).zip(zd.iter_mut().zip(zs.iter_mut())) {
                let xi = grid.gap[k];
                (*d, *s) = ((xj - xi) / t, (2.0 + xj + xi) / t);
            }
            self.response.kernel0_sums(zd, zs, ell);
            for (k, ((&zd, &zs), &ell)) in (j..n).zip(zd.iter().zip(zs.iter()).zip(ell.iter())) {
                let f = PI / (t * t) * ell;
                let (hj, hk) = (grid.step * grid.jacobian(j), grid.step * grid.jacobian(k));
                cf[j * n + k] = f * hk;
                cf[k * n + j] = f * hj;
                if psi {
                    let g = -PI * c * (localised_kernel(zd) + localised_kernel(zs));
                    cp[j * n + k] = g * hk;
                    cp[k * n + j] = g * hj;
                }
            }
        }
        crate::linalg::matmul_add(n, w, &cf, &bh);
        if psi {
            // M is localised (exactly 0 beyond |w| = 13, [`localised_kernel`]): far from the
            // contact a block of rows of C_p is non-zero only on a band of columns, and the
            // product is formed block by block over that band
            const ROWS: usize = 24;
            for j0 in (0..n).step_by(ROWS) {
                let j1 = (j0 + ROWS).min(n);
                let (mut lo, mut hi) = (n, 0);
                for row in cp[j0 * n..j1 * n].chunks_exact(n) {
                    if let Some(first) = row.iter().position(|&c| c != 0.0) {
                        lo = lo.min(first);
                        hi = hi.max(n - row.iter().rev().position(|&c| c != 0.0).unwrap_or(0));
                    }
                }
                if lo < hi {
                    crate::linalg::matmul_add_block(
                        (j1 - j0, n, hi - lo),
                        &mut w[j0 * n..j1 * n],
                        n,
                        &cp[j0 * n + lo..],
                        n,
                        &bp[lo * n..hi * n],
                        n,
                    );
                }
            }
        }
        v.iter_mut().for_each(|x| *x = 0.0);
    }

    /// The half-space functional plus `−(2/π²)∫_{−1}^1 Σ_R dX` (docs/layers.md).
    fn load_functional(&self, tension: f64, grid: &Grid) -> LoadFunctional {
        let mut f = Cylinder.load_functional(tension, grid);
        let n = grid.len();
        let t = self.thickness;
        let c = -4.0 / (PI * PI);
        let tables = SincTables::new(n);
        let right = RightIntegral::new(grid, &tables);
        // ∫_0^1 Σ_f dX = π[T² ℒ₄(2/T) − T ℒ₃(2/T) + H(1) ℒ₂(2/T)]
        //              + (π/T) Σ_k h X'_k H_k [ℒ₁((2+ξ_k)/T) − ℒ₁(ξ_k/T)]
        let z = 2.0 / t;
        f.contact += c * PI * (t * t * self.ell(4, z) - t * self.ell(3, z));
        let mut edge_h = PI * self.ell(2, z);
        let mut edge_psi = 0.0;
        let gh: Vec<f64> = (0..n)
            .map(|k| {
                let xi = grid.gap[k];
                PI / t
                    * grid.step
                    * grid.jacobian(k)
                    * (self.ell(1, (2.0 + xi) / t) - self.ell(1, xi / t))
            })
            .collect();
        let mut gp = vec![0.0; n];
        let p = self.incompressible();
        if p != 0.0 {
            // ∫_0^1 Σ_p dX = −(πp/T⁴)[R₀ Ψ(1) + R₄ + R₂ H(1) + T Σ_k h X'_k Ψ_k (G₁((2+ξ_k)/T) − G₁(ξ_k/T))]
            let (r0, r2, r4) = self.contact_double_moments();
            f.contact += c * (-PI * p * r4);
            edge_psi = -PI * p * r0;
            edge_h += -PI * p * r2;
            for (k, g) in gp.iter_mut().enumerate() {
                let xi = grid.gap[k];
                *g = -PI
                    * p
                    * t
                    * grid.step
                    * grid.jacobian(k)
                    * (incompressible_kernel_integral((2.0 + xi) / t)
                        - incompressible_kernel_integral(xi / t));
            }
        }
        // to density weights: H_k = Σ_l I_r[k,l](ξ_l − ξ_k) ρ_l, H(1) = Σ_l h ξ_l ρ_l
        for (l, wl) in f.weights.iter_mut().enumerate() {
            let xl = grid.gap[l];
            let mut sum = grid.step * (edge_h * xl + edge_psi * xl * xl * xl / 6.0);
            for k in 0..n {
                let ir = right.at(k, l);
                let d = xl - grid.gap[k];
                sum += gh[k] * ir * d;
                if p != 0.0 {
                    sum += gp[k] * ir * (d * d * d) * SIXTH;
                }
            }
            *wl += c * sum;
        }
        f
    }

    /// The bonded incompressible layer conserves volume: `∫_0^∞ H = −1/3 + ∫_1^∞ (ξ + ξ²/2) u'`
    /// must vanish (its stress is fixed only up to a uniform pressure, which the constraint
    /// determines).
    fn volume_constraint(&self, grid: &Grid) -> Option<(Vec<f64>, f64)> {
        if self.response.pole() == 0.0 {
            return None;
        }
        let row: Vec<f64> = grid
            .gap
            .iter()
            .map(|&xi| grid.step * (xi + 0.5 * xi * xi))
            .collect();
        let scale = row.iter().fold(1.0f64, |m, r| m.max(r.abs()));
        Some((row.iter().map(|r| r / scale).collect(), 1.0 / 3.0 / scale))
    }

    /// `−(2/π²)∫_{−1}^1 Σ₀ dX = −4/π²`.
    fn load_per_pressure(&self) -> f64 {
        -4.0 / (PI * PI)
    }

    fn height_from_slope(&self) -> Option<&'static str> {
        Some("H -> 0 far away (the undisturbed surface of the layer)")
    }

    /// A layer's surface decays exponentially: no far-field law (NaN).
    fn load_from_far_field(&self, _x: f64, _slope: f64) -> f64 {
        f64::NAN
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The contact integrals' rule (16 or 8 points) against a composite rule of 400 12-point panels
    /// (an independent reference: no cancellation, the same `ℒ₀`), at abscissae inside and
    /// outside the contact, near and far, from `T = 1` (where they take over) to `T = 1e4`: to
    /// 3e-14 of `∫|ℒ₀|` (the composite sum of 4800 terms rounds to ~1e-14). (The antiderivatives' closed form they replace is off by 3.2e-13 at
    /// `T = 1`, `X = 41` — 2.5e-9 of `I_in` — and by 6.5e-2 at `T = 1e4`.)
    #[test]
    fn contact_integrals_match_a_composite_rule() {
        for (nu, base) in [
            (0.5, Base::Bonded),
            (0.3, Base::Bonded),
            (0.3, Base::Sliding),
        ] {
            for t in [1.0, 3.0, 30.0, 1e3, 1e4] {
                let layer = CylinderOnLayer::new(t, nu, base).unwrap();
                for x in [0.0, 0.7, 1.0 + 1e-6, 1.5, 1.0 + 3.0 * t, 1.0 + 40.0 * t] {
                    let (mut j, mut i_in, mut mag) = (0.0, 0.0, 0.0);
                    let panels = 400;
                    let width = 2.0 / panels as f64;
                    for k in 0..panels {
                        let a = -1.0 + k as f64 * width;
                        for &(u, w) in gauss_legendre_rule(12) {
                            let y: f64 = a + 0.5 * width * (1.0 + u);
                            let wt = 0.5 * width * w * layer.ell(0, (x - y) / t);
                            j += wt;
                            i_in += wt * 0.5 * (y * y - 1.0);
                            mag += wt.abs();
                        }
                    }
                    let (jg, ig) = layer.contact_integrals(x);
                    assert!(
                        (j - jg).abs() < 3e-14 * mag && (i_in - ig).abs() < 3e-14 * mag,
                        "nu {nu} {base} T {t} X {x}: J {jg:e} / {j:e}, I {ig:e} / {i_in:e}"
                    );
                }
            }
        }
    }
}
