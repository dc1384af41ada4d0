//! The commands in physical (SI) units: `contact`, `curve`, `pulloff`, `pulloff-sweep`, `fit`
//! (library: `elastocap::physical`, `elastocap::fit`; theory: docs/physical-units.md).

use crate::output::{csv_document, num, write_atomic};
use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand, ValueEnum};
use elastocap::fit::{
    fit, model_curve, read_fit_data, FitData, FitErrorBars, FitOptions, FitResult,
};
use elastocap::physical::{
    contact_at_load, contact_at_size, load_curve, omega, pull_off, pull_off_against_omega,
    wetting_angle, Contact, Control, CurveOptions, Indenter, LoadCurve, Material, Options, PullOff,
};
use elastocap_figures::plot::{
    Axis, Chart, LegendPosition, LineStyle, Marker, MarkerShape, Panel, Series, BLACK, BLUE, GREY,
    RED,
};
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
        target.write(&sweep_chart(ind, args.reference_ratio, &curves)?)?;
    }
    Ok(())
}

/// Parses the fit's CSV: a header with `load`, `contact_size` and optionally `indentation`, and
/// the optional error-bar columns `load_error` and `indentation_error` (finite, ≥ 0;
/// `indentation_error` only with `indentation`). The library's
/// [`elastocap::fit::read_fit_data`] (also tab- or semicolon-separated, quoted cells, `#`
/// comments, a byte-order mark).
pub fn parse_fit_csv(text: &str, name: &str) -> Result<(FitData, FitErrorBars)> {
    Ok(read_fit_data(text, name)?)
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
        let fixed = args.surface_tension.is_some();
        target.write(&fit_chart(ind, &data, &bars, &r, sizes, model, fixed))?;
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

/// The factor (a power of 1000) and SI prefix in which values up to `max_abs` read 1 … 999.
fn si_prefix(max_abs: f64) -> (f64, &'static str) {
    const PREFIXES: [&str; 9] = ["f", "p", "n", "µ", "m", "", "k", "M", "G"];
    if !(max_abs.is_finite() && max_abs > 0.0) {
        return (1.0, "");
    }
    let k = ((max_abs.log10() / 3.0 + 1e-9).floor() as i32).clamp(-5, 3);
    (10f64.powi(3 * k), PREFIXES[(k + 5) as usize])
}

/// The largest finite absolute value.
fn max_abs(values: impl IntoIterator<Item = f64>) -> f64 {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(0.0, |a, v| a.max(v.abs()))
}

/// `v` with `digits` significant digits, trailing zeros removed, a proper minus sign.
fn sig(v: f64, digits: i32) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let decimals = (digits - 1 - v.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    s.replace('-', "−")
}

/// A quantity with an SI prefix, e.g. `50 mN/m`.
fn quantity(v: f64, unit: &str) -> String {
    let (f, p) = si_prefix(v.abs());
    format!("{} {p}{unit}", sig(v / f, 3))
}

/// A dimensionless number: decimals in [1e-3, 1e4), else `m×10^{e}` (rich text).
fn number(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-3..1e4).contains(&v.abs()) {
        return sig(v, 3);
    }
    let e = v.abs().log10().floor() as i32;
    format!(
        "{}×10^{{{}}}",
        sig(v / 10f64.powi(e), 3),
        e.to_string().replace('-', "−")
    )
}

fn geometry_title(ind: Indenter) -> &'static str {
    match ind {
        Indenter::Sphere => "Sphere",
        Indenter::Cylinder => "Cylinder",
    }
}

/// `R = …, μ = …, γ = …, W = …, ω = …` (rich text).
fn material_line(ind: Indenter, m: &Material) -> String {
    format!(
        "$R$ = {}, $μ$ = {}, $γ$ = {}, $W$ = {}, $ω$ = {}",
        quantity(m.radius, "m"),
        quantity(m.shear_modulus, "Pa"),
        quantity(m.surface_tension, "N/m"),
        quantity(m.work_of_adhesion, "J/m²"),
        number(omega(ind, m))
    )
}

fn size_label(ind: Indenter, prefix: &str) -> String {
    match ind {
        Indenter::Sphere => format!("contact radius $ℓ$ ({prefix}m)"),
        Indenter::Cylinder => format!("contact half-width $ℓ$ ({prefix}m)"),
    }
}

fn load_label(ind: Indenter, prefix: &str) -> String {
    match ind {
        Indenter::Sphere => format!("load $f$ ({prefix}N)"),
        Indenter::Cylinder => format!("load per length $f$ ({prefix}N/m)"),
    }
}

/// `curve --plot`: the load against contact size and against indentation, the branches by
/// their stability, the pull-off points marked.
fn curve_chart(ind: Indenter, m: &Material, opts: &Options, c: &LoadCurve) -> Chart {
    let (lf, lp) = si_prefix(max_abs(c.points.iter().map(|p| p.contact_size)));
    let (ff, fp) = si_prefix(max_abs(c.points.iter().map(|p| p.load)));
    let (df, dp) = si_prefix(max_abs(c.points.iter().map(|p| p.indentation)));
    let displacement_defined = c
        .points
        .iter()
        .any(|p| p.stable_displacement_control.is_some());
    // 0: stable under load control; 1: only under displacement control; 2: unstable
    let category = |p: &Contact| {
        if p.stable_load_control {
            0
        } else if p.stable_displacement_control == Some(true) {
            1
        } else {
            2
        }
    };
    let styles = [
        LineStyle::solid(BLACK, 2.2),
        LineStyle::dashed(BLUE, 2.0),
        LineStyle::dashed(BLACK, 1.8),
    ];
    let labels = [
        "stable under load control",
        "stable under displacement control only",
        if displacement_defined {
            "unstable under both controls"
        } else {
            "unstable under load control"
        },
    ];
    // runs of one category, each ending at the first point of the next (continuous lines)
    let mut runs: Vec<(usize, Vec<&Contact>)> = Vec::new();
    for p in &c.points {
        let k = category(p);
        match runs.last_mut() {
            Some((cat, run)) if *cat == k => run.push(p),
            last => {
                if let Some((_, run)) = last {
                    run.push(p);
                }
                runs.push((k, vec![p]));
            }
        }
    }
    let by_size = |p: &Contact| (p.contact_size / lf, p.load / ff);
    let by_indentation = |p: &Contact| (p.indentation / df, p.load / ff);
    let zero = LineStyle::solid(GREY, 0.8);
    let x_indentation = match (ind, opts.reference_length) {
        (Indenter::Sphere, _) => format!("indentation $δ$ ({dp}m)"),
        (Indenter::Cylinder, Some(l)) => format!(
            "indentation $δ$_{{L}} ({dp}m), far-field point at $L$ = {}",
            quantity(l, "m")
        ),
        (Indenter::Cylinder, None) => {
            format!("indentation $δ$ ({dp}m), moving gauge: no --reference-length")
        }
    };
    let pull_off_marks: Vec<(PullOff, Marker, &str)> = [
        (
            c.pull_off_load,
            Marker::filled(MarkerShape::Circle, RED, 5.5),
            "pull-off, load control",
        ),
        (
            c.pull_off_displacement,
            Marker::filled(MarkerShape::Square, BLUE, 5.5),
            "pull-off, displacement control",
        ),
    ]
    .into_iter()
    .filter_map(|(p, m, name)| p.map(|p| (p, m, name)))
    .collect();
    // one pair of panels (against size, against indentation), optionally zoomed
    let panels = |zoom: Option<(f64, f64)>, tags: [&str; 2]| -> (Panel, Panel) {
        let mut size_panel = Panel::new(
            Axis::linear(size_label(ind, lp)),
            Axis::linear(load_label(ind, fp)),
        )
        .hline(0.0, zero, "")
        .tag(tags[0]);
        let mut indentation_panel = Panel::new(
            Axis::linear(x_indentation.clone()),
            Axis::linear(load_label(ind, fp)),
        )
        .hline(0.0, zero, "")
        .tag(tags[1])
        .legend(LegendPosition::Hidden);
        if let Some((f_lo, f_hi)) = zoom {
            // the part of the curve below f_hi, with some room
            let inside: Vec<&Contact> = c.points.iter().filter(|p| p.load <= f_hi).collect();
            let range = |v: &dyn Fn(&Contact) -> f64| {
                let (a, b) = inside
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                        (a.min(v(p)), b.max(v(p)))
                    });
                let pad = 0.05 * (b - a).max(f64::MIN_POSITIVE);
                (a - pad, b + pad)
            };
            let (l0, l1) = range(&|p| p.contact_size / lf);
            let (d0, d1) = range(&|p| p.indentation / df);
            size_panel.x = size_panel.x.with_range(l0.max(0.0), l1);
            size_panel.y = size_panel.y.with_range(f_lo / ff, f_hi / ff);
            indentation_panel.x = indentation_panel.x.with_range(d0, d1);
            indentation_panel.y = indentation_panel.y.with_range(f_lo / ff, f_hi / ff);
            size_panel = size_panel.legend(LegendPosition::Hidden);
        }
        // legend order: stable, displacement-stable, unstable
        for k in 0..3 {
            let mut label = labels[k];
            for (_, run) in runs.iter().filter(|(cat, _)| *cat == k) {
                size_panel = size_panel.series(Series::line(
                    label,
                    run.iter().map(|p| by_size(p)).collect(),
                    styles[k],
                ));
                indentation_panel = indentation_panel.series(Series::line(
                    label,
                    run.iter().map(|p| by_indentation(p)).collect(),
                    styles[k],
                ));
                label = "";
            }
        }
        for (p, marker, name) in &pull_off_marks {
            let label = format!("{name}: $f$ = {}", quantity(p.force, ind.load_unit()));
            let on_curve = c.points.iter().find(|q| q.contact_size == p.contact_size);
            let (at_size, at_indentation) = match on_curve {
                Some(q) => (by_size(q), Some(by_indentation(q))),
                None => (
                    (p.contact_size / lf, p.force / ff),
                    p.indentation.map(|d| (d / df, p.force / ff)),
                ),
            };
            size_panel = size_panel.series(Series::scatter(label.clone(), vec![at_size], *marker));
            if let Some(q) = at_indentation {
                indentation_panel =
                    indentation_panel.series(Series::scatter(label, vec![q], *marker));
            }
        }
        (size_panel, indentation_panel)
    };
    // a second row zooms on the adhesive range when it is small on the whole curve
    let f_min = c
        .points
        .iter()
        .map(|p| p.load)
        .fold(f64::INFINITY, f64::min)
        .min(c.pull_off_load.map_or(f64::INFINITY, |p| p.force));
    let f_max = c
        .points
        .iter()
        .map(|p| p.load)
        .fold(f64::NEG_INFINITY, f64::max);
    let zoom = (f_min < 0.0 && f_max > 3.0 * f_min.abs())
        .then(|| (f_min - 0.12 * f_min.abs(), 0.6 * f_min.abs()));
    let mut chart = Chart::new()
        .title(format!(
            "{} load curve: {}",
            geometry_title(ind),
            material_line(ind, m)
        ))
        .width(1240.0)
        .columns(2)
        .share_y();
    let tags = if zoom.is_some() {
        ["(a) the whole curve", "(b)"]
    } else {
        ["", ""]
    };
    let (a, b) = panels(None, tags);
    chart = chart.panel(a).panel(b);
    if let Some(z) = zoom {
        let (a, b) = panels(Some(z), ["(c) the adhesive range, magnified", "(d)"]);
        chart = chart.panel(a).panel(b);
    }
    chart
}

/// The pull-off forces of one control along the sweep (`None`: not computed at that ω).
struct SweepCurve {
    control: Control,
    points: Vec<(f64, Option<PullOff>)>,
}

/// The liquid-limit ratio `f_liquid/f_JKR` of the sweep's canonical material at ω
/// (`elastocap::physical::pull_off_against_omega`).
fn liquid_ratio(ind: Indenter, omega: f64) -> Option<f64> {
    let gamma = 0.1 * omega.powf(1.5);
    let l_star = gamma / omega;
    let k = match ind {
        Indenter::Sphere => 9.0 * std::f64::consts::PI / 4.0,
        Indenter::Cylinder => 16.0 / std::f64::consts::PI,
    };
    let m = Material::new(1.0, 1.0, gamma, l_star.powi(3) / k).ok()?;
    Some(m.liquid_pull_off_force(ind) / m.jkr_pull_off_force(ind))
}

/// `pulloff-sweep --plot`: `f_c/f_JKR` against ω for every computed control.
fn sweep_chart(
    ind: Indenter,
    reference_ratio: Option<f64>,
    curves: &[SweepCurve],
) -> Result<Chart> {
    let ratio = |p: &PullOff| p.force / p.jkr_force;
    let values: Vec<f64> = curves
        .iter()
        .flat_map(|c| c.points.iter().filter_map(|(_, p)| p.as_ref().map(ratio)))
        .filter(|v| v.is_finite() && *v > 0.0)
        .chain([1.0])
        .collect();
    let (lo, hi) = values
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
    let y_label = "pull-off force $f$_{c}/$f$_{JKR}";
    let y = if hi / lo > 5.0 {
        Axis::log(y_label)
    } else {
        Axis::linear(y_label)
    };
    let mut panel = Panel::new(Axis::log("elastocapillary number $ω$"), y).hline(
        1.0,
        LineStyle::dashed(GREY, 1.4),
        "JKR, load control: 1",
    );
    let has = |c: Control| curves.iter().any(|k| k.control == c);
    let light_blue = (120, 160, 230);
    if ind == Indenter::Sphere {
        if has(Control::Displacement) {
            panel = panel.hline(
                5.0 / 9.0,
                LineStyle::dashed(light_blue, 1.4),
                "JKR, displacement control: 5/9",
            );
        }
        panel = panel.hline(
            2.0 / 3.0,
            LineStyle::dotted(GREY, 1.6),
            "liquid limit −π$WR$: 2/3",
        );
    } else if has(Control::Load) {
        let (w0, w1) = curves
            .iter()
            .flat_map(|c| c.points.iter().map(|(w, _)| *w))
            .fold((f64::INFINITY, 0.0f64), |(a, b), w| (a.min(w), b.max(w)));
        let liquid: Vec<(f64, f64)> = elastocap::log_space(w0, w1.max(w0), 120)
            .into_iter()
            .filter_map(|w| liquid_ratio(ind, w).map(|r| (w, r)))
            .collect();
        // only where it reaches into the plotted range
        if liquid.iter().any(|&(_, r)| r >= lo) {
            panel = panel.series(
                Series::line(
                    "liquid limit −2(2$γW$)^{1/2}",
                    liquid,
                    LineStyle::dotted(GREY, 1.6),
                )
                .reference(),
            );
        }
    }
    let mut notes = Vec::new();
    let mut liquid_labelled = false;
    for c in curves {
        let (color, shape, name) = match c.control {
            Control::Load => (BLACK, MarkerShape::Circle, "load control".to_string()),
            Control::Displacement => (
                BLUE,
                MarkerShape::Square,
                match (ind, reference_ratio) {
                    (Indenter::Cylinder, Some(r)) => {
                        format!("displacement control, $L$ = {}$ℓ$_{{*}}", sig(r, 3))
                    }
                    _ => "displacement control".to_string(),
                },
            ),
        };
        let points: Vec<(f64, f64)> = c
            .points
            .iter()
            .map(|(w, p)| (*w, p.as_ref().map_or(f64::NAN, ratio)))
            .collect();
        let missing = points.iter().filter(|p| !p.1.is_finite()).count();
        if missing > 0 {
            notes.push(format!(
                "{}: {missing} of {} values of $ω$ not computed (see the CSV)",
                c.control.name(),
                points.len()
            ));
        }
        panel = panel.series(
            Series::line(name, points, LineStyle::solid(color, 1.8))
                .with_marker(Marker::filled(shape, color, 3.4)),
        );
        let liquid: Vec<(f64, f64)> = c
            .points
            .iter()
            .filter_map(|(w, p)| p.filter(|p| p.liquid_asymptote).map(|p| (*w, ratio(&p))))
            .collect();
        if !liquid.is_empty() {
            let label = if liquid_labelled {
                ""
            } else {
                "load from the liquid asymptote ($S$ > 10^{6})"
            };
            liquid_labelled = true;
            panel = panel.series(Series::scatter(
                label,
                liquid,
                Marker::open(shape, color, 3.8),
            ));
        }
    }
    let mut title = format!(
        "{}: pull-off force against the elastocapillary number, scaled by the JKR value \
         $f$_{{JKR}} under load control",
        geometry_title(ind)
    );
    if !notes.is_empty() {
        title.push('\n');
        title.push_str(&notes.join("; "));
    }
    Ok(Chart::new().title(title).width(1000.0).panel(panel))
}

/// `fit --plot`: data (with error bars if given) against the fitted curve, over the residuals;
/// with measured indentations a second column for them.
fn fit_chart(
    ind: Indenter,
    data: &FitData,
    bars: &FitErrorBars,
    r: &FitResult,
    sizes: &[f64],
    model: &[(f64, Option<f64>)],
    fixed_gamma: bool,
) -> Chart {
    let (lf, lp) = si_prefix(max_abs(
        data.contact_size.iter().chain(sizes.iter()).copied(),
    ));
    let (lo, hi) = data
        .contact_size
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &l| (a.min(l), b.max(l)));
    let x_axis = || {
        let label = size_label(ind, lp);
        if hi / lo > 8.0 {
            Axis::log(label)
        } else {
            Axis::linear(label)
        }
    };
    let zero = LineStyle::solid(GREY, 0.9);
    // one column: measured values, fitted curve, residuals, error bars, quantity and unit
    struct Column<'a> {
        measured: &'a [f64],
        fitted: Vec<f64>,
        residuals: &'a [f64],
        errors: Option<&'a Vec<f64>>,
        name: &'a str,
        symbol: &'a str,
        unit: &'a str,
    }
    let load_name = match ind {
        Indenter::Sphere => "load",
        Indenter::Cylinder => "load per length",
    };
    let mut columns = vec![Column {
        measured: &data.load,
        fitted: model.iter().map(|m| m.0).collect(),
        residuals: &r.load_residuals,
        errors: bars.load.as_ref(),
        name: load_name,
        symbol: "$f$",
        unit: ind.load_unit(),
    }];
    if let (Some(d), Some(res)) = (&data.indentation, &r.indentation_residuals) {
        columns.push(Column {
            measured: d,
            fitted: model.iter().map(|m| m.1.unwrap_or(f64::NAN)).collect(),
            residuals: res,
            errors: bars.indentation.as_ref(),
            name: "indentation",
            symbol: "$δ$",
            unit: "m",
        });
    }
    let mut top = Vec::new();
    let mut bottom = Vec::new();
    for col in &columns {
        let err = |i: usize| col.errors.map_or(0.0, |e| e[i]);
        let (vf, vp) =
            si_prefix(max_abs(col.fitted.iter().copied().chain(
                (0..col.measured.len()).map(|i| col.measured[i].abs() + err(i)),
            )));
        let (rf, rp) = si_prefix(max_abs(
            (0..col.residuals.len()).map(|i| col.residuals[i].abs() + err(i)),
        ));
        let data_label = if col.errors.is_some() {
            "data ± error"
        } else {
            "data"
        };
        let mut measured = Series::scatter(
            data_label,
            data.contact_size
                .iter()
                .zip(col.measured)
                .map(|(&l, &v)| (l / lf, v / vf))
                .collect(),
            Marker::open(MarkerShape::Circle, BLACK, 4.5),
        );
        let mut residuals = Series::scatter(
            "",
            data.contact_size
                .iter()
                .zip(col.residuals)
                .map(|(&l, &v)| (l / lf, v / rf))
                .collect(),
            Marker::filled(MarkerShape::Circle, BLACK, 3.6),
        );
        if let Some(e) = col.errors {
            measured = measured.with_y_errors(e.iter().map(|e| e / vf).collect());
            residuals = residuals.with_y_errors(e.iter().map(|e| e / rf).collect());
        }
        top.push(
            Panel::new(
                x_axis(),
                Axis::linear(format!("{} {} ({vp}{})", col.name, col.symbol, col.unit)),
            )
            .hline(0.0, zero, "")
            .series(Series::line(
                "fitted model",
                sizes
                    .iter()
                    .zip(&col.fitted)
                    .map(|(&l, &v)| (l / lf, v / vf))
                    .collect(),
                LineStyle::solid(RED, 2.0),
            ))
            .series(measured),
        );
        bottom.push(
            Panel::new(
                x_axis(),
                Axis::linear(format!("model − data ({rp}{})", col.unit)),
            )
            .hline(0.0, zero, "")
            .series(residuals)
            .legend(LegendPosition::Hidden),
        );
    }
    let estimates: Vec<String> = r
        .parameters
        .iter()
        .map(|e| {
            let (symbol, unit) = match e.name {
                "shear_modulus" => ("$μ$", "Pa"),
                "work_of_adhesion" => ("$W$", "J/m²"),
                "surface_tension" => ("$γ$", "N/m"),
                other => (other, ""),
            };
            let (f, p) = si_prefix(e.value.abs());
            format!(
                "{symbol} = {} ± {} {p}{unit}",
                sig(e.value / f, 4),
                sig(e.standard_error / f, 2)
            )
        })
        .collect();
    let mut line = estimates.join(", ");
    if fixed_gamma {
        line.push_str(&format!(
            ", $γ$ = {} (fixed)",
            quantity(r.material.surface_tension, "N/m")
        ));
    }
    line.push_str(&format!(
        "; rms residual {}",
        quantity(r.load_rms, ind.load_unit())
    ));
    if let Some(d) = r.indentation_rms {
        line.push_str(&format!(", {}", quantity(d, "m")));
    }
    let n = columns.len();
    let error_columns: Vec<&str> = [
        (bars.load.is_some(), "load_error"),
        (bars.indentation.is_some(), "indentation_error"),
    ]
    .into_iter()
    .filter_map(|(has, name)| has.then_some(name))
    .collect();
    let error_note = if error_columns.is_empty() {
        String::new()
    } else {
        format!("; error bars: column {}", error_columns.join(", "))
    };
    let mut chart = Chart::new()
        .title(format!(
            "Fit of {} points ({}, $R$ = {}){error_note}\n{line}",
            data.load.len(),
            ind.name(),
            quantity(r.material.radius, "m"),
        ))
        .width(if n == 1 { 960.0 } else { 1300.0 })
        .columns(n)
        .row_weights(&[3.0, 1.25])
        .share_x();
    for p in top.into_iter().chain(bottom) {
        chart = chart.panel(p);
    }
    chart
}

/// Prints `doc` with the keys of `extra` added (both JSON objects), pretty-printed.
fn print_merged(mut doc: Value, extra: Value) -> Result<()> {
    if let (Value::Object(a), Value::Object(b)) = (&mut doc, extra) {
        a.extend(b);
    }
    println!("{}", serde_json::to_string_pretty(&doc)?);
    Ok(())
}
