//! # elastocap
//!
//! Adhesive contact between a rigid indenter and a soft elastic solid **with surface tension**,
//! after S. Karpitschka, L. van Wijngaarden & J. H. Snoeijer, *Surface tension regularizes the
//! crack singularity of adhesive contacts* (the specification of this crate).
//!
//! Work in progress: see the modules.

#![warn(missing_docs)]

pub mod similarity;
