//! The universal edge solution 𝓗(ζ) of the paper's eqs. 12–14.
