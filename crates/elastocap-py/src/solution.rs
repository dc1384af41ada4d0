//! `cylinder`, `sphere`, the `Solution` and its `Profile`.

use crate::args::{self, array, value_error};
use elastocap::{
    Condition, Cylinder, Error, Geometry, Problem, ProfileError, ProfilePoint, Solution, Sphere,
};
use numpy::{AllowTypeChange, PyArrayDyn, PyArrayLikeDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A solution of either geometry.
pub enum Solved {
    Cylinder(Solution<Cylinder>),
    Sphere(Solution<Sphere>),
}

/// `with_solution!(solved, s => expr)`: `expr` with `s: &Solution<G>` for the right `G`.
macro_rules! with_solution {
    ($solved:expr, $s:ident => $body:expr) => {
        match $solved {
            Solved::Cylinder($s) => $body,
            Solved::Sphere($s) => $body,
        }
    };
}

/// Validates, then solves with the GIL released. Returns the solution and the sinc step used.
fn solve_geometry<G: Geometry>(
    py: Python<'_>,
    geometry: G,
    tension: f64,
    adhesion: Option<f64>,
    load: Option<f64>,
    step: Option<f64>,
) -> PyResult<(Solution<G>, f64)> {
    let condition = args::condition(adhesion, load)?;
    let problem = Problem::new(geometry, tension, condition).map_err(value_error)?;
    let options = args::options(&geometry, step)?;
    let solution = py
        .detach(|| elastocap::solve(&problem, &options))
        .map_err(value_error)?;
    Ok((solution, options.grid.step))
}

/// Solve the cylinder contact (plane strain, paper eq. 9) at surface tension number ``S``,
/// given exactly one of the adhesion number ``A`` (then the load ``F`` is computed) or the load
/// ``F`` in units of the Hertz load (then ``A`` is computed).
///
/// Parameters
/// ----------
/// S : float
///     Surface tension number S = πγ/(2μℓ), finite and in [1e-6, 1e6].
/// A : float, optional
///     Adhesion number A = (2WR²/(γℓ²))^(1/2), finite and in [0, 1e9] (edge slope u(1⁺) = 1 − A).
/// F : float, optional
///     Load f₂D R/(πμℓ²) (Hertz: 1; negative = tensile), |F| ≤ 1e12. A load above the
///     non-adhesive load F(A = 0) has no solution.
/// step : float, optional
///     Sinc step h of the solver, in [0.05, 0.6] (default 0.3); the error falls like exp(−c/h).
///
/// Returns
/// -------
/// Solution
///
/// Raises
/// ------
/// ValueError
///     Bad input (the message names the parameter and its valid range, as the CLI's), both or
///     neither of A and F, or no solution.
///
/// Examples
/// --------
/// >>> import elastocap
/// >>> sol = elastocap.cylinder(0.01, F=0.0)
/// >>> round(sol.A, 6)
/// 11.226937
#[pyfunction]
#[pyo3(signature = (S, A=None, F=None, *, step=None))]
pub fn cylinder(
    py: Python<'_>,
    S: f64,
    A: Option<f64>,
    F: Option<f64>,
    step: Option<f64>,
) -> PyResult<PySolution> {
    let (s, step) = solve_geometry(py, Cylinder, S, A, F, step)?;
    Ok(PySolution {
        inner: Solved::Cylinder(s),
        step,
    })
}

/// Solve the sphere contact (axisymmetric, THEORY.md) at surface tension number ``S``, given
/// exactly one of the adhesion number ``A`` or the load ``F``, in units of the Hertz load
/// 16μℓ³/(3R) (F = 3f₃D R/(16μℓ³)).
///
/// Parameters
/// ----------
/// S : float
///     Surface tension number, finite and in [1e-6, 1e6].
/// A : float, optional
///     Adhesion number, finite and in [0, 1e9].
/// F : float, optional
///     Load, |F| ≤ 1e12, at most the non-adhesive load F(A = 0).
/// step : float, optional
///     Sinc step h, in [0.05, 0.6] (default 0.2 for the sphere).
///
/// Returns
/// -------
/// Solution
///
/// Raises
/// ------
/// ValueError
///     As for :func:`cylinder`.
#[pyfunction]
#[pyo3(signature = (S, A=None, F=None, *, step=None))]
pub fn sphere(
    py: Python<'_>,
    S: f64,
    A: Option<f64>,
    F: Option<f64>,
    step: Option<f64>,
) -> PyResult<PySolution> {
    let (s, step) = solve_geometry(py, Sphere, S, A, F, step)?;
    Ok(PySolution {
        inner: Solved::Sphere(s),
        step,
    })
}

/// A solved contact: the numbers (floats) and, through :meth:`profile` and :meth:`evaluate`,
/// the fields H, u, H'' and the stress, each with an error estimate.
///
/// The attributes are those of the CLI's ``--json`` output: ``geometry`` ("cylinder" or
/// "sphere"), ``S``, ``A``, ``F``, ``given`` ("A" or "F"), ``u_edge`` (= 1 − A),
/// ``indentation``, ``edge_height``, ``error_estimate`` (absolute, of the computed number),
/// ``relative_error_estimate``, ``decay_residual``, ``unknowns``, ``step``, ``height_gauge``
/// and ``units``. Units: X = x/ℓ, H = hR/ℓ², stress in μℓ/R, indentation in ℓ²/R; F in units
/// of the Hertz load.
#[pyclass(name = "Solution", module = "elastocap", frozen)]
pub struct PySolution {
    inner: Solved,
    step: f64,
}

impl PySolution {
    fn computed(&self) -> f64 {
        with_solution!(&self.inner, s => match s.given {
            Condition::Adhesion(_) => s.load,
            Condition::Load(_) => s.adhesion,
        })
    }

    fn geometry_name(&self) -> &'static str {
        with_solution!(&self.inner, s => s.geometry.name())
    }

    /// Evaluates at every value of `values` (X or X − 1) with the GIL released.
    fn evaluate_many(
        &self,
        py: Python<'_>,
        values: Vec<f64>,
        gap: bool,
    ) -> PyResult<Vec<(ProfilePoint, ProfileError)>> {
        py.detach(|| {
            with_solution!(&self.inner, s => values
                .iter()
                .map(|&v| {
                    let p = if gap { s.evaluate_gap(v) } else { s.evaluate(v) }?;
                    Ok((p, s.evaluate_error(&p)))
                })
                .collect::<Result<Vec<_>, Error>>())
        })
        .map_err(value_error)
    }

    fn evaluate_array(
        &self,
        py: Python<'_>,
        values: PyArrayLikeDyn<'_, f64, AllowTypeChange>,
        gap: bool,
    ) -> PyResult<PyProfile> {
        let shape = values.shape().to_vec();
        let flat: Vec<f64> = values.as_array().iter().copied().collect();
        let points = self.evaluate_many(py, flat, gap)?;
        PyProfile::new(py, &shape, &points)
    }
}

#[pymethods]
impl PySolution {
    /// "cylinder" or "sphere".
    #[getter]
    fn geometry(&self) -> &'static str {
        self.geometry_name()
    }

    /// Surface tension number S.
    #[getter(S)]
    fn tension(&self) -> f64 {
        with_solution!(&self.inner, s => s.tension)
    }

    /// Adhesion number A (given or computed).
    #[getter(A)]
    fn adhesion(&self) -> f64 {
        with_solution!(&self.inner, s => s.adhesion)
    }

    /// Load F in units of the Hertz load (given or computed).
    #[getter(F)]
    fn load(&self) -> f64 {
        with_solution!(&self.inner, s => s.load)
    }

    /// What was given: "A" or "F".
    #[getter]
    fn given(&self) -> &'static str {
        with_solution!(&self.inner, s => args::given_name(s.given))
    }

    /// Edge slope u(1⁺) = 1 − A.
    #[getter]
    fn u_edge(&self) -> f64 {
        with_solution!(&self.inner, s => s.edge_slope())
    }

    /// Indentation δ = −H(0) = 1/2 − H(1), in units of ℓ²/R (gauge: ``height_gauge``).
    #[getter]
    fn indentation(&self) -> f64 {
        with_solution!(&self.inner, s => s.indentation())
    }

    /// Height at the contact edge, H(1).
    #[getter]
    fn edge_height(&self) -> f64 {
        with_solution!(&self.inner, s => s.edge_height())
    }

    /// Estimated absolute error of the computed number (F when A is given, A when F is).
    #[getter]
    fn error_estimate(&self) -> f64 {
        with_solution!(&self.inner, s => s.error_estimate)
    }

    /// ``error_estimate`` relative to the computed number.
    #[getter]
    fn relative_error_estimate(&self) -> f64 {
        self.error_estimate() / self.computed().abs().max(f64::MIN_POSITIVE)
    }

    /// The discrete solution's |u(∞)| (zero for the exact one): a check on the grid truncation.
    #[getter]
    fn decay_residual(&self) -> f64 {
        with_solution!(&self.inner, s => s.decay_residual)
    }

    /// Number of unknowns of the (fine) discretisation.
    #[getter]
    fn unknowns(&self) -> usize {
        with_solution!(&self.inner, s => s.unknowns())
    }

    /// The sinc step h used.
    #[getter]
    fn step(&self) -> f64 {
        self.step
    }

    /// The gauge of H, in words.
    #[getter]
    fn height_gauge(&self) -> &'static str {
        with_solution!(&self.inner, s => s.height_gauge())
    }

    /// The units of X, H, F, stress and indentation (as in the CLI's JSON).
    #[getter]
    fn units<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let load_unit = match self.geometry_name() {
            "cylinder" => "f_2D R/(pi mu l^2)",
            _ => "3 f_3D R/(16 mu l^3)",
        };
        let d = PyDict::new(py);
        d.set_item("X", "x/l")?;
        d.set_item("H", "h R/l^2")?;
        d.set_item("F", load_unit)?;
        d.set_item("stress", "mu l/R")?;
        d.set_item("indentation", "l^2/R")?;
        Ok(d)
    }

    /// The profile at ``points`` points (in [2, 1000000]): a quarter uniformly inside the
    /// contact, the rest log-spaced in X − 1 from 1e-4 min(S, 1) to 1e3 max(S, 1) — the points
    /// and columns of the CLI's ``--profile`` CSV.
    ///
    /// Returns
    /// -------
    /// Profile
    ///     1-D NumPy arrays ``X``, ``X_minus_1``, ``H``, ``u``, ``H2``, ``stress`` and their
    ///     estimated absolute errors ``H_error``, ``u_error``, ``H2_error``, ``stress_error``.
    #[pyo3(signature = (points=401))]
    fn profile(&self, py: Python<'_>, points: i64) -> PyResult<PyProfile> {
        let n = args::check_count(
            "points (number of profile points)",
            points,
            args::PROFILE_POINTS,
        )?;
        let pts = py.detach(|| {
            with_solution!(&self.inner, s => s
                .profile(n)
                .into_iter()
                .map(|p| (p, s.evaluate_error(&p)))
                .collect::<Vec<_>>())
        });
        PyProfile::new(py, &[pts.len()], &pts)
    }

    /// The fields at positions ``X`` (a float or an array of any shape; X ≥ 0, X ≠ 1): a
    /// :class:`Profile` whose arrays have the shape of ``X``. Just outside the edge prefer
    /// :meth:`evaluate_gap`, which keeps X − 1 exact.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If some X is negative, not finite, or 1.
    #[pyo3(signature = (X))]
    fn evaluate(
        &self,
        py: Python<'_>,
        X: PyArrayLikeDyn<'_, f64, AllowTypeChange>,
    ) -> PyResult<PyProfile> {
        self.evaluate_array(py, X, false)
    }

    /// The fields outside the contact at gaps ``X_minus_1`` = X − 1 > 0 (a float or an array),
    /// given exactly.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If some gap is not finite and positive.
    #[pyo3(signature = (X_minus_1))]
    fn evaluate_gap(
        &self,
        py: Python<'_>,
        X_minus_1: PyArrayLikeDyn<'_, f64, AllowTypeChange>,
    ) -> PyResult<PyProfile> {
        self.evaluate_array(py, X_minus_1, true)
    }

    /// The numbers as a dict with the keys of the CLI's ``--json`` output (without
    /// ``profile`` and ``version``).
    fn as_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("geometry", self.geometry())?;
        d.set_item("S", self.tension())?;
        d.set_item("A", self.adhesion())?;
        d.set_item("F", self.load())?;
        d.set_item("given", self.given())?;
        d.set_item("u_edge", self.u_edge())?;
        d.set_item("indentation", self.indentation())?;
        d.set_item("edge_height", self.edge_height())?;
        d.set_item("error_estimate", self.error_estimate())?;
        d.set_item("relative_error_estimate", self.relative_error_estimate())?;
        d.set_item("decay_residual", self.decay_residual())?;
        d.set_item("unknowns", self.unknowns())?;
        d.set_item("step", self.step)?;
        d.set_item("height_gauge", self.height_gauge())?;
        d.set_item("units", self.units(py)?)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "Solution(geometry='{}', S={:?}, A={:?}, F={:?}, given='{}', error_estimate={:e})",
            self.geometry(),
            self.tension(),
            self.adhesion(),
            self.load(),
            self.given(),
            self.error_estimate()
        )
    }
}

/// Fields of a solution at a set of points (from :meth:`Solution.profile`,
/// :meth:`Solution.evaluate` or :meth:`Solution.evaluate_gap`): NumPy float arrays, all of one
/// shape, named as the columns of the CLI's profile CSV.
///
/// ``X`` (x/ℓ), ``X_minus_1`` (X − 1, exact; negative inside the contact), ``inside`` (bool,
/// X < 1), ``H`` (hR/ℓ²), ``u`` (slope H'), ``H2`` (H''), ``stress`` (μℓ/R; σ = (2S/π)(u' + κu)
/// outside), and the estimated absolute errors ``H_error``, ``u_error``, ``H2_error``,
/// ``stress_error``. ``region`` gives "inside" / "outside" as in the CSV.
#[pyclass(name = "Profile", module = "elastocap", frozen)]
pub struct PyProfile {
    /// X = x/ℓ.
    #[pyo3(get)]
    X: Py<PyArrayDyn<f64>>,
    /// X − 1, exact (negative inside the contact).
    #[pyo3(get)]
    X_minus_1: Py<PyArrayDyn<f64>>,
    /// True inside the contact (X < 1).
    #[pyo3(get)]
    inside: Py<PyArrayDyn<bool>>,
    /// Surface height H = hR/ℓ².
    #[pyo3(get)]
    H: Py<PyArrayDyn<f64>>,
    /// Slope u = H'.
    #[pyo3(get)]
    u: Py<PyArrayDyn<f64>>,
    /// Curvature H'' (1 inside the contact).
    #[pyo3(get)]
    H2: Py<PyArrayDyn<f64>>,
    /// Normal stress in units of μℓ/R.
    #[pyo3(get)]
    stress: Py<PyArrayDyn<f64>>,
    /// Estimated absolute error of H.
    #[pyo3(get)]
    H_error: Py<PyArrayDyn<f64>>,
    /// Estimated absolute error of u.
    #[pyo3(get)]
    u_error: Py<PyArrayDyn<f64>>,
    /// Estimated absolute error of H''.
    #[pyo3(get)]
    H2_error: Py<PyArrayDyn<f64>>,
    /// Estimated absolute error of the stress.
    #[pyo3(get)]
    stress_error: Py<PyArrayDyn<f64>>,
    size: usize,
}

impl PyProfile {
    fn new(
        py: Python<'_>,
        shape: &[usize],
        points: &[(ProfilePoint, ProfileError)],
    ) -> PyResult<Self> {
        let col = |f: &dyn Fn(&ProfilePoint, &ProfileError) -> f64| -> PyResult<_> {
            let v = points.iter().map(|(p, e)| f(p, e)).collect();
            Ok(array(py, shape, v)?.unbind())
        };
        Ok(PyProfile {
            X: col(&|p, _| p.x)?,
            X_minus_1: col(&|p, _| p.gap)?,
            inside: array(py, shape, points.iter().map(|(p, _)| p.x < 1.0).collect())?.unbind(),
            H: col(&|p, _| p.height)?,
            u: col(&|p, _| p.slope)?,
            H2: col(&|p, _| p.curvature)?,
            stress: col(&|p, _| p.stress)?,
            H_error: col(&|_, e| e.height)?,
            u_error: col(&|_, e| e.slope)?,
            H2_error: col(&|_, e| e.curvature)?,
            stress_error: col(&|_, e| e.stress)?,
            size: points.len(),
        })
    }
}

#[pymethods]
impl PyProfile {
    /// "inside" / "outside" for each point (a NumPy array of str), as the CSV's ``region``.
    #[getter]
    fn region<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("numpy")?
            .getattr("where")?
            .call1((self.inside.bind(py), "inside", "outside"))
    }

    /// The columns of the CLI's profile CSV, in its order, as a dict of NumPy arrays.
    fn as_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("X", self.X.bind(py))?;
        d.set_item("X_minus_1", self.X_minus_1.bind(py))?;
        d.set_item("region", self.region(py)?)?;
        d.set_item("H", self.H.bind(py))?;
        d.set_item("u", self.u.bind(py))?;
        d.set_item("H2", self.H2.bind(py))?;
        d.set_item("stress", self.stress.bind(py))?;
        d.set_item("H_error", self.H_error.bind(py))?;
        d.set_item("u_error", self.u_error.bind(py))?;
        d.set_item("H2_error", self.H2_error.bind(py))?;
        d.set_item("stress_error", self.stress_error.bind(py))?;
        Ok(d)
    }

    /// Number of points.
    fn __len__(&self) -> usize {
        self.size
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Profile({} points, shape {:?})",
            self.size,
            self.X.bind(py).shape()
        )
    }
}
