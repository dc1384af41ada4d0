//! The library's result schema (`elastocap::report`) as Python objects: one conversion from the
//! serialised structs, so that the attributes and dicts of the package are the CLI's JSON keys
//! without a second, hand-written copy. Non-finite numbers are `None`, as in the JSON.

use crate::args::value_error;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use pyo3::IntoPyObjectExt;
use serde::Serialize;
use serde_json::Value;

/// A JSON value as a Python object (dict, list, str, int, float, bool, None).
pub fn value_to_py<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_bound_py_any(py)?,
        Value::Number(n) => {
            if n.is_f64() {
                n.as_f64().into_bound_py_any(py)?
            } else if let Some(u) = n.as_u64() {
                u.into_bound_py_any(py)?
            } else {
                n.as_i64().into_bound_py_any(py)?
            }
        }
        Value::String(s) => s.into_bound_py_any(py)?,
        Value::Array(a) => {
            let list = PyList::empty(py);
            for x in a {
                list.append(value_to_py(py, x)?)?;
            }
            list.into_any()
        }
        Value::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, value_to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// A result struct as a Python object.
pub fn to_py<'py, T: Serialize>(py: Python<'py>, doc: &T) -> PyResult<Bound<'py, PyAny>> {
    let v = elastocap::report::to_value(doc).map_err(value_error)?;
    value_to_py(py, &v)
}

/// A result struct as a Python dict, without the keys `skip` (e.g. `version`).
pub fn to_py_dict<'py, T: Serialize>(
    py: Python<'py>,
    doc: &T,
    skip: &[&str],
) -> PyResult<Bound<'py, PyDict>> {
    let mut v = elastocap::report::to_value(doc).map_err(value_error)?;
    if let Value::Object(o) = &mut v {
        for k in skip {
            o.remove(*k);
        }
    }
    Ok(value_to_py(py, &v)?.cast_into::<PyDict>()?)
}
