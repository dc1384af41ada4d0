//! `--plot FILE.svg` of `curve`, `pulloff-sweep` and `fit`: the SVG and the PNG beside it, the
//! PNG's size, the SVG parses (every text rendered with the embedded font) and carries the axis
//! labels, no clobbering without `--force`, and the CSV contract unchanged.

use serde_json::Value;
use std::fs;
use std::path::Path;

mod common;
use common::{fails_with, ok, TempDir};

/// `(width, height)` from a PNG's IHDR chunk.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR");
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    (w, h)
}

/// The SVG at `svg` and the PNG beside it: the PNG at least 1600 px wide, the SVG parses, every
/// text is rendered, and each of `labels` occurs in it. Returns the SVG text.
fn check_plot(svg: &Path, labels: &[&str]) -> String {
    let png = svg.with_extension("png");
    let bytes = fs::read(&png).unwrap_or_else(|e| panic!("{}: {e}", png.display()));
    let (w, h) = png_size(&bytes);
    assert!(w >= 1600, "{} is {w} px wide", png.display());
    assert!(h >= 600, "{} is {h} px high", png.display());
    let text = fs::read_to_string(svg).unwrap();
    assert!(text.starts_with("<svg"), "{}", &text[..40]);
    assert!(text.contains("font-family=\"DejaVu Sans"));
    let texts = text.matches("<text").count();
    assert!(texts > 10, "{texts} texts");
    assert_eq!(
        elastocap_figures::rendered_text_nodes(&text).expect("the SVG parses"),
        texts
    );
    for label in labels {
        assert!(
            text.contains(label),
            "{label:?} missing in {}",
            svg.display()
        );
    }
    text
}

const CYLINDER: &[&str] = &[
    "--geometry",
    "cylinder",
    "--radius",
    "1e-3",
    "--shear-modulus",
    "1e4",
    "--surface-tension",
    "0.05",
    "--work-of-adhesion",
    "0.002",
];

fn args<'a>(head: &[&'a str], tail: &[&'a str]) -> Vec<&'a str> {
    head.iter().chain(tail).copied().collect()
}

#[test]
fn curve_plot_and_no_clobber() {
    let dir = TempDir::new("curve");
    let (svg, csv) = (dir.arg("curve.svg"), dir.arg("curve.csv"));
    let mut cmd = args(&["curve"], CYLINDER);
    cmd.extend(["--reference-length", "0.05", "--points", "30"]);
    let without_plot = ok(&cmd).stdout;
    let mut with_plot = cmd.clone();
    with_plot.extend(["--plot", &svg]);
    let out = ok(&with_plot);
    // the CSV on standard output is the same with and without the plot
    assert_eq!(out.stdout, without_plot);
    let text = check_plot(
        &dir.path("curve.svg"),
        &[
            "contact half-width",
            "load per length",
            "(mN/m)",
            "(µm)",
            "indentation",
            "stable under load control",
            "stable under displacement control only",
            "unstable under both controls",
            "pull-off, load control",
            "pull-off, displacement control",
            "the adhesive range",
        ],
    );
    // the stable branch solid (black polylines of many points), the branch stable only under
    // displacement control dashed in blue (many short polylines)
    let polylines: Vec<&str> = text.split("<polyline").skip(1).collect();
    let points = |p: &str| {
        p.split("points=\"")
            .nth(1)
            .map_or(0, |s| s.split(' ').count())
    };
    assert!(polylines
        .iter()
        .any(|p| p.contains("stroke=\"#000000\"") && points(p) > 10));
    let blue_dashes = polylines
        .iter()
        .filter(|p| p.contains("stroke=\"#1F5AC8\""))
        .count();
    assert!(blue_dashes > 5, "{blue_dashes} blue dashes");
    // no clobbering: the SVG or the PNG alone blocks, before anything is computed or written
    let before = fs::metadata(dir.path("curve.png"))
        .unwrap()
        .modified()
        .unwrap();
    fails_with(&with_plot, "--force");
    fs::remove_file(dir.path("curve.svg")).unwrap();
    fails_with(&with_plot, "curve.png: file exists (pass --force");
    let mut with_out = with_plot.clone();
    with_out.extend(["--out", &csv]);
    fails_with(&with_out, "--force");
    assert!(!dir.path("curve.csv").exists() && !dir.path("curve.svg").exists());
    assert_eq!(
        fs::metadata(dir.path("curve.png"))
            .unwrap()
            .modified()
            .unwrap(),
        before
    );
    with_out.push("--force");
    let out = ok(&with_out);
    assert!(String::from_utf8_lossy(&out.stderr).contains("wrote the plot"));
    check_plot(&dir.path("curve.svg"), &["contact half-width"]);
    assert!(fs::read_to_string(dir.path("curve.csv"))
        .unwrap()
        .starts_with("contact_size,indentation,load,"));
    // no temporary files left behind
    let mut names: Vec<String> = fs::read_dir(&dir.0)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["curve.csv", "curve.png", "curve.svg"]);
}

#[test]
fn plot_names_are_checked() {
    let dir = TempDir::new("names");
    let mut cmd = args(&["curve"], CYLINDER);
    cmd.extend(["--points", "10"]);
    let png = dir.arg("plot.png");
    let mut bad = cmd.clone();
    bad.extend(["--plot", &png]);
    fails_with(&bad, "must name an .svg file");
    let same = dir.arg("same.svg");
    let mut clash = cmd.clone();
    clash.extend(["--plot", &same, "--out", &same]);
    fails_with(&clash, "the same file as another output");
    let sub = dir.path("sub.svg");
    fs::create_dir(&sub).unwrap();
    let mut is_dir = cmd.clone();
    let sub_arg = sub.to_str().unwrap().to_string();
    is_dir.extend(["--plot", &sub_arg, "--force"]);
    fails_with(&is_dir, "is a directory");
}

#[test]
fn pulloff_sweep_plot_with_both_controls() {
    let dir = TempDir::new("sweep");
    let (svg, csv) = (dir.arg("sweep.svg"), dir.arg("sweep.csv"));
    let base = [
        "pulloff-sweep",
        "--geometry",
        "cylinder",
        "--omega-min",
        "1e-4",
        "--omega-max",
        "1e4",
        "--points",
        "5",
    ];
    let mut cmd = args(&base, &["--control", "both", "--reference-ratio", "100"]);
    cmd.extend(["--out", &csv, "--plot", &svg]);
    ok(&cmd);
    check_plot(
        &dir.path("sweep.svg"),
        &[
            "elastocapillary number",
            "pull-off force",
            "JKR",
            "load control",
            "displacement control",
            "liquid asymptote",
            "not computed",
        ],
    );
    let text = fs::read_to_string(dir.path("sweep.csv")).unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().ends_with(",status,control"));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 10);
    assert_eq!(rows.iter().filter(|r| r[8] == "load").count(), 5);
    assert_eq!(rows.iter().filter(|r| r[8] == "displacement").count(), 5);
    // the single-control CSV keeps its columns
    let out = ok(&base);
    let single = String::from_utf8(out.stdout).unwrap();
    assert!(single
        .lines()
        .next()
        .unwrap()
        .ends_with(",liquid_asymptote,status"));
    // on a layer the title names it (its references stay the half-space's)
    let layer_svg = dir.arg("layer.svg");
    ok(&[
        "pulloff-sweep",
        "--geometry",
        "cylinder",
        "--omega-min",
        "1e-2",
        "--omega-max",
        "1",
        "--points",
        "2",
        "--thickness-ratio",
        "0.3",
        "--base",
        "sliding",
        "--plot",
        &layer_svg,
    ]);
    check_plot(
        &dir.path("layer.svg"),
        &[
            "sliding layer of thickness",
            "the references are the half-space",
        ],
    );
    // both controls without a reference ratio: the cylinder's displacement control is skipped
    let out = ok(&args(&base, &["--control", "both"]));
    assert!(String::from_utf8_lossy(&out.stderr).contains("skipped"));
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().count(), 6);
    // no clobbering
    fails_with(&cmd, "--force");
}

/// Synthetic cylinder data with error bars; the plot, the residual panel and the JSON key.
#[test]
fn fit_plot_with_error_bars() {
    use elastocap::fit::model_curve;
    use elastocap::physical::{Indenter, Material};
    let dir = TempDir::new("fit");
    let truth = Material::new(2e-3, 5e4, 0.03, 0.001).unwrap();
    let sizes = elastocap::log_space(3e-6, 4e-4, 12);
    let model = model_curve(Indenter::Cylinder, &truth, &sizes, false, None).unwrap();
    let mut text = String::from("contact_size,load,load_error\n");
    for (i, (l, (f, _))) in sizes.iter().zip(&model).enumerate() {
        let noise = if i % 2 == 0 { 1.0 } else { -1.0 } * 8e-5;
        text.push_str(&format!("{l:e},{:e},1e-4\n", f + noise));
    }
    fs::write(dir.path("data.csv"), &text).unwrap();
    let (data, svg) = (dir.arg("data.csv"), dir.arg("fit.svg"));
    let cmd = [
        "fit",
        &data,
        "--geometry",
        "cylinder",
        "--radius",
        "2e-3",
        "--surface-tension",
        "0.03",
        "--json",
        "--plot",
        &svg,
    ];
    let out = ok(&cmd);
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["plot"]["svg"], Value::String(svg.clone()));
    assert_eq!(v["plot"]["png"], Value::String(dir.arg("fit.png")));
    let svg_text = check_plot(
        &dir.path("fit.svg"),
        &[
            "contact half-width",
            "load per length",
            "model − data",
            "fitted model",
            "data ± error",
            "(fixed)",
        ],
    );
    // without --plot the JSON key is null
    let v: Value = serde_json::from_slice(&ok(&cmd[..9]).stdout).unwrap();
    assert!(v["plot"].is_null());
    // the error bars: a bar (and caps) per point in each panel, absent without the column (the
    // ticks differ a little with the ranges)
    let plain: String = text
        .lines()
        .map(|l| l.rsplit_once(',').map_or(l, |(a, _)| a))
        .collect::<Vec<_>>()
        .join("\n");
    fs::write(dir.path("plain.csv"), plain).unwrap();
    let (plain_data, plain_svg) = (dir.arg("plain.csv"), dir.arg("plain.svg"));
    let mut plain_cmd = cmd.to_vec();
    plain_cmd[1] = &plain_data;
    plain_cmd[10] = &plain_svg;
    ok(&plain_cmd);
    let plain_text = check_plot(&dir.path("plain.svg"), &["fitted model"]);
    assert!(!plain_text.contains("data ± error"));
    let extra = svg_text.matches("<polyline").count() - plain_text.matches("<polyline").count();
    assert!(
        extra >= 2 * 2 * sizes.len(),
        "{extra} polylines for the error bars"
    );
    fails_with(&cmd, "--force");
    // on a layer the title names it: loads of a sliding 200 µm layer at sizes with t/l in [0.5, 3]
    let layer = elastocap::physical::Layer {
        thickness: 2e-4,
        base: elastocap::model::layer::Base::Sliding,
        poisson: 0.5,
    };
    let layer_sizes = elastocap::log_space(7e-5, 4e-4, 6);
    let layer_model = elastocap::fit::model_curve_on(
        Indenter::Cylinder,
        &truth,
        &layer_sizes,
        false,
        None,
        Some(layer),
    )
    .unwrap();
    let mut layer_text = String::from("contact_size,load\n");
    for (l, (f, _)) in layer_sizes.iter().zip(&layer_model) {
        layer_text.push_str(&format!("{l:e},{f:e}\n"));
    }
    fs::write(dir.path("layer.csv"), &layer_text).unwrap();
    let (layer_data, layer_svg) = (dir.arg("layer.csv"), dir.arg("layer.svg"));
    ok(&[
        "fit",
        &layer_data,
        "--geometry",
        "cylinder",
        "--radius",
        "2e-3",
        "--surface-tension",
        "0.03",
        "--thickness",
        "2e-4",
        "--base",
        "sliding",
        "--plot",
        &layer_svg,
    ]);
    check_plot(
        &dir.path("layer.svg"),
        &["on an elastic layer of thickness", "200 µm", "sliding"],
    );
    // a negative error bar is refused with its line: as a weight of the fit it must be > 0,
    // drawn only (with --scatter) >= 0
    fs::write(
        dir.path("neg.csv"),
        "contact_size,load,load_error\n1e-5,1,0.1\n2e-5,2,-0.1\n3e-5,3,0\n4e-5,4,0\n",
    )
    .unwrap();
    let neg = dir.arg("neg.csv");
    let neg_cmd = [
        "fit",
        &neg,
        "--geometry",
        "cylinder",
        "--radius",
        "2e-3",
        "--surface-tension",
        "0.03",
    ];
    fails_with(
        &neg_cmd,
        "line 3, column load_error: -0.1 must be > 0; the error bars weight the fit",
    );
    fails_with(
        &[&neg_cmd[..], &["--scatter", "absolute"]].concat(),
        "line 3, column load_error: -0.1 must be >= 0",
    );
}
