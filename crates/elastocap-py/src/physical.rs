//! The physical-units layer (`elastocap::physical`, `elastocap::fit`): `_contact`, `_pulloff`,
//! `_fit`, `_model_curve`. Each returns a dict with the keys and values of the CLI's `--json`
//! output (without `version`) and the warnings the CLI prints on stderr; the Python package
//! (`python/elastocap/_physical.py`) wraps them in typed result classes.

use crate::args::value_error;
use elastocap::fit::{fit, model_curve, FitData, FitOptions};
use elastocap::physical::{
    contact_at_load, contact_at_size, omega, pull_off, wetting_angle, Contact, Control, Indenter,
    Material, Options, PullOff,
};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

fn indenter(geometry: &str) -> PyResult<Indenter> {
    match geometry {
        "sphere" => Ok(Indenter::Sphere),
        "cylinder" => Ok(Indenter::Cylinder),
        other => Err(value_error(format!(
            "invalid geometry {other:?}: must be \"cylinder\" or \"sphere\""
        ))),
    }
}

fn control(name: &str) -> PyResult<Control> {
    match name {
        "load" => Ok(Control::Load),
        "displacement" => Ok(Control::Displacement),
        other => Err(value_error(format!(
            "invalid control {other:?}: must be \"load\" or \"displacement\""
        ))),
    }
}

/// The material from the CLI's options, with the CLI's `material` JSON object and the
/// small-slope warning.
struct MaterialInput {
    material: Material,
    youngs_modulus: Option<f64>,
    poisson: Option<f64>,
}

#[allow(clippy::too_many_arguments)]
fn material(
    radius: f64,
    surface_tension: f64,
    work_of_adhesion: f64,
    shear_modulus: Option<f64>,
    youngs_modulus: Option<f64>,
    poisson: Option<f64>,
    warnings: &mut Vec<String>,
) -> PyResult<MaterialInput> {
    const NAMES: &str = "mu (shear modulus, Pa) and E (Young's modulus, Pa)";
    let material = match (shear_modulus, youngs_modulus) {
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
        (Some(mu), None) => {
            if let Some(nu) = poisson {
                return Err(value_error(elastocap::Error::InvalidParameter {
                    name: "nu (Poisson ratio)",
                    value: nu,
                    range: "given only with E (Young's modulus, Pa), youngs_modulus".into(),
                }));
            }
            Material::new(radius, mu, surface_tension, work_of_adhesion)
        }
        (None, Some(e)) => Material::from_youngs_modulus(
            radius,
            e,
            poisson.unwrap_or(0.5),
            surface_tension,
            work_of_adhesion,
        ),
    }
    .map_err(value_error)?;
    if let Some(w) = material.small_slope_warning() {
        warnings.push(w);
    }
    Ok(MaterialInput {
        material,
        youngs_modulus,
        poisson: youngs_modulus.map(|_| poisson.unwrap_or(0.5)),
    })
}

impl MaterialInput {
    fn json<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.material;
        let d = PyDict::new(py);
        d.set_item("radius", m.radius)?;
        d.set_item("shear_modulus", m.shear_modulus)?;
        d.set_item("surface_tension", m.surface_tension)?;
        d.set_item("work_of_adhesion", m.work_of_adhesion)?;
        d.set_item("youngs_modulus", self.youngs_modulus)?;
        d.set_item("poisson", self.poisson)?;
        Ok(d)
    }
}

fn contact_json<'py>(py: Python<'py>, c: &Contact) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("contact_size", c.contact_size)?;
    d.set_item("indentation", c.indentation)?;
    d.set_item("indentation_error", c.indentation_error)?;
    d.set_item("load", c.load)?;
    d.set_item("load_error", c.load_error)?;
    d.set_item("S", c.tension_number)?;
    d.set_item("A", c.adhesion_number)?;
    d.set_item("F", c.load_number)?;
    d.set_item("indentation_number", c.indentation_number)?;
    d.set_item("load_slope", c.load_slope)?;
    d.set_item("indentation_slope", c.indentation_slope)?;
    d.set_item("stable_load_control", c.stable_load_control)?;
    d.set_item("stable_displacement_control", c.stable_displacement_control)?;
    d.set_item(
        "branch",
        elastocap::physical::stability_name(c.stable_load_control),
    )?;
    d.set_item("regime", c.regime.name())?;
    d.set_item("unknowns", c.unknowns)?;
    Ok(d)
}

/// `(json, warnings)`: the CLI's `contact --json` (without `version`) and its stderr warnings.
#[pyfunction]
#[pyo3(signature = (geometry, radius, surface_tension, work_of_adhesion, shear_modulus=None,
                    youngs_modulus=None, poisson=None, load=None, contact_size=None,
                    reference_length=None, step=None))]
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
    let input = material(
        radius,
        surface_tension,
        work_of_adhesion,
        shear_modulus,
        youngs_modulus,
        poisson,
        &mut warnings,
    )?;
    let m = input.material;
    let opts = Options {
        step,
        reference_length,
    };
    let (branches, selected, notes, given) = py
        .detach(|| -> elastocap::Result<_> {
            Ok(match (load, contact_size) {
                (_, Some(l)) => {
                    let c = contact_at_size(ind, &m, l, &opts)?;
                    (vec![c], Some(0), Vec::new(), "contact_size")
                }
                (Some(p), None) => {
                    let r = contact_at_load(ind, &m, p, &opts)?;
                    (r.branches, r.selected, r.notes, "load")
                }
                (None, None) => unreachable!("checked above"),
            })
        })
        .map_err(value_error)?;
    let selected = selected.unwrap_or_else(|| {
        warnings.push(
            "no stable branch carries this load under load control; reporting the largest \
             contact"
                .into(),
        );
        branches.len() - 1
    });
    let c = &branches[selected];
    let theta = wetting_angle(&m);
    let doc = contact_json(py, c)?;
    doc.set_item("geometry", ind.name())?;
    doc.set_item("given", given)?;
    doc.set_item("omega", omega(ind, &m))?;
    doc.set_item("wetting_angle", theta)?;
    doc.set_item("wetting_angle_degrees", theta.to_degrees())?;
    doc.set_item("regime_description", c.regime.description())?;
    doc.set_item("slope_parameter", m.slope_parameter())?;
    doc.set_item("small_slope_warning", m.small_slope_warning())?;
    doc.set_item(
        "indentation_gauge",
        elastocap::physical::indentation_gauge(ind, &opts),
    )?;
    doc.set_item("multiple_solutions", branches.len() > 1)?;
    let list = PyList::empty(py);
    for b in &branches {
        list.append(contact_json(py, b)?)?;
    }
    doc.set_item("branches", list)?;
    doc.set_item("notes", notes)?;
    doc.set_item("material", input.json(py)?)?;
    doc.set_item("reference_length", opts.reference_length)?;
    let units = PyDict::new(py);
    units.set_item("contact_size", "m")?;
    units.set_item("indentation", "m")?;
    units.set_item("load", ind.load_unit())?;
    units.set_item("wetting_angle", "rad")?;
    units.set_item(
        "F",
        if ind == Indenter::Sphere {
            "3 f R/(16 mu l^3)"
        } else {
            "f R/(pi mu l^2)"
        },
    )?;
    doc.set_item("units", units)?;
    Ok((doc, warnings))
}

fn pull_off_json<'py>(py: Python<'py>, p: &PullOff, ind: Indenter) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("control", p.control.name())?;
    d.set_item("pull_off_force", p.force)?;
    d.set_item("pull_off_force_error", p.force_error)?;
    d.set_item("relative_error", p.force_error / p.force.abs())?;
    d.set_item("contact_size_at_pull_off", p.contact_size)?;
    d.set_item("contact_size_error", p.contact_size_error)?;
    d.set_item("indentation_at_pull_off", p.indentation)?;
    d.set_item("S", p.tension_number)?;
    d.set_item("A", p.adhesion_number)?;
    d.set_item("F", p.load_number.is_finite().then_some(p.load_number))?;
    d.set_item("omega", p.omega)?;
    d.set_item("jkr_pull_off_force", p.jkr_force)?;
    d.set_item("ratio_to_jkr", p.force / p.jkr_force.abs())?;
    d.set_item("liquid_asymptote", p.liquid_asymptote)?;
    d.set_item("load_unit", ind.load_unit())?;
    Ok(d)
}

/// `(json, warnings)`: the CLI's `pulloff --json` (without `version`) and its stderr warnings.
#[pyfunction]
#[pyo3(signature = (geometry, radius, surface_tension, work_of_adhesion, shear_modulus=None,
                    youngs_modulus=None, poisson=None, control="load", reference_length=None,
                    step=None))]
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
) -> PyResult<(Bound<'py, PyDict>, Vec<String>)> {
    let ind = indenter(geometry)?;
    let ctl = self::control(control)?;
    let mut warnings = Vec::new();
    let input = material(
        radius,
        surface_tension,
        work_of_adhesion,
        shear_modulus,
        youngs_modulus,
        poisson,
        &mut warnings,
    )?;
    let m = input.material;
    let opts = Options {
        step,
        reference_length,
    };
    let p = py
        .detach(|| pull_off(ind, &m, ctl, &opts))
        .map_err(value_error)?;
    let doc = pull_off_json(py, &p, ind)?;
    doc.set_item("geometry", ind.name())?;
    doc.set_item("liquid_pull_off_force", m.liquid_pull_off_force(ind))?;
    doc.set_item("wetting_angle", wetting_angle(&m))?;
    doc.set_item("material", input.json(py)?)?;
    doc.set_item("reference_length", opts.reference_length)?;
    Ok((doc, warnings))
}

/// `json`: the CLI's `fit --json` (without `version` and `plot`) plus `model_load` and
/// `model_indentation` (the CLI's `--out` columns).
#[pyfunction]
#[pyo3(signature = (geometry, radius, load, contact_size, indentation=None, surface_tension=None,
                    step=None))]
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
) -> PyResult<Bound<'py, PyDict>> {
    let ind = indenter(geometry)?;
    let points = load.len();
    let data = FitData {
        load,
        contact_size,
        indentation,
    };
    let options = FitOptions {
        surface_tension,
        step,
    };
    let r = py
        .detach(|| fit(ind, radius, &data, &options))
        .map_err(value_error)?;
    let m = &r.material;
    let est = |name: &str| {
        r.parameters
            .iter()
            .find(|e| e.name == name)
            .map(|e| e.standard_error)
    };
    let d = PyDict::new(py);
    d.set_item("geometry", ind.name())?;
    d.set_item("radius", radius)?;
    d.set_item("points", points)?;
    d.set_item("shear_modulus", m.shear_modulus)?;
    d.set_item("shear_modulus_error", est("shear_modulus"))?;
    d.set_item("work_of_adhesion", m.work_of_adhesion)?;
    d.set_item("work_of_adhesion_error", est("work_of_adhesion"))?;
    d.set_item("surface_tension", m.surface_tension)?;
    d.set_item("surface_tension_error", est("surface_tension"))?;
    d.set_item("surface_tension_fixed", surface_tension.is_some())?;
    d.set_item(
        "parameters",
        r.parameters.iter().map(|e| e.name).collect::<Vec<_>>(),
    )?;
    d.set_item("correlation", r.correlation.clone())?;
    d.set_item("load_rms", r.load_rms)?;
    d.set_item("indentation_rms", r.indentation_rms)?;
    d.set_item("load_residuals", r.load_residuals.clone())?;
    d.set_item("indentation_residuals", r.indentation_residuals.clone())?;
    d.set_item("omega", omega(ind, m))?;
    d.set_item("wetting_angle", wetting_angle(m))?;
    d.set_item("evaluations", r.evaluations)?;
    d.set_item("warnings", r.warnings.clone())?;
    d.set_item("model_load", r.model_load.clone())?;
    d.set_item("model_indentation", r.model_indentation.clone())?;
    Ok(d)
}

/// `(load, indentation or None)` of a material at contact sizes (the CLI's `fit --curve-out`).
#[pyfunction]
#[pyo3(signature = (geometry, radius, shear_modulus, surface_tension, work_of_adhesion,
                    contact_size, indentation=false, step=None))]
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
) -> PyResult<(Vec<f64>, Option<Vec<f64>>)> {
    let ind = indenter(geometry)?;
    let m = Material::new(radius, shear_modulus, surface_tension, work_of_adhesion)
        .map_err(value_error)?;
    let rows = py
        .detach(|| model_curve(ind, &m, &contact_size, indentation, step))
        .map_err(value_error)?;
    let load = rows.iter().map(|r| r.0).collect();
    let ind = indentation.then(|| rows.iter().map(|r| r.1.unwrap_or(f64::NAN)).collect());
    Ok((load, ind))
}
