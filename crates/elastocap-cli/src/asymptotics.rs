//! The asymptotic commands: `similarity` (the universal edge function 𝓗 of eqs. 12–14) and
//! `collapse` (a full solution scaled onto 𝓗).

use crate::args::{indenter_parser, parse_load, parse_tension, parse_zeta};
use crate::output::{csv_document, num, outln, write_stdout, Outputs};
use anyhow::Result;
use clap::Args;
use elastocap::report::{self, CollapseReport, SimilarityReport};
use elastocap::{Condition, Indenter, Model};
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct CollapseArgs {
    /// Surface tension number S = πγ/(2μℓ), in [1e-6, 1e6] (the collapse is exact as S → 0).
    #[arg(short = 'S', long = "tension", value_name = "S", allow_hyphen_values = true,
          value_parser = parse_tension)]
    tension: f64,
    /// Dimensionless load F in units of the Hertz load (cylinder F = fR/(πμℓ²), sphere
    /// F = 3fR/(16μℓ³); default 0, the paper's Fig. 4).
    #[arg(short = 'F', long = "load", value_name = "F", allow_hyphen_values = true,
          default_value_t = 0.0, value_parser = parse_load)]
    load: f64,
    /// Geometry.
    #[arg(long, value_parser = indenter_parser(), default_value = "cylinder")]
    geometry: Indenter,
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
    /// Write the CSV here (default, or `-`: standard output).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Overwrite an existing output file.
    #[arg(long)]
    force: bool,
    /// Print a JSON summary (S, A, F, the maximum deviations) instead of the CSV on stdout.
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
pub struct SimilarityArgs {
    /// Comma-separated ζ ≥ 0 (default: 1e-6, 1e-5, …, 1e6).
    #[arg(long, value_name = "Z1,Z2,...", value_delimiter = ',', allow_hyphen_values = true,
          value_parser = parse_zeta)]
    at: Vec<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

/// `similarity`: 𝓗, 𝓗', 𝓗'' at the given ζ, as a table or JSON.
pub fn similarity(args: SimilarityArgs) -> Result<()> {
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
        outln!("{}", report::to_json(&SimilarityReport::new(&values))?)?;
    } else {
        outln!("elastocap: universal edge function H(zeta), paper eqs. 12-14")?;
        outln!("  near the edge H''(zeta) ~ -ln zeta + c,  c = {c:.16} (= 1 - gamma - ln pi)")?;
        outln!("  far field     H'(zeta) ~ -k/(pi zeta^(1/2)),  k = {k:.16}")?;
        outln!(
            "{:>14} {:>24} {:>24} {:>24}",
            "zeta",
            "H",
            "H1 = H'",
            "H2 = H''"
        )?;
        for v in &values {
            outln!(
                "{:>14e} {:>24.16e} {:>24.16e} {:>24.16e}",
                v.zeta,
                v.h,
                v.h1,
                v.h2
            )?;
        }
    }
    Ok(())
}

/// `collapse`: the scaled solution against ζ as CSV (or a JSON summary).
pub fn collapse(mut args: CollapseArgs) -> Result<()> {
    // `--out -`: standard output, as without the flag
    args.out = crate::output::stdout_dash("--out", args.out.take(), args.json)?;
    let outputs = Outputs::plan(&[("--out", args.out.as_deref())], args.force)?;
    let options = elastocap::CollapseOptions {
        condition: Condition::Load(args.load),
        zeta_min: args.zeta_min,
        zeta_max: args.zeta_max,
        points: args.points as usize,
    };
    let data = elastocap::collapse::collapse_with(
        Model::half_space(args.geometry),
        args.tension,
        &options,
    )?;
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
        outputs.commit(&[(path, &doc)])?;
    }
    if args.json {
        let mut summary = CollapseReport::new(&data);
        summary.out = args.out.as_ref().map(|p| p.display().to_string());
        outln!("{}", report::to_json(&summary)?)?;
    } else if args.out.is_none() {
        write_stdout(&doc)?;
    }
    Ok(())
}
