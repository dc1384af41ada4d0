//! Rendering all figures to a directory: the files, their sizes and headers, the text in the
//! PNGs, no clobbering without `force`, and a guard against a pathological slowdown.

use elastocap_figures::*;
use std::path::PathBuf;
use std::time::Instant;

fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "elastocap-figures-{tag}-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_nanos())
            .unwrap_or(0)
    ));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// `(width, height)` from a PNG's IHDR chunk.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR");
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    (w, h)
}

#[test]
fn writes_all_figures() {
    let dir = temp_dir("all");
    let start = Instant::now();
    let written = write_all(&dir, false).unwrap();
    let elapsed = start.elapsed().as_secs_f64();
    // a guard against a pathological slowdown, not a benchmark: Fig. 6 runs 56 pull-off
    // searches on layers, solved directly (about a minute here; the other five take ~15 s)
    println!("all six figures: {elapsed:.1} s");
    assert!(elapsed < 240.0, "all six figures took {elapsed:.1} s");
    assert_eq!(written.len(), FILE_NAMES.len());
    for (path, name) in written.iter().zip(FILE_NAMES) {
        assert_eq!(path, &dir.join(name));
        assert!(std::fs::metadata(path).unwrap().len() > 500, "{name}");
    }
    // no temporary files left behind
    for entry in std::fs::read_dir(&dir).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        assert!(FILE_NAMES.contains(&name.as_str()), "stray file {name}");
    }
    let readme = std::fs::read_to_string(dir.join("README.md")).unwrap();
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    for n in 1..=6 {
        let png = std::fs::read(dir.join(format!("fig{n}.png"))).unwrap();
        let (w, h) = png_size(&png);
        assert!(w >= 1600, "fig{n}.png is {w} px wide");
        assert!(h >= 1000, "fig{n}.png is {h} px high");
        let svg = std::fs::read_to_string(dir.join(format!("fig{n}.svg"))).unwrap();
        assert!(svg.starts_with("<svg"));
        assert!(svg.contains("font-family=\"DejaVu Sans"));
        assert!(
            !svg.contains('\u{E000}'),
            "unexpanded rich text in fig{n}.svg"
        );
        // every text element is rendered with the embedded font
        let texts = svg.matches("<text").count();
        assert!(texts > 20, "fig{n}: {texts} texts");
        assert_eq!(rendered_text_nodes(&svg).unwrap(), texts, "fig{n}");
        let csv = std::fs::read_to_string(dir.join(format!("fig{n}.csv"))).unwrap();
        let mut lines = csv.lines();
        assert_eq!(
            lines.next().unwrap(),
            "figure,panel,series,x_name,x,y_name,y"
        );
        let rows: Vec<&str> = lines.collect();
        assert!(rows.len() > 100, "fig{n}: {} rows", rows.len());
        for row in &rows {
            assert!(row.starts_with(&format!("fig{n},")), "{row}");
        }
        assert!(readme.contains(&format!("(fig{n}.png)")));
        assert!(html.contains(&format!("src=\"fig{n}.svg\"")));
    }
    // no clobbering without force: the error names the files, nothing is touched
    let before = std::fs::metadata(dir.join("fig1.png"))
        .unwrap()
        .modified()
        .unwrap();
    let err = write_all(&dir, false).unwrap_err().to_string();
    assert!(err.contains("fig1.svg") && err.contains("--force"), "{err}");
    let after = std::fs::metadata(dir.join("fig1.png"))
        .unwrap()
        .modified()
        .unwrap();
    assert_eq!(before, after);
    // with force
    assert_eq!(write_all(&dir, true).unwrap().len(), FILE_NAMES.len());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The series of the CSV are the plotted ones; the font database holds only the embedded faces.
#[test]
fn series_and_fonts() {
    assert_eq!(font_faces(), 4);
    let f = figure_by_number(3).unwrap();
    let names: Vec<&str> = f.series.iter().map(|s| s.name.as_str()).collect();
    for s in [
        "numerics S=1e-4",
        "numerics S=1",
        "slope -3/2 guide",
        "JKR S=0",
    ] {
        assert!(names.contains(&s), "{names:?}");
    }
    let csv = f.csv();
    let rows = csv.lines().count() - 1;
    assert_eq!(rows, f.series.iter().map(|s| s.points.len()).sum::<usize>());
    assert!(figure_by_number(7).is_err());
}

/// docs/gallery-section.md (pasted into the project README) shows all six figures.
#[test]
fn gallery_section_document() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/gallery-section.md");
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.starts_with("## Gallery"));
    for n in 1..=6 {
        assert!(text.contains(&format!("(figures/fig{n}.png)")), "fig{n}");
    }
}
