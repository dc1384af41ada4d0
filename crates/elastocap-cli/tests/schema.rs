//! Every command's `--json` validates against its published JSON Schema (`docs/schema/`,
//! generated from the library's result structs), and `elastocap schema` prints those schemas.

mod common;
use common::{ok, TempDir};
use serde_json::Value;
use std::path::PathBuf;

fn schema(name: &str) -> Value {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../../docs/schema/{name}.json"));
    serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap()
}

fn check(name: &str, args: &[&str]) -> Value {
    let out = ok(args);
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "{args:?}: not JSON ({e}): {}",
            String::from_utf8_lossy(&out.stdout)
        )
    });
    let validator = jsonschema::validator_for(&schema(name)).unwrap();
    let errors: Vec<String> = validator.iter_errors(&doc).map(|e| e.to_string()).collect();
    assert!(
        errors.is_empty(),
        "{args:?} against {name}: {errors:?}\n{doc:#}"
    );
    doc
}

const SPHERE: [&str; 10] = [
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
];

/// `[command] + material + more`.
fn cmd<'a>(command: &'a str, material: &[&'a str], more: &[&'a str]) -> Vec<&'a str> {
    std::iter::once(command)
        .chain(material.iter().copied())
        .chain(more.iter().copied())
        .collect()
}

#[test]
fn dimensionless_commands_validate() {
    let dir = TempDir::new("schema");
    let profile = dir.arg("p.csv");
    for g in ["cylinder", "sphere"] {
        let doc = check("solution", &[g, "-S", "0.1", "-F", "0", "--json"]);
        assert_eq!(doc["geometry"], g);
        assert!(doc["profile"].is_null());
        check("solution", &[g, "-S", "3", "-A", "2", "--json"]);
    }
    let doc = check(
        "solution",
        &[
            "cylinder",
            "-S",
            "0.1",
            "-A",
            "2",
            "--json",
            "--profile",
            &profile,
        ],
    );
    assert_eq!(doc["profile"], profile.as_str());
    assert_eq!(doc["substrate"]["kind"], "half-space");
    // a layer: the substrate with its thickness number, base and Poisson ratio
    let doc = check(
        "solution",
        &[
            "cylinder",
            "-S",
            "0.1",
            "-F",
            "0",
            "--layer",
            "2",
            "--base",
            "sliding",
            "--poisson",
            "0.3",
            "--json",
        ],
    );
    assert_eq!(doc["substrate"]["kind"], "layer");
    assert_eq!(doc["substrate"]["thickness"], 2.0);
    assert_eq!(doc["substrate"]["base"], "sliding");
    assert_eq!(doc["substrate"]["poisson"], 0.3);
    check(
        "similarity",
        &["similarity", "--json", "--at", "0,1e-3,1,1e3"],
    );
    check(
        "collapse",
        &["collapse", "-S", "1e-2", "--json", "--points", "11"],
    );
    check(
        "collapse",
        &[
            "collapse",
            "-S",
            "1e-2",
            "--geometry",
            "sphere",
            "--json",
            "--points",
            "11",
        ],
    );
}

#[test]
fn physical_commands_validate() {
    for geometry in ["sphere", "cylinder"] {
        let mut base = SPHERE;
        base[1] = geometry;
        let doc = check(
            "contact",
            &cmd("contact", &base, &["--load", "0", "--json"]),
        );
        assert_eq!(doc["geometry"], geometry);
        assert!(!doc["branches"].as_array().unwrap().is_empty());
        check(
            "contact",
            &cmd("contact", &base, &["--contact-size", "2e-4", "--json"]),
        );
        check("pulloff", &cmd("pulloff", &base, &["--json"]));
    }
    check(
        "pulloff",
        &cmd("pulloff", &SPHERE, &["--control", "displacement", "--json"]),
    );
    let doc = check(
        "force_curve",
        &cmd(
            "force-curve",
            &SPHERE,
            &[
                "--indentation-min",
                "-2e-5",
                "--indentation-max",
                "2e-5",
                "--points",
                "5",
                "--json",
            ],
        ),
    );
    assert!(!doc["points"].as_array().unwrap().is_empty());
    let mut cyl = SPHERE;
    cyl[1] = "cylinder";
    check(
        "contact",
        &cmd(
            "contact",
            &cyl,
            &["--load", "0", "--reference-length", "1e-2", "--json"],
        ),
    );
}

#[test]
fn fit_validates() {
    let dir = TempDir::new("schema-fit");
    let data = dir.path("data.csv");
    let mut text = String::from("load,contact_size\n");
    // loads of the model itself at 6 sizes (from `contact --contact-size`)
    for l in ["1.5e-4", "2e-4", "2.5e-4", "3e-4", "4e-4", "5e-4"] {
        let doc = check(
            "contact",
            &cmd("contact", &SPHERE, &["--contact-size", l, "--json"]),
        );
        text.push_str(&format!("{},{l}\n", doc["load"]));
    }
    std::fs::write(&data, text).unwrap();
    let data = data.to_str().unwrap();
    let doc = check(
        "fit",
        &[
            "fit",
            data,
            "--geometry",
            "sphere",
            "--radius",
            "1e-3",
            "--surface-tension",
            "0.03",
            "--json",
        ],
    );
    assert_eq!(doc["points"], 6);
}

#[test]
fn schema_command_prints_the_published_schemas() {
    for name in [
        "solution",
        "contact",
        "pulloff",
        "fit",
        "fit_force",
        "similarity",
        "collapse",
    ] {
        let out = ok(&["schema", name]);
        let printed: Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(printed, schema(name), "{name}");
    }
}
