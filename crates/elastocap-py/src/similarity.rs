//! `similarity`: the universal edge function 𝓗(ζ) of eqs. 12–14.

use crate::args::{array, value_error};
use elastocap::similarity::{self as sim, Evaluation};
use numpy::{AllowTypeChange, PyArrayDyn, PyArrayLikeDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// 𝓗, 𝓗', 𝓗'' (paper eqs. 12–14) at ``zeta`` ≥ 0, from the Wiener–Hopf closed form.
///
/// Parameters
/// ----------
/// zeta : float or array_like, optional
///     Similarity variable ζ = (X − 1)/S, finite and ≥ 0, any shape. Default: the CLI's
///     1e-6, 1e-5, …, 1e6.
///
/// Returns
/// -------
/// Similarity
///     Arrays ``zeta``, ``H``, ``H1``, ``H2`` (𝓗''(0) = +inf) with their error estimates
///     ``H_error``, ``H1_error``, ``H2_error``, all of the shape of ``zeta`` (0-d for a
///     float), and the floats ``log_constant`` (c in 𝓗'' ≈ −ln ζ + c) and
///     ``asymptote_coefficient`` (lim −π√ζ 𝓗'(ζ) = 1).
///
/// Raises
/// ------
/// ValueError
///     If some ζ is negative or not finite.
#[pyfunction]
#[pyo3(signature = (zeta=None))]
pub fn similarity(
    py: Python<'_>,
    zeta: Option<PyArrayLikeDyn<'_, f64, AllowTypeChange>>,
) -> PyResult<PySimilarity> {
    let (shape, values): (Vec<usize>, Vec<f64>) = match &zeta {
        Some(z) => (z.shape().to_vec(), z.as_array().iter().copied().collect()),
        None => {
            let v: Vec<f64> = (-6..=6).map(|e| 10f64.powi(e)).collect();
            (vec![v.len()], v)
        }
    };
    let (evaluations, log_constant, asymptote_coefficient) = py
        .detach(|| {
            let e = values
                .iter()
                .map(|&z| sim::evaluate_with_error(z))
                .collect::<Result<Vec<Evaluation>, _>>()?;
            Ok::<_, sim::SimilarityError>((e, sim::log_constant(), sim::asymptote_coefficient()))
        })
        .map_err(value_error)?;
    let col = |f: fn(&Evaluation) -> f64| -> PyResult<Py<PyArrayDyn<f64>>> {
        Ok(array(py, &shape, evaluations.iter().map(f).collect())?.unbind())
    };
    Ok(PySimilarity {
        zeta: col(|e| e.values.zeta)?,
        H: col(|e| e.values.h)?,
        H1: col(|e| e.values.h1)?,
        H2: col(|e| e.values.h2)?,
        H_error: col(|e| e.error.h)?,
        H1_error: col(|e| e.error.h1)?,
        H2_error: col(|e| e.error.h2)?,
        log_constant,
        asymptote_coefficient,
    })
}

/// The result of :func:`similarity`: NumPy arrays of the shape of ``zeta`` and two constants.
#[pyclass(name = "Similarity", module = "elastocap", frozen)]
pub struct PySimilarity {
    /// ζ.
    #[pyo3(get)]
    zeta: Py<PyArrayDyn<f64>>,
    /// 𝓗(ζ), with 𝓗(0) = 0.
    #[pyo3(get)]
    H: Py<PyArrayDyn<f64>>,
    /// 𝓗'(ζ), with 𝓗'(0) = −1.
    #[pyo3(get)]
    H1: Py<PyArrayDyn<f64>>,
    /// 𝓗''(ζ) (the scaled stress of eq. 14); +inf at ζ = 0.
    #[pyo3(get)]
    H2: Py<PyArrayDyn<f64>>,
    /// Estimated absolute error of 𝓗.
    #[pyo3(get)]
    H_error: Py<PyArrayDyn<f64>>,
    /// Estimated absolute error of 𝓗'.
    #[pyo3(get)]
    H1_error: Py<PyArrayDyn<f64>>,
    /// Estimated absolute error of 𝓗''.
    #[pyo3(get)]
    H2_error: Py<PyArrayDyn<f64>>,
    /// c = lim [𝓗''(ζ) + ln ζ] as ζ → 0 (= 1 − γ − ln π), computed.
    #[pyo3(get)]
    log_constant: f64,
    /// lim −π√ζ 𝓗'(ζ) as ζ → ∞ (= 1), computed.
    #[pyo3(get)]
    asymptote_coefficient: f64,
}

#[pymethods]
impl PySimilarity {
    /// The keys of the CLI's ``similarity --json`` (with +inf where it writes null) and the
    /// error estimates, as a dict.
    fn as_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("zeta", self.zeta.bind(py))?;
        d.set_item("H", self.H.bind(py))?;
        d.set_item("H1", self.H1.bind(py))?;
        d.set_item("H2", self.H2.bind(py))?;
        d.set_item("H_error", self.H_error.bind(py))?;
        d.set_item("H1_error", self.H1_error.bind(py))?;
        d.set_item("H2_error", self.H2_error.bind(py))?;
        d.set_item("log_constant", self.log_constant)?;
        d.set_item("asymptote_coefficient", self.asymptote_coefficient)?;
        Ok(d)
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Similarity(shape {:?}, log_constant={:?}, asymptote_coefficient={:?})",
            self.zeta.bind(py).shape(),
            self.log_constant,
            self.asymptote_coefficient
        )
    }
}
