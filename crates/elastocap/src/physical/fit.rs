//! Least-squares fit of measured `(load, contact size[, indentation])` to the contact theory:
//! the shear modulus `μ`, the work of adhesion `W` and, unless given, the surface tension `γ`.
//!
//! **Model.** For each measured contact size `ℓ_i` the theory gives the load
//! `f(ℓ_i) = F(S_i, A_i) · 16μℓ_i³/(3R)` (sphere; `πμℓ_i²/R` cylinder) with
//! `S_i = πγ/(2μℓ_i)`, `A_i = (2WR²/(γℓ_i²))^{1/2}` and `F = F_p(S) + A F_h(S)` (the library's
//! linear response), and the indentation `δ(ℓ_i) = (ℓ_i²/R)(δ_p(S_i) + A_i δ_h(S_i))` (sphere;
//! `δ̂` is linear in `A` as well). The residuals are `f(ℓ_i) − P_i` (and `δ(ℓ_i) − δ_i`): the
//! contact size is taken as the controlled variable and the scatter is attributed to the load
//! (and indentation). With both kinds, each kind is weighted by the inverse of its own residual
//! variance (two passes: equal relative weights, then reweighted).
//!
//! **Numerics.** `F_p, F_h` (and `δ_p, δ_h`) are universal functions of `S`: they are
//! interpolated in `ln S` by Chebyshev series on one-decade panels (16 nodes, built lazily from
//! the solver, relative accuracy ~1e-11 — tested), so each model evaluation is cheap and the
//! Jacobian is analytic. The minimisation is the Levenberg–Marquardt implementation of the
//! `levenberg-marquardt` crate (MINPACK's algorithm) in the parameters `ln μ, ln W, ln γ`,
//! started from the JKR linear fit (`P = μ·16ℓ³/(3R) − (μW)^{1/2}·4(2π)^{1/2}ℓ^{3/2}` for the
//! sphere, eq. 16) and, for a free `γ`, from several `γ`.
//!
//! **Errors.** The covariance is `s² (JᵀJ)⁻¹` with `s² = RSS/(m − p)`, in the log parameters;
//! the standard error of `μ` is `μ σ_{ln μ}` (and so on), the correlations are those of the log
//! parameters (the same, to first order, as of the parameters).

use crate::error::{Error, Result};
use crate::model::{Indenter, Model};
use crate::physical::Material;
use crate::problem::{Condition, Problem, TENSION_RANGE};
use crate::solve::{solve, Response, SolverOptions};
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};
use std::collections::HashMap;
use std::f64::consts::PI;

/// Chebyshev nodes per one-decade panel of the interpolation table.
const PANEL_NODES: usize = 16;

/// One Chebyshev panel on `[a, b]` in `λ = ln S`: coefficients of several functions.
#[derive(Clone, Debug)]
struct Panel {
    a: f64,
    b: f64,
    /// coefficients, one vector per function
    coefficients: Vec<Vec<f64>>,
}

impl Panel {
    /// Value and `d/dλ` of function `j` at `λ`.
    fn eval(&self, j: usize, lam: f64) -> (f64, f64) {
        let c = &self.coefficients[j];
        let x = (2.0 * lam - self.a - self.b) / (self.b - self.a);
        // Clenshaw for the value
        let (mut b1, mut b2) = (0.0, 0.0);
        for &ck in c.iter().skip(1).rev() {
            let b0 = 2.0 * x * b1 - b2 + ck;
            b2 = b1;
            b1 = b0;
        }
        let value = x * b1 - b2 + c[0];
        // derivative series: c'_{k-1} = c'_{k+1} + 2k c_k
        let n = c.len();
        let mut d = vec![0.0; n + 1];
        for k in (1..n).rev() {
            d[k - 1] = d[k + 1] + 2.0 * k as f64 * c[k];
        }
        let (mut b1, mut b2) = (0.0, 0.0);
        for &dk in d[..n.saturating_sub(1)].iter().skip(1).rev() {
            let b0 = 2.0 * x * b1 - b2 + dk;
            b2 = b1;
            b1 = b0;
        }
        let dvalue = x * b1 - b2 + 0.5 * d[0];
        (value, dvalue * 2.0 / (self.b - self.a))
    }
}

/// The universal response functions of one geometry, interpolated in `ln S`:
/// `F_p, F_h` and, with indentation, `δ_p, δ_h` (module docs).
#[derive(Clone, Debug)]
pub struct ResponseTable {
    indenter: Indenter,
    indentation: bool,
    options: SolverOptions,
    panels: HashMap<i32, Panel>,
}

impl ResponseTable {
    /// An empty table (panels are built on demand).
    pub fn new(indenter: Indenter, indentation: bool, step: Option<f64>) -> ResponseTable {
        let options = match step {
            Some(h) => SolverOptions::with_step(h),
            None => SolverOptions::for_geometry(&Model::half_space(indenter)),
        };
        ResponseTable {
            indenter,
            indentation,
            options,
            panels: HashMap::new(),
        }
    }

    fn functions(&self) -> usize {
        if self.indentation {
            4
        } else {
            2
        }
    }

    /// `[F_p, F_h, δ_p, δ_h]` at `S` from the solver.
    fn direct(&self, s: f64) -> Result<Vec<f64>> {
        let (g, o) = (Model::half_space(self.indenter), &self.options);
        if !self.indentation {
            let r = Response::new(g, s, &o.grid)?;
            return Ok(vec![r.nonadhesive_load(), r.load_per_adhesion()]);
        }
        let p0 = solve(&Problem::new(g, s, Condition::Adhesion(0.0))?, o)?;
        let p1 = solve(&Problem::new(g, s, Condition::Adhesion(1.0))?, o)?;
        Ok(vec![
            p0.load,
            p1.load - p0.load,
            p0.indentation(),
            p1.indentation() - p0.indentation(),
        ])
    }

    fn panel(&mut self, k: i32) -> Result<&Panel> {
        if !self.panels.contains_key(&k) {
            let ln10 = std::f64::consts::LN_10;
            let (a, b) = (k as f64 * ln10, (k + 1) as f64 * ln10);
            let n = PANEL_NODES;
            let nodes = (0..n)
                .map(|i| {
                    let x = (PI * (i as f64 + 0.5) / n as f64).cos();
                    let lam = 0.5 * (a + b) + 0.5 * (b - a) * x;
                    self.direct(lam.exp().clamp(TENSION_RANGE.0, TENSION_RANGE.1))
                })
                .collect::<Result<Vec<_>>>()?;
            let values: Vec<Vec<f64>> = (0..self.functions())
                .map(|j| nodes.iter().map(|v| v[j]).collect())
                .collect();
            let coefficients = values
                .iter()
                .map(|f| {
                    (0..n)
                        .map(|m| {
                            let sum: f64 = (0..n)
                                .map(|i| f[i] * (PI * m as f64 * (i as f64 + 0.5) / n as f64).cos())
                                .sum();
                            sum * if m == 0 { 1.0 } else { 2.0 } / n as f64
                        })
                        .collect()
                })
                .collect();
            self.panels.insert(k, Panel { a, b, coefficients });
        }
        Ok(&self.panels[&k])
    }

    /// Values and `d/d ln S` of `[F_p, F_h, (δ_p, δ_h)]` at `S ∈ [1e-6, 1e6]`.
    pub fn eval(&mut self, s: f64) -> Result<Vec<(f64, f64)>> {
        if !(s.is_finite() && (TENSION_RANGE.0..=TENSION_RANGE.1).contains(&s)) {
            return Err(Error::InvalidParameter {
                name: "S (surface tension number)",
                value: s,
                range: "finite and in [1e-6, 1e6]".into(),
            });
        }
        let lam = s.ln();
        let k = ((lam / std::f64::consts::LN_10).floor() as i32).clamp(-6, 5);
        let nf = self.functions();
        let p = self.panel(k)?;
        Ok((0..nf).map(|j| p.eval(j, lam)).collect())
    }
}

/// Measured data: load `P_i` (N or N/m), contact size `ℓ_i` (m), optionally indentation `δ_i`.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct FitData {
    /// Loads.
    pub load: Vec<f64>,
    /// Contact sizes.
    pub contact_size: Vec<f64>,
    /// Indentations (sphere only), if measured.
    pub indentation: Option<Vec<f64>>,
}

/// Optional error bars of measured data (drawn by `elastocap fit --plot`; the fit is
/// unweighted).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FitErrorBars {
    /// Column `load_error` (N or N/m).
    pub load: Option<Vec<f64>>,
    /// Column `indentation_error` (m).
    pub indentation: Option<Vec<f64>>,
}

/// Reads measured data from a table ([`crate::physical::table`]: CSV, also tab- or
/// semicolon-separated, `#` comments): a header with `load`, `contact_size` (`> 0`) and
/// optionally `indentation`, and the optional error-bar columns `load_error` and
/// `indentation_error` (`>= 0`; `indentation_error` only with `indentation`, else ignored);
/// other columns are ignored. `name` names the source in the errors
/// ([`Error::InvalidData`], with line and column). A header without rows gives empty data.
pub fn read_fit_data(text: &str, name: &str) -> Result<(FitData, FitErrorBars)> {
    use crate::physical::table::{Column, DataTable, Delimiter};
    let table = DataTable::parse(text, name, Delimiter::Auto)?;
    let mut columns = vec![
        Column::required("load"),
        Column::required("contact_size").positive(),
        Column::optional("indentation"),
        Column::optional("load_error").non_negative(),
    ];
    if table.column_index("indentation")?.is_some() {
        columns.push(Column::optional("indentation_error").non_negative());
    }
    let mut values = table.columns(&columns)?.into_iter();
    let mut next = || values.next().flatten();
    let load = next().unwrap_or_default();
    let contact_size = next().unwrap_or_default();
    let indentation = next();
    let bars = FitErrorBars {
        load: next(),
        indentation: next(),
    };
    Ok((
        FitData {
            load,
            contact_size,
            indentation,
        },
        bars,
    ))
}

/// Options of [`fit`].
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct FitOptions {
    /// Fixed surface tension `γ` (N/m); `None` fits it too.
    pub surface_tension: Option<f64>,
    /// Sinc step of the solver (default: the geometry's).
    pub step: Option<f64>,
}

/// One fitted parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// The name, e.g. `"shear_modulus"`.
    pub name: &'static str,
    /// The estimate.
    pub value: f64,
    /// Its standard error.
    pub standard_error: f64,
}

/// The result of [`fit`].
#[derive(Clone, Debug, PartialEq)]
pub struct FitResult {
    /// The fitted material (with the given γ when it was fixed).
    pub material: Material,
    /// The fitted parameters in the order `shear_modulus, work_of_adhesion[, surface_tension]`.
    pub parameters: Vec<Estimate>,
    /// Correlation matrix of the parameters (same order).
    pub correlation: Vec<Vec<f64>>,
    /// Residuals of the load, `f(ℓ_i) − P_i`.
    pub load_residuals: Vec<f64>,
    /// Residuals of the indentation, `δ(ℓ_i) − δ_i`, if measured.
    pub indentation_residuals: Option<Vec<f64>>,
    /// Root-mean-square load residual.
    pub load_rms: f64,
    /// Root-mean-square indentation residual.
    pub indentation_rms: Option<f64>,
    /// Model loads at the measured sizes.
    pub model_load: Vec<f64>,
    /// Model indentations at the measured sizes.
    pub model_indentation: Option<Vec<f64>>,
    /// Residual evaluations of the optimiser.
    pub evaluations: usize,
    /// Warnings (e.g. a poorly determined parameter, the small-slope limit). A best fit with
    /// `W > 2γ` is an error, not a result.
    pub warnings: Vec<String>,
}

/// The least-squares problem for the crate's optimiser.
struct Problem3<'a> {
    indenter: Indenter,
    radius: f64,
    data: &'a FitData,
    fixed_gamma: Option<f64>,
    table: &'a mut ResponseTable,
    load_weight: f64,
    indentation_weight: f64,
    params: DVector<f64>,
    residuals: Option<DVector<f64>>,
    jacobian: Option<DMatrix<f64>>,
    failure: Option<Error>,
}

/// Model values and their derivatives with respect to `(ln μ, ln W, ln γ)` at one size.
struct ModelPoint {
    load: f64,
    load_grad: [f64; 3],
    indentation: f64,
    indentation_grad: [f64; 3],
}

fn model_point(
    table: &mut ResponseTable,
    indenter: Indenter,
    radius: f64,
    (mu, w, gamma): (f64, f64, f64),
    l: f64,
) -> Result<ModelPoint> {
    let s = PI * gamma / (2.0 * mu * l);
    let a = radius * (2.0 * w / gamma).sqrt() / l;
    let v = table.eval(s)?;
    let ((fp, dfp), (fh, dfh)) = (v[0], v[1]);
    let scale = match indenter {
        Indenter::Sphere => 16.0 * mu * l.powi(3) / (3.0 * radius),
        Indenter::Cylinder => PI * mu * l * l / radius,
    };
    let f = fp + a * fh;
    let df_dlam = dfp + a * dfh;
    // ∂ ln S: −1 (ln μ), 0 (ln W), +1 (ln γ); ∂ ln A: 0, 1/2, −1/2; scale ∝ μ
    let load = scale * f;
    let load_grad = [
        load - scale * df_dlam,
        scale * 0.5 * a * fh,
        scale * (df_dlam - 0.5 * a * fh),
    ];
    let (indentation, indentation_grad) = if v.len() > 2 {
        let ((dp, ddp), (dh, ddh)) = (v[2], v[3]);
        let unit = l * l / radius;
        let d = dp + a * dh;
        let dd = ddp + a * ddh;
        (
            unit * d,
            [-unit * dd, unit * 0.5 * a * dh, unit * (dd - 0.5 * a * dh)],
        )
    } else {
        (0.0, [0.0; 3])
    };
    Ok(ModelPoint {
        load,
        load_grad,
        indentation,
        indentation_grad,
    })
}

impl Problem3<'_> {
    fn material(&self, p: &DVector<f64>) -> (f64, f64, f64) {
        let gamma = self.fixed_gamma.unwrap_or_else(|| p[2].exp());
        (p[0].exp(), p[1].exp(), gamma)
    }

    fn evaluate(&mut self) -> Result<(DVector<f64>, DMatrix<f64>)> {
        let n = self.data.load.len();
        let with_d = self.data.indentation.is_some();
        let m = if with_d { 2 * n } else { n };
        let np = self.params.len();
        let mut r = DVector::zeros(m);
        let mut j = DMatrix::zeros(m, np);
        let mat = self.material(&self.params.clone());
        for i in 0..n {
            let l = self.data.contact_size[i];
            let mp =
                model_point(self.table, self.indenter, self.radius, mat, l).map_err(
                    |e| match e {
                        Error::InvalidParameter { value, .. } => {
                            let f = crate::format::number;
                            Error::Unsupported(format!(
                                "the fit reached S = pi gamma/(2 mu l) = {} at data point {} \
                             (contact_size = {} m) with mu = {} Pa, gamma = {} N/m, outside \
                             the solver's range [1e-6, 1e6]: check the units of the data \
                             (contact sizes in m, loads in {})",
                                f(value),
                                i + 1,
                                f(l),
                                f(mat.0),
                                f(mat.2),
                                self.indenter.load_unit()
                            ))
                        }
                        e => e,
                    },
                )?;
            r[i] = (mp.load - self.data.load[i]) * self.load_weight;
            for k in 0..np {
                j[(i, k)] = mp.load_grad[k] * self.load_weight;
            }
            if let Some(d) = &self.data.indentation {
                r[n + i] = (mp.indentation - d[i]) * self.indentation_weight;
                for k in 0..np {
                    j[(n + i, k)] = mp.indentation_grad[k] * self.indentation_weight;
                }
            }
        }
        Ok((r, j))
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem3<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.params.copy_from(x);
        match self.evaluate() {
            Ok((r, j)) => {
                self.residuals = Some(r);
                self.jacobian = Some(j);
            }
            Err(e) => {
                // outside the solver's range: a large residual makes the optimiser step back
                let m = self.residuals.as_ref().map(|r| r.len()).unwrap_or(0);
                self.residuals = Some(DVector::from_element(m.max(1), 1e10));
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

/// Whether the least-squares gradient `Jᵀr` vanishes at the current point: `|Jᵀr|_k ≤ 1e-8
/// |J_k| |r|` for every parameter `k` (the cosine between the residual and each column of the
/// Jacobian is below 1e-8), or the residual is zero.
fn stationary(problem: &Problem3<'_>) -> bool {
    let (Some(r), Some(j)) = (problem.residuals.as_ref(), problem.jacobian.as_ref()) else {
        return false;
    };
    let rn = r.norm();
    if rn == 0.0 {
        return true;
    }
    (0..j.ncols()).all(|k| {
        let col = j.column(k);
        col.dot(r).abs() <= 1e-8 * col.norm() * rn
    })
}

/// The JKR linear fit for a start: sphere `P = μ·16ℓ³/(3R) − (μW)^{1/2}·4(2π)^{1/2}ℓ^{3/2}`
/// (eq. 16), cylinder `P = μ·πℓ²/R − (μW)^{1/2}·(8π)^{1/2}ℓ^{1/2}` (eq. 15). Returns `(μ, W)`.
fn jkr_start(indenter: Indenter, radius: f64, data: &FitData) -> (f64, f64) {
    let basis = |l: f64| match indenter {
        Indenter::Sphere => (
            16.0 * l.powi(3) / (3.0 * radius),
            -4.0 * (2.0 * PI).sqrt() * l.powf(1.5),
        ),
        Indenter::Cylinder => (PI * l * l / radius, -(8.0 * PI).sqrt() * l.sqrt()),
    };
    let (mut a11, mut a12, mut a22, mut b1, mut b2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (&p, &l) in data.load.iter().zip(&data.contact_size) {
        let (x, y) = basis(l);
        // relative weighting by the Hertz scale of each point
        let wt = 1.0 / (x * x);
        a11 += wt * x * x;
        a12 += wt * x * y;
        a22 += wt * y * y;
        b1 += wt * x * p;
        b2 += wt * y * p;
    }
    let det = a11 * a22 - a12 * a12;
    let (c1, c2) = if det.abs() > 1e-300 {
        ((b1 * a22 - b2 * a12) / det, (a11 * b2 - a12 * b1) / det)
    } else {
        (b1 / a11, 0.0)
    };
    let mu = if c1 > 0.0 && c1.is_finite() {
        c1
    } else {
        // Hertz-like: the median of P/x
        let mut r: Vec<f64> = data
            .load
            .iter()
            .zip(&data.contact_size)
            .map(|(&p, &l)| (p / basis(l).0).abs())
            .collect();
        r.sort_by(f64::total_cmp);
        r[r.len() / 2].max(f64::MIN_POSITIVE)
    };
    let w = if c2 > 0.0 && c2.is_finite() {
        c2 * c2 / mu
    } else {
        1e-3 * mu * data.contact_size.iter().sum::<f64>() / data.contact_size.len() as f64
    };
    (mu, w)
}

fn validate(indenter: Indenter, radius: f64, data: &FitData, options: &FitOptions) -> Result<()> {
    if !(radius.is_finite() && radius > 0.0) {
        return Err(Error::InvalidParameter {
            name: "R (indenter radius, m)",
            value: radius,
            range: "finite and > 0".into(),
        });
    }
    if let Some(g) = options.surface_tension {
        if !(g.is_finite() && g > 0.0) {
            return Err(Error::InvalidParameter {
                name: "gamma (surface tension, N/m)",
                value: g,
                range: "finite and > 0".into(),
            });
        }
    }
    let n = data.load.len();
    let p = if options.surface_tension.is_some() {
        2
    } else {
        3
    };
    if data.contact_size.len() != n {
        return Err(Error::InvalidParameter {
            name: "contact_size (data column)",
            value: data.contact_size.len() as f64,
            range: format!("as many values as the load column ({n})"),
        });
    }
    if n < p + 1 {
        return Err(Error::InvalidParameter {
            name: "N (number of data points)",
            value: n as f64,
            range: format!("at least {} to fit {p} parameters with errors", p + 1),
        });
    }
    for (i, (&f, &l)) in data.load.iter().zip(&data.contact_size).enumerate() {
        if !f.is_finite() {
            return Err(Error::InvalidParameter {
                name: "load (data)",
                value: f,
                range: format!("finite (data point {})", i + 1),
            });
        }
        if !(l.is_finite() && l > 0.0) {
            return Err(Error::InvalidParameter {
                name: "contact_size (data, m)",
                value: l,
                range: format!("finite and > 0 (data point {})", i + 1),
            });
        }
    }
    if data.load.iter().all(|&f| f == 0.0) {
        return Err(Error::InvalidParameter {
            name: "load (data)",
            value: 0.0,
            range: "not zero at every point (loads that are all zero determine neither mu nor W: \
                    every contact size would be a zero-load contact)"
                .into(),
        });
    }
    if let Some(d) = &data.indentation {
        if indenter == Indenter::Cylinder {
            return Err(Error::InvalidParameter {
                name: "indentation (data)",
                value: f64::NAN,
                range: "not used for the cylinder, whose 2-D indentation needs a reference \
                        point (fit loads only)"
                    .into(),
            });
        }
        if d.len() != n {
            return Err(Error::InvalidParameter {
                name: "indentation (data column)",
                value: d.len() as f64,
                range: format!("as many values as the load column ({n})"),
            });
        }
        if let Some((i, &v)) = d.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(Error::InvalidParameter {
                name: "indentation (data, m)",
                value: v,
                range: format!("finite (data point {})", i + 1),
            });
        }
    }
    Ok(())
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt()
}

/// Fits `μ, W` (and `γ` unless given) to measured loads at measured contact sizes (and
/// indentations), module docs. `radius` is the indenter radius `R` (m).
pub fn fit(
    indenter: Indenter,
    radius: f64,
    data: &FitData,
    options: &FitOptions,
) -> Result<FitResult> {
    validate(indenter, radius, data, options)?;
    let mut table = ResponseTable::new(indenter, data.indentation.is_some(), options.step);
    let (mu0, w0) = jkr_start(indenter, radius, data);
    let n = data.load.len();
    let mean_l = data.contact_size.iter().sum::<f64>() / n as f64;
    // γ starts: fixed, or spread so that S at the mean size runs over 1e-3 … 10
    let gammas: Vec<f64> = match options.surface_tension {
        Some(g) => vec![g],
        None => [1e-3, 1e-2, 1e-1, 1.0, 10.0]
            .iter()
            .map(|s| (2.0 * mu0 * mean_l * s / PI).max(0.5 * w0))
            .collect(),
    };
    let load_scale = 1.0 / rms(&data.load).max(f64::MIN_POSITIVE);
    let ind_scale = data
        .indentation
        .as_ref()
        .map(|d| 1.0 / rms(d).max(f64::MIN_POSITIVE))
        .unwrap_or(0.0);
    let run = |table: &mut ResponseTable,
               start: DVector<f64>,
               wl: f64,
               wd: f64|
     -> Result<(DVector<f64>, f64, usize)> {
        let mut problem = Problem3 {
            indenter,
            radius,
            data,
            fixed_gamma: options.surface_tension,
            table,
            load_weight: wl,
            indentation_weight: wd,
            params: start.clone(),
            residuals: None,
            jacobian: None,
            failure: None,
        };
        problem.set_params(&start);
        if let Some(e) = problem.failure.take() {
            return Err(e);
        }
        let (problem, report) = LevenbergMarquardt::new()
            .with_patience(200)
            .minimize(problem);
        // Converged: MINPACK's own tests, or "no further improvement possible" at a point whose
        // gradient Jᵀr vanishes to rounding (the optimum is flat to machine precision). Running
        // out of evaluations, or stalling elsewhere, is an error: the standard errors are only
        // computed at a verified optimum.
        use levenberg_marquardt::TerminationReason as T;
        let converged = match &report.termination {
            t if t.was_successful() => true,
            T::NoImprovementPossible(_) => stationary(&problem),
            _ => false,
        };
        if !converged {
            return Err(Error::Numerical(format!(
                "the fit did not converge ({:?} after {} evaluations): the data may not \
                 determine the parameters (too few points, too little adhesion, or the wrong \
                 units)",
                report.termination, report.number_of_evaluations
            )));
        }
        Ok((
            problem.params.clone(),
            report.objective_function,
            report.number_of_evaluations,
        ))
    };
    let mut best: Option<(DVector<f64>, f64)> = None;
    let mut evaluations = 0;
    let mut last_error = None;
    for &g in &gammas {
        let mut start = vec![mu0.ln(), w0.ln()];
        if options.surface_tension.is_none() {
            start.push(g.ln());
        }
        match run(&mut table, DVector::from_vec(start), load_scale, ind_scale) {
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
    // second pass with both kinds weighted by their own residual variance
    let (mut wl, mut wd) = (load_scale, ind_scale);
    if data.indentation.is_some() {
        let (rl, rd) = residuals(&mut table, indenter, radius, data, options, &params)?;
        wl = 1.0 / rms(&rl).max(f64::MIN_POSITIVE);
        wd = 1.0 / rms(rd.as_deref().unwrap_or(&[])).max(f64::MIN_POSITIVE);
        let (p, _, ev) = run(&mut table, params.clone(), wl, wd)?;
        evaluations += ev;
        params = p;
    }
    // covariance s² (JᵀJ)⁻¹ of the weighted problem
    let mut problem = Problem3 {
        indenter,
        radius,
        data,
        fixed_gamma: options.surface_tension,
        table: &mut table,
        load_weight: wl,
        indentation_weight: wd,
        params: params.clone(),
        residuals: None,
        jacobian: None,
        failure: None,
    };
    let (r, j) = problem.evaluate()?;
    let (mu, w, gamma) = problem.material(&params);
    let m = r.len();
    let np = params.len();
    let s2 = r.norm_squared() / (m - np) as f64;
    let jtj = j.transpose() * &j;
    let cov = jtj
        .try_inverse()
        .ok_or_else(|| {
            Error::Numerical(
                "the parameters are not determined by the data (singular J^T J)".into(),
            )
        })?
        .scale(s2);
    let values = [mu, w, gamma];
    let names = ["shear_modulus", "work_of_adhesion", "surface_tension"];
    let parameters: Vec<Estimate> = (0..np)
        .map(|k| Estimate {
            name: names[k],
            value: values[k],
            standard_error: values[k] * cov[(k, k)].max(0.0).sqrt(),
        })
        .collect();
    let correlation: Vec<Vec<f64>> = (0..np)
        .map(|a| {
            (0..np)
                .map(|b| cov[(a, b)] / (cov[(a, a)] * cov[(b, b)]).sqrt())
                .collect()
        })
        .collect();
    let (load_residuals, indentation_residuals) =
        residuals(&mut table, indenter, radius, data, options, &params)?;
    let model_load: Vec<f64> = load_residuals
        .iter()
        .zip(&data.load)
        .map(|(r, p)| r + p)
        .collect();
    let model_indentation = indentation_residuals.as_ref().map(|rd| {
        rd.iter()
            .zip(data.indentation.as_deref().unwrap_or(&[]))
            .map(|(r, d)| r + d)
            .collect()
    });
    let mut warnings = Vec::new();
    if w > 2.0 * gamma {
        // not a material (W = γ(1 + cos θ) ≤ 2γ): no result, a reason
        let f = crate::format::number;
        return Err(Error::NoSolution(format!(
            "the best fit has W = {} J/m^2 > 2 gamma = {} J/m^2, which no material has (W = \
             gamma (1 + cos theta)): the data are not consistent with the model{}",
            f(w),
            f(2.0 * gamma),
            if options.surface_tension.is_some() {
                " at this fixed gamma"
            } else {
                "; fixing gamma (--surface-tension) may help"
            }
        )));
    }
    for e in &parameters {
        if e.standard_error > 0.5 * e.value {
            warnings.push(format!(
                "{} is poorly determined by these data (standard error {:.2e} of {:.2e})",
                e.name, e.standard_error, e.value
            ));
        }
    }
    let material = Material::new(radius, mu, gamma, w)?;
    if let Some(msg) = material.small_slope_warning() {
        warnings.push(msg);
    }
    Ok(FitResult {
        material,
        parameters,
        correlation,
        load_rms: rms(&load_residuals),
        indentation_rms: indentation_residuals.as_deref().map(rms),
        load_residuals,
        indentation_residuals,
        model_load,
        model_indentation,
        evaluations,
        warnings,
    })
}

/// Unweighted residuals at parameters `p` (log parameters).
fn residuals(
    table: &mut ResponseTable,
    indenter: Indenter,
    radius: f64,
    data: &FitData,
    options: &FitOptions,
    p: &DVector<f64>,
) -> Result<(Vec<f64>, Option<Vec<f64>>)> {
    let gamma = options.surface_tension.unwrap_or_else(|| p[2].exp());
    let mat = (p[0].exp(), p[1].exp(), gamma);
    let mut rl = Vec::with_capacity(data.load.len());
    let mut rd = Vec::new();
    for (i, &l) in data.contact_size.iter().enumerate() {
        let mp = model_point(table, indenter, radius, mat, l)?;
        rl.push(mp.load - data.load[i]);
        if let Some(d) = &data.indentation {
            rd.push(mp.indentation - d[i]);
        }
    }
    Ok((rl, data.indentation.is_some().then_some(rd)))
}

/// The model load `f(ℓ)` (and indentation for the sphere) of a material at contact sizes `ℓ`,
/// from the table (for plotting a fitted curve cheaply).
pub fn model_curve(
    indenter: Indenter,
    material: &Material,
    sizes: &[f64],
    indentation: bool,
    step: Option<f64>,
) -> Result<Vec<(f64, Option<f64>)>> {
    let mut table = ResponseTable::new(indenter, indentation, step);
    let m = material;
    sizes
        .iter()
        .map(|&l| {
            let mp = model_point(
                &mut table,
                indenter,
                m.radius,
                (m.shear_modulus, m.work_of_adhesion, m.surface_tension),
                l,
            )?;
            Ok((mp.load, indentation.then_some(mp.indentation)))
        })
        .collect()
}
