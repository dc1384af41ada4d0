//! Python bindings of elastocap: the extension module `elastocap._elastocap`, re-exported by the
//! pure-Python package `elastocap` (`python/elastocap`). Built by maturin from the root
//! `pyproject.toml`; see `docs/python-section.md`.
//!
//! Every error of the library becomes a `ValueError` with the library's message (the text the
//! CLI prints after `error: `); arguments that only the bindings have (`points`, `threads`,
//! `step`, the choice between `A` and `F`) are checked here, with messages of the same form.
//! The solves run with the GIL released.

// The Python API uses the paper's symbols S, A, F as argument names.
#![allow(non_snake_case)]

mod args;
mod physical;
mod report;
mod similarity;
mod solution;
mod sweep;

use pyo3::prelude::*;

/// Adhesive contacts with surface tension (Karpitschka, van Wijngaarden & Snoeijer): the
/// compiled core of the `elastocap` package.
#[pymodule]
fn _elastocap(m: &Bound<'_, PyModule>) -> PyResult<()> {
    use elastocap::problem::{ADHESION_RANGE, LOAD_LIMIT, TENSION_RANGE};
    // the solver's n × n temporaries reused from the heap instead of mapped again at every
    // solve (glibc's thresholds: `elastocap::numerics::allocator`; the process keeps up to
    // 64 MiB of freed memory for reuse)
    elastocap::numerics::allocator::tune();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("TENSION_RANGE", TENSION_RANGE)?;
    m.add("ADHESION_RANGE", ADHESION_RANGE)?;
    m.add("LOAD_LIMIT", LOAD_LIMIT)?;
    m.add("STEP_RANGE", args::STEP_RANGE)?;
    m.add_class::<solution::PySolution>()?;
    m.add_class::<solution::PyProfile>()?;
    m.add_class::<sweep::PySweep>()?;
    m.add_class::<similarity::PySimilarity>()?;
    m.add_function(wrap_pyfunction!(solution::cylinder, m)?)?;
    m.add_function(wrap_pyfunction!(solution::sphere, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(similarity::similarity, m)?)?;
    m.add_function(wrap_pyfunction!(physical::_contact, m)?)?;
    m.add_function(wrap_pyfunction!(physical::_pulloff, m)?)?;
    m.add_function(wrap_pyfunction!(physical::_fit, m)?)?;
    m.add_function(wrap_pyfunction!(physical::_model_curve, m)?)?;
    m.add_function(wrap_pyfunction!(physical::_force_curve, m)?)?;
    m.add_function(wrap_pyfunction!(physical::_fit_force, m)?)?;
    Ok(())
}
