//! The public plotting API (`plot::Chart`): the SVG and PNG, labels, error checking, the
//! automatic legend placement and ranges.

use elastocap_figures::plot::*;
use elastocap_figures::rendered_text_nodes;

fn png_width(bytes: &[u8]) -> u32 {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    u32::from_be_bytes(bytes[16..20].try_into().unwrap())
}

fn line(points: Vec<(f64, f64)>) -> Series {
    Series::line("a line", points, LineStyle::solid(BLACK, 1.5))
}

/// The `x` attribute (internal units, 4 per logical px) of the `<text>` holding `needle`.
fn text_x(svg: &str, needle: &str) -> f64 {
    let i = svg.find(needle).expect(needle);
    let start = svg[..i].rfind("<text").unwrap();
    let tag = &svg[start..i];
    let x = tag.split(" x=\"").nth(1).unwrap();
    x[..x.find('"').unwrap()].parse().unwrap()
}

#[test]
fn renders_svg_and_png() {
    let pts: Vec<(f64, f64)> = (1..=50)
        .map(|i| (f64::from(i), f64::from(i).sqrt()))
        .collect();
    let chart = Chart::new()
        .title("A title with $italics$ and 10^{3}")
        .panel(
            Panel::new(Axis::log("size $x$ (µm)"), Axis::linear("load $f$ (µN)"))
                .series(line(pts.clone()).with_marker(Marker::filled(
                    MarkerShape::Square,
                    RED,
                    3.0,
                )))
                .series(
                    Series::scatter(
                        "points",
                        pts.iter().step_by(10).copied().collect(),
                        Marker::open(MarkerShape::Triangle, BLUE, 4.0),
                    )
                    .with_y_errors(vec![0.3; 5]),
                )
                .hline(1.0, LineStyle::dotted(GREY, 1.0), "unity")
                .vline(10.0, LineStyle::dashed(GREY, 1.0), ""),
        );
    let (svg, png) = chart.svg_and_png().unwrap();
    assert!(svg.starts_with("<svg width=\"960\""));
    for s in [
        "size ",
        "(µm)",
        "load ",
        "(µN)",
        "A title with ",
        "a line",
        "points",
        "unity",
    ] {
        assert!(svg.contains(s), "{s}");
    }
    assert!(!svg.contains('\u{E000}'), "unexpanded rich text");
    assert_eq!(
        rendered_text_nodes(&svg).unwrap(),
        svg.matches("<text").count()
    );
    assert_eq!(png_width(&png), 1920);
    assert_eq!(png_width(&chart.png_with_width(800).unwrap()), 800);
    // log axis labelled with decimals inside 0.01 … 1000
    assert!(svg.contains(">10</tspan>"), "decade labels");
}

#[test]
fn invalid_charts_are_errors() {
    let panel = || Panel::new(Axis::linear("x"), Axis::linear("y")).series(line(vec![(0.0, 0.0)]));
    let err = |c: Chart| c.svg().unwrap_err().to_string();
    assert!(err(Chart::new()).contains("no panels"));
    assert!(err(Chart::new().columns(0).panel(panel())).contains("columns"));
    assert!(err(Chart::new().width(50.0).panel(panel())).contains("width"));
    assert!(err(Chart::new().row_weights(&[1.0, 2.0]).panel(panel())).contains("row weights"));
    let mut p = panel();
    p.y = Axis::log("y").with_range(0.0, 1.0);
    assert!(err(Chart::new().panel(p)).contains("invalid y range"));
    let mut p = panel();
    p.series[0].line = None;
    assert!(err(Chart::new().panel(p)).contains("neither a line nor a marker"));
    let p = panel().series(line(vec![(0.0, 0.0), (1.0, 1.0)]).with_y_errors(vec![1.0]));
    assert!(err(Chart::new().panel(p)).contains("1 error bars for 2 points"));
    // no drawable data: a default range, not an error
    let p = Panel::new(Axis::log("x"), Axis::linear("y")).series(line(vec![(-1.0, f64::NAN)]));
    assert!(Chart::new().panel(p).svg().is_ok());
}

#[test]
fn legend_avoids_the_data() {
    // a curve rising to the upper right: the legend goes to the upper left
    let rising: Vec<(f64, f64)> = (0..=100)
        .map(|i| (f64::from(i), f64::from(i).powi(3)))
        .collect();
    let svg = Chart::new()
        .panel(Panel::new(Axis::linear("x"), Axis::linear("y")).series(line(rising)))
        .svg()
        .unwrap();
    assert!(text_x(&svg, "a line") < 4.0 * 480.0);
    // falling to the lower right: the upper right is free
    let falling: Vec<(f64, f64)> = (0..=100).map(|i| (f64::from(i), -f64::from(i))).collect();
    let svg = Chart::new()
        .panel(Panel::new(Axis::linear("x"), Axis::linear("y")).series(line(falling)))
        .svg()
        .unwrap();
    assert!(text_x(&svg, "a line") > 4.0 * 480.0);
}

#[test]
fn grid_with_shared_axes() {
    let a: Vec<(f64, f64)> = (0..=10).map(|i| (f64::from(i), f64::from(i))).collect();
    let b: Vec<(f64, f64)> = (0..=10).map(|i| (f64::from(i) * 3.0, 1.0)).collect();
    let chart = Chart::new()
        .columns(2)
        .row_weights(&[3.0, 1.0])
        .share_x()
        .share_y()
        .panel(Panel::new(Axis::linear("top x"), Axis::linear("left y")).series(line(a.clone())))
        .panel(Panel::new(Axis::linear("top x 2"), Axis::linear("right y")).series(line(b.clone())))
        .panel(Panel::new(Axis::linear("bottom x"), Axis::linear("left y 2")).series(line(a)))
        .panel(Panel::new(Axis::linear("bottom x 2"), Axis::linear("right y 2")).series(line(b)));
    let svg = chart.svg().unwrap();
    // only the bottom row labels x, only the left column labels y
    for s in ["bottom x", "bottom x 2", "left y", "left y 2"] {
        assert!(svg.contains(&format!(">{s}</tspan>")), "{s}");
    }
    for s in ["top x", "top x 2", "right y", "right y 2"] {
        assert!(!svg.contains(&format!(">{s}</tspan>")), "{s}");
    }
    let height: f64 = svg
        .split("height=\"")
        .nth(1)
        .unwrap()
        .split('"')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(height > 300.0 && height < 1200.0, "{height}");
}
