//! The physical-units layer (`elastocap::physical`, `elastocap::fit`): `_contact`, `_pulloff`,
//! `_fit`, `_model_curve`, `_force_curve`, `_fit_force`. Each returns a dict with the keys and values of the CLI's `--json`
//! output (without `version`) and the warnings the CLI prints on stderr; the Python package
//! (`python/elastocap/_physical.py`) wraps them in typed result classes.

use crate::args::{indenter, value_error};
use crate::report::to_py_dict;
use elastocap::fit::{
    fit_with, model_curve_on, Covariance, FitData, FitErrorBars, FitOptions, Scatter, Uncertainty,
};
use elastocap::physical::{
    contacts, force_curve_threaded, pull_off, Control, ForceCurveOptions, Given, Material,
    MaterialSpec, Options,
};
use elastocap::report::{
    ContactReport, FitReport, ForceCurveReport, MaterialReport, PullOffReport,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

fn control(name: &str) -> PyResult<Control> {
    match name {
        "load" => Ok(Control::Load),
        "displacement" => Ok(Control::Displacement),
        other => Err(value_error(format!(
            "invalid control {other:?}: must be \"load\" or \"displacement\""
        ))),
    }
}

/// The material from the keywords (the library's [`MaterialSpec`]), with its report and the
/// small-slope warning.
#[allow(clippy::too_many_arguments)]
fn material(
    radius: f64,
    surface_tension: f64,
    work_of_adhesion: f64,
    shear_modulus: Option<f64>,
    youngs_modulus: Option<f64>,
    poisson: Option<f64>,
    warnings: &mut Vec<String>,
) -> PyResult<(Material, MaterialReport)> {
    const NAMES: &str = "mu (shear modulus, Pa) and E (Young's modulus, Pa)";
    match (shear_modulus, youngs_modulus) {
        (Some(_), Some(_)) => {
            return Err(value_error(format!(
                "give exactly one of {NAMES} (shear_modulus, youngs_modulus), not both"
            )))
        }
        (None, None) => {
            return Err(value_error(format!(
                "give exactly one of {NAMES} (shear_modulus, youngs_modulus): neither was given"
            )))
        }
        _ => {}
    }
    let spec = MaterialSpec {
        radius,
        shear_modulus,
        youngs_modulus,
        poisson,
        surface_tension,
        work_of_adhesion,
    };
    let (m, report) = spec.resolve().map_err(value_error)?;
    warnings.extend(m.small_slope_warning());
    Ok((m, report))
}

/// As [`material`], with `W = 0` admitted (the non-adhesive material of `force_curve`).
#[allow(clippy::too_many_arguments)]
fn material_allowing_no_adhesion(
    radius: f64,
    surface_tension: f64,
    work_of_adhesion: f64,
    shear_modulus: Option<f64>,
    youngs_modulus: Option<f64>,
    poisson: Option<f64>,
    warnings: &mut Vec<String>,
) -> PyResult<(Material, MaterialReport)> {
    if work_of_adhesion != 0.0 {
        return material(
            radius,
            surface_tension,
            work_of_adhesion,
            shear_modulus,
            youngs_modulus,
            poisson,
            warnings,
        );
    }
    // the modulus checks of `material`, then the library's non-adhesive resolution
    material(
        radius,
        surface_tension,
        surface_tension,
        shear_modulus,
        youngs_modulus,
        poisson,
        &mut Vec::new(),
    )?;
    let spec = MaterialSpec {
        radius,
        shear_modulus,
        youngs_modulus,
        poisson,
        surface_tension,
        work_of_adhesion,
    };
    let (m, report) = spec.resolve_allowing_no_adhesion().map_err(value_error)?;
    warnings.extend(m.small_slope_warning());
    Ok((m, report))
}

/// The layer of the keywords `thickness=` (m) and `base=` (the CLI's `--thickness`, `--base`),
/// with the material's Poisson ratio.
fn layer(
    thickness: Option<f64>,
    base: Option<&str>,
    poisson: Option<f64>,
) -> PyResult<Option<elastocap::physical::Layer>> {
    let Some(t) = thickness else {
        if base.is_some() {
            return Err(value_error(
                "base describes a layer: give its thickness (m) too, thickness=",
            ));
        }
        return Ok(None);
    };
    let base = match base {
        None => elastocap::model::layer::Base::Bonded,
        Some(b) => b.parse().map_err(value_error)?,
    };
    Ok(Some(elastocap::physical::Layer {
        thickness: t,
        base,
        poisson: poisson.unwrap_or(0.5),
    }))
}

/// `(json, warnings)`: the CLI's `contact --json` (without `version`) and its stderr warnings.
#[pyfunction]
#[pyo3(signature = (geometry, radius, surface_tension, work_of_adhesion, shear_modulus=None,
                    youngs_modulus=None, poisson=None, load=None, contact_size=None,
                    reference_length=None, step=None, thickness=None, base=None))]
#[allow(clippy::too_many_arguments)]
pub fn _contact<'py>(
    py: Python<'py>,
    geometry: &str,
    radius: f64,
    surface_tension: f64,
    work_of_adhesion: f64,
    shear_modulus: Option<f64>,
    youngs_modulus: Option<f64>,
    poisson: Option<f64>,
    load: Option<f64>,
    contact_size: Option<f64>,
    reference_length: Option<f64>,
    step: Option<f64>,
    thickness: Option<f64>,
    base: Option<&str>,
) -> PyResult<(Bound<'py, PyDict>, Vec<String>)> {
    let ind = indenter(geometry)?;
    let mut warnings = Vec::new();
    if load.is_some() == contact_size.is_some() {
        let how = if load.is_some() {
            ", not both"
        } else {
            ": neither was given"
        };
        return Err(value_error(format!(
            "give exactly one of P (load) and l (contact size, m) (load, contact_size){how}"
        )));
    }
    let (m, input) = material(
        radius,
        surface_tension,
        work_of_adhesion,
        shear_modulus,
        youngs_modulus,
        poisson,
        &mut warnings,
    )?;
    let opts = Options {
        step,
        reference_length,
        layer: layer(thickness, base, poisson)?,
    };
    let given = match (load, contact_size) {
        (_, Some(l)) => Given::ContactSize(l),
        (Some(p), None) => Given::Load(p),
        (None, None) => unreachable!("checked above"),
    };
    let solutions = py
        .detach(|| contacts(ind, &m, given, &opts))
        .map_err(value_error)?;
    let selected = solutions.selected.unwrap_or_else(|| {
        warnings.push(
            "no stable branch carries this load under load control; reporting the largest \
             contact"
                .into(),
        );
        solutions.branches.len() - 1
    });
    let report = ContactReport::new(ind, &input, &m, &opts, &solutions, selected, given.name());
    warnings.extend(m.contact_size_warning(report.selected.contact.contact_size));
    Ok((to_py_dict(py, &report, &["version"])?, warnings))
}

/// `(json, warnings)`: the CLI's `pulloff --json` (without `version`) and its stderr warnings.
#[pyfunction]
#[pyo3(signature = (geometry, radius, surface_tension, work_of_adhesion, shear_modulus=None,
                    youngs_modulus=None, poisson=None, control="load", reference_length=None,
                    step=None, thickness=None, base=None))]
#[allow(clippy::too_many_arguments)]
pub fn _pulloff<'py>(
    py: Python<'py>,
    geometry: &str,
    radius: f64,
    surface_tension: f64,
    work_of_adhesion: f64,
    shear_modulus: Option<f64>,
    youngs_modulus: Option<f64>,
    poisson: Option<f64>,
    control: &str,
    reference_length: Option<f64>,
    step: Option<f64>,
    thickness: Option<f64>,
    base: Option<&str>,
) -> PyResult<(Bound<'py, PyDict>, Vec<String>)> {
    let ind = indenter(geometry)?;
    let ctl = self::control(control)?;
    let mut warnings = Vec::new();
    let (m, input) = material(
        radius,
        surface_tension,
        work_of_adhesion,
        shear_modulus,
        youngs_modulus,
        poisson,
        &mut warnings,
    )?;
    let opts = Options {
        step,
        reference_length,
        layer: layer(thickness, base, poisson)?,
    };
    let p = py
        .detach(|| pull_off(ind, &m, ctl, &opts))
        .map_err(value_error)?;
    warnings.extend(m.contact_size_warning(p.contact_size));
    let report = PullOffReport::new(ind, &input, &m, &opts, &p);
    Ok((to_py_dict(py, &report, &["version"])?, warnings))
}

/// `json`: the CLI's `fit --json` (without `version` and `plot`) plus `model_load` and
/// `model_indentation` (the CLI's `--out` columns). Error bars weight the fit (the CLI's error
/// columns); `scatter` ("absolute", "relative") is the model without them, `covariance`
/// ("classical", "hc3", "error_bars") the method of the standard errors.
#[pyfunction]
#[pyo3(signature = (geometry, radius, load, contact_size, indentation=None, surface_tension=None,
                    step=None, load_error=None, indentation_error=None, contact_size_error=None,
                    scatter=None, covariance=None, thickness=None, base=None, poisson=None))]
#[allow(clippy::too_many_arguments)]
pub fn _fit<'py>(
    py: Python<'py>,
    geometry: &str,
    radius: f64,
    load: Vec<f64>,
    contact_size: Vec<f64>,
    indentation: Option<Vec<f64>>,
    surface_tension: Option<f64>,
    step: Option<f64>,
    load_error: Option<Vec<f64>>,
    indentation_error: Option<Vec<f64>>,
    contact_size_error: Option<Vec<f64>>,
    scatter: Option<&str>,
    covariance: Option<&str>,
    thickness: Option<f64>,
    base: Option<&str>,
    poisson: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let ind = indenter(geometry)?;
    let points = load.len();
    if thickness.is_none() && poisson.is_some() {
        return Err(value_error(
            "poisson is the layer's Poisson ratio: give its thickness (m) too, thickness=",
        ));
    }
    let data = FitData {
        load,
        contact_size,
        indentation,
    };
    let options = FitOptions {
        surface_tension,
        step,
        layer: layer(thickness, base, poisson)?,
    };
    let uncertainty = Uncertainty {
        errors: FitErrorBars {
            load: load_error,
            indentation: indentation_error,
            contact_size: contact_size_error,
        },
        scatter: scatter
            .map(|s| match s.parse::<Scatter>() {
                // the choice of the user is a model of data without error bars
                Ok(Scatter::ErrorBars) | Err(_) => Err(value_error(format!(
                    "invalid scatter {s:?}: must be \"absolute\" or \"relative\" (error bars: \
                     load_error=...)"
                ))),
                Ok(m) => Ok(m),
            })
            .transpose()?,
        covariance: covariance
            .map(|c| c.parse::<Covariance>().map_err(value_error))
            .transpose()?,
    };
    let r = py
        .detach(|| fit_with(ind, radius, &data, &uncertainty, &options))
        .map_err(value_error)?;
    let report = FitReport::new(ind, radius, points, surface_tension.is_some(), &r);
    let d = to_py_dict(py, &report, &["version", "plot"])?;
    d.set_item("model_load", r.model_load.clone())?;
    d.set_item("model_indentation", r.model_indentation.clone())?;
    Ok(d)
}

/// `(load, indentation or None)` of a material at contact sizes (the CLI's `fit --curve-out`).
#[pyfunction]
#[pyo3(signature = (geometry, radius, shear_modulus, surface_tension, work_of_adhesion,
                    contact_size, indentation=false, step=None, thickness=None, base=None,
                    poisson=None))]
#[allow(clippy::too_many_arguments)]
pub fn _model_curve(
    py: Python<'_>,
    geometry: &str,
    radius: f64,
    shear_modulus: f64,
    surface_tension: f64,
    work_of_adhesion: f64,
    contact_size: Vec<f64>,
    indentation: bool,
    step: Option<f64>,
    thickness: Option<f64>,
    base: Option<&str>,
    poisson: Option<f64>,
) -> PyResult<(Vec<f64>, Option<Vec<f64>>)> {
    let ind = indenter(geometry)?;
    let m = Material::new(radius, shear_modulus, surface_tension, work_of_adhesion)
        .map_err(value_error)?;
    let layer = layer(thickness, base, poisson)?;
    let rows = py
        .detach(|| model_curve_on(ind, &m, &contact_size, indentation, step, layer))
        .map_err(value_error)?;
    let load = rows.iter().map(|r| r.0).collect();
    let ind = indentation.then(|| rows.iter().map(|r| r.1.unwrap_or(f64::NAN)).collect());
    Ok((load, ind))
}

/// `(json, warnings)`: the CLI's `force-curve --json` (without `version` and `plot`) and its
/// stderr warnings and notes.
#[pyfunction]
#[pyo3(signature = (geometry, radius, surface_tension, work_of_adhesion, indentation_min,
                    indentation_max, points=101, shear_modulus=None, youngs_modulus=None,
                    poisson=None, reference_length=None, step=None, thickness=None, base=None,
                    threads=1))]
#[allow(clippy::too_many_arguments)]
pub fn _force_curve<'py>(
    py: Python<'py>,
    geometry: &str,
    radius: f64,
    surface_tension: f64,
    work_of_adhesion: f64,
    indentation_min: f64,
    indentation_max: f64,
    points: usize,
    shear_modulus: Option<f64>,
    youngs_modulus: Option<f64>,
    poisson: Option<f64>,
    reference_length: Option<f64>,
    step: Option<f64>,
    thickness: Option<f64>,
    base: Option<&str>,
    threads: i64,
) -> PyResult<(Bound<'py, PyDict>, Vec<String>)> {
    let ind = indenter(geometry)?;
    let threads =
        crate::args::check_count("threads (worker threads)", threads, crate::args::THREADS)?;
    let mut warnings = Vec::new();
    let (m, input) = material_allowing_no_adhesion(
        radius,
        surface_tension,
        work_of_adhesion,
        shear_modulus,
        youngs_modulus,
        poisson,
        &mut warnings,
    )?;
    let opts = Options {
        step,
        reference_length,
        layer: layer(thickness, base, poisson)?,
    };
    let curve = ForceCurveOptions {
        indentation_min,
        indentation_max,
        points,
    };
    let c = py
        .detach(|| force_curve_threaded(ind, &m, &curve, &opts, threads, &|_, _| {}))
        .map_err(value_error)?;
    let largest = c.points.iter().map(|p| p.contact_size).fold(0.0, f64::max);
    warnings.extend(c.notes.iter().cloned());
    warnings.extend(m.contact_size_warning(largest));
    let report = ForceCurveReport::new(ind, &input, &m, &opts, &c);
    Ok((to_py_dict(py, &report, &["version", "plot"])?, warnings))
}

/// `json`: the CLI's `fit-force --json` (without `version` and `plot`): the elastocapillary fit
/// of a force–indentation curve (`indentation` m, `force` N) and the Hertz and JKR fits beside
/// it. `segment` is "approach" or "retract"; `surface_tension` and `work_of_adhesion` fix those
/// parameters when given.
#[pyfunction]
#[pyo3(signature = (indentation, force, radius, geometry="sphere", surface_tension=None,
                    work_of_adhesion=None, segment="approach", shear_modulus_start=None,
                    poisson=None, step=None))]
#[allow(clippy::too_many_arguments)]
pub fn _fit_force<'py>(
    py: Python<'py>,
    indentation: Vec<f64>,
    force: Vec<f64>,
    radius: f64,
    geometry: &str,
    surface_tension: Option<f64>,
    work_of_adhesion: Option<f64>,
    segment: &str,
    shear_modulus_start: Option<f64>,
    poisson: Option<f64>,
    step: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    use elastocap::fit_force::{fit_force, CurveSegment, FitForceOptions, ForceData};
    let ind = indenter(geometry)?;
    let segment: CurveSegment = segment.parse().map_err(|_| {
        value_error(format!(
            "invalid segment {segment:?}: must be \"approach\" or \"retract\""
        ))
    })?;
    let data = ForceData {
        indentation,
        force,
        lines: None,
    };
    let options = FitForceOptions {
        surface_tension,
        work_of_adhesion,
        segment,
        shear_modulus_start,
        poisson,
        step,
    };
    let r = py
        .detach(|| fit_force(ind, radius, &data, &options))
        .map_err(value_error)?;
    let report = elastocap::report::FitForceReport::new(&data, &r);
    to_py_dict(py, &report, &["version", "plot"])
}
