//! Physical units: a contact of a rigid indenter of radius `R` on a soft solid of shear modulus
//! `μ`, surface tension `γ` and work of adhesion `W`, in SI units (m, Pa, N/m, J/m²; the load in
//! N for the sphere, in N/m for the cylinder).
//!
//! At fixed material both dimensionless numbers of paper eq. 8 scale as `1/ℓ`:
//!
//! $$ S = \frac{\pi\gamma}{2\mu\ell} = \frac{s}{\ell}, \qquad
//!    A = \Big(\frac{2WR^2}{\gamma\ell^2}\Big)^{1/2} = \frac{a}{\ell}, $$
//!
//! so a physical load–contact curve is the one-parameter family `(S, A) = (s/ℓ, a/ℓ)`, `ℓ > 0`.
//! The load is `f = F · 16μℓ³/(3R)` (sphere) or `f = F · πμℓ²/R` (cylinder), the indentation
//! `δ = δ̂ ℓ²/R` with `δ̂` = [`crate::Solution::indentation`]. Along the family one factorisation
//! per `S` ([`crate::solve::Response`]) gives `F = F_p(S) + A F_h(S)`.
//!
//! * **Elastocapillary number** ([`omega`]): `ω = γ/(μ ℓ_*)`, where `ℓ_*` is `2^{1/3}` times the
//!   JKR contact size at zero load: sphere `ℓ_* = (9πWR²/(4μ))^{1/3}`, i.e.
//!   `ω = γ (μR)^{-2/3} (9πW/4)^{-1/3}`; cylinder `ℓ_* = (16WR²/(πμ))^{1/3}`, i.e.
//!   `ω = γ (μR)^{-2/3} (16W/π)^{-1/3}`. In both geometries `S = (π/2) ω ℓ_*/ℓ`, and
//!   `A = c ω^{-1/2} ℓ_*/ℓ` with `c = (8/(9π))^{1/2}` (sphere), `(π/8)^{1/2}` (cylinder): the
//!   dimensionless problem depends on the material only through ω.
//! * **Wetting angle** ([`wetting_angle`]): `W = γ(1 + cos θ)`.
//! * **Stability** under load control: `df/dℓ > 0`; under displacement control: `dδ/dℓ > 0`.
//!   Pull-off ([`pull_off`]) under load control is the minimum of `f(ℓ)` over the family; under
//!   displacement control it is the minimum of `δ(ℓ)` (where `dδ/dℓ = 0`), and the pull-off force
//!   is the load there. JKR: sphere `−(3/2)πWR` (load) and `−(5/6)πWR` (displacement); cylinder
//!   `−3(πμW²R/4)^{1/3}` per unit length (load).
//! * **Cylinder indentation.** The 2-D displacement grows like `(f/(2πμ)) ln x` far away, so the
//!   indentation is defined only relative to a far-field reference point. The library's gauge
//!   (`H − (F/2) ln X → 0`) puts it at distance `ℓ` in the logarithmic far-field law; with a
//!   reference length `L` (e.g. the layer thickness),
//!   `δ_L = δ̂ ℓ²/R + (f/(2πμ)) ln(L/ℓ)`, exact up to `O((ℓ/L)²)`. Displacement control of the
//!   cylinder needs `L` ([`Options::reference_length`]): without it the reference would move
//!   with the contact.
//! * **Range.** The solver supports `S ∈ [1e-6, 1e6]`, i.e. `ℓ ∈ [s/1e6, s/1e-6]`
//!   ([`Material::size_range`]). Beyond `S = 1e6` the pull-off search under load control uses the
//!   liquid asymptote of the load ([`liquid_load`], error bound included); every other quantity
//!   outside the range is an error naming it.
//!
//! Young's modulus: the normal surface response of an elastic half-space to normal tractions
//! depends only on the plane-strain modulus `E* = E/(1−ν²)`, and `E* = 4μ` for the incompressible
//! solid of the paper. So a solid of Young's modulus `E` and Poisson ratio `ν` is mapped to the
//! effective shear modulus `μ_eff = E/(4(1−ν²))` ([`effective_shear_modulus`]); exact for
//! `ν = 1/2` (where `μ_eff = E/3 = μ`), and for `ν < 1/2` the same approximation as in Hertz/JKR
//! theory: it neglects the coupling, proportional to `(1 − 2ν)`, of tangential surface tractions
//! (the jump of surface stress at the contact line, interfacial shear) to normal displacements.

use crate::error::{Error, Result};
use crate::model::Model;
use crate::numerics::roots::{brent_min, brent_root};
use crate::problem::{Condition, Geometry, Problem, TENSION_RANGE};
use crate::solve::{solve, Response, SolverOptions};
use std::f64::consts::PI;

/// `(W/γ)^{1/2}` above which the small-slope theory (paper, footnote 2) is not accurate: a warning.
pub const SMALL_SLOPE_LIMIT: f64 = 0.25;

/// Regime thresholds on `S` (see [`regime`]).
pub const JKR_TENSION_LIMIT: f64 = 0.1;
/// `S` above which a contact is called liquid-like (see [`regime`]).
pub const LIQUID_TENSION_LIMIT: f64 = 10.0;

pub use crate::model::Indenter;

pub mod fit;

/// How the indenter is driven.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    /// The load is imposed: unstable where `df/dℓ < 0`; pull-off at the minimum of `f`.
    Load,
    /// The displacement is imposed: unstable where `dδ/dℓ < 0`; pull-off at the minimum of `δ`.
    Displacement,
}

impl Control {
    /// `"load"` or `"displacement"`.
    pub fn name(&self) -> &'static str {
        match self {
            Control::Load => "load",
            Control::Displacement => "displacement",
        }
    }
}

/// The regime of a contact, from `S` and `A` (see [`regime`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Regime {
    /// `S < 0.1` and `A S^{1/2} < 0.01`: adhesion changes the load by less than about 1%.
    Hertz,
    /// `S < 0.1`: solid adhesion (JKR), surface tension confined to the edge layer.
    Jkr,
    /// `0.1 ≤ S < 10`: the elastocapillary crossover, `γ/μ ~ ℓ`.
    Crossover,
    /// `S ≥ 10`: liquid-like wetting; at zero load `A → 1`.
    Liquid,
}

impl Regime {
    /// Short name: `"hertz"`, `"jkr"`, `"crossover"`, `"liquid"`.
    pub fn name(&self) -> &'static str {
        match self {
            Regime::Hertz => "hertz",
            Regime::Jkr => "jkr",
            Regime::Crossover => "crossover",
            Regime::Liquid => "liquid",
        }
    }

    /// One-line description.
    pub fn description(&self) -> &'static str {
        match self {
            Regime::Hertz => "non-adhesive (Hertz): adhesion changes the load by less than ~1%",
            Regime::Jkr => "solid adhesion (JKR): gamma/mu << l, surface tension only at the edge",
            Regime::Crossover => "elastocapillary crossover: gamma/mu ~ l",
            Regime::Liquid => "liquid-like wetting: gamma/mu >> l, surface tension dominates",
        }
    }
}

/// The regime from `S = πγ/(2μℓ)` and `A`: liquid for `S ≥ 10`, crossover for `0.1 ≤ S < 10`,
/// and for `S < 0.1` Hertz if `A S^{1/2} < 0.01` (the JKR correction `1 − F ∝ A S^{1/2}`, eqs. 15,
/// 16, is then below ~1%) and JKR otherwise.
pub fn regime(tension: f64, adhesion: f64) -> Regime {
    if tension >= LIQUID_TENSION_LIMIT {
        Regime::Liquid
    } else if tension >= JKR_TENSION_LIMIT {
        Regime::Crossover
    } else if adhesion * tension.sqrt() < 0.01 {
        Regime::Hertz
    } else {
        Regime::Jkr
    }
}

fn positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            value,
            range: "finite and > 0".into(),
        })
    }
}

/// The effective shear modulus `μ_eff = E/(4(1 − ν²)) = E*/4` of a solid with Young's modulus `E`
/// and Poisson ratio `ν ∈ (−1, 1/2]`: exact (`= E/3`) for the incompressible `ν = 1/2`, the
/// Hertz/JKR approximation otherwise (module docs).
pub fn effective_shear_modulus(youngs_modulus: f64, poisson: f64) -> Result<f64> {
    positive("E (Young's modulus, Pa)", youngs_modulus)?;
    if !(poisson.is_finite() && poisson > -1.0 && poisson <= 0.5) {
        return Err(Error::InvalidParameter {
            name: "nu (Poisson ratio)",
            value: poisson,
            range: "finite and in (-1, 0.5]".into(),
        });
    }
    Ok(youngs_modulus / (4.0 * (1.0 - poisson * poisson)))
}

/// The material and indenter radius, in SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Indenter radius `R` (m).
    pub radius: f64,
    /// Shear modulus `μ` of the (incompressible) solid (Pa).
    pub shear_modulus: f64,
    /// Surface tension `γ` of the solid (N/m).
    pub surface_tension: f64,
    /// Work of adhesion `W = γ(1 + cos θ)` (J/m²), `0 < W ≤ 2γ`.
    pub work_of_adhesion: f64,
}

impl Material {
    /// Validates: `R, μ, γ, W` finite and positive, `W ≤ 2γ` (`W = γ(1 + cos θ)`).
    pub fn new(
        radius: f64,
        shear_modulus: f64,
        surface_tension: f64,
        work_of_adhesion: f64,
    ) -> Result<Material> {
        positive("R (indenter radius, m)", radius)?;
        positive("mu (shear modulus, Pa)", shear_modulus)?;
        positive("gamma (surface tension, N/m)", surface_tension)?;
        positive("W (work of adhesion, J/m^2)", work_of_adhesion)?;
        if work_of_adhesion > 2.0 * surface_tension {
            return Err(Error::InvalidParameter {
                name: "W (work of adhesion, J/m^2)",
                value: work_of_adhesion,
                range: format!(
                    "at most 2 gamma = {:e} (W = gamma (1 + cos theta))",
                    2.0 * surface_tension
                ),
            });
        }
        Ok(Material {
            radius,
            shear_modulus,
            surface_tension,
            work_of_adhesion,
        })
    }

    /// From Young's modulus `E` and Poisson ratio `ν` via `μ_eff = E/(4(1 − ν²))`
    /// ([`effective_shear_modulus`]).
    pub fn from_youngs_modulus(
        radius: f64,
        youngs_modulus: f64,
        poisson: f64,
        surface_tension: f64,
        work_of_adhesion: f64,
    ) -> Result<Material> {
        let mu = effective_shear_modulus(youngs_modulus, poisson)?;
        Material::new(radius, mu, surface_tension, work_of_adhesion)
    }

    /// `s = πγ/(2μ)`, so that `S = s/ℓ` (eq. 8).
    pub fn tension_length(&self) -> f64 {
        PI * self.surface_tension / (2.0 * self.shear_modulus)
    }

    /// `a = R (2W/γ)^{1/2}`, so that `A = a/ℓ` (eq. 8).
    pub fn adhesion_length(&self) -> f64 {
        self.radius * self.slope_jump()
    }

    /// The slope jump at the edge, `(2W/γ)^{1/2}` (paper: `h'₋ − h'₊`).
    pub fn slope_jump(&self) -> f64 {
        (2.0 * self.work_of_adhesion / self.surface_tension).sqrt()
    }

    /// `(W/γ)^{1/2}`, which the small-slope theory assumes small (paper, footnote 2).
    pub fn slope_parameter(&self) -> f64 {
        (self.work_of_adhesion / self.surface_tension).sqrt()
    }

    /// A warning when `(W/γ)^{1/2} >` [`SMALL_SLOPE_LIMIT`].
    pub fn small_slope_warning(&self) -> Option<String> {
        let p = self.slope_parameter();
        (p > SMALL_SLOPE_LIMIT).then(|| {
            format!(
                "(W/gamma)^(1/2) = {p:.3} is not small (> {SMALL_SLOPE_LIMIT}): the small-slope \
                 theory (linear elasticity, paper footnote 2) assumes it << 1; expect relative \
                 errors of order W/gamma = {:.3}",
                p * p
            )
        })
    }

    /// Surface tension number `S = πγ/(2μℓ)` at contact size `ℓ`.
    pub fn tension_number(&self, contact_size: f64) -> f64 {
        self.tension_length() / contact_size
    }

    /// Adhesion number `A = (2WR²/(γℓ²))^{1/2}` at contact size `ℓ`.
    pub fn adhesion_number(&self, contact_size: f64) -> f64 {
        self.adhesion_length() / contact_size
    }

    /// The contact sizes `[s/1e6, s/1e-6]` whose `S` lies in the solver's range.
    pub fn size_range(&self) -> (f64, f64) {
        let s = self.tension_length();
        (s / TENSION_RANGE.1, s / TENSION_RANGE.0)
    }

    /// `ℓ_* = 2^{1/3} ×` the JKR contact size at zero load: sphere `(9πWR²/(4μ))^{1/3}`,
    /// cylinder `(16WR²/(πμ))^{1/3}` (eqs. 11, 16).
    pub fn reference_size(&self, indenter: Indenter) -> f64 {
        let (w, r, mu) = (self.work_of_adhesion, self.radius, self.shear_modulus);
        (indenter.reference_size_coefficient() * w * r * r / mu).cbrt()
    }

    /// The load per unit `F`: sphere `16μℓ³/(3R)` (N), cylinder `πμℓ²/R` (N/m).
    pub fn load_scale(&self, indenter: Indenter, contact_size: f64) -> f64 {
        indenter.load_scale(self.shear_modulus, self.radius, contact_size)
    }

    /// The JKR pull-off force under load control (S → 0): sphere `−(3/2)πWR`, cylinder
    /// `−3(πμW²R/4)^{1/3}` (THEORY.md).
    pub fn jkr_pull_off_force(&self, indenter: Indenter) -> f64 {
        indenter.jkr_pull_off_force(self.shear_modulus, self.radius, self.work_of_adhesion)
    }

    /// The liquid-limit (`ω → ∞`) pull-off force under load control: sphere `−πWR` (at
    /// `ℓ = (R/2)(2W/γ)^{1/2}`), cylinder `−2(2γW)^{1/2}` (approached as `ℓ → 0`); see
    /// [`pull_off`].
    pub fn liquid_pull_off_force(&self, indenter: Indenter) -> f64 {
        indenter.liquid_pull_off_force(self.radius, self.surface_tension, self.work_of_adhesion)
    }
}

/// The elastocapillary number `ω = γ/(μℓ_*)`: sphere `γ (μR)^{-2/3} (9πW/4)^{-1/3}`, cylinder
/// `γ (μR)^{-2/3} (16W/π)^{-1/3}` (module docs).
pub fn omega(indenter: Indenter, material: &Material) -> f64 {
    material.surface_tension / (material.shear_modulus * material.reference_size(indenter))
}

/// The wetting angle `θ = arccos(W/γ − 1) ∈ [0, π)` (radians), from `W = γ(1 + cos θ)`.
pub fn wetting_angle(material: &Material) -> f64 {
    (material.work_of_adhesion / material.surface_tension - 1.0)
        .clamp(-1.0, 1.0)
        .acos()
}

/// The liquid asymptote of the dimensionless load at `S ≫ 1`, as `(F_p, F_h, bound)` with
/// `F = F_p + A F_h` and `|error| ≤ bound (1 + A)`:
///
/// * sphere: `F_p = (3/4)S + 2`, `F_h = −(3/4)S − 3/2`, bound `4 ln S / S`. The constants are
///   exact: with `u = u(1⁺)/X` for `1 < X ≪ S` (the pure Laplace pressure) the load functional
///   gives `1/2 − (3/4) u(1⁺) ∫_1^∞ M(T)/T dT` with `∫ M/T = −2` (tested).
/// * cylinder: `F_p = (4/π²)(S + 2 ln S + c)`, `F_h = −(4/π²)(S + 2 ln S + c − 1)`,
///   `c = −1.8301862` (identified from the solver at S = 1e6 … 1e10), bound
///   `(4/π²)(5 ln² S / S + 1e-6)`.
///
/// The bounds cover the solver's deviation from the asymptote at S = 1e6 … 1e8 (tested), the
/// relative error of `F` at the pull-off is below 1e-9 for S ≥ 1e6.
pub fn liquid_load(indenter: Indenter, tension: f64) -> (f64, f64, f64) {
    let s = tension;
    let ln_s = s.ln();
    match indenter {
        Indenter::Sphere => (0.75 * s + 2.0, -0.75 * s - 1.5, 4.0 * ln_s / s),
        Indenter::Cylinder => {
            let k = 4.0 / (PI * PI);
            let base = s + 2.0 * ln_s + CYLINDER_LIQUID_CONSTANT;
            (
                k * base,
                -k * (base - 1.0),
                k * (5.0 * ln_s * ln_s / s + 1e-6),
            )
        }
    }
}

/// `"stable"` or `"unstable"`: the name of a branch's stability in the outputs.
pub fn stability_name(stable: bool) -> &'static str {
    if stable {
        "stable"
    } else {
        "unstable"
    }
}

/// How a reported indentation is referenced (the `indentation_gauge` of the CLI's JSON and of
/// the Python objects): for the cylinder the 2-D indentation depends on the far-field reference.
pub fn indentation_gauge(indenter: Indenter, options: &Options) -> String {
    match (indenter, options.reference_length) {
        (Indenter::Sphere, _) => "displacement of the tip relative to the far surface".into(),
        (Indenter::Cylinder, Some(l)) => format!(
            "relative to a far-field point at distance L = {l:e} m: delta_L = delta + (f/(2 pi \
             mu)) ln(L/l)"
        ),
        (Indenter::Cylinder, None) => "library gauge: relative to the logarithmic far field at \
                                       distance l (H - (F/2) ln X -> 0); pass --reference-length"
            .into(),
    }
}

/// The smallest `L/ℓ` at which the cylinder's indentation is referenced to a point at distance
/// `L` (the far-field law `δ_L = δ̂ℓ²/R + (f/(2πμ)) ln(L/ℓ)` holds to `O((ℓ/L)²)`).
pub const REFERENCE_RATIO_MIN: f64 = 10.0;

/// The constant `c` of the cylinder's liquid asymptote `F_p = (4/π²)(S + 2 ln S + c)`.
pub const CYLINDER_LIQUID_CONSTANT: f64 = -1.830_186_2;

/// Options of the physical computations.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Options {
    /// Sinc step of the solver (default: the geometry's, 0.3 cylinder, 0.2 sphere).
    pub step: Option<f64>,
    /// Cylinder only: the distance `L` (m) of the far-field reference point of the indentation,
    /// `δ_L = δ̂ℓ²/R + (f/(2πμ)) ln(L/ℓ)`. Needed for displacement control of the cylinder.
    pub reference_length: Option<f64>,
}

impl Options {
    fn solver(&self, indenter: Indenter) -> SolverOptions {
        let step = self
            .step
            .unwrap_or_else(|| Model::half_space(indenter).default_step());
        SolverOptions::with_step(step)
    }

    /// The coarse grid of the error estimate (step × 4/3, as in [`crate::solve`]).
    fn coarse(&self, indenter: Indenter) -> Options {
        let fine = self.solver(indenter);
        Options {
            step: Some(fine.grid.step * fine.coarse_ratio),
            ..*self
        }
    }

    fn validate(&self, indenter: Indenter) -> Result<()> {
        if let Some(h) = self.step {
            let (lo, hi) = crate::solve::STEP_RANGE;
            if !(h.is_finite() && (lo..=hi).contains(&h)) {
                return Err(Error::InvalidParameter {
                    name: "h (sinc step)",
                    value: h,
                    range: format!("finite and in [{lo}, {hi}]"),
                });
            }
        }
        if let Some(l) = self.reference_length {
            positive("L (reference length, m)", l)?;
            if indenter == Indenter::Sphere {
                return Err(Error::InvalidParameter {
                    name: "L (reference length, m)",
                    value: l,
                    range: "only for the cylinder (the sphere's displacement vanishes far away)"
                        .into(),
                });
            }
        }
        Ok(())
    }
}

/// A contact in SI units, with its dimensionless numbers and stability.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// Contact size `ℓ` (m): radius (sphere) or half-width (cylinder).
    pub contact_size: f64,
    /// Indentation depth `δ` (m), positive into the solid; for the cylinder relative to the
    /// reference point of [`Options::reference_length`] or, without it, the library's gauge
    /// (reference at distance `ℓ` in the logarithmic far field).
    pub indentation: f64,
    /// Estimated absolute error of `δ` (m).
    pub indentation_error: f64,
    /// Load `f` (N, or N/m for the cylinder); negative = tensile.
    pub load: f64,
    /// Estimated absolute error of `f`.
    pub load_error: f64,
    /// `S = πγ/(2μℓ)`.
    pub tension_number: f64,
    /// `A = (2WR²/(γℓ²))^{1/2}`.
    pub adhesion_number: f64,
    /// `F`, the load in units of the Hertz load (`f R/(πμℓ²)` or `3fR/(16μℓ³)`).
    pub load_number: f64,
    /// `δ̂`, the indentation in units of `ℓ²/R` (library gauge).
    pub indentation_number: f64,
    /// `df/dℓ` (N/m, or N/m² for the cylinder).
    pub load_slope: f64,
    /// `dδ/dℓ` (dimensionless), in the gauge of [`Self::indentation`] (`None` for the cylinder
    /// without a reference length, whose reference moves with `ℓ`).
    pub indentation_slope: Option<f64>,
    /// Stable under load control: `df/dℓ > 0`.
    pub stable_load_control: bool,
    /// Stable under displacement control: `dδ/dℓ > 0` (`None` as for the slope).
    pub stable_displacement_control: Option<bool>,
    /// The regime ([`regime`]).
    pub regime: Regime,
    /// Unknowns of the discretisation.
    pub unknowns: usize,
}

/// One point of the family: the dimensionless solution at `ℓ` and its physical numbers.
#[derive(Clone, Copy, Debug)]
struct Point {
    tension: f64,
    adhesion: f64,
    load_number: f64,
    load_number_error: f64,
    indentation_number: f64,
    indentation_number_error: f64,
    unknowns: usize,
}

/// The family of contacts of one indenter and material.
#[derive(Clone, Copy, Debug)]
struct Family {
    indenter: Indenter,
    material: Material,
    options: Options,
}

/// A load number with its error bound and whether the liquid asymptote gave it.
#[derive(Clone, Copy, Debug)]
struct LoadValue {
    load: f64,
    bound: f64,
    liquid: bool,
}

impl Family {
    fn new(indenter: Indenter, material: &Material, options: &Options) -> Result<Family> {
        options.validate(indenter)?;
        Ok(Family {
            indenter,
            material: *material,
            options: *options,
        })
    }

    fn model(&self) -> Model {
        Model::half_space(self.indenter)
    }

    fn with_options(&self, options: Options) -> Family {
        Family { options, ..*self }
    }

    fn check_size(&self, l: f64) -> Result<f64> {
        let (lo, hi) = self.material.size_range();
        if l.is_finite() && l >= lo * (1.0 - 1e-12) && l <= hi * (1.0 + 1e-12) {
            Ok(l)
        } else {
            Err(Error::InvalidParameter {
                name: "l (contact size, m)",
                value: l,
                range: format!(
                    "finite and in [{lo:e}, {hi:e}] (S = pi gamma/(2 mu l) in [1e-6, 1e6], the \
                     solver's range)"
                ),
            })
        }
    }

    fn numbers(&self, l: f64) -> (f64, f64) {
        let s = self
            .material
            .tension_number(l)
            .clamp(TENSION_RANGE.0, TENSION_RANGE.1);
        (s, self.material.adhesion_number(l))
    }

    /// `F(ℓ)` from one factorisation (fine grid), or the liquid asymptote beyond `S = 1e6` when
    /// `liquid` is allowed.
    fn load_value(&self, l: f64, liquid: bool) -> Result<LoadValue> {
        let s_raw = self.material.tension_number(l);
        if liquid && s_raw > TENSION_RANGE.1 {
            let a = self.material.adhesion_number(l);
            let (fp, fh, b) = liquid_load(self.indenter, s_raw);
            return Ok(LoadValue {
                load: fp + a * fh,
                bound: b * (1.0 + a),
                liquid: true,
            });
        }
        self.check_size(l)?;
        let (s, a) = self.numbers(l);
        let grid = self.options.solver(self.indenter).grid;
        let r = Response::new(self.model(), s, &grid)?;
        let (load, roundoff) = (r.load(a), r.roundoff(a));
        Ok(LoadValue {
            load,
            bound: roundoff,
            liquid: false,
        })
    }

    /// Physical load `f(ℓ)`.
    fn load(&self, l: f64, liquid: bool) -> Result<f64> {
        Ok(self.load_value(l, liquid)?.load * self.material.load_scale(self.indenter, l))
    }

    /// The full solution at `ℓ` (fine grid, with its coarse-grid error estimate).
    fn point(&self, l: f64) -> Result<Point> {
        self.check_size(l)?;
        let (s, a) = self.numbers(l);
        let opts = self.options.solver(self.indenter);
        let sol = solve(
            &Problem::new(self.model(), s, Condition::Adhesion(a))?,
            &opts,
        )?;
        let centre = sol.evaluate(0.0)?;
        let err = sol.evaluate_error(&centre);
        Ok(Point {
            tension: s,
            adhesion: a,
            load_number: sol.load,
            load_number_error: sol.error_estimate,
            indentation_number: sol.indentation(),
            indentation_number_error: err.height,
            unknowns: sol.unknowns(),
        })
    }

    /// Whether the indentation is referenced to a fixed point (so that `dδ/dℓ` is physical).
    fn fixed_reference(&self) -> bool {
        self.indenter == Indenter::Sphere || self.options.reference_length.is_some()
    }

    /// Physical indentation and its error from a point.
    fn indentation(&self, l: f64, p: &Point) -> (f64, f64) {
        let m = &self.material;
        let unit = l * l / m.radius;
        let mut d = p.indentation_number * unit;
        let mut e = p.indentation_number_error * unit;
        if let (Indenter::Cylinder, Some(big_l)) = (self.indenter, self.options.reference_length) {
            let scale = m.load_scale(self.indenter, l) / (2.0 * PI * m.shear_modulus);
            let log = (big_l / l).ln();
            d += p.load_number * scale * log;
            e += p.load_number_error * scale * log.abs();
        }
        (d, e)
    }

    /// With a reference length: `ℓ ≤ L/10`, where the far-field law of `δ_L` holds.
    fn check_reference(&self, l: f64) -> Result<()> {
        match self.options.reference_length {
            Some(big_l) if l * REFERENCE_RATIO_MIN > big_l * (1.0 + 1e-12) => {
                Err(Error::InvalidParameter {
                    name: "L (reference length, m)",
                    value: big_l,
                    range: format!(
                        "at least {REFERENCE_RATIO_MIN} times the contact size l = {l:e} m (the \
                         far-field law delta_L = delta + (f/(2 pi mu)) ln(L/l) needs L >> l)"
                    ),
                })
            }
            _ => Ok(()),
        }
    }

    /// `δ(ℓ)` in the fixed gauge.
    fn indentation_at(&self, l: f64) -> Result<f64> {
        self.check_reference(l)?;
        let p = self.point(l)?;
        Ok(self.indentation(l, &p).0)
    }

    /// The contact at `ℓ`, with slopes from central differences in `ln ℓ`.
    fn contact(&self, l: f64) -> Result<Contact> {
        self.contact_with(l, true)
    }

    /// The contact at `ℓ`; with `slopes` the slopes from central differences in `ln ℓ`
    /// (otherwise zero, for the caller to fill in).
    fn contact_with(&self, l: f64, slopes: bool) -> Result<Contact> {
        self.check_reference(l)?;
        let p = self.point(l)?;
        let (lo, hi) = self.material.size_range();
        let eta: f64 = 1e-4;
        // one-sided at the ends of the range
        let (l_minus, l_plus) = (
            (l * (-eta).exp()).max(lo),
            (l * eta.exp()).min(hi * (1.0 - 1e-15)),
        );
        let dl = l_plus - l_minus;
        let load_slope = if slopes {
            (self.load(l_plus, false)? - self.load(l_minus, false)?) / dl
        } else {
            0.0
        };
        let scale = self.material.load_scale(self.indenter, l);
        let (indentation, indentation_error) = self.indentation(l, &p);
        let indentation_slope = match (self.fixed_reference(), slopes) {
            (true, true) => {
                Some((self.indentation_at(l_plus)? - self.indentation_at(l_minus)?) / dl)
            }
            (true, false) => Some(0.0),
            (false, _) => None,
        };
        Ok(Contact {
            contact_size: l,
            indentation,
            indentation_error,
            load: p.load_number * scale,
            load_error: p.load_number_error * scale,
            tension_number: p.tension,
            adhesion_number: p.adhesion,
            load_number: p.load_number,
            indentation_number: p.indentation_number,
            load_slope,
            indentation_slope,
            stable_load_control: load_slope > 0.0,
            stable_displacement_control: indentation_slope.map(|d| d > 0.0),
            regime: regime(p.tension, p.adhesion),
            unknowns: p.unknowns,
        })
    }
}

/// The contact of size `ℓ` (m): `S = πγ/(2μℓ)`, `A = (2WR²/(γℓ²))^{1/2}`, then `F` from the
/// solver, `f = F·16μℓ³/(3R)` (sphere) or `F·πμℓ²/R` (cylinder), `δ = δ̂ℓ²/R` (module docs), and
/// the stability from `df/dℓ`, `dδ/dℓ`. `ℓ` must lie in [`Material::size_range`].
pub fn contact_at_size(
    indenter: Indenter,
    material: &Material,
    contact_size: f64,
    options: &Options,
) -> Result<Contact> {
    let family = Family::new(indenter, material, options)?;
    family.check_size(contact_size)?;
    family.contact(contact_size)
}

/// All contacts carrying the load `P` (N, or N/m), in increasing contact size.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadSolutions {
    /// The imposed load.
    pub load: f64,
    /// Every solution in the solver's range, smallest contact first.
    pub branches: Vec<Contact>,
    /// Index in `branches` of the stable branch with the largest contact (the one a load-
    /// controlled experiment follows), if any.
    pub selected: Option<usize>,
    /// Branches that exist outside the solver's range (`S > 1e6` or `S < 1e-6`), in words.
    pub notes: Vec<String>,
}

impl LoadSolutions {
    /// The stable branch with the largest contact.
    pub fn stable(&self) -> Option<&Contact> {
        self.selected.map(|i| &self.branches[i])
    }
}

/// A log-spaced scan of `g(ln ℓ)`.
fn scan(
    t_lo: f64,
    t_hi: f64,
    per_unit: f64,
    g: &mut dyn FnMut(f64) -> Result<f64>,
) -> Result<Vec<(f64, f64)>> {
    let n = (((t_hi - t_lo) * per_unit).ceil() as usize).max(2);
    (0..=n)
        .map(|i| {
            let t = if i == n {
                t_hi
            } else {
                t_lo + (t_hi - t_lo) * i as f64 / n as f64
            };
            Ok((t, g(t)?))
        })
        .collect()
}

/// The contacts that carry the load `P`: every `ℓ` in the solver's range with `f(ℓ) = P`, found
/// by a log-spaced scan (5 per e-fold), a Brent refinement of every local extremum of the scan
/// and Brent root finding in every bracket. Each carries its stability (`df/dℓ > 0` under load
/// control). Roots to relative 1e-12 in `ℓ`.
pub fn contact_at_load(
    indenter: Indenter,
    material: &Material,
    load: f64,
    options: &Options,
) -> Result<LoadSolutions> {
    if !load.is_finite() {
        return Err(Error::InvalidParameter {
            name: "P (load)",
            value: load,
            range: "finite".into(),
        });
    }
    let family = Family::new(indenter, material, options)?;
    let (lo, hi) = material.size_range();
    let (t_lo, t_hi) = (lo.ln(), hi.ln());
    let mut g = |t: f64| family.load(t.exp().clamp(lo, hi), false).map(|f| f - load);
    let mut samples = scan(t_lo, t_hi, 2.0, &mut g)?;
    // refine local extrema of the scan (two roots can hide between two samples)
    let mut extra = Vec::new();
    for w in samples.windows(3) {
        let (a, b, c) = (w[0], w[1], w[2]);
        let is_min = b.1 <= a.1 && b.1 <= c.1;
        let is_max = b.1 >= a.1 && b.1 >= c.1;
        if is_min || is_max {
            let sign = if is_min { 1.0 } else { -1.0 };
            let (t, v) = brent_min(&mut |t| Ok(sign * g(t)?), a.0, c.0, 1e-10)?;
            extra.push((t, sign * v));
        }
    }
    samples.extend(extra);
    samples.sort_by(|p, q| p.0.total_cmp(&q.0));
    samples.dedup_by(|p, q| (p.0 - q.0).abs() < 1e-13);
    let mut roots = Vec::new();
    for w in samples.windows(2) {
        let ((ta, ga), (tb, gb)) = (w[0], w[1]);
        if ga == 0.0 {
            roots.push(ta);
        } else if ga * gb < 0.0 {
            roots.push(brent_root(&mut g, ta, tb, ga, gb, 1e-13)?);
        }
    }
    if let Some(&(t, v)) = samples.last() {
        if v == 0.0 {
            roots.push(t);
        }
    }
    roots.dedup_by(|p, q| (*p - *q).abs() < 1e-12);
    let mut branches = roots
        .iter()
        .map(|&t| family.contact(t.exp().clamp(lo, hi)))
        .collect::<Result<Vec<_>>>()?;
    branches.sort_by(|p, q| p.contact_size.total_cmp(&q.contact_size));
    let mut notes = Vec::new();
    // beyond the small-contact end (S > 1e6): the liquid asymptote tells whether f reaches P
    let first = samples[0].1 + load;
    let below = family.load(lo * 1e-3, true)?;
    if (first - load) * (below - load) < 0.0 {
        notes.push(format!(
            "a further (unstable) branch lies at a contact size below {lo:e} m (S > 1e6, outside \
             the solver's range): not computed"
        ));
    }
    let last = samples[samples.len() - 1].1;
    if last < 0.0 {
        notes.push(format!(
            "a (stable) branch lies at a contact size above {hi:e} m (S < 1e-6, outside the \
             solver's range): not computed"
        ));
    }
    let selected = branches
        .iter()
        .enumerate()
        .rev()
        .find(|(_, c)| c.stable_load_control)
        .map(|(i, _)| i);
    if branches.is_empty() {
        let min = samples
            .iter()
            .map(|p| p.1 + load)
            .fold(f64::INFINITY, f64::min);
        let why = if last < 0.0 {
            format!(
                "the load {load:e} {} needs a contact size above {hi:e} m (S < 1e-6, outside \
                 the solver's range [1e-6, 1e6])",
                indenter.load_unit()
            )
        } else if notes.is_empty() {
            format!(
                "the load {load:e} {} is below the pull-off force (the minimum load over the \
                 family, about {min:e}): no contact",
                indenter.load_unit()
            )
        } else {
            format!(
                "the load {load:e} {} is carried only by contacts outside the solver's range \
                 (contact sizes below {lo:e} m, S > 1e6)",
                indenter.load_unit()
            )
        };
        return Err(Error::NoSolution(why));
    }
    Ok(LoadSolutions {
        load,
        branches,
        selected,
        notes,
    })
}

/// Options of [`load_curve`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveOptions {
    /// Smallest contact size (m); default `max(ℓ_min, ℓ_c/30)` with `ℓ_c` the load-controlled
    /// pull-off size.
    pub size_min: Option<f64>,
    /// Largest contact size (m); default `min(ℓ_max, 2 ℓ₀)` with `ℓ₀` the zero-load size.
    pub size_max: Option<f64>,
    /// Number of log-spaced points (the pull-off points are added).
    pub points: usize,
}

impl Default for CurveOptions {
    fn default() -> Self {
        CurveOptions {
            size_min: None,
            size_max: None,
            points: 121,
        }
    }
}

/// A load curve: contacts along the family, in increasing size, with the pull-off points. The
/// slopes `df/dℓ`, `dδ/dℓ` of its points are differences between neighbouring points.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadCurve {
    /// The contacts, smallest first; each marked stable or unstable.
    pub points: Vec<Contact>,
    /// Pull-off under load control (minimum of `f`), if it lies in the range.
    pub pull_off_load: Option<PullOff>,
    /// Pull-off under displacement control (minimum of `δ`), if defined and in the range.
    pub pull_off_displacement: Option<PullOff>,
}

/// The load against contact size and indentation over the adhesive range (see
/// [`CurveOptions`]), each point with `f`, `δ`, `S`, `A`, `F` and its stability under load
/// (`df/dℓ > 0`) and displacement control (`dδ/dℓ > 0`).
pub fn load_curve(
    indenter: Indenter,
    material: &Material,
    curve: &CurveOptions,
    options: &Options,
) -> Result<LoadCurve> {
    let family = Family::new(indenter, material, options)?;
    let (lo, hi) = material.size_range();
    if curve.points < 2 || curve.points > 100_000 {
        return Err(Error::InvalidParameter {
            name: "points",
            value: curve.points as f64,
            range: "in [2, 100000]".into(),
        });
    }
    let pull_load = pull_off(indenter, material, Control::Load, options)
        .ok()
        .filter(|p| !p.liquid_asymptote && p.contact_size >= lo);
    let pull_disp = if family.fixed_reference() {
        pull_off(indenter, material, Control::Displacement, options).ok()
    } else {
        None
    };
    let l_min = match curve.size_min {
        Some(l) => family.check_size(l)?,
        None => pull_load
            .as_ref()
            .map(|p| p.contact_size / 30.0)
            .unwrap_or(material.reference_size(indenter) * 1e-3)
            .max(lo),
    };
    let l_max = match curve.size_max {
        Some(l) => family.check_size(l)?,
        None => {
            let start = pull_load
                .as_ref()
                .map(|p| p.contact_size)
                .unwrap_or(l_min)
                .max(l_min);
            zero_load_size(&family, start)
                .map(|l0| 2.0 * l0)
                .unwrap_or(material.reference_size(indenter) * 2.0)
                .min(hi)
        }
    };
    if l_min >= l_max {
        return Err(Error::InvalidParameter {
            name: "l_min (smallest contact size, m)",
            value: l_min,
            range: format!("below the largest contact size {l_max:e}"),
        });
    }
    let mut sizes = crate::solve::log_space(l_min, l_max, curve.points);
    for p in pull_load.iter().chain(pull_disp.iter()) {
        if p.contact_size > l_min && p.contact_size < l_max {
            sizes.push(p.contact_size);
        }
    }
    sizes.sort_by(f64::total_cmp);
    sizes.dedup();
    let mut points = sizes
        .iter()
        .map(|&l| family.contact_with(l, false))
        .collect::<Result<Vec<_>>>()?;
    // slopes from the neighbours (central inside, one-sided at the ends)
    let n = points.len();
    let slopes: Vec<(f64, Option<f64>)> = (0..n)
        .map(|i| {
            let (a, b) = (&points[i.saturating_sub(1)], &points[(i + 1).min(n - 1)]);
            let dl = b.contact_size - a.contact_size;
            let d = a
                .indentation_slope
                .map(|_| (b.indentation - a.indentation) / dl);
            ((b.load - a.load) / dl, d)
        })
        .collect();
    for (c, (ls, ds)) in points.iter_mut().zip(slopes) {
        c.load_slope = ls;
        c.indentation_slope = ds;
        c.stable_load_control = ls > 0.0;
        c.stable_displacement_control = ds.map(|d| d > 0.0);
        // the turning points themselves are marginal: marked by the side they bound
        if let Some(p) = &pull_load {
            c.stable_load_control = c.contact_size >= p.contact_size;
        }
        if let Some(p) = &pull_disp {
            c.stable_displacement_control = Some(c.contact_size >= p.contact_size);
        }
    }
    Ok(LoadCurve {
        points,
        pull_off_load: pull_load,
        pull_off_displacement: pull_disp,
    })
}

/// The zero-load contact size on the stable branch, searching upward from `start`.
fn zero_load_size(family: &Family, start: f64) -> Option<f64> {
    let (_, hi) = family.material.size_range();
    let mut g = |t: f64| family.load(t.exp(), false);
    let mut t0 = start.ln();
    let mut g0 = g(t0).ok()?;
    if g0 >= 0.0 {
        return None;
    }
    loop {
        let t1 = (t0 + 0.5).min(hi.ln());
        let g1 = g(t1).ok()?;
        if g1 >= 0.0 {
            return brent_root(&mut g, t0, t1, g0, g1, 1e-12).ok().map(f64::exp);
        }
        if t1 >= hi.ln() {
            return None;
        }
        (t0, g0) = (t1, g1);
    }
}

/// The pull-off point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PullOff {
    /// The control.
    pub control: Control,
    /// The pull-off force (N, or N/m); negative = tensile.
    pub force: f64,
    /// Estimated absolute error of the force: the fine–coarse difference of the whole
    /// computation, the round-off floor, the location tolerance and, where used, the bound of
    /// the liquid asymptote.
    pub force_error: f64,
    /// The contact size at pull-off (m); 0 when the pull-off is at a vanishing contact.
    pub contact_size: f64,
    /// Estimated absolute error of the contact size (m).
    pub contact_size_error: f64,
    /// Indentation at pull-off (m), in the gauge of [`Contact::indentation`] (`None` where it
    /// was not computed: outside the solver's range).
    pub indentation: Option<f64>,
    /// `S` at pull-off.
    pub tension_number: f64,
    /// `A` at pull-off.
    pub adhesion_number: f64,
    /// `F` at pull-off.
    pub load_number: f64,
    /// The elastocapillary number ω.
    pub omega: f64,
    /// The JKR value under load control, [`Material::jkr_pull_off_force`].
    pub jkr_force: f64,
    /// Whether the pull-off lies beyond `S = 1e6`, where the liquid asymptote
    /// ([`liquid_load`]) gives the load.
    pub liquid_asymptote: bool,
}

/// The pull-off force (module docs): under load control the minimum of `f(ℓ)` over the family,
/// under displacement control the load at the minimum of `δ(ℓ)` (the point where `dδ/dℓ = 0`).
///
/// Method: a log-spaced scan in `ln ℓ` (4 per e-fold) around the JKR and liquid estimates,
/// extended until the minimum is interior; Brent's minimiser (golden section + parabolic
/// steps) on the bracketing triple; then the root of the five-point derivative
/// `[g(t−2η) − 8g(t−η) + 8g(t+η) − g(t+2η)]/(12η)`, `η = 2·10⁻³`, by Brent's root finder, which
/// locates the minimum to ~1e-11 in `ln ℓ` (the minimiser alone stops at ~1e-8, where `g` is
/// flat to rounding). The whole search is repeated on the coarse grid of the error estimate
/// (step × 4/3); `force_error` is the difference plus the round-off floor. Under load control
/// the pull-off of a soft cylinder (large ω) lies at `S ≫ 1e6`: `f` is then given by the liquid
/// asymptote, whose minimum lies at `ln S* ≈ S/(2A) + 1 − c/2` and is `−2(2γW)^{1/2}(1 + 2/S*)`
/// to relative `O(1/S*²)`; the contact size there is reported (it underflows to 0 when `S*` is
/// astronomically large). Displacement control needs the indentation, known only in the
/// solver's range, and for the cylinder a reference length ([`Options::reference_length`]).
pub fn pull_off(
    indenter: Indenter,
    material: &Material,
    control: Control,
    options: &Options,
) -> Result<PullOff> {
    let family = Family::new(indenter, material, options)?;
    if control == Control::Displacement && !family.fixed_reference() {
        return Err(Error::NoSolution(
            "displacement control of the cylinder is undefined without a reference length L: \
             the 2-D indentation grows like (f/(2 pi mu)) ln(L/l) and is defined only relative \
             to a far-field reference point at a fixed distance L (e.g. the layer thickness)"
                .into(),
        ));
    }
    let fine = search(&family, control, None)?;
    let coarse_family = family.with_options(options.coarse(indenter));
    let hint = (fine.contact_size > 0.0).then(|| fine.contact_size.ln());
    let coarse = search(&coarse_family, control, hint).ok();
    let m = material;
    let l = fine.contact_size;
    let scale = if l > 0.0 {
        m.load_scale(indenter, l)
    } else {
        0.0
    };
    let mut force_error = fine.bound;
    let mut size_error = fine.size_tolerance * l;
    match &coarse {
        Some(c) => {
            force_error += (c.force - fine.force).abs();
            size_error += (c.contact_size - l).abs();
        }
        None => force_error += fine.force.abs() * 1e-6,
    }
    let (indentation, tension, adhesion, load_number) = if fine.liquid {
        let (s, a) = if l > 0.0 {
            (m.tension_number(l), m.adhesion_number(l))
        } else {
            (f64::INFINITY, f64::INFINITY)
        };
        let f_num = if scale > 0.0 {
            fine.force / scale
        } else {
            f64::NEG_INFINITY
        };
        (None, s, a, f_num)
    } else {
        let p = family.point(l)?;
        (
            Some(family.indentation(l, &p).0),
            p.tension,
            p.adhesion,
            p.load_number,
        )
    };
    Ok(PullOff {
        control,
        force: fine.force,
        force_error,
        contact_size: l,
        contact_size_error: size_error,
        indentation,
        tension_number: tension,
        adhesion_number: adhesion,
        load_number,
        omega: omega(indenter, material),
        jkr_force: m.jkr_pull_off_force(indenter),
        liquid_asymptote: fine.liquid,
    })
}

/// The result of one pull-off search on one grid.
#[derive(Clone, Copy, Debug)]
struct Search {
    force: f64,
    contact_size: f64,
    /// Relative location tolerance in `ℓ`.
    size_tolerance: f64,
    /// Round-off and asymptote bound of the force.
    bound: f64,
    liquid: bool,
}

/// Five-point derivative of `g` at `t`.
fn derivative(g: &mut dyn FnMut(f64) -> Result<f64>, t: f64, eta: f64) -> Result<f64> {
    let (m2, m1, p1, p2) = (
        g(t - 2.0 * eta)?,
        g(t - eta)?,
        g(t + eta)?,
        g(t + 2.0 * eta)?,
    );
    Ok((m2 - 8.0 * m1 + 8.0 * p1 - p2) / (12.0 * eta))
}

/// One pull-off search; with a `hint` (the fine grid's `ln ℓ`, for the coarse-grid repeat) only
/// the derivative refinement around it.
fn search(family: &Family, control: Control, hint: Option<f64>) -> Result<Search> {
    let m = family.material;
    let ind = family.indenter;
    let (lo, hi) = m.size_range();
    let l_star = m.reference_size(ind);
    let liquid = control == Control::Load;
    // JKR estimates of the pull-off size: load control ℓ_c/ℓ_* = 1/2 (sphere), 32^{-1/3}
    // (cylinder); displacement control smaller by 3^{-2/3} (sphere).
    let jkr = ind.jkr_pull_off_size_ratio(control == Control::Displacement) * l_star;
    // liquid estimate: ℓ_c = (R/2)(2W/γ)^{1/2} = a/2 (sphere)
    let liq = 0.5 * m.adhesion_length();
    // the smallest size reachable: the solver's, or for the sphere under load control the
    // liquid asymptote (down to S = 1e3/α beyond its minimum)
    let l_floor = if liquid && ind == Indenter::Sphere {
        (liq * 1e-3).min(lo)
    } else {
        lo
    };
    let mut g = |t: f64| -> Result<f64> {
        let l = t.exp();
        match control {
            Control::Load => family.load(l, liquid),
            Control::Displacement => family.indentation_at(l),
        }
    };
    let t_floor = l_floor.ln();
    let t_ceil = match (control, family.options.reference_length) {
        (Control::Displacement, Some(big_l)) => (big_l * REFERENCE_RATIO_MIN.recip()).min(hi),
        _ => hi,
    }
    .ln();
    if let Some(t) = hint {
        if !family.load_value(t.exp(), liquid)?.liquid {
            return refine(family, control, &mut g, t, t_floor, t_ceil);
        }
    }
    let mut t_lo = (jkr.min(liq).ln() - 1.5).clamp(t_floor, t_ceil);
    let mut t_hi = (jkr.max(liq).ln() + 1.5).clamp(t_floor, t_ceil);
    if t_hi - t_lo < 1.0 {
        t_lo = (t_lo - 1.0).max(t_floor);
        t_hi = (t_hi + 1.0).min(t_ceil);
    }
    let mut samples = scan(t_lo, t_hi, 4.0, &mut g)?;
    // extend until the minimum is interior
    loop {
        let (i, _) = samples
            .iter()
            .enumerate()
            .min_by(|a, b| a.1 .1.total_cmp(&b.1 .1))
            .expect("non-empty scan");
        if i > 0 && i + 1 < samples.len() {
            break;
        }
        if i == 0 {
            let t0 = samples[0].0;
            if t0 <= t_floor + 1e-12 {
                if liquid && ind == Indenter::Cylinder {
                    return cylinder_liquid_pull_off(family);
                }
                return Err(Error::NoSolution(format!(
                    "the {} pull-off of this {} lies at a contact size below {:e} m (S > 1e6, \
                     outside the solver's range [1e-6, 1e6]); omega = {:e}",
                    control.name(),
                    ind.name(),
                    l_floor,
                    omega(ind, &m)
                )));
            }
            let t = (t0 - 0.25).max(t_floor);
            samples.insert(0, (t, g(t)?));
        } else {
            let t0 = samples[samples.len() - 1].0;
            if t0 >= t_ceil - 1e-12 {
                let why = if t_ceil < hi.ln() - 1e-12 {
                    format!(
                        "L/{REFERENCE_RATIO_MIN} (the reference length L must exceed the \
                         contact size by a factor {REFERENCE_RATIO_MIN})"
                    )
                } else {
                    "S < 1e-6, outside the solver's range [1e-6, 1e6]".to_string()
                };
                return Err(Error::NoSolution(format!(
                    "the {} pull-off of this {} lies at a contact size above {:e} m ({why})",
                    control.name(),
                    ind.name(),
                    t_ceil.exp(),
                )));
            }
            let t = (t0 + 0.25).min(t_ceil);
            samples.push((t, g(t)?));
        }
    }
    let (i, _) = samples
        .iter()
        .enumerate()
        .min_by(|a, b| a.1 .1.total_cmp(&b.1 .1))
        .expect("non-empty scan");
    let (a, c) = (samples[i - 1].0, samples[i + 1].0);
    let (t_min, _) = brent_min(&mut g, a, c, 1e-9)?;
    refine(family, control, &mut g, t_min, t_floor, t_ceil)
}

/// The root of the five-point derivative of `g` near `t_min` (a bracket of growing width).
fn refine(
    family: &Family,
    control: Control,
    g: &mut dyn FnMut(f64) -> Result<f64>,
    t_min: f64,
    t_floor: f64,
    t_ceil: f64,
) -> Result<Search> {
    let m = family.material;
    let liquid = control == Control::Load;
    let scale = |l: f64| m.load_scale(family.indenter, l);
    let eta = 2e-3;
    let mut d = |t: f64| derivative(g, t, eta);
    let mut width = 1e-5;
    let mut t_star = t_min;
    let mut tolerance = 1e-8;
    for _ in 0..6 {
        let (ta, tb) = (t_min - width, t_min + width);
        if ta - 2.0 * eta < t_floor || tb + 2.0 * eta > t_ceil {
            break;
        }
        let (da, db) = (d(ta)?, d(tb)?);
        if da < 0.0 && db > 0.0 {
            t_star = brent_root(&mut d, ta, tb, da, db, 1e-13)?;
            tolerance = 1e-11;
            break;
        }
        width *= 10.0;
    }
    let l = t_star.exp();
    let v = family.load_value(l, liquid)?;
    let force = v.load * scale(l);
    Ok(Search {
        force,
        contact_size: l,
        size_tolerance: tolerance,
        bound: v.bound * scale(l),
        liquid: v.liquid,
    })
}

/// The load-controlled pull-off of a cylinder whose family is still decreasing at `S = 1e6`:
/// the minimum of the liquid asymptote
/// `f = (4μ/(πR))[sℓ − sa + 2(ℓ² − aℓ) ln(s/ℓ) + cℓ² − (c−1)aℓ]` over `ℓ`, at `λ = ln S`
/// solving `s − 2aλ + (3 − c)a + ℓ(4λ − 2 + 2c) = 0` (Newton in `λ`).
fn cylinder_liquid_pull_off(family: &Family) -> Result<Search> {
    let m = family.material;
    let (s, a) = (m.tension_length(), m.adhesion_length());
    let c = CYLINDER_LIQUID_CONSTANT;
    let k = 4.0 * m.shear_modulus / (PI * m.radius);
    // dF/dℓ = 0 with ℓ = s e^{-λ}
    let dfdl = |lam: f64| {
        let l = s * (-lam).exp();
        s - 2.0 * a * lam + (3.0 - c) * a + l * (4.0 * lam - 2.0 + 2.0 * c)
    };
    let mut lam = (s + (3.0 - c) * a) / (2.0 * a);
    for _ in 0..50 {
        let h = 1e-6 * lam.abs().max(1.0);
        let der = (dfdl(lam + h) - dfdl(lam - h)) / (2.0 * h);
        let step = dfdl(lam) / der;
        lam -= step;
        if step.abs() <= 1e-14 * lam.abs() {
            break;
        }
    }
    if !(lam.is_finite() && lam > TENSION_RANGE.1.ln()) {
        return Err(Error::Numerical(format!(
            "liquid asymptote of the cylinder: no minimum beyond S = 1e6 (ln S* = {lam})"
        )));
    }
    let l = s * (-lam).exp();
    // f − f_∞ with f_∞ = −(4μ/(πR)) s a = −2(2γW)^{1/2}, kept separate against cancellation
    let excess = k * (l * (s - 2.0 * a * lam - (c - 1.0) * a) + l * l * (2.0 * lam + c));
    let f_inf = m.liquid_pull_off_force(Indenter::Cylinder);
    let (_, _, b) = liquid_load(Indenter::Cylinder, lam.exp().min(f64::MAX));
    let bound = b * (1.0 + a / l.max(f64::MIN_POSITIVE)) * m.load_scale(Indenter::Cylinder, l);
    Ok(Search {
        force: f_inf + excess,
        contact_size: l,
        size_tolerance: 1e-6,
        bound: bound.max(4.0 * f64::EPSILON * f_inf.abs()),
        liquid: true,
    })
}

/// The pull-off force against ω: `f_c/|f_JKR|` for a canonical material of that ω (the
/// dimensionless problem depends on the material only through ω, module docs), with
/// `R = μ = 1`, `γ = 0.1 ω^{3/2}` (so `W/γ = 4/(9π)·10⁻² ≪ 1` for the sphere) and `W` from ω.
/// For the cylinder under displacement control, `reference_ratio = L/ℓ_*`.
pub fn pull_off_against_omega(
    indenter: Indenter,
    control: Control,
    omega: f64,
    reference_ratio: Option<f64>,
    step: Option<f64>,
) -> Result<PullOff> {
    positive("omega (elastocapillary number)", omega)?;
    let gamma = 0.1 * omega.powf(1.5);
    // ω = γ/(μ ℓ_*), ℓ_*³ = k W R²/μ
    let l_star = gamma / omega;
    let w = l_star.powi(3) / indenter.reference_size_coefficient();
    let material = Material::new(1.0, 1.0, gamma, w)?;
    let options = Options {
        step,
        reference_length: reference_ratio.map(|r| r * l_star),
    };
    pull_off(indenter, &material, control, &options)
}
