//! `curve` and `force-curve --threads N`: the same bytes on standard output and in every output
//! file for any N; a bad N is refused naming the flag and its range; without a terminal nothing
//! reaches standard error (no progress bar), whatever the thread count.

mod common;
use common::{fails_with, ok, TempDir};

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

fn with<'a>(base: &[&'a str], extra: &[&'a str]) -> Vec<&'a str> {
    base.iter().chain(extra).copied().collect()
}

/// Runs `args --threads t` (no `--threads` for `None`) and returns standard output; asserts an
/// empty standard error (the tests run without a terminal: no bar, no spinner).
fn stdout_with_threads(args: &[&str], threads: Option<&str>) -> Vec<u8> {
    let mut a = args.to_vec();
    if let Some(t) = threads {
        a.extend(["--threads", t]);
    }
    let out = ok(&a);
    assert!(
        out.stderr.is_empty(),
        "{a:?}: stderr not empty: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

#[test]
fn curve_is_the_same_for_any_thread_count() {
    let args = with(&["curve"], &with(SPHERE, &["--points", "9"]));
    let one = stdout_with_threads(&args, Some("1"));
    // the pull-off points are added to the 9 sizes: 9 + 2 rows and the header
    assert!(String::from_utf8_lossy(&one).lines().count() >= 10);
    assert_eq!(one, stdout_with_threads(&args, None), "default threads");
    assert_eq!(one, stdout_with_threads(&args, Some("3")), "--threads 3");
    // more threads than points
    assert_eq!(one, stdout_with_threads(&args, Some("64")), "--threads 64");
}

#[test]
fn curve_out_file_is_the_same_for_any_thread_count() {
    let dir = TempDir::new("threads-curve");
    let file = |t: &str| {
        let path = dir.arg(&format!("curve-{t}.csv"));
        let args = with(
            &["curve"],
            &with(SPHERE, &["--points", "7", "--out", &path, "--threads", t]),
        );
        let out = ok(&args);
        assert!(out.stdout.is_empty());
        // only the note naming the file
        let err = String::from_utf8_lossy(&out.stderr).to_string();
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.starts_with("note: wrote"), "{err}");
        std::fs::read(path).unwrap()
    };
    let one = file("1");
    assert!(!one.is_empty());
    assert_eq!(one, file("3"));
}

#[test]
fn force_curve_csv_json_and_files_are_the_same_for_any_thread_count() {
    let base = with(
        &["force-curve"],
        &with(
            SPHERE,
            &[
                "--indentation-min",
                "-1.8e-6",
                "--indentation-max",
                "2e-5",
                "--points",
                "9",
            ],
        ),
    );
    let run_with = |extra: &[&str], threads: &str| {
        let a = with(&with(&base, extra), &["--threads", threads]);
        let out = ok(&a);
        (out.stdout, out.stderr)
    };
    // the CSV on standard output (the notes, if any, the same too)
    let (csv1, err1) = run_with(&[], "1");
    // -1.8e-6 on two branches, and the marked points
    assert!(String::from_utf8_lossy(&csv1).lines().count() >= 12);
    assert_eq!((csv1.clone(), err1.clone()), run_with(&[], "3"));
    let (csv_default, err_default) = {
        let out = ok(&base);
        (out.stdout, out.stderr)
    };
    assert_eq!((csv_default, err_default), (csv1, err1.clone()));
    // the JSON, and the CSV file written beside it
    let dir = TempDir::new("threads-force-curve");
    let (p1, p3) = (dir.arg("fc-1.csv"), dir.arg("fc-3.csv"));
    let (json1, e1) = run_with(&["--json", "--out", &p1], "1");
    let (json3, e3) = run_with(&["--json", "--out", &p3], "3");
    assert!(json1.starts_with(b"{"));
    // the JSON names its CSV file: the same but for the file's name
    let json3 = String::from_utf8(json3)
        .unwrap()
        .replace("fc-3.csv", "fc-1.csv");
    assert_eq!(String::from_utf8(json1).unwrap(), json3);
    assert_eq!(
        String::from_utf8(e1).unwrap(),
        String::from_utf8(e3)
            .unwrap()
            .replace("fc-3.csv", "fc-1.csv")
    );
    let file1 = std::fs::read(&p1).unwrap();
    assert!(!file1.is_empty());
    assert_eq!(file1, std::fs::read(&p3).unwrap());
    // no bar on a pipe: standard error holds notes only, never a bar's control characters
    assert!(!err1.contains(&b'\r') && !err1.contains(&0x1b));
}

#[test]
fn bad_thread_counts_name_the_flag_and_its_range() {
    let curve = with(&["curve"], &with(SPHERE, &["--points", "3"]));
    let force = with(
        &["force-curve"],
        &with(
            SPHERE,
            &[
                "--indentation-min",
                "0",
                "--indentation-max",
                "1e-5",
                "--points",
                "3",
            ],
        ),
    );
    for base in [&curve, &force] {
        for bad in ["0", "257", "-2", "two", "1.5"] {
            fails_with(&with(base, &["--threads", bad]), "--threads");
        }
        fails_with(&with(base, &["--threads", "0"]), "1..=256");
        fails_with(&with(base, &["--threads", "257"]), "1..=256");
    }
}

/// `contact` and `pulloff` show a spinner only on a terminal: on a pipe standard error stays
/// empty (and standard output is the command's alone).
#[test]
fn spinners_are_silent_without_a_terminal() {
    for args in [
        with(&["contact"], &with(SPHERE, &["--load", "0", "--json"])),
        with(&["pulloff"], &with(SPHERE, &["--json"])),
    ] {
        let out = stdout_with_threads(&args, None);
        assert!(out.starts_with(b"{"), "{args:?}");
        assert!(!out.contains(&b'\r') && !out.contains(&0x1b), "{args:?}");
    }
}
