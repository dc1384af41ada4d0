//! The commands in SI units: `contact`, `curve`, `pulloff`, `pulloff-sweep`, `fit` (their JSON
//! keys, branches, JKR limits, one-line errors, no-clobber writes, the CSV checks of `fit`).

use serde_json::Value;
use std::f64::consts::PI;
use std::fs;

mod common;
use common::{fails_with, ok, run, TempDir};

fn ok_json(args: &[&str]) -> Value {
    serde_json::from_slice(&ok(args).stdout).expect("JSON")
}

const SPHERE: &[&str] = &[
    "--geometry",
    "sphere",
    "--radius",
    "1e-3",
    "--shear-modulus",
    "1e4",
    "--surface-tension",
    "0.05",
    "--work-of-adhesion",
    "0.002",
];

fn with(base: &[&'static str], extra: &[&'static str]) -> Vec<&'static str> {
    base.iter().chain(extra).copied().collect()
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing in {v}"))
}

#[test]
fn contact_reports_all_branches_with_stability() {
    let v = ok_json(&with(
        &["contact"],
        &with(SPHERE, &["--load", "-4e-6", "--json"]),
    ));
    for key in [
        "contact_size",
        "indentation",
        "S",
        "A",
        "F",
        "omega",
        "wetting_angle",
        "regime",
    ] {
        assert!(!v[key].is_null(), "{key}");
    }
    let branches = v["branches"].as_array().unwrap();
    assert_eq!(branches.len(), 2);
    assert_eq!(v["multiple_solutions"], Value::Bool(true));
    assert_eq!(branches[0]["stable_load_control"], Value::Bool(false));
    assert_eq!(branches[1]["stable_load_control"], Value::Bool(true));
    // the top level is the stable branch with the larger contact
    assert_eq!(num(&v, "contact_size"), num(&branches[1], "contact_size"));
    assert!((num(&v, "load") + 4e-6).abs() < 1e-15);
    // S and A from the contact size
    let l = num(&v, "contact_size");
    assert!((num(&v, "S") - PI * 0.05 / (2.0 * 1e4 * l)).abs() < 1e-12 * num(&v, "S"));
    assert!((num(&v, "A") - (2.0 * 0.002 / 0.05f64).sqrt() * 1e-3 / l).abs() < 1e-12);
    let theta = num(&v, "wetting_angle");
    assert!((0.05 * (1.0 + theta.cos()) - 0.002).abs() < 1e-15);
    // given the size, one branch
    let v = ok_json(&with(
        &["contact"],
        &with(SPHERE, &["--contact-size", "1e-4", "--json"]),
    ));
    assert_eq!(v["branches"].as_array().unwrap().len(), 1);
    assert_eq!(num(&v, "contact_size"), 1e-4);
}

#[test]
fn youngs_modulus_and_small_slope_warning() {
    let base = [
        "contact",
        "--geometry",
        "cylinder",
        "--radius",
        "1e-3",
        "--youngs-modulus",
        "3e4",
        "--surface-tension",
        "0.05",
        "--work-of-adhesion",
        "0.02",
        "--contact-size",
        "1e-4",
        "--json",
    ];
    let out = run(&base);
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("warning") && err.contains("not small"),
        "{err}"
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((v["material"]["shear_modulus"].as_f64().unwrap() - 1e4).abs() < 1e-9);
    assert!(v["stable_displacement_control"].is_null());
}

#[test]
fn bad_input_is_one_line_naming_the_parameter() {
    let mut bad_w = with(&["contact"], SPHERE);
    let last = bad_w.len() - 1;
    bad_w[last] = "0.2";
    bad_w.extend(["--load", "0"]);
    fails_with(&bad_w, "W (work of adhesion");
    let mut neg = with(&["contact"], SPHERE);
    neg[4] = "-1e-3";
    neg.extend(["--load", "0"]);
    fails_with(&neg, "--radius");
    fails_with(
        &with(&["contact"], &with(SPHERE, &["--load", "nan"])),
        "--load",
    );
    fails_with(
        &with(&["contact"], &with(SPHERE, &["--contact-size", "1e3"])),
        "contact size",
    );
    fails_with(
        &with(&["contact"], &with(SPHERE, &["--load", "-1"])),
        "below the pull-off force",
    );
    fails_with(
        &[
            "pulloff",
            "--geometry",
            "cylinder",
            "--radius",
            "1e-3",
            "--shear-modulus",
            "1e4",
            "--surface-tension",
            "0.05",
            "--work-of-adhesion",
            "0.002",
            "--control",
            "displacement",
        ],
        "reference length",
    );
}

#[test]
fn pulloff_reaches_jkr_and_has_the_contract_keys() {
    // a stiff cylinder: omega ~ 1e-4
    let args = [
        "pulloff",
        "--geometry",
        "cylinder",
        "--radius",
        "1e-2",
        "--shear-modulus",
        "1e6",
        "--surface-tension",
        "0.002",
        "--work-of-adhesion",
        "0.0002",
        "--json",
    ];
    let v = ok_json(&args);
    for key in ["pull_off_force", "contact_size_at_pull_off", "omega"] {
        assert!(v[key].is_number(), "{key}");
    }
    let f = num(&v, "pull_off_force");
    let jkr = -3.0 * (PI * 1e6 * 0.0002f64.powi(2) * 1e-2 / 4.0).cbrt();
    assert!(num(&v, "omega") < 1e-3);
    assert!((f / jkr - 1.0).abs() < 1e-3, "{f} vs {jkr}");
    assert!(num(&v, "pull_off_force_error") < 1e-8 * f.abs());
    assert_eq!(v["control"], "load");
}

#[test]
fn curve_writes_branches_and_never_clobbers() {
    let dir = TempDir::new("curve");
    let out = dir.path("curve.csv");
    let p = out.to_str().unwrap();
    let args = [
        "curve",
        "--geometry",
        "cylinder",
        "--radius",
        "1e-3",
        "--shear-modulus",
        "1e4",
        "--surface-tension",
        "0.05",
        "--work-of-adhesion",
        "0.002",
        "--reference-length",
        "0.05",
        "--points",
        "40",
        "--out",
        p,
    ];
    let o = run(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        &header[..6],
        &["contact_size", "indentation", "load", "S", "A", "F"]
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(rows.len() >= 40);
    assert!(rows.iter().any(|r| r[8] == "unstable") && rows.iter().any(|r| r[8] == "stable"));
    assert!(rows.iter().any(|r| r[11] == "pull_off_load"));
    assert!(rows.iter().any(|r| r[11] == "pull_off_displacement"));
    // the minimum load is the pull-off point
    let min = rows
        .iter()
        .min_by(|a, b| {
            a[2].parse::<f64>()
                .unwrap()
                .total_cmp(&b[2].parse::<f64>().unwrap())
        })
        .unwrap();
    assert_eq!(min[11], "pull_off_load");
    // no clobbering
    let again = run(&args);
    assert!(!again.status.success());
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));
    let mut forced = args.to_vec();
    forced.push("--force");
    assert!(run(&forced).status.success());
}

#[test]
fn pulloff_sweep_writes_the_universal_curve() {
    let o = run(&[
        "pulloff-sweep",
        "--geometry",
        "cylinder",
        "--omega-min",
        "1e-4",
        "--omega-max",
        "1e4",
        "--points",
        "5",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8(o.stdout).unwrap();
    let rows: Vec<Vec<&str>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 5);
    let first: f64 = rows[0][1].parse().unwrap();
    assert!((first + 1.0).abs() < 1e-3);
    // the liquid limit grows like omega^{1/2}
    let last: f64 = rows[4][1].parse().unwrap();
    assert!(last < -100.0);
    assert_eq!(rows[4][6], "true");
}

/// Synthetic data from the library, written as CSV; and the malformed variants.
#[test]
fn fit_recovers_parameters_and_checks_the_csv() {
    use elastocap::fit::model_curve;
    use elastocap::physical::{Indenter, Material};
    let dir = TempDir::new("fit");
    let truth = Material::new(2e-3, 5e4, 0.03, 0.001).unwrap();
    let sizes = elastocap::log_space(3e-6, 4e-4, 12);
    let model = model_curve(Indenter::Cylinder, &truth, &sizes, false, None).unwrap();
    let mut text = String::from("# synthetic\ncontact_size,load,comment\n");
    for (i, (l, (f, _))) in sizes.iter().zip(&model).enumerate() {
        // a deterministic ±0.1% scatter of the largest load
        let noise = if i % 2 == 0 { 1.0 } else { -1.0 } * 1e-3 * 0.2;
        text.push_str(&format!("{l:e},{:e},x\n", f + noise * 0.4));
    }
    let data = dir.path("data.csv");
    fs::write(&data, &text).unwrap();
    let d = data.to_str().unwrap();
    let base = [
        "fit",
        d,
        "--geometry",
        "cylinder",
        "--radius",
        "2e-3",
        "--surface-tension",
        "0.03",
        "--json",
    ];
    let v = ok_json(&base);
    let mu = num(&v, "shear_modulus");
    let mu_err = num(&v, "shear_modulus_error");
    assert!((mu - 5e4).abs() < 4.0 * mu_err, "{mu} ± {mu_err}");
    let w = num(&v, "work_of_adhesion");
    assert!((w - 0.001).abs() < 4.0 * num(&v, "work_of_adhesion_error"));
    assert_eq!(v["correlation"].as_array().unwrap().len(), 2);
    // residual table
    let out = dir.path("res.csv");
    let mut with_out = base.to_vec();
    with_out.extend(["--out", out.to_str().unwrap()]);
    assert!(run(&with_out).status.success());
    assert!(fs::read_to_string(&out)
        .unwrap()
        .starts_with("contact_size,load,model_load,load_residual"));
    // malformed: missing column, non-numeric cell, too few points
    let write = |name: &str, body: &str| {
        let p = dir.path(name);
        fs::write(&p, body).unwrap();
        p.to_str().unwrap().to_string()
    };
    let cases = [
        (
            write("nocol.csv", "contact_size,force\n1e-4,1\n"),
            "missing column load",
        ),
        (
            write(
                "nan.csv",
                "load,contact_size\n1,1e-4\n2,abc\n3,3e-4\n4,4e-4\n",
            ),
            "line 3, column contact_size: 'abc' is not a number",
        ),
        (
            write("short.csv", "load,contact_size\n1,1e-4\n2\n"),
            "line 3",
        ),
        (
            write("few.csv", "load,contact_size\n1,1e-4\n2,2e-4\n"),
            "at least 3",
        ),
    ];
    for (path, needle) in &cases {
        fails_with(
            &[
                "fit",
                path,
                "--geometry",
                "cylinder",
                "--radius",
                "2e-3",
                "--surface-tension",
                "0.03",
            ],
            needle,
        );
    }
}

/// `fit` reads the CSV with the library's table reader: a byte-order mark before the header,
/// quoted cells and names, a quoted text cell with a comma in an ignored column, comments and
/// CRLF line ends give the same fit as the plain file; a quoted `"1,5"` is one cell, refused with
/// its line and column.
#[test]
fn fit_reads_a_bom_and_quoted_fields() {
    use elastocap::fit::model_curve;
    use elastocap::physical::{Indenter, Material};
    let dir = TempDir::new("fit-bom");
    let truth = Material::new(2e-3, 5e4, 0.03, 0.001).unwrap();
    let sizes = elastocap::log_space(3e-6, 4e-4, 8);
    let model = model_curve(Indenter::Cylinder, &truth, &sizes, false, None).unwrap();
    let mut plain = String::from("contact_size,load\n");
    let mut quoted = String::from("\u{feff}\"Contact_Size\",\"load\",\"note\"\r\n# measured\r\n");
    for (i, (l, (f, _))) in sizes.iter().zip(&model).enumerate() {
        let f = f * (1.0 + if i % 2 == 0 { 1e-4 } else { -1e-4 });
        plain.push_str(&format!("{l:e},{f:e}\n"));
        quoted.push_str(&format!("\"{l:e}\", \"{f:e}\",\"run {i}, ok\"\r\n"));
    }
    let args = |path: &str| -> Vec<String> {
        [
            "fit",
            path,
            "--geometry",
            "cylinder",
            "--radius",
            "2e-3",
            "--surface-tension",
            "0.03",
            "--json",
        ]
        .map(String::from)
        .to_vec()
    };
    let fit_of = |name: &str, body: &str| -> Value {
        fs::write(dir.path(name), body).unwrap();
        let a = args(&dir.arg(name));
        ok_json(&a.iter().map(String::as_str).collect::<Vec<_>>())
    };
    let a = fit_of("plain.csv", &plain);
    let b = fit_of("quoted.csv", &quoted);
    for key in ["shear_modulus", "work_of_adhesion"] {
        assert_eq!(num(&a, key), num(&b, key), "{key}");
    }
    assert!((num(&b, "shear_modulus") - 5e4).abs() < 1e-2 * 5e4);
    // a quoted "1,5" in a used column: one cell, not a number; line 5 counts the BOM header
    // line, the comment and the rows before it
    let mut lines: Vec<&str> = quoted.split("\r\n").collect();
    let bad = "\"1,5\", \"1\",\"x\"";
    lines[4] = bad;
    let path = dir.arg("bad.csv");
    fs::write(&path, lines.join("\r\n")).unwrap();
    let a = args(&path);
    let a: Vec<&str> = a.iter().map(String::as_str).collect();
    let out = run(&a);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    let line_and_column =
        format!("invalid {path} line 5, column Contact_Size: '1,5' is not a number");
    assert!(err.contains(&line_and_column), "{err}");
    assert!(err.trim_end().ends_with("(column 1)"), "{err}");
}

/// Inputs whose derived scales the solver cannot cover are refused at once, in terms of what the
/// user typed (not of S, A, l or gamma the user never gave), as one line.
#[test]
fn derived_quantities_are_reported_by_the_inputs() {
    let base = |mu: &'static str, r: &'static str| {
        vec![
            "contact",
            "--geometry",
            "sphere",
            "--radius",
            r,
            "--shear-modulus",
            mu,
            "--surface-tension",
            "0.03",
            "--work-of-adhesion",
            "1e-3",
            "--load",
            "0",
        ]
    };
    fails_with(&base("1e300", "1e-3"), "mu = 1e300 Pa");
    fails_with(&base("1e3", "1e-300"), "R = 1e-300 m");
    fails_with(
        &[
            "pulloff-sweep",
            "--geometry",
            "sphere",
            "--omega-min",
            "1e300",
            "--omega-max",
            "1e300",
            "--points",
            "1",
        ],
        "omega",
    );
}

/// `pulloff-sweep --thickness-ratio t/l*`: the universal curve on a layer. Every row solved,
/// not the half-space's numbers, the same for any thread count; the layer's flags need
/// `--thickness-ratio` and are checked.
#[test]
fn pulloff_sweep_on_a_layer() {
    let sweep = |extra: &[&str]| {
        let mut args = vec![
            "pulloff-sweep",
            "--geometry",
            "cylinder",
            "--omega-min",
            "1e-2",
            "--omega-max",
            "1",
            "--points",
            "3",
        ];
        args.extend_from_slice(extra);
        let text = String::from_utf8(ok(&args).stdout).unwrap();
        text.lines()
            .skip(1)
            .map(|l| l.split(',').map(String::from).collect::<Vec<_>>())
            .collect::<Vec<_>>()
    };
    let layer = sweep(&[
        "--thickness-ratio",
        "0.5",
        "--base",
        "sliding",
        "--poisson",
        "0.3",
    ]);
    let half = sweep(&[]);
    assert_eq!(layer.len(), 3);
    for (l, h) in layer.iter().zip(&half) {
        assert_eq!(l[7], "ok", "{l:?}");
        assert_eq!(l[6], "false");
        let (rl, rh): (f64, f64) = (l[1].parse().unwrap(), h[1].parse().unwrap());
        assert!(
            rl < 0.0 && (rl - rh).abs() > 1e-3 * rh.abs(),
            "{rl} vs {rh}"
        );
    }
    assert_eq!(
        layer,
        sweep(&[
            "--thickness-ratio",
            "0.5",
            "--base",
            "sliding",
            "--poisson",
            "0.3",
            "--threads",
            "2"
        ])
    );
    fails_with(
        &[
            "pulloff-sweep",
            "--geometry",
            "cylinder",
            "--base",
            "bonded",
        ],
        "--thickness-ratio",
    );
    fails_with(
        &[
            "pulloff-sweep",
            "--geometry",
            "cylinder",
            "--thickness-ratio",
            "1",
            "--poisson",
            "0.7",
        ],
        "--poisson 0.7",
    );
    fails_with(
        &[
            "pulloff-sweep",
            "--geometry",
            "cylinder",
            "--thickness-ratio",
            "0",
        ],
        "--thickness-ratio",
    );
}

/// `pulloff-sweep --threads N` gives the same CSV, byte for byte, for any N.
#[test]
fn pulloff_sweep_is_the_same_for_any_thread_count() {
    let run_with = |threads: &str| {
        ok(&[
            "pulloff-sweep",
            "--geometry",
            "cylinder",
            "--control",
            "both",
            "--reference-ratio",
            "30",
            "--omega-min",
            "1e-2",
            "--omega-max",
            "1e2",
            "--points",
            "5",
            "--threads",
            threads,
        ])
        .stdout
    };
    let one = run_with("1");
    assert_eq!(String::from_utf8_lossy(&one).lines().count(), 11);
    assert_eq!(one, run_with("3"));
    assert_eq!(one, run_with("16"));
}

const GEL_CYLINDER: &[&str] = &[
    "--geometry",
    "cylinder",
    "--radius",
    "1e-3",
    "--shear-modulus",
    "1e3",
    "--surface-tension",
    "0.02",
    "--work-of-adhesion",
    "0.001",
];

/// `--thickness` puts the material on an elastic layer (docs/layers.md): the JSON names the
/// substrate, the layer stiffens the contact, its indentation is absolute (displacement control
/// is defined), and bad layers are refused in one line.
#[test]
fn contact_and_pulloff_on_a_layer() {
    let c = ok_json(&with(
        &["contact"],
        &with(
            GEL_CYLINDER,
            &["--load", "0", "--thickness", "5e-5", "--json"],
        ),
    ));
    assert_eq!(c["substrate"]["kind"], "layer");
    assert_eq!(c["substrate"]["thickness"], 5e-5);
    assert_eq!(c["substrate"]["base"], "bonded");
    assert_eq!(c["substrate"]["poisson"], 0.5);
    let half = ok_json(&with(
        &["contact"],
        &with(GEL_CYLINDER, &["--load", "0", "--json"]),
    ));
    assert_eq!(half["substrate"]["kind"], "half-space");
    assert!(num(&c, "contact_size") < num(&half, "contact_size"));
    let text = String::from_utf8(
        ok(&with(
            &["contact"],
            &with(GEL_CYLINDER, &["--load", "0", "--thickness", "5e-5"]),
        ))
        .stdout,
    )
    .unwrap();
    assert!(
        text.contains("elastic layer of thickness t = 5e-5 m"),
        "{text}"
    );
    assert!(text.contains("undisturbed surface of the layer"), "{text}");
    let p = ok_json(&with(
        &["pulloff"],
        &with(
            GEL_CYLINDER,
            &["--thickness", "5e-5", "--control", "displacement", "--json"],
        ),
    ));
    assert!(num(&p, "pull_off_force") < 0.0);
    assert_eq!(p["substrate"]["kind"], "layer");
    fails_with(
        &with(
            &["contact"],
            &with(GEL_CYLINDER, &["--load", "0", "--base", "sliding"]),
        ),
        "--thickness",
    );
    // the sphere on a layer: the contact on a thin film is smaller than on the half-space
    let thick = ok_json(&with(
        &["contact"],
        &with(SPHERE, &["--load", "0", "--json"]),
    ));
    let film = ok_json(&with(
        &["contact"],
        &with(SPHERE, &["--load", "0", "--thickness", "1e-4", "--json"]),
    ));
    assert_eq!(film["substrate"]["kind"], "layer");
    assert_eq!(thick["substrate"]["kind"], "half-space");
    assert!(num(&film, "contact_size") < num(&thick, "contact_size"));
    fails_with(
        &with(
            &["contact"],
            &with(
                GEL_CYLINDER,
                &[
                    "--load",
                    "0",
                    "--thickness",
                    "5e-5",
                    "--reference-length",
                    "1",
                ],
            ),
        ),
        "only without a layer",
    );
    fails_with(
        &with(
            &["contact"],
            &with(GEL_CYLINDER, &["--load", "0", "--thickness", "-1"]),
        ),
        "--thickness",
    );
}

/// `fit --thickness` on loads of the direct contact on a 100 µm sliding film (written as CSV):
/// the JSON names the layer in `substrate` and recovers μ, W, γ; the same data fitted on the
/// half-space (γ fixed) give `substrate.kind == "half-space"` and otherwise the library's
/// half-space fit (unchanged), μ off by more than 1 %; the table's header names the layer; `--base`/`--poisson` need `--thickness`,
/// and `fit-force` refuses it.
#[test]
fn fit_on_a_layer() {
    use elastocap::fit::{fit, FitData, FitOptions};
    use elastocap::model::layer::Base;
    use elastocap::physical::{contact_at_size, Indenter, Layer, Material, Options};
    let dir = TempDir::new("fit-layer");
    let truth = Material::new(1e-3, 1e3, 0.03, 1e-3).unwrap();
    let layer = Layer {
        thickness: 1e-4,
        base: Base::Sliding,
        poisson: 0.5,
    };
    let opts = Options {
        layer: Some(layer),
        ..Options::default()
    };
    let sizes = elastocap::log_space(35e-6, 300e-6, 8);
    let mut text = String::from("contact_size,load\n");
    let mut loads = Vec::new();
    for &l in &sizes {
        let c = contact_at_size(Indenter::Cylinder, &truth, l, &opts).unwrap();
        text.push_str(&format!("{l:e},{:e}\n", c.load));
        loads.push(c.load);
    }
    let data = dir.path("layer.csv");
    fs::write(&data, &text).unwrap();
    let d = data.to_str().unwrap();
    let base = ["fit", d, "--geometry", "cylinder", "--radius", "1e-3"];
    let layered = with_owned(
        &base,
        &["--thickness", "1e-4", "--base", "sliding", "--json"],
    );
    let v = ok_json(&layered);
    assert_eq!(v["substrate"]["kind"], "layer");
    assert_eq!(num(&v["substrate"], "thickness"), 1e-4);
    assert_eq!(v["substrate"]["base"], "sliding");
    assert_eq!(num(&v["substrate"], "poisson"), 0.5);
    for (key, value) in [
        ("shear_modulus", 1e3),
        ("work_of_adhesion", 1e-3),
        ("surface_tension", 0.03),
    ] {
        // the CSV's loads carry 6 significant digits
        let rel = (num(&v, key) / value - 1.0).abs();
        assert!(rel < 1e-4, "{key}: {} ({rel:e})", num(&v, key));
    }
    // the half-space: the library's half-space fit of the same numbers, and its substrate
    // (γ free, the half-space fit of these data ends at W > 2γ: γ fixed at the truth)
    let h = ok_json(&with_owned(&base, &["--surface-tension", "0.03", "--json"]));
    assert_eq!(h["substrate"]["kind"], "half-space");
    let (parsed, _) =
        elastocap::fit::read_fit_data(&text, "layer.csv").expect("the CSV the test wrote");
    let r = fit(
        Indenter::Cylinder,
        1e-3,
        &FitData {
            load: parsed.load,
            contact_size: parsed.contact_size,
            indentation: None,
        },
        &FitOptions {
            surface_tension: Some(0.03),
            ..FitOptions::default()
        },
    );
    match r {
        Ok(r) => {
            let report = elastocap::report::FitReport::new(Indenter::Cylinder, 1e-3, 8, true, &r);
            let expected = serde_json::to_value(&report).unwrap();
            assert_eq!(h, expected);
        }
        Err(e) => panic!("the half-space fit: {e}"),
    }
    assert!((num(&h, "shear_modulus") / 1e3 - 1.0).abs() > 0.01);
    // the table names the layer in its header line
    let out = ok(&with_owned(
        &base,
        &["--thickness", "1e-4", "--base", "sliding"],
    ));
    let table = String::from_utf8(out.stdout).unwrap();
    let header = table.lines().next().unwrap();
    assert!(
        header.contains("on an elastic layer of thickness t = 0.0001 m")
            && header.contains("sliding"),
        "{header}"
    );
    // the layer's flags need --thickness; fit-force refuses a layer
    fails_with(&with_owned(&base, &["--base", "sliding"]), "--thickness");
    fails_with(&with_owned(&base, &["--poisson", "0.3"]), "--thickness");
    fails_with(
        &with_owned(&base, &["--thickness", "1e-4", "--poisson", "0.7"]),
        "nu",
    );
    fails_with(
        &with_owned(&base, &["--thickness", "1e-7"]),
        "data point 1: T = t/l = 0.00285714 with the layer thickness t = 1e-7 m",
    );
    let force = dir.path("force.csv");
    fs::write(
        &force,
        "indentation,force\n0,0\n1e-6,1e-9\n2e-6,3e-9\n3e-6,6e-9\n",
    )
    .unwrap();
    fails_with(
        &[
            "fit-force",
            force.to_str().unwrap(),
            "--geometry",
            "sphere",
            "--radius",
            "1e-3",
            "--thickness",
            "1e-4",
        ],
        "invalid --thickness 1e-4: fit-force fits on the elastic half-space only",
    );
}

fn with_owned<'a>(base: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
    base.iter().chain(extra).copied().collect()
}

/// A `curve` range the family refuses names the flags the user typed (`--size-min` above the
/// default end, twice the zero-load size; an inverted pair; `--size-max` beyond the solver's
/// range), in one line.
#[test]
fn curve_range_errors_name_the_size_flags() {
    let curve = |extra: &[&'static str]| with(&with(&["curve"], SPHERE), extra);
    fails_with(
        &curve(&["--size-min", "0.005", "--out", "-"]),
        "--size-min 0.005: invalid l_min",
    );
    fails_with(
        &curve(&["--size-min", "1e-4", "--size-max", "5e-5", "--out", "-"]),
        "--size-min 0.0001 --size-max 0.00005: invalid l_min",
    );
    fails_with(
        &curve(&["--size-max", "100", "--out", "-"]),
        "--size-max 100: invalid l (contact size, m)",
    );
}
