//! `pulloff` (one pull-off force) and `pulloff-sweep` (against omega, universal curve).

use super::args::{ControlArg, MaterialArgs, PhysicalOptionsArgs};
use crate::args::{human, indenter_parser, parse_positive, parse_step};
use crate::output::{
    csv_document, num, outln, plot_contents, plot_files, progress_bar, write_stdout, Outputs,
    PlotTarget,
};
use anyhow::{bail, Result};
use clap::{Args, ValueEnum};
use elastocap::physical::{pull_off, pull_off_against_omega_on, Control, Indenter, ScaledLayer};
use elastocap::report::{self, PullOffReport};
use elastocap_figures::physical::{sweep_chart_on, SweepCurve};
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct PulloffArgs {
    #[command(flatten)]
    material: MaterialArgs,
    /// Load control (minimum of f) or displacement control (minimum of delta).
    #[arg(long, value_enum, default_value = "load")]
    control: ControlArg,
    #[command(flatten)]
    options: PhysicalOptionsArgs,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
pub struct SweepArgs {
    /// Indenter geometry.
    #[arg(long, value_parser = indenter_parser())]
    geometry: Indenter,
    /// Load or displacement control, or both (then the CSV has a last column `control`).
    #[arg(long, value_enum, default_value = "load")]
    control: SweepControlArg,
    /// Smallest omega.
    #[arg(long = "omega-min", value_name = "OMEGA", default_value_t = 1e-4,
          allow_hyphen_values = true, value_parser = parse_positive)]
    omega_min: f64,
    /// Largest omega.
    #[arg(long = "omega-max", value_name = "OMEGA", default_value_t = 1e4,
          allow_hyphen_values = true, value_parser = parse_positive)]
    omega_max: f64,
    /// Number of log-spaced omega.
    #[arg(long, value_name = "N", default_value_t = 33, allow_hyphen_values = true,
          value_parser = clap::value_parser!(u32).range(1..=10_000))]
    points: u32,
    /// Cylinder under displacement control: the reference length in units of
    /// l_* = (16WR^2/(pi mu))^(1/3).
    #[arg(long = "reference-ratio", value_name = "L/l*", allow_hyphen_values = true,
          value_parser = parse_positive)]
    reference_ratio: Option<f64>,
    /// An elastic layer on a rigid base instead of the half-space, of thickness t in units of
    /// l_* (the reference of --reference-ratio): on a layer the universal curve depends on
    /// omega and t/l_* (docs/layers.md). f_JKR stays the half-space JKR force. Every pull-off is
    /// solved (seconds each; --threads helps).
    #[arg(long = "thickness-ratio", value_name = "t/l*", allow_hyphen_values = true,
          value_parser = parse_positive)]
    thickness_ratio: Option<f64>,
    /// The layer's interface with its base: bonded (no slip, default) or sliding
    /// (frictionless). Needs --thickness-ratio.
    #[arg(long, value_name = "BASE", requires = "thickness_ratio",
          value_parser = crate::args::base_parser())]
    base: Option<elastocap::model::layer::Base>,
    /// Poisson ratio nu of the layer, in [0, 0.49] or exactly 0.5 (default 0.5,
    /// incompressible). Needs --thickness-ratio.
    #[arg(
        long,
        value_name = "NU",
        requires = "thickness_ratio",
        allow_hyphen_values = true
    )]
    poisson: Option<f64>,
    /// Sinc step h of the solver (default: 0.3 cylinder, 0.2 sphere, read from the precomputed
    /// tables of the solver; given, even the default value, every contact is solved directly).
    #[arg(long = "step", value_name = "H", allow_hyphen_values = true,
          value_parser = parse_step)]
    step: Option<f64>,
    /// Write the CSV here (default, or `-`: standard output).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Overwrite existing output files.
    #[arg(long)]
    force: bool,
    /// Also plot f_c/f_JKR against omega (log axis; every computed control) to FILE.svg and
    /// FILE.png (1920 px) beside it.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Worker threads over the values of omega (the output does not depend on it).
    #[arg(long, value_name = "N", default_value_t = 1, allow_hyphen_values = true,
          value_parser = clap::value_parser!(u32).range(1..=256))]
    threads: u32,
}

/// The control(s) of a pull-off sweep.
#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum SweepControlArg {
    /// Imposed load.
    Load,
    /// Imposed displacement.
    Displacement,
    /// Both (the cylinder's displacement control only with --reference-ratio).
    Both,
}

/// `pulloff`.
pub fn pulloff(args: PulloffArgs) -> Result<()> {
    let (m, material) = args.material.material()?;
    let ind = args.material.indenter();
    let opts = args.options.options(args.material.poisson);
    // one long computation (seconds on a layer): a spinner on a terminal
    let spinner = crate::output::spinner("pull-off");
    let p = pull_off(ind, &m, args.control.control(), &opts);
    drop(spinner);
    let p = p?;
    if let Some(w) = m.contact_size_warning(p.contact_size) {
        crate::output::errln!("warning: {w}");
    }
    if p.liquid_asymptote {
        crate::output::errln!(
            "note: the pull-off lies beyond S = 1e6 (contact size {:e} m): its load is from the \
             liquid asymptote of the solver (error bound included)",
            p.contact_size
        );
    }
    if args.json {
        let doc = PullOffReport::new(ind, &material, &m, &opts, &p);
        outln!("{}", report::to_json(&doc)?)?;
    } else {
        outln!(
            "elastocap: {} pull-off under {} control (omega = {:.6e})",
            ind.name(),
            p.control.name(),
            p.omega
        )?;
        if opts.layer.is_some() {
            outln!("  substrate: {}", super::contact::substrate_line(&opts))?;
        }
        outln!(
            "  pull-off force        {:.12e} {} +- {:.1e} (relative {:.1e})",
            p.force,
            ind.load_unit(),
            p.force_error,
            p.force_error / p.force.abs()
        )?;
        outln!(
            "  contact size          {:.10e} m +- {:.1e}",
            p.contact_size,
            p.contact_size_error
        )?;
        outln!(
            "  JKR (load control)    {:.12e} {}   ratio {:.10}",
            p.jkr_force,
            ind.load_unit(),
            p.force / p.jkr_force.abs()
        )?;
        outln!(
            "  S = {:.6e}, A = {:.6e}, F = {:.10e}",
            p.tension_number,
            p.adhesion_number,
            p.load_number
        )?;
    }
    Ok(())
}

/// `pulloff-sweep`.
pub fn sweep(mut args: SweepArgs) -> Result<()> {
    // `--out -`: standard output, as without the flag
    args.out = crate::output::stdout_dash("--out", args.out.take(), false)?;
    let (lo, hi) = elastocap::physical::OMEGA_RANGE;
    for (flag, w) in [
        ("--omega-min", args.omega_min),
        ("--omega-max", args.omega_max),
    ] {
        if !(lo..=hi).contains(&w) {
            bail!(
                "invalid {flag} {}: must be in [{}, {}] (the range of the elastocapillary number \
                 omega)",
                human(w),
                elastocap::format::number(lo),
                elastocap::format::number(hi)
            );
        }
    }
    let layer = match args.thickness_ratio {
        None => None,
        Some(ratio) => {
            let poisson = args.poisson.unwrap_or(0.5);
            if let Err(e) = elastocap::model::layer::check_poisson(poisson) {
                bail!("invalid --poisson {}: {e}", human(poisson));
            }
            Some(ScaledLayer {
                thickness_ratio: ratio,
                base: args.base.unwrap_or(elastocap::model::layer::Base::Bonded),
                poisson,
            })
        }
    };
    if args.omega_min > args.omega_max {
        bail!(
            "invalid --omega-min {} > --omega-max {}: need omega-min <= omega-max",
            human(args.omega_min),
            human(args.omega_max)
        );
    }
    // every output checked before the work
    let plot = PlotTarget::new(args.plot.as_deref())?;
    let [svg, png] = plot_files(&plot);
    let outputs = Outputs::plan(&[("--out", args.out.as_deref()), svg, png], args.force)?;
    let ind = args.geometry;
    let cylinder_without_reference = ind == Indenter::Cylinder && args.reference_ratio.is_none();
    let controls = match args.control {
        SweepControlArg::Load => vec![Control::Load],
        SweepControlArg::Displacement => vec![Control::Displacement],
        SweepControlArg::Both if cylinder_without_reference => {
            crate::output::errln!(
                "note: --control both: the cylinder's displacement control is skipped (it needs \
                 --reference-ratio L/l*)"
            );
            vec![Control::Load]
        }
        SweepControlArg::Both => vec![Control::Load, Control::Displacement],
    };
    if controls == [Control::Displacement] && cylinder_without_reference {
        bail!(
            "invalid --control displacement for the cylinder: needs --reference-ratio L/l* (the \
             2-D indentation is defined only relative to a far-field point at distance L)"
        );
    }
    let both = args.control == SweepControlArg::Both;
    let omegas = elastocap::log_space(args.omega_min, args.omega_max, args.points as usize);
    let mut header = vec![
        "omega",
        "pull_off_ratio",
        "pull_off_ratio_error",
        "contact_size_ratio",
        "S",
        "A",
        "liquid_asymptote",
        "status",
    ];
    if both {
        header.push("control");
    }
    // every (control, omega) pull-off is independent: on --threads, results in order, with a
    // progress bar on a terminal
    let tasks: Vec<(Control, f64)> = controls
        .iter()
        .flat_map(|&c| omegas.iter().map(move |&w| (c, w)))
        .collect();
    let bar = progress_bar(tasks.len(), "omega");
    let results = elastocap::numerics::parallel::map_in_order(
        &tasks,
        args.threads as usize,
        |&(control, w)| {
            pull_off_against_omega_on(ind, control, w, args.reference_ratio, args.step, layer)
        },
        &|n| {
            if let Some(b) = &bar {
                b.set_position(n as u64);
            }
        },
    );
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let mut rows = Vec::new();
    let mut curves: Vec<SweepCurve> = Vec::new();
    for (&(control, w), result) in tasks.iter().zip(results) {
        if curves.last().is_none_or(|c| c.control != control) {
            curves.push(SweepCurve {
                control,
                points: Vec::new(),
            });
        }
        let mut row = match &result {
            Ok(p) => {
                // canonical material: l_* = gamma/omega = 0.1 omega^{1/2}
                let l_star = 0.1 * w.sqrt();
                vec![
                    num(w),
                    num(p.force / p.jkr_force.abs()),
                    num(p.force_error / p.jkr_force.abs()),
                    num(p.contact_size / l_star),
                    num(p.tension_number),
                    num(p.adhesion_number),
                    p.liquid_asymptote.to_string(),
                    "ok".into(),
                ]
            }
            Err(e) => vec![
                num(w),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
                e.to_string().replace(',', ";"),
            ],
        };
        if both {
            row.push(control.name().to_string());
        }
        rows.push(row);
        if let Some(c) = curves.last_mut() {
            c.points.push((w, result.ok()));
        }
    }
    let doc = csv_document(&header, &rows)?;
    let drawn = plot
        .as_ref()
        .map(|t| {
            let substrate = layer.map(|l| {
                format!(
                    "on a {} layer of thickness $t$ = {} $ℓ$_{{*}}, $ν$ = {} (the references \
                     are the half-space's)",
                    l.base.name(),
                    human(l.thickness_ratio),
                    human(l.poisson)
                )
            });
            t.render(&sweep_chart_on(
                ind,
                args.reference_ratio,
                substrate.as_deref(),
                &curves,
            ))
        })
        .transpose()?;
    let mut files = plot_contents(&plot, &drawn);
    if let Some(path) = &args.out {
        files.insert(0, (path, &doc));
    }
    outputs.commit(&files)?;
    if args.out.is_none() {
        write_stdout(&doc)?;
    }
    if let Some(target) = &plot {
        target.note();
    }
    Ok(())
}
