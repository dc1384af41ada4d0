//! Writes the JSON Schemas of the result structs to `docs/schema/` (run from the repository
//! root: `cargo run -p elastocap --example write_schemas`); `tests/schema.rs` checks that the
//! published files are up to date.

fn main() -> std::io::Result<()> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/schema");
    std::fs::create_dir_all(&dir)?;
    for (name, schema) in elastocap::report::schemas() {
        let path = dir.join(format!("{name}.json"));
        std::fs::write(&path, schema + "\n")?;
        println!("{}", path.display());
    }
    Ok(())
}
