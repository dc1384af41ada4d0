//! Unix manners of the command line: a closed standard output ends the program quietly (status
//! 141), negative numbers reach the range checks, output paths are checked before any
//! computation and written all or none, each geometry's help states its own scales, and numbers
//! in messages read as people write them.

use std::fs;
use std::io::Read;
use std::process::{Command, Stdio};

mod common;
use common::{fails_with, ok, run, TempDir};

const BIN: &str = env!("CARGO_BIN_EXE_elastocap");

const CYLINDER: &[&str] = &[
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
];

fn with<'a>(head: &[&'a str], tail: &[&'a str]) -> Vec<&'a str> {
    head.iter().chain(tail).copied().collect()
}

/// Runs `args` with standard output a stream whose other end is closed before the program
/// starts (a socket pair with one end dropped: unlike a pipe closed after the spawn, there is no
/// race with the program's first write), so every write meets a broken pipe. Returns the exit
/// code and standard error.
fn closed_stdout(args: &[&str]) -> (Option<i32>, String) {
    let (ours, theirs) = std::os::unix::net::UnixStream::pair().expect("socket pair");
    drop(ours);
    let mut child = Command::new(BIN)
        .args(args)
        .stdout(Stdio::from(std::os::fd::OwnedFd::from(theirs)))
        .stderr(Stdio::piped())
        .spawn()
        .expect("run elastocap");
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let status = child.wait().unwrap();
    (status.code(), err)
}

fn pipe_commands() -> Vec<Vec<&'static str>> {
    vec![
        vec!["similarity"],
        vec!["similarity", "--json"],
        vec!["cylinder", "-S", "0.1", "-F", "0", "--json"],
        vec!["cylinder", "-S", "0.1", "-F", "0"],
        with(&["contact"], &with(CYLINDER, &["--load", "1e-3", "--json"])),
        with(&["contact"], &with(CYLINDER, &["--load", "1e-3"])),
        vec![
            "sweep",
            "cylinder",
            "-A",
            "1",
            "--tension-min",
            "0.01",
            "--tension-max",
            "1",
            "--points",
            "3",
        ],
        vec!["collapse", "-S", "0.01", "--points", "5"],
    ]
}

#[test]
fn closed_stdout_ends_quietly_with_141() {
    for args in pipe_commands() {
        let (code, err) = closed_stdout(&args);
        assert_eq!(err, "", "{args:?}: stderr");
        assert_eq!(code, Some(141), "{args:?}");
    }
}

#[test]
fn head_one_prints_one_line_and_nothing_on_stderr() {
    for args in pipe_commands() {
        let line = format!("'{BIN}' {} | head -1", args.join(" "));
        let out = Command::new("sh").args(["-c", &line]).output().expect("sh");
        assert!(out.status.success(), "{line}");
        assert_eq!(String::from_utf8_lossy(&out.stderr), "", "{line}");
        assert_eq!(
            out.stdout.iter().filter(|&&b| b == b'\n').count(),
            1,
            "{line}"
        );
    }
}

#[test]
fn negative_values_reach_the_range_checks() {
    fails_with(
        &["cylinder", "-S", "0.1", "-F", "0", "--step", "-0.3"],
        "'--step <H>': must be finite and in [0.05, 0.6]",
    );
    fails_with(
        &[
            "sweep",
            "sphere",
            "-F",
            "0",
            "--tension-min",
            "0.1",
            "--tension-max",
            "1",
            "--points",
            "2",
            "--threads",
            "-2",
        ],
        "--threads",
    );
    fails_with(
        &with(
            &["contact"],
            &with(CYLINDER, &["--load", "0", "--step", "-0.3"]),
        ),
        "'--step <H>': must be finite and in [0.05, 0.6]",
    );
    fails_with(
        &with(&["curve"], &with(CYLINDER, &["--points", "-3"])),
        "--points",
    );
    fails_with(
        &["pulloff-sweep", "--geometry", "sphere", "--points", "-1"],
        "--points",
    );
    fails_with(
        &["pulloff-sweep", "--geometry", "sphere", "--step", "-0.3"],
        "[0.05, 0.6]",
    );
    fails_with(
        &[
            "fit",
            "data.csv",
            "--geometry",
            "sphere",
            "--radius",
            "1e-3",
            "--step",
            "-0.3",
        ],
        "'--step <H>': must be finite and in [0.05, 0.6]",
    );
}

#[test]
fn numbers_in_messages_read_as_people_write_them() {
    fails_with(
        &["cylinder", "-S", "0.1", "-F", "0", "--step", "0.7"],
        "must be finite and in [0.05, 0.6]",
    );
    fails_with(
        &["cylinder", "-S", "2e6", "-F", "0"],
        "must be finite and in [1e-6, 1e6]",
    );
    fails_with(
        &["cylinder", "-S", "1", "-A", "-1"],
        "must be finite and in [0, 1e9]",
    );
    fails_with(
        &["collapse", "-S", "0.1", "--zeta-min", "-1"],
        "must be finite and in [0, 1e300]",
    );
    let radius = with(&["contact"], CYLINDER)
        .into_iter()
        .map(|a| if a == "1e-3" { "-1e-300" } else { a })
        .chain(["--load", "0"])
        .collect::<Vec<_>>();
    fails_with(&radius, "-1e-300: must be finite and > 0");
    fails_with(
        &[
            "sweep",
            "cylinder",
            "-A",
            "1",
            "--tension-min",
            "1e-5",
            "--tension-max",
            "1e-6",
            "--points",
            "2",
        ],
        "invalid --tension-min 1e-5 > --tension-max 1e-6",
    );
}

#[test]
fn figures_out_must_be_a_directory() {
    let dir = TempDir::new("figures-file");
    fs::write(dir.path("file"), "x").unwrap();
    fails_with(&["figures", "--out", &dir.arg("file")], "invalid --out");
    fails_with(
        &["figures", "--out", &dir.arg("file")],
        "must be a directory",
    );
    assert_eq!(fs::read_to_string(dir.path("file")).unwrap(), "x");
}

#[test]
fn outputs_are_checked_before_the_work() {
    let dir = TempDir::new("plan");
    let csv = dir.arg("c.csv");
    // an unwritable plot: nothing computed, nothing written
    let out = run(&with(
        &["curve"],
        &with(CYLINDER, &["--out", &csv, "--plot", "/proc/p.svg"]),
    ));
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("invalid --plot /proc/p.svg"), "{err}");
    assert!(!err.contains("note: wrote"), "{err}");
    assert!(!dir.path("c.csv").exists());
    assert_eq!(
        fs::read_dir(&dir.0).unwrap().count(),
        0,
        "no temporary files"
    );
    // an unwritable --out
    let out = run(&with(
        &["curve"],
        &with(CYLINDER, &["--out", "/proc/x.csv"]),
    ));
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("invalid --out /proc/x.csv"), "{err}");
    assert!(!err.contains("note: wrote"), "{err}");
    assert!(out.stdout.is_empty());
    // a missing directory, a directory as the file
    fails_with(
        &with(
            &["curve"],
            &with(CYLINDER, &["--out", &dir.arg("missing/c.csv")]),
        ),
        "does not exist",
    );
    fails_with(
        &["cylinder", "-S", "1", "-F", "0", "--profile", &dir.arg("")],
        "invalid --profile",
    );
    fails_with(
        &["collapse", "-S", "0.1", "--out", "/proc/c.csv"],
        "invalid --out /proc/c.csv",
    );
}

#[test]
fn existing_files_need_force_for_every_flag() {
    let dir = TempDir::new("exists");
    let taken = dir.arg("taken.csv");
    let taken_svg = dir.arg("taken.svg");
    fs::write(&taken, "keep").unwrap();
    fs::write(&taken_svg, "keep").unwrap();
    fs::write(
        dir.path("data.csv"),
        "contact_size,load\n1e-5,1\n2e-5,2\n3e-5,3\n4e-5,4\n",
    )
    .unwrap();
    let data = dir.arg("data.csv");
    let free = dir.arg("free.csv");
    let fit = ["fit", &data, "--geometry", "cylinder", "--radius", "1e-3"];
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            with(&["curve"], &with(CYLINDER, &["--out", &taken])),
            "--out",
        ),
        (
            with(
                &["curve"],
                &with(CYLINDER, &["--out", &free, "--plot", &taken_svg]),
            ),
            "--plot",
        ),
        (
            vec!["cylinder", "-S", "1", "-F", "0", "--profile", &taken],
            "--profile",
        ),
        (
            vec![
                "sweep",
                "cylinder",
                "-A",
                "1",
                "--tension-min",
                "0.1",
                "--tension-max",
                "1",
                "--points",
                "2",
                "--out",
                &taken,
            ],
            "--out",
        ),
        (vec!["collapse", "-S", "0.1", "--out", &taken], "--out"),
        (
            vec!["pulloff-sweep", "--geometry", "sphere", "--out", &taken],
            "--out",
        ),
        (
            vec![
                "pulloff-sweep",
                "--geometry",
                "sphere",
                "--plot",
                &taken_svg,
            ],
            "--plot",
        ),
        (with(&fit, &["--out", &taken]), "--out"),
        (
            with(&fit, &["--out", &free, "--curve-out", &taken]),
            "--curve-out",
        ),
        (with(&fit, &["--plot", &taken_svg]), "--plot"),
    ];
    for (args, flag) in cases {
        let out = run(&args);
        assert!(!out.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(&format!("invalid {flag} ")) && err.contains("file exists (pass --force"),
            "{args:?}: {err}"
        );
        assert!(
            !dir.path("free.csv").exists(),
            "{args:?} wrote another output"
        );
    }
    assert_eq!(fs::read_to_string(&taken).unwrap(), "keep");
    assert_eq!(fs::read_to_string(&taken_svg).unwrap(), "keep");
    // with --force all are replaced together
    ok(&with(
        &["curve"],
        &with(
            CYLINDER,
            &[
                "--points", "10", "--out", &taken, "--plot", &taken_svg, "--force",
            ],
        ),
    ));
    assert!(fs::read_to_string(&taken)
        .unwrap()
        .starts_with("contact_size,"));
    assert!(fs::read_to_string(&taken_svg).unwrap().starts_with("<svg"));
    assert!(dir.path("taken.png").exists());
}

/// `--out -` is standard output, as leaving the flag out is, for every flag whose default is
/// standard output; every other output flag refuses `-` (its report owns standard output), and
/// no file named `-` is ever written.
#[test]
fn a_dash_is_standard_output_or_refused() {
    let dir = TempDir::new("dash");
    let in_dir = |args: &[&str]| {
        Command::new(BIN)
            .args(args)
            .current_dir(&dir.0)
            .output()
            .expect("run elastocap")
    };
    let sweep = [
        "sweep",
        "cylinder",
        "--tension-min",
        "0.1",
        "--tension-max",
        "1",
        "--adhesion",
        "1",
        "--points",
        "3",
    ];
    let collapse = ["collapse", "-S", "0.1"];
    let curve = with(&["curve"], &with(CYLINDER, &["--points", "10"]));
    for head in [&sweep[..], &collapse[..], &curve[..]] {
        let plain = in_dir(head);
        let dash = in_dir(&with(head, &["--out", "-"]));
        assert!(plain.status.success() && dash.status.success(), "{head:?}");
        assert!(!plain.stdout.is_empty(), "{head:?}");
        assert_eq!(
            plain.stdout, dash.stdout,
            "{head:?}: --out - is not standard output"
        );
    }
    let refused = [
        (
            vec!["collapse", "-S", "0.1", "--json", "--out", "-"],
            "invalid --out -: standard output carries the JSON report",
        ),
        (
            vec!["cylinder", "-S", "1", "-A", "1", "--profile", "-"],
            "invalid --profile -: this output is not written to standard output",
        ),
    ];
    for (args, needle) in refused {
        let out = in_dir(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && err.contains(needle),
            "{args:?}: {err}"
        );
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    }
    assert!(!dir.path("-").exists(), "a file named '-' was written");
}

#[test]
fn each_geometry_states_its_own_scales() {
    let help = |args: &[&str]| String::from_utf8(ok(args).stdout).unwrap();
    for args in [&["sphere", "--help"][..], &["sweep", "sphere", "--help"]] {
        let h = help(args);
        assert!(h.contains("F = 3fR/(16μℓ³)"), "{args:?}: {h}");
        assert!(!h.contains("πμℓ²"), "{args:?}: {h}");
        assert!(h.contains("contact radius"), "{args:?}");
        assert!(h.contains("units of the Hertz load"), "{args:?}");
    }
    for args in [
        &["cylinder", "--help"][..],
        &["sweep", "cylinder", "--help"],
    ] {
        let h = help(args);
        assert!(h.contains("F = fR/(πμℓ²)"), "{args:?}: {h}");
        assert!(!h.contains("16μℓ³"), "{args:?}: {h}");
        assert!(h.contains("contact half-width"), "{args:?}");
        assert!(h.contains("Dimensionless load"), "{args:?}");
    }
    let h = help(&["contact", "--help"]);
    assert!(
        h.contains("newtons (N) for the sphere, N/m for the cylinder"),
        "{h}"
    );
    assert!(h.contains("not the dimensionless F"), "{h}");
}
