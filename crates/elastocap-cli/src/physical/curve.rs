//! `curve`: the load against contact size and indentation, as CSV and optionally a plot.

use super::args::{MaterialArgs, PhysicalOptionsArgs};
use crate::args::parse_positive;
use crate::output::{
    csv_document, num, plot_contents, plot_files, progress_reporter, report_progress, write_stdout,
    Outputs, PlotTarget,
};
use anyhow::Result;
use clap::Args;
use elastocap::physical::{load_curve_threaded, CurveOptions};
use elastocap_figures::physical::curve_chart;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct CurveArgs {
    #[command(flatten)]
    material: MaterialArgs,
    #[command(flatten)]
    options: PhysicalOptionsArgs,
    /// Write the CSV here (default, or `-`: standard output).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Overwrite an existing output file.
    #[arg(long)]
    force: bool,
    /// Number of log-spaced contact sizes (the pull-off points are added).
    #[arg(long, value_name = "N", default_value_t = 121, allow_hyphen_values = true,
          value_parser = clap::value_parser!(u32).range(2..=100_000))]
    points: u32,
    /// Smallest contact size (m); default l_c/30 (l_c: pull-off size under load control).
    #[arg(long = "size-min", value_name = "L", allow_hyphen_values = true,
          value_parser = parse_positive)]
    size_min: Option<f64>,
    /// Largest contact size (m); default twice the zero-load contact size.
    #[arg(long = "size-max", value_name = "L", allow_hyphen_values = true,
          value_parser = parse_positive)]
    size_max: Option<f64>,
    /// Also plot the load against contact size and against indentation (stable branch solid,
    /// unstable dashed, pull-off points marked) to FILE.svg and FILE.png (1920 px) beside it.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Worker threads (results do not depend on it).
    #[arg(long, value_name = "N", default_value_t = 1, allow_hyphen_values = true,
          value_parser = clap::value_parser!(u32).range(1..=256))]
    threads: u32,
}

/// `curve`.
pub fn curve(mut args: CurveArgs) -> Result<()> {
    // `--out -`: standard output, as without the flag
    args.out = crate::output::stdout_dash("--out", args.out.take(), false)?;
    // every output checked before the work
    let plot = PlotTarget::new(args.plot.as_deref())?;
    let [svg, png] = plot_files(&plot);
    let outputs = Outputs::plan(&[("--out", args.out.as_deref()), svg, png], args.force)?;
    let (m, _) = args.material.material()?;
    let ind = args.material.indenter();
    let opts = args.options.options(args.material.poisson);
    // the contacts of the curve are independent: on --threads, with a bar on a terminal
    let bar = progress_reporter("points");
    let c = load_curve_threaded(
        ind,
        &m,
        &CurveOptions {
            size_min: args.size_min,
            size_max: args.size_max,
            points: args.points as usize,
        },
        &opts,
        args.threads as usize,
        &|done, total| report_progress(&bar, done, total),
    );
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    // a size range the family refuses: named by the flags the user typed
    let given: Vec<String> = [("--size-min", args.size_min), ("--size-max", args.size_max)]
        .iter()
        .filter_map(|(flag, v)| v.map(|v| format!("{flag} {v}")))
        .collect();
    let c = c.map_err(|e| match &e {
        elastocap::Error::InvalidParameter { name, .. }
            if [
                elastocap::physical::CONTACT_SIZE,
                elastocap::physical::SMALLEST_CONTACT_SIZE,
            ]
            .contains(name)
                && !given.is_empty() =>
        {
            anyhow::Error::new(e).context(given.join(" "))
        }
        _ => e.into(),
    })?;
    let largest = c.points.iter().map(|p| p.contact_size).fold(0.0, f64::max);
    if let Some(w) = m.contact_size_warning(largest) {
        crate::output::errln!("warning: at the largest contact of the curve, {w}");
    }
    let header = [
        "contact_size",
        "indentation",
        "load",
        "S",
        "A",
        "F",
        "load_error",
        "indentation_error",
        "load_control",
        "displacement_control",
        "regime",
        "marker",
    ];
    let rows: Vec<Vec<String>> = c
        .points
        .iter()
        .map(|p| {
            let marker = if c
                .pull_off_load
                .is_some_and(|q| q.contact_size == p.contact_size)
            {
                "pull_off_load"
            } else if c
                .pull_off_displacement
                .is_some_and(|q| q.contact_size == p.contact_size)
            {
                "pull_off_displacement"
            } else {
                ""
            };
            vec![
                num(p.contact_size),
                num(p.indentation),
                num(p.load),
                num(p.tension_number),
                num(p.adhesion_number),
                num(p.load_number),
                num(p.load_error),
                num(p.indentation_error),
                elastocap::physical::stability_name(p.stable_load_control).to_string(),
                p.stable_displacement_control
                    .map(elastocap::physical::stability_name)
                    .unwrap_or("undefined")
                    .to_string(),
                p.regime.name().to_string(),
                marker.to_string(),
            ]
        })
        .collect();
    let doc = csv_document(&header, &rows)?;
    let drawn = plot
        .as_ref()
        .map(|t| t.render(&curve_chart(ind, &m, &opts, &c)))
        .transpose()?;
    let mut files = plot_contents(&plot, &drawn);
    if let Some(path) = &args.out {
        files.insert(0, (path, &doc));
    }
    outputs.commit(&files)?;
    match &args.out {
        Some(path) => {
            crate::output::errln!("note: wrote {} points to {}", rows.len(), path.display())
        }
        None => write_stdout(&doc)?,
    }
    if let Some(target) = &plot {
        target.note();
    }
    Ok(())
}
