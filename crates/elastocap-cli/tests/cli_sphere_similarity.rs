//! CLI contract of `sphere`, `sweep sphere` and `similarity`.

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_elastocap"))
        .args(args)
        .output()
        .expect("run elastocap");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(args: &[&str]) -> serde_json::Value {
    let (code, stdout, stderr) = run(args);
    assert_eq!(code, 0, "{args:?}: {stderr}");
    serde_json::from_str(&stdout).expect("one JSON object")
}

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing or not a number: {v}"))
}

#[test]
fn sphere_json_has_the_contract_keys() {
    let v = json(&["sphere", "-S", "0.01", "-F", "0", "--json"]);
    assert_eq!(v["geometry"], "sphere");
    for key in ["S", "A", "F", "u_edge", "indentation", "error_estimate"] {
        num(&v, key);
    }
    assert!(v["unknowns"].as_u64().unwrap() > 0);
    assert_eq!(num(&v, "u_edge"), 1.0 - num(&v, "A"));
    assert_eq!(num(&v, "F"), 0.0);
    assert!(num(&v, "error_estimate") < 1e-8 * num(&v, "A"));
    // JKR for the sphere: A S^{1/2} → (8/9)^{1/2}
    let v = json(&["sphere", "--tension", "1e-6", "--load", "0", "--json"]);
    let jkr = (8.0f64 / 9.0).sqrt();
    assert!((num(&v, "A") * 1e-3 / jkr - 1.0).abs() < 1e-5);
}

#[test]
fn sphere_bad_input_is_one_line() {
    for args in [
        vec!["sphere", "-S", "0", "-F", "0"],
        vec!["sphere", "-S", "1", "-A", "-1"],
        vec!["sphere", "-S", "1", "-A", "1", "-F", "0"],
        vec!["sphere", "-S", "nan", "-F", "0"],
        vec!["sphere", "-S", "1", "-F", "1e9"],
    ] {
        let (code, stdout, stderr) = run(&args);
        assert_ne!(code, 0, "{args:?}");
        assert!(stdout.is_empty());
        assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"));
    }
}

#[test]
fn sweep_sphere_matches_single_solves() {
    let (code, stdout, stderr) = run(&[
        "sweep",
        "sphere",
        "-F",
        "0",
        "--tension-min",
        "1e-3",
        "--tension-max",
        "1",
        "--points",
        "3",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let mut lines = stdout.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("S,A,F,error_estimate"), "{header}");
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 3);
    let single = json(&["sphere", "-S", "1e-3", "-F", "0", "--json"]);
    assert_eq!(rows[0][1], num(&single, "A"));
}

#[test]
fn similarity_json() {
    let v = json(&["similarity", "--at", "0,1e-3,1,1e6", "--json"]);
    let zeta: Vec<f64> = v["zeta"]
        .as_array()
        .unwrap()
        .iter()
        .map(|z| z.as_f64().unwrap())
        .collect();
    assert_eq!(zeta, vec![0.0, 1e-3, 1.0, 1e6]);
    assert_eq!(v["H1"][0].as_f64().unwrap(), -1.0);
    assert_eq!(v["H"][0].as_f64().unwrap(), 0.0);
    assert!(v["H2"][0].is_null(), "H''(0) = +inf is written as null");
    let c = num(&v, "log_constant");
    let exact = 1.0 - 0.577_215_664_901_532_9 - std::f64::consts::PI.ln();
    assert!((c - exact).abs() < 1e-14);
    assert!((num(&v, "asymptote_coefficient") - 1.0).abs() < 1e-12);
    // far field 𝓗'(1e6) ≈ −1/(π·1e3) with a relative correction ~ ln(ζ)/ζ
    let h1 = v["H1"][3].as_f64().unwrap();
    assert!((h1 * std::f64::consts::PI * 1e3 + 1.0).abs() < 1e-4);
    // the same numbers as the library
    let lib = elastocap::similarity::evaluate(1e-3).unwrap();
    assert_eq!(v["H2"][1].as_f64().unwrap(), lib.h2);
}

#[test]
fn similarity_bad_input() {
    for at in ["-1", "nan", "inf", "x"] {
        let (code, _, stderr) = run(&["similarity", "--at", at]);
        assert_ne!(code, 0);
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(stderr.contains("--at"), "{stderr}");
    }
}
