//! Regenerates the committed tables of the universal functions of the half-space,
//! `crates/elastocap/src/universal/data.rs` (module docs of `elastocap::universal`):
//!
//! ```text
//! cargo run --release -p elastocap --example universal_tables
//! ```
//!
//! It prints, per indenter, the largest interpolation bound relative to the function's scale.

use elastocap::universal::{generate, render};
use elastocap::Indenter;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let cylinder = generate(Indenter::Cylinder)?;
    let sphere = generate(Indenter::Sphere)?;
    for (name, panels) in [("cylinder", &cylinder), ("sphere", &sphere)] {
        for p in panels.iter() {
            let rel: Vec<String> = (0..8)
                .map(|j| {
                    let scale = p.series[j].iter().map(|c| c.abs()).fold(0.0, f64::max);
                    format!("{:.1e}", p.interpolation[j] / scale)
                })
                .collect();
            eprintln!(
                "{name} ln S in [{:.2}, {:.2}]: relative I = {}",
                p.lo,
                p.hi,
                rel.join(" ")
            );
        }
    }
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/src/universal/data.rs");
    let tmp = format!("{path}.tmp");
    std::fs::write(&tmp, render(&cylinder, &sphere))?;
    std::fs::rename(&tmp, path)?;
    eprintln!("wrote {path}");
    Ok(())
}
