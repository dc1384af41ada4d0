//! `elastocap`: the command-line interface. Thin: it parses, validates, calls the library, and
//! writes JSON, CSV or a readable table.

mod output;
mod physical_cli;

use anyhow::{bail, Result};
use clap::{Args, Parser, Subcommand};
use elastocap::problem::{ADHESION_RANGE, LOAD_LIMIT, TENSION_RANGE};
use elastocap::{Condition, Cylinder, Geometry, Problem, Solution, SolverOptions, Sphere};
use output::{csv_document, num, write_atomic};
use serde_json::json;
use std::io::IsTerminal;
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(
    name = "elastocap",
    version,
    about = "Adhesive contacts with surface tension (Karpitschka, van Wijngaarden & Snoeijer)",
    long_about = "Solves the local contact equation of an adhesive contact with surface tension \
                  (paper eq. 9) for the surface tension number S, the adhesion number A and the \
                  load F (in units of the Hertz load)."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Solve the cylinder contact (paper eq. 9) for one S, given A or F.
    Cylinder(CylinderArgs),
    /// Solve the sphere contact (axisymmetric, THEORY.md) for one S, given A or F.
    Sphere(CylinderArgs),
    /// Solve over log-spaced S at fixed A or F and write a CSV table.
    Sweep {
        #[command(subcommand)]
        geometry: SweepGeometry,
    },
    /// The universal edge function 𝓗(ζ) of eqs. 12–14: 𝓗, 𝓗', 𝓗'' at given ζ.
    Similarity(SimilarityArgs),
    /// The collapse of a full solution onto 𝓗: S(u' − 1)/A and (u − X)/A against ζ = (X − 1)/S.
    Collapse(CollapseArgs),
    #[command(flatten)]
    Physical(physical_cli::PhysicalCommand),
    /// Reproduce the paper's Figures 1–5: SVG, PNG, CSV and a gallery page.
    Figures {
        /// Output directory.
        #[arg(long, value_name = "DIR", default_value = "figures")]
        out: PathBuf,
        /// Overwrite existing figure files.
        #[arg(long)]
        force: bool,
    },
}

#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum GeometryName {
    Cylinder,
    Sphere,
}

#[derive(Args, Debug)]
struct CollapseArgs {
    /// Surface tension number S = πγ/(2μℓ), in [1e-6, 1e6] (the collapse is exact as S → 0).
    #[arg(short = 'S', long = "tension", value_name = "S", allow_hyphen_values = true,
          value_parser = parse_tension)]
    tension: f64,
    /// The load F (default 0, the paper's Fig. 4).
    #[arg(short = 'F', long = "load", value_name = "F", allow_hyphen_values = true,
          default_value_t = 0.0, value_parser = parse_load)]
    load: f64,
    /// Geometry.
    #[arg(long, value_enum, default_value_t = GeometryName::Cylinder)]
    geometry: GeometryName,
    /// Smallest ζ.
    #[arg(long = "zeta-min", value_name = "Z", default_value_t = 1e-3, allow_hyphen_values = true,
          value_parser = parse_zeta)]
    zeta_min: f64,
    /// Largest ζ.
    #[arg(long = "zeta-max", value_name = "Z", default_value_t = 1e3, allow_hyphen_values = true,
          value_parser = parse_zeta)]
    zeta_max: f64,
    /// Number of log-spaced ζ.
    #[arg(long, value_name = "N", default_value_t = 121, allow_hyphen_values = true,
          value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    points: u32,
    /// Write the CSV here (default: standard output).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Overwrite an existing output file.
    #[arg(long)]
    force: bool,
    /// Print a JSON summary (S, A, F, the maximum deviations) instead of the CSV on stdout.
    #[arg(long)]
    json: bool,
}

#[derive(Subcommand, Debug)]
enum SweepGeometry {
    /// Sweep the cylinder.
    Cylinder(SweepArgs),
    /// Sweep the sphere.
    Sphere(SweepArgs),
}

#[derive(Args, Debug)]
struct SimilarityArgs {
    /// Comma-separated ζ ≥ 0 (default: 1e-6, 1e-5, …, 1e6).
    #[arg(long, value_name = "Z1,Z2,...", value_delimiter = ',', allow_hyphen_values = true,
          value_parser = parse_zeta)]
    at: Vec<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

/// Given A or F: exactly one.
#[derive(Args, Debug, Clone, Copy)]
#[group(required = true, multiple = false)]
struct GivenArgs {
    /// Adhesion number A = (2WR²/(γℓ²))^{1/2} ≥ 0 (edge slope u(1⁺) = 1 − A); the load F is computed.
    #[arg(short = 'A', long = "adhesion", value_name = "A", allow_hyphen_values = true,
          value_parser = parse_adhesion)]
    adhesion: Option<f64>,
    /// Load F = f R/(πμℓ²) in units of the Hertz load (negative = tensile); A is computed.
    #[arg(short = 'F', long = "load", value_name = "F", allow_hyphen_values = true,
          value_parser = parse_load)]
    load: Option<f64>,
}

impl GivenArgs {
    fn condition(&self) -> Condition {
        match (self.adhesion, self.load) {
            (Some(a), _) => Condition::Adhesion(a),
            (None, Some(f)) => Condition::Load(f),
            (None, None) => unreachable!("clap requires one of -A/-F"),
        }
    }
}

/// Resolution of the solver.
#[derive(Args, Debug, Clone, Copy)]
struct ResolutionArgs {
    /// Sinc step h of the solver (smaller = more accurate; the error falls like exp(−c/h)).
    /// Default: 0.3 for the cylinder, 0.2 for the sphere.
    #[arg(long = "step", value_name = "H", value_parser = parse_step)]
    step: Option<f64>,
}

#[derive(Args, Debug)]
struct CylinderArgs {
    /// Surface tension number S = πγ/(2μℓ), in [1e-6, 1e6].
    #[arg(short = 'S', long = "tension", value_name = "S", allow_hyphen_values = true,
          value_parser = parse_tension)]
    tension: f64,
    #[command(flatten)]
    given: GivenArgs,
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
struct SweepArgs {
    #[command(flatten)]
    given: GivenArgs,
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
    /// Write the CSV here (default: standard output).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Overwrite an existing output file.
    #[arg(long)]
    force: bool,
    /// Worker threads (results do not depend on it).
    #[arg(long, value_name = "N", default_value_t = 1,
          value_parser = clap::value_parser!(u32).range(1..=256))]
    threads: u32,
    #[command(flatten)]
    resolution: ResolutionArgs,
}

fn parse_finite(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{v} is not finite"))
    }
}

fn in_range(s: &str, lo: f64, hi: f64) -> Result<f64, String> {
    let v = parse_finite(s).map_err(|e| format!("{e}; must be finite and in [{lo:e}, {hi:e}]"))?;
    if (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(format!("must be finite and in [{lo:e}, {hi:e}]"))
    }
}

fn parse_tension(s: &str) -> Result<f64, String> {
    in_range(s, TENSION_RANGE.0, TENSION_RANGE.1)
}
fn parse_adhesion(s: &str) -> Result<f64, String> {
    in_range(s, ADHESION_RANGE.0, ADHESION_RANGE.1)
}
fn parse_load(s: &str) -> Result<f64, String> {
    in_range(s, -LOAD_LIMIT, LOAD_LIMIT)
}
fn parse_step(s: &str) -> Result<f64, String> {
    in_range(s, 0.05, 0.6)
}
fn parse_zeta(s: &str) -> Result<f64, String> {
    in_range(s, 0.0, 1e300)
}

fn main() {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion)
                || matches!(
                    e.kind(),
                    ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
                )
            {
                let _ = e.print();
                std::process::exit(if e.use_stderr() { 2 } else { 0 });
            }
            // one line: clap's message up to the usage, which names the argument and the problem
            let text = e.render().to_string();
            let line: Vec<&str> = text
                .lines()
                .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more"))
                .map(str::trim)
                .filter(|l| !l.is_empty())
                .collect();
            eprintln!("{}", line.join(" "));
            std::process::exit(2);
        }
    };
    if let Err(e) = run(cli) {
        eprintln!("error: {}", format!("{e:#}").replace('\n', " "));
        std::process::exit(1);
    }
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Cylinder(args) => contact(Cylinder, args),
        Command::Sphere(args) => contact(Sphere, args),
        Command::Sweep {
            geometry: SweepGeometry::Cylinder(args),
        } => sweep(Cylinder, args),
        Command::Sweep {
            geometry: SweepGeometry::Sphere(args),
        } => sweep(Sphere, args),
        Command::Similarity(args) => similarity(args),
        Command::Collapse(args) => collapse(args),
        Command::Physical(cmd) => physical_cli::run(cmd),
        Command::Figures { out, force } => {
            for path in elastocap_figures::write_all(&out, force)? {
                println!("{}", path.display());
            }
            Ok(())
        }
    }
}

fn options<G: Geometry>(geometry: &G, r: &ResolutionArgs) -> SolverOptions {
    SolverOptions::with_step(r.step.unwrap_or_else(|| geometry.default_step()))
}

fn contact<G: Geometry>(geometry: G, args: CylinderArgs) -> Result<()> {
    let condition = args.given.condition();
    let problem = Problem::new(geometry, args.tension, condition)?;
    let opts = options(&geometry, &args.resolution);
    let sol = elastocap::solve(&problem, &opts)?;
    if let Some(path) = &args.profile {
        let doc = profile_csv(&sol, args.points as usize)?;
        write_atomic(path, "--profile", args.force, &doc)?;
    }
    if args.json {
        let doc = solution_json(&sol, &args, opts.grid.step);
        println!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        print_table(&sol);
    }
    Ok(())
}

fn given_name(c: Condition) -> &'static str {
    match c {
        Condition::Adhesion(_) => "A",
        Condition::Load(_) => "F",
    }
}

fn solution_json<G: Geometry>(
    sol: &Solution<G>,
    args: &CylinderArgs,
    step: f64,
) -> serde_json::Value {
    let computed = match sol.given {
        Condition::Adhesion(_) => sol.load,
        Condition::Load(_) => sol.adhesion,
    };
    let load_unit = match sol.geometry.name() {
        "cylinder" => "f_2D R/(pi mu l^2)",
        _ => "3 f_3D R/(16 mu l^3)",
    };
    json!({
        "geometry": sol.geometry.name(),
        "S": sol.tension,
        "A": sol.adhesion,
        "F": sol.load,
        "given": given_name(sol.given),
        "u_edge": sol.edge_slope(),
        "indentation": sol.indentation(),
        "edge_height": sol.edge_height(),
        "error_estimate": sol.error_estimate,
        "relative_error_estimate": sol.error_estimate / computed.abs().max(f64::MIN_POSITIVE),
        "decay_residual": sol.decay_residual,
        "unknowns": sol.unknowns(),
        "step": step,
        "height_gauge": sol.height_gauge(),
        "units": {
            "X": "x/l", "H": "h R/l^2", "F": load_unit, "stress": "mu l/R",
            "indentation": "l^2/R"
        },
        "profile": args.profile.as_ref().map(|p| p.display().to_string()),
        "version": env!("CARGO_PKG_VERSION"),
    })
}

fn print_table<G: Geometry>(sol: &Solution<G>) {
    let (a_note, f_note) = match sol.given {
        Condition::Adhesion(_) => ("(given)", "(computed)"),
        Condition::Load(_) => ("(computed)", "(given)"),
    };
    let equation = match sol.geometry.name() {
        "cylinder" => "local contact equation (paper eq. 9)",
        _ => "axisymmetric local contact equation (THEORY.md)",
    };
    println!("elastocap: {}, {equation}", sol.geometry.name());
    println!("  S  surface tension number   {:<22} (given)", sol.tension);
    println!(
        "  A  adhesion number          {:<22} {a_note}",
        sol.adhesion
    );
    println!("  F  load / Hertz load        {:<22} {f_note}", sol.load);
    println!("  u(1+) = 1 - A               {:<22}", sol.edge_slope());
    println!(
        "  indentation  -H(0)          {:<22} (gauge: {})",
        sol.indentation(),
        sol.height_gauge()
    );
    println!(
        "  error estimate              {:<22.3e} (absolute, of the computed number)",
        sol.error_estimate
    );
    println!("  unknowns                    {}", sol.unknowns());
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

fn sweep<G: Geometry>(geometry: G, args: SweepArgs) -> Result<()> {
    if args.tension_min > args.tension_max {
        bail!(
            "invalid --tension-min {} > --tension-max {}: need tension-min <= tension-max",
            args.tension_min,
            args.tension_max
        );
    }
    if let Some(path) = &args.out {
        // fail before the work, not after it
        if path.exists() && !args.force {
            bail!(
                "invalid --out {}: file exists (pass --force to overwrite)",
                path.display()
            );
        }
    }
    let tensions = elastocap::log_space(args.tension_min, args.tension_max, args.points as usize);
    let bar = if std::io::stderr().is_terminal() {
        let b = indicatif::ProgressBar::new(tensions.len() as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} S  eta {eta}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        Some(b)
    } else {
        None
    };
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
            ]
        })
        .collect();
    let doc = csv_document(&header, &table)?;
    match &args.out {
        Some(path) => write_atomic(path, "--out", args.force, &doc)?,
        None => {
            use std::io::Write;
            std::io::stdout().write_all(&doc)?;
        }
    }
    Ok(())
}

fn similarity(args: SimilarityArgs) -> Result<()> {
    let zetas: Vec<f64> = if args.at.is_empty() {
        (-6..=6).map(|e| 10f64.powi(e)).collect()
    } else {
        args.at.clone()
    };
    let values = zetas
        .iter()
        .map(|&z| elastocap::similarity::evaluate(z))
        .collect::<std::result::Result<Vec<_>, _>>()?;
    let c = elastocap::similarity::log_constant();
    let k = elastocap::similarity::asymptote_coefficient();
    if args.json {
        // 𝓗''(0) = +∞ is not a JSON number: written as null
        let h2: Vec<Option<f64>> = values
            .iter()
            .map(|v| v.h2.is_finite().then_some(v.h2))
            .collect();
        let doc = json!({
            "zeta": values.iter().map(|v| v.zeta).collect::<Vec<_>>(),
            "H": values.iter().map(|v| v.h).collect::<Vec<_>>(),
            "H1": values.iter().map(|v| v.h1).collect::<Vec<_>>(),
            "H2": h2,
            "log_constant": c,
            "asymptote_coefficient": k,
            "equation": "H''(zeta) = -PV int_0^inf H'(z)/(z - zeta) dz, H'(0) = -1 (paper eq. 13)",
        });
        println!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        println!("elastocap: universal edge function H(zeta), paper eqs. 12-14");
        println!("  near the edge H''(zeta) ~ -ln zeta + c,  c = {c:.16} (= 1 - gamma - ln pi)");
        println!("  far field     H'(zeta) ~ -k/(pi zeta^(1/2)),  k = {k:.16}");
        println!(
            "{:>14} {:>24} {:>24} {:>24}",
            "zeta", "H", "H1 = H'", "H2 = H''"
        );
        for v in &values {
            println!(
                "{:>14e} {:>24.16e} {:>24.16e} {:>24.16e}",
                v.zeta, v.h, v.h1, v.h2
            );
        }
    }
    Ok(())
}

fn collapse(args: CollapseArgs) -> Result<()> {
    if let Some(path) = &args.out {
        if path.exists() && !args.force {
            bail!(
                "invalid --out {}: file exists (pass --force to overwrite)",
                path.display()
            );
        }
    }
    let options = elastocap::CollapseOptions {
        condition: Condition::Load(args.load),
        zeta_min: args.zeta_min,
        zeta_max: args.zeta_max,
        points: args.points as usize,
    };
    let data = match args.geometry {
        GeometryName::Cylinder => {
            elastocap::collapse::collapse_with(Cylinder, args.tension, &options)?
        }
        GeometryName::Sphere => elastocap::collapse::collapse_with(Sphere, args.tension, &options)?,
    };
    let header = [
        "zeta",
        "X_minus_1",
        "scaled_stress",
        "paper_scaled_stress",
        "H2",
        "scaled_slope",
        "H1",
        "scaled_stress_error",
        "scaled_slope_error",
    ];
    let rows: Vec<Vec<String>> = data
        .points
        .iter()
        .map(|p| {
            [
                p.zeta,
                p.gap,
                p.stress,
                p.paper_stress,
                p.h2,
                p.slope,
                p.h1,
                p.stress_error,
                p.slope_error,
            ]
            .iter()
            .map(|&v| num(v))
            .collect()
        })
        .collect();
    let doc = csv_document(&header, &rows)?;
    if let Some(path) = &args.out {
        write_atomic(path, "--out", args.force, &doc)?;
    }
    if args.json {
        let summary = json!({
            "geometry": data.geometry,
            "S": data.tension,
            "A": data.adhesion,
            "F": data.load,
            "points": data.points.len(),
            "max_stress_deviation": data.max_stress_deviation,
            "max_paper_stress_deviation": data.max_paper_stress_deviation,
            "max_slope_deviation": data.max_slope_deviation,
            "max_stress_error": data.max_stress_error,
            "max_slope_error": data.max_slope_error,
            "out": args.out.as_ref().map(|p| p.display().to_string()),
        });
        println!("{}", serde_json::to_string_pretty(&summary)?);
    } else if args.out.is_none() {
        use std::io::Write;
        std::io::stdout().write_all(&doc)?;
    }
    Ok(())
}
