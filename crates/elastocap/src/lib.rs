//! # elastocap
//!
//! Adhesive contact between a rigid indenter and a soft elastic solid **with surface tension**,
//! after S. Karpitschka, L. van Wijngaarden & J. H. Snoeijer, *Surface tension regularizes the
//! crack singularity of adhesive contacts* (the specification of this crate; equation numbers
//! refer to it).
//!
//! In the dimensionless variables of the paper (`X = x/ℓ`, `H = hR/ℓ²`, `u = H'`), the local
//! contact equation of the cylinder (eq. 9) reads, outside the contact,
//!
//! $$ S\,u'(X) = \int_1^\infty u(T)\Big[\frac{1}{X-T} - \frac{1}{X+T}\Big]dT
//!    - \Big[2 + X\ln\Big|\frac{X-1}{X+1}\Big|\Big], \qquad u(1^+) = 1 - A, $$
//!
//! with the surface tension number `S = πγ/(2μℓ)` and the adhesion number
//! `A = (2WR²/(γℓ²))^{1/2}` (eq. 8). Given A the solver returns the load F (scaled by the Hertz
//! load), given F it returns A; with the profile `H(X)`, the slope, the stress and the
//! indentation, each result with an a-posteriori error estimate.
//!
//! ```
//! use elastocap::{solve_cylinder, Condition};
//! let sol = solve_cylinder(1e-2, Condition::Load(0.0)).unwrap();
//! // JKR at zero load: A S^{1/2} → π/2^{3/2} as S → 0 (eq. 11)
//! assert!((sol.adhesion * 0.1 - std::f64::consts::PI / 8f64.sqrt()).abs() < 0.02);
//! assert!(sol.error_estimate < 1e-9 * sol.adhesion);
//! ```
//!
//! Modules, in the order of the theory: [`model`] (indenter × substrate, the problem and its
//! condition; [`Model`] is the one type every front end solves), [`numerics`] (the sinc grid,
//! singular-kernel quadrature, special functions, the dense LU, root finding),
//! [`solve`](mod@solve) (linear solves, A ↔ F, error estimate, sweeps), [`asymptotics`] (Hertz,
//! JKR and liquid limits, the similarity function 𝓗, the collapse and matching), [`physical`]
//! (SI units, branches, pull-off, fit).

#![warn(missing_docs)]

pub mod asymptotics;
pub mod error;
pub mod format;
pub mod model;
pub mod numerics;
pub mod physical;
pub mod report;
pub mod solve;
pub mod universal;

// The modules by their earlier, flat paths (`elastocap::mesh`, `elastocap::sphere`, …): kept so
// that code written against them still compiles.
pub use asymptotics::{collapse, edge, similarity};
pub use model::{problem, sphere};
pub use numerics::{elliptic, kernel, linalg, mesh, special};
pub use physical::fit;
pub use physical::fit_force;

pub use collapse::{CollapseData, CollapseOptions, OuterSolution};
pub use edge::EdgeLayer;
pub use error::{Error, Result};
pub use model::{Indenter, Model, Substrate};
pub use problem::{Condition, Cylinder, Geometry, Problem, SurfaceDisplacement};
pub use solve::{
    log_space, solve, solve_cylinder, solve_sphere, sweep, ProfileError, ProfileErrorParts,
    ProfilePoint, Solution, SolverOptions, SweepRow,
};
pub use sphere::Sphere;
