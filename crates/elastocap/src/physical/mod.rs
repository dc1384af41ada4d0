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
//! * **Where the values come from.** On the half-space at the default step (no
//!   [`Options::step`]) every value along the family (`F`, `δ̂`, their estimates) is read from
//!   the precomputed universal functions of [`crate::universal`]: the solver's values on both
//!   grids of its estimate, interpolated in `ln S` to ~1e-14, so that "a solve" in the method
//!   descriptions below costs ~1 µs. With a step given, and on a layer, each is solved.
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
use crate::solve::{Response, SolverOptions};
use std::f64::consts::PI;

/// `(W/γ)^{1/2}` above which the small-slope theory (paper, footnote 2) is not accurate: a warning.
pub const SMALL_SLOPE_LIMIT: f64 = 0.25;

/// `ℓ/R` above which the small-slope theory (a parabolic indenter, slopes `≈ ℓ/R`) is not
/// accurate: a warning.
pub const CONTACT_SIZE_LIMIT: f64 = 0.25;

/// The largest `m = A/S = (2/π) Rμ(2W)^{1/2}/γ^{3/2}` the physical layer accepts
/// ([`Material::check_scales`]): `A ≤ 1e9` at `S ≥ 1e-6`.
pub const MATERIAL_RATIO_MAX: f64 = 1e15;

/// The range of the elastocapillary number ω of [`pull_off_against_omega`].
pub const OMEGA_RANGE: (f64, f64) = (1e-12, 1e12);

/// Regime thresholds on `S` (see [`regime`]).
pub const JKR_TENSION_LIMIT: f64 = 0.1;
/// `S` above which a contact is called liquid-like (see [`regime`]).
pub const LIQUID_TENSION_LIMIT: f64 = 10.0;

pub use crate::model::Indenter;

pub mod fit;
pub mod fit_force;
pub mod table;

mod branches;
mod family;
mod family_table;
mod force_curve;
mod material;
mod pull_off;

use branches::scan;
pub use branches::*;
pub use family::Contact;
use family::Family;
pub use force_curve::*;
pub use material::*;
pub use pull_off::*;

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
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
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

/// A given sinc step must be finite and in [`crate::solve::STEP_RANGE`].
pub(super) fn check_step(step: Option<f64>) -> Result<()> {
    if let Some(h) = step {
        let (lo, hi) = crate::solve::STEP_RANGE;
        if !(h.is_finite() && (lo..=hi).contains(&h)) {
            return Err(Error::InvalidParameter {
                name: "h (sinc step)",
                value: h,
                range: format!("finite and in [{lo}, {hi}]"),
            });
        }
    }
    Ok(())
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
    if options.layer.is_some() {
        return "displacement of the indenter relative to the undisturbed surface of the layer"
            .into();
    }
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

/// An elastic layer on a rigid base, in SI units (docs/layers.md): the substrate of a physical
/// computation. Its Poisson ratio is the material's (0.5 with a shear modulus alone).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layer {
    /// Thickness `t` (m).
    pub thickness: f64,
    /// The interface with the base.
    pub base: crate::model::layer::Base,
    /// Poisson ratio `ν` (`[0, 0.49]` or exactly 0.5).
    pub poisson: f64,
}

impl Layer {
    /// The dimensionless substrate at contact size `ℓ`: thickness number `T = t/ℓ` (moved onto
    /// an end of [`crate::model::cylinder_layer::THICKNESS_RANGE`] when it misses it by rounding
    /// only, 1e-12 relative: the ends of a family's size range are `t/T_max`, `t/T_min`).
    pub fn substrate_at(&self, contact_size: f64) -> crate::model::Substrate {
        let (lo, hi) = crate::model::cylinder_layer::THICKNESS_RANGE;
        let t = self.thickness / contact_size;
        let t = if t < lo && t >= lo * (1.0 - 1e-12) {
            lo
        } else if t > hi && t <= hi * (1.0 + 1e-12) {
            hi
        } else {
            t
        };
        crate::model::Substrate::Layer {
            thickness: t,
            base: self.base,
            poisson: self.poisson,
        }
    }

    /// The substrate in SI units (the `substrate` of the physical outputs: thickness in m).
    pub fn substrate(&self) -> crate::model::Substrate {
        self.substrate_at(1.0)
    }

    /// Checks the thickness (finite and `> 0`) and the Poisson ratio (`[0, 0.49]` or 0.5).
    pub(crate) fn validate(&self) -> Result<()> {
        positive("t (layer thickness, m)", self.thickness)?;
        crate::model::layer::check_poisson(self.poisson).map(|_| ())
    }
}

/// Options of the physical computations.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Options {
    /// Sinc step of the solver (default: the geometry's, 0.3 cylinder, 0.2 sphere). `None` on
    /// the half-space: the family is read from the precomputed tables of the solver at the
    /// default step ([`crate::universal`], with the same error estimates); given (even the
    /// default value), every contact is solved directly.
    pub step: Option<f64>,
    /// Cylinder only: the distance `L` (m) of the far-field reference point of the indentation,
    /// `δ_L = δ̂ℓ²/R + (f/(2πμ)) ln(L/ℓ)`. Needed for displacement control of the cylinder on
    /// the half-space (on a layer the indentation is measured from the undisturbed surface).
    pub reference_length: Option<f64>,
    /// An elastic layer on a rigid base instead of the half-space (cylinder and sphere).
    pub layer: Option<Layer>,
}

impl Options {
    /// The substrate in SI units (the `substrate` of the outputs).
    pub fn substrate(&self) -> crate::model::Substrate {
        self.layer
            .map_or(crate::model::Substrate::HalfSpace, |l| l.substrate())
    }

    fn validate(&self, indenter: Indenter) -> Result<()> {
        check_step(self.step)?;
        if let Some(layer) = self.layer {
            layer.validate()?;
            if let Some(l) = self.reference_length {
                return Err(Error::InvalidParameter {
                    name: "L (reference length, m)",
                    value: l,
                    range: "given only without a layer (on a layer the indentation is measured \
                            from the undisturbed surface far away)"
                        .into(),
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
