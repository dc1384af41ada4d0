//! Regenerates the committed tables of the sphere's contact remainders and of its contact
//! stresses at the nodes of the default tanh–sinh rule,
//! `crates/elastocap/src/model/sphere_remainder_data.rs`
//! (`elastocap::model::sphere::remainder_table_panels`):
//!
//! ```text
//! cargo run --release -p elastocap --example sphere_remainder_table
//! ```
//!
//! The solver reads this table, so regenerate it before the universal tables
//! (`--example universal_tables`), which are computed by the solver.

use elastocap::model::sphere::{remainder_table_panels, render_tables, Sphere};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let panels = remainder_table_panels();
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/src/model/sphere_remainder_data.rs"
    );
    let tmp = format!("{path}.tmp");
    let rule = elastocap::problem::contact_rule_stresses_of(&Sphere);
    std::fs::write(&tmp, render_tables(&panels, &rule))?;
    std::fs::rename(&tmp, path)?;
    eprintln!("wrote {path} ({} panels)", panels.len());
    Ok(())
}
