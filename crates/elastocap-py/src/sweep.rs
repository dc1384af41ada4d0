//! `sweep`: solves over log-spaced S at fixed A or F.

use crate::args::{self, value_error};
use elastocap::{Condition, Geometry, Model, Problem, SweepRow};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

fn run<G: Geometry>(
    py: Python<'_>,
    geometry: G,
    range: (f64, f64),
    points: usize,
    condition: Condition,
    threads: usize,
    step: Option<f64>,
) -> PyResult<(Vec<SweepRow>, f64)> {
    // the end points first, so that a bad one is reported as such (as the CLI does)
    for s in [range.0, range.1] {
        Problem::new(geometry, s, condition).map_err(value_error)?;
    }
    if range.0 > range.1 {
        return Err(value_error(format!(
            "invalid S_min {} > S_max {}: need S_min <= S_max",
            range.0, range.1
        )));
    }
    let options = args::options(&geometry, step)?;
    let tensions = elastocap::log_space(range.0, range.1, points);
    let rows = py
        .detach(|| elastocap::sweep(geometry, &tensions, condition, &options, threads, &|_| {}))
        .map_err(value_error)?;
    Ok((rows, options.grid.step))
}

/// Solve over ``points`` log-spaced values of S from ``S_min`` to ``S_max`` (inclusive) at fixed
/// adhesion number ``A`` or load ``F`` (exactly one): the rows of the CLI's ``sweep`` CSV, as
/// NumPy arrays.
///
/// Parameters
/// ----------
/// geometry : {"cylinder", "sphere"}
/// S_min, S_max : float
///     Smallest and largest S, finite and in [1e-6, 1e6], S_min ≤ S_max.
/// points : int
///     Number of values of S, in [1, 1000000].
/// A, F : float, optional
///     The fixed adhesion number or load (exactly one).
/// threads : int, optional
///     Worker threads, in [1, 256] (the results do not depend on it). The GIL is released.
/// step : float, optional
///     Sinc step h, in [0.05, 0.6] (default: 0.3 for the cylinder, 0.2 for the sphere).
///
/// Returns
/// -------
/// Sweep
///     Arrays ``S``, ``A``, ``F``, ``error_estimate``, ``u_edge``, ``indentation``,
///     ``unknowns``.
///
/// Raises
/// ------
/// ValueError
///     Bad input (message naming the parameter and its range) or no solution at some S.
#[pyfunction]
#[pyo3(signature = (geometry, S_min, S_max, points, A=None, F=None, *, threads=1, step=None,
                    layer=None, base=None, poisson=None))]
#[allow(clippy::too_many_arguments)]
pub fn sweep(
    py: Python<'_>,
    geometry: &str,
    S_min: f64,
    S_max: f64,
    points: i64,
    A: Option<f64>,
    F: Option<f64>,
    threads: i64,
    step: Option<f64>,
    layer: Option<f64>,
    base: Option<&str>,
    poisson: Option<f64>,
) -> PyResult<PySweep> {
    let substrate = args::substrate(layer, base, poisson)?;
    let condition = args::condition(A, F)?;
    let points = args::check_count("points (number of values of S)", points, args::SWEEP_POINTS)?;
    let threads = args::check_count("threads (worker threads)", threads, args::THREADS)?;
    let range = (S_min, S_max);
    let indenter = args::indenter(geometry)?;
    let (rows, step) = run(
        py,
        Model {
            indenter,
            substrate,
        },
        range,
        points,
        condition,
        threads,
        step,
    )?;
    let col = |f: fn(&SweepRow) -> f64| PyArray1::from_vec(py, rows.iter().map(f).collect());
    Ok(PySweep {
        geometry: indenter.name(),
        given: args::given_name(condition),
        step,
        S: col(|r| r.tension).unbind(),
        A: col(|r| r.adhesion).unbind(),
        F: col(|r| r.load).unbind(),
        error_estimate: col(|r| r.error_estimate).unbind(),
        u_edge: col(|r| 1.0 - r.adhesion).unbind(),
        indentation: col(|r| r.indentation).unbind(),
        unknowns: PyArray1::from_vec(py, rows.iter().map(|r| r.unknowns as i64).collect()).unbind(),
        indentation_error: col(|r| r.indentation_error).unbind(),
        size: rows.len(),
    })
}

/// The result of :func:`sweep`: 1-D NumPy arrays, one entry per value of S, named as the
/// columns of the CLI's sweep CSV.
#[pyclass(name = "Sweep", module = "elastocap", frozen)]
pub struct PySweep {
    /// "cylinder" or "sphere".
    #[pyo3(get)]
    geometry: &'static str,
    /// What was fixed: "A" or "F".
    #[pyo3(get)]
    given: &'static str,
    /// The sinc step h used.
    #[pyo3(get)]
    step: f64,
    /// Surface tension numbers (log-spaced).
    #[pyo3(get)]
    S: Py<PyArray1<f64>>,
    /// Adhesion numbers.
    #[pyo3(get)]
    A: Py<PyArray1<f64>>,
    /// Loads (units of the Hertz load).
    #[pyo3(get)]
    F: Py<PyArray1<f64>>,
    /// Estimated absolute errors of the computed quantity.
    #[pyo3(get)]
    error_estimate: Py<PyArray1<f64>>,
    /// Edge slopes u(1⁺) = 1 − A.
    #[pyo3(get)]
    u_edge: Py<PyArray1<f64>>,
    /// Indentations δ (ℓ²/R).
    #[pyo3(get)]
    indentation: Py<PyArray1<f64>>,
    /// Numbers of unknowns (int64).
    #[pyo3(get)]
    unknowns: Py<PyArray1<i64>>,
    /// Estimated absolute errors of the indentations.
    #[pyo3(get)]
    indentation_error: Py<PyArray1<f64>>,
    size: usize,
}

#[pymethods]
impl PySweep {
    /// The columns of the CLI's sweep CSV, in its order, as a dict of NumPy arrays.
    fn as_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("S", self.S.bind(py))?;
        d.set_item("A", self.A.bind(py))?;
        d.set_item("F", self.F.bind(py))?;
        d.set_item("error_estimate", self.error_estimate.bind(py))?;
        d.set_item("u_edge", self.u_edge.bind(py))?;
        d.set_item("indentation", self.indentation.bind(py))?;
        d.set_item("unknowns", self.unknowns.bind(py))?;
        d.set_item("indentation_error", self.indentation_error.bind(py))?;
        Ok(d)
    }

    /// Number of values of S.
    fn __len__(&self) -> usize {
        self.size
    }

    fn __repr__(&self) -> String {
        format!(
            "Sweep(geometry='{}', given='{}', {} points)",
            self.geometry, self.given, self.size
        )
    }
}
