//! The arguments of the scans by hand (`layer_scan`, `profile_scan`): `cylinder|sphere T1,T2,...`.

use elastocap::Indenter;

/// The geometry and the thickness numbers given, or the usage line and exit code 2.
pub fn indenter_and_thicknesses(example: &str) -> (Indenter, Vec<f64>) {
    let args: Vec<String> = std::env::args().collect();
    let usage = || -> ! {
        eprintln!("usage: {example} cylinder|sphere T1,T2,...");
        std::process::exit(2)
    };
    let indenter = match args.get(1).map(String::as_str) {
        Some("cylinder") => Indenter::Cylinder,
        Some("sphere") => Indenter::Sphere,
        _ => usage(),
    };
    match args.get(2).map(|a| a.split(',').map(str::parse).collect()) {
        Some(Ok(thicknesses)) => (indenter, thicknesses),
        _ => usage(),
    }
}
