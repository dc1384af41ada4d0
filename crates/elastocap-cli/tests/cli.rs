//! Tests of the command-line contract of `elastocap` (outside scripts rely on it): the JSON and
//! CSV outputs and their consistency with the solver, the sweep, determinism, atomic writes that
//! never clobber, and one-line errors naming the parameter for bad input.

use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::f64::consts::PI;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};

// ---------------------------------------------------------------------------------------------
// helpers
// ---------------------------------------------------------------------------------------------

/// A fresh directory under the system temp dir, removed on drop.
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        static COUNTER: AtomicUsize = AtomicUsize::new(0);
        let n = COUNTER.fetch_add(1, Ordering::SeqCst);
        let dir = std::env::temp_dir().join(format!(
            "elastocap-cli-test-{}-{n}-{tag}",
            std::process::id()
        ));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).expect("create temp dir");
        TempDir(dir)
    }

    fn path(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }

    /// The names of all entries (hidden ones included).
    fn listing(&self) -> BTreeSet<String> {
        fs::read_dir(&self.0)
            .expect("read temp dir")
            .map(|e| {
                e.expect("dir entry")
                    .file_name()
                    .to_string_lossy()
                    .into_owned()
            })
            .collect()
    }

    fn assert_listing(&self, expected: &[&str]) {
        let expected: BTreeSet<String> = expected.iter().map(|s| s.to_string()).collect();
        assert_eq!(
            self.listing(),
            expected,
            "unexpected files (temporary files left behind?)"
        );
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

fn run_in(dir: Option<&Path>, args: &[&str]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_elastocap"));
    cmd.args(args);
    if let Some(d) = dir {
        cmd.current_dir(d);
    }
    cmd.output().expect("run elastocap")
}

fn run(args: &[&str]) -> Output {
    run_in(None, args)
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8(bytes.to_vec()).expect("UTF-8 output")
}

/// Runs a command that must succeed; returns stdout.
fn ok(args: &[&str]) -> String {
    let out = run(args);
    assert!(
        out.status.success(),
        "elastocap {args:?} failed: {}",
        text(&out.stderr)
    );
    assert!(
        !text(&out.stderr).contains("panicked"),
        "{}",
        text(&out.stderr)
    );
    text(&out.stdout)
}

/// Checks a refused command: non-zero exit, no stdout, exactly one line on stderr, no panic, and
/// the line contains at least one of each group of alternatives (case-insensitive).
fn assert_error(out: &Output, args: &[&str], groups: &[&[&str]]) -> String {
    let stderr = text(&out.stderr);
    assert!(
        !out.status.success(),
        "elastocap {args:?} succeeded; stdout: {}",
        text(&out.stdout)
    );
    assert!(
        !stderr.contains("panicked"),
        "elastocap {args:?} panicked: {stderr}"
    );
    assert!(
        out.stdout.is_empty(),
        "elastocap {args:?} printed to stdout on error: {}",
        text(&out.stdout)
    );
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(
        lines.len(),
        1,
        "elastocap {args:?}: stderr must be one line, got {stderr:?}"
    );
    assert!(
        !lines[0].trim().is_empty(),
        "elastocap {args:?}: empty error"
    );
    let lower = lines[0].to_lowercase();
    for group in groups {
        assert!(
            group.iter().any(|g| lower.contains(&g.to_lowercase())),
            "elastocap {args:?}: error {:?} names none of {group:?}",
            lines[0]
        );
    }
    lines[0].to_string()
}

fn refused(args: &[&str], groups: &[&[&str]]) -> String {
    assert_error(&run(args), args, groups)
}

/// The error line must name the surface tension and its range.
const TENSION: &[&[&str]] = &[&["tension", "-S"], &["1e-6"], &["1e6"]];
const ADHESION: &[&[&str]] = &[&["adhesion", "-A"], &["1e9"]];
const LOAD: &[&[&str]] = &[&["load", "-F"], &["1e12"]];

/// A `--json` result: the parsed value, and its top-level numbers read exactly.
///
/// serde_json's default float parser is not correctly rounded (it may be off by an ulp without
/// its `float_roundtrip` feature), so numbers are taken from the text with `str::parse`.
struct Json {
    value: Value,
    exact: BTreeMap<String, f64>,
}

impl std::ops::Index<&str> for Json {
    type Output = Value;
    fn index(&self, key: &str) -> &Value {
        &self.value[key]
    }
}

impl std::fmt::Display for Json {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.value.fmt(f)
    }
}

impl Json {
    fn parse(doc: &str) -> Json {
        let value: Value =
            serde_json::from_str(doc).unwrap_or_else(|e| panic!("bad JSON ({e}): {doc}"));
        assert!(value.is_object(), "not one JSON object: {doc}");
        Json {
            value,
            exact: top_level_numbers(doc),
        }
    }

    fn get(&self, key: &str) -> Option<&Value> {
        self.value.get(key)
    }
}

/// The numbers among the values of the top-level object of a JSON document, parsed with
/// `str::parse` (correctly rounded).
fn top_level_numbers(doc: &str) -> BTreeMap<String, f64> {
    let b = doc.as_bytes();
    let (mut i, mut depth) = (0, 0);
    let mut key: Option<String> = None;
    let mut value_next = false;
    let mut out = BTreeMap::new();
    while i < b.len() {
        match b[i] {
            b'"' => {
                let start = i + 1;
                i += 1;
                while b[i] != b'"' {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
                if depth == 1 && !value_next {
                    key = Some(doc[start..i].to_string());
                }
                value_next = false;
                i += 1;
            }
            b':' => {
                value_next = depth == 1;
                i += 1;
            }
            b'{' | b'[' => {
                depth += 1;
                value_next = false;
                i += 1;
            }
            b'}' | b']' => {
                depth -= 1;
                i += 1;
            }
            b',' => {
                value_next = false;
                i += 1;
            }
            c if c == b'-' || c.is_ascii_digit() => {
                let start = i;
                while i < b.len() && matches!(b[i], b'0'..=b'9' | b'-' | b'+' | b'.' | b'e' | b'E')
                {
                    i += 1;
                }
                if value_next && depth == 1 {
                    let k = key.take().expect("key before value");
                    let v: f64 = doc[start..i].parse().expect("JSON number");
                    out.insert(k, v);
                }
                value_next = false;
            }
            _ => i += 1,
        }
    }
    out
}

fn json(args: &[&str]) -> Json {
    let mut all = args.to_vec();
    all.push("--json");
    Json::parse(&ok(&all))
}

/// A top-level number, exactly as printed.
fn num(v: &Json, key: &str) -> f64 {
    let x = *v
        .exact
        .get(key)
        .unwrap_or_else(|| panic!("no number {key:?} in {}", v.value));
    // the exact reading agrees with serde_json's to within its parsing error
    let approx = v.value[key].as_f64().expect("number");
    assert!(
        (x - approx).abs() <= 4.0 * f64::EPSILON * x.abs(),
        "{key}: {x} vs {approx}"
    );
    x
}

/// A parsed CSV table of a header and rows (the outputs have no quoted cells).
struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Csv {
    fn parse(doc: &str) -> Csv {
        let mut lines = doc.lines();
        let header: Vec<String> = lines
            .next()
            .expect("CSV header")
            .split(',')
            .map(str::to_string)
            .collect();
        let rows: Vec<Vec<String>> = lines
            .map(|l| l.split(',').map(str::to_string).collect::<Vec<_>>())
            .collect();
        for r in &rows {
            assert_eq!(r.len(), header.len(), "ragged CSV row {r:?}");
        }
        assert!(doc.ends_with('\n'), "CSV must end with a newline");
        Csv { header, rows }
    }

    fn col(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name:?} in {:?}", self.header))
    }

    fn values(&self, name: &str) -> Vec<f64> {
        let c = self.col(name);
        self.rows
            .iter()
            .map(|r| {
                r[c].parse::<f64>()
                    .unwrap_or_else(|_| panic!("{name} = {:?} is not a number", r[c]))
            })
            .collect()
    }

    fn cell(&self, row: usize, name: &str) -> &str {
        &self.rows[row][self.col(name)]
    }
}

fn rel_close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

// ---------------------------------------------------------------------------------------------
// cylinder: JSON and table
// ---------------------------------------------------------------------------------------------

/// Checks the keys and internal consistency of a `cylinder --json` result.
fn check_solution(v: &Json, s: f64) {
    assert_eq!(v["geometry"], "cylinder", "{v}");
    for key in [
        "S",
        "A",
        "F",
        "u_edge",
        "indentation",
        "error_estimate",
        "unknowns",
    ] {
        assert!(v.get(key).is_some(), "key {key:?} missing in {v}");
    }
    assert_eq!(num(v, "S"), s);
    let a = num(v, "A");
    let f = num(v, "F");
    assert!(a.is_finite() && a >= 0.0, "A = {a}");
    assert!(f.is_finite(), "F = {f}");
    assert_eq!(num(v, "u_edge"), 1.0 - a, "u_edge must be exactly 1 - A");
    assert!(num(v, "indentation").is_finite());
    let e = num(v, "error_estimate");
    let computed = if v["given"] == "F" { a } else { f };
    assert!(e.is_finite() && e > 0.0, "error_estimate = {e}");
    assert!(
        e < 1e-8 * computed.abs().max(1.0),
        "error_estimate {e:e} too large (computed {computed})"
    );
    let n = v["unknowns"]
        .as_u64()
        .unwrap_or_else(|| panic!("unknowns not an integer: {v}"));
    assert!(n > 0);
}

#[test]
fn json_given_adhesion_is_consistent() {
    for (s, a) in [
        ("0.1", 2.0),
        ("1e-6", 0.0),
        ("1", 1.0),
        ("1e6", 0.5),
        ("3e-3", 17.25),
    ] {
        let v = json(&["cylinder", "-S", s, "-A", &a.to_string()]);
        check_solution(&v, s.parse().unwrap());
        assert_eq!(num(&v, "A"), a, "given A must come back exactly");
        // the accuracy contract is relative for |F| > 1 (absolute below)
        assert!(
            num(&v, "error_estimate") < 1e-9 * num(&v, "F").abs().max(1.0),
            "error_estimate {} at S = {s}, A = {a}",
            num(&v, "error_estimate")
        );
    }
}

#[test]
fn json_given_load_is_consistent() {
    for (s, f) in [
        ("0.1", 0.0),
        ("1e-6", 0.0),
        ("2", -3.0),
        ("1e6", 0.0),
        ("0.01", 0.5),
    ] {
        let v = json(&["cylinder", "-S", s, "-F", &f.to_string()]);
        check_solution(&v, s.parse().unwrap());
        assert_eq!(num(&v, "F"), f, "given F must come back exactly");
        assert!(num(&v, "error_estimate") < 1e-8);
    }
}

#[test]
fn long_option_names_are_the_same_as_the_short_ones() {
    let short = ok(&["cylinder", "-S", "0.1", "-A", "2", "--json"]);
    let long = ok(&["cylinder", "--tension", "0.1", "--adhesion", "2", "--json"]);
    let eq = ok(&["cylinder", "--tension=0.1", "--adhesion=2", "--json"]);
    assert_eq!(short, long);
    assert_eq!(short, eq);
    let short = ok(&["cylinder", "-S", "0.1", "-F", "-1.5", "--json"]);
    let long = ok(&["cylinder", "--tension", "0.1", "--load", "-1.5", "--json"]);
    let eq = ok(&["cylinder", "--tension=0.1", "--load=-1.5", "--json"]);
    assert_eq!(short, long);
    assert_eq!(short, eq);
}

#[test]
fn negative_loads_parse() {
    for args in [
        &["cylinder", "-S", "1", "-F", "-3", "--json"][..],
        &["cylinder", "-S", "1", "--load", "-3", "--json"],
        &["cylinder", "-F", "-3", "-S", "1", "--json"],
        &["cylinder", "-S", "1", "-F", "-3.0", "--json"],
        &["cylinder", "-S", "1", "-F", "-0.25", "--json"],
        &["cylinder", "-S", "1", "-F", "-2e3", "--json"],
    ] {
        let v = Json::parse(&ok(args));
        let f = num(&v, "F");
        assert!(f < 0.0, "{args:?}: F = {f}");
        assert!(num(&v, "A") > 0.0, "a tensile load needs adhesion");
    }
    let v = json(&["cylinder", "-S", "1", "-F", "-3"]);
    assert_eq!(num(&v, "F"), -3.0);
}

/// BUG (contract violation, fails at the time of writing): negative loads written with a
/// negative exponent or without a leading digit are rejected by the argument parser as
/// unknown flags ("unexpected argument '-1' found"), e.g. `elastocap cylinder -S 1 -F -1e-3`.
#[test]
fn negative_loads_in_any_float_notation_parse() {
    for f in ["-1e-3", "-.5", "-1e+3", "-2.5E-1"] {
        let args = ["cylinder", "-S", "1", "-F", f, "--json"];
        let out = run(&args);
        assert!(
            out.status.success(),
            "elastocap {args:?} failed: {}",
            text(&out.stderr)
        );
        let v = Json::parse(&text(&out.stdout));
        assert_eq!(num(&v, "F"), f.parse::<f64>().unwrap());
    }
}

#[test]
fn table_output_is_short_and_readable() {
    let table = ok(&["cylinder", "-S", "0.1", "-A", "2"]);
    let v = json(&["cylinder", "-S", "0.1", "-A", "2"]);
    assert!(!table.trim_start().starts_with('{'), "table, not JSON");
    let lines: Vec<&str> = table.lines().filter(|l| !l.trim().is_empty()).collect();
    assert!(
        (3..=25).contains(&lines.len()),
        "{} lines: {table}",
        lines.len()
    );
    // the computed load appears on the line of F
    let f_line = lines
        .iter()
        .find(|l| l.trim_start().starts_with("F "))
        .unwrap_or_else(|| panic!("no line for F in {table}"));
    let f: f64 = f_line
        .split_whitespace()
        .find_map(|w| w.parse().ok())
        .unwrap_or_else(|| panic!("no number on {f_line:?}"));
    assert!(rel_close(f, num(&v, "F"), 1e-6), "{f} vs {}", num(&v, "F"));
    assert!(table.contains("0.1") && table.contains('2'));
}

// ---------------------------------------------------------------------------------------------
// cylinder: physics through the CLI
// ---------------------------------------------------------------------------------------------

#[test]
fn jkr_limit_at_small_tension() {
    // A S^{1/2} → π/2^{3/2} at zero load as S → 0 (paper eqs. 11, 15)
    let v = json(&["cylinder", "-S", "1e-6", "-F", "0"]);
    let k = num(&v, "A") * 1e-3;
    let jkr = PI / 8f64.sqrt();
    assert!(rel_close(k, jkr, 1e-3), "A S^1/2 = {k}, JKR {jkr}");
}

#[test]
fn hertz_and_liquid_limits() {
    // Hertz: F → 1 at A = 0, S → 0
    let v = json(&["cylinder", "-S", "1e-6", "-A", "0"]);
    assert!((num(&v, "F") - 1.0).abs() < 1e-4, "F = {}", num(&v, "F"));
    // liquid: A → 1 at F = 0, S → ∞
    let v = json(&["cylinder", "-S", "1e6", "-F", "0"]);
    assert!((num(&v, "A") - 1.0).abs() < 1e-4, "A = {}", num(&v, "A"));
    assert!(num(&v, "u_edge").abs() < 1e-4);
}

#[test]
fn adhesion_load_round_trip() {
    for (s, a) in [("0.1", 2.0), ("1e-4", 50.0), ("30", 0.75), ("0.1", 10.0)] {
        let by_a = json(&["cylinder", "-S", s, "-A", &a.to_string()]);
        let f = num(&by_a, "F");
        // Display prints the shortest string that parses back to the same f64
        let by_f = json(&["cylinder", "-S", s, "-F", &f.to_string()]);
        assert_eq!(num(&by_f, "F"), f);
        let back = num(&by_f, "A");
        assert!(
            (back - a).abs() <= 1e-9 * a.max(1.0),
            "S = {s}: A = {a} -> F = {f} -> A = {back}"
        );
        assert_eq!(by_f["given"], "F");
        assert_eq!(by_a["given"], "A");
    }
}

#[test]
fn load_above_the_nonadhesive_load_is_refused() {
    let v = json(&["cylinder", "-S", "1e-3", "-A", "0"]);
    let fp = num(&v, "F");
    let too_much = (fp + 1e-3).to_string();
    refused(
        &["cylinder", "-S", "1e-3", "-F", &too_much],
        &[&["load", "-F"]],
    );
    refused(&["cylinder", "-S", "1e-3", "-F", "2"], &[&["load", "-F"]]);
    // just below is fine and gives a small A
    let v = json(&["cylinder", "-S", "1e-3", "-F", &(fp - 1e-6).to_string()]);
    assert!(num(&v, "A") > 0.0 && num(&v, "A") < 1e-3);
}

#[test]
fn same_command_gives_identical_output() {
    let dir = TempDir::new("determinism");
    let p1 = dir.path("one.csv");
    let p2 = dir.path("two.csv");
    let args = |p: &Path| {
        vec![
            "cylinder".to_string(),
            "-S".into(),
            "0.05".into(),
            "-A".into(),
            "3".into(),
            "--json".into(),
            "--points".into(),
            "50".into(),
            "--profile".into(),
            p.display().to_string(),
        ]
    };
    let a1 = args(&p1);
    let a2 = args(&p2);
    let o1 = run(&a1.iter().map(String::as_str).collect::<Vec<_>>());
    let o2 = run(&a2.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(o1.status.success() && o2.status.success());
    let j1: Value = serde_json::from_slice(&o1.stdout).unwrap();
    let j2: Value = serde_json::from_slice(&o2.stdout).unwrap();
    // all but the echoed profile path are byte-identical
    let strip = |mut j: Value| {
        j.as_object_mut().unwrap().remove("profile");
        serde_json::to_string(&j).unwrap()
    };
    assert_eq!(strip(j1), strip(j2));
    assert_eq!(fs::read(&p1).unwrap(), fs::read(&p2).unwrap());
    // and stdout proper, for the same arguments
    let t1 = ok(&["cylinder", "-S", "0.05", "-F", "-1", "--json"]);
    let t2 = ok(&["cylinder", "-S", "0.05", "-F", "-1", "--json"]);
    assert_eq!(t1, t2);
    let t1 = ok(&["cylinder", "-S", "0.05", "-F", "-1"]);
    let t2 = ok(&["cylinder", "-S", "0.05", "-F", "-1"]);
    assert_eq!(t1, t2);
    dir.assert_listing(&["one.csv", "two.csv"]);
}

// ---------------------------------------------------------------------------------------------
// cylinder: the profile CSV
// ---------------------------------------------------------------------------------------------

fn check_profile(doc: &str, points: usize) {
    let csv = Csv::parse(doc);
    assert_eq!(csv.rows.len(), points, "profile rows");
    let x = csv.values("X");
    let h = csv.values("H");
    let u = csv.values("u");
    let h2 = csv.values("H2");
    let stress = csv.values("stress");
    for (i, name) in csv.header.iter().enumerate() {
        if name == "region" {
            continue;
        }
        for r in &csv.rows {
            let v: f64 = r[i]
                .parse()
                .unwrap_or_else(|_| panic!("{name} = {:?} is not a number", r[i]));
            assert!(v.is_finite(), "{name} = {v}");
        }
    }
    let mut inside = 0;
    for i in 0..points {
        assert!(
            x[i].is_finite() && h[i].is_finite() && stress[i].is_finite(),
            "row {i}"
        );
        if i > 0 {
            assert!(x[i] > x[i - 1], "X not increasing at row {i}");
        }
        assert!(x[i] >= 0.0 && x[i] != 1.0, "X = {}", x[i]);
        if x[i] < 1.0 {
            inside += 1;
            assert_eq!(u[i], x[i], "inside, u = X (row {i})");
            assert_eq!(h2[i], 1.0, "inside, H'' = 1 (row {i})");
        }
    }
    assert!(inside >= 1, "no row with X < 1");
    assert!(inside < points, "no row with X > 1");
    if csv.header.iter().any(|h| h == "region") {
        for (i, xi) in x.iter().enumerate() {
            let expect = if *xi < 1.0 { "inside" } else { "outside" };
            assert_eq!(csv.cell(i, "region"), expect);
        }
    }
}

#[test]
fn profile_csv_has_the_requested_rows_and_finite_values() {
    let dir = TempDir::new("profile");
    for (s, given, points) in [
        ("0.1", ["-A", "2"], Some(37)),
        ("1e-6", ["-F", "0"], Some(2)),
        ("1e6", ["-A", "1000"], Some(9)),
        ("1", ["-F", "-3"], None),
    ] {
        let name = format!("p{}.csv", dir.listing().len());
        let path = dir.path(&name);
        let path_s = path.display().to_string();
        let mut args = vec![
            "cylinder",
            "-S",
            s,
            given[0],
            given[1],
            "--profile",
            &path_s,
        ];
        let p;
        if let Some(n) = points {
            p = n.to_string();
            args.extend(["--points", &p]);
        }
        let stdout = ok(&args);
        assert!(!stdout.is_empty(), "the table is still printed");
        let doc = fs::read_to_string(&path).unwrap();
        check_profile(&doc, points.unwrap_or(401));
    }
    dir.assert_listing(&["p0.csv", "p1.csv", "p2.csv", "p3.csv"]);
}

#[test]
fn profile_relative_path_is_written_in_the_working_directory() {
    let dir = TempDir::new("relative");
    let out = run_in(
        Some(&dir.0),
        &[
            "cylinder",
            "-S",
            "0.2",
            "-A",
            "1",
            "--json",
            "--profile",
            "rel.csv",
            "--points",
            "8",
        ],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    check_profile(&fs::read_to_string(dir.path("rel.csv")).unwrap(), 8);
    dir.assert_listing(&["rel.csv"]);
}

#[test]
fn profile_never_clobbers_without_force() {
    let dir = TempDir::new("clobber");
    let path = dir.path("old.csv");
    let path_s = path.display().to_string();
    fs::write(&path, "precious\n").unwrap();
    let args = ["cylinder", "-S", "0.1", "-A", "2", "--profile", &path_s];
    let line = refused(&args, &[&["--profile"]]);
    assert!(
        line.contains("--force") || line.contains("exists"),
        "{line}"
    );
    assert_eq!(fs::read_to_string(&path).unwrap(), "precious\n");
    dir.assert_listing(&["old.csv"]);
    // the same with --json: still refused, nothing printed
    let mut with_json = args.to_vec();
    with_json.push("--json");
    refused(&with_json, &[&["--profile"]]);
    assert_eq!(fs::read_to_string(&path).unwrap(), "precious\n");
    // --force replaces it, atomically
    let mut forced = args.to_vec();
    forced.extend(["--force", "--points", "5"]);
    ok(&forced);
    check_profile(&fs::read_to_string(&path).unwrap(), 5);
    dir.assert_listing(&["old.csv"]);
}

#[test]
fn unwritable_profile_paths_are_refused() {
    let dir = TempDir::new("unwritable");
    fs::write(dir.path("file"), "x").unwrap();
    fs::create_dir(dir.path("sub")).unwrap();
    for target in [
        dir.path("missing/p.csv"),
        dir.path("file/p.csv"),
        dir.path("sub"),
    ] {
        let t = target.display().to_string();
        refused(
            &["cylinder", "-S", "0.1", "-A", "2", "--profile", &t],
            &[&["--profile"]],
        );
        refused(
            &[
                "cylinder",
                "-S",
                "0.1",
                "-A",
                "2",
                "--json",
                "--profile",
                &t,
            ],
            &[&["--profile"]],
        );
    }
    dir.assert_listing(&["file", "sub"]);
    assert!(fs::read_dir(dir.path("sub")).unwrap().next().is_none());
    assert_eq!(fs::read_to_string(dir.path("file")).unwrap(), "x");
}

// ---------------------------------------------------------------------------------------------
// cylinder: bad input
// ---------------------------------------------------------------------------------------------

#[test]
fn bad_tension_is_one_line_naming_it() {
    for s in [
        "0", "-1", "-0", "nan", "NaN", "inf", "1e-7", "9.99e-7", "1.0001e6", "2e6", "abc", "",
    ] {
        refused(&["cylinder", "-S", s, "-A", "1"], TENSION);
        refused(&["cylinder", "--tension", s, "-F", "0"], TENSION);
    }
    refused(&["cylinder", "--tension=-inf", "-A", "1"], TENSION);
    refused(&["cylinder", "--tension=-1e-3", "-A", "1"], TENSION);
    // missing S
    refused(&["cylinder", "-A", "1"], &[&["tension", "-S"]]);
    // the boundaries are valid
    ok(&["cylinder", "-S", "1e-6", "-A", "1"]);
    ok(&["cylinder", "-S", "1e6", "-A", "1"]);
}

/// BUG (contract violation, fails at the time of writing): a negative value written as `-inf`,
/// with an exponent sign or without a leading digit is taken for a flag, and the error names
/// neither the parameter nor its range: `elastocap cylinder -S -inf -A 1` says "error:
/// unexpected argument '-i' found", `-S -1e-3` says "unexpected argument '-1' found", `-S -.5`
/// says "unexpected argument '-.' found". The same for `-F -inf`, `-A -1e-300`,
/// `--tension-min -1e-3` and `--points -2`.
#[test]
fn negative_values_in_any_notation_are_one_line_naming_the_parameter() {
    for s in ["-inf", "-1e-3", "-.5", "-1e+3"] {
        refused(&["cylinder", "-S", s, "-A", "1"], TENSION);
        refused(&sweep_args(["-F", "0"], s, "1", "2"), TENSION);
        refused(&sweep_args(["-F", "0"], "1e-3", s, "2"), TENSION);
    }
    refused(&["cylinder", "-S", "1", "-F", "-inf"], LOAD);
    for a in ["-inf", "-1e-300", "-.5"] {
        refused(&["cylinder", "-S", "1", "-A", a], ADHESION);
    }
    refused(&sweep_args(["-A", "1"], "1e-3", "1", "-2"), &[&["points"]]);
}

#[test]
fn bad_adhesion_is_one_line_naming_it() {
    for a in ["-1", "-0.001", "nan", "inf", "1e10", "x"] {
        refused(&["cylinder", "-S", "1", "-A", a], ADHESION);
        refused(&["cylinder", "-S", "1", "--adhesion", a], ADHESION);
    }
    refused(&["cylinder", "-S", "1", "--adhesion=-inf"], ADHESION);
    refused(&["cylinder", "-S", "1", "--adhesion=-1e-300"], ADHESION);
}

#[test]
fn bad_load_is_one_line_naming_it() {
    for f in ["nan", "inf", "1e13", "-1e13", "y"] {
        refused(&["cylinder", "-S", "1", "-F", f], LOAD);
        refused(&["cylinder", "-S", "1", "--load", f], LOAD);
    }
    refused(&["cylinder", "-S", "1", "--load=-inf"], LOAD);
}

#[test]
fn exactly_one_of_adhesion_and_load() {
    let either: &[&[&str]] = &[&["adhesion", "load", "-A", "-F"]];
    refused(&["cylinder", "-S", "1"], either);
    refused(&["cylinder", "-S", "1", "-A", "1", "-F", "0"], either);
    refused(&["cylinder", "-S", "1", "-F", "0", "-A", "1"], either);
    refused(
        &[
            "sweep",
            "cylinder",
            "--tension-min",
            "1e-3",
            "--tension-max",
            "1",
            "--points",
            "3",
        ],
        either,
    );
    refused(
        &[
            "sweep",
            "cylinder",
            "-A",
            "1",
            "-F",
            "0",
            "--tension-min",
            "1e-3",
            "--tension-max",
            "1",
            "--points",
            "3",
        ],
        either,
    );
}

// ---------------------------------------------------------------------------------------------
// sweep
// ---------------------------------------------------------------------------------------------

fn sweep_args<'a>(given: [&'a str; 2], min: &'a str, max: &'a str, n: &'a str) -> Vec<&'a str> {
    vec![
        "sweep",
        "cylinder",
        given[0],
        given[1],
        "--tension-min",
        min,
        "--tension-max",
        max,
        "--points",
        n,
    ]
}

#[test]
fn sweep_is_log_spaced_with_the_right_columns() {
    let doc = ok(&sweep_args(["-F", "0"], "1e-6", "1e6", "13"));
    let csv = Csv::parse(&doc);
    for c in ["S", "A", "F", "error_estimate", "indentation_error"] {
        csv.col(c);
    }
    assert_eq!(csv.rows.len(), 13);
    for (d, e) in csv
        .values("indentation")
        .iter()
        .zip(csv.values("indentation_error"))
    {
        // up to 2.3e-5 at S = 1e6: the round-off floor of H(1), whose terms grow like S
        assert!(
            e > 0.0 && e < 1e-4 * d.abs().max(1.0),
            "indentation {d} error {e}"
        );
    }
    let s = csv.values("S");
    assert_eq!(s[0], 1e-6, "first S is the minimum, exactly");
    assert_eq!(s[12], 1e6, "last S is the maximum, exactly");
    for (i, w) in s.windows(2).enumerate() {
        let step = (w[1] / w[0]).log10();
        assert!((step - 1.0).abs() < 1e-12, "log10 step {step} at row {i}");
    }
    for (i, f) in csv.values("F").iter().enumerate() {
        assert_eq!(*f, 0.0, "F column is the given load (row {i})");
    }
    let a = csv.values("A");
    let e = csv.values("error_estimate");
    for i in 0..13 {
        assert!(
            a[i].is_finite() && a[i] > 0.0,
            "A = {} at S = {}",
            a[i],
            s[i]
        );
        assert!(e[i] > 0.0 && e[i] < 1e-8 * a[i].max(1.0), "error {}", e[i]);
        if i > 0 {
            // at zero load the adhesion needed falls with S (JKR ~ S^{-1/2} to liquid 1)
            assert!(a[i] < a[i - 1], "A not decreasing in S at row {i}");
        }
    }
    assert!(rel_close(a[0] * 1e-3, PI / 8f64.sqrt(), 1e-3));
    assert!((a[12] - 1.0).abs() < 1e-4);
}

#[test]
fn sweep_rows_agree_with_single_runs() {
    // Both paths use the same solver and options, and S in the CSV is printed to round-trip:
    // the results are in fact bit-identical; 1e-12 leaves room only for a different
    // (equally accurate) evaluation order.
    for given in [["-F", "-1"], ["-A", "2.5"]] {
        let doc = ok(&sweep_args(given, "1e-4", "1e2", "7"));
        let csv = Csv::parse(&doc);
        assert_eq!(csv.rows.len(), 7);
        let a = csv.values("A");
        let f = csv.values("F");
        let e = csv.values("error_estimate");
        for i in [0, 3, 4, 6] {
            let s = csv.cell(i, "S");
            let v = json(&["cylinder", "-S", s, given[0], given[1]]);
            assert_eq!(num(&v, "S"), s.parse::<f64>().unwrap());
            assert!(
                rel_close(a[i], num(&v, "A"), 1e-12),
                "{given:?} S = {s}: sweep A {} vs cylinder A {}",
                a[i],
                num(&v, "A")
            );
            assert!(
                rel_close(f[i], num(&v, "F"), 1e-12),
                "{given:?} S = {s}: sweep F {} vs cylinder F {}",
                f[i],
                num(&v, "F")
            );
            assert!(
                rel_close(e[i], num(&v, "error_estimate"), 1e-6),
                "error estimates {} vs {}",
                e[i],
                num(&v, "error_estimate")
            );
            if csv.header.iter().any(|h| h == "u_edge") {
                assert_eq!(csv.values("u_edge")[i], 1.0 - a[i]);
            }
        }
    }
}

#[test]
fn sweep_threads_do_not_change_the_output() {
    let base = sweep_args(["-F", "-2"], "1e-5", "1e5", "11");
    let one = {
        let mut a = base.clone();
        a.extend(["--threads", "1"]);
        ok(&a)
    };
    assert_eq!(one, ok(&base), "default threads");
    for t in ["2", "3", "16"] {
        let mut a = base.clone();
        a.extend(["--threads", t]);
        assert_eq!(ok(&a), one, "--threads {t}");
    }
    assert_eq!(ok(&base), one, "same command, same bytes");
}

#[test]
fn sweep_single_point_and_degenerate_range() {
    let csv = Csv::parse(&ok(&sweep_args(["-A", "1"], "0.5", "0.5", "1")));
    assert_eq!(csv.rows.len(), 1);
    assert_eq!(csv.values("S"), vec![0.5]);
    assert_eq!(csv.values("A"), vec![1.0]);
    let csv = Csv::parse(&ok(&sweep_args(["-A", "1"], "0.5", "0.5", "3")));
    assert_eq!(csv.values("S"), vec![0.5; 3]);
    let a = csv.values("F");
    assert!(a[0] == a[1] && a[1] == a[2]);
}

#[test]
fn sweep_out_file_equals_stdout() {
    let dir = TempDir::new("sweep-out");
    let path = dir.path("sweep.csv");
    let p = path.display().to_string();
    let base = sweep_args(["-F", "-3"], "1e-3", "10", "5");
    let stdout = ok(&base);
    let mut with_out = base.clone();
    with_out.extend(["--out", &p]);
    let printed = ok(&with_out);
    assert!(
        printed.is_empty(),
        "with --out, nothing on stdout: {printed}"
    );
    assert_eq!(fs::read_to_string(&path).unwrap(), stdout);
    dir.assert_listing(&["sweep.csv"]);
    let csv = Csv::parse(&stdout);
    assert_eq!(csv.rows.len(), 5);
    assert!(csv.values("F").iter().all(|&f| f == -3.0));
}

#[test]
fn sweep_never_clobbers_without_force() {
    let dir = TempDir::new("sweep-clobber");
    let path = dir.path("sweep.csv");
    let p = path.display().to_string();
    fs::write(&path, "S,A\nprecious\n").unwrap();
    let mut args = sweep_args(["-A", "1"], "1e-2", "1", "3");
    args.extend(["--out", &p]);
    let line = refused(&args, &[&["--out"]]);
    assert!(
        line.contains("--force") || line.contains("exists"),
        "{line}"
    );
    assert_eq!(fs::read_to_string(&path).unwrap(), "S,A\nprecious\n");
    dir.assert_listing(&["sweep.csv"]);
    args.push("--force");
    ok(&args);
    let csv = Csv::parse(&fs::read_to_string(&path).unwrap());
    assert_eq!(csv.rows.len(), 3);
    dir.assert_listing(&["sweep.csv"]);
}

#[test]
fn sweep_unwritable_out_is_refused() {
    let dir = TempDir::new("sweep-unwritable");
    fs::write(dir.path("file"), "x").unwrap();
    fs::create_dir(dir.path("sub")).unwrap();
    for target in [
        dir.path("missing/s.csv"),
        dir.path("file/s.csv"),
        dir.path("sub"),
    ] {
        let t = target.display().to_string();
        let mut args = sweep_args(["-A", "1"], "1e-2", "1", "3");
        args.extend(["--out", &t]);
        refused(&args, &[&["--out"]]);
    }
    dir.assert_listing(&["file", "sub"]);
    assert!(fs::read_dir(dir.path("sub")).unwrap().next().is_none());
}

#[test]
fn sweep_bad_input_is_one_line_naming_it() {
    for s in ["0", "-1", "nan", "inf", "1e-7", "2e6"] {
        refused(&sweep_args(["-A", "1"], s, "1", "3"), TENSION);
        refused(&sweep_args(["-A", "1"], "1e-3", s, "3"), TENSION);
    }
    refused(
        &sweep_args(["-A", "1"], "1", "0.1", "3"),
        &[&["tension-min", "tension-max"]],
    );
    refused(&sweep_args(["-A", "-1"], "1e-3", "1", "3"), ADHESION);
    refused(&sweep_args(["-A", "nan"], "1e-3", "1", "3"), ADHESION);
    refused(&sweep_args(["-F", "nan"], "1e-3", "1", "3"), LOAD);
    refused(&sweep_args(["-F", "inf"], "1e-3", "1", "3"), LOAD);
    refused(&sweep_args(["-F", "1e13"], "1e-3", "1", "3"), LOAD);
    refused(&sweep_args(["-A", "1"], "1e-3", "1", "0"), &[&["points"]]);
    // a load above the non-adhesive load at some S of the sweep: no solution, no file
    let dir = TempDir::new("sweep-nosolution");
    let p = dir.path("s.csv").display().to_string();
    let mut args = sweep_args(["-F", "5"], "1e-3", "1", "4");
    args.extend(["--out", &p]);
    refused(&args, &[&["load", "-F"]]);
    dir.assert_listing(&[]);
}

/// A layer's flags: what they solve, and each bad input refused with one line naming the flag and
/// its range.
#[test]
fn layer_flags_solve_on_a_layer_and_refuse_bad_input() {
    let out = ok(&["cylinder", "-S", "0.1", "-A", "0.5", "--layer", "1"]);
    assert!(
        out.contains("thickness number") && out.contains("bonded base, nu = 0.5"),
        "{out}"
    );
    // the layer is stiffer than the half-space: a larger load at the same contact and adhesion
    let on_layer = json(&["cylinder", "-S", "0.1", "-A", "0.5", "--layer", "1"]);
    let half = json(&["cylinder", "-S", "0.1", "-A", "0.5"]);
    assert!(num(&on_layer, "F") > 1.5 * num(&half, "F"));
    assert_eq!(on_layer["substrate"]["kind"], "layer");
    refused(
        &["cylinder", "-S", "1", "-F", "0", "--base", "sliding"],
        &[&["--layer"]],
    );
    refused(
        &["cylinder", "-S", "1", "-F", "0", "--poisson", "0.3"],
        &[&["--layer"]],
    );
    for t in ["0", "-1", "nan", "inf", "1e-3", "1e5"] {
        refused(
            &["cylinder", "-S", "1", "-F", "0", "--layer", t],
            &[&["--layer"], &["thickness"], &["0.01"], &["1e4", "10000"]],
        );
    }
    for nu in ["0.6", "-0.1", "0.495", "nan"] {
        refused(
            &[
                "cylinder",
                "-S",
                "1",
                "-F",
                "0",
                "--layer",
                "1",
                "--poisson",
                nu,
            ],
            &[&["--poisson"], &["poisson"], &["0.49"], &["0.5"]],
        );
    }
    refused(
        &[
            "cylinder", "-S", "1", "-F", "0", "--layer", "1", "--base", "glued",
        ],
        &[&["bonded"], &["sliding"]],
    );
    refused(
        &["cylinder", "-S", "1e4", "-F", "0", "--layer", "0.01"],
        &[&["S/T"], &["too thin"]],
    );
    refused(
        &["sphere", "-S", "1e4", "-F", "0", "--layer", "0.01"],
        &[&["S/T"], &["too thin"]],
    );
    // the sweep takes the same flags
    let csv = ok(&[
        "sweep",
        "cylinder",
        "-A",
        "0",
        "--tension-min",
        "0.01",
        "--tension-max",
        "1",
        "--points",
        "3",
        "--layer",
        "1",
    ]);
    assert_eq!(csv.lines().count(), 4, "{csv}");
}
