//! The result schema: every result the front ends print or return, as one serialisable struct.
//!
//! The CLI's `--json`, the Python objects' attributes and `as_dict()`, and the web API are all
//! generated from these structs with `serde`; none of them assembles a document by hand. Their
//! JSON Schemas ([`schema`], `schemars`) are published in `docs/schema/` and every command's
//! output is validated against them by the tests. Keys are the CLI contract: they are added,
//! never renamed. A number that is not finite (e.g. `𝓗''(0) = +∞`) is written as `null`.
//!
//! Documents are printed with sorted keys ([`to_json`]), as they always were.

use crate::error::Result;
use crate::fit::FitResult;
use crate::physical::{
    indentation_gauge, omega, stability_name, wetting_angle, Contact, ForceCurve, ForcePoint,
    Indenter, LoadSolutions, Mark, Material, Options, PullOff, Segment,
};
use crate::problem::{Condition, Geometry};
use crate::solve::Solution;
use schemars::JsonSchema;
use serde::Serialize;

/// The library's version, the `version` key of the documents.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// A document as pretty-printed JSON with sorted keys (the CLI's `--json` output).
pub fn to_json<T: Serialize>(document: &T) -> Result<String> {
    let value = serde_json::to_value(document).map_err(serialisation)?;
    serde_json::to_string_pretty(&value).map_err(serialisation)
}

/// A document as a `serde_json::Value` (for the Python bindings and the web API).
pub fn to_value<T: Serialize>(document: &T) -> Result<serde_json::Value> {
    serde_json::to_value(document).map_err(serialisation)
}

fn serialisation(e: serde_json::Error) -> crate::Error {
    crate::Error::Numerical(format!("cannot serialise the result: {e}"))
}

/// The JSON Schema of a document type, pretty-printed (what `docs/schema/*.json` holds).
pub fn schema<T: JsonSchema>() -> String {
    let s = schemars::schema_for!(T);
    serde_json::to_string_pretty(&s).unwrap_or_default()
}

/// Every published schema: `(file stem, schema)`, e.g. `("solution", …)` for
/// `docs/schema/solution.json`.
pub fn schemas() -> Vec<(&'static str, String)> {
    vec![
        ("solution", schema::<SolutionReport>()),
        ("contact", schema::<ContactReport>()),
        ("pulloff", schema::<PullOffReport>()),
        ("fit", schema::<FitReport>()),
        ("force_curve", schema::<ForceCurveReport>()),
        ("fit_force", schema::<FitForceReport>()),
        ("similarity", schema::<SimilarityReport>()),
        ("collapse", schema::<CollapseReport>()),
    ]
}

/// What was given in a dimensionless problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, JsonSchema)]
pub enum Given {
    /// The adhesion number `A` (the load `F` is computed).
    A,
    /// The load `F` (the adhesion number `A` is computed).
    F,
}

impl From<Condition> for Given {
    fn from(c: Condition) -> Given {
        match c {
            Condition::Adhesion(_) => Given::A,
            Condition::Load(_) => Given::F,
        }
    }
}

/// The units of a dimensionless solution.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct SolutionUnits {
    /// `x/l`.
    pub X: &'static str,
    /// `h R/l^2`.
    pub H: &'static str,
    /// The geometry's load unit ([`Geometry::load_unit`]).
    pub F: &'static str,
    /// `mu l/R`.
    pub stress: &'static str,
    /// `l^2/R`.
    pub indentation: &'static str,
}

/// A dimensionless solution (`elastocap cylinder|sphere --json`, Python `Solution.as_dict()`).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct SolutionReport {
    /// The geometry's name ([`Geometry::name`]).
    pub geometry: &'static str,
    /// The substrate: `{"kind": "half-space"}` or `{"kind": "layer", "thickness": T, "base":
    /// "bonded", "poisson": ν}` (`T = t/ℓ`).
    pub substrate: crate::model::Substrate,
    /// Surface tension number `S = πγ/(2μℓ)`.
    #[serde(rename = "S")]
    pub tension: f64,
    /// Adhesion number `A = (2WR²/(γℓ²))^{1/2}` (given or computed).
    #[serde(rename = "A")]
    pub adhesion: f64,
    /// Load `F` in units of the Hertz load (given or computed).
    #[serde(rename = "F")]
    pub load: f64,
    /// What was given.
    pub given: Given,
    /// Edge slope `u(1⁺) = 1 − A`.
    pub u_edge: f64,
    /// Indentation `δ = −H(0)` in units of `ℓ²/R` (gauge: `height_gauge`).
    pub indentation: f64,
    /// Estimated absolute error of `indentation`.
    pub indentation_error: f64,
    /// `H(1)`.
    pub edge_height: f64,
    /// Estimated absolute error of `edge_height`.
    pub edge_height_error: f64,
    /// Estimated absolute error of the computed number (`F` given `A`, `A` given `F`).
    pub error_estimate: f64,
    /// `error_estimate` relative to the computed number (`null` where that number is zero).
    pub relative_error_estimate: Option<f64>,
    /// The discrete solution's `|u(∞)|` (zero for the exact one).
    pub decay_residual: f64,
    /// Unknowns of the fine discretisation.
    pub unknowns: usize,
    /// The sinc step `h`.
    pub step: f64,
    /// The gauge of `H` in words.
    pub height_gauge: &'static str,
    /// Units.
    pub units: SolutionUnits,
    /// The profile file written (CLI `--profile`), if any.
    pub profile: Option<String>,
    /// The library version.
    pub version: &'static str,
}

impl SolutionReport {
    /// The report of a solution (of any [`Geometry`]: its name, load unit and gauge are data of
    /// the geometry).
    pub fn new<G: Geometry>(sol: &Solution<G>) -> SolutionReport {
        let computed = match sol.given {
            Condition::Adhesion(_) => sol.load,
            Condition::Load(_) => sol.adhesion,
        };
        SolutionReport {
            geometry: sol.geometry.name(),
            substrate: sol.geometry.substrate(),
            tension: sol.tension,
            adhesion: sol.adhesion,
            load: sol.load,
            given: sol.given.into(),
            u_edge: sol.edge_slope(),
            indentation: sol.indentation(),
            edge_height: sol.edge_height(),
            indentation_error: sol.edge_height_error(),
            edge_height_error: sol.edge_height_error(),
            error_estimate: sol.error_estimate,
            relative_error_estimate: (computed != 0.0).then(|| sol.error_estimate / computed.abs()),
            decay_residual: sol.decay_residual,
            unknowns: sol.unknowns(),
            step: sol.response().grid().step,
            height_gauge: sol.height_gauge(),
            units: SolutionUnits {
                X: "x/l",
                H: "h R/l^2",
                F: sol.geometry.load_unit(),
                stress: "mu l/R",
                indentation: "l^2/R",
            },
            profile: None,
            version: VERSION,
        }
    }
}

/// One contact of a material (a branch of `contact`): the [`Contact`] and its stability in words.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct BranchReport {
    /// The contact.
    #[serde(flatten)]
    pub contact: Contact,
    /// `"stable"` or `"unstable"` under load control.
    pub branch: &'static str,
}

impl From<&Contact> for BranchReport {
    fn from(c: &Contact) -> BranchReport {
        BranchReport {
            contact: *c,
            branch: stability_name(c.stable_load_control),
        }
    }
}

/// The material as the user gave it, with the shear modulus used.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct MaterialReport {
    /// Indenter radius `R` (m).
    pub radius: f64,
    /// The shear modulus used (Pa): given, or `E/(4(1 − ν²))`.
    pub shear_modulus: f64,
    /// Surface tension `γ` (N/m).
    pub surface_tension: f64,
    /// Work of adhesion `W` (J/m²).
    pub work_of_adhesion: f64,
    /// Young's modulus `E` (Pa), if given.
    pub youngs_modulus: Option<f64>,
    /// Poisson ratio `ν`, with Young's modulus.
    pub poisson: Option<f64>,
}

impl MaterialReport {
    /// The report of a material; `youngs` = `(E, ν)` when the modulus was given that way.
    pub fn new(m: &Material, youngs: Option<(f64, f64)>) -> MaterialReport {
        MaterialReport {
            radius: m.radius,
            shear_modulus: m.shear_modulus,
            surface_tension: m.surface_tension,
            work_of_adhesion: m.work_of_adhesion,
            youngs_modulus: youngs.map(|y| y.0),
            poisson: youngs.map(|y| y.1),
        }
    }
}

/// The units of a physical contact.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct ContactUnits {
    /// `m`.
    pub contact_size: &'static str,
    /// `m`.
    pub indentation: &'static str,
    /// `N` or `N/m`.
    pub load: &'static str,
    /// `rad`.
    pub wetting_angle: &'static str,
    /// The definition of `F` ([`Indenter::load_number_definition`]).
    pub F: &'static str,
}

/// A contact in SI units (`elastocap contact --json`, Python `contact(...)`): the selected
/// branch's keys at the top level, every branch in `branches`.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct ContactReport {
    /// The selected branch: the stable one under load control with the largest contact.
    #[serde(flatten)]
    pub selected: BranchReport,
    /// `"cylinder"` or `"sphere"`.
    pub geometry: &'static str,
    /// `"load"` or `"contact_size"`.
    pub given: &'static str,
    /// The elastocapillary number ω.
    pub omega: f64,
    /// Wetting angle θ (rad), `W = γ(1 + cos θ)`.
    pub wetting_angle: f64,
    /// θ in degrees.
    pub wetting_angle_degrees: f64,
    /// The regime in words.
    pub regime_description: &'static str,
    /// `(W/γ)^{1/2}`, which the small-slope theory assumes small.
    pub slope_parameter: f64,
    /// `ℓ/R` of the selected branch, which the small-slope theory assumes small.
    pub contact_size_ratio: f64,
    /// The warning when `(W/γ)^{1/2}` is not small.
    pub small_slope_warning: Option<String>,
    /// Every validity warning (`(W/γ)^{1/2}` or `ℓ/R` not small).
    pub validity_warnings: Vec<String>,
    /// How the indentation is referenced.
    pub indentation_gauge: String,
    /// Whether several contacts carry the load.
    pub multiple_solutions: bool,
    /// Every contact that carries the load, smallest first.
    pub branches: Vec<BranchReport>,
    /// Notes (branches outside the solver's range).
    pub notes: Vec<String>,
    /// The material.
    pub material: MaterialReport,
    /// Cylinder: the far-field reference length `L` (m).
    pub reference_length: Option<f64>,
    /// The substrate: `{"kind": "half-space"}` or `{"kind": "layer", "thickness": t (m),
    /// "base": …, "poisson": ν}`.
    pub substrate: crate::model::Substrate,
    /// Units.
    pub units: ContactUnits,
    /// The library version.
    pub version: &'static str,
}

impl ContactReport {
    /// The report of the contacts `solutions` (branch `selected` at the top level).
    pub fn new(
        indenter: Indenter,
        material: &MaterialReport,
        m: &Material,
        options: &Options,
        solutions: &LoadSolutions,
        selected: usize,
        given: &'static str,
    ) -> ContactReport {
        let c = &solutions.branches[selected];
        let theta = wetting_angle(m);
        let ratio = c.contact_size / m.radius;
        ContactReport {
            selected: c.into(),
            geometry: indenter.name(),
            given,
            omega: omega(indenter, m),
            wetting_angle: theta,
            wetting_angle_degrees: theta.to_degrees(),
            regime_description: c.regime.description(),
            slope_parameter: m.slope_parameter(),
            contact_size_ratio: ratio,
            small_slope_warning: m.small_slope_warning(),
            validity_warnings: m.validity_warnings(c.contact_size),
            indentation_gauge: indentation_gauge(indenter, options),
            multiple_solutions: solutions.branches.len() > 1,
            branches: solutions.branches.iter().map(BranchReport::from).collect(),
            notes: solutions.notes.clone(),
            material: *material,
            reference_length: options.reference_length,
            substrate: options.substrate(),
            units: ContactUnits {
                contact_size: "m",
                indentation: "m",
                load: indenter.load_unit(),
                wetting_angle: "rad",
                F: indenter.load_number_definition(),
            },
            version: VERSION,
        }
    }
}

/// A pull-off (`elastocap pulloff --json`, Python `pulloff(...)`).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct PullOffReport {
    /// `"load"` or `"displacement"`.
    pub control: &'static str,
    /// The pull-off force (N, or N/m); negative = tensile.
    pub pull_off_force: f64,
    /// Its estimated absolute error.
    pub pull_off_force_error: f64,
    /// `pull_off_force_error / |pull_off_force|`.
    pub relative_error: f64,
    /// The contact size at pull-off (m).
    pub contact_size_at_pull_off: f64,
    /// Its estimated absolute error (m).
    pub contact_size_error: f64,
    /// The indentation at pull-off (m), where computed.
    pub indentation_at_pull_off: Option<f64>,
    /// Its estimated absolute error (m), where computed.
    pub indentation_at_pull_off_error: Option<f64>,
    /// `S` at pull-off (`null` if infinite).
    #[serde(rename = "S")]
    #[schemars(with = "Option<f64>")]
    pub tension_number: f64,
    /// `A` at pull-off (`null` if infinite).
    #[serde(rename = "A")]
    #[schemars(with = "Option<f64>")]
    pub adhesion_number: f64,
    /// `F` at pull-off (`null` if not finite).
    #[serde(rename = "F")]
    #[schemars(with = "Option<f64>")]
    pub load_number: f64,
    /// The elastocapillary number ω.
    pub omega: f64,
    /// The JKR pull-off force under load control.
    pub jkr_pull_off_force: f64,
    /// `pull_off_force / |jkr_pull_off_force|`.
    pub ratio_to_jkr: f64,
    /// Whether the liquid asymptote gave the load (beyond `S = 1e6`).
    pub liquid_asymptote: bool,
    /// `N` or `N/m`.
    pub load_unit: &'static str,
    /// `"cylinder"` or `"sphere"`.
    pub geometry: &'static str,
    /// The liquid-limit pull-off force.
    pub liquid_pull_off_force: f64,
    /// Wetting angle θ (rad).
    pub wetting_angle: f64,
    /// `(W/γ)^{1/2}`, which the small-slope theory assumes small.
    pub slope_parameter: f64,
    /// `ℓ/R` at pull-off, which the small-slope theory assumes small.
    pub contact_size_ratio: f64,
    /// Every validity warning (`(W/γ)^{1/2}` or `ℓ/R` not small).
    pub validity_warnings: Vec<String>,
    /// The material.
    pub material: MaterialReport,
    /// Cylinder: the far-field reference length `L` (m).
    pub reference_length: Option<f64>,
    /// The substrate (as in [`ContactReport::substrate`]).
    pub substrate: crate::model::Substrate,
    /// The library version.
    pub version: &'static str,
}

impl PullOffReport {
    /// The report of a pull-off.
    pub fn new(
        indenter: Indenter,
        material: &MaterialReport,
        m: &Material,
        options: &Options,
        p: &PullOff,
    ) -> PullOffReport {
        PullOffReport {
            control: p.control.name(),
            pull_off_force: p.force,
            pull_off_force_error: p.force_error,
            relative_error: p.force_error / p.force.abs(),
            contact_size_at_pull_off: p.contact_size,
            contact_size_error: p.contact_size_error,
            indentation_at_pull_off: p.indentation,
            indentation_at_pull_off_error: p.indentation_error,
            tension_number: p.tension_number,
            adhesion_number: p.adhesion_number,
            load_number: p.load_number,
            omega: p.omega,
            jkr_pull_off_force: p.jkr_force,
            ratio_to_jkr: p.force / p.jkr_force.abs(),
            liquid_asymptote: p.liquid_asymptote,
            load_unit: indenter.load_unit(),
            geometry: indenter.name(),
            liquid_pull_off_force: m.liquid_pull_off_force(indenter),
            wetting_angle: wetting_angle(m),
            slope_parameter: m.slope_parameter(),
            contact_size_ratio: p.contact_size / m.radius,
            validity_warnings: m.validity_warnings(p.contact_size),
            material: *material,
            reference_length: options.reference_length,
            substrate: options.substrate(),
            version: VERSION,
        }
    }
}

/// The units of a force–indentation curve.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct ForceCurveUnits {
    /// `m`.
    pub indentation: &'static str,
    /// `N` or `N/m`.
    pub force: &'static str,
    /// `m`.
    pub contact_size: &'static str,
    /// `N/m` or `N/m^2` (the stiffness `df/dδ`).
    pub stiffness: &'static str,
    /// The definition of `F` ([`Indenter::load_number_definition`]).
    pub F: &'static str,
}

/// A force–indentation curve (`elastocap force-curve --json`, Python `force_curve(...)`;
/// [`crate::physical::force_curve`]).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct ForceCurveReport {
    /// `"cylinder"` or `"sphere"`.
    pub geometry: &'static str,
    /// The points, ordered by contact size (along the family).
    pub points: Vec<ForcePoint>,
    /// The segments of monotone `δ(ℓ)`, smallest contacts first.
    pub segments: Vec<Segment>,
    /// The pull-off and jump-in points.
    pub marks: Vec<Mark>,
    /// The requested indentations (m), equally spaced.
    pub indentations: Vec<f64>,
    /// What was not computed, in words.
    pub notes: Vec<String>,
    /// The elastocapillary number ω (`null` without adhesion, W = 0).
    #[schemars(with = "Option<f64>")]
    pub omega: f64,
    /// `(W/γ)^{1/2}`, which the small-slope theory assumes small.
    pub slope_parameter: f64,
    /// The largest `ℓ/R` of the points, which the small-slope theory assumes small.
    pub contact_size_ratio: f64,
    /// Every validity warning (`(W/γ)^{1/2}` or the largest `ℓ/R` not small).
    pub validity_warnings: Vec<String>,
    /// How the indentation is referenced.
    pub indentation_gauge: String,
    /// The material.
    pub material: MaterialReport,
    /// Cylinder: the far-field reference length `L` (m).
    pub reference_length: Option<f64>,
    /// The substrate (as in [`ContactReport::substrate`]).
    pub substrate: crate::model::Substrate,
    /// Units.
    pub units: ForceCurveUnits,
    /// The plot files, with `--plot` (else `null`).
    pub plot: Option<PlotFiles>,
    /// The library version.
    pub version: &'static str,
}

impl ForceCurveReport {
    /// The report of a force–indentation curve.
    pub fn new(
        indenter: Indenter,
        material: &MaterialReport,
        m: &Material,
        options: &Options,
        c: &ForceCurve,
    ) -> ForceCurveReport {
        let largest = c.points.iter().map(|p| p.contact_size).fold(0.0, f64::max);
        ForceCurveReport {
            geometry: indenter.name(),
            points: c.points.clone(),
            segments: c.segments.clone(),
            marks: c.marks.clone(),
            indentations: c.indentations.clone(),
            notes: c.notes.clone(),
            omega: omega(indenter, m),
            slope_parameter: m.slope_parameter(),
            contact_size_ratio: largest / m.radius,
            validity_warnings: m.validity_warnings(largest),
            indentation_gauge: indentation_gauge(indenter, options),
            material: *material,
            reference_length: options.reference_length,
            substrate: options.substrate(),
            units: ForceCurveUnits {
                indentation: "m",
                force: indenter.load_unit(),
                contact_size: "m",
                stiffness: match indenter {
                    Indenter::Sphere => "N/m",
                    Indenter::Cylinder => "N/m^2",
                },
                F: indenter.load_number_definition(),
            },
            plot: None,
            version: VERSION,
        }
    }
}

/// The plot files written by `--plot`.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct PlotFiles {
    /// The SVG master.
    pub svg: String,
    /// The PNG rendering.
    pub png: String,
}

/// Two fitted parameters and their correlation (`strong_correlations` of a fit).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct CorrelationReport {
    /// The two parameters, in the order of `parameters`.
    pub parameters: [&'static str; 2],
    /// Their correlation.
    pub correlation: f64,
}

/// A fit of measured contacts (`elastocap fit --json`, Python `fit(...)`).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct FitReport {
    /// `"cylinder"` or `"sphere"`.
    pub geometry: &'static str,
    /// Indenter radius `R` (m).
    pub radius: f64,
    /// Number of data points.
    pub points: usize,
    /// Fitted `μ` (Pa).
    pub shear_modulus: f64,
    /// Its standard error.
    pub shear_modulus_error: Option<f64>,
    /// Fitted `W` (J/m²).
    pub work_of_adhesion: f64,
    /// Its standard error.
    pub work_of_adhesion_error: Option<f64>,
    /// `γ` (N/m), fitted or fixed.
    pub surface_tension: f64,
    /// Its standard error (`null` when fixed).
    pub surface_tension_error: Option<f64>,
    /// Whether `γ` was fixed.
    pub surface_tension_fixed: bool,
    /// The fitted parameters, in the order of `correlation`.
    pub parameters: Vec<&'static str>,
    /// Correlation matrix of the parameters.
    pub correlation: Vec<Vec<f64>>,
    /// RMS load residual.
    pub load_rms: f64,
    /// RMS indentation residual.
    pub indentation_rms: Option<f64>,
    /// Load residuals `f(ℓ_i) − P_i`.
    pub load_residuals: Vec<f64>,
    /// Indentation residuals, if measured.
    pub indentation_residuals: Option<Vec<f64>>,
    /// ω of the fitted material.
    pub omega: f64,
    /// Wetting angle θ (rad) of the fitted material.
    pub wetting_angle: f64,
    /// Residual evaluations of the optimiser.
    pub evaluations: usize,
    /// Warnings (also those of `undetermined_parameters`, of an improbable χ² and of a scatter
    /// that grows with the load).
    pub warnings: Vec<String>,
    /// The scatter model of the weights: `"absolute"` (the same at every point, unweighted),
    /// `"relative"` (proportional to the model value) or `"error_bars"` (the data's error
    /// columns, a χ² fit).
    pub scatter: &'static str,
    /// The method of the standard errors and correlations: `"classical"` (`s² (JᵀWJ)⁻¹`),
    /// `"hc3"` (the heteroscedasticity-consistent sandwich) or `"error_bars"` (`(JᵀWJ)⁻¹`, the
    /// error bars as the standard deviations).
    pub covariance: &'static str,
    /// The error-bar columns that weighted the fit (empty without).
    pub error_columns: Vec<&'static str>,
    /// Degrees of freedom: residuals minus fitted parameters.
    pub dof: usize,
    /// With error bars: χ² at the optimum.
    pub chi2: Option<f64>,
    /// With error bars: χ²/dof.
    pub chi2_per_dof: Option<f64>,
    /// With error bars: the probability of a χ² at least this large.
    pub chi2_p_value: Option<f64>,
    /// Without error bars: the estimated scale of the load scatter (N or N/m for `"absolute"`,
    /// a fraction of the load for `"relative"`).
    pub load_scatter: Option<f64>,
    /// The same for the indentation (m, or a fraction), if measured.
    pub indentation_scatter: Option<f64>,
    /// The standard deviation of each load that the fit assumed (N or N/m).
    pub load_sigma: Vec<f64>,
    /// The same for the indentations (m), if measured.
    pub indentation_sigma: Option<Vec<f64>>,
    /// The parameters the data do not determine (relative standard error above 100 %); each
    /// also has a warning.
    pub undetermined_parameters: Vec<&'static str>,
    /// The pairs of parameters correlated above 0.99 in magnitude: the data determine mainly a
    /// combination of the two (their standard errors are the marginal ones, and rest on a
    /// linearisation that a nearly flat valley strains); each also has a warning.
    pub strong_correlations: Vec<CorrelationReport>,
    /// `"absolute"` scatter: the p-value of Glejser's test of a load scatter that grows with the
    /// load (`|residual|` against `|model load|`; below 0.01: a warning).
    pub heteroscedasticity_p_value: Option<f64>,
    /// Reweighting passes (relative scatter, or error bars of the contact size).
    pub reweightings: usize,
    /// The plot files, if written.
    pub plot: Option<PlotFiles>,
    /// The substrate of the model: `{"kind": "half-space"}` or `{"kind": "layer", "thickness":
    /// t (m), "base": …, "poisson": ν}` (as in [`ContactReport::substrate`]).
    pub substrate: crate::model::Substrate,
    /// The library version.
    pub version: &'static str,
}

impl FitReport {
    /// The report of a fit of `points` data with `γ` fixed or not.
    pub fn new(
        indenter: Indenter,
        radius: f64,
        points: usize,
        surface_tension_fixed: bool,
        r: &FitResult,
    ) -> FitReport {
        let est = |name: &str| {
            r.parameters
                .iter()
                .find(|e| e.name == name)
                .map(|e| e.standard_error)
        };
        let m = &r.material;
        FitReport {
            geometry: indenter.name(),
            radius,
            points,
            shear_modulus: m.shear_modulus,
            shear_modulus_error: est("shear_modulus"),
            work_of_adhesion: m.work_of_adhesion,
            work_of_adhesion_error: est("work_of_adhesion"),
            surface_tension: m.surface_tension,
            surface_tension_error: est("surface_tension"),
            surface_tension_fixed,
            parameters: r.parameters.iter().map(|e| e.name).collect(),
            correlation: r.correlation.clone(),
            load_rms: r.load_rms,
            indentation_rms: r.indentation_rms,
            load_residuals: r.load_residuals.clone(),
            indentation_residuals: r.indentation_residuals.clone(),
            omega: omega(indenter, m),
            wetting_angle: wetting_angle(m),
            evaluations: r.evaluations,
            warnings: r.warnings.clone(),
            scatter: r.scatter.name(),
            covariance: r.covariance.name(),
            error_columns: r.error_columns.clone(),
            dof: r.dof,
            chi2: r.chi2,
            chi2_per_dof: r.chi2.map(|x| x / r.dof as f64),
            chi2_p_value: r.chi2_p_value,
            load_scatter: r.load_scatter,
            indentation_scatter: r.indentation_scatter,
            load_sigma: r.load_sigma.clone(),
            indentation_sigma: r.indentation_sigma.clone(),
            undetermined_parameters: r.undetermined.clone(),
            strong_correlations: r
                .strong_correlations
                .iter()
                .map(|&(a, b, correlation)| CorrelationReport {
                    parameters: [a, b],
                    correlation,
                })
                .collect(),
            heteroscedasticity_p_value: r.heteroscedasticity_p_value,
            reweightings: r.reweightings,
            plot: None,
            substrate: r.substrate,
            version: VERSION,
        }
    }
}

/// One fit of a force–indentation curve (the `elastocapillary`, `hertz` and `jkr` objects of
/// `elastocap fit-force --json`).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct ForceFitReport {
    /// `"elastocapillary"`, `"hertz"` (`γ = W = 0`) or `"jkr"` (`γ = 0`).
    pub model: &'static str,
    /// Fitted `μ` (Pa).
    pub shear_modulus: f64,
    /// Its standard error.
    pub shear_modulus_error: Option<f64>,
    /// `E = 4(1 − ν²)μ` (Pa) with the report's `poisson`.
    pub youngs_modulus: f64,
    /// Its standard error.
    pub youngs_modulus_error: Option<f64>,
    /// `γ` (N/m): fitted, fixed, or 0 (Hertz, JKR).
    pub surface_tension: f64,
    /// Its standard error (`null` unless fitted).
    pub surface_tension_error: Option<f64>,
    /// Whether `γ` was fixed (`false` for Hertz and JKR, where it is 0 by the model).
    pub surface_tension_fixed: bool,
    /// `W` (J/m²): fitted, fixed, or 0 (Hertz).
    pub work_of_adhesion: f64,
    /// Its standard error (`null` unless fitted).
    pub work_of_adhesion_error: Option<f64>,
    /// Whether `W` was fixed.
    pub work_of_adhesion_fixed: bool,
    /// The contact point `δ₀` (m, in the data's indentation; the model indentation is
    /// `δ − δ₀`).
    pub contact_point: f64,
    /// Its standard error (m).
    pub contact_point_error: Option<f64>,
    /// The fitted parameters, in the order of `correlation`.
    pub parameters: Vec<&'static str>,
    /// Correlation matrix of the parameters.
    pub correlation: Vec<Vec<f64>>,
    /// Model forces at the data (N).
    pub model_force: Vec<f64>,
    /// Residuals `f_i − P_i` (N).
    pub residuals: Vec<f64>,
    /// Contact radius of each point (m; 0 off contact).
    pub contact_size: Vec<f64>,
    /// Number of points in contact.
    pub in_contact: usize,
    /// RMS residual (N).
    pub rms: f64,
    /// Estimated force scatter `(Σ r²/(m − p))^{1/2}` (N).
    pub force_scatter: f64,
    /// `Σ r²` (N²).
    pub residual_sum_of_squares: f64,
    /// Degrees of freedom `m − p`.
    pub dof: usize,
    /// Akaike's criterion `m ln(Σ r²/m) + 2p` (lower is better; compare the models).
    pub aic: f64,
    /// Residual evaluations of the optimiser.
    pub evaluations: usize,
    /// The gradient test at the optimum: the largest cosine between the residual and a column
    /// of the Jacobian (at most 1e-6).
    pub gradient_cosine: f64,
    /// Parameters the data do not determine (relative standard error above 100 %; the contact
    /// point relative to the indentation span); each also has a warning.
    pub undetermined_parameters: Vec<&'static str>,
    /// Pairs of parameters correlated above 0.99 in magnitude; each also has a warning.
    pub strong_correlations: Vec<CorrelationReport>,
    /// Warnings.
    pub warnings: Vec<String>,
}

impl ForceFitReport {
    /// The report of one fit, Young's modulus with Poisson ratio `poisson`.
    pub fn new(f: &crate::fit_force::ForceFit, poisson: f64) -> ForceFitReport {
        let est = |name: &str| f.estimate(name).map(|e| e.standard_error);
        let e_of = |mu: f64| crate::fit_force::youngs_modulus(mu, poisson);
        let v = &f.values;
        ForceFitReport {
            model: f.model.name(),
            shear_modulus: v.shear_modulus,
            shear_modulus_error: est("shear_modulus"),
            youngs_modulus: e_of(v.shear_modulus),
            youngs_modulus_error: est("shear_modulus").map(e_of),
            surface_tension: v.surface_tension,
            surface_tension_error: est("surface_tension"),
            surface_tension_fixed: f.fixed.contains(&"surface_tension"),
            work_of_adhesion: v.work_of_adhesion,
            work_of_adhesion_error: est("work_of_adhesion"),
            work_of_adhesion_fixed: f.fixed.contains(&"work_of_adhesion"),
            contact_point: v.contact_point,
            contact_point_error: est("contact_point"),
            parameters: f.parameters.iter().map(|e| e.name).collect(),
            correlation: f.correlation.clone(),
            model_force: f.model_force.clone(),
            residuals: f.residuals.clone(),
            contact_size: f.contact_size.clone(),
            in_contact: f.in_contact,
            rms: f.rms,
            force_scatter: f.force_scatter,
            residual_sum_of_squares: f.residual_sum_of_squares,
            dof: f.dof,
            aic: f.aic,
            evaluations: f.evaluations,
            gradient_cosine: f.gradient_cosine,
            undetermined_parameters: f.undetermined.clone(),
            strong_correlations: f
                .strong_correlations
                .iter()
                .map(|&(a, b, correlation)| CorrelationReport {
                    parameters: [a, b],
                    correlation,
                })
                .collect(),
            warnings: f.warnings.clone(),
        }
    }
}

/// A fit of a force–indentation curve (`elastocap fit-force --json`, Python `fit_force(...)`):
/// the elastocapillary fit and the Hertz and JKR fits of the same data beside it.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct FitForceReport {
    /// `"sphere"`.
    pub geometry: &'static str,
    /// Indenter radius `R` (m).
    pub radius: f64,
    /// The segment fitted: `"approach"` or `"retract"`.
    pub segment: &'static str,
    /// Number of data points (of the segment).
    pub points: usize,
    /// The Poisson ratio of the reported Young's moduli.
    pub poisson: f64,
    /// The data's indentations (m).
    pub indentation: Vec<f64>,
    /// The data's forces (N).
    pub force: Vec<f64>,
    /// The elastocapillary fit.
    pub elastocapillary: ForceFitReport,
    /// The Hertz fit (`γ = W = 0`), `null` if it failed (see `notes`).
    pub hertz: Option<ForceFitReport>,
    /// The JKR fit (`γ = 0`), `null` if it failed or is the Hertz fit (`W = 0` fixed).
    pub jkr: Option<ForceFitReport>,
    /// `μ_Hertz/μ − 1` and `μ_JKR/μ − 1`: the bias of the modulus when surface tension is
    /// ignored (`null` without that fit).
    pub shear_modulus_bias: ModelBias,
    /// What was not computed, in words.
    pub notes: Vec<String>,
    /// The plot files, if written.
    pub plot: Option<PlotFiles>,
    /// The library version.
    pub version: &'static str,
}

/// The relative bias of a parameter of the Hertz and JKR fits against the elastocapillary fit.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct ModelBias {
    /// Hertz over elastocapillary, minus 1.
    pub hertz: Option<f64>,
    /// JKR over elastocapillary, minus 1.
    pub jkr: Option<f64>,
}

impl FitForceReport {
    /// The report of a fit of `data`.
    pub fn new(
        data: &crate::fit_force::ForceData,
        r: &crate::fit_force::FitForceResult,
    ) -> FitForceReport {
        let mu = r.elastocapillary.values.shear_modulus;
        let bias = |f: &Option<crate::fit_force::ForceFit>| {
            f.as_ref().map(|f| f.values.shear_modulus / mu - 1.0)
        };
        FitForceReport {
            geometry: Indenter::Sphere.name(),
            radius: r.radius,
            segment: r.segment.name(),
            points: data.force.len(),
            poisson: r.poisson,
            indentation: data.indentation.clone(),
            force: data.force.clone(),
            elastocapillary: ForceFitReport::new(&r.elastocapillary, r.poisson),
            hertz: r.hertz.as_ref().map(|f| ForceFitReport::new(f, r.poisson)),
            jkr: r.jkr.as_ref().map(|f| ForceFitReport::new(f, r.poisson)),
            shear_modulus_bias: ModelBias {
                hertz: bias(&r.hertz),
                jkr: bias(&r.jkr),
            },
            notes: r.notes.clone(),
            plot: None,
            version: VERSION,
        }
    }
}

/// The similarity function at given ζ (`elastocap similarity --json`).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
#[allow(non_snake_case)]
pub struct SimilarityReport {
    /// ζ = (X − 1)/S.
    pub zeta: Vec<f64>,
    /// 𝓗(ζ).
    pub H: Vec<f64>,
    /// 𝓗'(ζ).
    pub H1: Vec<f64>,
    /// 𝓗''(ζ) (`null` at ζ = 0, where it is +∞).
    pub H2: Vec<Option<f64>>,
    /// `c = 1 − γ_E − ln π` of `𝓗'' ≈ −ln ζ + c`.
    pub log_constant: f64,
    /// `lim −π ζ^{1/2} 𝓗'(ζ)` (computed: 1).
    pub asymptote_coefficient: f64,
    /// The equation, in words.
    pub equation: &'static str,
}

impl SimilarityReport {
    /// The report of `values`.
    pub fn new(values: &[crate::similarity::SimilarityValues]) -> SimilarityReport {
        SimilarityReport {
            zeta: values.iter().map(|v| v.zeta).collect(),
            H: values.iter().map(|v| v.h).collect(),
            H1: values.iter().map(|v| v.h1).collect(),
            H2: values
                .iter()
                .map(|v| v.h2.is_finite().then_some(v.h2))
                .collect(),
            log_constant: crate::similarity::log_constant(),
            asymptote_coefficient: crate::similarity::asymptote_coefficient(),
            equation: "H''(zeta) = -PV int_0^inf H'(z)/(z - zeta) dz, H'(0) = -1 (paper eq. 13)",
        }
    }
}

/// The summary of a collapse onto 𝓗 (`elastocap collapse --json`).
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[schemars(deny_unknown_fields)]
pub struct CollapseReport {
    /// `"cylinder"` or `"sphere"`.
    pub geometry: &'static str,
    /// `S`.
    #[serde(rename = "S")]
    pub tension: f64,
    /// `A`.
    #[serde(rename = "A")]
    pub adhesion: f64,
    /// `F`.
    #[serde(rename = "F")]
    pub load: f64,
    /// Number of ζ.
    pub points: usize,
    /// `max |S(u' − 1)/A − 𝓗''|`.
    pub max_stress_deviation: f64,
    /// `max |S u'/A − 𝓗''|` (the paper's eq. 14 form).
    pub max_paper_stress_deviation: f64,
    /// `max |(u − X)/A − 𝓗'|`.
    pub max_slope_deviation: f64,
    /// Largest numerical error of the scaled stress.
    pub max_stress_error: f64,
    /// Largest numerical error of the scaled slope.
    pub max_slope_error: f64,
    /// The CSV file written (`--out`), if any.
    pub out: Option<String>,
}

impl CollapseReport {
    /// The summary of `data`.
    pub fn new(data: &crate::CollapseData) -> CollapseReport {
        CollapseReport {
            geometry: data.geometry,
            tension: data.tension,
            adhesion: data.adhesion,
            load: data.load,
            points: data.points.len(),
            max_stress_deviation: data.max_stress_deviation,
            max_paper_stress_deviation: data.max_paper_stress_deviation,
            max_slope_deviation: data.max_slope_deviation,
            max_stress_error: data.max_stress_error,
            max_slope_error: data.max_slope_error,
            out: None,
        }
    }
}
