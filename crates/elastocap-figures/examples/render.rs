//! Renders the figures into a directory (default `figures/`), overwriting: a development aid
//! (the CLI's `elastocap figures` calls the same `write_all`). With `--section FILE` it also
//! writes the README's gallery section (`docs/gallery-section.md`).
//!
//!     cargo run --release -p elastocap-figures --example render -- figures --section docs/gallery-section.md
fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = args
        .first()
        .filter(|a| !a.starts_with("--"))
        .cloned()
        .unwrap_or_else(|| "figures".into());
    let start = std::time::Instant::now();
    let written = elastocap_figures::write_all(std::path::Path::new(&dir), true)?;
    eprintln!(
        "{} files in {dir} in {:.2} s",
        written.len(),
        start.elapsed().as_secs_f64()
    );
    if let Some(i) = args.iter().position(|a| a == "--section") {
        let path = args
            .get(i + 1)
            .ok_or_else(|| anyhow::anyhow!("--section needs a file"))?;
        let figures = elastocap_figures::figures()?;
        std::fs::write(path, elastocap_figures::gallery_section(&figures))?;
        eprintln!("wrote {path}");
    }
    Ok(())
}
