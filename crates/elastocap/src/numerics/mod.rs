//! Numerical building blocks, independent of the physics: the sinc grid in `ln(X − 1)`
//! ([`mesh`]), product integration of the singular kernels ([`kernel`]), special functions
//! ([`special`]: Si, Ci; [`elliptic`]: K, E near `m → 1`), the dense LU ([`linalg`]) and
//! scalar root finding and minimisation ([`roots`]), and independent work on threads with results in
//! order ([`parallel`]); the allocator's thresholds for the front ends ([`allocator`]).

pub mod allocator;
pub mod elliptic;
pub mod kernel;
pub mod linalg;
pub mod mesh;
pub mod parallel;
pub mod roots;
pub mod special;
