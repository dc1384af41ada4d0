//! `contact`: one contact in SI units, every branch that carries the load.

use super::args::{GivenPhysical, MaterialArgs, PhysicalOptionsArgs};
use super::print_merged;
use crate::output::outln;
use anyhow::Result;
use clap::Args;
use elastocap::physical::{
    contact_at_load, contact_at_size, omega, wetting_angle, Contact, Indenter,
};
use serde_json::{json, Value};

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

/// `contact`.
pub fn contact(args: ContactArgs) -> Result<()> {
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
        outln!(
            "elastocap: {} contact in SI units (omega = {om:.6e}, theta = {:.4} deg)",
            ind.name(),
            theta.to_degrees()
        )?;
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
