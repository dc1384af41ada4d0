//! The result schema (`elastocap::report`): the published JSON Schemas in `docs/schema/` are the
//! ones the structs generate, every kind of result validates against its schema, corrupted
//! documents do not, and a geometry defined only here (a test-only `Geometry` impl) reaches the
//! solver, the report and the schema without any other edit.

use elastocap::kernel::{Abscissa, SincTables};
use elastocap::mesh::Grid;
use elastocap::physical::{
    contact_at_load, contact_at_size, pull_off, pull_off_against_omega, Control, Indenter,
    MaterialSpec, Options,
};
use elastocap::problem::{Geometry, LoadFunctional, SurfaceDisplacement};
use elastocap::report::{
    self, CollapseReport, ContactReport, FitReport, PullOffReport, SimilarityReport, SolutionReport,
};
use elastocap::{Condition, Cylinder, Model, Problem, SolverOptions};
use serde_json::Value;
use std::path::PathBuf;

fn schema_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/schema")
}

fn published(name: &str) -> Value {
    let path = schema_dir().join(format!("{name}.json"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    serde_json::from_str(&text).unwrap()
}

/// Validates `doc` against the published schema `name`; returns the error messages.
fn errors(name: &str, doc: &Value) -> Vec<String> {
    let schema = published(name);
    let v = jsonschema::validator_for(&schema).expect("a valid JSON Schema");
    v.iter_errors(doc).map(|e| e.to_string()).collect()
}

fn assert_valid(name: &str, doc: &Value) {
    let e = errors(name, doc);
    assert!(e.is_empty(), "{name}: {e:?}\n{doc:#}");
}

#[test]
fn published_schemas_are_up_to_date() {
    for (name, schema) in report::schemas() {
        let path = schema_dir().join(format!("{name}.json"));
        let text = std::fs::read_to_string(&path).unwrap_or_default();
        assert_eq!(
            text.trim_end(),
            schema.trim_end(),
            "{path:?} is stale: run `cargo run -p elastocap --example write_schemas`"
        );
    }
}

fn spec() -> MaterialSpec {
    MaterialSpec {
        radius: 1e-3,
        shear_modulus: Some(1e3),
        youngs_modulus: None,
        poisson: None,
        surface_tension: 0.03,
        work_of_adhesion: 1e-3,
    }
}

#[test]
fn dimensionless_solutions_validate() {
    for indenter in Indenter::ALL {
        for condition in [Condition::Load(0.0), Condition::Adhesion(2.0)] {
            let model = Model::half_space(indenter);
            let p = Problem::new(model, 0.1, condition).unwrap();
            let sol = elastocap::solve(&p, &SolverOptions::for_geometry(&model)).unwrap();
            let doc = report::to_value(&SolutionReport::new(&sol)).unwrap();
            assert_valid("solution", &doc);
            assert_eq!(doc["geometry"], indenter.name());
            assert_eq!(doc["units"]["F"], model.load_unit());
        }
    }
}

#[test]
fn physical_results_validate() {
    let (m, material) = spec().resolve().unwrap();
    for indenter in Indenter::ALL {
        let opts = Options::default();
        let sols = contact_at_load(indenter, &m, 0.0, &opts).unwrap();
        let sel = sols.selected.unwrap();
        let doc = ContactReport::new(indenter, &material, &m, &opts, &sols, sel, "load");
        assert_valid("contact", &report::to_value(&doc).unwrap());
        let c = contact_at_size(indenter, &m, 2e-4, &opts).unwrap();
        let one = elastocap::physical::LoadSolutions {
            load: c.load,
            branches: vec![c],
            selected: Some(0),
            notes: vec![],
        };
        let doc = ContactReport::new(indenter, &material, &m, &opts, &one, 0, "contact_size");
        assert_valid("contact", &report::to_value(&doc).unwrap());
        let p = pull_off(indenter, &m, Control::Load, &opts).unwrap();
        let doc = PullOffReport::new(indenter, &material, &m, &opts, &p);
        assert_valid("pulloff", &report::to_value(&doc).unwrap());
    }
    // a pull-off at a vanishing contact (liquid cylinder): S, A are infinite, written as null
    let p = pull_off_against_omega(Indenter::Cylinder, Control::Load, 1e4, None, None).unwrap();
    let (m, material) = MaterialSpec {
        radius: 1.0,
        shear_modulus: Some(1.0),
        youngs_modulus: None,
        poisson: None,
        surface_tension: 0.1 * 1e6,
        work_of_adhesion: 1.0,
    }
    .resolve()
    .unwrap();
    let doc = report::to_value(&PullOffReport::new(
        Indenter::Cylinder,
        &material,
        &m,
        &Options::default(),
        &p,
    ))
    .unwrap();
    assert_valid("pulloff", &doc);
}

#[test]
fn fit_similarity_and_collapse_validate() {
    let (m, _) = spec().resolve().unwrap();
    let sizes = elastocap::log_space(1.5e-4, 6e-4, 6);
    let curve = elastocap::fit::model_curve(Indenter::Sphere, &m, &sizes, false, None).unwrap();
    let data = elastocap::fit::FitData {
        load: curve.iter().map(|c| c.0).collect(),
        contact_size: sizes,
        indentation: None,
    };
    let options = elastocap::fit::FitOptions {
        surface_tension: Some(0.03),
        step: None,
        layer: None,
    };
    let r = elastocap::fit::fit(Indenter::Sphere, 1e-3, &data, &options).unwrap();
    let doc = FitReport::new(Indenter::Sphere, 1e-3, 6, true, &r);
    assert_valid("fit", &report::to_value(&doc).unwrap());

    let values: Vec<_> = [0.0, 1e-3, 1.0, 1e3]
        .iter()
        .map(|&z| elastocap::similarity::evaluate(z).unwrap())
        .collect();
    let doc = report::to_value(&SimilarityReport::new(&values)).unwrap();
    assert!(doc["H2"][0].is_null());
    assert_valid("similarity", &doc);

    let data = elastocap::collapse::collapse_with(Cylinder, 1e-2, &Default::default()).unwrap();
    assert_valid(
        "collapse",
        &report::to_value(&CollapseReport::new(&data)).unwrap(),
    );
}

#[test]
fn corrupted_documents_do_not_validate() {
    let model = Model::half_space(Indenter::Cylinder);
    let p = Problem::new(model, 0.3, Condition::Load(0.0)).unwrap();
    let sol = elastocap::solve(&p, &SolverOptions::for_geometry(&model)).unwrap();
    let good = report::to_value(&SolutionReport::new(&sol)).unwrap();
    assert_valid("solution", &good);
    let mut missing = good.clone();
    missing.as_object_mut().unwrap().remove("A");
    assert!(!errors("solution", &missing).is_empty());
    let mut extra = good.clone();
    extra["surprise"] = Value::from(1.0);
    assert!(!errors("solution", &extra).is_empty());
    let mut wrong = good.clone();
    wrong["unknowns"] = Value::from("many");
    assert!(!errors("solution", &wrong).is_empty());
    let mut given = good;
    given["given"] = Value::from("S");
    assert!(!errors("solution", &given).is_empty());
}

/// A geometry known only to this test: the cylinder with its stress doubled, which is the
/// cylinder at half the surface tension number (`S u' = 2Σ` ⇔ `(S/2) u' = Σ`), with the load
/// functional of the cylinder at `S/2`.
#[derive(Clone, Copy, Debug)]
struct Doubled;

impl Geometry for Doubled {
    fn name(&self) -> &'static str {
        "doubled cylinder"
    }
    fn equation(&self) -> &'static str {
        "S u' = 2 Sigma (a test geometry)"
    }
    fn load_unit(&self) -> &'static str {
        "test unit"
    }
    fn curvature_weight(&self, _x: f64) -> f64 {
        0.0
    }
    fn contact_stress(&self, at: &Abscissa) -> f64 {
        2.0 * Cylinder.contact_stress(at)
    }
    fn edge_stress(&self, at: &Abscissa) -> f64 {
        2.0 * Cylinder.edge_stress(at)
    }
    fn kernel_weights(
        &self,
        grid: &Grid,
        tables: &SincTables,
        at: &Abscissa,
        k: usize,
    ) -> (f64, f64) {
        let (w, v) = Cylinder.kernel_weights(grid, tables, at, k);
        (2.0 * w, 2.0 * v)
    }
    fn load_functional(&self, tension: f64, grid: &Grid) -> LoadFunctional {
        Cylinder.load_functional(0.5 * tension, grid)
    }
    fn surface(&self) -> Option<&dyn SurfaceDisplacement> {
        Some(&Cylinder)
    }
    fn load_from_far_field(&self, x: f64, slope: f64) -> f64 {
        Cylinder.load_from_far_field(x, slope)
    }
}

#[test]
fn a_new_geometry_reaches_the_solver_the_report_and_the_schema() {
    let s = 0.2;
    let opts = SolverOptions::default();
    let new = elastocap::solve(
        &Problem::new(Doubled, s, Condition::Adhesion(3.0)).unwrap(),
        &opts,
    )
    .unwrap();
    let old = elastocap::solve(
        &Problem::new(Cylinder, 0.5 * s, Condition::Adhesion(3.0)).unwrap(),
        &opts,
    )
    .unwrap();
    // the solver really solved the new equation (the grid depends on S, so not bit-identical)
    assert!(
        (new.load - old.load).abs() < 1e-10 * old.load.abs(),
        "{} vs {}",
        new.load,
        old.load
    );
    let doc = report::to_value(&SolutionReport::new(&new)).unwrap();
    assert_eq!(doc["geometry"], "doubled cylinder");
    assert_eq!(doc["units"]["F"], "test unit");
    assert_eq!(doc["S"], Value::from(s));
    assert_valid("solution", &doc);
}
