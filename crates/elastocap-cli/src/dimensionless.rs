//! The dimensionless commands: `cylinder`, `sphere` (one contact for one S) and `sweep` (a
//! table over log-spaced S), in the paper's variables S, A, F.

use crate::args::{human, parse_tension, GivenArgs, LayerArgs, ResolutionArgs, Scaled};
use crate::output::{csv_document, num, outln, progress_bar, write_stdout, Outputs};
use anyhow::{bail, Result};
use clap::{Args, Subcommand};
use elastocap::report::{self, SolutionReport};
use elastocap::{Condition, Geometry, Indenter, Model, Problem, Solution, SolverOptions};
use std::path::PathBuf;

#[derive(Subcommand, Debug)]
pub enum SweepGeometry {
    /// Sweep the cylinder.
    Cylinder(Scaled<SweepArgs, false>),
    /// Sweep the sphere.
    Sphere(Scaled<SweepArgs, true>),
}

#[derive(Args, Debug)]
/// The arguments of `cylinder` and `sphere` (the help of S, A, F per geometry: [`Scaled`]).
pub struct SolveArgs {
    /// Surface tension number S = πγ/(2μℓ), in [1e-6, 1e6].
    #[arg(short = 'S', long = "tension", value_name = "S", allow_hyphen_values = true,
          value_parser = parse_tension)]
    tension: f64,
    #[command(flatten)]
    given: GivenArgs,
    #[command(flatten)]
    layer: LayerArgs,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
    /// Write the profile X, H, u, H'', stress (inside and outside) with error estimates as CSV.
    #[arg(long, value_name = "FILE.csv")]
    profile: Option<PathBuf>,
    /// Number of profile points (does not change the solver's resolution).
    #[arg(long, value_name = "N", default_value_t = 401, allow_hyphen_values = true,
          value_parser = clap::value_parser!(u32).range(2..=1_000_000))]
    points: u32,
    /// Overwrite existing output files.
    #[arg(long)]
    force: bool,
    #[command(flatten)]
    resolution: ResolutionArgs,
}

#[derive(Args, Debug)]
pub struct SweepArgs {
    #[command(flatten)]
    given: GivenArgs,
    #[command(flatten)]
    layer: LayerArgs,
    /// Smallest S, in [1e-6, 1e6].
    #[arg(long = "tension-min", value_name = "S", allow_hyphen_values = true,
          value_parser = parse_tension)]
    tension_min: f64,
    /// Largest S, in [1e-6, 1e6] and ≥ --tension-min.
    #[arg(long = "tension-max", value_name = "S", allow_hyphen_values = true,
          value_parser = parse_tension)]
    tension_max: f64,
    /// Number of log-spaced values of S.
    #[arg(long, value_name = "N", allow_hyphen_values = true,
          value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    points: u32,
    /// Write the CSV here (default, or `-`: standard output).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Overwrite an existing output file.
    #[arg(long)]
    force: bool,
    /// Worker threads (results do not depend on it).
    #[arg(long, value_name = "N", default_value_t = 1, allow_hyphen_values = true,
          value_parser = clap::value_parser!(u32).range(1..=256))]
    threads: u32,
    #[command(flatten)]
    resolution: ResolutionArgs,
}

fn options<G: Geometry>(geometry: &G, r: &ResolutionArgs) -> SolverOptions {
    SolverOptions::with_step(r.step.unwrap_or_else(|| geometry.default_step()))
}

/// `cylinder` / `sphere`: one solution, as a table or JSON, optionally the profile as CSV.
pub fn contact(indenter: Indenter, args: SolveArgs) -> Result<()> {
    let geometry = Model {
        indenter,
        substrate: args.layer.substrate()?,
    };
    let outputs = Outputs::plan(&[("--profile", args.profile.as_deref())], args.force)?;
    let condition = args.given.condition();
    let problem = Problem::new(geometry, args.tension, condition)?;
    let opts = options(&geometry, &args.resolution);
    let sol = elastocap::solve(&problem, &opts)?;
    if let Some(path) = &args.profile {
        let doc = profile_csv(&sol, args.points as usize)?;
        outputs.commit(&[(path, &doc)])?;
    }
    if args.json {
        let mut doc = SolutionReport::new(&sol);
        doc.profile = args.profile.as_ref().map(|p| p.display().to_string());
        outln!("{}", report::to_json(&doc)?)?;
    } else {
        print_table(&sol)?;
    }
    Ok(())
}

/// The profile CSV of a `cylinder` / `sphere` solve (what `--profile FILE` writes), on
/// standard output: `elastocap serve`'s `/api/v1/{cylinder,sphere}/profile`.
pub fn profile(indenter: Indenter, args: SolveArgs) -> Result<()> {
    let geometry = Model {
        indenter,
        substrate: args.layer.substrate()?,
    };
    let problem = Problem::new(geometry, args.tension, args.given.condition())?;
    let sol = elastocap::solve(&problem, &options(&geometry, &args.resolution))?;
    write_stdout(&profile_csv(&sol, args.points as usize)?)?;
    Ok(())
}

fn print_table<G: Geometry>(sol: &Solution<G>) -> Result<()> {
    let (a_note, f_note) = match sol.given {
        Condition::Adhesion(_) => ("(given)", "(computed)"),
        Condition::Load(_) => ("(computed)", "(given)"),
    };
    let equation = sol.geometry.equation();
    outln!("elastocap: {}, {equation}", sol.geometry.name())?;
    if let elastocap::Substrate::Layer {
        thickness,
        base,
        poisson,
    } = sol.geometry.substrate()
    {
        outln!(
            "  T  thickness number t/l     {:<22} (given; {base} base, nu = {})",
            thickness,
            human(poisson)
        )?;
    }
    outln!("  S  surface tension number   {:<22} (given)", sol.tension)?;
    outln!(
        "  A  adhesion number          {:<22} {a_note}",
        sol.adhesion
    )?;
    outln!("  F  load / Hertz load        {:<22} {f_note}", sol.load)?;
    outln!("  u(1+) = 1 - A               {:<22}", sol.edge_slope())?;
    outln!(
        "  indentation  -H(0)          {:<22} (gauge: {})",
        sol.indentation(),
        sol.height_gauge()
    )?;
    outln!(
        "  error estimate              {:<22.3e} (absolute, of the computed number)",
        sol.error_estimate
    )?;
    outln!("  unknowns                    {}", sol.unknowns())?;
    Ok(())
}

fn profile_csv<G: Geometry>(sol: &Solution<G>, points: usize) -> Result<Vec<u8>> {
    let header = [
        "X",
        "X_minus_1",
        "region",
        "H",
        "u",
        "H2",
        "stress",
        "H_error",
        "u_error",
        "H2_error",
        "stress_error",
    ];
    let rows: Vec<Vec<String>> = sol
        .profile(points)
        .iter()
        .map(|p| {
            let e = sol.evaluate_error(p);
            vec![
                num(p.x),
                num(p.gap),
                if p.x < 1.0 { "inside" } else { "outside" }.to_string(),
                num(p.height),
                num(p.slope),
                num(p.curvature),
                num(p.stress),
                num(e.height),
                num(e.slope),
                num(e.curvature),
                num(e.stress),
            ]
        })
        .collect();
    csv_document(&header, &rows)
}

/// `sweep cylinder` / `sweep sphere`: the solutions over log-spaced S as CSV.
pub fn sweep(indenter: Indenter, mut args: SweepArgs) -> Result<()> {
    // `--out -`: standard output, as without the flag
    args.out = crate::output::stdout_dash("--out", args.out.take(), false)?;
    let geometry = Model {
        indenter,
        substrate: args.layer.substrate()?,
    };
    if args.tension_min > args.tension_max {
        bail!(
            "invalid --tension-min {} > --tension-max {}: need tension-min <= tension-max",
            human(args.tension_min),
            human(args.tension_max)
        );
    }
    // fail before the work, not after it
    let outputs = Outputs::plan(&[("--out", args.out.as_deref())], args.force)?;
    let tensions = elastocap::log_space(args.tension_min, args.tension_max, args.points as usize);
    let bar = progress_bar(tensions.len(), "S");
    let progress = |n: usize| {
        if let Some(b) = &bar {
            b.set_position(n as u64);
        }
    };
    let rows = elastocap::sweep(
        geometry,
        &tensions,
        args.given.condition(),
        &options(&geometry, &args.resolution),
        args.threads as usize,
        &progress,
    )?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let header = [
        "S",
        "A",
        "F",
        "error_estimate",
        "u_edge",
        "indentation",
        "unknowns",
        "indentation_error",
    ];
    let table: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            vec![
                num(r.tension),
                num(r.adhesion),
                num(r.load),
                num(r.error_estimate),
                num(1.0 - r.adhesion),
                num(r.indentation),
                r.unknowns.to_string(),
                num(r.indentation_error),
            ]
        })
        .collect();
    let doc = csv_document(&header, &table)?;
    match &args.out {
        Some(path) => outputs.commit(&[(path, &doc)])?,
        None => {
            write_stdout(&doc)?;
        }
    }
    Ok(())
}
