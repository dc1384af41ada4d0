//! The material and its scales: `μ` (or `E`, `ν`), `γ`, `W`, the indenter radius, the
//! elastocapillary number ω, the wetting angle and the liquid asymptote of the load.

use super::*;

/// The material as a user describes it (the CLI's flags, the Python keywords, the web API's
/// fields): the radius, one of the shear modulus or Young's modulus (with a Poisson ratio,
/// default 1/2), the surface tension and the work of adhesion, in SI units.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MaterialSpec {
    /// Indenter radius `R` (m).
    pub radius: f64,
    /// Shear modulus `μ` (Pa), or `None` with Young's modulus.
    pub shear_modulus: Option<f64>,
    /// Young's modulus `E` (Pa), or `None` with the shear modulus.
    pub youngs_modulus: Option<f64>,
    /// Poisson ratio `ν ∈ (−1, 1/2]` with Young's modulus (default 1/2).
    pub poisson: Option<f64>,
    /// Surface tension `γ` (N/m).
    pub surface_tension: f64,
    /// Work of adhesion `W` (J/m²).
    pub work_of_adhesion: f64,
}

impl MaterialSpec {
    /// As [`Self::resolve`], but a work of adhesion of exactly 0 gives the non-adhesive material
    /// ([`Material::non_adhesive`]; for [`force_curve`]).
    pub fn resolve_allowing_no_adhesion(
        &self,
    ) -> Result<(Material, crate::report::MaterialReport)> {
        if self.work_of_adhesion != 0.0 {
            return self.resolve();
        }
        let (m, mut report) = MaterialSpec {
            work_of_adhesion: self.surface_tension,
            ..*self
        }
        .resolve()?;
        report.work_of_adhesion = 0.0;
        Ok((
            Material {
                work_of_adhesion: 0.0,
                ..m
            },
            report,
        ))
    }

    /// The validated material, and its report (what was given, with the `μ` used).
    pub fn resolve(&self) -> Result<(Material, crate::report::MaterialReport)> {
        let (m, youngs) = match (self.shear_modulus, self.youngs_modulus) {
            (Some(mu), None) => {
                if let Some(nu) = self.poisson {
                    return Err(Error::InvalidParameter {
                        name: "nu (Poisson ratio)",
                        value: nu,
                        range: "given only with E (Young's modulus, Pa), youngs_modulus".into(),
                    });
                }
                let m =
                    Material::new(self.radius, mu, self.surface_tension, self.work_of_adhesion)?;
                (m, None)
            }
            (None, Some(e)) => {
                let nu = self.poisson.unwrap_or(0.5);
                let m = Material::from_youngs_modulus(
                    self.radius,
                    e,
                    nu,
                    self.surface_tension,
                    self.work_of_adhesion,
                )?;
                (m, Some((e, nu)))
            }
            (Some(_), Some(_)) => {
                return Err(Error::NoSolution(
                    "give exactly one of mu (shear modulus, Pa) and E (Young's modulus, Pa), not \
                     both"
                        .into(),
                ))
            }
            (None, None) => {
                return Err(Error::NoSolution(
                    "give exactly one of mu (shear modulus, Pa) and E (Young's modulus, Pa): \
                     neither was given"
                        .into(),
                ))
            }
        };
        Ok((m, crate::report::MaterialReport::new(&m, youngs)))
    }
}

/// The effective shear modulus `μ_eff = E/(4(1 − ν²)) = E*/4` of a solid with Young's modulus `E`
/// and Poisson ratio `ν ∈ (−1, 1/2]`: exact (`= E/3`) for the incompressible `ν = 1/2`, the
/// Hertz/JKR approximation otherwise (module docs).
pub fn effective_shear_modulus(youngs_modulus: f64, poisson: f64) -> Result<f64> {
    positive("E (Young's modulus, Pa)", youngs_modulus)?;
    if !(poisson.is_finite() && poisson > -1.0 && poisson <= 0.5) {
        return Err(Error::InvalidParameter {
            name: "nu (Poisson ratio)",
            value: poisson,
            range: "finite and in (-1, 0.5]".into(),
        });
    }
    Ok(youngs_modulus / (4.0 * (1.0 - poisson * poisson)))
}

/// The material and indenter radius, in SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Indenter radius `R` (m).
    pub radius: f64,
    /// Shear modulus `μ` of the (incompressible) solid (Pa).
    pub shear_modulus: f64,
    /// Surface tension `γ` of the solid (N/m).
    pub surface_tension: f64,
    /// Work of adhesion `W = γ(1 + cos θ)` (J/m²), `0 < W ≤ 2γ`.
    pub work_of_adhesion: f64,
}

impl Material {
    /// Validates: `R, μ, γ, W` finite and positive, `W ≤ 2γ` (`W = γ(1 + cos θ)`).
    pub fn new(
        radius: f64,
        shear_modulus: f64,
        surface_tension: f64,
        work_of_adhesion: f64,
    ) -> Result<Material> {
        positive("R (indenter radius, m)", radius)?;
        positive("mu (shear modulus, Pa)", shear_modulus)?;
        positive("gamma (surface tension, N/m)", surface_tension)?;
        positive("W (work of adhesion, J/m^2)", work_of_adhesion)?;
        if work_of_adhesion > 2.0 * surface_tension {
            return Err(Error::InvalidParameter {
                name: "W (work of adhesion, J/m^2)",
                value: work_of_adhesion,
                range: format!(
                    "at most 2 gamma = {:e} (W = gamma (1 + cos theta))",
                    2.0 * surface_tension
                ),
            });
        }
        Ok(Material {
            radius,
            shear_modulus,
            surface_tension,
            work_of_adhesion,
        })
    }

    /// A non-adhesive material, `W = 0` (Hertz with surface tension; [`force_curve`] only: the
    /// pull-off and the other adhesive quantities need `W > 0`). Validates `R, μ, γ` as
    /// [`Material::new`].
    pub fn non_adhesive(radius: f64, shear_modulus: f64, surface_tension: f64) -> Result<Material> {
        let m = Material::new(radius, shear_modulus, surface_tension, surface_tension)?;
        Ok(Material {
            work_of_adhesion: 0.0,
            ..m
        })
    }

    /// From Young's modulus `E` and Poisson ratio `ν` via `μ_eff = E/(4(1 − ν²))`
    /// ([`effective_shear_modulus`]).
    pub fn from_youngs_modulus(
        radius: f64,
        youngs_modulus: f64,
        poisson: f64,
        surface_tension: f64,
        work_of_adhesion: f64,
    ) -> Result<Material> {
        let mu = effective_shear_modulus(youngs_modulus, poisson)?;
        Material::new(radius, mu, surface_tension, work_of_adhesion)
    }

    /// `s = πγ/(2μ)`, so that `S = s/ℓ` (eq. 8).
    pub fn tension_length(&self) -> f64 {
        PI * self.surface_tension / (2.0 * self.shear_modulus)
    }

    /// `a = R (2W/γ)^{1/2}`, so that `A = a/ℓ` (eq. 8).
    pub fn adhesion_length(&self) -> f64 {
        self.radius * self.slope_jump()
    }

    /// The slope jump at the edge, `(2W/γ)^{1/2}` (paper: `h'₋ − h'₊`).
    pub fn slope_jump(&self) -> f64 {
        (2.0 * self.work_of_adhesion / self.surface_tension).sqrt()
    }

    /// `(W/γ)^{1/2}`, which the small-slope theory assumes small (paper, footnote 2).
    pub fn slope_parameter(&self) -> f64 {
        (self.work_of_adhesion / self.surface_tension).sqrt()
    }

    /// A warning when `(W/γ)^{1/2} >` [`SMALL_SLOPE_LIMIT`].
    pub fn small_slope_warning(&self) -> Option<String> {
        let p = self.slope_parameter();
        (p > SMALL_SLOPE_LIMIT).then(|| {
            format!(
                "(W/gamma)^(1/2) = {p:.3} is not small (> {SMALL_SLOPE_LIMIT}): the small-slope \
                 theory (linear elasticity, paper footnote 2) assumes it << 1; expect relative \
                 errors of order W/gamma = {:.3}",
                p * p
            )
        })
    }

    /// A warning when `ℓ/R >` [`CONTACT_SIZE_LIMIT`]: the small-slope theory needs `ℓ ≪ R`.
    pub fn contact_size_warning(&self, contact_size: f64) -> Option<String> {
        let r = contact_size / self.radius;
        (r > CONTACT_SIZE_LIMIT).then(|| {
            format!(
                "l/R = {} is not small (> {CONTACT_SIZE_LIMIT}): the small-slope theory (a \
                 parabolic indenter, slopes ~ l/R) assumes l << R; expect relative errors of \
                 order (l/R)^2 = {}",
                crate::format::number(r),
                crate::format::number(r * r)
            )
        })
    }

    /// Every validity warning at contact size `ℓ`: `(W/γ)^{1/2}` and `ℓ/R` must both be small.
    pub fn validity_warnings(&self, contact_size: f64) -> Vec<String> {
        self.small_slope_warning()
            .into_iter()
            .chain(self.contact_size_warning(contact_size))
            .collect()
    }

    /// Checks that the solver's range of contacts exists for this material, and reports the
    /// inputs when it does not: the elastocapillary length `s = πγ/(2μ)` and `a = R(2W/γ)^{1/2}`
    /// must be representable; the smallest contact the solver covers (`S = 1e6`, `ℓ = s/1e6`)
    /// must be small against `R`; and `m = A/S = a/s` at most [`MATERIAL_RATIO_MAX`], since the
    /// solver needs `A ≤ 1e9` at `S ≥ 1e-6` (a stiffer material has no elastocapillary effect:
    /// JKR applies).
    pub fn check_scales(&self) -> Result<()> {
        let f = crate::format::number;
        let (s, a) = (self.tension_length(), self.adhesion_length());
        let (lo, hi) = self.size_range();
        let inputs = format!(
            "R = {} m, mu = {} Pa, gamma = {} N/m, W = {} J/m^2",
            f(self.radius),
            f(self.shear_modulus),
            f(self.surface_tension),
            f(self.work_of_adhesion)
        );
        // a = 0 only for the non-adhesive material (W = 0 exactly)
        let a_ok = a > 0.0 || (a == 0.0 && self.work_of_adhesion == 0.0);
        if !(s.is_finite() && lo > 0.0 && hi.is_finite() && a.is_finite() && a_ok) {
            return Err(Error::Unsupported(format!(
                "the elastocapillary length pi gamma/(2 mu) = {} m or the adhesion length \
                 R (2W/gamma)^(1/2) = {} m is not representable ({inputs})",
                f(s),
                f(a)
            )));
        }
        if lo >= self.radius {
            return Err(Error::Unsupported(format!(
                "the smallest contact the solver covers, pi gamma/(2 mu)/1e6 = {} m (S = 1e6), is \
                 not smaller than the indenter radius R = {} m: the small-slope theory needs \
                 l << R ({inputs})",
                f(lo),
                f(self.radius)
            )));
        }
        let m = a / s;
        if m.is_nan() || m > MATERIAL_RATIO_MAX {
            return Err(Error::Unsupported(format!(
                "(2/pi) R mu (2W)^(1/2)/gamma^(3/2) = {} exceeds {} ({inputs}): every contact in \
                 the solver's range S >= 1e-6 would have A > 1e9; surface tension is negligible \
                 for this material (JKR applies)",
                f(m),
                f(MATERIAL_RATIO_MAX)
            )));
        }
        Ok(())
    }

    /// Surface tension number `S = πγ/(2μℓ)` at contact size `ℓ`.
    pub fn tension_number(&self, contact_size: f64) -> f64 {
        self.tension_length() / contact_size
    }

    /// Adhesion number `A = (2WR²/(γℓ²))^{1/2}` at contact size `ℓ`.
    pub fn adhesion_number(&self, contact_size: f64) -> f64 {
        self.adhesion_length() / contact_size
    }

    /// The contact sizes `[s/1e6, s/1e-6]` whose `S` lies in the solver's range.
    pub fn size_range(&self) -> (f64, f64) {
        let s = self.tension_length();
        (s / TENSION_RANGE.1, s / TENSION_RANGE.0)
    }

    /// `ℓ_* = 2^{1/3} ×` the JKR contact size at zero load: sphere `(9πWR²/(4μ))^{1/3}`,
    /// cylinder `(16WR²/(πμ))^{1/3}` (eqs. 11, 16).
    pub fn reference_size(&self, indenter: Indenter) -> f64 {
        let (w, r, mu) = (self.work_of_adhesion, self.radius, self.shear_modulus);
        (indenter.reference_size_coefficient() * w * r * r / mu).cbrt()
    }

    /// The load per unit `F`: sphere `16μℓ³/(3R)` (N), cylinder `πμℓ²/R` (N/m).
    pub fn load_scale(&self, indenter: Indenter, contact_size: f64) -> f64 {
        indenter.load_scale(self.shear_modulus, self.radius, contact_size)
    }

    /// The JKR pull-off force under load control (S → 0): sphere `−(3/2)πWR`, cylinder
    /// `−3(πμW²R/4)^{1/3}` (THEORY.md).
    pub fn jkr_pull_off_force(&self, indenter: Indenter) -> f64 {
        indenter.jkr_pull_off_force(self.shear_modulus, self.radius, self.work_of_adhesion)
    }

    /// The liquid-limit (`ω → ∞`) pull-off force under load control: sphere `−πWR` (at
    /// `ℓ = (R/2)(2W/γ)^{1/2}`), cylinder `−2(2γW)^{1/2}` (approached as `ℓ → 0`); see
    /// [`pull_off`].
    pub fn liquid_pull_off_force(&self, indenter: Indenter) -> f64 {
        indenter.liquid_pull_off_force(self.radius, self.surface_tension, self.work_of_adhesion)
    }
}

/// The elastocapillary number `ω = γ/(μℓ_*)`: sphere `γ (μR)^{-2/3} (9πW/4)^{-1/3}`, cylinder
/// `γ (μR)^{-2/3} (16W/π)^{-1/3}` (module docs).
pub fn omega(indenter: Indenter, material: &Material) -> f64 {
    material.surface_tension / (material.shear_modulus * material.reference_size(indenter))
}

/// The wetting angle `θ = arccos(W/γ − 1) ∈ [0, π)` (radians), from `W = γ(1 + cos θ)`.
pub fn wetting_angle(material: &Material) -> f64 {
    (material.work_of_adhesion / material.surface_tension - 1.0)
        .clamp(-1.0, 1.0)
        .acos()
}

/// The liquid asymptote of the dimensionless load at `S ≫ 1`, as `(F_p, F_h, bound)` with
/// `F = F_p + A F_h` and `|error| ≤ bound (1 + A)`:
///
/// * sphere: `F_p = (3/4)S + 2`, `F_h = −(3/4)S − 3/2`, bound `4 ln S / S`. The constants are
///   exact: with `u = u(1⁺)/X` for `1 < X ≪ S` (the pure Laplace pressure) the load functional
///   gives `1/2 − (3/4) u(1⁺) ∫_1^∞ M(T)/T dT` with `∫ M/T = −2` (tested).
/// * cylinder: `F_p = (4/π²)(S + 2 ln S + c)`, `F_h = −(4/π²)(S + 2 ln S + c − 1)`,
///   `c = −1.8301862` (identified from the solver at S = 1e6 … 1e10), bound
///   `(4/π²)(5 ln² S / S + 1e-6)`.
///
/// The bounds cover the solver's deviation from the asymptote at S = 1e6 … 1e8 (tested), the
/// relative error of `F` at the pull-off is below 1e-9 for S ≥ 1e6.
pub fn liquid_load(indenter: Indenter, tension: f64) -> (f64, f64, f64) {
    let s = tension;
    let ln_s = s.ln();
    match indenter {
        Indenter::Sphere => (0.75 * s + 2.0, -0.75 * s - 1.5, 4.0 * ln_s / s),
        Indenter::Cylinder => {
            let k = 4.0 / (PI * PI);
            let base = s + 2.0 * ln_s + CYLINDER_LIQUID_CONSTANT;
            (
                k * base,
                -k * (base - 1.0),
                k * (5.0 * ln_s * ln_s / s + 1e-6),
            )
        }
    }
}
