//! `force-curve`: the force against the indentation on every branch, as CSV, JSON and a plot
//! (library: `elastocap::physical::force_curve`).

use super::args::{ModulusArgs, PhysicalOptionsArgs};
use crate::args::{human, indenter_parser, parse_finite, parse_non_negative, parse_positive};
use crate::output::{
    csv_document, num, outln, plot_contents, plot_files, progress_reporter, report_progress,
    write_stdout, Outputs, PlotTarget,
};
use anyhow::Result;
use clap::Args;
use elastocap::physical::{
    force_curve_threaded, stability_name, ForceCurveOptions, Indenter, MaterialSpec,
};
use elastocap::report::{self, ForceCurveReport, PlotFiles};
use elastocap_figures::physical::force_curve_chart;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct ForceCurveArgs {
    /// Indenter geometry (the cylinder needs --reference-length or --thickness).
    #[arg(long, value_parser = indenter_parser())]
    geometry: Indenter,
    /// Indenter radius R (m).
    #[arg(long, value_name = "R", allow_hyphen_values = true, value_parser = parse_positive)]
    radius: f64,
    #[command(flatten)]
    modulus: ModulusArgs,
    /// Poisson ratio nu in (-1, 0.5], with --youngs-modulus (default 0.5: incompressible).
    #[arg(long, value_name = "NU", allow_hyphen_values = true, requires = "youngs_modulus",
          value_parser = parse_finite)]
    poisson: Option<f64>,
    /// Surface tension gamma of the solid (N/m).
    #[arg(long = "surface-tension", value_name = "G", allow_hyphen_values = true,
          value_parser = parse_positive)]
    surface_tension: f64,
    /// Work of adhesion W = gamma (1 + cos theta) (J/m^2), 0 <= W <= 2 gamma (0: no adhesion,
    /// Hertz with surface tension).
    #[arg(long = "work-of-adhesion", value_name = "W", allow_hyphen_values = true,
          value_parser = parse_non_negative)]
    work_of_adhesion: f64,
    #[command(flatten)]
    options: PhysicalOptionsArgs,
    /// Smallest indentation (m; negative: the indenter above the undisturbed surface).
    #[arg(long = "indentation-min", value_name = "D", allow_hyphen_values = true,
          value_parser = parse_finite)]
    indentation_min: f64,
    /// Largest indentation (m), above --indentation-min.
    #[arg(long = "indentation-max", value_name = "D", allow_hyphen_values = true,
          value_parser = parse_finite)]
    indentation_max: f64,
    /// Number of equally spaced indentations from --indentation-min to --indentation-max.
    #[arg(long, value_name = "N", default_value_t = 101, allow_hyphen_values = true,
          value_parser = clap::value_parser!(u32).range(2..=100_000))]
    points: u32,
    /// Write the CSV here (default, or `-`: standard output, unless --json).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Overwrite existing output files.
    #[arg(long)]
    force: bool,
    /// Also plot the force against the indentation (branches by stability, pull-off and
    /// jump-in points marked) to FILE.svg and FILE.png (1920 px) beside it.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Print one JSON object (the curve, its marks and notes) instead of the CSV on standard
    /// output.
    #[arg(long)]
    json: bool,
    /// Worker threads (results do not depend on it).
    #[arg(long, value_name = "N", default_value_t = 1, allow_hyphen_values = true,
          value_parser = clap::value_parser!(u32).range(1..=256))]
    threads: u32,
}

/// The CSV header of `force-curve`.
pub const HEADER: [&str; 16] = [
    "indentation",
    "force",
    "force_error",
    "contact_size",
    "contact_size_error",
    "load_error",
    "indentation_error",
    "stiffness",
    "S",
    "A",
    "F",
    "segment",
    "load_control",
    "displacement_control",
    "regime",
    "marker",
];

/// `force-curve`.
pub fn force_curve_command(mut args: ForceCurveArgs) -> Result<()> {
    // `--out -`: standard output, as without the flag
    args.out = crate::output::stdout_dash("--out", args.out.take(), args.json)?;
    // every output checked before the work
    let plot = PlotTarget::new(args.plot.as_deref())?;
    let [svg, png] = plot_files(&plot);
    let outputs = Outputs::plan(&[("--out", args.out.as_deref()), svg, png], args.force)?;
    if let (Some(nu), Some(_)) = (args.poisson, args.modulus.shear_modulus) {
        anyhow::bail!(
            "invalid --poisson {}: only with --youngs-modulus (with --shear-modulus the solid is \
             described by mu alone)",
            human(nu)
        );
    }
    let spec = MaterialSpec {
        radius: args.radius,
        shear_modulus: args.modulus.shear_modulus,
        youngs_modulus: args.modulus.youngs_modulus,
        poisson: args.poisson,
        surface_tension: args.surface_tension,
        work_of_adhesion: args.work_of_adhesion,
    };
    let (m, material) = spec.resolve_allowing_no_adhesion()?;
    if let Some(w) = m.small_slope_warning() {
        crate::output::errln!("warning: {w}");
    }
    let ind = args.geometry;
    let opts = args.options.options(args.poisson);
    if ind == Indenter::Cylinder && opts.reference_length.is_none() && opts.layer.is_none() {
        anyhow::bail!(
            "the cylinder's force-indentation curve needs --reference-length L (m) or \
             --thickness: the 2-D indentation grows like (f/(2 pi mu)) ln(L/l) and is defined \
             only relative to a far-field point at a fixed distance L, at least 10 times the \
             largest contact"
        );
    }
    // the contacts at the indentations are independent: on --threads, with a bar on a terminal
    let bar = progress_reporter("points");
    let c = force_curve_threaded(
        ind,
        &m,
        &ForceCurveOptions {
            indentation_min: args.indentation_min,
            indentation_max: args.indentation_max,
            points: args.points as usize,
        },
        &opts,
        args.threads as usize,
        &|done, total| report_progress(&bar, done, total),
    );
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let c = c.map_err(|e| anyhow::anyhow!(flag_names(&e.to_string())))?;
    for n in &c.notes {
        crate::output::errln!("note: {n}");
    }
    let largest = c.points.iter().map(|p| p.contact_size).fold(0.0, f64::max);
    if let Some(w) = m.contact_size_warning(largest) {
        crate::output::errln!("warning: at the largest contact of the curve, {w}");
    }
    if c.points.is_empty() {
        crate::output::errln!(
            "warning: no contact of the solver's range has an indentation in [{}, {}] m",
            human(args.indentation_min),
            human(args.indentation_max)
        );
    }
    // the rows: the points, with the marks in the requested range inserted by contact size
    let mut rows: Vec<(f64, Vec<String>)> = c
        .points
        .iter()
        .map(|p| {
            (
                p.contact_size,
                vec![
                    num(p.indentation),
                    num(p.force),
                    num(p.force_error),
                    num(p.contact_size),
                    num(p.contact_size_error),
                    num(p.load_error),
                    num(p.indentation_error),
                    num(p.stiffness),
                    num(p.tension_number),
                    num(p.adhesion_number),
                    num(p.load_number),
                    p.segment.to_string(),
                    stability_name(p.stable_load_control).to_string(),
                    stability_name(p.stable_displacement_control).to_string(),
                    p.regime.name().to_string(),
                    String::new(),
                ],
            )
        })
        .collect();
    for mk in c.marks.iter().filter(|m| m.in_range) {
        let Some(d) = mk.indentation else { continue };
        let mut row = vec![String::new(); HEADER.len()];
        row[0] = num(d);
        row[1] = num(mk.force);
        row[2] = num(mk.force_error);
        row[3] = num(mk.contact_size);
        row[4] = num(mk.contact_size_error);
        row[6] = mk.indentation_error.map(num).unwrap_or_default();
        row[15] = mk.kind.to_string();
        rows.push((mk.contact_size, row));
    }
    // stable: points before marks at the same contact size
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    let rows: Vec<Vec<String>> = rows.into_iter().map(|r| r.1).collect();
    let doc = csv_document(&HEADER, &rows)?;
    let drawn = plot
        .as_ref()
        .map(|t| t.render(&force_curve_chart(ind, &m, &opts, &c)))
        .transpose()?;
    let mut files = plot_contents(&plot, &drawn);
    if let Some(path) = &args.out {
        files.insert(0, (path, &doc));
    }
    outputs.commit(&files)?;
    if let Some(path) = &args.out {
        crate::output::errln!(
            "note: wrote {} points and {} marks to {}",
            c.points.len(),
            rows.len() - c.points.len(),
            path.display()
        );
    }
    if let Some(target) = &plot {
        target.note();
    }
    if args.json {
        let mut report = ForceCurveReport::new(ind, &material, &m, &opts, &c);
        report.plot = plot.as_ref().map(|t| PlotFiles {
            svg: t.svg.display().to_string(),
            png: t.png.display().to_string(),
        });
        outln!("{}", report::to_json(&report)?)?;
    } else if args.out.is_none() {
        write_stdout(&doc)?;
    }
    Ok(())
}

/// The library's parameter names with the command's flags beside them.
fn flag_names(message: &str) -> String {
    message
        .replace(
            "delta_min (smallest indentation, m)",
            "--indentation-min (smallest indentation, m)",
        )
        .replace(
            "delta_max (largest indentation, m)",
            "--indentation-max (largest indentation, m)",
        )
        .replace("points (number of indentations)", "--points")
        .replace("above delta_min =", "above --indentation-min =")
}
