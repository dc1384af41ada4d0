//! `fit-force`: least-squares fit of a measured force–indentation curve (library:
//! `elastocap::fit_force`), with the Hertz and JKR fits beside it.

use crate::args::{
    human, indenter_parser, parse_finite, parse_non_negative, parse_positive, parse_step,
};
use crate::output::{csv_document, num, outln, plot_contents, plot_files, Outputs, PlotTarget};
use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use elastocap::fit::ResponseTable;
use elastocap::fit_force::{
    fit_force_in, model_force, read_force_data, youngs_modulus, CurveSegment, FitForceOptions,
    ForceColumns, ForceFit, ForceParameters,
};
use elastocap::physical::Indenter;
use elastocap::report::{self, FitForceReport, PlotFiles};
use elastocap_figures::physical::fit_force_chart;
use std::path::PathBuf;

/// The segment of the curve to fit.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum SegmentArg {
    /// Pushing in: force 0 before contact, the stable branch after (the contact jumps in at the
    /// contact point with adhesion).
    Approach,
    /// Pulling back: the stable branch down to the pull-off, force 0 beyond.
    Retract,
}

/// The unit of the indentation column.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum LengthUnit {
    /// Metres.
    M,
    /// Micrometres.
    Um,
    /// Nanometres.
    Nm,
}

/// The unit of the force column.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ForceUnit {
    /// Newtons.
    #[value(name = "N", alias = "n")]
    N,
    /// Micronewtons.
    #[value(name = "uN", alias = "un")]
    Un,
    /// Nanonewtons.
    #[value(name = "nN", alias = "nn")]
    Nn,
}

#[derive(Args, Debug)]
pub struct FitForceArgs {
    /// CSV (or tab- or semicolon-separated) with a header naming the columns `indentation` and
    /// `force` (or those given by --columns), `#` lines skipped; an optional column `segment`
    /// (approach/retract) selects the rows of --segment, else the curve is split at its largest
    /// indentation (before: approach, after: retract).
    #[arg(value_name = "DATA.csv")]
    data: PathBuf,
    /// Indenter geometry (the sphere: the cylinder's indentation needs a far-field reference).
    #[arg(long, value_parser = indenter_parser())]
    geometry: Indenter,
    /// Indenter radius R (m), e.g. 5e-6 for a 10 um colloidal probe.
    #[arg(long, value_name = "R", allow_hyphen_values = true, value_parser = parse_positive)]
    radius: f64,
    /// A start for the shear modulus mu (Pa) [default: from the Hertz linearisation of the
    /// data]; soft gels are ~1e2 to 1e5 Pa.
    #[arg(long = "shear-modulus-start", value_name = "MU", allow_hyphen_values = true,
          value_parser = parse_positive)]
    shear_modulus_start: Option<f64>,
    /// Poisson ratio nu in (-1, 0.5] of the reported Young's moduli E = 4 (1 - nu^2) mu
    /// [default 0.5: E = 3 mu].
    #[arg(long, value_name = "NU", allow_hyphen_values = true, value_parser = parse_finite)]
    poisson: Option<f64>,
    /// Fixed surface tension gamma (N/m; gels ~0.01 to 0.07); without it gamma is fitted.
    #[arg(long = "surface-tension", value_name = "G", allow_hyphen_values = true,
          value_parser = parse_positive)]
    surface_tension: Option<f64>,
    /// Fixed work of adhesion W (J/m^2, >= 0; 0 for an approach curve without adhesion);
    /// without it W is fitted.
    #[arg(long = "work-of-adhesion", value_name = "W", allow_hyphen_values = true,
          value_parser = parse_non_negative)]
    work_of_adhesion: Option<f64>,
    /// The segment to fit.
    #[arg(long, value_enum, default_value = "approach")]
    segment: SegmentArg,
    /// The indentation and force columns: header names or 1-based numbers, e.g.
    /// `--columns 2,3` or `--columns depth,load`.
    #[arg(long, value_name = "IND,FORCE")]
    columns: Option<String>,
    /// Unit of the indentation column.
    #[arg(long = "indentation-unit", value_enum, default_value = "m")]
    indentation_unit: LengthUnit,
    /// Unit of the force column.
    #[arg(long = "force-unit", value_enum, default_value = "N")]
    force_unit: ForceUnit,
    /// Write the data with the fitted forces and residuals of each model as CSV (SI units).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Also plot the data against the three fits, over the residuals, to FILE.svg and FILE.png
    /// (1920 px) beside it.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Overwrite existing output files.
    #[arg(long)]
    force: bool,
    /// Sinc step h of the solver behind the table.
    #[arg(long = "step", value_name = "H", allow_hyphen_values = true,
          value_parser = parse_step)]
    step: Option<f64>,
    /// Not supported: the force-indentation fit is on the half-space only (refused with a
    /// message; `fit --thickness` fits measured contact sizes on a layer).
    #[arg(
        long = "thickness",
        value_name = "T",
        hide = true,
        allow_hyphen_values = true
    )]
    thickness: Option<String>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

/// The CSV header of `fit-force --out`.
pub const HEADER: [&str; 10] = [
    "indentation",
    "force",
    "model_force",
    "residual",
    "contact_size",
    "in_contact",
    "hertz_force",
    "hertz_residual",
    "jkr_force",
    "jkr_residual",
];

/// `fit-force`.
pub fn fit_force_command(args: FitForceArgs) -> Result<()> {
    if let Some(t) = &args.thickness {
        anyhow::bail!(
            "invalid --thickness {t}: fit-force fits on the elastic half-space only (on a layer \
             the contact size of each force is not known beforehand, and T = t/l varies with \
             it); with measured contact sizes, `elastocap fit --thickness` fits on a layer"
        );
    }
    let name = args.data.display().to_string();
    // every output checked before the work
    let plot = PlotTarget::new(args.plot.as_deref())?;
    let [svg, png] = plot_files(&plot);
    let outputs = Outputs::plan(&[("--out", args.out.as_deref()), svg, png], args.force)?;
    if args.geometry != Indenter::Sphere {
        bail!(
            "invalid --geometry {}: fit-force fits the sphere only (the cylinder's 2-D \
             indentation is defined only relative to a far-field reference point)",
            args.geometry.name()
        );
    }
    if let Some(nu) = args.poisson {
        if !(nu > -1.0 && nu <= 0.5) {
            bail!("invalid --poisson {}: must be in (-1, 0.5]", human(nu));
        }
    }
    let mut columns = ForceColumns {
        indentation_scale: match args.indentation_unit {
            LengthUnit::M => 1.0,
            LengthUnit::Um => 1e-6,
            LengthUnit::Nm => 1e-9,
        },
        force_scale: match args.force_unit {
            ForceUnit::N => 1.0,
            ForceUnit::Un => 1e-6,
            ForceUnit::Nn => 1e-9,
        },
        ..ForceColumns::default()
    };
    if let Some(c) = &args.columns {
        let parts: Vec<&str> = c.split(',').map(str::trim).collect();
        if parts.len() != 2 || parts.iter().any(|p| p.is_empty()) {
            bail!(
                "invalid --columns '{c}': two columns, IND,FORCE (header names or 1-based \
                 numbers), e.g. --columns 2,3"
            );
        }
        columns.indentation = parts[0].to_string();
        columns.force = parts[1].to_string();
    }
    let segment = match args.segment {
        SegmentArg::Approach => CurveSegment::Approach,
        SegmentArg::Retract => CurveSegment::Retract,
    };
    let text = std::fs::read_to_string(&args.data)
        .with_context(|| format!("invalid DATA {name}: cannot read"))?;
    let data = read_force_data(&text, &name, &columns, segment).map_err(|e| {
        anyhow::anyhow!(e.to_string().replace(
            "(the segment flag matches no data)",
            "(--segment matches no data)"
        ))
    })?;
    let p_min = 3
        + usize::from(args.surface_tension.is_none())
        + usize::from(args.work_of_adhesion.is_none());
    if data.force.len() < p_min {
        bail!(
            "invalid {name}: {} data points in the {} segment; needs at least {p_min} to fit {} \
             parameters with standard errors",
            data.force.len(),
            segment.name(),
            p_min - 1
        );
    }
    let options = FitForceOptions {
        surface_tension: args.surface_tension,
        work_of_adhesion: args.work_of_adhesion,
        segment,
        shear_modulus_start: args.shear_modulus_start,
        poisson: args.poisson,
        step: args.step,
    };
    let mut table = ResponseTable::new(Indenter::Sphere, true, args.step);
    let spinner = crate::output::spinner("fitting");
    let r = fit_force_in(&mut table, args.radius, &data, &options);
    drop(spinner);
    let r = r.map_err(|e| anyhow::anyhow!(flag_names(&e.to_string())))?;
    for n in &r.notes {
        crate::output::errln!("note: {n}");
    }
    let fits: Vec<&ForceFit> = std::iter::once(&r.elastocapillary)
        .chain(r.hertz.as_ref())
        .chain(r.jkr.as_ref())
        .collect();
    for f in &fits {
        for w in &f.warnings {
            crate::output::errln!("warning: {} fit: {w}", f.model.name());
        }
    }
    let mut files: Vec<(&std::path::Path, Vec<u8>)> = Vec::new();
    if let Some(path) = &args.out {
        let other = |f: &Option<ForceFit>, i: usize| match f {
            Some(f) => [num(f.model_force[i]), num(f.residuals[i])],
            None => [String::new(), String::new()],
        };
        let e = &r.elastocapillary;
        let rows: Vec<Vec<String>> = (0..data.force.len())
            .map(|i| {
                let mut row = vec![
                    num(data.indentation[i]),
                    num(data.force[i]),
                    num(e.model_force[i]),
                    num(e.residuals[i]),
                    num(e.contact_size[i]),
                    (e.contact_size[i] > 0.0).to_string(),
                ];
                row.extend(other(&r.hertz, i));
                row.extend(other(&r.jkr, i));
                row
            })
            .collect();
        files.push((path, csv_document(&HEADER, &rows)?));
    }
    let drawn = match &plot {
        Some(target) => {
            let (lo, hi) = data
                .indentation
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &d| {
                    (a.min(d), b.max(d))
                });
            let grid: Vec<f64> = (0..400)
                .map(|k| lo + (hi - lo) * k as f64 / 399.0)
                .collect();
            let mut curves = Vec::new();
            for f in &fits {
                let p: ForceParameters = f.values;
                curves.push((
                    f.model.name(),
                    model_force(&mut table, args.radius, &p, segment, &grid)?,
                ));
            }
            Some(target.render(&fit_force_chart(&data, &r, &grid, &curves))?)
        }
        None => None,
    };
    let mut contents: Vec<(&std::path::Path, &[u8])> =
        files.iter().map(|(p, b)| (*p, b.as_slice())).collect();
    contents.extend(plot_contents(&plot, &drawn));
    outputs.commit(&contents)?;
    if let Some(target) = &plot {
        target.note();
    }
    if args.json {
        let mut doc = FitForceReport::new(&data, &r);
        doc.plot = plot.as_ref().map(|t| PlotFiles {
            svg: t.svg.display().to_string(),
            png: t.png.display().to_string(),
        });
        outln!("{}", report::to_json(&doc)?)?;
        return Ok(());
    }
    outln!(
        "elastocap: fit-force of {} points ({} segment, sphere, R = {:e} m)",
        data.force.len(),
        segment.name(),
        args.radius
    )?;
    let header: Vec<String> = fits
        .iter()
        .map(|f| format!("{:>26}", f.model.name()))
        .collect();
    outln!("  {:<20}{}", "", header.join(""))?;
    let nu = r.poisson;
    let cell = |f: &ForceFit, name: &str| -> String {
        let value = |n: &str| match n {
            "shear_modulus" => f.values.shear_modulus,
            "work_of_adhesion" => f.values.work_of_adhesion,
            "surface_tension" => f.values.surface_tension,
            _ => f.values.contact_point,
        };
        let text = match f.estimate(name) {
            Some(e) => format!("{:.5e} +- {:.1e}", e.value, e.standard_error),
            None if f.fixed.contains(&name) => format!("{:.5e} fixed", value(name)),
            None => format!("{:.1e} (model)", value(name)),
        };
        format!("{text:>26}")
    };
    for (label, key) in [
        ("shear_modulus", "shear_modulus"),
        ("surface_tension", "surface_tension"),
        ("work_of_adhesion", "work_of_adhesion"),
        ("contact_point", "contact_point"),
    ] {
        let cells: Vec<String> = fits.iter().map(|f| cell(f, key)).collect();
        outln!("  {label:<20}{}", cells.join(""))?;
    }
    let youngs: Vec<String> = fits
        .iter()
        .map(|f| {
            let e = f
                .estimate("shear_modulus")
                .map_or(0.0, |e| e.standard_error);
            format!(
                "{:>26}",
                format!(
                    "{:.5e} +- {:.1e}",
                    youngs_modulus(f.values.shear_modulus, nu),
                    youngs_modulus(e, nu)
                )
            )
        })
        .collect();
    outln!("  {:<20}{}", format!("youngs_modulus"), youngs.join(""))?;
    let stat = |label: &str, v: &dyn Fn(&ForceFit) -> String| -> Result<()> {
        let cells: Vec<String> = fits.iter().map(|f| format!("{:>26}", v(f))).collect();
        outln!("  {label:<20}{}", cells.join(""))?;
        Ok(())
    };
    stat("force rms (N)", &|f| format!("{:.3e}", f.rms))?;
    stat("force scatter (N)", &|f| format!("{:.3e}", f.force_scatter))?;
    stat("dof", &|f| f.dof.to_string())?;
    stat("AIC", &|f| format!("{:.2}", f.aic))?;
    stat("points in contact", &|f| f.in_contact.to_string())?;
    let mu = r.elastocapillary.values.shear_modulus;
    stat("mu bias", &|f| {
        if f.model.name() == "elastocapillary" {
            "-".into()
        } else {
            format!("{:+.2} %", 100.0 * (f.values.shear_modulus / mu - 1.0))
        }
    })?;
    outln!(
        "  (units: mu, E Pa; gamma N/m; W J/m^2; contact point m, in the data's indentation; \
         E = 4 (1 - nu^2) mu, nu = {nu})"
    )?;
    let e = &r.elastocapillary;
    let names: Vec<&str> = e.parameters.iter().map(|p| p.name).collect();
    outln!("  correlation ({})", names.join(", "))?;
    for row in &e.correlation {
        let cells: Vec<String> = row.iter().map(|c| format!("{c:+.4}")).collect();
        outln!("    {}", cells.join("  "))?;
    }
    for f in &fits {
        if !f.undetermined.is_empty() {
            outln!(
                "  undetermined ({})  {}",
                f.model.name(),
                f.undetermined.join(", ")
            )?;
        }
        for (a, b, rho) in &f.strong_correlations {
            outln!(
                "  strongly correlated ({}) {a}, {b} ({rho:.4})",
                f.model.name()
            )?;
        }
    }
    Ok(())
}

/// The library's parameter names with the command's flags beside them.
fn flag_names(message: &str) -> String {
    message
        .replace("R (indenter radius, m)", "--radius (indenter radius, m)")
        .replace("nu (Poisson ratio)", "--poisson (Poisson ratio)")
        .replace(
            "gamma (surface tension, N/m)",
            "--surface-tension (surface tension, N/m)",
        )
        .replace(
            "W (work of adhesion, J/m^2)",
            "--work-of-adhesion (work of adhesion, J/m^2)",
        )
        .replace(
            "mu start (shear modulus, Pa)",
            "--shear-modulus-start (shear modulus, Pa)",
        )
}
