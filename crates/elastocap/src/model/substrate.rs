//! The substrates: what the indenter is pressed into.

/// The elastic solid under the indenter.
///
/// Today the incompressible elastic half-space of the paper (its surface response is the
/// Boussinesq–Flamant kernel, `σ = (2μ/π)·PV∫ h'(t)/(x−t) dt` in plane strain). A layer of
/// finite thickness on a rigid base is the next variant: its kernel is the half-space kernel
/// plus a smooth remainder, so it is added here and in the kernel assembly of
/// [`crate::model::Model`], not in the front ends.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "kebab-case", tag = "kind")]
pub enum Substrate {
    /// The elastic half-space (paper).
    #[default]
    HalfSpace,
}

impl Substrate {
    /// `"half-space"` (the `kind` of the JSON `substrate`).
    pub fn name(&self) -> &'static str {
        match self {
            Substrate::HalfSpace => "half-space",
        }
    }
}
