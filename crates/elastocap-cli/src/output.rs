//! Writing results: atomic files that never clobber without `--force`, CSV and JSON.

use anyhow::{bail, Context, Result};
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
