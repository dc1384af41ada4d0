//! Files: CSV, the gallery pages, atomic writes without clobbering.

use crate::{figures, Figure, PNG_WIDTH};
use anyhow::{bail, Context, Result};
use std::fmt::Write as _;
use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The files [`write_all`] writes into its directory, in order.
pub const FILE_NAMES: [&str; 20] = [
    "fig1.svg",
    "fig1.png",
    "fig1.csv",
    "fig2.svg",
    "fig2.png",
    "fig2.csv",
    "fig3.svg",
    "fig3.png",
    "fig3.csv",
    "fig4.svg",
    "fig4.png",
    "fig4.csv",
    "fig5.svg",
    "fig5.png",
    "fig5.csv",
    "fig6.svg",
    "fig6.png",
    "fig6.csv",
    "index.html",
    "README.md",
];

/// Computes, draws and writes all six figures into `dir` (created if missing): for each
/// `figN.svg`, `figN.png`, `figN.csv`, then the gallery `index.html` and `README.md`
/// ([`FILE_NAMES`]). Returns the paths written, in that order.
///
/// Every file is written to a temporary file in `dir` and renamed into place, so a reader never
/// sees a partial file. Unless `force` is set, nothing is written if any of the files already
/// exists (the error names them).
///
/// # Errors
/// Existing files without `force`, an unwritable directory, or a failure of the numerics
/// (which does not happen for the fixed parameters of the figures).
pub fn write_all(dir: &Path, force: bool) -> Result<Vec<PathBuf>> {
    let targets: Vec<PathBuf> = FILE_NAMES.iter().map(|n| dir.join(n)).collect();
    if !force {
        let existing: Vec<String> = targets
            .iter()
            .filter(|p| p.exists())
            .map(|p| p.display().to_string())
            .collect();
        if !existing.is_empty() {
            bail!(
                "refusing to overwrite existing files (use --force): {}",
                existing.join(", ")
            );
        }
    }
    let figures = figures()?;
    fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut written = Vec::new();
    for figure in &figures {
        let png = figure.png()?;
        for (ext, bytes) in [
            ("svg", figure.svg.as_bytes()),
            ("png", png.as_slice()),
            ("csv", figure.csv().as_bytes()),
        ] {
            let path = dir.join(format!("{}.{ext}", figure.name));
            write_atomic(&path, bytes)?;
            written.push(path);
        }
    }
    for (name, text) in [
        ("index.html", gallery_html(&figures)),
        ("README.md", gallery_markdown(&figures, "")),
    ] {
        let path = dir.join(name);
        write_atomic(&path, text.as_bytes())?;
        written.push(path);
    }
    Ok(written)
}

/// Writes `bytes` to a temporary file next to `path`, syncs it and renames it onto `path`.
fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = path.parent().unwrap_or_else(|| Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
    let result = (|| -> Result<()> {
        let mut file =
            fs::File::create(&tmp).with_context(|| format!("creating {}", tmp.display()))?;
        file.write_all(bytes)
            .with_context(|| format!("writing {}", tmp.display()))?;
        file.sync_all()
            .with_context(|| format!("syncing {}", tmp.display()))?;
        fs::rename(&tmp, path).with_context(|| format!("renaming onto {}", path.display()))
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// Quotes a CSV field when needed (RFC 4180).
fn field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The CSV of a figure: a header and one row per plotted point.
pub(crate) fn csv(figure: &Figure) -> String {
    let mut out = String::from("figure,panel,series,x_name,x,y_name,y\n");
    for s in &figure.series {
        let prefix = format!(
            "{},{},{},{}",
            figure.name,
            field(&s.panel),
            field(&s.name),
            field(&s.x_name)
        );
        let y_name = field(&s.y_name);
        for &(x, y) in &s.points {
            let _ = writeln!(out, "{prefix},{x:e},{y_name},{y:e}");
        }
    }
    out
}

fn escape_html(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Captions use a minimal inline markup (`*x*` italics, `x^{n}`, `x_{n}`, backticks for
/// code): as HTML.
fn caption_html(caption: &str) -> String {
    let md = caption_markdown(&escape_html(caption));
    let mut out = String::new();
    let (mut italic, mut code) = (false, false);
    for c in md.chars() {
        match c {
            '*' if !code => {
                out.push_str(if italic { "</i>" } else { "<i>" });
                italic = !italic;
            }
            '`' => {
                out.push_str(if code { "</code>" } else { "<code>" });
                code = !code;
            }
            _ => out.push(c),
        }
    }
    out
}

/// Caption as GitHub Markdown (scripts as `<sup>`/`<sub>`, which GitHub renders).
fn caption_markdown(caption: &str) -> String {
    let mut out = String::new();
    let mut chars = caption.chars().peekable();
    let mut stack = Vec::new();
    while let Some(c) = chars.next() {
        match c {
            '^' | '_' if chars.peek() == Some(&'{') => {
                chars.next();
                let tag = if c == '^' { "sup" } else { "sub" };
                out.push_str(&format!("<{tag}>"));
                stack.push(tag);
            }
            '}' if !stack.is_empty() => {
                let tag = stack.pop().unwrap_or("sup");
                out.push_str(&format!("</{tag}>"));
            }
            _ => out.push(c),
        }
    }
    out
}

/// The HTML gallery: the six SVGs with their captions.
pub(crate) fn gallery_html(figures: &[Figure]) -> String {
    let mut out = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>elastocap — figures</title>\n<style>\n\
         body { font-family: 'DejaVu Sans', sans-serif; max-width: 60em; margin: 2em auto; \
         padding: 0 1em; color: #111; line-height: 1.45; }\n\
         figure { margin: 2.5em 0; } img { width: 100%; height: auto; border: 1px solid #ddd; }\n\
         figcaption { margin-top: 0.6em; font-size: 0.95em; }\n</style>\n</head>\n<body>\n\
         <h1>elastocap — the figures of the paper, and one on elastic layers</h1>\n\
         <p>Recomputed by <code>elastocap figures</code> from the local contact equation \
         (Karpitschka, van Wijngaarden &amp; Snoeijer, <i>Surface tension regularizes the crack \
         singularity of adhesive contacts</i>). SVG masters; PNG renderings and the plotted \
         data (CSV) next to them.</p>\n",
    );
    for f in figures {
        let _ = write!(
            out,
            "<figure id=\"{name}\">\n<a href=\"{name}.svg\"><img src=\"{name}.svg\" \
             alt=\"{title}\"></a>\n<figcaption><b>Fig. {n}. {title}.</b> {caption} \
             [<a href=\"{name}.svg\">SVG</a> · <a href=\"{name}.png\">PNG</a> · \
             <a href=\"{name}.csv\">data</a>]</figcaption>\n</figure>\n",
            name = f.name,
            n = &f.name[3..],
            title = escape_html(f.title),
            caption = caption_html(&f.caption),
        );
    }
    out.push_str("</body>\n</html>\n");
    out
}

/// The Markdown gallery; image paths are prefixed with `prefix` (e.g. `"figures/"` for a page
/// one directory up).
pub(crate) fn gallery_markdown(figures: &[Figure], prefix: &str) -> String {
    let mut out = String::from(
        "# Figures\n\nThe five figures of the paper, recomputed by `elastocap figures`, and a \
         sixth beyond it, contact and pull-off on an elastic layer (SVG masters, PNG renderings, plotted \
         data as CSV).\n\n",
    );
    out.push_str(&gallery_body(figures, prefix, "##"));
    out
}

/// The figure entries of a Markdown gallery, with headings of level `heading`.
pub(crate) fn gallery_body(figures: &[Figure], prefix: &str, heading: &str) -> String {
    let mut out = String::new();
    for f in figures {
        let _ = write!(
            out,
            "{heading} Fig. {n}. {title}\n\n![Fig. {n}: {title}]({prefix}{name}.png)\n\n{caption}\n\n\
             [SVG]({prefix}{name}.svg) · [PNG]({prefix}{name}.png) · [data]({prefix}{name}.csv)\n\n",
            n = &f.name[3..],
            name = f.name,
            title = f.title,
            caption = caption_markdown(&f.caption),
        );
    }
    out
}

/// The gallery section for the project's README (figures in `figures/` of the repository).
pub fn gallery_section(figures: &[Figure]) -> String {
    let mut out = String::from(
        "## Gallery\n\nThe five figures of the paper, recomputed from the numerics by \
         `elastocap figures` (default output directory `figures/`; `--force` overwrites), and a \
         sixth beyond the paper: contact and pull-off on an elastic layer (`docs/layers.md`). Each comes \
         as an SVG master, a PNG rendering (",
    );
    let _ = write!(
        out,
        "{PNG_WIDTH} px wide, rendered by resvg with an embedded DejaVu Sans) and a CSV of every \
         plotted series (`figure,panel,series,x_name,x,y_name,y`).\n\n"
    );
    out.push_str(&gallery_body(figures, "figures/", "###"));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn captions() {
        assert_eq!(
            caption_html("*S* = 10^{−4}, *H*_{0}′ <x> `a::b`"),
            "<i>S</i> = 10<sup>−4</sup>, <i>H</i><sub>0</sub>′ &lt;x&gt; <code>a::b</code>"
        );
        assert_eq!(caption_markdown("10^{−4}"), "10<sup>−4</sup>");
        assert_eq!(field("a,b"), "\"a,b\"");
    }
}
