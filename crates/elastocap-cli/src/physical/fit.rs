//! `fit`: least-squares fit of measured (load, contact size[, indentation]).

use crate::args::{indenter_parser, parse_finite, parse_positive, parse_step};
use crate::output::{csv_document, num, outln, plot_contents, plot_files, Outputs, PlotTarget};
use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use elastocap::fit::{
    fit_with, model_curve_on, read_fit_data, read_weighted_fit_data, Covariance, FitData,
    FitErrorBars, FitOptions, Scatter, Uncertainty,
};
use elastocap::physical::{omega, Indenter};
use elastocap::report::{self, FitReport, PlotFiles};
use elastocap_figures::physical::fit_chart;
use std::path::PathBuf;

/// The scatter model of data without error columns.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScatterArg {
    /// The same standard deviation at every point: unweighted least squares (as before).
    Absolute,
    /// A standard deviation proportional to the load, s max(|f|, 1e-3 max|f|) (and to the
    /// indentation): iteratively reweighted with the model.
    Relative,
}

impl ScatterArg {
    fn scatter(self) -> Scatter {
        match self {
            ScatterArg::Absolute => Scatter::Absolute,
            ScatterArg::Relative => Scatter::Relative,
        }
    }
}

/// The covariance method of the standard errors.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum CovarianceArg {
    /// s^2 (J^T W J)^-1 with s^2 = chi^2/(m - p): the scatter model's shape, its scale from the
    /// residuals (with error columns: the error bars rescaled by chi^2/dof).
    Classical,
    /// The HC3 heteroscedasticity-consistent sandwich, which assumes neither scatter model.
    Hc3,
}

impl CovarianceArg {
    fn covariance(self) -> Covariance {
        match self {
            CovarianceArg::Classical => Covariance::Classical,
            CovarianceArg::Hc3 => Covariance::Hc3,
        }
    }
}

#[derive(Args, Debug)]
pub struct FitArgs {
    /// CSV with a header naming the columns `load` (N or N/m), `contact_size` (m) and
    /// optionally `indentation` (m, sphere), and the error bars (standard deviations)
    /// `load_error`, `indentation_error` (with `indentation`) and `contact_size_error`: with
    /// them the fit minimises chi^2 (the contact-size errors propagated through the model's
    /// slope df/dl), unless --scatter is given; other columns are ignored, `#` lines skipped.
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
    /// Sinc step h of the solver (default: 0.3 cylinder, 0.2 sphere, read from the precomputed
    /// tables of the solver; given, even the default value, every contact is solved directly).
    #[arg(long = "step", value_name = "H", allow_hyphen_values = true,
          value_parser = parse_step)]
    step: Option<f64>,
    /// Scatter model of data without error columns [default: absolute]: `absolute` (the same
    /// at every point, unweighted, as before) or `relative` (proportional to the load). With
    /// error columns, --scatter fits without them (they are still drawn by --plot).
    #[arg(long, value_enum, value_name = "MODEL")]
    scatter: Option<ScatterArg>,
    /// Covariance of the standard errors [default: error bars as they are with error columns,
    /// else classical]: `classical` or `hc3` (heteroscedasticity-consistent sandwich).
    #[arg(long, value_enum, value_name = "METHOD")]
    covariance: Option<CovarianceArg>,
    /// An elastic layer of thickness t (m) on a rigid base instead of the half-space (cylinder
    /// and sphere; docs/layers.md): every data point's T = t/l must be in [0.01, 1e4]. The fit
    /// solves the layer at each point's T (seconds to tens of seconds).
    #[arg(long = "thickness", value_name = "T", allow_hyphen_values = true,
          value_parser = parse_positive)]
    thickness: Option<f64>,
    /// The layer's interface with its base: bonded (no slip, default) or sliding
    /// (frictionless). Needs --thickness.
    #[arg(long, value_name = "BASE", requires = "thickness",
          value_parser = crate::args::base_parser())]
    base: Option<elastocap::model::layer::Base>,
    /// The layer's Poisson ratio nu, [0, 0.49] or 0.5 (default 0.5: incompressible; the fitted
    /// mu is then the shear modulus, else the effective modulus E/(4(1 - nu^2))). Needs
    /// --thickness.
    #[arg(long, value_name = "NU", allow_hyphen_values = true, requires = "thickness",
          value_parser = parse_finite)]
    poisson: Option<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

impl FitArgs {
    /// The layer of `--thickness`, `--base`, `--poisson` (`None`: the half-space).
    fn layer(&self) -> Option<elastocap::physical::Layer> {
        self.thickness.map(|t| elastocap::physical::Layer {
            thickness: t,
            base: self.base.unwrap_or(elastocap::model::layer::Base::Bonded),
            poisson: self.poisson.unwrap_or(0.5),
        })
    }
}

/// Parses the fit's CSV: a header with `load`, `contact_size` and optionally `indentation`, and
/// the optional error-bar columns `load_error`, `contact_size_error` and `indentation_error`
/// (finite, ≥ 0; `indentation_error` only with `indentation`; a weighted fit checks them again
/// with `read_weighted_fit_data`).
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
    // error columns weight the fit unless a scatter model is chosen; then they are drawn only
    let (data, bars) = if args.scatter.is_none() {
        read_weighted_fit_data(&text, &name)?
    } else {
        parse_fit_csv(&text, &name)?
    };
    let weighted = !bars.is_empty() && args.scatter.is_none();
    if !bars.is_empty() && !weighted {
        crate::output::errln!(
            "note: --scatter given: the error columns ({}) do not weight the fit{}",
            bars.columns().join(", "),
            if plot.is_some() {
                " (--plot draws them)"
            } else {
                ""
            }
        );
    }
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
    let layer = args.layer();
    let uncertainty = Uncertainty {
        errors: if weighted {
            bars.clone()
        } else {
            FitErrorBars::default()
        },
        scatter: args.scatter.map(ScatterArg::scatter),
        covariance: args.covariance.map(CovarianceArg::covariance),
    };
    // one long computation: a spinner on a terminal
    let spinner = crate::output::spinner("fitting");
    let r = fit_with(
        ind,
        args.radius,
        &data,
        &uncertainty,
        &FitOptions {
            surface_tension: args.surface_tension,
            step: args.step,
            layer,
        },
    );
    drop(spinner);
    let r = r?;
    for w in &r.warnings {
        crate::output::errln!("warning: {w}");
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
        let model = model_curve_on(
            ind,
            &r.material,
            &sizes,
            data.indentation.is_some(),
            args.step,
            layer,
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
        let on = match layer {
            Some(layer) => format!(
                ", on an {}",
                super::contact::substrate_line(&elastocap::physical::Options {
                    layer: Some(layer),
                    ..Default::default()
                })
            ),
            None => String::new(),
        };
        outln!(
            "elastocap: fit of {} points ({}, R = {:e} m{on})",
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
        let scale = |s: f64| match r.scatter {
            Scatter::Relative => format!("{:.3} % of the value", 100.0 * s),
            _ => format!("{s:.3e}"),
        };
        let mut scatter = format!("{} ({})", r.scatter.name(), r.scatter.description());
        if !r.error_columns.is_empty() {
            scatter = format!("{scatter}: {}", r.error_columns.join(", "));
        }
        outln!("  scatter            {scatter}")?;
        if let Some(s) = r.load_scatter {
            outln!(
                "  load scatter       {}{}",
                scale(s),
                if r.scatter == Scatter::Absolute {
                    format!(" {}", ind.load_unit())
                } else {
                    String::new()
                }
            )?;
        }
        if let Some(s) = r.indentation_scatter {
            let unit = if r.scatter == Scatter::Absolute {
                " m"
            } else {
                ""
            };
            outln!("  indentation scatter {}{unit}", scale(s))?;
        }
        outln!(
            "  covariance         {} ({})",
            r.covariance.name(),
            r.covariance.description()
        )?;
        if let (Some(chi2), Some(p)) = (r.chi2, r.chi2_p_value) {
            outln!(
                "  chi2/dof           {:.4e}/{} = {:.4} (p = {:.3e})",
                chi2,
                r.dof,
                chi2 / r.dof as f64,
                p
            )?;
        }
        if !r.undetermined.is_empty() {
            outln!("  undetermined       {}", r.undetermined.join(", "))?;
        }
        for (a, b, rho) in &r.strong_correlations {
            outln!("  strongly correlated {a}, {b} ({rho:.4})")?;
        }
        outln!("  omega = {:.6e}", omega(ind, m))?;
    }
    Ok(())
}
