//! `elastocap fit-force`: the JSON validates against docs/schema/fit_force.json and carries the
//! library's numbers, the CSV its residuals, the example's true parameters are recovered, outputs
//! are checked before the work and not clobbered without --force, a closed pipe ends quietly
//! with 141, and bad input names the flag, the line and the column.

mod common;
use common::{fails_with, ok, run, TempDir};
use elastocap::fit_force::{
    fit_force, read_force_data, CurveSegment, FitForceOptions, ForceColumns,
};
use elastocap::Indenter;
use serde_json::Value;
use std::io::Read;
use std::path::PathBuf;
use std::process::{Command, Stdio};

fn example() -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/force-curve-gel.csv")
        .to_str()
        .unwrap()
        .to_string()
}

const UNITS: [&str; 10] = [
    "--geometry",
    "sphere",
    "--radius",
    "10e-6",
    "--columns",
    "indentation_nm,force_nN",
    "--indentation-unit",
    "nm",
    "--force-unit",
    "nN",
];

fn args<'a>(file: &'a str, more: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec!["fit-force", file];
    v.extend(UNITS);
    v.extend(more);
    v
}

fn schema_errors(doc: &Value) -> Vec<String> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/schema/fit_force.json");
    let schema: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let v = jsonschema::validator_for(&schema).unwrap();
    v.iter_errors(doc).map(|e| e.to_string()).collect()
}

#[test]
fn json_csv_plot_and_library_agree() {
    let dir = TempDir::new("fit-force");
    let (csv, svg) = (dir.arg("r.csv"), dir.arg("r.svg"));
    let file = example();
    let out = ok(&args(
        &file,
        &[
            "--segment",
            "retract",
            "--out",
            &csv,
            "--plot",
            &svg,
            "--json",
        ],
    ));
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(schema_errors(&doc).is_empty(), "{:?}", schema_errors(&doc));
    assert!(dir.path("r.png").exists());
    assert_eq!(doc["segment"], "retract");
    assert_eq!(doc["points"], 119);
    // the library on the same data: the same numbers
    let text = std::fs::read_to_string(&file).unwrap();
    let cols = ForceColumns {
        indentation: "indentation_nm".into(),
        force: "force_nN".into(),
        indentation_scale: 1e-9,
        force_scale: 1e-9,
    };
    let data = read_force_data(&text, &file, &cols, CurveSegment::Retract).unwrap();
    let lib = fit_force(
        Indenter::Sphere,
        10e-6,
        &data,
        &FitForceOptions {
            segment: CurveSegment::Retract,
            ..Default::default()
        },
    )
    .unwrap();
    let e = &doc["elastocapillary"];
    let v = lib.elastocapillary.values;
    assert_eq!(e["shear_modulus"].as_f64().unwrap(), v.shear_modulus);
    assert_eq!(e["surface_tension"].as_f64().unwrap(), v.surface_tension);
    assert_eq!(e["work_of_adhesion"].as_f64().unwrap(), v.work_of_adhesion);
    assert_eq!(e["contact_point"].as_f64().unwrap(), v.contact_point);
    // the example's true values within 3 standard errors
    for (key, truth) in [
        ("shear_modulus", 1e4),
        ("surface_tension", 0.04),
        ("work_of_adhesion", 2e-3),
        ("contact_point", 150e-9),
    ] {
        let (x, s) = (
            e[key].as_f64().unwrap(),
            e[&format!("{key}_error")].as_f64().unwrap(),
        );
        assert!((x - truth).abs() < 3.0 * s, "{key}: {x} +- {s} vs {truth}");
    }
    assert_eq!(e["youngs_modulus"].as_f64().unwrap(), 3.0 * v.shear_modulus);
    // Hertz and JKR beside it, and the bias of ignoring surface tension
    assert_eq!(doc["hertz"]["model"], "hertz");
    assert_eq!(doc["jkr"]["model"], "jkr");
    let bias = doc["shear_modulus_bias"]["jkr"].as_f64().unwrap();
    let mu_jkr = doc["jkr"]["shear_modulus"].as_f64().unwrap();
    assert!((bias - (mu_jkr / v.shear_modulus - 1.0)).abs() < 1e-12);
    assert!(bias > 0.05, "JKR overestimates mu on this gel: {bias}");
    // the CSV: the data, the fitted forces and residuals
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        header[..4],
        ["indentation", "force", "model_force", "residual"]
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .enumerate()
                .filter(|(i, _)| *i != 5)
                .map(|(_, c)| c.parse().unwrap())
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 119);
    let res = e["residuals"].as_array().unwrap();
    for (row, r) in rows.iter().zip(res) {
        assert!((row[2] - row[1] - row[3]).abs() <= 1e-12 * row[1].abs().max(1e-9));
        assert_eq!(row[3], r.as_f64().unwrap());
    }
    // the text table names all three fits
    let out = ok(&args(&file, &["--segment", "retract"]));
    let text = String::from_utf8(out.stdout).unwrap();
    for needle in [
        "elastocapillary",
        "hertz",
        "jkr",
        "mu bias",
        "contact_point",
    ] {
        assert!(text.contains(needle), "{needle}: {text}");
    }
}

#[test]
fn outputs_are_checked_first_and_not_clobbered() {
    let dir = TempDir::new("fit-force-clobber");
    let csv = dir.arg("r.csv");
    std::fs::write(&csv, "keep").unwrap();
    let file = example();
    fails_with(&args(&file, &["--out", &csv]), "--out");
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "keep");
    // checked before reading the data: a missing data file is not reached
    fails_with(
        &[
            "fit-force",
            "/nonexistent.csv",
            "--geometry",
            "sphere",
            "--radius",
            "1e-5",
            "--out",
            &csv,
        ],
        "--out",
    );
    ok(&args(
        &file,
        &["--work-of-adhesion", "0", "--out", &csv, "--force"],
    ));
    assert!(std::fs::read_to_string(&csv)
        .unwrap()
        .starts_with("indentation,force,model_force"));
}

#[test]
fn closed_stdout_ends_quietly_with_141() {
    let (ours, theirs) = std::os::unix::net::UnixStream::pair().unwrap();
    drop(ours);
    let file = example();
    let mut child = Command::new(env!("CARGO_BIN_EXE_elastocap"))
        .args(args(
            &file,
            &["--work-of-adhesion", "0", "--surface-tension", "0.04"],
        ))
        .stdout(Stdio::from(std::os::fd::OwnedFd::from(theirs)))
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(141), "{err}");
    assert!(!err.contains("error"), "{err}");
}

#[test]
fn bad_input_names_the_flag_line_and_column() {
    let dir = TempDir::new("fit-force-bad");
    let file = example();
    fails_with(
        &[
            "fit-force",
            &file,
            "--geometry",
            "sphere",
            "--radius",
            "-1e-5",
        ],
        "--radius",
    );
    fails_with(
        &[
            "fit-force",
            &file,
            "--geometry",
            "cylinder",
            "--radius",
            "1e-5",
        ],
        "fits the sphere only",
    );
    fails_with(&args(&file, &["--columns", "indentation_nm"]), "--columns");
    fails_with(&args(&file, &["--poisson", "0.7"]), "--poisson");
    fails_with(&args(&file, &["--segment", "sideways"]), "--segment");
    fails_with(
        &args(&file, &["--surface-tension", "0"]),
        "--surface-tension",
    );
    // wrong column names
    fails_with(
        &[
            "fit-force",
            &file,
            "--geometry",
            "sphere",
            "--radius",
            "1e-5",
        ],
        "missing column indentation, force",
    );
    let write = |name: &str, text: &str| {
        let p = dir.arg(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let base = ["--geometry", "sphere", "--radius", "1e-5"];
    let with = |p: &str, more: &[&str]| -> Vec<String> {
        let mut v = vec!["fit-force".to_string(), p.to_string()];
        v.extend(base.iter().map(|s| s.to_string()));
        v.extend(more.iter().map(|s| s.to_string()));
        v
    };
    let check = |v: Vec<String>, needle: &str| {
        let a: Vec<&str> = v.iter().map(String::as_str).collect();
        fails_with(&a, needle);
    };
    let empty = write("empty.csv", "");
    check(with(&empty, &[]), "empty file");
    let one = write("one.csv", "indentation,force\n1e-7,1e-9\n");
    check(with(&one, &[]), "1 data points in the approach segment");
    let nan = write("nan.csv", "indentation,force\n0,0\n1e-7,nan\n2e-7,3e-9\n");
    check(with(&nan, &[]), "line 3, column force");
    let wavy = write(
        "wavy.csv",
        "# two curves\nindentation,force\n0,0\n2e-7,1e-9\n1e-7,2e-9\n3e-7,3e-9\n0,0\n",
    );
    check(with(&wavy, &[]), "line 5, column indentation");
    let approach_only = write(
        "a.csv",
        "indentation,force,segment\n0,0,approach\n1e-7,1e-9,approach\n",
    );
    check(
        with(&approach_only, &["--segment", "retract"]),
        "no row has segment retract (--segment matches no data)",
    );
    let top_first = write("t.csv", "indentation,force\n3e-7,3e-9\n2e-7,1e-9\n0,0\n");
    check(
        with(&top_first, &[]),
        "line 2, column indentation: no approach data",
    );
    let bad = run(&["fit-force", &file, "--geometry", "sphere"]);
    assert!(!bad.status.success());
}
