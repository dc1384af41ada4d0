//! The indenters: their shape, dimension and every scale that depends on them.
//!
//! Everything a front end says about a geometry (the load scale, the unit of the load, the JKR
//! constants, the gauge of the height) is a method here, so that no front end matches on a
//! geometry's name.

use crate::error::{Error, Result};
use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

/// The rigid indenter: a parabolic cylinder (plane strain) or a paraboloid of revolution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Indenter {
    /// A sphere of radius `R` (axisymmetric; load in N). Local contact equation: THEORY.md,
    /// $S(u' + u/X) = \int_0^\infty u(T)[E(m)/(X-T) - K(m)/(X+T)]dT$.
    Sphere,
    /// A cylinder of radius `R` (plane strain; load per unit length, N/m). Paper eq. 9.
    Cylinder,
}

impl Indenter {
    /// Every indenter, in the order the help texts list them.
    pub const ALL: [Indenter; 2] = [Indenter::Cylinder, Indenter::Sphere];

    /// `"sphere"` or `"cylinder"` (the CLI's `--geometry` values and the JSON's `geometry`).
    pub fn name(&self) -> &'static str {
        match self {
            Indenter::Sphere => "sphere",
            Indenter::Cylinder => "cylinder",
        }
    }

    /// One line for help texts: the shape and the unit of its load.
    pub fn description(&self) -> &'static str {
        match self {
            Indenter::Sphere => "A sphere of radius R (load in N)",
            Indenter::Cylinder => "A cylinder of radius R (load per unit length, N/m)",
        }
    }

    /// The names of [`Self::ALL`].
    pub fn names() -> [&'static str; 2] {
        Indenter::ALL.map(|i| i.name())
    }

    /// The SI unit of the load: `"N"` or `"N/m"`.
    pub fn load_unit(&self) -> &'static str {
        match self {
            Indenter::Sphere => "N",
            Indenter::Cylinder => "N/m",
        }
    }

    /// The dimensionless load in SI terms, as the physical JSON's `units.F` writes it:
    /// `3 f R/(16 mu l^3)` (sphere), `f R/(pi mu l^2)` (cylinder).
    pub fn load_number_definition(&self) -> &'static str {
        match self {
            Indenter::Sphere => "3 f R/(16 mu l^3)",
            Indenter::Cylinder => "f R/(pi mu l^2)",
        }
    }

    /// The dimensionless load in the notation of the help texts: `F = 3fR/(16μℓ³)` (sphere),
    /// `F = fR/(πμℓ²)` (cylinder); `F = 1` is the Hertz load.
    pub fn load_number_formula(&self) -> &'static str {
        match self {
            Indenter::Sphere => "F = 3fR/(16μℓ³)",
            Indenter::Cylinder => "F = fR/(πμℓ²)",
        }
    }

    /// What the contact size `ℓ` is: `"contact radius"` (sphere) or `"contact half-width"`
    /// (cylinder).
    pub fn contact_size_name(&self) -> &'static str {
        match self {
            Indenter::Sphere => "contact radius",
            Indenter::Cylinder => "contact half-width",
        }
    }

    /// The exponent `d` of `f ∝ F ℓ^d` at fixed material: 3 (sphere), 2 (cylinder).
    pub fn load_exponent(&self) -> i32 {
        match self {
            Indenter::Sphere => 3,
            Indenter::Cylinder => 2,
        }
    }

    /// The load per unit `F` at contact size `ℓ`: sphere `16μℓ³/(3R)` (N), cylinder `πμℓ²/R`
    /// (N/m).
    pub fn load_scale(&self, shear_modulus: f64, radius: f64, contact_size: f64) -> f64 {
        let (mu, r, l) = (shear_modulus, radius, contact_size);
        match self {
            Indenter::Sphere => 16.0 * mu * l * l * l / (3.0 * r),
            Indenter::Cylinder => PI * mu * l * l / r,
        }
    }

    /// `k` in `ℓ_*³ = k W R²/μ`, where `ℓ_*` is `2^{1/3}` times the JKR contact size at zero
    /// load: `9π/4` (sphere), `16/π` (cylinder) (eqs. 11, 16).
    pub fn reference_size_coefficient(&self) -> f64 {
        match self {
            Indenter::Sphere => 9.0 * PI / 4.0,
            Indenter::Cylinder => 16.0 / PI,
        }
    }

    /// The coefficient `c` of `A = c ω^{-1/2} ℓ_*/ℓ`: `(8/(9π))^{1/2}` or `(π/8)^{1/2}`.
    pub fn adhesion_coefficient(&self) -> f64 {
        match self {
            Indenter::Sphere => (8.0 / (9.0 * PI)).sqrt(),
            Indenter::Cylinder => (PI / 8.0).sqrt(),
        }
    }

    /// The JKR pull-off force under load control (`S → 0`): sphere `−(3/2)πWR`, cylinder
    /// `−3(πμW²R/4)^{1/3}` (THEORY.md).
    pub fn jkr_pull_off_force(&self, shear_modulus: f64, radius: f64, work: f64) -> f64 {
        let (w, r, mu) = (work, radius, shear_modulus);
        match self {
            Indenter::Sphere => -1.5 * PI * w * r,
            Indenter::Cylinder => -3.0 * (PI * mu * w * w * r / 4.0).cbrt(),
        }
    }

    /// The JKR pull-off contact size in units of `ℓ_*`: `1/2` (sphere, load control),
    /// `3^{-2/3}/2` (sphere, displacement control), `32^{-1/3}` (cylinder).
    pub fn jkr_pull_off_size_ratio(&self, displacement_control: bool) -> f64 {
        match (self, displacement_control) {
            (Indenter::Sphere, false) => 0.5,
            (Indenter::Sphere, true) => 0.5 * 3f64.powf(-2.0 / 3.0),
            (Indenter::Cylinder, _) => 32f64.powf(-1.0 / 3.0),
        }
    }

    /// The liquid-limit (`ω → ∞`) pull-off force under load control: sphere `−πWR`, cylinder
    /// `−2(2γW)^{1/2}`.
    pub fn liquid_pull_off_force(&self, radius: f64, surface_tension: f64, work: f64) -> f64 {
        match self {
            Indenter::Sphere => -PI * work * radius,
            Indenter::Cylinder => -2.0 * (2.0 * surface_tension * work).sqrt(),
        }
    }

    /// The gauge of the dimensionless height `H` in words.
    pub fn height_gauge(&self) -> &'static str {
        match self {
            Indenter::Sphere => "H(X) -> 0 as X -> infinity",
            Indenter::Cylinder => {
                "H(X) - (F/2) ln X -> 0 as X -> infinity (H -> 0 far away when F = 0)"
            }
        }
    }

    /// The scales of the dimensionless variables, in words (help texts and tables).
    pub fn scales(&self) -> &'static str {
        match self {
            Indenter::Sphere => {
                "X = r/l, H = h R/l^2, F = 3 f R/(16 mu l^3) (Hertz: F = 1, f in N), \
                 S = pi gamma/(2 mu l), A = (2 W R^2/(gamma l^2))^(1/2)"
            }
            Indenter::Cylinder => {
                "X = x/l, H = h R/l^2, F = f R/(pi mu l^2) (Hertz: F = 1, f in N/m), \
                 S = pi gamma/(2 mu l), A = (2 W R^2/(gamma l^2))^(1/2)"
            }
        }
    }
}

impl fmt::Display for Indenter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Indenter {
    type Err = Error;

    /// `"cylinder"` or `"sphere"` (case-insensitive, surrounding spaces ignored).
    fn from_str(s: &str) -> Result<Self> {
        let t = s.trim();
        Indenter::ALL
            .into_iter()
            .find(|i| i.name().eq_ignore_ascii_case(t))
            .ok_or_else(|| Error::InvalidName {
                name: "geometry",
                value: s.to_string(),
                expected: Indenter::names().join(", "),
            })
    }
}
