//! The arguments shared by the physical commands: indenter, material, solver settings.

use crate::args::{human, indenter_parser, parse_finite, parse_positive, parse_step};
use anyhow::Result;
use clap::{Args, ValueEnum};
use elastocap::physical::{Control, Indenter, Material, MaterialSpec, Options};
use elastocap::report::MaterialReport;

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControlArg {
    /// Imposed load: pull-off at the minimum of f(l).
    Load,
    /// Imposed displacement: pull-off at the minimum of the indentation (d delta/dl = 0).
    Displacement,
}

impl ControlArg {
    pub fn control(self) -> Control {
        match self {
            ControlArg::Load => Control::Load,
            ControlArg::Displacement => Control::Displacement,
        }
    }
}

/// Elastic modulus: the shear modulus, or Young's modulus with a Poisson ratio.
#[derive(Args, Debug, Clone, Copy)]
#[group(required = true, multiple = false, id = "modulus")]
pub struct ModulusArgs {
    /// Shear modulus mu (Pa) of the incompressible solid.
    #[arg(long = "shear-modulus", value_name = "MU", allow_hyphen_values = true,
          value_parser = parse_positive)]
    pub shear_modulus: Option<f64>,
    /// Young's modulus E (Pa); mapped to mu = E/(4(1 - nu^2)) (exact for nu = 1/2, where
    /// mu = E/3; the Hertz/JKR approximation for nu < 1/2: docs/physical-units.md).
    #[arg(long = "youngs-modulus", value_name = "E", allow_hyphen_values = true,
          value_parser = parse_positive)]
    pub youngs_modulus: Option<f64>,
}

/// Indenter and material, SI units.
#[derive(Args, Debug, Clone, Copy)]
pub struct MaterialArgs {
    /// Indenter geometry.
    #[arg(long, value_parser = indenter_parser())]
    pub geometry: Indenter,
    /// Indenter radius R (m).
    #[arg(long, value_name = "R", allow_hyphen_values = true, value_parser = parse_positive)]
    pub radius: f64,
    #[command(flatten)]
    pub modulus: ModulusArgs,
    /// Poisson ratio nu in (-1, 0.5], with --youngs-modulus (default 0.5: incompressible).
    #[arg(long, value_name = "NU", allow_hyphen_values = true, requires = "youngs_modulus",
          value_parser = parse_finite)]
    pub poisson: Option<f64>,
    /// Surface tension gamma of the solid (N/m).
    #[arg(long = "surface-tension", value_name = "G", allow_hyphen_values = true,
          value_parser = parse_positive)]
    pub surface_tension: f64,
    /// Work of adhesion W = gamma (1 + cos theta) (J/m^2), 0 < W <= 2 gamma.
    #[arg(long = "work-of-adhesion", value_name = "W", allow_hyphen_values = true,
          value_parser = parse_positive)]
    pub work_of_adhesion: f64,
}

impl MaterialArgs {
    /// The material (the library's `MaterialSpec`) and its report; warns on stderr when
    /// `(W/γ)^{1/2}` is not small.
    pub fn material(&self) -> Result<(Material, MaterialReport)> {
        if let (Some(nu), Some(_)) = (self.poisson, self.modulus.shear_modulus) {
            anyhow::bail!(
                "invalid --poisson {}: only with --youngs-modulus (with --shear-modulus the \
                 solid is described by mu alone)",
                human(nu)
            );
        }
        let spec = MaterialSpec {
            radius: self.radius,
            shear_modulus: self.modulus.shear_modulus,
            youngs_modulus: self.modulus.youngs_modulus,
            poisson: self.poisson,
            surface_tension: self.surface_tension,
            work_of_adhesion: self.work_of_adhesion,
        };
        let (m, report) = spec.resolve()?;
        if let Some(w) = m.small_slope_warning() {
            crate::output::errln!("warning: {w}");
        }
        Ok((m, report))
    }

    pub fn indenter(&self) -> Indenter {
        self.geometry
    }
}

/// Solver settings shared by the physical commands.
#[derive(Args, Debug, Clone, Copy)]
pub struct PhysicalOptionsArgs {
    /// Cylinder: distance L (m) of the far-field reference point of the indentation,
    /// delta_L = delta + (f/(2 pi mu)) ln(L/l); required for displacement control of the
    /// cylinder, must exceed 10 l.
    #[arg(long = "reference-length", value_name = "L", allow_hyphen_values = true,
          value_parser = parse_positive)]
    pub reference_length: Option<f64>,
    /// Sinc step h of the solver (default: 0.3 cylinder, 0.2 sphere). Without it the half-space
    /// is read from the precomputed tables of the solver at the default step; given (even the
    /// default value), every contact is solved directly.
    #[arg(long = "step", value_name = "H", allow_hyphen_values = true,
          value_parser = parse_step)]
    pub step: Option<f64>,
    /// An elastic layer of thickness t (m) on a rigid base instead of the half-space (cylinder
    /// and sphere; docs/layers.md). Its Poisson ratio is the material's (--poisson
    /// with --youngs-modulus; 0.5 with --shear-modulus).
    #[arg(long = "thickness", value_name = "T", allow_hyphen_values = true,
          value_parser = parse_positive)]
    pub thickness: Option<f64>,
    /// The layer's interface with its base: bonded (no slip, default) or sliding
    /// (frictionless). Needs --thickness.
    #[arg(long, value_name = "BASE", requires = "thickness",
          value_parser = crate::args::base_parser())]
    pub base: Option<elastocap::model::layer::Base>,
}

impl PhysicalOptionsArgs {
    /// The options, with the material's Poisson ratio `poisson` for a layer.
    pub fn options(&self, poisson: Option<f64>) -> Options {
        Options {
            step: self.step,
            reference_length: self.reference_length,
            layer: self.thickness.map(|t| elastocap::physical::Layer {
                thickness: t,
                base: self.base.unwrap_or(elastocap::model::layer::Base::Bonded),
                poisson: poisson.unwrap_or(0.5),
            }),
        }
    }
}

/// Given the load or the contact size: exactly one.
#[derive(Args, Debug, Clone, Copy)]
#[group(required = true, multiple = false)]
pub struct GivenPhysical {
    /// Load P in SI units: newtons (N) for the sphere, N/m for the cylinder (negative =
    /// tensile); not the dimensionless F of `cylinder` and `sphere`.
    #[arg(long = "load", value_name = "P", allow_hyphen_values = true, value_parser = parse_finite)]
    pub load: Option<f64>,
    /// Contact size l (m): contact radius (sphere) or half-width (cylinder).
    #[arg(long = "contact-size", value_name = "L", allow_hyphen_values = true,
          value_parser = parse_positive)]
    pub contact_size: Option<f64>,
}
