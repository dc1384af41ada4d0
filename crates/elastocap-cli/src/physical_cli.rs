//! The commands in physical (SI) units: `contact`, `curve`, `pulloff`, `pulloff-sweep`, `fit`
//! (library: `elastocap::physical`, `elastocap::fit`; theory: docs/physical-units.md).

use crate::output::{csv_document, num, write_atomic};
use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand, ValueEnum};
use elastocap::fit::{fit, model_curve, FitData, FitOptions};
use elastocap::physical::{
    contact_at_load, contact_at_size, load_curve, omega, pull_off, pull_off_against_omega,
    wetting_angle, Contact, Control, CurveOptions, Indenter, Material, Options, PullOff,
};
use elastocap_figures::physical::{curve_chart, fit_chart, sweep_chart, SweepCurve};
use elastocap_figures::plot::Chart;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// The commands in SI units (flattened into the top-level command list).
#[derive(Subcommand, Debug)]
pub enum PhysicalCommand {
    /// A contact in SI units: given the load or the contact size, every solution with its
    /// stability, the indentation, S, A, F, omega, the wetting angle and the regime.
    Contact(ContactArgs),
    /// The load against contact size and indentation over the adhesive range, with the stable
    /// and unstable branches, as CSV (and with --plot as an SVG/PNG plot).
    Curve(CurveArgs),
    /// The pull-off force under load or displacement control.
    Pulloff(PulloffArgs),
    /// The pull-off force against the elastocapillary number omega (universal curve), as CSV
    /// (and with --plot as an SVG/PNG plot).
    PulloffSweep(SweepArgs),
    /// Least-squares fit of measured (load, contact size[, indentation]) for mu, W (and gamma).
    Fit(FitArgs),
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum GeometryArg {
    /// A sphere of radius R (load in N).
    Sphere,
    /// A cylinder of radius R (load per unit length, N/m).
    Cylinder,
}

impl GeometryArg {
    fn indenter(self) -> Indenter {
        match self {
            GeometryArg::Sphere => Indenter::Sphere,
            GeometryArg::Cylinder => Indenter::Cylinder,
        }
    }
}

#[derive(ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControlArg {
    /// Imposed load: pull-off at the minimum of f(l).
    Load,
    /// Imposed displacement: pull-off at the minimum of the indentation (d delta/dl = 0).
    Displacement,
}

impl ControlArg {
    fn control(self) -> Control {
        match self {
            ControlArg::Load => Control::Load,
            ControlArg::Displacement => Control::Displacement,
        }
    }
}

/// Elastic modulus: the shear modulus, or Young's modulus with a Poisson ratio.
#[derive(Args, Debug, Clone, Copy)]
#[group(required = true, multiple = false, id = "modulus")]
pub struct ModulusArgs {
    /// Shear modulus mu (Pa) of the incompressible solid.
    #[arg(long = "shear-modulus", value_name = "MU", allow_hyphen_values = true,
          value_parser = parse_positive)]
    shear_modulus: Option<f64>,
    /// Young's modulus E (Pa); mapped to mu = E/(4(1 - nu^2)) (exact for nu = 1/2, where
    /// mu = E/3; the Hertz/JKR approximation for nu < 1/2: docs/physical-units.md).
    #[arg(long = "youngs-modulus", value_name = "E", allow_hyphen_values = true,
          value_parser = parse_positive)]
    youngs_modulus: Option<f64>,
}

/// Indenter and material, SI units.
#[derive(Args, Debug, Clone, Copy)]
pub struct MaterialArgs {
    /// Indenter geometry.
    #[arg(long, value_enum)]
    geometry: GeometryArg,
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
    /// Work of adhesion W = gamma (1 + cos theta) (J/m^2), 0 < W <= 2 gamma.
    #[arg(long = "work-of-adhesion", value_name = "W", allow_hyphen_values = true,
          value_parser = parse_positive)]
    work_of_adhesion: f64,
}

impl MaterialArgs {
    fn material(&self) -> Result<Material> {
        if let (Some(nu), Some(_)) = (self.poisson, self.modulus.shear_modulus) {
            anyhow::bail!(
                "invalid --poisson {nu}: only with --youngs-modulus (with --shear-modulus the \
                 solid is described by mu alone)"
            );
        }
        let m = match (self.modulus.shear_modulus, self.modulus.youngs_modulus) {
            (Some(mu), _) => {
                Material::new(self.radius, mu, self.surface_tension, self.work_of_adhesion)?
            }
            (None, Some(e)) => Material::from_youngs_modulus(
                self.radius,
                e,
                self.poisson.unwrap_or(0.5),
                self.surface_tension,
                self.work_of_adhesion,
            )?,
            (None, None) => unreachable!("clap requires one modulus"),
        };
        if let Some(w) = m.small_slope_warning() {
            eprintln!("warning: {w}");
        }
        Ok(m)
    }

    fn indenter(&self) -> Indenter {
        self.geometry.indenter()
    }

    fn material_json(&self, m: &Material) -> Value {
        json!({
            "radius": m.radius,
            "shear_modulus": m.shear_modulus,
            "surface_tension": m.surface_tension,
            "work_of_adhesion": m.work_of_adhesion,
            "youngs_modulus": self.modulus.youngs_modulus,
            "poisson": self.modulus.youngs_modulus.map(|_| self.poisson.unwrap_or(0.5)),
        })
    }
}

/// Solver settings shared by the physical commands.
#[derive(Args, Debug, Clone, Copy)]
pub struct PhysicalOptionsArgs {
    /// Cylinder: distance L (m) of the far-field reference point of the indentation,
    /// delta_L = delta + (f/(2 pi mu)) ln(L/l); required for displacement control of the
    /// cylinder, must exceed 10 l.
    #[arg(long = "reference-length", value_name = "L", allow_hyphen_values = true,
          value_parser = parse_positive)]
    reference_length: Option<f64>,
    /// Sinc step h of the solver (default: 0.3 cylinder, 0.2 sphere).
    #[arg(long = "step", value_name = "H", value_parser = parse_step)]
    step: Option<f64>,
}

impl PhysicalOptionsArgs {
    fn options(&self) -> Options {
        Options {
            step: self.step,
            reference_length: self.reference_length,
        }
    }
}

/// Given the load or the contact size: exactly one.
#[derive(Args, Debug, Clone, Copy)]
#[group(required = true, multiple = false)]
pub struct GivenPhysical {
    /// Load P (N for the sphere, N/m for the cylinder; negative = tensile).
    #[arg(long = "load", value_name = "P", allow_hyphen_values = true, value_parser = parse_finite)]
    load: Option<f64>,
    /// Contact size l (m): contact radius (sphere) or half-width (cylinder).
    #[arg(long = "contact-size", value_name = "L", allow_hyphen_values = true,
          value_parser = parse_positive)]
    contact_size: Option<f64>,
}

#[derive(Args, Debug)]
pub struct ContactArgs {
    #[command(flatten)]
    material: MaterialArgs,
    #[command(flatten)]
    given: GivenPhysical,
    #[command(flatten)]
    options: PhysicalOptionsArgs,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Args, Debug)]
pub struct CurveArgs {
    #[command(flatten)]
    material: MaterialArgs,
    #[command(flatten)]
    options: PhysicalOptionsArgs,
    /// Write the CSV here (default: standard output).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Overwrite an existing output file.
    #[arg(long)]
    force: bool,
    /// Number of log-spaced contact sizes (the pull-off points are added).
    #[arg(long, value_name = "N", default_value_t = 121,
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
}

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
    #[arg(long, value_enum)]
    geometry: GeometryArg,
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
    #[arg(long, value_name = "N", default_value_t = 33,
          value_parser = clap::value_parser!(u32).range(1..=10_000))]
    points: u32,
    /// Cylinder under displacement control: the reference length in units of
    /// l_* = (16WR^2/(pi mu))^(1/3).
    #[arg(long = "reference-ratio", value_name = "L/l*", allow_hyphen_values = true,
          value_parser = parse_positive)]
    reference_ratio: Option<f64>,
    /// Sinc step h of the solver.
    #[arg(long = "step", value_name = "H", value_parser = parse_step)]
    step: Option<f64>,
    /// Write the CSV here (default: standard output).
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Overwrite existing output files.
    #[arg(long)]
    force: bool,
    /// Also plot f_c/f_JKR against omega (log axis; every computed control) to FILE.svg and
    /// FILE.png (1920 px) beside it.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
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

#[derive(Args, Debug)]
pub struct FitArgs {
    /// CSV with a header naming the columns `load` (N or N/m), `contact_size` (m) and
    /// optionally `indentation` (m, sphere), `load_error`, `indentation_error` (error bars of
    /// --plot only; the fit is unweighted); other columns are ignored, `#` lines skipped.
    #[arg(value_name = "DATA.csv")]
    data: PathBuf,
    /// Indenter geometry.
    #[arg(long, value_enum)]
    geometry: GeometryArg,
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
    #[arg(long = "step", value_name = "H", value_parser = parse_step)]
    step: Option<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

fn parse_finite(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number; must be finite"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{v} is not finite; must be finite"))
    }
}

fn parse_positive(s: &str) -> Result<f64, String> {
    let v = parse_finite(s).map_err(|e| format!("{e} and > 0"))?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{v}: must be finite and > 0"))
    }
}

fn parse_step(s: &str) -> Result<f64, String> {
    let v = parse_finite(s)?;
    if (0.05..=0.6).contains(&v) {
        Ok(v)
    } else {
        Err("must be finite and in [5e-2, 6e-1]".into())
    }
}

/// Runs one physical command.
pub fn run(cmd: PhysicalCommand) -> Result<()> {
    match cmd {
        PhysicalCommand::Contact(a) => contact(a),
        PhysicalCommand::Curve(a) => curve(a),
        PhysicalCommand::Pulloff(a) => pulloff(a),
        PhysicalCommand::PulloffSweep(a) => sweep(a),
        PhysicalCommand::Fit(a) => fit_command(a),
    }
}

fn contact_json(c: &Contact) -> Value {
    json!({
        "contact_size": c.contact_size,
        "indentation": c.indentation,
        "indentation_error": c.indentation_error,
        "load": c.load,
        "load_error": c.load_error,
        "S": c.tension_number,
        "A": c.adhesion_number,
        "F": c.load_number,
        "indentation_number": c.indentation_number,
        "load_slope": c.load_slope,
        "indentation_slope": c.indentation_slope,
        "stable_load_control": c.stable_load_control,
        "stable_displacement_control": c.stable_displacement_control,
        "branch": elastocap::physical::stability_name(c.stable_load_control),
        "regime": c.regime.name(),
        "unknowns": c.unknowns,
    })
}

fn contact(args: ContactArgs) -> Result<()> {
    let m = args.material.material()?;
    let ind = args.material.indenter();
    let opts = args.options.options();
    let (branches, selected, notes, given) = match (args.given.load, args.given.contact_size) {
        (_, Some(l)) => {
            let c = contact_at_size(ind, &m, l, &opts)?;
            (vec![c], 0, Vec::new(), "contact_size")
        }
        (Some(p), None) => {
            let r = contact_at_load(ind, &m, p, &opts)?;
            let sel = match r.selected {
                Some(i) => i,
                None => {
                    eprintln!(
                        "warning: no stable branch carries this load under load control; \
                             reporting the largest contact"
                    );
                    r.branches.len() - 1
                }
            };
            (r.branches, sel, r.notes, "load")
        }
        (None, None) => unreachable!("clap requires --load or --contact-size"),
    };
    for n in &notes {
        eprintln!("note: {n}");
    }
    if branches.len() > 1 {
        eprintln!(
            "note: {} contacts carry this load (stable and unstable branches); the one marked * \
             (JSON: the top-level keys) is the stable one with the largest contact, all are \
             listed (JSON: branches)",
            branches.len()
        );
    }
    let c = &branches[selected];
    let theta = wetting_angle(&m);
    let om = omega(ind, &m);
    if args.json {
        let doc = contact_json(c);
        let extra = json!({
            "geometry": ind.name(),
            "given": given,
            "omega": om,
            "wetting_angle": theta,
            "wetting_angle_degrees": theta.to_degrees(),
            "regime_description": c.regime.description(),
            "slope_parameter": m.slope_parameter(),
            "small_slope_warning": m.small_slope_warning(),
            "indentation_gauge": elastocap::physical::indentation_gauge(ind, &opts),
            "multiple_solutions": branches.len() > 1,
            "branches": branches.iter().map(contact_json).collect::<Vec<_>>(),
            "notes": notes,
            "material": args.material.material_json(&m),
            "reference_length": opts.reference_length,
            "units": {
                "contact_size": "m", "indentation": "m", "load": ind.load_unit(),
                "wetting_angle": "rad",
                "F": if ind == Indenter::Sphere { "3 f R/(16 mu l^3)" } else { "f R/(pi mu l^2)" },
            },
            "version": env!("CARGO_PKG_VERSION"),
        });
        print_merged(doc, extra)?;
    } else {
        println!(
            "elastocap: {} contact in SI units (omega = {om:.6e}, theta = {:.4} deg)",
            ind.name(),
            theta.to_degrees()
        );
        for (i, b) in branches.iter().enumerate() {
            let mark = if i == selected { "*" } else { " " };
            println!(
                "{mark} l = {:.10e} m  delta = {:.10e} m  f = {:.10e} {} (+- {:.1e})  S = {:.6e}  \
                 A = {:.6e}  F = {:.10e}  {} under load control, {}  [{}]",
                b.contact_size,
                b.indentation,
                b.load,
                ind.load_unit(),
                b.load_error,
                b.tension_number,
                b.adhesion_number,
                b.load_number,
                elastocap::physical::stability_name(b.stable_load_control),
                match b.stable_displacement_control {
                    Some(s) => format!(
                        "{} under displacement control",
                        elastocap::physical::stability_name(s)
                    ),
                    None => "displacement control undefined (no --reference-length)".into(),
                },
                b.regime.name()
            );
        }
        println!("  regime: {}", c.regime.description());
        println!(
            "  indentation gauge: {}",
            elastocap::physical::indentation_gauge(ind, &opts)
        );
    }
    Ok(())
}

fn curve(args: CurveArgs) -> Result<()> {
    if let Some(path) = &args.out {
        if path.exists() && !args.force {
            bail!(
                "invalid --out {}: file exists (pass --force to overwrite)",
                path.display()
            );
        }
    }
    let plot = PlotTarget::new(args.plot.as_deref(), args.force, &[&args.out])?;
    let m = args.material.material()?;
    let ind = args.material.indenter();
    let opts = args.options.options();
    let c = load_curve(
        ind,
        &m,
        &CurveOptions {
            size_min: args.size_min,
            size_max: args.size_max,
            points: args.points as usize,
        },
        &opts,
    )?;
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
    match &args.out {
        Some(path) => {
            write_atomic(path, "--out", args.force, &doc)?;
            eprintln!("note: wrote {} points to {}", rows.len(), path.display());
        }
        None => {
            use std::io::Write;
            std::io::stdout().write_all(&doc)?;
        }
    }
    if let Some(target) = &plot {
        target.write(&curve_chart(ind, &m, &opts, &c))?;
    }
    Ok(())
}

fn pull_off_json(p: &PullOff, ind: Indenter) -> Value {
    json!({
        "control": p.control.name(),
        "pull_off_force": p.force,
        "pull_off_force_error": p.force_error,
        "relative_error": p.force_error / p.force.abs(),
        "contact_size_at_pull_off": p.contact_size,
        "contact_size_error": p.contact_size_error,
        "indentation_at_pull_off": p.indentation,
        "S": p.tension_number,
        "A": p.adhesion_number,
        "F": if p.load_number.is_finite() { json!(p.load_number) } else { Value::Null },
        "omega": p.omega,
        "jkr_pull_off_force": p.jkr_force,
        "ratio_to_jkr": p.force / p.jkr_force.abs(),
        "liquid_asymptote": p.liquid_asymptote,
        "load_unit": ind.load_unit(),
    })
}

fn pulloff(args: PulloffArgs) -> Result<()> {
    let m = args.material.material()?;
    let ind = args.material.indenter();
    let opts = args.options.options();
    let p = pull_off(ind, &m, args.control.control(), &opts)?;
    if p.liquid_asymptote {
        eprintln!(
            "note: the pull-off lies beyond S = 1e6 (contact size {:e} m): its load is from the \
             liquid asymptote of the solver (error bound included)",
            p.contact_size
        );
    }
    if args.json {
        let doc = pull_off_json(&p, ind);
        let extra = json!({
            "geometry": ind.name(),
            "liquid_pull_off_force": m.liquid_pull_off_force(ind),
            "wetting_angle": wetting_angle(&m),
            "material": args.material.material_json(&m),
            "reference_length": opts.reference_length,
            "version": env!("CARGO_PKG_VERSION"),
        });
        print_merged(doc, extra)?;
    } else {
        println!(
            "elastocap: {} pull-off under {} control (omega = {:.6e})",
            ind.name(),
            p.control.name(),
            p.omega
        );
        println!(
            "  pull-off force        {:.12e} {} +- {:.1e} (relative {:.1e})",
            p.force,
            ind.load_unit(),
            p.force_error,
            p.force_error / p.force.abs()
        );
        println!(
            "  contact size          {:.10e} m +- {:.1e}",
            p.contact_size, p.contact_size_error
        );
        println!(
            "  JKR (load control)    {:.12e} {}   ratio {:.10}",
            p.jkr_force,
            ind.load_unit(),
            p.force / p.jkr_force.abs()
        );
        println!(
            "  S = {:.6e}, A = {:.6e}, F = {:.10e}",
            p.tension_number, p.adhesion_number, p.load_number
        );
    }
    Ok(())
}

fn sweep(args: SweepArgs) -> Result<()> {
    if args.omega_min > args.omega_max {
        bail!(
            "invalid --omega-min {} > --omega-max {}: need omega-min <= omega-max",
            args.omega_min,
            args.omega_max
        );
    }
    if let Some(path) = &args.out {
        if path.exists() && !args.force {
            bail!(
                "invalid --out {}: file exists (pass --force to overwrite)",
                path.display()
            );
        }
    }
    let plot = PlotTarget::new(args.plot.as_deref(), args.force, &[&args.out])?;
    let ind = args.geometry.indenter();
    let cylinder_without_reference = ind == Indenter::Cylinder && args.reference_ratio.is_none();
    let controls = match args.control {
        SweepControlArg::Load => vec![Control::Load],
        SweepControlArg::Displacement => vec![Control::Displacement],
        SweepControlArg::Both if cylinder_without_reference => {
            eprintln!(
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
    let mut rows = Vec::new();
    let mut curves = Vec::new();
    for &control in &controls {
        let mut curve = SweepCurve {
            control,
            points: Vec::new(),
        };
        for &w in &omegas {
            let result = pull_off_against_omega(ind, control, w, args.reference_ratio, args.step);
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
            curve.points.push((w, result.ok()));
        }
        curves.push(curve);
    }
    let doc = csv_document(&header, &rows)?;
    match &args.out {
        Some(path) => write_atomic(path, "--out", args.force, &doc)?,
        None => {
            use std::io::Write;
            std::io::stdout().write_all(&doc)?;
        }
    }
    if let Some(target) = &plot {
        target.write(&sweep_chart(ind, args.reference_ratio, &curves))?;
    }
    Ok(())
}

/// Optional error-bar columns of the fit's CSV (drawn by `fit --plot`; the fit is unweighted).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FitErrorBars {
    /// Column `load_error` (N or N/m).
    pub load: Option<Vec<f64>>,
    /// Column `indentation_error` (m).
    pub indentation: Option<Vec<f64>>,
}

/// Parses the fit's CSV: a header with `load`, `contact_size` and optionally `indentation`, and
/// the optional error-bar columns `load_error` and `indentation_error` (finite, ≥ 0;
/// `indentation_error` only with `indentation`).
pub fn parse_fit_csv(text: &str, name: &str) -> Result<(FitData, FitErrorBars)> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let (hline, header) = lines
        .next()
        .with_context(|| format!("invalid {name}: empty file (needs a header line)"))?;
    let cols: Vec<String> = header
        .split(',')
        .map(|c| c.trim().trim_matches('"').to_ascii_lowercase())
        .collect();
    let find = |key: &str| cols.iter().position(|c| c == key);
    let (Some(il), Some(ic)) = (find("load"), find("contact_size")) else {
        let missing: Vec<&str> = ["load", "contact_size"]
            .into_iter()
            .filter(|k| find(k).is_none())
            .collect();
        bail!(
            "invalid {name} line {hline}: missing column {} in the header (found: {}); needs \
             load, contact_size and optionally indentation",
            missing.join(", "),
            cols.join(", ")
        );
    };
    let id = find("indentation");
    let ile = find("load_error");
    let ide = id.and(find("indentation_error"));
    let need = [Some(il), Some(ic), id, ile, ide]
        .into_iter()
        .flatten()
        .max()
        .unwrap_or(0)
        + 1;
    let mut data = FitData {
        indentation: id.map(|_| Vec::new()),
        ..FitData::default()
    };
    let mut bars = FitErrorBars {
        load: ile.map(|_| Vec::new()),
        indentation: ide.map(|_| Vec::new()),
    };
    for (n, line) in lines {
        let cells: Vec<&str> = line
            .split(',')
            .map(|c| c.trim().trim_matches('"'))
            .collect();
        if cells.len() < need {
            bail!(
                "invalid {name} line {n}: {} columns, the header has {} (needs at least {need})",
                cells.len(),
                cols.len()
            );
        }
        let cell = |i: usize| -> Result<f64> {
            let v: f64 = cells[i].parse().map_err(|_| {
                anyhow::anyhow!(
                    "invalid {name} line {n}, column {}: '{}' is not a number",
                    cols[i],
                    cells[i]
                )
            })?;
            if !v.is_finite() {
                bail!(
                    "invalid {name} line {n}, column {}: {v} is not finite",
                    cols[i]
                );
            }
            Ok(v)
        };
        data.load.push(cell(il)?);
        let l = cell(ic)?;
        if l <= 0.0 {
            bail!("invalid {name} line {n}, column contact_size: {l} must be > 0");
        }
        data.contact_size.push(l);
        if let (Some(i), Some(v)) = (id, data.indentation.as_mut()) {
            v.push(cell(i)?);
        }
        for (col, bar) in [(ile, bars.load.as_mut()), (ide, bars.indentation.as_mut())] {
            if let (Some(i), Some(v)) = (col, bar) {
                let e = cell(i)?;
                if e < 0.0 {
                    bail!(
                        "invalid {name} line {n}, column {}: {e} must be >= 0",
                        cols[i]
                    );
                }
                v.push(e);
            }
        }
    }
    Ok((data, bars))
}

fn fit_command(args: FitArgs) -> Result<()> {
    let name = args.data.display().to_string();
    for (flag, path) in [("--out", &args.out), ("--curve-out", &args.curve_out)] {
        if let Some(p) = path {
            if p.exists() && !args.force {
                bail!(
                    "invalid {flag} {}: file exists (pass --force to overwrite)",
                    p.display()
                );
            }
        }
    }
    let plot = PlotTarget::new(
        args.plot.as_deref(),
        args.force,
        &[&args.out, &args.curve_out],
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
    let ind = args.geometry.indenter();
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
        write_atomic(path, "--out", args.force, &csv_document(&header, &rows)?)?;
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
        write_atomic(
            path,
            "--curve-out",
            args.force,
            &csv_document(&header, &rows)?,
        )?;
    }
    if let (Some(target), Some((sizes, model))) = (&plot, &fitted) {
        target.write(&fit_chart(
            ind,
            &data,
            bars.load.as_deref(),
            bars.indentation.as_deref(),
            &r,
            sizes,
            model,
        ))?;
    }
    let m = &r.material;
    if args.json {
        let est = |name: &str| r.parameters.iter().find(|e| e.name == name);
        let names: Vec<&str> = r.parameters.iter().map(|e| e.name).collect();
        let doc = json!({
            "geometry": ind.name(),
            "radius": args.radius,
            "points": data.load.len(),
            "shear_modulus": m.shear_modulus,
            "shear_modulus_error": est("shear_modulus").map(|e| e.standard_error),
            "work_of_adhesion": m.work_of_adhesion,
            "work_of_adhesion_error": est("work_of_adhesion").map(|e| e.standard_error),
            "surface_tension": m.surface_tension,
            "surface_tension_error": est("surface_tension").map(|e| e.standard_error),
            "surface_tension_fixed": args.surface_tension.is_some(),
            "parameters": names,
            "correlation": r.correlation,
            "load_rms": r.load_rms,
            "indentation_rms": r.indentation_rms,
            "load_residuals": r.load_residuals,
            "indentation_residuals": r.indentation_residuals,
            "omega": omega(ind, m),
            "wetting_angle": wetting_angle(m),
            "evaluations": r.evaluations,
            "warnings": r.warnings,
            "plot": plot.as_ref().map_or(Value::Null, |t| json!({
                "svg": t.svg.display().to_string(),
                "png": t.png.display().to_string(),
            })),
            "version": env!("CARGO_PKG_VERSION"),
        });
        println!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        println!(
            "elastocap: fit of {} points ({}, R = {:e} m)",
            data.load.len(),
            ind.name(),
            args.radius
        );
        for e in &r.parameters {
            println!(
                "  {:<18} {:.8e} +- {:.2e}",
                e.name, e.value, e.standard_error
            );
        }
        if args.surface_tension.is_some() {
            println!("  surface_tension    {:.8e} (fixed)", m.surface_tension);
        }
        println!("  correlation        {:?}", r.correlation);
        println!(
            "  load rms residual  {:.3e} {}",
            r.load_rms,
            ind.load_unit()
        );
        if let Some(d) = r.indentation_rms {
            println!("  indentation rms    {d:.3e} m");
        }
        println!("  omega = {:.6e}", omega(ind, m));
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------------
// Plots (`--plot FILE.svg`): drawn with the public chart API of elastocap-figures.

/// The files of `--plot FILE.svg`: `FILE.svg` and `FILE.png` beside it.
struct PlotTarget {
    svg: PathBuf,
    png: PathBuf,
    force: bool,
}

impl PlotTarget {
    /// Checks the name (an `.svg` file), that neither file exists (unless `force`) and that
    /// neither is another output of the command; `None` without `--plot`.
    fn new(path: Option<&Path>, force: bool, others: &[&Option<PathBuf>]) -> Result<Option<Self>> {
        let Some(svg) = path else {
            return Ok(None);
        };
        let is_svg = svg
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("svg"));
        if !is_svg || svg.file_stem().is_none_or(|s| s.is_empty()) {
            bail!(
                "invalid --plot {}: must name an .svg file (the PNG is written beside it)",
                svg.display()
            );
        }
        let png = svg.with_extension("png");
        for p in [svg, png.as_path()] {
            if others.iter().any(|o| o.as_deref() == Some(p)) {
                bail!(
                    "invalid --plot {}: the same file as another output of the command",
                    p.display()
                );
            }
            if p.is_dir() {
                bail!("invalid --plot {}: is a directory", p.display());
            }
            if p.exists() && !force {
                bail!(
                    "invalid --plot {}: file exists (pass --force to overwrite)",
                    p.display()
                );
            }
        }
        Ok(Some(PlotTarget {
            svg: svg.to_path_buf(),
            png,
            force,
        }))
    }

    /// Draws the chart and writes the SVG and the PNG (each atomically).
    fn write(&self, chart: &Chart) -> Result<()> {
        let (svg, png) = chart
            .svg_and_png()
            .context("invalid --plot: drawing failed")?;
        write_atomic(&self.svg, "--plot", self.force, svg.as_bytes())?;
        write_atomic(&self.png, "--plot", self.force, &png)?;
        eprintln!(
            "note: wrote the plot to {} and {}",
            self.svg.display(),
            self.png.display()
        );
        Ok(())
    }
}

/// Prints `doc` with the keys of `extra` added (both JSON objects), pretty-printed.
fn print_merged(mut doc: Value, extra: Value) -> Result<()> {
    if let (Value::Object(a), Value::Object(b)) = (&mut doc, extra) {
        a.extend(b);
    }
    println!("{}", serde_json::to_string_pretty(&doc)?);
    Ok(())
}
