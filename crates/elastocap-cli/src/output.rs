//! Writing results: atomic files that never clobber without `--force`, CSV and JSON.

use anyhow::{bail, Context, Result};
use elastocap_figures::plot::Chart;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Writes `contents` to `path` atomically (a temporary file in the same directory, then
/// rename). Refuses to replace an existing file unless `force`.
pub fn write_atomic(path: &Path, flag: &str, force: bool, contents: &[u8]) -> Result<()> {
    if path.as_os_str().is_empty() {
        bail!("invalid {flag}: the path is empty");
    }
    if path.is_dir() {
        bail!("invalid {flag} {}: is a directory", path.display());
    }
    if path.exists() && !force {
        bail!(
            "invalid {flag} {}: file exists (pass --force to overwrite)",
            path.display()
        );
    }
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let result = (|| -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(e).with_context(|| format!("invalid {flag} {}: cannot write", path.display()));
    }
    Ok(())
}

/// Formats a float for CSV/JSON-like text: shortest round-trip representation.
pub fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v:e}")
    } else if v.is_nan() {
        "nan".into()
    } else if v > 0.0 {
        "inf".into()
    } else {
        "-inf".into()
    }
}

/// A CSV document from a header and rows of numbers (or text cells).
pub fn csv_document(header: &[&str], rows: &[Vec<String>]) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(header)?;
    for r in rows {
        w.write_record(r)?;
    }
    Ok(w.into_inner()?)
}

// ---------------------------------------------------------------------------------------------
// Plots (`--plot FILE.svg`): drawn with the public chart API of elastocap-figures.

/// The files of `--plot FILE.svg`: `FILE.svg` and `FILE.png` beside it.
pub struct PlotTarget {
    pub svg: PathBuf,
    pub png: PathBuf,
    force: bool,
}

impl PlotTarget {
    /// Checks the name (an `.svg` file), that neither file exists (unless `force`) and that
    /// neither is another output of the command; `None` without `--plot`.
    pub fn new(
        path: Option<&Path>,
        force: bool,
        others: &[&Option<PathBuf>],
    ) -> Result<Option<Self>> {
        let Some(svg) = path else {
            return Ok(None);
        };
        let is_svg = svg
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("svg"));
        if !is_svg || svg.file_stem().is_none_or(|s| s.is_empty()) {
            bail!(
                "invalid --plot {}: must name an .svg file (the PNG is written beside it)",
                svg.display()
            );
        }
        let png = svg.with_extension("png");
        for p in [svg, png.as_path()] {
            if others.iter().any(|o| o.as_deref() == Some(p)) {
                bail!(
                    "invalid --plot {}: the same file as another output of the command",
                    p.display()
                );
            }
            if p.is_dir() {
                bail!("invalid --plot {}: is a directory", p.display());
            }
            if p.exists() && !force {
                bail!(
                    "invalid --plot {}: file exists (pass --force to overwrite)",
                    p.display()
                );
            }
        }
        Ok(Some(PlotTarget {
            svg: svg.to_path_buf(),
            png,
            force,
        }))
    }

    /// Draws the chart and writes the SVG and the PNG (each atomically).
    pub fn write(&self, chart: &Chart) -> Result<()> {
        let (svg, png) = chart
            .svg_and_png()
            .context("invalid --plot: drawing failed")?;
        write_atomic(&self.svg, "--plot", self.force, svg.as_bytes())?;
        write_atomic(&self.png, "--plot", self.force, &png)?;
        eprintln!(
            "note: wrote the plot to {} and {}",
            self.svg.display(),
            self.png.display()
        );
        Ok(())
    }
}
