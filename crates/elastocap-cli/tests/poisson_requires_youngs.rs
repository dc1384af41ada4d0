//! `--poisson` belongs to `--youngs-modulus`: with `--shear-modulus` it is an error, not ignored.

use std::process::Command;

#[test]
fn poisson_with_shear_modulus_is_refused() {
    let out = Command::new(env!("CARGO_BIN_EXE_elastocap"))
        .args([
            "contact",
            "--geometry",
            "sphere",
            "--radius",
            "1e-3",
            "--shear-modulus",
            "1e3",
            "--poisson",
            "0.3",
            "--surface-tension",
            "0.03",
            "--work-of-adhesion",
            "0.001",
            "--load",
            "0",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(stderr.contains("--poisson") && stderr.contains("--youngs-modulus"));
    assert!(out.stdout.is_empty());
}
