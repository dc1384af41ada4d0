//! Rich text for labels: a small markup for italics, superscripts and subscripts, turned into
//! SVG `<tspan>`s after plotters has written the document, and measured with the embedded font.
//!
//! Markup: `$…$` toggles italics (the mathematical symbols), `^{…}` is a superscript, `_{…}` a
//! subscript (not nested). Everything else is literal Unicode (Greek letters, `ℓ`, `ℋ`, primes,
//! `−`, `√`, …, all present in DejaVu Sans). Example: `"$σ R$/($μℓ$)"`, `"10^{−3}"`,
//! `"$H$_{0}′/$A$"`.

use std::sync::OnceLock;

/// Marks a plotters text string as rich text (a private-use character, never in real labels).
pub(crate) const RICH: char = '\u{E000}';

/// The font family looked up in the PNG renderer's font database.
pub(crate) const FAMILY: &str = "DejaVu Sans";
/// The font family written into the SVG: DejaVu Sans, else the viewer's sans-serif.
pub(crate) const SVG_FAMILY: &str = "DejaVu Sans, sans-serif";

/// Superscript / subscript size relative to the text.
const SCRIPT_SCALE: f64 = 0.72;
/// Baseline shift of a superscript (up) and a subscript (down), in units of the text size.
const SUP_SHIFT: f64 = 0.38;
const SUB_SHIFT: f64 = 0.2;

/// One run of uniform style.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Run {
    pub text: String,
    pub italic: bool,
    /// +1 superscript, −1 subscript, 0 baseline.
    pub shift: i8,
}

/// Splits markup into runs.
pub(crate) fn parse(markup: &str) -> Vec<Run> {
    let mut runs: Vec<Run> = Vec::new();
    let mut italic = false;
    let mut shift = 0i8;
    let mut current = String::new();
    let mut chars = markup.chars().peekable();
    let flush = |runs: &mut Vec<Run>, current: &mut String, italic: bool, shift: i8| {
        if !current.is_empty() {
            runs.push(Run {
                text: std::mem::take(current),
                italic,
                shift,
            });
        }
    };
    while let Some(c) = chars.next() {
        match c {
            '$' => {
                flush(&mut runs, &mut current, italic, shift);
                italic = !italic;
            }
            '^' | '_' if chars.peek() == Some(&'{') => {
                chars.next();
                flush(&mut runs, &mut current, italic, shift);
                shift = if c == '^' { 1 } else { -1 };
            }
            '}' if shift != 0 => {
                flush(&mut runs, &mut current, italic, shift);
                shift = 0;
            }
            _ => current.push(c),
        }
    }
    flush(&mut runs, &mut current, italic, shift);
    runs
}

/// The markup with its formatting removed (for CSV headers and plain-text captions).
pub fn plain(markup: &str) -> String {
    parse(markup)
        .into_iter()
        .map(|r| match r.shift {
            1 => format!("^{}", r.text),
            -1 => format!("_{}", r.text),
            _ => r.text,
        })
        .collect()
}

struct Fonts {
    regular: ttf_parser::Face<'static>,
    oblique: ttf_parser::Face<'static>,
}

fn fonts() -> &'static Fonts {
    static FONTS: OnceLock<Fonts> = OnceLock::new();
    FONTS.get_or_init(|| Fonts {
        regular: ttf_parser::Face::parse(dejavu::sans::regular(), 0)
            .expect("the embedded DejaVu Sans parses"),
        oblique: ttf_parser::Face::parse(dejavu::sans::oblique(), 0)
            .expect("the embedded DejaVu Sans Oblique parses"),
    })
}

/// Advance width of a string in one face, in units of the font size.
fn advance(face: &ttf_parser::Face<'_>, text: &str) -> f64 {
    let per_em = f64::from(face.units_per_em());
    let fallback = &fonts().regular;
    text.chars()
        .map(|c| {
            let from = |f: &ttf_parser::Face<'_>| {
                f.glyph_index(c)
                    .and_then(|g| f.glyph_hor_advance(g))
                    .map(f64::from)
            };
            from(face)
                .or_else(|| from(fallback))
                .unwrap_or(per_em * 0.6)
        })
        .sum::<f64>()
        / per_em
}

/// Width of rendered markup at font size `size` (same units as `size`).
pub(crate) fn width(markup: &str, size: f64) -> f64 {
    let f = fonts();
    parse(markup)
        .iter()
        .map(|r| {
            let face = if r.italic { &f.oblique } else { &f.regular };
            let scale = if r.shift == 0 { 1.0 } else { SCRIPT_SCALE };
            advance(face, &unescape(&r.text)) * size * scale
        })
        .sum()
}

/// Undoes plotters' XML escaping (for measuring only).
fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

/// Rewrites every `<text …>RICH markup</text>` of an SVG document into `<tspan>`s.
pub(crate) fn expand_rich_text(svg: &str) -> String {
    let mut out = String::with_capacity(svg.len() + svg.len() / 4);
    let mut rest = svg;
    while let Some(start) = rest.find("<text") {
        let Some(open_end) = rest[start..].find('>').map(|i| start + i) else {
            break;
        };
        let Some(close) = rest[open_end..].find("</text>").map(|i| open_end + i) else {
            break;
        };
        let content = &rest[open_end + 1..close];
        out.push_str(&round_font_size(&rest[..open_end + 1]));
        if let Some(markup) = content.trim_start().strip_prefix(RICH) {
            let size = attribute(&rest[start..open_end], "font-size")
                .and_then(|v| v.parse::<f64>().ok())
                .unwrap_or(16.0);
            out.push_str(&tspans(markup.trim_end(), size));
        } else {
            out.push_str(content);
        }
        out.push_str("</text>");
        rest = &rest[close + "</text>".len()..];
    }
    out.push_str(rest);
    out
}

/// Rounds the `font-size` of a tag to two decimals (plotters writes `size / 1.24`).
fn round_font_size(tag: &str) -> String {
    match attribute(tag, "font-size").and_then(|v| v.parse::<f64>().ok().map(|x| (v, x))) {
        Some((raw, size)) => tag.replacen(
            &format!(" font-size=\"{raw}\""),
            &format!(" font-size=\"{}\"", (size * 100.0).round() / 100.0),
            1,
        ),
        None => tag.to_string(),
    }
}

fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let i = tag.find(&key)? + key.len();
    let j = tag[i..].find('"')? + i;
    Some(&tag[i..j])
}

/// The `<tspan>` sequence of one label (dy in absolute units, so that the shifts of scripts
/// undo exactly whatever the renderer's em is).
fn tspans(markup: &str, size: f64) -> String {
    let mut out = String::new();
    let mut offset = 0.0; // current baseline offset, positive down
    for run in parse(markup) {
        let target = match run.shift {
            1 => -SUP_SHIFT * size,
            -1 => SUB_SHIFT * size,
            _ => 0.0,
        };
        out.push_str("<tspan");
        if run.italic {
            out.push_str(" font-style=\"italic\"");
        }
        if run.shift != 0 {
            out.push_str(&format!(" font-size=\"{:.2}\"", size * SCRIPT_SCALE));
        }
        let dy = target - offset;
        if dy != 0.0 {
            out.push_str(&format!(" dy=\"{dy:.2}\""));
        }
        offset = target;
        out.push('>');
        out.push_str(&run.text);
        out.push_str("</tspan>");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_markup() {
        let r = parse("$σ R$/($μℓ$) 10^{−3} $H$_{0}′");
        let texts: Vec<_> = r
            .iter()
            .map(|r| (r.text.as_str(), r.italic, r.shift))
            .collect();
        assert_eq!(
            texts,
            vec![
                ("σ R", true, 0),
                ("/(", false, 0),
                ("μℓ", true, 0),
                (") 10", false, 0),
                ("−3", false, 1),
                (" ", false, 0),
                ("H", true, 0),
                ("0", false, -1),
                ("′", false, 0),
            ]
        );
        assert_eq!(plain("$S$^{1/2}"), "S^1/2");
    }

    #[test]
    fn expands_and_measures() {
        let svg = format!(
            "<svg><text x=\"1\" font-size=\"20\">{RICH}$x$^{{2}}</text><text>plain</text></svg>"
        );
        let out = expand_rich_text(&svg);
        assert!(
            out.contains("<tspan font-style=\"italic\">x</tspan>"),
            "{out}"
        );
        assert!(
            out.contains("font-size=\"14.40\" dy=\"-7.60\">2</tspan>"),
            "{out}"
        );
        assert!(out.contains("<text>plain</text>"));
        let w = width("mm", 10.0);
        assert!(w > 15.0 && w < 20.0, "{w}");
    }
}
