//! The contact model: what is pressed into what. A [`Model`] is an [`Indenter`] (its shape and
//! dimension) on a [`Substrate`] (today the elastic half-space of the paper); a
//! [`Problem`](problem::Problem) adds the surface tension number `S` and the
//! [`Condition`](problem::Condition) (adhesion number `A` or load `F`).
//!
//! The numerics see a model only through the [`Geometry`] trait (kernel,
//! curvature operator, load functional, surface displacement); the front ends (CLI, Python, the
//! physical units) see only [`Model`] and [`Indenter`], which carry every geometry-specific
//! scale and text as data. Adding an indenter or a substrate is one variant here and its physics
//! in its own file.

pub mod cylinder;
pub mod cylinder_layer;
pub mod indenter;
pub mod layer;
pub mod layer_axisymmetric;
pub mod problem;
pub mod sphere;
pub mod sphere_layer;
pub mod substrate;

pub use indenter::Indenter;
pub use substrate::Substrate;

use crate::error::Result;
use crate::kernel::{Abscissa, SincTables};
use crate::mesh::Grid;
use crate::problem::{Geometry, LoadFunctional, SurfaceDisplacement};
use cylinder::Cylinder;
use cylinder_layer::CylinderOnLayer;
use sphere::Sphere;
use sphere_layer::SphereOnLayer;

/// One contact model: an indenter on a substrate. It is the [`Geometry`] every front end solves
/// (`cylinder`, `sphere`, the physical commands, Python), so that a new indenter or substrate
/// reaches all of them through this type.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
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

impl Model {
    /// The geometry of the cylinder on a layer (`None` otherwise).
    fn on_layer(&self) -> Option<Result<CylinderOnLayer>> {
        match (self.indenter, self.substrate) {
            (
                Indenter::Cylinder,
                Substrate::Layer {
                    thickness,
                    base,
                    poisson,
                },
            ) => Some(CylinderOnLayer::new(thickness, poisson, base)),
            _ => None,
        }
    }

    /// The geometry of the sphere on a layer (`None` otherwise).
    fn sphere_on_layer(&self) -> Option<Result<SphereOnLayer>> {
        match (self.indenter, self.substrate) {
            (
                Indenter::Sphere,
                Substrate::Layer {
                    thickness,
                    base,
                    poisson,
                },
            ) => Some(SphereOnLayer::new(thickness, poisson, base)),
            _ => None,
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
            (Indenter::Cylinder, Substrate::Layer { .. }) => {
                // validated by `Geometry::validate` before any solve
                let $g = &$model
                    .on_layer()
                    .and_then(|g| g.ok())
                    .expect("a layer validated by Model::validate");
                $body
            }
            (Indenter::Sphere, Substrate::Layer { .. }) => {
                let $g = &$model
                    .sphere_on_layer()
                    .and_then(|g| g.ok())
                    .expect("a layer validated by Model::validate");
                $body
            }
        }
    };
}

impl Geometry for Model {
    fn name(&self) -> &'static str {
        self.indenter.name()
    }
    fn substrate(&self) -> Substrate {
        self.substrate
    }
    fn validate(&self, tension: f64) -> Result<()> {
        if let Some(layer) = self.sphere_on_layer() {
            return layer?.validate(tension);
        }
        if let Some(layer) = self.on_layer() {
            return layer?.validate(tension);
        }
        Ok(())
    }
    fn grid(&self, tension: f64, options: &crate::mesh::GridOptions) -> Grid {
        dispatch!(self, g => g.grid(tension, options))
    }
    fn height_from_slope(&self) -> Option<&'static str> {
        dispatch!(self, g => g.height_from_slope())
    }
    fn volume_constraint(&self, grid: &Grid) -> Option<(Vec<f64>, f64)> {
        dispatch!(self, g => g.volume_constraint(grid))
    }
    fn load_per_pressure(&self) -> f64 {
        dispatch!(self, g => g.load_per_pressure())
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
    fn density_potentials(
        &self,
        grid: &Grid,
        tables: &SincTables,
        density: &[f64],
        noise: &[f64],
    ) -> Vec<Vec<f64>> {
        dispatch!(self, g => g.density_potentials(grid, tables, density, noise))
    }
    fn density_stress(
        &self,
        grid: &Grid,
        at: &Abscissa,
        potentials: &[Vec<f64>],
        density: &[f64],
        noise: &[f64],
    ) -> (f64, f64) {
        dispatch!(self, g => g.density_stress(grid, at, potentials, density, noise))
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
        match (self.indenter, self.substrate) {
            (Indenter::Cylinder, Substrate::HalfSpace) => Cylinder.surface(),
            (Indenter::Sphere, Substrate::HalfSpace) => Sphere.surface(),
            // a layer's displacement is integrated from the slope (`height_from_slope`)
            (_, Substrate::Layer { .. }) => None,
        }
    }
    fn load_from_far_field(&self, x: f64, slope: f64) -> f64 {
        dispatch!(self, g => g.load_from_far_field(x, slope))
    }
}
