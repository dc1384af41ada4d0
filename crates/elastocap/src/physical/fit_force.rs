//! Least-squares fit of a measured force–indentation curve (AFM colloidal probe, nanoindenter;
//! issue 14) to the elastocapillary contact of a sphere: the shear modulus `μ`, the surface
//! tension `γ` (unless fixed), the work of adhesion `W` (unless fixed, e.g. `W = 0` for an
//! approach curve) and the contact point `δ₀`, with the Hertz (`γ = W = 0`) and JKR (`γ = 0`)
//! fits of the same data beside it.
//!
//! **Model.** The measured indentation `δ_i` is shifted by the contact point, `d_i = δ_i − δ₀`.
//! Along the family of contacts of the material, parametrised by the contact radius `ℓ`,
//!
//! $$ f(ℓ) = F\,\frac{16μℓ^3}{3R},\quad F = F_p(S) + A F_h(S),\qquad
//!    δ(ℓ) = \frac{ℓ^2}{R}\big(δ_p(S) + A δ_h(S)\big),\qquad
//!    S = \frac{πγ}{2μℓ},\quad A = \Big(\frac{2WR^2}{γℓ^2}\Big)^{1/2} $$
//!
//! (module docs of [`crate::physical`]). The model force of point `i` is `f(ℓ_i)` with `ℓ_i` the
//! root of `δ(ℓ_i) = d_i` on the branch the segment follows ([`CurveSegment`]): the stable branch
//! under displacement control (`dδ/dℓ > 0`, the largest contacts), which starts at the minimum
//! `δ_c` of `δ(ℓ)` (the pull-off under displacement control; without adhesion `δ → 0⁺` as
//! `ℓ → 0`). *Approach:* the tip touches the flat surface at `d = 0` (no long-range forces):
//! force 0 for `d < 0`, the stable branch for `d ≥ 0` (with adhesion the contact jumps in at
//! `d = 0`). *Retract:* the stable branch down to `δ_c`, force 0 below (the tip is off).
//!
//! The universal functions `F_p, F_h, δ_p, δ_h` of `S` and their `d/d ln S` come from the
//! load–contact fit's [`ResponseTable`] (Chebyshev panels in `ln S`, `S ∈ [1e-6, 1e6]`); no
//! solver runs per data point. The root `ℓ_i` is found by a safeguarded Newton iteration in
//! `ln ℓ` on a bracket of the branch (a scan of `δ` in steps of 0.1 in `ln ℓ` from above the
//! largest `d_i` down to `δ_c`, located as the root of `dδ/dℓ`, or to the smallest `d_i`).
//!
//! **Derivatives** (analytic, by implicit differentiation of `δ(ℓ_i; q) = d_i`, tested against
//! finite differences): for a material parameter `q ∈ {ln μ, ln W, ln γ}`
//!
//! $$ \frac{df_i}{dq} = \frac{∂f}{∂q}\Big|_ℓ − \frac{∂f/∂ℓ}{∂δ/∂ℓ}\,\frac{∂δ}{∂q}\Big|_ℓ,
//!    \qquad \frac{df_i}{dδ₀} = −\frac{∂f/∂ℓ}{∂δ/∂ℓ} = −k_i, $$
//!
//! `k_i` the contact stiffness; a point off contact has force 0 and derivative 0.
//!
//! **Limits** (γ → 0 lies outside the table; both are analytic here):
//!
//! * Hertz (`γ = W = 0`): `f = (16/3) μ R^{1/2} d^{3/2}` for `d > 0`, else 0; parameters
//!   `μ, δ₀`.
//! * JKR (`γ = 0`), parametric in the contact radius `a`:
//!   `f = 16μa³/(3R) − (32πWμa³)^{1/2}`, `δ = a²/R − (πWa/(2μ))^{1/2}`; with `x = a^{1/2}`,
//!   `δ = x⁴/R − c x`, `c = (πW/(2μ))^{1/2}`, convex in `x`: the stable branch is `x > x_c`,
//!   `x_c³ = cR/4`, down to `δ_c = −(3/4) c x_c`; segments as above. Parameters `μ, W, δ₀` (`W`
//!   fixed when it is fixed for the elastocapillary fit; with `W = 0` fixed, JKR is Hertz and is
//!   not repeated).
//!
//! **Fit.** Unweighted least squares in the force (the same unknown scatter at every point; the
//! indentation is taken as the controlled variable), by the Levenberg–Marquardt implementation
//! of the `levenberg-marquardt` crate in `ln μ, ln W, ln γ` and `δ₀` (scaled by the indentation
//! span of the data). Hertz starts from the linearisation `P^{2/3} = (16μR^{1/2}/3)^{2/3}(δ − δ₀)`
//! over the loaded points, JKR from Hertz, the elastocapillary fit from JKR (from Hertz if no
//! run from JKR converges) with, for a free `γ`, several starts spread so that `S` at the
//! typical contact `(R · span)^{1/2}` runs over 0.03 … 3; the best converged run is kept. A run that does not converge is an error,
//! never a silent result: converged means MINPACK's tests, or no further improvement at a point
//! whose gradient `Jᵀr` vanishes to rounding ([`crate::fit`]'s test).
//!
//! **Errors.** The classical covariance `s² (JᵀJ)⁻¹`, `s² = |r|²/(m − p)`, at the verified
//! optimum; standard errors of `μ, W, γ` are `μ σ_{ln μ}` (and so on), of `δ₀` its own. As in
//! [`crate::fit`], a parameter whose relative standard error exceeds 100 % is listed in
//! [`ForceFit::undetermined`] (for `δ₀`: relative to the indentation span of the data), a pair
//! whose correlation exceeds 0.99 in magnitude in [`ForceFit::strong_correlations`], each with a
//! warning; a singular `JᵀJ` is an error. A best fit with `W > 2γ` (no material) is an error
//! for the elastocapillary fit.
//!
//! **Coverage** (`tests/fit_force.rs`): over 100 seeded noisy synthetic curves the true `μ, γ,
//! W, δ₀` lie within the reported 2σ in 90–99 % of the fits.

use crate::error::{Error, Result};
use crate::fit::statistics;
use crate::fit::{model_point, Estimate, ResponseTable};
use crate::model::Indenter;
use crate::numerics::roots::brent_root;
use crate::physical::table::{Column, DataTable, Delimiter};
use crate::problem::TENSION_RANGE;
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};
use std::f64::consts::PI;

/// The segment of a force–indentation curve that is fitted (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum CurveSegment {
    /// Pushing in: force 0 before contact (`d < 0`), the stable branch after.
    #[default]
    Approach,
    /// Pulling back: the stable branch down to its pull-off minimum of `δ`, force 0 beyond.
    Retract,
}

impl CurveSegment {
    /// `"approach"` or `"retract"`.
    pub fn name(self) -> &'static str {
        match self {
            CurveSegment::Approach => "approach",
            CurveSegment::Retract => "retract",
        }
    }
}

impl std::str::FromStr for CurveSegment {
    type Err = Error;

    /// `"approach"` or `"retract"` (case-insensitive, trimmed).
    fn from_str(s: &str) -> Result<CurveSegment> {
        match s.trim().to_lowercase().as_str() {
            "approach" => Ok(CurveSegment::Approach),
            "retract" => Ok(CurveSegment::Retract),
            _ => Err(Error::InvalidName {
                name: "segment",
                value: s.to_string(),
                expected: "approach, retract".into(),
            }),
        }
    }
}

/// A measured force–indentation curve (one segment), SI units.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ForceData {
    /// Indentations `δ_i` (m), positive into the solid, relative to an arbitrary origin (the
    /// contact point `δ₀` is fitted).
    pub indentation: Vec<f64>,
    /// Forces `P_i` (N), positive = compressive.
    pub force: Vec<f64>,
    /// The line of each point in the source (1-based), if read from a table.
    pub lines: Option<Vec<usize>>,
}

/// How [`read_force_data`] reads a table.
#[derive(Clone, Debug, PartialEq)]
pub struct ForceColumns {
    /// The indentation column: a header name, or a 1-based column number (default
    /// `indentation`).
    pub indentation: String,
    /// The force column: a header name, or a 1-based column number (default `force`).
    pub force: String,
    /// Multiplies the indentations to metres (e.g. 1e-9 for nm).
    pub indentation_scale: f64,
    /// Multiplies the forces to newtons (e.g. 1e-9 for nN).
    pub force_scale: f64,
}

impl Default for ForceColumns {
    fn default() -> ForceColumns {
        ForceColumns {
            indentation: "indentation".into(),
            force: "force".into(),
            indentation_scale: 1.0,
            force_scale: 1.0,
        }
    }
}

/// Reads one segment of a force–indentation curve from a table ([`crate::physical::table`]:
/// CSV, tab- or semicolon-separated, `#` comments, a header line). The columns are named by
/// [`ForceColumns`] (a header name, or a 1-based number). The segment: with a column `segment`
/// (values `approach` or `retract`, case-insensitive), its rows; without, the table split at the
/// largest indentation (the rows up to it are the approach, from it the retract), and then the
/// indentation must increase (weakly) along the approach and decrease along the retract (a file
/// of several curves needs a `segment` column). Errors ([`Error::InvalidData`], with line and
/// column where they apply): no header, missing columns, cells that are not finite numbers, a
/// `segment` value that is neither, a segment with no rows, a non-monotone indentation.
pub fn read_force_data(
    text: &str,
    name: &str,
    columns: &ForceColumns,
    segment: CurveSegment,
) -> Result<ForceData> {
    let table = DataTable::parse(text, name, Delimiter::Auto)?;
    let resolve = |spec: &str, flag: &str| -> Result<String> {
        if table.column_index(spec)?.is_some() {
            return Ok(spec.to_string());
        }
        if let Ok(k) = spec.trim().parse::<usize>() {
            let header = table.header();
            if k >= 1 && k <= header.len() {
                return Ok(header[k - 1].clone());
            }
            return Err(table.error(
                Some(table.header_line()),
                None,
                format!(
                    "{flag} column {k} does not exist: the header has {} columns ({})",
                    header.len(),
                    header.join(", ")
                ),
            ));
        }
        Ok(spec.to_string())
    };
    let ind_name = resolve(&columns.indentation, "indentation")?;
    let force_name = resolve(&columns.force, "force")?;
    let values = table.columns(&[Column::required(&ind_name), Column::required(&force_name)])?;
    let ind: Vec<f64> = values[0].clone().unwrap_or_default();
    let force: Vec<f64> = values[1].clone().unwrap_or_default();
    let lines = table.lines();
    let ind_col = table.column_index(&ind_name)?;
    if table.is_empty() {
        return Err(table.error(
            None,
            None,
            "no data rows after the header (needs a force-indentation curve)".into(),
        ));
    }
    let keep: Vec<usize> = match table.column_index("segment")? {
        Some(col) => {
            let mut rows = Vec::new();
            for (r, cell) in table.cells(col).into_iter().enumerate() {
                let s: CurveSegment = cell.parse().map_err(|_| {
                    table.error(
                        Some(lines[r]),
                        Some(col),
                        format!(
                            "'{}' is not a segment (expected approach or retract)",
                            cell.chars().take(40).collect::<String>()
                        ),
                    )
                })?;
                if s == segment {
                    rows.push(r);
                }
            }
            if rows.is_empty() {
                return Err(table.error(
                    None,
                    Some(col),
                    format!(
                        "no row has segment {} (the segment flag matches no data)",
                        segment.name()
                    ),
                ));
            }
            rows
        }
        None => {
            // split at the largest indentation (the first of equal maxima)
            let imax = (0..ind.len()).fold(0, |b, i| if ind[i] > ind[b] { i } else { b });
            let rows: Vec<usize> = match segment {
                CurveSegment::Approach => (0..=imax).collect(),
                CurveSegment::Retract => (imax..ind.len()).collect(),
            };
            if rows.len() < 2 && ind.len() >= 2 {
                return Err(table.error(
                    Some(lines[imax]),
                    ind_col,
                    format!(
                        "no {} data: without a segment column the curve is split at its largest \
                         indentation, which is in the {} row (the segment flag matches no data)",
                        segment.name(),
                        if imax == 0 { "first" } else { "last" }
                    ),
                ));
            }
            for w in rows.windows(2) {
                let (a, b) = (w[0], w[1]);
                let wrong = match segment {
                    CurveSegment::Approach => ind[b] < ind[a],
                    CurveSegment::Retract => ind[b] > ind[a],
                };
                if wrong {
                    return Err(table.error(
                        Some(lines[b]),
                        ind_col,
                        format!(
                            "the indentation {} after {} (line {}) within the {} segment: \
                             without a segment column the curve is split at its largest \
                             indentation, and the indentation must {} along the {} (several \
                             curves in one file? add a segment column with approach/retract)",
                            if ind[b] < ind[a] {
                                "decreases"
                            } else {
                                "increases"
                            },
                            crate::format::number(ind[a]),
                            lines[a],
                            segment.name(),
                            match segment {
                                CurveSegment::Approach => "increase",
                                CurveSegment::Retract => "decrease",
                            },
                            segment.name()
                        ),
                    ));
                }
            }
            rows
        }
    };
    Ok(ForceData {
        indentation: keep
            .iter()
            .map(|&r| ind[r] * columns.indentation_scale)
            .collect(),
        force: keep
            .iter()
            .map(|&r| force[r] * columns.force_scale)
            .collect(),
        lines: Some(keep.iter().map(|&r| lines[r]).collect()),
    })
}

/// Options of [`fit_force`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FitForceOptions {
    /// Fixed surface tension `γ` (N/m, `> 0`); `None` fits it.
    pub surface_tension: Option<f64>,
    /// Fixed work of adhesion `W` (J/m², `≥ 0`; 0: no adhesion); `None` fits it.
    pub work_of_adhesion: Option<f64>,
    /// The segment the data follow.
    pub segment: CurveSegment,
    /// A start for `μ` (Pa); `None`: from the Hertz linearisation.
    pub shear_modulus_start: Option<f64>,
    /// Poisson ratio `ν` for the reported Young's modulus `E = 4(1 − ν²)μ` (default 0.5, i.e.
    /// `E = 3μ`).
    pub poisson: Option<f64>,
    /// Sinc step of the solver behind the table (default: the sphere's).
    pub step: Option<f64>,
}

/// Which model a [`ForceFit`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ForceModel {
    /// The elastocapillary contact (this crate's model).
    Elastocapillary,
    /// Hertz: `γ = W = 0`.
    Hertz,
    /// JKR: `γ = 0`.
    Jkr,
}

impl ForceModel {
    /// `"elastocapillary"`, `"hertz"` or `"jkr"`.
    pub fn name(self) -> &'static str {
        match self {
            ForceModel::Elastocapillary => "elastocapillary",
            ForceModel::Hertz => "hertz",
            ForceModel::Jkr => "jkr",
        }
    }
}

/// The parameters of a model force–indentation curve ([`model_force`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceParameters {
    /// Shear modulus `μ` (Pa).
    pub shear_modulus: f64,
    /// Surface tension `γ` (N/m); 0: Hertz or JKR (analytic).
    pub surface_tension: f64,
    /// Work of adhesion `W` (J/m²), `≥ 0`.
    pub work_of_adhesion: f64,
    /// Contact point `δ₀` (m): the model indentation is `δ − δ₀`.
    pub contact_point: f64,
}

/// One fit of a force–indentation curve.
#[derive(Clone, Debug, PartialEq)]
pub struct ForceFit {
    /// The model.
    pub model: ForceModel,
    /// The parameters at the optimum (fixed ones as given; `γ = 0` for Hertz and JKR).
    pub values: ForceParameters,
    /// The fitted parameters with standard errors, in the order `shear_modulus`,
    /// `work_of_adhesion`, `surface_tension`, `contact_point` (the free ones).
    pub parameters: Vec<Estimate>,
    /// The fixed parameters' names.
    pub fixed: Vec<&'static str>,
    /// Correlation matrix of the parameters (same order).
    pub correlation: Vec<Vec<f64>>,
    /// Model forces at the data (N).
    pub model_force: Vec<f64>,
    /// Residuals `f_i − P_i` (N).
    pub residuals: Vec<f64>,
    /// Contact radius `ℓ_i` (m) of each point, 0 off contact.
    pub contact_size: Vec<f64>,
    /// Points in contact.
    pub in_contact: usize,
    /// `Σ (f_i − P_i)²` (N²).
    pub residual_sum_of_squares: f64,
    /// RMS residual (N).
    pub rms: f64,
    /// The estimated force scatter `s = (Σ r²/(m − p))^{1/2}` (N).
    pub force_scatter: f64,
    /// Degrees of freedom `m − p`.
    pub dof: usize,
    /// Akaike's criterion `m ln(Σ r²/m) + 2p` (comparable between the models of one curve).
    pub aic: f64,
    /// Residual evaluations of the optimiser (all starts).
    pub evaluations: usize,
    /// The gradient test at the optimum: the largest `|J_kᵀ r|/(|J_k| |r|)` over the parameters
    /// (at most [`GRADIENT_TOLERANCE`], or the residual is at rounding level).
    pub gradient_cosine: f64,
    /// Parameters not determined by the data (relative standard error > 100 %).
    pub undetermined: Vec<&'static str>,
    /// Pairs of parameters correlated above 0.99 in magnitude, with the correlation.
    pub strong_correlations: Vec<(&'static str, &'static str, f64)>,
    /// Warnings.
    pub warnings: Vec<String>,
}

impl ForceFit {
    /// The estimate of a parameter by name (`"shear_modulus"`, …), if fitted.
    pub fn estimate(&self, name: &str) -> Option<&Estimate> {
        self.parameters.iter().find(|e| e.name == name)
    }
}

/// The result of [`fit_force`]: the elastocapillary fit and, beside it, Hertz and JKR.
#[derive(Clone, Debug, PartialEq)]
pub struct FitForceResult {
    /// The elastocapillary fit.
    pub elastocapillary: ForceFit,
    /// The Hertz fit (`γ = W = 0`), if it converged (else a note).
    pub hertz: Option<ForceFit>,
    /// The JKR fit (`γ = 0`), if it converged and differs from Hertz (else a note).
    pub jkr: Option<ForceFit>,
    /// The segment fitted.
    pub segment: CurveSegment,
    /// Indenter radius `R` (m).
    pub radius: f64,
    /// Poisson ratio of the reported Young's moduli.
    pub poisson: f64,
    /// What was not computed, in words.
    pub notes: Vec<String>,
}

/// The force at a model indentation `d` and its derivatives.
#[derive(Clone, Copy, Debug, Default)]
struct PointValue {
    force: f64,
    /// `df/d(ln μ, ln W, ln γ)` (the ℓ root followed)
    grad: [f64; 3],
    /// `df/dd`
    stiffness: f64,
    contact_size: f64,
    in_contact: bool,
}

/// The stable branch of the elastocapillary family: knots `(ln ℓ, δ)`, ascending in both.
struct Branch {
    knots: Vec<(f64, f64)>,
}

/// The largest cosine between the residual and a column of the Jacobian at an accepted optimum
/// (the gradient test; [`ForceFit::gradient_cosine`]).
pub const GRADIENT_TOLERANCE: f64 = 1e-6;

/// The leverage of one point above which a fit warns that it rests on that point.
pub const LEVERAGE_WARNING: f64 = 0.5;

/// Step of the branch scan in `ln ℓ`.
const SCAN_STEP: f64 = 0.1;

fn branch(
    table: &mut ResponseTable,
    radius: f64,
    mat: (f64, f64, f64),
    (d_lo, d_hi): (f64, f64),
    force_floor: f64,
) -> Result<Branch> {
    let (mu, _, gamma) = mat;
    let s = PI * gamma / (2.0 * mu);
    let (t_lo, t_hi) = (
        (s / TENSION_RANGE.1 * (1.0 + 1e-12)).ln(),
        (s / TENSION_RANGE.0 * (1.0 - 1e-12)).ln(),
    );
    let mut at = |t: f64| model_point(table, Indenter::Sphere, radius, mat, t.exp());
    let reach = d_hi.abs().max(d_lo.abs()).max(1e-300);
    let mut t = (0.5 * (radius * reach).ln()).clamp(t_lo, t_hi);
    let mut p = at(t)?;
    // up, to a stable contact above the largest indentation needed
    while p.indentation < d_hi || p.indentation_slope <= 0.0 {
        if t >= t_hi {
            return Err(Error::Unsupported(format!(
                "the indentation {} m needs a contact beyond the model's range (S = pi gamma/(2 \
                 mu l) >= 1e-6, l <= {} m) at mu = {} Pa, gamma = {} N/m: check the units of the \
                 data",
                crate::format::number(d_hi),
                crate::format::number(t_hi.exp()),
                crate::format::number(mu),
                crate::format::number(gamma)
            )));
        }
        t = (t + 0.5).min(t_hi);
        p = at(t)?;
    }
    let mut knots = vec![(t, p.indentation)];
    // down, to the minimum of δ, the smallest indentation needed, or the range's end
    loop {
        let (tp, dp) = knots[knots.len() - 1];
        if dp < d_lo || tp <= t_lo {
            break;
        }
        let t1 = (tp - SCAN_STEP).max(t_lo);
        let q = at(t1)?;
        if q.indentation_slope <= 0.0 {
            // the minimum of δ in (t1, tp): the root of dδ/dℓ
            let mut slope = |t: f64| -> Result<f64> { Ok(at(t)?.indentation_slope) };
            let (fa, fb) = (q.indentation_slope, slope(tp)?);
            let tc = if fa == 0.0 {
                t1
            } else {
                brent_root(&mut slope, t1, tp, fa, fb, 1e-12)?
            };
            let dc = at(tc)?.indentation;
            knots.push((tc, dc.min(dp)));
            break;
        }
        knots.push((t1, q.indentation));
        if q.load.abs() < force_floor && mat.1 == 0.0 {
            // a negligible contact (no adhesion: δ → 0⁺ with ℓ)
            break;
        }
    }
    knots.reverse();
    Ok(Branch { knots })
}

/// `f`, `df/dq` and the stiffness at the root `ℓ` of `δ(ℓ) = d` on a branch bracket.
fn on_branch(
    table: &mut ResponseTable,
    radius: f64,
    mat: (f64, f64, f64),
    br: &Branch,
    d: f64,
) -> Result<PointValue> {
    let k = &br.knots;
    let i = k.partition_point(|&(_, v)| v < d).clamp(1, k.len() - 1);
    let ((mut ta, da), (mut tb, db)) = (k[i - 1], k[i]);
    let (da, db) = (da - d, db - d);
    // safeguarded Newton in t = ln ℓ on the bracket [ta, tb]
    let mut t = if db > da {
        (ta - da * (tb - ta) / (db - da)).clamp(ta, tb)
    } else {
        ta
    };
    let mut p = model_point(table, Indenter::Sphere, radius, mat, t.exp())?;
    for _ in 0..100 {
        let g = p.indentation - d;
        if g == 0.0 {
            break;
        }
        if g < 0.0 {
            ta = t;
        } else {
            tb = t;
        }
        let slope = p.indentation_slope * t.exp();
        let step = g / slope;
        if slope > 0.0 && step.abs() < 1e-14 * (1.0 + t.abs()) {
            // converged at t (the Newton step is below rounding)
            break;
        }
        let mut next = t - step;
        if !(slope > 0.0 && next > ta && next < tb) {
            next = 0.5 * (ta + tb);
        }
        t = next;
        p = model_point(table, Indenter::Sphere, radius, mat, t.exp())?;
        if tb - ta < 1e-14 * (1.0 + t.abs()) {
            break;
        }
    }
    let stiffness = p.load_slope / p.indentation_slope;
    let mut grad = [0.0; 3];
    for (q, g) in grad.iter_mut().enumerate() {
        *g = p.load_grad[q] - stiffness * p.indentation_grad[q];
    }
    Ok(PointValue {
        force: p.load,
        grad,
        stiffness,
        contact_size: t.exp(),
        in_contact: true,
    })
}

/// The JKR point at model indentation `d` on the stable branch (module docs).
fn jkr_point(radius: f64, mu: f64, w: f64, d: f64, segment: CurveSegment) -> PointValue {
    let off = PointValue::default();
    if segment == CurveSegment::Approach && d < 0.0 {
        return off;
    }
    let c = (PI * w / (2.0 * mu)).sqrt();
    let xc = (c * radius / 4.0).cbrt();
    let delta = |x: f64| x.powi(4) / radius - c * x;
    if d < delta(xc) {
        return off;
    }
    // Newton from the right on the convex δ(x)
    let mut x = xc + (radius * d.abs()).powf(0.25) + (c * radius).cbrt();
    while delta(x) < d {
        x *= 2.0;
    }
    for _ in 0..200 {
        let g = delta(x) - d;
        let s = 4.0 * x.powi(3) / radius - c;
        let next = (x - g / s).max(xc);
        let done = (next - x).abs() <= 1e-15 * x;
        x = next;
        if done {
            break;
        }
    }
    let k = (32.0 * PI * w * mu).sqrt();
    let hertz = 16.0 * mu * x.powi(6) / (3.0 * radius);
    let force = hertz - k * x.powi(3);
    let fx = 32.0 * mu * x.powi(5) / radius - 3.0 * k * x * x;
    let dx = 4.0 * x.powi(3) / radius - c;
    let stiffness = fx / dx;
    // at fixed x: ∂δ/∂ln μ = c x/2, ∂δ/∂ln W = −c x/2; ∂f/∂ln μ = hertz − k x³/2, ∂f/∂ln W = −k x³/2
    let grad = [
        hertz - 0.5 * k * x.powi(3) - stiffness * 0.5 * c * x,
        -0.5 * k * x.powi(3) + stiffness * 0.5 * c * x,
        0.0,
    ];
    PointValue {
        force,
        grad,
        stiffness,
        contact_size: x * x,
        in_contact: true,
    }
}

/// The Hertz point at model indentation `d`.
fn hertz_point(radius: f64, mu: f64, d: f64) -> PointValue {
    if d <= 0.0 {
        return PointValue::default();
    }
    let force = 16.0 / 3.0 * mu * radius.sqrt() * d.powf(1.5);
    PointValue {
        force,
        grad: [force, 0.0, 0.0],
        stiffness: 1.5 * force / d,
        contact_size: (radius * d).sqrt(),
        in_contact: true,
    }
}

/// The model values at model indentations `d` (already shifted by the contact point).
fn model_values(
    table: &mut ResponseTable,
    radius: f64,
    p: &ForceParameters,
    segment: CurveSegment,
    d: &[f64],
    force_floor: f64,
) -> Result<Vec<PointValue>> {
    let (mu, w, gamma) = (p.shear_modulus, p.work_of_adhesion, p.surface_tension);
    if gamma == 0.0 {
        return Ok(d
            .iter()
            .map(|&d| {
                if w == 0.0 {
                    hertz_point(radius, mu, d)
                } else {
                    jkr_point(radius, mu, w, d, segment)
                }
            })
            .collect());
    }
    let candidate = |d: f64| segment == CurveSegment::Retract || d >= 0.0;
    let (lo, hi) = d
        .iter()
        .filter(|&&d| candidate(d))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &d| {
            (a.min(d), b.max(d))
        });
    if lo > hi {
        return Ok(vec![PointValue::default(); d.len()]);
    }
    let mat = (mu, w, gamma);
    let br = branch(table, radius, mat, (lo, hi), force_floor)?;
    let bottom = br.knots[0].1;
    d.iter()
        .map(|&d| {
            if !candidate(d) || d < bottom {
                Ok(PointValue::default())
            } else {
                on_branch(table, radius, mat, &br, d)
            }
        })
        .collect()
}

/// The model force–indentation curve at measured indentations `δ` (m), for plotting or
/// synthetic data: `f(δ − δ₀)` on the segment's branch (module docs). `γ = 0` gives Hertz
/// (`W = 0`) or JKR analytically; `γ > 0` evaluates the table (a sphere's table with the
/// indentation functions: `ResponseTable::new(Indenter::Sphere, true, None)`).
pub fn model_force(
    table: &mut ResponseTable,
    radius: f64,
    parameters: &ForceParameters,
    segment: CurveSegment,
    indentation: &[f64],
) -> Result<Vec<f64>> {
    check_table(table)?;
    let p = parameters;
    if !(p.shear_modulus.is_finite() && p.shear_modulus > 0.0) {
        return Err(Error::InvalidParameter {
            name: "mu (shear modulus, Pa)",
            value: p.shear_modulus,
            range: "finite and > 0".into(),
        });
    }
    for (name, v) in [
        ("gamma (surface tension, N/m)", p.surface_tension),
        ("W (work of adhesion, J/m^2)", p.work_of_adhesion),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(Error::InvalidParameter {
                name,
                value: v,
                range: "finite and >= 0".into(),
            });
        }
    }
    check_radius(radius)?;
    let d: Vec<f64> = indentation.iter().map(|&x| x - p.contact_point).collect();
    Ok(model_values(table, radius, p, segment, &d, 0.0)?
        .into_iter()
        .map(|v| v.force)
        .collect())
}

fn check_table(table: &ResponseTable) -> Result<()> {
    if let Some(layer) = table.layer() {
        return Err(Error::InvalidParameter {
            name: "response table",
            value: layer.thickness,
            range: "the half-space's: the force-indentation fit is not supported on a layer \
                    (on a layer the contact size of each force is not known beforehand, and \
                    T = t/l varies with it)"
                .into(),
        });
    }
    if table.indenter() != Indenter::Sphere || !table.has_indentation() {
        return Err(Error::InvalidParameter {
            name: "response table",
            value: f64::NAN,
            range: "the sphere's, with the indentation functions (ResponseTable::new(Indenter::\
                    Sphere, true, step))"
                .into(),
        });
    }
    Ok(())
}

fn check_radius(radius: f64) -> Result<()> {
    if !(radius.is_finite() && radius > 0.0) {
        return Err(Error::InvalidParameter {
            name: "R (indenter radius, m)",
            value: radius,
            range: "finite and > 0".into(),
        });
    }
    Ok(())
}

/// Which parameters a fit frees.
#[derive(Clone, Copy, Debug)]
struct Setup {
    model: ForceModel,
    radius: f64,
    segment: CurveSegment,
    fixed_w: Option<f64>,
    fixed_gamma: Option<f64>,
    /// the indentation span of the data: the scale of `δ₀`
    span: f64,
    force_floor: f64,
}

impl Setup {
    fn w_free(&self) -> bool {
        self.model != ForceModel::Hertz && self.fixed_w.is_none()
    }

    fn gamma_free(&self) -> bool {
        self.model == ForceModel::Elastocapillary && self.fixed_gamma.is_none()
    }

    /// The material components of the gradient that are fitted (0 ln μ, 1 ln W, 2 ln γ).
    fn free(&self) -> Vec<usize> {
        let mut v = vec![0];
        if self.w_free() {
            v.push(1);
        }
        if self.gamma_free() {
            v.push(2);
        }
        v
    }

    fn names(&self) -> Vec<&'static str> {
        let all = ["shear_modulus", "work_of_adhesion", "surface_tension"];
        let mut n: Vec<&'static str> = self.free().into_iter().map(|k| all[k]).collect();
        n.push("contact_point");
        n
    }

    fn unpack(&self, p: &DVector<f64>) -> ForceParameters {
        let mut k = 1;
        let mut next = || {
            k += 1;
            p[k - 1]
        };
        let w = match self.model {
            ForceModel::Hertz => 0.0,
            _ => match self.fixed_w {
                Some(w) => w,
                None => next().exp(),
            },
        };
        let gamma = match self.model {
            ForceModel::Elastocapillary => match self.fixed_gamma {
                Some(g) => g,
                None => next().exp(),
            },
            _ => 0.0,
        };
        ForceParameters {
            shear_modulus: p[0].exp(),
            surface_tension: gamma,
            work_of_adhesion: w,
            contact_point: p[p.len() - 1] * self.span,
        }
    }

    fn pack(&self, v: &ForceParameters) -> DVector<f64> {
        let mut p = vec![v.shear_modulus.ln()];
        if self.w_free() {
            p.push(v.work_of_adhesion.ln());
        }
        if self.gamma_free() {
            p.push(v.surface_tension.ln());
        }
        p.push(v.contact_point / self.span);
        DVector::from_vec(p)
    }
}

/// The least-squares problem: residuals `(f_i − P_i)/rms(P)`, Jacobian in the packed
/// parameters.
struct Curve<'a> {
    setup: Setup,
    data: &'a ForceData,
    table: &'a mut ResponseTable,
    weight: f64,
    params: DVector<f64>,
    residuals: Option<DVector<f64>>,
    jacobian: Option<DMatrix<f64>>,
    failure: Option<Error>,
}

impl Curve<'_> {
    fn evaluate(&mut self) -> Result<(DVector<f64>, DMatrix<f64>, Vec<PointValue>)> {
        let p = self.setup.unpack(&self.params);
        let d: Vec<f64> = self
            .data
            .indentation
            .iter()
            .map(|&x| x - p.contact_point)
            .collect();
        let v = model_values(
            self.table,
            self.setup.radius,
            &p,
            self.setup.segment,
            &d,
            self.setup.force_floor,
        )?;
        let free = self.setup.free();
        let (n, np) = (d.len(), free.len() + 1);
        let mut r = DVector::zeros(n);
        let mut j = DMatrix::zeros(n, np);
        for i in 0..n {
            r[i] = (v[i].force - self.data.force[i]) * self.weight;
            for (c, &q) in free.iter().enumerate() {
                j[(i, c)] = v[i].grad[q] * self.weight;
            }
            j[(i, np - 1)] = -v[i].stiffness * self.setup.span * self.weight;
        }
        if !(r.iter().all(|x| x.is_finite()) && j.iter().all(|x| x.is_finite())) {
            return Err(Error::Numerical(
                "the model is not finite at these parameters".into(),
            ));
        }
        Ok((r, j, v))
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Curve<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.params.copy_from(x);
        match self.evaluate() {
            Ok((r, j, _)) => {
                self.residuals = Some(r);
                self.jacobian = Some(j);
            }
            Err(e) => {
                // outside the model's range: a large residual makes the optimiser step back
                self.residuals = Some(DVector::from_element(self.data.force.len(), 1e10));
                self.jacobian = None;
                self.failure = Some(e);
            }
        }
    }

    fn params(&self) -> DVector<f64> {
        self.params.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        self.residuals.clone()
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        self.jacobian.clone()
    }
}

/// One Levenberg–Marquardt run from `start`: the optimum, its cost and the evaluations.
fn run(
    setup: Setup,
    data: &ForceData,
    table: &mut ResponseTable,
    weight: f64,
    start: &DVector<f64>,
) -> Result<(DVector<f64>, f64, usize)> {
    let mut problem = Curve {
        setup,
        data,
        table,
        weight,
        params: start.clone(),
        residuals: None,
        jacobian: None,
        failure: None,
    };
    problem.set_params(start);
    if let Some(e) = problem.failure.take() {
        return Err(e);
    }
    let (problem, report) = LevenbergMarquardt::new()
        .with_patience(200)
        .minimize(problem);
    use levenberg_marquardt::TerminationReason as T;
    let stationary = match (&problem.residuals, &problem.jacobian) {
        (Some(r), Some(j)) => statistics::stationary(r, j),
        _ => false,
    };
    let converged = match &report.termination {
        t if t.was_successful() => problem.jacobian.is_some(),
        T::NoImprovementPossible(_) => stationary,
        _ => false,
    };
    if !converged {
        let edge = problem
            .failure
            .as_ref()
            .map(|e| format!("; it ran into the model's range: {e}"))
            .unwrap_or_default();
        return Err(Error::Numerical(format!(
            "the {} fit did not converge ({:?} after {} evaluations){edge}",
            setup.model.name(),
            report.termination,
            report.number_of_evaluations
        )));
    }
    Ok((
        problem.params.clone(),
        report.objective_function,
        report.number_of_evaluations,
    ))
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt()
}

/// The best of the runs from `starts`, with its statistics.
fn fit_model(
    setup: Setup,
    data: &ForceData,
    table: &mut ResponseTable,
    starts: &[ForceParameters],
) -> Result<ForceFit> {
    let weight = 1.0 / rms(&data.force).max(f64::MIN_POSITIVE);
    let mut best: Option<(DVector<f64>, f64)> = None;
    let mut evaluations = 0;
    let mut last_error = None;
    for s in starts {
        match run(setup, data, table, weight, &setup.pack(s)) {
            Ok((p, cost, ev)) => {
                evaluations += ev;
                if best.as_ref().is_none_or(|b| cost < b.1) {
                    best = Some((p, cost));
                }
            }
            Err(e) => last_error = Some(e),
        }
    }
    let (mut params, _) = best.ok_or_else(|| {
        last_error.unwrap_or_else(|| Error::Numerical("the fit did not converge".into()))
    })?;
    // the optimum verified: the gradient Jᵀr vanishes (each column's cosine with the residual),
    // unless the residual is at rounding level (noise-free data); a run that stopped short of
    // it (MINPACK's relative-reduction test) is restarted from where it stopped, at most twice
    let mut polish = 0;
    let (r, j, v, gradient_cosine) = loop {
        let mut problem = Curve {
            setup,
            data,
            table,
            weight,
            params: params.clone(),
            residuals: None,
            jacobian: None,
            failure: None,
        };
        let (r, j, v) = problem.evaluate()?;
        let rn = r.norm();
        let cosine = (0..j.ncols())
            .map(|k| {
                let col = j.column(k);
                col.dot(&r).abs() / (col.norm() * rn).max(f64::MIN_POSITIVE)
            })
            .fold(0.0f64, f64::max);
        if cosine <= GRADIENT_TOLERANCE || rn <= 1e-9 * (r.len() as f64).sqrt() {
            break (r, j, v, cosine);
        }
        if polish == 2 {
            let at = setup.unpack(&params);
            let f = crate::format::number;
            return Err(Error::Numerical(format!(
                "the {} fit stopped where the gradient does not vanish (largest cosine between \
                 the residual and a column of the Jacobian {cosine:.1e} > \
                 {GRADIENT_TOLERANCE:e}), at mu = {} Pa, gamma = {} N/m, W = {} J/m^2: not a \
                 verified optimum (a parameter running to a bound?{}), no standard errors",
                setup.model.name(),
                f(at.shear_modulus),
                f(at.surface_tension),
                f(at.work_of_adhesion),
                if setup.segment == CurveSegment::Retract && v.iter().any(|p| !p.in_contact) {
                    " or the pull-off pinned at a data point, where the model force jumps to 0: \
                     fit the retract curve down to a little above the pull-off"
                } else {
                    ""
                }
            )));
        }
        polish += 1;
        let (p, _, ev) = run(setup, data, table, weight, &params)?;
        evaluations += ev;
        params = p;
    };
    let values = setup.unpack(&params);
    let names = setup.names();
    let (m, np) = (r.len(), names.len());
    let dof = m - np;
    let bread = statistics::bread(&j).ok_or_else(|| {
        Error::Numerical(format!(
            "the {} fit's parameters ({}) are not determined by the data (singular J^T J: e.g. \
             no point in contact)",
            setup.model.name(),
            names.join(", ")
        ))
    })?;
    let cov = statistics::classical(&bread, &r);
    let value_of = |name: &str| match name {
        "shear_modulus" => values.shear_modulus,
        "work_of_adhesion" => values.work_of_adhesion,
        "surface_tension" => values.surface_tension,
        _ => values.contact_point,
    };
    let mut parameters = Vec::with_capacity(np);
    let (mut reference, mut relative) = (Vec::new(), Vec::new());
    for (k, &name) in names.iter().enumerate() {
        let var = cov[(k, k)];
        let sd = if var >= 0.0 { var.sqrt() } else { f64::NAN };
        let value = value_of(name);
        if name == "contact_point" {
            parameters.push(Estimate {
                name,
                value,
                standard_error: sd * setup.span,
            });
            reference.push(setup.span);
        } else {
            parameters.push(Estimate {
                name,
                value,
                standard_error: value * sd,
            });
            reference.push(value);
        }
        relative.push(sd);
    }
    let correlation: Vec<Vec<f64>> = (0..np)
        .map(|a| {
            (0..np)
                .map(|b| cov[(a, b)] / (cov[(a, a)] * cov[(b, b)]).sqrt())
                .collect()
        })
        .collect();
    let hint = if setup.gamma_free() {
        ", and a fixed surface tension (--surface-tension) would determine the others better"
    } else {
        ""
    };
    let id = statistics::identifiability(&parameters, &reference, &relative, &correlation, hint);
    let mut warnings = id.warnings;
    if setup.model == ForceModel::Elastocapillary
        && values.work_of_adhesion > 2.0 * values.surface_tension
    {
        let f = crate::format::number;
        return Err(Error::NoSolution(format!(
            "the best elastocapillary fit has W = {} J/m^2 > 2 gamma = {} J/m^2, which no \
             material has (W = gamma (1 + cos theta)): the data are not consistent with the \
             model{}",
            f(values.work_of_adhesion),
            f(2.0 * values.surface_tension),
            if setup.fixed_gamma.is_some() {
                " at this fixed gamma"
            } else {
                "; fixing gamma (--surface-tension) may help"
            }
        )));
    }
    // a point that alone determines a parameter (near the pull-off the force is a square-root
    // function of the indentation, its derivatives unbounded): the leverage h_k = J_k B J_kᵀ
    let (lever, at) = (0..m)
        .map(|k| {
            let row = j.row(k);
            ((row * &bread * row.transpose())[(0, 0)], k)
        })
        .fold((0.0f64, 0), |a, b| if b.0 > a.0 { b } else { a });
    if lever > LEVERAGE_WARNING {
        warnings.push(format!(
            "data point {}{} (indentation {} m) has leverage {:.2} in the {} fit: it alone \
             largely determines a parameter, and the standard errors rest on it (near the \
             pull-off the force is a square-root function of the indentation); fitting the \
             curve only down to a little above the pull-off avoids this",
            at + 1,
            data.lines
                .as_ref()
                .map(|l| format!(", line {}", l[at]))
                .unwrap_or_default(),
            crate::format::number(data.indentation[at]),
            lever,
            setup.model.name()
        ));
    }
    let model_force: Vec<f64> = v.iter().map(|p| p.force).collect();
    let residuals: Vec<f64> = model_force
        .iter()
        .zip(&data.force)
        .map(|(f, p)| f - p)
        .collect();
    let in_contact = v.iter().filter(|p| p.in_contact).count();
    if in_contact < np + 1 {
        warnings.push(format!(
            "only {in_contact} points are in contact in the {} fit: the contact point and the \
             modulus rest on few points",
            setup.model.name()
        ));
    }
    let rss: f64 = residuals.iter().map(|x| x * x).sum();
    let mut fixed = Vec::new();
    if setup.model != ForceModel::Hertz && setup.fixed_w.is_some() {
        fixed.push("work_of_adhesion");
    }
    if setup.model == ForceModel::Elastocapillary && setup.fixed_gamma.is_some() {
        fixed.push("surface_tension");
    }
    Ok(ForceFit {
        model: setup.model,
        values,
        parameters,
        fixed,
        correlation,
        contact_size: v.iter().map(|p| p.contact_size).collect(),
        in_contact,
        rms: rms(&residuals),
        force_scatter: (rss / dof as f64).sqrt(),
        residual_sum_of_squares: rss,
        aic: m as f64 * (rss / m as f64).max(f64::MIN_POSITIVE).ln() + 2.0 * np as f64,
        model_force,
        residuals,
        dof,
        evaluations,
        gradient_cosine,
        undetermined: id.undetermined,
        strong_correlations: id.strong_correlations,
        warnings,
    })
}

/// The Hertz linearisation `P^{2/3} = k (δ − δ₀)` over the points loaded above 5 % of the
/// largest force: `(μ, δ₀)`.
fn hertz_start(radius: f64, data: &ForceData) -> Option<(f64, f64)> {
    let top = data.force.iter().copied().fold(0.0f64, f64::max);
    let pts: Vec<(f64, f64)> = data
        .indentation
        .iter()
        .zip(&data.force)
        .filter(|(_, &p)| p > 0.05 * top)
        .map(|(&d, &p)| (d, p.powf(2.0 / 3.0)))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    let k = sxy / sxx;
    if !(k.is_finite() && k > 0.0) {
        return None;
    }
    let d0 = mx - my / k;
    let mu = 3.0 * k.powf(1.5) / (16.0 * radius.sqrt());
    (mu.is_finite() && d0.is_finite()).then_some((mu, d0))
}

fn validate(radius: f64, data: &ForceData, options: &FitForceOptions) -> Result<usize> {
    check_radius(radius)?;
    if let Some(g) = options.surface_tension {
        if !(g.is_finite() && g > 0.0) {
            return Err(Error::InvalidParameter {
                name: "gamma (surface tension, N/m)",
                value: g,
                range: "finite and > 0 (gamma -> 0 is the Hertz/JKR fit beside it)".into(),
            });
        }
    }
    if let Some(w) = options.work_of_adhesion {
        if !(w.is_finite() && w >= 0.0) {
            return Err(Error::InvalidParameter {
                name: "W (work of adhesion, J/m^2)",
                value: w,
                range: "finite and >= 0".into(),
            });
        }
    }
    if let Some(mu) = options.shear_modulus_start {
        if !(mu.is_finite() && mu > 0.0) {
            return Err(Error::InvalidParameter {
                name: "mu start (shear modulus, Pa)",
                value: mu,
                range: "finite and > 0".into(),
            });
        }
    }
    if let Some(nu) = options.poisson {
        if !(nu.is_finite() && nu > -1.0 && nu <= 0.5) {
            return Err(Error::InvalidParameter {
                name: "nu (Poisson ratio)",
                value: nu,
                range: "finite and in (-1, 0.5]".into(),
            });
        }
    }
    let n = data.force.len();
    if data.indentation.len() != n {
        return Err(Error::InvalidParameter {
            name: "indentation (data)",
            value: data.indentation.len() as f64,
            range: format!("as many values as the force ({n})"),
        });
    }
    let p = 2
        + usize::from(options.surface_tension.is_none())
        + usize::from(options.work_of_adhesion.is_none());
    if n < p + 1 {
        return Err(Error::InvalidParameter {
            name: "N (number of data points)",
            value: n as f64,
            range: format!("at least {} to fit {p} parameters with errors", p + 1),
        });
    }
    let at = |i: usize| match &data.lines {
        Some(l) => format!("data point {}, line {}", i + 1, l[i]),
        None => format!("data point {}", i + 1),
    };
    for i in 0..n {
        for (name, v) in [
            ("indentation (data, m)", data.indentation[i]),
            ("force (data, N)", data.force[i]),
        ] {
            if !v.is_finite() {
                return Err(Error::InvalidParameter {
                    name,
                    value: v,
                    range: format!("finite ({})", at(i)),
                });
            }
        }
    }
    if !data.force.iter().any(|&f| f > 0.0) {
        return Err(Error::InvalidParameter {
            name: "force (data, N)",
            value: data.force.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            range: "positive at some points (a compressive force in contact determines mu)".into(),
        });
    }
    let (lo, hi) = data
        .indentation
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &d| {
            (a.min(d), b.max(d))
        });
    if hi <= lo {
        return Err(Error::InvalidParameter {
            name: "indentation (data, m)",
            value: hi,
            range: "not the same at every point".into(),
        });
    }
    Ok(p)
}

/// Fits a force–indentation curve of a sphere of radius `radius` (m) with the elastocapillary
/// contact model, and with Hertz and JKR beside it (module docs). `indenter` must be the sphere
/// (the cylinder's indentation needs a far-field reference: not supported).
pub fn fit_force(
    indenter: Indenter,
    radius: f64,
    data: &ForceData,
    options: &FitForceOptions,
) -> Result<FitForceResult> {
    if indenter != Indenter::Sphere {
        return Err(Error::Unsupported(
            "fit-force fits the sphere only (the cylinder's 2-D indentation is defined only \
             relative to a far-field reference point)"
                .into(),
        ));
    }
    let mut table = ResponseTable::new(Indenter::Sphere, true, options.step);
    fit_force_in(&mut table, radius, data, options)
}

/// [`fit_force`] on a given response table (the sphere's, with the indentation functions),
/// which keeps the panels it builds: many fits (e.g. of synthetic data) share it.
pub fn fit_force_in(
    table: &mut ResponseTable,
    radius: f64,
    data: &ForceData,
    options: &FitForceOptions,
) -> Result<FitForceResult> {
    check_table(table)?;
    validate(radius, data, options)?;
    let (lo, hi) = data
        .indentation
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &d| {
            (a.min(d), b.max(d))
        });
    let span = hi - lo;
    let top = data.force.iter().fold(0.0f64, |a, f| a.max(f.abs()));
    let setup = |model: ForceModel| Setup {
        model,
        radius,
        segment: options.segment,
        fixed_w: options.work_of_adhesion,
        fixed_gamma: options.surface_tension,
        span,
        force_floor: 1e-12 * top,
    };
    let mut notes = Vec::new();
    let (mu_lin, d0_lin) = hertz_start(radius, data).unwrap_or_else(|| {
        let d = hi - lo;
        let f = top.max(f64::MIN_POSITIVE);
        (3.0 * f / (16.0 * radius.sqrt() * d.powf(1.5)), lo)
    });
    let mu_lin = options.shear_modulus_start.unwrap_or(mu_lin);
    // Hertz
    let hertz_start = ForceParameters {
        shear_modulus: mu_lin,
        surface_tension: 0.0,
        work_of_adhesion: 0.0,
        contact_point: d0_lin,
    };
    let hertz = match fit_model(setup(ForceModel::Hertz), data, table, &[hertz_start]) {
        Ok(h) => Some(h),
        Err(e) => {
            notes.push(format!("the Hertz fit failed: {e}"));
            None
        }
    };
    let base = hertz.as_ref().map_or(hertz_start, |h| h.values);
    // W starts: the fixed one, or from the most tensile force (JKR: between 5/6 and 3/2 π W R)
    let min_force = data.force.iter().copied().fold(f64::INFINITY, f64::min);
    let ell = (radius * span).sqrt();
    let w_start = options.work_of_adhesion.unwrap_or(if min_force < 0.0 {
        -min_force / (PI * radius)
    } else {
        1e-3 * base.shear_modulus * ell
    });
    // JKR (skipped when W = 0 is fixed: it is Hertz)
    let jkr = if options.work_of_adhesion == Some(0.0) {
        notes.push("JKR with W = 0 fixed is the Hertz fit: not repeated".into());
        None
    } else {
        let starts: Vec<ForceParameters> = [1.0, 0.1]
            .iter()
            .map(|&f| ForceParameters {
                work_of_adhesion: options.work_of_adhesion.unwrap_or(f * w_start),
                ..base
            })
            .collect();
        match fit_model(setup(ForceModel::Jkr), data, table, &starts) {
            Ok(j) => Some(j),
            Err(e) => {
                notes.push(format!("the JKR fit failed: {e}"));
                None
            }
        }
    };
    // the elastocapillary fit, from JKR (or, if no run from it converges, Hertz) and γ spread
    // over S ~ 0.03 … 3
    let mut bases = Vec::new();
    if let Some(j) = &jkr {
        bases.push(j.values);
    }
    bases.push(ForceParameters {
        work_of_adhesion: options.work_of_adhesion.unwrap_or(w_start),
        ..base
    });
    let starts_from = |b: &ForceParameters| -> Vec<ForceParameters> {
        let gammas: Vec<f64> = match options.surface_tension {
            Some(g) => vec![g],
            None => [0.03, 0.3, 3.0]
                .iter()
                .map(|s| 2.0 * b.shear_modulus * ell * s / PI)
                .collect(),
        };
        gammas
            .into_iter()
            .map(|g| ForceParameters {
                surface_tension: g,
                work_of_adhesion: match options.work_of_adhesion {
                    Some(w) => w,
                    None => b.work_of_adhesion.clamp(1e-9 * g, g),
                },
                ..*b
            })
            .collect()
    };
    let mut first = fit_model(
        setup(ForceModel::Elastocapillary),
        data,
        table,
        &starts_from(&bases[0]),
    );
    if first.is_err() && bases.len() > 1 {
        first = fit_model(
            setup(ForceModel::Elastocapillary),
            data,
            table,
            &starts_from(&bases[1]),
        );
    }
    let elastocapillary = first.map_err(|e| {
        // the reason, and what the fits without surface tension found
        let f = crate::format::number;
        let beside: Vec<String> = [&hertz, &jkr]
            .into_iter()
            .flatten()
            .map(|h| {
                format!(
                    "{} gives mu = {} Pa, W = {} J/m^2",
                    h.model.name(),
                    f(h.values.shear_modulus),
                    f(h.values.work_of_adhesion)
                )
            })
            .collect();
        let hint = match (options.surface_tension, options.work_of_adhesion) {
            (None, None) => {
                " (the data may not determine gamma, or show no adhesion, W -> 0: fix \
                     --surface-tension, or --work-of-adhesion 0 for a curve without adhesion)"
            }
            (None, Some(_)) => " (the data may not determine gamma: fix it with --surface-tension)",
            (Some(_), None) => {
                " (the data may show no adhesion, W -> 0: fix --work-of-adhesion 0 for a \
                     curve without adhesion)"
            }
            (Some(_), Some(_)) => "",
        };
        let inner = match &e {
            Error::Numerical(m) | Error::NoSolution(m) => m.clone(),
            other => other.to_string(),
        };
        let msg = format!(
            "the elastocapillary fit failed: {inner}{hint}{}",
            if beside.is_empty() {
                String::new()
            } else {
                format!("; beside it, {}", beside.join(", "))
            }
        );
        match e {
            Error::NoSolution(_) => Error::NoSolution(msg),
            _ => Error::Numerical(msg),
        }
    })?;
    Ok(FitForceResult {
        elastocapillary,
        hertz,
        jkr,
        segment: options.segment,
        radius,
        poisson: options.poisson.unwrap_or(0.5),
        notes,
    })
}

/// Young's modulus `E = 4(1 − ν²)μ` of an effective shear modulus (the inverse of
/// [`crate::physical::effective_shear_modulus`]).
pub fn youngs_modulus(shear_modulus: f64, poisson: f64) -> f64 {
    4.0 * (1.0 - poisson * poisson) * shear_modulus
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The analytic Jacobian of every model against central differences.
    #[test]
    fn jacobians_match_finite_differences() {
        let mut table = ResponseTable::new(Indenter::Sphere, true, None);
        let radius = 10e-6;
        let data = ForceData {
            indentation: (0..12).map(|i| -0.2e-6 + 0.15e-6 * i as f64).collect(),
            force: vec![1e-9; 12],
            lines: None,
        };
        let truth = ForceParameters {
            shear_modulus: 2e3,
            surface_tension: 0.02,
            work_of_adhesion: 0.01,
            contact_point: 0.05e-6,
        };
        for (model, segment) in [
            (ForceModel::Elastocapillary, CurveSegment::Retract),
            (ForceModel::Elastocapillary, CurveSegment::Approach),
            (ForceModel::Jkr, CurveSegment::Retract),
            (ForceModel::Hertz, CurveSegment::Approach),
        ] {
            let setup = Setup {
                model,
                radius,
                segment,
                fixed_w: None,
                fixed_gamma: None,
                span: 1.65e-6,
                force_floor: 0.0,
            };
            let p0 = setup.pack(&truth);
            let mut curve = Curve {
                setup,
                data: &data,
                table: &mut table,
                weight: 1e9,
                params: p0.clone(),
                residuals: None,
                jacobian: None,
                failure: None,
            };
            let (_, j, v) = curve.evaluate().unwrap();
            assert!(v.iter().filter(|p| p.in_contact).count() >= 8, "{model:?}");
            for k in 0..p0.len() {
                let h = 1e-5;
                let mut at = |step: f64| {
                    let mut p = p0.clone();
                    p[k] += step;
                    curve.params = p;
                    curve.evaluate().unwrap().0
                };
                let (plus, minus) = (at(h), at(-h));
                let scale = j.column(k).amax();
                for i in 0..data.force.len() {
                    let fd = (plus[i] - minus[i]) / (2.0 * h);
                    let an = j[(i, k)];
                    assert!(
                        (fd - an).abs() <= 1e-5 * scale,
                        "{model:?} {segment:?} param {k} point {i}: fd {fd} analytic {an}"
                    );
                }
            }
        }
    }
}
