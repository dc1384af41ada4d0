//! SVG → PNG with resvg, using only the embedded DejaVu Sans (no system fonts are loaded).

use anyhow::{anyhow, Context, Result};
use resvg::{tiny_skia, usvg};
use std::sync::{Arc, OnceLock};

/// The font database: DejaVu Sans regular, oblique, bold and bold oblique from the `dejavu`
/// crate, with DejaVu Sans as the default for every generic family.
fn fontdb() -> Arc<usvg::fontdb::Database> {
    static DB: OnceLock<Arc<usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = usvg::fontdb::Database::new();
        for data in [
            dejavu::sans::regular(),
            dejavu::sans::oblique(),
            dejavu::sans::bold(),
            dejavu::sans::bold_oblique(),
        ] {
            db.load_font_data(data.to_vec());
        }
        db.set_sans_serif_family(crate::text::FAMILY);
        db.set_serif_family(crate::text::FAMILY);
        db.set_monospace_family(crate::text::FAMILY);
        db.set_cursive_family(crate::text::FAMILY);
        db.set_fantasy_family(crate::text::FAMILY);
        Arc::new(db)
    })
    .clone()
}

/// Number of font faces available to the PNG renderer (for tests).
pub fn font_faces() -> usize {
    fontdb().len()
}

/// Renders an SVG document to a PNG `width` pixels wide (height in proportion), on white.
pub fn svg_to_png(svg: &str, width: u32) -> Result<Vec<u8>> {
    let options = usvg::Options {
        font_family: crate::text::FAMILY.to_string(),
        fontdb: fontdb(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).context("parsing the SVG")?;
    let size = tree.size();
    let scale = width as f32 / size.width();
    let height = (size.height() * scale).round() as u32;
    let mut pixmap = tiny_skia::Pixmap::new(width, height)
        .ok_or_else(|| anyhow!("cannot allocate a {width}×{height} image"))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    pixmap.encode_png().context("encoding the PNG")
}

/// Whether every `<text>` of the SVG found a font (resvg turns text into paths; a text that
/// found no glyphs would produce none). Returns the number of text nodes rendered as paths.
pub fn rendered_text_nodes(svg: &str) -> Result<usize> {
    let options = usvg::Options {
        font_family: crate::text::FAMILY.to_string(),
        fontdb: fontdb(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).context("parsing the SVG")?;
    fn count(group: &usvg::Group) -> usize {
        group
            .children()
            .iter()
            .map(|node| match node {
                usvg::Node::Group(g) => count(g),
                usvg::Node::Text(t) => usize::from(!t.flattened().children().is_empty()),
                _ => 0,
            })
            .sum()
    }
    Ok(count(tree.root()))
}
