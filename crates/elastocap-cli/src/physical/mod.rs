//! The commands in physical (SI) units: `contact`, `curve`, `pulloff`, `pulloff-sweep`, `fit`,
//! `force-curve`, `fit-force`
//! (library: `elastocap::physical`, `elastocap::fit`; theory: docs/physical-units.md).

mod args;
mod contact;
mod curve;
mod fit;
mod fit_force;
mod force_curve;
mod pulloff;

use anyhow::Result;
use clap::Subcommand;

use contact::ContactArgs;
use curve::CurveArgs;
use fit::FitArgs;
use fit_force::FitForceArgs;
use force_curve::ForceCurveArgs;
use pulloff::{PulloffArgs, SweepArgs};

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
    /// The force against the indentation (as an AFM or a nanoindenter measures it) on every
    /// branch, with the stability under load and displacement control, the pull-off and
    /// jump-in points and an error estimate per value, as CSV (--json, --plot).
    ForceCurve(ForceCurveArgs),
    /// Least-squares fit of a measured force-indentation curve (AFM, nanoindenter; sphere) for
    /// mu, gamma, W and the contact point, with the Hertz and JKR fits of the same data beside
    /// it (--json, --out, --plot).
    FitForce(FitForceArgs),
}

/// Runs one physical command.
pub fn run(cmd: PhysicalCommand) -> Result<()> {
    match cmd {
        PhysicalCommand::Contact(a) => contact::contact(a),
        PhysicalCommand::Curve(a) => curve::curve(a),
        PhysicalCommand::Pulloff(a) => pulloff::pulloff(a),
        PhysicalCommand::PulloffSweep(a) => pulloff::sweep(a),
        PhysicalCommand::Fit(a) => fit::fit_command(a),
        PhysicalCommand::ForceCurve(a) => force_curve::force_curve_command(a),
        PhysicalCommand::FitForce(a) => fit_force::fit_force_command(a),
    }
}
