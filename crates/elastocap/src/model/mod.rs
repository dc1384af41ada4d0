//! The contact model: what is pressed into what. A [`Model`] is an [`Indenter`] (its shape and
//! dimension) on a [`Substrate`] (today the elastic half-space of the paper); a
//! [`Problem`](problem::Problem) adds the surface tension number `S` and the
//! [`Condition`](problem::Condition) (adhesion number `A` or load `F`).
//!
//! The numerics see a model only through the [`Geometry`](problem::Geometry) trait (kernel,
//! curvature operator, load functional, surface displacement); the front ends (CLI, Python, the
//! physical units) see only [`Model`] and [`Indenter`], which carry every geometry-specific
//! scale and text as data. Adding an indenter or a substrate is one variant here and its physics
//! in its own file.

pub mod cylinder;
pub mod indenter;
pub mod problem;
pub mod sphere;
pub mod substrate;

pub use indenter::Indenter;
pub use substrate::Substrate;

use crate::kernel::{Abscissa, SincTables};
use crate::mesh::Grid;
use crate::problem::{Geometry, LoadFunctional, SurfaceDisplacement};
use cylinder::Cylinder;
use sphere::Sphere;

/// One contact model: an indenter on a substrate. It is the [`Geometry`] every front end solves
/// (`cylinder`, `sphere`, the physical commands, Python), so that a new indenter or substrate
/// reaches all of them through this type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub struct Model {
    /// The indenter.
    pub indenter: Indenter,
    /// The substrate.
    #[serde(default)]
    pub substrate: Substrate,
}

impl Model {
    /// The indenter on the elastic half-space (the paper's model).
    pub fn half_space(indenter: Indenter) -> Model {
        Model {
            indenter,
            substrate: Substrate::HalfSpace,
        }
    }
}

impl From<Indenter> for Model {
    fn from(indenter: Indenter) -> Model {
        Model::half_space(indenter)
    }
}

/// `dispatch!(model, g => expr)`: `expr` with `g` the geometry of the model's indenter and
/// substrate (the one place where a model is mapped to its numerics).
macro_rules! dispatch {
    ($model:expr, $g:ident => $body:expr) => {
        match ($model.indenter, $model.substrate) {
            (Indenter::Cylinder, Substrate::HalfSpace) => {
                let $g = &Cylinder;
                $body
            }
            (Indenter::Sphere, Substrate::HalfSpace) => {
                let $g = &Sphere;
                $body
            }
        }
    };
}

impl Geometry for Model {
    fn name(&self) -> &'static str {
        self.indenter.name()
    }
    fn equation(&self) -> &'static str {
        dispatch!(self, g => g.equation())
    }
    fn load_unit(&self) -> &'static str {
        dispatch!(self, g => g.load_unit())
    }
    fn default_step(&self) -> f64 {
        dispatch!(self, g => g.default_step())
    }
    fn curvature_weight(&self, x: f64) -> f64 {
        dispatch!(self, g => g.curvature_weight(x))
    }
    fn contact_stress(&self, at: &Abscissa) -> f64 {
        dispatch!(self, g => g.contact_stress(at))
    }
    fn edge_stress(&self, at: &Abscissa) -> f64 {
        dispatch!(self, g => g.edge_stress(at))
    }
    fn kernel_weights(
        &self,
        grid: &Grid,
        tables: &SincTables,
        at: &Abscissa,
        k: usize,
    ) -> (f64, f64) {
        dispatch!(self, g => g.kernel_weights(grid, tables, at, k))
    }
    fn contact_rule_stresses(&self) -> std::borrow::Cow<'static, [(f64, f64)]> {
        dispatch!(self, g => g.contact_rule_stresses())
    }
    fn load_functional(&self, tension: f64, grid: &Grid) -> LoadFunctional {
        dispatch!(self, g => g.load_functional(tension, grid))
    }
    fn node_kernel_weights(&self, grid: &Grid, tables: &SincTables, w: &mut [f64], v: &mut [f64]) {
        dispatch!(self, g => g.node_kernel_weights(grid, tables, w, v))
    }
    fn node_contact_terms(&self, tension: f64, grid: &Grid) -> (Vec<f64>, LoadFunctional) {
        dispatch!(self, g => g.node_contact_terms(tension, grid))
    }
    fn surface(&self) -> Option<&dyn SurfaceDisplacement> {
        dispatch!(self, g => g.surface())
    }
    fn load_from_far_field(&self, x: f64, slope: f64) -> f64 {
        dispatch!(self, g => g.load_from_far_field(x, slope))
    }
}
