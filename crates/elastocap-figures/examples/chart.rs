//! Development aid: draws a demonstration of the public plotting API (`plot::Chart`): data with
//! error bars and a fit over its residuals, beside a log–log panel with a guide line.
//! `chart OUT.svg` writes OUT.svg and OUT.png (overwriting).
use elastocap_figures::plot::{
    Axis, Chart, LineStyle, Marker, MarkerShape, Panel, Series, BLACK, BLUE, GREY, RED,
};

fn main() -> anyhow::Result<()> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "chart-demo.svg".into());
    let sizes: Vec<f64> = (1..=60).map(|i| f64::from(i) * 5.0).collect();
    let model = |a: f64| 1e-4 * a.powi(3) - 0.9 * a.powf(1.5);
    let curve: Vec<(f64, f64)> = sizes.iter().map(|&a| (a, model(a))).collect();
    let data: Vec<(f64, f64)> = sizes
        .iter()
        .step_by(5)
        .enumerate()
        .map(|(k, &a)| (a, model(a) + if k % 2 == 0 { 40.0 } else { -55.0 }))
        .collect();
    let residuals: Vec<(f64, f64)> = data.iter().map(|&(a, p)| (a, model(a) - p)).collect();
    let power: Vec<(f64, f64)> = (0..50)
        .map(|i| {
            let x = 10f64.powf(-3.0 + 0.12 * f64::from(i));
            (x, x.powf(-1.5) / (1.0 + x))
        })
        .collect();
    let chart = Chart::new()
        .title("Demonstration of elastocap_figures::plot\nsecond title line")
        .width(1200.0)
        .columns(2)
        .row_weights(&[3.0, 1.0])
        .share_x()
        .panel(
            Panel::new(
                Axis::linear("contact radius $a$ (µm)"),
                Axis::linear("load $P$ (µN)"),
            )
            .tag("(a)")
            .hline(0.0, LineStyle::solid(GREY, 0.8), "")
            .series(Series::line("model", curve, LineStyle::solid(RED, 2.0)))
            .series(
                Series::scatter(
                    "data ± 1σ",
                    data,
                    Marker::open(MarkerShape::Circle, BLACK, 4.5),
                )
                .with_y_errors(vec![50.0; 12]),
            ),
        )
        .panel(
            Panel::new(Axis::log("$x$"), Axis::log("$y$ = $x$^{−3/2}/(1 + $x$)"))
                .tag("(b)")
                .series(
                    Series::line("curve", power.clone(), LineStyle::dashed(BLUE, 1.8))
                        .with_marker(Marker::filled(MarkerShape::Square, BLUE, 3.0)),
                )
                .series(
                    Series::line(
                        "guide $x$^{−3/2}",
                        vec![(1e-4, 1e6), (1e4, 1e-6)],
                        LineStyle::dotted(BLACK, 1.5),
                    )
                    .reference(),
                ),
        )
        .panel(
            Panel::new(
                Axis::linear("contact radius $a$ (µm)"),
                Axis::linear("model − data (µN)"),
            )
            .hline(0.0, LineStyle::solid(GREY, 1.0), "")
            .series(Series::scatter(
                "",
                residuals,
                Marker::filled(MarkerShape::Diamond, BLACK, 4.0),
            )),
        )
        .panel(
            Panel::new(Axis::log("$x$"), Axis::linear("ratio"))
                .vline(1.0, LineStyle::dashed(GREY, 1.0), "$x$ = 1")
                .series(Series::scatter(
                    "triangles",
                    vec![(1e-2, 0.9), (1e-1, 1.1), (1.0, 1.0), (10.0, 0.95)],
                    Marker::open(MarkerShape::Triangle, RED, 4.5),
                )),
        );
    let (svg, png) = chart.svg_and_png()?;
    std::fs::write(&out, svg)?;
    std::fs::write(std::path::Path::new(&out).with_extension("png"), png)?;
    Ok(())
}
