//! `contact`: one contact in SI units, every branch that carries the load.

use super::args::{GivenPhysical, MaterialArgs, PhysicalOptionsArgs};
use crate::output::outln;
use anyhow::Result;
use clap::Args;
use elastocap::physical::{contacts, omega, wetting_angle, Given};
use elastocap::report::{self, ContactReport};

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

/// `contact`.
pub fn contact(args: ContactArgs) -> Result<()> {
    let (m, material) = args.material.material()?;
    let ind = args.material.indenter();
    let opts = args.options.options(args.material.poisson);
    let given = match (args.given.load, args.given.contact_size) {
        (_, Some(l)) => Given::ContactSize(l),
        (Some(p), None) => Given::Load(p),
        (None, None) => unreachable!("clap requires --load or --contact-size"),
    };
    // one long computation (seconds on a layer): a spinner on a terminal
    let spinner = crate::output::spinner("contact");
    let solutions = contacts(ind, &m, given, &opts);
    drop(spinner);
    let solutions = solutions?;
    let selected = solutions.selected.unwrap_or_else(|| {
        crate::output::errln!(
            "warning: no stable branch carries this load under load control; reporting the \
             largest contact"
        );
        solutions.branches.len() - 1
    });
    let (branches, notes) = (&solutions.branches, &solutions.notes);
    for n in notes {
        crate::output::errln!("note: {n}");
    }
    if branches.len() > 1 {
        crate::output::errln!(
            "note: {} contacts carry this load (stable and unstable branches); the one marked * \
             (JSON: the top-level keys) is the stable one with the largest contact, all are \
             listed (JSON: branches)",
            branches.len()
        );
    }
    let c = &branches[selected];
    let theta = wetting_angle(&m);
    let om = omega(ind, &m);
    if let Some(w) = m.contact_size_warning(c.contact_size) {
        crate::output::errln!("warning: {w}");
    }
    if args.json {
        let doc = ContactReport::new(
            ind,
            &material,
            &m,
            &opts,
            &solutions,
            selected,
            given.name(),
        );
        outln!("{}", report::to_json(&doc)?)?;
    } else {
        outln!(
            "elastocap: {} contact in SI units (omega = {om:.6e}, theta = {:.4} deg)",
            ind.name(),
            theta.to_degrees()
        )?;
        if opts.layer.is_some() {
            outln!("  substrate: {}", substrate_line(&opts))?;
        }
        for (i, b) in branches.iter().enumerate() {
            let mark = if i == selected { "*" } else { " " };
            outln!(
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
            )?;
        }
        outln!("  regime: {}", c.regime.description())?;
        outln!(
            "  indentation gauge: {}",
            elastocap::physical::indentation_gauge(ind, &opts)
        )?;
    }
    Ok(())
}

/// `layer t = 5e-5 m (bonded, nu = 0.5)` for the text outputs.
pub(crate) fn substrate_line(opts: &elastocap::physical::Options) -> String {
    match opts.layer {
        None => "half-space".into(),
        Some(l) => format!(
            "elastic layer of thickness t = {} m on a rigid base ({}, nu = {})",
            crate::args::human(l.thickness),
            l.base,
            crate::args::human(l.poisson)
        ),
    }
}
