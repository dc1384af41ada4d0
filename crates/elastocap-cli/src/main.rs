//! `elastocap`: the command-line interface. Thin: it parses, validates, calls the library, and
//! writes JSON, CSV or a readable table.

mod args;
mod asymptotics;
mod dimensionless;
mod output;
mod physical;
mod serve;

use anyhow::Result;
pub(crate) use args::Scaled;
use clap::{Parser, Subcommand};
use elastocap::Indenter;
use output::{check_output_dir, is_broken_pipe, outln, BROKEN_PIPE_STATUS};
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
pub(crate) struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
pub(crate) enum Command {
    /// Solve the cylinder contact (paper eq. 9) for one S, given A or F.
    Cylinder(Scaled<dimensionless::SolveArgs, false>),
    /// Solve the sphere contact (axisymmetric, THEORY.md) for one S, given A or F.
    Sphere(Scaled<dimensionless::SolveArgs, true>),
    /// Solve over log-spaced S at fixed A or F and write a CSV table.
    Sweep {
        #[command(subcommand)]
        geometry: dimensionless::SweepGeometry,
    },
    /// The universal edge function 𝓗(ζ) of eqs. 12–14: 𝓗, 𝓗', 𝓗'' at given ζ.
    Similarity(asymptotics::SimilarityArgs),
    /// The collapse of a full solution onto 𝓗: S(u' − 1)/A and (u − X)/A against ζ = (X − 1)/S.
    Collapse(asymptotics::CollapseArgs),
    #[command(flatten)]
    Physical(physical::PhysicalCommand),
    /// Print the JSON Schema of a `--json` document (solution, contact, pulloff, fit,
    /// force_curve, fit_force, similarity, collapse), or list the names.
    Schema {
        /// The document: solution (cylinder, sphere), contact, pulloff, fit, force_curve,
        /// fit_force, similarity or collapse. Without it, the names are listed.
        #[arg(value_name = "NAME")]
        name: Option<String>,
    },
    /// Reproduce the paper's Figures 1–5, and Fig. 6 (the contact on an elastic layer): SVG, PNG,
    /// CSV and a gallery page.
    /// Serve the explorer page and a JSON API that mirrors the commands (GET or POST
    /// /api/v1/COMMAND; see the README), on this machine only unless --host says otherwise.
    Serve(serve::ServeArgs),
    Figures {
        /// Output directory.
        #[arg(long, value_name = "DIR", default_value = "figures")]
        out: PathBuf,
        /// Overwrite existing figure files.
        #[arg(long)]
        force: bool,
    },
}

fn main() {
    // the solver's n × n temporaries reused from the heap, not mapped again at every solve
    elastocap::numerics::allocator::tune();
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
            eprintln!("{}", serve::clap_error_line(&e));
            std::process::exit(2);
        }
    };
    if let Err(e) = run(cli) {
        // standard output closed by the reader (`elastocap ... | head -1`): end quietly
        if is_broken_pipe(&e) {
            std::process::exit(BROKEN_PIPE_STATUS);
        }
        eprintln!("error: {}", format!("{e:#}").replace('\n', " "));
        std::process::exit(1);
    }
}

pub(crate) fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Cylinder(Scaled(args)) => dimensionless::contact(Indenter::Cylinder, args),
        Command::Sphere(Scaled(args)) => dimensionless::contact(Indenter::Sphere, args),
        Command::Sweep {
            geometry: dimensionless::SweepGeometry::Cylinder(Scaled(args)),
        } => dimensionless::sweep(Indenter::Cylinder, args),
        Command::Sweep {
            geometry: dimensionless::SweepGeometry::Sphere(Scaled(args)),
        } => dimensionless::sweep(Indenter::Sphere, args),
        Command::Similarity(args) => asymptotics::similarity(args),
        Command::Collapse(args) => asymptotics::collapse(args),
        Command::Physical(cmd) => physical::run(cmd),
        Command::Serve(args) => serve::serve(args),
        Command::Schema { name } => {
            let schemas = elastocap::report::schemas();
            match name {
                None => {
                    for (n, _) in &schemas {
                        outln!("{n}")?;
                    }
                }
                Some(name) => {
                    let Some((_, schema)) = schemas.iter().find(|(n, _)| *n == name) else {
                        let names: Vec<&str> = schemas.iter().map(|(n, _)| *n).collect();
                        anyhow::bail!("invalid NAME '{name}': must be one of {}", names.join(", "));
                    };
                    outln!("{schema}")?;
                }
            }
            Ok(())
        }
        Command::Figures { out, force } => {
            check_output_dir("--out", &out)?;
            for path in elastocap_figures::write_all(&out, force)? {
                outln!("{}", path.display())?;
            }
            Ok(())
        }
    }
}
