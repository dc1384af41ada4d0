//! Argument types and value parsers shared by the commands.

use clap::{ArgMatches, Args, Command, FromArgMatches};
use elastocap::problem::{ADHESION_RANGE, LOAD_LIMIT, TENSION_RANGE};
use elastocap::solve::STEP_RANGE;
use elastocap::{Condition, Indenter};

/// Given A or F: exactly one.
#[derive(Args, Debug, Clone, Copy)]
#[group(required = true, multiple = false)]
pub struct GivenArgs {
    /// Adhesion number A = (2WR²/(γℓ²))^{1/2} ≥ 0 (edge slope u(1⁺) = 1 − A); the load F is computed.
    #[arg(short = 'A', long = "adhesion", value_name = "A", allow_hyphen_values = true,
          value_parser = parse_adhesion)]
    pub adhesion: Option<f64>,
    /// Dimensionless load F in units of the Hertz load (negative = tensile); A is computed
    /// (each geometry's help states its scale: `Scaled`).
    #[arg(short = 'F', long = "load", value_name = "F", allow_hyphen_values = true,
          value_parser = parse_load)]
    pub load: Option<f64>,
}

impl GivenArgs {
    /// The given condition.
    pub fn condition(&self) -> Condition {
        match (self.adhesion, self.load) {
            (Some(a), _) => Condition::Adhesion(a),
            (None, Some(f)) => Condition::Load(f),
            (None, None) => unreachable!("clap requires one of -A/-F"),
        }
    }
}

/// Resolution of the solver.
#[derive(Args, Debug, Clone, Copy)]
pub struct ResolutionArgs {
    /// Sinc step h of the solver (smaller = more accurate; the error falls like exp(−c/h)).
    /// Default: 0.3 for the cylinder, 0.2 for the sphere.
    #[arg(long = "step", value_name = "H", allow_hyphen_values = true, value_parser = parse_step)]
    pub step: Option<f64>,
}

/// The arguments `A` of a dimensionless command with the help of S, A and F in the scales of
/// one geometry (the sphere if `SPHERE`): `cylinder` and `sphere` (and the two `sweep`s) share
/// their arguments but not their scales. Only the help differs (clap's `mut_arg`).
#[derive(Debug)]
pub struct Scaled<A, const SPHERE: bool>(pub A);

impl<A, const SPHERE: bool> Scaled<A, SPHERE> {
    fn indenter() -> Indenter {
        if SPHERE {
            Indenter::Sphere
        } else {
            Indenter::Cylinder
        }
    }
}

impl<A: FromArgMatches, const SPHERE: bool> FromArgMatches for Scaled<A, SPHERE> {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        A::from_arg_matches(m).map(Scaled)
    }
    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        self.0.update_from_arg_matches(m)
    }
}

impl<A: Args, const SPHERE: bool> Args for Scaled<A, SPHERE> {
    fn augment_args(cmd: Command) -> Command {
        scale_help(A::augment_args(cmd), Self::indenter())
    }
    fn augment_args_for_update(cmd: Command) -> Command {
        scale_help(A::augment_args_for_update(cmd), Self::indenter())
    }
}

/// Sets the help of `-S`, `-A` and `-F` (those the command has) to the scales of `ind`.
fn scale_help(cmd: Command, ind: Indenter) -> Command {
    let size = ind.contact_size_name();
    let helps = [
        (
            "tension",
            format!(
                "Surface tension number S = πγ/(2μℓ), ℓ the {size}, in [{}, {}]",
                elastocap::format::number(TENSION_RANGE.0),
                elastocap::format::number(TENSION_RANGE.1)
            ),
        ),
        (
            "adhesion",
            format!(
                "Adhesion number A = (2WR²/(γℓ²))^{{1/2}} ≥ 0, ℓ the {size} (edge slope u(1⁺) = \
                 1 − A); the load F is computed"
            ),
        ),
        (
            "load",
            format!(
                "Dimensionless load {}, in units of the Hertz load (f in {}, ℓ the {size}; \
                 negative = tensile); A is computed. A load in {} is `elastocap contact --load`",
                ind.load_number_formula(),
                ind.load_unit(),
                ind.load_unit()
            ),
        ),
    ];
    helps.into_iter().fold(cmd, |cmd, (id, help)| {
        if cmd.get_arguments().any(|a| a.get_id() == id) {
            cmd.mut_arg(id, |a| a.help(help))
        } else {
            cmd
        }
    })
}

/// A number as people write it in a message: `0.05`, `0.6`, `1500`, `1e-6`, `1e300` (plain
/// decimals for magnitudes in [1e-4, 1e6), else the shortest exponent form), not `5e-2` or
/// 300 digits.
pub fn human(v: f64) -> String {
    elastocap::format::exact(v)
}

/// Parses a finite number satisfying `ok`; `must` is the requirement in words (after
/// "must be"), in every message: `'x' is not a number; must be …`, `inf is not finite; must be
/// …`; a finite number that fails `ok` gives `out_of_range(v)`.
fn parse_checked(
    s: &str,
    must: &str,
    ok: impl Fn(f64) -> bool,
    out_of_range: impl Fn(f64) -> String,
) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number; must be {must}"))?;
    if !v.is_finite() {
        Err(format!("{v} is not finite; must be {must}"))
    } else if ok(v) {
        Ok(v)
    } else {
        Err(out_of_range(v))
    }
}

/// Any finite number.
pub fn parse_finite(s: &str) -> Result<f64, String> {
    parse_checked(s, "finite", |_| true, |_| unreachable!())
}

/// A finite number > 0.
pub fn parse_positive(s: &str) -> Result<f64, String> {
    let must = "finite and > 0";
    parse_checked(
        s,
        must,
        |v| v > 0.0,
        |v| format!("{}: must be {must}", human(v)),
    )
}

/// A finite number >= 0.
pub fn parse_non_negative(s: &str) -> Result<f64, String> {
    let must = "finite and >= 0";
    parse_checked(
        s,
        must,
        |v| v >= 0.0,
        |v| format!("{}: must be {must}", human(v)),
    )
}

/// A finite number in `[lo, hi]`.
fn in_range(s: &str, lo: f64, hi: f64) -> Result<f64, String> {
    let must = format!(
        "finite and in [{}, {}]",
        elastocap::format::number(lo),
        elastocap::format::number(hi)
    );
    parse_checked(
        s,
        &must,
        |v| (lo..=hi).contains(&v),
        |_| format!("must be {must}"),
    )
}

/// The surface tension number S.
pub fn parse_tension(s: &str) -> Result<f64, String> {
    in_range(s, TENSION_RANGE.0, TENSION_RANGE.1)
}
/// The adhesion number A.
pub fn parse_adhesion(s: &str) -> Result<f64, String> {
    in_range(s, ADHESION_RANGE.0, ADHESION_RANGE.1)
}
/// The dimensionless load F.
pub fn parse_load(s: &str) -> Result<f64, String> {
    in_range(s, -LOAD_LIMIT, LOAD_LIMIT)
}
/// The sinc step h.
pub fn parse_step(s: &str) -> Result<f64, String> {
    in_range(s, STEP_RANGE.0, STEP_RANGE.1)
}
/// The similarity variable ζ ≥ 0.
pub fn parse_zeta(s: &str) -> Result<f64, String> {
    in_range(s, 0.0, 1e300)
}

/// The substrate of a dimensionless command: the half-space (default) or a layer.
#[derive(Args, Debug, Clone, Default)]
pub struct LayerArgs {
    /// Solve on an elastic layer on a rigid base, of thickness number T = t/ℓ (thickness over
    /// the contact size ℓ), in [0.01, 1e4]; without it, the half-space of the paper. Cylinder
    /// and sphere (docs/layers.md).
    #[arg(long = "layer", value_name = "T", allow_hyphen_values = true)]
    pub layer: Option<f64>,
    /// The layer's interface with its base: bonded (no slip, default) or sliding
    /// (frictionless). Needs --layer.
    #[arg(long, value_name = "BASE", requires = "layer", value_parser = base_parser())]
    pub base: Option<elastocap::model::layer::Base>,
    /// Poisson ratio ν of the layer, in [0, 0.49] or exactly 0.5 (default 0.5, incompressible).
    /// μ is then the effective modulus E/(4(1 − ν²)) of the problem's units. Needs --layer.
    #[arg(
        long,
        value_name = "NU",
        requires = "layer",
        allow_hyphen_values = true
    )]
    pub poisson: Option<f64>,
}

impl LayerArgs {
    /// The substrate these flags describe (validated: T, ν in range).
    pub fn substrate(&self) -> anyhow::Result<elastocap::Substrate> {
        use anyhow::Context;
        Ok(match self.layer {
            None => elastocap::Substrate::HalfSpace,
            Some(t) => {
                let flags = if self.poisson.is_some() {
                    format!(
                        "--layer {} --poisson {}",
                        human(t),
                        human(self.poisson.unwrap_or(0.5))
                    )
                } else {
                    format!("--layer {}", human(t))
                };
                elastocap::Substrate::layer(
                    t,
                    self.base.unwrap_or(elastocap::model::layer::Base::Bonded),
                    self.poisson.unwrap_or(0.5),
                )
                .with_context(|| flags)?
            }
        })
    }
}

/// The value parser of `--base`.
pub fn base_parser() -> impl clap::builder::TypedValueParser<Value = elastocap::model::layer::Base>
{
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    PossibleValuesParser::new([
        PossibleValue::new("bonded").help("no slip at the base (a gel cast on glass)"),
        PossibleValue::new("sliding").help("frictionless contact with the base"),
    ])
    .map(|name| {
        name.parse::<elastocap::model::layer::Base>()
            .expect("a possible value is a base")
    })
}

/// The value parser of `--geometry`: the library's [`elastocap::Indenter`] by name, with each
/// one's description in the help.
pub fn indenter_parser() -> impl clap::builder::TypedValueParser<Value = elastocap::Indenter> {
    use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
    PossibleValuesParser::new(
        elastocap::Indenter::ALL.map(|i| PossibleValue::new(i.name()).help(i.description())),
    )
    .map(|name| {
        name.parse::<elastocap::Indenter>()
            .expect("a possible value is an indenter")
    })
}
