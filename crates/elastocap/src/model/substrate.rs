//! The substrates: what the indenter is pressed into.

use crate::error::Result;
use crate::model::layer::Base;

/// The elastic solid under the indenter.
///
/// The elastic half-space of the paper (its surface response is the Boussinesq–Flamant kernel,
/// `σ = (2μ/π)·PV∫ h'(t)/(x−t) dt` in plane strain), or an elastic layer of finite thickness on a
/// rigid base ([`crate::model::layer`], docs/layers.md). JSON: `{"kind": "half-space"}` or
/// `{"kind": "layer", "thickness": T, "base": "bonded", "poisson": 0.5}`.
#[derive(
    Clone,
    Copy,
    Debug,
    Default,
    PartialEq,
    serde::Serialize,
    serde::Deserialize,
    schemars::JsonSchema,
)]
#[serde(rename_all = "kebab-case", tag = "kind")]
pub enum Substrate {
    /// The elastic half-space (paper).
    #[default]
    HalfSpace,
    /// An elastic layer on a rigid base.
    Layer {
        /// Thickness: the thickness number `T = t/ℓ` in a dimensionless problem (in units of the
        /// contact size), the thickness `t` in metres in a physical one.
        thickness: f64,
        /// The interface with the base.
        base: Base,
        /// Poisson ratio `ν` of the layer (`[0, 0.49]` or exactly 0.5).
        poisson: f64,
    },
}

impl Substrate {
    /// `"half-space"` or `"layer"` (the `kind` of the JSON `substrate`).
    pub fn name(&self) -> &'static str {
        match self {
            Substrate::HalfSpace => "half-space",
            Substrate::Layer { .. } => "layer",
        }
    }

    /// A layer of thickness number `T` (validated: `T` in
    /// [`THICKNESS_RANGE`](crate::model::cylinder_layer::THICKNESS_RANGE), `ν` by
    /// [`check_poisson`](crate::model::layer::check_poisson)).
    pub fn layer(thickness: f64, base: Base, poisson: f64) -> Result<Substrate> {
        // T and ν only: the cylinder's kernel tables are built (and checked) when a cylinder
        // on this layer is made (`Geometry::validate` of its model), the sphere needs none
        crate::model::cylinder_layer::CylinderOnLayer::without_kernel_tables(
            thickness, poisson, base,
        )?;
        Ok(Substrate::Layer {
            thickness,
            base,
            poisson,
        })
    }

    /// A description for messages and plots, e.g. `"half-space"` or
    /// `"layer T = 0.5 (bonded, nu = 0.5)"`.
    pub fn describe(&self) -> String {
        match *self {
            Substrate::HalfSpace => "half-space".into(),
            Substrate::Layer {
                thickness,
                base,
                poisson,
            } => format!(
                "layer T = {} ({base}, nu = {})",
                crate::format::exact(thickness),
                crate::format::exact(poisson)
            ),
        }
    }
}
