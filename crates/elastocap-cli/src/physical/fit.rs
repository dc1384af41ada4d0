//! `fit`: least-squares fit of measured (load, contact size[, indentation]).

use crate::args::{indenter_parser, parse_positive, parse_step};
use crate::output::{csv_document, num, outln, plot_contents, plot_files, Outputs, PlotTarget};
use anyhow::{bail, Context, Result};
use clap::Args;
use elastocap::fit::{fit, model_curve, read_fit_data, FitData, FitErrorBars, FitOptions};
use elastocap::physical::{omega, Indenter};
use elastocap::report::{self, FitReport, PlotFiles};
use elastocap_figures::physical::fit_chart;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct FitArgs {
    /// CSV with a header naming the columns `load` (N or N/m), `contact_size` (m) and
    /// optionally `indentation` (m, sphere), `load_error`, `indentation_error` (error bars of
    /// --plot only; the fit is unweighted); other columns are ignored, `#` lines skipped.
    #[arg(value_name = "DATA.csv")]
    data: PathBuf,
    /// Indenter geometry.
    #[arg(long, value_parser = indenter_parser())]
    geometry: Indenter,
    /// Indenter radius R (m).
    #[arg(long, value_name = "R", allow_hyphen_values = true, value_parser = parse_positive)]
    radius: f64,
    /// Fixed surface tension gamma (N/m); without it gamma is fitted too.
    #[arg(long = "surface-tension", value_name = "G", allow_hyphen_values = true,
          value_parser = parse_positive)]
    surface_tension: Option<f64>,
    /// Write data, model and residuals as CSV.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Write the fitted load curve (200 sizes over the data's range) as CSV.
    #[arg(long = "curve-out", value_name = "FILE.csv")]
    curve_out: Option<PathBuf>,
    /// Also plot the data (with error bars from optional columns load_error and
    /// indentation_error) against the fitted curve, over the residuals, to FILE.svg and
    /// FILE.png (1920 px) beside it.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Overwrite existing output files.
    #[arg(long)]
    force: bool,
    /// Sinc step h of the solver.
    #[arg(long = "step", value_name = "H", allow_hyphen_values = true,
          value_parser = parse_step)]
    step: Option<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

/// Parses the fit's CSV: a header with `load`, `contact_size` and optionally `indentation`, and
/// the optional error-bar columns `load_error` and `indentation_error` (finite, ≥ 0;
/// `indentation_error` only with `indentation`).
pub fn parse_fit_csv(text: &str, name: &str) -> Result<(FitData, FitErrorBars)> {
    Ok(read_fit_data(text, name)?)
}

/// `fit`.
pub fn fit_command(args: FitArgs) -> Result<()> {
    let name = args.data.display().to_string();
    // every output checked before the work
    let plot = PlotTarget::new(args.plot.as_deref())?;
    let [svg, png] = plot_files(&plot);
    let outputs = Outputs::plan(
        &[
            ("--out", args.out.as_deref()),
            ("--curve-out", args.curve_out.as_deref()),
            svg,
            png,
        ],
        args.force,
    )?;
    let text = std::fs::read_to_string(&args.data)
        .with_context(|| format!("invalid DATA {name}: cannot read"))?;
    let (data, bars) = parse_fit_csv(&text, &name)?;
    let p_min = if args.surface_tension.is_some() { 3 } else { 4 };
    if data.load.len() < p_min {
        bail!(
            "invalid {name}: {} data points; needs at least {p_min} to fit {} parameters with \
             standard errors",
            data.load.len(),
            p_min - 1
        );
    }
    let ind = args.geometry;
    let r = fit(
        ind,
        args.radius,
        &data,
        &FitOptions {
            surface_tension: args.surface_tension,
            step: args.step,
        },
    )?;
    for w in &r.warnings {
        eprintln!("warning: {w}");
    }
    let mut files: Vec<(&std::path::Path, Vec<u8>)> = Vec::new();
    if let Some(path) = &args.out {
        let mut header = vec!["contact_size", "load", "model_load", "load_residual"];
        if data.indentation.is_some() {
            header.extend(["indentation", "model_indentation", "indentation_residual"]);
        }
        let rows: Vec<Vec<String>> = (0..data.load.len())
            .map(|i| {
                let mut row = vec![
                    num(data.contact_size[i]),
                    num(data.load[i]),
                    num(r.model_load[i]),
                    num(r.load_residuals[i]),
                ];
                if let (Some(d), Some(md), Some(rd)) = (
                    &data.indentation,
                    &r.model_indentation,
                    &r.indentation_residuals,
                ) {
                    row.extend([num(d[i]), num(md[i]), num(rd[i])]);
                }
                row
            })
            .collect();
        files.push((path, csv_document(&header, &rows)?));
    }
    // the fitted curve on 200 sizes over the data's range (for --curve-out and --plot)
    let fitted = if args.curve_out.is_some() || plot.is_some() {
        let lo = data
            .contact_size
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        let hi = data.contact_size.iter().copied().fold(0.0, f64::max);
        let sizes = elastocap::log_space(lo / 1.25, hi * 1.25, 200);
        let model = model_curve(
            ind,
            &r.material,
            &sizes,
            data.indentation.is_some(),
            args.step,
        )?;
        Some((sizes, model))
    } else {
        None
    };
    if let (Some(path), Some((sizes, model))) = (&args.curve_out, &fitted) {
        let with_d = data.indentation.is_some();
        let mut header = vec!["contact_size", "load"];
        if with_d {
            header.push("indentation");
        }
        let rows: Vec<Vec<String>> = sizes
            .iter()
            .zip(model)
            .map(|(&l, &(f, d))| {
                let mut row = vec![num(l), num(f)];
                if let Some(d) = d {
                    row.push(num(d));
                }
                row
            })
            .collect();
        files.push((path, csv_document(&header, &rows)?));
    }
    let drawn = match (&plot, &fitted) {
        (Some(target), Some((sizes, model))) => Some(target.render(&fit_chart(
            ind,
            &data,
            bars.load.as_deref(),
            bars.indentation.as_deref(),
            &r,
            sizes,
            model,
        ))?),
        _ => None,
    };
    let mut contents: Vec<(&std::path::Path, &[u8])> =
        files.iter().map(|(p, b)| (*p, b.as_slice())).collect();
    contents.extend(plot_contents(&plot, &drawn));
    outputs.commit(&contents)?;
    if let Some(target) = &plot {
        target.note();
    }
    let m = &r.material;
    if args.json {
        let mut doc = FitReport::new(
            ind,
            args.radius,
            data.load.len(),
            args.surface_tension.is_some(),
            &r,
        );
        doc.plot = plot.as_ref().map(|t| PlotFiles {
            svg: t.svg.display().to_string(),
            png: t.png.display().to_string(),
        });
        outln!("{}", report::to_json(&doc)?)?;
    } else {
        outln!(
            "elastocap: fit of {} points ({}, R = {:e} m)",
            data.load.len(),
            ind.name(),
            args.radius
        )?;
        for e in &r.parameters {
            outln!(
                "  {:<18} {:.8e} +- {:.2e}",
                e.name,
                e.value,
                e.standard_error
            )?;
        }
        if args.surface_tension.is_some() {
            outln!("  surface_tension    {:.8e} (fixed)", m.surface_tension)?;
        }
        outln!("  correlation        {:?}", r.correlation)?;
        outln!(
            "  load rms residual  {:.3e} {}",
            r.load_rms,
            ind.load_unit()
        )?;
        if let Some(d) = r.indentation_rms {
            outln!("  indentation rms    {d:.3e} m")?;
        }
        outln!("  omega = {:.6e}", omega(ind, m))?;
    }
    Ok(())
}
