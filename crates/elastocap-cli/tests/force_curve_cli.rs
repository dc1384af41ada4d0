//! `elastocap force-curve`: the CSV and the JSON carry the same numbers (and the library's), the
//! JSON validates against docs/schema/force_curve.json, outputs are not clobbered without
//! --force, and bad input names the flag and its range.

mod common;
use common::{fails_with, ok, run, TempDir};
use serde_json::Value;
use std::path::PathBuf;

const SPHERE: [&str; 14] = [
    "force-curve",
    "--geometry",
    "sphere",
    "--radius",
    "1e-3",
    "--shear-modulus",
    "1e3",
    "--surface-tension",
    "0.03",
    "--work-of-adhesion",
    "1e-3",
    "--indentation-min",
    "-2e-5",
    "--indentation-max",
];

fn args<'a>(more: &[&'a str]) -> Vec<&'a str> {
    SPHERE.iter().copied().chain(more.iter().copied()).collect()
}

fn schema_errors(doc: &Value) -> Vec<String> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/schema/force_curve.json");
    let schema: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let v = jsonschema::validator_for(&schema).unwrap();
    v.iter_errors(doc).map(|e| e.to_string()).collect()
}

#[test]
fn csv_json_and_library_agree() {
    let dir = TempDir::new("force-curve");
    let csv_path = dir.arg("fc.csv");
    let svg = dir.arg("fc.svg");
    let out = ok(&args(&[
        "4e-5", "--points", "13", "--out", &csv_path, "--plot", &svg, "--json",
    ]));
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(schema_errors(&doc).is_empty(), "{:?}", schema_errors(&doc));
    assert_eq!(doc["geometry"], "sphere");
    assert!(doc["plot"]["svg"].as_str().unwrap().ends_with("fc.svg"));
    assert!(dir.path("fc.png").exists());
    let points = doc["points"].as_array().unwrap();
    assert!(points.len() >= 10);
    // the CSV rows without a marker are the JSON's points, number for number
    let text = std::fs::read_to_string(&csv_path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let plain: Vec<&Vec<&str>> = rows
        .iter()
        .filter(|r| r[col("marker")].is_empty())
        .collect();
    assert_eq!(plain.len(), points.len());
    for (r, p) in plain.iter().zip(points) {
        for key in [
            "indentation",
            "force",
            "force_error",
            "contact_size",
            "stiffness",
        ] {
            let v: f64 = r[col(key)].parse().unwrap();
            assert_eq!(v, p[key].as_f64().unwrap(), "{key}");
        }
        assert_eq!(
            r[col("load_control")] == "stable",
            p["stable_load_control"] == true
        );
    }
    // the marks: every kind once, in the CSV too
    let kinds: Vec<&str> = doc["marks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["kind"].as_str().unwrap())
        .collect();
    for kind in [
        "jump_in_displacement",
        "jump_in_load",
        "pull_off_displacement",
        "pull_off_load",
    ] {
        assert!(kinds.contains(&kind), "{kinds:?}");
        assert_eq!(rows.iter().filter(|r| r[col("marker")] == kind).count(), 1);
    }
    // the library gives the same numbers
    let m = elastocap::physical::Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap();
    let c = elastocap::physical::force_curve(
        elastocap::physical::Indenter::Sphere,
        &m,
        &elastocap::physical::ForceCurveOptions {
            indentation_min: -2e-5,
            indentation_max: 4e-5,
            points: 13,
        },
        &elastocap::physical::Options::default(),
    )
    .unwrap();
    assert_eq!(c.points.len(), points.len());
    for (a, b) in c.points.iter().zip(points) {
        assert_eq!(a.force, b["force"].as_f64().unwrap());
    }
    // an existing output is refused without --force, and kept
    let before = std::fs::read(&csv_path).unwrap();
    fails_with(
        &args(&["4e-5", "--points", "13", "--out", &csv_path]),
        "pass --force",
    );
    assert_eq!(std::fs::read(&csv_path).unwrap(), before);
    ok(&args(&[
        "4e-5", "--points", "13", "--out", &csv_path, "--force",
    ]));
    assert_eq!(std::fs::read(&csv_path).unwrap(), before, "deterministic");
}

#[test]
fn without_adhesion_and_on_stdout() {
    let out = ok(&[
        "force-curve",
        "--geometry",
        "sphere",
        "--radius",
        "1e-3",
        "--youngs-modulus",
        "3e3",
        "--surface-tension",
        "1e-4",
        "--work-of-adhesion",
        "0",
        "--indentation-min",
        "1e-6",
        "--indentation-max",
        "1e-5",
        "--points",
        "4",
    ]);
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 5, "{text}");
    assert!(lines[0].starts_with("indentation,force,force_error"));
    assert!(
        lines[1..].iter().all(|l| l.ends_with(",")),
        "no marks without adhesion"
    );
}

#[test]
fn bad_input_names_the_flag_and_its_range() {
    fails_with(
        &args(&["-3e-5"]),
        "--indentation-max (largest indentation, m) = -3e-5: must be finite and above \
         --indentation-min = -2e-5",
    );
    fails_with(&args(&["nan"]), "--indentation-max");
    fails_with(&args(&["1e-5", "--points", "1"]), "--points");
    let mut neg = args(&["1e-5"]);
    neg[4] = "-1e-3";
    fails_with(&neg, "--radius");
    let mut cyl = args(&["1e-5"]);
    cyl[2] = "cylinder";
    fails_with(&cyl, "--reference-length");
    let mut w = args(&["1e-5"]);
    w[10] = "-1";
    fails_with(&w, "--work-of-adhesion");
    let out = run(&args(&["1e-5", "--plot", "x.png"]));
    assert!(!out.status.success());
}
